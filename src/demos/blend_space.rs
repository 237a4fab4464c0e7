//! `blend-space`: the talk's animation sequences laid out on a 2D plane and blended at a point
//! with q_r·exp(Σ aᵢ log(q_r⁻¹qᵢ)) (the library is `anim::blend_space`).
//!
//! The plane is an egui canvas at the top of the right panel: x = mean root speed (m/s), y =
//! mean turn rate (°/s, + = left), one labelled point per sequence (drag to move it, click to
//! pick it for the heatmap), the blend point (drag it, click to put it, or let it run along a
//! path), the Delaunay triangulation when the weights are barycentric, the convex hull, and
//! under everything a heatmap of the picked sequence's weight for the current scheme.
//!
//! The 3D view shows the blended character in white (nlerp, quaternion + expmap or Karcher),
//! walking in place: the ground scrolls under it and a trail shows its path. While the global
//! switch shows Euler curves (E), the naive blend of raw Euler channels is drawn in red beside
//! it (or overlaid as a ghost); the turning pair is where it visibly fails. The bottom panel
//! has the chosen joint's F-curves of the blend over one phase cycle.
//!
//! Cost: weights, two blended poses and the per-method deviations are computed every frame
//! (about 0.15 ms in release). The cycle readouts (largest deviation over the cycle, foot
//! sliding, the F-curves) take several milliseconds, so they are recomputed only when the
//! weights changed, at most every [`ANALYSIS_INTERVAL_SECS`].

use super::demo::{Demo, DemoKey, Entry, Kind, Shared};
use super::script::{Act, Script, at};
use crate::anim::blend_space::{
    BlendSpace, CYCLE_SAMPLES, Features, FootSliding, MethodDeviation, Playback, PoseBlend,
    WeightScheme, turning_pair,
};
use crate::anim::fk;
use crate::claims::ids;
use crate::mocap::procedural::Builtin;
use crate::readout::Readout;
use crate::readout::slug;
use crate::render::{DrawData, Ray};
use crate::rotation::{Axis, EulerConvention};
use crate::text::{Message, Tr};
use crate::ui::palette::{self, EULER_RED, EXPMAP_WHITE, NLERP_CYAN};
use crate::ui::plane::{AxisTicks, Grab, Heatmap, Plane, PlaneEvent, padded_bounds};
use crate::ui::{FCurvePanel, Timeline, placed};
use egui::{Color32, Pos2, Stroke, vec2};
use glam::{DQuat, DVec2, Vec2, Vec3};
use std::f64::consts::TAU;

crate::text::table! {
    /// The `blend-space` demo's strings (crate::text).
    pub(crate) TEXT: Strings {
        title: "Blend space: sequences on a plane", "ブレンドスペース: 平面上のシーケンス";
        claim: "Blending sequences laid out on a plane: naive Euler blends jump, quaternion + expmap blends stay smooth.",
            "平面上に並べたシーケンスのブレンド: 単純なオイラー角のブレンドは跳ね、クォータニオン + expmap のブレンドは滑らか。";
        speaker_notes: "Drag the point across the plane; point at the three Δ headlines (largest frame-to-frame jump). Caveat: nlerp is close on this data; the gap is in the worst case.",
            "平面上で点をドラッグ。見出しの 3 つの Δ (フレーム間の最大の跳び) を示す。注意: このデータでは nlerp も近い。差は最悪の場合に出る。";
        key_turning: "the turning pair", "旋回するペア";
        key_path: "move the blend point along a path", "ブレンド点を経路に沿って動かす";
        heading: "Blend space", "ブレンドスペース";
        x_axis: "mean root speed (m/s)", "ルートの平均速度 (m/s)";
        y_axis: "mean turn rate (°/s, + = left)", "平均旋回速度 (°/s、+ = 左)";
        walk: "walk {features}", "歩行 {features}";
        dance: "dance", "ダンス";
        jump: "jump", "ジャンプ";
        hint: "Drag the blend point (or a sequence); click a sequence for its heatmap.",
            "ブレンド点 (またはシーケンス) をドラッグ。シーケンスをクリックするとその重みのヒートマップを表示。";
        preset_builtin: "walks + dance + jump", "歩行 + ダンス + ジャンプ";
        preset_turning: "turning pair (T)", "旋回するペア (T)";
        reset: "reset", "リセット";
        reset_hover: "points home, blend point to its start", "点を元の位置に、ブレンド点を開始位置に戻す";
        weights: "weights", "重み";
        heatmap: "heatmap", "ヒートマップ";
        pose_blend: "pose blend", "姿勢のブレンド";
        fcurves_of: "F-curves of", "F カーブの関節";
        short_nlerp: "nlerp", "nlerp";
        short_log_space: "quat+expmap", "クォータニオン+expmap";
        short_karcher: "Karcher", "Karcher";
        short_naive: "naive Euler", "オイラー角 (単純)";
        animate: "move the blend point along a path (P)", "ブレンド点を経路に沿って動かす (P)";
        naive_shown: "red: naive blend of raw Euler channels (E hides it)", "赤: オイラー角チャンネルをそのままブレンド (E で隠す)";
        naive_hidden: "red naive Euler blend hidden: E shows it", "赤 (オイラー角の単純ブレンド) は非表示: E で表示";
        white_and_red: "white: {method}; {naive}", "白: {method}。{naive}";
        overlaid: "red overlaid (else beside)", "赤を重ねる (オフなら横に並べる)";
        by_contacts: "foot contacts", "足の接地";
        by_time: "normalised time", "正規化時間";
        alignment: "Shared phase aligned by {alignment}; root motion blended as velocities. Δ = largest per-joint angle from the Karcher mean.",
            "共通の位相は{alignment}でそろえ、ルートの動きは速度としてブレンド。Δ = Karcher 平均からの関節ごとの角度の最大値。";
        curves_root: "{joint} · blended rotation over one cycle, relative to the heading", "{joint} · 1 周期のブレンド結果の回転 (進行方向に対して)";
        curves_local: "{joint} · blended local rotation over one cycle", "{joint} · 1 周期のブレンド結果のローカル回転";
        delta_now: "Δ {method} now", "Δ {method} 現在";
        delta_cycle_max: "Δ {method} cycle max", "Δ {method} 周期内の最大";
        sliding_mean: "foot sliding/contact, mean", "接地あたりの足の滑り (平均)";
        sliding_max: "foot sliding/contact, max", "接地あたりの足の滑り (最大)";
        weight: "weight {sequence}", "重み {sequence}";
        phase: "phase", "位相";
    }
}

/// The blend-space demo in the talk's registry.
pub const ENTRY: Entry = Entry {
    id: "blend-space",
    title: TEXT.title,
    kind: Kind::Demo { claim: TEXT.claim },
    notes: TEXT.speaker_notes,
    minutes: 3.0,
    claims: &[ids::BLEND_RAW_EULER],
    clip: Builtin::Dance,
    keys: KEYS,
    script: SCRIPT,
    build: || Box::new(BlendSpaceDemo::new()),
    strings: || TEXT.entries(),
};
/// The performance: T loads the turning pair, P moves the blend point along its path through
/// it.
const SCRIPT: Script = Script {
    secs: 14.0,
    steps: &[
        at(1.0, Act::Key(egui::Key::T)),
        at(2.5, Act::Key(egui::Key::P)),
    ],
};

/// The keys this demo takes.
const KEYS: &[DemoKey] = &[
    DemoKey::new(&[egui::Key::T], TEXT.key_turning),
    DemoKey::new(&[egui::Key::P], TEXT.key_path),
];

/// The pose-blend methods the white character can use (the naive one is the red baseline).
const METHODS: [PoseBlend; 3] = [PoseBlend::Nlerp, PoseBlend::LogSpace, PoseBlend::Karcher];
/// Least time between two recomputations of the cycle readouts while the weights change.
pub const ANALYSIS_INTERVAL_SECS: f64 = 0.25;
/// Steps of the foot-sliding measurement over one cycle.
const SLIDING_STEPS: usize = 120;
/// Cells per side of the heatmap.
const HEATMAP_CELLS: usize = 48;
/// Seconds of root path kept for the trail.
const TRAIL_SECS: f64 = 4.0;
/// Trail points per second.
const TRAIL_RATE: f64 = 15.0;
/// Pick radius of a point on the canvas, points.
const PICK_PX: f32 = 9.0;

/// The layouts the demo offers.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Preset {
    /// The built-in walk family (3 speeds × 3 turn rates), the dance and the jump.
    BuiltIn,
    /// Two walks turning left, stored as a BVH converter stores them: the naive Euler blend
    /// fails on them.
    TurningPair,
}

impl Preset {
    /// Button label.
    fn label(self) -> &'static str {
        match self {
            Preset::BuiltIn => TEXT.preset_builtin,
            Preset::TurningPair => TEXT.preset_turning,
        }
        .get()
    }

    /// The blend space of this preset. Both are built from constant, built-in data.
    fn build(self) -> Result<BlendSpace, Message> {
        match self {
            Preset::BuiltIn => BlendSpace::builtin().map_err(|e| e.message()),
            Preset::TurningPair => {
                let pair = turning_pair().map_err(|e| e.message())?;
                BlendSpace::new(pair).map_err(|e| e.message())
            }
        }
    }

    /// The blend point at `t_secs` along the preset's path: an ellipse through the walks
    /// (1.4 ± 0.6 m/s, ±55 °/s, 16 s a lap), or back and forth along the turning pair (8 s).
    fn path(self, space: &BlendSpace, t_secs: f64) -> DVec2 {
        match self {
            Preset::BuiltIn => {
                let u = TAU * t_secs / 16.0;
                space.axes().point_of(Features {
                    mean_speed_mps: 1.4 + 0.6 * u.cos(),
                    turn_rate_deg_per_sec: 55.0 * u.sin(),
                })
            }
            Preset::TurningPair => {
                let points = space.layout().points();
                let s = 0.5 - 0.5 * (TAU * t_secs / 8.0).cos();
                points[0].lerp(points[points.len() - 1], s)
            }
        }
    }

    /// Where the blend point starts: between the walks (1.6 m/s, +25 °/s), or at weights
    /// 0.3 / 0.7 on the turning pair (where the naive blend strays furthest).
    fn start(self, space: &BlendSpace) -> DVec2 {
        match self {
            Preset::BuiltIn => space.axes().point_of(Features {
                mean_speed_mps: 1.6,
                turn_rate_deg_per_sec: 25.0,
            }),
            Preset::TurningPair => {
                let points = space.layout().points();
                points[0].lerp(points[points.len() - 1], 0.7)
            }
        }
    }
}

/// The cycle readouts and curves, recomputed when the weights change (throttled).
#[derive(Clone, Debug, Default)]
struct Analysis {
    /// The weights they belong to.
    weights: Vec<f64>,
    /// Seconds since they were computed.
    age_secs: f64,
    /// Per cheap method, the largest deviation from Karcher over [`CYCLE_SAMPLES`] phases.
    cycle_max: Vec<MethodDeviation>,
    /// Foot sliding of the white blend.
    sliding: Option<FootSliding>,
    /// The chosen joint's blended local rotation at each sampled phase.
    curve: Vec<DQuat>,
    /// Seconds per cycle.
    cycle_secs: f64,
    /// Bumped on each recomputation (the F-curve cache key).
    generation: u64,
}

/// The blend-space demo.
pub struct BlendSpaceDemo {
    preset: Preset,
    space: BlendSpace,
    /// Bumped when the layout changes (preset, a moved point): the heatmap's key.
    layout_generation: u64,
    /// The plane rectangle the canvas shows (fixed per preset so a dragged point stays put).
    view: (DVec2, DVec2),
    scheme: WeightScheme,
    method: PoseBlend,
    point: DVec2,
    animate: bool,
    path_secs: f64,
    weights: Vec<f64>,
    playback: Playback,
    positions: Vec<Vec3>,
    naive_positions: Option<Vec<Vec3>>,
    /// Root ground position (units), subtracted from everything drawn.
    root: Vec3,
    trail: Vec<Vec3>,
    trail_clock: f64,
    parents: Vec<Option<usize>>,
    joint_radius: f32,
    body_height: f32,
    selected: usize,
    heat_sequence: usize,
    naive_overlaid: bool,
    timeline: Timeline,
    shown_time: f32,
    deviations: Vec<MethodDeviation>,
    analysis: Analysis,
    curves: FCurvePanel,
    heatmap: Heatmap<(WeightScheme, usize, u64)>,
    /// What a drag on the canvas holds: a sequence point or the blend point (background).
    drag: Option<Grab>,
    error: Option<Message>,
}

impl Default for BlendSpaceDemo {
    fn default() -> Self {
        Self::new()
    }
}

impl BlendSpaceDemo {
    /// The built-in layout, barycentric weights, the talk's quaternion + expmap blend.
    pub fn new() -> Self {
        let space = match Preset::BuiltIn.build() {
            Ok(space) => space,
            // The built-in sequences are constant data; the tests build this space.
            Err(e) => unreachable!("the built-in blend space is valid: {e}"),
        };
        let zyx = EulerConvention::intrinsic([Axis::Z, Axis::Y, Axis::X]);
        let mut demo = Self {
            preset: Preset::BuiltIn,
            space,
            layout_generation: 0,
            view: (DVec2::ZERO, DVec2::ONE),
            scheme: WeightScheme::Barycentric,
            method: PoseBlend::LogSpace,
            point: DVec2::ZERO,
            animate: false,
            path_secs: 0.0,
            weights: Vec::new(),
            playback: Playback::default(),
            positions: Vec::new(),
            naive_positions: None,
            root: Vec3::ZERO,
            trail: Vec::new(),
            trail_clock: 0.0,
            parents: Vec::new(),
            joint_radius: 1.0,
            body_height: 1.0,
            selected: 0,
            heat_sequence: 0,
            naive_overlaid: false,
            timeline: Timeline::new(1.0),
            shown_time: 0.0,
            deviations: Vec::new(),
            analysis: Analysis::default(),
            curves: FCurvePanel::new(zyx, true),
            heatmap: Heatmap::default(),
            drag: None,
            error: None,
        };
        demo.load(Preset::BuiltIn);
        demo
    }

    /// Switches to `preset` (rebuilding it, so moved points go home) and restarts.
    pub fn load(&mut self, preset: Preset) {
        let space = match preset.build() {
            Ok(space) => space,
            Err(e) => {
                self.error = Some(e);
                return;
            }
        };
        self.preset = preset;
        self.space = space;
        self.layout_generation += 1;
        let skeleton = &self.space.sequences()[0].motion.skeleton;
        self.parents = skeleton.point_parents();
        self.body_height = skeleton.body_height();
        self.joint_radius = self.body_height * palette::JOINT_RADIUS_FACTOR;
        self.selected = skeleton
            .joints
            .iter()
            .position(|j| j.name == "LeftUpLeg")
            .unwrap_or(0);
        self.view = padded_bounds(self.space.layout().points());
        self.point = preset.start(&self.space);
        self.heat_sequence = self.heaviest_at(self.point);
        self.path_secs = 0.0;
        self.playback = Playback::default();
        self.trail.clear();
        self.error = None;
        self.update(0.0);
        self.refresh_analysis();
    }

    /// Puts the blend point at `p` (plane units) and recomputes every readout now.
    pub fn set_point(&mut self, p: DVec2) {
        self.point = p;
        self.animate = false;
        self.update(0.0);
        self.refresh_analysis();
    }

    /// Picks the weight scheme and recomputes every readout now.
    pub fn set_scheme(&mut self, scheme: WeightScheme) {
        self.scheme = scheme;
        self.update(0.0);
        self.refresh_analysis();
    }

    /// The blend space on show.
    pub fn space(&self) -> &BlendSpace {
        &self.space
    }

    /// The current weights, one per sequence.
    pub fn weights(&self) -> &[f64] {
        &self.weights
    }

    fn heaviest_at(&self, p: DVec2) -> usize {
        self.space
            .weights(self.scheme, p)
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.total_cmp(b.1))
            .map_or(0, |(i, _)| i)
    }

    /// Recomputes the cycle readouts and the F-curves at the current weights.
    fn refresh_analysis(&mut self) {
        let w = &self.weights;
        let cycle_secs = self.space.cycle_secs(w).unwrap_or(1.0);
        let cycle_max = self.space.cycle_max_deviations(w, CYCLE_SAMPLES);
        // Phase 1 is phase 0 again, sampled only to close the curve.
        let curve = (0..=CYCLE_SAMPLES)
            .filter_map(|k| {
                let phase = k as f64 / CYCLE_SAMPLES as f64;
                let blend = self.space.sample(w, phase, self.method).ok()?;
                blend
                    .pose
                    .rotations
                    .get(self.selected)
                    .map(|q| q.as_dquat())
            })
            .collect();
        let sliding = self
            .space
            .foot_sliding(w, self.method, SLIDING_STEPS)
            .unwrap_or(None);
        self.analysis = Analysis {
            weights: w.clone(),
            age_secs: 0.0,
            cycle_max,
            sliding,
            curve,
            cycle_secs,
            generation: self.analysis.generation + 1,
        };
    }

    /// Short label of a sequence on the canvas: "1.4 +60°" for a walk, else its name (in the
    /// current language for the built-in ones).
    fn short_label(name: &str) -> String {
        match name.strip_prefix("walk ") {
            Some(rest) => walk_features(rest).replace(" m/s", "").replace("°/s", "°"),
            None => sequence_label(name),
        }
    }

    /// The plane canvas ([`Plane`]): heatmap, triangulation, hull, path, points, the blend
    /// point, axes in feature units; a drag starting on a sequence point moves it, else the
    /// blend point; a click picks a sequence for the heatmap or puts the blend point.
    fn plane_ui(&mut self, ui: &mut egui::Ui) {
        let (lo, hi) = self.view;
        let axes = self.space.axes();
        let (f_lo, f_hi) = (axes.features_at(lo), axes.features_at(hi));
        let canvas = Plane::new(lo, hi)
            .x_axis(AxisTicks {
                label: TEXT.x_axis.get(),
                lo: f_lo.mean_speed_mps,
                hi: f_hi.mean_speed_mps,
                format: |v| crate::readout::format_fixed(v, 1),
            })
            .y_axis(AxisTicks {
                label: TEXT.y_axis.get(),
                lo: f_lo.turn_rate_deg_per_sec,
                hi: f_hi.turn_rate_deg_per_sec,
                format: |v| match crate::readout::format_number(v.round()) {
                    s if v.round() > 0.0 => format!("+{s}"),
                    s => s,
                },
            })
            .show(ui);

        let key = (self.scheme, self.heat_sequence, self.layout_generation);
        let (layout, scheme, sequence) = (self.space.layout(), self.scheme, self.heat_sequence);
        self.heatmap.update(ui.ctx(), key, || {
            let grid = layout.weight_grid(scheme, sequence, lo, hi, HEATMAP_CELLS, HEATMAP_CELLS);
            (grid.nx, grid.ny, grid.values)
        });
        if let Some(texture) = self.heatmap.texture() {
            canvas.heatmap(texture);
        }
        let painter = &canvas.painter;
        let plane_points = layout.points().to_vec();
        let points: Vec<Pos2> = plane_points.iter().map(|&p| canvas.to_screen(p)).collect();
        let edge = Stroke::new(1.0, palette::PLANE_EDGE);
        if self.scheme == WeightScheme::Barycentric {
            for [a, b, c] in layout.triangles() {
                for (i, j) in [(a, b), (b, c), (c, a)] {
                    painter.line_segment([points[i], points[j]], edge);
                }
            }
        }
        let hull: Vec<DVec2> = layout.hull().iter().map(|&i| plane_points[i]).collect();
        canvas.closed_path(&hull, Stroke::new(1.5, palette::PLANE_HULL));
        if self.animate {
            let path: Vec<DVec2> = (0..=64)
                .map(|k| self.preset.path(&self.space, f64::from(k) * 0.25))
                .collect();
            canvas.path(&path, Stroke::new(1.0, palette::WARNING_AMBER));
        }
        // Labels need room: on a plot narrower than ten rows of text (a small window at a large
        // UI scale) they would cover each other, and the heatmap menu names the points.
        let labelled = canvas.map.rect.width() >= 10.0 * canvas.row;
        for (i, (s, &p)) in self.space.sequences().iter().zip(&points).enumerate() {
            let w = self.weights.get(i).copied().unwrap_or(0.0) as f32;
            if w > 0.0 {
                painter.circle_filled(p, 4.0 + 9.0 * w, palette::PLANE_HALO);
            }
            let picked = i == self.heat_sequence;
            let fill = if picked {
                palette::WARNING_AMBER
            } else {
                palette::PLANE_POINT
            };
            painter.circle_filled(p, 4.0, fill);
            painter.circle_stroke(p, 4.0, Stroke::new(1.0, Color32::BLACK));
            if !labelled {
                continue;
            }
            // Centred under the point (over it in the plot's lower half, off the axis below),
            // speed over turn rate: neighbours on a row do not overlap, edges stay on.
            let (offset, align) = if p.y > canvas.map.rect.center().y {
                (vec2(0.0, -5.0), egui::Align2::CENTER_BOTTOM)
            } else {
                (vec2(0.0, 5.0), egui::Align2::CENTER_TOP)
            };
            painter.text(
                p + offset,
                align,
                Self::short_label(&s.name).replacen(' ', "\n", 1),
                canvas.font.clone(),
                fill,
            );
        }
        let b = canvas.to_screen(self.point);
        let marker = Stroke::new(1.5, palette::PLANE_MARKER);
        painter.circle_stroke(b, 7.0, Stroke::new(2.5, Color32::BLACK));
        painter.circle_stroke(b, 7.0, marker);
        painter.line_segment([b - vec2(10.0, 0.0), b + vec2(10.0, 0.0)], marker);
        painter.line_segment([b - vec2(0.0, 10.0), b + vec2(0.0, 10.0)], marker);

        for event in canvas.interact(ui, &mut self.drag, &plane_points, PICK_PX) {
            match event {
                PlaneEvent::DragStarted(Grab::Point(i))
                | PlaneEvent::Clicked(Grab::Point(i), _) => {
                    self.heat_sequence = i;
                }
                PlaneEvent::DragStarted(Grab::Background) => {}
                PlaneEvent::Dragged(Grab::Background, p)
                | PlaneEvent::Clicked(Grab::Background, p) => {
                    self.animate = false;
                    self.point = p;
                }
                PlaneEvent::Dragged(Grab::Point(i), p) => {
                    // Refused onto another point: then the point stays where it was.
                    if self.space.move_point(i, p).is_ok() {
                        self.layout_generation += 1;
                    }
                }
            }
        }
        canvas.finish();
    }
}

impl Demo for BlendSpaceDemo {
    fn update(&mut self, dt_secs: f32) {
        // A scrub of the timeline moves the phase, not the character.
        if (self.timeline.time_secs - self.shown_time).abs() > 1e-6 {
            self.playback.phase =
                f64::from(self.timeline.time_secs / self.timeline.duration_secs).rem_euclid(1.0);
        }
        let dt = if self.timeline.playing {
            f64::from(dt_secs * self.timeline.speed)
        } else {
            0.0
        };
        if self.animate {
            self.path_secs += dt;
            self.point = self.preset.path(&self.space, self.path_secs);
        }
        self.weights = self.space.weights(self.scheme, self.point);
        let mut naive = self.playback;
        let skeleton = &self.space.sequences()[0].motion.skeleton;
        let world = |pose: crate::mocap::Pose| {
            let view = pose.view();
            fk::world_positions(skeleton, view)
        };
        match self
            .playback
            .advance(&self.space, &self.weights, self.method, dt)
        {
            Ok(pose) => self.positions = world(pose),
            Err(e) => self.error = Some(e.message()),
        }
        self.naive_positions = naive
            .advance(&self.space, &self.weights, PoseBlend::NaiveEuler, dt)
            .ok()
            .map(world);
        let r = self.playback.root_position;
        self.root = Vec3::new(r.x as f32, 0.0, r.z as f32);
        self.trail_clock += dt.abs();
        if self.trail.is_empty() || self.trail_clock >= 1.0 / TRAIL_RATE {
            self.trail_clock = 0.0;
            self.trail.push(self.root);
            let keep = (TRAIL_SECS * TRAIL_RATE) as usize;
            if self.trail.len() > keep {
                self.trail.drain(..self.trail.len() - keep);
            }
        }
        self.deviations = self
            .space
            .deviations(&self.weights, self.playback.phase)
            .unwrap_or_default();
        let cycle = self.space.cycle_secs(&self.weights).unwrap_or(1.0) as f32;
        self.timeline.duration_secs = cycle.max(1e-3);
        self.timeline.time_secs = self.playback.phase as f32 * self.timeline.duration_secs;
        self.shown_time = self.timeline.time_secs;
        self.analysis.age_secs += f64::from(dt_secs.abs());
        if self.analysis.weights != self.weights && self.analysis.age_secs >= ANALYSIS_INTERVAL_SECS
        {
            self.refresh_analysis();
        }
    }

    fn ui(&mut self, ui: &mut egui::Ui, shared: &Shared) {
        crate::ui::wrap::heading(ui, TEXT.heading.get());
        placed::scope(ui, "plot: blend plane", |ui| self.plane_ui(ui));
        crate::ui::wrap::rich(ui, TEXT.hint.get());
        ui.horizontal_wrapped(|ui| {
            for preset in [Preset::BuiltIn, Preset::TurningPair] {
                if ui
                    .selectable_label(self.preset == preset, preset.label())
                    .clicked()
                {
                    self.load(preset);
                }
            }
            if ui
                .small_button(TEXT.reset.get())
                .on_hover_text(TEXT.reset_hover.get())
                .clicked()
            {
                self.load(self.preset);
            }
        });
        let before = (self.scheme, self.method, self.selected);
        labelled_combo(
            ui,
            TEXT.weights.get(),
            "blend weights",
            scheme_label(self.scheme),
            |ui| {
                for s in WeightScheme::ALL {
                    ui.selectable_value(&mut self.scheme, s, scheme_label(s));
                }
            },
        );
        let names: Vec<String> = self
            .space
            .sequences()
            .iter()
            .map(|s| sequence_label(&s.name))
            .collect();
        let heat = names.get(self.heat_sequence).cloned().unwrap_or_default();
        labelled_combo(ui, TEXT.heatmap.get(), "blend heatmap", heat, |ui| {
            for (i, name) in names.iter().enumerate() {
                ui.selectable_value(&mut self.heat_sequence, i, name);
            }
        });
        labelled_combo(
            ui,
            TEXT.pose_blend.get(),
            "blend method",
            method_label(self.method),
            |ui| {
                for m in METHODS {
                    ui.selectable_value(&mut self.method, m, method_label(m));
                }
            },
        );
        let joints: Vec<String> = self.space.sequences()[0]
            .motion
            .skeleton
            .joints
            .iter()
            .map(|j| j.name.clone())
            .collect();
        let joint = joints.get(self.selected).cloned().unwrap_or_default();
        labelled_combo(ui, TEXT.fcurves_of.get(), "blend joint", joint, |ui| {
            for (i, name) in joints.iter().enumerate() {
                ui.selectable_value(&mut self.selected, i, name);
            }
        });
        if before != (self.scheme, self.method, self.selected) {
            self.update(0.0);
            self.refresh_analysis();
        }
        ui.checkbox(&mut self.animate, TEXT.animate.get());
        let naive = if shared.representation.shows_euler() {
            TEXT.naive_shown
        } else {
            TEXT.naive_hidden
        };
        crate::ui::wrap::rich(
            ui,
            TEXT.white_and_red.fill(&[
                ("method", &method_label(self.method)),
                ("naive", &naive.get()),
            ]),
        );
        ui.checkbox(&mut self.naive_overlaid, TEXT.overlaid.get());
        let alignment = if self.space.aligned_by_contacts() {
            TEXT.by_contacts
        } else {
            TEXT.by_time
        };
        crate::ui::wrap::rich(ui, TEXT.alignment.fill(&[("alignment", &alignment.get())]));
        if let Some(e) = &self.error {
            crate::ui::wrap::colored(ui, palette::ERROR_RED, e.get());
        }
    }

    fn bottom_ui(&mut self, ui: &mut egui::Ui, shared: &Shared) {
        let name = self.space.sequences()[0]
            .motion
            .skeleton
            .joints
            .get(self.selected)
            .map_or("", |j| j.name.as_str());
        let title = if self.selected == 0 {
            TEXT.curves_root
        } else {
            TEXT.curves_local
        }
        .fill(&[("joint", &name)]);
        let curve = self.analysis.curve.clone();
        let dt = self.analysis.cycle_secs / CYCLE_SAMPLES as f64;
        let playhead = self.playback.phase * self.analysis.cycle_secs;
        // The settings row wraps onto several lines in a narrow, short panel (a large UI
        // scale on a small window): then the plots, at their least height, scroll.
        placed::vertical_scroll(ui, "blend-space curves", |ui| {
            self.curves.ui(
                ui,
                &title,
                shared.representation,
                self.analysis.generation,
                dt,
                || curve,
                playhead,
            );
        });
    }

    fn scene(&self, draw: &mut DrawData, shared: &Shared) {
        draw.grid_spacing = Some(self.body_height / 4.0);
        draw.grid_offset = -Vec2::new(self.root.x, self.root.z);
        let here = |p: &[Vec3], offset: Vec3| -> Vec<Vec3> {
            p.iter().map(|&q| q - self.root + offset).collect()
        };
        draw.skeleton(
            &here(&self.positions, Vec3::ZERO),
            &self.parents,
            EXPMAP_WHITE,
            self.joint_radius,
            Some(self.selected),
        );
        if shared.representation.shows_euler()
            && let Some(naive) = &self.naive_positions
        {
            let (offset, colour) = if self.naive_overlaid {
                (Vec3::ZERO, palette::with_alpha(EULER_RED, 0.45))
            } else {
                (Vec3::X * self.body_height * 0.6, EULER_RED)
            };
            draw.skeleton(
                &here(naive, offset),
                &self.parents,
                colour,
                self.joint_radius,
                None,
            );
        }
        let lift = Vec3::Y * self.body_height * 0.003;
        let trail: Vec<Vec3> = self.trail.iter().map(|&p| p - self.root + lift).collect();
        draw.polyline(&trail, palette::TRAIL_AMBER, 2.0);
    }

    fn readouts(&self) -> Vec<Readout> {
        let delta = |d: &MethodDeviation, id: &str, label: Tr| {
            Readout::quantity(
                format!("delta-{}{id}", slug(method_id(d.method))),
                label.fill(&[("method", &method_short(d.method))]),
                d.max_deg,
                "°",
            )
        };
        // The slide's figures first: how far each cheap blend strays from the Karcher mean
        // over the cycle (steady while the character plays), worst first.
        let mut out = Vec::new();
        for method in [PoseBlend::NaiveEuler, PoseBlend::Nlerp, PoseBlend::LogSpace] {
            if let Some(d) = self.analysis.cycle_max.iter().find(|d| d.method == method) {
                let colour = match method {
                    PoseBlend::NaiveEuler => EULER_RED,
                    PoseBlend::Nlerp => NLERP_CYAN,
                    _ => EXPMAP_WHITE,
                };
                out.push(delta(d, "-cycle-max", TEXT.delta_cycle_max).headline(colour));
            }
        }
        for d in &self.deviations {
            out.push(delta(d, "-now", TEXT.delta_now));
        }
        for d in &self.analysis.cycle_max {
            if !matches!(
                d.method,
                PoseBlend::NaiveEuler | PoseBlend::Nlerp | PoseBlend::LogSpace
            ) {
                out.push(delta(d, "-cycle-max", TEXT.delta_cycle_max));
            }
        }
        if let Some(s) = self.analysis.sliding {
            out.push(Readout::quantity(
                "foot-sliding-mean",
                TEXT.sliding_mean.get(),
                s.mean_cm_per_contact,
                "cm",
            ));
            out.push(Readout::quantity(
                "foot-sliding-max",
                TEXT.sliding_max.get(),
                s.max_cm_per_contact,
                "cm",
            ));
        }
        let mut weights: Vec<(usize, f64)> = self
            .weights
            .iter()
            .copied()
            .enumerate()
            .filter(|&(_, w)| w > 0.0)
            .collect();
        weights.sort_by(|a, b| b.1.total_cmp(&a.1));
        for (i, w) in weights {
            let name = &self.space.sequences()[i].name;
            out.push(Readout::quantity(
                format!("weight-{}", slug(name)),
                TEXT.weight.fill(&[("sequence", &Self::short_label(name))]),
                w,
                "",
            ));
        }
        out.push(Readout::quantity(
            "phase",
            TEXT.phase.get(),
            self.playback.phase,
            "",
        ));
        out
    }

    fn timeline(&mut self) -> Option<&mut Timeline> {
        Some(&mut self.timeline)
    }

    fn key(&mut self, key: egui::Key) -> bool {
        match key {
            egui::Key::T => self.load(Preset::TurningPair),
            egui::Key::P => self.animate = !self.animate,
            _ => return false,
        }
        true
    }

    fn pointer_pressed(&mut self, ray: Ray) -> bool {
        let joints = self.space.sequences()[0].motion.skeleton.joint_count();
        let shown: Vec<Vec3> = self
            .positions
            .iter()
            .take(joints)
            .map(|&p| p - self.root)
            .collect();
        if let Some(i) = ray.pick_nearest(&shown, self.joint_radius * 1.8) {
            self.selected = i;
            self.refresh_analysis();
        }
        false
    }
}

/// A label and a combo box (`id`, showing `selected`, its menu `menu`) beside it, on the next
/// line where the panel is too narrow for both; the selected text is cut with an ellipsis rather
/// than widening the panel.
fn labelled_combo(
    ui: &mut egui::Ui,
    label: &str,
    id: &str,
    selected: impl Into<egui::WidgetText>,
    menu: impl FnOnce(&mut egui::Ui),
) {
    // Beside the label where the rest of the row holds it, else under it; never wider than the
    // panel, and at most twice egui's usual width.
    let full = ui.available_width();
    ui.horizontal_wrapped(|ui| {
        crate::ui::wrap::rich(ui, label);
        let (rest, least) = (ui.available_width(), ui.spacing().combo_width);
        let width = if rest >= least { rest } else { full }.min(least * 2.0);
        egui::ComboBox::from_id_salt(id)
            .selected_text(selected)
            .width(width)
            .truncate()
            .height(300.0)
            .show_ui(ui, menu);
    });
}

/// Menu label of a weight scheme.
fn scheme_label(s: WeightScheme) -> &'static str {
    s.label().get()
}

/// A sequence's name on screen: the built-in walks, dance and jump in the current language,
/// any other as it is.
fn sequence_label(name: &str) -> String {
    match name {
        "dance" => TEXT.dance.get().to_string(),
        "jump" => TEXT.jump.get().to_string(),
        _ => match name.strip_prefix("walk ") {
            Some(features) => TEXT.walk.fill(&[("features", &walk_features(features))]),
            None => name.to_string(),
        },
    }
}

/// The features of a built-in walk's name ("0.7 m/s -60°/s", an id that stays ASCII) as a
/// screen sets them: the turn's minus the minus sign U+2212, and no sign on a zero turn.
fn walk_features(features: &str) -> String {
    features.replace('-', "−").replace("+0°", "0°")
}

/// Menu label of a pose-blend method.
fn method_label(m: PoseBlend) -> &'static str {
    m.label().get()
}

/// Readout label of a method.
fn method_short(m: PoseBlend) -> &'static str {
    match m {
        PoseBlend::Nlerp => TEXT.short_nlerp,
        PoseBlend::LogSpace => TEXT.short_log_space,
        PoseBlend::Karcher => TEXT.short_karcher,
        PoseBlend::NaiveEuler => TEXT.short_naive,
    }
    .get()
}

/// The readout id part of a method (never translated).
fn method_id(m: PoseBlend) -> &'static str {
    match m {
        PoseBlend::Nlerp => "nlerp",
        PoseBlend::LogSpace => "quat+expmap",
        PoseBlend::Karcher => "Karcher",
        PoseBlend::NaiveEuler => "naive Euler",
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::anim::blend_space::PlaneAxes;

    /// The canvas's axis titles come from the table; the library names its axes too (for its
    /// own users): the English must agree.
    #[test]
    fn the_axis_titles_in_the_table_are_the_library_ones() {
        assert_eq!(TEXT.x_axis.en, PlaneAxes::X_LABEL);
        assert_eq!(TEXT.y_axis.en, PlaneAxes::Y_LABEL);
    }

    #[test]
    fn built_in_sequences_are_named_in_the_current_language() {
        crate::text::set_lang(crate::text::Lang::Ja);
        assert_eq!(sequence_label("walk 1.4 m/s +60°/s"), "歩行 1.4 m/s +60°/s");
        assert_eq!(BlendSpaceDemo::short_label("dance"), "ダンス");
        assert_eq!(
            BlendSpaceDemo::short_label("walk 1.4 m/s +60°/s"),
            "1.4 +60°"
        );
        assert_eq!(sequence_label("my clip"), "my clip");
        assert_eq!(
            BlendSpaceDemo::short_label("walk 0.7 m/s -60°/s"),
            "0.7 −60°"
        );
        crate::text::set_lang(crate::text::Lang::En);
        assert_eq!(sequence_label("walk 0.7 m/s -60°/s"), "walk 0.7 m/s −60°/s");
        assert_eq!(BlendSpaceDemo::short_label("walk 1.4 m/s +0°/s"), "1.4 0°");
        assert_eq!(sequence_label("walk 1.4 m/s +60°/s"), "walk 1.4 m/s +60°/s");
    }
}
