//! Weights from bones: each vertex follows the bones nearest to it, with weights that fall off
//! smoothly with distance, and the bunny's small procedural skeleton.
//!
//! A bone is a segment from its joint to the next joint (or its tip). A vertex at distance dⱼ
//! from bone j gets the weight exp(−dⱼ/σ) / Σₖ exp(−dₖ/σ) over the `MAX_INFLUENCES` nearest
//! bones: a softmax of the negated distances. The weights are continuous in the vertex position
//! and change by at most 1/(2σ) per unit of distance: a distance to a segment is 1-Lipschitz,
//! and ∇wⱼ = wⱼ·Σₖ wₖ·(∇dₖ − ∇dⱼ)/σ has length at most wⱼ(1 − wⱼ)·2/σ ≤ 1/(2σ). So
//! neighbouring vertices get nearby weights and no seam appears between bones (dropping the
//! fifth and later bones, which only a skeleton of more than four bones has, is where that
//! bound could break, by at most the dropped weights). Unlike an inverse-distance weight it
//! depends only on the differences of the distances, so a vertex deep in a thick body (the
//! bunny's haunches, 0.4 from their bone) is as much its nearest bone's as one on the bone.

use super::Influences;
use glam::DVec3;

/// A bone: the segment its joint's influence is measured from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bone {
    /// Where the bone starts: its joint's rest position (the centre it turns about).
    pub head: DVec3,
    /// Where it ends.
    pub tail: DVec3,
}

impl Bone {
    /// Distance from p to the segment.
    pub fn distance(&self, p: DVec3) -> f64 {
        let ab = self.tail - self.head;
        let len2 = ab.length_squared();
        let t = if len2 > 0.0 {
            ((p - self.head).dot(ab) / len2).clamp(0.0, 1.0)
        } else {
            0.0
        };
        (p - (self.head + ab * t)).length()
    }
}

/// The influences of every vertex on `bones` (joint j is bone j), with falloff `sigma`: a
/// bone 3σ farther than the nearest gets e⁻³ ≈ 5 % of the nearest's weight.
pub fn bone_weights(positions: &[DVec3], bones: &[Bone], sigma: f64) -> Vec<Influences> {
    positions
        .iter()
        .map(|p| {
            let d: Vec<f64> = bones.iter().map(|b| b.distance(*p)).collect();
            let nearest = d.iter().copied().fold(f64::INFINITY, f64::min);
            // Shifted by the nearest distance so that the largest term is exp(0) = 1: the same
            // ratios, never an underflow to all zeros.
            let pairs: Vec<(u32, f64)> = d
                .iter()
                .enumerate()
                .map(|(j, dj)| (j as u32, (-(dj - nearest) / sigma).exp()))
                .collect();
            // Some weight is 1 for finite positions and sigma > 0; a non-finite position falls
            // back to the first bone.
            Influences::strongest(&pairs).unwrap_or(Influences::one(0))
        })
        .collect()
}

/// The bunny's joints, parents first: body, neck, head, ears.
pub const BUNNY_JOINTS: [&str; 4] = ["body", "neck", "head", "ears"];

/// The bunny's procedural skeleton in the bundled mesh's normalised model space
/// ([`crate::mesh::MeshData::bunny`]: centred, radius 1, facing −X, +Y up): body from the
/// haunches to the shoulders, neck, head to the nose, ears from their base to their tips. Each
/// bone's head is its joint; a bone's tail is the next joint along the chain.
pub fn bunny_bones() -> [Bone; 4] {
    let body = DVec3::new(0.35, -0.35, 0.12);
    let neck = DVec3::new(-0.2, 0.0, 0.15);
    let head = DVec3::new(-0.45, 0.12, 0.18);
    let ears = DVec3::new(-0.45, 0.35, 0.02);
    [
        Bone {
            head: body,
            tail: neck,
        },
        Bone {
            head: neck,
            tail: head,
        },
        Bone {
            head,
            tail: DVec3::new(-0.72, 0.14, 0.21),
        },
        Bone {
            head: ears,
            tail: DVec3::new(-0.25, 0.66, -0.29),
        },
    ]
}

/// The bunny's parent of each joint (`u32::MAX` for the body): the ears hang from the head.
pub const BUNNY_PARENTS: [u32; 4] = [u32::MAX, 0, 1, 2];

/// The falloff the bunny's weights use: a twentieth of its radius.
pub const BUNNY_SIGMA: f64 = 0.05;

/// Skinning transforms of a chain posed by local rotations: joint j turns by `local[j]` about
/// its rest centre, after its parent's transform (`parents[j]` < j, `u32::MAX` for a root):
/// world rotation Rⱼ = R_parent·localⱼ, and the joint's centre goes where its parent takes it.
/// A parent index that is not before its child is treated as a root.
pub fn chain_pose(
    parents: &[u32],
    rest_centers: &[DVec3],
    local: &[glam::DQuat],
) -> Vec<super::JointXform> {
    let mut out: Vec<super::JointXform> = Vec::with_capacity(parents.len());
    for (j, (&p, &c)) in parents.iter().zip(rest_centers).enumerate() {
        let l = local.get(j).copied().unwrap_or(glam::DQuat::IDENTITY);
        let x = match out.get(p as usize).filter(|_| (p as usize) < j) {
            Some(parent) => super::JointXform {
                rotation: parent.rotation * l,
                rest_center: c,
                posed_center: parent.apply(c),
            },
            None => super::JointXform::about(c, l),
        };
        out.push(x);
    }
    out
}
