//! wgpu rendering: the GPU context, the orbit camera, the renderers and the offscreen 3D target.
//!
//! Renderers are long-lived and own their pipelines; demos describe each frame as plain
//! [`DrawData`] (meshes with transforms and colours, line segments) and never call wgpu. This
//! module knows nothing of demos, mocap formats or egui.
//!
//! Why two renderers: the skeleton, the ground grid and the
//! gimbal gizmo are not separate pipelines but [`DrawData`] builders (`draw.rs`) over the two real
//! renderers, the lit mesh renderer (octahedron bones, sphere joints, torus rings) and the
//! thick-line renderer (grid). Two shaders cover the scene (plus the crowd's line batch and the
//! view's background, shaders/background.wgsl), and a bone drawn by the skeleton builder is lit
//! exactly like a mesh, which keeps the look consistent.
//!
//! Where the 3D view goes: straight into the window's target inside the view's rectangle
//! ([`Renderers::render_direct`], before egui draws over the rest), or into a texture of its
//! own ([`SceneTarget`]) that egui shows as an image: the overview's thumbnails. Drawing it straight saves a software rasteriser a textured pass over
//! every pixel of the view (docs/frame-time.md); the target is cleared to the panels' colour
//! there (egui's panels have no fill of their own) and the view filled with its background.
//! Both are in the window's format, so both look the same: the shaders' values are stored as
//! they are (a plain, non-sRGB format, as egui wants), and egui shows the texture's values as
//! they are.

pub mod camera;
pub mod draw;
mod lines;
mod mesh;
pub mod offscreen;
pub mod shapes;
pub mod skin;
pub mod skinned;

pub use camera::{OrbitCamera, Ray};
pub use draw::{
    DrawData, Figure, Label, LineBatch, LineSegment, MeshInstance, MeshKind, SkinnedDraw,
};

use crate::mesh::MeshData;

/// Format of the 3D view's depth buffer.
pub const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;
/// Background of the 3D view (linear).
const CLEAR: wgpu::Color = wgpu::Color {
    r: 0.018,
    g: 0.020,
    b: 0.026,
    a: 1.0,
};

/// The clear value that stores `rgba` (sRGB-encoded bytes, as egui's colours are) in a target
/// of `format`: as they are in a plain format, decoded to linear for an sRGB one, which
/// encodes them again on store.
pub fn clear_color(rgba: [u8; 4], format: wgpu::TextureFormat) -> wgpu::Color {
    let gamma = |c: u8| f64::from(c) / 255.0;
    let channel = |c: u8| {
        let c = gamma(c);
        match format.is_srgb() {
            false => c,
            true if c <= 0.04045 => c / 12.92,
            true => ((c + 0.055) / 1.055).powf(2.4),
        }
    };
    wgpu::Color {
        r: channel(rgba[0]),
        g: channel(rgba[1]),
        b: channel(rgba[2]),
        a: gamma(rgba[3]),
    }
}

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

    /// [`Gpu::headless`] on `backends` only, whatever `WGPU_BACKEND` says: the snapshot goldens
    /// are GL renders, and lavapipe's Vulkan rounds see-through ghosts a little differently.
    pub fn headless_on(backends: wgpu::Backends) -> Result<Self, RenderError> {
        let mut descriptor = wgpu::InstanceDescriptor::new_without_display_handle_from_env();
        descriptor.backends = backends;
        Self::new(wgpu::Instance::new(descriptor), None)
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

    /// The 3D view's sample count for `msaa` in `format`: [`Msaa::Auto`] is 1 on a CPU adapter
    /// (4× MSAA multiplies a software rasteriser's fragment work) and 4 elsewhere; 4 falls back
    /// to 1 where the adapter cannot multisample and resolve `format` and the depth format.
    fn scene_sample_count(&self, msaa: Msaa, format: wgpu::TextureFormat) -> u32 {
        let wanted = match msaa {
            Msaa::Auto if self.is_cpu() => 1,
            Msaa::Auto | Msaa::X4 => 4,
            Msaa::X1 => 1,
        };
        let color = self.adapter.get_texture_format_features(format);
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

/// The colour target every scene pipeline draws into: its format and multisample count.
#[derive(Clone, Copy, Debug)]
struct ColorTarget {
    format: wgpu::TextureFormat,
    samples: u32,
}

/// The buffers of a 3D pass besides the colour target it draws into: the depth buffer and,
/// when multisampled, the colour buffer resolved into that target. The target's size.
struct Attachments {
    size: [u32; 2],
    msaa_color: Option<wgpu::TextureView>,
    depth: wgpu::TextureView,
}

impl Attachments {
    fn new(device: &wgpu::Device, size: [u32; 2], target: ColorTarget) -> Self {
        let attach = wgpu::TextureUsages::RENDER_ATTACHMENT;
        let samples = target.samples;
        Self {
            size,
            msaa_color: (samples > 1)
                .then(|| texture_view(device, "scene msaa", size, target.format, attach, samples)),
            depth: texture_view(device, "scene depth", size, DEPTH_FORMAT, attach, samples),
        }
    }

    /// The colour attachment and where it resolves to, for a pass into `target`.
    fn color<'a>(
        &'a self,
        target: &'a wgpu::TextureView,
    ) -> (&'a wgpu::TextureView, Option<&'a wgpu::TextureView>) {
        match &self.msaa_color {
            Some(msaa) => (msaa, Some(target)),
            None => (target, None),
        }
    }
}

/// A 2D texture of `size` pixels, as a view.
fn texture_view(
    device: &wgpu::Device,
    label: &str,
    size: [u32; 2],
    format: wgpu::TextureFormat,
    usage: wgpu::TextureUsages,
    sample_count: u32,
) -> wgpu::TextureView {
    device
        .create_texture(&wgpu::TextureDescriptor {
            label: Some(label),
            size: wgpu::Extent3d {
                width: size[0],
                height: size[1],
                depth_or_array_layers: 1,
            },
            mip_level_count: 1,
            sample_count,
            dimension: wgpu::TextureDimension::D2,
            format,
            usage,
            view_formats: &[],
        })
        .create_view(&wgpu::TextureViewDescriptor::default())
}

/// A 3D view's own render target: a texture that egui shows (the presenter's copy of the view,
/// or a thumbnail of the overview), and the pass's buffers.
pub struct SceneTarget {
    buffers: Attachments,
    resolved: wgpu::TextureView,
}

impl SceneTarget {
    /// The resolved image, for egui.
    pub fn view(&self) -> &wgpu::TextureView {
        &self.resolved
    }

    fn new(device: &wgpu::Device, size: [u32; 2], target: ColorTarget) -> Self {
        let usage = wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::TEXTURE_BINDING;
        Self {
            buffers: Attachments::new(device, size, target),
            resolved: texture_view(device, "scene", size, target.format, usage, 1),
        }
    }
}

/// All renderers and the 3D targets; created once per device.
pub struct Renderers {
    target: ColorTarget,
    camera_buffer: wgpu::Buffer,
    camera_bind_group: wgpu::BindGroup,
    meshes: mesh::MeshRenderer,
    lines: lines::LineRenderer,
    line_batch: lines::LineBatchRenderer,
    /// The view's background where it is drawn straight into a window (shaders/background.wgsl).
    background: wgpu::RenderPipeline,
    /// The buffers of [`Renderers::render_direct`].
    direct: Option<Attachments>,
}

impl Renderers {
    /// Builds the pipelines for targets of `format` (the window's; multisampled as `msaa` asks)
    /// and uploads the built-in shapes and `subject` (the bunny or a user's mesh).
    pub fn new(gpu: &Gpu, subject: &MeshData, msaa: Msaa, format: wgpu::TextureFormat) -> Self {
        let device = &gpu.device;
        let target = ColorTarget {
            format,
            samples: gpu.scene_sample_count(msaa, format),
        };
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
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("background.wgsl"),
            source: wgpu::ShaderSource::Wgsl(include_str!("../../shaders/background.wgsl").into()),
        });
        let background = PipelineSpec {
            label: "background",
            module: &module,
            buffers: &[],
            topology: wgpu::PrimitiveTopology::TriangleList,
            cull_mode: None,
            depth_test: false,
            depth_write: false,
            blend: false,
            constants: &[("r", CLEAR.r), ("g", CLEAR.g), ("b", CLEAR.b)],
        };
        Self {
            target,
            camera_buffer,
            camera_bind_group,
            background: scene_pipeline(device, &layout, target, background),
            meshes: mesh::MeshRenderer::new(gpu, &layout, target, subject),
            lines: lines::LineRenderer::new(device, &layout, target),
            line_batch: lines::LineBatchRenderer::new(device, &layout, target),
            direct: None,
        }
    }

    /// Multisample count of the 3D view (1 or 4).
    pub fn sample_count(&self) -> u32 {
        self.target.samples
    }

    /// Replaces the subject mesh (the bunny) for every later frame.
    pub fn set_subject(&mut self, gpu: &Gpu, subject: &MeshData) {
        self.meshes.set_subject(&gpu.device, subject);
    }

    /// Records the 3D view of `draw` seen by `camera` straight into `target` (a window's target
    /// of `target_size` pixels) inside `view` (x, y, width, height in pixels, within the
    /// target): the whole target is cleared to `surround` (sRGB-encoded bytes: the panels'
    /// colour, which egui then need not fill), the view to its background. This goes before
    /// egui, whose pass then loads the target and draws over everything but the view.
    #[allow(clippy::too_many_arguments)]
    pub fn render_direct(
        &mut self,
        gpu: &Gpu,
        encoder: &mut wgpu::CommandEncoder,
        target: &wgpu::TextureView,
        target_size: [u32; 2],
        view: [u32; 4],
        surround: [u8; 4],
        camera: &OrbitCamera,
        draw: &DrawData,
    ) {
        let size = [target_size[0].max(1), target_size[1].max(1)];
        let direct = match self.direct.take() {
            Some(d) if d.size == size => d,
            _ => Attachments::new(&gpu.device, size, self.target),
        };
        let (color, resolve) = direct.color(target);
        let surround = clear_color(surround, self.target.format);
        self.record(
            gpu,
            encoder,
            [color, &direct.depth],
            resolve,
            (view, Some(surround)),
            camera,
            draw,
        );
        self.direct = Some(direct);
    }

    /// A render target of `size` pixels for [`Renderers::render_into`] (an overview thumbnail).
    pub fn new_target(&self, gpu: &Gpu, size: [u32; 2]) -> SceneTarget {
        SceneTarget::new(&gpu.device, [size[0].max(1), size[1].max(1)], self.target)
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
        let (color, resolve) = target.buffers.color(&target.resolved);
        let [w, h] = target.buffers.size;
        let depth = &target.buffers.depth;
        self.record(
            gpu,
            encoder,
            [color, depth],
            resolve,
            ([0, 0, w, h], None),
            camera,
            draw,
        );
    }

    /// The one 3D pass: `draw` seen by `camera` into `attachments` (colour, depth; the colour
    /// resolved into `resolve` when multisampled), both cleared, drawn inside `view` (x, y,
    /// width, height in pixels). The colour is cleared to the view's background, or with a
    /// `surround` colour to that, and the view then filled with its background.
    #[allow(clippy::too_many_arguments)]
    fn record(
        &mut self,
        gpu: &Gpu,
        encoder: &mut wgpu::CommandEncoder,
        [color, depth]: [&wgpu::TextureView; 2],
        resolve: Option<&wgpu::TextureView>,
        (view, surround): ([u32; 4], Option<wgpu::Color>),
        camera: &OrbitCamera,
        draw: &DrawData,
    ) {
        let [x, y, w, h] = [view[0], view[1], view[2].max(1), view[3].max(1)];
        let uniform = CameraUniform {
            clip_from_world: camera
                .clip_from_world(w as f32 / h as f32)
                .to_cols_array_2d(),
            eye_in_world: camera.eye().extend(1.0).to_array(),
            viewport: [w as f32, h as f32, 0.0, 0.0],
        };
        gpu.queue
            .write_buffer(&self.camera_buffer, 0, bytemuck::bytes_of(&uniform));
        self.meshes
            .prepare(gpu, encoder, &draw.meshes, &draw.skinned);
        match draw.grid_spacing {
            Some(spacing) => {
                let mut lines = draw::grid_segments(10, spacing, draw.grid_offset);
                lines.extend_from_slice(&draw.lines);
                self.lines.prepare(gpu, &lines);
            }
            None => self.lines.prepare(gpu, &draw.lines),
        }
        self.line_batch.prepare(gpu, draw.line_batch.as_ref());

        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("scene"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: color,
                resolve_target: resolve,
                ops: wgpu::Operations {
                    load: wgpu::LoadOp::Clear(surround.unwrap_or(CLEAR)),
                    store: wgpu::StoreOp::Store,
                },
                depth_slice: None,
            })],
            depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                view: depth,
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
        pass.set_viewport(x as f32, y as f32, w as f32, h as f32, 0.0, 1.0);
        pass.set_scissor_rect(x, y, w, h);
        pass.set_bind_group(0, &self.camera_bind_group, &[]);
        if surround.is_some() {
            pass.set_pipeline(&self.background);
            pass.draw(0..3, 0..1);
        }
        // Opaque meshes, then lines, then see-through ghosts over both.
        self.meshes.draw_opaque(&mut pass);
        self.lines.draw(&mut pass);
        self.line_batch.draw(&mut pass);
        self.meshes.draw_transparent(&mut pass);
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
            buffer: skin::buffer(device, label, capacity, usage),
            capacity,
        }
    }

    /// Uploads `bytes`, growing (doubling) the buffer when it is too small.
    fn write(&mut self, gpu: &Gpu, bytes: &[u8]) {
        let needed = bytes.len() as u64;
        if needed > self.capacity {
            self.capacity = needed.next_power_of_two();
            self.buffer = skin::buffer(&gpu.device, self.label, self.capacity, self.usage);
        }
        if !bytes.is_empty() {
            gpu.queue.write_buffer(&self.buffer, 0, bytes);
        }
    }
}

/// What differs between the scene pipelines. The rest is shared: entry points `vs_main` and
/// `fs_main`, drawing into the [`ColorTarget`] (format and MSAA count), depth test `LessEqual`
/// against [`DEPTH_FORMAT`].
struct PipelineSpec<'a> {
    label: &'static str,
    module: &'a wgpu::ShaderModule,
    buffers: &'a [Option<wgpu::VertexBufferLayout<'a>>],
    /// Triangles for meshes and thick segments, lines for the line batch.
    topology: wgpu::PrimitiveTopology,
    cull_mode: Option<wgpu::Face>,
    /// Whether to test depth: all but the view's background, drawn first over the cleared
    /// buffer, where a test would cost a software rasteriser a depth read per pixel for
    /// nothing (about 4 ms a frame at 1280x720 on lavapipe).
    depth_test: bool,
    /// Ghosts test depth but do not write it.
    depth_write: bool,
    /// Straight alpha blending, for what may be see-through (ghosts, lines); opaque pipelines
    /// write without it, which a software rasteriser does for less (no read of the target).
    blend: bool,
    /// The fragment shader's pipeline-overridable constants.
    constants: &'a [(&'a str, f64)],
}

/// Builds one scene pipeline.
fn scene_pipeline(
    device: &wgpu::Device,
    layout: &wgpu::PipelineLayout,
    target: ColorTarget,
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
            depth_compare: Some(if spec.depth_test {
                wgpu::CompareFunction::LessEqual
            } else {
                wgpu::CompareFunction::Always
            }),
            stencil: wgpu::StencilState::default(),
            bias: wgpu::DepthBiasState::default(),
        }),
        multisample: wgpu::MultisampleState {
            count: target.samples,
            ..Default::default()
        },
        fragment: Some(wgpu::FragmentState {
            module: spec.module,
            entry_point: Some("fs_main"),
            compilation_options: wgpu::PipelineCompilationOptions {
                constants: spec.constants,
                ..Default::default()
            },
            targets: &[Some(wgpu::ColorTargetState {
                format: target.format,
                blend: spec.blend.then_some(wgpu::BlendState::ALPHA_BLENDING),
                write_mask: wgpu::ColorWrites::ALL,
            })],
        }),
        multiview_mask: None,
        cache: None,
    })
}

#[cfg(test)]
mod tests {
    use super::clear_color;

    #[test]
    fn clear_colours_are_stored_as_given_in_a_plain_target_and_decoded_for_an_srgb_one() {
        let plain = clear_color([27, 128, 255, 255], wgpu::TextureFormat::Bgra8Unorm);
        assert_eq!(
            [plain.r, plain.g, plain.b, plain.a],
            [27.0 / 255.0, 128.0 / 255.0, 1.0, 1.0]
        );
        // sRGB 27 and 128 are linear 0.010960 and 0.215861 (IEC 61966-2-1's curve), and an
        // sRGB target encodes them back to the same bytes; alpha is never encoded.
        let srgb = clear_color([27, 128, 255, 128], wgpu::TextureFormat::Bgra8UnormSrgb);
        assert!((srgb.r - 0.010960).abs() < 1e-6, "{}", srgb.r);
        assert!((srgb.g - 0.215861).abs() < 1e-6, "{}", srgb.g);
        assert!((srgb.b - 1.0).abs() < 1e-12);
        assert_eq!(srgb.a, 128.0 / 255.0);
    }
}
