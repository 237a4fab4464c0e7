//! The .kac file: a saved clip loads back to the same poses; every truncation, a spread of bit
//! flips, foreign files and a wrong skeleton are refused with an error (or, for a flip the
//! checksum cannot see, decoded within budget), never a panic.

use crate::max_vertex_error_cm;
use kaiten::anim::measure::CM_PER_CMU_UNIT;
use kaiten::codec::file::{self, FormatError};
use kaiten::codec::{CodecSpace, Decoder, Settings, encode};
use kaiten::mocap::{Motion, procedural};

fn saved(m: &Motion, space: CodecSpace) -> (Vec<u8>, Vec<u8>) {
    let enc =
        encode(&m.skeleton, &m.clip, &Settings::new(space, CM_PER_CMU_UNIT)).expect("encodes");
    (file::to_bytes(&m.skeleton, &enc.bytes), enc.bytes)
}

#[test]
fn a_saved_clip_loads_back_with_its_skeleton_and_the_same_poses() {
    let m = procedural::dance();
    for space in CodecSpace::ALL {
        let (bytes, stream) = saved(&m, space);
        let kac = file::from_bytes(&bytes).expect("loads");
        assert_eq!(kac.skeleton, m.skeleton);
        assert_eq!(kac.stream, stream);
        assert_eq!(kac.decoder.space(), space);
        let direct = Decoder::new(&stream, &m.skeleton)
            .and_then(|d| d.to_clip(&m.skeleton))
            .expect("decodes");
        let loaded = kac.decoder.to_clip(&kac.skeleton).expect("decodes");
        assert_eq!(direct, loaded);
    }
    let dir = std::env::temp_dir().join(format!("kaiten-codec-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let path = dir.join("dance.kac");
    let (_, stream) = saved(&m, CodecSpace::Expmap);
    file::save(&path, &m.skeleton, &stream).expect("saves");
    let kac = file::load(&path).expect("loads from disk");
    assert_eq!(kac.stream, stream);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn every_truncation_is_refused() {
    let m = procedural::jump();
    let (bytes, stream) = saved(&m, CodecSpace::Expmap);
    for n in 0..bytes.len() {
        match file::from_bytes(&bytes[..n]) {
            Err(FormatError::Truncated { .. }) => {}
            Err(FormatError::Foreign) if n == 0 => {}
            other => panic!("{n} of {} bytes: {:?}", bytes.len(), other.map(|_| ())),
        }
    }
    // The stream alone, cut anywhere, is refused by the decoder too.
    for n in 0..stream.len() {
        assert!(
            Decoder::new(&stream[..n], &m.skeleton).is_err(),
            "stream cut at {n}"
        );
    }
}

#[test]
fn bit_flips_are_refused_or_decode_within_budget() {
    let m = procedural::jump();
    let (bytes, _) = saved(&m, CodecSpace::Expmap);
    let bits = bytes.len() * 8;
    let mut refused = 0;
    for bit in (0..bits).step_by(7) {
        let mut b = bytes.clone();
        b[bit / 8] ^= 1 << (bit % 8);
        match file::from_bytes(&b) {
            Err(e) => {
                assert!(!e.to_string().is_empty());
                refused += 1;
            }
            Ok(kac) => {
                let clip = kac
                    .decoder
                    .to_clip(&kac.skeleton)
                    .expect("a loaded file decodes");
                let err = max_vertex_error_cm(&m.skeleton, &m.clip, &clip, 3.0, CM_PER_CMU_UNIT);
                assert!(err <= 0.01, "bit {bit}: loaded, but {err} cm off");
            }
        }
    }
    assert!(refused > 0);
}

#[test]
fn flips_behind_a_recomputed_checksum_never_panic() {
    // A crafted file: a bit of the stream flipped and the checksum made to match, so only the
    // stream parser stands between it and the decoder. It may be refused or decode to anything,
    // but every read stays in bounds.
    let m = procedural::jump();
    let (bytes, stream) = saved(&m, CodecSpace::Euler);
    let start = bytes.len() - stream.len();
    let mut refused = 0;
    for bit in (start * 8..bytes.len() * 8).step_by(5) {
        let mut b = bytes.clone();
        b[bit / 8] ^= 1 << (bit % 8);
        let crc = crc32fast::hash(&b[file::HEADER_BYTES..]);
        b[20..24].copy_from_slice(&crc.to_le_bytes());
        match file::from_bytes(&b) {
            Err(_) => refused += 1,
            Ok(kac) => {
                let d = &kac.decoder;
                for f in [0, d.frame_count() / 2, d.frame_count() - 1] {
                    let pose = d.sample(
                        f as f32 * d.frame_time_secs() + 0.3 * d.frame_time_secs(),
                        kaiten::mocap::Wrap::Clamp,
                    );
                    assert_eq!(pose.rotations.len(), m.skeleton.joint_count());
                }
            }
        }
    }
    assert!(refused > 0, "some header flips must be refused");
}

#[test]
fn foreign_files_versions_and_trailing_bytes_are_refused_with_a_reason() {
    let m = procedural::jump();
    let (bytes, stream) = saved(&m, CodecSpace::Quat);
    let bvh = b"HIERARCHY\nROOT Hips\n{\n";
    assert_eq!(file::from_bytes(bvh).err(), Some(FormatError::Foreign));
    assert_eq!(file::from_bytes(&[]).err(), Some(FormatError::Foreign));
    let mut v2 = bytes.clone();
    v2[8] = 2;
    assert_eq!(file::from_bytes(&v2).err(), Some(FormatError::Version(2)));
    let mut longer = bytes.clone();
    longer.push(0);
    assert_eq!(
        file::from_bytes(&longer).err(),
        Some(FormatError::Trailing(1))
    );
    let mut flipped = bytes.clone();
    let last = flipped.len() - 1;
    flipped[last] ^= 0x10;
    let e = file::from_bytes(&flipped).expect_err("checksum");
    assert!(e.to_string().contains("checksum"), "{e}");
    // A stream given another skeleton.
    let other = procedural::dance();
    if other.skeleton.joint_count() != m.skeleton.joint_count() {
        assert!(Decoder::new(&stream, &other.skeleton).is_err());
    }
    let mut fewer = m.skeleton.clone();
    fewer.joints.pop();
    fewer.end_sites.retain(|e| e.parent < fewer.joints.len());
    let e = Decoder::new(&stream, &fewer).expect_err("joint count differs");
    assert!(e.to_string().contains("joints"), "{e}");
    // A missing file names itself.
    let e = file::load(std::path::Path::new("/nonexistent/clip.kac")).expect_err("absent");
    assert!(e.to_string().contains("/nonexistent/clip.kac"), "{e}");
}
