//! `Skeleton::joint_convention`, the one rule for a joint's Euler convention: extracting each
//! joint's rotation in it gives back the file's own channel values (mod 360°) for the channels
//! present and 0 for the angles it adds, on real BVH (ZYX, ZXY and the mixed 3ds Max file) and
//! ASF/AMC data (extrinsic DOF order, bones with 1 and 2 DOFs), and on a small BVH whose joints
//! have 2, 1 and no rotation channels.

use crate::common::data::mocap_dir;
use glam::{DQuat, DVec3};
use kaiten::mocap::{Channel, Motion, asf_amc, bvh};
use kaiten::rotation::EulerConvention;
use kaiten::rotation::quat::angle_between;
use std::path::Path;

/// Largest difference (degrees) accepted between an extracted angle and the file's value: the
/// clip stores f32 quaternions, and CMU's middle angles reach about 88°, where the first and
/// third angles are ~30 times more sensitive.
const TOL_DEG: f64 = 2e-3;

/// `a − b` wrapped into [−180°, 180°].
fn wrapped_deg(a: f64, b: f64) -> f64 {
    let d = a - b;
    d - (d / 360.0).round() * 360.0
}

/// What one motion's check saw.
#[derive(Debug, Default)]
struct Seen {
    /// Joint-frames checked.
    checked: usize,
    /// Joint-frames whose file triple is the non-principal one (a middle angle beyond ±90°).
    second_solution: usize,
    /// Distinct rotation-channel counts met (0 to 3).
    channel_counts: [usize; 4],
}

/// For every joint and frame: `joint_convention(j).extract` of the joint's rotation (turned
/// into the DOF frame by `dof_rotation`) gives the file's channel values in the channels'
/// places and 0 in the others, and `to_quat` of the file's values rebuilds that rotation.
fn check_reads_back(
    motion: &Motion,
    label: &str,
    dof_rotation: impl Fn(usize, DQuat) -> DQuat,
) -> Seen {
    let skel = &motion.skeleton;
    let clip = &motion.clip;
    let starts = skel.channel_starts();
    let mut seen = Seen::default();
    for (j, joint) in skel.joints.iter().enumerate() {
        let conv: EulerConvention = skel.joint_convention(j);
        // (column in the frame's channels, angle slot in the convention) per rotation channel.
        let rot: Vec<(usize, usize)> = joint
            .channels
            .iter()
            .enumerate()
            .filter_map(|(c, ch)| match *ch {
                Channel::Rotation(a) => Some((c, a)),
                Channel::Position(_) => None,
            })
            .enumerate()
            .map(|(m, (c, a))| {
                let slot = if conv.is_proper() {
                    m
                } else {
                    conv.axes
                        .iter()
                        .position(|&b| b == a)
                        .expect("a channel's axis is one of the convention's")
                };
                (starts[j] + c, slot)
            })
            .collect();
        seen.channel_counts[rot.len()] += 1;
        for f in 0..clip.frame_count() {
            let values = clip.channels(f);
            let mut want = DVec3::ZERO;
            for &(c, slot) in &rot {
                want[slot] = values[c] as f64;
            }
            let q = dof_rotation(j, clip.frame(f).rotations[j].as_dquat());
            let rebuilt = conv.to_quat(want * (std::f64::consts::PI / 180.0));
            assert!(
                angle_between(rebuilt, q) < 1e-5,
                "{label} {} frame {f}: {conv} of the file's values {want} is not the rotation",
                joint.name
            );
            let got = conv.extract(q).angles;
            let err = |a: DVec3| -> f64 {
                (0..3)
                    .map(|i| wrapped_deg(a[i].to_degrees(), want[i]).abs())
                    .fold(0.0, f64::max)
            };
            let principal = err(got);
            if principal <= TOL_DEG {
                seen.checked += 1;
                continue;
            }
            // The file may hold the other triple of the same orientation; only possible with
            // three channels and a middle angle beyond ±90° (Tait–Bryan).
            let other = err(conv.second_solution(got));
            assert!(
                rot.len() == 3 && !conv.is_proper() && want[1].abs() > 90.0 && other <= TOL_DEG,
                "{label} {} ({conv}) frame {f}: extracted {:?}°, file {want}° (off by {principal}°)",
                joint.name,
                got.to_array().map(f64::to_degrees),
            );
            seen.checked += 1;
            seen.second_solution += 1;
        }
    }
    seen
}

fn load_bvh(file: &str) -> Option<Motion> {
    let dir = mocap_dir()?;
    Some(bvh::load(&dir.join(file)).unwrap_or_else(|e| panic!("{e}")))
}

#[test]
fn bvh_files_in_one_order_read_back_their_channels() {
    for (file, name, order, joints, frames) in [
        ("cmu_05_06_dance.bvh", "dance", "ZYX", 31, 885),
        (
            "bandai_dataset-1_walk_normal_001.bvh",
            "bandai",
            "ZXY",
            22,
            195,
        ),
    ] {
        let Some(m) = load_bvh(file) else {
            return;
        };
        for j in 0..m.skeleton.joint_count() {
            assert_eq!(m.skeleton.joint_convention(j).to_string(), order, "{file}");
        }
        let seen = check_reads_back(&m, name, |_, q| q);
        assert_eq!(seen.checked, joints * frames, "{file}");
        assert_eq!(seen.second_solution, 0, "{file}: {seen:?}");
    }
}

#[test]
fn mixed_3dsmax_file_reads_back_each_joints_own_order() {
    let Some(m) = load_bvh("cmu_131_01_walk_3dsmax.bvh") else {
        return;
    };
    // README: the root and 17 joints are ZYX, the 12 arm joints ZXY.
    let names: Vec<String> = m
        .skeleton
        .joint_conventions()
        .iter()
        .map(|c| c.to_string())
        .collect();
    assert_eq!(names.iter().filter(|n| *n == "ZYX").count(), 19);
    assert_eq!(names.iter().filter(|n| *n == "ZXY").count(), 12);
    let left = m.skeleton.find("LeftShoulder").expect("3ds Max naming");
    assert_eq!(names[left], "ZXY");
    let seen = check_reads_back(&m, "131_01", |_, q| q);
    assert_eq!(seen.checked, 31 * 994);
    assert_eq!(seen.second_solution, 0, "{seen:?}");
}

#[test]
fn asf_dof_order_reads_back_as_extrinsic_with_1_and_2_dof_bones() {
    let Some(dir) = mocap_dir() else {
        return;
    };
    for (asf_file, amc_file, frames) in [
        ("cmu_01.asf", "cmu_01_01.amc", 2751),
        ("cmu_11.asf", "cmu_11_01.amc", 597),
    ] {
        let asf_path = dir.join(asf_file);
        let bytes = std::fs::read(&asf_path).expect("readable");
        let asf = asf_amc::parse_asf(&bytes, &asf_path).unwrap_or_else(|e| panic!("{e}"));
        let m = asf_amc::load(&asf_path, &dir.join(amc_file)).unwrap_or_else(|e| panic!("{e}"));
        let skel = &m.skeleton;
        let conv = |name: &str| {
            skel.joint_convention(skel.find(name).expect(name))
                .to_string()
        };
        assert_eq!(conv("root"), "xyz"); // order ... RX RY RZ
        assert_eq!(conv("lfemur"), "xyz"); // dof rx ry rz
        assert_eq!(conv("ltibia"), "xyz"); // dof rx: x first, y and z read 0
        assert_eq!(conv("lwrist"), "yzx"); // dof ry
        assert_eq!(conv("lfoot"), "xyz"); // dof rx rz: y in the middle
        assert_eq!(conv("lclavicle"), "yxz"); // dof ry rz: x in the middle
        // The stored local rotation is C·M·C⁻¹; the AMC numbers are the angles of M.
        let seen = check_reads_back(&m, asf_file, |j, q| {
            let c = asf.axis[j].as_dquat();
            c.inverse() * q * c
        });
        assert_eq!(seen.checked, skel.joint_count() * frames);
        // Bones with 0 (lhipjoint), 1 (ltibia) and 2 (lfoot) DOFs, and 3 (lfemur).
        assert!(seen.channel_counts.iter().all(|&n| n > 0), "{seen:?}");
        // cmu_01_01's root turns around: its ry passes ±90°, so the file holds the other triple
        // there, which the check accepts only for a middle angle beyond ±90°.
        eprintln!("{asf_file}: {seen:?}");
    }
}

/// A BVH whose joints have two rotation channels (the second one past 90°, which a completion
/// that appended the missing axis would put in the middle), one, and none.
const FEW_CHANNELS: &str = "HIERARCHY
ROOT Hips
{
OFFSET 0 0 0
CHANNELS 5 Xposition Yposition Zposition Xrotation Zrotation
JOINT Chest
{
OFFSET 0 5 0
CHANNELS 1 Yrotation
JOINT Neck
{
OFFSET 0 2 0
CHANNELS 0
JOINT Head
{
OFFSET 0 1 0
CHANNELS 1 Zrotation
End Site
{
OFFSET 0 3 0
}
}
}
}
}
MOTION
Frames: 4
Frame Time: 0.0333333
0 10 0 0 0 0 0
1 10 0 30 120 -170 45
1 10 0 -100 -135 95 180
1 10 0 179 91 -60 -179
";

#[test]
fn joints_with_fewer_rotation_channels_read_back_their_channels_and_zeros() {
    let m =
        bvh::parse(FEW_CHANNELS.as_bytes(), Path::new("few.bvh")).unwrap_or_else(|e| panic!("{e}"));
    let seen = check_reads_back(&m, "few", |_, q| q);
    assert_eq!(seen.checked, 4 * 4);
    assert_eq!(seen.channel_counts, [1, 2, 1, 0]);
    let names: Vec<String> = m
        .skeleton
        .joint_conventions()
        .iter()
        .map(|c| c.to_string())
        .collect();
    assert_eq!(names, ["XYZ", "YZX", "ZYX", "ZXY"]);
}
