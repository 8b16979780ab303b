//! The crate's 3-vector operations, in one place: the `f64` forms the spherical
//! triangles, the triangle lights and the light choice compute with, and the same
//! operations on `f32` vectors in [`single`] for the spherical `f32` fast path.
//! Vertices and samples arrive as `f32`, whose conversion to `f64` is exact; working in
//! `f64` leaves the final rounding to `f32` as the dominant error (see the
//! [`spherical`](crate::spherical) docs).
//!
//! Each function is the plain formula, evaluated left to right, so moving a caller onto
//! it changes no bit. Copies that differ on purpose stay with their callers, each with
//! a comment saying why: the exact-product cross product and the bounded unit vectors
//! of the fast path (`spherical/fast.rs`), the divide-by-length unit vector of the
//! light sampler (`light/sampling.rs`) and the per-coordinate, any-dimension difference
//! of the planar geometry kernel (`geometry.rs`).

pub(crate) type V3 = [f64; 3];

#[inline]
pub(crate) fn widen(a: [f32; 3]) -> V3 {
    a.map(f64::from)
}

/// Each component rounded to nearest `f32`.
#[inline]
#[allow(clippy::cast_possible_truncation)] // rounding to f32 is the point
pub(crate) fn narrow(a: V3) -> [f32; 3] {
    a.map(|x| x as f32)
}

#[inline]
pub(crate) fn sub(a: V3, b: V3) -> V3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

#[inline]
pub(crate) fn add(a: V3, b: V3) -> V3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

#[inline]
pub(crate) fn scale(a: V3, s: f64) -> V3 {
    [a[0] * s, a[1] * s, a[2] * s]
}

#[inline]
pub(crate) fn dot(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

#[inline]
pub(crate) fn cross(a: V3, b: V3) -> V3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// `|a|²`, that is `a·a`.
#[inline]
pub(crate) fn length_squared(a: V3) -> f64 {
    dot(a, a)
}

#[inline]
pub(crate) fn length(a: V3) -> f64 {
    libm::sqrt(dot(a, a))
}

/// `a / |a|`, or `None` when `a` is zero or not finite. The vector is first divided by
/// its largest component, so neither huge nor subnormal inputs overflow or underflow.
#[inline]
pub(crate) fn normalize(a: V3) -> Option<V3> {
    let m = a[0].abs().max(a[1].abs()).max(a[2].abs());
    if !m.is_finite() || !a.iter().all(|x| x.is_finite()) || m == 0.0 {
        return None;
    }
    // Dividing each component (not multiplying by 1/m, which overflows for subnormal m).
    let a = a.map(|x| x / m);
    // |a| is now in [1, √3].
    Some(scale(a, 1.0 / length(a)))
}

/// The unit vector at `p` (unit) tangent to the great circle towards `q`, from
/// `(p × (q - p)) × p` (the difference keeps it accurate when `q` is close to `p`);
/// `None` when `q` is `±p` to working precision.
#[inline]
pub(crate) fn tangent_towards(p: V3, q: V3) -> Option<V3> {
    normalize(cross(cross(p, sub(q, p)), p))
}

/// `a + t·d` (each component `a + (t·d)`, two roundings).
#[inline]
pub(crate) fn axpy(a: V3, t: f64, d: V3) -> V3 {
    add(a, scale(d, t))
}

/// The same operations on `f32` vectors, evaluated in `f32`.
pub(crate) mod single {
    /// An `f32` 3-vector.
    pub(crate) type F3 = [f32; 3];

    #[inline]
    pub(crate) fn sub(a: F3, b: F3) -> F3 {
        [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
    }

    #[inline]
    pub(crate) fn add(a: F3, b: F3) -> F3 {
        [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
    }

    #[inline]
    pub(crate) fn scale(a: F3, s: f32) -> F3 {
        [a[0] * s, a[1] * s, a[2] * s]
    }

    #[inline]
    pub(crate) fn dot(a: F3, b: F3) -> f32 {
        a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
    }

    #[inline]
    pub(crate) fn cross(a: F3, b: F3) -> F3 {
        [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ]
    }
}
