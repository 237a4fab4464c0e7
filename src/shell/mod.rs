//! The shell: the one frame function the window (`app.rs`) and `kaiten shot` (`headless.rs`)
//! both call, so what the tests see is what a presenter sees.
//!
//! Layout: left the demo list; centre the 3D view (an egui image of the renderers' offscreen
//! target, the one way the 3D view is shown); right the current demo's controls and readouts;
//! bottom the timeline and the demo's F-curves; a status line under everything.
//!
//! By job: this file is the frame plumbing (the one frame function, the viewer's state);
//! `keys` routes keys, `layout` lays out the panels, `view` is the 3D view and its mouse, and
//! `open` opens files.
//!
//! Deviation from the original layout (docs/architecture.md): the shell was not planned. The
//! frame function needs the demos, the renderers and egui together, and both the window and
//! headless call it, so it lives between them (`app/headless → shell → demos`) rather than
//! inside either.

use crate::demos::{self, Demo, REGISTRY, Shared};
use crate::mesh;
mod keys;
mod layout;
mod open;
mod text;
mod view;

pub use keys::{DIGITS, KEYS, SHELL_KEYS, is_shell_key};
pub use open::{Intended, OpenError};
pub use text::TEXT;

use crate::render::{DrawData, Gpu, Label, Msaa, OrbitCamera, Renderers};
use crate::text::Lang;
use crate::ui::placed::{self, Placed};
use glam::Vec3;
use std::time::Instant;

/// One frame's input: egui's events plus the target's size.
pub struct FrameInput {
    /// Events, time and screen rectangle (in points).
    pub raw: egui::RawInput,
    /// Seconds since the last frame (the demos' `update` step).
    pub dt_secs: f32,
    /// Target size in pixels.
    pub size_px: [u32; 2],
}

/// What a frame asks of its host besides presenting.
#[derive(Default)]
pub struct FrameOutput {
    /// egui's requests (cursor, clipboard, viewport commands).
    pub platform: egui::PlatformOutput,
    /// F11 was pressed.
    pub toggle_fullscreen: bool,
    /// S was pressed: save a PNG of the window.
    pub save_png: bool,
    /// egui asked to close (Ctrl+Q).
    pub close: bool,
    /// CPU time of the frame: input, demo update, UI, draw data and command encoding; not the
    /// submit, the GPU or presenting.
    pub cpu_secs: f64,
}

/// Frame statistics for the status line, refreshed twice a second.
#[derive(Default)]
struct Stats {
    fps: f64,
    cpu_ms: f64,
    frames: u32,
    wall_secs: f64,
    cpu_secs: f64,
}

impl Stats {
    /// Adds one frame of `dt_secs` wall time and `cpu_secs` CPU time; every half second the
    /// shown figures become the averages over that half second.
    fn add(&mut self, dt_secs: f64, cpu_secs: f64) {
        self.frames += 1;
        self.wall_secs += dt_secs;
        self.cpu_secs += cpu_secs;
        if self.wall_secs >= 0.5 {
            self.fps = f64::from(self.frames) / self.wall_secs;
            self.cpu_ms = self.cpu_secs / f64::from(self.frames) * 1e3;
            *self = Stats {
                fps: self.fps,
                cpu_ms: self.cpu_ms,
                ..Stats::default()
            };
        }
    }
}

/// The whole viewer: demos, camera, renderers and egui.
pub struct Viewer {
    ctx: egui::Context,
    egui_renderer: egui_wgpu::Renderer,
    renderers: Renderers,
    demos: Vec<Box<dyn Demo>>,
    /// One camera per demo.
    cameras: Vec<OrbitCamera>,
    /// Per demo: frame the camera on its content at the next frame (first show, F, new file).
    needs_framing: Vec<bool>,
    current: usize,
    shared: Shared,
    panels_hidden: bool,
    help: bool,
    error: Option<String>,
    scene_texture: Option<egui::TextureId>,
    view_rect: egui::Rect,
    drag_captured: bool,
    bounds: Option<(Vec3, f32)>,
    /// The labels of the last frame's scene, painted over the 3D view (`view`).
    labels: Vec<Label>,
    stats: Stats,
    adapter: String,
    keys_out: FrameOutput,
    /// The language everything is drawn in (key F2, `--lang`).
    lang: Lang,
    /// Stage mode: the UI scale follows the window (key F3, `--stage`, [`stage_zoom`]).
    stage: bool,
    /// Whether the last frame was in stage mode (to restore the UI scale when it ends).
    was_stage: bool,
    /// The UI scale outside stage mode (Ctrl+= / Ctrl+-, `--scale`).
    ui_scale: f32,
    /// The readouts shown in the last frame, where, and whether fully visible.
    visibility: Vec<crate::ui::readouts::Shown>,
    /// Where the last frame laid out its panels, plots, tables and headlines.
    placed: Vec<Placed>,
    /// The recent files and the last folder (the window keeps them in the settings file).
    settings: crate::settings::Settings,
    /// The file dialog, while one is on show.
    dialog: Option<open::Dialog>,
    /// Files the dialog or the recent list chose this frame.
    chosen: Vec<std::path::PathBuf>,
}

/// How the viewer looks: what `--lang`, `--stage` and `--scale` set, and the settings file
/// keeps.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Look {
    /// The language of everything on screen.
    pub lang: Lang,
    /// Stage mode ([`stage_zoom`]).
    pub stage: bool,
    /// The UI scale outside stage mode.
    pub ui_scale: f32,
}

impl Default for Look {
    fn default() -> Self {
        Self {
            lang: Lang::En,
            stage: false,
            ui_scale: 1.0,
        }
    }
}

/// The UI scale of stage mode for a window of `w`×`h` points at scale 1: 1.6 at 1920×1080
/// (body text 13 pt → 20.8 px, headlines 20 pt → 32 px), in proportion to the window's
/// smaller side ratio, never below 1.
pub fn stage_zoom(w: f32, h: f32) -> f32 {
    (1.6 * (w / 1920.0).min(h / 1080.0)).max(1.0)
}

impl Viewer {
    /// A viewer drawing into targets of `target_format`, on the first demo, its 3D view
    /// multisampled as `msaa` asks.
    pub fn new(gpu: &Gpu, target_format: wgpu::TextureFormat, msaa: Msaa) -> Self {
        let ctx = egui::Context::default();
        ctx.set_visuals(egui::Visuals::dark());
        crate::ui::fonts::install(&ctx);
        let egui_renderer = egui_wgpu::Renderer::new(
            &gpu.device,
            target_format,
            egui_wgpu::RendererOptions::default(),
        );
        let renderers = Renderers::new(gpu, &mesh::MeshData::bunny(), msaa);
        let adapter = format!("{} · MSAA {}×", gpu.label(), renderers.sample_count());
        Self {
            ctx,
            egui_renderer,
            renderers,
            demos: REGISTRY.iter().map(|e| (e.build)()).collect(),
            cameras: vec![OrbitCamera::default(); REGISTRY.len()],
            needs_framing: vec![true; REGISTRY.len()],
            current: 0,
            shared: Shared::default(),
            panels_hidden: false,
            help: false,
            error: None,
            scene_texture: None,
            view_rect: egui::Rect::NOTHING,
            drag_captured: false,
            bounds: None,
            labels: Vec::new(),
            stats: Stats::default(),
            adapter,
            keys_out: FrameOutput::default(),
            lang: Lang::En,
            stage: false,
            was_stage: false,
            ui_scale: 1.0,
            visibility: Vec::new(),
            placed: Vec::new(),
            settings: crate::settings::Settings::default(),
            dialog: None,
            chosen: Vec::new(),
        }
    }

    /// Language, stage mode and UI scale as they are now (F2, F3 and Ctrl+= change them).
    pub fn look(&self) -> Look {
        Look {
            lang: self.lang,
            stage: self.stage,
            ui_scale: self.ui_scale,
        }
    }

    /// Draws from the next frame on in `look` (the UI scale clamped to 0.5..=4).
    pub fn set_look(&mut self, look: Look) {
        self.lang = look.lang;
        self.stage = look.stage;
        self.ui_scale = look.ui_scale.clamp(0.5, 4.0);
        if !self.stage {
            self.ctx.set_zoom_factor(self.ui_scale);
        }
    }

    /// Per readout shown in the last frame, its id and whether it was fully visible (inside
    /// the window, not scrolled away or covered).
    pub fn readout_visibility(&self) -> &[crate::ui::readouts::Shown] {
        &self.visibility
    }

    /// Where the last frame laid out its panels, plots, tables and headline readouts
    /// ([`placed::problems`] finds overlaps in them).
    pub fn placed(&self) -> &[Placed] {
        &self.placed
    }

    /// Stage mode's UI scale for this frame, or the user's scale when it ends.
    fn apply_scale(&mut self, raw: &egui::RawInput, size_px: [u32; 2]) {
        let zoom = self.ctx.zoom_factor();
        self.ctx.options_mut(|o| o.zoom_with_keyboard = !self.stage);
        if self.stage {
            if !self.was_stage {
                self.ui_scale = zoom;
            }
            let native = raw.viewport().native_pixels_per_point.unwrap_or(1.0);
            let z = stage_zoom(size_px[0] as f32 / native, size_px[1] as f32 / native);
            if (z - zoom).abs() > 1e-4 {
                self.ctx.set_zoom_factor(z);
            }
        } else if self.was_stage {
            self.ctx.set_zoom_factor(self.ui_scale);
        } else {
            self.ui_scale = zoom;
        }
        self.was_stage = self.stage;
    }

    /// Switches to demo `id`; an unknown id is an error listing the known ones.
    pub fn select(&mut self, id: &str) -> Result<(), String> {
        let index = demos::index_of(id)
            .ok_or_else(|| format!("unknown demo {id:?}; demos: {}", demos::ids()))?;
        self.current = index;
        Ok(())
    }

    /// The egui context (the window's egui-winit state feeds it).
    pub fn egui_ctx(&self) -> &egui::Context {
        &self.ctx
    }

    /// Id of the demo on show.
    pub fn current_id(&self) -> &'static str {
        REGISTRY[self.current].id
    }

    /// True while the current demo waits for background work ([`Demo::busy`]).
    pub fn busy(&self) -> bool {
        self.demos[self.current].busy()
    }

    /// Hides wall-clock figures ([`Shared::deterministic`]): the snapshot tests' mode.
    pub fn set_deterministic(&mut self, on: bool) {
        self.shared.deterministic = on;
    }

    /// The 3D view's multisample count (1 or 4; the status line shows it).
    pub fn msaa_samples(&self) -> u32 {
        self.renderers.sample_count()
    }

    /// Where the 3D view was laid out in the last frame (points).
    pub fn view_rect(&self) -> egui::Rect {
        self.view_rect
    }

    /// The current demo's readouts.
    pub fn readouts(&self) -> Vec<crate::ui::Readout> {
        self.demos[self.current].readouts()
    }

    /// Steps the current demo's simulation only (no UI, no GPU): `kaiten shot --time`.
    pub fn step(&mut self, dt_secs: f32) {
        self.demos[self.current].update(dt_secs);
    }

    /// The error shown in the window, if any (a file that failed to open).
    pub fn error(&self) -> Option<&str> {
        self.error.as_deref()
    }

    /// Runs one frame: keys, demo update, egui, draw data, the 3D view and egui rendered into
    /// `target` (a surface or offscreen texture of the format given to [`Viewer::new`]).
    pub fn frame(
        &mut self,
        gpu: &Gpu,
        input: FrameInput,
        target: &wgpu::TextureView,
    ) -> FrameOutput {
        let start = Instant::now();
        let size_px = input.size_px;
        let dt_secs = input.dt_secs;
        let mut full = self.lay_out(input);
        let ctx = self.ctx.clone();
        self.open_chosen(gpu);

        let mut draw = DrawData::default();
        self.demos[self.current].scene(&mut draw, &self.shared);
        self.bounds = draw.bounds();
        self.labels = std::mem::take(&mut draw.labels);
        if self.demos[self.current].take_reframe() {
            self.needs_framing[self.current] = true;
        }
        let camera = self.camera_for_frame();

        let ppp = full.pixels_per_point;
        let mut encoder = gpu
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("frame"),
            });
        let view_px = [
            (self.view_rect.width() * ppp).round().max(0.0) as u32,
            (self.view_rect.height() * ppp).round().max(0.0) as u32,
        ];
        if view_px[0] > 0 && view_px[1] > 0 && !self.demos[self.current].view_hidden() {
            let (view, recreated) =
                self.renderers
                    .render_scene(gpu, &mut encoder, view_px, &camera, &draw);
            if recreated {
                match self.scene_texture {
                    Some(id) => self.egui_renderer.update_egui_texture_from_wgpu_texture(
                        &gpu.device,
                        view,
                        wgpu::FilterMode::Linear,
                        id,
                    ),
                    None => {
                        self.scene_texture = Some(self.egui_renderer.register_native_texture(
                            &gpu.device,
                            view,
                            wgpu::FilterMode::Linear,
                        ));
                    }
                }
            }
        }

        let primitives = ctx.tessellate(std::mem::take(&mut full.shapes), ppp);
        for (id, deltas) in full.textures_delta.set.drain() {
            for delta in deltas {
                self.egui_renderer
                    .update_texture(&gpu.device, &gpu.queue, id, &delta);
            }
        }
        let screen = egui_wgpu::ScreenDescriptor {
            size_in_pixels: size_px,
            pixels_per_point: ppp,
        };
        let mut buffers = self.egui_renderer.update_buffers(
            &gpu.device,
            &gpu.queue,
            &mut encoder,
            &primitives,
            &screen,
        );
        {
            let mut pass = encoder
                .begin_render_pass(&wgpu::RenderPassDescriptor {
                    label: Some("egui"),
                    color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                        view: target,
                        resolve_target: None,
                        ops: wgpu::Operations {
                            load: wgpu::LoadOp::Clear(wgpu::Color::BLACK),
                            store: wgpu::StoreOp::Store,
                        },
                        depth_slice: None,
                    })],
                    depth_stencil_attachment: None,
                    timestamp_writes: None,
                    occlusion_query_set: None,
                    multiview_mask: None,
                })
                .forget_lifetime();
            self.egui_renderer.render(&mut pass, &primitives, &screen);
        }
        for id in full.textures_delta.free.drain() {
            self.egui_renderer.free_texture(&id);
        }
        buffers.push(encoder.finish());
        let cpu_secs = start.elapsed().as_secs_f64();
        gpu.queue.submit(buffers);

        self.stats.add(f64::from(dt_secs), cpu_secs);
        let close = full.viewport_output.values().any(|v| {
            v.commands
                .iter()
                .any(|c| matches!(c, egui::ViewportCommand::Close))
        });
        FrameOutput {
            platform: full.platform_output,
            close,
            cpu_secs,
            ..std::mem::take(&mut self.keys_out)
        }
    }

    /// A frame's layout and nothing drawn: keys, the demo's update and egui's layout (what
    /// [`Viewer::placed`] and [`Viewer::readout_visibility`] report), for the layout tests at
    /// any window size. The textures egui made (new glyphs) are uploaded, so later frames have
    /// them.
    pub fn lay_out_only(&mut self, gpu: &Gpu, input: FrameInput) {
        let mut full = self.lay_out(input);
        for (id, deltas) in full.textures_delta.set.drain() {
            for delta in deltas {
                self.egui_renderer
                    .update_texture(&gpu.device, &gpu.queue, id, &delta);
            }
        }
        for id in full.textures_delta.free.drain() {
            self.egui_renderer.free_texture(&id);
        }
    }

    /// The first half of a frame: keys, the demo's update and egui's layout.
    fn lay_out(&mut self, input: FrameInput) -> egui::FullOutput {
        self.keys_out = FrameOutput::default();
        self.handle_keys(&input.raw.events);
        crate::text::set_lang(self.lang);
        self.apply_scale(&input.raw, input.size_px);
        // A stall (window dragged, machine busy) must not make the demos jump far ahead.
        let dt = input.dt_secs.clamp(0.0, 0.25);
        self.demos[self.current].update(dt);
        let ctx = self.ctx.clone();
        let full = ctx.run_ui(input.raw, |ui| {
            // A pass egui discards and reruns must not leave its records behind.
            placed::take(ui.ctx());
            self.ui(ui);
        });
        self.placed = placed::take(&ctx);
        full
    }

    /// The current demo's camera, framed on its content when asked (first show, F, new file):
    /// on the demo's [`Demo::extent`] where it has one, else on this frame's bounds.
    fn camera_for_frame(&mut self) -> OrbitCamera {
        let rect = self.view_rect;
        let aspect = if rect.width() > 0.0 && rect.height() > 0.0 {
            rect.aspect_ratio()
        } else {
            16.0 / 9.0
        };
        let sphere = self.demos[self.current].extent().or(self
            .bounds
            .map(|(centre, radius)| (centre, radius * BOUNDS_SHARE)));
        let camera = &mut self.cameras[self.current];
        if std::mem::take(&mut self.needs_framing[self.current])
            && let Some((centre, radius)) = sphere
        {
            camera.frame(centre, radius, aspect);
        }
        *camera
    }
}

/// The share of [`DrawData::bounds`]' radius that framing fits into the view: those bounds
/// count each mesh as the sphere of its largest axis (a bone as a sphere of its length), far
/// beyond what is drawn, so fitting all of them left the subject small.
const BOUNDS_SHARE: f32 = 0.8 / crate::render::camera::FRAME_MARGIN;
