//! Shared helpers of the CLI tests: running the `trisample` tool, and two plain
//! references (copied from the library's `tests/common`, which this package does not
//! share: the CLI is its own workspace member so that it builds without the library's
//! test dependencies).
#![allow(dead_code)]

/// The level-`k` cell of a point given by raw 0.32 coordinates: the floors
/// `(⌊2^k b0⌋, ⌊2^k b1⌋, ⌊2^k b2⌋)`, which identify the cell for interior points.
pub fn level_cell(bits: [u32; 3], k: u32) -> (u32, u32, u32) {
    if k == 0 {
        return (0, 0, 0);
    }
    (
        bits[0] >> (32 - k),
        bits[1] >> (32 - k),
        bits[2] >> (32 - k),
    )
}

/// Base-4 van der Corput, written the slow way: reverse the base-4 digits of `i`.
pub fn van_der_corput_base4_plain(i: u32) -> u32 {
    let mut out = 0u32;
    let mut i = i;
    for _ in 0..16 {
        out = (out << 2) | (i & 3);
        i >>= 2;
    }
    out
}

/// Runs the `trisample` binary with `args`, feeding it `stdin`, and collects its output.
pub fn run_sample_tool(args: &[&str], stdin: &str) -> std::process::Output {
    use std::io::Write;
    use std::process::{Command, Stdio};
    let tool = sample_tool();
    let mut child = Command::new(&tool)
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap_or_else(|e| panic!("{}: {e} (`cargo test` builds the binary)", tool.display()));
    // A usage error exits before reading stdin: a broken pipe here is expected then.
    let _ = child.stdin.take().unwrap().write_all(stdin.as_bytes());
    child.wait_with_output().unwrap()
}

/// The `trisample` binary, which cargo builds for the package's integration tests, or
/// the one `TRISAMPLE_CLI_UNDER_TEST` names (to run the tests against another build,
/// such as an older release's, and see which of them it fails).
pub fn sample_tool() -> std::path::PathBuf {
    match std::env::var_os("TRISAMPLE_CLI_UNDER_TEST") {
        Some(path) => path.into(),
        None => std::path::PathBuf::from(env!("CARGO_BIN_EXE_trisample")),
    }
}
