// The planar side of the crate: the mapping families (each a public module, re-exported
// at the crate root with the `Mapping` types, the only path to them), world-space
// triangles and barycentric-to-world combination.

pub mod basu_owen;
pub mod low_distortion;
pub(crate) mod mapping;
pub mod square_root;
pub mod vertices;
pub(crate) mod world;

/// The density of a uniform distribution over the reference triangle with respect to
/// area in `(b0, b1)`: `1 / area = 2`. Every planar mapping here is measure-preserving,
/// so each family's `pdf` returns this.
pub const UNIFORM_DENSITY: f32 = 2.0;
