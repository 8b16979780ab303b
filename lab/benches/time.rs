//! Time harness: every case of `common::CASES` under criterion, then one ratio table from
//! this run (nanoseconds per item, and each case's time relative to
//! `<trisample::BasuOwen as trisample::Mapping>::sample_slice`), the bars of issue 8, and the quality of the generated
//! point sets ((0,2) property, nearest-neighbour distances).
//!
//! Ratios use each case's fastest criterion sample: on a shared 2-core machine the other
//! load only ever adds time, so the minimum is the most repeatable figure; the median is
//! printed beside it.
//!
//! ```text
//! cargo bench -p trisample-lab --bench time                 # everything (about a minute)
//! cargo bench -p trisample-lab --bench time -- basu_owen    # a subset (the table lists what ran)
//! ```

mod common;

use common::{CASES, Inputs, Outputs};
use criterion::{Criterion, Throughput};
use std::path::{Path, PathBuf};
use std::time::{Duration, SystemTime};

fn output_dir() -> PathBuf {
    Path::new(env!("CARGO_TARGET_TMPDIR")).join("criterion")
}

fn main() {
    let inputs = Inputs::new();
    common::check_ports(&inputs);
    let mut outputs = Outputs::new();
    let started = SystemTime::now();
    let mut c = Criterion::default()
        .output_directory(&output_dir())
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2))
        .sample_size(30)
        .configure_from_args();
    {
        let mut group = c.benchmark_group("trisample");
        for case in CASES {
            group.sample_size(if common::is_slow(case) { 10 } else { 30 });
            group.throughput(Throughput::Elements(case.items as u64));
            group.bench_function(case.name, |b| {
                b.iter(|| (case.run)(&inputs, &mut outputs));
            });
        }
        group.finish();
    }
    c.final_summary();
    print_table(started);
    for line in common::check_point_sets() {
        println!("{line}");
    }
}

/// `(best, median)` time of one run of `name` in this process's run, in nanoseconds:
/// the fastest criterion sample (the least disturbed by other load on a shared machine)
/// and criterion's median estimate.
fn times_ns(name: &str, since: SystemTime) -> Option<(f64, f64)> {
    let dir = output_dir().join("trisample").join(name).join("new");
    let read = |file: &str| -> Option<serde_json::Value> {
        let path = dir.join(file);
        // A file from an earlier run (case filtered out now) would not be a ratio "in one run".
        if std::fs::metadata(&path).ok()?.modified().ok()? < since {
            return None;
        }
        serde_json::from_str(&std::fs::read_to_string(path).ok()?).ok()
    };
    let median = read("estimates.json")?["median"]["point_estimate"].as_f64()?;
    let sample = read("sample.json")?;
    let iters = sample["iters"].as_array()?;
    let times = sample["times"].as_array()?;
    let best = iters
        .iter()
        .zip(times)
        .filter_map(|(n, t)| Some(t.as_f64()? / n.as_f64()?))
        .fold(f64::INFINITY, f64::min);
    Some((best, median))
}

fn print_table(since: SystemTime) {
    let per_item: Vec<(&common::Case, f64, f64)> = CASES
        .iter()
        .filter_map(|c| {
            let (best, median) = times_ns(c.name, since)?;
            Some((c, best / c.items as f64, median / c.items as f64))
        })
        .collect();
    let find = |name: &str| {
        per_item
            .iter()
            .find(|(c, _, _)| c.name == name)
            .map(|&(_, best, median)| (best, median))
    };
    let reference = find("basu_owen_sample_slice");
    println!(
        "\n| case | what | ns per item, best | ns per item, median | best / <trisample::BasuOwen as trisample::Mapping>::sample_slice |"
    );
    println!("|---|---|---:|---:|---:|");
    for (case, best, median) in &per_item {
        let ratio = reference.map_or("-".into(), |(r, _)| format!("{:.2}", best / r));
        println!(
            "| `{}` | {} | {best:.3} | {median:.3} | {ratio} |",
            case.name, case.what
        );
    }
    println!();
    for bar in common::BARS {
        if let (Some(ours), Some(theirs)) = (find(bar.ours), find(bar.theirs)) {
            let (best, median) = (theirs.0 / ours.0, theirs.1 / ours.1);
            let verdict = if best >= bar.at_least {
                "met"
            } else {
                "NOT met"
            };
            println!(
                "bar: {} is {best:.2}x as fast as {} (best samples; {median:.2}x by medians), needs >= {}x: {verdict}",
                bar.ours, bar.theirs, bar.at_least
            );
        }
    }
}
