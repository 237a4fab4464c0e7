//! `claims`: the talk's claims checked on the clip on show, the table `kaiten claims` prints
//! ([`crate::claims::check`]), live. Each row: the verdict, the claim, what was measured, the
//! thresholds and why; its figures are the readouts below (ids `CLAIM-FIGURE`, and
//! `CLAIM-verdict`). The 3D view shows the clip's first frame. ⏷ and ⏶ step through the rows,
//! the one pointed at framed and scrolled into view, so the presenter (or the screen's script)
//! can walk the audience down the table.
//!
//! A motion opened anywhere becomes the clip measured here, but [`Demo::open_motion`] answers
//! false, so that the shell takes the file to the motion viewer, the last demo that shows
//! motions. The rows are computed on a [`Worker`] (about a second
//! for a CMU file in a debug build), in the language on show, and again when it changes. The
//! FK timing is left out: the screen is deterministic, and the speed row says it was not timed.

use super::demo::{Demo, DemoKey, Entry, Kind, Shared};
use super::lineup::WorkingClip;
use super::script::{Act, Script, at};
use crate::anim::fk;
use crate::claims::text::TEXT;
use crate::claims::{self, ClaimRow, FigureKind, Options, Verdict};
use crate::mocap::Motion;
use crate::mocap::procedural::Builtin;
use crate::readout::{Readout, Value};
use crate::render::DrawData;
use crate::text::{Lang, lang, set_lang};
use crate::ui::palette::egui_color;
use crate::ui::palette::{self, EXPMAP_WHITE, JOINT_RADIUS_FACTOR};
use crate::ui::worker::Worker;
use glam::Vec3;

/// Rows computed for one clip (its generation) in one language.
struct Checked {
    generation: u64,
    lang: Lang,
    rows: Vec<ClaimRow>,
}

/// The claims screen.
pub struct ClaimsDemo {
    source: WorkingClip,
    checked: Option<Checked>,
    requested: Option<(u64, Lang)>,
    worker: Worker<Checked>,
    /// The clip's first frame, drawn in the 3D view.
    positions: Vec<Vec3>,
    parents: Vec<Option<usize>>,
    /// The row pointed at (⏷ ⏶), framed; none until a key picks one.
    selected: Option<usize>,
    /// The selection moved: the next frame scrolls its row into view.
    scroll: bool,
}

impl Default for ClaimsDemo {
    fn default() -> Self {
        Self::new()
    }
}

/// The claims screen in the talk's registry.
pub const ENTRY: Entry = Entry {
    id: "claims",
    title: TEXT.screen_title,
    kind: Kind::Demo { claim: TEXT.claim },
    notes: TEXT.speaker_notes,
    minutes: 2.0,
    claims: &[],
    clip: Builtin::Dance,
    keys: KEYS,
    script: SCRIPT,
    build: || Box::new(ClaimsDemo::new()),
    strings: || TEXT.entries(),
};
/// The performance: the claims computed, then the table walked down a row at a time, each
/// one framed and scrolled into view.
const SCRIPT: Script = Script {
    secs: 12.0,
    steps: &[
        at(1.0, Act::Key(egui::Key::ArrowDown)),
        at(2.5, Act::Key(egui::Key::ArrowDown)),
        at(4.0, Act::Key(egui::Key::ArrowDown)),
        at(5.5, Act::Key(egui::Key::ArrowDown)),
        at(7.0, Act::Key(egui::Key::ArrowDown)),
        at(8.5, Act::Key(egui::Key::ArrowDown)),
        at(10.0, Act::Key(egui::Key::ArrowDown)),
    ],
};

/// The keys this screen takes.
const KEYS: &[DemoKey] = &[DemoKey::new(
    &[egui::Key::ArrowUp, egui::Key::ArrowDown],
    TEXT.key_rows,
)];

/// A verdict's colour in the table (and on the title cards and the conclusion).
pub fn verdict_color(v: Verdict) -> egui::Color32 {
    match v {
        Verdict::Holds => egui_color(palette::LOG_GREEN),
        Verdict::Conditional => palette::WARNING_AMBER,
        Verdict::DoesNotHold => palette::ERROR_RED,
    }
}

impl ClaimsDemo {
    /// The screen on the built-in dance; nothing is computed until it is first updated.
    pub fn new() -> Self {
        let mut demo = Self {
            source: WorkingClip::builtin(),
            checked: None,
            requested: None,
            worker: Worker::default(),
            positions: Vec::new(),
            parents: Vec::new(),
            selected: None,
            scroll: false,
        };
        demo.pose_first_frame();
        demo
    }

    fn pose_first_frame(&mut self) {
        let m = &self.source.motion;
        self.positions = fk::world_positions(&m.skeleton, m.clip.frame(0));
        self.parents = m.skeleton.point_parents();
    }

    /// The rows on show, if computed for the current clip and language.
    pub fn rows(&self) -> Option<&[ClaimRow]> {
        self.checked
            .as_ref()
            .filter(|c| c.generation == self.source.generation && c.lang == lang())
            .map(|c| c.rows.as_slice())
    }

    fn row_ui(ui: &mut egui::Ui, row: &ClaimRow) {
        crate::ui::wrap::colored(
            ui,
            verdict_color(row.verdict),
            egui::RichText::new(row.verdict.text().get()).strong(),
        );
        // The row is titled with the claim itself in both languages: an id (what `kaiten
        // claims` prints) is the CLI's name, not the audience's.
        crate::ui::wrap::rich(ui, row.claim.get());
        crate::ui::wrap::small(ui, &row.input);
        let thresholds: Vec<String> = row
            .thresholds
            .iter()
            .map(|t| {
                let value = Value::Quantity {
                    value: t.value,
                    unit: t.unit,
                };
                format!("{} {}", t.name.get(), value.display())
            })
            .collect();
        if !thresholds.is_empty() {
            crate::ui::wrap::small(
                ui,
                format!("{}: {}", TEXT.thresholds.get(), thresholds.join("; ")),
            );
        }
        crate::ui::wrap::rich(ui, egui::RichText::new(row.why.get()).italics());
    }
}

impl Demo for ClaimsDemo {
    fn update(&mut self, _dt_secs: f32) {
        if let Some(done) = self.worker.poll() {
            self.checked = Some(done);
        }
        let want = (self.source.generation, lang());
        if self.rows().is_none() && self.requested != Some(want) {
            self.requested = Some(want);
            let motion = self.source.motion.clone();
            let options = Options {
                cm_per_unit: self.source.cm_per_unit,
                timings: false,
            };
            let (generation, language) = want;
            self.worker
                .request(TEXT.screen_running.get(), move |progress| {
                    set_lang(language);
                    progress.set_total(claims::ROWS);
                    Checked {
                        generation,
                        lang: language,
                        rows: claims::check_each(&motion, &options, &mut |_| progress.step()),
                    }
                });
        }
    }

    fn ui(&mut self, ui: &mut egui::Ui, _shared: &Shared) {
        crate::ui::wrap::heading(ui, TEXT.screen_title.get());
        crate::ui::wrap::rich(ui, TEXT.screen_intro.get());
        if self.source.ui(ui) {
            self.pose_first_frame();
        }
        self.worker.status_ui(ui);
        let scroll = self.rows().is_some() && std::mem::take(&mut self.scroll);
        let selected = self.selected;
        let Some(rows) = self.rows() else { return };
        let selected = selected.map(|i| i.min(rows.len().saturating_sub(1)));
        for (i, row) in rows.iter().enumerate() {
            ui.separator();
            if selected != Some(i) {
                Self::row_ui(ui, row);
                continue;
            }
            let framed = egui::Frame::new()
                .stroke(egui::Stroke::new(2.0, egui_color(palette::SELECTED)))
                .inner_margin(6.0)
                .corner_radius(4.0)
                .show(ui, |ui| Self::row_ui(ui, row))
                .response;
            if scroll {
                framed.scroll_to_me(Some(egui::Align::Center));
            }
        }
    }

    fn scene(&self, draw: &mut DrawData, _shared: &Shared) {
        let height = self.source.motion.skeleton.body_height();
        draw.grid_spacing = Some(height / 4.0);
        draw.skeleton(
            &self.positions,
            &self.parents,
            EXPMAP_WHITE,
            height * JOINT_RADIUS_FACTOR,
            None,
        );
    }

    fn readouts(&self) -> Vec<Readout> {
        let Some(rows) = self.rows() else {
            return Vec::new();
        };
        // The headlines: how many claims hold here, hold under a condition, do not hold.
        let mut out: Vec<Readout> = [
            (Verdict::Holds, palette::LOG_GREEN),
            (Verdict::Conditional, palette::NOISY_AMBER),
            (Verdict::DoesNotHold, palette::EULER_RED),
        ]
        .into_iter()
        .map(|(verdict, color)| {
            let n = rows.iter().filter(|r| r.verdict == verdict).count();
            Readout::count(format!("claims-{}", verdict.id()), verdict.text().get(), n)
                .headline(color)
        })
        .collect();
        for row in rows {
            out.push(Readout::text(
                format!("{}-verdict", row.id),
                format!("{}: {}", row.id, TEXT.column_verdict.get()),
                row.verdict.id(),
            ));
            for f in &row.figures {
                let id = format!("{}-{}", row.id, f.id);
                let label = format!("{}: {}", row.id, f.name.get());
                out.push(match f.kind {
                    FigureKind::Timing => Readout::timing(id, label, f.value, f.unit),
                    _ if f.count => Readout::count(id, label, f.value as usize),
                    _ => Readout::quantity(id, label, f.value, f.unit),
                });
            }
        }
        out
    }

    fn cancel(&mut self) {
        self.worker.cancel();
    }

    fn stopping(&self) -> bool {
        self.worker.stopping()
    }

    fn busy(&self) -> bool {
        self.worker.busy()
    }

    fn key(&mut self, key: egui::Key) -> bool {
        let last = self.rows().map_or(0, |rows| rows.len().saturating_sub(1));
        self.selected = match (key, self.selected) {
            (egui::Key::ArrowDown, None) => Some(0),
            (egui::Key::ArrowDown, Some(i)) => Some((i + 1).min(last)),
            (egui::Key::ArrowUp, i) => Some(i.unwrap_or(0).min(last).saturating_sub(1)),
            _ => return false,
        };
        self.scroll = true;
        true
    }

    fn open_motion(&mut self, motion: &Motion, name: &str) -> bool {
        self.source.replace(motion, name);
        self.pose_first_frame();
        false
    }
}
