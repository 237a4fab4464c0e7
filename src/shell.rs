//! The shell: the one frame function the window (`app.rs`) and `kaiten shot` (`headless.rs`)
//! both call, so what the tests see is what a presenter sees.
//!
//! Layout: left the demo list; centre the 3D view (an egui image of the renderers' offscreen
//! target, the one way the 3D view is shown); right the current demo's controls and readouts;
//! bottom the timeline and the demo's F-curves; a status line under everything.
//!
//! Deviation from the original layout (docs/architecture.md): this file was not planned. The frame
//! function needs the demos, the renderers and egui together, and both the window and headless call
//! it, so it lives between them (`app/headless → shell → demos`) rather than inside either.

use crate::demos::{self, Demo, REGISTRY, Shared};
use crate::mesh;
use crate::mocap::{self, Motion};
use crate::render::{DrawData, Gpu, OrbitCamera, Renderers};
use crate::ui;
use egui::{Key, PointerButton, Sense};
use glam::{Vec2, Vec3};
use std::path::{Path, PathBuf};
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

/// The shell's own keys, the same in every demo (each demo's own come from
/// [`Demo::keys`]); the help overlay and README's key table show them.
pub const KEYS: &[(&str, &str)] = &[
    ("Left Right / PageUp PageDown", "previous / next demo"),
    ("1 - 9", "jump to demo"),
    ("Space", "play / pause"),
    ("E", "curves: Euler, expmap, both"),
    ("H", "hide panels (clean 3D view)"),
    ("F", "frame the subject"),
    ("F11", "fullscreen"),
    ("Ctrl+= / Ctrl+-", "UI scale"),
    ("S", "save a PNG of the window"),
    ("F1 or ?", "this help"),
    (
        "mouse",
        "left-drag orbit, wheel zoom, right/middle-drag pan, click picks a joint",
    ),
];

/// The keys the shell takes before a demo sees them ([`KEYS`] as `egui::Key`s): a demo must
/// not declare these.
pub const SHELL_KEYS: &[Key] = &[
    Key::ArrowLeft,
    Key::ArrowRight,
    Key::PageUp,
    Key::PageDown,
    Key::Space,
    Key::E,
    Key::H,
    Key::F,
    Key::F1,
    Key::F11,
    Key::Escape,
    Key::S,
    Key::Num1,
    Key::Num2,
    Key::Num3,
    Key::Num4,
    Key::Num5,
    Key::Num6,
    Key::Num7,
    Key::Num8,
    Key::Num9,
];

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
    stats: Stats,
    adapter: String,
    keys_out: FrameOutput,
}

impl Viewer {
    /// A viewer drawing into targets of `target_format`, on the first demo.
    pub fn new(gpu: &Gpu, target_format: wgpu::TextureFormat) -> Self {
        let ctx = egui::Context::default();
        ctx.set_visuals(egui::Visuals::dark());
        let egui_renderer = egui_wgpu::Renderer::new(
            &gpu.device,
            target_format,
            egui_wgpu::RendererOptions::default(),
        );
        let renderers = Renderers::new(gpu, &mesh::MeshData::bunny());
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
            stats: Stats::default(),
            adapter,
            keys_out: FrameOutput::default(),
        }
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

    /// Opens files: `.obj` replaces the subject mesh, `.bvh` or `.amc` (+ `.asf`, given or found
    /// next to it) goes to the motion viewer. On failure the message is returned and shown in
    /// the window, and what was on show stays.
    pub fn open(&mut self, gpu: &Gpu, paths: &[PathBuf]) -> Result<(), String> {
        let result = self.try_open(gpu, paths);
        if let Err(message) = &result {
            self.error = Some(message.clone());
        } else {
            self.error = None;
        }
        result
    }

    fn try_open(&mut self, gpu: &Gpu, paths: &[PathBuf]) -> Result<(), String> {
        let ext = |p: &Path| {
            p.extension()
                .and_then(|e| e.to_str())
                .map(str::to_ascii_lowercase)
        };
        let asf = paths.iter().find(|p| ext(p).as_deref() == Some("asf"));
        for path in paths {
            match ext(path).as_deref() {
                Some("obj") => {
                    let mesh = mesh::load_obj(path).map_err(|e| e.to_string())?;
                    self.renderers.set_subject(gpu, &mesh);
                    for demo in &mut self.demos {
                        demo.open_mesh(&mesh);
                    }
                }
                Some("bvh") => {
                    let motion = mocap::bvh::load(path).map_err(|e| e.to_string())?;
                    self.show_motion(&motion, path);
                }
                Some("amc") => {
                    let asf = match asf {
                        Some(a) => a.clone(),
                        None => find_asf(path)?,
                    };
                    let motion = mocap::asf_amc::load(&asf, path).map_err(|e| e.to_string())?;
                    self.show_motion(&motion, path);
                }
                Some("asf") => {
                    if !paths.iter().any(|p| ext(p).as_deref() == Some("amc")) {
                        return Err(format!(
                            "{}: an .asf is a skeleton only; open an .amc with it",
                            path.display()
                        ));
                    }
                }
                _ => {
                    return Err(format!(
                        "{}: not a .bvh, .amc, .asf or .obj file",
                        path.display()
                    ));
                }
            }
        }
        Ok(())
    }

    fn show_motion(&mut self, motion: &Motion, path: &Path) {
        let name = path.file_name().map_or_else(
            || path.display().to_string(),
            |n| n.to_string_lossy().into_owned(),
        );
        // Every demo that shows motions gets it. The view stays on the current demo if it is
        // one of them, else goes to the last one (the motion viewer closes the registry).
        let mut accepted = Vec::new();
        for (i, demo) in self.demos.iter_mut().enumerate() {
            if demo.open_motion(motion, &name) {
                self.needs_framing[i] = true;
                accepted.push(i);
            }
        }
        if !accepted.contains(&self.current)
            && let Some(&last) = accepted.last()
        {
            self.current = last;
        }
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
        self.keys_out = FrameOutput::default();
        self.handle_keys(&input.raw.events);
        // A stall (window dragged, machine busy) must not make the demos jump far ahead.
        let dt = input.dt_secs.clamp(0.0, 0.25);
        self.demos[self.current].update(dt);

        let ctx = self.ctx.clone();
        let mut full = ctx.run_ui(input.raw, |ui| self.ui(ui));

        let mut draw = DrawData::default();
        self.demos[self.current].scene(&mut draw, &self.shared);
        self.bounds = draw.bounds();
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
            size_in_pixels: input.size_px,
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

        self.stats.add(f64::from(input.dt_secs), cpu_secs);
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

    /// The current demo's camera, framed on its content when asked (first show, F, new file).
    fn camera_for_frame(&mut self) -> OrbitCamera {
        let camera = &mut self.cameras[self.current];
        if std::mem::take(&mut self.needs_framing[self.current])
            && let Some((centre, radius)) = self.bounds
        {
            camera.frame(centre, radius);
        }
        *camera
    }

    /// The presenter keys, read from this frame's raw events (once per frame, before egui runs,
    /// so a multi-pass egui frame cannot apply them twice). Ignored while a text field (or a
    /// number being typed) has focus and when Ctrl/Cmd/Alt is held (egui's own zoom shortcuts).
    fn handle_keys(&mut self, events: &[egui::Event]) {
        if self.ctx.text_edit_focused() {
            return;
        }
        // Any other focused widget (reached with Tab) gives its focus up: otherwise egui would
        // also take Space as a click on it and the arrows as focus moves.
        if let Some(id) = self.ctx.memory(|m| m.focused()) {
            self.ctx.memory_mut(|m| m.surrender_focus(id));
        }
        for event in events {
            match event {
                egui::Event::Key {
                    key,
                    pressed: true,
                    repeat: false,
                    modifiers,
                    ..
                } if !(modifiers.command || modifiers.ctrl || modifiers.alt) => self.key(*key),
                egui::Event::Text(t) if t == "?" => self.help = !self.help,
                _ => {}
            }
        }
    }

    fn key(&mut self, key: Key) {
        let n = self.demos.len();
        match key {
            Key::ArrowLeft | Key::PageUp => self.current = (self.current + n - 1) % n,
            Key::ArrowRight | Key::PageDown => self.current = (self.current + 1) % n,
            Key::Space => {
                if let Some(t) = self.demos[self.current].timeline() {
                    t.playing = !t.playing;
                }
            }
            Key::E => self.shared.representation = self.shared.representation.next(),
            Key::H => self.panels_hidden = !self.panels_hidden,
            Key::F => self.needs_framing[self.current] = true,
            Key::F1 => self.help = !self.help,
            Key::Escape => self.help = false,
            Key::F11 => self.keys_out.toggle_fullscreen = true,
            Key::S => self.keys_out.save_png = true,
            _ => {
                if let Some(digit) = digit(key) {
                    if digit >= 1 && digit <= n {
                        self.current = digit - 1;
                    }
                } else {
                    self.demos[self.current].key(key);
                }
            }
        }
    }

    /// The egui layout of one frame.
    fn ui(&mut self, ui: &mut egui::Ui) {
        if !self.panels_hidden {
            egui::Panel::bottom("status").show(ui, |ui| {
                ui.horizontal(|ui| {
                    // Until half a second of frames has passed (always, headless) there is
                    // nothing to average yet.
                    let rates = if self.stats.fps > 0.0 {
                        format!(
                            "{:5.1} fps · CPU {:5.2} ms",
                            self.stats.fps, self.stats.cpu_ms
                        )
                    } else {
                        "fps: not measured yet".to_string()
                    };
                    ui.monospace(format!("{rates} · {}", self.adapter));
                    ui.with_layout(egui::Layout::right_to_left(egui::Align::Center), |ui| {
                        ui.label("F1: keys");
                    });
                });
            });
            egui::Panel::left("demos")
                .default_size(190.0)
                .show(ui, |ui| {
                    ui.heading("kaiten");
                    ui.separator();
                    for (i, entry) in REGISTRY.iter().enumerate() {
                        let label = format!("{}  {}", i + 1, entry.title);
                        if ui.selectable_label(self.current == i, label).clicked() {
                            self.current = i;
                        }
                    }
                    ui.separator();
                    ui.label(format!(
                        "curves: {} (E)",
                        self.shared.representation.label()
                    ));
                });
            let demo = &mut self.demos[self.current];
            // One panel (and so one remembered width) per demo: a wide table in one demo must
            // not widen the panel of every later one.
            egui::Panel::right(("controls", self.current))
                .default_size(300.0)
                .show(ui, |ui| {
                    egui::ScrollArea::vertical().show(ui, |ui| {
                        demo.ui(ui, &self.shared);
                        let readouts = demo.readouts();
                        if !readouts.is_empty() {
                            ui.separator();
                            ui::readouts::show(ui, &readouts, self.shared.deterministic);
                        }
                        let keys = demo.keys();
                        if !keys.is_empty() {
                            ui.separator();
                            egui::Grid::new("demo keys").num_columns(2).show(ui, |ui| {
                                for k in keys {
                                    ui.strong(k.names());
                                    ui.label(k.does);
                                    ui.end_row();
                                }
                            });
                        }
                    });
                });
            if demo.timeline().is_some() {
                // A set height (40% of what is left, within 140..320 points): the plots fill
                // what they are given, and a content-sized panel would shrink by a rounding
                // step every frame.
                let height = (ui.available_height() * 0.4).clamp(140.0, 320.0);
                egui::Panel::bottom("curves")
                    .exact_size(height)
                    // Its separator line would run on across the controls panel (egui draws
                    // it below later panels only), striking through the readouts; the 3D
                    // view's edge marks the boundary anyway.
                    .show_separator_line(false)
                    .show(ui, |ui| {
                        if let Some(t) = demo.timeline() {
                            t.ui(ui);
                        }
                        ui.separator();
                        demo.bottom_ui(ui, &self.shared);
                    });
            }
        }
        egui::CentralPanel::no_frame().show(ui, |ui| self.view(ui));
        if self.help {
            egui::Window::new("Keys")
                .collapsible(false)
                .resizable(false)
                .anchor(egui::Align2::CENTER_CENTER, egui::Vec2::ZERO)
                .show(ui.ctx(), |ui| {
                    egui::Grid::new("keys")
                        .num_columns(2)
                        .striped(true)
                        .show(ui, |ui| {
                            for (key, what) in KEYS {
                                ui.strong(*key);
                                ui.label(*what);
                                ui.end_row();
                            }
                            let entry = &REGISTRY[self.current];
                            for (i, k) in self.demos[self.current].keys().iter().enumerate() {
                                if i == 0 {
                                    ui.end_row();
                                    ui.strong(entry.title);
                                    ui.end_row();
                                }
                                ui.strong(k.names());
                                ui.label(k.does);
                                ui.end_row();
                            }
                        });
                });
        }
    }

    /// The central 3D view with its mouse handling and the error banner.
    fn view(&mut self, ui: &mut egui::Ui) {
        let rect = ui.max_rect();
        self.view_rect = rect;
        let response = ui.allocate_rect(rect, Sense::click_and_drag());
        let demo = &mut self.demos[self.current];
        if demo.view_hidden() {
            ui.painter()
                .rect_filled(rect, 0.0, egui::Color32::from_rgb(12, 13, 17));
            ui.painter().text(
                rect.center(),
                egui::Align2::CENTER_CENTER,
                "?",
                // A window so small that the panels leave no view must not ask egui for a
                // 0 px font (it panics).
                egui::FontId::proportional((rect.height().min(rect.width()) * 0.4).max(1.0)),
                egui::Color32::from_gray(70),
            );
            ui.painter().text(
                rect.center_bottom() - egui::vec2(0.0, 24.0),
                egui::Align2::CENTER_CENTER,
                "3D view hidden: V reveals it",
                egui::FontId::proportional(16.0),
                egui::Color32::from_gray(140),
            );
        } else if let Some(texture) = self.scene_texture {
            let uv = egui::Rect::from_min_max(egui::pos2(0.0, 0.0), egui::pos2(1.0, 1.0));
            ui.painter().image(texture, rect, uv, egui::Color32::WHITE);
        }

        let ray_at = |pos: egui::Pos2, camera: &OrbitCamera| {
            let ndc = Vec2::new(
                (pos.x - rect.min.x) / rect.width().max(1.0) * 2.0 - 1.0,
                1.0 - (pos.y - rect.min.y) / rect.height().max(1.0) * 2.0,
            );
            camera.ray(ndc, rect.width() / rect.height().max(1.0))
        };
        let camera = &mut self.cameras[self.current];
        if response.clicked()
            && let Some(pos) = response.interact_pointer_pos()
        {
            demo.pointer_pressed(ray_at(pos, camera));
        }
        if response.drag_started_by(PointerButton::Primary) {
            let origin = ui.input(|i| i.pointer.press_origin());
            self.drag_captured = origin.is_some_and(|p| demo.pointer_pressed(ray_at(p, camera)));
        }
        let delta = response.drag_delta();
        let delta = Vec2::new(delta.x, delta.y);
        if response.dragged_by(PointerButton::Primary) {
            if self.drag_captured {
                if let Some(pos) = response.interact_pointer_pos() {
                    demo.pointer_dragged(ray_at(pos, camera));
                }
            } else {
                camera.orbit(delta);
            }
        }
        if response.dragged_by(PointerButton::Secondary)
            || response.dragged_by(PointerButton::Middle)
        {
            camera.pan(delta, rect.height());
        }
        if response.drag_stopped() {
            self.drag_captured = false;
        }
        if response.hovered() {
            let scroll = ui.input(|i| i.smooth_scroll_delta.y);
            if scroll != 0.0 {
                camera.zoom(scroll);
            }
        }
        if response.double_clicked() {
            self.needs_framing[self.current] = true;
        }

        if let Some(message) = self.error.clone() {
            let banner = egui::Rect::from_min_size(
                rect.min + egui::vec2(8.0, 8.0),
                egui::vec2(rect.width() - 16.0, 0.0),
            );
            let mut dismissed = false;
            ui.scope_builder(egui::UiBuilder::new().max_rect(banner), |ui| {
                egui::Frame::new()
                    .fill(egui::Color32::from_rgb(90, 20, 20))
                    .inner_margin(8.0)
                    .corner_radius(4.0)
                    .show(ui, |ui| {
                        ui.horizontal_wrapped(|ui| {
                            ui.colored_label(
                                egui::Color32::WHITE,
                                format!("Could not open: {message}"),
                            );
                            dismissed = ui.button("dismiss").clicked();
                        });
                    });
            });
            if dismissed {
                self.error = None;
            }
        }
    }
}

/// 1–9 for the digit keys, `None` for other keys.
fn digit(key: Key) -> Option<usize> {
    const DIGITS: [Key; 9] = [
        Key::Num1,
        Key::Num2,
        Key::Num3,
        Key::Num4,
        Key::Num5,
        Key::Num6,
        Key::Num7,
        Key::Num8,
        Key::Num9,
    ];
    DIGITS.iter().position(|&k| k == key).map(|i| i + 1)
}

/// The skeleton file for an AMC dropped alone: an `.asf` in the same folder whose name starts
/// the AMC's (CMU: `86.asf` for `86_01.amc`), or the only `.asf` there.
fn find_asf(amc: &Path) -> Result<PathBuf, String> {
    let dir = amc
        .parent()
        .filter(|d| !d.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let stem = amc
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    let entries = std::fs::read_dir(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let asfs: Vec<PathBuf> = entries
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|e| e.eq_ignore_ascii_case("asf")))
        .collect();
    let prefixed = asfs
        .iter()
        .filter(|p| {
            p.file_stem()
                .is_some_and(|s| stem.starts_with(&*s.to_string_lossy()))
        })
        .max_by_key(|p| p.as_os_str().len());
    match (prefixed, asfs.as_slice()) {
        (Some(p), _) => Ok(p.clone()),
        (None, [only]) => Ok(only.clone()),
        _ => Err(format!(
            "{}: no matching .asf skeleton next to it; open it with its .asf (kaiten --amc FILE --asf FILE)",
            amc.display()
        )),
    }
}
