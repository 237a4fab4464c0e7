//! Draws egui's frame with wgpu: its textures, its meshes and the 3D views shown as images.
//!
//! Why not egui-wgpu's renderer: its fragment shader carries an optional manual bilinear filter
//! (four texel loads with integer wrap-around) behind a uniform branch, and a software
//! rasteriser (llvmpipe, lavapipe) runs both sides of a branch for every pixel. Every egui pixel
//! cost about three times what it needs to (docs/frame-time.md: the egui pass of the references
//! slide at 1280x720 went from 52 to 18 ms), and egui's pass was 75–99 % of every frame there.
//! This renderer does what egui-wgpu does for kaiten (egui's managed textures, its meshes
//! clipped by scissor rects, native textures for the 3D views) with a branch-free shader
//! (shaders/ui.wgsl) that gives the same pixels, dithering included. Paint callbacks are not
//! supported: kaiten has none.

pub mod thin;

use crate::render::{self, Gpu};
use std::collections::HashMap;
use std::num::NonZeroU64;

/// Keep in sync with `Locals` in shaders/ui.wgsl.
#[repr(C)]
#[derive(Clone, Copy, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
struct Locals {
    screen_size_points: [f32; 2],
    pad: [f32; 2],
}

/// A texture egui can draw: its bind group, and for egui's own textures the texture and the
/// options it was made with (a partial update writes into it; other options need a new bind
/// group).
struct Bound {
    bind_group: wgpu::BindGroup,
    managed: Option<(wgpu::Texture, egui::TextureOptions)>,
}

/// egui's renderer for one window (the audience's, the presenter's or a headless target).
pub struct UiRenderer {
    /// egui's pipeline: premultiplied alpha.
    blended: wgpu::RenderPipeline,
    /// For the 3D views' images drawn untinted: they are opaque, and a software rasteriser
    /// blends at a cost on every pixel (about a third of a full-window image's).
    opaque: wgpu::RenderPipeline,
    locals: wgpu::Buffer,
    locals_bind_group: wgpu::BindGroup,
    texture_layout: wgpu::BindGroupLayout,
    samplers: HashMap<egui::TextureOptions, wgpu::Sampler>,
    textures: HashMap<egui::TextureId, Bound>,
    next_user_id: u64,
    vertices: wgpu::Buffer,
    indices: wgpu::Buffer,
    /// The targets' format.
    format: wgpu::TextureFormat,
}

const VERTEX_BYTES: u64 = std::mem::size_of::<egui::epaint::Vertex>() as u64;

impl UiRenderer {
    /// A renderer drawing into targets of `format`: gamma values stored as they are in a plain
    /// format (what egui wants), converted to linear for an sRGB one.
    pub fn new(device: &wgpu::Device, format: wgpu::TextureFormat) -> Self {
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("ui.wgsl"),
            source: wgpu::ShaderSource::Wgsl(include_str!("../../shaders/ui.wgsl").into()),
        });
        let locals = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("ui locals"),
            size: std::mem::size_of::<Locals>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let locals_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("ui locals"),
            entries: &[wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::VERTEX,
                ty: wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    has_dynamic_offset: false,
                    min_binding_size: NonZeroU64::new(std::mem::size_of::<Locals>() as u64),
                },
                count: None,
            }],
        });
        let locals_bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("ui locals"),
            layout: &locals_layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: locals.as_entire_binding(),
            }],
        });
        let texture_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("ui texture"),
            entries: &[
                wgpu::BindGroupLayoutEntry {
                    binding: 0,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Texture {
                        multisampled: false,
                        sample_type: wgpu::TextureSampleType::Float { filterable: true },
                        view_dimension: wgpu::TextureViewDimension::D2,
                    },
                    count: None,
                },
                wgpu::BindGroupLayoutEntry {
                    binding: 1,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Filtering),
                    count: None,
                },
            ],
        });
        let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("ui"),
            bind_group_layouts: &[Some(&locals_layout), Some(&texture_layout)],
            immediate_size: 0,
        });
        // Premultiplied alpha, as egui-wgpu blends.
        let premultiplied = wgpu::BlendState {
            color: wgpu::BlendComponent {
                src_factor: wgpu::BlendFactor::One,
                dst_factor: wgpu::BlendFactor::OneMinusSrcAlpha,
                operation: wgpu::BlendOperation::Add,
            },
            alpha: wgpu::BlendComponent {
                src_factor: wgpu::BlendFactor::OneMinusDstAlpha,
                dst_factor: wgpu::BlendFactor::One,
                operation: wgpu::BlendOperation::Add,
            },
        };
        let pipeline = |blend: Option<wgpu::BlendState>| {
            device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some("ui"),
                layout: Some(&layout),
                vertex: wgpu::VertexState {
                    module: &module,
                    entry_point: Some("vs_main"),
                    compilation_options: Default::default(),
                    buffers: &[Some(wgpu::VertexBufferLayout {
                        array_stride: VERTEX_BYTES,
                        step_mode: wgpu::VertexStepMode::Vertex,
                        attributes: &wgpu::vertex_attr_array![0 => Float32x2, 1 => Float32x2, 2 => Uint32],
                    })],
                },
                primitive: wgpu::PrimitiveState::default(),
                depth_stencil: None,
                multisample: wgpu::MultisampleState::default(),
                fragment: Some(wgpu::FragmentState {
                    module: &module,
                    entry_point: Some(if format.is_srgb() {
                        "fs_linear"
                    } else {
                        "fs_gamma"
                    }),
                    compilation_options: Default::default(),
                    targets: &[Some(wgpu::ColorTargetState {
                        format,
                        blend,
                        write_mask: wgpu::ColorWrites::ALL,
                    })],
                }),
                multiview_mask: None,
                cache: None,
            })
        };
        Self {
            blended: pipeline(Some(premultiplied)),
            opaque: pipeline(None),
            locals,
            locals_bind_group,
            texture_layout,
            samplers: HashMap::new(),
            textures: HashMap::new(),
            next_user_id: 0,
            vertices: mesh_buffer(device, wgpu::BufferUsages::VERTEX, 1 << 16),
            indices: mesh_buffer(device, wgpu::BufferUsages::INDEX, 1 << 16),
            format,
        }
    }

    /// Makes or updates the textures egui asks for in `delta`.
    pub fn set_textures(&mut self, gpu: &Gpu, delta: &mut egui::TexturesDelta) {
        for (id, deltas) in delta.set.drain() {
            for d in deltas {
                self.set_texture(gpu, id, &d);
            }
        }
    }

    /// Frees the textures egui no longer uses in `delta` (after the frame's pass has been
    /// recorded, so a texture drawn in it is still alive).
    pub fn free_textures(&mut self, delta: &mut egui::TexturesDelta) {
        for id in delta.free.drain() {
            if let Some(Bound {
                managed: Some((texture, _)),
                ..
            }) = self.textures.remove(&id)
            {
                texture.destroy();
            }
        }
    }

    fn set_texture(&mut self, gpu: &Gpu, id: egui::TextureId, delta: &egui::epaint::ImageDelta) {
        let egui::ImageData::Color(image) = &delta.image;
        let [w, h] = image.size.map(|s| s as u32);
        let extent = wgpu::Extent3d {
            width: w,
            height: h,
            depth_or_array_layers: 1,
        };
        let (texture, origin) = match (delta.pos, self.textures.remove(&id)) {
            // A partial update writes into the texture egui made before.
            (
                Some([x, y]),
                Some(Bound {
                    managed: Some((texture, _)),
                    ..
                }),
            ) => (
                texture,
                wgpu::Origin3d {
                    x: x as u32,
                    y: y as u32,
                    z: 0,
                },
            ),
            _ => {
                let texture = gpu.device.create_texture(&wgpu::TextureDescriptor {
                    label: Some("egui texture"),
                    size: extent,
                    mip_level_count: 1,
                    sample_count: 1,
                    dimension: wgpu::TextureDimension::D2,
                    format: wgpu::TextureFormat::Rgba8Unorm,
                    usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
                    view_formats: &[],
                });
                (texture, wgpu::Origin3d::ZERO)
            }
        };
        gpu.queue.write_texture(
            wgpu::TexelCopyTextureInfo {
                texture: &texture,
                mip_level: 0,
                origin,
                aspect: wgpu::TextureAspect::All,
            },
            bytemuck::cast_slice(&image.pixels),
            wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(4 * w),
                rows_per_image: Some(h),
            },
            extent,
        );
        let view = texture.create_view(&wgpu::TextureViewDescriptor::default());
        let sampler = self
            .samplers
            .entry(delta.options)
            .or_insert_with(|| sampler(&gpu.device, delta.options));
        let bind_group = bind_group(&gpu.device, &self.texture_layout, &view, sampler);
        self.textures.insert(
            id,
            Bound {
                bind_group,
                managed: Some((texture, delta.options)),
            },
        );
    }

    /// Makes `view` (a 3D view's image) an egui texture, sampled linearly.
    pub fn register_view(
        &mut self,
        device: &wgpu::Device,
        view: &wgpu::TextureView,
    ) -> egui::TextureId {
        let id = egui::TextureId::User(self.next_user_id);
        self.next_user_id += 1;
        self.replace_view(device, id, view);
        id
    }

    /// Points the egui texture `id` at `view` (a 3D view made anew at another size).
    pub fn replace_view(
        &mut self,
        device: &wgpu::Device,
        id: egui::TextureId,
        view: &wgpu::TextureView,
    ) {
        let sampler = self
            .samplers
            .entry(egui::TextureOptions::LINEAR)
            .or_insert_with(|| sampler(device, egui::TextureOptions::LINEAR));
        let bind_group = bind_group(device, &self.texture_layout, view, sampler);
        self.textures.insert(
            id,
            Bound {
                bind_group,
                managed: None,
            },
        );
    }

    /// Records egui's frame `full` into `target` (cleared to the colour `clear` first, if
    /// given: the panels' colour, as their frames have no fill; else over what is there, a 3D
    /// view drawn straight into it) after what `encoder` holds already: the textures egui made
    /// this frame, its meshes (their lines thinned first: [`thin`]), then the textures
    /// it freed. Returns the command buffer to submit.
    #[allow(clippy::too_many_arguments)]
    pub fn paint(
        &mut self,
        gpu: &Gpu,
        ctx: &egui::Context,
        full: &mut egui::FullOutput,
        mut encoder: wgpu::CommandEncoder,
        target: &wgpu::TextureView,
        size_px: [u32; 2],
        clear: Option<egui::Color32>,
    ) -> wgpu::CommandBuffer {
        let ppp = full.pixels_per_point;
        let mut shapes = std::mem::take(&mut full.shapes);
        thin::thin(&mut shapes, ppp);
        let primitives = ctx.tessellate(shapes, ppp);
        self.set_textures(gpu, &mut full.textures_delta);
        let locals = Locals {
            screen_size_points: [size_px[0] as f32 / ppp, size_px[1] as f32 / ppp],
            pad: [0.0; 2],
        };
        gpu.queue
            .write_buffer(&self.locals, 0, bytemuck::bytes_of(&locals));
        let draws = self.upload_meshes(gpu, &primitives, ppp, size_px);
        {
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("egui"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view: target,
                    resolve_target: None,
                    ops: wgpu::Operations {
                        load: match clear {
                            Some(c) => {
                                wgpu::LoadOp::Clear(render::clear_color(c.to_array(), self.format))
                            }
                            None => wgpu::LoadOp::Load,
                        },
                        store: wgpu::StoreOp::Store,
                    },
                    depth_slice: None,
                })],
                depth_stencil_attachment: None,
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            pass.set_bind_group(0, &self.locals_bind_group, &[]);
            pass.set_vertex_buffer(0, self.vertices.slice(..));
            pass.set_index_buffer(self.indices.slice(..), wgpu::IndexFormat::Uint32);
            for draw in &draws {
                let Some(texture) = self.textures.get(&draw.texture) else {
                    continue;
                };
                let [x, y, w, h] = draw.scissor;
                pass.set_scissor_rect(x, y, w, h);
                pass.set_pipeline(if draw.opaque {
                    &self.opaque
                } else {
                    &self.blended
                });
                pass.set_bind_group(1, &texture.bind_group, &[]);
                pass.draw_indexed(draw.indices.clone(), draw.base_vertex, 0..1);
            }
        }
        self.free_textures(&mut full.textures_delta);
        encoder.finish()
    }

    /// Writes every mesh's vertices and indices into one buffer each (grown as needed) and
    /// returns the draws, leaving out meshes clipped away.
    fn upload_meshes(
        &mut self,
        gpu: &Gpu,
        primitives: &[egui::ClippedPrimitive],
        ppp: f32,
        size_px: [u32; 2],
    ) -> Vec<Draw> {
        let mut vertices: Vec<egui::epaint::Vertex> = Vec::new();
        let mut indices: Vec<u32> = Vec::new();
        let mut draws = Vec::new();
        for clipped in primitives {
            let egui::epaint::Primitive::Mesh(mesh) = &clipped.primitive else {
                continue;
            };
            let Some(scissor) = scissor(clipped.clip_rect, ppp, size_px) else {
                continue;
            };
            if mesh.indices.is_empty() {
                continue;
            }
            let first = indices.len() as u32;
            // The 3D views are the only native textures; their images are opaque (every pass
            // writes alpha 1), so drawn untinted they need no blending.
            let opaque = matches!(mesh.texture_id, egui::TextureId::User(_))
                && mesh
                    .vertices
                    .iter()
                    .all(|v| v.color == egui::Color32::WHITE);
            draws.push(Draw {
                texture: mesh.texture_id,
                opaque,
                scissor,
                indices: first..first + mesh.indices.len() as u32,
                base_vertex: vertices.len() as i32,
            });
            vertices.extend_from_slice(&mesh.vertices);
            indices.extend_from_slice(&mesh.indices);
        }
        write_growing(
            gpu,
            &mut self.vertices,
            wgpu::BufferUsages::VERTEX,
            bytemuck::cast_slice(&vertices),
        );
        write_growing(
            gpu,
            &mut self.indices,
            wgpu::BufferUsages::INDEX,
            bytemuck::cast_slice(&indices),
        );
        draws
    }
}

/// One egui mesh in the shared buffers.
struct Draw {
    texture: egui::TextureId,
    /// Drawn with the opaque pipeline.
    opaque: bool,
    /// x, y, width, height in pixels (never empty).
    scissor: [u32; 4],
    indices: std::ops::Range<u32>,
    base_vertex: i32,
}

/// The pixels of `clip` (points) inside a target of `size_px`, rounded as egui-wgpu does; none
/// when nothing is left.
fn scissor(clip: egui::Rect, ppp: f32, size_px: [u32; 2]) -> Option<[u32; 4]> {
    let px = |v: f32, max: u32| ((v * ppp).round().max(0.0) as u32).min(max);
    let (x0, y0) = (px(clip.min.x, size_px[0]), px(clip.min.y, size_px[1]));
    let (x1, y1) = (
        px(clip.max.x, size_px[0]).max(x0),
        px(clip.max.y, size_px[1]).max(y0),
    );
    (x1 > x0 && y1 > y0).then_some([x0, y0, x1 - x0, y1 - y0])
}

fn mesh_buffer(device: &wgpu::Device, usage: wgpu::BufferUsages, size: u64) -> wgpu::Buffer {
    device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("ui mesh"),
        size,
        usage: usage | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    })
}

/// Uploads `bytes` into `buffer`, first doubling it until they fit.
fn write_growing(gpu: &Gpu, buffer: &mut wgpu::Buffer, usage: wgpu::BufferUsages, bytes: &[u8]) {
    let needed = bytes.len() as u64;
    if needed > buffer.size() {
        *buffer = mesh_buffer(&gpu.device, usage, needed.next_power_of_two());
    }
    if needed > 0 {
        gpu.queue.write_buffer(buffer, 0, bytes);
    }
}

fn sampler(device: &wgpu::Device, options: egui::TextureOptions) -> wgpu::Sampler {
    let filter = |f| match f {
        egui::TextureFilter::Nearest => wgpu::FilterMode::Nearest,
        egui::TextureFilter::Linear => wgpu::FilterMode::Linear,
    };
    let address = match options.wrap_mode {
        egui::TextureWrapMode::ClampToEdge => wgpu::AddressMode::ClampToEdge,
        egui::TextureWrapMode::Repeat => wgpu::AddressMode::Repeat,
        egui::TextureWrapMode::MirroredRepeat => wgpu::AddressMode::MirrorRepeat,
    };
    device.create_sampler(&wgpu::SamplerDescriptor {
        label: Some("ui"),
        mag_filter: filter(options.magnification),
        min_filter: filter(options.minification),
        address_mode_u: address,
        address_mode_v: address,
        ..Default::default()
    })
}

fn bind_group(
    device: &wgpu::Device,
    layout: &wgpu::BindGroupLayout,
    view: &wgpu::TextureView,
    sampler: &wgpu::Sampler,
) -> wgpu::BindGroup {
    device.create_bind_group(&wgpu::BindGroupDescriptor {
        label: Some("ui texture"),
        layout,
        entries: &[
            wgpu::BindGroupEntry {
                binding: 0,
                resource: wgpu::BindingResource::TextureView(view),
            },
            wgpu::BindGroupEntry {
                binding: 1,
                resource: wgpu::BindingResource::Sampler(sampler),
            },
        ],
    })
}

#[cfg(test)]
mod tests {
    use super::scissor;

    #[test]
    fn scissor_rounds_to_pixels_and_drops_what_is_clipped_away() {
        let rect =
            |x0, y0, x1, y1| egui::Rect::from_min_max(egui::pos2(x0, y0), egui::pos2(x1, y1));
        assert_eq!(
            scissor(rect(0.0, 0.0, 10.0, 5.0), 2.0, [100, 100]),
            Some([0, 0, 20, 10])
        );
        // Clamped to the target, negative corners to 0.
        assert_eq!(
            scissor(rect(-5.0, 40.0, 80.0, 80.0), 2.0, [100, 100]),
            Some([0, 80, 100, 20])
        );
        // Outside or empty: nothing to draw.
        assert_eq!(scissor(rect(60.0, 0.0, 70.0, 10.0), 2.0, [100, 100]), None);
        assert_eq!(scissor(rect(1.0, 1.0, 1.1, 9.0), 2.0, [100, 100]), None);
    }
}
