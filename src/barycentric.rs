//! Barycentric coordinates in 0.32 and 0.64 fixed point whose sum is exactly one.
//!
//! A point of the reference triangle is `b0·A + b1·B + b2·C` with `b0 + b1 + b2 = 1`.
//! The coordinates are unsigned fixed-point fractions ([`U0F32`], [`U0F64`]): the value
//! of raw bits `r` is `r / 2^32` (or `r / 2^64`). The constructors only accept triples
//! whose raw bits add up to exactly `2^32` (`2^64`), so every value of these types is a
//! point of the closed triangle, and code that receives one never has to renormalise.
//!
//! A coordinate equal to one is not representable in `U0.32`, so the three vertices
//! themselves (and only they) cannot be expressed; every other point of the closed
//! triangle can, including the rest of its edges.

use fixed::types::{U0F32, U0F64};

/// Why a triple or pair of coordinates was refused by a `Barycentric` constructor.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[non_exhaustive]
pub enum BarycentricError {
    /// The three coordinates do not add up to exactly one.
    SumNotOne,
    /// `b0 + b1` exceeds one: the point lies outside the triangle.
    OutsideTriangle,
    /// The point is a vertex (`b0 = b1 = 0` gives `b2 = 1`), which `U0.32` / `U0.64`
    /// cannot hold.
    Vertex,
}

impl core::fmt::Display for BarycentricError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str(match self {
            Self::SumNotOne => "barycentric coordinates do not sum to exactly one",
            Self::OutsideTriangle => "b0 + b1 exceeds one: the point is outside the triangle",
            Self::Vertex => {
                "the point is a vertex, where one coordinate equals one (not representable)"
            }
        })
    }
}

impl core::error::Error for BarycentricError {}

macro_rules! barycentric_type {
    ($(#[$doc:meta])* $name:ident, $fixed:ty, $raw:ty, $wide:ty) => {
        $(#[$doc])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
        #[cfg_attr(feature = "defmt", derive(defmt::Format))]
        pub struct $name {
            b0: $fixed,
            b1: $fixed,
            b2: $fixed,
        }

        impl Default for $name {
            /// [`CENTROID`](Self::CENTROID).
            fn default() -> Self {
                Self::CENTROID
            }
        }

        impl $name {
            /// The representable point nearest the centroid `(1/3, 1/3, 1/3)`:
            /// `b1 = b2 = ⌊2^BITS/3⌋` and `b0` one unit more (`2^BITS ≡ 1 mod 3`), each
            /// within `2^-BITS` of a third. Also the [`Default`], and the value to fill an
            /// output buffer with before a batch call overwrites it.
            pub const CENTROID: Self = {
                let third = ((1 as $wide) << <$raw>::BITS) / 3;
                let third = third as $raw; // ⌊2^BITS/3⌋ < 2^BITS: exact
                Self::from_bits_unchecked_sum(third + 1, third, third)
            };

            /// Builds from three coordinates; refused with
            /// [`BarycentricError::SumNotOne`] unless they sum to exactly one.
            pub const fn new(b0: $fixed, b1: $fixed, b2: $fixed) -> Result<Self, BarycentricError> {
                match Self::from_bits(b0.to_bits(), b1.to_bits(), b2.to_bits()) {
                    Some(b) => Ok(b),
                    None => Err(BarycentricError::SumNotOne),
                }
            }

            /// Builds from raw bits (`value = bits / 2^BITS`); `None` unless the three
            /// raw values add up to exactly `2^BITS`.
            #[must_use]
            pub const fn from_bits(b0: $raw, b1: $raw, b2: $raw) -> Option<Self> {
                let sum = b0 as $wide + b1 as $wide + b2 as $wide;
                if sum == 1 << <$raw>::BITS {
                    Some(Self::from_bits_unchecked_sum(b0, b1, b2))
                } else {
                    None
                }
            }

            /// Builds from `b0` and `b1`, setting `b2 = 1 - b0 - b1` exactly.
            ///
            /// # Errors
            /// [`BarycentricError::OutsideTriangle`] when `b0 + b1 > 1`, and
            /// [`BarycentricError::Vertex`] when `b0 = b1 = 0` (then `b2` would be one).
            pub const fn from_b0_b1(b0: $fixed, b1: $fixed) -> Result<Self, BarycentricError> {
                let sum = b0.to_bits() as $wide + b1.to_bits() as $wide;
                if sum > 1 << <$raw>::BITS {
                    Err(BarycentricError::OutsideTriangle)
                } else if sum == 0 {
                    Err(BarycentricError::Vertex)
                } else {
                    // 2^BITS - sum, computed modulo 2^BITS (sum == 2^BITS gives 0).
                    let b2 = (sum as $raw).wrapping_neg();
                    Ok(Self::from_bits_unchecked_sum(b0.to_bits(), b1.to_bits(), b2))
                }
            }

            /// Crate-internal constructor for triples whose sum is one by construction
            /// (the sampling maps prove it; tests check it on every input).
            pub(crate) const fn from_bits_unchecked_sum(b0: $raw, b1: $raw, b2: $raw) -> Self {
                Self {
                    b0: <$fixed>::from_bits(b0),
                    b1: <$fixed>::from_bits(b1),
                    b2: <$fixed>::from_bits(b2),
                }
            }

            /// The weight of vertex `A = (1, 0)`.
            #[must_use]
            pub const fn b0(&self) -> $fixed {
                self.b0
            }

            /// The weight of vertex `B = (0, 1)`.
            #[must_use]
            pub const fn b1(&self) -> $fixed {
                self.b1
            }

            /// The weight of vertex `C = (0, 0)`.
            #[must_use]
            pub const fn b2(&self) -> $fixed {
                self.b2
            }

            /// The three coordinates `[b0, b1, b2]`.
            #[must_use]
            pub const fn to_array(&self) -> [$fixed; 3] {
                [self.b0, self.b1, self.b2]
            }

            /// The raw bits of `[b0, b1, b2]`; they add up to exactly `2^BITS`.
            #[must_use]
            pub const fn to_bits(&self) -> [$raw; 3] {
                [self.b0.to_bits(), self.b1.to_bits(), self.b2.to_bits()]
            }

            /// `2^BITS` as `f64` (exact: a power of two).
            const ONE_F64: f64 = (1u128 << <$raw>::BITS) as f64;

            /// `[b0, b1, b2]` as `f64`, each correctly rounded (exact for the 32-bit
            /// type).
            #[must_use]
            pub fn to_f64(&self) -> [f64; 3] {
                self.to_bits().map(|r| r as f64 / Self::ONE_F64)
            }

            /// `[b0, b1, b2]` as `f32`, each correctly rounded from the exact value.
            /// Their `f32` sum is within a few units in the last place of one.
            #[must_use]
            pub fn to_f32(&self) -> [f32; 3] {
                // r·2^-BITS in f64 is exact for 32 bits; for 64 bits the f64 rounding
                // then the f32 one can differ from a single rounding only on exact ties
                // of the f32 grid, which an f64-rounded value cannot straddle.
                self.to_f64().map(|x| x as f32)
            }

            /// The nearest valid point to `b0`, `b1` (and `b2 = 1 - b0 - b1`), total on
            /// every input: each is clamped into `[0, 1]` (NaN counts as 0) and truncated
            /// to fixed point; a pair with `b0 + b1 > 1` is projected onto the edge
            /// `b2 = 0` by lowering `b1`; the vertex `C` (`b0 = b1 = 0`, not
            /// representable) becomes the point one unit from it along `CA`.
            #[must_use]
            pub fn from_f64(b0: f64, b1: f64) -> Self {
                // Float-to-int `as` saturates and sends NaN to 0: ⌊x·2^BITS⌋ clamped.
                let b0 = (b0 * Self::ONE_F64) as $raw;
                // b0 + b1 <= 2^BITS: cap b1 at 2^BITS - b0, computed one size wider
                // because for b0 = 0 the cap does not fit (a wrapped cap of 0 would
                // discard b1).
                let cap = (1 as $wide << <$raw>::BITS) - b0 as $wide;
                let b1 = ((b1 * Self::ONE_F64) as $raw as $wide).min(cap) as $raw;
                let (b0, b1) = if b0 == 0 && b1 == 0 { (1, 0) } else { (b0, b1) };
                let b2 = b0.wrapping_add(b1).wrapping_neg();
                // The sum is 2^BITS by construction; `from_bits` re-checks it.
                match Self::from_bits(b0, b1, b2) {
                    Some(b) => b,
                    None => Self::from_bits_unchecked_sum(1, 0, <$raw>::MAX),
                }
            }

            /// [`from_f64`](Self::from_f64) for `f32` coordinates (converted exactly).
            #[must_use]
            pub fn from_f32(b0: f32, b1: f32) -> Self {
                Self::from_f64(f64::from(b0), f64::from(b1))
            }
        }
    };
}

barycentric_type!(
    /// Barycentric coordinates `(b0, b1, b2)` in `U0.32` that sum to exactly one.
    ///
    /// `b0`, `b1`, `b2` weight the vertices `A`, `B`, `C` of the triangle. The raw bits
    /// add up to exactly `2^32`; the type cannot hold anything else.
    Barycentric,
    U0F32,
    u32,
    u64
);

barycentric_type!(
    /// Barycentric coordinates `(b0, b1, b2)` in `U0.64` that sum to exactly one; the
    /// output of the 64-bit (32-digit) Basu–Owen mapping.
    Barycentric64,
    U0F64,
    u64,
    u128
);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn constructors_enforce_the_exact_sum() {
        let half = U0F32::from_bits(1 << 31);
        let quarter = U0F32::from_bits(1 << 30);
        let b = Barycentric::new(half, quarter, quarter).unwrap();
        assert_eq!(b.to_bits(), [1 << 31, 1 << 30, 1 << 30]);
        assert_eq!(
            Barycentric::new(half, quarter, half),
            Err(BarycentricError::SumNotOne)
        );
        assert_eq!(Barycentric::from_bits(0, 0, 0), None);
        assert_eq!(
            Barycentric::from_b0_b1(half, quarter).unwrap().b2(),
            quarter
        );
        // The edge b0 + b1 = 1 is representable (b2 = 0) ...
        assert_eq!(
            Barycentric::from_b0_b1(half, half).unwrap().to_bits(),
            [1 << 31, 1 << 31, 0]
        );
        // ... the outside and vertex C are not.
        assert_eq!(
            Barycentric::from_b0_b1(half, U0F32::from_bits((1 << 31) + 1)),
            Err(BarycentricError::OutsideTriangle)
        );
        assert_eq!(
            Barycentric::from_b0_b1(U0F32::ZERO, U0F32::ZERO),
            Err(BarycentricError::Vertex)
        );
        assert_eq!(
            Barycentric64::from_bits(u64::MAX, 1, 0).unwrap().to_bits(),
            [u64::MAX, 1, 0]
        );
        assert_eq!(Barycentric64::from_bits(u64::MAX, 1, 1), None);
    }
}
