//! The demos (`kaiten::demos`) driven as a presenter would, checked through their readouts and
//! keys, with no GPU.
//! One module per unit.

#[path = "../common/mod.rs"]
mod common;

mod blend_space;
mod fk_speed;
mod ik;
mod keys;
mod rigid_body;
mod skinning;
mod smoothing;
mod talk;
