//! Sample generators: the point sets and randomizations the mappings are fed with.
//!
//! Everything is integer, allocation-free and gives the same bits on every target for
//! the same seed (no floats and no `usize`-dependent arithmetic in generation).
//!
//! Three shapes of generator share one set of adapters:
//! - **Indexed sequences** ([`Sequence`]: [`radical_inverse::VanDerCorput2`],
//!   [`radical_inverse::VanDerCorput4`], [`sobol::Sobol02`]): point `i` (a
//!   [`Sequence::Sample`], the [`Mapping::Sample`](crate::Mapping::Sample) it feeds) is
//!   a pure function of the 32-bit index `i`, so they have [`Sequence::iter_from`],
//!   [`Sequence::points_from`] (a range) and [`Sequence::points_at`] (given indices).
//! - **Point sets of a given size** ([`stratified::Stratified1d`],
//!   [`stratified::Stratified2d`], [`lattice::RotatedLattice`], [`pmj`]): the count is
//!   part of the construction; each is an iterator, and `points_into(out, …)` writes
//!   the whole set sized by the caller's slice.
//! - **Streams** ([`stratified::Random1d`], [`stratified::Random2d`]): independent
//!   random samples from [`random::Pcg32`].
//!
//! **One shape for all of them:** construct, then use it as an `Iterator`, and through
//! the [`IteratorExt`] trait (implemented for every iterator) `fill(&mut out)?` writes the
//! next points into a caller's buffer and `collect_heapless::<N>()?` gathers them into a
//! `heapless::Vec` whose capacity is in its type. `fill` means only that; the other
//! ways to write points are named for what they do (`points_from`, `points_at`,
//! `points_into`). Seeds are `u32` and come last. Errors are [`GeneratorError`] (and
//! [`pmj::PmjError`]), which convert into the crate's [`Error`](crate::Error).
//!
//! ```
//! use trisample::generators::IteratorExt;
//! use trisample::generators::radical_inverse::VanDerCorput4;
//! use trisample::generators::random::Pcg32;
//! use trisample::generators::stratified::{Random1d, Stratified2d};
//! use trisample::generators::Sequence;
//!
//! let mut buffer = [0u32; 16];
//! VanDerCorput4::new().iter_from(0).fill(&mut buffer)?;
//! Random1d(Pcg32::from_seed(7)).fill(&mut buffer)?;
//! let strata = Stratified2d::new(4, 4, Pcg32::from_seed(7)).collect_heapless::<16>()?;
//! assert_eq!(strata.len(), 16);
//! // Too small a capacity is an error, not a panic.
//! assert!(Stratified2d::new(4, 4, Pcg32::from_seed(7)).collect_heapless::<15>().is_err());
//! # Ok::<(), trisample::Error>(())
//! ```
//! Randomizations (Cranley–Patterson, XOR, Owen in base 2 and base 4) are in
//! [`scramble`].

pub mod blue_noise;
mod blue_noise_tile;
pub mod lattice;
pub mod pmj;
pub mod pmj02bn_sampler;
pub mod radical_inverse;
pub mod random;
pub mod scramble;
pub mod sobol;
pub mod stratified;

use crate::LengthError;

/// Why a generator could not produce what was asked.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[non_exhaustive]
pub enum GeneratorError {
    /// The request needs indices past `u32::MAX` (a 32-bit sequence has `2^32`
    /// points), or more points than the generator supports (`2^32` for the
    /// stratified sets, [`lattice::MAX_COUNT`] for the lattice).
    IndexOverflow,
    /// A buffer's length does not match the requested count (e.g. `nx · ny` strata,
    /// `indices` and `out` of [`Sequence::points_at`]), or a container's capacity is
    /// below the number of points.
    Length(LengthError),
    /// The generator ended before the buffer was full: [`IteratorExt::fill`] on a finite
    /// set or a sequence near its last index. The first `produced` elements hold the
    /// points it did yield.
    Ended {
        /// How many points were written.
        produced: usize,
    },
}

impl core::fmt::Display for GeneratorError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            Self::IndexOverflow => {
                f.write_str("more points or indices than the generator supports")
            }
            Self::Length(e) => write!(f, "{e}"),
            Self::Ended { produced } => {
                write!(
                    f,
                    "the generator ended after {produced} points, before the buffer was full"
                )
            }
        }
    }
}

impl core::error::Error for GeneratorError {}

/// A sequence whose point `i` is a pure function of the 32-bit index `i`.
///
/// Each point is a sample for a mapping: [`Sequence::Sample`] is the
/// [`Mapping::Sample`](crate::Mapping::Sample) of the mappings it feeds (`u32` for
/// [`BasuOwen`](crate::BasuOwen), `[u32; 2]` for [`SquareRoot`](crate::SquareRoot) and
/// [`LowDistortion`](crate::LowDistortion)).
///
/// Indices are `u32`: a sequence has exactly `2^32` points. The adapters never wrap
/// silently: a range that would run past `u32::MAX` is an [`GeneratorError::IndexOverflow`].
pub trait Sequence: Copy {
    /// One sample: `u32` for 1-D sequences, `[u32; 2]` for 2-D ones.
    type Sample: Copy;

    /// The point with index `index`.
    fn point(&self, index: u32) -> Self::Sample;

    /// The points `start, start + 1, ..., u32::MAX`, in order.
    fn iter_from(&self, start: u32) -> SequenceIter<Self> {
        SequenceIter {
            sequence: *self,
            next: u64::from(start),
            end: 1 << 32,
        }
    }

    /// Writes the points `start .. start + out.len()` into `out` (the range form of
    /// [`points_at`](Self::points_at); [`IteratorExt::fill`] is the iterator form).
    ///
    /// # Errors
    /// [`GeneratorError::IndexOverflow`] (writing nothing) if the range runs past
    /// `u32::MAX`.
    fn points_from(&self, start: u32, out: &mut [Self::Sample]) -> Result<(), GeneratorError> {
        let len = u64::try_from(out.len()).map_err(|_| GeneratorError::IndexOverflow)?;
        if u64::from(start) + len > 1 << 32 {
            return Err(GeneratorError::IndexOverflow);
        }
        for (o, p) in out.iter_mut().zip(self.iter_from(start)) {
            *o = p;
        }
        Ok(())
    }

    /// `out[k] = self.point(indices[k])`, or [`LengthError`] (writing nothing).
    fn points_at(&self, indices: &[u32], out: &mut [Self::Sample]) -> Result<(), LengthError> {
        crate::batch::map_slice(indices, out, |i| self.point(i))
    }
}

/// Iterator over a [`Sequence`] from a start index to `u32::MAX`.
#[derive(Clone, Debug)]
pub struct SequenceIter<S> {
    sequence: S,
    // u64 so that the end, 2^32, is representable on every target.
    next: u64,
    end: u64,
}

impl<S: Sequence> Iterator for SequenceIter<S> {
    type Item = S::Sample;

    #[inline]
    fn next(&mut self) -> Option<S::Sample> {
        if self.next >= self.end {
            return None;
        }
        let index = self.next as u32;
        self.next += 1;
        Some(self.sequence.point(index))
    }

    fn size_hint(&self) -> (usize, Option<usize>) {
        let left = self.end - self.next;
        (
            usize::try_from(left).unwrap_or(usize::MAX),
            usize::try_from(left).ok(),
        )
    }
}

/// An extension of [`Iterator`], implemented for every iterator: what every generator
/// can do, written once (fill a caller's buffer, collect into a `heapless::Vec`; see
/// the [module docs](self)). Bring it into scope with
/// `use trisample::generators::IteratorExt as _;`.
pub trait IteratorExt: Iterator + Sized {
    /// Writes the next `out.len()` points into `out`.
    ///
    /// # Errors
    /// [`GeneratorError::Ended`] when the generator ends before `out` is full (a
    /// sequence past index `u32::MAX`, a point set of fewer points); the points it did
    /// yield are in `out`'s first elements then.
    fn fill(&mut self, out: &mut [Self::Item]) -> Result<(), GeneratorError> {
        for (produced, o) in out.iter_mut().enumerate() {
            *o = self.next().ok_or(GeneratorError::Ended { produced })?;
        }
        Ok(())
    }

    /// Every remaining point in a `heapless::Vec` of capacity `N` (an endless
    /// generator must be limited with `take` first).
    ///
    /// # Errors
    /// [`GeneratorError::Length`] if there are more than `N` (`needed` is `N + 1`: the
    /// count is not known without draining the iterator).
    fn collect_heapless<const N: usize>(
        self,
    ) -> Result<heapless::Vec<Self::Item, N>, GeneratorError> {
        collect_heapless(self)
    }
}

impl<I: Iterator> IteratorExt for I {}

/// Collects an iterator into a `heapless::Vec` of capacity `N` ([`IteratorExt::collect_heapless`]).
fn collect_heapless<T, const N: usize>(
    items: impl IntoIterator<Item = T>,
) -> Result<heapless::Vec<T, N>, GeneratorError> {
    let mut out = heapless::Vec::new();
    for item in items {
        out.push(item).map_err(|_| {
            GeneratorError::Length(LengthError {
                needed: N.saturating_add(1),
                given: N,
            })
        })?;
    }
    Ok(out)
}
