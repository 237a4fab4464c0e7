//! `kaiten codec` as a process: the JSON results, --save / --load / --out round trip, and
//! errors that name the file.

use std::path::PathBuf;
use std::process::{Command, Output};

fn kaiten(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_kaiten"))
        .arg("codec")
        .args(args)
        .output()
        .expect("kaiten runs")
}

fn temp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("kaiten-codec-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    dir.join(name)
}

#[test]
fn json_results_then_save_load_and_out_agree() {
    let (kac, out1, out2) = (temp("jump.kac"), temp("a.bvh"), temp("b.bvh"));
    let o = kaiten(&[
        "--builtin",
        "jump",
        "--space",
        "expmap",
        "--json",
        "--save",
        kac.to_str().expect("utf-8"),
        "--out",
        out1.to_str().expect("utf-8"),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let doc: serde_json::Value = serde_json::from_slice(&o.stdout).expect("JSON");
    let results = doc["results"].as_array().expect("results");
    assert_eq!(results.len(), 1);
    let r = &results[0];
    assert_eq!(r["space"], "expmap");
    for key in [
        "bytes",
        "max_error_cm",
        "p99_error_cm",
        "encode_ms",
        "decode_pose_us",
    ] {
        assert!(
            r[key].as_f64().is_some_and(|v| v > 0.0),
            "{key}: {}",
            r[key]
        );
    }
    assert!(r["max_error_cm"].as_f64().expect("number") <= 0.01);
    let bytes = r["bytes"].as_u64().expect("count") as usize;
    let file_len = std::fs::metadata(&kac).expect("saved").len() as usize;
    assert!(
        file_len > bytes,
        "the file holds the stream and the skeleton"
    );

    let o = kaiten(&[
        "--load",
        kac.to_str().expect("utf-8"),
        "--out",
        out2.to_str().expect("utf-8"),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let a = std::fs::read_to_string(&out1).expect("written");
    let b = std::fs::read_to_string(&out2).expect("written");
    assert_eq!(a, b, "the loaded file decodes to the same BVH");

    // A damaged file is refused, naming itself.
    let mut damaged = std::fs::read(&kac).expect("saved");
    let last = damaged.len() - 1;
    damaged[last] ^= 1;
    let bad = temp("damaged.kac");
    std::fs::write(&bad, &damaged).expect("write");
    let o = kaiten(&["--load", bad.to_str().expect("utf-8")]);
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("damaged.kac") && err.contains("checksum"),
        "{err}"
    );
    let _ = std::fs::remove_dir_all(kac.parent().expect("dir"));
}

#[test]
fn every_space_is_listed_and_out_needs_one() {
    let o = kaiten(&["--builtin", "walk", "--json"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let doc: serde_json::Value = serde_json::from_slice(&o.stdout).expect("JSON");
    let spaces: Vec<&str> = doc["results"]
        .as_array()
        .expect("results")
        .iter()
        .map(|r| r["space"].as_str().expect("name"))
        .collect();
    assert_eq!(spaces, ["expmap", "quat", "euler", "euler-raw"]);
    let o = kaiten(&["--builtin", "walk", "--out", "/tmp/never.bvh"]);
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("one space"));
    let o = kaiten(&["--builtin", "walk", "--precision-cm", "0"]);
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("precision"));
}
