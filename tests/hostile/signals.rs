//! SIGTERM and SIGINT end a command at once and leave no partial output.

use super::*;

#[test]
fn sigterm_ends_a_recording_and_leaves_no_partial_file() {
    for signal in [libc::SIGTERM, libc::SIGINT] {
        let dir = scratch(&format!("signal-{signal}"));
        let gif = dir.join("long.gif");
        std::fs::write(&gif, "keep").expect("writes");
        let mut child = Command::new(env!("CARGO_BIN_EXE_kaiten"))
            .args([
                "record",
                "--demo",
                "title",
                "--size",
                "64x64",
                "--seconds",
                "120",
                "--fps",
                "30",
                "--out",
                arg(&gif),
            ])
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .expect("kaiten runs");
        // Wait for the temporary file: the recording has begun.
        let start = Instant::now();
        while std::fs::read_dir(&dir).expect("lists").count() < 2 {
            assert!(
                start.elapsed() < Duration::from_secs(120),
                "the recording never began"
            );
            std::thread::sleep(Duration::from_millis(50));
        }
        let status = signal_and_wait(&mut child, signal, Duration::from_secs(30));
        assert_eq!(status.code(), Some(130), "signal {signal}");
        let left: Vec<_> = std::fs::read_dir(&dir)
            .expect("lists")
            .map(|e| e.expect("entry").file_name())
            .collect();
        assert_eq!(left, ["long.gif"], "signal {signal}");
        assert_eq!(std::fs::read_to_string(&gif).expect("reads"), "keep");
    }
}

#[test]
fn sigterm_ends_a_long_benchmark_at_once_with_nothing_printed() {
    // 1,000 frames × 31 joints × 100,000 samples: inside the budget, minutes of timing.
    for signal in [libc::SIGTERM, libc::SIGINT] {
        let mut child = Command::new(env!("CARGO_BIN_EXE_kaiten"))
            .args([
                "bench",
                "fk",
                "--builtin",
                "dance",
                "--frames",
                "1000",
                "--samples",
                "100000",
            ])
            .stdout(Stdio::piped())
            .stderr(Stdio::null())
            .spawn()
            .expect("kaiten runs");
        std::thread::sleep(Duration::from_secs(1));
        assert_eq!(child.try_wait().expect("waits"), None, "still timing");
        let status = signal_and_wait(&mut child, signal, Duration::from_secs(10));
        assert_eq!(status.code(), Some(130), "signal {signal}");
        let mut out = String::new();
        std::io::Read::read_to_string(&mut child.stdout.take().expect("piped"), &mut out)
            .expect("reads");
        assert_eq!(out, "", "no partial report");
    }
}

/// Sends `signal` to `child` and waits for it to end, at most `limit`.
fn signal_and_wait(
    child: &mut std::process::Child,
    signal: i32,
    limit: Duration,
) -> std::process::ExitStatus {
    // SAFETY: a signal to our own child.
    assert_eq!(unsafe { libc::kill(child.id() as i32, signal) }, 0);
    let stopped = Instant::now();
    loop {
        if let Some(status) = child.try_wait().expect("waits") {
            return status;
        }
        assert!(stopped.elapsed() < limit, "still running after the signal");
        std::thread::sleep(Duration::from_millis(20));
    }
}
