//! Smoothing on synthetic curves and the built-in dance (no data files needed): the filter's
//! displacement form against a direct convolution, the Lee & Shin filter's invariances, unit
//! quaternions, the noise model, and the raw-Euler wrap artifact that expmap filtering avoids.

use glam::{DQuat, DVec3};
use kaiten::anim::curves::{Space, joint_rotations};
use kaiten::anim::measure::CM_PER_CMU_UNIT;
use kaiten::anim::smoothing::{
    Filter, Kernel, SmoothingSession, add_rotation_noise, filter_rotations, lee_shin, smooth_clip,
};
use kaiten::mocap::{Clip, procedural};
use kaiten::rotation::quat::angle_between;
use kaiten::rotation::{EulerConvention, RotVec};

fn gaussian(sigma_frames: f64) -> Filter {
    Filter {
        kernel: Kernel::Gaussian,
        sigma_frames,
    }
}

fn zyx() -> EulerConvention {
    "ZYX".parse().expect("valid convention")
}

/// A seeded wiggly test signal without any crate: a sum of incommensurate sines.
fn signal(n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| {
            let t = i as f64;
            0.7 * (0.11 * t).sin() + 0.3 * (0.53 * t + 1.0).sin() + 0.1 * (2.9 * t).sin()
        })
        .collect()
}

#[test]
fn kernels_are_normalised_and_the_box_matches_the_asked_deviation() {
    for kernel in [Kernel::Gaussian, Kernel::Box] {
        for sigma in [0.0, 0.5, 1.0, 2.5, 7.0] {
            let w = Filter {
                kernel,
                sigma_frames: sigma,
            }
            .weights();
            assert_eq!(w.len() % 2, 1, "{kernel:?} {sigma}");
            assert!((w.iter().sum::<f64>() - 1.0).abs() < 1e-12);
            let m = (w.len() / 2) as f64;
            let var: f64 = w
                .iter()
                .enumerate()
                .map(|(i, a)| a * (i as f64 - m).powi(2))
                .sum();
            if kernel == Kernel::Box && sigma >= 1.0 {
                // Box widths come in whole frames: the deviation is within half a frame.
                assert!((var.sqrt() - sigma).abs() < 0.5, "{sigma}: {}", var.sqrt());
            }
            if kernel == Kernel::Gaussian && sigma >= 1.0 {
                // Cut at 3σ, the discrete Gaussian keeps ~97 % of its variance.
                assert!((var.sqrt() / sigma - 1.0).abs() < 0.03, "{sigma}");
            }
        }
    }
}

#[test]
fn displacement_form_equals_direct_convolution_with_linear_extrapolation() {
    // A rotation about Z alone is its Z Euler angle, so filtering it in the unwrapped Euler
    // space filters that one number; compare with the textbook convolution.
    let z = signal(60);
    let qs: Vec<DQuat> = z.iter().map(|&a| DQuat::from_rotation_z(a)).collect();
    for filter in [
        gaussian(2.0),
        Filter {
            kernel: Kernel::Box,
            sigma_frames: 3.0,
        },
    ] {
        let a = filter.weights();
        let m = (a.len() / 2) as i64;
        let n = z.len() as i64;
        // Outside the clip the signal continues with its end slopes.
        let x = |i: i64| -> f64 {
            if i < 0 {
                z[0] + i as f64 * (z[1] - z[0])
            } else if i >= n {
                z[(n - 1) as usize]
                    + (i - n + 1) as f64 * (z[(n - 1) as usize] - z[(n - 2) as usize])
            } else {
                z[i as usize]
            }
        };
        let got = filter_rotations(Space::EulerUnwrapped, zyx(), &filter, &qs);
        for i in 0..n {
            let want: f64 = (-m..=m).map(|k| a[(k + m) as usize] * x(i + k)).sum();
            let angles = zyx().extract(got[i as usize]).angles;
            assert!(
                (angles.x - want).abs() < 1e-12,
                "frame {i}: {} vs {want}",
                angles.x
            );
            assert!(angles.y.abs() < 1e-12 && angles.z.abs() < 1e-12);
        }
    }
}

/// q0·exp(n·ω): a constant angular velocity of `deg_per_frame` about `axis`.
fn constant_velocity(axis: DVec3, deg_per_frame: f64, frames: usize) -> Vec<DQuat> {
    let q0 = DQuat::from_euler(glam::EulerRot::ZYX, 0.3, -0.8, 1.9);
    (0..frames)
        .map(|n| q0 * RotVec(axis.normalize() * (n as f64 * deg_per_frame).to_radians()).to_quat())
        .collect()
}

#[test]
fn lee_shin_leaves_a_constant_velocity_rotation_unchanged() {
    // 25°/frame for 40 frames: almost three full turns.
    let qs = constant_velocity(DVec3::new(0.3, -1.0, 0.4), 25.0, 40);
    for filter in [
        gaussian(1.0),
        gaussian(5.0),
        Filter {
            kernel: Kernel::Box,
            sigma_frames: 4.0,
        },
    ] {
        let out = lee_shin(&filter, &qs);
        for (a, b) in qs.iter().zip(&out) {
            assert!(angle_between(*a, *b) < 1e-12, "{filter:?}");
        }
    }
}

#[test]
fn lee_shin_does_not_depend_on_coordinates_but_euler_filtering_does() {
    let noisy = |n: usize| -> Vec<DQuat> {
        let base = constant_velocity(DVec3::new(1.0, 0.2, 0.0), 9.0, n);
        base.iter()
            .zip(signal(n))
            .map(|(q, s)| *q * RotVec(DVec3::new(s, -0.5 * s, 0.2 * s) * 0.3).to_quat())
            .collect()
    };
    let qs = noisy(50);
    let (left, right) = (
        DQuat::from_axis_angle(DVec3::new(1.0, 2.0, 3.0).normalize(), 2.1),
        DQuat::from_axis_angle(DVec3::new(-1.0, 0.5, 0.0).normalize(), 1.3),
    );
    let moved: Vec<DQuat> = qs.iter().map(|q| left * *q * right).collect();
    let f = gaussian(3.0);
    let expmap = |qs: &[DQuat]| filter_rotations(Space::Expmap, zyx(), &f, qs);
    let worst = |space: Space| -> f64 {
        let a = filter_rotations(space, zyx(), &f, &qs);
        let b = filter_rotations(space, zyx(), &f, &moved);
        a.iter()
            .zip(&b)
            .map(|(x, y)| angle_between(left * *x * right, *y))
            .fold(0.0, f64::max)
    };
    assert_eq!(expmap(&qs).len(), qs.len());
    assert!(worst(Space::Expmap) < 1e-12, "{}", worst(Space::Expmap));
    // Euler filtering in other coordinates gives another answer (by far more than rounding).
    assert!(
        worst(Space::EulerUnwrapped) > 1e-3,
        "{}",
        worst(Space::EulerUnwrapped)
    );
}

#[test]
fn smoothing_never_leaves_unit_quaternions_and_sigma_zero_is_the_identity() {
    let dance = procedural::dance();
    let noisy = add_rotation_noise(&dance.skeleton, &dance.clip, 5.0, 11);
    for space in Space::ALL {
        let out = smooth_clip(&dance.skeleton, &noisy, space, &gaussian(4.0));
        for f in 0..out.frame_count() {
            for q in out.frame(f).rotations {
                assert!((q.length() - 1.0).abs() < 1e-6, "{space:?} frame {f}: {q}");
            }
        }
        let same = smooth_clip(&dance.skeleton, &noisy, space, &gaussian(0.0));
        for f in 0..out.frame_count() {
            for (a, b) in same.frame(f).rotations.iter().zip(noisy.frame(f).rotations) {
                assert!(
                    angle_between(a.as_dquat(), b.as_dquat()) < 1e-5,
                    "{space:?}"
                );
            }
        }
    }
}

#[test]
fn noise_is_seeded_and_has_the_asked_deviation() {
    let dance = procedural::dance();
    let sigma_deg = 2.0;
    let a = add_rotation_noise(&dance.skeleton, &dance.clip, sigma_deg, 5);
    let b = add_rotation_noise(&dance.skeleton, &dance.clip, sigma_deg, 5);
    let c = add_rotation_noise(&dance.skeleton, &dance.clip, sigma_deg, 6);
    assert_eq!(a, b);
    assert_ne!(a, c);
    // The noise angle of a 3-axis N(0, σ²) rotation vector has RMS √3·σ.
    let mut sum = 0.0;
    let mut n = 0;
    for j in 0..dance.clip.joint_count() {
        for (x, y) in joint_rotations(&dance.clip, j)
            .iter()
            .zip(joint_rotations(&a, j))
        {
            sum += angle_between(*x, y).to_degrees().powi(2);
            n += 1;
        }
    }
    let rms = (sum / n as f64).sqrt();
    let want = 3f64.sqrt() * sigma_deg;
    assert!((rms / want - 1.0).abs() < 0.02, "RMS {rms} vs {want}");
    // Translations are not noised.
    for f in 0..a.frame_count() {
        assert_eq!(a.frame(f).translations, dance.clip.frame(f).translations);
    }
}

#[test]
fn raw_euler_filtering_flips_the_spinning_dancer_and_expmap_does_not() {
    // The built-in dance spins the root twice about Y, the middle angle of its ZYX channels:
    // extracted frame by frame, Y turns back at ±90° while Z and X jump by 180°.
    let dance = procedural::dance();
    let session = SmoothingSession::new(&dance.skeleton, &dance.clip, 0.0, 0, CM_PER_CMU_UNIT);
    let f = gaussian(4.0);
    let worst_hips_deg = |space: Space| -> f64 {
        let out = session.run(space, f).clip;
        joint_rotations(&out, 0)
            .iter()
            .zip(joint_rotations(&dance.clip, 0))
            .map(|(a, b)| angle_between(*a, b).to_degrees())
            .fold(0.0, f64::max)
    };
    let euler = session.run(Space::Euler, f).readout;
    let expmap = session.run(Space::Expmap, f).readout;
    // Measured: raw Euler about 190 cm worst (the body flips over), expmap about 5 cm.
    assert!(euler.error.max_cm > 100.0, "{euler:?}");
    assert!(expmap.error.max_cm < 10.0, "{expmap:?}");
    assert!(worst_hips_deg(Space::Euler) > 90.0);
    assert!(worst_hips_deg(Space::Expmap) < 10.0);
    // Unwrapping the Euler curves first removes the artifact too.
    assert!(session.run(Space::EulerUnwrapped, f).readout.error.max_cm < 10.0);
}

#[test]
fn filtering_noise_brings_the_clip_closer_to_the_clean_one() {
    let dance = procedural::dance();
    let session = SmoothingSession::new(&dance.skeleton, &dance.clip, 2.0, 3, CM_PER_CMU_UNIT);
    for space in [Space::EulerUnwrapped, Space::Expmap, Space::Quat] {
        let r = session.run(space, gaussian(1.5)).readout;
        assert!(r.error.rms_cm < 0.8 * r.noisy_error.rms_cm, "{r:?}");
        assert!(
            r.jitter_deg_per_sec2 < 0.5 * r.noisy_jitter_deg_per_sec2,
            "{r:?}"
        );
        assert!(
            r.noisy_jitter_deg_per_sec2 > 2.0 * r.clean_jitter_deg_per_sec2,
            "{r:?}"
        );
    }
}

#[test]
fn result_clips_carry_channels_that_rebuild_their_rotations() {
    let dance = procedural::dance();
    let noisy = add_rotation_noise(&dance.skeleton, &dance.clip, 3.0, 2);
    let smoothed = smooth_clip(&dance.skeleton, &noisy, Space::Expmap, &gaussian(2.0));
    for clip in [&noisy, &smoothed] {
        let channels: Vec<f64> = clip.all_channels().iter().map(|&v| f64::from(v)).collect();
        let rebuilt = Clip::from_channels(&dance.skeleton, clip.frame_time_secs(), &channels)
            .expect("the layout is the skeleton's");
        for f in 0..clip.frame_count() {
            for (a, b) in clip
                .frame(f)
                .rotations
                .iter()
                .zip(rebuilt.frame(f).rotations)
            {
                // Channels are f32 degrees: ~1e-5° of rounding on angles up to ~720°.
                assert!(
                    angle_between(a.as_dquat(), b.as_dquat()) < 1e-5,
                    "frame {f}"
                );
            }
        }
    }
}
