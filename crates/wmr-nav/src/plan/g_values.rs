//! The per-cell state of D* Lite in one table, 12 bytes a cell: a value (`u64` fixed point or
//! `f64`, see [`super::metric`]) and a tag, side by side, so that the neighbour test of an
//! expansion reads one cache line and does one bounds check. The tag says what the value is:
//!
//! - `0`: the cell is consistent, g = rhs = the value;
//! - [`FRESH`]: g is infinite and rhs is the value (finite): the frontier of a search, the one
//!   kind of inconsistent cell a first plan makes, needs no other storage;
//! - any other: g is the value (finite) and the tag is the index plus one of the record that
//!   holds rhs and the key (a cell whose g is known but no longer right, after a change).
//!
//! The value is stored XOR the bits of infinity, so zeroed memory means "consistent at
//! infinity": a new planner's table is a zeroed allocation, which the system hands out as
//! untouched pages, and only the cells a search reaches are ever written; building a planner on
//! a large map costs no pass over it.

use super::metric::Metric;
use std::marker::PhantomData;

/// The tag of a cell whose g is infinite and whose rhs is its value.
pub(crate) const FRESH: u32 = u32::MAX;

/// One cell, 12 bytes: the low and high halves of the value's bits XOR those of infinity, and the
/// tag. An array of integers, so that `vec![[0; 3]; n]` is a zeroed allocation (a
/// struct would be written cell by cell).
type Cell = [u32; 3];

#[inline(always)]
fn g_bits(c: &Cell) -> u64 {
    u64::from(c[0]) | u64::from(c[1]) << 32
}

/// Value and tag per cell, infinite and 0 (consistent) until set.
#[derive(Debug, Clone)]
pub(crate) struct GValues<M> {
    stored: Vec<Cell>,
    metric: PhantomData<M>,
}

impl<M: Metric> GValues<M> {
    /// `n` cells, all consistent at infinity.
    pub(crate) fn new(n: usize) -> Self {
        Self { stored: vec![[0; 3]; n], metric: PhantomData }
    }

    /// g value of cell `i`.
    #[inline(always)]
    pub(crate) fn get(&self, i: u32) -> M {
        match self.get_both(i) {
            (_, FRESH) => M::INF,
            (v, _) => v,
        }
    }

    /// Value and tag of cell `i`.
    #[inline(always)]
    pub(crate) fn get_both(&self, i: u32) -> (M, u32) {
        let c = &self.stored[i as usize];
        (M::from_bits(g_bits(c) ^ M::INF.to_bits()), c[2])
    }

    /// Values and tags of the eight neighbours of cell `i`, in the order of
    /// [`crate::cost::MOVES`], for a cell with a neighbour on every side on a map `w` cells wide:
    /// three reads of three cells, one per row, so three bounds checks instead of eight.
    #[inline(always)]
    pub(crate) fn around(&self, i: u32, w: u32) -> ([M; 8], [u32; 8]) {
        let row = |a: u32| -> &[Cell; 3] {
            self.stored[a as usize..][..3].try_into().expect("a slice of three")
        };
        let (n, m, s) = (row(i - w - 1), row(i - 1), row(i + w - 1));
        // E, S, W, N, SE, SW, NW, NE.
        let cells = [&m[2], &s[1], &m[0], &n[1], &s[2], &s[0], &n[0], &n[2]];
        (cells.map(|c| M::from_bits(g_bits(c) ^ M::INF.to_bits())), cells.map(|c| c[2]))
    }

    /// g value of cell `i`, `None` off the table.
    pub(crate) fn try_get(&self, i: usize) -> Option<M> {
        (i < self.stored.len()).then(|| self.get(i as u32))
    }

    /// Sets the value and the tag of cell `i`.
    #[inline(always)]
    pub(crate) fn set_both(&mut self, i: u32, v: M, tag: u32) {
        let b = v.to_bits() ^ M::INF.to_bits();
        self.stored[i as usize] = [b as u32, (b >> 32) as u32, tag];
    }

    /// Sets the value of cell `i`.
    #[inline(always)]
    pub(crate) fn set(&mut self, i: u32, g: M) {
        let b = g.to_bits() ^ M::INF.to_bits();
        let c = &mut self.stored[i as usize];
        c[0] = b as u32;
        c[1] = (b >> 32) as u32;
    }

    /// Sets the tag of cell `i`.
    #[inline(always)]
    pub(crate) fn set_tag(&mut self, i: u32, slot: u32) {
        self.stored[i as usize][2] = slot;
    }

    /// Every cell back to consistent at infinity (a fresh zeroed allocation).
    pub(crate) fn reset(&mut self) {
        self.stored = vec![[0; 3]; self.stored.len()];
    }

    /// Bytes held (capacity-based).
    pub(crate) fn heap_bytes(&self) -> usize {
        self.stored.capacity() * std::mem::size_of::<Cell>()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cost::fixed::FIXED_INF;

    #[test]
    fn starts_infinite_and_keeps_values() {
        let mut g = GValues::<f64>::new(4);
        assert!((0..4).all(|i| g.get(i) == f64::INFINITY && g.get_both(i).1 == 0));
        for (i, v) in [(0, 0.0), (1, 1.5), (2, f64::INFINITY), (3, 1e300)] {
            g.set(i, v);
            g.set_tag(i, 7 * i + 1);
            assert_eq!(g.get(i).to_bits(), v.to_bits());
            assert_eq!(g.get_both(i).1, 7 * i + 1);
        }
        // A fresh cell's g is infinite, whatever its value (its rhs).
        g.set_both(1, 2.5, FRESH);
        assert_eq!(g.get(1), f64::INFINITY);
        assert_eq!(g.get_both(1), (2.5, FRESH));
        assert_eq!(g.try_get(1), Some(f64::INFINITY));
        g.set_both(1, 1.5, 0);
        assert_eq!(g.try_get(1), Some(1.5));
        assert_eq!(g.try_get(4), None);
        g.reset();
        assert!((0..4).all(|i| g.get(i) == f64::INFINITY && g.get_both(i).1 == 0));
        let mut g = GValues::<u64>::new(3);
        assert!((0..3).all(|i| g.get(i) == FIXED_INF));
        for (i, v) in [(0, 0), (1, 12345), (2, FIXED_INF)] {
            g.set(i, v);
            assert_eq!(g.get_both(i), (v, 0));
        }
        assert_eq!(std::mem::size_of::<Cell>(), 12);
    }
}
