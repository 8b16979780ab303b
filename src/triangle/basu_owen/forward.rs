//! Sample → centroid of its level-`D` cell, as a closed form.
//!
//! # Derivation
//!
//! Write the current sub-triangle as `A = C + (s, 0)`, `B = C + (0, s)` in `(b0, b1)`
//! coordinates, with corner `C = (x, y)` and a *signed* side `s`: the start is
//! `C = (0, 0)`, `s = 1`. The reference loop's four rules (Pharr's note) then read
//!
//! | digit | bits | new corner `C'`        | new side `s'` |
//! |-------|------|------------------------|---------------|
//! | 0     | `00` | `C + (s/2, s/2)`       | `-s/2`        |
//! | 1     | `01` | `C + (s/2, 0)`         | `s/2`         |
//! | 2     | `10` | `C + (0, s/2)`         | `s/2`         |
//! | 3     | `11` | `C`                    | `s/2`         |
//!
//! (for digit 0, `C' = (A + B)/2` and `A' - C' = (B + C)/2 - (A + B)/2 = (-s/2, 0)`).
//! So `x` moves by `s/2` exactly when the digit's high bit is 0, `y` when its low bit
//! is 0, and only the centre digit 0 flips the orientation. After `k` digits
//! `s = (-1)^(z_k) 2^-k` with `z_k` the number of zero digits among the first `k`.
//! With `j` the position of a digit counted from the least significant (`j = D-1` is
//! the first digit used), digit `j` moves the corner by `±2^(j-D)`, with sign
//! `(-1)^(parity of zero digits above j)`:
//!
//! ```text
//! x · 2^D = Σ_j  h_j · (-1)^(f_j) · 2^j      h_j = [high bit of digit j is 0]
//! y · 2^D = Σ_j  l_j · (-1)^(f_j) · 2^j      l_j = [low bit of digit j is 0]
//!                                            f_j = XOR of z_i = h_i·l_i over i > j
//! ```
//!
//! With `h`, `l`, `f` as bit masks this is `x·2^D = (h & !f) - (h & f) = h - 2(h & f)`:
//! one unzip gathers `h` and `l` (of the complemented sample) into the two halves of a
//! word, a suffix-XOR scan of `h & l` gives `f`, and two subtractions give `x` and `y`.
//! The centroid adds `s_final/3 = ±2^-D/3` to both, with the sign `(-1)^(parity of all
//! zero digits)`.
//!
//! # Rounding and the exact sum
//!
//! The exact centroid is `(3X ± 1) / (3·2^D)` for an integer `X`; in `0.2D` fixed point
//! that is `X·2^D ± 2^D/3`. `b0` and `b1` add the nearest integer to `±2^D/3`
//! (`THIRD = 0x55…55`, an error of 1/3 unit in the last place) and `b2` is
//! `2^(2D) - b0 - b1`, so the raw sum is exactly `2^(2D)` and `b2`'s error is 2/3 of a
//! unit: every coordinate is within one unit in the last place of the exact value.
//! All arithmetic wraps modulo `2^(2D)`; the true results lie strictly inside
//! `(0, 2^(2D))`, so the wrapped values are the true ones.

use crate::barycentric::{Barycentric, Barycentric64};
use crate::bits::{unzip_u32, unzip_u64, xor_scan_down_u32, xor_scan_down_u64};

macro_rules! forward_map {
    ($(#[$doc:meta])* $name:ident, $word:ty, $out:ty, $unzip:ident, $scan:ident, $third:expr) => {
        $(#[$doc])*
        #[inline]
        #[must_use]
        pub const fn $name(u: $word) -> $out {
            const HALF: u32 = <$word>::BITS / 2;
            const HIGH: $word = <$word>::MAX << HALF;
            // High half: h_j (digit j's high bit is 0); low half: l_j (low bit is 0).
            let v = $unzip(!u);
            let h = v & HIGH; // h_j at bit HALF + j: the weight 2^j already scaled by 2^D
            let l = v << HALF; // l_j at bit HALF + j
            // Bit HALF + j of `scan`: parity of the zero digits at positions >= j. Every
            // bit below HALF: the parity of *all* zero digits (`h & l` has no bits there,
            // so the suffix parity is the total), i.e. whether the final cell is inverted.
            let scan = $scan(h & l);
            // x·2^D = h - 2(h & flip) with flip = scan >> 1 (the parity above j, the
            // orientation in force when digit j is used), plus ±THIRD for the centroid.
            // Invariant: (h & (scan >> 1)) << 1 == (h << 1) & scan, because h's top bit
            // meets flip's top bit, which is 0, and h << 1 is 0 below HALF + 1; and
            // TWO_THIRDS & scan is 2·THIRD exactly when the cell is inverted, turning
            // +THIRD into -THIRD. So one mask-and-subtract does both (checked against the
            // reference loop on 10^7 inputs, tests/basu_owen_reference.rs, and by the round
            // trip with the independent inverse on all 2^32, tests/basu_owen_exhaustive.rs).
            const TWO_THIRDS: $word = 2 * $third;
            let b0 = h.wrapping_add($third).wrapping_sub(((h << 1) | TWO_THIRDS) & scan);
            let b1 = l.wrapping_add($third).wrapping_sub(((l << 1) | TWO_THIRDS) & scan);
            let b2 = b0.wrapping_add(b1).wrapping_neg();
            <$out>::from_bits_unchecked_sum(b0, b1, b2)
        }
    };
}

forward_map!(
    /// The Basu–Owen mapping: a 32-bit sample (16 base-4 digits, most significant first)
    /// to the barycentric centroid of the level-16 sub-triangle its digits select.
    ///
    /// Branch-free and loop-free: about forty integer operations. Every `u32` is valid
    /// input; the result is strictly inside the triangle, its coordinates sum to exactly
    /// one, and each is within one unit in the last place (`2^-32`) of the exact centroid.
    /// The map is a bijection from `u32` onto the `4^16` cells; [`invert`](super::invert)
    /// undoes it.
    ///
    /// ```
    /// use trisample::basu_owen;
    /// // Digit 1 everywhere: the corner cell at vertex A.
    /// let b = basu_owen::sample(0x5555_5555);
    /// assert!(b.b0().to_num::<f64>() > 0.9999);
    /// assert_eq!(basu_owen::invert(b), 0x5555_5555);
    /// ```
    sample,
    u32,
    Barycentric,
    unzip_u32,
    xor_scan_down_u32,
    0x5555_u32
);

forward_map!(
    /// The 64-bit Basu–Owen mapping: 32 base-4 digits, cells of side `2^-32`, centroid in
    /// `U0.64` with the same guarantees as [`sample`] (exact sum, each coordinate within
    /// `2^-64` of the exact centroid, a bijection undone by [`invert_64`](super::invert_64)).
    sample_64,
    u64,
    Barycentric64,
    unzip_u64,
    xor_scan_down_u64,
    0x5555_5555_u64
);

/// Samples per block of [`sample_blocked`]: its passes keep their `u16` lanes in
/// stack arrays of this length (3 · 128 bytes), small enough to stay in L1.
const BLOCK: usize = 64;

/// [`sample`] over a slice, computed in 16-bit lanes after the unzip (`out.len()` must
/// equal `samples.len()`; [`super::sample_slice`] checks it). Bit-identical to
/// `sample` on every input (tested on all 2^32 inputs, `tests/basu_owen_exhaustive.rs`).
///
/// # Derivation (the 16-bit form of [`sample`])
///
/// After the unzip `v = H·2^16 + L` with `H`, `L` the 16-bit masks `h_j`, `l_j`. In
/// `sample`, `h = H·2^16`, `l = L·2^16` and `h & l` has no bits below 16, so
/// `scan = S·2^16 + (p ? 0xFFFF : 0)`, with `S` the 16-bit suffix parity of `H & L` and
/// `p` its bit 0 (the parity of all zero digits). Splitting every word into halves:
///
/// - `b0 = h + THIRD - (((h << 1) | TWO_THIRDS) & scan)`: the low half is
///   `0x5555 - (p ? 0xAAAA : 0)`, i.e. `0x5555` or, with a borrow of one from the high
///   half, `0xAAAB`; the high half is `H - ((H << 1) & S) - p` (mod 2^16).
/// - `b1`: the same with `L`.
/// - `b2 = -(b0 + b1)`: the low halves add to `0xAAAA` (`p = 0`) or `2^16 + 0x5556`
///   (`p = 1`), so `b2`'s low half is `0x5556` or `0xAAAA` and its high half
///   `-(hi0 + hi1) - 1 - p = !(hi0 + hi1) - p`.
///
/// With `m = -p` (`0` or `0xFFFF`) the low halves are `0x5555 ^ (m & 0xFFFE)` and
/// `0x5556 ^ (m & 0xFFFC)`. The scan and the combination need only 16-bit lanes, twice
/// as many per vector register as `sample`'s 32-bit words, and so does most of the
/// unzip ([`unzip_halves`]); only the split of the 32-bit input into halves and the
/// interleaved `Barycentric` stores stay 32-bit. Four passes over a block, each a plain
/// loop over arrays of one lane width, let the compiler vectorize each at its own width
/// (a loop that reads `u32` runs at the 32-bit width throughout).
pub(super) fn sample_blocked(samples: &[u32], out: &mut [Barycentric]) {
    blocked(
        samples,
        |u| u,
        out,
        |a, b, m| {
            let low01 = u32::from(0x5555 ^ (m & 0xFFFE));
            let low2 = u32::from(0x5556 ^ (m & 0xFFFC));
            Barycentric::from_bits_unchecked_sum(
                (u32::from(a) << 16) | low01,
                (u32::from(b) << 16) | low01,
                (u32::from(high_b2(a, b, m)) << 16) | low2,
            )
        },
    );
}

/// [`unzip_u32`] of the word `hi·2^16 + lo` in 16-bit lanes: `(H, L)`, its high and
/// low halves (the odd bits of the word, and the even bits, in order).
///
/// Invariant: the first three delta swaps of `unzip_u32` (shifts 1, 2, 4, masks
/// `0x2222…`, `0x0C0C…`, `0x00F0…`) never move a bit across a 16-bit boundary, so they
/// are the same swaps on each half: afterwards each half holds its own even bits in its
/// low byte and its odd bits in its high byte. The last swap (shift 8, mask `0xFF00`)
/// only exchanges the lower half's high byte with the upper half's low byte, so `L` is
/// the two low bytes (the lower half's first) and `H` the two high bytes. Checked equal
/// to `unzip_u32` by test (and the blocked slice on every `u32`).
#[inline(always)]
pub(super) const fn unzip_halves(hi: u16, lo: u16) -> (u16, u16) {
    let (a, b) = (unzip_u16_bytes(lo), unzip_u16_bytes(hi));
    ((a >> 8) | (b & 0xFF00), (a & 0x00FF) | (b << 8))
}

/// The delta swaps of `unzip_u32` that stay within 16 bits: even bits of `x` to its low
/// byte, odd bits to its high byte, in order.
#[inline(always)]
const fn unzip_u16_bytes(mut x: u16) -> u16 {
    let mut t = (x ^ (x >> 1)) & 0x2222;
    x ^= t ^ (t << 1);
    t = (x ^ (x >> 2)) & 0x0C0C;
    x ^= t ^ (t << 2);
    t = (x ^ (x >> 4)) & 0x00F0;
    x ^ t ^ (t << 4)
}

/// The high half of `b2` from those of `b0`, `b1` and `m = -p` (the derivation above).
#[inline(always)]
pub(super) const fn high_b2(a: u16, b: u16, m: u16) -> u16 {
    (!a.wrapping_add(b)).wrapping_add(m)
}

/// The four passes of [`sample_blocked`] over `input` converted by `to_u32`, with
/// `emit(hi0, hi1, m)` producing each output from the high halves of `b0`, `b1` and
/// `m = -p` (`0` or `0xFFFF`). `out.len()` must equal `input.len()`.
#[inline(always)]
pub(super) fn blocked<I: Copy, O>(
    input: &[I],
    to_u32: impl Fn(I) -> u32,
    out: &mut [O],
    emit: impl Fn(u16, u16, u16) -> O,
) {
    blocked_into(
        input,
        to_u32,
        out.chunks_mut(BLOCK),
        |out: &mut [O], hi, lo, m| {
            for (((o, &a), &b), &mm) in out.iter_mut().zip(hi).zip(lo).zip(m) {
                *o = emit(a, b, mm);
            }
        },
    );
}

/// [`super::sample_slice_soa`]'s blocked form: the same passes as [`sample_blocked`] with the
/// three coordinates stored to three slices (each `samples.len()` long; checked by the
/// caller), which needs no interleaving shuffles.
pub(super) fn sample_blocked_soa(samples: &[u32], out: [&mut [u32]; 3]) {
    let [b0, b1, b2] = out;
    let chunks = b0
        .chunks_mut(BLOCK)
        .zip(b1.chunks_mut(BLOCK))
        .zip(b2.chunks_mut(BLOCK));
    blocked_into(
        samples,
        |u| u,
        chunks,
        |((o0, o1), o2), hi, lo, m| {
            let lanes = hi.iter().zip(lo).zip(m);
            for (((x0, x1), x2), ((&a, &b), &mm)) in o0.iter_mut().zip(o1).zip(o2).zip(lanes) {
                let low01 = u32::from(0x5555 ^ (mm & 0xFFFE));
                let low2 = u32::from(0x5556 ^ (mm & 0xFFFC));
                *x0 = (u32::from(a) << 16) | low01;
                *x1 = (u32::from(b) << 16) | low01;
                *x2 = (u32::from(high_b2(a, b, mm)) << 16) | low2;
            }
        },
    );
}

/// Passes 1 to 3 of [`blocked`] on each block of `input`, then `emit_block(chunk, hi,
/// lo, m)` with the block's output chunk (the next item of `out_chunks`, which yields
/// one chunk per block of [`BLOCK`] inputs) and the lane arrays (only the first
/// `block.len()` lanes are the block's).
#[inline(always)]
fn blocked_into<I: Copy, C>(
    input: &[I],
    to_u32: impl Fn(I) -> u32,
    out_chunks: impl Iterator<Item = C>,
    mut emit_block: impl FnMut(C, &[u16; BLOCK], &[u16; BLOCK], &[u16; BLOCK]),
) {
    // Reused by every block (zeroed once); past the end of a short last block pass 2
    // works on stale lanes whose results are never read.
    let mut hi = [0u16; BLOCK];
    let mut lo = [0u16; BLOCK];
    let mut m = [0u16; BLOCK];
    for (block, out) in input.chunks(BLOCK).zip(out_chunks) {
        // Pass 1 (32-bit lanes): the complemented sample, split into halves.
        for ((h, l), &u) in hi.iter_mut().zip(lo.iter_mut()).zip(block) {
            let w = !to_u32(u);
            *h = (w >> 16) as u16;
            *l = w as u16;
        }
        // Pass 2 (16-bit lanes): the unzip, in place: `hi`, `lo` become `H`, `L`.
        for (h, l) in hi.iter_mut().zip(lo.iter_mut()) {
            (*h, *l) = unzip_halves(*h, *l);
        }
        // Pass 3 (16-bit lanes): the scan and the high halves of b0 and b1, in place;
        // `m` is -p.
        for ((h, l), m) in hi.iter_mut().zip(lo.iter_mut()).zip(m.iter_mut()) {
            let (hh, ll) = (*h, *l);
            let mut s = hh & ll;
            s ^= s >> 1;
            s ^= s >> 2;
            s ^= s >> 4;
            s ^= s >> 8;
            let mm = (s & 1).wrapping_neg();
            *h = hh.wrapping_sub((hh << 1) & s).wrapping_add(mm);
            *l = ll.wrapping_sub((ll << 1) & s).wrapping_add(mm);
            *m = mm;
        }
        // Pass 4 (32-bit lanes): the outputs.
        emit_block(out, &hi, &lo, &m);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unzip_halves_is_unzip_u32() {
        let stride = if cfg!(miri) { (1 << 20) + 7 } else { 257 };
        for x in (0..=u32::MAX)
            .step_by(stride)
            .chain([0, 1, 2, u32::MAX, 0x8000_0000])
        {
            let v = unzip_u32(x);
            assert_eq!(
                unzip_halves((x >> 16) as u16, x as u16),
                ((v >> 16) as u16, v as u16),
                "x = {x:#x}"
            );
        }
        for i in 0..32 {
            let v = unzip_u32(1 << i);
            assert_eq!(
                unzip_halves((1u32 << i >> 16) as u16, (1u32 << i) as u16),
                ((v >> 16) as u16, v as u16)
            );
        }
    }
}
