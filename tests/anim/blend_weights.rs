//! Weight schemes: properties over grids of points, continuity, symmetry, clamping, errors.

use glam::DVec2;
use kaiten::anim::blend_weights::{Layout, LayoutError, WeightScheme};

/// The built-in walk family's shape (3 speeds × 3 turn rates) plus two off-grid points, as the
/// built-in space places them: a layout with interior points, hull points and a long edge.
fn mixed_layout() -> Layout {
    let mut pts = walk_grid();
    pts.push(DVec2::new(0.1, 1.0));
    pts.push(DVec2::new(0.1, 0.0));
    Layout::new(pts).expect("distinct points")
}

/// 3 × 3 points, mirror-symmetric about y = 0.
fn walk_grid() -> Vec<DVec2> {
    let mut pts = Vec::new();
    for x in [1.0 / 3.0, 2.0 / 3.0, 1.0] {
        for y in [-2.0 / 3.0, 0.0, 2.0 / 3.0] {
            pts.push(DVec2::new(x, y));
        }
    }
    pts
}

fn collinear_layout() -> Layout {
    Layout::new(vec![
        DVec2::new(0.0, 0.0),
        DVec2::new(1.0, 0.5),
        DVec2::new(0.4, 0.2),
        DVec2::new(-0.6, -0.3),
    ])
    .expect("distinct points")
}

/// Points of a grid over [-1.5, 1.5]² (inside and well outside the layouts' hulls).
fn grid(n: usize) -> Vec<DVec2> {
    let step = 3.0 / (n - 1) as f64;
    (0..n)
        .flat_map(|i| {
            (0..n).map(move |j| DVec2::new(-1.5 + i as f64 * step, -1.5 + j as f64 * step))
        })
        .collect()
}

#[test]
fn weights_are_non_negative_sum_to_one_and_are_one_hot_at_the_points() {
    for layout in [mixed_layout(), collinear_layout()] {
        for scheme in WeightScheme::ALL {
            for p in grid(41) {
                let w = layout.weights(scheme, p);
                assert_eq!(w.len(), layout.points().len());
                assert!(w.iter().all(|&x| x >= 0.0), "{scheme:?} at {p}: {w:?}");
                let sum: f64 = w.iter().sum();
                assert!((sum - 1.0).abs() < 1e-12, "{scheme:?} at {p}: sum {sum}");
            }
            for (i, &p) in layout.points().iter().enumerate() {
                let w = layout.weights(scheme, p);
                for (k, &x) in w.iter().enumerate() {
                    assert_eq!(x, if k == i { 1.0 } else { 0.0 }, "{scheme:?} point {i}");
                }
            }
        }
    }
}

#[test]
fn barycentric_uses_at_most_three_points_and_reproduces_linear_functions_inside() {
    let layout = mixed_layout();
    let f = |p: DVec2| 0.3 + 2.0 * p.x - 1.5 * p.y;
    for p in grid(41) {
        let w = layout.weights(WeightScheme::Barycentric, p);
        assert!(w.iter().filter(|&&x| x > 0.0).count() <= 3);
        // Linear precision: Σ wᵢ f(pᵢ) = f(q) where q is p clamped to the hull.
        let q = layout.clamp_to_hull(p);
        let interpolated: f64 = w
            .iter()
            .zip(layout.points())
            .map(|(w, &pt)| w * f(pt))
            .sum();
        assert!((interpolated - f(q)).abs() < 1e-9, "at {p}");
    }
}

#[test]
fn weights_change_continuously_as_the_point_moves() {
    // Steps of h = 0.002 plane units in x and y over the whole grid: the largest change of any
    // weight must stay below the bound. Measured on the mixed layout: barycentric 0.0162,
    // gradient band 0.0096, radial basis 0.0095 (slopes up to 8 per plane unit, the steepest in
    // the thinnest triangle); collinear layout about 0.004. The bound allows slope 15.
    let h = 0.002;
    let bound = 15.0 * h;
    for layout in [mixed_layout(), collinear_layout()] {
        for scheme in WeightScheme::ALL {
            let mut worst: f64 = 0.0;
            for p in grid(61) {
                let w0 = layout.weights(scheme, p);
                for d in [DVec2::new(h, 0.0), DVec2::new(0.0, h)] {
                    let w1 = layout.weights(scheme, p + d);
                    let jump = w0
                        .iter()
                        .zip(&w1)
                        .map(|(a, b)| (a - b).abs())
                        .fold(0.0, f64::max);
                    worst = worst.max(jump);
                }
            }
            println!("{scheme:?}: largest weight change per {h} step {worst:.4}");
            assert!(worst < bound, "{scheme:?}: {worst}");
        }
    }
}

/// Index of each point's mirror image under y → −y.
fn mirror_map(points: &[DVec2]) -> Vec<usize> {
    points
        .iter()
        .map(|p| {
            let m = DVec2::new(p.x, -p.y);
            points
                .iter()
                .position(|q| q.distance(m) < 1e-12)
                .expect("layout is mirror-symmetric")
        })
        .collect()
}

fn assert_mirror_symmetric(layout: &Layout, scheme: WeightScheme) {
    let map = mirror_map(layout.points());
    for p in grid(31) {
        let w = layout.weights(scheme, p);
        let wm = layout.weights(scheme, DVec2::new(p.x, -p.y));
        for (i, &j) in map.iter().enumerate() {
            assert!(
                (w[i] - wm[j]).abs() < 1e-9,
                "{scheme:?} at {p}: {} vs {}",
                w[i],
                wm[j]
            );
        }
    }
}

#[test]
fn symmetric_layouts_give_symmetric_weights() {
    // The walk grid (mirror-symmetric about turn = 0) for the two schemes without ties.
    let mut pts = walk_grid();
    pts.push(DVec2::new(0.1, 0.0));
    let grid_layout = Layout::new(pts).expect("distinct points");
    assert_mirror_symmetric(&grid_layout, WeightScheme::GradientBand);
    assert_mirror_symmetric(&grid_layout, WeightScheme::RadialBasis);
    // A kite with a unique Delaunay triangulation (no four co-circular points), for all three.
    let kite = Layout::new(vec![
        DVec2::new(0.0, 0.0),
        DVec2::new(1.0, 0.6),
        DVec2::new(1.0, -0.6),
        DVec2::new(2.2, 0.0),
        DVec2::new(1.1, 0.0),
    ])
    .expect("distinct points");
    for scheme in WeightScheme::ALL {
        assert_mirror_symmetric(&kite, scheme);
    }
}

#[test]
fn outside_the_hull_barycentric_and_rbf_take_the_closest_hull_point() {
    let layout = mixed_layout();
    for p in [
        DVec2::new(3.0, 0.1),
        DVec2::new(0.5, -4.0),
        DVec2::new(-2.0, 2.0),
    ] {
        let q = layout.clamp_to_hull(p);
        assert_ne!(p, q);
        for scheme in [WeightScheme::Barycentric, WeightScheme::RadialBasis] {
            let (a, b) = (layout.weights(scheme, p), layout.weights(scheme, q));
            assert!(
                a.iter().zip(&b).all(|(x, y)| (x - y).abs() < 1e-9),
                "{scheme:?}"
            );
        }
    }
    // Far beyond the fastest straight walk (point 7 at (1, 0)): barycentric gives it all.
    let w = layout.weights(WeightScheme::Barycentric, DVec2::new(5.0, 0.0));
    assert!((w[7] - 1.0).abs() < 1e-12, "{w:?}");
}

#[test]
fn heatmap_grid_holds_the_weight_at_cell_centres() {
    let layout = mixed_layout();
    let (min, max) = (DVec2::new(-0.2, -1.2), DVec2::new(1.2, 1.2));
    for scheme in WeightScheme::ALL {
        let g = layout.weight_grid(scheme, 4, min, max, 8, 6);
        assert_eq!(g.values.len(), 48);
        let cell = (max - min) / DVec2::new(8.0, 6.0);
        let centre = min + cell * DVec2::new(3.5, 2.5);
        let want = layout.weights(scheme, centre)[4] as f32;
        assert_eq!(g.values[2 * 8 + 3], want);
        assert!(g.values.iter().all(|v| (0.0..=1.0).contains(v)));
    }
}

#[test]
fn bad_layouts_are_refused() {
    assert_eq!(Layout::new(vec![]).err(), Some(LayoutError::Empty));
    assert_eq!(
        Layout::new(vec![DVec2::ZERO, DVec2::new(f64::NAN, 0.0)]).err(),
        Some(LayoutError::NotFinite { index: 1 })
    );
    assert_eq!(
        Layout::new(vec![DVec2::ZERO, DVec2::X, DVec2::new(1e-9, 0.0)]).err(),
        Some(LayoutError::TooClose { a: 0, b: 2 })
    );
    // One point: always fully weighted.
    let one = Layout::new(vec![DVec2::new(0.3, 0.3)]).expect("valid");
    for scheme in WeightScheme::ALL {
        assert_eq!(one.weights(scheme, DVec2::new(-4.0, 2.0)), vec![1.0]);
    }
}

mod random_layouts {
    use super::*;
    use proptest::prelude::*;

    fn layout_points() -> impl Strategy<Value = Vec<DVec2>> {
        prop::collection::vec((-1.0f64..1.0, -1.0f64..1.0), 1..12).prop_map(|v| {
            let mut pts: Vec<DVec2> = Vec::new();
            for (x, y) in v {
                let p = DVec2::new(x, y);
                if pts.iter().all(|q| q.distance(p) > 1e-3) {
                    pts.push(p);
                }
            }
            pts
        })
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(64))]
        #[test]
        fn weight_properties_hold_on_random_layouts(pts in layout_points()) {
            let layout = Layout::new(pts.clone()).expect("separated points");
            for scheme in WeightScheme::ALL {
                for p in grid(9).into_iter().chain(pts.iter().copied()) {
                    let w = layout.weights(scheme, p);
                    prop_assert!(w.iter().all(|&x| x >= 0.0));
                    let sum: f64 = w.iter().sum();
                    prop_assert!((sum - 1.0).abs() < 1e-12, "{:?} at {}: {}", scheme, p, sum);
                }
                for (i, &p) in pts.iter().enumerate() {
                    let w = layout.weights(scheme, p);
                    prop_assert_eq!(w[i], 1.0, "{:?} point {}", scheme, i);
                }
            }
        }

        #[test]
        fn nearly_collinear_layouts_still_give_weights(t in prop::collection::vec(-1.0f64..1.0, 3..8), tilt in -1e-9f64..1e-9) {
            // Points on a line, one nudged off it by at most 1e-9: spade and the hull may
            // disagree on whether there are triangles; weights must stay valid either way.
            let mut pts: Vec<DVec2> = Vec::new();
            for (k, s) in t.into_iter().enumerate() {
                let p = DVec2::new(s, 0.5 * s + if k == 1 { tilt } else { 0.0 });
                if pts.iter().all(|q| q.distance(p) > 1e-3) {
                    pts.push(p);
                }
            }
            let layout = Layout::new(pts.clone()).expect("separated points");
            for scheme in WeightScheme::ALL {
                for p in grid(9) {
                    let w = layout.weights(scheme, p);
                    let sum: f64 = w.iter().sum();
                    prop_assert!((sum - 1.0).abs() < 1e-12, "{:?} at {}: {}", scheme, p, sum);
                }
            }
        }
    }
}
