//! The subject large on screen: in every demo with a skeleton, at 1920×1080 on stage, what
//! the 3D view frames (`kaiten shot --layout`'s `view.subject`) is at least two fifths of the
//! view's height, for the built-in clips, the skinning demo's dancers (D) and a CMU dance
//! loaded from a file, at the start and after the clip has travelled; in a line-up
//! (`view.figures`: smoothing's and compression's skeletons, skinning's four dancers) so is
//! each figure, and each has its own share of the width (no two overlap; skinning's dancers,
//! in a view about as tall as wide, may reach into the next share, but not past its middle).

use crate::common::data::mocap_dir;
use std::process::Command;

/// The demos that show a skeleton.
const SKELETON_DEMOS: [&str; 6] = [
    "fk-speed",
    "ik",
    "blend-space",
    "smoothing",
    "compression",
    "motion",
];

/// The demos that line up three or four skeletons side by side.
const LINEUPS: [&str; 2] = ["smoothing", "compression"];

/// The least share of the view's height the subject fills.
const LEAST_SHARE: f64 = 0.4;

/// The layouts `kaiten shot ARGS --layout` printed (one for `--demo`, each for `--all`), on
/// stage at 1920×1080 in Japanese.
fn layouts(args: &[&str]) -> Vec<serde_json::Value> {
    let out = Command::new(env!("CARGO_BIN_EXE_kaiten"))
        .arg("shot")
        .args(args)
        .args(["--layout", "--stage", "--lang", "ja", "--size", "1920x1080"])
        .output()
        .expect("kaiten runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    match serde_json::from_slice(&out.stdout).expect("JSON on stdout") {
        serde_json::Value::Array(all) => all,
        one => vec![one],
    }
}

/// The subject's share of the view's height in `layout`, 0 where the view drew nothing.
fn share(layout: &serde_json::Value) -> f64 {
    let view = &layout["view"];
    let height = |r: &serde_json::Value| r[3].as_f64().unwrap_or(0.0);
    height(&view["subject"]) / height(&view["rect"]).max(1.0)
}

/// The view's height and the figures' boxes ([x, y, w, h] each) of `layout`.
fn figures(layout: &serde_json::Value) -> (f64, Vec<[f64; 4]>) {
    let view = &layout["view"];
    let rect = |r: &serde_json::Value| [0, 1, 2, 3].map(|k| r[k].as_f64().unwrap_or(0.0));
    let height = rect(&view["rect"])[3].max(1.0);
    let figures = view["figures"]
        .as_array()
        .map(|a| a.iter().map(rect).collect())
        .unwrap_or_default();
    (height, figures)
}

/// What is wrong with the figures of `layout` (its skeletons, [x, y, w, h] each): one under
/// [`LEAST_SHARE`] of the view's height, or two overlapping across the width.
fn figure_problems(layout: &serde_json::Value) -> Vec<String> {
    let (height, mut figures) = figures(layout);
    figures.sort_by(|a, b| a[0].total_cmp(&b[0]));
    let mut out: Vec<String> = figures
        .iter()
        .enumerate()
        .filter(|(_, f)| f[3] / height < LEAST_SHARE)
        .map(|(i, f)| format!("figure {i}: {:.0} %", 100.0 * f[3] / height))
        .collect();
    for (i, pair) in figures.windows(2).enumerate() {
        if pair[0][0] + pair[0][2] > pair[1][0] {
            out.push(format!("figures {i} and {} overlap across", i + 1));
        }
    }
    out
}

/// What is wrong with the skinning demo's dancers in `layout`: one under [`LEAST_SHARE`] of
/// the view's height, or one whose middle lies in a neighbour's box (out of its own share of
/// the width). Their boxes may overlap at the edges: that view is about as tall as it is wide,
/// so four shares leaving each dancer two fifths of its height are 0.55 body heights wide, and
/// the dance is wider than that in some frames (hands reach into the next share).
fn dancer_problems(layout: &serde_json::Value) -> Vec<String> {
    let (height, mut figures) = figures(layout);
    figures.sort_by(|a, b| (a[0] + a[2] / 2.0).total_cmp(&(b[0] + b[2] / 2.0)));
    let mut out: Vec<String> = figures
        .iter()
        .enumerate()
        .filter(|(_, f)| f[3] / height < LEAST_SHARE)
        .map(|(i, f)| format!("dancer {i}: {:.0} %", 100.0 * f[3] / height))
        .collect();
    let middle = |f: &[f64; 4]| f[0] + f[2] / 2.0;
    for (i, pair) in figures.windows(2).enumerate() {
        let [a, b] = [pair[0], pair[1]];
        if middle(&a) >= b[0] || middle(&b) <= a[0] + a[2] {
            out.push(format!(
                "dancer {i} or {} has its middle in the other's box",
                i + 1
            ));
        }
    }
    out
}

#[test]
fn the_subject_fills_two_fifths_of_the_view_height() {
    let dir = std::env::temp_dir().join(format!("kaiten-stage-subject-{}", std::process::id()));
    let dir = dir.to_str().expect("a UTF-8 path");
    let mut problems = Vec::new();
    let (mut checked, mut lineups) = (0, 0);
    for time in ["1", "5"] {
        for layout in layouts(&["--all", dir, "--time", time]) {
            let demo = layout["demo"].as_str().unwrap_or("?").to_string();
            if SKELETON_DEMOS.contains(&demo.as_str()) {
                checked += 1;
                if share(&layout) < LEAST_SHARE {
                    problems.push(format!(
                        "{demo} at {time} s: {:.0} %",
                        100.0 * share(&layout)
                    ));
                }
                if LINEUPS.contains(&demo.as_str()) {
                    lineups += 1;
                    for p in figure_problems(&layout) {
                        problems.push(format!("{demo} at {time} s: {p}"));
                    }
                    let figures = layout["view"]["figures"].as_array().map_or(0, Vec::len);
                    if figures < 3 {
                        problems.push(format!("{demo} at {time} s: {figures} figures"));
                    }
                }
            }
        }
    }
    let _ = std::fs::remove_dir_all(dir);
    for time in ["1", "5"] {
        for layout in layouts(&["--demo", "skinning", "--keys", "D", "--time", time]) {
            checked += 1;
            lineups += 1;
            if share(&layout) < LEAST_SHARE {
                problems.push(format!(
                    "skinning's dancers at {time} s: {:.0} %",
                    100.0 * share(&layout)
                ));
            }
            for p in dancer_problems(&layout) {
                problems.push(format!("skinning's dancers at {time} s: {p}"));
            }
            let figures = layout["view"]["figures"].as_array().map_or(0, Vec::len);
            if figures != 4 {
                problems.push(format!("skinning's dancers at {time} s: {figures} figures"));
            }
        }
    }
    if let Some(mocap) = mocap_dir() {
        let dance = mocap.join("cmu_05_06_dance.bvh");
        let dance = dance.to_str().expect("a UTF-8 path");
        for time in ["1", "5"] {
            for layout in layouts(&["--demo", "motion", "--bvh", dance, "--time", time]) {
                checked += 1;
                if share(&layout) < LEAST_SHARE {
                    problems.push(format!(
                        "motion, CMU dance at {time} s: {:.0} %",
                        100.0 * share(&layout)
                    ));
                }
            }
        }
    }
    assert!(checked >= 2 * SKELETON_DEMOS.len(), "only {checked} views");
    assert_eq!(lineups, 2 * (LINEUPS.len() + 1), "line-ups checked");
    assert!(
        problems.is_empty(),
        "subjects under {:.0} % of the view's height:\n{}",
        100.0 * LEAST_SHARE,
        problems.join("\n")
    );
}
