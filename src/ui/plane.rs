//! A 2D plane canvas: a rectangle of plane coordinates drawn into an egui painter, with axis
//! ticks in the units the plane stands for, a pick of the point nearest the pointer, a heatmap
//! layer under everything and polylines on top. The blend-space demo lays its sequences out on
//! one; the averaging demo's barycentric triangle is one with no axes.
//!
//! The pure parts are [`PlaneMap`] (screen ↔ plane), [`PlaneMap::nearest`], [`nice_step`] /
//! [`ticks`] and [`heat_image`]; the egui part is [`Plane::show`] → [`PlaneUi`].

use super::palette;
use egui::{Color32, Pos2, Rect, Sense, Stroke, pos2, vec2};
use glam::DVec2;

/// Where the plane rectangle `lo..hi` lies on screen (`rect`, plane y up, screen y down).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlaneMap {
    /// Plane coordinates at the bottom-left corner of `rect`.
    pub lo: DVec2,
    /// Plane coordinates at the top-right corner of `rect`.
    pub hi: DVec2,
    /// The screen rectangle.
    pub rect: Rect,
}

impl PlaneMap {
    /// The screen position of plane point `p`.
    pub fn to_screen(&self, p: DVec2) -> Pos2 {
        let u = (p - self.lo) / (self.hi - self.lo);
        pos2(
            self.rect.min.x + u.x as f32 * self.rect.width(),
            self.rect.max.y - u.y as f32 * self.rect.height(),
        )
    }

    /// The plane point under screen position `s` (may lie outside `lo..hi`).
    pub fn to_plane(&self, s: Pos2) -> DVec2 {
        let u = DVec2::new(
            f64::from((s.x - self.rect.min.x) / self.rect.width()),
            f64::from((self.rect.max.y - s.y) / self.rect.height()),
        );
        self.lo + u * (self.hi - self.lo)
    }

    /// [`PlaneMap::to_plane`] clamped into `lo..hi`.
    pub fn to_plane_clamped(&self, s: Pos2) -> DVec2 {
        self.to_plane(s).clamp(self.lo, self.hi)
    }

    /// Index of the point of `points` (plane units) nearest screen position `s`, if one lies
    /// within `radius_px` of it on screen.
    pub fn nearest(&self, points: &[DVec2], s: Pos2, radius_px: f32) -> Option<usize> {
        points
            .iter()
            .enumerate()
            .map(|(i, &p)| (i, self.to_screen(p).distance(s)))
            .filter(|&(_, d)| d <= radius_px)
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .map(|(i, _)| i)
    }
}

/// The bounding box of `points` padded by 12% of its size (at least 0.1 plane units) on each
/// side: a view in which every point and a margin round it show.
pub fn padded_bounds(points: &[DVec2]) -> (DVec2, DVec2) {
    let lo = points.iter().copied().fold(DVec2::INFINITY, DVec2::min);
    let hi = points.iter().copied().fold(DVec2::NEG_INFINITY, DVec2::max);
    let pad = ((hi - lo) * 0.12).max(DVec2::splat(0.1));
    (lo - pad, hi + pad)
}

/// 1, 2 or 5 times a power of ten, the nearest at or above `raw` (for tick spacing).
pub fn nice_step(raw: f64) -> f64 {
    if !(raw.is_finite() && raw > 0.0) {
        return 1.0;
    }
    let base = 10f64.powf(raw.log10().floor());
    [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|m| m * base)
        .find(|&s| s >= raw)
        .unwrap_or(10.0 * base)
}

/// Tick values in `a..=b`: multiples of a [`nice_step`] of a quarter of the range (so two to
/// five ticks).
pub fn ticks(a: f64, b: f64) -> Vec<f64> {
    let step = nice_step((b - a) / 4.0);
    let first = (a / step).ceil() as i64;
    let last = (b / step).floor() as i64;
    (first..=last).map(|k| k as f64 * step).collect()
}

/// The image of a grid of weights in [0, 1] (`values[row * nx + col]`, row 0 at the plane's
/// bottom) on the heat ramp ([`palette::heat`]); image row 0 is the top.
pub fn heat_image(nx: usize, ny: usize, values: &[f32]) -> egui::ColorImage {
    let pixels = (0..ny)
        .rev()
        .flat_map(|row| (0..nx).map(move |col| (row, col)))
        .map(|(row, col)| palette::heat(values.get(row * nx + col).copied().unwrap_or(0.0)))
        .collect();
    egui::ColorImage::new([nx, ny], pixels)
}

/// A heatmap texture and the key of what it shows, rebuilt only when the key changes.
pub struct Heatmap<K> {
    shown: Option<(K, egui::TextureHandle)>,
}

impl<K> Default for Heatmap<K> {
    fn default() -> Self {
        Self { shown: None }
    }
}

impl<K: PartialEq> Heatmap<K> {
    /// Makes the texture show `key`, calling `grid()` → (nx, ny, values as for [`heat_image`])
    /// only when the key changed.
    pub fn update(
        &mut self,
        ctx: &egui::Context,
        key: K,
        grid: impl FnOnce() -> (usize, usize, Vec<f32>),
    ) {
        if self.shown.as_ref().is_some_and(|(k, _)| *k == key) {
            return;
        }
        let (nx, ny, values) = grid();
        let image = heat_image(nx, ny, &values);
        let options = egui::TextureOptions::LINEAR;
        match &mut self.shown {
            Some((k, texture)) => {
                texture.set(image, options);
                *k = key;
            }
            None => self.shown = Some((key, ctx.load_texture("plane heatmap", image, options))),
        }
    }

    /// The texture, once [`Heatmap::update`] ran.
    pub fn texture(&self) -> Option<&egui::TextureHandle> {
        self.shown.as_ref().map(|(_, t)| t)
    }
}

/// Ticks and title of one axis: the values at the plot's low and high edges (in the units the
/// axis stands for, linear in the plane coordinate) and how a tick value is written.
#[derive(Clone, Copy)]
pub struct AxisTicks<'a> {
    /// Title.
    pub label: &'a str,
    /// Value at the left (x) or bottom (y) edge.
    pub lo: f64,
    /// Value at the right (x) or top (y) edge.
    pub hi: f64,
    /// Tick text of a value.
    pub format: fn(f64) -> String,
}

/// What a press, drag or click on the canvas grabbed: a point (its index) or the background.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Grab {
    /// The point of that index.
    Point(usize),
    /// No point near the pointer.
    Background,
}

/// One thing the pointer did on the canvas this frame ([`PlaneUi::interact`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum PlaneEvent {
    /// A drag started on it.
    DragStarted(Grab),
    /// A drag that started on it is at this plane point (clamped into the view).
    Dragged(Grab, DVec2),
    /// A click on it, at this plane point (clamped into the view).
    Clicked(Grab, DVec2),
}

/// Length of an axis tick in points.
const TICK: f32 = 3.0;

/// The plane's text (tick labels, axis titles, the labels a demo puts on its points): the UI's
/// body style, so that it grows with the UI scale and the stage mode like every other text.
pub fn text_font(ui: &egui::Ui) -> egui::FontId {
    egui::TextStyle::Body.resolve(ui.style())
}

/// A plane canvas to show: the view, size and axes.
pub struct Plane<'a> {
    view: (DVec2, DVec2),
    width: Option<f32>,
    aspect: f32,
    margins: [f32; 4],
    x_axis: Option<AxisTicks<'a>>,
    y_axis: Option<AxisTicks<'a>>,
    frame: bool,
}

impl<'a> Plane<'a> {
    /// A canvas showing plane rectangle `lo..hi`, as wide as the panel, 0.86 as high, no axes.
    pub fn new(lo: DVec2, hi: DVec2) -> Self {
        Self {
            view: (lo, hi),
            width: None,
            aspect: 0.86,
            margins: [0.0; 4],
            x_axis: None,
            y_axis: None,
            frame: false,
        }
    }

    /// Width in points (default: the available width, at least 120).
    pub fn width(mut self, width: f32) -> Self {
        self.width = Some(width);
        self
    }

    /// Height as a share of the width.
    pub fn aspect(mut self, height_over_width: f32) -> Self {
        self.aspect = height_over_width;
        self
    }

    /// Space between the allocated rectangle and the plot (left, top, right, bottom), beyond
    /// what the axes' tick labels and titles take (sized from [`text_font`]).
    pub fn margins(mut self, left: f32, top: f32, right: f32, bottom: f32) -> Self {
        self.margins = [left, top, right, bottom];
        self
    }

    /// Ticks and title under the plot.
    pub fn x_axis(mut self, axis: AxisTicks<'a>) -> Self {
        self.x_axis = Some(axis);
        self.frame = true;
        self
    }

    /// Ticks left of the plot, title above it.
    pub fn y_axis(mut self, axis: AxisTicks<'a>) -> Self {
        self.y_axis = Some(axis);
        self.frame = true;
        self
    }

    /// Allocates the canvas (click and drag sense) and hands back its painter and mapping.
    /// Draw the content, then [`PlaneUi::finish`] adds the ticks and frame on top.
    pub fn show(self, ui: &mut egui::Ui) -> PlaneUi<'a> {
        let width = self
            .width
            .unwrap_or_else(|| ui.available_width().max(120.0));
        let font = text_font(ui);
        // The axis titles are labels above and below the canvas: they wrap where the panel is
        // narrow.
        let title = |ui: &mut egui::Ui, axis: &Option<AxisTicks<'_>>| {
            if let Some(axis) = axis {
                let text = egui::RichText::new(axis.label)
                    .font(font.clone())
                    .color(palette::PLANE_TEXT);
                crate::ui::wrap::wrapped(ui, text);
            }
        };
        title(ui, &self.y_axis);
        let (response, painter) =
            ui.allocate_painter(vec2(width, width * self.aspect), Sense::click_and_drag());
        title(ui, &self.x_axis);
        let [mut l, t, mut r, mut b] = self.margins;
        let row = ui.fonts_mut(|f| f.row_height(&font));
        let text_width = |text: String| {
            painter
                .layout_no_wrap(text, font.clone(), Color32::WHITE)
                .size()
                .x
        };
        if let Some(axis) = &self.x_axis {
            // Ticks under the plot; half the last tick label past its right end.
            b += TICK + row;
            let last = ticks(axis.lo, axis.hi).last().map(|&v| (axis.format)(v));
            r += last.map_or(0.0, |s| text_width(s) / 2.0);
        }
        if let Some(axis) = &self.y_axis {
            // Tick labels left of the plot.
            let widest = ticks(axis.lo, axis.hi)
                .into_iter()
                .map(|v| text_width((axis.format)(v)))
                .fold(0.0, f32::max);
            l += widest + TICK + 1.0;
        }
        let rect = Rect::from_min_max(
            response.rect.min + vec2(l, t),
            response.rect.max - vec2(r, b),
        );
        PlaneUi {
            map: PlaneMap {
                lo: self.view.0,
                hi: self.view.1,
                rect,
            },
            response,
            painter,
            font,
            row,
            x_axis: self.x_axis,
            y_axis: self.y_axis,
            frame: self.frame,
        }
    }
}

/// A shown canvas: its response, painter and mapping.
pub struct PlaneUi<'a> {
    /// Screen ↔ plane.
    pub map: PlaneMap,
    /// The canvas's response (click and drag).
    pub response: egui::Response,
    /// Painter clipped to the canvas.
    pub painter: egui::Painter,
    /// The plane's text ([`text_font`]) and its row height.
    pub font: egui::FontId,
    pub row: f32,
    x_axis: Option<AxisTicks<'a>>,
    y_axis: Option<AxisTicks<'a>>,
    frame: bool,
}

impl PlaneUi<'_> {
    /// Screen position of plane point `p`.
    pub fn to_screen(&self, p: DVec2) -> Pos2 {
        self.map.to_screen(p)
    }

    /// Draws `texture` over the whole view (a [`Heatmap`]'s, under everything else).
    pub fn heatmap(&self, texture: &egui::TextureHandle) {
        let uv = Rect::from_min_max(pos2(0.0, 0.0), pos2(1.0, 1.0));
        self.painter
            .image(texture.id(), self.map.rect, uv, Color32::WHITE);
    }

    /// A polyline through plane points.
    pub fn path(&self, points: &[DVec2], stroke: Stroke) {
        let screen: Vec<Pos2> = points.iter().map(|&p| self.to_screen(p)).collect();
        self.painter.line(screen, stroke);
    }

    /// A closed polyline through plane points (a plain line for two or fewer).
    pub fn closed_path(&self, points: &[DVec2], stroke: Stroke) {
        let screen: Vec<Pos2> = points.iter().map(|&p| self.to_screen(p)).collect();
        if screen.len() > 2 {
            self.painter.add(egui::Shape::closed_line(screen, stroke));
        } else {
            self.painter.line(screen, stroke);
        }
    }

    /// The pointer's doings this frame against `points` (plane units, picked within
    /// `pick_px`): a drag grabs the point nearest where it started, or the background, and
    /// keeps it in `grabbed` until it stops.
    pub fn interact(
        &self,
        ui: &egui::Ui,
        grabbed: &mut Option<Grab>,
        points: &[DVec2],
        pick_px: f32,
    ) -> Vec<PlaneEvent> {
        let grab_at = |s: Pos2| match self.map.nearest(points, s, pick_px) {
            Some(i) => Grab::Point(i),
            None => Grab::Background,
        };
        let mut events = Vec::new();
        let response = &self.response;
        if response.drag_started()
            && let Some(origin) = ui.input(|i| i.pointer.press_origin())
        {
            let grab = grab_at(origin);
            *grabbed = Some(grab);
            events.push(PlaneEvent::DragStarted(grab));
        }
        if let (Some(grab), Some(pos)) = (*grabbed, response.interact_pointer_pos())
            && response.dragged()
        {
            events.push(PlaneEvent::Dragged(grab, self.map.to_plane_clamped(pos)));
        }
        if response.drag_stopped() {
            *grabbed = None;
        }
        if response.clicked()
            && let Some(pos) = response.interact_pointer_pos()
        {
            events.push(PlaneEvent::Clicked(
                grab_at(pos),
                self.map.to_plane_clamped(pos),
            ));
        }
        events
    }

    /// Ticks, tick labels and the frame, on top of the content, in the margins
    /// [`Plane::show`] left for them.
    pub fn finish(self) {
        let plot = self.map.rect;
        let painter = &self.painter;
        let text = palette::PLANE_TEXT;
        let font = &self.font;
        let tick = Stroke::new(1.0, text);
        if let Some(axis) = self.x_axis {
            for v in ticks(axis.lo, axis.hi) {
                let u = (v - axis.lo) / (axis.hi - axis.lo);
                let x = plot.min.x + u as f32 * plot.width();
                painter.line_segment([pos2(x, plot.max.y), pos2(x, plot.max.y + TICK)], tick);
                painter.text(
                    pos2(x, plot.max.y + TICK),
                    egui::Align2::CENTER_TOP,
                    (axis.format)(v),
                    font.clone(),
                    text,
                );
            }
        }
        if let Some(axis) = self.y_axis {
            for v in ticks(axis.lo, axis.hi) {
                let u = (v - axis.lo) / (axis.hi - axis.lo);
                let y = plot.max.y - u as f32 * plot.height();
                painter.line_segment([pos2(plot.min.x - TICK, y), pos2(plot.min.x, y)], tick);
                painter.text(
                    pos2(plot.min.x - TICK - 1.0, y),
                    egui::Align2::RIGHT_CENTER,
                    (axis.format)(v),
                    font.clone(),
                    text,
                );
            }
        }
        if self.frame {
            painter.rect_stroke(
                plot,
                0.0,
                Stroke::new(1.0, palette::PLANE_FRAME),
                egui::StrokeKind::Inside,
            );
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn map() -> PlaneMap {
        PlaneMap {
            lo: DVec2::new(-1.0, 10.0),
            hi: DVec2::new(3.0, 20.0),
            rect: Rect::from_min_max(pos2(100.0, 50.0), pos2(300.0, 150.0)),
        }
    }

    #[test]
    fn corners_map_both_ways_with_y_up() {
        let m = map();
        assert_eq!(m.to_screen(DVec2::new(-1.0, 10.0)), pos2(100.0, 150.0));
        assert_eq!(m.to_screen(DVec2::new(3.0, 20.0)), pos2(300.0, 50.0));
        let p = DVec2::new(0.5, 12.5);
        assert!((m.to_plane(m.to_screen(p)) - p).length() < 1e-5);
        assert_eq!(m.to_plane(pos2(200.0, 100.0)), DVec2::new(1.0, 15.0));
    }

    #[test]
    fn clamped_stays_in_the_view() {
        let m = map();
        assert_eq!(m.to_plane_clamped(pos2(0.0, 0.0)), DVec2::new(-1.0, 20.0));
        assert!(m.to_plane(pos2(0.0, 0.0)).x < -1.0);
    }

    #[test]
    fn nearest_picks_the_closest_within_the_radius() {
        let m = map();
        // Screen: (100,150), (150,125), (300,50).
        let points = [
            DVec2::new(-1.0, 10.0),
            DVec2::new(0.0, 12.5),
            DVec2::new(3.0, 20.0),
        ];
        assert_eq!(m.nearest(&points, pos2(146.0, 125.0), 9.0), Some(1));
        assert_eq!(m.nearest(&points, pos2(104.0, 147.0), 9.0), Some(0));
        assert_eq!(m.nearest(&points, pos2(200.0, 100.0), 9.0), None);
        assert_eq!(m.nearest(&[], pos2(0.0, 0.0), 9.0), None);
    }

    #[test]
    fn steps_are_one_two_five() {
        assert_eq!(nice_step(0.3), 0.5);
        assert_eq!(nice_step(1.0), 1.0);
        assert_eq!(nice_step(1.1), 2.0);
        assert_eq!(nice_step(30.0), 50.0);
        assert!((nice_step(0.07) - 0.1).abs() < 1e-12);
        assert_eq!(nice_step(0.0), 1.0);
        assert_eq!(nice_step(f64::NAN), 1.0);
    }

    #[test]
    fn ticks_lie_inside_on_the_step() {
        assert_eq!(ticks(0.0, 2.0), vec![0.0, 0.5, 1.0, 1.5, 2.0]);
        assert_eq!(ticks(-70.0, 70.0), vec![-50.0, 0.0, 50.0]);
        let t = ticks(0.62, 2.18);
        assert_eq!(t, vec![1.0, 1.5, 2.0]);
        assert!(t.iter().all(|&v| (0.62..=2.18).contains(&v)));
    }

    #[test]
    fn padded_bounds_contain_the_points() {
        let (lo, hi) = padded_bounds(&[DVec2::new(0.0, 0.0), DVec2::new(10.0, 0.0)]);
        assert_eq!(lo, DVec2::new(-1.2, -0.1));
        assert_eq!(hi, DVec2::new(11.2, 0.1));
    }

    #[test]
    fn heat_image_puts_row_zero_at_the_bottom() {
        let image = heat_image(2, 2, &[0.0, 0.0, 1.0, 1.0]);
        assert_eq!(image.size, [2, 2]);
        assert_eq!(image.pixels[0], palette::heat(1.0));
        assert_eq!(image.pixels[3], palette::heat(0.0));
        assert_ne!(palette::heat(0.0), palette::heat(1.0));
    }
}
