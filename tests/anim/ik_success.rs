//! The IK success figure: success rate (residual < 1 mm of a 1.7 m person) and median iterations
//! per parameterisation, on 1,000 seeded random reachable targets for the left hand (spine to
//! hand chain), on the built-in CMU-like skeleton and on the real CMU file. Targets are FK of the
//! start pose with every chain joint turned by a random rotation of up to 45°; start poses are
//! frames of the clip. The expmap forms must reach 99 %; the Euler and axis-angle rates are
//! printed (run with `--nocapture`) and only checked to be measured on every target.

use crate::common;

use crate::common::ik::{effector_world, median, perturbed, rng};
use kaiten::anim::ik::{Chain, Effector, Param, Settings, Solver, millimetre, pose_ref};
use kaiten::mocap::{Motion, bvh, procedural};
use rand::RngExt;

const TARGETS: usize = 1000;

struct Stats {
    param: Param,
    successes: usize,
    median_iterations: usize,
}

/// One figure: `TARGETS` targets for the left hand with the chain `root`..LeftHand, every chain
/// joint turned by up to `max_deg` for the target. With `near_lock`, each start pose first has
/// its left shoulder put within 2° of Euler gimbal lock (middle angle ±88°…±90°).
fn run(
    motion: &Motion,
    label: &str,
    root: &str,
    max_deg: f64,
    near_lock: bool,
    seed: u64,
) -> Vec<Stats> {
    let skel = &motion.skeleton;
    let hand = skel.find("LeftHand").expect("CMU layout has LeftHand");
    let root_joint = skel.find(root).expect("CMU layout");
    let chain = Chain::from_root(skel, root_joint, &[hand]).expect("root is above LeftHand");
    let mm = millimetre(skel);
    // One set of (start frame, target) pairs, shared by all four parameterisations.
    let mut rng = rng(seed);
    let cases: Vec<_> = (0..TARGETS)
        .map(|_| {
            let frame = rng.random_range(0..motion.clip.frame_count());
            let mut start = motion.clip.frame(frame).to_pose();
            if near_lock {
                let arm = skel.find("LeftArm").expect("CMU layout has LeftArm");
                let conv = skel.joint_convention(arm);
                let mut e = conv.extract(start.rotations[arm].as_dquat()).angles;
                let sign = if rng.random_bool(0.5) { 1.0 } else { -1.0 };
                e.y = sign * (90.0 - rng.random_range(0.0..2.0f64)).to_radians();
                start.rotations[arm] = conv.to_quat(e).as_quat();
            }
            let goal = perturbed(&start, &chain, &mut rng, max_deg.to_radians());
            let target = effector_world(skel, &goal, &Effector::at_joint(hand, Default::default()));
            (start, Effector::at_joint(hand, target))
        })
        .collect();
    let stats: Vec<Stats> = Param::ALL
        .into_iter()
        .map(|param| {
            let solver = Solver::new(skel, chain.clone(), Settings::for_skeleton(skel, param))
                .expect("default settings are valid");
            let mut successes = 0;
            let mut iterations = Vec::with_capacity(TARGETS);
            for (start, effector) in &cases {
                let sol = solver
                    .solve(pose_ref(start), std::slice::from_ref(effector))
                    .expect("valid input");
                assert!(
                    sol.max_residual().is_finite(),
                    "{param}: non-finite residual"
                );
                if sol.max_residual() < mm {
                    successes += 1;
                }
                iterations.push(sol.iterations);
            }
            Stats {
                param,
                successes,
                median_iterations: median(iterations),
            }
        })
        .collect();
    let lock = if near_lock {
        ", shoulder within 2° of gimbal lock"
    } else {
        ""
    };
    println!(
        "{label}, chain {root}..LeftHand, joints turned up to {max_deg}°{lock}: {TARGETS} targets, 1 mm = {mm:.5} units"
    );
    println!("| parameterisation | success | median iterations |");
    for s in &stats {
        println!(
            "| {} | {:.1} % | {} |",
            s.param,
            100.0 * s.successes as f64 / TARGETS as f64,
            s.median_iterations
        );
    }
    stats
}

fn check(stats: &[Stats]) {
    for s in stats {
        if matches!(s.param, Param::ExpMap | Param::Incremental) {
            assert!(
                s.successes * 100 >= 99 * TARGETS,
                "{}: {} of {TARGETS} within 1 mm",
                s.param,
                s.successes
            );
        }
    }
}

#[test]
fn left_hand_on_the_builtin_skeleton() {
    let m = procedural::dance();
    check(&run(&m, "built-in dance", "LowerBack", 45.0, false, 7));
    check(&run(&m, "built-in dance", "LeftArm", 90.0, false, 8));
    check(&run(&m, "built-in dance", "LeftArm", 45.0, true, 9));
}

#[test]
fn left_hand_on_cmu_01_01_jumps() {
    let Some(dir) = common::data::mocap_dir() else {
        return;
    };
    let m = bvh::load(&dir.join("cmu_01_01_jumps.bvh")).expect("data file loads");
    check(&run(
        &m,
        "cmu_01_01_jumps.bvh",
        "LowerBack",
        45.0,
        false,
        11,
    ));
    check(&run(&m, "cmu_01_01_jumps.bvh", "LeftArm", 90.0, false, 12));
    check(&run(&m, "cmu_01_01_jumps.bvh", "LeftArm", 45.0, true, 13));
}
