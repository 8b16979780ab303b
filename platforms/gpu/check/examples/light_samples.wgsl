// Light samples for a renderer, on the GPU: for each of N pixels, `samples_per_pixel`
// points on a triangle light, from base-4 van der Corput points with a per-pixel base-4
// Owen scramble, mapped by Basu–Owen and placed in world space.
//
// Copy this after trisample.wgsl (trisample_gpu::WGSL, or platforms/gpu/trisample.wgsl):
//
//     let source = format!("{}\n{}", trisample_gpu::WGSL, include_str!("light_samples.wgsl"));
//
// Every pixel's 4^k consecutive samples land one in each level-k sub-triangle of the
// light (the scramble permutes the sub-triangles per pixel, so neighbouring pixels do
// not share a pattern). The points are uniform in area: the pdf is 1 / area.

struct Light {
    // Vertices A, B, C in world space (w unused: vec4 keeps the uniform layout simple).
    a: vec4<f32>,
    b: vec4<f32>,
    c: vec4<f32>,
}

struct Params {
    pixels: u32,
    samples_per_pixel: u32,
    // The index of the first sample (for progressive rendering: 0, then spp, ...).
    first_sample: u32,
    // The frame's seed; each pixel's scramble seed is hashed from it.
    seed: u32,
}

@group(0) @binding(0) var<uniform> light: Light;
@group(0) @binding(1) var<uniform> params: Params;
// points[pixel * samples_per_pixel + s]: xyz the world-space point, w its 0.32 sample
// (bitcast) so that the host can check it.
@group(0) @binding(2) var<storage, read_write> points: array<vec4<f32>>;

@compute @workgroup_size(64)
fn light_samples(@builtin(global_invocation_id) id: vec3<u32>) {
    let pixel = id.x;
    if pixel >= params.pixels {
        return;
    }
    let pixel_seed = trisample_hash32_pair(pixel, params.seed);
    for (var s = 0u; s < params.samples_per_pixel; s = s + 1u) {
        let index = params.first_sample + s;
        let u = trisample_owen_base4(trisample_van_der_corput_base4(index), pixel_seed);
        let b = trisample_basu_owen_sample(u);
        let p = trisample_point_f32(b, light.a.xyz, light.b.xyz, light.c.xyz);
        points[pixel * params.samples_per_pixel + s] = vec4<f32>(p, bitcast<f32>(u));
    }
}
