//! Triangle meshes as plain arrays, loaded from Wavefront OBJ with `tobj`.
//!
//! Every mesh the viewer draws goes through [`MeshData`]: the bundled bunny, a user's `--mesh`
//! file, and the procedural shapes of the renderers. Loaded meshes are centred and scaled to a unit
//! bounding sphere ([`MeshData::normalized`]) so that any OBJ, whatever its units, sits where the
//! demos expect the bunny.

use crate::text::Message;
use std::path::Path;

crate::text::table! {
    /// The OBJ reader's messages.
    pub TEXT: Strings {
        read: "{path}: cannot read: {message}", "{path}: 読み込めません: {message}";
        at_line: "{path}:{line}: {message}", "{path} の {line} 行目: {message}";
        at_file: "{path}: {message}", "{path}: {message}";
        triangle_limit: "expected at most {max} triangles (the triangle limit; polygons count as their fans), found more by this line",
            "三角形は {max} 個まで (三角形数の上限。多角形は扇形に分けた数) ですが、この行で超えました";
        vertex_w: "a finite vertex weight w", "有限の頂点の重み w";
        empty: "{path}: no triangles (an OBJ needs `v` and `f` lines)",
            "{path}: 三角形がありません (OBJ には `v` と `f` の行が必要です)";
        not_text: "expected UTF-8 or UTF-16 text, found bytes that are neither",
            "UTF-8 または UTF-16 のテキストが必要ですが、どちらでもないバイト列でした";
        bad_index: "expected {kind} indices from 1 to {total} (or -1 to -{seen} counting back), found `{x}` in `{corner}`",
            "{kind} の番号は 1 〜 {total} (後ろから数えて -1 〜 -{seen}) でなければなりませんが、`{corner}` に `{x}` がありました";
        expected_found: "expected {what}, found `{token}`", "{what}が必要ですが、`{token}` でした";
        vertex_range: "vertex coordinates within ±1e18", "±1e18 以内の頂点座標";
        finite_normal: "finite normal components", "有限の法線成分";
        tobj: "{tobj}", "OBJ として読めません ({tobj})";
        overdraw: "its {triangles} triangles cover {area} times the largest face of its bounding box (the overdraw limit is {max}): every frame would shade each pixel it covers that many times",
            "{triangles} 個の三角形の面積の合計がバウンディングボックスの最大の面の {area} 倍です (重ね描きの上限は {max})。毎フレーム、覆う画素をそれだけの回数描くことになります";
    }
}

/// The Stanford bunny shipped with kaiten (see `assets/ATTRIBUTION.md`), compiled into the binary
/// so nothing is read at run time.
pub const BUNNY_OBJ: &str = include_str!("../assets/bunny.obj");

/// A triangle mesh with one normal per vertex.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MeshData {
    /// Vertex positions.
    pub positions: Vec<[f32; 3]>,
    /// Unit vertex normals, one per position.
    pub normals: Vec<[f32; 3]>,
    /// Three indices per triangle, counter-clockwise seen from outside.
    pub indices: Vec<u32>,
}

/// Why an OBJ file could not be used; the message names the file and, where known, the line.
/// [`MeshError::message`] says it in either language (the window's); `Display` is its English
/// (the CLI's).
#[derive(Debug, PartialEq)]
pub enum MeshError {
    /// The file could not be read.
    Read {
        /// The file.
        path: String,
        /// The operating system's reason.
        message: Message,
    },
    /// The OBJ text is malformed.
    Parse {
        /// The file.
        path: String,
        /// 1-based line of the first offending record; 0 when no line can be blamed, and then
        /// the message names the file alone.
        line: usize,
        /// What is wrong.
        message: Message,
    },
    /// The file parsed but holds no triangles.
    Empty {
        /// The file.
        path: String,
    },
}

impl MeshError {
    /// The whole message: the file, the line where known, and what went wrong.
    pub fn message(&self) -> Message {
        match self {
            MeshError::Read { path, message } => TEXT
                .read
                .msg()
                .with("path", path)
                .with_msg("message", message.clone()),
            MeshError::Parse {
                path,
                line: 0,
                message,
            } => TEXT
                .at_file
                .msg()
                .with("path", path)
                .with_msg("message", message.clone()),
            MeshError::Parse {
                path,
                line,
                message,
            } => TEXT
                .at_line
                .msg()
                .with("path", path)
                .with("line", line)
                .with_msg("message", message.clone()),
            MeshError::Empty { path } => TEXT.empty.msg().with("path", path),
        }
    }
}

crate::text::error!(MeshError);

/// Reads and parses an OBJ file; see [`parse_obj`]. The read is the mocap readers' own
/// ([`crate::mocap::read_limited`]): a regular file of at most
/// [`crate::mocap::limits::MAX_FILE_BYTES`], UTF-8 (a byte-order mark is dropped) or UTF-16 with a
/// byte-order mark, any line endings ([`crate::mocap::decode_text`]).
pub fn load_obj(path: &Path) -> Result<MeshData, MeshError> {
    load_obj_unscaled(path).map(MeshData::normalized)
}

/// [`load_obj`] in the file's own coordinates, not normalised: for a mesh that must stay where
/// it was modelled (round a skeleton's rest pose, `kaiten skin --mesh`).
pub fn load_obj_unscaled(path: &Path) -> Result<MeshData, MeshError> {
    let name = path.display().to_string();
    let bytes =
        crate::mocap::read_limited(path, crate::mocap::limits::MAX_FILE_BYTES).map_err(|e| {
            MeshError::Read {
                path: name.clone(),
                message: crate::mocap::io_reason(&e),
            }
        })?;
    decode_obj(&bytes, &name).and_then(|text| parse_obj_unscaled(&text, &name))
}

/// Parses the bytes of an OBJ file: UTF-8 (a byte-order mark is dropped) or UTF-16 with a
/// byte-order mark, any line endings ([`crate::mocap::decode_text`]); then as [`parse_obj`].
pub fn parse_obj_bytes(bytes: &[u8], name: &str) -> Result<MeshData, MeshError> {
    decode_obj(bytes, name).and_then(|text| parse_obj(&text, name))
}

/// The text of an OBJ file's bytes (see [`parse_obj_bytes`]).
fn decode_obj(bytes: &[u8], name: &str) -> Result<String, MeshError> {
    let parse_err = |line: usize, message: Message| MeshError::Parse {
        path: name.to_string(),
        line,
        message,
    };
    let bytes = crate::mocap::decode_text(bytes).map_err(|(line, m)| parse_err(line, m))?;
    let text = std::str::from_utf8(&bytes).map_err(|e| {
        let line = 1 + bytes[..e.valid_up_to()]
            .iter()
            .filter(|&&b| b == b'\n')
            .count();
        parse_err(line, TEXT.not_text.msg())
    })?;
    Ok(text.to_string())
}

/// The first face whose `v/vt/vn` indices cannot refer to a record of the file: 0, a positive
/// index past the file's count of that record, or a negative (relative) one reaching before the
/// first. Checked before tobj sees the file, whose relative-index arithmetic overflows on them.
fn bad_face_index(text: &str) -> Option<(usize, Message)> {
    const KINDS: [&str; 3] = ["v", "vt", "vn"];
    let mut total = [0usize; 3];
    for line in text.lines() {
        if let Some(k) = line
            .split_whitespace()
            .next()
            .and_then(|t| KINDS.iter().position(|&kind| kind == t))
        {
            total[k] += 1;
        }
    }
    let mut seen = [0usize; 3];
    for (i, line) in text.lines().enumerate() {
        let mut words = line.split_whitespace();
        let tag = words.next().unwrap_or("");
        if let Some(k) = KINDS.iter().position(|&kind| kind == tag) {
            seen[k] += 1;
            continue;
        }
        if tag != "f" {
            continue;
        }
        for corner in words {
            for (k, part) in corner.split('/').enumerate().take(3) {
                let Ok(x) = part.parse::<i64>() else {
                    continue; // empty (`v//vn`) or not a number: tobj's parse error
                };
                let ok = match x {
                    0 => false,
                    x if x > 0 => x.unsigned_abs() as usize <= total[k],
                    x => x.unsigned_abs() as usize <= seen[k],
                };
                if !ok {
                    return Some((
                        i + 1,
                        TEXT.bad_index
                            .msg()
                            .with("kind", KINDS[k])
                            .with("total", total[k])
                            .with("seen", seen[k])
                            .with("x", x)
                            .with("corner", corner),
                    ));
                }
            }
        }
    }
    None
}

/// Largest vertex coordinate magnitude accepted: squares of three such values still add up to a
/// finite f32, so centring, the bounding sphere and normals stay finite.
pub const MAX_COORDINATE: f32 = 1e18;

/// The first `v` or `vn` line of `text` holding a coordinate that is not finite or (for `v`)
/// beyond [`MAX_COORDINATE`], with that token.
fn bad_coordinate(text: &str) -> Option<(usize, String, crate::text::Tr)> {
    for (i, line) in text.lines().enumerate() {
        let mut words = line.split_whitespace();
        let (limit, what) = match words.next() {
            Some("v") => (MAX_COORDINATE, TEXT.vertex_range),
            Some("vn") => (f32::MAX, TEXT.finite_normal),
            _ => continue,
        };
        // A `v` line may carry a weight w after x, y and z; it must be finite too.
        for (k, w) in words.take(4).enumerate() {
            let (limit, what) = if k == 3 {
                (f32::MAX, TEXT.vertex_w)
            } else {
                (limit, what)
            };
            if w.parse::<f32>()
                .is_ok_and(|x| !x.is_finite() || x.abs() > limit)
            {
                return Some((i + 1, w.chars().take(40).collect(), what));
            }
        }
    }
    None
}

/// Most triangles an OBJ may hold once its polygons are split into fans (1,000,000; the bunny
/// has 69,451): the reader keeps about 200 bytes a triangle while it builds the mesh, and
/// every frame draws each one.
pub const MAX_TRIANGLES: usize = 1_000_000;

/// Most overdraw a mesh may have: the summed area of its triangles over the largest face of its
/// bounding box ([`MeshData::overdraw`]). Drawn fitted to the view, a mesh costs the
/// rasteriser about that many fragments for each pixel it covers, every frame: the render
/// cost is triangles × covered pixels, and this bounds it by the pixels of the view. Closed
/// scans have about 2 (the shipped bunny 2.29, the full Stanford scan 2.38); 375,000 copies of
/// one triangle, 187,500, took 41 s a frame on the software renderer (docs/robustness.md).
pub const MAX_OVERDRAW: f64 = 32.0;

impl MeshData {
    /// The summed area of the triangles over the largest face of the bounding box: about how
    /// many times the rasteriser shades each pixel the mesh covers (each triangle at most once
    /// where it faces the view, a closed surface about twice). 0 for a mesh without area.
    pub fn overdraw(&self) -> f64 {
        let p = |i: u32| {
            let [x, y, z] = self.positions[i as usize];
            glam::DVec3::new(f64::from(x), f64::from(y), f64::from(z))
        };
        let (mut lo, mut hi) = (glam::DVec3::INFINITY, glam::DVec3::NEG_INFINITY);
        for &i in &self.indices {
            lo = lo.min(p(i));
            hi = hi.max(p(i));
        }
        let area: f64 = self
            .indices
            .chunks_exact(3)
            .map(|t| 0.5 * (p(t[1]) - p(t[0])).cross(p(t[2]) - p(t[0])).length())
            .sum();
        let e = hi - lo;
        let face = (e.x * e.y).max(e.y * e.z).max(e.z * e.x);
        if face > 0.0 && area.is_finite() {
            area / face
        } else {
            0.0
        }
    }
}

/// The first line at which the triangles of `text`'s faces (a polygon of n corners is n − 2)
/// pass [`MAX_TRIANGLES`]; counted before any is built.
fn too_many_triangles(text: &str) -> Option<usize> {
    let mut triangles = 0usize;
    for (i, line) in text.lines().enumerate() {
        let mut words = line.split_whitespace();
        if words.next() == Some("f") {
            triangles += words.count().saturating_sub(2);
            if triangles > MAX_TRIANGLES {
                return Some(i + 1);
            }
        }
    }
    None
}

/// Parses OBJ text (all objects merged, polygons triangulated, materials ignored), computes
/// normals where the file has none, and normalises the result to a unit bounding sphere.
/// `name` is only used in error messages.
///
/// A leading byte-order mark is dropped and CRLF or CR line endings read as LF.
pub fn parse_obj(text: &str, name: &str) -> Result<MeshData, MeshError> {
    parse_obj_unscaled(text, name).map(MeshData::normalized)
}

/// [`parse_obj`] without the normalisation.
fn parse_obj_unscaled(text: &str, name: &str) -> Result<MeshData, MeshError> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let normalised;
    let text = if text.contains('\r') {
        normalised = text.replace("\r\n", "\n").replace('\r', "\n");
        normalised.as_str()
    } else {
        text
    };
    if let Some(line) = too_many_triangles(text) {
        return Err(MeshError::Parse {
            path: name.to_string(),
            line,
            message: TEXT.triangle_limit.msg().with("max", MAX_TRIANGLES),
        });
    }
    if let Some((line, message)) = bad_face_index(text) {
        return Err(MeshError::Parse {
            path: name.to_string(),
            line,
            message,
        });
    }
    if let Some((line, token, what)) = bad_coordinate(text) {
        return Err(MeshError::Parse {
            path: name.to_string(),
            line,
            message: TEXT
                .expected_found
                .msg()
                .with_msg("what", what.msg())
                .with("token", token),
        });
    }
    let options = tobj::LoadOptions {
        single_index: true,
        triangulate: true,
        ..Default::default()
    };
    let mut reader = std::io::BufReader::new(text.as_bytes());
    let (models, _materials) =
        tobj::load_obj_buf(&mut reader, &options, |_| Ok(Default::default())).map_err(|err| {
            MeshError::Parse {
                path: name.to_string(),
                line: locate_error(text, err),
                message: TEXT.tobj.msg().with("tobj", err),
            }
        })?;

    let mut mesh = MeshData::default();
    let mut all_have_normals = true;
    for model in &models {
        let m = &model.mesh;
        let base = mesh.positions.len() as u32;
        mesh.positions
            .extend(m.positions.chunks_exact(3).map(|p| [p[0], p[1], p[2]]));
        all_have_normals &= m.normals.len() == m.positions.len();
        mesh.normals
            .extend(m.normals.chunks_exact(3).map(|n| [n[0], n[1], n[2]]));
        mesh.indices.extend(m.indices.iter().map(|i| i + base));
    }
    if mesh.indices.is_empty() {
        return Err(MeshError::Empty {
            path: name.to_string(),
        });
    }
    let overdraw = mesh.overdraw();
    if overdraw > MAX_OVERDRAW {
        return Err(MeshError::Parse {
            path: name.to_string(),
            line: 0,
            message: TEXT
                .overdraw
                .msg()
                .with("triangles", mesh.indices.len() / 3)
                .with("area", format!("{overdraw:.1}"))
                .with("max", MAX_OVERDRAW),
        });
    }
    if !all_have_normals {
        mesh.compute_normals();
    }
    Ok(mesh)
}

/// Finds the 1-based line that made tobj fail (tobj reports only the kind of error), so the
/// message can point the user at it. Returns 0 when no line can be blamed.
fn locate_error(text: &str, err: tobj::LoadError) -> usize {
    use tobj::LoadError as E;
    let parses = |fields: &[&str], n: usize| {
        fields.len() >= n && fields.iter().take(4).all(|f| f.parse::<f32>().is_ok())
    };
    // Counts of `v`, `vt` and `vn` records so far: what a face's index parts may refer to.
    let mut counts = [0usize; 3];
    let out_of_range = |part: &str, count: usize| match part.parse::<i64>() {
        Ok(k) if k > 0 => k as usize > count,
        Ok(k) if k < 0 => k.unsigned_abs() as usize > count,
        _ => true,
    };
    for (i, line) in text.lines().enumerate() {
        let mut words = line.split_whitespace();
        let tag = words.next().unwrap_or("");
        let fields: Vec<&str> = words.collect();
        let bad = match (tag, err) {
            ("v", E::PositionParseError) => !parses(&fields, 3),
            ("vn", E::NormalParseError) => !parses(&fields, 3),
            ("vt", E::TexcoordParseError) => !parses(&fields, 1),
            ("f", E::FaceParseError | E::InvalidPolygon | E::FaceVertexOutOfBounds) => {
                fields.len() < 3
                    || fields.iter().any(|f| {
                        let parts: Vec<&str> = f.split('/').collect();
                        parts.len() > 3
                            || out_of_range(parts[0], counts[0])
                            || parts[1..]
                                .iter()
                                .any(|p| !p.is_empty() && p.parse::<i64>().is_err())
                    })
            }
            ("f", E::FaceTexCoordOutOfBounds | E::FaceNormalOutOfBounds) => {
                let k = if err == E::FaceTexCoordOutOfBounds {
                    1
                } else {
                    2
                };
                fields.iter().any(|f| {
                    f.split('/')
                        .nth(k)
                        .is_some_and(|p| !p.is_empty() && out_of_range(p, counts[k]))
                })
            }
            _ => false,
        };
        match tag {
            "v" => counts[0] += 1,
            "vt" => counts[1] += 1,
            "vn" => counts[2] += 1,
            _ => {}
        }
        if bad {
            return i + 1;
        }
    }
    0
}

impl MeshData {
    /// Replaces the normals by area-weighted vertex normals (the cross product of two edges is
    /// twice the triangle's area, so summing unnormalised cross products weights by area).
    /// A vertex used by no triangle, or only by degenerate ones, gets +Y.
    pub fn compute_normals(&mut self) {
        let mut sums = vec![glam::Vec3::ZERO; self.positions.len()];
        for tri in self.indices.chunks_exact(3) {
            let [a, b, c] =
                [tri[0], tri[1], tri[2]].map(|i| glam::Vec3::from(self.positions[i as usize]));
            let n = (b - a).cross(c - a);
            for &i in tri {
                sums[i as usize] += n;
            }
        }
        self.normals = sums
            .into_iter()
            .map(|n| n.try_normalize().unwrap_or(glam::Vec3::Y).to_array())
            .collect();
    }

    /// The mesh moved so its bounding-box centre is the origin and scaled so the farthest vertex
    /// is at distance 1. A mesh whose vertices all coincide is only moved.
    pub fn normalized(mut self) -> Self {
        let (lo, hi) = self.positions.iter().fold(
            (
                glam::Vec3::splat(f32::INFINITY),
                glam::Vec3::splat(f32::NEG_INFINITY),
            ),
            |(lo, hi), &p| (lo.min(p.into()), hi.max(p.into())),
        );
        let centre = lo * 0.5 + hi * 0.5;
        let radius = self
            .positions
            .iter()
            .map(|&p| (glam::Vec3::from(p) - centre).length())
            .fold(0.0f32, f32::max);
        let scale = if radius > 0.0 { 1.0 / radius } else { 1.0 };
        for p in &mut self.positions {
            *p = ((glam::Vec3::from(*p) - centre) * scale).to_array();
        }
        self
    }

    /// The bundled bunny, parsed and normalised.
    pub fn bunny() -> Self {
        // The bundled file is tested (tests/viewer/mesh.rs); failing here would be a build defect.
        parse_obj(BUNNY_OBJ, "assets/bunny.obj").expect("bundled assets/bunny.obj parses")
    }
}
