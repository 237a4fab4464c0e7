//! Property tests of the rotation core: round trips between every pair of representations,
//! log/exp, slerp, unwrapping, and the averages' defining properties.

use glam::{DQuat, DVec3};
use kaiten::rotation::average::{karcher_mean, markley_mean};
use kaiten::rotation::format::Format;
use kaiten::rotation::interpolate::{expmap_add, lerp_euler, lerp_expmap, lerp_log_about};
use kaiten::rotation::quat::{angle_between, nlerp, slerp, unwrap_hemispheres};
use kaiten::rotation::rotvec::unwrap_rotvecs;
use kaiten::rotation::{AxisAngle, EulerConvention, LogQuat, RotVec, unwrap_sequence};
use proptest::prelude::*;
use std::f64::consts::{FRAC_PI_2, PI};

/// Tolerance for chains of a few conversions in f64 (see tests/rotation/fixtures.rs).
const ROUND_OFF: f64 = 1e-11;

fn any_quat() -> impl Strategy<Value = DQuat> {
    prop::array::uniform4(-1.0f64..1.0)
        .prop_filter("not near zero", |v| {
            v.iter().map(|c| c * c).sum::<f64>() > 1e-2
        })
        .prop_map(|v| DQuat::from_array(v).normalize())
}

fn any_convention() -> impl Strategy<Value = EulerConvention> {
    (0usize..24).prop_map(|i| EulerConvention::ALL[i])
}

fn unit_vector() -> impl Strategy<Value = DVec3> {
    prop::array::uniform3(-1.0f64..1.0)
        .prop_filter("not near zero", |v| DVec3::from_array(*v).length() > 0.1)
        .prop_map(|v| DVec3::from_array(v).normalize())
}

/// The six forms, with Euler angles in `conv`.
fn forms(conv: EulerConvention) -> [Format; 6] {
    [
        Format::Quat,
        Format::Matrix,
        Format::Euler(conv),
        Format::AxisAngle,
        Format::RotVec,
        Format::LogQuat,
    ]
}

proptest! {
    /// Unwrapping never changes an orientation, whatever the input vectors (any lengths, any
    /// jumps), and each frame is the lift nearest the previous unwrapped vector: no other
    /// v + 2πk·v̂ lies closer.
    #[test]
    fn unwrapped_rotvecs_keep_every_orientation_and_take_the_nearest_lift(
        vs in prop::collection::vec((unit_vector(), -40.0f64..40.0, any::<bool>()), 1..40),
    ) {
        let input: Vec<RotVec> = vs
            .iter()
            .map(|&(axis, angle, tiny)| RotVec(axis * if tiny { angle * 1e-7 } else { angle }))
            .collect();
        let mut seq = input.clone();
        unwrap_rotvecs(&mut seq);
        prop_assert_eq!(seq[0], input[0]);
        for (n, (got, want)) in seq.iter().zip(&input).enumerate() {
            prop_assert!(
                angle_between(got.to_quat(), want.to_quat()) < 1e-9,
                "frame {n}: {got:?} is not {want:?}"
            );
            if n == 0 || want.angle() == 0.0 {
                continue;
            }
            let axis = want.0 / want.angle();
            let jump = (got.0 - seq[n - 1].0).length();
            for k in -8..=8 {
                let other = axis * (want.angle() + f64::from(k) * 2.0 * PI);
                prop_assert!(
                    jump <= (other - seq[n - 1].0).length() + 1e-9,
                    "frame {n}: lift k = {k} is nearer than {got:?}"
                );
            }
        }
    }

    #[test]
    fn round_trip_between_every_pair_of_forms(q in any_quat(), conv in any_convention()) {
        // q -> form a -> rotation -> form b -> rotation, in radians and in degrees.
        for degrees in [false, true] {
            for a in forms(conv) {
                for b in forms(conv) {
                    let via_a = a.decode(&a.encode(q, degrees), degrees).expect("a decodes");
                    let back = b.decode(&b.encode(via_a, degrees), degrees).expect("b decodes");
                    prop_assert!(angle_between(back, q) < ROUND_OFF, "{a} -> {b}");
                }
            }
        }
    }

    #[test]
    fn direct_conversions_agree_with_the_quaternion_route(q in any_quat()) {
        let rotvec = RotVec::from_quat(q);
        prop_assert!((AxisAngle::from_quat(q).to_rotvec().0 - rotvec.0).length() < 1e-14);
        prop_assert!((rotvec.to_log().0 - LogQuat::from_orientation(q).0).length() < 1e-15);
        prop_assert!(angle_between(RotVec::from_log(rotvec.to_log()).to_quat(), q) < ROUND_OFF);
    }

    #[test]
    fn log_of_exp_is_identity_below_a_half_turn_of_log(axis in unit_vector(), half in 0.0..(PI - 1e-6)) {
        let v = axis * half;
        let back = LogQuat::from_quat(LogQuat(v).to_quat()).0;
        prop_assert!((back - v).length() < 1e-9, "{back} vs {v}");
    }

    #[test]
    fn exp_of_log_is_identity(q in any_quat()) {
        let back = LogQuat::from_quat(q).to_quat();
        prop_assert!((back - q).length() < 1e-14, "{back} vs {q}");
        let o = LogQuat::from_orientation(q);
        prop_assert!(o.0.length() <= FRAC_PI_2 + 1e-15);
        prop_assert!(angle_between(o.to_quat(), q) < ROUND_OFF);
        prop_assert!(angle_between(RotVec::from_log(o).to_quat(), q) < ROUND_OFF);
    }

    #[test]
    fn slerp_hits_its_endpoints_at_constant_speed(a in any_quat(), b in any_quat(), t1 in 0.0..1.0f64, t2 in 0.0..1.0f64) {
        prop_assert!(angle_between(slerp(a, b, 0.0), a) < ROUND_OFF);
        prop_assert!(angle_between(slerp(a, b, 1.0), b) < ROUND_OFF);
        let total = angle_between(a, b);
        let part = angle_between(slerp(a, b, t1), slerp(a, b, t2));
        prop_assert!((part - (t2 - t1).abs() * total).abs() < 1e-9, "{part} vs {total}");
    }

    /// Every interpolator starts at a and ends at b; nlerp stays on slerp's great arc.
    #[test]
    fn interpolators_hit_their_endpoints(
        a in any_quat(), b in any_quat(), r in any_quat(), conv in any_convention(), t in 0.0..1.0f64,
    ) {
        let (ea, eb) = (conv.extract(a).angles, conv.extract(b).angles);
        for (name, at0, at1) in [
            ("nlerp", nlerp(a, b, 0.0), nlerp(a, b, 1.0)),
            ("lerp_euler", lerp_euler(conv, ea, eb, 0.0), lerp_euler(conv, ea, eb, 1.0)),
            ("lerp_expmap", lerp_expmap(a, b, 0.0), lerp_expmap(a, b, 1.0)),
            ("lerp_log_about", lerp_log_about(r, a, b, 0.0), lerp_log_about(r, a, b, 1.0)),
        ] {
            prop_assert!(angle_between(at0, a) < ROUND_OFF, "{name} at 0");
            prop_assert!(angle_between(at1, b) < ROUND_OFF, "{name} at 1");
        }
        let m = nlerp(a, b, t);
        let on_arc = angle_between(a, m) + angle_between(m, b) - angle_between(a, b);
        prop_assert!(on_arc.abs() < 1e-9, "nlerp leaves the arc by {on_arc}");
    }

    #[test]
    fn expmap_addition_does_not_depend_on_order(a in any_quat(), b in any_quat()) {
        prop_assert!(angle_between(expmap_add(a, b), expmap_add(b, a)) < ROUND_OFF);
    }

    /// A smooth Euler curve spinning several turns, away from gimbal lock, extracted frame by
    /// frame (wrapped, and some frames put on the other branch), must unwrap back to the curve up
    /// to one whole-turn offset per angle, and every frame must keep its rotation.
    #[test]
    fn unwrapped_euler_sequences_are_continuous_and_unchanged(
        conv in any_convention(),
        start in prop::array::uniform3(-3.0f64..3.0),
        rates in prop::array::uniform3(-0.3f64..0.3),
        flips in prop::collection::vec(any::<bool>(), 80),
    ) {
        // Keep the middle angle at least 0.2 rad from lock.
        let (lo, hi) = if conv.is_proper() { (0.2, PI - 0.2) } else { (-FRAC_PI_2 + 0.2, FRAC_PI_2 - 0.2) };
        let truth: Vec<DVec3> = (0..80)
            .map(|n| {
                let t = n as f64;
                let mid = lo + (hi - lo) * (0.5 + 0.5 * (start[1] + rates[1] * t).sin());
                DVec3::new(start[0] + rates[0] * t, mid, start[2] + rates[2] * t)
            })
            .collect();
        let mut seq: Vec<DVec3> = truth
            .iter()
            .zip(&flips)
            .map(|(e, &flip)| {
                let a = conv.extract(conv.to_quat(*e)).angles;
                if flip { conv.second_solution(a) } else { a }
            })
            .collect();
        seq[0] = conv.extract(conv.to_quat(truth[0])).angles;
        unwrap_sequence(conv, &mut seq);
        for n in 0..seq.len() {
            prop_assert!(angle_between(conv.to_quat(seq[n]), conv.to_quat(truth[n])) < ROUND_OFF);
            if n > 0 {
                let step = (seq[n] - seq[n - 1]) - (truth[n] - truth[n - 1]);
                prop_assert!(step.abs().max_element() < 1e-9, "frame {n}: {} vs {}", seq[n], truth[n]);
            }
        }
    }

    /// Random sign flips on a smooth quaternion path are undone up to one global sign.
    #[test]
    fn hemisphere_unwrapping_is_continuous(
        start in any_quat(), axis in unit_vector(), rate in -0.5f64..0.5,
        flips in prop::collection::vec(any::<bool>(), 60),
    ) {
        let truth: Vec<DQuat> = (0..60)
            .map(|n| DQuat::from_axis_angle(axis, rate * n as f64) * start)
            .collect();
        let mut seq: Vec<DQuat> = truth.iter().zip(&flips).map(|(q, &f)| if f { -*q } else { *q }).collect();
        unwrap_hemispheres(&mut seq);
        let sign = seq[0].dot(truth[0]).signum();
        for (got, want) in seq.iter().zip(&truth) {
            prop_assert!((*got - *want * sign).length() < 1e-12);
        }
    }

    /// A spin about one axis through several turns comes back as a straight line.
    #[test]
    fn unwrapped_rotvecs_are_continuous(
        axis in unit_vector(), start in -7.0f64..7.0, rate in -0.5f64..0.5,
    ) {
        let truth: Vec<RotVec> = (0..60).map(|n| RotVec(axis * (start + rate * n as f64))).collect();
        let mut seq: Vec<RotVec> = truth.iter().map(|v| RotVec::from_quat(v.to_quat())).collect();
        unwrap_rotvecs(&mut seq);
        for n in 0..seq.len() {
            prop_assert!(angle_between(seq[n].to_quat(), truth[n].to_quat()) < ROUND_OFF);
            if n > 0 {
                let step = (seq[n].0 - seq[n - 1].0) - (truth[n].0 - truth[n - 1].0);
                prop_assert!(step.length() < 1e-9, "frame {n}: {:?} vs {:?}", seq[n], truth[n]);
            }
        }
    }

    /// The Karcher mean is stationary: Σ wᵢ log(m⁻¹qᵢ) = 0 (inputs within 1 rad of a centre,
    /// where the mean is unique); it and Markley's mean move with a common left rotation.
    #[test]
    fn karcher_mean_is_stationary_and_means_are_equivariant(
        centre in any_quat(),
        offsets in prop::collection::vec((unit_vector(), 0.0f64..1.0, 0.05f64..2.0, any::<bool>()), 2..8),
        g in any_quat(),
    ) {
        let qs: Vec<DQuat> = offsets.iter()
            .map(|(axis, angle, _, flip)| {
                let q = centre * DQuat::from_axis_angle(*axis, *angle);
                if *flip { -q } else { q }
            })
            .collect();
        let w: Vec<f64> = offsets.iter().map(|o| o.2).collect();
        let total: f64 = w.iter().sum();
        let k = karcher_mean(&qs, &w).expect("valid group");
        prop_assert!(k.converged, "{} iterations", k.iterations);
        let residual: DVec3 = qs.iter().zip(&w)
            .map(|(q, wi)| LogQuat::from_orientation(k.mean.inverse() * *q).0 * (*wi / total))
            .sum();
        prop_assert!(residual.length() < 1e-10, "residual {residual}");

        let moved: Vec<DQuat> = qs.iter().map(|q| g * *q).collect();
        let k2 = karcher_mean(&moved, &w).expect("valid group").mean;
        prop_assert!(angle_between(k2, g * k.mean) < 1e-9);
        let m = markley_mean(&qs, &w).expect("valid group");
        let m2 = markley_mean(&moved, &w).expect("valid group");
        prop_assert!(angle_between(m2, g * m) < 1e-9);
    }
}
