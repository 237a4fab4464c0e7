//! The `kaiten` binary: with no subcommand it opens the viewer; subcommands are headless tools.

mod cli;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

/// kaiten (回転): interactive demos of 3D rotations for character animation.
#[derive(Parser)]
#[command(name = "kaiten", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
    /// Start the window on this demo, by id (e.g. quiz, motion).
    #[arg(long, value_name = "ID")]
    demo: Option<String>,
    #[command(flatten)]
    viewer: cli::ViewerArgs,
    /// Open a second window for the presenter (laptop screen): the current and next screen,
    /// speaker notes, a clock, the elapsed time and a pacing timer; it takes the same keys.
    #[arg(long)]
    presenter: bool,
    /// Forget the kept settings (language, stage mode, UI scale, last folder, recent files)
    /// and start with the defaults.
    #[arg(long)]
    reset_settings: bool,
}

#[derive(Subcommand)]
enum Command {
    /// Convert rotations between representations, one per line.
    Convert(cli::convert::Args),
    /// World positions of every joint per frame (forward kinematics) of a BVH or ASF/AMC file.
    Fk(cli::fk::Args),
    /// Smooth noisy joint rotations in Euler, unwrapped Euler, expmap or quaternion space.
    Smooth(cli::smooth::Args),
    /// PCA compression of joint rotations in Euler, expmap or quaternion space.
    Compress(cli::compress::Args),
    /// An animation codec: encode under an error budget in ACL's metric (expmap, quat, Euler,
    /// raw Euler), compare with ACL 2.1 on the same clip; save, load and decode .kac files.
    Codec(cli::codec::Args),
    /// Inverse kinematics: solve one frame toward joint targets (Jacobian DLS/SDLS, Euler or
    /// expmap parameterisations), print residuals, iterations, time and joint positions.
    Ik(cli::ik::Args),
    /// Skinning: the twist rig blended as matrices, dual quaternions, the talk's quaternion
    /// log blend and Alexa's matrix log; volume and smallest section per method.
    Skin(cli::skin::Args),
    /// Every claim of the talk measured on a clip, with a verdict and its thresholds.
    Claims(cli::claims::Args),
    /// The talk as data: every entry in order, its claims with their verdicts, its title card
    /// and speaker notes (JSON).
    Talk(cli::talk::Args),
    /// Render the window offscreen to PNG (no display needed), or time its frames.
    Shot(cli::shot::Args),
    /// Record a demo (or every screen) offscreen to an animated GIF, an animated PNG or
    /// numbered PNGs, paced by the demo's clock: backup recordings of the live demos.
    Record(cli::record::Args),
    /// Benchmarks (the talk's FK table).
    #[command(subcommand)]
    Bench(cli::bench::BenchCommand),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    if matches!(cli.command, Some(Command::Shot(_) | Command::Record(_)))
        && std::env::var_os("NODEVICE_SELECT").is_none()
    {
        // Headless, no display to pick a GPU for: Mesa's Vulkan device-selection layer would
        // still connect to Wayland and print "XDG_RUNTIME_DIR is invalid" twice per run. Its
        // switch off is this variable; the adapter and the pixels stay the same.
        // SAFETY: no other thread runs yet (the Ctrl+C handler's starts below).
        unsafe { std::env::set_var("NODEVICE_SELECT", "1") };
    }
    // SIGINT (Ctrl+C), SIGTERM and SIGHUP end every command at once; the temporary files of
    // unfinished outputs go with it, so what was there before stays and nothing partial is
    // left. 130 is the shell's status for a command ended by SIGINT. The end is `_exit`, not
    // `exit`: `exit` runs the C library's exit handlers and static destructors in this thread
    // while the others go on, the graphics driver's among them, which may wait on a frame
    // being drawn; `_exit` ends every thread at once.
    if let Err(e) = ctrlc::set_handler(|| {
        kaiten::files::remove_pending();
        // SAFETY: _exit ends the process at once; nothing of it is used after.
        unsafe { libc::_exit(130) }
    }) {
        kaiten::files::stderr_line(format_args!(
            "kaiten: cannot handle Ctrl+C ({e}); an interrupted run may leave temporary files"
        ));
    }
    let result = match cli.command {
        Some(Command::Convert(args)) => cli::convert::run(args),
        Some(Command::Fk(args)) => cli::fk::run(args),
        Some(Command::Smooth(args)) => cli::smooth::run(args),
        Some(Command::Compress(args)) => cli::compress::run(args),
        Some(Command::Codec(args)) => cli::codec::run(args),
        Some(Command::Ik(args)) => cli::ik::run(args),
        Some(Command::Bench(cmd)) => cli::bench::run(cmd),
        Some(Command::Shot(args)) => cli::shot::run(args),
        Some(Command::Record(args)) => cli::record::run(args),
        Some(Command::Claims(args)) => cli::claims::run(args),
        Some(Command::Skin(args)) => cli::skin::run(args),
        Some(Command::Talk(args)) => cli::talk::run(args),
        None => cli::no_subcommand(cli.demo, cli.viewer, cli.presenter, cli.reset_settings),
    };
    match result {
        Ok(code) => code,
        // Standard output closed by its reader (`kaiten fk FILE | head`): a quiet end.
        Err(err) if cli::out::is_broken_pipe(&err) => ExitCode::SUCCESS,
        Err(err) => {
            // Names from files reach the message as they are; their control characters (an
            // ANSI escape sequence) are shown escaped, not sent to the terminal.
            let text = format!("{err:#}");
            let shown: String = text
                .split('\n')
                .map(|line| cli::out::shown(line).into_owned())
                .collect::<Vec<_>>()
                .join("\n");
            kaiten::files::stderr_line(format_args!("kaiten: {shown}"));
            ExitCode::FAILURE
        }
    }
}
