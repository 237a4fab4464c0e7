//! Jacobian IK cost on the built-in 31-joint skeleton, whole body free, three effectors (both
//! hands and the head), per parameterisation (criterion).
//!
//! * `iteration/{dls,sdls}/PARAM`: one [`State::iterate`] (J, e, the step, update, FK), from a
//!   dance frame with targets 2 units from each effector; the state is cloned outside the timing.
//! * `solve/PARAM`: one full [`Solver::solve`] (default settings: DLS with Buss's λ scaled,
//!   tolerance 0.1 mm of a 1.7 m person, at most 100 iterations), cycling over 64 seeded
//!   reachable targets (FK of a dance frame with every joint turned by up to 20°).
//!
//! * `many_targets/dls/expmap/N`: one DLS iteration with N position targets (the skeleton's points
//!   cycled, each 2 units off): J has 3N rows and 93 columns, so the step's linear system is the
//!   smaller of the two, 93 × 93, once 3N > 93 (docs/ik.md, "Many targets").
//!
//! Targets: an iteration ≤ 50 µs, a full solve ≤ 1 ms (release).

use criterion::{BatchSize, Criterion, criterion_group, criterion_main};
use glam::{DQuat, DVec3};
use kaiten::anim::fk::world_transforms;
use kaiten::anim::ik::{
    Chain, Effector, Method, Param, Settings, Solver, State, buss_lambda, default_lambda, pose_ref,
};
use kaiten::mocap::{Pose, Skeleton, procedural};
use rand::rngs::StdRng;
use rand::{RngExt, SeedableRng};
use std::hint::black_box;

const EFFECTORS: [&str; 3] = ["LeftHand", "RightHand", "Head"];

fn ik(c: &mut Criterion) {
    let motion = procedural::dance();
    let skel = &motion.skeleton;
    let start = motion.clip.frame(300).to_pose();
    let chain = Chain::whole_body(skel, &[]);
    let near: Vec<Effector> = EFFECTORS
        .iter()
        .map(|n| {
            let e = Effector::named(skel, n, DVec3::ZERO).expect("CMU names");
            let world = world_transforms(skel, pose_ref(&start));
            Effector {
                target: world[e.joint].translation.as_dvec3() + DVec3::new(1.2, -1.2, 1.0),
                ..e
            }
        })
        .collect();
    let mut rng = StdRng::seed_from_u64(5);
    let cases: Vec<Vec<Effector>> = (0..64)
        .map(|_| {
            let mut goal: Pose = start.clone();
            for q in &mut goal.rotations {
                let axis = DVec3::new(
                    rng.random_range(-1.0..1.0),
                    rng.random_range(-1.0..1.0),
                    rng.random_range(-1.0..1.0),
                )
                .normalize_or(DVec3::X);
                let turn = DQuat::from_axis_angle(axis, rng.random_range(0.0..0.35));
                *q = (q.as_dquat() * turn).normalize().as_quat();
            }
            let world = world_transforms(skel, pose_ref(&goal));
            near.iter()
                .map(|e| Effector {
                    target: world[e.joint].translation.as_dvec3(),
                    ..*e
                })
                .collect()
        })
        .collect();

    damping_table(skel, &start, &chain, &cases);
    let mut group = c.benchmark_group("ik");
    for param in Param::ALL {
        for (label, method) in [("dls", None), ("sdls", Some(Method::Sdls))] {
            let mut settings = Settings::for_skeleton(skel, param);
            if let Some(m) = method {
                settings.method = m;
            }
            let solver = Solver::new(skel, chain.clone(), settings).expect("valid");
            let state: State = solver.state(pose_ref(&start), &near).expect("valid");
            let mut ws = state.workspace();
            group.bench_function(format!("iteration/{label}/{param}"), |b| {
                b.iter_batched_ref(
                    || state.clone(),
                    |st| black_box(st.iterate(&mut ws)),
                    BatchSize::SmallInput,
                )
            });
        }
        let solver =
            Solver::new(skel, chain.clone(), Settings::for_skeleton(skel, param)).expect("valid");
        let mut k = 0;
        group.bench_function(format!("solve/{param}"), |b| {
            b.iter(|| {
                k = (k + 1) % cases.len();
                black_box(solver.solve(pose_ref(&start), &cases[k]).expect("valid"))
            })
        });
    }
    group.finish();
    many_targets(c, skel, &start, &chain);
}

/// One DLS iteration (expmap, whole body) with many position targets.
fn many_targets(c: &mut Criterion, skel: &Skeleton, start: &Pose, chain: &Chain) {
    let world = world_transforms(skel, pose_ref(start));
    let solver = Solver::new(
        skel,
        chain.clone(),
        Settings::for_skeleton(skel, Param::ExpMap),
    )
    .expect("valid");
    let mut group = c.benchmark_group("ik");
    group.sample_size(10);
    for count in [30, 200] {
        let effectors: Vec<Effector> = (0..count)
            .map(|i| {
                let j = i % skel.joint_count();
                Effector::at_joint(
                    j,
                    world[j].translation.as_dvec3() + DVec3::new(1.2, -1.2, 1.0),
                )
            })
            .collect();
        let state: State = solver.state(pose_ref(start), &effectors).expect("valid");
        let mut ws = state.workspace();
        group.bench_function(format!("many_targets/dls/expmap/{count}"), |b| {
            b.iter_batched_ref(
                || state.clone(),
                |st| black_box(st.iterate(&mut ws)),
                BatchSize::SmallInput,
            )
        });
    }
    group.finish();
}

/// Prints median and largest iteration counts over the 64 solve cases for DLS at several λ
/// (Buss's scaled value down to the default and below) and for SDLS, per parameterisation: the
/// figures behind the choice of [`default_lambda`].
fn damping_table(skel: &Skeleton, start: &Pose, chain: &Chain, cases: &[Vec<Effector>]) {
    let buss = buss_lambda(skel);
    let methods = [
        ("DLS, Buss scaled", Method::Dls { lambda: buss }),
        ("DLS, Buss / 2", Method::Dls { lambda: buss / 2.0 }),
        (
            "DLS, default (Buss / 5)",
            Method::Dls {
                lambda: default_lambda(skel),
            },
        ),
        (
            "DLS, Buss / 12.5",
            Method::Dls {
                lambda: buss / 12.5,
            },
        ),
        ("SDLS", Method::Sdls),
    ];
    eprintln!(
        "iterations to 0.1 mm (median / largest of {}), budget 100:",
        cases.len()
    );
    for (label, method) in methods {
        let mut row = format!("| {label} |");
        for param in Param::ALL {
            let mut settings = Settings::for_skeleton(skel, param);
            settings.method = method;
            let solver = Solver::new(skel, chain.clone(), settings).expect("valid");
            let mut its: Vec<usize> = cases
                .iter()
                .map(|c| solver.solve(pose_ref(start), c).expect("valid").iterations)
                .collect();
            its.sort_unstable();
            row += &format!(" {} / {} |", its[(its.len() - 1) / 2], its[its.len() - 1]);
        }
        eprintln!("{row}");
    }
}

criterion_group!(benches, ik);
criterion_main!(benches);
