//! Shared test helpers: the tests' one random source, and references that never call
//! the library's mapping code (independent ports of the seed document's definitions,
//! in exact integer arithmetic).
#![allow(dead_code)]

use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64;

/// The tests' one random source for their inputs: PCG-64 (`rand_pcg`), independent of
/// the crate under test (whose own `Pcg32` appears in the tests only as an API under
/// test). Draw from it with `rand::Rng` (`random::<u32>()`, `random::<f32>()`: 24 bits
/// in `[0, 1)`, `random_range`) or `rand::RngCore` (`next_u32`, `next_u64`).
pub type TestRng = Pcg64;

/// The random source with a fixed seed, so that a failure reproduces.
pub fn rng(seed: u64) -> TestRng {
    Pcg64::seed_from_u64(seed)
}

/// Draw `n` random `u32` values.
pub fn random_u32s(seed: u64, n: usize) -> impl Iterator<Item = u32> {
    let mut r = rng(seed);
    (0..n).map(move |_| r.random())
}

/// The exact result of the seed's reference loop, `LowDiscrepancySampleTriangle`.
///
/// The loop keeps the three corners A, B, C in (b0, b1); every corner coordinate after
/// `k` halvings is a multiple of `2^-k`, so with `digits` digits all values are exact
/// integers in units of `2^-digits`. The final centroid is `(A + B + C) / 3`, returned
/// as the numerators `[n0, n1, n2]` over the common denominator `3 · 2^digits` (so
/// `n0 + n1 + n2 = 3 · 2^digits` exactly).
pub fn seed_loop_exact(u: u64, digits: u32) -> [i128; 3] {
    let one: i128 = 1 << digits;
    let (mut a, mut b, mut c) = ((one, 0i128), (0i128, one), (0i128, 0i128));
    let half = |p: (i128, i128), q: (i128, i128)| ((p.0 + q.0) / 2, (p.1 + q.1) / 2);
    for i in 0..digits {
        let d = (u >> (2 * (digits - 1 - i))) & 3;
        let (an, bn, cn) = match d {
            0 => (half(b, c), half(a, c), half(a, b)),
            1 => (a, half(a, b), half(a, c)),
            2 => (half(b, a), b, half(b, c)),
            _ => (half(c, a), half(c, b), c),
        };
        a = an;
        b = bn;
        c = cn;
    }
    let n0 = a.0 + b.0 + c.0;
    let n1 = a.1 + b.1 + c.1;
    [n0, n1, 3 * one - n0 - n1]
}

/// `|raw / 2^(2·digits) - n / (3 · 2^digits)|` measured in units of the last place of
/// the fixed-point value, times 3 (so the "within one ulp" test is `< 3`).
pub fn error_in_thirds_of_ulp(raw: u128, n: i128, digits: u32) -> i128 {
    (3 * raw as i128 - (n << digits)).abs()
}

/// The level-`k` cell of a point given by raw 0.32 coordinates: the floors
/// `(⌊2^k b0⌋, ⌊2^k b1⌋, ⌊2^k b2⌋)`, which identify the cell for interior points.
pub fn level_cell(bits: [u32; 3], k: u32) -> (u32, u32, u32) {
    if k == 0 {
        return (0, 0, 0);
    }
    (
        bits[0] >> (32 - k),
        bits[1] >> (32 - k),
        bits[2] >> (32 - k),
    )
}

/// Base-4 van der Corput, written the slow way: reverse the base-4 digits of `i`.
pub fn van_der_corput_base4_plain(i: u32) -> u32 {
    let mut out = 0u32;
    let mut i = i;
    for _ in 0..16 {
        out = (out << 2) | (i & 3);
        i >>= 2;
    }
    out
}
