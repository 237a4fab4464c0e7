//! The `ik` demo driven as a presenter would (keys, a grabbed and dragged handle), checked
//! through its readouts and F-curve samples, and against `kaiten ik` run as a process. No GPU.

use glam::{DQuat, DVec3, Vec2, Vec3};
use kaiten::anim::ik::{Param, gimbal_trap, pose_ref};
use kaiten::demos::ik::IkDemo;
use kaiten::demos::{Demo, Shared};
use kaiten::mocap::procedural;
use kaiten::render::{DrawData, OrbitCamera, Ray};
use kaiten::ui::palette::{AXIS_ANGLE_VIOLET, EULER_RED, EXPMAP_WHITE, INCREMENTAL_BLUE};
use std::process::Command;

/// `kaiten ik --builtin dance ARGS --json`, parsed.
fn cli(args: &[String]) -> serde_json::Value {
    let out = Command::new(env!("CARGO_BIN_EXE_kaiten"))
        .args(["ik", "--builtin", "dance", "--json"])
        .args(args)
        .output()
        .expect("runs kaiten");
    assert!(
        out.status.success(),
        "kaiten ik {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("one JSON document")
}

/// The demo's residual (mm) and iteration readouts of every solver equal what `kaiten ik`
/// prints for the same frame, chain and targets.
fn assert_agrees_with_cli(demo: &IkDemo, what: &str) {
    for (param, name) in [
        (Param::Euler, "Euler"),
        (Param::ExpMap, "expmap"),
        (Param::Incremental, "incremental"),
        (Param::AxisAngle, "axis-angle"),
    ] {
        let args = demo.cli_args(param).expect("a start the CLI can reproduce");
        let doc = cli(&args);
        let cli_mm = doc["effectors"]
            .as_array()
            .expect("effectors")
            .iter()
            .map(|e| e["residual_mm"].as_f64().expect("residual_mm"))
            .fold(0.0, f64::max);
        let demo_mm = demo
            .number(&format!("{}-residual", name.to_lowercase()))
            .unwrap();
        assert!(
            (demo_mm - cli_mm).abs() <= 1e-9 * cli_mm.max(1.0),
            "{what}, {name}: demo {demo_mm} mm, kaiten ik {cli_mm} mm ({args:?})"
        );
        assert_eq!(
            demo.number(&format!("{}-iterations", name.to_lowercase()))
                .unwrap(),
            doc["iterations"].as_f64().expect("iterations"),
            "{what}, {name}: iterations ({args:?})"
        );
    }
}

#[test]
fn readouts_agree_with_kaiten_ik_on_the_same_frame_and_targets() {
    let mut demo = IkDemo::new();
    assert_agrees_with_cli(&demo, "default frame");
    // Another frame and a target that needs the spine as well as the arm.
    demo.set_frame(123);
    let (_, left) = demo.targets()[0].clone();
    demo.set_target(0, left + DVec3::new(3.0, -4.0, 5.5));
    demo.update(0.0);
    assert_agrees_with_cli(&demo, "frame 123, dragged");
    demo.key(egui::Key::T);
    assert_agrees_with_cli(&demo, "gimbal trap");
}

#[test]
fn trap_preset_shows_euler_stuck_while_expmap_converges() {
    let mut demo = IkDemo::new();
    assert!(demo.key(egui::Key::T), "T is the demo's trap key");
    demo.update(1.0 / 60.0);
    let euler_mm = demo.number("euler-residual").unwrap();
    let expmap_mm = demo.number("expmap-residual").unwrap();
    let incremental_mm = demo.number("incremental-residual").unwrap();
    assert!(
        euler_mm > 100.0,
        "Euler should stall far away: {euler_mm} mm"
    );
    assert_eq!(
        demo.number("euler-iterations").unwrap(),
        0.0,
        "Euler cannot step"
    );
    assert!(expmap_mm < 0.1, "expmap converges: {expmap_mm} mm");
    assert!(
        incremental_mm < 0.1,
        "incremental converges: {incremental_mm} mm"
    );
    assert!(euler_mm > 1000.0 * expmap_mm);
    // R goes back to the clip frame, where both solve the default targets.
    assert!(demo.key(egui::Key::R));
    assert!(demo.number("euler-residual").unwrap() < 1.0);
}

#[test]
fn dragging_off_the_trap_makes_the_euler_curves_jump_and_expmap_stay_smooth() {
    let mut demo = IkDemo::new();
    demo.key(egui::Key::T);
    demo.update(1.0 / 60.0);
    // Half a degree off the trap, sideways (as tests/anim/ik_solver.rs), set as a drag would.
    let skel = procedural::dance().skeleton;
    let trap = gimbal_trap(&skel).expect("CMU names");
    let pivot = kaiten::anim::fk::world_positions(&skel, pose_ref(&trap.start))[trap.joint];
    let arm = trap.effector.target - pivot.as_dvec3();
    let sideways = trap.lost_axis.cross(arm).normalize();
    let dragged = pivot.as_dvec3() + DQuat::from_axis_angle(sideways, 0.5f64.to_radians()) * arm;
    demo.set_target(0, dragged);
    demo.update(1.0 / 60.0);
    let jump = |param| {
        let curve = demo.curve(param);
        let [.., (_, a), (_, b)] = curve[..] else {
            panic!("{param}: fewer than two samples");
        };
        (0..3).map(|k| (a[k] - b[k]).abs()).fold(0.0, f64::max)
    };
    assert!(jump(Param::Euler) > 30.0, "Euler: {}°", jump(Param::Euler));
    assert!(
        jump(Param::ExpMap) < 2.0,
        "expmap: {}°",
        jump(Param::ExpMap)
    );
}

#[test]
fn a_grabbed_handle_follows_the_pointer_and_both_solvers_follow_it() {
    let mut demo = IkDemo::new();
    let (name, start) = demo.targets()[0].clone();
    assert_eq!(name, "LeftHand");
    // Looking down -Z at the handle from in front of the character.
    let eye = start.as_vec3() + Vec3::new(0.0, 0.0, 100.0);
    let ray_to = |p: Vec3| Ray {
        origin: eye,
        dir: (p - eye).normalize(),
    };
    assert!(
        !demo.pointer_pressed(ray_to(start.as_vec3() + Vec3::new(30.0, 0.0, 0.0))),
        "a miss does not capture the drag"
    );
    assert!(demo.pointer_pressed(ray_to(start.as_vec3())), "grabs");
    let moves = [
        Vec3::new(1.0, 0.5, 0.0),
        Vec3::new(2.0, 1.5, 0.0),
        Vec3::new(3.0, 2.0, 0.0),
    ];
    for delta in moves {
        demo.pointer_dragged(ray_to(start.as_vec3() + delta));
        demo.update(1.0 / 60.0);
        let (_, now) = demo.targets()[0].clone();
        assert!(
            (now - (start + delta.as_dvec3())).length() < 1e-3,
            "the handle stays under the pointer in its plane: {now} vs {}",
            start + delta.as_dvec3()
        );
        for name in ["Euler", "expmap"] {
            let mm = demo
                .number(&format!("{}-residual", name.to_lowercase()))
                .unwrap();
            assert!(mm < 0.5, "{name} follows: {mm} mm");
        }
    }
    // J nudges the active handle 2 cm (of a 1.7 m person) along -x.
    let (_, before) = demo.targets()[0].clone();
    assert!(demo.key(egui::Key::J));
    demo.update(1.0 / 60.0);
    let (_, after) = demo.targets()[0].clone();
    let mm = kaiten::anim::ik::millimetre(&skel_of_dance());
    assert!(((before.x - after.x) / mm - 20.0).abs() < 1e-9);
    assert!(demo.number("expmap-residual").unwrap() < 0.5);
}

fn skel_of_dance() -> kaiten::mocap::Skeleton {
    procedural::dance().skeleton
}

/// Whether the scene drawn now holds a skeleton (bones) in `color`.
fn draws_in(demo: &IkDemo, color: [f32; 4]) -> bool {
    let mut draw = DrawData::default();
    demo.scene(&mut draw, &Shared::default());
    draw.meshes
        .iter()
        .any(|m| m.mesh == kaiten::render::MeshKind::Bone && m.color == color)
}

#[test]
fn it_opens_with_the_white_and_red_skeletons_and_a_toggles_axis_angle() {
    // The shell's opening state (E on Euler curves) must already show the slide's comparison.
    let mut demo = IkDemo::new();
    assert!(draws_in(&demo, EXPMAP_WHITE), "white (expmap) on show");
    assert!(draws_in(&demo, EULER_RED), "red (Euler) on show");
    assert!(!draws_in(&demo, INCREMENTAL_BLUE) && !draws_in(&demo, AXIS_ANGLE_VIOLET));
    // Axis-angle (optimised in axis-angle, then a quaternion) is solved and read out always,
    // drawn in violet with A.
    let mm = demo.number("axis-angle-residual").unwrap();
    assert!(mm < 0.5, "axis-angle reaches the default targets: {mm} mm");
    assert!(demo.key(egui::Key::A));
    assert!(draws_in(&demo, AXIS_ANGLE_VIOLET), "A shows violet");
    assert!(draws_in(&demo, EXPMAP_WHITE) && draws_in(&demo, EULER_RED));
    assert!(demo.key(egui::Key::A));
    assert!(!draws_in(&demo, AXIS_ANGLE_VIOLET), "A again hides it");
}

/// The handle dragged as the window drags it: the viewer's camera framing the demo in a
/// 1280×720 view, the handle grabbed where it is drawn, the pointer moved 200 px in steps of
/// 10; after each step the handle is drawn under the pointer.
#[test]
fn a_200_px_drag_keeps_the_handle_under_the_cursor_on_screen() {
    let mut demo = IkDemo::new();
    let (w, h) = (1280.0, 720.0);
    let aspect = w / h;
    let (centre, radius) = demo.extent().expect("an extent");
    let mut camera = OrbitCamera::default();
    camera.frame(centre, radius, demo.across(), aspect);
    let clip = camera.clip_from_world(aspect);
    let to_px = |p: Vec3| {
        let ndc = clip.project_point3(p);
        Vec2::new((ndc.x + 1.0) * 0.5 * w, (1.0 - ndc.y) * 0.5 * h)
    };
    let ray = |px: Vec2| {
        camera.ray(
            Vec2::new(px.x / w * 2.0 - 1.0, 1.0 - px.y / h * 2.0),
            aspect,
        )
    };
    let grab = to_px(demo.handles()[0]);
    assert!(
        demo.pointer_pressed(ray(grab)),
        "grabs the handle where it is drawn"
    );
    for step in 1..=20 {
        let cursor = grab + Vec2::new(-8.0, -6.0) * step as f32;
        demo.pointer_dragged(ray(cursor));
        demo.update(1.0 / 60.0);
        let drawn = to_px(demo.handles()[0]);
        assert!(
            (drawn - cursor).length() < 0.5,
            "{} px: the handle is drawn at {drawn}, the cursor at {cursor}",
            step * 10
        );
    }
}

/// The angle (degrees) of joint `j`'s rotation in expmap's last solve against the start pose.
fn turned(demo: &IkDemo, start: &kaiten::mocap::Pose, j: usize) -> f64 {
    let solved = demo
        .solution(Param::ExpMap)
        .expect("a solve")
        .pose
        .rotations[j];
    f64::from(solved.angle_between(start.rotations[j]).to_degrees())
}

/// A target beyond the chain's reach is flagged (drawn red, the reach drawn, a readout) and
/// the solvers aim at the nearest point they can reach: pulled three times as far, the spine
/// turns as much as reaching that point needs (within a degree), not more.
#[test]
fn a_target_beyond_reach_is_flagged_and_the_spine_turns_no_more_than_reaching_needs() {
    let mut demo = IkDemo::new();
    let skel = skel_of_dance();
    let start = procedural::dance().clip.frame(demo.frame_index()).to_pose();
    let lower_back = skel.find("LowerBack").expect("LowerBack");
    let base = kaiten::anim::fk::world_positions(&skel, pose_ref(&start))[lower_back].as_dvec3();
    assert!(!demo.out_of_reach(0), "the default target is within reach");
    assert!(
        demo.number("out-of-reach").is_err(),
        "no out-of-reach readout"
    );
    let (_, hand) = demo.targets()[0].clone();
    let out = (hand - base).normalize();
    let height = f64::from(skel.body_height());
    let mut spine = Vec::new();
    for far in [1.0, 3.0] {
        demo.set_target(0, hand + out * far * height);
        demo.update(1.0 / 60.0);
        assert!(
            demo.out_of_reach(0),
            "{far} body heights out is beyond reach"
        );
        let gap = demo
            .number("out-of-reach")
            .expect("an out-of-reach readout");
        assert!(gap > 500.0 * far, "{far} body heights out: {gap} mm beyond");
        let mut draw = DrawData::default();
        demo.scene(&mut draw, &Shared::default());
        assert!(
            draw.meshes
                .iter()
                .any(|m| m.color == kaiten::ui::palette::UNREACHABLE_RED),
            "the target is drawn red"
        );
        assert!(
            draw.lines
                .iter()
                .filter(|l| l.color == kaiten::ui::palette::UNREACHABLE_RED)
                .count()
                > 64,
            "the reach is drawn"
        );
        spine.push(turned(&demo, &start, lower_back));
    }
    eprintln!(
        "LowerBack turned {:.3}° (1 body height out), {:.3}° (3)",
        spine[0], spine[1]
    );
    // Near the straight chain the elbow may settle a little either way: within a degree.
    assert!(
        (spine[0] - spine[1]).abs() < 1.0,
        "pulling harder bent the spine: {spine:?}"
    );
    // Back within reach, the flag goes.
    demo.set_target(0, hand);
    demo.update(1.0 / 60.0);
    assert!(!demo.out_of_reach(0));
}

/// The orange trap text is on while Euler is stuck and goes when the target is dragged where
/// Euler reaches it (turned about an axis Euler still has); T brings it back.
#[test]
fn the_trap_text_goes_when_the_trap_is_gone() {
    let mut demo = IkDemo::opening();
    assert!(demo.trapped(), "the opening shows the trap");
    let skel = skel_of_dance();
    let trap = gimbal_trap(&skel).expect("CMU names");
    let pivot = kaiten::anim::fk::world_positions(&skel, pose_ref(&trap.start))[trap.joint];
    let arm = trap.effector.target - pivot.as_dvec3();
    let kept = arm.cross(trap.lost_axis).normalize();
    let hand = kaiten::anim::fk::world_positions(&skel, pose_ref(&trap.start))[trap.effector.joint];
    let away = pivot.as_dvec3()
        + DQuat::from_axis_angle(kept, 30f64.to_radians()) * (hand.as_dvec3() - pivot.as_dvec3());
    demo.set_target(0, away);
    demo.update(1.0 / 60.0);
    let euler = demo.number("euler-residual").unwrap();
    assert!(!demo.out_of_reach(0));
    assert!(
        euler < 1.0,
        "Euler reaches a target off the trap: {euler} mm"
    );
    assert!(!demo.trapped(), "the trap text is gone");
    demo.key(egui::Key::T);
    assert!(demo.trapped(), "T is the trap again");
}
