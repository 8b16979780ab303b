//! World-space triangles: `trisample_triangle` (`f32` vertices, an opaque value built
//! once) and `trisample_fixed_triangle` (`int32_t` fixed-point vertices, a plain
//! struct), both 3-D.

use core::ffi::c_int;

use trisample::{Barycentric, FixedTriangle, Triangle};
use trisample::{BasuOwen, BasuOwen64, LowDistortion, SquareRoot};

use crate::planar::{point, point_64};
use crate::trisample_status::TRISAMPLE_ERROR_NON_FINITE;
use crate::{Arg, checks, get, map, pointers, put, status};

/// A 3-D triangle with `f32` vertices `A, B, C` and its area, built by
/// `trisample_triangle_new`. Opaque: copy it by value, do not write its words (any
/// words are safe to pass, but only `trisample_triangle_new` makes a meaningful one).
#[repr(C)]
#[derive(Clone, Copy)]
pub struct trisample_triangle {
    opaque: [f32; 10],
}

// The opaque words are exactly a `Triangle<3>`: f32 fields only, so every bit pattern is
// a valid one. These fail the build if the library's type ever changes shape.
const _: () = assert!(size_of::<Triangle<3>>() == size_of::<trisample_triangle>());
const _: () = assert!(align_of::<Triangle<3>>() == align_of::<trisample_triangle>());

/// Reads the `Triangle` out of a C pointer.
///
/// # Safety
/// `t` is NULL or points to a readable `trisample_triangle`.
unsafe fn triangle(t: *const trisample_triangle) -> Result<Triangle<3>, crate::trisample_status> {
    // SAFETY: same size and alignment (asserted above), every bit pattern valid.
    unsafe { get(t.cast::<Triangle<3>>()) }
}

/// A 3-D triangle with `int32_t` fixed-point vertices `A, B, C` (any fixed-point format;
/// points come back in the same format). A plain struct: fill `vertices` directly.
#[repr(C)]
#[derive(Clone, Copy)]
pub struct trisample_fixed_triangle {
    /// `vertices[0]` is `A`, `[1]` is `B`, `[2]` is `C`.
    pub vertices: [[i32; 3]; 3],
}

unsafe fn fixed(
    t: *const trisample_fixed_triangle,
) -> Result<FixedTriangle<3>, crate::trisample_status> {
    // SAFETY: C contract.
    Ok(FixedTriangle::new(unsafe { get(t) }?.vertices))
}

/// `*out` = the triangle with vertices `v[0]` (`A`), `v[1]` (`B`), `v[2]` (`C`).
/// `TRISAMPLE_ERROR_NON_FINITE` when a coordinate is NaN or infinite (degenerate
/// triangles are accepted: area 0, pdf 0). NULL: `TRISAMPLE_ERROR_NULL`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_triangle_new(
    v: *const [[f32; 3]; 3],
    out: *mut trisample_triangle,
) -> c_int {
    // SAFETY: C contract; same layout (asserted above).
    status((|| unsafe {
        pointers!(v, out)?;
        let t = Triangle::new(get(v)?).map_err(|_| TRISAMPLE_ERROR_NON_FINITE)?;
        put(out.cast::<Triangle<3>>(), t)
    })())
}

/// `out[0..3]` = the vertices `A, B, C`. NULL: `TRISAMPLE_ERROR_NULL`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_triangle_vertices(
    t: *const trisample_triangle,
    out: *mut [[f32; 3]; 3],
) -> c_int {
    // SAFETY: C contract.
    status((|| unsafe {
        pointers!(t, out)?;
        put(out, triangle(t)?.vertices())
    })())
}

/// `*out` = the area (0 for a degenerate triangle). NULL: `TRISAMPLE_ERROR_NULL`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_triangle_area(
    t: *const trisample_triangle,
    out: *mut f32,
) -> c_int {
    // SAFETY: C contract.
    status((|| unsafe {
        pointers!(t, out)?;
        put(out, triangle(t)?.area())
    })())
}

/// `*out` = the density of every map's samples with respect to area, `1/area` (0 for a
/// degenerate triangle). NULL: `TRISAMPLE_ERROR_NULL`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_triangle_pdf(
    t: *const trisample_triangle,
    out: *mut f32,
) -> c_int {
    // SAFETY: C contract.
    status((|| unsafe {
        pointers!(t, out)?;
        put(out, triangle(t)?.pdf())
    })())
}

/// `out[0..3]` = the world point `b0·A + b1·B + b2·C` of `b[0..3]` (raw 0.32), rounded
/// once to `f32`. `TRISAMPLE_ERROR_NOT_A_POINT` unless the words add up to `2^32`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_triangle_point(
    t: *const trisample_triangle,
    b: *const [u32; 3],
    out: *mut [f32; 3],
) -> c_int {
    // SAFETY: C contract.
    status((|| unsafe {
        pointers!(t, b, out)?;
        put(out, triangle(t)?.point(point(get(b)?)?))
    })())
}

/// `trisample_triangle_point` for a 64-bit point (raw 0.64, adding up to `2^64`).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_triangle_point_64(
    t: *const trisample_triangle,
    b: *const [u64; 3],
    out: *mut [f32; 3],
) -> c_int {
    // SAFETY: C contract.
    status((|| unsafe {
        pointers!(t, b, out)?;
        put(out, triangle(t)?.point(point_64(get(b)?)?))
    })())
}

/// `out[0..3]` = the raw 0.32 barycentrics of `p`'s projection onto the triangle's
/// plane, clamped into the triangle (a non-finite `p` counts as `C`).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_triangle_barycentric(
    t: *const trisample_triangle,
    p: *const [f32; 3],
    out: *mut [u32; 3],
) -> c_int {
    // SAFETY: C contract.
    status((|| unsafe {
        pointers!(t, p, out)?;
        put(
            out,
            triangle(t)?.barycentric::<Barycentric>(get(p)?).to_bits(),
        )
    })())
}

/// `out[0..3]` = the world point of the Basu–Owen sample `u`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_triangle_sample_basu_owen(
    t: *const trisample_triangle,
    u: u32,
    out: *mut [f32; 3],
) -> c_int {
    // SAFETY: C contract.
    status((|| unsafe {
        pointers!(t, out)?;
        put(out, triangle(t)?.sample::<BasuOwen>(u))
    })())
}

/// `out[0..3]` = the world point of the 64-bit Basu–Owen sample `u`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_triangle_sample_basu_owen_64(
    t: *const trisample_triangle,
    u: u64,
    out: *mut [f32; 3],
) -> c_int {
    // SAFETY: C contract.
    status((|| unsafe {
        pointers!(t, out)?;
        put(out, triangle(t)?.sample::<BasuOwen64>(u))
    })())
}

/// `out[0..3]` = the world point of the square-root sample `(u0, u1)`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_triangle_sample_square_root(
    t: *const trisample_triangle,
    u0: u32,
    u1: u32,
    out: *mut [f32; 3],
) -> c_int {
    // SAFETY: C contract.
    status((|| unsafe {
        pointers!(t, out)?;
        put(out, triangle(t)?.sample::<SquareRoot>([u0, u1]))
    })())
}

/// `out[0..3]` = the world point of the low-distortion sample `(u0, u1)`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_triangle_sample_low_distortion(
    t: *const trisample_triangle,
    u0: u32,
    u1: u32,
    out: *mut [f32; 3],
) -> c_int {
    // SAFETY: C contract.
    status((|| unsafe {
        pointers!(t, out)?;
        put(out, triangle(t)?.sample::<LowDistortion>([u0, u1]))
    })())
}

/// `*out` = the Basu–Owen sample whose cell contains `p` (projected onto the plane and
/// clamped into the triangle).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_triangle_invert_basu_owen(
    t: *const trisample_triangle,
    p: *const [f32; 3],
    out: *mut u32,
) -> c_int {
    // SAFETY: C contract.
    status((|| unsafe {
        pointers!(t, p, out)?;
        put(out, triangle(t)?.invert::<BasuOwen>(get(p)?))
    })())
}

/// `*out` = the 64-bit Basu–Owen sample whose cell contains `p`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_triangle_invert_basu_owen_64(
    t: *const trisample_triangle,
    p: *const [f32; 3],
    out: *mut u64,
) -> c_int {
    // SAFETY: C contract.
    status((|| unsafe {
        pointers!(t, p, out)?;
        put(out, triangle(t)?.invert::<BasuOwen64>(get(p)?))
    })())
}

/// `out[0..2]` = the square-root sample whose cell contains `p`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_triangle_invert_square_root(
    t: *const trisample_triangle,
    p: *const [f32; 3],
    out: *mut [u32; 2],
) -> c_int {
    // SAFETY: C contract.
    status((|| unsafe {
        pointers!(t, p, out)?;
        put(out, triangle(t)?.invert::<SquareRoot>(get(p)?))
    })())
}

/// `out[0..2]` = the low-distortion sample whose cell contains `p`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_triangle_invert_low_distortion(
    t: *const trisample_triangle,
    p: *const [f32; 3],
    out: *mut [u32; 2],
) -> c_int {
    // SAFETY: C contract.
    status((|| unsafe {
        pointers!(t, p, out)?;
        put(out, triangle(t)?.invert::<LowDistortion>(get(p)?))
    })())
}

/// `out[3i..3i+3]` = the world point of the Basu–Owen sample `u[i]`, `i < n` (`n`
/// samples in, `3n` floats out). Errors as `trisample_basu_owen_sample_slice`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_triangle_sample_basu_owen_slice(
    t: *const trisample_triangle,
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
        let t = triangle(t)?;
        map(u, n, out.cast::<[f32; 3]>(), |u| t.sample::<BasuOwen>(u))
    })())
}

// ---------------------------------------------------------------------------------
// Fixed-point triangles

/// `*out` = the area in squared raw units (computed in `f64`; 0 when degenerate).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_fixed_triangle_area(
    t: *const trisample_fixed_triangle,
    out: *mut f64,
) -> c_int {
    // SAFETY: C contract.
    status((|| unsafe {
        pointers!(t, out)?;
        put(out, fixed(t)?.area())
    })())
}

/// `*out` = `1/area` in squared raw units (0 when degenerate).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_fixed_triangle_pdf(
    t: *const trisample_fixed_triangle,
    out: *mut f32,
) -> c_int {
    // SAFETY: C contract.
    status((|| unsafe {
        pointers!(t, out)?;
        put(out, fixed(t)?.pdf())
    })())
}

/// `out[0..3]` = `b0·A + b1·B + b2·C` for `b[0..3]` (raw 0.32), exact and rounded once
/// to nearest (ties towards +infinity). `TRISAMPLE_ERROR_NOT_A_POINT` unless the words
/// add up to `2^32`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_fixed_triangle_point(
    t: *const trisample_fixed_triangle,
    b: *const [u32; 3],
    out: *mut [i32; 3],
) -> c_int {
    // SAFETY: C contract.
    status((|| unsafe {
        pointers!(t, b, out)?;
        put(out, fixed(t)?.point(point(get(b)?)?))
    })())
}

/// `out[0..3]` = the point of the Basu–Owen sample `u`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_fixed_triangle_sample_basu_owen(
    t: *const trisample_fixed_triangle,
    u: u32,
    out: *mut [i32; 3],
) -> c_int {
    // SAFETY: C contract.
    status((|| unsafe {
        pointers!(t, out)?;
        put(out, fixed(t)?.sample::<BasuOwen>(u))
    })())
}

/// `out[0..3]` = the point of the square-root sample `(u0, u1)`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_fixed_triangle_sample_square_root(
    t: *const trisample_fixed_triangle,
    u0: u32,
    u1: u32,
    out: *mut [i32; 3],
) -> c_int {
    // SAFETY: C contract.
    status((|| unsafe {
        pointers!(t, out)?;
        put(out, fixed(t)?.sample::<SquareRoot>([u0, u1]))
    })())
}

/// `out[0..3]` = the point of the low-distortion sample `(u0, u1)`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_fixed_triangle_sample_low_distortion(
    t: *const trisample_fixed_triangle,
    u0: u32,
    u1: u32,
    out: *mut [i32; 3],
) -> c_int {
    // SAFETY: C contract.
    status((|| unsafe {
        pointers!(t, out)?;
        put(out, fixed(t)?.sample::<LowDistortion>([u0, u1]))
    })())
}

/// `*out` = the Basu–Owen sample whose cell contains `p` (projected onto the plane,
/// clamped into the triangle; computed in `f64`).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_fixed_triangle_invert_basu_owen(
    t: *const trisample_fixed_triangle,
    p: *const [i32; 3],
    out: *mut u32,
) -> c_int {
    // SAFETY: C contract.
    status((|| unsafe {
        pointers!(t, p, out)?;
        put(out, fixed(t)?.invert::<BasuOwen>(get(p)?))
    })())
}

/// `out[0..2]` = the square-root sample whose cell contains `p`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_fixed_triangle_invert_square_root(
    t: *const trisample_fixed_triangle,
    p: *const [i32; 3],
    out: *mut [u32; 2],
) -> c_int {
    // SAFETY: C contract.
    status((|| unsafe {
        pointers!(t, p, out)?;
        put(out, fixed(t)?.invert::<SquareRoot>(get(p)?))
    })())
}

/// `out[0..2]` = the low-distortion sample whose cell contains `p`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_fixed_triangle_invert_low_distortion(
    t: *const trisample_fixed_triangle,
    p: *const [i32; 3],
    out: *mut [u32; 2],
) -> c_int {
    // SAFETY: C contract.
    status((|| unsafe {
        pointers!(t, p, out)?;
        put(out, fixed(t)?.invert::<LowDistortion>(get(p)?))
    })())
}

/// `out[3i..3i+3]` = the point of the Basu–Owen sample `u[i]`, `i < n`. Errors as
/// `trisample_basu_owen_sample_slice`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn trisample_fixed_triangle_sample_basu_owen_slice(
    t: *const trisample_fixed_triangle,
    u: *const u32,
    n: usize,
    out: *mut i32,
) -> c_int {
    // SAFETY: C contract.
    status((|| unsafe {
        checks(
            &[Arg::one(t), Arg::n(u, n), Arg::n(out.cast::<[i32; 3]>(), n)],
            &[(1, 2)],
        )?;
        let t = fixed(t)?;
        map(u, n, out.cast::<[i32; 3]>(), |u| t.sample::<BasuOwen>(u))
    })())
}
