//! The `sample` example as a user runs it: output format, round trip, error reporting.

mod common;

use common::run_sample_tool as run;

/// An exact decimal `0.ddd` to `(digits, 10^len)`.
fn decimal(s: &str) -> (u128, u32) {
    let frac = s.strip_prefix("0.").unwrap_or("");
    (
        if frac.is_empty() {
            0
        } else {
            frac.parse().unwrap()
        },
        frac.len() as u32,
    )
}

#[cfg_attr(miri, ignore = "spawns a process")]
#[test]
fn map_prints_exact_decimals_that_invert_back() {
    let inputs = [0u32, 1, 0x8000_0000, 0x5555_5555, u32::MAX, 123_456_789];
    let text: String = inputs.iter().map(|u| format!("{u}\n")).collect();
    let out = run(&["map", "basu-owen"], &text);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let stdout = String::from_utf8(out.stdout).unwrap();
    assert_eq!(stdout.lines().count(), inputs.len());
    // u = 0 is the centre all the way down: the centroid (1/3, 1/3, 1/3); b0 printed
    // exactly is the nearest 0.32 value to 1/3, i.e. round(2^32 / 3) / 2^32.
    let first: Vec<&str> = stdout.lines().next().unwrap().split(' ').collect();
    let (digits, len) = decimal(first[0]);
    let nearest_third = ((1u128 << 32) + 1) / 3;
    // x / 2^32 = x · 5^32 / 10^32, so compare the decimals padded to 32 digits.
    assert_eq!(digits * 10u128.pow(32 - len), nearest_third * 5u128.pow(32));
    // Each line's three decimals sum to exactly one.
    for line in stdout.lines() {
        let sum: u128 = line
            .split(' ')
            .map(|f| decimal(f).0 * 10u128.pow(32 - decimal(f).1))
            .sum();
        assert_eq!(sum, 10u128.pow(32), "{line}");
    }
    let back = run(&["invert", "basu-owen"], &stdout);
    assert!(
        back.status.success(),
        "{}",
        String::from_utf8_lossy(&back.stderr)
    );
    let expected: String = text.clone();
    assert_eq!(String::from_utf8(back.stdout).unwrap(), expected);
}

#[cfg_attr(miri, ignore = "spawns a process")]
#[test]
fn malformed_lines_are_reported_with_their_number_and_a_failure_status() {
    for (args, input, needle) in [
        (
            &["map", "basu-owen"][..],
            "5\nabc\n",
            "trisample: <stdin>: line 2: `abc` is not a sample: not an integer",
        ),
        (
            &["map", "basu-owen"][..],
            "4294967296\n",
            "trisample: <stdin>: line 1: `4294967296` is not a sample: out of range",
        ),
        (
            &["map", "basu-owen"][..],
            "-1\n",
            "trisample: <stdin>: line 1: `-1` is not a sample: it has a sign",
        ),
        (
            &["map", "basu-owen"][..],
            "1\n\n",
            "trisample: <stdin>: line 2: empty line",
        ),
        (
            &["map", "basu-owen"][..],
            "1 2\n",
            "trisample: <stdin>: line 1: expected 1 value(s), or `set index` and 1",
        ),
        (
            &["invert", "basu-owen"][..],
            "0.5 0.25 0.5\n",
            "trisample: <stdin>: line 1: b0 + b1 + b2 is not exactly 1",
        ),
        (
            &["invert", "basu-owen"][..],
            "1 0 0\n",
            "trisample: <stdin>: line 1: the point is a vertex",
        ),
        (
            &["invert", "basu-owen"][..],
            "0.5 x 0.5\n",
            "trisample: <stdin>: line 1: `x` is not a decimal number",
        ),
        (
            &["invert", "basu-owen"][..],
            "1.5 0 0\n",
            "trisample: <stdin>: line 1: `1.5` is greater than 1",
        ),
    ] {
        let out = run(args, input);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{args:?} {input:?}: {stderr}");
        assert!(stderr.starts_with(needle), "{args:?} {input:?}: {stderr}");
    }
    let usage = run(&["map", "no-such-mapping"], "");
    assert_eq!(usage.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&usage.stderr).contains("usage"));
}

#[cfg_attr(miri, ignore = "spawns a process")]
#[test]
fn usage_errors_name_what_was_wrong_and_exit_2() {
    let mappings = "basu-owen, square-root, low-distortion, spherical, spherical-basu-owen";
    let tri = "1 0 0 0 1 0 0 0 1";
    for (args, needle) in [
        (&[][..], "missing the command; expected one of: map, invert"),
        (
            &["frob"],
            "unknown command `frob`; expected one of: map, invert",
        ),
        (
            &["map"],
            "map: missing the mapping; expected one of: basu-owen",
        ),
        (&["invert"], "invert: missing the mapping"),
        (
            &["map", "basu"],
            &*format!("map: unknown mapping `basu`; expected one of: {mappings}"),
        ),
        (&["invert", "unifrom"], "invert: unknown mapping `unifrom`"),
        (
            &["map", "basu-owen", "--count", "4"],
            "map basu-owen: unknown option `--count`",
        ),
        (&["map", "spherical"], "map spherical: missing --tri"),
        (&["invert", "spherical", "--tri"], "--tri needs a value"),
        (
            &["map", "spherical-basu-owen", "--tri", tri, "x"],
            "map spherical-basu-owen: unexpected argument `x`",
        ),
        (&["map", "spherical", "--tr", tri], "unknown option `--tr`"),
    ] {
        let out = run(args, "");
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {stderr}");
        assert!(stderr.contains(needle), "{args:?}: {stderr}");
        assert!(stderr.starts_with("trisample: "), "{args:?}: {stderr}");
        // The reason comes first, and the usage is one command away, not 20 lines.
        assert!(stderr.lines().count() <= 2, "{args:?}: {stderr}");
        assert!(
            stderr.contains("--help` for the usage"),
            "{args:?}: {stderr}"
        );
        assert!(out.stdout.is_empty(), "{args:?}");
    }
}

#[cfg_attr(miri, ignore = "spawns a process")]
#[test]
fn help_exits_0_on_every_command() {
    for args in [
        &["--help"][..],
        &["-h"],
        &["help"],
        &["map", "--help"],
        &["invert", "-h"],
        &["map", "basu-owen", "--help"],
        &["map", "spherical", "--help"],
        &["points", "--help"],
        &["points", "vdc4", "--count", "4", "--help"],
        &["throughput", "--help"],
        &["throughput", "basu-owen", "-h"],
    ] {
        let out = run(args, "");
        assert!(out.status.success(), "{args:?}: {out:?}");
        let stdout = String::from_utf8(out.stdout).unwrap();
        assert!(stdout.starts_with("usage: trisample"), "{args:?}: {stdout}");
        assert!(out.stderr.is_empty(), "{args:?}");
    }
}
