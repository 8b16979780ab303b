//! `report`: the seed's figures and its variance experiment, reproduced and extended.
//!
//! ```text
//! cargo run --release -p trisample-lab --bin report                  # the full report (about 80 s of CPU)
//! cargo run --release -p trisample-lab --bin report -- --quick       # the CI version (about 5 s of CPU)
//! ```
//!
//! Everything is written to `target/report/` (or `--out DIR`): the figures (SVG), the
//! renders and their error images (PNG), log-log plots (SVG), `summary.md`,
//! `report.md` (every table), `tables.csv` and `index.html` (all of it on one page);
//! the seed's experiment under the seed's conditions (`seed_conditions.csv`,
//! `seed_conditions.md`, `seed_*.png`) and the geometry map (`geometry_map.csv`,
//! `geometry_law.csv`, `geometry_map.svg`); pbrt-v4's triangle-light sampling against
//! Basu–Owen (`light_sampling.csv`, `light_sampling.md`, `light_sampling.svg`, `ls_*.png`).
//! The summary table is also printed.

mod convergence;
mod discrepancy;
mod figures;
mod geometry;
mod geometry_map;
mod images;
mod light_sampling;
mod md_html;
mod methods;
mod progress;
mod render;
mod seed_conditions;
mod seed_output;
mod spherical;
mod summary;
mod svg;

use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

const USAGE: &str = "usage: report [--quick] [--out DIR] [--threads N]
  --quick      small sizes for CI (about 5 s of CPU)
  --out DIR    output directory (default: target/report)
  --threads N  worker threads (default: all cores)";

struct Args {
    quick: bool,
    out: PathBuf,
    threads: usize,
}

fn parse_args() -> Result<Args, String> {
    let target = std::env::var_os("CARGO_TARGET_DIR").map_or_else(
        // The workspace's target directory (lab/ is a member of the root workspace).
        || PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../target"),
        PathBuf::from,
    );
    let mut args = Args {
        quick: false,
        out: target.join("report"),
        threads: std::thread::available_parallelism().map_or(1, usize::from),
    };
    let mut it = std::env::args().skip(1);
    while let Some(a) = it.next() {
        match a.as_str() {
            "--quick" => args.quick = true,
            "--out" => args.out = it.next().ok_or("--out needs a directory")?.into(),
            "--threads" => {
                args.threads = it
                    .next()
                    .and_then(|t| t.parse().ok())
                    .filter(|&t| t > 0)
                    .ok_or("--threads needs a positive integer")?;
            }
            "-h" | "--help" => return Err(String::new()),
            other => return Err(format!("unknown argument `{other}`")),
        }
    }
    Ok(args)
}

fn main() -> ExitCode {
    let args = match parse_args() {
        Ok(a) => a,
        Err(msg) => {
            if msg.is_empty() {
                println!("{USAGE}");
                return ExitCode::SUCCESS;
            }
            eprintln!("report: {msg}\n{USAGE}");
            return ExitCode::from(2);
        }
    };
    match run(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("report: {e}");
            ExitCode::from(1)
        }
    }
}

fn run(args: &Args) -> Result<(), Box<dyn std::error::Error>> {
    let started = Instant::now();
    let out = &args.out;
    std::fs::create_dir_all(out)?;
    discrepancy::self_check()?;
    let powers = |k: u32| (1..=k).map(|i| 4usize.pow(i)).collect::<Vec<_>>();
    let (render_cfg, conv_ns, conv_reps, disc_reps) = if args.quick {
        (
            render::Config {
                width: 64,
                height: 48,
                spps: vec![4, 16, 64, 256],
                reps: 1,
                threads: args.threads,
            },
            powers(6),
            64,
            4,
        )
    } else {
        (
            render::Config {
                width: 128,
                height: 96,
                spps: vec![4, 16, 64, 256],
                reps: 4,
                threads: args.threads,
            },
            powers(7),
            256,
            16,
        )
    };
    let map = geometry_map::run(if args.quick { 128 } else { 1024 }, args.threads);
    std::fs::write(out.join("geometry_map.csv"), geometry_map::csv(&map))?;
    std::fs::write(out.join("geometry_law.csv"), geometry_map::law_csv(&map))?;
    let seed_cfg = seed_conditions::Config {
        width: if args.quick { 64 } else { 128 },
        height: if args.quick { 48 } else { 96 },
        spps: vec![4, 16, 64, 256],
        reps: if args.quick { 2 } else { 8 },
        threads: args.threads,
        image_spp: 16,
    };
    let seed = seed_conditions::run(&seed_cfg, out)?;
    std::fs::write(out.join("seed_conditions.csv"), seed_output::csv(&seed))?;
    std::fs::write(out.join("geometry_map.svg"), geometry_map::svg(&map))?;
    let seed_md = format!(
        "{}\n### Where Basu–Owen wins: the geometry map\n\n{}",
        seed_output::markdown(&seed),
        geometry_map::markdown(&map)
    );
    std::fs::write(out.join("seed_conditions.md"), &seed_md)?;
    // Issue 23: pbrt-v4's triangle-light sampling on the seed's scene, sharing the seed
    // experiment's references.
    let ls_cfg = light_sampling::Config {
        width: seed_cfg.width,
        height: seed_cfg.height,
        reps: if args.quick { 3 } else { 8 },
        threads: args.threads,
        image_spp: 16,
    };
    let ls = light_sampling::run(&ls_cfg, &seed, out)?;
    let ls_md = light_sampling::markdown(&ls, args.quick);
    std::fs::write(out.join("light_sampling.csv"), light_sampling::csv(&ls))?;
    std::fs::write(out.join("light_sampling.md"), &ls_md)?;
    std::fs::write(out.join("light_sampling.svg"), light_sampling::svg(&ls))?;
    let seed_html = format!(
        "{}{}",
        light_sampling::html(&ls, ls_cfg.image_spp, &ls_md),
        seed_output::html(&seed, seed_cfg.image_spp, &seed_md)
    );
    let seed_md = format!("{ls_md}\n{seed_md}");
    let figures = figures::run(out)?;
    let render = render::run(&render_cfg, out)?;
    let (conv, integrands) = convergence::run(&conv_ns, conv_reps, args.threads, out)?;
    let disc = discrepancy::run(&conv_ns, disc_reps, args.threads, out)?;
    let sph = spherical::run(&conv_ns, conv_reps, args.threads, out)?;
    let all = summary::All {
        quick: args.quick,
        threads: args.threads,
        figures: &figures,
        render: &render,
        convergence: &conv,
        integrands: &integrands,
        discrepancy: &disc,
        spherical: sph.as_ref(),
        seed_html: &seed_html,
        seed_md: &seed_md,
        seconds: started.elapsed().as_secs_f64(),
    };
    let text = summary::summary(&all);
    summary::write_all(&all, out, &text)?;
    println!("{text}");
    println!("Exact values:\n\n{}", summary::exact_values(&integrands));
    for f in figures.iter().filter(|f| f.missing.is_some()) {
        println!(
            "figure {} not drawn: {}",
            f.file,
            f.missing.as_deref().unwrap_or("")
        );
    }
    println!("\nWritten to {}", out.display());
    Ok(())
}
