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
