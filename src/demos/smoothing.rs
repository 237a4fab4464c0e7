//! `smoothing`: the talk's motion smoothing filter, Euler vs expmap vs original. Noise (σ in
//! degrees, seeded) is added to every joint rotation of a clip, the noisy clip is filtered with
//! one kernel in two spaces, and three skeletons play side by side or overlaid: the clean
//! original (grey), the Euler-filtered clip (red: raw Euler channels, or unwrapped first) and
//! the expmap-filtered clip (blue: Lee & Shin's orientation filter), with quaternion components
//! as an optional fourth (green). Readouts: position error against the clean clip (RMS and max,
//! cm) and jitter; F-curves of the chosen joint for original, noisy and filtered clips.
//!
//! The numbers are [`SmoothingSession::run`]'s, the call `kaiten smooth` makes, so the window
//! and the CLI agree on the same settings (tested). Runs go to a [`Worker`] thread.
//!
//! Default: the built-in dance, noise 1° (seed 1), Gaussian σ 4 frames, raw Euler against
//! expmap, hips selected: the dancer's two turns wrap the hips' Euler channels, the raw Euler
//! filter averages across the jumps and the red body flips over, while the blue one follows the
//! original.

use super::demo::{Demo, Entry, Kind, Shared};
use super::lineup::{self, Lineup, PlotStep, WorkingClip, slider_row, space_color};
use super::script::{Act, Script, at};
use crate::anim::curves::{Space, joint_rotations};
use crate::anim::smoothing::{
    DEMO_FILTER, DEMO_NOISE_DEG, DEMO_SEED, Filter, Kernel, Smoothed, SmoothingSession,
};
use crate::claims::ids;
use crate::mocap::Motion;
use crate::mocap::procedural::Builtin;
use crate::readout::Readout;
use crate::render::{DrawData, Ray};
use crate::ui::palette::egui_color;
use crate::ui::palette::{EULER_RED, EXPMAP_FILTERED_BLUE, NOISY_AMBER, ORIGINAL_GREY, QUAT_GREEN};
use crate::ui::widgets::{legend_row, swatch};
use crate::ui::worker::Worker;
use crate::ui::{Timeline, Track, TrackComparison};
use std::sync::Arc;

crate::text::table! {
    /// The `smoothing` demo's strings (crate::text).
    pub(crate) TEXT: Strings {
        title: "Smoothing: Euler vs expmap", "平滑化: オイラー角 対 expmap";
        claim: "Smoothing filters work on expmap curves; on Euler curves they break joints that wrap or lock.",
            "平滑化フィルタは expmap のカーブでうまく働く: オイラー角のカーブでは折り返しやロックのある関節が壊れる。";
        speaker_notes: "Show the original, the Euler-filtered and the expmap-filtered skeletons; point at the two RMS headlines. Caveat: on a joint far from ±180° the two agree.",
            "元の骨格、オイラー角で平滑化した骨格、expmap で平滑化した骨格を見せ、見出しの 2 つの RMS を示す。注意: ±180° から遠い関節では両者は一致する。";
        heading: "Smoothing: Euler vs expmap", "平滑化: オイラー角 対 expmap";
        noise: "noise", "ノイズ";
        noise_hover: "σ of Gaussian noise on every joint rotation, per rotation-vector axis; 0 filters the clip's own jitter",
            "全関節の回転に加えるガウスノイズの σ (回転ベクトルの軸ごと)。0 ならクリップ自身のジッターを平滑化する";
        seed: "seed", "シード";
        filter: "filter", "フィルタ";
        gaussian: "Gaussian", "ガウス";
        box_kernel: "box", "ボックス";
        width_frames: "width σ (frames)", "幅 σ (フレーム)";
        width_hover: "the kernel's standard deviation; the box has the same deviation",
            "カーネルの標準偏差 (ボックスも同じ標準偏差)";
        taps: "= {ms} ms, {n} taps", "= {ms} ms、{n} タップ";
        original_clean: "original (clean)", "元の動き (ノイズなし)";
        raw_euler: "raw Euler", "生のオイラー角";
        raw_euler_hover: "each channel as extracted frame by frame: jumps at ±180° are filtered like motion",
            "フレームごとに抽出したままの各チャンネル: ±180° での跳びも動きとして平滑化される";
        unwrapped_euler: "unwrapped Euler", "アンラップしたオイラー角";
        unwrapped_euler_hover: "Blender's Euler filter first, then each channel",
            "先に Blender のオイラーフィルタをかけてから各チャンネル";
        expmap_lee_shin: "expmap: Lee & Shin 2002", "expmap: Lee & Shin 2002";
        expmap_hover: "filters the logs of frame-to-frame displacements and integrates back: stays on the rotation group, independent of coordinates",
            "フレーム間の変位の対数 (log) を平滑化して積分し直す: 回転群の上にとどまり、座標系に依存しない";
        quat_components: "quaternion components", "クォータニオンの成分";
        notes: "Errors: joint and End Site positions against the clean clip, cm ({cm} cm per file unit). Jitter: RMS angular acceleration.",
            "誤差: ノイズなしのクリップに対する関節と End Site の位置 (cm、ファイル単位あたり {cm} cm)。ジッター: 角加速度の RMS。";
        noisy_track: "noisy ({deg}°)", "ノイズあり ({deg}°)";
        space_euler_raw: "Euler (raw)", "オイラー角 (生)";
        space_euler_unwrapped: "Euler (unwrapped)", "オイラー角 (アンラップ)";
        space_expmap: "expmap (Lee–Shin)", "expmap (Lee–Shin)";
        space_quat: "quaternion", "クォータニオン";
        noisy: "noisy", "ノイズあり";
        rms_error: "{name}: RMS error", "{name}: RMS 誤差";
        max_error: "{name}: max error", "{name}: 最大誤差";
        jitter: "{name}: jitter", "{name}: ジッター";
        clean_jitter: "clean jitter", "ノイズなしのジッター";
        noisy_jitter: "noisy jitter", "ノイズありのジッター";
        filtering: "filtering", "平滑化中";
    }
}

/// The smoothing demo in the talk's registry.
pub const ENTRY: Entry = Entry {
    id: "smoothing",
    title: TEXT.title,
    kind: Kind::Demo { claim: TEXT.claim },
    notes: TEXT.speaker_notes,
    minutes: 3.0,
    claims: &[ids::SMOOTHING_WRAPS],
    clip: Builtin::Dance,
    keys: &[lineup::NEXT_PLOT],
    script: SCRIPT,
    build: || Box::new(SmoothingDemo::new()),
    strings: || TEXT.entries(),
};
/// The performance: the noise raised from none to the slider's end.
const SCRIPT: Script = Script {
    secs: 13.0,
    steps: &[at(
        1.0,
        Act::Sweep {
            control: "noise",
            from: 0.0,
            to: 10.0,
            secs: 9.0,
        },
    )],
};

/// What the presenter sets.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SmoothingSettings {
    /// Noise σ in degrees per rotation-vector axis (0: filter the clip's own jitter).
    pub noise_deg: f64,
    /// Noise seed.
    pub seed: u64,
    /// Kernel and width.
    pub filter: Filter,
    /// The red skeleton's space: [`Space::Euler`] (raw) or [`Space::EulerUnwrapped`].
    pub euler_space: Space,
    /// Also filter quaternion components (a fourth, green skeleton).
    pub quat: bool,
}

impl Default for SmoothingSettings {
    fn default() -> Self {
        Self {
            noise_deg: DEMO_NOISE_DEG,
            seed: DEMO_SEED,
            filter: DEMO_FILTER,
            euler_space: Space::Euler,
            quat: false,
        }
    }
}

impl SmoothingSettings {
    /// The spaces to run, in slot order after the original: Euler, expmap, (quat).
    pub fn spaces(&self) -> Vec<Space> {
        let mut spaces = vec![self.euler_space, Space::Expmap];
        if self.quat {
            spaces.push(Space::Quat);
        }
        spaces
    }
}

/// Everything a result depends on.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Key {
    generation: u64,
    cm_per_unit: f64,
    settings: SmoothingSettings,
}

impl Key {
    /// Whether a session made for `self` serves `other` (same clip, unit and noise).
    fn same_session(&self, other: &Key) -> bool {
        self.generation == other.generation
            && self.cm_per_unit == other.cm_per_unit
            && self.settings.noise_deg == other.settings.noise_deg
            && self.settings.seed == other.settings.seed
    }
}

/// A finished computation: the session (reused while only the filter changes) and one run per
/// space of [`SmoothingSettings::spaces`].
struct Outcome {
    key: Key,
    session: Arc<SmoothingSession>,
    runs: Vec<Smoothed>,
}

/// The smoothing demo.
pub struct SmoothingDemo {
    source: WorkingClip,
    settings: SmoothingSettings,
    requested: Option<Key>,
    shown: Option<Outcome>,
    /// Bumped per outcome shown (the F-curve cache key).
    shown_count: u64,
    worker: Worker<Outcome>,
    lineup: Lineup,
    curves: TrackComparison,
    plot: PlotStep,
}

impl Default for SmoothingDemo {
    fn default() -> Self {
        Self::new()
    }
}

/// Name of a smoothing space in the legend and readouts, in the current language.
fn space_label(space: Space) -> &'static str {
    match space {
        Space::Euler => TEXT.space_euler_raw,
        Space::EulerUnwrapped => TEXT.space_euler_unwrapped,
        Space::Expmap => TEXT.space_expmap,
        Space::Quat => TEXT.space_quat,
    }
    .get()
}

impl SmoothingDemo {
    /// The demo on the built-in dance with the default settings; nothing is computed until it
    /// is first updated.
    pub fn new() -> Self {
        let source = WorkingClip::builtin();
        Self {
            lineup: Lineup::new(&source.motion),
            source,
            settings: SmoothingSettings::default(),
            requested: None,
            shown: None,
            shown_count: 0,
            worker: Worker::default(),
            curves: TrackComparison::new(false),
            plot: PlotStep::default(),
        }
    }

    /// The settings (the sliders); a change is computed at the next update.
    pub fn settings_mut(&mut self) -> &mut SmoothingSettings {
        &mut self.settings
    }

    /// The readout of `space` on show, if that space has been computed for the current
    /// settings (what the readout panel shows).
    pub fn readout(&self, space: Space) -> Option<crate::anim::smoothing::SmoothingReadout> {
        let shown = self.current()?;
        shown
            .runs
            .iter()
            .find(|r| r.readout.space == space)
            .map(|r| r.readout)
    }

    fn result_key(&self) -> Key {
        Key {
            generation: self.source.generation,
            cm_per_unit: self.source.cm_per_unit,
            settings: self.settings,
        }
    }

    /// The outcome on show if it matches the current settings.
    fn current(&self) -> Option<&Outcome> {
        self.shown.as_ref().filter(|o| o.key == self.result_key())
    }

    /// Asks the worker for the current settings unless already asked.
    fn request(&mut self) {
        let key = self.result_key();
        if self.requested == Some(key) {
            return;
        }
        self.requested = Some(key);
        let reuse = self
            .shown
            .as_ref()
            .filter(|o| o.key.same_session(&key))
            .map(|o| o.session.clone());
        let motion = self.source.motion.clone();
        let spaces = key.settings.spaces();
        self.worker.request(TEXT.filtering.get(), move |progress| {
            progress.set_total(spaces.len() + usize::from(reuse.is_none()));
            let session = reuse.unwrap_or_else(|| {
                let s = SmoothingSession::new(
                    &motion.skeleton,
                    &motion.clip,
                    key.settings.noise_deg,
                    key.settings.seed,
                    key.cm_per_unit,
                );
                progress.step();
                Arc::new(s)
            });
            let runs = spaces
                .iter()
                .map(|&space| {
                    let run = session.run(space, key.settings.filter);
                    progress.step();
                    run
                })
                .collect();
            Outcome { key, session, runs }
        });
    }

    /// The tracks of the F-curve plots of joint `j`: original, noisy, then each filtered clip
    /// of `shown` (or the original alone before the first result).
    fn tracks(source: &WorkingClip, shown: Option<&Outcome>, j: usize) -> Vec<Track> {
        let Some(shown) = shown else {
            return vec![Track {
                label: lineup::TEXT.original.get().into(),
                color: egui_color(ORIGINAL_GREY),
                rotations: joint_rotations(&source.motion.clip, j),
            }];
        };
        // The noisy curve first, under the others: it is the busiest.
        let mut tracks = vec![
            Track {
                label: TEXT
                    .noisy_track
                    .fill(&[("deg", &shown.key.settings.noise_deg)]),
                color: egui_color(NOISY_AMBER),
                rotations: joint_rotations(shown.session.noisy(), j),
            },
            Track {
                label: lineup::TEXT.original.get().into(),
                color: egui_color(ORIGINAL_GREY),
                rotations: joint_rotations(shown.session.clean(), j),
            },
        ];
        tracks.extend(shown.runs.iter().map(|r| Track {
            label: space_label(r.readout.space).into(),
            color: egui_color(space_color(r.readout.space)),
            rotations: joint_rotations(&r.clip, j),
        }));
        tracks
    }

    fn controls_ui(&mut self, ui: &mut egui::Ui) {
        let s = &mut self.settings;
        slider_row(ui, TEXT.noise.get(), 48.0, |ui| {
            ui.add(
                egui::Slider::new(&mut s.noise_deg, 0.0..=10.0)
                    .custom_formatter(crate::ui::widgets::typeset)
                    .suffix("°")
                    .step_by(0.1),
            )
            .on_hover_text(TEXT.noise_hover.get())
        });
        ui.horizontal_wrapped(|ui| {
            crate::ui::wrap::rich(ui, TEXT.seed.get());
            ui.add(
                egui::DragValue::new(&mut s.seed)
                    .custom_formatter(crate::ui::widgets::typeset)
                    .range(0..=9999),
            );
            ui.separator();
            crate::ui::wrap::rich(ui, TEXT.filter.get());
            ui.selectable_value(&mut s.filter.kernel, Kernel::Gaussian, TEXT.gaussian.get());
            ui.selectable_value(&mut s.filter.kernel, Kernel::Box, TEXT.box_kernel.get());
        });
        let ms = s.filter.sigma_frames * f64::from(self.source.motion.clip.frame_time_secs()) * 1e3;
        slider_row(ui, TEXT.width_frames.get(), 48.0, |ui| {
            ui.add(
                egui::Slider::new(&mut s.filter.sigma_frames, 0.0..=20.0)
                    .custom_formatter(crate::ui::widgets::typeset)
                    .step_by(0.25),
            )
            .on_hover_text(TEXT.width_hover.get())
        });
        crate::ui::wrap::rich(
            ui,
            TEXT.taps.fill(&[
                ("ms", &crate::readout::format_number(ms)),
                ("n", &s.filter.weights().len()),
            ]),
        );
        ui.separator();
        legend_row(ui, ORIGINAL_GREY, TEXT.original_clean.get());
        ui.horizontal_wrapped(|ui| {
            swatch(ui, EULER_RED);
            ui.selectable_value(&mut s.euler_space, Space::Euler, TEXT.raw_euler.get())
                .on_hover_text(TEXT.raw_euler_hover.get());
            ui.selectable_value(
                &mut s.euler_space,
                Space::EulerUnwrapped,
                TEXT.unwrapped_euler.get(),
            )
            .on_hover_text(TEXT.unwrapped_euler_hover.get());
        });
        legend_row(ui, EXPMAP_FILTERED_BLUE, TEXT.expmap_lee_shin.get())
            .on_hover_text(TEXT.expmap_hover.get());
        ui.horizontal_wrapped(|ui| {
            swatch(ui, QUAT_GREEN);
            ui.checkbox(&mut s.quat, TEXT.quat_components.get());
        });
    }
}

impl Demo for SmoothingDemo {
    fn update(&mut self, dt_secs: f32) {
        // The latest outcome of this clip is shown even while newer settings compute (a
        // slider drag); one of an older clip is dropped.
        if let Some(outcome) = self.worker.poll()
            && outcome.key.generation == self.source.generation
        {
            self.shown = Some(outcome);
            self.shown_count += 1;
        }
        self.request();
        self.pose(dt_secs);
    }

    fn ui(&mut self, ui: &mut egui::Ui, _shared: &Shared) {
        crate::ui::wrap::heading(ui, TEXT.heading.get());
        if self.source.ui(ui) {
            self.on_new_clip();
        }
        ui.separator();
        self.controls_ui(ui);
        self.lineup.ui(ui, &self.source.motion.skeleton);
        self.worker.status_ui(ui);
        crate::ui::wrap::small(
            ui,
            TEXT.notes.fill(&[(
                "cm",
                &crate::readout::format_number(self.source.cm_per_unit),
            )]),
        );
    }

    fn bottom_ui(&mut self, ui: &mut egui::Ui, shared: &Shared) {
        let skeleton = &self.source.motion.skeleton;
        let j = self.lineup.joint(skeleton);
        let title = lineup::TEXT
            .local_rotation
            .fill(&[("joint", &skeleton.joints[j].name)]);
        let convention = skeleton.joint_convention(j);
        let key = self.shown_count << 16 | j as u64;
        let (source, shown) = (&self.source, self.shown.as_ref());
        let (curves, playhead_secs) = (&mut self.curves, self.lineup.timeline.time_secs);
        let only = self
            .plot
            .shown(ui, shared, TrackComparison::count(shared.representation));
        crate::ui::placed::vertical_scroll(ui, "smoothing curves", |ui| {
            curves.ui(
                ui,
                &title,
                shared.representation,
                convention,
                key,
                f64::from(source.motion.clip.frame_time_secs()),
                || Self::tracks(source, shown, j),
                f64::from(playhead_secs),
                only,
            );
        });
    }

    fn key(&mut self, key: egui::Key) -> bool {
        if key != egui::Key::P {
            return false;
        }
        self.plot.step();
        true
    }

    fn scene(&self, draw: &mut DrawData, _shared: &Shared) {
        self.lineup.draw(draw);
    }

    fn readouts(&self) -> Vec<Readout> {
        let Some(shown) = &self.shown else {
            return Vec::new();
        };
        let Some(first) = shown.runs.first() else {
            return Vec::new();
        };
        let noisy = first.readout.noisy_error;
        let noisy_name = TEXT.noisy.get();
        let mut out = vec![
            Readout::quantity(
                "noisy-rms",
                TEXT.rms_error.fill(&[("name", &noisy_name)]),
                noisy.rms_cm,
                "cm",
            ),
            Readout::quantity(
                "noisy-max",
                TEXT.max_error.fill(&[("name", &noisy_name)]),
                noisy.max_cm,
                "cm",
            ),
        ];
        for (k, run) in shown.runs.iter().enumerate() {
            let r = &run.readout;
            let name = space_label(r.space);
            let id = r.space.name();
            let rms = Readout::quantity(
                format!("{id}-rms"),
                TEXT.rms_error.fill(&[("name", &name)]),
                r.error.rms_cm,
                "cm",
            );
            // The slide's figures: how far the Euler-filtered and the expmap-filtered bodies
            // are from the original (the first two runs; a quaternion run is the optional third).
            out.push(if k < 2 {
                rms.headline(space_color(r.space))
            } else {
                rms
            });
            out.push(Readout::quantity(
                format!("{id}-max"),
                TEXT.max_error.fill(&[("name", &name)]),
                r.error.max_cm,
                "cm",
            ));
            out.push(Readout::quantity(
                format!("{id}-jitter"),
                TEXT.jitter.fill(&[("name", &name)]),
                r.jitter_deg_per_sec2,
                "°/s²",
            ));
        }
        out.push(Readout::quantity(
            "clean-jitter",
            TEXT.clean_jitter.get(),
            first.readout.clean_jitter_deg_per_sec2,
            "°/s²",
        ));
        out.push(Readout::quantity(
            "noisy-jitter",
            TEXT.noisy_jitter.get(),
            first.readout.noisy_jitter_deg_per_sec2,
            "°/s²",
        ));
        // Headlines first (a stable sort keeps the rest in their order).
        out.sort_by_key(|r| r.headline.is_none());
        out
    }

    fn timeline(&mut self) -> Option<&mut Timeline> {
        Some(&mut self.lineup.timeline)
    }

    fn cancel(&mut self) {
        self.worker.cancel();
    }

    fn stopping(&self) -> bool {
        self.worker.stopping()
    }

    fn busy(&self) -> bool {
        self.worker.busy()
    }

    fn extent(&self) -> Option<(glam::Vec3, f32)> {
        self.lineup.extent()
    }

    fn across(&self) -> f32 {
        self.lineup.across()
    }

    fn follow(&self) -> Option<glam::Vec3> {
        self.lineup.follow()
    }

    fn pointer_pressed(&mut self, ray: Ray) -> bool {
        self.lineup.select_at(ray);
        false
    }

    fn open_motion(&mut self, motion: &Motion, name: &str) -> bool {
        self.source.replace(motion, name);
        self.on_new_clip();
        true
    }

    fn set_control(&mut self, id: &str, value: f64) -> bool {
        if id != "noise" {
            return false;
        }
        // The slider's steps of 0.1°.
        self.settings.noise_deg = (value.clamp(0.0, 10.0) * 10.0).round() / 10.0;
        true
    }
}

impl SmoothingDemo {
    /// After the clip changed: new line-up and timeline, hips selected, the original posed (the
    /// others as ghosts of it). Nothing is filtered here: a motion is opened on every demo, and
    /// the run starts at the next [`Demo::update`], which only the demo on show gets.
    fn on_new_clip(&mut self) {
        self.lineup.reset(&self.source.motion);
        self.shown = None;
        self.pose(0.0);
    }

    /// Advances playback and poses the line-up: the original and each filtered clip on show.
    fn pose(&mut self, dt_secs: f32) {
        let skeleton = &self.source.motion.skeleton;
        let original = &self.source.motion.clip;
        let mut clips = vec![(Some(original), ORIGINAL_GREY)];
        clips.extend(self.settings.spaces().into_iter().map(|space| {
            let clip = self.shown.as_ref().and_then(|o| {
                o.runs
                    .iter()
                    .find(|r| r.readout.space == space)
                    .map(|r| &r.clip)
            });
            (clip, space_color(space))
        }));
        self.lineup
            .advance_and_pose(dt_secs, skeleton, &clips, original);
    }
}
