//! The lit mesh renderer: instanced triangle meshes with a transform and a colour (alpha < 1 for
//! ghost poses) per instance, and skinned meshes, drawn from the vertex buffers the GPU skins
//! them into ([`super::skin::SkinPass`]), skinned again only when a pose changes.
//! Shader: shaders/mesh.wgsl.

use super::skin::SkinPass;
use super::{
    ColorTarget, DynamicBuffer, Gpu, MeshInstance, MeshKind, PipelineSpec, SkinnedDraw,
    scene_pipeline, shapes,
};
use crate::mesh::MeshData;
use std::sync::Arc;
use wgpu::util::DeviceExt;

/// Keep in sync with `VertexIn` in shaders/mesh.wgsl and the skinned vertices of
/// shaders/skin.wgsl ([`super::skinned::SKINNED_BYTES`]).
#[repr(C)]
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
struct Vertex {
    pos: [f32; 3],
    normal: [f32; 3],
}

/// Keep in sync with `Instance` in shaders/mesh.wgsl.
#[repr(C)]
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
struct MeshInstanceGpu {
    world_from_model: [[f32; 4]; 4],
    normal_from_model: [[f32; 4]; 3],
    color: [f32; 4],
}

impl MeshInstanceGpu {
    fn new(inst: &MeshInstance) -> Self {
        // Inverse transpose keeps normals perpendicular under the non-uniform scale of bones;
        // a degenerate (zero-scale) transform falls back to the plain matrix.
        let m3 = glam::Mat3::from_mat4(inst.transform);
        let n = if m3.determinant().abs() > 1e-12 {
            m3.inverse().transpose()
        } else {
            m3
        };
        Self {
            world_from_model: inst.transform.to_cols_array_2d(),
            normal_from_model: [
                n.x_axis.extend(0.0).to_array(),
                n.y_axis.extend(0.0).to_array(),
                n.z_axis.extend(0.0).to_array(),
            ],
            color: inst.color,
        }
    }
}

/// One mesh on the GPU.
struct GpuMesh {
    vertices: wgpu::Buffer,
    indices: wgpu::Buffer,
    index_count: u32,
}

impl GpuMesh {
    fn new(device: &wgpu::Device, mesh: &MeshData) -> Self {
        let vertices: Vec<Vertex> = mesh
            .positions
            .iter()
            .zip(&mesh.normals)
            .map(|(&pos, &normal)| Vertex { pos, normal })
            .collect();
        Self {
            vertices: device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some("mesh vertices"),
                contents: bytemuck::cast_slice(&vertices),
                usage: wgpu::BufferUsages::VERTEX,
            }),
            indices: device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some("mesh indices"),
                contents: bytemuck::cast_slice(&mesh.indices),
                usage: wgpu::BufferUsages::INDEX,
            }),
            index_count: mesh.indices.len() as u32,
        }
    }
}

/// A run of instances of one mesh in the instance buffer.
struct Batch {
    mesh: MeshKind,
    instances: std::ops::Range<u32>,
}

/// Owns the two mesh pipelines (opaque, ghost), the meshes and the per-frame instances.
pub(super) struct MeshRenderer {
    opaque: wgpu::RenderPipeline,
    transparent: wgpu::RenderPipeline,
    meshes: Vec<GpuMesh>,
    instances: DynamicBuffer,
    opaque_batches: Vec<Batch>,
    transparent_batches: Vec<Batch>,
    /// The skinning passes (`None` on an adapter without compute shaders, which then draws
    /// no skinned meshes).
    skin: Option<SkinPass>,
    /// The instance (transform and colour) of each skinned draw of this frame.
    skinned_instances: Vec<u32>,
    /// The poses last skinned: a frame with the same `Arc`s draws what they left.
    skinned: Vec<Arc<super::skinned::SkinnedPose>>,
}

impl MeshRenderer {
    pub(super) fn new(
        gpu: &Gpu,
        layout: &wgpu::PipelineLayout,
        target: ColorTarget,
        subject: &MeshData,
    ) -> Self {
        let device = &gpu.device;
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("mesh.wgsl"),
            source: wgpu::ShaderSource::Wgsl(include_str!("../../shaders/mesh.wgsl").into()),
        });
        let buffers = [
            Some(wgpu::VertexBufferLayout {
                array_stride: std::mem::size_of::<Vertex>() as u64,
                step_mode: wgpu::VertexStepMode::Vertex,
                attributes: &wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3],
            }),
            Some(wgpu::VertexBufferLayout {
                array_stride: std::mem::size_of::<MeshInstanceGpu>() as u64,
                step_mode: wgpu::VertexStepMode::Instance,
                attributes: &wgpu::vertex_attr_array![
                    2 => Float32x4, 3 => Float32x4, 4 => Float32x4, 5 => Float32x4,
                    6 => Float32x4, 7 => Float32x4, 8 => Float32x4, 9 => Float32x4
                ],
            }),
        ];
        let pipeline = |transparent: bool| {
            let spec = PipelineSpec {
                label: if transparent { "mesh ghost" } else { "mesh" },
                module: &module,
                buffers: &buffers,
                topology: wgpu::PrimitiveTopology::TriangleList,
                // Ghosts cull back faces so a see-through pose shows one layer, not its inside.
                cull_mode: transparent.then_some(wgpu::Face::Back),
                depth_test: true,
                depth_write: !transparent,
                blend: transparent,
                constants: &[],
            };
            scene_pipeline(device, layout, target, spec)
        };
        let meshes = MeshKind::ALL
            .iter()
            .map(|kind| match kind {
                MeshKind::Subject => GpuMesh::new(device, subject),
                MeshKind::Sphere => GpuMesh::new(device, &shapes::sphere(24, 16)),
                MeshKind::Joint => GpuMesh::new(device, &shapes::sphere(12, 8)),
                MeshKind::Bone => GpuMesh::new(device, &shapes::bone()),
                MeshKind::Ring => GpuMesh::new(device, &shapes::torus(64, 10, 0.035)),
                MeshKind::Cube => GpuMesh::new(device, &shapes::cube()),
            })
            .collect();
        Self {
            opaque: pipeline(false),
            transparent: pipeline(true),
            meshes,
            instances: DynamicBuffer::new(device, "mesh instances"),
            opaque_batches: Vec::new(),
            transparent_batches: Vec::new(),
            skin: SkinPass::new(gpu)
                .inspect_err(|e| eprintln!("skinned meshes are not drawn: {e}"))
                .ok(),
            skinned_instances: Vec::new(),
            skinned: Vec::new(),
        }
    }

    pub(super) fn set_subject(&mut self, device: &wgpu::Device, subject: &MeshData) {
        self.meshes[MeshKind::Subject as usize] = GpuMesh::new(device, subject);
    }

    /// Sorts this frame's instances into opaque and ghost runs per mesh and uploads them, with
    /// the skinned meshes' instances after them; records the skinning of the skinned meshes
    /// into `encoder` when their poses changed.
    pub(super) fn prepare(
        &mut self,
        gpu: &Gpu,
        encoder: &mut wgpu::CommandEncoder,
        instances: &[MeshInstance],
        skinned: &[SkinnedDraw],
    ) {
        self.opaque_batches.clear();
        self.transparent_batches.clear();
        let mut data = Vec::with_capacity(instances.len() + skinned.len());
        for transparent in [false, true] {
            for kind in MeshKind::ALL {
                let start = data.len() as u32;
                data.extend(
                    instances
                        .iter()
                        .filter(|i| i.mesh == kind && (i.color[3] < 1.0) == transparent)
                        .map(MeshInstanceGpu::new),
                );
                let end = data.len() as u32;
                if end > start {
                    let batches = if transparent {
                        &mut self.transparent_batches
                    } else {
                        &mut self.opaque_batches
                    };
                    batches.push(Batch {
                        mesh: kind,
                        instances: start..end,
                    });
                }
            }
        }
        self.skinned_instances.clear();
        for d in skinned {
            self.skinned_instances.push(data.len() as u32);
            data.push(MeshInstanceGpu::new(&MeshInstance {
                mesh: MeshKind::Subject,
                transform: d.transform,
                color: d.color,
            }));
        }
        self.instances.write(gpu, bytemuck::cast_slice(&data));
        let Some(skin) = &mut self.skin else {
            self.skinned_instances.clear();
            return;
        };
        // A frame without skinned meshes (another demo's thumbnail) leaves the last ones.
        let same = self.skinned.len() == skinned.len()
            && self
                .skinned
                .iter()
                .zip(skinned)
                .all(|(a, b)| Arc::ptr_eq(a, &b.pose));
        if !skinned.is_empty() && !same {
            let poses: Vec<&super::skinned::SkinnedPose> =
                skinned.iter().map(|d| &*d.pose).collect();
            skin.prepare(gpu, &poses);
            skin.record(encoder);
            self.skinned = skinned.iter().map(|d| d.pose.clone()).collect();
        }
    }

    pub(super) fn draw_opaque(&self, pass: &mut wgpu::RenderPass<'_>) {
        self.draw(pass, &self.opaque, &self.opaque_batches);
        let Some(skin) = &self.skin else {
            return;
        };
        if self.skinned_instances.is_empty() {
            return;
        }
        pass.set_pipeline(&self.opaque);
        pass.set_vertex_buffer(1, self.instances.buffer.slice(..));
        for (k, &instance) in self.skinned_instances.iter().enumerate() {
            let (vertices, indices, count) = skin.buffers(k);
            pass.set_vertex_buffer(0, vertices);
            pass.set_index_buffer(indices.slice(..), wgpu::IndexFormat::Uint32);
            pass.draw_indexed(0..count, 0, instance..instance + 1);
        }
    }

    pub(super) fn draw_transparent(&self, pass: &mut wgpu::RenderPass<'_>) {
        self.draw(pass, &self.transparent, &self.transparent_batches);
    }

    fn draw(
        &self,
        pass: &mut wgpu::RenderPass<'_>,
        pipeline: &wgpu::RenderPipeline,
        batches: &[Batch],
    ) {
        if batches.is_empty() {
            return;
        }
        pass.set_pipeline(pipeline);
        pass.set_vertex_buffer(1, self.instances.buffer.slice(..));
        for batch in batches {
            let mesh = &self.meshes[batch.mesh as usize];
            pass.set_vertex_buffer(0, mesh.vertices.slice(..));
            pass.set_index_buffer(mesh.indices.slice(..), wgpu::IndexFormat::Uint32);
            pass.draw_indexed(0..mesh.index_count, 0, batch.instances.clone());
        }
    }
}
