//! One error type for the whole crate, so that `?` works across families.
//!
//! Every fallible function returns its family's own small error (which says exactly what
//! went wrong and costs a byte or two); each converts into [`Error`] with `From`, so a
//! function that calls a generator, pmj02 and a mapping can return `Result<_, Error>`:
//!
//! ```
//! use trisample::generators::pmj::{self, Variant};
//! use trisample::{Barycentric, BasuOwen, Error, LengthError, Mapping, basu_owen};
//!
//! fn points(out: &mut [Barycentric]) -> Result<(), Error> {
//!     let mut samples = [[0u32; 2]; 16];
//!     let mut scratch = [0u32; 64];
//!     pmj::points_into(&mut samples, &mut scratch, Variant::Pmj02, 7)?; // PmjError
//!     let u: [u32; 16] = core::array::from_fn(|i| samples[i][0]);
//!     BasuOwen::sample_slice(&u, out)?; // LengthError
//!     Ok(())
//! }
//! let mut out = [Barycentric::CENTROID; 16];
//! assert_eq!(points(&mut out), Ok(()));
//! let mut short = [Barycentric::CENTROID; 3];
//! assert_eq!(
//!     points(&mut short),
//!     Err(Error::Length(LengthError { needed: 16, given: 3 }))
//! );
//! ```

use crate::barycentric::BarycentricError;
use crate::batch::LengthError;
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
    /// A buffer has the wrong length: a batch call's output, a table or a scratch buffer.
    Length(LengthError),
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

        // Display is the family error's message, so `source` is the family error's
        // own source (none today), not the family error: an error report would print
        // its message twice otherwise.
        impl core::error::Error for Error {
            fn source(&self) -> Option<&(dyn core::error::Error + 'static)> {
                match self {
                    $(Self::$variant(e) => core::error::Error::source(e),)*
                }
            }
        }
    };
}

from!(
    Length(LengthError),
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
    fn every_family_error_converts_keeps_its_message_and_does_not_repeat_it_as_source() {
        let cases: [(Error, std::string::String); 7] = [
            (
                LengthError {
                    needed: 1,
                    given: 2,
                }
                .into(),
                LengthError {
                    needed: 1,
                    given: 2,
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
            // Display carries the message, so source() must not repeat it.
            assert!(core::error::Error::source(&e).is_none());
        }
    }
}
