//! Backup recordings that perform the demo: the MP4 writer checked against the PNG frames of
//! the same recording, byte-identical runs, every demo's script moving it through visibly
//! different states, and the window's autoplay (F5) handing control back.

mod autoplay;
mod mp4_video;
mod performs;

use std::path::{Path, PathBuf};
use std::process::Command;

/// `kaiten record ARGS`, which must succeed.
pub fn record(args: &[&str]) {
    let mut all = vec!["record"];
    all.extend_from_slice(args);
    let run = Command::new(env!("CARGO_BIN_EXE_kaiten"))
        .args(&all)
        .output()
        .expect("kaiten runs");
    assert!(
        run.status.success(),
        "{all:?}: {}",
        String::from_utf8_lossy(&run.stderr)
    );
}

/// A fresh directory for one test.
pub fn scratch(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("record-crate-{name}"));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("scratch directory");
    dir
}

/// The path as a UTF-8 argument.
pub fn arg(p: &Path) -> &str {
    p.to_str().expect("UTF-8 path")
}

/// The share of pixels of two RGB or RGBA pictures of the same layout whose channels differ by
/// more than `by` (a visible change, not rounding).
pub fn changed_share(a: &[u8], b: &[u8], channels: usize, by: u8) -> f64 {
    assert_eq!(a.len(), b.len());
    let changed = a
        .chunks_exact(channels)
        .zip(b.chunks_exact(channels))
        .filter(|(p, q)| {
            p.iter()
                .zip(q.iter())
                .take(3)
                .any(|(x, y)| x.abs_diff(*y) > by)
        })
        .count();
    changed as f64 / (a.len() / channels) as f64
}
