//! `kaiten talk`: the talk as data, every entry in its order with the claims it shows, their
//! verdicts on the clip it opens with, its title card and its speaker notes
//! ([`kaiten::demos::talk`], what the window, the presenter's window, `kaiten shot` and
//! `kaiten record` show).

use kaiten::demos::REGISTRY;
use kaiten::demos::talk;
use kaiten::text::Lang;
use std::io::Write as _;
use std::process::ExitCode;

/// Arguments of `kaiten talk`.
#[derive(clap::Args, Debug)]
#[command(after_help = "\
Prints {\"entries\": [...]} in talk order; each entry is
{id, kind: \"screen\"|\"demo\", minutes, title, claims: [claim ids], card, notes}. A demo's card is
{text, clip, verdict, verdicts: {claim id: verdict}, condition}: the talk's sentence, the
built-in clip the demo opens with (dance, walk or jump), the weakest verdict of its claims,
each claim's verdict as `kaiten claims --builtin CLIP` gives it, and the claims engine's line
on when the claims that do not simply hold do (null when all hold). A screen's card is null;
the conclusion's claims are those its suggested-use rows rest on. The notes lead with the
verdicts that are not \"holds\", then the presenter's own notes.

Examples:
  kaiten talk --json
  kaiten talk --json --lang ja --no-timing")]
pub struct Args {
    /// Print JSON (the only output there is; the flag says so in scripts).
    #[arg(long, required = true)]
    pub json: bool,
    /// Language of the titles, cards and notes: en or ja.
    #[arg(long, value_name = "en|ja", default_value = "en", value_parser = parse_lang)]
    pub lang: Lang,
    /// Leave out the FK timing (its verdict then says it was not timed, as
    /// `kaiten claims --no-timing` does), so the output is the same on every machine.
    #[arg(long)]
    pub no_timing: bool,
}

fn parse_lang(s: &str) -> Result<Lang, String> {
    Lang::parse(s)
}

/// Runs `kaiten talk`.
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    let measured = talk::measure(REGISTRY, !args.no_timing);
    let doc = talk::to_json(REGISTRY, &measured, args.lang);
    let mut out = super::out::stdout();
    writeln!(out, "{}", serde_json::to_string_pretty(&doc)?)?;
    out.finish()?;
    Ok(ExitCode::SUCCESS)
}
