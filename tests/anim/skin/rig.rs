//! The twist rig against closed forms.
//!
//! Linear blend skinning of a pure twist θ about the cylinder's axis maps a ring at weight w to
//! ((1 − w)·I + w·R(θ)) applied in its plane: a rotation scaled by
//! s(w) = |(1 − w) + w·e^{iθ}| = sqrt((1 − w)² + w² + 2w(1 − w)·cos θ), y unchanged. So
//! - the smallest ring radius is min over w of s(w), at w = ½: |cos(θ/2)| (0 at 180°: the
//!   section collapses to the axis where w = ½);
//! - the volume is the rest section's area times ∫₀⁴ s(w(y))² dy = 3 + ∫₀¹ s(w)² dw
//!   = 3 + 2/3 + cos θ / 3, over the rest 4: (11 + cos θ)/12.
//!
//! Every ring polygon is scaled exactly by s, so the section is exact on the mesh to
//! rounding. The volume differs from the closed form by the lofting between rings: where two
//! rings 0.01 apart turn by Δ against each other, the band of triangles between them is a
//! prismatoid whose mid-section shrinks by about cos²(Δ/2), and Simpson's formula (exact for
//! a prismatoid) gives a loss of about Δ²/6 of the band's volume, plus a term in Δ and the
//! 64-gon's step that vanishes as the segments grow. At 180° the talk's blend turns each ring
//! by Δ = π/100 over a quarter of the length: Δ²/24 = 4.1e-5 of the whole as the segments
//! grow; measured 1.7e-4 at 64 segments, 7.3e-5 at 256, 4.9e-5 at 1024. [`VOLUME_TOL`] is
//! three times the worst measured at 64.
//!
//! A pure twist by any rotation angle φ(y) preserves volume (its Jacobian is 1), and dual
//! quaternions, the talk's blend and Alexa's (below the half turn) give rotations about the
//! axis here, so their volume ratio is 1 and their section 1, to the same lofting error.

use glam::DVec3;
use kaiten::anim::skin::rig::{self, measure_twist, twist_pose, twist_rig};
use kaiten::anim::skin::{Method, SkinPose};

/// Relative volume tolerance for the lofting between rings (see above).
const VOLUME_TOL: f64 = 5e-4;

fn rest_volume(r: &rig::Rig) -> f64 {
    rig::volume(&r.rest, &r.triangles).unwrap()
}

#[test]
fn the_rig_is_the_issue_s_cylinder() {
    let r = twist_rig(64);
    assert_eq!(r.ring_vertices.len(), 401 * 64);
    let (lo, hi) = r.rest.iter().fold(
        (DVec3::splat(f64::INFINITY), DVec3::splat(-f64::INFINITY)),
        |(lo, hi), p| (lo.min(*p), hi.max(*p)),
    );
    assert!((lo - DVec3::new(-1.0, 0.0, -1.0)).length() < 1e-12, "{lo}");
    assert!((hi - DVec3::new(1.0, 4.0, 1.0)).length() < 1e-12, "{hi}");
    // A 64-gon's area is 32·sin(2π/64); the rest volume is that times the length.
    let polygon = 32.0 * (std::f64::consts::TAU / 64.0).sin();
    assert!((rest_volume(&r) - 4.0 * polygon).abs() < 1e-10);
    assert!((rig::posed_volume(&r.rest, &r.triangles) / rest_volume(&r) - 1.0).abs() < 1e-12);
    for (p, inf) in r.rest.iter().zip(&r.influences) {
        let w = (p.y - 1.5).clamp(0.0, 1.0);
        let w1: f64 = (0..4)
            .filter(|&k| inf.joints[k] == 1)
            .map(|k| inf.weights[k])
            .sum();
        assert!((w1 - w).abs() < 1e-15, "y {} w {w1}", p.y);
    }
}

#[test]
fn lbs_volume_and_section_match_their_closed_forms() {
    let r = twist_rig(64);
    let rest = rest_volume(&r);
    for deg in [0.0f64, 30.0, 60.0, 90.0, 120.0, 150.0, 170.0, 180.0] {
        let t = deg.to_radians();
        let m = measure_twist(&r, rest, Method::Lbs, t, 0.0).unwrap();
        let volume = (11.0 + t.cos()) / 12.0;
        let section = (t / 2.0).cos().abs();
        assert!(
            (m.volume_ratio - volume).abs() < VOLUME_TOL,
            "{deg}°: volume {} vs {volume}",
            m.volume_ratio
        );
        assert!(
            (m.min_section_ratio - section).abs() < 1e-12,
            "{deg}°: section {} vs {section}",
            m.min_section_ratio
        );
    }
}

#[test]
fn lbs_at_a_half_turn_collapses_the_ring_where_w_is_one_half() {
    let r = twist_rig(64);
    let pose = SkinPose::new(&twist_pose(std::f64::consts::PI, 0.0)).unwrap();
    let skinned = pose.skin(Method::Lbs, &r.rest, &r.influences).unwrap();
    for (p, rest) in skinned.iter().zip(&r.rest).take(r.ring_vertices.end) {
        let radius = DVec3::new(p.x, 0.0, p.z).length();
        let w = (rest.y - 1.5).clamp(0.0, 1.0);
        assert!((radius - (1.0f64 - 2.0 * w).abs()).abs() < 1e-12);
        if rest.y == 2.0 {
            assert!(radius < 1e-12, "ring at y = 2: radius {radius}");
        }
    }
}

#[test]
fn rotations_keep_the_volume_and_the_radius_under_twist() {
    let r = twist_rig(64);
    let rest = rest_volume(&r);
    for method in [Method::Dqs, Method::QExp, Method::Alexa] {
        for deg in [0.0f64, 45.0, 90.0, 135.0, 179.0, 180.0] {
            let m = measure_twist(&r, rest, method, deg.to_radians(), 0.0).unwrap();
            assert!(
                (m.volume_ratio - 1.0).abs() < VOLUME_TOL,
                "{method:?} {deg}°: {m:?}"
            );
            assert!(
                (m.min_section_ratio - 1.0).abs() < 1e-12,
                "{method:?} {deg}°: {m:?}"
            );
        }
    }
}

#[test]
fn dual_quaternions_and_the_talk_s_blend_keep_volume_within_one_percent_when_bent() {
    let r = twist_rig(64);
    let rest = rest_volume(&r);
    let mut lbs_loss: f64 = 0.0;
    for method in [Method::Dqs, Method::QExp, Method::Lbs] {
        for twist in [0.0f64, 90.0, 180.0] {
            for bend in [30.0f64, 60.0, 90.0] {
                let m =
                    measure_twist(&r, rest, method, twist.to_radians(), bend.to_radians()).unwrap();
                if method == Method::Lbs {
                    lbs_loss = lbs_loss.max(1.0 - m.volume_ratio);
                } else {
                    assert!(
                        (m.volume_ratio - 1.0).abs() < 0.01,
                        "{method:?} twist {twist}° bend {bend}°: {m:?}"
                    );
                }
            }
        }
    }
    // The contrast the claim rests on: the matrix blend loses more than 1 % somewhere.
    assert!(lbs_loss > 0.01, "LBS lost only {lbs_loss}");
}
