//! The exact sign of `a·(b×c)` for `f32` vertices.
//!
//! Near a hemisphere (and for slivers) the determinant is far below the rounding error
//! of any fixed-precision evaluation: the near-hemisphere fuzz finding's triangle has
//! `a·(b×c) = -1.48·10^-8` exactly but `+6.3·10^-8` in `f32`, and a wrong sign picks
//! the *other* hemisphere. `f64` fails the same way once `|a·(b×c)|` is below about
//! `10^-16`, so the sign is computed exactly.
//!
//! How: `a·(b×c)` is a sum of six products `±x·y·z` of `f32` values. `y·z` is exact in
//! `f64` (48 significant bits, and no underflow: `f32`'s smallest magnitude is
//! `2^-149`, so `|y·z| ≥ 2^-298`). Veltkamp's split writes it as `hi + lo` with at most
//! 26 significant bits each, so `x·hi` and `x·lo` (at most 50 bits, `≥ 2^-447`) are
//! exact too. The twelve exact terms are summed with Shewchuk's grow-expansion, which
//! keeps the sum exactly as a non-overlapping expansion ordered by magnitude; its sign
//! is that of its largest non-zero component. A fixed number of operations, no
//! branch on data apart from the final scan.

/// `x = hi + lo` exactly, each with at most 26 significant bits (Veltkamp, for
/// `|x| < 2^996`; here `|x| ≤ 1`).
#[inline]
fn split(x: f64) -> (f64, f64) {
    const SPLITTER: f64 = 134_217_729.0; // 2^27 + 1
    let t = SPLITTER * x;
    let hi = t - (t - x);
    (hi, x - hi)
}

/// `a + b = s + e` exactly, with `s = fl(a + b)` (Knuth's two-sum, any order).
#[inline]
fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}

/// The sign of `a·(b×c)`, computed exactly: `1.0`, `-1.0` or `0.0`. Inputs must be
/// finite (every caller has checked).
///
/// First the plain `f64` evaluation with Shewchuk's static error bound for it
/// (`orient3d`'s `(7ε + 56ε²)·permanent`, `ε = 2^-53`): when the value exceeds the bound
/// its sign is the exact sign, and the expansion is skipped (almost every triangle;
/// on a soft-float Cortex-M the exact path costs about 30 times the filter).
pub(crate) fn orientation(a: [f32; 3], b: [f32; 3], c: [f32; 3]) -> f64 {
    let [a, b, c] = [a, b, c].map(|v| v.map(f64::from));
    let mut det = 0.0;
    let mut permanent = 0.0;
    #[allow(clippy::needless_range_loop)] // i, j, k index three arrays cyclically
    for i in 0..3 {
        let (j, k) = ((i + 1) % 3, (i + 2) % 3);
        let (p, q) = (b[j] * c[k], b[k] * c[j]);
        det += a[i] * (p - q);
        permanent += a[i].abs() * (p.abs() + q.abs());
    }
    const EPS: f64 = f64::EPSILON / 2.0;
    if det.abs() > (7.0 * EPS + 56.0 * EPS * EPS) * permanent {
        return det.signum();
    }
    exact_sign(a, b, c)
}

/// The exact sign by expansion arithmetic (module docs).
fn exact_sign(a: [f64; 3], b: [f64; 3], c: [f64; 3]) -> f64 {
    // a·(b×c) = Σ_i a_i·(b_j·c_k - b_k·c_j) over the cyclic (i, j, k).
    let mut terms = [0.0f64; 12];
    for i in 0..3 {
        let (j, k) = ((i + 1) % 3, (i + 2) % 3);
        for (n, p) in [b[j] * c[k], -(b[k] * c[j])].into_iter().enumerate() {
            let (hi, lo) = split(p);
            terms[4 * i + 2 * n] = a[i] * hi;
            terms[4 * i + 2 * n + 1] = a[i] * lo;
        }
    }
    // Grow-expansion: after adding term m, expansion[..=m] is a non-overlapping
    // expansion of the exact partial sum, smallest component first.
    let mut expansion = [0.0f64; 12];
    for (m, &t) in terms.iter().enumerate() {
        let mut q = t;
        for e in expansion.iter_mut().take(m) {
            let (s, err) = two_sum(q, *e);
            *e = err;
            q = s;
        }
        expansion[m] = q;
    }
    expansion
        .iter()
        .rev()
        .find(|&&x| x != 0.0)
        .map_or(0.0, |x| x.signum())
}

#[cfg(test)]
mod tests {
    use super::{exact_sign, orientation};

    /// The plain version: the determinant in `i128` after scaling every coordinate to
    /// an integer, for vertices whose coordinates are multiples of `2^-40` below 1.
    fn exact(a: [f32; 3], b: [f32; 3], c: [f32; 3]) -> f64 {
        let int = |v: [f32; 3]| v.map(|x| (f64::from(x) * 2f64.powi(40)) as i128);
        let (a, b, c) = (int(a), int(b), int(c));
        let det = a[0] * (b[1] * c[2] - b[2] * c[1])
            + a[1] * (b[2] * c[0] - b[0] * c[2])
            + a[2] * (b[0] * c[1] - b[1] * c[0]);
        (det.signum()) as f64
    }

    #[test]
    fn matches_integer_determinant_on_near_coplanar_vertices() {
        // Vertices near one great circle (the plane z = 0.3·x), rounded to multiples
        // of 2^-24 and nudged by up to 3 units: exact determinants from 0 to ~10^-7.
        let mut state = 0x9e37_79b9_7f4a_7c15u64;
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state
        };
        let mut signs = [0usize; 3];
        for _ in 0..20_000 {
            let mut vertex = || {
                let r = next();
                let t = (r % 6283) as f64 / 1000.0;
                let nudge = ((r >> 20) % 7) as i64 - 3;
                let q = |x: f64| ((x * 16_777_216.0).round() as i64 + nudge) as f32 / 16_777_216.0;
                [q(libm::cos(t)), q(libm::sin(t)), q(0.3 * libm::cos(t))]
            };
            let (a, b, c) = (vertex(), vertex(), vertex());
            let want = exact(a, b, c);
            assert_eq!(orientation(a, b, c), want, "{a:?} {b:?} {c:?}");
            let wide = |v: [f32; 3]| v.map(f64::from);
            assert_eq!(
                exact_sign(wide(a), wide(b), wide(c)),
                want,
                "{a:?} {b:?} {c:?}"
            );
            signs[(want + 1.0) as usize] += 1;
        }
        // Both orientations occur often, so the comparison is not vacuous.
        assert!(signs[0] > 100 && signs[2] > 100, "{signs:?}");
    }

    #[test]
    fn exact_zero_and_tiny_determinants() {
        assert_eq!(
            orientation([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [-0.6, -0.8, 0.0]),
            0.0
        );
        let tiny = f32::from_bits(1); // 2^-149
        assert_eq!(
            orientation([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [-0.6, -0.8, tiny]),
            1.0
        );
        assert_eq!(
            orientation([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [-0.6, -0.8, -tiny]),
            -1.0
        );
        // A large cancellation next to a tiny term: 1·1·1 - 1·1·1 + 2^-149·(...).
        // 1·(1·1 - 0·1) + 1·(0·0 - 1·1) + 2^-149·(1·1 - 1·0): two unit terms cancel
        // exactly and leave the subnormal one.
        assert_eq!(
            orientation([1.0, 1.0, tiny], [1.0, 1.0, 0.0], [0.0, 1.0, 1.0]),
            1.0
        );
        assert_eq!(
            orientation([1.0, 1.0, -tiny], [1.0, 1.0, 0.0], [0.0, 1.0, 1.0]),
            -1.0
        );
    }
}
