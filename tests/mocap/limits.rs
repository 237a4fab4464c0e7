//! Hostile files stay bounded: each is refused (or read, if within the limits) while the test's
//! process never holds more than 1 GiB. The test runs alone in a child process
//! (`common::alone`), so the peak resident size (`VmHWM`) is this test's alone. Linux only (it
//! reads /proc).

#![cfg(target_os = "linux")]

use crate::common;
use std::fmt::Write as _;
use std::path::PathBuf;

/// The process's peak resident size in bytes, from /proc/self/status.
fn peak_rss_bytes() -> u64 {
    let status = std::fs::read_to_string("/proc/self/status").expect("/proc/self/status");
    let kb: u64 = status
        .lines()
        .find_map(|l| l.strip_prefix("VmHWM:"))
        .and_then(|v| v.trim().trim_end_matches("kB").trim().parse().ok())
        .expect("VmHWM in kB");
    kb * 1024
}

/// A BVH of `joints` joints, each a child of the one before (`nested`) or of the root.
fn bvh(joints: usize, nested: bool, frames: &str) -> String {
    let mut s = String::from(
        "HIERARCHY\nROOT J0\n{\nOFFSET 0 0 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n",
    );
    for j in 1..joints {
        let _ = write!(
            s,
            "JOINT J{j}\n{{\nOFFSET 0 1 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n"
        );
        if !nested {
            s.push_str("}\n");
        }
    }
    if nested {
        s.push_str(&"}\n".repeat(joints - 1));
    }
    s.push_str("}\nMOTION\n");
    s.push_str(frames);
    s
}

#[test]
fn hostile_files_are_refused_or_read_within_a_gibibyte() {
    if !common::alone::in_child(
        module_path!(),
        "hostile_files_are_refused_or_read_within_a_gibibyte",
    ) {
        return;
    }
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("hostile");
    std::fs::create_dir_all(&dir).expect("a temp dir");
    let zeros = |n: usize| vec!["0"; n * 3].join(" ");
    let cases: Vec<(&str, String, bool)> = vec![
        (
            "deep.bvh",
            bvh(100_000, true, "Frames: 1\nFrame Time: 0.01\n"),
            false,
        ),
        (
            "wide.bvh",
            bvh(1_000_000, false, "Frames: 1\nFrame Time: 0.01\n"),
            false,
        ),
        (
            "many-frames.bvh",
            bvh(
                31,
                false,
                "Frames: 18446744073709551615\nFrame Time: 0.01\n",
            ),
            false,
        ),
        (
            "at-the-joint-limit.bvh",
            bvh(
                kaiten::mocap::limits::MAX_JOINTS,
                false,
                &format!(
                    "Frames: 2\nFrame Time: 0.01\n{}\n{}\n",
                    zeros(10_000),
                    zeros(10_000)
                ),
            ),
            true,
        ),
    ];
    for (name, text, loads) in cases {
        let path = dir.join(name);
        std::fs::write(&path, text).expect("writes");
        let result = kaiten::mocap::load(&path, None);
        assert_eq!(result.is_ok(), loads, "{name}: {:?}", result.err());
        if let Err(e) = result {
            assert!(
                e.to_string().contains(name),
                "{name}: the error names the file: {e}"
            );
        }
    }
    // Devices behind a name that looks like a motion file (what a careless path can be).
    for device in ["/dev/zero", "/dev/urandom"] {
        let link = dir.join(format!("{}.bvh", device.trim_start_matches("/dev/")));
        let _ = std::fs::remove_file(&link);
        std::os::unix::fs::symlink(device, &link).expect("a symlink");
        let err = kaiten::mocap::load(&link, None).unwrap_err();
        assert!(err.to_string().contains("regular file"), "{device}: {err}");
    }
    let peak = peak_rss_bytes();
    eprintln!(
        "peak resident size {:.1} MiB",
        peak as f64 / (1 << 20) as f64
    );
    assert!(peak < 1 << 30, "peak resident size {peak} bytes");
}
