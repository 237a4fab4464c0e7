//! Any mesh on any skeleton, measured as the twist rig is: `kaiten skin --bvh` (the body built
//! round the skeleton, [`super::body`]) and `--mesh` (a user's own mesh, in the skeleton's rest
//! pose and units, weighted to its bones as the body is).
//!
//! Per pose and method: the volume after skinning over the rest volume (a closed mesh only), and
//! the smallest section: over the mesh's flesh (vertices at least [`FLESH_FRACTION`] of the
//! median rest distance from their bones, so that a vertex on a bone's tip does not decide it),
//! the smallest ratio of a vertex's distance from its bones posed to its rest distance from
//! them, a vertex's bones being those of the joints it follows (so that a hand brought to the
//! body is not counted as the body collapsing). A limb that collapses onto its bone (the candy
//! wrapper) gives 0; a rigid move gives 1.

use super::bind::Bone;
use super::body::{Body, SIGMA_PER_HEIGHT, joint_weights, skeleton_bones};
use super::{Influences, JointXform, MAX_INFLUENCES, Method, SkinError, SkinPose};
use crate::mocap::Skeleton;
use crate::physics::mass::MassError;
use glam::DVec3;

/// Vertices nearer their nearest bone than this fraction of the median distance are left out of
/// the smallest section.
pub const FLESH_FRACTION: f64 = 0.5;

/// A mesh weighted to a skeleton's joints, with what its measures compare against.
#[derive(Debug)]
pub struct OnSkeleton {
    /// Rest-pose positions, in the skeleton's units.
    pub rest: Vec<DVec3>,
    /// Triangles.
    pub triangles: Vec<[u32; 3]>,
    /// One set of influences per vertex.
    pub influences: Vec<Influences>,
    /// The skeleton's bones, each with the joint that moves it.
    pub bones: Vec<(usize, Bone)>,
    /// The rest volume, or why the mesh has none (not closed).
    pub rest_volume: Result<f64, MassError>,
    /// The flesh's vertices and their rest distance from their nearest bone.
    flesh: Vec<(usize, f64)>,
}

/// What one method does to the mesh in one pose.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PoseMeasure {
    /// Volume after skinning over the rest volume; `None` for a mesh that is not closed.
    pub volume_ratio: Option<f64>,
    /// The smallest section (see the module's docs).
    pub min_section_ratio: f64,
}

/// Distance from `p` to the nearest bone of the joints `inf` follows, each moved by its joint's
/// transform.
fn nearest_bone(p: DVec3, inf: &Influences, bones: &[(usize, Bone)], xforms: &[JointXform]) -> f64 {
    let follows =
        |j: usize| (0..MAX_INFLUENCES).any(|k| inf.weights[k] > 0.0 && inf.joints[k] as usize == j);
    bones
        .iter()
        .filter(|(j, _)| follows(*j))
        .map(|(j, b)| {
            let x = &xforms[*j];
            Bone {
                head: x.apply(b.head),
                tail: x.apply(b.tail),
            }
            .distance(p)
        })
        .fold(f64::INFINITY, f64::min)
}

impl OnSkeleton {
    /// The body built round `skeleton` ([`Body::cached`]).
    pub fn body(skeleton: &Skeleton) -> OnSkeleton {
        let body = Body::cached(skeleton);
        OnSkeleton::with(
            body.rest.clone(),
            body.triangles.clone(),
            body.influences.clone(),
            body.bones.clone(),
        )
    }

    /// `rest` and `triangles` (a mesh in `skeleton`'s rest pose) weighted to its bones as the
    /// body is ([`joint_weights`], σ = [`SIGMA_PER_HEIGHT`] of the skeleton's height).
    pub fn fit(skeleton: &Skeleton, rest: Vec<DVec3>, triangles: Vec<[u32; 3]>) -> OnSkeleton {
        let bones = skeleton_bones(skeleton);
        let sigma = SIGMA_PER_HEIGHT * f64::from(skeleton.body_height());
        let influences = joint_weights(&rest, &bones, sigma);
        OnSkeleton::with(rest, triangles, influences, bones)
    }

    fn with(
        rest: Vec<DVec3>,
        triangles: Vec<[u32; 3]>,
        influences: Vec<Influences>,
        bones: Vec<(usize, Bone)>,
    ) -> OnSkeleton {
        let joints = bones.iter().map(|(j, _)| j + 1).max().unwrap_or(0);
        let identity = vec![JointXform::IDENTITY; joints];
        let distances: Vec<f64> = rest
            .iter()
            .zip(&influences)
            .map(|(p, inf)| nearest_bone(*p, inf, &bones, &identity))
            .collect();
        let mut sorted = distances.clone();
        sorted.sort_by(f64::total_cmp);
        let median = sorted.get(sorted.len() / 2).copied().unwrap_or(0.0);
        let flesh = distances
            .into_iter()
            .enumerate()
            .filter(|(_, d)| *d >= FLESH_FRACTION * median && *d > 0.0 && d.is_finite())
            .collect();
        let rest_volume = super::rig::volume(&rest, &triangles);
        OnSkeleton {
            rest,
            triangles,
            influences,
            bones,
            rest_volume,
            flesh,
        }
    }

    /// The largest distance of a vertex from its bones at rest: a mesh that is not in the
    /// skeleton's rest pose and units lies far from its bones.
    pub fn farthest_from_bones(&self) -> f64 {
        self.flesh.iter().map(|(_, d)| *d).fold(0.0, f64::max)
    }

    /// Skins the mesh into the pose `xforms` by `method` and measures it.
    pub fn measure(&self, method: Method, xforms: &[JointXform]) -> Result<PoseMeasure, SkinError> {
        let skinned = SkinPose::new(xforms)?.skin(method, &self.rest, &self.influences)?;
        let volume_ratio = self
            .rest_volume
            .as_ref()
            .ok()
            .map(|v| super::rig::posed_volume(&skinned, &self.triangles) / v);
        let min_section_ratio = self
            .flesh
            .iter()
            .map(|(i, d)| nearest_bone(skinned[*i], &self.influences[*i], &self.bones, xforms) / d)
            .fold(f64::INFINITY, f64::min);
        Ok(PoseMeasure {
            volume_ratio,
            min_section_ratio,
        })
    }
}
