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
        LogQuat::from_orientation(q).to_rotvec()
    }

    /// The quaternion exp(v/2). Any length is valid; angles beyond π give w < 0.
    pub fn to_quat(self) -> DQuat {
        self.to_log().to_quat()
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
    /// own direction. This is what makes a spin past 180° (540°, ...) a continuous curve; curves
    /// are unwrapped with [`RotVec::continue_from`], which adds a rule for the identity's
    /// neighbourhood on the 2π, 4π, ... shells, where the nearest point alone collapses them.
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

/// Relative slack (radians per radian of the previous vector's length, plus one) by which
/// [`RotVec::continue_from`] lets a lift's angle change beyond the true rotation step: round-off
/// of f64 angles, nothing more.
pub const LIFT_SLACK: f64 = 1e-9;

impl RotVec {
    /// The lift of `self`'s orientation that continues a curve whose previous (unwrapped) vector
    /// is `previous`: what [`unwrap_rotvecs`] does at every frame.
    ///
    /// The candidates are v + 2πk·v̂ (k any integer; k < 0 flips the direction, so both signs of
    /// the axis are in), for a zero `self` 2πk along `previous`'s direction. Of these, only the
    /// ones whose angle |c| differs from |previous| by at most the true rotation between the two
    /// orientations (plus [`LIFT_SLACK`]) qualify; there is always one (the candidate on
    /// `previous`'s shell, on the same side of it), and of those the nearest to `previous`
    /// wins. For small steps away from the shells |v| = 2πk this is the nearest equivalent
    /// ([`RotVec::nearest_equivalent`]); near one, where the axis of the new vector may point
    /// anywhere (a rotation close to the identity), the angle filter keeps the curve on the shell
    /// instead of letting the nearest-point rule collapse it (a 720° turn followed by a small
    /// sway about another axis stays at ≈ 4π rather than dropping to ≈ 0).
    pub fn continue_from(self, previous: RotVec) -> RotVec {
        let theta = self.angle();
        let p = previous.0;
        let big_p = p.length();
        let axis = if theta > 0.0 {
            self.0 / theta
        } else if big_p > 0.0 {
            p / big_p
        } else {
            return self;
        };
        let step = crate::rotation::quat::angle_between(previous.to_quat(), self.to_quat());
        let allowed = step + LIFT_SLACK * (1.0 + big_p);
        // Signed angles m = θ + 2πk along `axis`: the two on either side of +|p| and of −|p|
        // hold every candidate whose |m| is within π (≥ the step) of |p|.
        let mut best: Option<(f64, f64)> = None; // (squared distance to `previous`, m)
        let mut closest_angle = (f64::INFINITY, theta); // (| |m| − |p| |, m), if none qualifies
        for centre in [big_p, -big_p] {
            let k0 = ((centre - theta) / TAU).floor();
            for k in [k0, k0 + 1.0] {
                let m = theta + k * TAU;
                let jump = (m.abs() - big_p).abs();
                if jump < closest_angle.0 {
                    closest_angle = (jump, m);
                }
                if jump <= allowed {
                    let d2 = (axis * m - p).length_squared();
                    if best.is_none_or(|(b, _)| d2 < b) {
                        best = Some((d2, m));
                    }
                }
            }
        }
        RotVec(axis * best.map_or(closest_angle.1, |(_, m)| m))
    }
}

/// Makes a sequence of rotation vectors continuous in place: each frame is replaced by
/// [`RotVec::continue_from`] the previous frame's (already unwrapped) vector. Every frame keeps
/// its orientation (to round-off); the first frame is unchanged.
///
/// Guarantees: the curve's angle |v| never changes between frames by more than the true
/// rotation between them (plus [`LIFT_SLACK`]), so a spin's angle is continuous through every
/// shell |v| = 2πk, including a spin that ends near the identity at 720° and then sways (it
/// stays at ≈ 4π); a rotation about a fixed axis (or one passing straight through the identity
/// and out the other side) unwraps to a straight line.
///
/// What cannot be continuous, and is not: the *vector* when a curve on a shell k ≥ 1 passes
/// through (or very near) the identity while its axis turns. Every point of the sphere
/// |v| = 2πk is the identity, and near it the direction of v is the rotation's axis, so the
/// vector must swing across the sphere (a jump of up to 2·2πk in one frame, if the axis turns
/// that fast) while |v| stays put. The direction is also undefined for a frame exactly at the
/// identity; such a frame keeps the previous frame's direction.
pub fn unwrap_rotvecs(vs: &mut [RotVec]) {
    for n in 1..vs.len() {
        vs[n] = vs[n].continue_from(vs[n - 1]);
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
        assert_eq!(v.to_log().to_rotvec(), v);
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
