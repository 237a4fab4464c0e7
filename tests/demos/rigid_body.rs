//! The rigid-body demo's readouts: the numbers a presenter reads must be the physics.

use crate::common;

use kaiten::demos::Demo;
use kaiten::demos::rigid_body::RigidBodyDemo;
use kaiten::readout::slug;

fn run(demo: &mut RigidBodyDemo, secs: f32) {
    for _ in 0..(secs * 60.0).round() as usize {
        demo.update(1.0 / 60.0);
    }
}

#[test]
fn readouts_show_conservation_drift_and_the_flip_period() {
    let mut demo = RigidBodyDemo::new();
    run(&mut demo, 20.0);
    assert!((demo.number("time").unwrap() - 20.0).abs() < 1e-9);
    // Lie splitting conserves |L| to rounding; RK4 to high order; explicit Euler gains energy
    // and the implicit step loses it.
    assert!(demo.number("lie-splitting-momentum-drift").unwrap().abs() < 1e-9);
    assert!(demo.number("rk4-momentum-drift").unwrap().abs() < 1e-3);
    assert!(demo.number("explicit-euler-energy-drift").unwrap() > 1.0);
    assert!(demo.number("implicit-gyroscopic-energy-drift").unwrap() < -1.0);
    let analytic = demo.number("flip-period-analytic").unwrap();
    eprintln!("analytic flip period {analytic} s");
    let measured = demo.number("flip-period-measured").unwrap();
    assert!(
        (measured / analytic - 1.0).abs() < 0.05,
        "measured flip period {measured} s vs analytic {analytic} s"
    );
    // The bunny's mass at 1000 kg/m³ is its volume in m³ times 1000.
    assert!((demo.number("mass").unwrap() - 1000.0 * demo.number("volume").unwrap()).abs() < 1e-9);
}

#[test]
fn scrubbing_back_replays_the_same_run() {
    let mut scrubbed = RigidBodyDemo::new();
    run(&mut scrubbed, 8.0);
    if let Some(t) = scrubbed.timeline() {
        t.time_secs = 3.0;
    }
    scrubbed.update(0.0);
    let mut fresh = RigidBodyDemo::new();
    run(&mut fresh, 3.0);
    let (a, b) = (scrubbed.readouts(), fresh.readouts());
    assert_eq!(a.len(), b.len());
    for (x, y) in a.iter().zip(&b) {
        assert_eq!(x.id, y.id);
        let (xv, yv) = (x.value.number(), y.value.number());
        assert!(
            match (xv, yv) {
                (Some(a), Some(b)) => (a - b).abs() < 1e-9,
                _ => x.value == y.value,
            },
            "{}: {:?} vs {:?}",
            x.id,
            x.value,
            y.value
        );
    }
}

#[test]
fn dragging_a_body_gives_every_body_the_same_impulse_and_is_replayed() {
    use glam::Vec3;
    use kaiten::render::Ray;
    let mut demo = RigidBodyDemo::new();
    run(&mut demo, 1.0);
    let energy_before = demo.number("lie-splitting-energy-drift").unwrap();
    let momentum_before = demo.number("angular-momentum").unwrap();
    // The middle body sits at (0, 1.4, 0); grab it from the front, off-centre, and drag sideways.
    let ray = |x: f32| Ray {
        origin: Vec3::new(x, 1.7, 10.0),
        dir: Vec3::NEG_Z,
    };
    assert!(demo.pointer_pressed(ray(0.0)));
    demo.pointer_dragged(ray(0.6));
    run(&mut demo, 0.5);
    // Drift is measured against the conserving body after an impulse, so it stays near zero,
    // while the impulse itself shows in the absolute numbers of every body alike.
    assert!(demo.number("lie-splitting-momentum-drift").unwrap().abs() < 1e-9);
    assert!(energy_before.abs() < 1e-3);
    let momentum_after = demo.number("angular-momentum").unwrap();
    assert!(
        (momentum_after / momentum_before - 1.0).abs() > 0.01,
        "the drag changed |L| only from {momentum_before} to {momentum_after}"
    );
    // Replaying from the start (scrub to 0 and back) reproduces the dragged run exactly.
    let after: Vec<f64> = demo
        .readouts()
        .iter()
        .filter_map(|r| r.value.number())
        .collect();
    demo.timeline().unwrap().time_secs = 0.0;
    demo.update(0.0);
    demo.timeline().unwrap().time_secs = 1.5;
    demo.update(0.0);
    let replayed: Vec<f64> = demo
        .readouts()
        .iter()
        .filter_map(|r| r.value.number())
        .collect();
    for (a, b) in after.iter().zip(&replayed) {
        assert!((a - b).abs() < 1e-9, "{a} vs {b}");
    }
}

/// The Euler-angle-rates body shares explicit Euler's ω update, so its energy and |L| curves are
/// explicit Euler's; what tells it apart is its orientation, measured against the reference
/// (RK4 at dt/16). On the gimbal-lock preset the ZYX pitch passes ±90° twice a turn and the
/// rate map's 1/cos(pitch) throws the Euler-angle body off at each pass.
#[test]
fn gimbal_lock_preset_breaks_only_the_euler_angle_rates() {
    let mut demo = RigidBodyDemo::new();
    // The default preset is the intermediate-axis flip; the next one is the gimbal-lock spin.
    assert!(demo.key(egui::Key::P));
    run(&mut demo, 10.0);
    let error = |name: &str| {
        demo.number(&format!("{}-orientation-error", slug(name)))
            .unwrap()
    };
    let [explicit, implicit, rk4, lie, naive] = [
        "explicit Euler",
        "implicit gyroscopic",
        "RK4",
        "Lie splitting",
        "Euler-angle rates",
    ]
    .map(error);
    eprintln!(
        "orientation error after 10 s: explicit Euler {explicit:.4}°, implicit {implicit:.4}°, \
         RK4 {rk4:.2e}°, Lie splitting {lie:.4}°, Euler-angle rates {naive:.2}°"
    );
    // The quaternion integrators stay on the reference; the Euler-angle one is tens of degrees off.
    assert!(rk4 < 0.01, "RK4 {rk4}°");
    assert!(lie < 0.5, "Lie splitting {lie}°");
    assert!(naive > 10.0, "Euler-angle rates only {naive}° off");
    // Same ω update, different orientation: the Euler-angle body is not explicit Euler's twin.
    assert!(
        naive > explicit + 10.0,
        "Euler-angle rates {naive}° vs explicit Euler {explicit}°"
    );
    // Its energy and |L| drift are explicit Euler's, by construction.
    for what in ["energy-drift", "momentum-drift"] {
        let a = demo.number(&format!("explicit-euler-{what}")).unwrap();
        let b = demo.number(&format!("euler-angle-rates-{what}")).unwrap();
        assert!((a - b).abs() < 1e-9, "{what}: {a} vs {b}");
    }
}

/// The Euler-angle body's error is made where the pitch passes ±90°, in jumps, not spread over
/// the turn: nearly all of its growth falls in the frames where the reference's |pitch| is above
/// 75° (about a sixth of the time), and it is as close as explicit Euler before the first pass.
#[test]
fn euler_angle_error_jumps_where_the_pitch_passes_ninety_degrees() {
    let mut demo = RigidBodyDemo::new();
    assert!(demo.key(egui::Key::P));
    let naive = |demo: &RigidBodyDemo| demo.number("euler-angle-rates-orientation-error").unwrap();
    let pitch = |demo: &RigidBodyDemo| demo.number("reference-pitch").unwrap().abs();
    let (mut near, mut far, mut near_frames) = (0.0f64, 0.0f64, 0usize);
    let (mut before_first_pass, mut passed, mut max_pitch) = (0.0f64, false, 0.0f64);
    let (mut error, mut p) = (naive(&demo), pitch(&demo));
    let frames = 600;
    for _ in 0..frames {
        demo.update(1.0 / 60.0);
        let (e, q) = (naive(&demo), pitch(&demo));
        let grew = (e - error).max(0.0);
        if p.max(q) > 75.0 {
            near += grew;
            near_frames += 1;
            passed = passed || q > 85.0;
        } else {
            far += grew;
        }
        if !passed {
            before_first_pass = before_first_pass.max(e);
        }
        max_pitch = max_pitch.max(q);
        (error, p) = (e, q);
    }
    eprintln!(
        "Euler-angle rates over 10 s: error grew {near:.2}° in the {near_frames} of {frames} \
         frames with |pitch| > 75°, {far:.2}° in the others; {before_first_pass:.3}° before the \
         first pass; max sampled |pitch| {max_pitch:.2}°"
    );
    assert!(max_pitch > 85.0, "the pitch only reached {max_pitch}°");
    assert!(near_frames < frames / 4);
    assert!(near > 10.0, "only {near}° of growth near the singularity");
    assert!(
        near > 4.0 * far,
        "{near}° near the singularity, {far}° elsewhere"
    );
    assert!(
        before_first_pass < 0.1,
        "{before_first_pass}° before the first pass"
    );
}

/// The real Stanford scan, loaded as `--mesh` loads it (`None` when the data is absent).
fn stanford_scan() -> Option<kaiten::mesh::MeshData> {
    let path = common::data::data_path("bunny/stanford-bunny.obj")?;
    Some(kaiten::mesh::load_obj(&path).expect("the Stanford scan loads"))
}

/// The scan's five holes are closed before the mass properties, so the demo has mass and
/// inertia for it and the intermediate-axis preset flips with the analytic period.
#[test]
fn the_stanford_scan_is_closed_and_flips_with_its_analytic_period() {
    let Some(scan) = stanford_scan() else {
        return;
    };
    let mut demo = RigidBodyDemo::new();
    demo.open_mesh(&scan);
    run(&mut demo, 40.0);
    assert_eq!(demo.number("holes-closed").unwrap(), 5.0);
    let (mass, volume) = (demo.number("mass").unwrap(), demo.number("volume").unwrap());
    assert!(mass.is_finite() && mass > 0.0 && volume > 0.0);
    assert!((mass - 1000.0 * volume).abs() < 1e-9);
    let analytic = demo.number("flip-period-analytic").unwrap();
    let measured = demo.number("flip-period-measured").unwrap();
    eprintln!("Stanford scan: {mass:.2} kg, flip period {measured:.4} s, analytic {analytic:.4} s");
    assert!(
        (measured / analytic - 1.0).abs() < 0.01,
        "measured flip period {measured} s vs analytic {analytic} s"
    );
    // The flip is real: the energy of the non-conserving bodies moves, as on the bundled bunny.
    assert!(demo.number("explicit-euler-energy-drift").unwrap() > 1.0);
}

#[test]
fn angular_acceleration_is_the_rate_of_change_of_omega() {
    // The ω-plot body (RK4) during the flip, where ω changes fastest; a central difference of
    // the ω readouts over two fixed steps against the dω/dt readout at the middle one.
    let mut demo = RigidBodyDemo::new();
    run(&mut demo, 5.0);
    let dt = kaiten::physics::rigid_body::DT_SECS;
    let omega =
        |demo: &RigidBodyDemo| [1, 2, 3].map(|k| demo.number(&format!("omega-{k}")).unwrap());
    let step = |demo: &mut RigidBodyDemo| {
        let t = demo.number("time").unwrap();
        demo.timeline().expect("a clock").time_secs = (t + dt) as f32;
        demo.update(0.0);
    };
    let before = omega(&demo);
    step(&mut demo);
    let alpha = [1, 2, 3].map(|k| demo.number(&format!("alpha-{k}")).unwrap());
    step(&mut demo);
    let after = omega(&demo);
    let scale = alpha.iter().fold(0.0f64, |m, a| m.max(a.abs()));
    assert!(scale > 1e-3, "the body's ω changes: |dω/dt| {scale}");
    for k in 0..3 {
        let difference = (after[k] - before[k]) / (2.0 * dt);
        assert!(
            (difference - alpha[k]).abs() < 1e-3 * scale,
            "dω{}/dt: readout {} vs finite difference {difference}",
            k + 1,
            alpha[k]
        );
    }
}
