// The self-check kernel of trisample.wgsl: appended to the library, it runs any of the
// library's functions on a buffer of requests, so that a program can compare a device
// (or a translation of the library) with the crate. It is the "small wrapper kernel"
// that naga translates to generated/, and the SPIR-V shipped as generated/trisample_check.spv.
//
// Request i is 16 words at trisample_check_input[16 i ..]: an op code, then its
// arguments; its result is 4 words at trisample_check_output[4 i ..] (unused words 0;
// an unknown op gives four 0xFFFFFFFF). f32 arguments and results are bit patterns.
//
// | op | function | arguments (words 1..) | result words |
// |---|---|---|---|
// | 0 | basu_owen_sample | u | b0 b1 b2 |
// | 1 | basu_owen_invert | b0 b1 b2 | u |
// | 2 | is_point | b0 b1 b2 | 1 or 0 |
// | 3 | square_root_sample | u0 u1 | b0 b1 b2 |
// | 4 | square_root_invert | b0 b1 b2 | u0 u1 |
// | 5 | low_distortion_sample | u0 u1 | b0 b1 b2 |
// | 6 | low_distortion_invert | b0 b1 b2 | u0 u1 |
// | 7 | van_der_corput_base4 | i | u |
// | 8 | van_der_corput_base2 | i | u |
// | 9 | owen_base4 | u seed | u |
// | 10 | owen_base2 | u seed | u |
// | 11 | cranley_patterson | u offset | u |
// | 12 | digit_xor | u mask | u |
// | 13 | sobol02 | i | x y |
// | 14 | hash32 | x | h |
// | 15 | hash32_pair | a b | h |
// | 16 | barycentric_to_f32 | b0 b1 b2 | three f32 |
// | 17 | point_f32 | b0 b1 b2, then v0 v1 v2 (nine f32) | three f32 |
//
// Dispatch ceil(n / 64) workgroups of 64; trisample_check_params.x is n.

@group(0) @binding(0) var<storage, read> trisample_check_input: array<u32>;
@group(0) @binding(1) var<storage, read_write> trisample_check_output: array<u32>;
@group(0) @binding(2) var<uniform> trisample_check_params: vec4<u32>;

fn trisample_check_vec3(r: u32) -> vec3<f32> {
    return bitcast<vec3<f32>>(vec3<u32>(
        trisample_check_input[r],
        trisample_check_input[r + 1u],
        trisample_check_input[r + 2u],
    ));
}

fn trisample_check_run(r: u32) -> vec4<u32> {
    let op = trisample_check_input[r];
    let a = trisample_check_input[r + 1u];
    let b = trisample_check_input[r + 2u];
    let c = trisample_check_input[r + 3u];
    let p = vec3<u32>(a, b, c);
    let q = vec2<u32>(a, b);
    switch op {
        case 0u: { return vec4<u32>(trisample_basu_owen_sample(a), 0u); }
        case 1u: { return vec4<u32>(trisample_basu_owen_invert(p), 0u, 0u, 0u); }
        case 2u: { return vec4<u32>(u32(trisample_is_point(p)), 0u, 0u, 0u); }
        case 3u: { return vec4<u32>(trisample_square_root_sample(q), 0u); }
        case 4u: { return vec4<u32>(trisample_square_root_invert(p), 0u, 0u); }
        case 5u: { return vec4<u32>(trisample_low_distortion_sample(q), 0u); }
        case 6u: { return vec4<u32>(trisample_low_distortion_invert(p), 0u, 0u); }
        case 7u: { return vec4<u32>(trisample_van_der_corput_base4(a), 0u, 0u, 0u); }
        case 8u: { return vec4<u32>(trisample_van_der_corput_base2(a), 0u, 0u, 0u); }
        case 9u: { return vec4<u32>(trisample_owen_base4(a, b), 0u, 0u, 0u); }
        case 10u: { return vec4<u32>(trisample_owen_base2(a, b), 0u, 0u, 0u); }
        case 11u: { return vec4<u32>(trisample_cranley_patterson(a, b), 0u, 0u, 0u); }
        case 12u: { return vec4<u32>(trisample_digit_xor(a, b), 0u, 0u, 0u); }
        case 13u: { return vec4<u32>(trisample_sobol02(a), 0u, 0u); }
        case 14u: { return vec4<u32>(trisample_hash32(a), 0u, 0u, 0u); }
        case 15u: { return vec4<u32>(trisample_hash32_pair(a, b), 0u, 0u, 0u); }
        case 16u: { return vec4<u32>(bitcast<vec3<u32>>(trisample_barycentric_to_f32(p)), 0u); }
        case 17u: {
            let x = trisample_point_f32(
                p,
                trisample_check_vec3(r + 4u),
                trisample_check_vec3(r + 7u),
                trisample_check_vec3(r + 10u),
            );
            return vec4<u32>(bitcast<vec3<u32>>(x), 0u);
        }
        default: { return vec4<u32>(0xFFFFFFFFu); }
    }
}

@compute @workgroup_size(64)
fn trisample_check_main(@builtin(global_invocation_id) id: vec3<u32>) {
    let i = id.x;
    if i >= trisample_check_params.x {
        return;
    }
    let res = trisample_check_run(16u * i);
    for (var k = 0u; k < 4u; k = k + 1u) {
        trisample_check_output[4u * i + k] = res[k];
    }
}
