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
    })?;
    Ok(ExitCode::SUCCESS)
}
