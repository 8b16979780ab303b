//! The wasm module behind the npm package `trisample` (`platforms/npm/package/`).
//!
//! No allocator: the module reserves one buffer of [`WORDS`] 32-bit words in its linear
//! memory ([`buffer`] gives its byte address): the first [`STAGING`] words are where
//! `index.js` stages copied inputs and outputs, the [`ARENA`] words after them are the
//! caller's (`ts.memory` hands out views of them, and the package never writes there
//! unless asked to). Every export takes *word offsets into that buffer* and counts,
//! never raw pointers, and checks them: a range past the end is the error
//! [`E_LENGTH`], not a write outside the buffer; an input range that overlaps an
//! output range is [`E_OVERLAP`]. `f32` values are stored as their bits.
//!
//! Return values: `0` on success, or a negative error code, the C library's
//! (`platforms/c/include/trisample.h`, `TRISAMPLE_ERROR_*`) for the same cause:
//! [`E_LENGTH`] (an offset or count past the buffer), [`E_OVERLAP`] (overlapping input
//! and output), [`E_NOT_A_POINT`] (a barycentric
//! triple whose raw words do not sum to `2^32`), [`E_NON_FINITE`] (a vertex coordinate
//! NaN or ±∞), [`E_ZERO_LENGTH`] (a zero spherical vertex), [`E_INDEX_OVERFLOW`] (indices
//! past `2^32 - 1`), [`E_UNSUPPORTED_COUNT`], [`E_SCRATCH_TOO_SMALL`] and
//! [`E_NO_VALID_STRATUM`] (pmj02), [`E_INVALID_ARGUMENT`] (an unknown mapping,
//! randomization or base).
//!
//! Built with `simd128` (the full module, `platforms/npm/build.sh`), [`basu_owen_sample`]
//! runs four samples per vector ([`simd`]); without it (the core module, kept under
//! 1 KiB) it is the scalar loop.
#![no_std]
#![deny(missing_docs)]

use trisample::{Barycentric, basu_owen};

/// Words of the staging area at the start of the buffer (256 KiB), the package's.
pub const STAGING: usize = 1 << 16;
/// Words of the caller's arena after it (1 MiB): `3 · 65,536` output words and their
/// `65,536` samples fit.
pub const ARENA: usize = 1 << 18;
/// Words in the reserved buffer: the staging area, then the arena.
pub const WORDS: usize = STAGING + ARENA;
/// An offset or count runs past the end of the buffer (`TRISAMPLE_ERROR_LENGTH`).
pub const E_LENGTH: i32 = -3;
/// An input and an output range overlap (`TRISAMPLE_ERROR_OVERLAP`).
pub const E_OVERLAP: i32 = -4;
/// A barycentric triple's raw words do not add up to exactly `2^32`
/// (`TRISAMPLE_ERROR_NOT_A_POINT`).
pub const E_NOT_A_POINT: i32 = -5;
/// A vertex coordinate is NaN or infinite (`TRISAMPLE_ERROR_NON_FINITE`).
pub const E_NON_FINITE: i32 = -6;
/// A spherical vertex is the zero vector (`TRISAMPLE_ERROR_ZERO_LENGTH`).
pub const E_ZERO_LENGTH: i32 = -7;
/// The indices run past `2^32 - 1` (`TRISAMPLE_ERROR_INDEX_OVERFLOW`).
pub const E_INDEX_OVERFLOW: i32 = -8;
/// pmj02: not a power of two in `1..=65536` (`TRISAMPLE_ERROR_UNSUPPORTED_COUNT`).
pub const E_UNSUPPORTED_COUNT: i32 = -9;
/// pmj02: too little scratch (`TRISAMPLE_ERROR_SCRATCH_TOO_SMALL`; never, the module
/// reserves the largest).
pub const E_SCRATCH_TOO_SMALL: i32 = -10;
/// pmj02: no valid stratum (`TRISAMPLE_ERROR_NO_VALID_STRATUM`; never seen).
pub const E_NO_VALID_STRATUM: i32 = -11;
/// An unknown mapping, randomization kind or base (`TRISAMPLE_ERROR_INVALID_ARGUMENT`).
pub const E_INVALID_ARGUMENT: i32 = -12;

static mut BUFFER: [u32; WORDS] = [0; WORDS];

#[cfg(feature = "full")]
fn words() -> &'static mut [u32; WORDS] {
    // SAFETY: wasm32 without threads runs one export at a time, and no export keeps a
    // reference past its return, so this is the only live reference.
    // (`&raw mut` then a reborrow, not `&mut BUFFER`, which Rust 2024 refuses.)
    #[allow(clippy::deref_addrof)]
    unsafe {
        &mut *(&raw mut BUFFER)
    }
}

/// The byte address of the reserved buffer in linear memory.
#[unsafe(no_mangle)]
pub extern "C" fn buffer() -> u32 {
    (&raw const BUFFER) as u32
}

/// The staging area's length in words (the arena starts at this word offset).
#[unsafe(no_mangle)]
pub extern "C" fn buffer_words() -> u32 {
    STAGING as u32
}

/// The arena's length in words.
#[unsafe(no_mangle)]
pub extern "C" fn arena_words() -> u32 {
    ARENA as u32
}

/// `out[k·O..] = f(inp[k·I..])` for `k < n`, all ranges checked first.
#[cfg(feature = "full")]
fn map<const I: usize, const O: usize>(
    inp: u32,
    n: u32,
    out: u32,
    f: impl Fn([u32; I]) -> Result<[u32; O], i32>,
) -> i32 {
    // In u64 nothing overflows: offsets and counts are u32, widths at most 9.
    let end = |start: u32, width: usize| u64::from(start) + u64::from(n) * width as u64;
    if end(inp, I) > WORDS as u64 || end(out, O) > WORDS as u64 {
        return E_LENGTH;
    }
    if overlap(inp, n * I as u32, out, n * O as u32) {
        return E_OVERLAP;
    }
    let (inp, n, out) = (inp as usize, n as usize, out as usize);
    let base = (&raw mut BUFFER).cast::<u32>();
    for k in 0..n {
        // SAFETY: both ranges were checked to lie inside the buffer above (raw accesses,
        // not indexing, so that no bounds-check panic is compiled into the module).
        let x: [u32; I] = core::array::from_fn(|i| unsafe { base.add(inp + k * I + i).read() });
        match f(x) {
            Ok(y) => {
                for (i, v) in y.into_iter().enumerate() {
                    // SAFETY: as above.
                    unsafe { base.add(out + k * O + i).write(v) };
                }
            }
            Err(e) => return e,
        }
    }
    0
}

#[cfg(feature = "full")]
fn barycentric(w: [u32; 3]) -> Result<Barycentric, i32> {
    Barycentric::from_bits(w[0], w[1], w[2]).ok_or(E_NOT_A_POINT)
}

/// Whether `n` items of `width` words from word `start` fit in the buffer (in u64,
/// where nothing overflows).
fn fits(start: u32, n: u32, width: u64) -> bool {
    u64::from(start) + u64::from(n) * width <= WORDS as u64
}

/// Whether words `a .. a + la` and `b .. b + lb` share a word (both ranges checked to
/// end inside the buffer first, so nothing overflows).
fn overlap(a: u32, la: u32, b: u32, lb: u32) -> bool {
    la != 0 && lb != 0 && a < b + lb && b < a + la
}

/// `basu_owen::sample`: `n` samples at `inp` to `3n` raw words at `out` (the ranges
/// must not overlap). With `simd128`, four samples per vector ([`simd::sample`]).
#[unsafe(no_mangle)]
pub extern "C" fn basu_owen_sample(inp: u32, n: u32, out: u32) -> i32 {
    if !fits(inp, n, 1) || !fits(out, n, 3) {
        return E_LENGTH;
    }
    if overlap(inp, n, out, 3 * n) {
        return E_OVERLAP;
    }
    let base = (&raw mut BUFFER).cast::<u32>();
    // SAFETY: both ranges are inside the buffer and disjoint (checked above).
    #[cfg(target_feature = "simd128")]
    unsafe {
        simd::sample(base.add(inp as usize), n as usize, base.add(out as usize));
    }
    #[cfg(not(target_feature = "simd128"))]
    for k in 0..n as usize {
        // SAFETY: both ranges are inside the buffer (checked above).
        unsafe {
            let b = basu_owen::sample(base.add(inp as usize + k).read()).to_bits();
            let o = base.add(out as usize + 3 * k);
            o.write(b[0]);
            o.add(1).write(b[1]);
            o.add(2).write(b[2]);
        }
    }
    0
}

/// `basu_owen::invert`: `n` raw triples at `inp` to `n` samples at `out`;
/// [`E_NOT_A_POINT`] at the first triple whose words do not sum to `2^32` (the samples
/// before it are written).
#[unsafe(no_mangle)]
pub extern "C" fn basu_owen_invert(inp: u32, n: u32, out: u32) -> i32 {
    if !fits(inp, n, 3) || !fits(out, n, 1) {
        return E_LENGTH;
    }
    if overlap(inp, 3 * n, out, n) {
        return E_OVERLAP;
    }
    let base = (&raw mut BUFFER).cast::<u32>();
    for k in 0..n as usize {
        // SAFETY: both ranges are inside the buffer (checked above).
        unsafe {
            let i = base.add(inp as usize + 3 * k);
            let Some(b) = Barycentric::from_bits(i.read(), i.add(1).read(), i.add(2).read()) else {
                return E_NOT_A_POINT;
            };
            base.add(out as usize + k).write(basu_owen::invert(b));
        }
    }
    0
}

#[cfg(feature = "full")]
mod full;

#[cfg(target_feature = "simd128")]
mod simd;

#[panic_handler]
fn panic(_: &core::panic::PanicInfo<'_>) -> ! {
    core::arch::wasm32::unreachable()
}
