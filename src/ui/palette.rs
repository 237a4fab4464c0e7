//! Every colour kaiten draws with, in one place: the talk's colours (white expmap, red Euler,
//! blue incremental), the comparison demos' skeletons, the viewer's own (axes, selection, grid)
//! and the 2D widgets'. 3D colours are linear RGBA `[f32; 4]` (what [`crate::render`] takes);
//! [`egui_color`] turns one into egui's sRGB colour so a plot or label matches its skeleton.
//! Colours only 2D widgets use are [`egui::Color32`] (sRGB) directly.
//!
//! `render/` reads the viewer's own colours from here ([`SELECTED`], [`AXIS_COLORS`], the grid);
//! the talk's colours reach it only as arguments from a demo.

use egui::Color32;

// --- The talk's colours (linear RGBA) ---------------------------------------------------------

/// Expmap results: the talk's white (the IK demo's white skeleton, the exact blend).
pub const EXPMAP_WHITE: [f32; 4] = [0.92, 0.92, 0.90, 1.0];
/// Euler results: the talk's red.
pub const EULER_RED: [f32; 4] = [0.85, 0.12, 0.10, 1.0];
/// The incremental quaternion·exp(δ) results (the IK demo's optional third skeleton).
pub const INCREMENTAL_BLUE: [f32; 4] = [0.2, 0.4, 1.0, 1.0];
/// The axis-angle IK solve (the talk's "optimise in axis-angle, then convert to quaternion"),
/// the IK demo's optional fourth skeleton.
pub const AXIS_ANGLE_VIOLET: [f32; 4] = [0.7, 0.35, 0.95, 1.0];
/// Unwrapped Euler angles (the best Euler can do) beside raw Euler's red in the compression
/// and smoothing demos: a lighter red, still Euler.
pub const EULER_UNWRAPPED_PINK: [f32; 4] = [0.95, 0.5, 0.6, 1.0];
/// Expmap-filtered results in the smoothing and compression demos, where white is taken by
/// nothing but grey (the original) would be too close to it: blue there means "done in expmap".
pub const EXPMAP_FILTERED_BLUE: [f32; 4] = [0.12, 0.35, 0.95, 1.0];
/// Quaternion-component results (the optional fourth lineup skeleton).
pub const QUAT_GREEN: [f32; 4] = [0.15, 0.65, 0.25, 1.0];
/// The original (reference) clip.
pub const ORIGINAL_GREY: [f32; 4] = [0.55, 0.55, 0.53, 1.0];
/// The noisy input (F-curves only).
pub const NOISY_AMBER: [f32; 4] = [0.85, 0.55, 0.08, 1.0];
/// The rigid-body demo's five integrators, in `Integrator::ALL` order: explicit Euler red,
/// implicit gyroscopic orange, RK4 white, Lie splitting blue, Euler-angle rates violet.
pub const INTEGRATOR_COLORS: [[f32; 4]; 5] = [
    [0.90, 0.25, 0.20, 1.0],
    [0.95, 0.60, 0.15, 1.0],
    [0.92, 0.92, 0.90, 1.0],
    [0.30, 0.55, 1.00, 1.0],
    [0.70, 0.40, 0.90, 1.0],
];
/// The skinning demo's four ways of blending a vertex's joints, in `skin::Method::ALL` order:
/// the sum of matrices (LBS) orange, a naive blend like the red of Euler's but not Euler;
/// dual quaternions the quaternions' green; the talk's quaternion + expmap blend the talk's
/// white; Alexa's log-matrix blend, a blend of rotation vectors, the axis-angle violet.
pub const SKIN_METHOD_COLORS: [[f32; 4]; 4] = [
    [0.95, 0.45, 0.12, 1.0],
    QUAT_GREEN,
    EXPMAP_WHITE,
    AXIS_ANGLE_VIOLET,
];
/// The stripe drawn along a skinned limb, which shows how far each ring turned.
pub const SKIN_STRIPE: [f32; 4] = [0.08, 0.08, 0.1, 1.0];
/// The bunny's own colour.
pub const BUNNY: [f32; 4] = [0.78, 0.72, 0.62, 1.0];

// --- Viewer colours (linear RGBA; render/ reads these) ----------------------------------------

/// Highlight of a selected joint, handle or axis; also a locked gimbal's rings.
pub const SELECTED: [f32; 4] = [1.0, 0.75, 0.1, 1.0];
/// X, Y, Z axis colours.
pub const AXIS_COLORS: [[f32; 4]; 3] = [
    [0.9, 0.1, 0.08, 1.0],
    [0.15, 0.75, 0.1, 1.0],
    [0.1, 0.3, 1.0, 1.0],
];
/// Ground grid: ordinary lines.
pub const GRID_LINE: [f32; 4] = [0.09, 0.09, 0.1, 1.0];
/// Ground grid: the X axis line (fixed grids only).
pub const GRID_X_AXIS: [f32; 4] = [0.5, 0.08, 0.06, 1.0];
/// Ground grid: the Z axis line (fixed grids only).
pub const GRID_Z_AXIS: [f32; 4] = [0.06, 0.12, 0.5, 1.0];
/// A drag handle (the IK targets).
pub const HANDLE_GREEN: [f32; 4] = [0.2, 0.85, 0.35, 1.0];
/// A target out of reach, and the reach drawn with it (brighter than Euler's red).
pub const UNREACHABLE_RED: [f32; 4] = [1.0, 0.2, 0.4, 1.0];
/// The translucent sphere nose paths and dots lie on.
pub const NOSE_SPHERE: [f32; 4] = [0.35, 0.4, 0.5, 0.07];
/// A walking character's trail on the ground.
pub const TRAIL_AMBER: [f32; 4] = [1.0, 0.75, 0.1, 1.0];

/// Joint sphere radius as a share of body height (every skeleton view).
pub const JOINT_RADIUS_FACTOR: f32 = 0.012;

// --- Per-demo pairs and sets (linear RGBA) ----------------------------------------------------

/// Two things compared side by side (orientation A and B, rotations q0 and q1): orange, cyan.
pub const PAIR_ORANGE: [f32; 4] = [1.0, 0.45, 0.1, 1.0];
/// The second of a pair, see [`PAIR_ORANGE`].
pub const PAIR_CYAN: [f32; 4] = [0.1, 0.7, 1.0, 1.0];
/// The composition demo's q0 (a lighter orange than [`PAIR_ORANGE`]).
pub const Q0_ORANGE: [f32; 4] = [1.0, 0.55, 0.1, 1.0];
/// Nlerp (interpolation, averaging) and the composition demo's q1.
pub const NLERP_CYAN: [f32; 4] = [0.2, 0.75, 1.0, 1.0];
/// Slerp, the exact interpolation.
pub const SLERP_AMBER: [f32; 4] = [1.0, 0.72, 0.1, 1.0];
/// The averaging demo's log-space (quaternion + expmap) blend.
pub const LOG_GREEN: [f32; 4] = [0.3, 0.9, 0.3, 1.0];
/// The averaging demo's Markley eigenvector mean.
pub const MARKLEY_VIOLET: [f32; 4] = [0.85, 0.3, 1.0, 1.0];
/// Key ghosts and their dots and leads (averaging).
pub const KEY_GHOST: [f32; 4] = [0.6, 0.6, 0.62, 0.35];
/// A key's dot on the nose sphere (averaging).
pub const KEY_DOT: [f32; 4] = [0.55, 0.55, 0.58, 1.0];
/// The lead from a key ghost to its dot (averaging).
pub const KEY_LEAD: [f32; 4] = [0.3, 0.3, 0.32, 1.0];
/// Grey of the first key (the reference) and of the others (interpolation keys).
pub const KEY_GREYS: [f32; 2] = [0.55, 0.9];
/// The quiz's ghost of the starting orientation.
pub const START_GHOST: [f32; 4] = [0.45, 0.6, 0.9, 0.22];
/// The FK-speed layouts (Mat4, Vec3+Quat, SoA).
pub const LAYOUT_COLORS: [[f32; 4]; 3] = [
    [0.95, 0.42, 0.04, 1.0],
    [0.12, 0.42, 1.0, 1.0],
    [0.25, 0.85, 0.2, 1.0],
];

// --- 2D widget colours (sRGB) -----------------------------------------------------------------

/// X, Y, Z (and a fourth, W) F-curve colours, as the 3D axes.
pub const CURVE_COLORS: [Color32; 4] = [
    Color32::from_rgb(235, 80, 70),
    Color32::from_rgb(90, 200, 80),
    Color32::from_rgb(80, 140, 255),
    Color32::from_gray(220),
];
/// The playhead line of a plot.
pub const PLAYHEAD: Color32 = Color32::from_gray(220);
/// An error message.
pub const ERROR_RED: Color32 = Color32::from_rgb(255, 120, 90);
/// A warning (gimbal lock, a trap's explanation), and a path to be followed on a canvas.
pub const WARNING_AMBER: Color32 = Color32::from_rgb(255, 190, 40);
/// The playground's gimbal-lock warning (brighter, it is the point of the slider).
pub const LOCK_ORANGE: Color32 = Color32::from_rgb(255, 170, 30);
/// Quiet text ("no gimbal lock").
pub const QUIET_TEXT: Color32 = Color32::from_gray(120);
/// A third-party reference in a chart (ACL in the compression plot).
pub const REFERENCE_GOLD: Color32 = Color32::from_rgb(230, 200, 60);
/// A secondary series in a chart (FK-speed gather).
pub const SECONDARY_SERIES: Color32 = Color32::from_gray(150);
/// A tertiary series in a chart (FK-speed draw prep).
pub const TERTIARY_SERIES: Color32 = Color32::from_rgb(200, 120, 220);
/// Outline of a 2D figure (the unit circle, the barycentric triangle).
pub const FIGURE_STROKE: Color32 = Color32::from_gray(150);
/// A faint guide line in a figure.
pub const FIGURE_GUIDE: Color32 = Color32::from_gray(90);
/// Corner labels of a figure.
pub const FIGURE_LABEL: Color32 = Color32::from_gray(200);
/// Tick labels and titles of a plane canvas.
pub const PLANE_TEXT: Color32 = Color32::from_gray(190);
/// The frame of a plane canvas.
pub const PLANE_FRAME: Color32 = Color32::from_gray(90);
/// A point on a plane canvas.
pub const PLANE_POINT: Color32 = Color32::from_gray(230);
/// Edges between points on a plane canvas (a triangulation).
pub const PLANE_EDGE: Color32 = white_alpha(70);
/// The outline round the points on a plane canvas (a convex hull).
pub const PLANE_HULL: Color32 = white_alpha(150);
/// The halo of a point, sized by its weight.
pub const PLANE_HALO: Color32 = white_alpha(60);
/// The draggable marker on a plane canvas (the blend point).
pub const PLANE_MARKER: Color32 = Color32::from_rgb(255, 80, 60);
/// Stops of the heat ramp (dark blue → teal → yellow), sRGB.
pub const HEAT_STOPS: [[f32; 3]; 3] = [
    [18.0, 22.0, 40.0],
    [20.0, 120.0, 130.0],
    [250.0, 215.0, 70.0],
];

/// White at alpha `a` ([`Color32::from_white_alpha`], which is not const).
const fn white_alpha(a: u8) -> Color32 {
    Color32::from_rgba_premultiplied(a, a, a, a)
}

/// A linear RGBA colour as egui's (sRGB) colour, so plots and 2D views match the 3D ghosts.
pub fn egui_color(linear: [f32; 4]) -> Color32 {
    egui::Rgba::from_rgb(linear[0], linear[1], linear[2]).into()
}

/// `color` with alpha `alpha` (a ghost of it).
pub const fn with_alpha(color: [f32; 4], alpha: f32) -> [f32; 4] {
    [color[0], color[1], color[2], alpha]
}

/// A grey of `shade` (linear) with alpha `alpha`.
pub const fn grey(shade: f32, alpha: f32) -> [f32; 4] {
    [shade, shade, shade, alpha]
}

/// A weight in [0, 1] on the heat ramp ([`HEAT_STOPS`]).
pub fn heat(w: f32) -> Color32 {
    let x = w.clamp(0.0, 1.0) * 2.0;
    let k = (x.floor() as usize).min(1);
    let t = x - k as f32;
    let c = |i: usize| (HEAT_STOPS[k][i] + (HEAT_STOPS[k + 1][i] - HEAT_STOPS[k][i]) * t) as u8;
    Color32::from_rgb(c(0), c(1), c(2))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_talks_colours_are_what_it_says() {
        // White expmap: bright and nearly neutral; red Euler: red dominant; blue incremental.
        assert!(EXPMAP_WHITE[..3].iter().all(|&c| c > 0.85));
        assert!(EULER_RED[0] > 4.0 * EULER_RED[1].max(EULER_RED[2]));
        assert!(INCREMENTAL_BLUE[2] > 2.0 * INCREMENTAL_BLUE[0].max(INCREMENTAL_BLUE[1]));
    }

    #[test]
    fn heat_ramp_ends_on_its_stops() {
        assert_eq!(heat(0.0), Color32::from_rgb(18, 22, 40));
        assert_eq!(heat(1.0), Color32::from_rgb(250, 215, 70));
        assert_eq!(heat(-3.0), heat(0.0));
        assert_eq!(heat(0.5), Color32::from_rgb(20, 120, 130));
    }

    #[test]
    fn white_alpha_is_eguis() {
        assert_eq!(PLANE_HULL, Color32::from_white_alpha(150));
    }

    #[test]
    fn egui_color_is_srgb_of_linear() {
        assert_eq!(
            egui_color([1.0, 0.0, 0.0, 1.0]),
            Color32::from_rgb(255, 0, 0)
        );
        assert_eq!(egui_color([0.5, 0.5, 0.5, 1.0]), Color32::from_gray(188));
    }
}
