//! `composition`: composing two rotations exactly (q0·q1, q1·q0: order matters) and by the
//! talk's expmap addition exp(log q0 + log q1) (order-free, approximate).
//!
//! Three bunnies side by side: q0·q1 (left), the expmap sum (middle), q1·q0 (right); the sum is
//! also drawn as a ghost over both products, so its error is visible as the gap. Right panel:
//! the two rotations (axis and angle each), the error of the sum against the angle for the
//! current axes (both angles scaled together), and the readouts, where the sum's order
//! difference stays 0 while the products' does not.
//!
//! The global Euler/expmap switch does not apply: this demo is about expmap by construction.

use super::demo::{Demo, Entry, Kind, Shared};
use super::scene::CENTRE;
use super::script::{Act, Script, at};
use crate::claims::ids;
use crate::mocap::procedural::Builtin;
use crate::readout::Readout;
use crate::render::DrawData;
use crate::rotation::AxisAngle;
use crate::rotation::interpolate::{expmap_add, expmap_add_error};
use crate::rotation::quat::angle_between;
use crate::ui::axes::Readable;
use crate::ui::fcurves::ShowRecorded;
use crate::ui::palette::{self, EULER_RED, EXPMAP_WHITE};
use crate::ui::palette::{BUNNY, egui_color};
use crate::ui::placed;
use crate::ui::widgets::fitted_slider;
use egui_plot::{Line, Plot, PlotPoints, Points};
use glam::{DQuat, DVec3, Vec3};

crate::text::table! {
    /// The `composition` demo's strings (crate::text).
    pub(crate) TEXT: Strings {
        title: "Composition by addition", "加算による合成";
        claim: "Adding expmaps approximates composition and does not depend on the order; the products q0·q1 and q1·q0 do.",
            "expmap の加算は合成の近似で、順序に依存しない: 積 q0·q1 と q1·q0 は順序で変わる。";
        speaker_notes: "Three bunnies: q0·q1, q1·q0 and exp(log q0 + log q1). Point at the order gap (0° for the sum) and at the sum's error, which grows with the angles.",
            "3 匹のバニー: q0·q1、q1·q0、exp(log q0 + log q1)。順序による差 (和では 0°) と、角度とともに増える和の誤差を示す。";
        heading: "Composition by addition", "加算による回転の合成";
        intro: "Left q0·q1, right q1·q0 (order matters); middle exp(log q0 + log q1), the same either way, ghosted over both.",
            "左が q0·q1、右が q1·q0 (掛ける順序で結果が変わる)。中央は exp(log q0 + log q1) で、どちらの順序でも同じ。左右にも半透明で重ねて表示。";
        axis: "axis", "軸";
        angle: "angle", "角度";
        plot_title: "error (°) vs angle, both scaled together", "誤差 (°) と回転角 (2 つの角度を同じ比で拡大)";
        x_axis: "larger angle (°)", "大きい方の回転角 (°)";
        y_axis: "error (°)", "誤差 (°)";
        legend_sum: "sum vs q0·q1 (= vs q1·q0)", "和と q0·q1 の差 (q1·q0 との差に等しい)";
        legend_order: "q0·q1 vs q1·q0", "q0·q1 と q1·q0 の差";
        legend_now: "now", "現在";
        axes_angle: "angle between the axes", "2 つの回転軸のなす角";
        product_order_gap: "q0·q1 vs q1·q0 (order)", "q0·q1 と q1·q0 の差 (順序)";
        sum_order_gap: "sum(q0,q1) vs sum(q1,q0) (order)", "和(q0,q1) と 和(q1,q0) の差 (順序)";
        sum_error_q0q1: "sum error vs q0·q1", "和の誤差 (q0·q1 に対して)";
        sum_error_q1q0: "sum error vs q1·q0", "和の誤差 (q1·q0 に対して)";
        label_q0q1: "q0·q1", "q0·q1";
        label_q1q0: "q1·q0", "q1·q0";
        label_sum: "exp(log q0 + log q1)", "exp(log q0 + log q1)";
    }
}

/// The composition demo in the talk's registry.
pub const ENTRY: Entry = Entry {
    id: "composition",
    title: TEXT.title,
    kind: Kind::Demo { claim: TEXT.claim },
    notes: TEXT.speaker_notes,
    minutes: 2.5,
    claims: &[ids::COMPOSITION_ORDER, ids::EXPMAP_ADDITION_ERROR],
    clip: Builtin::Dance,
    keys: &[],
    script: SCRIPT,
    build: || Box::new(Composition::new()),
    strings: || TEXT.entries(),
};
/// The performance: q1's angle swept from small (the expmap sum matches the product) to large
/// (it does not).
const SCRIPT: Script = Script {
    secs: 12.0,
    steps: &[at(
        1.0,
        Act::Sweep {
            control: "angle1",
            from: 10.0,
            to: 170.0,
            secs: 9.0,
        },
    )],
};

/// Horizontal distance between the three bunnies.
const SPACING: f32 = 2.4;
/// Samples of the error plot.
const PLOT_SAMPLES: usize = 90;
/// Colours of q0 and q1 (their axes in 3D, their editors).
const ROTATION_COLORS: [[f32; 4]; 2] = [palette::Q0_ORANGE, palette::NLERP_CYAN];
/// Plot colours: the sum's error, the products' order difference.
const PLOT_COLORS: [[f32; 4]; 2] = [EXPMAP_WHITE, EULER_RED];

/// One rotation of the pair, edited as an axis and an angle.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Rotation {
    axis: DVec3,
    angle_deg: f64,
}

impl Rotation {
    fn quat(self, scale: f64) -> DQuat {
        AxisAngle::from_deg(self.axis, self.angle_deg * scale)
            .map(AxisAngle::to_quat)
            .unwrap_or(DQuat::IDENTITY)
    }
}

/// The composition demo.
pub struct Composition {
    rotations: [Rotation; 2],
}

impl Default for Composition {
    fn default() -> Self {
        Self::new()
    }
}

impl Composition {
    /// q0 = 75° about X, q1 = 75° about Y.
    pub fn new() -> Self {
        Self {
            rotations: [
                Rotation {
                    axis: DVec3::X,
                    angle_deg: 75.0,
                },
                Rotation {
                    axis: DVec3::Y,
                    angle_deg: 75.0,
                },
            ],
        }
    }

    /// Sets both rotations (axis, degrees), as the editors do.
    pub fn set(&mut self, axis0: DVec3, angle0_deg: f64, axis1: DVec3, angle1_deg: f64) {
        self.rotations = [
            Rotation {
                axis: axis0,
                angle_deg: angle0_deg,
            },
            Rotation {
                axis: axis1,
                angle_deg: angle1_deg,
            },
        ];
    }

    /// q0 and q1 with both angles scaled by `scale`.
    fn pair(&self, scale: f64) -> (DQuat, DQuat) {
        (self.rotations[0].quat(scale), self.rotations[1].quat(scale))
    }

    /// The larger of the two angles (degrees): the x of the current point on the plot.
    fn largest_angle_deg(&self) -> f64 {
        self.rotations[0]
            .angle_deg
            .abs()
            .max(self.rotations[1].angle_deg.abs())
    }

    /// The plotted angles (degrees) at `scale`: the sum's error from q0·q1 (the same as from
    /// q1·q0: the sum's vector part lies in the plane of the two axes, and the two products
    /// differ only by ±v0×v1, normal to it), and q0·q1 vs q1·q0.
    fn errors_deg(&self, scale: f64) -> [f64; 2] {
        let (q0, q1) = self.pair(scale);
        [expmap_add_error(q0, q1), angle_between(q0 * q1, q1 * q0)].map(f64::to_degrees)
    }

    fn rotation_editor(ui: &mut egui::Ui, r: &mut Rotation, name: &str, color: [f32; 4]) {
        ui.horizontal_wrapped(|ui| {
            crate::ui::wrap::rich(
                ui,
                egui::RichText::new(name).strong().color(egui_color(color)),
            );
            for (axis, label) in [(DVec3::X, "X"), (DVec3::Y, "Y"), (DVec3::Z, "Z")] {
                if ui
                    .selectable_label(r.axis.normalize_or_zero() == axis, label)
                    .clicked()
                {
                    r.axis = axis;
                }
            }
        });
        ui.horizontal_wrapped(|ui| {
            crate::ui::wrap::rich(ui, TEXT.axis.get());
            for k in 0..3 {
                ui.add(
                    egui::DragValue::new(&mut r.axis[k])
                        .custom_formatter(crate::ui::widgets::typeset)
                        .speed(0.01)
                        .max_decimals(2),
                );
            }
        });
        fitted_slider(
            ui,
            egui::Slider::new(&mut r.angle_deg, -180.0..=180.0)
                .custom_formatter(crate::ui::widgets::typeset)
                .suffix("°"),
            TEXT.angle.get(),
            "−180.0°",
        );
    }

    fn plot_ui(&self, ui: &mut egui::Ui) {
        let largest = self.largest_angle_deg();
        let names = [TEXT.legend_sum.get(), TEXT.legend_order.get()];
        let width = ui.available_width();
        // The key above the plot, outside the curves.
        crate::ui::fcurves::caption_keyed(
            ui,
            "",
            &[
                (names[0], egui_color(PLOT_COLORS[0])),
                (names[1], egui_color(PLOT_COLORS[1])),
                (TEXT.legend_now.get(), egui::Color32::WHITE),
            ],
        );
        Plot::new("composition error")
            .width(width)
            .height((width * 0.7).clamp(80.0, 360.0))
            .readable_axes(ui, TEXT.x_axis.get(), TEXT.y_axis.get())
            .include_y(0.0)
            // At least 1°: coaxial rotations commute, and their errors (~1e-14° of rounding)
            // should lie flat on zero, not fill the plot.
            .include_y(1.0)
            .include_x(0.0)
            .include_x(180.0)
            .allow_scroll(false)
            .show_as(ui, "composition error", "", |plot| {
                if largest <= 0.0 {
                    return;
                }
                let samples: Vec<(f64, [f64; 2])> = (0..=PLOT_SAMPLES)
                    .map(|i| {
                        let x = 180.0 * i as f64 / PLOT_SAMPLES as f64;
                        (x, self.errors_deg(x / largest))
                    })
                    .collect();
                for k in 0..2 {
                    let points: Vec<[f64; 2]> = samples.iter().map(|(x, e)| [*x, e[k]]).collect();
                    plot.line(
                        Line::new(names[k], PlotPoints::from(points))
                            .color(egui_color(PLOT_COLORS[k]))
                            .width(1.5),
                    );
                }
                let now = self.errors_deg(1.0);
                let marks: Vec<[f64; 2]> = now.iter().map(|&e| [largest, e]).collect();
                plot.points(
                    Points::new(TEXT.legend_now.get(), PlotPoints::from(marks))
                        .radius(4.0)
                        .color(egui::Color32::WHITE),
                );
            });
    }
}

impl Demo for Composition {
    fn update(&mut self, _dt_secs: f32) {}

    fn ui(&mut self, ui: &mut egui::Ui, _shared: &Shared) {
        crate::ui::wrap::heading(ui, TEXT.heading.get());
        crate::ui::wrap::rich(ui, TEXT.intro.get());
        let [r0, r1] = &mut self.rotations;
        Self::rotation_editor(ui, r0, "q0", ROTATION_COLORS[0]);
        Self::rotation_editor(ui, r1, "q1", ROTATION_COLORS[1]);
        ui.separator();
        placed::scope(ui, "plot: composition error", |ui| {
            crate::ui::wrap::strong(ui, TEXT.plot_title.get());
            self.plot_ui(ui);
        });
    }

    fn scene(&self, draw: &mut DrawData, _shared: &Shared) {
        draw.grid_spacing = Some(0.5);
        let (q0, q1) = self.pair(1.0);
        let sum = expmap_add(q0, q1);
        let left = CENTRE - Vec3::X * SPACING;
        let right = CENTRE + Vec3::X * SPACING;
        super::scene::bunny(draw, q0 * q1, left, BUNNY);
        super::scene::bunny(draw, q1 * q0, right, BUNNY);
        super::scene::bunny(draw, sum, CENTRE, EXPMAP_WHITE);
        for pos in [left, right] {
            super::scene::bunny(draw, sum, pos, palette::with_alpha(EXPMAP_WHITE, 0.28));
        }
        // The two rotation axes through the middle bunny, in the colours of their editors.
        for (k, r) in self.rotations.iter().enumerate() {
            let axis = r.axis.normalize_or_zero().as_vec3();
            draw.line(
                CENTRE - axis * 1.3,
                CENTRE + axis * 1.3,
                ROTATION_COLORS[k],
                2.5,
            );
        }
        for (pos, q) in [(left, q0 * q1), (CENTRE, sum), (right, q1 * q0)] {
            draw.axes(pos + Vec3::new(0.0, -1.1, 0.0), q.as_quat(), 0.4, 2.0);
        }
        // What each bunny is, above it (the bunny fits in a unit sphere).
        for (pos, text, color) in [
            (left, TEXT.label_q0q1, BUNNY),
            (CENTRE, TEXT.label_sum, EXPMAP_WHITE),
            (right, TEXT.label_q1q0, BUNNY),
        ] {
            draw.label(pos + Vec3::Y * 1.25, text.get(), color);
        }
    }

    fn readouts(&self) -> Vec<Readout> {
        let (q0, q1) = self.pair(1.0);
        let axes_deg = self.rotations[0]
            .axis
            .angle_between(self.rotations[1].axis)
            .to_degrees();
        // Headlines: the order gap of the exact products against none for the sum, and what
        // the order-free sum costs.
        vec![
            Readout::quantity(
                "product-order-gap",
                TEXT.product_order_gap.get(),
                angle_between(q0 * q1, q1 * q0).to_degrees(),
                "°",
            )
            .headline(PLOT_COLORS[1]),
            Readout::quantity(
                "sum-order-gap",
                TEXT.sum_order_gap.get(),
                angle_between(expmap_add(q0, q1), expmap_add(q1, q0)).to_degrees(),
                "°",
            )
            .headline(PLOT_COLORS[0]),
            Readout::quantity(
                "sum-error-vs-q0q1",
                TEXT.sum_error_q0q1.get(),
                expmap_add_error(q0, q1).to_degrees(),
                "°",
            )
            .headline(PLOT_COLORS[0]),
            Readout::quantity(
                "axes-angle",
                TEXT.axes_angle.get(),
                if axes_deg.is_finite() { axes_deg } else { 0.0 },
                "°",
            ),
            Readout::quantity(
                "sum-error-vs-q1q0",
                TEXT.sum_error_q1q0.get(),
                expmap_add_error(q1, q0).to_degrees(),
                "°",
            ),
        ]
    }

    fn set_control(&mut self, id: &str, value: f64) -> bool {
        let slot = match id {
            "angle0" => 0,
            "angle1" => 1,
            _ => return false,
        };
        self.rotations[slot].angle_deg = value.clamp(-180.0, 180.0);
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn coaxial_rotations_compose_exactly_by_addition() {
        let mut d = Composition::new();
        d.set(
            DVec3::new(1.0, 2.0, 0.5),
            70.0,
            DVec3::new(1.0, 2.0, 0.5),
            -130.0,
        );
        assert!(d.number("sum-error-vs-q0q1").unwrap() < 1e-9);
        assert!(d.number("product-order-gap").unwrap() < 1e-9);
    }

    #[test]
    fn the_sum_ignores_order_and_the_product_does_not() {
        let d = Composition::new();
        assert!(d.number("sum-order-gap").unwrap() == 0.0);
        let order = d.number("product-order-gap").unwrap();
        assert!(order > 30.0, "{order}");
        // The sum sits between the two orders: its error is the same against each.
        let e01 = d.number("sum-error-vs-q0q1").unwrap();
        let e10 = d.number("sum-error-vs-q1q0").unwrap();
        assert!(e01 > 5.0 && (e01 - e10).abs() < 1e-9, "{e01} {e10}");
        assert!(e01 < order);
    }

    #[test]
    fn the_plotted_error_grows_with_the_angle() {
        let d = Composition::new();
        let small = d.errors_deg(0.1)[0];
        let large = d.errors_deg(1.0)[0];
        assert!(small < 1.0 && large > 20.0 * small, "{small} {large}");
    }

    /// Each bunny is named in the 3D view: one label per bunny, its formula, above it.
    #[test]
    fn the_three_bunnies_are_labelled_in_the_scene() {
        let mut draw = DrawData::default();
        Composition::new().scene(&mut draw, &Shared::default());
        let texts: Vec<&str> = draw.labels.iter().map(|l| l.text.as_str()).collect();
        assert_eq!(texts, ["q0·q1", "exp(log q0 + log q1)", "q1·q0"]);
        let bunnies: Vec<Vec3> = draw
            .meshes
            .iter()
            .filter(|m| m.mesh == crate::render::MeshKind::Subject && m.color[3] == 1.0)
            .map(|m| m.transform.w_axis.truncate())
            .collect();
        assert_eq!(bunnies.len(), 3);
        for label in &draw.labels {
            let below = bunnies.iter().find(|b| (b.x - label.pos.x).abs() < 1e-6);
            let bunny = below.unwrap_or_else(|| panic!("{}: no bunny under it", label.text));
            assert!(
                label.pos.y > bunny.y + 1.0,
                "{} above its bunny",
                label.text
            );
        }
    }
}
