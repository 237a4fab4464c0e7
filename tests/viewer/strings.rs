//! Every word on screen comes from the string table (crate::text): no egui widget in the demos,
//! the shared widgets or the shell is given an English literal directly. A scan of the source
//! for the widget calls that show text, each with a string literal holding a letter; the table
//! itself (`table!` blocks), comments and the unit tests are not scanned.

use std::path::Path;

/// Widget calls whose text argument a person reads.
const CALLS: &[&str] = &[
    ".label(",
    ".heading(",
    ".button(",
    ".small_button(",
    ".strong(",
    ".small(",
    ".monospace(",
    ".colored_label(",
    ".checkbox(",
    ".radio_value(",
    ".selectable_label(",
    ".selectable_value(",
    ".on_hover_text(",
    ".selected_text(",
    ".text(",
    ".suffix(",
    "Label::new(",
    "Button::new(",
    "RichText::new(",
    "Window::new(",
    "Readout::quantity(",
    "Readout::timing(",
    "Readout::count(",
    "Readout::flag(",
    "Readout::text(",
];

/// The string literals of `line` (no escapes beyond \" handled: enough for a scan).
fn literals(line: &str) -> Vec<&str> {
    let mut out = Vec::new();
    let mut rest = line;
    while let Some(start) = rest.find('"') {
        let after = &rest[start + 1..];
        let mut end = None;
        let mut escaped = false;
        for (i, c) in after.char_indices() {
            match c {
                '\\' if !escaped => escaped = true,
                '"' if !escaped => {
                    end = Some(i);
                    break;
                }
                _ => escaped = false,
            }
        }
        let Some(end) = end else { break };
        out.push(&after[..end]);
        rest = &after[end + 1..];
    }
    out
}

/// Units, the same in both languages (SI and what the readouts use).
const UNITS: &[&str] = &[
    "ms", "µs", "ns", "kg", "cm", "mm", "Hz", "px", "MB", "kg·m²", "GFLOP/s",
];

/// A literal a person would read as words: two letters in a row outside `{placeholders}`
/// (so "{t:.2} s", "°", "×", "x", units and readout ids as first arguments are fine).
fn is_words(literal: &str) -> bool {
    if UNITS.contains(&literal.trim()) {
        return false;
    }
    let mut depth = 0;
    let mut run = 0;
    for c in literal.chars() {
        match c {
            '{' => depth += 1,
            '}' => depth -= 1,
            c if depth == 0 && c.is_alphabetic() => {
                run += 1;
                if run >= 2 {
                    return true;
                }
            }
            _ => run = 0,
        }
    }
    false
}

/// The code of the line after line index `n`.
fn next_line(src: &str, n: usize) -> String {
    let line = src.lines().nth(n + 1).unwrap_or("");
    line.split("//").next().unwrap_or("").to_string()
}

/// A `{name}` placeholder's name passed to `Tr::fill`: `("name", &value)`.
fn is_placeholder_name(args: &str, literal: &str) -> bool {
    args.contains(&format!("(\"{literal}\","))
        && literal
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '_')
}

/// `file:line: text` for every widget call in `src` given words directly.
fn untranslated(path: &Path, src: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut in_table = false;
    for (n, line) in src.lines().enumerate() {
        let code = line.split("//").next().unwrap_or("");
        if line.trim_start().starts_with("#[cfg(test)]") {
            break;
        }
        if code.contains("table! {") {
            in_table = true;
        }
        if in_table {
            if line.starts_with('}') {
                in_table = false;
            }
            continue;
        }
        for call in CALLS {
            let Some(at) = code.find(call) else { continue };
            let mut args = code[at + call.len()..].to_string();
            // A call whose arguments start on the next line.
            if args.trim().is_empty() {
                args = next_line(src, n);
            }
            let lits: Vec<&str> = literals(&args)
                .into_iter()
                .filter(|l| !is_placeholder_name(&args, l))
                .collect();
            // A readout's first literal is its id (kebab-case, never translated).
            let skip = usize::from(call.starts_with("Readout::"));
            if lits.iter().skip(skip).any(|l| is_words(l)) {
                out.push(format!("{}:{}: {}", path.display(), n + 1, line.trim()));
            }
        }
    }
    out
}

#[test]
fn no_widget_is_given_an_english_literal() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut found = Vec::new();
    for dir in ["demos", "ui", "shell"] {
        let mut files: Vec<_> = std::fs::read_dir(root.join(dir))
            .expect("a source folder")
            .map(|e| e.expect("an entry").path())
            .filter(|p| p.extension().is_some_and(|e| e == "rs"))
            .collect();
        files.sort();
        for path in files {
            let src = std::fs::read_to_string(&path).expect("readable source");
            found.extend(untranslated(&path, &src));
        }
    }
    assert!(
        found.is_empty(),
        "{} widget calls show words that are not in the string table:\n{}",
        found.len(),
        found.join("\n")
    );
}

#[test]
fn the_scan_finds_a_literal_and_spares_ids_units_and_tables() {
    let src = r#"
fn ui() {
    ui.label("Hello there");
    ui.label(T.hello.get());
    out.push(Readout::quantity("euler-error", T.error.get(), 1.0, "°"));
    out.push(Readout::quantity("expmap-error", "expmap error", 1.0, "°"));
    ui.add(egui::DragValue::new(&mut x).suffix(" s"));
    ui.label(T.summary.fill(&[("name", &name)]));
    ui.label(
        "Hello again",
    );
}
crate::text::table! {
    pub TEXT: Strings {
        hello: "Hello there", "こんにちは";
    }
}
"#;
    let found = untranslated(Path::new("x.rs"), src);
    assert_eq!(found.len(), 3, "{found:?}");
    assert!(found[0].starts_with("x.rs:3:") && found[1].starts_with("x.rs:6:"));
    assert!(found[2].starts_with("x.rs:9:"));
}
