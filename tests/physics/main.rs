//! Rigid bodies (`kaiten::physics`): mass properties and Euler's equations.
//! One module per unit.

#[path = "../common/mod.rs"]
mod common;

mod dynamics;
mod mass;
