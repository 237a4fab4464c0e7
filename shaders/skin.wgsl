// GPU skinning (src/render/skin.rs): each vertex blended from four joints by linear blend
// skinning, dual quaternions, the talk's quaternion + expmap blend or Alexa's log-matrix
// blend, the same arithmetic as the f32 path (src/anim/skin/simd.rs), written into the vertex
// buffer the mesh pipeline draws (shaders/mesh.wgsl's VertexIn: position, normal); then each
// vertex's normal from the skinned triangles around it, as MeshData::compute_normals does.
// One row of workgroups (global_invocation_id.y) per pose of the mesh.

// A vertex of the bound mesh: its rest position and its packed influences.
struct SkinVertex {
    rest: vec4f,
    weights: vec4f,
    joints: vec4u,
    pivot: u32,
    center: u32,
    pad0: u32,
    pad1: u32,
}

// A joint as the methods read it: the rotation matrix's columns and the translation, the unit
// dual quaternion (x, y, z, w; its real half is the joint's rotation), the joint's rest centre,
// and the se(3) logarithm (omega, v) of its transform, taken on the CPU once per pose.
struct Joint {
    x: vec4f,
    y: vec4f,
    z: vec4f,
    t: vec4f,
    real: vec4f,
    dual: vec4f,
    rest: vec4f,
    omega: vec4f,
    v: vec4f,
}

struct Params {
    // Vertices of the mesh, and joints of each pose.
    count: u32,
    joints: u32,
    pad0: u32,
    pad1: u32,
}

@group(0) @binding(0) var<uniform> params: Params;
@group(0) @binding(1) var<storage, read> vertices: array<SkinVertex>;
// The poses' joints, `params.joints` a pose, one pose after another.
@group(0) @binding(2) var<storage, read> joints: array<Joint>;
// Per pose: 0 linear blend skinning, 1 dual quaternions, 2 the talk's blend, 3 Alexa's.
@group(0) @binding(3) var<storage, read> methods: array<u32>;
// The skinned vertices, `params.count` a pose: position (3 floats) then normal (3 floats).
@group(0) @binding(4) var<storage, read_write> out: array<f32>;
// Vertex i's triangles: corners[offsets[i]..offsets[i + 1]], the other two corners of each in
// winding order.
@group(0) @binding(5) var<storage, read> offsets: array<u32>;
@group(0) @binding(6) var<storage, read> corners: array<vec2u>;

// The index of joint k of vertex inf in the pose whose joints start at base. The methods read
// the fields they need from `joints` by it: copying a whole Joint (36 floats) costs a software
// rasteriser every load.
fn joint(base: u32, inf: SkinVertex, k: u32) -> u32 {
    return base + inf.joints[k];
}

fn lbs(p: vec3f, inf: SkinVertex, base: u32) -> vec3f {
    var x = vec3f(0.0);
    var y = vec3f(0.0);
    var z = vec3f(0.0);
    var t = vec3f(0.0);
    for (var k = 0u; k < 4u; k++) {
        let j = joint(base, inf, k);
        let w = inf.weights[k];
        x += joints[j].x.xyz * w;
        y += joints[j].y.xyz * w;
        z += joints[j].z.xyz * w;
        t += joints[j].t.xyz * w;
    }
    return x * p.x + y * p.y + z * p.z + t;
}

fn dqs(p: vec3f, inf: SkinVertex, base: u32) -> vec3f {
    let pivot = joints[joint(base, inf, inf.pivot)].real;
    var real = vec4f(0.0);
    var dual = vec4f(0.0);
    for (var k = 0u; k < 4u; k++) {
        let j = joint(base, inf, k);
        var w = inf.weights[k];
        if dot(joints[j].real, pivot) < 0.0 {
            w = -w;
        }
        real += joints[j].real * w;
        dual += joints[j].dual * w;
    }
    let inv = inverseSqrt(dot(real, real));
    let r = real * inv;
    let d = dual * inv;
    let rotated = p + 2.0 * cross(r.xyz, cross(r.xyz, p) + r.w * p);
    return rotated + 2.0 * (r.w * d.xyz - d.w * r.xyz + cross(r.xyz, d.xyz));
}

// The Hamilton product of two quaternions (x, y, z, w).
fn qmul(a: vec4f, b: vec4f) -> vec4f {
    return vec4f(
        a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
        a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
        a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w,
        a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
    );
}

// A unit quaternion applied to p.
fn rotate(q: vec4f, p: vec3f) -> vec3f {
    return p + 2.0 * cross(q.xyz, cross(q.xyz, p) + q.w * p);
}

// The talk's half-angle log of +-q on the canonical hemisphere (w >= 0).
fn log_canonical(q_in: vec4f) -> vec3f {
    var q = q_in;
    if q.w < 0.0 {
        q = -q;
    }
    let s = length(q.xyz);
    var scale = 1.0 + s * s / 6.0;
    if s >= 1e-4 {
        scale = atan2(s, q.w) / s;
    }
    return q.xyz * scale;
}

// exp of a half-angle vector: (v/|v| sin|v|, cos|v|).
fn exp_half(v: vec3f) -> vec4f {
    let t = length(v);
    var s = 1.0 - t * t / 6.0;
    if t >= 1e-4 {
        s = sin(t) / t;
    }
    return vec4f(v * s, cos(t));
}

fn qexp(p: vec3f, inf: SkinVertex, base: u32) -> vec3f {
    let q1 = joints[joint(base, inf, inf.pivot)].real;
    let q1c = vec4f(-q1.xyz, q1.w);
    let c = joints[joint(base, inf, inf.center)].rest.xyz;
    var v = vec3f(0.0);
    var moved = vec3f(0.0);
    for (var k = 0u; k < 4u; k++) {
        let w = inf.weights[k];
        if w == 0.0 {
            continue;
        }
        let j = joint(base, inf, k);
        v += log_canonical(qmul(q1c, joints[j].real)) * w;
        moved += (joints[j].x.xyz * c.x + joints[j].y.xyz * c.y + joints[j].z.xyz * c.z + joints[j].t.xyz) * w;
    }
    let r = qmul(q1, exp_half(v));
    return moved + rotate(r, p - c);
}

fn alexa(p: vec3f, inf: SkinVertex, base: u32) -> vec3f {
    var omega = vec3f(0.0);
    var v = vec3f(0.0);
    for (var k = 0u; k < 4u; k++) {
        let j = joint(base, inf, k);
        let w = inf.weights[k];
        omega += joints[j].omega.xyz * w;
        v += joints[j].v.xyz * w;
    }
    let t = length(omega);
    let t2 = t * t;
    // sin(t/2)/t and (t - sin t)/t^3 by series where they cancel or divide by ~0 in f32.
    var s = 0.5 - t2 / 48.0;
    var a = 0.5 - t2 / 24.0;
    if t >= 1e-3 {
        s = sin(0.5 * t) / t;
        a = 2.0 * s * s;
    }
    var b = 1.0 / 6.0 - t2 / 120.0 + t2 * t2 / 5040.0 - t2 * t2 * t2 / 362880.0;
    if t >= 0.5 {
        b = (t - sin(t)) / (t2 * t);
    }
    let q = vec4f(omega * s, cos(0.5 * t));
    let wv = cross(omega, v);
    return rotate(q, p) + v + wv * a + cross(omega, wv) * b;
}

@compute @workgroup_size(64)
fn skin(@builtin(global_invocation_id) id: vec3u) {
    let i = id.x;
    if i >= params.count {
        return;
    }
    let inf = vertices[i];
    let p = inf.rest.xyz;
    let base = id.y * params.joints;
    var moved: vec3f;
    switch methods[id.y] {
        case 0u: {
            moved = lbs(p, inf, base);
        }
        case 1u: {
            moved = dqs(p, inf, base);
        }
        case 2u: {
            moved = qexp(p, inf, base);
        }
        default: {
            moved = alexa(p, inf, base);
        }
    }
    let o = (id.y * params.count + i) * 6u;
    out[o] = moved.x;
    out[o + 1u] = moved.y;
    out[o + 2u] = moved.z;
}

// Skinned vertex i of the pose whose vertices start at first.
fn position(first: u32, i: u32) -> vec3f {
    let o = (first + i) * 6u;
    return vec3f(out[o], out[o + 1u], out[o + 2u]);
}

@compute @workgroup_size(64)
fn normals(@builtin(global_invocation_id) id: vec3u) {
    let i = id.x;
    if i >= params.count {
        return;
    }
    let first = id.y * params.count;
    let p = position(first, i);
    var sum = vec3f(0.0);
    for (var k = offsets[i]; k < offsets[i + 1u]; k++) {
        let c = corners[k];
        sum += cross(position(first, c.x) - p, position(first, c.y) - p);
    }
    // Unit, or +Y where the triangles have no area (as glam's try_normalize falls back).
    let len = length(sum);
    var n = vec3f(0.0, 1.0, 0.0);
    if len > 0.0 {
        n = sum / len;
    }
    let o = (first + i) * 6u + 3u;
    out[o] = n.x;
    out[o + 1u] = n.y;
    out[o + 2u] = n.z;
}
