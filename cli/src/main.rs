//! `trisample`: the command-line face of the crate (`cargo install --path cli`).
//!
//! ```text
//! trisample map basu-owen      < u32 per line  → b0 b1 b2
//! trisample invert basu-owen   < b0 b1 b2      → u32
//! trisample map square-root    < u0 u1         → b0 b1 b2
//! trisample map spherical --tri "1 0 0 0 1 0 0 0 1" < u0 u1 → x y z
//! trisample points vdc4 --count 16 --sets 2 --owen4
//! trisample throughput basu-owen [--count N]
//! trisample mesh --obj bunny.obj --count 1024 --sets 4
//! trisample --help   # also `map --help`, `points --help`, …
//! ```
//!
//! (From a clone without installing: `cargo run --release -p trisample-cli -- …`.)
//!
//! Input is read line by line from stdin. A malformed or out-of-range line stops the
//! tool with `line N: <problem>` on stderr and exit status 1. A usage error names what
//! was wrong (and what was expected) on stderr and exits with status 2; `--help` (or
//! `-h`) on any command prints its usage to stdout and exits with 0.
//! Output is streamed (memory does not grow with `--count` or the input). A closed
//! stdout (the reader has gone, as in `trisample ... | head`) ends the tool quietly with
//! status 0; any other write error prints `trisample: error writing to standard output:
//! <reason>` and exits with 1. Nothing prints with `print!`/`eprint!`, which panic when
//! the write fails.
//! Fixed-point values are printed as exact decimals (a 0.32 value has at most 32
//! fractional digits), so the output can be parsed back without loss.

mod basu_owen_cmd;
mod io;
mod mappings_cmd;
mod mesh_cmd;
mod points_cmd;
mod throughput_cmd;

use std::process::ExitCode;

const USAGE: &str = "usage: trisample <command> <mapping> [options]
commands:
  map basu-owen        read one u32 sample per line, print `b0 b1 b2` (exact decimals)
  invert basu-owen     read `b0 b1 b2` per line (decimals summing to exactly 1), print the u32
  map square-root | low-distortion
                       read `u0 u1` u32 pairs per line, print `b0 b1 b2` (exact decimals)
  invert square-root | low-distortion
                       read `b0 b1 b2` per line (decimals summing to exactly 1), print `u0 u1`
  map spherical --tri \"ax ay az bx by bz cx cy cz\"
                       read `u0 u1` u32 pairs per line, print the unit direction `x y z`
  map spherical-basu-owen --tri \"...\"
                       read one u32 per line, print the unit direction `x y z`
  invert spherical --tri \"...\"
                       read `x y z` per line, print `u0 u1` (u32)
  invert spherical-basu-owen --tri \"...\"
                       read `x y z` per line, print the u32
  points <generator>   print sample points (see `trisample points --help`)
  throughput <mapping> [--count N]
                       time the slice form over N generated inputs (default 2^20), print
                       `ns_per_sample X` last; mappings: basu-owen, basu-owen-f32,
                       square-root, square-root-f32, low-distortion, low-distortion-f32,
                       arvo, spherical-basu-owen (both on the octant)
  mesh --obj FILE --count N [--sets K] [--seed S] [--owen4 | --exact | --random]
                       points on a whole OBJ mesh, `set index triangle b0 b1 b2 x y z`
                       (see `trisample mesh --help`)
  help                 this text (also `--help` or `-h`, after any command)
errors: a bad input line exits with status 1, a bad command line with status 2";

/// The commands, in the order the usage lists them.
const COMMANDS: &[&str] = &["map", "invert", "points", "throughput", "mesh", "help"];

/// What `map` and `invert` accept after the command.
const MAPPINGS: &[&str] = &[
    "basu-owen",
    "square-root",
    "low-distortion",
    "spherical",
    "spherical-basu-owen",
];

/// The mappings that read their triangle from `--tri`.
const SPHERICAL: &[&str] = &["spherical", "spherical-basu-owen"];

fn is_help(arg: &str) -> bool {
    matches!(arg, "--help" | "-h")
}

/// A usage error: what was wrong, then where to read the usage; exit status 2.
fn usage_error(message: &str, help: &str) -> ExitCode {
    io::eprint_line(&format!("{message}\nrun `{help}` for the usage"));
    ExitCode::from(2)
}

/// The exit of a failed run: status 1 with its message, or a quiet 0 when stdout was
/// closed by its reader.
fn failure(f: io::Failure) -> ExitCode {
    match f {
        io::Failure::Output(e) if e.kind() == std::io::ErrorKind::BrokenPipe => ExitCode::SUCCESS,
        io::Failure::Output(e) => {
            io::eprint_line(&format!(
                "trisample: error writing to standard output: {}",
                io::describe(&e)
            ));
            ExitCode::from(1)
        }
        io::Failure::Input(message) => {
            io::eprint_line(&message);
            ExitCode::from(1)
        }
    }
}

/// Prints a usage text to stdout: status 0, or the write error's.
fn help(text: &str) -> ExitCode {
    match io::print_text(text) {
        Ok(()) => ExitCode::SUCCESS,
        Err(f) => failure(f),
    }
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let result = match args.as_slice() {
        [] => {
            return usage_error(
                &format!(
                    "trisample: missing the command; expected one of: {}",
                    COMMANDS.join(", ")
                ),
                "trisample --help",
            );
        }
        ["help" | "--help" | "-h", ..] => return help(USAGE),
        [command @ ("map" | "invert"), rest @ ..] => {
            if rest.iter().any(|a| is_help(a)) || rest == ["help"] {
                return help(USAGE);
            }
            match map_or_invert(command, rest) {
                Ok(result) => result,
                Err(exit) => return exit,
            }
        }
        ["points", rest @ ..] => match points_cmd::run(rest) {
            Ok(()) => Ok(()),
            Err(points_cmd::Error::Run(e)) => Err(e),
            Err(points_cmd::Error::Usage(message)) => {
                return usage_error(&format!("points: {message}"), "trisample points --help");
            }
        },
        ["mesh", rest @ ..] => {
            if rest.iter().any(|a| is_help(a)) || rest == ["help"] {
                return help(mesh_cmd::USAGE);
            }
            match mesh_cmd::run(rest) {
                Ok(()) => Ok(()),
                Err(mesh_cmd::Error::Run(f)) => Err(f),
                Err(mesh_cmd::Error::Usage(message)) => {
                    return usage_error(&format!("mesh: {message}"), "trisample mesh --help");
                }
            }
        }
        ["throughput", rest @ ..] => {
            if rest.iter().any(|a| is_help(a)) || rest == ["help"] {
                return help(throughput_cmd::USAGE);
            }
            match throughput_cmd::run(rest) {
                Ok(()) => Ok(()),
                Err(throughput_cmd::Error::Run(f)) => Err(f),
                Err(throughput_cmd::Error::Usage(message)) => {
                    return usage_error(&message, "trisample throughput --help");
                }
            }
        }
        [other, ..] => {
            return usage_error(
                &format!(
                    "trisample: unknown command '{other}'; expected one of: {}",
                    COMMANDS.join(", ")
                ),
                "trisample --help",
            );
        }
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(f) => failure(f),
    }
}

/// `map`/`invert` with what follows: runs the command, or returns the usage error's exit.
fn map_or_invert(command: &str, rest: &[&str]) -> Result<Result<(), io::Failure>, ExitCode> {
    let help = format!("trisample {command} --help");
    let expected = MAPPINGS.join(", ");
    let Some((&mapping, options)) = rest.split_first() else {
        return Err(usage_error(
            &format!("{command}: missing the mapping; expected one of: {expected}"),
            &help,
        ));
    };
    // `uniform`: 0.1's name for the square-root map, kept as an undocumented alias.
    let mapping = if mapping == "uniform" {
        "square-root"
    } else {
        mapping
    };
    if !MAPPINGS.contains(&mapping) {
        return Err(usage_error(
            &format!("{command}: unknown mapping '{mapping}'; expected one of: {expected}"),
            &help,
        ));
    }
    if !SPHERICAL.contains(&mapping) {
        if let Some(extra) = options.first() {
            return Err(usage_error(
                &format!(
                    "{command} {mapping}: unexpected argument '{extra}' (it takes no options; \
                     the input is read from stdin)"
                ),
                &help,
            ));
        }
        return Ok(match (command, mapping) {
            ("map", "basu-owen") => basu_owen_cmd::map(),
            ("invert", "basu-owen") => basu_owen_cmd::invert(),
            ("map", "square-root") => mappings_cmd::map_planar(&mappings_cmd::SQUARE_ROOT),
            ("map", _) => mappings_cmd::map_planar(&mappings_cmd::LOW_DISTORTION),
            (_, "square-root") => mappings_cmd::invert_planar(&mappings_cmd::SQUARE_ROOT),
            _ => mappings_cmd::invert_planar(&mappings_cmd::LOW_DISTORTION),
        });
    }
    let tri = match options {
        ["--tri", tri] => tri,
        [] => {
            return Err(usage_error(
                &format!(
                    "{command} {mapping}: missing --tri \"ax ay az bx by bz cx cy cz\" \
                     (the triangle's three vertices)"
                ),
                &help,
            ));
        }
        ["--tri"] => {
            return Err(usage_error(
                &format!(
                    "{command} {mapping}: --tri needs a value, \"ax ay az bx by bz cx cy cz\""
                ),
                &help,
            ));
        }
        ["--tri", _, extra, ..] => {
            return Err(usage_error(
                &format!("{command} {mapping}: unexpected argument '{extra}' after --tri"),
                &help,
            ));
        }
        [other, ..] => {
            return Err(usage_error(
                &format!("{command} {mapping}: unknown option '{other}'; expected --tri"),
                &help,
            ));
        }
    };
    let t = match mappings_cmd::parse_triangle(tri) {
        Ok(t) => t,
        Err(e) => return Err(usage_error(&e, &help)),
    };
    Ok(match (command, mapping) {
        ("map", "spherical") => mappings_cmd::map_spherical(&t),
        ("map", _) => mappings_cmd::map_spherical_basu_owen(&t),
        (_, "spherical") => mappings_cmd::invert_spherical(&t),
        _ => mappings_cmd::invert_spherical_basu_owen(&t),
    })
}
