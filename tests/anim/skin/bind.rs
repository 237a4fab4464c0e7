//! Weights from bones on the bundled bunny, and the bunny posed on its procedural skeleton.

use glam::{DQuat, DVec3};
use kaiten::anim::skin::bind::{BUNNY_PARENTS, BUNNY_SIGMA, bone_weights, bunny_bones, chain_pose};
use kaiten::anim::skin::{Method, SkinPose};
use kaiten::mesh::MeshData;

fn bunny() -> (Vec<DVec3>, Vec<[u32; 3]>) {
    let m = MeshData::bunny().normalized();
    let p = m
        .positions
        .iter()
        .map(|p| glam::Vec3::from(*p).as_dvec3())
        .collect();
    let t = m
        .indices
        .chunks_exact(3)
        .map(|t| [t[0], t[1], t[2]])
        .collect();
    (p, t)
}

fn weight_of(inf: &kaiten::anim::skin::Influences, joint: u32) -> f64 {
    (0..4)
        .filter(|&k| inf.joints[k] == joint)
        .map(|k| inf.weights[k])
        .sum()
}

#[test]
fn bunny_weights_are_normalised_and_follow_the_nearest_bone() {
    let (p, _) = bunny();
    let bones = bunny_bones();
    let w = bone_weights(&p, &bones, BUNNY_SIGMA);
    for (v, inf) in p.iter().zip(&w) {
        let total: f64 = inf.weights.iter().sum();
        assert!((total - 1.0).abs() < 1e-12);
        let nearest = bones
            .iter()
            .map(|b| b.distance(*v))
            .fold(f64::INFINITY, f64::min);
        let strongest = (0..4)
            .max_by(|&a, &b| inf.weights[a].total_cmp(&inf.weights[b]))
            .unwrap();
        let d = bones[inf.joints[strongest] as usize].distance(*v);
        assert!(
            d - nearest < 1e-12,
            "{v}: strongest bone at {d}, nearest at {nearest}"
        );
    }
}

#[test]
fn bunny_weights_change_smoothly_along_every_edge() {
    let (p, t) = bunny();
    let w = bone_weights(&p, &bunny_bones(), BUNNY_SIGMA);
    // A weight changes by at most 1/(2σ) per unit of distance (the bound derived in
    // kaiten::anim::skin::bind), so across an edge by at most its length over 2σ.
    let mut worst: f64 = 0.0;
    for tri in &t {
        for (a, b) in [(tri[0], tri[1]), (tri[1], tri[2]), (tri[2], tri[0])] {
            let (a, b) = (a as usize, b as usize);
            let bound = p[a].distance(p[b]) / (2.0 * BUNNY_SIGMA);
            for j in 0..4 {
                let change = (weight_of(&w[a], j) - weight_of(&w[b], j)).abs();
                assert!(
                    change <= bound + 1e-12,
                    "edge {a}-{b}, joint {j}: {change} > {bound}"
                );
                worst = worst.max(change);
            }
        }
    }
    // And the weights do change between bones: every joint has the majority somewhere.
    assert!(worst > 0.1, "{worst}");
    for j in 0..4 {
        let most = w.iter().map(|inf| weight_of(inf, j)).fold(0.0, f64::max);
        assert!(most > 0.5, "joint {j} leads nowhere: at most {most}");
    }
}

#[test]
fn turning_the_head_moves_the_head_and_not_the_haunches() {
    let (p, _) = bunny();
    let bones = bunny_bones();
    let w = bone_weights(&p, &bones, BUNNY_SIGMA);
    let centres: Vec<DVec3> = bones.iter().map(|b| b.head).collect();
    let turn = DQuat::from_rotation_y(90f64.to_radians());
    let joints = chain_pose(
        &BUNNY_PARENTS,
        &centres,
        &[DQuat::IDENTITY, turn, DQuat::IDENTITY, DQuat::IDENTITY],
    );
    let pose = SkinPose::new(&joints).unwrap();
    for m in Method::ALL {
        let q = pose.skin(m, &p, &w).unwrap();
        let nose = (0..p.len())
            .min_by(|&a, &b| p[a].x.total_cmp(&p[b].x))
            .unwrap();
        assert!(
            q[nose].distance(p[nose]) > 0.3,
            "{m:?}: nose moved {}",
            q[nose].distance(p[nose])
        );
        let haunch_moved = p
            .iter()
            .zip(&q)
            .filter(|(r, _)| r.x > 0.5)
            .map(|(r, s)| r.distance(*s))
            .fold(0.0, f64::max);
        assert!(haunch_moved < 0.01, "{m:?}: haunches moved {haunch_moved}");
    }
}
