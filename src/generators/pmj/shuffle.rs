//! The order in which a doubling visits the existing points: a block-preserving
//! shuffle of their indices, so that every prefix of the visiting order keeps the net
//! properties of the points it starts from.

use crate::generators::random::{hash32, hash32_pair};

/// A bijection of `0..2^bits` that maps aligned blocks of `2^k` indices onto aligned
/// blocks (a hash-driven nested flip of the index bits, most significant first, each
/// flip decided by the bits above it). So the first half of the shuffled order is one
/// half of the original block, which keeps every net property of the visiting order.
pub(super) fn shuffle_index(i: u32, bits: u32, key: u32) -> u32 {
    let mut out = i;
    for b in 0..bits {
        let above = i >> b >> 1;
        let marker = (above << 5) | b;
        if hash32(hash32_pair(key, marker)) & 1 == 1 {
            out ^= 1 << b;
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shuffle_is_a_block_preserving_bijection() {
        for bits in 0..8 {
            let n = 1u32 << bits;
            let mut seen = [false; 256];
            for i in 0..n {
                let s = shuffle_index(i, bits, 1234);
                assert!(s < n);
                assert!(!seen[s as usize]);
                seen[s as usize] = true;
                // Aligned blocks map onto aligned blocks: the bits above b of the image
                // depend only on the bits above b of the index.
                for b in 0..bits {
                    // k: same bits as i above bit b, bits 0..=b flipped.
                    let k = i ^ ((2 << b) - 1);
                    assert_eq!(shuffle_index(k, bits, 1234) >> (b + 1), s >> (b + 1));
                }
            }
        }
    }
}
