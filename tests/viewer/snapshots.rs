//! Golden PNGs of every registered demo through the headless path (the window's own frame
//! function), and the presenter keys driven headlessly.
//!
//! Each shot is taken in the deterministic mode (wall-clock figures hidden) and compared twice:
//! its pixels with tests/snapshots/NAME.png, and the readouts on show with
//! tests/snapshots/NAME.readouts.json (every id, kind and value; timings by id and kind only).
//!
//! Set `KAITEN_UPDATE_SNAPSHOTS=1` to rewrite both. On a pixel mismatch the actual image and a
//! difference image are written under the test's target tmp dir and named in the failure
//! message.

use kaiten::demos::REGISTRY;
use kaiten::headless::{Headless, save_png};
use std::path::{Path, PathBuf};

const SIZE: [u32; 2] = [960, 540];
/// The status line (fps, CPU time, adapter name) differs from machine to machine and run to run;
/// it is the bottom strip of the window and is left out of the comparison.
const STATUS_STRIP_PX: u32 = 28;
/// A pixel "differs" when a channel is off by more than this (of 255).
/// Measured on this machine (mesa llvmpipe, LLVM 15) at 960x540: references made on GL vs
/// renders on lavapipe Vulkan differ in at most 21 pixels, all but one by <= 8; so 24 leaves
/// room for another mesa version's rounding on MSAA edges without hiding real changes.
const CHANNEL_TOLERANCE: u8 = 24;
/// Pixels allowed to differ beyond the channel tolerance. GL vs Vulkan above: at most 21. One
/// readout's value written differently changes about 46 (measured at 960x540: the IK demo's
/// three solve timings shown vs hidden differ in 138 pixels), so 40 lets driver noise through
/// and fails on a changed readout; `a_changed_readout_fails_the_pixel_comparison` checks it.
const MAX_DIFFERING_PX: usize = 40;
/// Relative tolerance of a readout's value against its golden file (the values are computed
/// in f64 by deterministic code; this absorbs only formatting of the last digit).
const READOUT_TOLERANCE: f64 = 1e-9;

/// (snapshot name, demo id, keys pressed first)
fn cases() -> Vec<(String, &'static str, Vec<egui::Key>)> {
    let mut cases: Vec<_> = REGISTRY
        .iter()
        .map(|e| (e.id.to_string(), e.id, vec![]))
        .collect();
    // The quiz starts with its 3D view hidden; also check the revealed bunny.
    cases.push(("quiz-revealed".into(), "quiz", vec![egui::Key::V]));
    // IK: the gimbal trap (T), red stuck, white there; E twice shows both curve plots too.
    cases.push((
        "ik-trap-both".into(),
        "ik",
        vec![egui::Key::E, egui::Key::E, egui::Key::T],
    ));
    cases
}

fn snapshot_dir() -> PathBuf {
    PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/snapshots"))
}

/// Compares `actual` with the PNG at `reference`; `Err` describes the mismatch.
fn compare(name: &str, actual: &[u8], reference: &Path) -> Result<(), String> {
    let expected = image::open(reference)
        .map_err(|e| {
            format!(
                "{name}: cannot read {}: {e} (KAITEN_UPDATE_SNAPSHOTS=1 writes it)",
                reference.display()
            )
        })?
        .to_rgba8();
    if expected.dimensions() != (SIZE[0], SIZE[1]) {
        return Err(format!(
            "{name}: reference is {:?}, rendered {SIZE:?}",
            expected.dimensions()
        ));
    }
    let compared_rows = SIZE[1] - STATUS_STRIP_PX;
    let mut diff = vec![0u8; actual.len()];
    let mut differing = 0usize;
    for (i, (a, e)) in actual
        .chunks_exact(4)
        .zip(expected.as_raw().chunks_exact(4))
        .enumerate()
    {
        let row = i as u32 / SIZE[0];
        let worst = a
            .iter()
            .zip(e)
            .map(|(x, y)| x.abs_diff(*y))
            .max()
            .unwrap_or(0);
        let bad = row < compared_rows && worst > CHANNEL_TOLERANCE;
        differing += usize::from(bad);
        let px = &mut diff[i * 4..i * 4 + 4];
        px.copy_from_slice(&if bad {
            [255, 0, 255, 255]
        } else {
            [worst, worst, worst, 255]
        });
    }
    if differing <= MAX_DIFFERING_PX {
        return Ok(());
    }
    let out = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("snapshot-failures");
    std::fs::create_dir_all(&out).map_err(|e| e.to_string())?;
    let actual_path = out.join(format!("{name}.actual.png"));
    let diff_path = out.join(format!("{name}.diff.png"));
    save_png(&actual_path, SIZE, actual).map_err(|e| e.to_string())?;
    save_png(&diff_path, SIZE, &diff).map_err(|e| e.to_string())?;
    Err(format!(
        "{name}: {differing} pixels differ (allowed {MAX_DIFFERING_PX}); see {} and {}",
        actual_path.display(),
        diff_path.display()
    ))
}

/// Compares the readouts on show (`kaiten shot --readouts` objects) with the golden file.
fn compare_readouts(
    name: &str,
    actual: &[serde_json::Value],
    reference: &Path,
) -> Result<(), String> {
    let text = std::fs::read_to_string(reference).map_err(|e| {
        format!(
            "{name}: cannot read {}: {e} (KAITEN_UPDATE_SNAPSHOTS=1 writes it)",
            reference.display()
        )
    })?;
    let expected: Vec<serde_json::Value> =
        serde_json::from_str(&text).map_err(|e| format!("{}: {e}", reference.display()))?;
    let ids = |v: &[serde_json::Value]| -> Vec<String> {
        v.iter().map(|r| r["id"].to_string()).collect()
    };
    if ids(actual) != ids(&expected) {
        return Err(format!(
            "{name}: readouts {:?}, expected {:?}",
            ids(actual),
            ids(&expected)
        ));
    }
    for (a, e) in actual.iter().zip(&expected) {
        let same = a["kind"] == e["kind"]
            && a["unit"] == e["unit"]
            && match (a["value"].as_f64(), e["value"].as_f64()) {
                _ if a["kind"] == "timing" => true,
                (Some(x), Some(y)) => {
                    (x - y).abs() <= READOUT_TOLERANCE * x.abs().max(y.abs()).max(1.0)
                }
                _ => a["value"] == e["value"],
            };
        if !same {
            return Err(format!("{name}: readout {} is {a}, expected {e}", a["id"]));
        }
    }
    Ok(())
}

#[test]
fn every_demo_matches_its_snapshot() {
    let update = std::env::var_os("KAITEN_UPDATE_SNAPSHOTS").is_some();
    let mut failures = Vec::new();
    for (name, id, keys) in cases() {
        // A fresh viewer per shot, so one shot's keys cannot leak into the next; on GL, the
        // backend the goldens are made on (lavapipe's Vulkan rounds the interpolation demo's see-through
        // ghosts differently: 93 pixels).
        let mut headless = Headless::on_backends(SIZE, wgpu::Backends::GL)
            .expect("a GPU adapter on GL (llvmpipe is enough)");
        headless.set_deterministic(true);
        for key in keys {
            headless.press(key);
        }
        let rgba = headless.shot(id, 1.0).expect("shot renders");
        let readouts: Vec<serde_json::Value> = headless
            .viewer()
            .readouts()
            .iter()
            .map(|r| r.to_json())
            .collect();
        let reference = snapshot_dir().join(format!("{name}.png"));
        let readouts_reference = snapshot_dir().join(format!("{name}.readouts.json"));
        if update {
            save_png(&reference, SIZE, &rgba).expect("writes the snapshot");
            // Timings differ run to run: the golden file keeps their id and kind only.
            let golden: Vec<serde_json::Value> = readouts
                .iter()
                .cloned()
                .map(|mut r| {
                    if r["kind"] == "timing" {
                        r["value"] = serde_json::Value::Null;
                    }
                    r
                })
                .collect();
            let json = serde_json::to_string_pretty(&golden).expect("JSON");
            std::fs::write(&readouts_reference, json + "\n").expect("writes the readouts");
            continue;
        }
        if let Err(message) = compare(&name, &rgba, &reference) {
            failures.push(message);
        }
        if let Err(message) = compare_readouts(&name, &readouts, &readouts_reference) {
            failures.push(message);
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn a_changed_readout_fails_the_pixel_comparison() {
    // The IK demo's solve timings, hidden in the deterministic mode, shown otherwise: the same
    // state with three readouts written differently must not pass as the same picture. The
    // timings sit below the headline readouts and the residual plot: at UI scale 0.75 they are
    // on screen at this size (at 1 they are scrolled below the panel's edge).
    let shot = |deterministic| {
        let mut headless = Headless::new(SIZE).expect("a GPU adapter");
        headless.viewer().set_look(kaiten::shell::Look {
            lang: kaiten::text::Lang::En,
            stage: false,
            ui_scale: 0.75,
        });
        headless.set_deterministic(deterministic);
        headless.shot("ik", 1.0).expect("shot renders")
    };
    let hidden = shot(true);
    let reference = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("ik-timings-hidden.png");
    save_png(&reference, SIZE, &hidden).expect("writes");
    assert!(
        compare("ik-same", &shot(true), &reference).is_ok(),
        "same state, same picture"
    );
    assert!(
        compare("ik-timings-shown", &shot(false), &reference).is_err(),
        "changed readouts must fail the comparison"
    );
}

#[test]
fn presenter_keys_switch_demos_and_a_bad_file_keeps_the_demo() {
    let mut headless = Headless::new([640, 360]).expect("a GPU adapter");
    assert_eq!(headless.viewer().current_id(), REGISTRY[0].id);
    headless.press(egui::Key::ArrowRight);
    headless.frame(0.0);
    assert_eq!(
        headless.viewer().current_id(),
        REGISTRY[1 % REGISTRY.len()].id
    );
    headless.press(egui::Key::PageUp);
    headless.frame(0.0);
    assert_eq!(headless.viewer().current_id(), REGISTRY[0].id);
    // The talk's ends do not wrap.
    headless.press(egui::Key::ArrowLeft);
    headless.frame(0.0);
    assert_eq!(headless.viewer().current_id(), REGISTRY[0].id);
    headless.press(egui::Key::End);
    headless.frame(0.0);
    assert_eq!(headless.viewer().current_id(), "references");
    headless.press(egui::Key::ArrowRight);
    headless.frame(0.0);
    assert_eq!(headless.viewer().current_id(), "references");
    headless.press(egui::Key::Home);
    headless.frame(0.0);
    assert_eq!(headless.viewer().current_id(), "title");
    // Digit 1 is the first demo, the quiz, not the first screen.
    headless.press(egui::Key::Num1);
    headless.frame(0.0);
    assert_eq!(headless.viewer().current_id(), "quiz");

    // Clicking the second sidebar entry selects it; the presenter keys must still work after
    // clicking in the panels.
    headless.frame(0.0);
    let placed = headless.lay_out([640, 360]);
    let entry = format!("demo: {}", REGISTRY[1].id);
    let second = placed
        .iter()
        .find(|p| p.what == entry)
        .unwrap_or_else(|| panic!("no {entry} in {placed:?}"));
    headless.click(second.rect.center());
    headless.frame(0.0);
    assert_eq!(
        headless.viewer().current_id(),
        REGISTRY[1].id,
        "the click selects the entry"
    );
    headless.press(egui::Key::ArrowRight);
    headless.frame(0.0);
    assert_eq!(
        headless.viewer().current_id(),
        REGISTRY[2 % REGISTRY.len()].id,
        "keys work after a click"
    );

    let on_show = headless.viewer().current_id();
    let bad = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("bad.bvh");
    std::fs::write(&bad, "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 zero 0\n")
        .expect("writes a temp file");
    let err = headless.open(std::slice::from_ref(&bad)).unwrap_err();
    assert!(
        matches!(
            &err,
            kaiten::headless::HeadlessError::Open(kaiten::shell::OpenError::Mocap(
                kaiten::mocap::MocapError::Parse { line: 4, .. }
            ))
        ),
        "the reader's own typed error, at line 4: {err:?}"
    );
    let err = err.to_string();
    assert!(
        err.contains("bad.bvh:4"),
        "error names the file and line: {err}"
    );
    assert_eq!(
        headless.viewer().current_id(),
        on_show,
        "a failed open keeps the demo on show"
    );
    assert!(
        headless.viewer().error().is_some(),
        "the window shows the error"
    );
    headless.frame(0.0);
}

#[test]
fn a_wide_table_in_one_demo_does_not_widen_the_next_ones_panel() {
    let view_width = |keys: &[egui::Key]| {
        let mut headless = Headless::new(SIZE).expect("a GPU adapter");
        headless.viewer().select("playground").expect("a demo");
        for &key in keys {
            headless.press(key);
            for _ in 0..3 {
                headless.frame(0.0);
            }
        }
        headless.press(egui::Key::ArrowRight);
        for _ in 0..3 {
            headless.frame(0.0);
        }
        assert_eq!(headless.viewer().current_id(), "orientation");
        headless.viewer().view_rect().width()
    };
    // T opens the playground's trade-off table (wider than the default panel).
    let (plain, after_table) = (view_width(&[]), view_width(&[egui::Key::T]));
    assert_eq!(
        plain, after_table,
        "the next demo's 3D view keeps its width"
    );
}

#[test]
fn msaa_is_off_by_default_on_a_software_renderer_and_four_when_asked() {
    use kaiten::render::Msaa;
    let mut auto = Headless::new([320, 180]).expect("a GPU adapter");
    let cpu = auto.gpu().is_cpu();
    assert_eq!(auto.viewer().msaa_samples(), if cpu { 1 } else { 4 });
    let mut four = Headless::with_msaa([320, 180], Msaa::X4).expect("a GPU adapter");
    assert_eq!(
        four.viewer().msaa_samples(),
        4,
        "llvmpipe and GPUs can multisample"
    );
    let mut one = Headless::with_msaa([320, 180], Msaa::X1).expect("a GPU adapter");
    assert_eq!(one.viewer().msaa_samples(), 1);
    // Both draw a frame.
    four.shot("quiz", 0.0).expect("renders");
    one.shot("quiz", 0.0).expect("renders");
}

#[test]
fn a_shot_after_background_work_does_not_depend_on_the_frames_drawn_while_it_ran() {
    // The compression demo fits and encodes in the background; how many frames are drawn
    // meanwhile depends on the machine's speed. Its shot after one working frame must be its
    // shot after every working frame the shot draws itself.
    let viewer = || {
        let mut h = Headless::on_backends(SIZE, wgpu::Backends::GL)
            .expect("a GPU adapter on GL (llvmpipe is enough)");
        h.set_deterministic(true);
        h
    };
    let mut many = viewer();
    let expected = many.shot("compression", 1.0).expect("shot renders");
    let mut one = viewer();
    one.viewer().select("compression").expect("the demo");
    one.frame(0.0);
    let mut waited = 0;
    while one.viewer().busy() {
        // The work goes on (its results taken, the next job started) with no frame drawn.
        one.viewer().step(0.0);
        std::thread::sleep(std::time::Duration::from_millis(20));
        waited += 1;
    }
    assert!(
        waited > 0,
        "the shot's work was done before it could be waited for"
    );
    let actual = one.shot("compression", 1.0).expect("shot renders");
    let out = PathBuf::from(env!("CARGO_TARGET_TMPDIR"));
    let reference = out.join("compression-after-working-frames.png");
    save_png(&reference, SIZE, &expected).expect("writes the reference");
    compare("compression-after-one-working-frame", &actual, &reference)
        .unwrap_or_else(|e| panic!("{e}"));
}
