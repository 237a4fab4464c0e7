//! Blend weights on a 2D plane: where the blend point sits among the sequences' points, as
//! non-negative weights summing to 1, exactly one-hot at a sequence's own point.
//!
//! Three schemes ([`WeightScheme`]):
//! - **Barycentric** in the Delaunay triangulation of the points (what Unreal's blend spaces
//!   do). The triangulation is `spade`'s (the ecosystem's maintained Delaunay crate); at most
//!   three weights are non-zero. On a regular grid four points are co-circular and the
//!   diagonal `spade` picks decides the weights, so a mirror-symmetric grid can give
//!   asymmetric weights; the other two schemes have no such tie.
//! - **Gradient band** (Johansen 2009, *Automated Semi-Procedural Animation for Character
//!   Locomotion*; Unity's "2D Freeform Cartesian"): hᵢ(p) = minⱼ≠ᵢ max(0, 1 − (p−pᵢ)·(pⱼ−pᵢ) /
//!   |pⱼ−pᵢ|²), normalised. hᵢ ≥ ½ for the point nearest to p, so the sum never vanishes.
//! - **Radial basis**: Gaussian kernels of width the mean nearest-neighbour distance, plus a
//!   constant term, fitted so that each sequence's weight is 1 at its own point and 0 at the
//!   others (Rose et al.'s "Verbs and Adverbs" style). The constant term makes the raw weights
//!   sum to 1 everywhere; negative lobes are clamped to 0 and the rest renormalised.
//!
//! Outside the convex hull of the points, barycentric and radial-basis weights are taken at the
//! closest point of the hull (a continuous projection, so weights stay continuous as the blend
//! point leaves the hull); gradient band is defined on the whole plane and is used as is.
//! Collinear layouts (and a layout of two points) have no triangles: barycentric weights are
//! then linear interpolation between neighbours along the line.
//!
//! Plane coordinates are plain numbers; [`crate::anim::blend_space`] places sequences so that
//! each axis spans about [−1, 1], since all three schemes measure distances and so depend on
//! the relative scale of the axes.

use glam::DVec2;
use nalgebra::DMatrix;
use spade::{DelaunayTriangulation, FloatTriangulation, HasPosition, Point2, Triangulation};

/// Points closer than this (plane units) are refused: a weight cannot be one-hot at two
/// coincident points, and the schemes divide by point separations.
pub const MIN_SEPARATION: f64 = 1e-6;

/// Weights below this are set to exactly 0 before renormalising, so that round-off in the
/// radial-basis solve (≈1e-15) does not break exact one-hotness at a sequence's point. Moves
/// any weight by at most about this much, far below anything visible.
pub const WEIGHT_SNAP: f64 = 1e-12;

/// How weights are computed from the blend point.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum WeightScheme {
    /// Barycentric coordinates in the Delaunay triangle holding the point.
    Barycentric,
    /// Johansen's gradient-band interpolation (Unity's 2D freeform Cartesian).
    GradientBand,
    /// Gaussian radial-basis interpolation with a constant term.
    RadialBasis,
}

impl WeightScheme {
    /// Every scheme, in the order a UI lists them.
    pub const ALL: [WeightScheme; 3] = [
        WeightScheme::Barycentric,
        WeightScheme::GradientBand,
        WeightScheme::RadialBasis,
    ];

    /// A short label for menus, in both languages.
    pub fn label(self) -> crate::text::Tr {
        match self {
            WeightScheme::Barycentric => TEXT.barycentric,
            WeightScheme::GradientBand => TEXT.gradient_band,
            WeightScheme::RadialBasis => TEXT.radial_basis,
        }
    }
}

crate::text::table! {
    /// The weight schemes' names and why points make no layout, in both languages.
    pub TEXT: Strings {
        barycentric: "barycentric (Delaunay)", "重心座標 (Delaunay)";
        gradient_band: "gradient band", "グラディエントバンド";
        radial_basis: "radial basis", "放射基底関数";
        empty: "a blend layout needs at least one point", "ブレンドの配置には 1 点以上が必要です";
        not_finite: "point {index} has a non-finite coordinate", "点 {index} の座標が有限ではありません";
        too_close: "points {a} and {b} are closer than {min}", "点 {a} と {b} が {min} より近すぎます";
        setup: "layout setup failed: {reason}", "配置の準備に失敗しました: {reason}";
        delaunay: "Delaunay triangulation: {error}", "ドロネー三角形分割: {error}";
        singular: "radial-basis system is singular", "放射基底関数の連立方程式が特異です";
    }
}

/// Why a set of points cannot be a layout.
#[derive(Debug, PartialEq)]
pub enum LayoutError {
    /// No points at all.
    Empty,
    /// A coordinate is NaN or infinite.
    NotFinite {
        /// Index of the point.
        index: usize,
    },
    /// Two points (nearly) coincide.
    TooClose {
        /// First point.
        a: usize,
        /// Second point.
        b: usize,
    },
    /// The triangulation or the radial-basis solve failed (not expected for valid points).
    Setup(crate::text::Message),
}

impl LayoutError {
    /// What went wrong, in either language.
    pub fn message(&self) -> crate::text::Message {
        match self {
            LayoutError::Empty => TEXT.empty.msg(),
            LayoutError::NotFinite { index } => TEXT.not_finite.msg().with("index", index),
            LayoutError::TooClose { a, b } => TEXT
                .too_close
                .msg()
                .with("a", a)
                .with("b", b)
                .with("min", MIN_SEPARATION),
            LayoutError::Setup(reason) => TEXT.setup.msg().with_msg("reason", reason.clone()),
        }
    }
}

crate::text::error!(LayoutError);

/// A vertex in the triangulation that remembers which point it is.
#[derive(Clone, Copy, Debug)]
struct Site {
    position: Point2<f64>,
    index: usize,
}

impl HasPosition for Site {
    type Scalar = f64;
    fn position(&self) -> Point2<f64> {
        self.position
    }
}

/// How barycentric weights are found for this layout's shape.
enum Barycentric {
    /// One point: its weight is always 1.
    Single,
    /// All points on a line: `order` sorts them by their coordinate `along` the unit
    /// `direction` from `origin`.
    Line {
        origin: DVec2,
        direction: DVec2,
        order: Vec<usize>,
        along: Vec<f64>,
    },
    /// A proper triangulation.
    Triangles(Box<DelaunayTriangulation<Site>>),
}

/// Points on the plane with everything the three schemes need precomputed; rebuild it (cheap:
/// microseconds for tens of points) when a point moves.
pub struct Layout {
    points: Vec<DVec2>,
    /// Convex hull, counter-clockwise, as point indices (1 or 2 entries when degenerate).
    hull: Vec<usize>,
    barycentric: Barycentric,
    /// Radial-basis coefficients: row j < n is kernel j, row n the constant; column k is
    /// sequence k's weight function.
    rbf: DMatrix<f64>,
    rbf_width: f64,
}

/// 2D cross product (b − a) × (c − a): positive when a, b, c turn counter-clockwise.
fn cross(a: DVec2, b: DVec2, c: DVec2) -> f64 {
    (b - a).perp_dot(c - a)
}

/// Convex hull by Andrew's monotone chain, counter-clockwise. With `keep_collinear`, points
/// lying on a hull edge stay in it (the triangulation's boundary edges end at them, so clamped
/// weights must too); without, only the corners are kept (two entries for collinear layouts).
fn convex_hull(points: &[DVec2], keep_collinear: bool) -> Vec<usize> {
    let mut order: Vec<usize> = (0..points.len()).collect();
    order.sort_by(|&a, &b| {
        let (p, q) = (points[a], points[b]);
        p.x.total_cmp(&q.x).then(p.y.total_cmp(&q.y))
    });
    if order.len() < 3 {
        return order;
    }
    let mut hull: Vec<usize> = Vec::with_capacity(2 * order.len());
    for pass in [false, true] {
        let start = hull.len();
        let seq: Vec<usize> = if pass {
            order.iter().rev().copied().collect()
        } else {
            order.clone()
        };
        for i in seq {
            while hull.len() >= start + 2
                && (cross(
                    points[hull[hull.len() - 2]],
                    points[hull[hull.len() - 1]],
                    points[i],
                ) < 0.0
                    || (!keep_collinear
                        && cross(
                            points[hull[hull.len() - 2]],
                            points[hull[hull.len() - 1]],
                            points[i],
                        ) == 0.0))
            {
                hull.pop();
            }
            hull.push(i);
        }
        hull.pop();
    }
    hull
}

/// Closest point of segment ab to p, as the parameter t ∈ [0, 1] along it.
fn segment_parameter(a: DVec2, b: DVec2, p: DVec2) -> f64 {
    let ab = b - a;
    let len2 = ab.length_squared();
    if len2 == 0.0 {
        0.0
    } else {
        ((p - a).dot(ab) / len2).clamp(0.0, 1.0)
    }
}

impl Layout {
    /// A layout of these points. Errors: no points, a non-finite coordinate, two points closer
    /// than [`MIN_SEPARATION`].
    pub fn new(points: Vec<DVec2>) -> Result<Layout, LayoutError> {
        if points.is_empty() {
            return Err(LayoutError::Empty);
        }
        if let Some(index) = points.iter().position(|p| !p.is_finite()) {
            return Err(LayoutError::NotFinite { index });
        }
        for a in 0..points.len() {
            for b in a + 1..points.len() {
                if points[a].distance(points[b]) < MIN_SEPARATION {
                    return Err(LayoutError::TooClose { a, b });
                }
            }
        }
        let corners = convex_hull(&points, false);
        // Collinear layouts keep the two end points as their hull (a segment).
        let hull = if corners.len() < 3 {
            corners
        } else {
            convex_hull(&points, true)
        };
        let barycentric = Self::barycentric_setup(&points, &hull)?;
        let (rbf, rbf_width) = Self::rbf_setup(&points)?;
        Ok(Layout {
            points,
            hull,
            barycentric,
            rbf,
            rbf_width,
        })
    }

    fn barycentric_setup(points: &[DVec2], hull: &[usize]) -> Result<Barycentric, LayoutError> {
        if points.len() == 1 {
            return Ok(Barycentric::Single);
        }
        if hull.len() < 3 {
            // Collinear: the hull is the segment between the two extreme points.
            let origin = points[hull[0]];
            let direction = (points[hull[1]] - origin).normalize();
            let mut order: Vec<usize> = (0..points.len()).collect();
            let key = |i: usize| (points[i] - origin).dot(direction);
            order.sort_by(|&a, &b| key(a).total_cmp(&key(b)));
            let along = order.iter().map(|&i| key(i)).collect();
            return Ok(Barycentric::Line {
                origin,
                direction,
                order,
                along,
            });
        }
        let sites = points
            .iter()
            .enumerate()
            .map(|(index, p)| Site {
                position: Point2::new(p.x, p.y),
                index,
            })
            .collect();
        DelaunayTriangulation::<Site>::bulk_load(sites)
            .map(|t| Barycentric::Triangles(Box::new(t)))
            .map_err(|e| LayoutError::Setup(TEXT.delaunay.msg().with("error", format!("{e:?}"))))
    }

    fn rbf_setup(points: &[DVec2]) -> Result<(DMatrix<f64>, f64), LayoutError> {
        let n = points.len();
        let width = if n < 2 {
            1.0
        } else {
            let nearest = |i: usize| {
                (0..n)
                    .filter(|&j| j != i)
                    .map(|j| points[i].distance(points[j]))
                    .fold(f64::INFINITY, f64::min)
            };
            (0..n).map(nearest).sum::<f64>() / n as f64
        };
        // [Φ 1; 1ᵀ 0] [C; d] = [I; 0]: Φ is positive definite for distinct points, so the
        // saddle-point system is non-singular.
        let mut system = DMatrix::<f64>::zeros(n + 1, n + 1);
        for i in 0..n {
            for j in 0..n {
                system[(i, j)] = gaussian(points[i].distance(points[j]), width);
            }
            system[(i, n)] = 1.0;
            system[(n, i)] = 1.0;
        }
        let mut rhs = DMatrix::<f64>::zeros(n + 1, n);
        for k in 0..n {
            rhs[(k, k)] = 1.0;
        }
        let coefficients = system
            .lu()
            .solve(&rhs)
            .ok_or_else(|| LayoutError::Setup(TEXT.singular.msg()))?;
        Ok((coefficients, width))
    }

    /// The points, in sequence order.
    pub fn points(&self) -> &[DVec2] {
        &self.points
    }

    /// Convex hull vertices (point indices, counter-clockwise), for drawing the region where
    /// barycentric and radial-basis weights are not clamped.
    pub fn hull(&self) -> &[usize] {
        &self.hull
    }

    /// Delaunay triangles as point-index triples (empty for collinear layouts), for drawing.
    pub fn triangles(&self) -> Vec<[usize; 3]> {
        match &self.barycentric {
            Barycentric::Triangles(t) => t
                .inner_faces()
                .map(|f| f.vertices().map(|v| v.data().index))
                .collect(),
            _ => Vec::new(),
        }
    }

    /// Width (plane units) of the radial-basis Gaussians: the mean nearest-neighbour distance.
    pub fn rbf_width(&self) -> f64 {
        self.rbf_width
    }

    /// The closest point to `p` on the convex hull's boundary, as (hull edge start, end, t).
    /// Only for hulls of three or more vertices.
    fn nearest_hull_edge(&self, p: DVec2) -> (usize, usize, f64) {
        let m = self.hull.len();
        (0..m)
            .map(|e| {
                let (a, b) = (self.hull[e], self.hull[(e + 1) % m]);
                let t = segment_parameter(self.points[a], self.points[b], p);
                let d = self.points[a].lerp(self.points[b], t).distance_squared(p);
                (a, b, t, d)
            })
            .min_by(|x, y| x.3.total_cmp(&y.3))
            .map(|(a, b, t, _)| (a, b, t))
            .unwrap_or((self.hull[0], self.hull[0], 0.0))
    }

    /// `p` if it lies in the convex hull, else the hull's closest point.
    pub fn clamp_to_hull(&self, p: DVec2) -> DVec2 {
        match self.hull.len() {
            1 => self.points[self.hull[0]],
            2 => {
                let (a, b) = (self.points[self.hull[0]], self.points[self.hull[1]]);
                a.lerp(b, segment_parameter(a, b, p))
            }
            m => {
                let inside = (0..m).all(|e| {
                    let (a, b) = (self.hull[e], self.hull[(e + 1) % m]);
                    cross(self.points[a], self.points[b], p) >= 0.0
                });
                if inside {
                    p
                } else {
                    let (a, b, t) = self.nearest_hull_edge(p);
                    self.points[a].lerp(self.points[b], t)
                }
            }
        }
    }

    /// The weights of every point for a blend point at `p` under `scheme`: non-negative, sum 1,
    /// exactly one-hot when `p` is a point of the layout. A non-finite `p` is treated as the
    /// first point (the UI should never send one; this keeps the call total).
    pub fn weights(&self, scheme: WeightScheme, p: DVec2) -> Vec<f64> {
        let p = if p.is_finite() { p } else { self.points[0] };
        // At a point of the layout every scheme is one-hot by construction; the radial basis
        // solve of two close points is ill-conditioned and leaves ~1e-12 on the others.
        if let Some(i) = self.points.iter().position(|&q| q == p) {
            let mut w = vec![0.0; self.points.len()];
            w[i] = 1.0;
            return w;
        }
        let mut w = match scheme {
            WeightScheme::Barycentric => self.barycentric_weights(p),
            WeightScheme::GradientBand => self.gradient_band_weights(p),
            WeightScheme::RadialBasis => self.rbf_weights(self.clamp_to_hull(p)),
        };
        snap_and_normalise(&mut w);
        w
    }

    fn barycentric_weights(&self, p: DVec2) -> Vec<f64> {
        let n = self.points.len();
        let mut w = vec![0.0; n];
        match &self.barycentric {
            Barycentric::Single => w[0] = 1.0,
            Barycentric::Line {
                origin,
                direction,
                order,
                along,
            } => {
                let s = (p - *origin).dot(*direction);
                let last = along.len() - 1;
                let k = along[1..last].partition_point(|&a| a <= s);
                let (s0, s1) = (along[k], along[k + 1]);
                let t = ((s - s0) / (s1 - s0)).clamp(0.0, 1.0);
                w[order[k]] = 1.0 - t;
                w[order[k + 1]] += t;
            }
            Barycentric::Triangles(tri) => {
                let q = self.clamp_to_hull(p);
                let mut found = Vec::with_capacity(3);
                tri.barycentric()
                    .get_weights(Point2::new(q.x, q.y), &mut found);
                if found.is_empty() {
                    // q is on the hull but round-off put it just outside: the edge's weights.
                    let (a, b, t) = self.nearest_hull_edge(q);
                    w[a] = 1.0 - t;
                    w[b] += t;
                } else {
                    for (v, weight) in found {
                        w[tri.vertex(v).data().index] = weight.max(0.0);
                    }
                }
            }
        }
        w
    }

    fn gradient_band_weights(&self, p: DVec2) -> Vec<f64> {
        let pts = &self.points;
        (0..pts.len())
            .map(|i| {
                let d = p - pts[i];
                (0..pts.len())
                    .filter(|&j| j != i)
                    .map(|j| {
                        let e = pts[j] - pts[i];
                        (1.0 - d.dot(e) / e.dot(e)).max(0.0)
                    })
                    .fold(1.0, f64::min)
            })
            .collect()
    }

    fn rbf_weights(&self, p: DVec2) -> Vec<f64> {
        let n = self.points.len();
        let kernels: Vec<f64> = self
            .points
            .iter()
            .map(|q| gaussian(p.distance(*q), self.rbf_width))
            .collect();
        (0..n)
            .map(|k| {
                let raw: f64 =
                    (0..n).map(|j| self.rbf[(j, k)] * kernels[j]).sum::<f64>() + self.rbf[(n, k)];
                raw.max(0.0)
            })
            .collect()
    }

    /// Weight of point `point` under `scheme` sampled at the centres of an `nx` × `ny` grid of
    /// cells over the rectangle [`min`, `max`]: the heatmap a UI paints. Row-major, row 0 at
    /// `min.y`. `point` out of range gives a grid of zeros.
    pub fn weight_grid(
        &self,
        scheme: WeightScheme,
        point: usize,
        min: DVec2,
        max: DVec2,
        nx: usize,
        ny: usize,
    ) -> WeightGrid {
        let mut values = Vec::with_capacity(nx * ny);
        let cell = (max - min) / DVec2::new(nx.max(1) as f64, ny.max(1) as f64);
        for row in 0..ny {
            for col in 0..nx {
                let p = min + cell * DVec2::new(col as f64 + 0.5, row as f64 + 0.5);
                let w = self.weights(scheme, p);
                values.push(w.get(point).copied().unwrap_or(0.0) as f32);
            }
        }
        WeightGrid {
            min,
            max,
            nx,
            ny,
            values,
        }
    }
}

/// exp(−(r/width)²).
fn gaussian(r: f64, width: f64) -> f64 {
    (-(r / width).powi(2)).exp()
}

/// Zeroes weights below [`WEIGHT_SNAP`] (and any negative or NaN), then divides by the sum.
/// Every scheme's raw weights have a positive sum, so this never divides by zero; if it would
/// (not expected), the weights are left all zero for the caller to notice.
fn snap_and_normalise(w: &mut [f64]) {
    for x in w.iter_mut() {
        if x.is_nan() || *x < WEIGHT_SNAP {
            *x = 0.0;
        }
    }
    let total: f64 = w.iter().sum();
    if total > 0.0 {
        for x in w.iter_mut() {
            *x /= total;
        }
    }
}

/// One sequence's weight over a rectangle of the plane, ready to paint.
#[derive(Clone, Debug, PartialEq)]
pub struct WeightGrid {
    /// Lower corner of the rectangle (plane units).
    pub min: DVec2,
    /// Upper corner.
    pub max: DVec2,
    /// Cells per row.
    pub nx: usize,
    /// Rows.
    pub ny: usize,
    /// `nx × ny` weights in [0, 1], row-major from `min.y`.
    pub values: Vec<f32>,
}
