//! The codec's settings and shared types: the spaces, the parts that can be switched off, the
//! error type, and ACL 2.1's measured figures on the shared clips.

/// The space a rotation track is stored in.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum CodecSpace {
    /// Rotation vectors (axis × angle, radians), unwrapped over time.
    Expmap,
    /// Quaternion x, y, z with w ≥ 0 (w dropped and rebuilt, as ACL stores rotations).
    Quat,
    /// Euler angles in the joint's channel order, unwrapped over time (Blender's Euler filter).
    Euler,
    /// Euler angles as a per-frame exporter writes them (first and third in [−180°, 180°]).
    EulerRaw,
}

impl CodecSpace {
    /// Every space, in the order tables list them.
    pub const ALL: [CodecSpace; 4] = [
        CodecSpace::Expmap,
        CodecSpace::Quat,
        CodecSpace::Euler,
        CodecSpace::EulerRaw,
    ];

    /// The name the CLI and JSON use.
    pub fn name(self) -> &'static str {
        match self {
            CodecSpace::Expmap => "expmap",
            CodecSpace::Quat => "quat",
            CodecSpace::Euler => "euler",
            CodecSpace::EulerRaw => "euler-raw",
        }
    }

    /// The stream's code of this space.
    pub fn code(self) -> u32 {
        match self {
            CodecSpace::Expmap => 0,
            CodecSpace::Quat => 1,
            CodecSpace::Euler => 2,
            CodecSpace::EulerRaw => 3,
        }
    }

    /// The space of a stream code.
    pub fn from_code(code: u32) -> Option<CodecSpace> {
        CodecSpace::ALL.into_iter().find(|s| s.code() == code)
    }
}

/// The parts of the encoder that can be switched off, to measure what each one pays.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub struct Parts {
    /// Frames per segment (1 to 255).
    pub segment_frames: usize,
    /// Per-segment range reduction (off: keys are quantised in the clip's range).
    pub segment_ranges: bool,
    /// With segment ranges, fewer bits for a component whose range is narrower (off: the
    /// track's three components share one bit rate).
    pub component_bits: bool,
    /// Key strides above 1 (off: every frame is a key).
    pub key_reduction: bool,
    /// Constant and default track detection (off: every track is animated).
    pub constant_tracks: bool,
    /// After the bit rates are chosen by a shared error scale, lower each track's further
    /// while the measured error stays within budget.
    pub refine: bool,
}

impl Default for Parts {
    fn default() -> Parts {
        Parts {
            segment_frames: 16,
            segment_ranges: true,
            component_bits: true,
            key_reduction: true,
            constant_tracks: true,
            refine: true,
        }
    }
}

/// What to encode against.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Settings {
    /// The space rotations are stored in.
    pub space: CodecSpace,
    /// Error budget: the largest virtual-vertex error allowed (cm).
    pub precision_cm: f64,
    /// Distance of the virtual vertices from each joint (cm).
    pub shell_cm: f64,
    /// Centimetres per file length unit.
    pub cm_per_unit: f64,
    /// Which parts of the encoder run.
    pub parts: Parts,
}

impl Settings {
    /// ACL's defaults (0.01 cm, vertices 3 cm out) in `space`, for a file in `cm_per_unit`.
    pub fn new(space: CodecSpace, cm_per_unit: f64) -> Settings {
        Settings {
            space,
            precision_cm: 0.01,
            shell_cm: 3.0,
            cm_per_unit,
            parts: Parts::default(),
        }
    }
}

/// Why a clip could not be encoded or a stream decoded.
#[derive(Debug, thiserror::Error, PartialEq, Eq)]
pub enum CodecError {
    /// A setting is out of its range.
    #[error("bad codec setting: {0}")]
    BadSetting(String),
    /// The clip holds a non-finite number.
    #[error("joint {joint} has a non-finite value at frame {frame}")]
    NotFinite {
        /// Joint index.
        joint: usize,
        /// Frame index.
        frame: usize,
    },
    /// The stream ended before what it declares.
    #[error("the compressed stream ends early (at bit {bit}, reading {what})")]
    Truncated {
        /// What was being read.
        what: &'static str,
        /// Bit position.
        bit: usize,
    },
    /// The stream holds a value no encoder writes.
    #[error("the compressed stream is corrupt: {0}")]
    Corrupt(String),
    /// The stream was made for another skeleton.
    #[error("the compressed stream is for {stream} joints, the skeleton has {skeleton}")]
    SkeletonMismatch {
        /// Joints the stream declares.
        stream: usize,
        /// Joints the skeleton has.
        skeleton: usize,
    },
}

/// ACL 2.1.0's result on one of the shared clips, measured with its own tool at its default
/// level (../shared/data/compression/acl-2.1-on-these-clips.csv, which says how): the point
/// the codec is compared with.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct AclFigure {
    /// The file's name in ../shared/data/mocap.
    pub file: &'static str,
    /// Centimetres per file unit ACL's clip was converted with.
    pub cm_per_unit: f64,
    /// Frames.
    pub frames: usize,
    /// Joints.
    pub joints: usize,
    /// ACL's raw size: 10 f32 per joint per frame.
    pub acl_raw_bytes: usize,
    /// ACL's whole compressed buffer.
    pub compressed_bytes: usize,
    /// Its largest virtual-vertex error after decompression (cm).
    pub max_error_cm: f64,
    /// Its 99th percentile (cm).
    pub p99_error_cm: f64,
}

/// ACL 2.1.0's figures on the three shared clips, copied from
/// ../shared/data/compression/acl-2.1-on-these-clips.csv.
pub const ACL_21: [AclFigure; 3] = [
    AclFigure {
        file: "cmu_05_06_dance.bvh",
        cm_per_unit: 5.644444,
        frames: 885,
        joints: 31,
        acl_raw_bytes: 1_097_400,
        compressed_bytes: 103_221,
        max_error_cm: 0.0144,
        p99_error_cm: 0.0091,
    },
    AclFigure {
        file: "cmu_01_01_jumps.bvh",
        cm_per_unit: 5.644444,
        frames: 2752,
        joints: 31,
        acl_raw_bytes: 3_412_480,
        compressed_bytes: 252_121,
        max_error_cm: 0.0177,
        p99_error_cm: 0.0091,
    },
    AclFigure {
        file: "cmu_60_05_salsa_daz_scaled.bvh",
        cm_per_unit: 100.0,
        frames: 1678,
        joints: 43,
        acl_raw_bytes: 2_886_160,
        compressed_bytes: 120_605,
        max_error_cm: 0.0133,
        p99_error_cm: 0.0088,
    },
];

/// ACL's figure for a file of this name (the name alone, any folder), if it is one of the three.
pub fn acl_figure(file_name: &str) -> Option<&'static AclFigure> {
    ACL_21.iter().find(|a| a.file == file_name)
}

/// ACL's count of a clip's raw size: 10 f32 (rotation 4, translation 3, scale 3) per joint per
/// frame, the denominator of its ratios and of the codec's encode speed.
pub fn acl_raw_bytes(frames: usize, joints: usize) -> usize {
    frames * joints * 40
}
