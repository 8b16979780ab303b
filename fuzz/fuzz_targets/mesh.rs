//! Fuzz target: every entry point in `trisample_fuzz::Mesh` against its contract.
#![no_main]

libfuzzer_sys::fuzz_target!(|op: trisample_fuzz::Mesh| op.check());
