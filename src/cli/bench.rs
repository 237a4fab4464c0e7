//! `kaiten bench fk`: the talk's FK table (µs per 20 frames per layout) on this machine.

use super::motion::{MotionArgs, describe};
use kaiten::anim::fk::Workload;
use kaiten::anim::fk_bench::{DEFAULT_FRAMES, DEFAULT_SAMPLES, bench_layouts};
use std::process::ExitCode;

/// Benchmarks that print the talk's tables.
#[derive(clap::Subcommand)]
pub enum BenchCommand {
    /// FK timing per layout: Mat4, Vec3+Quat, SoA (medians over many runs).
    #[command(after_help = "\
Times one FK pass over N frames (default 20, as in the talk) of the file's skeleton, or of the
built-in 31-joint skeleton when no file is given. Build with --release: a debug build's numbers
mean nothing, and the output says so.

Examples:
  cargo run --release -- bench fk
  cargo run --release -- bench fk ../shared/data/mocap/cmu_01_01_jumps.bvh --frames 20
  cargo run --release -- bench fk cmu_01_01.amc --asf cmu_01.asf --json")]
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
    /// Print JSON instead of a table.
    #[arg(long)]
    json: bool,
}

/// Runs a benchmark subcommand.
pub fn run(cmd: BenchCommand) -> anyhow::Result<ExitCode> {
    let BenchCommand::Fk(args) = cmd;
    let motion = args.source.load()?;
    let work = Workload::new(&motion.skeleton, &motion.clip, 0, args.frames as usize);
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
    if report.profile == "debug" {
        println!("WARNING: debug build; these numbers mean nothing. Use cargo run --release.");
    }
    println!(
        "{:<10} {:>12} {:>19} {:>16} {:>9} {:>9} {:>7} {:>11}",
        "layout",
        format!("us/{}fr", report.frames),
        "IQR (q1-q3)",
        "ns/joint-frame",
        "vs Mat4",
        "GFLOP/s",
        "floats",
        "bytes/pose"
    );
    for l in &report.layouts {
        println!(
            "{:<10} {:>12.3} {:>19} {:>16.2} {:>8.2}x {:>9.2} {:>7} {:>11}",
            l.layout,
            l.median_us,
            format!("{:.3}-{:.3}", l.q1_us, l.q3_us),
            l.ns_per_joint_frame,
            l.speedup_vs_mat4,
            l.gflops,
            l.floats_per_joint,
            l.bytes_per_pose
        );
    }
    Ok(ExitCode::SUCCESS)
}
