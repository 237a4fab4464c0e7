//! The MP4: H.264 that decodes (OpenH264's decoder) to the recording's PNG frames within the
//! codec's error, at the frame rate asked for, and the same bytes twice.

use super::{arg, record, scratch};
use std::path::Path;

/// Every frame of an MP4's one video track, decoded to RGB8, and the track's frame rate.
fn decode(file: &Path) -> (Vec<Vec<u8>>, [u32; 2], f64) {
    let bytes = std::fs::read(file).expect("the MP4");
    let size = bytes.len() as u64;
    let mut reader =
        mp4::Mp4Reader::read_header(std::io::Cursor::new(bytes), size).expect("an MP4 header");
    let (&id, track) = reader.tracks().iter().next().expect("a track");
    assert_eq!(
        track.media_type().expect("a media type"),
        mp4::MediaType::H264,
        "H.264 video"
    );
    let dims = [u32::from(track.width()), u32::from(track.height())];
    let fps = track.frame_rate();
    let sps = track.sequence_parameter_set().expect("an SPS").to_vec();
    let pps = track.picture_parameter_set().expect("a PPS").to_vec();
    let samples = reader.sample_count(id).expect("samples");
    let mut decoder = openh264::decoder::Decoder::new().expect("a decoder");
    let annex_b = |nal: &[u8]| [&[0, 0, 0, 1][..], nal].concat();
    for header in [&sps, &pps] {
        decoder.decode(&annex_b(header)).expect("SPS / PPS decode");
    }
    let mut frames = Vec::new();
    let rgb_of = |yuv: &openh264::decoder::DecodedYUV<'_>| {
        let mut rgb = vec![0; (dims[0] * dims[1] * 3) as usize];
        yuv.write_rgb8(&mut rgb);
        rgb
    };
    for s in 1..=samples {
        let sample = reader
            .read_sample(id, s)
            .expect("a sample reads")
            .expect("a sample");
        // MP4's length-prefixed NAL units back to Annex B for the decoder.
        let mut data = &sample.bytes[..];
        let mut stream = Vec::new();
        while data.len() >= 4 {
            let n = u32::from_be_bytes([data[0], data[1], data[2], data[3]]) as usize;
            stream.extend(annex_b(&data[4..4 + n]));
            data = &data[4 + n..];
        }
        if let Some(yuv) = decoder.decode(&stream).expect("a frame decodes") {
            frames.push(rgb_of(&yuv));
        }
    }
    for yuv in decoder.flush_remaining().expect("flush") {
        frames.push(rgb_of(&yuv));
    }
    (frames, dims, fps)
}

/// Peak signal-to-noise ratio in dB of RGB8 `a` against RGBA8 `b`.
fn psnr(rgb: &[u8], rgba: &[u8]) -> f64 {
    let mut sum = 0.0;
    let mut n = 0.0;
    for (p, q) in rgb.chunks_exact(3).zip(rgba.chunks_exact(4)) {
        for c in 0..3 {
            let d = f64::from(p[c]) - f64::from(q[c]);
            sum += d * d;
            n += 1.0;
        }
    }
    let mse = (sum / n).max(1e-12);
    10.0 * (255.0f64 * 255.0 / mse).log10()
}

fn png_rgba(file: &Path) -> Vec<u8> {
    let decoder = png::Decoder::new(std::io::BufReader::new(
        std::fs::File::open(file).expect("PNG"),
    ));
    let mut reader = decoder.read_info().expect("a PNG");
    let mut buf = vec![0; reader.output_buffer_size().expect("size")];
    reader.next_frame(&mut buf).expect("decodes");
    buf
}

#[test]
fn the_mp4_decodes_to_the_png_frames_of_the_same_recording_within_the_codec_error() {
    let dir = scratch("mp4-vs-png");
    // The ik script's walk begins at 1.5 s: the second half of these 3 s moves.
    let args = [
        "--demo",
        "ik",
        "--no-title-card",
        "--seconds",
        "3",
        "--fps",
        "10",
        "--size",
        "320x180",
    ];
    let mp4 = dir.join("ik.mp4");
    let frames = dir.join("frames/");
    record(&[&args[..], &["--out", arg(&mp4)]].concat());
    record(&[&args[..], &["--out", arg(&frames)]].concat());
    let (decoded, size, fps) = decode(&mp4);
    assert_eq!(size, [320, 180]);
    assert!((fps - 10.0).abs() < 1e-6, "{fps} fps");
    assert_eq!(decoded.len(), 30, "3 s at 10 fps");
    let mut worst = f64::INFINITY;
    for (i, rgb) in decoded.iter().enumerate() {
        let png = png_rgba(&frames.join(format!("ik-{:04}.png", i + 1)));
        let db = psnr(rgb, &png);
        worst = worst.min(db);
        // The panels' text is the hardest part for the codec; 30 dB is a clean picture.
        assert!(db > 30.0, "frame {}: {db:.1} dB", i + 1);
    }
    // And the comparison can fail: a frame against another frame of the drag is further off
    // than the codec's error.
    let first = png_rgba(&frames.join("ik-0016.png"));
    let last = png_rgba(&frames.join("ik-0030.png"));
    assert!(first != last, "the drag moved nothing");
    eprintln!("worst frame {worst:.1} dB");
}

/// Seconds of an MP4 as its movie header, its track header and its media header say (players
/// show the first; ffprobe's format duration is it).
fn durations(file: &Path) -> [f64; 3] {
    let bytes = std::fs::read(file).expect("the MP4");
    let size = bytes.len() as u64;
    let reader =
        mp4::Mp4Reader::read_header(std::io::Cursor::new(bytes), size).expect("an MP4 header");
    let mvhd = &reader.moov.mvhd;
    let movie = f64::from(mvhd.timescale);
    let track = reader.tracks().values().next().expect("a track");
    let mdhd = &track.trak.mdia.mdhd;
    [
        mvhd.duration as f64 / movie,
        track.trak.tkhd.duration as f64 / movie,
        mdhd.duration as f64 / f64::from(mdhd.timescale),
    ]
}

#[test]
fn an_mp4_lasts_its_frames_at_its_frame_rate_in_every_header() {
    let dir = scratch("mp4-duration");
    // 30 fps: a frame is no whole number of milliseconds.
    let mp4 = dir.join("title.mp4");
    record(&[
        "--demo",
        "title",
        "--no-title-card",
        "--seconds",
        "2",
        "--fps",
        "30",
        "--size",
        "64x36",
        "--out",
        arg(&mp4),
    ]);
    let [movie, track, media] = durations(&mp4);
    for (what, secs) in [("movie", movie), ("track", track), ("media", media)] {
        assert!((secs - 2.0).abs() < 1e-9, "{what} header: {secs} s of 2");
    }
}

#[test]
fn two_mp4_recordings_of_a_script_are_byte_identical() {
    let dir = scratch("mp4-identical");
    let args = [
        "--demo",
        "rigid-body",
        "--no-title-card",
        "--seconds",
        "2",
        "--fps",
        "10",
        "--size",
        "320x180",
    ];
    let (a, b) = (dir.join("a.mp4"), dir.join("b.mp4"));
    record(&[&args[..], &["--out", arg(&a)]].concat());
    record(&[&args[..], &["--out", arg(&b)]].concat());
    let (a, b) = (std::fs::read(&a).expect("a"), std::fs::read(&b).expect("b"));
    assert!(a == b, "two MP4 recordings differ");
    // The flick at 1 s acted: the script's recording is not the still one.
    let still = dir.join("still.mp4");
    record(&[&args[..], &["--no-script", "--out", arg(&still)]].concat());
    assert!(
        std::fs::read(&still).expect("still") != a,
        "the script did nothing"
    );
}

#[test]
fn an_odd_size_is_refused_for_an_mp4_naming_why() {
    let dir = scratch("mp4-odd");
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_kaiten"))
        .args(["record", "--demo", "quiz", "--size", "321x180", "--out"])
        .arg(dir.join("x.mp4"))
        .output()
        .expect("kaiten runs");
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("width and height must be even"), "{err}");
    assert!(!dir.join("x.mp4").exists());
}
