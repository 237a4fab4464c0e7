//! Clip sampling: stored frames at their times, slerp between them, clamped or looping ends.

use glam::{Quat, Vec3};
use kaiten::mocap::{Clip, ClipError, Wrap, procedural};

fn close(a: Quat, b: Quat) -> bool {
    a.dot(b).abs() > 1.0 - 1e-6
}

#[test]
fn sampling_hits_frames_and_slerps_between() {
    let m = procedural::dance();
    let c = &m.clip;
    let dt = c.frame_time_secs();
    for f in [0, 1, 57, c.frame_count() - 1] {
        let p = c.sample(f as f32 * dt, Wrap::Clamp);
        let want = c.frame(f);
        for j in 0..c.joint_count() {
            assert!(
                close(p.rotations[j], want.rotations[j]),
                "frame {f} joint {j}"
            );
            assert!(p.translations[j].distance(want.translations[j]) < 1e-3);
        }
    }
    // A quarter of the way from frame 100 to 101: slerp and lerp with weight 0.25.
    let p = c.sample(100.25 * dt, Wrap::Clamp);
    let (a, b) = (c.frame(100), c.frame(101));
    for j in 0..c.joint_count() {
        let want = a.rotations[j].slerp(b.rotations[j], 0.25);
        assert!(close(p.rotations[j], want), "joint {j}");
        let t = a.translations[j].lerp(b.translations[j], 0.25);
        assert!(p.translations[j].distance(t) < 1e-3);
    }
}

#[test]
fn clamp_and_loop_at_the_ends() {
    let m = procedural::jump();
    let c = &m.clip;
    let n = c.frame_count();
    let dt = c.frame_time_secs();
    assert_eq!(c.duration_secs(), (n - 1) as f32 * dt);
    let first = c.frame(0).to_pose();
    let last = c.frame(n - 1).to_pose();
    assert_eq!(c.sample(-5.0, Wrap::Clamp), first);
    assert_eq!(c.sample(1e6, Wrap::Clamp), last);
    assert_eq!(c.sample(f32::NAN, Wrap::Loop), first);
    // Looping: the period is n frames; half a frame past the last blends back towards frame 0.
    let period = n as f32 * dt;
    let p = c.sample(period + 3.0 * dt, Wrap::Loop);
    assert!(close(p.rotations[2], c.frame(3).rotations[2]));
    let p = c.sample(-dt * 0.5, Wrap::Loop);
    for j in 0..c.joint_count() {
        let want = last.rotations[j].slerp(first.rotations[j], 0.5);
        assert!(close(p.rotations[j], want), "joint {j}");
    }
}

#[test]
fn shortest_arc_between_opposite_hemispheres() {
    // Two frames whose quaternions are q and −q·small: sampling must not swing the long way.
    let s = procedural::cmu_skeleton();
    let j = s.joint_count();
    let q0 = Quat::from_rotation_y(3.0);
    let q1 = -(Quat::from_rotation_y(3.2));
    let mut rotations = vec![Quat::IDENTITY; 2 * j];
    rotations[0] = q0;
    rotations[j] = q1;
    let translations = vec![Vec3::ZERO; 2 * j];
    let channels = vec![0.0; 2 * s.channel_count()];
    let c = Clip::from_parts(&s, 0.1, translations, rotations, channels)
        .unwrap_or_else(|e| panic!("{e}"));
    let mid = c.sample(0.05, Wrap::Clamp).rotations[0];
    assert!(close(mid, Quat::from_rotation_y(3.1)), "{mid}");
}

#[test]
fn from_parts_checks_shapes() {
    let s = procedural::cmu_skeleton();
    let j = s.joint_count();
    let w = s.channel_count();
    let ok = |frames: usize| {
        (
            vec![Vec3::ZERO; frames * j],
            vec![Quat::IDENTITY; frames * j],
            vec![0.0; frames * w],
        )
    };
    let (t, r, ch) = ok(0);
    assert_eq!(
        Clip::from_parts(&s, 0.1, t, r, ch),
        Err(ClipError::NoFrames)
    );
    let (t, r, ch) = ok(2);
    assert_eq!(
        Clip::from_parts(&s, 0.0, t, r, ch),
        Err(ClipError::BadFrameTime)
    );
    let (t, r, mut ch) = ok(2);
    ch.pop();
    assert!(matches!(
        Clip::from_parts(&s, 0.1, t, r, ch),
        Err(ClipError::Shape(_))
    ));
    let (t, mut r, ch) = ok(2);
    r.pop();
    assert!(matches!(
        Clip::from_parts(&s, 0.1, t, r, ch),
        Err(ClipError::Shape(_))
    ));
}
