//! `fk-speed`: the talk's FK timing, a 4×4 matrix per joint (16 floats) against a vector +
//! quaternion (7 floats), in microseconds per 20 frames, measured live on the loaded clip (a file
//! from `kaiten --bvh FILE` or a drop; the built-in dance otherwise), plus the SoA layout.
//!
//! * Run (R) times the three layouts on a background thread with
//!   [`crate::anim::fk_bench::bench_layouts`], the routine behind `kaiten bench fk`, on the same
//!   workload (the clip's first 20 frames, 1001 samples): median and quartiles per layout as a
//!   bar chart with error bars and a table, with the bytes one pose takes in each layout.
//! * The 3D view draws the current pose from all three layouts overlaid, one colour each, as
//!   dashes that take turns along every bone (drawing whole skeletons on top of each other would
//!   z-fight, since their depths differ in the last bits): because the layouts agree, each bone
//!   is one straight striped line; a layout that disagreed would break its stripes off.
//! * Crowd (C): N characters on the clip ([`Crowd`]), each at its own phase, posed every frame
//!   in the selected layout (L), optionally on a rayon pool (T), with the FK time per frame
//!   plotted live. `[` and `]` step N through 1, 10, …, 10,000, 20,000. The crowd is drawn as
//!   one [`LineBatch`]: every joint is sent to the GPU once, and the bones are index pairs
//!   uploaded only when N changes. Reading the positions out for it ("draw prep", the CPU side
//!   of drawing) is timed and plotted beside FK and gather.

use super::{Demo, DemoKey, Shared, egui_color};
use crate::anim::crowd::{Crowd, CrowdTiming};
use crate::anim::fk::{Layout, Workload};
use crate::anim::fk_bench::{DEFAULT_FRAMES, DEFAULT_SAMPLES, FkBenchReport, bench_layouts};
use crate::mocap::{Motion, procedural};
use crate::render::{DrawData, LineBatch};
use crate::ui::readouts::slug;
use crate::ui::worker::Worker;
use crate::ui::{Readout, Timeline};
use egui_plot::{Bar, BarChart, Line, Plot, PlotPoints};
use glam::Vec3;
use std::collections::VecDeque;
use std::sync::Arc;
use std::time::Instant;

crate::text::table! {
    /// The `fk-speed` demo's strings (crate::text).
    pub(crate) TEXT: Strings {
        key_run: "run the benchmark", "ベンチマークを実行";
        key_crowd: "crowd on / off", "群衆 オン / オフ";
        key_layout: "crowd layout", "群衆のデータ配置";
        key_threads: "crowd threads", "群衆のスレッド数";
        key_count: "fewer / more characters", "キャラクターを減らす / 増やす";
    }
}

/// Linear RGBA of each layout (Mat4, Vec3+Quat, SoA), in the 3D view and the charts.
pub use crate::ui::palette::LAYOUT_COLORS;

/// Dashes per bone of the overlaid skeleton; dash k is drawn from layout k mod 3.
pub const OVERLAY_DASHES: usize = 6;

/// Line width (pixels) of the overlaid skeleton.
const OVERLAY_WIDTH_PX: f32 = 7.0;

/// Name of the clip shown when no file is open.
const BUILT_IN_NAME: &str = "dance (built-in)";

/// Largest crowd the slider offers.
pub const MAX_CHARACTERS: usize = 20_000;

/// Crowd sizes the presenter keys `[` and `]` step through.
pub const CROWD_STEPS: [usize; 6] = [1, 10, 100, 1_000, 10_000, MAX_CHARACTERS];

/// Seconds of the timed steps of one crowd frame.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct CrowdFrameTiming {
    /// The crowd's own steps: gather and FK.
    pub pose: CrowdTiming,
    /// Reading every joint's world position out and standing each character on its grid cell:
    /// the CPU side of drawing the crowd.
    pub draw_prep_secs: f64,
}

/// Crowd frames kept for the live plot.
const HISTORY: usize = 300;

/// Frames the crowd readouts take their median over.
const READOUT_FRAMES: usize = 60;

/// The FK-speed demo.
pub struct FkSpeed {
    motion: Motion,
    name: String,
    /// Parent of each joint, then of each End Site (the overlay's points).
    parents: Vec<Option<usize>>,
    timeline: Timeline,
    /// The current pose from each layout: joints, then End Sites.
    overlay: [Vec<Vec3>; 3],
    /// Largest distance between the layouts' points in the current pose.
    layout_gap: f32,
    /// The last benchmark and the clip it ran on.
    report: Option<(FkBenchReport, String)>,
    /// The benchmark, run in the background.
    bench: Worker<FkBenchReport>,
    /// Why the last benchmark or thread pool could not start.
    problem: Option<String>,
    crowd_on: bool,
    /// Built on first use and whenever the clip changes.
    crowd: Option<Crowd>,
    characters: usize,
    layout: Layout,
    /// Threads asked for when threading is on.
    thread_count: usize,
    pool: Option<rayon::ThreadPool>,
    history: VecDeque<CrowdFrameTiming>,
    /// The crowd's bones as index pairs ([`Crowd::bone_pairs`]), rebuilt with the crowd.
    crowd_pairs: Arc<[u32]>,
    /// The posed crowd's joint positions, each character over its grid cell: the line batch's
    /// points. Shared with the frame's draw data, and refilled in place once that is dropped.
    crowd_points: Arc<Vec<Vec3>>,
    reframe: bool,
}

impl Default for FkSpeed {
    fn default() -> Self {
        Self::new()
    }
}

impl FkSpeed {
    /// On the built-in dance; files come in through [`Demo::open_motion`].
    pub fn new() -> Self {
        let mut demo = Self {
            motion: procedural::dance(),
            name: BUILT_IN_NAME.into(),
            parents: Vec::new(),
            timeline: Timeline::new(1.0),
            overlay: [Vec::new(), Vec::new(), Vec::new()],
            layout_gap: 0.0,
            report: None,
            bench: Worker::default(),
            problem: None,
            crowd_on: false,
            crowd: None,
            characters: 1_000,
            layout: Layout::Soa,
            thread_count: std::thread::available_parallelism().map_or(1, |n| n.get()),
            pool: None,
            history: VecDeque::new(),
            crowd_pairs: Arc::new([]),
            crowd_points: Arc::default(),
            reframe: false,
        };
        demo.refresh();
        demo
    }

    /// Switches to another clip.
    fn show(&mut self, motion: Motion, name: String) {
        self.motion = motion;
        self.name = name;
        self.refresh();
    }

    /// Recomputes what depends on the clip and restarts playback.
    fn refresh(&mut self) {
        let skeleton = &self.motion.skeleton;
        self.parents = skeleton.point_parents();
        self.timeline = Timeline::new(self.motion.clip.duration_secs());
        self.crowd = None;
        self.history.clear();
        self.reframe = true;
        self.update(0.0);
    }

    /// Starts the benchmark on a background thread (nothing if one is running): the same
    /// workload and routine as `kaiten bench fk` with its defaults.
    pub fn start_benchmark(&mut self) {
        if self.bench.busy() {
            return;
        }
        let work = Workload::new(&self.motion.skeleton, &self.motion.clip, 0, DEFAULT_FRAMES);
        self.bench.request("benchmark running", move |_| {
            bench_layouts(&work, DEFAULT_SAMPLES)
        });
    }

    /// True while a benchmark runs.
    pub fn benchmarking(&self) -> bool {
        self.bench.busy()
    }

    /// The last benchmark's report.
    pub fn report(&self) -> Option<&FkBenchReport> {
        self.report.as_ref().map(|(r, _)| r)
    }

    /// Turns crowd mode on or off with `characters` characters posed in `layout`.
    pub fn set_crowd(&mut self, on: bool, characters: usize, layout: Layout) {
        let characters = characters.clamp(1, MAX_CHARACTERS);
        // The camera follows the crowd's size, not its layout.
        self.reframe |= on != self.crowd_on || (on && characters != self.characters);
        self.crowd_on = on;
        self.characters = characters;
        self.layout = layout;
    }

    /// Runs the crowd on a rayon pool of `threads` threads, or on the UI thread with `None`.
    pub fn set_threads(&mut self, threads: Option<usize>) {
        self.pool = None;
        let Some(n) = threads else { return };
        self.thread_count = n.max(1);
        match rayon::ThreadPoolBuilder::new()
            .num_threads(self.thread_count)
            .thread_name(|i| format!("crowd-{i}"))
            .build()
        {
            Ok(pool) => self.pool = Some(pool),
            Err(e) => self.problem = Some(format!("cannot start {n} threads: {e}")),
        }
    }

    /// The crowd's timings, oldest first (the live plot).
    pub fn history(&self) -> impl Iterator<Item = &CrowdFrameTiming> {
        self.history.iter()
    }

    /// The crowd as posed by the last update, if crowd mode is on.
    pub fn crowd(&self) -> Option<&Crowd> {
        self.crowd.as_ref().filter(|_| self.crowd_on)
    }

    /// Clip frame under the playhead.
    fn frame(&self) -> usize {
        let clip = &self.motion.clip;
        let f = (self.timeline.time_secs / clip.frame_time_secs()).round();
        (f.max(0.0) as usize).min(clip.frame_count() - 1)
    }

    fn poll_benchmark(&mut self) {
        if let Some(report) = self.bench.poll() {
            self.report = Some((report, self.name.clone()));
        }
    }

    fn pose_crowd(&mut self) {
        let frame = self.frame();
        let crowd = self
            .crowd
            .get_or_insert_with(|| Crowd::new(&self.motion.skeleton, &self.motion.clip, 0));
        // A new crowd (new clip) starts with none, so this also runs after a clip change.
        if crowd.characters() != self.characters {
            crowd.set_characters(self.characters);
            self.crowd_pairs = crowd.bone_pairs().into();
            self.history.clear();
        }
        if crowd.layout() != self.layout {
            self.history.clear();
        }
        let pose = crowd.pose(frame, self.layout, self.pool.as_ref());
        let start = Instant::now();
        let points = Arc::make_mut(&mut self.crowd_points);
        crowd.positions(points);
        let cell = grid(crowd.characters(), crowd_spacing(&self.motion));
        for (c, character) in points.chunks_exact_mut(crowd.joints()).enumerate() {
            // In place: the character's root stays over its grid cell.
            let root = character[0];
            let shift = cell(c) - Vec3::new(root.x, 0.0, root.z);
            for p in character {
                *p += shift;
            }
        }
        let timing = CrowdFrameTiming {
            pose,
            draw_prep_secs: start.elapsed().as_secs_f64(),
        };
        if self.history.len() == HISTORY {
            self.history.pop_front();
        }
        self.history.push_back(timing);
    }

    /// Median over the last [`READOUT_FRAMES`] crowd frames of `pick`, in milliseconds.
    fn recent_ms(&self, pick: fn(&CrowdFrameTiming) -> f64) -> f64 {
        let mut v: Vec<f64> = self
            .history
            .iter()
            .rev()
            .take(READOUT_FRAMES)
            .map(|t| pick(t) * 1e3)
            .collect();
        if v.is_empty() {
            return 0.0;
        }
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    }

    /// Threads the crowd runs on.
    fn threads(&self) -> usize {
        self.pool.as_ref().map_or(1, |p| p.current_num_threads())
    }

    fn benchmark_chart(&self, ui: &mut egui::Ui) {
        let Some((report, _)) = &self.report else {
            ui.label("No figures yet: press Run (R).");
            return;
        };
        let bars: Vec<Bar> = report
            .layouts
            .iter()
            .enumerate()
            .map(|(i, l)| {
                Bar::new(i as f64, l.median_us)
                    .width(0.6)
                    .name(l.layout)
                    .fill(egui_color(LAYOUT_COLORS[i]))
            })
            .collect();
        let names: Vec<&'static str> = report.layouts.iter().map(|l| l.layout).collect();
        Plot::new("fk-speed bars")
            .height(ui.available_height().max(120.0))
            .allow_scroll(false)
            .allow_drag(false)
            .allow_zoom(false)
            .include_y(0.0)
            .y_axis_label(format!("µs per {} frames", report.frames))
            .x_axis_formatter(move |mark, _| {
                let i = mark.value.round();
                if (mark.value - i).abs() < 1e-6 && i >= 0.0 {
                    names
                        .get(i as usize)
                        .map_or(String::new(), |n| n.to_string())
                } else {
                    String::new()
                }
            })
            .show(ui, |plot| {
                plot.bar_chart(BarChart::new("median", bars));
                // Error bars: the interquartile range of the samples, with caps.
                for (i, l) in report.layouts.iter().enumerate() {
                    let x = i as f64;
                    for points in [
                        vec![[x, l.q1_us], [x, l.q3_us]],
                        vec![[x - 0.08, l.q1_us], [x + 0.08, l.q1_us]],
                        vec![[x - 0.08, l.q3_us], [x + 0.08, l.q3_us]],
                    ] {
                        plot.line(
                            Line::new("quartiles", PlotPoints::from(points))
                                .color(egui::Color32::WHITE)
                                .width(1.5),
                        );
                    }
                }
            });
    }

    fn benchmark_table(&self, ui: &mut egui::Ui) {
        let Some((report, clip)) = &self.report else {
            ui.label(format!(
                "Run times one FK pass over the first {DEFAULT_FRAMES} frames of the clip in \
                 each layout, {DEFAULT_SAMPLES} samples each, on a background thread: the same \
                 code as `kaiten bench fk FILE`."
            ));
            return;
        };
        if report.profile == "debug" {
            ui.colored_label(
                crate::ui::palette::ERROR_RED,
                "Debug build: these numbers mean nothing. Run kaiten built with --release.",
            );
        }
        ui.label(format!(
            "{clip}: {} joints × {} frames; median of {} samples × {} passes",
            report.joints, report.frames, report.samples, report.runs_per_sample
        ));
        ui.label(format!("CPU: {} · build: {}", report.cpu, report.profile));
        egui::Grid::new("fk-speed table")
            .striped(true)
            .num_columns(6)
            .show(ui, |ui| {
                for h in [
                    "layout",
                    "floats/joint",
                    "bytes/pose",
                    "µs/20 fr (q1–q3)",
                    "ns/joint-frame",
                    "vs Mat4",
                ] {
                    ui.strong(h);
                }
                ui.end_row();
                for (i, l) in report.layouts.iter().enumerate() {
                    ui.colored_label(egui_color(LAYOUT_COLORS[i]), l.layout);
                    ui.monospace(format!("{:>5}", l.floats_per_joint));
                    ui.monospace(format!("{:>6}", l.bytes_per_pose));
                    ui.monospace(format!(
                        "{:.2} ({:.2}–{:.2})",
                        l.median_us, l.q1_us, l.q3_us
                    ));
                    ui.monospace(format!("{:.2}", l.ns_per_joint_frame));
                    ui.monospace(format!("{:.2}×", l.speedup_vs_mat4));
                    ui.end_row();
                }
            });
    }

    fn crowd_plot(&self, ui: &mut egui::Ui) {
        if !self.crowd_on {
            ui.label("Crowd mode (C) poses N characters every frame and plots the FK time here.");
            return;
        }
        ui.label(format!(
            "{} × {} joints, {} · {} thread{} · FK {:.2} ms, gather {:.2} ms, draw prep {:.2} ms \
             (medians of the last {READOUT_FRAMES})",
            self.characters,
            self.motion.skeleton.joint_count(),
            self.layout.name(),
            self.threads(),
            if self.threads() == 1 { "" } else { "s" },
            self.recent_ms(|t| t.pose.fk_secs),
            self.recent_ms(|t| t.pose.gather_secs),
            self.recent_ms(|t| t.draw_prep_secs),
        ));
        if cfg!(debug_assertions) {
            ui.colored_label(
                crate::ui::palette::ERROR_RED,
                "Debug build: these times mean nothing.",
            );
        }
        let series = |pick: fn(&CrowdFrameTiming) -> f64| -> PlotPoints<'static> {
            self.history
                .iter()
                .enumerate()
                .map(|(i, t)| [i as f64, pick(t) * 1e3])
                .collect()
        };
        Plot::new("fk-speed crowd")
            .height(ui.available_height().max(100.0))
            .allow_scroll(false)
            .include_y(0.0)
            .include_x(0.0)
            .include_x(HISTORY as f64)
            .y_axis_label("ms per frame")
            .legend(egui_plot::Legend::default())
            .show(ui, |plot| {
                plot.line(
                    Line::new("FK", series(|t| t.pose.fk_secs))
                        .color(egui_color(LAYOUT_COLORS[layout_index(self.layout)]))
                        .width(1.5),
                );
                plot.line(
                    Line::new("gather", series(|t| t.pose.gather_secs))
                        .color(crate::ui::palette::SECONDARY_SERIES)
                        .width(1.0),
                );
                plot.line(
                    Line::new("draw prep", series(|t| t.draw_prep_secs))
                        .color(crate::ui::palette::TERTIARY_SERIES)
                        .width(1.0),
                );
            });
    }
}

/// Distance between neighbouring characters of the crowd.
fn crowd_spacing(motion: &Motion) -> f32 {
    motion.skeleton.body_height() * 0.6
}

/// Where each of `n` characters stands: a square grid centred on the origin, `spacing` apart.
fn grid(n: usize, spacing: f32) -> impl Fn(usize) -> Vec3 {
    let cols = (n as f32).sqrt().ceil().max(1.0) as usize;
    let rows = n.div_ceil(cols);
    move |c| {
        let x = (c % cols) as f32 - (cols - 1) as f32 * 0.5;
        let z = (c / cols) as f32 - (rows - 1) as f32 * 0.5;
        Vec3::new(x * spacing, 0.0, z * spacing)
    }
}

/// Position of `layout` in [`Layout::ALL`] (and in the colour and width tables).
fn layout_index(layout: Layout) -> usize {
    Layout::ALL.iter().position(|&l| l == layout).unwrap_or(0)
}

impl Demo for FkSpeed {
    fn update(&mut self, dt_secs: f32) {
        self.poll_benchmark();
        self.timeline.advance(dt_secs);
        let work = Workload::new(&self.motion.skeleton, &self.motion.clip, self.frame(), 1);
        self.overlay = work.positions();
        self.layout_gap = self.overlay[1]
            .iter()
            .zip(&self.overlay[0])
            .zip(&self.overlay[2])
            .map(|((v, m), s)| v.distance(*m).max(v.distance(*s)))
            .fold(0.0, f32::max);
        // The crowd pauses while the benchmark runs, so the two do not share the cores.
        if self.crowd_on && !self.bench.busy() {
            self.pose_crowd();
        }
    }

    fn ui(&mut self, ui: &mut egui::Ui, _shared: &Shared) {
        ui.heading("FK speed: 4×4 matrix vs vector + quaternion");
        ui.label(format!(
            "{}: {} joints, {} frames",
            self.name,
            self.motion.skeleton.joint_count(),
            self.motion.clip.frame_count()
        ));
        if ui.small_button("built-in dance").clicked() {
            self.show(procedural::dance(), BUILT_IN_NAME.into());
        }
        ui.label("Open another clip: drop a .bvh (or .amc with its .asf) on the window.");
        ui.separator();
        ui.horizontal(|ui| {
            let run = ui
                .add_enabled(!self.bench.busy(), egui::Button::new("Run benchmark"))
                .on_hover_text("R");
            if run.clicked() {
                self.start_benchmark();
            }
            self.bench.status_ui(ui);
        });
        if let Some(problem) = &self.problem {
            ui.colored_label(crate::ui::palette::ERROR_RED, problem);
        }
        ui.label("The pose from each layout, overlaid as alternating dashes:");
        for (i, layout) in Layout::ALL.iter().enumerate() {
            ui.colored_label(
                egui_color(LAYOUT_COLORS[i]),
                format!(
                    "{}: {} floats, {} bytes per joint",
                    layout.name(),
                    layout.floats_per_joint(),
                    layout.bytes_per_joint()
                ),
            );
        }
        ui.separator();
        let mut crowd_on = self.crowd_on;
        if ui
            .checkbox(&mut crowd_on, "Crowd (C)")
            .on_hover_text("N characters, each at its own phase, posed every frame")
            .changed()
        {
            self.set_crowd(crowd_on, self.characters, self.layout);
        }
        ui.add_enabled_ui(self.crowd_on, |ui| {
            let mut n = self.characters;
            if ui
                .add(
                    egui::Slider::new(&mut n, 1..=MAX_CHARACTERS)
                        .logarithmic(true)
                        .text("characters ([ ])"),
                )
                .changed()
            {
                self.set_crowd(true, n, self.layout);
            }
            ui.horizontal(|ui| {
                ui.label("layout (L):");
                for layout in Layout::ALL {
                    ui.radio_value(&mut self.layout, layout, layout.name());
                }
            });
            let mut threaded = self.pool.is_some();
            let max_threads = std::thread::available_parallelism().map_or(1, |n| n.get());
            ui.horizontal(|ui| {
                let toggled = ui.checkbox(&mut threaded, "threads (T)").changed();
                let mut n = self.thread_count;
                let resized = ui
                    .add_enabled(
                        threaded,
                        egui::Slider::new(&mut n, 1..=max_threads.max(2)).text("rayon"),
                    )
                    .changed();
                if toggled || resized {
                    self.set_threads(threaded.then_some(n));
                }
            });
            ui.label(format!("FK runs on {} thread(s)", self.threads()));
        });
    }

    fn bottom_ui(&mut self, ui: &mut egui::Ui, _shared: &Shared) {
        ui.columns(3, |cols| {
            self.benchmark_chart(&mut cols[0]);
            egui::ScrollArea::vertical()
                .id_salt("fk-speed table scroll")
                .show(&mut cols[1], |ui| self.benchmark_table(ui));
            self.crowd_plot(&mut cols[2]);
        });
    }

    fn scene(&self, draw: &mut DrawData, _shared: &Shared) {
        let height = self.motion.skeleton.body_height();
        if let Some(crowd) = self.crowd() {
            let side = (crowd.characters() as f32).sqrt().ceil();
            draw.grid_spacing = Some(crowd_spacing(&self.motion) * side.max(4.0) / 20.0 * 1.2);
            draw.line_batch = Some(LineBatch {
                points: self.crowd_points.clone(),
                pairs: self.crowd_pairs.clone(),
                color: LAYOUT_COLORS[layout_index(crowd.layout())],
            });
            return;
        }
        draw.grid_spacing = Some(height / 4.0);
        // In place, like the crowd: a clip that travels (CMU jumps) stays in view.
        let root = self.overlay[0].first().copied().unwrap_or(Vec3::ZERO);
        let shift = -Vec3::new(root.x, 0.0, root.z);
        for (j, parent) in self.parents.iter().enumerate() {
            let Some(p) = *parent else { continue };
            for k in 0..OVERLAY_DASHES {
                let layout = k % Layout::ALL.len();
                let (from, to) = (
                    self.overlay[layout][p] + shift,
                    self.overlay[layout][j] + shift,
                );
                let at = |t: usize| from.lerp(to, t as f32 / OVERLAY_DASHES as f32);
                draw.line(at(k), at(k + 1), LAYOUT_COLORS[layout], OVERLAY_WIDTH_PX);
            }
        }
    }

    fn readouts(&self) -> Vec<Readout> {
        let height = f64::from(self.motion.skeleton.body_height().max(1e-6));
        let mut out = vec![
            Readout::quantity("time", "time", f64::from(self.timeline.time_secs), "s"),
            Readout::quantity(
                "layouts-max-gap",
                "layouts' max gap",
                f64::from(self.layout_gap) / height * 1e6,
                "ppm of height",
            ),
        ];
        if let Some(report) = self.report() {
            for l in &report.layouts {
                out.push(Readout::timing(
                    format!("{}-us", slug(l.layout)),
                    format!("{} µs/{} fr", l.layout, report.frames),
                    l.median_us,
                    "µs",
                ));
            }
        }
        if self.crowd_on {
            let joint_frames = (self.characters * self.motion.skeleton.joint_count()) as f64;
            let fk_ms = self.recent_ms(|t| t.pose.fk_secs);
            out.push(Readout::timing("crowd-fk", "crowd FK", fk_ms, "ms"));
            out.push(Readout::timing(
                "crowd-gather",
                "crowd gather",
                self.recent_ms(|t| t.pose.gather_secs),
                "ms",
            ));
            out.push(Readout::timing(
                "crowd-draw-prep",
                "crowd draw prep",
                self.recent_ms(|t| t.draw_prep_secs),
                "ms",
            ));
            out.push(Readout::timing(
                "crowd-fk-per-joint",
                "crowd FK per joint",
                fk_ms * 1e6 / joint_frames,
                "ns",
            ));
            out.push(Readout::count("threads", "threads", self.threads()));
        }
        out
    }

    fn timeline(&mut self) -> Option<&mut Timeline> {
        Some(&mut self.timeline)
    }

    fn keys(&self) -> &'static [DemoKey] {
        const KEYS: &[DemoKey] = &[
            DemoKey::new(&[egui::Key::R], TEXT.key_run),
            DemoKey::new(&[egui::Key::C], TEXT.key_crowd),
            DemoKey::new(&[egui::Key::L], TEXT.key_layout),
            DemoKey::new(&[egui::Key::T], TEXT.key_threads),
            DemoKey::new(
                &[egui::Key::OpenBracket, egui::Key::CloseBracket],
                TEXT.key_count,
            ),
        ];
        KEYS
    }

    fn key(&mut self, key: egui::Key) -> bool {
        match key {
            egui::Key::R => self.start_benchmark(),
            egui::Key::C => self.set_crowd(!self.crowd_on, self.characters, self.layout),
            egui::Key::L => {
                let next = Layout::ALL[(layout_index(self.layout) + 1) % Layout::ALL.len()];
                self.set_crowd(self.crowd_on, self.characters, next);
            }
            egui::Key::T => {
                let threads = self.pool.is_none().then_some(self.thread_count);
                self.set_threads(threads);
            }
            egui::Key::OpenBracket | egui::Key::CloseBracket => {
                let n = self.characters;
                let step = if key == egui::Key::CloseBracket {
                    CROWD_STEPS.into_iter().find(|&s| s > n)
                } else {
                    CROWD_STEPS.into_iter().rev().find(|&s| s < n)
                };
                self.set_crowd(true, step.unwrap_or(n), self.layout);
            }
            _ => return false,
        }
        true
    }

    fn open_motion(&mut self, motion: &Motion, name: &str) -> bool {
        self.show(motion.clone(), name.to_string());
        true
    }

    fn take_reframe(&mut self) -> bool {
        std::mem::take(&mut self.reframe)
    }

    fn busy(&self) -> bool {
        self.benchmarking()
    }
}
