//! Claims, checked: every claim of the talk measured on a clip, with a verdict.
//!
//! [`check`] returns one [`ClaimRow`] per claim (the talk's statement, the figures measured, the
//! thresholds the verdict is read against, the verdict and one line saying why or when), in the
//! talk's order. `kaiten claims` prints them, the `claims` screen shows them live.
//!
//! Every figure comes from the library function the matching demo calls (composition error,
//! slerp and the other interpolations, the averages of [`crate::rotation::average`], the FK
//! layouts, the IK solver, the blend space, the smoothing session, PCA, the codec, the rigid-body
//! integrators); nothing is computed a second way here. Rows about the talk's fixed examples
//! measure the demos' own inputs (the composition pair, the interpolation keys, the averaging
//! presets, the turning pair, the gimbal trap, the spin presets); rows about animation data
//! measure the clip. Deterministic except the figures of kind [`FigureKind::Timing`].
//!
//! Some figures depend on the Euler channel order the clip is stored in (raw or unwrapped
//! Euler curves are coordinates in that order): they are marked [`FigureKind::ChannelOrder`],
//! and only the others are promised to survive rewriting the clip in another order.
//!
//! Where it sits (docs/architecture.md): between the
//! demos and the algorithms (`demos → claims → anim, physics, rotation`) because a claim spans
//! several of them and the `claims` screen and the CLI must show the same rows. Its words are
//! in [`text`], with their Japanese, so that the string table can take them over.

mod animation;
pub mod measured;
mod representations;
pub mod text;

use crate::mocap::Motion;
use crate::text::{Message, Tr};
use serde::Serialize;
use serde_json::json;
use std::fmt::Display;
use text::TEXT;

/// The claims' ids, as `kaiten claims` prints them: the rows carry them and the talk's entries
/// name them ([`crate::demos::Entry::claims`]), so that a typo is a compile error.
pub mod ids {
    /// Composing matrices or quaternions depends on the order; adding expmaps does not.
    pub const COMPOSITION_ORDER: &str = "composition-order";
    /// Adding expmaps approximates composition, exactly at 0.
    pub const EXPMAP_ADDITION_ERROR: &str = "expmap-addition-error";
    /// Only slerp runs at constant angular speed.
    pub const SLERP_CONSTANT_SPEED: &str = "slerp-constant-speed";
    /// Linear Euler interpolation leaves the great arc.
    pub const EULER_LEAVES_ARC: &str = "euler-leaves-arc";
    /// The talk's blend against the normalised matrix sum.
    pub const BLEND_VS_MATRIX_SUM: &str = "blend-vs-matrix-sum";
    /// The talk's blend against the normalised quaternion sum.
    pub const BLEND_VS_QUATERNION_SUM: &str = "blend-vs-quaternion-sum";
    /// The talk's blend against the expmap sum about the identity.
    pub const BLEND_VS_EXPMAP_SUM: &str = "blend-vs-expmap-sum";
    /// Euler angles lose a degree of freedom at gimbal lock; expmap does not.
    pub const GIMBAL_LOCK: &str = "gimbal-lock";
    /// A vector3 + quaternion pose is smaller than a 4×4 matrix.
    pub const FK_POSE_BYTES: &str = "fk-pose-bytes";
    /// FK is faster with vector3 + quaternion poses (a timing).
    pub const FK_SPEED: &str = "fk-speed";
    /// Euler-parameterised IK stalls in the gimbal trap where expmap converges.
    pub const IK_GIMBAL_TRAP: &str = "ik-gimbal-trap";
    /// Blending sequences by raw Euler channels breaks.
    pub const BLEND_RAW_EULER: &str = "blend-raw-euler";
    /// Blending joint rotations as matrices loses a skinned limb's volume; as rotations it keeps it.
    pub const SKINNING_VOLUME: &str = "skinning-volume";
    /// Smoothing raw Euler channels makes wrap artefacts.
    pub const SMOOTHING_WRAPS: &str = "smoothing-wraps";
    /// PCA of expmap curves loses less than PCA of Euler curves.
    pub const PCA_EXPMAP_VS_EULER: &str = "pca-expmap-vs-euler";
    /// In an engine codec, expmap compresses better than Euler angles and quaternions at equal
    /// error.
    pub const CODEC_EXPMAP_VS_EULER: &str = "codec-expmap-vs-euler";
    /// The quaternion + exp step keeps the rigid body's angular momentum.
    pub const RIGID_BODY_MOMENTUM: &str = "rigid-body-momentum";
    /// Every id, in the talk's order (the order of [`super::check`]).
    pub const ALL: [&str; 17] = [
        COMPOSITION_ORDER,
        EXPMAP_ADDITION_ERROR,
        SLERP_CONSTANT_SPEED,
        EULER_LEAVES_ARC,
        BLEND_VS_MATRIX_SUM,
        BLEND_VS_QUATERNION_SUM,
        BLEND_VS_EXPMAP_SUM,
        GIMBAL_LOCK,
        FK_POSE_BYTES,
        FK_SPEED,
        IK_GIMBAL_TRAP,
        BLEND_RAW_EULER,
        SKINNING_VOLUME,
        SMOOTHING_WRAPS,
        PCA_EXPMAP_VS_EULER,
        CODEC_EXPMAP_VS_EULER,
        RIGID_BODY_MOMENTUM,
    ];
}

/// A verdict on a claim, on the data at hand.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Verdict {
    /// The figures are on the claim's side of every threshold.
    Holds,
    /// It holds only under a condition the `why` line states (a spread, a k, a clip).
    Conditional,
    /// The figures are on the other side.
    DoesNotHold,
}

impl Verdict {
    /// `holds`, `conditional` or `does-not-hold`, as in JSON.
    pub fn id(self) -> &'static str {
        match self {
            Verdict::Holds => "holds",
            Verdict::Conditional => "conditional",
            Verdict::DoesNotHold => "does-not-hold",
        }
    }

    /// The verdict in words.
    pub fn text(self) -> Tr {
        match self {
            Verdict::Holds => TEXT.holds,
            Verdict::Conditional => TEXT.conditional,
            Verdict::DoesNotHold => TEXT.does_not_hold,
        }
    }
}

/// What kind of number a figure is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FigureKind {
    /// Deterministic and independent of how the clip's channels are stored.
    Quantity,
    /// Deterministic, but a coordinate of the clip's own Euler channel order (raw or unwrapped
    /// Euler curves): rewriting the clip in another order changes it.
    ChannelOrder,
    /// A wall-clock measurement: differs run to run and machine to machine.
    Timing,
}

impl FigureKind {
    /// `quantity`, `channel-order` or `timing`, as in JSON.
    pub fn id(self) -> &'static str {
        match self {
            FigureKind::Quantity => "quantity",
            FigureKind::ChannelOrder => "channel-order",
            FigureKind::Timing => "timing",
        }
    }
}

/// One measured figure of a row.
#[derive(Clone, Debug, PartialEq)]
pub struct Figure {
    /// Stable kebab-case id within the row (the screen's readout is `ROW-FIGURE`).
    pub id: &'static str,
    /// What it is.
    pub name: Tr,
    /// The value.
    pub value: f64,
    /// Its unit ("" for a plain number).
    pub unit: &'static str,
    /// Deterministic or a timing, and whether it depends on the channel order.
    pub kind: FigureKind,
    /// A whole number (a count of joints, iterations, values of k).
    pub count: bool,
}

impl Figure {
    /// The value as a person reads it, with its unit (the readouts' display rule).
    pub fn display(&self) -> String {
        if self.count {
            crate::readout::Value::Count(self.value as u64).display()
        } else {
            crate::readout::Value::Quantity {
                value: self.value,
                unit: self.unit,
            }
            .display()
        }
    }
}

/// A threshold a verdict is read against, stated in the output.
#[derive(Clone, Debug, PartialEq)]
pub struct Threshold {
    /// What crosses it, and which way.
    pub name: Tr,
    /// The value.
    pub value: f64,
    /// Its unit.
    pub unit: &'static str,
}

/// A deterministic figure of a row (the two parts' rows build theirs with these).
fn figure(id: &'static str, name: Tr, value: f64, unit: &'static str) -> Figure {
    Figure {
        id,
        name,
        value,
        unit,
        kind: FigureKind::Quantity,
        count: false,
    }
}

/// A count (shown and written as a whole number).
fn count(id: &'static str, name: Tr, n: usize) -> Figure {
    Figure {
        count: true,
        ..figure(id, name, n as f64, "")
    }
}

/// A threshold stated in a row.
fn threshold(name: Tr, value: f64, unit: &'static str) -> Threshold {
    Threshold { name, value, unit }
}

/// One curve of a sweep.
#[derive(Clone, Debug, PartialEq)]
pub struct Series {
    /// What it measures.
    pub name: Tr,
    /// (x, y) points.
    pub points: Vec<[f64; 2]>,
}

/// A claim's figure measured over a range of its condition.
#[derive(Clone, Debug, PartialEq)]
pub struct Sweep {
    /// What varies.
    pub x: Tr,
    /// Its unit.
    pub x_unit: &'static str,
    /// The unit of every series' y.
    pub y_unit: &'static str,
    /// The curves.
    pub series: Vec<Series>,
    /// Where the claim's figure crosses the other (the x of the first crossing), if it does.
    pub crossover: Option<f64>,
}

/// One claim of the talk, measured.
#[derive(Clone, Debug, PartialEq)]
pub struct ClaimRow {
    /// Stable kebab-case id.
    pub id: &'static str,
    /// The claim as the talk states it.
    pub claim: Tr,
    /// What was measured (this clip, or a demo's fixed example).
    pub input: String,
    /// The figures, with units.
    pub figures: Vec<Figure>,
    /// The thresholds the verdict reads them against.
    pub thresholds: Vec<Threshold>,
    /// The verdict.
    pub verdict: Verdict,
    /// One line: why, or when (the condition, where the verdict is conditional), with its
    /// figures, in either language: the title cards and the speaker notes show it as it is.
    pub why: Message,
    /// The claim's condition swept, where it has one.
    pub sweep: Option<Sweep>,
}

impl ClaimRow {
    /// The value of figure `id`; the error lists the figures there are (what a test prints).
    pub fn figure(&self, id: &str) -> Result<f64, String> {
        self.figures
            .iter()
            .find(|f| f.id == id)
            .map(|f| f.value)
            .ok_or_else(|| {
                let ids: Vec<&str> = self.figures.iter().map(|f| f.id).collect();
                format!("claim {:?} has no figure {id:?}; it has {ids:?}", self.id)
            })
    }

    /// The value of threshold number `index` (in the order of [`ClaimRow::thresholds`]).
    pub fn threshold(&self, index: usize) -> f64 {
        self.thresholds[index].value
    }

    /// The JSON object of `kaiten claims --json`.
    pub fn to_json(&self) -> serde_json::Value {
        let figures: Vec<_> = self
            .figures
            .iter()
            .map(|f| {
                let value = if f.count {
                    json!(f.value as u64)
                } else {
                    json!(f.value)
                };
                json!({"id": f.id, "name": f.name.get(), "value": value, "unit": f.unit, "kind": f.kind.id()})
            })
            .collect();
        let thresholds: Vec<_> = self
            .thresholds
            .iter()
            .map(|t| json!({"name": t.name.get(), "value": t.value, "unit": t.unit}))
            .collect();
        let sweep = self.sweep.as_ref().map(|s| {
            json!({
                "x": s.x.get(),
                "x_unit": s.x_unit,
                "y_unit": s.y_unit,
                "crossover": s.crossover,
                "series": s.series.iter().map(|c| json!({"name": c.name.get(), "points": c.points})).collect::<Vec<_>>(),
            })
        });
        json!({
            "id": self.id,
            "claim": self.claim.get(),
            "input": self.input,
            "figures": figures,
            "thresholds": thresholds,
            "verdict": self.verdict.id(),
            "why": self.why.get(),
            "sweep": sweep,
        })
    }
}

/// Whether claim `id`'s verdict rests on a wall-clock timing: measured only with
/// [`Options::timings`], so a screen shows it as still being measured until a timed check is in.
pub fn needs_timing(id: &str) -> bool {
    id == ids::FK_SPEED
}

/// What the checks need besides the clip.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Options {
    /// Centimetres per file length unit, for the figures in cm (see [`crate::anim::measure`]).
    pub cm_per_unit: f64,
    /// Run the FK timing (wall clock); off, the speed row says it was not timed.
    pub timings: bool,
}

/// Every claim of the talk measured on `motion`, in the talk's order.
pub fn check(motion: &Motion, options: &Options) -> Vec<ClaimRow> {
    check_each(motion, options, &mut |_| {})
}

/// How many rows [`check`] gives: the total of a progress count.
pub const ROWS: usize = 17;

/// [`check`], calling `each` with every row as soon as it is measured (the CLI's progress bar).
pub fn check_each(
    motion: &Motion,
    options: &Options,
    each: &mut dyn FnMut(&ClaimRow),
) -> Vec<ClaimRow> {
    let mut rows = representations::rows(motion, each);
    rows.extend(animation::rows(motion, options, each));
    debug_assert_eq!(rows.len(), ROWS);
    rows
}

/// `row`, after telling `each` of it.
fn seen(each: &mut dyn FnMut(&ClaimRow), row: ClaimRow) -> ClaimRow {
    each(&row);
    row
}

/// The first x at which `a` rises more than `margin` above `b` (linear between samples): where
/// the claim's figure `a` stops being the better one. Both series sample the same x values.
fn first_crossing(a: &[[f64; 2]], b: &[[f64; 2]], margin: f64) -> Option<f64> {
    let gap: Vec<(f64, f64)> = a
        .iter()
        .zip(b)
        .map(|(p, q)| (p[0], p[1] - q[1] - margin))
        .collect();
    gap.windows(2).find_map(|w| {
        let ((x0, d0), (x1, d1)) = (w[0], w[1]);
        (d0 <= 0.0 && d1 > 0.0).then(|| x0 + (x1 - x0) * (-d0) / (d1 - d0))
    })
}

/// `text` in the current language with each `{name}` of `values` filled in.
fn fill(text: Tr, values: &[(&str, String)]) -> String {
    let args: Vec<(&str, &dyn Display)> = values
        .iter()
        .map(|(k, v)| (*k, v as &dyn Display))
        .collect();
    text.fill(&args)
}

/// `text` with each `{name}` of `values` filled in, kept in both languages (a row's `why`).
fn say(text: Tr, values: &[(&'static str, String)]) -> Message {
    values.iter().fold(text.msg(), |m, (k, v)| m.with(k, v))
}

/// `value` with the display rule of the readouts (four significant digits, never "-0").
fn shown(value: f64) -> String {
    crate::readout::format_number(value)
}
