//! The `skinning` demo driven as a presenter would (its keys and sliders), checked through its
//! readouts against the closed forms of the twist rig, and through what it draws. No GPU.

use glam::Vec3;
use kaiten::anim::skin::rig;
use kaiten::demos::skinning::Skinning;
use kaiten::demos::{Demo, Shared};
use kaiten::render::DrawData;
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
/// method, named above; at 180° of twist the drawn LBS cylinder's middle ring lies on its axis
/// and the dual-quaternion one keeps its radius.
#[test]
fn the_cells_draw_each_method_skinned() {
    let mut d = Skinning::new();
    assert!(d.key(egui::Key::C));
    settle(&mut d);
    let mut draw = DrawData::default();
    d.scene(&mut draw, &Shared::default());
    assert_eq!(draw.deformed.len(), 8, "a bunny and a cylinder per method");
    assert!(draw.is_finite());
    let names: Vec<&str> = draw
        .labels
        .iter()
        .step_by(2)
        .map(|l| l.text.as_str())
        .collect();
    assert_eq!(names, ["LBS", "DQS", "talk's blend", "Alexa"]);
    // The cylinders are the second mesh of each cell; the drawn rig has 48 vertices around
    // a ring and 20 rings per unit, so its ring at y = 2 (w = ½) starts at vertex 40·48.
    let middle = 40 * 48..41 * 48;
    let radius = |mesh: &kaiten::mesh::MeshData| {
        mesh.positions[middle.clone()]
            .iter()
            .map(|p| (Vec3::from(*p) - Vec3::new(0.0, 2.0, 0.0)).length())
            .fold(0.0f32, f32::max)
    };
    let lbs = radius(&draw.deformed[1].mesh);
    let dqs = radius(&draw.deformed[3].mesh);
    assert!(lbs < 1e-5, "LBS's middle ring: {lbs}");
    assert!((dqs - 1.0).abs() < 1e-5, "DQS's middle ring: {dqs}");
}

/// D puts the built-in dance, on its body, in every cell and plays it; D again brings the
/// bunny and the cylinder back.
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
    assert_eq!(first.deformed.len(), 4, "one dancer per method");
    for m in &first.deformed {
        assert_eq!(m.mesh.positions.len(), vertices);
    }
    for _ in 0..30 {
        d.update(1.0 / 60.0);
    }
    let later = frame(&d);
    assert!(later.is_finite());
    let moved = first.deformed[0]
        .mesh
        .positions
        .iter()
        .zip(&later.deformed[0].mesh.positions)
        .map(|(a, b)| (Vec3::from(*a) - Vec3::from(*b)).length())
        .fold(0.0f32, f32::max);
    assert!(moved > 1e-3, "the dance moves the body: {moved}");
    assert!(d.key(egui::Key::D));
    assert_eq!(d.dancer_vertices(), None);
    assert_eq!(frame(&d).deformed.len(), 8);
}

/// K shows the crowd: every dancer skinned and drawn, dancers at different times in the clip,
/// and the frame time as a headline once two frames have passed; K again brings the cells back.
#[test]
fn the_crowd_key_skins_every_dancer_and_times_the_frame() {
    let mut d = Skinning::new();
    assert!(d.key(egui::Key::K));
    d.update(1.0 / 60.0);
    let mut draw = DrawData::default();
    d.scene(&mut draw, &Shared::default());
    assert_eq!(draw.deformed.len(), kaiten::demos::skinning::CROWD_SIZE);
    assert!(draw.is_finite());
    // Two dancers in different poses: the same mesh moved would differ only by its place.
    let (a, b) = (&draw.deformed[0].mesh, &draw.deformed[1].mesh);
    let offset = Vec3::from(a.positions[0]) - Vec3::from(b.positions[0]);
    let differ = a
        .positions
        .iter()
        .zip(&b.positions)
        .any(|(p, q)| (Vec3::from(*p) - Vec3::from(*q) - offset).length() > 1e-2);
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
    assert!(value("crowd-skin-ms").is_some_and(|ms| ms > 0.0));
    assert!(d.key(egui::Key::K));
    let mut draw = DrawData::default();
    d.scene(&mut draw, &Shared::default());
    assert_eq!(draw.deformed.len(), 8);
}
