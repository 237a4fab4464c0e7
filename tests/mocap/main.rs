//! The motion readers and their data (`kaiten::mocap`): real CMU and Bandai files, quirks,
//! malformed and hostile input, fuzzing, clips and the built-in motions.
//! One module per unit.

#[path = "../common/mod.rs"]
mod common;

mod asf_amc;
mod bvh_quirks;
mod clip;
mod data;
mod fuzz;
mod joint_convention;
mod limits;
mod malformed;
mod mutation;
mod procedural;
