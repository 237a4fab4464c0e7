//! The GPU path (compute passes that write the vertex buffers the mesh renderer draws) against
//! the f64 reference, read back from the software renderer (GL on llvmpipe): every vertex
//! within 1e-4 of the body height, every normal that of the reference's skinned triangles; on
//! the twist rig, the dancer, what the skinning demo's cells draw, and a crowd of poses that
//! fills more than one buffer. And what the path refuses.

use glam::{DVec3, Vec3};
use kaiten::anim::skin::body::{Body, pose_transforms};
use kaiten::anim::skin::rig::{twist_pose, twist_rig, twist_rig_with};
use kaiten::anim::skin::{Influences, JointXform, Method, SkinError, SkinPose, bind};
use kaiten::demos::skinning::{Skinning, bunny_pose};
use kaiten::demos::{Demo, Shared};
use kaiten::mesh::MeshData;
use kaiten::mocap::clip::Wrap;
use kaiten::render::skin::{SkinPass, SkinnedVertex};
use kaiten::render::skinned::{GpuSkinError, SkinnedMesh, SkinnedPose};
use kaiten::render::{DrawData, Gpu};
use std::sync::Arc;

const TOLERANCE_PER_HEIGHT: f64 = 1e-4;
/// How far a GPU normal may be from the reference's (the distance between unit vectors: 5e-3 is
/// 0.3°, under what shading shows), where the reference's triangles round the vertex have an
/// area above [`LEAST_NORMAL_AREA`] of the height squared: f32 positions move a normal by about
/// their rounding over the triangles' size, which is small where a bend folds them.
const NORMAL_TOLERANCE: f64 = 5e-3;
const LEAST_NORMAL_AREA: f64 = 1e-6;

fn gpu() -> Gpu {
    Gpu::headless_on(wgpu::Backends::GL).expect("a GPU adapter (llvmpipe will do)")
}

/// A mesh with its influences and triangles, and the reference's skinning of it.
struct Mesh {
    rest: Vec<DVec3>,
    influences: Vec<Influences>,
    triangles: Vec<[u32; 3]>,
    height: f64,
}

impl Mesh {
    fn bind(&self, joints: usize) -> Arc<SkinnedMesh> {
        Arc::new(SkinnedMesh::new(&self.rest, &self.influences, joints, &self.triangles).unwrap())
    }

    /// The largest distance of a GPU vertex from the reference's, and of a GPU normal from the
    /// reference's normal (of its skinned triangles, area-weighted), over the height.
    fn errors(&self, got: &[SkinnedVertex], joints: &[JointXform], method: Method) -> (f64, f64) {
        let want = SkinPose::new(joints)
            .unwrap()
            .skin(method, &self.rest, &self.influences)
            .unwrap();
        assert_eq!(got.len(), want.len());
        let mut sums = vec![DVec3::ZERO; want.len()];
        for t in &self.triangles {
            let [a, b, c] = t.map(|i| want[i as usize]);
            let n = (b - a).cross(c - a);
            for &i in t {
                sums[i as usize] += n;
            }
        }
        let position = want
            .iter()
            .zip(got)
            .map(|(w, g)| (*w - g.position.as_dvec3()).length())
            .fold(0.0, f64::max);
        let least = LEAST_NORMAL_AREA * self.height * self.height;
        let normal = sums
            .iter()
            .zip(got)
            .filter(|(s, _)| s.length() > least)
            .map(|(s, g)| (s.normalize() - g.normal.as_dvec3()).length())
            .fold(0.0, f64::max);
        (position / self.height, normal)
    }
}

/// Skins `poses` as the mesh renderer does (one prepare, one record) and reads each back.
fn skin_all(gpu: &Gpu, poses: &[&SkinnedPose]) -> SkinPass {
    let mut pass = SkinPass::new(gpu).unwrap();
    pass.prepare(gpu, poses);
    let mut encoder = gpu.device.create_command_encoder(&Default::default());
    pass.record(&mut encoder);
    gpu.queue.submit([encoder.finish()]);
    assert_eq!(pass.len(), poses.len());
    pass
}

fn check(gpu: &Gpu, name: &str, mesh: &Mesh, joints: &[JointXform]) {
    let bound = mesh.bind(joints.len());
    let pose = SkinPose::new(joints).unwrap();
    let poses: Vec<SkinnedPose> = Method::ALL
        .iter()
        .map(|&m| SkinnedPose::new(bound.clone(), &pose, m).unwrap())
        .collect();
    let pass = skin_all(gpu, &poses.iter().collect::<Vec<_>>());
    for (k, method) in Method::ALL.into_iter().enumerate() {
        let got = pass.read_back(gpu, k).unwrap();
        let (position, normal) = mesh.errors(&got, joints, method);
        eprintln!("{name}, {method:?}: {position:.2e} of the height, normals {normal:.2e}");
        assert!(
            position < TOLERANCE_PER_HEIGHT,
            "{name}, {method:?}: {position}"
        );
        assert!(
            normal < NORMAL_TOLERANCE,
            "{name}, {method:?}: normals {normal}"
        );
    }
}

fn rig_mesh(segments: usize, rings_per_unit: usize) -> Mesh {
    let r = twist_rig_with(segments, rings_per_unit);
    Mesh {
        rest: r.rest,
        influences: r.influences,
        triangles: r.triangles,
        height: 4.0,
    }
}

fn body_mesh(body: &Body) -> Mesh {
    Mesh {
        rest: body.rest.clone(),
        influences: body.influences.clone(),
        triangles: body.triangles.clone(),
        height: body.height,
    }
}

#[test]
fn the_gpu_path_matches_the_reference_on_the_twist_rig_and_the_dancer() {
    let gpu = gpu();
    let rig = rig_mesh(64, 100);
    assert_eq!(rig.rest.len(), twist_rig(64).rest.len());
    for (twist, bend) in [(120.0f64, 45.0f64), (180.0, 0.0), (181.0, 30.0)] {
        let joints = twist_pose(twist.to_radians(), bend.to_radians());
        check(&gpu, &format!("twist rig {twist}°/{bend}°"), &rig, &joints);
    }
    let dance = kaiten::mocap::procedural::dance();
    let body = body_mesh(&Body::cached(&dance.skeleton));
    for t in [0.5f32, 2.0] {
        let pose = dance.clip.sample(t, Wrap::Loop);
        let joints = pose_transforms(&dance.skeleton, pose.view());
        check(&gpu, &format!("dancer at {t} s"), &body, &joints);
    }
}

/// What the skinning demo's cells draw, skinned on the GPU as the renderer skins them (every
/// draw of the frame in one pass), is the reference's skinning of the bunny and the drawn
/// cylinder in the demo's pose, by each cell's method.
#[test]
fn the_demos_cells_are_skinned_on_the_gpu_as_the_reference_skins_them() {
    let gpu = gpu();
    let mut demo = Skinning::new();
    assert!(demo.set_control("twist", 150.0) && demo.set_control("bend", 30.0));
    demo.update(0.0);
    let mut draw = DrawData::default();
    demo.scene(&mut draw, &Shared::default());
    assert_eq!(draw.skinned.len(), 8, "a bunny and a cylinder per method");
    let bunny = MeshData::bunny();
    let bunny_rest: Vec<DVec3> = bunny
        .positions
        .iter()
        .map(|p| Vec3::from(*p).as_dvec3())
        .collect();
    let bunny = Mesh {
        influences: bind::bone_weights(&bunny_rest, &bind::bunny_bones(), bind::BUNNY_SIGMA),
        rest: bunny_rest,
        triangles: bunny
            .indices
            .chunks_exact(3)
            .map(|t| [t[0], t[1], t[2]])
            .collect(),
        height: 2.0,
    };
    let limb = rig_mesh(48, 20);
    let (twist, bend) = (150f64.to_radians(), 30f64.to_radians());
    let poses: Vec<&SkinnedPose> = draw.skinned.iter().map(|d| &*d.pose).collect();
    let pass = skin_all(&gpu, &poses);
    for (k, method) in Method::ALL.into_iter().enumerate() {
        for (i, (name, mesh, joints)) in [
            ("bunny", &bunny, bunny_pose(twist, bend)),
            ("cylinder", &limb, twist_pose(twist, bend).to_vec()),
        ]
        .into_iter()
        .enumerate()
        {
            let at = 2 * k + i;
            assert_eq!(draw.skinned[at].pose.method(), method, "draw {at}");
            let got = pass.read_back(&gpu, at).unwrap();
            let (position, normal) = mesh.errors(&got, &joints, method);
            eprintln!("cell {method:?}, {name}: {position:.2e}, normals {normal:.2e}");
            assert!(
                position < TOLERANCE_PER_HEIGHT,
                "{method:?} {name}: {position}"
            );
            assert!(
                normal < NORMAL_TOLERANCE,
                "{method:?} {name}: normals {normal}"
            );
        }
    }
}

/// The crowd's size: 1,000 dancers need more than one output buffer under the binding limit
/// of wgpu's downlevel defaults (128 MiB: about 650 bodies of 8,598 vertices); dancers in
/// every buffer, each at its own time, are the reference's.
#[test]
fn a_crowd_of_poses_over_several_buffers_is_skinned_as_the_reference() {
    let gpu = gpu();
    let dance = kaiten::mocap::procedural::dance();
    let body = Body::cached(&dance.skeleton);
    let mesh = body_mesh(&body);
    let bound = mesh.bind(dance.skeleton.joint_count());
    let n = kaiten::demos::skinning::CROWD_SIZE;
    let limit = wgpu::Limits::downlevel_defaults().max_storage_buffer_binding_size as usize;
    assert!(n * body.rest.len() * kaiten::render::skinned::SKINNED_BYTES as usize > limit);
    let time = |i: usize| 0.037 * i as f32;
    let joints: Vec<Vec<JointXform>> = (0..n)
        .map(|i| {
            pose_transforms(
                &dance.skeleton,
                dance.clip.sample(time(i), Wrap::Loop).view(),
            )
        })
        .collect();
    let poses: Vec<SkinnedPose> = joints
        .iter()
        .map(|j| SkinnedPose::new(bound.clone(), &SkinPose::new(j).unwrap(), Method::Dqs).unwrap())
        .collect();
    let pass = skin_all(&gpu, &poses.iter().collect::<Vec<_>>());
    for i in [0, 1, n / 2, n - 1] {
        let got = pass.read_back(&gpu, i).unwrap();
        let (position, normal) = mesh.errors(&got, &joints[i], Method::Dqs);
        eprintln!("dancer {i}: {position:.2e}, normals {normal:.2e}");
        assert!(position < TOLERANCE_PER_HEIGHT, "dancer {i}: {position}");
        assert!(normal < NORMAL_TOLERANCE, "dancer {i}: normals {normal}");
    }
    assert!(matches!(
        pass.read_back(&gpu, n),
        Err(GpuSkinError::Readback)
    ));
}

#[test]
fn the_gpu_path_refuses_what_it_cannot_skin() {
    let r = twist_rig(8);
    let bind = |rest: &[DVec3], influences: &[Influences], joints, triangles: &[[u32; 3]]| {
        SkinnedMesh::new(rest, influences, joints, triangles).err()
    };
    assert!(matches!(
        bind(&r.rest[1..], &r.influences, 2, &r.triangles),
        Some(GpuSkinError::Length { .. })
    ));
    assert!(matches!(
        bind(&r.rest, &r.influences, 2, &[]),
        Some(GpuSkinError::Empty)
    ));
    let far = r.rest.len() as u32;
    assert!(matches!(
        bind(&r.rest, &r.influences, 2, &[[0, 1, far]]),
        Some(GpuSkinError::Triangle { triangle: 0, index, .. }) if index == far
    ));
    assert!(matches!(
        bind(&r.rest, &r.influences, 1, &r.triangles),
        Some(GpuSkinError::Skin(SkinError::JointOutOfRange {
            joint: 1,
            ..
        }))
    ));
    let mesh = Arc::new(SkinnedMesh::new(&r.rest, &r.influences, 2, &r.triangles).unwrap());
    let one = SkinPose::new(&[JointXform::IDENTITY]).unwrap();
    assert!(matches!(
        SkinnedPose::new(mesh, &one, Method::Lbs),
        Err(GpuSkinError::Joints { pose: 1, needed: 2 })
    ));
}
