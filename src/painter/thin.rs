//! Thins egui's lines before they are tessellated: drops the points of a line (an open
//! [`egui::Shape::Path`]) or a plot band (a [`egui::Shape::Band`]: egui_plot draws a curve as one
//! sample per pixel column) that would move it by less than a tenth of a pixel.
//!
//! Why: on a software rasteriser every triangle costs its set-up and binning whatever its size,
//! and a feathered band is about six triangles a column. The smoothing demo's three plots were
//! 11,500 of the egui pass's 18,500 triangles at 1280x720, and thinning them took its egui
//! pass from 12.5 to 9.7 ms on lavapipe (docs/frame-time.md). What is drawn moves by at most
//! the tolerance: an edge pixel's coverage changes by a tenth at most, and no pixel of the
//! goldens (tests/viewer/snapshots.rs) moves by more than their tolerance.
//! It runs every frame, as egui makes its shapes anew: about 0.07 ms of CPU a frame on the
//! smoothing demo (CPU frame time median 1.39 → 1.47 ms), for some 3 ms less GPU wait.
//!
//! Ramer–Douglas–Peucker, written here: the crate that has it (geo) is a GIS library, and
//! bands need their own error (vertical, both edges). It runs over windows of at most
//! `WINDOW` points, so a long line costs linear time even where the split is worst.

use egui::epaint::{BandPoint, ClippedShape, ColorMode};
use egui::{Pos2, Shape};

/// How far (in physical pixels) a dropped point may be from the thinned line. A quarter of a
/// pixel did as well for speed but changed a sloping edge's pixels by up to a quarter.
const TOLERANCE_PX: f32 = 0.1;

/// Points per window of the simplification; a window's ends are always kept.
const WINDOW: usize = 256;

/// Thins every line and band in `shapes` (in points, drawn at `pixels_per_point`).
pub(super) fn thin(shapes: &mut [ClippedShape], pixels_per_point: f32) {
    let tolerance = TOLERANCE_PX / pixels_per_point;
    for clipped in shapes {
        thin_shape(&mut clipped.shape, tolerance);
    }
}

fn thin_shape(shape: &mut Shape, tolerance: f32) {
    match shape {
        Shape::Vec(shapes) => {
            for s in shapes {
                thin_shape(s, tolerance);
            }
        }
        // A closed path is an outline (maybe filled), and a gradient's colours follow the
        // points: both are left as they are.
        Shape::Path(path) if !path.closed && matches!(path.stroke.color, ColorMode::Solid(_)) => {
            path.points = thinned_line(&path.points, tolerance);
        }
        Shape::Band(band) => band.points = thinned_band(&band.points, tolerance),
        _ => {}
    }
}

/// `points` (a polyline) without the points closer than `tolerance` to the line that replaces
/// them.
fn thinned_line(points: &[Pos2], tolerance: f32) -> Vec<Pos2> {
    let keep = kept(
        points.len(),
        |i| points[i].is_finite(),
        |a, b, i| distance_to_segment(points[i], points[a], points[b]),
        tolerance,
    );
    pick(points, &keep)
}

/// `points` (a band, in increasing x) without the samples whose edges are within `tolerance`
/// (vertically) of the edges that replace them.
fn thinned_band(points: &[BandPoint], tolerance: f32) -> Vec<BandPoint> {
    let keep = kept(
        points.len(),
        |i| points[i].is_finite() && points[i].y.min <= points[i].y.max,
        |a, b, i| {
            let (pa, pb, p) = (points[a], points[b], points[i]);
            let dx = pb.x - pa.x;
            let t = if dx > 0.0 { (p.x - pa.x) / dx } else { 0.0 };
            let min = pa.y.min + t * (pb.y.min - pa.y.min);
            let max = pa.y.max + t * (pb.y.max - pa.y.max);
            (p.y.min - min).abs().max((p.y.max - max).abs())
        },
        tolerance,
    );
    pick(points, &keep)
}

fn pick<T: Copy>(points: &[T], keep: &[bool]) -> Vec<T> {
    points
        .iter()
        .zip(keep)
        .filter_map(|(p, k)| k.then_some(*p))
        .collect()
}

/// Which of `n` points to keep: every point that is not `valid` (egui breaks a band there) and
/// the ends of each run of valid ones, and in between what Ramer–Douglas–Peucker keeps so that
/// `error(a, b, i)` (how far point `i` is from the line from point `a` to point `b`) is at most
/// `tolerance` for every point dropped.
fn kept(
    n: usize,
    valid: impl Fn(usize) -> bool,
    error: impl Fn(usize, usize, usize) -> f32,
    tolerance: f32,
) -> Vec<bool> {
    let mut keep = vec![false; n];
    let mut stack = Vec::new();
    let mut start = 0;
    while start < n {
        keep[start] = true;
        if !valid(start) {
            start += 1;
            continue;
        }
        let mut end = start;
        while end + 1 < n && valid(end + 1) {
            end += 1;
        }
        let mut a = start;
        while a < end {
            let b = (a + WINDOW).min(end);
            keep[b] = true;
            stack.push((a, b));
            while let Some((a, b)) = stack.pop() {
                let far = (a + 1..b)
                    .map(|i| (error(a, b, i), i))
                    .max_by(|x, y| x.0.total_cmp(&y.0));
                if let Some((e, i)) = far
                    && e > tolerance
                {
                    keep[i] = true;
                    stack.push((a, i));
                    stack.push((i, b));
                }
            }
            a = b;
        }
        start = end + 1;
    }
    keep
}

/// Distance from `p` to the segment from `a` to `b` (not the infinite line: a path that turns
/// back along itself keeps its turning point).
fn distance_to_segment(p: Pos2, a: Pos2, b: Pos2) -> f32 {
    let ab = b - a;
    let len_sq = ab.length_sq();
    let t = if len_sq > 0.0 {
        ((p - a).dot(ab) / len_sq).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (p - (a + t * ab)).length()
}

#[cfg(test)]
mod tests {
    use super::*;
    use egui::{Color32, Stroke, pos2};
    use proptest::prelude::*;

    const TOL: f32 = 0.1;

    fn band(points: &[(f32, f32, f32)]) -> Vec<BandPoint> {
        points
            .iter()
            .map(|&(x, lo, hi)| BandPoint::new(x, lo..=hi))
            .collect()
    }

    #[test]
    fn a_straight_line_keeps_its_ends_and_its_windows_ends() {
        let line: Vec<Pos2> = (0..200).map(|i| pos2(i as f32 * 0.5, 3.0)).collect();
        assert_eq!(thinned_line(&line, TOL), [line[0], line[199]]);
        let line: Vec<Pos2> = (0..1000).map(|i| pos2(i as f32 * 0.5, 3.0)).collect();
        let ends = [0, WINDOW, 2 * WINDOW, 3 * WINDOW, 999].map(|i| line[i]);
        assert_eq!(thinned_line(&line, TOL), ends);
    }

    #[test]
    fn a_bend_beyond_the_tolerance_stays_and_one_within_goes() {
        let line = [pos2(0.0, 0.0), pos2(5.0, 0.09), pos2(10.0, 0.0)];
        assert_eq!(thinned_line(&line, TOL), [line[0], line[2]]);
        let line = [pos2(0.0, 0.0), pos2(5.0, 0.11), pos2(10.0, 0.0)];
        assert_eq!(thinned_line(&line, TOL), line);
    }

    #[test]
    fn a_line_that_turns_back_keeps_its_turning_point() {
        // On the line through the ends, but 5 points beyond the segment between them.
        let line = [pos2(0.0, 0.0), pos2(10.0, 0.0), pos2(5.0, 0.0)];
        assert_eq!(thinned_line(&line, TOL), line);
    }

    #[test]
    fn a_band_keeps_a_bump_in_either_edge() {
        let flat = band(&[(0.0, 0.0, 1.0), (1.0, 0.0, 1.0), (2.0, 0.0, 1.0)]);
        assert_eq!(thinned_band(&flat, TOL), [flat[0], flat[2]]);
        let upper = band(&[(0.0, 0.0, 1.0), (1.0, 0.0, 1.2), (2.0, 0.0, 1.0)]);
        assert_eq!(thinned_band(&upper, TOL), upper);
        let lower = band(&[(0.0, 0.0, 1.0), (1.0, -0.2, 1.0), (2.0, 0.0, 1.0)]);
        assert_eq!(thinned_band(&lower, TOL), lower);
    }

    #[test]
    fn a_band_is_not_joined_across_a_break() {
        // egui breaks a band at an invalid sample (min above max): it stays, and so do the
        // ends of the runs on either side.
        let points = band(&[
            (0.0, 0.0, 1.0),
            (1.0, 0.0, 1.0),
            (2.0, 0.0, 1.0),
            (3.0, 1.0, 0.0),
            (4.0, 0.0, 1.0),
            (5.0, 0.0, 1.0),
            (6.0, 0.0, 1.0),
        ]);
        let thinned = thinned_band(&points, TOL);
        let xs: Vec<f32> = thinned.iter().map(|p| p.x).collect();
        assert_eq!(xs, [0.0, 2.0, 3.0, 4.0, 6.0]);
    }

    #[test]
    fn closed_paths_and_other_shapes_are_left_alone() {
        let points = vec![pos2(0.0, 0.0), pos2(5.0, 0.0), pos2(10.0, 0.0)];
        let mut closed = Shape::closed_line(points.clone(), Stroke::new(1.0, Color32::RED));
        thin_shape(&mut closed, TOL);
        let Shape::Path(path) = closed else {
            unreachable!()
        };
        assert_eq!(path.points, points);
        // An open one inside a `Shape::Vec` is thinned.
        let mut nested = Shape::Vec(vec![Shape::line(points, Stroke::new(1.0, Color32::RED))]);
        thin_shape(&mut nested, TOL);
        let Shape::Vec(v) = nested else {
            unreachable!()
        };
        let Shape::Path(path) = &v[0] else {
            unreachable!()
        };
        assert_eq!(path.points.len(), 2);
    }

    #[test]
    fn the_tolerance_is_a_tenth_of_a_physical_pixel() {
        // 0.04 points off is 0.08 px at 2 pixels per point (dropped), 0.12 px at 3 (kept).
        let line = vec![pos2(0.0, 0.0), pos2(5.0, 0.04), pos2(10.0, 0.0)];
        let shape = |ppp| {
            let mut shapes = [ClippedShape {
                clip_rect: egui::Rect::EVERYTHING,
                shape: Shape::line(line.clone(), Stroke::new(1.0, Color32::RED)),
                transform_after_tessellation: Default::default(),
            }];
            thin(&mut shapes, ppp);
            match &shapes[0].shape {
                Shape::Path(p) => p.points.len(),
                _ => unreachable!(),
            }
        };
        assert_eq!(shape(2.0), 2);
        assert_eq!(shape(3.0), 3);
    }

    /// Distance from `p` to the polyline `line`.
    fn distance_to_line(p: Pos2, line: &[Pos2]) -> f32 {
        if line.len() == 1 {
            return (p - line[0]).length();
        }
        line.windows(2)
            .map(|w| distance_to_segment(p, w[0], w[1]))
            .fold(f32::INFINITY, f32::min)
    }

    proptest! {
        /// Every point of a random walk (longer than a window) is within the tolerance of the
        /// thinned line, which keeps both ends.
        #[test]
        fn every_dropped_point_is_within_the_tolerance_of_the_line(
            steps in prop::collection::vec((-1.0f32..1.0, -1.0f32..1.0), 1..700)
        ) {
            let mut p = pos2(0.0, 0.0);
            let mut line = vec![p];
            for (dx, dy) in steps {
                p += egui::vec2(dx, dy);
                line.push(p);
            }
            let thinned = thinned_line(&line, TOL);
            prop_assert_eq!(thinned[0], line[0]);
            prop_assert_eq!(thinned.last(), line.last());
            for q in &line {
                prop_assert!(distance_to_line(*q, &thinned) <= TOL * 1.0001);
            }
        }

        /// Both edges of a random band (one sample per column, as egui_plot makes them) stay
        /// within the tolerance of the thinned band's edges, read at every sample's x.
        #[test]
        fn every_dropped_sample_is_within_the_tolerance_of_the_band(
            samples in prop::collection::vec((-2.0f32..2.0, 0.0f32..3.0), 2..700)
        ) {
            let mut y = 0.0;
            let points: Vec<BandPoint> = samples
                .iter()
                .enumerate()
                .map(|(i, &(dy, width))| {
                    y += dy;
                    BandPoint::new(i as f32, y..=y + width)
                })
                .collect();
            let thinned = thinned_band(&points, TOL);
            prop_assert_eq!(thinned[0], points[0]);
            prop_assert_eq!(thinned.last(), points.last());
            for p in &points {
                let k = thinned.partition_point(|q| q.x <= p.x).clamp(1, thinned.len() - 1);
                let (a, b) = (thinned[k - 1], thinned[k]);
                let t = (p.x - a.x) / (b.x - a.x);
                let min = a.y.min + t * (b.y.min - a.y.min);
                let max = a.y.max + t * (b.y.max - a.y.max);
                prop_assert!((p.y.min - min).abs() <= TOL * 1.0001);
                prop_assert!((p.y.max - max).abs() <= TOL * 1.0001);
            }
        }
    }
}
