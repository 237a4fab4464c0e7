//! Plot axes an audience can read: tick steps of 1, 2 or 5 times a power of ten, spaced so that
//! each label has room at the current text size, and at least two labelled ticks on every axis
//! whatever the plot's size and range.
//!
//! egui_plot's own spacer steps by powers of ten only and drops a label that does not fit its
//! step, so at stage text sizes a plot spanning 0–70° kept only "0" (steps of 10 were too close
//! for the large labels, the next step, 100, lies outside the range). [`Readable`] replaces the
//! spacers and formatters of a plot's main axes with [`steps`] and [`tick_label`].

use egui::{Rangef, Ui};
use egui_plot::{AxisHints, GridInput, GridMark, Plot};

/// The least distance between grid lines that egui_plot's grid input is based on (points):
/// [`Readable`] sets it, so that a spacer can tell points per unit from its input.
const GRID_MIN: f32 = 8.0;

/// Label steps: 1, 2, 5 times a power of ten, from 1e-9 to 1e12.
fn candidates() -> impl DoubleEndedIterator<Item = f64> + Clone {
    (-9..=12).flat_map(|e| [1.0, 2.0, 5.0].map(|m| m * 10f64.powi(e)))
}

/// Multiples of `step` in `lo..=hi`.
fn marks_in(lo: f64, hi: f64, step: f64) -> i64 {
    ((hi / step).floor() - (lo / step).ceil() + 1.0).max(0.0) as i64
}

/// The step between labelled ticks for an axis showing `lo..=hi` at `px_per_unit` points per
/// unit: the smallest 1-2-5 step at least `least_px` apart; where that leaves fewer than two
/// ticks in the range, the largest step that leaves two still `fit_px` apart (the label's own
/// size: egui_plot drops a label closer to its neighbour than that). `None` for an empty or
/// degenerate range, or where no step leaves two labels room.
pub fn label_step(lo: f64, hi: f64, px_per_unit: f64, least_px: f64, fit_px: f64) -> Option<f64> {
    if !(lo.is_finite() && hi.is_finite() && px_per_unit.is_finite() && hi > lo) {
        return None;
    }
    let spaced = candidates().find(|&s| s * px_per_unit >= least_px)?;
    if marks_in(lo, hi, spaced) >= 2 {
        return Some(spaced);
    }
    candidates()
        .rev()
        .filter(|&s| s < spaced && s * px_per_unit >= fit_px)
        .find(|&s| marks_in(lo, hi, s) >= 2)
}

/// The labelled marks of an axis showing `lo..=hi` ([`label_step`]'s arguments): the multiples
/// of its step; where no step leaves two labels room, the odd multiples of the smallest step
/// whose double does (−100 and 100 on a ±180° axis 60 points tall, where 100 apart is closer
/// than a label's height and 200 leaves only 0). Empty where not even that fits.
pub fn marks(lo: f64, hi: f64, px_per_unit: f64, least_px: f64, fit_px: f64) -> Vec<GridMark> {
    if let Some(step) = label_step(lo, hi, px_per_unit, least_px, fit_px) {
        return steps(lo, hi, step);
    }
    if !(lo.is_finite() && hi.is_finite() && px_per_unit.is_finite() && hi > lo) {
        return Vec::new();
    }
    candidates()
        .filter(|&s| 2.0 * s * px_per_unit >= fit_px)
        .map(|s| {
            steps(lo, hi, s)
                .into_iter()
                .filter(|m| (m.value / s).round().rem_euclid(2.0) == 1.0)
                .map(|m| GridMark {
                    value: m.value,
                    step_size: 2.0 * s,
                })
                .collect::<Vec<_>>()
        })
        .find(|odd| odd.len() >= 2)
        .unwrap_or_default()
}

/// The grid marks of an axis at `step`: every multiple of it in `lo..=hi`, each with that step
/// (one line strength, one number of decimals for all).
pub fn steps(lo: f64, hi: f64, step: f64) -> Vec<GridMark> {
    let first = (lo / step).ceil() as i64;
    let last = (hi / step).floor() as i64;
    (first..=last)
        .map(|k| GridMark {
            // k × step is exact for k = 0: no "-0" tick.
            value: k as f64 * step,
            step_size: step,
        })
        .collect()
}

/// A tick's label: as many decimals as its step needs (0.5 → "0.5", 20 → "20"; an odd
/// multiple of half the step, as [`marks`] gives, those of the half: 0.5 at a step of 1), with
/// [`crate::readout::format_number`] for steps below 0.001 or from a million up; a negative's
/// minus typeset (U+2212) either way.
pub fn tick_label(mark: GridMark) -> String {
    let step = mark.step_size.abs();
    if mark.value == 0.0 {
        return "0".into();
    }
    if !(1e-3..1e6).contains(&step) {
        return crate::readout::format_number(mark.value);
    }
    let decimals = |step: f64| (-step.log10().floor()).max(0.0) as usize;
    let halves = mark.value / (0.5 * step);
    let odd_half = (halves - halves.round()).abs() < 1e-6 && halves.round().rem_euclid(2.0) == 1.0;
    let shown = if odd_half { 0.5 * step } else { step };
    crate::readout::format_fixed(mark.value, decimals(shown))
}

/// The marks of a log₁₀ axis showing `lo..=hi` (exponents): every decade, and where fewer than
/// two decades lie in view, 2 and 5 times each power of ten too, so that the axis has two
/// labels at least. Labelled by [`log_label`].
pub fn log_marks(lo: f64, hi: f64) -> Vec<GridMark> {
    if !(lo.is_finite() && hi.is_finite() && hi > lo) {
        return Vec::new();
    }
    let decades = |mantissas: &[f64]| -> Vec<GridMark> {
        (lo.floor() as i32 - 1..=hi.ceil() as i32)
            .flat_map(|e| mantissas.iter().map(move |m| (m * 10f64.powi(e)).log10()))
            .filter(|v| (lo..=hi).contains(v))
            .map(|value| GridMark {
                value,
                step_size: 1.0,
            })
            .collect()
    };
    let marks = decades(&[1.0]);
    if marks.len() >= 2 {
        marks
    } else {
        decades(&[1.0, 2.0, 5.0])
    }
}

/// The label of a log₁₀ axis's mark: the number it stands for ([`crate::readout::format_number`]).
pub fn log_label(mark: GridMark, _: &std::ops::RangeInclusive<f64>) -> String {
    crate::readout::format_number(10f64.powf(mark.value))
}

/// Rough width of `chars` digits in points for text rows `row_h` high (Ubuntu's and Noto's
/// digits are about half an em; a row is about 1.3 em).
fn label_width(chars: usize, row_h: f32) -> f32 {
    chars as f32 * 0.45 * row_h
}

/// A plot whose main axes tick at readable steps ([`label_step`]) for the text size of `ui`.
pub trait Readable: Sized {
    /// Both axes, titled `x_title` and `y_title` (empty for none).
    fn readable_axes(self, ui: &Ui, x_title: &str, y_title: &str) -> Self;
    /// The y axis only (the x axis keeps the caller's spacer and formatter), titled `y_title`.
    fn readable_y(self, ui: &Ui, y_title: &str) -> Self;
}

/// The least spacing of y labels for rows `row_h` high: a row and a half, at least the 30
/// points at which egui_plot shows a label at full strength.
fn least_y(row_h: f32) -> f64 {
    f64::from((1.6 * row_h).max(30.0))
}

/// `lo..=hi` less `margin` at each end: a y label centred on a tick nearer an end than half its
/// height sticks out of the plot, over its caption or the x axis's labels.
fn inner(lo: f64, hi: f64, margin: f64) -> (f64, f64) {
    if hi - lo > 2.0 * margin {
        (lo + margin, hi - margin)
    } else {
        (lo, hi)
    }
}

/// The axis's points per unit, and its range less half a label row (`row_h` high) at each end
/// ([`inner`]).
fn clear_of_labels(input: &GridInput, row_h: f32) -> (f64, (f64, f64)) {
    let px_per_unit = f64::from(GRID_MIN) / input.base_step_size;
    let margin = f64::from(0.5 * row_h) / px_per_unit;
    (px_per_unit, inner(input.bounds.0, input.bounds.1, margin))
}

fn y_spacer(row_h: f32) -> impl Fn(GridInput) -> Vec<GridMark> {
    move |input: GridInput| {
        let (px_per_unit, (lo, hi)) = clear_of_labels(&input, row_h);
        // Clear of the ends where there is room; in a plot too short for two labels so, the
        // whole range (a label at an end sticks out by less than half a row).
        let fit = f64::from(row_h.max(LABEL_SPACING.min + 0.5));
        let (full_lo, full_hi) = input.bounds;
        let inside = marks(lo, hi, px_per_unit, least_y(row_h), fit);
        if inside.is_empty() {
            marks(full_lo, full_hi, px_per_unit, least_y(row_h), fit)
        } else {
            inside
        }
    }
}

fn x_spacer(row_h: f32) -> impl Fn(GridInput) -> Vec<GridMark> {
    move |input: GridInput| {
        let (lo, hi) = input.bounds;
        let px_per_unit = f64::from(GRID_MIN) / input.base_step_size;
        // The widest label: the ends of the range, written at a fine step, and a row between
        // neighbours.
        let chars = [lo, hi]
            .map(|v| {
                tick_label(GridMark {
                    value: v,
                    step_size: (hi - lo).abs() / 10.0,
                })
                .chars()
                .count()
            })
            .into_iter()
            .max()
            .unwrap_or(1);
        // The ends keep their labels: half a label past the plot's side lies under the y
        // axis's labels, which keep clear of the bottom (`inner`), or in the gap to the next
        // plot.
        let width = label_width(chars, row_h);
        let least = f64::from((width + 1.5 * row_h).max(80.0));
        let fit = f64::from(width + 0.5 * row_h);
        marks(lo, hi, px_per_unit, least, fit)
    }
}

/// `spacer` (a plot's own, a log axis's decades) less the marks whose labels, rows `row_h`
/// high, would stick out past the ends of a vertical axis.
pub fn clear_of_ends<'a>(
    spacer: impl Fn(GridInput) -> Vec<GridMark> + 'a,
    row_h: f32,
) -> impl Fn(GridInput) -> Vec<GridMark> + 'a {
    move |input: GridInput| {
        let (_, (lo, hi)) = clear_of_labels(&input, row_h);
        spacer(input)
            .into_iter()
            .filter(|m| (lo..=hi).contains(&m.value))
            .collect()
    }
}

fn formatter(mark: GridMark, _: &std::ops::RangeInclusive<f64>) -> String {
    tick_label(mark)
}

/// The spacing (points) from which egui_plot draws a tick's label, faint at first, and from
/// which at full strength: labels closer than its minimum are dropped.
const LABEL_SPACING: Rangef = Rangef {
    min: 16.0,
    max: 24.0,
};

/// A main axis whose labels show wherever they fit (egui_plot's default fades them in from 60
/// points apart on x, which the two-tick fallback of [`label_step`] may go under).
fn hints(x: bool, title: &str) -> AxisHints<'static> {
    let hints = if x {
        AxisHints::new_x()
    } else {
        AxisHints::new_y()
    };
    hints
        .label(title.to_string())
        .formatter(formatter)
        .label_spacing(LABEL_SPACING)
}

impl Readable for Plot<'_> {
    fn readable_axes(self, ui: &Ui, x_title: &str, y_title: &str) -> Self {
        let row_h = ui.text_style_height(&egui::TextStyle::Body);
        self.grid_spacing(Rangef::new(GRID_MIN, 300.0))
            .custom_x_axes(vec![hints(true, x_title)])
            .x_grid_spacer(x_spacer(row_h))
            .readable_y(ui, y_title)
    }

    fn readable_y(self, ui: &Ui, y_title: &str) -> Self {
        let row_h = ui.text_style_height(&egui::TextStyle::Body);
        self.grid_spacing(Rangef::new(GRID_MIN, 300.0))
            .custom_y_axes(vec![hints(false, y_title)])
            .y_grid_spacer(y_spacer(row_h))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_range_of_seventy_degrees_in_a_short_plot_gets_steps_of_twenty() {
        // 0–70° over 230 points, labels at least 53 points apart: 10° is 33 points, 20° is 66.
        assert_eq!(label_step(0.0, 70.0, 230.0 / 70.0, 53.0, 20.0), Some(20.0));
    }

    #[test]
    fn two_ticks_even_where_the_spacing_wants_fewer() {
        // 0–9 in 60 points wanting 53 between labels: 10 leaves one tick (0), 5 leaves two.
        let step = label_step(0.0, 9.0, 60.0 / 9.0, 53.0, 20.0).expect("a step");
        assert_eq!(step, 5.0);
        assert_eq!(steps(0.0, 9.0, step).len(), 2);
        // A range off zero: 0.31–0.34.
        let step = label_step(0.31, 0.34, 100.0 / 0.03, 80.0, 20.0).expect("a step");
        assert!(steps(0.31, 0.34, step).len() >= 2, "{step}");
        assert_eq!(label_step(1.0, 1.0, 10.0, 10.0, 10.0), None);
        // Two labels 20 points high cannot share 15 points: no step.
        assert_eq!(label_step(0.0, 1.0, 15.0, 40.0, 20.0), None);
    }

    #[test]
    fn a_short_plot_of_a_wide_range_labels_odd_multiples() {
        // ±145° in 44 points with 16-point labels: 100 apart is 15 points, 200 leaves only 0.
        let ppu = 44.0 / 290.0;
        assert_eq!(label_step(-145.0, 145.0, ppu, 30.0, 16.0), None);
        let labels: Vec<String> = marks(-145.0, 145.0, ppu, 30.0, 16.0)
            .into_iter()
            .map(tick_label)
            .collect();
        assert_eq!(labels, ["−100", "100"]);
        // Half steps keep their decimal.
        let labels: Vec<String> = marks(-0.7, 0.7, 20.0, 30.0, 16.0)
            .into_iter()
            .map(tick_label)
            .collect();
        assert_eq!(labels, ["−0.5", "0.5"]);
    }

    #[test]
    fn a_log_axis_under_two_decades_gets_twos_and_fives() {
        // 0.3 to 8 (exponents −0.52 to 0.90): one decade mark (1), so 0.5, 1, 2, 5 too.
        let marks = log_marks(0.3f64.log10(), 8f64.log10());
        let labels: Vec<String> = marks.iter().map(|m| log_label(*m, &(0.0..=1.0))).collect();
        assert_eq!(labels, ["0.5", "1", "2", "5"]);
        assert_eq!(log_marks(-3.0, 2.0).len(), 6);
    }

    #[test]
    fn labels_have_the_decimals_of_their_step_and_no_negative_zero() {
        let m = |value, step_size| tick_label(GridMark { value, step_size });
        assert_eq!(m(0.5, 0.5), "0.5");
        assert_eq!(m(1.0, 0.5), "1.0");
        assert_eq!(m(-20.0, 20.0), "−20");
        assert_eq!(m(-0.0, 0.2), "0");
        assert_eq!(m(0.0003, 0.0001), "3×10⁻⁴");
    }
}
