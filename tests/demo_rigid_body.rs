//! The rigid-body demo's readouts: the numbers a presenter reads must be the physics.

use kaiten::demos::Demo;
use kaiten::demos::rigid_body::RigidBodyDemo;

fn readout(demo: &RigidBodyDemo, id: &str) -> f64 {
    demo.number(id).unwrap_or_else(|e| panic!("{e}"))
}

fn run(demo: &mut RigidBodyDemo, secs: f32) {
    for _ in 0..(secs * 60.0).round() as usize {
        demo.update(1.0 / 60.0);
    }
}

#[test]
fn readouts_show_conservation_drift_and_the_flip_period() {
    let mut demo = RigidBodyDemo::new();
    run(&mut demo, 20.0);
    assert!((readout(&demo, "time") - 20.0).abs() < 1e-9);
    // Lie splitting conserves |L| to rounding; RK4 to high order; explicit Euler gains energy
    // and the implicit step loses it.
    assert!(readout(&demo, "lie-splitting-momentum-drift").abs() < 1e-9);
    assert!(readout(&demo, "rk4-momentum-drift").abs() < 1e-3);
    assert!(readout(&demo, "explicit-euler-energy-drift") > 1.0);
    assert!(readout(&demo, "implicit-gyroscopic-energy-drift") < -1.0);
    let analytic = readout(&demo, "flip-period-analytic");
    eprintln!("analytic flip period {analytic} s");
    let measured = readout(&demo, "flip-period-measured");
    assert!(
        (measured / analytic - 1.0).abs() < 0.05,
        "measured flip period {measured} s vs analytic {analytic} s"
    );
    // The bunny's mass at 1000 kg/m³ is its volume in m³ times 1000.
    assert!((readout(&demo, "mass") - 1000.0 * readout(&demo, "volume")).abs() < 1e-9);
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
    let energy_before = readout(&demo, "lie-splitting-energy-drift");
    let momentum_before = readout(&demo, "angular-momentum");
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
    assert!(readout(&demo, "lie-splitting-momentum-drift").abs() < 1e-9);
    assert!(energy_before.abs() < 1e-3);
    let momentum_after = readout(&demo, "angular-momentum");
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
