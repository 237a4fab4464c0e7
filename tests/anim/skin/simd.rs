//! The f32 SIMD path against the f64 reference.

use glam::{DQuat, DVec3, Vec3A};
use kaiten::anim::skin::rig::{twist_pose, twist_rig};
use kaiten::anim::skin::simd::{F32_TOLERANCE, PackedSkin, SkinPoseF32};
use kaiten::anim::skin::{Influences, JointXform, Method, SkinPose};

fn largest_error(
    method: Method,
    joints: &[JointXform],
    rest: &[DVec3],
    influences: &[Influences],
) -> f64 {
    let pose = SkinPose::new(joints).unwrap();
    let want = pose.skin(method, rest, influences).unwrap();
    let fast = SkinPoseF32::new(&pose);
    let packed = PackedSkin::new(influences, joints.len()).unwrap();
    let rest32: Vec<Vec3A> = rest.iter().map(|p| p.as_vec3().into()).collect();
    let mut got = vec![Vec3A::ZERO; rest.len()];
    fast.skin(method, &packed, &rest32, &mut got).unwrap();
    let extent = rest
        .iter()
        .map(|p| p.abs().max_element())
        .fold(0.0, f64::max);
    want.iter()
        .zip(&got)
        .map(|(w, g)| (w.as_vec3() - glam::Vec3::from(*g)).length() as f64)
        .fold(0.0, f64::max)
        / extent
}

#[test]
fn the_f32_path_matches_the_reference_on_the_twist_rig() {
    let r = twist_rig(64);
    for method in Method::ALL {
        for (twist, bend) in [
            (0.0f64, 0.0f64),
            (90.0, 0.0),
            (179.0, 0.0),
            (180.0, 45.0),
            (120.0, 90.0),
            (1e-4, 1e-4),
        ] {
            let joints = twist_pose(twist.to_radians(), bend.to_radians());
            let e = largest_error(method, &joints, &r.rest, &r.influences);
            assert!(
                e < F32_TOLERANCE as f64,
                "{method:?} twist {twist} bend {bend}: {e}"
            );
        }
    }
}

#[test]
fn the_f32_path_matches_the_reference_with_four_joints_per_vertex() {
    let mut seed = 0x9e3779b97f4a7c15u64;
    let mut next = move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    let joints: Vec<JointXform> = (0..8)
        .map(|_| JointXform {
            rotation: DQuat::from_axis_angle(
                DVec3::new(next(), next(), next()).normalize(),
                next() * 6.0,
            ),
            rest_center: DVec3::new(next(), next(), next()) * 3.0,
            posed_center: DVec3::new(next(), next(), next()) * 3.0,
        })
        .collect();
    let rest: Vec<DVec3> = (0..2000)
        .map(|_| DVec3::new(next(), next(), next()) * 4.0)
        .collect();
    let influences: Vec<Influences> = (0..2000)
        .map(|_| {
            let pairs: Vec<(u32, f64)> = (0..4)
                .map(|_| (((next() + 0.5) * 7.99) as u32, next() + 0.5))
                .collect();
            Influences::strongest(&pairs).unwrap()
        })
        .collect();
    for method in Method::ALL {
        let e = largest_error(method, &joints, &rest, &influences);
        assert!(e < F32_TOLERANCE as f64, "{method:?}: {e}");
    }
}

#[test]
fn the_f32_path_refuses_a_skin_packed_for_more_joints() {
    let pose = SkinPose::new(&[JointXform::IDENTITY]).unwrap();
    let packed = PackedSkin::new(&[Influences::one(2)], 3).unwrap();
    let mut out = [Vec3A::ZERO];
    assert!(
        SkinPoseF32::new(&pose)
            .skin(Method::Lbs, &packed, &[Vec3A::ZERO], &mut out)
            .is_err()
    );
    assert!(PackedSkin::new(&[Influences::one(2)], 2).is_err());
}
