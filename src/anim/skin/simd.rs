//! The f32 skinning path: glam's SIMD types (`Vec3A`, `Vec4`, `Quat`: one 128-bit register
//! each on x86-64 and aarch64), one vertex at a time, joint data prepared once per pose.
//!
//! Same arithmetic as the f64 reference ([`super::SkinPose`]); Alexa's per-joint logarithms
//! are taken in f64 with the pose, so a vertex pays only for the exponential. The result matches the reference within
//! [`F32_TOLERANCE`] of the mesh's extent (`tests/skin`).

use super::{Influences, MAX_INFLUENCES, Method, SkinError, SkinPose, check_influences};
use glam::{Mat3A, Quat, Vec3A, Vec4};

/// How far an f32 result may be from the f64 reference, relative to the largest coordinate
/// magnitude of the rest mesh: a few f32 roundings (6e-8 each) through the blend and the
/// exponential, with margin.
pub const F32_TOLERANCE: f32 = 1e-5;

/// One vertex's influences for the f32 path: weights normalised to sum to 1, the pivot's slot
/// first looked up.
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C)]
pub struct PackedInfluences {
    /// Normalised weights, one per slot.
    pub weights: Vec4,
    /// Joint indices, one per slot (a slot of weight 0 names joint 0).
    pub joints: [u32; MAX_INFLUENCES],
    /// The slot of the pivot joint (see [`super`]).
    pub pivot: u32,
    /// The slot of the joint the talk's blend turns about (see [`super`]).
    pub center: u32,
}

/// A mesh's influences checked against a joint count and packed for the f32 path.
#[derive(Clone, Debug)]
pub struct PackedSkin {
    influences: Vec<PackedInfluences>,
    joints: usize,
}

impl PackedSkin {
    /// Checks the influences ([`check_influences`]) and packs them.
    pub fn new(influences: &[Influences], joints: usize) -> Result<PackedSkin, SkinError> {
        check_influences(influences, joints)?;
        let packed = influences
            .iter()
            .map(|inf| {
                let total: f64 = inf.weights.iter().sum();
                let mut joints = inf.joints;
                let mut w = [0.0f32; MAX_INFLUENCES];
                for k in 0..MAX_INFLUENCES {
                    if inf.weights[k] > 0.0 {
                        w[k] = (inf.weights[k] / total) as f32;
                    } else {
                        joints[k] = 0;
                    }
                }
                PackedInfluences {
                    weights: Vec4::from_array(w),
                    joints,
                    pivot: inf.pivot() as u32,
                    center: inf.center() as u32,
                }
            })
            .collect();
        Ok(PackedSkin {
            influences: packed,
            joints,
        })
    }

    /// The packed influences, one per vertex.
    pub fn influences(&self) -> &[PackedInfluences] {
        &self.influences
    }

    /// How many joints the influences were checked against.
    pub fn joint_count(&self) -> usize {
        self.joints
    }
}

/// A pose in f32 for the SIMD path: each joint's matrix, dual quaternion, rotation and
/// centres, and se(3) logarithm.
#[derive(Clone, Debug)]
pub struct SkinPoseF32 {
    matrices: Vec<(Mat3A, Vec3A)>,
    dual_real: Vec<Vec4>,
    dual_dual: Vec<Vec4>,
    rotations: Vec<Quat>,
    rest: Vec<Vec3A>,
    log_omega: Vec<Vec3A>,
    log_v: Vec<Vec3A>,
}

fn v3(v: glam::DVec3) -> Vec3A {
    Vec3A::new(v.x as f32, v.y as f32, v.z as f32)
}

fn q4(q: glam::DQuat) -> Vec4 {
    Vec4::new(q.x as f32, q.y as f32, q.z as f32, q.w as f32)
}

impl SkinPoseF32 {
    /// The f32 form of a prepared pose.
    pub fn new(pose: &SkinPose) -> SkinPoseF32 {
        SkinPoseF32 {
            matrices: pose
                .matrices
                .iter()
                .map(|(m, t)| {
                    (
                        Mat3A::from_cols(v3(m.x_axis), v3(m.y_axis), v3(m.z_axis)),
                        v3(*t),
                    )
                })
                .collect(),
            dual_real: pose.duals.iter().map(|d| q4(d.real)).collect(),
            dual_dual: pose.duals.iter().map(|d| q4(d.dual)).collect(),
            rotations: pose
                .joints
                .iter()
                .map(|j| Quat::from_vec4(q4(j.rotation)))
                .collect(),
            rest: pose.joints.iter().map(|j| v3(j.rest_center)).collect(),
            log_omega: pose.logs.iter().map(|(o, _)| v3(*o)).collect(),
            log_v: pose.logs.iter().map(|(_, v)| v3(*v)).collect(),
        }
    }

    /// How many joints the pose has.
    pub fn joint_count(&self) -> usize {
        self.rotations.len()
    }

    /// Skins `positions` into `out` by one method.
    pub fn skin(
        &self,
        method: Method,
        skin: &PackedSkin,
        positions: &[Vec3A],
        out: &mut [Vec3A],
    ) -> Result<(), SkinError> {
        let n = skin.influences.len();
        if positions.len() != n || out.len() != n {
            return Err(SkinError::LengthMismatch {
                positions: positions.len().max(out.len()),
                influences: n,
            });
        }
        if skin.joints > self.joint_count() {
            return Err(SkinError::JointOutOfRange {
                vertex: 0,
                joint: skin.joints as u32 - 1,
                joints: self.joint_count(),
            });
        }
        let infs = &skin.influences;
        // One loop per method, each with its vertex function inlined.
        fn run(
            out: &mut [Vec3A],
            positions: &[Vec3A],
            infs: &[PackedInfluences],
            f: impl Fn(Vec3A, &PackedInfluences) -> Vec3A,
        ) {
            for ((o, p), inf) in out.iter_mut().zip(positions).zip(infs) {
                *o = f(*p, inf);
            }
        }
        match method {
            Method::Lbs => run(out, positions, infs, |p, inf| self.lbs(p, inf)),
            Method::Dqs => run(out, positions, infs, |p, inf| self.dqs(p, inf)),
            Method::QExp => run(out, positions, infs, |p, inf| self.qexp(p, inf)),
            Method::Alexa => run(out, positions, infs, |p, inf| self.alexa(p, inf)),
        }
        Ok(())
    }

    /// The weighted sum of the joint matrices, applied to p.
    #[inline]
    pub fn lbs(&self, p: Vec3A, inf: &PackedInfluences) -> Vec3A {
        let w = inf.weights.to_array();
        let (mut x, mut y, mut z, mut t) = (Vec3A::ZERO, Vec3A::ZERO, Vec3A::ZERO, Vec3A::ZERO);
        for (&j, &wk) in inf.joints.iter().zip(&w) {
            let (m, tj) = &self.matrices[j as usize];
            x += m.x_axis * wk;
            y += m.y_axis * wk;
            z += m.z_axis * wk;
            t += *tj * wk;
        }
        x * p.x + y * p.y + z * p.z + t
    }

    /// Dual-quaternion skinning of p.
    #[inline]
    pub fn dqs(&self, p: Vec3A, inf: &PackedInfluences) -> Vec3A {
        let w = inf.weights.to_array();
        let pivot = self.dual_real[inf.joints[inf.pivot as usize] as usize];
        let (mut real, mut dual) = (Vec4::ZERO, Vec4::ZERO);
        for (&j, &wk) in inf.joints.iter().zip(&w) {
            let j = j as usize;
            let r = self.dual_real[j];
            let wk = if r.dot(pivot) < 0.0 { -wk } else { wk };
            real += r * wk;
            dual += self.dual_dual[j] * wk;
        }
        let inv = real.length_recip();
        let (r, d) = (real * inv, dual * inv);
        let (rv, rw) = (Vec3A::from_vec4(r), r.w);
        let (dv, dw) = (Vec3A::from_vec4(d), d.w);
        let rotated = p + 2.0 * rv.cross(rv.cross(p) + rw * p);
        rotated + 2.0 * (rw * dv - dw * rv + rv.cross(dv))
    }

    /// The talk's blend of p: q₁·exp(Σ aᵢ log(q₁⁻¹qᵢ)), translations about the joints.
    #[inline]
    pub fn qexp(&self, p: Vec3A, inf: &PackedInfluences) -> Vec3A {
        let w = inf.weights.to_array();
        let q1 = self.rotations[inf.joints[inf.pivot as usize] as usize];
        let q1c = q1.conjugate();
        let c = self.rest[inf.joints[inf.center as usize] as usize];
        let (mut v, mut moved) = (Vec3A::ZERO, Vec3A::ZERO);
        for (&j, &wk) in inf.joints.iter().zip(&w) {
            if wk == 0.0 {
                continue;
            }
            let j = j as usize;
            v += log_canonical(q1c * self.rotations[j]) * wk;
            let (m, t) = &self.matrices[j];
            moved += (*m * c + *t) * wk;
        }
        let r = q1 * exp_half(v);
        moved + r * (p - c)
    }

    /// Alexa's exp(Σ wᵢ log Mᵢ) applied to p.
    #[inline]
    pub fn alexa(&self, p: Vec3A, inf: &PackedInfluences) -> Vec3A {
        let w = inf.weights.to_array();
        let (mut omega, mut v) = (Vec3A::ZERO, Vec3A::ZERO);
        for (&j, &wk) in inf.joints.iter().zip(&w) {
            omega += self.log_omega[j as usize] * wk;
            v += self.log_v[j as usize] * wk;
        }
        let t = omega.length();
        let t2 = t * t;
        let h = 0.5 * t;
        let (sin_h, cos_h) = h.sin_cos();
        // sin(θ/2)/θ and (θ − sin θ)/θ³ by series where they cancel or divide by ~0 in f32.
        let s = if t < 1e-3 { 0.5 - t2 / 48.0 } else { sin_h / t };
        let a = if t < 1e-3 {
            0.5 - t2 / 24.0
        } else {
            2.0 * s * s
        };
        let b = if t < 0.5 {
            1.0 / 6.0 - t2 / 120.0 + t2 * t2 / 5040.0 - t2 * t2 * t2 / 362880.0
        } else {
            (t - t.sin()) / (t2 * t)
        };
        let q = Quat::from_xyzw(omega.x * s, omega.y * s, omega.z * s, cos_h);
        let wv = omega.cross(v);
        q * p + v + wv * a + omega.cross(wv) * b
    }
}

/// The talk's half-angle log of ±q on the canonical hemisphere (w ≥ 0), in f32.
#[inline]
fn log_canonical(q: Quat) -> Vec3A {
    let q = if q.w < 0.0 { -q } else { q };
    let xyz = Vec3A::new(q.x, q.y, q.z);
    let s = xyz.length();
    let theta = s.atan2(q.w);
    // θ / sin θ → 1 + θ²/6 near 0, where s is θ to f32 precision.
    let scale = if s < 1e-4 {
        1.0 + s * s / 6.0
    } else {
        theta / s
    };
    xyz * scale
}

/// exp of a half-angle vector: (v/|v|·sin|v|, cos|v|), in f32.
#[inline]
fn exp_half(v: Vec3A) -> Quat {
    let t = v.length();
    let (sin, cos) = t.sin_cos();
    let s = if t < 1e-4 { 1.0 - t * t / 6.0 } else { sin / t };
    Quat::from_xyzw(v.x * s, v.y * s, v.z * s, cos)
}
