//! Slice forms: on equal lengths exactly the scalar results; on different lengths
//! `LengthError` with both lengths and the output untouched.

use trisample::LengthError;

/// Runs `batch(input, out)` on an output of `out_len` elements prefilled with each of
/// two different `fills` (so an output that happens to equal one fill cannot hide a
/// write), and checks the slice contract against `scalar`.
pub fn check<I: Copy + core::fmt::Debug, O: Copy + PartialEq + core::fmt::Debug>(
    input: &[I],
    out_len: usize,
    fills: [O; 2],
    batch: impl Fn(&[I], &mut [O]) -> Result<(), LengthError>,
    scalar: impl Fn(I) -> O,
) {
    assert_ne!(fills[0], fills[1]);
    for fill in fills {
        let mut out = vec![fill; out_len];
        let result = batch(input, &mut out);
        if input.len() == out_len {
            assert_eq!(result, Ok(()));
            for (&i, o) in input.iter().zip(&out) {
                assert_eq!(*o, scalar(i), "input {i:?}");
            }
        } else {
            let expected = LengthError {
                needed: input.len(),
                given: out_len,
            };
            assert_eq!(result, Err(expected));
            assert!(out.iter().all(|o| *o == fill), "output written on mismatch");
        }
    }
}
