//! `trisample mesh` as a user runs it: the line format, points in the triangle they name,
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
        assert!(String::from_utf8_lossy(&out.stderr).contains("trisample mesh --help"));
    }
    let help = run(&["--help"]);
    assert!(help.status.success());
    assert!(String::from_utf8_lossy(&help.stdout).contains("set index triangle b0 b1 b2 x y z"));
}

/// Issue 20: every malformed OBJ line is named as `FILE: line N: problem` (docs/mesh.md),
/// including the ones only `tobj` used to notice ("position parse error" with no line).
#[test]
fn every_malformed_obj_line_is_named() {
    let v = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    let cases: &[(&str, String, usize, &str)] = &[
        ("junk", "v 0 0 0 junk\n".into(), 1, "`junk`"),
        ("two-extra", "v 0 0 0\nv 0 0 0 1 2\n".into(), 2, "found 5"),
        ("four-extra", "v 0 0 0 1 2 3 4\n".into(), 1, "found 7"),
        ("w-zero", "v 0 0 0 0\n".into(), 1, "w is zero"),
        ("w-nan", "v 0 0 0 nan\n".into(), 1, "`nan`"),
        (
            "w-overflow",
            format!("{v}v 1e30 0 0 1e-30\n"),
            4,
            "not finite",
        ),
        ("colour-word", "v 0 0 0 x y z\n".into(), 1, "`x`"),
        ("coordinate-word", "v 0 0 0\nv 1 x 0\n".into(), 2, "`x`"),
        ("too-few", "v 0 0\n".into(), 1, "found 2"),
        ("none", format!("{v}v\n"), 4, "found 0"),
        ("nan", "v nan 0 0\n".into(), 1, "`nan` is not finite"),
        ("inf", "v 0 -inf 0\n".into(), 1, "`-inf` is not finite"),
        (
            "f32-overflow",
            "v 0 0 1e39\n".into(),
            1,
            "`1e39` is out of the f32 range",
        ),
        ("texcoord-word", format!("{v}vt 0 x\n"), 4, "`x`"),
        (
            "texcoord-short",
            format!("{v}vt\n"),
            4,
            "texture coordinate",
        ),
        ("normal-short", format!("{v}vn 0 1\n"), 4, "found 2"),
        ("normal-nan", format!("{v}vn 0 1 nan\n"), 4, "`nan`"),
        (
            "index-zero",
            format!("{v}f 0 1 2\n"),
            4,
            "index 0 is out of range",
        ),
        (
            "index-minus-zero",
            format!("{v}f 1 2 -0\n"),
            4,
            "index 0 is out of range",
        ),
        (
            "index-high",
            format!("{v}f 1 2 4\n"),
            4,
            "index 4 is out of range",
        ),
        (
            "index-forward",
            format!("v 0 0 0\nf 1 2 3\n{v}"),
            2,
            "index 2 is out of range",
        ),
        (
            "index-negative",
            format!("{v}f -4 -1 -2\n"),
            4,
            "index -4 is out of range",
        ),
        (
            "index-huge",
            format!("{v}f 1 2 99999999999999999999\n"),
            4,
            "out of range",
        ),
        ("index-word", format!("{v}f 1 2 x\n"), 4, "`x`"),
        ("index-float", format!("{v}f 1 2 3.0\n"), 4, "`3.0`"),
        (
            "texcoord-index",
            format!("{v}f 1/1 2/1 3/1\n"),
            4,
            "texture coordinate index 1",
        ),
        (
            "texcoord-index-high",
            format!("{v}vt 0 0\nf 1/2 2/1 3/1\n"),
            5,
            "index 2",
        ),
        (
            "normal-index",
            format!("{v}f 1//1 2//1 3//1\n"),
            4,
            "normal index 1",
        ),
        (
            "normal-index-word",
            format!("{v}vn 0 0 1\nf 1//a 2//1 3//1\n"),
            5,
            "`a`",
        ),
        (
            "four-slashes",
            format!("{v}f 1/1/1/1 2 3\n"),
            4,
            "`1/1/1/1`",
        ),
        (
            "empty-position",
            format!("{v}vt 0 0\nf /1 2 3\n"),
            5,
            "`/1`",
        ),
        (
            "short-face",
            format!("{v}f 1 2 3\nf 1 2\n"),
            5,
            "at least 3 vertices, found 2",
        ),
        ("line-word", format!("{v}l 1 a\n"), 4, "`a`"),
        ("usemtl-empty", format!("{v}usemtl\n"), 4, "material name"),
        (
            "colour-mix",
            "v 0 0 0 1 1 1\nv 1 0 0\nv 0 1 0\nf 1 2 3\n".into(),
            2,
            "colours",
        ),
        (
            "later-line",
            format!("{v}f 1 2 3\n# fine\n\nv 0 0 0 junk\nf 1 2 3\n"),
            7,
            "`junk`",
        ),
    ];
    for (name, text, line, detail) in cases {
        let path = write_obj(&format!("{name}.obj"), text);
        let path = path.to_str().unwrap();
        let out = run(&["--obj", path, "--count", "4"]);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{name}: {err}");
        assert!(
            err.starts_with(&format!("trisample: {path}: line {line}: ")),
            "{name}: want line {line}: {err}"
        );
        assert!(err.contains(detail), "{name}: want `{detail}`: {err}");
        assert_eq!(err.lines().count(), 1, "{name}: one line: {err}");
        assert!(out.stdout.is_empty(), "{name}");
    }
    // Still accepted: w, colours, texture coordinates and normals, relative indices,
    // line elements (not faces: they add no triangle), CRLF line ends.
    let fine = [
        "v 0 0 0 1\r\nv 2 0 0 2\nv 0 1 0 0.5\nvt 0 0\nvt 1 0 0\nvn 0 0 1\n\
         l 1 2 3\nf 1/1/1 2/2/1 -1/-1/-1\nf -3//1 -2//1 -1//1\nusemtl x\nmtllib none.mtl\n",
        "v 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 0 2 0 0 0 1\nl 1 2 3\nf 1 2 3\nf 3 2 1\n",
    ];
    for (k, text) in fine.iter().enumerate() {
        let path = write_obj(&format!("fine{k}.obj"), text);
        let out = run(&["--obj", path.to_str().unwrap(), "--count", "8"]);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let text = String::from_utf8(out.stdout).unwrap();
        assert_eq!(text.lines().count(), 8);
        // Two triangles, of equal area: the `l` line adds none.
        for t in ["0", "1"] {
            let n = text
                .lines()
                .filter(|l| l.split(' ').nth(2) == Some(t))
                .count();
            assert_eq!(n, 4, "triangle {t}: {text}");
        }
        // w divides: x y z stay inside the triangle (0,0,0) (1,0,0) (0,2,0).
        for l in text.lines() {
            let f: Vec<f64> = l.split(' ').skip(6).map(|x| x.parse().unwrap()).collect();
            assert!(
                f[0] >= 0.0 && f[1] >= 0.0 && 2.0 * f[0] + f[1] <= 2.0 + 1e-6,
                "{l}"
            );
        }
    }
}

/// The lines the library gives for `UNEVEN`: `Mesh::sample` on the documented samples,
/// or `Mesh::sample_exact` into a buffer of all the points. The CLI streams its points
/// without such a buffer (issue 20) and must print the same.
fn library_lines(n: u64, sets: u32, seed: u64, kind: &str) -> String {
    use std::fmt::Write as _;
    use trisample::generators::radical_inverse::van_der_corput_base4;
    use trisample::generators::random::Pcg32;
    use trisample::generators::scramble::{cranley_patterson, owen_base4};
    use trisample::mesh::{self, Mesh, MeshSample};
    let positions: Vec<[f32; 3]> = positions().iter().map(|p| p.map(|x| x as f32)).collect();
    let indices: Vec<[u32; 3]> = TRIANGLES.iter().map(|t| t.map(|k| k as u32)).collect();
    let mut table = vec![0u64; mesh::table_len(indices.len())];
    let m = Mesh::new(&positions, &indices, &mut table).unwrap();
    let mut text = String::new();
    for set in 0..sets {
        let mut rng = Pcg32::new(seed, u64::from(set));
        let points: Vec<_> = if kind == "--exact" {
            let shift = (u64::from(rng.next_u32()) << 32) | u64::from(rng.next_u32());
            let mut counts = vec![0u64; indices.len()];
            let mut out = vec![MeshSample::default(); n as usize];
            m.sample_exact(n, shift, &mut counts, &mut out).unwrap();
            out
        } else {
            let parameter = rng.next_u32();
            (0..n)
                .map(|i| {
                    let v = van_der_corput_base4(i as u32);
                    let high = match kind {
                        "--random" => rng.next_u32(),
                        "--owen4" => owen_base4(v, parameter),
                        _ => cranley_patterson(v, parameter),
                    };
                    m.sample((u64::from(high) << 32) | u64::from(rng.next_u32()))
                })
                .collect()
        };
        for (i, s) in points.iter().enumerate() {
            let b = s.barycentric.to_f64();
            let p = s.point;
            writeln!(
                text,
                "{set} {i} {} {} {} {} {} {} {}",
                s.triangle, b[0], b[1], b[2], p[0], p[1], p[2]
            )
            .unwrap();
        }
    }
    text
}

#[test]
fn streamed_points_equal_the_librarys() {
    let path = write_obj("library.obj", UNEVEN);
    let path = path.to_str().unwrap();
    for kind in ["", "--owen4", "--random", "--exact"] {
        for n in [1u64, 7, 1000, 70_000] {
            let (count, sets) = (n.to_string(), if n > 1000 { 1 } else { 3 });
            let sets_text = sets.to_string();
            let mut args = vec!["--obj", path, "--count", &count, "--sets", &sets_text];
            args.extend(["--seed", "12345"]);
            if !kind.is_empty() {
                args.push(kind);
            }
            let out = run(&args);
            assert!(out.status.success(), "{kind} {n}");
            let got = String::from_utf8(out.stdout).unwrap();
            assert!(
                got == library_lines(n, sets, 12345, kind),
                "{kind} {n}: differs"
            );
        }
    }
}
