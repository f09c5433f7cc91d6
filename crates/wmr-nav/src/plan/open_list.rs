//! The open list of D* Lite: an indexed 4-ary min-heap over cells with decrease-key,
//! increase-key and removal, its positions kept in one `u32` per cell.
//!
//! An entry holds the key and the cell's rhs value: in D* Lite a vertex is in the open list exactly
//! when it is inconsistent (g != rhs), and a consistent vertex has rhs == g, so the rhs value need
//! only be stored here.
//!
//! The first key component is stored as an integer whose order is [`f64::total_cmp`]'s
//! ([`ordered`]), and the whole key order of [`Entry::before`] is one comparison of two 128-bit
//! integers: no floating-point compare and no branch on the tie cases in the sift loops.
//! Positions are stored plus one, so that a zeroed table (untouched memory) means "not in the list".

/// `x` as an integer with the order of [`f64::total_cmp`]: non-negative values get the sign bit
/// set, negative ones are bit-inverted.
#[inline(always)]
pub(crate) fn ordered(x: f64) -> u64 {
    let b = x.to_bits();
    if b >> 63 == 1 {
        !b
    } else {
        b | 1 << 63
    }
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

    /// The tie-breaking part of the key: 0 for an underconsistent vertex, else the inverted bits
    /// of rhs (at least 2^63, as rhs is not negative), so a larger rhs comes first.
    #[inline(always)]
    fn tie(&self) -> u64 {
        if self.under {
            0
        } else {
            !self.rhs.to_bits()
        }
    }

    #[inline(always)]
    fn rank(&self) -> u128 {
        (u128::from(self.k) << 64) | u128::from(self.tie())
    }

    /// Key order: smaller first key component first; on equal ones underconsistent vertices
    /// first; among overconsistent vertices with equal first components the larger rhs (the one
    /// nearer the start) first.
    #[inline(always)]
    pub fn before(&self, other: &Entry) -> bool {
        self.rank() < other.rank()
    }
}

const ARITY: usize = 4;

/// Indexed 4-ary min-heap of [`Entry`] ordered by [`Entry::before`].
#[derive(Debug, Clone)]
pub(crate) struct OpenList {
    heap: Vec<Entry>,
    pos: Vec<u32>,
}

impl OpenList {
    /// An empty open list for `n` cells.
    pub fn new(n: usize) -> Self {
        Self { heap: Vec::new(), pos: vec![0; n] }
    }

    /// Number of entries.
    #[inline]
    pub fn len(&self) -> usize {
        self.heap.len()
    }

    /// The smallest entry.
    #[inline]
    pub fn top(&self) -> Option<&Entry> {
        self.heap.first()
    }

    /// The entry of `cell`, if it is in the list.
    #[inline]
    pub fn get(&self, cell: u32) -> Option<&Entry> {
        match self.pos[cell as usize] {
            0 => None,
            p => Some(&self.heap[p as usize - 1]),
        }
    }

    /// Inserts `e`, or replaces the entry of the same cell.
    #[inline]
    pub fn upsert(&mut self, e: Entry) -> bool {
        let p = self.pos[e.cell as usize];
        if p == 0 {
            let i = self.heap.len();
            self.heap.push(e);
            self.sift_up(i);
            true
        } else {
            let i = p as usize - 1;
            let old = std::mem::replace(&mut self.heap[i], e);
            if e.before(&old) {
                self.sift_up(i);
            } else {
                self.sift_down(i);
            }
            false
        }
    }

    /// Removes the entry of `cell` if present.
    #[inline]
    pub fn remove(&mut self, cell: u32) {
        let p = self.pos[cell as usize];
        if p == 0 {
            return;
        }
        let i = p as usize - 1;
        self.pos[cell as usize] = 0;
        let last = self.heap.pop().expect("an entry at a recorded position");
        if i < self.heap.len() {
            let old = std::mem::replace(&mut self.heap[i], last);
            if last.before(&old) {
                self.sift_up(i);
            } else {
                self.sift_down(i);
            }
        }
    }

    /// Empties the list.
    pub fn clear(&mut self) {
        for e in &self.heap {
            self.pos[e.cell as usize] = 0;
        }
        self.heap.clear();
    }

    /// Recomputes every key with `f` and restores the heap order.
    pub fn rekey(&mut self, mut f: impl FnMut(&Entry) -> f64) {
        for e in &mut self.heap {
            e.k = ordered(f(e));
        }
        for i in (0..self.heap.len()).rev() {
            self.sift_down(i);
        }
    }

    /// Bytes held (capacity-based).
    pub fn heap_bytes(&self) -> usize {
        self.heap.capacity() * std::mem::size_of::<Entry>()
            + self.pos.capacity() * std::mem::size_of::<u32>()
    }

    #[inline]
    fn sift_up(&mut self, mut i: usize) {
        let e = self.heap[i];
        while i > 0 {
            let parent = (i - 1) / ARITY;
            let pe = self.heap[parent];
            if !e.before(&pe) {
                break;
            }
            self.heap[i] = pe;
            self.pos[pe.cell as usize] = i as u32 + 1;
            i = parent;
        }
        self.heap[i] = e;
        self.pos[e.cell as usize] = i as u32 + 1;
    }

    #[inline]
    fn sift_down(&mut self, mut i: usize) {
        let n = self.heap.len();
        let e = self.heap[i];
        loop {
            let first = i * ARITY + 1;
            if first >= n {
                break;
            }
            let last = (first + ARITY).min(n);
            let mut best = first;
            for c in first + 1..last {
                if self.heap[c].before(&self.heap[best]) {
                    best = c;
                }
            }
            let be = self.heap[best];
            if !be.before(&e) {
                break;
            }
            self.heap[i] = be;
            self.pos[be.cell as usize] = i as u32 + 1;
            i = best;
        }
        self.heap[i] = e;
        self.pos[e.cell as usize] = i as u32 + 1;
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
        while let Some(top) = h.top().copied() {
            assert_eq!(h.get(top.cell), Some(&top));
            h.remove(top.cell);
            got.push(top.k);
        }
        let exp: Vec<u64> = expected.into_iter().map(ordered).collect();
        assert_eq!(got, exp);
        assert!(h.pos.iter().all(|&p| p == 0));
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
                (false, true) | (true, true) => false,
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
