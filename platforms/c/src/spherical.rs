//! Spherical triangles: the directions a planar triangle subtends, sampled uniformly
//! (Arvo's map, `f32` samples) or low-discrepancy (one `u32` through the Basu–Owen
//! cells), with inverses, solid angle and density.
//!
//! The C struct holds only the three vertices; every call builds the library's
//! `SphericalTriangle` from them (a few dozen `f64` operations and two `atan2`), and the
//! batch functions build it once per call.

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

/// Builds the library's triangle: `TRISAMPLE_ERROR_NON_FINITE` or
/// `TRISAMPLE_ERROR_ZERO_LENGTH` for bad vertices.
///
/// # Safety
/// `t` is NULL or points to a readable `trisample_spherical_triangle`.
unsafe fn spherical(
    t: *const trisample_spherical_triangle,
) -> Result<SphericalTriangle, trisample_status> {
    // SAFETY: C contract.
    let t = unsafe { get(t) }?;
    SphericalTriangle::new([t.a, t.b, t.c]).map_err(|e| match e {
        SphericalTriangleError::NonFinite => TRISAMPLE_ERROR_NON_FINITE,
        SphericalTriangleError::ZeroLength => TRISAMPLE_ERROR_ZERO_LENGTH,
        _ => TRISAMPLE_ERROR_INVALID_ARGUMENT,
    })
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
    status((|| unsafe {
        pointers!(t, out)?;
        put(out, spherical(t)?.vertices())
    })())
}

/// `*out` = the solid angle in steradians, in `[0, 2π)` (0 when degenerate).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_spherical_solid_angle(
    t: *const trisample_spherical_triangle,
    out: *mut f32,
) -> c_int {
    // SAFETY: C contract.
    status((|| unsafe {
        pointers!(t, out)?;
        put(out, spherical(t)?.solid_angle())
    })())
}

/// `*out` = `2π - Ω` in `f64`, computed without cancellation (`2π` when degenerate).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_spherical_hemisphere_deficit(
    t: *const trisample_spherical_triangle,
    out: *mut f64,
) -> c_int {
    // SAFETY: C contract.
    status((|| unsafe {
        pointers!(t, out)?;
        put(out, spherical(t)?.hemisphere_deficit())
    })())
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
        put(out, c_int::from(spherical(t)?.is_degenerate()))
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
    status((|| unsafe {
        pointers!(t, w, out)?;
        put(out, spherical(t)?.pdf(get(w)?))
    })())
}

/// `out[0..3]` = the unit direction of the sample `(u0, u1)` in `[0, 1)` (Arvo's map,
/// computed in `f64`).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_spherical_sample(
    t: *const trisample_spherical_triangle,
    u0: f32,
    u1: f32,
    out: *mut [f32; 3],
) -> c_int {
    // SAFETY: C contract.
    status((|| unsafe {
        pointers!(t, out)?;
        put(out, spherical(t)?.sample([u0, u1]))
    })())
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
    status((|| unsafe {
        pointers!(t, w, out)?;
        put(out, spherical(t)?.invert(get(w)?))
    })())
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
    status((|| unsafe {
        pointers!(t, out)?;
        put(out, spherical(t)?.sample_basu_owen(u))
    })())
}

/// `*out` = the `u32` sample whose cell contains the direction `w`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_spherical_invert_basu_owen(
    t: *const trisample_spherical_triangle,
    w: *const [f32; 3],
    out: *mut u32,
) -> c_int {
    // SAFETY: C contract.
    status((|| unsafe {
        pointers!(t, w, out)?;
        put(out, spherical(t)?.invert_basu_owen(get(w)?))
    })())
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
    status((|| unsafe {
        checks(
            &[
                Arg::one(t),
                Arg::n(u.cast::<[f32; 2]>(), n),
                Arg::n(out.cast::<[f32; 3]>(), n),
            ],
            &[(1, 2)],
        )?;
        let t = spherical(t)?;
        map(u.cast::<[f32; 2]>(), n, out.cast::<[f32; 3]>(), |u| {
            t.sample(u)
        })
    })())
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
    status((|| unsafe {
        checks(
            &[Arg::one(t), Arg::n(u, n), Arg::n(out.cast::<[f32; 3]>(), n)],
            &[(1, 2)],
        )?;
        let t = spherical(t)?;
        map(u, n, out.cast::<[f32; 3]>(), |u| t.sample_basu_owen(u))
    })())
}
