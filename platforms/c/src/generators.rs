//! The generators: van der Corput (base 2 and 4) with each randomization, Sobol'
//! (0, 2), pmj02 and pmj02bn into caller buffers with caller scratch, the blue-noise and
//! white-noise offsets, PCG32 and the hash.

use core::ffi::c_int;

use trisample::generators::Sequence;
use trisample::generators::blue_noise;
use trisample::generators::pmj::{self, PmjError, Variant};
use trisample::generators::radical_inverse::{self, VanDerCorput2, VanDerCorput4};
use trisample::generators::random::{self, Pcg32};
use trisample::generators::scramble::{self, Randomization};
use trisample::generators::sobol::{self, Sobol02};

use crate::trisample_status::{
    TRISAMPLE_ERROR_INDEX_OVERFLOW, TRISAMPLE_ERROR_INVALID_ARGUMENT,
    TRISAMPLE_ERROR_NO_VALID_STRATUM, TRISAMPLE_ERROR_SCRATCH_TOO_SMALL,
    TRISAMPLE_ERROR_UNSUPPORTED_COUNT,
};
use crate::{Arg, Status, checks, pointers, put, slice_mut, status, trisample_status};

/// What `trisample_randomization.kind` holds.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum trisample_randomization_kind {
    /// The samples as they are (the parameter is ignored).
    TRISAMPLE_RANDOMIZATION_NONE = 0,
    /// Cranley–Patterson rotation: `u + parameter` modulo `2^32`.
    TRISAMPLE_RANDOMIZATION_CRANLEY_PATTERSON = 1,
    /// Digit XOR: `u ^ parameter`.
    TRISAMPLE_RANDOMIZATION_XOR = 2,
    /// Owen scrambling in base 2, seeded by the parameter.
    TRISAMPLE_RANDOMIZATION_OWEN2 = 3,
    /// Owen scrambling in base 4 (digit pairs), seeded by the parameter.
    TRISAMPLE_RANDOMIZATION_OWEN4 = 4,
}

/// A randomization of 0.32 samples: a `trisample_randomization_kind` and its parameter
/// (offset, mask or seed). A kind outside the enum gives
/// `TRISAMPLE_ERROR_INVALID_ARGUMENT` wherever it is passed.
#[repr(C)]
#[derive(Clone, Copy)]
pub struct trisample_randomization {
    /// One of `trisample_randomization_kind`.
    pub kind: u32,
    /// The offset, mask or seed.
    pub parameter: u32,
}

fn randomization(r: trisample_randomization) -> Result<Randomization, trisample_status> {
    let p = r.parameter;
    Ok(match r.kind {
        0 => Randomization::None,
        1 => Randomization::CranleyPatterson(p),
        2 => Randomization::Xor(p),
        3 => Randomization::Owen2(p),
        4 => Randomization::Owen4(p),
        _ => return Err(TRISAMPLE_ERROR_INVALID_ARGUMENT),
    })
}

fn to_c(r: Randomization) -> trisample_randomization {
    let (kind, parameter) = match r {
        Randomization::None => (0, 0),
        Randomization::CranleyPatterson(p) => (1, p),
        Randomization::Xor(p) => (2, p),
        Randomization::Owen2(p) => (3, p),
        Randomization::Owen4(p) => (4, p),
        // The crate's five kinds are all above; a new one would be a new C kind.
        _ => (0, 0),
    };
    trisample_randomization { kind, parameter }
}

/// `out[k] = seq.point(start + k)`, or `TRISAMPLE_ERROR_INDEX_OVERFLOW` past `2^32 - 1`.
///
/// # Safety
/// `out` is NULL or points to `n` writable points.
unsafe fn fill<S: Sequence>(seq: S, start: u32, out: *mut S::Sample, n: usize) -> Status {
    // SAFETY: C contract; there is no input buffer to overlap.
    let out = unsafe { slice_mut(out, n, &[] as &[u8]) }?;
    let len = u64::try_from(n).map_err(|_| TRISAMPLE_ERROR_INDEX_OVERFLOW)?;
    if u64::from(start) + len > 1 << 32 {
        return Err(TRISAMPLE_ERROR_INDEX_OVERFLOW);
    }
    let mut i = start;
    for o in out.iter_mut() {
        *o = seq.point(i);
        i = i.wrapping_add(1);
    }
    Ok(())
}

// ---------------------------------------------------------------------------------
// Radical inverse (van der Corput)

/// Point `index` of the base-2 van der Corput sequence (the bit-reversed index).
#[unsafe(no_mangle)]
pub extern "C" fn trisample_radical_inverse_van_der_corput_base2(index: u32) -> u32 {
    radical_inverse::van_der_corput_base2(index)
}

/// Point `index` of the base-4 van der Corput sequence (the Basu–Owen map's input).
#[unsafe(no_mangle)]
pub extern "C" fn trisample_radical_inverse_van_der_corput_base4(index: u32) -> u32 {
    radical_inverse::van_der_corput_base4(index)
}

/// The index of a base-2 van der Corput point (the map is its own inverse).
#[unsafe(no_mangle)]
pub extern "C" fn trisample_radical_inverse_invert_van_der_corput_base2(sample: u32) -> u32 {
    radical_inverse::van_der_corput_base2(sample)
}

/// The index of a base-4 van der Corput point (the map is its own inverse).
#[unsafe(no_mangle)]
pub extern "C" fn trisample_radical_inverse_invert_van_der_corput_base4(sample: u32) -> u32 {
    radical_inverse::van_der_corput_base4(sample)
}

/// `*out` = point `index` of the base-2 sequence with `r` applied. Errors:
/// `TRISAMPLE_ERROR_NULL`, `TRISAMPLE_ERROR_INVALID_ARGUMENT` (unknown kind).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_radical_inverse_van_der_corput_base2_point(
    r: trisample_randomization,
    index: u32,
    out: *mut u32,
) -> c_int {
    let seq = |randomization| VanDerCorput2 { randomization };
    // SAFETY: C contract.
    status((|| unsafe {
        pointers!(out)?;
        put(out, seq(randomization(r)?).point(index))
    })())
}

/// `*out` = point `index` of the base-4 sequence with `r` applied.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_radical_inverse_van_der_corput_base4_point(
    r: trisample_randomization,
    index: u32,
    out: *mut u32,
) -> c_int {
    let seq = |randomization| VanDerCorput4 { randomization };
    // SAFETY: C contract.
    status((|| unsafe {
        pointers!(out)?;
        put(out, seq(randomization(r)?).point(index))
    })())
}

/// `out[k]` = point `start + k` of the base-2 sequence with `r` applied, `k < n`.
/// Errors: `TRISAMPLE_ERROR_NULL`, `TRISAMPLE_ERROR_ALIGNMENT`, `TRISAMPLE_ERROR_LENGTH`,
/// `TRISAMPLE_ERROR_INVALID_ARGUMENT`, `TRISAMPLE_ERROR_INDEX_OVERFLOW` (`start + n >
/// 2^32`); nothing is written then.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_radical_inverse_van_der_corput_base2_fill(
    r: trisample_randomization,
    start: u32,
    out: *mut u32,
    n: usize,
) -> c_int {
    let seq = |randomization| VanDerCorput2 { randomization };
    // SAFETY: C contract.
    status((|| unsafe {
        checks(&[Arg::n(out, n)], &[])?;
        fill(seq(randomization(r)?), start, out, n)
    })())
}

/// `out[k]` = point `start + k` of the base-4 sequence with `r` applied, `k < n`.
/// Errors as `trisample_radical_inverse_van_der_corput_base2_fill`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_radical_inverse_van_der_corput_base4_fill(
    r: trisample_randomization,
    start: u32,
    out: *mut u32,
    n: usize,
) -> c_int {
    let seq = |randomization| VanDerCorput4 { randomization };
    // SAFETY: C contract.
    status((|| unsafe {
        checks(&[Arg::n(out, n)], &[])?;
        fill(seq(randomization(r)?), start, out, n)
    })())
}

// ---------------------------------------------------------------------------------
// Scrambles

/// Cranley–Patterson rotation: `u + offset` modulo `2^32`.
#[unsafe(no_mangle)]
pub extern "C" fn trisample_scramble_cranley_patterson(u: u32, offset: u32) -> u32 {
    scramble::cranley_patterson(u, offset)
}

/// Digit XOR: `u ^ mask`.
#[unsafe(no_mangle)]
pub extern "C" fn trisample_scramble_digit_xor(u: u32, mask: u32) -> u32 {
    scramble::digit_xor(u, mask)
}

/// Owen scrambling in base 2 with `seed`.
#[unsafe(no_mangle)]
pub extern "C" fn trisample_scramble_owen_base2(u: u32, seed: u32) -> u32 {
    scramble::owen_base2(u, seed)
}

/// Owen scrambling in base 4 with `seed`.
#[unsafe(no_mangle)]
pub extern "C" fn trisample_scramble_owen_base4(u: u32, seed: u32) -> u32 {
    scramble::owen_base4(u, seed)
}

/// `*out` = `u` with `r` applied. Errors: `TRISAMPLE_ERROR_NULL`,
/// `TRISAMPLE_ERROR_INVALID_ARGUMENT`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_scramble_apply(
    r: trisample_randomization,
    u: u32,
    out: *mut u32,
) -> c_int {
    // SAFETY: C contract.
    status((|| unsafe {
        pointers!(out)?;
        put(out, randomization(r)?.apply(u))
    })())
}

/// `*out` = the same kind as `r` with the parameter derived for dimension `dim`
/// (`hash32_pair(parameter, dim)`), so that the dimensions of a point are randomized
/// independently. `trisample_sobol_point` with `for_dimension(r, 0)` and
/// `for_dimension(r, 1)` is the library's `Sobol02::randomized(r)`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_scramble_for_dimension(
    r: trisample_randomization,
    dim: u32,
    out: *mut trisample_randomization,
) -> c_int {
    // SAFETY: C contract.
    status((|| unsafe {
        pointers!(out)?;
        put(out, to_c(randomization(r)?.for_dimension(dim)))
    })())
}

// ---------------------------------------------------------------------------------
// Sobol'

/// Point `index` of the first Sobol' dimension.
#[unsafe(no_mangle)]
pub extern "C" fn trisample_sobol_dimension1(index: u32) -> u32 {
    sobol::sobol_dimension1(index)
}

/// `out[0..2]` = point `index` of the plain 2-D Sobol' (0, 2)-sequence. NULL:
/// `TRISAMPLE_ERROR_NULL`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_sobol_sobol02(index: u32, out: *mut [u32; 2]) -> c_int {
    // SAFETY: C contract.
    status(unsafe { put(out, sobol::sobol02(index)) })
}

fn sobol(
    r0: trisample_randomization,
    r1: trisample_randomization,
) -> Result<Sobol02, trisample_status> {
    Ok(Sobol02 {
        randomizations: [randomization(r0)?, randomization(r1)?],
    })
}

/// `out[0..2]` = point `index` of the Sobol' (0, 2)-sequence with `r0` applied to
/// dimension 0 and `r1` to dimension 1. Errors: `TRISAMPLE_ERROR_NULL`,
/// `TRISAMPLE_ERROR_INVALID_ARGUMENT`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_sobol_point(
    r0: trisample_randomization,
    r1: trisample_randomization,
    index: u32,
    out: *mut [u32; 2],
) -> c_int {
    // SAFETY: C contract.
    status((|| unsafe {
        pointers!(out)?;
        put(out, sobol(r0, r1)?.point(index))
    })())
}

/// `out[2k..2k+2]` = point `start + k` as in `trisample_sobol_point`, `k < n` (`2n`
/// words). Errors as `trisample_radical_inverse_van_der_corput_base2_fill`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_sobol_fill(
    r0: trisample_randomization,
    r1: trisample_randomization,
    start: u32,
    out: *mut u32,
    n: usize,
) -> c_int {
    // SAFETY: C contract.
    status((|| unsafe {
        checks(&[Arg::n(out.cast::<[u32; 2]>(), n)], &[])?;
        fill(sobol(r0, r1)?, start, out.cast::<[u32; 2]>(), n)
    })())
}

// ---------------------------------------------------------------------------------
// pmj02 / pmj02bn

/// Which progressive multi-jittered (0, 2) sequence `trisample_pmj_fill` makes.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum trisample_pmj_variant {
    /// pmj02: each point uniform among its valid strata.
    TRISAMPLE_PMJ02 = 0,
    /// pmj02bn: the best of 10 valid candidates by distance to the nearest earlier point.
    TRISAMPLE_PMJ02BN = 1,
}

/// The largest pmj02 count.
pub const TRISAMPLE_PMJ_MAX_COUNT: u32 = 65_536;

fn variant(v: u32) -> Result<Variant, trisample_status> {
    match v {
        0 => Ok(Variant::Pmj02),
        1 => Ok(Variant::Pmj02Bn),
        _ => Err(TRISAMPLE_ERROR_INVALID_ARGUMENT),
    }
}

/// The scratch length in `uint32_t` words that `trisample_pmj_fill` needs for `count`
/// points of `variant` (a `trisample_pmj_variant`); 0 for an unsupported count or an
/// unknown variant. pmj02: 1,664 words (6.5 KiB) at 4,096 points; pmj02bn: 5,760.
#[unsafe(no_mangle)]
pub extern "C" fn trisample_pmj_scratch_words(count: usize, variant: u32) -> usize {
    self::variant(variant).map_or(0, |v| pmj::scratch_words(count, v))
}

/// `out[2k..2k+2]` = point `k` of the pmj02 / pmj02bn sequence for `seed`, `k < count`
/// (`2·count` words), using `scratch` (`scratch_words` words) as working memory.
/// Errors: `TRISAMPLE_ERROR_NULL` / `_ALIGNMENT` / `_LENGTH`,
/// `TRISAMPLE_ERROR_INVALID_ARGUMENT` (unknown variant), `TRISAMPLE_ERROR_OVERLAP`
/// (`out` and `scratch` overlap), `TRISAMPLE_ERROR_UNSUPPORTED_COUNT` (not a power of
/// two in `1..=65536`), `TRISAMPLE_ERROR_SCRATCH_TOO_SMALL` (fewer words than
/// `trisample_pmj_scratch_words`), `TRISAMPLE_ERROR_NO_VALID_STRATUM` (never seen).
/// Nothing is written to `out` on an error found before generation starts (all but the
/// last).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_pmj_fill(
    variant: u32,
    seed: u32,
    out: *mut u32,
    count: usize,
    scratch: *mut u32,
    scratch_words: usize,
) -> c_int {
    // SAFETY: C contract.
    status((|| unsafe {
        checks(
            &[
                Arg::n(out.cast::<[u32; 2]>(), count),
                Arg::n(scratch, scratch_words),
            ],
            &[(0, 1)],
        )?;
        let variant = self::variant(variant)?;
        // Checked against each other before either becomes a slice.
        let scratch = slice_mut(scratch, scratch_words, &[] as &[u8])?;
        let out = slice_mut(out.cast::<[u32; 2]>(), count, &*scratch)?;
        pmj::points_into(out, scratch, variant, seed).map_err(|e| match e {
            PmjError::UnsupportedCount(_) => TRISAMPLE_ERROR_UNSUPPORTED_COUNT,
            PmjError::Length(_) => TRISAMPLE_ERROR_SCRATCH_TOO_SMALL,
            _ => TRISAMPLE_ERROR_NO_VALID_STRATUM,
        })
    })())
}

// ---------------------------------------------------------------------------------
// Blue noise and white noise

/// The rank (0..4096) of pixel `(x, y)` of the 64×64 blue-noise tile for dimension `dim`.
#[unsafe(no_mangle)]
pub extern "C" fn trisample_blue_noise_rank(x: u32, y: u32, dim: u32) -> u16 {
    blue_noise::blue_noise_rank(x, y, dim)
}

/// The blue-noise Cranley–Patterson offset of pixel `(x, y)` for dimension `dim`
/// (`rank · 2^20 + 2^19`).
#[unsafe(no_mangle)]
pub extern "C" fn trisample_blue_noise_offset(x: u32, y: u32, dim: u32) -> u32 {
    blue_noise::blue_noise_offset(x, y, dim)
}

/// `out[k]` = `trisample_blue_noise_offset(x0 + k, y, dim)` (wrapping in `x`), `k < n`.
/// Errors: `TRISAMPLE_ERROR_NULL` / `_ALIGNMENT` / `_LENGTH`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_blue_noise_fill_row(
    x0: u32,
    y: u32,
    dim: u32,
    out: *mut u32,
    n: usize,
) -> c_int {
    // SAFETY: C contract.
    status((|| unsafe {
        blue_noise::fill_blue_noise_row(x0, y, dim, slice_mut(out, n, &[] as &[u8])?);
        Ok(())
    })())
}

/// A white-noise offset: a hash of pixel, dimension and seed.
#[unsafe(no_mangle)]
pub extern "C" fn trisample_blue_noise_white_noise_offset(
    x: u32,
    y: u32,
    dim: u32,
    seed: u32,
) -> u32 {
    blue_noise::white_noise_offset(x, y, dim, seed)
}

// ---------------------------------------------------------------------------------
// PCG32 and the hash

/// A PCG32 generator state (O'Neill's `pcg32`, XSH-RR). Opaque: made by
/// `trisample_random_pcg32_new` or `_from_seed`, copied by value, advanced by the
/// `trisample_random_pcg32_*` functions (any words are a valid state).
#[repr(C)]
#[derive(Clone, Copy)]
pub struct trisample_pcg32 {
    opaque: [u64; 2],
}

// Two u64 fields: every bit pattern is a valid `Pcg32`. These fail the build if the
// library's type ever changes shape.
const _: () = assert!(size_of::<Pcg32>() == size_of::<trisample_pcg32>());
const _: () = assert!(align_of::<Pcg32>() <= align_of::<trisample_pcg32>());

/// The generator behind a C pointer.
///
/// # Safety
/// `rng` is NULL or points to a `trisample_pcg32` that nothing else accesses meanwhile.
unsafe fn pcg<'a>(rng: *mut trisample_pcg32) -> Result<&'a mut Pcg32, trisample_status> {
    // SAFETY: C contract; same size, compatible alignment, every bit pattern valid.
    let rng = unsafe { slice_mut(rng.cast::<Pcg32>(), 1, &[] as &[u8]) }?;
    rng.first_mut()
        .ok_or(trisample_status::TRISAMPLE_ERROR_NULL)
}

/// `*out` = the generator on stream `stream` started from `seed`
/// (`pcg32_srandom_r(seed, stream)` of the reference C code). NULL: `TRISAMPLE_ERROR_NULL`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_random_pcg32_new(
    seed: u64,
    stream: u64,
    out: *mut trisample_pcg32,
) -> c_int {
    // SAFETY: C contract; same layout (asserted above).
    status(unsafe { put(out.cast::<Pcg32>(), Pcg32::new(seed, stream)) })
}

/// `*out` = the generator from `seed` on the reference default stream.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_random_pcg32_from_seed(
    seed: u32,
    out: *mut trisample_pcg32,
) -> c_int {
    // SAFETY: C contract; same layout (asserted above).
    status(unsafe { put(out.cast::<Pcg32>(), Pcg32::from_seed(seed)) })
}

/// `*out` = the next 32 random bits of `rng`, which advances. Errors:
/// `TRISAMPLE_ERROR_NULL` / `_ALIGNMENT` (nothing advances), `TRISAMPLE_ERROR_OVERLAP`
/// (`out` inside `rng`).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_random_pcg32_next_u32(
    rng: *mut trisample_pcg32,
    out: *mut u32,
) -> c_int {
    // SAFETY: C contract.
    status((|| unsafe {
        checks(&[Arg::one(rng), Arg::one(out)], &[(0, 1)])?;
        let out = slice_mut(out, 1, &[] as &[u8])?;
        let rng = pcg(rng)?;
        for o in out {
            *o = rng.next_u32();
        }
        Ok(())
    })())
}

/// `*out` = a uniform integer in `0..bound` without modulo bias (0 for `bound = 0`).
/// Errors as `trisample_random_pcg32_next_u32`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_random_pcg32_next_below(
    rng: *mut trisample_pcg32,
    bound: u32,
    out: *mut u32,
) -> c_int {
    // SAFETY: C contract.
    status((|| unsafe {
        checks(&[Arg::one(rng), Arg::one(out)], &[(0, 1)])?;
        let out = slice_mut(out, 1, &[] as &[u8])?;
        let rng = pcg(rng)?;
        for o in out {
            *o = rng.next_below(bound);
        }
        Ok(())
    })())
}

/// `out[k]` = the next `n` outputs of `rng`, in order. Errors as
/// `trisample_random_pcg32_next_u32`, and `TRISAMPLE_ERROR_LENGTH`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_random_pcg32_fill(
    rng: *mut trisample_pcg32,
    out: *mut u32,
    n: usize,
) -> c_int {
    // SAFETY: C contract.
    status((|| unsafe {
        checks(&[Arg::one(rng), Arg::n(out, n)], &[(0, 1)])?;
        let out = slice_mut(out, n, &[] as &[u8])?;
        let rng = pcg(rng)?;
        for o in out {
            *o = rng.next_u32();
        }
        Ok(())
    })())
}

/// A 32-bit mixing hash (a bijection; not cryptographic).
#[unsafe(no_mangle)]
pub extern "C" fn trisample_random_hash32(x: u32) -> u32 {
    random::hash32(x)
}

/// A hash of two words.
#[unsafe(no_mangle)]
pub extern "C" fn trisample_random_hash32_pair(a: u32, b: u32) -> u32 {
    random::hash32_pair(a, b)
}
