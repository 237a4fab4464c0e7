//! The rotation core: matrix, quaternion, Euler angles, axis-angle and expmap, over glam.
//!
//! # Conventions
//! - Math is done in `f64` (glam's `DQuat`, `DVec3`, `DMat3`): the conversion tools print full f64
//!   precision and the scipy oracle is matched to ~1e-12. Hot animation paths (FK) use `f32`
//!   glam types and convert once at load time.
//! - Radians inside; degrees only at the edges, named `_deg`.
//! - Euler conventions are named as scipy names them: uppercase = intrinsic, lowercase = extrinsic.
//!   Intrinsic `ZXY` with angles (a, b, c) is R = Rz(a)·Rx(b)·Ry(c) on column vectors; extrinsic
//!   `zxy` is R = Ry(c)·Rx(b)·Rz(a). A BVH line "Zrotation Xrotation Yrotation" is intrinsic `ZXY`.
//! - The talk's quaternion log ([`LogQuat`], half-angle vector) and the rotation vector
//!   ([`RotVec`], axis·angle = 2·log) are distinct types.
//!
//! Why these files: interpolation other than slerp/nlerp
//! (linear Euler, linear expmap, log space about a reference) and the expmap-addition approximation
//! have their own file, `interpolate.rs`, since they span several representations; `format.rs`
//! holds the six textual forms (names, number counts, encode/decode) so that `kaiten convert`,
//! numeric readouts and the round-trip tests share one definition.

pub mod average;
pub mod axis_angle;
pub mod euler;
pub mod format;
pub mod interpolate;
pub mod quat;
pub mod rotvec;
pub mod tradeoffs;

pub use axis_angle::AxisAngle;
pub use euler::{Axis, EulerAngles, EulerConvention, unwrap_sequence};
pub use quat::LogQuat;
pub use rotvec::RotVec;
