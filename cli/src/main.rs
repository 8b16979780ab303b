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
//! trisample points vdc4 --count 16 | trisample map basu-owen
//! trisample --help   # also `map --help`, `points --help`, …; `trisample --version`
//! ```
//!
//! (From a clone without installing: `cargo run --release -p trisample-cli -- …`.)
//!
//! The command line is read with `lexopt` (small, no proc macros, so the cold build is
//! the library's and a few seconds more); the numbers on it and on the input lines follow one grammar
//! (`args.rs`). Input is read line by line from stdin; a line may start with the
//! `set index` that `trisample points` prints, so that its output pipes into `map`.
//! Every error message starts with `trisample: ` and quotes at most 40 characters of a
//! token. A malformed or out-of-range line stops the tool with
//! `trisample: <stdin>: line N: <problem>` on stderr and exit status 1. A usage error
//! names what was wrong (and what was expected) on stderr and exits with status 2;
//! `--help` (or `-h`) on any command prints its usage to stdout and exits with 0.
//! Output is streamed (memory does not grow with `--count` or the input). A closed
//! stdout (the reader has gone, as in `trisample ... | head`) ends the tool quietly with
//! status 0; any other write error prints `trisample: error writing to standard output:
//! <reason>` and exits with 1. Nothing prints with `print!`/`eprint!`, which panic when
//! the write fails.
//! Fixed-point values are printed as exact decimals (a 0.32 value has at most 32
//! fractional digits), so the output can be parsed back without loss.

mod args;
mod basu_owen_cmd;
mod io;
mod mappings_cmd;
mod mesh_cmd;
mod points_cmd;
mod throughput_cmd;

use args::{Args, Error, Next, shown};
use std::process::ExitCode;

const USAGE: &str = concat!(
    "usage: trisample <command> [<argument>] [options]
       trisample map|invert <mapping> [--tri \"ax ay az bx by bz cx cy cz\"] < input
       trisample points <generator> --count N [options]
       trisample mesh --obj FILE --count N [options]
       trisample throughput <mapping> [--count N]
       trisample --help | --version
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
  points <generator>   print sample points, `set index u...`; they pipe into `map`:
                       `trisample points vdc4 --count 16 | trisample map basu-owen`
  throughput <mapping> [--count N]
                       time the slice form over N generated inputs (default 2^20), print
                       `ns_per_sample X` last; mappings: basu-owen, basu-owen-f32,
                       square-root, square-root-f32, low-distortion, low-distortion-f32,
                       arvo, spherical-basu-owen (both on the octant)
  mesh --obj FILE --count N [--sets K] [--seed S] [--owen4 | --exact | --random]
                       points on a whole OBJ mesh, `set index triangle b0 b1 b2 x y z`
  help [<command>]     this text, or the command's (also `--help` or `-h` after it)
options: -h, --help (this text), -V, --version (print `trisample <version>`)
",
    include_str!("numbers_help.txt"),
    "
errors start with `trisample: `; a bad input line exits with status 1
(`trisample: <stdin>: line N: ...`), a bad command line with status 2"
);

/// The commands, in the order the usage lists them.
const COMMANDS: &[&str] = &["map", "invert", "points", "throughput", "mesh", "help"];

/// A usage error: what was wrong, then where to read the usage; exit status 2.
fn usage_error(message: &str, help: &str) -> ExitCode {
    io::eprint_line(&format!("trisample: {message}\nrun `{help}` for the usage"));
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
            io::eprint_line(&format!("trisample: {message}"));
            ExitCode::from(1)
        }
    }
}

/// Prints a text to stdout: status 0, or the write error's.
fn print(text: &str) -> ExitCode {
    match io::print_text(text.trim_end()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(f) => failure(f),
    }
}

/// A command's usage text.
fn usage_of(command: &str) -> &'static str {
    match command {
        "map" => mappings_cmd::MAP_USAGE,
        "invert" => mappings_cmd::INVERT_USAGE,
        "points" => points_cmd::USAGE,
        "mesh" => mesh_cmd::USAGE,
        "throughput" => throughput_cmd::USAGE,
        _ => USAGE,
    }
}

fn main() -> ExitCode {
    let mut parser = lexopt::Parser::from_env();
    let mut top = Args {
        parser: &mut parser,
        context: "trisample".into(),
    };
    let unknown = |what: &str| {
        usage_error(
            &format!("{what}; expected one of: {}", COMMANDS.join(", ")),
            "trisample --help",
        )
    };
    let command = match top.next() {
        Ok(None) => return unknown("missing the command"),
        Ok(Some(Next::Help)) => return print(USAGE),
        Ok(Some(Next::Flag(f))) if f == "--version" || f == "-V" => {
            return match top.next() {
                Ok(None) => print(concat!("trisample ", env!("CARGO_PKG_VERSION"))),
                Ok(Some(Next::Flag(a) | Next::Value(a))) => usage_error(
                    &format!("--version takes no argument (got {})", shown(&a)),
                    "trisample --help",
                ),
                Ok(Some(Next::Help)) => print(USAGE),
                Err(_) => usage_error("--version takes no argument", "trisample --help"),
            };
        }
        Ok(Some(Next::Flag(f))) => {
            return unknown(&format!("unknown option {} before the command", shown(&f)));
        }
        Ok(Some(Next::Value(v))) => v,
        Err(Error::Usage(m)) => return usage_error(&m, "trisample --help"),
        Err(_) => return unknown("unreadable command line"),
    };
    let mut args = Args {
        parser: &mut parser,
        context: command.clone(),
    };
    let result = match command.as_str() {
        "help" => {
            return match args.next() {
                Ok(None) => print(USAGE),
                Ok(Some(Next::Value(c))) if COMMANDS.contains(&c.as_str()) => print(usage_of(&c)),
                Ok(Some(Next::Value(a) | Next::Flag(a))) => usage_error(
                    &format!(
                        "help: unknown command {}; expected one of: {}",
                        shown(&a),
                        COMMANDS.join(", ")
                    ),
                    "trisample --help",
                ),
                Ok(Some(Next::Help)) => print(USAGE),
                Err(_) => print(USAGE),
            };
        }
        "map" | "invert" => mappings_cmd::run(&command, &mut args),
        "points" => points_cmd::run(&mut args),
        "mesh" => mesh_cmd::run(&mut args),
        "throughput" => throughput_cmd::run(&mut args),
        other => return unknown(&format!("unknown command {}", shown(other))),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(Error::Help) => print(usage_of(&command)),
        Err(Error::Usage(message)) => usage_error(&message, &format!("trisample {command} --help")),
        Err(Error::Run(f)) => failure(f),
    }
}
