//! Overlaid F-curves of one joint in several clips (an original and versions of it: noisy,
//! filtered, reconstructed): one small plot per curve component, one colour per clip (one
//! [`super::fcurves::Series`] each, drawn by [`super::fcurves::draw_series`] like every F-curve
//! plot), a shared time axis and the playhead. Where [`super::FCurvePanel`] shows the three components of one
//! track together, this shows one component of every track together, which is what a
//! comparison needs.
//!
//! Long clips are thinned for drawing: each plot keeps the first and last sample and the
//! minimum and maximum of every bucket of [`MAX_BUCKETS`] buckets, so spikes and jumps survive
//! while a 2,752-frame CMU clip costs a few hundred points per curve instead of thousands.

use super::fcurves::Representation;
use super::fcurves::{Curves, Series, draw_series};
use super::widgets::TEXT;
use crate::rotation::EulerConvention;
use crate::ui::axes::Readable;
use crate::ui::fcurves::ShowRecorded;
use egui_plot::{Plot, PlotPoint};
use glam::{DQuat, DVec3};

/// Buckets per curve when thinning (two points each).
pub const MAX_BUCKETS: usize = 400;

/// One clip's rotations of the joint on show.
#[derive(Clone, Debug)]
pub struct Track {
    /// Legend text.
    pub label: String,
    /// Curve colour.
    pub color: egui::Color32,
    /// The joint's local rotation in every frame.
    pub rotations: Vec<DQuat>,
}

/// A track's curves, thinned, ready to plot: per component, (time, degrees) points.
#[derive(Clone, Debug)]
struct Prepared {
    label: String,
    color: egui::Color32,
    euler: [Vec<PlotPoint>; 3],
    rotvec: [Vec<PlotPoint>; 3],
}

/// The comparison plots and a cache of their points.
#[derive(Clone, Debug)]
pub struct TrackComparison {
    /// Raw (as extracted frame by frame) or unwrapped Euler and rotation-vector curves.
    pub unwrap: bool,
    cache: Option<(u64, bool, Vec<Prepared>)>,
}

impl TrackComparison {
    /// Plots with raw or unwrapped curves.
    pub fn new(unwrap: bool) -> Self {
        Self {
            unwrap,
            cache: None,
        }
    }

    /// The settings row (title, legend, raw/unwrapped) and one row of three plots per
    /// representation on show, or only plot `only` of them ([`TrackComparison::count`]) across
    /// the width. `key` is any number that changes when the tracks do; `tracks()` is only
    /// called then. Euler curves are in `convention`.
    #[allow(clippy::too_many_arguments)]
    pub fn ui(
        &mut self,
        ui: &mut egui::Ui,
        title: &str,
        representation: Representation,
        convention: EulerConvention,
        key: u64,
        dt_secs: f64,
        tracks: impl FnOnce() -> Vec<Track>,
        playhead_secs: f64,
        only: Option<usize>,
    ) {
        let stale = self
            .cache
            .as_ref()
            .is_none_or(|(k, u, _)| *k != key || *u != self.unwrap);
        if stale {
            let prepared = tracks()
                .into_iter()
                .map(|t| prepare(t, dt_secs, convention, self.unwrap))
                .collect();
            self.cache = Some((key, self.unwrap, prepared));
        }
        let Some((_, _, prepared)) = &self.cache else {
            return;
        };
        ui.horizontal_wrapped(|ui| {
            crate::ui::wrap::strong(ui, title);
            ui.checkbox(&mut self.unwrap, TEXT.unwrapped.get())
                .on_hover_text(TEXT.unwrapped_hover.get());
            for p in prepared {
                crate::ui::wrap::colored(ui, p.color, &p.label);
            }
            crate::ui::wrap::rich(ui, format!("· {} (E)", representation.label()));
        });
        let plots = Self::plots(representation, convention);
        let group = ui.make_persistent_id("track comparison");
        let plot_ui =
            |ui: &mut egui::Ui, cell: egui::Vec2, (euler, k, name): &(bool, usize, String)| {
                super::fcurves::plot_cell_ui(ui, cell, format!("plot: {name}"), |ui| {
                    ui.set_width(cell.x);
                    let extra = super::fcurves::caption(ui, name);
                    Plot::new(group.with((euler, k)))
                        .width(cell.x)
                        .height(crate::ui::fcurves::plot_height(ui, cell.y - extra))
                        .min_size(egui::Vec2::splat(16.0))
                        .readable_axes(ui, "", "")
                        // A flat curve (a joint that does not turn about this axis) keeps
                        // labelled ticks: a degree either side at least.
                        .include_y(-1.0)
                        .include_y(1.0)
                        .link_axis(group, [true, false])
                        .link_cursor(group, [true, false])
                        .allow_scroll(false)
                        .show_as(ui, &format!("tracks {euler} {k}"), name, |plot| {
                            let series: Vec<Series> = prepared
                                .iter()
                                .map(|p| Series {
                                    label: &p.label,
                                    color: p.color,
                                    points: if *euler { &p.euler[*k] } else { &p.rotvec[*k] },
                                })
                                .collect();
                            draw_series(plot, &series, 1.4, Some(playhead_secs));
                        });
                });
            };
        if let Some(i) = only {
            let cell = super::fcurves::plot_cell(ui, 1, 1);
            plot_ui(ui, cell, &plots[i % plots.len()]);
            return;
        }
        let cell = super::fcurves::plot_cell(ui, 3, plots.len() / 3);
        for row in plots.chunks(3) {
            ui.horizontal_wrapped(|ui| {
                for plot in row {
                    plot_ui(ui, cell, plot);
                }
            });
        }
    }

    /// The plots [`TrackComparison::ui`] shows for `representation`, in order: per plot
    /// whether it is an Euler channel (else a rotation-vector one), its component and caption.
    fn plots(
        representation: Representation,
        convention: EulerConvention,
    ) -> Vec<(bool, usize, String)> {
        let [a, b, c] = convention.axes;
        let mut out = Vec::new();
        if representation.shows_euler() {
            out.extend([a, b, c].iter().enumerate().map(|(k, axis)| {
                let name = TEXT.euler_channel.fill(&[
                    ("conv", &convention),
                    ("axis", &axis.letter()),
                    ("k", &(k + 1)),
                ]);
                (true, k, name)
            }));
        }
        if representation.shows_expmap() {
            out.extend(
                ["x", "y", "z"]
                    .iter()
                    .enumerate()
                    .map(|(k, s)| (false, k, TEXT.rotvec_channel.fill(&[("axis", s)]))),
            );
        }
        out
    }

    /// How many plots [`TrackComparison::ui`] shows for `representation`: three per
    /// representation on show.
    pub fn count(representation: Representation) -> usize {
        3 * (usize::from(representation.shows_euler()) + usize::from(representation.shows_expmap()))
    }
}

/// Curves of a track in degrees, thinned to [`MAX_BUCKETS`].
fn prepare(track: Track, dt_secs: f64, convention: EulerConvention, unwrap: bool) -> Prepared {
    let curves = Curves::new(&track.rotations, dt_secs, convention, unwrap);
    let component = |values: &[DVec3], k: usize| -> Vec<PlotPoint> {
        let ys: Vec<f64> = values.iter().map(|v| v[k]).collect();
        thin(&curves.times_secs, &ys, MAX_BUCKETS)
            .into_iter()
            .map(PlotPoint::from)
            .collect()
    };
    Prepared {
        label: track.label,
        color: track.color,
        euler: [0, 1, 2].map(|k| component(&curves.euler_deg, k)),
        rotvec: [0, 1, 2].map(|k| component(&curves.rotvec_deg, k)),
    }
}

/// At most about 2·`buckets` + 2 points of the curve (`xs`, `ys`): all of them when there are
/// few; otherwise the first, the last, and each bucket's minimum and maximum in time order.
pub fn thin(xs: &[f64], ys: &[f64], buckets: usize) -> Vec<[f64; 2]> {
    let n = xs.len().min(ys.len());
    if n <= 2 * buckets + 2 || buckets == 0 {
        return (0..n).map(|i| [xs[i], ys[i]]).collect();
    }
    let mut out = Vec::with_capacity(2 * buckets + 2);
    out.push([xs[0], ys[0]]);
    for b in 0..buckets {
        let (lo, hi) = (1 + b * (n - 2) / buckets, 1 + (b + 1) * (n - 2) / buckets);
        let by_value = |i: &usize, j: &usize| ys[*i].total_cmp(&ys[*j]);
        let (Some(min), Some(max)) = ((lo..hi).min_by(by_value), (lo..hi).max_by(by_value)) else {
            continue;
        };
        let (first, second) = if min <= max { (min, max) } else { (max, min) };
        out.push([xs[first], ys[first]]);
        if second != first {
            out.push([xs[second], ys[second]]);
        }
    }
    out.push([xs[n - 1], ys[n - 1]]);
    out
}
