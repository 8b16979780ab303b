//! Instruction-count harness: every case of `common::CASES` under callgrind, counted
//! only inside the case's own function (`--toggle-collect`), so start-up and input
//! generation are excluded. Counts are exact and repeatable, unlike times on a shared VM.
//!
//! ```text
//! cargo bench -p trisample-lab --bench instructions           # all cases (needs valgrind; ~1 minute)
//! cargo bench -p trisample-lab --bench instructions -- basu   # the cases whose name contains `basu`
//! ```
//!
//! Without valgrind it runs every case once natively (a smoke test) and says so.

mod common;

use common::{CASES, Case, Inputs, Outputs};
use std::process::Command;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    // Child mode, under valgrind: run one case once.
    if let Some(pos) = args.iter().position(|a| a == "--case") {
        let name = args.get(pos + 1).expect("--case needs a name");
        let case = CASES.iter().find(|c| c.name == name).expect("unknown case");
        let inputs = Inputs::new();
        let mut outputs = Outputs::new();
        (case.run)(&inputs, &mut outputs);
        return;
    }
    // `cargo bench` passes `--bench`; anything else not starting with `-` filters.
    let filter: Vec<&String> = args.iter().filter(|a| !a.starts_with('-')).collect();
    let selected: Vec<&Case> = CASES
        .iter()
        .filter(|c| filter.is_empty() || filter.iter().any(|f| c.name.contains(f.as_str())))
        .collect();
    let exe = std::env::current_exe().expect("own path");
    if Command::new("valgrind").arg("--version").output().is_err() {
        let inputs = Inputs::new();
        common::check_ports(&inputs);
        let mut outputs = Outputs::new();
        for case in &selected {
            (case.run)(&inputs, &mut outputs);
        }
        println!(
            "valgrind not found: ran {} cases once, counted nothing",
            selected.len()
        );
        return;
    }
    let mut rows = Vec::new();
    for case in &selected {
        let out_file = std::env::temp_dir().join(format!("trisample-callgrind-{}", case.name));
        let run = Command::new("valgrind")
            .arg("--tool=callgrind")
            .arg(format!("--callgrind-out-file={}", out_file.display()))
            // The case functions are `instructions::common::<name>` (module `common`).
            .arg(format!(
                "--toggle-collect=instructions::common::{}",
                case.name
            ))
            .arg(&exe)
            .args(["--case", case.name])
            .output()
            .expect("run valgrind");
        assert!(
            run.status.success(),
            "callgrind failed on {}: {}",
            case.name,
            String::from_utf8_lossy(&run.stderr)
        );
        let stderr = String::from_utf8_lossy(&run.stderr);
        // callgrind ends with `==pid== Collected : <Ir>`.
        let collected: u64 = stderr
            .lines()
            .find_map(|l| l.split("Collected :").nth(1))
            .and_then(|n| n.trim().parse().ok())
            .unwrap_or_else(|| panic!("no `Collected` line for {}: {stderr}", case.name));
        assert!(
            collected > 0,
            "nothing counted for {}: is the toggle pattern right?",
            case.name
        );
        let _ = std::fs::remove_file(&out_file);
        rows.push((*case, collected as f64 / case.items as f64));
    }
    let reference = rows
        .iter()
        .find(|(c, _)| c.name == "basu_owen_sample_slice")
        .map(|&(_, n)| n);
    println!(
        "| case | what | instructions per item | / <trisample::BasuOwen as trisample::Mapping>::sample_slice |"
    );
    println!("|---|---|---:|---:|");
    for (case, n) in &rows {
        let ratio = reference.map_or("-".into(), |r| format!("{:.2}", n / r));
        println!("| `{}` | {} | {n:.2} | {ratio} |", case.name, case.what);
    }
}
