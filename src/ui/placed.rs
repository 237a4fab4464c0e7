//! Where the panels, plots, tables and headline readouts of a frame were laid out, so that a
//! test can find overlaps and things cut off from egui's own layout at any window size, UI
//! scale and language (tests/viewer/stage_layout.rs).
//!
//! The shell records its panels; [`scope`] records a plot or a table as the whole rectangle its
//! widgets took (axes and labels included, not only the plot frame). Records live in egui's
//! temporary memory and are taken by the shell after each frame ([`take`]).

use egui::{Id, Rect, Ui};

/// One laid-out thing.
#[derive(Clone, Debug, PartialEq)]
pub struct Placed {
    /// What it is: "panel: controls", "plot: residuals", "headline: euler-error".
    pub what: String,
    /// Where it was laid out (points).
    pub rect: Rect,
    /// The part of the screen it may draw into (its panel or scroll area).
    pub clip: Rect,
    /// Inside a scroll area that scrolls horizontally, vertically: whatever lies outside
    /// `clip` along a scrolled axis is reachable with its scroll bar.
    pub scrolled: [bool; 2],
}

fn records_id() -> Id {
    Id::unique("kaiten placed")
}

fn scrolled_id() -> Id {
    Id::unique("kaiten placed scrolled")
}

/// Records `what` at `rect`, clipped as `ui` clips.
pub fn record(ui: &Ui, what: impl Into<String>, rect: Rect) {
    let scrolled = ui
        .ctx()
        .data(|d| d.get_temp::<[bool; 2]>(scrolled_id()))
        .unwrap_or_default();
    let placed = Placed {
        what: what.into(),
        rect,
        clip: ui.clip_rect(),
        scrolled,
    };
    ui.ctx().data_mut(|d| {
        d.get_temp_mut_or_default::<Vec<Placed>>(records_id())
            .push(placed)
    });
}

/// Runs `add` in a vertical layout of its own and records everything it laid out as `what` (a
/// plot with its caption and axes, a table).
pub fn scope<R>(ui: &mut Ui, what: impl Into<String>, add: impl FnOnce(&mut Ui) -> R) -> R {
    let inner = ui.vertical(add);
    record(ui, what, inner.response.rect);
    inner.inner
}

/// Runs `add` as the content of a scroll area scrolling along `axes` (horizontal,
/// vertical): what it records may extend past its clip along those axes.
pub fn scrolled<R>(ui: &mut Ui, axes: [bool; 2], add: impl FnOnce(&mut Ui) -> R) -> R {
    let before: [bool; 2] = ui
        .ctx()
        .data(|d| d.get_temp(scrolled_id()))
        .unwrap_or_default();
    let now = [before[0] || axes[0], before[1] || axes[1]];
    ui.ctx().data_mut(|d| d.insert_temp(scrolled_id(), now));
    let out = add(ui);
    ui.ctx().data_mut(|d| d.insert_temp(scrolled_id(), before));
    out
}

/// A bottom panel's content, top to bottom, in a vertical scroll area of its own: it fills
/// the height it is given, and where a small window or a large UI scale leaves less than its
/// plots' least size, the rest is reached with the scroll bar instead of spilling into the
/// next panel.
pub fn vertical_scroll<R>(ui: &mut Ui, id: &str, add: impl FnOnce(&mut Ui) -> R) -> R {
    egui::ScrollArea::vertical()
        .id_salt(id)
        .auto_shrink([false, false])
        .show(ui, |ui| {
            ui.vertical(|ui| scrolled(ui, [false, true], add)).inner
        })
        .inner
}

/// Takes this pass's records (the shell calls it at the start of each pass and keeps what the
/// last pass left).
pub fn take(ctx: &egui::Context) -> Vec<Placed> {
    ctx.data_mut(|d| std::mem::take(d.get_temp_mut_or_default::<Vec<Placed>>(records_id())))
}

/// A plot as it was laid out: its id, its title and the rectangle of its plotting area (axes
/// outside it).
#[derive(Clone, Debug, PartialEq)]
pub struct PlacedPlot {
    /// The plot's id (what its `egui_plot::Plot` was made with).
    pub id: String,
    /// Its title, as the string table gives it.
    pub title: String,
    /// The plotting area (points); tick labels lie just outside it.
    pub frame: Rect,
}

fn plots_id() -> Id {
    Id::unique("kaiten placed plots")
}

/// Records a plot whose plotting area is `frame` (the `response.rect` of
/// `egui_plot::Plot::show`), titled `title`.
pub fn plot(ui: &Ui, id: impl Into<String>, title: &str, frame: Rect) {
    let placed = PlacedPlot {
        id: id.into(),
        title: title.to_string(),
        frame,
    };
    ui.ctx().data_mut(|d| {
        d.get_temp_mut_or_default::<Vec<PlacedPlot>>(plots_id())
            .push(placed)
    });
}

/// Takes this pass's plot records (as [`take`] does its other records).
pub fn take_plots(ctx: &egui::Context) -> Vec<PlacedPlot> {
    ctx.data_mut(|d| std::mem::take(d.get_temp_mut_or_default::<Vec<PlacedPlot>>(plots_id())))
}

/// A text as egui laid it out: the whole text, its rows exactly as laid out, and where.
#[derive(Clone, Debug, PartialEq)]
pub struct LaidText {
    /// The text as given to egui.
    pub text: String,
    /// The rows it was laid out in (without the line feeds between them).
    pub lines: Vec<String>,
    /// Where it was drawn (points).
    pub rect: Rect,
    /// It was cut with an ellipsis (egui's truncation).
    pub elided: bool,
    /// Drawn upright (not turned, as a vertical axis's title is).
    pub upright: bool,
    /// It was drawn partly outside the rectangle it is clipped to (its panel or scroll area):
    /// a row cut through, or rows cut off.
    pub cut: bool,
}

/// Every text among `shapes` (the shapes of a frame's output), in paint order.
pub fn texts(shapes: &[egui::epaint::ClippedShape]) -> Vec<LaidText> {
    fn walk(shape: &egui::Shape, clip: Rect, out: &mut Vec<LaidText>) {
        match shape {
            egui::Shape::Vec(shapes) => shapes.iter().for_each(|s| walk(s, clip, out)),
            egui::Shape::Text(t) if !t.galley.is_empty() => {
                let rect = t.visual_bounding_rect();
                out.push(LaidText {
                    text: t.galley.text().to_string(),
                    lines: t.galley.rows.iter().map(|r| r.row.text()).collect(),
                    rect,
                    elided: t.galley.elided,
                    upright: t.angle == 0.0,
                    cut: rect.intersects(clip) && !clip.expand(SLACK).contains_rect(rect),
                })
            }
            _ => {}
        }
    }
    let mut out = Vec::new();
    for s in shapes {
        walk(&s.shape, s.clip_rect, &mut out);
    }
    out
}

/// Whether `title` was shown whole among a frame's `texts`: some text is it (less the line
/// feeds [`crate::ui::wrap`] put between its rows), not cut with an ellipsis, its rows giving
/// all of it. An empty title counts as shown.
pub fn title_shown(title: &str, texts: &[LaidText]) -> bool {
    let whole = title.replace('\n', "");
    title.is_empty()
        || texts
            .iter()
            .any(|t| t.text.replace('\n', "") == whole && !t.elided && t.lines.concat() == whole)
}

/// The tick labels of a plot whose plotting area is `frame` among a frame's `texts`: the
/// upright one-row texts with a digit that egui_plot set just under the area (x) and just left
/// of it (y), in the order drawn.
pub fn ticks(frame: Rect, texts: &[LaidText]) -> [Vec<String>; 2] {
    tick_texts(frame, texts).map(|v| v.iter().map(|t| t.text.clone()).collect())
}

/// The tick labels of [`ticks`] themselves.
fn tick_texts(frame: Rect, texts: &[LaidText]) -> [Vec<&LaidText>; 2] {
    let tick = |t: &&LaidText| {
        t.upright
            && t.lines.len() == 1
            && t.text.chars().count() <= 12
            && t.text.contains(|c: char| c.is_ascii_digit())
    };
    let x = texts
        .iter()
        .filter(tick)
        .filter(|t| {
            let c = t.rect.center();
            (frame.min.x - 2.0..=frame.max.x + 2.0).contains(&c.x)
                && (frame.max.y - 2.0..=frame.max.y + 2.0 * t.rect.height() + 2.0)
                    .contains(&t.rect.min.y)
        })
        .collect();
    let y = texts
        .iter()
        .filter(tick)
        .filter(|t| {
            let c = t.rect.center();
            (frame.min.y - 2.0..=frame.max.y + 2.0).contains(&c.y)
                && (frame.min.x - 8.0..=frame.min.x + 8.0).contains(&t.rect.max.x)
        })
        .collect();
    [x, y]
}

/// The texts drawn inside a plot's plotting area `frame` among a frame's `texts`, other than
/// its tick labels ([`ticks`] lie outside it): legends and notes that cover the curves.
pub fn inside(frame: Rect, texts: &[LaidText]) -> Vec<String> {
    let area = frame.shrink(SLACK);
    let [x, y] = tick_texts(frame, texts);
    texts
        .iter()
        .filter(|t| !x.iter().chain(&y).any(|tick| std::ptr::eq(*tick, *t)))
        .filter(|t| area.intersects(t.rect.shrink(SLACK)))
        .map(|t| t.text.clone())
        .collect()
}

/// The texts among `texts` that overlap a tick label of the plot whose plotting area is
/// `frame` (a label over the plot's title), each as "label / text".
pub fn over_ticks(frame: Rect, texts: &[LaidText]) -> Vec<String> {
    let [x, y] = tick_texts(frame, texts);
    let mut out = Vec::new();
    for tick in x.iter().chain(&y) {
        for t in texts {
            if std::ptr::eq(*tick, t) {
                continue;
            }
            if tick.rect.shrink(SLACK).intersects(t.rect.shrink(SLACK)) {
                out.push(format!("{} / {}", tick.text, t.text));
            }
        }
    }
    out
}

/// Slack in points: egui rounds rectangles to pixels and separators overhang by a fraction.
const SLACK: f32 = 1.5;

/// What is wrong with a layout: pairs that overlap (neither inside the other), and things cut
/// off by their clip rectangle where no scroll bar reaches them. Empty for a good layout.
pub fn problems(placed: &[Placed]) -> Vec<String> {
    let mut out = Vec::new();
    let shrink = |r: Rect| r.shrink(SLACK);
    for (i, a) in placed.iter().enumerate() {
        let clip = a.clip.expand(SLACK);
        let cut_x = !a.scrolled[0] && (a.rect.min.x < clip.min.x || a.rect.max.x > clip.max.x);
        let cut_y = !a.scrolled[1] && (a.rect.min.y < clip.min.y || a.rect.max.y > clip.max.y);
        if cut_x || cut_y {
            out.push(format!(
                "{} at {:?} is cut off by {:?} with no scroll bar",
                a.what, a.rect, a.clip
            ));
        }
        for b in &placed[i + 1..] {
            // Only what is on screen can overlap: the visible parts.
            let (va, vb) = (a.rect.intersect(a.clip), b.rect.intersect(b.clip));
            let nested = va.expand(SLACK).contains_rect(vb) || vb.expand(SLACK).contains_rect(va);
            if shrink(va).intersects(shrink(vb)) && !nested {
                out.push(format!(
                    "{} at {:?} overlaps {} at {:?}",
                    a.what, va, b.what, vb
                ));
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use egui::pos2;

    fn at(what: &str, rect: Rect, clip: Rect, scrolled: [bool; 2]) -> Placed {
        Placed {
            what: what.into(),
            rect,
            clip,
            scrolled,
        }
    }

    #[test]
    fn overlaps_and_cut_offs_are_found_and_nesting_is_not_one() {
        let screen = Rect::from_min_max(pos2(0.0, 0.0), pos2(100.0, 100.0));
        let a = Rect::from_min_max(pos2(0.0, 0.0), pos2(50.0, 50.0));
        let b = Rect::from_min_max(pos2(40.0, 40.0), pos2(90.0, 90.0));
        let inside_a = Rect::from_min_max(pos2(10.0, 10.0), pos2(20.0, 20.0));
        assert_eq!(
            problems(&[
                at("a", a, screen, [false; 2]),
                at("b", b, screen, [false; 2])
            ])
            .len(),
            1
        );
        assert!(
            problems(&[
                at("a", a, screen, [false; 2]),
                at("in", inside_a, screen, [false; 2])
            ])
            .is_empty()
        );
        let tall = Rect::from_min_max(pos2(0.0, 0.0), pos2(50.0, 200.0));
        assert_eq!(problems(&[at("tall", tall, screen, [false; 2])]).len(), 1);
        assert!(problems(&[at("tall", tall, screen, [false, true])]).is_empty());
        // A vertical scroll bar does not reach what is cut off at the side.
        let wide = Rect::from_min_max(pos2(0.0, 0.0), pos2(200.0, 50.0));
        assert_eq!(
            problems(&[at("wide", wide, screen, [false, true])]).len(),
            1
        );
        // Touching edges are not an overlap.
        let right = Rect::from_min_max(pos2(50.0, 0.0), pos2(100.0, 50.0));
        assert!(
            problems(&[
                at("a", a, screen, [false; 2]),
                at("r", right, screen, [false; 2])
            ])
            .is_empty()
        );
    }
}
