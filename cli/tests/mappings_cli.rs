//! The sample tool's `map`/`invert` for the uniform, low-distortion and spherical
//! families, run as a user runs it (the example binary `cargo test` builds).

mod common;

use common::run_sample_tool as run;
use std::process::Output;
use trisample::spherical::SphericalTriangle;
use trisample::{Barycentric, low_distortion, sample_to_f32, square_root};

fn stdout(o: &Output) -> String {
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    String::from_utf8(o.stdout.clone()).unwrap()
}

/// An exact decimal in [0, 1) to raw 0.32 bits (it must be exact).
fn raw(s: &str) -> u32 {
    let frac = s.strip_prefix("0.").unwrap_or("");
    let digits = format!("{frac:0<32}");
    let n: u128 = if s == "0" { 0 } else { digits.parse().unwrap() };
    let five32 = 5u128.pow(32);
    assert_eq!(n % five32, 0, "{s} is not a 0.32 value");
    u32::try_from(n / five32).unwrap()
}

const PAIRS: &str = "0 0\n4294967295 4294967295\n123 456789\n2147483648 1\n";

#[test]
fn planar_maps_print_exact_decimals_and_invert_back() {
    for (name, sample, invert) in [
        (
            "square-root",
            square_root::sample as fn([u32; 2]) -> Barycentric,
            square_root::invert as fn(Barycentric) -> [u32; 2],
        ),
        (
            "low-distortion",
            low_distortion::sample,
            low_distortion::invert,
        ),
    ] {
        let out = stdout(&run(&["map", name], PAIRS));
        let mut points = String::new();
        for (line, input) in out.lines().zip(PAIRS.lines()) {
            let u: Vec<u32> = input.split(' ').map(|x| x.parse().unwrap()).collect();
            let b: Vec<u32> = line.split(' ').map(raw).collect();
            assert_eq!(
                b,
                sample([u[0], u[1]]).to_bits().to_vec(),
                "{name}: {input}"
            );
            points.push_str(line);
            points.push('\n');
        }
        assert_eq!(out.lines().count(), 4);
        let back = stdout(&run(&["invert", name], &points));
        for (line, input) in back.lines().zip(PAIRS.lines()) {
            let u: Vec<u32> = input.split(' ').map(|x| x.parse().unwrap()).collect();
            let expect = invert(sample([u[0], u[1]]));
            assert_eq!(line, format!("{} {}", expect[0], expect[1]), "{name}");
        }
    }
}

const TRI: &str = "1 0 0 0 2 0 0 0 3";

#[test]
fn spherical_maps_print_unit_directions_that_parse_back_exactly() {
    let t = SphericalTriangle::new([[1.0, 0.0, 0.0], [0.0, 2.0, 0.0], [0.0, 0.0, 3.0]]).unwrap();
    let out = stdout(&run(&["map", "spherical", "--tri", TRI], PAIRS));
    let mut dirs = String::new();
    for (line, input) in out.lines().zip(PAIRS.lines()) {
        let u: Vec<u32> = input.split(' ').map(|x| x.parse().unwrap()).collect();
        let w: Vec<f32> = line.split(' ').map(|x| x.parse().unwrap()).collect();
        assert_eq!(
            w,
            t.sample_f32([sample_to_f32(u[0]), sample_to_f32(u[1])])
                .to_vec()
        );
        dirs.push_str(line);
        dirs.push('\n');
    }
    let back = stdout(&run(&["invert", "spherical", "--tri", TRI], &dirs));
    assert_eq!(back.lines().count(), 4);
    let us = "0\n1\n2863311530\n4294967295\n";
    let out = stdout(&run(&["map", "spherical-basu-owen", "--tri", TRI], us));
    for (line, u) in out.lines().zip(us.lines()) {
        let w: Vec<f32> = line.split(' ').map(|x| x.parse().unwrap()).collect();
        assert_eq!(w, t.sample_basu_owen(u.parse().unwrap()).to_vec());
    }
    let back = stdout(&run(&["invert", "spherical-basu-owen", "--tri", TRI], &out));
    for (line, u) in back.lines().zip(us.lines()) {
        // The octant-like triangle is well conditioned: the top 11 digits survive.
        let (a, b): (u32, u32) = (line.parse().unwrap(), u.parse().unwrap());
        assert!((a ^ b).leading_zeros() >= 22, "{a} vs {b}");
    }
}

#[test]
fn malformed_lines_stop_with_the_line_number_and_status_1() {
    for (args, input, message) in [
        (
            &["map", "square-root"][..],
            "1 2\n3\n",
            "trisample: <stdin>: line 2: expected 2 value(s)",
        ),
        (
            &["map", "low-distortion"][..],
            "1 4294967296\n",
            "trisample: <stdin>: line 1: `4294967296` is not a sample: out of range",
        ),
        (
            &["invert", "square-root"][..],
            "0.5 0.5 0.5\n",
            "trisample: <stdin>: line 1: b0 + b1 + b2 is not exactly 1",
        ),
        (
            &["map", "spherical", "--tri", TRI][..],
            "1 x\n",
            "trisample: <stdin>: line 1: `x` is not a sample: not an integer",
        ),
        (
            &["invert", "spherical", "--tri", TRI][..],
            "0 0 0\n",
            "trisample: <stdin>: line 1: the zero vector",
        ),
        (
            &["invert", "spherical-basu-owen", "--tri", TRI][..],
            "1 NaN 0\n",
            "trisample: <stdin>: line 1: `NaN` is not finite",
        ),
    ] {
        let o = run(args, input);
        assert_eq!(o.status.code(), Some(1), "{args:?}");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.starts_with(message), "{args:?}: {err}");
    }
}

#[test]
fn bad_triangles_are_usage_errors() {
    for tri in [
        "1 0 0 0 1 0 0 0",
        "1 0 0 0 1 0 0 0 inf",
        "1 0 0 0 0 0 0 0 1",
        "a b c d e f g h i",
    ] {
        let o = run(&["map", "spherical", "--tri", tri], "0 0\n");
        assert_eq!(o.status.code(), Some(2), "{tri}");
        assert!(
            String::from_utf8_lossy(&o.stderr).starts_with("trisample: map spherical: --tri: "),
            "{tri}"
        );
        assert!(o.stdout.is_empty());
    }
}

/// `uniform`, 0.1's name for the square-root map, still works (undocumented alias) and
/// gives the same output; the usage no longer names it.
#[test]
fn uniform_is_an_undocumented_alias_of_square_root() {
    let a = run(&["map", "uniform"], PAIRS);
    let b = run(&["map", "square-root"], PAIRS);
    assert!(a.status.success() && b.status.success());
    assert_eq!(a.stdout, b.stdout);
    let help = run(&["--help"], "");
    assert!(!String::from_utf8(help.stdout).unwrap().contains("uniform"));
}
