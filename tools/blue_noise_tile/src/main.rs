//! Regenerate the shipped blue-noise tile, `src/generators/blue_noise_tile.rs`.
//!
//! ```text
//! cargo run --release -p blue_noise_tile            # rewrites the file
//! cargo run --release -p blue_noise_tile -- out.rs  # writes elsewhere
//! ```
//!
//! Deterministic: `tests/blue_noise_tile.rs` regenerates the table and compares.

#[path = "../../void_and_cluster.rs"]
mod void_and_cluster;

fn main() {
    let path = std::env::args().nth(1).unwrap_or_else(|| {
        concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../src/generators/blue_noise_tile.rs"
        )
        .to_string()
    });
    let ranks = void_and_cluster::generate();
    std::fs::write(&path, void_and_cluster::table_source(&ranks)).expect("write the table");
    println!("wrote {path}");
}
