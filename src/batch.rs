//! The one slice adapter every batch form uses: a scalar map applied element-wise.
//!
//! Keeping a single loop here means a batch form cannot drift from its scalar form, and
//! the plain `zip` loop over an inlined, branch-free scalar body is what the compiler
//! auto-vectorizes. (One exception: `basu_owen::sample_slice` has its own blocked
//! loop, faster by computing in 16-bit lanes; it is tested equal to the scalar map on
//! every `u32`.)

/// A caller's buffer has the wrong length: the crate's one length and capacity error.
///
/// A batch call's output must be exactly as long as its input (`needed` is the input's
/// length); a table, scratch buffer or fixed capacity must hold at least `needed`
/// elements (counts beyond `usize` saturate at `usize::MAX`). Nothing is written then.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct LengthError {
    /// The length the call needs.
    pub needed: usize,
    /// The length it was given.
    pub given: usize,
}

impl core::fmt::Display for LengthError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        write!(
            f,
            "a buffer of {} elements where {} are needed",
            self.given, self.needed
        )
    }
}

impl core::error::Error for LengthError {}

/// `Ok` when a batch call's output is as long as its input (`needed` is the input's
/// length, `given` the output's), the check every batch form makes before writing.
#[inline]
pub(crate) const fn same_length(needed: usize, given: usize) -> Result<(), LengthError> {
    if needed == given {
        Ok(())
    } else {
        Err(LengthError { needed, given })
    }
}

/// `out[i] = f(input[i])` for every `i`, or [`LengthError`] (writing nothing) when
/// the lengths differ.
#[inline]
pub(crate) fn map_slice<I: Copy, O>(
    input: &[I],
    out: &mut [O],
    f: impl Fn(I) -> O,
) -> Result<(), LengthError> {
    same_length(input.len(), out.len())?;
    for (o, &i) in out.iter_mut().zip(input) {
        *o = f(i);
    }
    Ok(())
}
