//! The same CMU take read from ASF/AMC and from its cgspeed BVH conversion gives the same joint
//! positions: BVH frame f + 1 (its frame 0 is an added T-pose) against AMC frame f, with unit
//! scale 1 (the BVH keeps the ASF's length units) and the same axes (both Y up), for every joint
//! and End Site under the name mapping below, within 1% of body height. The converter collapsed
//! three bones (see [`COLLAPSED_IN_BVH`]), so points above them are compared with the AMC's
//! rotations on the BVH's offsets; all other points are compared directly.

use crate::common::data::{ASF_AMC_FILES, mocap_dir};
use kaiten::anim::fk::world_positions;
use kaiten::mocap::{ChannelOrder, asf_amc, bvh};

/// ASF bone → MotionBuilder-style BVH joint (cgspeed's naming), End Sites included.
const ASF_TO_BVH: [(&str, &str); 38] = [
    ("root", "Hips"),
    ("lhipjoint", "LHipJoint"),
    ("lfemur", "LeftUpLeg"),
    ("ltibia", "LeftLeg"),
    ("lfoot", "LeftFoot"),
    ("ltoes", "LeftToeBase"),
    ("rhipjoint", "RHipJoint"),
    ("rfemur", "RightUpLeg"),
    ("rtibia", "RightLeg"),
    ("rfoot", "RightFoot"),
    ("rtoes", "RightToeBase"),
    ("lowerback", "LowerBack"),
    ("upperback", "Spine"),
    ("thorax", "Spine1"),
    ("lowerneck", "Neck"),
    ("upperneck", "Neck1"),
    ("head", "Head"),
    ("lclavicle", "LeftShoulder"),
    ("lhumerus", "LeftArm"),
    ("lradius", "LeftForeArm"),
    ("lwrist", "LeftHand"),
    ("lhand", "LeftFingerBase"),
    ("lfingers", "LFingers"),
    ("lthumb", "LThumb"),
    ("rclavicle", "RightShoulder"),
    ("rhumerus", "RightArm"),
    ("rradius", "RightForeArm"),
    ("rwrist", "RightHand"),
    ("rhand", "RightFingerBase"),
    ("rfingers", "RFingers"),
    ("rthumb", "RThumb"),
    ("ltoes_end", "LeftToeBase_end"),
    ("rtoes_end", "RightToeBase_end"),
    ("head_end", "Head_end"),
    ("lfingers_end", "LFingers_end"),
    ("lthumb_end", "LThumb_end"),
    ("rfingers_end", "RFingers_end"),
    ("rthumb_end", "RThumb_end"),
];

/// BVH joints whose OFFSET the cgspeed converter set to zero: it collapsed the `thorax` bone
/// (so `Neck` and both clavicles start where `thorax` starts) and both `wrist` bones (so the
/// finger bases and thumbs start where the wrists start). Everywhere else the BVH OFFSET is the
/// parent bone's `direction × length`, unscaled.
const COLLAPSED_IN_BVH: [&str; 7] = [
    "Neck",
    "LeftShoulder",
    "RightShoulder",
    "LeftFingerBase",
    "LThumb",
    "RightFingerBase",
    "RThumb",
];

struct Pair {
    amc: kaiten::mocap::Motion,
    bvh: kaiten::mocap::Motion,
    /// (ASF point index, BVH point index) for every name in [`ASF_TO_BVH`].
    points: Vec<(usize, usize)>,
}

fn load_pair() -> Option<Pair> {
    let dir = mocap_dir()?;
    let amc = asf_amc::load(&dir.join("cmu_01.asf"), &dir.join("cmu_01_01.amc"))
        .unwrap_or_else(|e| panic!("{e}"));
    let bvh = bvh::load(&dir.join("cmu_01_01_jumps.bvh")).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(amc.clip.frame_count() + 1, bvh.clip.frame_count());
    let amc_names = amc.skeleton.point_names();
    let bvh_names = bvh.skeleton.point_names();
    assert_eq!(amc_names.len(), ASF_TO_BVH.len());
    assert_eq!(bvh_names.len(), ASF_TO_BVH.len());
    let points = ASF_TO_BVH
        .iter()
        .map(|(a, b)| {
            let ia = amc_names
                .iter()
                .position(|n| n == a)
                .unwrap_or_else(|| panic!("{a}"));
            let ib = bvh_names
                .iter()
                .position(|n| n == b)
                .unwrap_or_else(|| panic!("{b}"));
            (ia, ib)
        })
        .collect();
    Some(Pair { amc, bvh, points })
}

#[test]
fn offsets_match_except_the_bones_the_converter_collapsed() {
    let Some(p) = load_pair() else { return };
    let (a, b) = (&p.amc.skeleton, &p.bvh.skeleton);
    let offset = |s: &kaiten::mocap::Skeleton, i: usize| {
        let j = s.joint_count();
        if i < j {
            s.joints[i].offset
        } else {
            s.end_sites[i - j].offset
        }
    };
    for &(ia, ib) in &p.points[1..] {
        let name = b.point_names()[ib];
        let (oa, ob) = (offset(a, ia), offset(b, ib));
        if COLLAPSED_IN_BVH.contains(&name) {
            assert_eq!(ob, glam::Vec3::ZERO, "{name}");
            assert!(oa.length() > 1.0, "{name}: {oa}");
        } else {
            assert!(oa.distance(ob) < 1e-4, "{name}: ASF {oa} vs BVH {ob}");
        }
    }
}

#[test]
fn asf_amc_matches_its_bvh_conversion() {
    let Some(p) = load_pair() else { return };
    let bvh_names = p.bvh.skeleton.point_names();
    let joints = p.bvh.skeleton.joint_count();
    let tol = 0.01 * p.bvh.skeleton.body_height();
    // Points whose chain from the root passes through no collapsed bone: legs, hips, spine.
    let collapsed: Vec<usize> = COLLAPSED_IN_BVH
        .iter()
        .filter_map(|n| p.bvh.skeleton.find(n))
        .collect();
    let above_collapse = |mut i: usize| {
        if i >= joints {
            i = p.bvh.skeleton.end_sites[i - joints].parent;
        }
        let mut at = Some(i);
        while let Some(j) = at {
            if collapsed.contains(&j) {
                return true;
            }
            at = p.bvh.skeleton.joints[j].parent;
        }
        false
    };
    let (mut worst_direct, mut worst_swapped) = (0.0f32, 0.0f32);
    let mut direct_points = 0;
    for f in 0..p.amc.clip.frame_count() {
        let (fa, fb) = (p.amc.clip.frame(f), p.bvh.clip.frame(f + 1));
        let pa = world_positions(&p.amc.skeleton, fa);
        let pb = world_positions(&p.bvh.skeleton, fb);
        // 1. The ASF skeleton as it is, where the two skeletons are the same.
        direct_points = 0;
        for &(ia, ib) in &p.points {
            if !above_collapse(ib) {
                direct_points += 1;
                let d = pa[ia].distance(pb[ib]);
                worst_direct = worst_direct.max(d);
                assert!(d <= tol, "frame {f}: {}: {d} > {tol}", bvh_names[ib]);
            }
        }
        // 2. Every point: the AMC's rotations (C·M·C⁻¹ per bone) on the BVH's bone offsets.
        let mut rotations = fb.rotations.to_vec();
        for &(ia, ib) in &p.points {
            if ib < joints {
                rotations[ib] = fa.rotations[ia];
            }
        }
        let mut translations = fb.translations.to_vec();
        translations[0] = fa.translations[0];
        let pose = kaiten::mocap::PoseRef {
            translations: &translations,
            rotations: &rotations,
        };
        let ps = world_positions(&p.bvh.skeleton, pose);
        for (i, (x, y)) in ps.iter().zip(&pb).enumerate() {
            let d = x.distance(*y);
            worst_swapped = worst_swapped.max(d);
            assert!(d <= tol, "frame {f}: {}: {d} > {tol}", bvh_names[i]);
        }
    }
    assert_eq!(direct_points, 16);
    eprintln!("worst: {worst_direct} direct, {worst_swapped} with BVH offsets (tolerance {tol})");
    // Far inside a 1% tolerance: the BVH's 4-decimal rounding is the only difference.
    let tight = 1e-4 * p.bvh.skeleton.body_height();
    assert!(
        worst_direct.max(worst_swapped) < tight,
        "{worst_direct} {worst_swapped} vs {tight}"
    );
}

#[test]
fn every_asf_amc_pair_loads_with_the_readme_counts() {
    let Some(dir) = mocap_dir() else { return };
    for (asf, amc, frames) in ASF_AMC_FILES {
        let m = asf_amc::load(&dir.join(asf), &dir.join(amc)).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(m.clip.frame_count(), frames, "{amc}");
        // Root + 30 bones; 28 bones with DOFs + the root's 6 = 62 DOF.
        assert_eq!(m.skeleton.joint_count(), 31, "{asf}");
        assert_eq!(m.skeleton.channel_count(), 62, "{asf}");
        assert_eq!(m.skeleton.end_sites.len(), 7, "{asf}");
        assert_eq!(m.skeleton.channel_order, ChannelOrder::AsfAxis);
        let with_dof = m
            .skeleton
            .joints
            .iter()
            .filter(|j| !j.channels.is_empty())
            .count();
        assert_eq!(with_dof, 29, "{asf}");
    }
}

#[test]
fn an_amc_alone_finds_its_skeleton_by_name_or_says_why_not() {
    let dir = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("find-asf");
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("a temp dir");
    let amc = dir.join("86_01.amc");
    std::fs::write(&amc, ":FULLY-SPECIFIED\n").expect("writes");
    let err = kaiten::mocap::find_asf(&amc).unwrap_err();
    assert!(
        matches!(err, kaiten::mocap::MocapError::Unsupported { .. }),
        "{err:?}"
    );
    assert!(err.to_string().contains("86_01.amc"), "{err}");
    for name in ["86.asf", "12.asf"] {
        std::fs::write(dir.join(name), "").expect("writes");
    }
    let found = kaiten::mocap::find_asf(&amc).expect("the prefixed one");
    assert_eq!(found.file_name().and_then(|n| n.to_str()), Some("86.asf"));
}
