//! `kaiten skin`: the twist rig, or a mesh on a mocap skeleton, skinned by each method, its
//! volume and smallest section.

use anyhow::{Context, bail};
use glam::DVec3;
use kaiten::anim::skin::Method;
use kaiten::anim::skin::body::pose_transforms;
use kaiten::anim::skin::mesh::OnSkeleton;
use kaiten::anim::skin::rig::{self, TwistMeasure};
use kaiten::mocap::{self, Motion};
use serde::Serialize;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// Arguments of `kaiten skin`.
#[derive(clap::Args, Debug)]
#[command(after_help = "\
The twist rig: a cylinder of radius 1 and length 4 along +Y, a ring of 64 vertices every 0.01
in y; joint 0 at the origin, joint 1 at (0, 2, 0); bone 1 twisted by --twist about +Y, then
bent by --bend about +X, at joint 1; a vertex at height y follows joint 1 with weight
w = clamp(y - 1.5, 0, 1) and joint 0 with 1 - w.

volume_ratio: the skinned mesh's volume over its rest volume. min_section_ratio: the smallest
distance of a ring vertex from the posed bones over the rest radius (linear blend skinning at
180 degrees of twist: 0, the candy wrapper).

Methods: lbs (weighted sum of the joint matrices), dqs (dual quaternions, Kavan et al. 2008),
qexp (the talk's q1 exp(sum a_i log(q1^-1 q_i)), translations about the joints), alexa
(exp(sum w_i log M_i), Alexa 2002; its logarithm jumps at a half turn: compare --twist 179
and 181).

--bvh FILE.bvh: the clip's frames (--frames A:B, default all) skin the body built round its
skeleton (a capsule per bone, their smooth union), or with --mesh FILE.obj your own mesh, in the
skeleton's rest pose and units, weighted to the nearest bones. Per method: volume_ratio, the
frame's skinned volume over the rest volume farthest from 1 (null when the mesh is not closed),
and min_section_ratio, the smallest distance of a vertex from its nearest posed bone over its
rest distance (vertices nearer a bone than half the median left out), each with its frame.

Examples:
  kaiten skin --twist 180
  kaiten skin --method lbs --twist 90 --bend 45 --json
  kaiten skin --bvh dance.bvh --frames 0:200
  kaiten skin --mesh character.obj --bvh dance.bvh --method dqs --json")]
pub struct Args {
    /// The rig to skin (only the built-in twist rig; see --bvh for a mocap skeleton).
    #[arg(long, value_enum, default_value = "twist", conflicts_with = "bvh")]
    pub rig: RigName,
    /// A mesh (OBJ) in the --bvh skeleton's rest pose and units, to skin instead of the body
    /// built round the skeleton.
    #[arg(long, value_name = "FILE.obj", requires = "bvh")]
    pub mesh: Option<PathBuf>,
    /// A BVH clip whose frames skin the mesh (or the body built round its skeleton).
    #[arg(long, value_name = "FILE.bvh")]
    pub bvh: Option<PathBuf>,
    /// With --bvh: the frames to skin, A:B (0-based, half-open; default all).
    #[arg(long, requires = "bvh")]
    pub frames: Option<String>,
    /// Which method: lbs, dqs, qexp, alexa or all.
    #[arg(long, default_value = "all", value_parser = parse_method)]
    pub method: MethodChoice,
    /// Twist of bone 1 about its own axis, in degrees (-360 to 360).
    #[arg(
        long,
        default_value_t = 180.0,
        allow_hyphen_values = true,
        conflicts_with = "bvh"
    )]
    pub twist: f64,
    /// Bend of bone 1 about +X at joint 1, in degrees (-360 to 360).
    #[arg(
        long,
        default_value_t = 0.0,
        allow_hyphen_values = true,
        conflicts_with = "bvh"
    )]
    pub bend: f64,
    /// Vertices around each ring (at least 64).
    #[arg(long, default_value_t = rig::SEGMENTS, conflicts_with = "bvh")]
    pub segments: usize,
    /// Print `{"results": [{method, volume_ratio, min_section_ratio}]}` instead of a table.
    #[arg(long)]
    pub json: bool,
}

/// The rigs `kaiten skin` knows.
#[derive(Clone, Copy, Debug, clap::ValueEnum)]
pub enum RigName {
    /// The cylinder on two joints described below.
    Twist,
}

/// One method or all four.
#[derive(Clone, Copy, Debug)]
pub enum MethodChoice {
    /// Every method, in the order lbs, dqs, qexp, alexa.
    All,
    /// One method.
    One(Method),
}

fn parse_method(s: &str) -> Result<MethodChoice, String> {
    if s == "all" {
        return Ok(MethodChoice::All);
    }
    Method::from_id(s)
        .map(MethodChoice::One)
        .ok_or_else(|| format!("--method {s:?}: expected lbs, dqs, qexp, alexa or all"))
}

#[derive(Serialize)]
struct JsonRow {
    method: &'static str,
    volume_ratio: f64,
    min_section_ratio: f64,
}

/// Runs `kaiten skin`.
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    let methods: Vec<Method> = match args.method {
        MethodChoice::All => Method::ALL.to_vec(),
        MethodChoice::One(m) => vec![m],
    };
    if let Some(bvh) = &args.bvh {
        return run_mocap(&args, bvh, &methods);
    }
    for (name, v) in [("--twist", args.twist), ("--bend", args.bend)] {
        if !(v.is_finite() && v.abs() <= 360.0) {
            bail!("{name} {v}: expected degrees from -360 to 360");
        }
    }
    if !(64..=4096).contains(&args.segments) {
        bail!("--segments {}: expected 64 to 4096", args.segments);
    }
    let RigName::Twist = args.rig;
    let twist_rig = rig::twist_rig(args.segments);
    let rest = rig::volume(&twist_rig.rest, &twist_rig.triangles)
        .context("the twist rig's rest volume")?;
    let (twist, bend) = (args.twist.to_radians(), args.bend.to_radians());
    let results: Vec<TwistMeasure> = methods
        .iter()
        .copied()
        .map(|m| {
            rig::measure_twist(&twist_rig, rest, m, twist, bend)
                .with_context(|| format!("skinning the twist rig by {}", m.id()))
        })
        .collect::<anyhow::Result<_>>()?;
    if args.json {
        let rows: Vec<JsonRow> = results
            .iter()
            .map(|r| JsonRow {
                method: r.method.id(),
                volume_ratio: r.volume_ratio,
                min_section_ratio: r.min_section_ratio,
            })
            .collect();
        super::out::line(format_args!("{}", serde_json::json!({ "results": rows })))?;
    } else {
        super::out::line(format_args!(
            "twist rig: twist {} deg, bend {} deg, {} vertices",
            args.twist,
            args.bend,
            twist_rig.rest.len()
        ))?;
        super::out::line(format_args!(
            "{:<8} {:>14} {:>18}",
            "method", "volume_ratio", "min_section_ratio"
        ))?;
        for r in &results {
            super::out::line(format_args!(
                "{:<8} {:>14.6} {:>18.6}",
                r.method.id(),
                r.volume_ratio,
                r.min_section_ratio
            ))?;
        }
    }
    Ok(ExitCode::SUCCESS)
}

/// One method's worst frames on a mocap clip.
#[derive(Serialize)]
struct MocapRow {
    method: &'static str,
    volume_ratio: Option<f64>,
    volume_frame: Option<usize>,
    min_section_ratio: f64,
    section_frame: usize,
}

/// `kaiten skin --bvh`: the clip's frames skin the body (or `--mesh`) by each method.
fn run_mocap(args: &Args, bvh: &Path, methods: &[Method]) -> anyhow::Result<ExitCode> {
    let motion: Motion = mocap::load(bvh, None)?;
    let frames = super::motion::parse_frames(args.frames.as_deref(), motion.clip.frame_count())?;
    let on = match &args.mesh {
        None => OnSkeleton::body(&motion.skeleton),
        Some(path) => fit_mesh(path, bvh, &motion)?,
    };
    let mut rows: Vec<MocapRow> = methods
        .iter()
        .map(|m| MocapRow {
            method: m.id(),
            volume_ratio: None,
            volume_frame: None,
            min_section_ratio: f64::INFINITY,
            section_frame: frames.start,
        })
        .collect();
    for frame in frames.clone() {
        let xforms = pose_transforms(&motion.skeleton, motion.clip.frame(frame));
        for (row, m) in rows.iter_mut().zip(methods) {
            let r = on
                .measure(*m, &xforms)
                .with_context(|| format!("{}: frame {frame} by {}", bvh.display(), m.id()))?;
            if let Some(v) = r.volume_ratio
                && row
                    .volume_ratio
                    .is_none_or(|w| (v - 1.0).abs() > (w - 1.0).abs())
            {
                row.volume_ratio = Some(v);
                row.volume_frame = Some(frame);
            }
            if r.min_section_ratio < row.min_section_ratio {
                row.min_section_ratio = r.min_section_ratio;
                row.section_frame = frame;
            }
        }
    }
    if let (Some(path), Err(e)) = (&args.mesh, &on.rest_volume) {
        kaiten::files::stderr_line(format_args!(
            "{}: no volume ({e}); volume_ratio is null",
            path.display()
        ));
    }
    if args.json {
        super::out::line(format_args!("{}", serde_json::json!({ "results": rows })))?;
        return Ok(ExitCode::SUCCESS);
    }
    super::out::line(format_args!(
        "{} on {}: frames {}..{}, {} vertices",
        args.mesh
            .as_ref()
            .map_or("the built body".to_string(), |p| p.display().to_string()),
        bvh.display(),
        frames.start,
        frames.end,
        on.rest.len()
    ))?;
    super::out::line(format_args!(
        "{:<8} {:>14} {:>7} {:>18} {:>7}",
        "method", "volume_ratio", "frame", "min_section_ratio", "frame"
    ))?;
    for r in &rows {
        let (v, vf) = match (r.volume_ratio, r.volume_frame) {
            (Some(v), Some(f)) => (format!("{v:.6}"), f.to_string()),
            _ => ("-".to_string(), "-".to_string()),
        };
        super::out::line(format_args!(
            "{:<8} {:>14} {:>7} {:>18.6} {:>7}",
            r.method, v, vf, r.min_section_ratio, r.section_frame
        ))?;
    }
    Ok(ExitCode::SUCCESS)
}

/// The OBJ at `path` weighted to the skeleton of `motion`; an error when it does not lie round
/// the skeleton's rest pose (another pose, place or unit).
fn fit_mesh(path: &Path, bvh: &Path, motion: &Motion) -> anyhow::Result<OnSkeleton> {
    let mesh = kaiten::mesh::load_obj_unscaled(path)?;
    let rest: Vec<DVec3> = mesh
        .positions
        .iter()
        .map(|p| glam::Vec3::from(*p).as_dvec3())
        .collect();
    let triangles = mesh
        .indices
        .chunks_exact(3)
        .map(|t| [t[0], t[1], t[2]])
        .collect();
    let on = OnSkeleton::fit(&motion.skeleton, rest, triangles);
    let height = f64::from(motion.skeleton.body_height());
    let far = on.farthest_from_bones();
    if far > FARTHEST_PER_HEIGHT * height {
        bail!(
            "{}: a vertex lies {far:.3} from the nearest bone of {} (the skeleton is {height:.3} \
             tall): the mesh must be in the skeleton's rest pose, place and units",
            path.display(),
            bvh.display()
        );
    }
    Ok(on)
}

/// How far (over the skeleton's height) a mesh's vertex may lie from its nearest bone.
const FARTHEST_PER_HEIGHT: f64 = 0.5;
