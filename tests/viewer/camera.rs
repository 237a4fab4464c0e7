//! Orbit camera and picking rays, and framing a clip whole.

use crate::common;

use glam::{Vec2, Vec3};
use kaiten::demos::{Demo, REGISTRY, Shared};
use kaiten::headless::Headless;
use kaiten::mocap::Motion;
use kaiten::render::{DrawData, OrbitCamera};

#[test]
fn the_centre_ray_hits_the_target_and_projects_to_the_centre() {
    let mut camera = OrbitCamera::default();
    camera.frame(Vec3::new(1.0, 2.0, 3.0), 0.5, 0.0, 16.0 / 9.0);
    let ray = camera.ray(Vec2::ZERO, 16.0 / 9.0);
    let t = ray
        .hit_sphere(camera.target, 0.1)
        .expect("centre ray hits the target");
    assert!((ray.origin + ray.dir * t - camera.target).length() < 0.11);
    let clip = camera.clip_from_world(16.0 / 9.0) * camera.target.extend(1.0);
    assert!((clip.truncate() / clip.w).truncate().length() < 1e-4);
}

#[test]
fn picking_takes_the_nearest_sphere_and_misses_off_to_the_side() {
    let camera = OrbitCamera::default();
    let ray = camera.ray(Vec2::ZERO, 1.0);
    let near = camera.target + (camera.eye() - camera.target) * 0.5;
    assert_eq!(ray.pick_nearest(&[camera.target, near], 0.2), Some(1));
    let side = camera.ray(Vec2::new(0.9, 0.9), 1.0);
    assert_eq!(side.pick_nearest(&[camera.target], 0.2), None);
}

#[test]
fn orbit_keeps_distance_and_pitch_stays_below_the_pole() {
    let mut camera = OrbitCamera::default();
    let d = (camera.eye() - camera.target).length();
    camera.orbit(Vec2::new(300.0, 10_000.0));
    assert!(((camera.eye() - camera.target).length() - d).abs() < 1e-4);
    assert!(camera.pitch < std::f32::consts::FRAC_PI_2);
    camera.zoom(100.0);
    assert!(camera.distance < d, "wheel up zooms in");
}

#[test]
fn a_plane_hit_lies_on_the_plane() {
    let camera = OrbitCamera::default();
    let ray = camera.ray(Vec2::new(0.2, -0.3), 1.5);
    let p = ray
        .hit_plane(Vec3::ZERO, Vec3::Y)
        .expect("looking down at the ground");
    assert!(p.y.abs() < 1e-4);
}

/// The aspect of demo `id`'s 3D view in the shell at the snapshot tests' window size.
fn view_aspect(id: &str) -> f32 {
    let mut headless = Headless::new([960, 540]).expect("a GPU adapter (llvmpipe will do)");
    headless.viewer().select(id).expect("a registered demo");
    headless.frame(0.0);
    let rect = headless.viewer().view_rect();
    rect.width() / rect.height()
}

/// Frames the default camera on `demo`'s extent as the shell does (first show, F, a new file),
/// moves it with the demo's follow point each frame as the shell does ([`Demo::follow`]), and
/// checks that every joint and bone end drawn in every frame of `motion` projects inside the
/// view of `aspect`, and that the content reaches a fair part of it.
fn assert_every_frame_in_view(demo: &mut dyn Demo, motion: &Motion, aspect: f32, what: &str) {
    // As the shell: the demo updates, then the frame is framed.
    demo.update(0.0);
    let (centre, radius) = demo.extent().expect("a clip demo has an extent");
    let mut camera = OrbitCamera::default();
    camera.frame(centre, radius, demo.across(), aspect);
    let mut followed = demo.follow();
    let frame_secs = motion.clip.frame_time_secs();
    let mut reach = 0.0f32;
    for f in 0..motion.clip.frame_count() {
        demo.timeline().expect("plays a clip").time_secs = f as f32 * frame_secs;
        demo.update(0.0);
        if let (Some(now), Some(before)) = (demo.follow(), followed) {
            camera.target += now - before;
        }
        followed = demo.follow();
        let clip_from_world = camera.clip_from_world(aspect);
        let mut draw = DrawData::default();
        demo.scene(&mut draw, &Shared::default());
        let points = draw
            .meshes
            .iter()
            .map(|m| m.transform.w_axis.truncate())
            .chain(draw.lines.iter().flat_map(|l| [l.a, l.b]));
        for p in points {
            let clip = clip_from_world * p.extend(1.0);
            assert!(clip.w > 0.0, "{what}, frame {f}: {p} behind the eye");
            let ndc = clip.truncate() / clip.w;
            reach = reach.max(ndc.x.abs()).max(ndc.y.abs());
            assert!(
                ndc.x.abs() <= 1.0 && ndc.y.abs() <= 1.0,
                "{what}, frame {f}: {p} lands at {ndc} outside the view"
            );
        }
    }
    eprintln!("{what}: largest |ndc| {reach:.3}");
    // Never lost in the distance.
    assert!(reach > 0.3, "{what}: framed far too small ({reach})");
}

#[test]
fn a_clip_is_framed_whole_over_every_frame() {
    let dance = kaiten::mocap::procedural::dance();
    // CMU 01_01 (ASF units, starting far from the origin) and the 131 walk (3ds Max export).
    let files: Vec<(&str, Motion)> = common::data::mocap_dir()
        .map(|dir| {
            let load = |file: &str, asf: Option<&str>| {
                let asf = asf.map(|a| dir.join(a));
                kaiten::mocap::load(&dir.join(file), asf.as_deref()).expect("the file reads")
            };
            vec![
                ("cmu_01_01.amc", load("cmu_01_01.amc", Some("cmu_01.asf"))),
                (
                    "cmu_131_01_walk_3dsmax.bvh",
                    load("cmu_131_01_walk_3dsmax.bvh", None),
                ),
            ]
        })
        .unwrap_or_default();
    // Every demo that plays a clip, on the built-in dance; the two viewers also on the files.
    for id in ["fk-speed", "ik", "smoothing", "compression", "motion"] {
        let aspect = view_aspect(id);
        let build = REGISTRY[REGISTRY.index_of(id).expect("registered")].build;
        assert_every_frame_in_view(build().as_mut(), &dance, aspect, &format!("{id}, dance"));
        if !matches!(id, "motion" | "fk-speed") {
            continue;
        }
        for (name, motion) in &files {
            let mut demo = build();
            assert!(demo.open_motion(motion, name));
            assert_every_frame_in_view(demo.as_mut(), motion, aspect, &format!("{id}, {name}"));
        }
    }
}
