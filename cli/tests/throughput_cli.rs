//! `trisample throughput`: the output contract (last line `ns_per_sample X`) and its errors.
//! This checks the interface only; speed itself is shown by the benches, not by tests.

mod common;

use std::process::Output;

fn run(args: &[&str]) -> Output {
    common::run_sample_tool(args, "")
}

#[test]
fn every_mapping_ends_with_a_positive_ns_per_sample() {
    for mapping in [
        "basu-owen",
        "basu-owen-f32",
        "square-root",
        "square-root-f32",
        "low-distortion",
        "low-distortion-f32",
        "arvo",
        "spherical-basu-owen",
        // 0.1's names: undocumented aliases.
        "uniform",
        "uniform-f32",
    ] {
        let out = run(&["throughput", mapping, "--count", "1000"]);
        assert!(out.status.success(), "{mapping}: {out:?}");
        let stdout = String::from_utf8(out.stdout).unwrap();
        let last = stdout.lines().last().unwrap();
        let value: f64 = last
            .strip_prefix("ns_per_sample ")
            .unwrap_or_else(|| panic!("{mapping}: last line `{last}`"))
            .parse()
            .unwrap();
        assert!(value.is_finite() && value > 0.0, "{mapping}: {value}");
        assert!(stdout.contains("count 1000\n"), "{stdout}");
    }
}

#[test]
fn bad_arguments_fail_with_a_message() {
    for args in [
        &["throughput"][..],
        &["throughput", "no-such-mapping"],
        &["throughput", "basu-owen", "--cuont", "5"],
        &["throughput", "basu-owen", "--count"],
        &["throughput", "basu-owen", "--count", "0"],
        &["throughput", "basu-owen", "--count", "-3"],
        &["throughput", "basu-owen", "--count", "ten"],
        &["throughput", "basu-owen", "--count", "99999999999999999999"],
        &["throughput", "basu-owen", "--count", "5", "extra"],
    ] {
        let out = run(args);
        assert_eq!(out.status.code(), Some(2), "{args:?}: a usage error");
        let stderr = String::from_utf8(out.stderr).unwrap();
        assert!(
            stderr.starts_with("trisample: throughput: "),
            "{args:?}: `{stderr}`"
        );
        assert!(out.stdout.is_empty(), "{args:?} printed to stdout");
    }
}
