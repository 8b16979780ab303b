//! `sample mesh` as a user runs it: the line format, points in the triangle they name,
//! each triangle's share of a set within one (against plain `f64` areas), one
//! randomization per set, `--random`, `--exact`, and a message and exit status for every
//! bad file.
// Index loops over vertices and triangles mirror the formulas they check.
#![allow(clippy::needless_range_loop)]

mod common;

use common::sample_tool;
use std::path::PathBuf;
use std::process::{Command, Output};

fn write_obj(name: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("trisample-mesh-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

fn run(args: &[&str]) -> Output {
    Command::new(sample_tool())
        .arg("mesh")
        .args(args)
        .output()
        .expect("the sample example is built by `cargo test`")
}

/// An uneven mesh: a unit square split 1:3 by an off-centre diagonal point, a sliver,
/// a degenerate face and a quad (two triangles), with two objects.
const UNEVEN: &str = "\
# test mesh
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
v 0.25 0 0
v 3 0 1
v 3 0.05 1
v 3 1 1
vt 0 0
o first
f 1 5 4
f 5 2 3 4
o second
f 2 6 7
f 1 1 2
f 6/1 8/1 7/1
";

fn positions() -> Vec<[f64; 3]> {
    UNEVEN
        .lines()
        .filter_map(|l| l.strip_prefix("v "))
        .map(|l| {
            let v: Vec<f64> = l.split(' ').map(|x| x.parse().unwrap()).collect();
            [v[0], v[1], v[2]]
        })
        .collect()
}

/// The triangles in file order, the quad fanned from its first vertex.
const TRIANGLES: [[usize; 3]; 6] = [
    [0, 4, 3],
    [4, 1, 2],
    [4, 2, 3],
    [1, 5, 6],
    [0, 0, 1],
    [5, 7, 6],
];

fn area(t: [usize; 3]) -> f64 {
    let p = positions();
    let [a, b, c] = t.map(|k| p[k]);
    let e0: Vec<f64> = (0..3).map(|i| a[i] - c[i]).collect();
    let e1: Vec<f64> = (0..3).map(|i| b[i] - c[i]).collect();
    let x = e0[1] * e1[2] - e0[2] * e1[1];
    let y = e0[2] * e1[0] - e0[0] * e1[2];
    let z = e0[0] * e1[1] - e0[1] * e1[0];
    0.5 * (x * x + y * y + z * z).sqrt()
}

struct Point {
    set: u32,
    index: u64,
    triangle: usize,
    b: [f64; 3],
    p: [f64; 3],
}

fn points(args: &[&str]) -> Vec<Point> {
    let out = run(args);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout)
        .unwrap()
        .lines()
        .map(|l| {
            let f: Vec<&str> = l.split(' ').collect();
            assert_eq!(f.len(), 9, "{l}");
            let x = |i: usize| f[i].parse::<f64>().unwrap();
            Point {
                set: f[0].parse().unwrap(),
                index: f[1].parse().unwrap(),
                triangle: f[2].parse().unwrap(),
                b: [x(3), x(4), x(5)],
                p: [x(6), x(7), x(8)],
            }
        })
        .collect()
}

fn check_points(pts: &[Point]) {
    let pos = positions();
    for q in pts {
        let t = TRIANGLES[q.triangle];
        assert!(q.b.iter().all(|&b| (0.0..=1.0).contains(&b)));
        assert!((q.b.iter().sum::<f64>() - 1.0).abs() < 1e-12);
        for k in 0..3 {
            let want: f64 = (0..3).map(|j| q.b[j] * pos[t[j]][k]).sum();
            assert!((q.p[k] - want).abs() < 1e-6, "{:?} vs {want}", q.p);
        }
    }
}

#[test]
fn each_set_gives_every_triangle_its_share_within_one() {
    let path = write_obj("uneven.obj", UNEVEN);
    let path = path.to_str().unwrap();
    let areas: Vec<f64> = TRIANGLES.iter().map(|&t| area(t)).collect();
    let total: f64 = areas.iter().sum();
    for extra in [&[][..], &["--owen4"][..], &["--exact"][..]] {
        let mut args = vec![
            "--obj", path, "--count", "256", "--sets", "3", "--seed", "9",
        ];
        args.extend_from_slice(extra);
        let pts = points(&args);
        assert_eq!(pts.len(), 3 * 256);
        check_points(&pts);
        for set in 0..3 {
            let mut counts = [0u32; 6];
            for (i, q) in pts.iter().filter(|q| q.set == set).enumerate() {
                assert_eq!(q.index, i as u64);
                counts[q.triangle] += 1;
            }
            for t in 0..6 {
                let want = 256.0 * areas[t] / total;
                // Owen keeps one point per cell, not an equal spacing: within two.
                let slack = if extra == ["--owen4"] { 2.0 } else { 1.0 };
                assert!((f64::from(counts[t]) - want).abs() < slack, "{extra:?} {t}");
            }
            assert_eq!(counts[4], 0, "the degenerate face is never chosen");
        }
        // Sets differ.
        let first: Vec<[f64; 3]> = pts.iter().filter(|q| q.set == 0).map(|q| q.p).collect();
        let second: Vec<[f64; 3]> = pts.iter().filter(|q| q.set == 1).map(|q| q.p).collect();
        assert_ne!(first, second);
    }
}

#[test]
fn random_points_are_area_weighted_and_reproducible() {
    let path = write_obj("uneven-random.obj", UNEVEN);
    let path = path.to_str().unwrap();
    let args = ["--obj", path, "--count", "20000", "--random", "--seed", "3"];
    let pts = points(&args);
    check_points(&pts);
    let areas: Vec<f64> = TRIANGLES.iter().map(|&t| area(t)).collect();
    let total: f64 = areas.iter().sum();
    for t in 0..6 {
        let c = pts.iter().filter(|q| q.triangle == t).count() as f64;
        let p = areas[t] / total;
        let sd = (20000.0 * p * (1.0 - p)).sqrt();
        assert!((c - 20000.0 * p).abs() <= 5.0 * sd + 1.0, "{t}: {c}");
    }
    assert_eq!(run(&args).stdout, run(&args).stdout);
}

#[test]
fn every_bad_file_is_named_with_its_problem() {
    let cases = [
        (
            "letters.obj",
            "v 0 0 0\nv 1 x 0\n",
            "line 2: vertex coordinate `x` is not a number",
        ),
        (
            "short.obj",
            "v 0 0\n",
            "line 1: a vertex needs 3 coordinates, found 2",
        ),
        (
            "nan.obj",
            "v 0 0 0\nv nan 0 0\n",
            "line 2: vertex coordinate `nan` is not finite",
        ),
        (
            "range.obj",
            "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n",
            "line 4: face vertex index 4 is out of range",
        ),
        (
            "zero.obj",
            "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n",
            "line 4: face vertex index 0 is out of range",
        ),
        (
            "two.obj",
            "v 0 0 0\nv 1 0 0\nf 1 2\n",
            "line 3: a face needs at least 3 vertices",
        ),
        (
            "word.obj",
            "v 0 0 0\nf a b c\n",
            "line 2: face vertex `a` does not start with an integer",
        ),
        ("empty.obj", "# nothing\n", "the mesh has no triangles"),
        (
            "flat.obj",
            "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n",
            "the mesh has zero total area",
        ),
    ];
    for (name, text, message) in cases {
        let path = write_obj(name, text);
        let out = run(&["--obj", path.to_str().unwrap(), "--count", "4"]);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{name}: {err}");
        assert!(err.contains(message), "{name}: {err}");
        assert!(!err.contains("panicked"), "{name}: {err}");
        assert!(out.stdout.is_empty());
    }
    let binary = write_obj("binary.obj", "v 0 0 0\n\u{0}\u{1}");
    let out = run(&["--obj", binary.to_str().unwrap(), "--count", "4"]);
    assert_eq!(out.status.code(), Some(1));
    let missing = run(&["--obj", "/nonexistent/x.obj", "--count", "4"]);
    assert_eq!(missing.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&missing.stderr).contains("cannot read"));
    for args in [
        &["--count", "4"][..],
        &["--obj", "x.obj"],
        &["--obj"],
        &["--bogus"],
        &["--obj", "x", "--count", "4", "--owen4", "--random"],
    ] {
        let out = run(args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        assert!(String::from_utf8_lossy(&out.stderr).contains("sample mesh --help"));
    }
    let help = run(&["--help"]);
    assert!(help.status.success());
    assert!(String::from_utf8_lossy(&help.stdout).contains("set index triangle b0 b1 b2 x y z"));
}
