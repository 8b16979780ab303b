//! Progress bars (indicatif; hidden automatically when stderr is not a terminal) and a
//! small work-sharing parallel map over the machine's cores.

use indicatif::{ProgressBar, ProgressStyle};
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

/// A bar for a stage of `len` steps.
pub fn bar(len: u64, what: &str) -> ProgressBar {
    let pb = ProgressBar::new(len);
    pb.set_style(
        ProgressStyle::with_template(
            "{prefix:>13} [{bar:40}] {pos}/{len} {msg} ({elapsed}, eta {eta})",
        )
        .unwrap_or_else(|_| ProgressStyle::default_bar())
        .progress_chars("=> "),
    );
    pb.set_prefix(what.to_string());
    pb
}

/// Finishes a bar and returns a one-line record of how long the stage took.
pub fn done(pb: &ProgressBar, started: Instant) -> f64 {
    pb.finish_and_clear();
    started.elapsed().as_secs_f64()
}

/// `f(i)` for `i in 0..n`, spread over `threads` threads, in index order; `pb` advances
/// by one per item.
pub fn par_map<T: Send>(
    n: usize,
    threads: usize,
    pb: &ProgressBar,
    f: impl Fn(usize) -> T + Sync,
) -> Vec<T> {
    let next = AtomicUsize::new(0);
    let results: Mutex<Vec<Option<T>>> = Mutex::new((0..n).map(|_| None).collect());
    std::thread::scope(|scope| {
        for _ in 0..threads.max(1) {
            scope.spawn(|| {
                loop {
                    let i = next.fetch_add(1, Ordering::Relaxed);
                    if i >= n {
                        break;
                    }
                    let value = f(i);
                    if let Ok(mut r) = results.lock() {
                        r[i] = Some(value);
                    }
                    pb.inc(1);
                }
            });
        }
    });
    results
        .into_inner()
        .unwrap_or_else(std::sync::PoisonError::into_inner)
        .into_iter()
        .map(|v| v.expect("every index was computed"))
        .collect()
}
