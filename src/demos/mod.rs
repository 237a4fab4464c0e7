//! The demos: one file per demo, each exporting its [`Entry`]; the trait and the entry type in
//! [`demo`], the one list in [`registry`].
//!
//! The five screens around the demos (title, the two part openers, conclusion, references;
//! [`Kind::Screen`], [`screens`]) are entries like the demos, so the arrows, `kaiten shot
//! --all`, the recordings and the tests walk the whole talk.

pub mod averaging;
pub mod blend_space;
pub mod claims;
pub mod composition;
pub mod compression;
pub mod demo;
pub mod fk_speed;
pub mod ik;
pub mod interpolation;
pub mod lineup;
pub mod motion;
pub mod orientation;
pub mod playground;
pub mod quiz;
pub mod registry;
pub mod rigid_body;
pub mod scene;
pub mod screens;
pub mod script;
pub mod skinning;
pub mod smoothing;
pub mod talk;

pub use demo::{Demo, DemoKey, Entry, Kind, Shared, Talk};
pub use registry::REGISTRY;
