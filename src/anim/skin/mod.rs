//! Skinning: each vertex of a mesh carried by up to four joints, blended in four ways.
//!
//! A joint's skinning transform ([`JointXform`]) takes a rest-pose point p to
//! c′ + R·(p − c): rotation R about the joint's rest position c, which goes to c′. A vertex
//! lists up to [`MAX_INFLUENCES`] joints with weights ([`Influences`]); the weights are divided
//! by their sum. The four ways of combining its joints' transforms ([`Method`]):
//!
//! - **LBS**, linear blend skinning: the weighted sum of the joints' matrices, Σ wᵢ·[Rᵢ | tᵢ],
//!   applied to p. A sum of rotation matrices is not a rotation: a twist of θ between two joints
//!   shrinks the section where w = ½ to |cos(θ/2)| of its radius (the candy wrapper).
//! - **DQS**, dual-quaternion skinning (Kavan, Collins, Žára, O'Sullivan 2008): the weighted sum
//!   of the joints' unit dual quaternions, each on the hemisphere of the pivot joint's, divided
//!   by the norm of its real part; a rigid transform for every vertex.
//! - **QExp**, the talk's blend: the rotation R = q₁·exp(Σ aᵢ·log(q₁⁻¹qᵢ)) with q₁ the pivot
//!   joint's rotation and the half-angle log ([`LogQuat`]) taken on the canonical hemisphere,
//!   applied about the joint where the vertex's bones meet: with c* the rest position of the
//!   vertex's child-most joint (highest index among its non-zero weights), the translation is
//!   the blend of the joints' transforms at that point, p′ = Σ wᵢ·Mᵢ(c*) + R·(p − c*). This is
//!   the form of Le & Hodgins' "centres of rotation" (2016) with the joint as the centre: a
//!   vertex between a parent and a child bone turns about the child's joint, as the bone does.
//!   Blending the translations about each joint's own centre instead (Σ wᵢ·(cᵢ′ + R·(p − cᵢ)))
//!   turns a vertex about a point that slides along the parent bone with the weight, and loses
//!   2 % of the twist rig's volume at a 30° bend.
//! - **Alexa**, "Linear Combination of Transformations" (SIGGRAPH 2002): exp(Σ wᵢ·log Mᵢ) of the
//!   4×4 rigid matrices, with the principal logarithm (in se(3): rotation vector ω with |ω| ≤ π
//!   and v = V(ω)⁻¹·t). At a half turn the logarithm is not unique (ω and −ω are both logs of a
//!   rotation by π), so the combination jumps there: a joint twisted by 179° and by 181° gives
//!   blends that turn opposite ways ("Errors and Omissions in Marc Alexa's Linear Combination
//!   of Transformations"). [`rigid_log`] returns the principal branch; the other is its
//!   negation at θ = π.
//!
//! The pivot of a vertex is its influence of lowest joint index with a non-zero weight: in a
//! parents-first skeleton the most proximal joint, which neighbouring vertices share, so that
//! the hemisphere DQS aligns to and the reference q₁ of the talk's blend do not switch between
//! neighbours.
//!
//! [`SkinPose`] is the f64 reference; [`simd::SkinPoseF32`] the f32 path on glam's SIMD types
//! ([`glam::Vec3A`], [`glam::Vec4`], [`glam::Quat`]), which matches it within
//! [`simd::F32_TOLERANCE`] of the mesh's extent. [`rig`] builds the twist rig of the tests and
//! `kaiten skin` and measures volume and the smallest section; [`mesh`] measures the same on any
//! mesh weighted to a mocap skeleton (`kaiten skin --bvh`).

pub mod bind;
pub mod body;
pub mod mesh;
pub mod rig;
pub mod simd;

use crate::rotation::{LogQuat, RotVec};
use glam::{DMat3, DQuat, DVec3};

/// The most joints one vertex may follow (what a GPU vertex takes in one `vec4` of weights).
pub const MAX_INFLUENCES: usize = 4;

/// Below this angle (radians) the coefficients of V(ω) and V(ω)⁻¹ that cancel in closed form
/// ((θ − sin θ)/θ³ and (1 − (θ/2)·cot(θ/2))/θ²) use their Taylor series to θ⁶: the next omitted
/// term is under 3e-16 relative there, while the closed forms lose about 1e-16/θ² to
/// cancellation.
const SMALL_ANGLE: f64 = 0.1;

/// One joint's skinning transform: a rest-pose point p goes to `posed_center + rotation·(p −
/// rest_center)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointXform {
    /// The joint's rotation from its rest pose (unit).
    pub rotation: DQuat,
    /// Where the joint is in the rest pose (the bind pose).
    pub rest_center: DVec3,
    /// Where the joint is in the current pose.
    pub posed_center: DVec3,
}

impl JointXform {
    /// The rest pose: every point stays.
    pub const IDENTITY: JointXform = JointXform {
        rotation: DQuat::IDENTITY,
        rest_center: DVec3::ZERO,
        posed_center: DVec3::ZERO,
    };

    /// A rotation about a fixed centre.
    pub fn about(center: DVec3, rotation: DQuat) -> JointXform {
        JointXform {
            rotation,
            rest_center: center,
            posed_center: center,
        }
    }

    /// The translation t of the same transform written p ↦ R·p + t.
    pub fn translation(&self) -> DVec3 {
        self.posed_center - self.rotation * self.rest_center
    }

    /// The transform of a rest-pose point.
    pub fn apply(&self, p: DVec3) -> DVec3 {
        self.posed_center + self.rotation * (p - self.rest_center)
    }
}

/// A vertex's joints and weights. Unused slots have weight 0; the weights need not sum to 1
/// (they are divided by their sum).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Influences {
    /// Joint indices.
    pub joints: [u32; MAX_INFLUENCES],
    /// Weights, non-negative, not all zero.
    pub weights: [f64; MAX_INFLUENCES],
}

impl Influences {
    /// Wholly one joint's.
    pub fn one(joint: u32) -> Influences {
        Influences {
            joints: [joint, 0, 0, 0],
            weights: [1.0, 0.0, 0.0, 0.0],
        }
    }

    /// Two joints: `w` of `b`, 1 − `w` of `a`.
    pub fn two(a: u32, b: u32, w: f64) -> Influences {
        Influences {
            joints: [a, b, 0, 0],
            weights: [1.0 - w, w, 0.0, 0.0],
        }
    }

    /// The [`MAX_INFLUENCES`] largest of any number of (joint, weight) pairs, normalised to sum
    /// to 1 (what a weighting scheme hands over); `None` when no weight is positive and finite.
    pub fn strongest(pairs: &[(u32, f64)]) -> Option<Influences> {
        let mut best: Vec<(u32, f64)> = pairs
            .iter()
            .copied()
            .filter(|(_, w)| w.is_finite() && *w > 0.0)
            .collect();
        best.sort_by(|a, b| b.1.total_cmp(&a.1).then(a.0.cmp(&b.0)));
        best.truncate(MAX_INFLUENCES);
        let total: f64 = best.iter().map(|(_, w)| w).sum();
        if best.is_empty() || total <= 0.0 {
            return None;
        }
        let mut out = Influences {
            joints: [0; MAX_INFLUENCES],
            weights: [0.0; MAX_INFLUENCES],
        };
        for (k, (j, w)) in best.into_iter().enumerate() {
            out.joints[k] = j;
            out.weights[k] = w / total;
        }
        Some(out)
    }

    /// The slot of the pivot joint: lowest joint index among the non-zero weights.
    fn pivot(&self) -> usize {
        (0..MAX_INFLUENCES)
            .filter(|&k| self.weights[k] > 0.0)
            .min_by_key(|&k| self.joints[k])
            .unwrap_or(0)
    }

    /// The slot of the joint the talk's blend turns about: highest joint index among the
    /// non-zero weights (the child-most joint in a parents-first skeleton).
    fn center(&self) -> usize {
        (0..MAX_INFLUENCES)
            .filter(|&k| self.weights[k] > 0.0)
            .max_by_key(|&k| self.joints[k])
            .unwrap_or(0)
    }
}

/// The four ways of blending a vertex's joints.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Method {
    /// Linear blend skinning: the weighted sum of the joint matrices.
    Lbs,
    /// Dual-quaternion skinning (Kavan et al. 2008).
    Dqs,
    /// The talk's q₁·exp(Σ aᵢ log(q₁⁻¹qᵢ)) with translations blended about the joints.
    QExp,
    /// Alexa's exp(Σ wᵢ log Mᵢ) with the principal matrix logarithm.
    Alexa,
}

impl Method {
    /// All four, in the order the demo and the CLI show them.
    pub const ALL: [Method; 4] = [Method::Lbs, Method::Dqs, Method::QExp, Method::Alexa];

    /// The id `kaiten skin --method` takes and its JSON prints: `lbs`, `dqs`, `qexp`, `alexa`.
    pub fn id(self) -> &'static str {
        match self {
            Method::Lbs => "lbs",
            Method::Dqs => "dqs",
            Method::QExp => "qexp",
            Method::Alexa => "alexa",
        }
    }

    /// The method whose [`Method::id`] is `id`.
    pub fn from_id(id: &str) -> Option<Method> {
        Method::ALL.into_iter().find(|m| m.id() == id)
    }
}

crate::text::table! {
    /// Why a skin cannot be used, in both languages.
    pub TEXT: Strings {
        joint: "vertex {vertex} follows joint {joint}, but the skeleton has {joints} joints",
            "頂点 {vertex} が関節 {joint} に従っていますが、スケルトンの関節は {joints} 個です";
        weights: "vertex {vertex}: weights must be finite, non-negative and not all zero",
            "頂点 {vertex}: 重みは有限で負でなく、すべてが 0 であってはいけません";
        lengths: "{positions} vertices but {influences} weight sets",
            "頂点が {positions} 個なのに重みの組が {influences} 個です";
        pose: "joint {joint}'s transform is not finite or its rotation is zero",
            "関節 {joint} の変換が有限でないか、回転がゼロです";
    }
}

/// Why a skin cannot be applied.
#[derive(Debug, PartialEq)]
pub enum SkinError {
    /// A vertex names a joint the pose does not have.
    JointOutOfRange {
        /// The vertex (0-based).
        vertex: usize,
        /// The joint it names.
        joint: u32,
        /// How many joints the pose has.
        joints: usize,
    },
    /// A vertex's weights are negative, not finite, or all zero.
    BadWeights {
        /// The vertex (0-based).
        vertex: usize,
    },
    /// Vertex and weight-set counts differ.
    LengthMismatch {
        /// Vertices.
        positions: usize,
        /// Weight sets.
        influences: usize,
    },
    /// A joint's transform has a non-finite value or a zero rotation.
    BadPose {
        /// The joint (0-based).
        joint: usize,
    },
}

impl SkinError {
    /// What went wrong, in either language.
    pub fn message(&self) -> crate::text::Message {
        match self {
            SkinError::JointOutOfRange {
                vertex,
                joint,
                joints,
            } => TEXT
                .joint
                .msg()
                .with("vertex", vertex)
                .with("joint", joint)
                .with("joints", joints),
            SkinError::BadWeights { vertex } => TEXT.weights.msg().with("vertex", vertex),
            SkinError::LengthMismatch {
                positions,
                influences,
            } => TEXT
                .lengths
                .msg()
                .with("positions", positions)
                .with("influences", influences),
            SkinError::BadPose { joint } => TEXT.pose.msg().with("joint", joint),
        }
    }
}

crate::text::error!(SkinError);

/// Checks that every vertex names joints below `joints` with usable weights.
pub fn check_influences(influences: &[Influences], joints: usize) -> Result<(), SkinError> {
    for (vertex, inf) in influences.iter().enumerate() {
        let mut total = 0.0;
        for k in 0..MAX_INFLUENCES {
            let w = inf.weights[k];
            if !w.is_finite() || w < 0.0 {
                return Err(SkinError::BadWeights { vertex });
            }
            if w > 0.0 && inf.joints[k] as usize >= joints {
                return Err(SkinError::JointOutOfRange {
                    vertex,
                    joint: inf.joints[k],
                    joints,
                });
            }
            total += w;
        }
        if !(total > 0.0 && total.is_finite()) {
            return Err(SkinError::BadWeights { vertex });
        }
    }
    Ok(())
}

/// The principal logarithm of a rigid transform p ↦ R·p + t, in se(3): the rotation vector ω of
/// R with |ω| ≤ π (the canonical quaternion's, [`RotVec::from_quat`]) and v = V(ω)⁻¹·t, so that
/// the 4×4 matrix log is `[[ω]× v; 0 0]`. At |ω| = π the other logarithm of R is −ω (with its
/// own v); the canonical quaternion picks one.
pub fn rigid_log(rotation: DQuat, translation: DVec3) -> (DVec3, DVec3) {
    let omega = RotVec::from_quat(rotation).0;
    (omega, v_inverse(omega, translation))
}

/// The exponential of (ω, v) in se(3): the rigid transform (R, t) = (`exp [ω]×`, V(ω)·v).
pub fn rigid_exp(omega: DVec3, v: DVec3) -> (DQuat, DVec3) {
    (RotVec(omega).to_quat(), v_times(omega, v))
}

/// V(ω)·v with V = I + (1 − cos θ)/θ²·[ω]× + (θ − sin θ)/θ³·[ω]×², θ = |ω|; 1 − cos θ is
/// computed as 2·sin²(θ/2), which does not cancel.
fn v_times(omega: DVec3, v: DVec3) -> DVec3 {
    let t = omega.length();
    let t2 = t * t;
    let a = if t < SMALL_ANGLE {
        0.5 - t2 / 24.0 + t2 * t2 / 720.0 - t2 * t2 * t2 / 40320.0
    } else {
        2.0 * (0.5 * t).sin().powi(2) / t2
    };
    let b = if t < SMALL_ANGLE {
        1.0 / 6.0 - t2 / 120.0 + t2 * t2 / 5040.0 - t2 * t2 * t2 / 362880.0
    } else {
        (t - t.sin()) / (t2 * t)
    };
    let wv = omega.cross(v);
    v + wv * a + omega.cross(wv) * b
}

/// V(ω)⁻¹·v = v − ½[ω]×v + (1 − (θ/2)·cot(θ/2))/θ²·[ω]×²v, for θ = |ω| ≤ π (V is singular
/// at θ = 2π, which a principal logarithm never reaches).
fn v_inverse(omega: DVec3, v: DVec3) -> DVec3 {
    let t = omega.length();
    let t2 = t * t;
    let c = if t < SMALL_ANGLE {
        1.0 / 12.0 + t2 / 720.0 + t2 * t2 / 30240.0 + t2 * t2 * t2 / 1209600.0
    } else {
        let h = 0.5 * t;
        (1.0 - h * h.cos() / h.sin()) / t2
    };
    let wv = omega.cross(v);
    v - wv * 0.5 + omega.cross(wv) * c
}

/// A unit dual quaternion (real q, dual d = ½·t·q) of a rigid transform.
#[derive(Clone, Copy, Debug, PartialEq)]
struct DualQuat {
    real: DQuat,
    dual: DQuat,
}

/// Hamilton product of two quaternions of any length (glam's `*` expects unit ones).
fn qmul(a: DQuat, b: DQuat) -> DQuat {
    DQuat::from_xyzw(
        a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
        a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
        a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w,
        a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
    )
}

impl DualQuat {
    fn from_rigid(rotation: DQuat, translation: DVec3) -> DualQuat {
        let t = DQuat::from_xyzw(translation.x, translation.y, translation.z, 0.0);
        DualQuat {
            real: rotation,
            dual: qmul(t, rotation) * 0.5,
        }
    }
}

/// A pose made ready for skinning: each joint's transform in the four forms the methods read
/// (matrix, dual quaternion, rotation with centres, se(3) logarithm), computed once per pose.
#[derive(Clone, Debug)]
pub struct SkinPose {
    joints: Vec<JointXform>,
    matrices: Vec<(DMat3, DVec3)>,
    duals: Vec<DualQuat>,
    logs: Vec<(DVec3, DVec3)>,
}

impl SkinPose {
    /// Prepares a pose. Rotations are normalised; a non-finite transform or zero rotation is
    /// an error.
    pub fn new(joints: &[JointXform]) -> Result<SkinPose, SkinError> {
        let mut js = Vec::with_capacity(joints.len());
        for (joint, x) in joints.iter().enumerate() {
            let ok = x.rotation.is_finite()
                && x.rotation.length_squared() > 0.0
                && x.rest_center.is_finite()
                && x.posed_center.is_finite();
            if !ok {
                return Err(SkinError::BadPose { joint });
            }
            js.push(JointXform {
                rotation: x.rotation.normalize(),
                ..*x
            });
        }
        let matrices = js
            .iter()
            .map(|x| (DMat3::from_quat(x.rotation), x.translation()))
            .collect();
        let duals = js
            .iter()
            .map(|x| DualQuat::from_rigid(x.rotation, x.translation()))
            .collect();
        let logs = js
            .iter()
            .map(|x| rigid_log(x.rotation, x.translation()))
            .collect();
        Ok(SkinPose {
            joints: js,
            matrices,
            duals,
            logs,
        })
    }

    /// The joints as given (rotations normalised).
    pub fn joints(&self) -> &[JointXform] {
        &self.joints
    }

    /// Skins every vertex by one method.
    pub fn skin(
        &self,
        method: Method,
        positions: &[DVec3],
        influences: &[Influences],
    ) -> Result<Vec<DVec3>, SkinError> {
        if positions.len() != influences.len() {
            return Err(SkinError::LengthMismatch {
                positions: positions.len(),
                influences: influences.len(),
            });
        }
        check_influences(influences, self.joints.len())?;
        Ok(positions
            .iter()
            .zip(influences)
            .map(|(p, inf)| self.vertex(method, *p, inf))
            .collect())
    }

    /// One vertex by one method. The influences must have passed [`check_influences`] for this
    /// pose's joint count (a joint out of range panics).
    pub fn vertex(&self, method: Method, p: DVec3, inf: &Influences) -> DVec3 {
        let total: f64 = inf.weights.iter().sum();
        let used = (0..MAX_INFLUENCES).filter(|&k| inf.weights[k] > 0.0);
        match method {
            Method::Lbs => {
                let (mut m, mut t) = (DMat3::ZERO, DVec3::ZERO);
                for k in used {
                    let w = inf.weights[k] / total;
                    let (mj, tj) = self.matrices[inf.joints[k] as usize];
                    m += mj * w;
                    t += tj * w;
                }
                m * p + t
            }
            Method::Dqs => {
                let pivot = self.duals[inf.joints[inf.pivot()] as usize].real;
                let zero = DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0);
                let (mut real, mut dual) = (zero, zero);
                for k in used {
                    let dq = self.duals[inf.joints[k] as usize];
                    let w = inf.weights[k] / total;
                    let w = if dq.real.dot(pivot) < 0.0 { -w } else { w };
                    real += dq.real * w;
                    dual += dq.dual * w;
                }
                let n = real.length();
                let (r, d) = (real / n, dual / n);
                // Kavan et al. 2008, Algorithm 1: the rotation of r, then the translation
                // 2·vec(d·r*), which holds whether or not d has a part along r.
                let rv = r.xyz();
                let rotated = p + 2.0 * rv.cross(rv.cross(p) + r.w * p);
                rotated + 2.0 * (r.w * d.xyz() - d.w * rv + rv.cross(d.xyz()))
            }
            Method::QExp => {
                let q1 = self.joints[inf.joints[inf.pivot()] as usize].rotation;
                let mut v = DVec3::ZERO;
                for k in used.clone() {
                    let w = inf.weights[k] / total;
                    let qi = self.joints[inf.joints[k] as usize].rotation;
                    v += LogQuat::from_orientation(q1.inverse() * qi).0 * w;
                }
                let r = q1 * LogQuat(v).to_quat();
                let c = self.joints[inf.joints[inf.center()] as usize].rest_center;
                let mut moved = DVec3::ZERO;
                for k in used {
                    let w = inf.weights[k] / total;
                    let (m, t) = self.matrices[inf.joints[k] as usize];
                    moved += (m * c + t) * w;
                }
                moved + r * (p - c)
            }
            Method::Alexa => {
                let (mut omega, mut v) = (DVec3::ZERO, DVec3::ZERO);
                for k in used {
                    let w = inf.weights[k] / total;
                    let (oj, vj) = self.logs[inf.joints[k] as usize];
                    omega += oj * w;
                    v += vj * w;
                }
                let (r, t) = rigid_exp(omega, v);
                r * p + t
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn rigid_log_and_exp_invert_each_other() {
        for angle in [0.0, 1e-9, 1e-4, 0.5, 2.0, PI - 1e-6] {
            let q = DQuat::from_axis_angle(DVec3::new(1.0, 2.0, -0.5).normalize(), angle);
            let t = DVec3::new(0.3, -1.2, 2.5);
            let (omega, v) = rigid_log(q, t);
            let (q2, t2) = rigid_exp(omega, v);
            assert!(q2.dot(q).abs() > 1.0 - 1e-15, "{angle}");
            assert!((t2 - t).length() < 1e-12, "{angle}: {t2} vs {t}");
        }
    }

    #[test]
    fn one_joint_gives_its_own_transform_in_every_method() {
        let x = JointXform {
            rotation: DQuat::from_euler(glam::EulerRot::ZXY, 0.4, -1.1, 2.0),
            rest_center: DVec3::new(1.0, 2.0, 3.0),
            posed_center: DVec3::new(-0.5, 0.2, 4.0),
        };
        let pose = SkinPose::new(&[JointXform::IDENTITY, x]).unwrap();
        let p = DVec3::new(0.7, -0.3, 1.9);
        for m in Method::ALL {
            let got = pose.vertex(m, p, &Influences::one(1));
            assert!((got - x.apply(p)).length() < 1e-12, "{m:?}: {got}");
        }
    }

    #[test]
    fn strongest_keeps_four_and_normalises() {
        let inf =
            Influences::strongest(&[(0, 0.1), (1, 0.4), (2, 0.2), (3, 0.05), (4, 0.25)]).unwrap();
        assert_eq!(inf.joints, [1, 4, 2, 0]);
        assert!((inf.weights.iter().sum::<f64>() - 1.0).abs() < 1e-15);
        assert_eq!(Influences::strongest(&[(0, 0.0), (1, f64::NAN)]), None);
    }
}
