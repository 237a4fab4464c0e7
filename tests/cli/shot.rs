//! `kaiten shot --readouts`: the machine-readable view of what a demo shows.

use crate::common;

use std::process::Command;

fn kaiten(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_kaiten"))
        .args(args)
        .output()
        .expect("kaiten runs")
}

#[test]
fn readouts_are_printed_as_json_with_stable_ids_after_the_shot() {
    let png = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("composition.png");
    let out = kaiten(&[
        "shot",
        "--demo",
        "composition",
        "--readouts",
        "--size",
        "640x360",
        "--out",
        png.to_str().expect("UTF-8 path"),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(png.exists(), "the PNG is still written");
    let doc: serde_json::Value = serde_json::from_slice(&out.stdout).expect("stdout is JSON");
    assert_eq!(doc["demo"], "composition");
    let readouts = doc["readouts"].as_array().expect("readouts");
    for r in readouts {
        for field in ["id", "label", "value", "unit", "kind"] {
            assert!(r.get(field).is_some(), "{field} missing in {r}");
        }
    }
    let order = readouts
        .iter()
        .find(|r| r["id"] == "product-order-gap")
        .expect("the order gap readout");
    assert_eq!(order["kind"], "quantity");
    assert_eq!(order["unit"], "°");
    // The default pair: the products differ by about 87° (README), the sums not at all.
    let gap = order["value"].as_f64().expect("a number");
    assert!((80.0..95.0).contains(&gap), "{gap}");
    let sums = readouts
        .iter()
        .find(|r| r["id"] == "sum-order-gap")
        .expect("the sum order readout");
    assert_eq!(sums["value"].as_f64(), Some(0.0));
}

#[test]
fn all_demos_give_one_document_each() {
    let dir = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("shot-all");
    let out = kaiten(&[
        "shot",
        "--all",
        dir.to_str().expect("UTF-8 path"),
        "--readouts",
        "--size",
        "480x270",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let doc: serde_json::Value = serde_json::from_slice(&out.stdout).expect("stdout is JSON");
    let ids: Vec<&str> = doc
        .as_array()
        .expect("an array with --all")
        .iter()
        .map(|d| d["demo"].as_str().expect("demo id"))
        .collect();
    let expected: Vec<&str> = kaiten::demos::REGISTRY.iter().map(|e| e.id).collect();
    assert_eq!(ids, expected);
}

#[test]
fn keys_act_before_the_clock_runs_to_the_shots_time() {
    // P picks the rigid-body demo's next preset, which restarts its simulation: the shot must
    // still be taken at --time, not at the restart.
    let out = kaiten(&[
        "shot",
        "--demo",
        "rigid-body",
        "--keys",
        "P",
        "--time",
        "2",
        "--size",
        "480x270",
        "--readouts",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let doc: serde_json::Value = serde_json::from_slice(&out.stdout).expect("stdout is JSON");
    let time = doc["readouts"]
        .as_array()
        .expect("readouts")
        .iter()
        .find(|r| r["id"] == "time")
        .and_then(|r| r["value"].as_f64());
    assert_eq!(time, Some(2.0));
}

/// `--time` beyond the documented 0..=600 s, NaN and infinities are refused before any demo
/// runs (inf and 1e30 would step forever, NaN would read as 0, and -5 gets this message rather
/// than clap's "unexpected argument"); so is a negative `--frames`.
#[test]
fn shot_times_out_of_range_are_refused_at_once() {
    for time in ["inf", "1e30", "nan", "-5", "600.5"] {
        let args = ["shot", "--demo", "quiz", "--readouts", "--time", time];
        let out = common::cli::kaiten_bounded(&args, 30)
            .unwrap_or_else(|| panic!("--time {time} still running"));
        assert!(!out.status.success(), "--time {time} succeeded");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(
            err.contains(&format!(
                "invalid value '{time}' for '--time <TIME>': expected seconds, a number from 0 to 600"
            )),
            "--time {time}: {err}"
        );
        assert!(!err.contains("panicked"), "{err}");
    }
    let out = common::cli::kaiten_bounded(
        &["shot", "--demo", "quiz", "--timing", "--frames", "-1"],
        30,
    )
    .expect("ends");
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains(
            "'--frames <FRAMES>': expected a number of frames, a whole number from 0 to 36000"
        ),
        "{err}"
    );
}

/// The flag decides what a file is meant to be: `--mesh` reads an OBJ even from a `.bvh` (and
/// fails as one), `--bvh` a BVH even from a `.obj`; neither is quietly opened as the other.
#[test]
fn the_flag_decides_what_a_file_is() {
    let dir = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR"));
    let bvh = dir.join("intent-walk.bvh");
    std::fs::write(
        &bvh,
        "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n  \
         End Site\n  {\n    OFFSET 0 1 0\n  }\n}\nMOTION\nFrames: 1\nFrame Time: 0.033333\n0 0 0\n",
    )
    .expect("write");
    let bvh = bvh.to_str().expect("UTF-8 path");
    let bunny = concat!(env!("CARGO_MANIFEST_DIR"), "/assets/bunny.obj");
    // The BVH itself opens as a motion, and the bunny as a mesh.
    for args in [["--bvh", bvh], ["--mesh", bunny]] {
        let mut all = vec![
            "shot",
            "--demo",
            "motion",
            "--readouts",
            "--size",
            "320x180",
        ];
        all.extend(args);
        let out = common::cli::kaiten_bounded(&all, 120).expect("ends");
        assert!(
            out.status.success(),
            "{args:?}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
    for args in [["--mesh", bvh], ["--bvh", bunny]] {
        let mut all = vec![
            "shot",
            "--demo",
            "motion",
            "--readouts",
            "--size",
            "320x180",
        ];
        all.extend(args);
        let out = common::cli::kaiten_bounded(&all, 120).expect("ends");
        assert!(!out.status.success(), "{args:?} was opened");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(args[1]), "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{err}");
    }
}

#[test]
fn readouts_say_which_are_headlines_and_whether_each_is_visible_in_japanese_on_stage() {
    let out = kaiten(&[
        "shot",
        "--all",
        std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
            .join("shot-stage-ja")
            .to_str()
            .expect("UTF-8 path"),
        "--readouts",
        "--lang",
        "ja",
        "--stage",
        "--size",
        "1920x1080",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let docs: Vec<serde_json::Value> = serde_json::from_slice(&out.stdout).expect("JSON");
    let mut headlines = 0;
    for doc in &docs {
        let readouts = doc["readouts"].as_array().expect("readouts");
        for r in readouts {
            assert!(
                r["headline"].is_boolean() && r["visible"].is_boolean(),
                "{r}"
            );
            if r["headline"] == true {
                headlines += 1;
                assert_eq!(r["visible"], true, "{}: headline {r} hidden", doc["demo"]);
            }
        }
        let count = readouts.iter().filter(|r| r["headline"] == true).count();
        // Every demo has one to three; the talk's screens (title, conclusion, ...) none.
        let demo = doc["demo"].as_str().expect("id");
        let expected = match kaiten::demos::REGISTRY.iter().find(|e| e.id == demo) {
            Some(e) if e.claim().is_some() => 1..=3,
            _ => 0..=0,
        };
        assert!(expected.contains(&count), "{demo}: {count} headlines");
    }
    assert!(
        headlines >= docs.len() - 5,
        "{headlines} headline readouts in {} demos",
        docs.len()
    );
    // The labels are the Japanese ones.
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.contains("オイラー角"),
        "no Japanese label in the readouts"
    );
}

#[test]
fn timing_keeps_its_line_and_passes_time_the_3d_and_egui_passes_apart() {
    let out = kaiten(&[
        "shot", "--demo", "ik", "--frames", "5", "--timing", "--passes", "--size", "320x180",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let stdout = String::from_utf8_lossy(&out.stdout);
    // Scripts read the first line's shape ("... with the GPU wait median N ms").
    assert!(stdout.contains("with the GPU wait median "), "{stdout}");
    let passes = stdout
        .lines()
        .find(|l| l.starts_with("ik: passes, each waited for: 3D median "))
        .unwrap_or_else(|| panic!("no passes line in {stdout}"));
    let numbers: Vec<f64> = passes
        .split_whitespace()
        .filter_map(|w| w.parse().ok())
        .collect();
    assert_eq!(numbers.len(), 2, "{passes}");
    assert!(
        numbers.iter().all(|&ms| ms > 0.0 && ms.is_finite()),
        "{passes}"
    );
    // Without --timing, --passes is refused.
    let refused = kaiten(&["shot", "--demo", "ik", "--frames", "5", "--passes"]);
    assert!(!refused.status.success());
}
