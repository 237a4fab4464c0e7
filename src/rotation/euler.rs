//! Euler angles in all 24 conventions (12 axis orders, each intrinsic or extrinsic): building a
//! rotation, extracting angles exactly as scipy's `Rotation.as_euler` does (same ranges, same
//! gimbal-lock rule), and unwrapping a sequence of triples into a continuous curve.

use glam::{DQuat, DVec3};
use std::f64::consts::{FRAC_PI_2, PI, TAU};
use std::fmt;
use std::str::FromStr;

/// One of the three coordinate axes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Axis {
    X,
    Y,
    Z,
}

impl Axis {
    /// The axis as a unit vector.
    pub fn unit(self) -> DVec3 {
        match self {
            Axis::X => DVec3::X,
            Axis::Y => DVec3::Y,
            Axis::Z => DVec3::Z,
        }
    }

    /// 0, 1, 2 for X, Y, Z.
    pub fn index(self) -> usize {
        self as usize
    }

    /// Upper-case letter of the axis.
    pub fn letter(self) -> char {
        ['X', 'Y', 'Z'][self.index()]
    }

    /// Parses `x`/`X`, `y`/`Y`, `z`/`Z`.
    pub fn from_letter(c: char) -> Option<Axis> {
        match c.to_ascii_uppercase() {
            'X' => Some(Axis::X),
            'Y' => Some(Axis::Y),
            'Z' => Some(Axis::Z),
            _ => None,
        }
    }
}

/// An Euler convention: three axes in the order the angles are given, intrinsic or extrinsic.
///
/// Named as scipy names them: `"ZXY"` is intrinsic (R = Rz(a)·Rx(b)·Ry(c)), `"zxy"` is extrinsic
/// (R = Ry(c)·Rx(b)·Rz(a)). Consecutive axes differ; `ZXZ`-style orders are the proper ones.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct EulerConvention {
    /// The axes, in the order of the angles.
    pub axes: [Axis; 3],
    /// True for intrinsic (rotating-frame) conventions, false for extrinsic (fixed-frame) ones.
    pub intrinsic: bool,
}

/// Why a convention name was rejected.
#[derive(Debug, thiserror::Error, PartialEq, Eq)]
#[error(
    "bad Euler convention {0:?}: expected three axis letters with no two consecutive alike, all upper case (intrinsic, e.g. ZXY) or all lower case (extrinsic, e.g. zxy)"
)]
pub struct ParseConventionError(pub String);

/// Below this angle (degrees) between the turning axes of the first and third angle
/// ([`EulerConvention::outer_axes_angle_deg`]) a pose counts as near gimbal lock: the
/// playground's lock indicator (the gizmo's highlight threshold, |cos| > 0.995) and the
/// gimbal-lock claim of `kaiten claims`.
pub const LOCK_WARN_DEG: f64 = 5.73;

/// Angles extracted from a rotation, with the gimbal-lock flag.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EulerAngles {
    /// Radians, in the order of the convention's axes. Ranges as scipy: first and third in
    /// [-π, π]; the middle one in [-π/2, π/2] for Tait–Bryan orders and [0, π] for proper ones.
    pub angles: DVec3,
    /// True when the middle angle is within [`GIMBAL_LOCK_EPS`] of a singular value (±π/2 for
    /// Tait–Bryan, 0 or π for proper orders): then only the sum or difference of the first and
    /// third angles is defined, and the third angle is set to 0 (scipy does the same).
    pub gimbal_lock: bool,
}

/// Distance (radians) of the middle angle's internal form from 0 or π under which extraction
/// reports gimbal lock; the value scipy uses (1e-7), so the oracle's flags match ours.
pub const GIMBAL_LOCK_EPS: f64 = 1e-7;

impl EulerConvention {
    /// All 24 conventions: the 12 orders intrinsic (upper case), then the same 12 extrinsic.
    pub const ALL: [EulerConvention; 24] = {
        use Axis::{X, Y, Z};
        const ORDERS: [[Axis; 3]; 12] = [
            [X, Y, Z],
            [X, Z, Y],
            [Y, X, Z],
            [Y, Z, X],
            [Z, X, Y],
            [Z, Y, X],
            [X, Y, X],
            [X, Z, X],
            [Y, X, Y],
            [Y, Z, Y],
            [Z, X, Z],
            [Z, Y, Z],
        ];
        let mut all = [EulerConvention::intrinsic([X, Y, Z]); 24];
        let mut n = 0;
        while n < 12 {
            all[n] = EulerConvention::intrinsic(ORDERS[n]);
            all[n + 12] = EulerConvention::extrinsic(ORDERS[n]);
            n += 1;
        }
        all
    };

    /// Intrinsic convention from its three axes.
    pub const fn intrinsic(axes: [Axis; 3]) -> Self {
        Self {
            axes,
            intrinsic: true,
        }
    }

    /// Extrinsic convention from its three axes.
    pub const fn extrinsic(axes: [Axis; 3]) -> Self {
        Self {
            axes,
            intrinsic: false,
        }
    }

    /// True for the six proper (symmetric, e.g. `ZXZ`) orders, false for Tait–Bryan ones.
    pub fn is_proper(self) -> bool {
        self.axes[0] == self.axes[2]
    }

    /// The rotation given by `angles` (radians, in the order of `axes`), as a unit quaternion.
    pub fn to_quat(self, angles: DVec3) -> DQuat {
        let q = |i: usize| DQuat::from_axis_angle(self.axes[i].unit(), angles[i]);
        if self.intrinsic {
            q(0) * q(1) * q(2)
        } else {
            q(2) * q(1) * q(0)
        }
    }

    /// The world-space axis about which a small change of angle `k` turns the rotation at
    /// `angles` (numerically, through the convention's own composition, as a rotation vector
    /// per radian): the playground's slider axes, and the gimbal-lock claim's.
    pub fn turning_axis(self, angles: DVec3, k: usize) -> DVec3 {
        const H: f64 = 1e-6;
        let mut moved = angles;
        moved[k] += H;
        let dq = self.to_quat(moved) * self.to_quat(angles).inverse();
        crate::rotation::rotvec::RotVec::from_quat(dq).0 / H
    }

    /// Angle in degrees between the lines of the turning axes of the first and third angle at
    /// `angles`: 0 at gimbal lock, where both turn the same way and a degree of freedom is lost.
    pub fn outer_axes_angle_deg(self, angles: DVec3) -> f64 {
        let (a, b) = (self.turning_axis(angles, 0), self.turning_axis(angles, 2));
        let cos = (a.dot(b).abs() / (a.length() * b.length())).min(1.0);
        cos.acos().to_degrees()
    }

    /// The angles of rotation `q` in this convention, as scipy's `as_euler` returns them.
    ///
    /// This is the quaternion-based algorithm of Bernardes & Viollet (2022), the one scipy uses,
    /// transcribed step by step so that ranges, branch choices and the gimbal-lock rule match.
    /// `q` need not be unit (it is normalised first) nor in any hemisphere: q and −q give the
    /// same angles. A zero quaternion gives NaN angles. At gimbal lock (see [`EulerAngles`]) the
    /// third angle is 0 and the first carries the whole free rotation.
    pub fn extract(self, q: DQuat) -> EulerAngles {
        let q = q.normalize();
        let quat = [q.x, q.y, q.z, q.w];
        let extrinsic = !self.intrinsic;
        // The algorithm is written for extrinsic sequences; an intrinsic sequence is the
        // extrinsic one with the axes (and so the angles) reversed.
        let seq = if extrinsic {
            self.axes
        } else {
            [self.axes[2], self.axes[1], self.axes[0]]
        };
        let (i, j) = (seq[0].index(), seq[1].index());
        let symmetric = self.is_proper();
        // For proper orders the algorithm works with the axis missing from the sequence.
        let k = if symmetric { 3 - i - j } else { seq[2].index() };
        // +1 for an even permutation (i, j, k) of (0, 1, 2), −1 for an odd one.
        let sign = [(0, 1), (1, 2), (2, 0)].contains(&(i, j)) as i32 as f64 * 2.0 - 1.0;
        let (a, b, c, d) = if symmetric {
            (quat[3], quat[i], quat[j], quat[k] * sign)
        } else {
            (
                quat[3] - quat[j],
                quat[i] + quat[k] * sign,
                quat[j] + quat[3],
                quat[k] * sign - quat[i],
            )
        };

        let mut angles = [0.0; 3];
        angles[1] = 2.0 * c.hypot(d).atan2(a.hypot(b));
        let near_zero = angles[1].abs() <= GIMBAL_LOCK_EPS;
        let near_pi = (angles[1] - PI).abs() <= GIMBAL_LOCK_EPS;
        let gimbal_lock = near_zero || near_pi;
        let half_sum = b.atan2(a);
        let half_diff = d.atan2(c);
        let (first, third) = if extrinsic { (0, 2) } else { (2, 0) };
        if !gimbal_lock {
            angles[first] = half_sum - half_diff;
            angles[third] = half_sum + half_diff;
        } else if near_zero {
            angles[0] = 2.0 * half_sum;
        } else {
            angles[0] = 2.0 * half_diff * if extrinsic { -1.0 } else { 1.0 };
        }
        if !symmetric {
            angles[third] *= sign;
            angles[1] -= FRAC_PI_2;
        }
        for angle in &mut angles {
            // One wrap suffices: every angle above lies in (−2π, 2π).
            if *angle < -PI {
                *angle += TAU;
            } else if *angle > PI {
                *angle -= TAU;
            }
        }
        EulerAngles {
            angles: DVec3::from_array(angles),
            gimbal_lock,
        }
    }

    /// The other triple giving the same rotation: (a+π, π−b, c+π) for Tait–Bryan orders and
    /// (a+π, −b, c+π) for proper ones (not wrapped into any range).
    ///
    /// Why it holds: conjugating by a half turn about axis i negates the angle about a
    /// perpendicular axis j, and two half turns about perpendicular axes make a half turn about
    /// the third, so R_i(π)·R_j(π−b)·R_k(π) = R_j(b) and R_i(π)·R_j(−b)·R_i(π) = R_j(b).
    pub fn second_solution(self, angles: DVec3) -> DVec3 {
        let middle = if self.is_proper() {
            -angles.y
        } else {
            PI - angles.y
        };
        DVec3::new(angles.x + PI, middle, angles.z + PI)
    }
}

/// `x` plus the multiple of 2π that brings it closest to `reference`.
fn nearest_turn(x: f64, reference: f64) -> f64 {
    x + ((reference - x) / TAU).round() * TAU
}

/// Makes a sequence of Euler triples (one per frame, radians, convention `conv`) continuous in
/// place, without changing any frame's rotation: the orientation-vs-rotation fix for curves.
///
/// Like Blender's Euler filter, in two passes over the frames:
/// 1. branch: each frame takes whichever of its two solutions (itself or
///    [`EulerConvention::second_solution`]) is closer to the previous frame's, distances measured
///    with each angle difference wrapped into [−π, π] (so the choice ignores whole turns);
/// 2. turns: each angle then gets the multiple of 2π (±360°, ±720°, ...) that brings it
///    closest to the previous frame's value.
///
/// Ties keep the frame as given. At gimbal lock only the sum (or difference) of the first and
/// third angles is defined; this filter does not redistribute it, so a curve passing exactly
/// through gimbal lock can keep a jump in those two angles (the rotation is still continuous).
pub fn unwrap_sequence(conv: EulerConvention, angles: &mut [DVec3]) {
    let wrapped_distance = |a: DVec3, b: DVec3| -> f64 {
        (0..3)
            .map(|n| {
                let d = a[n] - b[n];
                (d - (d / TAU).round() * TAU).powi(2)
            })
            .sum()
    };
    for n in 1..angles.len() {
        let previous = angles[n - 1];
        let other = conv.second_solution(angles[n]);
        if wrapped_distance(other, previous) < wrapped_distance(angles[n], previous) {
            angles[n] = other;
        }
    }
    for n in 1..angles.len() {
        let previous = angles[n - 1];
        let current = &mut angles[n];
        for axis in 0..3 {
            current[axis] = nearest_turn(current[axis], previous[axis]);
        }
    }
}

impl FromStr for EulerConvention {
    type Err = ParseConventionError;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let err = || ParseConventionError(s.to_string());
        let chars: Vec<char> = s.chars().collect();
        if chars.len() != 3 {
            return Err(err());
        }
        let intrinsic = if chars.iter().all(|c| c.is_ascii_uppercase()) {
            true
        } else if chars.iter().all(|c| c.is_ascii_lowercase()) {
            false
        } else {
            return Err(err());
        };
        let mut axes = [Axis::X; 3];
        for (slot, &c) in axes.iter_mut().zip(&chars) {
            *slot = Axis::from_letter(c).ok_or_else(err)?;
        }
        if axes[0] == axes[1] || axes[1] == axes[2] {
            return Err(err());
        }
        Ok(Self { axes, intrinsic })
    }
}

impl fmt::Display for EulerConvention {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for a in self.axes {
            let c = a.letter();
            let c = if self.intrinsic {
                c
            } else {
                c.to_ascii_lowercase()
            };
            write!(f, "{c}")?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Angle of the rotation taking `a` to `b` (radians; sign of the quaternions ignored).
    /// atan2 of the vector and scalar parts stays accurate near 0, where acos(dot) does not.
    fn angle_between(a: DQuat, b: DQuat) -> f64 {
        let d = a.inverse() * b;
        2.0 * d.xyz().length().atan2(d.w.abs())
    }

    #[test]
    fn all_lists_24_distinct_conventions_that_parse_back() {
        let names: std::collections::HashSet<String> =
            EulerConvention::ALL.iter().map(|c| c.to_string()).collect();
        assert_eq!(names.len(), 24);
        for conv in EulerConvention::ALL {
            assert_eq!(conv.to_string().parse::<EulerConvention>(), Ok(conv));
        }
    }

    #[test]
    fn extract_then_build_gives_back_the_rotation_in_every_convention() {
        let q = DQuat::from_xyzw(0.3, -0.5, 0.2, 0.7).normalize();
        for conv in EulerConvention::ALL {
            let e = conv.extract(q);
            assert!(!e.gimbal_lock, "{conv}");
            assert!(angle_between(conv.to_quat(e.angles), q) < 1e-12, "{conv}");
            let other = conv.second_solution(e.angles);
            assert!(angle_between(conv.to_quat(other), q) < 1e-12, "{conv}");
        }
    }

    #[test]
    fn gimbal_lock_sets_third_angle_to_zero_and_keeps_the_rotation() {
        for conv in EulerConvention::ALL {
            let middle = if conv.is_proper() { PI } else { FRAC_PI_2 };
            let q = conv.to_quat(DVec3::new(0.4, middle, -0.9));
            let e = conv.extract(q);
            assert!(e.gimbal_lock, "{conv}");
            assert_eq!(e.angles.z, 0.0, "{conv}");
            assert!(angle_between(conv.to_quat(e.angles), q) < 1e-12, "{conv}");
        }
    }

    #[test]
    fn unwrap_removes_wraps_and_branch_flips() {
        let conv: EulerConvention = "ZXY".parse().expect("valid");
        // A spin about the first axis through ±180°, with one frame on the other branch.
        let original: Vec<DVec3> = (0..40)
            .map(|n| DVec3::new(-3.0 + 0.3 * n as f64, 0.2, 0.1))
            .collect();
        let mut seq: Vec<DVec3> = original
            .iter()
            .map(|&a| conv.extract(conv.to_quat(a)).angles)
            .collect();
        seq[20] = conv.second_solution(seq[20]);
        unwrap_sequence(conv, &mut seq);
        for (got, want) in seq.iter().zip(&original) {
            assert!((*got - *want).abs().max_element() < 1e-9, "{got} vs {want}");
        }
    }
}
