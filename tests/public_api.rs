//! The list of public items (`tests/public_api.txt`, generated from rustdoc JSON by
//! `tools/public_api.py` and checked current by CI) against the source and the places
//! that must cover every entry point.
//!
//! Fails when a `pub fn` in `src/` is missing from the list, when the list names a
//! function that no longer exists, and when a function is not called by the no-panic
//! binary (`platforms/no-panic/src/main.rs`) or not checked by a contract
//! (`tests/invariants/`, which the property tests and fuzz targets drive) or a test in
//! `tests/`. The coverage test is by name (a whole-word match), so it catches a new
//! function nobody calls, not every missing overload.

use std::collections::BTreeSet;
use std::fs;
use std::path::Path;

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

fn read(path: &str) -> String {
    fs::read_to_string(Path::new(ROOT).join(path)).unwrap_or_default()
}

/// `(file, name)` for every function and method of the list (`fn <path> <file>`).
fn registry() -> BTreeSet<(String, String)> {
    read("tests/public_api.txt")
        .lines()
        .filter_map(|l| {
            let mut it = l.split_whitespace();
            (it.next()? == "fn").then_some(())?;
            let path = it.next().expect("`fn <path> <file>`");
            let file = it.next().expect("`fn <path> <file>`");
            let name = path.rsplit("::").next().unwrap_or(path);
            Some((file.to_string(), name.to_string()))
        })
        .collect()
}

fn rust_files(dir: &Path, out: &mut Vec<std::path::PathBuf>) {
    for e in fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

/// The name after `pub fn` / `pub const fn` at the start of a line (not `pub(crate)`,
/// not a macro parameter such as `$name`).
fn public_fn(line: &str) -> Option<&str> {
    let rest = line.trim_start();
    let rest = rest
        .strip_prefix("pub fn ")
        .or_else(|| rest.strip_prefix("pub const fn "))?;
    let name: &str = rest
        .split(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
        .next()?;
    (!name.is_empty()).then_some(name)
}

fn is_word_in(name: &str, text: &str) -> bool {
    text.match_indices(name).any(|(i, _)| {
        let ok = |c: Option<char>| c.is_none_or(|c| !(c.is_ascii_alphanumeric() || c == '_'));
        ok(text[..i].chars().next_back()) && ok(text[i + name.len()..].chars().next())
    })
}

#[test]
fn every_public_function_is_in_the_registry_and_nothing_else_is() {
    let mut files = Vec::new();
    rust_files(&Path::new(ROOT).join("src"), &mut files);
    let mut found = BTreeSet::new();
    for f in &files {
        let rel = f
            .strip_prefix(ROOT)
            .unwrap()
            .to_string_lossy()
            .replace('\\', "/");
        for line in fs::read_to_string(f).unwrap().lines() {
            if let Some(n) = public_fn(line) {
                found.insert((rel.clone(), n.to_string()));
            }
        }
    }
    let listed = registry();
    let missing: Vec<_> = found.difference(&listed).collect();
    assert!(
        missing.is_empty(),
        "not in tests/public_api.txt (run python3 tools/public_api.py): {missing:?}"
    );
    // Entries not found literally must be macro-generated: their name appears in the file.
    for (f, n) in listed.difference(&found) {
        assert!(
            is_word_in(n, &read(f)),
            "tests/public_api.txt names {f} {n}, which is not there"
        );
    }
}

#[test]
fn every_registered_function_is_exercised_and_checked() {
    // The packaged crate (cargo package) has no platforms/ or fuzz/: nothing to compare.
    if !Path::new(ROOT)
        .join("platforms/no-panic/src/main.rs")
        .exists()
    {
        eprintln!("platforms/no-panic is not here (a packaged crate): coverage not checked");
        return;
    }
    let no_panic = read("platforms/no-panic/src/main.rs");
    let mut checks = String::new();
    for dir in ["tests/invariants", "tests"] {
        let mut files = Vec::new();
        rust_files(&Path::new(ROOT).join(dir), &mut files);
        for f in files {
            checks += &fs::read_to_string(f).unwrap();
        }
    }
    checks += &read("fuzz/src/lib.rs");
    let mut gaps = Vec::new();
    for (f, n) in registry() {
        if !is_word_in(&n, &no_panic) {
            gaps.push(format!(
                "{f} {n}: not called in platforms/no-panic/src/main.rs"
            ));
        }
        if !is_word_in(&n, &checks) {
            gaps.push(format!("{f} {n}: no check in tests/ or fuzz/"));
        }
    }
    assert!(gaps.is_empty(), "{}", gaps.join("\n"));
}
