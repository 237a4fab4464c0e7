//! Key routing: the shell's own keys (the same in every demo), then the demo's
//! ([`crate::demos::Demo::key`]).

use super::text::TEXT as T;
use super::viewer::Viewer;
use crate::text::Tr;
use egui::Key;

/// The shell's own keys, the same in every demo (each demo's own come from
/// [`Entry::keys`](crate::demos::Entry::keys)): (key names, what they do). The help overlay and README's key table show
/// them.
pub const KEYS: &[(Tr, Tr)] = &[
    (T.name_prev_next, T.key_prev_next),
    (T.name_first_last, T.key_first_last),
    (T.name_jump, T.key_jump),
    (T.name_overview, T.key_overview),
    (Tr::new(".", "."), T.key_blackout),
    (T.name_reset, T.key_reset),
    (Tr::new("Space", "Space"), T.key_play),
    (Tr::new("E", "E"), T.key_curves),
    (Tr::new("H", "H"), T.key_hide),
    (Tr::new("F", "F"), T.key_frame),
    (Tr::new("F2", "F2"), T.key_language),
    (Tr::new("F3", "F3"), T.key_stage),
    (Tr::new("F4", "F4"), T.key_claims),
    (Tr::new("F5", "F5"), T.key_autoplay),
    (Tr::new("F11", "F11"), T.key_fullscreen),
    (Tr::new("F12", "F12"), T.key_status),
    (T.name_scale, T.key_scale),
    (Tr::new("S", "S"), T.key_save),
    (Tr::new("X", "X"), T.key_cancel),
    (T.name_help, T.key_help),
    (T.name_mouse, T.key_mouse),
];

/// The keys the shell takes before a demo sees them ([`KEYS`] as `egui::Key`s, with the digits
/// of [`DIGITS`]): a demo must not declare these ([`is_shell_key`]).
pub const SHELL_KEYS: &[Key] = &[
    Key::ArrowLeft,
    Key::ArrowRight,
    Key::PageUp,
    Key::PageDown,
    Key::Home,
    Key::End,
    Key::Period,
    Key::Backspace,
    Key::Space,
    Key::E,
    Key::H,
    Key::F,
    Key::F1,
    Key::F2,
    Key::F3,
    Key::F4,
    Key::F5,
    Key::F11,
    Key::F12,
    Key::Escape,
    Key::S,
    Key::X,
];

/// The digit keys 1–9, which jump to the first nine demos (the screens not counted,
/// [`crate::demos::Talk::demo_number`]).
pub const DIGITS: [Key; 9] = [
    Key::Num1,
    Key::Num2,
    Key::Num3,
    Key::Num4,
    Key::Num5,
    Key::Num6,
    Key::Num7,
    Key::Num8,
    Key::Num9,
];

/// True for a key the shell takes itself (it never reaches the demo).
pub fn is_shell_key(key: Key) -> bool {
    SHELL_KEYS.contains(&key) || DIGITS.contains(&key)
}

impl Viewer {
    /// The presenter keys, read from this frame's raw events (once per frame, before egui runs,
    /// so a multi-pass egui frame cannot apply them twice). Ignored while a text field (or a
    /// number being typed) has focus and when Ctrl/Cmd/Alt is held (egui's own zoom shortcuts).
    pub(super) fn handle_keys(&mut self, events: &[egui::Event]) {
        let ctrl_o = events.iter().any(|e| {
            matches!(e, egui::Event::Key { key: Key::O, pressed: true, modifiers, .. }
                if modifiers.command || modifiers.ctrl)
        });
        if ctrl_o {
            self.open_dialog();
        }
        // The dialog's own keys (typing a path, Escape) are its alone.
        if self.gfx.ctx.text_edit_focused() || self.dialog_visible() {
            return;
        }
        // Any other focused widget (reached with Tab) gives its focus up: otherwise egui would
        // also take Space as a click on it and the arrows as focus moves.
        if let Some(id) = self.gfx.ctx.memory(|m| m.focused()) {
            self.gfx.ctx.memory_mut(|m| m.surrender_focus(id));
        }
        self.press_keys(events);
    }

    /// The presenter keys of `events`, pressed in this viewer (the window's own, after the
    /// focus checks above, and the presenter window's).
    pub fn press_keys(&mut self, events: &[egui::Event]) {
        for event in events {
            match event {
                egui::Event::Key {
                    key,
                    pressed: true,
                    repeat: false,
                    modifiers,
                    ..
                } if !(modifiers.command || modifiers.ctrl || modifiers.alt) => self.key(*key),
                egui::Event::Text(t) if t == "?" => self.overlay.help = !self.overlay.help,
                _ => {}
            }
        }
    }

    fn key(&mut self, key: Key) {
        if key == Key::F5 {
            self.toggle_script();
            return;
        }
        self.route_key(key);
    }

    /// A key as the shell routes it (the presenter's, or a script's).
    pub(super) fn route_key(&mut self, key: Key) {
        // A title card leaves on a demo's key or Space, which do nothing else then; the
        // shell's keys act as ever (moving on shows the next screen's card).
        if self.talk.card.is_some() && (!is_shell_key(key) || key == Key::Space) {
            self.talk.card = None;
            return;
        }
        if self.talk.overview && self.overview_key(key) {
            return;
        }
        if !is_shell_key(key) {
            self.demos[self.talk.current].key(key);
            return;
        }
        match key {
            Key::ArrowLeft | Key::PageUp => self.go(-1),
            Key::ArrowRight | Key::PageDown => self.go(1),
            Key::Home => self.talk.current = 0,
            Key::End => self.talk.current = self.demos.len() - 1,
            Key::Period => self.talk.blackout = !self.talk.blackout,
            Key::Backspace => self.reset_current(),
            Key::Space => {
                if let Some(t) = self.demos[self.talk.current].timeline() {
                    t.playing = !t.playing;
                }
            }
            Key::E => self.shared.representation = self.shared.representation.next(),
            Key::H => self.overlay.panels_hidden = !self.overlay.panels_hidden,
            Key::F => self.views.needs_framing[self.talk.current] = true,
            Key::F1 => self.overlay.help = !self.overlay.help,
            Key::F2 => self.look.lang = self.look.lang.next(),
            Key::F3 => self.look.stage = !self.look.stage,
            Key::F4 => {
                if let Some(claims) =
                    crate::demos::REGISTRY.index_of(crate::demos::claims::ENTRY.id)
                {
                    self.talk.current = claims;
                }
            }
            // Escape closes the help first; otherwise it opens and closes the overview (as
            // reveal.js does).
            Key::Escape if self.overlay.help => self.overlay.help = false,
            Key::Escape => self.toggle_overview(),
            Key::F11 => self.keys_out.toggle_fullscreen = true,
            Key::F12 => self.overlay.status_on_stage = !self.overlay.status_on_stage,
            Key::S => self.keys_out.save_png = true,
            Key::X => self.demos[self.talk.current].cancel(),
            _ => {
                if let Some(index) = digit(key).and_then(demo_index) {
                    self.talk.current = index;
                }
            }
        }
    }

    /// Moves `by` entries through the talk. It has two ends: moving stops there, it never
    /// wraps.
    fn go(&mut self, by: isize) {
        let last = self.demos.len() - 1;
        self.talk.current = self.talk.current.saturating_add_signed(by).min(last);
    }

    /// Esc: opens the overview with the current screen highlighted (a title card on show
    /// goes: it would cover the grid), or closes it on the screen behind it, which has not
    /// changed.
    fn toggle_overview(&mut self) {
        self.talk.overview = !self.talk.overview;
        if self.talk.overview {
            self.talk.highlight = self.talk.current;
            self.talk.card = None;
        }
    }

    /// The overview's own keys: the arrows move the highlight only (the screen behind stays,
    /// and with it the audience's picture), Enter (or Space) opens the highlighted screen and
    /// closes the overview. Returns true if the key was the overview's.
    fn overview_key(&mut self, key: Key) -> bool {
        let row = OVERVIEW_COLUMNS as isize;
        let last = self.demos.len() - 1;
        let mut by = |n: isize| {
            self.talk.highlight = self.talk.highlight.saturating_add_signed(n).min(last);
        };
        match key {
            Key::ArrowLeft | Key::PageUp => by(-1),
            Key::ArrowRight | Key::PageDown => by(1),
            Key::ArrowUp => by(-row),
            Key::ArrowDown => by(row),
            Key::Home => by(-(last as isize)),
            Key::End => by(last as isize),
            Key::Enter | Key::Space => {
                self.talk.current = self.talk.highlight;
                self.talk.overview = false;
            }
            _ => return false,
        }
        true
    }
}

/// Columns of the overview's grid of screens (the up and down arrows move by a row).
pub const OVERVIEW_COLUMNS: usize = 5;

/// Registry index of demo number `n` (1 = the quiz), the screens not counted.
fn demo_index(n: usize) -> Option<usize> {
    crate::demos::REGISTRY
        .iter()
        .enumerate()
        .filter(|(_, e)| e.claim().is_some())
        .nth(n.checked_sub(1)?)
        .map(|(i, _)| i)
}

/// 1–9 for the digit keys, `None` for other keys.
fn digit(key: Key) -> Option<usize> {
    DIGITS.iter().position(|&k| k == key).map(|i| i + 1)
}
