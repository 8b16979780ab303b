// The planar mapping families as types: the `Mapping` trait, its `Point` types and the
// unit types that implement it (re-exported at the crate root; the contract is on
// `Mapping`).

use super::{basu_owen, low_distortion, square_root};
use crate::barycentric::{Barycentric, Barycentric64};
use crate::batch::{LengthError, map_slice};

/// A point of the reference triangle in fixed point: [`Barycentric`] or
/// [`Barycentric64`]. Sealed: the crate's two point types are the only ones.
pub trait Point: Copy + sealed::Sealed {
    /// `[b0, b1, b2]` as `f64` (see [`Barycentric::to_f64`]).
    fn to_f64(self) -> [f64; 3];
    /// The nearest valid point (see [`Barycentric::from_f64`]).
    fn from_f64(b0: f64, b1: f64) -> Self;
    /// `b0·A + b1·B + b2·C` of `i32` vertices, exact and rounded once (see
    /// [`vertices::point`](super::vertices::point)).
    fn combine_fixed<const N: usize>(self, triangle: &[[i32; N]; 3]) -> [i32; N];
}

mod sealed {
    pub trait Sealed {}
    impl Sealed for crate::Barycentric {}
    impl Sealed for crate::Barycentric64 {}
}

macro_rules! point {
    ($($ty:ty => $combine:path),*) => {$(
        impl Point for $ty {
            #[inline]
            fn to_f64(self) -> [f64; 3] {
                <$ty>::to_f64(&self)
            }
            #[inline]
            fn from_f64(b0: f64, b1: f64) -> Self {
                <$ty>::from_f64(b0, b1)
            }
            #[inline]
            fn combine_fixed<const N: usize>(self, triangle: &[[i32; N]; 3]) -> [i32; N] {
                $combine(self, triangle)
            }
        }
    )*};
}

point!(Barycentric => super::vertices::point, Barycentric64 => super::vertices::point_64);

/// A measure-preserving map from samples to points of the reference triangle, with its
/// inverse (the sample whose cell contains a point): the contract every planar mapping
/// family shares, as a trait (a sample type, a point type, the map, its inverse, its
/// density and their batch forms). Implemented by [`BasuOwen`], [`BasuOwen64`],
/// [`SquareRoot`] and [`LowDistortion`]; each forwards to its family's free functions.
/// [`Triangle`](crate::Triangle) and [`FixedTriangle`](crate::FixedTriangle)
/// sample with any of them.
///
/// # The naming rule
///
/// Every family (a module of free functions, and a unit type here that implements
/// [`Mapping`] with them) spells the same operation the same way, as pbrt-v4's
/// `sampling.h` does: `sample` (sample → point), `invert` (point → sample) and `pdf`
/// (density w.r.t. area); `_64` for the 64-bit fixed-point forms, `_f32` / `_64_f64`
/// for the float façades, and `_slice` for batches, which are [`Mapping::sample_slice`]
/// and [`Mapping::invert_slice`] (so generic code gets each family's fastest batch:
/// [`BasuOwen`]'s is a blocked 16-bit-lane form). A batch with more than a loop behind it
/// keeps a free function of its own: [`basu_owen::sample_slice_soa`] (three output
/// arrays) and [`basu_owen::sample_f32_slice`].
///
/// | type | sample | point | functions |
/// |---|---|---|---|
/// | [`BasuOwen`] | `u32` | [`Barycentric`] | [`basu_owen::sample`], [`basu_owen::invert`] |
/// | [`BasuOwen64`] | `u64` | [`Barycentric64`] | [`basu_owen::sample_64`], [`basu_owen::invert_64`] |
/// | [`SquareRoot`] | `[u32; 2]` | [`Barycentric`] | [`square_root::sample`], [`square_root::invert`] |
/// | [`LowDistortion`] | `[u32; 2]` | [`Barycentric`] | [`low_distortion::sample`], [`low_distortion::invert`] |
///
/// ```
/// use trisample::{BasuOwen, LowDistortion, Mapping};
///
/// // The same generic code for every family.
/// fn round_trips<M: Mapping>(u: M::Sample) -> bool
/// where
///     M::Sample: PartialEq,
/// {
///     M::invert(M::sample(u)) == u
/// }
/// assert!(round_trips::<BasuOwen>(0x1234_5678));
/// assert!(round_trips::<LowDistortion>([7 << 20, 9 << 20]));
///
/// // Batches: a trait method, the scalar map per element (or a faster equal form).
/// let u = [0u32, 1 << 31, u32::MAX];
/// let mut points = [trisample::Barycentric::CENTROID; 3];
/// BasuOwen::sample_slice(&u, &mut points)?;
/// assert_eq!(points[1], trisample::basu_owen::sample(1 << 31));
/// let mut back = [0u32; 3];
/// BasuOwen::invert_slice(&points, &mut back)?;
/// assert_eq!(back, u);
/// # Ok::<(), trisample::LengthError>(())
/// ```
pub trait Mapping {
    /// What one sample is: `u32`, `u64` or `[u32; 2]` fixed-point fractions.
    type Sample: Copy;
    /// The point type: [`Barycentric`] or [`Barycentric64`].
    type Point: Point;
    /// The sample to its point.
    fn sample(u: Self::Sample) -> Self::Point;
    /// The point to the sample whose cell contains it.
    fn invert(p: Self::Point) -> Self::Sample;
    /// The density of the samples' points with respect to area on the reference
    /// triangle: [`UNIFORM_DENSITY`](super::UNIFORM_DENSITY) (`2`) for every family, all
    /// being measure-preserving; every point is valid input.
    #[inline]
    fn pdf(_p: Self::Point) -> f32 {
        super::UNIFORM_DENSITY
    }
    /// `out[i] = Self::sample(samples[i])`.
    ///
    /// # Errors
    /// [`LengthError`] when the lengths differ; `out` is then left untouched.
    #[inline]
    fn sample_slice(samples: &[Self::Sample], out: &mut [Self::Point]) -> Result<(), LengthError> {
        map_slice(samples, out, Self::sample)
    }
    /// `out[i] = Self::invert(points[i])`.
    ///
    /// # Errors
    /// [`LengthError`] when the lengths differ; `out` is then left untouched.
    #[inline]
    fn invert_slice(points: &[Self::Point], out: &mut [Self::Sample]) -> Result<(), LengthError> {
        map_slice(points, out, Self::invert)
    }
}

/// Basu–Owen, 32-bit: [`basu_owen::sample`] / [`basu_owen::invert`]; its
/// [`sample_slice`](Mapping::sample_slice) is the blocked 16-bit-lane form (faster where
/// the compiler vectorizes, equal to `sample` on every `u32`).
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
    ($($ty:ident: $sample:ty => $point:ty, $f:path, $inv:path $(, $slice:path)?;)*) => {$(
        impl Mapping for $ty {
            type Sample = $sample;
            type Point = $point;
            #[inline]
            fn sample(u: $sample) -> $point {
                $f(u)
            }
            #[inline]
            fn invert(p: $point) -> $sample {
                $inv(p)
            }
            $(
            #[inline]
            fn sample_slice(samples: &[$sample], out: &mut [$point]) -> Result<(), LengthError> {
                $slice(samples, out)
            }
            )?
        }
    )*};
}

mapping! {
    // The blocked 16-bit-lane form, equal to the scalar map on every u32.
    BasuOwen: u32 => Barycentric, basu_owen::sample, basu_owen::invert, basu_owen::sample_blocked;
    BasuOwen64: u64 => Barycentric64, basu_owen::sample_64, basu_owen::invert_64;
    SquareRoot: [u32; 2] => Barycentric, square_root::sample, square_root::invert;
    LowDistortion: [u32; 2] => Barycentric, low_distortion::sample, low_distortion::invert;
}
