//! Exact sampling of points on triangles, for firmware, wasm, GPUs and renderers, from
//! 32-bit fixed-point samples.
//!
//! A sample is a `u32` read as a binary fraction; a point is a [`Barycentric`], three
//! fixed-point weights that add up to one exactly. The same sample gives the same point,
//! bit for bit, on every target. The core is the triangular van der Corput mapping of
//! Basu & Owen ("Low discrepancy constructions in the triangle", SIAM J. Numer. Anal.
//! 53(2), 2015), as Matt Pharr's design note presents it ("Adventures in Sampling Points
//! on Triangles", 2019): the sample's 16 base-4 digits pick nested sub-triangles, so
//! `4^k` consecutive base-4 van der Corput samples put exactly one point in each
//! level-`k` sub-triangle. [`basu_owen::sample`] and [`basu_owen::invert`] compute it
//! in closed form, in constant time, without loop or branch. Beside it are the square-root map, Heitz's
//! low-distortion map, world-space triangles and meshes, spherical triangles (Arvo's
//! map), triangle lights, and the generators that feed them all.
//!
//! # Install
//!
//! trisample is **not on crates.io yet**. Depend on it through git (the URL of the
//! repository you got it from) or through a path to a checkout:
//!
//! ```toml
//! [dependencies]
//! trisample = { git = "<URL of the trisample repository>", branch = "main" }
//! # or, with a checkout on disk:
//! # trisample = { path = "../trisample" }
//! ```
//!
//! Rust 1.93 or newer. Features, none by default: `defmt` derives `defmt::Format` for
//! every public data type; `std` makes the `f32` square-root map use std's `f32::sqrt`
//! (bit-identical to `libm`'s, both being correctly rounded), for targets with std only.
//!
//! # Limits, up front
//!
//! - **`no_std`, no allocation, no `unsafe`.** Every batch form writes into a slice the
//!   caller owns, and a [`Mesh`] keeps its area table in the caller's buffer.
//!   Dependencies: `fixed`, `heapless` and `libm` (and `defmt` with its feature).
//! - **No panic, on any input.** Every public function is total: NaN, infinities,
//!   degenerate triangles and out-of-range values have a documented result, and a
//!   buffer of the wrong length is an error that leaves the output untouched. The
//!   repository proves it at link time with a bare-metal binary that calls every
//!   public function and whose panic handler does not link.
//! - **Precision.** A `u32` sample has 16 base-4 digits, so it lands on the centroid of
//!   a level-16 cell, whose legs are `2^-16` of the triangle's; the 64-bit forms
//!   ([`basu_owen::sample_64`], [`Barycentric64`]) have 32 digits and cells of `2^-32`.
//!   Weights are `U0.32` fixed point: a weight of exactly one (a vertex) is not
//!   representable, and no sample lands on a vertex.
//! - **Floats are a façade.** The `f32` and `f64` forms convert their input to fixed
//!   point ([`sample_from_f32`]), run the integer map and round the result once; a
//!   world-space point ([`Triangle::point`]) is the exact weights applied to the
//!   vertices in `f64`, rounded once to `f32`.
//! - **Spherical directions are `f32`** within stated bounds: on the triangles that take
//!   the `f32` fast path, [`spherical::FAST_PATH_BOUND`] outside the triangle,
//!   [`spherical::FAST_PATH_SAMPLE_BOUND`] from the exact map's sample and
//!   [`spherical::FAST_PATH_SOLID_ANGLE_BOUND`] (relative) on the solid angle; the `f64`
//!   path's much tighter bounds elsewhere, and for every triangle built with
//!   [`spherical::SphericalTriangle::new_precise`] (the [`spherical`] docs give the
//!   derivations).
//! - **What it does not do:** densities other than uniform (by area on a triangle or a
//!   mesh, by solid angle on a spherical triangle, and pbrt-v4's cosine warp), ray
//!   intersection or acceleration structures. A low-discrepancy mapping does not lower
//!   the variance of every integrand; [`light_choice::LightGeometry::choose`] says which mapping to use
//!   for a triangle light at a shading point.
//!
//! # Conventions
//!
//! - **A sample** is a `u32` `u` standing for `u / 2^32` in `[0, 1)` (`u64` for the
//!   64-bit forms, `[u32; 2]` for the 2-D mappings). Its base-4 digits, most significant
//!   first, are the bit pairs `(31, 30)`, …, `(1, 0)`.
//! - **The reference triangle** is `A = (1, 0)`, `B = (0, 1)`, `C = (0, 0)` in
//!   `(b0, b1)`. Digit 0 picks the central (inverted) sub-triangle; 1, 2 and 3 the
//!   corners at `A`, `B` and `C`.
//! - **A [`Barycentric`]** holds `U0.32` weights `[b0, b1, b2]` whose raw words add up to
//!   exactly `2^32`; its constructors refuse anything else ([`BarycentricError`]). A
//!   sample's point is the centroid of its cell: `b0` and `b1` are the nearest `U0.32`
//!   values, and `b2 = 1 - b0 - b1` in integers.
//! - **The inverse** of every mapping gives the sample whose cell contains a point (a
//!   point on an edge belongs to the upright cell). Basu–Owen's round trip is exact:
//!   `basu_owen::invert(basu_owen::sample(u)) == u` for every `u`.
//! - **Densities** are with respect to area on the reference triangle (`2`,
//!   [`UNIFORM_DENSITY`]), area in world space (`1 / area`, [`Triangle::pdf`])
//!   or solid angle (`1 / Ω`, [`spherical::SphericalTriangle::pdf`]).
//! - **Names**, in every family: `sample`, `invert` and `pdf`; `_64` for 64-bit fixed
//!   point; `_f32` and `_64_f64` for floats; `_slice` for batches. Generators write
//!   points with `fill` (an iterator's next points), `points_from` (a range),
//!   `points_at` (given indices) or `points_into` (a whole set sized by the buffer);
//!   seeds are `u32` and come last.
//! - **Errors** are small, one type per family ([`LengthError`], [`TriangleError`],
//!   [`MeshError`], [`generators::GeneratorError`], …), and each converts into
//!   [`Error`], so `?` composes them in a function that returns
//!   `Result<_, trisample::Error>`.
//!
//! # What to use for what
//!
//! | task | item |
//! |---|---|
//! | a planar point from a 1-D sample, exact, and back | [`basu_owen::sample`], [`basu_owen::invert`]; 64-bit: [`basu_owen::sample_64`], [`basu_owen::invert_64`] |
//! | a planar point from a 2-D sample | [`square_root::sample`] (the square-root map), [`low_distortion::sample`] (Heitz's map) |
//! | code generic over the mapping | [`Mapping`], implemented by [`BasuOwen`], [`BasuOwen64`], [`SquareRoot`], [`LowDistortion`] |
//! | a point in a world-space triangle: area, pdf, sample, inverse | [`Triangle`] (`f32` vertices), [`FixedTriangle`] (`i32` vertices) |
//! | a world point from barycentrics | [`vertices::point`] (`i32`), [`vertices::point_f32`], [`Triangle::point`] |
//! | points on a whole mesh by area, with exact counts per triangle | [`Mesh`], [`Mesh::sample`], [`Mesh::sample_exact`] |
//! | directions on a spherical triangle, its solid angle | [`spherical::SphericalTriangle`] |
//! | a triangle light as pbrt-v4 samples it, and its Basu–Owen form | [`light_sampling::TriangleLightSampler`] |
//! | Basu–Owen or the square-root map, for this light and shading point? | [`light_choice::LightGeometry::choose`] |
//! | sample points to feed the mappings | [`generators`]: [`radical_inverse`](generators::radical_inverse), [`sobol`](generators::sobol), [`pmj`](generators::pmj), [`stratified`](generators::stratified), [`lattice`](generators::lattice), [`blue_noise`](generators::blue_noise), [`scramble`](generators::scramble) |
//! | the points pbrt-v4's pmj02bn sampler draws | [`generators::pmj02bn_sampler::Pmj02BnSampler`] |
//! | `f32` samples from a renderer's sampler | [`sample_from_f32`] (exact on `[0, 1)`), then any `u32` form; or [`basu_owen::sample_f32`], [`spherical::SphericalTriangle::sample_f32`] |
//! | `f32` out | [`Barycentric::to_f32`], [`sample_to_f32`], [`Triangle`] |
//! | batches | [`Mapping::sample_slice`], [`Mapping::invert_slice`], [`basu_owen::sample_f32_slice`], [`basu_owen::sample_slice_soa`] (three output arrays), [`vertices::point_slice`], [`Mesh::sample_slice`], [`spherical::SphericalTriangle::sample_slice`], [`spherical::SphericalTriangle::sample_f32_slice`] |
//! | the inverse: the sample of a point | [`basu_owen::invert`], [`Mapping::invert`], [`Triangle::invert`], [`FixedTriangle::invert`], [`spherical::SphericalTriangle::invert`] |
//! | one error type for `?` | [`Error`] |
//! | the digit interleaving the mappings use | [`bits`] |
//!
//! # Firmware: integers only
//!
//! Sixteen scrambled base-4 van der Corput samples, mapped onto a triangle with integer
//! coordinates: one point in each of the 16 level-2 sub-triangles, and every point maps
//! back to its sample.
//!
//! ```
//! use trisample::generators::Sequence;
//! use trisample::generators::radical_inverse::VanDerCorput4;
//! use trisample::generators::scramble::Randomization;
//! use trisample::{basu_owen, vertices};
//!
//! fn main() -> Result<(), trisample::Error> {
//!     // 0x8000_0000 is the fraction 1/2: base-4 digits 2, 0, 0, … (the corner at B).
//!     let [b0, b1, b2] = basu_owen::sample(0x8000_0000).to_bits();
//!     assert_eq!(u64::from(b0) + u64::from(b1) + u64::from(b2), 1 << 32); // exactly one
//!     assert!(b1 > 1 << 31); // b1 > 1/2
//!
//!     // The samples go into the caller's array; a seed picks the Owen scramble.
//!     let mut samples = [0u32; 16];
//!     VanDerCorput4::randomized(Randomization::Owen4(7)).points_from(0, &mut samples)?;
//!
//!     let triangle = [[0, 0], [4096, 0], [0, 4096]];
//!     let mut seen = [[[false; 4]; 4]; 4];
//!     for &u in &samples {
//!         let b = basu_owen::sample(u);
//!         let [x, y] = vertices::point(b, &triangle); // rounded once, to nearest
//!         assert!(x >= 0 && y >= 0 && x + y <= 4096);
//!         assert_eq!(basu_owen::invert(b), u);
//!         // The top two bits of the three weights name the level-2 sub-triangle.
//!         let [c0, c1, c2] = b.to_bits().map(|w| (w >> 30) as usize);
//!         assert!(!seen[c0][c1][c2]);
//!         seen[c0][c1][c2] = true;
//!     }
//!     Ok(())
//! }
//! ```
//!
//! # Renderer: `f32`, world space
//!
//! An area light sampled by area with the renderer's `f32` samples, then by solid angle
//! from a shading point.
//!
//! ```
//! use trisample::light_sampling::TriangleLightSampler;
//! use trisample::{BasuOwen, Mapping, SquareRoot, Triangle, sample_from_f32};
//!
//! fn main() -> Result<(), trisample::Error> {
//!     // Built once per light: an error for a NaN or infinite coordinate.
//!     let vertices = [[0.0f32, 2.0, 0.0], [1.0, 2.0, 0.0], [0.0, 2.0, 1.0]];
//!     let light = Triangle::new(vertices)?;
//!     assert_eq!((light.area(), light.pdf()), (0.5, 2.0));
//!
//!     // The sampler's value in [0, 1) to a sample, exactly; then a point on the light.
//!     let u = sample_from_f32(0.3);
//!     let p = light.sample::<BasuOwen>(u);
//!     assert_eq!(p[1], 2.0);
//!     assert_eq!(light.invert::<BasuOwen>(p), u);
//!     // Another mapping through the same call: the square-root map takes two samples.
//!     let q = light.sample::<SquareRoot>([u, sample_from_f32(0.7)]);
//!     assert!(q.iter().all(|x| x.is_finite()));
//!
//!     // A batch, into the caller's buffer.
//!     let samples = [0.1f32, 0.35, 0.6, 0.85].map(sample_from_f32);
//!     let mut points = [[0.0f32; 3]; 4];
//!     light.sample_slice::<BasuOwen>(&samples, &mut points)?;
//!     assert_eq!(points[2], light.sample::<BasuOwen>(samples[2]));
//!
//!     // By solid angle, from a shading point below the light facing up (pbrt-v4's
//!     // sampling, with Basu–Owen's points): the density is per steradian.
//!     let sampler = TriangleLightSampler::new(&light, [0.2, 0.0, 0.2], [0.0, 1.0, 0.0]);
//!     if let Some(s) = sampler.sample_basu_owen(u) {
//!         assert!(s.pdf > 0.0 && s.distance > 0.0);
//!         assert!(s.direction[1] > 0.0);
//!     }
//!     Ok(())
//! }
//! ```
//!
//! Three longer programs are in the repository's `examples/`: `area_light` (a
//! renderer's loop over an area light, against the exact irradiance), `mesh` (exact
//! counts on a mesh) and `firmware` (integers only, fixed arrays); `cargo run --example
//! NAME` runs one.
//!
//! # Other ways in
//!
//! The repository holds the other surfaces, each with its page under `docs/` and each
//! run against the same table of hostile inputs (`tests/contract`):
//!
//! - the command-line tool `trisample`, in `cli/`;
//! - C: a static library and a header for the host and Cortex-M, in `platforms/c`;
//! - JavaScript: an npm package over a wasm module, in `platforms/npm/package`;
//! - GPU: WGSL (and GLSL, HLSL and MSL through naga), bit-identical to this crate, in
//!   `platforms/gpu`;
//! - Python, on numpy arrays, in `platforms/python`.

#![no_std]
#![forbid(unsafe_code)]
#![deny(missing_docs)]

// Only the `std` feature links std, for its float intrinsics (`float_math`).
#[cfg(feature = "std")]
extern crate std;

mod barycentric;
mod batch;
pub mod bits;
mod error;
mod float_math;
pub mod generators;
mod geometry;
mod light;
pub mod mesh;
mod sample_format;
pub mod spherical;
mod triangle;
mod vector;

pub use barycentric::{Barycentric, Barycentric64, BarycentricError};
pub use batch::LengthError;
pub use error::Error;
pub use fixed;
/// The `heapless` the generators' `heapless::Vec` helpers use (version 0.9), so that a
/// crate on another `heapless` can name the same types.
pub use heapless;
pub use light::{choice as light_choice, sampling as light_sampling};
pub use mesh::{Mesh, MeshError, MeshSample};
pub use sample_format::{sample_from_f32, sample_from_f64, sample_to_f32};
pub use triangle::UNIFORM_DENSITY;
pub use triangle::mapping::{BasuOwen, BasuOwen64, LowDistortion, Mapping, Point, SquareRoot};
pub use triangle::world::{FixedTriangle, Triangle, TriangleError};
pub use triangle::{basu_owen, low_distortion, square_root, vertices};

// The README's example, compiled and run by `cargo test --doc` so that the landing page
// keeps a program that builds; the README is not part of the rendered documentation.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeExample;
