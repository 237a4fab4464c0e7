//! `kaiten bench fk`: the talk's FK table (µs per 20 frames per layout) on this machine.

use super::motion::{MotionArgs, describe};
use kaiten::anim::fk::{Isa, Workload};
use kaiten::anim::fk_bench::{DEFAULT_FRAMES, DEFAULT_SAMPLES, FMA_UNITS, bench_layouts};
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
    let work = Workload::with_isa(&motion.skeleton, &motion.clip, 0, args.frames as usize, isa);
    let report = bench_layouts(&work, args.samples as usize);
    if args.json {
        println!("{}", serde_json::to_string_pretty(&report)?);
        return Ok(ExitCode::SUCCESS);
    }
    println!(
        "FK of {} ({} joints), {} frames per pass, median of {} samples x {} passes",
        describe(args.source.file.as_deref()),
        report.joints,
        report.frames,
        report.samples,
        report.runs_per_sample
    );
    println!("CPU: {}   build: {}", report.cpu, report.profile);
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
    println!(
        "SoA: {} ({} lanes; this CPU runs {}); {peak}",
        report.soa_isa,
        work.isa().lanes(),
        report.isas_available.join(", ")
    );
    if report.profile == "debug" {
        println!("WARNING: debug build; these numbers mean nothing. Use cargo run --release.");
    }
    println!(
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
    );
    for l in &report.layouts {
        println!(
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
        );
    }
    Ok(ExitCode::SUCCESS)
}
