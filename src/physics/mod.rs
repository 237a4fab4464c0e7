//! Rigid-body dynamics, as the talk closes: the quaternion for the pose, the rotation vector (expmap)
//! for angular velocity and acceleration. Depends on [`crate::rotation`] only; no GPU, no window.
//!
//! - [`mass`]: mass, centre of mass and inertia tensor of a closed triangle mesh by the divergence
//!   theorem (Eberly's "Polyhedral Mass Properties (Revisited)", after Mirtich).
//! - [`shapes`]: the box and T-handle meshes, and [`shapes::TriangleMesh::close_holes`], which
//!   closes a scan's holes (a fan per boundary loop) so that it bounds a volume.
//! - [`rigid_body`]: Euler's equations I·ω̇ + ω × (I·ω) = τ in the body's principal frame, with the
//!   integrators the demo runs side by side.

pub mod mass;
pub mod rigid_body;
pub mod shapes;
