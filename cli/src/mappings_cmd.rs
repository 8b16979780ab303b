//! `map`/`invert` for `square-root`, `low-distortion`, `spherical` and
//! `spherical-basu-owen`.

use crate::io::{
    Failure, LineFail, exact_decimal_u0f32, fields, for_each_line, parse_barycentric_line,
    parse_finite_f32, parse_u32,
};
use trisample::spherical::SphericalTriangle;
use trisample::{Barycentric, low_distortion, sample_from_f32, sample_to_f32, square_root};

/// A planar triangle mapping: `[u32; 2]` ↔ [`Barycentric`].
pub struct Planar {
    pub sample: fn([u32; 2]) -> Barycentric,
    pub invert: fn(Barycentric) -> [u32; 2],
}

pub const SQUARE_ROOT: Planar = Planar {
    sample: square_root::sample,
    invert: square_root::invert,
};

pub const LOW_DISTORTION: Planar = Planar {
    sample: low_distortion::sample,
    invert: low_distortion::invert,
};

fn parse_pair(line: &str) -> Result<[u32; 2], String> {
    let f = fields(line, 2)?;
    Ok([parse_u32(f[0])?, parse_u32(f[1])?])
}

/// `u0 u1` per line → `b0 b1 b2` (exact decimals).
pub fn map_planar(m: &Planar) -> Result<(), Failure> {
    for_each_line(|line, out| {
        let [b0, b1, b2] = (m.sample)(parse_pair(line)?)
            .to_bits()
            .map(exact_decimal_u0f32);
        writeln!(out, "{b0} {b1} {b2}")?;
        Ok(())
    })
}

/// `b0 b1 b2` per line (decimals summing to exactly 1) → `u0 u1`.
pub fn invert_planar(m: &Planar) -> Result<(), Failure> {
    for_each_line(|line, out| {
        let [u0, u1] = (m.invert)(parse_barycentric_line(line)?);
        writeln!(out, "{u0} {u1}")?;
        Ok(())
    })
}

/// `--tri "ax ay az bx by bz cx cy cz"` → the spherical triangle, or the reason not.
pub fn parse_triangle(arg: &str) -> Result<SphericalTriangle, String> {
    let f = fields(arg, 9).map_err(|e| format!("--tri: {e}"))?;
    let v: Vec<f32> = f
        .iter()
        .map(|s| parse_finite_f32(s))
        .collect::<Result<_, _>>()
        .map_err(|e| format!("--tri: {e}"))?;
    SphericalTriangle::new([[v[0], v[1], v[2]], [v[3], v[4], v[5]], [v[6], v[7], v[8]]])
        .map_err(|e| format!("--tri: {e}"))
}

fn write_direction(out: &mut dyn std::io::Write, w: [f32; 3]) -> Result<(), LineFail> {
    // `{}` on f32 prints the shortest decimal that parses back to the same f32.
    writeln!(out, "{} {} {}", w[0], w[1], w[2])?;
    Ok(())
}

fn parse_direction(line: &str) -> Result<[f32; 3], String> {
    let f = fields(line, 3)?;
    let w = [
        parse_finite_f32(f[0])?,
        parse_finite_f32(f[1])?,
        parse_finite_f32(f[2])?,
    ];
    if w == [0.0; 3] {
        return Err("the zero vector has no direction".into());
    }
    Ok(w)
}

/// `u0 u1` u32 pairs per line (read as `f32` by `sample_to_f32`) → `x y z`.
pub fn map_spherical(t: &SphericalTriangle) -> Result<(), Failure> {
    for_each_line(|line, out| write_direction(out, t.sample(parse_pair(line)?.map(sample_to_f32))))
}

/// `x y z` per line → `u0 u1` as u32 (`sample_from_f32` of the inverse).
pub fn invert_spherical(t: &SphericalTriangle) -> Result<(), Failure> {
    for_each_line(|line, out| {
        let [u0, u1] = t.invert(parse_direction(line)?).map(sample_from_f32);
        writeln!(out, "{u0} {u1}")?;
        Ok(())
    })
}

/// One u32 per line → `x y z`.
pub fn map_spherical_basu_owen(t: &SphericalTriangle) -> Result<(), Failure> {
    for_each_line(|line, out| {
        let u = parse_u32(fields(line, 1)?[0])?;
        write_direction(out, t.sample_basu_owen(u))
    })
}

/// `x y z` per line → the u32 sample.
pub fn invert_spherical_basu_owen(t: &SphericalTriangle) -> Result<(), Failure> {
    for_each_line(|line, out| {
        let u = t.invert_basu_owen(parse_direction(line)?);
        writeln!(out, "{u}")?;
        Ok(())
    })
}
