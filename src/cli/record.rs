//! `kaiten record`: backup recordings of the live demos, the window's frames rendered offscreen
//! to an H.264 MP4 (what presentation software plays), an animated GIF, an animated PNG (APNG)
//! or numbered PNGs.
//!
//! Frames are paced by the demo's clock, never by wall time: frame 0 is `kaiten shot --time 0`
//! (keys pressed first), and each later frame advances the demo 1/FPS s
//! ([`Headless::advance`], which waits for background work), with wall-clock figures hidden
//! ([`Headless::set_deterministic`]). The same arguments give the same bytes on a fast or a
//! slow machine. Frames are streamed to the encoder as they are drawn; only the previous frame
//! is kept (GIF and APNG store the rectangle that changed since it).

use super::ViewerArgs;
use anyhow::{Context, bail};
use indicatif::ProgressBar;
use kaiten::demos::{Entry, REGISTRY};
use kaiten::files::Replace;
use kaiten::headless::Headless;
use std::fs::File;
use std::io::BufWriter;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

/// Longest recording, in seconds of demo time.
pub const MAX_SECONDS: f32 = 120.0;
/// Highest frame rate.
pub const MAX_FPS: usize = 60;
/// Highest frame rate of a GIF: its delays are whole hundredths of a second, and players slow
/// down delays under 2/100 s.
pub const MAX_GIF_FPS: u32 = 50;
/// Most pixels in a frame (3840x2160).
pub const MAX_PIXELS: u64 = 3840 * 2160;

/// What a recording is written as.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    /// H.264 in MP4 (FILE.mp4): plays in PowerPoint, Keynote, browsers and VLC.
    Mp4,
    /// Animated GIF (FILE.gif): 256 colours per frame, plays everywhere.
    Gif,
    /// Animated PNG (FILE.png, APNG): every colour kept.
    Png,
    /// Numbered PNGs (DIR/ID-0001.png ...).
    Frames,
}

/// Arguments of `kaiten record`.
#[derive(clap::Args)]
#[command(after_help = "\
A recording performs the demo: its title card (its claim, in --lang), then its script, the
presenter's actions as the demo declares them (keys, drags of handles, slider sweeps), for the
card's 4 s and the script's length unless --seconds says otherwise. --no-script records the
demo standing still; --no-title-card starts on the demo itself.

--out FILE.mp4 writes H.264 video in MP4 (PowerPoint, Keynote, browsers, VLC), FILE.gif an
animated GIF, FILE.png an animated PNG (APNG), and a directory (DIR/, made if missing) numbered
PNGs DIR/ID-0001.png, DIR/ID-0002.png, ... --all DIR writes the whole talk's backup set, one
file per screen named in talk order: DIR/01-title.mp4, DIR/02-part1.mp4, ... Frames are paced
by the demo's clock, not wall time: frame i shows the demo at i/FPS seconds (keys pressed
first, as in kaiten shot), and wall-clock figures are hidden, so the same arguments give the
same bytes on any machine. A progress bar is drawn on stderr when it is a terminal.

Examples:
  kaiten record --demo ik --out ik.mp4                            # card + script, 1280x720, 30 fps
  kaiten record --all backup/                                     # the backup set, MP4
  kaiten record --demo rigid-body --keys P --no-script --seconds 20 --out rigid-body.png
  kaiten record --demo motion --fps 60 --size 1920x1080 --lang ja --out frames/
  kaiten record --all backup/ --format gif --seconds 5")]
pub struct Args {
    /// Demo to record, by id (see --all for every one).
    #[arg(
        long,
        value_name = "ID",
        conflicts_with = "all",
        required_unless_present = "all"
    )]
    demo: Option<String>,
    /// Record every screen of the talk into DIR, one recording each, named in the talk's
    /// order: DIR/01-title.mp4 ... (or .gif, .png, or NN-ID-0001.png ... as --format says).
    #[arg(long, value_name = "DIR", conflicts_with = "out")]
    all: Option<PathBuf>,
    /// With --demo: FILE.mp4 (H.264), FILE.gif (animated GIF), FILE.png (animated PNG) or
    /// DIR/ (numbered PNGs).
    #[arg(
        long,
        value_name = "FILE.mp4|FILE.gif|FILE.png|DIR/",
        required_unless_present = "all"
    )]
    out: Option<PathBuf>,
    /// With --all: mp4, gif, png (APNG) or frames (numbered PNGs) [default: mp4].
    #[arg(long, value_enum)]
    format: Option<Format>,
    /// Length in seconds of demo time, more than 0 and at most 120; the recording has
    /// round(SECONDS x FPS) frames, at least one [default: the title card's and the script's].
    #[arg(long, allow_negative_numbers = true, value_parser = parse_seconds)]
    seconds: Option<f32>,
    /// Frames per second, 1 to 60 (50 for a GIF): each frame advances the demo 1/FPS s.
    #[arg(long, default_value_t = 30, allow_negative_numbers = true,
          value_parser = super::whole_number(1, MAX_FPS, "frames per second"))]
    fps: usize,
    /// Window size in pixels, WxH, at most 3840x2160 pixels in all.
    #[arg(long, default_value = "1280x720", allow_hyphen_values = true, value_parser = parse_record_size)]
    size: [u32; 2],
    /// Presenter keys to press before the first frame, comma-separated egui key names (e.g.
    /// V,E), as in kaiten shot.
    #[arg(long, value_delimiter = ',', value_parser = super::parse_key)]
    keys: Vec<egui::Key>,
    /// Leave out the demo's title card (its claim, on screen for the first seconds as in the
    /// window): the recording starts on the demo itself.
    #[arg(long)]
    no_title_card: bool,
    /// Record the demo standing still (the keys of --keys pressed, nothing else done) rather
    /// than playing its script.
    #[arg(long)]
    no_script: bool,
    /// Print where each recording's frames spent their time on stderr (median milliseconds a
    /// frame: drawing, readback, the writer's encoding) and the run's wall and CPU time.
    #[arg(long)]
    timing: bool,
    #[command(flatten)]
    viewer: ViewerArgs,
}

/// Parses `--seconds`: finite, more than 0, at most [`MAX_SECONDS`].
fn parse_seconds(s: &str) -> Result<f32, String> {
    let bad = || format!("expected seconds, a number more than 0 and at most {MAX_SECONDS}");
    let t: f32 = s.trim().parse().map_err(|_| bad())?;
    if t > 0.0 && t <= MAX_SECONDS {
        Ok(t)
    } else {
        Err(bad())
    }
}

/// Parses `--size` as `kaiten shot` does, with at most [`MAX_PIXELS`] pixels.
fn parse_record_size(s: &str) -> Result<[u32; 2], String> {
    let [w, h] = super::parse_size(s)?;
    if u64::from(w) * u64::from(h) > MAX_PIXELS {
        return Err(format!(
            "size {s:?} is too big for a recording: at most 3840x2160 pixels in all"
        ));
    }
    Ok([w, h])
}

/// Where one recording goes.
enum Output {
    /// One animated file.
    File(PathBuf, Format),
    /// Numbered PNGs `ID-0001.png ...` in a directory.
    Frames(PathBuf),
}

/// What `--out` asks for: a directory (a trailing slash, or one that exists) or a file named
/// `.gif` or `.png`; anything else is refused, naming it.
fn output_of(out: &Path) -> anyhow::Result<Output> {
    let text = out.as_os_str().to_string_lossy();
    if text.ends_with('/') || text.ends_with(std::path::MAIN_SEPARATOR) || out.is_dir() {
        return Ok(Output::Frames(out.to_path_buf()));
    }
    let ext = out
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    match ext.as_deref() {
        Some("gif") => Ok(Output::File(out.to_path_buf(), Format::Gif)),
        Some("png") => Ok(Output::File(out.to_path_buf(), Format::Png)),
        Some("mp4") => Ok(Output::File(out.to_path_buf(), Format::Mp4)),
        _ => bail!(
            "--out {}: expected FILE.mp4 (H.264 video), FILE.gif (animated GIF), FILE.png \
             (animated PNG) or a directory DIR/ (numbered PNGs)",
            out.display()
        ),
    }
}

/// Runs `kaiten record`.
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    if args.format.is_some() && args.all.is_none() {
        bail!(
            "--format is for --all; with --demo, --out says the format (FILE.mp4, FILE.gif, \
             FILE.png or DIR/)"
        );
    }
    // Each job: the entry, the name its frames take (`--all`: its place in the talk first),
    // where it goes.
    let jobs: Vec<(&'static Entry, String, Output)> = match (&args.demo, &args.all, &args.out) {
        (Some(id), None, Some(out)) => {
            let Some(index) = REGISTRY.index_of(id) else {
                bail!("unknown demo {id:?}; demos: {}", REGISTRY.ids());
            };
            let entry = &REGISTRY[index];
            vec![(entry, entry.id.to_string(), output_of(out)?)]
        }
        (None, Some(dir), None) => {
            let format = args.format.unwrap_or(Format::Mp4);
            REGISTRY
                .iter()
                .enumerate()
                .map(|(i, e)| {
                    let name = format!("{:02}-{}", i + 1, e.id);
                    let out = match format {
                        Format::Frames => Output::Frames(dir.clone()),
                        _ => {
                            let ext = match format {
                                Format::Mp4 => "mp4",
                                Format::Gif => "gif",
                                _ => "png",
                            };
                            Output::File(dir.join(format!("{name}.{ext}")), format)
                        }
                    };
                    (e, name, out)
                })
                .collect()
        }
        _ => bail!(
            "kaiten record needs --demo ID --out FILE.mp4|FILE.gif|FILE.png|DIR/, or --all DIR"
        ),
    };
    let fps = args.fps as u32;
    let gif = jobs
        .iter()
        .any(|(_, _, out)| matches!(out, Output::File(_, Format::Gif)));
    if gif && fps > MAX_GIF_FPS {
        bail!(
            "--fps {fps} is too high for a GIF: its frame delays are whole hundredths of a \
             second and players slow down delays under 2/100 s; use --fps {MAX_GIF_FPS} or less, \
             or an animated PNG (FILE.png, --format png)"
        );
    }
    let mp4 = jobs
        .iter()
        .any(|(_, _, out)| matches!(out, Output::File(_, Format::Mp4)));
    if mp4 && (args.size[0] % 2 == 1 || args.size[1] % 2 == 1) {
        bail!(
            "--size {}x{} cannot be an MP4: H.264 stores colour at half resolution, so the \
             width and height must be even",
            args.size[0],
            args.size[1]
        );
    }
    let seconds = |entry: &Entry| {
        args.seconds.unwrap_or_else(|| {
            let card = if !args.no_title_card && entry.claim().is_some() {
                kaiten::shell::CARD_SECS
            } else {
                0.0
            };
            card + entry.script.secs
        })
    };
    let frames = |entry: &Entry| ((seconds(entry) * fps as f32).round() as usize).max(1);
    for dir in args
        .all
        .iter()
        .chain(jobs.iter().filter_map(|(_, _, out)| match out {
            Output::Frames(dir) => Some(dir),
            Output::File(..) => None,
        }))
    {
        std::fs::create_dir_all(dir)
            .with_context(|| format!("{}: cannot create the directory", dir.display()))?;
    }
    let total: usize = jobs.iter().map(|(entry, _, _)| frames(entry)).sum();
    let bar = super::out::progress(total, "frames");
    let settings = kaiten::settings::Settings::default();
    let run_start = Instant::now();
    // A recording is written beside its target and renamed over it when whole: a failed run
    // leaves the previous backup as it was, never half a file. The --all set is one batch:
    // its files replace the previous set only once every recording is whole.
    let batch = args.all.is_some().then(kaiten::files::Batch::begin);
    let mut written = Vec::new();
    for (entry, name, out) in &jobs {
        let (id, frames) = (entry.id, frames(entry));
        bar.set_message(id);
        let start = Instant::now();
        let (what, timing) = record(&args, id, name, out, frames, &bar, &settings)?;
        bar.suspend(|| {
            kaiten::files::stderr_line(format_args!(
                "kaiten record: {id}: {frames} frames ({} s at {fps} fps, {}x{}) in {:.1} s",
                seconds(entry),
                args.size[0],
                args.size[1],
                start.elapsed().as_secs_f64()
            ));
            if args.timing {
                kaiten::files::stderr_line(format_args!("kaiten record: {id}: {}", timing.line()));
            }
        });
        written.push(what);
    }
    if let Some(batch) = batch {
        batch.commit().context("cannot replace the recordings")?;
    }
    bar.finish_and_clear();
    if args.timing {
        kaiten::files::stderr_line(format_args!(
            "kaiten record: {total} frames in {:.1} s, {:.1} s of CPU time (user + system, \
             every thread)",
            run_start.elapsed().as_secs_f64(),
            cpu_secs()
        ));
    }
    for what in written {
        super::out::line(format_args!("{what}"))?;
    }
    Ok(ExitCode::SUCCESS)
}

/// Records `frames` frames of demo `id` into `out`, in a viewer of its own (so a recording
/// made by `--all` is the same as one made alone); returns what was written, for stdout, and
/// where the frames' time went.
fn record(
    args: &Args,
    id: &str,
    name: &str,
    out: &Output,
    frames: usize,
    bar: &ProgressBar,
    settings: &kaiten::settings::Settings,
) -> anyhow::Result<(String, Timing)> {
    let mut headless = Headless::with_msaa(args.size, args.viewer.msaa.unwrap_or_default())?;
    headless.set_deterministic(true);
    // As the window shows it: a demo opens with its title card.
    headless.viewer().set_title_cards(!args.no_title_card);
    headless.viewer().set_look(args.viewer.look(settings));
    let files = args.viewer.files();
    if !files.is_empty() {
        headless.open_as(&files)?;
    }
    headless.viewer().select(id).map_err(anyhow::Error::msg)?;
    for &key in &args.keys {
        headless.press(key);
    }
    if !args.keys.is_empty() {
        // The keys act in a frame of their own before the clock runs (as kaiten shot does),
        // before the script starts: a presenter's key would hand a playing script back.
        headless.frame(0.0);
    }
    if !args.no_script {
        // It waits for the title card, then plays on the demo clock as the frames advance it.
        headless.viewer().play_script();
    }
    let sink = Recording::create(out, name, args.size, args.fps as u32, frames)?;
    // Two threads: this one steps, draws and reads back frame n + 1 while the writer encodes
    // frame n. The writer takes the frames in order, so the file is the one a single thread
    // would write; at most one frame waits between the two.
    let (to_writer, from_renderer) = std::sync::mpsc::sync_channel::<Vec<u8>>(1);
    let writer = std::thread::Builder::new()
        .name("kaiten record: encoder".into())
        .spawn(move || write_frames(sink, frames, from_renderer))
        .context("cannot start the encoder's thread")?;
    let mut timing = Timing::default();
    let dt = 1.0 / args.fps as f32;
    let rendered = (|| {
        for i in 0..frames {
            let start = Instant::now();
            let rgba = if i == 0 {
                headless.shot(id, 0.0)?
            } else {
                headless.advance_drawn(dt)?;
                let drawn = Instant::now();
                let rgba = headless.read_frame()?;
                timing.draw.push((drawn - start).as_secs_f64());
                timing.read.push(drawn.elapsed().as_secs_f64());
                rgba
            };
            let sent = Instant::now();
            if to_writer.send(rgba).is_err() {
                // The writer stopped on an error, which its join below returns.
                break;
            }
            if i > 0 {
                timing.wait.push(sent.elapsed().as_secs_f64());
                timing.frame.push(start.elapsed().as_secs_f64());
            }
            bar.inc(1);
        }
        anyhow::Ok(())
    })();
    drop(to_writer);
    let written = writer
        .join()
        .map_err(|_| anyhow::anyhow!("{name}: the encoder's thread panicked"))?;
    // A drawing error comes first: the writer then only saw its frames stop.
    rendered?;
    let (path, encode) = written?;
    timing.encode = encode;
    Ok((path, timing))
}

/// The writer's thread: every frame of `frames` into `sink`, in order, then the file ended and
/// renamed over its target; the seconds each frame took to encode. If the frames stop early
/// (the renderer failed) the file is left unwritten.
fn write_frames(
    mut sink: Recording,
    frames: usize,
    from_renderer: std::sync::mpsc::Receiver<Vec<u8>>,
) -> anyhow::Result<(String, Vec<f64>)> {
    let mut encode = Vec::with_capacity(frames);
    for mut rgba in from_renderer {
        let start = Instant::now();
        // The window is opaque: every format stores it so.
        for alpha in rgba.iter_mut().skip(3).step_by(4) {
            *alpha = 255;
        }
        sink.frame(&rgba)?;
        encode.push(start.elapsed().as_secs_f64());
    }
    if encode.len() < frames {
        bail!("the recording stopped after {} frames", encode.len());
    }
    Ok((sink.finish()?, encode))
}

/// Where a recording's frames spent their time, in seconds a frame (`--timing`); frame 0 (a
/// shot, drawn several times to settle the layout) is left out.
#[derive(Default)]
struct Timing {
    /// The demo stepped, the frame laid out and its drawing submitted.
    draw: Vec<f64>,
    /// The GPU finishing the frame and its pixels copied back.
    read: Vec<f64>,
    /// The renderer waiting for the writer to take the frame.
    wait: Vec<f64>,
    /// The renderer's whole frame (the three above).
    frame: Vec<f64>,
    /// The writer's colour conversion, encoding and muxing of a frame (its own thread).
    encode: Vec<f64>,
}

impl Timing {
    /// The medians in milliseconds, as one line.
    fn line(&self) -> String {
        let median = |v: &[f64]| {
            let mut v = v.to_vec();
            v.sort_by(f64::total_cmp);
            v.get(v.len() / 2).map_or(0.0, |m| m * 1e3)
        };
        format!(
            "median a frame: {:.1} ms (draw {:.1} ms, readback {:.1} ms, waiting for the \
             writer {:.1} ms); writer: {:.1} ms (colour conversion, H.264 or other encoding, \
             muxing; its own thread)",
            median(&self.frame),
            median(&self.draw),
            median(&self.read),
            median(&self.wait),
            median(&self.encode),
        )
    }
}

/// User and system CPU seconds of this process so far (every thread, the software
/// rasteriser's included).
fn cpu_secs() -> f64 {
    // SAFETY: getrusage only writes the struct it is given.
    let mut usage: libc::rusage = unsafe { std::mem::zeroed() };
    if unsafe { libc::getrusage(libc::RUSAGE_SELF, &mut usage) } != 0 {
        return f64::NAN;
    }
    let secs = |t: libc::timeval| t.tv_sec as f64 + t.tv_usec as f64 * 1e-6;
    secs(usage.ru_utime) + secs(usage.ru_stime)
}

/// An encoder that takes frames one at a time.
enum Sink {
    Gif {
        encoder: gif::Encoder<BufWriter<File>>,
        file: Replace,
        path: PathBuf,
        previous: Vec<u8>,
    },
    Apng {
        writer: png::Writer<BufWriter<File>>,
        file: Replace,
        path: PathBuf,
        previous: Vec<u8>,
    },
    Frames {
        dir: PathBuf,
        id: String,
    },
    Mp4(Box<Mp4Sink>),
}

/// The state every sink shares: size, rate and the frame count so far.
struct Recording {
    sink: Sink,
    size: [u32; 2],
    fps: u32,
    index: usize,
    scratch: Vec<u8>,
}

impl Recording {
    /// A recording into `out`, its file created.
    fn create(
        out: &Output,
        id: &str,
        size: [u32; 2],
        fps: u32,
        frames: usize,
    ) -> anyhow::Result<Recording> {
        let create = |path: &Path| {
            let file = Replace::create(path)
                .with_context(|| format!("{}: cannot create", path.display()))?;
            let handle = file
                .handle()
                .with_context(|| format!("{}: cannot create", path.display()))?;
            anyhow::Ok((file, BufWriter::new(handle)))
        };
        let sink = match out {
            Output::File(path, Format::Gif) => {
                let (file, writer) = create(path)?;
                let mut encoder = gif::Encoder::new(writer, size[0] as u16, size[1] as u16, &[])
                    .with_context(|| format!("{}: cannot write GIF", path.display()))?;
                encoder
                    .set_repeat(gif::Repeat::Infinite)
                    .with_context(|| format!("{}: cannot write GIF", path.display()))?;
                Sink::Gif {
                    encoder,
                    file,
                    path: path.clone(),
                    previous: Vec::new(),
                }
            }
            Output::File(path, Format::Mp4) => {
                Sink::Mp4(Box::new(Mp4Sink::create(create(path)?, path, size, fps)?))
            }
            Output::File(path, _) => {
                let png_error = |e| anyhow::anyhow!("{}: cannot write PNG: {e}", path.display());
                let (file, writer) = create(path)?;
                let mut encoder = png_encoder(writer, size);
                encoder.set_animated(frames as u32, 0).map_err(png_error)?;
                encoder.set_frame_delay(1, fps as u16).map_err(png_error)?;
                encoder
                    .set_dispose_op(png::DisposeOp::None)
                    .map_err(png_error)?;
                encoder
                    .set_blend_op(png::BlendOp::Over)
                    .map_err(png_error)?;
                Sink::Apng {
                    writer: encoder.write_header().map_err(png_error)?,
                    file,
                    path: path.clone(),
                    previous: Vec::new(),
                }
            }
            Output::Frames(dir) => Sink::Frames {
                dir: dir.clone(),
                id: id.to_string(),
            },
        };
        Ok(Recording {
            sink,
            size,
            fps,
            index: 0,
            scratch: Vec::new(),
        })
    }
}

/// A PNG encoder for RGBA8 frames of `size`, compressed fast (a recording has hundreds).
fn png_encoder<W: std::io::Write>(w: W, size: [u32; 2]) -> png::Encoder<'static, W> {
    let mut encoder = png::Encoder::new(w, size[0], size[1]);
    encoder.set_color(png::ColorType::Rgba);
    encoder.set_depth(png::BitDepth::Eight);
    encoder.set_compression(png::Compression::Fast);
    encoder
}

impl Recording {
    /// Encodes the next frame (RGBA8 rows of the recording's size).
    fn frame(&mut self, rgba: &[u8]) -> anyhow::Result<()> {
        let [w, h] = self.size;
        let (width, height) = (w as usize, h as usize);
        let index = self.index;
        self.index += 1;
        match &mut self.sink {
            Sink::Gif {
                encoder,
                path,
                previous,
                ..
            } => {
                // Delays are whole hundredths: frame i starts at round(100 i / fps) cs, so
                // they add up to the demo's time with no drift.
                let fps = self.fps as usize;
                let start_cs = |i: usize| (i * 200 + fps) / (2 * fps);
                let rect = changed(previous, rgba, width, height);
                let [x, y, cw, ch] = rect;
                let (palette, indices, transparent) = quantize(previous, rgba, width, rect);
                let frame = gif::Frame {
                    left: x as u16,
                    top: y as u16,
                    width: cw as u16,
                    height: ch as u16,
                    delay: (start_cs(index + 1) - start_cs(index)) as u16,
                    dispose: gif::DisposalMethod::Keep,
                    transparent,
                    palette: Some(palette),
                    buffer: std::borrow::Cow::Owned(indices),
                    ..gif::Frame::default()
                };
                encoder
                    .write_frame(&frame)
                    .with_context(|| format!("{}: cannot write GIF", path.display()))?;
                keep(previous, rgba);
            }
            Sink::Apng {
                writer,
                path,
                previous,
                ..
            } => {
                let png_error = |e| anyhow::anyhow!("{}: cannot write PNG: {e}", path.display());
                let rect = changed(previous, rgba, width, height);
                delta(previous, rgba, width, rect, &mut self.scratch);
                let [x, y, cw, ch] = rect;
                if index > 0 {
                    writer.reset_frame_position().map_err(png_error)?;
                    writer
                        .set_frame_dimension(cw as u32, ch as u32)
                        .map_err(png_error)?;
                    writer
                        .set_frame_position(x as u32, y as u32)
                        .map_err(png_error)?;
                }
                writer.write_image_data(&self.scratch).map_err(png_error)?;
                keep(previous, rgba);
            }
            Sink::Mp4(sink) => sink.frame(rgba)?,
            Sink::Frames { dir, id } => {
                let path = dir.join(format!("{id}-{:04}.png", index + 1));
                let png_error = |e| anyhow::anyhow!("{}: cannot write PNG: {e}", path.display());
                let file = Replace::create(&path)
                    .with_context(|| format!("{}: cannot create", path.display()))?;
                let mut buffered = BufWriter::new(file);
                let mut writer = png_encoder(&mut buffered, self.size)
                    .write_header()
                    .map_err(png_error)?;
                writer.write_image_data(rgba).map_err(png_error)?;
                writer.finish().map_err(png_error)?;
                buffered
                    .into_inner()
                    .map_err(|e| e.into_error())
                    .and_then(Replace::commit)
                    .with_context(|| format!("{}: cannot write PNG", path.display()))?;
            }
        }
        Ok(())
    }

    /// Ends the file; returns what was written.
    fn finish(self) -> anyhow::Result<String> {
        match self.sink {
            Sink::Gif {
                encoder,
                file,
                path,
                ..
            } => {
                use std::io::Write;
                let cannot = || format!("{}: cannot write GIF", path.display());
                let mut w = encoder.into_inner().with_context(cannot)?;
                w.flush()
                    .and_then(|()| file.commit())
                    .with_context(cannot)?;
                Ok(path.display().to_string())
            }
            Sink::Apng {
                writer, file, path, ..
            } => {
                writer
                    .finish()
                    .map_err(|e| anyhow::anyhow!("{}: cannot write PNG: {e}", path.display()))?;
                file.commit()
                    .with_context(|| format!("{}: cannot write PNG", path.display()))?;
                Ok(path.display().to_string())
            }
            Sink::Mp4(sink) => sink.finish(),
            Sink::Frames { dir, id } => Ok(format!(
                "{} .. {id}-{:04}.png",
                dir.join(format!("{id}-0001.png")).display(),
                self.index
            )),
        }
    }
}

/// Seconds between key frames of an MP4, where a player can seek to.
const MP4_KEY_FRAME_SECS: u32 = 2;

/// An H.264 encoder (OpenH264, built from source) feeding an MP4 muxer. Every input to both is
/// fixed by the recording: timestamps are frame numbers at the frame rate (the MP4's
/// timescale), one encoder thread, no creation date (the muxer writes 0), so the same frames
/// give the same bytes. Each encoded frame is held until the next one arrives, so a frame the
/// encoder drops lengthens the one before it.
struct Mp4Sink {
    encoder: openh264::encoder::Encoder,
    /// The file being written beside the target, renamed over it when the movie is whole.
    replace: Replace,
    muxer: Option<mp4::Mp4Writer<BufWriter<File>>>,
    /// The writer until the first frame gives the stream's SPS and PPS the track needs.
    file: Option<BufWriter<File>>,
    path: PathBuf,
    size: [u32; 2],
    fps: u32,
    index: u64,
    /// The last frame's sample, written when its length is known.
    pending: Option<mp4::Mp4Sample>,
    /// The frame in YUV 4:2:0, the encoder's input (one buffer, reused).
    yuv: openh264::formats::YUVBuffer,
}

impl Mp4Sink {
    /// An encoder for frames of `size` at `fps`, writing into `file` (at `path`).
    fn create(
        (replace, file): (Replace, BufWriter<File>),
        path: &Path,
        size: [u32; 2],
        fps: u32,
    ) -> anyhow::Result<Mp4Sink> {
        use openh264::encoder::{
            EncoderConfig, FrameRate, IntraFramePeriod, RateControlMode, UsageType, VuiConfig,
        };
        // No rate control: every frame at the encoder's fixed quantiser (26), none dropped. The
        // slides and panels are flat colour and sharp text, which it keeps legible in a few
        // megabytes a demo; a rate controller would only add a dependence on its history.
        // Camera usage, not screen content: the screen-content mode's feature-based motion
        // search took twice the time a frame (OpenH264 built without assembly runs its C
        // loops) for the same quality (PSNR within 0.3 dB, the file within 5 %;
        // docs/recording.md).
        let config = EncoderConfig::new()
            .usage_type(UsageType::CameraVideoRealTime)
            .rate_control_mode(RateControlMode::Off)
            .max_frame_rate(FrameRate::from_hz(fps as f32))
            .skip_frames(false)
            // One quantiser over the whole picture: text keeps the same sharpness everywhere.
            .adaptive_quantization(false)
            .background_detection(false)
            .num_threads(1)
            .intra_frame_period(IntraFramePeriod::from_num_frames(MP4_KEY_FRAME_SECS * fps))
            // The crate's RGB to YUV conversion below is BT.601's, limited range.
            .vui(VuiConfig::bt601());
        let encoder = openh264::encoder::Encoder::with_api_config(
            openh264::OpenH264API::from_source(),
            config,
        )
        .map_err(|e| anyhow::anyhow!("{}: cannot start the H.264 encoder: {e}", path.display()))?;
        Ok(Mp4Sink {
            encoder,
            replace,
            muxer: None,
            file: Some(file),
            path: path.to_path_buf(),
            size,
            fps,
            index: 0,
            pending: None,
            yuv: openh264::formats::YUVBuffer::new(size[0] as usize, size[1] as usize),
        })
    }

    fn error(&self, what: impl std::fmt::Display) -> anyhow::Error {
        anyhow::anyhow!("{}: cannot write MP4: {what}", self.path.display())
    }

    /// Encodes one RGBA8 frame.
    fn frame(&mut self, rgba: &[u8]) -> anyhow::Result<()> {
        let [w, h] = self.size;
        let rgb = openh264::formats::RgbaSliceU8::new(rgba, (w as usize, h as usize));
        // The crate's integer conversion of contiguous rows: AVX2 where the CPU has it, else
        // scalar, the same integers either way, so the frame's YUV is the same on any CPU.
        self.yuv.read_rgba8(rgb);
        let millis = self.index * 1000 / u64::from(self.fps);
        let stream = self
            .encoder
            .encode_at(&self.yuv, openh264::Timestamp::from_millis(millis))
            .map_err(|e| anyhow::anyhow!("{}: H.264 encoder: {e}", self.path.display()))?;
        let sync = matches!(
            stream.frame_type(),
            openh264::encoder::FrameType::IDR | openh264::encoder::FrameType::I
        );
        // Annex B NAL units (start codes) to MP4's length-prefixed ones; SPS and PPS go in the
        // track's header.
        let (mut sample, mut sps, mut pps) = (Vec::new(), None, None);
        for l in 0..stream.num_layers() {
            let Some(layer) = stream.layer(l) else {
                continue;
            };
            for n in 0..layer.nal_count() {
                let Some(nal) = layer.nal_unit(n) else {
                    continue;
                };
                let nal = strip_start_code(nal);
                match nal.first().map(|b| b & 0x1f) {
                    None => {}
                    Some(7) => sps = Some(nal.to_vec()),
                    Some(8) => pps = Some(nal.to_vec()),
                    Some(_) => {
                        sample.extend_from_slice(&(nal.len() as u32).to_be_bytes());
                        sample.extend_from_slice(nal);
                    }
                }
            }
        }
        if self.muxer.is_none() {
            let (Some(sps), Some(pps)) = (sps, pps) else {
                return Err(self.error("the encoder's first frame has no SPS and PPS"));
            };
            self.start(sps, pps)?;
        }
        let index = self.index;
        self.index += 1;
        if sample.is_empty() {
            // A dropped frame: the last one stays on screen for it.
            if let Some(p) = &mut self.pending {
                p.duration += 1;
            }
            return Ok(());
        }
        self.flush_pending()?;
        self.pending = Some(mp4::Mp4Sample {
            start_time: index,
            duration: 1,
            rendering_offset: 0,
            is_sync: sync,
            bytes: bytes::Bytes::from(sample),
        });
        Ok(())
    }

    /// Starts the MP4 with its one video track. The movie's timescale is the frame rate too:
    /// the muxer adds each sample's duration to the track header in the movie's units, rounded
    /// down: at 1000 a frame of a 30 fps movie would count 33 ms, and 600 frames 19.8 s.
    fn start(&mut self, sps: Vec<u8>, pps: Vec<u8>) -> anyhow::Result<()> {
        let brand = |s: &str| s.parse::<mp4::FourCC>();
        let config = mp4::Mp4Config {
            major_brand: brand("isom").map_err(|e| self.error(e))?,
            minor_version: 512,
            compatible_brands: ["isom", "iso2", "avc1", "mp41"]
                .iter()
                .map(|&b| brand(b))
                .collect::<Result<_, _>>()
                .map_err(|e| self.error(e))?,
            timescale: self.fps,
        };
        let file = self
            .file
            .take()
            .ok_or_else(|| self.error("started twice"))?;
        let mut muxer = mp4::Mp4Writer::write_start(file, &config).map_err(|e| self.error(e))?;
        let track = mp4::TrackConfig {
            track_type: mp4::TrackType::Video,
            timescale: self.fps,
            language: "und".to_string(),
            media_conf: mp4::MediaConfig::AvcConfig(mp4::AvcConfig {
                width: self.size[0] as u16,
                height: self.size[1] as u16,
                seq_param_set: sps,
                pic_param_set: pps,
            }),
        };
        muxer.add_track(&track).map_err(|e| self.error(e))?;
        self.muxer = Some(muxer);
        Ok(())
    }

    /// Writes the held sample.
    fn flush_pending(&mut self) -> anyhow::Result<()> {
        if let (Some(sample), Some(muxer)) = (self.pending.take(), self.muxer.as_mut()) {
            muxer
                .write_sample(1, &sample)
                .map_err(|e| anyhow::anyhow!("{}: cannot write MP4: {e}", self.path.display()))?;
        }
        Ok(())
    }

    /// Writes the last sample and the MP4's index; returns the path.
    fn finish(mut self) -> anyhow::Result<String> {
        use std::io::Write;
        self.flush_pending()?;
        let mut muxer = self.muxer.take().ok_or_else(|| self.error("no frame"))?;
        muxer.write_end().map_err(|e| self.error(e))?;
        muxer.into_writer().flush().map_err(|e| self.error(e))?;
        let path = self.path.display().to_string();
        self.replace
            .commit()
            .map_err(|e| anyhow::anyhow!("{path}: cannot write MP4: {e}"))?;
        Ok(path)
    }
}

/// A NAL unit without its Annex B start code (`00 00 01` or `00 00 00 01`).
fn strip_start_code(nal: &[u8]) -> &[u8] {
    nal.strip_prefix(&[0, 0, 0, 1])
        .or_else(|| nal.strip_prefix(&[0, 0, 1]))
        .unwrap_or(nal)
}

/// The rectangle `[x, y, w, h]` of `rgba` to encode after `previous`: all of it for the first
/// frame, else the smallest one holding every pixel that changed (one pixel when none did: a
/// frame still has to be written for its delay).
fn changed(previous: &[u8], rgba: &[u8], width: usize, height: usize) -> [usize; 4] {
    if previous.len() != rgba.len() {
        return [0, 0, width, height];
    }
    let row = width * 4;
    let differs = |y: usize| previous[y * row..(y + 1) * row] != rgba[y * row..(y + 1) * row];
    let Some(top) = (0..height).find(|&y| differs(y)) else {
        return [0, 0, 1, 1];
    };
    let bottom = (top..height).rev().find(|&y| differs(y)).unwrap_or(top);
    let (mut left, mut right) = (width, 0);
    for y in top..=bottom {
        let (a, b) = (
            &previous[y * row..(y + 1) * row],
            &rgba[y * row..(y + 1) * row],
        );
        let pixel_differs = |x: usize| a[x * 4..x * 4 + 4] != b[x * 4..x * 4 + 4];
        if let Some(x) = (0..left).find(|&x| pixel_differs(x)) {
            left = x;
        }
        if let Some(x) = (right..width).rev().find(|&x| pixel_differs(x)) {
            right = x + 1;
        }
    }
    [
        left,
        top,
        right.saturating_sub(left).max(1),
        bottom - top + 1,
    ]
}

/// The pixels of the rectangle `[x, y, w, h]` of RGBA8 rows `width` pixels wide, each with
/// whether it is the same in `previous` (never, when there is no previous frame).
fn pixels<'a>(
    previous: &'a [u8],
    rgba: &'a [u8],
    width: usize,
    [x, y, w, h]: [usize; 4],
) -> impl Iterator<Item = (&'a [u8], bool)> + 'a {
    (y..y + h).flat_map(move |row| {
        let start = (row * width + x) * 4;
        let now = rgba[start..start + w * 4].chunks_exact(4);
        let before = previous
            .get(start..start + w * 4)
            .map(|b| b.chunks_exact(4).map(Some).collect::<Vec<_>>())
            .unwrap_or_else(|| vec![None; w]);
        now.zip(before)
            .map(|(p, b)| (p, b == Some(p)))
            .collect::<Vec<_>>()
    })
}

/// The APNG frame of the rectangle `rect`: changed pixels opaque, unchanged ones fully
/// transparent, so that the frame blended over the last one gives this one and the runs of
/// zeros compress well.
fn delta(previous: &[u8], rgba: &[u8], width: usize, rect: [usize; 4], out: &mut Vec<u8>) {
    out.clear();
    for (p, same) in pixels(previous, rgba, width, rect) {
        if same {
            out.extend_from_slice(&[0; 4]);
        } else {
            out.extend_from_slice(&[p[0], p[1], p[2], 255]);
        }
    }
}

/// The GIF frame of the rectangle `rect`: an RGB palette, one index per pixel and the
/// transparent index, which the unchanged pixels take so that the last frame shows through.
/// At most 255 changed colours are kept exactly; more are quantised to 255 (NeuQuant, as the
/// `gif` crate does), from the changed pixels only.
fn quantize(
    previous: &[u8],
    rgba: &[u8],
    width: usize,
    rect: [usize; 4],
) -> (Vec<u8>, Vec<u8>, Option<u8>) {
    let mut changed = Vec::new();
    let mut colours = std::collections::BTreeMap::new();
    let mut any_same = false;
    for (p, same) in pixels(previous, rgba, width, rect) {
        if same {
            any_same = true;
        } else {
            changed.extend_from_slice(&[p[0], p[1], p[2], 255]);
            if colours.len() <= 255 {
                colours.insert([p[0], p[1], p[2]], 0u8);
            }
        }
    }
    let exact = colours.len() <= 255;
    let quantiser = (!exact).then(|| color_quant::NeuQuant::new(10, 255, &changed));
    let mut palette: Vec<u8> = match &quantiser {
        Some(nq) => nq.color_map_rgb(),
        None => {
            for (i, v) in colours.values_mut().enumerate() {
                *v = i as u8;
            }
            colours.keys().flatten().copied().collect()
        }
    };
    let index = |p: &[u8]| match &quantiser {
        Some(nq) => nq.index_of(&[p[0], p[1], p[2], 255]) as u8,
        None => colours[&[p[0], p[1], p[2]]],
    };
    let transparent = any_same.then(|| {
        let t = (palette.len() / 3) as u8;
        palette.extend_from_slice(&[0, 0, 0]);
        t
    });
    let indices = pixels(previous, rgba, width, rect)
        .map(|(p, same)| match (same, transparent) {
            (true, Some(t)) => t,
            _ => index(p),
        })
        .collect();
    (palette, indices, transparent)
}

/// Keeps `rgba` as the previous frame, reusing the buffer.
fn keep(previous: &mut Vec<u8>, rgba: &[u8]) {
    previous.clear();
    previous.extend_from_slice(rgba);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_changed_rectangle_holds_every_changed_pixel_and_no_more() {
        let (w, h) = (5, 4);
        let a = vec![0u8; w * h * 4];
        let mut b = a.clone();
        assert_eq!(changed(&[], &a, w, h), [0, 0, 5, 4]);
        assert_eq!(changed(&a, &b, w, h), [0, 0, 1, 1]);
        b[(w + 3) * 4] = 9; // (3, 1)
        b[(2 * w + 1) * 4 + 2] = 9; // (1, 2)
        assert_eq!(changed(&a, &b, w, h), [1, 1, 3, 2]);
        let mut out = Vec::new();
        delta(&a, &b, w, [1, 1, 3, 2], &mut out);
        assert_eq!(out.len(), 3 * 2 * 4);
        // (3, 1) changed: opaque; (1, 1) did not: transparent.
        assert_eq!(out[2 * 4..3 * 4], [9, 0, 0, 255]);
        assert_eq!(out[..4], [0; 4]);
        let (palette, indices, transparent) = quantize(&a, &b, w, [1, 1, 3, 2]);
        assert_eq!(
            transparent,
            Some(2),
            "two changed colours, then the transparent one"
        );
        assert_eq!(palette.len(), 3 * 3);
        assert_eq!(indices.len(), 6);
        assert_eq!(indices.iter().filter(|&&i| i == 2).count(), 4);
    }

    #[test]
    fn out_is_a_gif_a_png_or_a_directory() {
        assert!(matches!(
            output_of(Path::new("a.GIF")),
            Ok(Output::File(_, Format::Gif))
        ));
        assert!(matches!(
            output_of(Path::new("a.png")),
            Ok(Output::File(_, Format::Png))
        ));
        assert!(matches!(
            output_of(Path::new("dir/")),
            Ok(Output::Frames(_))
        ));
        assert!(matches!(
            output_of(Path::new("a.mp4")),
            Ok(Output::File(_, Format::Mp4))
        ));
        let err = output_of(Path::new("a.webm")).err().expect("refused");
        assert!(err.to_string().contains("--out a.webm"), "{err}");
        assert_eq!(strip_start_code(&[0, 0, 0, 1, 0x65, 9]), [0x65, 9]);
        assert_eq!(strip_start_code(&[0, 0, 1, 0x41]), [0x41]);
    }

    #[test]
    fn the_colour_conversion_is_bt601_in_integers_whatever_the_cpu() {
        // The crate's conversion of contiguous rows (AVX2 on this machine, over the tail of a
        // row too) against BT.601's limited-range integer form written out here: a CPU
        // without AVX2 runs the crate's scalar path on the same integers, so it writes the
        // same YUV and the same video.
        let (w, h) = (104, 6);
        let mut seed = 0x2545_f491_u32;
        let rgba: Vec<u8> = (0..w * h * 4)
            .map(|i| {
                seed ^= seed << 13;
                seed ^= seed >> 17;
                seed ^= seed << 5;
                // Black and white corners as well as noise.
                match i / 4 {
                    0 => 0,
                    1 => 255,
                    _ => (seed >> 24) as u8,
                }
            })
            .collect();
        let mut yuv = openh264::formats::YUVBuffer::new(w, h);
        yuv.read_rgba8(openh264::formats::RgbaSliceU8::new(&rgba, (w, h)));
        use openh264::formats::YUVSource;
        let px = |x: usize, y: usize| {
            let p = &rgba[(y * w + x) * 4..][..3];
            [i32::from(p[0]), i32::from(p[1]), i32::from(p[2])]
        };
        for y in 0..h {
            for x in 0..w {
                let [r, g, b] = px(x, y);
                let expected = ((66 * r + 129 * g + 25 * b) >> 8) + 16;
                assert_eq!(i32::from(yuv.y()[y * w + x]), expected, "Y at ({x}, {y})");
            }
        }
        for y in 0..h / 2 {
            for x in 0..w / 2 {
                let quad = [
                    px(2 * x, 2 * y),
                    px(2 * x + 1, 2 * y),
                    px(2 * x, 2 * y + 1),
                    px(2 * x + 1, 2 * y + 1),
                ];
                let [r, g, b] = [0, 1, 2].map(|c| (quad.iter().map(|p| p[c]).sum::<i32>() + 2) / 4);
                let u = ((-38 * r - 74 * g + 112 * b) >> 8) + 128;
                let v = ((112 * r - 94 * g - 18 * b) >> 8) + 128;
                assert_eq!(i32::from(yuv.u()[y * w / 2 + x]), u, "U at ({x}, {y})");
                assert_eq!(i32::from(yuv.v()[y * w / 2 + x]), v, "V at ({x}, {y})");
            }
        }
    }

    #[test]
    fn seconds_and_sizes_are_bounded() {
        assert!(parse_seconds("0").is_err());
        assert!(parse_seconds("nan").is_err());
        assert!(parse_seconds("120.5").is_err());
        assert_eq!(parse_seconds("0.5"), Ok(0.5));
        assert!(parse_record_size("3840x2160").is_ok());
        assert!(parse_record_size("8192x8192").is_err());
    }
}
