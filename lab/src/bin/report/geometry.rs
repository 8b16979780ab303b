//! 3-D vectors, polygon clipping and Lambert's closed form for the cosine-weighted
//! solid angle of a polygon: the exact references of the render and of the light-like
//! integrands.

use std::ops::{Add, Mul, Neg, Sub};

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct V3(pub f64, pub f64, pub f64);

impl V3 {
    pub fn dot(self, o: V3) -> f64 {
        self.0 * o.0 + self.1 * o.1 + self.2 * o.2
    }
    pub fn cross(self, o: V3) -> V3 {
        V3(
            self.1 * o.2 - self.2 * o.1,
            self.2 * o.0 - self.0 * o.2,
            self.0 * o.1 - self.1 * o.0,
        )
    }
    pub fn len(self) -> f64 {
        self.dot(self).sqrt()
    }
    pub fn normalized(self) -> V3 {
        self * (1.0 / self.len())
    }
    pub fn f32(self) -> [f32; 3] {
        [self.0 as f32, self.1 as f32, self.2 as f32]
    }
    pub fn from_f32(v: [f32; 3]) -> V3 {
        V3(f64::from(v[0]), f64::from(v[1]), f64::from(v[2]))
    }
}

impl Add for V3 {
    type Output = V3;
    fn add(self, o: V3) -> V3 {
        V3(self.0 + o.0, self.1 + o.1, self.2 + o.2)
    }
}
impl Sub for V3 {
    type Output = V3;
    fn sub(self, o: V3) -> V3 {
        V3(self.0 - o.0, self.1 - o.1, self.2 - o.2)
    }
}
impl Mul<f64> for V3 {
    type Output = V3;
    fn mul(self, s: f64) -> V3 {
        V3(self.0 * s, self.1 * s, self.2 * s)
    }
}
impl Neg for V3 {
    type Output = V3;
    fn neg(self) -> V3 {
        V3(-self.0, -self.1, -self.2)
    }
}

/// A triangle in space, with barycentric coordinates relative to `(a, b, c)` as in the
/// library: `p = b0·a + b1·b + b2·c`.
#[derive(Clone, Copy, Debug)]
pub struct Tri {
    pub a: V3,
    pub b: V3,
    pub c: V3,
}

impl Tri {
    pub fn at(&self, bary: [f64; 3]) -> V3 {
        self.a * bary[0] + self.b * bary[1] + self.c * bary[2]
    }
    pub fn area(&self) -> f64 {
        0.5 * (self.b - self.a).cross(self.c - self.a).len()
    }
    pub fn unit_normal(&self) -> V3 {
        (self.b - self.a).cross(self.c - self.a).normalized()
    }
    pub fn vertices(&self) -> Vec<V3> {
        vec![self.a, self.b, self.c]
    }
    /// The same triangle scaled by `s` about its centroid.
    pub fn scaled(&self, s: f64) -> Tri {
        let g = (self.a + self.b + self.c) * (1.0 / 3.0);
        Tri {
            a: g + (self.a - g) * s,
            b: g + (self.b - g) * s,
            c: g + (self.c - g) * s,
        }
    }
}

/// The part of a planar polygon on the side `normal · (p - origin) >= 0`
/// (Sutherland–Hodgman against one plane).
pub fn clip_by_plane(poly: &[V3], origin: V3, normal: V3) -> Vec<V3> {
    let mut out = Vec::with_capacity(poly.len() + 1);
    let n = poly.len();
    for i in 0..n {
        let p = poly[i];
        let q = poly[(i + 1) % n];
        let dp = normal.dot(p - origin);
        let dq = normal.dot(q - origin);
        if dp >= 0.0 {
            out.push(p);
        }
        if (dp >= 0.0) != (dq >= 0.0) {
            let t = dp / (dp - dq);
            out.push(p + (q - p) * t);
        }
    }
    out
}

/// `∫ max(0, n·ω) dω` over the directions from `x` through the polygon `poly`, which
/// must lie on the side `n · (p - x) >= 0` (clip it first with [`clip_by_plane`]).
///
/// Lambert's formula: the vector `Φ = ½ Σ θ_i u_i` (θ_i the angle subtended by edge i,
/// u_i the unit normal of the plane through x and that edge) satisfies
/// `∫_Ω ω dω = Φ`, so the integral is `|n · Φ|` for a polygon seen from one side.
pub fn cosine_integral(poly: &[V3], x: V3, n: V3) -> f64 {
    if poly.len() < 3 {
        return 0.0;
    }
    let dirs: Vec<V3> = poly.iter().map(|&p| (p - x).normalized()).collect();
    let mut sum = 0.0;
    for i in 0..dirs.len() {
        let a = dirs[i];
        let b = dirs[(i + 1) % dirs.len()];
        let c = a.cross(b);
        let s = c.len();
        if s == 0.0 {
            continue;
        }
        let theta = s.atan2(a.dot(b));
        sum += theta * n.dot(c) / s;
    }
    (0.5 * sum).abs()
}

/// The convex hull of 2-D points, counter-clockwise (Andrew's monotone chain).
pub fn convex_hull(mut pts: Vec<[f64; 2]>) -> Vec<[f64; 2]> {
    pts.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    pts.dedup();
    if pts.len() < 3 {
        return pts;
    }
    let cross = |o: [f64; 2], a: [f64; 2], b: [f64; 2]| {
        (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
    };
    let mut hull: Vec<[f64; 2]> = Vec::with_capacity(2 * pts.len());
    for pass in 0..2 {
        let start = hull.len();
        let iter: Box<dyn Iterator<Item = &[f64; 2]>> = if pass == 0 {
            Box::new(pts.iter())
        } else {
            Box::new(pts.iter().rev())
        };
        for &p in iter {
            while hull.len() >= start + 2
                && cross(hull[hull.len() - 2], hull[hull.len() - 1], p) <= 0.0
            {
                hull.pop();
            }
            hull.push(p);
        }
        hull.pop();
    }
    hull
}

/// An axis-aligned box.
#[derive(Clone, Copy, Debug)]
pub struct Aabb {
    pub lo: V3,
    pub hi: V3,
}

impl Aabb {
    /// The entry parameter of the ray `o + t·d` into the box if it is in `(t0, t1)`,
    /// with the outward normal of the face hit (slab method).
    pub fn hit(&self, o: V3, d: V3, t0: f64, t1: f64) -> Option<(f64, V3)> {
        let mut tmin = t0;
        let mut tmax = t1;
        let mut normal = V3(0.0, 0.0, 0.0);
        let axes = [
            (o.0, d.0, self.lo.0, self.hi.0),
            (o.1, d.1, self.lo.1, self.hi.1),
            (o.2, d.2, self.lo.2, self.hi.2),
        ];
        for (axis, &(oa, da, lo, hi)) in axes.iter().enumerate() {
            let inv = 1.0 / da;
            let (mut ta, mut tb) = ((lo - oa) * inv, (hi - oa) * inv);
            let mut sign = -1.0;
            if ta > tb {
                std::mem::swap(&mut ta, &mut tb);
                sign = 1.0;
            }
            if ta > tmin {
                tmin = ta;
                normal = match axis {
                    0 => V3(sign, 0.0, 0.0),
                    1 => V3(0.0, sign, 0.0),
                    _ => V3(0.0, 0.0, sign),
                };
            }
            tmax = tmax.min(tb);
            if tmin > tmax {
                return None;
            }
        }
        (tmin > t0).then_some((tmin, normal))
    }

    /// Whether the open segment from `o` to `o + d` (t in `(t0, t1)`) meets the box.
    pub fn blocks(&self, o: V3, d: V3, t0: f64, t1: f64) -> bool {
        let mut tmin = t0;
        let mut tmax = t1;
        for (oa, da, lo, hi) in [
            (o.0, d.0, self.lo.0, self.hi.0),
            (o.1, d.1, self.lo.1, self.hi.1),
            (o.2, d.2, self.lo.2, self.hi.2),
        ] {
            let inv = 1.0 / da;
            let (ta, tb) = ((lo - oa) * inv, (hi - oa) * inv);
            tmin = tmin.max(ta.min(tb));
            tmax = tmax.min(ta.max(tb));
            if tmin > tmax {
                return false;
            }
        }
        true
    }

    pub fn corners(&self) -> [V3; 8] {
        let (l, h) = (self.lo, self.hi);
        [
            V3(l.0, l.1, l.2),
            V3(h.0, l.1, l.2),
            V3(l.0, h.1, l.2),
            V3(h.0, h.1, l.2),
            V3(l.0, l.1, h.2),
            V3(h.0, l.1, h.2),
            V3(l.0, h.1, h.2),
            V3(h.0, h.1, h.2),
        ]
    }
}

/// Gauss–Legendre nodes and weights on `[0, 1]` (Newton iteration on `P_n`).
pub fn gauss_legendre(n: usize) -> Vec<(f64, f64)> {
    let mut out = Vec::with_capacity(n);
    for i in 0..n {
        let mut x = (std::f64::consts::PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
        let mut dp = 0.0;
        for _ in 0..100 {
            let (mut p0, mut p1) = (1.0, x);
            for k in 2..=n {
                let p2 = ((2 * k - 1) as f64 * x * p1 - (k - 1) as f64 * p0) / k as f64;
                p0 = p1;
                p1 = p2;
            }
            dp = n as f64 * (x * p1 - p0) / (x * x - 1.0);
            let dx = p1 / dp;
            x -= dx;
            if dx.abs() < 1e-16 {
                break;
            }
        }
        let w = 2.0 / ((1.0 - x * x) * dp * dp);
        out.push((0.5 * (1.0 - x), 0.5 * w));
    }
    out
}

/// The mean of `f(b0, b1, b2)` over the reference triangle by a collapsed (Duffy)
/// Gauss–Legendre product rule with `n × n` nodes: `b0 = s`, `b1 = (1 - s)·t`.
pub fn triangle_mean(n: usize, f: impl Fn([f64; 3]) -> f64) -> f64 {
    let gl = gauss_legendre(n);
    let mut sum = 0.0;
    for &(s, ws) in &gl {
        for &(t, wt) in &gl {
            let b0 = s;
            let b1 = (1.0 - s) * t;
            sum += ws * wt * (1.0 - s) * f([b0, b1, 1.0 - b0 - b1]);
        }
    }
    // The Jacobian (1 - s) integrates to 1/2 = the area: divide by it for the mean.
    2.0 * sum
}

/// The solid angle of the spherical triangle of unit vectors `a, b, c`
/// (Van Oosterom–Strackee: `2·atan2(|a·(b×c)|, 1 + a·b + a·c + b·c)`).
pub fn solid_angle(a: V3, b: V3, c: V3) -> f64 {
    2.0 * a
        .dot(b.cross(c))
        .abs()
        .atan2(1.0 + a.dot(b) + a.dot(c) + b.dot(c))
}
