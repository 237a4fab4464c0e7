//! The long tools' progress bars: drawn on a terminal, never on a pipe.

use crate::common::cli::{kaiten, kaiten_on_terminal, text};

/// Each tool, arguments that make it quick, and the count its bar shows.
const TOOLS: [(&str, &[&str], &str); 3] = [
    (
        "claims",
        &["--builtin", "dance", "--frames", "0:60", "--no-timing"],
        "/17 claims",
    ),
    (
        "smooth",
        &["--builtin", "dance", "--frames", "0:60"],
        "/4 spaces",
    ),
    (
        "compress",
        &[
            "--builtin",
            "dance",
            "--frames",
            "0:60",
            "--components",
            "4",
        ],
        "/3 spaces",
    ),
];

#[test]
fn a_terminal_shows_the_bar_and_a_pipe_gets_nothing() {
    for (tool, args, count) in TOOLS {
        let (status, shown) = kaiten_on_terminal(tool, args);
        assert!(status.success(), "{tool}: {shown}");
        assert!(shown.contains(count), "{tool} on a terminal: {shown:?}");
        let out = kaiten(tool, args);
        assert!(out.status.success(), "{tool}: {}", text(&out.stderr));
        assert_eq!(text(&out.stderr), "", "{tool} on a pipe");
    }
}
