//! The `.kac` file: a compressed clip with the skeleton it needs, versioned and checksummed.
//!
//! Layout (little-endian), documented in docs/codec.md:
//!
//! | bytes | what |
//! |---|---|
//! | 0..8 | magic `89 4B 41 43 0D 0A 1A 0A` (`\x89KAC\r\n\x1a\n`, PNG's trick: a byte above 127, CR LF and ^Z catch text-mode damage) |
//! | 8..10 | version (1) |
//! | 10..12 | flags (0) |
//! | 12..16 | skeleton section length S |
//! | 16..20 | stream length L |
//! | 20..24 | CRC-32 (IEEE) of bytes 24..24+S+L |
//! | 24..24+S | the skeleton |
//! | 24+S..24+S+L | the compressed stream ([`super::encode`]) |
//!
//! The file is exactly 24 + S + L bytes. Loading checks the magic, version, flags, lengths and
//! checksum before it parses anything, then parses the skeleton and the stream with every read
//! bounds-checked ([`super::Decoder::new`]).

use super::decode::Decoder;
use super::settings::CodecError;
use crate::mocap::limits::{MAX_FILE_BYTES, MAX_JOINTS};
use crate::mocap::{Channel, ChannelOrder, EndSite, Joint, Skeleton};
use crate::rotation::euler::Axis;
use glam::Vec3;
use std::path::{Path, PathBuf};

/// The first 8 bytes of every `.kac` file.
pub const MAGIC: [u8; 8] = *b"\x89KAC\r\n\x1a\n";
/// The format version this build writes and reads.
pub const VERSION: u16 = 1;
/// Bytes before the skeleton section.
pub const HEADER_BYTES: usize = 24;

/// Why bytes are not a `.kac` file this build reads.
#[derive(Debug, thiserror::Error, PartialEq, Eq)]
pub enum FormatError {
    /// The magic is missing: another kind of file.
    #[error("not a .kac file (it does not start with the .kac magic bytes)")]
    Foreign,
    /// The file ends before what its header declares.
    #[error("truncated: the header declares {need} bytes, the file has {len}")]
    Truncated {
        /// Bytes declared.
        need: u64,
        /// Bytes present.
        len: usize,
    },
    /// Bytes after the declared end.
    #[error("{0} bytes after the end the header declares")]
    Trailing(usize),
    /// A version this build does not read.
    #[error(".kac version {0}: this build reads version 1")]
    Version(u16),
    /// Flags this build does not know.
    #[error("unknown flags {0:#06x}")]
    Flags(u16),
    /// The checksum does not match: the file was damaged.
    #[error(
        "checksum mismatch (stored {stored:08x}, computed {computed:08x}): the file is corrupt"
    )]
    Checksum {
        /// CRC-32 in the header.
        stored: u32,
        /// CRC-32 of the bytes.
        computed: u32,
    },
    /// The skeleton section is malformed.
    #[error("skeleton section, byte {offset}: {what}")]
    Skeleton {
        /// Byte offset in the file.
        offset: usize,
        /// What is wrong.
        what: String,
    },
    /// The compressed stream is malformed.
    #[error("compressed stream: {0}")]
    Stream(CodecError),
}

/// A `.kac` file that could not be written or read, with its path.
#[derive(Debug, thiserror::Error)]
#[error("{}: {reason}", path.display())]
pub struct KacError {
    /// The file.
    pub path: PathBuf,
    /// What went wrong.
    pub reason: String,
}

/// A loaded `.kac` file: its skeleton and its stream, parsed.
#[derive(Clone, Debug)]
pub struct Kac {
    /// The skeleton the clip is for.
    pub skeleton: Skeleton,
    /// The compressed stream, as stored.
    pub stream: Vec<u8>,
    /// The stream, ready for random access.
    pub decoder: Decoder,
}

/// The bytes of a `.kac` file holding `stream` for `skeleton`.
pub fn to_bytes(skeleton: &Skeleton, stream: &[u8]) -> Vec<u8> {
    let skel = skeleton_bytes(skeleton);
    let mut out = Vec::with_capacity(HEADER_BYTES + skel.len() + stream.len());
    out.extend_from_slice(&MAGIC);
    out.extend_from_slice(&VERSION.to_le_bytes());
    out.extend_from_slice(&0u16.to_le_bytes());
    out.extend_from_slice(&(skel.len() as u32).to_le_bytes());
    out.extend_from_slice(&(stream.len() as u32).to_le_bytes());
    let mut h = crc32fast::Hasher::new();
    h.update(&skel);
    h.update(stream);
    out.extend_from_slice(&h.finalize().to_le_bytes());
    out.extend_from_slice(&skel);
    out.extend_from_slice(stream);
    out
}

/// Parses the bytes of a `.kac` file: header, checksum, skeleton, then the stream.
pub fn from_bytes(bytes: &[u8]) -> Result<Kac, FormatError> {
    if bytes.len() < MAGIC.len() || bytes[..MAGIC.len()] != MAGIC {
        if MAGIC.starts_with(bytes) && !bytes.is_empty() {
            return Err(FormatError::Truncated {
                need: HEADER_BYTES as u64,
                len: bytes.len(),
            });
        }
        return Err(FormatError::Foreign);
    }
    if bytes.len() < HEADER_BYTES {
        return Err(FormatError::Truncated {
            need: HEADER_BYTES as u64,
            len: bytes.len(),
        });
    }
    let u16_at = |i: usize| u16::from_le_bytes([bytes[i], bytes[i + 1]]);
    let u32_at =
        |i: usize| u32::from_le_bytes([bytes[i], bytes[i + 1], bytes[i + 2], bytes[i + 3]]);
    let version = u16_at(8);
    if version != VERSION {
        return Err(FormatError::Version(version));
    }
    let flags = u16_at(10);
    if flags != 0 {
        return Err(FormatError::Flags(flags));
    }
    let skel_len = u32_at(12) as usize;
    let stream_len = u32_at(16) as usize;
    let need = HEADER_BYTES as u64 + skel_len as u64 + stream_len as u64;
    if (bytes.len() as u64) < need {
        return Err(FormatError::Truncated {
            need,
            len: bytes.len(),
        });
    }
    if bytes.len() as u64 > need {
        return Err(FormatError::Trailing(bytes.len() - need as usize));
    }
    let body = &bytes[HEADER_BYTES..];
    let stored = u32_at(20);
    let computed = crc32fast::hash(body);
    if stored != computed {
        return Err(FormatError::Checksum { stored, computed });
    }
    let skeleton = parse_skeleton(&body[..skel_len])?;
    let stream = body[skel_len..].to_vec();
    let decoder = Decoder::new(&stream, &skeleton).map_err(FormatError::Stream)?;
    Ok(Kac {
        skeleton,
        stream,
        decoder,
    })
}

/// Writes a `.kac` file.
pub fn save(path: &Path, skeleton: &Skeleton, stream: &[u8]) -> Result<(), KacError> {
    crate::files::write_whole(path, &to_bytes(skeleton, stream)).map_err(|e| KacError {
        path: path.to_path_buf(),
        reason: e.to_string(),
    })
}

/// Reads a `.kac` file (at most [`MAX_FILE_BYTES`]).
pub fn load(path: &Path) -> Result<Kac, KacError> {
    let err = |reason: String| KacError {
        path: path.to_path_buf(),
        reason,
    };
    let bytes = crate::mocap::read_limited(path, MAX_FILE_BYTES).map_err(|e| err(e.to_string()))?;
    from_bytes(&bytes).map_err(|e| err(e.to_string()))
}

fn channel_code(c: Channel) -> u8 {
    match c {
        Channel::Position(a) => a.index() as u8,
        Channel::Rotation(a) => 4 + a.index() as u8,
    }
}

fn channel_of(code: u8) -> Option<Channel> {
    let axis = |i: u8| [Axis::X, Axis::Y, Axis::Z].get(usize::from(i)).copied();
    match code {
        0..=2 => axis(code).map(Channel::Position),
        4..=6 => axis(code - 4).map(Channel::Rotation),
        _ => None,
    }
}

fn skeleton_bytes(s: &Skeleton) -> Vec<u8> {
    let mut out = Vec::new();
    out.push(match s.channel_order {
        ChannelOrder::Intrinsic => 0,
        ChannelOrder::AsfAxis => 1,
    });
    let name = |out: &mut Vec<u8>, n: &str| {
        let b = &n.as_bytes()[..n.len().min(u16::MAX as usize)];
        out.extend_from_slice(&(b.len() as u16).to_le_bytes());
        out.extend_from_slice(b);
    };
    let vec3 = |out: &mut Vec<u8>, v: Vec3| {
        for x in v.to_array() {
            out.extend_from_slice(&x.to_le_bytes());
        }
    };
    out.extend_from_slice(&(s.joints.len() as u32).to_le_bytes());
    for j in &s.joints {
        name(&mut out, &j.name);
        out.extend_from_slice(&j.parent.map_or(u32::MAX, |p| p as u32).to_le_bytes());
        vec3(&mut out, j.offset);
        out.push(j.channels.len() as u8);
        out.extend(j.channels.iter().map(|&c| channel_code(c)));
    }
    out.extend_from_slice(&(s.end_sites.len() as u32).to_le_bytes());
    for e in &s.end_sites {
        name(&mut out, &e.name);
        out.extend_from_slice(&(e.parent as u32).to_le_bytes());
        vec3(&mut out, e.offset);
    }
    out
}

/// A bounds-checked reader over the skeleton section.
struct Cursor<'a> {
    bytes: &'a [u8],
    pos: usize,
}

impl Cursor<'_> {
    fn fail<T>(&self, what: impl Into<String>) -> Result<T, FormatError> {
        Err(FormatError::Skeleton {
            offset: HEADER_BYTES + self.pos,
            what: what.into(),
        })
    }

    fn take(&mut self, n: usize) -> Result<&[u8], FormatError> {
        match self.bytes.get(self.pos..self.pos.saturating_add(n)) {
            Some(b) => {
                self.pos += n;
                Ok(b)
            }
            None => self.fail(format!("needs {n} more bytes, the section ends")),
        }
    }

    fn u8(&mut self) -> Result<u8, FormatError> {
        Ok(self.take(1)?[0])
    }

    fn u32(&mut self) -> Result<u32, FormatError> {
        let b = self.take(4)?;
        Ok(u32::from_le_bytes([b[0], b[1], b[2], b[3]]))
    }

    fn name(&mut self) -> Result<String, FormatError> {
        let b = self.take(2)?;
        let n = usize::from(u16::from_le_bytes([b[0], b[1]]));
        let at = self.pos;
        let raw = self.take(n)?;
        match std::str::from_utf8(raw) {
            Ok(s) => Ok(s.to_string()),
            Err(_) => Err(FormatError::Skeleton {
                offset: HEADER_BYTES + at,
                what: "a name that is not UTF-8".into(),
            }),
        }
    }

    fn vec3(&mut self) -> Result<Vec3, FormatError> {
        let mut v = [0.0f32; 3];
        for x in &mut v {
            *x = f32::from_bits(self.u32()?);
        }
        if !v.iter().all(|x| x.is_finite()) {
            return self.fail("a non-finite offset");
        }
        Ok(Vec3::from_array(v))
    }
}

fn parse_skeleton(bytes: &[u8]) -> Result<Skeleton, FormatError> {
    let mut c = Cursor { bytes, pos: 0 };
    let channel_order = match c.u8()? {
        0 => ChannelOrder::Intrinsic,
        1 => ChannelOrder::AsfAxis,
        other => return c.fail(format!("channel order code {other}")),
    };
    let n = c.u32()? as usize;
    if n == 0 || n > MAX_JOINTS {
        return c.fail(format!("{n} joints (expected 1 to {MAX_JOINTS})"));
    }
    let mut joints = Vec::new();
    for i in 0..n {
        let name = c.name()?;
        let parent = match c.u32()? {
            u32::MAX => None,
            p if (p as usize) < i => Some(p as usize),
            p => return c.fail(format!("joint {i} has parent {p}, not an earlier joint")),
        };
        let offset = c.vec3()?;
        let k = c.u8()?;
        if k > 6 {
            return c.fail(format!("joint {i} has {k} channels (at most 6)"));
        }
        let mut channels = Vec::with_capacity(usize::from(k));
        for _ in 0..k {
            let code = c.u8()?;
            match channel_of(code) {
                Some(ch) => channels.push(ch),
                None => return c.fail(format!("channel code {code}")),
            }
        }
        joints.push(Joint {
            name,
            parent,
            offset,
            channels,
        });
    }
    let e = c.u32()? as usize;
    if e > MAX_JOINTS {
        return c.fail(format!("{e} End Sites (at most {MAX_JOINTS})"));
    }
    let mut end_sites = Vec::new();
    for _ in 0..e {
        let name = c.name()?;
        let parent = c.u32()? as usize;
        if parent >= n {
            return c.fail(format!("an End Site on joint {parent} of {n}"));
        }
        let offset = c.vec3()?;
        end_sites.push(EndSite {
            name,
            parent,
            offset,
        });
    }
    if c.pos != bytes.len() {
        return c.fail(format!("{} bytes after the End Sites", bytes.len() - c.pos));
    }
    Ok(Skeleton {
        joints,
        end_sites,
        channel_order,
    })
}
