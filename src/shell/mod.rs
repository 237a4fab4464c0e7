//! The shell: the one frame function the window (`app.rs`) and `kaiten shot` (`headless.rs`)
//! both call, so what the tests see is what a presenter sees.
//!
//! Layout: left the demo list; centre the 3D view (an egui image of the renderers' offscreen
//! target, the one way the 3D view is shown); right the current demo's controls and readouts;
//! bottom the timeline and the demo's F-curves; a status line under everything.
//!
//! By job: `viewer` is the frame plumbing (the one frame function, the viewer's state as a few
//! parts); `keys` routes keys, `layout` lays out the panels, `view` is the 3D view and its
//! mouse, `files` and `open` open files, `presenter` is the presenter's window, `autoplay` plays a
//! demo's script. Each of `keys`, `layout`, `view`, `open` and `autoplay` adds the methods of its job to [`Viewer`]; the viewer
//! imports none of them, so the arrows point one way.
//!
//! Why a shell (docs/architecture.md): the
//! frame function needs the demos, the renderers and egui together, and both the window and
//! headless call it, so it lives between them (`app/headless → shell → demos`) rather than
//! inside either.

mod autoplay;
mod files;
mod keys;
mod layout;
mod open;
pub mod presenter;
mod text;
mod view;
mod viewer;

pub use files::{Intended, OpenError};
pub use keys::{DIGITS, KEYS, OVERVIEW_COLUMNS, SHELL_KEYS, is_shell_key};
pub use text::TEXT;
pub use viewer::{CARD_SECS, FrameInput, FrameOutput, Look, Viewer, stage_zoom};
