//! docs/viewer.md's "Adding a demo" names code that exists: every `Type::item` it names is
//! declared in src/, every file it names is there, and its `Entry` example has exactly the
//! fields of `demos::Entry`, so the page cannot drift from the code a newcomer follows.

use std::path::Path;

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// The section `## Adding a demo` of docs/viewer.md, up to the next `## ` heading.
fn section() -> String {
    let page = std::fs::read_to_string(root().join("docs/viewer.md")).expect("docs/viewer.md");
    let start = page.find("## Adding a demo").expect("the section");
    let rest = &page[start + 3..];
    let end = rest.find("\n## ").map_or(rest.len(), |e| e);
    rest[..end].to_string()
}

/// Every .rs file of src/, concatenated.
fn sources() -> String {
    let mut out = String::new();
    let mut stack = vec![root().join("src")];
    while let Some(dir) = stack.pop() {
        for entry in std::fs::read_dir(dir).expect("src/") {
            let path = entry.expect("entry").path();
            if path.is_dir() {
                stack.push(path);
            } else if path.extension().is_some_and(|e| e == "rs") {
                out += &std::fs::read_to_string(&path).expect("source");
            }
        }
    }
    out
}

/// `word` stands in `text` as a whole identifier after `before` (e.g. "fn ", "struct ").
fn declared(text: &str, before: &str, word: &str) -> bool {
    let needle = format!("{before}{word}");
    text.match_indices(&needle).any(|(at, _)| {
        text[at + needle.len()..]
            .chars()
            .next()
            .is_none_or(|c| !(c.is_alphanumeric() || c == '_'))
    })
}

/// The backticked spans outside code blocks.
fn spans(section: &str) -> Vec<String> {
    let mut prose = String::new();
    let mut in_block = false;
    for line in section.lines() {
        if line.starts_with("```") {
            in_block = !in_block;
        } else if !in_block {
            prose += line;
            prose += "\n";
        }
    }
    prose
        .split('`')
        .skip(1)
        .step_by(2)
        .map(str::to_string)
        .collect()
}

#[test]
fn adding_a_demo_names_code_that_exists() {
    let section = section();
    let src = sources();
    let mut missing = Vec::new();
    let mut checked = 0;
    for span in spans(&section) {
        // `src/demos/NAME.rs` is the file the reader writes
        if let Some(file) = span
            .strip_prefix("src/")
            .filter(|f| f.ends_with(".rs") && !f.contains("NAME"))
        {
            checked += 1;
            if !root().join("src").join(file).exists() {
                missing.push(span);
            }
            continue;
        }
        let Some((ty, item)) = span.split_once("::") else {
            continue;
        };
        let ok_ident =
            |s: &str| !s.is_empty() && s.chars().all(|c| c.is_alphanumeric() || c == '_');
        if !ok_ident(ty) || !ok_ident(item) || !ty.starts_with(|c: char| c.is_uppercase()) {
            continue;
        }
        checked += 1;
        let type_ok = ["struct ", "trait ", "enum "]
            .iter()
            .any(|b| declared(&src, b, ty));
        let item_ok = ["fn ", "pub ", "pub const "]
            .iter()
            .any(|b| declared(&src, b, item))
            || declared(&src, "    ", &format!("{item}("))
            || declared(&src, "    ", &format!("{item} {{"));
        if !type_ok || !item_ok {
            missing.push(span);
        }
    }
    assert!(checked >= 20, "only {checked} names checked");
    assert!(
        missing.is_empty(),
        "docs/viewer.md names what src/ does not have: {missing:?}"
    );
}

#[test]
fn the_entry_example_has_the_fields_of_entry() {
    let section = section();
    let block = section
        .split("```rust")
        .nth(1)
        .and_then(|b| b.split("```").next())
        .expect("a rust block");
    let fields_of = |text: &str, indent: &str| -> Vec<String> {
        text.lines()
            .filter_map(|l| l.strip_prefix(indent))
            .filter(|l| !l.starts_with(' ') && !l.starts_with("//") && !l.starts_with('#'))
            .filter_map(|l| {
                l.split_once(':')
                    .map(|(f, _)| f.trim().trim_start_matches("pub ").to_string())
            })
            .filter(|f| !f.is_empty() && f.chars().all(|c| c.is_alphanumeric() || c == '_'))
            .collect()
    };
    let mut example = fields_of(block, "    ");
    let demo = std::fs::read_to_string(root().join("src/demos/demo.rs")).expect("demo.rs");
    let start = demo.find("pub struct Entry {").expect("struct Entry");
    let body = &demo[start..start + demo[start..].find("\n}").expect("its end")];
    let mut fields = fields_of(body, "    ");
    example.sort();
    fields.sort();
    assert!(fields.len() >= 5, "fields of Entry: {fields:?}");
    assert_eq!(
        example, fields,
        "docs/viewer.md's Entry example against demos::Entry"
    );
}
