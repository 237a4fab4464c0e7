//! `orientation`: orientation vs rotation. An orientation is a pose (bounded: one pose, many
//! values: +180° and −180°); a rotation is a motion (unbounded: 180° and 540° end in the same
//! pose but are different rotations).
//!
//! Right: a 2D unit-circle view of two angles A and B about the vertical, each drawn as a spiral
//! (the rotation, one ring per turn) ending at a dot on the circle (the orientation). The 3D view
//! shows the same two bunnies turning through A and B, and in the middle a bunny spinning
//! 2.5 turns about a tilted axis. Bottom: that spin's curves, Euler raw vs unwrapped and rotation
//! vector raw vs unwrapped (the shared F-curve panel, E switches), beside its quaternion
//! components with and without hemisphere continuity. The readouts give each curve's largest
//! step between samples: the jumps are what "raw" means.

use super::demo::{Demo, DemoKey, Entry, Kind, Shared};
use super::scene::CENTRE;
use super::script::{Act, Script, at};
use crate::claims::ids;
use crate::mocap::procedural::Builtin;
use crate::readout::Readout;
use crate::render::DrawData;
use crate::rotation::quat::{angle_between, canonical, unwrap_hemispheres};
use crate::rotation::{Axis, EulerConvention};
use crate::text::Tr;
use crate::ui::axes::Readable;
use crate::ui::fcurves::ShowRecorded;
use crate::ui::fcurves::{Curves, Series, draw_series};
use crate::ui::palette::{self, CURVE_COLORS, PAIR_CYAN, PAIR_ORANGE, SELECTED};
use crate::ui::palette::{BUNNY, egui_color};
use crate::ui::placed;
use crate::ui::widgets::fitted_slider;
use crate::ui::{FCurvePanel, Timeline};
use egui_plot::{Plot, PlotPoint};
use glam::{DQuat, DVec3, Vec3};

crate::text::table! {
    /// The `orientation` demo's strings (crate::text).
    pub(crate) TEXT: Strings {
        title: "Orientation vs rotation", "姿勢と回転";
        claim: "An orientation is a pose, a rotation is a motion: +180° and −180° are one orientation but two different rotations.",
            "姿勢はポーズ、回転は動き: +180° と −180° は同じ姿勢だが、異なる 2 つの回転。";
        speaker_notes: "Point at the headline: the orientations are 0° apart while the rotations differ by 360°. Analogy: position and displacement. orientation + orientation is undefined.",
            "見出しを示す: 2 つの姿勢の差は 0° だが、回転は 360° 異なる。たとえ: 位置と変位。姿勢 + 姿勢は定義されない。";
        key_next_pair: "next pair of angles", "次の角度の組";
        heading: "Orientation vs rotation", "姿勢と回転";
        intro: "Orientation: a pose (one dot on the circle). Rotation: a motion (the spiral, one ring per turn).",
            "姿勢: ポーズ (円上の 1 つの点)。回転: 動き (らせん、1 回転ごとに 1 周)。";
        preset_one_orientation: "+180° vs −180°: one orientation", "+180° と −180°: 同じ姿勢";
        preset_two_rotations: "180° vs 540°: different rotations", "180° と 540°: 異なる回転";
        middle_bunny: "Middle bunny: 2.5 turns about a tilted axis. Its curves below: raw (each sample on its own, an orientation) jump; unwrapped / continuous they are the rotation.",
            "中央のバニー: 傾いた軸まわりに 2.5 回転。下はそのカーブです: 生の値 (サンプルごとに個別、つまり姿勢) は跳び、アンラップ / 連続にすると回転になります。";
        spinning_bunny: "spinning bunny", "回転するバニー";
        quaternion: "quaternion", "クォータニオン";
        continuity: "hemisphere continuity", "半球の連続性";
        continuity_hover: "off: each sample canonical (w ≥ 0), as read from a matrix; on: q or −q, whichever is nearer the last",
            "オフ: 各サンプルを標準形 (w ≥ 0) に (行列から読んだ値と同じ); オン: q と −q のうち直前に近いほう";
        orientations_apart: "A, B as orientations: apart", "姿勢としての A と B の差";
        rotations_differ: "A, B as rotations: differ by", "回転としての A と B の差";
        spin_so_far: "spin so far (rotation)", "ここまでの回転量";
        step_euler_raw: "largest step: Euler raw", "最大の変化: オイラー角 (生)";
        step_euler_unwrapped: "largest step: Euler unwrapped", "最大の変化: オイラー角 (アンラップ)";
        step_rotvec_raw: "largest step: rotvec raw", "最大の変化: 回転ベクトル (生)";
        step_rotvec_unwrapped: "largest step: rotvec unwrapped", "最大の変化: 回転ベクトル (アンラップ)";
        step_quat_canonical: "largest step: quat canonical", "最大の変化: クォータニオン (標準形)";
        step_quat_continuous: "largest step: quat continuous", "最大の変化: クォータニオン (連続)";
    }
}

/// The orientation demo in the talk's registry.
pub const ENTRY: Entry = Entry {
    id: "orientation",
    title: TEXT.title,
    kind: Kind::Demo { claim: TEXT.claim },
    notes: TEXT.speaker_notes,
    minutes: 3.0,
    claims: &[ids::GIMBAL_LOCK],
    clip: Builtin::Dance,
    keys: KEYS,
    script: SCRIPT,
    build: || Box::new(OrientationDemo::new()),
    strings: || TEXT.entries(),
};
/// The performance: the first pair, then P for the second (the two presets).
const SCRIPT: Script = Script {
    secs: 14.0,
    steps: &[at(6.0, Act::Key(egui::Key::P))],
};

/// The keys this demo takes.
const KEYS: &[DemoKey] = &[DemoKey::new(&[egui::Key::P], TEXT.key_next_pair)];

/// Length of the spin.
const PERIOD_SECS: f64 = 6.0;
/// Samples per second of the curves.
const SAMPLES_PER_SEC: f64 = 60.0;
/// Turns of the spin over [`PERIOD_SECS`].
const SPIN_TURNS: f64 = 2.5;
/// Time the A and B bunnies take to turn through their angles.
const TURN_SECS: f64 = 1.5;
/// Where the A and B bunnies stand.
const A_POS: Vec3 = Vec3::new(-2.6, 1.2, 0.0);
const B_POS: Vec3 = Vec3::new(2.6, 1.2, 0.0);
/// Colours of A and B (linear), in 3D and 2D.
const A_COLOR: [f32; 4] = PAIR_ORANGE;
const B_COLOR: [f32; 4] = PAIR_CYAN;
/// Below this width (points) the quaternion plot goes under the F-curves, not beside them.
const SIDE_BY_SIDE_MIN: f32 = 420.0;
/// The Euler convention the curves open in.
const XYZ: EulerConvention = EulerConvention::intrinsic([Axis::X, Axis::Y, Axis::Z]);

/// The spin axis (tilted so that all three Euler curves move).
fn spin_axis() -> DVec3 {
    DVec3::new(0.35, 1.0, 0.25).normalize()
}

/// The spin at phase `u` in [0, 1].
fn spin(u: f64) -> DQuat {
    DQuat::from_axis_angle(spin_axis(), u * SPIN_TURNS * std::f64::consts::TAU)
}

/// The two comparisons the talk makes (degrees).
pub const PRESETS: [(Tr, f64, f64); 2] = [
    (TEXT.preset_one_orientation, 180.0, -180.0),
    (TEXT.preset_two_rotations, 180.0, 540.0),
];

/// Largest step between consecutive samples over all components.
fn largest_step(values: impl Iterator<Item = [f64; 4]> + Clone) -> f64 {
    values
        .clone()
        .zip(values.skip(1))
        .map(|(a, b)| (0..4).map(|k| (a[k] - b[k]).abs()).fold(0.0, f64::max))
        .fold(0.0, f64::max)
}

/// Largest steps of the spin's curves, per convention.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Steps {
    convention: EulerConvention,
    euler_raw_deg: f64,
    euler_unwrapped_deg: f64,
    rotvec_raw_deg: f64,
    rotvec_unwrapped_deg: f64,
    quat_canonical: f64,
    quat_continuous: f64,
}

/// The spin's samples over one period.
fn samples() -> Vec<DQuat> {
    let n = (PERIOD_SECS * SAMPLES_PER_SEC) as usize;
    (0..=n).map(|i| spin(i as f64 / n as f64)).collect()
}

/// The quaternions as plotted: each canonical (w ≥ 0, as extracted from a matrix), or made
/// continuous with [`unwrap_hemispheres`].
fn plotted_quats(continuous: bool) -> Vec<DQuat> {
    let mut qs: Vec<DQuat> = samples().into_iter().map(canonical).collect();
    if continuous {
        unwrap_hemispheres(&mut qs);
    }
    qs
}

impl Steps {
    fn new(convention: EulerConvention) -> Self {
        let qs = samples();
        let dt = 1.0 / SAMPLES_PER_SEC;
        let raw = Curves::new(&qs, dt, convention, false);
        let unwrapped = Curves::new(&qs, dt, convention, true);
        let v3 = |v: &[DVec3]| v.iter().map(|v| [v.x, v.y, v.z, 0.0]).collect::<Vec<_>>();
        let q4 = |c: bool| {
            plotted_quats(c)
                .iter()
                .map(|q| q.to_array())
                .collect::<Vec<_>>()
        };
        Self {
            convention,
            euler_raw_deg: largest_step(v3(&raw.euler_deg).into_iter()),
            euler_unwrapped_deg: largest_step(v3(&unwrapped.euler_deg).into_iter()),
            rotvec_raw_deg: largest_step(v3(&raw.rotvec_deg).into_iter()),
            rotvec_unwrapped_deg: largest_step(v3(&unwrapped.rotvec_deg).into_iter()),
            quat_canonical: largest_step(q4(false).into_iter()),
            quat_continuous: largest_step(q4(true).into_iter()),
        }
    }
}

/// The orientation-vs-rotation demo.
pub struct OrientationDemo {
    /// The two angles of the circle view, degrees (unbounded: they are rotations).
    a_deg: f64,
    b_deg: f64,
    timeline: Timeline,
    curves: FCurvePanel,
    continuous: bool,
    steps: Steps,
}

impl Default for OrientationDemo {
    fn default() -> Self {
        Self::new()
    }
}

impl OrientationDemo {
    /// Opens on +180° vs −180°, raw curves.
    pub fn new() -> Self {
        Self {
            a_deg: PRESETS[0].1,
            b_deg: PRESETS[0].2,
            timeline: Timeline::new(PERIOD_SECS as f32),
            curves: FCurvePanel::new(XYZ, false),
            continuous: false,
            steps: Steps::new(XYZ),
        }
    }

    /// Sets A and B (degrees), as the sliders and presets do.
    pub fn set_angles(&mut self, a_deg: f64, b_deg: f64) {
        self.a_deg = a_deg;
        self.b_deg = b_deg;
    }

    /// How far A and B have turned at the playhead: they turn during the first
    /// [`TURN_SECS`] and then hold, so most of the loop shows where they ended.
    fn progress(&self) -> f64 {
        (f64::from(self.timeline.time_secs) / TURN_SECS).min(1.0)
    }

    fn circle_ui(&mut self, ui: &mut egui::Ui) {
        let size = ui.available_width().min(220.0);
        let (response, painter) = ui.allocate_painter(egui::vec2(size, size), egui::Sense::hover());
        let rect = response.rect;
        let c = rect.center();
        let r = size * 0.45;
        painter.circle_stroke(c, r, egui::Stroke::new(1.5, palette::FIGURE_STROKE));
        painter.line_segment(
            [c, c + egui::vec2(r * 1.05, 0.0)],
            egui::Stroke::new(1.0, palette::FIGURE_GUIDE),
        );
        painter.text(
            c + egui::vec2(r * 1.05, -8.0),
            egui::Align2::RIGHT_BOTTOM,
            "0°",
            egui::TextStyle::Body.resolve(ui.style()),
            palette::FIGURE_STROKE,
        );
        for (deg, color, name) in [(self.a_deg, A_COLOR, "A"), (self.b_deg, B_COLOR, "B")] {
            let color = egui_color(color);
            // The rotation: a spiral from 0° to the angle, one ring further out per turn.
            let steps = ((deg.abs() / 3.0).ceil() as usize).max(2);
            let points: Vec<egui::Pos2> = (0..=steps)
                .map(|i| {
                    let phi = deg * i as f64 / steps as f64;
                    let rr = r * (0.25 + 0.22 * (phi.abs() / 360.0)) as f32;
                    let (s, co) = phi.to_radians().sin_cos();
                    c + egui::vec2(co as f32 * rr, -s as f32 * rr)
                })
                .collect();
            painter.add(egui::Shape::line(
                points.clone(),
                egui::Stroke::new(2.5, color),
            ));
            // The orientation: where it ends on the circle.
            let (s, co) = deg.to_radians().sin_cos();
            let dot = c + egui::vec2(co as f32 * r, -s as f32 * r);
            if let Some(&end) = points.last() {
                painter.line_segment([end, dot], egui::Stroke::new(1.0, color));
            }
            painter.circle_filled(dot, 7.0, color);
            painter.text(
                dot + egui::vec2(10.0, if name == "A" { -10.0 } else { 10.0 }),
                egui::Align2::LEFT_CENTER,
                format!("{name} = {}°", crate::readout::format_number(deg.round())),
                egui::TextStyle::Body.resolve(ui.style()),
                color,
            );
        }
    }

    /// The spin's F-curves (two thirds of the width) beside its quaternion components, or
    /// above them where the panel is narrow (it scrolls then).
    fn plots_ui(&mut self, ui: &mut egui::Ui, shared: &Shared) {
        let (width, height) = (ui.available_width(), ui.available_height());
        let spacing = ui.spacing().item_spacing.x;
        let side_by_side = width >= SIDE_BY_SIDE_MIN;
        let curves_width = if side_by_side { width * 0.66 } else { width };
        if side_by_side {
            ui.horizontal(|ui| {
                let used = self.curves_ui(ui, shared, [curves_width, height]);
                let rest = (width - used - spacing).max(16.0);
                placed::scope(ui, "plot: quaternion", |ui| {
                    ui.set_width(rest);
                    ui.set_height(height);
                    self.quaternion_plot(ui);
                });
            });
        } else {
            self.curves_ui(ui, shared, [curves_width, height]);
            placed::scope(ui, "plot: quaternion", |ui| {
                ui.set_width(width);
                ui.set_height(height);
                self.quaternion_plot(ui);
            });
        }
    }

    /// The spin's F-curve panel in `size`; returns the width it took.
    fn curves_ui(&mut self, ui: &mut egui::Ui, shared: &Shared, size: [f32; 2]) -> f32 {
        ui.vertical(|ui| {
            ui.set_width(size[0]);
            ui.set_height(size[1]);
            self.curves.ui(
                ui,
                TEXT.spinning_bunny.get(),
                shared.representation,
                0,
                1.0 / SAMPLES_PER_SEC,
                samples,
                f64::from(self.timeline.time_secs),
            );
        })
        .response
        .rect
        .width()
    }

    fn quaternion_plot(&mut self, ui: &mut egui::Ui) {
        ui.horizontal_wrapped(|ui| {
            crate::ui::wrap::strong(ui, TEXT.quaternion.get());
            ui.checkbox(&mut self.continuous, TEXT.continuity.get())
                .on_hover_text(TEXT.continuity_hover.get());
        });
        let qs = plotted_quats(self.continuous);
        let dt = 1.0 / SAMPLES_PER_SEC;
        let names = ["x", "y", "z", "w"];
        let points: [Vec<PlotPoint>; 4] = [0, 1, 2, 3].map(|k| {
            qs.iter()
                .enumerate()
                .map(|(i, q)| PlotPoint::new(i as f64 * dt, q.to_array()[k]))
                .collect()
        });
        let series: Vec<Series> = (0..4)
            .map(|k| Series {
                label: names[k],
                color: CURVE_COLORS[k],
                points: &points[k],
            })
            .collect();
        let playhead = f64::from(self.timeline.time_secs);
        // The header row above is this plot's caption (it may wrap to two lines); under it
        // the key: x, y, z, w coloured as the axes of the F-curves beside it.
        let keys: Vec<(&str, egui::Color32)> = series.iter().map(|s| (s.label, s.color)).collect();
        crate::ui::fcurves::caption_keyed(ui, "", &keys);
        let size = ui.available_size().max(egui::Vec2::splat(16.0));
        let plot = Plot::new("orientation quaternion")
            .width(size.x)
            .height(size.y)
            .min_size(egui::Vec2::splat(16.0))
            .readable_axes(ui, "", "");
        plot.include_y(-1.0)
            .include_y(1.0)
            .allow_scroll(false)
            .show_as(
                ui,
                "orientation quaternion",
                TEXT.quaternion.get(),
                |plot| draw_series(plot, &series, 1.5, Some(playhead)),
            );
    }
}

impl Demo for OrientationDemo {
    fn update(&mut self, dt_secs: f32) {
        self.timeline.advance(dt_secs);
        if self.steps.convention != self.curves.convention {
            self.steps = Steps::new(self.curves.convention);
        }
    }

    fn ui(&mut self, ui: &mut egui::Ui, _shared: &Shared) {
        crate::ui::wrap::heading(ui, TEXT.heading.get());
        crate::ui::wrap::rich(ui, TEXT.intro.get());
        for (name, a, b) in PRESETS {
            if ui
                .selectable_label(self.a_deg == a && self.b_deg == b, name.get())
                .clicked()
            {
                self.set_angles(a, b);
            }
        }
        for (name, deg) in [("A", &mut self.a_deg), ("B", &mut self.b_deg)] {
            fitted_slider(
                ui,
                egui::Slider::new(deg, -720.0..=720.0)
                    .custom_formatter(crate::ui::widgets::typeset)
                    .suffix("°"),
                name,
                "−720.0°",
            );
        }
        placed::scope(ui, "figure: circle", |ui| self.circle_ui(ui));
        crate::ui::wrap::rich(ui, TEXT.middle_bunny.get());
    }

    fn bottom_ui(&mut self, ui: &mut egui::Ui, shared: &Shared) {
        // The plots fill what is left; where the settings rows leave too little for them
        // (a small window at a large scale), the panel scrolls.
        placed::vertical_scroll(ui, "orientation curves", |ui| self.plots_ui(ui, shared));
    }

    fn scene(&self, draw: &mut DrawData, _shared: &Shared) {
        draw.grid_spacing = Some(0.5);
        let u = f64::from(self.timeline.time_secs) / PERIOD_SECS;
        super::scene::bunny(draw, spin(u), CENTRE, BUNNY);
        let axis = spin_axis().as_vec3();
        draw.line(CENTRE - axis * 1.4, CENTRE + axis * 1.4, SELECTED, 3.0);
        let progress = self.progress();
        for (deg, pos, color) in [(self.a_deg, A_POS, A_COLOR), (self.b_deg, B_POS, B_COLOR)] {
            let angle = (deg * progress).to_radians();
            super::scene::bunny(draw, DQuat::from_rotation_y(angle), pos, BUNNY);
            // The rotation so far as a spiral on the ground under the bunny (seen from above
            // it turns the same way as the bunny, anticlockwise for positive angles).
            let steps = ((deg.abs() / 3.0).ceil() as usize).max(2);
            let points: Vec<Vec3> = (0..=steps)
                .map(|i| {
                    let phi = angle * i as f64 / steps as f64;
                    let rr = 0.8 + 0.35 * phi.abs() / std::f64::consts::TAU;
                    let dir = DQuat::from_rotation_y(phi) * DVec3::X;
                    Vec3::new(pos.x, 0.02, pos.z) + (dir * rr).as_vec3()
                })
                .collect();
            draw.polyline(&points, color, 4.0);
        }
    }

    /// Headlines: A and B as orientations (0° apart for both presets) and as rotations
    /// (360° apart), in the pair's two colours.
    fn readouts(&self) -> Vec<Readout> {
        let qa = DQuat::from_rotation_y(self.a_deg.to_radians());
        let qb = DQuat::from_rotation_y(self.b_deg.to_radians());
        let u = f64::from(self.timeline.time_secs) / PERIOD_SECS;
        let s = &self.steps;
        vec![
            Readout::quantity(
                "orientations-apart",
                TEXT.orientations_apart.get(),
                angle_between(qa, qb).to_degrees(),
                "°",
            )
            // ±180° about one axis are one orientation: 1.4e-14° is rounding, shown as 0.
            .resolution(1e-9)
            .headline(A_COLOR),
            Readout::quantity(
                "rotations-differ",
                TEXT.rotations_differ.get(),
                (self.a_deg - self.b_deg).abs(),
                "°",
            )
            .headline(B_COLOR),
            Readout::quantity(
                "spin-so-far",
                TEXT.spin_so_far.get(),
                u * SPIN_TURNS * 360.0,
                "°",
            ),
            Readout::quantity(
                "step-euler-raw",
                TEXT.step_euler_raw.get(),
                s.euler_raw_deg,
                "°",
            ),
            Readout::quantity(
                "step-euler-unwrapped",
                TEXT.step_euler_unwrapped.get(),
                s.euler_unwrapped_deg,
                "°",
            ),
            Readout::quantity(
                "step-rotvec-raw",
                TEXT.step_rotvec_raw.get(),
                s.rotvec_raw_deg,
                "°",
            ),
            Readout::quantity(
                "step-rotvec-unwrapped",
                TEXT.step_rotvec_unwrapped.get(),
                s.rotvec_unwrapped_deg,
                "°",
            ),
            Readout::quantity(
                "step-quat-canonical",
                TEXT.step_quat_canonical.get(),
                s.quat_canonical,
                "",
            ),
            Readout::quantity(
                "step-quat-continuous",
                TEXT.step_quat_continuous.get(),
                s.quat_continuous,
                "",
            ),
        ]
    }

    fn key(&mut self, key: egui::Key) -> bool {
        if key != egui::Key::P {
            return false;
        }
        let next = PRESETS
            .iter()
            .position(|&(_, a, b)| a == self.a_deg && b == self.b_deg)
            .map_or(0, |i| (i + 1) % PRESETS.len());
        self.set_angles(PRESETS[next].1, PRESETS[next].2);
        true
    }

    fn timeline(&mut self) -> Option<&mut Timeline> {
        Some(&mut self.timeline)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn presets_are_one_orientation_but_different_rotations() {
        let mut d = OrientationDemo::new();
        for (_, a, b) in PRESETS {
            d.set_angles(a, b);
            assert!(d.number("orientations-apart").unwrap() < 1e-9);
            assert!((d.number("rotations-differ").unwrap() - 360.0).abs() < 1e-9);
        }
        d.set_angles(90.0, 180.0);
        assert!((d.number("orientations-apart").unwrap() - 90.0).abs() < 1e-9);
    }

    #[test]
    fn raw_curves_jump_and_unwrapped_ones_do_not() {
        let d = OrientationDemo::new();
        // 2.5 turns in 360 steps: 2.5° per step along the axis. Raw Euler angles jump by about
        // a full turn; unwrapped they are continuous, but their steps peak (about 25°) where
        // the middle angle passes near ±90° and the outer two spin fast.
        assert!(d.number("step-euler-raw").unwrap() > 300.0);
        assert!(d.number("step-euler-unwrapped").unwrap() < 30.0);
        assert!(d.number("step-rotvec-raw").unwrap() > 180.0);
        assert!(d.number("step-rotvec-unwrapped").unwrap() < 3.0);
        // A canonical quaternion flips sign as w crosses 0: a component jumps by about 2·|axis|.
        assert!(d.number("step-quat-canonical").unwrap() > 1.0);
        assert!(d.number("step-quat-continuous").unwrap() < 0.05);
    }
}
