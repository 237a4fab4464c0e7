//! Smoothing and PCA compression at the demo's sizes (criterion): the target is a PCA
//! fit of 2,752 frames × 31 joints within 50 ms in release, so that a slider can refit at once.
//!
//! The clip is CMU 01_01 (2,752 frames, 31 joints) from `KAITEN_DATA_DIR`; without the data the
//! built-in dance is tiled to the same 2,752 frames, so the sizes (and so the timings) match.
//! The fits are also timed on the built-in dance as it is (480 frames, 31 joints), the clip every
//! demo opens on, and on a synthetic 60 frames × 2,000 joints (D = 6,000), a file with far more
//! numbers per frame than frames.

use criterion::{Criterion, criterion_group, criterion_main};
use kaiten::anim::compression::Pca;
use kaiten::anim::curves::Space;
use kaiten::anim::measure::CM_PER_CMU_UNIT;
use kaiten::anim::smoothing::{Filter, Kernel, SmoothingSession};
use kaiten::mocap::{Clip, Motion, bvh, procedural};
use std::hint::black_box;
use std::path::PathBuf;

const FRAMES: usize = 2752;

fn motion() -> Motion {
    let root = std::env::var_os("KAITEN_DATA_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../shared/data")));
    let path = root.join("mocap/cmu_01_01_jumps.bvh");
    match bvh::load(&path) {
        Ok(m) => m,
        Err(e) => {
            eprintln!("{e}: using the built-in dance tiled to {FRAMES} frames");
            let m = procedural::dance();
            let n = m.clip.frame_count();
            let (mut t, mut r, mut c) = (Vec::new(), Vec::new(), Vec::new());
            for f in (0..FRAMES).map(|f| f % n) {
                t.extend_from_slice(m.clip.frame(f).translations);
                r.extend_from_slice(m.clip.frame(f).rotations);
                c.extend_from_slice(m.clip.channels(f));
            }
            let clip = Clip::from_parts(&m.skeleton, m.clip.frame_time_secs(), t, r, c)
                .expect("tiled built-in clip");
            Motion {
                skeleton: m.skeleton,
                clip,
            }
        }
    }
}

/// The three fits of `m`.
fn fits(g: &mut criterion::BenchmarkGroup<'_, criterion::measurement::WallTime>, m: &Motion) {
    for space in [Space::EulerUnwrapped, Space::Expmap, Space::Quat] {
        g.bench_function(format!("fit_{}", space.name()), |b| {
            b.iter(|| {
                Pca::fit(
                    black_box(&m.skeleton),
                    black_box(&m.clip),
                    space,
                    CM_PER_CMU_UNIT,
                )
            })
        });
    }
}

/// A root and `joints - 1` children of it, each turning on its own curve, `frames` frames: a
/// file with far more numbers per frame than frames, as in tests/anim/compression_memory.rs.
fn wide(joints: usize, frames: usize) -> Motion {
    use std::fmt::Write;
    let mut s = String::from(
        "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition \
         Zrotation Xrotation Yrotation\n",
    );
    for j in 1..joints {
        let a = j as f64 * 0.37;
        let (x, y) = (a.cos(), a.sin());
        write!(
            s,
            " JOINT j{j}\n {{\n  OFFSET {x:.3} {y:.3} 0\n  CHANNELS 3 Zrotation "
        )
        .and_then(|()| {
            write!(
                s,
                "Xrotation Yrotation\n  End Site\n  {{\n   OFFSET 0 1 0\n  }}\n }}\n"
            )
        })
        .expect("a String takes any write");
    }
    write!(s, "}}\nMOTION\nFrames: {frames}\nFrame Time: 0.0333333\n").expect("String");
    for f in 0..frames {
        let t = f as f64 / frames as f64;
        write!(s, "0 {:.3} 0", 30.0 + t).expect("String");
        for n in 0..3 * joints {
            let w = 1.0 + (n % 17) as f64;
            let v = 40.0 * (std::f64::consts::TAU * w * t + n as f64 * 0.61).sin();
            write!(s, " {v:.4}").expect("String");
        }
        s.push('\n');
    }
    bvh::parse(s.as_bytes(), std::path::Path::new("wide.bvh")).expect("synthetic BVH")
}

fn pca(c: &mut Criterion) {
    let dance = procedural::dance();
    let mut g = c.benchmark_group(format!(
        "pca_dance_{}x{}",
        dance.clip.frame_count(),
        dance.skeleton.joint_count()
    ));
    g.sample_size(20);
    fits(&mut g, &dance);
    g.finish();

    // Fewer frames than numbers per frame: 60 frames × 2,000 joints (D = 6,000), the fit works
    // on an F × F matrix here (a D × D scatter would be 288 MB and its SVD minutes).
    let w = wide(2000, 60);
    let mut g = c.benchmark_group("pca_wide_60x2000");
    g.sample_size(10);
    g.bench_function("fit_expmap", |b| {
        b.iter(|| {
            Pca::fit(
                black_box(&w.skeleton),
                black_box(&w.clip),
                Space::Expmap,
                1.0,
            )
        })
    });
    g.finish();

    let m = motion();
    let mut g = c.benchmark_group("pca_2752x31");
    g.sample_size(20);
    fits(&mut g, &m);
    let fitted = Pca::fit(&m.skeleton, &m.clip, Space::Expmap, CM_PER_CMU_UNIT).expect("fit");
    for (k, bits) in [(16, None), (16, Some(12)), (93, None)] {
        let name = format!(
            "compress_expmap_k{k}_{}",
            bits.map_or("f32".into(), |b| format!("{b}bit"))
        );
        g.bench_function(name, |b| b.iter(|| fitted.compress(black_box(k), bits)));
    }
    // A sweep point: the numbers without building the clip.
    g.bench_function("report_expmap_k16_f32", |b| {
        b.iter(|| fitted.report(black_box(16), None))
    });
    g.finish();
}

fn smoothing(c: &mut Criterion) {
    let m = motion();
    let session = SmoothingSession::new(&m.skeleton, &m.clip, 2.0, 1, CM_PER_CMU_UNIT);
    let filter = Filter {
        kernel: Kernel::Gaussian,
        sigma_frames: 3.0,
    };
    let mut g = c.benchmark_group("smooth_2752x31_sigma3");
    g.sample_size(20);
    for space in Space::ALL {
        g.bench_function(space.name(), |b| {
            b.iter(|| session.run(black_box(space), filter))
        });
    }
    g.finish();
}

criterion_group!(benches, pca, smoothing);
criterion_main!(benches);
