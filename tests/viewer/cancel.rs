//! X through the whole viewer while a demo's background work runs: the work's thread ends, and
//! the demo keeps showing what it had. The FK benchmark and the claims screen count no steps
//! of their own; their loops check for a cancel too.

use egui::Key;
use kaiten::headless::Headless;
use std::path::Path;
use std::time::{Duration, Instant};

fn headless(id: &str) -> Headless {
    let mut h = Headless::new([640, 360]).expect("a GPU adapter (llvmpipe is enough)");
    h.set_deterministic(true);
    h.viewer().select(id).expect("a demo of the registry");
    h
}

/// Frames until the demo's work is done (at most `limit`); the seconds it took.
fn settle(h: &mut Headless, limit: Duration) -> Duration {
    let start = Instant::now();
    h.frame(1.0 / 30.0);
    while h.viewer().busy() {
        assert!(start.elapsed() < limit, "the work ends within {limit:?}");
        std::thread::sleep(Duration::from_millis(5));
        h.frame(1.0 / 30.0);
    }
    start.elapsed()
}

/// Presses X and checks the work's thread ends within a quarter of the `full` time a whole
/// run took (a run left to finish takes nearly all of it), with nothing new shown.
fn cancel_and_check(h: &mut Headless, full: Duration, shown: &[kaiten::readout::Readout]) {
    assert!(h.viewer().busy(), "the work runs");
    h.press(Key::X);
    h.frame(1.0 / 30.0);
    assert!(!h.viewer().busy(), "X ends the wait");
    let start = Instant::now();
    while h.viewer().stopping() {
        assert!(
            start.elapsed() < full / 4,
            "the cancelled work's thread ends (a whole run took {full:?})"
        );
        std::thread::sleep(Duration::from_millis(2));
    }
    for _ in 0..10 {
        h.frame(1.0 / 30.0);
        assert!(!h.viewer().busy(), "a cancelled run is not started again");
    }
    assert_eq!(report(h), report_of(shown), "what was shown stays");
}

/// The readouts on show but those that follow playback (its clock, and the FK-speed demo's
/// gap between layouts on the frame on show).
fn report(h: &mut Headless) -> Vec<kaiten::readout::Readout> {
    report_of(&h.viewer().readouts())
}

fn report_of(readouts: &[kaiten::readout::Readout]) -> Vec<kaiten::readout::Readout> {
    readouts
        .iter()
        .filter(|r| !["time", "layouts-max-gap"].contains(&r.id.as_str()))
        .cloned()
        .collect()
}

/// A BVH of `joints` joints in a row under the root, 3 rotation channels each, `frames`
/// frames: work on it takes far longer than the frames drawn meanwhile.
fn wide_bvh(joints: usize, frames: usize) -> std::path::PathBuf {
    use std::fmt::Write as _;
    let mut text = String::from("HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\n");
    text.push_str("CHANNELS 3 Zrotation Xrotation Yrotation\n");
    for j in 1..joints {
        let _ = writeln!(
            text,
            "JOINT J{j}\n{{\nOFFSET 0 1 0\nCHANNELS 3 Zrotation Xrotation Yrotation"
        );
    }
    text.push_str("End Site\n{\nOFFSET 0 1 0\n}\n");
    text.push_str(&"}\n".repeat(joints));
    let _ = writeln!(text, "MOTION\nFrames: {frames}\nFrame Time: 0.05");
    for f in 0..frames {
        let _ = writeln!(text, "{}", format!("{f} 0 0 ").repeat(joints).trim_end());
    }
    let path = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("cancel-{joints}x{frames}.bvh"));
    std::fs::write(&path, text).expect("writes");
    path
}

#[test]
fn x_stops_the_fk_benchmark_and_keeps_its_last_report() {
    let mut h = headless("fk-speed");
    h.open(&[wide_bvh(500, 20)]).expect("opens");
    assert_eq!(h.viewer().current_id(), "fk-speed");
    h.press(Key::R);
    let full = settle(&mut h, Duration::from_secs(300));
    let shown = h.viewer().readouts();
    h.press(Key::R);
    h.frame(1.0 / 30.0);
    cancel_and_check(&mut h, full, &shown);
    // The next run computes again.
    h.press(Key::R);
    settle(&mut h, Duration::from_secs(300));
}

#[test]
fn x_stops_the_claims_check_and_it_is_not_restarted() {
    // A clip of 200 joints × 40 frames, whose claims take far longer than the frames drawn meanwhile;
    // each open of it is a new clip to check.
    let open = |h: &mut Headless| {
        h.open(&[wide_bvh(200, 40)]).expect("opens");
        h.viewer().select("claims").expect("claims");
    };
    let mut h = headless("claims");
    // The first frames also measure the talk's own claims: the check is timed on a second open.
    open(&mut h);
    settle(&mut h, Duration::from_secs(300));
    open(&mut h);
    let full = settle(&mut h, Duration::from_secs(300));
    open(&mut h);
    h.frame(1.0 / 30.0);
    let shown = h.viewer().readouts();
    cancel_and_check(&mut h, full, &shown);
}
