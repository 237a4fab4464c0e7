//! The talk's claims rows measured once on the built-in clips the talk's entries open with:
//! what the title cards, the notes and the conclusion read (`demos::talk` builds them), kept
//! apart from the entries so the demos' shared state can hold it.

use super::{ClaimRow, Options};
use crate::anim::measure::CM_PER_CMU_UNIT;
use crate::mocap::procedural::Builtin;

/// Whether the claims that rest on a timing ([`super::needs_timing`]) were timed.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Timing {
    /// Not timed, and not going to be: their rows say so (`kaiten claims --no-timing`, the
    /// deterministic mode of the snapshots).
    #[default]
    Off,
    /// Being timed: a screen shows them as still being measured.
    Pending,
    /// Timed.
    Done,
}

/// The claims rows of the talk, measured on the built-in clips its entries open with. Empty
/// until measured: every claim then shows as being measured.
#[derive(Clone, Debug, Default)]
pub struct Measured {
    clips: Vec<(Builtin, Vec<ClaimRow>)>,
    timing: Timing,
}

impl Measured {
    /// Every claim measured on every clip of `clips`; `timings` runs the FK timing (a release
    /// build's seconds), otherwise the timed rows say they were not timed.
    pub fn measure(clips: &[Builtin], timings: bool) -> Self {
        let options = Options {
            cm_per_unit: CM_PER_CMU_UNIT,
            timings,
        };
        let clips = clips
            .iter()
            .copied()
            .map(|clip| (clip, super::check(&clip.motion(), &options)))
            .collect();
        Self {
            clips,
            timing: if timings { Timing::Done } else { Timing::Off },
        }
    }

    /// These rows, with their timed claims marked as still being timed (the window shows the
    /// untimed rows at once and the timed ones when they come).
    pub fn timing_pending(self) -> Self {
        Self {
            timing: Timing::Pending,
            ..self
        }
    }

    /// True until the rows are in.
    pub fn is_empty(&self) -> bool {
        self.clips.is_empty()
    }

    /// Whether the timed claims were timed.
    pub fn timing(&self) -> Timing {
        self.timing
    }

    /// The row of claim `id` measured on `clip`, if it was measured (and, for a timed claim
    /// while the timing runs, `None`).
    pub fn row(&self, clip: Builtin, id: &str) -> Option<&ClaimRow> {
        if self.timing == Timing::Pending && super::needs_timing(id) {
            return None;
        }
        self.clips
            .iter()
            .find(|(c, _)| *c == clip)
            .and_then(|(_, rows)| rows.iter().find(|r| r.id == id))
    }
}
