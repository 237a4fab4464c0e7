//! `rigid-body`: the talk's closing topic. Euler's equations I·ω̇ + ω × (I·ω) = τ for the bunny
//! (or a T-handle, or any OBJ opened), with the pose kept as a quaternion and the angular
//! velocity as a rotation vector per second (expmap). Five integrators run side by side on the
//! same start state, one body each, left to right; the plots show how each one's kinetic energy
//! and |L| drift, and how far each one's orientation is from a reference solution (RK4 at
//! dt/16, run alongside). The intermediate-axis preset shows the Dzhanibekov flip; the
//! gimbal-lock preset turns the pitch through ±90°, where the Euler-angle rates break down.
//! A mesh with holes (the real Stanford scan) is closed by a fan per hole before its mass
//! properties are computed.
//!
//! The timeline is the simulation clock. Moving it backwards replays the run from the start
//! (the simulation is deterministic, and torque impulses dragged in are replayed at their
//! times), so a presenter can scrub to the flip.

use super::demo::{Demo, DemoKey, Entry, Kind, Shared};
use super::script::{Act, Script, at};
use crate::claims::ids;
use crate::mesh::MeshData;
use crate::mocap::procedural::Builtin;
use crate::physics::mass::{MassError, MassProperties};
use crate::physics::rigid_body::{
    DENSITY_KG_PER_M3, DT_SECS, Integrator, RigidBody, SpinPreset, orientation_error,
    step_side_by_side, torque_free_period, zyx_angles,
};
use crate::physics::shapes::{T_HANDLE_BOXES, TriangleMesh};
use crate::readout::slug;
use crate::readout::{Readout, Value};
use crate::render::{DrawData, MeshKind, Ray};
use crate::text::Tr;
use crate::ui::Timeline;
use crate::ui::axes::Readable;
use crate::ui::fcurves::ShowRecorded;
use crate::ui::palette;
use egui_plot::{Line, Plot, PlotPoints, VLine};
use glam::{DMat3, DQuat, DVec3, Mat4, Quat, Vec3};

crate::text::table! {
    /// The `rigid-body` demo's strings (crate::text).
    pub(crate) TEXT: Strings {
        title: "Rigid body: the flip", "剛体: 反転";
        claim: "Rigid bodies: a quaternion for the pose, expmap for angular velocity and acceleration; Euler-angle rates break near gimbal lock.",
            "剛体: 姿勢はクォータニオン、角速度と角加速度は expmap: オイラー角の変化率はジンバルロック付近で破綻する。";
        speaker_notes: "Let the flip play (the tennis-racket effect); point at the orientation errors against RK4. The gimbal-lock preset makes the Euler-angle rates fail.",
            "反転を再生 (テニスラケットの定理)。RK4 に対する姿勢の誤差を示す。ジンバルロックのプリセットでオイラー角の変化率が破綻する。";
        key_next_preset: "next preset", "次の初期状態";
        key_body: "switch body", "剛体を切替";
        key_restart: "restart", "やり直し";
        heading: "Rigid body: quaternion pose, expmap ω", "剛体: 姿勢はクォータニオン、ω は expmap";
        intro: "I·dω/dt + ω × (I·ω) = τ in the principal frame; the pose q turns by exp(ω·dt) each step. Five integrators, same start, left to right, each measured against a reference (RK4 at dt/16); the swatches give their colours in the plots. Drag a body to give all of them the same torque impulse.",
            "主軸座標系で I·dω/dt + ω × (I·ω) = τ。姿勢 q は毎ステップ exp(ω·dt) だけ回る。5 つの積分法を同じ初期状態から左から順に並べ、それぞれを参照解 (dt/16 の RK4) と比べる。色見本はプロットでの色。剛体をドラッグすると、全員に同じトルクの撃力を与える。";
        subject_mesh: "bunny / opened OBJ", "バニー / 開いた OBJ";
        subject_t_handle: "T-handle", "T 字ハンドル";
        preset_major: "spin: major axis (stable)", "回転: 最大慣性軸 (安定)";
        preset_minor: "spin: minor axis (stable)", "回転: 最小慣性軸 (安定)";
        preset_intermediate: "spin: intermediate axis (flip)", "回転: 中間軸 (反転)";
        preset_gimbal: "spin: pitch ±90° (gimbal lock)", "回転: ピッチ ±90° (ジンバルロック)";
        explicit_euler: "explicit Euler", "陽的オイラー法";
        implicit_gyroscopic: "implicit gyroscopic", "陰的ジャイロ法";
        rk4: "RK4", "RK4";
        lie_splitting: "Lie splitting", "リー分割法";
        euler_angle_rates: "Euler-angle rates", "オイラー角の変化率";
        diverged: "diverged", "発散";
        omega_hover: "plot this body's ω", "この剛体の ω をプロット";
        holes_one: "closed {n} hole of the mesh (a fan around each boundary loop's centroid) before the mass properties",
            "質量特性の前に、メッシュの穴 {n} 個を閉じた (境界ループの重心を中心とする扇形で)";
        holes_many: "closed {n} holes of the mesh (a fan around each boundary loop's centroid) before the mass properties",
            "質量特性の前に、メッシュの穴 {n} 個を閉じた (境界ループごとに重心を中心とする扇形で)";
        density: "density {density} kg/m³ (water), mesh scaled to a 1 m bounding radius",
            "密度 {density} kg/m³ (水)、メッシュは外接半径 1 m に拡大縮小";
        moments: "principal moments {a} · {b} · {c} kg·m²", "主慣性モーメント {a} · {b} · {c} kg·m²";
        no_mass: "no mass properties: {error}", "質量特性を計算できません: {error}";
        plot_energy: "kinetic energy drift (%)", "運動エネルギーのずれ (%)";
        plot_momentum: "|L| drift (%)", "|L| のずれ (%)";
        plot_orientation: "orientation error (°)", "姿勢の誤差 (°)";
        plot_omega: "ω in body frame (rad/s), {integrator}", "物体座標系の ω (rad/s)、{integrator}";
        plot_alpha: "dω/dt in body frame (rad/s²), {integrator}", "物体座標系の dω/dt (rad/s²)、{integrator}";
        angular_velocity: "angular velocity ω{k} ({integrator})", "角速度 ω{k} ({integrator})";
        angular_acceleration: "angular acceleration dω{k}/dt ({integrator})", "角加速度 dω{k}/dt ({integrator})";
        omega_minor: "ω₁ (minor)", "ω₁ (最小)";
        omega_intermediate: "ω₂ (intermediate)", "ω₂ (中間)";
        omega_major: "ω₃ (major)", "ω₃ (最大)";
        alpha_minor: "dω₁/dt (minor)", "dω₁/dt (最小)";
        alpha_intermediate: "dω₂/dt (intermediate)", "dω₂/dt (中間)";
        alpha_major: "dω₃/dt (major)", "dω₃/dt (最大)";
        time: "time", "時刻";
        holes_closed: "holes closed", "閉じた穴";
        mass: "mass", "質量";
        volume: "volume", "体積";
        angular_momentum: "|L|", "|L|";
        kinetic_energy: "kinetic energy", "運動エネルギー";
        flip_analytic: "flip period (analytic)", "反転の周期 (解析解)";
        flip_measured: "flip period (measured, ω plot body)", "反転の周期 (実測、ω をプロットした剛体)";
        orientation_error: "{name} orientation error", "{name}: 姿勢の誤差";
        reference_pitch: "reference pitch (ZYX)", "参照解のピッチ (ZYX)";
        energy_drift: "{name} energy drift", "{name}: エネルギーのずれ";
        momentum_drift: "{name} |L| drift", "{name}: |L| のずれ";
    }
}

/// The rigid-body demo in the talk's registry.
pub const ENTRY: Entry = Entry {
    id: "rigid-body",
    title: TEXT.title,
    kind: Kind::Demo { claim: TEXT.claim },
    notes: TEXT.speaker_notes,
    minutes: 3.0,
    claims: &[ids::RIGID_BODY_MOMENTUM],
    clip: Builtin::Dance,
    keys: KEYS,
    script: SCRIPT,
    build: || Box::new(RigidBodyDemo::new()),
    strings: || TEXT.entries(),
};
/// A flick: a short stroke sideways across the body.
fn flick(u: f32) -> Vec3 {
    Vec3::new(0.25 * u, 0.05 * u, 0.0)
}

/// The performance: the bunny given a flick, and left to tumble; then T shows the T-handle,
/// whose flip the same physics makes.
const SCRIPT: Script = Script {
    secs: 16.0,
    steps: &[
        at(
            1.0,
            Act::Drag {
                handle: 0,
                secs: 0.3,
                path: flick,
            },
        ),
        at(8.0, Act::Key(egui::Key::T)),
    ],
};

/// The keys this demo takes.
const KEYS: &[DemoKey] = &[
    DemoKey::new(&[egui::Key::P], TEXT.key_next_preset),
    DemoKey::new(&[egui::Key::T], TEXT.key_body),
    DemoKey::new(&[egui::Key::R], TEXT.key_restart),
];

/// An integrator's name in the current language (its English [`Integrator::label`] makes the
/// readout ids, which are never translated).
fn integrator_name(integrator: Integrator) -> &'static str {
    match integrator {
        Integrator::ExplicitEuler => TEXT.explicit_euler,
        Integrator::ImplicitGyroscopic => TEXT.implicit_gyroscopic,
        Integrator::Rk4 => TEXT.rk4,
        Integrator::LieSplitting => TEXT.lie_splitting,
        Integrator::EulerAngleRates => TEXT.euler_angle_rates,
    }
    .get()
}

/// Length of the timeline (the run restarts when it loops).
const DURATION_SECS: f32 = 40.0;
/// Samples recorded for the plots per simulated second.
const SAMPLES_PER_SEC: f64 = 20.0;
/// Spacing of the bodies along x.
const SPACING: f32 = 2.6;
/// Height of the bodies' centres of mass above the grid.
const HEIGHT: f32 = 1.4;
/// Angular impulse per metre of drag and metre of lever arm, per kg of mass (1/s).
const DRAG_GAIN: f64 = 3.0;

/// Colour of each integrator's body and curves, in [`Integrator::ALL`] order.
const COLORS: [[f32; 4]; 5] = palette::INTEGRATOR_COLORS;

/// The solid being simulated.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Subject {
    /// The subject mesh of the 3D view (the bunny unless an OBJ was opened).
    Mesh,
    /// The T-handle of the classic flip footage.
    THandle,
}

/// A start state's name in the current language.
fn preset_label(preset: SpinPreset) -> &'static str {
    match preset {
        SpinPreset::MajorAxis => TEXT.preset_major,
        SpinPreset::MinorAxis => TEXT.preset_minor,
        SpinPreset::IntermediateAxis => TEXT.preset_intermediate,
        SpinPreset::GimbalLock => TEXT.preset_gimbal,
    }
    .get()
}
/// One recorded instant for the plots.
#[derive(Clone, Copy, Debug)]
struct Sample {
    time_secs: f64,
    /// Kinetic energy drift in percent, per integrator.
    energy_drift_pct: [f64; 5],
    /// |L| drift in percent, per integrator.
    momentum_drift_pct: [f64; 5],
    /// Angle between each integrator's orientation and the reference solution's, in degrees.
    orientation_error_deg: [f64; 5],
    /// Body-frame ω of the integrator shown in the ω plot.
    omega: DVec3,
    /// Its angular acceleration dω/dt (body frame).
    alpha: DVec3,
}

/// Reads one integrator's (index) value from a sample, for a plot.
type SampleValue = fn(&Sample, usize) -> f64;
/// A plot of a body-frame rate of the ω-plot body: id, title, curve names (one per principal
/// axis) and the rate read from a sample.
type RatePlot = (&'static str, Tr, [Tr; 3], fn(&Sample) -> DVec3);

/// A torque impulse dragged in, kept so that replays reproduce it.
#[derive(Clone, Copy, Debug)]
struct Impulse {
    step: u64,
    angular_impulse_in_world: DVec3,
}

/// A drag in progress: the body grabbed and the last point on the drag plane.
#[derive(Clone, Copy, Debug)]
struct Drag {
    body: usize,
    plane_normal: Vec3,
    last: Vec3,
}

/// The rigid-body demo.
pub struct RigidBodyDemo {
    subject: Subject,
    subject_mesh: TriangleMesh,
    mass: Result<MassProperties, MassError>,
    preset: SpinPreset,
    shown: [bool; 5],
    omega_plot: usize,
    bodies: [RigidBody; 5],
    /// The reference solution: RK4 at dt / [`REFERENCE_SUBSTEPS`], same start and impulses.
    reference: RigidBody,
    /// Boundary loops of the subject mesh closed (a fan each) before the mass properties.
    holes_closed: usize,
    step: u64,
    impulses: Vec<Impulse>,
    samples: Vec<Sample>,
    start_energy: f64,
    start_momentum: f64,
    timeline: Timeline,
    drag: Option<Drag>,
    /// Bounding radius of the solid around its centre of mass (axes length, drag picking);
    /// computed with the mass properties, not per frame.
    radius: f32,
}

impl Default for RigidBodyDemo {
    fn default() -> Self {
        Self::new()
    }
}

impl RigidBodyDemo {
    /// The bunny spinning about its intermediate axis, every integrator shown.
    pub fn new() -> Self {
        let mut demo = Self {
            subject: Subject::Mesh,
            subject_mesh: {
                let bunny = MeshData::bunny();
                TriangleMesh::from_f32(&bunny.positions, &bunny.indices)
            },
            mass: Err(MassError::NotClosed { open_edges: 0 }),
            preset: SpinPreset::IntermediateAxis,
            shown: [true; 5],
            omega_plot: 2,
            bodies: [RigidBody::new(DVec3::ONE, DQuat::IDENTITY, DVec3::ZERO); 5],
            reference: RigidBody::new(DVec3::ONE, DQuat::IDENTITY, DVec3::ZERO),
            holes_closed: 0,
            step: 0,
            impulses: Vec::new(),
            samples: Vec::new(),
            start_energy: 0.0,
            start_momentum: 0.0,
            timeline: Timeline::new(DURATION_SECS),
            drag: None,
            radius: 1.0,
        };
        demo.rebuild();
        demo
    }

    /// Recomputes the mass properties of the current subject and restarts the run.
    fn rebuild(&mut self) {
        let mut mesh = match self.subject {
            Subject::Mesh => self.subject_mesh.clone(),
            Subject::THandle => TriangleMesh::t_handle(),
        };
        // A scan with holes (the real Stanford bunny has five in its base) bounds no volume
        // until they are closed; the fans are not drawn, only integrated.
        self.holes_closed = mesh.close_holes();
        self.mass = MassProperties::from_mesh(&mesh.positions, &mesh.triangles, DENSITY_KG_PER_M3);
        let com = self.mass.as_ref().map_or(DVec3::ZERO, |m| m.center_of_mass);
        self.radius = mesh
            .positions
            .iter()
            .map(|p| (*p - com).length())
            .fold(0.0, f64::max) as f32;
        self.impulses.clear();
        self.timeline.time_secs = 0.0;
        self.restart();
    }

    /// Puts every body back at the preset's start state (impulses are kept for the replay).
    fn restart(&mut self) {
        let (moments, axes) = match &self.mass {
            Ok(m) => (m.principal_moments, m.principal_axes),
            // A mesh with no volume: a unit sphere stands in, and the panel says why.
            Err(_) => (DVec3::ONE, DMat3::IDENTITY),
        };
        // World from body starts as the principal frame, so the mesh first appears as modelled
        // (the gimbal-lock preset turns it so that it spins about the vertical).
        let start = self.preset.start_orientation(axes, moments);
        let body = RigidBody::new(moments, start, self.preset.omega_in_body());
        self.bodies = [body; 5];
        self.reference = body;
        self.step = 0;
        self.start_energy = body.kinetic_energy();
        self.start_momentum = body.angular_momentum_in_world().length();
        self.samples.clear();
        self.record();
    }

    fn sim_time_secs(&self) -> f64 {
        self.step as f64 * DT_SECS
    }

    /// Advances every body by one fixed step, applying the impulses dragged in at this step.
    fn step_once(&mut self) {
        for impulse in self.impulses.iter().filter(|i| i.step == self.step) {
            for body in self.bodies.iter_mut().chain([&mut self.reference]) {
                body.apply_angular_impulse(impulse.angular_impulse_in_world);
            }
        }
        step_side_by_side(&mut self.bodies, &mut self.reference);
        self.step += 1;
        let every = (1.0 / (SAMPLES_PER_SEC * DT_SECS)).round() as u64;
        if self.step.is_multiple_of(every) {
            self.record();
        }
    }

    fn record(&mut self) {
        let pct = |now: f64, start: f64| {
            if start > 0.0 {
                100.0 * (now / start - 1.0)
            } else {
                0.0
            }
        };
        // After an impulse the reference is the value the exact motion would keep: the
        // conserving integrator's (Lie splitting conserves |L| exactly and energy closely).
        let reference = self.bodies[3];
        let (e0, l0) = if self.impulses.iter().any(|i| i.step < self.step) {
            (
                reference.kinetic_energy(),
                reference.angular_momentum_in_world().length(),
            )
        } else {
            (self.start_energy, self.start_momentum)
        };
        self.samples.push(Sample {
            time_secs: self.sim_time_secs(),
            energy_drift_pct: self.bodies.map(|b| pct(b.kinetic_energy(), e0)),
            momentum_drift_pct: self
                .bodies
                .map(|b| pct(b.angular_momentum_in_world().length(), l0)),
            orientation_error_deg: self.bodies.map(|b| {
                orientation_error(b.world_from_body, self.reference.world_from_body).to_degrees()
            }),
            omega: self.bodies[self.omega_plot].omega_in_body,
            alpha: self.bodies[self.omega_plot].angular_acceleration_in_body(DVec3::ZERO),
        });
    }

    /// Where body `i` sits in the row.
    fn centre(i: usize) -> Vec3 {
        Vec3::new((i as f32 - 2.0) * SPACING, HEIGHT, 0.0)
    }

    /// Mesh-to-world transform of body `i`: x ↦ c + R·Aᵀ·(x − com), A the principal axes.
    fn body_transform(&self, i: usize) -> Mat4 {
        let (com, axes) = self
            .mass
            .as_ref()
            .map_or((DVec3::ZERO, DMat3::IDENTITY), |m| {
                (m.center_of_mass, m.principal_axes)
            });
        let world_from_mesh = self.bodies[i].world_from_body * DQuat::from_mat3(&axes).inverse();
        Mat4::from_translation(Self::centre(i))
            * Mat4::from_quat(world_from_mesh.as_quat())
            * Mat4::from_translation(-com.as_vec3())
    }

    /// Measured period of the intermediate-axis flip of the ω-plot body: ω₂ changes sign twice
    /// per period, half a period apart, so the period is twice the mean gap between the sign
    /// changes in the recorded samples (`None` before the second one).
    fn measured_flip_period(&self) -> Option<f64> {
        let mut crossings = Vec::new();
        for w in self.samples.windows(2) {
            let (a, b) = (w[0].omega.y, w[1].omega.y);
            if a.signum() != b.signum() && a != b {
                crossings.push(w[0].time_secs + (w[1].time_secs - w[0].time_secs) * a / (a - b));
            }
        }
        let (first, last) = (crossings.first()?, crossings.last()?);
        (crossings.len() >= 2).then(|| 2.0 * (last - first) / (crossings.len() - 1) as f64)
    }

    fn set_preset(&mut self, preset: SpinPreset) {
        self.preset = preset;
        self.impulses.clear();
        self.timeline.time_secs = 0.0;
        self.restart();
    }
}

impl Demo for RigidBodyDemo {
    fn update(&mut self, dt_secs: f32) {
        self.timeline.advance(dt_secs);
        let target = f64::from(self.timeline.time_secs);
        if target + 0.5 * DT_SECS < self.sim_time_secs() {
            // Scrubbed backwards (or looped): replay from the start.
            self.restart();
        }
        // At most one timeline's worth of steps per call, so a huge dt cannot stall a frame.
        let max_steps = (f64::from(DURATION_SECS) / DT_SECS) as u64;
        let mut steps = 0;
        while self.sim_time_secs() + 0.5 * DT_SECS <= target && steps < max_steps {
            self.step_once();
            steps += 1;
        }
    }

    fn ui(&mut self, ui: &mut egui::Ui, _shared: &Shared) {
        crate::ui::wrap::heading(ui, TEXT.heading.get());
        crate::ui::wrap::rich(ui, TEXT.intro.get());
        ui.add_space(4.0);
        ui.horizontal_wrapped(|ui| {
            let mut subject = self.subject;
            ui.selectable_value(&mut subject, Subject::Mesh, TEXT.subject_mesh.get());
            ui.selectable_value(&mut subject, Subject::THandle, TEXT.subject_t_handle.get());
            if subject != self.subject {
                self.subject = subject;
                self.rebuild();
            }
        });
        for preset in SpinPreset::ALL {
            if ui
                .selectable_label(self.preset == preset, preset_label(preset))
                .clicked()
            {
                self.set_preset(preset);
            }
        }
        ui.add_space(4.0);
        for (k, integrator) in Integrator::ALL.iter().enumerate() {
            ui.horizontal_wrapped(|ui| {
                crate::ui::widgets::swatch(ui, COLORS[k]);
                ui.checkbox(&mut self.shown[k], integrator_name(*integrator));
                if ui
                    .radio(self.omega_plot == k, "ω")
                    .on_hover_text(TEXT.omega_hover.get())
                    .clicked()
                {
                    self.omega_plot = k;
                    self.restart();
                }
            });
        }
        if self.holes_closed > 0 && self.subject == Subject::Mesh {
            ui.add_space(4.0);
            let text = if self.holes_closed == 1 {
                TEXT.holes_one
            } else {
                TEXT.holes_many
            };
            crate::ui::wrap::rich(ui, text.fill(&[("n", &self.holes_closed)]));
        }
        match &self.mass {
            Ok(m) => {
                ui.add_space(4.0);
                crate::ui::wrap::rich(ui, TEXT.density.fill(&[("density", &DENSITY_KG_PER_M3)]));
                let moment = crate::readout::format_number;
                crate::ui::wrap::rich(
                    ui,
                    TEXT.moments.fill(&[
                        ("a", &moment(m.principal_moments.x)),
                        ("b", &moment(m.principal_moments.y)),
                        ("c", &moment(m.principal_moments.z)),
                    ]),
                );
            }
            Err(e) => {
                crate::ui::wrap::colored(
                    ui,
                    palette::ERROR_RED,
                    TEXT.no_mass.fill(&[("error", &e.message().get())]),
                );
            }
        }
    }

    fn bottom_ui(&mut self, ui: &mut egui::Ui, _shared: &Shared) {
        crate::ui::placed::vertical_scroll(ui, "rigid-body plots", |ui| self.plots_ui(ui));
    }

    fn scene(&self, draw: &mut DrawData, _shared: &Shared) {
        draw.grid_spacing = Some(1.0);
        let radius = self.radius;
        for (k, body) in self.bodies.iter().enumerate() {
            if !self.shown[k] {
                continue;
            }
            let transform = self.body_transform(k);
            match self.subject {
                Subject::Mesh => draw.mesh(MeshKind::Subject, transform, COLORS[k]),
                Subject::THandle => {
                    for (centre, half) in T_HANDLE_BOXES {
                        draw.mesh(
                            MeshKind::Cube,
                            transform
                                * Mat4::from_scale_rotation_translation(
                                    half.as_vec3(),
                                    Quat::IDENTITY,
                                    centre.as_vec3(),
                                ),
                            COLORS[k],
                        );
                    }
                }
            }
            // Principal axes (minor red, intermediate green, major blue) through the centre of mass.
            draw.axes(
                Self::centre(k),
                body.world_from_body.as_quat(),
                radius * 1.25,
                2.5,
            );
            // A coloured bar on the ground names the body by its plot colour.
            let c = Self::centre(k);
            draw.line(
                Vec3::new(c.x - 0.8, 0.01, 1.6),
                Vec3::new(c.x + 0.8, 0.01, 1.6),
                COLORS[k],
                6.0,
            );
        }
    }

    fn readouts(&self) -> Vec<Readout> {
        let mut out = vec![Readout::quantity(
            "time",
            TEXT.time.get(),
            self.sim_time_secs(),
            "s",
        )];
        if self.holes_closed > 0 {
            out.push(Readout::count(
                "holes-closed",
                TEXT.holes_closed.get(),
                self.holes_closed,
            ));
        }
        if let Ok(m) = &self.mass {
            out.push(Readout::quantity("mass", TEXT.mass.get(), m.mass, "kg"));
            out.push(Readout::quantity(
                "volume",
                TEXT.volume.get(),
                m.volume,
                "m³",
            ));
        }
        // The exact motion's values, from the body that conserves them.
        let exact = self.bodies[3];
        out.push(Readout::quantity(
            "angular-momentum",
            TEXT.angular_momentum.get(),
            exact.angular_momentum_in_world().length(),
            "kg·m²/s",
        ));
        out.push(Readout::quantity(
            "kinetic-energy",
            TEXT.kinetic_energy.get(),
            exact.kinetic_energy(),
            "J",
        ));
        // The flip period and the orientation errors first, where the panel shows them without
        // scrolling; the drifts after.
        let start = self.bodies[self.omega_plot];
        if self.preset == SpinPreset::IntermediateAxis {
            if let Some(t) =
                torque_free_period(start.principal_moments, self.preset.omega_in_body())
            {
                out.push(Readout::quantity(
                    "flip-period-analytic",
                    TEXT.flip_analytic.get(),
                    t,
                    "s",
                ));
            }
            if let Some(t) = self.measured_flip_period() {
                out.push(Readout::quantity(
                    "flip-period-measured",
                    TEXT.flip_measured.get(),
                    t,
                    "s",
                ));
            }
        }
        // The orientations against the reference, now (not at the last sample), so the numbers
        // match the bodies drawn.
        for (k, integrator) in Integrator::ALL.iter().enumerate() {
            let error = orientation_error(
                self.bodies[k].world_from_body,
                self.reference.world_from_body,
            );
            let readout = Readout::quantity(
                format!("{}-orientation-error", slug(integrator.label())),
                TEXT.orientation_error
                    .fill(&[("name", &integrator_name(*integrator))]),
                error.to_degrees(),
                "°",
            );
            // The slide's figures: the naive Euler-angle rates against the quaternion pose
            // with an expmap ω (RK4), both measured against the reference.
            out.push(match integrator {
                Integrator::EulerAngleRates | Integrator::Rk4 => readout.headline(COLORS[k]),
                _ => readout,
            });
        }
        // ω and dω/dt of the ω-plot body, now, in the body frame.
        let body = self.bodies[self.omega_plot];
        let integrator = integrator_name(Integrator::ALL[self.omega_plot]);
        let alpha = body.angular_acceleration_in_body(DVec3::ZERO);
        for (k, sub) in ["₁", "₂", "₃"].iter().enumerate() {
            let fill: [(&str, &dyn std::fmt::Display); 2] =
                [("k", sub), ("integrator", &integrator)];
            out.push(Readout::quantity(
                format!("omega-{}", k + 1),
                TEXT.angular_velocity.fill(&fill),
                body.omega_in_body[k],
                "rad/s",
            ));
            out.push(Readout::quantity(
                format!("alpha-{}", k + 1),
                TEXT.angular_acceleration.fill(&fill),
                alpha[k],
                "rad/s²",
            ));
        }
        out.push(Readout::quantity(
            "reference-pitch",
            TEXT.reference_pitch.get(),
            zyx_angles(self.reference.world_from_body).y.to_degrees(),
            "°",
        ));
        let last = self.samples.last();
        for (k, integrator) in Integrator::ALL.iter().enumerate() {
            let (e, l) = last.map_or((0.0, 0.0), |s| {
                (s.energy_drift_pct[k], s.momentum_drift_pct[k])
            });
            out.push(Readout::quantity(
                format!("{}-energy-drift", slug(integrator.label())),
                TEXT.energy_drift
                    .fill(&[("name", &integrator_name(*integrator))]),
                e,
                "%",
            ));
            out.push(Readout::quantity(
                format!("{}-momentum-drift", slug(integrator.label())),
                TEXT.momentum_drift
                    .fill(&[("name", &integrator_name(*integrator))]),
                l,
                "%",
            ));
        }
        // An integrator that gains energy (explicit Euler, flicked) overflows ω and then its
        // pose: what it shows is that it diverged, not NaN.
        for r in &mut out {
            if !r.value.is_finite() {
                r.value = Value::Text(TEXT.diverged.get().to_string());
            }
        }
        // Headlines first, Euler-angle rates before RK4 (a stable sort keeps the rest in
        // their order).
        out.sort_by_key(|r| match r.headline {
            Some(_) if r.id.starts_with("euler-angle-rates") => 0,
            Some(_) => 1,
            None => 2,
        });
        out
    }

    fn timeline(&mut self) -> Option<&mut Timeline> {
        Some(&mut self.timeline)
    }

    fn key(&mut self, key: egui::Key) -> bool {
        match key {
            egui::Key::P => {
                let next = SpinPreset::ALL
                    .iter()
                    .position(|&p| p == self.preset)
                    .map_or(0, |i| (i + 1) % SpinPreset::ALL.len());
                self.set_preset(SpinPreset::ALL[next]);
            }
            egui::Key::T => {
                self.subject = match self.subject {
                    Subject::Mesh => Subject::THandle,
                    Subject::THandle => Subject::Mesh,
                };
                self.rebuild();
            }
            egui::Key::R => {
                self.impulses.clear();
                self.timeline.time_secs = 0.0;
                self.restart();
            }
            _ => return false,
        }
        true
    }

    fn pointer_pressed(&mut self, ray: Ray) -> bool {
        let radius = self.radius;
        let hit = (0..5)
            .filter(|&k| self.shown[k])
            .filter_map(|k| ray.hit_sphere(Self::centre(k), radius).map(|d| (k, d)))
            .min_by(|a, b| a.1.total_cmp(&b.1));
        let Some((body, distance)) = hit else {
            return false;
        };
        self.drag = Some(Drag {
            body,
            plane_normal: -ray.dir,
            last: ray.origin + ray.dir * distance,
        });
        true
    }

    fn pointer_dragged(&mut self, ray: Ray) {
        let Some(drag) = self.drag else {
            return;
        };
        let denom = ray.dir.dot(drag.plane_normal);
        if denom.abs() < 1e-6 {
            return;
        }
        let distance = (drag.last - ray.origin).dot(drag.plane_normal) / denom;
        let point = ray.origin + ray.dir * distance;
        let lever = (drag.last - Self::centre(drag.body)).as_dvec3();
        let moved = (point - drag.last).as_dvec3();
        let mass = self.mass.as_ref().map_or(1.0, |m| m.mass);
        let impulse = DRAG_GAIN * mass * lever.cross(moved);
        if impulse.is_finite() && impulse.length() > 0.0 {
            // Applied by the next step, live and in every replay alike.
            self.impulses.push(Impulse {
                step: self.step,
                angular_impulse_in_world: impulse,
            });
        }
        self.drag = Some(Drag {
            last: point,
            ..drag
        });
    }

    fn open_mesh(&mut self, mesh: &MeshData) {
        self.subject_mesh = TriangleMesh::from_f32(&mesh.positions, &mesh.indices);
        if self.subject == Subject::Mesh {
            self.rebuild();
        }
    }

    fn handles(&self) -> Vec<Vec3> {
        (0..5)
            .filter(|&k| self.shown[k])
            .map(|k| Self::centre(k) + Vec3::new(0.0, self.radius * 0.5, 0.0))
            .collect()
    }
}

impl RigidBodyDemo {
    /// The four plots side by side: energy, |L| and orientation drift of every integrator on
    /// show, and the body-frame ω of the chosen one; each a one-line caption over its plot,
    /// sized to what the panel leaves.
    fn plots_ui(&mut self, ui: &mut egui::Ui) {
        let cell = crate::ui::fcurves::plot_cell(ui, 5, 1);
        let now = self.sim_time_secs();
        let plots: [(&str, &str, SampleValue); 3] = [
            ("energy drift", TEXT.plot_energy.get(), |s, k| {
                s.energy_drift_pct[k]
            }),
            ("momentum drift", TEXT.plot_momentum.get(), |s, k| {
                s.momentum_drift_pct[k]
            }),
            ("orientation error", TEXT.plot_orientation.get(), |s, k| {
                s.orientation_error_deg[k]
            }),
        ];
        let playhead = palette::PLAYHEAD;
        ui.horizontal_wrapped(|ui| {
            for (id, title, value) in plots {
                crate::ui::fcurves::plot_cell_ui(ui, cell, format!("plot: {id}"), |ui| {
                    ui.set_width(cell.x);
                    let extra = crate::ui::fcurves::caption(ui, title);
                    // No key: five plots share the width, and the panel's swatches beside the
                    // integrators' names are the key.
                    Plot::new(id)
                        .width(cell.x)
                        .height(crate::ui::fcurves::plot_height(ui, cell.y - extra))
                        .min_size(egui::Vec2::splat(16.0))
                        .readable_axes(ui, "", "")
                        // The first second in view from the start: a time axis with ticks.
                        .include_x(0.0)
                        .include_x(1.0)
                        .allow_scroll(false)
                        .show_as(ui, id, title, |plot| {
                            for (k, integrator) in Integrator::ALL.iter().enumerate() {
                                if !self.shown[k] {
                                    continue;
                                }
                                let points: Vec<[f64; 2]> = self
                                    .samples
                                    .iter()
                                    .map(|s| [s.time_secs, value(s, k)])
                                    .collect();
                                plot.line(
                                    Line::new(
                                        integrator_name(*integrator),
                                        PlotPoints::from(points),
                                    )
                                    .color(palette::egui_color(COLORS[k]))
                                    .width(1.5),
                                );
                            }
                            plot.vline(VLine::new("", now).color(playhead));
                        });
                });
            }
            // ω and its rate dω/dt, both expmap rates in the body frame (the talk: "expmap for
            // angular velocity and angular acceleration").
            let rates: [RatePlot; 2] = [
                (
                    "omega in body",
                    TEXT.plot_omega,
                    [TEXT.omega_minor, TEXT.omega_intermediate, TEXT.omega_major],
                    |s| s.omega,
                ),
                (
                    "alpha in body",
                    TEXT.plot_alpha,
                    [TEXT.alpha_minor, TEXT.alpha_intermediate, TEXT.alpha_major],
                    |s| s.alpha,
                ),
            ];
            for (id, title, names, value) in rates {
                crate::ui::fcurves::plot_cell_ui(ui, cell, format!("plot: {id}"), |ui| {
                    ui.set_width(cell.x);
                    let title = title.fill(&[(
                        "integrator",
                        &integrator_name(Integrator::ALL[self.omega_plot]),
                    )]);
                    // The key under the title; the colours are the principal axes' in the 3D view.
                    let keys: Vec<(&str, egui::Color32)> = names
                        .iter()
                        .enumerate()
                        .map(|(k, n)| (n.get(), palette::egui_color(palette::AXIS_COLORS[k])))
                        .collect();
                    let extra = crate::ui::fcurves::caption_keyed(ui, &title, &keys);
                    let plot = Plot::new(id)
                        .width(cell.x)
                        .height(crate::ui::fcurves::plot_height(ui, cell.y - extra))
                        .min_size(egui::Vec2::splat(16.0))
                        .readable_axes(ui, "", "")
                        // The first second in view from the start: a time axis with ticks.
                        .include_x(0.0)
                        .include_x(1.0)
                        .allow_scroll(false);
                    plot.show_as(ui, id, &title, |plot| {
                        for (k, name) in names.iter().enumerate() {
                            let points: Vec<[f64; 2]> = self
                                .samples
                                .iter()
                                .map(|s| [s.time_secs, value(s)[k]])
                                .collect();
                            plot.line(
                                Line::new(name.get(), PlotPoints::from(points))
                                    .color(palette::egui_color(palette::AXIS_COLORS[k]))
                                    .width(1.5),
                            );
                        }
                        plot.vline(VLine::new("", now).color(playhead));
                    });
                });
            }
        });
    }
}
