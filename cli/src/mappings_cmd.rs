//! `map` and `invert`: their command lines, and the commands for `square-root`,
//! `low-distortion`, `spherical` and `spherical-basu-owen` (`basu-owen` is in
//! `basu_owen_cmd`).

use crate::args::{Args, Error, Next, parse_f32, parse_sample, shown};
use crate::io::{
    Failure, LineFail, exact_decimal_u0f32, fields, for_each_line, parse_barycentric_line,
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
    Ok([parse_sample(f[0])?, parse_sample(f[1])?])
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
    let f: Vec<&str> = arg.split_whitespace().collect();
    if f.len() != 9 {
        return Err(format!(
            "--tri: expected 9 numbers (ax ay az bx by bz cx cy cz), found {}",
            f.len()
        ));
    }
    let v: Vec<f32> = f
        .iter()
        .map(|s| parse_f32(s))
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
    let w = [parse_f32(f[0])?, parse_f32(f[1])?, parse_f32(f[2])?];
    if w == [0.0; 3] {
        return Err("the zero vector has no direction".into());
    }
    Ok(w)
}

/// `u0 u1` u32 pairs per line (read as `f32` by `sample_to_f32`) → `x y z`.
pub fn map_spherical(t: &SphericalTriangle) -> Result<(), Failure> {
    for_each_line(|line, out| {
        write_direction(out, t.sample_f32(parse_pair(line)?.map(sample_to_f32)))
    })
}

/// `x y z` per line → `u0 u1` as u32 (`sample_from_f32` of the inverse).
pub fn invert_spherical(t: &SphericalTriangle) -> Result<(), Failure> {
    for_each_line(|line, out| {
        let [u0, u1] = t.invert_f32(parse_direction(line)?).map(sample_from_f32);
        writeln!(out, "{u0} {u1}")?;
        Ok(())
    })
}

/// One u32 per line → `x y z`.
pub fn map_spherical_basu_owen(t: &SphericalTriangle) -> Result<(), Failure> {
    for_each_line(|line, out| {
        let u = parse_sample(fields(line, 1)?[0])?;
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

/// What `map` and `invert` accept after the command.
pub const MAPPINGS: &[&str] = &[
    "basu-owen",
    "square-root",
    "low-distortion",
    "spherical",
    "spherical-basu-owen",
];

/// The mappings that read their triangle from `--tri`.
const SPHERICAL: &[&str] = &["spherical", "spherical-basu-owen"];

/// What `map --help` prints.
pub const MAP_USAGE: &str = concat!(
    "usage: trisample map <mapping> [--tri \"ax ay az bx by bz cx cy cz\"] < samples
read samples from stdin, one point per line, and print the point of each:
  basu-owen            `u` per line, prints `b0 b1 b2` (exact decimals)
  square-root | low-distortion
                       `u0 u1` per line, prints `b0 b1 b2` (exact decimals)
  spherical --tri T    `u0 u1` per line, prints the unit direction `x y z`
  spherical-basu-owen --tri T
                       `u` per line, prints the unit direction `x y z`
options:
  --tri \"ax ay az bx by bz cx cy cz\"
                       the spherical triangle's vertices (9 finite f32, required by
                       the spherical mappings, refused by the others)
  -h, --help           this text
a line may also start with `set index` (two integers), as `trisample points` prints:
the samples are its last fields, so `trisample points vdc4 --count 16 | trisample map
basu-owen` works; one output line per input line
",
    include_str!("numbers_help.txt")
);

/// What `invert --help` prints.
pub const INVERT_USAGE: &str = concat!(
    "usage: trisample invert <mapping> [--tri \"ax ay az bx by bz cx cy cz\"] < points
read points from stdin, one per line, and print the sample of each:
  basu-owen            `b0 b1 b2` per line (decimals summing to exactly 1), prints `u`
  square-root | low-distortion
                       `b0 b1 b2` per line, prints `u0 u1`
  spherical --tri T    `x y z` per line (f32, not all zero), prints `u0 u1`
  spherical-basu-owen --tri T
                       `x y z` per line, prints `u`
options:
  --tri \"ax ay az bx by bz cx cy cz\"
                       the spherical triangle's vertices (9 finite f32, required by
                       the spherical mappings, refused by the others)
  -h, --help           this text
a line may also start with `set index` (two integers), as `trisample points lattice`
prints; one output line per input line
",
    include_str!("numbers_help.txt")
);

/// `map` or `invert` (`command`) with its arguments.
pub fn run(command: &str, args: &mut Args<'_>) -> Result<(), Error> {
    let mut mapping: Option<String> = None;
    let mut tri: Option<String> = None;
    while let Some(arg) = args.next()? {
        match arg {
            Next::Help => return Err(Error::Help),
            Next::Value(v) if mapping.is_none() && v == "help" => return Err(Error::Help),
            Next::Value(v) if mapping.is_none() => {
                // `uniform`: 0.1's name for the square-root map, an undocumented alias.
                let v = if v == "uniform" {
                    "square-root".into()
                } else {
                    v
                };
                if !MAPPINGS.contains(&v.as_str()) {
                    return Err(args.error(format!(
                        "unknown mapping {}; expected one of: {}",
                        shown(&v),
                        MAPPINGS.join(", ")
                    )));
                }
                args.context = format!("{command} {v}");
                mapping = Some(v);
            }
            Next::Value(v) => {
                return Err(args.error(format!(
                    "unexpected argument {} (the input is read from stdin)",
                    shown(&v)
                )));
            }
            Next::Flag(f) if f == "--tri" => {
                if tri.is_some() {
                    return Err(args.error("--tri given twice"));
                }
                tri = Some(args.value("--tri")?);
            }
            Next::Flag(f) => return Err(args.unknown(&f)),
        }
    }
    let Some(mapping) = mapping else {
        return Err(args.error(format!(
            "missing the mapping; expected one of: {}",
            MAPPINGS.join(", ")
        )));
    };
    let mapping = mapping.as_str();
    if !SPHERICAL.contains(&mapping) {
        if tri.is_some() {
            return Err(args
                .error("unexpected option `--tri` (only the spherical mappings take a triangle)"));
        }
        return Ok(match (command, mapping) {
            ("map", "basu-owen") => crate::basu_owen_cmd::map(),
            ("invert", "basu-owen") => crate::basu_owen_cmd::invert(),
            ("map", "square-root") => map_planar(&SQUARE_ROOT),
            ("map", _) => map_planar(&LOW_DISTORTION),
            (_, "square-root") => invert_planar(&SQUARE_ROOT),
            _ => invert_planar(&LOW_DISTORTION),
        }?);
    }
    let Some(tri) = tri else {
        return Err(args.error(
            "missing --tri \"ax ay az bx by bz cx cy cz\" (the triangle's three vertices)",
        ));
    };
    let t = parse_triangle(&tri).map_err(|e| args.error(e))?;
    Ok(match (command, mapping) {
        ("map", "spherical") => map_spherical(&t),
        ("map", _) => map_spherical_basu_owen(&t),
        (_, "spherical") => invert_spherical(&t),
        _ => invert_spherical_basu_owen(&t),
    }?)
}
