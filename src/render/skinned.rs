//! A skinned mesh as the GPU path takes it ([`super::skin`]): bound once ([`SkinnedMesh`]), posed
//! by one method ([`SkinnedPose`]: its joints as the shader reads them, and a few of its
//! vertices, each joint's outermost, skinned on the CPU, which are what framing and the
//! screen boxes count the mesh as). Plain data, no GPU: demos build these and hand them over
//! in [`super::DrawData`].

use crate::anim::skin::simd::{PackedSkin, SkinPoseF32};
use crate::anim::skin::{Influences, Method, SkinError, SkinPose, rigid_log};
use glam::{DMat3, DQuat, DVec3, Vec3, Vec3A};
use std::sync::Arc;

/// Vertices per workgroup of the skinning passes (`@workgroup_size` in shaders/skin.wgsl).
pub(super) const WORKGROUP: u32 = 64;
/// Bytes per vertex of the bound mesh: its rest position (`vec4f`) and packed influences.
pub(super) const VERTEX_BYTES: u64 = 64;
/// Bytes per skinned vertex: position and normal, three `f32` each (the mesh pipeline's
/// vertex layout).
pub const SKINNED_BYTES: u64 = 24;
/// Floats per joint: three matrix columns, the translation, the dual quaternion's two halves,
/// the rest centre and the se(3) logarithm's two halves, a `vec4f` each.
pub(super) const JOINT_FLOATS: usize = 36;
pub(super) const JOINT_BYTES: u64 = JOINT_FLOATS as u64 * 4;
/// The directions (in the rest pose) along which each joint's outermost vertex joins the
/// outline: the 26 of a cube's faces, edges and corners.
fn outline_directions() -> impl Iterator<Item = Vec3A> {
    (0..27).filter(|&k| k != 13).map(|k| {
        Vec3A::new(
            (k % 3) as f32 - 1.0,
            ((k / 3) % 3) as f32 - 1.0,
            (k / 9) as f32 - 1.0,
        )
    })
}

/// Why a mesh cannot be skinned on the GPU.
#[derive(Debug, thiserror::Error)]
pub enum GpuSkinError {
    /// The rest positions and the influences differ in number.
    #[error("{positions} rest positions but {influences} influences")]
    Length { positions: usize, influences: usize },
    /// The mesh has no vertices or no triangles.
    #[error("the mesh has no vertices or no triangles")]
    Empty,
    /// A triangle names a vertex the mesh does not have.
    #[error("triangle {triangle} names vertex {index}; the mesh has {vertices}")]
    Triangle {
        triangle: usize,
        index: u32,
        vertices: usize,
    },
    /// The influences or the pose cannot be used.
    #[error(transparent)]
    Skin(#[from] SkinError),
    /// The adapter has no compute shaders (a GL ES 3.0 or WebGL 2 device).
    #[error("this GPU adapter has no compute shaders")]
    NoCompute,
    /// A buffer would exceed the storage binding limit, or the mesh the workgroups of one
    /// dispatch.
    #[error("{vertices} vertices need {bytes} bytes in one buffer; a device binds at most {limit}")]
    TooLarge {
        vertices: usize,
        bytes: u64,
        limit: u64,
    },
    /// The pose has fewer joints than the influences name.
    #[error("the pose has {pose} joints; the mesh's influences name {needed}")]
    Joints { pose: usize, needed: usize },
    /// The readback failed, or named a draw that was not prepared.
    #[error("reading the skinned vertices back failed")]
    Readback,
}

/// A mesh bound to its joints for the GPU: rest positions with packed influences, triangles,
/// each vertex's triangles (for its normal), and its outline.
pub struct SkinnedMesh {
    pub(super) rest: Vec<Vec3A>,
    pub(super) skin: PackedSkin,
    pub(super) indices: Vec<u32>,
    /// Vertex i's triangles are `corners[offsets[i]..offsets[i + 1]]`: the other two corners of
    /// each, in winding order, so that (b − p)×(c − p) is the triangle's normal at p.
    pub(super) offsets: Vec<u32>,
    pub(super) corners: Vec<[u32; 2]>,
    /// The outline: each joint's outermost vertices (of those it weighs most) along
    /// [`outline_directions`], with their influences.
    outline_rest: Vec<Vec3A>,
    outline_skin: PackedSkin,
}

impl SkinnedMesh {
    /// Binds `rest` (with one set of influences per vertex, on `joints` joints) and its
    /// triangles. The sizes are checked against the limits every device of kaiten's has
    /// (`Gpu::new` asks for wgpu's downlevel defaults).
    pub fn new(
        rest: &[DVec3],
        influences: &[Influences],
        joints: usize,
        triangles: &[[u32; 3]],
    ) -> Result<SkinnedMesh, GpuSkinError> {
        let n = rest.len();
        if influences.len() != n {
            return Err(GpuSkinError::Length {
                positions: n,
                influences: influences.len(),
            });
        }
        if n == 0 || triangles.is_empty() {
            return Err(GpuSkinError::Empty);
        }
        for (triangle, t) in triangles.iter().enumerate() {
            if let Some(&index) = t.iter().find(|&&i| i as usize >= n) {
                return Err(GpuSkinError::Triangle {
                    triangle,
                    index,
                    vertices: n,
                });
            }
        }
        let limits = wgpu::Limits::downlevel_defaults();
        let limit = limits.max_storage_buffer_binding_size;
        let bytes = n as u64 * VERTEX_BYTES;
        let groups = (n as u64).div_ceil(u64::from(WORKGROUP));
        if bytes > limit || groups > u64::from(limits.max_compute_workgroups_per_dimension) {
            return Err(GpuSkinError::TooLarge {
                vertices: n,
                bytes,
                limit,
            });
        }
        let skin = PackedSkin::new(influences, joints)?;
        let rest: Vec<Vec3A> = rest.iter().map(|p| p.as_vec3a()).collect();
        let mut counts = vec![0u32; n + 1];
        for t in triangles {
            for &i in t {
                counts[i as usize + 1] += 1;
            }
        }
        let offsets: Vec<u32> = counts
            .iter()
            .scan(0, |sum, c| {
                *sum += c;
                Some(*sum)
            })
            .collect();
        let mut filled = offsets.clone();
        let mut corners = vec![[0; 2]; triangles.len() * 3];
        for &[a, b, c] in triangles {
            for (p, q, r) in [(a, b, c), (b, c, a), (c, a, b)] {
                corners[filled[p as usize] as usize] = [q, r];
                filled[p as usize] += 1;
            }
        }
        let outline = outline(&rest, &skin);
        let outline_rest = outline.iter().map(|&i| rest[i]).collect();
        let outline_influences: Vec<Influences> = outline.iter().map(|&i| influences[i]).collect();
        let outline_skin = PackedSkin::new(&outline_influences, joints)?;
        Ok(SkinnedMesh {
            rest,
            skin,
            indices: triangles.iter().flatten().copied().collect(),
            offsets,
            corners,
            outline_rest,
            outline_skin,
        })
    }

    /// How many vertices it has.
    pub fn vertices(&self) -> usize {
        self.rest.len()
    }

    /// How many of its vertices are its outline.
    pub fn outline_len(&self) -> usize {
        self.outline_rest.len()
    }

    /// Its triangles' vertex indices, three a triangle.
    pub fn indices(&self) -> &[u32] {
        &self.indices
    }
}

/// Each joint's outermost vertex along each of [`outline_directions`], among the vertices it
/// weighs most: a vertex that one joint carries is where that joint's transform takes it, so
/// these bound what each joint carries however it turns, to within the directions' spacing.
fn outline(rest: &[Vec3A], skin: &PackedSkin) -> Vec<usize> {
    let directions: Vec<Vec3A> = outline_directions().collect();
    let mut best: Vec<Option<(f32, usize)>> = vec![None; skin.joint_count() * directions.len()];
    for (i, (p, inf)) in rest.iter().zip(skin.influences()).enumerate() {
        let w = inf.weights.to_array();
        let slot = (0..w.len()).fold(0, |b, k| if w[k] > w[b] { k } else { b });
        let joint = inf.joints[slot] as usize;
        for (d, dir) in directions.iter().enumerate() {
            let s = p.dot(*dir);
            let cell = &mut best[joint * directions.len() + d];
            if cell.is_none_or(|(b, _)| s > b) {
                *cell = Some((s, i));
            }
        }
    }
    let mut out: Vec<usize> = best.into_iter().flatten().map(|(_, i)| i).collect();
    out.sort_unstable();
    out.dedup();
    out
}

/// One pose of a [`SkinnedMesh`] by one method: its joints as the shader reads them, and its
/// outline skinned on the CPU (the f32 path), in the mesh's model space.
pub struct SkinnedPose {
    mesh: Arc<SkinnedMesh>,
    method: Method,
    pub(super) joints: Vec<[f32; JOINT_FLOATS]>,
    outline: Vec<Vec3>,
}

impl SkinnedPose {
    /// `mesh` in `pose` by `method`.
    pub fn new(
        mesh: Arc<SkinnedMesh>,
        pose: &SkinPose,
        method: Method,
    ) -> Result<SkinnedPose, GpuSkinError> {
        let needed = mesh.skin.joint_count();
        if pose.joints().len() < needed {
            return Err(GpuSkinError::Joints {
                pose: pose.joints().len(),
                needed,
            });
        }
        let joints = pose.joints()[..needed]
            .iter()
            .map(|x| {
                let m = DMat3::from_quat(x.rotation);
                let t = x.translation();
                let q = x.rotation;
                let d = DQuat::from_xyzw(t.x, t.y, t.z, 0.0) * q * 0.5;
                let (omega, v) = rigid_log(q, t);
                let columns = [
                    m.x_axis.extend(0.0),
                    m.y_axis.extend(0.0),
                    m.z_axis.extend(0.0),
                    t.extend(0.0),
                    glam::DVec4::from(q),
                    glam::DVec4::from(d),
                    x.rest_center.extend(0.0),
                    omega.extend(0.0),
                    v.extend(0.0),
                ];
                std::array::from_fn(|k| columns[k / 4][k % 4] as f32)
            })
            .collect();
        let mut outline = vec![Vec3A::ZERO; mesh.outline_rest.len()];
        SkinPoseF32::new(pose).skin(
            method,
            &mesh.outline_skin,
            &mesh.outline_rest,
            &mut outline,
        )?;
        Ok(SkinnedPose {
            outline: outline.into_iter().map(Vec3::from).collect(),
            mesh,
            method,
            joints,
        })
    }

    /// The mesh.
    pub fn mesh(&self) -> &Arc<SkinnedMesh> {
        &self.mesh
    }

    /// The method.
    pub fn method(&self) -> Method {
        self.method
    }

    /// The outline skinned: each joint's outermost vertices, in model space.
    pub fn outline(&self) -> &[Vec3] {
        &self.outline
    }
}
