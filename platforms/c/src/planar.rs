//! The planar maps (Basu–Owen, square root, low distortion) both ways, the barycentric
//! helpers and the sample conversions.

use core::ffi::c_int;

use trisample::{Barycentric, Barycentric64};
use trisample::{basu_owen, low_distortion, square_root};

use crate::trisample_status::TRISAMPLE_ERROR_NOT_A_POINT;
use crate::{Arg, Status, checks, get, map, pointers, put, slice, status, trisample_status};

/// The density of every planar map with respect to area in `(b0, b1)`: `1 / area = 2`.
pub const TRISAMPLE_UNIFORM_DENSITY: f32 = 2.0;

/// `2^32` as `f64`.
const TWO_32: f64 = 4_294_967_296.0;

/// Raw words to a point, or [`TRISAMPLE_ERROR_NOT_A_POINT`].
pub(crate) fn point(b: [u32; 3]) -> Result<Barycentric, trisample_status> {
    Barycentric::from_bits(b[0], b[1], b[2]).ok_or(TRISAMPLE_ERROR_NOT_A_POINT)
}

/// Raw 64-bit words to a point, or [`TRISAMPLE_ERROR_NOT_A_POINT`].
pub(crate) fn point_64(b: [u64; 3]) -> Result<Barycentric64, trisample_status> {
    Barycentric64::from_bits(b[0], b[1], b[2]).ok_or(TRISAMPLE_ERROR_NOT_A_POINT)
}

/// Checks every point of a C buffer of `3n` words before anything is written.
fn points_valid(b: &[[u32; 3]]) -> Status {
    b.iter().try_for_each(|&b| point(b).map(drop))
}

fn points_64_valid(b: &[[u64; 3]]) -> Status {
    b.iter().try_for_each(|&b| point_64(b).map(drop))
}

// ---------------------------------------------------------------------------------
// Basu–Owen

/// The Basu–Owen point of the 32-bit sample `u`: `out[0..3]` = raw 0.32 `b0, b1, b2`
/// (they add up to exactly `2^32`). NULL `out`: nothing is written (this fixed signature
/// has no status).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_basu_owen_sample(u: u32, out: *mut [u32; 3]) {
    // SAFETY: `out` is NULL or points to 3 writable words (C contract).
    let _ = unsafe { put(out, basu_owen::sample(u).to_bits()) };
}

/// The 32-bit sample whose Basu–Owen cell contains the point `b[0..3]` (raw 0.32).
///
/// This fixed signature has no status: NULL `b` (or a misaligned one) gives 0, and a
/// triple that does not add up to exactly `2^32` is replaced by the nearest valid point
/// to `(b0, b1)` (`b2` recomputed as `2^32 - b0 - b1`; `b1` lowered to `2^32 - b0` when
/// `b0 + b1 > 2^32`; `(0, 0)` becomes `(1, 0)`). Use
/// `trisample_basu_owen_invert_checked` to have such a triple refused.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_basu_owen_invert(b: *const [u32; 3]) -> u32 {
    // SAFETY: `b` is NULL or points to 3 readable words (C contract).
    let Ok(b) = (unsafe { get(b) }) else {
        return 0;
    };
    let p = point(b).unwrap_or_else(|_| {
        Barycentric::from_f64(f64::from(b[0]) / TWO_32, f64::from(b[1]) / TWO_32)
    });
    basu_owen::invert(p)
}

/// `trisample_basu_owen_invert` with a status: `*out` = the sample of the point
/// `b[0..3]`, or `TRISAMPLE_ERROR_NOT_A_POINT` when the words do not add up to `2^32`.
/// NULL `b` or `out`: `TRISAMPLE_ERROR_NULL`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_basu_owen_invert_checked(
    b: *const [u32; 3],
    out: *mut u32,
) -> c_int {
    // SAFETY: C contract (pointers NULL or valid).
    status((|| unsafe {
        pointers!(b, out)?;
        put(out, basu_owen::invert(point(get(b)?)?))
    })())
}

/// `out[3i..3i+3]` = `trisample_basu_owen_sample(u[i])` for `i < n`: `u` holds `n`
/// samples and `out` room for `3n` words. Returns 0, `TRISAMPLE_ERROR_NULL` (a NULL
/// pointer, even with `n = 0`), `TRISAMPLE_ERROR_ALIGNMENT`, `TRISAMPLE_ERROR_LENGTH`
/// (`3n` words overflow the address space) or `TRISAMPLE_ERROR_OVERLAP` (`u` and `out`
/// overlap); on an error nothing is written.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_basu_owen_sample_slice(
    u: *const u32,
    n: usize,
    out: *mut u32,
) -> c_int {
    // SAFETY: C contract; `out` has room for n triples of words.
    status(unsafe {
        map(u, n, out.cast::<[u32; 3]>(), |u| {
            basu_owen::sample(u).to_bits()
        })
    })
}

/// `out[i]` = the sample of the point `b[3i..3i+3]` for `i < n` (`3n` words in, `n`
/// out). Errors as `trisample_basu_owen_sample_slice`, and `TRISAMPLE_ERROR_NOT_A_POINT`
/// when any triple does not add up to `2^32` (checked before anything is written).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_basu_owen_invert_slice(
    b: *const u32,
    n: usize,
    out: *mut u32,
) -> c_int {
    let b = b.cast::<[u32; 3]>();
    // SAFETY: C contract.
    status((|| unsafe {
        checks(&[Arg::n(b, n), Arg::n(out, n)], &[(0, 1)])?;
        points_valid(slice(b, n)?)?;
        map(b, n, out, |b| {
            basu_owen::invert(Barycentric::from_bits(b[0], b[1], b[2]).unwrap_or(BARYCENTRE))
        })
    })())
}

/// A valid point (never used: the inputs are checked first).
const BARYCENTRE: Barycentric = basu_owen::sample(0);

/// The 64-bit Basu–Owen point of `u`: `out[0..3]` = raw 0.64 `b0, b1, b2` (they add up
/// to exactly `2^64`). NULL `out`: `TRISAMPLE_ERROR_NULL`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_basu_owen_sample_64(u: u64, out: *mut [u64; 3]) -> c_int {
    // SAFETY: C contract.
    status(unsafe { put(out, basu_owen::sample_64(u).to_bits()) })
}

/// `*out` = the 64-bit sample of the point `b[0..3]` (raw 0.64), or
/// `TRISAMPLE_ERROR_NOT_A_POINT` when the words do not add up to `2^64`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_basu_owen_invert_64(b: *const [u64; 3], out: *mut u64) -> c_int {
    // SAFETY: C contract.
    status((|| unsafe {
        pointers!(b, out)?;
        put(out, basu_owen::invert_64(point_64(get(b)?)?))
    })())
}

/// `out[3i..3i+3]` = the 64-bit point of `u[i]`, `i < n`. Errors as
/// `trisample_basu_owen_sample_slice`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_basu_owen_sample_64_slice(
    u: *const u64,
    n: usize,
    out: *mut u64,
) -> c_int {
    // SAFETY: C contract.
    status(unsafe {
        map(u, n, out.cast::<[u64; 3]>(), |u| {
            basu_owen::sample_64(u).to_bits()
        })
    })
}

/// `out[i]` = the 64-bit sample of the point `b[3i..3i+3]`, `i < n`. Errors as
/// `trisample_basu_owen_invert_slice`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_basu_owen_invert_64_slice(
    b: *const u64,
    n: usize,
    out: *mut u64,
) -> c_int {
    let b = b.cast::<[u64; 3]>();
    // SAFETY: C contract.
    status((|| unsafe {
        checks(&[Arg::n(b, n), Arg::n(out, n)], &[(0, 1)])?;
        points_64_valid(slice(b, n)?)?;
        map(b, n, out, |b| {
            Barycentric64::from_bits(b[0], b[1], b[2]).map_or(0, basu_owen::invert_64)
        })
    })())
}

/// The Basu–Owen point of the `f32` sample `u` in `[0, 1)` as `f32` barycentrics
/// `out[0..3]` (each the correctly rounded exact centroid coordinate). NaN and
/// negative `u` count as 0, `u >= 1` as the last sample. NULL `out`:
/// `TRISAMPLE_ERROR_NULL`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_basu_owen_sample_f32(u: f32, out: *mut [f32; 3]) -> c_int {
    // SAFETY: C contract.
    status(unsafe { put(out, basu_owen::sample_f32(u)) })
}

/// The inverse of `trisample_basu_owen_sample_f32` for the point `(b0, b1)` (`b2 = 1 -
/// b0 - b1`): the sample in `[0, 1)`, a multiple of `2^-24`. Total: out-of-range
/// values are clamped into the triangle (NaN counts as 0).
#[unsafe(no_mangle)]
pub extern "C" fn trisample_basu_owen_invert_f32(b0: f32, b1: f32) -> f32 {
    // b2 is implied by b0 and b1 (the Rust form takes [b0, b1, b2] and ignores b2).
    basu_owen::invert_f32([b0, b1, 1.0 - b0 - b1])
}

/// The 64-bit map for `f64` code: `u` in `[0, 1)` to `out[0..3]` (`f64` barycentrics).
/// NULL `out`: `TRISAMPLE_ERROR_NULL`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_basu_owen_sample_64_f64(u: f64, out: *mut [f64; 3]) -> c_int {
    // SAFETY: C contract.
    status(unsafe { put(out, basu_owen::sample_64_f64(u)) })
}

/// `out[3i..3i+3]` = `trisample_basu_owen_sample_f32(u[i])`, `i < n`. Errors as
/// `trisample_basu_owen_sample_slice`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_basu_owen_sample_f32_slice(
    u: *const f32,
    n: usize,
    out: *mut f32,
) -> c_int {
    // SAFETY: C contract.
    status(unsafe { map(u, n, out.cast::<[f32; 3]>(), basu_owen::sample_f32) })
}

// ---------------------------------------------------------------------------------
// Square root and low distortion: 2-D samples

/// The square-root (traditional, pbrt-v3) point of the 2-D sample `(u0, u1)` (0.32 each): `out[0..3]` = raw 0.32
/// `b0, b1, b2` (adding up to `2^32`). NULL `out`: `TRISAMPLE_ERROR_NULL`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_square_root_sample(
    u0: u32,
    u1: u32,
    out: *mut [u32; 3],
) -> c_int {
    // SAFETY: C contract.
    status(unsafe { put(out, square_root::sample([u0, u1]).to_bits()) })
}

/// The 2-D sample `out[0..2]` whose square-root (traditional, pbrt-v3) cell contains the point `b[0..3]` (raw
/// 0.32); `TRISAMPLE_ERROR_NOT_A_POINT` when the words do not add up to `2^32`. NULL:
/// `TRISAMPLE_ERROR_NULL`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_square_root_invert(
    b: *const [u32; 3],
    out: *mut [u32; 2],
) -> c_int {
    // SAFETY: C contract.
    status((|| unsafe {
        pointers!(b, out)?;
        put(out, square_root::invert(point(get(b)?)?))
    })())
}

/// The square-root (traditional, pbrt-v3) map in `f32`: `u[0..2]` in `[0, 1)` (clamped; NaN counts as 0) to `f32`
/// barycentrics `out[0..3]`. NULL: `TRISAMPLE_ERROR_NULL`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_square_root_sample_f32(
    u: *const [f32; 2],
    out: *mut [f32; 3],
) -> c_int {
    // SAFETY: C contract.
    status((|| unsafe {
        pointers!(u, out)?;
        put(out, square_root::sample_f32(get(u)?))
    })())
}

/// The inverse of the square-root (traditional, pbrt-v3) `f32` map: `f32` barycentrics `b[0..3]` to `out[0..2]` in
/// `[0, 1)`. NULL: `TRISAMPLE_ERROR_NULL`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_square_root_invert_f32(
    b: *const [f32; 3],
    out: *mut [f32; 2],
) -> c_int {
    // SAFETY: C contract.
    status((|| unsafe {
        pointers!(b, out)?;
        put(out, square_root::invert_f32(get(b)?))
    })())
}

/// `out[3i..3i+3]` = the square-root (traditional, pbrt-v3) point of the sample `u[2i..2i+2]`, `i < n` (`2n` words
/// in, `3n` out). Errors as `trisample_basu_owen_sample_slice`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_square_root_sample_slice(
    u: *const u32,
    n: usize,
    out: *mut u32,
) -> c_int {
    // SAFETY: C contract.
    status(unsafe {
        map(u.cast::<[u32; 2]>(), n, out.cast::<[u32; 3]>(), |u| {
            square_root::sample(u).to_bits()
        })
    })
}

/// `out[2i..2i+2]` = the square-root (traditional, pbrt-v3) sample of the point `b[3i..3i+3]`, `i < n` (`3n` words
/// in, `2n` out). Errors as `trisample_basu_owen_invert_slice`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_square_root_invert_slice(
    b: *const u32,
    n: usize,
    out: *mut u32,
) -> c_int {
    let b = b.cast::<[u32; 3]>();
    // SAFETY: C contract.
    status((|| unsafe {
        checks(
            &[Arg::n(b, n), Arg::n(out.cast::<[u32; 2]>(), n)],
            &[(0, 1)],
        )?;
        points_valid(slice(b, n)?)?;
        map(b, n, out.cast::<[u32; 2]>(), |b| {
            square_root::invert(Barycentric::from_bits(b[0], b[1], b[2]).unwrap_or(BARYCENTRE))
        })
    })())
}

// Low distortion

/// The low-distortion (Heitz, pbrt-v4) point of the 2-D sample `(u0, u1)` (0.32 each): `out[0..3]` = raw 0.32
/// `b0, b1, b2` (adding up to `2^32`). NULL `out`: `TRISAMPLE_ERROR_NULL`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_low_distortion_sample(
    u0: u32,
    u1: u32,
    out: *mut [u32; 3],
) -> c_int {
    // SAFETY: C contract.
    status(unsafe { put(out, low_distortion::sample([u0, u1]).to_bits()) })
}

/// The 2-D sample `out[0..2]` whose low-distortion (Heitz, pbrt-v4) cell contains the point `b[0..3]` (raw
/// 0.32); `TRISAMPLE_ERROR_NOT_A_POINT` when the words do not add up to `2^32`. NULL:
/// `TRISAMPLE_ERROR_NULL`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_low_distortion_invert(
    b: *const [u32; 3],
    out: *mut [u32; 2],
) -> c_int {
    // SAFETY: C contract.
    status((|| unsafe {
        pointers!(b, out)?;
        put(out, low_distortion::invert(point(get(b)?)?))
    })())
}

/// The low-distortion (Heitz, pbrt-v4) map in `f32`: `u[0..2]` in `[0, 1)` (clamped; NaN counts as 0) to `f32`
/// barycentrics `out[0..3]`. NULL: `TRISAMPLE_ERROR_NULL`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_low_distortion_sample_f32(
    u: *const [f32; 2],
    out: *mut [f32; 3],
) -> c_int {
    // SAFETY: C contract.
    status((|| unsafe {
        pointers!(u, out)?;
        put(out, low_distortion::sample_f32(get(u)?))
    })())
}

/// The inverse of the low-distortion (Heitz, pbrt-v4) `f32` map: `f32` barycentrics `b[0..3]` to `out[0..2]` in
/// `[0, 1)`. NULL: `TRISAMPLE_ERROR_NULL`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_low_distortion_invert_f32(
    b: *const [f32; 3],
    out: *mut [f32; 2],
) -> c_int {
    // SAFETY: C contract.
    status((|| unsafe {
        pointers!(b, out)?;
        put(out, low_distortion::invert_f32(get(b)?))
    })())
}

/// `out[3i..3i+3]` = the low-distortion (Heitz, pbrt-v4) point of the sample `u[2i..2i+2]`, `i < n` (`2n` words
/// in, `3n` out). Errors as `trisample_basu_owen_sample_slice`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_low_distortion_sample_slice(
    u: *const u32,
    n: usize,
    out: *mut u32,
) -> c_int {
    // SAFETY: C contract.
    status(unsafe {
        map(u.cast::<[u32; 2]>(), n, out.cast::<[u32; 3]>(), |u| {
            low_distortion::sample(u).to_bits()
        })
    })
}

/// `out[2i..2i+2]` = the low-distortion (Heitz, pbrt-v4) sample of the point `b[3i..3i+3]`, `i < n` (`3n` words
/// in, `2n` out). Errors as `trisample_basu_owen_invert_slice`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_low_distortion_invert_slice(
    b: *const u32,
    n: usize,
    out: *mut u32,
) -> c_int {
    let b = b.cast::<[u32; 3]>();
    // SAFETY: C contract.
    status((|| unsafe {
        checks(
            &[Arg::n(b, n), Arg::n(out.cast::<[u32; 2]>(), n)],
            &[(0, 1)],
        )?;
        points_valid(slice(b, n)?)?;
        map(b, n, out.cast::<[u32; 2]>(), |b| {
            low_distortion::invert(Barycentric::from_bits(b[0], b[1], b[2]).unwrap_or(BARYCENTRE))
        })
    })())
}

// ---------------------------------------------------------------------------------
// Barycentric helpers and sample conversions

/// Whether `b[0..3]` is a point: 0 when the words add up to exactly `2^32`,
/// `TRISAMPLE_ERROR_NOT_A_POINT` when not, `TRISAMPLE_ERROR_NULL` for NULL.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_barycentric_check(b: *const [u32; 3]) -> c_int {
    // SAFETY: C contract.
    status((|| unsafe { point(get(b)?).map(drop) })())
}

/// The nearest point to `f32` weights `(b0, b1)` (`b2 = 1 - b0 - b1`): each clamped into
/// `[0, 1]` (NaN counts as 0) and truncated to 0.32; `b0 + b1 > 1` lowers `b1`; the
/// vertex `C` becomes the point one unit from it. `out[0..3]` = raw 0.32 words. NULL
/// `out`: `TRISAMPLE_ERROR_NULL`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_barycentric_from_f32(
    b0: f32,
    b1: f32,
    out: *mut [u32; 3],
) -> c_int {
    // SAFETY: C contract.
    status(unsafe { put(out, Barycentric::from_f32(b0, b1).to_bits()) })
}

/// The point `b[0..3]` (raw 0.32) as `f32` weights `out[0..3]`, each correctly rounded.
/// `TRISAMPLE_ERROR_NOT_A_POINT` unless the words add up to `2^32`; NULL:
/// `TRISAMPLE_ERROR_NULL`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_barycentric_to_f32(
    b: *const [u32; 3],
    out: *mut [f32; 3],
) -> c_int {
    // SAFETY: C contract.
    status((|| unsafe {
        pointers!(b, out)?;
        put(out, point(get(b)?)?.to_f32())
    })())
}

/// An `f32` sample in `[0, 1)` to 0.32 fixed point (exact; NaN and negatives give 0,
/// values `>= 1` give `UINT32_MAX`).
#[unsafe(no_mangle)]
pub extern "C" fn trisample_sample_from_f32(u: f32) -> u32 {
    trisample::sample_from_f32(u)
}

/// An `f64` sample in `[0, 1)` to 0.64 fixed point (NaN and negatives give 0, values
/// `>= 1` give `UINT64_MAX`).
#[unsafe(no_mangle)]
pub extern "C" fn trisample_sample_from_f64(u: f64) -> u64 {
    trisample::sample_from_f64(u)
}

/// A 0.32 sample as `f32`, rounded down to the `f32` grid below one (so below one).
#[unsafe(no_mangle)]
pub extern "C" fn trisample_sample_to_f32(u: u32) -> f32 {
    trisample::sample_to_f32(u)
}
