//! Spherical triangles: the directions a planar triangle subtends, sampled uniformly
//! (Arvo's map, `f32` samples) or low-discrepancy (one `u32` through the Basu–Owen
//! cells), with inverses, solid angle and density.
//!
//! The C struct holds only the three vertices; every call builds the library's
//! `SphericalTriangle` from them (`SphericalTriangle::new`: the `f32` fast path for a
//! well-conditioned triangle, else the `f64` setup), and the batch functions build it
//! once per call. The `trisample_spherical_*_precise` functions build it with
//! `SphericalTriangle::new_precise` (the `f64` path for every triangle).

use core::ffi::c_int;

use trisample::spherical::{SphericalTriangle, SphericalTriangleError};

use crate::trisample_status::{
    TRISAMPLE_ERROR_INVALID_ARGUMENT, TRISAMPLE_ERROR_NON_FINITE, TRISAMPLE_ERROR_ZERO_LENGTH,
};
use crate::{Arg, checks, get, map, pointers, put, status, trisample_status};

/// The spherical triangle spanned by the directions `a`, `b`, `c` (any non-zero finite
/// lengths; normalized by every function). A plain struct: fill it directly.
#[repr(C)]
#[derive(Clone, Copy)]
pub struct trisample_spherical_triangle {
    /// The first vertex direction.
    pub a: [f32; 3],
    /// The second vertex direction.
    pub b: [f32; 3],
    /// The third vertex direction.
    pub c: [f32; 3],
}

/// The library's constructor a function uses: `SphericalTriangle::new` (the `f32` fast
/// path where it applies) or, for the `trisample_spherical_*_precise` functions,
/// `SphericalTriangle::new_precise` (the `f64` path for every triangle). Each pair of C
/// functions shares one body below, which takes the constructor.
type New = fn([[f32; 3]; 3]) -> Result<SphericalTriangle, SphericalTriangleError>;
const FAST: New = SphericalTriangle::new;
const PRECISE: New = SphericalTriangle::new_precise;

/// Builds the library's triangle with `new`: `TRISAMPLE_ERROR_NON_FINITE` or
/// `TRISAMPLE_ERROR_ZERO_LENGTH` for bad vertices.
///
/// # Safety
/// `t` is NULL or points to a readable `trisample_spherical_triangle`.
unsafe fn build(
    t: *const trisample_spherical_triangle,
    new: New,
) -> Result<SphericalTriangle, trisample_status> {
    // SAFETY: C contract.
    let t = unsafe { get(t) }?;
    new([t.a, t.b, t.c]).map_err(|e| match e {
        SphericalTriangleError::NonFinite => TRISAMPLE_ERROR_NON_FINITE,
        SphericalTriangleError::ZeroLength => TRISAMPLE_ERROR_ZERO_LENGTH,
        _ => TRISAMPLE_ERROR_INVALID_ARGUMENT,
    })
}

// The shared bodies, one per function pair; `new` is `FAST` or `PRECISE`.

/// # Safety
/// The exported functions' C contract.
unsafe fn vertices(
    new: New,
    t: *const trisample_spherical_triangle,
    out: *mut [[f32; 3]; 3],
) -> c_int {
    // SAFETY: C contract.
    status((|| unsafe {
        pointers!(t, out)?;
        put(out, build(t, new)?.vertices())
    })())
}

/// # Safety
/// The exported functions' C contract.
unsafe fn solid_angle(new: New, t: *const trisample_spherical_triangle, out: *mut f32) -> c_int {
    // SAFETY: C contract.
    status((|| unsafe {
        pointers!(t, out)?;
        put(out, build(t, new)?.solid_angle())
    })())
}

/// # Safety
/// The exported functions' C contract.
unsafe fn hemisphere_deficit(
    new: New,
    t: *const trisample_spherical_triangle,
    out: *mut f64,
) -> c_int {
    // SAFETY: C contract.
    status((|| unsafe {
        pointers!(t, out)?;
        put(out, build(t, new)?.hemisphere_deficit())
    })())
}

/// # Safety
/// The exported functions' C contract.
unsafe fn pdf(
    new: New,
    t: *const trisample_spherical_triangle,
    w: *const [f32; 3],
    out: *mut f32,
) -> c_int {
    // SAFETY: C contract.
    status((|| unsafe {
        pointers!(t, w, out)?;
        put(out, build(t, new)?.pdf(get(w)?))
    })())
}

/// # Safety
/// The exported functions' C contract.
unsafe fn sample(
    new: New,
    t: *const trisample_spherical_triangle,
    u: [f32; 2],
    out: *mut [f32; 3],
) -> c_int {
    // SAFETY: C contract.
    status((|| unsafe {
        pointers!(t, out)?;
        put(out, build(t, new)?.sample_f32(u))
    })())
}

/// # Safety
/// The exported functions' C contract.
unsafe fn invert(
    new: New,
    t: *const trisample_spherical_triangle,
    w: *const [f32; 3],
    out: *mut [f32; 2],
) -> c_int {
    // SAFETY: C contract.
    status((|| unsafe {
        pointers!(t, w, out)?;
        put(out, build(t, new)?.invert_f32(get(w)?))
    })())
}

/// # Safety
/// The exported functions' C contract.
unsafe fn sample_basu_owen(
    new: New,
    t: *const trisample_spherical_triangle,
    u: u32,
    out: *mut [f32; 3],
) -> c_int {
    // SAFETY: C contract.
    status((|| unsafe {
        pointers!(t, out)?;
        put(out, build(t, new)?.sample_basu_owen(u))
    })())
}

/// # Safety
/// The exported functions' C contract.
unsafe fn invert_basu_owen(
    new: New,
    t: *const trisample_spherical_triangle,
    w: *const [f32; 3],
    out: *mut u32,
) -> c_int {
    // SAFETY: C contract.
    status((|| unsafe {
        pointers!(t, w, out)?;
        put(out, build(t, new)?.invert_basu_owen(get(w)?))
    })())
}

/// # Safety
/// The exported functions' C contract.
unsafe fn sample_slice(
    new: New,
    t: *const trisample_spherical_triangle,
    u: *const f32,
    n: usize,
    out: *mut f32,
) -> c_int {
    // SAFETY: C contract.
    status((|| unsafe {
        checks(
            &[
                Arg::one(t),
                Arg::n(u.cast::<[f32; 2]>(), n),
                Arg::n(out.cast::<[f32; 3]>(), n),
            ],
            &[(1, 2)],
        )?;
        let t = build(t, new)?;
        map(u.cast::<[f32; 2]>(), n, out.cast::<[f32; 3]>(), |u| {
            t.sample_f32(u)
        })
    })())
}

/// # Safety
/// The exported functions' C contract.
unsafe fn sample_basu_owen_slice(
    new: New,
    t: *const trisample_spherical_triangle,
    u: *const u32,
    n: usize,
    out: *mut f32,
) -> c_int {
    // SAFETY: C contract.
    status((|| unsafe {
        checks(
            &[Arg::one(t), Arg::n(u, n), Arg::n(out.cast::<[f32; 3]>(), n)],
            &[(1, 2)],
        )?;
        let t = build(t, new)?;
        map(u, n, out.cast::<[f32; 3]>(), |u| t.sample_basu_owen(u))
    })())
}

/// `out[0..3]` = the unit vertices `a, b, c` (normalized, rounded to `f32`: the
/// triangle that is sampled). Errors: `TRISAMPLE_ERROR_NULL`, `TRISAMPLE_ERROR_NON_FINITE`
/// (a NaN or infinite coordinate), `TRISAMPLE_ERROR_ZERO_LENGTH` (a zero vertex); every
/// `trisample_spherical_*` function checks the same.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_spherical_vertices(
    t: *const trisample_spherical_triangle,
    out: *mut [[f32; 3]; 3],
) -> c_int {
    // SAFETY: C contract.
    unsafe { vertices(FAST, t, out) }
}

/// `*out` = the solid angle in steradians, in `[0, 2π)` (0 when degenerate).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_spherical_solid_angle(
    t: *const trisample_spherical_triangle,
    out: *mut f32,
) -> c_int {
    // SAFETY: C contract.
    unsafe { solid_angle(FAST, t, out) }
}

/// `*out` = `2π - Ω` in `f64`, computed without cancellation (`2π` when degenerate).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_spherical_hemisphere_deficit(
    t: *const trisample_spherical_triangle,
    out: *mut f64,
) -> c_int {
    // SAFETY: C contract.
    unsafe { hemisphere_deficit(FAST, t, out) }
}

/// `*out` = 1 when the triangle is degenerate (on one great circle, or two vertices
/// antipodal): solid angle and density 0, samples on its sides; else 0.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_spherical_is_degenerate(
    t: *const trisample_spherical_triangle,
    out: *mut c_int,
) -> c_int {
    // SAFETY: C contract.
    status((|| unsafe {
        pointers!(t, out)?;
        put(out, c_int::from(build(t, FAST)?.is_degenerate()))
    })())
}

/// `*out` = 1 when the plain `trisample_spherical_*` functions use the `f32` fast path
/// (a well-conditioned triangle: samples within `FAST_PATH_BOUND`, `1.07e-6` rad, of the
/// triangle; vertices, solid angle and density from its `f32` setup too; inverses in
/// `f64`), else 0; the `_precise` functions never do.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_spherical_uses_f32_fast_path(
    t: *const trisample_spherical_triangle,
    out: *mut c_int,
) -> c_int {
    // SAFETY: C contract.
    status((|| unsafe {
        pointers!(t, out)?;
        put(out, c_int::from(build(t, FAST)?.uses_f32_fast_path()))
    })())
}

/// `*out` = the density of `trisample_spherical_sample` with respect to solid angle at
/// the direction `w` (`1/Ω`, or the planar fallback's exact density; 0 when
/// degenerate, or for a zero or non-finite `w`).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_spherical_pdf(
    t: *const trisample_spherical_triangle,
    w: *const [f32; 3],
    out: *mut f32,
) -> c_int {
    // SAFETY: C contract.
    unsafe { pdf(FAST, t, w, out) }
}

/// `out[0..3]` = the unit direction of the sample `(u0, u1)` in `[0, 1)` (Arvo's map,
/// in `f32` on the fast path, else in `f64`).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_spherical_sample(
    t: *const trisample_spherical_triangle,
    u0: f32,
    u1: f32,
    out: *mut [f32; 3],
) -> c_int {
    // SAFETY: C contract.
    unsafe { sample(FAST, t, [u0, u1], out) }
}

/// `out[0..2]` = the sample whose image is the direction `w` (the inverse of
/// `trisample_spherical_sample`).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_spherical_invert(
    t: *const trisample_spherical_triangle,
    w: *const [f32; 3],
    out: *mut [f32; 2],
) -> c_int {
    // SAFETY: C contract.
    unsafe { invert(FAST, t, w, out) }
}

/// `out[0..3]` = the unit direction of the `u32` sample `u`: Basu–Owen point, then the
/// low-distortion square, then Arvo's map (equal-area cells).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_spherical_sample_basu_owen(
    t: *const trisample_spherical_triangle,
    u: u32,
    out: *mut [f32; 3],
) -> c_int {
    // SAFETY: C contract.
    unsafe { sample_basu_owen(FAST, t, u, out) }
}

/// `*out` = the `u32` sample whose cell contains the direction `w`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_spherical_invert_basu_owen(
    t: *const trisample_spherical_triangle,
    w: *const [f32; 3],
    out: *mut u32,
) -> c_int {
    // SAFETY: C contract.
    unsafe { invert_basu_owen(FAST, t, w, out) }
}

/// `out[3i..3i+3]` = `trisample_spherical_sample` of `(u[2i], u[2i+1])`, `i < n` (`2n`
/// floats in, `3n` out). Errors as `trisample_basu_owen_sample_slice`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_spherical_sample_slice(
    t: *const trisample_spherical_triangle,
    u: *const f32,
    n: usize,
    out: *mut f32,
) -> c_int {
    // SAFETY: C contract.
    unsafe { sample_slice(FAST, t, u, n, out) }
}

/// `out[3i..3i+3]` = `trisample_spherical_sample_basu_owen(u[i])`, `i < n`. Errors as
/// `trisample_basu_owen_sample_slice`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_spherical_sample_basu_owen_slice(
    t: *const trisample_spherical_triangle,
    u: *const u32,
    n: usize,
    out: *mut f32,
) -> c_int {
    // SAFETY: C contract.
    unsafe { sample_basu_owen_slice(FAST, t, u, n, out) }
}

// The `f64` path (`SphericalTriangle::new_precise`): every function above but
// `is_degenerate` (the same on both paths), named with `_precise`.

/// As `trisample_spherical_vertices`, on the `f64` path for every triangle (the crate's
/// `SphericalTriangle::new_precise`: never the `f32` fast path; the `f64` path's
/// results, the same on every target).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_spherical_vertices_precise(
    t: *const trisample_spherical_triangle,
    out: *mut [[f32; 3]; 3],
) -> c_int {
    // SAFETY: C contract.
    unsafe { vertices(PRECISE, t, out) }
}

/// As `trisample_spherical_solid_angle`, on the `f64` path for every triangle (the crate's
/// `SphericalTriangle::new_precise`: never the `f32` fast path; the `f64` path's
/// results, the same on every target).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_spherical_solid_angle_precise(
    t: *const trisample_spherical_triangle,
    out: *mut f32,
) -> c_int {
    // SAFETY: C contract.
    unsafe { solid_angle(PRECISE, t, out) }
}

/// As `trisample_spherical_hemisphere_deficit`, on the `f64` path for every triangle (the crate's
/// `SphericalTriangle::new_precise`: never the `f32` fast path; the `f64` path's
/// results, the same on every target).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_spherical_hemisphere_deficit_precise(
    t: *const trisample_spherical_triangle,
    out: *mut f64,
) -> c_int {
    // SAFETY: C contract.
    unsafe { hemisphere_deficit(PRECISE, t, out) }
}

/// As `trisample_spherical_pdf`, on the `f64` path for every triangle (the crate's
/// `SphericalTriangle::new_precise`: never the `f32` fast path; the `f64` path's
/// results, the same on every target).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_spherical_pdf_precise(
    t: *const trisample_spherical_triangle,
    w: *const [f32; 3],
    out: *mut f32,
) -> c_int {
    // SAFETY: C contract.
    unsafe { pdf(PRECISE, t, w, out) }
}

/// As `trisample_spherical_sample`, on the `f64` path for every triangle (the crate's
/// `SphericalTriangle::new_precise`: never the `f32` fast path; the `f64` path's
/// results, the same on every target).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_spherical_sample_precise(
    t: *const trisample_spherical_triangle,
    u0: f32,
    u1: f32,
    out: *mut [f32; 3],
) -> c_int {
    // SAFETY: C contract.
    unsafe { sample(PRECISE, t, [u0, u1], out) }
}

/// As `trisample_spherical_invert`, on the `f64` path for every triangle (the crate's
/// `SphericalTriangle::new_precise`: never the `f32` fast path; the `f64` path's
/// results, the same on every target).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_spherical_invert_precise(
    t: *const trisample_spherical_triangle,
    w: *const [f32; 3],
    out: *mut [f32; 2],
) -> c_int {
    // SAFETY: C contract.
    unsafe { invert(PRECISE, t, w, out) }
}

/// As `trisample_spherical_sample_basu_owen`, on the `f64` path for every triangle (the crate's
/// `SphericalTriangle::new_precise`: never the `f32` fast path; the `f64` path's
/// results, the same on every target).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_spherical_sample_basu_owen_precise(
    t: *const trisample_spherical_triangle,
    u: u32,
    out: *mut [f32; 3],
) -> c_int {
    // SAFETY: C contract.
    unsafe { sample_basu_owen(PRECISE, t, u, out) }
}

/// As `trisample_spherical_invert_basu_owen`, on the `f64` path for every triangle (the crate's
/// `SphericalTriangle::new_precise`: never the `f32` fast path; the `f64` path's
/// results, the same on every target).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_spherical_invert_basu_owen_precise(
    t: *const trisample_spherical_triangle,
    w: *const [f32; 3],
    out: *mut u32,
) -> c_int {
    // SAFETY: C contract.
    unsafe { invert_basu_owen(PRECISE, t, w, out) }
}

/// As `trisample_spherical_sample_slice`, on the `f64` path for every triangle (the crate's
/// `SphericalTriangle::new_precise`: never the `f32` fast path; the `f64` path's
/// results, the same on every target).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_spherical_sample_slice_precise(
    t: *const trisample_spherical_triangle,
    u: *const f32,
    n: usize,
    out: *mut f32,
) -> c_int {
    // SAFETY: C contract.
    unsafe { sample_slice(PRECISE, t, u, n, out) }
}

/// As `trisample_spherical_sample_basu_owen_slice`, on the `f64` path for every triangle (the crate's
/// `SphericalTriangle::new_precise`: never the `f32` fast path; the `f64` path's
/// results, the same on every target).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_spherical_sample_basu_owen_slice_precise(
    t: *const trisample_spherical_triangle,
    u: *const u32,
    n: usize,
    out: *mut f32,
) -> c_int {
    // SAFETY: C contract.
    unsafe { sample_basu_owen_slice(PRECISE, t, u, n, out) }
}
