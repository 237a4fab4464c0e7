//! `kaiten codec`: encode a clip under an error budget in ACL's metric in one or all four
//! spaces, measure the decoded clip, compare with ACL 2.1 on the same file; save, load and
//! write the decoded clip as BVH.

use super::smooth::{ClipArgs, ClipInfo};
use anyhow::{Context, bail};
use kaiten::anim::measure::Posed;
use kaiten::codec::{self, AclFigure, Breakdown, CodecSpace, Decoder, Parts, Settings, file};
use kaiten::mocap::{Clip, Motion, Wrap};
use serde::Serialize;
use std::io::Write as _;
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

/// A codec space on the command line.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum SpaceArg {
    /// Rotation vectors, unwrapped over time.
    Expmap,
    /// Quaternion x, y, z (w >= 0 dropped, as ACL stores rotations).
    Quat,
    /// Euler angles in each joint's channel order, unwrapped over time.
    Euler,
    /// Euler angles as extracted frame by frame (wrapping at +-180 degrees).
    EulerRaw,
    /// All four.
    All,
}

/// Arguments of `kaiten codec`.
#[derive(clap::Args, Debug)]
#[command(after_help = "\
Encodes the clip's joint rotations (and root translation) under an error budget in ACL's
metric: three virtual vertices --shell-cm from each joint along its axes, the largest distance
between the raw and the decoded clip's vertices over every joint and frame, measured through
the hierarchy. bytes counts everything needed to decode the motion given the skeleton, as ACL
counts (no names). The errors are measured by FK of the decoded clip; encode MB/s is ACL's raw
size (10 f32 per joint per frame) over the encode time; decode_pose_us is one whole pose at a
time t between frames, beside sampling the raw clip. On the three shared clips ACL 2.1's own
result on the same file is shown beside.

Examples:
  kaiten codec ../shared/data/mocap/cmu_05_06_dance.bvh
  kaiten codec ../shared/data/mocap/cmu_60_05_salsa_daz_scaled.bvh --cm-per-unit 100 --json
  kaiten codec FILE.bvh --space expmap --save clip.kac --out decoded.bvh
  kaiten codec --load clip.kac --out decoded.bvh")]
pub struct Args {
    #[command(flatten)]
    pub clip: ClipArgs,
    /// Space rotations are stored in.
    #[arg(long, value_enum, default_value = "all")]
    pub space: SpaceArg,
    /// Error budget: the largest virtual-vertex error allowed (cm).
    #[arg(
        long,
        value_name = "CM",
        default_value_t = 0.01,
        allow_negative_numbers = true
    )]
    pub precision_cm: f64,
    /// Distance of the virtual vertices from each joint (cm).
    #[arg(
        long,
        value_name = "CM",
        default_value_t = 3.0,
        allow_negative_numbers = true
    )]
    pub shell_cm: f64,
    /// Print JSON ({"results": [...]}) instead of a table.
    #[arg(long)]
    pub json: bool,
    /// Write the decoded clip as BVH in the file's channel order (needs one --space).
    #[arg(long, value_name = "DECODED.bvh")]
    pub out: Option<PathBuf>,
    /// Write the compressed clip and its skeleton to a .kac file (needs one --space).
    #[arg(long, value_name = "OUT.kac")]
    pub save: Option<PathBuf>,
    /// Read a .kac file instead of encoding a motion (then --out writes its decoded clip).
    #[arg(long, value_name = "IN.kac", conflicts_with_all = ["file", "asf", "builtin", "save"])]
    pub load: Option<PathBuf>,
    /// Frames per segment (1 to 255), for measuring what segments pay.
    #[arg(long, value_name = "N", default_value_t = 16, hide_short_help = true,
          value_parser = super::whole_number(1, 255, "a number of frames"))]
    pub segment_frames: usize,
    /// Quantise keys in the clip's range only (no per-segment ranges).
    #[arg(long, hide_short_help = true)]
    pub no_segment_ranges: bool,
    /// One bit rate for a track's three components (none narrower for a narrower range).
    #[arg(long, hide_short_help = true)]
    pub no_component_bits: bool,
    /// Keep every frame as a key (no key reduction).
    #[arg(long, hide_short_help = true)]
    pub no_key_reduction: bool,
    /// Store every rotation track as animated (no constant or default detection).
    #[arg(long, hide_short_help = true)]
    pub no_constant_tracks: bool,
    /// Skip the greedy pass that lowers each track's bit rate after the shared scale.
    #[arg(long, hide_short_help = true)]
    pub no_refine: bool,
}

/// One space's result.
#[derive(Serialize)]
struct Row {
    space: CodecSpace,
    bytes: usize,
    max_error_cm: f64,
    p99_error_cm: f64,
    encoder_max_cm: f64,
    encode_ms: f64,
    encode_mb_per_s: f64,
    decode_pose_us: f64,
    raw_sample_us: f64,
    ratio_acl_raw: f64,
    breakdown: Breakdown,
}

#[derive(Serialize)]
struct JsonOut<'a> {
    #[serde(flatten)]
    clip: &'a ClipInfo,
    precision_cm: f64,
    shell_cm: f64,
    acl_raw_bytes: usize,
    results: Vec<Row>,
    acl: Option<&'static AclFigure>,
}

/// Runs `kaiten codec`.
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    if let Some(path) = &args.load {
        return run_load(&args, path);
    }
    let (motion, info) = args.clip.load()?;
    let spaces: Vec<CodecSpace> = match args.space {
        SpaceArg::All => CodecSpace::ALL.to_vec(),
        SpaceArg::Expmap => vec![CodecSpace::Expmap],
        SpaceArg::Quat => vec![CodecSpace::Quat],
        SpaceArg::Euler => vec![CodecSpace::Euler],
        SpaceArg::EulerRaw => vec![CodecSpace::EulerRaw],
    };
    if spaces.len() > 1 && (args.out.is_some() || args.save.is_some()) {
        bail!("--out and --save need one space: add --space expmap, quat, euler or euler-raw");
    }
    let parts = Parts {
        segment_frames: args.segment_frames,
        segment_ranges: !args.no_segment_ranges,
        component_bits: !args.no_component_bits,
        key_reduction: !args.no_key_reduction,
        constant_tracks: !args.no_constant_tracks,
        refine: !args.no_refine,
    };
    let (skeleton, clip) = (&motion.skeleton, &motion.clip);
    let raw = Posed::new(skeleton, clip);
    let acl_raw = codec::acl_raw_bytes(clip.frame_count(), clip.joint_count());
    let raw_sample_us = time_poses(clip.duration_secs(), |t| {
        std::hint::black_box(clip.sample(t, Wrap::Clamp));
    });
    let mut rows = Vec::new();
    let mut last = None;
    for &space in &spaces {
        let settings = Settings {
            space,
            precision_cm: args.precision_cm,
            shell_cm: args.shell_cm,
            cm_per_unit: args.clip.cm_per_unit,
            parts,
        };
        let start = Instant::now();
        let encoded = codec::encode(skeleton, clip, &settings)?;
        let encode_s = start.elapsed().as_secs_f64();
        let decoder = Decoder::new(&encoded.bytes, skeleton)?;
        let decoded = decoder.to_clip(skeleton)?;
        let err = raw.virtual_vertex_error(
            &Posed::new(skeleton, &decoded),
            args.shell_cm,
            args.clip.cm_per_unit,
        );
        let decode_pose_us = time_poses(clip.duration_secs(), |t| {
            std::hint::black_box(decoder.sample(t, Wrap::Clamp));
        });
        rows.push(Row {
            space,
            bytes: encoded.bytes.len(),
            max_error_cm: err.max_cm,
            p99_error_cm: err.p99_cm,
            encoder_max_cm: encoded.encoder_max_cm,
            encode_ms: encode_s * 1e3,
            encode_mb_per_s: acl_raw as f64 / encode_s / 1e6,
            decode_pose_us,
            raw_sample_us,
            ratio_acl_raw: acl_raw as f64 / encoded.bytes.len() as f64,
            breakdown: encoded.breakdown,
        });
        last = Some((encoded, decoded));
    }
    if let (Some((encoded, decoded)), true) = (last, args.out.is_some() || args.save.is_some()) {
        if let Some(path) = &args.save {
            file::save(path, skeleton, &encoded.bytes)?;
        }
        if let Some(path) = &args.out {
            write_decoded(path, skeleton.clone(), decoded)?;
        }
    }
    let full_clip = info.frames == acl_frames(&args).unwrap_or(usize::MAX);
    let acl = args
        .clip
        .source
        .file
        .as_deref()
        .and_then(|p| p.file_name())
        .and_then(|n| codec::acl_figure(&n.to_string_lossy()))
        .filter(|a| full_clip && (a.cm_per_unit - args.clip.cm_per_unit).abs() < 1e-3);
    let mut out = super::out::stdout();
    if args.json {
        let doc = JsonOut {
            clip: &info,
            precision_cm: args.precision_cm,
            shell_cm: args.shell_cm,
            acl_raw_bytes: acl_raw,
            results: rows,
            acl,
        };
        writeln!(out, "{}", serde_json::to_string_pretty(&doc)?)?;
        out.finish()?;
        return Ok(ExitCode::SUCCESS);
    }
    writeln!(out, "{}", info.headline())?;
    writeln!(
        out,
        "budget {} cm at virtual vertices {} cm out; ACL-counted raw size {acl_raw} bytes",
        args.precision_cm, args.shell_cm
    )?;
    writeln!(
        out,
        "{:<10} {:>9} {:>8} {:>12} {:>12} {:>10} {:>8} {:>10} {:>10}",
        "space",
        "bytes",
        "ratio",
        "max err cm",
        "p99 err cm",
        "encode ms",
        "MB/s",
        "pose us",
        "raw us"
    )?;
    for r in &rows {
        writeln!(
            out,
            "{:<10} {:>9} {:>7.2}:1 {:>12.5} {:>12.5} {:>10.1} {:>8.1} {:>10.3} {:>10.3}",
            r.space.name(),
            r.bytes,
            r.ratio_acl_raw,
            r.max_error_cm,
            r.p99_error_cm,
            r.encode_ms,
            r.encode_mb_per_s,
            r.decode_pose_us,
            r.raw_sample_us
        )?;
    }
    if let Some(best) = rows.iter().min_by_key(|r| r.bytes) {
        let next = rows
            .iter()
            .filter(|r| r.space != best.space)
            .min_by_key(|r| r.bytes);
        match next {
            Some(n) => writeln!(
                out,
                "smallest: {} ({} bytes; next {} at {} bytes, {:.2}x)",
                best.space.name(),
                best.bytes,
                n.space.name(),
                n.bytes,
                n.bytes as f64 / best.bytes as f64
            )?,
            None => writeln!(out, "{}: {} bytes", best.space.name(), best.bytes)?,
        }
        if let Some(a) = acl {
            writeln!(
                out,
                "ACL 2.1 (measured on this file, its default level): {} bytes at {:.4} cm max \
                 (p99 {:.4} cm); {}: {:.3}x ACL's bytes ({})",
                a.compressed_bytes,
                a.max_error_cm,
                a.p99_error_cm,
                best.space.name(),
                best.bytes as f64 / a.compressed_bytes as f64,
                if best.bytes <= a.compressed_bytes {
                    "fewer or equal"
                } else {
                    "more"
                }
            )?;
        }
    }
    out.finish()?;
    Ok(ExitCode::SUCCESS)
}

/// The frame count of ACL's clip for this file, if it is one of the three.
fn acl_frames(args: &Args) -> Option<usize> {
    let name = args
        .clip
        .source
        .file
        .as_deref()?
        .file_name()?
        .to_string_lossy();
    codec::acl_figure(&name).map(|a| a.frames)
}

/// Mean microseconds per call of `sample` over 4096 times spread over the clip, none on a
/// frame (golden-ratio steps), after one warm-up pass.
fn time_poses(duration: f32, mut sample: impl FnMut(f32)) -> f64 {
    const N: usize = 4096;
    let times: Vec<f32> = (0..N)
        .map(|k| ((k as f64 * 0.618_033_988_75).fract() as f32) * duration)
        .collect();
    for &t in &times {
        sample(t);
    }
    let start = Instant::now();
    for &t in &times {
        sample(t);
    }
    start.elapsed().as_secs_f64() * 1e6 / N as f64
}

fn write_decoded(
    path: &std::path::Path,
    skeleton: kaiten::mocap::Skeleton,
    clip: Clip,
) -> anyhow::Result<()> {
    let text = codec::bvh_out::write_bvh(&Motion { skeleton, clip })?;
    kaiten::files::write_whole(path, text.as_bytes())
        .with_context(|| format!("writing {}", path.display()))
}

fn run_load(args: &Args, path: &std::path::Path) -> anyhow::Result<ExitCode> {
    let kac = file::load(path)?;
    let d = &kac.decoder;
    let mut out = super::out::stdout();
    if args.json {
        #[derive(Serialize)]
        struct Loaded {
            file: String,
            space: CodecSpace,
            frames: usize,
            joints: usize,
            bytes: usize,
            file_bytes: u64,
        }
        let doc = Loaded {
            file: path.display().to_string(),
            space: d.space(),
            frames: d.frame_count(),
            joints: d.joint_count(),
            bytes: d.stream_bytes(),
            file_bytes: std::fs::metadata(path).map(|m| m.len()).unwrap_or(0),
        };
        writeln!(out, "{}", serde_json::to_string_pretty(&doc)?)?;
    } else {
        writeln!(
            out,
            "{}: {}, {} frames of {} joints, {} bytes of stream",
            path.display(),
            d.space().name(),
            d.frame_count(),
            d.joint_count(),
            d.stream_bytes()
        )?;
    }
    if let Some(target) = &args.out {
        let clip = d.to_clip(&kac.skeleton)?;
        write_decoded(target, kac.skeleton.clone(), clip)?;
    }
    out.finish()?;
    Ok(ExitCode::SUCCESS)
}
