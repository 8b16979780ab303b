//! `Barycentric` / `Barycentric64` constructors against the exact-sum rule in integers.

use trisample::fixed::types::{U0F32, U0F64};
use trisample::{Barycentric, Barycentric64, BarycentricError};

const ONE_32: u64 = 1 << 32;
const ONE_64: u128 = 1 << 64;

/// Any two raw words as a valid point: `(x, y)` if `x + y <= 1`, else the point mirrored
/// through the midpoint of the hypotenuse, `(1 - x, 1 - y)`; the vertex `C` (both zero)
/// becomes the nearest representable point. Gives every point of the triangle, edges
/// and extreme coordinates included, from unconstrained fuzz input.
pub fn point(x: u32, y: u32) -> Barycentric {
    let (x, y) = if u64::from(x) + u64::from(y) > ONE_32 {
        (x.wrapping_neg(), y.wrapping_neg())
    } else {
        (x, y)
    };
    let (x, y) = if x == 0 && y == 0 { (1, 0) } else { (x, y) };
    Barycentric::from_b0_b1(U0F32::from_bits(x), U0F32::from_bits(y))
        .expect("the folded pair is inside and not a vertex")
}

/// The 64-bit form of [`point`].
pub fn point_64(x: u64, y: u64) -> Barycentric64 {
    let (x, y) = if u128::from(x) + u128::from(y) > ONE_64 {
        (x.wrapping_neg(), y.wrapping_neg())
    } else {
        (x, y)
    };
    let (x, y) = if x == 0 && y == 0 { (1, 0) } else { (x, y) };
    Barycentric64::from_b0_b1(U0F64::from_bits(x), U0F64::from_bits(y))
        .expect("the folded pair is inside and not a vertex")
}

/// `from_bits` and `new` accept exactly the triples whose raw sum is `2^32`, and keep them
/// unchanged; `from_b0_b1` refuses `b0 + b1 > 1` and the vertex, and otherwise completes
/// `b2 = 1 - b0 - b1` exactly.
pub fn constructors(b0: u32, b1: u32, b2: u32) {
    let sum = u64::from(b0) + u64::from(b1) + u64::from(b2);
    let fixed = [b0, b1, b2].map(U0F32::from_bits);
    match Barycentric::from_bits(b0, b1, b2) {
        Some(b) => {
            assert_eq!(sum, ONE_32);
            assert_eq!(b.to_bits(), [b0, b1, b2]);
            assert_eq!(b.to_array(), fixed);
            assert_eq!([b.b0(), b.b1(), b.b2()], fixed);
            assert_eq!(Barycentric::new(fixed[0], fixed[1], fixed[2]), Ok(b));
        }
        None => {
            assert_ne!(sum, ONE_32);
            assert_eq!(
                Barycentric::new(fixed[0], fixed[1], fixed[2]),
                Err(BarycentricError::SumNotOne)
            );
        }
    }
    let pair = u64::from(b0) + u64::from(b1);
    match Barycentric::from_b0_b1(fixed[0], fixed[1]) {
        Ok(b) => {
            assert!(pair <= ONE_32 && pair != 0);
            let [r0, r1, r2] = b.to_bits();
            assert_eq!((r0, r1, u64::from(r2)), (b0, b1, ONE_32 - pair));
        }
        Err(BarycentricError::OutsideTriangle) => assert!(pair > ONE_32),
        Err(BarycentricError::Vertex) => assert_eq!(pair, 0),
        Err(e) => panic!("from_b0_b1: undocumented error {e:?}"),
    }
}

/// The same rules for `Barycentric64`.
pub fn constructors_64(b0: u64, b1: u64, b2: u64) {
    let sum = u128::from(b0) + u128::from(b1) + u128::from(b2);
    let fixed = [b0, b1, b2].map(U0F64::from_bits);
    match Barycentric64::from_bits(b0, b1, b2) {
        Some(b) => {
            assert_eq!(sum, ONE_64);
            assert_eq!(b.to_bits(), [b0, b1, b2]);
            assert_eq!(b.to_array(), fixed);
            assert_eq!(Barycentric64::new(fixed[0], fixed[1], fixed[2]), Ok(b));
        }
        None => {
            assert_ne!(sum, ONE_64);
            assert_eq!(
                Barycentric64::new(fixed[0], fixed[1], fixed[2]),
                Err(BarycentricError::SumNotOne)
            );
        }
    }
    let pair = u128::from(b0) + u128::from(b1);
    match Barycentric64::from_b0_b1(fixed[0], fixed[1]) {
        Ok(b) => {
            assert!(pair <= ONE_64 && pair != 0);
            let [r0, r1, r2] = b.to_bits();
            assert_eq!((r0, r1, u128::from(r2)), (b0, b1, ONE_64 - pair));
        }
        Err(BarycentricError::OutsideTriangle) => assert!(pair > ONE_64),
        Err(BarycentricError::Vertex) => assert_eq!(pair, 0),
        Err(e) => panic!("from_b0_b1: undocumented error {e:?}"),
    }
}

/// A point's raw coordinates add up to exactly one.
pub fn assert_exact_sum(b: Barycentric) {
    let s: u64 = b.to_bits().iter().map(|&x| u64::from(x)).sum();
    assert_eq!(s, ONE_32, "{b:?}");
}
