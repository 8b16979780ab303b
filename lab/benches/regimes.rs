//! The x86 regimes harness (issue 24): the slice forms against the plain std loop and the
//! seed's own C++ in two memory regimes, in one process, as ratios.
//!
//! Why a second time harness: `benches/time.rs` times batches of 4,096 samples that stay
//! in cache, and an outside harness timing 2^20 samples (its buffers do not fit in L2)
//! disagreed with it. Here every case runs at three sizes, with fresh buffers per size:
//!
//! - **in cache**: 4,096 samples (inputs and outputs 64 to 80 KB: L2),
//! - **2^20**: the outside harness's size (16 to 20 MB: L3 on this VM's EPYC),
//! - **streaming**: 2^24 samples (256 to 320 MB: DRAM).
//!
//! Time is the thread's CPU time (`CLOCK_THREAD_CPUTIME_ID`), which leaves out the time
//! the thread is descheduled, so a shared machine's other load changes the figures much
//! less than wall time; each figure is the best of [`REPEATS`] repetitions, and every
//! repetition runs the cases round-robin, so a change in load falls on all of them.
//!
//! ```text
//! cargo bench -p trisample-lab --bench regimes
//! ```
//!
//! The seed's C++ (`benches/seed_cpp/seed.cpp`, compiled by `build.rs` with g++ -O3) is
//! the reference code itself; `seed_loop_f32` is the Rust port the other harnesses use.
//! The two BASELINEs are what a user with std writes: the zipped loop is the one
//! `benches/time.rs` times, the indexed loop the form an outside harness writes.

mod common;

use common::ports;
use std::hint::black_box;
use trisample::generators::random::Pcg32;
use trisample::{Barycentric, BasuOwen, Mapping, basu_owen, sample_to_f32};

// The static library build.rs compiles (its directory is on the link path).
#[link(name = "trisample_lab_seed_cpp", kind = "static")]
unsafe extern "C" {
    /// `out[i] = LowDiscrepancySampleTriangle(u[i])` for `i < n` (the seed's C++).
    fn trisample_lab_seed_cpp_slice(u: *const f32, out: *mut [f32; 3], n: usize);
}

/// Repetitions per case and size (the best is kept).
const REPEATS: usize = 15;
/// Each timed call covers at least this many samples (small sizes are repeated).
const MIN_SAMPLES_PER_TIMING: usize = 1 << 18;
/// The seed loops take about 100 ns per sample: not timed at the streaming size (they
/// are compute-bound, which the 2^20 row shows).
const SLOW_MAX: usize = 1 << 20;

/// The sizes, with their names in the table.
const SIZES: [(&str, usize); 3] = [
    ("in cache (4,096)", 4096),
    ("2^20 (L3)", 1 << 20),
    ("streaming (2^24)", 1 << 24),
];

struct Data {
    u32s: Vec<u32>,
    f32s: Vec<f32>,
    pairs: Vec<[u32; 2]>,
    bary: Vec<Barycentric>,
    f32x3: Vec<[f32; 3]>,
    soa: [Vec<u32>; 3],
}

impl Data {
    fn new(n: usize) -> Self {
        let mut rng = Pcg32::from_seed(0x7265_6769);
        let u32s: Vec<u32> = (0..n).map(|_| rng.next_u32()).collect();
        let f32s = u32s.iter().map(|&u| sample_to_f32(u)).collect();
        let pairs = (0..n).map(|_| [rng.next_u32(), rng.next_u32()]).collect();
        Self {
            u32s,
            f32s,
            pairs,
            bary: vec![Barycentric::CENTROID; n],
            f32x3: vec![[0.0; 3]; n],
            soa: [(); 3].map(|()| vec![0; n]),
        }
    }
}

struct Case {
    name: &'static str,
    what: &'static str,
    slow: bool,
    run: fn(&mut Data),
}

#[inline(never)]
fn plain_std_sqrt_u32_loop(d: &mut Data) {
    for (o, &u) in black_box(&mut d.f32x3).iter_mut().zip(black_box(&d.pairs)) {
        *o = ports::plain_std_sqrt_u32(u);
    }
}

#[inline(never)]
fn plain_std_sqrt_u32_indexed(d: &mut Data) {
    let (pairs, out) = (black_box(&d.pairs), black_box(&mut d.f32x3));
    let n = pairs.len().min(out.len());
    for i in 0..n {
        out[i] = ports::plain_std_sqrt_u32(pairs[i]);
    }
}

#[inline(never)]
fn seed_cpp(d: &mut Data) {
    let (u, out) = (black_box(&d.f32s), black_box(&mut d.f32x3));
    let n = u.len().min(out.len());
    // SAFETY: both pointers are valid for `n` elements, and the C++ reads `u` and writes
    // `out` only within them.
    unsafe { trisample_lab_seed_cpp_slice(u.as_ptr(), out.as_mut_ptr(), n) }
}

#[inline(never)]
fn seed_loop_f32(d: &mut Data) {
    for (o, &u) in black_box(&mut d.f32x3).iter_mut().zip(black_box(&d.f32s)) {
        *o = ports::seed_loop_f32(black_box(u));
    }
}

#[inline(never)]
fn basu_owen_sample_slice(d: &mut Data) {
    BasuOwen::sample_slice(black_box(&d.u32s), black_box(&mut d.bary)).unwrap();
}

#[inline(never)]
fn basu_owen_sample_slice_soa(d: &mut Data) {
    let [b0, b1, b2] = &mut d.soa;
    basu_owen::sample_slice_soa(black_box(&d.u32s), black_box([b0, b1, b2])).unwrap();
}

#[inline(never)]
fn basu_owen_sample_f32_slice(d: &mut Data) {
    basu_owen::sample_f32_slice(black_box(&d.f32s), black_box(&mut d.f32x3)).unwrap();
}

const CASES: [Case; 7] = [
    Case {
        name: "plain_std_sqrt_u32_loop",
        what: "BASELINE: traditional map from u32 pairs, zipped loop (benches/time.rs)",
        slow: false,
        run: plain_std_sqrt_u32_loop,
    },
    Case {
        name: "plain_std_sqrt_u32_indexed",
        what: "BASELINE: the same, indexed loop",
        slow: false,
        run: plain_std_sqrt_u32_indexed,
    },
    Case {
        name: "seed_cpp",
        what: "REFERENCE: the seed's C++ (g++ -O3), in a C++ loop",
        slow: true,
        run: seed_cpp,
    },
    Case {
        name: "seed_loop_f32",
        what: "PORT: the seed's loop in Rust",
        slow: true,
        run: seed_loop_f32,
    },
    Case {
        name: "basu_owen_sample_slice",
        what: "BasuOwen::sample_slice (Barycentric, AoS)",
        slow: false,
        run: basu_owen_sample_slice,
    },
    Case {
        name: "basu_owen_sample_slice_soa",
        what: "basu_owen::sample_slice_soa (three u32 arrays)",
        slow: false,
        run: basu_owen_sample_slice_soa,
    },
    Case {
        name: "basu_owen_sample_f32_slice",
        what: "basu_owen::sample_f32_slice (the f32 facade)",
        slow: false,
        run: basu_owen_sample_f32_slice,
    },
];

/// The ratios of the issue's goals: `(numerator, denominator, goal, at_most)`.
const GOALS: [(&str, &str, f64, bool); 6] = [
    (
        "basu_owen_sample_slice",
        "plain_std_sqrt_u32_loop",
        1.5,
        true,
    ),
    (
        "basu_owen_sample_slice",
        "plain_std_sqrt_u32_indexed",
        1.5,
        true,
    ),
    (
        "basu_owen_sample_slice_soa",
        "plain_std_sqrt_u32_loop",
        1.5,
        true,
    ),
    ("seed_cpp", "basu_owen_sample_slice", 70.0, false),
    ("seed_loop_f32", "basu_owen_sample_slice", 70.0, false),
    (
        "basu_owen_sample_f32_slice",
        "basu_owen_sample_slice",
        1.3,
        true,
    ),
];

/// The calling thread's CPU time in nanoseconds.
fn thread_cpu_ns() -> f64 {
    let mut t = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: `t` is a valid timespec to write; the clock id is a constant Linux knows.
    let rc = unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut t) };
    assert_eq!(rc, 0, "clock_gettime(CLOCK_THREAD_CPUTIME_ID) failed");
    t.tv_sec as f64 * 1e9 + t.tv_nsec as f64
}

/// The seed's C++ against the Rust port (the same f32 operations in the same order, so
/// the same bits) and the exact centroid, before anything is timed.
fn check_seed_cpp() {
    let mut d = Data::new(4096);
    seed_cpp(&mut d);
    for (&u, got) in d.f32s.iter().zip(&d.f32x3) {
        assert_eq!(
            *got,
            ports::seed_loop_f32(u),
            "seed C++ and Rust port at u = {u}"
        );
        let exact = basu_owen::sample_f32(u);
        for k in 0..3 {
            assert!((got[k] - exact[k]).abs() <= 2e-7, "seed C++ at u = {u}");
        }
    }
}

fn main() {
    if std::env::args().any(|a| a == "--list") {
        return;
    }
    common::check_ports(&common::Inputs::new());
    check_seed_cpp();
    // best[size][case], ns per sample.
    let mut best = [[f64::NAN; CASES.len()]; SIZES.len()];
    for (s, &(_, n)) in SIZES.iter().enumerate() {
        let mut d = Data::new(n);
        let calls = MIN_SAMPLES_PER_TIMING.div_ceil(n);
        for (c, case) in CASES.iter().enumerate() {
            if case.slow && n > SLOW_MAX {
                continue;
            }
            (case.run)(&mut d); // warm-up: page in the outputs
            best[s][c] = f64::INFINITY;
        }
        for _ in 0..REPEATS {
            for (c, case) in CASES.iter().enumerate() {
                if best[s][c].is_nan() {
                    continue;
                }
                let start = thread_cpu_ns();
                for _ in 0..calls {
                    (case.run)(&mut d);
                }
                let ns = (thread_cpu_ns() - start) / (calls * n) as f64;
                best[s][c] = best[s][c].min(ns);
            }
        }
    }
    println!("\nns per sample (thread CPU time, best of {REPEATS}):\n");
    print!("| case | what |");
    for (name, _) in SIZES {
        print!(" {name} |");
    }
    println!("\n|---|---|{}", "---:|".repeat(SIZES.len()));
    for (c, case) in CASES.iter().enumerate() {
        print!("| `{}` | {} |", case.name, case.what);
        for row in &best {
            print!(" {} |", fmt(row[c], 3));
        }
        println!();
    }
    println!("\nratios in this run, against the goals of issue 24:\n");
    print!("| ratio | goal |");
    for (name, _) in SIZES {
        print!(" {name} |");
    }
    println!("\n|---|---|{}", "---:|".repeat(SIZES.len()));
    let index = |name: &str| CASES.iter().position(|c| c.name == name).unwrap();
    for (num, den, goal, at_most) in GOALS {
        let sign = if at_most { "≤" } else { "≥" };
        print!("| `{num}` ÷ `{den}` | {sign} {goal} |");
        for row in &best {
            let r = row[index(num)] / row[index(den)];
            let verdict = if r.is_nan() {
                ""
            } else if (at_most && r <= goal) || (!at_most && r >= goal) {
                " met"
            } else {
                " NOT met"
            };
            print!(" {}{verdict} |", fmt(r, 2));
        }
        println!();
    }
}

fn fmt(x: f64, digits: usize) -> String {
    if x.is_nan() {
        "-".to_string()
    } else {
        format!("{x:.digits$}")
    }
}
