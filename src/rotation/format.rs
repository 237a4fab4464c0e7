//! The six textual forms of a rotation (`kaiten convert`'s FORMATs, and numeric readouts):
//! each is a fixed count of numbers that decodes to a unit quaternion and encodes back.
//!
//! Forms hold *orientations* here: decoding a 540° rotation vector and encoding it again gives
//! its 180° equivalent (sequences that must keep whole turns use the unwrapping functions).

use crate::rotation::axis_angle::{AxisAngle, BadAxis};
use crate::rotation::euler::{EulerConvention, ParseConventionError};
use crate::rotation::quat::{LogQuat, canonical};
use crate::rotation::rotvec::RotVec;
use glam::{DMat3, DQuat, DVec3};
use std::fmt;
use std::str::FromStr;

/// One of the forms, named as on the command line.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// `quat`: x y z w, scalar last; normalised on decode, encoded with w ≥ 0 ([`canonical`]).
    Quat,
    /// `matrix`: 9 numbers, row-major; must be orthonormal within [`MATRIX_TOL`] with det +1.
    Matrix,
    /// `euler:ORDER`: three angles in a scipy-named convention; encoded as scipy's `as_euler`.
    Euler(EulerConvention),
    /// `axis-angle`: ax ay az angle; the axis is normalised on decode, the angle encoded in [0, π].
    AxisAngle,
    /// `rotvec`: the rotation vector axis·angle (scipy's rotvec).
    RotVec,
    /// `logquat`: the talk's half-angle quaternion log, axis·angle/2.
    LogQuat,
}

/// Largest |MᵀM − I| entry accepted for a decoded matrix: loose enough for matrices printed with
/// 7 significant digits, tight enough that a scaled or sheared matrix is rejected, not "fixed".
pub const MATRIX_TOL: f64 = 1e-6;

/// Largest angle accepted on decode, in radians (about 159,000 turns): an Euler angle, the
/// axis-angle angle, the length of a rotation vector or of a quaternion log. f64 still keeps such
/// an angle to about 1e-10 rad; far beyond it (1e308) no fraction of a turn survives and the
/// length itself overflows, so the decode refuses rather than print NaN.
pub const MAX_ANGLE_RAD: f64 = 1e6;

/// Why a format name was rejected.
#[derive(Debug, thiserror::Error, PartialEq, Eq)]
pub enum ParseFormatError {
    /// Not one of the names.
    #[error(
        "unknown format {0:?}: expected quat, matrix, euler:ORDER (e.g. euler:ZXY), axis-angle, rotvec or logquat"
    )]
    Unknown(String),
    /// `euler:` with a bad ORDER.
    #[error(transparent)]
    Convention(#[from] ParseConventionError),
}

/// Why numbers could not be decoded as a rotation.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum DecodeError {
    /// Wrong count of numbers for the form.
    #[error("{format} needs {expected} numbers, found {found}")]
    Count {
        /// The form.
        format: Format,
        /// Numbers it needs.
        expected: usize,
        /// Numbers given.
        found: usize,
    },
    /// A number is NaN or infinite.
    #[error("{0} is not a finite number")]
    NonFinite(f64),
    /// All four quaternion components are zero.
    #[error("quaternion has zero length")]
    ZeroQuaternion,
    /// The 3×3 numbers are not a rotation.
    #[error(
        "not a rotation matrix: |MᵀM − I| = {error:e}, det = {det} (need orthonormal within 1e-6 and det +1)"
    )]
    NotRotationMatrix {
        /// Largest entry of |MᵀM − I|.
        error: f64,
        /// Determinant.
        det: f64,
    },
    /// Axis-angle with a zero axis.
    #[error(transparent)]
    Axis(#[from] BadAxis),
    /// An angle (or rotation vector / log length) beyond [`MAX_ANGLE_RAD`].
    #[error("angle {0:e} rad is out of range: at most 1e6 rad (5.7e7 degrees) in magnitude")]
    AngleTooLarge(f64),
    /// A matrix entry beyond ±2: no rotation matrix has one (its entries are within ±1).
    #[error("not a rotation matrix: entry {0:e} (a rotation matrix's entries are within ±1)")]
    MatrixEntry(f64),
}

/// The largest |x| of `v`'s components.
fn max_abs(v: &[f64]) -> f64 {
    v.iter().fold(0.0f64, |a, x| a.max(x.abs()))
}

/// Whether a length computed plainly is trustworthy: finite and far from underflow. Only other
/// lengths take the scaled path, so ordinary input keeps its exact rounding.
fn normal_length(length: f64) -> bool {
    length.is_finite() && length > 1e-150
}

/// |v| without overflow or underflow: scaled by its largest component first.
fn safe_length(v: DVec3) -> f64 {
    let m = max_abs(&v.to_array());
    if m == 0.0 { 0.0 } else { (v / m).length() * m }
}

/// `angle` (radians) if its magnitude is at most [`MAX_ANGLE_RAD`].
fn bounded(angle: f64) -> Result<f64, DecodeError> {
    if angle.abs() <= MAX_ANGLE_RAD {
        Ok(angle)
    } else {
        Err(DecodeError::AngleTooLarge(angle))
    }
}

impl Format {
    /// Every form, with all 24 Euler conventions (for `--to all`).
    pub fn every() -> Vec<Format> {
        let mut forms = vec![
            Format::Quat,
            Format::Matrix,
            Format::AxisAngle,
            Format::RotVec,
            Format::LogQuat,
        ];
        forms.extend(EulerConvention::ALL.map(Format::Euler));
        forms
    }

    /// How many numbers the form holds.
    pub fn count(self) -> usize {
        match self {
            Format::Quat | Format::AxisAngle => 4,
            Format::Matrix => 9,
            Format::Euler(_) | Format::RotVec | Format::LogQuat => 3,
        }
    }

    /// The unit quaternion written as `v` in this form. With `degrees`, every angle in `v` is in
    /// degrees: Euler angles, the axis-angle angle, and the rotvec / logquat lengths.
    pub fn decode(self, v: &[f64], degrees: bool) -> Result<DQuat, DecodeError> {
        if v.len() != self.count() {
            return Err(DecodeError::Count {
                format: self,
                expected: self.count(),
                found: v.len(),
            });
        }
        if let Some(&x) = v.iter().find(|x| !x.is_finite()) {
            return Err(DecodeError::NonFinite(x));
        }
        let angle = |x: f64| if degrees { x.to_radians() } else { x };
        let v3 = DVec3::new(v[0], v[1], v[2]);
        match self {
            Format::Quat => {
                let q = DQuat::from_xyzw(v[0], v[1], v[2], v[3]);
                if normal_length(q.length()) {
                    return Ok(q / q.length());
                }
                // Scaled by the largest component first, so 1e300s do not overflow the length
                // (and 1e-320s do not underflow it).
                let m = max_abs(v);
                if m == 0.0 {
                    return Err(DecodeError::ZeroQuaternion);
                }
                let q = q / m;
                Ok(q / q.length())
            }
            Format::Matrix => {
                if let Some(&x) = v.iter().find(|x| x.abs() > 2.0) {
                    return Err(DecodeError::MatrixEntry(x));
                }
                let m =
                    DMat3::from_cols_array(&[v[0], v[3], v[6], v[1], v[4], v[7], v[2], v[5], v[8]]);
                let error = (m.transpose() * m - DMat3::IDENTITY)
                    .to_cols_array()
                    .iter()
                    .fold(0.0f64, |a, e| a.max(e.abs()));
                let det = m.determinant();
                if error > MATRIX_TOL || det <= 0.0 {
                    return Err(DecodeError::NotRotationMatrix { error, det });
                }
                Ok(DQuat::from_mat3(&m).normalize())
            }
            Format::Euler(c) => {
                let a = v3.map(angle);
                for x in a.to_array() {
                    bounded(x)?;
                }
                Ok(c.to_quat(a))
            }
            Format::AxisAngle => {
                // Only the axis direction counts: scaled first so that 1e300s normalise.
                let m = max_abs(&v[..3]);
                let axis = if normal_length(v3.length()) || m == 0.0 {
                    v3
                } else {
                    v3 / m
                };
                Ok(AxisAngle::new(axis, bounded(angle(v[3]))?)
                    .map_err(|_| BadAxis(v3))?
                    .to_quat())
            }
            Format::RotVec | Format::LogQuat => {
                let w = v3.map(angle);
                bounded(safe_length(w))?;
                Ok(if self == Format::RotVec {
                    RotVec(w).to_quat()
                } else {
                    LogQuat(w).to_quat()
                })
            }
        }
    }

    /// The [`Format::count`] numbers of rotation `q` in this form (angles in degrees with
    /// `degrees`). Euler angles at gimbal lock have their third angle 0, as scipy's.
    pub fn encode(self, q: DQuat, degrees: bool) -> Vec<f64> {
        let angle = |x: f64| if degrees { x.to_degrees() } else { x };
        let v3 = |v: DVec3| v.map(angle).to_array().to_vec();
        match self {
            Format::Quat => canonical(q).to_array().to_vec(),
            Format::Matrix => DMat3::from_quat(q).transpose().to_cols_array().to_vec(),
            Format::Euler(c) => v3(c.extract(q).angles),
            Format::AxisAngle => {
                let a = AxisAngle::from_quat(q);
                vec![a.axis.x, a.axis.y, a.axis.z, angle(a.angle)]
            }
            Format::RotVec => v3(RotVec::from_quat(q).0),
            Format::LogQuat => v3(LogQuat::from_orientation(q).0),
        }
    }
}

impl FromStr for Format {
    type Err = ParseFormatError;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "quat" => Ok(Format::Quat),
            "matrix" => Ok(Format::Matrix),
            "axis-angle" => Ok(Format::AxisAngle),
            "rotvec" => Ok(Format::RotVec),
            "logquat" => Ok(Format::LogQuat),
            _ => match s.strip_prefix("euler:") {
                Some(order) => Ok(Format::Euler(order.parse()?)),
                None => Err(ParseFormatError::Unknown(s.to_string())),
            },
        }
    }
}

impl fmt::Display for Format {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Format::Quat => write!(f, "quat"),
            Format::Matrix => write!(f, "matrix"),
            Format::Euler(c) => write!(f, "euler:{c}"),
            Format::AxisAngle => write!(f, "axis-angle"),
            Format::RotVec => write!(f, "rotvec"),
            Format::LogQuat => write!(f, "logquat"),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rotation::quat::angle_between;

    #[test]
    fn names_parse_and_print_back() {
        for form in Format::every() {
            assert_eq!(form.to_string().parse::<Format>(), Ok(form));
        }
        assert!("euler:XYX".parse::<Format>().is_ok());
        assert!("euler:XxY".parse::<Format>().is_err());
        assert!("quaternion".parse::<Format>().is_err());
    }

    #[test]
    fn every_form_decodes_what_it_encodes_in_radians_and_degrees() {
        let q = DQuat::from_xyzw(0.2, -0.4, 0.1, 0.9).normalize();
        for degrees in [false, true] {
            for form in Format::every() {
                let back = form
                    .decode(&form.encode(q, degrees), degrees)
                    .expect("own output decodes");
                assert!(angle_between(back, q) < 1e-12, "{form} degrees={degrees}");
            }
        }
    }

    #[test]
    fn bad_numbers_are_errors() {
        assert!(matches!(
            Format::Quat.decode(&[1.0, 2.0], false),
            Err(DecodeError::Count {
                expected: 4,
                found: 2,
                ..
            })
        ));
        assert!(matches!(
            Format::RotVec.decode(&[0.0, f64::INFINITY, 0.0], false),
            Err(DecodeError::NonFinite(_))
        ));
        let sheared = [1.0, 0.1, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0];
        assert!(matches!(
            Format::Matrix.decode(&sheared, false),
            Err(DecodeError::NotRotationMatrix { .. })
        ));
        assert!(matches!(
            Format::AxisAngle.decode(&[0.0, 0.0, 0.0, 1.0], false),
            Err(DecodeError::Axis(_))
        ));
    }
}
