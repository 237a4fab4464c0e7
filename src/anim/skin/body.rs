//! A body for any skeleton: a capsule round each bone, one closed surface from their smooth
//! union, weighted to its bones, so that a mocap clip plays as a skinned figure.
//!
//! The surface is the zero set of a signed-distance field: each bone (a segment from a joint
//! to a child or an End Site, in the rest pose) is a capsule of radius r = [`RADIUS_PER_HEIGHT`]
//! of the body height, and the capsules are joined by the polynomial smooth minimum of width
//! k = [`BLEND_PER_HEIGHT`] of the height (Quílez's `smin`), so that limbs meet in a fillet
//! rather than a crease; it is never above the plain minimum and at most k/4 below it, so the
//! surface lies between r and r + k/4 from the nearest bone. The field is sampled on a grid of cells of [`CELL_PER_HEIGHT`] of the
//! height, at least two cells of positive values round the body, and meshed by
//! `fast-surface-nets` (naive Surface Nets: one vertex per cell the surface crosses, a quad per
//! grid edge it crosses). With the padding, no quad is dropped at the grid's boundary and the
//! surface is closed. Where it pinches within a cell, four triangles meet at one edge; the
//! grid is then sampled again, a little finer and shifted ([`GRID_ATTEMPTS`]). Its triangles
//! are turned outward (positive volume).
//!
//! A vertex's weights come from its distance to each joint's bones (the nearest of them, for a
//! joint with several children) by the softmax of [`super::bind`]: exp(−dⱼ/σ)/Σₖ exp(−dₖ/σ) over
//! the four nearest joints, σ = [`SIGMA_PER_HEIGHT`] of the height. A bone belongs to the joint
//! it starts at, whose rotation moves it. Bodies are cached per skeleton ([`Body::cached`]):
//! the same joints and offsets give the same `Arc`.

use super::bind::Bone;
use super::{Influences, JointXform};
use crate::mocap::Skeleton;
use crate::mocap::clip::PoseRef;
use fast_surface_nets::ndshape::{RuntimeShape, Shape};
use fast_surface_nets::{SurfaceNetsBuffer, surface_nets};
use glam::DVec3;
use std::sync::{Arc, Mutex};

/// Capsule radius over the body height.
pub const RADIUS_PER_HEIGHT: f64 = 0.045;
/// Width of the smooth union over the body height.
pub const BLEND_PER_HEIGHT: f64 = 0.03;
/// Grid cell over the body height.
pub const CELL_PER_HEIGHT: f64 = 1.0 / 80.0;
/// Weight falloff σ over the body height.
pub const SIGMA_PER_HEIGHT: f64 = 0.01;
/// How many grids [`Body::new`] samples before it keeps the last: where the surface pinches
/// within a cell (two sheets closer than a cell), a grid face has its four edges crossed and
/// Surface Nets joins four triangles at one edge; another grid, a little finer and shifted,
/// resolves the pinch.
pub const GRID_ATTEMPTS: usize = 8;
/// Most grid points a body may sample (a skeleton spread far apart in space would otherwise
/// ask for an unbounded grid): the cell grows until the grid fits.
pub const MAX_GRID_POINTS: usize = 4_000_000;

/// A closed mesh round a skeleton's rest pose, weighted to its joints.
#[derive(Clone, Debug)]
pub struct Body {
    /// Rest-pose vertex positions, in the skeleton's units.
    pub rest: Vec<DVec3>,
    /// Triangles, counter-clockwise seen from outside.
    pub triangles: Vec<[u32; 3]>,
    /// One set of influences per vertex (joint indices of the skeleton).
    pub influences: Vec<Influences>,
    /// The bones the surface is built round, and the joint each belongs to.
    pub bones: Vec<(usize, Bone)>,
    /// The body height the sizes are relative to.
    pub height: f64,
}

/// The polynomial smooth minimum of `a` and `b` with blend width `k` (equal to `min` when
/// they differ by more than `k`).
fn smooth_min(a: f64, b: f64, k: f64) -> f64 {
    let h = (0.5 + 0.5 * (b - a) / k).clamp(0.0, 1.0);
    b + (a - b) * h - k * h * (1.0 - h)
}

/// The rest pose's bones: a segment from each joint to each child joint and End Site, owned by
/// the joint it starts at. A skeleton with a single point gets one bone of zero length there.
pub fn skeleton_bones(skeleton: &Skeleton) -> Vec<(usize, Bone)> {
    let rest: Vec<DVec3> = skeleton
        .rest_positions()
        .iter()
        .map(|p| p.as_dvec3())
        .collect();
    let parents = skeleton.point_parents();
    let mut bones: Vec<(usize, Bone)> = parents
        .iter()
        .enumerate()
        .filter_map(|(i, p)| {
            p.map(|p| {
                (
                    p,
                    Bone {
                        head: rest[p],
                        tail: rest[i],
                    },
                )
            })
        })
        .collect();
    if bones.is_empty() && !rest.is_empty() {
        bones.push((
            0,
            Bone {
                head: rest[0],
                tail: rest[0],
            },
        ));
    }
    bones
}

impl Body {
    /// Builds the body of `skeleton` (see the module's docs).
    pub fn new(skeleton: &Skeleton) -> Body {
        let height = f64::from(skeleton.body_height()).max(1e-6);
        let bones = skeleton_bones(skeleton);
        let r = RADIUS_PER_HEIGHT * height;
        let k = BLEND_PER_HEIGHT * height;
        let field = |p: DVec3| {
            bones
                .iter()
                .map(|(_, b)| b.distance(p) - r)
                .reduce(|a, b| smooth_min(a, b, k))
                .unwrap_or(1.0)
        };
        let (mut lo, mut hi) = (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY));
        for (_, b) in &bones {
            lo = lo.min(b.head).min(b.tail);
            hi = hi.max(b.head).max(b.tail);
        }
        // The field is below zero only within r of a bone; two cells more of positive values
        // on each side keep the surface off the grid's boundary.
        let mut cell = CELL_PER_HEIGHT * height;
        let dims = |cell: f64| {
            let span = (hi - lo + DVec3::splat(2.0 * r)) / cell;
            // Two cells of padding below (and up to one of shift), two above.
            [span.x, span.y, span.z].map(|s| s.ceil() as u32 + 6)
        };
        while dims(cell).iter().map(|&d| d as usize).product::<usize>() > MAX_GRID_POINTS {
            cell *= 1.25;
        }
        let base = cell;
        let mut mesh = (Vec::new(), Vec::new());
        for attempt in 0..GRID_ATTEMPTS {
            // Each attempt samples a grid a little finer and shifted by a fraction of a cell.
            let cell = base * (1.0 - 0.03 * attempt as f64);
            let shift = (DVec3::new(0.37, 0.61, 0.23) * attempt as f64).fract_gl() * cell;
            let origin = lo - DVec3::splat(r + 2.0 * cell) - shift;
            mesh = mesh_field(&field, origin, cell, dims(cell));
            if non_manifold_edges(&mesh.1) == 0 {
                break;
            }
        }
        let (rest, mut triangles) = mesh;
        if super::rig::posed_volume(&rest, &triangles) < 0.0 {
            for t in &mut triangles {
                t.swap(1, 2);
            }
        }
        let influences = joint_weights(&rest, &bones, SIGMA_PER_HEIGHT * height);
        Body {
            rest,
            triangles,
            influences,
            bones,
            height,
        }
    }

    /// The body of `skeleton`, built once per distinct skeleton (its joints' names, parents
    /// and offsets, and its End Sites) and shared after that.
    pub fn cached(skeleton: &Skeleton) -> Arc<Body> {
        static CACHE: Mutex<Vec<(Vec<u64>, Arc<Body>)>> = Mutex::new(Vec::new());
        let key = skeleton_key(skeleton);
        if let Ok(c) = CACHE.lock()
            && let Some((_, body)) = c.iter().find(|(k, _)| *k == key)
        {
            return body.clone();
        }
        let body = Arc::new(Body::new(skeleton));
        if let Ok(mut c) = CACHE.lock() {
            c.push((key, body.clone()));
        }
        body
    }
}

/// The field `field` sampled on a grid of `dims` points of `cell` from `origin` and meshed by
/// Surface Nets: positions in the field's space and triangles.
fn mesh_field(
    field: &impl Fn(DVec3) -> f64,
    origin: DVec3,
    cell: f64,
    dims: [u32; 3],
) -> (Vec<DVec3>, Vec<[u32; 3]>) {
    let shape = RuntimeShape::<u32, 3>::new(dims);
    let mut sdf = vec![1.0f32; shape.usize()];
    for (i, value) in sdf.iter_mut().enumerate() {
        let [x, y, z] = shape.delinearize(i as u32);
        let p = origin + DVec3::new(x as f64, y as f64, z as f64) * cell;
        *value = (field(p) / cell) as f32;
    }
    let mut buffer = SurfaceNetsBuffer::default();
    surface_nets(
        &sdf,
        &shape,
        [0; 3],
        [dims[0] - 1, dims[1] - 1, dims[2] - 1],
        &mut buffer,
    );
    let rest = buffer
        .positions
        .iter()
        .map(|p| origin + DVec3::new(p[0] as f64, p[1] as f64, p[2] as f64) * cell)
        .collect();
    let triangles = buffer
        .indices
        .chunks_exact(3)
        .map(|t| [t[0], t[1], t[2]])
        .collect();
    (rest, triangles)
}

/// How many edges of `triangles` are not used exactly once in each direction (0 for a closed,
/// consistently wound, edge-manifold mesh).
pub fn non_manifold_edges(triangles: &[[u32; 3]]) -> usize {
    let mut edges: std::collections::HashMap<(u32, u32), [u32; 2]> =
        std::collections::HashMap::with_capacity(triangles.len() * 3 / 2);
    for t in triangles {
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            edges.entry((a.min(b), a.max(b))).or_default()[usize::from(a > b)] += 1;
        }
    }
    edges.values().filter(|c| **c != [1, 1]).count()
}

/// What tells skeletons apart for the cache: every joint's name, parent and offset, every End
/// Site's parent and offset.
fn skeleton_key(skeleton: &Skeleton) -> Vec<u64> {
    use std::hash::{DefaultHasher, Hash, Hasher};
    let mut key = Vec::new();
    for j in &skeleton.joints {
        let mut h = DefaultHasher::new();
        j.name.hash(&mut h);
        key.push(h.finish());
        key.push(j.parent.map_or(u64::MAX, |p| p as u64));
        key.extend(j.offset.to_array().map(|c| u64::from(c.to_bits())));
    }
    for e in &skeleton.end_sites {
        key.push(e.parent as u64);
        key.extend(e.offset.to_array().map(|c| u64::from(c.to_bits())));
    }
    key
}

/// The influences of every vertex on the joints that own `bones`: the distance to a joint is
/// to the nearest of its bones, and the weights are the softmax exp(−d/σ) over the four nearest
/// joints (see [`super::bind`]).
pub fn joint_weights(positions: &[DVec3], bones: &[(usize, Bone)], sigma: f64) -> Vec<Influences> {
    let joints = bones.iter().map(|(j, _)| j + 1).max().unwrap_or(0);
    positions
        .iter()
        .map(|p| {
            let mut d = vec![f64::INFINITY; joints];
            for (j, b) in bones {
                d[*j] = d[*j].min(b.distance(*p));
            }
            let nearest = d.iter().copied().fold(f64::INFINITY, f64::min);
            let pairs: Vec<(u32, f64)> = d
                .iter()
                .enumerate()
                .filter(|(_, dj)| dj.is_finite())
                .map(|(j, dj)| (j as u32, (-(dj - nearest) / sigma).exp()))
                .collect();
            Influences::strongest(&pairs)
                .unwrap_or(Influences::one(bones.first().map_or(0, |(j, _)| *j as u32)))
        })
        .collect()
}

/// The skinning transforms of `pose`: each joint turns by its world rotation (the rest pose's
/// are the identity) about its rest position, which goes to its posed position.
pub fn pose_transforms(skeleton: &Skeleton, pose: PoseRef<'_>) -> Vec<JointXform> {
    let rest = skeleton.rest_positions();
    crate::anim::fk::world_transforms(skeleton, pose)
        .iter()
        .zip(&rest)
        .map(|(w, r)| JointXform {
            rotation: w.rotation.as_dquat(),
            rest_center: r.as_dvec3(),
            posed_center: glam::Vec3::from(w.translation).as_dvec3(),
        })
        .collect()
}
