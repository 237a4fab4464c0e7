//! The blend space on the built-in motions: features, alignment, pose blending, root motion,
//! the naive Euler failure on a turning pair, readouts.

use glam::DVec2;
use kaiten::anim::blend_space::{
    Alignment, BlendError, BlendSpace, PoseBlend, WeightScheme, builtin_sequences, turning_pair,
    walk_family, walk_sequence,
};
use kaiten::anim::fk::world_positions;
use kaiten::mocap::Wrap;
use kaiten::rotation::quat::angle_between;

/// Largest joint-rotation angle (degrees) between two poses' rotations.
fn max_angle_deg(a: &[glam::Quat], b: &[glam::Quat]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| angle_between(x.as_dquat(), y.as_dquat()).to_degrees())
        .fold(0.0, f64::max)
}

#[test]
fn features_recover_the_walk_generators_parameters() {
    for s in walk_family(&[0.7, 1.4, 2.1], &[-60.0, 0.0, 60.0]) {
        let (v, w) = (s.features.mean_speed_mps, s.features.turn_rate_deg_per_sec);
        let name = &s.name;
        let want_v: f64 = name[5..8].parse().expect("speed in name");
        let want_w: f64 = name[13..]
            .trim_end_matches("°/s")
            .parse()
            .expect("turn in name");
        assert!((v - want_v).abs() < 0.005 * want_v, "{name}: {v}");
        assert!((w - want_w).abs() < 0.1, "{name}: {w}");
    }
}

#[test]
fn builtin_space_places_points_from_features_and_aligns_by_normalised_time() {
    let space = BlendSpace::builtin().expect("built-in space");
    let axes = space.axes();
    assert_eq!(space.sequences().len(), 11);
    for (s, &p) in space.sequences().iter().zip(space.layout().points()) {
        let f = axes.features_at(p);
        assert!((f.mean_speed_mps - s.features.mean_speed_mps).abs() < 1e-9);
        assert!((f.turn_rate_deg_per_sec - s.features.turn_rate_deg_per_sec).abs() < 1e-9);
        assert!(p.x.abs() <= 1.0 + 1e-12 && p.y.abs() <= 1.0 + 1e-12);
        // The dance and jump have no gait cycle, so the whole space uses normalised time.
        assert!(
            matches!(s.alignment, Alignment::NormalisedTime { .. }),
            "{}",
            s.name
        );
    }
    assert!(space.sequences().iter().any(|s| s.gait_cycle.is_none()));
}

#[test]
fn straight_walks_align_by_foot_contacts() {
    // Straight walks at 1.4 and 2.1 m/s: each yields a regular gait cycle, so a space of them
    // aligns by contacts, left strike at phase 0, right strike at phase ½. (The 0.7 m/s walk
    // lifts its swing foot only 2.4% of the body height, under the 8% height tolerance a real
    // capture's uneven floor needs, so it yields none; see docs/blend-space.md.)
    let space = BlendSpace::new(walk_family(&[1.4, 2.1], &[0.0])).expect("space");
    for s in space.sequences() {
        let Alignment::FootContacts {
            left_secs,
            right_secs,
            next_left_secs,
        } = s.alignment
        else {
            panic!("{} not aligned by contacts", s.name);
        };
        // One gait cycle of the generator (two steps), within two frames.
        let cycle = f64::from(kaiten::mocap::procedural::walk_cycle_secs(
            s.features.mean_speed_mps as f32,
        ));
        assert!(
            (next_left_secs - left_secs - cycle).abs() < 2.0 / 60.0,
            "{}",
            s.name
        );
        assert!(
            (right_secs - left_secs - cycle / 2.0).abs() < 2.0 / 60.0,
            "{}",
            s.name
        );
        assert_eq!(s.alignment.time_at(0.0).0, left_secs);
        assert_eq!(s.alignment.time_at(0.5).0, right_secs);
    }
}

#[test]
fn alignment_can_be_switched_where_every_sequence_has_a_gait_cycle() {
    let mut walks = BlendSpace::new(walk_family(&[1.4, 2.1], &[0.0])).expect("space");
    assert!(walks.aligned_by_contacts());
    walks
        .set_aligned_by_contacts(false)
        .expect("always possible");
    assert!(!walks.aligned_by_contacts());
    let clip_secs = f64::from(walks.sequences()[0].motion.clip.duration_secs());
    assert_eq!(walks.cycle_secs(&[1.0, 0.0]).expect("valid"), clip_secs);
    walks
        .set_aligned_by_contacts(true)
        .expect("both have cycles");
    assert!(walks.aligned_by_contacts());
    let mut builtin = BlendSpace::builtin().expect("space");
    assert_eq!(
        builtin.set_aligned_by_contacts(true).err(),
        Some(BlendError::NoGaitCycle {
            name: "walk 0.7 m/s -60°/s".into()
        })
    );
    assert!(!builtin.aligned_by_contacts());
}

#[test]
fn a_sequence_blended_with_itself_is_itself() {
    let space = BlendSpace::builtin().expect("built-in space");
    let n = space.sequences().len();
    for i in [1, 5, 9] {
        let mut w = vec![0.0; n];
        w[i] = 1.0;
        let s = &space.sequences()[i];
        for phase in [0.0, 0.3, 0.77] {
            let (t, _) = s.alignment.time_at(phase);
            let want = s.motion.clip.sample(t as f32, Wrap::Clamp);
            for method in PoseBlend::ALL {
                let got = space.sample(&w, phase, method).expect("valid weights");
                // Joints below the root are local rotations: compare them directly; the
                // root's comes back relative to its heading, so put the heading back.
                let d = max_angle_deg(&got.pose.rotations[1..], &want.rotations[1..]);
                assert!(d < 1e-3, "{} {method:?}: {d}°", s.name);
                let heading = glam::DQuat::from_rotation_y(s.root_state(t).heading);
                let root = heading * got.pose.rotations[0].as_dquat();
                let d = angle_between(root, want.rotations[0].as_dquat()).to_degrees();
                assert!(d < 1e-3, "{} {method:?} root: {d}°", s.name);
            }
        }
    }
    // Two copies of one walk at different points: any mix of them is that walk.
    let space = BlendSpace::new(vec![walk_sequence(1.4, 0.0), {
        let mut copy = walk_sequence(1.4, 0.0);
        copy.features.turn_rate_deg_per_sec = 30.0;
        copy
    }])
    .expect("space");
    for method in PoseBlend::ALL {
        let a = space.sample(&[1.0, 0.0], 0.4, method).expect("valid");
        let b = space.sample(&[0.3, 0.7], 0.4, method).expect("valid");
        let d = max_angle_deg(&a.pose.rotations, &b.pose.rotations);
        assert!(d < 1e-3, "{method:?}: {d}°");
        assert!((a.ground_per_phase - b.ground_per_phase).length() < 1e-9);
    }
}

#[test]
fn poses_change_continuously_as_the_point_moves() {
    // The blend point crosses the plane (past the dance and the jump, whose poses are far from
    // the walks') in steps of 0.0025 plane units; at a fixed phase no joint may turn by more
    // than the bound between steps. Measured: up to 1.46° (barycentric with the expmap form,
    // on the steep gradient towards the jump; the Karcher mean there steps 1.12°, the extra is
    // the expmap form switching reference when the heaviest sequence changes); the bound is 2°.
    let space = BlendSpace::builtin().expect("built-in space");
    let bound_deg = 2.0;
    for scheme in WeightScheme::ALL {
        for method in [PoseBlend::LogSpace, PoseBlend::Nlerp, PoseBlend::Karcher] {
            let mut previous: Option<Vec<glam::Quat>> = None;
            let mut worst: f64 = 0.0;
            for k in 0..=480 {
                let p = DVec2::new(-0.1 + 0.0025 * k as f64, 0.9 - 0.003 * k as f64);
                let w = space.weights(scheme, p);
                let pose = space.sample(&w, 0.35, method).expect("valid").pose;
                if let Some(prev) = &previous {
                    worst = worst.max(max_angle_deg(prev, &pose.rotations));
                }
                previous = Some(pose.rotations);
            }
            println!("{scheme:?} {method:?}: largest joint step {worst:.3}°");
            assert!(worst < bound_deg, "{scheme:?} {method:?}: {worst}°");
        }
    }
}

#[test]
fn naive_euler_blend_fails_on_a_turning_pair_and_the_expmap_form_does_not() {
    // Weights 0.3 / 0.7: with two inputs the expmap form about either one is the geodesic
    // blend, i.e. the Karcher mean, so it must agree to round-off; nlerp runs along the same
    // arc at a slightly different parameter.
    let w = [0.3, 0.7];
    let space = BlendSpace::new(turning_pair().expect("pair")).expect("space");
    let mut worst = [0.0f64; 3];
    let mut failing_phases = 0;
    for k in 0..100 {
        let phase = k as f64 / 100.0;
        let devs = space.deviations(&w, phase).expect("valid");
        if devs[2].max_deg > 10.0 {
            failing_phases += 1;
        }
        for (slot, d) in devs.iter().enumerate() {
            worst[slot] = worst[slot].max(d.max_deg);
        }
    }
    let [nlerp, log_space, naive] = worst;
    println!(
        "max deviation from Karcher: nlerp {nlerp:.4}°, expmap {log_space:.2e}°, naive Euler \
         {naive:.1}° (over 10° at {failing_phases} of 100 phases)"
    );
    assert!(naive > 15.0, "naive Euler only {naive}° off");
    assert!(failing_phases >= 10, "{failing_phases}");
    assert!(log_space < 1e-6, "expmap form {log_space}° off");
    assert!(nlerp < 1.0, "nlerp {nlerp}° off");
    // Three turning walks (a third at 1.2 m/s, +120°/s between them), equal weights: here the
    // expmap form is not exact, but stays far closer than the naive blend.
    let third = walk_sequence(1.2, 120.0)
        .with_exported_channels()
        .expect("BVH-style channels");
    let mut trio = turning_pair().expect("pair");
    trio.insert(1, third);
    let trio = BlendSpace::new(trio).expect("space");
    let (mut log3, mut naive3) = (0.0f64, 0.0f64);
    for k in 0..100 {
        let devs = trio
            .deviations(&[1.0, 1.0, 1.0], k as f64 / 100.0)
            .expect("valid");
        log3 = log3.max(devs[1].max_deg);
        naive3 = naive3.max(devs[2].max_deg);
    }
    println!("three turning walks: expmap {log3:.2e}°, naive Euler {naive3:.1}°");
    assert!(naive3 > 15.0 && log3 < 0.5, "{naive3} {log3}");
    // The same pair with the generator's own (unwrapped) channels: the naive blend is fine, so
    // the failure above is the Euler storage, not the motion.
    let authored =
        BlendSpace::new(vec![walk_sequence(1.0, 90.0), walk_sequence(1.4, 150.0)]).expect("space");
    let naive_authored = (0..100)
        .map(|k| authored.deviations(&w, k as f64 / 100.0).expect("valid")[2].max_deg)
        .fold(0.0, f64::max);
    println!("naive Euler on authored channels: {naive_authored:.2}°");
    assert!(naive_authored < 5.0, "{naive_authored}");
}

#[test]
fn root_motion_of_a_single_sequence_travels_its_own_path() {
    // One-hot playback over one phase cycle moves the root by the clip's own path length and
    // turns it by the clip's own heading change (velocities integrated per phase).
    let space = BlendSpace::new(walk_family(&[1.4], &[-60.0, 60.0])).expect("space");
    let s = &space.sequences()[1];
    let w = [0.0, 1.0];
    let cycle = space.cycle_secs(&w).expect("valid");
    let mut playback = kaiten::anim::blend_space::Playback::default();
    let steps = 600;
    let mut path = 0.0;
    let mut last = playback.root_position;
    for _ in 0..steps {
        playback
            .advance(&space, &w, PoseBlend::LogSpace, cycle / steps as f64)
            .expect("valid");
        path += (playback.root_position - last).length();
        last = playback.root_position;
    }
    let want_path = s.features.mean_speed_mps / s.metres_per_unit * cycle;
    let want_turn = s.features.turn_rate_deg_per_sec.to_radians() * cycle;
    assert!(
        (path - want_path).abs() < 0.01 * want_path,
        "{path} vs {want_path}"
    );
    assert!(
        (playback.heading - want_turn).abs() < 0.01 * want_turn.abs(),
        "{}",
        playback.heading
    );
}

#[test]
fn one_hot_playback_reproduces_the_clip_in_the_world() {
    // Playing one turning walk alone, frame by frame from phase 0, must put every joint where
    // the clip's own FK puts it: root motion rebuilt from per-phase velocities and heading,
    // body from the heading-relative root rotation. Measured: 0.01 cm at worst over the clip
    // (midpoint integration; forward Euler gave 2.1 cm).
    let space = BlendSpace::new(walk_family(&[1.4], &[-60.0, 60.0])).expect("space");
    let s = &space.sequences()[1];
    assert!(matches!(s.alignment, Alignment::NormalisedTime { .. }));
    let clip = &s.motion.clip;
    let skeleton = &s.motion.skeleton;
    let dt = f64::from(clip.frame_time_secs());
    // Start where the clip starts: its frame-0 heading (the pelvis roll tilts the facing axis
    // by a fraction of a degree) and root position.
    let root0 = clip.root_translation(0).as_dvec3();
    let mut playback = kaiten::anim::blend_space::Playback {
        heading: s.root_state(0.0).heading,
        root_position: glam::DVec3::new(root0.x, 0.0, root0.z),
        ..Default::default()
    };
    let mut worst_cm: f64 = 0.0;
    for f in 1..clip.frame_count() - 1 {
        let pose = playback
            .advance(&space, &[0.0, 1.0], PoseBlend::Karcher, dt)
            .expect("valid");
        let got = world_positions(skeleton, pose.view());
        let want = world_positions(skeleton, clip.frame(f));
        let err = got
            .iter()
            .zip(&want)
            .map(|(a, b)| f64::from(a.distance(*b)))
            .fold(0.0, f64::max);
        worst_cm = worst_cm.max(err * s.metres_per_unit * 100.0);
    }
    println!("one-hot playback vs clip FK: {worst_cm:.2} cm at worst");
    assert!(worst_cm < 0.1, "{worst_cm} cm");
}

#[test]
fn readouts_report_deviation_and_foot_sliding() {
    let space = BlendSpace::builtin().expect("built-in space");
    let p = DVec2::new(0.5, 0.3);
    let w = space.weights(WeightScheme::GradientBand, p);
    let devs = space.deviations(&w, 0.2).expect("valid");
    assert_eq!(devs.len(), 3);
    // nlerp and the expmap form are approximations: not exact on spread inputs, but close.
    for d in &devs[..2] {
        assert!(d.max_deg > 0.0 && d.max_deg < 5.0, "{d:?}");
    }
    let walks = BlendSpace::new(walk_family(&[0.7, 1.4], &[0.0])).expect("space");
    let sliding = walks
        .foot_sliding(&[0.5, 0.5], PoseBlend::LogSpace, 240)
        .expect("valid")
        .expect("contacts seen");
    println!("{sliding:?}");
    assert!(sliding.contacts >= 2);
    assert!(sliding.mean_cm_per_contact.is_finite() && sliding.mean_cm_per_contact > 0.0);
    assert!(sliding.max_cm_per_contact >= sliding.mean_cm_per_contact);
}

#[test]
fn bad_requests_are_errors() {
    let mut space = BlendSpace::new(builtin_sequences()).expect("space");
    assert_eq!(
        space.sample(&[1.0], 0.0, PoseBlend::Karcher).err(),
        Some(BlendError::WeightCount {
            expected: 11,
            got: 1
        })
    );
    let zeros = vec![0.0; 11];
    assert!(space.sample(&zeros, 0.0, PoseBlend::Nlerp).is_err());
    let before = space.layout().points().to_vec();
    let onto = before[3];
    assert!(space.move_point(0, onto).is_err());
    assert!(space.move_point(42, DVec2::ZERO).is_err());
    assert_eq!(space.layout().points(), &before[..]);
    space
        .move_point(0, DVec2::new(0.2, -0.9))
        .expect("free spot");
    assert_eq!(space.layout().points()[0], DVec2::new(0.2, -0.9));
    assert!(BlendSpace::new(vec![]).is_err());
}

#[test]
fn exported_channels_keep_the_rotations_and_flip_like_a_converter() {
    let walk = walk_sequence(1.4, 150.0);
    let exported = walk.with_exported_channels().expect("BVH-style channels");
    let (a, b) = (&walk.motion.clip, &exported.motion.clip);
    let mut worst: f64 = 0.0;
    for f in 0..a.frame_count() {
        worst = worst.max(max_angle_deg(a.frame(f).rotations, b.frame(f).rotations));
        // Every middle (Y) angle of the ZYX joints is within ±90°, as scipy extracts it.
        assert!(b.channels(f)[4].abs() <= 90.0 + 1e-3, "frame {f}");
    }
    assert!(worst < 1e-3, "rotations moved by {worst}°");
    // The authored root Y channel runs past 90°; the exported one instead flips Z by ~180°.
    let root_z: Vec<f32> = (0..b.frame_count()).map(|f| b.channels(f)[3]).collect();
    let authored_y_max = (0..a.frame_count())
        .map(|f| a.channels(f)[4])
        .fold(f32::MIN, f32::max);
    assert!(authored_y_max > 90.0, "{authored_y_max}");
    let z_span = root_z.iter().fold(f32::MIN, |m, &z| m.max(z.abs()));
    assert!(z_span > 150.0, "root Z never flips: {z_span}");
}
