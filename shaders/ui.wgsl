// egui's meshes (src/shell/paint.rs). The same maths as egui-wgpu's shader (premultiplied
// colours in gamma space, the same dithering) with no branches: llvmpipe runs both sides of a
// branch for every pixel, and egui-wgpu's optional manual filtering (four texel loads and integer
// wrap-around) made every egui pixel about three times as costly as this one.

struct Locals {
    screen_size: vec2<f32>, // in points
    _pad: vec2<f32>,
};
@group(0) @binding(0) var<uniform> locals: Locals;
@group(1) @binding(0) var tex: texture_2d<f32>;
@group(1) @binding(1) var tex_sampler: sampler;

struct VertexOut {
    @builtin(position) position: vec4<f32>,
    @location(0) uv: vec2<f32>,
    @location(1) color: vec4<f32>, // premultiplied, gamma
};

@vertex
fn vs_main(
    @location(0) pos: vec2<f32>,
    @location(1) uv: vec2<f32>,
    @location(2) color: u32,
) -> VertexOut {
    var out: VertexOut;
    out.position = vec4<f32>(
        2.0 * pos.x / locals.screen_size.x - 1.0,
        1.0 - 2.0 * pos.y / locals.screen_size.y,
        0.0,
        1.0,
    );
    out.uv = uv;
    out.color = vec4<f32>(
        f32(color & 255u),
        f32((color >> 8u) & 255u),
        f32((color >> 16u) & 255u),
        f32(color >> 24u),
    ) / 255.0;
    return out;
}

// egui-wgpu's dithering: interleaved gradient noise (Jimenez 2014), a little under one step of
// eight bits, so flat colours stay flat and gradients do not band.
fn dithered(c: vec4<f32>, frag: vec2<f32>) -> vec4<f32> {
    let noise = fract(52.9829189 * fract(0.06711056 * frag.x + 0.00583715 * frag.y));
    return vec4<f32>(c.rgb + (noise - 0.5) * 0.95 / 255.0, c.a);
}

// For a target that stores gamma values as they are (Rgba8Unorm, Bgra8Unorm): what egui wants.
@fragment
fn fs_gamma(in: VertexOut) -> @location(0) vec4<f32> {
    return dithered(in.color * textureSample(tex, tex_sampler, in.uv), in.position.xy);
}

// For an sRGB target (a surface that offers no other format): the target encodes on store, so
// hand it linear values.
@fragment
fn fs_linear(in: VertexOut) -> @location(0) vec4<f32> {
    let c = dithered(in.color * textureSample(tex, tex_sampler, in.uv), in.position.xy);
    let lower = c.rgb / 12.92;
    let higher = pow((c.rgb + 0.055) / 1.055, vec3<f32>(2.4));
    return vec4<f32>(select(higher, lower, c.rgb < vec3<f32>(0.04045)), c.a);
}
