//! Torque-free and driven rotation of a rigid body: Euler's equations I·ω̇ + ω × (I·ω) = τ.
//!
//! The body frame is the principal frame, so the inertia tensor is `diag(principal_moments)`.
//! The pose is a unit quaternion `world_from_body`; angular velocity `omega_in_body` is a rotation
//! vector per second (expmap), so one step turns the body by `exp(ω·dt)`. Several integrators
//! run side by side in the demo because they fail in instructive, different ways:
//!
//! | integrator | conserves |L| | energy |
//! |---|---|---|
//! | [`Integrator::ExplicitEuler`] | no | grows (the classic blow-up) |
//! | [`Integrator::ImplicitGyroscopic`] | decays slowly | decays slowly (stable; Catto, GDC 2015) |
//! | [`Integrator::Rk4`] | to high order | to high order |
//! | [`Integrator::LieSplitting`] | exactly (rounding only) | bounded, no drift |
//! | [`Integrator::EulerAngleRates`] | no | breaks near gimbal lock |

use crate::rotation::{Axis, EulerConvention};
use glam::{DMat3, DQuat, DVec3};

/// The Euler convention of the naive integrator: yaw–pitch–roll, intrinsic ZYX.
const NAIVE_CONVENTION: EulerConvention = EulerConvention::intrinsic([Axis::Z, Axis::Y, Axis::X]);

/// |cos(pitch)| below which the naive integrator's rates are clamped (not infinite) at gimbal lock.
const GIMBAL_COS_FLOOR: f64 = 1e-9;

/// How a body's state is advanced by one step.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Integrator {
    /// ω ← ω + dt·ω̇(ω), then q ← q·exp(ω_old·dt). First order; gains energy every step.
    ExplicitEuler,
    /// Catto's implicit gyroscopic step: one Newton iteration on
    /// I(ω₂ − ω₁) + dt·ω₂ × (I·ω₂) = 0, torque added explicitly. Unconditionally stable; it loses
    /// a little energy and momentum instead of gaining them.
    ImplicitGyroscopic,
    /// Classical RK4 on ω; the orientation advances by exp of the RK4-weighted mean ω.
    Rk4,
    /// Symmetric splitting into exact rotations about each principal axis (McLachlan 1993,
    /// Reich 1994): every sub-step is an exact rotation, so |L| is conserved to rounding and the
    /// energy error stays bounded. Torque enters as half kicks before and after.
    LieSplitting,
    /// The naive way: integrate the rates of ZYX Euler angles. The rate map divides by
    /// cos(pitch), so the body's motion breaks down as the pitch nears ±90°.
    EulerAngleRates,
}

impl Integrator {
    /// Every integrator, in the order the demo lists them.
    pub const ALL: [Integrator; 5] = [
        Integrator::ExplicitEuler,
        Integrator::ImplicitGyroscopic,
        Integrator::Rk4,
        Integrator::LieSplitting,
        Integrator::EulerAngleRates,
    ];

    /// Short label for plots and tables.
    pub fn label(self) -> &'static str {
        match self {
            Integrator::ExplicitEuler => "explicit Euler",
            Integrator::ImplicitGyroscopic => "implicit gyroscopic",
            Integrator::Rk4 => "RK4",
            Integrator::LieSplitting => "Lie splitting",
            Integrator::EulerAngleRates => "Euler-angle rates",
        }
    }
}

/// Fixed simulation step, 1/120 s.
pub const DT_SECS: f64 = 1.0 / 120.0;
/// RK4 steps of the reference solution per simulation step (it runs at dt/16).
pub const REFERENCE_SUBSTEPS: u32 = 16;
/// Density of the solid: water, with the mesh scaled to a bounding radius of 1 m.
pub const DENSITY_KG_PER_M3: f64 = 1000.0;

/// One [`DT_SECS`] step of each body of `bodies` with its integrator ([`Integrator::ALL`]
/// order), torque-free, and of `reference` with RK4 at dt / [`REFERENCE_SUBSTEPS`]: the
/// rigid-body demo's step, and the rigid-body claim's.
pub fn step_side_by_side(bodies: &mut [RigidBody; 5], reference: &mut RigidBody) {
    for (body, integrator) in bodies.iter_mut().zip(Integrator::ALL) {
        body.step(integrator, DT_SECS, DVec3::ZERO);
    }
    let h = DT_SECS / f64::from(REFERENCE_SUBSTEPS);
    for _ in 0..REFERENCE_SUBSTEPS {
        reference.step(Integrator::Rk4, h, DVec3::ZERO);
    }
}

/// Start states of the rigid-body demo (and the rigid-body claim of `kaiten claims`), each
/// about one principal axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SpinPreset {
    /// Spin about the axis of largest moment: stable.
    MajorAxis,
    /// Spin about the axis of smallest moment: stable too (for a rigid body).
    MinorAxis,
    /// Spin about the intermediate axis with a small wobble: the Dzhanibekov flip.
    IntermediateAxis,
    /// A major-axis spin with a 2% wobble about the intermediate axis, turned so that the
    /// angular momentum is vertical (world +y) and the minor axis starts along world x: the
    /// minor axis then sweeps the horizontal plane (to within a third of a degree of nutation)
    /// and points along world ∓z twice per turn, where the ZYX pitch is ±90° and the
    /// Euler-angle rate map divides by cos(pitch) = 0.
    GimbalLock,
}

impl SpinPreset {
    /// Every preset, in the order the demo's P key steps through them.
    pub const ALL: [SpinPreset; 4] = [
        SpinPreset::MajorAxis,
        SpinPreset::MinorAxis,
        SpinPreset::IntermediateAxis,
        SpinPreset::GimbalLock,
    ];

    /// The demo's button text.
    pub fn label(self) -> &'static str {
        match self {
            SpinPreset::MajorAxis => "spin: major axis (stable)",
            SpinPreset::MinorAxis => "spin: minor axis (stable)",
            SpinPreset::IntermediateAxis => "spin: intermediate axis (flip)",
            SpinPreset::GimbalLock => "spin: pitch ±90° (gimbal lock)",
        }
    }

    /// Start orientation (world from body). The principal frame as modelled, except for the
    /// gimbal-lock preset: a turn about body x (the minor axis, left along world x) that takes
    /// the body-frame angular momentum (0, I₂ω₂, I₃ω₃) to world +y, so that the minor axis
    /// stays (nearly) perpendicular to L, in the horizontal plane, through world ∓z.
    pub fn start_orientation(self, principal_axes: DMat3, principal_moments: DVec3) -> DQuat {
        match self {
            SpinPreset::GimbalLock => {
                let l = principal_moments * self.omega_in_body();
                DQuat::from_rotation_x(l.y.atan2(l.z) - std::f64::consts::FRAC_PI_2)
            }
            _ => DQuat::from_mat3(&principal_axes),
        }
    }

    /// Body-frame angular velocity (rad/s): 4 rad/s about the preset's axis plus a 2% wobble.
    pub fn omega_in_body(self) -> DVec3 {
        let wobble = 0.08;
        match self {
            SpinPreset::MinorAxis => DVec3::new(4.0, wobble, wobble),
            SpinPreset::IntermediateAxis => DVec3::new(wobble, 4.0, wobble),
            SpinPreset::MajorAxis => DVec3::new(wobble, wobble, 4.0),
            SpinPreset::GimbalLock => DVec3::new(0.0, wobble, 4.0),
        }
    }
}

/// A rigid body's rotational state in its principal frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RigidBody {
    /// Principal moments of inertia (I₁, I₂, I₃), all positive.
    pub principal_moments: DVec3,
    /// Orientation: body coordinates to world coordinates.
    pub world_from_body: DQuat,
    /// Angular velocity in body coordinates (radians per second, a rotation vector per second).
    pub omega_in_body: DVec3,
    /// The naive integrator's own state: intrinsic ZYX angles (yaw, pitch, roll), radians. It is
    /// the source of `world_from_body` for that integrator and unused by the others.
    euler_zyx: DVec3,
}

impl RigidBody {
    /// A body at `world_from_body` spinning at `omega_in_body`.
    pub fn new(principal_moments: DVec3, world_from_body: DQuat, omega_in_body: DVec3) -> Self {
        let world_from_body = world_from_body.normalize();
        Self {
            principal_moments,
            world_from_body,
            omega_in_body,
            euler_zyx: zyx_angles(world_from_body),
        }
    }

    /// Body-frame angular momentum I·ω.
    pub fn angular_momentum_in_body(&self) -> DVec3 {
        self.principal_moments * self.omega_in_body
    }

    /// World-frame angular momentum L = R·I·ω (constant when no torque acts).
    pub fn angular_momentum_in_world(&self) -> DVec3 {
        self.world_from_body * self.angular_momentum_in_body()
    }

    /// Rotational kinetic energy ½ ω·I·ω.
    pub fn kinetic_energy(&self) -> f64 {
        0.5 * self.omega_in_body.dot(self.angular_momentum_in_body())
    }

    /// The angular acceleration dω/dt in body coordinates under `torque_in_world` (rad/s²):
    /// Euler's equations solved for ω̇, the rate of change of the expmap angular velocity.
    pub fn angular_acceleration_in_body(&self, torque_in_world: DVec3) -> DVec3 {
        self.omega_dot(
            self.omega_in_body,
            self.world_from_body.inverse() * torque_in_world,
        )
    }

    /// Applies an angular impulse (torque × duration) given in world coordinates.
    pub fn apply_angular_impulse(&mut self, impulse_in_world: DVec3) {
        let in_body = self.world_from_body.inverse() * impulse_in_world;
        self.omega_in_body += in_body / self.principal_moments;
    }

    /// Advances the state by `dt` seconds under a constant world-frame torque.
    pub fn step(&mut self, integrator: Integrator, dt: f64, torque_in_world: DVec3) {
        match integrator {
            Integrator::ExplicitEuler => {
                let torque = self.world_from_body.inverse() * torque_in_world;
                let omega_old = self.omega_in_body;
                self.omega_in_body += dt * self.omega_dot(omega_old, torque);
                self.advance_orientation(omega_old * dt);
            }
            Integrator::ImplicitGyroscopic => {
                let torque = self.world_from_body.inverse() * torque_in_world;
                self.omega_in_body = self.implicit_gyroscopic(self.omega_in_body, dt)
                    + dt * torque / self.principal_moments;
                self.advance_orientation(self.omega_in_body * dt);
            }
            Integrator::Rk4 => {
                let torque = self.world_from_body.inverse() * torque_in_world;
                let w = self.omega_in_body;
                let k1 = self.omega_dot(w, torque);
                let k2 = self.omega_dot(w + 0.5 * dt * k1, torque);
                let k3 = self.omega_dot(w + 0.5 * dt * k2, torque);
                let k4 = self.omega_dot(w + dt * k3, torque);
                let w2 = w + 0.5 * dt * k1;
                let w3 = w + 0.5 * dt * k2;
                let w4 = w + dt * k3;
                // The orientation turns by the RK4-weighted mean of the stage velocities.
                let mean_omega = (w + 2.0 * w2 + 2.0 * w3 + w4) / 6.0;
                self.omega_in_body = w + dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
                self.advance_orientation(mean_omega * dt);
            }
            Integrator::LieSplitting => {
                self.apply_angular_impulse(0.5 * dt * torque_in_world);
                let h = 0.5 * dt;
                for (axis, duration) in [(0, h), (1, h), (2, dt), (1, h), (0, h)] {
                    self.free_rotation_about_principal_axis(axis, duration);
                }
                self.apply_angular_impulse(0.5 * dt * torque_in_world);
            }
            Integrator::EulerAngleRates => {
                let torque = self.world_from_body.inverse() * torque_in_world;
                let omega_old = self.omega_in_body;
                self.omega_in_body += dt * self.omega_dot(omega_old, torque);
                self.euler_zyx += dt * zyx_rates(self.euler_zyx, omega_old);
                self.world_from_body = NAIVE_CONVENTION.to_quat(self.euler_zyx);
            }
        }
    }

    /// ω̇ = I⁻¹(τ − ω × Iω), all in body coordinates.
    fn omega_dot(&self, omega: DVec3, torque_in_body: DVec3) -> DVec3 {
        let inertia = self.principal_moments;
        (torque_in_body - omega.cross(inertia * omega)) / inertia
    }

    /// One Newton step of Catto's implicit gyroscopic update from ω₁ (body frame).
    fn implicit_gyroscopic(&self, omega: DVec3, dt: f64) -> DVec3 {
        let inertia = glam::DMat3::from_diagonal(self.principal_moments);
        let l = inertia * omega;
        let f = dt * omega.cross(l);
        let jacobian = inertia + dt * (skew(omega) * inertia - skew(l));
        if jacobian.determinant().abs() < 1e-300 {
            return omega;
        }
        omega - jacobian.inverse() * f
    }

    /// Exact torque-free flow of the sub-Hamiltonian L_i²/(2I_i) for `duration` seconds: the body
    /// turns about principal axis `axis` at ω_i = L_i/I_i, and the body-frame momentum turns back
    /// by the same angle, so L in the world is unchanged.
    fn free_rotation_about_principal_axis(&mut self, axis: usize, duration: f64) {
        let unit = [DVec3::X, DVec3::Y, DVec3::Z][axis];
        let angle = self.omega_in_body[axis] * duration;
        let turn = DQuat::from_axis_angle(unit, angle);
        let momentum = turn.inverse() * self.angular_momentum_in_body();
        self.omega_in_body = momentum / self.principal_moments;
        self.world_from_body = (self.world_from_body * turn).normalize();
    }

    /// q ← q·exp(rotation vector), renormalised against rounding drift.
    fn advance_orientation(&mut self, rotation_in_body: DVec3) {
        self.world_from_body =
            (self.world_from_body * DQuat::from_scaled_axis(rotation_in_body)).normalize();
        self.euler_zyx = zyx_angles(self.world_from_body);
    }
}

/// The angle in radians (0..π) of the rotation that takes orientation `a` to orientation `b`:
/// how far apart two bodies' poses are, whichever of ±q each quaternion holds. Computed as
/// 2·atan2(|v|, |w|) of a⁻¹·b, which keeps its precision near 0 (unlike acos of a dot product).
pub fn orientation_error(a: DQuat, b: DQuat) -> f64 {
    let d = a.inverse() * b;
    2.0 * DVec3::new(d.x, d.y, d.z).length().atan2(d.w.abs())
}

/// Cross-product matrix: `skew(a) * b == a.cross(b)`.
fn skew(a: DVec3) -> glam::DMat3 {
    glam::DMat3::from_cols(
        DVec3::new(0.0, a.z, -a.y),
        DVec3::new(-a.z, 0.0, a.x),
        DVec3::new(a.y, -a.x, 0.0),
    )
}

/// Intrinsic ZYX angles of a quaternion (yaw, pitch, roll), radians: the naive integrator's
/// state. Its rates are singular where the pitch is ±90°.
pub fn zyx_angles(q: DQuat) -> DVec3 {
    NAIVE_CONVENTION.extract(q).angles
}

/// Rates of intrinsic ZYX angles (ψ, θ, φ) for a body angular velocity. Singular at cos θ = 0;
/// there the divisor is clamped to ±[`GIMBAL_COS_FLOOR`] so the rates are huge but finite.
fn zyx_rates(angles: DVec3, omega_in_body: DVec3) -> DVec3 {
    let (theta, phi) = (angles.y, angles.z);
    let (sin_phi, cos_phi) = phi.sin_cos();
    let mut cos_theta = theta.cos();
    if cos_theta.abs() < GIMBAL_COS_FLOOR {
        cos_theta = GIMBAL_COS_FLOOR.copysign(cos_theta);
    }
    let [w1, w2, w3] = omega_in_body.to_array();
    let yaw_rate = (w2 * sin_phi + w3 * cos_phi) / cos_theta;
    let pitch_rate = w2 * cos_phi - w3 * sin_phi;
    let roll_rate = w1 + yaw_rate * theta.sin();
    DVec3::new(yaw_rate, pitch_rate, roll_rate)
}

/// The analytic period of ω for a torque-free body (Landau & Lifshitz, Mechanics §37), with
/// distinct moments I₁ < I₂ < I₃ (sorted here). The intermediate-axis flip repeats with this
/// period: ω₂ changes sign twice per period. Returns `None` for a symmetric body or a pure spin
/// exactly on the separatrix, where the motion is not periodic.
pub fn torque_free_period(principal_moments: DVec3, omega_in_body: DVec3) -> Option<f64> {
    let mut pairs = [0, 1, 2].map(|i| (principal_moments[i], omega_in_body[i]));
    pairs.sort_by(|a, b| a.0.total_cmp(&b.0));
    let [(i1, _), (i2, _), (i3, _)] = pairs;
    if !(i1 < i2 && i2 < i3) {
        return None;
    }
    let two_e: f64 = pairs.iter().map(|(i, w)| i * w * w).sum();
    let m2: f64 = pairs.iter().map(|(i, w)| i * i * w * w).sum();
    // Two regimes, depending on which side of the separatrix M² = 2E·I₂ the state lies.
    let (lambda2, k2) = if m2 > two_e * i2 {
        (
            (i3 - i2) * (m2 - two_e * i1) / (i1 * i2 * i3),
            (i2 - i1) * (two_e * i3 - m2) / ((i3 - i2) * (m2 - two_e * i1)),
        )
    } else {
        (
            (i2 - i1) * (two_e * i3 - m2) / (i1 * i2 * i3),
            (i3 - i2) * (m2 - two_e * i1) / ((i2 - i1) * (two_e * i3 - m2)),
        )
    };
    if !(lambda2 > 0.0 && (0.0..1.0).contains(&k2)) {
        return None;
    }
    Some(4.0 * complete_elliptic_k(k2) / lambda2.sqrt())
}

/// Complete elliptic integral of the first kind K(m), m = k², by the arithmetic–geometric mean.
fn complete_elliptic_k(m: f64) -> f64 {
    let (mut a, mut g) = (1.0f64, (1.0 - m).sqrt());
    for _ in 0..64 {
        if (a - g).abs() <= 1e-16 * a {
            break;
        }
        (a, g) = (0.5 * (a + g), (a * g).sqrt());
    }
    std::f64::consts::PI / (2.0 * a)
}
