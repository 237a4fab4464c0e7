//! `kaiten smooth`: noise a clip's joint rotations, filter them in one or all four spaces and
//! print the errors (cm) and jitter the smoothing demo shows.

use super::motion::{MotionArgs, describe, parse_frames};
use anyhow::bail;
use kaiten::anim::curves::{Space, clip_frames};
use kaiten::anim::measure::CM_PER_CMU_UNIT;
use kaiten::anim::smoothing::{Filter, Kernel, SmoothingSession};
use kaiten::mocap::Motion;
use serde::Serialize;
use std::io::Write;
use std::process::ExitCode;

/// The clip part of the smoothing and compression tools: where it comes from, which frames,
/// and the length unit.
#[derive(clap::Args, Debug)]
pub struct ClipArgs {
    #[command(flatten)]
    pub source: MotionArgs,
    /// Frames A:B, 0-based, half-open (A: or :B leave that end open). Default: all.
    #[arg(long, value_name = "A:B", allow_hyphen_values = true)]
    pub frames: Option<String>,
    /// Centimetres per file length unit. Default: CMU ASF units, 2.54/0.45 = 5.644 cm (the CMU
    /// files and the built-in motions); give 1 for a file in cm, 100 for one in metres.
    #[arg(long, value_name = "CM", default_value_t = CM_PER_CMU_UNIT, allow_negative_numbers = true)]
    pub cm_per_unit: f64,
}

/// Largest `--cm-per-unit`: 10 km a unit, far past any mocap file, small enough that squared
/// distances in cm stay finite.
pub const MAX_CM_PER_UNIT: f64 = 1e6;

/// What the smoothing and compression tools say about their clip, first in the table and in JSON.
#[derive(Serialize)]
pub struct ClipInfo {
    /// File (or built-in motion) and frame range.
    pub source: String,
    /// Frames in the range.
    pub frames: usize,
    /// Seconds between frames.
    pub frame_time_secs: f32,
    /// The length unit used for every cm figure.
    pub cm_per_unit: f64,
}

impl ClipInfo {
    /// The table's first line.
    pub fn headline(&self) -> String {
        format!("{}, {:.4} cm per unit", self.source, self.cm_per_unit)
    }
}

impl ClipArgs {
    /// The motion with its clip cut to `--frames`, and what to say about it.
    pub fn load(&self) -> anyhow::Result<(Motion, ClipInfo)> {
        // At most 1e6 cm (10 km) a unit, so that every figure in cm stays finite.
        if !(self.cm_per_unit.is_finite()
            && self.cm_per_unit > 0.0
            && self.cm_per_unit <= MAX_CM_PER_UNIT)
        {
            bail!(
                "--cm-per-unit {}: expected a positive number of at most {MAX_CM_PER_UNIT:e}",
                self.cm_per_unit
            );
        }
        let mut motion = self.source.load()?;
        let n = motion.clip.frame_count();
        let range = parse_frames(self.frames.as_deref(), n)?;
        let label = format!(
            "{} frames {}..{} of {n}",
            describe(self.source.file.as_deref()),
            range.start,
            range.end
        );
        if range != (0..n) {
            motion.clip = clip_frames(&motion.skeleton, &motion.clip, range);
        }
        let info = ClipInfo {
            source: label,
            frames: motion.clip.frame_count(),
            frame_time_secs: motion.clip.frame_time_secs(),
            cm_per_unit: self.cm_per_unit,
        };
        Ok((motion, info))
    }
}

/// A smoothing space on the command line.
#[derive(Clone, Copy, Debug, clap::ValueEnum)]
pub enum SpaceArg {
    /// Euler angles as extracted frame by frame (wrap at ±180°).
    Euler,
    /// Euler angles unwrapped over time (Blender's Euler filter).
    EulerUnwrapped,
    /// Lee & Shin orientation filter on log displacements.
    Expmap,
    /// Quaternion components, renormalised.
    Quat,
}

impl SpaceArg {
    fn space(self) -> Space {
        match self {
            SpaceArg::Euler => Space::Euler,
            SpaceArg::EulerUnwrapped => Space::EulerUnwrapped,
            SpaceArg::Expmap => Space::Expmap,
            SpaceArg::Quat => Space::Quat,
        }
    }
}

/// A kernel on the command line.
#[derive(Clone, Copy, Debug, clap::ValueEnum)]
pub enum KernelArg {
    /// Gaussian, cut at 3 sigma.
    Gaussian,
    /// Box of the same standard deviation.
    Box,
}

/// Arguments of `kaiten smooth`.
#[derive(clap::Args, Debug)]
#[command(after_help = "\
Adds Gaussian noise (--noise, degrees per axis of a rotation vector, seeded) to every joint's
local rotation, filters the noisy clip in each space and compares it with the clean clip:
joint and End Site positions in cm (RMS and max), and jitter (RMS angular acceleration of the
local rotations, deg/s^2). --noise 0 filters the clip's own jitter. Root translation is left
alone. Without --space all four spaces are shown.

Examples:
  kaiten smooth --builtin dance --sigma 4 --noise 0
  kaiten smooth ../shared/data/mocap/cmu_05_06_dance.bvh --space expmap --sigma 3 --noise 2 --seed 7
  kaiten smooth ../shared/data/mocap/cmu_01_01_jumps.bvh --frames 0:600 --noise 1 --json")]
pub struct Args {
    #[command(flatten)]
    pub clip: ClipArgs,
    /// Filter space (repeat for several; default: all four).
    #[arg(long, value_enum)]
    pub space: Vec<SpaceArg>,
    /// Kernel shape.
    #[arg(long, value_enum, default_value = "gaussian")]
    pub kernel: KernelArg,
    /// Kernel standard deviation in frames, 0 to 1000 (0: no filtering).
    #[arg(
        long,
        value_name = "FRAMES",
        default_value_t = 3.0,
        allow_negative_numbers = true
    )]
    pub sigma: f64,
    /// Noise standard deviation in degrees, per rotation-vector axis, 0 to 180.
    #[arg(
        long,
        value_name = "DEG",
        default_value_t = 0.0,
        allow_negative_numbers = true
    )]
    pub noise: f64,
    /// Noise seed.
    #[arg(long, default_value_t = 0, allow_negative_numbers = true, value_parser = parse_seed)]
    pub seed: u64,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
}

/// Parses `--seed`: a whole number from 0 to 2^64 − 1.
fn parse_seed(s: &str) -> Result<u64, String> {
    s.trim()
        .parse()
        .map_err(|_| format!("expected a seed, a whole number from 0 to {}", u64::MAX))
}

#[derive(Serialize)]
struct JsonOut<'a> {
    #[serde(flatten)]
    clip: &'a ClipInfo,
    noise_deg: f64,
    seed: u64,
    results: Vec<kaiten::anim::smoothing::SmoothingReadout>,
}

/// Runs `kaiten smooth`.
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    if !(args.sigma.is_finite() && args.sigma >= 0.0 && args.sigma <= 1000.0) {
        bail!("--sigma {}: expected 0 to 1000 frames", args.sigma);
    }
    if !(args.noise.is_finite() && args.noise >= 0.0 && args.noise <= 180.0) {
        bail!("--noise {}: expected 0 to 180 degrees", args.noise);
    }
    let (motion, info) = args.clip.load()?;
    let space_count = if args.space.is_empty() {
        Space::ALL.len()
    } else {
        args.space.len()
    };
    super::budget::smooth(
        motion.clip.frame_count(),
        motion.skeleton.joint_count(),
        args.sigma,
        space_count,
    )?;
    let session = SmoothingSession::new(
        &motion.skeleton,
        &motion.clip,
        args.noise,
        args.seed,
        args.clip.cm_per_unit,
    );
    let filter = Filter {
        kernel: match args.kernel {
            KernelArg::Gaussian => Kernel::Gaussian,
            KernelArg::Box => Kernel::Box,
        },
        sigma_frames: args.sigma,
    };
    let spaces: Vec<Space> = if args.space.is_empty() {
        Space::ALL.to_vec()
    } else {
        args.space.iter().map(|s| s.space()).collect()
    };
    let bar = super::out::progress(spaces.len(), "spaces");
    let results: Vec<_> = spaces
        .iter()
        .map(|&s| {
            bar.set_message(s.name());
            let readout = session.run(s, filter).readout;
            bar.inc(1);
            readout
        })
        .collect();
    bar.finish_and_clear();
    let mut out = super::out::stdout();
    if args.json {
        let doc = JsonOut {
            clip: &info,
            noise_deg: args.noise,
            seed: args.seed,
            results,
        };
        writeln!(out, "{}", serde_json::to_string_pretty(&doc)?)?;
        out.finish()?;
        return Ok(ExitCode::SUCCESS);
    }
    writeln!(out, "{}", info.headline())?;
    writeln!(
        out,
        "noise {} deg (seed {}), {:?} kernel sigma {} frames ({:.1} ms)",
        args.noise,
        args.seed,
        filter.kernel,
        args.sigma,
        args.sigma * f64::from(motion.clip.frame_time_secs()) * 1000.0
    )?;
    if let Some(r) = results.first() {
        writeln!(
            out,
            "noisy clip: position error RMS {:.3} cm, max {:.3} cm; jitter clean {:.0}, noisy {:.0} deg/s^2",
            r.noisy_error.rms_cm,
            r.noisy_error.max_cm,
            r.clean_jitter_deg_per_sec2,
            r.noisy_jitter_deg_per_sec2
        )?;
    }
    writeln!(
        out,
        "{:<16} {:>12} {:>12} {:>16}",
        "space", "RMS cm", "max cm", "jitter deg/s^2"
    )?;
    for r in &results {
        writeln!(
            out,
            "{:<16} {:>12.3} {:>12.3} {:>16.0}",
            r.space.name(),
            r.error.rms_cm,
            r.error.max_cm,
            r.jitter_deg_per_sec2
        )?;
    }
    out.finish()?;
    Ok(ExitCode::SUCCESS)
}
