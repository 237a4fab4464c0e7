//! `kaiten compress`: PCA of a clip's joint rotations in one or all three spaces, k components,
//! optional B-bit coefficients; prints the ratio and ACL-style errors (cm).

use super::smooth::{ClipArgs, ClipInfo};
use anyhow::bail;
use kaiten::anim::compression::{ACL_CMU, CompressionReport, Pca, sweep_components};
use kaiten::anim::curves::Space;
use serde::Serialize;
use std::io::Write;
use std::process::ExitCode;

/// A compression space on the command line.
#[derive(Clone, Copy, Debug, clap::ValueEnum)]
pub enum SpaceArg {
    /// Euler angles in each joint's channel order, unwrapped over time.
    Euler,
    /// Rotation vectors, unwrapped over time.
    Expmap,
    /// Quaternion components (hemispheres made continuous).
    Quat,
}

impl SpaceArg {
    fn space(self) -> Space {
        match self {
            SpaceArg::Euler => Space::EulerUnwrapped,
            SpaceArg::Expmap => Space::Expmap,
            SpaceArg::Quat => Space::Quat,
        }
    }
}

/// Arguments of `kaiten compress`.
#[derive(clap::Args, Debug)]
#[command(after_help = "\
Each frame's joint rotations become one vector (3 numbers per joint, 4 for quat); PCA keeps K
components. Ratio = rotation channels as f32 / (basis + mean + coefficients at their bit width,
+ a min and max per component when quantised). Root translation is kept raw and not counted.
Errors against the original (cm): virtual vertices 3 cm from each joint along its axes (ACL's
metric: max and 99th percentile) and joint + End Site positions (max). Without --space all three
spaces are shown; --sweep prints the rate-distortion curve instead of one K.

Examples:
  kaiten compress --builtin dance --components 12
  kaiten compress ../shared/data/mocap/cmu_05_06_dance.bvh --space expmap --components 16 --bits 12
  kaiten compress ../shared/data/mocap/cmu_01_01_jumps.bvh --sweep --json")]
pub struct Args {
    #[command(flatten)]
    pub clip: ClipArgs,
    /// Space (repeat for several; default: all three).
    #[arg(long, value_enum)]
    pub space: Vec<SpaceArg>,
    /// Principal components kept (0 keeps the mean pose only).
    #[arg(long, value_name = "K", required_unless_present = "sweep", allow_negative_numbers = true,
          value_parser = super::whole_number(0, usize::MAX, "a number of components"))]
    pub components: Option<usize>,
    /// Bits per coefficient (1 to 31; default: f32).
    #[arg(long, value_name = "B", allow_negative_numbers = true,
          value_parser = clap::value_parser!(u32).range(1..=31))]
    pub bits: Option<u32>,
    /// Print the rate-distortion curve over a range of K instead of one K.
    #[arg(long, conflicts_with = "components")]
    pub sweep: bool,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
}

#[derive(Serialize)]
struct JsonOut<'a> {
    #[serde(flatten)]
    clip: &'a ClipInfo,
    results: Vec<CompressionReport>,
    reference: kaiten::anim::compression::PublishedFigure,
}

/// Runs `kaiten compress`.
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    let (motion, info) = args.clip.load()?;
    let spaces: Vec<Space> = if args.space.is_empty() {
        vec![Space::EulerUnwrapped, Space::Expmap, Space::Quat]
    } else {
        args.space.iter().map(|s| s.space()).collect()
    };
    super::budget::pca(
        "kaiten compress",
        motion.clip.frame_count(),
        motion.skeleton.joint_count(),
        spaces.len(),
    )?;
    let mut results = Vec::new();
    let bar = super::out::progress(spaces.len(), "spaces");
    for &space in &spaces {
        bar.set_message(space.name());
        let pca = Pca::fit(&motion.skeleton, &motion.clip, space, args.clip.cm_per_unit)?;
        let ks = match args.components {
            Some(k) if k > pca.dims() => bail!(
                "--components {k}: the {} space has {} dimensions for this skeleton",
                space.name(),
                pca.dims()
            ),
            Some(k) => vec![k],
            None => sweep_components(pca.dims()),
        };
        results.extend(pca.sweep(&ks, args.bits)?);
        bar.inc(1);
    }
    bar.finish_and_clear();
    let mut out = super::out::stdout();
    if args.json {
        let doc = JsonOut {
            clip: &info,
            results,
            reference: ACL_CMU,
        };
        writeln!(out, "{}", serde_json::to_string_pretty(&doc)?)?;
        out.finish()?;
        return Ok(ExitCode::SUCCESS);
    }
    writeln!(out, "{}", info.headline())?;
    if let Some(r) = results.first() {
        writeln!(
            out,
            "raw rotations {} bytes (f32); translations kept apart: {} bytes; coefficients: {}",
            r.raw_bytes,
            r.translation_bytes,
            args.bits.map_or("f32".to_string(), |b| format!("{b} bits"))
        )?;
    }
    writeln!(
        out,
        "{:<16} {:>4} {:>9} {:>12} {:>12} {:>12} {:>12}",
        "space", "K", "ratio", "vtx max cm", "vtx p99 cm", "joint max cm", "residual"
    )?;
    for r in &results {
        writeln!(
            out,
            "{:<16} {:>4} {:>8.2}:1 {:>12.4} {:>12.4} {:>12.4} {:>12.3e}",
            r.space.name(),
            r.components,
            r.ratio,
            r.vertex_error.max_cm,
            r.vertex_error.p99_cm,
            r.joint_error.max_cm,
            r.residual_rms
        )?;
    }
    writeln!(
        out,
        "for context, {}: {:.2}:1 at {:.4} cm max error (p99 {:.4} cm), vertices {} cm",
        ACL_CMU.label,
        ACL_CMU.ratio,
        ACL_CMU.max_error_cm,
        ACL_CMU.p99_error_cm,
        ACL_CMU.virtual_vertex_cm
    )?;
    out.finish()?;
    Ok(ExitCode::SUCCESS)
}
