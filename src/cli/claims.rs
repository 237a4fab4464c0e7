//! `kaiten claims`: every claim of the talk measured on a clip, with a verdict
//! ([`kaiten::claims`]).

use super::smooth::ClipArgs;
use kaiten::claims::{self, ClaimRow, FigureKind, Options};
use kaiten::readout::Value;
use std::io::Write;
use std::process::ExitCode;

/// Arguments of `kaiten claims`.
#[derive(clap::Args, Debug)]
#[command(after_help = "\
One row per claim of the talk: the claim, what was measured (this clip, or a demo's fixed
example), the figures with units, the thresholds the verdict is read against, the verdict
(holds, conditional, does-not-hold) and one line saying why or when. Figures of kind
channel-order depend on the Euler channel order the clip is stored in; timing figures differ
run to run (--no-timing leaves them out, so the output is the same on every machine).

Examples:
  kaiten claims --builtin dance
  kaiten claims ../shared/data/mocap/cmu_01_01_jumps.bvh --json
  kaiten claims ../shared/data/mocap/cmu_01_01.amc --asf ../shared/data/mocap/cmu_01.asf --no-timing")]
pub struct Args {
    #[command(flatten)]
    pub clip: ClipArgs,
    /// Leave out the FK timing (the only wall-clock figure).
    #[arg(long)]
    pub no_timing: bool,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
}

/// Runs `kaiten claims`.
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    let (motion, info) = args.clip.load()?;
    super::budget::claims(motion.clip.frame_count(), motion.skeleton.joint_count())?;
    let options = Options {
        cm_per_unit: args.clip.cm_per_unit,
        timings: !args.no_timing,
    };
    let bar = super::out::progress(claims::ROWS, "claims");
    let rows = claims::check_each(&motion, &options, &mut |row| {
        bar.set_message(row.id);
        bar.inc(1);
    });
    bar.finish_and_clear();
    let mut out = super::out::stdout();
    if args.json {
        let doc = serde_json::json!({
            "source": info.source,
            "cm_per_unit": info.cm_per_unit,
            "claims": rows.iter().map(ClaimRow::to_json).collect::<Vec<_>>(),
        });
        writeln!(out, "{}", serde_json::to_string_pretty(&doc)?)?;
        out.finish()?;
        return Ok(ExitCode::SUCCESS);
    }
    writeln!(out, "{}", info.headline())?;
    for row in &rows {
        print_row(&mut out, row)?;
    }
    out.finish()?;
    Ok(ExitCode::SUCCESS)
}

/// One row as a block of text.
fn print_row(out: &mut impl Write, row: &ClaimRow) -> std::io::Result<()> {
    let shown = |value: f64, unit: &'static str| Value::Quantity { value, unit }.display();
    writeln!(out)?;
    writeln!(out, "{}  [{}]", row.id, row.verdict.id())?;
    writeln!(out, "  {}", row.claim.get())?;
    writeln!(out, "  on: {}", row.input)?;
    for f in &row.figures {
        let note = match f.kind {
            FigureKind::Quantity => "",
            FigureKind::ChannelOrder => "  (channel order)",
            FigureKind::Timing => "  (timing)",
        };
        writeln!(out, "    {:<72} {:>12}{note}", f.name.get(), f.display())?;
    }
    let thresholds: Vec<String> = row
        .thresholds
        .iter()
        .map(|t| format!("{} {}", t.name.get(), shown(t.value, t.unit)))
        .collect();
    if !thresholds.is_empty() {
        writeln!(out, "  thresholds: {}", thresholds.join("; "))?;
    }
    if let Some(s) = &row.sweep
        && let Some(x) = s.crossover
    {
        writeln!(out, "  crossover: {} {}", s.x.get(), shown(x, s.x_unit))?;
    }
    writeln!(out, "  {}: {}", row.verdict.text().get(), row.why.get())
}
