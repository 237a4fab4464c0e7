// Lit, instanced triangle meshes: the subject (bunny), bones, joint spheres, gimbal rings.
// Keep `Camera` in sync with `CameraUniform` and `Instance` with `MeshInstanceGpu`
// (src/render/mod.rs, src/render/mesh.rs). Colours are written as they are, into the window's plain (non-sRGB) format.

struct Camera {
    clip_from_world: mat4x4<f32>,
    eye_in_world: vec4<f32>,
    // xy: viewport size in pixels (used by lines.wgsl).
    viewport: vec4<f32>,
};
@group(0) @binding(0) var<uniform> camera: Camera;

struct VertexIn {
    @location(0) pos: vec3<f32>,
    @location(1) normal: vec3<f32>,
};

struct Instance {
    @location(2) world_from_model_0: vec4<f32>,
    @location(3) world_from_model_1: vec4<f32>,
    @location(4) world_from_model_2: vec4<f32>,
    @location(5) world_from_model_3: vec4<f32>,
    // Inverse transpose of the upper 3x3, for normals under non-uniform scale (bones).
    @location(6) normal_0: vec4<f32>,
    @location(7) normal_1: vec4<f32>,
    @location(8) normal_2: vec4<f32>,
    @location(9) color: vec4<f32>,
};

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) pos_in_world: vec3<f32>,
    @location(1) normal_in_world: vec3<f32>,
    @location(2) color: vec4<f32>,
};

@vertex
fn vs_main(v: VertexIn, inst: Instance) -> VertexOut {
    let world_from_model = mat4x4<f32>(inst.world_from_model_0, inst.world_from_model_1,
                                       inst.world_from_model_2, inst.world_from_model_3);
    let normal_from_model = mat3x3<f32>(inst.normal_0.xyz, inst.normal_1.xyz, inst.normal_2.xyz);
    let pos = world_from_model * vec4<f32>(v.pos, 1.0);
    var out: VertexOut;
    out.clip = camera.clip_from_world * pos;
    out.pos_in_world = pos.xyz;
    out.normal_in_world = normal_from_model * v.normal;
    out.color = inst.color;
    return out;
}

@fragment
fn fs_main(in: VertexOut, @builtin(front_facing) front: bool) -> @location(0) vec4<f32> {
    var n = normalize(in.normal_in_world);
    // Two-sided: arbitrary OBJ files have holes and inconsistent winding.
    if (!front) { n = -n; }
    let to_eye = normalize(camera.eye_in_world.xyz - in.pos_in_world);
    let key = normalize(vec3<f32>(0.4, 0.9, 0.3));
    let fill = normalize(vec3<f32>(-0.6, 0.3, -0.5));
    // Hemisphere ambient (sky above, ground below), a key light, a dim fill and a rim.
    let ambient = mix(vec3<f32>(0.10, 0.09, 0.08), vec3<f32>(0.22, 0.24, 0.28), n.y * 0.5 + 0.5);
    let diffuse = max(dot(n, key), 0.0) * 0.85 + max(dot(n, fill), 0.0) * 0.2;
    let half_vec = normalize(key + to_eye);
    let spec = pow(max(dot(n, half_vec), 0.0), 48.0) * 0.25;
    let rim = pow(1.0 - max(dot(n, to_eye), 0.0), 3.0) * 0.15;
    let rgb = in.color.rgb * (ambient + vec3<f32>(diffuse)) + vec3<f32>(spec + rim);
    return vec4<f32>(rgb, in.color.a);
}
