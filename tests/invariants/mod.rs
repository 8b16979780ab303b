//! The documented contract of every public entry point, written once as checks that the
//! property tests (`tests/properties.rs`) and the fuzz targets (`fuzz/`) both drive.
//!
//! Each check takes plain inputs (raw bit patterns, lengths, seeds), calls the library
//! and panics if a documented invariant fails. Nothing here trusts the code under test:
//! the expected values come from the documentation, restated in plain arithmetic (exact
//! integer or `f64` reference computations, floors of coordinates, reference inverses).
//!
//! To cover a new entry point: add a check here (in the file of its family), call it
//! from one `proptest!` in `tests/properties.rs` and one variant of a fuzz target enum
//! (`fuzz/src/lib.rs`), and call the function in `platforms/no-panic/src/main.rs`.
#![allow(dead_code)]

pub mod area;
pub mod barycentric;
pub mod basu_owen;
pub mod bits;
pub mod generators;
pub mod low_distortion;
pub mod mesh;
pub mod sample_format;
pub mod sequences;
pub mod slices;
pub mod spherical;
pub mod square_root;
pub mod vertices;
