//! One sequence of a blend space: a motion with its features (where it goes on the plane), its
//! foot contacts, its phase alignment and its root motion as velocities.
//!
//! * Features: **mean root speed** (horizontal path length of the root over the clip ÷ its
//!   duration, m/s) and **mean turn rate** (heading change over the clip ÷ its duration, °/s,
//!   positive = left, counter-clockwise seen from above, Y up). Heading is the yaw of the root's
//!   local +Z (the facing axis of CMU skeletons and of the built-in one) projected on the floor.
//! * Foot contacts ([`detect_contacts`]): a foot is planted when its lowest point (ankle, toe
//!   base, toe tip) is within [`CONTACT_HEIGHT_FRAC`] of the body height above the local floor
//!   (the lowest foot point within [`FLOOR_WINDOW_SECS`], since a capture's floor drifts)
//!   and moves slower than [`CONTACT_SPEED_FRAC`] body heights per second or
//!   [`CONTACT_SPEED_OF_PEAK`] of that foot's peak speed in the clip, whichever is larger; gaps
//!   shorter than [`MAX_CONTACT_GAP_SECS`] inside a contact are closed, then runs shorter than
//!   [`MIN_CONTACT_SECS`] are dropped. The relative speed test is there because
//!   planted feet are not always still: the built-in walks' stance feet slide at up to half the
//!   walking speed, far slower than their swing but far faster than a captured planted foot.
//! * Phase alignment ([`Alignment`]): a shared normalised phase φ ∈ [0, 1). When contacts give a
//!   left strike, a right strike and the next left strike ([`Sequence::gait_cycle`]), φ = 0 can
//!   be the left strike and φ = ½ the right one, linear in time between (the gait cycle warped
//!   onto the phase, so blended feet strike together). Otherwise φ is time ÷ duration over the
//!   whole clip. Which one a blend space uses is decided for all its sequences at once (see
//!   [`crate::anim::blend_space`]), so that two sequences are never aligned differently.
//! * Root motion: per frame, the root's ground velocity in its own heading frame and its yaw
//!   rate, so that blends add velocities, never absolute positions or headings.

use crate::anim::fk::world_positions;
use crate::mocap::{ChannelOrder, Clip, Motion, Skeleton};
use crate::rotation::euler::Axis;
use glam::{DQuat, DVec2, DVec3, Quat};

/// Contact height tolerance: fraction of [`Skeleton::body_height`] above the local floor. A
/// planted foot's lowest point rises by a few percent as it rolls from heel to toe, and real
/// floors undulate within the floor window. Tried on CMU 131_01: at 3% its first "gait cycle"
/// came out 2.7 s long (planted frames missed), at 5% and 8% 1.2 s, a human cycle; 8% also
/// finds cycles in more of the built-in walks. Swing feet rise 10–30% and fail the speed test.
pub const CONTACT_HEIGHT_FRAC: f64 = 0.08;

/// The floor at a frame is the lowest point of either foot within this many seconds either
/// side: a capture's floor is not flat (in CMU 131_01 planted feet sit anywhere from −1.5% to
/// +5% of the body height above the clip's lowest foot point), while within a gait cycle one
/// foot always touches it.
pub const FLOOR_WINDOW_SECS: f64 = 0.75;

/// Contact speed tolerance: body heights per second (≈ 0.35 m/s for a 1.7 m body).
pub const CONTACT_SPEED_FRAC: f64 = 0.2;

/// Contact speed tolerance relative to the foot's peak speed over the clip (swing feet move
/// 3–6 body heights per second at their fastest, planted ones a few percent of that).
pub const CONTACT_SPEED_OF_PEAK: f64 = 0.25;

/// Gaps shorter than this between two contact runs of one foot are closed (a planted foot that
/// rocks from heel to toe can flicker out of the tolerances for a frame or two).
pub const MAX_CONTACT_GAP_SECS: f64 = 0.05;

/// A gait cycle is accepted only if its two half-cycles (left strike to right strike, right
/// strike to next left strike) differ by at most this ratio; otherwise the clip is not a
/// regular gait and falls back to normalised time.
pub const MAX_HALF_CYCLE_RATIO: f64 = 1.5;

/// Contact runs shorter than this are noise (a swing foot grazing the floor), not steps; a
/// running stance lasts about 0.2 s.
pub const MIN_CONTACT_SECS: f64 = 0.1;

/// Mean root speed and turn rate of a clip: the two features that place it on the plane.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Features {
    /// Horizontal root path length ÷ duration, metres per second.
    pub mean_speed_mps: f64,
    /// Heading change ÷ duration, degrees per second, positive = turning left.
    pub turn_rate_deg_per_sec: f64,
}

/// How the shared phase maps to this sequence's time.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Alignment {
    /// Gait cycle from foot contacts: φ = 0 at `left_secs`, ½ at `right_secs`, 1 at
    /// `next_left_secs`, linear between.
    FootContacts {
        /// A left foot strike (contact onset).
        left_secs: f64,
        /// The first right strike after it.
        right_secs: f64,
        /// The next left strike.
        next_left_secs: f64,
    },
    /// φ = time ÷ `duration_secs` over the whole clip.
    NormalisedTime {
        /// The clip's duration.
        duration_secs: f64,
    },
}

impl Alignment {
    /// Seconds of one phase cycle (the time φ takes to run from 0 to 1 at the clip's speed).
    pub fn cycle_secs(&self) -> f64 {
        match *self {
            Alignment::FootContacts {
                left_secs,
                next_left_secs,
                ..
            } => next_left_secs - left_secs,
            Alignment::NormalisedTime { duration_secs } => duration_secs,
        }
    }

    /// The clip time at phase `phase` (wrapped into [0, 1)), and dt/dφ there.
    pub fn time_at(&self, phase: f64) -> (f64, f64) {
        let phase = if phase.is_finite() {
            phase.rem_euclid(1.0)
        } else {
            0.0
        };
        match *self {
            Alignment::FootContacts {
                left_secs,
                right_secs,
                next_left_secs,
            } => {
                if phase < 0.5 {
                    let rate = 2.0 * (right_secs - left_secs);
                    (left_secs + phase * rate, rate)
                } else {
                    let rate = 2.0 * (next_left_secs - right_secs);
                    (right_secs + (phase - 0.5) * rate, rate)
                }
            }
            Alignment::NormalisedTime { duration_secs } => (phase * duration_secs, duration_secs),
        }
    }

    /// A short description for readouts ("foot contacts" or "normalised time").
    pub fn name(&self) -> &'static str {
        match self {
            Alignment::FootContacts { .. } => "foot contacts",
            Alignment::NormalisedTime { .. } => "normalised time",
        }
    }
}

/// The points (indices into [`world_positions`]' output) whose lowest one is each foot's
/// contact point: ankle, toe base and toe tip where the skeleton has them.
#[derive(Clone, Debug, PartialEq)]
pub struct FootPoints {
    /// Left foot points.
    pub left: Vec<usize>,
    /// Right foot points.
    pub right: Vec<usize>,
}

impl FootPoints {
    /// Finds the feet by name: CMU/MotionBuilder (`LeftFoot`, `LeftToeBase`, `…_end`), CMU
    /// 3ds Max (`LeftAnkle`, `LeftToe`) or ASF (`lfoot`, `ltoes`). `None` if either foot is missing.
    pub fn find(skeleton: &Skeleton) -> Option<FootPoints> {
        let names = skeleton.point_names();
        let side = |ankle: [&str; 3], toe: [&str; 3]| -> Vec<usize> {
            let mut wanted: Vec<String> = ankle.iter().chain(&toe).map(|s| s.to_string()).collect();
            wanted.extend(toe.iter().map(|t| format!("{t}_end")));
            names
                .iter()
                .enumerate()
                .filter(|(_, n)| wanted.iter().any(|w| w == *n))
                .map(|(i, _)| i)
                .collect()
        };
        let left = side(
            ["LeftFoot", "lfoot", "LeftAnkle"],
            ["LeftToeBase", "ltoes", "LeftToe"],
        );
        let right = side(
            ["RightFoot", "rfoot", "RightAnkle"],
            ["RightToeBase", "rtoes", "RightToe"],
        );
        (!left.is_empty() && !right.is_empty()).then_some(FootPoints { left, right })
    }

    /// Per frame, each foot's lowest point (left, right) from world positions.
    pub fn lowest(&self, world: &[glam::Vec3]) -> [glam::Vec3; 2] {
        [&self.left, &self.right].map(|pts| {
            pts.iter()
                .map(|&i| world[i])
                .min_by(|a, b| a.y.total_cmp(&b.y))
                .unwrap_or_default()
        })
    }
}

/// Per-frame contact flags of one foot from its lowest point's track (skeleton units, frames
/// `dt_secs` apart), for a body `body_height` units tall, given the floor height per frame.
pub fn detect_contacts(
    track: &[glam::Vec3],
    floor: &[f64],
    body_height: f64,
    dt_secs: f64,
) -> Vec<bool> {
    let n = track.len();
    let speed = |f: usize| -> f64 {
        let (a, b) = (f.saturating_sub(1), (f + 1).min(n - 1));
        if a == b {
            return 0.0;
        }
        let d = (track[b] - track[a]).as_dvec3();
        DVec2::new(d.x, d.z).length() / ((b - a) as f64 * dt_secs)
    };
    let speeds: Vec<f64> = (0..n).map(speed).collect();
    let peak = speeds.iter().copied().fold(0.0, f64::max);
    let slow = (CONTACT_SPEED_FRAC * body_height).max(CONTACT_SPEED_OF_PEAK * peak);
    let mut flags: Vec<bool> = (0..n)
        .map(|f| {
            f64::from(track[f].y) <= floor[f] + CONTACT_HEIGHT_FRAC * body_height
                && speeds[f] <= slow
        })
        .collect();
    let max_gap = (MAX_CONTACT_GAP_SECS / dt_secs).ceil() as usize;
    for pair in runs(&flags).windows(2) {
        let gap_start = pair[0].0 + pair[0].1;
        if pair[1].0 - gap_start <= max_gap {
            flags[gap_start..pair[1].0].fill(true);
        }
    }
    let min_run = (MIN_CONTACT_SECS / dt_secs).ceil() as usize;
    for (start, len) in runs(&flags) {
        if len < min_run {
            flags[start..start + len].fill(false);
        }
    }
    flags
}

/// (start, length) of every run of `true`.
pub fn runs(flags: &[bool]) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let mut f = 0;
    while f < flags.len() {
        if flags[f] {
            let start = f;
            while f < flags.len() && flags[f] {
                f += 1;
            }
            out.push((start, f - start));
        } else {
            f += 1;
        }
    }
    out
}

/// A clip's duration, at least one frame time (so a one-frame clip has a non-zero cycle).
fn clip_duration_secs(clip: &Clip) -> f64 {
    f64::from(clip.duration_secs()).max(f64::from(clip.frame_time_secs()))
}

/// Frames a, b and the fraction between them for time `t_secs` (clamped to the clip).
pub(crate) fn frame_blend(clip: &Clip, t_secs: f64) -> (usize, usize, f64) {
    let last = clip.frame_count() - 1;
    let f = (t_secs / f64::from(clip.frame_time_secs())).clamp(0.0, last as f64);
    let a = (f.floor() as usize).min(last);
    (a, (a + 1).min(last), f - a as f64)
}

/// Heading (yaw about +Y, radians) of a root rotation: the angle of its local +Z on the floor,
/// atan2(x, z). `None` when +Z points (nearly, within 1e-6) straight up or down.
fn heading_of(root: DQuat) -> Option<f64> {
    let f = root * DVec3::Z;
    (f.x.hypot(f.z) > 1e-6).then(|| f.x.atan2(f.z))
}

/// A rotation about +Y by `heading` radians: the heading frame.
pub fn heading_frame(heading: f64) -> DQuat {
    DQuat::from_rotation_y(heading)
}

/// A motion prepared for blending.
#[derive(Clone, Debug)]
pub struct Sequence {
    /// Display name.
    pub name: String,
    /// Skeleton and frames.
    pub motion: Motion,
    /// Metres per skeleton length unit (for m/s features and cm of foot sliding).
    pub metres_per_unit: f64,
    /// Where it sits on the plane, before scaling.
    pub features: Features,
    /// The gait cycle found from foot contacts, if any.
    pub gait_cycle: Option<Alignment>,
    /// How the shared phase maps to its time (set by the blend space).
    pub alignment: Alignment,
    /// Per frame: heading (radians, unwrapped, continuous).
    heading: Vec<f64>,
    /// Per frame: root ground velocity in the heading frame (x sideways, y forward), units/s.
    ground_velocity: Vec<DVec2>,
    /// Per frame: heading rate, radians per second.
    yaw_rate: Vec<f64>,
}

/// The root-motion state of a sequence at one time, from its per-frame tracks.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RootState {
    /// Heading, radians.
    pub heading: f64,
    /// Ground velocity in the heading frame (x sideways, y forward), units per second.
    pub ground_velocity: DVec2,
    /// Heading rate, radians per second.
    pub yaw_rate: f64,
}

impl Sequence {
    /// Prepares `motion`: features, contacts and gait cycle, root tracks; aligned by normalised
    /// time until a blend space decides otherwise. `metres_per_unit` must
    /// be finite and positive (else it is taken as 1).
    pub fn new(name: impl Into<String>, motion: Motion, metres_per_unit: f64) -> Sequence {
        let metres_per_unit = if metres_per_unit.is_finite() && metres_per_unit > 0.0 {
            metres_per_unit
        } else {
            1.0
        };
        let clip = &motion.clip;
        let n = clip.frame_count();
        let dt = f64::from(clip.frame_time_secs());
        let mut heading = Vec::with_capacity(n);
        for f in 0..n {
            let q = clip.frame(f).rotations[0].as_dquat();
            let prev = heading.last().copied();
            let h = heading_of(q).unwrap_or(prev.unwrap_or(0.0));
            // Unwrap: the whole turn nearest the previous frame's heading.
            let h = match prev {
                Some(p) => h + ((p - h) / std::f64::consts::TAU).round() * std::f64::consts::TAU,
                None => h,
            };
            heading.push(h);
        }
        let ground = |f: usize| {
            let t = clip.root_translation(f).as_dvec3();
            DVec2::new(t.x, t.z)
        };
        let diff = |f: usize| -> (f64, DVec2, f64) {
            let (a, b) = (f.saturating_sub(1), (f + 1).min(n - 1));
            let span = (b - a).max(1) as f64 * dt;
            (span, ground(b) - ground(a), heading[b] - heading[a])
        };
        let mut ground_velocity = Vec::with_capacity(n);
        let mut yaw_rate = Vec::with_capacity(n);
        for (f, &h) in heading.iter().enumerate() {
            let (span, d, dh) = diff(f);
            let local = heading_frame(h).inverse() * DVec3::new(d.x, 0.0, d.y);
            ground_velocity.push(DVec2::new(local.x, local.z) / span);
            yaw_rate.push(dh / span);
        }
        let duration = clip_duration_secs(clip);
        let path: f64 = (1..n).map(|f| ground(f).distance(ground(f - 1))).sum();
        let features = Features {
            mean_speed_mps: path / duration * metres_per_unit,
            turn_rate_deg_per_sec: (heading[n - 1] - heading[0]).to_degrees() / duration,
        };
        let gait_cycle = gait_cycle(&motion);
        let alignment = Alignment::NormalisedTime {
            duration_secs: duration,
        };
        Sequence {
            name: name.into(),
            motion,
            metres_per_unit,
            features,
            gait_cycle,
            alignment,
            heading,
            ground_velocity,
            yaw_rate,
        }
    }

    /// Alignment by normalised time over the whole clip.
    pub fn normalised_time(&self) -> Alignment {
        Alignment::NormalisedTime {
            duration_secs: clip_duration_secs(&self.motion.clip),
        }
    }

    /// Root heading, ground velocity and yaw rate at clip time `t_secs` (linear between
    /// frames, clamped to the clip).
    pub fn root_state(&self, t_secs: f64) -> RootState {
        let (a, b, w) = frame_blend(&self.motion.clip, t_secs);
        RootState {
            heading: self.heading[a] + (self.heading[b] - self.heading[a]) * w,
            ground_velocity: self.ground_velocity[a].lerp(self.ground_velocity[b], w),
            yaw_rate: self.yaw_rate[a] + (self.yaw_rate[b] - self.yaw_rate[a]) * w,
        }
    }

    /// Per-frame contact flags of the left and right foot (`None` if the feet are not found).
    pub fn contacts(&self) -> Option<[Vec<bool>; 2]> {
        contacts_of(&self.motion)
    }

    /// The same sequence with its rotation channels rewritten the way a BVH converter stores
    /// them (see [`exported_channels`]); rotations, features and alignment are unchanged.
    pub fn with_exported_channels(&self) -> Result<Sequence, crate::mocap::ClipError> {
        Ok(Sequence {
            motion: exported_channels(&self.motion)?,
            ..self.clone()
        })
    }
}

/// Per-frame contact flags (left, right) of a motion, `None` if its feet are not found.
pub fn contacts_of(motion: &Motion) -> Option<[Vec<bool>; 2]> {
    let feet = FootPoints::find(&motion.skeleton)?;
    let clip = &motion.clip;
    let tracks: Vec<[glam::Vec3; 2]> = (0..clip.frame_count())
        .map(|f| feet.lowest(&world_positions(&motion.skeleton, clip.frame(f))))
        .collect();
    Some(contacts_from_tracks(
        &tracks,
        f64::from(motion.skeleton.body_height()),
        f64::from(clip.frame_time_secs()),
    ))
}

/// Contact flags of both feet from their lowest points per frame.
pub fn contacts_from_tracks(
    tracks: &[[glam::Vec3; 2]],
    body_height: f64,
    dt_secs: f64,
) -> [Vec<bool>; 2] {
    let lowest: Vec<f64> = tracks
        .iter()
        .map(|t| f64::from(t[0].y.min(t[1].y)))
        .collect();
    let w = (FLOOR_WINDOW_SECS / dt_secs).round() as usize;
    let n = lowest.len();
    let floor: Vec<f64> = (0..n)
        .map(|f| {
            lowest[f.saturating_sub(w)..(f + w + 1).min(n)]
                .iter()
                .copied()
                .fold(f64::INFINITY, f64::min)
        })
        .collect();
    [0, 1].map(|side| {
        let track: Vec<glam::Vec3> = tracks.iter().map(|t| t[side]).collect();
        detect_contacts(&track, &floor, body_height, dt_secs)
    })
}

/// The first complete gait cycle: a left strike, the first right strike after it, the next
/// left strike after that, with half-cycles within [`MAX_HALF_CYCLE_RATIO`] of each other. A strike is the first frame of a contact run that does not start
/// at frame 0 (there its onset is not seen).
fn gait_cycle(motion: &Motion) -> Option<Alignment> {
    let [left, right] = contacts_of(motion)?;
    let dt = f64::from(motion.clip.frame_time_secs());
    let strikes = |flags: &[bool]| -> Vec<usize> {
        runs(flags)
            .into_iter()
            .map(|(s, _)| s)
            .filter(|&s| s > 0)
            .collect()
    };
    let (l, r) = (strikes(&left), strikes(&right));
    l.windows(2).find_map(|w| {
        let right_strike = r.iter().find(|&&s| s > w[0] && s < w[1])?;
        let (first, second) = ((right_strike - w[0]) as f64, (w[1] - right_strike) as f64);
        if first.max(second) > MAX_HALF_CYCLE_RATIO * first.min(second) {
            return None;
        }
        Some(Alignment::FootContacts {
            left_secs: w[0] as f64 * dt,
            right_secs: *right_strike as f64 * dt,
            next_left_secs: w[1] as f64 * dt,
        })
    })
}

/// The motion with every joint's rotation channels re-derived from its rotations the way
/// converters such as the CMU BVH conversion store them: extracted per frame in the joint's
/// channel order with the middle angle in [−90°, 90°] (scipy's ranges), then only shifted by
/// whole turns to stay near the previous frame. A heading past ±90° thus shows up as the first
/// and third channels jumping by ~180° (the real `cmu_01_01_jumps.bvh` does this when the
/// subject turns round), while every rotation stays the same. Needs BVH-style channels with
/// three distinct rotation axes per joint; other joints keep their channels.
pub fn exported_channels(motion: &Motion) -> Result<Motion, crate::mocap::ClipError> {
    let skeleton = &motion.skeleton;
    let clip = &motion.clip;
    if skeleton.channel_order != ChannelOrder::Intrinsic {
        return Err(crate::mocap::ClipError::Shape(
            crate::mocap::text::TEXT.exported_intrinsic,
        ));
    }
    let starts = skeleton.channel_starts();
    let mut channels: Vec<f64> = clip.all_channels().iter().map(|&c| f64::from(c)).collect();
    let width = clip.channel_count();
    for (j, joint) in skeleton.joints.iter().enumerate() {
        let rotation_slots: Vec<(usize, Axis)> = joint
            .channels
            .iter()
            .enumerate()
            .filter_map(|(k, c)| match c {
                crate::mocap::Channel::Rotation(axis) => Some((starts[j] + k, *axis)),
                crate::mocap::Channel::Position(_) => None,
            })
            .collect();
        let axes: Vec<Axis> = rotation_slots.iter().map(|s| s.1).collect();
        let [a, b, c] = axes[..] else { continue };
        if a == b || b == c || a == c {
            continue;
        }
        let convention = skeleton.joint_convention(j);
        let mut previous: Option<DVec3> = None;
        for f in 0..clip.frame_count() {
            let q: Quat = clip.frame(f).rotations[j];
            let mut angles = convention.extract(q.as_dquat()).angles * 180.0 / std::f64::consts::PI;
            if let Some(p) = previous {
                for k in 0..3 {
                    angles[k] += ((p[k] - angles[k]) / 360.0).round() * 360.0;
                }
            }
            previous = Some(angles);
            for (k, (slot, _)) in rotation_slots.iter().enumerate() {
                channels[f * width + slot] = angles[k];
            }
        }
    }
    Ok(Motion {
        skeleton: skeleton.clone(),
        clip: Clip::from_channels(skeleton, clip.frame_time_secs(), &channels)?,
    })
}
