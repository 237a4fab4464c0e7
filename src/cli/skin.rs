//! `kaiten skin`: the twist rig skinned by each method, its volume and smallest section.

use anyhow::{Context, bail};
use kaiten::anim::skin::Method;
use kaiten::anim::skin::rig::{self, TwistMeasure};
use serde::Serialize;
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

Examples:
  kaiten skin --twist 180
  kaiten skin --method lbs --twist 90 --bend 45 --json")]
pub struct Args {
    /// The rig to skin (only the built-in twist rig).
    #[arg(long, value_enum, default_value = "twist")]
    pub rig: RigName,
    /// Which method: lbs, dqs, qexp, alexa or all.
    #[arg(long, default_value = "all", value_parser = parse_method)]
    pub method: MethodChoice,
    /// Twist of bone 1 about its own axis, in degrees (-360 to 360).
    #[arg(long, default_value_t = 180.0, allow_hyphen_values = true)]
    pub twist: f64,
    /// Bend of bone 1 about +X at joint 1, in degrees (-360 to 360).
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub bend: f64,
    /// Vertices around each ring (at least 64).
    #[arg(long, default_value_t = rig::SEGMENTS)]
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
    for (name, v) in [("--twist", args.twist), ("--bend", args.bend)] {
        if !(v.is_finite() && v.abs() <= 360.0) {
            bail!("{name} {v}: expected degrees from -360 to 360");
        }
    }
    if !(64..=4096).contains(&args.segments) {
        bail!("--segments {}: expected 64 to 4096", args.segments);
    }
    let RigName::Twist = args.rig;
    let methods: Vec<Method> = match args.method {
        MethodChoice::All => Method::ALL.to_vec(),
        MethodChoice::One(m) => vec![m],
    };
    let twist_rig = rig::twist_rig(args.segments);
    let rest = rig::volume(&twist_rig.rest, &twist_rig.triangles)
        .context("the twist rig's rest volume")?;
    let (twist, bend) = (args.twist.to_radians(), args.bend.to_radians());
    let results: Vec<TwistMeasure> = methods
        .into_iter()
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
        println!("{}", serde_json::json!({ "results": rows }));
    } else {
        println!(
            "twist rig: twist {} deg, bend {} deg, {} vertices",
            args.twist,
            args.bend,
            twist_rig.rest.len()
        );
        println!(
            "{:<8} {:>14} {:>18}",
            "method", "volume_ratio", "min_section_ratio"
        );
        for r in &results {
            println!(
                "{:<8} {:>14.6} {:>18.6}",
                r.method.id(),
                r.volume_ratio,
                r.min_section_ratio
            );
        }
    }
    Ok(ExitCode::SUCCESS)
}
