//! The command line as a new user meets it: `--version`, the one grammar of every
//! integer (samples on stdin lines and in options alike), the three float errors,
//! error messages that start with `trisample: ` and never echo a huge token whole,
//! `trisample points` piping into `map`, and usage texts that fit their commands.
//!
//! The references are independent of the tool's parser: the accepted spellings of a
//! sample are checked against the value written out in the table (and the library's
//! point for it), the piped output against the library's mappings of the generator's
//! own values.

mod common;

use common::{run_sample_tool as run, sample_tool, van_der_corput_base4_plain};
use std::process::{Command, Output, Stdio};
use trisample::{basu_owen, square_root};

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// The exact decimal of `raw / 2^32`, written out independently of the tool's.
fn decimal(raw: u32) -> String {
    if raw == 0 {
        return "0".into();
    }
    // raw / 2^32 = raw · 5^32 / 10^32.
    let n = u128::from(raw) * 5u128.pow(32);
    let digits = format!("{n:032}");
    format!("0.{}", digits.trim_end_matches('0'))
}

/// `map basu-owen`'s line for sample `u`, from the library.
fn basu_owen_line(u: u32) -> String {
    basu_owen::sample(u).to_bits().map(decimal).join(" ")
}

const TRI: &str = "1 0 0 0 1 0 0 0 1";

#[cfg_attr(miri, ignore = "spawns a process")]
#[test]
fn version_prints_the_package_version() {
    // The version as the manifest states it, read from the file.
    let manifest =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/Cargo.toml")).unwrap();
    let version = manifest
        .lines()
        .find_map(|l| l.strip_prefix("version = \""))
        .and_then(|v| v.strip_suffix('"'))
        .unwrap();
    for flag in ["--version", "-V"] {
        let o = run(&[flag], "");
        assert_eq!(o.status.code(), Some(0), "{flag}: {}", stderr(&o));
        assert_eq!(stdout(&o), format!("trisample {version}\n"), "{flag}");
        assert!(o.stderr.is_empty());
    }
    let o = run(&["--version", "extra"], "");
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
}

/// Every spelling the grammar accepts, with its value, and every one it refuses, with
/// the reason the message must give.
const ACCEPTED: &[(&str, u32)] = &[
    ("0", 0),
    ("7", 7),
    ("2147483648", 2_147_483_648),
    ("4294967295", 4_294_967_295),
    ("0x0", 0),
    ("0x80000000", 2_147_483_648),
    ("0X80000000", 2_147_483_648),
    ("0xffffffff", 4_294_967_295),
    ("0xFFFFFFFF", 4_294_967_295),
    ("0xAbCd", 0xabcd),
    ("0x0000000a", 10),
];

const REFUSED: &[(&str, &str)] = &[
    ("+5", "it has a sign"),
    ("+0", "it has a sign"),
    ("-0", "it has a sign"),
    ("-1", "it has a sign"),
    ("+0.5", "it has a sign"),
    ("-0x1", "it has a sign"),
    ("05", "it has a leading zero (write `5`)"),
    ("00", "it has a leading zero (write `0`)"),
    ("4294967296", "out of range"),
    ("0x100000000", "out of range"),
    ("99999999999999999999999", "out of range"),
    ("0.5", "not an integer"),
    ("1.9", "not an integer"),
    ("1e3", "not an integer"),
    ("0x", "not an integer"),
    ("0xg", "not an integer"),
    ("x10", "not an integer"),
    ("nan", "not an integer"),
    ("abc", "not an integer"),
];

#[cfg_attr(miri, ignore = "spawns a process")]
#[test]
fn every_sample_on_an_input_line_follows_one_grammar() {
    for &(token, value) in ACCEPTED {
        let o = run(&["map", "basu-owen"], &format!("{token}\n"));
        assert_eq!(o.status.code(), Some(0), "{token}: {}", stderr(&o));
        assert_eq!(
            stdout(&o),
            format!("{}\n", basu_owen_line(value)),
            "{token}"
        );
        // The 2-D and spherical maps read their samples the same way.
        let o = run(&["map", "square-root"], &format!("{token} {token}\n"));
        assert_eq!(o.status.code(), Some(0), "{token}: {}", stderr(&o));
        let want = square_root::sample([value, value]).to_bits().map(decimal);
        assert_eq!(stdout(&o), format!("{}\n", want.join(" ")), "{token}");
        let a = run(
            &["map", "spherical-basu-owen", "--tri", TRI],
            &format!("{token}\n"),
        );
        let b = run(
            &["map", "spherical-basu-owen", "--tri", TRI],
            &format!("{value}\n"),
        );
        assert_eq!(
            (a.status.code(), stdout(&a)),
            (Some(0), stdout(&b)),
            "{token}"
        );
    }
    for &(token, reason) in REFUSED {
        let want = format!(
            "trisample: <stdin>: line 2: `{token}` is not a sample: {reason}; expected decimal \
             0..=4294967295 or hex 0x0..=0xffffffff\n"
        );
        for args in [
            &["map", "basu-owen"][..],
            &["map", "spherical-basu-owen", "--tri", TRI],
        ] {
            let o = run(args, &format!("1\n{token}\n"));
            assert_eq!(o.status.code(), Some(1), "{args:?} {token}");
            assert_eq!(stderr(&o), want, "{args:?} {token}");
            // The good line before it came through.
            assert_eq!(stdout(&o).lines().count(), 1, "{args:?} {token}");
        }
        let o = run(&["map", "low-distortion"], &format!("1 1\n1 {token}\n"));
        assert_eq!(
            (o.status.code(), stderr(&o)),
            (Some(1), want.clone()),
            "{token}"
        );
    }
}

#[cfg_attr(miri, ignore = "spawns a process")]
#[test]
fn integer_options_follow_the_same_grammar() {
    // Accepted: the same points as the plain decimal.
    for (token, value) in [("0x10", "16"), ("0X10", "16"), ("16", "16")] {
        let a = run(&["points", "vdc4", "--count", token], "");
        let b = run(&["points", "vdc4", "--count", value], "");
        assert_eq!(a.status.code(), Some(0), "{token}: {}", stderr(&a));
        assert_eq!(a.stdout, b.stdout, "{token}");
        let a = run(&["points", "random", "--count", "4", "--seed", token], "");
        let b = run(&["points", "random", "--count", "4", "--seed", value], "");
        assert_eq!(
            (a.status.code(), &a.stdout),
            (Some(0), &b.stdout),
            "{token}"
        );
    }
    let a = run(
        &["points", "vdc4", "--count", "2", "--pixel", "0x3,0X4"],
        "",
    );
    let b = run(&["points", "vdc4", "--count", "2", "--pixel", "3,4"], "");
    assert_eq!((a.status.code(), &a.stdout), (Some(0), &b.stdout));
    // Refused, as usage errors that name the token and the option.
    for (args, needle) in [
        (
            &["points", "vdc4", "--count", "+5"][..],
            "`+5` is not a valid --count: it has a sign",
        ),
        (
            &["points", "vdc4", "--count", "05"],
            "`05` is not a valid --count: it has a leading zero",
        ),
        (
            &["points", "vdc4", "--count", "-0"],
            "`-0` is not a valid --count: it has a sign",
        ),
        (
            &["points", "random", "--count", "1", "--seed", "+1"],
            "`+1` is not a valid --seed",
        ),
        (
            &["points", "vdc4", "--count", "1", "--sets", "01"],
            "`01` is not a valid --sets",
        ),
        (
            &["points", "vdc4", "--count", "1", "--pixel", "+1,2"],
            "`+1` is not a valid --pixel coordinate",
        ),
        (
            &["throughput", "basu-owen", "--count", "+5"],
            "`+5` is not a valid --count",
        ),
        (
            &["mesh", "--obj", "x.obj", "--count", "0x100000001"],
            "`0x100000001` is not a valid --count: out of range",
        ),
    ] {
        let o = run(args, "");
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert!(
            err.starts_with(&format!("trisample: {}: ", args[0])),
            "{args:?}: {err}"
        );
        assert!(err.contains(needle), "{args:?}: {err}");
        assert!(o.stdout.is_empty(), "{args:?}");
    }
    // The mesh takes 2^32 points (one more than a u32), in either spelling.
    for token in ["4294967297", "0x100000001"] {
        let o = run(&["mesh", "--obj", "x.obj", "--count", token], "");
        assert!(
            stderr(&o).contains("out of range"),
            "{token}: {}",
            stderr(&o)
        );
    }
}

#[cfg_attr(miri, ignore = "spawns a process")]
#[test]
fn floats_say_not_a_number_not_finite_or_out_of_the_f32_range() {
    for (token, reason) in [
        ("1e39", "is out of the f32 range"),
        ("-3.5e38", "is out of the f32 range"),
        ("1e400", "is out of the f32 range"),
        ("nan", "is not finite"),
        ("inf", "is not finite"),
        ("-inf", "is not finite"),
        ("Infinity", "is not finite"),
        ("x", "is not a number"),
        ("1.2.3", "is not a number"),
        ("0x10", "is not a number"),
    ] {
        let tri = format!("{token} 0 0 0 1 0 0 0 1");
        let o = run(&["map", "spherical", "--tri", &tri], "0 0\n");
        assert_eq!(o.status.code(), Some(2), "{token}: {}", stderr(&o));
        assert!(
            stderr(&o).starts_with(&format!(
                "trisample: map spherical: --tri: `{token}` {reason}"
            )),
            "{token}: {}",
            stderr(&o)
        );
        let o = run(
            &["invert", "spherical", "--tri", TRI],
            &format!("1 0 0\n{token} 1 1\n"),
        );
        assert_eq!(o.status.code(), Some(1), "{token}: {}", stderr(&o));
        assert_eq!(
            stderr(&o),
            format!("trisample: <stdin>: line 2: `{token}` {}\n", full(reason)),
            "{token}"
        );
    }
    // The largest finite f32 (rounded from above) is in range.
    let o = run(&["invert", "spherical", "--tri", TRI], "3.4028235e38 1 1\n");
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
}

/// A float reason with the range it names.
fn full(reason: &str) -> String {
    if reason.contains("f32 range") {
        format!("{reason} (magnitude at most 3.4028235e38)")
    } else {
        reason.to_string()
    }
}

#[cfg_attr(miri, ignore = "spawns a process")]
#[test]
fn a_huge_token_is_cut_in_every_message() {
    let digits = "1".repeat(100_000);
    let cut = format!("`{}…` (100000 characters)", &digits[..40]);
    let obj = std::env::temp_dir().join(format!("trisample-grammar-{}.obj", std::process::id()));
    std::fs::write(&obj, format!("v 0 0 0\nv {digits}e0 0 0\n")).unwrap();
    let obj = obj.to_str().unwrap();
    let tri = format!("{digits}.5 0 0 0 1 0 0 0 1");
    let word = "a".repeat(100_000);
    for (args, input, status) in [
        (&["map", "basu-owen"][..], format!("{digits}\n"), 1),
        (&["map", "square-root"][..], format!("1 {digits}\n"), 1),
        (&["invert", "basu-owen"][..], format!("0.{digits} 0 0\n"), 1),
        (
            &["invert", "spherical", "--tri", TRI][..],
            format!("1{digits} 0 0\n"),
            1,
        ),
        (
            &["points", "vdc4", "--count", &digits][..],
            String::new(),
            2,
        ),
        (&["map", &digits][..], String::new(), 2),
        (&[digits.as_str()][..], String::new(), 2),
        (&["map", "spherical", "--tri", &tri][..], String::new(), 2),
        (
            &["mesh", "--obj", obj, "--count", "1"][..],
            String::new(),
            1,
        ),
        (&["points", &word][..], String::new(), 2),
        (
            &["points", "vdc4", &format!("--{word}")][..],
            String::new(),
            2,
        ),
    ] {
        let o = run(args, &input);
        let err = stderr(&o);
        assert_eq!(
            o.status.code(),
            Some(status),
            "{}",
            &err[..err.len().min(300)]
        );
        assert!(err.len() < 400, "{} bytes", err.len());
        assert!(err.starts_with("trisample: "), "{err}");
        assert!(
            err.contains("…` (10000") && err.contains(" characters)"),
            "{err}"
        );
        if args[0] == "map" && args[1] == "basu-owen" {
            assert!(err.contains(&cut), "{err}");
        }
    }
}

#[cfg_attr(miri, ignore = "spawns a process")]
#[test]
fn every_error_starts_with_the_tool_name() {
    let obj =
        std::env::temp_dir().join(format!("trisample-grammar-bad-{}.obj", std::process::id()));
    std::fs::write(&obj, "v 0 0 0\nv 1 x 0\n").unwrap();
    let obj = obj.to_str().unwrap();
    for (args, input) in [
        (&[][..], ""),
        (&["frob"], ""),
        (&["--frob"], ""),
        (&["help", "frob"], ""),
        (&["map"], ""),
        (&["map", "basu-owen", "extra"], ""),
        (&["map", "basu-owen", "--tri", TRI], ""),
        (&["map", "spherical"], ""),
        (&["map", "spherical", "--tri"], ""),
        (&["invert", "basu-owen"], "0.5 0.5 0.5\n"),
        (&["map", "basu-owen"], "x\n"),
        (&["map", "basu-owen"], "\n"),
        (&["points"], ""),
        (&["points", "vdc4"], ""),
        (&["points", "pmj02", "--count", "3"], ""),
        (&["mesh", "--count", "1"], ""),
        (&["mesh", "--obj", obj, "--count", "1"], ""),
        (&["mesh", "--obj", "/nonexistent/x.obj", "--count", "1"], ""),
        (&["throughput"], ""),
        (&["throughput", "basu-owen", "--count=0"], ""),
        (&["points", "vdc4", "--count=4", "--cp=1"], ""),
    ] {
        let o = run(args, input);
        let err = stderr(&o);
        assert!(matches!(o.status.code(), Some(1 | 2)), "{args:?}: {err}");
        assert!(err.starts_with("trisample: "), "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{args:?}: {err}");
    }
    // An input line's error names the input and the line.
    let o = run(&["map", "basu-owen"], "1\n2\nx\n");
    assert!(
        stderr(&o).starts_with("trisample: <stdin>: line 3: "),
        "{}",
        stderr(&o)
    );
    let o = run(&["mesh", "--obj", obj, "--count", "1"], "");
    assert!(
        stderr(&o).starts_with(&format!("trisample: {obj}: line 2: ")),
        "{}",
        stderr(&o)
    );
}

/// `trisample <points args> | trisample <map args>`, through a real pipe.
fn pipe(points: &[&str], map: &[&str]) -> Output {
    let mut first = Command::new(sample_tool())
        .args(points)
        .stdout(Stdio::piped())
        .spawn()
        .unwrap();
    let second = Command::new(sample_tool())
        .args(map)
        .stdin(Stdio::from(first.stdout.take().unwrap()))
        .output()
        .unwrap();
    assert!(first.wait().unwrap().success(), "{points:?}");
    second
}

#[cfg_attr(miri, ignore = "spawns a process")]
#[test]
fn points_pipe_into_map() {
    // 1-D: the base-4 van der Corput points (the slow reference), two sets.
    let o = pipe(
        &["points", "vdc4", "--count", "64", "--sets", "2"],
        &["map", "basu-owen"],
    );
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let want: String = (0..2)
        .flat_map(|_| 0..64)
        .map(|i| basu_owen_line(van_der_corput_base4_plain(i)) + "\n")
        .collect();
    assert_eq!(stdout(&o), want);
    // 2-D: the map of each line's own pair (read back from `points`' output).
    let pairs = run(&["points", "sobol", "--count", "16"], "");
    let want: String = stdout(&pairs)
        .lines()
        .map(|l| {
            let f: Vec<u32> = l.split(' ').map(|w| w.parse().unwrap()).collect();
            square_root::sample([f[2], f[3]])
                .to_bits()
                .map(decimal)
                .join(" ")
                + "\n"
        })
        .collect();
    let o = pipe(
        &["points", "sobol", "--count", "16"],
        &["map", "square-root"],
    );
    assert_eq!((o.status.code(), stdout(&o)), (Some(0), want));
    // The lattice's `set index b0 b1 b2` into `invert`: the same as its points alone.
    let lattice = run(&["points", "lattice", "--count", "8"], "");
    let bare: String = stdout(&lattice)
        .lines()
        .map(|l| l.splitn(3, ' ').nth(2).unwrap().to_string() + "\n")
        .collect();
    let o = pipe(
        &["points", "lattice", "--count", "8"],
        &["invert", "basu-owen"],
    );
    let alone = run(&["invert", "basu-owen"], &bare);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert_eq!(o.stdout, alone.stdout);
    // The wrong dimension is still an error, not a silent pick of some field.
    let o = pipe(&["points", "sobol", "--count", "2"], &["map", "basu-owen"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("found 4 fields"), "{}", stderr(&o));
    let o = pipe(
        &["points", "vdc4", "--count", "2"],
        &["map", "low-distortion"],
    );
    assert_eq!(o.status.code(), Some(1));
    // `set index` must be integers of the grammar.
    for line in ["x 0 5", "0 -1 5", "0 01 5"] {
        let o = run(&["map", "basu-owen"], &format!("{line}\n"));
        assert_eq!(o.status.code(), Some(1), "{line}");
        assert!(
            stderr(&o).starts_with("trisample: <stdin>: line 1: "),
            "{line}"
        );
    }
    // The help says so.
    let help = stdout(&run(&["points", "--help"], ""));
    assert!(help.contains("| trisample"), "{help}");
    let help = stdout(&run(&["map", "--help"], ""));
    assert!(help.contains("set index"), "{help}");
}

/// The options a command's `--help` lists: the words starting with `--` at the start of
/// an indented line.
fn listed_options(help: &str) -> Vec<String> {
    help.lines()
        .filter_map(|l| {
            let l = l.trim_start();
            let l = l.strip_prefix("-h, ").unwrap_or(l);
            l.starts_with("--").then(|| {
                l.split([' ', '='])
                    .next()
                    .unwrap()
                    .trim_end_matches(',')
                    .to_string()
            })
        })
        .collect()
}

#[cfg_attr(miri, ignore = "spawns a process")]
#[test]
fn usage_texts_fit_their_commands() {
    let top = stdout(&run(&["--help"], ""));
    // The usage block (up to `commands:`) has a form for every command, `--version` too.
    let usage: String = top
        .lines()
        .take_while(|l| *l != "commands:")
        .collect::<Vec<_>>()
        .join("\n");
    assert!(usage.starts_with("usage: trisample <command>"), "{usage}");
    for form in [
        "trisample map|invert <mapping>",
        "trisample points <generator> --count N",
        "trisample mesh --obj FILE --count N",
        "trisample throughput <mapping>",
        "--version",
    ] {
        assert!(usage.contains(form), "{form}: {usage}");
    }
    // Each command's help: its own usage line first, and the options it takes.
    for (command, options) in [
        ("map", &["--tri", "--help"][..]),
        ("invert", &["--tri", "--help"]),
        (
            "points",
            &[
                "--count", "--sets", "--seed", "--cp", "--pixel", "--xor", "--owen2", "--owen4",
                "--help",
            ],
        ),
        (
            "mesh",
            &[
                "--obj",
                "--count",
                "--sets",
                "--seed",
                "--owen4",
                "--exact",
                "--random",
                "--throughput",
                "--help",
            ],
        ),
        ("throughput", &["--count", "--help"]),
    ] {
        for help in [
            run(&[command, "--help"], ""),
            run(&[command, "-h"], ""),
            run(&["help", command], ""),
        ] {
            assert_eq!(help.status.code(), Some(0), "{command}");
            let text = stdout(&help);
            assert!(
                text.starts_with(&format!("usage: trisample {command} ")),
                "{text}"
            );
            let listed = listed_options(&text);
            for o in options {
                assert!(
                    listed.iter().any(|l| l == o),
                    "{command} --help lacks {o}: {listed:?}"
                );
            }
            // Every option it lists is one the command takes.
            for o in &listed {
                let out = run(&[command, o], "");
                assert!(
                    !stderr(&out).contains("unknown option"),
                    "{command} {o}: {}",
                    stderr(&out)
                );
            }
        }
    }
}

#[cfg_attr(miri, ignore = "spawns a process")]
#[test]
fn mesh_help_says_what_x_y_z_are() {
    let text = stdout(&run(&["mesh", "--help"], ""));
    // Before: "... x y z the point" ran into "randomization of set k of K ...".
    assert!(!text.contains("the point\nrandomization"), "{text}");
    assert!(
        text.contains("x y z the point in\nthe file's coordinates"),
        "{text}"
    );
    // Every line of the description ends where a sentence or a list item may.
    let description: Vec<&str> = text
        .lines()
        .skip(1)
        .take_while(|l| *l != "options:")
        .collect();
    assert!(
        description.last().unwrap().ends_with("coordinates"),
        "{description:?}"
    );
}
