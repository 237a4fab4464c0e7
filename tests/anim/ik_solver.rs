//! The IK solver's pieces: analytic Jacobians against central finite differences for every
//! parameterisation (generic poses, gimbal lock, the expmap Taylor branch and near π), the gimbal
//! trap, several effectors with orientation goals, SDLS, joint limits and input errors.

use crate::common;

use crate::common::ik::{effector_world, perturbed, rng};
use glam::{DQuat, DVec3};
use kaiten::anim::ik::{
    Chain, Effector, IkError, MAX_EFFECTORS, MAX_ITERATIONS, Method, OrientationGoal, Param,
    Settings, Solver, State, gimbal_trap, left_jacobian, millimetre, pose_ref, rest_pose,
};
use kaiten::mocap::{Pose, Skeleton, procedural};
use kaiten::rotation::RotVec;
use kaiten::rotation::quat::angle_between;

/// Central differences of effector positions (and orientation goals' rotations) through
/// [`State::step`], the solver's own update rule, in J's row layout.
fn finite_difference(state: &State, effectors: &[Effector], h: f64) -> Vec<Vec<f64>> {
    let n = state.params().len();
    (0..n)
        .map(|k| {
            let shifted = |sign: f64| {
                let mut s = state.clone();
                let mut d = vec![0.0; n];
                d[k] = sign * h;
                s.step(&d);
                s
            };
            let (plus, minus) = (shifted(1.0), shifted(-1.0));
            let mut col = Vec::new();
            for (l, e) in effectors.iter().enumerate() {
                let dp = (plus.effector_position(l) - minus.effector_position(l)) / (2.0 * h);
                col.extend((dp * e.weight).to_array());
                if let Some(goal) = e.orientation {
                    let dq = plus.effector_rotation(l) * minus.effector_rotation(l).inverse();
                    let w = RotVec::from_quat(dq).0 / (2.0 * h);
                    col.extend((w * e.weight * goal.weight).to_array());
                }
            }
            col
        })
        .collect()
}

/// Largest |analytic − numeric| over J, relative to J's largest entry.
fn jacobian_error(solver: &Solver, pose: &Pose, effectors: &[Effector]) -> f64 {
    let state = solver
        .state(pose_ref(pose), effectors)
        .expect("valid input");
    let jac = state.jacobian();
    let fd = finite_difference(&state, effectors, 1e-6);
    assert_eq!(jac.ncols(), fd.len());
    let scale = jac.amax();
    assert!(scale > 0.0, "J is all zero");
    let mut worst: f64 = 0.0;
    for (c, col) in fd.iter().enumerate() {
        assert_eq!(col.len(), jac.nrows());
        for (r, v) in col.iter().enumerate() {
            worst = worst.max((jac[(r, c)] - v).abs());
        }
    }
    worst / scale
}

/// Hands, a foot and the head (with an orientation goal, weight 2) on the built-in skeleton.
fn effectors(skel: &Skeleton) -> Vec<Effector> {
    let named = |n: &str| Effector::named(skel, n, DVec3::new(1.0, 20.0, 3.0)).expect(n);
    let mut head = named("Head_end");
    head.weight = 2.0;
    head.orientation = Some(OrientationGoal {
        target: DQuat::from_rotation_y(0.3),
        weight: 5.0,
    });
    vec![
        named("LeftHand"),
        named("RFingers_end"),
        named("LeftFoot"),
        head,
    ]
}

fn whole_body(skel: &Skeleton, param: Param) -> Solver {
    Solver::new(
        skel,
        Chain::whole_body(skel, &[]),
        Settings::for_skeleton(skel, param),
    )
    .expect("valid settings")
}

#[test]
fn jacobians_match_finite_differences_on_dance_frames() {
    let motion = procedural::dance();
    let skel = &motion.skeleton;
    let effs = effectors(skel);
    for param in Param::ALL {
        let solver = whole_body(skel, param);
        for frame in [0, 150, 300, 420] {
            let pose = motion.clip.frame(frame).to_pose();
            let err = jacobian_error(&solver, &pose, &effs);
            assert!(err < 1e-7, "{param} frame {frame}: relative error {err:e}");
        }
    }
}

#[test]
fn jacobians_match_at_gimbal_lock_small_angles_and_near_pi() {
    let skel = procedural::cmu_skeleton();
    let effs = effectors(&skel);
    let rest = rest_pose(&skel);
    let arm = skel.find("LeftArm").expect("LeftArm");
    let fore = skel.find("LeftForeArm").expect("LeftForeArm");
    let spine = skel.find("Spine").expect("Spine");
    let axis = DVec3::new(0.3, -0.5, 0.8).normalize();
    let mut special = rest.clone();
    // ZYX with Y = 90°: Euler gimbal lock; a 1e-5 rad turn: the Taylor branch of J_l; a turn of
    // π − 0.01: expmap near its reparameterisation point.
    special.rotations[arm] =
        DQuat::from_euler(glam::EulerRot::ZYX, 0.2, std::f64::consts::FRAC_PI_2, -0.4).as_quat();
    special.rotations[fore] = DQuat::from_axis_angle(axis, 1e-5).as_quat();
    special.rotations[spine] = DQuat::from_axis_angle(axis, std::f64::consts::PI - 0.01).as_quat();
    for param in Param::ALL {
        let solver = whole_body(&skel, param);
        for pose in [&rest, &special] {
            let err = jacobian_error(&solver, pose, &effs);
            assert!(err < 1e-7, "{param}: relative error {err:e}");
        }
    }
}

#[test]
fn left_jacobian_maps_rotation_vector_rates_to_angular_velocity() {
    // Independent of the solver: ω from the quaternion derivative, exp(v + h·dv)·exp(v)⁻¹.
    for v in [
        DVec3::new(0.3, -1.1, 0.7),
        DVec3::new(1e-5, 2e-5, 0.0),
        DVec3::ZERO,
    ] {
        let dv = DVec3::new(0.2, 0.5, -0.9);
        let h = 1e-6;
        let dq = RotVec(v + dv * h).to_quat() * RotVec(v - dv * h).to_quat().inverse();
        let omega = RotVec::from_quat(dq).0 / (2.0 * h);
        assert!((left_jacobian(v) * dv - omega).length() < 1e-8, "{v}");
    }
}

#[test]
fn gimbal_trap_stalls_euler_while_expmap_forms_converge() {
    for skel in [procedural::cmu_skeleton(), procedural::dance().skeleton] {
        let trap = gimbal_trap(&skel).expect("CMU names present");
        let chain = trap.chain.clone();
        assert_eq!(chain.active_joints(), vec![trap.joint]);
        let start_residual = {
            let s = Solver::new(
                &skel,
                chain.clone(),
                Settings::for_skeleton(&skel, Param::Euler),
            )
            .expect("valid");
            s.state(pose_ref(&trap.start), &[trap.effector])
                .expect("valid")
                .residual(0)
        };
        assert!(start_residual > 1.0, "the target is far from the hand");
        for param in Param::ALL {
            let settings = Settings::for_skeleton(&skel, param);
            let solver = Solver::new(&skel, chain.clone(), settings).expect("valid");
            let sol = solver
                .solve(pose_ref(&trap.start), &[trap.effector])
                .expect("valid");
            match param {
                Param::Euler => assert!(
                    sol.max_residual() > 0.5 * start_residual && !sol.converged,
                    "Euler escaped the trap: {} of {start_residual}",
                    sol.max_residual()
                ),
                Param::ExpMap | Param::Incremental => assert!(
                    sol.converged && sol.max_residual() < millimetre(&skel),
                    "{param} did not converge: {}",
                    sol.max_residual()
                ),
                // Reported, not required: at the trap's start the axis-angle axis is free.
                Param::AxisAngle => println!("axis-angle in the trap: {}", sol.max_residual()),
            }
        }
    }
}

#[test]
fn dragging_off_the_trap_makes_euler_angles_jump_and_expmap_move_smoothly() {
    let skel = procedural::cmu_skeleton();
    let trap = gimbal_trap(&skel).expect("CMU names present");
    let pivot =
        kaiten::anim::fk::world_positions(&skel, pose_ref(&trap.start))[trap.joint].as_dvec3();
    let arm = trap.effector.target - pivot;
    // Half a degree off the trap, about the axis that moves the hand sideways.
    let sideways = trap.lost_axis.cross(arm).normalize();
    let dragged = Effector {
        target: pivot + DQuat::from_axis_angle(sideways, 0.5f64.to_radians()) * arm,
        ..trap.effector
    };
    for param in [Param::Euler, Param::ExpMap, Param::Incremental] {
        let solver = Solver::new(
            &skel,
            trap.chain.clone(),
            Settings::for_skeleton(&skel, param),
        )
        .expect("valid");
        let params = |e: Effector| {
            let sol = solver.solve(pose_ref(&trap.start), &[e]).expect("valid");
            (sol.converged, sol.joint_params[trap.joint].clone())
        };
        let (_, at_trap) = params(trap.effector);
        let (converged, off_trap) = params(dragged);
        assert!(converged, "{param}: the dragged target is reachable");
        let jump_deg = at_trap
            .iter()
            .zip(&off_trap)
            .map(|(a, b)| (a - b).abs().to_degrees())
            .fold(0.0, f64::max);
        match param {
            Param::Euler => assert!(jump_deg > 30.0, "Euler moved only {jump_deg}°"),
            _ => assert!(jump_deg < 2.0, "{param} jumped {jump_deg}°"),
        }
    }
}

#[test]
fn several_effectors_with_orientation_goals_converge_with_dls_and_sdls() {
    let motion = procedural::dance();
    let skel = &motion.skeleton;
    let chain = Chain::whole_body(skel, &[0]);
    let start = motion.clip.frame(200).to_pose();
    let goal_pose = perturbed(&start, &chain, &mut rng(3), 0.4);
    let goal_world = kaiten::anim::fk::world_transforms(skel, pose_ref(&goal_pose));
    let mut effs: Vec<Effector> = ["LeftHand", "RightHand", "LeftFoot", "Head"]
        .iter()
        .map(|n| {
            let e = Effector::named(skel, n, DVec3::ZERO).expect(n);
            Effector {
                target: effector_world(skel, &goal_pose, &e),
                ..e
            }
        })
        .collect();
    effs[3].orientation = Some(OrientationGoal {
        target: goal_world[effs[3].joint].rotation.as_dquat(),
        weight: 3.0,
    });
    for param in Param::ALL {
        for method in [None, Some(Method::Sdls)] {
            let mut settings = Settings::for_skeleton(skel, param);
            settings.max_iterations = 400;
            if let Some(m) = method {
                settings.method = m;
            }
            let solver = Solver::new(skel, chain.clone(), settings).expect("valid");
            let sol = solver.solve(pose_ref(&start), &effs).expect("valid");
            assert!(
                sol.converged,
                "{param} {method:?}: residuals {:?} {:?} after {}",
                sol.residuals, sol.orientation_residuals_rad, sol.iterations
            );
            assert_eq!(sol.history.len(), sol.iterations + 1);
            // The reported parameters rebuild each joint's solved rotation.
            for j in chain.active_joints() {
                let p = &sol.joint_params[j];
                let q = match param {
                    Param::Euler => skel
                        .joint_convention(j)
                        .to_quat(DVec3::new(p[0], p[1], p[2])),
                    Param::ExpMap | Param::Incremental => {
                        RotVec(DVec3::new(p[0], p[1], p[2])).to_quat()
                    }
                    Param::AxisAngle => DQuat::from_axis_angle(DVec3::new(p[0], p[1], p[2]), p[3]),
                };
                let got = sol.pose.rotations[j].as_dquat();
                assert!(angle_between(q, got) < 1e-5, "{param} joint {j}: {p:?}");
            }
            assert!(sol.history[0] > sol.history[sol.iterations]);
            // The returned pose really puts the effectors there (f32 FK, f32 tolerance).
            for e in &effs {
                let got = effector_world(skel, &sol.pose, e);
                assert!(
                    (got - e.target).length() < settings.tolerance + 1e-4,
                    "{param} {}: {got} vs {}",
                    e.joint,
                    e.target
                );
            }
        }
    }
}

#[test]
fn joint_limits_hold_in_every_parameterisation() {
    let skel = procedural::cmu_skeleton();
    let rest = rest_pose(&skel);
    let arm = skel.find("LeftArm").expect("LeftArm");
    let hand = skel.find("LeftHand").expect("LeftHand");
    // A target straight above the shoulder needs ~90° at the shoulder; allow 30°.
    let target = DVec3::new(4.8, 33.0, -0.4);
    let limit = 30f64.to_radians();
    for param in Param::ALL {
        let chain = Chain::from_root(&skel, arm, &[hand]).expect("chain");
        let mut solver =
            Solver::new(&skel, chain, Settings::for_skeleton(&skel, param)).expect("valid");
        for j in [arm, arm + 1] {
            solver.set_limit(j, Some(limit));
        }
        let sol = solver
            .solve(pose_ref(&rest), &[Effector::at_joint(hand, target)])
            .expect("valid");
        assert!(
            !sol.converged,
            "{param}: the limit should keep the target out of reach"
        );
        for j in [arm, arm + 1] {
            let p = &sol.joint_params[j];
            let within = match param {
                Param::Euler => p.iter().all(|a| a.abs() <= limit + 1e-12),
                Param::ExpMap => DVec3::new(p[0], p[1], p[2]).length() <= limit + 1e-12,
                Param::Incremental => {
                    let angle = RotVec::from_quat(sol.pose.rotations[j].as_dquat()).angle();
                    angle <= limit + 1e-5
                }
                Param::AxisAngle => p[3].abs() <= limit + 1e-12,
            };
            assert!(within, "{param} joint {j}: {p:?}");
        }
    }
}

#[test]
fn bad_input_is_an_error_not_a_panic() {
    let skel = procedural::cmu_skeleton();
    let motion = procedural::walk(1.0, 0.0);
    let solver = whole_body(&skel, Param::ExpMap);
    let start = motion.clip.frame(0);
    let bad = |e: Effector| solver.solve(start, &[e]).err();
    assert_eq!(
        bad(Effector::at_joint(99, DVec3::ZERO)),
        Some(IkError::NoSuchJoint {
            effector: 0,
            joint: 99,
            joints: 31
        })
    );
    for t in [f64::NAN, f64::INFINITY, 1e13] {
        assert_eq!(
            bad(Effector::at_joint(20, DVec3::new(0.0, t, 0.0))),
            Some(IkError::BadEffector(0))
        );
    }
    let mut neg = Effector::at_joint(20, DVec3::ZERO);
    neg.weight = -1.0;
    assert_eq!(bad(neg), Some(IkError::BadEffector(0)));
    let mut settings = Settings::for_skeleton(&skel, Param::Euler);
    settings.method = Method::Dls { lambda: 0.0 };
    assert!(matches!(
        Solver::new(&skel, Chain::whole_body(&skel, &[]), settings),
        Err(IkError::BadSettings(_))
    ));
    let left_hand = skel.find("LeftHand").expect("LeftHand");
    let right_hand = skel.find("RightHand").expect("RightHand");
    assert_eq!(
        Chain::from_root(&skel, left_hand, &[right_hand]),
        Err(IkError::NotAnAncestor {
            root: left_hand,
            tip: right_hand
        })
    );
    let short = Pose::default();
    assert!(matches!(
        solver.solve(pose_ref(&short), &[]),
        Err(IkError::PoseShape { .. })
    ));
}

/// IK's Euler parameters are angles in `Skeleton::joint_convention`, the convention the curves
/// and the motion viewer read, also on ASF bones with 1 and 2 DOFs (extrinsic DOF order,
/// completed; IK used intrinsic ZYX for those before): the reported parameters rebuild each
/// solved rotation through it.
#[test]
fn euler_parameters_are_in_the_skeletons_joint_convention_on_asf_bones() {
    let Some(dir) = common::data::mocap_dir() else {
        return;
    };
    let m = kaiten::mocap::asf_amc::load(&dir.join("cmu_01.asf"), &dir.join("cmu_01_01.amc"))
        .unwrap_or_else(|e| panic!("{e}"));
    let skel = &m.skeleton;
    let root = skel.find("lclavicle").expect("CMU ASF"); // dof ry rz
    let tip = skel.find("lhand").expect("CMU ASF"); // dof rx rz
    // lclavicle (2 DOFs), lhumerus (3), lradius (1), lwrist (1), lhand (2).
    let chain = Chain::from_root(skel, root, &[tip]).expect("lclavicle is above lhand");
    let start = m.clip.frame(300).to_pose();
    let here = effector_world(skel, &start, &Effector::at_joint(tip, DVec3::ZERO));
    let goal = Effector::at_joint(tip, here + DVec3::new(0.6, 0.4, -0.3));
    let solver = Solver::new(
        skel,
        chain.clone(),
        Settings::for_skeleton(skel, Param::Euler),
    )
    .expect("ok");
    let sol = solver.solve(pose_ref(&start), &[goal]).expect("valid");
    assert!(sol.converged, "residuals {:?}", sol.residuals);
    let mut checked = 0;
    for j in chain.active_joints() {
        let p = &sol.joint_params[j];
        let conv = skel.joint_convention(j);
        let q = conv.to_quat(DVec3::new(p[0], p[1], p[2]));
        let got = sol.pose.rotations[j].as_dquat();
        assert!(
            angle_between(q, got) < 1e-5,
            "{} ({conv}): parameters {p:?} do not rebuild the solved rotation",
            skel.joints[j].name
        );
        checked += 1;
    }
    assert_eq!(checked, 5);
}

/// The documented bounds: more than [`MAX_ITERATIONS`] or [`MAX_EFFECTORS`] is refused before
/// any work; at the bound, many targets (more rows than parameters, the n × n form of DLS and
/// SDLS) solve to a finite pose in bounded time.
#[test]
fn iteration_and_effector_bounds() {
    let motion = procedural::dance();
    let skel = &motion.skeleton;
    let mut settings = Settings::for_skeleton(skel, Param::ExpMap);
    settings.max_iterations = MAX_ITERATIONS + 1;
    assert!(matches!(
        Solver::new(skel, Chain::whole_body(skel, &[]), settings),
        Err(IkError::BadSettings(_))
    ));
    let start = motion.clip.frame(100).to_pose();
    let hand = skel.find("LeftHand").expect("LeftHand");
    let too_many = vec![Effector::at_joint(hand, DVec3::new(10.0, 20.0, 3.0)); MAX_EFFECTORS + 1];
    let solver = whole_body(skel, Param::ExpMap);
    assert_eq!(
        solver.solve(pose_ref(&start), &too_many).unwrap_err(),
        IkError::TooManyEffectors(MAX_EFFECTORS + 1)
    );
    let world = kaiten::anim::fk::world_positions(skel, pose_ref(&start));
    let many: Vec<Effector> = (0..MAX_EFFECTORS)
        .map(|i| {
            let j = i % skel.joint_count();
            Effector::at_joint(j, world[j].as_dvec3() + DVec3::new(0.5, 0.0, 0.0))
        })
        .collect();
    for method in [None, Some(Method::Sdls)] {
        let mut settings = Settings::for_skeleton(skel, Param::ExpMap);
        settings.max_iterations = 5;
        if let Some(m) = method {
            settings.method = m;
        }
        let solver = Solver::new(skel, Chain::whole_body(skel, &[]), settings).expect("valid");
        let sol = solver.solve(pose_ref(&start), &many).expect("solves");
        assert!(sol.residuals.iter().all(|r| r.is_finite()), "{method:?}");
        assert!(sol.iterations <= 5, "{method:?}");
    }
}
