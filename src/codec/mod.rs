//! An animation codec of the kind game engines ship (ACL, the default in Unreal Engine 5), built
//! so that the talk's question (which rotation representation compresses better) can be asked
//! where engines compress: a clip is encoded to bytes under an error budget in ACL's own metric,
//! in any of four spaces, decoded a whole pose at a time at any time t, and saved in a
//! documented file (`.kac`, [`mod@file`]). Depends on [`crate::anim`], [`crate::mocap`] and
//! [`crate::rotation`]; docs/codec.md has the design and each part's measured effect.
//!
//! # The error budget
//! ACL's metric: per joint and frame, three virtual vertices `shell_cm` along the joint's world
//! x, y and z axes ([`crate::anim::measure::Posed::virtual_vertex_error`]); the error is the
//! largest distance between a vertex of the raw clip and of the decoded one, over every joint,
//! frame and axis. A joint's error moves its children's vertices, so the encoder measures the
//! error through the hierarchy (FK of the decoded candidate against FK of the raw clip) while it
//! chooses bit rates, and the result is measured again from the decoded clip.
//!
//! # What is stored ([`encode`])
//! - Per joint, a rotation track and a translation track, each *default* (identity, or the
//!   skeleton's offset: nothing stored), *constant* (3 f32) or *animated*.
//! - An animated track: 3 numbers a frame in the space ([`CodecSpace`]), a clip range per
//!   component (f32 minimum and extent), then segments of a few frames (16 by default), each
//!   with, per track, a bit rate (0 to 24 bits a component), a key stride (1, 2, 4, 8 or 16
//!   frames: key reduction, frames between keys interpolated linearly in the space), an 8-bit
//!   segment range per component and the keys.
//! - `bytes` counts everything needed to decode the motion given the skeleton (as ACL counts:
//!   no names), headers included.

pub mod bits;
pub mod bvh_out;
mod decode;
mod encode;
pub mod file;
pub mod measure;
pub mod space;
pub mod stream;

mod settings;

pub use decode::Decoder;
pub use encode::{Breakdown, Encoded, encode};
pub use measure::{CodecPoint, measure, sweep};
pub use settings::{
    ACL_21, AclFigure, CodecError, CodecSpace, Parts, Settings, acl_figure, acl_raw_bytes,
};
