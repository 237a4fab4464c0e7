//! The `kaiten` subcommands (`src/cli/`) run as processes, as a user would run them.
//! One module per unit.

#[path = "../common/mod.rs"]
mod common;

mod claims;
mod compress;
mod convert;
mod fk;
mod ik;
mod progress;
mod record;
mod recording;
mod shot;
mod smooth;
