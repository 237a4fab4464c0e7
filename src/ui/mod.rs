//! egui widgets shared by the demos and the shell: the F-curve panel (egui_plot), the timeline
//! and readouts. No wgpu here; the 3D view is an egui image the shell places.

pub mod compare;
pub mod fcurves;
pub mod readouts;
pub mod timeline;

pub use compare::{Track, TrackComparison};
pub use fcurves::{FCurvePanel, Representation};
pub use readouts::{Readout, Value};
pub use timeline::Timeline;
