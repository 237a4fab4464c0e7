//! `kaiten shot --layout`: the JSON of what a frame laid out.

use std::process::Command;

fn kaiten(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_kaiten"))
        .args(args)
        .output()
        .expect("kaiten runs")
}

#[test]
fn shot_layout_prints_texts_plots_status_and_the_view_as_json() {
    let out = kaiten(&[
        "shot",
        "--demo",
        "orientation",
        "--layout",
        "--size",
        "800x600",
        "--lang",
        "ja",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let doc: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON on stdout");
    assert_eq!(doc["demo"], "orientation");
    assert_eq!(doc["size"], serde_json::json!([800, 600]));
    let texts = doc["texts"].as_array().expect("texts");
    assert!(!texts.is_empty());
    for t in texts {
        let text = t["text"].as_str().expect("text").replace('\n', "");
        let lines: String = t["lines"]
            .as_array()
            .expect("lines")
            .iter()
            .map(|l| l.as_str().expect("a row"))
            .collect();
        assert_eq!(lines, text, "the rows give the text");
    }
    let plots = doc["plots"].as_array().expect("plots");
    assert!(
        plots.iter().any(|p| p["id"] == "orientation quaternion"),
        "{plots:?}"
    );
    for p in plots {
        assert!(p["x_ticks"].is_array() && p["y_ticks"].is_array(), "{p}");
        assert!(p["title_shown"].is_boolean(), "{p}");
    }
    assert_eq!(doc["status_line"]["visible"], true);
    let rect = doc["view"]["rect"].as_array().expect("view rect");
    assert_eq!(rect.len(), 4);
    let subject = doc["view"]["subject"]
        .as_array()
        .expect("the view draws something");
    assert!(subject[3].as_f64().expect("height") > 0.0);

    let dir = std::env::temp_dir().join(format!("kaiten-stage-layout-{}", std::process::id()));
    let out = kaiten(&[
        "shot",
        "--all",
        dir.to_str().expect("a UTF-8 path"),
        "--layout",
        "--size",
        "320x240",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let all: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON on stdout");
    assert_eq!(
        all.as_array().expect("an array").len(),
        kaiten::demos::REGISTRY.len()
    );
    let _ = std::fs::remove_dir_all(dir);
}
