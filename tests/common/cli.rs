//! Shared by the process tests of the `kaiten` subcommands.

use std::process::{Command, Output};

/// Runs `kaiten SUBCOMMAND ARGS` and waits for it.
pub fn kaiten(subcommand: &str, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_kaiten"))
        .arg(subcommand)
        .args(args)
        .output()
        .expect("kaiten runs")
}

/// Runs `kaiten ARGS`, killing it after `secs` (a run that never ends must fail the test, not
/// hang it): the output, or `None` if it was still running.
pub fn kaiten_bounded(args: &[&str], secs: u64) -> Option<Output> {
    let child = Command::new(env!("CARGO_BIN_EXE_kaiten"))
        .args(args)
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("kaiten runs");
    let pid = child.id();
    // Waited for on a thread that also drains the pipes (a big output must not block it).
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || tx.send(child.wait_with_output()));
    match rx.recv_timeout(std::time::Duration::from_secs(secs)) {
        Ok(out) => Some(out.expect("output")),
        Err(_) => {
            let _ = Command::new("kill").args(["-9", &pid.to_string()]).status();
            None
        }
    }
}

/// Output bytes as text.
pub fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

/// JSON equality with numbers compared to 1e-12 relative: serde_json's default float parsing
/// may be one ulp off the printed shortest form.
pub fn assert_json_close(got: &serde_json::Value, want: &serde_json::Value, at: &str) {
    use serde_json::Value;
    match (got, want) {
        (Value::Number(a), Value::Number(b)) => {
            let (a, b) = (a.as_f64().expect("number"), b.as_f64().expect("number"));
            assert!(
                (a - b).abs() <= 1e-12 * a.abs().max(b.abs()),
                "{at}: {a} vs {b}"
            );
        }
        (Value::Object(a), Value::Object(b)) => {
            assert_eq!(a.len(), b.len(), "{at}: {got} vs {want}");
            for (k, v) in b {
                assert_json_close(&a[k], v, &format!("{at}.{k}"));
            }
        }
        _ => assert_eq!(got, want, "{at}"),
    }
}

/// Each case (arguments, text stderr must contain) fails with that message and no panic.
pub fn assert_fails(subcommand: &str, cases: &[(&[&str], &str)]) {
    for (args, needle) in cases {
        let out = kaiten(subcommand, args);
        assert!(!out.status.success(), "{args:?}");
        let err = text(&out.stderr);
        assert!(err.contains(needle), "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{args:?}: {err}");
    }
}

/// Runs `kaiten SUBCOMMAND ARGS` with standard error on a pseudo-terminal of 100 columns, as in
/// a shell, and standard output on a pipe: its exit status and what the terminal showed.
pub fn kaiten_on_terminal(subcommand: &str, args: &[&str]) -> (std::process::ExitStatus, String) {
    use std::io::Read as _;
    use std::os::fd::{FromRawFd as _, OwnedFd};
    let (mut master, mut slave) = (0, 0);
    let size = libc::winsize {
        ws_row: 24,
        ws_col: 100,
        ws_xpixel: 0,
        ws_ypixel: 0,
    };
    // SAFETY: openpty writes two new descriptors into `master` and `slave` and reads `size`.
    let rc = unsafe {
        libc::openpty(
            &mut master,
            &mut slave,
            std::ptr::null_mut(),
            std::ptr::null(),
            &size,
        )
    };
    assert_eq!(rc, 0, "openpty: {}", std::io::Error::last_os_error());
    // SAFETY: both descriptors are new, open and owned by nothing else.
    let (mut master, slave) = unsafe {
        (
            std::fs::File::from_raw_fd(master),
            OwnedFd::from_raw_fd(slave),
        )
    };
    // The command (holding the terminal's other end) is dropped once spawned, so the read
    // below ends when kaiten does.
    let mut child = Command::new(env!("CARGO_BIN_EXE_kaiten"))
        .arg(subcommand)
        .args(args)
        .stdout(std::process::Stdio::null())
        .stderr(slave)
        .spawn()
        .expect("kaiten runs");
    let mut shown = Vec::new();
    // Reading a terminal whose other end has closed fails (EIO) after the last byte.
    let _ = master.read_to_end(&mut shown);
    let status = child.wait().expect("kaiten ends");
    (status, text(&shown))
}
