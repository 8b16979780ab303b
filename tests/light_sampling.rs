//! `trisample::light_sampling` against independent references: the bilinear warp
//! against its density (numeric integration to 1, the marginal and conditional CDFs by
//! quadrature, a closed-form quadratic solve of pbrt-v4's linear CDF, the inverse round
//! trip), and the triangle-light sampler against Lambert's formula for the irradiance
//! from a polygon (the estimator's mean over many seeds, both forms, both gates).

mod common;

use rand::{Rng, RngCore};
use trisample::Triangle;
use trisample::light_sampling::{
    LightSample, MAX_SPHERICAL_SAMPLE_AREA, MIN_COSINE_WEIGHT, MIN_SPHERICAL_SAMPLE_AREA, Strategy,
    TriangleLightSampler, bilinear_pdf, invert_bilinear, sample_bilinear,
};
use trisample::spherical::SphericalTriangle;

/// The light with vertices `v` (finite in every test).
fn tri(v: [[f32; 3]; 3]) -> Triangle<3> {
    Triangle::new(v).expect("a finite light")
}

const WEIGHTS: [[f32; 4]; 7] = [
    [1.0, 1.0, 1.0, 1.0],
    [1.0, 1.0, 0.01, 3.0],
    [0.01, 0.01, 0.9, 0.2],
    [0.0, 2.0, 5.0, 0.0],
    [0.3, 0.7, 0.7, 0.3],
    [1e-3, 1e3, 1.0, 0.5],
    [0.5, 0.5, 0.5, 0.01],
];

/// The bilinear density in f64, from its definition (not the crate's code).
fn density(x: f64, y: f64, w: [f32; 4]) -> f64 {
    let w = w.map(f64::from);
    let f =
        (1.0 - x) * (1.0 - y) * w[0] + x * (1.0 - y) * w[1] + (1.0 - x) * y * w[2] + x * y * w[3];
    4.0 * f / (w[0] + w[1] + w[2] + w[3])
}

#[test]
fn bilinear_pdf_integrates_to_one_and_matches_its_definition() {
    let n = 400;
    for w in WEIGHTS {
        let mut sum = 0.0;
        for i in 0..n {
            for j in 0..n {
                let (x, y) = ((i as f64 + 0.5) / n as f64, (j as f64 + 0.5) / n as f64);
                let p = f64::from(bilinear_pdf([x as f32, y as f32], w));
                assert!((p - density(x, y, w)).abs() <= 1e-5 * density(x, y, w).max(1.0));
                sum += p;
            }
        }
        let integral = sum / (n * n) as f64;
        assert!((integral - 1.0).abs() < 1e-5, "{w:?}: {integral}");
    }
    // Outside the square, and NaN: 0. All weights zero: uniform.
    assert_eq!(bilinear_pdf([1.5, 0.5], WEIGHTS[1]), 0.0);
    assert_eq!(bilinear_pdf([f32::NAN, 0.5], WEIGHTS[1]), 0.0);
    assert_eq!(bilinear_pdf([0.3, 0.5], [0.0; 4]), 1.0);
}

/// pbrt-v4's linear CDF `x(a(2 - x) + bx)/(a + b) = u`, solved as a quadratic
/// `(b - a)x² + 2ax - u(a + b) = 0` (the textbook root, not the crate's stable form).
fn linear_quantile(u: f64, a: f64, b: f64) -> f64 {
    if (b - a).abs() < 1e-9 * (a + b) {
        return u;
    }
    (-a + (a * a + (b - a) * u * (a + b)).sqrt()) / (b - a)
}

#[test]
fn sample_bilinear_inverts_the_marginal_and_conditional_cdfs() {
    let mut r = common::rng(23);
    for w in WEIGHTS {
        let wd = w.map(f64::from);
        for _ in 0..2000 {
            let u = r.random::<[f32; 2]>();
            let [x, y] = sample_bilinear(u, w).map(f64::from);
            assert!((0.0..1.0).contains(&x) && (0.0..1.0).contains(&y));
            // Against the closed-form quantiles.
            let y_ref = linear_quantile(f64::from(u[1]), wd[0] + wd[1], wd[2] + wd[3]);
            let x_ref = linear_quantile(
                f64::from(u[0]),
                (1.0 - y) * wd[0] + y * wd[2],
                (1.0 - y) * wd[1] + y * wd[3],
            );
            assert!((y - y_ref).abs() < 2e-5, "{w:?} {u:?}: y {y} vs {y_ref}");
            assert!((x - x_ref).abs() < 2e-5, "{w:?} {u:?}: x {x} vs {x_ref}");
        }
        // The marginal CDF by quadrature of the density: P(Y < y) = u1.
        for &u1 in &[0.1f32, 0.37, 0.5, 0.81, 0.99] {
            let y = f64::from(sample_bilinear([0.5, u1], w)[1]);
            let n = 2000;
            let cdf: f64 = (0..n)
                .map(|j| {
                    let yy = (j as f64 + 0.5) / n as f64 * y;
                    (0..64)
                        .map(|i| density((i as f64 + 0.5) / 64.0, yy, w))
                        .sum::<f64>()
                        / 64.0
                })
                .sum::<f64>()
                * y
                / n as f64;
            assert!(
                (cdf - f64::from(u1)).abs() < 1e-4,
                "{w:?}: CDF {cdf} at u1 {u1}"
            );
        }
    }
}

#[test]
fn invert_bilinear_round_trips() {
    let mut r = common::rng(7);
    for w in WEIGHTS {
        for _ in 0..5000 {
            let u = r.random::<[f32; 2]>();
            let back = invert_bilinear(sample_bilinear(u, w), w);
            for k in 0..2 {
                assert!((back[k] - u[k]).abs() < 3e-5, "{w:?} {u:?} → {back:?}");
            }
        }
    }
    // Equal weights: the identity both ways; zero weights too; NaN to 0.
    assert_eq!(sample_bilinear([0.25, 0.75], [2.0; 4]), [0.25, 0.75]);
    assert_eq!(sample_bilinear([0.25, 0.75], [0.0; 4]), [0.25, 0.75]);
    assert_eq!(invert_bilinear([0.25, 0.75], [0.0; 4]), [0.25, 0.75]);
    assert_eq!(sample_bilinear([f32::NAN, 2.0], [1.0; 4])[0], 0.0);
    assert!(sample_bilinear([0.5, 2.0], [1.0; 4])[1] < 1.0);
    let p = sample_bilinear([0.9, 0.9], [f32::NAN, -1.0, f32::INFINITY, 1.0]);
    assert!(p.iter().all(|c| (0.0..1.0).contains(c)));
}

// ---- The triangle light ----

type V = [f64; 3];
fn sub(a: V, b: V) -> V {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn dot(a: V, b: V) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn cross(a: V, b: V) -> V {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
fn norm(a: V) -> f64 {
    dot(a, a).sqrt()
}
fn widen(v: [f32; 3]) -> V {
    v.map(f64::from)
}

/// `∫ max(0, n·ω) dω` over the directions from `x` to the polygon `poly`: the polygon
/// clipped by the receiver's tangent plane (Sutherland–Hodgman), then Lambert's formula
/// `½ |Σ Θᵢ n·ĝᵢ|` with `Θᵢ` the angle an edge subtends and `ĝᵢ` its plane's normal.
fn lambert(poly: &[V], x: V, n: V) -> f64 {
    let side = |p: V| dot(n, sub(p, x));
    let mut clipped = Vec::new();
    for i in 0..poly.len() {
        let (p, q) = (poly[i], poly[(i + 1) % poly.len()]);
        let (sp, sq) = (side(p), side(q));
        if sp >= 0.0 {
            clipped.push(p);
        }
        if (sp >= 0.0) != (sq >= 0.0) {
            let t = sp / (sp - sq);
            clipped.push([0, 1, 2].map(|k| p[k] + t * (q[k] - p[k])));
        }
    }
    let mut total = 0.0;
    for i in 0..clipped.len() {
        let (a, b) = (sub(clipped[i], x), sub(clipped[(i + 1) % clipped.len()], x));
        let g = cross(a, b);
        if norm(g) == 0.0 {
            continue;
        }
        let theta = norm(g).atan2(dot(a, b));
        total += theta * dot(n, g) / norm(g);
    }
    0.5 * total.abs()
}

struct Case {
    name: &'static str,
    light: [[f32; 3]; 3],
    receiver: [f32; 3],
    normal: [f32; 3],
    strategy: Strategy,
}

fn cases() -> Vec<Case> {
    let big = [[1.7, 2.2, -0.9], [-1.3, 2.2, -1.1], [-0.1, 2.2, 1.6]];
    let small = big.map(|v| v.map(|c| c * 0.25));
    vec![
        Case {
            name: "under the large light",
            light: big,
            receiver: [0.0, 0.0, 0.0],
            normal: [0.0, 1.0, 0.0],
            strategy: Strategy::Spherical,
        },
        Case {
            name: "beside it",
            light: big,
            receiver: [3.0, 0.0, 1.0],
            normal: [0.0, 1.0, 0.0],
            strategy: Strategy::Spherical,
        },
        Case {
            name: "box face, cut by the horizon",
            light: big,
            receiver: [0.4, 0.6, 0.0],
            normal: [1.0, 0.0, 0.0],
            strategy: Strategy::Spherical,
        },
        Case {
            name: "tilted normal, not unit",
            light: small,
            receiver: [0.2, 0.0, -0.3],
            normal: [0.5, 2.0, -0.7],
            strategy: Strategy::Spherical,
        },
        Case {
            name: "zero normal: no warp",
            light: big,
            receiver: [0.3, 0.5, 0.2],
            normal: [0.0, 0.0, 0.0],
            strategy: Strategy::Spherical,
        },
        Case {
            name: "far: below 3e-4 sr, by area",
            light: small,
            receiver: [0.0, -40.0, 3.0],
            normal: [0.0, 1.0, 0.0],
            strategy: Strategy::Area,
        },
        Case {
            name: "just below the light: above 6.22 sr, by area",
            light: big,
            receiver: [0.1, 2.199, 0.0],
            normal: [0.0, 1.0, 0.0],
            strategy: Strategy::Area,
        },
        Case {
            name: "light facing away, receiver above it",
            light: small,
            receiver: [0.1, 1.5, 0.0],
            normal: [0.3, -1.0, 0.2],
            strategy: Strategy::Spherical,
        },
    ]
}

fn integrand(n: V, s: &LightSample) -> f64 {
    let d = widen(s.direction);
    let n = if norm(n) > 0.0 {
        n.map(|c| c / norm(n))
    } else {
        n
    };
    if norm(n) == 0.0 {
        1.0
    } else {
        dot(n, d).max(0.0)
    }
}

/// Mean and standard error over `seeds` seeds of the `per_seed`-sample estimate of
/// `∫ f dω` (f the clamped cosine, or 1 for a zero normal).
fn estimate(c: &Case, basu_owen: bool, seeds: u32, per_seed: u32) -> (f64, f64) {
    let sampler = TriangleLightSampler::new(&tri(c.light), c.receiver, c.normal);
    let n = widen(c.normal);
    let mut means = Vec::new();
    for seed in 0..seeds {
        let mut r = common::rng(u64::from(1000 + seed));
        let shift = r.next_u32();
        let mut sum = 0.0;
        for k in 0..per_seed {
            let s = if basu_owen {
                // Base-4 van der Corput (bit-reversed index, in base 4) with a random
                // Cranley–Patterson shift: uniform for every sample, stratified per seed.
                let vdc = (k.reverse_bits() >> 1 & 0x5555_5555) << 1
                    | (k.reverse_bits() << 1 & 0xaaaa_aaaa) >> 1;
                sampler.sample_basu_owen(vdc.wrapping_add(shift))
            } else {
                sampler.sample(r.random::<[f32; 2]>())
            };
            if let Some(s) = s {
                sum += integrand(n, &s) / f64::from(s.pdf);
            }
        }
        means.push(sum / f64::from(per_seed));
    }
    let m = means.iter().sum::<f64>() / means.len() as f64;
    let var = means.iter().map(|v| (v - m) * (v - m)).sum::<f64>() / (means.len() as f64 - 1.0);
    (m, (var / means.len() as f64).sqrt())
}

#[test]
fn both_estimators_are_unbiased_against_lamberts_formula() {
    for c in cases() {
        let sampler = TriangleLightSampler::new(&tri(c.light), c.receiver, c.normal);
        assert_eq!(sampler.strategy(), c.strategy, "{}", c.name);
        if c.name.starts_with("just below") {
            // Area sampling 1e-3 below the light: the estimator's variance grows as
            // 1/h² (pbrt-v4's own behaviour there); the far case checks the same branch
            // against Lambert, and `near_the_plane_area_samples_are_uniform` this one.
            continue;
        }
        let poly = c.light.map(widen);
        let (x, n) = (widen(c.receiver), widen(c.normal));
        let exact = if norm(n) == 0.0 {
            f64::from(
                SphericalTriangle::new(c.light.map(|v| {
                    [
                        v[0] - c.receiver[0],
                        v[1] - c.receiver[1],
                        v[2] - c.receiver[2],
                    ]
                }))
                .unwrap()
                .solid_angle(),
            )
        } else {
            lambert(&poly, x, n.map(|v| v / norm(n)))
        };
        for bo in [false, true] {
            let (m, se) = estimate(&c, bo, 64, 1024);
            let tol = 4.0 * se + 2e-5 * exact;
            eprintln!(
                "{} (basu-owen {bo}): {m:.6} ± {se:.1e} vs exact {exact:.6}",
                c.name
            );
            assert!(
                (m - exact).abs() <= tol,
                "{} (basu-owen {bo}): {m} ± {se}, exact {exact}",
                c.name
            );
        }
    }
}

#[test]
fn samples_lie_on_the_light_and_their_density_is_pdf() {
    let mut r = common::rng(99);
    for c in cases() {
        let sampler = TriangleLightSampler::new(&tri(c.light), c.receiver, c.normal);
        let v = c.light.map(widen);
        let plane = cross(sub(v[1], v[0]), sub(v[2], v[0]));
        let x = widen(c.receiver);
        for k in 0..3000u32 {
            let s = if k % 2 == 0 {
                sampler.sample(r.random::<[f32; 2]>())
            } else {
                sampler.sample_basu_owen(r.next_u32())
            };
            let Some(s) = s else { continue };
            let p = widen(s.point);
            // On the plane, inside the triangle (to f32 rounding), at the distance given.
            let scale = norm(sub(v[1], v[0])).max(norm(sub(v[2], v[0])));
            assert!(
                dot(plane, sub(p, v[0])).abs() / norm(plane) < 1e-5 * scale.max(norm(sub(p, x))),
                "{}",
                c.name
            );
            let bary: Vec<f64> = (0..3)
                .map(|i| {
                    dot(cross(sub(v[(i + 1) % 3], p), sub(v[(i + 2) % 3], p)), plane)
                        / dot(plane, plane)
                })
                .collect();
            assert!(bary.iter().all(|&b| b > -1e-4), "{}: {bary:?}", c.name);
            let to = sub(p, x);
            assert!(
                (norm(to) - f64::from(s.distance)).abs() < 1e-4 * norm(to),
                "{}",
                c.name
            );
            let d = widen(s.direction);
            assert!(
                (norm(d) - 1.0).abs() < 1e-6 && dot(d, to) / norm(to) > 1.0 - 1e-6,
                "{}",
                c.name
            );
            // The density of the direction, evaluated independently of the sample.
            let pdf = sampler.pdf(s.direction);
            let rel = (f64::from(pdf) - f64::from(s.pdf)).abs() / f64::from(s.pdf);
            assert!(rel < 2e-3, "{}: pdf {pdf} vs sample's {}", c.name, s.pdf);
        }
    }
}

#[test]
fn pdf_integrates_to_one_over_the_light() {
    // ∫ pdf dω = E[pdf / (1/Ω)] under uniform directions in the spherical triangle (not
    // just below the light: its density peaks at the grazing rim, beyond this grid).
    for c in cases()
        .into_iter()
        .filter(|c| !c.name.starts_with("just below"))
    {
        let sampler = TriangleLightSampler::new(&tri(c.light), c.receiver, c.normal);
        let t = SphericalTriangle::new(c.light.map(|v| {
            [
                v[0] - c.receiver[0],
                v[1] - c.receiver[1],
                v[2] - c.receiver[2],
            ]
        }))
        .unwrap();
        let omega = f64::from(t.solid_angle());
        let n = 256;
        let mut sum = 0.0;
        for i in 0..n {
            for j in 0..n {
                let d = t.sample_f32([(i as f32 + 0.5) / n as f32, (j as f32 + 0.5) / n as f32]);
                sum += f64::from(sampler.pdf(d));
            }
        }
        let integral = sum / (n * n) as f64 * omega;
        assert!(
            (integral - 1.0).abs() < 2e-3,
            "{}: ∫ pdf = {integral}",
            c.name
        );
    }
}

#[test]
fn near_the_plane_area_samples_are_uniform() {
    // Above 6.22 sr pbrt-v4 samples by area: the points' mean is the centroid and their
    // second moments those of the triangle; with `pdf` checked against r²/(A·cos θ_l)
    // below, the estimator is unbiased for every integrand.
    let c = cases()
        .into_iter()
        .find(|c| c.name.starts_with("just below"))
        .unwrap();
    let sampler = TriangleLightSampler::new(&tri(c.light), c.receiver, c.normal);
    assert_eq!(sampler.strategy(), Strategy::Area);
    let v = c.light.map(widen);
    let area = 0.5 * norm(cross(sub(v[1], v[0]), sub(v[2], v[0])));
    let mut r = common::rng(3);
    let n = 200_000;
    let (mut m, mut m2) = ([0.0; 3], 0.0);
    for k in 0..n {
        let s = if k % 2 == 0 {
            sampler.sample(r.random::<[f32; 2]>())
        } else {
            sampler.sample_basu_owen(r.next_u32())
        }
        .unwrap();
        let p = widen(s.point);
        let to = sub(p, widen(c.receiver));
        let cos_l = dot(to, [0.0, 1.0, 0.0]).abs() / norm(to);
        let want = dot(to, to) / (area * cos_l);
        assert!((f64::from(s.pdf) - want).abs() < 1e-4 * want);
        for k in 0..3 {
            m[k] += p[k] / n as f64;
        }
        m2 += (p[0] * p[0] + p[2] * p[2]) / n as f64;
    }
    let centroid = [0, 1, 2].map(|k| (v[0][k] + v[1][k] + v[2][k]) / 3.0);
    // E|p|² over a triangle: (|a|² + |b|² + |c|² + a·b + b·c + c·a)/6 (in x, z).
    let flat = v.map(|p| [p[0], 0.0, p[2]]);
    let e2 = (0..3)
        .map(|i| dot(flat[i], flat[i]) + dot(flat[i], flat[(i + 1) % 3]))
        .sum::<f64>()
        / 6.0;
    for k in 0..3 {
        assert!(
            (m[k] - centroid[k]).abs() < 5e-3,
            "mean {m:?} vs centroid {centroid:?}"
        );
    }
    assert!((m2 - e2).abs() < 5e-3 * e2, "E|p|² {m2} vs {e2}");
}

#[test]
fn the_warp_corners_are_the_vertices_arvos_map_puts_there() {
    // Corner (0,0) → b, (0,1) → a, (1,1) → c of SphericalTriangle::sample, including
    // triangles with a side longer than 165.6° (relabelled by SphericalTriangle::new).
    let mut r = common::rng(5);
    let mut relabelled = 0;
    for k in 0..4000 {
        let mut v = [[0.0f32; 3]; 3];
        for p in &mut v {
            *p = [
                r.random::<f32>() * 4.0 - 2.0,
                r.random::<f32>() * 0.2 + 0.01,
                r.random::<f32>() * 4.0 - 2.0,
            ];
        }
        if k % 2 == 0 {
            // A receiver just below a wide light: long sides.
            v = [
                [-3.0, 0.02, -0.1],
                [3.0, 0.02 + r.random::<f32>() * 0.01, 0.2],
                [r.random::<f32>(), 0.03, 2.0],
            ];
        }
        let normal = [r.random::<f32>() - 0.5, 1.0, r.random::<f32>() - 0.5];
        let s = TriangleLightSampler::new(&tri(v), [0.0; 3], normal);
        let Some(w) = s.weights() else { continue };
        let t = SphericalTriangle::new(v).unwrap();
        let nn = widen(normal).map(|c| c / norm(widen(normal)));
        let cos = |d: [f32; 3]| (dot(nn, widen(d)).abs() as f32).max(MIN_COSINE_WEIGHT);
        let below = 1.0 - f32::EPSILON;
        let corners = [
            t.sample_f32([0.0, 0.0]),
            t.sample_f32([0.0, below]),
            t.sample_f32([below, below]),
        ];
        let expect = [w[0], w[2], w[3]];
        for (d, e) in corners.iter().zip(expect) {
            assert!(
                (cos(*d) - e).abs() < 2e-3,
                "triangle {v:?}: corner cos {} vs weight {e}",
                cos(*d)
            );
        }
        assert_eq!(w[0], w[1]);
        let u = t.vertices().map(widen);
        if (0..3).any(|i| norm([0, 1, 2].map(|k| u[i][k] + u[(i + 1) % 3][k])) < 0.25) {
            relabelled += 1;
        }
    }
    assert!(relabelled > 100, "only {relabelled} relabelled triangles");
}

#[test]
fn every_input_has_its_documented_result() {
    let light = [[-1.0, 1.0, -1.0], [1.0, 1.0, -1.0], [0.0, 1.0, 1.0]];
    let up = [0.0, 1.0, 0.0];
    let none = |s: &TriangleLightSampler| {
        s.strategy() == Strategy::None
            && s.sample([0.5, 0.5]).is_none()
            && s.sample_basu_owen(123).is_none()
            && s.pdf([0.0, 1.0, 0.0]) == 0.0
            && s.solid_angle() == 0.0
            && s.weights().is_none()
    };
    // NaN and infinite inputs.
    for bad in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY] {
        // A non-finite light is refused once, by `Triangle::new`.
        assert!(Triangle::new([[bad, 1.0, 0.0], light[1], light[2]]).is_err());
        assert!(none(&TriangleLightSampler::new(
            &tri(light),
            [0.0, bad, 0.0],
            up
        )));
        assert!(none(&TriangleLightSampler::new(
            &tri(light),
            [0.0; 3],
            [bad, 1.0, 0.0]
        )));
    }
    // Degenerate lights: coincident, collinear.
    assert!(none(&TriangleLightSampler::new(
        &tri([light[0], light[0], light[2]]),
        [0.0; 3],
        up
    )));
    assert!(none(&TriangleLightSampler::new(
        &tri([[0.0, 1.0, 0.0], [1.0, 1.0, 0.0], [2.0, 1.0, 0.0]]),
        [0.0; 3],
        up
    )));
    // On the light's plane: outside, inside, at a vertex.
    for x in [[5.0, 1.0, 0.0], [0.0, 1.0, 0.0], [1.0, 1.0, -1.0]] {
        let s = TriangleLightSampler::new(&tri(light), x, up);
        assert!(none(&s), "{x:?}");
        assert!(s.sample([0.3, 0.3]).is_none() && s.sample_basu_owen(7).is_none());
    }
    // Zero normal: no warp, density 1/Ω (the spherical branch).
    let s = TriangleLightSampler::new(&tri(light), [0.0; 3], [0.0; 3]);
    assert_eq!(s.strategy(), Strategy::Spherical);
    assert!(s.weights().is_none());
    let x = s.sample([0.2, 0.9]).unwrap();
    assert!((x.pdf - 1.0 / s.solid_angle()).abs() < 1e-6 * x.pdf);
    // Gates at the documented solid angles.
    let g = TriangleLightSampler::new(&tri(light), [0.0, -0.2, 0.0], up);
    assert!((MIN_SPHERICAL_SAMPLE_AREA..=MAX_SPHERICAL_SAMPLE_AREA).contains(&g.solid_angle()));
    // Samples: NaN as 0, out of range clamped.
    assert_eq!(g.sample([f32::NAN, f32::NAN]), g.sample([0.0, 0.0]));
    assert_eq!(g.sample([-3.0, 7.0]), g.sample([0.0, 1.0]));
    // Directions that miss the light, zero and non-finite directions: density 0.
    for d in [
        [0.0, -1.0, 0.0],
        [1.0, 0.0, 0.0],
        [0.0; 3],
        [f32::NAN, 1.0, 0.0],
        [0.0, f32::INFINITY, 0.0],
    ] {
        assert_eq!(g.pdf(d), 0.0, "{d:?}");
    }
    // A light facing away from the receiver's normal is still sampled (two-sided cosines).
    assert!(
        TriangleLightSampler::new(&tri(light), [0.0; 3], [0.0, -1.0, 0.0])
            .sample([0.5, 0.5])
            .is_some()
    );
    // Huge coordinates: differences overflow f32, handled in f64.
    let far = [[-3e38, 1e38, -3e38], [3e38, 1e38, -3e38], [0.0, 1e38, 3e38]];
    let h = TriangleLightSampler::new(&tri(far), [0.0, -3e38, 0.0], up);
    assert_ne!(h.strategy(), Strategy::None);
    if let Some(s) = h.sample([0.5, 0.5]) {
        assert!(s.pdf.is_finite() && s.distance.is_finite());
    }
}
