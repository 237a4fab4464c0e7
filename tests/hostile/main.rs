//! Hostile input and hostile surroundings for every reader and command: closed pipes, full
//! disks, devices and FIFOs in place of files, products of limits, names that are terminal
//! escapes, signals. Each case is refused with a message naming the file, the line or the
//! limit, or handled as a shell user expects, and never panics, hangs or takes unbounded
//! memory.

#![cfg(target_os = "linux")]

mod args;
mod fuzz_checks;
mod fuzz_crashes;
mod names;
mod output;
mod products;
mod readers;
mod signals;

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

/// Most address space a CLI run without a GPU may map in these tests (4 GiB): past it an
/// allocation fails and the run aborts, so a budget not checked shows as a failure here
/// rather than as a machine out of memory.
const CHILD_ADDRESS_SPACE: u64 = 4 << 30;

/// `kaiten ARGS` with its output captured.
pub fn kaiten(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_kaiten"))
        .args(args)
        .env("KAITEN_CONFIG_DIR", scratch("config-unused"))
        .output()
        .expect("kaiten runs")
}

/// `kaiten ARGS` (a command that needs no GPU) with its address space capped at
/// [`CHILD_ADDRESS_SPACE`].
pub fn kaiten_capped(args: &[&str]) -> Output {
    use std::os::unix::process::CommandExt as _;
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_kaiten"));
    cmd.args(args);
    // SAFETY: setrlimit is async-signal-safe and touches only the child.
    unsafe {
        cmd.pre_exec(|| {
            let lim = libc::rlimit {
                rlim_cur: CHILD_ADDRESS_SPACE,
                rlim_max: CHILD_ADDRESS_SPACE,
            };
            if libc::setrlimit(libc::RLIMIT_AS, &lim) != 0 {
                return Err(std::io::Error::last_os_error());
            }
            Ok(())
        });
    }
    cmd.output().expect("kaiten runs")
}

/// `kaiten ARGS` with its standard output a pipe whose reader is already gone: every write
/// to it fails with EPIPE.
pub fn kaiten_closed_stdout(args: &[&str]) -> Output {
    use std::os::fd::FromRawFd as _;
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
    Command::new(env!("CARGO_BIN_EXE_kaiten"))
        .args(args)
        .stdout(Stdio::from(write))
        .stderr(Stdio::piped())
        .output()
        .expect("kaiten runs")
}

/// `kaiten ARGS` with its standard output `/dev/full` (every write: ENOSPC).
pub fn kaiten_full_stdout(args: &[&str]) -> Output {
    let full = std::fs::OpenOptions::new()
        .write(true)
        .open("/dev/full")
        .expect("/dev/full");
    Command::new(env!("CARGO_BIN_EXE_kaiten"))
        .args(args)
        .stdout(Stdio::from(full))
        .stderr(Stdio::piped())
        .output()
        .expect("kaiten runs")
}

/// A fresh directory for one test.
pub fn scratch(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("hostile-{name}"));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("scratch directory");
    dir
}

/// A path as a command-line argument.
pub fn arg(p: &Path) -> &str {
    p.to_str().expect("UTF-8 path")
}

/// Standard error as text.
pub fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// Runs `f` on a thread and fails if it has not returned within `limit` (what a hang looks
/// like); the limit is generous, many times the time the work takes, and no speed target.
pub fn within<T: Send + 'static>(limit: Duration, f: impl FnOnce() -> T + Send + 'static) -> T {
    let (tx, rx) = std::sync::mpsc::channel();
    let start = Instant::now();
    std::thread::spawn(move || {
        let _ = tx.send(f());
    });
    rx.recv_timeout(limit)
        .unwrap_or_else(|_| panic!("still running after {:?}", start.elapsed()))
}

/// A BVH skeleton of a root with channels and `children` joints under it without channels,
/// with `frames` declared frames of zeros (three values each: the root's rotation).
pub fn channelless_bvh(children: usize, frames: usize) -> String {
    use std::fmt::Write as _;
    let mut s = String::from(
        "HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n",
    );
    for j in 0..children {
        let _ = writeln!(s, "JOINT J{j}\n{{\nOFFSET 0 1 0\nCHANNELS 0\n}}");
    }
    let _ = write!(s, "}}\nMOTION\nFrames: {frames}\nFrame Time: 0.01\n");
    for _ in 0..frames {
        s.push_str("0 0 0\n");
    }
    s
}
