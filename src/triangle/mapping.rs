//! The contract every planar mapping family shares, as a trait: a sample type, a point
//! type, the map and its inverse. [`Triangle`](super::world::Triangle) samples with any
//! of them, and [`sample_slice`] / [`invert_slice`] are the one batch adapter for all.
//!
//! | type | sample | point | functions |
//! |---|---|---|---|
//! | [`BasuOwen`] | `u32` | [`Barycentric`] | [`basu_owen::sample`], [`basu_owen::invert`] |
//! | [`BasuOwen64`] | `u64` | [`Barycentric64`] | [`basu_owen::sample_64`], [`basu_owen::invert_64`] |
//! | [`SquareRoot`] | `[u32; 2]` | [`Barycentric`] | [`square_root::sample`], [`square_root::invert`] |
//! | [`LowDistortion`] | `[u32; 2]` | [`Barycentric`] | [`low_distortion::sample`], [`low_distortion::invert`] |
//!
//! ```
//! use trisample::triangle::mapping::{self, BasuOwen, LowDistortion, Mapping};
//!
//! // The same generic code for every family.
//! fn round_trips<M: Mapping>(u: M::Sample) -> bool
//! where
//!     M::Sample: PartialEq,
//! {
//!     M::invert(M::sample(u)) == u
//! }
//! assert!(round_trips::<BasuOwen>(0x1234_5678));
//! assert!(round_trips::<LowDistortion>([7 << 20, 9 << 20]));
//!
//! // Batches: one adapter, the scalar map per element.
//! let u = [0u32, 1 << 31, u32::MAX];
//! let mut points = [trisample::basu_owen::sample(0); 3];
//! mapping::sample_slice::<BasuOwen>(&u, &mut points)?;
//! assert_eq!(points[1], trisample::basu_owen::sample(1 << 31));
//! # Ok::<(), trisample::LengthMismatch>(())
//! ```

use super::{basu_owen, low_distortion, square_root};
use crate::barycentric::{Barycentric, Barycentric64};
use crate::batch::{LengthMismatch, map_slice};

/// A point of the reference triangle in fixed point: [`Barycentric`] or
/// [`Barycentric64`]. Sealed: the crate's two point types are the only ones.
pub trait Point: Copy + sealed::Sealed {
    /// `[b0, b1, b2]` as `f64` (see [`Barycentric::to_f64`]).
    fn to_f64(self) -> [f64; 3];
    /// The nearest valid point (see [`Barycentric::from_f64`]).
    fn from_f64(b0: f64, b1: f64) -> Self;
}

mod sealed {
    pub trait Sealed {}
    impl Sealed for crate::Barycentric {}
    impl Sealed for crate::Barycentric64 {}
}

macro_rules! point {
    ($($ty:ty),*) => {$(
        impl Point for $ty {
            #[inline]
            fn to_f64(self) -> [f64; 3] {
                <$ty>::to_f64(&self)
            }
            #[inline]
            fn from_f64(b0: f64, b1: f64) -> Self {
                <$ty>::from_f64(b0, b1)
            }
        }
    )*};
}

point!(Barycentric, Barycentric64);

/// A measure-preserving map from samples to points of the reference triangle, with its
/// inverse (the sample whose cell contains a point). Implemented by the unit types of
/// this module; each forwards to its family's free functions.
pub trait Mapping {
    /// What one sample is: `u32`, `u64` or `[u32; 2]` fixed-point fractions.
    type Sample: Copy;
    /// The point type: [`Barycentric`] or [`Barycentric64`].
    type Point: Point;
    /// The family's name, as the CLI spells it (`basu-owen`, `uniform`, ...).
    const NAME: &'static str;
    /// The sample to its point.
    fn sample(u: Self::Sample) -> Self::Point;
    /// The point to the sample whose cell contains it.
    fn invert(p: Self::Point) -> Self::Sample;
}

/// Basu–Owen, 32-bit: [`basu_owen::sample`] / [`basu_owen::invert`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct BasuOwen;

/// Basu–Owen, 64-bit: [`basu_owen::sample_64`] / [`basu_owen::invert_64`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct BasuOwen64;

/// The traditional square-root map: [`square_root::sample`] / [`square_root::invert`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct SquareRoot;

/// Heitz's low-distortion map (pbrt-v4's `SampleUniformTriangle`):
/// [`low_distortion::sample`] / [`low_distortion::invert`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct LowDistortion;

macro_rules! mapping {
    ($($ty:ident: $sample:ty => $point:ty, $name:literal, $f:path, $inv:path;)*) => {$(
        impl Mapping for $ty {
            type Sample = $sample;
            type Point = $point;
            const NAME: &'static str = $name;
            #[inline]
            fn sample(u: $sample) -> $point {
                $f(u)
            }
            #[inline]
            fn invert(p: $point) -> $sample {
                $inv(p)
            }
        }
    )*};
}

mapping! {
    BasuOwen: u32 => Barycentric, "basu-owen", basu_owen::sample, basu_owen::invert;
    BasuOwen64: u64 => Barycentric64, "basu-owen-64", basu_owen::sample_64, basu_owen::invert_64;
    SquareRoot: [u32; 2] => Barycentric, "uniform", square_root::sample, square_root::invert;
    LowDistortion: [u32; 2] => Barycentric, "low-distortion", low_distortion::sample, low_distortion::invert;
}

/// `out[i] = M::sample(samples[i])`.
///
/// # Errors
/// [`LengthMismatch`] when the lengths differ; `out` is then left untouched.
#[inline]
pub fn sample_slice<M: Mapping>(
    samples: &[M::Sample],
    out: &mut [M::Point],
) -> Result<(), LengthMismatch> {
    map_slice(samples, out, M::sample)
}

/// `out[i] = M::invert(points[i])`.
///
/// # Errors
/// [`LengthMismatch`] when the lengths differ; `out` is then left untouched.
#[inline]
pub fn invert_slice<M: Mapping>(
    points: &[M::Point],
    out: &mut [M::Sample],
) -> Result<(), LengthMismatch> {
    map_slice(points, out, M::invert)
}
