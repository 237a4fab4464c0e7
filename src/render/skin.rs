//! GPU skinning: the four methods in a compute shader (`shaders/skin.wgsl`), the joints in a
//! storage buffer written once per pose, the skinned positions in another, read back here to
//! check them against the CPU reference.
//!
//! The shader is the f32 path's arithmetic ([`crate::anim::skin::simd`]) on the same packed
//! influences, Alexa's per-joint logarithms taken on the CPU with the pose as there. A compute
//! pass rather than the vertex shader: the GL backend
//! (llvmpipe, the software renderer the tests run on) has no storage buffers in vertex shaders,
//! and a compute pass skins a mesh once however many passes draw it.

use super::Gpu;
use crate::anim::skin::simd::PackedSkin;
use crate::anim::skin::{Method, SkinPose, rigid_log};
use glam::{DMat3, DQuat, Vec3, Vec3A};

/// Vertices per workgroup (`@workgroup_size` in the shader).
const WORKGROUP: u32 = 64;
/// The most workgroups one dispatch dimension may have (wgpu's downlevel limit).
const MAX_GROUPS_PER_ROW: u32 = 65_535;
/// Bytes per vertex of each buffer: its packed influences, and a `vec4f` position.
const INFLUENCE_BYTES: u64 = 48;
const POSITION_BYTES: u64 = 16;
/// Bytes per joint: three matrix columns, the translation, the dual quaternion's two halves,
/// the rest centre and the se(3) logarithm's two halves, a `vec4f` each.
const JOINT_BYTES: u64 = 144;

/// Why the GPU cannot skin a mesh.
#[derive(Debug, thiserror::Error)]
pub enum GpuSkinError {
    /// The rest positions and the influences differ in number.
    #[error("{positions} rest positions but {influences} influences")]
    Length { positions: usize, influences: usize },
    /// The adapter has no compute shaders (a GL ES 3.0 or WebGL 2 device).
    #[error("this GPU adapter has no compute shaders")]
    NoCompute,
    /// A buffer would exceed the device's storage binding limit.
    #[error(
        "{vertices} vertices need {bytes} bytes in one buffer; this device binds at most {limit}"
    )]
    TooLarge {
        vertices: usize,
        bytes: u64,
        limit: u64,
    },
    /// The pose has fewer joints than the influences name.
    #[error("the pose has {pose} joints; the mesh's influences name {needed}")]
    Joints { pose: usize, needed: usize },
    /// The readback failed.
    #[error("reading the skinned positions back failed")]
    Readback,
}

/// A mesh's rest positions and influences on the GPU, and the buffer it is skinned into.
pub struct GpuSkin {
    pipeline: wgpu::ComputePipeline,
    bind_group: wgpu::BindGroup,
    params: wgpu::Buffer,
    joints: wgpu::Buffer,
    skinned: wgpu::Buffer,
    vertices: u32,
    joint_count: usize,
}

fn words(values: &[u32]) -> &[u8] {
    bytemuck::cast_slice(values)
}

impl GpuSkin {
    /// Uploads `rest` with its packed influences (one per vertex).
    pub fn new(gpu: &Gpu, rest: &[Vec3A], skin: &PackedSkin) -> Result<GpuSkin, GpuSkinError> {
        if !gpu
            .adapter
            .get_downlevel_capabilities()
            .flags
            .contains(wgpu::DownlevelFlags::COMPUTE_SHADERS)
        {
            return Err(GpuSkinError::NoCompute);
        }
        let n = skin.influences().len();
        if rest.len() != n {
            return Err(GpuSkinError::Length {
                positions: rest.len(),
                influences: n,
            });
        }
        let limit = gpu.device.limits().max_storage_buffer_binding_size;
        let bytes = n as u64 * INFLUENCE_BYTES;
        if bytes > limit || n > u32::MAX as usize {
            return Err(GpuSkinError::TooLarge {
                vertices: n,
                bytes,
                limit,
            });
        }
        let device = &gpu.device;
        let storage = |label: &str, data: &[u32]| {
            wgpu::util::DeviceExt::create_buffer_init(
                device,
                &wgpu::util::BufferInitDescriptor {
                    label: Some(label),
                    contents: words(data),
                    usage: wgpu::BufferUsages::STORAGE,
                },
            )
        };
        let rest_words: Vec<u32> = rest
            .iter()
            .flat_map(|p| [p.x, p.y, p.z, 1.0].map(f32::to_bits))
            .collect();
        let influence_words: Vec<u32> = skin
            .influences()
            .iter()
            .flat_map(|inf| {
                let w = inf.weights.to_array().map(f32::to_bits);
                let j = inf.joints;
                [
                    w[0], w[1], w[2], w[3], j[0], j[1], j[2], j[3], inf.pivot, inf.center, 0, 0,
                ]
            })
            .collect();
        let rest_buffer = storage("skin rest", &rest_words);
        let influence_buffer = storage("skin influences", &influence_words);
        let joint_count = skin.joint_count().max(1);
        let joints = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("skin joints"),
            size: joint_count as u64 * JOINT_BYTES,
            usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let skinned = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("skinned positions"),
            size: (n as u64 * POSITION_BYTES).max(POSITION_BYTES),
            usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC,
            mapped_at_creation: false,
        });
        let params = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("skin params"),
            size: 16,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("skin"),
            source: wgpu::ShaderSource::Wgsl(include_str!("../../shaders/skin.wgsl").into()),
        });
        let pipeline = device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
            label: Some("skin"),
            layout: None,
            module: &module,
            entry_point: Some("main"),
            compilation_options: Default::default(),
            cache: None,
        });
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("skin"),
            layout: &pipeline.get_bind_group_layout(0),
            entries: &[&params, &rest_buffer, &influence_buffer, &joints, &skinned]
                .iter()
                .enumerate()
                .map(|(i, b)| wgpu::BindGroupEntry {
                    binding: i as u32,
                    resource: b.as_entire_binding(),
                })
                .collect::<Vec<_>>(),
        });
        Ok(GpuSkin {
            pipeline,
            bind_group,
            params,
            joints,
            skinned,
            vertices: n as u32,
            joint_count: skin.joint_count(),
        })
    }

    /// Writes the pose's joints (each as a matrix, a dual quaternion, its rest centre and its
    /// logarithm, from the f64 pose).
    pub fn set_pose(&self, gpu: &Gpu, pose: &SkinPose) -> Result<(), GpuSkinError> {
        let joints = pose.joints();
        if joints.len() < self.joint_count {
            return Err(GpuSkinError::Joints {
                pose: joints.len(),
                needed: self.joint_count,
            });
        }
        let data: Vec<u32> = joints[..self.joint_count]
            .iter()
            .flat_map(|x| {
                let m = DMat3::from_quat(x.rotation);
                let t = x.translation();
                let q = x.rotation;
                let d = DQuat::from_xyzw(t.x, t.y, t.z, 0.0) * q * 0.5;
                let (omega, v) = rigid_log(q, t);
                [
                    m.x_axis.extend(0.0),
                    m.y_axis.extend(0.0),
                    m.z_axis.extend(0.0),
                    t.extend(0.0),
                    glam::DVec4::from(q),
                    glam::DVec4::from(d),
                    x.rest_center.extend(0.0),
                    omega.extend(0.0),
                    v.extend(0.0),
                ]
                .into_iter()
                .flat_map(|v| v.to_array().map(|c| (c as f32).to_bits()))
            })
            .collect();
        gpu.queue.write_buffer(&self.joints, 0, words(&data));
        Ok(())
    }

    /// Records the skinning of every vertex by `method` into `encoder`.
    pub fn record(&self, gpu: &Gpu, encoder: &mut wgpu::CommandEncoder, method: Method) {
        let code: u32 = match method {
            Method::Lbs => 0,
            Method::Dqs => 1,
            Method::QExp => 2,
            Method::Alexa => 3,
        };
        let groups = self.vertices.div_ceil(WORKGROUP).max(1);
        let x = groups.min(MAX_GROUPS_PER_ROW);
        let y = groups.div_ceil(x);
        gpu.queue.write_buffer(
            &self.params,
            0,
            words(&[self.vertices, code, x * WORKGROUP, 0]),
        );
        let mut pass = encoder.begin_compute_pass(&wgpu::ComputePassDescriptor {
            label: Some("skin"),
            timestamp_writes: None,
        });
        pass.set_pipeline(&self.pipeline);
        pass.set_bind_group(0, &self.bind_group, &[]);
        pass.dispatch_workgroups(x, y, 1);
    }

    /// Skins by `method` and reads the positions back (waits for the GPU).
    pub fn skin_and_read(&self, gpu: &Gpu, method: Method) -> Result<Vec<Vec3>, GpuSkinError> {
        let size = u64::from(self.vertices) * POSITION_BYTES;
        let readback = gpu.device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("skin readback"),
            size: size.max(POSITION_BYTES),
            usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
            mapped_at_creation: false,
        });
        let mut encoder = gpu
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("skin"),
            });
        self.record(gpu, &mut encoder, method);
        encoder.copy_buffer_to_buffer(&self.skinned, 0, &readback, 0, size);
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
            .chunks_exact(4)
            .take(self.vertices as usize)
            .map(|c| Vec3::new(c[0], c[1], c[2]))
            .collect();
        drop(mapped);
        readback.unmap();
        Ok(out)
    }
}
