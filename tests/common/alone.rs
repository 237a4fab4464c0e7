//! One test run alone in a child process of its own test binary. A test that measures the whole
//! process (its peak resident size, or every allocation through a counting global allocator)
//! would count the other tests of its crate too, which run on other threads of the same process.

use std::process::Command;

/// Set in the child process to the name of the one test it runs.
const ALONE: &str = "KAITEN_TEST_ALONE";

/// Whether the calling test should run its body in this process. `module` is the caller's
/// `module_path!()` and `test` its function name. In the child process that runs only this test,
/// true. Otherwise this runs that child (the test binary itself, filtered to this one test on
/// one thread), fails if the child fails or runs no test, passes on the child's figures, and
/// returns false.
pub fn in_child(module: &str, test: &str) -> bool {
    // libtest names a test by its path below the crate root.
    let module = module.split_once("::").map_or("", |(_, rest)| rest);
    let name = if module.is_empty() {
        test.to_string()
    } else {
        format!("{module}::{test}")
    };
    if std::env::var(ALONE).as_deref() == Ok(name.as_str()) {
        return true;
    }
    let exe = std::env::current_exe().expect("the test binary's path");
    let out = Command::new(exe)
        .args([name.as_str(), "--exact", "--test-threads=1", "--nocapture"])
        .env(ALONE, &name)
        .output()
        .expect("the test binary runs");
    let stdout = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        out.status.success(),
        "{name}, alone in a child process, failed:\n{stdout}\n{stderr}"
    );
    // A filter that matches no test passes too: the child must have run exactly this one.
    assert!(
        stdout.contains("test result: ok. 1 passed"),
        "{name} did not run in the child process:\n{stdout}"
    );
    // The child's own figures, without libtest's lines (they would be counted twice).
    for line in stdout
        .lines()
        .filter(|l| !(l.is_empty() || l.starts_with("running ") || l.starts_with("test ")))
    {
        println!("{line}");
    }
    eprint!("{stderr}");
    false
}
