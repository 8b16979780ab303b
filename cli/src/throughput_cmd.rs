//! `throughput <mapping> [--count N]`: the slice API over `N` generated inputs, timed
//! from outside the bench harness.
//!
//! The inputs come from PCG32 (fixed seed) and pass through `black_box`, so the compiler
//! can neither precompute nor skip the work. The buffers hold at most `CHUNK` points
//! (memory does not grow with `N`): a count above it runs the slice call over the same
//! buffers chunk after chunk (the inputs repeat every `CHUNK` points). The `N` points run
//! once to warm up, then `REPEATS` times; the best repetition is reported (the least
//! disturbed by other load on the machine). The last line is `ns_per_sample X`.

use crate::args::{Args, Error, Next, shown};
use crate::io::Failure;
use std::hint::black_box;
use std::io::Write;
use std::time::Instant;
use trisample::generators::random::Pcg32;
use trisample::spherical::SphericalTriangle;
use trisample::{Barycentric, basu_owen, low_distortion, sample_to_f32, square_root};

/// The mappings this command can time (their slice forms).
/// `arvo` and `spherical-basu-owen` sample the octant `x, y, z ≥ 0` (`SphericalTriangle`
/// `sample_slice` and `sample_basu_owen_slice`).
/// `square-root-f32` and `low-distortion-f32` have no slice form in the library: they
/// run the scalar `sample_f32` in a plain loop over the slice (what the slice adapter
/// does). The plain-std baselines (the traditional map as a user writes it) are the
/// lab's (`lab/benches`, BENCHMARKS.md), not the tool's. `uniform` and `uniform-f32`
/// are undocumented aliases of the square-root names (0.1's).
pub const MAPPINGS: &[&str] = &[
    "basu-owen",
    "basu-owen-f32",
    "square-root",
    "square-root-f32",
    "low-distortion",
    "low-distortion-f32",
    "arvo",
    "spherical-basu-owen",
];
const DEFAULT_COUNT: u64 = 1 << 20;
/// The most points the buffers hold: the default count, so that a default run times
/// the same inputs as before the buffers were capped.
const CHUNK: usize = 1 << 20;
/// What `throughput --help` prints.
pub const USAGE: &str = concat!(
    "usage: trisample throughput <mapping> [--count N]
time the library's slice form of <mapping> over N generated inputs, best of 7 runs;
prints `mapping`, `count`, `best_of`, then `ns_per_sample X`
mappings: basu-owen, basu-owen-f32, square-root, square-root-f32, low-distortion,
  low-distortion-f32, arvo, spherical-basu-owen (these two on the octant)
options:
  --count N    the number of inputs, 1 to 2^32 (default 2^20; beyond 2^20 the same
               2^20 inputs repeat, in fixed-size buffers)
  -h, --help   this text
",
    include_str!("numbers_help.txt")
);
/// The largest count (the buffers do not grow with it; the time does).
const MAX_COUNT: u64 = 1 << 32;
const REPEATS: usize = 7;

/// Calls `f(len)` on chunks of at most `chunk` points that add up to `count`.
#[inline(always)]
fn chunks(count: u64, chunk: usize, mut f: impl FnMut(usize)) {
    let mut left = count;
    while left > 0 {
        let len = usize::try_from(left).map_or(chunk, |l| l.min(chunk));
        f(len);
        left -= len as u64;
    }
}

/// `throughput` with its arguments.
pub fn run(args: &mut Args<'_>) -> Result<(), Error> {
    let mut mapping: Option<String> = None;
    let mut count = None;
    while let Some(arg) = args.next()? {
        match arg {
            Next::Help => return Err(Error::Help),
            Next::Value(v) if mapping.is_none() && v == "help" => return Err(Error::Help),
            Next::Value(v) if mapping.is_none() => mapping = Some(v),
            Next::Value(v) => return Err(args.unexpected(&v)),
            Next::Flag(f) if f == "--count" => {
                let n = args.number(&f, MAX_COUNT)?;
                if n == 0 {
                    return Err(args.error("--count must be at least 1"));
                }
                count = Some(n);
            }
            Next::Flag(f) => return Err(args.unknown(&f)),
        }
    }
    let mapping = mapping.ok_or_else(|| {
        args.error(format!(
            "missing the mapping; expected one of: {}",
            MAPPINGS.join(", ")
        ))
    })?;
    let count = count.unwrap_or(DEFAULT_COUNT);
    let mapping = &match mapping.as_str() {
        "uniform" => "square-root",
        "uniform-f32" => "square-root-f32",
        other => other,
    };
    if !MAPPINGS.contains(mapping) {
        return Err(unknown(args, mapping)); // before generating a possibly large input
    }
    let mut rng = Pcg32::from_seed(0x7472_6973);
    // One u32 per point for the 1-D Basu–Owen maps, two for the 2-D ones.
    let per_point = if mapping.contains("basu-owen") { 1 } else { 2 };
    let chunk = usize::try_from(count).map_or(CHUNK, |c| c.min(CHUNK));
    let samples: Vec<u32> = (0..chunk * per_point).map(|_| rng.next_u32()).collect();
    let time = |run: &mut dyn FnMut()| {
        run(); // warm-up: page in the buffers, settle the clock
        (0..REPEATS)
            .map(|_| {
                let start = Instant::now();
                run();
                start.elapsed()
            })
            .min()
            .unwrap_or_default()
    };
    // The slice calls cannot fail (equal lengths by construction); checked all the same.
    let mut status: Result<(), trisample::LengthError> = Ok(());
    let best = match *mapping {
        "basu-owen" => {
            let mut out = vec![Barycentric::CENTROID; chunk];
            time(&mut || {
                chunks(count, chunk, |n| {
                    status = status.and(<trisample::BasuOwen as trisample::Mapping>::sample_slice(
                        black_box(&samples[..n]),
                        black_box(&mut out[..n]),
                    ));
                });
            })
        }
        "basu-owen-f32" => {
            let floats: Vec<f32> = samples.iter().map(|&u| sample_to_f32(u)).collect();
            let mut out = vec![[0.0f32; 3]; chunk];
            time(&mut || {
                chunks(count, chunk, |n| {
                    status = status.and(basu_owen::sample_f32_slice(
                        black_box(&floats[..n]),
                        black_box(&mut out[..n]),
                    ));
                });
            })
        }
        "square-root" | "low-distortion" => {
            let pairs: Vec<[u32; 2]> = samples.chunks_exact(2).map(|p| [p[0], p[1]]).collect();
            let mut out = vec![Barycentric::CENTROID; pairs.len()];
            let slice_fn = if *mapping == "square-root" {
                <trisample::SquareRoot as trisample::Mapping>::sample_slice
            } else {
                <trisample::LowDistortion as trisample::Mapping>::sample_slice
            };
            time(&mut || {
                chunks(count, chunk, |n| {
                    status = status.and(slice_fn(black_box(&pairs[..n]), black_box(&mut out[..n])));
                });
            })
        }
        "square-root-f32" | "low-distortion-f32" => {
            let pairs: Vec<[f32; 2]> = samples
                .chunks_exact(2)
                .map(|p| [sample_to_f32(p[0]), sample_to_f32(p[1])])
                .collect();
            let mut out = vec![[0.0f32; 3]; pairs.len()];
            // Each arm names its function directly, so the loop inlines it.
            if *mapping == "square-root-f32" {
                time(&mut || {
                    chunks(count, chunk, |n| {
                        f32_loop(&pairs[..n], &mut out[..n], square_root::sample_f32)
                    })
                })
            } else {
                time(&mut || {
                    chunks(count, chunk, |n| {
                        f32_loop(&pairs[..n], &mut out[..n], low_distortion::sample_f32);
                    });
                })
            }
        }
        "arvo" | "spherical-basu-owen" => {
            let octant =
                SphericalTriangle::new([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]])
                    .map_err(|e| args.error(e))?;
            let mut out = vec![[0.0f32; 3]; chunk];
            if *mapping == "arvo" {
                let pairs: Vec<[f32; 2]> = samples
                    .chunks_exact(2)
                    .map(|p| [sample_to_f32(p[0]), sample_to_f32(p[1])])
                    .collect();
                time(&mut || {
                    chunks(count, chunk, |n| {
                        status = status.and(
                            octant
                                .sample_f32_slice(black_box(&pairs[..n]), black_box(&mut out[..n])),
                        );
                    });
                })
            } else {
                time(&mut || {
                    chunks(count, chunk, |n| {
                        status = status.and(octant.sample_basu_owen_slice(
                            black_box(&samples[..n]),
                            black_box(&mut out[..n]),
                        ));
                    });
                })
            }
        }
        other => return Err(unknown(args, other)),
    };
    status.map_err(|e| args.error(e))?;
    let mut out = crate::io::stdout();
    let write = |out: &mut dyn Write| -> std::io::Result<()> {
        writeln!(out, "mapping {mapping}")?;
        writeln!(out, "count {count}")?;
        writeln!(out, "best_of {REPEATS}")?;
        writeln!(
            out,
            "ns_per_sample {:.3}",
            best.as_secs_f64() * 1e9 / count as f64
        )?;
        out.flush()
    };
    write(&mut out).map_err(|e| Error::Run(Failure::Output(e)))
}

/// The plain element-wise loop over black-boxed slices.
#[inline(always)]
fn f32_loop(pairs: &[[f32; 2]], out: &mut [[f32; 3]], map: impl Fn([f32; 2]) -> [f32; 3]) {
    for (o, &p) in black_box(out).iter_mut().zip(black_box(pairs)) {
        *o = map(p);
    }
}

fn unknown(args: &Args<'_>, mapping: &str) -> Error {
    args.error(format!(
        "unknown mapping {}; expected one of: {}",
        shown(mapping),
        MAPPINGS.join(", ")
    ))
}
