//! trisample's integer kernels on the GPU: a WGSL library whose every integer function
//! returns the same bits as the function of the same name in the Rust crate
//! [`trisample`](https://crates.io/crates/trisample), and its translations by naga to
//! GLSL, HLSL and MSL (plus a SPIR-V self-check kernel).
//!
//! The library has no entry point and no binding, and every item is named
//! `trisample_*`: append it to your own shader source.
//!
//! ```
//! let shader = format!(
//!     "{}\n{}",
//!     trisample_gpu::WGSL,
//!     "@compute @workgroup_size(64) fn main() { let b = trisample_basu_owen_sample(0u); }",
//! );
//! assert!(shader.contains("fn trisample_basu_owen_sample(u: u32) -> vec3<u32>"));
//! ```
//!
//! | constant | what |
//! |---|---|
//! | [`WGSL`] | the library, `trisample.wgsl` |
//! | [`GLSL`] | its functions in GLSL 4.50 (no `#version`, no `main`) |
//! | [`HLSL`] | its functions in HLSL (shader model 5.1 and later) |
//! | [`MSL`] | its functions in Metal Shading Language 2.0 |
//! | [`SPIRV_CHECK_KERNEL`] | a SPIR-V compute kernel running every function on a buffer of requests (docs/gpu.md) |
//! | [`FUNCTIONS`] | the functions and the crate function each one equals |
//!
//! The translations are generated from [`WGSL`] by `platforms/gpu/generate.sh` (naga,
//! the version pinned in the repository's lockfile) and checked current in CI. Every
//! integer function is checked bit for bit against the crate through wgpu on lavapipe;
//! the `_f32` conveniences round as the device does (measured error in docs/gpu.md).
#![no_std]
#![forbid(unsafe_code)]
#![deny(missing_docs)]

/// The WGSL library, `trisample.wgsl`: no entry point, no binding, every item named
/// `trisample_*`.
pub const WGSL: &str = include_str!("../trisample.wgsl");

/// The library's functions translated by naga to GLSL (`#version 450` compute shaders
/// and later): `generated/trisample.glsl`, without `#version` and without `main`.
pub const GLSL: &str = include_str!("../generated/trisample.glsl");

/// The library's functions translated by naga to HLSL: `generated/trisample.hlsl`.
pub const HLSL: &str = include_str!("../generated/trisample.hlsl");

/// The library's functions translated by naga to Metal Shading Language:
/// `generated/trisample.metal` (it includes `<metal_stdlib>`).
pub const MSL: &str = include_str!("../generated/trisample.metal");

/// The SPIR-V (little-endian bytes) of the self-check kernel `trisample_check_main`,
/// `generated/trisample_check.spv`: every function of the library on a buffer of
/// requests, for a raw Vulkan program to compare its driver with the crate (the
/// request format is in `trisample_check.wgsl` and docs/gpu.md).
pub const SPIRV_CHECK_KERNEL: &[u8] = include_bytes!("../generated/trisample_check.spv");

/// The entry point of the self-check kernel, `trisample_check.wgsl`, to be appended to
/// [`WGSL`]: the wrapper from which naga generates [`SPIRV_CHECK_KERNEL`] and the
/// translations.
pub const CHECK_KERNEL_WGSL: &str = include_str!("../trisample_check.wgsl");

/// One function of the library: its WGSL name and signature, and the crate function
/// whose bits it returns (`None` for the `f32` conveniences, which are not bit-exact).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Function {
    /// The WGSL signature.
    pub signature: &'static str,
    /// The crate function it equals bit for bit, by its path in trisample 0.1.
    pub crate_function: Option<&'static str>,
}

const fn exact(signature: &'static str, crate_function: &'static str) -> Function {
    Function {
        signature,
        crate_function: Some(crate_function),
    }
}

/// The public functions of the library.
pub const FUNCTIONS: &[Function] = &[
    exact(
        "fn trisample_basu_owen_sample(u: u32) -> vec3<u32>",
        "basu_owen::sample(u).to_bits()",
    ),
    exact(
        "fn trisample_basu_owen_invert(b: vec3<u32>) -> u32",
        "basu_owen::invert",
    ),
    exact(
        "fn trisample_is_point(b: vec3<u32>) -> bool",
        "Barycentric::from_bits(b0, b1, b2).is_some()",
    ),
    exact(
        "fn trisample_square_root_sample(u: vec2<u32>) -> vec3<u32>",
        "square_root::sample([u0, u1]).to_bits()",
    ),
    exact(
        "fn trisample_square_root_invert(b: vec3<u32>) -> vec2<u32>",
        "square_root::invert",
    ),
    exact(
        "fn trisample_low_distortion_sample(u: vec2<u32>) -> vec3<u32>",
        "low_distortion::sample([u0, u1]).to_bits()",
    ),
    exact(
        "fn trisample_low_distortion_invert(b: vec3<u32>) -> vec2<u32>",
        "low_distortion::invert",
    ),
    exact(
        "fn trisample_van_der_corput_base4(i: u32) -> u32",
        "generators::radical_inverse::van_der_corput_base4",
    ),
    exact(
        "fn trisample_van_der_corput_base2(i: u32) -> u32",
        "generators::radical_inverse::van_der_corput_base2",
    ),
    exact(
        "fn trisample_owen_base4(u: u32, seed: u32) -> u32",
        "generators::scramble::owen_base4",
    ),
    exact(
        "fn trisample_owen_base2(u: u32, seed: u32) -> u32",
        "generators::scramble::owen_base2",
    ),
    exact(
        "fn trisample_cranley_patterson(u: u32, offset: u32) -> u32",
        "generators::scramble::cranley_patterson",
    ),
    exact(
        "fn trisample_digit_xor(u: u32, mask: u32) -> u32",
        "generators::scramble::digit_xor",
    ),
    exact(
        "fn trisample_sobol02(i: u32) -> vec2<u32>",
        "generators::sobol::sobol02",
    ),
    exact(
        "fn trisample_hash32(x0: u32) -> u32",
        "generators::random::hash32",
    ),
    exact(
        "fn trisample_hash32_pair(a: u32, b: u32) -> u32",
        "generators::random::hash32_pair",
    ),
    Function {
        signature: "fn trisample_barycentric_to_f32(b: vec3<u32>) -> vec3<f32>",
        crate_function: None,
    },
    Function {
        signature: "fn trisample_point_f32(b: vec3<u32>, v0: vec3<f32>, v1: vec3<f32>, v2: vec3<f32>) -> vec3<f32>",
        crate_function: None,
    },
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_listed_signature_is_in_the_library() {
        for f in FUNCTIONS {
            assert!(WGSL.contains(f.signature), "{}", f.signature);
        }
    }

    #[test]
    fn every_item_is_prefixed_and_there_is_no_entry_point() {
        for line in WGSL.lines() {
            let l = line.trim_start();
            for kw in ["fn ", "const ", "var ", "struct ", "alias ", "override "] {
                if let Some(rest) = line.strip_prefix(kw) {
                    assert!(rest.starts_with("trisample_"), "{line}");
                }
            }
            assert!(!l.starts_with('@'), "an attribute at module level: {line}");
        }
    }

    #[test]
    fn translations_name_the_functions() {
        for f in FUNCTIONS {
            let name = f.signature[3..].split('(').next().unwrap();
            for (lang, src) in [("glsl", GLSL), ("hlsl", HLSL), ("msl", MSL)] {
                assert!(src.contains(name), "{lang}: {name}");
            }
        }
        assert_eq!(&SPIRV_CHECK_KERNEL[..4], &[0x03, 0x02, 0x23, 0x07]);
    }
}
