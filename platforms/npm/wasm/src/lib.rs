//! The wasm module behind the npm package `trisample` (`platforms/npm/package/`).
//!
//! No allocator: the module reserves one buffer of [`WORDS`] 32-bit words in its linear
//! memory ([`buffer`] gives its byte address). Every export takes *word offsets into
//! that buffer* and counts, never raw pointers, and checks them: a range past the end
//! is the error [`E_RANGE`], not a write outside the buffer. `f32` values are stored as
//! their bits. `index.js` places inputs, calls, and reads the outputs back.
//!
//! Return values: `0` on success, or a negative error code:
//! [`E_RANGE`], [`E_INVALID`] (a barycentric triple whose raw words do not sum to
//! `2^32`), [`E_NON_FINITE`] (a vertex coordinate NaN or ±∞), [`E_ZERO`] (a zero
//! spherical vertex), [`E_GENERATOR`] (a generator refused the request).
#![no_std]
#![deny(missing_docs)]

use trisample::{Barycentric, basu_owen};

/// Words in the reserved buffer (256 KiB).
pub const WORDS: usize = 1 << 16;
/// An offset or count runs past the end of the buffer.
pub const E_RANGE: i32 = -1;
/// A barycentric triple's raw words do not add up to exactly `2^32`.
pub const E_INVALID: i32 = -2;
/// A vertex coordinate is NaN or infinite.
pub const E_NON_FINITE: i32 = -3;
/// A spherical vertex is the zero vector.
pub const E_ZERO: i32 = -4;
/// A generator refused the request (count, index range or scratch size).
pub const E_GENERATOR: i32 = -5;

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

/// The buffer's length in words.
#[unsafe(no_mangle)]
pub extern "C" fn buffer_words() -> u32 {
    WORDS as u32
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
        return E_RANGE;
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
    Barycentric::from_bits(w[0], w[1], w[2]).ok_or(E_INVALID)
}

/// Whether `n` items of `width` words from word `start` fit in the buffer (in u64,
/// where nothing overflows).
fn fits(start: u32, n: u32, width: u64) -> bool {
    u64::from(start) + u64::from(n) * width <= WORDS as u64
}

/// `basu_owen::sample`: `n` samples at `inp` to `3n` raw words at `out`. Written out
/// rather than through [`map`], which costs the core module 200 bytes.
#[unsafe(no_mangle)]
pub extern "C" fn basu_owen_sample(inp: u32, n: u32, out: u32) -> i32 {
    if !fits(inp, n, 1) || !fits(out, n, 3) {
        return E_RANGE;
    }
    let base = (&raw mut BUFFER).cast::<u32>();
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
/// [`E_INVALID`] at the first triple whose words do not sum to `2^32` (the samples
/// before it are written).
#[unsafe(no_mangle)]
pub extern "C" fn basu_owen_invert(inp: u32, n: u32, out: u32) -> i32 {
    if !fits(inp, n, 3) || !fits(out, n, 1) {
        return E_RANGE;
    }
    let base = (&raw mut BUFFER).cast::<u32>();
    for k in 0..n as usize {
        // SAFETY: both ranges are inside the buffer (checked above).
        unsafe {
            let i = base.add(inp as usize + 3 * k);
            let Some(b) = Barycentric::from_bits(i.read(), i.add(1).read(), i.add(2).read()) else {
                return E_INVALID;
            };
            base.add(out as usize + k).write(basu_owen::invert(b));
        }
    }
    0
}

#[cfg(feature = "full")]
mod full;

#[panic_handler]
fn panic(_: &core::panic::PanicInfo<'_>) -> ! {
    core::arch::wasm32::unreachable()
}
