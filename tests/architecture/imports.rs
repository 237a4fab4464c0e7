//! The import graph of the library (src/, without the binary's main.rs and cli/): which file
//! imports which, read from `use` items (brace groups expanded) and inline `crate::`, `super::`
//! and `self::` paths, each resolved to the deepest module file it names. Arrows must point
//! one way: the graph has no circle. A module's own `#[cfg(test)] mod tests` is left out:
//! tests sit above everything.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

type Module = Vec<String>;

/// Every module file of the library, by module path (`[]` is lib.rs).
fn modules(src: &Path) -> BTreeMap<Module, PathBuf> {
    let mut out = BTreeMap::new();
    let mut stack = vec![src.to_path_buf()];
    while let Some(dir) = stack.pop() {
        for entry in std::fs::read_dir(&dir).expect("src/ readable") {
            let path = entry.expect("entry").path();
            if path.is_dir() {
                stack.push(path);
                continue;
            }
            if path.extension().is_none_or(|e| e != "rs") {
                continue;
            }
            let rel = path.strip_prefix(src).expect("under src");
            let mut parts: Vec<String> = rel
                .iter()
                .map(|p| p.to_string_lossy().trim_end_matches(".rs").to_string())
                .collect();
            if parts == ["main"] || parts[0] == "cli" {
                continue;
            }
            if parts == ["lib"] || parts.last().is_some_and(|p| p == "mod") {
                parts.pop();
            }
            out.insert(parts, path);
        }
    }
    out
}

/// `text` without comments and string literals (so paths in prose and strings do not count),
/// cut before the module's unit tests.
fn code_of(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let b = text.as_bytes();
    let mut i = 0;
    while i < b.len() {
        if b[i..].starts_with(b"//") {
            while i < b.len() && b[i] != b'\n' {
                i += 1;
            }
        } else if b[i..].starts_with(b"/*") {
            let end = text[i + 2..].find("*/").map_or(b.len(), |e| i + 2 + e + 2);
            i = end;
        } else if b[i] == b'"' {
            i += 1;
            while i < b.len() && b[i] != b'"' {
                i += if b[i] == b'\\' { 2 } else { 1 };
            }
            i += 1;
            out.push_str("\"\"");
        } else if b[i] == b'\'' && i + 2 < b.len() && (b[i + 2] == b'\'' || b[i + 1] == b'\\') {
            // a char literal ('"', '\n'): skip it so a quote inside does not open a string
            let end = text[i + 1..].find('\'').map_or(b.len(), |e| i + 1 + e + 1);
            i = end.max(i + 3);
        } else {
            let c = text[i..].chars().next().expect("a char");
            out.push(c);
            i += c.len_utf8();
        }
    }
    match out.find("#[cfg(test)]\nmod tests") {
        Some(cut) => out[..cut].to_string(),
        None => out,
    }
}

/// `a::{b, c::{d, e}}` → `a::b`, `a::c::d`, `a::c::e`.
fn expand(tree: &str) -> Vec<String> {
    let tree: String = tree.chars().filter(|c| !c.is_whitespace()).collect();
    let mut parts = Vec::new();
    let (mut depth, mut start) = (0, 0);
    for (i, c) in tree.char_indices() {
        match c {
            '{' => depth += 1,
            '}' => depth -= 1,
            ',' if depth == 0 => {
                parts.push(tree[start..i].to_string());
                start = i + 1;
            }
            _ => {}
        }
    }
    parts.push(tree[start..].to_string());
    let mut out = Vec::new();
    for p in parts.into_iter().filter(|p| !p.is_empty()) {
        match p.split_once('{') {
            Some((head, rest)) => {
                let inner = &rest[..rest.rfind('}').unwrap_or(rest.len())];
                out.extend(expand(inner).into_iter().map(|s| format!("{head}{s}")));
            }
            None => out.push(p),
        }
    }
    out
}

/// Every path the code names: `use` items and inline `crate::`/`super::`/`self::` paths.
fn paths_of(code: &str) -> Vec<String> {
    let mut out = Vec::new();
    let words: Vec<(usize, &str)> = code.match_indices("use ").collect();
    for (at, _) in words {
        let before = code[..at].chars().next_back();
        if before.is_some_and(|c| c.is_alphanumeric() || c == '_') {
            continue;
        }
        if let Some(end) = code[at..].find(';') {
            out.extend(expand(&code[at + 4..at + end]));
        }
    }
    for root in ["crate::", "super::", "self::"] {
        for (at, _) in code.match_indices(root) {
            let before = code[..at].chars().next_back();
            if before.is_some_and(|c| c.is_alphanumeric() || c == '_' || c == ':') {
                continue;
            }
            let rest = &code[at..];
            let end = rest
                .find(|c: char| !(c.is_alphanumeric() || c == '_' || c == ':'))
                .unwrap_or(rest.len());
            // `super::{a, b}` is a `use` group, read whole above
            if !rest[..end].ends_with("::") {
                out.push(rest[..end].to_string());
            }
        }
    }
    out
}

/// The module file `path` (seen from `module`) lands in, if it is one of the library's.
fn resolve(
    module: &Module,
    is_dir: bool,
    path: &str,
    mods: &BTreeMap<Module, PathBuf>,
) -> Option<Module> {
    let path = path.split(" as ").next().unwrap_or(path);
    let segs: Vec<&str> = path.split("::").filter(|s| !s.is_empty()).collect();
    let first = *segs.first()?;
    let parent: Module = if is_dir {
        module.clone()
    } else {
        module[..module.len().saturating_sub(1)].to_vec()
    };
    let (mut cur, rest): (Module, &[&str]) = match first {
        "crate" => (Vec::new(), &segs[1..]),
        "super" | "self" => {
            let mut cur = module.clone();
            let mut i = 0;
            while i < segs.len() && (segs[i] == "super" || segs[i] == "self") {
                if segs[i] == "super" {
                    cur.pop();
                }
                i += 1;
            }
            (cur, &segs[i..])
        }
        child => {
            let mut c = parent.clone();
            c.push(child.to_string());
            if !mods.contains_key(&c) {
                return None;
            }
            (parent, &segs[..])
        }
    };
    for s in rest {
        let mut next = cur.clone();
        next.push((*s).to_string());
        if mods.contains_key(&next) {
            cur = next;
        } else {
            break;
        }
    }
    mods.contains_key(&cur).then_some(cur)
}

/// The graph: each module file and the module files it imports.
fn graph(src: &Path) -> BTreeMap<Module, BTreeSet<Module>> {
    let mods = modules(src);
    let mut edges = BTreeMap::new();
    for (module, file) in &mods {
        let is_dir = file.ends_with("mod.rs") || file.ends_with("lib.rs");
        let code = code_of(&std::fs::read_to_string(file).expect("readable"));
        let targets: BTreeSet<Module> = paths_of(&code)
            .iter()
            .filter_map(|p| resolve(module, is_dir, p, &mods))
            .filter(|t| t != module && !t.is_empty())
            .collect();
        edges.insert(module.clone(), targets);
    }
    edges
}

/// Strongly connected components of more than one file (Tarjan).
fn circles(edges: &BTreeMap<Module, BTreeSet<Module>>) -> Vec<Vec<Module>> {
    struct State<'a> {
        edges: &'a BTreeMap<Module, BTreeSet<Module>>,
        index: BTreeMap<&'a Module, usize>,
        low: BTreeMap<&'a Module, usize>,
        stack: Vec<&'a Module>,
        on: BTreeSet<&'a Module>,
        out: Vec<Vec<Module>>,
    }
    fn visit<'a>(s: &mut State<'a>, v: &'a Module) {
        let n = s.index.len();
        s.index.insert(v, n);
        s.low.insert(v, n);
        s.stack.push(v);
        s.on.insert(v);
        for w in &s.edges[v] {
            if !s.index.contains_key(w) {
                visit(s, w);
                let lw = s.low[w];
                let lv = s.low[v];
                s.low.insert(v, lv.min(lw));
            } else if s.on.contains(w) {
                let iw = s.index[w];
                let lv = s.low[v];
                s.low.insert(v, lv.min(iw));
            }
        }
        if s.low[v] == s.index[v] {
            let mut comp = Vec::new();
            while let Some(w) = s.stack.pop() {
                s.on.remove(w);
                comp.push(w.clone());
                if w == v {
                    break;
                }
            }
            if comp.len() > 1 {
                s.out.push(comp);
            }
        }
    }
    let mut s = State {
        edges,
        index: BTreeMap::new(),
        low: BTreeMap::new(),
        stack: Vec::new(),
        on: BTreeSet::new(),
        out: Vec::new(),
    };
    for v in edges.keys() {
        if !s.index.contains_key(v) {
            visit(&mut s, v);
        }
    }
    s.out
}

fn name(m: &Module) -> String {
    if m.is_empty() {
        "lib".into()
    } else {
        m.join("::")
    }
}

/// The floors: each file one above the highest file it imports (what docs/architecture.md
/// draws); `cargo test imports -- --nocapture` prints them.
fn floors(edges: &BTreeMap<Module, BTreeSet<Module>>) -> BTreeMap<Module, usize> {
    fn floor(
        m: &Module,
        edges: &BTreeMap<Module, BTreeSet<Module>>,
        memo: &mut BTreeMap<Module, usize>,
    ) -> usize {
        if let Some(&f) = memo.get(m) {
            return f;
        }
        memo.insert(m.clone(), 0);
        let f = edges[m]
            .iter()
            .map(|t| floor(t, edges, memo) + 1)
            .max()
            .unwrap_or(0);
        memo.insert(m.clone(), f);
        f
    }
    let mut memo = BTreeMap::new();
    for m in edges.keys() {
        floor(m, edges, &mut memo);
    }
    memo
}

fn src() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("src")
}

#[test]
fn the_library_imports_without_a_circle() {
    let edges = graph(&src());
    let found = circles(&edges);
    let mut by_floor: BTreeMap<usize, Vec<String>> = BTreeMap::new();
    for (m, f) in floors(&edges) {
        by_floor.entry(f).or_default().push(name(&m));
    }
    for (f, names) in &by_floor {
        println!("floor {f}: {}", names.join(", "));
    }
    let described: Vec<String> = found
        .iter()
        .map(|c| {
            let set: BTreeSet<&Module> = c.iter().collect();
            let arrows: Vec<String> = c
                .iter()
                .flat_map(|a| {
                    edges[a]
                        .iter()
                        .filter(|b| set.contains(b))
                        .map(move |b| format!("{} -> {}", name(a), name(b)))
                })
                .collect();
            arrows.join(", ")
        })
        .collect();
    assert!(found.is_empty(), "import circles: {described:#?}");
    assert!(edges.len() > 50, "only {} files read", edges.len());
}

/// The reader must see the circles there are: a file that imports its parent which imports it.
#[test]
fn a_circle_is_found() {
    let dir = std::env::temp_dir().join(format!("kaiten-imports-{}", std::process::id()));
    std::fs::create_dir_all(dir.join("a")).expect("temp dir");
    std::fs::write(dir.join("lib.rs"), "pub mod a;\npub mod b;\n").expect("write");
    std::fs::write(
        dir.join("a/mod.rs"),
        "pub mod x;\nuse crate::b::{Thing, other::{More}};\n// use crate::c;\n",
    )
    .expect("write");
    std::fs::write(
        dir.join("a/x.rs"),
        "use super::Y;\nfn f() { let s = \"crate::b\"; }\n",
    )
    .expect("write");
    std::fs::write(dir.join("b.rs"), "pub fn g() { crate::a::x::h(); }\n").expect("write");
    let edges = graph(&dir);
    let _ = std::fs::remove_dir_all(&dir);
    let a = vec!["a".to_string()];
    let x = vec!["a".to_string(), "x".to_string()];
    let b = vec!["b".to_string()];
    assert_eq!(edges[&a], BTreeSet::from([b.clone()]));
    assert_eq!(edges[&x], BTreeSet::from([a.clone()]));
    assert_eq!(edges[&b], BTreeSet::from([x.clone()]));
    assert_eq!(circles(&edges).len(), 1);
}
