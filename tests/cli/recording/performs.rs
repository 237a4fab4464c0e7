//! Every demo's script performs it: played as `kaiten record` plays it (demo clock, background
//! work waited for), its frames move and pass through visibly different states, and for a
//! script that does something, the end is not where the demo standing still ends.

use super::changed_share;
use kaiten::demos::{Kind, REGISTRY};
use kaiten::headless::Headless;

/// Frames per second of these runs: enough to see each step, few enough to be quick.
const FPS: f32 = 2.0;

/// The demo `id` recorded over its script (no card), as RGBA8 frames at `FPS`; with
/// `script` false, standing still for as long.
fn frames(headless: &mut Headless, id: &str, secs: f32, script: bool) -> Vec<Vec<u8>> {
    headless.viewer().select(id).expect("a demo");
    headless.viewer().reset_current();
    if script {
        headless.viewer().play_script();
    } else {
        headless.viewer().stop_script();
    }
    let n = (secs * FPS).round() as usize;
    let mut out = vec![headless.shot(id, 0.0).expect("frame 0")];
    for _ in 1..n {
        out.push(headless.advance(1.0 / FPS).expect("a frame"));
    }
    out
}

#[test]
fn every_demo_script_moves_through_visibly_different_states() {
    let mut failures = Vec::new();
    for entry in REGISTRY.iter() {
        if matches!(entry.kind, Kind::Screen) {
            assert!(
                entry.script.steps.is_empty() && entry.script.secs >= 2.0,
                "{}: a screen's script is a still of a few seconds",
                entry.id
            );
            continue;
        }
        let secs = entry.script.secs;
        assert!(
            (10.0..=20.0).contains(&secs),
            "{}: a {secs} s script (10 to 20 s)",
            entry.id
        );
        // A viewer each: a demo's state (and its camera) must not leak into the next.
        let mut headless = Headless::new([480, 270]).expect("a GPU adapter");
        headless.set_deterministic(true);
        let played = frames(&mut headless, entry.id, secs, true);
        // Visibly different states: some frame differs from the first in at least 0.5 % of
        // the window (a skeleton of a few hundred pixels moving), and the picture changes at
        // least twice.
        let most = played
            .iter()
            .map(|f| changed_share(&played[0], f, 4, 24))
            .fold(0.0, f64::max);
        let distinct = played.windows(2).filter(|w| w[0] != w[1]).count();
        if most < 0.005 || distinct < 2 {
            failures.push(format!(
                "{}: at most {:.2} % of the window changed, {distinct} of {} frames moved",
                entry.id,
                most * 100.0,
                played.len()
            ));
        }
        if !entry.script.steps.is_empty() {
            let still = frames(&mut headless, entry.id, secs, false);
            let apart = changed_share(
                played.last().expect("frames"),
                still.last().expect("frames"),
                4,
                24,
            );
            if apart < 0.002 {
                failures.push(format!(
                    "{}: the script's last frame is the still demo's ({:.2} % apart)",
                    entry.id,
                    apart * 100.0
                ));
            }
        }
    }
    assert!(failures.is_empty(), "{failures:#?}");
}
