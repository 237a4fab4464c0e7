// Thin (1-pixel) lines between shared points, one indexed LineList draw: the crowd of skeletons.
// Each point is transformed once however many bones meet at it. Keep `Camera` in sync with
// lines.wgsl and mesh.wgsl; the vertex buffers are described in src/render/lines.rs.

struct Camera {
    clip_from_world: mat4x4<f32>,
    eye_in_world: vec4<f32>,
    viewport: vec4<f32>,
};
@group(0) @binding(0) var<uniform> camera: Camera;

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) color: vec4<f32>,
};

// `point`: one point of the batch; `color`: the batch's colour (a one-instance buffer).
@vertex
fn vs_main(@location(0) point: vec3<f32>, @location(1) color: vec4<f32>) -> VertexOut {
    var out: VertexOut;
    out.clip = camera.clip_from_world * vec4<f32>(point, 1.0);
    out.color = color;
    return out;
}

@fragment
fn fs_main(in: VertexOut) -> @location(0) vec4<f32> {
    return in.color;
}
