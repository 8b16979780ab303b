//! `trisample points` as a user runs it: line format, values checked against independent
//! references, one randomization per set, and errors.

mod common;

use common::{level_cell, sample_tool, van_der_corput_base4_plain};
use std::collections::HashSet;
use std::process::{Command, Output};
use trisample::basu_owen;

fn run(args: &[&str]) -> Output {
    Command::new(sample_tool())
        .arg("points")
        .args(args)
        .output()
        .expect("the sample example is built by `cargo test`")
}

/// The lines of a successful run, split into fields.
fn lines(args: &[&str]) -> Vec<Vec<String>> {
    let out = run(args);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout)
        .unwrap()
        .lines()
        .map(|l| l.split(' ').map(str::to_string).collect())
        .collect()
}

fn u32s(fields: &[String]) -> Vec<u32> {
    fields.iter().map(|f| f.parse().unwrap()).collect()
}

#[cfg_attr(miri, ignore = "spawns a process")]
#[test]
fn vdc4_prints_the_base4_radical_inverse_with_set_and_index() {
    let rows = lines(&["vdc4", "--count", "64"]);
    assert_eq!(rows.len(), 64);
    for (i, row) in rows.iter().enumerate() {
        assert_eq!(row.len(), 3);
        assert_eq!(
            u32s(row),
            [0, i as u32, van_der_corput_base4_plain(i as u32)]
        );
    }
    // vdc2 is the bit reversal.
    let rows = lines(&["vdc2", "--count", "5"]);
    for (i, row) in rows.iter().enumerate() {
        assert_eq!(u32s(row)[2], (i as u32).reverse_bits());
    }
}

#[cfg_attr(miri, ignore = "spawns a process")]
#[test]
fn each_set_gets_its_own_scramble_and_keeps_the_sub_triangle_counts() {
    for flag in ["--cp", "--xor", "--owen2", "--owen4"] {
        let rows = lines(&["vdc4", "--count", "256", "--sets", "3", "--seed", "9", flag]);
        assert_eq!(rows.len(), 3 * 256);
        let mut sets: Vec<Vec<u32>> = vec![Vec::new(); 3];
        for row in &rows {
            let v = u32s(row);
            assert_eq!(v[1] as usize, sets[v[0] as usize].len(), "indices in order");
            sets[v[0] as usize].push(v[2]);
        }
        for set in &sets {
            let cells: HashSet<_> = set
                .iter()
                .map(|&u| level_cell(basu_owen::sample(u).to_bits(), 4))
                .collect();
            assert_eq!(cells.len(), 256, "{flag}");
        }
        assert_ne!(sets[0], sets[1], "{flag}");
        assert_ne!(sets[1], sets[2], "{flag}");
        // The same seed reproduces; another seed differs.
        assert_eq!(
            rows,
            lines(&["vdc4", "--count", "256", "--sets", "3", "--seed", "9", flag])
        );
        assert_ne!(
            rows,
            lines(&[
                "vdc4", "--count", "256", "--sets", "3", "--seed", "10", flag
            ])
        );
    }
}

#[cfg_attr(miri, ignore = "spawns a process")]
#[test]
fn pixel_offsets_come_from_the_blue_noise_tile() {
    use trisample::generators::blue_noise::blue_noise_offset;
    let rows = lines(&["vdc4", "--count", "16", "--sets", "2", "--pixel", "3,5"]);
    for row in &rows {
        let v = u32s(row);
        // One constant offset per set: set k reads tile dimension k.
        let expected = van_der_corput_base4_plain(v[1]).wrapping_add(blue_noise_offset(3, 5, v[0]));
        assert_eq!(v[2], expected, "{row:?}");
    }
    // The tile wraps every 64 pixels; another pixel gives another offset.
    assert_eq!(
        rows,
        lines(&["vdc4", "--count", "16", "--sets", "2", "--pixel", "67,69"])
    );
    assert_ne!(
        rows,
        lines(&["vdc4", "--count", "16", "--sets", "2", "--pixel", "4,5"])
    );
    // 2-D: set k reads dimensions 2k and 2k + 1.
    let rows = lines(&["sobol", "--count", "4", "--sets", "2", "--pixel", "3,5"]);
    for row in &rows {
        let v = u32s(row);
        let [x, y] = trisample::generators::sobol::sobol02(v[1]);
        assert_eq!(v[2], x.wrapping_add(blue_noise_offset(3, 5, 2 * v[0])));
        assert_eq!(v[3], y.wrapping_add(blue_noise_offset(3, 5, 2 * v[0] + 1)));
    }
}

/// One point in every elementary interval 2^-i x 2^-j with i + j = m.
fn is_02_net(points: &[[u32; 2]], m: u32) -> bool {
    (0..=m).all(|i| {
        let j = m - i;
        let cells: HashSet<(u32, u32)> = points
            .iter()
            .map(|&[x, y]| {
                (
                    if i == 0 { 0 } else { x >> (32 - i) },
                    if j == 0 { 0 } else { y >> (32 - j) },
                )
            })
            .collect();
        cells.len() == points.len()
    })
}

#[cfg_attr(miri, ignore = "spawns a process")]
#[test]
fn two_d_generators_print_nets() {
    for args in [
        &["sobol", "--count", "256"][..],
        &["sobol", "--count", "256", "--owen2", "--sets", "2"],
        &["pmj02", "--count", "256", "--sets", "2"],
        &["pmj02bn", "--count", "256", "--xor"],
    ] {
        let rows = lines(args);
        for set in 0..2u32 {
            let pts: Vec<[u32; 2]> = rows
                .iter()
                .map(|r| u32s(r))
                .filter(|v| v[0] == set)
                .map(|v| [v[2], v[3]])
                .collect();
            if !pts.is_empty() {
                assert_eq!(pts.len(), 256);
                assert!(is_02_net(&pts, 8), "{args:?}, set {set}");
            }
        }
    }
    // Plain Sobol' starts 0, 1/2, then (1/4, 3/4).
    let rows = lines(&["sobol", "--count", "3"]);
    assert_eq!(u32s(&rows[2]), [0, 2, 1 << 30, 3 << 30]);
}

#[cfg_attr(miri, ignore = "spawns a process")]
#[test]
fn lattice_prints_n_points_whose_coordinates_sum_to_exactly_one() {
    let rows = lines(&["lattice", "--count", "100"]);
    assert_eq!(rows.len(), 100);
    for (i, row) in rows.iter().enumerate() {
        assert_eq!(row[0], "0");
        assert_eq!(row[1], i.to_string());
        // Exact decimals with at most 32 digits: add them as integers over 10^32.
        let sum: u128 = row[2..]
            .iter()
            .map(|d| {
                let frac = d.strip_prefix("0.").unwrap();
                assert!(!frac.is_empty() && frac.len() <= 32);
                frac.parse::<u128>().unwrap() * 10u128.pow(32 - frac.len() as u32)
            })
            .sum();
        assert_eq!(sum, 10u128.pow(32));
    }
}

#[cfg_attr(miri, ignore = "spawns a process")]
#[test]
fn baselines_print_what_was_asked() {
    let rows = lines(&["stratified", "--count", "10", "--sets", "2"]);
    assert_eq!(rows.len(), 20);
    for row in &rows {
        let v = u32s(row);
        // One sample per stratum [⌊i·2^32/10⌋, ⌊(i+1)·2^32/10⌋).
        let (u, i) = (u64::from(v[2]), u64::from(v[1]));
        assert!((i << 32) / 10 <= u && u < ((i + 1) << 32) / 10, "{row:?}");
    }
    let rows = lines(&["random", "--count", "1000"]);
    let mean = rows.iter().map(|r| f64::from(u32s(r)[2])).sum::<f64>() / 1000.0 / 2f64.powi(32);
    assert!((mean - 0.5).abs() < 0.05, "{mean}");
    let rows = lines(&["stratified2d", "--count", "9"]);
    let stratum = |i: u64| ((i << 32) / 3, ((i + 1) << 32) / 3);
    for (k, row) in rows.iter().enumerate() {
        let v = u32s(row);
        let (x, y) = (stratum(k as u64 % 3), stratum(k as u64 / 3));
        assert!(x.0 <= u64::from(v[2]) && u64::from(v[2]) < x.1, "{row:?}");
        assert!(y.0 <= u64::from(v[3]) && u64::from(v[3]) < y.1, "{row:?}");
    }
    assert_eq!(lines(&["random2d", "--count", "4"]).len(), 4);
}

#[cfg_attr(miri, ignore = "spawns a process")]
#[test]
fn bad_arguments_are_explained_with_a_nonzero_exit() {
    for (args, needle) in [
        (&["vdc4"][..], "--count N is required"),
        (&["vdc4", "--count", "x"], "`x` is not a valid --count"),
        (&["pmj02", "--count", "0"], "power of two"),
        (&["vdc4", "--count", "4", "--sets", "0"], "at least 1"),
        (&["nope", "--count", "4"], "unknown generator"),
        (&["vdc4", "--count", "4", "--frob"], "unknown option"),
        (
            &["vdc4", "--count", "4", "--xor", "--owen2"],
            "one randomization",
        ),
        (&["pmj02", "--count", "12"], "power of two"),
        (&["stratified2d", "--count", "8"], "square"),
        (&["lattice", "--count", "4", "--owen4"], "only --count"),
        (&["vdc4", "--count", "4", "--pixel", "1"], "X,Y"),
        (
            &["vdc4", "--count", "4", "--pixel", "1,2", "--cp"],
            "one randomization",
        ),
        (&["--count", "4"], "missing the generator"),
        (&["nope", "--count", "4"], "expected one of: vdc2, vdc4"),
        // A seed that nothing would read is refused, not silently ignored.
        (
            &["sobol", "--count", "4", "--seed", "5"],
            "--seed has no effect on sobol",
        ),
        (
            &["vdc4", "--count", "4", "--seed", "0"],
            "--seed has no effect on vdc4",
        ),
        (&["vdc2", "--count", "4", "--seed", "1"], "add --cp, --xor"),
        (
            &["vdc4", "--count", "4", "--pixel", "1,2", "--seed", "3"],
            "--pixel reads the blue-noise tile",
        ),
        (&["lattice", "--count", "4", "--seed", "3"], "only --count"),
    ] {
        let out = run(args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        assert!(err.contains(needle), "{args:?}: {err}");
        assert!(err.contains("trisample points --help"), "{args:?}: {err}");
        assert!(out.stdout.is_empty(), "{args:?}");
    }
}

#[cfg_attr(miri, ignore = "spawns a process")]
#[test]
fn seeds_are_accepted_wherever_something_reads_them() {
    // A randomization of a deterministic generator, and the seeded generators.
    for g in ["vdc4", "sobol"] {
        let a = lines(&[g, "--count", "4", "--seed", "5", "--xor"]);
        let b = lines(&[g, "--count", "4", "--seed", "6", "--xor"]);
        assert_ne!(a, b, "{g}: the seed must change the points");
    }
    for g in ["stratified", "random", "pmj02", "stratified2d", "random2d"] {
        let a = lines(&[g, "--count", "4", "--seed", "5"]);
        let b = lines(&[g, "--count", "4", "--seed", "6"]);
        assert_ne!(a, b, "{g}: the seed must change the points");
    }
    // With --pixel the seed still seeds a random generator's own points.
    assert_eq!(
        lines(&[
            "stratified",
            "--count",
            "4",
            "--seed",
            "5",
            "--pixel",
            "1,2"
        ])
        .len(),
        4
    );
}

#[cfg_attr(miri, ignore = "spawns a process")]
#[test]
fn a_count_of_zero_prints_nothing_as_the_library_yields_nothing() {
    // The contract suite's `vdc4-zero`: the library's generators accept 0 points.
    for g in [
        "vdc2",
        "vdc4",
        "sobol",
        "stratified",
        "random",
        "stratified2d",
        "random2d",
        "lattice",
    ] {
        let out = run(&[g, "--count", "0"]);
        assert!(
            out.status.success(),
            "{g}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        assert!(out.stdout.is_empty() && out.stderr.is_empty(), "{g}");
    }
}
