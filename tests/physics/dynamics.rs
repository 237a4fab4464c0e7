//! Euler's equations: conservation laws, the intermediate-axis flip, and the failures the demo
//! shows on purpose (explicit Euler gains energy; Euler-angle rates break at gimbal lock).

use glam::{DQuat, DVec3};
use kaiten::physics::rigid_body::{
    Integrator, RigidBody, orientation_error, torque_free_period, zyx_angles,
};

const DT: f64 = 1.0 / 120.0;
/// A T-handle-like body: three clearly distinct moments.
const MOMENTS: DVec3 = DVec3::new(1.0, 2.0, 3.0);

fn tumbling_body() -> RigidBody {
    RigidBody::new(
        MOMENTS,
        DQuat::from_scaled_axis(DVec3::new(0.2, 0.4, -0.3)),
        DVec3::new(1.0, -0.7, 2.0),
    )
}

/// A spin about the intermediate axis, slightly perturbed: the Dzhanibekov flip.
fn flipping_body() -> RigidBody {
    RigidBody::new(MOMENTS, DQuat::IDENTITY, DVec3::new(0.01, 3.0, 0.01))
}

/// Runs `steps` torque-free steps and returns the largest relative drift of |L|, of the world
/// vector L, and of the energy, against their initial values.
fn drifts(integrator: Integrator, steps: usize) -> (f64, f64, f64) {
    let mut body = tumbling_body();
    let (l0, e0) = (body.angular_momentum_in_world(), body.kinetic_energy());
    let (mut norm, mut vector, mut energy) = (0.0f64, 0.0f64, 0.0f64);
    for _ in 0..steps {
        body.step(integrator, DT, DVec3::ZERO);
        let l = body.angular_momentum_in_world();
        norm = norm.max((l.length() / l0.length() - 1.0).abs());
        vector = vector.max((l - l0).length() / l0.length());
        energy = energy.max((body.kinetic_energy() / e0 - 1.0).abs());
    }
    (norm, vector, energy)
}

#[test]
fn conserving_integrators_keep_angular_momentum_over_ten_thousand_steps() {
    for integrator in [Integrator::Rk4, Integrator::LieSplitting] {
        let (norm, vector, energy) = drifts(integrator, 10_000);
        eprintln!(
            "{}: |L| drift {norm:.2e}, L drift {vector:.2e}, energy drift {energy:.2e}",
            integrator.label()
        );
        assert!(norm < 1e-6, "{}: |L| drifted {norm:e}", integrator.label());
        assert!(
            vector < 1e-4,
            "{}: L drifted {vector:e}",
            integrator.label()
        );
        assert!(
            energy < 1e-4,
            "{}: energy drifted {energy:e}",
            integrator.label()
        );
    }
    // The splitting is exact per sub-step: only rounding moves |L|.
    let (norm, _, _) = drifts(Integrator::LieSplitting, 10_000);
    assert!(norm < 1e-12, "splitting |L| drift {norm:e}");
}

#[test]
fn explicit_euler_gains_energy_and_the_implicit_step_does_not() {
    let mut explicit = tumbling_body();
    let mut implicit = tumbling_body();
    let e0 = explicit.kinetic_energy();
    for _ in 0..10_000 {
        explicit.step(Integrator::ExplicitEuler, DT, DVec3::ZERO);
        implicit.step(Integrator::ImplicitGyroscopic, DT, DVec3::ZERO);
    }
    let gain = explicit.kinetic_energy() / e0 - 1.0;
    let loss = 1.0 - implicit.kinetic_energy() / e0;
    eprintln!(
        "explicit Euler energy {gain:+.2e}, implicit gyroscopic {:+.2e}",
        -loss
    );
    assert!(
        gain > 0.05,
        "explicit Euler should visibly gain energy, gained {gain:e}"
    );
    assert!(
        loss > 0.0 && loss < 0.5,
        "implicit step should lose a little energy, lost {loss:e}"
    );
    assert!(implicit.omega_in_body.is_finite() && implicit.world_from_body.is_finite());
}

/// Mean time between every second sign change of ω₂ (the flip and the flip back).
fn measured_flip_period(integrator: Integrator, dt: f64, duration: f64) -> f64 {
    let mut body = flipping_body();
    let mut crossings = Vec::new();
    let mut t = 0.0;
    let mut prev = body.omega_in_body.y;
    while t < duration {
        body.step(integrator, dt, DVec3::ZERO);
        t += dt;
        let w = body.omega_in_body.y;
        if prev.signum() != w.signum() {
            // Linear interpolation of the crossing inside the step.
            crossings.push(t - dt * w / (w - prev));
        }
        prev = w;
    }
    assert!(
        crossings.len() >= 5,
        "{}: only {} flips",
        integrator.label(),
        crossings.len()
    );
    let n = (crossings.len() - 1) / 2 * 2;
    (crossings[n] - crossings[0]) / (n as f64 / 2.0)
}

#[test]
fn intermediate_axis_flip_period_matches_the_reference() {
    let body = flipping_body();
    let analytic = torque_free_period(body.principal_moments, body.omega_in_body).unwrap();
    let duration = 6.0 * analytic;
    let reference = measured_flip_period(Integrator::Rk4, DT / 100.0, duration);
    eprintln!("flip period: analytic {analytic:.4} s, RK4 at dt/100 {reference:.4} s");
    // The reference and the elliptic-integral formula are independent: they must agree closely.
    assert!((reference / analytic - 1.0).abs() < 1e-3);
    for integrator in [
        Integrator::Rk4,
        Integrator::LieSplitting,
        Integrator::ImplicitGyroscopic,
    ] {
        let period = measured_flip_period(integrator, DT, duration);
        let err = period / reference - 1.0;
        eprintln!(
            "  {} at dt = 1/120: {period:.4} s ({:+.2}%)",
            integrator.label(),
            100.0 * err
        );
        assert!(
            err.abs() < 0.05,
            "{}: period off by {err:e}",
            integrator.label()
        );
    }
}

/// Angle between two orientations in radians.
fn angle_between(a: DQuat, b: DQuat) -> f64 {
    2.0 * a.dot(b).abs().min(1.0).acos()
}

#[test]
fn euler_angle_rates_work_away_from_gimbal_lock_and_break_near_it() {
    let run = |start: DQuat, omega: DVec3| {
        let mut naive = RigidBody::new(MOMENTS, start, omega);
        let mut exact = naive;
        let mut worst = 0.0f64;
        for _ in 0..240 {
            naive.step(Integrator::EulerAngleRates, DT, DVec3::ZERO);
            exact.step(Integrator::Rk4, DT, DVec3::ZERO);
            assert!(naive.world_from_body.is_finite());
            worst = worst.max(angle_between(naive.world_from_body, exact.world_from_body));
        }
        worst
    };
    // Far from lock: both are first/fourth order approximations of the same motion.
    let calm = run(DQuat::IDENTITY, DVec3::new(0.3, 0.1, 0.2));
    // The body's x axis is tipped to ±90° pitch and spun about its y axis: the pitch rate crosses
    // the singularity, where the naive rates divide by cos(pitch) ≈ 0.
    let locked = run(
        DQuat::from_rotation_y(std::f64::consts::FRAC_PI_2 - 1e-3),
        DVec3::new(0.0, 0.0, 2.0),
    );
    eprintln!(
        "Euler-rate error: calm {:.3}°, near gimbal lock {:.3}°",
        calm.to_degrees(),
        locked.to_degrees()
    );
    assert!(calm.to_degrees() < 0.5);
    assert!(locked > 10.0 * calm.max(1e-6));
}

#[test]
fn orientation_error_is_the_angle_between_poses_whatever_the_sign() {
    let a = DQuat::from_scaled_axis(DVec3::new(0.3, -0.2, 0.5));
    let turn = DQuat::from_axis_angle(DVec3::new(1.0, 2.0, 2.0).normalize(), 0.25);
    assert!((orientation_error(a, a * turn) - 0.25).abs() < 1e-12);
    assert!((orientation_error(a, -(a * turn)) - 0.25).abs() < 1e-12);
    assert!(orientation_error(a, a) < 1e-15);
    // Precise near zero, where acos of a dot product loses half the digits.
    let tiny = DQuat::from_rotation_z(1e-9);
    assert!((orientation_error(a, a * tiny) / 1e-9 - 1.0).abs() < 1e-6);
}

/// The demo's gimbal-lock preset with moments 1, 2, 3: a major-axis spin (4 rad/s, a 2 % wobble
/// about the intermediate axis) with L along world +y and the minor axis starting along world x,
/// so the minor axis sweeps through world ∓z and the ZYX pitch through ±90° twice a turn. Every
/// integrator against RK4 at dt/16 over 20 s; the Euler-angle body's error is made at the passes.
#[test]
fn euler_angle_rates_break_where_the_pitch_passes_ninety_degrees() {
    let omega = DVec3::new(0.0, 0.08, 4.0);
    let l = MOMENTS * omega;
    let start = RigidBody::new(
        MOMENTS,
        DQuat::from_rotation_x(l.y.atan2(l.z) - std::f64::consts::FRAC_PI_2),
        omega,
    );
    let up = start.angular_momentum_in_world().normalize();
    assert!((up - DVec3::Y).length() < 1e-12, "L points along {up}");
    let mut bodies = Integrator::ALL.map(|_| start);
    let mut reference = start;
    let mut worst = [0.0f64; 5];
    let mut max_pitch = 0.0f64;
    // The Euler-angle body's error growth in steps near the singularity and elsewhere.
    let (mut previous, mut near, mut far) = (0.0f64, 0.0f64, 0.0f64);
    for _ in 0..2400 {
        for (body, integrator) in bodies.iter_mut().zip(Integrator::ALL) {
            body.step(integrator, DT, DVec3::ZERO);
        }
        let mut step_pitch = 0.0f64;
        for _ in 0..16 {
            reference.step(Integrator::Rk4, DT / 16.0, DVec3::ZERO);
            step_pitch = step_pitch.max(zyx_angles(reference.world_from_body).y.abs());
        }
        max_pitch = max_pitch.max(step_pitch);
        for (w, body) in worst.iter_mut().zip(&bodies) {
            *w = w.max(orientation_error(
                body.world_from_body,
                reference.world_from_body,
            ));
        }
        let error = orientation_error(bodies[4].world_from_body, reference.world_from_body);
        if step_pitch.to_degrees() > 75.0 {
            near += (error - previous).max(0.0);
        } else {
            far += (error - previous).max(0.0);
        }
        previous = error;
    }
    let worst = worst.map(f64::to_degrees);
    let (near, far) = (near.to_degrees(), far.to_degrees());
    eprintln!(
        "max |pitch| of the reference {:.3}°; Euler-angle error growth {near:.2}° with \
         |pitch| > 75°, {far:.2}° elsewhere",
        max_pitch.to_degrees()
    );
    for (integrator, w) in Integrator::ALL.iter().zip(worst) {
        eprintln!("  {}: worst orientation error {w:.4}°", integrator.label());
    }
    assert!(max_pitch.to_degrees() > 89.5);
    let [explicit, implicit, rk4, lie, naive] = worst;
    assert!(rk4 < 0.01 && lie < 0.05, "RK4 {rk4}°, Lie {lie}°");
    assert!(naive > 4.0, "Euler-angle rates only {naive}° off");
    assert!(
        naive > 4.0 * explicit.max(implicit),
        "{naive}° vs {explicit}°, {implicit}°"
    );
    assert!(
        near > 2.5 * far,
        "{near}° near the singularity, {far}° elsewhere"
    );
}
