//! `interpolation`: two key orientations and four ways between them. The bunny's nose traces
//! each method's path on a sphere: slerp (the great arc at constant speed), nlerp (the same arc,
//! uneven speed), linear Euler in a chosen convention (a different path) and linear expmap (a
//! different path unless both keys share an axis through the identity).
//!
//! Keys: drag the key handles (the nose points of the two ghost bunnies) on the sphere, or edit
//! their Euler angles. The t slider / timeline moves the bunny; the bottom plot is each method's
//! angular speed along t (slerp alone is flat). Readouts: each path's largest deviation from the
//! slerp path (nearest point of the arc, so a path that is the arc but timed differently reads 0)
//! and its largest deviation at the same t.
//!
//! All four paths are always drawn; the global switch (E) picks which linear method also gets
//! a ghost bunny following it beside the slerp bunny (Euler, expmap or both).

use super::demo::{Demo, Entry, Kind, Shared};
use super::scene::{CENTRE, NOSE_IN_MODEL};
use super::script::{Act, Script, at};
use crate::claims::ids;
use crate::mocap::procedural::Builtin;
use crate::readout::Readout;
use crate::readout::slug;
use crate::render::{DrawData, Ray};
use crate::rotation::interpolate::{
    angular_speeds, euler_keys, lerp_euler, lerp_expmap, max_distance_to_arc,
};
use crate::rotation::quat::{angle_between, nlerp, slerp};
use crate::rotation::{Axis, EulerConvention};
use crate::text::Tr;
use crate::ui::Timeline;
use crate::ui::axes::Readable;
use crate::ui::fcurves::ShowRecorded;
use crate::ui::fcurves::{caption_keyed, plot_cell};
use crate::ui::palette::{self, EULER_RED, EXPMAP_WHITE, SELECTED};
use crate::ui::palette::{BUNNY, egui_color};
use crate::ui::placed;
use crate::ui::widgets::fitted_slider;
use egui_plot::{Line, Plot, PlotPoints, VLine};
use glam::{DQuat, DVec3, Vec3};

crate::text::table! {
    /// The `interpolation` demo's strings (crate::text).
    pub(crate) TEXT: Strings {
        title: "Interpolation", "補間";
        claim: "Only quaternion slerp interpolates exactly; linear Euler strays far from the path, linear expmap much less.",
            "正確に補間できるのはクォータニオンの slerp だけ: オイラー角の線形補間は経路から大きく外れ、expmap の線形補間はずっと近い。";
        speaker_notes: "Let it play and point at the two headline figures (degrees off the slerp path). The nose traces show the paths. Caveat: expmap's error grows with the angle between the keys.",
            "再生して見出しの 2 つの数値 (slerp の経路からのずれ) を示す。鼻先の軌跡が経路。注意: expmap の誤差はキー間の角度とともに増える。";
        slerp: "slerp", "slerp";
        nlerp: "nlerp", "nlerp";
        linear_euler: "linear Euler", "オイラー角の線形補間";
        linear_expmap: "linear expmap", "expmap の線形補間";
        heading: "Interpolating two orientations", "2 つの姿勢の補間";
        intro: "Drag the key handles (the noses of the two ghosts) or edit the keys' Euler angles.",
            "キーのハンドル (2 体のゴーストの鼻先) をドラッグするか、キーのオイラー角を編集してください。";
        key_a: "key A", "キー A";
        key_b: "key B", "キー B";
        ghosted: "{method} (ghost bunny; E switches)", "{method} (ゴーストのバニー、E で切り替え)";
        keys_apart: "Keys {deg}° apart; slerp turns at that constant speed.",
            "キーの間は {deg}°。slerp はこの一定の速さで回ります。";
        speed_plot: "angular speed along t (° per unit t)", "t に沿った角速度 (t の単位あたりの °)";
        off_path: "{method}: off the slerp path", "{method}: slerp の経路からのずれ";
        off_timing: "{method}: off slerp at same t", "{method}: 同じ t での slerp からのずれ";
    }
}

/// The interpolation demo in the talk's registry.
pub const ENTRY: Entry = Entry {
    id: "interpolation",
    title: TEXT.title,
    kind: Kind::Demo { claim: TEXT.claim },
    notes: TEXT.speaker_notes,
    minutes: 3.0,
    claims: &[ids::SLERP_CONSTANT_SPEED, ids::EULER_LEAVES_ARC],
    clip: Builtin::Dance,
    keys: &[],
    script: SCRIPT,
    build: || Box::new(Interpolation::new()),
    strings: || TEXT.entries(),
};
/// An arc a quarter of the view wide, half a turn: a key dragged across the sphere.
fn across(u: f32) -> Vec3 {
    super::script::arc(u, 0.35, 0.5)
}

/// The performance: the paths play, then the second key is dragged across the sphere (the
/// paths part ways as the keys move apart), then the first.
const SCRIPT: Script = Script {
    secs: 16.0,
    steps: &[
        at(
            2.0,
            Act::Drag {
                handle: 1,
                secs: 5.0,
                path: across,
            },
        ),
        at(
            9.0,
            Act::Drag {
                handle: 0,
                secs: 4.0,
                path: across,
            },
        ),
    ],
};

/// Length of one pass from key A to key B.
const PASS_SECS: f32 = 3.0;
/// Radius of the sphere the nose paths are drawn on (outside the unit bunny).
const PATH_RADIUS: f32 = 1.35;
/// Samples along each path.
const PATH_SAMPLES: usize = 96;
/// Samples along t at which the deviation readouts are measured.
const DEVIATION_SAMPLES: usize = 64;
/// Radius of a key handle.
const HANDLE_RADIUS: f32 = 0.09;
/// The convention the Euler path opens in.
const XYZ: EulerConvention = EulerConvention::intrinsic([Axis::X, Axis::Y, Axis::Z]);

/// The four interpolation methods, in the order of [`Method::ALL`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// Spherical linear interpolation (the reference).
    Slerp,
    /// Normalised linear interpolation of quaternions.
    Nlerp,
    /// Linear interpolation of Euler angles in the chosen convention.
    Euler,
    /// Linear interpolation of rotation vectors.
    Expmap,
}

impl Method {
    /// All four.
    pub const ALL: [Method; 4] = [Method::Slerp, Method::Nlerp, Method::Euler, Method::Expmap];

    /// The English name the readout ids are made from ([`slug`]: `linear-euler-off-path`);
    /// never translated.
    pub fn id_name(self) -> &'static str {
        self.label().en
    }

    /// Name for labels, in both languages.
    pub fn label(self) -> Tr {
        match self {
            Method::Slerp => TEXT.slerp,
            Method::Nlerp => TEXT.nlerp,
            Method::Euler => TEXT.linear_euler,
            Method::Expmap => TEXT.linear_expmap,
        }
    }

    /// Colour (linear): Euler red and expmap white as in the talk.
    fn color(self) -> [f32; 4] {
        match self {
            Method::Slerp => palette::SLERP_AMBER,
            Method::Nlerp => palette::NLERP_CYAN,
            Method::Euler => EULER_RED,
            Method::Expmap => EXPMAP_WHITE,
        }
    }
}

/// The interpolation demo.
pub struct Interpolation {
    keys: [DQuat; 2],
    convention: EulerConvention,
    timeline: Timeline,
    /// The key handle being dragged.
    dragging: Option<usize>,
    /// The deviation readouts, for the keys and convention they were computed for (the search
    /// costs about a millisecond, so it runs only when those change).
    deviations: ([DQuat; 2], EulerConvention, [f64; 4], [f64; 4]),
}

impl Default for Interpolation {
    fn default() -> Self {
        Self::new()
    }
}

impl Interpolation {
    /// The angular speed of every method along the path, with the playhead.
    fn speed_plot_ui(&self, ui: &mut egui::Ui) {
        let t = self.t();
        let cell = plot_cell(ui, 1, 1);
        placed::scope(ui, "plot: angular speed", |ui| {
            // The key of the methods under the title, outside the curves.
            let keys: Vec<(&str, egui::Color32)> = Method::ALL
                .iter()
                .map(|m| (m.label().get(), egui_color(m.color())))
                .collect();
            let extra = caption_keyed(ui, TEXT.speed_plot.get(), &keys);
            let plot = Plot::new("interpolation speed")
                .width(cell.x)
                .height(crate::ui::fcurves::plot_height(ui, cell.y - extra))
                .min_size(egui::Vec2::splat(16.0))
                .readable_axes(ui, "", "");
            plot.include_y(0.0)
                .include_x(0.0)
                .include_x(1.0)
                .allow_scroll(false)
                .show_as(ui, "interpolation speed", TEXT.speed_plot.get(), |plot| {
                    for m in Method::ALL {
                        plot.line(
                            Line::new(m.label().get(), PlotPoints::from(self.speeds_deg(m)))
                                .color(egui_color(m.color()))
                                .width(if m == Method::Slerp { 3.0 } else { 1.5 }),
                        );
                    }
                    plot.vline(VLine::new("", t).color(palette::PLAYHEAD));
                });
        });
    }

    /// Keys XYZ (−30°, 40°, 10°) and (140°, 0°, −140°), playing: 129° apart, and the nose's
    /// paths face the default camera.
    pub fn new() -> Self {
        let deg = |x: f64, y: f64, z: f64| {
            XYZ.to_quat(DVec3::new(x, y, z) * (std::f64::consts::PI / 180.0))
        };
        let mut d = Self {
            keys: [deg(-30.0, 40.0, 10.0), deg(140.0, 0.0, -140.0)],
            convention: XYZ,
            timeline: Timeline::new(PASS_SECS),
            dragging: None,
            deviations: ([DQuat::IDENTITY; 2], XYZ, [0.0; 4], [0.0; 4]),
        };
        d.refresh();
        d
    }

    /// Recomputes the deviation readouts if the keys or the convention changed.
    fn refresh(&mut self) {
        if self.deviations.0 != self.keys || self.deviations.1 != self.convention {
            let path = Method::ALL.map(|m| self.path_deviation_deg(m));
            let timing = Method::ALL.map(|m| self.timing_deviation_deg(m));
            self.deviations = (self.keys, self.convention, path, timing);
        }
    }

    /// Sets the two keys.
    pub fn set_keys(&mut self, a: DQuat, b: DQuat) {
        self.keys = [a.normalize(), b.normalize()];
        self.refresh();
    }

    /// Sets the Euler path's convention.
    pub fn set_convention(&mut self, convention: EulerConvention) {
        self.convention = convention;
        self.refresh();
    }

    /// The interpolation parameter at the playhead, 0..1.
    fn t(&self) -> f64 {
        f64::from(self.timeline.time_secs / self.timeline.duration_secs)
    }

    /// Method `m` at `t`.
    pub fn at(&self, m: Method, t: f64) -> DQuat {
        let [a, b] = self.keys;
        match m {
            Method::Slerp => slerp(a, b, t),
            Method::Nlerp => nlerp(a, b, t),
            Method::Euler => {
                let [ea, eb] = euler_keys(self.convention, a, b);
                lerp_euler(self.convention, ea, eb, t)
            }
            Method::Expmap => lerp_expmap(a, b, t),
        }
    }

    /// Where the nose of orientation `q` is on the path sphere.
    fn nose(q: DQuat) -> Vec3 {
        CENTRE + (q * NOSE_IN_MODEL.normalize()).as_vec3() * PATH_RADIUS
    }

    /// Largest angle between method `m` and the nearest point of the slerp arc (degrees).
    fn path_deviation_deg(&self, m: Method) -> f64 {
        let [a, b] = self.keys;
        max_distance_to_arc(|t| self.at(m, t), a, b, DEVIATION_SAMPLES).to_degrees()
    }

    /// Largest angle between method `m` and slerp at the same t (degrees).
    fn timing_deviation_deg(&self, m: Method) -> f64 {
        (0..=DEVIATION_SAMPLES)
            .map(|i| {
                let t = i as f64 / DEVIATION_SAMPLES as f64;
                angle_between(self.at(m, t), self.at(Method::Slerp, t))
            })
            .fold(0.0, f64::max)
            .to_degrees()
    }

    /// Angular speed of method `m` along t (degrees per unit t), at the midpoints of
    /// `PATH_SAMPLES` steps.
    pub fn speeds_deg(&self, m: Method) -> Vec<[f64; 2]> {
        angular_speeds(|t| self.at(m, t), PATH_SAMPLES)
            .into_iter()
            .map(|[t, speed]| [t, speed.to_degrees()])
            .collect()
    }

    /// Whether method `m` gets a ghost bunny under the global switch.
    fn ghosted(m: Method, shared: &Shared) -> bool {
        match m {
            Method::Euler => shared.representation.shows_euler(),
            Method::Expmap => shared.representation.shows_expmap(),
            _ => false,
        }
    }
}

impl Demo for Interpolation {
    fn update(&mut self, dt_secs: f32) {
        self.timeline.advance(dt_secs);
        self.refresh();
    }

    fn ui(&mut self, ui: &mut egui::Ui, shared: &Shared) {
        crate::ui::wrap::heading(ui, TEXT.heading.get());
        crate::ui::wrap::rich(ui, TEXT.intro.get());
        crate::ui::widgets::convention_picker(ui, "interpolation convention", &mut self.convention);
        for (k, name) in [TEXT.key_a, TEXT.key_b].into_iter().enumerate() {
            crate::ui::widgets::euler_deg_editor(
                ui,
                name.get(),
                self.convention,
                &mut self.keys[k],
            );
        }
        let mut t = self.t();
        if fitted_slider(
            ui,
            egui::Slider::new(&mut t, 0.0..=1.0).custom_formatter(crate::ui::widgets::typeset),
            "t",
            "0.000",
        )
        .changed()
        {
            self.timeline.time_secs = t as f32 * self.timeline.duration_secs;
            self.timeline.playing = false;
        }
        ui.separator();
        for m in Method::ALL {
            let text = if Self::ghosted(m, shared) {
                TEXT.ghosted.fill(&[("method", &m.label().get())])
            } else {
                m.label().get().to_string()
            };
            crate::ui::wrap::colored(ui, egui_color(m.color()), text);
        }
        crate::ui::wrap::rich(
            ui,
            TEXT.keys_apart.fill(&[(
                "deg",
                &crate::readout::format_number(
                    angle_between(self.keys[0], self.keys[1]).to_degrees(),
                ),
            )]),
        );
    }

    fn bottom_ui(&mut self, ui: &mut egui::Ui, _shared: &Shared) {
        placed::vertical_scroll(ui, "interpolation plot", |ui| self.speed_plot_ui(ui));
    }

    fn scene(&self, draw: &mut DrawData, shared: &Shared) {
        draw.grid_spacing = Some(0.5);
        let t = self.t();
        super::scene::bunny(draw, self.at(Method::Slerp, t), CENTRE, BUNNY);
        for m in Method::ALL
            .into_iter()
            .filter(|&m| Self::ghosted(m, shared))
        {
            super::scene::bunny(
                draw,
                self.at(m, t),
                CENTRE,
                palette::with_alpha(m.color(), 0.3),
            );
        }
        for (k, &key) in self.keys.iter().enumerate() {
            let shade = palette::KEY_GREYS[usize::from(k > 0)];
            super::scene::bunny(draw, key, CENTRE, palette::grey(shade, 0.18));
            let color = if self.dragging == Some(k) {
                SELECTED
            } else {
                palette::grey(shade, 1.0)
            };
            super::scene::sphere(draw, Self::nose(key), HANDLE_RADIUS, color);
        }
        super::scene::nose_sphere(draw, PATH_RADIUS);
        for m in Method::ALL {
            let points: Vec<Vec3> = (0..=PATH_SAMPLES)
                .map(|i| Self::nose(self.at(m, i as f64 / PATH_SAMPLES as f64)))
                .collect();
            let width = if m == Method::Slerp { 7.0 } else { 2.5 };
            draw.polyline(&points, m.color(), width);
            super::scene::sphere(draw, Self::nose(self.at(m, t)), 0.045, m.color());
        }
    }

    /// Headlines: how far linear Euler and linear expmap leave the slerp arc (red and white,
    /// as the paths are drawn); then t and the other deviations.
    fn readouts(&self) -> Vec<Readout> {
        let (_, _, path, timing) = self.deviations;
        let off_path = |m: Method, deg: f64| {
            Readout::quantity(
                format!("{}-off-path", slug(m.id_name())),
                TEXT.off_path.fill(&[("method", &m.label().get())]),
                deg,
                "°",
            )
            // slerp on its own arc: 1e-10° is rounding, shown as 0.
            .resolution(1e-6)
        };
        let headlines = [Method::Euler, Method::Expmap];
        let mut out: Vec<Readout> = headlines
            .iter()
            .map(|&m| off_path(m, path[m as usize]).headline(m.color()))
            .collect();
        out.push(Readout::quantity("t", "t", self.t(), ""));
        for (&m, deg) in Method::ALL.iter().zip(path) {
            if !headlines.contains(&m) {
                out.push(off_path(m, deg));
            }
        }
        for (m, deg) in Method::ALL.iter().zip(timing) {
            out.push(
                Readout::quantity(
                    format!("{}-off-timing", slug(m.id_name())),
                    TEXT.off_timing.fill(&[("method", &m.label().get())]),
                    deg,
                    "°",
                )
                .resolution(1e-6),
            );
        }
        out
    }

    fn timeline(&mut self) -> Option<&mut Timeline> {
        Some(&mut self.timeline)
    }

    fn pointer_pressed(&mut self, ray: Ray) -> bool {
        let handles = self.keys.map(Self::nose);
        self.dragging = ray.pick_nearest(&handles, HANDLE_RADIUS * 1.6);
        self.dragging.is_some()
    }

    fn pointer_dragged(&mut self, ray: Ray) {
        let Some(k) = self.dragging else { return };
        // The point of the path sphere under the pointer, or where the ray passes closest.
        let hit = ray
            .hit_sphere(CENTRE, PATH_RADIUS)
            .map(|d| ray.origin + ray.dir * d)
            .unwrap_or_else(|| ray.origin + ray.dir * (CENTRE - ray.origin).dot(ray.dir));
        let Some(to) = (hit - CENTRE).try_normalize() else {
            return;
        };
        let from = (self.keys[k] * NOSE_IN_MODEL.normalize()).as_vec3();
        let turn = DQuat::from_rotation_arc(from.as_dvec3(), to.as_dvec3());
        self.keys[k] = (turn * self.keys[k]).normalize();
        self.refresh();
    }

    fn handles(&self) -> Vec<Vec3> {
        self.keys.map(Self::nose).to_vec()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn slerp_and_nlerp_share_the_arc_and_the_linear_paths_leave_it() {
        let d = Interpolation::new();
        assert!(d.number("slerp-off-path").unwrap() < 1e-6);
        assert!(d.number("slerp-off-timing").unwrap() < 1e-9);
        // nlerp is the same arc (path deviation 0) at another speed (timing deviation > 0).
        assert!(d.number("nlerp-off-path").unwrap() < 1e-5);
        assert!(d.number("nlerp-off-timing").unwrap() > 0.5);
        assert!(d.number("linear-euler-off-path").unwrap() > 5.0);
        assert!(d.number("linear-expmap-off-path").unwrap() > 1.0);
    }

    #[test]
    fn keys_on_one_axis_make_every_path_the_arc() {
        let mut d = Interpolation::new();
        d.set_keys(DQuat::from_rotation_z(-0.4), DQuat::from_rotation_z(1.9));
        d.set_convention("XYZ".parse().expect("valid"));
        for m in Method::ALL {
            let id = format!("{}-off-path", slug(m.id_name()));
            assert!(d.number(&id).unwrap() < 1e-5, "{id}");
        }
        // Slerp's speed is the keys' angle, constant.
        for [_, speed] in d.speeds_deg(Method::Slerp) {
            assert!((speed - 2.3f64.to_degrees()).abs() < 1e-6, "{speed}");
        }
    }

    #[test]
    fn dragging_a_handle_moves_its_key() {
        let mut d = Interpolation::new();
        let handle = Interpolation::nose(d.keys[0]);
        let eye = Vec3::new(0.0, 1.2, 8.0);
        let ray = |p: Vec3| Ray {
            origin: eye,
            dir: (p - eye).normalize(),
        };
        assert!(d.pointer_pressed(ray(handle)));
        let target = CENTRE + Vec3::new(0.3, 0.2, 1.0).normalize() * PATH_RADIUS;
        d.pointer_dragged(ray(target));
        d.update(0.0);
        assert!((Interpolation::nose(d.keys[0]) - target).length() < 1e-3);
    }
}
