//! Every input with which a fuzz target (tools/fuzz.sh) found a fault, replayed through the same
//! check ([`super::fuzz_checks`]): tests/fixtures/fuzz/TARGET/ holds them, one file each, as
//! libFuzzer wrote them (`crash-…`, `oom-…`, `timeout-…`), beside eight inputs of the corpus
//! each target grew in its 10-minute run (`corpus-…`, spread by size), so that the paths the
//! fuzzer reached stay replayed where it found no fault. Each must run to its end: no panic,
//! within a time many times what the readers take on it.

use super::fuzz_checks;
use super::*;

/// What a target does with one input.
type Check = fn(&[u8]);

/// The targets and their checks, by the name of their folder.
const TARGETS: [(&str, Check); 5] = [
    ("bvh", fuzz_checks::bvh),
    ("asf_amc", fuzz_checks::asf_amc),
    ("obj", fuzz_checks::obj),
    ("settings", fuzz_checks::settings),
    ("kac", fuzz_checks::kac),
];

/// The kept inputs of one target, sorted by name.
fn kept(target: &str) -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures/fuzz")
        .join(target);
    let Ok(entries) = std::fs::read_dir(&dir) else {
        return Vec::new();
    };
    let mut files: Vec<PathBuf> = entries
        .map(|e| e.expect("a readable folder").path())
        .filter(|p| p.is_file())
        .collect();
    files.sort();
    files
}

#[test]
fn every_kept_fuzz_input_runs_to_its_end() {
    let mut replayed = 0;
    for (target, check) in TARGETS {
        for file in kept(target) {
            let bytes = std::fs::read(&file).expect("a kept input");
            let name = file.display().to_string();
            let ran = within(Duration::from_secs(60), move || {
                std::panic::catch_unwind(|| check(&bytes)).is_ok()
            });
            assert!(ran, "{target}: {name} panics");
            replayed += 1;
        }
    }
    assert!(replayed > 0, "no kept fuzz inputs in tests/fixtures/fuzz");
}
