//! `kaiten skin`.

use std::process::Command;

fn skin(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_kaiten"))
        .arg("skin")
        .args(args)
        .output()
        .unwrap()
}

#[test]
fn json_has_one_row_per_method_with_the_closed_form_figures() {
    let out = skin(&["--rig", "twist", "--twist", "180", "--json"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let doc: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let rows = doc["results"].as_array().unwrap();
    let ids: Vec<&str> = rows.iter().map(|r| r["method"].as_str().unwrap()).collect();
    assert_eq!(ids, ["lbs", "dqs", "qexp", "alexa"]);
    let lbs = &rows[0];
    assert!((lbs["volume_ratio"].as_f64().unwrap() - 10.0 / 12.0).abs() < 5e-4);
    assert!(lbs["min_section_ratio"].as_f64().unwrap() < 1e-12);
    for r in &rows[1..] {
        assert!(
            (r["volume_ratio"].as_f64().unwrap() - 1.0).abs() < 5e-4,
            "{r}"
        );
        assert!(
            (r["min_section_ratio"].as_f64().unwrap() - 1.0).abs() < 1e-9,
            "{r}"
        );
    }
}

#[test]
fn one_method_and_a_bend() {
    let out = skin(&["--method", "dqs", "--twist", "0", "--bend", "90", "--json"]);
    assert!(out.status.success());
    let doc: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(doc["results"].as_array().unwrap().len(), 1);
    assert_eq!(doc["results"][0]["method"], "dqs");
}

#[test]
fn bad_arguments_are_clear_errors() {
    for (args, words) in [
        (&["--method", "slerp"][..], "--method"),
        (&["--twist", "400"][..], "--twist"),
        (&["--bend", "nan"][..], "--bend"),
        (&["--segments", "8"][..], "--segments"),
    ] {
        let out = skin(args);
        assert!(!out.status.success(), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(words), "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{err}");
    }
}

/// Two joints along +Y, the second at (0, 2, 0) with its bone on to (0, 4, 0); frame 0 the rest
/// pose, frame 1 the second joint twisted 180° about its bone.
const TWIST_BVH: &str = "HIERARCHY
ROOT Hips
{
OFFSET 0 0 0
CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
JOINT Arm
{
OFFSET 0 2 0
CHANNELS 3 Zrotation Xrotation Yrotation
End Site
{
OFFSET 0 2 0
}
}
}
MOTION
Frames: 2
Frame Time: 0.0333333
0 0 0 0 0 0 0 0 0
0 0 0 0 0 0 0 0 180
";

/// The twist rig's cylinder as an OBJ file, and the BVH above, in `dir`.
fn twist_files(dir: &std::path::Path) -> (String, String) {
    let rig = kaiten::anim::skin::rig::twist_rig(64);
    let mut obj = String::new();
    for p in &rig.rest {
        obj += &format!("v {} {} {}\n", p.x, p.y, p.z);
    }
    for t in &rig.triangles {
        obj += &format!("f {} {} {}\n", t[0] + 1, t[1] + 1, t[2] + 1);
    }
    let (obj_path, bvh_path) = (dir.join("limb.obj"), dir.join("twist.bvh"));
    std::fs::write(&obj_path, obj).unwrap();
    std::fs::write(&bvh_path, TWIST_BVH).unwrap();
    (
        obj_path.display().to_string(),
        bvh_path.display().to_string(),
    )
}

/// A user's mesh on a user's clip: the cylinder weighted to the BVH's two bones by distance,
/// twisted half round in frame 1, collapses under LBS where the bones meet and keeps its radius
/// and volume under DQS and the talk's blend.
#[test]
fn a_mesh_on_a_bvh_is_weighted_and_measured_over_its_frames() {
    let dir = tempfile::tempdir().unwrap();
    let (obj, bvh) = twist_files(dir.path());
    let out = skin(&["--mesh", &obj, "--bvh", &bvh, "--json"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let doc: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let rows = doc["results"].as_array().unwrap();
    assert_eq!(rows.len(), 4);
    let f = |r: &serde_json::Value, k: &str| r[k].as_f64().unwrap();
    let (lbs, dqs, qexp) = (&rows[0], &rows[1], &rows[2]);
    assert_eq!(lbs["method"], "lbs");
    assert!(f(lbs, "min_section_ratio") < 0.05, "{lbs}");
    assert_eq!(lbs["section_frame"], 1);
    assert!(f(lbs, "volume_ratio") < 0.97, "{lbs}");
    assert_eq!(lbs["volume_frame"], 1);
    for r in [dqs, qexp] {
        assert!(f(r, "min_section_ratio") > 0.95, "{r}");
        assert!((f(r, "volume_ratio") - 1.0).abs() < 0.01, "{r}");
    }
    // The rest frame alone changes nothing.
    let out = skin(&["--mesh", &obj, "--bvh", &bvh, "--frames", "0:1", "--json"]);
    let doc: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    for r in doc["results"].as_array().unwrap() {
        assert!((f(r, "volume_ratio") - 1.0).abs() < 1e-9, "{r}");
        assert!((f(r, "min_section_ratio") - 1.0).abs() < 1e-9, "{r}");
    }
}

/// `--bvh` alone skins the body built round the clip's skeleton: closed, so every method has a
/// volume ratio.
#[test]
fn a_bvh_alone_skins_its_built_body() {
    let dir = tempfile::tempdir().unwrap();
    let (_, bvh) = twist_files(dir.path());
    let out = skin(&["--bvh", &bvh, "--method", "dqs", "--json"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let doc: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let v = doc["results"][0]["volume_ratio"].as_f64().unwrap();
    assert!((v - 1.0).abs() < 0.02, "{v}");
}

#[test]
fn bad_mesh_and_bvh_arguments_are_clear_errors() {
    let dir = tempfile::tempdir().unwrap();
    let (obj, bvh) = twist_files(dir.path());
    let far = dir.path().join("far.obj");
    std::fs::write(&far, "v 100 0 0\nv 101 0 0\nv 100 1 0\nf 1 2 3\n").unwrap();
    let bad = dir.path().join("bad.obj");
    std::fs::write(&bad, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n").unwrap();
    let (far, bad) = (far.display().to_string(), bad.display().to_string());
    let missing = dir.path().join("none.bvh").display().to_string();
    for (args, words) in [
        (vec!["--mesh", obj.as_str()], "--bvh"),
        (vec!["--bvh", bvh.as_str(), "--twist", "90"], "--twist"),
        (vec!["--bvh", bvh.as_str(), "--frames", "0:9"], "--frames"),
        (vec!["--bvh", missing.as_str()], "none.bvh"),
        (
            vec!["--mesh", far.as_str(), "--bvh", bvh.as_str()],
            "rest pose",
        ),
        (
            vec!["--mesh", bad.as_str(), "--bvh", bvh.as_str()],
            "bad.obj",
        ),
    ] {
        let out = skin(&args);
        assert!(!out.status.success(), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(words), "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{args:?}: {err}");
    }
}
