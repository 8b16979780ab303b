//! The light-choice rule against geometry computed by hand: an equilateral light of
//! circumradius `R` at height `h` above a receiver offset by `d`, in several
//! orientations, and the documented answers for NaN, degenerate lights and zero normals.

use trisample::Triangle;
use trisample::light_choice::{Choice, LightGeometry, TwoDimensionalSamples};

const FRESH: TwoDimensionalSamples = TwoDimensionalSamples::FreshNets;
const PBRT: TwoDimensionalSamples = TwoDimensionalSamples::PbrtStyle;

/// The rule at one shading point.
fn choose(light: &Triangle, point: [f32; 3], normal: [f32; 3], s: TwoDimensionalSamples) -> Choice {
    LightGeometry::new(light, point, normal).choose(s)
}

/// An equilateral light of circumradius `r`, centroid `(d, h, 0)`, horizontal.
fn light(r: f32, h: f32, d: f32, theta0: f32) -> Triangle {
    let v = |k: f32| {
        let t = theta0 + k * std::f32::consts::TAU / 3.0;
        [d + r * t.cos(), h, r * t.sin()]
    };
    Triangle::new([v(0.0), v(1.0), v(2.0)]).unwrap()
}

#[test]
fn geometry_matches_the_construction() {
    for (r, h, d) in [
        (1.0, 1.0, 0.0),
        (2.0, 0.5, 1.0),
        (0.25, 3.0, 0.6),
        (5.0, 2.0, 12.0),
    ] {
        for theta0 in [0.0, 0.3, 1.9] {
            let g = LightGeometry::new(&light(r, h, d, theta0), [0.0; 3], [0.0, 1.0, 0.0]);
            let tol = 1e-5 * (1.0 + f64::from(r / h) + f64::from(d / r));
            assert!(
                (g.radius_over_height - f64::from(r / h)).abs() < tol,
                "{g:?}"
            );
            assert!(
                (g.offset_over_radius - f64::from(d / r)).abs() < tol,
                "{g:?}"
            );
            assert!(!g.cut_by_horizon);
        }
    }
}

#[test]
fn fresh_nets_take_basu_owen_only_under_a_wide_close_light() {
    for &(rh, dr) in &[(0.5, 0.0), (0.9, 0.2), (2.0, 0.6), (4.0, 1.0), (0.25, 3.0)] {
        let l = light(1.0, 1.0 / rh, dr, 0.3);
        assert_eq!(
            choose(&l, [0.0; 3], [0.0, 1.0, 0.0], FRESH),
            Choice::SquareRoot,
            "{rh} {dr}"
        );
        assert_eq!(
            choose(&l, [0.0; 3], [0.0, 1.0, 0.0], PBRT),
            Choice::BasuOwen
        );
    }
    for &(rh, dr) in &[(1.1, 0.0), (2.0, 0.45), (8.0, 0.25)] {
        let l = light(1.0, 1.0 / rh, dr, 0.3);
        assert_eq!(
            choose(&l, [0.0; 3], [0.0, 1.0, 0.0], FRESH),
            Choice::BasuOwen,
            "{rh} {dr}"
        );
    }
}

#[test]
fn a_light_cut_by_the_horizon_takes_basu_owen() {
    // A wall facing +x at the origin, under a light that spans x = -1..1, far above.
    let l = light(1.0, 10.0, 0.0, 0.0);
    let g = LightGeometry::new(&l, [0.0; 3], [1.0, 0.0, 0.0]);
    assert!(g.cut_by_horizon);
    assert_eq!(
        choose(&l, [0.0; 3], [1.0, 0.0, 0.0], FRESH),
        Choice::BasuOwen
    );
    // Entirely behind the wall: no cut (and no light either).
    let behind = light(1.0, 10.0, -5.0, 0.0);
    assert!(!LightGeometry::new(&behind, [0.0; 3], [1.0, 0.0, 0.0]).cut_by_horizon);
    // The normal's length does not matter.
    assert_eq!(
        LightGeometry::new(&l, [0.0; 3], [1e-20, 0.0, 0.0]),
        LightGeometry::new(&l, [0.0; 3], [7.0, 0.0, 0.0])
    );
}

#[test]
fn bad_inputs_have_the_documented_answers() {
    let l = light(1.0, 0.5, 0.0, 0.3);
    let up = [0.0, 1.0, 0.0];
    for p in [[f32::NAN, 0.0, 0.0], [f32::INFINITY, 0.0, 0.0]] {
        assert_eq!(choose(&l, p, up, FRESH), Choice::SquareRoot);
        assert_eq!(choose(&l, p, up, PBRT), Choice::BasuOwen);
    }
    assert_eq!(
        choose(&l, [0.0; 3], [f32::NAN, 0.0, 0.0], PBRT),
        Choice::BasuOwen
    );
    // A zero normal sees no horizon; the rest of the rule still applies.
    let g = LightGeometry::new(&l, [0.0; 3], [0.0; 3]);
    assert!(!g.cut_by_horizon);
    assert_eq!(g.choose(FRESH), Choice::BasuOwen);
    // A degenerate light: a point, or three collinear points.
    let point = Triangle::new([[0.0, 1.0, 0.0]; 3]).unwrap();
    let line = Triangle::new([[0.0, 1.0, 0.0], [1.0, 1.0, 0.0], [2.0, 1.0, 0.0]]).unwrap();
    for t in [point, line] {
        assert_eq!(choose(&t, [0.0; 3], up, FRESH), Choice::SquareRoot);
        assert_eq!(choose(&t, [0.0; 3], up, PBRT), Choice::BasuOwen);
    }
    // On the light's plane: R/h is infinite, the offset decides.
    let g = LightGeometry::new(&l, [0.0, 0.5, 0.0], up);
    assert!(g.radius_over_height.is_infinite());
}

/// Issue 20, defect 4: the documented fallback (`SquareRoot` for fresh nets) for a NaN
/// or infinite normal or point, and for a degenerate (collinear) light even when the
/// horizon cuts it; `f64::min`/`max` skipped the NaN, and a collinear light's cut won.
#[test]
fn bad_input_falls_back_to_square_root_for_fresh_nets() {
    use trisample::Triangle;
    use trisample::light_choice::{Choice, LightGeometry, TwoDimensionalSamples};
    let fresh = TwoDimensionalSamples::FreshNets;
    let light = Triangle::new([[1.0, 2.0, 0.0], [-0.5, 2.0, 0.9], [-0.5, 2.0, -0.9]]).unwrap();
    let under = [0.0, 1.5, 0.0];
    let up = [0.0, 1.0, 0.0];
    assert_eq!(choose(&light, under, up, fresh), Choice::BasuOwen);
    for bad in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY] {
        for k in 0..3 {
            let mut n = up;
            n[k] = bad;
            assert_eq!(
                choose(&light, under, n, fresh),
                Choice::SquareRoot,
                "normal {n:?}"
            );
            let mut p = under;
            p[k] = bad;
            assert_eq!(
                choose(&light, p, up, fresh),
                Choice::SquareRoot,
                "point {p:?}"
            );
            let g = LightGeometry::new(&light, under, n);
            assert!(g.radius_over_height.is_nan() && !g.cut_by_horizon);
            // The pbrt-style source keeps Basu–Owen whatever the input (documented).
            assert_eq!(
                choose(&light, p, n, TwoDimensionalSamples::PbrtStyle),
                Choice::BasuOwen
            );
        }
    }
    // Collinear lights straddling the receiver's horizon.
    for v in [
        [[-1.0, -1.0, 0.0], [0.0, 0.0, 0.0], [1.0, 1.0, 0.0]],
        [[0.0, -1.0, 0.0], [0.0, 1.0, 0.0], [0.0, 3.0, 0.0]],
    ] {
        let collinear = Triangle::new(v).unwrap();
        assert!(collinear.is_degenerate());
        assert_eq!(
            choose(&collinear, [0.0; 3], up, fresh),
            Choice::SquareRoot,
            "{v:?}"
        );
    }
    // A thin light is not degenerate: right under it, Basu–Owen as for any wide light.
    let thin = Triangle::new([[-1.0, 2.0, 0.0], [1.0, 2.0, 0.0], [0.0, 2.0, 1e-6]]).unwrap();
    assert!(!thin.is_degenerate());
    assert_eq!(choose(&thin, [0.0, 1.99, 0.0], up, fresh), Choice::BasuOwen);
}
