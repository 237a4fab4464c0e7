//! `kaiten claims`: every verdict is what its own stated thresholds give for its figures (on the
//! built-in motions and every CMU file), the claims the talk gets right hold on all of them, a
//! clip rewritten in another channel order gives the same figures and verdicts, each figure a
//! demo also shows equals that demo's readout, and the CLI prints the library's rows and fails
//! on bad input like the other commands.

use crate::common;

use crate::common::cli::{assert_fails, assert_json_close, kaiten, text};

/// [`assert_json_close`] through arrays too (rows, figures, sweep points).
fn json_close(got: &serde_json::Value, want: &serde_json::Value, at: &str) {
    use serde_json::Value;
    match (got, want) {
        (Value::Array(a), Value::Array(b)) => {
            assert_eq!(a.len(), b.len(), "{at}");
            for (i, (x, y)) in a.iter().zip(b).enumerate() {
                json_close(x, y, &format!("{at}[{i}]"));
            }
        }
        (Value::Object(a), Value::Object(b)) => {
            assert_eq!(a.len(), b.len(), "{at}");
            for (k, v) in b {
                json_close(&a[k], v, &format!("{at}.{k}"));
            }
        }
        _ => assert_json_close(got, want, at),
    }
}
use kaiten::claims::{self, ClaimRow, FigureKind, Options, Verdict};
use kaiten::demos::Demo;
use kaiten::mocap::{self, Motion, bvh, procedural};
use std::path::Path;
use std::time::{Duration, Instant};

/// Deterministic options (no timing) in CMU units.
const OPTIONS: Options = Options {
    cm_per_unit: kaiten::anim::measure::CM_PER_CMU_UNIT,
    timings: false,
};

fn row<'a>(rows: &'a [ClaimRow], id: &str) -> &'a ClaimRow {
    rows.iter()
        .find(|r| r.id == id)
        .unwrap_or_else(|| panic!("no claim {id}"))
}

/// Every CMU motion of the data folder (BVH files and the ASF/AMC pairs), with its name.
fn cmu_motions() -> Vec<(String, Motion)> {
    let Some(dir) = common::data::mocap_dir() else {
        return Vec::new();
    };
    let mut out = Vec::new();
    for f in common::data::BVH_FILES.iter().map(|f| f.file) {
        out.push((f.to_string(), mocap::load(&dir.join(f), None).expect(f)));
    }
    for (amc, asf) in [
        ("cmu_01_01.amc", "cmu_01.asf"),
        ("cmu_11_01.amc", "cmu_11.asf"),
    ] {
        let m = mocap::load(&dir.join(amc), Some(&dir.join(asf))).expect(amc);
        out.push((amc.to_string(), m));
    }
    out
}

/// The verdict each row's rule gives for its figures against the thresholds it states: a
/// restatement of every rule from the output alone, so a verdict that disagrees with its own
/// figures or with the thresholds it prints fails here.
fn verdict_from_figures(r: &ClaimRow) -> Verdict {
    let f = |id: &str| r.figure(id).unwrap_or_else(|e| panic!("{e}"));
    let t = |i: usize| r.threshold(i);
    let holds = |ok: bool| {
        if ok {
            Verdict::Holds
        } else {
            Verdict::DoesNotHold
        }
    };
    match r.id {
        "composition-order" => holds(
            f("matrix-order-gap") > t(0)
                && f("quat-order-gap") > t(0)
                && f("sum-order-gap") <= t(1),
        ),
        "expmap-addition-error" => match (f("error-at-0") <= t(0), f("grows-up-to") >= t(1)) {
            (true, true) => Verdict::Holds,
            (true, false) => Verdict::Conditional,
            (false, _) => Verdict::DoesNotHold,
        },
        "slerp-constant-speed" => holds(
            f("slerp-speed-spread") <= t(0)
                && ["nlerp", "linear-euler", "linear-expmap"]
                    .iter()
                    .all(|m| f(&format!("{m}-speed-spread")) > t(0)),
        ),
        "euler-leaves-arc" => match (
            f("linear-euler-off-path") > t(0),
            f("clip-linear-euler-off-path") > t(0),
        ) {
            (true, true) => Verdict::Holds,
            (true, false) => Verdict::Conditional,
            (false, _) => Verdict::DoesNotHold,
        },
        "blend-vs-matrix-sum" | "blend-vs-quaternion-sum" | "blend-vs-expmap-sum" => {
            let tie = t(0);
            let better = |talk: f64, rough: f64| talk < rough - tie;
            let worse = |talk: f64, rough: f64| rough < talk - tie;
            let presets = [
                (f("talk-central"), f("rough-central")),
                (f("talk-spread"), f("rough-spread")),
                (f("talk-moderate"), f("rough-moderate")),
            ];
            let talk_somewhere =
                presets.iter().any(|p| better(p.0, p.1)) || f("talk-closer-joints") > 0.0;
            let rough_somewhere =
                presets.iter().any(|p| worse(p.0, p.1)) || f("rough-closer-joints") > 0.0;
            match (talk_somewhere, rough_somewhere) {
                (true, false) => Verdict::Holds,
                (true, true) => Verdict::Conditional,
                // Never better: does not hold (the close preset is not among the figures, so a
                // row that is better only there would fail this test).
                (false, _) => Verdict::DoesNotHold,
            }
        }
        "gimbal-lock" => holds(
            f("euler-axes-apart-at-lock") <= t(0) && f("expmap-smallest-singular-value") >= t(1),
        ),
        "fk-pose-bytes" => holds(f("vec-quat-bytes") < t(0) * f("mat4-bytes")),
        "fk-speed" => Verdict::Conditional, // untimed here
        "ik-gimbal-trap" => holds(f("euler-residual") > t(0) && f("expmap-residual") <= t(0)),
        "blend-raw-euler" => holds(f("naive-euler-max") > t(0) && f("quat-expmap-max") < t(1)),
        "smoothing-wraps" => {
            if f("euler-rms") / f("expmap-rms") >= t(0) {
                Verdict::Holds
            } else {
                Verdict::Conditional
            }
        }
        // Against raw Euler (the slide's), with unwrapped Euler as the condition.
        "pca-expmap-vs-euler" => match (
            f("euler-wins") + f("unwrapped-euler-wins") == 0.0,
            f("expmap-wins") > 0.0,
        ) {
            (true, true) => Verdict::Holds,
            (false, true) => Verdict::Conditional,
            (_, false) => Verdict::DoesNotHold,
        },
        "codec-expmap-vs-euler" => {
            // The lead restated from the four byte counts.
            let expmap = f("expmap-bytes");
            let next = ["quat-bytes", "euler-bytes", "euler-raw-bytes"]
                .map(f)
                .into_iter()
                .fold(f64::INFINITY, f64::min);
            let lead = 100.0 * (next - expmap) / next;
            assert!(
                (lead - f("expmap-lead")).abs() <= 1e-9,
                "lead {lead} vs {}",
                f("expmap-lead")
            );
            if lead >= t(0) {
                Verdict::Holds
            } else if lead <= -t(0) {
                Verdict::DoesNotHold
            } else {
                Verdict::Conditional
            }
        }
        "skinning-volume" => holds(
            100.0 - f("lbs-volume-at-180") > t(0)
                && f("dqs-largest-change") <= t(1)
                && f("qexp-largest-change") <= t(1),
        ),
        "rigid-body-momentum" => {
            let kept = |x: f64| x <= t(0);
            match (
                kept(f("lie-splitting-l-turn")) && f("euler-angle-rates-l-turn") > t(1),
                kept(f("explicit-euler-l-turn")),
            ) {
                (true, true) => Verdict::Holds,
                (true, false) => Verdict::Conditional,
                (false, _) => Verdict::DoesNotHold,
            }
        }
        other => panic!("a new claim {other}: state its rule here"),
    }
}

/// The claims that hold on every clip kaiten has: if one of their figures crossed its
/// threshold, the verdict (checked against the figures above) would change and this fails.
const HOLD_EVERYWHERE: [&str; 10] = [
    "composition-order",
    "expmap-addition-error",
    "slerp-constant-speed",
    "euler-leaves-arc",
    "gimbal-lock",
    "fk-pose-bytes",
    "ik-gimbal-trap",
    "blend-raw-euler",
    "blend-vs-expmap-sum",
    "skinning-volume",
];

fn check_rows(name: &str, rows: &[ClaimRow]) {
    let ids: Vec<&str> = rows.iter().map(|r| r.id).collect();
    let mut unique = ids.clone();
    unique.sort_unstable();
    unique.dedup();
    assert_eq!(unique.len(), ids.len(), "{name}: ids unique");
    for r in rows {
        assert_eq!(
            r.verdict,
            verdict_from_figures(r),
            "{name}: {} ({})",
            r.id,
            r.why
        );
        assert!(
            !r.why.get().contains('{'),
            "{name}: {} why left a placeholder: {}",
            r.id,
            r.why
        );
        assert!(
            !r.input.contains('{'),
            "{name}: {} input: {}",
            r.id,
            r.input
        );
        for fig in &r.figures {
            assert!(fig.value.is_finite(), "{name}: {}.{}", r.id, fig.id);
        }
    }
    for id in HOLD_EVERYWHERE {
        // The expmap-about-identity form ties the talk's wherever key 1 is the identity; on
        // clips whose first frame is far from it a few joints can favour it (the 131 walk, the
        // salsa, the kick), so it only holds on the built-in motions and is checked there.
        if id == "blend-vs-expmap-sum" && !name.starts_with("built-in") {
            continue;
        }
        assert_eq!(
            row(rows, id).verdict,
            Verdict::Holds,
            "{name}: {id}: {}",
            row(rows, id).why
        );
    }
}

#[test]
fn verdicts_follow_their_figures_on_the_built_in_motions() {
    for (name, motion) in [
        ("built-in dance", procedural::dance()),
        ("built-in walk", procedural::walk(1.4, 20.0)),
        ("built-in jump", procedural::jump()),
    ] {
        check_rows(name, &claims::check(&motion, &OPTIONS));
    }
}

#[test]
fn verdicts_follow_their_figures_on_every_cmu_file() {
    for (name, motion) in cmu_motions() {
        let rows = claims::check(&motion, &OPTIONS);
        check_rows(&name, &rows);
        // Every clip has a blend the talk's form gets closer than the normalised quaternion
        // sum, and one it does not (the widely spread preset): conditional, not a rule.
        assert_eq!(
            row(&rows, "blend-vs-quaternion-sum").verdict,
            Verdict::Conditional,
            "{name}"
        );
    }
}

#[test]
fn the_jumps_have_k_where_euler_pca_beats_expmap() {
    // On the CMU jumps raw Euler loses less than expmap at k = 8 and unwrapped Euler at k = 4
    // and 8, so the PCA claim needs a condition there.
    let Some(dir) = common::data::mocap_dir() else {
        return;
    };
    let motion = mocap::load(&dir.join("cmu_01_01_jumps.bvh"), None).expect("jumps");
    let rows = claims::check(&motion, &OPTIONS);
    let pca = row(&rows, "pca-expmap-vs-euler");
    assert_eq!(pca.verdict, Verdict::Conditional, "{}", pca.why);
    let sweep = pca.sweep.as_ref().expect("PCA sweep");
    let at = |name: &str, k: f64| {
        sweep
            .series
            .iter()
            .find(|s| s.name.en == name)
            .unwrap_or_else(|| panic!("series {name}"))
            .points
            .iter()
            .find(|p| p[0] == k)
            .map(|p| p[1])
            .expect("k in sweep")
    };
    for (euler, ks) in [
        ("raw Euler", &[8.0][..]),
        ("unwrapped Euler", &[4.0, 8.0][..]),
    ] {
        for &k in ks {
            assert!(
                at(euler, k) < at("expmap", k),
                "k = {k}: {euler} {} vs expmap {}",
                at(euler, k),
                at("expmap", k)
            );
        }
    }
}

/// The jumps the PCA row counts in the raw Euler curves are the file's own: steps of more than
/// 180° between frames in a joint's rotation channels, counted here from the BVH text itself
/// (on files whose middle angles stay within ±90°, where kaiten's per-frame angles are the
/// file's).
#[test]
fn the_raw_euler_jumps_are_the_files_own() {
    let Some(dir) = common::data::mocap_dir() else {
        return;
    };
    for file in ["cmu_05_06_dance.bvh", "cmu_131_01_walk_3dsmax.bvh"] {
        let path = dir.join(file);
        let motion = mocap::load(&path, None).expect("loads");
        let rows = claims::check(&motion, &OPTIONS);
        let counted = row(&rows, "pca-expmap-vs-euler")
            .figure("euler-jumps")
            .expect("euler-jumps");
        let text = std::fs::read_to_string(&path).expect("reads");
        assert_eq!(counted, file_jumps(&text) as f64, "{file}");
        assert!(counted > 0.0, "{file}: the test needs a clip that jumps");
    }
}

/// Steps of more than 180° between consecutive frames in some rotation channel of a joint, per
/// joint and frame, read from a BVH's text.
fn file_jumps(text: &str) -> usize {
    let (header, motion) = text.split_once("MOTION").expect("MOTION");
    let mut rotation_channels: Vec<Vec<usize>> = Vec::new();
    let mut next = 0;
    for line in header.lines() {
        let words: Vec<&str> = line.split_whitespace().collect();
        if words.first() == Some(&"CHANNELS") {
            let rotations: Vec<usize> = words[2..]
                .iter()
                .enumerate()
                .filter(|(_, c)| c.ends_with("rotation"))
                .map(|(i, _)| next + i)
                .collect();
            next += words.len() - 2;
            rotation_channels.push(rotations);
        }
    }
    let frames: Vec<Vec<f64>> = motion
        .lines()
        .skip_while(|l| !l.trim_start().starts_with("Frame Time"))
        .skip(1)
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            l.split_whitespace()
                .map(|v| v.parse().expect("number"))
                .collect()
        })
        .collect();
    rotation_channels
        .iter()
        .map(|channels| {
            frames
                .windows(2)
                .filter(|w| channels.iter().any(|&c| (w[1][c] - w[0][c]).abs() > 180.0))
                .count()
        })
        .sum()
}

/// `a` and `b` agree to `relative`, or within `floor` (round-off on figures that are 0).
fn close_to(a: f64, b: f64, relative: f64, floor: f64) -> bool {
    (a - b).abs() <= relative * a.abs().max(b.abs()) + floor
}

/// How far the codec row's figures may move when the clip is rewritten in another channel
/// order (relative): a search's result moves with its input (measured on the walk: 13 bytes of
/// 77,954, 1.7e-4; on cmu_01_01 in XYZ 19 bytes of 236,767, 8e-5).
const CODEC_REWRITE_RELATIVE: f64 = 1e-3;

/// The motion written by kaiten's BVH writer in `order` and read back.
fn rewritten(motion: &Motion, order: &str) -> Motion {
    let text = bvh::write(motion, order.parse().expect("order")).expect("writes");
    bvh::parse(text.as_bytes(), Path::new("rewritten.bvh")).expect("reads back")
}

#[test]
fn another_channel_order_gives_the_same_figures_and_verdicts() {
    let mut cases = vec![("built-in dance".to_string(), procedural::dance(), "XYZ")];
    if let Some(dir) = common::data::mocap_dir() {
        for (file, order) in [
            ("cmu_01_01_jumps.bvh", "XYZ"),
            ("cmu_131_01_walk_3dsmax.bvh", "YXZ"),
        ] {
            cases.push((
                file.into(),
                mocap::load(&dir.join(file), None).expect(file),
                order,
            ));
        }
    }
    for (name, motion, order) in cases {
        let a = claims::check(&motion, &OPTIONS);
        let b = claims::check(&rewritten(&motion, order), &OPTIONS);
        for (ra, rb) in a.iter().zip(&b) {
            assert_eq!(ra.id, rb.id);
            let order_dependent = ra
                .figures
                .iter()
                .any(|f| f.kind == FigureKind::ChannelOrder);
            if order_dependent {
                // Euler coordinates are the file's own: its verdict may change, and does for
                // the IK trap (built for the CMU files' ZYX; in XYZ the same preset is no trap).
                if ra.verdict != rb.verdict {
                    eprintln!(
                        "{name} in {order}: {} changes: {} / {}",
                        ra.id, ra.why, rb.why
                    );
                }
            } else {
                assert_eq!(
                    ra.verdict, rb.verdict,
                    "{name} in {order}: {}: {} / {}",
                    ra.id, ra.why, rb.why
                );
            }
            for (fa, fb) in ra.figures.iter().zip(&rb.figures) {
                if fa.kind == FigureKind::ChannelOrder {
                    continue;
                }
                // Angles are written with 6 decimals of a degree: 1e-6° is the resolution.
                // The codec's figures are a search's result: a rotation moved by 1e-8 rad can
                // move one segment's bit rate, a few bytes of the stream and the error there.
                // The codec's max errors are where its search lands against the error budget,
                // and move with f32's rounding of the channel values the rewrite changes
                // (measured: expmap's by 3.5e-3 on the walk in YXZ, the quaternion codec's
                // from 0.0127 to 0.0182 on cmu_01_01 in XYZ): its byte counts are compared.
                if ra.id == "codec-expmap-vs-euler" && fa.id.ends_with("-max") {
                    continue;
                }
                let (relative, floor) = if ra.id == "codec-expmap-vs-euler" {
                    (CODEC_REWRITE_RELATIVE, 0.0)
                } else {
                    (1e-6, 1e-6)
                };
                assert!(
                    close_to(fa.value, fb.value, relative, floor),
                    "{name} in {order}: {}.{}: {} vs {}",
                    ra.id,
                    fa.id,
                    fa.value,
                    fb.value
                );
            }
        }
    }
}

/// Steps `demo` by 0 s until its background work is done.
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

/// Figure `figure` of claim `claim` equals readout `readout` of `demo` (to 1e-12 relative).
fn same(rows: &[ClaimRow], claim: &str, figure: &str, demo: &dyn Demo, readout: &str) {
    let a = row(rows, claim).figure(figure).expect("figure");
    let b = demo.number(readout).expect("readout");
    assert!(
        (a - b).abs() <= 1e-12 * a.abs().max(b.abs()),
        "{claim}.{figure} = {a} but the demo's {readout} = {b}"
    );
}

#[test]
fn figures_equal_the_demo_readouts() {
    use kaiten::demos::{
        averaging, blend_space, composition, compression, ik, interpolation, playground,
        rigid_body, skinning, smoothing,
    };
    let rows = claims::check(&procedural::dance(), &OPTIONS);

    let c = composition::Composition::new();
    same(
        &rows,
        "composition-order",
        "quat-order-gap",
        &c,
        "product-order-gap",
    );
    same(
        &rows,
        "composition-order",
        "sum-order-gap",
        &c,
        "sum-order-gap",
    );
    same(
        &rows,
        "expmap-addition-error",
        "error-at-75",
        &c,
        "sum-error-vs-q0q1",
    );

    let i = interpolation::Interpolation::new();
    for m in ["linear-euler", "linear-expmap", "nlerp"] {
        same(
            &rows,
            "euler-leaves-arc",
            &format!("{m}-off-path"),
            &i,
            &format!("{m}-off-path"),
        );
    }
    for (m, id) in [
        (interpolation::Method::Slerp, "slerp"),
        (interpolation::Method::Nlerp, "nlerp"),
        (interpolation::Method::Euler, "linear-euler"),
        (interpolation::Method::Expmap, "linear-expmap"),
    ] {
        let speeds: Vec<f64> = i.speeds_deg(m).iter().map(|p| p[1]).collect();
        let (max, min) = (
            speeds.iter().copied().fold(f64::MIN, f64::max),
            speeds.iter().copied().fold(f64::MAX, f64::min),
        );
        let spread = 100.0 * (max - min) / (speeds.iter().sum::<f64>() / speeds.len() as f64);
        let figure = row(&rows, "slerp-constant-speed")
            .figure(&format!("{id}-speed-spread"))
            .expect("figure");
        // Relative to 1 %: slerp's spread is round-off (3e-12 %), computed in radians there and
        // in degrees here.
        assert!(
            (spread - figure).abs() <= 1e-9 * spread.abs().max(1.0),
            "{id}: {spread} vs {figure}"
        );
    }

    let mut a = averaging::Averaging::new();
    for (preset, which) in [(1, "spread"), (2, "moderate"), (0, "central")] {
        a.load(preset);
        same(
            &rows,
            "blend-vs-quaternion-sum",
            &format!("talk-{which}"),
            &a,
            "log-space-off-karcher",
        );
        same(
            &rows,
            "blend-vs-quaternion-sum",
            &format!("rough-{which}"),
            &a,
            "weighted-sum-off-karcher",
        );
        same(
            &rows,
            "blend-vs-matrix-sum",
            &format!("rough-{which}"),
            &a,
            "markley-off-karcher",
        );
    }

    let mut p = playground::Playground::new();
    assert!(p.key(egui::Key::G));
    let gimbal = row(&rows, "gimbal-lock");
    assert!(p.number("outer-axes-apart").expect("readout") <= gimbal.threshold(0));

    let mut ik = ik::IkDemo::new();
    assert!(ik.key(egui::Key::T));
    same(
        &rows,
        "ik-gimbal-trap",
        "euler-residual",
        &ik,
        "euler-residual",
    );
    same(
        &rows,
        "ik-gimbal-trap",
        "expmap-residual",
        &ik,
        "expmap-residual",
    );
    same(
        &rows,
        "ik-gimbal-trap",
        "expmap-iterations",
        &ik,
        "expmap-iterations",
    );

    let mut b = blend_space::BlendSpaceDemo::new();
    assert!(b.key(egui::Key::T));
    let points = b.space().layout().points().to_vec();
    b.set_point(points[0].lerp(points[1], 0.5));
    // The claim blends the pair with equal weights, halfway between them as the demo weighs it.
    assert!(
        b.weights().iter().all(|w| (w - 0.5).abs() < 1e-12),
        "{:?}",
        b.weights()
    );
    same(
        &rows,
        "blend-raw-euler",
        "naive-euler-max",
        &b,
        "delta-naive-euler-cycle-max",
    );
    same(
        &rows,
        "blend-raw-euler",
        "quat-expmap-max",
        &b,
        "delta-quat-expmap-cycle-max",
    );

    let mut s = smoothing::SmoothingDemo::new();
    settle(&mut s);
    for id in ["euler-max", "euler-rms", "expmap-max", "expmap-rms"] {
        same(&rows, "smoothing-wraps", id, &s, id);
    }

    let mut k = compression::CompressionDemo::new();
    settle(&mut k);
    same(
        &rows,
        "pca-expmap-vs-euler",
        "euler-vertex-p99",
        &k,
        "euler-vertex-p99",
    );
    same(
        &rows,
        "pca-expmap-vs-euler",
        "unwrapped-euler-vertex-p99",
        &k,
        "euler-unwrapped-vertex-p99",
    );
    same(
        &rows,
        "pca-expmap-vs-euler",
        "expmap-vertex-p99",
        &k,
        "expmap-vertex-p99",
    );
    for space in ["expmap", "quat", "euler", "euler-raw"] {
        same(
            &rows,
            "codec-expmap-vs-euler",
            &format!("{space}-bytes"),
            &k,
            &format!("codec-{space}-bytes"),
        );
        same(
            &rows,
            "codec-expmap-vs-euler",
            &format!("{space}-max"),
            &k,
            &format!("codec-{space}-max"),
        );
    }

    let mut r = rigid_body::RigidBodyDemo::new();
    assert!(
        r.key(egui::Key::T) && r.key(egui::Key::P),
        "T-handle, gimbal-lock spin"
    );
    let dt = kaiten::physics::rigid_body::DT_SECS;
    while r.number("time").expect("time") < 10.0 - dt / 2.0 {
        r.update(dt as f32);
    }
    assert!((r.number("time").expect("time") - 10.0).abs() < 1e-9);
    for id in [
        "lie-splitting-orientation-error",
        "euler-angle-rates-orientation-error",
    ] {
        same(&rows, "rigid-body-momentum", id, &r, id);
    }

    // The candy wrapper (C) and the bent elbow (B) are the claim's two poses of the twist rig.
    let mut k = skinning::Skinning::new();
    assert!(k.key(egui::Key::C));
    settle(&mut k);
    same(
        &rows,
        "skinning-volume",
        "lbs-volume-at-180",
        &k,
        "lbs-volume",
    );
    same(
        &rows,
        "skinning-volume",
        "lbs-section-at-180",
        &k,
        "lbs-min-section",
    );
    assert!(k.key(egui::Key::B));
    settle(&mut k);
    same(
        &rows,
        "skinning-volume",
        "lbs-volume-bent-90",
        &k,
        "lbs-volume",
    );
}

#[test]
fn the_cli_prints_the_library_rows() {
    let out = kaiten("claims", &["--builtin", "walk", "--json", "--no-timing"]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let got: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
    let rows = claims::check(&procedural::walk(1.4, 20.0), &OPTIONS);
    let want: Vec<serde_json::Value> = rows.iter().map(ClaimRow::to_json).collect();
    json_close(&got["claims"], &serde_json::Value::Array(want), "claims");
    for c in got["claims"].as_array().expect("claims") {
        assert!(
            ["holds", "conditional", "does-not-hold"]
                .contains(&c["verdict"].as_str().expect("verdict"))
        );
        for f in c["figures"].as_array().expect("figures") {
            assert!(f["name"].is_string() && f["value"].is_number() && f["unit"].is_string());
        }
    }
    // The table names every claim and its verdict.
    let table = text(&kaiten("claims", &["--builtin", "walk", "--no-timing"]).stdout);
    for r in &rows {
        assert!(
            table.contains(&format!("{}  [{}]", r.id, r.verdict.id())),
            "{table}"
        );
    }
}

#[test]
fn the_timed_row_marks_its_figures_as_timings() {
    let out = kaiten("claims", &["--builtin", "jump", "--json"]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let doc: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
    let speed = doc["claims"]
        .as_array()
        .expect("claims")
        .iter()
        .find(|c| c["id"] == "fk-speed")
        .expect("fk-speed");
    let figures = speed["figures"].as_array().expect("figures");
    assert_eq!(figures.len(), 4);
    assert!(figures.iter().all(|f| f["kind"] == "timing"));
}

#[test]
fn bad_input_gets_the_clear_errors_of_the_other_commands() {
    let dir = std::env::temp_dir().join(format!("kaiten-bad-input-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let broken = dir.join("broken.bvh");
    std::fs::write(&broken, "HIERARCHY\nROOT Hips\n{\nOFFSET 0 0\n").expect("write");
    let broken = broken.to_str().expect("utf-8");
    let missing = dir.join("missing.bvh");
    let missing = missing.to_str().expect("utf-8");
    assert_fails(
        "claims",
        &[
            (
                &["--builtin", "moonwalk"],
                "invalid value 'moonwalk' for '--builtin",
            ),
            (&[broken], "broken.bvh:5: expected the OFFSET z value"),
            (&[missing], "missing.bvh"),
            (&["x.amc"], "needs its ASF skeleton"),
            (&["--asf", "x.asf"], "--asf needs an AMC file"),
            (&["--builtin", "dance", "--frames", "9:3"], "--frames"),
        ],
    );
    // The same messages as kaiten smooth gives for the same input.
    for args in [&[broken][..], &["--builtin", "moonwalk"]] {
        let a = text(&kaiten("claims", args).stderr);
        let b = text(&kaiten("smooth", args).stderr);
        assert_eq!(
            a.replace("claims", "CMD"),
            b.replace("smooth", "CMD"),
            "{args:?}"
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_screen_shows_the_cli_rows_as_readouts() {
    use kaiten::demos::claims::ClaimsDemo;
    let mut screen = ClaimsDemo::new();
    settle(&mut screen);
    let rows = claims::check(&procedural::dance(), &OPTIONS);
    for r in &rows {
        let verdict = kaiten::readout::find(&screen.readouts(), &format!("{}-verdict", r.id))
            .map(|x| x.value.display());
        assert_eq!(verdict.as_deref(), Some(r.verdict.id()), "{}", r.id);
        for f in &r.figures {
            let id = format!("{}-{}", r.id, f.id);
            assert_eq!(screen.number(&id), Ok(f.value), "{id}");
        }
    }
    // A clip opened anywhere is measured here, but the file still goes to the motion viewer.
    let Some(dir) = common::data::mocap_dir() else {
        return;
    };
    let walk = mocap::load(&dir.join("cmu_131_01_walk_3dsmax.bvh"), None).expect("walk");
    assert!(!screen.open_motion(&walk, "cmu_131_01_walk_3dsmax.bvh"));
    settle(&mut screen);
    let want = claims::check(&walk, &OPTIONS);
    let got = screen.rows().expect("rows of the opened clip");
    assert_eq!(got, want.as_slice());
}
