//! The window's frame rendered offscreen with no display: `kaiten shot`, `kaiten record`
//! ([`Headless::advance`]), timing runs and the snapshot tests. Same [`Viewer::frame`] as the window, into an [`Offscreen`] target.

use crate::render::offscreen::{OFFSCREEN_FORMAT, Offscreen};
use crate::render::{Gpu, Msaa, RenderError};
use crate::shell::presenter::Presenter;
use crate::shell::{FrameInput, FrameOutput, Viewer};
use crate::ui::placed;
use std::path::Path;

/// A frame's input for a window of `size` pixels at UI scale `zoom`, at `time_secs`.
fn input_at(
    gpu: &Gpu,
    size: [u32; 2],
    time_secs: f64,
    zoom: f32,
    dt_secs: f32,
    events: Vec<egui::Event>,
) -> FrameInput {
    let [w, h] = size;
    let raw = egui::RawInput {
        screen_rect: Some(egui::Rect::from_min_size(
            egui::Pos2::ZERO,
            egui::vec2(w as f32, h as f32) / zoom,
        )),
        time: Some(time_secs),
        predicted_dt: dt_secs,
        focused: true,
        max_texture_side: Some(gpu.device.limits().max_texture_dimension_2d as usize),
        events,
        ..Default::default()
    };
    FrameInput {
        raw,
        dt_secs,
        size_px: size,
    }
}

/// Longest a shot waits for a demo's background work ([`Viewer::busy`]).
pub const BUSY_TIMEOUT_SECS: f32 = 120.0;

/// Fixed simulation step of headless runs (60 Hz), so a shot at a given time is reproducible.
pub const STEP_SECS: f32 = 1.0 / 60.0;

/// Latest time a shot may be taken at (seconds): ten minutes, 36,000 steps of [`STEP_SECS`], so a
/// shot always ends (`kaiten shot --time` refuses more, and NaN or infinities).
pub const MAX_SHOT_SECS: f32 = 600.0;

/// Why a headless run failed.
#[derive(Debug, thiserror::Error)]
pub enum HeadlessError {
    /// No GPU (not even a software one).
    #[error(transparent)]
    Render(#[from] RenderError),
    /// A demo id was rejected.
    #[error("{0}")]
    Input(String),
    /// A file could not be opened.
    #[error(transparent)]
    Open(#[from] crate::shell::OpenError),
    /// The frame could not be read back from the GPU.
    #[error("reading the frame back from the GPU failed")]
    Readback,
    /// The PNG could not be written.
    // The reason is in the message and not a chained source, so that a printed chain
    // (`{:#}`) says it once.
    #[error("{path}: cannot write PNG: {reason}")]
    Png {
        /// The file.
        path: String,
        /// What went wrong.
        reason: image::ImageError,
    },
}

/// A GPU, a viewer and an offscreen window of a fixed size.
pub struct Headless {
    gpu: Gpu,
    viewer: Viewer,
    target: Offscreen,
    time_secs: f64,
    pending: Vec<egui::Event>,
    /// The presenter's window and its target, once [`Headless::open_presenter`] opened it:
    /// every frame then draws it after the audience window's, as the window with
    /// `--presenter` does.
    presenter: Option<(Presenter, Offscreen)>,
}

impl Headless {
    /// A headless viewer of `size` pixels on the first demo, multisampled as the window would
    /// be by default ([`Msaa::Auto`]).
    pub fn new(size: [u32; 2]) -> Result<Self, HeadlessError> {
        Self::with_msaa(size, Msaa::Auto)
    }

    /// [`Headless::new`] with the 3D view multisampled as `msaa` asks (`kaiten shot --msaa`).
    /// A size whose frames would take more than [`MAX_FRAME_BYTES`] ([`frame_bytes`]) is
    /// refused before anything is allocated.
    pub fn with_msaa(size: [u32; 2], msaa: Msaa) -> Result<Self, HeadlessError> {
        let samples = match msaa {
            Msaa::X1 => 1,
            Msaa::Auto | Msaa::X4 => 4,
        };
        check_frame_bytes(size, samples).or_else(|e| match msaa {
            // Auto is 1 sample on a software renderer: ask the adapter before refusing.
            Msaa::Auto => check_frame_bytes(size, 1),
            _ => Err(e),
        })?;
        let gpu = Gpu::headless()?;
        if msaa == Msaa::Auto && !gpu.is_cpu() {
            check_frame_bytes(size, samples)?;
        }
        Ok(Self::on(gpu, size, msaa))
    }

    /// [`Headless::new`] on `backends` only ([`Gpu::headless_on`]: the snapshot tests, on GL).
    pub fn on_backends(size: [u32; 2], backends: wgpu::Backends) -> Result<Self, HeadlessError> {
        Ok(Self::on(Gpu::headless_on(backends)?, size, Msaa::Auto))
    }

    fn on(gpu: Gpu, size: [u32; 2], msaa: Msaa) -> Self {
        let mut viewer = Viewer::new(&gpu, OFFSCREEN_FORMAT, msaa);
        // A shot shows the demo itself; a recording turns the title cards back on.
        viewer.set_title_cards(false);
        let target = Offscreen::new(&gpu, size, OFFSCREEN_FORMAT);
        Self {
            gpu,
            viewer,
            target,
            time_secs: 0.0,
            pending: Vec::new(),
            presenter: None,
        }
    }

    /// Hides wall-clock figures, so that a state always renders the same picture (the snapshot
    /// tests' mode; [`crate::demos::Shared::deterministic`]).
    pub fn set_deterministic(&mut self, on: bool) {
        self.viewer.set_deterministic(on);
    }

    /// The viewer (to select a demo, open files).
    pub fn viewer(&mut self) -> &mut Viewer {
        &mut self.viewer
    }

    /// The GPU (for [`Viewer::open`]).
    pub fn gpu(&self) -> &Gpu {
        &self.gpu
    }

    /// Opens files as the window would; an error is returned (and not only shown).
    pub fn open(&mut self, paths: &[std::path::PathBuf]) -> Result<(), HeadlessError> {
        self.viewer
            .open(&self.gpu, paths)
            .map_err(HeadlessError::Open)
    }

    /// Opens files as the window does for its command-line flags ([`Viewer::open_as`]).
    pub fn open_as(&mut self, files: &[crate::shell::Intended]) -> Result<(), HeadlessError> {
        self.viewer
            .open_as(&self.gpu, files)
            .map_err(HeadlessError::Open)
    }

    /// Queues a key press (and release) for the next frame, as if typed in the window.
    pub fn press(&mut self, key: egui::Key) {
        self.press_with(key, egui::Modifiers::NONE);
    }

    /// Queues a key press (and release) with `modifiers` held (Ctrl+O).
    pub fn press_with(&mut self, key: egui::Key, modifiers: egui::Modifiers) {
        for pressed in [true, false] {
            self.pending.push(egui::Event::Key {
                key,
                physical_key: None,
                pressed,
                repeat: false,
                modifiers,
            });
        }
    }

    /// Queues a primary click at `pos` (points) for the next frames: the pointer moves there
    /// and presses in one frame and releases in the next, as a real click spans frames.
    pub fn click(&mut self, pos: egui::Pos2) {
        let button = |pressed| egui::Event::PointerButton {
            pos,
            button: egui::PointerButton::Primary,
            pressed,
            modifiers: egui::Modifiers::NONE,
        };
        self.pending
            .extend([egui::Event::PointerMoved(pos), button(true)]);
        self.frame(0.0);
        self.pending.push(button(false));
    }

    /// Renders one frame, advancing the demo by `dt_secs`: the audience window's, then the
    /// presenter's if it is open ([`Headless::open_presenter`]).
    pub fn frame(&mut self, dt_secs: f32) -> FrameOutput {
        let input = self.input(self.target.size(), dt_secs);
        let out = self.viewer.frame(&self.gpu, input, self.target.view());
        if let Some((presenter, target)) = &mut self.presenter {
            // The presenter's window is at UI scale 1, with no events of its own.
            let input = input_at(
                &self.gpu,
                target.size(),
                self.time_secs,
                1.0,
                0.0,
                Vec::new(),
            );
            presenter.frame(
                &self.gpu,
                &mut self.viewer,
                input,
                target.view(),
                &self.target,
            );
        }
        out
    }

    /// Opens the presenter's window at `size` pixels (again: at a new size): from the next
    /// frame on, every frame draws it too, as the window with `--presenter` does.
    pub fn open_presenter(&mut self, size: [u32; 2]) {
        let presenter = match self.presenter.take() {
            Some((presenter, target)) if target.size() == size => (presenter, target),
            kept => (
                kept.map_or_else(|| Presenter::new(&self.gpu, OFFSCREEN_FORMAT), |(p, _)| p),
                Offscreen::new(&self.gpu, size, OFFSCREEN_FORMAT),
            ),
        };
        self.presenter = Some(presenter);
    }

    /// Where the presenter window's last frame put its pictures ([`Presenter::placed`]).
    pub fn presenter_placed(&self) -> Vec<placed::Placed> {
        self.presenter()
            .map_or_else(Vec::new, |p| p.placed().to_vec())
    }

    /// The presenter's window, if it is open.
    pub fn presenter(&self) -> Option<&Presenter> {
        self.presenter.as_ref().map(|(p, _)| p)
    }

    /// The presenter window's size in pixels, if it is open.
    pub fn presenter_size(&self) -> Option<[u32; 2]> {
        self.presenter.as_ref().map(|(_, target)| target.size())
    }

    /// Lays out one frame for a window of `size` pixels (any size: nothing is rendered) and
    /// returns where its panels, plots, tables and headlines went; queued keys act in it.
    /// [`Viewer::readout_visibility`] then tells which readouts were fully visible.
    pub fn lay_out(&mut self, size: [u32; 2]) -> Vec<crate::ui::placed::Placed> {
        let input = self.input(size, 0.0);
        self.viewer.lay_out_only(&self.gpu, input);
        self.viewer.placed().to_vec()
    }

    /// This frame's input for a window of `size` pixels: the queued events, the clock.
    fn input(&mut self, size: [u32; 2], dt_secs: f32) -> FrameInput {
        self.time_secs += f64::from(dt_secs);
        // In points, as egui-winit gives it: pixels over the UI scale now in use (egui rescales
        // it itself in the frame where the scale changes).
        let zoom = self.viewer.egui_ctx().zoom_factor();
        let events = std::mem::take(&mut self.pending);
        input_at(&self.gpu, size, self.time_secs, zoom, dt_secs, events)
    }

    /// Draws frames until the current demo's background work ([`Viewer::busy`]) is done, for
    /// at most [`BUSY_TIMEOUT_SECS`]; returns whether there was any.
    pub fn finish_background_work(&mut self) -> bool {
        let busy = self.viewer.busy();
        let start = std::time::Instant::now();
        while self.viewer.busy() && start.elapsed().as_secs_f32() < BUSY_TIMEOUT_SECS {
            std::thread::sleep(std::time::Duration::from_millis(20));
            self.frame(0.0);
            self.wait();
        }
        busy
    }

    /// Waits for the GPU to finish the frames submitted so far.
    pub fn wait(&self) {
        // A failed poll means a lost device; the next readback reports it.
        let _ = self.gpu.device.poll(wgpu::PollType::wait_indefinitely());
    }

    /// The demo `id` at `time_secs` (stepped at [`STEP_SECS`] from 0), as RGBA8 rows; keys
    /// queued with [`Headless::press`] act first, in a frame drawn before the clock runs. Three frames are drawn at
    /// that time so egui's layout has settled (its first pass sizes panels and fonts), after
    /// any background work the keys started (a benchmark, [`Viewer::busy`]) has finished, for
    /// at most [`BUSY_TIMEOUT_SECS`]. `time_secs` must be in 0..=[`MAX_SHOT_SECS`] (NaN and
    /// infinities are refused, never stepped).
    pub fn shot(&mut self, id: &str, time_secs: f32) -> Result<Vec<u8>, HeadlessError> {
        if !(0.0..=MAX_SHOT_SECS).contains(&time_secs) {
            return Err(HeadlessError::Input(format!(
                "shot time {time_secs} s: expected a number of seconds from 0 to {MAX_SHOT_SECS}"
            )));
        }
        self.viewer.select(id).map_err(HeadlessError::Input)?;
        // Keys act first (a preset key restarts a simulation), then the clock runs to the
        // shot's time.
        if !self.pending.is_empty() {
            self.frame(0.0);
        }
        let steps = (time_secs / STEP_SECS).round() as usize;
        for _ in 0..steps {
            self.viewer.step(STEP_SECS);
        }
        self.frame(0.0);
        self.finish_background_work();
        for _ in 0..3 {
            self.frame(0.0);
        }
        self.target
            .read_rgba(&self.gpu)
            .map_err(|_| HeadlessError::Readback)
    }

    /// The presenter's window ([`Presenter`]) as it is now, beside the audience window of the
    /// last frame (take a [`Headless::shot`] first), as RGBA8 rows, at the size it was opened
    /// at ([`Headless::open_presenter`]; opened at the audience window's size if it was not).
    /// Three frames are drawn, with no time passing, so egui's layout has settled.
    pub fn presenter_shot(&mut self) -> Result<Vec<u8>, HeadlessError> {
        if self.presenter.is_none() {
            self.open_presenter(self.target.size());
        }
        for _ in 0..3 {
            self.frame(0.0);
        }
        let (_, target) = self.presenter.as_ref().expect("opened above");
        target
            .read_rgba(&self.gpu)
            .map_err(|_| HeadlessError::Readback)
    }

    /// The next frame of a recording (`kaiten record`), after [`Headless::shot`] at 0 gave the
    /// first: the demo's clock advances `dt_secs` in equal steps of at most [`STEP_SECS`]
    /// (exactly [`STEP_SECS`] when `dt_secs` is a whole number of them, so frame `i` at 30 fps
    /// shows the state `kaiten shot --time i/30` does), egui's clock by `dt_secs`, then one
    /// frame is drawn and read back as RGBA8 rows. Background work the step started
    /// ([`Viewer::busy`]) is waited for, as [`Headless::shot`] does, so the pictures never depend
    /// on the machine's speed. The frame statistics see no wall time (the status line's rates
    /// stay "not measured"), so a recording is the same on any machine.
    pub fn advance(&mut self, dt_secs: f32) -> Result<Vec<u8>, HeadlessError> {
        self.advance_drawn(dt_secs)?;
        self.read_frame()
    }

    /// [`Headless::advance`] without the readback: the demo stepped and the frame drawn (its
    /// commands submitted to the GPU), for [`Headless::read_frame`] to read. `kaiten record
    /// --timing` times the two halves apart.
    pub fn advance_drawn(&mut self, dt_secs: f32) -> Result<(), HeadlessError> {
        if !(0.0..=MAX_SHOT_SECS).contains(&dt_secs) {
            return Err(HeadlessError::Input(format!(
                "frame step {dt_secs} s: expected a number of seconds from 0 to {MAX_SHOT_SECS}"
            )));
        }
        // 1/30 over 1/60 may be 2.0000002 in f32: a whole number of steps stays whole.
        let ratio = dt_secs / STEP_SECS;
        let steps = (ratio - 1e-3).ceil().max(0.0) as usize;
        let step = if (ratio - steps as f32).abs() < 1e-3 {
            STEP_SECS
        } else {
            dt_secs / steps as f32
        };
        for _ in 0..steps {
            self.viewer.step(step);
        }
        let mut input = self.input(self.target.size(), dt_secs);
        // The demo was stepped above; a frame's own dt would step it again and count as wall
        // time in the status line's rates.
        input.dt_secs = 0.0;
        self.viewer.frame(&self.gpu, input, self.target.view());
        if self.finish_background_work() {
            // The finished work's result, laid out and drawn.
            for _ in 0..2 {
                self.frame(0.0);
            }
        }
        Ok(())
    }

    /// The last frame drawn, read back from the GPU as RGBA8 rows (waiting for it to finish).
    pub fn read_frame(&mut self) -> Result<Vec<u8>, HeadlessError> {
        self.target
            .read_rgba(&self.gpu)
            .map_err(|_| HeadlessError::Readback)
    }

    /// What the last frame laid out ([`Layout`]; `kaiten shot --layout`), with demo `id` on
    /// show. The texts and plots are there once [`Viewer::set_record_layout`] was on for that
    /// frame; the subject once a frame was rendered ([`Headless::shot`]).
    pub fn layout(&mut self, id: &str) -> Layout {
        let size = self.size();
        let viewer = &self.viewer;
        let ppp = viewer.egui_ctx().pixels_per_point();
        let px =
            |r: egui::Rect| [r.min.x, r.min.y, r.width(), r.height()].map(|v| (v * ppp).round());
        let texts = viewer.texts();
        Layout {
            demo: id.to_string(),
            size,
            texts: texts
                .iter()
                .map(|t| LaidOutText {
                    text: t.text.clone(),
                    lines: t.lines.clone(),
                    rect: px(t.rect),
                    cut: t.cut,
                })
                .collect(),
            plots: viewer
                .plots()
                .iter()
                .map(|p| {
                    let [x_ticks, y_ticks] = placed::ticks(p.frame, texts);
                    LaidOutPlot {
                        id: p.id.clone(),
                        title: p.title.clone(),
                        title_shown: placed::title_shown(&p.title, texts),
                        x_ticks,
                        y_ticks,
                        frame: px(p.frame),
                        inside: placed::inside(p.frame, texts),
                        over_ticks: placed::over_ticks(p.frame, texts),
                    }
                })
                .collect(),
            status_line: StatusLine {
                visible: viewer.status_line_shown(),
            },
            view: ViewBoxes {
                rect: px(viewer.view_rect()),
                subject: viewer.subject_rect().map(px),
                figures: viewer.figure_rects().iter().map(|&r| px(r)).collect(),
            },
        }
    }

    /// Width and height of the offscreen window.
    pub fn size(&self) -> [u32; 2] {
        self.target.size()
    }
}

/// Most memory the frames of one headless window may take (1 GiB): [`frame_bytes`].
pub const MAX_FRAME_BYTES: u64 = 1 << 30;

/// The memory a headless window of `size` takes for its frames at `samples` samples a pixel,
/// as a model: per pixel 10 bytes (the RGBA8 target, its read-back copy and the row of the
/// encoder) and per sample 8 bytes (colour and depth). `kaiten shot --size 8192x8192` peaked
/// at 1.17 GB with one sample (17.4 bytes a pixel; the model says 18).
pub fn frame_bytes(size: [u32; 2], samples: u64) -> u64 {
    u64::from(size[0]) * u64::from(size[1]) * (10 + 8 * samples)
}

/// Refuses a size whose frames would take more than [`MAX_FRAME_BYTES`].
fn check_frame_bytes(size: [u32; 2], samples: u64) -> Result<(), HeadlessError> {
    let bytes = frame_bytes(size, samples);
    if bytes > MAX_FRAME_BYTES {
        return Err(HeadlessError::Input(format!(
            "{}x{} pixels at {samples} sample(s) a pixel need about {bytes} bytes of frames \
             (pixels x (10 + 8 x samples)), more than the limit of {MAX_FRAME_BYTES} bytes \
             (1 GiB); use a smaller --size{}",
            size[0],
            size[1],
            if samples > 1 { " or --msaa 1" } else { "" }
        )));
    }
    Ok(())
}

/// What a frame laid out, as `kaiten shot --layout` prints it: the texts with their rows, the
/// plots with their tick labels, the status line, the 3D view and its subject.
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
pub struct Layout {
    /// The demo on show.
    pub demo: String,
    /// The window's size in pixels.
    pub size: [u32; 2],
    /// Every text drawn, in paint order.
    pub texts: Vec<LaidOutText>,
    /// Every plot drawn.
    pub plots: Vec<LaidOutPlot>,
    /// The developer's status line.
    pub status_line: StatusLine,
    /// The 3D view.
    pub view: ViewBoxes,
}

/// A text and the rows egui laid it out in.
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
pub struct LaidOutText {
    /// The text.
    pub text: String,
    /// Its rows exactly as laid out (line feeds between them left out).
    pub lines: Vec<String>,
    /// Where it was drawn, [x, y, w, h] in pixels.
    pub rect: [f32; 4],
    /// Drawn partly outside its panel or scroll area: a row cut through, or rows cut off.
    pub cut: bool,
}

/// A plot: its title and the tick labels drawn on its axes.
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
pub struct LaidOutPlot {
    /// The plot's id.
    pub id: String,
    /// Its title (empty where its caption is a panel header).
    pub title: String,
    /// The title was drawn in full: some text of the frame is it, not cut.
    pub title_shown: bool,
    /// The labels under the plot, left to right as drawn.
    pub x_ticks: Vec<String>,
    /// The labels left of the plot.
    pub y_ticks: Vec<String>,
    /// The plotting area, [x, y, w, h] in pixels (the axes outside it).
    pub frame: [f32; 4],
    /// The texts drawn over the plotting area (legends, notes): none on a readable plot.
    pub inside: Vec<String>,
    /// Texts that overlap a tick label, each as "label / text": none on a readable plot.
    pub over_ticks: Vec<String>,
}

/// Whether the status line was on show.
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
pub struct StatusLine {
    /// It was laid out.
    pub visible: bool,
}

/// The 3D view's rectangle and its subject's, as [x, y, w, h] in pixels.
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
pub struct ViewBoxes {
    /// The view.
    pub rect: [f32; 4],
    /// The screen box of what the view drew (the skeleton or mesh it frames); `None` where
    /// it drew nothing.
    pub subject: Option<[f32; 4]>,
    /// The screen box of each skeleton or skinned body it drew as a figure (a line-up's
    /// figures side by side).
    pub figures: Vec<[f32; 4]>,
}

/// Writes RGBA8 rows as a PNG, compressed hard (screenshots are committed to docs/ and
/// tests/snapshots/; a shot's render time dwarfs the extra compression time). The file is
/// written whole or not at all ([`crate::files::Replace`]): a failed write, a full disk among
/// them, is an error and leaves what was at `path` before.
pub fn save_png(path: &Path, size: [u32; 2], rgba: &[u8]) -> Result<(), HeadlessError> {
    use image::ImageEncoder;
    use image::codecs::png::{CompressionType, FilterType, PngEncoder};
    let png_error = |reason| HeadlessError::Png {
        path: path.display().to_string(),
        reason,
    };
    let io_error = |e| png_error(image::ImageError::IoError(e));
    let file = crate::files::Replace::create(path).map_err(io_error)?;
    let mut writer = std::io::BufWriter::new(file);
    PngEncoder::new_with_quality(&mut writer, CompressionType::Best, FilterType::Adaptive)
        .write_image(rgba, size[0], size[1], image::ExtendedColorType::Rgba8)
        .map_err(png_error)?;
    let file = writer.into_inner().map_err(|e| io_error(e.into_error()))?;
    file.commit().map_err(io_error)
}
