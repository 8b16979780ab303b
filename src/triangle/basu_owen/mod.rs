//! Basu & Owen's triangular van der Corput mapping: one sample, read as base-4 digits,
//! picks nested sub-triangles.
//!
//! A 32-bit sample `u` (the fraction `u / 2^32`) is 16 base-4 digits, most significant
//! first. Each digit selects one of the four half-size sub-triangles of the current
//! triangle: 0 the central, inverted one; 1, 2, 3 the corners at `A`, `B`, `C`. After 16
//! digits the point is the centroid of the selected level-16 cell. The reference
//! triangle is `A = (1, 0)`, `B = (0, 1)`, `C = (0, 0)` in `(b0, b1)`.
//!
//! | function | direction | arithmetic |
//! |---|---|---|
//! | [`sample`] / [`invert`] | `u32` ↔ [`Barycentric`] | exact, branch-free, loop-free |
//! | [`sample_64`] / [`invert_64`] | `u64` ↔ [`Barycentric64`](crate::Barycentric64) | same, 32 digits |
//! | [`sample_f32`] / [`invert_f32`] | `f32` ↔ `[f32; 3]` | façade over the integer maps |
//! | [`sample_64_f64`] / [`invert_64_f64`] | `f64` ↔ `[f64; 3]` | façade over the 64-bit map |
//! | [`pdf`] | density | `2` w.r.t. area, uniform over the cells |
//! | [`BasuOwen`]`::{sample_slice, invert_slice}`, [`BasuOwen64`]`::…` ([`Mapping`]) | slices | blocked 16-bit lanes / the scalar maps |
//! | [`sample_f32_slice`] | `f32` slice | [`sample_f32`], blocked |
//! | [`sample_slice_soa`] | `u32` slice → three `u32` slices | `BasuOwen::sample_slice` as structure of arrays |
//!
//! [`BasuOwen`]: crate::BasuOwen
//! [`BasuOwen64`]: crate::BasuOwen64
//! [`Mapping`]: crate::Mapping
//!
//! The closed forms are derived in the `forward` and `inverse` source files: in the
//! forward map every coordinate is a signed sum of powers of two whose signs are the
//! parities of the centre digits seen so far; in the inverse digit `j` is bit `j` of
//! `⌊2^16 b1⌋ ^ ⌊2^16 b2⌋` and `⌊2^16 b0⌋ ^ ⌊2^16 b2⌋`.
//!
//! Feed it base-4 van der Corput points (or a base-4 scramble of them): then `4^k`
//! consecutive samples put exactly one point in each level-`k` cell.
//!
//! **When it pays:** it lowers the error of an estimate only where the integrand varies
//! smoothly across the triangle at the scale of its cells and the samples are base-4
//! stratified; against a fresh 2-D net per pixel it may not.
//! [`light_choice`](crate::light_choice) decides per shading point; the measurements are
//! in `docs/report.md`.
//!
//! # Example
//!
//! ```
//! use trisample::basu_owen;
//!
//! let b = basu_owen::sample(0x1234_5678);
//! assert_eq!(basu_owen::invert(b), 0x1234_5678);
//! let b64 = basu_owen::sample_64(0x1234_5678_9abc_def0);
//! assert_eq!(basu_owen::invert_64(b64), 0x1234_5678_9abc_def0);
//! assert_eq!(basu_owen::pdf(b), 2.0);
//! // f32 in and out.
//! assert_eq!(basu_owen::invert_f32(basu_owen::sample_f32(0.25)), 0.25);
//! ```

mod float;
mod forward;
mod inverse;

pub use float::{invert_64_f64, invert_f32, sample_64_f64, sample_f32};
pub use forward::{sample, sample_64};
pub use inverse::{invert, invert_64};

use crate::barycentric::Barycentric;
use crate::batch::{LengthError, same_length};

/// The density of [`sample`] for a uniformly distributed sample, with respect to area on
/// the reference triangle: `1 / area = 2` everywhere.
///
/// Every level-16 cell has area `4^-16 / 2` and receives exactly `1/4^16` of the samples,
/// so the distribution is uniform at the resolution of the cells (the points themselves
/// are the cells' centroids; at finer scales it is a discrete distribution). Every
/// `Barycentric` is valid input; the argument only keeps the family's signature.
#[inline]
#[must_use]
pub const fn pdf(_b: Barycentric) -> f32 {
    super::UNIFORM_DENSITY
}

/// [`sample`] over a slice, for [`BasuOwen::sample_slice`](crate::BasuOwen):
/// bit-identical to `sample` element by element, but computed in blocks with the unzip
/// and the scan in 16-bit lanes (twice the lanes per vector register; the derivation is
/// in the `forward` source file), which is faster than the element-wise loop where the
/// compiler vectorizes (checked equal to `sample` on every `u32`).
pub(crate) fn sample_blocked(samples: &[u32], out: &mut [Barycentric]) -> Result<(), LengthError> {
    same_length(samples.len(), out.len())?;
    forward::sample_blocked(samples, out);
    Ok(())
}

/// [`sample`] over a slice into three arrays (structure of arrays):
/// `[out[0][i], out[1][i], out[2][i]] = sample(samples[i]).to_bits()`, the raw 0.32
/// fixed-point `b0`, `b1`, `b2`.
///
/// The same blocked computation as
/// [`BasuOwen::sample_slice`](crate::Mapping::sample_slice) without interleaving the three
/// coordinates into [`Barycentric`]s, which is the costliest part of that loop with
/// vector instructions (checked equal to `sample` on every `u32`). For renderers that
/// keep coordinates in separate arrays.
///
/// # Errors
/// [`LengthError`] when an output's length differs from the input's (`given` is the
/// first such output's length); the outputs are then left untouched.
pub fn sample_slice_soa(samples: &[u32], out: [&mut [u32]; 3]) -> Result<(), LengthError> {
    for o in &out {
        same_length(samples.len(), o.len())?;
    }
    forward::sample_blocked_soa(samples, out);
    Ok(())
}

/// [`sample_f32`] over a slice: `out[i] = sample_f32(samples[i])`.
///
/// Bit-identical to `sample_f32` element by element (tested on every `f32` below one and
/// the special values), computed like `BasuOwen::sample_slice` in blocks with a division-free
/// conversion to `f32`.
///
/// # Errors
/// [`LengthError`] when the lengths differ; `out` is then left untouched.
pub fn sample_f32_slice(samples: &[f32], out: &mut [[f32; 3]]) -> Result<(), LengthError> {
    same_length(samples.len(), out.len())?;
    float::sample_f32_blocked(samples, out);
    Ok(())
}
