//! Mappings from samples to points of the reference triangle `A = (1, 0)`,
//! `B = (0, 1)`, `C = (0, 0)`, each with its inverse.
//!
//! # Example
//!
//! ```
//! use trisample::triangle::mapping::{LowDistortion, Mapping};
//!
//! // Every family through one trait (see `mapping`), or through its module's functions.
//! let b = LowDistortion::sample([1 << 31, 1 << 30]);
//! assert_eq!(b, trisample::low_distortion::sample([1 << 31, 1 << 30]));
//! ```

pub mod basu_owen;
pub mod light_choice;
pub mod low_distortion;
pub mod mapping;
pub mod square_root;
pub mod vertices;
pub mod world;

/// The density of a uniform distribution over the reference triangle with respect to
/// area in `(b0, b1)`: `1 / area = 2`. Every planar mapping here is measure-preserving,
/// so each family's `pdf` returns this.
pub const UNIFORM_DENSITY: f32 = 2.0;
