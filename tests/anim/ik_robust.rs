//! 10,000 seeded random drags, in 500 sequences of 20 (each solve starts from the previous
//! solution, as in a live demo), over every parameterisation, DLS with tiny to huge λ and SDLS,
//! whole-body and root chains with pinned joints, 1 to 4 effectors (zero-length bones included:
//! `LHipJoint` sits on the hips, `LThumb` on the hand) with and without orientation goals, and
//! targets that are near, unreachable (up to 1e11 units away), coincident for all effectors,
//! on a joint pivot, or exactly where the effector already is; start poses from the clip, the
//! rest pose, and a pose with every joint at Euler gimbal lock. Nothing may come back NaN or
//! infinite.

use crate::common::ik::{pose_is_finite, rng, rotation, unit};
use glam::{DQuat, DVec3, EulerRot, Quat};
use kaiten::anim::ik::{
    Chain, Effector, Method, OrientationGoal, Param, Settings, Solution, Solver, buss_lambda,
    pose_ref, rest_pose,
};
use kaiten::mocap::procedural;
use rand::RngExt;

const SEQUENCES: usize = 500;
const DRAGS: usize = 20;

const NAMES: [&str; 9] = [
    "LeftHand",
    "RightHand",
    "LeftFoot",
    "RightToeBase_end",
    "Head_end",
    "LHipJoint",
    "LThumb",
    "LeftShoulder",
    "Hips",
];

fn all_finite(sol: &Solution) -> bool {
    pose_is_finite(&sol.pose)
        && sol.residuals.iter().all(|r| r.is_finite())
        && sol
            .orientation_residuals_rad
            .iter()
            .flatten()
            .all(|r| r.is_finite())
        && sol.history.iter().all(|r| r.is_finite())
        && sol.joint_params.iter().flatten().all(|p| p.is_finite())
        && sol.elapsed_secs.is_finite()
}

#[test]
fn ten_thousand_random_drags_never_produce_nan() {
    let motion = procedural::dance();
    let skel = &motion.skeleton;
    let n = skel.joint_count();
    let rest = rest_pose(skel);
    let mut locked = rest.clone();
    for (j, q) in locked.rotations.iter_mut().enumerate() {
        let y = if j % 2 == 0 { 1.0 } else { -1.0 } * std::f32::consts::FRAC_PI_2;
        *q = Quat::from_euler(EulerRot::ZYX, 0.1 * j as f32, y, -0.2);
    }
    let mut rng = rng(2026);
    let mut solves = 0;
    for seq in 0..SEQUENCES {
        let param = Param::ALL[seq % 4];
        let mut settings = Settings::for_skeleton(skel, param);
        settings.max_iterations = 10;
        settings.method = match rng.random_range(0..4) {
            0 => Method::Sdls,
            1 => Method::Dls { lambda: 1e-9 },
            2 => Method::Dls { lambda: 1e6 },
            _ => Method::Dls {
                lambda: buss_lambda(skel),
            },
        };
        let effectors: Vec<Effector> = (0..rng.random_range(1..=4))
            .map(|_| {
                let name = NAMES[rng.random_range(0..NAMES.len())];
                let mut e = Effector::named(skel, name, DVec3::ZERO).expect(name);
                e.weight = [0.0, 0.5, 1.0, 3.0][rng.random_range(0..4)];
                if rng.random_bool(0.3) {
                    e.orientation = Some(OrientationGoal {
                        target: rotation(&mut rng, std::f64::consts::PI),
                        weight: [0.0, 1.0, 10.0][rng.random_range(0..3)],
                    });
                }
                e
            })
            .collect();
        let pinned: Vec<usize> = (0..rng.random_range(0..4))
            .map(|_| rng.random_range(0..n))
            .collect();
        let chain = if rng.random_bool(0.5) {
            Chain::whole_body(skel, &pinned)
        } else {
            let tips: Vec<usize> = effectors.iter().map(|e| e.joint).collect();
            Chain::from_root(skel, 0, &tips)
                .expect("the hips are above everything")
                .pinned(&pinned)
        };
        let mut solver = Solver::new(skel, chain, settings).expect("valid settings");
        if rng.random_bool(0.2) {
            for j in 0..n {
                solver.set_limit(j, Some(rng.random_range(0.0..2.0)));
            }
        }
        let mut pose = match rng.random_range(0..3) {
            0 => rest.clone(),
            1 => locked.clone(),
            _ => motion
                .clip
                .frame(rng.random_range(0..motion.clip.frame_count()))
                .to_pose(),
        };
        let mut targets: Vec<DVec3> = vec![DVec3::new(0.0, 15.0, 0.0); effectors.len()];
        for _ in 0..DRAGS {
            let world = kaiten::anim::fk::world_positions(skel, pose_ref(&pose));
            let kind = rng.random_range(0..6);
            let shared = unit(&mut rng) * rng.random_range(0.0..30.0);
            for (t, e) in targets.iter_mut().zip(&effectors) {
                *t = match kind {
                    // A small drag.
                    0 | 1 => *t + unit(&mut rng) * rng.random_range(0.0..3.0),
                    // Unreachable: up to 1e11 units away.
                    2 => unit(&mut rng) * 10f64.powf(rng.random_range(1.0..11.0)),
                    // All effectors on one point.
                    3 => shared,
                    // On a joint's pivot (the hips, or the effector's own joint).
                    4 => world[if rng.random_bool(0.5) { 0 } else { e.joint }].as_dvec3(),
                    // Exactly where it is: zero error.
                    _ => world[e.joint].as_dvec3(),
                };
            }
            let drag: Vec<Effector> = effectors
                .iter()
                .zip(&targets)
                .map(|(e, &target)| Effector { target, ..*e })
                .collect();
            let sol = solver.solve(pose_ref(&pose), &drag).expect("valid input");
            solves += 1;
            assert!(
                all_finite(&sol),
                "sequence {seq} ({param}, {:?}): non-finite output",
                solver.settings().method
            );
            assert!(sol.iterations <= 10);
            pose = sol.pose;
        }
        // The pose stays a proper pose: unit rotations, the same bone offsets.
        let q: Vec<DQuat> = pose.rotations.iter().map(|q| q.as_dquat()).collect();
        assert!(q.iter().all(|q| (q.length() - 1.0).abs() < 1e-5));
    }
    assert_eq!(solves, SEQUENCES * DRAGS);
}
