//! Issue 20: what `sample` does when its standard output goes away or fills up, and
//! that its memory does not grow with `--count`.
//!
//! - A closed stdout (EPIPE, as `trisample ... | head -c1`) ends the program quietly with
//!   status 0, as `yes | head` does.
//! - Any other write error (`/dev/full`: ENOSPC) prints one line naming the output and
//!   exits 1; it never panics and never blames an input line.
//! - Every command streams: under a 1.5 GB address-space limit, `mesh` with 4·10^8
//!   points (every mode) starts printing and ends quietly when the reader goes away.

mod common;

use common::sample_tool;
use std::io::{Read, Write};
use std::path::PathBuf;
use std::process::{Command, Output, Stdio};

fn write_obj(name: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("trisample-output-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

/// A square of two triangles and a third one, off to the side.
const MESH: &str = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 3 0 0\nv 2 1 1\n\
                    f 1 2 3 4\nf 5 6 7\n";

/// 200,000 lines of u32 samples: far more output than any pipe or buffer holds.
fn many_samples() -> String {
    (0..200_000u32)
        .map(|i| format!("{}\n", i.wrapping_mul(2_654_435_769)))
        .collect()
}

/// Every command, each producing more output than a pipe buffer holds (or its whole
/// report), with the stdin it reads.
fn commands(obj: &str) -> Vec<(Vec<String>, String)> {
    let args = |a: &[&str]| a.iter().map(|s| s.to_string()).collect::<Vec<_>>();
    let samples = many_samples();
    let barycentric = "0.25 0.5 0.25\n".repeat(100_000);
    let pairs: String = (0..100_000u32)
        .map(|i| format!("{i} {}\n", i ^ 77))
        .collect();
    let octant = "1 0 0 0 1 0 0 0 1";
    vec![
        (args(&["--help"]), String::new()),
        (args(&["help"]), String::new()),
        (args(&["map", "--help"]), String::new()),
        (args(&["points", "--help"]), String::new()),
        (args(&["mesh", "--help"]), String::new()),
        (args(&["throughput", "--help"]), String::new()),
        (args(&["map", "basu-owen"]), samples.clone()),
        (args(&["invert", "basu-owen"]), barycentric.clone()),
        (args(&["map", "square-root"]), pairs.clone()),
        (args(&["invert", "low-distortion"]), barycentric),
        (args(&["map", "spherical", "--tri", octant]), pairs),
        (
            args(&["map", "spherical-basu-owen", "--tri", octant]),
            samples,
        ),
        (
            args(&["points", "vdc4", "--count", "300000"]),
            String::new(),
        ),
        (
            args(&["points", "pmj02", "--count", "65536"]),
            String::new(),
        ),
        (
            args(&["points", "lattice", "--count", "100000"]),
            String::new(),
        ),
        (
            args(&["throughput", "basu-owen", "--count", "100000"]),
            String::new(),
        ),
        (
            args(&["mesh", "--obj", obj, "--count", "100000"]),
            String::new(),
        ),
        (
            args(&["mesh", "--obj", obj, "--count", "100000", "--exact"]),
            String::new(),
        ),
        (
            args(&["mesh", "--obj", obj, "--count", "1000", "--throughput"]),
            String::new(),
        ),
    ]
}

/// Runs `args` with `stdout` as its standard output, feeding `stdin` from a thread (the
/// tool may stop reading early).
fn run_with_stdout(args: &[String], stdin: String, stdout: Stdio) -> Output {
    let mut child = Command::new(sample_tool())
        .args(args)
        .stdin(Stdio::piped())
        .stdout(stdout)
        .stderr(Stdio::piped())
        .spawn()
        .expect("the sample example is built by `cargo test`");
    let mut input = child.stdin.take().unwrap();
    let feeder = std::thread::spawn(move || {
        let _ = input.write_all(stdin.as_bytes());
    });
    let out = child.wait_with_output().unwrap();
    feeder.join().unwrap();
    out
}

#[test]
fn a_closed_stdout_ends_every_command_quietly_with_status_0() {
    let obj = write_obj("closed.obj", MESH);
    for (args, stdin) in commands(obj.to_str().unwrap()) {
        // The read end is closed before the tool starts: its first write gets EPIPE.
        let (reader, writer) = std::io::pipe().unwrap();
        drop(reader);
        let out = run_with_stdout(&args, stdin, writer.into());
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(0), "{args:?}: {stderr}");
        assert!(stderr.is_empty(), "{args:?} wrote to stderr: {stderr}");
    }
}

#[test]
fn a_reader_that_stops_early_ends_every_command_quietly() {
    // `trisample ... | head -c1`: the reader takes one byte, then goes away.
    let obj = write_obj("early.obj", MESH);
    for (args, stdin) in commands(obj.to_str().unwrap()) {
        let (mut reader, writer) = std::io::pipe().unwrap();
        let mut child = Command::new(sample_tool())
            .args(&args)
            .stdin(Stdio::piped())
            .stdout(writer)
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        let mut input = child.stdin.take().unwrap();
        let feeder = std::thread::spawn(move || {
            let _ = input.write_all(stdin.as_bytes());
        });
        let mut byte = [0u8; 1];
        let _ = reader.read(&mut byte);
        drop(reader);
        let out = child.wait_with_output().unwrap();
        feeder.join().unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(0), "{args:?}: {stderr}");
        assert!(stderr.is_empty(), "{args:?} wrote to stderr: {stderr}");
    }
}

#[test]
fn a_full_stdout_is_one_line_naming_the_output_and_status_1() {
    let Ok(full) = std::fs::OpenOptions::new().write(true).open("/dev/full") else {
        eprintln!("no /dev/full on this system: skipped");
        return;
    };
    let obj = write_obj("full.obj", MESH);
    for (args, stdin) in commands(obj.to_str().unwrap()) {
        let out = run_with_stdout(&args, stdin, full.try_clone().unwrap().into());
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{args:?}: {stderr}");
        assert_eq!(
            stderr, "trisample: error writing to standard output: No space left on device\n",
            "{args:?}"
        );
    }
}

#[test]
fn a_failed_write_is_not_blamed_on_an_input_line() {
    // Before the fix, a broken pipe during `map` read "line 709: Broken pipe".
    let Ok(full) = std::fs::OpenOptions::new().write(true).open("/dev/full") else {
        return;
    };
    let args = ["map".to_string(), "basu-owen".to_string()];
    let out = run_with_stdout(&args, many_samples(), full.into());
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!stderr.contains("line"), "{stderr}");
    assert_eq!(out.status.code(), Some(1), "{stderr}");
}

/// `args` run under an address-space limit of `bytes` (prlimit, else the shell's
/// `ulimit -v`), or `None` when neither is available.
fn limited(bytes: u64, args: &[&str]) -> Option<Command> {
    let tool = sample_tool();
    if Command::new("prlimit").arg("--version").output().is_ok() {
        let mut c = Command::new("prlimit");
        c.arg(format!("--as={bytes}"))
            .arg("--")
            .arg(tool)
            .args(args);
        return Some(c);
    }
    if Command::new("sh")
        .arg("-c")
        .arg("ulimit -v")
        .output()
        .is_ok()
    {
        let mut c = Command::new("sh");
        c.arg("-c")
            .arg(format!("ulimit -v {} && exec \"$0\" \"$@\"", bytes / 1024))
            .arg(tool)
            .args(args);
        return Some(c);
    }
    None
}

/// Runs `args` under the limit, reads `take` bytes of its output, closes the pipe and
/// returns the exit status and stderr.
fn run_limited(bytes: u64, args: &[&str], take: usize) -> Option<(Option<i32>, String, usize)> {
    let mut c = limited(bytes, args)?;
    let mut child = c
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut stdout = child.stdout.take().unwrap();
    let mut buf = vec![0u8; take];
    let mut got = 0;
    while got < take {
        match stdout.read(&mut buf[got..]) {
            Ok(0) | Err(_) => break,
            Ok(n) => got += n,
        }
    }
    drop(stdout);
    let out = child.wait_with_output().unwrap();
    Some((
        out.status.code(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
        got,
    ))
}

const LIMIT: u64 = 1_500_000_000;

#[test]
fn mesh_streams_4e8_points_in_every_mode_under_a_1_5_gb_limit() {
    let obj = write_obj("big.obj", MESH);
    let obj = obj.to_str().unwrap();
    for mode in [&[][..], &["--owen4"], &["--random"], &["--exact"]] {
        let mut args = vec!["mesh", "--obj", obj, "--count", "400000000", "--sets", "2"];
        args.extend_from_slice(mode);
        let Some((code, stderr, got)) = run_limited(LIMIT, &args, 1 << 20) else {
            eprintln!("neither prlimit nor sh: skipped");
            return;
        };
        assert_eq!(got, 1 << 20, "{mode:?}: output stopped early: {stderr}");
        assert_eq!(code, Some(0), "{mode:?}: {stderr}");
        assert!(stderr.is_empty(), "{mode:?}: {stderr}");
    }
    // The largest count the usage allows: it starts printing at once too.
    let args = ["mesh", "--obj", obj, "--count", "4294967296", "--exact"];
    let (code, stderr, got) = run_limited(LIMIT, &args, 1 << 16).unwrap();
    assert_eq!((code, got), (Some(0), 1 << 16), "{stderr}");
}

#[test]
fn timing_modes_use_fixed_buffers() {
    // 200 MB is below what buffers of one entry per point need here (230 to 340 MB;
    // the tool's own image and its fixed chunks need a few tens of MB).
    let obj = write_obj("timed.obj", MESH);
    let obj = obj.to_str().unwrap();
    for args in [
        &["throughput", "basu-owen", "--count", "16777216"][..],
        &["throughput", "square-root", "--count", "8388608"],
        &["mesh", "--obj", obj, "--count", "8388608", "--throughput"],
        &[
            "mesh",
            "--obj",
            obj,
            "--count",
            "8388608",
            "--throughput",
            "--exact",
        ],
    ] {
        let Some((code, stderr, _)) = run_limited(200_000_000, args, 1 << 12) else {
            return;
        };
        assert_eq!(code, Some(0), "{args:?}: {stderr}");
        assert!(stderr.is_empty(), "{args:?}: {stderr}");
    }
}
