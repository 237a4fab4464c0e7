//! The `blend-space` demo checked through its own readouts (what the presenter reads), with no
//! GPU: one-hot weights and zero deviation at each sequence's own point, and the naive Euler
//! blend failing on the turning pair while the talk's form does not.

use kaiten::anim::blend_space::WeightScheme;
use kaiten::demos::Demo;
use kaiten::demos::blend_space::{BlendSpaceDemo, Preset};
use kaiten::readout::Readout;

/// The numbers of the readouts whose id starts with `prefix`, with their ids.
fn with_prefix(readouts: &[Readout], prefix: &str) -> Vec<(String, f64)> {
    readouts
        .iter()
        .filter(|r| r.id.starts_with(prefix))
        .map(|r| (r.id.clone(), r.value.number().expect("a number")))
        .collect()
}

#[test]
fn at_a_sequence_point_weights_are_one_hot_and_every_method_agrees() {
    let mut demo = BlendSpaceDemo::new();
    let points = demo.space().layout().points().to_vec();
    let (mut worst_deg, mut worst_naive_deg) = (0.0f64, 0.0f64);
    for scheme in WeightScheme::ALL {
        demo.set_scheme(scheme);
        for (i, &p) in points.iter().enumerate() {
            demo.set_point(p);
            let readouts = demo.readouts();
            let weights = with_prefix(&readouts, "weight-");
            assert_eq!(weights.len(), 1, "{scheme:?} at point {i}: {weights:?}");
            assert_eq!(weights[0].1, 1.0, "{scheme:?} at point {i}");
            assert_eq!(demo.weights()[i], 1.0);
            let deviations = with_prefix(&readouts, "delta-");
            // nlerp, quaternion + expmap, naive Euler; now and over the cycle. Not exactly 0:
            // between two frames the naive blend interpolates the channels and the others the
            // frames' quaternions (measured: walks ≤ 0.0015°, dance 0.0105°, the jump's fast
            // swing 0.31°), so the naive bound is looser.
            assert_eq!(deviations.len(), 6, "{deviations:?}");
            for (id, value) in deviations {
                let bound = if id.contains("naive") {
                    worst_naive_deg = worst_naive_deg.max(value);
                    0.5
                } else {
                    worst_deg = worst_deg.max(value);
                    1e-4
                };
                assert!(value < bound, "{scheme:?} at point {i}: {id} = {value}°");
            }
        }
    }
    println!(
        "largest deviation at a sequence's own point: {worst_deg:.2e}° (naive Euler {worst_naive_deg:.2e}°)"
    );
}

#[test]
fn on_the_turning_pair_the_naive_euler_blend_strays_and_the_talks_form_does_not() {
    let mut demo = BlendSpaceDemo::new();
    demo.load(Preset::TurningPair);
    let readouts = demo.readouts();
    let value = |id: &str| kaiten::readout::number(&readouts, id).unwrap_or_else(|e| panic!("{e}"));
    let weights: Vec<f64> = with_prefix(&readouts, "weight-")
        .iter()
        .map(|r| r.1)
        .collect();
    assert_eq!(weights.len(), 2);
    assert!(
        (weights[0] - 0.7).abs() < 1e-9 && (weights[1] - 0.3).abs() < 1e-9,
        "{weights:?}"
    );
    let naive = value("delta-naive-euler-cycle-max");
    let expmap = value("delta-quat-expmap-cycle-max");
    let nlerp = value("delta-nlerp-cycle-max");
    println!(
        "turning pair 0.3/0.7: naive {naive:.2}°, quat+expmap {expmap:.2e}°, nlerp {nlerp:.2e}°"
    );
    assert!(naive > 20.0, "naive Euler should fail visibly: {naive}°");
    assert!(
        expmap < 1e-6,
        "two inputs: the talk's form is the geodesic blend: {expmap}°"
    );
    assert!(nlerp < 0.05, "{nlerp}°");
    assert!(value("foot-sliding-mean") > 0.0);
}

#[test]
fn animating_the_blend_point_changes_the_pose_smoothly() {
    let mut demo = BlendSpaceDemo::new();
    assert!(demo.key(egui::Key::P), "P toggles the path");
    demo.update(1.0 / 60.0); // the blend point jumps onto the path's start
    let first = demo.weights().to_vec();
    let mut changed = false;
    for _ in 0..240 {
        let before = demo.weights().to_vec();
        demo.update(1.0 / 60.0);
        let step = before
            .iter()
            .zip(demo.weights())
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        assert!(step < 0.05, "a weight jumped by {step} in one frame");
        changed |= demo.weights() != first.as_slice();
    }
    assert!(changed, "the blend point moves along its path");
}
