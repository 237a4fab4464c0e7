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

use super::{Demo, DemoKey, Shared};
use crate::anim::blend_space::{
    BlendSpace, Features, FootSliding, MethodDeviation, PlaneAxes, Playback, PoseBlend,
    WeightScheme, turning_pair,
};
use crate::anim::fk;
use crate::mocap::PoseRef;
use crate::render::{
    DrawData, Ray,
    draw::{EULER_RED, EXPMAP_WHITE},
};
use crate::rotation::{Axis, EulerConvention};
use crate::ui::readouts::slug;
use crate::ui::{FCurvePanel, Readout, Timeline};
use egui::{Color32, Pos2, Rect, Sense, Stroke, pos2, vec2};
use glam::{DQuat, DVec2, Vec2, Vec3};
use std::f64::consts::TAU;

/// The pose-blend methods the white character can use (the naive one is the red baseline).
const METHODS: [PoseBlend; 3] = [PoseBlend::Nlerp, PoseBlend::LogSpace, PoseBlend::Karcher];
/// Least time between two recomputations of the cycle readouts while the weights change.
pub const ANALYSIS_INTERVAL_SECS: f64 = 0.25;
/// Phases sampled for the F-curves and the cycle's largest deviation.
const CYCLE_SAMPLES: usize = 48;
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
            Preset::BuiltIn => "walks + dance + jump",
            Preset::TurningPair => "turning pair (T)",
        }
    }

    /// The blend space of this preset. Both are built from constant, built-in data.
    fn build(self) -> Result<BlendSpace, String> {
        match self {
            Preset::BuiltIn => BlendSpace::builtin().map_err(|e| e.to_string()),
            Preset::TurningPair => {
                let pair = turning_pair().map_err(|e| e.to_string())?;
                BlendSpace::new(pair).map_err(|e| e.to_string())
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

/// What a drag on the canvas moves.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Drag {
    Blend,
    Sequence(usize),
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

/// The heatmap texture and what it shows.
struct Heatmap {
    key: (WeightScheme, usize, u64),
    texture: egui::TextureHandle,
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
    heatmap: Option<Heatmap>,
    drag: Option<Drag>,
    error: Option<String>,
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
            heatmap: None,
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
        self.parents = skeleton
            .joints
            .iter()
            .map(|j| j.parent)
            .chain(skeleton.end_sites.iter().map(|e| Some(e.parent)))
            .collect();
        self.body_height = skeleton.body_height();
        self.joint_radius = self.body_height * 0.012;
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
        let mut cycle_max: Vec<MethodDeviation> = Vec::new();
        let mut curve = Vec::with_capacity(CYCLE_SAMPLES + 1);
        for k in 0..=CYCLE_SAMPLES {
            let phase = k as f64 / CYCLE_SAMPLES as f64;
            if let Ok(blend) = self.space.sample(w, phase, self.method)
                && let Some(q) = blend.pose.rotations.get(self.selected)
            {
                curve.push(q.as_dquat());
            }
            if k == CYCLE_SAMPLES {
                break; // phase 1 is phase 0 again; sampled only to close the curve
            }
            for d in self.space.deviations(w, phase).unwrap_or_default() {
                match cycle_max.iter_mut().find(|m| m.method == d.method) {
                    Some(m) if m.max_deg >= d.max_deg => {}
                    Some(m) => *m = d,
                    None => cycle_max.push(d),
                }
            }
        }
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

    /// Short label of a sequence on the canvas: "1.4 +60" for a walk, else its name.
    fn short_label(name: &str) -> String {
        match name.strip_prefix("walk ") {
            Some(rest) => rest.replace(" m/s", "").replace("°/s", "°"),
            None => name.to_string(),
        }
    }

    /// The plane canvas: heatmap, triangulation, hull, points, the blend point, axes.
    fn plane_ui(&mut self, ui: &mut egui::Ui) {
        let width = ui.available_width().max(120.0);
        let (response, painter) =
            ui.allocate_painter(vec2(width, width * 0.86), Sense::click_and_drag());
        let plot = Rect::from_min_max(
            response.rect.min + vec2(30.0, 16.0),
            response.rect.max - vec2(6.0, 28.0),
        );
        let (lo, hi) = self.view;
        let to_screen = |p: DVec2| {
            let u = (p - lo) / (hi - lo);
            pos2(
                plot.min.x + u.x as f32 * plot.width(),
                plot.max.y - u.y as f32 * plot.height(),
            )
        };
        let to_plane = |s: Pos2| {
            let u = DVec2::new(
                f64::from((s.x - plot.min.x) / plot.width()),
                f64::from((plot.max.y - s.y) / plot.height()),
            );
            (lo + u * (hi - lo)).clamp(lo, hi)
        };

        self.heatmap_texture(ui.ctx());
        if let Some(h) = &self.heatmap {
            let uv = Rect::from_min_max(pos2(0.0, 0.0), pos2(1.0, 1.0));
            painter.image(h.texture.id(), plot, uv, Color32::WHITE);
        }
        let layout = self.space.layout();
        let points: Vec<Pos2> = layout.points().iter().map(|&p| to_screen(p)).collect();
        let edge = Stroke::new(1.0, Color32::from_white_alpha(70));
        if self.scheme == WeightScheme::Barycentric {
            for [a, b, c] in layout.triangles() {
                for (i, j) in [(a, b), (b, c), (c, a)] {
                    painter.line_segment([points[i], points[j]], edge);
                }
            }
        }
        let hull: Vec<Pos2> = layout.hull().iter().map(|&i| points[i]).collect();
        let hull_stroke = Stroke::new(1.5, Color32::from_white_alpha(150));
        if hull.len() > 2 {
            painter.add(egui::Shape::closed_line(hull, hull_stroke));
        } else {
            painter.line(hull, hull_stroke);
        }
        if self.animate {
            let path: Vec<Pos2> = (0..=64)
                .map(|k| to_screen(self.preset.path(&self.space, f64::from(k) * 0.25)))
                .collect();
            painter.line(path, Stroke::new(1.0, Color32::from_rgb(255, 190, 40)));
        }
        let font = egui::FontId::proportional(10.5);
        for (i, (s, &p)) in self.space.sequences().iter().zip(&points).enumerate() {
            let w = self.weights.get(i).copied().unwrap_or(0.0) as f32;
            if w > 0.0 {
                painter.circle_filled(p, 4.0 + 9.0 * w, Color32::from_white_alpha(60));
            }
            let picked = i == self.heat_sequence;
            let fill = if picked {
                Color32::from_rgb(255, 190, 40)
            } else {
                Color32::from_gray(230)
            };
            painter.circle_filled(p, 4.0, fill);
            painter.circle_stroke(p, 4.0, Stroke::new(1.0, Color32::BLACK));
            // Centred under the point: neighbours on a row do not overlap, edges stay on.
            painter.text(
                p + vec2(0.0, 5.0),
                egui::Align2::CENTER_TOP,
                Self::short_label(&s.name),
                font.clone(),
                fill,
            );
        }
        let b = to_screen(self.point);
        painter.circle_stroke(b, 7.0, Stroke::new(2.5, Color32::BLACK));
        painter.circle_stroke(b, 7.0, Stroke::new(1.5, Color32::from_rgb(255, 80, 60)));
        painter.line_segment(
            [b - vec2(10.0, 0.0), b + vec2(10.0, 0.0)],
            Stroke::new(1.5, Color32::from_rgb(255, 80, 60)),
        );
        painter.line_segment(
            [b - vec2(0.0, 10.0), b + vec2(0.0, 10.0)],
            Stroke::new(1.5, Color32::from_rgb(255, 80, 60)),
        );
        self.axes_ui(&painter, plot);

        // Interaction: a drag starting on a sequence point moves it, else the blend point.
        let nearest = |s: Pos2| {
            points
                .iter()
                .enumerate()
                .map(|(i, p)| (i, p.distance(s)))
                .filter(|&(_, d)| d <= PICK_PX)
                .min_by(|a, b| a.1.total_cmp(&b.1))
                .map(|(i, _)| i)
        };
        if response.drag_started()
            && let Some(origin) = ui.input(|i| i.pointer.press_origin())
        {
            self.drag = Some(match nearest(origin) {
                Some(i) => {
                    self.heat_sequence = i;
                    Drag::Sequence(i)
                }
                None => Drag::Blend,
            });
        }
        if let (Some(drag), Some(pos)) = (self.drag, response.interact_pointer_pos())
            && response.dragged()
        {
            match drag {
                Drag::Blend => {
                    self.animate = false;
                    self.point = to_plane(pos);
                }
                Drag::Sequence(i) => {
                    // Refused onto another point: then the point stays where it was.
                    if self.space.move_point(i, to_plane(pos)).is_ok() {
                        self.layout_generation += 1;
                    }
                }
            }
        }
        if response.drag_stopped() {
            self.drag = None;
        }
        if response.clicked()
            && let Some(pos) = response.interact_pointer_pos()
        {
            match nearest(pos) {
                Some(i) => self.heat_sequence = i,
                None => {
                    self.animate = false;
                    self.point = to_plane(pos);
                }
            }
        }
    }

    /// Tick labels in feature units on both axes, and the axis titles.
    fn axes_ui(&self, painter: &egui::Painter, plot: Rect) {
        let (lo, hi) = self.view;
        let axes = self.space.axes();
        let (f_lo, f_hi) = (axes.features_at(lo), axes.features_at(hi));
        let text = Color32::from_gray(190);
        let font = egui::FontId::proportional(10.0);
        let ticks = |a: f64, b: f64| {
            let step = nice_step((b - a) / 4.0);
            let first = (a / step).ceil() as i64;
            let last = (b / step).floor() as i64;
            (first..=last).map(move |k| k as f64 * step)
        };
        for v in ticks(f_lo.mean_speed_mps, f_hi.mean_speed_mps) {
            let u = (v - f_lo.mean_speed_mps) / (f_hi.mean_speed_mps - f_lo.mean_speed_mps);
            let x = plot.min.x + u as f32 * plot.width();
            painter.line_segment(
                [pos2(x, plot.max.y), pos2(x, plot.max.y + 3.0)],
                Stroke::new(1.0, text),
            );
            painter.text(
                pos2(x, plot.max.y + 3.0),
                egui::Align2::CENTER_TOP,
                format!("{v:.1}"),
                font.clone(),
                text,
            );
        }
        let (t_lo, t_hi) = (f_lo.turn_rate_deg_per_sec, f_hi.turn_rate_deg_per_sec);
        for v in ticks(t_lo, t_hi) {
            let u = (v - t_lo) / (t_hi - t_lo);
            let y = plot.max.y - u as f32 * plot.height();
            painter.line_segment(
                [pos2(plot.min.x - 3.0, y), pos2(plot.min.x, y)],
                Stroke::new(1.0, text),
            );
            painter.text(
                pos2(plot.min.x - 4.0, y),
                egui::Align2::RIGHT_CENTER,
                format!("{v:+.0}"),
                font.clone(),
                text,
            );
        }
        painter.text(
            pos2(plot.center().x, plot.max.y + 15.0),
            egui::Align2::CENTER_TOP,
            PlaneAxes::X_LABEL,
            font.clone(),
            text,
        );
        painter.text(
            plot.left_top() - vec2(26.0, 3.0),
            egui::Align2::LEFT_BOTTOM,
            PlaneAxes::Y_LABEL,
            font,
            text,
        );
        painter.rect_stroke(
            plot,
            0.0,
            Stroke::new(1.0, Color32::from_gray(90)),
            egui::StrokeKind::Inside,
        );
    }

    /// (Re)builds the heatmap texture when the scheme, the picked sequence or the layout
    /// changed.
    fn heatmap_texture(&mut self, ctx: &egui::Context) {
        let key = (self.scheme, self.heat_sequence, self.layout_generation);
        if self.heatmap.as_ref().is_some_and(|h| h.key == key) {
            return;
        }
        let (lo, hi) = self.view;
        let grid = self.space.layout().weight_grid(
            self.scheme,
            self.heat_sequence,
            lo,
            hi,
            HEATMAP_CELLS,
            HEATMAP_CELLS,
        );
        // Grid row 0 is the plane's bottom; image row 0 is the top.
        let pixels = (0..grid.ny)
            .rev()
            .flat_map(|row| (0..grid.nx).map(move |col| (row, col)))
            .map(|(row, col)| heat_colour(grid.values[row * grid.nx + col]))
            .collect();
        let image = egui::ColorImage::new([grid.nx, grid.ny], pixels);
        let options = egui::TextureOptions::LINEAR;
        match &mut self.heatmap {
            Some(h) => {
                h.texture.set(image, options);
                h.key = key;
            }
            None => {
                self.heatmap = Some(Heatmap {
                    key,
                    texture: ctx.load_texture("blend heatmap", image, options),
                });
            }
        }
    }
}

/// The bounding box of `points` padded by 12% of its size (at least 0.1 plane units) on each
/// side.
fn padded_bounds(points: &[DVec2]) -> (DVec2, DVec2) {
    let lo = points.iter().copied().fold(DVec2::INFINITY, DVec2::min);
    let hi = points.iter().copied().fold(DVec2::NEG_INFINITY, DVec2::max);
    let pad = ((hi - lo) * 0.12).max(DVec2::splat(0.1));
    (lo - pad, hi + pad)
}

/// 1, 2 or 5 times a power of ten, the nearest at or above `raw` (for tick spacing).
fn nice_step(raw: f64) -> f64 {
    if !(raw.is_finite() && raw > 0.0) {
        return 1.0;
    }
    let base = 10f64.powf(raw.log10().floor());
    [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|m| m * base)
        .find(|&s| s >= raw)
        .unwrap_or(10.0 * base)
}

/// A dark-blue → teal → yellow ramp for a weight in [0, 1].
fn heat_colour(w: f32) -> Color32 {
    const STOPS: [[f32; 3]; 3] = [
        [18.0, 22.0, 40.0],
        [20.0, 120.0, 130.0],
        [250.0, 215.0, 70.0],
    ];
    let x = w.clamp(0.0, 1.0) * 2.0;
    let k = (x.floor() as usize).min(1);
    let t = x - k as f32;
    let c = |i: usize| (STOPS[k][i] + (STOPS[k + 1][i] - STOPS[k][i]) * t) as u8;
    Color32::from_rgb(c(0), c(1), c(2))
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
            let view = PoseRef {
                translations: &pose.translations,
                rotations: &pose.rotations,
            };
            fk::world_positions(skeleton, view)
        };
        match self
            .playback
            .advance(&self.space, &self.weights, self.method, dt)
        {
            Ok(pose) => self.positions = world(pose),
            Err(e) => self.error = Some(e.to_string()),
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
        ui.heading("Blend space");
        self.plane_ui(ui);
        ui.label("Drag the blend point (or a sequence); click a sequence for its heatmap.");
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
                .small_button("reset")
                .on_hover_text("points home, blend point to its start")
                .clicked()
            {
                self.load(self.preset);
            }
        });
        let before = (self.scheme, self.method, self.selected);
        egui::ComboBox::from_label("weights")
            .selected_text(self.scheme.name())
            .show_ui(ui, |ui| {
                for s in WeightScheme::ALL {
                    ui.selectable_value(&mut self.scheme, s, s.name());
                }
            });
        let names: Vec<String> = self
            .space
            .sequences()
            .iter()
            .map(|s| s.name.clone())
            .collect();
        egui::ComboBox::from_label("heatmap")
            .selected_text(names.get(self.heat_sequence).cloned().unwrap_or_default())
            .show_ui(ui, |ui| {
                for (i, name) in names.iter().enumerate() {
                    ui.selectable_value(&mut self.heat_sequence, i, name);
                }
            });
        egui::ComboBox::from_label("pose blend")
            .selected_text(method_label(self.method))
            .show_ui(ui, |ui| {
                for m in METHODS {
                    ui.selectable_value(&mut self.method, m, method_label(m));
                }
            });
        let joints: Vec<String> = self.space.sequences()[0]
            .motion
            .skeleton
            .joints
            .iter()
            .map(|j| j.name.clone())
            .collect();
        egui::ComboBox::from_label("F-curves of")
            .selected_text(joints.get(self.selected).cloned().unwrap_or_default())
            .height(300.0)
            .show_ui(ui, |ui| {
                for (i, name) in joints.iter().enumerate() {
                    ui.selectable_value(&mut self.selected, i, name);
                }
            });
        if before != (self.scheme, self.method, self.selected) {
            self.update(0.0);
            self.refresh_analysis();
        }
        ui.checkbox(&mut self.animate, "move the blend point along a path (P)");
        let naive = if shared.representation.shows_euler() {
            "red: naive blend of raw Euler channels (E hides it)"
        } else {
            "red naive Euler blend hidden: E shows it"
        };
        ui.label(format!("white: {}; {naive}", method_label(self.method)));
        ui.checkbox(&mut self.naive_overlaid, "red overlaid (else beside)");
        let alignment = if self.space.aligned_by_contacts() {
            "foot contacts"
        } else {
            "normalised time"
        };
        ui.label(format!(
            "Shared phase aligned by {alignment}; root motion blended as velocities. \
             Δ = largest per-joint angle from the Karcher mean."
        ));
        if let Some(e) = &self.error {
            ui.colored_label(Color32::from_rgb(255, 120, 100), e);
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
            format!("{name} · blended rotation over one cycle, relative to the heading")
        } else {
            format!("{name} · blended local rotation over one cycle")
        };
        let curve = self.analysis.curve.clone();
        let dt = self.analysis.cycle_secs / CYCLE_SAMPLES as f64;
        let playhead = self.playback.phase * self.analysis.cycle_secs;
        self.curves.ui(
            ui,
            &title,
            shared.representation,
            self.analysis.generation,
            dt,
            || curve,
            playhead,
        );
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
                let [r, g, b, _] = EULER_RED;
                (Vec3::ZERO, [r, g, b, 0.45])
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
        draw.polyline(&trail, [1.0, 0.75, 0.1, 1.0], 2.0);
    }

    fn readouts(&self) -> Vec<Readout> {
        let mut out = Vec::new();
        for d in &self.deviations {
            out.push(Readout::quantity(
                format!("delta-{}-now", slug(method_short(d.method))),
                format!("Δ {} now", method_short(d.method)),
                d.max_deg,
                "°",
            ));
        }
        for d in &self.analysis.cycle_max {
            out.push(Readout::quantity(
                format!("delta-{}-cycle-max", slug(method_short(d.method))),
                format!("Δ {} cycle max", method_short(d.method)),
                d.max_deg,
                "°",
            ));
        }
        if let Some(s) = self.analysis.sliding {
            out.push(Readout::quantity(
                "foot-sliding-mean",
                "foot sliding/contact, mean",
                s.mean_cm_per_contact,
                "cm",
            ));
            out.push(Readout::quantity(
                "foot-sliding-max",
                "foot sliding/contact, max",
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
                format!("weight {}", Self::short_label(name)),
                w,
                "",
            ));
        }
        out.push(Readout::quantity("phase", "phase", self.playback.phase, ""));
        out
    }

    fn timeline(&mut self) -> Option<&mut Timeline> {
        Some(&mut self.timeline)
    }

    fn keys(&self) -> &'static [DemoKey] {
        &[
            DemoKey {
                keys: &[egui::Key::T],
                does: "the turning pair",
            },
            DemoKey {
                keys: &[egui::Key::P],
                does: "move the blend point along a path",
            },
        ]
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

/// Menu label of a pose-blend method.
fn method_label(m: PoseBlend) -> &'static str {
    match m {
        PoseBlend::LogSpace => "quaternion + expmap (talk)",
        other => other.name(),
    }
}

/// Readout label of a method.
fn method_short(m: PoseBlend) -> &'static str {
    match m {
        PoseBlend::Nlerp => "nlerp",
        PoseBlend::LogSpace => "quat+expmap",
        PoseBlend::Karcher => "Karcher",
        PoseBlend::NaiveEuler => "naive Euler",
    }
}
