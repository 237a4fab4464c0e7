//! wgpu rendering: the GPU context, the orbit camera, the renderers and the offscreen 3D target.
//!
//! Renderers are long-lived and own their pipelines; demos describe each frame as plain
//! [`DrawData`] (meshes with transforms and colours, line segments) and never call wgpu. This
//! module knows nothing of demos, mocap formats or egui.
//!
//! Deviation from the original layout (docs/architecture.md): the skeleton, the ground grid and the
//! gimbal gizmo are not separate pipelines but [`DrawData`] builders (`draw.rs`) over the two real
//! renderers, the lit mesh renderer (octahedron bones, sphere joints, torus rings) and the
//! thick-line renderer (grid). Two shaders cover everything, and a bone drawn by the skeleton
//! builder is lit exactly like a mesh, which keeps the look consistent.
//!
//! Colour: the 3D view renders into an `Rgba8UnormSrgb` texture, so the shaders work in linear
//! light and the hardware encodes to sRGB on store; egui then samples it as a normal texture.

pub mod camera;
pub mod draw;
mod lines;
mod mesh;
pub mod offscreen;
pub mod shapes;

pub use camera::{OrbitCamera, Ray};
pub use draw::{DrawData, Label, LineBatch, LineSegment, MeshInstance, MeshKind};

use crate::mesh::MeshData;

/// Format of the 3D view's colour target (sRGB-encoded on store, linear in the shaders).
pub const SCENE_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8UnormSrgb;
/// Format of the 3D view's depth buffer.
pub const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;
/// Background of the 3D view (linear).
const CLEAR: wgpu::Color = wgpu::Color {
    r: 0.018,
    g: 0.020,
    b: 0.026,
    a: 1.0,
};

/// Why no GPU could be used.
#[derive(Debug, thiserror::Error)]
pub enum RenderError {
    /// No adapter matched (no driver, or none able to present to the window).
    #[error("no GPU adapter found ({0}); a software one (llvmpipe/lavapipe) is enough")]
    NoAdapter(String),
    /// The adapter refused to open a device.
    #[error("the GPU adapter refused a device: {0}")]
    Device(String),
}

/// The wgpu instance, adapter, device and queue, plus what the status line shows.
pub struct Gpu {
    /// The instance (kept so window surfaces can be recreated).
    pub instance: wgpu::Instance,
    /// The adapter the device came from.
    pub adapter: wgpu::Adapter,
    /// The device.
    pub device: wgpu::Device,
    /// Its queue.
    pub queue: wgpu::Queue,
}

impl Gpu {
    /// An instance with no display, for `kaiten shot` and the tests. `WGPU_BACKEND` (e.g. `gl`,
    /// `vulkan`) picks a backend; with none, wgpu tries them all.
    pub fn headless() -> Result<Self, RenderError> {
        let instance =
            wgpu::Instance::new(wgpu::InstanceDescriptor::new_without_display_handle_from_env());
        Self::new(instance, None)
    }

    /// Opens a device on an adapter able to draw to `surface` (if any).
    pub fn new(
        instance: wgpu::Instance,
        surface: Option<&wgpu::Surface<'_>>,
    ) -> Result<Self, RenderError> {
        let adapter = pollster::block_on(instance.request_adapter(&wgpu::RequestAdapterOptions {
            power_preference: wgpu::PowerPreference::HighPerformance,
            force_fallback_adapter: false,
            compatible_surface: surface,
            apply_limit_buckets: false,
        }))
        .map_err(|e| RenderError::NoAdapter(e.to_string()))?;
        let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
            label: Some("kaiten"),
            required_features: wgpu::Features::empty(),
            required_limits: wgpu::Limits::downlevel_defaults().using_resolution(adapter.limits()),
            ..Default::default()
        }))
        .map_err(|e| RenderError::Device(e.to_string()))?;
        Ok(Self {
            instance,
            adapter,
            device,
            queue,
        })
    }

    /// "adapter name (backend)", for the status line.
    pub fn label(&self) -> String {
        let info = self.adapter.get_info();
        format!("{} ({})", info.name, info.backend)
    }

    /// True for a software rasteriser (llvmpipe, lavapipe, WARP): every pixel is CPU time.
    pub fn is_cpu(&self) -> bool {
        self.adapter.get_info().device_type == wgpu::DeviceType::Cpu
    }

    /// The 3D view's sample count for `msaa`: [`Msaa::Auto`] is 1 on a CPU adapter (4× MSAA
    /// multiplies a software rasteriser's fragment work) and 4 elsewhere; 4 falls back to 1
    /// where the adapter cannot multisample and resolve both scene formats.
    fn scene_sample_count(&self, msaa: Msaa) -> u32 {
        let wanted = match msaa {
            Msaa::Auto if self.is_cpu() => 1,
            Msaa::Auto | Msaa::X4 => 4,
            Msaa::X1 => 1,
        };
        let color = self.adapter.get_texture_format_features(SCENE_FORMAT);
        let depth = self.adapter.get_texture_format_features(DEPTH_FORMAT);
        let ok = color.flags.sample_count_supported(wanted)
            && color
                .flags
                .contains(wgpu::TextureFormatFeatureFlags::MULTISAMPLE_RESOLVE)
            && depth.flags.sample_count_supported(wanted);
        if ok { wanted } else { 1 }
    }
}

/// Multisampling of the 3D view (`--msaa`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Msaa {
    /// 1 on a software rasteriser, 4 on a GPU.
    #[default]
    Auto,
    /// No multisampling.
    X1,
    /// 4× multisampling (where the adapter supports it).
    X4,
}

/// Keep in sync with `Camera` in shaders/mesh.wgsl and shaders/lines.wgsl.
#[repr(C)]
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
struct CameraUniform {
    clip_from_world: [[f32; 4]; 4],
    eye_in_world: [f32; 4],
    viewport: [f32; 4],
}

/// A 3D view's render target: a multisampled colour + depth pair resolved into a texture that
/// egui shows (the 3D view's own, or a thumbnail of the overview).
pub struct SceneTarget {
    size: [u32; 2],
    msaa_color: Option<wgpu::TextureView>,
    depth: wgpu::TextureView,
    resolved: wgpu::TextureView,
}

impl SceneTarget {
    /// The resolved image, for egui.
    pub fn view(&self) -> &wgpu::TextureView {
        &self.resolved
    }

    fn new(device: &wgpu::Device, size: [u32; 2], samples: u32) -> Self {
        let extent = wgpu::Extent3d {
            width: size[0],
            height: size[1],
            depth_or_array_layers: 1,
        };
        let texture = |label, format, usage, sample_count| {
            device
                .create_texture(&wgpu::TextureDescriptor {
                    label: Some(label),
                    size: extent,
                    mip_level_count: 1,
                    sample_count,
                    dimension: wgpu::TextureDimension::D2,
                    format,
                    usage,
                    view_formats: &[],
                })
                .create_view(&wgpu::TextureViewDescriptor::default())
        };
        let attach = wgpu::TextureUsages::RENDER_ATTACHMENT;
        Self {
            size,
            msaa_color: (samples > 1).then(|| texture("scene msaa", SCENE_FORMAT, attach, samples)),
            depth: texture("scene depth", DEPTH_FORMAT, attach, samples),
            resolved: texture(
                "scene",
                SCENE_FORMAT,
                attach | wgpu::TextureUsages::TEXTURE_BINDING,
                1,
            ),
        }
    }
}

/// All renderers and the 3D target; created once per device.
pub struct Renderers {
    samples: u32,
    camera_buffer: wgpu::Buffer,
    camera_bind_group: wgpu::BindGroup,
    meshes: mesh::MeshRenderer,
    lines: lines::LineRenderer,
    line_batch: lines::LineBatchRenderer,
    target: Option<SceneTarget>,
}

impl Renderers {
    /// Builds the pipelines (multisampled as `msaa` asks) and uploads the built-in shapes and
    /// `subject` (the bunny or a user's mesh).
    pub fn new(gpu: &Gpu, subject: &MeshData, msaa: Msaa) -> Self {
        let device = &gpu.device;
        let samples = gpu.scene_sample_count(msaa);
        let camera_buffer = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("camera"),
            size: std::mem::size_of::<CameraUniform>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let camera_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("camera"),
            entries: &[wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::VERTEX | wgpu::ShaderStages::FRAGMENT,
                ty: wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    has_dynamic_offset: false,
                    min_binding_size: None,
                },
                count: None,
            }],
        });
        let camera_bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("camera"),
            layout: &camera_layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: camera_buffer.as_entire_binding(),
            }],
        });
        let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("camera"),
            bind_group_layouts: &[Some(&camera_layout)],
            immediate_size: 0,
        });
        Self {
            samples,
            camera_buffer,
            camera_bind_group,
            meshes: mesh::MeshRenderer::new(device, &layout, samples, subject),
            lines: lines::LineRenderer::new(device, &layout, samples),
            line_batch: lines::LineBatchRenderer::new(device, &layout, samples),
            target: None,
        }
    }

    /// Multisample count of the 3D view (1 or 4).
    pub fn sample_count(&self) -> u32 {
        self.samples
    }

    /// The 3D view as last rendered (resolved), if one has been.
    pub fn scene_view(&self) -> Option<&wgpu::TextureView> {
        self.target.as_ref().map(|t| &t.resolved)
    }

    /// Replaces the subject mesh (the bunny) for every later frame.
    pub fn set_subject(&mut self, gpu: &Gpu, subject: &MeshData) {
        self.meshes.set_subject(&gpu.device, subject);
    }

    /// Records the 3D view of `draw` seen by `camera` at `size` pixels; returns the resolved
    /// texture view and whether it is new this frame (then egui must be told).
    pub fn render_scene(
        &mut self,
        gpu: &Gpu,
        encoder: &mut wgpu::CommandEncoder,
        size: [u32; 2],
        camera: &OrbitCamera,
        draw: &DrawData,
    ) -> (&wgpu::TextureView, bool) {
        let size = [size[0].max(1), size[1].max(1)];
        let target = match self.target.take() {
            Some(t) if t.size == size => Ok(t),
            _ => Err(SceneTarget::new(&gpu.device, size, self.samples)),
        };
        let recreated = target.is_err();
        let target = target.unwrap_or_else(|t| t);
        self.render_into(gpu, encoder, &target, camera, draw);
        let target = self.target.insert(target);
        (&target.resolved, recreated)
    }

    /// A render target of `size` pixels for [`Renderers::render_into`] (an overview thumbnail).
    pub fn new_target(&self, gpu: &Gpu, size: [u32; 2]) -> SceneTarget {
        SceneTarget::new(&gpu.device, [size[0].max(1), size[1].max(1)], self.samples)
    }

    /// Records `draw` seen by `camera` into `target`. The renderers' buffers are written on the
    /// queue, so a second scene in the same frame must be submitted before the next is prepared.
    pub fn render_into(
        &mut self,
        gpu: &Gpu,
        encoder: &mut wgpu::CommandEncoder,
        target: &SceneTarget,
        camera: &OrbitCamera,
        draw: &DrawData,
    ) {
        let size = target.size;
        let aspect = size[0] as f32 / size[1] as f32;
        let uniform = CameraUniform {
            clip_from_world: camera.clip_from_world(aspect).to_cols_array_2d(),
            eye_in_world: camera.eye().extend(1.0).to_array(),
            viewport: [size[0] as f32, size[1] as f32, 0.0, 0.0],
        };
        gpu.queue
            .write_buffer(&self.camera_buffer, 0, bytemuck::bytes_of(&uniform));
        self.meshes.prepare(gpu, &draw.meshes);
        match draw.grid_spacing {
            Some(spacing) => {
                let mut lines = draw::grid_segments(10, spacing, draw.grid_offset);
                lines.extend_from_slice(&draw.lines);
                self.lines.prepare(gpu, &lines);
            }
            None => self.lines.prepare(gpu, &draw.lines),
        }
        self.line_batch.prepare(gpu, draw.line_batch.as_ref());

        let (view, resolve_target) = match &target.msaa_color {
            Some(msaa) => (msaa, Some(&target.resolved)),
            None => (&target.resolved, None),
        };
        {
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("scene"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view,
                    resolve_target,
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(CLEAR),
                        store: wgpu::StoreOp::Store,
                    },
                    depth_slice: None,
                })],
                depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                    view: &target.depth,
                    depth_ops: Some(wgpu::Operations {
                        load: wgpu::LoadOp::Clear(1.0),
                        store: wgpu::StoreOp::Discard,
                    }),
                    stencil_ops: None,
                }),
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            pass.set_bind_group(0, &self.camera_bind_group, &[]);
            // Opaque meshes, then lines, then see-through ghosts over both.
            self.meshes.draw_opaque(&mut pass);
            self.lines.draw(&mut pass);
            self.line_batch.draw(&mut pass);
            self.meshes.draw_transparent(&mut pass);
        }
    }
}

/// A growable vertex (or index) buffer rewritten every frame.
struct DynamicBuffer {
    label: &'static str,
    usage: wgpu::BufferUsages,
    buffer: wgpu::Buffer,
    capacity: u64,
}

impl DynamicBuffer {
    /// A vertex buffer.
    fn new(device: &wgpu::Device, label: &'static str) -> Self {
        Self::with_usage(device, label, wgpu::BufferUsages::VERTEX)
    }

    /// A buffer for `usage` (`VERTEX` or `INDEX`).
    fn with_usage(device: &wgpu::Device, label: &'static str, usage: wgpu::BufferUsages) -> Self {
        let capacity = 4096;
        let usage = usage | wgpu::BufferUsages::COPY_DST;
        Self {
            label,
            usage,
            buffer: Self::create(device, label, usage, capacity),
            capacity,
        }
    }

    fn create(
        device: &wgpu::Device,
        label: &str,
        usage: wgpu::BufferUsages,
        size: u64,
    ) -> wgpu::Buffer {
        device.create_buffer(&wgpu::BufferDescriptor {
            label: Some(label),
            size,
            usage,
            mapped_at_creation: false,
        })
    }

    /// Uploads `bytes`, growing (doubling) the buffer when it is too small.
    fn write(&mut self, gpu: &Gpu, bytes: &[u8]) {
        let needed = bytes.len() as u64;
        if needed > self.capacity {
            self.capacity = needed.next_power_of_two();
            self.buffer = Self::create(&gpu.device, self.label, self.usage, self.capacity);
        }
        if !bytes.is_empty() {
            gpu.queue.write_buffer(&self.buffer, 0, bytes);
        }
    }
}

/// What differs between the scene pipelines. The rest is shared: entry points `vs_main` and
/// `fs_main`, drawing into [`SCENE_FORMAT`], depth test `LessEqual` against [`DEPTH_FORMAT`],
/// the view's MSAA count.
struct PipelineSpec<'a> {
    label: &'static str,
    module: &'a wgpu::ShaderModule,
    buffers: &'a [Option<wgpu::VertexBufferLayout<'a>>],
    /// Triangles for meshes and thick segments, lines for the line batch.
    topology: wgpu::PrimitiveTopology,
    cull_mode: Option<wgpu::Face>,
    /// Ghosts test depth but do not write it.
    depth_write: bool,
    /// Straight alpha blending, for what may be see-through (ghosts, lines); opaque pipelines
    /// write without it, which a software rasteriser does for less (no read of the target).
    blend: bool,
}

/// Builds one scene pipeline.
fn scene_pipeline(
    device: &wgpu::Device,
    layout: &wgpu::PipelineLayout,
    samples: u32,
    spec: PipelineSpec<'_>,
) -> wgpu::RenderPipeline {
    device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some(spec.label),
        layout: Some(layout),
        vertex: wgpu::VertexState {
            module: spec.module,
            entry_point: Some("vs_main"),
            compilation_options: Default::default(),
            buffers: spec.buffers,
        },
        primitive: wgpu::PrimitiveState {
            topology: spec.topology,
            cull_mode: spec.cull_mode,
            ..Default::default()
        },
        depth_stencil: Some(wgpu::DepthStencilState {
            format: DEPTH_FORMAT,
            depth_write_enabled: Some(spec.depth_write),
            depth_compare: Some(wgpu::CompareFunction::LessEqual),
            stencil: wgpu::StencilState::default(),
            bias: wgpu::DepthBiasState::default(),
        }),
        multisample: wgpu::MultisampleState {
            count: samples,
            ..Default::default()
        },
        fragment: Some(wgpu::FragmentState {
            module: spec.module,
            entry_point: Some("fs_main"),
            compilation_options: Default::default(),
            targets: &[Some(wgpu::ColorTargetState {
                format: SCENE_FORMAT,
                blend: spec.blend.then_some(wgpu::BlendState::ALPHA_BLENDING),
                write_mask: wgpu::ColorWrites::ALL,
            })],
        }),
        multiview_mask: None,
        cache: None,
    })
}
