//! X through the whole viewer while a demo's background work runs: the work's thread ends, and
//! the demo keeps showing what it had. The FK benchmark and the claims screen count no steps
//! of their own; their loops check for a cancel too.

use egui::Key;
use kaiten::headless::Headless;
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

/// Presses X and checks the work's thread ends (well before the `full` time a whole run
/// took) with nothing new shown.
fn cancel_and_check(h: &mut Headless, full: Duration, shown: &[kaiten::readout::Readout]) {
    assert!(h.viewer().busy(), "the work runs");
    h.press(Key::X);
    h.frame(1.0 / 30.0);
    assert!(!h.viewer().busy(), "X ends the wait");
    let start = Instant::now();
    while h.viewer().stopping() {
        assert!(
            start.elapsed() < full,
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

/// The readouts on show but the playback clock's.
fn report(h: &mut Headless) -> Vec<kaiten::readout::Readout> {
    report_of(&h.viewer().readouts())
}

fn report_of(readouts: &[kaiten::readout::Readout]) -> Vec<kaiten::readout::Readout> {
    readouts
        .iter()
        .filter(|r| r.id != "time")
        .cloned()
        .collect()
}

#[test]
fn x_stops_the_fk_benchmark_and_keeps_its_last_report() {
    let mut h = headless("fk-speed");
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
    let full = settle(&mut headless("claims"), Duration::from_secs(300));
    let mut h = headless("claims");
    h.frame(1.0 / 30.0);
    let shown = h.viewer().readouts();
    cancel_and_check(&mut h, full, &shown);
}
