//! `kaiten shot`: the window's frame rendered offscreen to PNG (one demo or all), and CPU frame
//! timing, with no display.

use super::ViewerArgs;
use anyhow::{Context, bail};
use kaiten::demos::REGISTRY;
use kaiten::headless::{Headless, MAX_SHOT_SECS, STEP_SECS, save_png};
use std::path::PathBuf;
use std::process::ExitCode;

/// Arguments of `kaiten shot`.
#[derive(clap::Args)]
pub struct Args {
    /// Demo to render (see `--all` for every one).
    #[arg(long, conflicts_with = "all")]
    demo: Option<String>,
    /// Render every demo into DIR as ID.png.
    #[arg(long, value_name = "DIR")]
    all: Option<PathBuf>,
    /// Time into the demo, in seconds (stepped at 60 Hz from 0): 0 to 600 (MAX_SHOT_SECS).
    #[arg(long, default_value_t = 1.0, allow_negative_numbers = true, value_parser = parse_time)]
    time: f32,
    /// Window size in pixels, WxH.
    #[arg(long, default_value = "1280x720", allow_hyphen_values = true, value_parser = super::parse_size)]
    size: [u32; 2],
    /// Output PNG (with --demo).
    #[arg(long)]
    out: Option<PathBuf>,
    /// Render N frames (60 Hz steps) before the shot; with --timing, print their frame times.
    /// 0 to 36000 (ten minutes).
    #[arg(long, default_value_t = 0, allow_negative_numbers = true,
          value_parser = super::whole_number(0, MAX_FRAMES, "a number of frames"))]
    frames: usize,
    /// Print median and p95 CPU frame time of the --frames frames (GPU wait excluded).
    #[arg(long)]
    timing: bool,
    /// With --timing: also time the 3D pass and the egui pass of each frame apart (each
    /// submitted alone and waited for; the frames get slower) and print their medians.
    #[arg(long, requires = "timing")]
    passes: bool,
    /// After the shot, print the demo's readouts as JSON on stdout (id, label, value, unit,
    /// kind): an object with --demo, an array of them with --all. The PNG paths then go to
    /// stderr; --out may be left out.
    #[arg(long)]
    readouts: bool,
    /// After the shot, print what the frame laid out as JSON on stdout: `{demo, size, texts:
    /// [{text, lines}], plots: [{id, title, title_shown, x_ticks, y_ticks}], status_line:
    /// {visible}, view: {rect, subject, figures}}` (rectangles as [x, y, w, h] in pixels;
    /// `subject` is the screen box of what the 3D view draws, or null; `figures` that of each
    /// skeleton or skinned body of a line-up it draws). An object with --demo, an array with
    /// --all; the PNG paths then go to stderr, and --out may be left out.
    #[arg(long, conflicts_with = "readouts")]
    layout: bool,
    /// Presenter keys to press first (before --frames and the shot), comma-separated egui key
    /// names (e.g. V,E).
    #[arg(long, value_delimiter = ',', value_parser = super::parse_key)]
    keys: Vec<egui::Key>,
    /// Which window to render: the audience's (the default) or the presenter's (current and
    /// next screen, notes, clocks; `kaiten --presenter`).
    /// With --timing, the presenter's window is open beside the audience window and every
    /// timed frame draws both.
    #[arg(long, value_enum, default_value_t = View::Audience)]
    view: View,
    /// The presenter window's size in pixels, WxH (with --view presenter; default: --size).
    #[arg(long, allow_hyphen_values = true, value_parser = super::parse_size)]
    presenter_size: Option<[u32; 2]>,
    #[command(flatten)]
    viewer: ViewerArgs,
}

/// The window `kaiten shot --view` renders.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
enum View {
    /// The audience's window.
    Audience,
    /// The presenter's window.
    Presenter,
}

/// Most frames `--frames` renders: ten minutes at 60 Hz.
const MAX_FRAMES: usize = 36_000;

/// Parses `--time`: finite seconds in 0..=[`MAX_SHOT_SECS`] (NaN, infinities and 1e30 would
/// never finish stepping, or be read as 0).
fn parse_time(s: &str) -> Result<f32, String> {
    let bad = || format!("expected seconds, a number from 0 to {MAX_SHOT_SECS}");
    let t: f32 = s.trim().parse().map_err(|_| bad())?;
    if (0.0..=MAX_SHOT_SECS).contains(&t) {
        Ok(t)
    } else {
        Err(bad())
    }
}

/// Runs `kaiten shot`.
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    if let Some(out) = &args.out
        && let Some(ext) = out.extension()
        && !ext.eq_ignore_ascii_case("png")
    {
        bail!(
            "--out {}: kaiten shot writes PNG only; name the file .png",
            out.display()
        );
    }
    let jobs: Vec<(&str, PathBuf)> = match (&args.demo, &args.all, &args.out) {
        (Some(id), None, Some(out)) => vec![(id.as_str(), out.clone())],
        (Some(id), None, None) if args.timing || args.readouts || args.layout => {
            vec![(id.as_str(), PathBuf::new())]
        }
        (None, Some(dir), _) => {
            std::fs::create_dir_all(dir)
                .with_context(|| format!("{}: cannot create", dir.display()))?;
            REGISTRY
                .iter()
                .map(|e| (e.id, dir.join(format!("{}.png", e.id))))
                .collect()
        }
        _ => bail!(
            "kaiten shot needs --demo ID --out FILE.png, --demo ID --frames N --timing, --demo ID --readouts, --demo ID --layout, or --all DIR"
        ),
    };
    let mut headless = Headless::with_msaa(args.size, args.viewer.msaa.unwrap_or_default())?;
    headless
        .viewer()
        .set_look(args.viewer.look(&kaiten::settings::Settings::default()));
    let json = args.readouts || args.layout;
    headless.viewer().set_record_layout(args.layout);
    let files = args.viewer.files();
    if !files.is_empty() {
        headless.open_as(&files)?;
    }
    if args.view == View::Presenter {
        headless.open_presenter(args.presenter_size.unwrap_or(args.size));
    }
    let mut documents = Vec::new();
    // The --all set is one batch: its PNGs replace the previous set only once every one is
    // whole, and their paths are printed then.
    let batch = args.all.is_some().then(kaiten::files::Batch::begin);
    let mut written = Vec::new();
    for (id, out) in jobs {
        headless.viewer().select(id).map_err(anyhow::Error::msg)?;
        for &key in &args.keys {
            headless.press(key);
        }
        if args.frames > 0 {
            headless.viewer().set_profile_passes(args.passes);
            time_frames(&mut headless, id, args.frames, args.timing)?;
            headless.viewer().set_profile_passes(false);
        }
        if out.as_os_str().is_empty() && !json {
            continue;
        }
        let mut rgba = headless.shot(id, args.time)?;
        if args.view == View::Presenter {
            rgba = headless.presenter_shot()?;
        }
        if !out.as_os_str().is_empty() {
            let size = headless.presenter_size().unwrap_or(headless.size());
            save_png(&out, size, &rgba)?;
            written.push(out);
        }
        if args.readouts {
            documents.push(readouts_json(&mut headless, id, args.time));
        }
        if args.layout {
            documents.push(serde_json::to_value(headless.layout(id))?);
        }
    }
    if let Some(batch) = batch {
        batch.commit().context("cannot replace the PNGs")?;
    }
    for out in written {
        if json {
            kaiten::files::stderr_line(format_args!("{}", out.display()));
        } else {
            super::out::line(format_args!("{}", out.display()))?;
        }
    }
    if json {
        let doc = match (args.all.is_some(), documents.pop()) {
            (false, Some(one)) => one,
            (_, last) => serde_json::Value::Array(documents.into_iter().chain(last).collect()),
        };
        super::out::line(format_args!("{}", serde_json::to_string_pretty(&doc)?))?;
    }
    Ok(ExitCode::SUCCESS)
}

/// The readouts of the demo on show: `{"demo", "time_secs", "readouts": [...]}`, each with
/// `visible`: fully inside the window in the last frame, not scrolled away or covered.
fn readouts_json(headless: &mut Headless, id: &str, time_secs: f32) -> serde_json::Value {
    let viewer = headless.viewer();
    let readouts: Vec<_> = viewer
        .readouts()
        .iter()
        .map(|r| {
            let mut json = r.to_json();
            json["visible"] = viewer
                .readout_visibility()
                .iter()
                .any(|s| s.id == r.id && s.visible)
                .into();
            json
        })
        .collect();
    serde_json::json!({ "demo": id, "time_secs": time_secs, "readouts": readouts })
}

/// Renders `frames` frames of demo `id` and, with `print`, reports CPU frame times.
fn time_frames(
    headless: &mut Headless,
    id: &str,
    frames: usize,
    print: bool,
) -> std::io::Result<()> {
    // The frames of the talk, not of start-up: the claims measured in the background and the
    // demo's own work (a PCA fit, a benchmark) take a core while they run.
    headless.finish_background_work();
    // (CPU ms, CPU + GPU wait ms) of each frame, and its passes when profiled.
    let mut passes: Vec<[f64; 2]> = Vec::new();
    let (mut cpu_ms, mut total_ms): (Vec<f64>, Vec<f64>) = (0..frames)
        .map(|_| {
            let start = std::time::Instant::now();
            let out = headless.frame(STEP_SECS);
            // Wait so frames do not pile up in the driver; the wait is outside the CPU time.
            headless.wait();
            passes.extend(out.pass_ms);
            (out.cpu_secs * 1e3, start.elapsed().as_secs_f64() * 1e3)
        })
        .unzip();
    if !print {
        return Ok(());
    }
    let pick = |v: &mut Vec<f64>, q: f64| {
        v.sort_by(f64::total_cmp);
        v[((v.len() - 1) as f64 * q).round() as usize]
    };
    let [w, h] = headless.size();
    let presenter = match headless.presenter_size() {
        Some([pw, ph]) => format!(" and the presenter's at {pw}x{ph}"),
        None => String::new(),
    };
    super::out::line(format_args!(
        "{id}: {frames} frames at {w}x{h}{presenter}: CPU frame time median {:.3} ms, p95 {:.3} ms; \
         with the GPU wait median {:.3} ms ({})",
        pick(&mut cpu_ms, 0.5),
        pick(&mut cpu_ms, 0.95),
        pick(&mut total_ms, 0.5),
        headless.gpu().label()
    ))?;
    if !passes.is_empty() {
        let (mut scene, mut egui): (Vec<f64>, Vec<f64>) =
            passes.iter().map(|&[s, e]| (s, e)).unzip();
        super::out::line(format_args!(
            "{id}: passes, each waited for: 3D median {:.3} ms, egui median {:.3} ms",
            pick(&mut scene, 0.5),
            pick(&mut egui, 0.5)
        ))?;
    }
    Ok(())
}
