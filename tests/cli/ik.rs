//! `kaiten ik` end to end: the built binary run as a process. Its JSON agrees with the library
//! solve, the solved positions put the effector on its target, a root chain leaves the rest of
//! the body where FK of the frame puts it, the trap preset stalls Euler only, and bad arguments
//! give a clear message and a failure status.

use glam::DVec3;
use kaiten::anim::fk::world_positions;
use kaiten::anim::ik::{Chain, Effector, Param, Settings, Solver};
use kaiten::mocap::{bvh, procedural};
use serde_json::Value;
use std::process::{Command, Output};

use crate::common;

fn ik(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_kaiten"))
        .arg("ik")
        .args(args)
        .output()
        .expect("kaiten runs")
}

fn json(args: &[&str]) -> Value {
    let out = ik(args);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("one JSON document")
}

fn vec3(v: &Value) -> DVec3 {
    let a: Vec<f64> = v
        .as_array()
        .expect("array")
        .iter()
        .map(|x| x.as_f64().expect("number"))
        .collect();
    DVec3::new(a[0], a[1], a[2])
}

#[test]
fn json_agrees_with_the_library_and_reaches_the_target() {
    let doc = json(&[
        "--builtin",
        "dance",
        "--frame",
        "300",
        "--target",
        "LeftHand=12,20,3",
        "--param",
        "euler",
        "--json",
    ]);
    let motion = procedural::dance();
    let skel = &motion.skeleton;
    let hand = skel.find("LeftHand").expect("LeftHand");
    let solver = Solver::new(
        skel,
        Chain::whole_body(skel, &[]),
        Settings::for_skeleton(skel, Param::Euler),
    )
    .expect("valid");
    let target = DVec3::new(12.0, 20.0, 3.0);
    let sol = solver
        .solve(motion.clip.frame(300), &[Effector::at_joint(hand, target)])
        .expect("valid");
    assert_eq!(doc["iterations"].as_u64(), Some(sol.iterations as u64));
    assert_eq!(doc["converged"].as_bool(), Some(true));
    let e = &doc["effectors"][0];
    assert_eq!(e["name"], "LeftHand");
    // serde_json's default float parsing may be off by one ulp, hence the 1e-12.
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * b.abs().max(1e-300);
    assert!(close(
        e["residual"].as_f64().expect("number"),
        sol.residuals[0]
    ));
    assert!(e["residual_mm"].as_f64().expect("number") < 1.0);
    let history: Vec<f64> = doc["history"]
        .as_array()
        .expect("array")
        .iter()
        .map(|v| v.as_f64().expect("number"))
        .collect();
    assert_eq!(history.len(), sol.history.len());
    assert!(history.iter().zip(&sol.history).all(|(a, b)| close(*a, *b)));
    let names = doc["points"].as_array().expect("array");
    assert_eq!(names.len(), skel.joint_count() + skel.end_sites.len());
    assert_eq!(names[hand], "LeftHand");
    let reached = vec3(&doc["positions"][hand]);
    assert!((reached - target).length() < 1e-3, "{reached}");
}

#[test]
fn a_root_chain_on_a_real_file_moves_only_the_chain() {
    let Some(dir) = common::data::mocap_dir() else {
        return;
    };
    let file = dir.join("cmu_01_01_jumps.bvh");
    let path = file.to_str().expect("UTF-8 path");
    let motion = bvh::load(&file).expect("loads");
    let skel = &motion.skeleton;
    let before = world_positions(skel, motion.clip.frame(100));
    let (lh, rh) = (
        skel.find("LeftHand").expect("LeftHand"),
        skel.find("RightHand").expect("RightHand"),
    );
    // Targets 2 units from where the hands are.
    let t = |j: usize, dx: f32| {
        let p = before[j];
        format!(
            "{}={},{},{}",
            skel.joints[j].name,
            p.x + dx,
            p.y + 1.0,
            p.z + 1.0
        )
    };
    let (tl, tr) = (t(lh, 1.0), t(rh, -1.0));
    let doc = json(&[
        path,
        "--frame",
        "100",
        "--target",
        &tl,
        "--target",
        &tr,
        "--root",
        "LowerBack",
        "--param",
        "incremental",
        "--json",
    ]);
    assert_eq!(doc["converged"].as_bool(), Some(true), "{doc}");
    assert_eq!(doc["active_joints"].as_u64(), Some(11));
    for (i, name) in skel.point_names().iter().enumerate() {
        let moved = (vec3(&doc["positions"][i]) - before[i].as_dvec3()).length() > 1e-4;
        let below_chain_root = ["Hips", "LHipJoint", "RHipJoint", "LowerBack"]
            .iter()
            .any(|n| name == n)
            || name.contains("Leg")
            || name.contains("Foot")
            || name.contains("Toe");
        if below_chain_root {
            assert!(!moved, "{name} moved");
        }
    }
    for (e, j) in doc["effectors"]
        .as_array()
        .expect("array")
        .iter()
        .zip([lh, rh])
    {
        assert!(e["residual_mm"].as_f64().expect("number") < 1.0);
        assert!((vec3(&doc["positions"][j]) - vec3(&e["target"])).length() < 1e-3);
    }
}

#[test]
fn the_trap_stalls_euler_and_not_expmap() {
    let euler = json(&["--trap", "--param", "euler", "--json"]);
    let expmap = json(&["--trap", "--param", "expmap", "--json"]);
    assert_eq!(euler["converged"].as_bool(), Some(false));
    assert!(
        euler["effectors"][0]["residual_mm"]
            .as_f64()
            .expect("number")
            > 100.0
    );
    assert_eq!(expmap["converged"].as_bool(), Some(true));
    let text = ik(&["--trap", "--param", "euler"]);
    assert!(String::from_utf8_lossy(&text.stdout).starts_with("gimbal trap: "));
}

#[test]
fn text_output_lists_every_point() {
    let out = ik(&["--target", "Head_end=0,30,2", "--param", "axis-angle"]);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).expect("UTF-8");
    let rows = text
        .lines()
        .skip_while(|l| *l != "joint,x,y,z")
        .skip(1)
        .count();
    assert_eq!(rows, 38, "31 joints and 7 End Sites");
    assert!(text.contains("effector Head_end: target [0.0, 30.0, 2.0]"));
}

#[test]
fn bad_arguments_fail_with_a_clear_message() {
    for (args, needle) in [
        (vec!["--target", "LeftHand=1,2"], "expected three numbers"),
        (vec!["--target", "LeftHand:1,2,3"], "expected JOINT=x,y,z"),
        (vec!["--target", "LeftHand=1,x,3"], "must be numbers"),
        (
            vec!["--target", "Elbow=1,2,3"],
            "no joint or End Site named \"Elbow\"",
        ),
        (
            vec!["--target", "LeftHand=1,2,3", "--frame", "100000"],
            "--frame 100000",
        ),
        (
            vec!["--target", "LeftHand=1,2,3", "--root", "RightArm"],
            "--root \"RightArm\"",
        ),
        (
            vec!["--target", "LeftHand=1,2,3", "--pin", "Tail"],
            "--pin \"Tail\"",
        ),
        (
            vec!["--target", "LeftHand=1,2,3", "--lambda=-1"],
            "--lambda -1",
        ),
        (
            vec!["--target", "LeftHand=1,2,3", "--param", "quat"],
            "unknown IK parameterisation",
        ),
        (
            vec!["/nonexistent.bvh", "--target", "LeftHand=1,2,3"],
            "/nonexistent.bvh",
        ),
    ] {
        let out = ik(&args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success(), "{args:?} succeeded");
        assert!(err.contains(needle), "{args:?}: {err}");
    }
}

/// Runs `kaiten ik ARGS`, killed after `secs`: `None` if it was still running.
fn ik_bounded(args: &[&str], secs: u64) -> Option<Output> {
    let all: Vec<&str> = std::iter::once("ik").chain(args.iter().copied()).collect();
    common::cli::kaiten_bounded(&all, secs)
}

fn assert_refused(args: &[&str], expect: &str) {
    let out = ik_bounded(args, 30).unwrap_or_else(|| panic!("{args:?} still running"));
    assert!(!out.status.success(), "{args:?} succeeded");
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains(expect), "{args:?}: {err}");
    assert!(!err.contains("unexpected argument"), "{args:?}: {err}");
    assert!(!err.contains("panicked"), "{args:?}: {err}");
}

/// What has no meaning is refused and what could run away is bounded, each with a message that
/// names the option and the documented limit.
#[test]
fn limits_and_negative_numbers_are_named() {
    let hand = ["--builtin", "dance", "--target", "LeftHand=12,20,3"];
    let with = |extra: &[&'static str]| -> Vec<&'static str> {
        hand.iter().chain(extra).copied().collect()
    };
    assert_refused(
        &with(&["--max-iterations", "1000000000", "--tolerance", "0"]),
        "'--max-iterations <MAX_ITERATIONS>': expected an iteration budget, a whole number from 0 to 10000",
    );
    assert_refused(
        &with(&["--max-iterations", "-1"]),
        "'--max-iterations <MAX_ITERATIONS>': expected an iteration budget",
    );
    assert_refused(
        &with(&["--frame", "-1"]),
        "'--frame <FRAME>': expected a frame index, a whole number >= 0",
    );
    assert_refused(
        &with(&["--lambda", "-1"]),
        "--lambda -1: must be a finite number > 0",
    );
    assert_refused(
        &with(&["--tolerance", "-0.5"]),
        "--tolerance -0.5: must be a finite number >= 0",
    );
    assert_refused(
        &["--builtin", "dance", "--target", "LeftHand=1e300,0,0"],
        "--target \"LeftHand=1e300,0,0\": coordinates must be finite and within ±1e12 units",
    );
    // 257 targets: refused before any solve (a solve's cost is cubic in the count).
    let many: Vec<String> = (0..257).map(|i| format!("LeftHand={i},20,3")).collect();
    let mut args = vec!["--builtin", "dance"];
    for t in &many {
        args.extend(["--target", t.as_str()]);
    }
    assert_refused(
        &args,
        "--target given 257 times: at most 256 targets per solve",
    );
}

/// The bounded worst cases end: 10,000 iterations at tolerance 0 (never converged) on one target.
#[test]
fn the_largest_iteration_budget_ends() {
    let out = ik_bounded(
        &[
            "--builtin",
            "dance",
            "--target",
            "LeftHand=40,20,3",
            "--root",
            "LeftArm",
            "--max-iterations",
            "10000",
            "--tolerance",
            "0",
            "--json",
        ],
        60,
    )
    .expect("ends within a minute");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let doc: Value = serde_json::from_slice(&out.stdout).expect("JSON");
    assert!(doc["iterations"].as_u64().expect("a count") <= 10_000);
}
