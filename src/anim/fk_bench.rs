//! The FK timing routine behind `kaiten bench fk` and the FK-speed demo: one [`Workload`], the
//! three layouts timed interleaved, medians over many samples, and each layout's GFLOP/s as a
//! share of the core's peak in the instruction set it ran in ([`peak_gflops`]).
//!
//! Kept in the library (not in the CLI) so every place that shows FK numbers runs the same code.
//! The criterion bench (`benches/fk.rs`) measures the same workloads independently.

use super::fk::{FLOPS_PER_JOINT_FRAME, Isa, Layout, Workload};
use serde::Serialize;
use std::hint::black_box;
use std::time::{Duration, Instant};

/// One layout's figures.
#[derive(Clone, Debug, Serialize)]
pub struct LayoutTiming {
    /// `Mat4`, `Vec3+Quat` or `SoA`.
    pub layout: &'static str,
    /// Median microseconds for one FK pass over all the workload's frames.
    pub median_us: f64,
    /// First quartile of the samples (µs per pass): the lower end of the spread.
    pub q1_us: f64,
    /// Third quartile of the samples (µs per pass): the upper end of the spread.
    pub q3_us: f64,
    /// Median nanoseconds per joint-frame (median_us / (joints × frames)).
    pub ns_per_joint_frame: f64,
    /// Mat4 time / this layout's time (above 1: faster than Mat4).
    pub speedup_vs_mat4: f64,
    /// Achieved GFLOP/s counting [`FLOPS_PER_JOINT_FRAME`] (61; 112 for Mat4: a 4×4 product is
    /// 64 mul + 48 add) per joint-frame.
    pub gflops: f64,
    /// The instruction set the layout's chain ran in: the SoA path chosen for the CPU
    /// ([`Workload::isa`]), or, for Mat4 and Vec3+Quat, glam's baseline build (`SSE2`).
    pub isa: &'static str,
    /// f32 lanes per register of that instruction set.
    pub lanes: usize,
    /// `gflops` over [`peak_gflops`] of `isa` on one core (0.29: 29 % of the peak); `None` where
    /// the clock is unknown.
    pub share_of_peak: Option<f64>,
    /// Floats describing one joint's pose (16 or 7, the talk's comparison).
    pub floats_per_joint: usize,
    /// Bytes one pose of the skeleton takes in this layout as stored (joints ×
    /// [`Layout::bytes_per_joint`], for SoA of the workload's [`Isa::bytes_per_joint`]).
    pub bytes_per_pose: usize,
}

/// What `kaiten bench fk` prints.
#[derive(Clone, Debug, Serialize)]
pub struct FkBenchReport {
    /// Joints in the skeleton.
    pub joints: usize,
    /// Frames per FK pass (the talk's "per 20 frames").
    pub frames: usize,
    /// Timed samples per layout (each sample averages `runs_per_sample` passes).
    pub samples: usize,
    /// FK passes per timed sample.
    pub runs_per_sample: usize,
    /// One entry per layout: Mat4, Vec3+Quat, SoA.
    pub layouts: Vec<LayoutTiming>,
    /// CPU model (from /proc/cpuinfo where available).
    pub cpu: String,
    /// The SoA path's instruction set (`AVX2+FMA`, ...): [`Isa::name`].
    pub soa_isa: &'static str,
    /// Every SoA path this CPU can run ([`Isa::available_all`]), by [`Isa::id`].
    pub isas_available: Vec<&'static str>,
    /// The clock the peak figures assume, MHz ([`cpu_clock`]); `None` where unknown.
    pub clock_mhz: Option<f64>,
    /// Where `clock_mhz` was read ([`cpu_clock`]).
    pub clock_source: Option<&'static str>,
    /// Peak GFLOP/s of one core in the SoA path's instruction set ([`peak_gflops`]).
    pub soa_peak_gflops: Option<f64>,
    /// `release` or `debug` (debug numbers mean nothing).
    pub profile: &'static str,
}

/// Flops per joint-frame of a Mat4 chain step: 4×4 · 4×4 = 64 mul + 48 add.
pub const MAT4_FLOPS_PER_JOINT_FRAME: usize = 112;

/// Frames per FK pass unless asked otherwise: the talk's "per 20 frames".
pub const DEFAULT_FRAMES: usize = 20;

/// Timed samples per layout unless asked otherwise (`kaiten bench fk` and the demo's Run).
pub const DEFAULT_SAMPLES: usize = 1001;

/// Vector FMA units per core that [`peak_gflops`] assumes: two, as on Intel cores since Haswell
/// and AMD's since Zen (Zen 1 split 256-bit operations in two). Not read from the CPU: x86 does
/// not report it. Cores with one AVX-512 FMA unit (some Xeon Silver and Bronze parts, Ice Lake
/// client) reach half the AVX-512 peak assumed here, so their share is understated by half.
pub const FMA_UNITS: usize = 2;

/// Peak GFLOP/s of one core running `isa` at `clock_mhz`: lanes × 2 (an FMA is two flops) ×
/// [`FMA_UNITS`] × clock. The same formula for the paths without FMA (scalar, SSE2), where it
/// is the rate of one multiply and one add per unit and cycle: what a core with separate
/// add pipes (AMD Zen) reaches, and twice what a core that adds on its FMA units does.
pub fn peak_gflops(isa: Isa, clock_mhz: f64) -> f64 {
    (isa.lanes() * 2 * FMA_UNITS) as f64 * clock_mhz * 1e-3
}

/// The clock a core's peak is taken at, MHz, and where it came from: the kernel's
/// `cpufreq/cpuinfo_max_freq` of CPU 0 (the highest clock the core may run at, boost
/// included) where Linux exposes it, else the highest "cpu MHz" line of /proc/cpuinfo (the
/// clock the kernel last saw, on a VM the host's nominal clock, as on the 2-core VM of the
/// docs, which has no cpufreq; a core boosting above it makes the share of peak read high).
/// `None` on other systems, where no share of peak is reported.
pub fn cpu_clock() -> Option<(f64, &'static str)> {
    let max_khz = std::fs::read_to_string("/sys/devices/system/cpu/cpu0/cpufreq/cpuinfo_max_freq")
        .ok()
        .and_then(|s| s.trim().parse::<f64>().ok())
        .map(|khz| (khz * 1e-3, "cpufreq cpuinfo_max_freq"));
    let cpuinfo = || {
        let info = std::fs::read_to_string("/proc/cpuinfo").ok()?;
        info.lines()
            .filter(|l| l.starts_with("cpu MHz"))
            .filter_map(|l| l.split_once(':')?.1.trim().parse::<f64>().ok())
            .reduce(f64::max)
            .map(|mhz| (mhz, "/proc/cpuinfo cpu MHz"))
    };
    max_khz
        .or_else(cpuinfo)
        .filter(|(mhz, _)| mhz.is_finite() && *mhz > 0.0)
}

/// Times the three layouts on `workload`: `samples` samples each, taken round-robin so clock
/// drift hits all layouts alike; each sample runs enough passes to last ≥ 20 µs. Reports the
/// median and the quartiles (the spread) of each layout's samples.
pub fn bench_layouts(workload: &Workload, samples: usize) -> FkBenchReport {
    bench_layouts_each(workload, samples, &mut || {})
}

/// [`bench_layouts`], calling `each` after every round of samples (the window's worker counts
/// its progress there, and a cancelled run ends there).
pub fn bench_layouts_each(
    workload: &Workload,
    samples: usize,
    each: &mut dyn FnMut(),
) -> FkBenchReport {
    let (mut m, mut v, mut s) = workload.buffers();
    let mut run = |layout: Layout| match layout {
        Layout::Mat4 => {
            workload.run_mat4(black_box(&mut m));
            black_box(&m);
        }
        Layout::VecQuat => {
            workload.run_vec_quat(black_box(&mut v));
            black_box(&v);
        }
        Layout::Soa => {
            workload.run_soa(black_box(&mut s));
            black_box(&s);
        }
    };
    // Calibrate on the slowest-looking layout (Mat4) and warm the caches.
    let mut runs_per_sample = 1usize;
    loop {
        let start = Instant::now();
        for _ in 0..runs_per_sample {
            run(Layout::Mat4);
        }
        if start.elapsed() >= Duration::from_micros(20) || runs_per_sample >= 1 << 20 {
            break;
        }
        runs_per_sample *= 2;
    }
    let samples = samples.max(1);
    let mut times: [Vec<f64>; 3] = [Vec::new(), Vec::new(), Vec::new()];
    for _ in 0..samples {
        for (layout, t) in Layout::ALL.into_iter().zip(times.iter_mut()) {
            let start = Instant::now();
            for _ in 0..runs_per_sample {
                run(layout);
            }
            t.push(start.elapsed().as_secs_f64() * 1e6 / runs_per_sample as f64);
        }
        each();
    }
    let joint_frames = (workload.joints() * workload.frames) as f64;
    // (q1, median, q3) of each layout's samples.
    let quartiles = times.map(|mut t| {
        t.sort_by(f64::total_cmp);
        (t[t.len() / 4], t[t.len() / 2], t[t.len() * 3 / 4])
    });
    let mat4_median = quartiles[0].1;
    let clock = cpu_clock();
    let clock_mhz = clock.map(|(mhz, _)| mhz);
    let layouts = Layout::ALL
        .into_iter()
        .zip(quartiles)
        .map(|(layout, (q1_us, median_us, q3_us))| {
            let flops = match layout {
                Layout::Mat4 => MAT4_FLOPS_PER_JOINT_FRAME,
                Layout::VecQuat | Layout::Soa => FLOPS_PER_JOINT_FRAME,
            };
            // glam is built for the target's baseline: SSE2 on x86-64.
            let isa = match layout {
                Layout::Mat4 | Layout::VecQuat => Isa::Simd128,
                Layout::Soa => workload.isa(),
            };
            let gflops = flops as f64 * joint_frames / (median_us * 1e3);
            LayoutTiming {
                layout: layout.name(),
                median_us,
                q1_us,
                q3_us,
                ns_per_joint_frame: median_us * 1e3 / joint_frames,
                speedup_vs_mat4: mat4_median / median_us,
                gflops,
                isa: isa.name(),
                lanes: isa.lanes(),
                share_of_peak: clock_mhz.map(|mhz| gflops / peak_gflops(isa, mhz)),
                floats_per_joint: layout.floats_per_joint(),
                bytes_per_pose: match layout {
                    Layout::Soa => workload.isa().bytes_per_joint(),
                    Layout::Mat4 | Layout::VecQuat => layout.bytes_per_joint(),
                } * workload.joints(),
            }
        })
        .collect();
    FkBenchReport {
        joints: workload.joints(),
        frames: workload.frames,
        samples,
        runs_per_sample,
        layouts,
        cpu: cpu_model(),
        soa_isa: workload.isa().name(),
        isas_available: Isa::available_all().into_iter().map(Isa::id).collect(),
        clock_mhz,
        clock_source: clock.map(|(_, source)| source),
        soa_peak_gflops: clock_mhz.map(|mhz| peak_gflops(workload.isa(), mhz)),
        profile: if cfg!(debug_assertions) {
            "debug"
        } else {
            "release"
        },
    }
}

/// The CPU model line of /proc/cpuinfo, or the target architecture where that is unavailable.
pub fn cpu_model() -> String {
    std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split_once(':'))
                .map(|(_, v)| v.trim().to_string())
        })
        .unwrap_or_else(|| std::env::consts::ARCH.to_string())
}
