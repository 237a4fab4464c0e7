//! Rate–distortion points of the codec: a clip encoded at one precision, every frame decoded,
//! and its error measured by FK of the decoded frames against FK of the raw clip (ACL's
//! virtual vertices), not by the encoder's own estimate. The compression demo plots these and
//! the claims row compares the spaces with them, so both read one definition.

use super::decode::Decoder;
use super::encode::encode;
use super::settings::{CodecError, CodecSpace, Settings};
use crate::anim::measure::Posed;
use crate::mocap::{Clip, Skeleton};
use glam::{Quat, Vec3};

/// The precisions a rate–distortion curve is swept over (cm): from half ACL's default to 1 cm.
pub const SWEEP_PRECISIONS_CM: [f64; 6] = [0.005, 0.01, 0.03, 0.1, 0.3, 1.0];

/// The precision the spaces are compared at (cm): ACL's default.
pub const COMPARED_PRECISION_CM: f64 = 0.01;

/// One encoded clip's size and its measured error.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct CodecPoint {
    /// The space rotations were stored in.
    pub space: CodecSpace,
    /// The error budget asked (cm).
    pub precision_cm: f64,
    /// Bytes of the stream: everything needed to decode the motion given the skeleton.
    pub bytes: usize,
    /// The largest virtual-vertex error of the decoded clip (cm).
    pub max_error_cm: f64,
    /// Its 99th percentile (cm).
    pub p99_error_cm: f64,
}

/// Encodes `clip` under `settings`, decodes every frame and measures it against `raw` (FK of
/// the same clip, [`Posed::new`]).
pub fn measure(
    skeleton: &Skeleton,
    clip: &Clip,
    raw: &Posed,
    settings: &Settings,
) -> Result<CodecPoint, CodecError> {
    let encoded = encode(skeleton, clip, settings)?;
    let decoder = Decoder::new(&encoded.bytes, skeleton)?;
    let (frames, joints) = (decoder.frame_count(), decoder.joint_count());
    let mut translations = vec![Vec3::ZERO; frames * joints];
    let mut rotations = vec![Quat::IDENTITY; frames * joints];
    for f in 0..frames {
        let r = f * joints..(f + 1) * joints;
        decoder.decode_frame(f, &mut translations[r.clone()], &mut rotations[r]);
    }
    let decoded = Posed::from_locals(skeleton, frames, |f, j| {
        let i = f * joints + j;
        (translations[i], rotations[i].normalize())
    });
    let err = raw.virtual_vertex_error(&decoded, settings.shell_cm, settings.cm_per_unit);
    Ok(CodecPoint {
        space: settings.space,
        precision_cm: settings.precision_cm,
        bytes: encoded.bytes.len(),
        max_error_cm: err.max_cm,
        p99_error_cm: err.p99_cm,
    })
}

/// [`measure`] at each of `precisions_cm` in `space` with ACL's other defaults, calling `step`
/// after each point (a progress line).
pub fn sweep(
    skeleton: &Skeleton,
    clip: &Clip,
    raw: &Posed,
    space: CodecSpace,
    cm_per_unit: f64,
    precisions_cm: &[f64],
    mut step: impl FnMut(),
) -> Result<Vec<CodecPoint>, CodecError> {
    precisions_cm
        .iter()
        .map(|&precision_cm| {
            let settings = Settings {
                precision_cm,
                ..Settings::new(space, cm_per_unit)
            };
            let p = measure(skeleton, clip, raw, &settings);
            step();
            p
        })
        .collect()
}
