//! The F-curve panel: one joint's rotation over time as Euler-angle curves (a chosen convention,
//! raw or unwrapped) and as expmap (rotation vector) curves, with a playhead.
//!
//! Both plots are in degrees so they can be compared: Euler angles as such, the rotation vector
//! as axis × angle in degrees. "Raw" is what extraction gives frame by frame (scipy's ranges, so
//! a spin jumps at ±180°); "unwrapped" is the same orientations made continuous
//! ([`unwrap_sequence`] for Euler, [`unwrap_rotvecs`] for the rotation vector), i.e. the
//! rotation rather than the orientation.
//!
//! The plotting itself is [`track_plots`]: one plot per [`ParamTrack`] (three parameters of
//! one joint over time, Euler angles or a rotation vector), side by side. The panel feeds it
//! the curves it extracts from rotations; a demo that has parameters already (the IK solvers')
//! hands its tracks to it directly.

use super::axes::Readable;
use super::palette::{self, CURVE_COLORS};
use super::widgets::TEXT;
use crate::rotation::quat::angle_between;
use crate::rotation::rotvec::unwrap_rotvecs;
use crate::rotation::{EulerConvention, RotVec, unwrap_sequence};
use egui_plot::{Line, Plot, PlotPoint, PlotPoints, PlotUi, VLine};
use glam::{DQuat, DVec3};

/// Which rotation curves to show; one global switch (key E) that every demo reads.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Representation {
    /// Euler angles only.
    #[default]
    Euler,
    /// Expmap (rotation vector) only.
    Expmap,
    /// Both, side by side.
    Both,
}

impl Representation {
    /// The next one in the cycle Euler → expmap → both → Euler.
    pub fn next(self) -> Self {
        match self {
            Representation::Euler => Representation::Expmap,
            Representation::Expmap => Representation::Both,
            Representation::Both => Representation::Euler,
        }
    }

    /// Name for the UI.
    pub fn label(self) -> &'static str {
        match self {
            Representation::Euler => TEXT.euler.get(),
            Representation::Expmap => TEXT.expmap.get(),
            Representation::Both => TEXT.euler_and_expmap.get(),
        }
    }

    /// Whether Euler curves are shown.
    pub fn shows_euler(self) -> bool {
        self != Representation::Expmap
    }

    /// Whether expmap curves are shown.
    pub fn shows_expmap(self) -> bool {
        self != Representation::Euler
    }
}

/// Curves of one track, in degrees, ready to plot.
#[derive(Clone, Debug, PartialEq)]
pub struct Curves {
    /// Time of each sample.
    pub times_secs: Vec<f64>,
    /// Euler angles per sample (degrees, convention order).
    pub euler_deg: Vec<DVec3>,
    /// Rotation vector per sample (axis × angle in degrees).
    pub rotvec_deg: Vec<DVec3>,
    /// Number of samples extracted at gimbal lock.
    pub gimbal_lock_samples: usize,
    /// Times where the unwrapped rotation vector had to jump: the rotation passed near the
    /// identity after whole turns with a new axis, where no continuous expmap curve exists
    /// (docs/rotation.md). Empty for raw curves, which jump by design.
    pub expmap_breaks_secs: Vec<f64>,
}

/// A rotation-vector step of more than this (radians) while the orientation moved less than
/// [`BREAK_MAX_TURN`] is a forced break, not a fast motion.
const BREAK_MIN_JUMP: f64 = std::f64::consts::FRAC_PI_2;
/// See [`BREAK_MIN_JUMP`] (radians).
const BREAK_MAX_TURN: f64 = 0.2;

impl Curves {
    /// Curves of `rotations` sampled every `dt_secs`, in `convention`, unwrapped or raw.
    pub fn new(
        rotations: &[DQuat],
        dt_secs: f64,
        convention: EulerConvention,
        unwrap: bool,
    ) -> Self {
        let extracted: Vec<_> = rotations.iter().map(|&q| convention.extract(q)).collect();
        let mut euler: Vec<DVec3> = extracted.iter().map(|e| e.angles).collect();
        let mut rotvecs: Vec<RotVec> = rotations.iter().map(|&q| RotVec::from_quat(q)).collect();
        if unwrap {
            unwrap_sequence(convention, &mut euler);
            unwrap_rotvecs(&mut rotvecs);
        }
        Self {
            times_secs: (0..rotations.len()).map(|i| i as f64 * dt_secs).collect(),
            euler_deg: euler
                .iter()
                .map(|a| *a * (180.0 / std::f64::consts::PI))
                .collect(),
            rotvec_deg: rotvecs
                .iter()
                .map(|v| v.0 * (180.0 / std::f64::consts::PI))
                .collect(),
            gimbal_lock_samples: extracted.iter().filter(|e| e.gimbal_lock).count(),
            expmap_breaks_secs: if unwrap {
                (1..rotvecs.len())
                    .filter(|&n| {
                        (rotvecs[n].0 - rotvecs[n - 1].0).length() > BREAK_MIN_JUMP
                            && angle_between(rotations[n - 1], rotations[n]) < BREAK_MAX_TURN
                    })
                    .map(|n| n as f64 * dt_secs)
                    .collect()
            } else {
                Vec::new()
            },
        }
    }
}

/// What the three parameters of a [`ParamTrack`] are.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Channels {
    /// Euler angles of this convention, in its axis order.
    Euler(EulerConvention),
    /// A rotation vector's x, y, z.
    RotVec,
}

impl Channels {
    /// Curve names: the axis letter and, for Euler angles, the position (which keeps the two
    /// curves of a proper order such as ZXZ apart); x, y, z for a rotation vector.
    pub fn names(self) -> [String; 3] {
        match self {
            Channels::Euler(conv) => {
                let [a, b, c] = conv.axes;
                [(a, 1), (b, 2), (c, 3)].map(|(axis, k)| format!("{} ({k})", axis.letter()))
            }
            Channels::RotVec => ["x", "y", "z"].map(String::from),
        }
    }

    /// Which of X, Y, Z each curve is about (its colour in [`CURVE_COLORS`]).
    pub fn axes(self) -> [usize; 3] {
        match self {
            Channels::Euler(conv) => conv.axes.map(|a| a as usize),
            Channels::RotVec => [0, 1, 2],
        }
    }
}

/// A parameter track: one plot's worth, the three parameters of one joint (degrees) over time.
#[derive(Clone, Debug, PartialEq)]
pub struct ParamTrack {
    /// The plot's title.
    pub title: String,
    /// What the parameters are (names and colours of the curves).
    pub channels: Channels,
    /// (time, the three parameters in degrees), oldest first.
    pub samples: Vec<(f64, [f64; 3])>,
}

impl ParamTrack {
    /// A track of `samples` titled `title`.
    pub fn new(
        title: impl Into<String>,
        channels: Channels,
        samples: Vec<(f64, [f64; 3])>,
    ) -> Self {
        Self {
            title: title.into(),
            channels,
            samples,
        }
    }

    /// The track made continuous where it is a rotation vector: solvers and extraction give
    /// |v| ≤ 180°, so a spin jumps; [`unwrap_rotvecs`] takes the equivalent vector nearest the
    /// previous one. Euler tracks are returned as they are.
    pub fn unwrapped(mut self) -> Self {
        if self.channels == Channels::RotVec {
            let mut v: Vec<RotVec> = self
                .samples
                .iter()
                .map(|(_, d)| RotVec(DVec3::from_array(*d).map(f64::to_radians)))
                .collect();
            unwrap_rotvecs(&mut v);
            for (s, r) in self.samples.iter_mut().zip(v) {
                s.1 = r.0.map(f64::to_degrees).to_array();
            }
        }
        self
    }
}

/// A named series of values over time in one colour: one curve of a plot (a parameter of a
/// [`ParamTrack`], or one clip's component in a [`super::TrackComparison`]).
#[derive(Clone, Copy, Debug)]
pub struct Series<'a> {
    /// Legend text.
    pub label: &'a str,
    /// Curve colour.
    pub color: egui::Color32,
    /// (time, value) points.
    pub points: &'a [PlotPoint],
}

/// Draws `series` as lines `width` wide into `plot`, and a playhead at `playhead_secs` if
/// given (with an empty name, which keeps it out of the legend). Every F-curve plot draws its
/// curves through here.
pub fn draw_series<'a>(
    plot: &mut PlotUi<'a>,
    series: &[Series<'a>],
    width: f32,
    playhead_secs: Option<f64>,
) {
    for s in series {
        plot.line(
            Line::new(s.label, PlotPoints::Borrowed(s.points))
                .color(s.color)
                .width(width),
        );
    }
    if let Some(t) = playhead_secs {
        plot.vline(VLine::new("", t).color(palette::PLAYHEAD));
    }
}

/// The least plot a person can read, in rows of body text (width, height): where `cols` ×
/// `rows` cells would be smaller, [`plot_cell`] puts fewer on a row and the panel scrolls.
const PLOT_LEAST_ROWS: [f32; 2] = [6.0, 5.0];

/// The plot size of each of `cols` × `rows` cells filling what `ui` has left, each cell a
/// one-line caption over its plot, net of egui's item spacing, at any UI scale. Where that
/// would make plots smaller than `PLOT_LEAST_ROWS` (a small window at a large UI scale),
/// fewer go on a row, each at least that tall: the callers lay the cells out with
/// [`plot_cell_ui`] in `horizontal_wrapped` rows, inside a vertical scroll area
/// ([`super::placed::vertical_scroll`]) that reaches the rest.
pub fn plot_cell(ui: &egui::Ui, cols: usize, rows: usize) -> egui::Vec2 {
    let spacing = ui.spacing().item_spacing;
    let body = ui.text_style_height(&egui::TextStyle::Body);
    let caption = body + spacing.y;
    let least = egui::vec2(PLOT_LEAST_ROWS[0], PLOT_LEAST_ROWS[1]) * body;
    let cells = cols.max(1) * rows.max(1);
    let fit = ((ui.available_width() + spacing.x) / (least.x + spacing.x)).floor() as usize;
    let cols = cols.clamp(1, fit.max(1));
    let (cols, rows) = (cols as f32, cells.div_ceil(cols) as f32);
    // Whole points: a row of cells a fraction too wide would wrap its last one.
    egui::vec2(
        ((ui.available_width() - spacing.x * (cols - 1.0)) / cols).floor(),
        ((ui.available_height() - spacing.y * (rows - 1.0)) / rows - caption).max(least.y),
    )
    .max(egui::Vec2::splat(16.0))
}

/// The height of a plot given `height` (its cell's less its caption's extra rows), at least
/// the least plot a person can read (`PLOT_LEAST_ROWS`): a caption that wraps makes its cell
/// taller rather than its plot too short for two labelled ticks (the panel scrolls).
pub fn plot_height(ui: &egui::Ui, height: f32) -> f32 {
    height.max(PLOT_LEAST_ROWS[1] * ui.text_style_height(&egui::TextStyle::Body))
}

/// One cell of a row of plots (`horizontal_wrapped`), recorded as `what`: its plot of size
/// `cell` ([`plot_cell`]) and caption are allocated before `add` draws them, so a cell that
/// does not fit on the row goes to the next one.
pub fn plot_cell_ui<R>(
    ui: &mut egui::Ui,
    cell: egui::Vec2,
    what: impl Into<String>,
    add: impl FnOnce(&mut egui::Ui) -> R,
) -> R {
    let caption = ui.text_style_height(&egui::TextStyle::Body) + ui.spacing().item_spacing.y;
    ui.allocate_ui(egui::vec2(cell.x, cell.y + caption), |ui| {
        super::placed::scope(ui, what, add)
    })
    .inner
}

/// A plot shown and recorded for the layout checks ([`super::placed::plot`]).
pub trait ShowRecorded<'a> {
    /// Shows the plot as `Plot::show` does and records its plotting area as `id`, titled
    /// `title` (the caption the caller drew above it; empty where it has none).
    fn show_as<R>(
        self,
        ui: &mut egui::Ui,
        id: &str,
        title: &str,
        add: impl FnOnce(&mut PlotUi<'a>) -> R + 'a,
    ) -> egui_plot::PlotResponse<R>;
}

impl<'a> ShowRecorded<'a> for Plot<'a> {
    fn show_as<R>(
        self,
        ui: &mut egui::Ui,
        id: &str,
        title: &str,
        add: impl FnOnce(&mut PlotUi<'a>) -> R + 'a,
    ) -> egui_plot::PlotResponse<R> {
        let response = self.show(ui, add);
        super::placed::plot(ui, id, title, response.response.rect);
        response
    }
}

/// A plot's caption: its title wrapped to the width ([`crate::ui::wrap`], never cut). Returns
/// the height it took beyond one row of text, which the plot under it gives up so that the
/// cell keeps its size.
pub fn caption(ui: &mut egui::Ui, text: &str) -> f32 {
    caption_keyed(ui, text, &[])
}

/// A plot's caption and, under it, the key of its curves: each name in its curve's colour.
/// The key sits outside the plotting area, where egui_plot's legend would cover the curves.
/// Returns the height beyond one row of text, as [`caption`] does; an empty `text` draws the
/// key alone.
pub fn caption_keyed(ui: &mut egui::Ui, text: &str, keys: &[(&str, egui::Color32)]) -> f32 {
    let row = ui.text_style_height(&egui::TextStyle::Body);
    let rect = ui
        .vertical(|ui| {
            if !text.is_empty() {
                crate::ui::wrap::wrapped(ui, text);
            }
            if !keys.is_empty() {
                ui.horizontal_wrapped(|ui| {
                    for (name, color) in keys {
                        crate::ui::wrap::colored(ui, *color, format!("■ {name}"));
                    }
                });
            }
        })
        .response
        .rect;
    (rect.height() - row).max(0.0)
}

/// The plots of `tracks` side by side, filling the space left (three curves each, coloured by
/// axis, with a legend), and a playhead at `playhead_secs` if given.
pub fn track_plots(ui: &mut egui::Ui, tracks: &[ParamTrack], playhead_secs: Option<f64>) {
    let cell = plot_cell(ui, tracks.len(), 1);
    ui.horizontal_wrapped(|ui| {
        for track in tracks {
            let names = track.channels.names();
            let points: [Vec<PlotPoint>; 3] = [0, 1, 2].map(|k| {
                track
                    .samples
                    .iter()
                    .map(|(t, v)| PlotPoint::new(*t, v[k]))
                    .collect()
            });
            let axes = track.channels.axes();
            let series: Vec<Series> = (0..3)
                .map(|k| Series {
                    label: &names[k],
                    color: CURVE_COLORS[axes[k]],
                    points: &points[k],
                })
                .collect();
            plot_cell_ui(ui, cell, format!("plot: {}", track.title), |ui| {
                ui.set_width(cell.x);
                let keys: Vec<(&str, egui::Color32)> =
                    series.iter().map(|s| (s.label, s.color)).collect();
                let extra = caption_keyed(ui, &track.title, &keys);
                Plot::new(track.title.as_str())
                    .width(cell.x)
                    .height(crate::ui::fcurves::plot_height(ui, cell.y - extra))
                    .min_size(egui::Vec2::splat(16.0))
                    .readable_axes(ui, "", "")
                    // A flat track keeps labelled ticks: a degree either side at least.
                    .include_y(-1.0)
                    .include_y(1.0)
                    .allow_scroll(false)
                    .show_as(ui, &track.title, &track.title, |plot| {
                        draw_series(plot, &series, 1.5, playhead_secs)
                    });
            });
        }
    });
}

/// Settings and a cache of the curves of the track on show.
#[derive(Clone, Debug)]
pub struct FCurvePanel {
    /// The Euler convention of the Euler curves.
    pub convention: EulerConvention,
    /// Unwrapped (continuous rotation) or raw (orientation, as extracted) curves.
    pub unwrap: bool,
    cache: Option<(u64, EulerConvention, bool, Curves)>,
}

impl FCurvePanel {
    /// A panel in `convention`, raw or unwrapped.
    pub fn new(convention: EulerConvention, unwrap: bool) -> Self {
        Self {
            convention,
            unwrap,
            cache: None,
        }
    }

    /// The curves of the track `key` (any number that changes when the track does), computing
    /// them from `rotations()` only when the key or the settings changed.
    pub fn curves(
        &mut self,
        key: u64,
        dt_secs: f64,
        rotations: impl FnOnce() -> Vec<DQuat>,
    ) -> &Curves {
        let stale = self
            .cache
            .as_ref()
            .is_none_or(|(k, c, u, _)| *k != key || *c != self.convention || *u != self.unwrap);
        if stale {
            let curves = Curves::new(&rotations(), dt_secs, self.convention, self.unwrap);
            self.cache = Some((key, self.convention, self.unwrap, curves));
        }
        match &self.cache {
            Some((_, _, _, curves)) => curves,
            None => unreachable!("filled above"),
        }
    }

    /// The settings row and the plots of track `key` with the playhead at `playhead_secs`.
    #[allow(clippy::too_many_arguments)]
    pub fn ui(
        &mut self,
        ui: &mut egui::Ui,
        title: &str,
        representation: Representation,
        key: u64,
        dt_secs: f64,
        rotations: impl FnOnce() -> Vec<DQuat>,
        playhead_secs: f64,
    ) {
        ui.horizontal_wrapped(|ui| {
            crate::ui::wrap::strong(ui, title);
            ui.separator();
            super::widgets::convention_picker(ui, "euler convention", &mut self.convention);
            ui.checkbox(&mut self.unwrap, TEXT.unwrapped.get())
                .on_hover_text(TEXT.unwrapped_hover.get());
            crate::ui::wrap::rich(
                ui,
                TEXT.showing
                    .fill(&[("representation", &representation.label())]),
            );
        });
        let convention = self.convention;
        let curves = self.curves(key, dt_secs, rotations);
        if curves.gimbal_lock_samples > 0 && representation.shows_euler() {
            crate::ui::wrap::colored(
                ui,
                palette::WARNING_AMBER,
                TEXT.gimbal_lock_samples
                    .fill(&[("n", &curves.gimbal_lock_samples)]),
            );
        }
        if let (Some(&t), true) = (
            curves.expmap_breaks_secs.first(),
            representation.shows_expmap(),
        ) {
            crate::ui::wrap::colored(
                ui,
                palette::WARNING_AMBER,
                TEXT.expmap_break.fill(&[
                    ("t", &crate::readout::format_number(t)),
                    (
                        "more",
                        &match curves.expmap_breaks_secs.len() {
                            1 => String::new(),
                            n => TEXT.and_more.fill(&[("n", &(n - 1))]),
                        },
                    ),
                ]),
            );
        }
        let samples = |values: &[DVec3]| -> Vec<(f64, [f64; 3])> {
            curves
                .times_secs
                .iter()
                .zip(values)
                .map(|(&t, v)| (t, v.to_array()))
                .collect()
        };
        let tracks: Vec<ParamTrack> = [
            representation.shows_euler().then(|| {
                ParamTrack::new(
                    TEXT.euler_angles_deg.get(),
                    Channels::Euler(convention),
                    samples(&curves.euler_deg),
                )
            }),
            representation.shows_expmap().then(|| {
                ParamTrack::new(
                    TEXT.rotvec_deg.get(),
                    Channels::RotVec,
                    samples(&curves.rotvec_deg),
                )
            }),
        ]
        .into_iter()
        .flatten()
        .collect();
        track_plots(ui, &tracks, Some(playhead_secs));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rotation::Axis;

    #[test]
    fn the_dance_hips_have_one_forced_expmap_break_and_a_plain_spin_none() {
        let dance = crate::mocap::procedural::dance();
        let hips = dance.skeleton.find("Hips").expect("CMU naming");
        let qs: Vec<DQuat> = (0..dance.clip.frame_count())
            .map(|f| dance.clip.frame(f).rotations[hips].as_dquat())
            .collect();
        let dt = f64::from(dance.clip.frame_time_secs());
        let conv = dance.skeleton.joint_convention(hips);
        let curves = Curves::new(&qs, dt, conv, true);
        assert_eq!(curves.expmap_breaks_secs, vec![259.0 * dt]);
        assert!(
            Curves::new(&qs, dt, conv, false)
                .expmap_breaks_secs
                .is_empty()
        );
        let spin: Vec<DQuat> = (0..400)
            .map(|i| DQuat::from_rotation_y(f64::from(i) * 0.05))
            .collect();
        let spin_curves = Curves::new(&spin, dt, conv, true);
        assert!(spin_curves.expmap_breaks_secs.is_empty());
    }

    #[test]
    fn euler_channels_name_and_colour_by_axis_and_position() {
        let zxz = EulerConvention::intrinsic([Axis::Z, Axis::X, Axis::Z]);
        let c = Channels::Euler(zxz);
        assert_eq!(c.names(), ["Z (1)", "X (2)", "Z (3)"].map(String::from));
        assert_eq!(c.axes(), [2, 0, 2]);
        assert_eq!(Channels::RotVec.axes(), [0, 1, 2]);
    }

    #[test]
    fn rotvec_tracks_unwrap_across_the_half_turn() {
        // A spin about z through 180°: extraction flips to −179°, the unwrapped track goes on.
        let track = ParamTrack::new(
            "spin",
            Channels::RotVec,
            vec![(0.0, [0.0, 0.0, 178.0]), (1.0, [0.0, 0.0, -179.0])],
        )
        .unwrapped();
        assert!(
            (track.samples[1].1[2] - 181.0).abs() < 1e-6,
            "{:?}",
            track.samples
        );
        let euler = ParamTrack::new(
            "e",
            Channels::Euler(EulerConvention::intrinsic([Axis::X, Axis::Y, Axis::Z])),
            vec![(0.0, [0.0, 0.0, 178.0]), (1.0, [0.0, 0.0, -179.0])],
        );
        assert_eq!(euler.clone().unwrapped(), euler);
    }
}
