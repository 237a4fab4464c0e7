//! A demo's performance: what the presenter does on stage to make its point, as a timeline in
//! demo-clock seconds ([`Script`]), declared by each demo next to its keys ([`super::Entry::script`]).
//! `kaiten record` plays it after the title card; F5 in the window plays it live. A
//! [`Player`] turns the timeline into [`Cue`]s, one demo-clock step at a time; the shell carries
//! them out as the presenter's keys and mouse would (keys through its key routing, drags as
//! rays from the view's camera), so a script drives nothing a person could not.

use glam::Vec3;

/// One thing the presenter does.
#[derive(Clone, Copy, Debug)]
pub enum Act {
    /// Presses a key, as typed.
    Key(egui::Key),
    /// Presses `keys` in turn, evenly over `secs` (the first at once): a walk of nudges.
    Keys {
        /// The keys, in order.
        keys: &'static [egui::Key],
        /// How long pressing them all takes.
        secs: f32,
    },
    /// Drags handle `handle` (an index into `Demo::handles`) over `secs` along `path`: at
    /// `u` in 0..=1 the pointer is over the point `path(u)` away from where the handle was when
    /// the drag began, in the plane through it facing the eye as the drag began (x right, y
    /// up, z toward the eye), in units of the radius the view framed then (so a path fits any
    /// demo's scale, and a handle dragged in that plane lands on the path's points).
    Drag {
        /// The handle.
        handle: usize,
        /// How long the drag takes.
        secs: f32,
        /// The offset at `u` in 0..=1 (`path(0)` should be zero: the press is on the handle).
        path: fn(f32) -> Vec3,
    },
    /// Moves control `control` (`Demo::set_control`) from `from` to `to` over `secs`, as a
    /// slider dragged at an even pace.
    Sweep {
        /// The control's id.
        control: &'static str,
        /// Its first value.
        from: f64,
        /// Its last value.
        to: f64,
        /// How long the sweep takes.
        secs: f32,
    },
}

/// An action at a time of the script (seconds of the demo clock from its start).
#[derive(Clone, Copy, Debug)]
pub struct Step {
    /// When it starts.
    pub at: f32,
    /// What it is.
    pub act: Act,
}

/// `act` at `at` seconds.
pub const fn at(at: f32, act: Act) -> Step {
    Step { at, act }
}

/// A demo's performance: its steps in time order and its length (the steps and the pauses
/// between and after them; a recording of the script lasts this long after the title card).
#[derive(Clone, Copy, Debug)]
pub struct Script {
    /// Length in seconds.
    pub secs: f32,
    /// The actions, in order of [`Step::at`].
    pub steps: &'static [Step],
}

impl Script {
    /// A still script: nothing done for `secs` (the talk's screens, which need no hands).
    pub const fn still(secs: f32) -> Self {
        Self { secs, steps: &[] }
    }
}

/// What the shell does for the script in one step of the demo clock.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Cue {
    /// Press this key.
    Key(egui::Key),
    /// Press the primary button over this world point (the ray from the camera through it).
    Press(Vec3),
    /// Move the held pointer over this world point.
    Move(Vec3),
    /// Set a control (`Demo::set_control`).
    Set(&'static str, f64),
}

/// Where the view stands for a script: the camera's eye and the radius the view frames.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct View {
    /// The camera's position.
    pub eye: Vec3,
    /// The radius the view frames (a path's unit).
    pub scale: f32,
}

/// A drag's frame, fixed as it begins: where the handle was and the path's axes, scaled.
#[derive(Clone, Copy, Debug)]
struct DragFrame {
    start: Vec3,
    axes: [Vec3; 3],
}

impl DragFrame {
    /// The plane through `start` facing `view`'s eye: x right (level), y up, z toward the eye.
    fn new(start: Vec3, view: View) -> Self {
        let forward = (start - view.eye).normalize_or(Vec3::NEG_Z);
        let right = forward.cross(Vec3::Y).normalize_or(Vec3::X);
        let up = right.cross(forward);
        Self {
            start,
            axes: [right, up, -forward].map(|a| a * view.scale),
        }
    }

    fn at(&self, p: Vec3) -> Vec3 {
        self.start + self.axes[0] * p.x + self.axes[1] * p.y + self.axes[2] * p.z
    }
}

/// A script being played: its clock and the next step to start.
#[derive(Clone, Debug)]
pub struct Player {
    script: Script,
    secs: f32,
    next: usize,
    /// Drags, sweeps and key walks under way.
    running: Vec<Running>,
}

/// A step under way: a drag's frame, or how many of a walk's keys are pressed.
#[derive(Clone, Copy, Debug)]
struct Running {
    step: Step,
    frame: Option<DragFrame>,
    pressed: usize,
}

impl Player {
    /// `script` from its start.
    pub fn new(script: Script) -> Self {
        Self {
            script,
            secs: 0.0,
            next: 0,
            running: Vec::new(),
        }
    }

    /// Seconds played.
    pub fn secs(&self) -> f32 {
        self.secs
    }

    /// True once every step has started and finished and the script's length has passed.
    pub fn done(&self) -> bool {
        self.secs >= self.script.secs && self.next >= self.script.steps.len()
    }

    /// Advances the script's clock by `dt` and returns what to do now: the keys and presses of
    /// steps that start within it, and where drags and sweeps under way have got to (their
    /// end exactly, in the step where they end). `handles` are the demo's handles now
    /// (`Demo::handles`), where a drag starts; `view` is the view now, which a drag keeps
    /// from its start.
    pub fn advance(&mut self, dt: f32, handles: &[Vec3], view: View) -> Vec<Cue> {
        let mut cues = Vec::new();
        self.secs += dt.max(0.0);
        while let Some(step) = self.script.steps.get(self.next).copied() {
            if step.at > self.secs {
                break;
            }
            self.next += 1;
            let running = |frame| Running {
                step,
                frame,
                pressed: 0,
            };
            match step.act {
                Act::Key(key) => cues.push(Cue::Key(key)),
                Act::Keys { .. } => self.running.push(running(None)),
                Act::Drag { handle, .. } => {
                    let Some(&start) = handles.get(handle) else {
                        continue;
                    };
                    cues.push(Cue::Press(start));
                    self.running
                        .push(running(Some(DragFrame::new(start, view))));
                }
                Act::Sweep { control, from, .. } => {
                    cues.push(Cue::Set(control, from));
                    self.running.push(running(None));
                }
            }
        }
        let secs = self.secs;
        self.running.retain_mut(
            |Running {
                 step,
                 frame,
                 pressed,
             }| {
                let (length, done) = match step.act {
                    Act::Drag { secs: s, .. }
                    | Act::Sweep { secs: s, .. }
                    | Act::Keys { secs: s, .. } => {
                        let u = if s > 0.0 {
                            ((secs - step.at) / s).clamp(0.0, 1.0)
                        } else {
                            1.0
                        };
                        (u, u >= 1.0)
                    }
                    Act::Key(_) => (1.0, true),
                };
                match step.act {
                    Act::Drag { path, .. } => {
                        if let Some(frame) = frame {
                            cues.push(Cue::Move(frame.at(path(length))));
                        }
                    }
                    Act::Sweep {
                        control, from, to, ..
                    } => {
                        cues.push(Cue::Set(control, from + (to - from) * f64::from(length)));
                    }
                    Act::Keys { keys, .. } => {
                        // Key i is due at i / n of the way; all of them by the end.
                        let due = if done {
                            keys.len()
                        } else {
                            ((length * keys.len() as f32).floor() as usize + 1).min(keys.len())
                        };
                        while *pressed < due {
                            cues.push(Cue::Key(keys[*pressed]));
                            *pressed += 1;
                        }
                    }
                    Act::Key(_) => {}
                }
                !done
            },
        );
        cues
    }
}

/// A path for [`Act::Drag`]: an arc in the drag's plane (x right, y up), from the handle around
/// a centre `radius` to its left, through `turn` of a full circle.
pub fn arc(u: f32, radius: f32, turn: f32) -> Vec3 {
    let a = u * turn * std::f32::consts::TAU;
    Vec3::new(radius * (a.cos() - 1.0), radius * a.sin(), 0.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn line(u: f32) -> Vec3 {
        Vec3::new(u, 0.0, 0.0)
    }

    const STEPS: &[Step] = &[
        at(0.0, Act::Key(egui::Key::T)),
        at(
            0.5,
            Act::Drag {
                handle: 0,
                secs: 1.0,
                path: line,
            },
        ),
        at(
            1.0,
            Act::Sweep {
                control: "k",
                from: 1.0,
                to: 3.0,
                secs: 1.0,
            },
        ),
    ];

    #[test]
    fn steps_start_at_their_time_and_drags_and_sweeps_end_where_they_say() {
        let mut p = Player::new(Script {
            secs: 3.0,
            steps: STEPS,
        });
        let d = [Vec3::new(1.0, 2.0, 3.0)];
        // Looking down -z at the handle: the drag's plane is the world's x and y.
        let view = View {
            eye: Vec3::new(1.0, 2.0, 13.0),
            scale: 2.0,
        };
        assert_eq!(p.advance(0.25, &d[..], view), [Cue::Key(egui::Key::T)]);
        assert_eq!(
            p.advance(0.25, &d[..], view),
            [
                Cue::Press(Vec3::new(1.0, 2.0, 3.0)),
                Cue::Move(Vec3::new(1.0, 2.0, 3.0)),
            ]
        );
        // Half way through the drag (scale 2: one unit of path is two of the world); the
        // sweep begins at its first value.
        assert_eq!(
            p.advance(0.5, &d[..], view),
            [
                Cue::Set("k", 1.0),
                Cue::Move(Vec3::new(2.0, 2.0, 3.0)),
                Cue::Set("k", 1.0),
            ]
        );
        assert_eq!(
            p.advance(0.5, &d[..], view),
            [Cue::Move(Vec3::new(3.0, 2.0, 3.0)), Cue::Set("k", 2.0),]
        );
        assert!(!p.done());
        assert_eq!(p.advance(0.75, &d[..], view), [Cue::Set("k", 3.0)]);
        assert!(p.advance(0.5, &d[..], view).is_empty());
        assert!(!p.done(), "2.75 s of 3");
        p.advance(0.25, &d[..], view);
        assert!(p.done());
    }

    /// Seen from a yawed, raised eye, a drag's points lie in the plane through the handle
    /// facing the eye as the drag began (wherever the eye goes after), its x level.
    #[test]
    fn a_drag_moves_in_the_plane_facing_the_eye_as_it_began() {
        fn quarter(u: f32) -> Vec3 {
            arc(u, 0.5, 0.25)
        }
        const STEPS: &[Step] = &[at(
            0.0,
            Act::Drag {
                handle: 0,
                secs: 1.0,
                path: quarter,
            },
        )];
        let mut p = Player::new(Script {
            secs: 1.0,
            steps: STEPS,
        });
        let start = Vec3::new(1.0, 2.0, 3.0);
        let view = View {
            eye: Vec3::new(-4.0, 6.0, 9.0),
            scale: 3.0,
        };
        let later = View {
            eye: Vec3::new(7.0, -1.0, 2.0),
            scale: 5.0,
        };
        let mut moves = Vec::new();
        for k in 0..4 {
            let v = if k == 0 { view } else { later };
            for cue in p.advance(0.25, &[start], v) {
                if let Cue::Move(at) = cue {
                    moves.push(at);
                }
            }
        }
        assert_eq!(moves.len(), 4, "{moves:?}");
        let forward = (start - view.eye).normalize();
        let right = forward.cross(Vec3::Y).normalize();
        let up = right.cross(forward);
        for m in &moves {
            assert!((*m - start).dot(forward).abs() < 1e-4, "{m} off the plane");
        }
        // The quarter turn's end: left and up by the radius, 0.5 of scale 3.
        let end = moves[3] - start;
        assert!((end - (-1.5 * right + 1.5 * up)).length() < 1e-4, "{end}");
        assert!(right.y.abs() < 1e-6, "x is level");
    }

    #[test]
    fn a_walk_presses_its_keys_evenly_the_first_at_once() {
        use egui::Key::{A, B, C, D};
        const STEPS: &[Step] = &[at(
            1.0,
            Act::Keys {
                keys: &[A, B, C, D],
                secs: 2.0,
            },
        )];
        let mut p = Player::new(Script {
            secs: 4.0,
            steps: STEPS,
        });
        let view = View {
            eye: Vec3::Z,
            scale: 1.0,
        };
        let mut pressed = |dt| p.advance(dt, &[], view);
        assert!(pressed(0.5).is_empty());
        assert_eq!(pressed(0.5), [Cue::Key(A)]);
        assert_eq!(pressed(0.6), [Cue::Key(B)], "B at 0.5 s of the walk");
        assert_eq!(pressed(1.0), [Cue::Key(C), Cue::Key(D)]);
        assert!(pressed(1.0).is_empty());
    }

    #[test]
    fn an_arc_starts_on_the_handle_and_a_full_turn_comes_back() {
        assert!(arc(0.0, 0.3, 0.5).length() < 1e-6);
        // Half a turn: a quarter of the way round at u = 0.5, across the circle at its end.
        assert!((arc(0.5, 0.3, 0.5) - Vec3::new(-0.3, 0.3, 0.0)).length() < 1e-5);
        assert!((arc(1.0, 0.3, 0.5) - Vec3::new(-0.6, 0.0, 0.0)).length() < 1e-5);
        assert!(arc(1.0, 0.3, 1.0).length() < 1e-5);
    }
}
