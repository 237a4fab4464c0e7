//! What real BVH files do, in small: line endings, whitespace, number spellings, channel orders,
//! position channels on any joint; and read → write → read on every real file.

use crate::common::data::{ASF_AMC_FILES, BVH_FILES, SMALL_BVH, mocap_dir};
use glam::{DVec3, Quat, Vec3};
use kaiten::anim::fk::world_positions;
use kaiten::mocap::{
    Channel, ChannelOrder, Clip, Joint, Motion, Skeleton, asf_amc, bvh, procedural,
};
use kaiten::rotation::euler::Axis;
use kaiten::rotation::euler::EulerConvention;
use std::path::Path;

const PLAIN: &str = SMALL_BVH;

fn parse(text: &str) -> Motion {
    bvh::parse(text.as_bytes(), Path::new("quirk.bvh")).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn spellings_of_the_same_file_read_alike() {
    let plain = parse(PLAIN);
    let crlf = PLAIN.replace('\n', "\r\n");
    let mixed: String = PLAIN
        .lines()
        .enumerate()
        .map(|(i, l)| {
            if i < 10 {
                format!("{l}\r\n")
            } else {
                format!("{l}\n")
            }
        })
        .collect();
    let tabs_trailing = PLAIN
        .lines()
        .map(|l| format!("\t\t{}  \t", l.replace(' ', "\t")))
        .collect::<Vec<_>>()
        .join("\n");
    let tabs_after_colons = PLAIN
        .replace("Frames: 2", "Frames:\t2")
        .replace("Frame Time: ", "Frame Time:\t");
    let numbers = PLAIN
        .replace("0 10 0 0 0 0 0 0 0", "-0 1.0e1 0.0 -0.000 0e0 -0 .0 0. 0")
        .replace(
            "1 10 0 10 20 30 5 0.5 -5",
            "1e0 10 -0 1.0E+01 2e1 30.000 5 5.0e-1 -5",
        );
    let lower_case = PLAIN
        .replace("Zrotation", "zrotation")
        .replace("Xposition", "XPOSITION");
    for (name, text) in [
        ("crlf", crlf),
        ("mixed", mixed),
        ("tabs+trailing", tabs_trailing),
        ("tabs after colons", tabs_after_colons),
        ("number spellings", numbers),
        ("channel-name case", lower_case),
    ] {
        let m = parse(&text);
        assert_eq!(m.skeleton, plain.skeleton, "{name}");
        assert_eq!(m.clip.all_channels(), plain.clip.all_channels(), "{name}");
        assert_eq!(m.clip, plain.clip, "{name}");
    }
}

#[test]
fn rotation_channels_compose_intrinsically_in_channel_order() {
    let m = parse(PLAIN);
    // Chest: Zrotation Xrotation Yrotation = 5, 0.5, -5 degrees → intrinsic ZXY.
    let zxy: EulerConvention = "ZXY".parse().unwrap_or_else(|e| panic!("{e}"));
    let want = zxy.to_quat(DVec3::new(
        5f64.to_radians(),
        0.5f64.to_radians(),
        (-5f64).to_radians(),
    ));
    let got = m.clip.frame(1).rotations[1];
    assert!(
        got.as_dquat().dot(want).abs() > 1.0 - 1e-7,
        "{got} vs {want}"
    );
    // The same values in another channel order give another rotation.
    let other = parse(&PLAIN.replace(
        "CHANNELS 3 Zrotation Xrotation Yrotation",
        "CHANNELS 3 Yrotation Xrotation Zrotation",
    ));
    assert!(other.clip.frame(1).rotations[1].dot(got).abs() < 1.0 - 1e-6);
}

#[test]
fn position_channels_replace_the_offset_components_they_name() {
    let text = PLAIN
        .replace(
            "OFFSET 0 5 0\nCHANNELS 3 Zrotation Xrotation Yrotation",
            "OFFSET 7 5 9\nCHANNELS 5 Zposition Zrotation Xrotation Xposition Yrotation",
        )
        .replace("0 10 0 0 0 0 0 0 0", "0 10 0 0 0 0 -2 0 0 3 0")
        .replace("1 10 0 10 20 30 5 0.5 -5", "1 10 0 10 20 30 -2 0 0 3 0");
    let m = parse(&text);
    // Chest: z from the first channel (-2), x from the fourth (3), y stays the OFFSET's 5.
    assert_eq!(m.clip.frame(0).translations[1], Vec3::new(3.0, 5.0, -2.0));
    assert_eq!(m.clip.frame(0).rotations[1], Quat::IDENTITY);
    // Root positions replace the root OFFSET entirely.
    assert_eq!(m.clip.root_translation(1), Vec3::new(1.0, 10.0, 0.0));
    let p = world_positions(&m.skeleton, m.clip.frame(0));
    assert_eq!(p[1], Vec3::new(3.0, 15.0, -2.0));
    assert_eq!(p[2], Vec3::new(3.0, 18.0, -2.0)); // Chest_end
}

fn max_relative_difference(a: &Motion, b: &Motion) -> f32 {
    let h = a.skeleton.body_height();
    (0..a.clip.frame_count())
        .map(|f| {
            let pa = world_positions(&a.skeleton, a.clip.frame(f));
            let pb = world_positions(&b.skeleton, b.clip.frame(f));
            pa.iter()
                .zip(&pb)
                .map(|(x, y)| x.distance(*y))
                .fold(0.0, f32::max)
                / h
        })
        .fold(0.0, f32::max)
}

#[test]
fn read_write_read_reproduces_positions() {
    let mut motions: Vec<(String, Motion)> = vec![
        ("built-in dance".into(), procedural::dance()),
        ("built-in walk".into(), procedural::walk(1.4, 30.0)),
    ];
    if let Some(dir) = mocap_dir() {
        for f in &BVH_FILES {
            motions.push((
                f.file.into(),
                bvh::load(&dir.join(f.file)).unwrap_or_else(|e| panic!("{e}")),
            ));
        }
        let (asf, amc, _) = ASF_AMC_FILES[1];
        motions.push((
            amc.into(),
            asf_amc::load(&dir.join(asf), &dir.join(amc)).unwrap_or_else(|e| panic!("{e}")),
        ));
    }
    for (i, (name, m)) in motions.iter().enumerate() {
        // Two output orders per file, cycling through all six Tait–Bryan orders.
        for order in [["ZYX", "XYZ"], ["ZXY", "YXZ"], ["YZX", "XZY"]][i % 3] {
            let conv: EulerConvention = order.parse().unwrap_or_else(|e| panic!("{e}"));
            let text = bvh::write(m, conv).unwrap_or_else(|e| panic!("{e}"));
            let back = bvh::parse(text.as_bytes(), Path::new("written.bvh"))
                .unwrap_or_else(|e| panic!("{name} {order}: {e}"));
            assert_eq!(back.skeleton.joint_count(), m.skeleton.joint_count());
            assert_eq!(
                back.skeleton.point_names(),
                m.skeleton.point_names(),
                "{name}"
            );
            assert_eq!(back.clip.frame_count(), m.clip.frame_count());
            let d = max_relative_difference(m, &back);
            assert!(d <= 1e-6, "{name} in {order}: {d} of body height");
        }
    }
}

#[test]
fn writer_rejects_extrinsic_orders_and_non_depth_first_skeletons() {
    let zyx: EulerConvention = "zyx".parse().unwrap_or_else(|e| panic!("{e}"));
    assert!(matches!(
        bvh::write(&parse(PLAIN), zyx),
        Err(bvh::WriteError::ExtrinsicOrder(_))
    ));
    // Parents-first but breadth-first: root, A, B, then A's child after B.
    let rot = vec![
        Channel::Rotation(Axis::Z),
        Channel::Rotation(Axis::Y),
        Channel::Rotation(Axis::X),
    ];
    let joint = |name: &str, parent| Joint {
        name: name.into(),
        parent,
        offset: Vec3::Y,
        channels: rot.clone(),
    };
    let skeleton = Skeleton {
        joints: vec![
            joint("root", None),
            joint("A", Some(0)),
            joint("B", Some(0)),
            joint("A1", Some(1)),
        ],
        end_sites: Vec::new(),
        channel_order: ChannelOrder::Intrinsic,
    };
    let clip = Clip::from_channels(&skeleton, 0.1, &[0.0; 12]).unwrap_or_else(|e| panic!("{e}"));
    let m = Motion { skeleton, clip };
    let zyx_i: EulerConvention = "ZYX".parse().unwrap_or_else(|e| panic!("{e}"));
    let err = bvh::write(&m, zyx_i).err();
    assert!(
        matches!(err, Some(bvh::WriteError::NotDepthFirst(_))),
        "{err:?}"
    );
}
