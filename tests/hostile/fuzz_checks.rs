//! What each fuzz target does with one input: the same functions run under libFuzzer
//! (`fuzz/fuzz_targets/*.rs` include this file) and in `cargo test`, where
//! [`super::fuzz_crashes`] replays every input the fuzzer ever found a fault with.
//!
//! Each function feeds the bytes to a reader as the app and the CLI do and, when the reader
//! accepts them, does the cheap work a command does next (forward kinematics of some frames,
//! writing BVH and reading it back, normals and mass properties of a mesh, decoding frames of
//! a compressed clip). A panic, an abort, a hang or unbounded memory anywhere is a fault; an
//! error value is the right answer to bad input. The only assertions are properties that hold
//! for every input a reader accepts.

use kaiten::anim::fk;
use kaiten::codec::file as kac;
use kaiten::mesh;
use kaiten::mocap::{Motion, Wrap, asf_amc, bvh};
use kaiten::physics::mass::MassProperties;
use kaiten::physics::shapes::TriangleMesh;
use kaiten::rotation::euler::EulerConvention;
use kaiten::settings::Settings;
use std::path::Path;

/// The frames of a clip worth posing: the first, the middle and the last.
fn some_frames(frames: usize) -> [usize; 3] {
    let last = frames.saturating_sub(1);
    [0, last / 2, last]
}

/// Forward kinematics of some frames, checked to give a position per joint and End Site.
fn pose_some_frames(motion: &Motion) {
    let skel = &motion.skeleton;
    let clip = &motion.clip;
    if clip.frame_count() == 0 {
        return;
    }
    for f in some_frames(clip.frame_count()) {
        let points = fk::world_positions(skel, clip.frame(f));
        assert_eq!(points.len(), skel.joints.len() + skel.end_sites.len());
    }
    let _ = clip.sample(clip.duration_secs() * 0.5, Wrap::Loop);
}

/// A BVH file: read, posed, written back as BVH and read again. What the writer produces from
/// a motion the reader accepted must read back with the same joints and frames.
pub fn bvh(data: &[u8]) {
    let path = Path::new("fuzz.bvh");
    let Ok(motion) = bvh::parse(data, path) else {
        return;
    };
    pose_some_frames(&motion);
    let order: EulerConvention = "ZXY".parse().expect("an intrinsic order");
    if let Ok(text) = bvh::write(&motion, order) {
        let again = bvh::parse(text.as_bytes(), Path::new("fuzz-written.bvh"))
            .unwrap_or_else(|e| panic!("written BVH does not read back: {e}\n{text}"));
        assert_eq!(again.skeleton.joints.len(), motion.skeleton.joints.len());
        assert_eq!(again.clip.frame_count(), motion.clip.frame_count());
    }
}

/// An ASF skeleton and an AMC motion in one input: the ASF, a zero byte, then the AMC (an
/// input without a zero byte is an ASF alone).
pub fn asf_amc(data: &[u8]) {
    let (asf_bytes, amc_bytes) = match data.iter().position(|&b| b == 0) {
        Some(i) => (&data[..i], Some(&data[i + 1..])),
        None => (data, None),
    };
    let Ok(asf) = asf_amc::parse_asf(asf_bytes, Path::new("fuzz.asf")) else {
        return;
    };
    let Some(amc_bytes) = amc_bytes else {
        return;
    };
    if let Ok(motion) = asf_amc::parse_amc(&asf, amc_bytes, Path::new("fuzz.amc")) {
        pose_some_frames(&motion);
    }
}

/// An OBJ mesh: read, its normals computed, fitted to the unit box, and its holes closed and
/// mass properties integrated as the rigid-body demo does.
pub fn obj(data: &[u8]) {
    let Ok(mut mesh) = mesh::parse_obj_bytes(data, "fuzz.obj") else {
        return;
    };
    assert!(
        mesh.indices
            .iter()
            .all(|&i| (i as usize) < mesh.positions.len()),
        "an index past the vertices"
    );
    mesh.compute_normals();
    let mesh = mesh.normalized();
    let mut solid = TriangleMesh::from_f32(&mesh.positions, &mesh.indices);
    solid.close_holes();
    if let Ok(mass) = MassProperties::from_mesh(&solid.positions, &solid.triangles, 1000.0) {
        assert!(
            mass.volume.is_finite(),
            "a mesh the reader accepted has volume {}",
            mass.volume
        );
    }
}

/// The window's settings file.
pub fn settings(data: &[u8]) {
    let (s, warning) = Settings::from_bytes(data, Path::new("settings.json"));
    if warning.is_none() {
        assert!((0.5..=4.0).contains(&s.ui_scale), "scale {}", s.ui_scale);
    }
}

/// A `.kac` compressed clip. The checksum in its header is set to the body's before the
/// parse, so that mutated bytes reach the skeleton and stream readers rather than stopping at
/// the checksum (which [`kac::from_bytes`] checks first); then some frames are decoded.
pub fn kac(data: &[u8]) {
    // The checksum is the header's last four bytes.
    const HEADER: usize = kac::HEADER_BYTES;
    let mut bytes = data.to_vec();
    if bytes.len() >= HEADER {
        let crc = crc32fast::hash(&bytes[HEADER..]);
        bytes[HEADER - 4..HEADER].copy_from_slice(&crc.to_le_bytes());
    }
    let Ok(file) = kac::from_bytes(&bytes) else {
        return;
    };
    let dec = &file.decoder;
    let joints = dec.joint_count();
    assert_eq!(joints, file.skeleton.joints.len());
    if dec.frame_count() == 0 {
        return;
    }
    let mut translations = vec![glam::Vec3::ZERO; joints];
    let mut rotations = vec![glam::Quat::IDENTITY; joints];
    for f in some_frames(dec.frame_count()) {
        dec.decode_frame(f, &mut translations, &mut rotations);
    }
    let _ = dec.sample(dec.frame_time_secs() * 1.5, Wrap::Clamp);
}
