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

/// The rigid-body script flicks the bunny; explicit Euler gains energy until its ω overflows.
/// Every readout a frame of the recording shows (320×180, 30 fps, card and script) is a number or says what
/// happened, never NaN or ∞, and the explicit Euler body is said to have diverged.
#[test]
fn the_rigid_body_recording_says_diverged_where_explicit_euler_blows_up() {
    let entry = REGISTRY
        .iter()
        .find(|e| e.id == "rigid-body")
        .expect("rigid-body");
    let mut headless = Headless::new([320, 180]).expect("a GPU adapter");
    headless.set_deterministic(true);
    // As `kaiten record` plays it: the title card first (4 s, the bodies spinning under it).
    headless.viewer().set_title_cards(true);
    headless.viewer().select("rigid-body").expect("a demo");
    headless.viewer().play_script();
    headless.frame(0.0);
    let mut diverged = None;
    for i in 1..=((4.0 + entry.script.secs) * 30.0).round() as usize {
        headless.advance_drawn(1.0 / 30.0).expect("a frame");
        let t = i as f32 / 30.0;
        for r in headless.viewer().readouts() {
            assert!(
                r.value.is_finite(),
                "{t:.2} s: {} shows {}",
                r.id,
                r.value.display()
            );
            if r.id.starts_with("explicit-euler") && r.value.number().is_none() {
                diverged.get_or_insert((t, r.id.clone(), r.value.display()));
            }
        }
    }
    let (t, id, shown) = diverged.expect("explicit Euler diverges in the script");
    eprintln!("explicit Euler diverged at {t:.2} s: {id} {shown}");
    assert_eq!(shown, "diverged");
}

/// The ik script in numbers, as the recording plays it (480×270, frames drawn at 10 fps):
/// through the trap part (1.5–8.5 s) the target stays within reach, expmap on it and Euler
/// stuck hundreds of mm off, its gap changing as the target moves; after R, on the clip's frame,
/// the stirred target stays within reach and both follow.
#[test]
fn the_ik_script_shows_white_following_and_red_stuck_in_the_trap_then_both_following() {
    let entry = REGISTRY.iter().find(|e| e.id == "ik").expect("ik");
    let mut headless = Headless::new([480, 270]).expect("a GPU adapter");
    headless.set_deterministic(true);
    headless.viewer().select("ik").expect("a demo");
    headless.viewer().reset_current();
    headless.viewer().play_script();
    headless.frame(0.0);
    let mut trap_euler = Vec::new();
    let steps = (entry.script.secs * 10.0).round() as usize;
    eprintln!("  t (s)  expmap (mm)  Euler (mm)  beyond reach (mm)");
    for i in 1..=steps {
        headless.advance_drawn(0.1).expect("a frame");
        let t = i as f32 / 10.0;
        let readouts = headless.viewer().readouts();
        let number = |id: &str| kaiten::readout::number(&readouts, id);
        let (expmap, euler) = (
            number("expmap-residual").expect("expmap"),
            number("euler-residual").expect("Euler"),
        );
        let beyond = number("out-of-reach").ok();
        if i % 5 == 0 {
            eprintln!("{t:7.1} {expmap:12.2} {euler:11.1} {beyond:>18?}");
        }
        let trap = (1.6..8.5).contains(&t);
        let stir = (11.6..16.5).contains(&t);
        if trap || stir {
            assert!(
                beyond.is_none(),
                "{t} s: the target left the reach by {beyond:?} mm"
            );
            assert!(expmap < 1.0, "{t} s: white {expmap} mm off");
        }
        if trap {
            assert!(euler > 100.0, "{t} s: red reached the target ({euler} mm)");
            trap_euler.push(euler);
        }
        if stir {
            assert!(euler < 1.0, "{t} s: red {euler} mm off on the clip frame");
        }
    }
    let (lo, hi) = trap_euler
        .iter()
        .fold((f64::INFINITY, 0.0f64), |(lo, hi), &e| {
            (lo.min(e), hi.max(e))
        });
    eprintln!("red in the trap: {lo:.1} to {hi:.1} mm");
    assert!(
        hi - lo > 100.0,
        "the target hardly moved in the trap: {lo} to {hi} mm"
    );
}
