//! Seeded byte-level mutations of real files never make a reader panic, and every error names a
//! line inside the file. The files are cut to a few frames (with `Frames:` fixed up) so 10k+
//! parses stay within a few seconds in a debug build.

use crate::common::data::mocap_dir;
use kaiten::mocap::{MocapError, asf_amc, bvh};
use rand::rngs::StdRng;
use rand::{RngExt, SeedableRng};
use std::path::Path;

/// Tokens that steer mutations into the parsers' interesting branches.
const TOKENS: [&[u8]; 14] = [
    b"{",
    b"}",
    b"\n",
    b"\r\n",
    b"\t",
    b" ",
    b"-",
    b"e",
    b"1e39",
    b"99999999999999999999",
    b"End Site",
    b"JOINT",
    b"nan",
    b"\xff\xfe",
];

fn mutate(rng: &mut StdRng, base: &[u8]) -> Vec<u8> {
    let mut v = base.to_vec();
    for _ in 0..rng.random_range(1..4) {
        let at = rng.random_range(0..=v.len());
        match rng.random_range(0..6) {
            0 if at < v.len() => v[at] = rng.random(),
            1 if at < v.len() => {
                v.remove(at);
            }
            2 => {
                let t = TOKENS[rng.random_range(0..TOKENS.len())];
                v.splice(at..at, t.iter().copied());
            }
            3 => {
                let end = (at + rng.random_range(1..200)).min(v.len());
                v.drain(at..end);
            }
            4 => {
                let end = (at + rng.random_range(1..60)).min(v.len());
                let chunk = v[at..end].to_vec();
                v.splice(at..at, chunk);
            }
            _ => v.truncate(at),
        }
    }
    v
}

/// Lines of the text as the readers see it (after BOM, UTF-16 and CR decoding: a mutation can
/// add a lone CR or a byte-order mark).
fn line_count(bytes: &[u8]) -> usize {
    let text = kaiten::mocap::decode_text(bytes).map_or(bytes.to_vec(), |t| t.into_owned());
    text.iter().filter(|&&b| b == b'\n').count() + 1
}

fn check(result: Result<kaiten::mocap::Motion, MocapError>, bytes: &[u8]) -> bool {
    match result {
        Ok(m) => {
            assert!(m.clip.frame_count() >= 1);
            assert_eq!(m.clip.channel_count(), m.skeleton.channel_count());
            true
        }
        Err(MocapError::Parse { line, message, .. }) => {
            let message = message.to_string();
            assert!(
                (1..=line_count(bytes)).contains(&line),
                "line {line}: {message}"
            );
            assert!(
                message.starts_with("expected")
                    || message.contains("expected")
                    || message.contains("twice")
                    || message.contains("parent")
                    || message.contains("not in the"),
                "{message}"
            );
            false
        }
        Err(e) => panic!("unexpected error kind: {e}"),
    }
}

/// The first `frames` frame lines of a BVH, with `Frames:` set to match.
fn cut_bvh(text: &[u8], frames: usize) -> Vec<u8> {
    let s = String::from_utf8_lossy(text);
    let (head, rest) = s.split_at(
        s.find("Frame Time:")
            .unwrap_or_else(|| panic!("no Frame Time")),
    );
    let mut lines = rest.split_inclusive('\n');
    let time_line = lines.next().unwrap_or_default();
    let head = head.replacen(
        head[head.find("Frames:").unwrap_or_default()..]
            .lines()
            .next()
            .unwrap_or_default(),
        &format!("Frames: {frames}"),
        1,
    );
    let body: String = lines.take(frames).collect();
    format!("{head}{time_line}{body}").into_bytes()
}

#[test]
fn bvh_mutations_never_panic() {
    let Some(dir) = mocap_dir() else { return };
    // The mixed-line-ending 3ds Max file: CRLF header, LF frames.
    let full =
        std::fs::read(dir.join("cmu_131_01_walk_3dsmax.bvh")).unwrap_or_else(|e| panic!("{e}"));
    let base = cut_bvh(&full, 3);
    assert!(check(bvh::parse(&base, Path::new("base.bvh")), &base));
    let mut rng = StdRng::seed_from_u64(0x6b61_6974_656e);
    let mut ok = 0;
    for _ in 0..10_000 {
        let bytes = mutate(&mut rng, &base);
        ok += check(bvh::parse(&bytes, Path::new("mutant.bvh")), &bytes) as usize;
    }
    // Most mutations must be caught, and some (e.g. a changed digit) must still parse.
    assert!(ok > 100 && ok < 9_000, "{ok} of 10000 parsed");
}

#[test]
fn asf_amc_mutations_never_panic() {
    let Some(dir) = mocap_dir() else { return };
    let asf_base = std::fs::read(dir.join("cmu_01.asf")).unwrap_or_else(|e| panic!("{e}"));
    let amc_full = std::fs::read(dir.join("cmu_01_01.amc")).unwrap_or_else(|e| panic!("{e}"));
    // Header and the first two frames (29 bone lines each) of the AMC.
    let amc_text = String::from_utf8_lossy(&amc_full);
    let amc_base: Vec<u8> = amc_text
        .split_inclusive('\n')
        .take(3 + 2 * 30)
        .collect::<String>()
        .into_bytes();
    let asf =
        asf_amc::parse_asf(&asf_base, Path::new("base.asf")).unwrap_or_else(|e| panic!("{e}"));
    assert!(check(
        asf_amc::parse_amc(&asf, &amc_base, Path::new("base.amc")),
        &amc_base
    ));
    let mut rng = StdRng::seed_from_u64(0x0a5f_0a3c);
    for _ in 0..5_000 {
        let bytes = mutate(&mut rng, &asf_base);
        match asf_amc::parse_asf(&bytes, Path::new("mutant.asf")) {
            Ok(mutant) => {
                let _ = check(
                    asf_amc::parse_amc(&mutant, &amc_base, Path::new("base.amc")),
                    &amc_base,
                );
            }
            Err(e) => {
                let line = e.line().unwrap_or_else(|| panic!("{e}"));
                assert!((1..=line_count(&bytes)).contains(&line), "{e}");
            }
        }
        let bytes = mutate(&mut rng, &amc_base);
        let _ = check(
            asf_amc::parse_amc(&asf, &bytes, Path::new("mutant.amc")),
            &bytes,
        );
    }
}
