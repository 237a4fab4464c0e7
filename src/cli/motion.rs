//! The motion a subcommand reads, shared by `fk`, `bench`, `ik`, `smooth` and `compress`: a
//! file (BVH, or AMC with its ASF) or a built-in motion, and the `--frames A:B` range.

use anyhow::{Context, bail};
use kaiten::mocap::{self, Motion, procedural};
use std::path::{Path, PathBuf};

/// A built-in motion (used when no file is given).
#[derive(Clone, Copy, Debug, clap::ValueEnum)]
pub enum Builtin {
    /// Two pirouettes and arm swings through gimbal lock (8 s).
    Dance,
    /// A 1.4 m/s walk, turning 20°/s (two gait cycles).
    Walk,
    /// A standing forward jump (2.5 s).
    Jump,
}

impl Builtin {
    /// The library's name for it.
    pub fn builtin(self) -> procedural::Builtin {
        match self {
            Builtin::Dance => procedural::Builtin::Dance,
            Builtin::Walk => procedural::Builtin::Walk,
            Builtin::Jump => procedural::Builtin::Jump,
        }
    }

    /// The motion.
    pub fn motion(self) -> Motion {
        self.builtin().motion()
    }
}

/// Where the motion comes from: a BVH, an AMC with its ASF, or a built-in motion.
#[derive(clap::Args, Debug)]
pub struct MotionArgs {
    /// A .bvh file, or a .amc file (then give its skeleton with --asf).
    pub file: Option<PathBuf>,
    /// The ASF skeleton of an AMC file.
    #[arg(long, value_name = "FILE.asf")]
    pub asf: Option<PathBuf>,
    /// Use a built-in motion instead of a file (the default when no file is given: dance).
    #[arg(long, value_enum, conflicts_with_all = ["file", "asf"])]
    pub builtin: Option<Builtin>,
}

impl MotionArgs {
    /// Loads the motion this source names.
    pub fn load(&self) -> anyhow::Result<Motion> {
        let Some(file) = &self.file else {
            if self.asf.is_some() {
                bail!("--asf needs an AMC file: kaiten fk FILE.amc --asf FILE.asf");
            }
            return Ok(self.builtin.unwrap_or(Builtin::Dance).motion());
        };
        Ok(mocap::load(file, self.asf.as_deref())?)
    }
}

/// Parses `A:B` (either end may be empty) against a clip of `n` frames.
pub fn parse_frames(spec: Option<&str>, n: usize) -> anyhow::Result<std::ops::Range<usize>> {
    let Some(spec) = spec else { return Ok(0..n) };
    let (a, b) = spec.split_once(':').with_context(|| {
        format!("--frames {spec:?}: expected A:B (0-based, half-open), e.g. 0:100")
    })?;
    let num = |s: &str, default: usize| -> anyhow::Result<usize> {
        if s.trim().is_empty() {
            Ok(default)
        } else {
            s.trim()
                .parse()
                .with_context(|| format!("--frames {spec:?}: {s:?} is not a frame number"))
        }
    };
    let (a, b) = (num(a, 0)?, num(b, n)?);
    if a >= b || b > n {
        bail!("--frames {spec:?}: expected 0 <= A < B <= {n} (the clip has {n} frames)");
    }
    Ok(a..b)
}

/// Where a path points, for messages.
pub fn describe(path: Option<&Path>) -> String {
    path.map_or_else(
        || "the built-in motion".to_string(),
        |p| p.display().to_string(),
    )
}
