#![doc = include_str!("../README.md")]
#![no_std]
#![forbid(unsafe_code)]
#![deny(missing_docs)]

// Only the `std` feature links std, for its float intrinsics (`float_math`).
#[cfg(feature = "std")]
extern crate std;

mod barycentric;
mod batch;
pub mod bits;
mod error;
mod float_math;
pub mod generators;
mod geometry;
pub mod light_sampling;
pub mod mesh;
mod sample_format;
pub mod spherical;
pub mod triangle;

pub use barycentric::{Barycentric, Barycentric64, BarycentricError};
pub use batch::LengthError;
pub use error::Error;
pub use fixed;
/// The `heapless` the generators' `heapless::Vec` helpers use (version 0.9), so that a
/// crate on another `heapless` can name the same types.
pub use heapless;
pub use mesh::{Mesh, MeshError, MeshSample};
pub use sample_format::{sample_from_f32, sample_from_f64, sample_to_f32};
pub use triangle::mapping::{BasuOwen, BasuOwen64, LowDistortion, Mapping, SquareRoot};
pub use triangle::world::{FixedTriangle, Triangle, TriangleError};
pub use triangle::{basu_owen, light_choice, low_distortion, square_root, vertices};
