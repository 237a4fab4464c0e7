//! `quiz`: the talk's opening. Only the Euler F-curves of a rotating bunny are on screen; the
//! audience guesses the motion, then the 3D view is revealed (key V or the button).
//!
//! Three motions, each making one point (all loop seamlessly over [`PERIOD_SECS`]):
//! 1. one rotation about a single tilted axis: the Euler curves look complicated, yet the
//!    expmap curves are three straight lines (E shows them);
//! 2. three in-phase sines in Euler XYZ: curves that look simple, for a tumbling motion whose
//!    axis keeps changing;
//! 3. two full turns about the vertical: raw Euler curves jump and fold (orientation, one value
//!    per pose), unwrapped ones are straight (rotation, 720° is not 0°).

use super::{BUNNY, CENTRE, Demo, DemoKey, Shared};
use crate::render::DrawData;
use crate::rotation::{Axis, EulerConvention};
use crate::ui::palette::{SELECTED, START_GHOST};
use crate::ui::{FCurvePanel, Readout, Timeline};
use glam::{DQuat, DVec3};
use std::f64::consts::TAU;

crate::text::table! {
    /// The `quiz` demo's strings (crate::text).
    pub(crate) TEXT: Strings {
        key_reveal: "reveal / hide the 3D view", "3D ビューを表示 / 隠す";
        key_next_motion: "next motion", "次のモーション";
    }
}

/// Length of every quiz motion.
pub const PERIOD_SECS: f64 = 6.0;
/// Samples per second of the F-curves.
const SAMPLES_PER_SEC: f64 = 60.0;
/// The convention the curves start in (the panel can change it).
const XYZ: EulerConvention = EulerConvention::intrinsic([Axis::X, Axis::Y, Axis::Z]);

/// One quiz motion.
struct QuizMotion {
    /// What the sidebar calls it before the reveal.
    label: &'static str,
    /// The answer, shown once the 3D view is revealed.
    answer: &'static str,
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
        label: "Motion 1",
        answer: "One turn about a single tilted axis. The Euler curves look tangled, but the \
                 rotation is as simple as it gets: the expmap curves (press E) are straight lines.",
        at: |u| DQuat::from_axis_angle(tilted_axis(), u * TAU),
        axis: Some(DVec3::new(0.55, 0.75, 0.35)),
    },
    QuizMotion {
        label: "Motion 2",
        answer: "Three in-phase sines in Euler XYZ (100°, 70°, 100°). Simple curves, yet the bunny \
                 tumbles about an axis that keeps moving: the three angles do not add up like vectors.",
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
        label: "Motion 3",
        answer: "Two full turns about the vertical axis. Raw Euler curves fold and jump, because \
                 an orientation has one value per pose; unwrapped, the curve is the rotation: \
                 a straight line to 720°.",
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
    /// Motion 1, 3D view hidden, raw XYZ curves.
    pub fn new() -> Self {
        let mut quiz = Self {
            motion: 0,
            revealed: false,
            timeline: Timeline::new(PERIOD_SECS as f32),
            curves: FCurvePanel::new(XYZ, false),
            rotation: DQuat::IDENTITY,
        };
        quiz.update(0.0);
        quiz
    }

    fn select(&mut self, motion: usize) {
        self.motion = motion % MOTIONS.len();
        self.update(0.0);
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
        ui.heading("What rotation is this?");
        ui.label("Only the Euler F-curves of a rotating bunny are shown. Guess the motion, then reveal the 3D view.");
        ui.add_space(6.0);
        for (i, m) in MOTIONS.iter().enumerate() {
            if ui.selectable_label(self.motion == i, m.label).clicked() {
                self.select(i);
            }
        }
        ui.add_space(6.0);
        let label = if self.revealed {
            "Hide the 3D view (V)"
        } else {
            "Reveal the 3D view (V)"
        };
        if ui.button(label).clicked() {
            self.revealed = !self.revealed;
        }
        if self.revealed {
            ui.add_space(6.0);
            ui.label(MOTIONS[self.motion].answer);
        }
    }

    fn bottom_ui(&mut self, ui: &mut egui::Ui, shared: &Shared) {
        let samples = self.samples();
        let title = format!("bunny · {}", MOTIONS[self.motion].label);
        self.curves.ui(
            ui,
            &title,
            shared.representation,
            self.motion as u64,
            1.0 / SAMPLES_PER_SEC,
            || samples,
            f64::from(self.timeline.time_secs),
        );
    }

    fn scene(&self, draw: &mut DrawData, _shared: &Shared) {
        draw.grid_spacing = Some(0.5);
        super::bunny(draw, self.rotation, CENTRE, BUNNY);
        // A ghost of the starting orientation, so the rotation so far can be read off.
        super::bunny(draw, glam::DQuat::IDENTITY, CENTRE, START_GHOST);
        super::gimbal(draw, CENTRE, 1.55, self.curves.convention, self.rotation);
        if let Some(axis) = MOTIONS[self.motion].axis {
            let axis = axis.normalize().as_vec3();
            draw.line(CENTRE - axis * 1.9, CENTRE + axis * 1.9, SELECTED, 3.0);
        }
    }

    fn readouts(&self) -> Vec<Readout> {
        let conv = self.curves.convention;
        let angles = conv.extract(self.rotation).angles;
        let rotvec = crate::rotation::RotVec::from_quat(self.rotation);
        let mut out = vec![Readout::quantity(
            "time",
            "time",
            f64::from(self.timeline.time_secs),
            "s",
        )];
        for (k, axis) in conv.axes.iter().enumerate() {
            out.push(Readout::quantity(
                format!("euler-{}", k + 1),
                format!("Euler {conv} {} ({})", axis.letter(), k + 1),
                angles[k].to_degrees(),
                "°",
            ));
        }
        out.push(Readout::quantity(
            "expmap-angle",
            "expmap angle",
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

    fn keys(&self) -> &'static [DemoKey] {
        const KEYS: &[DemoKey] = &[
            DemoKey::new(&[egui::Key::V], TEXT.key_reveal),
            DemoKey::new(&[egui::Key::M], TEXT.key_next_motion),
        ];
        KEYS
    }

    fn key(&mut self, key: egui::Key) -> bool {
        match key {
            egui::Key::V => self.revealed = !self.revealed,
            egui::Key::M => self.select(self.motion + 1),
            _ => return false,
        }
        true
    }
}
