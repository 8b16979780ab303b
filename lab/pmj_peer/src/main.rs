//! Same-process timing: the `pmj` crate (built from its source, see Cargo.toml) against
//! trisample's pmj02 and pmj02bn at one count (issue 24, goal 3).
//!
//! Arguments: `count runs rounds [case]`. Each round times every case once per run, on
//! seeds `0..runs`, alternately, and prints the best of each; `case` (0 to 4, the order
//! printed) times only that one, for callgrind. The crate is driven by a minimal PCG32
//! `RngCore` below; it draws four numbers per candidate, so its time depends on the
//! generator it is given.
use std::time::Instant;
use trisample::generators::pmj::{self as tpmj, Variant};

struct Pcg(u64);
impl rand_core::RngCore for Pcg {
    fn next_u32(&mut self) -> u32 {
        let old = self.0;
        self.0 = old
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        let xs = (((old >> 18) ^ old) >> 27) as u32;
        xs.rotate_right((old >> 59) as u32)
    }
    fn next_u64(&mut self) -> u64 {
        (u64::from(self.next_u32()) << 32) | u64::from(self.next_u32())
    }
    fn fill_bytes(&mut self, d: &mut [u8]) {
        for b in d {
            *b = self.next_u32() as u8;
        }
    }
    fn try_fill_bytes(&mut self, d: &mut [u8]) -> Result<(), rand_core::Error> {
        self.fill_bytes(d);
        Ok(())
    }
}

fn tri(variant: Variant, n: usize, seed: u32) -> f32 {
    let mut out = vec![[0u32; 2]; n];
    let mut scratch = vec![0u32; tpmj::scratch_words(n, variant)];
    tpmj::points_into(&mut out, &mut scratch, variant, seed).unwrap();
    out[n - 1][0] as f32
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let n: usize = args.first().and_then(|a| a.parse().ok()).unwrap_or(4096);
    let runs: usize = args.get(1).and_then(|a| a.parse().ok()).unwrap_or(50);
    let rounds: usize = args.get(2).and_then(|a| a.parse().ok()).unwrap_or(3);
    let only: Option<usize> = args.get(3).and_then(|a| a.parse().ok());
    let names = [
        "pmj crate pmj02",
        "pmj crate 10 cand (retry 9)",
        "pmj crate 100 cand (retry 99)",
        "trisample pmj02",
        "trisample pmj02bn",
    ];
    for round in 0..rounds {
        let mut best = [f64::INFINITY; 5];
        for r in 0..runs {
            for (c, b) in best.iter_mut().enumerate() {
                if only.is_some_and(|o| o != c) {
                    continue;
                }
                let t = Instant::now();
                let v = match c {
                    0 => peer::generate_peer(n, 0, r),
                    1 => peer::generate_peer(n, 9, r),
                    2 => peer::generate_peer(n, 99, r),
                    3 => tri(Variant::Pmj02, n, r as u32),
                    _ => tri(Variant::Pmj02Bn, n, r as u32),
                };
                *b = b.min(t.elapsed().as_secs_f64());
                std::hint::black_box(v);
            }
        }
        println!("round {round} (n {n}, best of {runs}):");
        for (name, b) in names.iter().zip(best) {
            println!("  {name:32} {:.3} ms", b * 1e3);
        }
        println!(
            "  ratio pmj 10-cand / pmj02bn: {:.2}x; pmj 100-cand / pmj02bn: {:.2}x; pmj pmj02 / trisample pmj02: {:.2}x",
            best[1] / best[4],
            best[2] / best[4],
            best[0] / best[3]
        );
    }
}

mod peer {
    pub fn generate_peer(n: usize, retry: u32, seed: usize) -> f32 {
        let mut rng = super::Pcg(seed as u64 * 2 + 1);
        let s = ::pmj::generate(n, retry, &mut rng);
        s[n - 1].x()
    }
}
