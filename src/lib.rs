//! kaiten (回転, "rotation"): interactive demos of 3D rotations for character animation.
//!
//! Module layout and dependencies: docs/architecture.md. Arrows point down only,
//! `app/headless → shell → demos → ui, render, anim → mocap, physics → rotation`.
//! [`rotation`], [`mocap`] and [`anim`] never touch a GPU or a window, so their tests run anywhere.

pub mod anim;
pub mod app;
pub mod catalogue;
pub mod claims;
pub mod codec;
pub mod demos;
pub mod files;
pub mod headless;
pub mod mesh;
pub mod mocap;
pub mod painter;
pub mod physics;
pub mod readout;
pub mod render;
pub mod rotation;
pub mod settings;
pub mod shell;
pub mod text;
pub mod ui;
