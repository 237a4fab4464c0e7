//! `kaiten fk` and `kaiten bench fk` run as a user would run them, as processes.

use crate::common::data::mocap_dir;
use std::process::{Command, Output};

fn kaiten(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_kaiten"))
        .args(args)
        .output()
        .unwrap_or_else(|e| panic!("cannot run kaiten: {e}"))
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

#[test]
fn fk_csv_of_a_bvh() {
    let Some(dir) = mocap_dir() else { return };
    let file = dir.join("cmu_01_01_jumps.bvh");
    let o = kaiten(&["fk", file.to_str().unwrap_or_default(), "--frames", "1:3"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines[0], "frame,joint,x,y,z");
    // 2 frames × (31 joints + 7 End Sites).
    assert_eq!(lines.len(), 1 + 2 * 38);
    assert!(lines[1].starts_with("1,Hips,"));
    // The root of frame 1 sits at its position channels (9.3722 17.8693 -17.3198).
    let v: Vec<f32> = lines[1]
        .split(',')
        .skip(2)
        .map(|s| s.parse().unwrap_or(f32::NAN))
        .collect();
    assert_eq!(v, vec![9.3722, 17.8693, -17.3198]);
    assert!(lines.iter().any(|l| l.starts_with("2,LeftToeBase_end,")));
    assert!(lines.last().is_some_and(|l| l.starts_with("2,RThumb_end,")));
}

#[test]
fn fk_json_of_an_amc_matches_its_csv() {
    let Some(dir) = mocap_dir() else { return };
    let (asf, amc) = (dir.join("cmu_01.asf"), dir.join("cmu_01_01.amc"));
    let (asf, amc) = (
        asf.to_str().unwrap_or_default(),
        amc.to_str().unwrap_or_default(),
    );
    let o = kaiten(&[
        "fk", amc, "--asf", asf, "--frames", "10:12", "--format", "json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let doc: serde_json::Value =
        serde_json::from_str(&stdout(&o)).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(doc["points"][0], "root");
    assert_eq!(doc["frames"].as_array().map(Vec::len), Some(2));
    assert_eq!(doc["frames"][0]["frame"], 10);
    let csv = stdout(&kaiten(&["fk", amc, "--asf", asf, "--frames", "10:11"]));
    let row: Vec<f64> = csv
        .lines()
        .nth(2)
        .unwrap_or_default()
        .split(',')
        .skip(2)
        .map(|s| s.parse().unwrap_or(f64::NAN))
        .collect();
    let json: Vec<f64> = doc["frames"][0]["positions"][1]
        .as_array()
        .unwrap_or_else(|| panic!())
        .iter()
        .map(|v| v.as_f64().unwrap_or(f64::NAN))
        .collect();
    assert_eq!(row.len(), 3);
    for (a, b) in row.iter().zip(&json) {
        assert!((a - b).abs() < 1e-5, "{a} vs {b}");
    }
}

#[test]
fn fk_of_a_builtin_motion_needs_no_file() {
    let o = kaiten(&["fk", "--builtin", "jump", "--frames", ":1"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(stdout(&o).lines().count(), 1 + 38);
}

#[test]
fn fk_bad_arguments_and_files_fail_with_a_message() {
    let dir = std::env::temp_dir().join(format!("kaiten-fk-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap_or_else(|e| panic!("{e}"));
    let bad = dir.join("bad.bvh");
    std::fs::write(&bad, "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0\n}\n")
        .unwrap_or_else(|e| panic!("{e}"));
    let bad = bad.to_str().unwrap_or_default().to_string();
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (
            vec!["fk", &bad],
            "bad.bvh:5: expected the OFFSET z value, found `}`",
        ),
        (vec!["fk", "/no/such/file.bvh"], "/no/such/file.bvh: "),
        (
            vec!["fk", "motion.txt"],
            "motion.txt: expected a .bvh file, or a .amc file with its .asf skeleton",
        ),
        (
            vec!["fk", "x.amc"],
            "x.amc: an AMC motion needs its ASF skeleton",
        ),
        (
            vec!["fk", "x.bvh", "--asf", "y.asf"],
            "x.bvh: a BVH holds its own skeleton",
        ),
        (
            vec!["fk", "--builtin", "walk", "--frames", "5"],
            "expected A:B",
        ),
        (
            vec!["fk", "--builtin", "walk", "--frames", "9:3"],
            "expected 0 <= A < B <=",
        ),
        (
            vec!["fk", "--builtin", "walk", "--frames", "0:99999"],
            "the clip has",
        ),
        (
            vec!["fk", "--builtin", "walk", "--frames", "a:b"],
            "is not a frame number",
        ),
        (
            vec!["fk", "--builtin", "walk", "--format", "xml"],
            "invalid value 'xml'",
        ),
        (
            vec!["fk", "--builtin", "moonwalk"],
            "invalid value 'moonwalk'",
        ),
        (vec!["bench", "fk", "--frames", "0"], "--frames"),
        (vec!["bench", "fk", &bad], "bad.bvh:5:"),
    ];
    for (args, expect) in cases {
        let o = kaiten(&args);
        assert!(!o.status.success(), "{args:?} succeeded");
        assert!(stderr(&o).contains(expect), "{args:?}: {}", stderr(&o));
        assert!(!stderr(&o).contains("panicked"), "{args:?}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn help_shows_examples() {
    for args in [
        ["fk", "--help"].as_slice(),
        ["bench", "fk", "--help"].as_slice(),
    ] {
        let o = kaiten(args);
        assert!(o.status.success());
        assert!(stdout(&o).contains("Examples:"), "{args:?}");
    }
}

#[test]
fn bench_fk_prints_the_table() {
    let o = kaiten(&["bench", "fk", "--samples", "5"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    for layout in ["Mat4", "Vec3+Quat", "SoA"] {
        assert!(out.contains(layout), "{out}");
    }
    assert!(
        out.contains("31 joints") && out.contains("20 frames"),
        "{out}"
    );
    if cfg!(debug_assertions) {
        assert!(
            out.contains("debug build; these numbers mean nothing"),
            "{out}"
        );
    }
    let o = kaiten(&[
        "bench",
        "fk",
        "--builtin",
        "walk",
        "--frames",
        "7",
        "--samples",
        "3",
        "--json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let doc: serde_json::Value =
        serde_json::from_str(&stdout(&o)).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(doc["frames"], 7);
    assert_eq!(doc["layouts"].as_array().map(Vec::len), Some(3));
    assert_eq!(doc["layouts"][0]["speedup_vs_mat4"], 1.0);
    assert!(
        doc["layouts"][2]["median_us"]
            .as_f64()
            .is_some_and(|t| t > 0.0)
    );
}

#[test]
fn bench_fk_names_the_instruction_set_and_takes_every_one_this_cpu_runs() {
    use kaiten::anim::fk::Isa;
    let o = kaiten(&["bench", "fk", "--samples", "3", "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let doc: serde_json::Value =
        serde_json::from_str(&stdout(&o)).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(doc["soa_isa"], Isa::best().name());
    assert_eq!(doc["layouts"][2]["layout"], "SoA");
    assert_eq!(doc["layouts"][2]["isa"], Isa::best().name());
    let ids: Vec<&str> = Isa::available_all().into_iter().map(Isa::id).collect();
    assert_eq!(doc["isas_available"], serde_json::json!(ids));
    for isa in Isa::available_all() {
        let o = kaiten(&["bench", "fk", "--samples", "3", "--isa", isa.id(), "--json"]);
        assert!(o.status.success(), "{}", stderr(&o));
        let doc: serde_json::Value =
            serde_json::from_str(&stdout(&o)).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(doc["soa_isa"], isa.name());
        assert_eq!(doc["layouts"][2]["lanes"], isa.lanes());
        let share = &doc["layouts"][2]["share_of_peak"];
        // A share of the peak where the clock is known (Linux).
        assert!(
            share.is_null() || share.as_f64().is_some_and(|s| s > 0.0 && s.is_finite()),
            "{share}"
        );
    }
    let o = kaiten(&["bench", "fk", "--isa", "mmx"]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("--isa mmx"), "{}", stderr(&o));
    if let Some(missing) = Isa::ALL.iter().find(|i| !i.available()) {
        let o = kaiten(&["bench", "fk", "--isa", missing.id()]);
        assert!(!o.status.success());
        assert!(stderr(&o).contains("this CPU cannot run"), "{}", stderr(&o));
    }
}

#[test]
fn negative_numbers_get_the_options_range_message() {
    let cases: [(&[&str], &str); 3] = [
        (
            &["fk", "--builtin", "walk", "--frames", "-5:10"],
            "--frames \"-5:10\": \"-5\" is not a frame number",
        ),
        (
            &["bench", "fk", "--frames", "-1"],
            "'--frames <FRAMES>': -1 is not in 1..=100000",
        ),
        (
            &["bench", "fk", "--samples", "-3"],
            "'--samples <SAMPLES>': -3 is not in 1..=100000",
        ),
    ];
    for (args, expect) in cases {
        let o = kaiten(args);
        assert!(!o.status.success(), "{args:?} succeeded");
        let err = stderr(&o);
        assert!(err.contains(expect), "{args:?}: {err}");
        assert!(!err.contains("unexpected argument"), "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{args:?}");
    }
}
