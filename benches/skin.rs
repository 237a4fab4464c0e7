//! Skinning cost per vertex, criterion: each method on the twist rig (25,666 vertices, two
//! joints a vertex where it bends), as the f64 reference and the f32 path on glam's SIMD types,
//! and on 25,600 vertices with four joints each out of 32. Throughput is in vertices, so
//! criterion's elements/s is the rate; time per vertex is the time over 25,666 (or 25,600).
//! The GPU path (`render::skin`: the four methods in a compute pass, then the normals from the
//! skinned triangles, into the vertex buffer that is drawn) is timed per whole mesh as the
//! mesh renderer runs it: the pose's joints written, both passes recorded, submitted and
//! waited for, on whatever adapter `Gpu::headless` opens (`WGPU_BACKEND` picks one; llvmpipe on
//! a machine without a GPU); with no adapter it is left out.
//! Run: `cargo bench --bench skin`.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use glam::{DQuat, DVec3, Vec3A};
use kaiten::anim::skin::rig::{twist_pose, twist_rig};
use kaiten::anim::skin::simd::{PackedSkin, SkinPoseF32};
use kaiten::anim::skin::{Influences, JointXform, Method, SkinPose};
use kaiten::render::Gpu;
use kaiten::render::skin::SkinPass;
use kaiten::render::skinned::{SkinnedMesh, SkinnedPose};
use std::hint::black_box;
use std::time::Duration;

/// A rest mesh with its influences and a pose, by name.
struct Case {
    name: &'static str,
    rest: Vec<DVec3>,
    influences: Vec<Influences>,
    triangles: Vec<[u32; 3]>,
    joints: Vec<JointXform>,
}

fn four_joint_case() -> Case {
    let mut seed = 0x2545f4914f6cdd1du64;
    let mut next = move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    let joints = (0..32)
        .map(|_| JointXform {
            rotation: DQuat::from_axis_angle(
                DVec3::new(next() - 0.5, next() - 0.5, next() - 0.5).normalize(),
                next() * 3.0,
            ),
            rest_center: DVec3::new(next(), next(), next()),
            posed_center: DVec3::new(next(), next(), next()),
        })
        .collect();
    let n = 25_600;
    let rest = (0..n).map(|_| DVec3::new(next(), next(), next())).collect();
    let influences = (0..n)
        .map(|_| {
            let first = (next() * 28.0) as u32;
            let pairs: Vec<(u32, f64)> = (0..4).map(|k| (first + k, next() + 0.1)).collect();
            Influences::strongest(&pairs).unwrap()
        })
        .collect();
    // Triangles only for the GPU's normals pass: a strip over consecutive vertices.
    let triangles = (0..n as u32 - 2).map(|i| [i, i + 1, i + 2]).collect();
    Case {
        name: "four_joints",
        rest,
        influences,
        triangles,
        joints,
    }
}

fn skin_per_vertex(c: &mut Criterion) {
    let rig = twist_rig(64);
    let cases = [
        Case {
            name: "twist_rig",
            rest: rig.rest.clone(),
            influences: rig.influences.clone(),
            triangles: rig.triangles.clone(),
            joints: twist_pose(120f64.to_radians(), 45f64.to_radians()).to_vec(),
        },
        four_joint_case(),
    ];
    let gpu = Gpu::headless()
        .inspect_err(|e| eprintln!("no GPU timings: {e}"))
        .ok();
    for case in &cases {
        let pose = SkinPose::new(&case.joints).unwrap();
        let fast = SkinPoseF32::new(&pose);
        let packed = PackedSkin::new(&case.influences, case.joints.len()).unwrap();
        let rest32: Vec<Vec3A> = case.rest.iter().map(|p| p.as_vec3().into()).collect();
        let mut out64 = vec![DVec3::ZERO; case.rest.len()];
        let mut out32 = vec![Vec3A::ZERO; case.rest.len()];
        let mut g = c.benchmark_group(format!("skin/{}", case.name));
        g.throughput(Throughput::Elements(case.rest.len() as u64));
        g.measurement_time(Duration::from_secs(3));
        g.warm_up_time(Duration::from_secs(1));
        for method in Method::ALL {
            g.bench_function(format!("{}_f64", method.id()), |b| {
                b.iter(|| {
                    for ((o, p), inf) in out64.iter_mut().zip(&case.rest).zip(&case.influences) {
                        *o = pose.vertex(method, *p, inf);
                    }
                    black_box(&mut out64);
                })
            });
            g.bench_function(format!("{}_f32_simd", method.id()), |b| {
                b.iter(|| {
                    fast.skin(method, &packed, &rest32, black_box(&mut out32))
                        .unwrap()
                })
            });
        }
        if let Some(gpu) = &gpu {
            let mesh = SkinnedMesh::new(
                &case.rest,
                &case.influences,
                case.joints.len(),
                &case.triangles,
            )
            .map(std::sync::Arc::new)
            .unwrap();
            let mut pass = SkinPass::new(gpu).unwrap();
            for method in Method::ALL {
                let posed = SkinnedPose::new(mesh.clone(), &pose, method).unwrap();
                g.bench_function(format!("{}_gpu", method.id()), |b| {
                    b.iter(|| {
                        pass.prepare(gpu, &[&posed]);
                        let mut encoder = gpu.device.create_command_encoder(&Default::default());
                        pass.record(&mut encoder);
                        gpu.queue.submit([encoder.finish()]);
                        let _ = gpu.device.poll(wgpu::PollType::wait_indefinitely());
                    })
                });
            }
        }
        g.finish();
    }
}

/// One frame of the skinning demo's crowd (K) on the CPU: 1,000 dancers of 8,598 vertices,
/// each at its own time in the dance, posed (the clip sampled, the skinning transforms, the
/// joints for the GPU and the outline skinned), on every core; what the demo does per frame
/// before the GPU skins and draws them.
fn crowd_frame(c: &mut Criterion) {
    let mut crowd = kaiten::demos::skinning::Crowd::new().unwrap();
    let mut g = c.benchmark_group("skin/crowd");
    g.sample_size(10);
    g.measurement_time(Duration::from_secs(10));
    g.bench_function(format!("{}_dancers_dqs", crowd.dancers()), |b| {
        b.iter(|| {
            crowd.pose(1.0 / 60.0);
            black_box(crowd.dancers());
        })
    });
    g.finish();
}

criterion_group!(benches, skin_per_vertex, crowd_frame);
criterion_main!(benches);
