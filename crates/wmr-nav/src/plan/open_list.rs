//! The open list of D* Lite: an indexed 4-ary min-heap over cells with decrease-key,
//! increase-key and removal, its positions kept in one `u32` per cell.
//!
//! An entry holds the key and the cell's rhs value: in D* Lite a vertex is in the open list exactly
//! when it is inconsistent (g != rhs), and a consistent vertex has rhs == g, so the rhs value need
//! only be stored here.
//!
//! # Layout
//!
//! The whole key of [`Entry::before`] is one 128-bit integer, the *rank*: the first key component
//! as an integer with [`f64::total_cmp`]'s order ([`ordered`]) in the high half, the tie-break in
//! the low half. The tie-break also carries the rhs value and the consistency kind: the bits of
//! rhs (never negative, so below 2^63) for an underconsistent vertex, their complement (at least
//! 2^63) for an overconsistent one. The heap is two arrays, ranks and cells (20 bytes an entry):
//! the sift loops compare plain integers, touch only the ranks, and never branch on tie cases.
//! Positions are stored plus one, so that a zeroed table (untouched memory) means "not in the list".

/// `x` as an integer with the order of [`f64::total_cmp`]: non-negative values get the sign bit
/// set, negative ones are bit-inverted.
#[inline(always)]
pub(crate) fn ordered(x: f64) -> u64 {
    let b = x.to_bits();
    // All ones for a negative value (inverting it), the sign bit alone otherwise (setting it).
    b ^ ((((b as i64) >> 63) as u64) | 1 << 63)
}

/// One open-list entry: the key and the vertex's rhs value.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Entry {
    /// First key component, min(g, rhs) + h(start, s) + km (see `dstar_lite` for the margin),
    /// as [`ordered`] gives it.
    pub k: u64,
    /// The vertex's rhs value (never negative).
    pub rhs: f64,
    /// The cell.
    pub cell: u32,
    /// True if the vertex is underconsistent (g < rhs).
    pub under: bool,
}

impl Entry {
    /// An entry with first key component `k1`.
    #[inline(always)]
    pub fn new(k1: f64, rhs: f64, cell: u32, under: bool) -> Self {
        Self { k: ordered(k1), rhs, cell, under }
    }

    /// The rank (see the module docs).
    #[inline(always)]
    fn rank(&self) -> u128 {
        let r = self.rhs.to_bits();
        let tie = if self.under { r } else { !r };
        (u128::from(self.k) << 64) | u128::from(tie)
    }

    /// The entry of a rank and a cell.
    #[inline(always)]
    fn from_rank(rank: u128, cell: u32) -> Self {
        let tie = rank as u64;
        let under = tie >> 63 == 0;
        let rhs = f64::from_bits(if under { tie } else { !tie });
        Self { k: (rank >> 64) as u64, rhs, cell, under }
    }

    /// Key order: smaller first key component first; on equal ones underconsistent vertices
    /// first (the smaller rhs first among them); among overconsistent vertices with equal first
    /// components the larger rhs (the one nearer the start) first.
    #[inline(always)]
    pub fn before(&self, other: &Entry) -> bool {
        self.rank() < other.rank()
    }
}

const ARITY: usize = 4;

/// Indexed 4-ary min-heap of [`Entry`] ordered by [`Entry::before`], as ranks and cells.
#[derive(Debug, Clone)]
pub(crate) struct OpenList {
    ranks: Vec<u128>,
    cells: Vec<u32>,
    pos: Vec<u32>,
}

impl OpenList {
    /// An empty open list for `n` cells.
    pub fn new(n: usize) -> Self {
        Self { ranks: Vec::new(), cells: Vec::new(), pos: vec![0; n] }
    }

    /// Number of entries.
    #[inline]
    pub fn len(&self) -> usize {
        self.ranks.len()
    }

    /// The smallest entry.
    #[inline(always)]
    pub fn top(&self) -> Option<Entry> {
        Some(Entry::from_rank(*self.ranks.first()?, self.cells[0]))
    }

    /// The entry of `cell`, if it is in the list.
    #[inline(always)]
    pub fn get(&self, cell: u32) -> Option<Entry> {
        match self.pos[cell as usize] {
            0 => None,
            p => Some(Entry::from_rank(self.ranks[p as usize - 1], cell)),
        }
    }

    /// Where `cell` is: 0 if it is not in the list, else its heap index plus one.
    #[inline(always)]
    pub fn slot(&self, cell: u32) -> u32 {
        self.pos[cell as usize]
    }

    /// The rhs value of the entry at a (non-zero) slot.
    #[inline(always)]
    pub fn rhs_at(&self, slot: u32) -> f64 {
        Entry::from_rank(self.ranks[slot as usize - 1], 0).rhs
    }

    /// Inserts `e`, or replaces the entry of the same cell. Returns true for an insertion.
    #[inline(always)]
    pub fn upsert(&mut self, e: Entry) -> bool {
        self.upsert_at(self.pos[e.cell as usize], e)
    }

    /// [`OpenList::upsert`] for a cell whose slot (see [`OpenList::slot`]) is known.
    #[inline(always)]
    pub fn upsert_at(&mut self, slot: u32, e: Entry) -> bool {
        let rank = e.rank();
        if slot == 0 {
            let i = self.ranks.len();
            self.ranks.push(rank);
            self.cells.push(e.cell);
            self.sift_up(i, rank, e.cell);
            true
        } else {
            let i = slot as usize - 1;
            if rank < self.ranks[i] {
                self.sift_up(i, rank, e.cell);
            } else {
                self.sift_down(i, rank, e.cell);
            }
            false
        }
    }

    /// Pins the top entry at the root while its expansion runs: its rank becomes the smallest
    /// possible, so no insertion or decrease-key can move above it; it must then leave by
    /// [`OpenList::replace_top`] or [`OpenList::pop_top`].
    #[inline(always)]
    pub fn pin_top(&mut self) {
        if let Some(r) = self.ranks.first_mut() {
            *r = 0;
        }
    }

    /// Replaces the top entry by `e` (a cell not in the list): one sift down from the root
    /// instead of a removal and an insertion, and no sift at all when `e` is again the smallest,
    /// as the neighbour a search continues with often is.
    #[inline(always)]
    pub fn replace_top(&mut self, e: Entry) {
        debug_assert_eq!(self.pos[e.cell as usize], 0, "replace_top takes a new cell");
        let top = self.cells[0];
        self.pos[top as usize] = 0;
        self.sift_down(0, e.rank(), e.cell);
    }

    /// Removes the smallest entry (as [`OpenList::remove`] of the top's cell, with fewer
    /// comparisons: the hole left at the root goes down to a leaf along the smaller children,
    /// and the last entry is sifted up from there, usually by no level at all).
    #[inline(always)]
    pub fn pop_top(&mut self) {
        let Some(&top) = self.cells.first() else { return };
        self.pos[top as usize] = 0;
        let (Some(rank), Some(last)) = (self.ranks.pop(), self.cells.pop()) else {
            unreachable!("a top entry");
        };
        let n = self.ranks.len();
        if n == 0 {
            return;
        }
        let mut i = 0;
        loop {
            let first = i * ARITY + 1;
            if first >= n {
                break;
            }
            let last_child = (first + ARITY).min(n);
            let mut best = first;
            let mut br = self.ranks[first];
            for c in first + 1..last_child {
                let r = self.ranks[c];
                if r < br {
                    best = c;
                    br = r;
                }
            }
            self.ranks[i] = br;
            let bc = self.cells[best];
            self.cells[i] = bc;
            self.pos[bc as usize] = i as u32 + 1;
            i = best;
        }
        self.sift_up(i, rank, last);
    }

    /// Removes the entry of `cell` if present.
    #[inline(always)]
    pub fn remove(&mut self, cell: u32) {
        let p = self.pos[cell as usize];
        if p == 0 {
            return;
        }
        let i = p as usize - 1;
        self.pos[cell as usize] = 0;
        let (Some(rank), Some(last)) = (self.ranks.pop(), self.cells.pop()) else {
            unreachable!("an entry at a recorded position");
        };
        if i < self.ranks.len() {
            if rank < self.ranks[i] {
                self.sift_up(i, rank, last);
            } else {
                self.sift_down(i, rank, last);
            }
        }
    }

    /// Empties the list.
    pub fn clear(&mut self) {
        for &c in &self.cells {
            self.pos[c as usize] = 0;
        }
        self.ranks.clear();
        self.cells.clear();
    }

    /// Recomputes every first key component with `f` and restores the heap order.
    pub fn rekey(&mut self, mut f: impl FnMut(&Entry) -> f64) {
        for (r, &c) in self.ranks.iter_mut().zip(&self.cells) {
            let mut e = Entry::from_rank(*r, c);
            e.k = ordered(f(&e));
            *r = e.rank();
        }
        for i in (0..self.ranks.len()).rev() {
            self.sift_down(i, self.ranks[i], self.cells[i]);
        }
    }

    /// Bytes held (capacity-based).
    pub fn heap_bytes(&self) -> usize {
        self.ranks.capacity() * std::mem::size_of::<u128>()
            + self.cells.capacity() * std::mem::size_of::<u32>()
            + self.pos.capacity() * std::mem::size_of::<u32>()
    }

    /// Moves the hole at `i` up until `rank` fits, and puts `(rank, cell)` there.
    #[inline(always)]
    fn sift_up(&mut self, mut i: usize, rank: u128, cell: u32) {
        while i > 0 {
            let parent = (i - 1) / ARITY;
            let pr = self.ranks[parent];
            if rank >= pr {
                break;
            }
            self.ranks[i] = pr;
            let pc = self.cells[parent];
            self.cells[i] = pc;
            self.pos[pc as usize] = i as u32 + 1;
            i = parent;
        }
        self.ranks[i] = rank;
        self.cells[i] = cell;
        self.pos[cell as usize] = i as u32 + 1;
    }

    /// Moves the hole at `i` down until `rank` fits, and puts `(rank, cell)` there.
    #[inline(always)]
    fn sift_down(&mut self, mut i: usize, rank: u128, cell: u32) {
        let n = self.ranks.len();
        loop {
            let first = i * ARITY + 1;
            if first >= n {
                break;
            }
            let last = (first + ARITY).min(n);
            let mut best = first;
            let mut br = self.ranks[first];
            for c in first + 1..last {
                let r = self.ranks[c];
                if r < br {
                    best = c;
                    br = r;
                }
            }
            if br >= rank {
                break;
            }
            self.ranks[i] = br;
            let bc = self.cells[best];
            self.cells[i] = bc;
            self.pos[bc as usize] = i as u32 + 1;
            i = best;
        }
        self.ranks[i] = rank;
        self.cells[i] = cell;
        self.pos[cell as usize] = i as u32 + 1;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::cmp::Ordering;

    fn entry(cell: u32, k1: f64) -> Entry {
        Entry::new(k1, 0.0, cell, false)
    }

    #[test]
    fn pops_in_key_order_with_updates_and_removals() {
        let mut h = OpenList::new(100);
        let mut state = 12345u64;
        let mut keys = vec![None; 100];
        for _ in 0..2000 {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            let cell = (state % 100) as u32;
            let k = (state >> 20) as f64 % 1000.0 - 500.0;
            if state.is_multiple_of(5) {
                h.remove(cell);
                keys[cell as usize] = None;
            } else {
                h.upsert(entry(cell, k));
                keys[cell as usize] = Some(k);
            }
        }
        let mut expected: Vec<f64> = keys.iter().filter_map(|k| *k).collect();
        expected.sort_by(f64::total_cmp);
        let mut got = Vec::new();
        while let Some(top) = h.top() {
            assert_eq!(h.get(top.cell), Some(top));
            assert_eq!(h.slot(top.cell), 1);
            assert_eq!(h.rhs_at(1), top.rhs);
            // Both ways of taking the top out, in turn.
            if got.len() % 2 == 0 {
                h.remove(top.cell);
            } else {
                h.pop_top();
            }
            assert_eq!(h.get(top.cell), None);
            got.push(top.k);
        }
        let exp: Vec<u64> = expected.into_iter().map(ordered).collect();
        assert_eq!(got, exp);
        assert!(h.pos.iter().all(|&p| p == 0));
    }

    /// Pinning the top, inserting and updating around it, then replacing it, leaves the list
    /// popping in key order, as a removal followed by the same operations would.
    #[test]
    fn a_pinned_top_is_replaced_in_place() {
        let mut h = OpenList::new(64);
        let mut keys = [None; 64];
        let mut state = 777u64;
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state
        };
        for _ in 0..300 {
            let c = (next() % 64) as u32;
            let k = (next() % 50) as f64;
            h.upsert(entry(c, k));
            keys[c as usize] = Some(k);
            if next() % 3 == 0 {
                let Some(top) = h.top() else { continue };
                h.pin_top();
                keys[top.cell as usize] = None;
                // Decrease some keys (never below the pinned top) and insert new cells.
                for _ in 0..3 {
                    let c = (next() % 64) as u32;
                    if c != top.cell {
                        let k = (next() % 50) as f64;
                        h.upsert(entry(c, k));
                        keys[c as usize] = Some(k);
                    }
                }
                assert_eq!(h.top().map(|t| t.cell), Some(top.cell), "the pinned top stays");
                let fresh = (0..64u32).find(|&c| keys[c as usize].is_none() && c != top.cell);
                match fresh {
                    Some(c) if next() % 2 == 0 => {
                        let k = (next() % 50) as f64;
                        h.replace_top(entry(c, k));
                        keys[c as usize] = Some(k);
                    }
                    _ => h.pop_top(),
                }
                assert_eq!(h.get(top.cell), None);
            }
        }
        let mut expected: Vec<u64> = keys.iter().filter_map(|k| k.map(ordered)).collect();
        expected.sort_unstable();
        let mut got = Vec::new();
        while let Some(top) = h.top() {
            h.pop_top();
            got.push(top.k);
        }
        assert_eq!(got, expected);
    }

    #[test]
    fn ordered_keeps_the_total_order() {
        let xs = [
            f64::NEG_INFINITY,
            -1e300,
            -2.5,
            -1e-9,
            -0.0,
            0.0,
            1e-300,
            1e-9,
            1.0,
            std::f64::consts::SQRT_2,
            65536.0,
            1e300,
            f64::INFINITY,
        ];
        for a in xs {
            for b in xs {
                assert_eq!(ordered(a).cmp(&ordered(b)), a.total_cmp(&b), "{a} vs {b}");
            }
        }
    }

    /// The key order, written out case by case (the definition of `before`).
    fn before_by_cases(a: &Entry, b: &Entry, ka: f64, kb: f64) -> bool {
        match ka.total_cmp(&kb) {
            Ordering::Less => true,
            Ordering::Greater => false,
            Ordering::Equal => match (a.under, b.under) {
                (true, false) => true,
                (false, true) => false,
                (true, true) => a.rhs.total_cmp(&b.rhs) == Ordering::Less,
                (false, false) => a.rhs.total_cmp(&b.rhs) == Ordering::Greater,
            },
        }
    }

    #[test]
    fn tie_order() {
        let a = Entry::new(5.0, 2.0, 0, false);
        let b = Entry::new(5.0, 3.0, 1, false);
        let u = Entry::new(5.0, 1.0, 2, true);
        assert!(b.before(&a));
        assert!(!a.before(&b));
        assert!(u.before(&a) && u.before(&b));
        assert!(!a.before(&u));
        assert!(!a.before(&a));
        for e in [a, b, u, Entry::new(-1e-9, f64::INFINITY, 7, true)] {
            assert_eq!(Entry::from_rank(e.rank(), e.cell), e);
        }
        let ks = [-1e-9, 0.0, 1.0, 5.0, 5.0 + 1e-12];
        let rhss = [0.0, 1.0, 2.0, f64::INFINITY];
        let mut all = Vec::new();
        for &k in &ks {
            for &r in &rhss {
                for under in [false, true] {
                    all.push((Entry::new(k, r, 0, under), k));
                }
            }
        }
        for (a, ka) in &all {
            for (b, kb) in &all {
                assert_eq!(a.before(b), before_by_cases(a, b, *ka, *kb), "{a:?} {b:?}");
            }
        }
    }
}
