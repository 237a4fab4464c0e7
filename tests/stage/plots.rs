//! Plots an audience can read: on every screen, both languages, both sizes, stage and not,
//! each axis has at least two labelled ticks, each title is shown whole (wrapped, not cut),
//! nothing is written over the curves (legends and notes lie outside the plotting area) and
//! no tick label lies over another text.

use super::shown;

/// Plots whose x axis names categories (layouts under their bars), not numbers: their tick
/// labels are not all numerals, so only their y axis is counted.
const CATEGORY_X: [&str; 1] = ["fk-speed bars"];

#[test]
fn every_plot_has_two_ticks_a_whole_title_and_nothing_over_its_curves() {
    let mut problems = Vec::new();
    let mut plots = 0;
    for shown in shown() {
        for layout in &shown.layouts {
            for plot in &layout.plots {
                plots += 1;
                let at = format!("{} {:?} at {}", layout.demo, plot.id, shown.name);
                if !CATEGORY_X.contains(&plot.id.as_str()) && plot.x_ticks.len() < 2 {
                    problems.push(format!("{at}: x ticks {:?}", plot.x_ticks));
                }
                if plot.y_ticks.len() < 2 {
                    problems.push(format!("{at}: y ticks {:?}", plot.y_ticks));
                }
                if !plot.title_shown {
                    problems.push(format!("{at}: title {:?} cut", plot.title));
                }
                if !plot.inside.is_empty() {
                    problems.push(format!("{at}: over the curves {:?}", plot.inside));
                }
                if !plot.over_ticks.is_empty() {
                    problems.push(format!("{at}: tick over text {:?}", plot.over_ticks));
                }
            }
        }
    }
    // The talk has its plots: F-curves, rates, residuals, the rate-distortion plot.
    assert!(plots > 40, "only {plots} plots laid out");
    assert!(
        problems.is_empty(),
        "{} problems:\n{}",
        problems.len(),
        problems.join("\n")
    );
}
