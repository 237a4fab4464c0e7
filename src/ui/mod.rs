//! egui widgets shared by the demos and the shell: the F-curve panel (egui_plot), the 2D plane
//! canvas, the timeline, readouts, and the palette every colour comes from. No wgpu here; the
//! 3D view is an egui image the shell places.

pub mod axes;
pub mod fcurves;
pub mod fonts;
pub mod palette;
pub mod placed;
pub mod plane;
pub mod readouts;
pub mod timeline;
pub mod tracks;
pub mod widgets;
pub mod worker;
pub mod wrap;

pub use fcurves::{FCurvePanel, Representation};
pub use timeline::Timeline;
pub use tracks::{Track, TrackComparison};
