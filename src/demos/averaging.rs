//! `averaging`: blending 3–5 key orientations with weights, four ways: the normalised weighted
//! quaternion sum (the talk's rough blend), the talk's log-space form about a reference key
//! q_r·exp(Σ aᵢ log(q_r⁻¹qᵢ)), Markley's eigenvector mean and the Karcher (geodesic) mean, the
//! one the others are measured against.
//!
//! 3D: the Karcher mean as the solid bunny, the other three as coloured ghosts over it, the keys
//! as small grey ghosts around it; on a sphere round the middle, every nose as a dot, so a
//! method's drift shows as a dot apart from the white Karcher dot. Right: weights (sliders, and
//! for three keys a barycentric triangle to click or drag in), the keys' Euler angles, the
//! reference, presets (one spread widely enough that the cheap methods visibly drift) and the
//! readouts: each method's error from the Karcher mean and the Karcher iterations.
//!
//! The global Euler/expmap switch does not apply: no method here uses Euler angles.

use super::demo::{Demo, DemoKey, Entry, Kind, Shared};
use super::scene::{CENTRE, NOSE_IN_MODEL};
use super::script::{Act, Script, at};
use crate::claims::ids;
use crate::mocap::procedural::Builtin;
use crate::readout::Readout;
use crate::render::{DrawData, MeshKind};
use crate::rotation::average::{
    AverageError, PRESETS, karcher_mean, log_space_mean, markley_mean, weighted_nlerp,
};
use crate::rotation::quat::angle_between;
use crate::rotation::{Axis, EulerConvention};
use crate::text::Tr;
use crate::ui::palette::{self, EXPMAP_WHITE};
use crate::ui::palette::{BUNNY, egui_color};
use crate::ui::placed;
use crate::ui::plane::Plane;
use crate::ui::widgets::fitted_slider;
use glam::{DQuat, DVec2, Mat4, Vec3};

crate::text::table! {
    /// The `averaging` demo's strings (crate::text).
    pub(crate) TEXT: Strings {
        title: "Blending N orientations", "N 個の姿勢のブレンド";
        claim: "An exact blend of N orientations is practically impossible; averaging in log space around a reference beats the weighted sum when the reference is central; with keys spread around it (P) the sum wins.",
            "N 個の姿勢の正確なブレンドは事実上不可能: 基準のまわりの対数空間での平均は、基準が中心にあるとき加重和より正確。キーが基準のまわりに広がると (P) 加重和が勝つ。";
        speaker_notes: "It opens with key 1 central among the keys: the talk's form (log space about key 1) is nearly on the Karcher mean, the weighted sum visibly off; point at the two headline errors. Then P: the widely spread preset, key 1 far from the mean, where one log-space step about it falls short and the weighted sum comes closer. The talk's form is exact only when its reference is the mean. Caveat: both are approximations.",
            "キー 1 が他のキーの中心にある例から始まる: 講演の式 (キー 1 まわりの対数空間) はカーチャー平均にほぼ一致し、加重和は目に見えてずれる。見出しの 2 つの誤差を示す。次に P: 大きく散らばる例、キー 1 が平均から遠く、その まわりの 1 ステップでは足りず、加重和の方が近い。講演の式が正確なのは基準が平均のときだけ。注意: どちらも近似。";
        // Short: the key list does not wrap, and must fit the narrowest controls panel.
        key_next_preset: "next preset", "次の例";
        heading: "Blending N orientations", "N 個の姿勢のブレンド";
        preset_central: "key 1 central (4 keys)", "キー 1 が中心 (キー 4 個)";
        preset_moderate: "moderate (3 keys)", "中程度 (キー 3 個)";
        preset_close: "close (3 keys)", "近い (キー 3 個)";
        preset_spread: "widely spread (5 keys)", "大きく散らばる (キー 5 個)";
        keys_count: "{n} keys", "キー {n} 個";
        fewer_keys: "one key fewer", "キーを 1 個減らす";
        more_keys: "one key more", "キーを 1 個増やす";
        key_name: "key {k}", "キー {k}";
        weight: "w", "重み";
        triangle: "weights of keys 1, 2, 3: click or drag in the triangle", "キー 1, 2, 3 の重み: 三角形内をクリックまたはドラッグ";
        reference: "log-space reference", "対数空間の基準";
        legend_karcher: "Karcher mean (solid, white dot)", "Karcher 平均 (実体のバニー、白い点)";
        legend_weighted_sum: "normalised weighted sum", "重み付き和 + 正規化";
        legend_log_space: "log space about the reference", "基準キーまわりの対数空間 (クォータニオン + expmap)";
        legend_markley: "Markley", "Markley (固有ベクトル法)";
        weighted_sum_off: "weighted sum: off Karcher", "重み付き和: Karcher 平均とのずれ";
        log_space_off: "log space (ref key {k}): off Karcher", "対数空間 (基準キー {k}): Karcher 平均とのずれ";
        markley_off: "Markley: off Karcher", "Markley: Karcher 平均とのずれ";
        karcher_iterations: "Karcher iterations", "Karcher 平均の反復回数";
        karcher_converged: "Karcher converged", "Karcher 平均が収束";
    }
}

/// The averaging demo in the talk's registry.
pub const ENTRY: Entry = Entry {
    id: "averaging",
    title: TEXT.title,
    kind: Kind::Demo { claim: TEXT.claim },
    notes: TEXT.speaker_notes,
    minutes: 2.5,
    claims: &[
        ids::BLEND_VS_MATRIX_SUM,
        ids::BLEND_VS_QUATERNION_SUM,
        ids::BLEND_VS_EXPMAP_SUM,
    ],
    clip: Builtin::Dance,
    keys: KEYS,
    script: SCRIPT,
    build: || Box::new(Averaging::new()),
    strings: || TEXT.entries(),
};
/// The performance: from the moderate preset (every method agrees) through to the spread one
/// (the cheap ones drift off), the last of the three.
const SCRIPT: Script = Script {
    secs: 14.0,
    steps: &[
        at(4.0, Act::Key(egui::Key::P)),
        at(8.0, Act::Key(egui::Key::P)),
    ],
};

/// The keys this demo takes.
const KEYS: &[DemoKey] = &[DemoKey::new(&[egui::Key::P], TEXT.key_next_preset)];

/// Radius of the sphere the nose dots sit on.
const NOSE_RADIUS: f32 = 1.35;
/// Where the key ghosts stand around the middle bunny.
const KEY_RING_RADIUS: f32 = 2.7;
/// The convention of the key editors.
const XYZ: EulerConvention = EulerConvention::intrinsic([Axis::X, Axis::Y, Axis::Z]);
/// Colours of the three approximations (linear).
const NLERP_COLOR: [f32; 4] = palette::NLERP_CYAN;
const LOG_COLOR: [f32; 4] = palette::LOG_GREEN;
const MARKLEY_COLOR: [f32; 4] = palette::MARKLEY_VIOLET;
/// Fewest and most keys.
const MIN_KEYS: usize = 3;
const MAX_KEYS: usize = 5;
/// A method's ghost bunny is drawn only when it is this far (degrees) from the Karcher mean.
const GHOST_MIN_ANGLE_DEG: f64 = 1.0;

/// The presets' names on screen, in the order of [`PRESETS`] (whose English names they are).
const PRESET_NAMES: [Tr; 4] = [
    TEXT.preset_central,
    TEXT.preset_spread,
    TEXT.preset_moderate,
    TEXT.preset_close,
];
/// The four blends of the current keys.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Blends {
    nlerp: DQuat,
    log_space: DQuat,
    markley: DQuat,
    karcher: DQuat,
    iterations: usize,
    converged: bool,
}

/// The averaging demo.
pub struct Averaging {
    keys: Vec<DQuat>,
    weights: Vec<f64>,
    /// Index of the key the log-space form is taken about.
    reference: usize,
    preset: usize,
    /// The blends, or why there are none (all weights zero).
    blends: Result<Blends, AverageError>,
}

impl Default for Averaging {
    fn default() -> Self {
        Self::new()
    }
}

impl Averaging {
    /// The first preset, about key 1.
    pub fn new() -> Self {
        let mut d = Self {
            keys: Vec::new(),
            weights: Vec::new(),
            reference: 0,
            preset: 0,
            blends: Err(AverageError::Empty),
        };
        d.load(0);
        d
    }

    /// Loads preset `index` (reference back to key 1).
    pub fn load(&mut self, index: usize) {
        self.preset = index % PRESETS.len();
        (self.keys, self.weights) = PRESETS[self.preset].keys_and_weights();
        self.reference = 0;
        self.refresh();
    }

    /// Sets the weights (as many as keys), as the sliders do.
    pub fn set_weights(&mut self, weights: &[f64]) {
        self.weights = weights.to_vec();
        self.refresh();
    }

    /// Sets the reference key of the log-space form.
    pub fn set_reference(&mut self, index: usize) {
        self.reference = index.min(self.keys.len().saturating_sub(1));
        self.refresh();
    }

    /// Recomputes the four blends.
    fn refresh(&mut self) {
        let (q, w) = (&self.keys, &self.weights);
        let blends = (|| {
            let k = karcher_mean(q, w)?;
            Ok::<_, AverageError>(Blends {
                nlerp: weighted_nlerp(q, w)?,
                log_space: log_space_mean(q[self.reference], q, w)?,
                markley: markley_mean(q, w)?,
                karcher: k.mean,
                iterations: k.iterations,
                converged: k.converged,
            })
        })();
        self.blends = blends;
    }

    fn nose(q: DQuat) -> Vec3 {
        CENTRE + (q * NOSE_IN_MODEL.normalize()).as_vec3() * NOSE_RADIUS
    }

    fn key_position(&self, k: usize) -> Vec3 {
        let n = self.keys.len().max(1) as f32;
        let phi = std::f32::consts::PI * (0.15 + 0.7 * k as f32 / (n - 1.0).max(1.0));
        CENTRE + Vec3::new(-phi.cos() * KEY_RING_RADIUS, 1.4 * phi.sin() - 0.2, -1.2)
    }

    /// The barycentric triangle of three weights, on a [`Plane`] canvas of the unit square
    /// (corners 1, 2, 3 at its bottom left, bottom right and top middle): click or drag to set
    /// them.
    fn triangle_ui(&mut self, ui: &mut egui::Ui) {
        let size = ui.available_width().min(220.0);
        let canvas = Plane::new(DVec2::ZERO, DVec2::ONE)
            .width(size)
            .aspect(0.9)
            .margins(14.0, 14.0, 14.0, 14.0)
            .show(ui);
        let corners = [
            DVec2::new(0.0, 0.0),
            DVec2::new(1.0, 0.0),
            DVec2::new(0.5, 1.0),
        ];
        canvas.closed_path(&corners, egui::Stroke::new(1.5, palette::FIGURE_STROKE));
        for (k, &c) in corners.iter().enumerate() {
            canvas.painter.text(
                canvas.to_screen(c) + egui::vec2(0.0, if k == 2 { -8.0 } else { 8.0 }),
                egui::Align2::CENTER_CENTER,
                format!("{}", k + 1),
                egui::TextStyle::Body.resolve(ui.style()),
                palette::FIGURE_LABEL,
            );
        }
        let response = &canvas.response;
        if let Some(pos) = response.interact_pointer_pos()
            && (response.dragged() || response.clicked())
        {
            // Barycentric coordinates of the pointer, clamped into the triangle.
            let l = barycentric(corners, canvas.map.to_plane(pos)).map(|x| x.max(0.0));
            let sum: f64 = l.iter().sum();
            if sum > 0.0 {
                self.set_weights(&l.map(|x| x / sum));
            }
        }
        let total: f64 = self.weights.iter().sum();
        if total > 0.0 {
            let dot = corners
                .iter()
                .zip(&self.weights)
                .fold(DVec2::ZERO, |acc, (c, w)| acc + *c * (*w / total));
            canvas
                .painter
                .circle_filled(canvas.to_screen(dot), 6.0, egui::Color32::WHITE);
        }
    }
}

/// "key 2" for index 1.
fn key_name(k: usize) -> String {
    TEXT.key_name.fill(&[("k", &(k + 1))])
}

/// Why there is no blend, in the current language.
fn error_text(e: &AverageError) -> String {
    e.message().get()
}

/// Barycentric coordinates of `p` in triangle `[a, b, c]`.
fn barycentric([a, b, c]: [DVec2; 3], p: DVec2) -> [f64; 3] {
    let area = (b - a).perp_dot(c - a);
    let l1 = (b - p).perp_dot(c - p) / area;
    let l2 = (c - p).perp_dot(a - p) / area;
    [l1, l2, 1.0 - l1 - l2]
}

impl Demo for Averaging {
    fn update(&mut self, _dt_secs: f32) {}

    fn ui(&mut self, ui: &mut egui::Ui, _shared: &Shared) {
        crate::ui::wrap::heading(ui, TEXT.heading.get());
        ui.horizontal_wrapped(|ui| {
            for (i, name) in PRESET_NAMES.iter().enumerate() {
                if ui.selectable_label(self.preset == i, name.get()).clicked() {
                    self.load(i);
                }
            }
        });
        let mut changed = false;
        ui.horizontal_wrapped(|ui| {
            crate::ui::wrap::rich(ui, TEXT.keys_count.fill(&[("n", &self.keys.len())]));
            if ui
                .small_button("−")
                .on_hover_text(TEXT.fewer_keys.get())
                .clicked()
                && self.keys.len() > MIN_KEYS
            {
                self.keys.pop();
                self.weights.pop();
                self.reference = self.reference.min(self.keys.len() - 1);
                changed = true;
            }
            if ui
                .small_button("+")
                .on_hover_text(TEXT.more_keys.get())
                .clicked()
                && self.keys.len() < MAX_KEYS
            {
                // A new key a little away from the last one, at full weight.
                let last = self.keys.last().copied().unwrap_or(DQuat::IDENTITY);
                self.keys
                    .push(DQuat::from_rotation_y(0.6) * last * DQuat::from_rotation_x(0.4));
                self.weights.push(1.0);
                changed = true;
            }
        });
        for k in 0..self.keys.len() {
            ui.horizontal_wrapped(|ui| {
                crate::ui::wrap::rich(ui, key_name(k));
                let slider = egui::Slider::new(&mut self.weights[k], 0.0..=1.0)
                    .custom_formatter(crate::ui::widgets::typeset);
                changed |= fitted_slider(ui, slider, TEXT.weight.get(), "0.000").changed();
            });
            changed |= crate::ui::widgets::euler_deg_editor(ui, "", XYZ, &mut self.keys[k]);
        }
        if self.keys.len() == 3 {
            placed::scope(ui, "plot: weights triangle", |ui| {
                crate::ui::wrap::rich(ui, TEXT.triangle.get());
                self.triangle_ui(ui);
            });
        }
        // The label over the box, not beside it: the two do not fit side by side in a narrow
        // panel.
        crate::ui::wrap::rich(ui, TEXT.reference.get());
        egui::ComboBox::from_id_salt("log-space reference")
            .width(ui.spacing().combo_width.min(ui.available_width()))
            .selected_text(key_name(self.reference))
            .show_ui(ui, |ui| {
                for k in 0..self.keys.len() {
                    changed |= ui
                        .selectable_value(&mut self.reference, k, key_name(k))
                        .changed();
                }
            });
        if changed {
            self.refresh();
        }
        ui.separator();
        for (name, color) in [
            (TEXT.legend_karcher, EXPMAP_WHITE),
            (TEXT.legend_weighted_sum, NLERP_COLOR),
            (TEXT.legend_log_space, LOG_COLOR),
            (TEXT.legend_markley, MARKLEY_COLOR),
        ] {
            crate::ui::wrap::colored(ui, egui_color(color), name.get());
        }
        if let Err(e) = &self.blends {
            crate::ui::wrap::colored(ui, palette::ERROR_RED, error_text(e));
        }
    }

    fn scene(&self, draw: &mut DrawData, _shared: &Shared) {
        draw.grid_spacing = Some(0.5);
        let dot = |draw: &mut DrawData, q: DQuat, color: [f32; 4], radius: f32| {
            super::scene::sphere(draw, Self::nose(q), radius, color);
        };
        for (k, &key) in self.keys.iter().enumerate() {
            let pos = self.key_position(k);
            draw.mesh(
                MeshKind::Subject,
                Mat4::from_scale_rotation_translation(Vec3::splat(0.55), key.as_quat(), pos),
                palette::KEY_GHOST,
            );
            dot(draw, key, palette::KEY_DOT, 0.05);
            draw.line(pos, Self::nose(key), palette::KEY_LEAD, 1.0);
        }
        super::scene::nose_sphere(draw, NOSE_RADIUS);
        let Ok(b) = &self.blends else { return };
        super::scene::bunny(draw, b.karcher, CENTRE, BUNNY);
        for (q, color) in [
            (b.nlerp, NLERP_COLOR),
            (b.log_space, LOG_COLOR),
            (b.markley, MARKLEY_COLOR),
        ] {
            // A ghost on top of the solid bunny would only tint it; it appears once it drifts.
            if angle_between(q, b.karcher) > GHOST_MIN_ANGLE_DEG.to_radians() {
                super::scene::bunny(draw, q, CENTRE, [color[0], color[1], color[2], 0.3]);
            }
            dot(draw, q, color, 0.06);
        }
        dot(draw, b.karcher, EXPMAP_WHITE, 0.075);
    }

    fn key(&mut self, key: egui::Key) -> bool {
        if key != egui::Key::P {
            return false;
        }
        self.load(self.preset + 1);
        true
    }

    fn readouts(&self) -> Vec<Readout> {
        let Ok(b) = &self.blends else {
            return Vec::new();
        };
        let err = |q: DQuat| angle_between(q, b.karcher).to_degrees();
        // Headlines: the talk's two blends, the rough one and the log-space one, each in the
        // colour of its ghost and dot.
        vec![
            Readout::quantity(
                "weighted-sum-off-karcher",
                TEXT.weighted_sum_off.get(),
                err(b.nlerp),
                "°",
            )
            .headline(NLERP_COLOR),
            Readout::quantity(
                "log-space-off-karcher",
                TEXT.log_space_off.fill(&[("k", &(self.reference + 1))]),
                err(b.log_space),
                "°",
            )
            .headline(LOG_COLOR),
            Readout::quantity(
                "markley-off-karcher",
                TEXT.markley_off.get(),
                err(b.markley),
                "°",
            ),
            Readout::count(
                "karcher-iterations",
                TEXT.karcher_iterations.get(),
                b.iterations,
            ),
            Readout::flag(
                "karcher-converged",
                TEXT.karcher_converged.get(),
                b.converged,
            ),
        ]
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn preset_names_are_the_presets_in_order() {
        for (name, preset) in super::PRESET_NAMES
            .iter()
            .zip(crate::rotation::average::PRESETS)
        {
            assert_eq!(name.en, preset.name);
        }
    }

    use super::*;

    #[test]
    fn close_keys_agree_and_spread_keys_drift() {
        use crate::rotation::average::{PRESET_CLOSE, PRESET_SPREAD};
        let mut d = Averaging::new();
        d.load(PRESET_CLOSE);
        for m in [
            "weighted-sum-off-karcher",
            "log-space-off-karcher",
            "markley-off-karcher",
        ] {
            assert!(d.number(m).unwrap() < 0.5, "{m}: {}", d.number(m).unwrap());
        }
        assert!(matches!(
            crate::readout::find(&d.readouts(), "karcher-converged").map(|r| &r.value),
            Some(crate::readout::Value::Flag(true))
        ));
        d.load(PRESET_SPREAD);
        // Spread keys: every cheap method is off, by degrees (Markley and log space by > 10°).
        assert!(d.number("weighted-sum-off-karcher").unwrap() > 1.0);
        assert!(d.number("log-space-off-karcher").unwrap() > 10.0);
        assert!(d.number("markley-off-karcher").unwrap() > 10.0);
        assert!(d.number("karcher-iterations").unwrap() > 3.0);
    }

    /// It opens where the talk's form wins (key 1 central) and P goes to where it does not
    /// (widely spread): the claim, then its edge.
    #[test]
    fn it_opens_where_the_talks_form_wins_and_p_shows_where_it_does_not() {
        let mut d = Averaging::new();
        let off = |d: &Averaging, m: &str| d.number(m).unwrap();
        let talk = off(&d, "log-space-off-karcher");
        assert!(talk < 0.1, "{talk}");
        assert!(off(&d, "weighted-sum-off-karcher") > 10.0 * talk);
        assert!(off(&d, "markley-off-karcher") > 10.0 * talk);
        assert!(d.key(egui::Key::P));
        assert_eq!(d.preset, crate::rotation::average::PRESET_SPREAD);
        assert!(off(&d, "weighted-sum-off-karcher") < off(&d, "log-space-off-karcher"));
    }

    #[test]
    fn one_weight_gives_that_key_for_every_method() {
        let mut d = Averaging::new();
        d.load(crate::rotation::average::PRESET_MODERATE);
        d.set_weights(&[0.0, 1.0, 0.0]);
        for m in [
            "weighted-sum-off-karcher",
            "log-space-off-karcher",
            "markley-off-karcher",
        ] {
            assert!(d.number(m).unwrap() < 1e-6, "{m}");
        }
        // Two keys, equal weights, about the first: log space is exact on their arc.
        d.set_weights(&[1.0, 1.0, 0.0]);
        assert!(d.number("log-space-off-karcher").unwrap() < 1e-6);
        // All weights zero: no blend, no readouts, no panic.
        d.set_weights(&[0.0; 3]);
        assert!(d.readouts().is_empty());
        assert!(d.blends.is_err());
    }
}
