//! `kaiten smooth` end to end, run as a process: its numbers are the library's on the same
//! settings, and bad input gets a clear error and a failing exit status.

use kaiten::anim::curves::{Space, clip_frames};
use kaiten::anim::measure::CM_PER_CMU_UNIT;
use kaiten::anim::smoothing::{Filter, Kernel, SmoothingSession};
use kaiten::mocap::procedural;

use crate::common::cli::{assert_fails, assert_json_close, kaiten, text};

#[test]
fn json_numbers_are_the_librarys() {
    let out = kaiten(
        "smooth",
        &[
            "--builtin",
            "dance",
            "--frames",
            "0:200",
            "--kernel",
            "box",
            "--sigma",
            "2.5",
            "--noise",
            "1.5",
            "--seed",
            "9",
            "--json",
        ],
    );
    assert!(out.status.success(), "{}", text(&out.stderr));
    let doc: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
    let m = procedural::dance();
    let clip = clip_frames(&m.skeleton, &m.clip, 0..200);
    let session = SmoothingSession::new(&m.skeleton, &clip, 1.5, 9, CM_PER_CMU_UNIT);
    let filter = Filter {
        kernel: Kernel::Box,
        sigma_frames: 2.5,
    };
    let results = doc["results"].as_array().expect("results");
    assert_eq!(results.len(), 4);
    assert_eq!(doc["frames"], 200);
    for (space, got) in Space::ALL.iter().zip(results) {
        let want = serde_json::to_value(session.run(*space, filter).readout).expect("serialises");
        assert_json_close(got, &want, space.name());
    }
}

#[test]
fn the_table_names_each_asked_space() {
    let out = kaiten(
        "smooth",
        &[
            "--builtin",
            "dance",
            "--frames",
            "0:120",
            "--space",
            "euler",
            "--space",
            "expmap",
        ],
    );
    assert!(out.status.success(), "{}", text(&out.stderr));
    let stdout = text(&out.stdout);
    assert!(stdout.contains("5.6444 cm per unit"), "{stdout}");
    let rows: Vec<&str> = stdout
        .lines()
        .filter(|l| l.starts_with("euler") || l.starts_with("expmap") || l.starts_with("quat"))
        .collect();
    assert_eq!(rows.len(), 2, "{stdout}");
    assert!(rows[0].starts_with("euler ") && rows[1].starts_with("expmap "));
}

#[test]
fn bad_input_fails_with_a_message() {
    let dir = std::env::temp_dir().join(format!("kaiten-smooth-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let bad = dir.join("bad.bvh");
    std::fs::write(&bad, "HIERARCHY\nROOT Hips\n{\n\tOFFSET 0 0 zero\n}\n").expect("write");
    let bad_path = bad.to_str().expect("UTF-8 path");
    let missing = dir.join("missing.bvh");
    let missing_path = missing.to_str().expect("UTF-8 path");
    let cases: [(&[&str], &str); 5] = [
        (&[bad_path], "bad.bvh:4"),
        (&[missing_path], "missing.bvh"),
        (&["--builtin", "dance", "--frames", "0:100000"], "--frames"),
        (&["--builtin", "dance", "--sigma=-1"], "--sigma"),
        (&["--builtin", "dance", "--space", "matrix"], "matrix"),
    ];
    assert_fails("smooth", &cases);
    std::fs::remove_dir_all(&dir).ok();
}

/// Negative numbers reach kaiten's own range checks (not clap's "unexpected argument '-1'" with
/// a tip that does not work), and the message names the option and what it expects.
#[test]
fn negative_numbers_get_the_options_range_message() {
    let cases: [(&[&str], &str); 5] = [
        (
            &["--builtin", "dance", "--sigma", "-1"],
            "--sigma -1: expected 0 to 1000 frames",
        ),
        (
            &["--builtin", "dance", "--noise", "-2"],
            "--noise -2: expected 0 to 180 degrees",
        ),
        (
            &["--builtin", "dance", "--seed", "-1"],
            "'--seed <SEED>': expected a seed, a whole number",
        ),
        (
            &["--builtin", "dance", "--cm-per-unit", "-1"],
            "--cm-per-unit",
        ),
        (
            &["--builtin", "dance", "--frames", "-5:10"],
            "--frames \"-5:10\"",
        ),
    ];
    assert_fails("smooth", &cases);
    for (args, _) in cases {
        let err = text(&kaiten("smooth", args).stderr);
        assert!(!err.contains("unexpected argument"), "{args:?}: {err}");
    }
}
