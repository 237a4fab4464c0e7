//! The GPU path (a compute shader) against the f64 reference, read back from the software
//! renderer (GL on llvmpipe): every vertex within 1e-4 of the body height.

use glam::{DVec3, Vec3A};
use kaiten::anim::skin::body::{Body, pose_transforms};
use kaiten::anim::skin::rig::{twist_pose, twist_rig};
use kaiten::anim::skin::simd::PackedSkin;
use kaiten::anim::skin::{Influences, JointXform, Method, SkinPose};
use kaiten::mocap::clip::Wrap;
use kaiten::render::Gpu;
use kaiten::render::skin::{GpuSkin, GpuSkinError};

const TOLERANCE_PER_HEIGHT: f64 = 1e-4;

fn gpu() -> Gpu {
    Gpu::headless_on(wgpu::Backends::GL).expect("a GPU adapter (llvmpipe will do)")
}

/// The largest distance between the GPU's and the reference's vertex, over `height`.
fn largest_error(
    gpu: &Gpu,
    method: Method,
    joints: &[JointXform],
    rest: &[DVec3],
    influences: &[Influences],
    height: f64,
) -> f64 {
    let pose = SkinPose::new(joints).unwrap();
    let want = pose.skin(method, rest, influences).unwrap();
    let packed = PackedSkin::new(influences, joints.len()).unwrap();
    let rest32: Vec<Vec3A> = rest.iter().map(|p| p.as_vec3a()).collect();
    let skin = GpuSkin::new(gpu, &rest32, &packed).unwrap();
    skin.set_pose(gpu, &pose).unwrap();
    let got = skin.skin_and_read(gpu, method).unwrap();
    assert_eq!(got.len(), want.len());
    want.iter()
        .zip(&got)
        .map(|(w, g)| (*w - g.as_dvec3()).length())
        .fold(0.0, f64::max)
        / height
}

#[test]
fn the_gpu_path_matches_the_reference_on_the_twist_rig_and_the_dancer() {
    let gpu = gpu();
    let r = twist_rig(64);
    for (twist, bend) in [(120.0f64, 45.0f64), (180.0, 0.0), (181.0, 30.0)] {
        let joints = twist_pose(twist.to_radians(), bend.to_radians());
        for method in Method::ALL {
            let e = largest_error(&gpu, method, &joints, &r.rest, &r.influences, 4.0);
            eprintln!("twist rig {twist}°/{bend}°, {method:?}: {e:.2e} of the height");
            assert!(
                e < TOLERANCE_PER_HEIGHT,
                "{method:?} at {twist}°/{bend}°: {e}"
            );
        }
    }
    let dance = kaiten::mocap::procedural::dance();
    let body = Body::cached(&dance.skeleton);
    for t in [0.5f32, 2.0] {
        let pose = dance.clip.sample(t, Wrap::Loop);
        let joints = pose_transforms(&dance.skeleton, pose.view());
        for method in Method::ALL {
            let e = largest_error(
                &gpu,
                method,
                &joints,
                &body.rest,
                &body.influences,
                body.height,
            );
            eprintln!("dancer at {t} s, {method:?}: {e:.2e} of the height");
            assert!(e < TOLERANCE_PER_HEIGHT, "{method:?} at {t} s: {e}");
        }
    }
}

#[test]
fn the_gpu_path_refuses_what_it_cannot_skin() {
    let gpu = gpu();
    let r = twist_rig(64);
    let packed = PackedSkin::new(&r.influences, 2).unwrap();
    let rest32: Vec<Vec3A> = r.rest.iter().map(|p| p.as_vec3a()).collect();
    let skin = GpuSkin::new(&gpu, &rest32, &packed).unwrap();
    let one = SkinPose::new(&[JointXform::IDENTITY]).unwrap();
    assert!(matches!(
        skin.set_pose(&gpu, &one),
        Err(GpuSkinError::Joints { pose: 1, needed: 2 })
    ));
    assert!(matches!(
        GpuSkin::new(&gpu, &rest32[1..], &packed),
        Err(GpuSkinError::Length { .. })
    ));
}
