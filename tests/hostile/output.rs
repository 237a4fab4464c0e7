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
    &["talk", "--json", "--no-timing"],
    &[
        "codec",
        "--builtin",
        "walk",
        "--frames",
        "0:20",
        "--space",
        "quat",
    ],
    &[
        "codec",
        "--builtin",
        "walk",
        "--frames",
        "0:20",
        "--space",
        "quat",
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

/// `kaiten ARGS` with its standard error `err`.
fn kaiten_stderr_to(args: &[&str], err: Stdio) -> Output {
    Command::new(env!("CARGO_BIN_EXE_kaiten"))
        .args(args)
        .env("KAITEN_CONFIG_DIR", scratch("config-unused"))
        .stdout(Stdio::null())
        .stderr(err)
        .output()
        .expect("kaiten runs")
}

#[test]
fn an_error_that_cannot_be_shown_still_ends_with_status_1() {
    use std::os::fd::FromRawFd as _;
    let failing: &[&str] = &["fk", "/nonexistent/walk.bvh"];
    let full = std::fs::OpenOptions::new()
        .write(true)
        .open("/dev/full")
        .expect("/dev/full");
    let out = kaiten_stderr_to(failing, Stdio::from(full));
    assert_eq!(
        out.status.code(),
        Some(1),
        "stderr on /dev/full: {:?}",
        out.status
    );

    let mut fds = [0; 2];
    // SAFETY: pipe fills two new descriptors, each owned below exactly once.
    let (read, write) = unsafe {
        assert_eq!(libc::pipe(fds.as_mut_ptr()), 0, "pipe");
        (
            std::os::fd::OwnedFd::from_raw_fd(fds[0]),
            std::os::fd::OwnedFd::from_raw_fd(fds[1]),
        )
    };
    drop(read);
    let out = kaiten_stderr_to(failing, Stdio::from(write));
    assert_eq!(
        out.status.code(),
        Some(1),
        "stderr a closed pipe: {:?}",
        out.status
    );
}

/// Runs `kaiten ARGS` (an `--all` run into `dir`) twice: once to make the set, then, with every
/// file of the set replaced by "keep" and the third one's name taken by a directory, again,
/// which fails at that file. The second run must leave every file of the set as it was.
fn a_failed_set_leaves_the_set(dir: &Path, args: &[&str]) {
    let out = kaiten(args);
    assert!(out.status.success(), "{args:?}: {}", stderr(&out));
    let mut set: Vec<PathBuf> = std::fs::read_dir(dir)
        .expect("lists")
        .map(|e| e.expect("an entry").path())
        .collect();
    set.sort();
    assert!(set.len() > 3, "a set of {} files", set.len());
    for file in &set {
        std::fs::write(file, "keep").expect("writes");
    }
    std::fs::remove_file(&set[2]).expect("removes");
    std::fs::create_dir(&set[2]).expect("a directory in its place");
    let out = kaiten(args);
    assert_eq!(out.status.code(), Some(1), "{args:?}: {}", stderr(&out));
    assert!(
        stderr(&out).contains(&*set[2].to_string_lossy()),
        "{}",
        stderr(&out)
    );
    for file in set.iter().filter(|f| **f != set[2]) {
        assert_eq!(
            std::fs::read_to_string(file).expect("still there"),
            "keep",
            "{file:?} replaced by a run that failed"
        );
    }
    let left = std::fs::read_dir(dir).expect("lists").count();
    assert_eq!(left, set.len(), "no temporary file left");
}

#[test]
fn a_failed_record_all_leaves_the_previous_set() {
    let dir = scratch("record-all-set");
    let d = arg(&dir).to_string();
    a_failed_set_leaves_the_set(
        &dir,
        &[
            "record",
            "--all",
            &d,
            "--format",
            "gif",
            "--size",
            "32x32",
            "--seconds",
            "0.1",
        ],
    );
}

#[test]
fn a_failed_shot_all_leaves_the_previous_set() {
    let dir = scratch("shot-all-set");
    let d = arg(&dir).to_string();
    a_failed_set_leaves_the_set(&dir, &["shot", "--all", &d, "--size", "32x32"]);
}
