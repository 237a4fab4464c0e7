//! `fk-speed`: the talk's FK timing, a 4×4 matrix per joint (16 floats) against a vector +
//! quaternion (7 floats), in microseconds per 20 frames, measured live on the loaded clip (a file
//! from `kaiten --bvh FILE` or a drop; the built-in dance otherwise), plus the SoA layout.
//!
//! * Run (R) times the three layouts on a background thread with
//!   [`crate::anim::fk_bench::bench_layouts`], the routine behind `kaiten bench fk`, on the same
//!   workload (the clip's first 20 frames, 1001 samples): median and quartiles per layout as a
//!   bar chart with error bars and a table, with the bytes one pose takes in each layout, and
//!   a line naming the instruction set SoA ran in (the widest the CPU has, [`fk::Isa::best`])
//!   with its GFLOP/s as a share of one core's peak.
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

use super::demo::{Demo, DemoKey, Entry, Kind, Shared};
use super::script::{Act, Script, at};
use crate::anim::crowd::{Crowd, CrowdTiming};
use crate::anim::fk::{self, Layout, Workload};
use crate::anim::fk_bench::{DEFAULT_FRAMES, DEFAULT_SAMPLES, FkBenchReport, bench_layouts_each};
use crate::claims::ids;
use crate::mocap::procedural::Builtin;
use crate::mocap::{Motion, procedural};
use crate::readout::Readout;
use crate::readout::slug;
use crate::render::{DrawData, LineBatch};
use crate::ui::Timeline;
use crate::ui::axes::Readable;
use crate::ui::fcurves::ShowRecorded;
use crate::ui::fcurves::{caption, caption_keyed, plot_cell};
use crate::ui::palette::egui_color;
use crate::ui::placed;
use crate::ui::widgets::fitted_slider;
use crate::ui::worker::Worker;
use egui_plot::{Bar, BarChart, GridMark, Line, Plot, PlotPoints};
use glam::Vec3;
use std::collections::VecDeque;
use std::sync::Arc;
use std::time::Instant;

crate::text::table! {
    /// The `fk-speed` demo's strings (crate::text).
    pub(crate) TEXT: Strings {
        title: "FK speed: 16 vs 7 floats", "順運動学 (FK) の速度: float 16 個 対 7 個";
        claim: "For FK, vector + quaternion (7 floats) beats the 4×4 matrix (16 floats).",
            "FK ではベクトル + クォータニオン (float 7 個) が 4×4 行列 (float 16 個) より速い。";
        speaker_notes: "Press R to run the benchmark and point at the µs per 20 frames of each layout. Caveat: the figures are this machine's; the ratio is what carries over.",
            "R でベンチマークを実行し、各レイアウトの 20 フレームあたりの µs を示す。注意: 数値はこのマシンのもので、比が一般に通用する。";
        // Short: the key list does not wrap, and must fit the narrowest controls panel
        // (134 points, less a 40-point key column: six kanji).
        key_run: "benchmark", "計測を実行";
        key_crowd: "crowd on / off", "群衆モード";
        key_layout: "crowd layout", "データ配置";
        key_threads: "crowd threads", "スレッド";
        key_count: "crowd size", "群衆の人数";
        heading: "FK speed: 4×4 matrix vs vector + quaternion", "順運動学 (FK) の速度: 4×4 行列 対 ベクトル + クォータニオン";
        clip_info: "{name}: {joints} joints, {frames} frames", "{name}: 関節 {joints} 個、{frames} フレーム";
        built_in_name: "dance (built-in)", "ダンス (内蔵)";
        built_in_button: "built-in dance", "内蔵のダンス";
        open_hint: "Open another clip: drop a .bvh (or .amc with its .asf) on the window.",
            "別のクリップを開くには、.bvh (または .asf と組の .amc) をウィンドウにドロップします。";
        run: "Run benchmark", "ベンチマークを実行";
        running: "benchmark running", "ベンチマーク実行中";
        no_threads: "cannot start {n} threads: {error}", "{n} スレッドを開始できません: {error}";
        overlay: "The pose from each layout, overlaid as alternating dashes:", "各データ配置で求めた姿勢を、交互の破線で重ねて表示:";
        layout_size: "{layout}: {floats} floats, {bytes} bytes per joint", "{layout}: 関節あたり float {floats} 個、{bytes} バイト";
        crowd: "Crowd (C)", "群衆 (C)";
        crowd_hover: "N characters, each at its own phase, posed every frame", "N 体のキャラクターを、それぞれ別の位相で毎フレーム姿勢計算";
        characters: "characters ([ ])", "キャラクター数 ([ ])";
        layout_pick: "layout (L):", "データ配置 (L):";
        threads_check: "threads (T)", "スレッド (T)";
        rayon: "rayon threads", "スレッド";
        runs_on: "FK runs on {threads}", "FK の実行: {threads}";
        one_thread: "1 thread", "1 スレッド";
        n_threads: "{n} threads", "{n} スレッド";
        chart_title: "µs per {frames} frames (median, q1–q3)", "{frames} フレームあたりの µs (中央値、q1–q3)";
        no_figures: "No figures yet: press Run (R).", "まだ計測値がありません: 実行 (R) を押してください。";
        median: "median", "中央値";
        quartiles: "quartiles", "四分位";
        table_intro: "Run times one FK pass over the first {frames} frames of the clip in each layout, {samples} samples each, on a background thread: the same code as `kaiten bench fk FILE`.",
            "実行すると、クリップの最初の {frames} フレームに対する FK 1 回分を各データ配置で {samples} サンプルずつ、バックグラウンドのスレッドで計測します (`kaiten bench fk FILE` と同じコード)。";
        debug_numbers: "Debug build: these numbers mean nothing. Run kaiten built with --release.",
            "デバッグビルド: この数値に意味はありません。--release でビルドした kaiten で実行してください。";
        report_info: "{clip}: {joints} joints × {frames} frames; median of {samples} samples × {runs} passes",
            "{clip}: 関節 {joints} 個 × {frames} フレーム、{samples} サンプル × {runs} 回の中央値";
        report_machine: "CPU: {cpu} · build: {profile}", "CPU: {cpu} · ビルド: {profile}";
        report_isa: "SoA in {isa}, {lanes} lanes (the widest this CPU runs, chosen at run time): {gflops} GFLOP/s, {share} of one core's peak ({peak} GFLOP/s at {mhz} MHz)",
            "SoA の命令セット: {isa}、{lanes} レーン (この CPU で最も広いものを実行時に選択): {gflops} GFLOP/s、1 コアのピーク性能 ({mhz} MHz で {peak} GFLOP/s) の {share}";
        report_isa_no_clock: "SoA in {isa}, {lanes} lanes (the widest this CPU runs, chosen at run time): {gflops} GFLOP/s (the clock is unknown here: no share of the peak)",
            "SoA の命令セット: {isa}、{lanes} レーン (この CPU で最も広いものを実行時に選択): {gflops} GFLOP/s (クロックが不明なため、ピーク性能に対する割合はなし)";
        col_layout: "layout", "データ配置";
        col_floats: "floats/joint", "float/関節";
        col_bytes: "bytes/pose", "バイト/姿勢";
        col_us: "µs/{frames} fr (q1–q3)", "µs/{frames} フレーム (q1–q3)";
        col_ns: "ns/joint-frame", "ns/(関節·フレーム)";
        col_vs: "vs Mat4", "Mat4 比";
        crowd_off: "Crowd mode (C) poses N characters every frame and plots the FK time here.",
            "群衆モード (C) では N 体のキャラクターの姿勢を毎フレーム計算し、FK の時間をここにプロットします。";
        crowd_info: "{n} × {joints} joints, {layout} · {threads} · FK {fk} ms, gather {gather} ms, draw prep {prep} ms (medians of the last {frames})",
            "{n} 体 × 関節 {joints} 個、{layout} · {threads} · FK {fk} ms、収集 {gather} ms、描画準備 {prep} ms (直近 {frames} フレームの中央値)";
        debug_times: "Debug build: these times mean nothing.", "デバッグビルド: この時間に意味はありません。";
        crowd_title: "crowd: ms per frame", "群衆: 1 フレームあたりの ms";
        series_fk: "FK", "FK";
        series_gather: "gather", "収集";
        series_draw_prep: "draw prep", "描画準備";
        time: "time", "時刻";
        max_gap: "layouts' max gap", "データ配置間の最大のずれ";
        ppm_of_height: "ppm of height", "ppm (身長比)";
        layout_us: "{layout} µs/{frames} fr", "{layout} µs/{frames} フレーム";
        pose_floats: "{layout} floats per pose", "{layout}: 姿勢あたりの float";
        crowd_fk: "crowd FK", "群衆 FK";
        crowd_gather: "crowd gather", "群衆 収集";
        crowd_draw_prep: "crowd draw prep", "群衆 描画準備";
        crowd_fk_per_joint: "crowd FK per joint", "群衆 FK (関節あたり)";
        threads: "threads", "スレッド数";
        soa_isa: "SoA instruction set", "SoA の命令セット";
        soa_share_of_peak: "SoA share of one core's peak", "SoA: 1 コアのピーク性能に対する割合";
    }
}

/// The fk-speed demo in the talk's registry.
pub const ENTRY: Entry = Entry {
    id: "fk-speed",
    title: TEXT.title,
    kind: Kind::Demo { claim: TEXT.claim },
    notes: TEXT.speaker_notes,
    minutes: 3.0,
    claims: &[ids::FK_POSE_BYTES, ids::FK_SPEED],
    clip: Builtin::Dance,
    keys: KEYS,
    script: SCRIPT,
    build: || Box::new(FkSpeed::new()),
    strings: || TEXT.entries(),
};
/// The performance: R runs the layouts' benchmark, then C shows the crowd.
const SCRIPT: Script = Script {
    secs: 16.0,
    steps: &[
        at(1.0, Act::Key(egui::Key::R)),
        at(8.0, Act::Key(egui::Key::C)),
    ],
};

/// The keys this demo takes.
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

/// Linear RGBA of each layout (Mat4, Vec3+Quat, SoA), in the 3D view and the charts.
pub use crate::ui::palette::LAYOUT_COLORS;

/// Dashes per bone of the overlaid skeleton; dash k is drawn from layout k mod 3.
pub const OVERLAY_DASHES: usize = 6;

/// Line width (pixels) of the overlaid skeleton.
const OVERLAY_WIDTH_PX: f32 = 7.0;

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

/// The layouts whose benchmark figures are headlines: all three of [`Layout::ALL`], the
/// talk's Mat4 and Vec3+Quat and kaiten's SoA, since the claim holds only laid out SoA.
const HEADLINE_LAYOUTS: usize = 3;

/// Crowd frames kept for the live plot.
const HISTORY: usize = 300;

/// Frames the crowd readouts take their median over.
const READOUT_FRAMES: usize = 60;

/// The FK-speed demo.
pub struct FkSpeed {
    motion: Motion,
    /// The clip's file name; `None` for the built-in dance.
    name: Option<String>,
    /// Parent of each joint, then of each End Site (the overlay's points).
    parents: Vec<Option<usize>>,
    timeline: Timeline,
    /// The current pose from each layout: joints, then End Sites.
    overlay: [Vec<Vec3>; 3],
    /// Largest distance between the layouts' points in the current pose.
    layout_gap: f32,
    /// The last benchmark and the clip it ran on (`None`: the built-in dance).
    report: Option<(FkBenchReport, Option<String>)>,
    /// The benchmark, run in the background.
    bench: Worker<FkBenchReport>,
    /// Why the thread pool could not start: the threads asked for and the error.
    problem: Option<(usize, String)>,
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
    /// [`Demo::extent`] of the single character: the clip over every frame, in place.
    clip_extent: Option<(Vec3, f32)>,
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
            name: None,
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
            clip_extent: None,
        };
        demo.refresh();
        demo
    }

    /// Switches to another clip.
    fn show(&mut self, motion: Motion, name: Option<String>) {
        self.motion = motion;
        self.name = name;
        self.refresh();
    }

    /// Recomputes what depends on the clip and restarts playback.
    fn refresh(&mut self) {
        let skeleton = &self.motion.skeleton;
        self.parents = skeleton.point_parents();
        self.clip_extent = fk::clip_box(skeleton, &self.motion.clip, true)
            .map(|b| super::scene::sphere_around(b, 0.0));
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
        self.bench.request(TEXT.running.get(), move |progress| {
            progress.set_total(DEFAULT_SAMPLES);
            bench_layouts_each(&work, DEFAULT_SAMPLES, &mut || progress.step())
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
            Err(e) => self.problem = Some((n, e.to_string())),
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

    /// "1 thread", "4 threads".
    fn threads_text(&self) -> String {
        match self.threads() {
            1 => TEXT.one_thread.get().to_string(),
            n => TEXT.n_threads.fill(&[("n", &n)]),
        }
    }

    fn benchmark_chart(&self, ui: &mut egui::Ui) {
        let Some((report, _)) = &self.report else {
            crate::ui::wrap::rich(ui, TEXT.no_figures.get());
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
        placed::scope(ui, "plot: fk-speed bars", |ui| {
            let cell = plot_cell(ui, 1, 1);
            let chart_title = TEXT.chart_title.fill(&[("frames", &report.frames)]);
            let extra = caption(ui, &chart_title);
            Plot::new("fk-speed bars")
                .width(cell.x)
                .height(crate::ui::fcurves::plot_height(ui, cell.y - extra))
                .allow_scroll(false)
                .allow_drag(false)
                .allow_zoom(false)
                .include_y(0.0)
                // The unit only: a longer axis title runs past a short plot (the caption says
                // the rest).
                .readable_y(ui, "µs")
                .include_x(-0.5)
                .include_x(report.layouts.len() as f64 - 0.5)
                // One mark per bar, so that every layout is named under its bar.
                .x_grid_spacer(|input| {
                    let (lo, hi) = input.bounds;
                    (lo.ceil() as i64..=hi.floor() as i64)
                        .map(|i| GridMark {
                            value: i as f64,
                            step_size: 1.0,
                        })
                        .collect()
                })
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
                .show_as(ui, "fk-speed bars", &chart_title, |plot| {
                    plot.bar_chart(BarChart::new(TEXT.median.get(), bars));
                    // Error bars: the interquartile range of the samples, with caps.
                    for (i, l) in report.layouts.iter().enumerate() {
                        let x = i as f64;
                        for points in [
                            vec![[x, l.q1_us], [x, l.q3_us]],
                            vec![[x - 0.08, l.q1_us], [x + 0.08, l.q1_us]],
                            vec![[x - 0.08, l.q3_us], [x + 0.08, l.q3_us]],
                        ] {
                            plot.line(
                                Line::new(TEXT.quartiles.get(), PlotPoints::from(points))
                                    .color(egui::Color32::WHITE)
                                    .width(1.5),
                            );
                        }
                    }
                });
        });
    }

    fn benchmark_table(&self, ui: &mut egui::Ui) {
        let Some((report, clip)) = &self.report else {
            crate::ui::wrap::rich(
                ui,
                TEXT.table_intro
                    .fill(&[("frames", &DEFAULT_FRAMES), ("samples", &DEFAULT_SAMPLES)]),
            );
            return;
        };
        if report.profile == "debug" {
            crate::ui::wrap::colored(ui, crate::ui::palette::ERROR_RED, TEXT.debug_numbers.get());
        }
        crate::ui::wrap::rich(
            ui,
            TEXT.report_info.fill(&[
                ("clip", &clip_name(clip.as_deref())),
                ("joints", &report.joints),
                ("frames", &report.frames),
                ("samples", &report.samples),
                ("runs", &report.runs_per_sample),
            ]),
        );
        crate::ui::wrap::rich(
            ui,
            TEXT.report_machine
                .fill(&[("cpu", &report.cpu), ("profile", &report.profile)]),
        );
        crate::ui::wrap::rich(ui, soa_isa_line(report));
        // Wider than its column at a large UI scale: it scrolls sideways on its own.
        egui::ScrollArea::horizontal()
            .id_salt("fk-speed table sideways")
            .show(ui, |ui| {
                placed::scrolled(ui, [true, false], |ui| {
                    placed::scope(ui, "table: fk-speed layouts", |ui| {
                        egui::Grid::new("fk-speed table")
                            .striped(true)
                            .num_columns(6)
                            .show(ui, |ui| {
                                for h in [
                                    TEXT.col_layout.get().to_string(),
                                    TEXT.col_floats.get().to_string(),
                                    TEXT.col_bytes.get().to_string(),
                                    TEXT.col_us.fill(&[("frames", &report.frames)]),
                                    TEXT.col_ns.get().to_string(),
                                    TEXT.col_vs.get().to_string(),
                                ] {
                                    crate::ui::wrap::strong(ui, h);
                                }
                                ui.end_row();
                                for (i, l) in report.layouts.iter().enumerate() {
                                    crate::ui::wrap::colored(
                                        ui,
                                        egui_color(LAYOUT_COLORS[i]),
                                        l.layout,
                                    );
                                    ui.monospace(format!("{:>5}", l.floats_per_joint));
                                    ui.monospace(format!("{:>6}", l.bytes_per_pose));
                                    ui.monospace(format!(
                                        "{} ({}–{})",
                                        crate::readout::format_number(l.median_us),
                                        crate::readout::format_number(l.q1_us),
                                        crate::readout::format_number(l.q3_us)
                                    ));
                                    ui.monospace(crate::readout::format_number(
                                        l.ns_per_joint_frame,
                                    ));
                                    ui.monospace(format!(
                                        "{}×",
                                        crate::readout::format_number(l.speedup_vs_mat4)
                                    ));
                                    ui.end_row();
                                }
                            });
                    });
                });
            });
    }

    fn crowd_plot(&self, ui: &mut egui::Ui) {
        if !self.crowd_on {
            crate::ui::wrap::rich(ui, TEXT.crowd_off.get());
            return;
        }
        crate::ui::wrap::rich(
            ui,
            TEXT.crowd_info.fill(&[
                ("n", &self.characters),
                ("joints", &self.motion.skeleton.joint_count()),
                ("layout", &self.layout.name()),
                ("threads", &self.threads_text()),
                (
                    "fk",
                    &crate::readout::format_number(self.recent_ms(|t| t.pose.fk_secs)),
                ),
                (
                    "gather",
                    &crate::readout::format_number(self.recent_ms(|t| t.pose.gather_secs)),
                ),
                (
                    "prep",
                    &crate::readout::format_number(self.recent_ms(|t| t.draw_prep_secs)),
                ),
                ("frames", &READOUT_FRAMES),
            ]),
        );
        if cfg!(debug_assertions) {
            crate::ui::wrap::colored(ui, crate::ui::palette::ERROR_RED, TEXT.debug_times.get());
        }
        let series = |pick: fn(&CrowdFrameTiming) -> f64| -> PlotPoints<'static> {
            self.history
                .iter()
                .enumerate()
                .map(|(i, t)| [i as f64, pick(t) * 1e3])
                .collect()
        };
        placed::scope(ui, "plot: fk-speed crowd", |ui| {
            let cell = plot_cell(ui, 1, 1);
            let keys = [
                (
                    TEXT.series_fk.get(),
                    egui_color(LAYOUT_COLORS[layout_index(self.layout)]),
                ),
                (
                    TEXT.series_gather.get(),
                    crate::ui::palette::SECONDARY_SERIES,
                ),
                (
                    TEXT.series_draw_prep.get(),
                    crate::ui::palette::TERTIARY_SERIES,
                ),
            ];
            let extra = caption_keyed(ui, TEXT.crowd_title.get(), &keys);
            Plot::new("fk-speed crowd")
                .width(cell.x)
                .height(crate::ui::fcurves::plot_height(ui, cell.y - extra))
                .allow_scroll(false)
                .include_y(0.0)
                .include_x(0.0)
                .include_x(HISTORY as f64)
                .readable_axes(ui, "", "ms")
                .show_as(ui, "fk-speed crowd", TEXT.crowd_title.get(), |plot| {
                    plot.line(
                        Line::new(TEXT.series_fk.get(), series(|t| t.pose.fk_secs))
                            .color(egui_color(LAYOUT_COLORS[layout_index(self.layout)]))
                            .width(1.5),
                    );
                    plot.line(
                        Line::new(TEXT.series_gather.get(), series(|t| t.pose.gather_secs))
                            .color(crate::ui::palette::SECONDARY_SERIES)
                            .width(1.0),
                    );
                    plot.line(
                        Line::new(TEXT.series_draw_prep.get(), series(|t| t.draw_prep_secs))
                            .color(crate::ui::palette::TERTIARY_SERIES)
                            .width(1.0),
                    );
                });
        });
    }
}

/// The clip's name as shown: the file's, or the built-in dance's in the current language.
fn clip_name(name: Option<&str>) -> String {
    name.map_or_else(|| TEXT.built_in_name.get().to_string(), str::to_string)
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

/// The line under the table naming the SoA path's instruction set and its share of the peak.
fn soa_isa_line(report: &FkBenchReport) -> String {
    let Some(soa) = report.layouts.last() else {
        return String::new();
    };
    let gflops = crate::readout::format_number(soa.gflops);
    let (isa, lanes) = (report.soa_isa, soa.lanes);
    match (soa.share_of_peak, report.soa_peak_gflops, report.clock_mhz) {
        (Some(share), Some(peak), Some(mhz)) => TEXT.report_isa.fill(&[
            ("isa", &isa),
            ("lanes", &lanes),
            ("gflops", &gflops),
            (
                "share",
                &format!(
                    "{} %",
                    crate::readout::format_number((share * 100.0).round())
                ),
            ),
            ("peak", &crate::readout::format_number(peak)),
            ("mhz", &crate::readout::format_number(mhz.round())),
        ]),
        _ => {
            TEXT.report_isa_no_clock
                .fill(&[("isa", &isa), ("lanes", &lanes), ("gflops", &gflops)])
        }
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
        crate::ui::wrap::heading(ui, TEXT.heading.get());
        crate::ui::wrap::rich(
            ui,
            TEXT.clip_info.fill(&[
                ("name", &clip_name(self.name.as_deref())),
                ("joints", &self.motion.skeleton.joint_count()),
                ("frames", &self.motion.clip.frame_count()),
            ]),
        );
        if ui.small_button(TEXT.built_in_button.get()).clicked() {
            self.show(procedural::dance(), None);
        }
        crate::ui::wrap::rich(ui, TEXT.open_hint.get());
        ui.separator();
        ui.horizontal_wrapped(|ui| {
            let run = ui
                .add_enabled(!self.bench.busy(), egui::Button::new(TEXT.run.get()))
                .on_hover_text("R");
            if run.clicked() {
                self.start_benchmark();
            }
            self.bench.status_ui(ui);
        });
        if let Some((n, error)) = &self.problem {
            crate::ui::wrap::colored(
                ui,
                crate::ui::palette::ERROR_RED,
                TEXT.no_threads.fill(&[("n", n), ("error", error)]),
            );
        }
        crate::ui::wrap::rich(ui, TEXT.overlay.get());
        for (i, layout) in Layout::ALL.iter().enumerate() {
            crate::ui::wrap::colored(
                ui,
                egui_color(LAYOUT_COLORS[i]),
                TEXT.layout_size.fill(&[
                    ("layout", &layout.name()),
                    ("floats", &layout.floats_per_joint()),
                    ("bytes", &layout.bytes_per_joint()),
                ]),
            );
        }
        ui.separator();
        let mut crowd_on = self.crowd_on;
        if ui
            .checkbox(&mut crowd_on, TEXT.crowd.get())
            .on_hover_text(TEXT.crowd_hover.get())
            .changed()
        {
            self.set_crowd(crowd_on, self.characters, self.layout);
        }
        ui.add_enabled_ui(self.crowd_on, |ui| {
            let mut n = self.characters;
            let slider = egui::Slider::new(&mut n, 1..=MAX_CHARACTERS)
                .custom_formatter(crate::ui::widgets::typeset)
                .logarithmic(true);
            if fitted_slider(ui, slider, TEXT.characters.get(), "20000").changed() {
                self.set_crowd(true, n, self.layout);
            }
            ui.horizontal_wrapped(|ui| {
                crate::ui::wrap::rich(ui, TEXT.layout_pick.get());
                for layout in Layout::ALL {
                    ui.radio_value(&mut self.layout, layout, layout.name());
                }
            });
            let mut threaded = self.pool.is_some();
            let max_threads = std::thread::available_parallelism().map_or(1, |n| n.get());
            let toggled = ui
                .checkbox(&mut threaded, TEXT.threads_check.get())
                .changed();
            let mut n = self.thread_count;
            let slider = egui::Slider::new(&mut n, 1..=max_threads.max(2))
                .custom_formatter(crate::ui::widgets::typeset);
            let resized = ui
                .add_enabled_ui(threaded, |ui| {
                    fitted_slider(ui, slider, TEXT.rayon.get(), "000")
                })
                .inner
                .changed();
            if toggled || resized {
                self.set_threads(threaded.then_some(n));
            }
            crate::ui::wrap::rich(ui, TEXT.runs_on.fill(&[("threads", &self.threads_text())]));
        });
    }

    fn bottom_ui(&mut self, ui: &mut egui::Ui, _shared: &Shared) {
        ui.columns(3, |cols| {
            // Each column scrolls on its own where its text and plot do not fit.
            // Left-aligned: a column's justified layout would space the letters of its text out.
            let scrolled = |ui: &mut egui::Ui, salt: &str, add: &dyn Fn(&mut egui::Ui)| {
                egui::ScrollArea::vertical().id_salt(salt).show(ui, |ui| {
                    placed::scrolled(ui, [false, true], |ui| {
                        ui.with_layout(egui::Layout::top_down(egui::Align::Min), add)
                    })
                });
            };
            scrolled(&mut cols[0], "fk-speed chart scroll", &|ui| {
                self.benchmark_chart(ui)
            });
            scrolled(&mut cols[1], "fk-speed table scroll", &|ui| {
                self.benchmark_table(ui)
            });
            scrolled(&mut cols[2], "fk-speed crowd scroll", &|ui| {
                self.crowd_plot(ui)
            });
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
        // Headlines first, each in its layout's colour: until the benchmark is in, the floats
        // one pose takes as Vec3+Quat (Mat4's beside it), needing no timing; then the µs per
        // 20 frames of each layout, Mat4, Vec3+Quat and SoA (the claim's condition), and the
        // live crowd FK time while fewer than three headlines are up.
        let joints = self.motion.skeleton.joint_count();
        let floats = |layout: Layout| {
            Readout::count(
                format!("{}-floats-per-pose", slug(layout.name())),
                TEXT.pose_floats.fill(&[("layout", &layout.name())]),
                layout.floats_per_joint() * joints,
            )
        };
        let report = self.report();
        let vq_floats = floats(Layout::VecQuat);
        let (mut headlines, mut rest) = match report {
            None => (vec![vq_floats.headline(LAYOUT_COLORS[1])], Vec::new()),
            Some(_) => (Vec::new(), vec![vq_floats]),
        };
        rest.extend([
            floats(Layout::Mat4),
            Readout::quantity(
                "time",
                TEXT.time.get(),
                f64::from(self.timeline.time_secs),
                "s",
            ),
            Readout::quantity(
                "layouts-max-gap",
                TEXT.max_gap.get(),
                f64::from(self.layout_gap) / height * 1e6,
                TEXT.ppm_of_height.get(),
            ),
        ]);
        if let Some(report) = report {
            rest.push(Readout::text("soa-isa", TEXT.soa_isa.get(), report.soa_isa));
            if let Some(share) = report.layouts.last().and_then(|l| l.share_of_peak) {
                rest.push(Readout::timing(
                    "soa-share-of-peak",
                    TEXT.soa_share_of_peak.get(),
                    share * 100.0,
                    "%",
                ));
            }
            for (i, l) in report.layouts.iter().enumerate() {
                let r = Readout::timing(
                    format!("{}-us", slug(l.layout)),
                    TEXT.layout_us
                        .fill(&[("layout", &l.layout), ("frames", &report.frames)]),
                    l.median_us,
                    "µs",
                );
                if i < HEADLINE_LAYOUTS {
                    headlines.push(r.headline(LAYOUT_COLORS[i]));
                } else {
                    rest.push(r);
                }
            }
        }
        if self.crowd_on {
            let joint_frames = (self.characters * self.motion.skeleton.joint_count()) as f64;
            let fk_ms = self.recent_ms(|t| t.pose.fk_secs);
            let crowd_fk = Readout::timing("crowd-fk", TEXT.crowd_fk.get(), fk_ms, "ms");
            if headlines.len() < 3 {
                headlines.push(crowd_fk.headline(LAYOUT_COLORS[layout_index(self.layout)]));
            } else {
                rest.insert(0, crowd_fk);
            }
            rest.push(Readout::timing(
                "crowd-gather",
                TEXT.crowd_gather.get(),
                self.recent_ms(|t| t.pose.gather_secs),
                "ms",
            ));
            rest.push(Readout::timing(
                "crowd-draw-prep",
                TEXT.crowd_draw_prep.get(),
                self.recent_ms(|t| t.draw_prep_secs),
                "ms",
            ));
            rest.push(Readout::timing(
                "crowd-fk-per-joint",
                TEXT.crowd_fk_per_joint.get(),
                fk_ms * 1e6 / joint_frames,
                "ns",
            ));
            rest.push(Readout::count(
                "threads",
                TEXT.threads.get(),
                self.threads(),
            ));
        }
        headlines.extend(rest);
        headlines
    }

    fn timeline(&mut self) -> Option<&mut Timeline> {
        Some(&mut self.timeline)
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
        self.show(motion.clone(), Some(name.to_string()));
        true
    }

    fn take_reframe(&mut self) -> bool {
        std::mem::take(&mut self.reframe)
    }

    /// The single character's clip in place; the crowd is framed on its bounds.
    fn extent(&self) -> Option<(Vec3, f32)> {
        self.clip_extent.filter(|_| !self.crowd_on)
    }

    fn cancel(&mut self) {
        self.bench.cancel();
    }

    fn stopping(&self) -> bool {
        self.bench.stopping()
    }

    fn busy(&self) -> bool {
        self.benchmarking()
    }
}
