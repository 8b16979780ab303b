//! `map basu-owen` and `invert basu-owen`.

use crate::args::parse_sample;
use crate::io::{Failure, exact_decimal_u0f32, fields, for_each_line, parse_barycentric_line};
use trisample::basu_owen;

/// `u32` per line → `b0 b1 b2`.
pub fn map() -> Result<(), Failure> {
    for_each_line(|line, out| {
        let u = parse_sample(fields(line, 1)?[0])?;
        let [b0, b1, b2] = basu_owen::sample(u).to_bits().map(exact_decimal_u0f32);
        writeln!(out, "{b0} {b1} {b2}")?;
        Ok(())
    })
}

/// `b0 b1 b2` per line → `u32`.
///
/// The line is read by [`parse_barycentric_line`] (exact sum checked in decimal).
pub fn invert() -> Result<(), Failure> {
    for_each_line(|line, out| {
        let p = parse_barycentric_line(line)?;
        writeln!(out, "{}", basu_owen::invert(p))?;
        Ok(())
    })
}
