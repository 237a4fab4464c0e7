//! Shared by the IK tests: seeded random rotations and reachable targets.

use glam::{DQuat, DVec3, Quat};
use kaiten::anim::ik::{Chain, Effector, pose_ref};
use kaiten::mocap::{Pose, Skeleton};
use rand::rngs::StdRng;
use rand::{RngExt, SeedableRng};

/// A seeded generator.
pub fn rng(seed: u64) -> StdRng {
    StdRng::seed_from_u64(seed)
}

/// A uniformly random unit vector (rejection from the cube).
pub fn unit(rng: &mut StdRng) -> DVec3 {
    loop {
        let v = DVec3::new(
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
        );
        let l = v.length();
        if l > 1e-3 && l <= 1.0 {
            return v / l;
        }
    }
}

/// A rotation about a random axis by an angle uniform in [0, max_rad].
pub fn rotation(rng: &mut StdRng, max_rad: f64) -> DQuat {
    DQuat::from_axis_angle(unit(rng), rng.random_range(0.0..=max_rad))
}

/// `start` with every active joint of `chain` turned by a random rotation of up to `max_rad`.
pub fn perturbed(start: &Pose, chain: &Chain, rng: &mut StdRng, max_rad: f64) -> Pose {
    let mut pose = start.clone();
    for j in chain.active_joints() {
        let q = pose.rotations[j].as_dquat() * rotation(rng, max_rad);
        pose.rotations[j] = q.normalize().as_quat();
    }
    pose
}

/// World position of `effector`'s point in `pose`, through the library's f32 FK.
pub fn effector_world(skeleton: &Skeleton, pose: &Pose, effector: &Effector) -> DVec3 {
    let world = kaiten::anim::fk::world_transforms(skeleton, pose_ref(pose));
    world[effector.joint]
        .transform_point(effector.point.as_vec3())
        .as_dvec3()
}

/// Median of a list (the lower middle for even lengths); 0 for an empty list.
pub fn median(mut xs: Vec<usize>) -> usize {
    xs.sort_unstable();
    xs.get(xs.len().saturating_sub(1) / 2).copied().unwrap_or(0)
}

/// Every rotation and translation of `pose` finite, rotations unit.
pub fn pose_is_finite(pose: &Pose) -> bool {
    pose.translations.iter().all(|t| t.is_finite())
        && pose
            .rotations
            .iter()
            .all(|q: &Quat| q.is_finite() && (q.length() - 1.0).abs() < 1e-3)
}
