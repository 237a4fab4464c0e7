//! `kaiten convert`: a batch rotation calculator, one rotation per line, in f64 throughout.
//!
//! Every input line is turned into a unit quaternion (the pivot) and written in the requested
//! form. The tool converts *orientations*: turns beyond half a turn in a rotation vector or
//! axis-angle input are not kept (use the library's unwrapping for curves).

use anyhow::{Context, bail};
use kaiten::rotation::format::{Format, ParseFormatError};
use std::io::{BufRead, Read, Write};
use std::path::PathBuf;
use std::process::ExitCode;
use std::str::FromStr;

const EXAMPLES: &str = "\
Formats (numbers separated by spaces and/or commas; blank lines and lines starting with # are skipped):
  quat         x y z w            unit quaternion, scalar last (normalised on input; printed with w >= 0)
  matrix       m00 m01 ... m22    3x3 rotation matrix, row-major (must be orthonormal within 1e-6, det +1)
  euler:ORDER  a b c              Euler angles; ORDER as scipy: upper case intrinsic (ZXY), lower case extrinsic (zxy)
  axis-angle   ax ay az angle     axis (normalised on input) and angle
  rotvec       vx vy vz           rotation vector, axis * angle (scipy's rotvec)
  logquat      lx ly lz           the talk's quaternion log, axis * angle / 2 (half angle)
--degrees makes every angle degrees: Euler angles, the axis-angle angle, rotvec and logquat lengths.
Limits: every angle (Euler angles, the axis-angle angle, rotvec and logquat lengths) at most 1e6 rad
(5.7e7 degrees) in magnitude; matrix entries within +-2; quaternions and axes of any finite size are
scaled before they are normalised (1e300s work).
Output is full f64 precision. A bad line is reported on stderr with its line number, the other
lines are still converted, and the exit status is 1.

Examples:
  # A quarter turn about z, quaternion to Euler angles (intrinsic ZXY) in degrees:
  echo '0 0 0.7071067811865476 0.7071067811865476' | kaiten convert --from quat --to euler:ZXY --degrees
  # A BVH channel line 'Zrotation Xrotation Yrotation' of 30 45 60 degrees, as a quaternion:
  echo '30 45 60' | kaiten convert --from euler:ZXY --to quat --degrees
  # Every form at once:
  echo '0, 0, 1.5707963267948966' | kaiten convert --from rotvec --to all
  # A file of row-major matrices to rotation vectors:
  kaiten convert --from matrix --to rotvec rotations.txt";

/// Arguments of `kaiten convert`.
#[derive(clap::Args)]
#[command(
    long_about = "Converts rotations between representations, one rotation per input line, \
                  from FILE or standard input to standard output.",
    after_help = EXAMPLES
)]
pub struct Args {
    /// Input format: quat, matrix, euler:ORDER, axis-angle, rotvec, logquat.
    #[arg(long, value_name = "FORMAT")]
    from: Format,
    /// Output format: as --from, or `all` for every form (all 24 Euler conventions) on one line.
    #[arg(long, value_name = "FORMAT")]
    to: Target,
    /// Angles in degrees instead of radians, on input and output.
    #[arg(long)]
    degrees: bool,
    /// File with one rotation per line (default: standard input).
    file: Option<PathBuf>,
}

/// What to print: one form, or all of them.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Target {
    One(Format),
    All,
}

impl FromStr for Target {
    type Err = ParseFormatError;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        if s == "all" {
            Ok(Target::All)
        } else {
            s.parse().map(Target::One)
        }
    }
}

fn join(numbers: &[f64]) -> String {
    let text: Vec<String> = numbers
        .iter()
        .map(|&x| {
            let x = x + 0.0; // turns −0 into +0, leaves everything else unchanged
            if x != 0.0 && !(1e-5..1e16).contains(&x.abs()) {
                format!("{x:e}")
            } else {
                x.to_string()
            }
        })
        .collect();
    text.join(" ")
}

/// Converts one input line; `Ok(None)` for a blank or comment line. Gimbal-lock warnings go to
/// `warnings` when the output is one Euler convention (with `--to all` some of the 24 are nearly
/// always locked for axis rotations, and the warnings would drown the output).
fn convert_line(
    line: &str,
    args: &Args,
    warnings: &mut Vec<String>,
) -> Result<Option<String>, String> {
    let line = line.trim();
    if line.is_empty() || line.starts_with('#') {
        return Ok(None);
    }
    let numbers = line
        .split(|c: char| c.is_whitespace() || c == ',')
        .filter(|s| !s.is_empty())
        .map(|s| match s.parse::<f64>() {
            Ok(x) if x.is_finite() => Ok(x),
            _ => Err(format!("{s:?} is not a finite number")),
        })
        .collect::<Result<Vec<f64>, String>>()?;
    let q = args
        .from
        .decode(&numbers, args.degrees)
        .map_err(|e| e.to_string())?;
    Ok(Some(match args.to {
        Target::One(form) => {
            if let Format::Euler(c) = form
                && c.extract(q).gimbal_lock
            {
                warnings.push(format!("gimbal lock in {c}: third angle set to 0"));
            }
            join(&form.encode(q, args.degrees))
        }
        Target::All => {
            let parts: Vec<String> = Format::every()
                .into_iter()
                .map(|form| format!("{form} {}", join(&form.encode(q, args.degrees))))
                .collect();
            parts.join("; ")
        }
    }))
}

/// Longest input line, in bytes: a line holds one rotation (at most 9 numbers), so anything
/// longer is not one, and reading it must not take unbounded memory.
const MAX_LINE_BYTES: u64 = 64 * 1024;

/// Standard input, streamed line by line; one in UTF-16 (its byte-order mark says so) is read
/// whole, at most the readers' file limit, and decoded as the readers do.
fn stdin_input() -> anyhow::Result<Box<dyn BufRead>> {
    let mut stdin = std::io::stdin().lock();
    let head = stdin.fill_buf().context("cannot read <stdin>")?;
    if !(head.starts_with(&[0xFF, 0xFE]) || head.starts_with(&[0xFE, 0xFF])) {
        return Ok(Box::new(stdin));
    }
    let max = kaiten::mocap::limits::MAX_FILE_BYTES;
    let mut bytes = Vec::new();
    stdin
        .take(max + 1)
        .read_to_end(&mut bytes)
        .context("cannot read <stdin>")?;
    if bytes.len() as u64 > max {
        bail!("<stdin>: expected UTF-16 text of at most {max} bytes (the read limit), found more");
    }
    decoded("<stdin>", &bytes)
}

/// A whole input decoded as the mocap readers decode theirs (a byte-order mark dropped, UTF-16
/// made UTF-8, CR and CRLF line endings made LF), as lines to read.
fn decoded(name: &str, bytes: &[u8]) -> anyhow::Result<Box<dyn BufRead>> {
    let text = kaiten::mocap::decode_text(bytes)
        .map_err(|(line, message)| anyhow::anyhow!("{name}:{line}: error: {message}"))?;
    Ok(Box::new(std::io::Cursor::new(text.into_owned())))
}

/// Runs `kaiten convert`.
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    let (name, mut input): (String, Box<dyn BufRead>) = match &args.file {
        Some(path) => {
            // A regular file only (a FIFO or a device is refused before it is read), at
            // most the readers' file limit.
            let bytes = kaiten::mocap::read_limited(path, kaiten::mocap::limits::MAX_FILE_BYTES)
                .with_context(|| format!("cannot read {}", path.display()))?;
            let name = path.display().to_string();
            let input = decoded(&name, &bytes)?;
            (name, input)
        }
        None => ("<stdin>".to_string(), stdin_input()?),
    };
    let mut out = super::out::stdout();
    let mut bad_lines = 0usize;
    let mut buf = Vec::new();
    for number in 1.. {
        buf.clear();
        let read = (&mut input)
            .take(MAX_LINE_BYTES + 1)
            .read_until(b'\n', &mut buf)
            .with_context(|| format!("cannot read {name}"))?;
        if read == 0 {
            break;
        }
        if read as u64 > MAX_LINE_BYTES {
            bail!(
                "{name}:{number}: error: expected a line of at most {MAX_LINE_BYTES} bytes \
                 (one rotation), found a longer one"
            );
        }
        // A UTF-8 byte-order mark on the first line of standard input is not text.
        if number == 1 && buf.starts_with(&[0xEF, 0xBB, 0xBF]) {
            buf.drain(..3);
        }
        let mut warnings = Vec::new();
        let result = std::str::from_utf8(&buf)
            .map_err(|_| "line is not UTF-8 text".to_string())
            .and_then(|line| convert_line(line, &args, &mut warnings));
        for warning in warnings {
            kaiten::files::stderr_line(format_args!("{name}:{number}: warning: {warning}"));
        }
        match result {
            Ok(Some(text)) => writeln!(out, "{text}")?,
            Ok(None) => {}
            Err(message) => {
                bad_lines += 1;
                kaiten::files::stderr_line(format_args!("{name}:{number}: error: {message}"));
            }
        }
    }
    out.finish()?;
    if bad_lines > 0 {
        kaiten::files::stderr_line(format_args!(
            "kaiten convert: {bad_lines} line(s) of {name} could not be converted"
        ));
        return Ok(ExitCode::FAILURE);
    }
    Ok(ExitCode::SUCCESS)
}
