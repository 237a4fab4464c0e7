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
//! influences, Alexa's per-joint logarithms taken on the CPU with the pose as there; it skins
//! the [`SkinnedPose`]s of [`super::skinned`].

use super::Gpu;
use super::skinned::{
    GpuSkinError, JOINT_BYTES, SKINNED_BYTES, SkinnedMesh, SkinnedPose, WORKGROUP,
};
use crate::anim::skin::Method;
use glam::Vec3;
use std::sync::Arc;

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

/// An unmapped buffer of `size` bytes: the renderer's growing buffers and the skinning pass's.
pub(super) fn buffer(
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
            let same = |g: &Group| Arc::ptr_eq(&g.mesh, pose.mesh());
            let g = match self.groups.iter().position(same) {
                Some(g) => g,
                None => {
                    let group = match old.iter().position(same) {
                        Some(i) => old.swap_remove(i),
                        None => Group::new(device, pose.mesh().clone()),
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
                let methods: Vec<u32> = members.iter().map(|&k| code(poses[k].method())).collect();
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
