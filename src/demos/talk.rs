//! The talk as data: for every entry of the registry, the claims it shows with their verdicts
//! measured by the claims engine ([`crate::claims::check`]) on the clip it opens with, its title
//! card (the talk's sentence, then each claim's verdict and, where it does not simply hold, the
//! engine's own line on when it does) and its speaker notes (those verdicts first, then the
//! presenter's hand-written guidance).
//!
//! These functions build it ([`Card::of`], [`warnings`], [`notes`], [`to_json`]); the window's title cards, the presenter's window, the
//! conclusion's table, `kaiten shot`, `kaiten record` and `kaiten talk --json` all read it, so
//! no screen can say what the measurements deny: the words of a verdict and of its condition
//! exist once, in the claims rows.

use super::demo::{Entry, Kind, Talk};
use crate::claims::measured::Measured;
use crate::claims::{Figure, Verdict};
use crate::mocap::procedural::Builtin;
use crate::text::{Lang, Message, Tr};
use serde_json::json;

crate::text::table! {
    /// The words the talk's data adds around the claims engine's (crate::text).
    pub TEXT: Strings {
        measuring: "measuring…", "測定中…";
        note_verdict: "{verdict}: “{claim}” — {why}", "{verdict}：「{claim}」— {why}";
    }
}

/// The built-in clips the entries of `talk` that name claims open with, each once.
pub fn clips(talk: Talk) -> Vec<Builtin> {
    let mut clips = Vec::new();
    for entry in talk.iter().filter(|e| !e.claims.is_empty()) {
        if !clips.contains(&entry.clip) {
            clips.push(entry.clip);
        }
    }
    clips
}

/// Every claim measured on every clip of [`clips`]; `timings` runs the FK timing.
pub fn measure(talk: Talk, timings: bool) -> Measured {
    Measured::measure(&clips(talk), timings)
}

/// What a title card or a conclusion row says about one claim.
#[derive(Clone, Debug, PartialEq)]
pub struct ClaimShown {
    /// The claim's id, as `kaiten claims` prints it.
    pub id: &'static str,
    /// Its verdict; `None` while it is being measured.
    pub verdict: Option<Verdict>,
    /// The engine's line on why or when (its condition where it is conditional); `None` while
    /// it is being measured.
    pub why: Option<Message>,
    /// The row's figures the line quotes (empty while it is being measured).
    pub figures: Vec<Figure>,
}

impl ClaimShown {
    /// Claim `id` on `clip` as `measured` has it.
    pub fn of(id: &'static str, clip: Builtin, measured: &Measured) -> Self {
        match measured.row(clip, id) {
            Some(row) => Self {
                id,
                verdict: Some(row.verdict),
                why: Some(row.why.clone()),
                figures: row.figures.clone(),
            },
            None => Self {
                id,
                verdict: None,
                why: None,
                figures: Vec::new(),
            },
        }
    }

    /// The verdict in words in `lang`, or "measuring…".
    pub fn verdict_text(&self, lang: Lang) -> &'static str {
        self.verdict.map_or(TEXT.measuring, Verdict::text).of(lang)
    }

    /// The condition to show, in `lang`: the engine's line where the verdict is not "holds".
    pub fn condition(&self, lang: Lang) -> Option<String> {
        match (self.verdict, &self.why) {
            (Some(Verdict::Holds), _) | (None, _) | (_, None) => None,
            (Some(_), Some(why)) => Some(why.of(lang)),
        }
    }
}

/// A demo's title card: the talk's sentence, the clip it is measured on and the verdict of
/// each claim it shows.
#[derive(Clone, Debug, PartialEq)]
pub struct Card {
    /// The talk's sentence, in its own words.
    pub text: Tr,
    /// The built-in clip the demo opens with.
    pub clip: Builtin,
    /// Each claim of the entry, in its order.
    pub claims: Vec<ClaimShown>,
}

impl Card {
    /// The card of `entry` (a demo), with `measured`'s verdicts; `None` for a screen.
    pub fn of(entry: &Entry, measured: &Measured) -> Option<Self> {
        let Kind::Demo { claim } = entry.kind else {
            return None;
        };
        Some(Self {
            text: claim,
            clip: entry.clip,
            claims: shown(entry, measured),
        })
    }

    /// The card's verdict: the weakest of its claims' (does not hold, then conditional, then
    /// holds); `None` while one is being measured or when it shows no claim.
    pub fn verdict(&self) -> Option<Verdict> {
        let verdicts: Option<Vec<Verdict>> = self.claims.iter().map(|c| c.verdict).collect();
        weakest(&verdicts?)
    }

    /// The conditions of its claims that do not simply hold, in `lang`, one after another.
    pub fn condition(&self, lang: Lang) -> Option<String> {
        let lines: Vec<String> = self
            .claims
            .iter()
            .filter_map(|c| c.condition(lang))
            .collect();
        (!lines.is_empty()).then(|| lines.join(" / "))
    }
}

/// The weakest of `verdicts`; `None` for none.
fn weakest(verdicts: &[Verdict]) -> Option<Verdict> {
    let rank = |v: &Verdict| match v {
        Verdict::Holds => 0,
        Verdict::Conditional => 1,
        Verdict::DoesNotHold => 2,
    };
    verdicts.iter().copied().max_by_key(rank)
}

/// Each claim of `entry` on its clip.
pub fn shown(entry: &Entry, measured: &Measured) -> Vec<ClaimShown> {
    entry
        .claims
        .iter()
        .map(|id| ClaimShown::of(id, entry.clip, measured))
        .collect()
}

/// The lines the speaker notes of `entry` lead with, in `lang`: each of its claims that is
/// conditional or does not hold, its verdict, the claim as the talk states it (not its id: the
/// presenter reads it out) and the engine's line with the figure and the condition. Empty when
/// they all hold (or are still being measured).
pub fn warnings(entry: &Entry, measured: &Measured, lang: Lang) -> Vec<String> {
    shown(entry, measured)
        .iter()
        .filter_map(|c| {
            let why = c.condition(lang)?;
            let claim = measured.row(entry.clip, c.id)?.claim;
            Some(
                TEXT.note_verdict
                    .msg()
                    .with("verdict", c.verdict_text(lang))
                    .with("claim", claim.of(lang))
                    .with("why", why)
                    .of(lang),
            )
        })
        .collect()
}

/// The speaker notes of `entry` in `lang`: [`warnings`] first, then the presenter's own.
pub fn notes(entry: &Entry, measured: &Measured, lang: Lang) -> String {
    let mut lines = warnings(entry, measured, lang);
    lines.push(entry.notes.of(lang).to_string());
    lines.join("\n\n")
}

/// The talk as `kaiten talk --json` prints it: `{"entries": [...]}` in talk order, each entry
/// `{id, kind, minutes, title, claims, card, notes}` in `lang`; a screen's card is `null`.
pub fn to_json(talk: Talk, measured: &Measured, lang: Lang) -> serde_json::Value {
    let entries: Vec<serde_json::Value> = talk
        .iter()
        .map(|entry| {
            let card = Card::of(entry, measured).map(|card| {
                let verdicts: serde_json::Map<String, serde_json::Value> = card
                    .claims
                    .iter()
                    .map(|c| {
                        let v = c.verdict.map_or(json!(null), |v| json!(v.id()));
                        (c.id.to_string(), v)
                    })
                    .collect();
                json!({
                    "text": card.text.of(lang),
                    "clip": card.clip.id(),
                    "verdict": card.verdict().map(Verdict::id),
                    "verdicts": verdicts,
                    "condition": card.condition(lang),
                })
            });
            json!({
                "id": entry.id,
                "kind": match entry.kind {
                    Kind::Screen => "screen",
                    Kind::Demo { .. } => "demo",
                },
                "minutes": entry.minutes,
                "title": entry.title.of(lang),
                "claims": entry.claims,
                "card": card,
                "notes": notes(entry, measured, lang),
            })
        })
        .collect();
    json!({ "entries": entries })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::demos::REGISTRY;

    #[test]
    fn the_weakest_verdict_wins_and_none_is_none() {
        use Verdict::*;
        assert_eq!(weakest(&[Holds, Conditional, Holds]), Some(Conditional));
        assert_eq!(weakest(&[Conditional, DoesNotHold]), Some(DoesNotHold));
        assert_eq!(weakest(&[Holds]), Some(Holds));
        assert_eq!(weakest(&[]), None);
    }

    /// Before anything is measured every claim of every card is "measuring…" and no note
    /// warns (there is nothing to warn of yet).
    #[test]
    fn unmeasured_claims_show_as_being_measured() {
        let nothing = Measured::default();
        let fk = REGISTRY
            .iter()
            .find(|e| e.id == "fk-speed")
            .expect("fk-speed");
        let card = Card::of(fk, &nothing).expect("a demo has a card");
        assert_eq!(card.verdict(), None);
        for c in &card.claims {
            assert_eq!(c.verdict_text(Lang::En), "measuring…");
            assert_eq!(c.verdict_text(Lang::Ja), "測定中…");
        }
        assert!(warnings(fk, &nothing, Lang::En).is_empty());
        assert_eq!(notes(fk, &nothing, Lang::Ja), fk.notes.ja);
    }
}
