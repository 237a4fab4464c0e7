//! One output path: a closed pipe ends a command quietly with status 0, a full disk is an
//! error, and an output file appears whole or leaves what was there.

use super::*;

/// Commands that print to standard output and need no GPU.
const PRINTERS: &[&[&str]] = &[
    &["fk", "--builtin", "walk"],
    &["fk", "--builtin", "walk", "--format", "json"],
    &["smooth", "--builtin", "jump", "--frames", "0:40"],
    &[
        "compress",
        "--builtin",
        "jump",
        "--frames",
        "0:40",
        "--components",
        "4",
        "--json",
    ],
    &["ik", "--builtin", "walk", "--target", "LeftHand=10,20,0"],
    &[
        "bench",
        "fk",
        "--builtin",
        "walk",
        "--samples",
        "3",
        "--json",
    ],
];

#[test]
fn a_closed_pipe_ends_every_command_quietly_with_status_0() {
    for args in PRINTERS {
        let out = kaiten_closed_stdout(args);
        assert_eq!(
            out.status.code(),
            Some(0),
            "{args:?}: {:?} {}",
            out.status,
            stderr(&out)
        );
        assert_eq!(stderr(&out), "", "{args:?}: quiet");
    }
    let dir = scratch("pipe-convert");
    let input = dir.join("rotations.txt");
    std::fs::write(&input, "0 0 0 1\n".repeat(100)).expect("writes");
    let out = kaiten_closed_stdout(&["convert", "--from", "quat", "--to", "rotvec", arg(&input)]);
    assert_eq!(out.status.code(), Some(0), "convert: {}", stderr(&out));
}

#[test]
fn a_full_disk_on_standard_output_is_an_error() {
    for args in PRINTERS {
        let out = kaiten_full_stdout(args);
        assert_eq!(out.status.code(), Some(1), "{args:?}: {:?}", out.status);
        let err = stderr(&out);
        assert!(
            err.contains("standard output") && !err.contains("panicked"),
            "{args:?}: {err}"
        );
    }
}

#[test]
fn a_failed_recording_leaves_the_file_that_was_there() {
    let dir = scratch("record-keeps");
    let bad = dir.join("bad.bvh");
    std::fs::write(&bad, "HIERARCHY\nROOT Hips\n{\n").expect("writes");
    let gif = dir.join("x.gif");
    std::fs::write(&gif, "keep").expect("writes");
    let out = kaiten(&[
        "record",
        "--demo",
        "motion",
        "--bvh",
        arg(&bad),
        "--size",
        "32x32",
        "--seconds",
        "0.1",
        "--out",
        arg(&gif),
    ]);
    assert!(!out.status.success(), "the bad file fails the run");
    assert!(stderr(&out).contains("bad.bvh"), "{}", stderr(&out));
    assert_eq!(std::fs::read_to_string(&gif).expect("still there"), "keep");
    let left: Vec<_> = std::fs::read_dir(&dir).expect("lists").collect();
    assert_eq!(left.len(), 2, "no temporary file left: {left:?}");
}

#[test]
fn a_shot_to_a_full_disk_fails_and_a_jpeg_name_is_refused() {
    let out = kaiten(&[
        "shot",
        "--demo",
        "title",
        "--size",
        "32x32",
        "--time",
        "0",
        "--out",
        "/dev/full",
    ]);
    assert_eq!(out.status.code(), Some(1), "{}", stderr(&out));
    let err = stderr(&out);
    assert!(err.contains("/dev/full"), "{err}");
    // The reason once, not again as a chained source.
    assert_eq!(err.matches("No space left on device").count(), 1, "{err}");
    assert!(
        out.stdout.is_empty(),
        "no path printed for a file not written"
    );

    let dir = scratch("shot-jpeg");
    let jpg = dir.join("x.jpg");
    let out = kaiten(&[
        "shot",
        "--demo",
        "title",
        "--size",
        "32x32",
        "--out",
        arg(&jpg),
    ]);
    assert_eq!(out.status.code(), Some(1));
    assert!(stderr(&out).contains("PNG only"), "{}", stderr(&out));
    assert!(!jpg.exists(), "nothing written under a JPEG name");
}
