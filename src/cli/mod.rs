//! Subcommands of the `kaiten` binary; each file owns one subcommand's arguments and `run`.

pub mod bench;
pub mod budget;
pub mod claims;
pub mod codec;
pub mod compress;
pub mod convert;
pub mod fk;
pub mod ik;
pub mod motion;
pub mod out;
pub mod record;
pub mod shot;
pub mod skin;
pub mod smooth;
pub mod talk;

use kaiten::settings::Settings;
use kaiten::shell::Intended;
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
    /// Language of everything on screen: ja or en (default: from LC_ALL, LC_MESSAGES or LANG;
    /// F2 switches in the window).
    #[arg(long, value_name = "ja|en", value_parser = kaiten::text::Lang::parse)]
    pub lang: Option<kaiten::text::Lang>,
    /// Stage mode: the UI scale follows the window, body text 20 px and headline figures 32 px
    /// at 1920x1080 (F3 switches in the window).
    #[arg(long)]
    pub stage: bool,
    /// UI scale outside stage mode, 0.5 to 4 (Ctrl+= and Ctrl+- change it in the window).
    #[arg(long, value_name = "FACTOR", allow_negative_numbers = true, value_parser = parse_scale)]
    pub scale: Option<f32>,
}

/// Parses `--scale`: a factor from 0.5 to 4.
fn parse_scale(s: &str) -> Result<f32, String> {
    match s.trim().parse::<f32>() {
        Ok(f) if (0.5..=4.0).contains(&f) => Ok(f),
        _ => Err(format!(
            "--scale {s:?}: expected a factor from 0.5 to 4, e.g. 1.5"
        )),
    }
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
    /// The files to open, in the order the viewer should see them, each with what its flag says
    /// it is: `--mesh` is read as an OBJ and `--bvh` as a BVH whatever the extension.
    pub fn files(&self) -> Vec<Intended> {
        let mut files: Vec<Intended> = self.mesh.iter().cloned().map(Intended::Mesh).collect();
        files.extend(self.bvh.iter().cloned().map(Intended::Bvh));
        if let (Some(amc), Some(asf)) = (&self.amc, &self.asf) {
            files.push(Intended::Amc {
                amc: amc.clone(),
                asf: asf.clone(),
            });
        }
        files
    }

    /// How the viewer looks: language, stage mode and UI scale from the flags, else from
    /// `kept` (the window's settings file; `kaiten shot` passes the defaults), the language
    /// from the locale when neither gives it.
    pub fn look(&self, kept: &Settings) -> kaiten::shell::Look {
        kaiten::shell::Look {
            lang: self
                .lang
                .or(kept.lang)
                .unwrap_or_else(kaiten::text::Lang::from_env),
            stage: self.stage || kept.stage,
            ui_scale: self.scale.unwrap_or(kept.ui_scale),
        }
    }
}

/// Parses a window size `WxH` (`1280x720`), each side 1 to 8192 (`--size` of `kaiten shot`
/// and `kaiten record`).
pub fn parse_size(s: &str) -> Result<[u32; 2], String> {
    let bad = || format!("bad size {s:?}: expected WxH, e.g. 1280x720");
    let (w, h) = s.split_once(['x', 'X']).ok_or_else(bad)?;
    let w: u32 = w.trim().parse().map_err(|_| bad())?;
    let h: u32 = h.trim().parse().map_err(|_| bad())?;
    if w == 0 || h == 0 || w > 8192 || h > 8192 {
        return Err(bad());
    }
    Ok([w, h])
}

/// Parses an egui key name (`V`, `E`, `ArrowRight`, `F1`, ...): `--keys` of `kaiten shot` and
/// `kaiten record`.
pub fn parse_key(s: &str) -> Result<egui::Key, String> {
    egui::Key::from_name(s.trim())
        .ok_or_else(|| format!("unknown key {s:?} (egui key names: V, E, H, ArrowRight, F1, ...)"))
}

/// A clap value parser for a whole number in `min..=max` (a count or an index): negative
/// numbers, fractions and numbers too big get kaiten's message naming what was expected, e.g.
/// `invalid value '-1' for '--frame <FRAME>': expected a frame index, a whole number >= 0`.
/// Options using it set `allow_negative_numbers` so that `-1` reaches it.
pub fn whole_number(
    min: usize,
    max: usize,
    what: &'static str,
) -> impl Fn(&str) -> Result<usize, String> + Clone + Send + Sync + 'static {
    move |s: &str| match s.trim().parse::<i128>() {
        Ok(n) if n >= min as i128 && n <= max as i128 => Ok(n as usize),
        _ if max == usize::MAX => Err(format!("expected {what}, a whole number >= {min}")),
        _ => Err(format!(
            "expected {what}, a whole number from {min} to {max}"
        )),
    }
}

/// With no subcommand `kaiten` opens the window, on `demo` if given, with the kept settings
/// (or none, after removing them, with `reset_settings`), and the presenter's window beside it
/// with `presenter`.
pub fn no_subcommand(
    demo: Option<String>,
    viewer: ViewerArgs,
    presenter: bool,
    reset_settings: bool,
) -> anyhow::Result<ExitCode> {
    let settings_path = Settings::path();
    let settings = match &settings_path {
        Some(path) if reset_settings => {
            match std::fs::remove_file(path) {
                Ok(()) => {
                    kaiten::files::stderr_line(format_args!("kaiten: removed {}", path.display()))
                }
                Err(e) if e.kind() == std::io::ErrorKind::NotFound => {}
                Err(e) => kaiten::files::stderr_line(format_args!(
                    "kaiten: {}: cannot remove: {e}",
                    path.display()
                )),
            }
            Settings::default()
        }
        Some(path) => {
            let (settings, warning) = Settings::load(path);
            if let Some(warning) = warning {
                kaiten::files::stderr_line(format_args!("kaiten: {warning}"));
            }
            settings
        }
        None => Settings::default(),
    };
    kaiten::app::run(kaiten::app::StartOptions {
        demo,
        files: viewer.files(),
        msaa: viewer.msaa.unwrap_or_default(),
        look: viewer.look(&settings),
        settings,
        settings_path,
        presenter,
    })?;
    Ok(ExitCode::SUCCESS)
}
