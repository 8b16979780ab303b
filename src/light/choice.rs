//! Which mapping to draw a triangle light's samples with at one shading point: the
//! rule of the report's geometry map, as code a renderer calls per shading point.
//!
//! Basu–Owen's points (base-4 van der Corput with a Cranley–Patterson rotation) leave
//! the error `∇L·(q − c)/N` of the integrand's linear part `L` uncancelled, so their
//! variance is about `Var(L)/N²`; they lose where the integrand is close to linear over
//! the light and win where its curvature dominates.
//!
//! The rule, for a receiver at distance `h` from the light's plane and offset `d`
//! along it from the light's centroid (`R` the light's circumradius):
//!
//! - against a **fresh randomized 2-D net per pixel**
//!   ([`TwoDimensionalSamples::FreshNets`]): [`Choice::BasuOwen`] when the light is wide
//!   and close, `R/h ≥ 1` and `d/R ≤ 0.5`, or when the receiver's tangent plane cuts the
//!   light (a kinked integrand); [`Choice::SquareRoot`] otherwise;
//! - against **pbrt-v4's shared, per-pixel shifted pmj02bn sequences**
//!   ([`TwoDimensionalSamples::PbrtStyle`], as
//!   [`Pmj02BnSampler`](crate::generators::pmj02bn_sampler::Pmj02BnSampler) draws them):
//!   always [`Choice::BasuOwen`].
//!
//! The thresholds come from a measured map of one scene (an unoccluded receiver under an
//! equilateral light), not from a law; the rule sees only the unoccluded geometry, not
//! penumbrae. The map, the scene and the ratios are in `docs/report.md`.
//!
//! **Keep one choice per pixel and light** (e.g. from the first camera sample's shading
//! point): switching inside a pixel splits both stratified sets.
//!
//! The rule costs two square roots and a few dozen `f64` operations.
//!
//! **Inputs:** a non-finite point or normal, or a degenerate light, gives
//! [`Choice::SquareRoot`] for fresh nets (the traditional map, which a NaN cannot
//! mislead), and [`Choice::BasuOwen`] for the pbrt-style source as always. The normal
//! need not be unit length; a zero normal sees no horizon cut.
//!
//! ```
//! use trisample::Triangle;
//! use trisample::light_choice::{Choice, LightGeometry, TwoDimensionalSamples};
//!
//! let light = Triangle::new([[1.0, 2.0, 0.0], [-0.5, 2.0, 0.9], [-0.5, 2.0, -0.9]])?;
//! let up = [0.0, 1.0, 0.0];
//! // Right under a light wider than its height: Basu–Owen.
//! let under = LightGeometry::new(&light, [0.0, 1.5, 0.0], up);
//! assert_eq!(under.choose(TwoDimensionalSamples::FreshNets), Choice::BasuOwen);
//! // Far from it: the traditional map on the fresh 2-D net.
//! let far = LightGeometry::new(&light, [4.0, 0.0, 0.0], up);
//! assert_eq!(far.choose(TwoDimensionalSamples::FreshNets), Choice::SquareRoot);
//! // Against pbrt-style shifted tables, Basu–Owen everywhere.
//! assert_eq!(far.choose(TwoDimensionalSamples::PbrtStyle), Choice::BasuOwen);
//! # Ok::<(), trisample::Error>(())
//! ```

use crate::Triangle;
use crate::geometry;
use crate::vector::{dot, length_squared, sub};

/// The mapping to sample the light with.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[non_exhaustive]
pub enum Choice {
    /// [`basu_owen`](crate::basu_owen) on the 1-D samples (base-4 van der Corput with
    /// a blue-noise Cranley–Patterson rotation, or
    /// [`Pmj02BnSampler::pixel_1d`](crate::generators::pmj02bn_sampler::Pmj02BnSampler::pixel_1d)).
    BasuOwen,
    /// [`square_root`](crate::square_root) on the renderer's 2-D samples.
    SquareRoot,
}

/// Where the renderer's 2-D samples, the alternative to Basu–Owen, come from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[non_exhaustive]
pub enum TwoDimensionalSamples {
    /// pbrt-v4's design: shared pmj02bn sequences, shifted per pixel by a blue-noise
    /// offset ([`Pmj02BnSampler`](crate::generators::pmj02bn_sampler::Pmj02BnSampler)).
    PbrtStyle,
    /// A freshly randomized (0,2)-net per pixel, e.g. [`pmj`](crate::generators::pmj)
    /// with a per-pixel seed, or Owen-scrambled Sobol'.
    FreshNets,
}

/// The shading point's geometry relative to the light, as the rule sees it:
/// `LightGeometry::new(&light, point, normal).choose(samples)` applies the rule.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct LightGeometry {
    /// `R/h`: the light's circumradius about its centroid over the point's distance to
    /// the light's plane (`+∞` on the plane; NaN for a degenerate light, or for a NaN
    /// or infinite point or normal).
    pub radius_over_height: f64,
    /// `d/R`: the point's offset along the plane from the centroid, over `R`.
    pub offset_over_radius: f64,
    /// Whether the point's tangent plane cuts the light (some vertex strictly above
    /// it, some at or below); `false` for a degenerate light or non-finite input.
    pub cut_by_horizon: bool,
}

impl LightGeometry {
    /// The geometry of `point` with surface normal `normal` under `light`.
    #[must_use]
    pub fn new(light: &Triangle<3>, point: [f32; 3], normal: [f32; 3]) -> Self {
        // The documented contract: a non-finite point or normal, or a degenerate light,
        // has no geometry to judge (NaN ratios, no cut), so the rule falls back to the
        // square-root map for fresh nets. Checked first: `f64::min`/`max` below skip NaN,
        // which once let a NaN normal through.
        let finite = point.iter().chain(&normal).all(|x| x.is_finite());
        if !finite || light.is_degenerate() {
            return Self {
                radius_over_height: f64::NAN,
                offset_over_radius: f64::NAN,
                cut_by_horizon: false,
            };
        }
        let v = light.vertices().map(|p| p.map(f64::from));
        let x = point.map(f64::from);
        let n = normal.map(f64::from);
        let c: [f64; 3] = core::array::from_fn(|k| (v[0][k] + v[1][k] + v[2][k]) / 3.0);
        let r2 = v
            .iter()
            .map(|p| length_squared(sub(*p, c)))
            .fold(0.0, f64::max);
        // The plane's normal from the geometry kernel: each component rounded once, so a
        // thin light keeps its plane.
        let plane = geometry::normal_f32(&light.vertices());
        let to_c = sub(c, x);
        // h² = ((c - x)·m)² / |m|², d² = |c - x|² - h².
        let m2 = length_squared(plane);
        let h2 = dot(to_c, plane) * dot(to_c, plane) / m2;
        let d2 = (length_squared(to_c) - h2).max(0.0);
        let above = v.iter().map(|p| dot(n, sub(*p, x)));
        let (lo, hi) = above.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), a| {
            (lo.min(a), hi.max(a))
        });
        Self {
            radius_over_height: libm::sqrt(r2 / h2),
            offset_over_radius: libm::sqrt(d2 / r2),
            cut_by_horizon: lo <= 0.0 && hi > 0.0,
        }
    }

    /// The rule (module docs): for fresh nets Basu–Owen when the light is cut by the
    /// horizon or when `R/h ≥ 1` and `d/R ≤ 0.5`; for pbrt-style samples always.
    /// NaN compares false, so NaN geometry gives [`Choice::SquareRoot`] for fresh nets.
    #[must_use]
    pub fn choose(&self, samples: TwoDimensionalSamples) -> Choice {
        let under_a_wide_light = self.radius_over_height >= 1.0 && self.offset_over_radius <= 0.5;
        match samples {
            TwoDimensionalSamples::PbrtStyle => Choice::BasuOwen,
            TwoDimensionalSamples::FreshNets if under_a_wide_light || self.cut_by_horizon => {
                Choice::BasuOwen
            }
            TwoDimensionalSamples::FreshNets => Choice::SquareRoot,
        }
    }
}
