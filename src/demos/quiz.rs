//! `quiz`: the talk's opening. Only the Euler F-curves of a rotating bunny are on screen; the
//! audience guesses the motion, then the 3D view is revealed (key V or the button).
//!
//! Three motions, each making one point (all loop seamlessly over [`PERIOD_SECS`]):
//! 1. one rotation about a single tilted axis: the Euler curves look complicated, yet the
//!    expmap curves are three straight lines (E shows them); straight only unwrapped (raw, the
//!    rotation vector jumps at the half turn), so the quiz opens unwrapped and U switches;
//! 2. three in-phase sines in Euler XYZ: curves that look simple, for a tumbling motion whose
//!    axis keeps changing;
//! 3. two full turns about the vertical: raw Euler curves jump and fold (orientation, one value
//!    per pose), unwrapped ones are straight (rotation, 720° is not 0°).

use super::demo::{Demo, DemoKey, Entry, Kind, Shared};
use super::scene::CENTRE;
use super::script::{Act, Script, at};
use crate::mocap::procedural::Builtin;
use crate::readout::Readout;
use crate::render::DrawData;
use crate::rotation::{Axis, EulerConvention};
use crate::text::Tr;
use crate::ui::fcurves::Curves;
use crate::ui::palette::BUNNY;
use crate::ui::palette::{AXIS_COLORS, SELECTED, START_GHOST};
use crate::ui::{FCurvePanel, Timeline, placed};
use glam::{DQuat, DVec3};
use std::f64::consts::TAU;

crate::text::table! {
    /// The `quiz` demo's strings (crate::text).
    pub(crate) TEXT: Strings {
        title: "Quiz: guess the rotation", "クイズ: この回転は？";
        claim: "Euler angles are simple one at a time, but three together are not intuitive: guess the motion from its curves.",
            "オイラー角は 1 軸ずつなら簡単だが、3 軸の組み合わせは直感的でない: カーブだけから動きを当ててみよう。";
        speaker_notes: "Show only the curves and let the audience guess; V reveals the bunny, M the next motion, E the expmap curves (straight for motion 1). Point: Euler angles for numeric UI, not for storage or computation.",
            "カーブだけを見せて聴衆に当ててもらう。V でバニーを表示、M で次のモーション、E で expmap のカーブ (モーション 1 は直線)。要点: オイラー角は数値 UI 向けで、保存や計算には使わない。";
        key_reveal: "reveal / hide the 3D view", "3D ビューを表示 / 隠す";
        key_next_motion: "next motion", "次のモーション";
        key_unwrap: "unwrapped / raw curves", "アンラップ / 生のカーブ";
        heading: "What rotation is this?", "これはどんな回転？";
        intro: "Only the Euler F-curves of a rotating bunny are shown. Guess the motion, then reveal the 3D view.",
            "回転するバニーのオイラー角の F カーブだけを表示しています。動きを当ててから 3D ビューを表示してください。";
        motion_1: "Motion 1", "モーション 1";
        motion_2: "Motion 2", "モーション 2";
        motion_3: "Motion 3", "モーション 3";
        answer_1: "One turn about a single tilted axis. The Euler curves look tangled, but the rotation is as simple as it gets: the unwrapped expmap curves (press E) are straight lines; raw (U), they jump at the half turn.",
            "傾いた 1 本の軸まわりに 1 回転。オイラー角のカーブは絡み合って見えますが、回転としてはこれ以上なく単純です: アンラップした expmap のカーブ (E キー) は直線です。生のカーブ (U キー) では半回転で跳びます。";
        answer_2: "Three in-phase sines in Euler XYZ (100°, 70°, 100°). Simple curves, yet the bunny tumbles about an axis that keeps moving: the three angles do not add up like vectors.",
            "オイラー角 XYZ の同位相の 3 つの正弦波 (100°, 70°, 100°)。カーブは単純なのに、バニーは動き続ける軸のまわりで転がります: 3 つの角度はベクトルのようには足し合わされません。";
        answer_3: "Two full turns about the vertical axis. Raw Euler curves fold and jump, because an orientation has one value per pose; unwrapped, the curve is the rotation: a straight line to 720°.",
            "鉛直軸まわりに 2 回転。生のオイラー角のカーブは折り返して跳びます。姿勢は 1 つのポーズに 1 つの値だからです。アンラップすると、カーブは回転そのもの: 720° までの直線になります。";
        reveal: "Reveal the 3D view (V)", "3D ビューを表示 (V)";
        hide: "Hide the 3D view (V)", "3D ビューを隠す (V)";
        curves_title: "bunny · {motion}", "バニー · {motion}";
        time: "time", "時刻";
        euler_angle: "Euler {conv} {axis} ({k})", "オイラー角 {conv} {axis} ({k})";
        expmap_angle: "expmap angle (from the start pose)", "expmap の角度 (開始姿勢から)";
    }
}

/// The quiz demo in the talk's registry.
pub const ENTRY: Entry = Entry {
    id: "quiz",
    title: TEXT.title,
    kind: Kind::Demo { claim: TEXT.claim },
    notes: TEXT.speaker_notes,
    minutes: 3.0,
    claims: &[],
    clip: Builtin::Dance,
    keys: KEYS,
    script: SCRIPT,
    build: || Box::new(Quiz::new()),
    strings: || TEXT.entries(),
};
/// The performance: the audience guesses for a few seconds, V reveals the answer, U unwraps
/// the curves, M moves on to the next motion.
const SCRIPT: Script = Script {
    secs: 14.0,
    steps: &[
        at(3.0, Act::Key(egui::Key::V)),
        at(7.0, Act::Key(egui::Key::U)),
        at(10.5, Act::Key(egui::Key::M)),
    ],
};

/// The keys this demo takes.
const KEYS: &[DemoKey] = &[
    DemoKey::new(&[egui::Key::V], TEXT.key_reveal),
    DemoKey::new(&[egui::Key::M], TEXT.key_next_motion),
    DemoKey::new(&[egui::Key::U], TEXT.key_unwrap),
];

/// Length of every quiz motion.
pub const PERIOD_SECS: f64 = 6.0;
/// Samples per second of the F-curves.
const SAMPLES_PER_SEC: f64 = 60.0;
/// The convention the curves start in (the panel can change it).
const XYZ: EulerConvention = EulerConvention::intrinsic([Axis::X, Axis::Y, Axis::Z]);

/// One quiz motion.
struct QuizMotion {
    /// What the sidebar calls it before the reveal.
    label: Tr,
    /// The answer, shown once the 3D view is revealed.
    answer: Tr,
    /// Orientation at phase `u` in [0, 1).
    at: fn(f64) -> DQuat,
    /// A fixed rotation axis to draw after the reveal, if the motion has one.
    axis: Option<DVec3>,
}

/// The tilted axis of motion 1.
fn tilted_axis() -> DVec3 {
    DVec3::new(0.55, 0.75, 0.35).normalize()
}

const MOTIONS: [QuizMotion; 3] = [
    QuizMotion {
        label: TEXT.motion_1,
        answer: TEXT.answer_1,
        at: |u| DQuat::from_axis_angle(tilted_axis(), u * TAU),
        axis: Some(DVec3::new(0.55, 0.75, 0.35)),
    },
    QuizMotion {
        label: TEXT.motion_2,
        answer: TEXT.answer_2,
        at: |u| {
            let s = (u * TAU).sin();
            XYZ.to_quat(DVec3::new(
                100f64.to_radians() * s,
                70f64.to_radians() * s,
                100f64.to_radians() * s,
            ))
        },
        axis: None,
    },
    QuizMotion {
        label: TEXT.motion_3,
        answer: TEXT.answer_3,
        at: |u| DQuat::from_rotation_y(2.0 * u * TAU),
        axis: Some(DVec3::Y),
    },
];

/// The quiz demo.
pub struct Quiz {
    motion: usize,
    revealed: bool,
    timeline: Timeline,
    curves: FCurvePanel,
    rotation: DQuat,
}

impl Default for Quiz {
    fn default() -> Self {
        Self::new()
    }
}

impl Quiz {
    /// Motion 1, 3D view hidden, unwrapped XYZ curves (motion 1's claim, straight expmap
    /// lines, holds unwrapped; U shows the raw ones).
    pub fn new() -> Self {
        let mut quiz = Self {
            motion: 0,
            revealed: false,
            timeline: Timeline::new(PERIOD_SECS as f32),
            curves: FCurvePanel::new(XYZ, true),
            rotation: DQuat::IDENTITY,
        };
        quiz.update(0.0);
        quiz
    }

    fn select(&mut self, motion: usize) {
        self.motion = motion % MOTIONS.len();
        self.update(0.0);
    }

    /// The Euler angles (degrees) at the playhead as the curves plot them: unwrapped, the
    /// unwrapped curve between its two samples around the playhead (an orientation's raw angles
    /// stay within ±180°, the curve goes on past it); raw, the rotation's own angles.
    fn euler_as_plotted(&self) -> DVec3 {
        let conv = self.curves.convention;
        if !self.curves.unwrap {
            return conv.extract(self.rotation).angles * (180.0 / std::f64::consts::PI);
        }
        let curves = Curves::new(&self.samples(), 1.0 / SAMPLES_PER_SEC, conv, true);
        let deg = &curves.euler_deg;
        let u = (f64::from(self.timeline.time_secs) / PERIOD_SECS).rem_euclid(1.0);
        let x = u * (deg.len() - 1) as f64;
        let i = (x.floor() as usize).min(deg.len() - 2);
        deg[i].lerp(deg[i + 1], x - i as f64)
    }

    fn samples(&self) -> Vec<DQuat> {
        let n = (PERIOD_SECS * SAMPLES_PER_SEC) as usize;
        let at = MOTIONS[self.motion].at;
        (0..=n).map(|i| at(i as f64 / n as f64)).collect()
    }
}

impl Demo for Quiz {
    fn update(&mut self, dt_secs: f32) {
        self.timeline.advance(dt_secs);
        let u = f64::from(self.timeline.time_secs) / PERIOD_SECS;
        self.rotation = (MOTIONS[self.motion].at)(u.rem_euclid(1.0));
    }

    fn ui(&mut self, ui: &mut egui::Ui, _shared: &Shared) {
        crate::ui::wrap::heading(ui, TEXT.heading.get());
        crate::ui::wrap::rich(ui, TEXT.intro.get());
        ui.add_space(6.0);
        for (i, m) in MOTIONS.iter().enumerate() {
            if ui
                .selectable_label(self.motion == i, m.label.get())
                .clicked()
            {
                self.select(i);
            }
        }
        ui.add_space(6.0);
        let label = if self.revealed {
            TEXT.hide
        } else {
            TEXT.reveal
        };
        if ui.add(egui::Button::new(label.get()).wrap()).clicked() {
            self.revealed = !self.revealed;
        }
        if self.revealed {
            ui.add_space(6.0);
            crate::ui::wrap::rich(ui, MOTIONS[self.motion].answer.get());
        }
    }

    fn bottom_ui(&mut self, ui: &mut egui::Ui, shared: &Shared) {
        let samples = self.samples();
        let title = TEXT
            .curves_title
            .fill(&[("motion", &MOTIONS[self.motion].label.get())]);
        // The plots fill what is left; where the settings rows leave too little for them
        // (a small window at a large scale), the panel scrolls.
        placed::vertical_scroll(ui, "quiz curves", |ui| {
            self.curves.ui(
                ui,
                &title,
                shared.representation,
                self.motion as u64,
                1.0 / SAMPLES_PER_SEC,
                || samples,
                f64::from(self.timeline.time_secs),
            );
        });
    }

    fn scene(&self, draw: &mut DrawData, _shared: &Shared) {
        draw.grid_spacing = Some(0.5);
        super::scene::bunny(draw, self.rotation, CENTRE, BUNNY);
        // A ghost of the starting orientation, so the rotation so far can be read off.
        super::scene::bunny(draw, glam::DQuat::IDENTITY, CENTRE, START_GHOST);
        super::scene::gimbal(draw, CENTRE, 1.55, self.curves.convention, self.rotation);
        if let Some(axis) = MOTIONS[self.motion].axis {
            let axis = axis.normalize().as_vec3();
            draw.line(CENTRE - axis * 1.9, CENTRE + axis * 1.9, SELECTED, 3.0);
        }
    }

    /// Headlines: the three Euler angles, in the colours of their axes (the curves' colours),
    /// the numbers the audience is asked to read the motion from, as the plot shows them at the
    /// playhead (unwrapped when the curves are); then the time and the expmap angle.
    fn readouts(&self) -> Vec<Readout> {
        let conv = self.curves.convention;
        let angles = self.euler_as_plotted();
        let rotvec = crate::rotation::RotVec::from_quat(self.rotation);
        let mut out: Vec<Readout> = conv
            .axes
            .iter()
            .enumerate()
            .map(|(k, axis)| {
                Readout::quantity(
                    format!("euler-{}", k + 1),
                    TEXT.euler_angle.fill(&[
                        ("conv", &conv),
                        ("axis", &axis.letter()),
                        ("k", &(k + 1)),
                    ]),
                    angles[k],
                    "°",
                )
                .headline(AXIS_COLORS[*axis as usize])
            })
            .collect();
        out.push(Readout::quantity(
            "time",
            TEXT.time.get(),
            f64::from(self.timeline.time_secs),
            "s",
        ));
        out.push(Readout::quantity(
            "expmap-angle",
            TEXT.expmap_angle.get(),
            rotvec.angle().to_degrees(),
            "°",
        ));
        out
    }

    fn timeline(&mut self) -> Option<&mut Timeline> {
        Some(&mut self.timeline)
    }

    fn view_hidden(&self) -> bool {
        !self.revealed
    }

    fn key(&mut self, key: egui::Key) -> bool {
        match key {
            egui::Key::V => self.revealed = !self.revealed,
            egui::Key::M => self.select(self.motion + 1),
            egui::Key::U => self.curves.unwrap = !self.curves.unwrap,
            _ => return false,
        }
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::readout::Value;

    /// The largest step between neighbouring samples of any expmap curve (degrees).
    fn largest_expmap_step(quiz: &Quiz) -> f64 {
        let c = &quiz.curves;
        let curves = Curves::new(
            &quiz.samples(),
            1.0 / SAMPLES_PER_SEC,
            c.convention,
            c.unwrap,
        );
        curves
            .rotvec_deg
            .windows(2)
            .map(|w| (w[1] - w[0]).abs().max_element())
            .fold(0.0, f64::max)
    }

    /// Motion 1's claim (straight expmap lines) holds in the opening state; U shows the raw
    /// curves, which jump at the half turn, and U again brings the straight lines back.
    #[test]
    fn the_quiz_opens_unwrapped_and_motion_1s_expmap_curves_do_not_jump() {
        let mut quiz = Quiz::new();
        assert!(quiz.curves.unwrap, "opens unwrapped");
        // One turn in 360 samples: 1° per sample along the axis, no more on any component.
        let step = largest_expmap_step(&quiz);
        assert!(step < 1.01, "unwrapped: largest step {step}°");
        assert!(quiz.key(egui::Key::U));
        let step = largest_expmap_step(&quiz);
        assert!(step > 90.0, "raw: the half-turn jump, largest step {step}°");
        assert!(quiz.key(egui::Key::U));
        assert!(quiz.curves.unwrap);
    }

    /// The headline Euler angles are the plot's at the playhead: unwrapped, they go past ±180°
    /// where the curve does (an orientation's raw angles stay within them), they stand for
    /// the orientation shown (within a degree), and they lie on the curve's nearest sample.
    #[test]
    fn the_headline_angles_are_the_plotted_curves_at_the_playhead() {
        let mut quiz = Quiz::new();
        let mut past_180 = 0;
        for motion in 0..MOTIONS.len() {
            quiz.select(motion);
            let conv = quiz.curves.convention;
            let curves = Curves::new(&quiz.samples(), 1.0 / SAMPLES_PER_SEC, conv, true);
            for step in 0..24 {
                let t = 0.125 + step as f64 * 0.25;
                quiz.timeline.time_secs = t as f32;
                quiz.update(0.0);
                let shown: Vec<f64> = quiz
                    .readouts()
                    .iter()
                    .filter(|r| r.id.starts_with("euler-"))
                    .map(|r| match r.value {
                        Value::Quantity { value, .. } => value,
                        _ => panic!("{} is not a quantity", r.id),
                    })
                    .collect();
                let shown = DVec3::new(shown[0], shown[1], shown[2]);
                let q = conv.to_quat(shown * (std::f64::consts::PI / 180.0));
                let off = q.angle_between(quiz.rotation).to_degrees();
                assert!(
                    off < 1.0,
                    "motion {motion} at {t} s: {shown} is {off}° off the pose"
                );
                let i = (t * SAMPLES_PER_SEC).round() as usize;
                let gap = (shown - curves.euler_deg[i]).abs().max_element();
                assert!(
                    gap < 3.0,
                    "motion {motion} at {t} s: {shown} vs the curve's {}",
                    curves.euler_deg[i]
                );
                if shown.abs().max_element() > 180.5 {
                    past_180 += 1;
                }
            }
        }
        assert!(
            past_180 > 0,
            "no headline went past ±180°: raw angles, not the plot's"
        );
        // Raw curves (U): the orientation's own angles, within ±180°.
        quiz.key(egui::Key::U);
        let raw = quiz.euler_as_plotted();
        assert!(raw.abs().max_element() <= 180.0, "raw {raw}");
    }
}
