//! `trisample::bits`: the permutations against bit-by-bit definitions.

use trisample::bits::{
    nonzero_u32, nonzero_u64, unzip_u32, unzip_u64, xor_scan_down_u32, xor_scan_down_u64, zip_u32,
    zip_u64,
};

fn unzip_plain(x: u64, bits: u32) -> u64 {
    let half = bits / 2;
    (0..half).fold(0, |acc, j| {
        acc | ((x >> (2 * j)) & 1) << j | ((x >> (2 * j + 1)) & 1) << (half + j)
    })
}

fn suffix_parity_plain(x: u64, bits: u32) -> u64 {
    (0..bits).fold(0, |acc, j| {
        acc | u64::from((x >> j).count_ones() % 2 == 1) << j
    })
}

/// unzip is the documented permutation, zip its inverse (both orders), and the scan is
/// the suffix parity, for the 32- and 64-bit forms.
pub fn permutations(x: u64) {
    let x32 = x as u32;
    assert_eq!(u64::from(unzip_u32(x32)), unzip_plain(x32.into(), 32));
    assert_eq!(zip_u32(unzip_u32(x32)), x32);
    assert_eq!(unzip_u32(zip_u32(x32)), x32);
    assert_eq!(
        u64::from(xor_scan_down_u32(x32)),
        suffix_parity_plain(x32.into(), 32)
    );
    assert_eq!(unzip_u64(x), unzip_plain(x, 64));
    assert_eq!(zip_u64(unzip_u64(x)), x);
    assert_eq!(unzip_u64(zip_u64(x)), x);
    assert_eq!(xor_scan_down_u64(x), suffix_parity_plain(x, 64));
    // nonzero: the branch-free `[x != 0]` against the comparison.
    assert_eq!(nonzero_u32(x32), u32::from(x32 != 0));
    assert_eq!(nonzero_u64(x), u64::from(x != 0));
    assert_eq!(nonzero_u64(x >> 63 << 63), x >> 63);
}
