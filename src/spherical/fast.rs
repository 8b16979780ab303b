//! The `f32` fast path of Arvo's map for well-conditioned triangles (the selection
//! rule and the derivation of its bounds are in the [module docs](super#the-f32-fast-path)).
//!
//! The construction is the `f64` one with every transcendental but one removed: the
//! arc `b' = 2·atan2(y, x)` is never formed, since `c'` needs only `cos b'` and
//! `sin b'`, which are `(x² - y²)/r²` and `2xy/r²`; the arc `b → w` needs only
//! `sin(θ/2) = √u1·|c' - b|/2`. What is left is one `sin`/`cos` pair (a polynomial),
//! two square roots and two divisions.
//!
//! Containment does not rest on an error analysis of that construction: every result
//! is checked against the three edge planes, whose unit normals are precomputed to
//! within `6.6·2^-24`, with a tolerance of `8·2^-24`. A result that fails the check
//! (or is not unit to `2^-20`, or is NaN) is recomputed by the `f64` path, so the
//! bound is that of the check, [`FAST_PATH_BOUND`](super::FAST_PATH_BOUND).

use crate::vector::single::{F3, add, cross, dot, scale, sub};

/// `x·y = p + e` exactly (Dekker's product with Veltkamp's split, no FMA), barring
/// underflow (then off by at most a few `2^-149`).
fn two_product(x: f32, y: f32) -> (f32, f32) {
    let split = |v: f32| {
        let t = 4097.0 * v; // 2^12 + 1
        let hi = t - (t - v);
        (hi, v - hi)
    };
    let p = x * y;
    let ((xh, xl), (yh, yl)) = (split(x), split(y));
    (p, ((xh * yh - p) + xh * yl + xl * yh) + xl * yl)
}

// Not `crate::vector::single::cross`: exact products, for the bound the fast path's
// derivation needs; nothing else uses it, so it stays here.
/// `a × b` of unit `f32` vectors, each component within `2.01·2^-24` of the exact
/// one (relative), plus a few `2^-149` where a product underflows: each
/// `a_j·b_k - a_k·b_j` is `(p1 - p2) + (e1 - e2)` from [`two_product`] (derivation in
/// the [module docs](super#the-f32-fast-path)).
fn cross_accurate(a: F3, b: F3) -> F3 {
    let component = |(x1, y1): (f32, f32), (x2, y2): (f32, f32)| {
        let ((p1, e1), (p2, e2)) = (two_product(x1, y1), two_product(x2, y2));
        (p1 - p2) + (e1 - e2)
    };
    [
        component((a[1], b[2]), (a[2], b[1])),
        component((a[2], b[0]), (a[0], b[2])),
        component((a[0], b[1]), (a[1], b[0])),
    ]
}

// `unit` and `unit_any` stay here, not in `crate::vector`: their preconditions and
// error bounds are part of the fast path's derivation.
/// `v / |v|` in `f32` (`v` non-zero, finite, not tiny: here `|v| ≥ 2^-10`), each
/// component divided (so that `±e_i` stays exact: `√fl(x²) = |x|`); within `3.5·2^-24`
/// of the exact unit vector.
fn unit(v: F3) -> F3 {
    let l = libm::sqrtf(dot(v, v));
    [v[0] / l, v[1] / l, v[2] / l]
}

/// `v / |v|` in `f32` for any finite non-zero `v`: first scaled by a power of two
/// (exact, apart from components that become subnormal, below `2^-126` of the
/// largest) so that the largest component is in `[1, 2)`; unit to about `3·2^-24`.
pub(super) fn unit_any(v: F3) -> F3 {
    let m = |v: F3| v[0].abs().max(v[1].abs()).max(v[2].abs());
    // A subnormal largest component: 2^64 times it is normal (exact).
    let v = if m(v) < f32::MIN_POSITIVE {
        scale(v, 18_446_744_073_709_551_616.0)
    } else {
        v
    };
    // 2^127 ≤ m: halve first, so that 2^(127 - e) is normal.
    let v = if m(v) >= 1.701_411_8e38 {
        scale(v, 0.5)
    } else {
        v
    };
    let e = (m(v).to_bits() >> 23) & 0xff; // in [1, 253]
    unit(scale(v, f32::from_bits((254 - e) << 23)))
}

/// Smallest chord `|v_i - v_j|`, squared, of a fast-path triangle: `2^-18`, chords of
/// at least `2^-9 ≈ 1.95·10^-3` (above [`PLANAR_FALLBACK_MAX_SIDE`](super::PLANAR_FALLBACK_MAX_SIDE),
/// so the two never overlap).
const MIN_CHORD_SQUARED: f32 = 1.0 / 262_144.0;

/// Smallest `|v_i + v_j|²` = `4·cos²(side/2)`: `1`, sides of at most 120°.
const MIN_SUM_SQUARED: f32 = 1.0;

/// `|a·(b×c)|` at least this times the longest chord squared: a fat triangle (its
/// height at least about `2^-4` of its longest side), a sign far above the rounding
/// error of its `f32` evaluation (at most `24·2^-24` times the same), and a solid angle
/// within [`FAST_PATH_SOLID_ANGLE_BOUND`](super::FAST_PATH_SOLID_ANGLE_BOUND) (the
/// cancellation in `a·((b - a)×(c - a))` grows as the inverse of this ratio).
const MIN_FATNESS: f32 = 1.0 / 8.0;

/// `|a·(b×c)| + 14.25·(1 + a·b + b·c + c·a)` at least this: `2π - Ω ≥ 3`
/// (`14.25 > tan(3/2)`), which keeps the arc `ac` away from `-b` (`|c' + b|² ≥ 0.55`
/// for every `c'` on it) as [`FAST_PATH_SAMPLE_BOUND`](super::FAST_PATH_SAMPLE_BOUND)
/// needs (derivation in the [module docs](super#the-f32-fast-path)).
const MIN_DEFICIT_MARGIN: f32 = 1.0 / 1024.0;

/// The check's tolerance on `m·w` for each inward unit edge normal `m`: `8·2^-24`.
const TOLERANCE: f32 = 1.0 / 2_097_152.0;

/// `|w|²` of an accepted result within this of 1 (`2^-20`).
const UNIT_TOLERANCE: f32 = 1.0 / 1_048_576.0;

/// What the fast path needs, in `f32`, from the unit `f32` vertices `a`, `b`, `c`.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub(super) struct Fast {
    a: F3,
    b: F3,
    c: F3,
    /// The unit tangent at `a` towards `c`.
    t_ac: F3,
    /// Ω, `sin α`, `cos α` (the angle at `a`), `1 + a·b`, `|a × b|`.
    area: f32,
    sin_alpha: f32,
    cos_alpha: f32,
    one_plus_ab: f32,
    sin_ab: f32,
    /// `cos²(|ac|/2)`, `sin²(|ac|/2)`: the end of the arc `a → c`.
    cos2_half_ac: f32,
    sin2_half_ac: f32,
    /// The inward unit normals of the edge planes `ab`, `bc`, `ca`.
    normals: [F3; 3],
    /// `2π - Ω` and the orientation (the sign of `a·(b×c)`, `±1`).
    deficit: f32,
    sign: f32,
}

impl Fast {
    /// The fast-path setup, or `None` when the triangle is not well conditioned (the
    /// selection rule of the module docs). Every test is on `f32` values computed here,
    /// with margins far above their rounding errors, so the rule is exact for what it
    /// guarantees (orientation, sides, deficit).
    pub(super) fn new([a, b, c]: [F3; 3]) -> Option<Self> {
        let (ab, ac, bc) = (sub(b, a), sub(c, a), sub(c, b));
        let chords = [dot(ab, ab), dot(bc, bc), dot(ac, ac)];
        let sums = [add(a, b), add(b, c), add(c, a)].map(|s| dot(s, s));
        let normal = cross(ab, ac);
        let det = dot(a, normal);
        let longest = chords[0].max(chords[1]).max(chords[2]);
        let denom = 1.0 + dot(a, b) + dot(b, c) + dot(c, a);
        let well = chords.iter().all(|&x| x >= MIN_CHORD_SQUARED)
            && sums.iter().all(|&x| x >= MIN_SUM_SQUARED)
            && det.abs() >= MIN_FATNESS * longest
            && det.abs() + 14.25 * denom >= MIN_DEFICIT_MARGIN;
        if !well {
            return None;
        }
        let sign = if det > 0.0 { 1.0 } else { -1.0 };
        let y = det.abs();
        let area = 2.0 * libm::atan2f(y, denom);
        // 2π - Ω ≥ 3 here: the difference loses nothing that matters.
        let deficit = core::f32::consts::TAU - area;
        let (n_ab, n_ac) = (cross(a, ab), cross(a, ac));
        let (l_ab, l_ac) = (libm::sqrtf(dot(n_ab, n_ab)), libm::sqrtf(dot(n_ac, n_ac)));
        let inv = 1.0 / (l_ab * l_ac);
        // (a×b)×(a×c) = a·det: |sin α| = |det|/(|a×b||a×c|).
        let (sin_alpha, cos_alpha) = (y * inv, dot(n_ab, n_ac) * inv);
        let s_ac = sums[2];
        let (cos2_half_ac, sin2_half_ac) = (0.25 * s_ac, 0.25 * chords[2]);
        // (a × (c - a)) × a = (c - a) - ((c - a)·a)·a.
        let t_ac = unit(cross(n_ac, a));
        let normals =
            [(a, b), (b, c), (c, a)].map(|(p, q)| scale(unit(cross_accurate(p, q)), sign));
        Some(Self {
            a,
            b,
            c,
            t_ac,
            area,
            sin_alpha,
            cos_alpha,
            one_plus_ab: 0.5 * sums[0],
            sin_ab: l_ab,
            cos2_half_ac,
            sin2_half_ac,
            normals,
            deficit,
            sign,
        })
    }

    /// Ω (below `2π`), `2π - Ω` and the orientation, for the triangle's accessors.
    pub(super) fn area_deficit_orientation(&self) -> (f64, f64, f64) {
        (
            f64::from(self.area),
            f64::from(self.deficit),
            f64::from(self.sign),
        )
    }

    /// Arvo's map in `f32` on `[u0, u1]` in `[0, 1)²`, or `None` when the result fails
    /// the containment check (the caller then runs the `f64` path).
    pub(super) fn sample(&self, [u0, u1]: [f32; 2]) -> Option<F3> {
        let (a, b) = (self.a, self.b);
        let half = 0.5 * u0 * self.area; // Ω'/2 in [0, π - 1/2]
        let (sh, ch) = sin_cos(half);
        let y = sh * self.one_plus_ab;
        let x = self.sin_ab * (self.sin_alpha * ch - self.cos_alpha * sh).max(0.0);
        // b' = 2·atan2(y, x), clamped to |ac|: b'/2 ≥ |ac|/2 iff y·cos ≥ x·sin, with
        // x, y, cos, sin ≥ 0: iff y²·cos² ≥ x²·sin².
        let (x2, y2) = (x * x, y * y);
        let cp = if y2 * self.cos2_half_ac >= x2 * self.sin2_half_ac {
            self.c
        } else {
            // cos b' - 1 = -2y²/r², sin b' = 2xy/r².
            let k = 2.0 / (x2 + y2);
            add(a, add(scale(a, -k * y * y), scale(self.t_ac, k * x * y)))
        };
        // q = sin²(φ/2), φ = |bc'|; sin²(θ/2) = u1·q; the tangent at b towards c' is
        // e/|e| with e = d - (d·b)·b, |e|² = 4q·(1 - q).
        let d = sub(cp, b);
        let q = 0.25 * dot(d, d);
        let e = sub(d, scale(b, dot(d, b)));
        let s2 = u1 * q;
        // sin θ/|e| = 2·sin(θ/2)·cos(θ/2)/|e| = √u1·√((1 - u1·q)/(1 - q)) / √q·… with
        // |e| = 2√q·√(1 - q): the √q cancel.
        let coef = libm::sqrtf(u1 * (1.0 - s2) / (1.0 - q));
        let w = add(scale(b, 1.0 - 2.0 * s2), scale(e, coef));
        // One Newton step towards unit length (|w| is 1 to a few 2^-24).
        let w = scale(w, 1.5 - 0.5 * dot(w, w));
        let n2 = dot(w, w);
        let inside = (n2 - 1.0).abs() <= UNIT_TOLERANCE
            && self.normals.iter().all(|&m| dot(m, w) >= -TOLERANCE);
        inside.then_some(w)
    }
}

/// `(sin h, cos h)` for `h` in `[0, π)`, each within about `2^-23` (absolute): Cephes'
/// `sinf`/`cosf` polynomials on `[-π/4, π/4]` after an exact reduction.
fn sin_cos(h: f32) -> (f32, f32) {
    const FRAC_PI_4: f32 = core::f32::consts::FRAC_PI_4;
    // π/2 and π as f32 plus the f32 nearest their remainders.
    const PIO2_HI: f32 = core::f32::consts::FRAC_PI_2;
    const PIO2_LO: f32 = -4.371_139e-8;
    const PI_HI: f32 = core::f32::consts::PI;
    const PI_LO: f32 = -8.742_278e-8;
    if h <= FRAC_PI_4 {
        (sin_poly(h), cos_poly(h))
    } else if h <= 3.0 * FRAC_PI_4 {
        // h - π/2, the first difference exact (Sterbenz).
        let x = (h - PIO2_HI) - PIO2_LO;
        (cos_poly(x), -sin_poly(x))
    } else {
        let x = (PI_HI - h) + PI_LO;
        (sin_poly(x), -cos_poly(x))
    }
}

fn sin_poly(x: f32) -> f32 {
    let z = x * x;
    x + x * z * ((-1.951_529_6e-4 * z + 8.332_161e-3) * z - 1.666_665_5e-1)
}

fn cos_poly(x: f32) -> f32 {
    let z = x * x;
    1.0 - 0.5 * z + z * z * ((2.443_315_7e-5 * z - 1.388_731_6e-3) * z + 4.166_664_6e-2)
}

#[cfg(test)]
mod tests {
    extern crate std;
    use super::super::SphericalTriangle;
    use crate::vector::{dot, narrow, normalize, sub, widen};

    /// Random triangles (xorshift directions, cube-uniform then normalized by `new`):
    /// how many take the fast path, how often its check rejects, and how far its
    /// accepted results are from the `f64` path's (radians).
    #[test]
    fn fast_path_agrees_with_f64_path() {
        let mut state = 0x2545_f491_4f6c_dd1du64;
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state
        };
        let mut unitf = |scale: f32| {
            let mut r = || ((next() >> 40) as f32 / 16_777_216.0 - 0.5) * scale;
            [r(), r(), r()]
        };
        let (mut fast, mut total, mut rejected, mut accepted) = (0, 0, 0u64, 0u64);
        let mut worst = 0.0f64;
        let mut by_spread = [0.0f64; 4];
        for n in 0..4000 {
            let base = unitf(2.0);
            let spread = [2.0f32, 0.5, 0.05, 0.01][n % 4];
            let v = [0, 1, 2].map(|_| {
                let o = unitf(spread);
                [base[0] + o[0], base[1] + o[1], base[2] + o[2]]
            });
            let Ok(t) = SphericalTriangle::new(v) else {
                continue;
            };
            total += 1;
            let Some(f) = t.fast else { continue };
            let precise = SphericalTriangle::precise(t.vertices);
            fast += 1;
            for i in 0..=16 {
                for j in 0..=16 {
                    let u = [i, j].map(|k| (k as f32 / 16.0).min(1.0f32.next_down()));
                    let want = precise.sample_f64(u.map(f64::from));
                    match f.sample(u) {
                        None => rejected += 1,
                        Some(w) => {
                            accepted += 1;
                            let d = sub(widen(w), want);
                            worst = worst.max(libm::sqrt(dot(d, d)));
                            by_spread[n % 4] = by_spread[n % 4].max(libm::sqrt(dot(d, d)));
                        }
                    }
                }
            }
        }
        std::println!(
            "{fast} of {total} triangles fast; {rejected} of {} results rejected; \
             worst distance from f64 {worst:e} rad (by spread 2, 0.5, 0.05, 0.01: {by_spread:?})",
            rejected + accepted
        );
        assert!(fast > total / 3, "{fast} of {total}");
        assert!(rejected * 1000 <= accepted, "{rejected} rejected");
        assert!(worst <= super::super::FAST_PATH_SAMPLE_BOUND, "{worst:e}");
    }

    /// `new_precise` never takes the fast path, keeps `new`'s errors, and is `new`
    /// wherever `new` does not take it; on a fast-path triangle its samples are the
    /// `f64` path's from `f64`-normalized vertices.
    #[test]
    fn new_precise_is_the_f64_path() {
        use super::super::SphericalTriangleError::{NonFinite, ZeroLength};
        let octant = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
        let generic = [[0.2, 0.3, 0.9], [0.8, -0.1, 0.4], [-0.3, 0.7, 0.5]];
        let tiny = [[1.0, 0.0, 0.0], [1.0, 1e-4, 0.0], [1.0, 0.0, 1e-4]];
        let uneven = [
            [0.038_243_234, 0.269_904_02, 0.326_055_65],
            [0.487_280_13, -0.291_413_66, 0.049_908_52],
            [0.3, 0.1, 0.9],
        ];
        for v in [octant, generic, tiny, uneven] {
            let t = SphericalTriangle::new(v).unwrap();
            let p = SphericalTriangle::new_precise(v).unwrap();
            assert!(!p.uses_f32_fast_path() && p.fast.is_none());
            if t.uses_f32_fast_path() {
                // The setup `new` built before the fast path: vertices normalized in
                // f64 (not the fast path's f32 normalization), then the f64 setup.
                let unit = v.map(|x| narrow(normalize(widen(x)).unwrap()));
                let reference = SphericalTriangle::precise(unit);
                assert_eq!(p, reference);
                for u in [[0.5, 0.5], [0.25, 0.75], [0.0, 0.0]] {
                    let want = reference.sample_f64(u.map(f64::from));
                    let got = p.sample_f32(u);
                    let d = sub(widen(got), want);
                    assert!(libm::sqrt(dot(d, d)) < 1e-7, "{v:?} {u:?}");
                }
            } else {
                assert_eq!(t, p);
            }
        }
        assert!(SphericalTriangle::new(octant).unwrap().uses_f32_fast_path());
        // On `uneven` the two normalizations differ (in the last bit of some
        // coordinates), so the comparison with `reference` above tells them apart.
        assert!(SphericalTriangle::new(uneven).unwrap().uses_f32_fast_path());
        let f64_unit = uneven.map(|x| narrow(normalize(widen(x)).unwrap()));
        assert_ne!(f64_unit, uneven.map(super::unit_any));
        let nan = [[f32::NAN, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
        let zero = [[0.0; 3], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
        assert_eq!(SphericalTriangle::new_precise(nan), Err(NonFinite));
        assert_eq!(SphericalTriangle::new_precise(zero), Err(ZeroLength));
        assert_eq!(SphericalTriangle::new(nan), Err(NonFinite));
        assert_eq!(SphericalTriangle::new(zero), Err(ZeroLength));
    }
}
