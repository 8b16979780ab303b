//! The golden vectors `tests/golden/vectors.txt`: regenerated from the shared generator
//! (`tests/golden/generator.rs`, the same code the firmware demos and the wasm module run
//! through `platforms/golden`) and compared with the file, and every line checked
//! against an independent reference.
//!
//! `TRISAMPLE_BLESS=1 cargo test --test golden` rewrites the file (the checks still run).

mod common;
mod invariants;
// The one generator, also built as the `no_std` crate `platforms/golden` for the
// firmware and wasm; included here so that the packaged crate's tests need no path
// dependency. Its firmware-side helpers (`Compare`) are unused on the host.
#[allow(dead_code)]
#[path = "golden/generator.rs"]
mod trisample_golden;

use common::{error_in_thirds_of_ulp, seed_loop_exact, van_der_corput_base4_plain};
use std::path::Path;

const FILE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/golden/vectors.txt");

fn generate() -> String {
    let mut text = String::new();
    trisample_golden::write_lines(&mut text).expect("writing to a String cannot fail");
    text
}

#[test]
fn the_golden_file_is_what_the_shared_generator_prints() {
    let text = generate();
    if std::env::var_os("TRISAMPLE_BLESS").is_some_and(|v| v == "1") {
        std::fs::write(FILE, &text).expect("write the golden file");
    }
    let on_disk = std::fs::read_to_string(Path::new(FILE))
        .expect("tests/golden/vectors.txt is missing: run with TRISAMPLE_BLESS=1");
    if on_disk != text {
        let first = on_disk
            .lines()
            .zip(text.lines())
            .position(|(a, b)| a != b)
            .map_or_else(
                || "a missing or extra line".to_owned(),
                |i| format!("line {}", i + 1),
            );
        panic!(
            "tests/golden/vectors.txt differs from the generator at {first}; \
             rerun with TRISAMPLE_BLESS=1 if the change is intended"
        );
    }
}

/// `name [a, b] -> [c, d]` back into its parts.
fn parse(line: &str) -> (&str, Vec<u32>, Vec<u32>) {
    let (name, rest) = line.split_once(' ').expect("name");
    let (input, output) = rest.split_once(" -> ").expect("arrow");
    let words = |s: &str| -> Vec<u32> {
        let inner = s
            .strip_prefix('[')
            .and_then(|s| s.strip_suffix(']'))
            .expect("brackets");
        inner
            .split(", ")
            .filter(|w| !w.is_empty())
            .map(|w| {
                assert_eq!(w.len(), 8, "word {w:?} in {line:?}");
                u32::from_str_radix(w, 16).expect("hex word")
            })
            .collect()
    };
    (name, words(input), words(output))
}

fn join(hi: u32, lo: u32) -> u64 {
    u64::from(hi) << 32 | u64::from(lo)
}

/// The seed's loop with `digits` digits; b0 and b1 must be the nearest fixed-point
/// values of the exact centroid (1/3 ulp away) and b2 the rest (2/3 ulp).
fn check_centroid(u: u64, raw: [u128; 3], digits: u32) {
    let exact = seed_loop_exact(u, digits);
    let errors: Vec<i128> = (0..3)
        .map(|i| error_in_thirds_of_ulp(raw[i], exact[i], digits))
        .collect();
    assert_eq!(errors, [1, 1, 2], "u = {u:#x}: {raw:x?} vs exact {exact:?}");
}

/// The inverse's answer `v` must be the sample whose level-`digits` cell (from the seed
/// loop) contains the point `p`; `p` must lie off the cell edges so that its
/// coordinate floors name the cell alone.
fn check_cell(p: [u128; 3], v: u64, digits: u32, point_bits: u32) {
    let exact = seed_loop_exact(v, digits);
    let shift = point_bits - digits;
    for i in 0..3 {
        assert_ne!(
            p[i] % (1 << shift),
            0,
            "{p:x?} lies on a grid line: pick another point"
        );
        assert_eq!(
            p[i] >> shift,
            (exact[i] / 3) as u128,
            "point {p:x?} is not in the cell of sample {v:#x}"
        );
    }
}

/// `⌊u · 2^32⌋` with the documented clamps (NaN, negatives to 0; `≥ 1` to the last).
fn f32_to_sample_plain(u: f32) -> u32 {
    if u.is_nan() || u <= 0.0 {
        0
    } else if u >= 1.0 {
        u32::MAX
    } else {
        (f64::from(u) * 4_294_967_296.0).floor() as u32
    }
}

/// pcg32 (XSH-RR on a 64-bit LCG) written from O'Neill's pcg_basic.c, state by state.
fn pcg32_plain(seed: u64, stream: u64, n: usize) -> Vec<u32> {
    let inc = (stream << 1) | 1;
    let step = |s: u64| s.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(inc);
    let mut state = step(0).wrapping_add(seed);
    state = step(state);
    (0..n)
        .map(|_| {
            let old = state;
            state = step(state);
            let xorshifted = (((old >> 18) ^ old) >> 27) as u32;
            xorshifted.rotate_right((old >> 59) as u32)
        })
        .collect()
}

/// lowbias32 from Wellons' hash-prospector: `x ^= x >> 16; x *= 0x21f0aaad;
/// x ^= x >> 15; x *= 0x735a2d97; x ^= x >> 15`.
fn lowbias32_plain(x: u32) -> u32 {
    let x = (x ^ (x >> 16)).wrapping_mul(0x21f0_aaad);
    let x = (x ^ (x >> 15)).wrapping_mul(0x735a_2d97);
    x ^ (x >> 15)
}

/// Heitz's fold in exact integers: above the diagonal (`u0 < u1`) `b0 = ⌊u0/2⌋`,
/// `b1 = u1 - b0`; otherwise `b1 = ⌊u1/2⌋`, `b0 = u0 - b1`; `[0, 0]` moves to `b0 = 1`.
fn heitz_plain(u0: u32, u1: u32) -> [u32; 3] {
    let (u0, u1) = (u64::from(u0), u64::from(u1));
    let (b0, b1) = if u0 < u1 {
        (u0 / 2, u1 - u0 / 2)
    } else {
        (u0 - u1 / 2, u1 / 2)
    };
    let b0 = if b0 == 0 && b1 == 0 { 1 } else { b0 };
    [b0 as u32, b1 as u32, ((1u64 << 32) - b0 - b1) as u32]
}

use invariants::spherical::{D3, cross, dot, unit};

/// The record's triangle: its unit vertices (the library's `f32` ones, renormalized in
/// `f64`) and the library's triangle (for its documented fallbacks and bound), built by
/// `new_precise` for the `spherical::` lines and by `new` for the `spherical::fast::`
/// ones (which must be on the fast path; the others never are).
fn spherical_reference(
    input: &[u32],
    fast: bool,
) -> ([D3; 3], trisample::spherical::SphericalTriangle) {
    use trisample::spherical::SphericalTriangle;
    let v: [[f32; 3]; 3] =
        std::array::from_fn(|k| std::array::from_fn(|i| f32::from_bits(input[3 * k + i])));
    let tri = if fast {
        SphericalTriangle::new(v)
    } else {
        SphericalTriangle::new_precise(v)
    }
    .expect("valid");
    assert_eq!(tri.uses_f32_fast_path(), fast, "{v:?}");
    (tri.vertices().map(|p| unit(p.map(f64::from))), tri)
}

/// A `spherical::fast::` line's family without `fast::` (the `f64` line it shadows).
fn without_fast(name: &str) -> Option<String> {
    name.strip_prefix("spherical::fast::")
        .map(|rest| format!("spherical::{rest}"))
}

fn f32_words(words: &[u32]) -> Vec<f64> {
    words
        .iter()
        .map(|&x| f64::from(f32::from_bits(x)))
        .collect()
}

/// Van Oosterom–Strackee in f64, `2·atan2(|a·(b×c)|, 1 + a·b + b·c + c·a)`.
fn van_oosterom([a, b, c]: [D3; 3]) -> f64 {
    2.0 * dot(a, cross(b, c))
        .abs()
        .atan2(1.0 + dot(a, b) + dot(b, c) + dot(c, a))
}

/// Where an f64 inverse of Arvo's map is itself accurate to 1e-6: Arvo's construction
/// (not a fallback), and not within 10^-3 of a hemisphere.
fn arvo_is_well_conditioned(t: &trisample::spherical::SphericalTriangle) -> bool {
    !t.uses_planar_fallback()
        && !t.uses_hemisphere_fallback()
        && !t.is_degenerate()
        && t.hemisphere_deficit() > 1e-3
}

/// Arvo's construction inverted in f64, with the documented relabelling (a side whose
/// unit ends add up to less than 0.25 becomes `ac`): `c'` is where the great circle
/// through `b` and `w` meets the arc `ac`; `u0` = area(a, b, c') / area(a, b, c),
/// `u1 = |w - b|² / |c' - b|²`.
fn arvo_inverse(t: [D3; 3], w: D3) -> [f64; 2] {
    let chord = |p: D3, q: D3| unit_sum(p, q);
    let c = [chord(t[0], t[1]), chord(t[1], t[2]), chord(t[2], t[0])];
    let most = (0..3).min_by(|&i, &j| c[i].total_cmp(&c[j])).unwrap();
    let start = if c[most] < 0.25 { (most + 1) % 3 } else { 0 };
    let [a, b, c] = [0, 1, 2].map(|k| t[(k + start) % 3]);
    let mut cp = unit(cross(cross(b, w), cross(a, c)));
    if dot(cp, [0, 1, 2].map(|i| a[i] + c[i])) < 0.0 {
        cp = cp.map(|x| -x);
    }
    let u0 = van_oosterom([a, b, cp]) / van_oosterom([a, b, c]);
    let d = |p: D3, q: D3| {
        dot(
            [0, 1, 2].map(|i| p[i] - q[i]),
            [0, 1, 2].map(|i| p[i] - q[i]),
        )
    };
    [u0, d(w, b) / d(cp, b)]
}

fn unit_sum(p: D3, q: D3) -> f64 {
    let s = [0, 1, 2].map(|i| p[i] + q[i]);
    dot(s, s).sqrt()
}

#[test]
fn every_golden_line_agrees_with_an_independent_reference() {
    let text = generate();
    let mut families = std::collections::BTreeMap::<&str, usize>::new();
    let mut mesh_tables = std::collections::BTreeMap::<&str, Vec<u64>>::new();
    // The f64 path's spherical outputs, by family and input (invert lines by family,
    // vertices and position, since their inputs are the sampled directions), for the
    // fast path's lines of the same triangle.
    let mut precise = std::collections::BTreeMap::<(String, Vec<u32>), Vec<u32>>::new();
    let mut inverts = std::collections::BTreeMap::<(String, Vec<u32>), usize>::new();
    for line in text.lines() {
        let (name, input, output) = parse(line);
        *families.entry(name).or_default() += 1;
        if name.starts_with("spherical::") {
            let fast = name.starts_with("spherical::fast::");
            let family = without_fast(name).unwrap_or_else(|| name.to_owned());
            let key = if family == "spherical::invert" {
                let n = inverts
                    .entry((name.to_owned(), input[..9].to_vec()))
                    .or_default();
                *n += 1;
                let mut key = input[..9].to_vec();
                key.push(*n as u32);
                (family.clone(), key)
            } else {
                (family.clone(), input.clone())
            };
            if fast {
                check_fast_against_precise(line, &family, &input, &output, &precise[&key]);
            } else {
                precise.insert(key, output.clone());
            }
        }
        let w = |v: &[u32]| v.iter().map(|&x| u128::from(x)).collect::<Vec<_>>();
        match name {
            "basu_owen::sample" => {
                let raw = w(&output);
                check_centroid(input[0].into(), [raw[0], raw[1], raw[2]], 16);
            }
            "basu_owen::invert" => {
                let p = w(&input);
                check_cell([p[0], p[1], p[2]], output[0].into(), 16, 32);
            }
            "basu_owen::sample_64" => {
                let o: Vec<u128> = output.chunks(2).map(|c| join(c[0], c[1]).into()).collect();
                check_centroid(join(input[0], input[1]), [o[0], o[1], o[2]], 32);
            }
            "basu_owen::invert_64" => {
                let p: Vec<u128> = input.chunks(2).map(|c| join(c[0], c[1]).into()).collect();
                check_cell([p[0], p[1], p[2]], join(output[0], output[1]), 32, 64);
            }
            "basu_owen::sample_f32" => {
                // Correctly rounded f32 of the exact centroid. n / (3·2^16) in f64 is
                // correctly rounded; rounding that to f32 cannot double-round because
                // the binary expansion of a third never reaches an f32 halfway point.
                let s = f32_to_sample_plain(f32::from_bits(input[0]));
                let exact = seed_loop_exact(s.into(), 16);
                let want = exact.map(|n| (n as f64 / f64::from(3 << 16)) as f32);
                assert_eq!(output, want.map(f32::to_bits), "{line}");
            }
            "basu_owen::invert_f32" => {
                // The answer, rounded down to 2^-24 (24 bits: 12 digits), must name the
                // level-12 cell that holds the point.
                let p0 = f32_to_sample_plain(f32::from_bits(input[0]));
                let p1 = f32_to_sample_plain(f32::from_bits(input[1]));
                let p2 = p0.wrapping_add(p1).wrapping_neg();
                let s = f32_to_sample_plain(f32::from_bits(output[0]));
                assert_eq!(s & 0xff, 0, "{line}: not on the 2^-24 grid");
                check_cell([p0, p1, p2].map(u128::from), (s >> 8).into(), 12, 32);
            }
            "square_root::sample" => {
                // b0 = 1 - √u0, b1 = u1·√u0 at the cell midpoints (u + ½)/2^32, in f64
                // (error ~1e-6 units): within ½ unit (¾ at u0 = MAX) and 1 unit.
                let u = [0, 1].map(|i| (f64::from(input[i]) + 0.5) / 4_294_967_296.0);
                let root = u[0].sqrt();
                let exact = [1.0 - root, u[1] * root, (1.0 - u[1]) * root];
                for (i, limit) in [0.75, 1.0, 1.0].into_iter().enumerate() {
                    let err = (f64::from(output[i]) - exact[i] * 4_294_967_296.0).abs();
                    assert!(err <= limit + 1e-3, "{line}: b{i} off by {err}");
                }
                assert_eq!(output.iter().map(|&x| u64::from(x)).sum::<u64>(), 1 << 32);
            }
            "square_root::invert" => {
                // ⌊s²/2^32⌋ and ⌊b1·2^32/s⌋ (saturated), s = b1 + b2, in exact integers.
                let s = u128::from(input[1]) + u128::from(input[2]);
                let u0 = (s * s) >> 32;
                let u1 = ((u128::from(input[1]) << 32) / s).min(u128::from(u32::MAX));
                assert_eq!(output, [u0 as u32, u1 as u32], "{line}");
            }
            "low_distortion::sample" => {
                assert_eq!(output, heitz_plain(input[0], input[1]), "{line}")
            }
            "low_distortion::invert" => {
                // sample(invert(b)) == b for every point off the edge b2 = 0.
                assert_ne!(input[2], 0);
                assert_eq!(heitz_plain(output[0], output[1]).to_vec(), input, "{line}");
            }
            "radical_inverse::van_der_corput_base2" => {
                let plain = (0..32).fold(0u32, |acc, b| acc | ((input[0] >> b) & 1) << (31 - b));
                assert_eq!(output[0], plain, "{line}");
            }
            "radical_inverse::van_der_corput_base4" => {
                assert_eq!(output[0], van_der_corput_base4_plain(input[0]), "{line}");
            }
            "sobol::sobol02" => {
                // Dimension 0 reverses the bits; dimension 1 XORs the direction numbers
                // v_1 = 1/2, v_k = v_{k-1} ^ (v_{k-1} >> 1) of the index's set bits.
                let plain0 = (0..32).fold(0u32, |acc, b| acc | ((input[0] >> b) & 1) << (31 - b));
                let (mut v, mut plain1) = (1u32 << 31, 0u32);
                for b in 0..32 {
                    if input[0] >> b & 1 == 1 {
                        plain1 ^= v;
                    }
                    v ^= v >> 1;
                }
                assert_eq!(output, [plain0, plain1], "{line}");
            }
            "random::Pcg32::new" => {
                let (seed, stream) = (join(input[1], input[0]), join(input[3], input[2]));
                assert_eq!((seed, stream), (42, 54));
                // pcg32-demo from the PCG C library prints these for (42, 54).
                let published = [
                    0xa15c02b7, 0x7b47f409, 0xba1d3330, 0x83d2f293, 0xbfa4784b, 0xcbed606e,
                ];
                assert_eq!(output[..6], published);
                assert_eq!(output, pcg32_plain(seed, stream, output.len()));
            }
            "random::Pcg32::from_seed" => {
                let seed = join(input[1], input[0]);
                assert_eq!(
                    output,
                    pcg32_plain(seed, 0xda3e_39cb_94b9_5bdb, output.len())
                );
            }
            "random::hash32" => assert_eq!(output[0], lowbias32_plain(input[0]), "{line}"),
            "random::hash32_pair" => {
                let u = input[0];
                let want = lowbias32_plain(u ^ lowbias32_plain((!u).wrapping_add(0x9e37_79b9)));
                assert_eq!(output[0], want, "{line}");
            }
            "spherical::solid_angle" | "spherical::fast::solid_angle" => {
                let (t, _) = spherical_reference(&input, name.contains("::fast::"));
                let want = van_oosterom(t);
                let got = f64::from(f32::from_bits(output[0]));
                assert!(
                    (got - want).abs() <= 4e-7 * want.max(1e-30),
                    "{line}: {got} vs {want}"
                );
            }
            "spherical::sample"
            | "spherical::sample_basu_owen"
            | "spherical::fast::sample"
            | "spherical::fast::sample_basu_owen" => {
                let (t, tri) = spherical_reference(&input, name.contains("::fast::"));
                let w = output
                    .iter()
                    .map(|&x| f64::from(f32::from_bits(x)))
                    .collect::<Vec<_>>();
                let w = [w[0], w[1], w[2]];
                assert!((dot(w, w).sqrt() - 1.0).abs() < 1e-6, "{line}: not unit");
                let sign = f64::from(invariants::spherical::exact_orientation(tri.vertices()));
                if !tri.is_degenerate() {
                    let out = invariants::spherical::outside_oriented(t, sign, unit(w));
                    let bound = invariants::spherical::containment_bound(&tri);
                    assert!(
                        out <= bound,
                        "{line}: {out:e} rad outside (bound {bound:e})"
                    );
                }
                // Near b (u1 → 0) the great circle through b and w is undefined.
                let arvo = name.ends_with("::sample") && arvo_is_well_conditioned(&tri);
                if arvo && f32::from_bits(input[10]) > 1e-3 {
                    let u = [input[9], input[10]].map(|x| f64::from(f32::from_bits(x)));
                    // Arvo's construction, inverted in f64: the direction's sample.
                    let r = arvo_inverse(t, unit(w));
                    assert!(
                        (r[0] - u[0]).abs() < 1e-5 && (r[1] - u[1]).abs() < 1e-5,
                        "{line}: {r:?}"
                    );
                }
            }
            "spherical::invert" | "spherical::fast::invert" => {
                let (t, tri) = spherical_reference(&input, name.contains("::fast::"));
                let u = output
                    .iter()
                    .map(|&x| f32::from_bits(x))
                    .collect::<Vec<_>>();
                assert!(u.iter().all(|x| (0.0..1.0).contains(x)), "{line}");
                let w = [9, 10, 11].map(|i| f64::from(f32::from_bits(input[i])));
                if arvo_is_well_conditioned(&tri) && u[1] > 1e-3 {
                    let r = arvo_inverse(t, unit(w));
                    let u = [u[0], u[1]].map(f64::from);
                    assert!(
                        (r[0] - u[0]).abs() < 1e-6 && (r[1] - u[1]).abs() < 1e-6,
                        "{line}: {r:?}"
                    );
                }
            }
            "mesh::table" | "mesh::table_i32" => {
                let table: Vec<u64> = output.chunks(2).map(|c| join(c[0], c[1])).collect();
                let areas = if name == "mesh::table" {
                    mesh_areas_f32()
                } else {
                    mesh_areas_i32()
                };
                check_mesh_table(&table, &areas);
                mesh_tables.insert(name, table);
            }
            "mesh::sample" | "mesh::sample_i32" => {
                let key = if name == "mesh::sample" {
                    "mesh::table"
                } else {
                    "mesh::table_i32"
                };
                check_mesh_sample(
                    &mesh_tables[key][1..],
                    join(input[0], input[1]),
                    &output,
                    name == "mesh::sample",
                );
            }
            "mesh::apportion" | "mesh::apportion_i32" => {
                let key = if name == "mesh::apportion" {
                    "mesh::table"
                } else {
                    "mesh::table_i32"
                };
                let table = &mesh_tables[key][1..];
                let n = u64::from(input[0]);
                let weights: Vec<u64> = (0..table.len())
                    .map(|i| table[i] - if i == 0 { 0 } else { table[i - 1] })
                    .collect();
                // Largest remainder by sorting, the textbook way.
                let quota: Vec<u128> = weights
                    .iter()
                    .map(|&q| u128::from(n) * u128::from(q))
                    .collect();
                let mut want: Vec<u64> = quota.iter().map(|q| (q >> 63) as u64).collect();
                let extra = n - want.iter().sum::<u64>();
                let mut order: Vec<usize> = (0..weights.len()).collect();
                order.sort_by_key(|&i| (std::cmp::Reverse(quota[i] & ((1 << 63) - 1)), i));
                for &i in order.iter().take(extra as usize) {
                    want[i] += 1;
                }
                let got: Vec<u64> = output.iter().map(|&c| c.into()).collect();
                assert_eq!(got, want, "{line}");
                assert_eq!(got.iter().sum::<u64>(), n, "{line}");
            }
            other => panic!("golden family {other} has no independent check: add one here"),
        }
    }
    // Every triangle `new` puts on the fast path has its fast lines, and the others
    // none (each set: 1 solid angle, 4 samples, 4 inverses, 4 Basu–Owen samples).
    let on_fast_path = trisample_golden::SPHERICAL_TRIANGLES
        .iter()
        .filter(|v| {
            trisample::spherical::SphericalTriangle::new([v[0], v[1], v[2]])
                .unwrap()
                .uses_f32_fast_path()
        })
        .count();
    assert!(
        on_fast_path >= 2,
        "{on_fast_path} golden triangles on the fast path"
    );
    let count = |family: &str| families.get(family).copied().unwrap_or(0);
    for (names, triangles) in [
        (trisample_golden::SPHERICAL_PRECISE, SPHERICAL_COUNT),
        (trisample_golden::SPHERICAL_FAST, on_fast_path),
    ] {
        let per_triangle = [1, SPHERICAL_SAMPLE_COUNT, SPHERICAL_SAMPLE_COUNT, 4];
        for (name, n) in names.iter().zip(per_triangle) {
            assert_eq!(count(name), n * triangles, "{name}");
        }
    }
    // The spherical triangles cover each construction (on the f64 path).
    let kinds = trisample_golden::SPHERICAL_TRIANGLES.map(|v| {
        let t = trisample::spherical::SphericalTriangle::new_precise([v[0], v[1], v[2]]).unwrap();
        (
            t.uses_planar_fallback(),
            t.uses_hemisphere_fallback(),
            t.hemisphere_deficit() < 1e-3,
        )
    });
    assert!(
        kinds.contains(&(false, false, false)),
        "Arvo's map: {kinds:?}"
    );
    assert!(
        kinds.contains(&(true, false, false)),
        "planar fallback: {kinds:?}"
    );
    assert!(
        kinds.contains(&(false, true, true)),
        "hemisphere fallback: {kinds:?}"
    );
    assert!(
        kinds.contains(&(false, false, true)),
        "Arvo near a hemisphere: {kinds:?}"
    );
    // Every family is present with its full set of inputs.
    assert!(families.values().all(|&n| n >= 1), "{families:?}");
    assert_eq!(
        families["basu_owen::sample"],
        trisample_golden::SAMPLES.len()
    );
}

const SPHERICAL_COUNT: usize = trisample_golden::SPHERICAL_TRIANGLES.len();
const SPHERICAL_SAMPLE_COUNT: usize = trisample_golden::SPHERICAL_SAMPLES.len();

/// A fast-path line against the `f64` path's line of the same triangle and input: the
/// solid angle within `4·10^-7` relative, a direction of `sample` within
/// [`FAST_PATH_BOUND`] rad (the fast path's measured worst is `8.7·10^-7`,
/// `docs/spherical-accuracy.md`; `sample_basu_owen` against the `f64` path at the same
/// 24-bit square point), an inverse (of the fast path's own sample) within `10^-5`.
///
/// [`FAST_PATH_BOUND`]: trisample::spherical::FAST_PATH_BOUND
fn check_fast_against_precise(
    line: &str,
    family: &str,
    input: &[u32],
    fast: &[u32],
    precise: &[u32],
) {
    let (got, want) = (f32_words(fast), f32_words(precise));
    match family {
        "spherical::solid_angle" => assert!(
            (got[0] - want[0]).abs() <= 4e-7 * want[0],
            "{line}: {} vs the f64 path's {}",
            got[0],
            want[0]
        ),
        "spherical::sample" => {
            let d = [0, 1, 2].map(|i| got[i] - want[i]);
            let distance = dot(d, d).sqrt();
            assert!(
                distance <= trisample::spherical::FAST_PATH_BOUND,
                "{line}: {distance:e} rad from the f64 path's sample"
            );
        }
        "spherical::sample_basu_owen" => {
            // The fast path maps the square point's top 24 bits (the f64 path all 32,
            // which moves the golden samples by up to 8.8e-6 rad, at u = 0xffffffff near
            // a vertex: docs/spherical-accuracy.md): against the f64
            // path's map of the same 24-bit square point. The square point comes from
            // `basu_owen::sample` and `low_distortion::invert`, whose golden lines are
            // checked above against the seed loop and Heitz's fold.
            use trisample::{basu_owen, low_distortion};
            let v: [[f32; 3]; 3] =
                std::array::from_fn(|k| std::array::from_fn(|i| f32::from_bits(input[3 * k + i])));
            let square = low_distortion::invert(basu_owen::sample(input[9]));
            let top = square.map(|x| (x >> 8) as f32 / 16_777_216.0);
            let want = trisample::spherical::SphericalTriangle::new_precise(v)
                .expect("valid")
                .sample_f32(top)
                .map(f64::from);
            let d = [0, 1, 2].map(|i| got[i] - want[i]);
            let distance = dot(d, d).sqrt();
            assert!(
                distance <= trisample::spherical::FAST_PATH_BOUND,
                "{line}: {distance:e} rad from the f64 path's sample of its square point"
            );
        }
        "spherical::invert" => assert!(
            (got[0] - want[0]).abs() < 1e-5 && (got[1] - want[1]).abs() < 1e-5,
            "{line}: {got:?} vs the f64 path's {want:?}"
        ),
        other => panic!("{line}: no fast-path family {other}"),
    }
}

/// The golden mesh's areas by the Gram formula in `f64` (the library uses the cross
/// product): an independent computation, equal to about `1e-15` relative.
fn mesh_areas_f32() -> Vec<f64> {
    let p = trisample_golden::MESH_POSITIONS.map(|v| v.map(f64::from));
    trisample_golden::MESH_INDICES
        .iter()
        .map(|t| gram_area(t.map(|k| p[k as usize])))
        .collect()
}

/// The `i32` mesh's areas: `|cross|²` exactly in integers, one `sqrt` at the end.
fn mesh_areas_i32() -> Vec<f64> {
    let p = trisample_golden::MESH_POSITIONS_I32.map(|v| v.map(i128::from));
    trisample_golden::MESH_INDICES
        .iter()
        .map(|t| {
            let [a, b, c] = t.map(|k| p[k as usize]);
            let e0: [i128; 3] = std::array::from_fn(|i| a[i] - c[i]);
            let e1: [i128; 3] = std::array::from_fn(|i| b[i] - c[i]);
            let x = e0[1] * e1[2] - e0[2] * e1[1];
            let y = e0[2] * e1[0] - e0[0] * e1[2];
            let z = e0[0] * e1[1] - e0[1] * e1[0];
            let sq = num_bigint::BigInt::from(x).pow(2)
                + num_bigint::BigInt::from(y).pow(2)
                + num_bigint::BigInt::from(z).pow(2);
            0.5 * (sq.to_string().parse::<f64>().unwrap()).sqrt()
        })
        .collect()
}

fn gram_area(t: [[f64; 3]; 3]) -> f64 {
    let [a, b, c] = t;
    let e0: [f64; 3] = std::array::from_fn(|i| a[i] - c[i]);
    let e1: [f64; 3] = std::array::from_fn(|i| b[i] - c[i]);
    let d = |x: &[f64; 3], y: &[f64; 3]| (0..3).map(|i| x[i] * y[i]).sum::<f64>();
    0.5 * (d(&e0, &e0) * d(&e1, &e1) - d(&e0, &e1).powi(2))
        .max(0.0)
        .sqrt()
}

/// The recorded total area and cumulative weights against the reference areas.
fn check_mesh_table(table: &[u64], areas: &[f64]) {
    let total: f64 = areas.iter().sum();
    let recorded = f64::from_bits(table[0]);
    assert!(
        (recorded - total).abs() <= total * 1e-14,
        "{recorded} vs {total}"
    );
    let ends = &table[1..];
    assert_eq!(ends.len(), areas.len());
    assert_eq!(ends[ends.len() - 1], 1 << 63);
    let mut running = 0.0;
    for (i, (&e, a)) in ends.iter().zip(areas).enumerate() {
        running += a;
        let want = running / total * 2f64.powi(63);
        assert!(
            (e as f64 - want).abs() <= 2f64.powi(63) * 1e-14,
            "end {i}: {e} vs {want}"
        );
        if *a == 0.0 {
            assert_eq!(
                e,
                if i == 0 { 0 } else { ends[i - 1] },
                "zero-area triangle {i}"
            );
        }
    }
}

/// A mesh sample line: the triangle whose share contains `u`, the 64-bit map of the
/// offset rescaled (checked against `check_centroid`'s seed loop through the
/// `basu_owen::sample_64` family) and the point against the `f64` combination.
fn check_mesh_sample(ends: &[u64], u: u64, output: &[u32], float: bool) {
    let t = output[0] as usize;
    let start = u128::from(if t == 0 { 0 } else { ends[t - 1] }) * 2;
    let end = u128::from(ends[t]) * 2;
    assert!(
        start <= u128::from(u) && u128::from(u) < end,
        "{u:x} not in triangle {t}"
    );
    let s = (((u128::from(u) - start) << 64) / (end - start)) as u64;
    let b: Vec<u128> = output[1..7]
        .chunks(2)
        .map(|c| join(c[0], c[1]).into())
        .collect();
    check_centroid(s, [b[0], b[1], b[2]], 32);
    let tri = trisample_golden::MESH_INDICES[t];
    let w = b
        .iter()
        .map(|&x| x as f64 / 2f64.powi(64))
        .collect::<Vec<_>>();
    for k in 0..3 {
        if float {
            let v = tri.map(|i| f64::from(trisample_golden::MESH_POSITIONS[i as usize][k]));
            let want = w[0] * v[0] + w[1] * v[1] + w[2] * v[2];
            let got = f64::from(f32::from_bits(output[7 + k]));
            assert!(
                (got - want).abs() <= want.abs() * 2f64.powi(-23) + 1e-12,
                "{got} {want}"
            );
        } else {
            // Exact: Σ bᵢ·vᵢ in i128, rounded to nearest with ties up.
            let v = tri.map(|i| i128::from(trisample_golden::MESH_POSITIONS_I32[i as usize][k]));
            let sum: i128 = (0..3).map(|j| b[j] as i128 * v[j]).sum();
            let want = (sum + (1 << 63)).div_euclid(1 << 64);
            assert_eq!(i128::from(output[7 + k] as i32), want);
        }
    }
}
