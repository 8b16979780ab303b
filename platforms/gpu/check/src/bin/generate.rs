//! Writes `platforms/gpu/generated/` (`generate`), or checks that it is current
//! (`generate --check`, exit 1 with the names of stale files). `generate --raw DIR`
//! writes naga's unsplit outputs to DIR, for inspection. Run by `platforms/gpu/generate.sh`.

use std::path::{Path, PathBuf};
use trisample_gpu_check::generate::{self, FILES};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../generated");
    if let [flag, raw] = args.as_slice()
        && flag == "--raw"
    {
        let (module, info) = generate::module();
        let raw = Path::new(raw);
        std::fs::create_dir_all(raw).unwrap();
        std::fs::write(raw.join("check.glsl"), generate::glsl_text(&module, &info)).unwrap();
        std::fs::write(raw.join("check.hlsl"), generate::hlsl_text(&module, &info)).unwrap();
        std::fs::write(raw.join("check.metal"), generate::msl_text(&module, &info)).unwrap();
        return;
    }
    let check = match args.as_slice() {
        [] => false,
        [flag] if flag == "--check" => true,
        _ => {
            eprintln!("usage: generate [--check | --raw DIR]");
            std::process::exit(2);
        }
    };
    let generated = generate::generate();
    let mut stale = Vec::new();
    for (name, contents) in FILES.iter().zip(generated.files()) {
        let path = dir.join(name);
        let current = std::fs::read(&path).ok();
        if current.as_deref() == Some(&contents[..]) {
            continue;
        }
        if check {
            stale.push(*name);
        } else {
            std::fs::write(&path, &contents).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
            println!("wrote generated/{name}");
        }
    }
    if !stale.is_empty() {
        eprintln!(
            "platforms/gpu/generated/ is stale ({}): run bash platforms/gpu/generate.sh and commit",
            stale.join(", ")
        );
        std::process::exit(1);
    }
    if check {
        println!(
            "platforms/gpu/generated/ is current ({} files)",
            FILES.len()
        );
    }
}
