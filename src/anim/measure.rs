//! Readouts in centimetres: joint-position errors, ACL-style virtual-vertex errors, and jitter,
//! shared by the smoothing and compression demos and their CLI tools.
//!
//! # Units
//! Positions come out of FK in the file's length unit. The CMU files (BVH conversions and ASF/AMC
//! alike) and the built-in skeleton use CMU ASF units: the ASF's `:units length 0.45` means a
//! stored length is 0.45 × the length in inches, so one unit is 1/0.45 inch = 2.54/0.45 cm
//! ≈ 5.644 cm ([`CM_PER_CMU_UNIT`], the same factor as
//! [`crate::mocap::procedural::UNIT_METRES`]). Files in other units (the Bandai walk is in cm,
//! the scaled salsa in metres) need their own factor; the readouts carry the factor they used.
//!
//! Precision: FK runs in f32, so position differences below about 1e-4 cm are rounding.

use crate::anim::fk::{Transform, fk_vec_quat};
use crate::mocap::{Clip, Skeleton};
use crate::rotation::RotVec;
use glam::{DQuat, Quat, Vec3};

/// Centimetres per CMU ASF length unit: 2.54 / 0.45 (see the module docs).
pub const CM_PER_CMU_UNIT: f64 = 2.54 / 0.45;

/// Distance of ACL's virtual vertices from their joint (cm): ACL measures its error 3 cm from
/// each bone to stand in for skinned mesh vertices.
pub const VIRTUAL_VERTEX_CM: f64 = 3.0;

/// Summary of a set of distances, in centimetres.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize)]
pub struct ErrorStats {
    /// Root mean square.
    pub rms_cm: f64,
    /// 99th percentile (nearest rank).
    pub p99_cm: f64,
    /// Largest distance.
    pub max_cm: f64,
}

impl ErrorStats {
    /// Statistics of `distances_cm` (reordered in place); all zero for an empty set.
    pub fn of(distances_cm: &mut [f64]) -> ErrorStats {
        let n = distances_cm.len();
        if n == 0 {
            return ErrorStats::default();
        }
        let rms_cm = (distances_cm.iter().map(|d| d * d).sum::<f64>() / n as f64).sqrt();
        let max_cm = distances_cm.iter().copied().fold(0.0, f64::max);
        // Nearest rank: the smallest value with at least 99 % of the set at or below it.
        let rank = ((0.99 * n as f64).ceil() as usize).clamp(1, n) - 1;
        let (_, p99, _) = distances_cm.select_nth_unstable_by(rank, f64::total_cmp);
        ErrorStats {
            rms_cm,
            p99_cm: *p99,
            max_cm,
        }
    }
}

/// The world transform of every joint in every frame of a clip (one FK pass), from which both
/// point errors and virtual-vertex errors are measured, so a reference clip is posed once.
#[derive(Clone, Debug)]
pub struct Posed {
    joints: usize,
    world: Vec<Transform>,
    end_sites: Vec<(usize, Vec3)>,
}

impl Posed {
    /// FK of every frame of `clip` (Vec3 + Quat chain, f32).
    pub fn new(skeleton: &Skeleton, clip: &Clip) -> Posed {
        Posed::from_locals(skeleton, clip.frame_count(), |f, j| {
            let pose = clip.frame(f);
            (pose.translations[j], pose.rotations[j])
        })
    }

    /// FK of `template`'s translations with other local rotations (`per_joint[j][frame]`), for
    /// measuring a result without building its [`Clip`].
    pub fn with_rotations(skeleton: &Skeleton, template: &Clip, per_joint: &[Vec<DQuat>]) -> Posed {
        Posed::from_locals(skeleton, template.frame_count(), |f, j| {
            (
                template.frame(f).translations[j],
                per_joint[j][f].as_quat().normalize(),
            )
        })
    }

    /// FK of any locals given per frame and joint (`local(frame, joint)`: translation and unit
    /// rotation), for measuring a result that is not a [`Clip`] (a codec's decoded frames).
    pub fn from_locals(
        skeleton: &Skeleton,
        frames: usize,
        local: impl Fn(usize, usize) -> (Vec3, Quat),
    ) -> Posed {
        let parents = skeleton.parent_indices();
        let joints = skeleton.joint_count();
        let mut world = vec![Transform::IDENTITY; frames * joints];
        let mut locals = Vec::with_capacity(joints);
        for (f, out) in world.chunks_exact_mut(joints).enumerate() {
            locals.clear();
            locals.extend((0..joints).map(|j| {
                let (translation, rotation) = local(f, j);
                Transform::new(translation, rotation)
            }));
            fk_vec_quat(&parents, &locals, out);
        }
        Posed {
            joints,
            world,
            end_sites: skeleton
                .end_sites
                .iter()
                .map(|e| (e.parent, e.offset))
                .collect(),
        }
    }

    /// World positions of every joint, then every End Site, in every frame (frames × points,
    /// the order of [`Skeleton::point_names`]), in the file's units.
    pub fn points(&self) -> impl Iterator<Item = Vec3> + '_ {
        self.world.chunks_exact(self.joints).flat_map(|frame| {
            frame.iter().map(|t| Vec3::from(t.translation)).chain(
                self.end_sites
                    .iter()
                    .map(|&(p, o)| frame[p].transform_point(o)),
            )
        })
    }

    /// Joint and End Site position errors of `other` (the same skeleton and frame count)
    /// against `self`, in cm.
    pub fn point_error(&self, other: &Posed, cm_per_unit: f64) -> ErrorStats {
        let mut d: Vec<f64> = self
            .points()
            .zip(other.points())
            .map(|(a, b)| f64::from(a.distance(b)) * cm_per_unit)
            .collect();
        ErrorStats::of(&mut d)
    }

    /// ACL's error of `other` against `self`: per frame and joint, three virtual vertices
    /// `distance_cm` along the joint's world x, y and z axes, and the largest of their three
    /// distances (cm), summarised over all frames and joints. ACL uses two axes when there is no
    /// scale; three is the superset it uses with scale.
    pub fn virtual_vertex_error(
        &self,
        other: &Posed,
        distance_cm: f64,
        cm_per_unit: f64,
    ) -> ErrorStats {
        let d = (distance_cm / cm_per_unit) as f32;
        let offsets = [Vec3::X * d, Vec3::Y * d, Vec3::Z * d];
        let mut e: Vec<f64> = self
            .world
            .iter()
            .zip(&other.world)
            .map(|(a, b)| {
                offsets.iter().fold(0.0f64, |m, &o| {
                    let gap = a.transform_point(o).distance(b.transform_point(o));
                    m.max(f64::from(gap) * cm_per_unit)
                })
            })
            .collect();
        ErrorStats::of(&mut e)
    }
}

/// Jitter: RMS angular acceleration of the joints' local rotations, degrees per second², over
/// all joints and interior frames. Per joint the body-frame angular velocity between frames is
/// ω_n = rotvec(q_n⁻¹·q_{n+1}) / Δt and the acceleration (ω_n − ω_{n−1}) / Δt; subtracting
/// vectors of two neighbouring frames is a first-order approximation, fine for a readout.
/// Clips under three frames have no acceleration: 0.
pub fn jitter_deg_per_sec2(clip: &Clip) -> f64 {
    let frames = clip.frame_count();
    if frames < 3 {
        return 0.0;
    }
    let dt = f64::from(clip.frame_time_secs());
    let mut sum = 0.0;
    let mut count = 0usize;
    for j in 0..clip.joint_count() {
        let q = |f: usize| clip.frame(f).rotations[j].as_dquat();
        let omega = |f: usize| RotVec::from_quat(q(f).inverse() * q(f + 1)).0 / dt;
        let mut previous = omega(0);
        for f in 1..frames - 1 {
            let current = omega(f);
            sum += ((current - previous) / dt).length_squared();
            count += 1;
            previous = current;
        }
    }
    (sum / count as f64).sqrt().to_degrees()
}
