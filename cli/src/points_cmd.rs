//! `points <generator> --count N [--sets K] [--seed S] [randomization]`: print sample
//! points, one per line, as `set index u` (1-D) or `set index u0 u1` (2-D) with raw
//! u32 values, or `set index b0 b1 b2` (exact decimals) for the lattice.

use crate::args::{Args, Error, Next, parse_u32, shown};
use crate::io::{Failure, exact_decimal_u0f32};
use std::io::{BufWriter, Write};
use trisample::generators::blue_noise::blue_noise_offset;
use trisample::generators::lattice::RotatedLattice;
use trisample::generators::pmj::{self, Variant};
use trisample::generators::radical_inverse::{VanDerCorput2, VanDerCorput4};
use trisample::generators::random::{Pcg32, hash32_pair};
use trisample::generators::scramble::Randomization;
use trisample::generators::sobol::Sobol02;
use trisample::generators::stratified::{Random1d, Random2d, Stratified1d, Stratified2d};
use trisample::generators::{GeneratorError, Sequence};

pub const USAGE: &str = concat!(
    "usage: trisample points <generator> --count N [--sets K] [--seed S] [--cp | --pixel X,Y | --xor | --owen2 | --owen4]
generators:
  1-D (prints `set index u`):      vdc2 (bit reversal), vdc4 (base-4 radical inverse), stratified, random
  2-D (prints `set index u0 u1`):  sobol, pmj02, pmj02bn, stratified2d (N a square), random2d
  lattice (prints `set index b0 b1 b2`, exact decimals): lattice --count N (no other option)
options:
  --count N    the number of points of each set (required)
  --sets K     the number of sets, each with its own randomization (default 1)
  --seed S     the seed of the randomizations and random generators (default 0)
  -h, --help   this text
randomizations (one at most; set k of K gets its own parameter, derived from the seed):
  --cp         Cranley-Patterson rotation by an offset from the seed
  --pixel X,Y  Cranley-Patterson rotation by the blue-noise tile at pixel X,Y
               (set k reads tile dimension k; 2-D: dimensions 2k and 2k+1)
  --xor        random digit scrambling
  --owen2      Owen scrambling, base 2
  --owen4      nested uniform scrambling, base 4
values are u32 samples (u / 2^32), in decimal; `map` reads these lines as they are
(its samples are a line's last fields): `trisample points sobol --count 4 | trisample
map square-root`, `trisample points lattice --count 4 | trisample invert basu-owen`
--seed needs something to seed: vdc2, vdc4 and sobol are deterministic, so there it
takes --cp, --xor, --owen2 or --owen4 (not --pixel, whose offsets come from the tile)
",
    include_str!("numbers_help.txt")
);

/// Every generator name, in the order the usage lists them.
pub const GENERATORS: &[&str] = &[
    "vdc2",
    "vdc4",
    "stratified",
    "random",
    "sobol",
    "pmj02",
    "pmj02bn",
    "stratified2d",
    "random2d",
    "lattice",
];

/// The generators whose points do not depend on the seed: only a seeded randomization
/// (`--cp`, `--xor`, `--owen2`, `--owen4`) reads `--seed`.
const DETERMINISTIC: &[&str] = &["vdc2", "vdc4", "sobol"];

#[derive(Clone, Copy, PartialEq, Eq)]
enum Kind {
    Cp,
    Xor,
    Owen2,
    Owen4,
}

struct Options {
    generator: String,
    count: u32,
    sets: u32,
    seed: u32,
    kind: Option<Kind>,
    pixel: Option<(u32, u32)>,
    explicit: Vec<&'static str>,
}

fn parse(args: &mut Args<'_>) -> Result<Options, Error> {
    let mut o = Options {
        generator: String::new(),
        count: 0,
        sets: 1,
        seed: 0,
        kind: None,
        pixel: None,
        explicit: Vec::new(),
    };
    let mut generator = None;
    let mut count = None;
    let u32_max = u64::from(u32::MAX);
    while let Some(arg) = args.next()? {
        let flag = match arg {
            Next::Help => return Err(Error::Help),
            Next::Value(v) if generator.is_none() && v == "help" => return Err(Error::Help),
            Next::Value(v) if generator.is_none() => {
                if !GENERATORS.contains(&v.as_str()) {
                    return Err(args.error(format!(
                        "unknown generator {}; expected one of: {}",
                        shown(&v),
                        GENERATORS.join(", ")
                    )));
                }
                generator = Some(v);
                continue;
            }
            Next::Value(v) => return Err(args.unexpected(&v)),
            Next::Flag(f) => f,
        };
        let kind = match flag.as_str() {
            "--count" => {
                count = Some(narrow(args.number(&flag, u32_max)?));
                o.explicit.push("--count");
                None
            }
            "--sets" => {
                o.sets = narrow(args.number(&flag, u32_max)?);
                o.explicit.push("--sets");
                None
            }
            "--seed" => {
                o.seed = narrow(args.number(&flag, u32_max)?);
                o.explicit.push("--seed");
                None
            }
            "--pixel" => {
                let value = args.value(&flag)?;
                let (x, y) = value.split_once(',').ok_or_else(|| {
                    args.error(format!("--pixel {} is not X,Y (two u32)", shown(&value)))
                })?;
                let coordinate = |c: &str| parse_u32(c, "a valid --pixel coordinate");
                o.pixel = Some((
                    coordinate(x).map_err(|e| args.error(e))?,
                    coordinate(y).map_err(|e| args.error(e))?,
                ));
                Some(Kind::Cp)
            }
            "--cp" => Some(Kind::Cp),
            "--xor" => Some(Kind::Xor),
            "--owen2" => Some(Kind::Owen2),
            "--owen4" => Some(Kind::Owen4),
            _ => return Err(args.unknown(&flag)),
        };
        if let Some(k) = kind
            && o.kind.replace(k).is_some()
        {
            return Err(args.error(format!("{flag}: only one randomization at a time")));
        }
    }
    o.generator = generator.ok_or_else(|| {
        args.error(format!(
            "missing the generator name; expected one of: {}",
            GENERATORS.join(", ")
        ))
    })?;
    o.count = count.ok_or_else(|| args.error("--count N is required"))?;
    // `--count 0` prints nothing, as the library's generators yield nothing (pmj02
    // refuses it below, as the library does: not a supported count).
    if o.sets == 0 {
        return Err(args.error("--sets must be at least 1"));
    }
    // A seed that nothing reads would silently print the seed-0 points: refuse it.
    let seeded = o.kind.is_some() && o.pixel.is_none();
    if DETERMINISTIC.contains(&o.generator.as_str()) && o.explicit.contains(&"--seed") && !seeded {
        return Err(args.error(format!(
            "--seed has no effect on {}: the generator is deterministic{}; add --cp, --xor, \
             --owen2 or --owen4 to randomize it with the seed, or drop --seed",
            o.generator,
            if o.pixel.is_some() {
                " and --pixel reads the blue-noise tile, not the seed"
            } else {
                ""
            }
        )));
    }
    Ok(o)
}

/// A value parsed with the `u32` range.
fn narrow(v: u64) -> u32 {
    v as u32
}

impl Options {
    /// The randomization of set `k`: its own parameter, from the seed and `k`.
    fn randomization(&self, k: u32) -> Randomization {
        // As before 0.2 for every seed (then a u64 below 2^32 here).
        let seed32 = hash32_pair(self.seed, 0);
        let p = hash32_pair(seed32, k);
        match (self.kind, self.pixel) {
            (None, _) => Randomization::None,
            // Set k of a 1-D generator reads blue-noise dimension k.
            (Some(Kind::Cp), Some((x, y))) => {
                Randomization::CranleyPatterson(blue_noise_offset(x, y, k))
            }
            (Some(Kind::Cp), None) => Randomization::CranleyPatterson(p),
            (Some(Kind::Xor), _) => Randomization::Xor(p),
            (Some(Kind::Owen2), _) => Randomization::Owen2(p),
            (Some(Kind::Owen4), _) => Randomization::Owen4(p),
        }
    }

    /// The randomizations of the two dimensions of set `k`: independent parameters
    /// (`Randomization::for_dimension`), or blue-noise dimensions `2k` and `2k + 1`.
    fn randomizations_2d(&self, k: u32) -> [Randomization; 2] {
        match (self.kind, self.pixel) {
            (Some(Kind::Cp), Some((x, y))) => [2 * k, 2 * k + 1]
                .map(|d| Randomization::CranleyPatterson(blue_noise_offset(x, y, d))),
            _ => {
                let r = self.randomization(k);
                [r.for_dimension(0), r.for_dimension(1)]
            }
        }
    }

    /// The seed of set `k`'s randomized construction: `--seed` itself for set 0 (so
    /// `--seed S` gives the library's points for seed `S`), hashed with `k` after it.
    fn set_seed(&self, k: u32) -> u32 {
        if k == 0 {
            self.seed
        } else {
            hash32_pair(self.seed, k)
        }
    }
}

fn write_error(e: std::io::Error) -> Error {
    Error::Run(Failure::Output(e))
}

/// `points` with its arguments.
pub fn run(args: &mut Args<'_>) -> Result<(), Error> {
    let o = parse(args)?;
    let mut out = crate::io::stdout();
    let n = o.count;
    let one_d = |out: &mut BufWriter<_>, k: u32, points: &mut dyn Iterator<Item = u32>| {
        let r = o.randomization(k);
        for (i, u) in points.enumerate() {
            writeln!(out, "{k} {i} {}", r.apply(u)).map_err(write_error)?;
        }
        Ok::<(), Error>(())
    };
    let two_d = |out: &mut BufWriter<_>, k: u32, points: &mut dyn Iterator<Item = [u32; 2]>| {
        let [r0, r1] = o.randomizations_2d(k);
        for (i, [x, y]) in points.enumerate() {
            writeln!(out, "{k} {i} {} {}", r0.apply(x), r1.apply(y)).map_err(write_error)?;
        }
        Ok::<(), Error>(())
    };
    match o.generator.as_str() {
        "lattice" => {
            if o.explicit.iter().any(|f| *f != "--count") || o.kind.is_some() {
                return Err(
                    args.error("lattice takes only --count (the construction is deterministic)")
                );
            }
            let points = RotatedLattice::new(n).map_err(|e| match e {
                GeneratorError::IndexOverflow => args.error(format!(
                    "lattice --count {n}: at most {} points",
                    trisample::generators::lattice::MAX_COUNT
                )),
                other => args.error(other),
            })?;
            for (i, b) in points.enumerate() {
                let [b0, b1, b2] = b.to_bits().map(exact_decimal_u0f32);
                writeln!(out, "0 {i} {b0} {b1} {b2}").map_err(write_error)?;
            }
        }
        "vdc2" | "vdc4" => {
            for k in 0..o.sets {
                // The randomization is applied by `one_d`, so the sequences are plain.
                let mut points: Box<dyn Iterator<Item = u32>> = if o.generator == "vdc2" {
                    Box::new(VanDerCorput2::new().iter_from(0).take(n as usize))
                } else {
                    Box::new(VanDerCorput4::new().iter_from(0).take(n as usize))
                };
                one_d(&mut out, k, &mut points)?;
            }
        }
        "stratified" => {
            for k in 0..o.sets {
                let mut points = Stratified1d::new(n, Pcg32::new(u64::from(o.seed), u64::from(k)));
                one_d(&mut out, k, &mut points)?;
            }
        }
        "random" => {
            for k in 0..o.sets {
                let mut points =
                    Random1d(Pcg32::new(u64::from(o.seed), u64::from(k))).take(n as usize);
                one_d(&mut out, k, &mut points)?;
            }
        }
        "sobol" => {
            for k in 0..o.sets {
                let mut points = Sobol02::new().iter_from(0).take(n as usize);
                two_d(&mut out, k, &mut points)?;
            }
        }
        "stratified2d" => {
            let side = n.isqrt();
            if side * side != n {
                return Err(args.error(format!(
                    "stratified2d --count {n}: the count must be a square (an n x n grid)"
                )));
            }
            for k in 0..o.sets {
                let mut points =
                    Stratified2d::new(side, side, Pcg32::new(u64::from(o.seed), u64::from(k)));
                two_d(&mut out, k, &mut points)?;
            }
        }
        "random2d" => {
            for k in 0..o.sets {
                let mut points =
                    Random2d(Pcg32::new(u64::from(o.seed), u64::from(k))).take(n as usize);
                two_d(&mut out, k, &mut points)?;
            }
        }
        "pmj02" | "pmj02bn" => {
            let variant = if o.generator == "pmj02" {
                Variant::Pmj02
            } else {
                Variant::Pmj02Bn
            };
            let count = n as usize;
            let words = pmj::scratch_words(count, variant);
            if words == 0 {
                return Err(args.error(format!(
                    "{} --count {n}: the count must be a power of two up to {}",
                    o.generator,
                    pmj::MAX_COUNT
                )));
            }
            let mut points = vec![[0u32; 2]; count];
            let mut scratch = vec![0u32; words];
            for k in 0..o.sets {
                pmj::points_into(&mut points, &mut scratch, variant, o.set_seed(k))
                    .map_err(|e| Error::Run(Failure::Input(e.to_string())))?;
                two_d(&mut out, k, &mut points.iter().copied())?;
            }
        }
        other => {
            return Err(args.error(format!(
                "unknown generator {}; expected one of: {}",
                shown(other),
                GENERATORS.join(", ")
            )));
        }
    }
    out.flush().map_err(write_error)
}
