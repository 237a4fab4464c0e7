//! Weighted averages of orientations, from the cheap approximation to the exact geodesic mean.
//!
//! All take orientations (quaternion sign ignored) and non-negative weights, not necessarily
//! normalised, and return a canonical (w ≥ 0) unit quaternion:
//! - [`weighted_nlerp`]: Σ wᵢqᵢ over hemisphere-aligned qᵢ, normalised (the talk's "rough" blend);
//! - [`log_space_mean`]: the talk's q_r·exp(Σ aᵢ log(q_r⁻¹qᵢ)) about a reference q_r;
//! - [`markley_mean`]: the chordal L2 mean (scipy's `Rotation.mean`), eigenvector of Σ wᵢqᵢqᵢᵀ;
//! - [`karcher_mean`]: the geodesic L2 (Karcher) mean, by Buss–Fillmore iteration.

use crate::rotation::euler::{Axis, EulerConvention};
use crate::rotation::quat::{LogQuat, canonical};
use glam::{DQuat, DVec3};
use nalgebra::{Matrix4, SymmetricEigen, Vector4};

crate::text::table! {
    /// Why an average could not be taken, in both languages.
    pub TEXT: Strings {
        empty: "cannot average an empty set of orientations", "姿勢が 1 つもないため平均できません";
        lengths: "{quats} orientations but {weights} weights", "姿勢が {quats} 個なのに重みが {weights} 個です";
        weights: "weights must be finite, non-negative and not all zero", "重みは有限で負でなく、すべてが 0 であってはいけません";
        quaternion: "orientation {k} is zero or not finite", "姿勢 {k} がゼロまたは有限でありません";
    }
}

/// Why an average could not be taken.
#[derive(Debug, PartialEq)]
pub enum AverageError {
    /// No orientations.
    Empty,
    /// Orientation and weight counts differ.
    LengthMismatch {
        /// Number of orientations.
        quats: usize,
        /// Number of weights.
        weights: usize,
    },
    /// A weight is negative or not finite, or all are zero.
    BadWeights,
    /// A quaternion is zero or has a non-finite component (the eigen solver would not converge).
    BadQuaternion(usize),
}

impl AverageError {
    /// What went wrong, in either language (orientations counted from 1, as the averaging
    /// demo's keys name them).
    pub fn message(&self) -> crate::text::Message {
        match self {
            AverageError::Empty => TEXT.empty.msg(),
            AverageError::LengthMismatch { quats, weights } => TEXT
                .lengths
                .msg()
                .with("quats", quats)
                .with("weights", weights),
            AverageError::BadWeights => TEXT.weights.msg(),
            AverageError::BadQuaternion(i) => TEXT.quaternion.msg().with("k", i + 1),
        }
    }
}

crate::text::error!(AverageError);

/// Unit quaternions and weights divided by their sum, after checking counts, signs and that
/// every quaternion is a usable (finite, non-zero) orientation.
fn prepare(qs: &[DQuat], weights: &[f64]) -> Result<(Vec<DQuat>, Vec<f64>), AverageError> {
    if qs.is_empty() {
        return Err(AverageError::Empty);
    }
    if let Some(i) = qs
        .iter()
        .position(|q| !q.is_finite() || q.length_squared() == 0.0)
    {
        return Err(AverageError::BadQuaternion(i));
    }
    if qs.len() != weights.len() {
        return Err(AverageError::LengthMismatch {
            quats: qs.len(),
            weights: weights.len(),
        });
    }
    if weights.iter().any(|w| !w.is_finite() || *w < 0.0) {
        return Err(AverageError::BadWeights);
    }
    let total: f64 = weights.iter().sum();
    if total <= 0.0 {
        return Err(AverageError::BadWeights);
    }
    Ok((
        qs.iter().map(|q| q.normalize()).collect(),
        weights.iter().map(|w| w / total).collect(),
    ))
}

/// Σ wᵢ·log(canonical(base⁻¹qᵢ)) with normalised weights: the weighted mean tangent vector at
/// `base` (half-angle units), the step every log-space method takes.
fn mean_log_about(base: DQuat, qs: &[DQuat], weights: &[f64]) -> DVec3 {
    qs.iter()
        .zip(weights)
        .map(|(q, w)| LogQuat::from_orientation(base.inverse() * *q).0 * *w)
        .sum()
}

/// Normalised weighted sum of the quaternions, each first flipped onto the hemisphere of the
/// first one. Cheap and good for nearby orientations; biased when they spread (it is the
/// chordal mean only to first order). Errors: empty input, length mismatch, bad weights; an
/// exactly cancelling sum (possible only for orientations half a turn apart) also gives
/// [`AverageError::BadWeights`] since no direction is defined.
pub fn weighted_nlerp(qs: &[DQuat], weights: &[f64]) -> Result<DQuat, AverageError> {
    let (qs, w) = prepare(qs, weights)?;
    let first = qs[0];
    let sum: DQuat = qs
        .iter()
        .zip(&w)
        .map(|(q, w)| if q.dot(first) < 0.0 { -*q } else { *q } * *w)
        .fold(DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0), |a, b| a + b);
    let length = sum.length();
    if length > 0.0 && length.is_finite() {
        Ok(canonical(sum / length))
    } else {
        Err(AverageError::BadWeights)
    }
}

/// The talk's blend in log space about a reference: q_r·exp(Σ aᵢ·log(q_r⁻¹qᵢ)), with the aᵢ the
/// weights divided by their sum and each q_r⁻¹qᵢ taken in the canonical hemisphere. With q_r one
/// of the inputs this is the talk's q1·exp{a1·log(q1⁻¹q2) + ...}. Exact when all inputs share an
/// axis through q_r; otherwise one step of the Karcher iteration from q_r.
pub fn log_space_mean(
    reference: DQuat,
    qs: &[DQuat],
    weights: &[f64],
) -> Result<DQuat, AverageError> {
    let (qs, w) = prepare(qs, weights)?;
    Ok(canonical(
        reference * LogQuat(mean_log_about(reference, &qs, &w)).to_quat(),
    ))
}

/// Markley's mean: the unit eigenvector of M = Σ wᵢ qᵢqᵢᵀ (4×4, symmetric) with the largest
/// eigenvalue, which minimises Σ wᵢ‖R(q) − R(qᵢ)‖²_F (the chordal L2 mean; scipy's
/// `Rotation.mean`). Sign-free, no reference needed. When the two largest eigenvalues tie
/// (e.g. two orientations half a turn apart, equally weighted) the mean is not unique and one of
/// them is returned.
pub fn markley_mean(qs: &[DQuat], weights: &[f64]) -> Result<DQuat, AverageError> {
    let (qs, w) = prepare(qs, weights)?;
    let m: Matrix4<f64> = qs
        .iter()
        .zip(&w)
        .map(|(q, w)| {
            let v = Vector4::new(q.x, q.y, q.z, q.w);
            v * v.transpose() * *w
        })
        .sum();
    let eigen = SymmetricEigen::new(m);
    let best = eigen.eigenvalues.imax();
    let v = eigen.eigenvectors.column(best);
    Ok(canonical(
        DQuat::from_xyzw(v[0], v[1], v[2], v[3]).normalize(),
    ))
}

/// Stop the Karcher iteration when the update's rotation angle is below this many radians.
/// At 1e-12 the mean is converged to near f64 resolution (the iteration converges linearly,
/// fast for clustered inputs), while staying above the round-off floor of the tangent sum.
pub const KARCHER_TOL: f64 = 1e-12;

/// At most this many Karcher iterations. Measured from the Markley start, 6 inputs within
/// 0.1 / 0.5 / 1.0 / 1.5 rad of the identity needed at most 3 / 5 / 8 / 11 iterations.
pub const KARCHER_MAX_ITERATIONS: usize = 100;

/// The result of [`karcher_mean`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct KarcherMean {
    /// Canonical unit quaternion.
    pub mean: DQuat,
    /// Updates taken (0 if the starting point was already stationary).
    pub iterations: usize,
    /// True if the last update was below [`KARCHER_TOL`]; false if it hit
    /// [`KARCHER_MAX_ITERATIONS`] (inputs spread over more than a hemisphere can do this).
    pub converged: bool,
}

/// The weighted Karcher (geodesic L2, Riemannian) mean: the m minimising Σ wᵢ·angle(m, qᵢ)²,
/// found as Buss & Fillmore (2001) do: start at the Markley mean, then repeat
/// m ← m·exp(Σ wᵢ·log(canonical(m⁻¹qᵢ))) until the update rotates by less than [`KARCHER_TOL`]
/// radians, at most [`KARCHER_MAX_ITERATIONS`] times. At the answer Σ wᵢ·log(m⁻¹qᵢ) = 0.
/// Unique when the inputs lie within a ball of radius less than a quarter turn.
pub fn karcher_mean(qs: &[DQuat], weights: &[f64]) -> Result<KarcherMean, AverageError> {
    let (qs, w) = prepare(qs, weights)?;
    let mut mean = markley_mean(&qs, &w)?;
    for iterations in 0..KARCHER_MAX_ITERATIONS {
        let step = mean_log_about(mean, &qs, &w);
        // |step| is the half angle, so the update rotates by 2·|step|.
        if 2.0 * step.length() < KARCHER_TOL {
            return Ok(KarcherMean {
                mean,
                iterations,
                converged: true,
            });
        }
        mean = canonical((mean * LogQuat(step).to_quat()).normalize());
    }
    Ok(KarcherMean {
        mean,
        iterations: KARCHER_MAX_ITERATIONS,
        converged: false,
    })
}

/// Indexes of [`PRESETS`] by name.
pub const PRESET_CENTRAL: usize = 0;
/// The widely spread preset.
pub const PRESET_SPREAD: usize = 1;
/// The moderate preset.
pub const PRESET_MODERATE: usize = 2;
/// The close preset.
pub const PRESET_CLOSE: usize = 3;

/// A named set of key orientations with weights: the averaging demo's presets, which
/// `kaiten claims` also measures.
#[derive(Clone, Copy, Debug)]
pub struct KeySet {
    /// What the demo's button says.
    pub name: &'static str,
    /// Each key as intrinsic XYZ Euler angles in degrees, with its weight.
    pub keys_xyz_deg: &'static [([f64; 3], f64)],
}

impl KeySet {
    /// The keys as quaternions, and their weights.
    pub fn keys_and_weights(&self) -> (Vec<DQuat>, Vec<f64>) {
        let xyz = EulerConvention::intrinsic([Axis::X, Axis::Y, Axis::Z]);
        self.keys_xyz_deg
            .iter()
            .map(|(deg, w)| {
                (
                    xyz.to_quat(DVec3::from_array(*deg).map(f64::to_radians)),
                    *w,
                )
            })
            .unzip()
    }
}

/// The averaging demo's presets, in the order its P key steps through them: first what it
/// opens with, key 1 central among the others (near their Karcher mean, where one log-space
/// step about it is close to exact and the talk's form wins), then the widely spread one (key 1
/// far from the mean: the cheap methods visibly drift and the weighted sum comes closer), then
/// the moderate and the close ones (key 1, the identity, at a corner).
pub const PRESETS: [KeySet; 4] = [
    KeySet {
        name: "key 1 central (4 keys)",
        keys_xyz_deg: &[
            ([40.0, 30.0, -10.0], 1.0),
            ([0.0, 80.0, -30.0], 1.0),
            ([100.0, 0.0, 30.0], 1.0),
            ([-30.0, 60.0, 10.0], 1.0),
        ],
    },
    KeySet {
        name: "widely spread (5 keys)",
        keys_xyz_deg: &[
            ([0.0, 0.0, 0.0], 1.0),
            ([150.0, 10.0, 0.0], 1.0),
            ([20.0, 80.0, 100.0], 0.6),
            ([-90.0, -40.0, 160.0], 0.8),
            ([40.0, -70.0, -120.0], 0.5),
        ],
    },
    KeySet {
        name: "moderate (3 keys)",
        keys_xyz_deg: &[
            ([0.0, 0.0, 0.0], 1.0),
            ([60.0, 20.0, 0.0], 1.0),
            ([10.0, 70.0, 40.0], 1.0),
        ],
    },
    KeySet {
        name: "close (3 keys)",
        keys_xyz_deg: &[
            ([0.0, 0.0, 0.0], 1.0),
            ([15.0, 5.0, 0.0], 1.0),
            ([5.0, 15.0, 10.0], 1.0),
        ],
    },
];

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rotation::quat::angle_between;

    fn about_z(angle: f64) -> DQuat {
        DQuat::from_rotation_z(angle)
    }

    #[test]
    fn means_of_rotations_about_one_axis_are_the_weighted_angle() {
        // About one axis the geodesic mean is the weighted mean angle, exactly.
        let qs = [about_z(0.1), -about_z(0.5), about_z(0.9)];
        let w = [1.0, 2.0, 1.0];
        let want = about_z(0.5);
        let k = karcher_mean(&qs, &w).expect("valid input");
        assert!(k.converged);
        assert!(angle_between(k.mean, want) < 1e-12);
        let l = log_space_mean(qs[0], &qs, &w).expect("valid input");
        assert!(angle_between(l, want) < 1e-12);
        // nlerp and Markley are symmetric here too, so they also land on 0.5.
        assert!(angle_between(weighted_nlerp(&qs, &w).expect("valid"), want) < 1e-12);
        assert!(angle_between(markley_mean(&qs, &w).expect("valid"), want) < 1e-12);
    }

    #[test]
    fn bad_inputs_are_errors() {
        assert_eq!(markley_mean(&[], &[]), Err(AverageError::Empty));
        assert_eq!(
            karcher_mean(&[DQuat::IDENTITY], &[1.0, 2.0]).map(|k| k.mean),
            Err(AverageError::LengthMismatch {
                quats: 1,
                weights: 2
            })
        );
        assert_eq!(
            weighted_nlerp(&[DQuat::IDENTITY], &[-1.0]),
            Err(AverageError::BadWeights)
        );
        assert_eq!(
            log_space_mean(DQuat::IDENTITY, &[DQuat::IDENTITY], &[0.0]),
            Err(AverageError::BadWeights)
        );
        let nan = DQuat::from_xyzw(f64::NAN, 0.0, 0.0, 1.0);
        assert_eq!(
            markley_mean(&[DQuat::IDENTITY, nan], &[1.0, 1.0]),
            Err(AverageError::BadQuaternion(1))
        );
    }
}
