//! The twist rig (a cylinder on two joints) and the two measures of a skinned mesh: volume
//! against the rest pose, and the smallest distance of a section's vertices from the bones.
//!
//! The rig is the one `kaiten skin --rig twist` and the tests use: a cylinder of radius 1 and
//! length 4 along +Y (y from 0 to 4), a ring of vertices every 0.01 in y (401 rings) and
//! `segments` around (64 by default), closed by a fan at each end; joint 0 at the origin,
//! joint 1 at (0, 2, 0); bone 1 twisted about +Y and then bent about +X at joint 1; a vertex at
//! height y follows joint 1 with weight w = clamp(y − 1.5, 0, 1) and joint 0 with 1 − w.

use super::{Influences, JointXform, Method, SkinError, SkinPose};
use crate::physics::mass::{MassError, MassProperties};
use glam::{DQuat, DVec3};

/// Radius of the twist rig's cylinder.
pub const RADIUS: f64 = 1.0;
/// Length of the twist rig's cylinder (along +Y from the origin).
pub const LENGTH: f64 = 4.0;
/// Rings per unit of length (one every 0.01).
pub const RINGS_PER_UNIT: usize = 100;
/// Vertices around each ring by default.
pub const SEGMENTS: usize = 64;
/// Joint 1, where bone 1 twists and bends.
pub const JOINT1: DVec3 = DVec3::new(0.0, 2.0, 0.0);

/// A mesh bound to a skeleton: rest positions, closed triangles, influences, and which
/// vertices form the sections measured by [`min_section_ratio`].
#[derive(Clone, Debug)]
pub struct Rig {
    /// Rest-pose vertex positions.
    pub rest: Vec<DVec3>,
    /// Triangles, counter-clockwise seen from outside; the surface is closed.
    pub triangles: Vec<[u32; 3]>,
    /// One set of influences per vertex.
    pub influences: Vec<Influences>,
    /// The vertices that lie on the cylinder's rings (the caps' centres are on the axis and are
    /// not).
    pub ring_vertices: std::ops::Range<usize>,
    /// The rest radius the sections are compared with.
    pub radius: f64,
}

/// The twist rig with `segments` vertices around each ring (at least 3).
pub fn twist_rig(segments: usize) -> Rig {
    twist_rig_with(segments, RINGS_PER_UNIT)
}

/// The twist rig's cylinder, joints and weights with `segments` vertices around each ring (at
/// least 3) and `rings_per_unit` rings per unit of length (at least 2): a coarser copy to draw,
/// whose ring at y = 2 (w = ½) is still exact when `rings_per_unit` is even.
pub fn twist_rig_with(segments: usize, rings_per_unit: usize) -> Rig {
    let segments = segments.max(3);
    let rings_per_unit = rings_per_unit.max(2);
    let rings = (LENGTH as usize) * rings_per_unit + 1;
    let mut rest = Vec::with_capacity(rings * segments + 2);
    let mut influences = Vec::with_capacity(rest.capacity());
    for k in 0..rings {
        // k / 100 rather than k·0.01, so that the ring at y = 2 (w = ½) is exact.
        let y = k as f64 / rings_per_unit as f64;
        let w = (y - 1.5).clamp(0.0, 1.0);
        for j in 0..segments {
            let phi = std::f64::consts::TAU * j as f64 / segments as f64;
            rest.push(DVec3::new(RADIUS * phi.cos(), y, RADIUS * phi.sin()));
            influences.push(Influences::two(0, 1, w));
        }
    }
    let ring_vertices = 0..rest.len();
    let bottom = rest.len() as u32;
    rest.push(DVec3::ZERO);
    influences.push(Influences::one(0));
    let top = rest.len() as u32;
    rest.push(DVec3::new(0.0, LENGTH, 0.0));
    influences.push(Influences::one(1));

    let s = segments as u32;
    let at = |k: usize, j: u32| (k as u32) * s + (j % s);
    let mut triangles = Vec::with_capacity(2 * segments * rings);
    for k in 0..rings - 1 {
        for j in 0..s {
            // a = (k, j), b one ring up, c one step around, d both: (a, b, c) and (b, d, c) face
            // outward (∂/∂y × ∂/∂φ points away from the axis).
            let (a, b, c, d) = (at(k, j), at(k + 1, j), at(k, j + 1), at(k + 1, j + 1));
            triangles.push([a, b, c]);
            triangles.push([b, d, c]);
        }
    }
    for j in 0..s {
        triangles.push([bottom, at(0, j), at(0, j + 1)]);
        triangles.push([top, at(rings - 1, j + 1), at(rings - 1, j)]);
    }
    Rig {
        rest,
        triangles,
        influences,
        ring_vertices,
        radius: RADIUS,
    }
}

/// The rotation of bone 1: a twist about +Y, then a bend about +X (radians).
pub fn twist_rotation(twist: f64, bend: f64) -> DQuat {
    DQuat::from_rotation_x(bend) * DQuat::from_rotation_y(twist)
}

/// The two joints of the twist rig posed: joint 0 at rest, joint 1 rotated about itself.
pub fn twist_pose(twist: f64, bend: f64) -> [JointXform; 2] {
    [
        JointXform::IDENTITY,
        JointXform::about(JOINT1, twist_rotation(twist, bend)),
    ]
}

/// The volume a closed mesh encloses ([`MassProperties::from_mesh`], divergence theorem),
/// after checking that it is closed.
pub fn volume(positions: &[DVec3], triangles: &[[u32; 3]]) -> Result<f64, MassError> {
    MassProperties::from_mesh(positions, triangles, 1.0).map(|m| m.volume)
}

/// The signed volume Σ p₀·(p₁ × p₂)/6 of a triangle mesh, without the closedness check: the
/// same integral as [`volume`], for a skinned mesh whose triangles are the rest mesh's, which
/// [`volume`] has already checked (skinning moves vertices, never the connectivity).
pub fn posed_volume(positions: &[DVec3], triangles: &[[u32; 3]]) -> f64 {
    triangles
        .iter()
        .map(|t| {
            let [a, b, c] = t.map(|i| positions[i as usize]);
            a.dot(b.cross(c))
        })
        .sum::<f64>()
        / 6.0
}

/// Distance from p to the segment a–b.
fn to_segment(p: DVec3, a: DVec3, b: DVec3) -> f64 {
    let ab = b - a;
    let t = ((p - a).dot(ab) / ab.length_squared()).clamp(0.0, 1.0);
    (p - (a + ab * t)).length()
}

/// The smallest distance of a ring vertex from the posed bones (joint 0 to joint 1, and joint 1
/// on along bone 1's rotated axis to the end of the cylinder), over the rest radius.
pub fn min_section_ratio(rig: &Rig, skinned: &[DVec3], bend_rotation: DQuat) -> f64 {
    let end = JOINT1 + bend_rotation * DVec3::new(0.0, LENGTH - JOINT1.y, 0.0);
    skinned[rig.ring_vertices.clone()]
        .iter()
        .map(|p| to_segment(*p, DVec3::ZERO, JOINT1).min(to_segment(*p, JOINT1, end)))
        .fold(f64::INFINITY, f64::min)
        / rig.radius
}

/// What one method does to the twist rig in one pose.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TwistMeasure {
    /// The method.
    pub method: Method,
    /// Volume after skinning over the rest volume.
    pub volume_ratio: f64,
    /// Smallest distance of a ring vertex from the posed bones over the rest radius.
    pub min_section_ratio: f64,
}

/// Skins `rig` with the twist rig's pose (`twist`, `bend` in radians) by `method` and measures
/// it. `rest_volume` is [`volume`] of the rest mesh (taken, and the mesh checked closed, once
/// by the caller); the posed volume is [`posed_volume`].
pub fn measure_twist(
    rig: &Rig,
    rest_volume: f64,
    method: Method,
    twist: f64,
    bend: f64,
) -> Result<TwistMeasure, SkinError> {
    let pose = SkinPose::new(&twist_pose(twist, bend))?;
    let skinned = pose.skin(method, &rig.rest, &rig.influences)?;
    let v = posed_volume(&skinned, &rig.triangles);
    Ok(TwistMeasure {
        method,
        volume_ratio: v / rest_volume,
        min_section_ratio: min_section_ratio(rig, &skinned, DQuat::from_rotation_x(bend)),
    })
}

/// The twist angles (degrees) of the volume-against-twist curve that the claims row and the
/// demo show: 0 to 180 in steps of 15.
pub const SWEEP_DEG: [f64; 13] = [
    0.0, 15.0, 30.0, 45.0, 60.0, 75.0, 90.0, 105.0, 120.0, 135.0, 150.0, 165.0, 180.0,
];

/// [`measure_twist`] at each twist of [`SWEEP_DEG`], with the bend `bend` (radians).
pub fn twist_sweep(
    rig: &Rig,
    rest_volume: f64,
    method: Method,
    bend: f64,
) -> Result<Vec<TwistMeasure>, SkinError> {
    SWEEP_DEG
        .iter()
        .map(|d| measure_twist(rig, rest_volume, method, d.to_radians(), bend))
        .collect()
}
