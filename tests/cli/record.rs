//! `kaiten record`: backup recordings paced by the demo's clock, byte-identical run to run.
//! Small sizes, short lengths and low rates keep these fast on llvmpipe.

use crate::common;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn kaiten(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_kaiten"))
        .args(args)
        .output()
        .expect("kaiten runs")
}

/// A fresh directory for one test.
fn scratch(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("record-{name}"));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("scratch directory");
    dir
}

fn path(p: &Path) -> &str {
    p.to_str().expect("UTF-8 path")
}

/// `kaiten record ARGS --out OUT`, which must succeed.
fn record(args: &[&str], out: &Path) {
    let mut all = vec!["record"];
    all.extend_from_slice(args);
    all.extend_from_slice(&["--out", path(out)]);
    let run = kaiten(&all);
    assert!(
        run.status.success(),
        "{all:?}: {}",
        String::from_utf8_lossy(&run.stderr)
    );
}

/// Frame count, size and each frame's rectangle `[x, y, w, h]` of an APNG, every frame
/// decoded.
fn apng_frames(file: &Path) -> (u32, [u32; 2], Vec<[u32; 4]>) {
    let reader = std::io::BufReader::new(std::fs::File::open(file).expect("APNG"));
    let mut reader = png::Decoder::new(reader).read_info().expect("a PNG");
    let info = reader.info();
    let size = [info.width, info.height];
    let animation = info.animation_control.expect("an animated PNG (acTL)");
    let mut buf = vec![0; reader.output_buffer_size().expect("buffer size")];
    let mut rects = Vec::new();
    for _ in 0..animation.num_frames {
        reader.next_frame(&mut buf).expect("frame decodes");
        let fctl = reader.info().frame_control.expect("fcTL");
        rects.push([fctl.x_offset, fctl.y_offset, fctl.width, fctl.height]);
    }
    (animation.num_frames, size, rects)
}

/// Every frame of an APNG as the player shows it: each frame's rectangle blended over the
/// last picture (`kaiten record` writes opaque pixels and fully transparent unchanged ones).
fn apng_pictures(file: &Path) -> Vec<Vec<u8>> {
    let reader = std::io::BufReader::new(std::fs::File::open(file).expect("APNG"));
    let mut reader = png::Decoder::new(reader).read_info().expect("a PNG");
    let width = reader.info().width as usize;
    let frames = reader.info().animation_control.expect("acTL").num_frames;
    let mut canvas = vec![0u8; reader.output_buffer_size().expect("size")];
    let mut buf = canvas.clone();
    let mut pictures = Vec::new();
    for _ in 0..frames {
        reader.next_frame(&mut buf).expect("frame decodes");
        let fctl = reader.info().frame_control.expect("fcTL");
        assert_eq!(fctl.blend_op, png::BlendOp::Over);
        assert_eq!(fctl.dispose_op, png::DisposeOp::None);
        let (x, y, w) = (
            fctl.x_offset as usize,
            fctl.y_offset as usize,
            fctl.width as usize,
        );
        for row in 0..fctl.height as usize {
            for col in 0..w {
                let src = &buf[(row * w + col) * 4..][..4];
                assert!(src[3] == 0 || src[3] == 255, "alpha {}", src[3]);
                if src[3] == 255 {
                    let at = ((y + row) * width + x + col) * 4;
                    canvas[at..at + 4].copy_from_slice(src);
                }
            }
        }
        pictures.push(canvas.clone());
    }
    pictures
}

/// Every frame of a GIF as the player shows it: each frame's rectangle drawn over the last
/// picture, its transparent pixels leaving the last one showing.
fn gif_pictures(file: &Path) -> Vec<Vec<u8>> {
    let mut options = gif::DecodeOptions::new();
    options.set_color_output(gif::ColorOutput::RGBA);
    let mut decoder = options
        .read_info(std::fs::File::open(file).expect("GIF"))
        .expect("a GIF");
    let width = usize::from(decoder.width());
    let mut canvas = vec![0u8; width * usize::from(decoder.height()) * 4];
    let mut pictures = Vec::new();
    while let Some(frame) = decoder.read_next_frame().expect("frame decodes") {
        assert_eq!(frame.dispose, gif::DisposalMethod::Keep);
        let (x, y, w) = (
            usize::from(frame.left),
            usize::from(frame.top),
            usize::from(frame.width),
        );
        for (i, src) in frame.buffer.chunks_exact(4).enumerate() {
            if src[3] != 0 {
                let at = ((y + i / w) * width + x + i % w) * 4;
                canvas[at..at + 3].copy_from_slice(&src[..3]);
                canvas[at + 3] = 255;
            }
        }
        pictures.push(canvas.clone());
    }
    pictures
}

/// The RGBA8 pixels of a PNG.
fn png_pixels(bytes: &[u8]) -> Vec<u8> {
    let mut reader = png::Decoder::new(std::io::Cursor::new(bytes))
        .read_info()
        .expect("a PNG");
    let mut buf = vec![0; reader.output_buffer_size().expect("size")];
    reader.next_frame(&mut buf).expect("decodes");
    buf
}

/// Frame count, size and delays (hundredths of a second) of a GIF, every frame decoded.
fn gif_frames(file: &Path) -> (usize, [u16; 2], Vec<u16>) {
    let mut options = gif::DecodeOptions::new();
    options.set_color_output(gif::ColorOutput::RGBA);
    let mut decoder = options
        .read_info(std::fs::File::open(file).expect("GIF"))
        .expect("a GIF");
    let size = [decoder.width(), decoder.height()];
    let mut delays = Vec::new();
    while let Some(frame) = decoder.read_next_frame().expect("frame decodes") {
        delays.push(frame.delay);
    }
    (delays.len(), size, delays)
}

#[test]
fn two_recordings_with_a_key_pressed_are_byte_identical() {
    let dir = scratch("identical");
    // V and E: the quiz's reveal keys, pressed before the first frame.
    let args = [
        "--demo",
        "quiz",
        "--keys",
        "V,E",
        "--seconds",
        "0.5",
        "--fps",
        "6",
        "--size",
        "320x180",
        // The card would cover what the keys change.
        "--no-title-card",
    ];
    for ext in ["gif", "png"] {
        let (a, b) = (dir.join(format!("a.{ext}")), dir.join(format!("b.{ext}")));
        record(&args, &a);
        record(&args, &b);
        let (a, b) = (std::fs::read(&a).expect("a"), std::fs::read(&b).expect("b"));
        assert!(a == b, "two {ext} recordings differ");
    }
    // The key acted: without it the recording is another one.
    let plain = dir.join("plain.gif");
    let without_keys: Vec<&str> = [&args[..2], &args[4..]].concat();
    record(&without_keys, &plain);
    assert_ne!(
        std::fs::read(&plain).expect("plain"),
        std::fs::read(dir.join("a.gif")).expect("a"),
        "--keys V,E changed nothing"
    );
}

#[test]
fn the_apng_and_the_gif_have_the_frames_asked_for() {
    let dir = scratch("formats");
    let args = [
        "--demo",
        "rigid-body",
        "--seconds",
        "0.5",
        "--fps",
        "10",
        "--size",
        "320x180",
    ];
    let apng = dir.join("rigid-body.png");
    record(&args, &apng);
    let (frames, size, rects) = apng_frames(&apng);
    assert_eq!(frames, 5);
    assert_eq!(size, [320, 180]);
    assert_eq!(
        rects[0],
        [0, 0, 320, 180],
        "the first frame is the whole window"
    );
    for r in &rects {
        assert!(r[0] + r[2] <= 320 && r[1] + r[3] <= 180, "{r:?} outside");
    }
    // Played back, the APNG shows exactly the numbered PNGs of the same recording.
    let frames_dir = dir.join("frames/");
    record(&args, &frames_dir);
    let numbered: Vec<Vec<u8>> = numbered(&frames_dir, "rigid-body")
        .iter()
        .map(|png| png_pixels(png))
        .collect();
    assert!(
        apng_pictures(&apng) == numbered,
        "the APNG plays other pictures"
    );
    let gif = dir.join("rigid-body.gif");
    record(&args, &gif);
    // Played back, the GIF shows the same pictures but for its 256 colours a frame (NeuQuant
    // misses about 0.35% of the pixels, rare saturated colours, by more than 64 in a channel
    // here). Pixels left transparent where they changed (the last frame showing through)
    // would add up frame by frame past 1%.
    for (i, (shown, exact)) in gif_pictures(&gif).iter().zip(&numbered).enumerate() {
        let far = shown
            .chunks_exact(4)
            .zip(exact.chunks_exact(4))
            .filter(|(a, b)| a.iter().zip(*b).any(|(a, b)| a.abs_diff(*b) > 64))
            .count();
        assert!(far * 100 < 320 * 180, "GIF frame {i}: {far} pixels far off");
    }
    let (frames, size, delays) = gif_frames(&gif);
    assert_eq!(frames, 5);
    assert_eq!(size, [320, 180]);
    assert_eq!(delays, vec![10; 5], "1/10 s each, in hundredths");
    // 30 fps: delays of 3 and 4 hundredths that add up to the demo's time.
    let gif30 = dir.join("rigid-body-30.gif");
    record(
        &[
            "--demo",
            "rigid-body",
            "--seconds",
            "0.2",
            "--fps",
            "30",
            "--size",
            "160x90",
        ],
        &gif30,
    );
    let (frames, _, delays) = gif_frames(&gif30);
    assert_eq!(frames, 6);
    assert_eq!(delays.iter().map(|&d| u32::from(d)).sum::<u32>(), 20);
    assert!(delays.iter().all(|d| (3..=4).contains(d)), "{delays:?}");
}

/// The numbered PNGs of a recording in `dir`, in order.
fn numbered(dir: &Path, id: &str) -> Vec<Vec<u8>> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .expect("frames directory")
        .map(|e| e.expect("entry").file_name().into_string().expect("UTF-8"))
        .collect();
    names.sort();
    for (i, name) in names.iter().enumerate() {
        assert_eq!(name, &format!("{id}-{:04}.png", i + 1));
    }
    names
        .iter()
        .map(|n| std::fs::read(dir.join(n)).expect("frame"))
        .collect()
}

#[test]
fn frames_are_paced_by_the_demo_clock() {
    let dir = scratch("pacing");
    // A trailing slash: a directory of numbered PNGs, made if missing.
    let (short, long) = (dir.join("short/"), dir.join("long/"));
    let args = |seconds| {
        [
            "--demo",
            "rigid-body",
            "--seconds",
            seconds,
            "--fps",
            "5",
            "--size",
            "320x180",
            "--no-title-card",
        ]
    };
    record(&args("1"), &short);
    record(&args("2"), &long);
    let (short, long) = (
        numbered(&short, "rigid-body"),
        numbered(&long, "rigid-body"),
    );
    assert_eq!(short.len(), 5, "1 s x 5 fps");
    assert_eq!(long.len(), 10, "2 s x 5 fps");
    assert!(
        short[..] == long[..5],
        "the first second of a 2 s recording is not the 1 s recording"
    );
    // The body spins: every frame shows a later state than the one before.
    for (i, pair) in long.windows(2).enumerate() {
        assert!(
            pair[0] != pair[1],
            "frames {} and {} are the same",
            i + 1,
            i + 2
        );
    }
    // Each frame decodes to the window's size.
    let decoder = png::Decoder::new(std::io::Cursor::new(&long[9]));
    let reader = decoder.read_info().expect("a PNG");
    assert_eq!((reader.info().width, reader.info().height), (320, 180));
}

#[test]
fn a_recording_opens_with_the_title_card_for_its_seconds_then_the_demo() {
    let dir = scratch("card");
    let (card, plain) = (dir.join("card/"), dir.join("plain/"));
    let args = |extra: &'static [&'static str]| {
        let mut args = vec!["--demo", "rigid-body", "--seconds", "5", "--fps", "2"];
        // Standing still: the script would start at different times with and without the card.
        args.extend_from_slice(&["--size", "320x180", "--no-script"]);
        args.extend_from_slice(extra);
        args
    };
    record(&args(&[]), &card);
    record(&args(&["--no-title-card"]), &plain);
    let (card, plain) = (
        numbered(&card, "rigid-body"),
        numbered(&plain, "rigid-body"),
    );
    assert_eq!(card.len(), 10);
    // Frames 0-7 are 0.0 to 3.5 s: the card (kaiten::shell::CARD_SECS = 4) covers the demo.
    let up = (kaiten::shell::CARD_SECS * 2.0) as usize;
    for i in 0..up {
        assert_ne!(card[i], plain[i], "frame {} shows the card", i + 1);
    }
    for i in up + 1..card.len() {
        assert_eq!(card[i], plain[i], "frame {} shows the demo", i + 1);
    }
}

#[test]
fn all_records_every_screen_of_the_talk_in_order() {
    let dir = scratch("all");
    // One frame each (0.1 s at 10 fps) keeps the whole registry fast.
    let out = kaiten(&[
        "record",
        "--all",
        path(&dir),
        "--format",
        "gif",
        "--seconds",
        "0.1",
        "--fps",
        "10",
        "--size",
        "160x90",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let expected: Vec<String> = kaiten::demos::REGISTRY
        .iter()
        .enumerate()
        .map(|(i, e)| {
            dir.join(format!("{:02}-{}.gif", i + 1, e.id))
                .display()
                .to_string()
        })
        .collect();
    let printed: Vec<String> = String::from_utf8_lossy(&out.stdout)
        .lines()
        .map(str::to_string)
        .collect();
    assert_eq!(printed, expected, "one GIF per registry entry, in order");
    for file in &expected {
        let (frames, size, _) = gif_frames(Path::new(file));
        assert_eq!((frames, size), (1, [160, 90]), "{file}");
    }
    let files = std::fs::read_dir(&dir).expect("dir").count();
    assert_eq!(files, expected.len(), "nothing else in {}", dir.display());
}

#[test]
fn bad_arguments_are_refused_with_a_clear_error() {
    let dir = scratch("bad");
    let gif = dir.join("x.gif");
    let gif = path(&gif);
    let webm = dir.join("x.webm");
    let cases: &[(&[&str], &str)] = &[
        (
            &["--demo", "nope", "--out", gif],
            "unknown demo \"nope\"; demos: title, part1, quiz, ",
        ),
        (
            &["--demo", "quiz", "--out", gif, "--fps", "0"],
            "expected frames per second, a whole number from 1 to 60",
        ),
        (
            &["--demo", "quiz", "--out", gif, "--fps", "61"],
            "expected frames per second, a whole number from 1 to 60",
        ),
        (
            &["--demo", "quiz", "--out", gif, "--fps", "60"],
            "--fps 60 is too high for a GIF",
        ),
        (
            &["--demo", "quiz", "--out", gif, "--seconds", "0"],
            "expected seconds, a number more than 0 and at most 120",
        ),
        (
            &["--demo", "quiz", "--out", gif, "--seconds", "121"],
            "expected seconds, a number more than 0 and at most 120",
        ),
        (
            &["--demo", "quiz", "--out", gif, "--seconds", "nan"],
            "expected seconds, a number more than 0 and at most 120",
        ),
        (
            &["--demo", "quiz", "--out", gif, "--size", "4000x3000"],
            "too big for a recording: at most 3840x2160 pixels",
        ),
        (
            &["--demo", "quiz", "--out", gif, "--size", "0x10"],
            "expected WxH",
        ),
        (
            &["--demo", "quiz", "--out", path(&webm)],
            &format!("--out {}: expected FILE.mp4", webm.display()),
        ),
        (
            &["--demo", "quiz", "--out", gif, "--keys", "Nope"],
            "unknown key \"Nope\"",
        ),
        (&["--demo", "quiz"], "--out"),
        (
            &["--demo", "quiz", "--out", gif, "--format", "png"],
            "--all",
        ),
    ];
    for (args, needle) in cases {
        let mut all = vec!["record"];
        all.extend_from_slice(args);
        let out = common::cli::kaiten_bounded(&all, 60)
            .unwrap_or_else(|| panic!("{args:?} still running"));
        assert!(!out.status.success(), "{args:?} succeeded");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(needle), "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{args:?}: {err}");
    }
    assert_eq!(
        std::fs::read_dir(&dir).expect("dir").count(),
        0,
        "a refused recording wrote nothing"
    );
}

/// A recording and a shot print only their own lines: no graphics driver's complaint about a
/// missing Wayland session (the machine of a presenter, or CI, may have none).
#[test]
fn a_recording_and_a_shot_print_no_driver_noise_without_a_session() {
    let dir = scratch("quiet");
    let out = dir.join("t.png");
    for args in [
        &[
            "record",
            "--demo",
            "title",
            "--seconds",
            "0.2",
            "--fps",
            "10",
        ][..],
        &["shot", "--demo", "title"][..],
    ] {
        let run = Command::new(env!("CARGO_BIN_EXE_kaiten"))
            .args(args)
            .args(["--size", "64x36", "--out", path(&out)])
            .env_remove("XDG_RUNTIME_DIR")
            .env_remove("NODEVICE_SELECT")
            .output()
            .expect("kaiten runs");
        let err = String::from_utf8_lossy(&run.stderr);
        assert!(run.status.success(), "{args:?}: {err}");
        assert!(!err.contains("XDG_RUNTIME_DIR"), "{args:?} printed: {err}");
    }
}
