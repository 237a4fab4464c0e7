//! A PCA fit's memory grows with frames × D, not D²: a synthetic BVH of 2,000 joints (D = 6,000
//! expmap numbers per frame) and 60 frames fits, compresses and reaches full rank with a peak of
//! a few F·D matrices, where one D × D matrix would be 288 MB. Counted by a global allocator,
//! which counts every allocation of this test binary; the test runs alone in a child process
//! (`common::alone`), so the peaks are its own.

use crate::common;
use kaiten::anim::compression::Pca;
use kaiten::anim::curves::Space;
use kaiten::anim::measure::CM_PER_CMU_UNIT;
use kaiten::mocap::bvh;
use std::alloc::{GlobalAlloc, Layout, System};
use std::fmt::Write;
use std::path::Path;
use std::sync::atomic::{AtomicUsize, Ordering::Relaxed};

/// The system allocator, counting the bytes live now and the most live since the last reset.
struct Counting;

static LIVE: AtomicUsize = AtomicUsize::new(0);
static PEAK: AtomicUsize = AtomicUsize::new(0);

fn grew(bytes: usize) {
    let now = LIVE.fetch_add(bytes, Relaxed) + bytes;
    PEAK.fetch_max(now, Relaxed);
}

// SAFETY: every call goes to `System` unchanged; the counters only observe sizes.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        // SAFETY: the caller's contract, passed on.
        let p = unsafe { System.alloc(layout) };
        if !p.is_null() {
            grew(layout.size());
        }
        p
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        // SAFETY: the caller's contract, passed on.
        let p = unsafe { System.alloc_zeroed(layout) };
        if !p.is_null() {
            grew(layout.size());
        }
        p
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: the caller's contract, passed on.
        unsafe { System.dealloc(ptr, layout) };
        LIVE.fetch_sub(layout.size(), Relaxed);
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        // SAFETY: the caller's contract, passed on.
        let p = unsafe { System.realloc(ptr, layout, new_size) };
        if !p.is_null() {
            // Old and new block may both be live during the move.
            grew(new_size);
            LIVE.fetch_sub(layout.size(), Relaxed);
        }
        p
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

/// Bytes allocated at the peak of `f` above what was live before it.
fn peak_of<T>(f: impl FnOnce() -> T) -> (T, usize) {
    let before = LIVE.load(Relaxed);
    PEAK.store(before, Relaxed);
    let out = f();
    (out, PEAK.load(Relaxed) - before)
}

const JOINTS: usize = 2000;
const FRAMES: usize = 60;

/// A root and `JOINTS - 1` children of it, each with an End Site; every joint turns on its own
/// smooth curve, so the centred frames have full rank F - 1.
fn wide_bvh() -> String {
    let mut s = String::from(
        "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition \
         Zrotation Xrotation Yrotation\n",
    );
    for j in 1..JOINTS {
        let a = j as f64 * 0.37;
        writeln!(
            s,
            " JOINT j{j}\n {{\n  OFFSET {:.3} {:.3} 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n  \
             End Site\n  {{\n   OFFSET 0 1 0\n  }}\n }}",
            a.cos(),
            a.sin()
        )
        .unwrap();
    }
    write!(s, "}}\nMOTION\nFrames: {FRAMES}\nFrame Time: 0.0333333\n").unwrap();
    for f in 0..FRAMES {
        let t = f as f64 / FRAMES as f64;
        write!(s, "0 {:.3} 0", 30.0 + t).unwrap();
        for j in 0..JOINTS {
            for c in 0..3 {
                let w = 1.0 + ((j * 3 + c) % 17) as f64;
                let phase = (j * 3 + c) as f64 * 0.61;
                write!(
                    s,
                    " {:.4}",
                    40.0 * (std::f64::consts::TAU * w * t + phase).sin()
                )
                .unwrap();
            }
        }
        s.push('\n');
    }
    s
}

#[test]
fn a_two_thousand_joint_clip_fits_in_memory_that_grows_with_frames_times_d() {
    if !common::alone::in_child(
        module_path!(),
        "a_two_thousand_joint_clip_fits_in_memory_that_grows_with_frames_times_d",
    ) {
        return;
    }
    let text = wide_bvh();
    let m = bvh::parse(text.as_bytes(), Path::new("wide.bvh")).expect("the synthetic BVH parses");
    assert_eq!(m.skeleton.joint_count(), JOINTS);
    let d = 3 * JOINTS;
    let data_bytes = FRAMES * d * std::mem::size_of::<f64>();
    let covariance_bytes = d * d * std::mem::size_of::<f64>();

    let start = std::time::Instant::now();
    let (pca, fit_peak) =
        peak_of(|| Pca::fit(&m.skeleton, &m.clip, Space::Expmap, CM_PER_CMU_UNIT).expect("fits"));
    let fit_secs = start.elapsed().as_secs_f64();
    assert_eq!(pca.dims(), d);
    // The centred F × D data has rank F - 1; the spectrum has min(F, D) values.
    assert_eq!(pca.singular_values().len(), FRAMES);
    let s = pca.singular_values();
    // (The zero one comes out near √ε of the largest: the square root of a rounded eigenvalue.)
    assert!(s[FRAMES - 2] > 1e-3 * s[0], "{s:?}");
    assert!(s[FRAMES - 1] < 1e-6 * s[0], "{s:?}");

    let (small, small_peak) = peak_of(|| pca.compress(10, None).expect("valid k"));
    let (full, full_peak) = peak_of(|| pca.report(d, Some(16)).expect("valid k"));
    let exact = pca.report(d, None).expect("valid k");
    eprintln!(
        "F = {FRAMES}, D = {d}: F·D f64 = {:.1} MB, D² f64 = {:.0} MB; peak of fit {:.1} MB \
         ({fit_secs:.2} s), compress k = 10 {:.1} MB, report k = D {:.1} MB",
        data_bytes as f64 / 1e6,
        covariance_bytes as f64 / 1e6,
        fit_peak as f64 / 1e6,
        small_peak as f64 / 1e6,
        full_peak as f64 / 1e6
    );
    // The fit holds the clip, its FK, the centred data, a copy for the SVD and the basis: a few
    // F·D. Far below one D × D matrix (100 F·D here).
    for (what, peak) in [
        ("fit", fit_peak),
        ("compress", small_peak),
        ("report", full_peak),
    ] {
        assert!(
            peak < 12 * data_bytes,
            "{what}: peak {peak} B, F·D = {data_bytes} B"
        );
    }
    assert!(12 * data_bytes < covariance_bytes / 8);

    // Components past the rank carry nothing: k = D is the rank-F reconstruction, exact.
    assert_eq!(small.report.components, 10);
    assert!(small.report.vertex_error.max_cm > 0.1, "{:?}", small.report);
    assert!(exact.vertex_error.max_cm < 2e-3, "{exact:?}");
    assert!(exact.residual_rms < 1e-5, "{exact:?}");
    assert!(full.residual_rms < 1e-3, "{full:?}");
    assert_eq!(
        exact.compressed_bytes,
        4 * (d * d + d) + FRAMES * d * 4,
        "k = D is counted as asked"
    );
}
