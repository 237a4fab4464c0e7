//! `kaiten convert` end to end: the built binary run as a process, as a user would run it.

use std::io::Write;
use std::process::{Command, Output, Stdio};

/// Runs `kaiten convert ARGS` with `stdin` piped in.
fn convert(args: &[&str], stdin: &str) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_kaiten"))
        .arg("convert")
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("kaiten binary runs");
    child
        .stdin
        .take()
        .expect("piped stdin")
        .write_all(stdin.as_bytes())
        .expect("write stdin");
    child.wait_with_output().expect("kaiten finishes")
}

fn numbers(line: &str) -> Vec<f64> {
    line.split_whitespace()
        .map(|s| s.parse().expect("output is numbers"))
        .collect()
}

fn text(bytes: &[u8]) -> String {
    String::from_utf8(bytes.to_vec()).expect("UTF-8 output")
}

fn assert_close(got: &[f64], want: &[f64], tol: f64) {
    assert_eq!(got.len(), want.len(), "{got:?} vs {want:?}");
    for (g, w) in got.iter().zip(want) {
        assert!((g - w).abs() <= tol, "{got:?} vs {want:?}");
    }
}

#[test]
fn the_help_examples_work() {
    let help = Command::new(env!("CARGO_BIN_EXE_kaiten"))
        .args(["convert", "--help"])
        .output()
        .expect("runs");
    assert!(help.status.success());
    let help = text(&help.stdout);
    assert!(
        help.contains("Examples:") && help.contains("euler:ZXY"),
        "{help}"
    );

    // Quarter turn about z to intrinsic ZXY degrees: (90, 0, 0).
    let out = convert(
        &["--from", "quat", "--to", "euler:ZXY", "--degrees"],
        "0 0 0.7071067811865476 0.7071067811865476\n",
    );
    assert!(out.status.success());
    assert_close(&numbers(&text(&out.stdout)), &[90.0, 0.0, 0.0], 1e-12);

    // BVH ZXY 30 45 60 degrees: Rz(30)·Rx(45)·Ry(60), quaternion from scipy
    // (Rotation.from_euler('ZXY', [30, 45, 60], degrees=True).as_quat()).
    let out = convert(
        &["--from", "euler:ZXY", "--to", "quat", "--degrees"],
        "30 45 60\n",
    );
    assert!(out.status.success());
    assert_close(
        &numbers(&text(&out.stdout)),
        &[
            0.200562121146575,
            0.531975695182167,
            0.391903837329120,
            0.723317411364712,
        ],
        1e-12,
    );

    // Every form at once, comma separated input.
    let out = convert(
        &["--from", "rotvec", "--to", "all"],
        "0, 0, 1.5707963267948966\n",
    );
    assert!(out.status.success());
    let all = text(&out.stdout);
    assert_eq!(all.lines().count(), 1);
    assert_eq!(all.matches("euler:").count(), 24, "{all}");
    for part in ["quat ", "matrix ", "axis-angle ", "rotvec ", "logquat "] {
        assert!(all.contains(part), "{part} missing in {all}");
    }
    let logquat = all
        .split("; ")
        .find_map(|p| p.strip_prefix("logquat "))
        .expect("logquat part");
    assert_close(
        &numbers(logquat),
        &[0.0, 0.0, std::f64::consts::FRAC_PI_4],
        1e-15,
    );
}

#[test]
fn reads_a_file_and_keeps_full_precision() {
    let path = std::env::temp_dir().join(format!("kaiten-convert-{}.txt", std::process::id()));
    std::fs::write(
        &path,
        "# two matrices\n1 0 0 0 1 0 0 0 1\n\n0,-1,0, 1,0,0, 0,0,1\n",
    )
    .expect("temp file");
    let out = Command::new(env!("CARGO_BIN_EXE_kaiten"))
        .args(["convert", "--from", "matrix", "--to", "rotvec"])
        .arg(&path)
        .output()
        .expect("runs");
    std::fs::remove_file(&path).ok();
    assert!(out.status.success(), "{}", text(&out.stderr));
    let stdout = text(&out.stdout);
    let lines: Vec<&str> = stdout.lines().collect();
    assert_eq!(lines.len(), 2, "{stdout}");
    assert_close(&numbers(lines[0]), &[0.0, 0.0, 0.0], 0.0);
    // A quarter turn about z; printed digits must read back to within 1 ulp or so of π/2.
    assert_close(
        &numbers(lines[1]),
        &[0.0, 0.0, std::f64::consts::FRAC_PI_2],
        1e-15,
    );

    // A quaternion printed and read back gives the same f64s (shortest round-trip printing).
    let q = "0.1 0.2 0.3 0.9273618495495703\n";
    let once = convert(&["--from", "quat", "--to", "quat"], q);
    let twice = convert(&["--from", "quat", "--to", "quat"], &text(&once.stdout));
    assert_eq!(text(&once.stdout), text(&twice.stdout));
}

#[test]
fn bad_lines_are_reported_with_their_numbers_and_the_rest_converted() {
    let input = "0 0 0 1\n1 2\n0 0 1 0\nx y z w\n0 0 0 0\n0 1 0 0\n";
    let out = convert(&["--from", "quat", "--to", "axis-angle"], input);
    assert_eq!(out.status.code(), Some(1));
    let stdout = text(&out.stdout);
    let lines: Vec<&str> = stdout.lines().collect();
    assert_eq!(lines.len(), 3, "{stdout}");
    assert_close(
        &numbers(lines[1]),
        &[0.0, 0.0, 1.0, std::f64::consts::PI],
        1e-15,
    );
    assert_close(
        &numbers(lines[2]),
        &[0.0, 1.0, 0.0, std::f64::consts::PI],
        1e-15,
    );
    let stderr = text(&out.stderr);
    assert!(
        stderr.contains("<stdin>:2: error: quat needs 4 numbers, found 2"),
        "{stderr}"
    );
    assert!(
        stderr.contains("<stdin>:4: error: \"x\" is not a finite number"),
        "{stderr}"
    );
    assert!(
        stderr.contains("<stdin>:5: error: quaternion has zero length"),
        "{stderr}"
    );
    assert!(
        !stderr.contains("<stdin>:1:") && !stderr.contains("<stdin>:3:"),
        "{stderr}"
    );
}

#[test]
fn non_rotation_matrices_and_bad_arguments_are_rejected() {
    let out = convert(
        &["--from", "matrix", "--to", "quat"],
        "2 0 0 0 1 0 0 0 1\n-1 0 0 0 1 0 0 0 1\n",
    );
    assert_eq!(out.status.code(), Some(1));
    let stderr = text(&out.stderr);
    assert!(
        stderr.contains("<stdin>:1: error: not a rotation matrix"),
        "{stderr}"
    );
    assert!(
        stderr.contains("<stdin>:2: error: not a rotation matrix"),
        "{stderr}"
    );

    let out = convert(&["--from", "euler:XXY", "--to", "quat"], "");
    assert!(!out.status.success());
    assert!(text(&out.stderr).contains("bad Euler convention"));

    let out = Command::new(env!("CARGO_BIN_EXE_kaiten"))
        .args(["convert", "--from", "quat", "--to", "quat", "/no/such/file"])
        .output()
        .expect("runs");
    assert!(!out.status.success());
    assert!(text(&out.stderr).contains("/no/such/file"));
}

#[test]
fn degrees_apply_to_every_angle_and_gimbal_lock_is_warned() {
    let out = convert(
        &["--from", "axis-angle", "--to", "rotvec", "--degrees"],
        "0 2 0 90\n",
    );
    assert!(out.status.success());
    assert_close(&numbers(&text(&out.stdout)), &[0.0, 90.0, 0.0], 1e-12);
    let out = convert(
        &["--from", "rotvec", "--to", "logquat", "--degrees"],
        "0 90 0\n",
    );
    assert_close(&numbers(&text(&out.stdout)), &[0.0, 45.0, 0.0], 1e-12);

    let out = convert(
        &["--from", "euler:XYZ", "--to", "euler:XYZ", "--degrees"],
        "10 90 20\n",
    );
    assert!(out.status.success(), "a warning is not an error");
    assert!(text(&out.stderr).contains("<stdin>:1: warning: gimbal lock in XYZ"));
    let angles = numbers(&text(&out.stdout));
    // Locked: the third angle is 0 and the first carries 10 + 20 (intrinsic XYZ at +90°: a + c).
    assert_close(&angles, &[30.0, 90.0, 0.0], 1e-9);
}

/// Large but finite input never prints NaN: a quaternion of 1e300s (or of 1e-320s) is scaled
/// before it is normalised, an axis of 1e300s too; angles beyond 1e6 rad (a rotation vector of
/// 1e308, whose length overflows) and matrix entries beyond ±2 are refused, with the line number.
#[test]
fn huge_and_tiny_numbers_never_print_nan() {
    let ok = [
        ("quat", "1e300 1e300 1e300 1e300", vec![0.5, 0.5, 0.5, 0.5]),
        (
            "quat",
            "1e-320 0 0 1e-320",
            vec![
                std::f64::consts::FRAC_1_SQRT_2,
                0.0,
                0.0,
                std::f64::consts::FRAC_1_SQRT_2,
            ],
        ),
        (
            "axis-angle",
            "1e300 0 0 1",
            vec![0.5f64.sin(), 0.0, 0.0, 0.5f64.cos()],
        ),
        (
            "rotvec",
            "1e6 0 0",
            vec![(5e5f64).sin().abs(), 0.0, 0.0, (5e5f64).cos().abs()],
        ),
    ];
    for (from, line, want) in ok {
        let out = convert(&["--from", from, "--to", "quat"], line);
        assert!(out.status.success(), "{from} {line}: {}", text(&out.stderr));
        let got = numbers(text(&out.stdout).trim());
        assert_close(
            &got.iter().map(|x| x.abs()).collect::<Vec<_>>(),
            &want,
            1e-9,
        );
    }
    let refused = [
        (
            "rotvec",
            "1e308 0 0",
            "angle 1e308 rad is out of range: at most 1e6 rad",
        ),
        (
            "rotvec",
            "1e308 1e308 1e308",
            "angle 1.7320508075688772e308 rad is out of range",
        ),
        ("logquat", "0 -1e300 0", "angle 1e300 rad is out of range"),
        (
            "axis-angle",
            "0 0 1 1e300",
            "angle 1e300 rad is out of range",
        ),
        ("euler:ZXY", "1e308 0 0", "angle 1e308 rad is out of range"),
        (
            "matrix",
            "1e300 0 0 0 1 0 0 0 1",
            "not a rotation matrix: entry 1e300",
        ),
    ];
    for (from, line, expect) in refused {
        for to in ["quat", "all"] {
            let out = convert(&["--from", from, "--to", to], line);
            assert!(!out.status.success(), "{from} {line}");
            let (stdout, stderr) = (text(&out.stdout), text(&out.stderr));
            assert!(!stdout.contains("NaN"), "{from} {line}: {stdout}");
            assert!(
                stderr.contains(&format!("<stdin>:1: error: {expect}")),
                "{from} {line}: {stderr}"
            );
        }
    }
    // Degrees: the limit is on the angle in radians, and the message says so.
    let out = convert(
        &["--from", "rotvec", "--to", "quat", "--degrees"],
        "1e308 0 0",
    );
    assert!(!out.status.success());
    assert!(
        text(&out.stderr).contains("out of range"),
        "{}",
        text(&out.stderr)
    );
}
