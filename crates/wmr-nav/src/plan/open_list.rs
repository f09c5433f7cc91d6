//! The open lists of D* Lite: priority queues of `(key, cell)` entries with lazy deletion. A
//! vertex whose key changes gets a new entry and its old one stays behind; the planner skips an
//! entry whose key is not the vertex's current one when it comes to the top. Inserting is then
//! an append, and no entry is ever moved to follow a decrease or increase of its key.
//!
//! - [`RadixQueue`], for the exact `u64` keys of the fixed-point costs: a radix heap (Ahuja,
//!   Mehlhorn, Orlin and Tarjan, *Faster algorithms for the shortest path problem*, J. ACM 37(2),
//!   1990). It needs the keys taken out to be non-decreasing, which D* Lite's are within one
//!   compute (Koenig and Likhachev's lemma; see `dstar_lite`); a key below the last one taken
//!   out (a changed cell between two computes) re-bases the heap once, at the next look at the
//!   top.
//! - [`HeapQueue`], for the 128-bit ranks of `f64` costs, whose rounding breaks monotonicity: a
//!   binary heap.

use std::cmp::Reverse;
use std::collections::BinaryHeap;
use std::fmt::Debug;

/// A min-priority queue of `(key, cell)` with lazy deletion (duplicates allowed).
pub(crate) trait Queue<K>: Clone + Debug {
    /// An empty queue.
    fn new() -> Self;
    /// Adds an entry.
    fn push(&mut self, key: K, cell: u32);
    /// The smallest entry (among equal keys, the queue's choice), without removing it.
    fn peek(&mut self) -> Option<(K, u32)>;
    /// Removes the entry [`Queue::peek`] gave.
    fn pop(&mut self);
    /// Removes and returns the smallest entry (the one [`Queue::peek`] gives).
    #[inline(always)]
    fn pop_min(&mut self) -> Option<(K, u32)> {
        let top = self.peek();
        if top.is_some() {
            self.pop();
        }
        top
    }
    /// Removes everything.
    fn clear(&mut self);
    /// Removes everything, appending the cell of every entry to `cells` (in no given order).
    fn drain_cells(&mut self, cells: &mut Vec<u32>);
    /// Number of entries (stale ones included).
    fn len(&self) -> usize;
    /// Bytes held (capacity-based).
    fn heap_bytes(&self) -> usize;
}

/// Number of buckets: bucket 0 holds the keys equal to the last minimum, bucket `b >= 1` the keys
/// whose highest bit differing from it is bit `b - 1`. Keys are below `2^63` (D* Lite's are twice
/// a first component below `2^62`, plus one), so 64 buckets suffice and their bit set is a `u64`.
const BUCKETS: usize = 64;

/// One entry of the radix heap: 12 bytes (packed to 4-byte alignment; fields are only ever
/// copied, never borrowed).
#[derive(Debug, Clone, Copy)]
#[repr(C, packed(4))]
struct Item {
    key: u64,
    cell: u32,
}

/// A radix heap over `u64` keys.
///
/// Every entry is at least `last`, the last minimum found; an entry with key `k` lies in bucket
/// `64 - leading_zeros(k ^ last)`. The minimum is in bucket 0 if it is not empty (its entries all
/// equal `last`; the last one in is taken first), else in the lowest non-empty bucket `b`: its
/// smallest key becomes `last` and its entries go down to lower buckets (they agree with the new
/// `last` above bit `b - 1` and are not below it), so each entry moves at most 64 times, and in
/// practice a few: D* Lite's keys differ from the minimum by a few cell lengths, about bit 34.
#[derive(Debug, Clone)]
pub(crate) struct RadixQueue {
    last: u64,
    /// Bit `b`: bucket `b` is not empty.
    filled: u64,
    buckets: Box<[Vec<Item>; BUCKETS]>,
    /// Entries below `last`, put in by a change between computes; re-based at the next peek.
    below: Vec<Item>,
}

/// The bucket of `key` when the last minimum is `last`: the number of bits up to the highest in
/// which they differ.
#[inline(always)]
fn bucket_of(key: u64, last: u64) -> usize {
    debug_assert!(key < 1 << 63, "radix heap key {key} not below 2^63");
    // `64 - leading_zeros(x)` is `ilog2(2x + 1)` (0 for x = 0), and `2x + 1` is never 0, so
    // the compiler emits one bit scan with no branch or select for zero. Below 64 since both
    // keys are below `2^63` (the mask only lets the compiler drop the bounds check of the
    // bucket's index).
    ((((key ^ last) << 1) | 1).ilog2() as usize) & (BUCKETS - 1)
}

impl RadixQueue {
    #[inline(always)]
    fn bucket(&self, key: u64) -> usize {
        bucket_of(key, self.last)
    }

    #[inline(always)]
    fn put(&mut self, key: u64, cell: u32) {
        let b = self.bucket(key);
        let v = &mut self.buckets[b];
        if v.len() < v.capacity() {
            v.push(Item { key, cell });
        } else {
            grow_and_push(v, key, cell);
        }
        self.filled |= 1 << b;
    }

    /// Makes bucket 0 hold the smallest keys (re-basing first if keys below `last` came in);
    /// false if the queue is empty.
    #[inline(always)]
    fn fill_lowest(&mut self) -> bool {
        if !self.below.is_empty() {
            self.rebase();
        }
        if self.filled & 1 == 0 {
            if self.filled == 0 {
                return false;
            }
            // `filled` is not 0: below 64 (the mask drops the bounds check).
            let b = self.filled.trailing_zeros() as usize & (BUCKETS - 1);
            if self.buckets[b].len() == 1 {
                // A lone entry is the minimum: it goes down to bucket 0 with no scan and no
                // loop. (The buckets keep their capacities: trading the two buckets' vectors
                // would leave this bucket with bucket 0's room, often none.)
                let e = self.buckets[b][0];
                self.buckets[b].clear();
                self.last = e.key;
                let v = &mut self.buckets[0];
                if v.len() < v.capacity() {
                    v.push(e);
                } else {
                    grow_and_push(v, e.key, e.cell);
                }
                self.filled ^= (1 << b) | 1;
                return true;
            }
            let mut moving = std::mem::take(&mut self.buckets[b]);
            // The bucket is not empty (its bit is set): the folds' start never stands. `u64::min`
            // is a conditional move; `Iterator::min` compared with a branch, mispredicted about
            // once per redistribution. A bucket of up to 8 entries (most of the redistributions
            // on maze512-4-0 and the floor) is read as 8, the last entry repeated, so that its
            // minimum takes no loop whose length the branch predictor must guess.
            let last = if moving.len() <= 8 {
                let n = moving.len() - 1;
                (0..8).fold(u64::MAX, |m, i| m.min(moving[i.min(n)].key))
            } else {
                moving.iter().fold(u64::MAX, |m, e| m.min(e.key))
            };
            self.last = last;
            // `last`, the bit set and the buckets' address in locals: the loop's only stores are
            // the entries and the buckets' lengths, and it reads nothing else of the queue.
            let mut filled = self.filled & !(1 << b);
            let buckets: &mut [Vec<Item>; BUCKETS] = &mut self.buckets;
            for &e in &moving {
                let nb = bucket_of(e.key, last);
                let v = &mut buckets[nb];
                if v.len() < v.capacity() {
                    v.push(e);
                } else {
                    grow_and_push(v, e.key, e.cell);
                }
                filled |= 1 << nb;
            }
            self.filled = filled;
            moving.clear();
            self.buckets[b] = moving;
        }
        true
    }

    /// Takes `last` down to the smallest key below it, `m`. With `D` the highest bit in which `m`
    /// and `last` differ (1 in `last`, 0 in `m`; they agree above it), every entry of the
    /// buckets `0..=D` agrees with `last` above bit `D` and has bit `D` set, so its highest bit
    /// differing from `m` is `D`: those buckets join bucket `D + 1` as a whole, in their order,
    /// with no key looked at. Bucket `D + 1` was empty (an entry not below `last` differing
    /// from it first at bit `D` would have bit `D` set where `last` has it set), and the
    /// entries of the higher buckets differ from `m` where they differed from `last`: they stay.
    /// The entries below `last` lie between `m` and `last`, so in buckets `0..=D + 1`; they go in
    /// first, so that the order within every bucket is that of a redistribution of all the
    /// entries (the entries below first, then buckets `0, 1, ...`).
    #[cold]
    fn rebase(&mut self) {
        let mut below = std::mem::take(&mut self.below);
        let m = below.iter().map(|e| e.key).min().unwrap_or(self.last);
        if m >= self.last {
            // Not reached (the entries below are below `last`); kept for safety.
            for &e in &below {
                self.put(e.key, e.cell);
            }
        } else {
            let d = (63 - (m ^ self.last).leading_zeros()) as usize;
            let mut joined = std::mem::take(&mut self.buckets[d + 1]);
            debug_assert!(joined.is_empty());
            for b in 0..=d {
                if self.buckets[b].is_empty() {
                    continue;
                }
                if joined.is_empty() {
                    std::mem::swap(&mut joined, &mut self.buckets[b]);
                } else {
                    joined.append(&mut self.buckets[b]);
                }
            }
            // Buckets 0..=D + 1 are empty now.
            self.filled &= !(u64::MAX >> (62 - d));
            self.last = m;
            for &e in &below {
                self.put(e.key, e.cell);
            }
            if !joined.is_empty() {
                let v = &mut self.buckets[d + 1];
                if v.is_empty() {
                    std::mem::swap(v, &mut joined);
                } else {
                    v.append(&mut joined);
                }
                self.filled |= 1 << (d + 1);
            }
        }
        below.clear();
        self.below = below;
    }
}

/// Entries a bucket gets room for at its first use. A search fills a dozen buckets or so, and
/// growing each from the standard library's first capacity (4) by doubling would cost several
/// reallocations per bucket, which on short searches is a good part of the time.
const FIRST_BUCKET_CAPACITY: usize = 64;

/// Doubles a full bucket's capacity (at least [`FIRST_BUCKET_CAPACITY`]) and appends the entry.
#[cold]
#[inline(never)]
fn grow_and_push(v: &mut Vec<Item>, key: u64, cell: u32) {
    v.reserve_exact(v.capacity().max(FIRST_BUCKET_CAPACITY));
    v.push(Item { key, cell });
}

impl Queue<u64> for RadixQueue {
    fn new() -> Self {
        Self {
            last: 0,
            filled: 0,
            buckets: Box::new(std::array::from_fn(|_| Vec::new())),
            below: Vec::new(),
        }
    }

    #[inline(always)]
    fn push(&mut self, key: u64, cell: u32) {
        if key < self.last {
            self.below.push(Item { key, cell });
        } else {
            self.put(key, cell);
        }
    }

    #[inline(always)]
    fn peek(&mut self) -> Option<(u64, u32)> {
        if !self.fill_lowest() {
            return None;
        }
        self.buckets[0].last().map(|e| (e.key, e.cell))
    }

    #[inline(always)]
    fn pop_min(&mut self) -> Option<(u64, u32)> {
        if !self.fill_lowest() {
            return None;
        }
        let e = self.buckets[0].pop()?;
        if self.buckets[0].is_empty() {
            self.filled &= !1;
        }
        Some((e.key, e.cell))
    }

    #[inline(always)]
    fn pop(&mut self) {
        if self.buckets[0].pop().is_some() && self.buckets[0].is_empty() {
            self.filled &= !1;
        }
    }

    fn drain_cells(&mut self, cells: &mut Vec<u32>) {
        for b in self.buckets.iter().chain(std::iter::once(&self.below)) {
            cells.extend(b.iter().map(|e| e.cell));
        }
        self.clear();
    }

    fn clear(&mut self) {
        for b in self.buckets.iter_mut() {
            b.clear();
        }
        self.below.clear();
        self.filled = 0;
        self.last = 0;
    }

    fn len(&self) -> usize {
        self.buckets.iter().map(Vec::len).sum::<usize>() + self.below.len()
    }

    fn heap_bytes(&self) -> usize {
        let entry = std::mem::size_of::<Item>();
        self.buckets.iter().map(|b| b.capacity() * entry).sum::<usize>()
            + self.below.capacity() * entry
    }
}

/// A binary heap over 128-bit ranks (ties by cell).
#[derive(Debug, Clone)]
pub(crate) struct HeapQueue {
    heap: BinaryHeap<Reverse<(u128, u32)>>,
}

impl Queue<u128> for HeapQueue {
    fn new() -> Self {
        Self { heap: BinaryHeap::new() }
    }
    fn push(&mut self, key: u128, cell: u32) {
        self.heap.push(Reverse((key, cell)));
    }
    fn peek(&mut self) -> Option<(u128, u32)> {
        self.heap.peek().map(|Reverse(e)| *e)
    }
    fn pop(&mut self) {
        self.heap.pop();
    }
    fn clear(&mut self) {
        self.heap.clear();
    }
    fn drain_cells(&mut self, cells: &mut Vec<u32>) {
        cells.extend(self.heap.drain().map(|Reverse((_, c))| c));
    }
    fn len(&self) -> usize {
        self.heap.len()
    }
    fn heap_bytes(&self) -> usize {
        self.heap.capacity() * std::mem::size_of::<Reverse<(u128, u32)>>()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn xorshift(s: &mut u64) -> u64 {
        *s ^= *s << 13;
        *s ^= *s >> 7;
        *s ^= *s << 17;
        *s
    }

    /// Against a sorted list: monotone phases (every push at least the last key taken out),
    /// with pushes below it between phases (a re-base), pop in key order; equal keys last in,
    /// first out; looks at the top without a pop between the operations.
    #[test]
    fn the_radix_heap_pops_in_key_order() {
        let mut q = RadixQueue::new();
        let mut model: Vec<(u64, u32, u64)> = Vec::new(); // key, cell, insertion number
        let mut s = 4242u64;
        let mut seq = 0u64;
        let mut last = 0u64;
        for phase in 0..40 {
            // Between phases: a few keys anywhere, below the last minimum included.
            for _ in 0..(xorshift(&mut s) % 5) {
                let k = xorshift(&mut s) % (1 << 40);
                let c = (xorshift(&mut s) % 1000) as u32;
                q.push(k, c);
                model.push((k, c, seq));
                seq += 1;
            }
            for _ in 0..200 {
                if xorshift(&mut s).is_multiple_of(3) || model.is_empty() {
                    // Keys near the last minimum, many equal, some far.
                    let spread = [0, 1, 1 << 20, 1 << 34, 1 << 50][(xorshift(&mut s) % 5) as usize];
                    let base = model.iter().map(|e| e.0).min().unwrap_or(last).max(last);
                    let k = base + if spread == 0 { 0 } else { xorshift(&mut s) % spread };
                    let c = (xorshift(&mut s) % 1000) as u32;
                    q.push(k, c);
                    model.push((k, c, seq));
                    seq += 1;
                } else {
                    let (k, c) = q.peek().expect("not empty");
                    let best = model.iter().map(|e| e.0).min().unwrap();
                    assert_eq!(k, best, "phase {phase}");
                    // Among equal keys, the one put in last.
                    let i = (0..model.len())
                        .filter(|&i| model[i].0 == best)
                        .max_by_key(|&i| model[i].2)
                        .unwrap();
                    assert_eq!(model[i].1, c);
                    // Sometimes only a look (a search that stops there), then pushes or another
                    // look before the pop.
                    if xorshift(&mut s).is_multiple_of(4) {
                        continue;
                    }
                    model.swap_remove(i);
                    q.pop();
                    last = k;
                }
                assert_eq!(q.len(), model.len());
            }
        }
        while let Some((k, _)) = q.peek() {
            assert!(k >= last);
            last = k;
            q.pop();
        }
        assert_eq!(q.len(), 0);
        q.push(7, 1);
        q.clear();
        assert_eq!(q.peek(), None);
    }

    #[test]
    fn an_entry_is_twelve_bytes() {
        assert_eq!(std::mem::size_of::<Item>(), 12);
    }

    #[test]
    fn the_binary_heap_pops_in_key_order() {
        let mut q = HeapQueue::new();
        let mut s = 99u64;
        let mut keys: Vec<u128> = (0..500).map(|_| u128::from(xorshift(&mut s)) << 3).collect();
        for (i, &k) in keys.iter().enumerate() {
            q.push(k, i as u32);
        }
        keys.sort_unstable();
        for k in keys {
            assert_eq!(q.peek().map(|e| e.0), Some(k));
            q.pop();
        }
        assert_eq!(q.len(), 0);
    }
}
