//! The three FK layouts agree on every file in the data dir, every SoA width this CPU runs
//! (SSE2, AVX2+FMA, AVX-512F) matches the scalar SoA path, and FK from the raw Euler channels
//! (rebuilt here in f64 with 3×3 matrices, independent of the reader's quaternions) agrees with
//! FK from the stored quaternions.

use crate::common::data::{ASF_AMC_FILES, BVH_FILES, mocap_dir};
use glam::{DMat3, DVec3, Vec3};
use kaiten::anim::fk::{Isa, Layout, Workload, world_positions};
use kaiten::mocap::{Channel, Motion, asf_amc, bvh};
use kaiten::rotation::euler::EulerConvention;

fn all_motions() -> Vec<(String, Motion)> {
    let Some(dir) = mocap_dir() else {
        return Vec::new();
    };
    let mut out: Vec<(String, Motion)> = BVH_FILES
        .iter()
        .map(|f| {
            let m = bvh::load(&dir.join(f.file)).unwrap_or_else(|e| panic!("{e}"));
            (f.file.to_string(), m)
        })
        .collect();
    for (asf, amc, _) in ASF_AMC_FILES {
        let m = asf_amc::load(&dir.join(asf), &dir.join(amc)).unwrap_or_else(|e| panic!("{e}"));
        out.push((amc.to_string(), m));
    }
    out
}

fn max_distance(a: &[Vec3], b: &[Vec3]) -> f32 {
    assert_eq!(a.len(), b.len());
    a.iter()
        .zip(b)
        .map(|(x, y)| x.distance(*y))
        .fold(0.0, f32::max)
}

#[test]
fn three_layouts_agree_on_every_file() {
    for (name, m) in all_motions() {
        let n = m.clip.frame_count();
        let w = Workload::new(&m.skeleton, &m.clip, 0, n);
        let [mat4, vq, soa] = w.positions();
        let tol = 1e-5 * m.skeleton.body_height();
        let d1 = max_distance(&mat4, &vq);
        let d2 = max_distance(&soa, &vq);
        assert!(
            d1 <= tol && d2 <= tol,
            "{name}: mat4 {d1}, soa {d2}, tol {tol}"
        );
        // The workload's Vec3+Quat path is the everyday `world_positions`.
        let points = m.skeleton.point_names().len();
        let last = world_positions(&m.skeleton, m.clip.frame(n - 1));
        assert_eq!(&vq[(n - 1) * points..], &last[..], "{name}");
    }
}

#[test]
fn every_simd_width_matches_the_scalar_path_on_every_file() {
    let motions = all_motions();
    let isas = Isa::available_all();
    eprintln!(
        "SoA paths on this CPU: {}",
        isas.iter().map(|i| i.name()).collect::<Vec<_>>().join(", ")
    );
    for (name, m) in &motions {
        let n = m.clip.frame_count();
        let tol = 1e-6 * m.skeleton.body_height();
        let [.., scalar] = Workload::with_isa(&m.skeleton, &m.clip, 0, n, Isa::Scalar).positions();
        for &isa in &isas[1..] {
            // Starting at frame 3 as well: blocks then hold other frames together, and the
            // last block's unused lanes are a different count.
            for first in [0, 3] {
                let work = Workload::with_isa(&m.skeleton, &m.clip, first, n - first, isa);
                assert_eq!(work.isa(), isa);
                let [.., soa] = work.positions();
                let points = scalar.len() / n;
                let d = max_distance(&soa, &scalar[first * points..]);
                eprintln!(
                    "{name}: {isa} from frame {first}: {:.3e} of body height",
                    d / m.skeleton.body_height()
                );
                assert!(
                    d <= tol,
                    "{name}: {isa} from frame {first} is {d} off the scalar path, tol {tol}"
                );
            }
        }
    }
}

#[test]
fn soa_runs_in_the_widest_instruction_set_the_cpu_has() {
    let best = Isa::best();
    assert!(best.available());
    assert!(
        Isa::available_all()
            .iter()
            .all(|i| i.lanes() <= best.lanes()),
        "{best} is not the widest of {:?}",
        Isa::available_all()
    );
    #[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
    {
        let want = if is_x86_feature_detected!("avx512f") && is_x86_feature_detected!("fma") {
            Isa::Avx512
        } else if is_x86_feature_detected!("avx2") && is_x86_feature_detected!("fma") {
            Isa::Avx2
        } else {
            Isa::Simd128
        };
        assert_eq!(best, want);
    }
    let dance = kaiten::mocap::procedural::dance();
    let work = Workload::new(&dance.skeleton, &dance.clip, 0, 20);
    assert_eq!(work.isa(), best);
    assert_eq!(
        Layout::Soa.bytes_per_joint(),
        best.bytes_per_joint(),
        "the SoA layout's bytes are the chosen path's"
    );
    for &isa in Isa::ALL {
        assert_eq!(Isa::from_id(isa.id()), Some(isa));
    }
}

#[test]
fn fk_from_raw_euler_channels_matches_stored_quaternions() {
    for (name, m) in all_motions() {
        if !name.ends_with(".bvh") {
            continue; // ASF/AMC channels need the bone axes; its own test covers it.
        }
        let skel = &m.skeleton;
        let tol = 1e-5 * skel.body_height();
        let starts = skel.channel_starts();
        for f in (0..m.clip.frame_count()).step_by(7) {
            let raw = m.clip.channels(f);
            let mut rot: Vec<DMat3> = Vec::new();
            let mut pos: Vec<DVec3> = Vec::new();
            for (j, joint) in skel.joints.iter().enumerate() {
                let vals = &raw[starts[j]..starts[j] + joint.channels.len()];
                let mut t = joint.offset.as_dvec3();
                let mut order = String::new();
                let mut deg = Vec::new();
                for (c, &v) in joint.channels.iter().zip(vals) {
                    match c {
                        Channel::Position(a) => t[a.index()] = v as f64,
                        Channel::Rotation(a) => {
                            order.push(a.letter());
                            deg.push(v as f64);
                        }
                    }
                }
                assert_eq!(order.len(), 3, "{name}: {}", joint.name);
                let conv: EulerConvention = order.parse().unwrap_or_else(|e| panic!("{e}"));
                let r_local = DMat3::from_quat(conv.to_quat(DVec3::new(
                    deg[0].to_radians(),
                    deg[1].to_radians(),
                    deg[2].to_radians(),
                )));
                let (r, p) = match joint.parent {
                    None => (r_local, t),
                    Some(q) => (rot[q] * r_local, pos[q] + rot[q] * t),
                };
                rot.push(r);
                pos.push(p);
            }
            let from_quats = world_positions(skel, m.clip.frame(f));
            for (j, p) in pos.iter().enumerate() {
                let d = (p.as_vec3() - from_quats[j]).length();
                assert!(
                    d <= tol,
                    "{name} frame {f} joint {}: {d}",
                    skel.joints[j].name
                );
            }
        }
    }
}
