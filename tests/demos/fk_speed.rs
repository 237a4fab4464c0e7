//! The FK-speed demo and its crowd: the three layouts pose the same crowd (and the same overlaid
//! character), every character plays its own clip frame, and the demo's Run shows the report of
//! the library routine behind `kaiten bench fk`, on the same workload, computed off the UI thread.

use crate::common;

use egui::Key;
use kaiten::anim::crowd::Crowd;
use kaiten::anim::fk::{Layout, NO_PARENT, Workload, world_positions};
use kaiten::anim::fk_bench::{DEFAULT_FRAMES, DEFAULT_SAMPLES, FkBenchReport, bench_layouts};
use kaiten::demos::fk_speed::{FkSpeed, OVERLAY_DASHES};
use kaiten::demos::{Demo, Shared};
use kaiten::mocap::{Motion, bvh, procedural};
use kaiten::render::DrawData;
use std::time::{Duration, Instant};

/// Every character of a crowd of `n` on `motion`, posed at a few frames in each layout, on one
/// thread and on two, lands where `world_positions` of its own clip frame puts it.
fn check_crowd(motion: &Motion, n: usize) {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(2)
        .build()
        .expect("a 2-thread pool");
    let mut crowd = Crowd::new(&motion.skeleton, &motion.clip, n);
    let tol = 1e-5 * motion.skeleton.body_height();
    let frames = motion.clip.frame_count();
    // Every bone of every character once, as (parent, child) points of that character.
    let parents = motion.skeleton.parent_indices();
    let pairs = crowd.bone_pairs();
    let bones = parents.iter().filter(|&&p| p != NO_PARENT).count();
    assert_eq!(pairs.len(), 2 * n * bones);
    for (b, pair) in pairs.chunks_exact(2).enumerate() {
        let (c, j) = (
            pair[1] as usize / crowd.joints(),
            pair[1] as usize % crowd.joints(),
        );
        assert_eq!(c, b / bones, "bone {b} belongs to another character");
        assert_eq!(
            pair[0],
            (c * crowd.joints()) as u32 + parents[j],
            "bone {b}"
        );
    }
    let children: std::collections::HashSet<u32> = pairs.chunks_exact(2).map(|p| p[1]).collect();
    assert_eq!(children.len(), n * bones, "a bone is drawn twice");
    for frame in [0, 7, frames - 1, frames + 3] {
        let expected: Vec<Vec<glam::Vec3>> = (0..n)
            .map(|c| {
                let f = crowd.clip_frame(c, frame);
                world_positions(&motion.skeleton, motion.clip.frame(f))
            })
            .collect();
        for layout in Layout::ALL {
            for threads in [None, Some(&pool)] {
                crowd.pose(frame, layout, threads);
                assert_eq!(crowd.layout(), layout);
                let mut positions = Vec::new();
                crowd.positions(&mut positions);
                assert_eq!(positions.len(), n * crowd.joints());
                for (c, points) in expected.iter().enumerate() {
                    for (j, want) in points.iter().take(crowd.joints()).enumerate() {
                        let got = positions[c * crowd.joints() + j];
                        assert!(
                            got.distance(*want) <= tol,
                            "{} frame {frame} character {c} joint {j}: {got} vs {want}",
                            layout.name()
                        );
                    }
                }
            }
        }
    }
}

#[test]
fn crowd_layouts_pose_every_character_at_its_own_frame() {
    // 21: five full SoA blocks and a partial one.
    check_crowd(&procedural::dance(), 21);
    // More than one rayon task (64 characters each), ending in a partial SoA block.
    check_crowd(&procedural::jump(), 133);
}

#[test]
fn crowd_layouts_agree_on_a_cmu_file() {
    let Some(dir) = common::data::mocap_dir() else {
        return;
    };
    let motion = bvh::load(&dir.join("cmu_01_01_jumps.bvh")).expect("the CMU jumps file loads");
    check_crowd(&motion, 19);
}

#[test]
fn crowd_phases_spread_over_the_clip() {
    let dance = procedural::dance();
    let crowd = Crowd::new(&dance.skeleton, &dance.clip, 200);
    let mut frames: Vec<usize> = (0..200).map(|c| crowd.clip_frame(c, 0)).collect();
    assert!(frames.iter().all(|&f| f < crowd.clip_frames()));
    frames.sort_unstable();
    frames.dedup();
    assert!(
        frames.len() >= 190,
        "only {} distinct phases among 200 characters",
        frames.len()
    );
    // Neighbours are far apart in phase (no two adjacent characters nearly in step).
    let n = crowd.clip_frames();
    for c in 0..199 {
        let d = crowd.clip_frame(c, 0).abs_diff(crowd.clip_frame(c + 1, 0));
        assert!(d.min(n - d) > n / 10, "characters {c}, {} in step", c + 1);
    }
}

/// Steps the demo until its benchmark reports (the UI thread only polls).
fn wait_for_report(demo: &mut FkSpeed) -> FkBenchReport {
    let start = Instant::now();
    while demo.benchmarking() {
        assert!(
            start.elapsed() < Duration::from_secs(120),
            "benchmark did not finish"
        );
        std::thread::sleep(Duration::from_millis(5));
        demo.update(1.0 / 60.0);
    }
    demo.report().expect("a report after the run").clone()
}

/// The parts of two reports that do not depend on timing.
fn assert_same_structure(a: &FkBenchReport, b: &FkBenchReport) {
    assert_eq!(
        (a.joints, a.frames, a.samples, a.profile),
        (b.joints, b.frames, b.samples, b.profile)
    );
    assert_eq!(a.cpu, b.cpu);
    let shape = |r: &FkBenchReport| -> Vec<(&str, usize, usize)> {
        r.layouts
            .iter()
            .map(|l| (l.layout, l.floats_per_joint, l.bytes_per_pose))
            .collect()
    };
    assert_eq!(shape(a), shape(b));
}

#[test]
fn run_key_benchmarks_off_the_ui_thread_with_the_library_routine() {
    let mut demo = FkSpeed::new();
    demo.update(1.0 / 60.0);
    assert!(demo.key(Key::R), "R is the demo's Run key");
    // Only the background thread computes; the demo takes the result at a later update.
    assert!(demo.benchmarking() && demo.report().is_none());
    let report = wait_for_report(&mut demo);

    let dance = procedural::dance();
    let work = Workload::new(&dance.skeleton, &dance.clip, 0, DEFAULT_FRAMES);
    let library = bench_layouts(&work, DEFAULT_SAMPLES);
    assert_same_structure(&report, &library);
    let names: Vec<&str> = report.layouts.iter().map(|l| l.layout).collect();
    assert_eq!(names, ["Mat4", "Vec3+Quat", "SoA"]);
    let bytes: Vec<usize> = report.layouts.iter().map(|l| l.bytes_per_pose).collect();
    // 16 floats vs 7: the 7-float layouts take 28 bytes a joint plus at most one float of
    // padding.
    assert_eq!(bytes[0], 31 * 16 * 4);
    assert!(
        bytes[1..].iter().all(|b| (31 * 28..=31 * 32).contains(b)),
        "{bytes:?}"
    );

    let readouts = demo.readouts();
    for l in &report.layouts {
        assert!(l.q1_us <= l.median_us && l.median_us <= l.q3_us, "{l:?}");
        assert!(l.median_us > 0.0 && l.median_us.is_finite(), "{l:?}");
        let id = format!("{}-us", kaiten::readout::slug(l.layout));
        let shown = kaiten::readout::number(&readouts, &id).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(shown, l.median_us, "the readout is the report's median");
    }
}

#[test]
fn a_loaded_file_is_benchmarked_like_kaiten_bench_fk_on_it() {
    let Some(dir) = common::data::mocap_dir() else {
        return;
    };
    let path = dir.join("cmu_01_01_jumps.bvh");
    let motion = bvh::load(&path).expect("the CMU jumps file loads");
    let mut demo = FkSpeed::new();
    assert!(demo.open_motion(&motion, "cmu_01_01_jumps.bvh"));
    demo.start_benchmark();
    let report = wait_for_report(&mut demo);

    let out = std::process::Command::new(env!("CARGO_BIN_EXE_kaiten"))
        .args(["bench", "fk", "--json"])
        .arg(&path)
        .output()
        .expect("kaiten runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let cli: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
    assert_eq!(cli["joints"], report.joints);
    assert_eq!(cli["frames"], report.frames);
    assert_eq!(cli["samples"], report.samples);
    assert_eq!(cli["profile"], report.profile);
    for (i, l) in report.layouts.iter().enumerate() {
        assert_eq!(cli["layouts"][i]["layout"], l.layout);
        assert_eq!(cli["layouts"][i]["bytes_per_pose"], l.bytes_per_pose);
        assert_eq!(cli["layouts"][i]["floats_per_joint"], l.floats_per_joint);
    }
}

#[test]
fn overlay_draws_three_identical_skeletons_one_colour_each() {
    let mut demo = FkSpeed::new();
    let shared = Shared::default();
    for _ in 0..90 {
        demo.update(1.0 / 60.0);
    }
    let gap = demo.number("layouts-max-gap").expect("gap readout");
    assert!(
        (0.0..1.0).contains(&gap),
        "layouts differ by {gap} ppm of height"
    );
    let mut draw = DrawData::default();
    demo.scene(&mut draw, &shared);
    let dance = procedural::dance();
    let bones = dance.skeleton.joint_count() - 1 + dance.skeleton.end_sites.len();
    assert_eq!(draw.lines.len(), OVERLAY_DASHES * bones);
    let mut colours: Vec<[u32; 4]> = draw.lines[..3]
        .iter()
        .map(|l| l.color.map(f32::to_bits))
        .collect();
    colours.dedup();
    assert_eq!(colours.len(), 3, "one colour per layout");
    let tol = 1e-5 * dance.skeleton.body_height();
    for bone in draw.lines.chunks_exact(OVERLAY_DASHES) {
        for (k, pair) in bone.windows(2).enumerate() {
            // Dash k comes from layout k mod 3: where one ends the next layout's dash starts.
            assert_eq!(pair[0].color, draw.lines[k % 3].color);
            assert!(pair[0].b.distance(pair[1].a) <= tol, "{pair:?}");
        }
    }
}

#[test]
fn crowd_mode_poses_and_draws_every_character_each_frame() {
    let mut demo = FkSpeed::new();
    let shared = Shared::default();
    demo.set_crowd(true, 150, Layout::Soa);
    demo.set_threads(Some(2));
    for _ in 0..5 {
        demo.update(1.0 / 60.0);
    }
    assert_eq!(demo.history().count(), 5, "one FK timing per frame");
    assert!(
        demo.history()
            .all(|t| t.pose.fk_secs > 0.0 && t.pose.gather_secs > 0.0 && t.draw_prep_secs > 0.0)
    );
    let crowd = demo.crowd().expect("crowd on");
    assert_eq!((crowd.characters(), crowd.layout()), (150, Layout::Soa));
    let readouts = demo.readouts();
    let value = |id: &str| kaiten::readout::number(&readouts, id).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(value("threads"), 2.0);
    assert!(value("crowd-fk") > 0.0);

    let mut draw = DrawData::default();
    demo.scene(&mut draw, &shared);
    assert!(draw.lines.is_empty(), "the crowd is one line batch");
    let batch = draw.line_batch.as_ref().expect("the crowd's line batch");
    assert_eq!(batch.points.len(), 150 * 31, "31 joints per character");
    assert_eq!(batch.pairs.len(), 2 * 150 * 30, "30 bones per character");
    assert!(
        batch
            .pairs
            .iter()
            .all(|&i| (i as usize) < batch.points.len())
    );
    // Characters stand apart on a grid: their roots are not all in one place.
    let (lo, hi) = batch
        .points
        .iter()
        .step_by(31)
        .fold((f32::MAX, f32::MIN), |(lo, hi), p| {
            (lo.min(p.x), hi.max(p.x))
        });
    assert!(hi - lo > 5.0 * procedural::dance().skeleton.body_height());
    // The pairs are uploaded once per crowd size: the next frame shares them.
    demo.update(1.0 / 60.0);
    let mut next = DrawData::default();
    demo.scene(&mut next, &shared);
    let shared_pairs = next.line_batch.as_ref().map(|b| b.pairs.clone());
    assert!(shared_pairs.is_some_and(|p| std::sync::Arc::ptr_eq(&p, &batch.pairs)));
    // ] steps the crowd up to the next size.
    assert!(demo.key(Key::CloseBracket));
    assert_eq!(demo.crowd().map(|c| c.characters()), Some(150));
    demo.update(1.0 / 60.0);
    assert_eq!(demo.crowd().map(|c| c.characters()), Some(1_000));
    assert!(demo.key(Key::OpenBracket));
    demo.update(1.0 / 60.0);
    assert_eq!(demo.crowd().map(|c| c.characters()), Some(100));

    // L cycles the layout; the next frame poses in it.
    assert!(demo.key(Key::L));
    demo.update(1.0 / 60.0);
    assert_eq!(demo.crowd().map(|c| c.layout()), Some(Layout::Mat4));
    // C turns the crowd off: the overlay is back.
    assert!(demo.key(Key::C));
    demo.update(1.0 / 60.0);
    assert!(demo.crowd().is_none());
}

#[test]
fn overlay_stays_in_place_on_a_clip_that_travels() {
    let walk = procedural::walk(1.5, 0.0);
    let height = walk.skeleton.body_height();
    let mut demo = FkSpeed::new();
    let shared = Shared::default();
    assert!(demo.open_motion(&walk, "walk"));
    // To 90 % of the clip (the timeline loops): two gait cycles, over 1.7 body heights walked.
    let steps = (0.9 * walk.clip.duration_secs() * 60.0) as usize;
    for _ in 0..steps {
        demo.update(1.0 / 60.0);
    }
    let mut draw = DrawData::default();
    demo.scene(&mut draw, &shared);
    let (centre, _) = draw.bounds().expect("a skeleton");
    // Drawn in place, it stays over the origin.
    assert!(
        centre.x.hypot(centre.z) < 0.5 * height,
        "centre {centre} with body height {height}"
    );
}

/// Pixels of the 3D view's middle whose colour is the SoA green (the crowd's colour), in an
/// RGBA8 shot of `size`.
fn green_pixels(rgba: &[u8], size: [u32; 2]) -> usize {
    let [w, h] = size;
    rgba.chunks_exact(4)
        .enumerate()
        .filter(|(i, px)| {
            let (x, y) = (*i as u32 % w, *i as u32 / w);
            let middle = (w * 3 / 10..w * 6 / 10).contains(&x) && (h / 10..h / 2).contains(&y);
            let (r, g, b) = (i32::from(px[0]), i32::from(px[1]), i32::from(px[2]));
            middle && g > 80 && g > r + 40 && g > b + 40
        })
        .count()
}

#[test]
fn crowd_line_batch_reaches_the_screen() {
    let size = [960, 540];
    let mut headless = kaiten::headless::Headless::new(size).expect("a GPU adapter");
    headless
        .viewer()
        .select("fk-speed")
        .expect("the fk-speed demo");
    // L: from SoA to Mat4 (orange): no green in the view.
    for key in [Key::C, Key::L] {
        headless.press(key);
    }
    let orange = headless.shot("fk-speed", 0.5).expect("a shot");
    assert_eq!(
        green_pixels(&orange, size),
        0,
        "no green lines in a Mat4 crowd"
    );
    // L twice more: Vec3+Quat, then SoA (green), 1,000 characters filling the view.
    for key in [Key::L, Key::L] {
        headless.press(key);
    }
    let green = headless.shot("fk-speed", 0.0).expect("a shot");
    let n = green_pixels(&green, size);
    // 22,525 on llvmpipe (GL and Vulkan) at this size.
    assert!(n > 10_000, "{n} green pixels from 1,000 characters");
}
