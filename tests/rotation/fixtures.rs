//! The rotation core against scipy: every item of tests/fixtures/rotations.json (written by
//! tools/gen_rotation_fixtures.py, scipy 1.17) is compared within the tolerances stated below.

use glam::{DMat3, DQuat, DVec3};
use kaiten::rotation::average::markley_mean;
use kaiten::rotation::quat::{angle_between, slerp};
use kaiten::rotation::{EulerConvention, RotVec};
use serde::Deserialize;
use std::collections::HashMap;
use std::f64::consts::{FRAC_PI_2, PI, TAU};

#[derive(Deserialize)]
struct Fixtures {
    conventions: Vec<String>,
    rotations: Vec<Item>,
    slerp: Vec<SlerpItem>,
    means: Vec<MeanItem>,
}

#[derive(Deserialize)]
struct Item {
    label: String,
    quat: [f64; 4],
    matrix: [f64; 9],
    rotvec: [f64; 3],
    euler: HashMap<String, [f64; 3]>,
    gimbal: Vec<String>,
}

#[derive(Deserialize)]
struct SlerpItem {
    a: usize,
    b: usize,
    mid: [f64; 4],
}

#[derive(Deserialize)]
struct MeanItem {
    indices: Vec<usize>,
    weights: Vec<f64>,
    mean: [f64; 4],
}

fn load() -> Fixtures {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fixtures/rotations.json");
    let text = std::fs::read_to_string(path).expect("fixture file is committed");
    serde_json::from_str(&text).expect("fixture file parses")
}

fn quat(q: [f64; 4]) -> DQuat {
    DQuat::from_array(q)
}

/// Round-off tolerance for a rotation computed from another in a handful of f64 operations:
/// about 100 ulps of 1 (2.2e-14), generous for errors that measure ~1e-15 but far below any
/// real mistake (a wrong sign or axis is an error of order 1).
const ROUND_OFF: f64 = 1e-12;

/// Raw Euler angles: the first/third angles lose accuracy as the middle one nears gimbal lock
/// (error ~ ulp / distance to lock); 1e-9 rad still allows random rotations within ~1e-6 of lock.
const EULER_ANGLE_TOL: f64 = 1e-9;

/// At gimbal lock scipy (and kaiten) set the third angle to 0 while the middle angle may be up
/// to `GIMBAL_LOCK_EPS` = 1e-7 from singular, so the rebuilt rotation may be off by about that.
const GIMBAL_ROTATION_TOL: f64 = 2e-7;

/// Markley's mean is an eigenvector; its accuracy is round-off divided by the gap between the
/// two largest eigenvalues, which for weighted groups of 5 random rotations can be small.
const MEAN_TOL: f64 = 1e-9;

/// Difference of two angles wrapped into [−π, π]: scipy's range is closed at both ends, so π
/// and −π are both valid results for the same angle.
fn wrapped(d: f64) -> f64 {
    d - (d / TAU).round() * TAU
}

#[test]
fn fixture_holds_every_convention_and_the_edge_cases() {
    let f = load();
    assert_eq!(f.conventions.len(), 24);
    let random = f.rotations.iter().filter(|i| i.label == "random").count();
    assert!(random >= 500, "{random} random rotations");
    for wanted in [
        "identity",
        "angle 1e-9",
        "angle 1e-4",
        "angle pi-1e-6",
        "w<0",
    ] {
        assert!(
            f.rotations.iter().any(|i| i.label.contains(wanted)),
            "{wanted}"
        );
    }
    assert!(
        f.rotations
            .iter()
            .any(|i| i.label.ends_with("about x") && i.label.starts_with("angle pi "))
    );
    assert!(f.rotations.iter().all(|i| i.euler.len() == 24));
    assert!(!f.slerp.is_empty() && !f.means.is_empty());
}

#[test]
fn quat_matrix_and_rotvec_match_scipy() {
    for item in load().rotations {
        let q = quat(item.quat).normalize();
        let m = DMat3::from_quat(q);
        let want = DMat3::from_cols_array(&item.matrix).transpose(); // JSON is row-major
        let err = (m - want)
            .to_cols_array()
            .iter()
            .map(|e| e.abs())
            .fold(0.0, f64::max);
        assert!(err < ROUND_OFF, "{}: matrix off by {err}", item.label);

        let from_matrix = DQuat::from_mat3(&want);
        let err = angle_between(from_matrix, q);
        assert!(err < ROUND_OFF, "{}: matrix->quat off by {err}", item.label);

        let v = RotVec::from_quat(q).0;
        let want_v = DVec3::from_array(item.rotvec);
        assert!(
            (v - want_v).length() < ROUND_OFF,
            "{}: rotvec {v} vs scipy {want_v}",
            item.label
        );
        let err = angle_between(RotVec(want_v).to_quat(), q);
        assert!(err < ROUND_OFF, "{}: rotvec->quat off by {err}", item.label);
    }
}

#[test]
fn euler_angles_match_scipy_in_all_24_conventions() {
    let f = load();
    let mut locked_seen = 0;
    for item in &f.rotations {
        let q = quat(item.quat);
        for name in &f.conventions {
            let conv: EulerConvention = name.parse().expect("scipy names parse");
            let want = DVec3::from_array(item.euler[name]);
            let got = conv.extract(q);
            let scipy_locked = item.gimbal.contains(name);
            // Ranges as scipy's: the comparison below is modulo 2π, so check them on their own.
            let (lo, hi) = if conv.is_proper() {
                (0.0, PI)
            } else {
                (-FRAC_PI_2, FRAC_PI_2)
            };
            let a = got.angles;
            assert!(
                a.x.abs() <= PI && a.z.abs() <= PI && a.y >= lo - 1e-15 && a.y <= hi + 1e-15,
                "{}: {name} {a} out of range",
                item.label
            );
            assert_eq!(
                got.gimbal_lock, scipy_locked,
                "{}: {name} gimbal flag",
                item.label
            );
            if scipy_locked {
                locked_seen += 1;
                assert_eq!(got.angles.z, 0.0, "{}: {name}", item.label);
                for angles in [got.angles, want] {
                    let err = angle_between(conv.to_quat(angles), q);
                    assert!(
                        err < GIMBAL_ROTATION_TOL,
                        "{}: {name} off by {err}",
                        item.label
                    );
                }
            } else {
                let d = got.angles - want;
                let err = [d.x, d.y, d.z]
                    .map(|e| wrapped(e).abs())
                    .into_iter()
                    .fold(0.0, f64::max);
                assert!(
                    err < EULER_ANGLE_TOL,
                    "{}: {name} {} vs scipy {want}",
                    item.label,
                    got.angles
                );
                let err = angle_between(conv.to_quat(want), q);
                assert!(
                    err < ROUND_OFF,
                    "{}: {name} from_euler off by {err}",
                    item.label
                );
            }
        }
    }
    // The edge cases include 48 built at gimbal lock (plus axis rotations that lock some orders).
    assert!(locked_seen >= 48, "{locked_seen}");
}

#[test]
fn slerp_midpoints_match_scipy() {
    let f = load();
    for s in &f.slerp {
        let a = quat(f.rotations[s.a].quat);
        let b = quat(f.rotations[s.b].quat);
        let err = angle_between(slerp(a, b, 0.5), quat(s.mid));
        assert!(err < ROUND_OFF, "slerp {}-{} off by {err}", s.a, s.b);
    }
}

#[test]
fn markley_mean_matches_scipy_rotation_mean() {
    let f = load();
    for m in &f.means {
        let qs: Vec<DQuat> = m
            .indices
            .iter()
            .map(|&i| quat(f.rotations[i].quat))
            .collect();
        let got = markley_mean(&qs, &m.weights).expect("valid group");
        let err = angle_between(got, quat(m.mean));
        assert!(err < MEAN_TOL, "mean of {:?} off by {err}", m.indices);
    }
}
