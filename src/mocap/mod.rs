//! Skeletons and motion data: BVH and ASF/AMC readers, a BVH writer, built-in motions.
//! Depends on [`crate::rotation`] only.
//!
//! A loaded file is a [`Motion`]: a [`Skeleton`] (joints parents-first, End Sites as named leaf
//! points) and a [`Clip`] (per-frame local translations and rotations, plus the raw channel
//! values as read). Readers never panic on bad input: every failure is a [`MocapError`] naming
//! the file, the line and what was expected.
//!
//! Deviation from the original layout (docs/architecture.md): the error type lives here, shared by
//! both readers, rather than one per file, because the two formats fail in the same ways (file,
//! line, expectation).

pub mod asf_amc;
pub mod bvh;
pub mod clip;
pub mod procedural;
pub mod skeleton;

pub use clip::{Clip, ClipError, Pose, PoseRef, Wrap};
pub use skeleton::{Channel, ChannelOrder, EndSite, Joint, Skeleton};

use std::path::{Path, PathBuf};

/// A skeleton and one clip on it: what a reader returns and what the built-in motions are.
#[derive(Clone, Debug, PartialEq)]
pub struct Motion {
    /// The skeleton.
    pub skeleton: Skeleton,
    /// Its frames.
    pub clip: Clip,
}

/// Loads a motion file chosen by its extension: a BVH (`.bvh`), or an AMC (`.amc`) together with
/// its ASF skeleton `asf`. What the viewer and `kaiten fk` open files with.
pub fn load(path: &Path, asf: Option<&Path>) -> Result<Motion, MocapError> {
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    let unsupported = |message: &str| MocapError::Unsupported {
        path: path.to_path_buf(),
        message: message.to_string(),
    };
    match (ext.as_deref(), asf) {
        (Some("bvh"), None) => bvh::load(path),
        (Some("bvh"), Some(_)) => Err(unsupported(
            "a BVH holds its own skeleton; an ASF skeleton is only for AMC files",
        )),
        (Some("amc"), Some(asf)) => asf_amc::load(asf, path),
        (Some("amc"), None) => Err(unsupported(
            "an AMC motion needs its ASF skeleton (kaiten fk FILE.amc --asf FILE.asf)",
        )),
        _ => Err(unsupported(
            "expected a .bvh file, or a .amc file with its .asf skeleton",
        )),
    }
}

/// The skeleton file for an AMC dropped alone: an `.asf` in the same folder whose name starts
/// the AMC's (CMU: `86.asf` for `86_01.amc`), or the only `.asf` there.
pub fn find_asf(amc: &Path) -> Result<PathBuf, MocapError> {
    let dir = amc
        .parent()
        .filter(|d| !d.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let stem = amc
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    let entries = std::fs::read_dir(dir).map_err(|e| MocapError::Io {
        path: dir.to_path_buf(),
        reason: e,
    })?;
    let asfs: Vec<PathBuf> = entries
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|e| e.eq_ignore_ascii_case("asf")))
        .collect();
    let prefixed = asfs
        .iter()
        .filter(|p| {
            p.file_stem()
                .is_some_and(|s| stem.starts_with(&*s.to_string_lossy()))
        })
        .max_by_key(|p| p.as_os_str().len());
    match (prefixed, asfs.as_slice()) {
        (Some(p), _) => Ok(p.clone()),
        (None, [only]) => Ok(only.clone()),
        _ => Err(MocapError::Unsupported {
            path: amc.to_path_buf(),
            message: "no matching .asf skeleton next to it; open it with its .asf (kaiten --amc FILE --asf FILE)".into(),
        }),
    }
}

/// Why a mocap file could not be read.
#[derive(Debug, thiserror::Error)]
pub enum MocapError {
    /// The file's kind (by extension) or the combination of files is not one kaiten reads.
    #[error("{}: {message}", path.display())]
    Unsupported {
        /// The file.
        path: PathBuf,
        /// What was expected.
        message: String,
    },
    /// The file could not be opened or read.
    /// (The OS reason is part of the message rather than a chained `source`, so the window,
    /// which shows `to_string()`, and the CLI, which prints the chain, both say it once.)
    #[error("{}: {reason}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// What the OS said.
        reason: std::io::Error,
    },
    /// The file was read but its content is wrong at `line` (1-based).
    #[error("{}:{line}: {message}", path.display())]
    Parse {
        /// The file (or the label given to an in-memory parse).
        path: PathBuf,
        /// 1-based line number where the problem was seen.
        line: usize,
        /// What was expected and what was found.
        message: String,
    },
}

impl MocapError {
    /// A parse error at `line` of `path`.
    pub fn parse(path: &Path, line: usize, message: impl Into<String>) -> MocapError {
        MocapError::Parse {
            path: path.to_path_buf(),
            line,
            message: message.into(),
        }
    }

    /// The 1-based line of a parse error, `None` for other errors.
    pub fn line(&self) -> Option<usize> {
        match self {
            MocapError::Parse { line, .. } => Some(*line),
            MocapError::Io { .. } | MocapError::Unsupported { .. } => None,
        }
    }
}

/// Reads a whole file, mapping I/O failure to [`MocapError::Io`].
pub(crate) fn read_file(path: &Path) -> Result<Vec<u8>, MocapError> {
    std::fs::read(path).map_err(|reason| MocapError::Io {
        path: path.to_path_buf(),
        reason,
    })
}

/// Shows a token in an error message: printable ASCII as is (cut to 40 bytes), anything else as
/// escapes, so binary garbage never floods a terminal.
pub(crate) fn show_token(tok: &[u8]) -> String {
    let cut = &tok[..tok.len().min(40)];
    let mut s: String = cut.escape_ascii().to_string();
    if tok.len() > cut.len() {
        s.push('…');
    }
    format!("`{s}`")
}

/// Splits bytes into whitespace-separated tokens, tracking 1-based line numbers. Lines end at
/// `\n`; `\r` is plain whitespace, so CRLF, LF and mixed endings read alike.
#[derive(Clone)]
pub(crate) struct Lexer<'a> {
    bytes: &'a [u8],
    pos: usize,
    line: usize,
}

impl<'a> Lexer<'a> {
    /// A lexer at the start of `bytes`.
    pub(crate) fn new(bytes: &'a [u8]) -> Self {
        Lexer {
            bytes,
            pos: 0,
            line: 1,
        }
    }

    /// The next token and its line, or `None` at the end.
    pub(crate) fn next_token(&mut self) -> Option<(&'a [u8], usize)> {
        while let Some(&b) = self.bytes.get(self.pos) {
            if b == b'\n' {
                self.line += 1;
            } else if !b.is_ascii_whitespace() {
                break;
            }
            self.pos += 1;
        }
        let start = self.pos;
        while self.pos < self.bytes.len() && !self.bytes[self.pos].is_ascii_whitespace() {
            self.pos += 1;
        }
        (self.pos > start).then(|| (&self.bytes[start..self.pos], self.line))
    }

    /// The current line number (of the last token read, or of the end).
    pub(crate) fn line(&self) -> usize {
        self.line
    }

    /// The rest of the current line (without its `\n`), and moves to the start of the next line.
    pub(crate) fn rest_of_line(&mut self) -> &'a [u8] {
        let start = self.pos;
        let end = self.bytes[start..]
            .iter()
            .position(|&b| b == b'\n')
            .map_or(self.bytes.len(), |i| start + i);
        self.pos = (end + 1).min(self.bytes.len());
        if end < self.bytes.len() {
            self.line += 1;
        }
        &self.bytes[start..end]
    }

    /// True when only whitespace is left.
    pub(crate) fn at_end(&self) -> bool {
        self.bytes[self.pos..].iter().all(u8::is_ascii_whitespace)
    }
}

/// Parses a number from a token (decimal, scientific notation, `-0`) as f64, so that rotations
/// built from it lose nothing to f32 rounding. `None` unless it is finite as an f32 too.
///
/// Plain decimals (what mocap files hold) take Clinger's fast path: at most 15 digits make an
/// exact integer mantissa and 10^k (k ≤ 22) is exact, so one correctly rounded division gives
/// the same bits as `str::parse`; anything else (exponents, long digit strings) goes to it.
pub(crate) fn parse_number(tok: &[u8]) -> Option<f64> {
    simple_decimal(tok).or_else(|| {
        let s = std::str::from_utf8(tok).ok()?;
        s.parse::<f64>().ok().filter(|v| (*v as f32).is_finite())
    })
}

/// Exact powers of ten for the fast path.
const POW10: [f64; 23] = [
    1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16,
    1e17, 1e18, 1e19, 1e20, 1e21, 1e22,
];

/// `[+-]digits[.digits]` with 1 to 15 digits in all, else `None`.
fn simple_decimal(tok: &[u8]) -> Option<f64> {
    let (negative, body) = match tok.split_first() {
        Some((b'-', rest)) => (true, rest),
        Some((b'+', rest)) => (false, rest),
        _ => (false, tok),
    };
    let (mut mantissa, mut digits, mut fraction, mut dot) = (0u64, 0usize, 0usize, false);
    for &b in body {
        match b {
            b'0'..=b'9' => {
                mantissa = mantissa * 10 + u64::from(b - b'0');
                digits += 1;
                fraction += usize::from(dot);
                if digits > 15 {
                    return None;
                }
            }
            b'.' if !dot => dot = true,
            _ => return None,
        }
    }
    if digits == 0 {
        return None;
    }
    let v = mantissa as f64 / POW10[fraction];
    Some(if negative { -v } else { v })
}

#[cfg(test)]
mod tests {
    use super::parse_number;
    use rand::rngs::StdRng;
    use rand::{RngExt, SeedableRng};

    /// The fast path gives the same bits as the standard library on random decimals.
    #[test]
    fn fast_path_matches_std_parse() {
        let mut rng = StdRng::seed_from_u64(7);
        for _ in 0..20_000 {
            let int_digits = rng.random_range(0..8);
            let int: u64 = rng.random_range(0..10u64.pow(int_digits));
            let frac_digits = rng.random_range(0..9);
            let frac: u64 = rng.random_range(0..10u64.pow(frac_digits));
            let sign = if rng.random() { "-" } else { "" };
            let text = if frac_digits == 0 {
                format!("{sign}{int}")
            } else {
                format!("{sign}{int}.{frac:0width$}", width = frac_digits as usize)
            };
            let want: f64 = text.parse().unwrap_or_else(|e| panic!("{text}: {e}"));
            let got = parse_number(text.as_bytes()).unwrap_or_else(|| panic!("{text}"));
            assert_eq!(got.to_bits(), want.to_bits(), "{text}");
        }
        for odd in [
            "-0",
            ".5",
            "5.",
            "+1.25",
            "1e3",
            "5.1072e-06",
            "0.0000000000000000001",
        ] {
            let want: f64 = odd.parse().unwrap_or_else(|e| panic!("{odd}: {e}"));
            assert_eq!(
                parse_number(odd.as_bytes()).map(f64::to_bits),
                Some(want.to_bits()),
                "{odd}"
            );
        }
        for bad in ["", "-", ".", "1.2.3", "1-2", "inf", "nan", "1e39", "--1"] {
            assert_eq!(parse_number(bad.as_bytes()), None, "{bad}");
        }
    }
}
