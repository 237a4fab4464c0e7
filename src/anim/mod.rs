//! Algorithms on poses: forward kinematics, Jacobian IK, 2D blend spaces, motion smoothing,
//! PCA compression and skinning. Depends on [`crate::rotation`] and [`crate::mocap`].
//!
//! How the files divide the work (docs/architecture.md):
//! - the FK timing routine lives in its own file, [`fk_bench`], in the library rather than in
//!   the CLI, so that `kaiten bench fk` and the FK-speed demo show numbers from the same code;
//! - [`curves`] and [`measure`] hold what [`smoothing`] and [`compression`] share (a joint's
//!   rotations as curves in one space; readouts in cm);
//! - the blend space is split in three files: [`blend_weights`] (weight schemes),
//!   [`blend_sequence`] (per-sequence analysis) and [`blend_space`].

pub mod blend_sequence;
pub mod blend_space;
pub mod blend_weights;
pub mod compression;
pub mod crowd;
pub mod curves;
pub mod fk;
pub mod fk_bench;
pub mod ik;
pub mod measure;
pub mod skin;
pub mod smoothing;
