//! The CLI's runner of the contract suite (`tests/contract/README.md`): every case of
//! `tests/contract/cases.txt` whose op the `trisample` tool has, run through the tool as a
//! user runs it, with the outcome the table gives, and the same outputs as the crate.
//!
//! | op | how the tool runs it |
//! |---|---|
//! | `basu_owen_sample` | the args as one stdin line of `trisample map basu-owen` |
//! | `basu_owen_invert` | one stdin line of `trisample invert basu-owen`, each token `w` written as the exact decimal `w / 2^32` (the tool reads decimals summing to 1); `nan`, `inf` and bare words as they are |
//! | `spherical_solid_angle` | `trisample map spherical --tri "<args>"`: its errors (the tool prints no solid angle, so the `value` cases do not apply) |
//! | `van_der_corput4`, `sobol02`, `pmj02` | `trisample points vdc4 / sobol / pmj02 --count <arg>` |
//!
//! An `error` on a stdin line is exit status 1, one line `trisample: <stdin>: line N:
//! ...` on stderr and nothing on stdout for that line (checked after a good line, so
//! the error must name line 2 and the good line's output must come through). An `error` in a command-line
//! argument (`--tri`, `--count`) is the tool's usage error: status 2, the message on
//! stderr, nothing on stdout. `words` must match exactly, and equal the crate's.

mod common;

use common::{run_sample_tool, sample_tool};
use std::collections::BTreeMap;
use std::process::Command;
use trisample::generators::Sequence;
use trisample::generators::radical_inverse::VanDerCorput4;
use trisample::generators::sobol::Sobol02;
use trisample::spherical::{SphericalTriangle, SphericalTriangleError};
use trisample::{Barycentric, basu_owen};

struct Case {
    id: String,
    op: String,
    args: Vec<String>,
    expect: Vec<String>,
}

impl Case {
    fn args(&self) -> Vec<&str> {
        self.args.iter().map(String::as_str).collect()
    }
}

fn cases() -> Vec<Case> {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../tests/contract/cases.txt");
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{path}: {e}"));
    parse_cases(&text, path)
}

fn parse_cases(text: &str, path: &str) -> Vec<Case> {
    let mut out = Vec::new();
    for (i, raw) in text.lines().enumerate() {
        let line = raw.split('#').next().unwrap_or("").trim();
        if line.is_empty() {
            continue;
        }
        let fields: Vec<&str> = line.split('|').map(str::trim).collect();
        let [id, op, args, expect] = fields[..] else {
            panic!(
                "{path}:{}: expected `id | op | args | expect`: {raw}",
                i + 1
            );
        };
        assert!(
            !id.is_empty()
                && id
                    .bytes()
                    .all(|b| b.is_ascii_lowercase() || b.is_ascii_digit() || b == b'-'),
            "{path}:{}: bad id `{id}`",
            i + 1
        );
        out.push(Case {
            id: id.to_string(),
            op: op.to_string(),
            args: args.split_whitespace().map(String::from).collect(),
            expect: expect.split_whitespace().map(String::from).collect(),
        });
    }
    let mut ids: Vec<&str> = out.iter().map(|c| c.id.as_str()).collect();
    ids.sort_unstable();
    let before = ids.len();
    ids.dedup();
    assert_eq!(ids.len(), before, "{path}: duplicate ids");
    out
}

/// `t / 2^32` as an exact decimal, for a plain decimal token `t` (`-1`, `1.5`,
/// `4294967296`); other tokens (`nan`, `inf`, `abc`, exponents) are given as they are.
fn scaled_decimal(token: &str) -> String {
    let (negative, body) = match token.strip_prefix('-') {
        Some(rest) => (true, rest),
        None => (false, token),
    };
    let (int, frac) = body.split_once('.').unwrap_or((body, ""));
    let plain = !int.is_empty() && int.bytes().chain(frac.bytes()).all(|b| b.is_ascii_digit());
    if !plain || body.ends_with('.') {
        return token.to_string();
    }
    // t = m / 10^f, so t / 2^32 = m·5^32 / 10^(f + 32): m's digits times 5^32.
    let mut digits: Vec<u32> = int
        .bytes()
        .chain(frac.bytes())
        .map(|b| u32::from(b - b'0'))
        .collect();
    for _ in 0..32 {
        let mut carry = 0;
        for d in digits.iter_mut().rev() {
            let x = *d * 5 + carry;
            *d = x % 10;
            carry = x / 10;
        }
        while carry > 0 {
            digits.insert(0, carry % 10);
            carry /= 10;
        }
    }
    let point = frac.len() + 32;
    while digits.len() <= point {
        digits.insert(0, 0);
    }
    let text: String = digits.iter().map(|d| char::from(b'0' + *d as u8)).collect();
    let (whole, fraction) = text.split_at(text.len() - point);
    let whole = whole.trim_start_matches('0');
    let whole = if whole.is_empty() { "0" } else { whole };
    let fraction = fraction.trim_end_matches('0');
    let sign = if negative { "-" } else { "" };
    if fraction.is_empty() {
        format!("{sign}{whole}")
    } else {
        format!("{sign}{whole}.{fraction}")
    }
}

/// An exact decimal `0.ddd` (at most 32 digits) printed by the tool, back to its word.
fn word_of_decimal(text: &str) -> u32 {
    if text == "0" {
        return 0;
    }
    let frac = text
        .strip_prefix("0.")
        .unwrap_or_else(|| panic!("`{text}` is not 0.ddd"));
    let k = frac.len() as u32;
    assert!(k <= 32, "{text}");
    // word / 2^32 = m / 10^k, so word = m · 2^(32-k) / 5^k (exactly).
    let m: u128 = frac.parse().unwrap();
    let scaled = m << (32 - k);
    let five = 5u128.pow(k);
    assert_eq!(scaled % five, 0, "`{text}` is not a multiple of 2^-32");
    u32::try_from(scaled / five).unwrap()
}

/// The expected words of a `words` case.
fn expected_words(c: &Case) -> Vec<u32> {
    c.expect[1..]
        .iter()
        .map(|w| {
            w.parse()
                .unwrap_or_else(|_| panic!("{}: bad word `{w}`", c.id))
        })
        .collect()
}

/// The stdin line a case's args make for `trisample <command> basu-owen`.
fn stdin_line(c: &Case) -> String {
    if c.op == "basu_owen_invert" {
        c.args
            .iter()
            .map(|t| scaled_decimal(t))
            .collect::<Vec<_>>()
            .join(" ")
    } else {
        c.args.join(" ")
    }
}

/// A line-oriented op: the tool's words for the line, or its error after checking the
/// error's form. `good` is a line with a known output, put before the case's line.
fn run_line_op(c: &Case, command: &str, good: (&str, &str)) -> Result<Vec<u32>, String> {
    let line = stdin_line(c);
    let out = run_sample_tool(
        &[command, "basu-owen"],
        &format!("{}\n{line}\n{}\n", good.0, good.0),
    );
    let stdout = String::from_utf8(out.stdout).unwrap();
    let stderr = String::from_utf8(out.stderr).unwrap();
    assert!(!stderr.contains("panicked"), "{}: {stderr}", c.id);
    match out.status.code() {
        Some(0) => {
            assert!(stderr.is_empty(), "{}: {stderr}", c.id);
            let lines: Vec<&str> = stdout.lines().collect();
            assert_eq!(
                lines.len(),
                3,
                "{}: one output line per input line: {stdout}",
                c.id
            );
            assert_eq!((lines[0], lines[2]), (good.1, good.1), "{}", c.id);
            Ok(match command {
                "map" => lines[1].split(' ').map(word_of_decimal).collect(),
                _ => lines[1].split(' ').map(|w| w.parse().unwrap()).collect(),
            })
        }
        Some(1) => {
            // Nothing for the bad line, after the good line's output; one line naming it.
            assert_eq!(stdout, format!("{}\n", good.1), "{}: stdout", c.id);
            assert_eq!(stderr.lines().count(), 1, "{}: one line: {stderr}", c.id);
            assert!(
                stderr.starts_with("trisample: <stdin>: line 2: "),
                "{}: names line 2: {stderr}",
                c.id
            );
            Err(stderr)
        }
        other => panic!("{}: exit status {other:?}: {stderr}", c.id),
    }
}

/// The tool run with `args` whose last one is a case's command-line argument: the
/// number of stdout lines, or the usage error's message (status 2, nothing on stdout).
fn run_args(c: &Case, args: &[&str]) -> Result<String, String> {
    let out = Command::new(sample_tool()).args(args).output().unwrap();
    let stdout = String::from_utf8(out.stdout).unwrap();
    let stderr = String::from_utf8(out.stderr).unwrap();
    assert!(!stderr.contains("panicked"), "{}: {stderr}", c.id);
    match out.status.code() {
        Some(0) => {
            assert!(stderr.is_empty(), "{}: {stderr}", c.id);
            Ok(stdout)
        }
        Some(2) => {
            assert!(stdout.is_empty(), "{}: stdout on a usage error", c.id);
            assert!(!stderr.trim().is_empty(), "{}: no message", c.id);
            Err(stderr)
        }
        other => panic!("{}: exit status {other:?}: {stderr}", c.id),
    }
}

/// What happened to a case.
enum Ran {
    Applied,
    NotApplicable(&'static str),
}

fn expect_error(c: &Case) -> Option<&str> {
    match c.expect.as_slice() {
        [e, kind] if e == "error" => Some(kind),
        _ => None,
    }
}

fn run_case(c: &Case) -> Ran {
    let args = c.args();
    match c.op.as_str() {
        "basu_owen_sample" => {
            let good: Vec<String> = basu_owen::sample(0)
                .to_bits()
                .iter()
                .map(|w| scaled_decimal(&w.to_string()))
                .collect();
            let got = run_line_op(c, "map", ("0", &good.join(" ")));
            // The crate's words, where its u32 can hold the token.
            let crate_words = match args.as_slice() {
                [t] => t
                    .parse::<u32>()
                    .ok()
                    .map(|u| basu_owen::sample(u).to_bits().to_vec()),
                _ => None,
            };
            match (expect_error(c), got) {
                (Some(_), Err(_)) => {
                    assert_eq!(crate_words, None, "{}: the crate accepts it", c.id)
                }
                (Some(kind), Ok(w)) => {
                    panic!("{}: expected error {kind}, the tool gave {w:?}", c.id)
                }
                (None, Err(e)) => panic!("{}: expected {:?}, the tool failed: {e}", c.id, c.expect),
                (None, Ok(w)) => {
                    assert_eq!(w, expected_words(c), "{}: the table's words", c.id);
                    assert_eq!(Some(w), crate_words, "{}: the crate's words", c.id);
                }
            }
            Ran::Applied
        }
        "basu_owen_invert" => {
            let good = (
                "0.25 0.5 0.25",
                &*basu_owen::invert(Barycentric::from_bits(1 << 30, 1 << 31, 1 << 30).unwrap())
                    .to_string(),
            );
            let got = run_line_op(c, "invert", (good.0, good.1));
            let crate_word = match args.as_slice() {
                [a, b, d] => match (a.parse::<u32>(), b.parse::<u32>(), d.parse::<u32>()) {
                    (Ok(a), Ok(b), Ok(d)) => {
                        Some(Barycentric::from_bits(a, b, d).map(basu_owen::invert))
                    }
                    _ => None,
                },
                _ => None,
            };
            match (expect_error(c), got) {
                (Some(kind), Err(_)) => {
                    // The crate agrees where its types hold the args (`not_a_point`).
                    if let Some(w) = crate_word {
                        assert_eq!((kind, w), ("not_a_point", None), "{}", c.id);
                    }
                }
                (Some(kind), Ok(w)) => {
                    panic!("{}: expected error {kind}, the tool gave {w:?}", c.id)
                }
                (None, Err(e)) => panic!("{}: expected {:?}, the tool failed: {e}", c.id, c.expect),
                (None, Ok(w)) => {
                    assert_eq!(w, expected_words(c), "{}: the table's words", c.id);
                    assert_eq!(crate_word, Some(Some(w[0])), "{}: the crate's word", c.id);
                }
            }
            Ran::Applied
        }
        "spherical_solid_angle" => {
            let Some(kind) = expect_error(c) else {
                return Ran::NotApplicable("the tool prints no solid angle");
            };
            let tri = args.join(" ");
            let message = run_args(c, &["map", "spherical", "--tri", &tri])
                .expect_err(&format!("{}: expected error {kind}", c.id));
            let first = message.lines().next().unwrap_or("");
            assert!(
                first.starts_with("trisample: map spherical: --tri: "),
                "{}: names --tri: {message}",
                c.id
            );
            let (words, crate_error) = match kind {
                "zero_length" => ("zero vector", SphericalTriangleError::ZeroLength),
                "non_finite" => ("not finite", SphericalTriangleError::NonFinite),
                other => panic!("{}: no such spherical error {other}", c.id),
            };
            assert!(
                first.contains(words),
                "{}: `{words}` for {kind}: {message}",
                c.id
            );
            // The crate gives the same kind where f32 holds the args.
            if let Ok(v) = args
                .iter()
                .map(|t| t.parse::<f32>())
                .collect::<Result<Vec<f32>, _>>()
            {
                let r = SphericalTriangle::new([
                    [v[0], v[1], v[2]],
                    [v[3], v[4], v[5]],
                    [v[6], v[7], v[8]],
                ]);
                assert_eq!(r.err(), Some(crate_error), "{}: the crate's error", c.id);
            }
            Ran::Applied
        }
        op @ ("van_der_corput4" | "sobol02" | "pmj02") => {
            let generator = match op {
                "van_der_corput4" => "vdc4",
                "sobol02" => "sobol",
                _ => "pmj02",
            };
            let [count] = args.as_slice() else {
                return Ran::NotApplicable("the tool takes one --count");
            };
            let got = run_args(c, &["points", generator, "--count", count]);
            match (expect_error(c), got) {
                (Some(_), Err(message)) => {
                    assert!(
                        message.starts_with("trisample: points: "),
                        "{}: {message}",
                        c.id
                    );
                    assert!(
                        message.contains("--count") || message.contains("count"),
                        "{}: {message}",
                        c.id
                    );
                }
                (Some(kind), Ok(out)) => panic!(
                    "{}: expected error {kind}, printed {} lines",
                    c.id,
                    out.lines().count()
                ),
                (None, Err(e)) => panic!("{}: expected {:?}, the tool failed: {e}", c.id, c.expect),
                (None, Ok(out)) => {
                    let ["count", n] = c.expect.iter().map(String::as_str).collect::<Vec<_>>()[..]
                    else {
                        panic!("{}: unknown expectation {:?}", c.id, c.expect);
                    };
                    let n: usize = n.parse().unwrap();
                    let lines: Vec<&str> = out.lines().collect();
                    assert_eq!(lines.len(), n, "{}: the count", c.id);
                    // The crate's points, for the deterministic sequences.
                    let want: Option<Vec<String>> = match generator {
                        "vdc4" => Some(
                            VanDerCorput4::new()
                                .iter_from(0)
                                .take(n)
                                .enumerate()
                                .map(|(i, u)| format!("0 {i} {u}"))
                                .collect(),
                        ),
                        "sobol" => Some(
                            Sobol02::new()
                                .iter_from(0)
                                .take(n)
                                .enumerate()
                                .map(|(i, [x, y])| format!("0 {i} {x} {y}"))
                                .collect(),
                        ),
                        _ => None,
                    };
                    if let Some(want) = want {
                        assert!(lines == want, "{}: differs from the crate's points", c.id);
                    }
                }
            }
            Ran::Applied
        }
        "triangle_area" | "triangle_roundtrip" | "fixed_triangle_area" => {
            Ran::NotApplicable("the tool has no world-space triangle command")
        }
        "light_choice" => Ran::NotApplicable("the tool has no light_choice command"),
        "bilinear_pdf" | "light_strategy" | "light_pdf" => {
            Ran::NotApplicable("the tool has no light-sampling command")
        }
        "basu_owen_sample_slice" | "basu_owen_invert_slice" => {
            Ran::NotApplicable("the tool streams: its output is as long as its input")
        }
        "pmj02bn_tables" => Ran::NotApplicable("the tool has no Pmj02BnSampler"),
        other => panic!(
            "{}: cases.txt has op `{other}`, which this runner does not know",
            c.id
        ),
    }
}

#[test]
fn the_contract_suite_through_the_tool() {
    let cases = cases();
    let mut applied: BTreeMap<&str, usize> = BTreeMap::new();
    let mut skipped: BTreeMap<(&str, &str), usize> = BTreeMap::new();
    for c in &cases {
        match run_case(c) {
            Ran::Applied => *applied.entry(&c.op).or_default() += 1,
            Ran::NotApplicable(why) => *skipped.entry((&c.op, why)).or_default() += 1,
        }
    }
    let total_applied: usize = applied.values().sum();
    let total_skipped: usize = skipped.values().sum();
    println!(
        "contract (CLI): {} cases, {total_applied} applied, {total_skipped} not applicable",
        cases.len()
    );
    for (op, n) in &applied {
        println!("  applied {op}: {n}");
    }
    for ((op, why), n) in &skipped {
        println!("  not applicable {op}: {n} ({why})");
    }
    // Not vacuous: every op the tool has ran, and every case of the stdin ops.
    for op in [
        "basu_owen_sample",
        "basu_owen_invert",
        "spherical_solid_angle",
        "van_der_corput4",
        "sobol02",
        "pmj02",
    ] {
        assert!(
            applied.get(op).copied().unwrap_or(0) > 0,
            "no `{op}` case ran"
        );
    }
    for op in ["basu_owen_sample", "basu_owen_invert"] {
        let n = cases.iter().filter(|c| c.op == op).count();
        assert_eq!(applied[op], n, "every `{op}` case runs through the tool");
    }
    assert!(total_applied >= 20, "only {total_applied} cases ran");
}

#[test]
fn scaled_decimals_are_exact() {
    assert_eq!(scaled_decimal("0"), "0");
    assert_eq!(scaled_decimal("2147483648"), "0.5");
    assert_eq!(scaled_decimal("4294967296"), "1");
    assert_eq!(scaled_decimal("1"), "0.00000000023283064365386962890625");
    assert_eq!(scaled_decimal("-1"), "-0.00000000023283064365386962890625");
    assert_eq!(scaled_decimal("1.5"), "0.000000000349245965480804443359375");
    assert_eq!(scaled_decimal("8589934592.0"), "2");
    for t in ["nan", "inf", "-inf", "abc", "1e-9", "", "-", "1."] {
        assert_eq!(scaled_decimal(t), t);
    }
    for w in [0u32, 1, 3, 1 << 31, 0xdead_beef, u32::MAX] {
        assert_eq!(word_of_decimal(&scaled_decimal(&w.to_string())), w);
    }
}

#[test]
fn the_case_format_is_read_as_the_readme_gives_it() {
    let cases = parse_cases(
        "# comment\n\na-1 | basu_owen_invert |  | error length  # trailing\nb | op | x y | words 1 2\n",
        "inline",
    );
    assert_eq!(cases.len(), 2);
    assert!(cases[0].args.is_empty());
    assert_eq!(cases[0].expect, ["error", "length"]);
    assert_eq!(cases[1].args, ["x", "y"]);
}
