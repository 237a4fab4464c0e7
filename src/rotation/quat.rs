//! Unit quaternions: the talk's half-angle log/exp, powers, slerp/nlerp, hemispheres, distance.
//!
//! glam's `DQuat` is the quaternion type (x, y, z vector part, w scalar part; `a * b` applies `b`
//! first). The logarithm here is the talk's (D3DXQuaternionLn): for q = (u·sin θ, cos θ) with unit
//! axis u, log q = u·θ, the HALF-angle vector. It is wrapped in [`LogQuat`] so that it cannot be
//! mixed silently with the rotation vector (axis·angle = 2·log q, `rotation::RotVec`).

use glam::{DQuat, DVec3};

/// Below this angle (radians, of |v| in exp or θ in log) the sin θ / θ factors use their Taylor
/// series instead of a division. The next omitted term is θ⁶/5040 ≈ 2e-22 relative at 1e-3,
/// far below f64 resolution, while the division itself loses no accuracy above it.
pub const SMALL_ANGLE_EPS: f64 = 1e-3;

/// The talk's quaternion logarithm: the half-angle vector v with q = exp(v) = (v/|v|·sin|v|, cos|v|).
///
/// |v| is half the rotation angle. Adding, scaling and averaging these vectors is the talk's
/// "expmap" arithmetic. To get axis·angle, use `RotVec::from_log` (it doubles).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct LogQuat(pub DVec3);

/// sin θ / θ, exact in f64 for every θ ≥ 0 (Taylor series below [`SMALL_ANGLE_EPS`]).
fn sinc(theta: f64) -> f64 {
    if theta < SMALL_ANGLE_EPS {
        let t2 = theta * theta;
        1.0 - t2 / 6.0 + t2 * t2 / 120.0
    } else {
        theta.sin() / theta
    }
}

impl LogQuat {
    /// log of a unit quaternion as given (no hemisphere change): |v| = θ ∈ [0, π], where θ > π/2
    /// means w < 0, i.e. the long way round (a *rotation* of more than half a turn).
    ///
    /// θ = atan2(|xyz|, w), which stays accurate both near 0 and near π (acos(w) does not).
    /// Near 0 the factor θ / sin θ uses its Taylor series (below [`SMALL_ANGLE_EPS`]).
    /// Edge case: q = −1 (a full turn) has no defined axis; it returns (π, 0, 0).
    /// `q` should be unit; it is normalised first, so a zero quaternion gives NaN.
    pub fn from_quat(q: DQuat) -> LogQuat {
        let q = q.normalize();
        let s = q.xyz().length();
        let theta = s.atan2(q.w);
        if s == 0.0 {
            // w = ±1: the identity (zero log) or a full turn, whose axis is arbitrary.
            return LogQuat(DVec3::new(theta, 0.0, 0.0));
        }
        // θ / sin θ with sin θ = s; for small θ use the series of θ / sin θ.
        let scale = if theta < SMALL_ANGLE_EPS {
            let t2 = theta * theta;
            1.0 + t2 / 6.0 + 7.0 * t2 * t2 / 360.0
        } else {
            theta / s
        };
        LogQuat(q.xyz() * scale)
    }

    /// log of an *orientation*: the quaternion is first put in the canonical hemisphere
    /// ([`canonical`]), so |v| ≤ π/2 and q and −q give the same vector.
    pub fn from_orientation(q: DQuat) -> LogQuat {
        LogQuat::from_quat(canonical(q))
    }

    /// exp: the unit quaternion (v/|v|·sin|v|, cos|v|). Any vector is valid; |v| > π/2 gives a
    /// quaternion with w < 0. Taylor series for sin|v|/|v| below [`SMALL_ANGLE_EPS`].
    pub fn to_quat(self) -> DQuat {
        let theta = self.0.length();
        let v = self.0 * sinc(theta);
        DQuat::from_xyzw(v.x, v.y, v.z, theta.cos())
    }
}

/// The representative of ±q that scipy calls canonical: w > 0, or, when w = 0, the first
/// non-zero of x, y, z positive. Orientations compare and take logs in this hemisphere.
pub fn canonical(q: DQuat) -> DQuat {
    let key = [q.w, q.x, q.y, q.z]
        .into_iter()
        .find(|&c| c != 0.0)
        .unwrap_or(0.0);
    if key < 0.0 { -q } else { q }
}

/// q^t = exp(t·log q): the rotation scaled to t times its angle about the same axis.
/// Uses `q` as given: a quaternion with w < 0 is a rotation of more than half a turn and its
/// powers follow that long way round; pass [`canonical`]`(q)` for the short way.
pub fn pow(q: DQuat, t: f64) -> DQuat {
    LogQuat(LogQuat::from_quat(q).0 * t).to_quat()
}

/// Spherical linear interpolation along the shorter arc: a·(a⁻¹b)^t, with a⁻¹b taken in the
/// canonical hemisphere. Constant angular speed; t = 0 gives a, t = 1 gives ±b. Exact for nearly
/// equal inputs too (the log's Taylor branch replaces the usual sin-ratio division). When a and b
/// are exactly half a turn apart the arc is not unique; the canonical a⁻¹b picks one.
pub fn slerp(a: DQuat, b: DQuat, t: f64) -> DQuat {
    a * pow(canonical(a.inverse() * b), t)
}

/// Normalised linear interpolation: ((1−t)·a + t·b') / |…| with b' = ±b on a's hemisphere.
/// Cheaper than slerp, same path, but the angular speed is not constant (fastest mid-way).
pub fn nlerp(a: DQuat, b: DQuat, t: f64) -> DQuat {
    let b = if a.dot(b) < 0.0 { -b } else { b };
    (a * (1.0 - t) + b * t).normalize()
}

/// Flips quaternions in place so that each has a non-negative dot product with the one before:
/// the hemisphere continuity a quaternion curve needs before filtering or blending it. The first
/// is left as given; rotations are unchanged (q and −q are the same rotation).
pub fn unwrap_hemispheres(qs: &mut [DQuat]) {
    for n in 1..qs.len() {
        if qs[n].dot(qs[n - 1]) < 0.0 {
            qs[n] = -qs[n];
        }
    }
}

/// Angle (radians, in [0, π]) of the rotation that takes orientation `a` to `b`; the sign of
/// either quaternion is ignored. atan2 of the parts of a⁻¹b keeps full accuracy near 0, where
/// 2·acos|a·b| loses half the digits.
pub fn angle_between(a: DQuat, b: DQuat) -> f64 {
    let d = a.inverse() * b;
    2.0 * d.xyz().length().atan2(d.w.abs())
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn log_is_the_half_angle_vector() {
        let q = DQuat::from_axis_angle(DVec3::Y, 1.2);
        let v = LogQuat::from_quat(q).0;
        assert!((v - DVec3::new(0.0, 0.6, 0.0)).length() < 1e-15);
    }

    #[test]
    fn log_and_exp_are_accurate_across_the_taylor_switch_and_near_pi() {
        let axis = DVec3::new(1.0, -2.0, 0.5).normalize();
        for half in [1e-12, 1e-8, 0.999e-3, 1.001e-3, 0.3, PI / 2.0, PI - 1e-7] {
            let q = DQuat::from_axis_angle(axis, 2.0 * half);
            let v = LogQuat::from_quat(q).0;
            assert!((v - axis * half).length() <= 1e-15 * half.max(1e-300) + 1e-16);
            assert!(angle_between(LogQuat(axis * half).to_quat(), q) < 1e-15);
        }
    }

    #[test]
    fn orientation_log_ignores_the_sign() {
        let q = DQuat::from_xyzw(0.1, 0.2, -0.3, -0.9).normalize();
        assert_eq!(LogQuat::from_orientation(q), LogQuat::from_orientation(-q));
        assert!(LogQuat::from_orientation(q).0.length() <= PI / 2.0);
    }

    #[test]
    fn full_turn_logs_to_pi_along_x() {
        assert_eq!(
            LogQuat::from_quat(-DQuat::IDENTITY).0,
            DVec3::new(PI, 0.0, 0.0)
        );
        assert_eq!(LogQuat::from_quat(DQuat::IDENTITY).0, DVec3::ZERO);
    }
}
