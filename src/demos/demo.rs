//! What a demo is: the [`Demo`] trait the shell drives, the [`Entry`] each demo file exports,
//! the keys it declares ([`DemoKey`]) and the shell state it may read ([`Shared`]).
//!
//! A demo file implements [`Demo`] for its state and exports `pub const ENTRY: Entry`; the one
//! list of entries is [`super::registry::REGISTRY`]. This file imports no demo, so the demos
//! import it without a circle.

pub use super::script::Script;
use crate::mesh::MeshData;
use crate::mocap::Motion;
use crate::mocap::procedural::Builtin;
use crate::readout::Readout;
use crate::render::{DrawData, Ray};
use crate::text::Tr;
use crate::ui::{Representation, Timeline};
use glam::Vec3;

/// A key (or a group of keys doing one thing) a demo takes. [`Entry::keys`] is the one list:
/// the F1 overlay, the key list under the demo's readouts and README's key tables come from it, and a
/// test checks that the demo's [`Demo::key`] takes exactly these.
#[derive(Clone, Copy, Debug)]
pub struct DemoKey {
    /// The keys, e.g. `[J, L]` for a pair that nudges left and right.
    pub keys: &'static [egui::Key],
    /// What they do, in a few words.
    pub does: Tr,
}

impl DemoKey {
    /// `keys` do `does`.
    pub const fn new(keys: &'static [egui::Key], does: Tr) -> Self {
        Self { keys, does }
    }

    /// The keys as a person reads them: "J L", "[ ]", "P".
    pub fn names(&self) -> String {
        self.keys
            .iter()
            .map(|k| k.symbol_or_name())
            .collect::<Vec<_>>()
            .join(" ")
    }
}

/// State of the shell that every demo may read.
#[derive(Clone, Debug, Default)]
pub struct Shared {
    /// The whole talk in its order (the registry): what the talk's own screens list (a part's
    /// demos, the demos a conclusion row rests on). Empty where a demo is stepped alone.
    pub talk: Talk,
    /// The global Euler / expmap / both switch (key E).
    pub representation: Representation,
    /// Wall-clock figures (timings) are hidden, so that the same state always draws the same
    /// picture: the snapshot tests' mode.
    pub deterministic: bool,
    /// Stage mode (F3): the window is seen from the back of a hall, so a panel of many small
    /// plots shows one large one at a time instead.
    pub stage: bool,
    /// The talk's claims measured on the clips its entries open with (empty until measured):
    /// what the title cards, the notes and the conclusion's verdicts read.
    pub claims: std::sync::Arc<crate::claims::measured::Measured>,
}

/// One demo. The shell calls, per frame: [`Demo::update`] (unless paused by the demo's own
/// timeline), then [`Demo::ui`] / [`Demo::bottom_ui`] inside the egui pass, then
/// [`Demo::scene`] for the 3D view.
pub trait Demo {
    /// Advances the simulation by `dt_secs`. Pure: no UI, no GPU, so tests can step it.
    fn update(&mut self, dt_secs: f32);

    /// Controls and explanations in the right-hand panel.
    fn ui(&mut self, ui: &mut egui::Ui, shared: &Shared);

    /// The bottom panel under the timeline (the F-curves), shown when [`Demo::timeline`] is
    /// `Some`. Default: nothing.
    fn bottom_ui(&mut self, _ui: &mut egui::Ui, _shared: &Shared) {}

    /// The bottom panel holds the plot the headlines are about, large (on stage, where it
    /// shows one plot): it takes as much of the height as the 3D view can give up, not the
    /// usual share. Default: never.
    fn large_bottom(&self, _shared: &Shared) -> bool {
        false
    }

    /// Pushes this frame's 3D content.
    fn scene(&self, draw: &mut DrawData, shared: &Shared);

    /// What the demo shows as figures, typed and with stable ids (the panel under the
    /// controls, `kaiten shot --readouts`, the tests); the smoke test checks they stay finite.
    fn readouts(&self) -> Vec<Readout> {
        Vec::new()
    }

    /// The number of readout `id` (a count as f64); the error lists the ids there are.
    fn number(&self, id: &str) -> Result<f64, String> {
        crate::readout::number(&self.readouts(), id)
    }

    /// The demo's playback, if it plays something (drives the bottom panel and Space).
    fn timeline(&mut self) -> Option<&mut Timeline> {
        None
    }

    /// True while the 3D view should be covered (the quiz before its reveal).
    fn view_hidden(&self) -> bool {
        false
    }

    /// A key the shell does not use itself; returns true if the demo used it. Takes exactly
    /// the keys of its [`Entry::keys`].
    fn key(&mut self, _key: egui::Key) -> bool {
        false
    }

    /// The primary button went down over the 3D view along `ray`: pick something. Return true
    /// to capture the drag that may follow (the camera then does not orbit).
    fn pointer_pressed(&mut self, _ray: Ray) -> bool {
        false
    }

    /// The pointer moved while a drag captured by [`Demo::pointer_pressed`] goes on.
    fn pointer_dragged(&mut self, _ray: Ray) {}

    /// True while background work the demo will show is running (a benchmark, a PCA fit);
    /// `kaiten shot` keeps drawing frames until it is done. Default: never busy.
    fn busy(&self) -> bool {
        false
    }

    /// Cancels the background work (the shell's X key): it stops at its next step and the demo
    /// keeps showing what it had. Default: no work to cancel.
    fn cancel(&mut self) {}

    /// True while cancelled background work has not ended yet (it ends at its next step).
    /// Default: never.
    fn stopping(&self) -> bool {
        false
    }

    /// A motion file was opened (command line or drag and drop); return true if this demo
    /// shows it. Every demo is offered the file; the shell stays on the current demo if it took
    /// it and otherwise switches to the last that did (the motion viewer closes the registry).
    /// Every demo gets it but only the one on show is updated, so keep this cheap: record the
    /// clip, and start heavy work (a fit, a filter run) at the next [`Demo::update`].
    fn open_motion(&mut self, _motion: &Motion, _name: &str) -> bool {
        false
    }

    /// An OBJ was opened and is now the subject mesh of the 3D view; demos that compute with
    /// the subject's geometry (not just draw it) take it from here. Default: nothing.
    fn open_mesh(&mut self, _mesh: &MeshData) {}

    /// A sphere (centre, radius) around everything the demo will show, e.g. its clip over every
    /// frame, which framing (first show, F, a new file) fits into the view whole; default
    /// `None`: the current frame's [`DrawData::bounds`].
    fn extent(&self) -> Option<(Vec3, f32)> {
        None
    }

    /// Half the width, about the [`Demo::extent`]'s centre, of a subject wider than tall (a
    /// line-up of figures side by side), which framing fits across the view while the extent's
    /// sphere (around one figure) fits its height; default 0: the sphere alone.
    fn across(&self) -> f32 {
        0.0
    }

    /// A point the camera follows (a travelling clip's root, on the ground): the view keeps it
    /// where it was on screen as it moves, so the subject stays framed, not the path it
    /// travels; the [`Demo::extent`] of such a demo is around the subject where it is now.
    /// Default `None`: the camera stays.
    fn follow(&self) -> Option<Vec3> {
        None
    }

    /// True (once) when the demo's content changed size, e.g. a crowd grew: the shell then
    /// frames the camera on it as on first show. Default: never.
    fn take_reframe(&mut self) -> bool {
        false
    }

    /// Where the demo's draggable handles are now (targets, keys, bodies), for the drags of
    /// its [`Entry::script`]; a press on one of these points picks it. Default: none.
    fn handles(&self) -> Vec<Vec3> {
        Vec::new()
    }

    /// Sets control `id` to `value`, as its slider would, for the sweeps of its
    /// [`Entry::script`]; returns false for an id it does not have. Default: none.
    fn set_control(&mut self, _id: &str, _value: f64) -> bool {
        false
    }
}

/// What a registry entry is.
#[derive(Clone, Copy, Debug)]
pub enum Kind {
    /// A screen of the talk around the demos (title, part openers, conclusion, references):
    /// drawn as a slide, no side panels ([`screens`](super::screens)).
    Screen,
    /// A live demo, opened by a title card with the slide's `claim`: one sentence, the one
    /// its headline readouts answer.
    Demo {
        /// The claim.
        claim: Tr,
    },
}

/// What a demo file exports (its `ENTRY`): the stable id, the sidebar title, what it is, the
/// presenter's notes and pacing, its keys, the constructor and its string table. The registry
/// lists these, one line each.
#[derive(Clone, Copy, Debug)]
pub struct Entry {
    /// Short kebab-case id (`--demo`, snapshot file names).
    pub id: &'static str,
    /// Title for the sidebar.
    pub title: Tr,
    /// A screen or a demo (with its claim).
    pub kind: Kind,
    /// The speaker notes of the presenter's window: what to show, which keys, the figure to
    /// point at, the caveat to mention.
    pub notes: Tr,
    /// The time the talk gives this entry, in minutes (the presenter's pacing timer).
    pub minutes: f32,
    /// The claims it shows, as `kaiten claims` names them ([`crate::claims::ids`]): a demo's
    /// title card shows their verdicts and its notes lead with those that do not simply hold;
    /// the conclusion lists the claims its rows rest on.
    pub claims: &'static [&'static str],
    /// The built-in motion it opens with: the clip its claims are measured on.
    pub clip: Builtin,
    /// The keys the demo takes: the F1 overlay, the key list under its readouts and README's
    /// key tables come from it; [`Demo::key`] takes exactly these.
    pub keys: &'static [DemoKey],
    /// The demo's performance: what the presenter does to make its point, in demo-clock time
    /// (`kaiten record` plays it after the card, F5 in the window plays it live).
    pub script: Script,
    /// Builds the demo.
    pub build: fn() -> Box<dyn Demo>,
    /// The entry's own string table (its title, claim, notes, keys and everything it shows),
    /// for the catalogue the string tests walk.
    pub strings: fn() -> Vec<(&'static str, Tr)>,
}

impl Entry {
    /// The claim of a demo's title card; `None` for a screen.
    pub fn claim(&self) -> Option<Tr> {
        match self.kind {
            Kind::Demo { claim } => Some(claim),
            Kind::Screen => None,
        }
    }
}

/// The talk: entries in their order. Indexes and iterates as a slice of [`Entry`]; the one
/// value of it is [`super::registry::REGISTRY`].
#[derive(Clone, Copy, Debug, Default)]
pub struct Talk(pub &'static [Entry]);

impl std::ops::Deref for Talk {
    type Target = [Entry];

    fn deref(&self) -> &[Entry] {
        self.0
    }
}

impl IntoIterator for Talk {
    type Item = &'static Entry;
    type IntoIter = std::slice::Iter<'static, Entry>;

    fn into_iter(self) -> Self::IntoIter {
        self.0.iter()
    }
}

impl Talk {
    /// Index of the entry `id`.
    pub fn index_of(&self, id: &str) -> Option<usize> {
        self.iter().position(|e| e.id == id)
    }

    /// "title, part1, quiz, …", for error messages.
    pub fn ids(&self) -> String {
        self.iter().map(|e| e.id).collect::<Vec<_>>().join(", ")
    }

    /// The number a presenter calls a demo by (1 for the first): its place among the demos,
    /// the screens not counted (the digit keys and the demo list use it); `None` for a screen
    /// or an unknown id.
    pub fn demo_number(&self, id: &str) -> Option<usize> {
        self.iter()
            .filter(|e| matches!(e.kind, Kind::Demo { .. }))
            .position(|e| e.id == id)
            .map(|i| i + 1)
    }
}
