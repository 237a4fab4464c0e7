//! `kaiten bench fk`: the talk's FK table (µs per 20 frames per layout) on this machine.

use super::motion::{MotionArgs, describe};
use kaiten::anim::fk::{Isa, Workload};
use kaiten::anim::fk_bench::{DEFAULT_FRAMES, DEFAULT_SAMPLES, FMA_UNITS, bench_layouts};
use std::io::Write;
use std::process::ExitCode;

/// Benchmarks that print the talk's tables.
#[derive(clap::Subcommand)]
pub enum BenchCommand {
    /// FK timing per layout: Mat4, Vec3+Quat, SoA (medians over many runs).
    #[command(after_help = "\
Times one FK pass over N frames (default 20, as in the talk) of the file's skeleton, or of the
built-in 31-joint skeleton when no file is given. Build with --release: a debug build's numbers
mean nothing, and the output says so.

SoA runs in the widest instruction set this CPU has (AVX-512F, AVX2+FMA, else SSE2), chosen at
run time; --isa picks a narrower one (scalar, sse2, avx2, avx512) where the CPU has it. The
table names it, with each layout's GFLOP/s as a share of one core's peak in its instruction set:
lanes x 2 (FMA) x 2 FMA units x the clock (Linux cpufreq's maximum, else /proc/cpuinfo's
cpu MHz).

Examples:
  cargo run --release -- bench fk
  cargo run --release -- bench fk ../shared/data/mocap/cmu_01_01_jumps.bvh --frames 20
  cargo run --release -- bench fk cmu_01_01.amc --asf cmu_01.asf --json
  cargo run --release -- bench fk --isa sse2")]
    Fk(FkArgs),
}

/// Arguments of `kaiten bench fk`.
#[derive(clap::Args)]
pub struct FkArgs {
    #[command(flatten)]
    source: MotionArgs,
    /// Frames per FK pass (taken from the start of the clip, wrapping if it is shorter).
    #[arg(long, default_value_t = DEFAULT_FRAMES as u32, allow_negative_numbers = true, value_parser = clap::value_parser!(u32).range(1..=100_000))]
    frames: u32,
    /// Timed samples per layout.
    #[arg(long, default_value_t = DEFAULT_SAMPLES as u32, allow_negative_numbers = true, value_parser = clap::value_parser!(u32).range(1..=100_000))]
    samples: u32,
    /// SoA instruction set: auto (the widest this CPU has), scalar, sse2, avx2 or avx512.
    #[arg(long, default_value = "auto")]
    isa: String,
    /// Print JSON instead of a table.
    #[arg(long)]
    json: bool,
}

/// Bytes `kaiten bench fk` holds per joint and frame of a pass: the locals and results of its
/// three layouts (Mat4 64 + 64 bytes, Vec3+Quat and SoA about 32 + 32 each), with room for the
/// SoA padding and the clip.
const BENCH_BYTES_PER_JOINT_FRAME: u64 = 320;

/// Most memory `kaiten bench fk` may take (1 GiB).
const MAX_BENCH_BYTES: u64 = 1 << 30;

/// Most joint-frames × samples one run may time: three layouts at a few ns a joint-frame make
/// this about a minute on a 2-core x86_64 VM.
const MAX_BENCH_WORK: u64 = 4_000_000_000;

/// Refuses a run whose buffers or whose timing loop would pass its budget, before either.
fn check_budget(joints: usize, frames: u32, samples: u32) -> anyhow::Result<()> {
    let joint_frames = joints as u64 * u64::from(frames);
    let bytes = joint_frames * BENCH_BYTES_PER_JOINT_FRAME;
    anyhow::ensure!(
        bytes <= MAX_BENCH_BYTES,
        "--frames {frames} of {joints} joints: {joint_frames} joint-frames x \
         {BENCH_BYTES_PER_JOINT_FRAME} bytes = {bytes} bytes, more than the limit of \
         {MAX_BENCH_BYTES} bytes (1 GiB); use fewer --frames"
    );
    let work = joint_frames * u64::from(samples);
    anyhow::ensure!(
        work <= MAX_BENCH_WORK,
        "--frames {frames} x {joints} joints x --samples {samples} = {work} joint-frames to \
         time, more than the limit of {MAX_BENCH_WORK} (about a minute); use fewer --frames \
         or --samples"
    );
    Ok(())
}

/// Runs a benchmark subcommand.
pub fn run(cmd: BenchCommand) -> anyhow::Result<ExitCode> {
    let BenchCommand::Fk(args) = cmd;
    let motion = args.source.load()?;
    let isa = match args.isa.as_str() {
        "auto" => Isa::best(),
        id => {
            let names = || {
                let ids: Vec<&str> = Isa::available_all().into_iter().map(Isa::id).collect();
                ids.join(", ")
            };
            let isa = Isa::from_id(id).ok_or_else(|| {
                anyhow::anyhow!(
                    "--isa {id}: not an instruction set of this binary (auto, {})",
                    names()
                )
            })?;
            anyhow::ensure!(
                isa.available(),
                "--isa {id}: this CPU cannot run {isa}; it runs auto, {}",
                names()
            );
            isa
        }
    };
    check_budget(motion.skeleton.joint_count(), args.frames, args.samples)?;
    let work = Workload::with_isa(&motion.skeleton, &motion.clip, 0, args.frames as usize, isa);
    let report = bench_layouts(&work, args.samples as usize);
    let mut out = super::out::stdout();
    if args.json {
        writeln!(out, "{}", serde_json::to_string_pretty(&report)?)?;
        out.finish()?;
        return Ok(ExitCode::SUCCESS);
    }
    writeln!(
        out,
        "FK of {} ({} joints), {} frames per pass, median of {} samples x {} passes",
        describe(args.source.file.as_deref()),
        report.joints,
        report.frames,
        report.samples,
        report.runs_per_sample
    )?;
    writeln!(out, "CPU: {}   build: {}", report.cpu, report.profile)?;
    let peak = match (
        report.clock_mhz,
        report.soa_peak_gflops,
        report.clock_source,
    ) {
        (Some(mhz), Some(peak), Some(source)) => format!(
            "peak {peak:.1} GFLOP/s a core = {} lanes x 2 x {FMA_UNITS} FMA units x {mhz:.0} MHz ({source})",
            work.isa().lanes()
        ),
        _ => "peak unknown (no clock in cpufreq or /proc/cpuinfo)".to_string(),
    };
    writeln!(
        out,
        "SoA: {} ({} lanes; this CPU runs {}); {peak}",
        report.soa_isa,
        work.isa().lanes(),
        report.isas_available.join(", ")
    )?;
    if report.profile == "debug" {
        writeln!(
            out,
            "WARNING: debug build; these numbers mean nothing. Use cargo run --release."
        )?;
    }
    writeln!(
        out,
        "{:<10} {:>12} {:>19} {:>16} {:>9} {:>9} {:>9} {:>9} {:>7} {:>11}",
        "layout",
        format!("us/{}fr", report.frames),
        "IQR (q1-q3)",
        "ns/joint-frame",
        "vs Mat4",
        "GFLOP/s",
        "ISA",
        "of peak",
        "floats",
        "bytes/pose"
    )?;
    for l in &report.layouts {
        writeln!(
            out,
            "{:<10} {:>12.3} {:>19} {:>16.2} {:>8.2}x {:>9.2} {:>9} {:>9} {:>7} {:>11}",
            l.layout,
            l.median_us,
            format!("{:.3}-{:.3}", l.q1_us, l.q3_us),
            l.ns_per_joint_frame,
            l.speedup_vs_mat4,
            l.gflops,
            l.isa,
            l.share_of_peak
                .map_or("-".to_string(), |s| format!("{:.1} %", s * 100.0)),
            l.floats_per_joint,
            l.bytes_per_pose
        )?;
    }
    out.finish()?;
    Ok(ExitCode::SUCCESS)
}
