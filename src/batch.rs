//! The one slice adapter every batch form uses: a scalar map applied element-wise.
//!
//! Keeping a single loop here means a batch form cannot drift from its scalar form, and
//! the plain `zip` loop over an inlined, branch-free scalar body is what the compiler
//! auto-vectorizes. (One exception: `basu_owen::sample_slice` has its own blocked
//! loop, faster by computing in 16-bit lanes; it is tested equal to the scalar map on
//! every `u32`.)

/// The input and output slices of a batch call had different lengths.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct LengthMismatch {
    /// Length of the input slice.
    pub input: usize,
    /// Length of the output slice.
    pub output: usize,
}

impl core::fmt::Display for LengthMismatch {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        write!(
            f,
            "input has {} elements but output has room for {}",
            self.input, self.output
        )
    }
}

impl core::error::Error for LengthMismatch {}

/// `out[i] = f(input[i])` for every `i`, or [`LengthMismatch`] (writing nothing) when
/// the lengths differ.
#[inline]
pub(crate) fn map_slice<I: Copy, O>(
    input: &[I],
    out: &mut [O],
    f: impl Fn(I) -> O,
) -> Result<(), LengthMismatch> {
    if input.len() != out.len() {
        return Err(LengthMismatch {
            input: input.len(),
            output: out.len(),
        });
    }
    for (o, &i) in out.iter_mut().zip(input) {
        *o = f(i);
    }
    Ok(())
}
