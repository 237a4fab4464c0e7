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
