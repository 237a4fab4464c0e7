//! Proptests of the bit packing the stream is made of, and of the quantisers.

use kaiten::codec::bits::{BitReader, BitWriter, read_bits_at};
use kaiten::codec::stream::{component_bits, dequantize, quantize};
use proptest::prelude::*;

proptest! {
    #[test]
    fn values_read_back_as_written(items in prop::collection::vec((any::<u32>(), 0u32..=32), 0..200)) {
        let mut w = BitWriter::new();
        for &(v, b) in &items {
            w.write(v, b);
        }
        let total: usize = items.iter().map(|&(_, b)| b as usize).sum();
        prop_assert_eq!(w.bit_len(), total);
        let bytes = w.finish();
        prop_assert_eq!(bytes.len(), total.div_ceil(8));
        let mut r = BitReader::new(&bytes);
        let mut pos = 0usize;
        for &(v, b) in &items {
            let mask = if b == 32 { u32::MAX } else { (1u32 << b) - 1 };
            prop_assert_eq!(read_bits_at(&bytes, pos, b), v & mask);
            prop_assert_eq!(r.read(b), Some(v & mask));
            pos += b as usize;
        }
        prop_assert!(r.remaining() < 8);
        // Past the end: refused by the reader, zeros from random access, never a panic.
        prop_assert_eq!(r.read(9), None);
        prop_assert_eq!(read_bits_at(&bytes, bytes.len() * 8 + 3, 17), 0);
    }

    #[test]
    fn a_read_past_the_end_leaves_the_position(len in 0usize..16, first in 0u32..=32, second in 0u32..=32) {
        let bytes = vec![0xA5u8; len];
        let mut r = BitReader::new(&bytes);
        let a = r.read(first);
        prop_assert_eq!(a.is_some(), first as usize <= len * 8);
        let at = r.position();
        let b = r.read(second);
        if b.is_none() {
            prop_assert_eq!(r.position(), at);
        }
    }

    #[test]
    fn quantising_errs_by_at_most_half_a_step(lo in -10.0f32..10.0, ext in 0.0f32..20.0, t in 0.0f32..=1.0, bits in 1u32..=24) {
        let v = lo + ext * t;
        let q = quantize(v, lo, ext, bits);
        prop_assert!(u64::from(q) < 1u64 << bits);
        let back = dequantize(q, lo, ext, bits);
        let step = ext / ((1u64 << bits) - 1) as f32;
        prop_assert!((back - v).abs() <= 0.5 * step + 4.0 * f32::EPSILON * (lo.abs() + ext), "{v} -> {back}");
    }

    #[test]
    fn the_widest_component_gets_the_level_and_narrower_ones_no_more(level in 0u32..=24, r in prop::array::uniform3((0u8..=255, 0u8..=255))) {
        let ranges = r.map(|(a, b)| [a.min(b), a.max(b)]);
        let b = component_bits(level, &ranges, true);
        let width = ranges.map(|r| r[1] - r[0]);
        let widest = *width.iter().max().expect("three");
        for k in 0..3 {
            prop_assert!(b[k] <= level);
            if width[k] == widest && widest > 0 {
                prop_assert_eq!(b[k], level);
            }
            if width[k] == 0 {
                prop_assert_eq!(b[k], 0);
            }
        }
        prop_assert_eq!(component_bits(level, &ranges, false), [level; 3]);
    }
}
