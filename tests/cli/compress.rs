//! `kaiten compress` end to end, run as a process: its numbers are the library's on the same
//! settings, the sweep lists every space, and bad input gets a clear error.

use kaiten::anim::compression::Pca;
use kaiten::anim::curves::{Space, clip_frames};
use kaiten::anim::measure::CM_PER_CMU_UNIT;
use kaiten::mocap::procedural;

use crate::common::cli::{assert_fails, assert_json_close, kaiten, text};

#[test]
fn json_numbers_are_the_librarys() {
    let out = kaiten(
        "compress",
        &[
            "--builtin",
            "dance",
            "--frames",
            "0:150",
            "--components",
            "7",
            "--bits",
            "10",
            "--json",
        ],
    );
    assert!(out.status.success(), "{}", text(&out.stderr));
    let doc: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
    let m = procedural::dance();
    let clip = clip_frames(&m.skeleton, &m.clip, 0..150);
    let results = doc["results"].as_array().expect("results");
    let spaces = [Space::EulerUnwrapped, Space::Expmap, Space::Quat];
    assert_eq!(results.len(), spaces.len());
    for (space, got) in spaces.iter().zip(results) {
        let pca = Pca::fit(&m.skeleton, &clip, *space, CM_PER_CMU_UNIT).expect("fits");
        let want = pca.compress(7, Some(10)).expect("valid").report;
        assert_json_close(
            got,
            &serde_json::to_value(want).expect("serialises"),
            space.name(),
        );
    }
    assert_eq!(doc["reference"]["ratio"], 19.81);
}

#[test]
fn the_sweep_ends_at_full_rank_in_every_space() {
    let out = kaiten(
        "compress",
        &["--builtin", "dance", "--frames", "0:100", "--sweep"],
    );
    assert!(out.status.success(), "{}", text(&out.stderr));
    let stdout = text(&out.stdout);
    for (name, dims) in [("euler-unwrapped", 93), ("expmap", 93), ("quat", 124)] {
        let ks: Vec<usize> = stdout
            .lines()
            .filter(|l| l.split_whitespace().next() == Some(name))
            .map(|l| {
                l.split_whitespace()
                    .nth(1)
                    .and_then(|k| k.parse().ok())
                    .expect("K column")
            })
            .collect();
        assert!(ks.len() > 5, "{name}: {stdout}");
        assert_eq!(ks.last(), Some(&dims), "{name}");
    }
    assert!(stdout.contains("19.81:1"), "{stdout}");
}

#[test]
fn bad_input_fails_with_a_message() {
    let cases: [(&[&str], &str); 4] = [
        (
            &[
                "--builtin",
                "dance",
                "--components",
                "94",
                "--space",
                "expmap",
            ],
            "93 dimensions",
        ),
        (
            &["--builtin", "dance", "--components", "4", "--bits", "0"],
            "--bits",
        ),
        (&["--builtin", "dance"], "--components"),
        (
            &["/nonexistent/x.bvh", "--components", "4"],
            "/nonexistent/x.bvh",
        ),
    ];
    assert_fails("compress", &cases);
}

/// Negative numbers reach kaiten's range checks and the message names the option.
#[test]
fn negative_numbers_get_the_options_range_message() {
    let cases: [(&[&str], &str); 2] = [
        (
            &["--builtin", "dance", "--components", "-1"],
            "'--components <K>': expected a number of components, a whole number >= 0",
        ),
        (
            &["--builtin", "dance", "--components", "4", "--bits", "-1"],
            "'--bits <B>': -1 is not in 1..=31",
        ),
    ];
    assert_fails("compress", &cases);
    for (args, _) in cases {
        let err = text(&kaiten("compress", args).stderr);
        assert!(!err.contains("unexpected argument"), "{args:?}: {err}");
    }
}
