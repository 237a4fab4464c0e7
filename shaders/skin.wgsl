// GPU skinning (src/render/skin.rs): each vertex blended from four joints by linear blend
// skinning or dual quaternions, the same arithmetic as the f32 path (src/anim/skin/simd.rs).

struct Influence {
    weights: vec4f,
    joints: vec4u,
    pivot: u32,
    center: u32,
}

// A joint as both methods read it: the rotation matrix's columns and the translation, and the
// unit dual quaternion (x, y, z, w).
struct Joint {
    x: vec4f,
    y: vec4f,
    z: vec4f,
    t: vec4f,
    real: vec4f,
    dual: vec4f,
}

struct Params {
    count: u32,
    // 0: linear blend skinning, 1: dual quaternions.
    method: u32,
    // Invocations per row of the dispatch grid (a mesh may need more than 65,535 workgroups).
    row: u32,
    pad: u32,
}

@group(0) @binding(0) var<uniform> params: Params;
@group(0) @binding(1) var<storage, read> rest: array<vec4f>;
@group(0) @binding(2) var<storage, read> influences: array<Influence>;
@group(0) @binding(3) var<storage, read> joints: array<Joint>;
@group(0) @binding(4) var<storage, read_write> skinned: array<vec4f>;

fn lbs(p: vec3f, inf: Influence) -> vec3f {
    var x = vec3f(0.0);
    var y = vec3f(0.0);
    var z = vec3f(0.0);
    var t = vec3f(0.0);
    for (var k = 0u; k < 4u; k++) {
        let j = joints[inf.joints[k]];
        let w = inf.weights[k];
        x += j.x.xyz * w;
        y += j.y.xyz * w;
        z += j.z.xyz * w;
        t += j.t.xyz * w;
    }
    return x * p.x + y * p.y + z * p.z + t;
}

fn dqs(p: vec3f, inf: Influence) -> vec3f {
    let pivot = joints[inf.joints[inf.pivot]].real;
    var real = vec4f(0.0);
    var dual = vec4f(0.0);
    for (var k = 0u; k < 4u; k++) {
        let j = joints[inf.joints[k]];
        var w = inf.weights[k];
        if dot(j.real, pivot) < 0.0 {
            w = -w;
        }
        real += j.real * w;
        dual += j.dual * w;
    }
    let inv = inverseSqrt(dot(real, real));
    let r = real * inv;
    let d = dual * inv;
    let rotated = p + 2.0 * cross(r.xyz, cross(r.xyz, p) + r.w * p);
    return rotated + 2.0 * (r.w * d.xyz - d.w * r.xyz + cross(r.xyz, d.xyz));
}

@compute @workgroup_size(64)
fn main(@builtin(global_invocation_id) id: vec3u) {
    let i = id.x + id.y * params.row;
    if i >= params.count {
        return;
    }
    let inf = influences[i];
    let p = rest[i].xyz;
    var out: vec3f;
    if params.method == 0u {
        out = lbs(p, inf);
    } else {
        out = dqs(p, inf);
    }
    skinned[i] = vec4f(out, 1.0);
}
