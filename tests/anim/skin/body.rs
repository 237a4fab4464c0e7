//! The body built round a mocap skeleton: a closed surface (every edge shared by exactly two
//! triangles, in opposite directions), a positive volume, every vertex on the smooth union of
//! its capsules, weights that sum to 1 on its joints, one body per skeleton, and the clip's
//! frames skinned by every method to finite points near the posed bones.

use crate::common;
use glam::DVec3;
use kaiten::anim::skin::body::{
    BLEND_PER_HEIGHT, Body, CELL_PER_HEIGHT, RADIUS_PER_HEIGHT, pose_transforms,
};
use kaiten::anim::skin::rig;
use kaiten::anim::skin::{Method, SkinPose};
use kaiten::mocap::{self, Motion, procedural};
use std::collections::HashMap;
use std::sync::Arc;

/// Every undirected edge is used by exactly two triangles, once in each direction.
fn assert_closed(name: &str, body: &Body) {
    let mut edges: HashMap<(u32, u32), (u32, u32)> = HashMap::new();
    for t in &body.triangles {
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            assert_ne!(a, b, "{name}: a degenerate triangle {t:?}");
            let e = edges.entry((a.min(b), a.max(b))).or_default();
            if a < b {
                e.0 += 1;
            } else {
                e.1 += 1;
            }
        }
    }
    let open: Vec<_> = edges.iter().filter(|(_, c)| **c != (1, 1)).collect();
    assert!(
        open.is_empty(),
        "{name}: {} of {} edges not shared by two triangles, e.g. {:?}",
        open.len(),
        edges.len(),
        &open[..open.len().min(3)]
    );
}

fn check(name: &str, motion: &Motion) {
    let body = Body::new(&motion.skeleton);
    assert!(
        body.triangles.len() > 1000,
        "{name}: {}",
        body.triangles.len()
    );
    assert_closed(name, &body);
    // The divergence theorem on a checked-closed mesh (physics::mass).
    let volume = rig::volume(&body.rest, &body.triangles).expect("closed");
    assert!(volume > 0.0, "{name}: volume {volume}");

    // Each vertex lies where the smooth union crosses zero, within a cell: no nearer to its
    // nearest bone than the capsule radius (the smooth minimum is at most the minimum), no
    // farther than the radius and a quarter of the blend width (its most below the minimum).
    let (h, cell) = (body.height, CELL_PER_HEIGHT * body.height);
    let r = RADIUS_PER_HEIGHT * h;
    for p in &body.rest {
        let d = body
            .bones
            .iter()
            .map(|(_, b)| b.distance(*p))
            .fold(f64::INFINITY, f64::min);
        assert!(
            d < r + BLEND_PER_HEIGHT * h / 4.0 + cell && d > r - cell,
            "{name}: a vertex {d} from its bone, radius {r}"
        );
    }

    let joints = motion.skeleton.joint_count();
    for inf in &body.influences {
        let total: f64 = inf.weights.iter().sum();
        assert!(
            (total - 1.0).abs() < 1e-12,
            "{name}: weights sum to {total}"
        );
        for k in 0..4 {
            assert!(inf.weights[k] >= 0.0);
            if inf.weights[k] > 0.0 {
                assert!((inf.joints[k] as usize) < joints);
            }
        }
    }

    // A frame of the clip, skinned every way: every vertex stays within a capsule's reach of
    // a posed bone (rigid parts move with their bone; a blend stays between its bones), but
    // for Alexa's blend, which is only finite: it blends each joint's world transform by its
    // principal logarithm, and where a figure has turned about half a turn, neighbouring
    // joints' logarithms lie on either side of it (ω and nearly −ω) and their blend is far off.
    let frame = motion.clip.frame_count() / 2;
    let pose = motion.clip.frame(frame);
    let xforms = pose_transforms(&motion.skeleton, pose);
    let posed = kaiten::anim::fk::world_positions(&motion.skeleton, pose);
    let parents = motion.skeleton.point_parents();
    let segments: Vec<(DVec3, DVec3)> = parents
        .iter()
        .enumerate()
        .filter_map(|(i, p)| p.map(|p| (posed[p].as_dvec3(), posed[i].as_dvec3())))
        .collect();
    let skin = SkinPose::new(&xforms).expect("a usable pose");
    for m in Method::ALL {
        let moved = skin
            .skin(m, &body.rest, &body.influences)
            .expect("influences on the skeleton's joints");
        let worst = moved
            .iter()
            .map(|p| {
                segments
                    .iter()
                    .map(|(a, b)| {
                        kaiten::anim::skin::bind::Bone { head: *a, tail: *b }.distance(*p)
                    })
                    .fold(f64::INFINITY, f64::min)
            })
            .fold(0.0, f64::max);
        eprintln!(
            "{name} frame {frame}, {m:?}: farthest vertex {worst} from every bone (radius {r})"
        );
        if m == Method::Alexa {
            assert!(moved.iter().all(|p| p.is_finite()), "{name}: Alexa finite");
        } else {
            assert!(
                worst < 3.0 * r,
                "{name} frame {frame}, {m:?}: a vertex {worst} from every bone (radius {r})"
            );
        }
    }
}

#[test]
fn the_built_in_dancers_body_is_closed_weighted_and_follows_the_clip() {
    check("built-in dance", &procedural::dance());
}

#[test]
fn a_cmu_dancers_body_is_closed_weighted_and_follows_the_clip() {
    let Some(dir) = common::data::mocap_dir() else {
        return;
    };
    let motion = mocap::load(&dir.join("cmu_05_06_dance.bvh"), None).expect("the CMU dance");
    check("cmu_05_06_dance.bvh", &motion);
}

#[test]
fn one_body_per_skeleton() {
    let dance = procedural::dance();
    let a = Body::cached(&dance.skeleton);
    let b = Body::cached(&procedural::dance().skeleton);
    assert!(Arc::ptr_eq(&a, &b), "the same skeleton, the same body");
    let mut other = dance.skeleton.clone();
    let j = other
        .joints
        .iter()
        .position(|j| j.offset.length() > 0.0)
        .expect("a joint away from its parent");
    other.joints[j].offset *= 1.5;
    let c = Body::cached(&other);
    assert!(!Arc::ptr_eq(&a, &c), "another skeleton, another body");
}
