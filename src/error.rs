//! One error type for the whole crate, so that `?` works across families.
//!
//! Every fallible function returns its family's own small error (which says exactly what
//! went wrong and costs a byte or two); each converts into [`Error`] with `From`, so a
//! function that calls a generator, pmj02 and a mapping can return `Result<_, Error>`:
//!
//! ```
//! use trisample::generators::pmj::{self, Variant};
//! use trisample::{Barycentric, Error, LengthMismatch, basu_owen};
//!
//! fn points(out: &mut [Barycentric]) -> Result<(), Error> {
//!     let mut samples = [[0u32; 2]; 16];
//!     let mut scratch = [0u32; 64];
//!     pmj::fill(Variant::Pmj02, 7, &mut samples, &mut scratch)?; // PmjError
//!     let u: [u32; 16] = core::array::from_fn(|i| samples[i][0]);
//!     basu_owen::sample_slice(&u, out)?; // LengthMismatch
//!     Ok(())
//! }
//! let mut out = [basu_owen::sample(0); 16];
//! assert_eq!(points(&mut out), Ok(()));
//! let mut short = [basu_owen::sample(0); 3];
//! assert_eq!(
//!     points(&mut short),
//!     Err(Error::LengthMismatch(LengthMismatch { input: 16, output: 3 }))
//! );
//! ```

use crate::barycentric::BarycentricError;
use crate::batch::LengthMismatch;
use crate::generators::GeneratorError;
use crate::generators::pmj::PmjError;
use crate::mesh::MeshError;
use crate::spherical::SphericalTriangleError;
use crate::triangle::world::TriangleError;

/// Any error of the crate: one variant per family's error type, each with `From`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[non_exhaustive]
pub enum Error {
    /// A batch call's input and output slices differ in length.
    LengthMismatch(LengthMismatch),
    /// A `Barycentric` constructor refused its coordinates.
    Barycentric(BarycentricError),
    /// A generator could not produce what was asked.
    Generator(GeneratorError),
    /// pmj02 / pmj02bn could not be generated.
    Pmj(PmjError),
    /// Three vertices do not make a world-space triangle.
    Triangle(TriangleError),
    /// Three directions do not make a spherical triangle.
    SphericalTriangle(SphericalTriangleError),
    /// A mesh cannot be prepared or sampled as asked.
    Mesh(MeshError),
}

macro_rules! from {
    ($($variant:ident($ty:ty)),* $(,)?) => {
        $(impl From<$ty> for Error {
            fn from(e: $ty) -> Self {
                Self::$variant(e)
            }
        })*

        impl core::fmt::Display for Error {
            fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
                match self {
                    $(Self::$variant(e) => core::fmt::Display::fmt(e, f),)*
                }
            }
        }

        impl core::error::Error for Error {
            fn source(&self) -> Option<&(dyn core::error::Error + 'static)> {
                match self {
                    $(Self::$variant(e) => Some(e),)*
                }
            }
        }
    };
}

from!(
    LengthMismatch(LengthMismatch),
    Barycentric(BarycentricError),
    Generator(GeneratorError),
    Pmj(PmjError),
    Triangle(TriangleError),
    SphericalTriangle(SphericalTriangleError),
    Mesh(MeshError),
);

#[cfg(test)]
mod tests {
    extern crate std;
    use super::*;
    use std::string::ToString;

    #[test]
    fn every_family_error_converts_and_keeps_its_message_and_source() {
        let cases: [(Error, std::string::String); 7] = [
            (
                LengthMismatch {
                    input: 1,
                    output: 2,
                }
                .into(),
                LengthMismatch {
                    input: 1,
                    output: 2,
                }
                .to_string(),
            ),
            (
                BarycentricError::Vertex.into(),
                BarycentricError::Vertex.to_string(),
            ),
            (
                GeneratorError::IndexOverflow.into(),
                GeneratorError::IndexOverflow.to_string(),
            ),
            (
                PmjError::UnsupportedCount(3).into(),
                PmjError::UnsupportedCount(3).to_string(),
            ),
            (
                TriangleError::NonFinite.into(),
                TriangleError::NonFinite.to_string(),
            ),
            (
                SphericalTriangleError::ZeroLength.into(),
                SphericalTriangleError::ZeroLength.to_string(),
            ),
            (MeshError::ZeroArea.into(), MeshError::ZeroArea.to_string()),
        ];
        for (e, message) in cases {
            assert_eq!(e.to_string(), message);
            assert_eq!(core::error::Error::source(&e).unwrap().to_string(), message);
        }
    }
}
