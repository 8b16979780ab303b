//! Rough generation times for pmj02 / pmj02bn, and a stack-use probe.
//!
//! ```text
//! cargo run --release -p trisample-lab --example pmj_timing            # times for 4,096 and 65,536 points
//! cargo run --release -p trisample-lab --example pmj_timing -- --stack 8192   # 65,536 pmj02bn in an 8 KiB thread
//! cargo run --release -p trisample-lab --example pmj_timing -- --only pmj02bn       # one variant
//! cargo run --release -p trisample-lab --example pmj_timing -- --only pmj02bn 4096  # one count, best of 100
//! cargo run --release -p trisample-lab --example pmj_timing -- --hash   # hash of many seeds' points
//! ```
//!
//! `--hash` prints an FNV-1a hash of every point of both variants, for seeds 0-199 at
//! each count from 1 to 1,024, 0-39 at 2,048 and 4,096, 0-7 at 16,384 and 0-1 at
//! 65,536: a change meant to keep the points must keep it (`8730e1880c512139` at
//! `8ef4d0f` and after).
//!
//! Not a benchmark (those live with the speed work): one process, best of 5 runs (of 100
//! when a count is given).

use std::time::Instant;
use trisample::generators::pmj::{self, Variant};

fn run(variant: Variant, count: usize) -> Vec<[u32; 2]> {
    let mut out = vec![[0u32; 2]; count];
    let mut scratch = vec![0u32; pmj::scratch_words(count, variant)];
    pmj::points_into(&mut out, &mut scratch, variant, 1).expect("generation succeeds");
    out
}

/// FNV-1a over the points of many seeds and counts (see the module docs).
fn points_hash() -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for variant in [Variant::Pmj02, Variant::Pmj02Bn] {
        for log in [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 14, 16] {
            let seeds = match log {
                0..=10 => 200,
                11 | 12 => 40,
                14 => 8,
                _ => 2,
            };
            for seed in 0..seeds {
                let mut out = vec![[0u32; 2]; 1 << log];
                let mut scratch = vec![0u32; pmj::scratch_words(1 << log, variant)];
                pmj::points_into(&mut out, &mut scratch, variant, seed)
                    .expect("generation succeeds");
                for [x, y] in out {
                    for b in x.to_le_bytes().into_iter().chain(y.to_le_bytes()) {
                        h = (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3);
                    }
                }
            }
        }
    }
    h
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.first().is_some_and(|a| a == "--hash") {
        println!("{:016x}", points_hash());
        return;
    }
    if let [flag, bytes] = args.as_slice()
        && flag == "--stack"
    {
        let bytes: usize = bytes.parse().expect("--stack takes a byte count");
        let handle = std::thread::Builder::new()
            .stack_size(bytes)
            .spawn(|| run(Variant::Pmj02Bn, 1 << 16).len())
            .expect("thread starts");
        let n = handle.join().expect("thread finishes");
        println!("65536 pmj02bn points generated in a thread with a {bytes}-byte stack ({n})");
        return;
    }
    // `--only pmj02` / `--only pmj02bn` [count]: one variant (for a profiler), 100 runs
    // of one count if given.
    let variants: &[Variant] = match args.get(..2) {
        Some([flag, v]) if flag == "--only" && v == "pmj02" => &[Variant::Pmj02],
        Some([flag, v]) if flag == "--only" && v == "pmj02bn" => &[Variant::Pmj02Bn],
        _ => &[Variant::Pmj02, Variant::Pmj02Bn],
    };
    let one_count: Option<usize> = args.get(2).and_then(|c| c.parse().ok());
    let counts = one_count.map_or(vec![4096usize, 65536], |c| vec![c]);
    let runs = if one_count.is_some() { 100 } else { 5 };
    for &variant in variants {
        for &count in &counts {
            let mut best = f64::INFINITY;
            for _ in 0..runs {
                let t = Instant::now();
                let points = run(variant, count);
                best = best.min(t.elapsed().as_secs_f64());
                std::hint::black_box(points);
            }
            println!(
                "{variant:?} {count:>6} points: {:.2} ms (best of {runs})",
                best * 1e3
            );
        }
    }
}
