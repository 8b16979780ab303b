//! Generated spherical triangles around every threshold of the `f32` fast path's
//! selection rule, and the check of its two accuracy bounds against independent
//! references, shared by `tests/spherical_fast_path.rs` (fixed seeds) and by checks
//! kept outside the repository (fresh seeds).
//!
//! The references: the solid angle by Van Oosterom–Strackee in `f64` on the triangle's
//! own `f32` unit vertices (renormalized in `f64`, the determinant from differences of
//! vertices, so that thin and small triangles lose nothing); the sample by the `f64`
//! path (`SphericalTriangle::new_precise`) on those same vertices.
#![allow(dead_code)]

use rand::{Rng, RngCore};
use trisample::spherical::{
    FAST_PATH_SAMPLE_BOUND, FAST_PATH_SOLID_ANGLE_BOUND, SphericalTriangle,
};

pub type D3 = [f64; 3];

pub fn sub(a: D3, b: D3) -> D3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
pub fn dot(a: D3, b: D3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
pub fn cross(a: D3, b: D3) -> D3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
pub fn norm(a: D3) -> D3 {
    let l = dot(a, a).sqrt();
    a.map(|x| x / l)
}
fn lin(a: D3, s: f64, b: D3, t: f64) -> D3 {
    [0, 1, 2].map(|i| s * a[i] + t * b[i])
}

/// Van Oosterom–Strackee in `f64` on the directions of `v` (normalized in `f64`), the
/// determinant as `a·((b - a)×(c - a))`.
pub fn solid_angle_f64(v: [[f32; 3]; 3]) -> f64 {
    let [a, b, c] = v.map(|p| norm(p.map(f64::from)));
    let det = dot(a, cross(sub(b, a), sub(c, a)));
    2.0 * det.abs().atan2(1.0 + dot(a, b) + dot(b, c) + dot(c, a))
}

/// `p` rotated by `theta` along the unit tangent `t`, as a correction to `p`.
fn rotate(p: D3, t: D3, theta: f64) -> D3 {
    let h = (0.5 * theta).sin();
    lin(p, 1.0 - 2.0 * h * h, t, theta.sin())
}

/// The unit tangent at the unit `p` towards `q` (`q` not `±p`).
fn tangent_towards(p: D3, q: D3) -> D3 {
    let d = sub(q, p);
    norm(sub(d, lin(p, dot(d, p), p, 0.0)))
}

/// Arvo's map in `f64` on the directions of `v` (normalized in `f64`), in the vertex
/// order given (the fast path's triangles need no relabelling): the sub-triangle
/// `(a, b, c')` of solid angle `u0·Ω` with `c'` on the arc `a → c` at arc length
/// `b' = 2·atan2(sin(Ω'/2)·(1 + a·b), |a×b|·sin(α - Ω'/2))` (the sub-triangle's area
/// from two sides and their angle), then the point of the arc `b → c'` with
/// `1 - cos θ = u1·(1 - b·c')`. An independent restatement of the map the module docs
/// define, for the well-conditioned triangles of the fast path.
pub fn arvo_f64(v: [[f32; 3]; 3], [u0, u1]: [f32; 2]) -> D3 {
    let [a, b, c] = v.map(|p| norm(p.map(f64::from)));
    let (u0, u1) = (f64::from(u0), f64::from(u1));
    let omega = solid_angle_f64(v);
    let (n_ab, n_ac) = (cross(a, sub(b, a)), cross(a, sub(c, a)));
    let det = dot(a, cross(sub(b, a), sub(c, a))).abs();
    let alpha = det.atan2(dot(n_ab, n_ac));
    let half = 0.5 * u0 * omega;
    let ab = lin(a, 1.0, b, 1.0);
    let y = half.sin() * 0.5 * dot(ab, ab);
    let x = dot(n_ab, n_ab).sqrt() * (alpha - half).sin().max(0.0);
    let side_ac = dot(n_ac, n_ac).sqrt().atan2(dot(a, c));
    let arc = (2.0 * y.atan2(x)).min(side_ac);
    let cp = rotate(a, tangent_towards(a, c), arc);
    let d = sub(cp, b);
    let theta = 2.0 * (u1.sqrt() * 0.5 * dot(d, d).sqrt()).min(1.0).asin();
    norm(rotate(b, tangent_towards(b, cp), theta))
}

/// `2π - Ω` of unit `f64` vertices, without cancellation.
pub fn deficit_f64([a, b, c]: [D3; 3]) -> f64 {
    let det = dot(a, cross(sub(b, a), sub(c, a)));
    2.0 * det.abs().atan2(-(1.0 + dot(a, b) + dot(b, c) + dot(c, a)))
}

/// `|a·(b×c)|` over the longest chord squared: the fatness the selection rule tests.
pub fn fatness_f64([a, b, c]: [D3; 3]) -> f64 {
    let det = dot(a, cross(sub(b, a), sub(c, a))).abs();
    let l = [sub(b, a), sub(c, b), sub(a, c)].map(|d| dot(d, d));
    det / l[0].max(l[1]).max(l[2])
}

/// The point at arc length `s` from the unit `p` along the unit tangent `t`.
fn along(p: D3, t: D3, s: f64) -> D3 {
    lin(p, s.cos(), t, s.sin())
}

/// A unit vector orthogonal to the unit `p`, in a random direction.
fn tangent(rng: &mut impl RngCore, p: D3) -> D3 {
    loop {
        let r = random_unit(rng);
        let t = sub(r, lin(p, dot(r, p), p, 0.0));
        if dot(t, t) > 1e-4 {
            return norm(t);
        }
    }
}

pub fn random_unit(rng: &mut impl RngCore) -> D3 {
    loop {
        let v = [0, 1, 2].map(|_| rng.random_range(-1.0..1.0));
        let l = dot(v, v);
        if l > 1e-4 && l <= 1.0 {
            return norm(v);
        }
    }
}

/// A random rotation (a random unit quaternion) of the three vertices, in a random
/// order of the six (Arvo's construction singles out the second vertex).
fn place(rng: &mut impl RngCore, v: [D3; 3]) -> [D3; 3] {
    let q = loop {
        let q = [0; 4].map(|_| rng.random_range(-1.0f64..1.0));
        let l = q.iter().map(|x| x * x).sum::<f64>();
        if l > 1e-4 && l <= 1.0 {
            break q.map(|x| x / l.sqrt());
        }
    };
    let [w, x, y, z] = q;
    let m = [
        [
            1.0 - 2.0 * (y * y + z * z),
            2.0 * (x * y - w * z),
            2.0 * (x * z + w * y),
        ],
        [
            2.0 * (x * y + w * z),
            1.0 - 2.0 * (x * x + z * z),
            2.0 * (y * z - w * x),
        ],
        [
            2.0 * (x * z - w * y),
            2.0 * (y * z + w * x),
            1.0 - 2.0 * (x * x + y * y),
        ],
    ];
    let r = v.map(|p| m.map(|row| dot(row, p)));
    let order = [
        [0, 1, 2],
        [1, 2, 0],
        [2, 0, 1],
        [0, 2, 1],
        [2, 1, 0],
        [1, 0, 2],
    ];
    let o = order[rng.random_range(0..6)];
    [r[o[0]], r[o[1]], r[o[2]]]
}

fn round(v: [D3; 3]) -> [[f32; 3]; 3] {
    v.map(|p| p.map(|x| x as f32))
}

/// The families, each around a threshold of the selection rule (`docs/spherical-accuracy.md`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Family {
    /// Two or three sides near 120° (the longest side the rule accepts), any deficit.
    Sides120,
    /// `2π - Ω` near the rule's smallest deficit, with the two sides at the apex `b`
    /// near 120° (where the arc `ac` comes closest to `-b`) or anywhere up to it.
    DeficitLimit,
    /// Fatness `|a·(b×c)|`/(longest chord)² near the rule's limit, sides from `2^-8` to 2.
    ThinFatnessLimit,
    /// The shortest chord near `2^-9`, any shape the fatness test allows.
    Chord2pow9,
    /// Any of the above, each vertex scaled by its own power of two and factor (huge,
    /// tiny, subnormal components).
    MixedScale,
}

pub const FAMILIES: [Family; 5] = [
    Family::Sides120,
    Family::DeficitLimit,
    Family::ThinFatnessLimit,
    Family::Chord2pow9,
    Family::MixedScale,
];

/// The selection rule's thresholds that the families aim at.
#[derive(Clone, Copy, Debug)]
pub struct Limits {
    pub side: f64,
    pub deficit: f64,
    pub fatness: f64,
    pub chord: f64,
}

/// The thresholds of the module docs (restated, not read from the library): sides up to
/// 120°, `2π - Ω` from 3, fatness from `2^-3`, chords from `2^-9`.
pub const LIMITS: Limits = Limits {
    side: 2.0 * core::f64::consts::FRAC_PI_3,
    deficit: 3.0,
    fatness: 1.0 / 8.0,
    chord: 1.0 / 512.0,
};

/// `b` at the pole, `a` and `c` at these distances from it and this angle apart.
fn apex(pa: f64, pc: f64, lambda: f64) -> [D3; 3] {
    [
        [pa.sin(), 0.0, pa.cos()],
        [0.0, 0.0, 1.0],
        [pc.sin() * lambda.cos(), pc.sin() * lambda.sin(), pc.cos()],
    ]
}

/// The apex angle for which `apex(pa, pc, ·)` has deficit `d` (bisection; the deficit
/// decreases as the angle opens), or `None` when no angle in `(0, π)` reaches it.
fn apex_angle_for_deficit(pa: f64, pc: f64, d: f64) -> Option<f64> {
    let (mut lo, mut hi) = (1e-6, core::f64::consts::PI - 1e-9);
    let f = |l: f64| deficit_f64(apex(pa, pc, l)) - d;
    if f(lo) < 0.0 || f(hi) > 0.0 {
        return None;
    }
    for _ in 0..80 {
        let mid = 0.5 * (lo + hi);
        if f(mid) > 0.0 { lo = mid } else { hi = mid }
    }
    Some(0.5 * (lo + hi))
}

/// A triangle with base `p → q` of arc length `len` and its third vertex at fraction
/// `t` along the base's great circle, `h` rad off it.
fn based(p: D3, dir: D3, len: f64, t: f64, h: f64) -> [D3; 3] {
    let q = along(p, dir, len);
    let foot = along(p, dir, t * len);
    let up = norm(cross(p, dir));
    [p, q, lin(foot, h.cos(), up, h.sin())]
}

/// One triangle of the family, before rounding to `f32`.
fn shape(rng: &mut impl RngCore, family: Family, lim: &Limits) -> [D3; 3] {
    let r = |rng: &mut dyn RngCore, lo: f64, hi: f64| lo + (hi - lo) * rng.random::<f64>();
    match family {
        Family::Sides120 => {
            let s = lim.side;
            let pa = s * (1.0 + r(rng, -0.02, 0.004));
            let pc = if rng.random_bool(0.5) {
                pa
            } else {
                s * (1.0 + r(rng, -0.05, 0.004))
            };
            // Apex angle up to the one that makes |ac| about 120° too.
            apex(pa, pc, r(rng, 1.6, 2.2))
        }
        Family::DeficitLimit => {
            // Sides at the apex near 120° (60%) or anywhere up to it; drawn again
            // until some apex angle reaches the deficit.
            let s = lim.side;
            let near = rng.random_bool(0.6);
            loop {
                let (pa, pc) = if near {
                    (
                        s * (1.0 + r(rng, -0.01, 0.002)),
                        s * (1.0 + r(rng, -0.01, 0.002)),
                    )
                } else {
                    (r(rng, 0.3, s * 1.002), r(rng, 0.3, s * 1.002))
                };
                let d = lim.deficit * (1.0 + r(rng, -0.01, 0.01));
                if let Some(l) = apex_angle_for_deficit(pa, pc, d) {
                    break apex(pa, pc, l);
                }
            }
        }
        Family::ThinFatnessLimit => {
            let len = 2f64.powf(r(rng, -8.0, 1.0));
            let t = r(rng, -0.2, 1.2);
            let p = random_unit(rng);
            let dir = tangent(rng, p);
            // Fatness is about h/len for small triangles: aim at the limit, then correct
            // by the secant method on the f64 fatness.
            let target = lim.fatness * (1.0 + r(rng, -0.08, 0.08));
            let (mut h0, mut h1) = (target * len, 1.1 * target * len);
            let g = |h: f64| fatness_f64(based(p, dir, len, t, h)) - target;
            for _ in 0..8 {
                let (g0, g1) = (g(h0), g(h1));
                if g1 == g0 {
                    break;
                }
                let h2 = h1 - g1 * (h1 - h0) / (g1 - g0);
                (h0, h1) = (h1, h2.clamp(1e-9, 1.0));
            }
            based(p, dir, len, t, h1)
        }
        Family::Chord2pow9 => {
            // A shape from the fatness limit up, scaled so that its shortest chord is
            // near 2^-9.
            let t = r(rng, -0.3, 1.3);
            let aspect = 2f64.powf(r(rng, -4.2, 0.0));
            let p = random_unit(rng);
            let dir = tangent(rng, p);
            let unit_shape = |len: f64| based(p, dir, len, t, aspect * len);
            let v = unit_shape(1e-3);
            let c = [sub(v[1], v[0]), sub(v[2], v[1]), sub(v[0], v[2])].map(|d| dot(d, d).sqrt());
            let shortest = c[0].min(c[1]).min(c[2]);
            unit_shape(1e-3 * lim.chord * (1.0 + r(rng, -0.04, 0.04)) / shortest)
        }
        Family::MixedScale => {
            let inner = [
                Family::Sides120,
                Family::DeficitLimit,
                Family::ThinFatnessLimit,
                Family::Chord2pow9,
            ];
            let f = inner[rng.random_range(0..4)];
            shape(rng, f, lim)
        }
    }
}

/// One input triangle of the family (`f32` vertices, not necessarily unit).
pub fn triangle(rng: &mut impl RngCore, family: Family, lim: &Limits) -> [[f32; 3]; 3] {
    let s = shape(rng, family, lim);
    let v = place(rng, s);
    if family != Family::MixedScale {
        return round(v);
    }
    v.map(|p| {
        let k = rng.random_range(-140..=100);
        let s = 2f64.powi(k) * rng.random_range(1.0..2.0);
        p.map(|x| (x * s) as f32)
    })
}

/// What a family's check saw.
#[derive(Clone, Copy, Debug, Default)]
pub struct Stats {
    /// Triangles generated, taking the fast path, and of those whose vertices
    /// `new_precise` keeps (where the reference is checked against the `f64` path).
    pub generated: u64,
    pub fast: u64,
    pub checked: u64,
    pub samples: u64,
    /// The largest solid-angle relative error and sample distance, over their bounds.
    pub solid_angle_ratio: f64,
    pub sample_ratio: f64,
    pub worst_solid_angle: Option<[[f32; 3]; 3]>,
    pub worst_sample: Option<([[f32; 3]; 3], [f32; 2])>,
}

impl Stats {
    pub fn merge(&mut self, o: &Stats) {
        self.generated += o.generated;
        self.fast += o.fast;
        self.checked += o.checked;
        self.samples += o.samples;
        if o.solid_angle_ratio > self.solid_angle_ratio {
            self.solid_angle_ratio = o.solid_angle_ratio;
            self.worst_solid_angle = o.worst_solid_angle;
        }
        if o.sample_ratio > self.sample_ratio {
            self.sample_ratio = o.sample_ratio;
            self.worst_sample = o.worst_sample;
        }
    }
}

/// The `u` grid: `k × k` points from 0 to `1 - 2^-24` (both corners included).
pub fn grid(k: u32) -> Vec<[f32; 2]> {
    let top = 1.0f32.next_down();
    let at = |i: u32| {
        if i == k - 1 {
            top
        } else {
            i as f32 / (k - 1) as f32
        }
    };
    (0..k)
        .flat_map(|i| (0..k).map(move |j| [at(i), at(j)]))
        .collect()
}

/// How far [`arvo_f64`] can be from the exact map on a fast-path triangle: a few dozen
/// `f64` roundings, amplified by at most about 10 there (far below `2^-40`).
pub const F64_SAMPLE_ERROR: f64 = 1.0 / 1_099_511_627_776.0;

/// How far the `f64` path's samples (`new_precise`) can be from the exact map's on a
/// fast-path triangle: the rounding of the result to `f32` (`√3·2^-25`) and its `f64`
/// steps (below `2^-37` there). [`arvo_f64`] is checked against them.
pub const F64_PATH_SAMPLE_ERROR: f64 = 1.0 / 16_777_216.0 + 1.0 / 137_438_953_472.0;

/// The relative error of the `f64` reference solid angle: a few dozen `f64` roundings,
/// amplified by at most `16·√3` by a fast-path triangle's fatness (far below `2^-40`).
pub const F64_SOLID_ANGLE_ERROR: f64 = 1.0 / 1_099_511_627_776.0;

/// The solid angle of `t` (on the fast path, from the input `v`) against the `f64`
/// reference on its own vertices.
fn check_solid_angle(t: &SphericalTriangle, v: [[f32; 3]; 3], stats: &mut Stats) {
    let want = solid_angle_f64(t.vertices());
    let got = f64::from(t.solid_angle());
    let rel = (got - want).abs() / want;
    let ratio = rel / (FAST_PATH_SOLID_ANGLE_BOUND - F64_SOLID_ANGLE_ERROR);
    assert!(
        ratio <= 1.0,
        "{v:?}: solid angle {got} against {want}: {rel:e} relative, above FAST_PATH_SOLID_ANGLE_BOUND"
    );
    if ratio > stats.solid_angle_ratio {
        stats.solid_angle_ratio = ratio;
        stats.worst_solid_angle = Some(v);
    }
}

/// Checks both bounds on `v` (when `new` takes the fast path and `new_precise` keeps
/// its vertices), on the samples `us`, and records the worst ratios in `stats`.
/// Panics, naming the triangle, where a bound fails.
pub fn check(v: [[f32; 3]; 3], us: &[[f32; 2]], stats: &mut Stats) {
    stats.generated += 1;
    let Ok(t) = SphericalTriangle::new(v) else {
        return;
    };
    if !t.uses_f32_fast_path() {
        return;
    }
    stats.fast += 1;
    check_solid_angle(&t, v, stats);
    let vf = t.vertices();
    // The f64 path on the same vertices, where new_precise keeps them (it normalizes
    // them again in f64 and rounds, which can move a last bit): a check of the reference.
    let p = SphericalTriangle::new_precise(vf).expect("unit vertices");
    let same = p.vertices() == vf;
    stats.checked += u64::from(same);
    for &u in us {
        let want = arvo_f64(vf, u);
        if same {
            let d = sub(p.sample_f32(u).map(f64::from), want);
            let dist = dot(d, d).sqrt();
            assert!(
                dist <= F64_PATH_SAMPLE_ERROR + F64_SAMPLE_ERROR,
                "{v:?} at {u:?}: the reference is {dist:e} rad from the f64 path's sample"
            );
        }
        let d = sub(t.sample_f32(u).map(f64::from), want);
        let dist = dot(d, d).sqrt();
        let ratio = dist / (FAST_PATH_SAMPLE_BOUND - F64_SAMPLE_ERROR);
        assert!(
            ratio <= 1.0,
            "{v:?} at {u:?}: {dist:e} rad from the f64 path's sample, above FAST_PATH_SAMPLE_BOUND"
        );
        stats.samples += 1;
        if ratio > stats.sample_ratio {
            stats.sample_ratio = ratio;
            stats.worst_sample = Some((t.vertices(), u));
        }
    }
}
