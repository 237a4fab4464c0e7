//! GPU skinning: the skinned meshes a demo draws are skinned by compute passes
//! (`shaders/skin.wgsl`) straight into the vertex buffers the mesh renderer draws from: one pass
//! blends each vertex's joints by the four methods, a second takes each vertex's normal from
//! the skinned triangles around it.
//!
//! A compute pass that writes the vertex buffer, not skinning in the vertex shader, because:
//! the normals of a skinned mesh come from its skinned triangles (as the CPU path's
//! [`crate::mesh::MeshData::compute_normals`] does; LBS's blended matrix is not a rotation, so
//! turning rest normals by it would be wrong), which a vertex shader, seeing one vertex, cannot
//! take; a pose is skinned once however many passes draw it, and not at all while it stays
//! (the skinning demo's cells between slider moves); and the read-back check
//! ([`SkinPass::read_back`], `tests/anim/skin/gpu.rs`) reads the very buffer that is drawn.
//!
//! The shader is the f32 path's arithmetic ([`crate::anim::skin::simd`]) on the same packed
//! influences, Alexa's per-joint logarithms taken on the CPU with the pose as there. A mesh is
//! bound once ([`SkinnedMesh`]), a pose of it by one method is a [`SkinnedPose`]: its joints as
//! the shader reads them and a few of its vertices (each joint's outermost) skinned on the CPU,
//! which are what framing and the screen boxes count the mesh as.

use super::Gpu;
use crate::anim::skin::simd::{PackedSkin, SkinPoseF32};
use crate::anim::skin::{Influences, Method, SkinError, SkinPose, rigid_log};
use glam::{DMat3, DQuat, DVec3, Vec3, Vec3A};
use std::sync::Arc;

/// Vertices per workgroup (`@workgroup_size` in the shader).
const WORKGROUP: u32 = 64;
/// Bytes per vertex of the bound mesh: its rest position (`vec4f`) and packed influences.
const VERTEX_BYTES: u64 = 64;
/// Bytes per skinned vertex: position and normal, three `f32` each (the mesh pipeline's
/// vertex layout).
pub const SKINNED_BYTES: u64 = 24;
/// Floats per joint: three matrix columns, the translation, the dual quaternion's two halves,
/// the rest centre and the se(3) logarithm's two halves, a `vec4f` each.
const JOINT_FLOATS: usize = 36;
const JOINT_BYTES: u64 = JOINT_FLOATS as u64 * 4;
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
    rest: Vec<Vec3A>,
    skin: PackedSkin,
    indices: Vec<u32>,
    /// Vertex i's triangles are `corners[offsets[i]..offsets[i + 1]]`: the other two corners of
    /// each, in winding order, so that (b − p)×(c − p) is the triangle's normal at p.
    offsets: Vec<u32>,
    corners: Vec<[u32; 2]>,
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
    joints: Vec<[f32; JOINT_FLOATS]>,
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

/// A skinned vertex as the GPU wrote it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SkinnedVertex {
    /// Position, in model space.
    pub position: Vec3,
    /// Unit normal (+Y where the triangles around the vertex have no area).
    pub normal: Vec3,
}

/// A mesh on the GPU: its bound vertices, its triangles and each vertex's triangles, and the
/// chunks its poses are skinned into.
struct Group {
    mesh: Arc<SkinnedMesh>,
    /// The vertex count and the joint count (`Params` in the shader).
    params: wgpu::Buffer,
    vertices: wgpu::Buffer,
    offsets: wgpu::Buffer,
    corners: wgpu::Buffer,
    indices: wgpu::Buffer,
    chunks: Vec<Chunk>,
}

/// Poses of one mesh skinned by one pair of dispatches (one row of workgroups per pose): as
/// many as the binding limit lets one output buffer hold.
struct Chunk {
    instances: u32,
    joints: wgpu::Buffer,
    methods: wgpu::Buffer,
    out: wgpu::Buffer,
    skin: wgpu::BindGroup,
    normals: wgpu::BindGroup,
}

/// Where a prepared pose's vertices are: its group, chunk and instance in the chunk.
#[derive(Clone, Copy, Debug, Default)]
struct Slot {
    group: usize,
    chunk: usize,
    instance: u32,
}

/// The two compute pipelines and the meshes and poses of the last [`SkinPass::prepare`].
pub struct SkinPass {
    skin: wgpu::ComputePipeline,
    normals: wgpu::ComputePipeline,
    groups: Vec<Group>,
    slots: Vec<Slot>,
}

fn buffer(
    device: &wgpu::Device,
    label: &str,
    size: u64,
    usage: wgpu::BufferUsages,
) -> wgpu::Buffer {
    device.create_buffer(&wgpu::BufferDescriptor {
        label: Some(label),
        size,
        usage,
        mapped_at_creation: false,
    })
}

fn storage(
    device: &wgpu::Device,
    label: &str,
    bytes: &[u8],
    usage: wgpu::BufferUsages,
) -> wgpu::Buffer {
    wgpu::util::DeviceExt::create_buffer_init(
        device,
        &wgpu::util::BufferInitDescriptor {
            label: Some(label),
            contents: bytes,
            usage,
        },
    )
}

fn bind_group(
    device: &wgpu::Device,
    pipeline: &wgpu::ComputePipeline,
    entries: &[(u32, &wgpu::Buffer)],
) -> wgpu::BindGroup {
    device.create_bind_group(&wgpu::BindGroupDescriptor {
        label: Some("skin"),
        layout: &pipeline.get_bind_group_layout(0),
        entries: &entries
            .iter()
            .map(|&(binding, b)| wgpu::BindGroupEntry {
                binding,
                resource: b.as_entire_binding(),
            })
            .collect::<Vec<_>>(),
    })
}

/// The shader's code for a method (`Params.method` in shaders/skin.wgsl).
fn code(method: Method) -> u32 {
    match method {
        Method::Lbs => 0,
        Method::Dqs => 1,
        Method::QExp => 2,
        Method::Alexa => 3,
    }
}

impl Group {
    fn new(device: &wgpu::Device, mesh: Arc<SkinnedMesh>) -> Group {
        let words: Vec<u32> = mesh
            .rest
            .iter()
            .zip(mesh.skin.influences())
            .flat_map(|(p, inf)| {
                let w = inf.weights.to_array().map(f32::to_bits);
                let j = inf.joints;
                let one = 1f32.to_bits();
                let (x, y, z) = (p.x.to_bits(), p.y.to_bits(), p.z.to_bits());
                [
                    x, y, z, one, w[0], w[1], w[2], w[3], j[0], j[1], j[2], j[3], inf.pivot,
                    inf.center, 0, 0,
                ]
            })
            .collect();
        let params = [mesh.vertices() as u32, mesh.skin.joint_count() as u32, 0, 0];
        let uniform = wgpu::BufferUsages::UNIFORM;
        let read = wgpu::BufferUsages::STORAGE;
        Group {
            params: storage(
                device,
                "skin params",
                bytemuck::cast_slice(&params),
                uniform,
            ),
            vertices: storage(device, "skin vertices", bytemuck::cast_slice(&words), read),
            offsets: storage(
                device,
                "skin offsets",
                bytemuck::cast_slice(&mesh.offsets),
                read,
            ),
            corners: storage(
                device,
                "skin corners",
                bytemuck::cast_slice(&mesh.corners),
                read,
            ),
            indices: storage(
                device,
                "skinned indices",
                bytemuck::cast_slice(&mesh.indices),
                wgpu::BufferUsages::INDEX,
            ),
            chunks: Vec::new(),
            mesh,
        }
    }

    /// Room for `instances` poses, bound to the pipelines.
    fn chunk(&self, device: &wgpu::Device, pass: &Pipelines<'_>, instances: u32) -> Chunk {
        let n = self.mesh.vertices() as u64;
        let joints = self.mesh.skin.joint_count().max(1) as u64;
        let k = u64::from(instances);
        let copy = wgpu::BufferUsages::COPY_DST;
        let joints = buffer(
            device,
            "skin joints",
            k * joints * JOINT_BYTES,
            wgpu::BufferUsages::STORAGE | copy,
        );
        let methods = buffer(
            device,
            "skin methods",
            k * 4,
            wgpu::BufferUsages::STORAGE | copy,
        );
        let out = buffer(
            device,
            "skinned vertices",
            k * n * SKINNED_BYTES,
            wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_SRC,
        );
        let skin = bind_group(
            device,
            pass.skin,
            &[
                (0, &self.params),
                (1, &self.vertices),
                (2, &joints),
                (3, &methods),
                (4, &out),
            ],
        );
        let normals = bind_group(
            device,
            pass.normals,
            &[
                (0, &self.params),
                (4, &out),
                (5, &self.offsets),
                (6, &self.corners),
            ],
        );
        Chunk {
            instances,
            joints,
            methods,
            out,
            skin,
            normals,
        }
    }
}

/// The pipelines a chunk is bound to.
struct Pipelines<'a> {
    skin: &'a wgpu::ComputePipeline,
    normals: &'a wgpu::ComputePipeline,
}

impl SkinPass {
    /// The pipelines, on an adapter with compute shaders.
    pub fn new(gpu: &Gpu) -> Result<SkinPass, GpuSkinError> {
        if !gpu
            .adapter
            .get_downlevel_capabilities()
            .flags
            .contains(wgpu::DownlevelFlags::COMPUTE_SHADERS)
        {
            return Err(GpuSkinError::NoCompute);
        }
        let device = &gpu.device;
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("skin"),
            source: wgpu::ShaderSource::Wgsl(include_str!("../../shaders/skin.wgsl").into()),
        });
        let pipeline = |entry: &str| {
            device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
                label: Some(entry),
                layout: None,
                module: &module,
                entry_point: Some(entry),
                compilation_options: Default::default(),
                cache: None,
            })
        };
        Ok(SkinPass {
            skin: pipeline("skin"),
            normals: pipeline("normals"),
            groups: Vec::new(),
            slots: Vec::new(),
        })
    }

    /// Uploads what `poses` need: each mesh once (kept from the last call while it is the same
    /// `Arc`), the joints and methods of every pose. [`SkinPass::record`] then skins them.
    pub fn prepare(&mut self, gpu: &Gpu, poses: &[&SkinnedPose]) {
        let device = &gpu.device;
        let mut old = std::mem::take(&mut self.groups);
        let mut members: Vec<Vec<usize>> = Vec::new();
        for (k, pose) in poses.iter().enumerate() {
            let same = |g: &Group| Arc::ptr_eq(&g.mesh, &pose.mesh);
            let g = match self.groups.iter().position(same) {
                Some(g) => g,
                None => {
                    let group = match old.iter().position(same) {
                        Some(i) => old.swap_remove(i),
                        None => Group::new(device, pose.mesh.clone()),
                    };
                    self.groups.push(group);
                    members.push(Vec::new());
                    self.groups.len() - 1
                }
            };
            members[g].push(k);
        }
        let limits = device.limits();
        let limit = limits
            .max_storage_buffer_binding_size
            .min(limits.max_buffer_size);
        let most = u64::from(limits.max_compute_workgroups_per_dimension);
        let pipelines = Pipelines {
            skin: &self.skin,
            normals: &self.normals,
        };
        self.slots = vec![Slot::default(); poses.len()];
        for (g, group) in self.groups.iter_mut().enumerate() {
            let n = group.mesh.vertices() as u64;
            let joints = group.mesh.skin.joint_count().max(1) as u64;
            let per_chunk = (limit / (n * SKINNED_BYTES))
                .min(limit / (joints * JOINT_BYTES))
                .min(most)
                .max(1) as usize;
            let sizes: Vec<u32> = members[g]
                .chunks(per_chunk)
                .map(|c| c.len() as u32)
                .collect();
            if group
                .chunks
                .iter()
                .map(|c| c.instances)
                .ne(sizes.iter().copied())
            {
                group.chunks = sizes
                    .iter()
                    .map(|&instances| group.chunk(device, &pipelines, instances))
                    .collect();
            }
            for (c, members) in members[g].chunks(per_chunk).enumerate() {
                let chunk = &group.chunks[c];
                let joints: Vec<f32> = members
                    .iter()
                    .flat_map(|&k| poses[k].joints.iter().flatten().copied())
                    .collect();
                let methods: Vec<u32> = members.iter().map(|&k| code(poses[k].method)).collect();
                gpu.queue
                    .write_buffer(&chunk.joints, 0, bytemuck::cast_slice(&joints));
                gpu.queue
                    .write_buffer(&chunk.methods, 0, bytemuck::cast_slice(&methods));
                for (i, &k) in members.iter().enumerate() {
                    self.slots[k] = Slot {
                        group: g,
                        chunk: c,
                        instance: i as u32,
                    };
                }
            }
        }
    }

    /// Records the skinning of every prepared pose: positions in one pass, then normals in a
    /// second (which reads the first's positions).
    pub fn record(&self, encoder: &mut wgpu::CommandEncoder) {
        for (pipeline, normals) in [(&self.skin, false), (&self.normals, true)] {
            let mut pass = encoder.begin_compute_pass(&wgpu::ComputePassDescriptor {
                label: Some(if normals { "skin normals" } else { "skin" }),
                timestamp_writes: None,
            });
            pass.set_pipeline(pipeline);
            for group in &self.groups {
                let groups = (group.mesh.vertices() as u32).div_ceil(WORKGROUP);
                for chunk in &group.chunks {
                    pass.set_bind_group(0, if normals { &chunk.normals } else { &chunk.skin }, &[]);
                    pass.dispatch_workgroups(groups, chunk.instances, 1);
                }
            }
        }
    }

    /// How many poses were prepared.
    pub fn len(&self) -> usize {
        self.slots.len()
    }

    /// Whether none were.
    pub fn is_empty(&self) -> bool {
        self.slots.is_empty()
    }

    /// Pose `k`'s skinned vertices (position and normal, [`SKINNED_BYTES`] each), and its
    /// mesh's triangles: what the mesh renderer draws.
    pub(super) fn buffers(&self, k: usize) -> (wgpu::BufferSlice<'_>, &wgpu::Buffer, u32) {
        let (group, chunk, range) = self.place(k);
        (
            chunk.out.slice(range),
            &group.indices,
            group.mesh.indices.len() as u32,
        )
    }

    fn place(&self, k: usize) -> (&Group, &Chunk, std::ops::Range<u64>) {
        let slot = self.slots[k];
        let group = &self.groups[slot.group];
        let chunk = &group.chunks[slot.chunk];
        let size = group.mesh.vertices() as u64 * SKINNED_BYTES;
        let start = u64::from(slot.instance) * size;
        (group, chunk, start..start + size)
    }

    /// Reads pose `k`'s skinned vertices back (waits for the GPU): the tests' check of what is
    /// drawn against the CPU reference.
    pub fn read_back(&self, gpu: &Gpu, k: usize) -> Result<Vec<SkinnedVertex>, GpuSkinError> {
        if k >= self.slots.len() {
            return Err(GpuSkinError::Readback);
        }
        let (_, chunk, range) = self.place(k);
        let size = range.end - range.start;
        let readback = buffer(
            &gpu.device,
            "skin readback",
            size,
            wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
        );
        let mut encoder = gpu
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("skin readback"),
            });
        encoder.copy_buffer_to_buffer(&chunk.out, range.start, &readback, 0, size);
        gpu.queue.submit([encoder.finish()]);
        let (tx, rx) = std::sync::mpsc::channel();
        readback.slice(..).map_async(wgpu::MapMode::Read, move |r| {
            // The receiver outlives the poll below; a failed send only means nobody waits.
            let _ = tx.send(r);
        });
        let _ = gpu.device.poll(wgpu::PollType::wait_indefinitely());
        rx.recv()
            .unwrap_or(Err(wgpu::BufferAsyncError))
            .map_err(|_| GpuSkinError::Readback)?;
        let mapped = readback
            .slice(..)
            .get_mapped_range()
            .map_err(|_| GpuSkinError::Readback)?;
        let floats: &[f32] = bytemuck::cast_slice(&mapped);
        let out = floats
            .chunks_exact(6)
            .map(|c| SkinnedVertex {
                position: Vec3::new(c[0], c[1], c[2]),
                normal: Vec3::new(c[3], c[4], c[5]),
            })
            .collect();
        drop(mapped);
        readback.unmap();
        Ok(out)
    }
}
