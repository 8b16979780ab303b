//! Fuzz target: `Triangle`, `FixedTriangle` and `Mesh` areas against exact rational
//! arithmetic (`tests/invariants/area.rs`), on raw f32 bit patterns and any i32.
#![no_main]

libfuzzer_sys::fuzz_target!(|op: trisample_fuzz::Area| op.check());
