//! The Rust crate's runner of the contract suite (`tests/contract/README.md`): every case
//! of `tests/contract/cases.txt` whose arguments the crate's types can hold, with the
//! outcome the table gives. The expected values come from `check_cases.py`'s independent
//! references, never from this crate.
//!
//! A `LengthError`'s fields are checked as the table gives them (`error length needed N
//! given M`), and an erroring batch must leave its output as it was.

use trisample::BasuOwen;
use trisample::generators::pmj::{self, PmjError, Variant};
use trisample::generators::radical_inverse::VanDerCorput4;
use trisample::generators::sobol::Sobol02;
use trisample::generators::{GeneratorError, Sequence};
use trisample::light_choice::{Choice, LightGeometry, TwoDimensionalSamples};
use trisample::light_sampling::{Strategy, TriangleLightSampler, bilinear_pdf};
use trisample::spherical::{SphericalTriangle, SphericalTriangleError};
use trisample::{Barycentric, FixedTriangle, Triangle, TriangleError, basu_owen};

/// What a call gave, in the table's terms.
#[derive(Debug, PartialEq)]
enum Outcome {
    Error(&'static str),
    Words(Vec<u32>),
    Value(f64),
    Count(usize),
    Choice(&'static str),
    /// `error length needed N given M`: a `LengthError`'s two fields.
    Length {
        needed: usize,
        given: usize,
    },
}

/// The case cannot be expressed with the crate's argument types (the type system is the
/// check): `-1`, `1.9` or `abc` for a `u32`, two words for a `[u32; 3]`.
struct NotApplicable;

fn u32s(args: &[&str]) -> Result<Vec<u32>, NotApplicable> {
    args.iter()
        .map(|t| t.parse().map_err(|_| NotApplicable))
        .collect()
}

fn i32s(args: &[&str]) -> Result<Vec<i32>, NotApplicable> {
    args.iter()
        .map(|t| t.parse().map_err(|_| NotApplicable))
        .collect()
}

fn f32s(args: &[&str]) -> Result<Vec<f32>, NotApplicable> {
    args.iter()
        .map(|t| t.parse().map_err(|_| NotApplicable))
        .collect()
}

fn one<T: Copy>(v: &[T]) -> Result<T, NotApplicable> {
    match v {
        [x] => Ok(*x),
        _ => Err(NotApplicable),
    }
}

fn vertices<T: Copy>(v: &[T]) -> [[T; 3]; 3] {
    core::array::from_fn(|k| core::array::from_fn(|i| v[3 * k + i]))
}

fn count(arg: &[&str]) -> Result<usize, NotApplicable> {
    one(&arg
        .iter()
        .map(|t| t.parse::<usize>().map_err(|_| NotApplicable))
        .collect::<Result<Vec<_>, _>>()?)
}

/// Two lengths (`n m`, `sets given`).
fn two_lengths(args: &[&str]) -> Result<[usize; 2], NotApplicable> {
    let v = args
        .iter()
        .map(|t| t.parse::<usize>().map_err(|_| NotApplicable))
        .collect::<Result<Vec<_>, _>>()?;
    <[usize; 2]>::try_from(v).map_err(|_| NotApplicable)
}

/// The `n` samples of the slice ops: any values do, here `k · 2654435769 mod 2^32`.
fn weyl_samples(n: usize) -> Vec<u32> {
    (0..n)
        .map(|k| (k as u32).wrapping_mul(2_654_435_769))
        .collect()
}

/// A batch's outcome: `count n` with every output checked by `good`, or the error's
/// fields with nothing written (`untouched`).
fn batch_outcome(
    result: Result<(), trisample::LengthError>,
    n: usize,
    good: bool,
    untouched: bool,
) -> Outcome {
    match result {
        Ok(()) if good => Outcome::Count(n),
        Ok(()) => Outcome::Error("wrong outputs"),
        Err(_) if !untouched => Outcome::Error("an error, but something was written"),
        Err(e) => Outcome::Length {
            needed: e.needed,
            given: e.given,
        },
    }
}

fn generator_kind(e: GeneratorError) -> &'static str {
    match e {
        GeneratorError::IndexOverflow => "index_overflow",
        GeneratorError::Length(_) => "length",
        GeneratorError::Ended { .. } => "ended",
        _ => "undocumented",
    }
}

fn run(op: &str, args: &[&str]) -> Result<Outcome, NotApplicable> {
    Ok(match op {
        "basu_owen_sample" => {
            Outcome::Words(basu_owen::sample(one(&u32s(args)?)?).to_bits().to_vec())
        }
        "basu_owen_invert" => {
            let &[b0, b1, b2] = u32s(args)?.as_slice() else {
                return Err(NotApplicable);
            };
            match Barycentric::from_bits(b0, b1, b2) {
                Some(b) => Outcome::Words(vec![basu_owen::invert(b)]),
                None => Outcome::Error("not_a_point"),
            }
        }
        "triangle_area" => match Triangle::new(vertices(&f32s(args)?)) {
            Ok(t) => Outcome::Value(t.area().into()),
            Err(TriangleError::NonFinite) => Outcome::Error("non_finite"),
            Err(_) => Outcome::Error("undocumented"),
        },
        "triangle_roundtrip" => {
            let v = f32s(&args[..9])?;
            let u = one(&u32s(&args[9..])?)?;
            match Triangle::new(vertices(&v)) {
                Ok(t) => Outcome::Words(vec![t.invert::<BasuOwen>(t.sample::<BasuOwen>(u))]),
                Err(TriangleError::NonFinite) => Outcome::Error("non_finite"),
                Err(_) => Outcome::Error("undocumented"),
            }
        }
        "fixed_triangle_area" => Outcome::Value(FixedTriangle::new(vertices(&i32s(args)?)).area()),
        "spherical_solid_angle" => {
            let [a, b, c] = vertices(&f32s(args)?);
            match SphericalTriangle::new([a, b, c]) {
                Ok(t) => Outcome::Value(t.solid_angle().into()),
                Err(SphericalTriangleError::NonFinite) => Outcome::Error("non_finite"),
                Err(SphericalTriangleError::ZeroLength) => Outcome::Error("zero_length"),
                Err(_) => Outcome::Error("undocumented"),
            }
        }
        "van_der_corput4" => {
            let mut out = vec![0; count(args)?];
            match VanDerCorput4::new().points_from(0, &mut out) {
                Ok(()) => Outcome::Count(out.len()),
                Err(e) => Outcome::Error(generator_kind(e)),
            }
        }
        "sobol02" => {
            let mut out = vec![[0; 2]; count(args)?];
            match Sobol02::new().points_from(0, &mut out) {
                Ok(()) => Outcome::Count(out.len()),
                Err(e) => Outcome::Error(generator_kind(e)),
            }
        }
        "pmj02" => {
            let n = count(args)?;
            // A huge count would allocate before the crate can refuse it: the crate's
            // check comes first, with an empty output of the asked-for length unneeded.
            let mut out = vec![[0; 2]; n.min(1 << 17)];
            let mut scratch = vec![0; pmj::scratch_words(n, Variant::Pmj02)];
            if out.len() != n {
                return Ok(Outcome::Error("unsupported_count"));
            }
            match pmj::points_into(&mut out, &mut scratch, Variant::Pmj02, 0) {
                Ok(()) => Outcome::Count(n),
                Err(PmjError::UnsupportedCount(_)) => Outcome::Error("unsupported_count"),
                Err(PmjError::Length(_)) => Outcome::Error("scratch_too_small"),
                Err(_) => Outcome::Error("no_valid_stratum"),
            }
        }
        "light_choice" => {
            let (nums, source) = args.split_at(15);
            let v = f32s(nums)?;
            let samples = match source {
                ["fresh"] => TwoDimensionalSamples::FreshNets,
                ["pbrt"] => TwoDimensionalSamples::PbrtStyle,
                _ => return Err(NotApplicable),
            };
            let Ok(light) = Triangle::new(vertices(&v[..9])) else {
                return Ok(Outcome::Error("non_finite"));
            };
            let point = [v[9], v[10], v[11]];
            let normal = [v[12], v[13], v[14]];
            let choice = LightGeometry::new(&light, point, normal).choose(samples);
            Outcome::Choice(match choice {
                Choice::BasuOwen => "basu-owen",
                Choice::SquareRoot => "square-root",
                _ => "undocumented",
            })
        }
        "bilinear_pdf" => {
            let &[x, y, w0, w1, w2, w3] = f32s(args)?.as_slice() else {
                return Err(NotApplicable);
            };
            Outcome::Value(bilinear_pdf([x, y], [w0, w1, w2, w3]).into())
        }
        "light_strategy" => {
            let s = match light_sampler(&f32s(args)?)? {
                Ok(s) => s,
                Err(refused) => return Ok(refused),
            };
            Outcome::Choice(match s.strategy() {
                Strategy::Area => "area",
                Strategy::Spherical => "spherical",
                Strategy::None => "none",
                _ => "undocumented",
            })
        }
        "light_pdf" => {
            let v = f32s(args)?;
            let (Some(scene), Some(&[dx, dy, dz])) = (v.get(..15), v.get(15..)) else {
                return Err(NotApplicable);
            };
            match light_sampler(scene)? {
                Ok(s) => Outcome::Value(s.pdf([dx, dy, dz]).into()),
                Err(refused) => refused,
            }
        }
        "basu_owen_sample_slice" => {
            use trisample::Mapping;
            let [n, m] = two_lengths(args)?;
            let u = weyl_samples(n);
            let filler = basu_owen::sample(0xa5a5_a5a5);
            let mut out = vec![filler; m];
            let r = BasuOwen::sample_slice(&u, &mut out);
            let good = out.iter().zip(&u).all(|(p, &u)| *p == basu_owen::sample(u));
            batch_outcome(r, n, good, out.iter().all(|p| *p == filler))
        }
        "basu_owen_invert_slice" => {
            use trisample::Mapping;
            let [n, m] = two_lengths(args)?;
            let u = weyl_samples(n);
            let points: Vec<Barycentric> = u.iter().map(|&u| basu_owen::sample(u)).collect();
            let mut out = vec![0xa5a5_a5a5; m];
            let r = BasuOwen::invert_slice(&points, &mut out);
            let good = out == u;
            batch_outcome(r, n, good, out.iter().all(|&w| w == 0xa5a5_a5a5))
        }
        "pmj02bn_tables" => {
            use trisample::generators::pmj02bn_sampler::Pmj02BnSampler;
            // The tables' values do not matter to `new`'s length check.
            let [sets, given] = two_lengths(args)?;
            let tables = vec![[0u32; 2]; given];
            match Pmj02BnSampler::new(&tables, sets, 0) {
                Ok(s) => Outcome::Count(s.set_len()),
                Err(GeneratorError::Length(e)) => Outcome::Length {
                    needed: e.needed,
                    given: e.given,
                },
                Err(e) => Outcome::Error(generator_kind(e)),
            }
        }
        other => panic!("cases.txt: unknown op {other}"),
    })
}

/// The sampler of a light (9 floats), a receiver (3) and its normal (3); the light's
/// `Triangle::new` error as the outcome when a vertex is not finite.
fn light_sampler(v: &[f32]) -> Result<Result<TriangleLightSampler, Outcome>, NotApplicable> {
    if v.len() != 15 {
        return Err(NotApplicable);
    }
    let Ok(light) = Triangle::new(vertices(&v[..9])) else {
        return Ok(Err(Outcome::Error("non_finite")));
    };
    Ok(Ok(TriangleLightSampler::new(
        &light,
        [v[9], v[10], v[11]],
        [v[12], v[13], v[14]],
    )))
}

fn expected(expect: &str) -> (Outcome, f64) {
    let t: Vec<&str> = expect.split_whitespace().collect();
    let kind = |k: &str| -> &'static str { Box::leak(k.to_owned().into_boxed_str()) };
    match t.as_slice() {
        ["error", "length", "needed", n, "given", m] => (
            Outcome::Length {
                needed: n.parse().unwrap(),
                given: m.parse().unwrap(),
            },
            0.0,
        ),
        ["error", k] => (Outcome::Error(kind(k)), 0.0),
        ["words", w @ ..] => (
            Outcome::Words(w.iter().map(|x| x.parse().unwrap()).collect()),
            0.0,
        ),
        ["value", v, "rel", r] => (Outcome::Value(v.parse().unwrap()), r.parse().unwrap()),
        ["count", n] => (Outcome::Count(n.parse().unwrap()), 0.0),
        ["choice", c] => (Outcome::Choice(kind(c)), 0.0),
        _ => panic!("cases.txt: bad expectation {expect:?}"),
    }
}

#[test]
fn every_case_the_crate_can_express_gives_the_tabled_outcome() {
    let table = include_str!("contract/cases.txt");
    let (mut applied, mut not_applicable, mut failures) = (0, 0, Vec::new());
    let mut ops_run = std::collections::BTreeSet::new();
    for line in table.lines().map(str::trim) {
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let f: Vec<&str> = line.split('|').map(str::trim).collect();
        let [id, op, args, expect] = f[..] else {
            panic!("cases.txt: not four fields: {line}");
        };
        let args: Vec<&str> = args.split_whitespace().collect();
        let Ok(got) = run(op, &args) else {
            not_applicable += 1;
            continue;
        };
        applied += 1;
        ops_run.insert(op);
        let (want, rel) = expected(expect);
        let ok = match (&got, &want) {
            (Outcome::Value(g), Outcome::Value(w)) => {
                if w.is_infinite() || *w == 0.0 || rel == 0.0 {
                    g == w
                } else {
                    (g - w).abs() <= rel * w.abs()
                }
            }
            _ => got == want,
        };
        if !ok {
            failures.push(format!("{id}: expected {expect}, got {got:?}"));
        }
    }
    assert!(
        failures.is_empty(),
        "contract failures:\n{}",
        failures.join("\n")
    );
    // Every op of the table has a Rust form: the suite cannot pass by skipping.
    assert_eq!(ops_run.len(), 16, "ops run: {ops_run:?}");
    assert!(
        applied >= 114,
        "only {applied} cases applied ({not_applicable} not applicable)"
    );
    println!("contract: {applied} applied, {not_applicable} not applicable (types)");
}
