//! Every file in the data dir loads with the counts its README.txt states.

use crate::common::data::{BVH_FILES, mocap_dir};
use kaiten::mocap::{Channel, bvh};
use kaiten::rotation::euler::Axis;

#[test]
fn every_bvh_loads_with_the_readme_counts() {
    let Some(dir) = mocap_dir() else { return };
    for f in &BVH_FILES {
        let m = bvh::load(&dir.join(f.file)).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(m.skeleton.joint_count(), f.joints, "{}", f.file);
        assert_eq!(m.skeleton.end_sites.len(), f.end_sites, "{}", f.file);
        assert_eq!(m.skeleton.channel_count(), f.channels, "{}", f.file);
        assert_eq!(m.clip.frame_count(), f.frames, "{}", f.file);
        assert_eq!(m.clip.frame_time_secs(), f.frame_time_secs, "{}", f.file);
        // Parents-first and End Site names as PARENT_end.
        for (i, j) in m.skeleton.joints.iter().enumerate() {
            assert!(j.parent.is_none_or(|p| p < i), "{}: {}", f.file, j.name);
        }
        for e in &m.skeleton.end_sites {
            assert_eq!(e.name, format!("{}_end", m.skeleton.joints[e.parent].name));
        }
    }
}

/// Rotation order as the channel letters, e.g. "ZYX".
fn order_of(channels: &[Channel]) -> String {
    channels
        .iter()
        .filter_map(|c| match c {
            Channel::Rotation(a) => Some(a.letter()),
            Channel::Position(_) => None,
        })
        .collect()
}

#[test]
fn channel_orders_match_the_readme() {
    let Some(dir) = mocap_dir() else { return };
    let walk = bvh::load(&dir.join("cmu_131_01_walk_3dsmax.bvh")).unwrap_or_else(|e| panic!("{e}"));
    let zxy: Vec<&str> = walk
        .skeleton
        .joints
        .iter()
        .filter(|j| order_of(&j.channels) == "ZXY")
        .map(|j| j.name.as_str())
        .collect();
    assert_eq!(zxy.len(), 12, "{zxy:?}");
    assert!(zxy.contains(&"LeftShoulder") && zxy.contains(&"RThumb"));
    let salsa =
        bvh::load(&dir.join("cmu_60_05_salsa_daz_scaled.bvh")).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(order_of(&salsa.skeleton.joints[0].channels), "ZYX");
    assert!(
        salsa.skeleton.joints[1..]
            .iter()
            .all(|j| order_of(&j.channels) == "ZXY")
    );
    let bandai = bvh::load(&dir.join("bandai_dataset-1_walk_normal_001.bvh"))
        .unwrap_or_else(|e| panic!("{e}"));
    let six = [
        Channel::Position(Axis::X),
        Channel::Position(Axis::Y),
        Channel::Position(Axis::Z),
        Channel::Rotation(Axis::Z),
        Channel::Rotation(Axis::X),
        Channel::Rotation(Axis::Y),
    ];
    assert!(bandai.skeleton.joints.iter().all(|j| j.channels == six));
}

#[test]
fn values_read_as_written() {
    let Some(dir) = mocap_dir() else { return };
    // First frame line of the jumps file starts "9.3722 17.8693 -17.3198 0 0 0 0 0 0 -17".
    let jumps = bvh::load(&dir.join("cmu_01_01_jumps.bvh")).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(
        &jumps.clip.channels(0)[..4],
        &[9.3722, 17.8693, -17.3198, 0.0]
    );
    assert_eq!(jumps.clip.channels(0)[9], -17.0);
    assert_eq!(
        jumps.clip.root_translation(0),
        glam::Vec3::new(9.3722, 17.8693, -17.3198)
    );
    // Bandai: position channels replace OFFSETs; the root stays at zero, Hips height 88–92 cm.
    let bandai = bvh::load(&dir.join("bandai_dataset-1_walk_normal_001.bvh"))
        .unwrap_or_else(|e| panic!("{e}"));
    let hips = bandai
        .skeleton
        .find("Hips")
        .unwrap_or_else(|| panic!("no Hips"));
    for f in 0..bandai.clip.frame_count() {
        let pose = bandai.clip.frame(f);
        assert_eq!(pose.translations[0], glam::Vec3::ZERO);
        assert!(
            (85.0..95.0).contains(&pose.translations[hips].y),
            "frame {f}"
        );
    }
}
