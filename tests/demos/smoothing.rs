//! The smoothing and compression demos show the numbers `kaiten smooth` and `kaiten compress`
//! print on the same settings. Each demo is set up as a presenter would set its sliders, left to
//! finish its background work, and its readouts (what the panel shows) and reports are compared
//! with the CLI's `--json`, run as a process. Also: the smoothing demo's default shows the
//! raw-Euler flip, and a dropped CMU file is what both demos then work on.

use crate::common;

use crate::common::cli::{assert_json_close, kaiten, text};
use kaiten::anim::curves::Space;
use kaiten::anim::smoothing::Kernel;
use kaiten::demos::Demo;
use kaiten::demos::compression::CompressionDemo;
use kaiten::demos::smoothing::SmoothingDemo;
use kaiten::mocap::bvh;
use std::time::{Duration, Instant};

/// Steps `demo` by 0 s until its background work is done (two minutes at most: debug builds on
/// a loaded two-core machine).
fn settle(demo: &mut dyn Demo) {
    let start = Instant::now();
    demo.update(0.0);
    while demo.busy() {
        assert!(
            start.elapsed() < Duration::from_secs(120),
            "background work finishes"
        );
        std::thread::sleep(Duration::from_millis(2));
        demo.update(0.0);
    }
}

/// The CLI's JSON document.
fn cli_json(subcommand: &str, args: &[&str]) -> serde_json::Value {
    let out = kaiten(subcommand, args);
    assert!(out.status.success(), "{}", text(&out.stderr));
    serde_json::from_slice(&out.stdout).expect("JSON")
}

/// The result for space `name` in a CLI document.
fn result<'a>(doc: &'a serde_json::Value, name: &str) -> &'a serde_json::Value {
    doc["results"]
        .as_array()
        .expect("results")
        .iter()
        .find(|r| r["space"] == name)
        .unwrap_or_else(|| panic!("no {name} in {doc}"))
}

fn assert_close(shown: f64, cli: &serde_json::Value, at: &str) {
    let cli = cli.as_f64().unwrap_or_else(|| panic!("{at}: not a number"));
    assert!(
        (shown - cli).abs() <= 1e-12 * shown.abs().max(cli.abs()),
        "{at}: window {shown} vs CLI {cli}"
    );
}

/// Checks every smoothing readout of `demo` against `doc` for the (space, label) pairs.
fn assert_smoothing_agrees(demo: &SmoothingDemo, doc: &serde_json::Value, spaces: &[Space]) {
    for &space in spaces {
        let r = result(doc, space.name());
        let shown = demo.readout(space).expect("computed for these settings");
        assert_json_close(
            &serde_json::to_value(shown).expect("serialises"),
            r,
            space.name(),
        );
    }
    for space in spaces {
        let r = result(doc, space.name());
        let at = |what: &str| format!("{}-{what}", space.name());
        assert_close(
            demo.number(&at("rms")).unwrap(),
            &r["error"]["rms_cm"],
            &at("rms"),
        );
        assert_close(
            demo.number(&at("max")).unwrap(),
            &r["error"]["max_cm"],
            &at("max"),
        );
        assert_close(
            demo.number(&at("jitter")).unwrap(),
            &r["jitter_deg_per_sec2"],
            &at("jitter"),
        );
        assert_close(
            demo.number("noisy-rms").unwrap(),
            &r["noisy_error"]["rms_cm"],
            "noisy RMS",
        );
        assert_close(
            demo.number("noisy-jitter").unwrap(),
            &r["noisy_jitter_deg_per_sec2"],
            "noisy jitter",
        );
    }
}

#[test]
fn smoothing_readouts_are_kaiten_smooths() {
    let mut demo = SmoothingDemo::new();
    let s = demo.settings_mut();
    s.noise_deg = 2.5;
    s.seed = 7;
    s.filter.kernel = Kernel::Box;
    s.filter.sigma_frames = 3.0;
    s.euler_space = Space::EulerUnwrapped;
    s.quat = true;
    settle(&mut demo);
    let doc = cli_json(
        "smooth",
        &[
            "--builtin",
            "dance",
            "--kernel",
            "box",
            "--sigma",
            "3",
            "--noise",
            "2.5",
            "--seed",
            "7",
            "--json",
        ],
    );
    assert_smoothing_agrees(
        &demo,
        &doc,
        &[Space::EulerUnwrapped, Space::Expmap, Space::Quat],
    );
}

#[test]
fn the_default_shows_the_raw_euler_flip_that_expmap_avoids() {
    let mut demo = SmoothingDemo::new();
    settle(&mut demo);
    let doc = cli_json(
        "smooth",
        &[
            "--builtin",
            "dance",
            "--space",
            "euler",
            "--space",
            "expmap",
            "--sigma",
            "4",
            "--noise",
            "1",
            "--seed",
            "1",
            "--json",
        ],
    );
    assert_smoothing_agrees(&demo, &doc, &[Space::Euler, Space::Expmap]);
    // The body flips over in red (measured: 168 cm worst, 23 cm RMS); blue stays within
    // centimetres (16 cm worst, in the fast turn, 1.1 cm RMS).
    assert!(demo.number("euler-max").unwrap() > 100.0);
    assert!(demo.number("expmap-max").unwrap() < 25.0);
    assert!(demo.number("expmap-rms").unwrap() < 0.1 * demo.number("euler-rms").unwrap());
}

/// Checks the compression readouts and reports of `demo` against `doc`.
fn assert_compression_agrees(demo: &CompressionDemo, doc: &serde_json::Value, spaces: &[Space]) {
    for &space in spaces {
        let r = result(doc, space.name());
        let shown = demo.report(space).expect("computed for these settings");
        assert_json_close(
            &serde_json::to_value(shown).expect("serialises"),
            r,
            space.name(),
        );
    }
    for space in spaces {
        let r = result(doc, space.name());
        let at = |what: &str| format!("{}-{what}", space.name());
        assert_close(
            demo.number(&at("ratio")).unwrap(),
            &r["ratio"],
            &at("ratio"),
        );
        assert_close(
            demo.number(&at("vertex-max")).unwrap(),
            &r["vertex_error"]["max_cm"],
            &at("vertex-max"),
        );
        assert_close(
            demo.number(&at("vertex-p99")).unwrap(),
            &r["vertex_error"]["p99_cm"],
            &at("vertex-p99"),
        );
        assert_close(
            demo.number(&at("joint-max")).unwrap(),
            &r["joint_error"]["max_cm"],
            &at("joint-max"),
        );
    }
}

#[test]
fn compression_readouts_and_plot_are_kaiten_compresss() {
    let mut demo = CompressionDemo::new();
    let s = demo.settings_mut();
    s.components = 10;
    s.bits = Some(10);
    s.quat = true;
    settle(&mut demo);
    let doc = cli_json(
        "compress",
        &[
            "--builtin",
            "dance",
            "--components",
            "10",
            "--bits",
            "10",
            "--json",
        ],
    );
    let spaces = [Space::EulerUnwrapped, Space::Expmap, Space::Quat];
    assert_compression_agrees(&demo, &doc, &spaces);
    // The rate–distortion plot's points are the CLI's sweep.
    let sweep = cli_json(
        "compress",
        &["--builtin", "dance", "--sweep", "--bits", "10", "--json"],
    );
    for space in spaces {
        let want: Vec<&serde_json::Value> = sweep["results"]
            .as_array()
            .expect("results")
            .iter()
            .filter(|r| r["space"] == space.name())
            .collect();
        let shown = demo.sweep(space).expect("swept at 10 bits");
        assert_eq!(shown.len(), want.len(), "{}", space.name());
        for (got, want) in shown.iter().zip(want) {
            assert_json_close(
                &serde_json::to_value(got).expect("serialises"),
                want,
                space.name(),
            );
        }
    }
}

#[test]
fn a_dropped_cmu_file_is_what_both_demos_measure() {
    let Some(dir) = common::data::mocap_dir() else {
        return;
    };
    let path = dir.join("cmu_05_06_dance.bvh");
    let motion = bvh::load(&path).expect("the dance file reads");
    let file = path.to_str().expect("a UTF-8 path");

    let mut smoothing = SmoothingDemo::new();
    assert!(smoothing.open_motion(&motion, "cmu_05_06_dance.bvh"));
    smoothing.settings_mut().noise_deg = 0.0;
    settle(&mut smoothing);
    let doc = cli_json(
        "smooth",
        &[
            file, "--space", "euler", "--space", "expmap", "--sigma", "4", "--noise", "0", "--json",
        ],
    );
    assert_smoothing_agrees(&smoothing, &doc, &[Space::Euler, Space::Expmap]);

    let mut compression = CompressionDemo::new();
    assert!(compression.open_motion(&motion, "cmu_05_06_dance.bvh"));
    compression.settings_mut().components = 16;
    settle(&mut compression);
    let doc = cli_json("compress", &[file, "--components", "16", "--json"]);
    assert_compression_agrees(&compression, &doc, &[Space::EulerUnwrapped, Space::Expmap]);
}

#[test]
fn an_opened_motion_is_computed_only_once_its_demo_is_shown() {
    // The shell offers every file to every demo and updates only the one on show: a demo that
    // is not on show must not start a fit or a filter run for it.
    let motion = kaiten::mocap::procedural::dance();
    let mut compression = CompressionDemo::new();
    let mut smoothing = SmoothingDemo::new();
    let demos: [&mut dyn Demo; 2] = [&mut compression, &mut smoothing];
    for demo in demos {
        assert!(demo.open_motion(&motion, "dance.bvh"));
        assert!(!demo.busy(), "opening starts no worker");
        assert!(demo.readouts().is_empty(), "nothing computed yet");
        demo.update(0.0);
        assert!(demo.busy(), "the first update starts the work");
        settle(demo);
        assert!(!demo.readouts().is_empty(), "and it is shown");
    }
}

#[test]
fn compression_shows_raw_euler_unwrapped_euler_and_expmap_as_headlines() {
    let mut demo = CompressionDemo::new();
    settle(&mut demo);
    let readouts = demo.readouts();
    let headlines: Vec<&str> = readouts
        .iter()
        .filter(|r| r.headline.is_some())
        .map(|r| r.id.as_str())
        .collect();
    assert_eq!(
        headlines,
        [
            "euler-vertex-max",
            "euler-unwrapped-vertex-max",
            "expmap-vertex-max"
        ]
    );
    let raw = demo.number("euler-vertex-max").unwrap();
    let unwrapped = demo.number("euler-unwrapped-vertex-max").unwrap();
    let expmap = demo.number("expmap-vertex-max").unwrap();
    eprintln!(
        "k = 6, max vertex error: raw Euler {raw} cm, unwrapped {unwrapped} cm, expmap {expmap} cm"
    );
    // The dance spins past ±180°: raw angles jump there, which PCA cannot follow.
    assert!(raw > unwrapped, "raw {raw} cm vs unwrapped {unwrapped} cm");
    // Each is the library's report for its space.
    for (space, value) in [
        (Space::Euler, raw),
        (Space::EulerUnwrapped, unwrapped),
        (Space::Expmap, expmap),
    ] {
        let report = demo.report(space).expect("computed");
        assert_eq!(report.vertex_error.max_cm, value, "{}", space.name());
    }
}

#[test]
fn cancel_stops_the_run_and_keeps_what_is_shown() {
    let mut demo = SmoothingDemo::new();
    settle(&mut demo);
    let shown = demo.readout(Space::Expmap);
    assert!(shown.is_some(), "a first run is shown");
    demo.settings_mut().filter.sigma_frames += 3.0;
    demo.update(0.0);
    assert!(demo.busy(), "the new sigma starts a run");
    demo.cancel();
    assert!(!demo.busy(), "cancel ends it");
    for _ in 0..20 {
        demo.update(0.0);
        assert!(
            !demo.busy(),
            "a cancelled run is not started again by itself"
        );
    }
    // What was shown stays: back at its settings, it is on show again.
    demo.settings_mut().filter.sigma_frames -= 3.0;
    assert_eq!(demo.readout(Space::Expmap), shown);
    // The next change of the settings computes again.
    demo.settings_mut().filter.sigma_frames += 1.0;
    settle(&mut demo);
    assert_ne!(demo.readout(Space::Expmap), shown);
}

#[test]
fn a_cancelled_job_stops_at_its_next_step() {
    use kaiten::ui::worker::Worker;
    use std::sync::Arc;
    use std::sync::atomic::{AtomicBool, Ordering};
    /// Set when the job's thread drops it: the job has ended.
    struct Ended(Arc<AtomicBool>);
    impl Drop for Ended {
        fn drop(&mut self) {
            self.0.store(true, Ordering::SeqCst);
        }
    }
    let ended = Arc::new(AtomicBool::new(false));
    let guard = Ended(ended.clone());
    let mut worker: Worker<()> = Worker::default();
    worker.request("spin", move |progress| {
        let _guard = guard;
        loop {
            progress.step();
            std::thread::sleep(Duration::from_millis(1));
        }
    });
    assert!(worker.busy());
    assert!(worker.cancel());
    assert!(!worker.busy());
    let start = Instant::now();
    while !ended.load(Ordering::SeqCst) {
        assert!(start.elapsed() < Duration::from_secs(10), "the job ends");
        std::thread::sleep(Duration::from_millis(2));
    }
    assert!(worker.poll().is_none());
    assert_eq!(worker.error(), None, "a cancel is no failure");
    assert!(!worker.cancel(), "nothing left to cancel");
}
