//! The golden vectors of trisample as a `no_std` crate, for the firmware demos and the
//! wasm module. The generator itself is `tests/golden/generator.rs` (the host test
//! includes the same file), so every target runs the same code.
#![no_std]
#![forbid(unsafe_code)]
#![deny(missing_docs)]

#[path = "../../../tests/golden/generator.rs"]
mod generator;

pub use generator::*;
