//! The viewer's state, a few parts with one job each ([`Viewer`]), and the one frame function
//! the window and `kaiten shot` call ([`Viewer::frame`]).

use super::files::Files;
use super::text::TEXT;
use crate::demos::{Demo, REGISTRY, Shared};
use crate::mesh;
use crate::painter::UiRenderer;
use crate::render::{DrawData, Figure, Gpu, Label, Msaa, OrbitCamera, Renderers};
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
    /// With [`Viewer::set_profile_passes`]: milliseconds of the 3D pass and of the egui pass
    /// (with the texture uploads before it), each submitted alone and waited for.
    pub pass_ms: Option<[f64; 2]>,
}

/// Frame statistics for the status line, refreshed twice a second.
#[derive(Default)]
pub(super) struct Stats {
    pub(super) fps: f64,
    pub(super) cpu_ms: f64,
    pub(super) frames: u32,
    pub(super) wall_secs: f64,
    pub(super) cpu_secs: f64,
}

impl Stats {
    /// Adds one frame of `dt_secs` wall time and `cpu_secs` CPU time; every half second the
    /// shown figures become the averages over that half second.
    pub(super) fn add(&mut self, dt_secs: f64, cpu_secs: f64) {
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

/// The whole viewer, a few parts with one job each.
pub struct Viewer {
    /// The GPU and egui plumbing: the egui context, its painter, the 3D renderers.
    pub(super) gfx: Gfx,
    /// The talk's demos, built when first shown.
    pub(super) demos: Demos,
    /// The shell state every demo may read.
    pub(super) shared: Shared,
    /// Where the talk is and its clocks: the entry on show, title cards, blackout, overview.
    pub(super) talk: Pacing,
    /// How everything is drawn: language, stage mode, UI scale.
    pub(super) look: Look,
    /// The 3D views: one camera per entry, the view's rectangle and mouse, the overview's
    /// thumbnails.
    pub(super) views: Views,
    /// What is drawn over the panels and the view: the help, the error banner, the toast.
    pub(super) overlay: Overlay,
    /// Files: the settings (recent files, last folder), the dialog, what was opened.
    pub(super) files: Files,
    /// What the last frame laid out (readouts' visibility, placed rectangles) and its speed.
    pub(super) report: Report,
    /// What the keys asked of the host since the last frame (F11, S), from this window or the
    /// presenter's; the next frame hands it over.
    pub(super) keys_out: FrameOutput,
    /// The talk's claims being measured in the background ([`Shared::claims`] has the result).
    pub(super) measuring: Measuring,
}

/// The claims check the title cards, the notes and the conclusion read, run in the background:
/// first without the timing (every verdict but the timed ones at once), then with it (the FK
/// timing: "measuring…" on the card until then). A deterministic viewer measures once, untimed,
/// on its first frame.
#[derive(Default)]
pub(super) struct Measuring {
    worker: crate::ui::worker::Worker<crate::claims::measured::Measured>,
    /// The untimed check was asked for.
    started: bool,
    /// The timed check was asked for.
    timed: bool,
}

/// The GPU and egui plumbing of a [`Viewer`].
pub(super) struct Gfx {
    pub(super) ctx: egui::Context,
    pub(super) painter: UiRenderer,
    pub(super) renderers: Renderers,
    /// The adapter and MSAA, for the status line.
    pub(super) adapter: String,
    /// Each frame submits its 3D pass alone and waits for it, then the egui pass
    /// ([`FrameOutput::pass_ms`]): `kaiten shot --timing --passes`.
    pub(super) profile_passes: bool,
    /// Whether the last frame was in stage mode (to restore the UI scale when it ends).
    pub(super) was_stage: bool,
}

/// Where the talk is, and its clocks.
pub(super) struct Pacing {
    /// The entry on show (registry index).
    pub(super) current: usize,
    /// The entry shown in the last frame (a change starts its title card).
    pub(super) shown: Option<usize>,
    /// Whether entering a demo shows its title card (the window and recordings; not the
    /// snapshot shots, which show the demo itself).
    pub(super) title_cards: bool,
    /// The title card on show.
    pub(super) card: Option<Card>,
    /// Blackout (key .): the screen is black until the key comes again.
    pub(super) blackout: bool,
    /// The overview of every screen (Esc).
    pub(super) overview: bool,
    /// The overview's highlighted cell (registry index): the arrows move it, Enter opens it;
    /// the screen behind stays as it is until then.
    pub(super) highlight: usize,
    /// Seconds of the talk since it left the title screen (`None` before): the presenter's
    /// elapsed time and pacing, on the demo clock.
    pub(super) talk_secs: Option<f64>,
    /// Seconds on the current entry.
    pub(super) screen_secs: f64,
    /// The current entry's script being played (F5, `kaiten record`): the entry and the player.
    pub(super) autoplay: Option<(usize, crate::demos::script::Player)>,
}

/// The 3D views: cameras, the view's rectangle and mouse, the overview's thumbnails.
pub(super) struct Views {
    /// One camera per entry.
    pub(super) cameras: Vec<OrbitCamera>,
    /// Per entry: frame the camera on its content at the next frame (first show, F, new file).
    pub(super) needs_framing: Vec<bool>,
    /// Per entry: where its [`crate::demos::Demo::follow`] point was at the last frame.
    pub(super) followed: Vec<Option<Vec3>>,
    /// Where the 3D view was laid out (points).
    pub(super) view_rect: egui::Rect,
    /// Per entry: the view's aspect and the camera when it was last framed.
    pub(super) framed: Vec<Option<(f32, OrbitCamera)>>,
    /// A drag on the view belongs to the demo (it picked something), not the camera.
    pub(super) drag_captured: bool,
    /// The last frame's bounds of what it drew.
    pub(super) bounds: Option<(Vec3, f32)>,
    /// The labels of the last frame's scene, painted over the 3D view (`view`).
    pub(super) labels: Vec<Label>,
    /// The overview's thumbnails: per entry, its 3D view rendered small, as an egui texture.
    pub(super) thumbnails: Vec<Option<(crate::render::SceneTarget, egui::TextureId)>>,
    /// The entry whose thumbnail the next overview frame renders (one per frame, in turn).
    pub(super) next_thumbnail: usize,
}

/// What is drawn over the panels and the 3D view.
#[derive(Default)]
pub(super) struct Overlay {
    /// The panels are hidden (H): the 3D view fills the window.
    pub(super) panels_hidden: bool,
    /// The F1 help is on show.
    pub(super) help: bool,
    /// The status line (frame rate, adapter) is on show in stage mode too (F12); out of stage
    /// mode it always is.
    pub(super) status_on_stage: bool,
    /// A file that failed to open: the banner over the 3D view, in the language on show.
    pub(super) error: Option<crate::text::Message>,
    /// A message shown for a few seconds over the 3D view (where S saved), and its time left.
    pub(super) toast: Option<(String, f32)>,
}

/// What the last frame laid out, and how fast frames go.
#[derive(Default)]
pub(super) struct Report {
    /// The readouts shown in the last frame, where, and whether fully visible.
    pub(super) visibility: Vec<crate::ui::readouts::Shown>,
    /// Where the last frame laid out its panels, plots, tables and headlines.
    pub(super) placed: Vec<Placed>,
    /// The status line's figures.
    pub(super) stats: Stats,
    /// Record the texts and plots of each frame ([`Viewer::set_record_layout`]).
    pub(super) record_layout: bool,
    /// The last frame's texts as laid out, when recorded.
    pub(super) texts: Vec<crate::ui::placed::LaidText>,
    /// The last frame's plots, when recorded.
    pub(super) plots: Vec<crate::ui::placed::PlacedPlot>,
    /// The screen box (points) of what the 3D view drew in the last frame.
    pub(super) subject: Option<egui::Rect>,
    /// The screen box (points) of each skeleton it drew, in drawing order.
    pub(super) figures: Vec<egui::Rect>,
}

/// The talk's demos, each built the first time it is needed: building every one at start-up
/// costs tens of milliseconds (blend-space alone about 25 ms) for demos not shown for minutes,
/// so a demo costs its build when it is first shown.
pub(super) struct Demos(Vec<std::cell::OnceCell<Box<dyn Demo>>>);

impl Demos {
    pub(super) fn new() -> Self {
        Self(
            REGISTRY
                .iter()
                .map(|_| std::cell::OnceCell::new())
                .collect(),
        )
    }

    pub(super) fn len(&self) -> usize {
        self.0.len()
    }

    /// Demo `i` if it has been built.
    pub(super) fn built(&self, i: usize) -> Option<&dyn Demo> {
        self.0[i].get().map(|d| d.as_ref())
    }

    /// Every demo built so far.
    pub(super) fn built_mut(&mut self) -> impl Iterator<Item = &mut Box<dyn Demo>> {
        self.0.iter_mut().filter_map(std::cell::OnceCell::get_mut)
    }

    /// Puts `demo` in place of entry `i` (a reset).
    pub(super) fn replace(&mut self, i: usize, demo: Box<dyn Demo>) {
        self.0[i] = std::cell::OnceCell::from(demo);
    }

    /// Every demo, building those not built yet (a file opened goes to all of them).
    pub(super) fn iter_mut(&mut self) -> impl Iterator<Item = &mut Box<dyn Demo>> {
        for i in 0..self.len() {
            let _ = &self[i];
        }
        self.built_mut()
    }
}

impl std::ops::Index<usize> for Demos {
    type Output = Box<dyn Demo>;

    fn index(&self, i: usize) -> &Box<dyn Demo> {
        self.0[i].get_or_init(REGISTRY[i].build)
    }
}

impl std::ops::IndexMut<usize> for Demos {
    fn index_mut(&mut self, i: usize) -> &mut Box<dyn Demo> {
        let _ = &self[i];
        self.0[i].get_mut().expect("built by the line above")
    }
}

/// Size in pixels of an overview thumbnail.
pub(super) const THUMBNAIL_PX: [u32; 2] = [320, 180];

/// A demo's title card: its entry and the seconds it stays up unless a key dismisses it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Card {
    pub(super) entry: usize,
    pub(super) secs_left: f32,
}

/// How long a title card stays up, in seconds of the demo clock.
pub const CARD_SECS: f32 = 4.0;
/// How long a toast (where S saved) stays up, in seconds.
pub(super) const TOAST_SECS: f32 = 6.0;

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

/// Points of the small text style (notes under a panel, a plot's place in its series):
/// egui's 9 off stage; on stage 11, 17.6 px at 1920×1080, which the back of a hall still
/// reads (9 was 14.4 px).
const SMALL_PT: f32 = 9.0;
const STAGE_SMALL_PT: f32 = 11.0;

/// The UI scale of stage mode for a window of `w`×`h` points at scale 1: 1.6 at 1920×1080
/// (body text 13 pt → 20.8 px, headlines 20 pt → 32 px), in proportion to the window's
/// smaller side ratio, never below 1.
pub fn stage_zoom(w: f32, h: f32) -> f32 {
    (1.6 * (w / 1920.0).min(h / 1080.0)).max(1.0)
}

/// The panels' colour (`visuals.panel_fill`): the window's target is cleared to it, and the
/// panels' frames are [`unfilled`].
pub(super) fn panel_colour(ctx: &egui::Context) -> egui::Color32 {
    ctx.global_style().visuals.panel_fill
}

/// `frame` (a panel's) without its fill: the target under it is cleared to [`panel_colour`]
/// instead. A clear costs a software rasteriser next to nothing, where egui's fills were a
/// blended pass over most of the window: about 4 ms a frame at 1280x720 on lavapipe, 9 ms at
/// 1920x1080 (docs/frame-time.md).
pub(super) fn unfilled(frame: egui::Frame) -> egui::Frame {
    frame.fill(egui::Color32::TRANSPARENT)
}

/// Runs `add` in `ui` (an [`unfilled`] panel's) as if inside a frame of the panels' colour,
/// which it is on screen: egui's scroll areas fade their edges into the colour of the frames
/// around them, and an unfilled frame has none.
pub(super) fn as_if_filled<R>(ui: &mut egui::Ui, add: impl FnOnce(&mut egui::Ui) -> R) -> R {
    let frame = egui::Frame::NONE.fill(panel_colour(ui.ctx()));
    let info = egui::UiStackInfo::default().with_frame(frame);
    ui.scope_builder(egui::UiBuilder::new().ui_stack_info(info), add)
        .inner
}

impl Viewer {
    /// A viewer drawing into targets of `target_format`, on the first demo, its 3D view
    /// multisampled as `msaa` asks.
    pub fn new(gpu: &Gpu, target_format: wgpu::TextureFormat, msaa: Msaa) -> Self {
        let ctx = egui::Context::default();
        ctx.set_visuals(egui::Visuals::dark());
        crate::ui::fonts::install(&ctx);
        let painter = UiRenderer::new(&gpu.device, target_format);
        let renderers = Renderers::new(gpu, &mesh::MeshData::bunny(), msaa, target_format);
        let adapter = format!("{} · MSAA {}×", gpu.label(), renderers.sample_count());
        Self {
            gfx: Gfx {
                ctx,
                painter,
                renderers,
                adapter,
                profile_passes: false,
                was_stage: false,
            },
            demos: Demos::new(),
            shared: Shared {
                talk: REGISTRY,
                ..Shared::default()
            },
            talk: Pacing {
                current: 0,
                shown: None,
                title_cards: true,
                card: None,
                blackout: false,
                overview: false,
                highlight: 0,
                talk_secs: None,
                screen_secs: 0.0,
                autoplay: None,
            },
            look: Look::default(),
            views: Views {
                cameras: vec![OrbitCamera::default(); REGISTRY.len()],
                needs_framing: vec![true; REGISTRY.len()],
                followed: vec![None; REGISTRY.len()],
                view_rect: egui::Rect::NOTHING,
                framed: vec![None; REGISTRY.len()],
                drag_captured: false,
                bounds: None,
                labels: Vec::new(),
                thumbnails: (0..REGISTRY.len()).map(|_| None).collect(),
                next_thumbnail: 0,
            },
            overlay: Overlay::default(),
            files: Files::default(),
            report: Report::default(),
            keys_out: FrameOutput::default(),
            measuring: Measuring::default(),
        }
    }

    /// Times the 3D and egui passes of every frame apart ([`FrameOutput::pass_ms`]); each is
    /// waited for, so frames get slower: for finding where the time goes, not for the fps.
    pub fn set_profile_passes(&mut self, on: bool) {
        self.gfx.profile_passes = on;
    }

    /// Registry index of the entry on show.
    pub fn current_index(&self) -> usize {
        self.talk.current
    }

    /// True in the snapshot tests' mode ([`Viewer::set_deterministic`]).
    pub fn deterministic(&self) -> bool {
        self.shared.deterministic
    }

    /// Seconds since the talk left its title screen (`None` while it has not).
    pub fn talk_secs(&self) -> Option<f64> {
        self.talk.talk_secs
    }

    /// Seconds on the current entry.
    pub fn screen_secs(&self) -> f64 {
        self.talk.screen_secs
    }

    /// Whether entering a demo shows its title card (on by default; `kaiten shot` and the
    /// snapshot tests turn it off to show the demo itself).
    pub fn set_title_cards(&mut self, on: bool) {
        self.talk.title_cards = on;
        if !on {
            self.talk.card = None;
        }
    }

    /// The claim of the title card on show, if one is.
    pub fn title_card(&self) -> Option<crate::text::Tr> {
        self.talk.card.and_then(|c| REGISTRY[c.entry].claim())
    }

    /// True while the screen is blacked out (key .).
    pub fn blacked_out(&self) -> bool {
        self.talk.blackout
    }

    /// True while the overview of every screen is on show (Esc).
    pub fn overview_open(&self) -> bool {
        self.talk.overview
    }

    /// The overview's highlighted screen (registry index), which Enter opens.
    pub fn overview_highlight(&self) -> usize {
        self.talk.highlight
    }

    /// Shows `message` over the 3D view for a few seconds (e.g. where S saved the window).
    pub fn notify(&mut self, message: String) {
        self.overlay.toast = Some((message, TOAST_SECS));
    }

    /// The message on show, if any ([`Viewer::notify`]).
    pub fn toast(&self) -> Option<&str> {
        self.overlay.toast.as_ref().map(|(m, _)| m.as_str())
    }

    /// Puts the current entry back in its opening state (key Backspace): built anew, its
    /// camera framed again, the last mesh and motion opened offered to it again.
    pub fn reset_current(&mut self) {
        let i = self.talk.current;
        let mut demo = (REGISTRY[i].build)();
        if let Some(mesh) = &self.files.opened.mesh {
            demo.open_mesh(mesh);
        }
        if let Some((motion, name)) = &self.files.opened.motion {
            demo.open_motion(motion, name);
        }
        self.demos.replace(i, demo);
        self.views.cameras[i] = OrbitCamera::default();
        self.views.needs_framing[i] = true;
    }

    /// Language, stage mode and UI scale as they are now (F2, F3 and Ctrl+= change them).
    pub fn look(&self) -> Look {
        self.look
    }

    /// Draws from the next frame on in `look` (the UI scale clamped to 0.5..=4).
    pub fn set_look(&mut self, look: Look) {
        self.look.lang = look.lang;
        self.look.stage = look.stage;
        self.look.ui_scale = look.ui_scale.clamp(0.5, 4.0);
        if !self.look.stage {
            self.gfx.ctx.set_zoom_factor(self.look.ui_scale);
        }
    }

    /// Per readout shown in the last frame, its id and whether it was fully visible (inside
    /// the window, not scrolled away or covered).
    pub fn readout_visibility(&self) -> &[crate::ui::readouts::Shown] {
        &self.report.visibility
    }

    /// Records, from the next frame on, each frame's texts and plots ([`Viewer::texts`],
    /// [`Viewer::plots`]; `kaiten shot --layout`). Off by default: it walks every shape.
    pub fn set_record_layout(&mut self, on: bool) {
        self.report.record_layout = on;
    }

    /// The last frame's texts as egui laid them out (with [`Viewer::set_record_layout`]).
    pub fn texts(&self) -> &[crate::ui::placed::LaidText] {
        &self.report.texts
    }

    /// The last frame's plots (with [`Viewer::set_record_layout`]).
    pub fn plots(&self) -> &[crate::ui::placed::PlacedPlot] {
        &self.report.plots
    }

    /// The screen box (points) of what the 3D view drew in the last frame rendered (the
    /// skeleton or mesh it frames); `None` when it drew nothing.
    pub fn subject_rect(&self) -> Option<egui::Rect> {
        self.report.subject
    }

    /// The screen box (points) of each skeleton the 3D view drew in the last frame rendered.
    pub fn figure_rects(&self) -> &[egui::Rect] {
        &self.report.figures
    }

    /// Whether the last frame showed the status line.
    pub fn status_line_shown(&self) -> bool {
        self.report.placed.iter().any(|p| p.what == "panel: status")
    }

    /// Where the last frame laid out its panels, plots, tables and headline readouts
    /// ([`placed::problems`] finds overlaps in them).
    pub fn placed(&self) -> &[Placed] {
        &self.report.placed
    }

    /// Stage mode's UI scale for this frame, or the user's scale when it ends.
    pub(super) fn apply_scale(&mut self, raw: &egui::RawInput, size_px: [u32; 2]) {
        let zoom = self.gfx.ctx.zoom_factor();
        self.gfx
            .ctx
            .options_mut(|o| o.zoom_with_keyboard = !self.look.stage);
        if self.look.stage {
            if !self.gfx.was_stage {
                self.look.ui_scale = zoom;
            }
            let native = raw.viewport().native_pixels_per_point.unwrap_or(1.0);
            let z = stage_zoom(size_px[0] as f32 / native, size_px[1] as f32 / native);
            if (z - zoom).abs() > 1e-4 {
                self.gfx.ctx.set_zoom_factor(z);
            }
        } else if self.gfx.was_stage {
            self.gfx.ctx.set_zoom_factor(self.look.ui_scale);
        } else {
            self.look.ui_scale = zoom;
        }
        self.gfx.was_stage = self.look.stage;
        let small = if self.look.stage {
            STAGE_SMALL_PT
        } else {
            SMALL_PT
        };
        let style = self.gfx.ctx.global_style();
        if style
            .text_styles
            .get(&egui::TextStyle::Small)
            .map(|f| f.size)
            != Some(small)
        {
            self.gfx.ctx.all_styles_mut(|s| {
                s.text_styles
                    .insert(egui::TextStyle::Small, egui::FontId::proportional(small));
            });
        }
    }

    /// Switches to demo `id`; an unknown id is an error listing the known ones.
    pub fn select(&mut self, id: &str) -> Result<(), String> {
        let index = REGISTRY
            .index_of(id)
            .ok_or_else(|| format!("unknown demo {id:?}; demos: {}", REGISTRY.ids()))?;
        self.talk.current = index;
        Ok(())
    }

    /// The egui context (the window's egui-winit state feeds it).
    pub fn egui_ctx(&self) -> &egui::Context {
        &self.gfx.ctx
    }

    /// Id of the demo on show.
    pub fn current_id(&self) -> &'static str {
        REGISTRY[self.talk.current].id
    }

    /// True while the current demo waits for background work ([`Demo::busy`]), while the
    /// claims its title card or screen shows are still being measured, or while the talk's
    /// claims are measured in the background at all (it takes a core for about a second after
    /// start-up: frames timed then are not the frames of the talk).
    pub fn busy(&self) -> bool {
        let entry = &REGISTRY[self.talk.current];
        let shows_claims = !entry.claims.is_empty();
        self.demos[self.talk.current].busy()
            || (shows_claims && self.shared.claims.is_empty())
            || self.measuring.worker.busy()
    }

    /// True while the current demo's cancelled work has not ended yet ([`Demo::stopping`]).
    pub fn stopping(&self) -> bool {
        self.demos[self.talk.current].stopping()
    }

    /// Starts the claims check on first use and takes its result when it is in: the untimed
    /// rows, then (unless deterministic) the timed ones.
    pub(super) fn measure_claims(&mut self) {
        let deterministic = self.shared.deterministic;
        let m = &mut self.measuring;
        if !m.started {
            m.started = true;
            if deterministic {
                // Shots and recordings draw the same cards every time: measured here, at once,
                // untimed.
                self.shared.claims =
                    std::sync::Arc::new(crate::demos::talk::measure(REGISTRY, false));
                return;
            }
            m.worker.request("claims", move |_| {
                crate::demos::talk::measure(REGISTRY, false).timing_pending()
            });
        }
        if let Some(done) = m.worker.poll() {
            let pending = done.timing() == crate::claims::measured::Timing::Pending;
            self.shared.claims = std::sync::Arc::new(done);
            if pending && !m.timed {
                m.timed = true;
                m.worker
                    .request("claims", |_| crate::demos::talk::measure(REGISTRY, true));
            }
        }
    }

    /// The talk's claims as measured so far (the title cards', the notes' and the
    /// conclusion's verdicts).
    pub fn claims(&self) -> &crate::claims::measured::Measured {
        &self.shared.claims
    }

    /// Cancels the background work of every demo built ([`Demo::cancel`]: what each shows
    /// stays).
    pub(super) fn cancel_background_work(&mut self) {
        for demo in self.demos.built_mut() {
            demo.cancel();
        }
    }

    /// Shows the claims `other` has measured, and measures none of its own (the presenter's
    /// picture of the next screen: no second measurement in the background).
    pub(super) fn use_claims(&mut self, other: &Viewer) {
        self.shared.claims = other.shared.claims.clone();
        self.measuring.started = true;
        self.measuring.timed = true;
    }

    /// Hides wall-clock figures ([`Shared::deterministic`]): the snapshot tests' mode.
    pub fn set_deterministic(&mut self, on: bool) {
        self.shared.deterministic = on;
    }

    /// The 3D view's multisample count (1 or 4; the status line shows it).
    pub fn msaa_samples(&self) -> u32 {
        self.gfx.renderers.sample_count()
    }

    /// Where the 3D view was laid out in the last frame (points).
    pub fn view_rect(&self) -> egui::Rect {
        self.views.view_rect
    }

    /// The current demo's camera.
    pub fn camera(&self) -> OrbitCamera {
        self.views.cameras[self.talk.current]
    }

    /// The current demo's readouts.
    pub fn readouts(&self) -> Vec<crate::readout::Readout> {
        self.demos[self.talk.current].readouts()
    }

    /// Steps the current demo's simulation and the clocks of the title card and the talk (no
    /// UI, no GPU): `kaiten shot --time`, `kaiten record`.
    pub fn step(&mut self, dt_secs: f32) {
        self.measure_claims();
        self.pace_cards(dt_secs);
        self.run_script(dt_secs);
        self.demos[self.talk.current].update(dt_secs);
    }

    /// The banner shown in the window, if any (a file that failed to open), in the language
    /// on show.
    pub fn error(&self) -> Option<String> {
        let message = self.overlay.error.clone()?;
        Some(
            TEXT.could_not_open
                .msg()
                .with_msg("message", message)
                .of(self.look.lang),
        )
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
        let ctx = self.gfx.ctx.clone();
        self.open_chosen(gpu);
        if self.talk.overview {
            self.render_thumbnail(gpu);
        }

        let mut draw = DrawData::default();
        self.demos[self.talk.current].scene(&mut draw, &self.shared);
        self.views.bounds = draw.bounds();
        self.views.labels = std::mem::take(&mut draw.labels);
        if self.demos[self.talk.current].take_reframe() {
            self.views.needs_framing[self.talk.current] = true;
        }
        let camera = self.camera_for_frame();
        self.report.subject = subject_rect(&draw, &camera, self.views.view_rect);
        self.report.figures = figure_rects(&draw, &camera, self.views.view_rect);

        let ppp = full.pixels_per_point;
        let mut encoder = gpu
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("frame"),
            });
        // The view's pixels, within the target.
        let px = |v: f32, max: u32| ((v * ppp).round().max(0.0) as u32).min(max);
        let (x, y) = (
            px(self.views.view_rect.min.x, size_px[0]),
            px(self.views.view_rect.min.y, size_px[1]),
        );
        let view_px = [
            px(self.views.view_rect.max.x, size_px[0]).saturating_sub(x),
            px(self.views.view_rect.max.y, size_px[1]).saturating_sub(y),
        ];
        let hidden = self.demos[self.talk.current].view_hidden() || self.talk.blackout;
        let drawn = view_px[0] > 0 && view_px[1] > 0 && !hidden;
        let surround = panel_colour(&ctx);
        if drawn {
            let view = [x, y, view_px[0], view_px[1]];
            self.gfx.renderers.render_direct(
                gpu,
                &mut encoder,
                target,
                size_px,
                view,
                surround.to_array(),
                &camera,
                &draw,
            );
        }
        // Profiling: the 3D pass alone on the GPU, waited for, its wait kept out of the CPU time.
        let mut waited = std::time::Duration::ZERO;
        let mut pass_ms = None;
        if self.gfx.profile_passes {
            let scene = std::mem::replace(
                &mut encoder,
                gpu.device
                    .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                        label: Some("frame: egui"),
                    }),
            );
            let wait = Instant::now();
            gpu.queue.submit([scene.finish()]);
            let _ = gpu.device.poll(wgpu::PollType::wait_indefinitely());
            waited = wait.elapsed();
            pass_ms = Some([waited.as_secs_f64() * 1e3, 0.0]);
        }

        // egui draws over the 3D view drawn straight into the target (and the panels' colour
        // around it), or clears the target to the panels' colour.
        let clear = (!drawn).then_some(surround);
        let buffer = self
            .gfx
            .painter
            .paint(gpu, &ctx, &mut full, encoder, target, size_px, clear);
        let cpu_secs = (start.elapsed() - waited).as_secs_f64();
        let egui_wait = Instant::now();
        gpu.queue.submit([buffer]);
        if let Some([_, egui_ms]) = &mut pass_ms {
            let _ = gpu.device.poll(wgpu::PollType::wait_indefinitely());
            *egui_ms = egui_wait.elapsed().as_secs_f64() * 1e3;
        }

        self.report.stats.add(f64::from(dt_secs), cpu_secs);
        let close = full.viewport_output.values().any(|v| {
            v.commands
                .iter()
                .any(|c| matches!(c, egui::ViewportCommand::Close))
        });
        FrameOutput {
            platform: full.platform_output,
            close,
            cpu_secs,
            pass_ms,
            ..std::mem::take(&mut self.keys_out)
        }
    }

    /// A frame's layout and nothing drawn: keys, the demo's update and egui's layout (what
    /// [`Viewer::placed`] and [`Viewer::readout_visibility`] report), for the layout tests at
    /// any window size. The textures egui made (new glyphs) are uploaded, so later frames have
    /// them.
    pub fn lay_out_only(&mut self, gpu: &Gpu, input: FrameInput) {
        let mut full = self.lay_out(input);
        self.gfx.painter.set_textures(gpu, &mut full.textures_delta);
        self.gfx.painter.free_textures(&mut full.textures_delta);
        // Nothing is presented: what the keys asked of the host (F11, S) is dropped.
        self.keys_out = FrameOutput::default();
    }

    /// The first half of a frame: keys, the demo's update and egui's layout.
    pub(super) fn lay_out(&mut self, input: FrameInput) -> egui::FullOutput {
        self.take_over_on_input(&input.raw.events);
        self.handle_keys(&input.raw.events);
        crate::text::set_lang(self.look.lang);
        self.apply_scale(&input.raw, input.size_px);
        // A stall (window dragged, machine busy) must not make the demos jump far ahead.
        let dt = input.dt_secs.clamp(0.0, 0.25);
        self.measure_claims();
        self.pace_cards(dt);
        self.run_script(dt);
        self.demos[self.talk.current].update(dt);
        let ctx = self.gfx.ctx.clone();
        let full = ctx.run_ui(input.raw, |ui| {
            // A pass egui discards and reruns must not leave its records behind.
            placed::take(ui.ctx());
            placed::take_plots(ui.ctx());
            self.ui(ui);
        });
        self.report.placed = placed::take(&ctx);
        let plots = placed::take_plots(&ctx);
        if self.report.record_layout {
            self.report.plots = plots;
            self.report.texts = placed::texts(&full.shapes);
        }
        full
    }

    /// Starts the title card of an entry just entered, and runs the clocks of the card, the
    /// toast and the presenter's pacing on the demo clock (`dt`), so a recording shows them for
    /// the same frames anywhere.
    pub(super) fn pace_cards(&mut self, dt: f32) {
        if let Some(t) = &mut self.talk.talk_secs {
            *t += f64::from(dt);
        } else if self.talk.current != 0 {
            self.talk.talk_secs = Some(0.0);
        }
        self.talk.screen_secs += f64::from(dt);
        if self.talk.shown != Some(self.talk.current) {
            self.talk.shown = Some(self.talk.current);
            self.talk.screen_secs = 0.0;
            self.talk.card = (self.talk.title_cards
                && REGISTRY[self.talk.current].claim().is_some())
            .then_some(Card {
                entry: self.talk.current,
                secs_left: CARD_SECS,
            });
        } else if let Some(card) = &mut self.talk.card {
            card.secs_left -= dt;
            if card.secs_left <= 0.0 {
                self.talk.card = None;
            }
        }
        if let Some((_, left)) = &mut self.overlay.toast {
            *left -= dt;
            if *left <= 0.0 {
                self.overlay.toast = None;
            }
        }
    }

    /// Renders the next entry's 3D view into its overview thumbnail, and submits it at once:
    /// the renderers' buffers are rewritten for the main view next (one thumbnail a frame, so
    /// the overview stays live at the cost of one small extra scene).
    pub(super) fn render_thumbnail(&mut self, gpu: &Gpu) {
        let i = self.views.next_thumbnail % self.demos.len();
        self.views.next_thumbnail = i + 1;
        let mut draw = DrawData::default();
        self.demos[i].scene(&mut draw, &self.shared);
        let mut camera = self.views.cameras[i];
        let sphere = self.demos[i].extent().or(draw
            .bounds()
            .map(|(centre, radius)| (centre, radius * BOUNDS_SHARE)));
        if self.views.needs_framing[i]
            && let Some((centre, radius)) = sphere
        {
            let [w, h] = THUMBNAIL_PX;
            camera.frame(centre, radius, self.demos[i].across(), w as f32 / h as f32);
        }
        let target = match self.views.thumbnails[i].take() {
            Some(thumbnail) => thumbnail,
            None => {
                let target = self.gfx.renderers.new_target(gpu, THUMBNAIL_PX);
                let id = self.gfx.painter.register_view(&gpu.device, target.view());
                (target, id)
            }
        };
        let mut encoder = gpu
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("thumbnail"),
            });
        self.gfx
            .renderers
            .render_into(gpu, &mut encoder, &target.0, &camera, &draw);
        gpu.queue.submit([encoder.finish()]);
        self.views.thumbnails[i] = Some(target);
    }

    /// The overview thumbnail of entry `i`, once rendered; none while its 3D view is hidden
    /// (the quiz before its reveal: the overview must not give the answer away).
    pub(super) fn thumbnail(&self, i: usize) -> Option<egui::TextureId> {
        if self.demos.built(i).is_none_or(|d| d.view_hidden()) {
            return None;
        }
        self.views.thumbnails[i].as_ref().map(|(_, id)| *id)
    }

    /// The current demo's camera, framed on its content when asked (first show, F, new file):
    /// on the demo's [`Demo::extent`] where it has one, else on this frame's bounds.
    pub(super) fn camera_for_frame(&mut self) -> OrbitCamera {
        let rect = self.views.view_rect;
        let aspect = if rect.width() > 0.0 && rect.height() > 0.0 {
            rect.aspect_ratio()
        } else {
            16.0 / 9.0
        };
        let sphere = self.demos[self.talk.current].extent().or(self
            .views
            .bounds
            .map(|(centre, radius)| (centre, radius * BOUNDS_SHARE)));
        let follow = self.demos[self.talk.current].follow();
        let across = self.demos[self.talk.current].across();
        let camera = &mut self.views.cameras[self.talk.current];
        let followed = &mut self.views.followed[self.talk.current];
        let framed = &mut self.views.framed[self.talk.current];
        // A view that changed shape under a camera nobody has moved since it was framed is
        // framed again: egui settles the panels over its first passes (framed on a 0.9:1 view
        // that became 1.6:1, a line-up came out small), and a window goes full screen.
        let reshaped = framed.is_some_and(|(was, framed)| {
            (was - aspect).abs() > 0.01 * aspect
                && (framed.distance, framed.yaw, framed.pitch)
                    == (camera.distance, camera.yaw, camera.pitch)
        });
        if (std::mem::take(&mut self.views.needs_framing[self.talk.current]) || reshaped)
            && let Some((centre, radius)) = sphere
        {
            camera.frame(centre, radius, across, aspect);
            *framed = Some((aspect, *camera));
        } else if let (Some(now), Some(before)) = (follow, *followed) {
            camera.target += now - before;
        }
        *followed = follow;
        *camera
    }
}

/// The share of [`DrawData::bounds`]' radius that framing fits into the view: those bounds
/// count each mesh as the sphere of its largest axis (a bone as a sphere of its length), far
/// beyond what is drawn, so fitting all of them left the subject small.
pub(super) const BOUNDS_SHARE: f32 = 0.8 / crate::render::camera::FRAME_MARGIN;

/// The screen box (points) of what `draw` holds, seen by `camera` in the view at `rect`: every
/// line end, crowd point, skinned mesh's outline vertex and mesh box corner projected; `None`
/// when nothing is in front of it.
fn subject_rect(draw: &DrawData, camera: &OrbitCamera, rect: egui::Rect) -> Option<egui::Rect> {
    let points = draw
        .meshes
        .iter()
        .flat_map(mesh_corners)
        .chain(
            draw.skinned
                .iter()
                .flat_map(crate::render::SkinnedDraw::outline),
        )
        .chain(draw.lines.iter().flat_map(|l| [l.a, l.b]))
        .chain(
            draw.line_batch
                .iter()
                .flat_map(|b| b.points.iter().copied()),
        );
    screen_box(points, camera, rect)
}

/// The screen box (points) of each figure in `draw` ([`DrawData::figures`]): a skeleton's the
/// cubes around its joints' spheres (its bones lie between them), a skinned body's its outline.
fn figure_rects(draw: &DrawData, camera: &OrbitCamera, rect: egui::Rect) -> Vec<egui::Rect> {
    let points = |f: &Figure| -> Vec<glam::Vec3> {
        match f {
            Figure::Skeleton(r) => draw
                .meshes
                .get(r.clone())
                .unwrap_or_default()
                .iter()
                .filter(|m| m.mesh == crate::render::MeshKind::Joint)
                .flat_map(mesh_corners)
                .collect(),
            Figure::Skinned(k) => draw
                .skinned
                .get(*k)
                .map_or(Vec::new(), |d| d.outline().collect()),
        }
    };
    draw.figures
        .iter()
        .filter_map(|f| screen_box(points(f).into_iter(), camera, rect))
        .collect()
}

/// The corners of the cube around a mesh instance's largest axis.
fn mesh_corners(m: &crate::render::MeshInstance) -> [glam::Vec3; 8] {
    let (c, r) = m.bounding_sphere();
    std::array::from_fn(|k| {
        c + glam::Vec3::new(
            if k & 1 == 0 { -r } else { r },
            if k & 2 == 0 { -r } else { r },
            if k & 4 == 0 { -r } else { r },
        )
    })
}

/// The screen box (points) of `points` seen by `camera` in the view at `rect`; `None` when
/// none is in front of it.
fn screen_box(
    points: impl Iterator<Item = glam::Vec3>,
    camera: &OrbitCamera,
    rect: egui::Rect,
) -> Option<egui::Rect> {
    let clip = camera.clip_from_world(rect.width() / rect.height().max(1.0));
    let mut out = egui::Rect::NOTHING;
    for p in points {
        let c = clip * p.extend(1.0);
        if c.w > 1e-6 {
            let ndc = c.truncate() / c.w;
            out.extend_with(egui::pos2(
                rect.min.x + (ndc.x + 1.0) * 0.5 * rect.width(),
                rect.min.y + (1.0 - ndc.y) * 0.5 * rect.height(),
            ));
        }
    }
    out.is_positive().then_some(out)
}
