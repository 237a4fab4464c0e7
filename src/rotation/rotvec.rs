//! The rotation vector (axis·angle in one 3-vector): Grassia's "expmap", scipy's `rotvec`.
//!
//! It is twice the talk's half-angle quaternion log ([`LogQuat`]); the two are different types
//! so that a factor of 2 can never slip in or out unnoticed. As a *rotation* it is unbounded:
//! a spin of 540° is the vector 3π·axis, and [`unwrap_rotvecs`] keeps sequences that way.

use crate::rotation::quat::LogQuat;
use glam::{DMat3, DQuat, DVec3};
use std::f64::consts::TAU;

/// Axis times angle (radians), the rotation vector: q = exp(v/2) in the talk's log convention.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct RotVec(pub DVec3);

impl RotVec {
    /// The rotation vector of an orientation, as scipy's `as_rotvec`: the quaternion is made
    /// canonical first, so the angle |v| is in [0, π]. At exactly π both ±axis are valid; the
    /// canonical quaternion (w = 0, first non-zero of x, y, z positive) decides, as in scipy.
    pub fn from_quat(q: DQuat) -> RotVec {
        Self::from_log(LogQuat::from_orientation(q))
    }

    /// The quaternion exp(v/2). Any length is valid; angles beyond π give w < 0.
    pub fn to_quat(self) -> DQuat {
        self.to_log().to_quat()
    }

    /// The rotation vector of the talk's half-angle log `log` (2·v): the same rotation in
    /// scipy's `rotvec` convention.
    pub fn from_log(log: LogQuat) -> Self {
        Self(log.0 * 2.0)
    }

    /// The talk's half-angle log of the same rotation (v/2).
    pub fn to_log(self) -> LogQuat {
        LogQuat(self.0 * 0.5)
    }

    /// The rotation matrix (through the quaternion).
    pub fn to_mat3(self) -> DMat3 {
        DMat3::from_quat(self.to_quat())
    }

    /// Rotation angle in radians (|v|, unbounded).
    pub fn angle(self) -> f64 {
        self.0.length()
    }

    /// Of the rotation vectors that give the same orientation as `self`, the one closest to
    /// `reference`: v + k·2π·v̂ for the best integer k (k < 0 can flip the direction, e.g. 3π/2·x
    /// becomes −π/2·x). For a zero `self` (no axis) the candidates are k·2π along the reference's
    /// own direction. This is what makes a spin past 180° (540°, ...) a continuous curve.
    pub fn nearest_equivalent(self, reference: RotVec) -> RotVec {
        let angle = self.angle();
        let axis = if angle > 0.0 {
            self.0 / angle
        } else if reference.0 != DVec3::ZERO {
            reference.0.normalize()
        } else {
            return self;
        };
        // The candidate angles along `axis` are angle + k·2π; the closest to the reference's
        // projection on the axis is also the closest in 3D (the perpendicular part is fixed).
        let along = reference.0.dot(axis);
        let k = ((along - angle) / TAU).round();
        RotVec(axis * (angle + k * TAU))
    }
}

/// Makes a sequence of rotation vectors continuous in place: each frame is replaced by the
/// [`RotVec::nearest_equivalent`] of the previous frame's (already unwrapped) vector. Every
/// frame keeps its orientation; the first frame is unchanged.
///
/// Where no continuous curve exists it takes the smallest jump: after whole turns
/// (|v| = 2πk, k ≥ 1) a rotation passing near the identity with a new axis has every lift far
/// from the previous vector (the whole 2πk sphere is the identity), and the nearest is usually
/// on the 0 shell. docs/rotation.md has the measured case (the built-in dance's Hips).
pub fn unwrap_rotvecs(vs: &mut [RotVec]) {
    for n in 1..vs.len() {
        vs[n] = vs[n].nearest_equivalent(vs[n - 1]);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rotation::quat::{angle_between, canonical};
    use std::f64::consts::PI;

    #[test]
    fn rotvec_is_twice_the_log() {
        let v = RotVec(DVec3::new(0.3, -0.2, 0.9));
        assert_eq!(RotVec::from_log(v.to_log()), v);
        assert!((RotVec::from_quat(v.to_quat()).0 - v.0).length() < 1e-15);
    }

    #[test]
    fn a_spin_through_540_degrees_unwraps_to_a_straight_line() {
        let axis = DVec3::new(0.0, 0.6, 0.8);
        let truth: Vec<RotVec> = (0..=60)
            .map(|n| RotVec(axis * (3.0 * PI * n as f64 / 60.0)))
            .collect();
        let mut seq: Vec<RotVec> = truth
            .iter()
            .map(|v| RotVec::from_quat(v.to_quat()))
            .collect();
        unwrap_rotvecs(&mut seq);
        for (got, want) in seq.iter().zip(&truth) {
            assert!((got.0 - want.0).length() < 1e-12, "{got:?} vs {want:?}");
            assert!(angle_between(got.to_quat(), want.to_quat()) < 1e-12);
        }
    }

    #[test]
    fn canonical_quats_have_rotvec_angles_up_to_pi() {
        let q = DQuat::from_xyzw(0.5, 0.5, 0.5, -0.5);
        assert_eq!(canonical(q), -q);
        assert!((RotVec::from_quat(q).angle() - 2.0 * PI / 3.0).abs() < 1e-15);
    }
}
