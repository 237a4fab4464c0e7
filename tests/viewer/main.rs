//! The window without a window (`kaiten::shell`, `ui`, `render`, `headless`): golden
//! snapshots, every demo stepped, layouts, the talk's flow, files and settings, strings, the
//! camera and the mesh.
//! One module per unit.

#[path = "../common/mod.rs"]
mod common;

mod camera;
mod cancel;
mod mesh;
mod settings;
mod smoke;
mod snapshots;
mod stage_layout;
mod strings;
mod talk_flow;
