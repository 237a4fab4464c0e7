//! `kaiten ik`: one Jacobian IK solve from a frame of a motion toward joint targets; prints the
//! residual per effector, iterations, time, the residual after each iteration and the solved
//! world positions of every joint and End Site. The demo's readouts come from the same
//! [`Solver::solve`].

use crate::cli::motion::MotionArgs;
use anyhow::{Context, bail};
use glam::DVec3;
use kaiten::anim::fk::world_positions;
use kaiten::anim::ik::{
    Chain, Effector, MAX_COORDINATE, MAX_EFFECTORS, MAX_ITERATIONS, Method, Param, Settings,
    Solution, Solver, gimbal_trap, millimetre, pose_ref,
};
use kaiten::mocap::{Pose, Skeleton};
use serde::Serialize;
use std::io::Write;
use std::process::ExitCode;

/// Arguments of `kaiten ik`.
#[derive(clap::Args, Debug)]
#[command(after_help = "\
Lengths are in the file's own units (CMU files and the built-in skeleton: about 26 units for a
1.7 m person, so 1 mm = body height / 1700 units; the output states it). The root's translation
never moves; with no --root every joint may rotate except the --pin ones.

Limits: at most 256 --target (MAX_EFFECTORS), --max-iterations 0 to 10000 (MAX_ITERATIONS), target
coordinates within +-1e12 units (MAX_COORDINATE); --lambda > 0 and --tolerance >= 0, finite.

Examples:
  kaiten ik --builtin dance --frame 300 --target LeftHand=12,20,3 --param expmap
  kaiten ik ../shared/data/mocap/cmu_01_01_jumps.bvh --frame 100 \\
      --target LeftHand=10,22,5 --target RightHand=-10,22,5 --root LowerBack --param euler --json
  kaiten ik --trap --param euler      # the gimbal trap: Euler stalls
  kaiten ik --trap --param expmap     # ... expmap converges")]
pub struct Args {
    #[command(flatten)]
    pub source: MotionArgs,
    /// Start from this frame (0-based).
    #[arg(long, default_value_t = 0, allow_negative_numbers = true,
          value_parser = super::whole_number(0, usize::MAX, "a frame index"))]
    pub frame: usize,
    /// A position goal JOINT=x,y,z (a joint or End Site name, world coordinates, each within
    /// +-1e12). Repeat for several effectors, at most 256.
    #[arg(
        long = "target",
        value_name = "JOINT=x,y,z",
        required_unless_present = "trap"
    )]
    pub targets: Vec<String>,
    /// Pose parameterisation: euler, expmap, incremental or axis-angle.
    #[arg(long, default_value = "expmap")]
    pub param: Param,
    /// DLS damping λ in skeleton units, finite and > 0 (default 0.02 × body height; Buss's 0.6
    /// scaled is 0.1 ×).
    #[arg(long, allow_negative_numbers = true)]
    pub lambda: Option<f64>,
    /// Selectively damped least squares (Buss & Kim) instead of DLS.
    #[arg(long, conflicts_with = "lambda")]
    pub sdls: bool,
    /// Chain root: only the joints from ROOT down to each effector move (e.g. LowerBack).
    #[arg(long, value_name = "JOINT")]
    pub root: Option<String>,
    /// A joint that must not rotate (repeatable).
    #[arg(long = "pin", value_name = "JOINT")]
    pub pins: Vec<String>,
    /// Iteration budget, 0 to 10000.
    #[arg(long, default_value_t = 100, allow_negative_numbers = true,
          value_parser = super::whole_number(0, MAX_ITERATIONS, "an iteration budget"))]
    pub max_iterations: usize,
    /// Convergence tolerance in skeleton units, finite and >= 0 (default 0.1 mm of a 1.7 m
    /// person).
    #[arg(long, allow_negative_numbers = true)]
    pub tolerance: Option<f64>,
    /// One JSON document instead of text.
    #[arg(long)]
    pub json: bool,
    /// Solve the gimbal-trap preset (rest pose, left shoulder at Euler middle angle 90°, hand
    /// target along the lost axis) instead of --target.
    #[arg(long, conflicts_with_all = ["targets", "root", "pins"])]
    pub trap: bool,
}

/// Parses `JOINT=x,y,z`.
fn parse_target(skel: &Skeleton, spec: &str) -> anyhow::Result<(String, Effector)> {
    let (name, xyz) = spec
        .split_once('=')
        .with_context(|| format!("--target {spec:?}: expected JOINT=x,y,z"))?;
    let v: Vec<f64> = xyz
        .split(',')
        .map(|s| s.trim().parse::<f64>())
        .collect::<Result<_, _>>()
        .with_context(|| format!("--target {spec:?}: x,y,z must be numbers"))?;
    let [x, y, z] = v[..] else {
        bail!("--target {spec:?}: expected three numbers x,y,z");
    };
    let target = DVec3::new(x, y, z);
    if !(target.is_finite() && target.abs().max_element() <= MAX_COORDINATE) {
        bail!("--target {spec:?}: coordinates must be finite and within ±{MAX_COORDINATE:e} units");
    }
    let effector = Effector::named(skel, name, target).with_context(|| {
        format!(
            "--target {spec:?}: no joint or End Site named {name:?} (names: {})",
            skel.point_names().join(", ")
        )
    })?;
    Ok((name.to_string(), effector))
}

fn joint(skel: &Skeleton, flag: &str, name: &str) -> anyhow::Result<usize> {
    skel.find(name).with_context(|| {
        format!(
            "{flag} {name:?}: no such joint (joints: {})",
            skel.point_names()[..skel.joint_count()].join(", ")
        )
    })
}

/// One effector's line of the report.
#[derive(Serialize)]
struct EffectorOut {
    name: String,
    target: [f64; 3],
    position: [f64; 3],
    residual: f64,
    residual_mm: f64,
}

#[derive(Serialize)]
struct JsonOut<'a> {
    param: &'a str,
    method: &'a str,
    lambda: Option<f64>,
    units_per_mm: f64,
    active_joints: usize,
    iterations: usize,
    converged: bool,
    time_us: f64,
    effectors: Vec<EffectorOut>,
    history: &'a [f64],
    points: Vec<&'a str>,
    positions: Vec<[f32; 3]>,
}

/// Runs `kaiten ik`.
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    let motion = args.source.load()?;
    let skel = &motion.skeleton;
    let mut settings = Settings::for_skeleton(skel, args.param);
    settings.max_iterations = args.max_iterations;
    if args.sdls {
        settings.method = Method::Sdls;
    }
    if let Some(lambda) = args.lambda {
        if !(lambda.is_finite() && lambda > 0.0) {
            bail!("--lambda {lambda}: must be a finite number > 0");
        }
        settings.method = Method::Dls { lambda };
    }
    if let Some(t) = args.tolerance {
        if !(t.is_finite() && t >= 0.0) {
            bail!("--tolerance {t}: must be a finite number >= 0");
        }
        settings.tolerance = t;
    }
    let (start, chain, named, note): (Pose, Chain, Vec<(String, Effector)>, Option<&str>) =
        if args.trap {
            let trap = gimbal_trap(skel)
                .context("--trap needs a CMU-style skeleton with joints LeftArm and LeftHand")?;
            let name = skel.joints[trap.effector.joint].name.clone();
            (
                trap.start,
                trap.chain,
                vec![(name, trap.effector)],
                Some(trap.explanation),
            )
        } else {
            let frames = motion.clip.frame_count();
            if args.frame >= frames {
                bail!(
                    "--frame {}: {} has {frames} frames (0..{})",
                    args.frame,
                    crate::cli::motion::describe(args.source.file.as_deref()),
                    frames - 1
                );
            }
            if args.targets.len() > MAX_EFFECTORS {
                bail!(
                    "--target given {} times: at most {MAX_EFFECTORS} targets per solve",
                    args.targets.len()
                );
            }
            let named = args
                .targets
                .iter()
                .map(|t| parse_target(skel, t))
                .collect::<anyhow::Result<Vec<_>>>()?;
            let pins = args
                .pins
                .iter()
                .map(|p| joint(skel, "--pin", p))
                .collect::<anyhow::Result<Vec<_>>>()?;
            let chain = match &args.root {
                None => Chain::whole_body(skel, &pins),
                Some(root) => {
                    let r = joint(skel, "--root", root)?;
                    let tips: Vec<usize> = named.iter().map(|(_, e)| e.joint).collect();
                    Chain::from_root(skel, r, &tips)
                        .with_context(|| format!("--root {root:?}"))?
                        .pinned(&pins)
                }
            };
            (motion.clip.frame(args.frame).to_pose(), chain, named, None)
        };
    let effectors: Vec<Effector> = named.iter().map(|(_, e)| *e).collect();
    let active = chain.active_joints().len();
    super::budget::ik(settings.max_iterations, effectors.len(), active)?;
    let solver = Solver::new(skel, chain, settings)?;
    let sol = solver.solve(pose_ref(&start), &effectors)?;
    write_report(skel, &args, &settings, active, &named, &sol, note)?;
    Ok(ExitCode::SUCCESS)
}

fn write_report(
    skel: &Skeleton,
    args: &Args,
    settings: &Settings,
    active: usize,
    named: &[(String, Effector)],
    sol: &Solution,
    note: Option<&str>,
) -> std::io::Result<()> {
    let mm = millimetre(skel);
    let positions = world_positions(skel, pose_ref(&sol.pose));
    // The reached points, from the solved pose (f32 FK, as the viewer draws it).
    let world = kaiten::anim::fk::world_transforms(skel, pose_ref(&sol.pose));
    let effectors: Vec<EffectorOut> = named
        .iter()
        .zip(&sol.residuals)
        .map(|((name, e), &r)| {
            let p = world[e.joint].transform_point(e.point.as_vec3());
            EffectorOut {
                name: name.clone(),
                target: e.target.to_array(),
                position: p.as_dvec3().to_array(),
                residual: r,
                residual_mm: r / mm,
            }
        })
        .collect();
    let (method, lambda) = match settings.method {
        Method::Dls { lambda } => ("dls", Some(lambda)),
        Method::Sdls => ("sdls", None),
    };
    let time_us = sol.elapsed_secs * 1e6;
    let mut out = super::out::stdout();
    if args.json {
        let doc = JsonOut {
            param: args.param.name(),
            method,
            lambda,
            units_per_mm: mm,
            active_joints: active,
            iterations: sol.iterations,
            converged: sol.converged,
            time_us,
            effectors,
            history: &sol.history,
            points: skel.point_names(),
            positions: positions.iter().map(|p| p.to_array()).collect(),
        };
        serde_json::to_writer(&mut out, &doc).map_err(std::io::Error::from)?;
        writeln!(out)?;
        return out.finish();
    }
    if let Some(note) = note {
        writeln!(out, "gimbal trap: {note}")?;
    }
    let damping = lambda.map_or("SDLS".to_string(), |l| format!("DLS, lambda {l:.4} units"));
    writeln!(
        out,
        "param {}, {damping}, {active} active joints; 1 mm (of a 1.7 m person) = {mm:.5} units",
        args.param
    )?;
    for e in &effectors {
        writeln!(
            out,
            "effector {}: target {:?} reached {:?} residual {:.6} units ({:.3} mm)",
            e.name, e.target, e.position, e.residual, e.residual_mm
        )?;
    }
    writeln!(
        out,
        "iterations {}, converged {}, time {time_us:.1} us",
        sol.iterations,
        if sol.converged { "yes" } else { "no" }
    )?;
    let history: Vec<String> = sol.history.iter().map(|r| format!("{r:.6}")).collect();
    writeln!(out, "residual per iteration: {}", history.join(" "))?;
    writeln!(out, "joint,x,y,z")?;
    for (name, p) in skel.point_names().iter().zip(&positions) {
        writeln!(
            out,
            "{},{},{},{}",
            super::out::csv_field(name),
            p.x,
            p.y,
            p.z
        )?;
    }
    out.finish()
}
