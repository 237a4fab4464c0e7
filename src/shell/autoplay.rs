//! Autoplay: the current demo's script ([`crate::demos::Entry::script`]) played in the viewer,
//! live on stage (F5, a fallback when the mouse or trackpad fails) and in `kaiten record`. The
//! script's cues act as the presenter's would: keys through the shell's routing, drags as rays
//! from the view's camera through the points the script names. Any key or mouse button of the
//! presenter's hands control back, the demo left as the script had it.

use super::viewer::{BOUNDS_SHARE, Viewer};
use crate::demos::REGISTRY;
use crate::demos::script::{Cue, Player, View};
use crate::render::Ray;
use glam::Vec3;

impl Viewer {
    /// Plays the current entry's script from its start; it waits for the title card to leave
    /// and runs on the demo clock ([`Viewer::step`] and each frame's time).
    pub fn play_script(&mut self) {
        let i = self.talk.current;
        self.talk.autoplay = Some((i, Player::new(REGISTRY[i].script)));
    }

    /// Stops the script where it is: the presenter has the demo in that state.
    pub fn stop_script(&mut self) {
        self.talk.autoplay = None;
    }

    /// True while a script plays.
    pub fn script_playing(&self) -> bool {
        self.talk.autoplay.is_some()
    }

    /// F5: plays the script, or stops it.
    pub(super) fn toggle_script(&mut self) {
        if self.script_playing() {
            self.stop_script();
        } else {
            self.talk.card = None;
            self.play_script();
        }
    }

    /// The presenter's own input stops the script: a key other than F5, a mouse button, the
    /// wheel.
    pub(super) fn take_over_on_input(&mut self, events: &[egui::Event]) {
        if self.talk.autoplay.is_none() {
            return;
        }
        let taken = events.iter().any(|e| match e {
            egui::Event::Key {
                key, pressed: true, ..
            } => *key != egui::Key::F5,
            egui::Event::PointerButton { pressed: true, .. } | egui::Event::MouseWheel { .. } => {
                true
            }
            _ => false,
        });
        if taken {
            self.stop_script();
        }
    }

    /// Advances the script `dt` seconds and carries out its cues; it ends when done, when the
    /// entry changed, and waits while a title card is up.
    pub(super) fn run_script(&mut self, dt: f32) {
        let Some((entry, mut player)) = self.talk.autoplay.take() else {
            return;
        };
        if entry != self.talk.current {
            return;
        }
        if self.talk.card.is_some() {
            self.talk.autoplay = Some((entry, player));
            return;
        }
        let view = View {
            eye: self.views.cameras[entry].eye(),
            scale: self.framed_radius(),
        };
        let handles = self.demos[entry].handles();
        let cues = player.advance(dt, &handles, view);
        let done = player.done();
        self.talk.autoplay = Some((entry, player));
        for cue in cues {
            match cue {
                Cue::Key(key) => self.route_key(key),
                Cue::Press(at) => {
                    let ray = self.ray_to(at);
                    self.views.drag_captured = self.demos[entry].pointer_pressed(ray);
                }
                Cue::Move(at) => {
                    let ray = self.ray_to(at);
                    self.demos[entry].pointer_dragged(ray);
                }
                Cue::Set(id, value) => {
                    self.demos[entry].set_control(id, value);
                }
            }
        }
        if done {
            self.talk.autoplay = None;
        }
    }

    /// The ray from the current camera's eye through `point`.
    fn ray_to(&self, point: Vec3) -> Ray {
        let eye = self.views.cameras[self.talk.current].eye();
        Ray {
            origin: eye,
            dir: (point - eye).try_normalize().unwrap_or(Vec3::NEG_Z),
        }
    }

    /// The radius the view frames for the current demo (its extent, else its last frame's
    /// bounds as framing counts them; 1 before any frame).
    fn framed_radius(&self) -> f32 {
        self.demos[self.talk.current]
            .extent()
            .map(|(_, r)| r)
            .or(self.views.bounds.map(|(_, r)| r * BOUNDS_SHARE))
            .filter(|r| r.is_finite() && *r > 0.0)
            .unwrap_or(1.0)
    }
}
