//! Skeletons and motion data: BVH and ASF/AMC readers, a BVH writer, built-in motions.
//! Depends on [`crate::rotation`] only.
//!
//! A loaded file is a [`Motion`]: a [`Skeleton`] (joints parents-first, End Sites as named leaf
//! points) and a [`Clip`] (per-frame local translations and rotations, plus the raw channel
//! values as read). Readers never panic on bad input: every failure is a [`MocapError`] naming
//! the file, the line and what was expected.
//!
//! Why here: the error type lives in this file, shared by
//! both readers, rather than one per file, because the two formats fail in the same ways (file,
//! line, expectation).

pub mod asf_amc;
pub mod bvh;
pub mod clip;
pub mod procedural;
pub mod skeleton;
pub mod text;

pub use clip::{Clip, ClipError, Pose, PoseRef, Wrap};
pub use skeleton::{Channel, ChannelOrder, EndSite, Joint, Skeleton};

use crate::text::Message;
use std::path::{Path, PathBuf};
use text::TEXT as T;

/// A skeleton and one clip on it: what a reader returns and what the built-in motions are.
#[derive(Clone, Debug, PartialEq)]
pub struct Motion {
    /// The skeleton.
    pub skeleton: Skeleton,
    /// Its frames.
    pub clip: Clip,
}

/// Loads a motion file chosen by its extension: a BVH (`.bvh`), or an AMC (`.amc`) together with
/// its ASF skeleton `asf`. What the viewer and `kaiten fk` open files with.
pub fn load(path: &Path, asf: Option<&Path>) -> Result<Motion, MocapError> {
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    let unsupported = |message: crate::text::Tr| MocapError::Unsupported {
        path: path.to_path_buf(),
        message: message.msg(),
    };
    match (ext.as_deref(), asf) {
        (Some("bvh"), None) => bvh::load(path),
        (Some("bvh"), Some(_)) => Err(unsupported(T.bvh_with_asf)),
        (Some("amc"), Some(asf)) => asf_amc::load(asf, path),
        (Some("amc"), None) => Err(unsupported(T.amc_without_asf)),
        _ => Err(unsupported(T.unknown_kind)),
    }
}

/// The skeleton file for an AMC dropped alone: an `.asf` in the same folder whose name starts
/// the AMC's (CMU: `86.asf` for `86_01.amc`), or the only `.asf` there.
pub fn find_asf(amc: &Path) -> Result<PathBuf, MocapError> {
    let dir = amc
        .parent()
        .filter(|d| !d.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let stem = amc
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    let entries = std::fs::read_dir(dir).map_err(|e| MocapError::Io {
        path: dir.to_path_buf(),
        reason: e,
    })?;
    let asfs: Vec<PathBuf> = entries
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|e| e.eq_ignore_ascii_case("asf")))
        .collect();
    let prefixed = asfs
        .iter()
        .filter(|p| {
            p.file_stem()
                .is_some_and(|s| stem.starts_with(&*s.to_string_lossy()))
        })
        .max_by_key(|p| p.as_os_str().len());
    match (prefixed, asfs.as_slice()) {
        (Some(p), _) => Ok(p.clone()),
        (None, [only]) => Ok(only.clone()),
        _ => Err(MocapError::Unsupported {
            path: amc.to_path_buf(),
            message: T.no_asf.msg(),
        }),
    }
}

/// Why a mocap file could not be read. [`MocapError::message`] says it in either language
/// (the window's); `Display` is its English (the CLI's).
#[derive(Debug)]
pub enum MocapError {
    /// The file's kind (by extension) or the combination of files is not one kaiten reads.
    Unsupported {
        /// The file.
        path: PathBuf,
        /// What was expected.
        message: Message,
    },
    /// The file could not be opened or read.
    /// (The OS reason is part of the message rather than a chained `source`, so the window,
    /// which shows the message, and the CLI, which prints the chain, both say it once.)
    Io {
        /// The file.
        path: PathBuf,
        /// What the OS said.
        reason: std::io::Error,
    },
    /// The file was read but its content is wrong at `line` (1-based).
    Parse {
        /// The file (or the label given to an in-memory parse).
        path: PathBuf,
        /// 1-based line number where the problem was seen.
        line: usize,
        /// What was expected and what was found.
        message: Message,
    },
}

crate::text::error!(MocapError);

impl MocapError {
    /// A parse error at `line` of `path`.
    pub fn parse(path: &Path, line: usize, message: impl Into<Message>) -> MocapError {
        MocapError::Parse {
            path: path.to_path_buf(),
            line,
            message: message.into(),
        }
    }

    /// The whole message: the file, the line of a parse error, and what went wrong.
    pub fn message(&self) -> Message {
        match self {
            MocapError::Unsupported { path, message } => T
                .at_file
                .msg()
                .with("path", path.display())
                .with_msg("message", message.clone()),
            MocapError::Io { path, reason } => T
                .at_file
                .msg()
                .with("path", path.display())
                .with_msg("message", io_reason(reason)),
            MocapError::Parse {
                path,
                line,
                message,
            } => T
                .at_line
                .msg()
                .with("path", path.display())
                .with("line", line)
                .with_msg("message", message.clone()),
        }
    }

    /// The 1-based line of a parse error, `None` for other errors.
    pub fn line(&self) -> Option<usize> {
        match self {
            MocapError::Parse { line, .. } => Some(*line),
            MocapError::Io { .. } | MocapError::Unsupported { .. } => None,
        }
    }
}

/// Limits the readers enforce, far above any real file (a CMU BVH has 31 joints, 96 channels
/// and a few thousand frames in a few MB), so that hostile or broken input is refused with a
/// message naming the limit instead of exhausting memory or the stack. docs/mocap.md lists them.
pub mod limits {
    /// Most bytes read from one BVH, ASF, AMC or OBJ file (256 MiB).
    pub const MAX_FILE_BYTES: u64 = 256 << 20;
    /// Most joints (BVH `ROOT`/`JOINT`, ASF bones plus the root) in one skeleton.
    pub const MAX_JOINTS: usize = 10_000;
    /// Deepest nesting of joints (a root is depth 1).
    pub const MAX_DEPTH: usize = 1_000;
    /// Most channels (columns of a frame) in one skeleton.
    pub const MAX_CHANNELS: usize = 30_000;
    /// Most frames in one clip (over 2 hours at 120 Hz).
    pub const MAX_FRAMES: u64 = 1_000_000;
    /// Most channel values (frames × channels) in one clip: 32 Mi values, 256 MiB as f64.
    pub const MAX_VALUES: usize = 32 << 20;
    /// Shortest BVH `Frame Time:` accepted, in seconds (1 MHz).
    pub const MIN_FRAME_TIME_SECS: f64 = 1e-6;
    /// Longest BVH `Frame Time:` accepted, in seconds (one hour).
    pub const MAX_FRAME_TIME_SECS: f64 = 3600.0;
    /// Longest joint or End Site name, in bytes (CMU names are under 20). Every name is
    /// written once per frame by `kaiten fk`, so a long one multiplies the output.
    pub const MAX_NAME_BYTES: usize = 256;
    /// Most bytes a clip may take in memory: [`clip_bytes`] (256 MiB). The product of
    /// frames and joints is bounded, not each alone: joints without channels cost memory
    /// per frame too. The tools that work on a clip need a few times this at most.
    pub const MAX_CLIP_BYTES: u64 = 256 << 20;
    /// Bytes a clip keeps per joint and frame: a local translation (3 × f32) and rotation
    /// (4 × f32).
    pub const JOINT_FRAME_BYTES: u64 = 28;
    /// Bytes a clip keeps per channel and frame: the raw value as f32.
    pub const CHANNEL_FRAME_BYTES: u64 = 4;

    /// The bytes a clip of `frames` frames of `joints` joints and `channels` channels takes
    /// in memory, plus `parse_channel_bytes` per channel and frame a reader holds while it
    /// parses (the AMC reader keeps its values as f64 before the clip is built).
    pub fn clip_bytes(
        frames: u64,
        joints: usize,
        channels: usize,
        parse_channel_bytes: u64,
    ) -> u64 {
        let per_frame = JOINT_FRAME_BYTES * joints as u64
            + (CHANNEL_FRAME_BYTES + parse_channel_bytes) * channels as u64;
        frames.saturating_mul(per_frame)
    }
}

/// The message of a clip over [`limits::MAX_CLIP_BYTES`].
pub(crate) fn clip_limit_message(
    frames: u64,
    joints: usize,
    channels: usize,
    bytes: u64,
) -> Message {
    T.clip_limit
        .msg()
        .with("max", limits::MAX_CLIP_BYTES)
        .with("frames", frames)
        .with("joints", joints)
        .with("channels", channels)
        .with("bytes", bytes)
}

/// What the OS (or [`read_limited`]) said about a failed read, in both languages: the
/// readers' own reasons are messages already; the OS's English is kept after a Japanese gist.
pub fn io_reason(e: &std::io::Error) -> Message {
    if let Some(m) = e
        .get_ref()
        .and_then(|inner| inner.downcast_ref::<Message>())
    {
        return m.clone();
    }
    let gist = match e.kind() {
        std::io::ErrorKind::NotFound => T.io_not_found,
        std::io::ErrorKind::PermissionDenied => T.io_denied,
        _ => T.io_os,
    };
    gist.msg().with("os", e)
}

/// Reads a whole file, mapping I/O failure to [`MocapError::Io`]; see [`read_limited`].
pub(crate) fn read_file(path: &Path) -> Result<Vec<u8>, MocapError> {
    read_limited(path, limits::MAX_FILE_BYTES).map_err(|reason| MocapError::Io {
        path: path.to_path_buf(),
        reason,
    })
}

/// Reads at most `max_bytes` of a regular file whole, through [`open_limited`]: what the OBJ,
/// ASF/AMC, settings and `.kac` readers and `kaiten convert` read with.
pub fn read_limited(path: &Path, max_bytes: u64) -> std::io::Result<Vec<u8>> {
    use std::io::Read as _;
    let (mut file, len) = open_limited(path, max_bytes)?;
    // The reported size is a hint for the first allocation only, never more than the cap.
    let mut bytes = Vec::with_capacity(len.min(max_bytes) as usize);
    file.read_to_end(&mut bytes)?;
    Ok(bytes)
}

/// Opens a regular file for reading at most `max_bytes`, with the size it reports: the one open
/// of the mocap, OBJ and settings readers and of `kaiten convert`. Anything that is not a
/// regular file (a FIFO, which would block forever; `/dev/zero` or `/dev/urandom`, which never
/// end; a directory; a symlink to any of them) is refused before reading, and a file longer than
/// `max_bytes` is refused, both with an `io::Error` saying why. The check is on the opened file
/// (`fstat`), so a path swapped between a check and the open cannot slip a device in; the open is
/// non-blocking, so a FIFO does not wait for a writer. Reading past `max_bytes` fails whatever
/// size the file reports or grows to.
pub fn open_limited(path: &Path, max_bytes: u64) -> std::io::Result<(Capped<std::fs::File>, u64)> {
    use std::os::unix::fs::OpenOptionsExt as _;
    let file = std::fs::OpenOptions::new()
        .read(true)
        .custom_flags(libc::O_NONBLOCK | libc::O_NOCTTY)
        .open(path)?;
    let meta = file.metadata()?;
    if !meta.is_file() {
        let kind = file_kind(&meta.file_type());
        return Err(std::io::Error::new(
            std::io::ErrorKind::InvalidInput,
            T.not_regular.msg().with_msg("kind", kind.msg()),
        ));
    }
    let capped = Capped {
        inner: file,
        max_bytes,
        left: max_bytes,
    };
    if meta.len() > max_bytes {
        return Err(capped.too_big());
    }
    Ok((capped, meta.len()))
}

/// A reader that fails once more than `max_bytes` have come through it.
pub struct Capped<R> {
    inner: R,
    max_bytes: u64,
    left: u64,
}

impl<R> Capped<R> {
    fn too_big(&self) -> std::io::Error {
        std::io::Error::new(
            std::io::ErrorKind::InvalidData,
            T.too_big.msg().with("max", self.max_bytes),
        )
    }
}

impl<R: std::io::Read> std::io::Read for Capped<R> {
    fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
        let n = self.inner.read(buf)?;
        self.left = self
            .left
            .checked_sub(n as u64)
            .ok_or_else(|| self.too_big())?;
        Ok(n)
    }
}

/// What a file that is not a regular one is, for [`read_limited`]'s message.
fn file_kind(t: &std::fs::FileType) -> crate::text::Tr {
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt as _;
        if t.is_fifo() {
            return T.kind_fifo;
        }
        if t.is_char_device() {
            return T.kind_char;
        }
        if t.is_block_device() {
            return T.kind_block;
        }
        if t.is_socket() {
            return T.kind_socket;
        }
    }
    if t.is_dir() { T.kind_dir } else { T.kind_other }
}

/// Text bytes as the readers parse them, decoded once: a UTF-8 byte-order mark is dropped,
/// UTF-16 with a byte-order mark (LE or BE) becomes UTF-8, and CRLF and lone CR (old Mac tools)
/// line endings become LF, so line numbers count lines as any editor shows them. Borrowed bytes
/// that need none of this stay borrowed; owned bytes (a file read whole) are decoded in place, so
/// a CRLF file is never held twice. Fails only on UTF-16 that does not decode (an odd byte count
/// or an unpaired surrogate), with the 1-based line of the fault.
pub fn decode_text<'a>(
    bytes: impl Into<std::borrow::Cow<'a, [u8]>>,
) -> Result<std::borrow::Cow<'a, [u8]>, (usize, Message)> {
    use std::borrow::Cow;
    let bytes = bytes.into();
    let utf16 = |be: bool| -> Result<Vec<u8>, (usize, Message)> {
        let body = &bytes[2..];
        let units = body.chunks(2).map(|c| match c {
            [a, b] if be => Ok(u16::from_be_bytes([*a, *b])),
            [a, b] => Ok(u16::from_le_bytes([*a, *b])),
            _ => Err(()),
        });
        let mut buf = Vec::with_capacity(body.len() / 2);
        for u in units {
            match u {
                Ok(u) => buf.push(u),
                Err(()) => {
                    let line = 1 + buf.iter().filter(|&&u| u == 0x0A).count();
                    return Err((line, T.utf16_odd.msg()));
                }
            }
        }
        let mut out = String::with_capacity(body.len() / 2);
        let mut line = 1;
        for c in char::decode_utf16(buf) {
            match c {
                Ok(c) => {
                    line += usize::from(c == '\n');
                    out.push(c);
                }
                Err(e) => {
                    let unit = format!("{:#06x}", e.unpaired_surrogate());
                    return Err((line, T.utf16_surrogate.msg().with("unit", unit)));
                }
            }
        }
        Ok(out.into_bytes())
    };
    let mut text: Cow<[u8]> = match &*bytes {
        [0xFF, 0xFE, ..] => Cow::Owned(utf16(false)?),
        [0xFE, 0xFF, ..] => Cow::Owned(utf16(true)?),
        [0xEF, 0xBB, 0xBF, ..] => match bytes {
            Cow::Borrowed(b) => Cow::Borrowed(&b[3..]),
            Cow::Owned(mut v) => {
                v.drain(..3);
                Cow::Owned(v)
            }
        },
        _ => bytes,
    };
    if !text.contains(&b'\r') {
        return Ok(text);
    }
    // CRLF and lone CR to LF in place: the text only shrinks, so the write index never passes
    // the read index.
    let buf = text.to_mut();
    let (mut read, mut write) = (0, 0);
    while read < buf.len() {
        let b = buf[read];
        read += 1;
        if b == b'\r' {
            buf[write] = b'\n';
            if buf.get(read) == Some(&b'\n') {
                read += 1;
            }
        } else {
            buf[write] = b;
        }
        write += 1;
    }
    buf.truncate(write);
    Ok(text)
}

/// [`decode_text`] for a mocap reader: a failure is a [`MocapError::Parse`] of `path`.
pub(crate) fn decode<'a>(
    bytes: impl Into<std::borrow::Cow<'a, [u8]>>,
    path: &Path,
) -> Result<std::borrow::Cow<'a, [u8]>, MocapError> {
    decode_text(bytes).map_err(|(line, message)| MocapError::parse(path, line, message))
}

/// Checks what every reader guarantees of a skeleton it returns: joint and channel counts within
/// [`limits`], unique joint names (FK output, CSV rows and `--target NAME` look joints up by name)
/// and End Site names that are no joint's name, and a rest pose whose positions are finite
/// (offsets near the f32 limit can add up to infinity).
pub(crate) fn check_skeleton(
    skel: &Skeleton,
    lines: &SkeletonLines,
    path: &Path,
) -> Result<(), MocapError> {
    let jl = |j: usize| lines.joint_name.get(j).copied().unwrap_or(1);
    let ol = |j: usize| lines.joint_offset.get(j).copied().unwrap_or(1);
    let el = |e: usize| lines.end_offset.get(e).copied().unwrap_or(1);
    if skel.joints.len() > limits::MAX_JOINTS {
        return Err(MocapError::parse(
            path,
            jl(limits::MAX_JOINTS),
            T.joint_limit
                .msg()
                .with("max", limits::MAX_JOINTS)
                .with("n", skel.joints.len()),
        ));
    }
    let mut channels = 0;
    for (j, joint) in skel.joints.iter().enumerate() {
        channels += joint.channels.len();
        if channels > limits::MAX_CHANNELS {
            return Err(MocapError::parse(
                path,
                jl(j),
                T.channel_limit
                    .msg()
                    .with("max", limits::MAX_CHANNELS)
                    .with("joint", &joint.name),
            ));
        }
    }
    let long = |name: &str| name.len() > limits::MAX_NAME_BYTES;
    let name_limit = |name: &str| {
        let start: String = name.chars().take(32).collect();
        T.name_limit
            .msg()
            .with("max", limits::MAX_NAME_BYTES)
            .with("n", name.len())
            .with("start", start)
    };
    if let Some(j) = skel.joints.iter().position(|j| long(&j.name)) {
        return Err(MocapError::parse(
            path,
            jl(j),
            name_limit(&skel.joints[j].name),
        ));
    }
    if let Some(e) = skel.end_sites.iter().position(|e| long(&e.name)) {
        return Err(MocapError::parse(
            path,
            el(e),
            name_limit(&skel.end_sites[e].name),
        ));
    }
    let mut first: std::collections::HashMap<&str, usize> = std::collections::HashMap::new();
    for (j, joint) in skel.joints.iter().enumerate() {
        if let Some(&k) = first.get(joint.name.as_str()) {
            return Err(MocapError::parse(
                path,
                jl(j),
                T.name_twice
                    .msg()
                    .with("name", &joint.name)
                    .with("first", jl(k)),
            ));
        }
        first.insert(&joint.name, j);
    }
    for (e, end) in skel.end_sites.iter().enumerate() {
        if let Some(&k) = first.get(end.name.as_str()) {
            return Err(MocapError::parse(
                path,
                el(e),
                T.end_site_name
                    .msg()
                    .with("name", &end.name)
                    .with("line", jl(k)),
            ));
        }
    }
    let rest = skel.rest_positions();
    if let Some(i) = rest.iter().position(|p| !p.is_finite()) {
        let (line, point) = if i < skel.joints.len() {
            (
                ol(i),
                T.joint_named.msg().with("name", &skel.joints[i].name),
            )
        } else {
            let e = i - skel.joints.len();
            (
                el(e),
                T.end_site_named.msg().with("name", &skel.end_sites[e].name),
            )
        };
        return Err(MocapError::parse(
            path,
            line,
            T.rest_not_finite
                .msg()
                .with_msg("point", point)
                .with("at", rest[i]),
        ));
    }
    Ok(())
}

/// Where a reader found each joint and End Site, for [`check_skeleton`]'s messages.
#[derive(Default)]
pub(crate) struct SkeletonLines {
    /// Per joint, the line of its name.
    pub joint_name: Vec<usize>,
    /// Per joint, the line its offset came from.
    pub joint_offset: Vec<usize>,
    /// Per End Site, the line its offset came from.
    pub end_offset: Vec<usize>,
}

/// Forward kinematics of every frame in f32, as `kaiten fk` and the viewer compute it: the first
/// frame whose world positions are not all finite (values near the f32 limit), with the name of
/// the first such joint or End Site, or `None`.
pub(crate) fn first_non_finite(skel: &Skeleton, clip: &Clip) -> Option<(usize, Message)> {
    let n = skel.joints.len();
    let mut pos = vec![glam::Vec3::ZERO; n];
    let mut rot = vec![glam::Quat::IDENTITY; n];
    for f in 0..clip.frame_count() {
        let pose = clip.pose(f);
        for (j, joint) in skel.joints.iter().enumerate() {
            let (t, r) = (pose.translations[j], pose.rotations[j]);
            (pos[j], rot[j]) = match joint.parent {
                Some(p) => (pos[p] + rot[p] * t, rot[p] * r),
                None => (t, r),
            };
            if !pos[j].is_finite() || !rot[j].is_finite() {
                return Some((f, T.joint_named.msg().with("name", &joint.name)));
            }
        }
        for e in &skel.end_sites {
            if !(pos[e.parent] + rot[e.parent] * e.offset).is_finite() {
                return Some((f, T.end_site_named.msg().with("name", &e.name)));
            }
        }
    }
    None
}

/// "expected {what}, found {found}": the shape of most of the readers' messages.
pub(crate) fn expected(what: impl Into<Message>, found: impl Into<Message>) -> Message {
    T.expected_found
        .msg()
        .with_msg("what", what.into())
        .with_msg("found", found.into())
}

/// [`expected`] a phrase, found a token of the file ([`show_token`]).
pub(crate) fn expected_token(what: impl Into<Message>, tok: &[u8]) -> Message {
    T.expected_found
        .msg()
        .with_msg("what", what.into())
        .with("found", show_token(tok))
}

/// A keyword of the file's format, as messages quote it.
pub(crate) fn quoted(word: &str) -> Message {
    T.quoted.msg().with("word", word)
}

/// Shows a token in an error message: printable ASCII as is (cut to 40 bytes), anything else as
/// escapes, so binary garbage never floods a terminal.
pub(crate) fn show_token(tok: &[u8]) -> String {
    let cut = &tok[..tok.len().min(40)];
    let mut s: String = cut.escape_ascii().to_string();
    if tok.len() > cut.len() {
        s.push('…');
    }
    format!("`{s}`")
}

/// Splits bytes into whitespace-separated tokens, tracking 1-based line numbers. Lines end at
/// `\n`; `\r` is plain whitespace, so CRLF, LF and mixed endings read alike.
#[derive(Clone)]
pub(crate) struct Lexer<'a> {
    bytes: &'a [u8],
    pos: usize,
    line: usize,
}

impl<'a> Lexer<'a> {
    /// A lexer at the start of `bytes`.
    pub(crate) fn new(bytes: &'a [u8]) -> Self {
        Lexer {
            bytes,
            pos: 0,
            line: 1,
        }
    }

    /// The next token and its line, or `None` at the end.
    pub(crate) fn next_token(&mut self) -> Option<(&'a [u8], usize)> {
        while let Some(&b) = self.bytes.get(self.pos) {
            if b == b'\n' {
                self.line += 1;
            } else if !b.is_ascii_whitespace() {
                break;
            }
            self.pos += 1;
        }
        let start = self.pos;
        while self.pos < self.bytes.len() && !self.bytes[self.pos].is_ascii_whitespace() {
            self.pos += 1;
        }
        (self.pos > start).then(|| (&self.bytes[start..self.pos], self.line))
    }

    /// The current line number (of the last token read, or of the end).
    pub(crate) fn line(&self) -> usize {
        self.line
    }

    /// The rest of the current line (without its `\n`), and moves to the start of the next line.
    pub(crate) fn rest_of_line(&mut self) -> &'a [u8] {
        let start = self.pos;
        let end = self.bytes[start..]
            .iter()
            .position(|&b| b == b'\n')
            .map_or(self.bytes.len(), |i| start + i);
        self.pos = (end + 1).min(self.bytes.len());
        if end < self.bytes.len() {
            self.line += 1;
        }
        &self.bytes[start..end]
    }

    /// The bytes not yet read.
    pub(crate) fn rest(&self) -> &'a [u8] {
        &self.bytes[self.pos..]
    }

    /// True when only whitespace is left.
    pub(crate) fn at_end(&self) -> bool {
        self.bytes[self.pos..].iter().all(u8::is_ascii_whitespace)
    }
}

/// Parses a number from a token (decimal, scientific notation, `-0`) as f64, so that rotations
/// built from it lose nothing to f32 rounding. `None` unless it is finite as an f32 too.
///
/// Plain decimals (what mocap files hold) take Clinger's fast path: at most 15 digits make an
/// exact integer mantissa and 10^k (k ≤ 22) is exact, so one correctly rounded division gives
/// the same bits as `str::parse`; anything else (exponents, long digit strings) goes to it.
pub(crate) fn parse_number(tok: &[u8]) -> Option<f64> {
    simple_decimal(tok).or_else(|| {
        let s = std::str::from_utf8(tok).ok()?;
        s.parse::<f64>().ok().filter(|v| (*v as f32).is_finite())
    })
}

/// Exact powers of ten for the fast path.
const POW10: [f64; 23] = [
    1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16,
    1e17, 1e18, 1e19, 1e20, 1e21, 1e22,
];

/// `[+-]digits[.digits]` with 1 to 15 digits in all, else `None`.
fn simple_decimal(tok: &[u8]) -> Option<f64> {
    match decimal_prefix(tok) {
        (Some(v), n) if n == tok.len() => Some(v),
        _ => None,
    }
}

/// The fast path's scan: the value of the `[+-]digits[.digits]` that `text` starts with (1 to
/// 15 digits in all, else `None`) and where the scan stopped (the first byte that is none of
/// these, or the 16th digit).
#[inline]
fn decimal_prefix(text: &[u8]) -> (Option<f64>, usize) {
    let negative = text.first() == Some(&b'-');
    let mut i = usize::from(negative || text.first() == Some(&b'+'));
    let (mut mantissa, mut digits, mut fraction, mut dot) = (0u64, 0usize, 0usize, false);
    while let Some(&b) = text.get(i) {
        let d = b.wrapping_sub(b'0');
        if d < 10 {
            if digits == 15 {
                return (None, i);
            }
            mantissa = mantissa * 10 + u64::from(d);
            digits += 1;
            fraction += usize::from(dot);
        } else if b == b'.' && !dot {
            dot = true;
        } else {
            break;
        }
        i += 1;
    }
    if digits == 0 {
        return (None, i);
    }
    let v = mantissa as f64 / POW10[fraction];
    (Some(if negative { -v } else { v }), i)
}

/// The number whose token starts at `text[*i]`, as the f32 a clip keeps ([`parse_number`]
/// rounded), moving `*i` to the token's end (the next ASCII whitespace or the end of `text`);
/// `None` if the token is no number. The BVH frames' parser: one scan finds the token's end
/// and, for plain decimals, its value.
#[inline]
pub(crate) fn number_at(text: &[u8], i: &mut usize) -> Option<f32> {
    let start = *i;
    let (fast, n) = decimal_prefix(&text[start..]);
    let stop = start + n;
    if let Some(v) = fast
        && text.get(stop).is_none_or(u8::is_ascii_whitespace)
    {
        *i = stop;
        return Some(v as f32);
    }
    *i = text[stop..]
        .iter()
        .position(u8::is_ascii_whitespace)
        .map_or(text.len(), |k| stop + k);
    parse_number(&text[start..*i]).map(|v| v as f32)
}

#[cfg(test)]
mod tests {
    use super::parse_number;
    use rand::rngs::StdRng;
    use rand::{RngExt, SeedableRng};

    /// The fast path gives the same bits as the standard library on random decimals.
    #[test]
    fn fast_path_matches_std_parse() {
        let mut rng = StdRng::seed_from_u64(7);
        for _ in 0..20_000 {
            let int_digits = rng.random_range(0..8);
            let int: u64 = rng.random_range(0..10u64.pow(int_digits));
            let frac_digits = rng.random_range(0..9);
            let frac: u64 = rng.random_range(0..10u64.pow(frac_digits));
            let sign = if rng.random() { "-" } else { "" };
            let text = if frac_digits == 0 {
                format!("{sign}{int}")
            } else {
                format!("{sign}{int}.{frac:0width$}", width = frac_digits as usize)
            };
            let want: f64 = text.parse().unwrap_or_else(|e| panic!("{text}: {e}"));
            let got = parse_number(text.as_bytes()).unwrap_or_else(|| panic!("{text}"));
            assert_eq!(got.to_bits(), want.to_bits(), "{text}");
        }
        for odd in [
            "-0",
            ".5",
            "5.",
            "+1.25",
            "1e3",
            "5.1072e-06",
            "0.0000000000000000001",
        ] {
            let want: f64 = odd.parse().unwrap_or_else(|e| panic!("{odd}: {e}"));
            assert_eq!(
                parse_number(odd.as_bytes()).map(f64::to_bits),
                Some(want.to_bits()),
                "{odd}"
            );
        }
        for bad in ["", "-", ".", "1.2.3", "1-2", "inf", "nan", "1e39", "--1"] {
            assert_eq!(parse_number(bad.as_bytes()), None, "{bad}");
        }
    }
}
