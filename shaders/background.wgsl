// The 3D view's background where it is drawn straight into the window's target: one triangle
// covering the viewport, in the colour `CLEAR` of src/render/mod.rs (pipeline constants). The
// target is cleared to the panels' colour, which is free on a software rasteriser, and this
// fills the view only: cheaper than egui blending the panels' fills over the rest.

override r: f32;
override g: f32;
override b: f32;

@vertex
fn vs_main(@builtin(vertex_index) i: u32) -> @builtin(position) vec4<f32> {
    // (-1, -1), (3, -1), (-1, 3): the viewport and more, clipped to it. At the far plane, under
    // everything the view draws.
    let x = f32(i & 1u) * 4.0 - 1.0;
    let y = f32(i >> 1u) * 4.0 - 1.0;
    return vec4<f32>(x, y, 1.0, 1.0);
}

@fragment
fn fs_main() -> @location(0) vec4<f32> {
    return vec4<f32>(r, g, b, 1.0);
}
