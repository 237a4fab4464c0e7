//! The `skinning` demo driven as a presenter would (its keys and sliders), checked through its
//! readouts against the closed forms of the twist rig, and through what it draws. No GPU.

use glam::Vec3;
use kaiten::anim::skin::{Method, SkinPose, rig};
use kaiten::demos::skinning::Skinning;
use kaiten::demos::{Demo, Shared};
use kaiten::render::{DrawData, Figure};
use std::time::{Duration, Instant};

/// Steps the demo until its measurements are in.
fn settle(demo: &mut Skinning) {
    let start = Instant::now();
    demo.update(0.0);
    while demo.busy() {
        assert!(
            start.elapsed() < Duration::from_secs(120),
            "the measurements finish"
        );
        std::thread::sleep(Duration::from_millis(2));
        demo.update(0.0);
    }
}

fn n(demo: &Skinning, id: &str) -> f64 {
    demo.number(id).unwrap_or_else(|e| panic!("{id}: {e}"))
}

/// LBS's volume ratio under a pure twist θ on the continuous cylinder (docs/skinning.md).
fn lbs_closed_form(theta_deg: f64) -> f64 {
    (11.0 + theta_deg.to_radians().cos()) / 12.0
}

#[test]
fn the_candy_wrapper_key_collapses_lbs_and_no_rotation_blend() {
    let mut d = Skinning::new();
    assert!(d.key(egui::Key::C));
    settle(&mut d);
    assert_eq!(n(&d, "twist"), 180.0);
    let lbs = n(&d, "lbs-volume");
    assert!(
        (lbs / 100.0 - lbs_closed_form(180.0)).abs() < 5e-4,
        "LBS at 180°: {lbs} %"
    );
    assert!(n(&d, "lbs-min-section") < 1e-9, "the section at w = ½");
    for m in ["dqs", "qexp", "alexa"] {
        let v = n(&d, &format!("{m}-volume"));
        assert!((v - 100.0).abs() < 1.0, "{m}: {v} %");
        let s = n(&d, &format!("{m}-min-section"));
        assert!((s - 100.0).abs() < 1e-6, "{m}: section {s} %");
    }
    let headlines: Vec<String> = d
        .readouts()
        .into_iter()
        .filter(|r| r.headline.is_some())
        .map(|r| r.id)
        .collect();
    assert_eq!(headlines, ["lbs-volume", "lbs-min-section", "qexp-volume"]);
}

#[test]
fn across_the_half_turn_the_rotation_blends_jump_and_lbs_does_not() {
    let mut d = Skinning::new();
    for side in [179.0, 181.0] {
        assert!(d.key(egui::Key::J));
        settle(&mut d);
        assert_eq!(n(&d, "twist"), side);
    }
    // LBS is linear in the joint's matrix: a vertex of weight w moves by w·|R(181°) − R(179°)|,
    // at most 2·sin 1° of the radius (the rigid top).
    let lbs = n(&d, "lbs-jump");
    let rigid = 200.0 * 1f64.to_radians().sin();
    assert!((lbs - rigid).abs() < 1e-9, "LBS: {lbs} % vs {rigid} %");
    // Each rotation blend turns the middle ring (w = ½) by +89.5° at 179° and by −89.5° at
    // 181° (the short way round): a vertex there moves by 2·sin 89.5° radii.
    let jump = 200.0 * 89.5f64.to_radians().sin();
    for m in ["dqs", "qexp", "alexa"] {
        let j = n(&d, &format!("{m}-jump"));
        assert!((j - jump).abs() < 1e-6, "{m}: {j} % vs {jump} %");
    }
}

#[test]
fn bending_pinches_lbs_and_the_rotation_blends_keep_the_volume() {
    let mut d = Skinning::new();
    assert!(d.key(egui::Key::B));
    settle(&mut d);
    assert_eq!((n(&d, "twist"), n(&d, "bend")), (0.0, 90.0));
    let lbs = n(&d, "lbs-volume");
    assert!(lbs < 97.0, "LBS bent 90°: {lbs} %");
    for m in ["dqs", "qexp", "alexa"] {
        let v = n(&d, &format!("{m}-volume"));
        assert!((v - 100.0).abs() < 0.01, "{m} bent 90°: {v} %");
    }
}

#[test]
fn the_plotted_sweep_follows_the_closed_form_for_lbs_and_stays_flat_for_the_others() {
    let mut d = Skinning::new();
    settle(&mut d);
    let sweep = d.sweep().expect("the sweep is measured");
    assert_eq!(sweep.bend_deg, 0.0);
    for (i, deg) in rig::SWEEP_DEG.iter().enumerate() {
        let lbs = sweep.curves[0][i].volume_ratio;
        assert!(
            (lbs - lbs_closed_form(*deg)).abs() < 5e-4,
            "LBS at {deg}°: {lbs}"
        );
        for (k, curve) in sweep.curves.iter().enumerate().skip(1) {
            let v = curve[i].volume_ratio;
            assert!((v - 1.0).abs() < 0.01, "method {k} at {deg}°: {v}");
        }
    }
    // The bend slider measures the curves again, at its bend.
    assert!(d.set_control("bend", 45.0));
    settle(&mut d);
    assert_eq!(d.sweep().expect("swept").bend_deg, 45.0);
}

/// What is drawn is what is measured: four skinned bunnies and four cylinders, one cell per
/// method, named above (`tests/anim/skin/gpu.rs` skins them on the GPU against the
/// reference); the view's bounds hold every vertex of the drawn meshes, by the reference.
#[test]
fn the_cells_draw_each_method_skinned() {
    let mut d = Skinning::new();
    assert!(d.key(egui::Key::C));
    settle(&mut d);
    let mut draw = DrawData::default();
    d.scene(&mut draw, &Shared::default());
    assert_eq!(draw.skinned.len(), 8, "a bunny and a cylinder per method");
    assert!(draw.is_finite());
    let methods: Vec<Method> = draw.skinned.iter().map(|s| s.pose.method()).collect();
    let pairs: Vec<Method> = Method::ALL.iter().flat_map(|&m| [m, m]).collect();
    assert_eq!(methods, pairs);
    let names: Vec<&str> = draw
        .labels
        .iter()
        .step_by(2)
        .map(|l| l.text.as_str())
        .collect();
    assert_eq!(names, ["LBS", "DQS", "talk's blend", "Alexa"]);
    // The drawn cylinders (48 segments, 20 rings a unit) at 180°, by the reference.
    let limb = rig::twist_rig_with(48, 20);
    let pose = SkinPose::new(&rig::twist_pose(std::f64::consts::PI, 0.0)).unwrap();
    let (centre, radius) = draw.bounds().expect("something is drawn");
    for (k, m) in Method::ALL.into_iter().enumerate() {
        let drawn = &draw.skinned[2 * k + 1];
        let moved = pose.skin(m, &limb.rest, &limb.influences).unwrap();
        let far = moved
            .iter()
            .map(|p| (drawn.transform.transform_point3(p.as_vec3()) - centre).length())
            .fold(0.0f32, f32::max);
        assert!(
            far <= radius,
            "{m:?}: a vertex {far} from the bounds' centre, radius {radius}"
        );
    }
}

/// D puts the built-in dance, on its body, in one row of four, one per method, each a figure
/// of the line-up, and plays it; D again brings the bunny and the cylinder back.
#[test]
fn the_dancer_key_plays_the_dance_skinned_four_ways() {
    let mut d = Skinning::new();
    assert!(d.key(egui::Key::D));
    let vertices = d.dancer_vertices().expect("the dancer is on show");
    assert!(vertices > 1000, "{vertices} vertices");
    let frame = |d: &Skinning| {
        let mut draw = DrawData::default();
        d.scene(&mut draw, &Shared::default());
        draw
    };
    let first = frame(&d);
    assert_eq!(first.skinned.len(), 4, "one dancer per method");
    assert_eq!(
        first.figures,
        (0..4).map(Figure::Skinned).collect::<Vec<_>>()
    );
    for (m, s) in Method::ALL.iter().zip(&first.skinned) {
        assert_eq!(s.pose.mesh().vertices(), vertices);
        assert_eq!(s.pose.method(), *m);
    }
    // One row: each dancer's outline to the right of the one before, as the camera first looks.
    let right = kaiten::render::OrbitCamera::first_right();
    let spans: Vec<(f32, f32)> = first
        .skinned
        .iter()
        .map(|s| {
            s.outline()
                .fold((f32::INFINITY, f32::NEG_INFINITY), |(lo, hi), p| {
                    (lo.min(p.dot(right)), hi.max(p.dot(right)))
                })
        })
        .collect();
    for w in spans.windows(2) {
        assert!(w[0].1 < w[1].0, "dancers side by side: {spans:?}");
    }
    for _ in 0..30 {
        d.update(1.0 / 60.0);
    }
    let later = frame(&d);
    assert!(later.is_finite());
    let moved = first.skinned[0]
        .outline()
        .zip(later.skinned[0].outline())
        .map(|(a, b)| (a - b).length())
        .fold(0.0f32, f32::max);
    assert!(moved > 1e-3, "the dance moves the body: {moved}");
    assert!(d.key(egui::Key::D));
    assert_eq!(d.dancer_vertices(), None);
    assert_eq!(frame(&d).skinned.len(), 8);
}

/// K shows the crowd: every dancer posed and drawn, dancers at different times in the clip,
/// and the frame time as a headline once two frames have passed; K again brings the cells back.
#[test]
fn the_crowd_key_poses_every_dancer_and_times_the_frame() {
    let mut d = Skinning::new();
    assert!(d.key(egui::Key::K));
    d.update(1.0 / 60.0);
    let mut draw = DrawData::default();
    d.scene(&mut draw, &Shared::default());
    assert_eq!(draw.skinned.len(), kaiten::demos::skinning::CROWD_SIZE);
    assert_eq!(d.crowd_dancers(), Some(kaiten::demos::skinning::CROWD_SIZE));
    assert!(draw.is_finite());
    // Two dancers in different poses: the same body moved would differ only by its place.
    let (a, b) = (&draw.skinned[0], &draw.skinned[1]);
    let (a, b): (Vec<Vec3>, Vec<Vec3>) = (a.outline().collect(), b.outline().collect());
    let offset = a[0] - b[0];
    let differ = a
        .iter()
        .zip(&b)
        .any(|(p, q)| (*p - *q - offset).length() > 1e-2);
    assert!(differ, "every dancer plays its own time");
    let readouts = d.readouts();
    let value = |id: &str| {
        readouts
            .iter()
            .find(|r| r.id == id)
            .and_then(|r| r.value.number())
    };
    assert_eq!(
        value("crowd"),
        Some(kaiten::demos::skinning::CROWD_SIZE as f64)
    );
    let frame = readouts.iter().find(|r| r.id == "crowd-frame-ms");
    assert!(frame.is_some_and(|r| r.headline.is_some() && r.value.number() > Some(0.0)));
    assert!(value("crowd-pose-ms").is_some_and(|ms| ms > 0.0));
    assert!(d.key(egui::Key::K));
    let mut draw = DrawData::default();
    d.scene(&mut draw, &Shared::default());
    assert_eq!(draw.skinned.len(), 8);
}
