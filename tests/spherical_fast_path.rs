//! The `f32` fast path's two accuracy bounds, `FAST_PATH_SAMPLE_BOUND` (the distance to
//! the exact map's sample) and `FAST_PATH_SOLID_ANGLE_BOUND` (the solid angle's relative
//! error), on generated families around every threshold of its selection rule (fixed
//! seeds; `tests/spherical_families/mod.rs`), and on two triangles that broke them.

mod spherical_families;

use rand::SeedableRng;
use rand_pcg::Pcg64;
use spherical_families::{
    FAMILIES, Family, LIMITS, Stats, arvo_f64, check, dot, grid, solid_angle_f64, sub, triangle,
};
use trisample::spherical::{
    FAST_PATH_SAMPLE_BOUND, FAST_PATH_SOLID_ANGLE_BOUND, SphericalTriangle,
};

/// Sides of 115–120° and `Ω ≈ 5.15`: the arc `ac` passes near `-b`, where the sample
/// is ill-conditioned in `f32`. The old rule (`2π - Ω ≥ 1`) took the fast path here and
/// sampled `2.6·10^-6` rad from the exact map at this `u`.
#[test]
fn wide_triangle_sample_is_within_the_sample_bound() {
    let v = [
        [-0.092_285_26, 0.750_532_2, -0.654_358_4],
        [0.384_012_97, 0.192_447_2, 0.903_049_4],
        [0.025_111_271, -0.938_722_97, -0.343_756_77],
    ];
    let t = SphericalTriangle::new(v).unwrap();
    let mut us = vec![[0.531_25, 0.125]];
    us.extend(grid(33));
    for u in us {
        let want = arvo_f64(t.vertices(), u);
        let d = sub(t.sample_f32(u).map(f64::from), want);
        let dist = dot(d, d).sqrt();
        assert!(
            dist <= FAST_PATH_SAMPLE_BOUND,
            "at {u:?}: {dist:e} rad from the exact map's sample (fast path: {})",
            t.uses_f32_fast_path()
        );
    }
}

/// A thin triangle near the old fatness limit (`2^-6`): the old rule took the fast path
/// and its solid angle was `3.3·10^-6` off (relative).
#[test]
fn thin_triangle_solid_angle_is_within_the_solid_angle_bound() {
    let v = [
        [0.290_392_4, 0.918_264_1, 0.269_190_1],
        [0.814_599_93, 0.278_445_33, -0.508_817_43],
        [0.795_009_8, 0.396_179_1, -0.459_349_1],
    ];
    let t = SphericalTriangle::new(v).unwrap();
    let want = solid_angle_f64(t.vertices());
    let rel = (f64::from(t.solid_angle()) - want).abs() / want;
    assert!(
        rel <= FAST_PATH_SOLID_ANGLE_BOUND,
        "solid angle {} against {want}: {rel:e} relative (fast path: {})",
        t.solid_angle(),
        t.uses_f32_fast_path()
    );
    let pdf = f64::from(t.pdf(t.sample_f32([0.5, 0.5])));
    assert!(
        (pdf * want - 1.0).abs() <= FAST_PATH_SOLID_ANGLE_BOUND + 1e-7,
        "pdf {pdf}"
    );
}

/// Runs `count` triangles of `family` from `seed` on a `k × k` grid of `u`.
pub fn run(family: Family, seed: u64, count: u32, k: u32) -> Stats {
    let mut rng = Pcg64::seed_from_u64(seed);
    let us = grid(k);
    let mut stats = Stats::default();
    for _ in 0..count {
        check(triangle(&mut rng, family, &LIMITS), &us, &mut stats);
    }
    stats
}

/// Both bounds on every family, and each family straddling its threshold: a good share
/// takes the fast path (so the bound is exercised near the limit) and some does not.
#[test]
fn families_hold_both_bounds() {
    let mut all = Stats::default();
    for (i, &family) in FAMILIES.iter().enumerate() {
        let s = run(family, 0x5eed_0000 + i as u64, 1500, 17);
        println!(
            "{family:?}: {} of {} fast ({} checked against new_precise), {} samples; \
             worst ratios: sample {:.3} ({:?}), solid angle {:.3} ({:?})",
            s.fast,
            s.generated,
            s.checked,
            s.samples,
            s.sample_ratio,
            s.worst_sample,
            s.solid_angle_ratio,
            s.worst_solid_angle
        );
        assert!(
            s.fast * 10 >= s.generated,
            "{family:?}: {} of {} fast",
            s.fast,
            s.generated
        );
        if family != Family::Chord2pow9 && family != Family::MixedScale {
            assert!(
                s.fast < s.generated,
                "{family:?}: every triangle fast, no threshold"
            );
        }
        all.merge(&s);
    }
    println!(
        "all: sample {:.3}, solid angle {:.3}",
        all.sample_ratio, all.solid_angle_ratio
    );
}

/// The share of random triangles that takes the fast path (cube-uniform vertices around
/// a cube-uniform base, four spreads, and uniform directions): printed for
/// `docs/spherical-accuracy.md`, with a floor so that a tighter rule is a decision.
#[test]
fn share_of_random_triangles_on_the_fast_path() {
    use rand::Rng;
    let mut rng = Pcg64::seed_from_u64(1);
    let mut line = String::new();
    for spread in [2.0f32, 0.5, 0.05, 0.01, 0.0] {
        let (mut valid, mut fast) = (0u32, 0u32);
        for _ in 0..50_000 {
            let mut cube = |k: f32| [0; 3].map(|_| rng.random_range(-0.5f32..0.5) * k);
            let v = if spread > 0.0 {
                let base = cube(2.0);
                [0; 3].map(|_| {
                    let o = cube(spread);
                    [base[0] + o[0], base[1] + o[1], base[2] + o[2]]
                })
            } else {
                [0; 3].map(|_| {
                    loop {
                        let p = cube(2.0);
                        let l = p.iter().map(|x| x * x).sum::<f32>();
                        if l > 1e-4 && l <= 1.0 {
                            break p;
                        }
                    }
                })
            };
            if let Ok(t) = SphericalTriangle::new(v) {
                valid += 1;
                fast += u32::from(t.uses_f32_fast_path());
            }
        }
        let share = f64::from(fast) / f64::from(valid);
        line += &format!(
            "{}: {:.1}%; ",
            if spread > 0.0 {
                format!("spread {spread}")
            } else {
                "uniform directions".into()
            },
            100.0 * share
        );
        assert!(
            share >= if spread > 0.0 { 0.55 } else { 0.3 },
            "spread {spread}: {share}"
        );
    }
    println!("fast path: {line}");
}
