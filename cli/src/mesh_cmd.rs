//! `mesh --obj FILE --count N [--sets K] [--seed S] [--owen4 | --exact | --random]`: points
//! on a whole OBJ mesh, one per line as `set index triangle b0 b1 b2 x y z`.
//!
//! The OBJ file is read with `tobj` (triangulated, faces in file order); before that a
//! scan of every line checks what `tobj` or the mesh would refuse and names the first
//! malformed line, so an error says `FILE: line N: ...` (tobj's messages do not say
//! where; should tobj refuse a file the scan passed, the line is found by bisection).
//! Line elements (`l`) are not faces and add no triangle. The points come from
//! `trisample::mesh` (one u64 sample per point) and are printed as they are made: the
//! memory holds the mesh and its table (and, for `--exact`, one count per triangle),
//! never anything per point.

use crate::args::{Args, Error, Next, parse_f32, shown};
use crate::io::Failure;
use std::fmt::Write as _;
use std::io::Write;
use trisample::generators::radical_inverse::van_der_corput_base4;
use trisample::generators::random::Pcg32;
use trisample::generators::scramble::{cranley_patterson, owen_base4};
use trisample::mesh::{self, Mesh, MeshSample};

pub const USAGE: &str = concat!(
    "usage: trisample mesh --obj FILE --count N [--sets K] [--seed S] [--owen4 | --exact | --random] [--throughput]
prints `set index triangle b0 b1 b2 x y z` per point: `triangle` is the 0-based index of
the triangle in file order (a polygon face is fanned into consecutive triangles), b0 b1
b2 its barycentric weights (of the face's vertices in file order), x y z the point in
the file's coordinates
options:
  --obj FILE    the OBJ mesh (required)
  --count N     the number of points of each set, at most 2^32 (required)
  --sets K      the number of sets (default 1)
  --seed S      the seed of the randomizations (default 0)
  --throughput  instead of printing, time `Mesh::sample_slice` over the N samples of
                each set (after reading the file and preparing the table) and print
                `prepare_ms X` and `points_per_second Y`
  -h, --help    this text
randomization of set k of K (parameters from Pcg32 with the seed and stream k):
  (default)     base-4 van der Corput points, Cranley-Patterson rotated per set
  --owen4       base-4 van der Corput points, Owen-scrambled (owen_base4) per set
  --exact       exactly N·A_i/A points per triangle (largest remainder), stratified
                inside each triangle, a rotation of the strata per set; the counts are
                deterministic, so an integral estimate from them is biased
  --random      independent area-weighted random points (the baseline of other tools)
",
    include_str!("numbers_help.txt")
);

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
    seed: u32,
    kind: Kind,
    throughput: bool,
}

fn parse(args: &mut Args<'_>) -> Result<Options, Error> {
    let (mut obj, mut count, mut sets, mut seed, mut kind) = (None, None, 1, 0, None);
    let mut throughput = false;
    let u32_max = u64::from(u32::MAX);
    while let Some(arg) = args.next()? {
        let flag = match arg {
            Next::Help => return Err(Error::Help),
            Next::Value(v) if v == "help" => return Err(Error::Help),
            Next::Value(v) => return Err(args.unexpected(&v)),
            Next::Flag(f) => f,
        };
        let k = match flag.as_str() {
            "--obj" => {
                obj = Some(args.value(&flag)?);
                None
            }
            "--count" => {
                count = Some(args.number(&flag, 1 << 32)?);
                None
            }
            "--sets" => {
                sets = args.number(&flag, u32_max)? as u32; // at most u32::MAX
                None
            }
            "--seed" => {
                seed = args.number(&flag, u32_max)? as u32; // at most u32::MAX
                None
            }
            "--owen4" => Some(Kind::Owen),
            "--exact" => Some(Kind::Exact),
            "--random" => Some(Kind::Random),
            "--throughput" => {
                throughput = true;
                None
            }
            _ => return Err(args.unknown(&flag)),
        };
        if let Some(k) = k
            && kind.replace(k).is_some()
        {
            return Err(args.error(format!("{flag}: only one of --owen4, --exact, --random")));
        }
    }
    let obj = obj.ok_or_else(|| args.error("missing --obj FILE"))?;
    let count = count.ok_or_else(|| args.error("missing --count N"))?;
    Ok(Options {
        obj,
        count,
        sets,
        seed,
        kind: kind.unwrap_or(Kind::Cp),
        throughput,
    })
}

/// What the scan has seen so far: the counts that face indices refer to, and whether
/// the vertices carry colours (`v x y z r g b`).
#[derive(Default)]
struct Seen {
    positions: i64,
    texcoords: i64,
    normals: i64,
    /// The first vertex line, and whether it had colours.
    first_vertex: Option<(usize, bool)>,
}

/// A number of an OBJ line as `tobj` reads it (`f32`), which may be infinite.
fn number(what: &str, word: &str) -> Result<f32, String> {
    word.parse::<f32>()
        .map_err(|_| format!("{what} {} is not a number", shown(word)))
}

/// A finite number of an OBJ line: not `nan`/`inf`, and within the `f32` range.
fn finite(what: &str, word: &str) -> Result<f32, String> {
    parse_f32(word).map_err(|e| format!("{what} {e}"))
}

/// One `v x y z [w | r g b]` line.
fn scan_vertex(n: usize, values: &[&str], seen: &mut Seen) -> Result<(), String> {
    if values.len() < 3 {
        return Err(format!(
            "a vertex needs 3 coordinates, found {}",
            values.len()
        ));
    }
    if !matches!(values.len(), 3 | 4 | 6) {
        return Err(format!(
            "a vertex is `v x y z`, `v x y z w` or `v x y z r g b`, found {} values",
            values.len()
        ));
    }
    let mut xyz = [0f32; 3];
    for (x, word) in xyz.iter_mut().zip(values) {
        *x = finite("vertex coordinate", word)?;
    }
    if let &[_, _, _, w] = values {
        // tobj divides the coordinates by w.
        let weight = finite("vertex weight w", w)?;
        if weight == 0.0 {
            return Err("vertex weight w is zero".into());
        }
        for (x, word) in xyz.iter().zip(values) {
            if !(x / weight).is_finite() {
                return Err(format!(
                    "vertex coordinate {} divided by w {} is not finite",
                    shown(word),
                    shown(w)
                ));
            }
        }
    }
    let coloured = values.len() == 6;
    if coloured {
        for word in &values[3..] {
            number("vertex colour", word)?;
        }
    }
    // tobj fails on a face that reaches a vertex without colours when others have them.
    match seen.first_vertex {
        None => seen.first_vertex = Some((n, coloured)),
        Some((first, with)) if with != coloured => {
            return Err(format!(
                "vertex colours must be on every vertex or on none (line {first} has {}, \
                 this one has {})",
                if with { "them" } else { "none" },
                if coloured { "them" } else { "none" }
            ));
        }
        Some(_) => {}
    }
    seen.positions += 1;
    Ok(())
}

/// A 1-based or negative (relative) OBJ index `word` into `defined` items, resolved to
/// 1-based, or the problem with it.
fn index(word: &str, defined: i64, what: &str, items: &str) -> Result<i64, String> {
    let k: i64 = word
        .parse()
        .map_err(|e: std::num::ParseIntError| match e.kind() {
            std::num::IntErrorKind::PosOverflow | std::num::IntErrorKind::NegOverflow => {
                format!(
                    "{what} index {} is out of range ({defined} {items} defined so far)",
                    shown(word)
                )
            }
            _ => format!("{what} index {} is not an integer", shown(word)),
        })?;
    let resolved = if k < 0 { defined + k + 1 } else { k };
    if k == 0 || resolved < 1 || resolved > defined {
        return Err(format!(
            "{what} index {k} is out of range ({defined} {items} defined so far)"
        ));
    }
    Ok(resolved)
}

/// One vertex `v`, `v/vt`, `v//vn` or `v/vt/vn` of an `f` or `l` line.
fn scan_reference(element: &str, r: &str, seen: &Seen) -> Result<(), String> {
    let parts: Vec<&str> = r.split('/').collect();
    if parts.len() > 3 {
        return Err(format!(
            "{element} vertex {} has more than 3 indices (v/vt/vn)",
            shown(r)
        ));
    }
    let starts_with_integer = match parts[0].parse::<i64>() {
        Ok(_) => true,
        Err(e) => matches!(
            e.kind(),
            std::num::IntErrorKind::PosOverflow | std::num::IntErrorKind::NegOverflow
        ),
    };
    if !starts_with_integer {
        return Err(format!(
            "{element} vertex {} does not start with an integer index",
            shown(r)
        ));
    }
    index(
        parts[0],
        seen.positions,
        &format!("{element} vertex"),
        "vertices",
    )?;
    for (part, defined, what) in [
        (parts.get(1), seen.texcoords, "texture coordinate"),
        (parts.get(2), seen.normals, "normal"),
    ] {
        if let Some(p) = part.filter(|p| !p.is_empty()) {
            index(p, defined, what, &format!("{what}s"))
                .map_err(|e| format!("{element} vertex {}: {e}", shown(r)))?;
        }
    }
    Ok(())
}

/// Checks one OBJ line against everything `tobj` (or the mesh) would refuse, so that
/// the problem is reported with its line number: `tobj`'s own messages do not say where.
fn scan_line(n: usize, line: &str, seen: &mut Seen) -> Result<(), String> {
    let mut words = line.split_whitespace();
    let Some(keyword) = words.next() else {
        return Ok(());
    };
    let values: Vec<&str> = words.collect();
    match keyword {
        "v" => scan_vertex(n, &values, seen),
        "vt" => {
            if !(2..=3).contains(&values.len()) {
                return Err(format!(
                    "a texture coordinate is `vt u v` or `vt u v w`, found {} values",
                    values.len()
                ));
            }
            for word in &values {
                finite("texture coordinate", word)?;
            }
            seen.texcoords += 1;
            Ok(())
        }
        "vn" => {
            if values.len() != 3 {
                return Err(format!(
                    "a normal needs 3 components, found {}",
                    values.len()
                ));
            }
            for word in &values {
                finite("normal component", word)?;
            }
            seen.normals += 1;
            Ok(())
        }
        "f" | "l" => {
            let (element, least) = if keyword == "f" {
                ("face", 3)
            } else {
                ("line element", 2)
            };
            if values.len() < least {
                return Err(format!(
                    "a {element} needs at least {least} vertices, found {}",
                    values.len()
                ));
            }
            values
                .iter()
                .try_for_each(|r| scan_reference(element, r, seen))
        }
        "usemtl" => {
            // As tobj reads it: the name is what follows the first space.
            let name = line.split_once(' ').map_or("", |(_, name)| name.trim());
            if name.is_empty() {
                return Err("usemtl needs a material name".into());
            }
            Ok(())
        }
        _ => Ok(()),
    }
}

/// The first malformed line, as `line N: problem`.
fn scan(text: &str) -> Result<(), String> {
    let mut seen = Seen::default();
    for (i, line) in text.lines().enumerate() {
        scan_line(i + 1, line, &mut seen).map_err(|e| format!("line {}: {e}", i + 1))?;
    }
    Ok(())
}

/// Positions and triangles.
type Loaded = (Vec<[f32; 3]>, Vec<[u32; 3]>);

fn load_options() -> tobj::LoadOptions {
    tobj::LoadOptions {
        triangulate: true,
        single_index: false,
        ..tobj::LoadOptions::default()
    }
}

fn tobj_load(text: &str) -> tobj::LoadResult {
    tobj::load_obj_buf(&mut text.as_bytes(), &load_options(), |_| {
        // Materials are not needed: an absent .mtl file is no error here.
        Err(tobj::LoadError::OpenFileFailed)
    })
}

/// The line `tobj` fails on, for an error the scan did not foresee: the shortest
/// prefix of whole lines it refuses (found by bisection; an OBJ line only refers
/// backwards, so a refused prefix stays refused).
fn first_refused_line(text: &str) -> usize {
    let ends: Vec<usize> = text
        .split_inclusive('\n')
        .scan(0, |end, line| {
            *end += line.len();
            Some(*end)
        })
        .collect();
    let (mut lo, mut hi) = (1, ends.len().max(1));
    while lo < hi {
        let mid = lo + (hi - lo) / 2;
        if tobj_load(&text[..ends[mid - 1]]).is_err() {
            hi = mid;
        } else {
            lo = mid + 1;
        }
    }
    lo
}

/// All triangles of the file, in file order, on one position array.
fn load(path: &str) -> Result<Loaded, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{path}: cannot read: {e}"))?;
    scan(&text).map_err(|e| format!("{path}: {e}"))?;
    // Line elements (`l`) are not faces: tobj would make triangles of those with three
    // or more vertices. Blanked, they keep the line numbers.
    let text: String = text
        .split_inclusive('\n')
        .map(|line| match line.split_whitespace().next() {
            Some("l") => "\n",
            _ => line,
        })
        .collect();
    let (models, _materials) = tobj_load(&text).map_err(|e| {
        let n = first_refused_line(&text);
        format!("{path}: line {n}: not a valid OBJ line ({e})")
    })?;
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

/// `mesh` with its arguments.
pub fn run(args: &mut Args<'_>) -> Result<(), Error> {
    let o = parse(args)?;
    let (positions, indices) = load(&o.obj).map_err(|e| Error::Run(Failure::Input(e)))?;
    let mut table = vec![0u64; mesh::table_len(indices.len())];
    let started = std::time::Instant::now();
    let m = Mesh::new(&positions, &indices, &mut table)
        .map_err(|e| Error::Run(Failure::Input(format!("{}: {e}", o.obj))))?;
    let prepare = started.elapsed();
    if o.throughput {
        return throughput(&m, &o, prepare).map_err(Error::Run);
    }
    let mut out = crate::io::stdout();
    print_points(&m, &o, &mut out).map_err(Error::Run)?;
    out.flush().map_err(|e| Error::Run(Failure::Output(e)))
}

/// The per-set state of the sequence kinds (not `--exact`): point `i`'s 64-bit sample.
/// The high word picks the triangle (the sequence), the low word the point in it.
struct Samples {
    rng: Pcg32,
    parameter: u32,
    kind: Kind,
}

impl Samples {
    fn new(o: &Options, set: u32) -> Self {
        let mut rng = Pcg32::new(u64::from(o.seed), u64::from(set));
        let parameter = rng.next_u32();
        Samples {
            rng,
            parameter,
            kind: o.kind,
        }
    }

    /// The sample of point `i` (`i < 2^32`: the count is at most 2^32); called for
    /// `i = 0, 1, 2, ...` in order.
    fn next(&mut self, i: u64) -> u64 {
        let high = match self.kind {
            Kind::Random => self.rng.next_u32(),
            Kind::Owen => owen_base4(van_der_corput_base4(i as u32), self.parameter),
            _ => cranley_patterson(van_der_corput_base4(i as u32), self.parameter),
        };
        (u64::from(high) << 32) | u64::from(self.rng.next_u32())
    }
}

/// The `--exact` points of one set, generated one at a time from the per-triangle
/// `counts` ([`Mesh::apportion`]): the points [`Mesh::sample_exact`] writes into its
/// buffer, in the same order, without the buffer (`tests/mesh_cli.rs` compares them).
fn exact_points<'m>(
    m: &'m Mesh<'_, [f32; 3]>,
    counts: &'m [u64],
    shift: u64,
) -> impl Iterator<Item = MeshSample<[f32; 3]>> + 'm {
    counts.iter().enumerate().flat_map(move |(i, &c)| {
        (0..c).map(move |k| {
            // k < c: the quotient is below 2^64.
            let s = (((u128::from(k) << 64) | u128::from(shift)) / u128::from(c)) as u64;
            m.sample_triangle(i, s)
        })
    })
}

/// The shift of the strata of `--exact` set `set`.
fn exact_shift(o: &Options, set: u32) -> u64 {
    let mut rng = Pcg32::new(u64::from(o.seed), u64::from(set));
    (u64::from(rng.next_u32()) << 32) | u64::from(rng.next_u32())
}

/// Prints every point, one at a time: memory holds the mesh, its table and (for
/// `--exact`) one count per triangle, never anything per point.
fn print_points(m: &Mesh<'_, [f32; 3]>, o: &Options, out: &mut impl Write) -> Result<(), Failure> {
    let mut line = String::new();
    let mut counts = vec![
        0u64;
        if o.kind == Kind::Exact {
            m.triangle_count()
        } else {
            0
        }
    ];
    for set in 0..o.sets {
        let mut emit = |i: u64, s: &MeshSample<[f32; 3]>| -> std::io::Result<()> {
            let b = s.barycentric.to_f64();
            line.clear();
            let _ = writeln!(
                line,
                "{set} {i} {} {} {} {} {} {} {}",
                s.triangle, b[0], b[1], b[2], s.point[0], s.point[1], s.point[2]
            );
            out.write_all(line.as_bytes())
        };
        if o.kind == Kind::Exact {
            m.apportion(o.count, &mut counts)
                .map_err(|e| Failure::Input(e.to_string()))?;
            for (i, s) in exact_points(m, &counts, exact_shift(o, set)).enumerate() {
                emit(i as u64, &s)?;
            }
            continue;
        }
        let mut samples = Samples::new(o, set);
        for i in 0..o.count {
            emit(i, &m.sample(samples.next(i)))?;
        }
    }
    Ok(())
}

/// The points of `--throughput` go through buffers of this many points, reused.
const CHUNK: usize = 1 << 16;

fn throughput(
    m: &Mesh<'_, [f32; 3]>,
    o: &Options,
    prepare: std::time::Duration,
) -> Result<(), Failure> {
    let mut out = vec![MeshSample::default(); CHUNK];
    let mut u = vec![0u64; CHUNK];
    let mut counts = vec![0u64; m.triangle_count()];
    let mut elapsed = std::time::Duration::ZERO;
    let mut checksum = 0usize;
    let sum = |points: &[MeshSample<[f32; 3]>]| points.iter().map(|s| s.triangle).sum::<usize>();
    for set in 0..o.sets.max(1) {
        if o.kind == Kind::Exact {
            // Timed: the apportionment and the points, gathered chunk by chunk.
            let started = std::time::Instant::now();
            m.apportion(o.count, &mut counts)
                .map_err(|e| Failure::Input(e.to_string()))?;
            let mut filled = 0;
            for s in exact_points(m, &counts, u64::from(set)) {
                out[filled] = s;
                filled += 1;
                if filled == CHUNK {
                    checksum = checksum.wrapping_add(sum(&out));
                    filled = 0;
                }
            }
            checksum = checksum.wrapping_add(sum(&out[..filled]));
            elapsed += started.elapsed();
        } else {
            // Timed: `sample_slice` on each chunk (the samples are made outside).
            let mut samples = Samples::new(o, set);
            let mut done = 0u64;
            while done < o.count {
                let len = usize::try_from(o.count - done).map_or(CHUNK, |l| l.min(CHUNK));
                for (k, slot) in u[..len].iter_mut().enumerate() {
                    *slot = samples.next(done + k as u64);
                }
                let started = std::time::Instant::now();
                m.sample_slice(&u[..len], &mut out[..len])
                    .map_err(|e| Failure::Input(e.to_string()))?;
                elapsed += started.elapsed();
                checksum = checksum.wrapping_add(sum(&out[..len]));
                done += len as u64;
            }
        }
    }
    let total = o.count as f64 * f64::from(o.sets.max(1));
    let mut w = crate::io::stdout();
    writeln!(w, "triangles {}", m.triangle_count())?;
    writeln!(w, "checksum {checksum}")?;
    writeln!(w, "prepare_ms {:.3}", prepare.as_secs_f64() * 1e3)?;
    writeln!(w, "points_per_second {:.0}", total / elapsed.as_secs_f64())?;
    w.flush()?;
    Ok(())
}
