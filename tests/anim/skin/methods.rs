//! Invariants of the four methods, Alexa's logarithm against nalgebra's matrix exponential,
//! and Alexa's combination on both sides of the half turn.

use glam::{DQuat, DVec3};
use kaiten::anim::skin::rig::{twist_pose, twist_rig};
use kaiten::anim::skin::{
    Influences, JointXform, Method, SkinError, SkinPose, rigid_exp, rigid_log,
};
use nalgebra::Matrix4;
use std::f64::consts::PI;

/// A deterministic pseudo-random generator (xorshift), so the poses are the same every run.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    fn vec(&mut self, scale: f64) -> DVec3 {
        DVec3::new(self.next() - 0.5, self.next() - 0.5, self.next() - 0.5) * 2.0 * scale
    }
    fn quat(&mut self) -> DQuat {
        let axis = self.vec(1.0).normalize();
        DQuat::from_axis_angle(axis, (self.next() * 2.0 - 1.0) * 2.5)
    }
}

fn random_pose(rng: &mut Rng, joints: usize) -> Vec<JointXform> {
    (0..joints)
        .map(|_| JointXform {
            rotation: rng.quat(),
            rest_center: rng.vec(2.0),
            posed_center: rng.vec(2.0),
        })
        .collect()
}

#[test]
fn alexa_exp_is_the_matrix_exponential_of_the_se3_logarithm() {
    let mut rng = Rng(0x5eed);
    for _ in 0..50 {
        let (q, t) = (rng.quat(), rng.vec(3.0));
        let (omega, v) = rigid_log(q, t);
        // The 4×4 logarithm [[ω]× v; 0 0], exponentiated by nalgebra (Padé, not ours).
        #[rustfmt::skip]
        let log = Matrix4::new(
            0.0, -omega.z, omega.y, v.x,
            omega.z, 0.0, -omega.x, v.y,
            -omega.y, omega.x, 0.0, v.z,
            0.0, 0.0, 0.0, 0.0,
        );
        let m = log.exp();
        let r = glam::DMat3::from_quat(q);
        for i in 0..3 {
            for j in 0..3 {
                assert!((m[(i, j)] - r.col(j)[i]).abs() < 1e-12);
            }
            assert!((m[(i, 3)] - t[i]).abs() < 1e-12, "{m} vs {t}");
        }
        let (q2, t2) = rigid_exp(omega, v);
        assert!(q2.dot(q).abs() > 1.0 - 1e-14 && (t2 - t).length() < 1e-12);
    }
}

/// Points with one set of influences: a rigid blend keeps every distance between them.
fn max_distance_change(method: Method, pose: &SkinPose, inf: &Influences, rng: &mut Rng) -> f64 {
    let points: Vec<DVec3> = (0..8).map(|_| rng.vec(2.0)).collect();
    let moved: Vec<DVec3> = points
        .iter()
        .map(|p| pose.vertex(method, *p, inf))
        .collect();
    let mut worst: f64 = 0.0;
    for i in 0..points.len() {
        for j in 0..i {
            let before = points[i].distance(points[j]);
            let after = moved[i].distance(moved[j]);
            worst = worst.max((after - before).abs());
        }
    }
    worst
}

#[test]
fn every_method_but_lbs_gives_each_vertex_a_rigid_transform() {
    let mut rng = Rng(42);
    let mut lbs_worst: f64 = 0.0;
    for _ in 0..40 {
        let pose = SkinPose::new(&random_pose(&mut rng, 6)).unwrap();
        let pairs: Vec<(u32, f64)> = (0..4).map(|k| (k as u32 + 1, rng.next() + 0.05)).collect();
        let inf = Influences::strongest(&pairs).unwrap();
        for m in [Method::Dqs, Method::QExp, Method::Alexa] {
            let d = max_distance_change(m, &pose, &inf, &mut rng);
            assert!(d < 1e-12, "{m:?}: distances change by {d}");
        }
        lbs_worst = lbs_worst.max(max_distance_change(Method::Lbs, &pose, &inf, &mut rng));
    }
    assert!(lbs_worst > 0.1, "LBS stayed rigid: {lbs_worst}");
}

#[test]
fn blends_are_continuous_in_the_weights_and_end_at_each_joint() {
    let mut rng = Rng(7);
    let pose = SkinPose::new(&random_pose(&mut rng, 2)).unwrap();
    let p = rng.vec(1.0);
    for m in Method::ALL {
        for (w, j) in [(0.0, 0), (1.0, 1)] {
            let got = pose.vertex(m, p, &Influences::two(0, 1, w));
            assert!(
                (got - pose.joints()[j].apply(p)).length() < 1e-12,
                "{m:?} w={w}"
            );
        }
        let mut last = pose.vertex(m, p, &Influences::two(0, 1, 0.0));
        for n in 1..=1000 {
            let now = pose.vertex(m, p, &Influences::two(0, 1, n as f64 / 1000.0));
            assert!(
                (now - last).length() < 0.05,
                "{m:?} jumps at w = {}",
                n as f64 / 1e3
            );
            last = now;
        }
    }
}

/// Where the twist rig's vertex (1, 2, 0) (w = ½) goes: its angle about +Y, degrees.
fn middle_angle(method: Method, twist_deg: f64) -> f64 {
    let pose = SkinPose::new(&twist_pose(twist_deg.to_radians(), 0.0)).unwrap();
    let p = pose.vertex(
        method,
        DVec3::new(1.0, 2.0, 0.0),
        &Influences::two(0, 1, 0.5),
    );
    // glam's rotation about +Y takes +X toward −Z.
    (-p.z).atan2(p.x).to_degrees()
}

#[test]
fn alexa_jumps_at_the_half_turn_where_lbs_does_not() {
    // Below the half turn Alexa's middle ring turns half the twist; above it the principal
    // logarithm of the 181° rotation is −179°, and the middle ring turns the other way.
    let below = middle_angle(Method::Alexa, 179.0);
    let above = middle_angle(Method::Alexa, 181.0);
    assert!((below - 89.5).abs() < 1e-9, "{below}");
    assert!((above + 89.5).abs() < 1e-9, "{above}");
    // The rig's whole middle section is carried across: the jump is 179° for a 2° change.
    let r = twist_rig(64);
    let skin = |deg: f64| {
        SkinPose::new(&twist_pose(f64::to_radians(deg), 0.0))
            .unwrap()
            .skin(Method::Alexa, &r.rest, &r.influences)
            .unwrap()
    };
    let (a, b) = (skin(179.0), skin(181.0));
    let jump = a
        .iter()
        .zip(&b)
        .map(|(p, q)| p.distance(*q))
        .fold(0.0, f64::max);
    assert!(jump > 1.9, "largest move {jump}");
    // The matrix blend has no logarithm: a 2° change moves the rig by little.
    let lbs = |deg: f64| {
        SkinPose::new(&twist_pose(f64::to_radians(deg), 0.0))
            .unwrap()
            .skin(Method::Lbs, &r.rest, &r.influences)
            .unwrap()
    };
    let (a, b) = (lbs(179.0), lbs(181.0));
    let moved = a
        .iter()
        .zip(&b)
        .map(|(p, q)| p.distance(*q))
        .fold(0.0, f64::max);
    assert!(moved < 0.04, "LBS moved {moved}");
}

#[test]
fn at_exactly_a_half_turn_both_logarithms_are_valid_and_blend_apart() {
    // R(π about Y) has two logarithms, ω = ±π·Y: both exponentiate to the same matrix.
    let q = DQuat::from_rotation_y(PI);
    let (omega, v) = rigid_log(q, DVec3::ZERO);
    assert!((omega.length() - PI).abs() < 1e-12);
    for sign in [1.0, -1.0] {
        let (q2, t2) = rigid_exp(omega * sign, v * sign);
        assert!(q2.dot(q).abs() > 1.0 - 1e-12 && t2.length() < 1e-12);
    }
    // Half of each is a quarter turn one way or the other: the combination is not defined.
    let (plus, _) = rigid_exp(omega * 0.5, v * 0.5);
    let (minus, _) = rigid_exp(-omega * 0.5, -v * 0.5);
    let x = DVec3::X;
    assert!((plus * x).distance(minus * x) > 1.99);
}

#[test]
fn bad_input_is_an_error_naming_the_vertex_or_joint() {
    let pose = SkinPose::new(&[JointXform::IDENTITY; 2]).unwrap();
    let p = [DVec3::ZERO, DVec3::ONE];
    let bad_joint = [Influences::one(0), Influences::one(5)];
    assert_eq!(
        pose.skin(Method::Lbs, &p, &bad_joint),
        Err(SkinError::JointOutOfRange {
            vertex: 1,
            joint: 5,
            joints: 2
        })
    );
    let mut negative = Influences::two(0, 1, 0.5);
    negative.weights[1] = -0.1;
    assert_eq!(
        pose.skin(Method::Dqs, &p, &[Influences::one(0), negative]),
        Err(SkinError::BadWeights { vertex: 1 })
    );
    let zero = Influences {
        joints: [0; 4],
        weights: [0.0; 4],
    };
    assert_eq!(
        pose.skin(Method::QExp, &p, &[zero, zero]),
        Err(SkinError::BadWeights { vertex: 0 })
    );
    assert_eq!(
        pose.skin(Method::Alexa, &p, &[Influences::one(0)]),
        Err(SkinError::LengthMismatch {
            positions: 2,
            influences: 1
        })
    );
    let nan = JointXform {
        posed_center: DVec3::NAN,
        ..JointXform::IDENTITY
    };
    assert_eq!(
        SkinPose::new(&[JointXform::IDENTITY, nan]).err(),
        Some(SkinError::BadPose { joint: 1 })
    );
    let msg = SkinError::JointOutOfRange {
        vertex: 1,
        joint: 5,
        joints: 2,
    }
    .to_string();
    assert!(msg.contains("vertex 1") && msg.contains("joint 5"), "{msg}");
}
