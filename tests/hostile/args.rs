//! Negative numbers reach kaiten's own messages, never clap's "unexpected argument".

use super::*;

#[test]
fn negative_numbers_get_a_message_naming_what_is_expected() {
    let cases: &[&[&str]] = &[
        &[
            "record",
            "--demo",
            "title",
            "--out",
            "x.gif",
            "--seconds",
            "-1",
        ],
        &[
            "record", "--demo", "title", "--out", "x.gif", "--size", "-1x5",
        ],
        &[
            "shot", "--demo", "title", "--out", "x.png", "--size", "-64x64",
        ],
        &["shot", "--demo", "title", "--out", "x.png", "--scale", "-1"],
        &["smooth", "--builtin", "jump", "--sigma", "-1"],
        &["smooth", "--builtin", "jump", "--cm-per-unit", "-1"],
    ];
    for args in cases {
        let out = kaiten(args);
        assert!(!out.status.success(), "{args:?}");
        let err = stderr(&out);
        assert!(!err.contains("unexpected argument"), "{args:?}: {err}");
        assert!(err.contains("expected"), "{args:?}: {err}");
    }
}
