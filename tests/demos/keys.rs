//! Each demo's keys are declared once ([`Demo::keys`]): the demo takes exactly those, none of
//! them is a shell key, and README's key tables are the same lists.

use kaiten::demos::REGISTRY;
use kaiten::shell::{KEYS, is_shell_key};

/// Every key a demo could be given: the letters and the punctuation keys.
fn candidates() -> Vec<egui::Key> {
    use egui::Key;
    let mut keys: Vec<Key> = ('A'..='Z')
        .map(|c| Key::from_name(&c.to_string()).expect("a letter key"))
        .collect();
    keys.extend([
        Key::OpenBracket,
        Key::CloseBracket,
        Key::Minus,
        Key::Plus,
        Key::Equals,
        Key::Comma,
        Key::Period,
        Key::Slash,
        Key::Backspace,
        Key::Tab,
        Key::Enter,
    ]);
    keys.retain(|&k| !is_shell_key(k));
    keys
}

#[test]
fn every_demo_takes_exactly_the_keys_it_declares() {
    // Every key in the shell's table is one the shell takes.
    for key in [
        egui::Key::E,
        egui::Key::Space,
        egui::Key::Num9,
        egui::Key::F11,
    ] {
        assert!(is_shell_key(key), "{key:?}");
    }
    for entry in REGISTRY {
        let mut demo = (entry.build)();
        let declared: Vec<egui::Key> = entry
            .keys
            .iter()
            .flat_map(|k| k.keys.iter().copied())
            .collect();
        for k in &declared {
            assert!(
                !is_shell_key(*k),
                "{}: {k:?} is the shell's, the demo never sees it",
                entry.id
            );
        }
        for key in candidates() {
            assert_eq!(
                demo.key(key),
                declared.contains(&key),
                "{}: {key:?} is {}declared but the demo {} it",
                entry.id,
                if declared.contains(&key) { "" } else { "not " },
                if declared.contains(&key) {
                    "ignores"
                } else {
                    "takes"
                }
            );
        }
    }
}

/// README's two key tables as they must read, generated from the code.
fn expected_tables() -> [String; 2] {
    let mut shell = String::from("| key | does |\n|---|---|\n");
    for (key, what) in KEYS {
        shell += &format!("| {} | {} |\n", key.en, what.en);
    }
    let mut out = String::from("| demo | keys | does |\n|---|---|---|\n");
    for entry in REGISTRY {
        for k in entry.keys {
            out += &format!("| `{}` | {} | {} |\n", entry.id, k.names(), k.does.en);
        }
    }
    [shell, out]
}

#[test]
fn readme_key_tables_are_the_declared_keys() {
    let readme = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md"))
        .expect("README.md");
    for expected in expected_tables() {
        assert!(
            readme.replace("\r\n", "\n").contains(&expected),
            "README.md's key table differs from the code; it should read:\n\n{expected}"
        );
    }
}

#[test]
fn f4_opens_the_claims_screen_from_any_demo() {
    let mut headless = kaiten::headless::Headless::new([640, 360]).expect("a GPU adapter");
    headless.viewer().select("ik").expect("ik");
    headless.press(egui::Key::F4);
    headless.frame(0.0);
    assert_eq!(headless.viewer().current_id(), "claims");
}
