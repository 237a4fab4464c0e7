//! The built-in motions: CMU-like skeleton, and motions that do what their docs promise.

use glam::Vec3;
use kaiten::anim::fk::world_positions;
use kaiten::mocap::procedural::{self, UNIT_METRES, cmu_skeleton, walk_cycle_secs};
use kaiten::mocap::{Motion, bvh};
use kaiten::rotation::euler::EulerConvention;

#[test]
fn skeleton_is_cmu_like() {
    let s = cmu_skeleton();
    assert_eq!(s.joint_count(), 31);
    assert_eq!(s.end_sites.len(), 7);
    assert_eq!(s.channel_count(), 96);
    for name in [
        "Hips",
        "LHipJoint",
        "LeftUpLeg",
        "Spine1",
        "Neck1",
        "LThumb",
        "RFingers",
    ] {
        assert!(s.find(name).is_some(), "{name}");
    }
    // Rest pose stands on the floor: lowest point at y = 0, and as tall as CMU subject 01's BVH
    // (about 26 units, 1.5 m at the ASF's unit; its head End Site is not the top of the head).
    let rest = s.rest_positions();
    let low = rest.iter().map(|p| p.y).fold(f32::INFINITY, f32::min);
    let high = rest.iter().map(|p| p.y).fold(f32::NEG_INFINITY, f32::max);
    assert!(low.abs() < 1e-5, "{low}");
    assert!((1.3..1.9).contains(&(high * UNIT_METRES)), "{high}");
}

/// The same text as the real CMU files would give: the built-in motions write and read back.
fn roundtrip(m: &Motion) -> Motion {
    let zyx: EulerConvention = "ZYX".parse().unwrap_or_else(|e| panic!("{e}"));
    let text = bvh::write(m, zyx).unwrap_or_else(|e| panic!("{e}"));
    bvh::parse(text.as_bytes(), "builtin.bvh".as_ref()).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn motions_are_deterministic_and_finite() {
    for (a, b) in [
        (procedural::dance(), procedural::dance()),
        (procedural::walk(1.2, 30.0), procedural::walk(1.2, 30.0)),
        (procedural::jump(), procedural::jump()),
    ] {
        assert_eq!(a, b);
        assert!(a.clip.all_channels().iter().all(|v| v.is_finite()));
        assert!(a.clip.frame_count() > 60);
        assert_eq!(roundtrip(&a).clip.frame_count(), a.clip.frame_count());
    }
}

#[test]
fn dance_spins_past_720_and_swings_arms_through_gimbal_lock() {
    let m = procedural::dance();
    let s = &m.skeleton;
    let starts = s.channel_starts();
    // Root ZYX: channels 3, 4, 5 are Z, Y, X; the Y channel (the spin) ends at 720°.
    let spin: Vec<f32> = (0..m.clip.frame_count())
        .map(|f| m.clip.channels(f)[4])
        .collect();
    let max = spin.iter().cloned().fold(f32::MIN, f32::max);
    assert!((max - 720.0).abs() < 1e-3, "{max}");
    // The hips really turn: the left hip joint's direction from the hips sweeps all around.
    let hip = s.find("LeftUpLeg").unwrap_or_else(|| panic!());
    let mut angles = Vec::new();
    for f in 0..m.clip.frame_count() {
        let p = world_positions(s, m.clip.frame(f));
        let d = p[hip] - p[0];
        angles.push(d.z.atan2(d.x));
    }
    let mut turned = 0.0f32;
    for w in angles.windows(2) {
        let mut d = w[1] - w[0];
        d -= std::f32::consts::TAU * (d / std::f32::consts::TAU).round();
        turned += d;
    }
    assert!(
        (turned.abs().to_degrees() - 720.0).abs() < 2.0,
        "{}",
        turned.to_degrees()
    );
    // Each arm's middle (Y) angle crosses ±90°: gimbal lock for ZYX.
    for arm in ["LeftArm", "RightArm"] {
        let y = starts[s.find(arm).unwrap_or_else(|| panic!())] + 1;
        let ys: Vec<f32> = (0..m.clip.frame_count())
            .map(|f| m.clip.channels(f)[y])
            .collect();
        let crosses = ys
            .windows(2)
            .filter(|w| (w[0].abs() - 90.0) * (w[1].abs() - 90.0) < 0.0);
        assert!(crosses.count() >= 2, "{arm}");
    }
}

fn heading_and_root(m: &Motion, f: usize) -> (Vec3, Vec3) {
    let p = world_positions(&m.skeleton, m.clip.frame(f));
    let s = &m.skeleton;
    let (l, r) = (
        s.find("LeftUpLeg").unwrap_or_else(|| panic!()),
        s.find("RightUpLeg").unwrap_or_else(|| panic!()),
    );
    // Facing = (left hip − right hip) × up: +Z when the left side is at +X.
    let facing = (p[l] - p[r]).cross(Vec3::Y).normalize();
    (facing, p[0])
}

#[test]
fn walk_goes_at_its_speed_and_turn_rate() {
    for (speed, turn) in [(1.4, 0.0), (0.8, 45.0), (2.0, -30.0)] {
        let m = procedural::walk(speed, turn);
        let n = m.clip.frame_count();
        let secs = (n - 1) as f32 * m.clip.frame_time_secs();
        assert!((secs - 2.0 * walk_cycle_secs(speed)).abs() < 0.05);
        let (h0, p0) = heading_and_root(&m, 0);
        let (h1, p1) = heading_and_root(&m, n - 1);
        // The root runs along a circle arc of length speed × time: chord = 2·r·sin(θ/2).
        let chord = (p1 - p0).with_y(0.0).length() * UNIT_METRES;
        let theta = (turn * secs).to_radians();
        let expected = if turn == 0.0 {
            speed * secs
        } else {
            2.0 * (speed / turn.to_radians()).abs() * (theta / 2.0).sin().abs()
        };
        assert!(
            (chord - expected).abs() < 0.03 * expected,
            "{speed}: {chord} vs {expected}"
        );
        let turned = h0.cross(h1).y.atan2(h0.dot(h1)).to_degrees();
        assert!((turned - turn * secs).abs() < 3.0, "{turn}: {turned}");
        // It walks forward: displacement along the initial facing.
        assert!((p1 - p0).dot(h0) > 0.0);
        // Feet stay near the floor: the lowest point of every frame within 0.06 m of y = 0.
        for f in 0..n {
            let low = world_positions(&m.skeleton, m.clip.frame(f))
                .iter()
                .map(|p| p.y)
                .fold(f32::INFINITY, f32::min);
            assert!(
                (low * UNIT_METRES).abs() < 0.06,
                "speed {speed} frame {f}: {low}"
            );
        }
    }
    // Standing still is allowed and does not move.
    let idle = procedural::walk(0.0, 0.0);
    let (_, a) = heading_and_root(&idle, 0);
    let (_, b) = heading_and_root(&idle, idle.clip.frame_count() - 1);
    assert!((a - b).with_y(0.0).length() < 1e-4);
}

#[test]
fn jump_leaves_the_floor() {
    let m = procedural::jump();
    let lows: Vec<f32> = (0..m.clip.frame_count())
        .map(|f| {
            world_positions(&m.skeleton, m.clip.frame(f))
                .iter()
                .map(|p| p.y)
                .fold(f32::INFINITY, f32::min)
                * UNIT_METRES
        })
        .collect();
    let peak = lows.iter().cloned().fold(f32::MIN, f32::max);
    assert!(peak > 0.15, "feet rise {peak} m");
    assert!(lows[0].abs() < 0.02 && lows[lows.len() - 1].abs() < 0.02);
}

/// The dance's Hips spin two turns about Y (the unwrapped rotation vector reaches 720° along
/// Y) and then sway a few degrees about Z near the identity. No continuous expmap curve exists
/// there: every lift of a small Z sway lies on the Z axis, far from (0, 720°, 0), and the whole
/// 4π sphere is the identity. The unwrapped curve takes the nearest lift, so it drops to the
/// 0 shell in one step (a jump of about 720°); holding the angle at 720° instead would swing
/// the vector onto ±Z at 720° (a jump of 720°·√2 ≈ 1018°). This test pins both facts: the jump
/// is forced (no lift of that frame is within 700° of the previous vector) and minimal.
#[test]
fn dance_hips_expmap_jump_at_the_720_degree_identity_is_forced_and_minimal() {
    use glam::DQuat;
    use kaiten::rotation::RotVec;
    use kaiten::rotation::quat::angle_between;
    use kaiten::ui::fcurves::Curves;
    let m = procedural::dance();
    let hips = m.skeleton.find("Hips").expect("CMU naming");
    let qs: Vec<DQuat> = (0..m.clip.frame_count())
        .map(|f| m.clip.frame(f).rotations[hips].as_dquat())
        .collect();
    let conv = m.skeleton.joint_convention(hips);
    let curves = Curves::new(&qs, m.clip.frame_time_secs() as f64, conv, true);
    let v = &curves.rotvec_deg;
    let (n, jump) = (1..v.len())
        .map(|n| (n, (v[n] - v[n - 1]).length()))
        .max_by(|a, b| a.1.total_cmp(&b.1))
        .expect("frames");
    let step = angle_between(qs[n - 1], qs[n]).to_degrees();
    eprintln!(
        "Hips: largest expmap step at frame {n}: {jump:.1}° for a {step:.3}° rotation, |v| {:.1}° -> {:.1}°",
        v[n - 1].length(),
        v[n].length()
    );
    assert!(step < 5.0, "the orientation itself moves little: {step}°");
    let here = RotVec::from_quat(qs[n]);
    let axis = here.0 / here.angle();
    let previous = v[n - 1] * std::f64::consts::PI / 180.0;
    let nearest = (-6..=6)
        .map(|k| (axis * (here.angle() + f64::from(k) * std::f64::consts::TAU) - previous).length())
        .fold(f64::INFINITY, f64::min)
        .to_degrees();
    assert!(
        nearest > 700.0,
        "a lift within {nearest}° would make it continuous"
    );
    assert!(
        (jump - nearest).abs() < 1e-6,
        "the curve takes the nearest lift: {jump} vs {nearest}"
    );
}
