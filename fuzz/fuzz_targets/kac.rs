//! libFuzzer target: [`checks::kac`] on each input (tests/hostile/fuzz_checks.rs).
#![no_main]

// Each target calls one of the checks; the others are unused here.
#[allow(dead_code)]
#[path = "../../tests/hostile/fuzz_checks.rs"]
mod checks;

libfuzzer_sys::fuzz_target!(|data: &[u8]| checks::kac(data));
