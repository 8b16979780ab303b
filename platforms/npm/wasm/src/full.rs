//! Every other family (the `full` feature).

use super::{
    E_INDEX_OVERFLOW, E_INVALID_ARGUMENT, E_LENGTH, E_NO_VALID_STRATUM, E_NON_FINITE,
    E_NOT_A_POINT, E_SCRATCH_TOO_SMALL, E_UNSUPPORTED_COUNT, E_ZERO_LENGTH, WORDS, map, words,
};
use trisample::generators::GeneratorError;
use trisample::generators::Sequence;
use trisample::generators::blue_noise::blue_noise_offset;
use trisample::generators::pmj::{self, PmjError, Variant};
use trisample::generators::radical_inverse::{VanDerCorput2, VanDerCorput4};
use trisample::generators::random::Pcg32;
use trisample::generators::scramble::Randomization;
use trisample::generators::sobol::Sobol02;
use trisample::spherical::{SphericalTriangle, SphericalTriangleError};
use trisample::{Barycentric64, Triangle, basu_owen, low_distortion, square_root};
use trisample::{BasuOwen, LowDistortion, SquareRoot};

fn f(w: u32) -> f32 {
    f32::from_bits(w)
}

fn bits<const N: usize>(x: [f32; N]) -> [u32; N] {
    x.map(f32::to_bits)
}

/// A `u64` as (high word, low word), the golden vectors' order.
fn split(x: u64) -> [u32; 2] {
    [(x >> 32) as u32, x as u32]
}

fn join(hi: u32, lo: u32) -> u64 {
    u64::from(hi) << 32 | u64::from(lo)
}

/// `basu_owen::sample_64`: `n` samples (high word, low word) to `n` × 3 coordinates
/// (high, low).
#[unsafe(no_mangle)]
pub extern "C" fn basu_owen_sample_64(inp: u32, n: u32, out: u32) -> i32 {
    map(inp, n, out, |[hi, lo]| {
        let [b0, b1, b2] = basu_owen::sample_64(join(hi, lo)).to_bits().map(split);
        Ok([b0[0], b0[1], b1[0], b1[1], b2[0], b2[1]])
    })
}

/// `basu_owen::invert_64`: `n` × 3 coordinates (high, low) to `n` samples (high, low).
#[unsafe(no_mangle)]
pub extern "C" fn basu_owen_invert_64(inp: u32, n: u32, out: u32) -> i32 {
    map(inp, n, out, |w: [u32; 6]| {
        let b = Barycentric64::from_bits(join(w[0], w[1]), join(w[2], w[3]), join(w[4], w[5]))
            .ok_or(E_NOT_A_POINT)?;
        Ok(split(basu_owen::invert_64(b)))
    })
}

/// `basu_owen::sample_f32`.
#[unsafe(no_mangle)]
pub extern "C" fn basu_owen_sample_f32(inp: u32, n: u32, out: u32) -> i32 {
    map(inp, n, out, |[u]| Ok(bits(basu_owen::sample_f32(f(u)))))
}

/// `basu_owen::invert_f32`.
#[unsafe(no_mangle)]
pub extern "C" fn basu_owen_invert_f32(inp: u32, n: u32, out: u32) -> i32 {
    map(inp, n, out, |b: [u32; 3]| {
        Ok([basu_owen::invert_f32(b.map(f)).to_bits()])
    })
}

macro_rules! planar {
    ($module:ident, $sample:ident, $invert:ident, $sample_f32:ident, $invert_f32:ident) => {
        #[doc = concat!("`", stringify!($module), "::sample`: `n` × 2 words to `n` × 3.")]
        #[unsafe(no_mangle)]
        pub extern "C" fn $sample(inp: u32, n: u32, out: u32) -> i32 {
            map(inp, n, out, |u| Ok($module::sample(u).to_bits()))
        }
        #[doc = concat!("`", stringify!($module), "::invert`: `n` × 3 raw words to `n` × 2.")]
        #[unsafe(no_mangle)]
        pub extern "C" fn $invert(inp: u32, n: u32, out: u32) -> i32 {
            map(inp, n, out, |w| Ok($module::invert(super::barycentric(w)?)))
        }
        #[doc = concat!("`", stringify!($module), "::sample_f32`.")]
        #[unsafe(no_mangle)]
        pub extern "C" fn $sample_f32(inp: u32, n: u32, out: u32) -> i32 {
            map(inp, n, out, |u: [u32; 2]| {
                Ok(bits($module::sample_f32(u.map(f))))
            })
        }
        #[doc = concat!("`", stringify!($module), "::invert_f32`.")]
        #[unsafe(no_mangle)]
        pub extern "C" fn $invert_f32(inp: u32, n: u32, out: u32) -> i32 {
            map(inp, n, out, |b: [u32; 3]| {
                Ok(bits($module::invert_f32(b.map(f))))
            })
        }
    };
}

planar!(
    square_root,
    square_root_sample,
    square_root_invert,
    square_root_sample_f32,
    square_root_invert_f32
);
planar!(
    low_distortion,
    low_distortion_sample,
    low_distortion_invert,
    low_distortion_sample_f32,
    low_distortion_invert_f32
);

/// The 9 `f32` vertex coordinates at word offset `at`.
fn vertices(at: u32) -> Result<[[f32; 3]; 3], i32> {
    let at = at as usize;
    if at.checked_add(9).is_none_or(|end| end > WORDS) {
        return Err(E_LENGTH);
    }
    let b = words();
    Ok(core::array::from_fn(|v| {
        core::array::from_fn(|i| f(b[at + 3 * v + i]))
    }))
}

fn triangle(at: u32) -> Result<Triangle, i32> {
    Triangle::new(vertices(at)?).map_err(|_| E_NON_FINITE)
}

/// World-space triangle at `tri` (9 `f32`): its area (the library's `Triangle::area`)
/// as one `f32` at `out`.
#[unsafe(no_mangle)]
pub extern "C" fn triangle_area(tri: u32, out: u32) -> i32 {
    let area = match triangle(tri) {
        Ok(t) => t.area(),
        Err(e) => return e,
    };
    store(out, area)
}

/// One `f32` at word `out`.
fn store(out: u32, x: f32) -> i32 {
    match region(out, 1) {
        Some(o) => {
            o.copy_from_slice(&[x.to_bits()]);
            0
        }
        None => E_LENGTH,
    }
}

/// World-space triangle at `tri`: `n` samples to `n` points (3 `f32`) with mapping
/// `mapping` (0 Basu–Owen: 1 word per sample; 1 square root, 2 low distortion: 2).
#[unsafe(no_mangle)]
pub extern "C" fn triangle_sample(tri: u32, mapping: u32, inp: u32, n: u32, out: u32) -> i32 {
    let t = match triangle(tri) {
        Ok(t) => t,
        Err(e) => return e,
    };
    match mapping {
        0 => map(inp, n, out, |[u]| Ok(bits(t.sample::<BasuOwen>(u)))),
        1 => map(inp, n, out, |u| Ok(bits(t.sample::<SquareRoot>(u)))),
        2 => map(inp, n, out, |u| Ok(bits(t.sample::<LowDistortion>(u)))),
        _ => E_INVALID_ARGUMENT,
    }
}

/// World-space triangle at `tri`: `n` points (3 `f32`) to the samples of `mapping`.
#[unsafe(no_mangle)]
pub extern "C" fn triangle_invert(tri: u32, mapping: u32, inp: u32, n: u32, out: u32) -> i32 {
    let t = match triangle(tri) {
        Ok(t) => t,
        Err(e) => return e,
    };
    match mapping {
        0 => map(inp, n, out, |p: [u32; 3]| {
            Ok([t.invert::<BasuOwen>(p.map(f))])
        }),
        1 => map(inp, n, out, |p: [u32; 3]| {
            Ok(t.invert::<SquareRoot>(p.map(f)))
        }),
        2 => map(inp, n, out, |p: [u32; 3]| {
            Ok(t.invert::<LowDistortion>(p.map(f)))
        }),
        _ => E_INVALID_ARGUMENT,
    }
}

/// Bit 0 of a spherical function's `mode`: the Basu–Owen form. Bit 1: the `f64` path
/// for every triangle (`SphericalTriangle::new_precise`), else `new` (the `f32` fast
/// path where it applies).
const SPHERICAL_PRECISE: u32 = 2;

fn spherical(at: u32, mode: u32) -> Result<SphericalTriangle, i32> {
    let new = if mode & SPHERICAL_PRECISE != 0 {
        SphericalTriangle::new_precise
    } else {
        SphericalTriangle::new
    };
    new(vertices(at)?).map_err(|e| match e {
        SphericalTriangleError::NonFinite => E_NON_FINITE,
        SphericalTriangleError::ZeroLength => E_ZERO_LENGTH,
        _ => E_INVALID_ARGUMENT,
    })
}

/// The solid angle of the spherical triangle at `tri`, as one `f32` at `out`.
#[unsafe(no_mangle)]
pub extern "C" fn spherical_solid_angle(tri: u32, out: u32) -> i32 {
    match spherical(tri, 0) {
        Ok(t) => store(out, t.solid_angle()),
        Err(e) => e,
    }
}

/// As [`spherical_solid_angle`], on the `f64` path (`new_precise`).
#[unsafe(no_mangle)]
pub extern "C" fn spherical_solid_angle_precise(tri: u32, out: u32) -> i32 {
    match spherical(tri, SPHERICAL_PRECISE) {
        Ok(t) => store(out, t.solid_angle()),
        Err(e) => e,
    }
}

/// Spherical triangle at `tri`: `n` samples to `n` directions (3 `f32`); `mode` bit 0
/// set: one `u32` per sample (`sample_basu_owen`), else two `f32` (Arvo); bit 1: the
/// `f64` path ([`SPHERICAL_PRECISE`]).
#[unsafe(no_mangle)]
pub extern "C" fn spherical_sample(tri: u32, mode: u32, inp: u32, n: u32, out: u32) -> i32 {
    let t = match spherical(tri, mode) {
        Ok(t) => t,
        Err(e) => return e,
    };
    if mode & 1 != 0 {
        map(inp, n, out, |[u]| Ok(bits(t.sample_basu_owen(u))))
    } else {
        map(inp, n, out, |u: [u32; 2]| Ok(bits(t.sample_f32(u.map(f)))))
    }
}

/// Spherical triangle at `tri`: `n` directions to samples (`mode` bit 0 set: one
/// `u32` each, else two `f32`; bit 1: the `f64` path).
#[unsafe(no_mangle)]
pub extern "C" fn spherical_invert(tri: u32, mode: u32, inp: u32, n: u32, out: u32) -> i32 {
    let t = match spherical(tri, mode) {
        Ok(t) => t,
        Err(e) => return e,
    };
    if mode & 1 != 0 {
        map(inp, n, out, |w: [u32; 3]| {
            Ok([t.invert_basu_owen(w.map(f))])
        })
    } else {
        map(inp, n, out, |w: [u32; 3]| Ok(bits(t.invert_f32(w.map(f)))))
    }
}

fn randomization(kind: u32, parameter: u32) -> Option<Randomization> {
    Some(match kind {
        0 => Randomization::None,
        1 => Randomization::CranleyPatterson(parameter),
        2 => Randomization::Xor(parameter),
        3 => Randomization::Owen2(parameter),
        4 => Randomization::Owen4(parameter),
        _ => return None,
    })
}

/// Base-2 (`base` 2) or base-4 van der Corput points `start .. start + n` with a
/// randomization (`kind`: 0 none, 1 Cranley–Patterson, 2 XOR, 3 Owen base 2, 4 Owen
/// base 4; `parameter` its offset, mask or seed) to `out`.
#[unsafe(no_mangle)]
pub extern "C" fn van_der_corput(
    base: u32,
    kind: u32,
    parameter: u32,
    start: u32,
    n: u32,
    out: u32,
) -> i32 {
    let Some(r) = randomization(kind, parameter) else {
        return E_INVALID_ARGUMENT;
    };
    let Some(slice) = region(out, n as usize) else {
        return E_LENGTH;
    };
    let result = match base {
        2 => VanDerCorput2::randomized(r).points_from(start, slice),
        4 => VanDerCorput4::randomized(r).points_from(start, slice),
        _ => return E_INVALID_ARGUMENT,
    };
    match result {
        Ok(()) => 0,
        Err(GeneratorError::IndexOverflow) => E_INDEX_OVERFLOW,
        Err(_) => E_LENGTH,
    }
}

/// Sobol′ (0, 2) points `start .. start + n` (2 words each) with a randomization.
#[unsafe(no_mangle)]
pub extern "C" fn sobol02(kind: u32, parameter: u32, start: u32, n: u32, out: u32) -> i32 {
    let Some(r) = randomization(kind, parameter) else {
        return E_INVALID_ARGUMENT;
    };
    let Some(slice) = region(out, 2 * n as usize) else {
        return E_LENGTH;
    };
    let (pairs, _) = slice.as_chunks_mut::<2>();
    match Sobol02::randomized(r).points_from(start, pairs) {
        Ok(()) => 0,
        Err(GeneratorError::IndexOverflow) => E_INDEX_OVERFLOW,
        Err(_) => E_LENGTH,
    }
}

/// Words of the pmj02 region: the largest count's points (2 words each), then its
/// pmj02bn scratch (the larger variant's), both from the library's limits.
const PMJ_WORDS: usize = 2 * pmj::MAX_COUNT + pmj::scratch_words(pmj::MAX_COUNT, Variant::Pmj02Bn);

/// The pmj02 region (points, then scratch), apart from the buffer so that every count
/// the library supports fits: 231,424 words (904 KiB) at 65,536 points.
static mut PMJ: [u32; PMJ_WORDS] = [0; PMJ_WORDS];

/// The byte address of the pmj02 region, where [`pmj02`] leaves its points.
#[unsafe(no_mangle)]
pub extern "C" fn pmj02_points() -> u32 {
    (&raw const PMJ) as u32
}

/// pmj02 (`blue_noise` 0) or pmj02bn: the first `n` points for the (u32) seed into
/// the pmj02 region ([`pmj02_points`], 2 words each), its
/// scratch after them. Errors are the library's: [`E_UNSUPPORTED_COUNT`] unless `n` is
/// a power of two in `1..=65536`.
#[unsafe(no_mangle)]
pub extern "C" fn pmj02(blue_noise: u32, seed: u32, n: u32) -> i32 {
    let variant = if blue_noise != 0 {
        Variant::Pmj02Bn
    } else {
        Variant::Pmj02
    };
    let n = n as usize;
    if n > pmj::MAX_COUNT {
        return E_UNSUPPORTED_COUNT;
    }
    // SAFETY: wasm32 without threads runs one export at a time, and no export keeps a
    // reference past its return, so this is the only live reference.
    #[allow(clippy::deref_addrof)]
    let region = unsafe { &mut *(&raw mut PMJ) };
    let (points, scratch) = region.split_at_mut(2 * n);
    let (pairs, _) = points.as_chunks_mut::<2>();
    match pmj::points_into(pairs, scratch, variant, seed) {
        Ok(()) => 0,
        Err(PmjError::UnsupportedCount(_)) => E_UNSUPPORTED_COUNT,
        Err(PmjError::Length(_)) => E_SCRATCH_TOO_SMALL,
        Err(_) => E_NO_VALID_STRATUM,
    }
}

/// The generator behind [`pcg32_seed`] and [`pcg32_next`], kept between calls so that
/// a batch split into chunks is one stream.
static mut PCG: Pcg32 = Pcg32::new(0, 54);

/// Restarts the generator as `Pcg32::new(seed, stream)` (each a (high, low) pair).
#[unsafe(no_mangle)]
pub extern "C" fn pcg32_seed(seed_hi: u32, seed_lo: u32, stream_hi: u32, stream_lo: u32) {
    // SAFETY: one export at a time (see `words`); no reference outlives the call.
    unsafe {
        (&raw mut PCG).write(Pcg32::new(
            join(seed_hi, seed_lo),
            join(stream_hi, stream_lo),
        ));
    }
}

/// The generator's next `n` outputs to `out`.
#[unsafe(no_mangle)]
pub extern "C" fn pcg32_next(n: u32, out: u32) -> i32 {
    let Some(slice) = region(out, n as usize) else {
        return E_LENGTH;
    };
    // SAFETY: as in `pcg32_seed`.
    #[allow(clippy::deref_addrof)]
    let rng = unsafe { &mut *(&raw mut PCG) };
    for o in slice {
        *o = rng.next_u32();
    }
    0
}

/// The blue-noise Cranley–Patterson offset of pixel `(x, y)` in dimension `dim`.
#[unsafe(no_mangle)]
pub extern "C" fn blue_noise(x: u32, y: u32, dim: u32) -> u32 {
    blue_noise_offset(x, y, dim)
}

fn region(at: u32, len: usize) -> Option<&'static mut [u32]> {
    let at = at as usize;
    let end = at.checked_add(len).filter(|&e| e <= WORDS)?;
    Some(&mut words()[at..end])
}
