//! `kaiten shot --readouts`: the machine-readable view of what a demo shows.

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
