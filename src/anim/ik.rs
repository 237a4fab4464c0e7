//! Jacobian inverse kinematics: damped least squares (and SDLS) over four pose parameterisations.
//!
//! The talk's statement is "a small pose change = J⁻¹ × a small effector move", with the pose
//! parameterised by Euler angles or by expmap. Every iteration here linearises the effector
//! positions (and optional orientations) about the current pose, J = ∂(effector)/∂(parameters),
//! and takes the damped least-squares step Δθ = Jᵀ(JJᵀ + λ²I)⁻¹e (Buss), or Buss & Kim's
//! selectively damped step ([`Method::Sdls`]). The parameterisations ([`Param`]):
//!
//! * [`Param::Euler`]: three Euler angles per joint in [`Skeleton::joint_convention`], the
//!   convention every demo reads the joint by (BVH: intrinsic in channel order; ASF: extrinsic
//!   in DOF order, applied to the local rotation without the bone's axis conjugation C).
//!   Joints with fewer than three rotation channels get that function's completion, so an ASF
//!   bone with 1 or 2 DOFs keeps its DOF axes (plus the missing ones, all three free here); a
//!   joint without rotation channels is solved in intrinsic ZYX, the CMU files' order, as
//!   before. At a middle angle of ±90° two
//!   axes coincide and J loses a column direction: the gimbal trap ([`gimbal_trap`]).
//! * [`Param::ExpMap`]: the joint's rotation vector v (Grassia's expmap, [`RotVec`]); its
//!   Jacobian is SO(3)'s left Jacobian J_l(v), singular only at |v| = 2π, so v is replaced by
//!   its equivalent of angle 2π − |v| whenever |v| > π (Grassia's reparameterisation).
//! * [`Param::Incremental`]: the joint keeps a quaternion q; each iteration solves for small
//!   rotation vectors δ about it and sets q ← q·exp(δ). J is evaluated at δ = 0, where the
//!   map is the identity, so it never degenerates.
//! * [`Param::AxisAngle`]: four numbers per joint, an axis u (kept unit) and an angle φ, turned
//!   into a quaternion for FK. At φ = 0 the axis has no effect, so its columns vanish there.
//!
//! Each parameterisation gives a 3×k matrix W(θ) with ω = W·dθ, the angular velocity of the joint
//! in its parent's frame; a position column is then (R_parent·W_c) × (effector − joint), an
//! orientation column R_parent·W_c. The tests check every one against finite differences.
//!
//! Units: lengths are the skeleton's own units. [`Settings::for_skeleton`] scales λ, the
//! tolerance and the error clamp with [`Skeleton::body_height`], read as a 1.7 m person; see
//! [`buss_lambda`] for the scaling of Buss's λ and [`default_lambda`] for the default.
//!
//! Never NaN: targets must be finite and within [`MAX_COORDINATE`] (else [`IkError`]); each
//! effector's error is clamped to [`Settings::max_error`]; λ > 0 keeps JJᵀ + λ²I positive
//! definite; a step that is not finite (or a failed factorisation) ends the solve with the last
//! finite pose; zero-length bones and coincident effectors only give zero or repeated columns.
//!
//! Design: the solver runs its own forward pass
//! in `f64` (the same parents-first loop as [`crate::anim::fk::fk_vec_quat`], which is `f32` for
//! the talk's speed table), because the 1 mm tolerance, the finite-difference checks of J and the
//! angle extraction of the Euler form all want f64. The root's translation is never a parameter
//! (the root joint may rotate). For ASF skeletons the Euler form ignores each bone's `axis`
//! rotation C (the file's angles are those of C⁻¹·R·C): the lock points are the DOF order's, in the
//! parent frame.

use crate::mocap::{Pose, PoseRef, Skeleton};
use crate::rotation::{AxisAngle, EulerConvention, RotVec, quat::angle_between};
use glam::{DMat3, DQuat, DVec3};
use nalgebra::{DMatrix, DVector};
use std::f64::consts::{FRAC_PI_2, PI, TAU};
use std::fmt;
use std::str::FromStr;
use std::time::Instant;

/// How the pose is parameterised while solving.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Param {
    /// Three Euler angles per joint in its own channel order.
    Euler,
    /// The joint's rotation vector (axis·angle), reparameterised past π.
    ExpMap,
    /// Quaternion per joint, updated by q ← q·exp(δ) with small rotation vectors δ.
    Incremental,
    /// Unit axis and angle (four numbers per joint), converted to a quaternion.
    AxisAngle,
}

impl Param {
    /// All four, in the order the docs and figures list them.
    pub const ALL: [Param; 4] = [
        Param::Euler,
        Param::ExpMap,
        Param::Incremental,
        Param::AxisAngle,
    ];

    /// The CLI spelling (`euler`, `expmap`, `incremental`, `axis-angle`).
    pub fn name(self) -> &'static str {
        match self {
            Param::Euler => "euler",
            Param::ExpMap => "expmap",
            Param::Incremental => "incremental",
            Param::AxisAngle => "axis-angle",
        }
    }

    /// Parameters per joint: 4 for axis-angle, 3 for the others.
    pub fn per_joint(self) -> usize {
        match self {
            Param::AxisAngle => 4,
            _ => 3,
        }
    }
}

impl fmt::Display for Param {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A parameterisation name that is not one of [`Param::name`]'s.
#[derive(Debug, thiserror::Error, PartialEq, Eq)]
#[error("unknown IK parameterisation {0:?}: expected euler, expmap, incremental or axis-angle")]
pub struct ParseParamError(pub String);

impl FromStr for Param {
    type Err = ParseParamError;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Param::ALL
            .into_iter()
            .find(|p| p.name() == s)
            .ok_or_else(|| ParseParamError(s.to_string()))
    }
}

/// The linear step taken each iteration.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Method {
    /// Damped least squares Δθ = Jᵀ(JJᵀ + λ²I)⁻¹e; `lambda` in skeleton length units, > 0.
    Dls {
        /// Damping λ (skeleton units; J's entries are lengths per radian).
        lambda: f64,
    },
    /// Buss & Kim's selectively damped least squares: each singular direction of J gets its own
    /// clamp, from how far a unit change along it moves the effectors; the overall clamp is
    /// [`Settings::max_step_rad`] (their γ_max).
    Sdls,
}

/// Solver settings; [`Settings::for_skeleton`] gives scaled defaults.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Settings {
    /// Parameterisation.
    pub param: Param,
    /// DLS or SDLS.
    pub method: Method,
    /// Largest change of any one parameter in one step (radians); the step is scaled down
    /// uniformly to meet it (Buss's ClampMaxAbs).
    pub max_step_rad: f64,
    /// Iteration budget per solve.
    pub max_iterations: usize,
    /// Converged when every effector's position residual is below this (skeleton units).
    pub tolerance: f64,
    /// ... and every orientation goal's residual below this (radians).
    pub orientation_tolerance_rad: f64,
    /// Each effector's position error is clamped to this length before the step (Buss's
    /// clamping of the target distance), so far targets pull with bounded force.
    pub max_error: f64,
}

/// Largest absolute target coordinate accepted (skeleton units): far beyond any reach, and small
/// enough that squared distances stay finite in f64.
pub const MAX_COORDINATE: f64 = 1e12;

/// Largest [`Settings::max_iterations`] accepted: a hundred times the default budget, so a solve
/// with a tolerance of 0 (which never converges) still ends.
pub const MAX_ITERATIONS: usize = 10_000;

/// Most effectors one solve accepts (each is 3 or 6 rows of J). The step's linear system is the
/// smaller of rows × rows and columns × columns (see `dls_step`), so an iteration's cost grows
/// only linearly in the effectors past the parameter count; the bound keeps J itself small.
pub const MAX_EFFECTORS: usize = 256;

/// Buss's DLS damping (≈ 0.6 in the units of his test chains) scaled to a skeleton.
///
/// λ has the units of J's entries, lengths. Buss's chains have links of about 1 unit; a human
/// limb segment (upper arm, forearm, shin) is about a sixth of body height (0.28 m of 1.7 m). So
/// λ = 0.6 × body_height / 6 = 0.1 × body height: 0.17 m for a 1.7 m person, 2.6 units on the
/// built-in CMU-like skeleton.
pub fn buss_lambda(skeleton: &Skeleton) -> f64 {
    0.6 * f64::from(skeleton.body_height()) / 6.0
}

/// The default damping: a fifth of [`buss_lambda`], 0.02 × body height (3.4 cm for a 1.7 m
/// person, 0.52 units on the built-in skeleton).
///
/// Why not Buss's own value: his λ was tuned for tracking (one update per frame, no jitter), and
/// with a tolerance of 0.1 mm it leaves a slow linear tail. Measured on the benchmark's 64
/// whole-body, three-effector targets (built-in skeleton): the scaled Buss λ (2.6 units) hit the
/// 100-iteration budget on the median target; λ = 0.52 needs a median of 7 (at most ~30) and
/// still damps singular poses (docs/ik.md, "Damping", has the table).
pub fn default_lambda(skeleton: &Skeleton) -> f64 {
    buss_lambda(skeleton) / 5.0
}

/// One millimetre of a 1.7 m person, in the skeleton's units (body height / 1700).
pub fn millimetre(skeleton: &Skeleton) -> f64 {
    f64::from(skeleton.body_height()) / 1700.0
}

impl Settings {
    /// Defaults for `skeleton`: DLS with [`default_lambda`], steps of at most 0.4 rad, 100
    /// iterations, tolerance 0.1 mm of a 1.7 m person (ten times finer than the 1 mm success
    /// criterion of the figures), 1e-4 rad for orientations, errors clamped to a quarter of body
    /// height.
    pub fn for_skeleton(skeleton: &Skeleton, param: Param) -> Settings {
        Settings {
            param,
            method: Method::Dls {
                lambda: default_lambda(skeleton),
            },
            max_step_rad: 0.4,
            max_iterations: 100,
            tolerance: 0.1 * millimetre(skeleton),
            orientation_tolerance_rad: 1e-4,
            max_error: 0.25 * f64::from(skeleton.body_height()),
        }
    }
}

/// An orientation goal: the world rotation the effector's joint should have.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OrientationGoal {
    /// Target world rotation of the joint.
    pub target: DQuat,
    /// Length per radian that turns the angle error into a distance comparable with the
    /// position errors (e.g. a bone length); 0 disables the goal's pull.
    pub weight: f64,
}

/// A point on the skeleton pulled toward a world target.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Effector {
    /// The joint the point is attached to.
    pub joint: usize,
    /// The point in the joint's frame (zero: the joint itself; an End Site's offset: its tip).
    pub point: DVec3,
    /// World target position (skeleton units).
    pub target: DVec3,
    /// Weight of this effector's rows (≥ 0; 1 is neutral).
    pub weight: f64,
    /// Optional orientation goal for the joint.
    pub orientation: Option<OrientationGoal>,
}

impl Effector {
    /// A joint's pivot pulled toward `target`, weight 1, no orientation goal.
    pub fn at_joint(joint: usize, target: DVec3) -> Effector {
        Effector {
            joint,
            point: DVec3::ZERO,
            target,
            weight: 1.0,
            orientation: None,
        }
    }

    /// The named point (a joint, or an End Site `PARENT_end`) pulled toward `target`.
    pub fn named(skeleton: &Skeleton, name: &str, target: DVec3) -> Option<Effector> {
        if let Some(j) = skeleton.find(name) {
            return Some(Effector::at_joint(j, target));
        }
        let site = skeleton.end_sites.iter().find(|e| e.name == name)?;
        Some(Effector {
            point: site.offset.as_dvec3(),
            ..Effector::at_joint(site.parent, target)
        })
    }
}

crate::text::table! {
    /// Why a solve could not start, in both languages.
    pub TEXT: Strings {
        no_such_joint: "effector {effector}: joint index {joint} is out of range (skeleton has {joints})",
            "エフェクタ {effector}: 関節番号 {joint} が範囲外です (スケルトンの関節は {joints} 個)";
        bad_effector: "effector {effector}: target, point, weight or orientation is not finite or out of range",
            "エフェクタ {effector}: 目標、点、重み、向きのいずれかが有限でないか範囲外です";
        pose_shape: "start pose has {got} joints, the skeleton {want}",
            "開始姿勢の関節は {got} 個ですが、スケルトンは {want} 個です";
        not_ancestor: "joint {root} is not an ancestor of (or equal to) joint {tip}",
            "関節 {root} は関節 {tip} の祖先 (または同じ関節) ではありません";
        bad_settings: "bad IK settings: {what}", "IK の設定が不正です: {what}";
        lambda: "lambda must be finite and > 0", "λ は有限で 0 より大きくなければなりません";
        step: "max_step_rad and max_error must be finite and > 0",
            "max_step_rad と max_error は有限で 0 より大きくなければなりません";
        tolerances: "tolerances must be finite and ≥ 0", "許容誤差は有限で 0 以上でなければなりません";
        iterations: "max_iterations must be at most MAX_ITERATIONS (10,000)",
            "max_iterations は MAX_ITERATIONS (10,000) 以下でなければなりません";
        too_many: "{n} effectors: at most {max} per solve", "エフェクタ {n} 個: 一度の求解は {max} 個までです";
    }
}

/// Why a solve could not start.
#[derive(Debug, PartialEq)]
pub enum IkError {
    /// An effector names a joint the skeleton lacks.
    NoSuchJoint {
        /// Effector index.
        effector: usize,
        /// The bad joint index.
        joint: usize,
        /// Joints in the skeleton.
        joints: usize,
    },
    /// A target, point, weight or orientation is NaN, infinite or beyond [`MAX_COORDINATE`].
    BadEffector(usize),
    /// The start pose does not have one translation and rotation per joint.
    PoseShape {
        /// Joints in the pose.
        got: usize,
        /// Joints in the skeleton.
        want: usize,
    },
    /// A chain root is not an ancestor of an effector joint.
    NotAnAncestor {
        /// Chain root.
        root: usize,
        /// Effector joint.
        tip: usize,
    },
    /// Settings out of range (λ ≤ 0, non-positive clamp or tolerance, …).
    BadSettings(crate::text::Tr),
    /// More effectors than [`MAX_EFFECTORS`].
    TooManyEffectors(usize),
}

impl IkError {
    /// What went wrong, in either language.
    pub fn message(&self) -> crate::text::Message {
        match self {
            IkError::NoSuchJoint {
                effector,
                joint,
                joints,
            } => TEXT
                .no_such_joint
                .msg()
                .with("effector", effector)
                .with("joint", joint)
                .with("joints", joints),
            IkError::BadEffector(e) => TEXT.bad_effector.msg().with("effector", e),
            IkError::PoseShape { got, want } => {
                TEXT.pose_shape.msg().with("got", got).with("want", want)
            }
            IkError::NotAnAncestor { root, tip } => {
                TEXT.not_ancestor.msg().with("root", root).with("tip", tip)
            }
            IkError::BadSettings(what) => TEXT.bad_settings.msg().with_msg("what", what.msg()),
            IkError::TooManyEffectors(n) => {
                TEXT.too_many.msg().with("n", n).with("max", MAX_EFFECTORS)
            }
        }
    }
}

crate::text::error!(IkError);

/// Which joints may rotate.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Chain {
    active: Vec<bool>,
}

impl Chain {
    /// Every joint free except `pinned` (indices out of range are ignored).
    pub fn whole_body(skeleton: &Skeleton, pinned: &[usize]) -> Chain {
        let mut active = vec![true; skeleton.joint_count()];
        for &p in pinned {
            if let Some(a) = active.get_mut(p) {
                *a = false;
            }
        }
        Chain { active }
    }

    /// The union of the paths from `root` down to each of `tips` (both ends included), e.g.
    /// `LowerBack` to `LeftHand`: the spine and the arm. Fails if `root` is not an ancestor of
    /// (or equal to) every tip.
    pub fn from_root(skeleton: &Skeleton, root: usize, tips: &[usize]) -> Result<Chain, IkError> {
        let mut active = vec![false; skeleton.joint_count()];
        for &tip in tips {
            let mut j = Some(tip);
            let mut found = false;
            while let Some(k) = j {
                if k >= active.len() {
                    break;
                }
                active[k] = true;
                if k == root {
                    found = true;
                    break;
                }
                j = skeleton.joints[k].parent;
            }
            if !found {
                return Err(IkError::NotAnAncestor { root, tip });
            }
        }
        Ok(Chain { active })
    }

    /// The same chain with `pinned` joints fixed.
    pub fn pinned(mut self, pinned: &[usize]) -> Chain {
        for &p in pinned {
            if let Some(a) = self.active.get_mut(p) {
                *a = false;
            }
        }
        self
    }

    /// Active joint indices, parents first.
    pub fn active_joints(&self) -> Vec<usize> {
        (0..self.active.len()).filter(|&j| self.active[j]).collect()
    }
}

/// A solver for one skeleton, chain and settings: build once, call [`Solver::solve`] every frame.
#[derive(Clone, Debug)]
pub struct Solver {
    parents: Vec<Option<usize>>,
    /// [`Skeleton::joint_conventions`]: the Euler parameters' convention per joint.
    conventions: Vec<EulerConvention>,
    chain: Chain,
    max_angle_rad: Vec<Option<f64>>,
    settings: Settings,
}

/// What one solve returns: the pose and the readouts a live demo shows.
#[derive(Clone, Debug, PartialEq)]
pub struct Solution {
    /// The solved local pose (the start pose with the chain's rotations replaced).
    pub pose: Pose,
    /// Per effector, distance from its target (skeleton units).
    pub residuals: Vec<f64>,
    /// Per effector, angle to its orientation goal (radians), `None` without one.
    pub orientation_residuals_rad: Vec<Option<f64>>,
    /// Steps taken.
    pub iterations: usize,
    /// Largest position residual before each step and after the last: `iterations + 1` values.
    pub history: Vec<f64>,
    /// Whether every residual met the tolerances.
    pub converged: bool,
    /// Wall time of the solve (seconds).
    pub elapsed_secs: f64,
    /// Final parameters of every joint (empty for inactive joints): Euler angles (radians, in
    /// the joint's convention), rotation vector, rotation vector of q (incremental), or axis
    /// x, y, z and angle. What the demo's F-curves plot.
    pub joint_params: Vec<Vec<f64>>,
}

impl Solution {
    /// The largest position residual (skeleton units); 0 with no effectors.
    pub fn max_residual(&self) -> f64 {
        self.residuals.iter().copied().fold(0.0, f64::max)
    }
}

impl Solver {
    /// A solver for `skeleton` moving the joints of `chain`.
    pub fn new(skeleton: &Skeleton, chain: Chain, settings: Settings) -> Result<Solver, IkError> {
        let ok = |x: f64| x.is_finite() && x > 0.0;
        if let Method::Dls { lambda } = settings.method
            && !ok(lambda)
        {
            return Err(IkError::BadSettings(TEXT.lambda));
        }
        if !ok(settings.max_step_rad) || !ok(settings.max_error) {
            return Err(IkError::BadSettings(TEXT.step));
        }
        let non_negative = |x: f64| x.is_finite() && x >= 0.0;
        if !non_negative(settings.tolerance) || !non_negative(settings.orientation_tolerance_rad) {
            return Err(IkError::BadSettings(TEXT.tolerances));
        }
        if settings.max_iterations > MAX_ITERATIONS {
            return Err(IkError::BadSettings(TEXT.iterations));
        }
        let n = skeleton.joint_count();
        let mut chain = chain;
        chain.active.resize(n, false);
        Ok(Solver {
            parents: skeleton.joints.iter().map(|j| j.parent).collect(),
            conventions: skeleton.joint_conventions(),
            chain,
            max_angle_rad: vec![None; n],
            settings,
        })
    }

    /// The settings in use.
    pub fn settings(&self) -> &Settings {
        &self.settings
    }

    /// Limits joint `joint` to rotations of at most `max_angle_rad` in the chosen
    /// parameterisation: |v| for expmap, the angle of q for incremental, |φ| for axis-angle, and
    /// each of the three angles for Euler (a box, as Euler limits are set in practice). `None`
    /// removes the limit. The start pose is projected into the limits too.
    pub fn set_limit(&mut self, joint: usize, max_angle_rad: Option<f64>) {
        if let Some(slot) = self.max_angle_rad.get_mut(joint) {
            *slot = max_angle_rad.filter(|a| a.is_finite() && *a >= 0.0);
        }
    }

    /// The solver state at `start` for `effectors`: FK done, ready for [`State::jacobian`] and
    /// [`State::step`]. [`Solver::solve`] iterates on it; tests use it to check J.
    pub fn state<'a>(
        &'a self,
        start: PoseRef<'_>,
        effectors: &'a [Effector],
    ) -> Result<State<'a>, IkError> {
        State::new(self, start, effectors)
    }

    /// Solves from `start` toward `effectors`' goals. Never returns non-finite numbers: see the
    /// module docs. Errors only for bad input (see [`IkError`]).
    pub fn solve(&self, start: PoseRef<'_>, effectors: &[Effector]) -> Result<Solution, IkError> {
        let clock = Instant::now();
        let s = &self.settings;
        let mut st = self.state(start, effectors)?;
        st.apply_limits();
        let mut ws = st.workspace();
        let mut history = Vec::with_capacity(s.max_iterations + 1);
        let mut iterations = 0;
        let converged = loop {
            let (worst_pos, worst_rot) = st.worst_residuals();
            history.push(worst_pos);
            if worst_pos <= s.tolerance && worst_rot <= s.orientation_tolerance_rad {
                break true;
            }
            if iterations == s.max_iterations || !st.iterate(&mut ws) {
                break false;
            }
            iterations += 1;
        };
        let residuals = (0..effectors.len()).map(|l| st.residual(l)).collect();
        let orientation_residuals_rad = (0..effectors.len())
            .map(|l| st.orientation_residual(l))
            .collect();
        let joint_params = (0..st.joint_count()).map(|j| st.joint_values(j)).collect();
        Ok(Solution {
            pose: st.pose(),
            residuals,
            orientation_residuals_rad,
            iterations,
            history,
            converged,
            elapsed_secs: clock.elapsed().as_secs_f64(),
            joint_params,
        })
    }
}

/// Buffers reused by every [`State::iterate`] of one solve (sized for its rows and columns).
#[derive(Clone, Debug)]
pub struct Workspace {
    /// Jᵀ (columns × rows): stored transposed so that JJᵀ and Jᵀy need no transposed copy.
    jac_t: DMatrix<f64>,
    err: DVector<f64>,
}

/// The DLS step from Jᵀ, in whichever of its two equal forms has the smaller system: with m rows
/// (3 per effector, 3 per orientation goal) and n columns (parameters), Jᵀ(JJᵀ + λ²I)⁻¹e
/// (m × m) when m ≤ n, else (JᵀJ + λ²I)⁻¹Jᵀe (n × n). They agree because
/// Jᵀ(JJᵀ + λ²I) = (JᵀJ + λ²I)Jᵀ. So the cost of the factorisation is min(m, n)³, not m³: many
/// targets on a skeleton do not cost the cube of their number. `None` if the Cholesky
/// factorisation fails (it cannot for finite J and λ > 0, but a non-finite J must not become a
/// panic).
fn dls_step(jac_t: &DMatrix<f64>, err: &DVector<f64>, lambda: f64) -> Option<DVector<f64>> {
    let (n, m) = jac_t.shape();
    dls_step_in(jac_t, err, lambda, m <= n)
}

/// [`dls_step`] in the rows form (`rows_side`: m × m) or the columns form (n × n).
fn dls_step_in(
    jac_t: &DMatrix<f64>,
    err: &DVector<f64>,
    lambda: f64,
    rows_side: bool,
) -> Option<DVector<f64>> {
    let damp = |mut a: DMatrix<f64>| {
        for i in 0..a.nrows() {
            a[(i, i)] += lambda * lambda;
        }
        a
    };
    if rows_side {
        let y = damp(jac_t.tr_mul(jac_t)).cholesky()?.solve(err);
        Some(jac_t * y)
    } else {
        let jt_e = jac_t * err;
        Some(damp(jac_t * jac_t.transpose()).cholesky()?.solve(&jt_e))
    }
}

/// Scales `v` so that its largest absolute component is at most `limit` (Buss's ClampMaxAbs).
fn clamp_max_abs(v: &mut DVector<f64>, limit: f64) {
    let m = v.amax();
    if m > limit {
        *v *= limit / m;
    }
}

/// Singular directions with σ below this fraction of the largest are skipped by SDLS. The SVD
/// comes from the symmetric eigenproblem of JJᵀ (rows × rows) or of JᵀJ (columns × columns),
/// whichever is smaller, where an SVD of J itself would work on both; σ² is then known to about 1e-16·σ²_max, so σ is
/// trusted down to 1e-8·σ_max and 1e-6 leaves a margin.
const SDLS_SIGMA_FLOOR: f64 = 1e-6;

/// Buss & Kim's SDLS step from Jᵀ. `blocks` are the first rows of the 3-row blocks (one per
/// effector position, one per orientation goal). For each singular triple (σ, u, v) of J:
/// α = uᵀe, N = Σ over blocks of |u_block|, M = σ⁻¹ Σ_j |v_j| ρ_j with ρ_j the summed block
/// lengths of column j, γ = γ_max·min(1, N/M), φ = ClampMaxAbs(σ⁻¹αv, γ); the step is
/// ClampMaxAbs(Σφ, γ_max).
fn sdls_step(
    jac_t: &DMatrix<f64>,
    err: &DVector<f64>,
    blocks: &[usize],
    gamma_max: f64,
) -> Option<DVector<f64>> {
    let (n, m) = jac_t.shape();
    sdls_step_in(jac_t, err, blocks, gamma_max, m <= n)
}

/// [`sdls_step`] from the eigenproblem of JJᵀ (`rows_side`) or of JᵀJ. With JJᵀ its eigenvectors
/// are the u, and v = Jᵀu/σ; with JᵀJ they are the v, and u = Jv/σ: the same singular triples,
/// so the same step.
fn sdls_step_in(
    jac_t: &DMatrix<f64>,
    err: &DVector<f64>,
    blocks: &[usize],
    gamma_max: f64,
    rows_side: bool,
) -> Option<DVector<f64>> {
    let n = jac_t.nrows();
    let mut total = DVector::zeros(n);
    let gram = if rows_side {
        jac_t.tr_mul(jac_t)
    } else {
        jac_t * jac_t.transpose()
    };
    let eig = gram.try_symmetric_eigen(1e-14, 200)?;
    let rho: Vec<f64> = (0..n)
        .map(|c| {
            blocks
                .iter()
                .map(|&r| jac_t.view((c, r), (1, 3)).norm())
                .sum()
        })
        .collect();
    let sigma_max = eig.eigenvalues.max().max(0.0).sqrt();
    for (i, &s2) in eig.eigenvalues.iter().enumerate() {
        let sigma = s2.max(0.0).sqrt();
        // Also skips NaN: a comparison with NaN is false.
        if sigma.partial_cmp(&(SDLS_SIGMA_FLOOR * sigma_max)) != Some(std::cmp::Ordering::Greater) {
            continue;
        }
        let (ui, vi) = if rows_side {
            let ui = eig.eigenvectors.column(i).into_owned();
            let vi = jac_t * &ui / sigma;
            (ui, vi)
        } else {
            let vi = eig.eigenvectors.column(i).into_owned();
            let ui = jac_t.tr_mul(&vi) / sigma;
            (ui, vi)
        };
        let alpha = ui.dot(err);
        let n_i: f64 = blocks.iter().map(|&r| ui.rows(r, 3).norm()).sum();
        let m_i: f64 = vi.iter().zip(&rho).map(|(v, r)| v.abs() * r).sum::<f64>() / sigma;
        let gamma = gamma_max * (n_i / m_i).min(1.0);
        let mut phi = vi * (alpha / sigma);
        if gamma.is_finite() {
            clamp_max_abs(&mut phi, gamma);
        }
        total += phi;
    }
    clamp_max_abs(&mut total, gamma_max);
    Some(total)
}

/// SO(3)'s left Jacobian of the rotation vector v: the angular velocity (in the frame v is
/// expressed in) is J_l(v)·dv. J_l = I + (1 − cos φ)/φ²·\[v\]× + (φ − sin φ)/φ³·\[v\]×², φ = |v|.
/// Below φ = 1e-3 both factors use their Taylor series (next terms ~1e-15 relative). Singular
/// only at φ = 2πk, k ≠ 0, which [`Param::ExpMap`] avoids by reparameterising past π.
pub fn left_jacobian(v: DVec3) -> DMat3 {
    let phi2 = v.length_squared();
    let phi = phi2.sqrt();
    let (a, b) = if phi < 1e-3 {
        (
            0.5 - phi2 / 24.0 + phi2 * phi2 / 720.0,
            1.0 / 6.0 - phi2 / 120.0 + phi2 * phi2 / 5040.0,
        )
    } else {
        ((1.0 - phi.cos()) / phi2, (phi - phi.sin()) / (phi2 * phi))
    };
    let k = skew(v);
    DMat3::IDENTITY + k * a + k * k * b
}

/// The cross-product matrix \[v\]×, with \[v\]×·w = v × w.
fn skew(v: DVec3) -> DMat3 {
    DMat3::from_cols(
        DVec3::new(0.0, v.z, -v.y),
        DVec3::new(-v.z, 0.0, v.x),
        DVec3::new(v.y, -v.x, 0.0),
    )
}

/// One solve's working state: parameters, local and world transforms (f64), effectors.
///
/// Row layout of [`State::jacobian`] and of the error: per effector, 3 position rows, then 3
/// orientation rows if it has an orientation goal; both scaled by the effector's weight (the
/// orientation rows also by the goal's weight). Column layout: per active joint, parents first,
/// [`Param::per_joint`] columns.
#[derive(Clone, Debug)]
pub struct State<'a> {
    solver: &'a Solver,
    effectors: &'a [Effector],
    /// Active joints, parents first, and the first column of each.
    active: Vec<(usize, usize)>,
    params: Vec<f64>,
    /// Incremental form only: the quaternion per active joint (its params are δ, always 0
    /// between steps).
    quats: Vec<DQuat>,
    local_t: Vec<DVec3>,
    local_q: Vec<DQuat>,
    world_p: Vec<DVec3>,
    world_q: Vec<DQuat>,
    /// affects[a][l]: active joint a is the effector l's joint or one of its ancestors.
    affects: Vec<Vec<bool>>,
    /// First row of each 3-row block.
    block_rows: Vec<usize>,
}

impl<'a> State<'a> {
    fn new(
        solver: &'a Solver,
        start: PoseRef<'_>,
        effectors: &'a [Effector],
    ) -> Result<State<'a>, IkError> {
        let joints = solver.parents.len();
        if effectors.len() > MAX_EFFECTORS {
            return Err(IkError::TooManyEffectors(effectors.len()));
        }
        if start.translations.len() != joints || start.rotations.len() != joints {
            return Err(IkError::PoseShape {
                got: start.translations.len().min(start.rotations.len()),
                want: joints,
            });
        }
        for (l, e) in effectors.iter().enumerate() {
            if e.joint >= joints {
                return Err(IkError::NoSuchJoint {
                    effector: l,
                    joint: e.joint,
                    joints,
                });
            }
            let in_range = |v: DVec3| v.is_finite() && v.abs().max_element() <= MAX_COORDINATE;
            let weight_ok = |w: f64| w.is_finite() && (0.0..=MAX_COORDINATE).contains(&w);
            let rot_ok = e.orientation.is_none_or(|o| {
                o.target.is_finite() && o.target.length() > 0.5 && weight_ok(o.weight)
            });
            if !(in_range(e.target) && in_range(e.point) && weight_ok(e.weight) && rot_ok) {
                return Err(IkError::BadEffector(l));
            }
        }
        let param = solver.settings.param;
        let mut local_q: Vec<DQuat> = start
            .rotations
            .iter()
            .map(|q| {
                let q = q.as_dquat();
                let len = q.length();
                // A zero or broken quaternion in the start pose is read as the identity.
                if len.is_finite() && len > 1e-12 {
                    q / len
                } else {
                    DQuat::IDENTITY
                }
            })
            .collect();
        let local_t: Vec<DVec3> = start
            .translations
            .iter()
            .map(|t| {
                let t = t.as_dvec3();
                if t.is_finite() { t } else { DVec3::ZERO }
            })
            .collect();
        let mut active = Vec::new();
        let mut params = Vec::new();
        let mut quats = Vec::new();
        for j in solver.chain.active_joints() {
            active.push((j, params.len()));
            let q = local_q[j];
            match param {
                Param::Euler => {
                    let e = solver.conventions[j].extract(q).angles;
                    params.extend(e.to_array());
                    local_q[j] = solver.conventions[j].to_quat(e);
                }
                Param::ExpMap => params.extend(RotVec::from_quat(q).0.to_array()),
                Param::Incremental => {
                    params.extend([0.0; 3]);
                    quats.push(q);
                }
                Param::AxisAngle => {
                    let aa = AxisAngle::from_quat(q);
                    params.extend(aa.axis.to_array());
                    params.push(aa.angle);
                }
            }
        }
        let affects = active
            .iter()
            .map(|&(j, _)| {
                effectors
                    .iter()
                    .map(|e| is_ancestor_or_self(&solver.parents, j, e.joint))
                    .collect()
            })
            .collect();
        let mut block_rows = Vec::new();
        let mut row = 0;
        for e in effectors {
            block_rows.push(row);
            row += 3;
            if e.orientation.is_some() {
                block_rows.push(row);
                row += 3;
            }
        }
        let mut st = State {
            solver,
            effectors,
            active,
            params,
            quats,
            local_t,
            local_q,
            world_p: vec![DVec3::ZERO; joints],
            world_q: vec![DQuat::IDENTITY; joints],
            affects,
            block_rows,
        };
        st.forward();
        Ok(st)
    }

    fn joint_count(&self) -> usize {
        self.local_q.len()
    }

    /// Rows of J: 3 per effector plus 3 per orientation goal.
    fn rows(&self) -> usize {
        self.block_rows.len() * 3
    }

    /// The current parameter vector (column order of J).
    pub fn params(&self) -> &[f64] {
        &self.params
    }

    /// The parameters of joint `j` (empty if it is not active).
    pub fn joint_params(&self, j: usize) -> &[f64] {
        match self.active.iter().find(|(k, _)| *k == j) {
            Some(&(_, c)) => &self.params[c..c + self.solver.settings.param.per_joint()],
            None => &[],
        }
    }

    /// What [`Solution::joint_params`] reports for joint `j`: its parameters, except for the
    /// incremental form, whose parameters δ are always 0 between steps: there, the rotation
    /// vector of its quaternion.
    fn joint_values(&self, j: usize) -> Vec<f64> {
        match (
            self.solver.settings.param,
            self.active.iter().position(|(k, _)| *k == j),
        ) {
            (Param::Incremental, Some(a)) => RotVec::from_quat(self.quats[a]).0.to_array().to_vec(),
            _ => self.joint_params(j).to_vec(),
        }
    }

    /// The local quaternion of active joint number `a` from its parameters.
    fn local_rotation(&self, a: usize) -> DQuat {
        let (j, c) = self.active[a];
        let p = &self.params[c..];
        match self.solver.settings.param {
            Param::Euler => self.solver.conventions[j].to_quat(DVec3::new(p[0], p[1], p[2])),
            Param::ExpMap => RotVec(DVec3::new(p[0], p[1], p[2])).to_quat(),
            Param::Incremental => {
                (self.quats[a] * RotVec(DVec3::new(p[0], p[1], p[2])).to_quat()).normalize()
            }
            Param::AxisAngle => {
                let axis = DVec3::new(p[0], p[1], p[2])
                    .try_normalize()
                    .unwrap_or(DVec3::X);
                DQuat::from_axis_angle(axis, p[3])
            }
        }
    }

    /// Rebuilds local rotations from the parameters and runs FK (f64, parents first).
    fn forward(&mut self) {
        for a in 0..self.active.len() {
            let q = self.local_rotation(a);
            self.local_q[self.active[a].0] = q;
        }
        for j in 0..self.local_q.len() {
            let (t, q) = (self.local_t[j], self.local_q[j]);
            (self.world_p[j], self.world_q[j]) = match self.solver.parents[j] {
                None => (t, q),
                Some(p) => (self.world_p[p] + self.world_q[p] * t, self.world_q[p] * q),
            };
        }
    }

    /// World position of effector `l`'s point.
    pub fn effector_position(&self, l: usize) -> DVec3 {
        let e = &self.effectors[l];
        self.world_p[e.joint] + self.world_q[e.joint] * e.point
    }

    /// World rotation of effector `l`'s joint.
    pub fn effector_rotation(&self, l: usize) -> DQuat {
        self.world_q[self.effectors[l].joint]
    }

    /// Distance of effector `l` from its target.
    pub fn residual(&self, l: usize) -> f64 {
        (self.effectors[l].target - self.effector_position(l)).length()
    }

    /// Angle of effector `l`'s joint from its orientation goal, `None` without one.
    pub fn orientation_residual(&self, l: usize) -> Option<f64> {
        let goal = self.effectors[l].orientation?;
        Some(angle_between(self.effector_rotation(l), goal.target))
    }

    /// (largest position residual, largest orientation residual or 0).
    fn worst_residuals(&self) -> (f64, f64) {
        (0..self.effectors.len()).fold((0.0, 0.0), |(p, r), l| {
            (
                f64::max(p, self.residual(l)),
                f64::max(r, self.orientation_residual(l).unwrap_or(0.0)),
            )
        })
    }

    /// The weighted error vector (row layout of [`State::jacobian`]), each position error
    /// clamped to `max_error` and each orientation error to π (the rotation vector of
    /// target · current⁻¹ in the world frame, shortest way).
    fn error_into(&self, err: &mut DVector<f64>, max_error: f64) {
        let mut row = 0;
        for (l, e) in self.effectors.iter().enumerate() {
            let d = e.target - self.effector_position(l);
            let len = d.length();
            let d = if len > max_error {
                d * (max_error / len)
            } else {
                d
            };
            err.rows_mut(row, 3)
                .copy_from_slice(&(d * e.weight).to_array());
            row += 3;
            if let Some(goal) = e.orientation {
                let w = RotVec::from_quat(goal.target * self.effector_rotation(l).inverse()).0;
                err.rows_mut(row, 3)
                    .copy_from_slice(&(w * e.weight * goal.weight).to_array());
                row += 3;
            }
        }
    }

    /// W(θ) for active joint `a`: its k columns (k = [`Param::per_joint`]) are the angular
    /// velocities, in the joint's parent frame, per unit change of each parameter.
    fn angular_columns(&self, a: usize) -> [DVec3; 4] {
        let (j, c) = self.active[a];
        let p = &self.params[c..];
        let v3 = DVec3::new(p[0], p[1], p[2]);
        match self.solver.settings.param {
            Param::Euler => {
                let conv = self.solver.conventions[j];
                let q = |i: usize| DQuat::from_axis_angle(conv.axes[i].unit(), p[i]);
                let ax = |i: usize| conv.axes[i].unit();
                if conv.intrinsic {
                    // R = R0·R1·R2: angle i turns about R0…R(i−1) · axis i.
                    let q0 = q(0);
                    [ax(0), q0 * ax(1), q0 * q(1) * ax(2), DVec3::ZERO]
                } else {
                    // R = R2·R1·R0: angle i turns about R2…R(i+1) · axis i.
                    let q2 = q(2);
                    [q2 * q(1) * ax(0), q2 * ax(1), ax(2), DVec3::ZERO]
                }
            }
            Param::ExpMap => {
                let m = left_jacobian(v3);
                [m.x_axis, m.y_axis, m.z_axis, DVec3::ZERO]
            }
            Param::Incremental => {
                // At δ = 0, q·exp(δ) turns by q·δ in the parent frame.
                let m = DMat3::from_quat(self.quats[a]);
                [m.x_axis, m.y_axis, m.z_axis, DVec3::ZERO]
            }
            Param::AxisAngle => {
                // v = φ·u/|u|: dv = φ(I − ûûᵀ)/|u|·du + û·dφ, then ω = J_l(v)·dv (J_l·û = û).
                let len = v3.length();
                let Some(u) = v3.try_normalize() else {
                    return [DVec3::ZERO; 4];
                };
                let jl = left_jacobian(u * p[3]);
                let proj = (DMat3::IDENTITY - outer(u, u)) * (p[3] / len);
                let m = jl * proj;
                [m.x_axis, m.y_axis, m.z_axis, u]
            }
        }
    }

    /// The analytic Jacobian (row and column layout in the type's docs).
    pub fn jacobian(&self) -> DMatrix<f64> {
        let mut jac_t = DMatrix::zeros(self.params.len(), self.rows());
        self.jacobian_t_into(&mut jac_t);
        jac_t.transpose()
    }

    /// Buffers for [`State::iterate`].
    pub fn workspace(&self) -> Workspace {
        Workspace {
            jac_t: DMatrix::zeros(self.params.len(), self.rows()),
            err: DVector::zeros(self.rows()),
        }
    }

    /// One solver iteration: J and e at the current pose, the DLS or SDLS step, the per-step
    /// clamp, the update ([`State::step`]), reparameterisation, limits, FK. Returns false, and
    /// leaves the pose as it was, when there is nothing to move, the step is not finite, or it
    /// is below 1e-12 rad in every parameter (the chain can get no closer: an unreachable
    /// target or a stationary point such as the gimbal trap).
    pub fn iterate(&mut self, ws: &mut Workspace) -> bool {
        let s = self.solver.settings;
        if self.params.is_empty() {
            return false;
        }
        self.jacobian_t_into(&mut ws.jac_t);
        self.error_into(&mut ws.err, s.max_error);
        let step = match s.method {
            Method::Dls { lambda } => dls_step(&ws.jac_t, &ws.err, lambda),
            Method::Sdls => sdls_step(&ws.jac_t, &ws.err, &self.block_rows, s.max_step_rad),
        };
        let Some(mut step) = step else { return false };
        clamp_max_abs(&mut step, s.max_step_rad);
        let biggest = step.amax();
        if !biggest.is_finite() || biggest < 1e-12 {
            return false;
        }
        self.step(step.as_slice());
        self.reparameterise();
        self.apply_limits();
        true
    }

    /// Fills Jᵀ (columns × rows).
    fn jacobian_t_into(&self, jac_t: &mut DMatrix<f64>) {
        jac_t.fill(0.0);
        let k = self.solver.settings.param.per_joint();
        let positions: Vec<DVec3> = (0..self.effectors.len())
            .map(|l| self.effector_position(l))
            .collect();
        for a in 0..self.active.len() {
            let (j, c0) = self.active[a];
            let parent_q = self.solver.parents[j].map_or(DQuat::IDENTITY, |p| self.world_q[p]);
            let cols = self.angular_columns(a);
            let mut row = 0;
            for (l, e) in self.effectors.iter().enumerate() {
                let affected = self.affects[a][l];
                let arm = positions[l] - self.world_p[j];
                for (c, w) in cols.iter().take(k).enumerate() {
                    if affected {
                        let w = parent_q * *w;
                        let dp = w.cross(arm) * e.weight;
                        for (i, x) in dp.to_array().into_iter().enumerate() {
                            jac_t[(c0 + c, row + i)] = x;
                        }
                        if let Some(goal) = e.orientation {
                            let dr = w * (e.weight * goal.weight);
                            for (i, x) in dr.to_array().into_iter().enumerate() {
                                jac_t[(c0 + c, row + 3 + i)] = x;
                            }
                        }
                    }
                }
                row += if e.orientation.is_some() { 6 } else { 3 };
            }
        }
    }

    /// Applies a parameter change the way the solver does: added to the parameters, except for
    /// [`Param::Incremental`], whose q ← q·exp(δ) (δ reset to 0); axis-angle axes are kept unit.
    /// Runs FK afterwards. `delta` has one entry per column of J.
    pub fn step(&mut self, delta: &[f64]) {
        for (p, d) in self.params.iter_mut().zip(delta) {
            *p += d;
        }
        match self.solver.settings.param {
            Param::Incremental => {
                for a in 0..self.active.len() {
                    self.quats[a] = self.local_rotation(a);
                    let c = self.active[a].1;
                    self.params[c..c + 3].fill(0.0);
                }
            }
            Param::AxisAngle => {
                for &(_, c) in &self.active {
                    let u = DVec3::new(self.params[c], self.params[c + 1], self.params[c + 2]);
                    // The step moves u by at most a clamp's worth from unit length, so it
                    // cannot reach zero; keep the old axis direction if it ever did.
                    let u = u.try_normalize().unwrap_or(DVec3::X);
                    self.params[c..c + 3].copy_from_slice(&u.to_array());
                }
            }
            Param::Euler | Param::ExpMap => {}
        }
        self.forward();
    }

    /// Same rotations, better coordinates: expmap vectors longer than π become their
    /// equivalent of angle 2π − |v| (Grassia); axis-angle angles wrap into [−π, π]. Euler
    /// angles are left alone (wrapping them would make the F-curves jump for no reason).
    fn reparameterise(&mut self) {
        match self.solver.settings.param {
            Param::ExpMap => {
                for &(_, c) in &self.active {
                    let v = RotVec(DVec3::new(
                        self.params[c],
                        self.params[c + 1],
                        self.params[c + 2],
                    ));
                    if v.angle() > PI {
                        let w = v.nearest_equivalent(RotVec::default()).0;
                        self.params[c..c + 3].copy_from_slice(&w.to_array());
                    }
                }
            }
            Param::AxisAngle => {
                for &(_, c) in &self.active {
                    let phi = self.params[c + 3];
                    self.params[c + 3] = phi - (phi / TAU).round() * TAU;
                }
            }
            Param::Euler | Param::Incremental => {}
        }
    }

    /// Projects every limited joint into its limit (see [`Solver::set_limit`]); runs FK only if
    /// something changed.
    fn apply_limits(&mut self) {
        let param = self.solver.settings.param;
        let mut changed = false;
        for a in 0..self.active.len() {
            let (j, c) = self.active[a];
            let Some(max) = self.solver.max_angle_rad[j] else {
                continue;
            };
            match param {
                Param::Euler => {
                    for p in &mut self.params[c..c + 3] {
                        let clamped = p.clamp(-max, max);
                        changed |= clamped != *p;
                        *p = clamped;
                    }
                }
                Param::ExpMap => {
                    let v = DVec3::new(self.params[c], self.params[c + 1], self.params[c + 2]);
                    if v.length() > max {
                        let v = v * (max / v.length());
                        self.params[c..c + 3].copy_from_slice(&v.to_array());
                        changed = true;
                    }
                }
                Param::Incremental => {
                    let v = RotVec::from_quat(self.quats[a]).0;
                    if v.length() > max {
                        self.quats[a] = RotVec(v * (max / v.length())).to_quat();
                        changed = true;
                    }
                }
                Param::AxisAngle => {
                    let clamped = self.params[c + 3].clamp(-max, max);
                    changed |= clamped != self.params[c + 3];
                    self.params[c + 3] = clamped;
                }
            }
        }
        if changed {
            self.forward();
        }
    }

    /// The current local pose in f32, as a clip frame.
    pub fn pose(&self) -> Pose {
        Pose {
            translations: self.local_t.iter().map(|t| t.as_vec3()).collect(),
            rotations: self
                .local_q
                .iter()
                .map(|q| q.as_quat().normalize())
                .collect(),
        }
    }
}

/// u·vᵀ.
fn outer(u: DVec3, v: DVec3) -> DMat3 {
    DMat3::from_cols(u * v.x, u * v.y, u * v.z)
}

/// Whether `a` is `j` or one of `j`'s ancestors.
fn is_ancestor_or_self(parents: &[Option<usize>], a: usize, j: usize) -> bool {
    let mut k = Some(j);
    while let Some(i) = k {
        if i == a {
            return true;
        }
        k = parents[i];
    }
    false
}

/// The gimbal-trap preset: a start pose, a chain of one joint and a target on which the Euler
/// solver is stuck while the expmap forms converge. For the demo and its test.
#[derive(Clone, Debug, PartialEq)]
pub struct GimbalTrap {
    /// Start pose: the skeleton's rest pose with the trapped joint's middle Euler angle at +90°.
    pub start: Pose,
    /// The single joint that may move.
    pub joint: usize,
    /// The chain to solve with: that joint alone.
    pub chain: Chain,
    /// Where the effector is pulled (one effector: `effector_joint`'s pivot).
    pub effector: Effector,
    /// The lost direction (world unit axis): no Euler angle of the joint turns about it.
    pub lost_axis: DVec3,
    /// One line for the screen.
    pub explanation: &'static str,
}

/// The preset on a CMU-style skeleton (joints named `LeftArm` and `LeftHand`): the shoulder's
/// Euler angles are (0, 90°, 0) in its own convention (ZYX on the CMU files), so its first and
/// third axes coincide; the hand's target is its position turned 40° about the shoulder along the
/// one axis neither remaining Euler axis covers. With the arm bone along the joint's local X (as
/// in the CMU files and the built-in skeleton) the needed motion is orthogonal to every column of
/// the Euler Jacobian, so DLS has no gradient to follow. `None` if the joints are missing.
pub fn gimbal_trap(skeleton: &Skeleton) -> Option<GimbalTrap> {
    let joint = skeleton.find("LeftArm")?;
    let hand = skeleton.find("LeftHand")?;
    let conv = skeleton.joint_convention(joint);
    let middle = if conv.is_proper() { 0.0 } else { FRAC_PI_2 };
    let q = conv.to_quat(DVec3::new(0.0, middle, 0.0));
    let mut start = rest_pose(skeleton);
    start.rotations[joint] = q.as_quat();
    // World frames of the start pose (f64, as the solver sees them).
    let chain = Chain::from_root(skeleton, joint, &[joint]).ok()?;
    let solver = Solver::new(
        skeleton,
        chain.clone(),
        Settings::for_skeleton(skeleton, Param::Euler),
    )
    .ok()?;
    let probe = [Effector::at_joint(hand, DVec3::ZERO)];
    let st = solver.state(pose_ref(&start), &probe).ok()?;
    let cols = st.angular_columns(0);
    let parent_q = skeleton.joints[joint]
        .parent
        .map_or(DQuat::IDENTITY, |p| st.world_q[p]);
    // The surviving directions are the first and second columns (the third equals the first).
    let lost_axis = (parent_q * cols[0].cross(cols[1])).try_normalize()?;
    let pivot = st.world_p[joint];
    let hand_pos = st.effector_position(0);
    let target = pivot + DQuat::from_axis_angle(lost_axis, 40f64.to_radians()) * (hand_pos - pivot);
    Some(GimbalTrap {
        start,
        joint,
        chain,
        effector: Effector::at_joint(hand, target),
        lost_axis,
        explanation: "Shoulder Euler middle angle at 90°: its first and third axes coincide, so \
                      no Euler angle can swing the arm toward this target; expmap has no such axis.",
    })
}

/// Where an effector can get to when every joint of its chain turns freely: any point whose
/// distance from the chain's top pivot (the highest active joint above the effector, which stays
/// put) lies between `near` and `far`. The stretches between consecutive active pivots, and
/// from the last to the effector's point, are rigid: `far` is their sum, `near` what the
/// longest leaves when the others fold back along it. With one active joint the two are
/// equal, a sphere's surface (the gimbal trap's shoulder turns a rigid arm).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Reach {
    /// The top pivot (world, skeleton units).
    pub centre: DVec3,
    /// Least distance from it.
    pub near: f64,
    /// Greatest distance from it.
    pub far: f64,
}

impl Reach {
    /// The reach of `effector` from pose `start` with `chain`'s joints free; `None` when no
    /// joint above it may move (or its joint is not in the skeleton).
    pub fn of(
        skeleton: &Skeleton,
        chain: &Chain,
        start: PoseRef<'_>,
        effector: &Effector,
    ) -> Option<Reach> {
        // The solver's forward pass, in f64: a target on the reach stays on it to rounding.
        let n = skeleton.joint_count().min(start.rotations.len());
        let (mut q, mut p) = (vec![DQuat::IDENTITY; n], vec![DVec3::ZERO; n]);
        for j in 0..n {
            let (t, r) = (
                start.translations[j].as_dvec3(),
                start.rotations[j].as_dquat(),
            );
            (p[j], q[j]) = match skeleton.joints[j].parent {
                Some(parent) => (p[parent] + q[parent] * t, q[parent] * r),
                None => (t, r),
            };
        }
        let at = |j: usize, point: DVec3| p[j] + q[j] * point;
        if effector.joint >= n {
            return None;
        }
        let mut point = at(effector.joint, effector.point);
        let (mut sum, mut longest, mut centre) = (0.0f64, 0.0f64, None);
        let mut j = Some(effector.joint);
        while let Some(k) = j {
            if chain.active.get(k).copied().unwrap_or(false) {
                let pivot = at(k, DVec3::ZERO);
                let d = (point - pivot).length();
                sum += d;
                longest = longest.max(d);
                point = pivot;
                centre = Some(pivot);
            }
            j = skeleton.joints[k].parent;
        }
        Some(Reach {
            centre: centre?,
            near: (2.0 * longest - sum).max(0.0),
            far: sum,
        })
    }

    /// The reachable point nearest `target`, on the line from the centre through it: the
    /// target itself within reach (to a hundred-thousandth of `far`: an f32 pose's rounding),
    /// else at `near`, or a thousandth inside
    /// `far`, where the chain is not quite straight and a solve still converges.
    pub fn nearest(&self, target: DVec3) -> DVec3 {
        let offset = target - self.centre;
        let d = offset.length();
        if (d - d.clamp(self.near, self.far)).abs() <= 1e-5 * self.far {
            return target;
        }
        let aim = if d > self.far {
            (self.far * (1.0 - 1e-3)).max(self.near)
        } else {
            self.near
        };
        match offset.try_normalize() {
            Some(dir) => self.centre + dir * aim,
            None => target,
        }
    }
}

/// The rest pose: every joint at its offset, every rotation the identity (the root too). The
/// trap preset's start; a neutral start for the demo when no clip is loaded.
pub fn rest_pose(skeleton: &Skeleton) -> Pose {
    Pose {
        translations: skeleton.joints.iter().map(|j| j.offset).collect(),
        rotations: vec![glam::Quat::IDENTITY; skeleton.joint_count()],
    }
}

/// A borrowed view of an owned pose.
pub fn pose_ref(pose: &Pose) -> PoseRef<'_> {
    pose.view()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A seeded Jᵀ (n columns of J × m rows) with entries in [−1, 1], and e.
    fn problem(n: usize, m: usize, seed: u64) -> (DMatrix<f64>, DVector<f64>) {
        let mut x = seed;
        let mut next = move || {
            x = x
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (x >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        let jac_t = DMatrix::from_fn(n, m, |_, _| next());
        let err = DVector::from_fn(m, |_, _| next());
        (jac_t, err)
    }

    /// Both DLS forms give the same step, whichever is smaller, for more rows than columns (many
    /// targets) and fewer (the usual few effectors on a whole body).
    #[test]
    fn dls_forms_agree() {
        for (n, m, seed) in [(12, 30, 1), (30, 12, 2), (9, 9, 3), (93, 600, 4)] {
            let (jac_t, err) = problem(n, m, seed);
            let rows = dls_step_in(&jac_t, &err, 0.3, true).expect("factorises");
            let cols = dls_step_in(&jac_t, &err, 0.3, false).expect("factorises");
            let scale = rows.amax().max(1e-300);
            assert!((rows - cols).amax() <= 1e-10 * scale, "n {n}, m {m}");
        }
    }

    /// Both SDLS forms give the same step.
    #[test]
    fn sdls_forms_agree() {
        for (n, m, seed) in [(12, 30, 5), (30, 12, 6), (9, 9, 7)] {
            let (jac_t, err) = problem(n, m, seed);
            let blocks: Vec<usize> = (0..m / 3).map(|b| 3 * b).collect();
            let rows = sdls_step_in(&jac_t, &err, &blocks, 0.4, true).expect("eigen");
            let cols = sdls_step_in(&jac_t, &err, &blocks, 0.4, false).expect("eigen");
            assert!(
                (&rows - &cols).amax() <= 1e-9,
                "n {n}, m {m}: {rows} vs {cols}"
            );
        }
    }
}
