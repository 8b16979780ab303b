//! `trisample-lab`: the measurements of trisample, apart from the library.
//!
//! This crate has no code of its own. It holds the speed benches (`benches/`), the report
//! (the binary `src/bin/report/`) and the pmj timing (`examples/pmj_timing.rs`), so that their
//! dependencies (criterion, openqmc-rs, sobol_burley, png, indicatif, serde_json) are
//! not dev-dependencies of the library and a user's first `cargo run` or `cargo test`
//! does not build them. `build.rs` compiles the C++ of Pharr's note for `benches/regimes.rs` (g++). See `docs/BENCHMARKS.md` and `docs/report.md`.
//!
//! ```text
//! cargo bench -p trisample-lab --bench time
//! cargo bench -p trisample-lab --bench instructions
//! cargo bench -p trisample-lab --bench regimes
//! cargo run --release -p trisample-lab --bin report -- --quick
//! cargo run --release -p trisample-lab --example pmj_timing
//! ```
#![forbid(unsafe_code)]
