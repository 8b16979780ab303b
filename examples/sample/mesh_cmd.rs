//! `mesh --obj FILE --count N [--sets K] [--seed S] [--owen4 | --exact | --random]`: points
//! on a whole OBJ mesh, one per line as `set index triangle b0 b1 b2 x y z`.
//!
//! The OBJ file is read with `tobj` (triangulated, faces in file order); before that a
//! plain scan of its `v` and `f` lines names the first malformed line, so an error says
//! `line N: ...`. The points come from `trisample::mesh` (one u64 sample per point).

use std::fmt::Write as _;
use std::io::{BufWriter, Write};
use trisample::generators::radical_inverse::van_der_corput_base4;
use trisample::generators::random::Pcg32;
use trisample::generators::scramble::{cranley_patterson, owen_base4};
use trisample::mesh::{self, Mesh, MeshSample};

pub const USAGE: &str =
    "usage: sample mesh --obj FILE --count N [--sets K] [--seed S] [--owen4 | --exact | --random] [--throughput]
prints `set index triangle b0 b1 b2 x y z` per point: `triangle` is the 0-based index of
the triangle in file order (a polygon face is fanned into consecutive triangles), b0 b1
b2 its barycentric weights (of the face's vertices in file order), x y z the point
randomization of set k of K (parameters from Pcg32 with the seed and stream k):
  (default) base-4 van der Corput points, Cranley-Patterson rotated per set
  --owen4   base-4 van der Corput points, Owen-scrambled (owen_base4) per set
  --exact   exactly N·A_i/A points per triangle (largest remainder), stratified inside
            each triangle, a rotation of the strata per set; the counts are
            deterministic, so an integral estimate from them is biased
  --random  independent area-weighted random points (the baseline of other tools)
--throughput  instead of printing, time `Mesh::sample_slice` over the N samples of each
              set (after reading the file and preparing the table) and print
              `prepare_ms X` and `points_per_second Y`
--sets defaults to 1, --seed to 0; N ≤ 2^32";

/// A bad command line (exit status 2) or a bad file / failed run (exit status 1).
pub enum Error {
    Usage(String),
    Run(String),
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum Kind {
    Cp,
    Owen,
    Exact,
    Random,
}

struct Options {
    obj: String,
    count: u64,
    sets: u32,
    seed: u64,
    kind: Kind,
    throughput: bool,
}

fn value<'a>(flag: &str, rest: &mut &[&'a str]) -> Result<&'a str, Error> {
    let (&v, tail) = rest
        .split_first()
        .ok_or_else(|| Error::Usage(format!("{flag} needs a value")))?;
    *rest = tail;
    Ok(v)
}

fn number<T: std::str::FromStr>(flag: &str, v: &str) -> Result<T, Error> {
    v.parse().map_err(|_| {
        Error::Usage(format!(
            "{flag} `{v}` is not a non-negative integer in range"
        ))
    })
}

fn parse(args: &[&str]) -> Result<Options, Error> {
    let mut rest = args;
    let (mut obj, mut count, mut sets, mut seed, mut kind) = (None, None, 1, 0, None);
    let mut throughput = false;
    while let Some((&flag, tail)) = rest.split_first() {
        rest = tail;
        let mut set_kind = |k: Kind| {
            if kind.replace(k).is_some() {
                Err(Error::Usage(format!(
                    "{flag}: only one of --owen4, --exact, --random"
                )))
            } else {
                Ok(())
            }
        };
        match flag {
            "--obj" => obj = Some(value(flag, &mut rest)?.to_string()),
            "--count" => count = Some(number::<u64>(flag, value(flag, &mut rest)?)?),
            "--sets" => sets = number(flag, value(flag, &mut rest)?)?,
            "--seed" => seed = number(flag, value(flag, &mut rest)?)?,
            "--owen4" => set_kind(Kind::Owen)?,
            "--exact" => set_kind(Kind::Exact)?,
            "--random" => set_kind(Kind::Random)?,
            "--throughput" => throughput = true,
            other => return Err(Error::Usage(format!("unexpected argument '{other}'"))),
        }
    }
    let obj = obj.ok_or_else(|| Error::Usage("missing --obj FILE".into()))?;
    let count = count.ok_or_else(|| Error::Usage("missing --count N".into()))?;
    if count > 1 << 32 {
        return Err(Error::Usage(format!("--count {count} exceeds 2^32")));
    }
    Ok(Options {
        obj,
        count,
        sets,
        seed,
        kind: kind.unwrap_or(Kind::Cp),
        throughput,
    })
}

/// The first malformed `v` or `f` line, as `line N: problem`: the message `tobj` gives
/// does not say where.
fn scan(text: &str) -> Result<(), String> {
    let mut positions: i64 = 0;
    for (i, line) in text.lines().enumerate() {
        let n = i + 1;
        let mut words = line.split_whitespace();
        match words.next() {
            Some("v") => {
                let coords: Vec<&str> = words.collect();
                if coords.len() < 3 {
                    return Err(format!(
                        "line {n}: a vertex needs 3 coordinates, found {}",
                        coords.len()
                    ));
                }
                for c in &coords[..3] {
                    let x: f32 = c.parse().map_err(|_| {
                        format!("line {n}: vertex coordinate `{c}` is not a number")
                    })?;
                    if !x.is_finite() {
                        return Err(format!("line {n}: vertex coordinate `{c}` is not finite"));
                    }
                }
                positions += 1;
            }
            Some("f") => {
                let refs: Vec<&str> = words.collect();
                if refs.len() < 3 {
                    return Err(format!(
                        "line {n}: a face needs at least 3 vertices, found {}",
                        refs.len()
                    ));
                }
                for r in refs {
                    let first = r.split('/').next().unwrap_or("");
                    let k: i64 = first.parse().map_err(|_| {
                        format!("line {n}: face vertex `{r}` does not start with an integer index")
                    })?;
                    let resolved = if k < 0 { positions + k + 1 } else { k };
                    if k == 0 || resolved < 1 || resolved > positions {
                        return Err(format!(
                            "line {n}: face vertex index {k} is out of range ({positions} vertices defined so far)"
                        ));
                    }
                }
            }
            _ => {}
        }
    }
    Ok(())
}

/// Positions and triangles.
type Loaded = (Vec<[f32; 3]>, Vec<[u32; 3]>);

/// All triangles of the file, in file order, on one position array.
fn load(path: &str) -> Result<Loaded, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{path}: cannot read: {e}"))?;
    scan(&text).map_err(|e| format!("{path}: {e}"))?;
    let options = tobj::LoadOptions {
        triangulate: true,
        single_index: false,
        ..tobj::LoadOptions::default()
    };
    let (models, _materials) = tobj::load_obj_buf(&mut text.as_bytes(), &options, |_| {
        // Materials are not needed: an absent .mtl file is no error here.
        Err(tobj::LoadError::OpenFileFailed)
    })
    .map_err(|e| format!("{path}: not a valid OBJ file: {e}"))?;
    let (mut positions, mut indices) = (Vec::new(), Vec::new());
    for m in &models {
        let base =
            u32::try_from(positions.len()).map_err(|_| format!("{path}: too many vertices"))?;
        positions.extend(m.mesh.positions.chunks_exact(3).map(|p| [p[0], p[1], p[2]]));
        for t in m.mesh.indices.chunks_exact(3) {
            let at = |k: u32| {
                base.checked_add(k)
                    .ok_or_else(|| format!("{path}: too many vertices"))
            };
            indices.push([at(t[0])?, at(t[1])?, at(t[2])?]);
        }
    }
    Ok((positions, indices))
}

pub fn run(args: &[&str]) -> Result<(), Error> {
    let o = parse(args)?;
    let (positions, indices) = load(&o.obj).map_err(Error::Run)?;
    let mut table = vec![0u64; mesh::table_len(indices.len())];
    let started = std::time::Instant::now();
    let m = Mesh::new(&positions, &indices, &mut table)
        .map_err(|e| Error::Run(format!("{}: {e}", o.obj)))?;
    let prepare = started.elapsed();
    if o.throughput {
        return throughput(&m, &o, prepare);
    }
    let mut out = BufWriter::new(std::io::stdout().lock());
    let mut line = String::new();
    let n = o.count;
    let mut exact = Vec::new();
    let mut counts = Vec::new();
    if o.kind == Kind::Exact {
        exact = vec![
            m.sample(0);
            usize::try_from(n).map_err(|_| Error::Run("too many points".into()))?
        ];
        counts = vec![0u64; indices.len()];
    }
    for set in 0..o.sets {
        let mut emit = |i: u64, s: &MeshSample<[f32; 3]>| -> Result<(), Error> {
            let b = s.barycentric.to_f64();
            line.clear();
            let _ = writeln!(
                line,
                "{set} {i} {} {} {} {} {} {} {}",
                s.triangle, b[0], b[1], b[2], s.point[0], s.point[1], s.point[2]
            );
            out.write_all(line.as_bytes())
                .map_err(|e| Error::Run(format!("cannot write output: {e}")))
        };
        if o.kind == Kind::Exact {
            let mut rng = Pcg32::new(o.seed, u64::from(set));
            let shift = (u64::from(rng.next_u32()) << 32) | u64::from(rng.next_u32());
            m.sample_exact(n, shift, &mut counts, &mut exact)
                .map_err(|e| Error::Run(e.to_string()))?;
            for (i, s) in exact.iter().enumerate() {
                emit(i as u64, s)?;
            }
            continue;
        }
        for (i, u) in samples(&o, set).into_iter().enumerate() {
            emit(i as u64, &m.sample(u))?;
        }
    }
    out.flush()
        .map_err(|e| Error::Run(format!("cannot write output: {e}")))
}

/// The samples of set `set` for the sequence kinds (not `--exact`).
fn samples(o: &Options, set: u32) -> Vec<u64> {
    let mut rng = Pcg32::new(o.seed, u64::from(set));
    let parameter = rng.next_u32();
    (0..o.count)
        .map(|i| {
            let high = match o.kind {
                Kind::Random => rng.next_u32(),
                Kind::Owen => owen_base4(van_der_corput_base4(i as u32), parameter),
                _ => cranley_patterson(van_der_corput_base4(i as u32), parameter),
            };
            (u64::from(high) << 32) | u64::from(rng.next_u32())
        })
        .collect()
}

fn throughput(
    m: &Mesh<'_, [f32; 3]>,
    o: &Options,
    prepare: std::time::Duration,
) -> Result<(), Error> {
    let mut out = vec![m.sample(0); o.count as usize];
    let mut counts = vec![0u64; m.triangle_count()];
    let mut elapsed = std::time::Duration::ZERO;
    let mut checksum = 0usize;
    for set in 0..o.sets.max(1) {
        if o.kind == Kind::Exact {
            let started = std::time::Instant::now();
            m.sample_exact(o.count, u64::from(set), &mut counts, &mut out)
                .map_err(|e| Error::Run(e.to_string()))?;
            elapsed += started.elapsed();
        } else {
            let u = samples(o, set);
            let started = std::time::Instant::now();
            m.sample_slice(&u, &mut out)
                .map_err(|e| Error::Run(e.to_string()))?;
            elapsed += started.elapsed();
        }
        checksum = checksum.wrapping_add(out.iter().map(|s| s.triangle).sum::<usize>());
    }
    let total = o.count as f64 * f64::from(o.sets.max(1));
    println!("triangles {}", m.triangle_count());
    println!("checksum {checksum}");
    println!("prepare_ms {:.3}", prepare.as_secs_f64() * 1e3);
    println!("points_per_second {:.0}", total / elapsed.as_secs_f64());
    Ok(())
}
