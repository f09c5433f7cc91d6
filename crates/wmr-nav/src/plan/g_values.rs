//! The per-cell state of D* Lite in one table of 8-byte words, so that the neighbour test of an
//! expansion reads three rows of three words, and a cache line holds eight cells. A word says
//! what the cell is (with `v` a value, `u64` fixed point or `f64`, see [`super::metric`]: both
//! are non-negative, so their bit patterns order as integers):
//!
//! - the bits of `v`: the cell is consistent, g = rhs = `v`;
//! - the bits of `v` with the top bit set ([`FRESH`]): g is infinite and rhs is `v` (finite):
//!   the frontier of a search, the one kind of inconsistent cell a first plan makes;
//! - the bits of infinity plus a record's index plus one (a NaN for `f64`, a value above
//!   infinity for fixed point: no value has these bits): g is finite and rhs differs from it,
//!   both kept in the record with the key (a cell whose g is known but no longer right, after
//!   a change of the map).
//!
//! Every finite value is below the bits of every word other than a consistent cell's with a
//! value not above it, so one integer comparison of a candidate rhs with a word (its top bit
//! cleared) rejects a neighbour that cannot be lowered, whatever its kind, without a branch;
//! [`GValues::get_both`] then tells them apart.
//!
//! The words are stored XOR the bits of infinity, so zeroed memory means "consistent at
//! infinity": a new planner's table is a zeroed allocation, which the system hands out as
//! untouched pages, and only the cells a search reaches are ever written; building a planner on
//! a large map costs no pass over it.

use super::layout::Layout;
use super::metric::Metric;
use std::marker::PhantomData;

/// The tag [`GValues::get_both`] gives a cell whose g is infinite and whose rhs is its value
/// (other tags: 0 for a consistent cell, a record's index plus one).
pub(crate) const FRESH: u32 = u32::MAX;

/// The top bit of a fresh cell's word.
const FRESH_BIT: u64 = 1 << 63;

/// Value and tag per cell, consistent at infinity until set.
#[derive(Debug, Clone)]
pub(crate) struct GValues<M> {
    stored: Vec<u64>,
    metric: PhantomData<M>,
}

impl<M: Metric> GValues<M> {
    /// `n` cells, all consistent at infinity.
    pub(crate) fn new(n: usize) -> Self {
        Self { stored: vec![0; n], metric: PhantomData }
    }

    /// The word of cell `i`.
    #[inline(always)]
    fn word(&self, i: u32) -> u64 {
        self.stored[i as usize] ^ M::INF.to_bits()
    }

    /// Value and tag of cell `i` (for a recorded cell the value is meaningless: see its record).
    #[inline(always)]
    pub(crate) fn get_both(&self, i: u32) -> (M, u32) {
        decode(self.word(i))
    }

    /// Sets cell `i` to value `v` with tag `tag` (for a record's tag, `v` is not stored).
    #[inline(always)]
    pub(crate) fn set_both(&mut self, i: u32, v: M, tag: u32) {
        let w = match tag {
            0 => v.to_bits(),
            FRESH => v.to_bits() | FRESH_BIT,
            t => M::INF.to_bits() + u64::from(t),
        };
        self.stored[i as usize] = w ^ M::INF.to_bits();
    }

    /// The words of the eight neighbours of cell `i` (in column `c`, with a neighbour on every
    /// side), in the order of [`crate::cost::MOVES`], in a table laid out as `layout`.
    #[inline(always)]
    pub(crate) fn around<L: Layout>(&self, layout: &L, i: u32, c: u32, w: u32) -> [u64; 8] {
        layout.around(&self.stored, i, c, w).map(|x| x ^ M::INF.to_bits())
    }

    /// Number of cells.
    #[cfg(test)]
    pub(crate) fn len(&self) -> usize {
        self.stored.len()
    }

    /// Every cell back to consistent at infinity (a fresh zeroed allocation).
    pub(crate) fn reset(&mut self) {
        self.stored = vec![0; self.stored.len()];
    }

    /// Bytes held (capacity-based).
    pub(crate) fn heap_bytes(&self) -> usize {
        self.stored.capacity() * std::mem::size_of::<u64>()
    }
}

/// Value and tag of a word (see [`GValues::get_both`]).
#[inline(always)]
pub(crate) fn decode<M: Metric>(w: u64) -> (M, u32) {
    if w >= FRESH_BIT {
        (M::from_bits(w ^ FRESH_BIT), FRESH)
    } else if w > M::INF.to_bits() {
        (M::INF, (w - M::INF.to_bits()) as u32)
    } else {
        (M::from_bits(w), 0)
    }
}

/// Whether a candidate rhs `cand` (finite) may lower the cell of word `w`: true if it is below a
/// consistent or fresh cell's value, and always for a recorded cell (whose record decides).
#[inline(always)]
pub(crate) fn may_lower<M: Metric>(w: u64, cand: M) -> bool {
    cand.to_bits() < w & !FRESH_BIT
}

/// Whether a word is a recorded cell's (above infinity's bits, top bit clear).
#[inline(always)]
pub(crate) fn is_record<M: Metric>(w: u64) -> bool {
    w.wrapping_sub(M::INF.to_bits() + 1) < FRESH_BIT - (M::INF.to_bits() + 1)
}

/// The bits of a consistent or fresh cell's rhs (its value); meaningless for a recorded cell.
#[inline(always)]
pub(crate) fn rhs_bits(w: u64) -> u64 {
    w & !FRESH_BIT
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cost::fixed::FIXED_INF;

    fn check<M: Metric + std::fmt::Debug>(values: &[M]) {
        let mut g = GValues::<M>::new(values.len() + 1);
        assert!((0..g.len() as u32).all(|i| g.get_both(i) == (M::INF, 0)));
        for (i, &v) in values.iter().enumerate() {
            let i = i as u32;
            g.set_both(i, v, 0);
            assert_eq!(g.get_both(i), (v, 0));
            if v != M::INF {
                g.set_both(i, v, FRESH);
                assert_eq!(g.get_both(i), (v, FRESH));
            }
            g.set_both(i, v, 7 * i + 1);
            assert_eq!(g.get_both(i).1, 7 * i + 1);
        }
        g.set_both(0, M::INF, u32::MAX - 1);
        assert_eq!(g.get_both(0).1, u32::MAX - 1);
        g.reset();
        assert!((0..g.len() as u32).all(|i| g.get_both(i) == (M::INF, 0)));
    }

    #[test]
    fn words_keep_values_and_tags() {
        check::<f64>(&[0.0, 1.5, 1e300, f64::INFINITY, 2.0, 65536.25]);
        check::<u64>(&[0, 12345, 1 << 32, FIXED_INF - 1, FIXED_INF]);
    }

    /// [`may_lower`], [`is_record`] and [`rhs_bits`] against the decoded word: may lower below a
    /// consistent or fresh value, always for a record.
    #[test]
    fn word_tests_agree_with_the_decoded_word() {
        fn check<M: Metric>(values: &[M], cands: &[M]) {
            let mut g = GValues::<M>::new(1);
            for &v in values {
                for tag in [0, FRESH, 1, 99] {
                    if tag == FRESH && v == M::INF {
                        continue;
                    }
                    g.set_both(0, v, tag);
                    let w = g.word(0);
                    for &c in cands {
                        let expect = if tag == 0 || tag == FRESH { c < v } else { true };
                        assert_eq!(may_lower(w, c), expect);
                        assert_eq!(is_record::<M>(w), tag != 0 && tag != FRESH);
                        if tag == 0 || tag == FRESH {
                            assert_eq!(rhs_bits(w), v.to_bits());
                        }
                    }
                }
            }
        }
        check::<f64>(&[0.0, 1.0, 2.5, 1e300, f64::INFINITY], &[0.0, 1.0, 2.0, 2.5, 1e301]);
        check::<u64>(&[0, 5, 1 << 40, FIXED_INF], &[0, 4, 5, 6, (1 << 40) + 1, FIXED_INF - 1]);
    }
}
