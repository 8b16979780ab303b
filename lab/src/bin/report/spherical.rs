//! Solid-angle sampling of a spherical triangle: the light of the convergence study seen
//! from its receiver, with the same exact values (Lambert's formula), so that each
//! spherical sampler can be compared with area sampling of the same light.

use crate::convergence::{self, Estimator, LightSetup, Table};
use crate::geometry::{V3, solid_angle};
use crate::methods::{self, Rand, Scratch, SphMethod};
use std::path::Path;
use trisample::spherical::SphericalTriangle;

/// A spherical sampler estimating `∫ cos θ dω` (and its shadowed variant) as
/// `Ω · mean(f(ω))`: the samplers are uniform in solid angle, density `1/Ω`.
struct Spherical<'a> {
    method: SphMethod,
    setup: &'a LightSetup,
    tri: SphericalTriangle,
    omega: f64,
}

impl Estimator for Spherical<'_> {
    fn label(&self) -> String {
        self.method.label()
    }
    fn estimate(&self, r: Rand, n: usize, out: &mut [f64]) {
        let mut scratch = Scratch::default();
        let mut dirs = Vec::with_capacity(n);
        self.method
            .directions(&self.tri, r, n, &mut scratch, &mut dirs);
        let (mut lit, mut shadowed) = (0.0, 0.0);
        for &w in &dirs {
            let w = V3::from_f32(w);
            let c = self.setup.n.dot(w).max(0.0);
            lit += c;
            if self.setup.edge.dot(w) >= 0.0 {
                shadowed += c;
            }
        }
        out[0] = lit * self.omega / n as f64;
        out[1] = shadowed * self.omega / n as f64;
    }
}

/// The spherical table; `None` when the library has no spherical sampler yet.
pub fn run(
    ns: &[usize],
    reps: usize,
    threads: usize,
    out: &Path,
) -> std::io::Result<Option<Table>> {
    let setup = convergence::light_setup();
    let dirs = setup
        .light
        .vertices()
        .iter()
        .map(|&p| (p - setup.x).normalized())
        .collect::<Vec<_>>();
    let tri = SphericalTriangle::new([dirs[0].f32(), dirs[1].f32(), dirs[2].f32()])
        .map_err(std::io::Error::other)?;
    // Both samplers are uniform in solid angle away from the tiny-triangle fallback:
    // the density is 1/Ω, with Ω from the f32 vertices the library was given.
    assert!(!tri.uses_planar_fallback(), "the test triangle is not tiny");
    let [a, b, c] = tri.vertices().map(|v| V3::from_f32(v).normalized());
    let omega = solid_angle(a, b, c);
    let samplers: Vec<Spherical> = methods::all_sph_methods()
        .into_iter()
        .map(|method| Spherical {
            method,
            setup: &setup,
            tri,
            omega,
        })
        .collect();
    if samplers.is_empty() {
        return Ok(None);
    }
    let estimators: Vec<&dyn Estimator> = samplers.iter().map(|s| s as &dyn Estimator).collect();
    let exact = [setup.exact(false), setup.exact(true)];
    let study = convergence::Study {
        what: "spherical",
        salt: 0x5fe7e,
        integrals: vec!["light", "shadowed"],
        exact: &exact,
        ns,
        reps,
        threads,
    };
    let table = convergence::measure(study, &estimators);
    convergence::write_plots(&table, "spherical", out)?;
    Ok(Some(table))
}
