//! The talk's blend space: animation sequences laid out on a 2D plane and blended at a point.
//!
//! Each [`Sequence`] is a point on the plane, placed from its [`Features`]: x = mean root speed
//! ÷ [`PlaneAxes::speed_mps_per_unit`], y = mean turn rate ÷ [`PlaneAxes::turn_deg_per_sec_per_unit`],
//! the scales being the largest |feature| over the sequences, so the layout spans about
//! [−1, 1] on each axis (the weight schemes measure distances, so the axes must be comparable).
//! Points can then be moved ([`BlendSpace::move_point`]).
//!
//! Per frame a UI asks for [`BlendSpace::weights`] at the blend point (one of the
//! [`WeightScheme`]s), then [`Playback::advance`] (or [`BlendSpace::sample`] at a phase) with
//! one of the [`PoseBlend`] methods. All sequences play on a shared normalised phase (see
//! [`Alignment`]); the phase runs at 1 ÷ Σ wᵢTᵢ per second (Tᵢ: each sequence's cycle).
//!
//! Alignment: by foot contacts when *every* sequence has a detected regular gait cycle
//! ([`Sequence::gait_cycle`]), else by normalised time for all. Mixed alignment would put
//! feet out of step. The built-in set includes the dance and the jump (no gait cycle), and on
//! the built-in walks contact detection is not robust (their stance feet slide 20–65 cm per
//! contact and the swing foot grazes the floor mid-swing, so only some walks yield a regular
//! cycle); they are authored to start at the same gait phase and hold exactly two cycles, so
//! normalised time aligns them exactly. Captured walks (planted feet) align by contacts.
//!
//! Pose blending, per joint, on local rotations where the root's rotation is taken relative to
//! its own heading frame (so that sequences facing different ways, or turning, blend their
//! *body* rotation only):
//! - [`PoseBlend::Nlerp`]: normalised weighted quaternion sum ([`weighted_nlerp`]);
//! - [`PoseBlend::LogSpace`]: the talk's q_r·exp(Σ aᵢ log(q_r⁻¹qᵢ)) with q_r the heaviest
//!   sequence's rotation ([`log_space_mean`]). Exact for two inputs; with three or more the
//!   result depends slightly on q_r, so it steps when the heaviest sequence changes (measured
//!   on the built-in space: at most 0.55° with the dance and jump involved, 0.003° among the
//!   walks);
//! - [`PoseBlend::Karcher`]: the geodesic mean ([`karcher_mean`]), the reference for readouts;
//! - [`PoseBlend::NaiveEuler`]: the baseline, a linear blend of each joint's raw Euler channels
//!   as stored in the clip, the way a curve editor would mix them. For the root, the blended
//!   channels give an absolute rotation from which the blended heading Σ wᵢhᵢ is removed.
//!
//! Root motion is blended as velocities *per unit phase*: ground displacement (in the heading
//! frame) and heading change per unit phase are weighted sums over the sequences, then
//! integrated with the phase rate. Per unit phase rather than per second because a planted
//! foot moves back relative to the root by exactly the root's own displacement per phase in
//! every phase-aligned sequence; blending the same quantity keeps blended feet nearly planted.
//! The root height is blended as a value.
//!
//! Where the parts live: the weight schemes are in
//! `blend_weights.rs` and the per-sequence analysis (features, contacts, alignment) in
//! `blend_sequence.rs`; this file ties them together.

pub use crate::anim::blend_sequence::{Alignment, Features, RootState, Sequence};
pub use crate::anim::blend_weights::{Layout, LayoutError, WeightGrid, WeightScheme};

use crate::anim::blend_sequence::{
    FootPoints, contacts_from_tracks, frame_blend, heading_frame, runs,
};
use crate::anim::fk::world_positions;
use crate::mocap::{ChannelOrder, Clip, Pose, Wrap, procedural};
use crate::rotation::average::{AverageError, karcher_mean, log_space_mean, weighted_nlerp};
use crate::rotation::quat::angle_between;
use glam::{DQuat, DVec2, DVec3, Vec3};

crate::text::table! {
    /// The pose-blend methods' names and why a blend could not be made, in both languages.
    pub TEXT: Strings {
        nlerp: "quaternion sum (nlerp)", "クォータニオンの和 (nlerp)";
        log_space: "quaternion + expmap (talk)", "クォータニオン + expmap (講演)";
        karcher: "Karcher mean", "Karcher 平均";
        naive_euler: "naive Euler channels", "オイラー角チャンネルの単純ブレンド";
        no_sequences: "a blend space needs at least one sequence", "ブレンドスペースには 1 つ以上のシーケンスが必要です";
        skeleton_mismatch: "sequence {name} has a different skeleton from the first sequence",
            "シーケンス {name} のスケルトンが最初のシーケンスと違います";
        weight_count: "{got} weights for {expected} sequences", "シーケンス {expected} 個に重みが {got} 個です";
        no_such: "no sequence {index}", "シーケンス {index} はありません";
        no_gait: "sequence {name} has no gait cycle from foot contacts",
            "シーケンス {name} には足の接地から求めた歩行周期がありません";
        no_euler: "the naive Euler blend needs BVH-style channels",
            "オイラー角の単純なブレンドには BVH 形式のチャンネルが必要です";
    }
}

/// Why a blend could not be made.
#[derive(Debug, PartialEq)]
pub enum BlendError {
    /// The points do not make a layout.
    Layout(LayoutError),
    /// A rotation average failed (bad weights).
    Average(AverageError),
    /// No sequences were given.
    NoSequences,
    /// A sequence's skeleton differs from the first one's (joint names or count).
    SkeletonMismatch {
        /// The sequence.
        name: String,
    },
    /// The weight vector's length is not the number of sequences.
    WeightCount {
        /// Number of sequences.
        expected: usize,
        /// Number of weights given.
        got: usize,
    },
    /// A point index is out of range.
    NoSuchSequence(usize),
    /// Foot-contact alignment was asked for but this sequence has no gait cycle.
    NoGaitCycle {
        /// The sequence.
        name: String,
    },
    /// The naive Euler baseline needs BVH-style channels (ASF/AMC rotations are conjugated by
    /// the bone axis, so their raw channels are not a joint's Euler angles).
    NoEulerChannels,
}

impl BlendError {
    /// What went wrong, in either language.
    pub fn message(&self) -> crate::text::Message {
        match self {
            BlendError::Layout(e) => e.message(),
            BlendError::Average(e) => e.message(),
            BlendError::NoSequences => TEXT.no_sequences.msg(),
            BlendError::SkeletonMismatch { name } => TEXT
                .skeleton_mismatch
                .msg()
                .with("name", format!("{name:?}")),
            BlendError::WeightCount { expected, got } => TEXT
                .weight_count
                .msg()
                .with("expected", expected)
                .with("got", got),
            BlendError::NoSuchSequence(i) => TEXT.no_such.msg().with("index", i),
            BlendError::NoGaitCycle { name } => {
                TEXT.no_gait.msg().with("name", format!("{name:?}"))
            }
            BlendError::NoEulerChannels => TEXT.no_euler.msg(),
        }
    }
}

crate::text::error!(BlendError);

impl From<LayoutError> for BlendError {
    fn from(e: LayoutError) -> Self {
        BlendError::Layout(e)
    }
}

impl From<AverageError> for BlendError {
    fn from(e: AverageError) -> Self {
        BlendError::Average(e)
    }
}

/// How joint rotations are blended.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum PoseBlend {
    /// Normalised weighted quaternion sum.
    Nlerp,
    /// The talk's quaternion + expmap form about the heaviest sequence.
    LogSpace,
    /// The Karcher (geodesic) mean.
    Karcher,
    /// Linear blend of raw Euler channels: the naive baseline.
    NaiveEuler,
}

impl PoseBlend {
    /// Every method, in the order a UI lists them.
    pub const ALL: [PoseBlend; 4] = [
        PoseBlend::Nlerp,
        PoseBlend::LogSpace,
        PoseBlend::Karcher,
        PoseBlend::NaiveEuler,
    ];

    /// A short label for menus, in both languages.
    pub fn label(self) -> crate::text::Tr {
        match self {
            PoseBlend::Nlerp => TEXT.nlerp,
            PoseBlend::LogSpace => TEXT.log_space,
            PoseBlend::Karcher => TEXT.karcher,
            PoseBlend::NaiveEuler => TEXT.naive_euler,
        }
    }
}

/// What the plane's axes mean, for axis labels: a plane coordinate times the scale is the
/// feature value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlaneAxes {
    /// Metres per second of mean root speed per plane unit along x.
    pub speed_mps_per_unit: f64,
    /// Degrees per second of mean turn rate per plane unit along y.
    pub turn_deg_per_sec_per_unit: f64,
}

impl PlaneAxes {
    /// Label of the x axis.
    pub const X_LABEL: &'static str = "mean root speed (m/s)";
    /// Label of the y axis.
    pub const Y_LABEL: &'static str = "mean turn rate (°/s, + = left)";

    /// The plane point of a sequence with these features.
    pub fn point_of(&self, f: Features) -> DVec2 {
        DVec2::new(
            f.mean_speed_mps / self.speed_mps_per_unit,
            f.turn_rate_deg_per_sec / self.turn_deg_per_sec_per_unit,
        )
    }

    /// The features a plane point stands for.
    pub fn features_at(&self, p: DVec2) -> Features {
        Features {
            mean_speed_mps: p.x * self.speed_mps_per_unit,
            turn_rate_deg_per_sec: p.y * self.turn_deg_per_sec_per_unit,
        }
    }
}

/// A blended pose at one phase, with the root motion to integrate.
#[derive(Clone, Debug, PartialEq)]
pub struct BlendedPose {
    /// Local pose. The root's rotation is relative to its heading frame and its translation is
    /// (0, height, 0); [`Playback`] puts it in the world.
    pub pose: Pose,
    /// Ground displacement per unit phase in the heading frame (x sideways, y forward), units.
    pub ground_per_phase: DVec2,
    /// Heading change per unit phase, radians.
    pub yaw_per_phase: f64,
    /// Seconds per phase cycle, Σ wᵢTᵢ.
    pub cycle_secs: f64,
}

/// One method's distance from the Karcher mean at a blend: the readout that shows how far the
/// cheap forms (and the naive one) stray.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MethodDeviation {
    /// The method.
    pub method: PoseBlend,
    /// Largest angle over joints between the method's rotation and the Karcher mean, degrees.
    pub max_deg: f64,
    /// The joint where it is largest.
    pub joint: usize,
}

/// Foot sliding of a blend over one phase cycle: how far planted feet travel on the floor.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FootSliding {
    /// Contacts seen (both feet).
    pub contacts: usize,
    /// Mean horizontal travel of the foot's lowest point during a contact, centimetres.
    pub mean_cm_per_contact: f64,
    /// Largest travel during one contact, centimetres.
    pub max_cm_per_contact: f64,
}

/// Sequences on a plane, ready to blend.
pub struct BlendSpace {
    sequences: Vec<Sequence>,
    axes: PlaneAxes,
    layout: Layout,
    euler_ok: bool,
    feet: Option<FootPoints>,
}

/// Phases of one cycle the blend-space demo samples for its F-curves and cycle readouts.
pub const CYCLE_SAMPLES: usize = 48;

/// Speeds (m/s) of the built-in walk family.
pub const BUILTIN_WALK_SPEEDS_MPS: [f32; 3] = [0.7, 1.4, 2.1];

/// Turn rates (°/s) of the built-in walk family.
pub const BUILTIN_WALK_TURNS_DEG_PER_SEC: [f32; 3] = [-60.0, 0.0, 60.0];

/// The built-in walk family ([`procedural::walk`] at every speed × turn rate given) as
/// sequences, named like "walk 1.4 m/s +60°/s".
pub fn walk_family(speeds_mps: &[f32], turns_deg_per_sec: &[f32]) -> Vec<Sequence> {
    speeds_mps
        .iter()
        .flat_map(|&v| turns_deg_per_sec.iter().map(move |&w| walk_sequence(v, w)))
        .collect()
}

/// One built-in walk ([`procedural::walk`]) as a sequence named "walk 1.4 m/s +60°/s".
pub fn walk_sequence(speed_mps: f32, turn_deg_per_sec: f32) -> Sequence {
    Sequence::new(
        format!("walk {speed_mps:.1} m/s {turn_deg_per_sec:+.0}°/s"),
        procedural::walk(speed_mps, turn_deg_per_sec),
        f64::from(procedural::UNIT_METRES),
    )
}

/// The default sequences: the built-in walk family ([`BUILTIN_WALK_SPEEDS_MPS`] ×
/// [`BUILTIN_WALK_TURNS_DEG_PER_SEC`]), then the dance and the jump.
pub fn builtin_sequences() -> Vec<Sequence> {
    let unit = f64::from(procedural::UNIT_METRES);
    let mut out = walk_family(&BUILTIN_WALK_SPEEDS_MPS, &BUILTIN_WALK_TURNS_DEG_PER_SEC);
    out.push(Sequence::new("dance", procedural::dance(), unit));
    out.push(Sequence::new("jump", procedural::jump(), unit));
    out
}

/// A turning pair on which the naive Euler blend fails: walks at 1.0 m/s turning left at
/// 90°/s and at 1.4 m/s turning left at 150°/s, with channels as a BVH converter stores them
/// ([`Sequence::with_exported_channels`]): over the gait cycle one heading passes 90° before
/// the other, so their stored root channels are ~180° apart on two axes while the rotations
/// are tens of degrees apart.
pub fn turning_pair() -> Result<Vec<Sequence>, crate::mocap::ClipError> {
    [walk_sequence(1.0, 90.0), walk_sequence(1.4, 150.0)]
        .iter()
        .map(Sequence::with_exported_channels)
        .collect()
}

/// Aligns every sequence by its gait cycle (`by_contacts`, where it has one) or by normalised
/// time.
fn align(sequences: &mut [Sequence], by_contacts: bool) {
    for s in sequences {
        s.alignment = match (by_contacts, s.gait_cycle) {
            (true, Some(cycle)) => cycle,
            _ => s.normalised_time(),
        };
    }
}

/// Everything gathered from the active sequences at one phase.
struct Inputs {
    /// (sequence index, normalised weight) of the sequences with weight > 0.
    active: Vec<(usize, f64)>,
    /// Their local poses, root rotation heading-relative.
    poses: Vec<Pose>,
    /// Their root states at the sampled times.
    roots: Vec<RootState>,
    /// Their clip times, seconds.
    times: Vec<f64>,
}

impl BlendSpace {
    /// Places `sequences` by their features and builds the layout. Errors: no sequences,
    /// skeletons that differ, two sequences with (nearly) the same features.
    pub fn new(mut sequences: Vec<Sequence>) -> Result<BlendSpace, BlendError> {
        let first = sequences.first().ok_or(BlendError::NoSequences)?;
        let names = |s: &Sequence| -> Vec<String> {
            s.motion
                .skeleton
                .joints
                .iter()
                .map(|j| j.name.clone())
                .collect()
        };
        let reference = names(first);
        let feet = FootPoints::find(&first.motion.skeleton);
        if let Some(bad) = sequences.iter().find(|s| names(s) != reference) {
            return Err(BlendError::SkeletonMismatch {
                name: bad.name.clone(),
            });
        }
        let scale = |f: fn(&Features) -> f64| {
            let m = sequences
                .iter()
                .map(|s| f(&s.features).abs())
                .fold(0.0, f64::max);
            if m > 0.0 && m.is_finite() { m } else { 1.0 }
        };
        let axes = PlaneAxes {
            speed_mps_per_unit: scale(|f| f.mean_speed_mps),
            turn_deg_per_sec_per_unit: scale(|f| f.turn_rate_deg_per_sec),
        };
        let by_contacts = sequences.iter().all(|s| s.gait_cycle.is_some());
        align(&mut sequences, by_contacts);
        let points = sequences
            .iter()
            .map(|s| axes.point_of(s.features))
            .collect();
        let layout = Layout::new(points)?;
        let euler_ok = sequences
            .iter()
            .all(|s| s.motion.skeleton.channel_order == ChannelOrder::Intrinsic);
        Ok(BlendSpace {
            sequences,
            axes,
            layout,
            euler_ok,
            feet,
        })
    }

    /// True when the sequences are aligned by foot contacts, false for normalised time.
    pub fn aligned_by_contacts(&self) -> bool {
        self.sequences
            .iter()
            .all(|s| matches!(s.alignment, Alignment::FootContacts { .. }))
    }

    /// Switches every sequence to foot-contact alignment (`true`; refused with
    /// [`BlendError::NoGaitCycle`] naming a sequence that has none) or to normalised time
    /// (`false`, always possible), e.g. for a UI toggle that shows what alignment buys.
    pub fn set_aligned_by_contacts(&mut self, by_contacts: bool) -> Result<(), BlendError> {
        if let Some(s) = self
            .sequences
            .iter()
            .find(|s| by_contacts && s.gait_cycle.is_none())
        {
            return Err(BlendError::NoGaitCycle {
                name: s.name.clone(),
            });
        }
        align(&mut self.sequences, by_contacts);
        Ok(())
    }

    /// The built-in sequences ([`builtin_sequences`]) on their feature-placed plane.
    pub fn builtin() -> Result<BlendSpace, BlendError> {
        BlendSpace::new(builtin_sequences())
    }

    /// The sequences, in point order.
    pub fn sequences(&self) -> &[Sequence] {
        &self.sequences
    }

    /// The layout (points, hull, triangles) and its weight schemes.
    pub fn layout(&self) -> &Layout {
        &self.layout
    }

    /// What the axes mean.
    pub fn axes(&self) -> PlaneAxes {
        self.axes
    }

    /// Moves sequence `index`'s point to `p` (plane units). On error (out of range, not
    /// finite, onto another point) the layout is left as it was.
    pub fn move_point(&mut self, index: usize, p: DVec2) -> Result<(), BlendError> {
        let mut points = self.layout.points().to_vec();
        *points
            .get_mut(index)
            .ok_or(BlendError::NoSuchSequence(index))? = p;
        self.layout = Layout::new(points)?;
        Ok(())
    }

    /// Weights of every sequence at plane point `p`.
    pub fn weights(&self, scheme: WeightScheme, p: DVec2) -> Vec<f64> {
        self.layout.weights(scheme, p)
    }

    /// Seconds per phase cycle at `weights`: Σ wᵢTᵢ with the weights normalised.
    pub fn cycle_secs(&self, weights: &[f64]) -> Result<f64, BlendError> {
        Ok(self
            .normalised(weights)?
            .iter()
            .map(|&(i, w)| self.sequences[i].alignment.cycle_secs() * w)
            .sum())
    }

    /// (index, normalised weight) of the sequences with weight > 0, after checking the
    /// weights.
    fn normalised(&self, weights: &[f64]) -> Result<Vec<(usize, f64)>, BlendError> {
        if weights.len() != self.sequences.len() {
            return Err(BlendError::WeightCount {
                expected: self.sequences.len(),
                got: weights.len(),
            });
        }
        if weights.iter().any(|w| !w.is_finite() || *w < 0.0) {
            return Err(AverageError::BadWeights.into());
        }
        let total: f64 = weights.iter().sum();
        if total <= 0.0 {
            return Err(AverageError::BadWeights.into());
        }
        Ok(weights
            .iter()
            .enumerate()
            .filter(|(_, w)| **w > 0.0)
            .map(|(i, w)| (i, w / total))
            .collect())
    }

    fn gather(&self, weights: &[f64], phase: f64) -> Result<Inputs, BlendError> {
        let active = self.normalised(weights)?;
        let mut inputs = Inputs {
            active: Vec::with_capacity(active.len()),
            poses: Vec::new(),
            roots: Vec::new(),
            times: Vec::new(),
        };
        for (i, w) in active {
            let s = &self.sequences[i];
            let (t, _) = s.alignment.time_at(phase);
            let root = s.root_state(t);
            let mut pose = s.motion.clip.sample(t as f32, Wrap::Clamp);
            pose.rotations[0] =
                (heading_frame(root.heading).inverse() * pose.rotations[0].as_dquat()).as_quat();
            inputs.active.push((i, w));
            inputs.poses.push(pose);
            inputs.roots.push(root);
            inputs.times.push(t);
        }
        Ok(inputs)
    }

    /// Per joint, the blended local rotation by `method`.
    fn blend_rotations(
        &self,
        inputs: &Inputs,
        method: PoseBlend,
    ) -> Result<Vec<DQuat>, BlendError> {
        if method == PoseBlend::NaiveEuler {
            return self.naive_euler_rotations(inputs);
        }
        let ws: Vec<f64> = inputs.active.iter().map(|a| a.1).collect();
        let heaviest = ws
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.total_cmp(b.1))
            .map_or(0, |(k, _)| k);
        let joints = inputs.poses[0].rotations.len();
        let mut qs = Vec::with_capacity(ws.len());
        (0..joints)
            .map(|j| {
                qs.clear();
                qs.extend(inputs.poses.iter().map(|p| p.rotations[j].as_dquat()));
                Ok(match method {
                    PoseBlend::Nlerp => weighted_nlerp(&qs, &ws)?,
                    PoseBlend::LogSpace => log_space_mean(qs[heaviest], &qs, &ws)?,
                    _ => karcher_mean(&qs, &ws)?.mean,
                })
            })
            .collect()
    }

    /// Linear blend of the raw channels (sampled at each sequence's time, linear between
    /// frames), rebuilt per joint as the file's channels would be.
    fn naive_euler_rotations(&self, inputs: &Inputs) -> Result<Vec<DQuat>, BlendError> {
        if !self.euler_ok {
            return Err(BlendError::NoEulerChannels);
        }
        let skeleton = &self.sequences[0].motion.skeleton;
        let mut mixed = vec![0.0f64; skeleton.channel_count()];
        let mut heading = 0.0;
        for (k, &(i, w)) in inputs.active.iter().enumerate() {
            let clip = &self.sequences[i].motion.clip;
            let (a, b, u) = frame_blend(clip, inputs.times[k]);
            for (m, (x, y)) in mixed
                .iter_mut()
                .zip(clip.channels(a).iter().zip(clip.channels(b)))
            {
                *m += w * (f64::from(*x) + (f64::from(*y) - f64::from(*x)) * u);
            }
            heading += w * inputs.roots[k].heading;
        }
        // A one-frame clip from the mixed channels rebuilds each joint's rotation exactly as a
        // file's channels are read. The channel count matches the skeleton by construction and
        // euler_ok guarantees BVH-style channels, so this only fails on a broken invariant.
        let frame =
            Clip::from_channels(skeleton, 1.0, &mixed).map_err(|_| BlendError::NoEulerChannels)?;
        let mut out: Vec<DQuat> = frame
            .frame(0)
            .rotations
            .iter()
            .map(|q| q.as_dquat())
            .collect();
        out[0] = heading_frame(heading).inverse() * out[0];
        Ok(out)
    }

    /// The blended pose at `phase` with `weights` (one per sequence, non-negative, not all
    /// zero; normalised here) by `method`.
    pub fn sample(
        &self,
        weights: &[f64],
        phase: f64,
        method: PoseBlend,
    ) -> Result<BlendedPose, BlendError> {
        let inputs = self.gather(weights, phase)?;
        let rotations = self.blend_rotations(&inputs, method)?;
        let mut translations = vec![Vec3::ZERO; rotations.len()];
        for (k, &(_, w)) in inputs.active.iter().enumerate() {
            for (t, p) in translations.iter_mut().zip(&inputs.poses[k].translations) {
                *t += *p * w as f32;
            }
        }
        let (ground_per_phase, yaw_per_phase) = self.root_motion(weights, phase)?;
        translations[0].x = 0.0;
        translations[0].z = 0.0;
        Ok(BlendedPose {
            pose: Pose {
                translations,
                rotations: rotations.iter().map(|q| q.as_quat()).collect(),
            },
            ground_per_phase,
            yaw_per_phase,
            cycle_secs: self.cycle_secs(weights)?,
        })
    }

    /// The blended root motion at `phase`: ground displacement per unit phase in the heading
    /// frame (x sideways, y forward, units) and heading change per unit phase (radians), i.e.
    /// Σ wᵢ·vᵢ·(dt/dφ)ᵢ over the sequences. Cheap (no joint blending), for integrators.
    pub fn root_motion(&self, weights: &[f64], phase: f64) -> Result<(DVec2, f64), BlendError> {
        let mut ground = DVec2::ZERO;
        let mut yaw = 0.0;
        for (i, w) in self.normalised(weights)? {
            let s = &self.sequences[i];
            let (t, rate) = s.alignment.time_at(phase);
            let root = s.root_state(t);
            ground += root.ground_velocity * rate * w;
            yaw += root.yaw_rate * rate * w;
        }
        Ok((ground, yaw))
    }

    /// Each cheap method's largest per-joint deviation from the Karcher mean at this blend
    /// (nlerp, quaternion + expmap, naive Euler; the last is skipped where the channels are
    /// not BVH-style).
    pub fn deviations(
        &self,
        weights: &[f64],
        phase: f64,
    ) -> Result<Vec<MethodDeviation>, BlendError> {
        let inputs = self.gather(weights, phase)?;
        let karcher = self.blend_rotations(&inputs, PoseBlend::Karcher)?;
        let mut out = Vec::with_capacity(3);
        for method in [PoseBlend::Nlerp, PoseBlend::LogSpace, PoseBlend::NaiveEuler] {
            if method == PoseBlend::NaiveEuler && !self.euler_ok {
                continue;
            }
            let qs = self.blend_rotations(&inputs, method)?;
            let (joint, max_deg) = qs
                .iter()
                .zip(&karcher)
                .map(|(a, b)| angle_between(*a, *b).to_degrees())
                .enumerate()
                .fold(
                    (0, 0.0),
                    |best, (j, d)| if d > best.1 { (j, d) } else { best },
                );
            out.push(MethodDeviation {
                method,
                max_deg,
                joint,
            });
        }
        Ok(out)
    }

    /// Per cheap method, the largest [`BlendSpace::deviations`] over `samples` phases of one
    /// cycle at `weights` (phases k/samples, k < samples): the blend-space demo's "cycle max"
    /// readouts and the sequence-blending claim of `kaiten claims`. Phases that cannot be
    /// blended are skipped.
    pub fn cycle_max_deviations(&self, weights: &[f64], samples: usize) -> Vec<MethodDeviation> {
        let mut cycle_max: Vec<MethodDeviation> = Vec::new();
        for k in 0..samples {
            let phase = k as f64 / samples as f64;
            for d in self.deviations(weights, phase).unwrap_or_default() {
                match cycle_max.iter_mut().find(|m| m.method == d.method) {
                    Some(m) if m.max_deg >= d.max_deg => {}
                    Some(m) => *m = d,
                    None => cycle_max.push(d),
                }
            }
        }
        cycle_max
    }

    /// Foot sliding of the blend at fixed `weights` by `method` over one phase cycle played in
    /// `steps` steps (contacts detected on the blended feet as for the inputs). `None` when
    /// the skeleton's feet are not found or no contact is seen.
    pub fn foot_sliding(
        &self,
        weights: &[f64],
        method: PoseBlend,
        steps: usize,
    ) -> Result<Option<FootSliding>, BlendError> {
        let Some(feet) = &self.feet else {
            return Ok(None);
        };
        let skeleton = &self.sequences[0].motion.skeleton;
        let steps = steps.max(2);
        let mut playback = Playback::default();
        let dt = self.cycle_secs(weights)? / steps as f64;
        let mut tracks = Vec::with_capacity(steps);
        for _ in 0..steps {
            let pose = playback.advance(self, weights, method, dt)?;
            let view = pose.view();
            tracks.push(feet.lowest(&world_positions(skeleton, view)));
        }
        let contacts = contacts_from_tracks(&tracks, f64::from(skeleton.body_height()), dt);
        let cm_per_unit = 100.0
            * self
                .sequences
                .iter()
                .zip(weights)
                .map(|(s, w)| s.metres_per_unit * w)
                .sum::<f64>()
            / weights.iter().sum::<f64>();
        let mut travels = Vec::new();
        for (side, flags) in contacts.iter().enumerate() {
            for (start, len) in runs(flags) {
                let travel: f64 = (start + 1..start + len)
                    .map(|f| {
                        let d = (tracks[f][side] - tracks[f - 1][side]).as_dvec3();
                        DVec2::new(d.x, d.z).length()
                    })
                    .sum();
                travels.push(travel * cm_per_unit);
            }
        }
        if travels.is_empty() {
            return Ok(None);
        }
        Ok(Some(FootSliding {
            contacts: travels.len(),
            mean_cm_per_contact: travels.iter().sum::<f64>() / travels.len() as f64,
            max_cm_per_contact: travels.iter().copied().fold(0.0, f64::max),
        }))
    }
}

/// A blended character being played: its phase and where its root is in the world.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Playback {
    /// Shared phase, in [0, 1).
    pub phase: f64,
    /// Root ground position in the world (y unused: the height comes from the blend), units.
    pub root_position: DVec3,
    /// World heading of the root, radians.
    pub heading: f64,
}

impl Playback {
    /// Advances by `dt_secs` at `weights` by `method` and returns the world pose: the phase
    /// moves by dt ÷ Σ wᵢTᵢ; heading and position integrate the blended per-phase velocities
    /// by the midpoint rule (rates at the middle of the step, position stepped along the
    /// heading of mid-step: second order, so a one-hot walk lands within a few millimetres of
    /// its clip); the root is placed at the new position and heading.
    pub fn advance(
        &mut self,
        space: &BlendSpace,
        weights: &[f64],
        method: PoseBlend,
        dt_secs: f64,
    ) -> Result<Pose, BlendError> {
        let dt = if dt_secs.is_finite() { dt_secs } else { 0.0 };
        let d_phase = dt / space.cycle_secs(weights)?.max(1e-6);
        let (ground, yaw) = space.root_motion(weights, self.phase + 0.5 * d_phase)?;
        let step = ground * d_phase;
        let mid_heading = self.heading + 0.5 * yaw * d_phase;
        self.root_position += heading_frame(mid_heading) * DVec3::new(step.x, 0.0, step.y);
        self.heading += yaw * d_phase;
        self.phase = (self.phase + d_phase).rem_euclid(1.0);
        let mut pose = space.sample(weights, self.phase, method)?.pose;
        pose.translations[0] += Vec3::new(
            self.root_position.x as f32,
            0.0,
            self.root_position.z as f32,
        );
        pose.rotations[0] = (heading_frame(self.heading) * pose.rotations[0].as_dquat()).as_quat();
        Ok(pose)
    }
}
