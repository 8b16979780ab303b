//! Compiles the seed's C++ (`benches/seed_cpp/seed.cpp`) for `benches/regimes.rs`, with
//! g++ at the profile's optimization level (`-O3` for `cargo bench`), so the regimes
//! bench can time the reference code itself beside the Rust port.
fn main() {
    println!("cargo::rerun-if-changed=benches/seed_cpp/seed.cpp");
    cc::Build::new()
        .cpp(true)
        .file("benches/seed_cpp/seed.cpp")
        .flag_if_supported("-std=c++17")
        .compile("trisample_lab_seed_cpp");
}
