//! Subcommands of the `kaiten` binary; each file owns one subcommand's arguments and `run`.

pub mod bench;
pub mod compress;
pub mod convert;
pub mod fk;
pub mod ik;
pub mod motion;
pub mod shot;
pub mod smooth;

use std::path::PathBuf;
use std::process::ExitCode;

/// What the viewer opens, shared by the window (`kaiten`) and `kaiten shot`.
#[derive(clap::Args, Clone, Debug, Default)]
pub struct ViewerArgs {
    /// Play a BVH file in the motion viewer.
    #[arg(long, value_name = "FILE")]
    bvh: Option<PathBuf>,
    /// Play an AMC file (with --asf) in the motion viewer.
    #[arg(long, value_name = "FILE", requires = "asf")]
    amc: Option<PathBuf>,
    /// The ASF skeleton of --amc.
    #[arg(long, value_name = "FILE", requires = "amc")]
    asf: Option<PathBuf>,
    /// Use this OBJ mesh instead of the bunny.
    #[arg(long, value_name = "PATH")]
    mesh: Option<PathBuf>,
    /// Multisampling of the 3D view: 1 or 4 (default: 1 on a software renderer such as
    /// llvmpipe, 4 on a GPU). The status line shows what is in use.
    #[arg(long, value_name = "1|4", value_parser = parse_msaa)]
    pub msaa: Option<kaiten::render::Msaa>,
}

/// Parses `--msaa 1` or `--msaa 4`.
fn parse_msaa(s: &str) -> Result<kaiten::render::Msaa, String> {
    match s.trim() {
        "1" => Ok(kaiten::render::Msaa::X1),
        "4" => Ok(kaiten::render::Msaa::X4),
        _ => Err(format!("--msaa {s:?}: expected 1 or 4")),
    }
}

impl ViewerArgs {
    /// The files to open, in the order the viewer should see them.
    pub fn files(&self) -> Vec<PathBuf> {
        [&self.mesh, &self.bvh, &self.asf, &self.amc]
            .into_iter()
            .flatten()
            .cloned()
            .collect()
    }
}

/// With no subcommand `kaiten` opens the window, on `demo` if given.
pub fn no_subcommand(demo: Option<String>, viewer: ViewerArgs) -> anyhow::Result<ExitCode> {
    kaiten::app::run(kaiten::app::StartOptions {
        demo,
        files: viewer.files(),
        msaa: viewer.msaa.unwrap_or_default(),
    })?;
    Ok(ExitCode::SUCCESS)
}
