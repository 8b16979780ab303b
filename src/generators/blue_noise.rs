//! Per-pixel Cranley–Patterson offsets: a tileable blue-noise tile and a white-noise
//! hash for comparison.
//!
//! The tile is a 64 x 64 void-and-cluster rank array (Ulichney 1993: toroidal Gaussian
//! energy with sigma 1.5, the initial-pattern relaxation, then the three ranking
//! phases), shipped as `u16` ranks in [`TILE`]: **8 KiB of flash**. It is made by
//! `cargo run --release -p blue_noise_tile` from `tools/void_and_cluster.rs`, in
//! integer energies, and `tests/blue_noise_tile.rs` regenerates it and checks that it
//! equals the shipped table.
//!
//! Neighbouring pixels get offsets far apart in value, so the error of a per-pixel
//! randomized estimate moves to high spatial frequencies. The tile wraps, so any pixel
//! `(x, y)` is looked up at `(x mod 64, y mod 64)`.
//!
//! **Dimensions** are decorrelated by toroidal shifts: dimension `d > 0` reads the tile
//! at `(x + sx(d), y + sy(d))` with a shift from a hash of `d` (dimension 0 is
//! unshifted). A shift keeps the blue-noise spectrum of each dimension; two dimensions
//! read far-apart pixels, whose ranks are nearly uncorrelated. (The tile is the same, so
//! for many dimensions the set of shifts eventually repeats pairs; 4,096 shifts exist.)
//!
//! ```
//! use trisample::generators::blue_noise::{blue_noise_offset, white_noise_offset};
//!
//! // The offset is a 0.32 fixed-point value: add it (wrapping) to a sample.
//! let u = 0x1234_5678u32.wrapping_add(blue_noise_offset(10, 20, 0));
//! // The tile repeats every 64 pixels.
//! assert_eq!(blue_noise_offset(10, 20, 3), blue_noise_offset(74, 84, 3));
//! let _ = (u, white_noise_offset(10, 20, 0, 7));
//! ```

use super::random::{hash32, hash32_pair};

pub use super::blue_noise_tile::TILE;

/// Side of the tile in pixels.
pub const TILE_SIDE: u32 = 64;

/// The rank (0..4096) of pixel `(x, y)` of the tile for dimension `dim`.
#[inline]
#[must_use]
pub fn blue_noise_rank(x: u32, y: u32, dim: u32) -> u16 {
    let (sx, sy) = dimension_shift(dim);
    let px = x.wrapping_add(sx) % TILE_SIDE;
    let py = y.wrapping_add(sy) % TILE_SIDE;
    TILE.get((py * TILE_SIDE + px) as usize)
        .copied()
        .unwrap_or(0)
}

/// The blue-noise Cranley–Patterson offset of pixel `(x, y)` for dimension `dim`: the
/// rank as the top 12 bits, centred in its `2^-12` interval (`rank · 2^20 + 2^19`).
#[inline]
#[must_use]
pub fn blue_noise_offset(x: u32, y: u32, dim: u32) -> u32 {
    (u32::from(blue_noise_rank(x, y, dim)) << 20) | (1 << 19)
}

/// `out[k] = blue_noise_offset(x0 + k, y, dim)` (wrapping in `x`): the offsets of a
/// run of pixels on one row, e.g. a scanline.
pub fn fill_blue_noise_row(x0: u32, y: u32, dim: u32, out: &mut [u32]) {
    let mut x = x0;
    for o in out.iter_mut() {
        *o = blue_noise_offset(x, y, dim);
        x = x.wrapping_add(1);
    }
}

/// A white-noise offset: a hash of pixel, dimension and seed (every bit random).
#[inline]
#[must_use]
pub const fn white_noise_offset(x: u32, y: u32, dim: u32, seed: u32) -> u32 {
    hash32(hash32_pair(hash32_pair(x, y), hash32_pair(dim, seed)))
}

/// The toroidal shift of dimension `dim` (zero for dimension 0).
#[inline]
const fn dimension_shift(dim: u32) -> (u32, u32) {
    if dim == 0 {
        return (0, 0);
    }
    let h = hash32_pair(dim, 0x626e_7368);
    (h % TILE_SIDE, (h >> 16) % TILE_SIDE)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tile_is_a_permutation_of_the_ranks() {
        let mut seen = [false; 4096];
        for &r in &TILE {
            assert!(!seen[usize::from(r)], "rank {r} twice");
            seen[usize::from(r)] = true;
        }
    }

    #[test]
    fn offsets_wrap_and_dimensions_differ() {
        assert_eq!(
            blue_noise_offset(0, 0, 0),
            (u32::from(TILE[0]) << 20) | (1 << 19)
        );
        assert_eq!(
            blue_noise_offset(u32::MAX, 5, 1),
            blue_noise_offset(63, 5, 1)
        );
        let differ = (1..16)
            .filter(|&d| blue_noise_offset(3, 4, d) != blue_noise_offset(3, 4, 0))
            .count();
        assert!(differ >= 14);
        assert_ne!(
            white_noise_offset(1, 2, 3, 4),
            white_noise_offset(1, 2, 3, 5)
        );
    }

    #[test]
    fn row_fill_matches_the_scalar_lookup() {
        let mut row = [0u32; 200];
        fill_blue_noise_row(u32::MAX - 5, 7, 2, &mut row);
        for (k, &o) in row.iter().enumerate() {
            let x = (u32::MAX - 5).wrapping_add(k as u32);
            assert_eq!(o, blue_noise_offset(x, 7, 2));
        }
    }
}
