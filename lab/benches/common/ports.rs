//! Bench-local PORTS of published code, for comparison only: they are not library code
//! and nothing in `src/` calls them.
//!
//! Each is a line-by-line Rust transcription of the C++ it names, kept as close to the
//! original as the languages allow, so that the benchmark measures the published
//! algorithm and not an improved one.
//!
//! The BASELINEs at the end are not ports: they are the few lines a user with std writes
//! instead of calling this crate (the traditional square-root map with `f32::sqrt`).

/// PORT of the seed document's `LowDiscrepancySampleTriangle` (Pharr, "Adventures in
/// Sampling Points on Triangles (Part 1)", 2019): the 16-step loop over base-4 digits
/// with a `switch` on the digit, in `f32` (`Float = float`, `Point2f`).
///
/// The one forced difference: C++ `uint32_t(u * (1ull << 32))` is undefined when the
/// product rounds up to `2^32` (the seed's known defect near `u = 1`); Rust's `as`
/// saturates there instead.
pub fn seed_loop_f32(u: f32) -> [f32; 3] {
    type P = [f32; 2];
    fn half(p: P, q: P) -> P {
        [(p[0] + q[0]) / 2.0, (p[1] + q[1]) / 2.0]
    }
    let uf = (u * 4_294_967_296.0_f32) as u32; // Convert to fixed point
    let (mut a, mut b, mut c): (P, P, P) = ([1.0, 0.0], [0.0, 1.0], [0.0, 0.0]);
    for i in 0..16 {
        let d = (uf >> (2 * (15 - i))) & 0x3; // Get the digit
        let (an, bn, cn) = match d {
            0 => (half(b, c), half(a, c), half(a, b)),
            1 => (a, half(a, b), half(a, c)),
            2 => (half(b, a), b, half(b, c)),
            _ => (half(c, a), half(c, b), c),
        };
        a = an;
        b = bn;
        c = cn;
    }
    let r = [(a[0] + b[0] + c[0]) / 3.0, (a[1] + b[1] + c[1]) / 3.0];
    [r[0], r[1], 1.0 - r[0] - r[1]]
}

/// PORT of Andrew Willmott's branchless loop (Pharr, "Adventures in Sampling Points on
/// Triangles (Part 1.5)", 2019): one corner and a signed width, 16 steps, no `switch`.
///
/// Transcribed as published, including its final offset `w / 3`: after the loop `w` is
/// half the final cell's signed side, so the published point sits `2^-17 / 3` from the
/// seed's centroid in each coordinate (well below `f32` resolution near one, visible
/// near zero). The benchmark keeps it: it times the published code.
pub fn willmott_loop_f32(u: f32) -> [f32; 3] {
    let mut uf = (u * 4_294_967_296.0_f32) as u32; // Fixed point
    let (mut cx, mut cy) = (0.0_f32, 0.0_f32);
    let mut w = 0.5_f32;
    for _ in 0..16 {
        let uu = uf >> 30;
        let flip = (uu & 3) == 0;
        cy += f32::from(u8::from((uu & 1) == 0)) * w;
        cx += f32::from(u8::from((uu & 2) == 0)) * w;
        w *= if flip { -0.5 } else { 0.5 };
        uf <<= 2;
    }
    let (b0, b1) = (cx + w / 3.0, cy + w / 3.0);
    [b0, b1, 1.0 - b0 - b1]
}

/// BASELINE (not a port, not library code): the traditional square-root map as a
/// renderer author writes it with std, from two raw `u32` samples: each to `f32` in
/// `[0, 1)` by `(u >> 8) as f32 * 2^-24`, then pbrt's `su = √u0`,
/// `[1 - su, u1·su, su - u1·su]` with std's `f32::sqrt` (an intrinsic: `sqrtss`/`sqrtps`,
/// vectorizable). No clamping (the conversion already gives `[0, 1)`).
#[inline(always)]
pub fn plain_std_sqrt_u32(u: [u32; 2]) -> [f32; 3] {
    let u0 = (u[0] >> 8) as f32 * (1.0 / 16_777_216.0);
    let u1 = (u[1] >> 8) as f32 * (1.0 / 16_777_216.0);
    let su = u0.sqrt();
    let b1 = u1 * su;
    [1.0 - su, b1, su - b1]
}

/// BASELINE (not a port, not library code): the same traditional map from two `f32`
/// samples already in `[0, 1)`, with std's `f32::sqrt` and no clamping (what the
/// crate's own `square_root::sample_f32` computes, minus its clamps and with std's sqrt
/// instead of `libm::sqrtf`).
#[inline(always)]
pub fn plain_std_sqrt_f32(u: [f32; 2]) -> [f32; 3] {
    let su = u[0].sqrt();
    let b1 = u[1] * su;
    [1.0 - su, b1, su - b1]
}
