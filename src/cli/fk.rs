//! `kaiten fk`: world position of every joint and End Site per frame, as CSV or JSON.

use super::motion::{MotionArgs, parse_frames};
use super::out::csv_field;
use kaiten::anim::fk::world_positions;
use kaiten::mocap::Motion;
use serde::Serialize;
use std::io::Write;
use std::process::ExitCode;

/// Arguments of `kaiten fk`.
#[derive(clap::Args, Debug)]
#[command(after_help = "\
Output: one row per frame and point (joints in file order, then End Sites named PARENT_end),
in the file's own units and axes. CSV header: frame,joint,x,y,z.

Examples:
  kaiten fk ../shared/data/mocap/cmu_01_01_jumps.bvh --frames 0:10
  kaiten fk cmu_01_01.amc --asf cmu_01.asf --frames 100:101 --format json
  kaiten fk --builtin walk > walk.csv")]
pub struct Args {
    #[command(flatten)]
    pub source: MotionArgs,
    /// Frames A:B, 0-based, half-open (A: or :B leave that end open). Default: all.
    #[arg(long, value_name = "A:B", allow_hyphen_values = true)]
    pub frames: Option<String>,
    /// Output format.
    #[arg(long, value_enum, default_value = "csv")]
    pub format: Format,
}

/// Output format of `kaiten fk`.
#[derive(Clone, Copy, Debug, clap::ValueEnum)]
pub enum Format {
    /// `frame,joint,x,y,z` rows.
    Csv,
    /// `{"points": [...], "frame_time_secs": ..., "frames": [{"frame": n, "positions": [[x,y,z], ...]}]}`.
    Json,
}

#[derive(Serialize)]
struct JsonOut<'a> {
    points: Vec<&'a str>,
    frame_time_secs: f32,
    frames: Vec<JsonFrame>,
}

#[derive(Serialize)]
struct JsonFrame {
    frame: usize,
    positions: Vec<[f32; 3]>,
}

/// Runs `kaiten fk`.
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    let motion = args.source.load()?;
    let range = parse_frames(args.frames.as_deref(), motion.clip.frame_count())?;
    write_output(&motion, range, args.format)?;
    Ok(ExitCode::SUCCESS)
}

fn write_output(
    motion: &Motion,
    range: std::ops::Range<usize>,
    format: Format,
) -> std::io::Result<()> {
    let names = motion.skeleton.point_names();
    let mut out = super::out::stdout();
    match format {
        Format::Csv => {
            // Fields per RFC 4180: a name holding a comma or a quote is quoted.
            let fields: Vec<_> = names.iter().map(|n| csv_field(n)).collect();
            writeln!(out, "frame,joint,x,y,z")?;
            for f in range {
                let pos = world_positions(&motion.skeleton, motion.clip.pose(f).view());
                for (name, p) in fields.iter().zip(pos) {
                    // `+ 0.0` turns -0 into 0 so the text does not vary with the sign of zero.
                    let p = p + 0.0;
                    writeln!(out, "{f},{name},{},{},{}", p.x, p.y, p.z)?;
                }
            }
        }
        Format::Json => {
            let frames = range
                .map(|f| JsonFrame {
                    frame: f,
                    positions: world_positions(&motion.skeleton, motion.clip.pose(f).view())
                        .iter()
                        .map(|p| (*p + 0.0).to_array())
                        .collect(),
                })
                .collect();
            let doc = JsonOut {
                points: names,
                frame_time_secs: motion.clip.frame_time_secs(),
                frames,
            };
            serde_json::to_writer(&mut out, &doc).map_err(std::io::Error::from)?;
            writeln!(out)?;
        }
    }
    out.finish()
}
