//! The low-discrepancy spherical sampler (described in the [module docs](super)).

use super::SphericalTriangle;
use crate::batch::{LengthError, map_slice};
use crate::sample_format::sample_from_f64;
use crate::triangle::{basu_owen, low_distortion};
use crate::vector::narrow;

impl SphericalTriangle {
    /// A unit direction in the triangle for one `u32` sample: Basu–Owen point →
    /// low-distortion square → Arvo (see the [module docs](crate::spherical)). Never NaN.
    #[must_use]
    pub fn sample_basu_owen(&self, u: u32) -> [f32; 3] {
        // All 32 bits of the square point: u/2^32 is exact in f64.
        let square = low_distortion::invert(basu_owen::sample(u));
        // The fast path takes the top 24 bits (exact in f32, in [0, 1)).
        let top = square.map(|x| (x >> 8) as f32 * (1.0 / 16_777_216.0));
        let wide = || square.map(|x| f64::from(x) / 4_294_967_296.0);
        match self.fast {
            Some(f) => match f.sample(top) {
                Some(w) => w,
                None => narrow(Self::precise(self.vertices).sample_f64(wide())),
            },
            None => narrow(self.sample_f64(wide())),
        }
    }

    /// The inverse of [`sample_basu_owen`](Self::sample_basu_owen): the `u32` sample
    /// whose cell contains the direction `w`, to the precision the `f32` direction
    /// allows (see the module docs). Zero or non-finite `w` give the sample of `[0, 0]`
    /// in the square.
    #[must_use]
    pub fn invert_basu_owen(&self, w: [f32; 3]) -> u32 {
        // ⌊u·2^32⌋ from ⌊u·2^64⌋: the high word.
        let [u0, u1] = self
            .invert_f64(w)
            .map(|u| (sample_from_f64(u) >> 32) as u32);
        basu_owen::invert(low_distortion::sample([u0, u1]))
    }
}

impl SphericalTriangle {
    /// [`sample`](Self::sample) over a slice: `out[i] = self.sample(samples[i])`.
    ///
    /// # Errors
    /// [`LengthError`] when the lengths differ; `out` is then left untouched.
    pub fn sample_slice(
        &self,
        samples: &[[u32; 2]],
        out: &mut [[f32; 3]],
    ) -> Result<(), LengthError> {
        map_slice(samples, out, |u| self.sample(u))
    }

    /// [`sample_f32`](Self::sample_f32) over a slice: `out[i] = self.sample_f32(samples[i])`.
    ///
    /// # Errors
    /// [`LengthError`] when the lengths differ; `out` is then left untouched.
    pub fn sample_f32_slice(
        &self,
        samples: &[[f32; 2]],
        out: &mut [[f32; 3]],
    ) -> Result<(), LengthError> {
        map_slice(samples, out, |u| self.sample_f32(u))
    }

    /// [`sample_basu_owen`](Self::sample_basu_owen) over a slice.
    ///
    /// # Errors
    /// [`LengthError`] when the lengths differ; `out` is then left untouched.
    pub fn sample_basu_owen_slice(
        &self,
        samples: &[u32],
        out: &mut [[f32; 3]],
    ) -> Result<(), LengthError> {
        map_slice(samples, out, |u| self.sample_basu_owen(u))
    }
}
