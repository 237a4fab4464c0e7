//! Interpolation of two orientations in each representation, and the expmap-addition
//! approximation of composition. Slerp and nlerp live in [`crate::rotation::quat`]; these are
//! the alternatives the talk compares them with. Every function returns a unit quaternion so
//! that results can be compared directly (e.g. by [`crate::rotation::quat::angle_between`]).

use crate::rotation::euler::{EulerConvention, unwrap_sequence};
use crate::rotation::quat::{LogQuat, angle_between, canonical, slerp};
use crate::rotation::rotvec::RotVec;
use glam::{DQuat, DVec3};

/// Linear interpolation of Euler triples (radians, convention `conv`), then built as a rotation:
/// what a curve editor does between two keys. The triples are used as given, so unwrap a
/// sequence first ([`crate::rotation::unwrap_sequence`]); the path is not a great arc and its
/// speed is not constant.
pub fn lerp_euler(conv: EulerConvention, a: DVec3, b: DVec3, t: f64) -> DQuat {
    conv.to_quat(a.lerp(b, t))
}

/// The Euler triples of keys `a` and `b` in `conv`, made continuous with [`unwrap_sequence`]:
/// what a curve editor holding these two keys interpolates with [`lerp_euler`].
pub fn euler_keys(conv: EulerConvention, a: DQuat, b: DQuat) -> [DVec3; 2] {
    let mut e = [a, b].map(|q| conv.extract(q).angles);
    unwrap_sequence(conv, &mut e);
    e
}

/// Linear interpolation of rotation vectors (the talk's "linear expmap"): exp of
/// (1−t)·v_a + t·v_b, with v_b first moved to the equivalent nearest v_a
/// ([`RotVec::nearest_equivalent`]) so that the path does not go the long way round when the two
/// orientations straddle the half-turn boundary. Exact (equal to slerp) when a and b share an
/// axis through the identity; approximate otherwise.
pub fn lerp_expmap(a: DQuat, b: DQuat, t: f64) -> DQuat {
    let va = RotVec::from_quat(a);
    let vb = RotVec::from_quat(b).nearest_equivalent(va);
    RotVec(va.0.lerp(vb.0, t)).to_quat()
}

/// Linear interpolation in log space about a reference q_r:
/// q_r·exp((1−t)·log(q_r⁻¹a) + t·log(q_r⁻¹b)), relative rotations in the canonical hemisphere.
/// Exact (equal to slerp) when q_r = a or q_r = b; accurate whenever a and b are near q_r, which
/// is why blending about a reference pose beats blending about the identity.
pub fn lerp_log_about(reference: DQuat, a: DQuat, b: DQuat, t: f64) -> DQuat {
    let inv = reference.inverse();
    let la = LogQuat::from_orientation(inv * a).0;
    let lb = LogQuat::from_orientation(inv * b).0;
    reference * LogQuat(la.lerp(lb, t)).to_quat()
}

/// The talk's approximate composition by addition: exp(log q0 + log q1) (orientation logs).
/// Order-independent, unlike q0·q1; exact when the two share an axis; the error grows with the
/// angles and with the angle between the axes (see [`expmap_add_error`]).
pub fn expmap_add(q0: DQuat, q1: DQuat) -> DQuat {
    let sum = LogQuat::from_orientation(q0).0 + LogQuat::from_orientation(q1).0;
    canonical(LogQuat(sum).to_quat())
}

/// Angle in radians between [`expmap_add`]`(q0, q1)` and the exact composition q0·q1.
pub fn expmap_add_error(q0: DQuat, q1: DQuat) -> f64 {
    angle_between(expmap_add(q0, q1), q0 * q1)
}

/// The angle of `q` from the nearest point of the slerp arc from `a` to `b`: a coarse scan of
/// the arc, then a golden-section search around the best sample (to about 1e-10 in s).
pub fn distance_to_arc(q: DQuat, a: DQuat, b: DQuat) -> f64 {
    const COARSE: usize = 64;
    let d = |s: f64| angle_between(q, slerp(a, b, s));
    let best = (0..=COARSE)
        .min_by(|&i, &j| d(i as f64 / COARSE as f64).total_cmp(&d(j as f64 / COARSE as f64)))
        .unwrap_or(0);
    let (mut lo, mut hi) = (
        (best as f64 - 1.0).max(0.0) / COARSE as f64,
        (best as f64 + 1.0).min(COARSE as f64) / COARSE as f64,
    );
    let ratio = (5f64.sqrt() - 1.0) / 2.0;
    for _ in 0..48 {
        let m1 = hi - ratio * (hi - lo);
        let m2 = lo + ratio * (hi - lo);
        if d(m1) < d(m2) {
            hi = m2;
        } else {
            lo = m1;
        }
    }
    d((lo + hi) / 2.0)
}

/// Largest angle (radians) between `path(t)` and the nearest point of the slerp arc from `a` to
/// `b`, over `samples + 1` values of t in [0, 1]: 0 for any path that stays on the great arc,
/// however it is timed.
pub fn max_distance_to_arc(path: impl Fn(f64) -> DQuat, a: DQuat, b: DQuat, samples: usize) -> f64 {
    (0..=samples)
        .map(|i| distance_to_arc(path(i as f64 / samples as f64), a, b))
        .fold(0.0, f64::max)
}

/// Angular speed of `path` along t (radians per unit t), at the midpoints of `steps` equal
/// steps of [0, 1]: (t, speed) pairs. Constant (the keys' angle) for slerp.
pub fn angular_speeds(path: impl Fn(f64) -> DQuat, steps: usize) -> Vec<[f64; 2]> {
    let dt = 1.0 / steps as f64;
    (0..steps)
        .map(|i| {
            let t = i as f64 * dt;
            [t + dt / 2.0, angle_between(path(t), path(t + dt)) / dt]
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn expmap_addition_is_exact_on_one_axis_and_not_across_axes() {
        let a = DQuat::from_rotation_x(0.4);
        assert!(expmap_add_error(a, DQuat::from_rotation_x(0.7)) < 1e-15);
        let small = expmap_add_error(DQuat::from_rotation_x(0.1), DQuat::from_rotation_y(0.1));
        let large = expmap_add_error(DQuat::from_rotation_x(1.0), DQuat::from_rotation_y(1.0));
        // Second order: the error is about |a×b|/2 in rotation angle, 0.005 and ~0.5 here.
        assert!(small > 1e-3 && small < 1e-2, "{small}");
        assert!(large > 10.0 * small, "{large}");
    }

    #[test]
    fn log_space_about_an_endpoint_is_slerp() {
        let a = DQuat::from_xyzw(0.2, 0.4, -0.1, 0.9).normalize();
        let b = DQuat::from_xyzw(-0.5, 0.1, 0.3, 0.8).normalize();
        for t in [0.0, 0.3, 0.5, 1.0] {
            assert!(angle_between(lerp_log_about(a, a, b, t), slerp(a, b, t)) < 1e-12);
        }
    }

    #[test]
    fn linear_expmap_takes_the_short_way_across_the_half_turn() {
        // Both just under/over half a turn about z: 1e-3 rad apart as orientations.
        let a = DQuat::from_rotation_z(std::f64::consts::PI - 5e-4);
        let b = DQuat::from_rotation_z(std::f64::consts::PI + 5e-4);
        let mid = lerp_expmap(a, b, 0.5);
        assert!(angle_between(mid, DQuat::from_rotation_z(std::f64::consts::PI)) < 1e-12);
    }
}
