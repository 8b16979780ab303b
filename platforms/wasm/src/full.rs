//! The exports beyond the core pair: batches, 64-bit and `f32` forms, generators, cell
//! counts and the golden vectors.
#![allow(clippy::missing_safety_doc)]

use super::write_words;
use trisample::basu_owen;
use trisample::generators::random::Pcg32;

/// Reads word `i` at `p`.
unsafe fn read(p: *const u32, i: u32) -> u32 {
    // SAFETY: the caller of the export guarantees the buffer's length.
    unsafe { p.add(i as usize).read_unaligned() }
}

/// `sample` over `n` samples at `samples`; writes `3n` words at `out`.
///
/// # Safety
/// `samples` holds `n` words, `out` has room for `3n`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn sample_batch(samples: *const u32, n: u32, out: *mut u32) {
    for i in 0..n {
        let b = basu_owen::sample(unsafe { read(samples, i) }).to_bits();
        unsafe { write_words(out.add(3 * i as usize), &b) };
    }
}

/// `invert` over `n` points (3 words each) at `points`; writes `n` samples at `out`
/// (`u32::MAX` for a point whose words do not sum to 2^32). Returns how many points
/// were invalid.
///
/// # Safety
/// `points` holds `3n` words, `out` has room for `n`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn invert_batch(points: *const u32, n: u32, out: *mut u32) -> u32 {
    let mut invalid = 0;
    for i in 0..n {
        let w = |k| unsafe { read(points, 3 * i + k) };
        let u = match trisample::Barycentric::from_bits(w(0), w(1), w(2)) {
            Some(b) => basu_owen::invert(b),
            None => {
                invalid += 1;
                u32::MAX
            }
        };
        unsafe { write_words(out.add(i as usize), &[u]) };
    }
    invalid
}

/// `basu_owen::sample_64` of `hi·2^32 + lo`: writes 6 words (b0, b1, b2, each high
/// word first).
///
/// # Safety
/// `out` has room for 6 words.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn sample_64(hi: u32, lo: u32, out: *mut u32) {
    let b = basu_owen::sample_64(u64::from(hi) << 32 | u64::from(lo)).to_bits();
    let words = b.map(|x| [(x >> 32) as u32, x as u32]);
    unsafe { write_words(out, words.as_flattened()) };
}

/// `basu_owen::sample_f32(u)`: writes 3 `f32` at `out`.
///
/// # Safety
/// `out` has room for 3 words.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn sample_f32(u: f32, out: *mut u32) {
    unsafe { write_words(out, &basu_owen::sample_f32(u).map(f32::to_bits)) };
}

/// `basu_owen::invert_f32(b0, b1)`.
#[unsafe(no_mangle)]
pub extern "C" fn invert_f32(b0: f32, b1: f32) -> f32 {
    basu_owen::invert_f32([b0, b1, 1.0 - b0 - b1])
}

/// Point sets the page can draw, by number: 0 base-4 van der Corput, 1 `Pcg32` random
/// samples (seed `seed`, stream 54), 2 base-4 van der Corput with a base-4 Owen scramble
/// seeded by `seed`. Writes samples `0..n` at `out`; returns 0, or 1 for an unknown
/// generator.
///
/// # Safety
/// `out` has room for `n` words.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn generate(generator: u32, seed: u32, n: u32, out: *mut u32) -> u32 {
    use trisample::generators::radical_inverse::van_der_corput_base4;
    use trisample::generators::scramble::owen_base4;
    let mut rng = Pcg32::new(u64::from(seed), 54);
    for i in 0..n {
        let u = match generator {
            0 => van_der_corput_base4(i),
            1 => rng.next_u32(),
            2 => owen_base4(van_der_corput_base4(i), seed),
            _ => return 1,
        };
        unsafe { write_words(out.add(i as usize), &[u]) };
    }
    0
}

/// The cell check for `n` points (3 words each) at `points` at level `k` (`k <= 8`):
/// how many of the `4^k` level-`k` cells hold exactly one point. A point's level-`k`
/// cell is the top `2k` bits of its inverse. `counts` is room for `4^k` words of counters.
///
/// # Safety
/// `points` holds `3n` words, `counts` has room for `4^k` words.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn cells_with_one_point(
    points: *const u32,
    n: u32,
    k: u32,
    counts: *mut u32,
) -> u32 {
    let k = k.clamp(1, 8);
    let cells = 1u32 << (2 * k);
    for c in 0..cells {
        unsafe { write_words(counts.add(c as usize), &[0]) };
    }
    for i in 0..n {
        let w = |j| unsafe { read(points, 3 * i + j) };
        if let Some(b) = trisample::Barycentric::from_bits(w(0), w(1), w(2)) {
            let cell = basu_owen::invert(b) >> (32 - 2 * k);
            let c = unsafe { read(counts, cell) };
            unsafe { write_words(counts.add(cell as usize), &[c.wrapping_add(1)]) };
        }
    }
    (0..cells)
        .filter(|&c| unsafe { read(counts, c) } == 1)
        .count() as u32
}

/// Writes the golden vectors (the text of `tests/golden/vectors.txt`) as UTF-8 at
/// `out`; returns the length, or `u32::MAX` when `capacity` bytes are not enough.
///
/// # Safety
/// `out` has room for `capacity` bytes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn golden(out: *mut u8, capacity: u32) -> u32 {
    struct Sink {
        out: *mut u8,
        len: usize,
        capacity: usize,
    }
    impl core::fmt::Write for Sink {
        fn write_str(&mut self, s: &str) -> core::fmt::Result {
            if self.len + s.len() > self.capacity {
                return Err(core::fmt::Error);
            }
            for (i, &b) in s.as_bytes().iter().enumerate() {
                // SAFETY: bounded by `capacity` above.
                unsafe { self.out.add(self.len + i).write(b) };
            }
            self.len += s.len();
            Ok(())
        }
    }
    let mut sink = Sink {
        out,
        len: 0,
        capacity: capacity as usize,
    };
    match trisample_golden::write_lines(&mut sink) {
        Ok(()) => sink.len as u32,
        Err(_) => u32::MAX,
    }
}
