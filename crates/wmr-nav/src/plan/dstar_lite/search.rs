//! ComputeShortestPath and its parts: the expansion of a popped vertex, rhs bookkeeping, keys and
//! the `km` synchronisation.
//!
//! The inner loop works on `u32` cell indices and the cost map's byte of allowed moves of the
//! popped vertex: its coordinates are found once per pop (without a hardware division), each
//! neighbour's index is the vertex's plus the move's offset and its coordinates the vertex's plus
//! the move's step, so no bounds check, corner check or division is left per neighbour.
//!
//! A cell's state is its value and tag (see [`crate::plan::g_values`]). The search frontier is
//! made of *fresh* cells (g infinite, rhs the value), which need no record: a first plan writes
//! nothing but the cells it reaches and the open list. Cells whose g is finite and wrong (after
//! a change of the map) keep their g, rhs and key in a record.
//!
//! The open list has lazy deletion: a vertex whose key changes gets a new entry, and an entry is
//! acted on only if it is the vertex's newest: a record holds its key; a fresh cell's newest
//! entry is the first of its entries to come up that is not below the key of its value.

use super::core::{Core, Record};
use crate::plan::g_values::{decode, is_record, may_lower, rhs_bits, FRESH};
use crate::plan::layout::Layout;
use crate::plan::metric::Metric;
use crate::plan::moves::{inside, neighbour_coords, window};
use crate::plan::open_list::Queue;
use std::time::Instant;

/// Whether a tag is that of a consistent or a fresh cell (whose rhs is its value).
#[inline(always)]
fn rhs_is_value(tag: u32) -> bool {
    tag.wrapping_add(1) <= 1
}

impl<M: Metric, L: Layout> Core<M, L> {
    /// ComputeShortestPath (see `DStarLite::compute`).
    pub fn compute(&mut self) -> bool {
        let t0 = Instant::now();
        self.stats.computes += 1;
        self.pending = false;
        let (start, goal) = (self.start_cell() as usize, self.goal_cell() as usize);
        if self.costs.is_blocked(start) || self.costs.is_blocked(goal) {
            self.found = false;
            self.finish(t0);
            return false;
        }
        self.sync_km();
        // Stale entries stay in the open list until their key comes up; a search that stops
        // early leaves them there, so the list is rebuilt when they dominate.
        if self.open.len() > 2 * self.open_count + 4096 {
            self.rebuild_open_list();
        }
        let start = self.start;
        let mut tally = Tally::default();
        // The cells this compute may raise before it starts again from scratch (checked on the
        // underconsistent expansions only, which a search from scratch never has).
        let mut raise_limit = self.raise_limit();
        // The start's key when consistent: g(start) only changes when the start is expanded.
        let mut start_key = M::start_key(self.g_of(start), self.km);
        while let Some((key, u)) = self.open.pop_min() {
            // The key test first: it fails on almost every pop (in a first plan g(start) is
            // infinite until the start is expanded), and then rhs(start) is not looked up.
            if key >= start_key && self.g_of(start) == self.rhs(start) {
                self.open.push(key, u);
                break;
            }
            let (val, tag) = self.g.get_both(u);
            if tag == 0 {
                continue;
            }
            let (cu, ru) = self.layout.coords(u);
            if tag == FRESH {
                if !self.exact_fresh || self.stale_keys {
                    let current = self.key_at(cu, ru, M::INF, val);
                    if key < current {
                        // Without a move since the keys were computed, an entry of an older,
                        // lower value, while the entry with the current key is still in the
                        // list; after one, an old key, a lower bound of the current one, which
                        // goes in instead.
                        if self.stale_keys {
                            self.open.push(current, u);
                            tally.pushes += 1;
                        }
                        continue;
                    }
                    // An entry above the current key cannot come up while the cell is fresh:
                    // the cell's newest entry is not above it and comes first. (With `f64` keys
                    // after a move, rounding can put the newest entry just above; it is acted
                    // on, as a record's is.)
                }
                tally.pops += 1;
                tally.expansions += 1;
                // Overconsistent: g becomes rhs, the value.
                self.g.set_both(u, val, 0);
                self.open_count -= 1;
                self.expand_overconsistent(u, cu, ru, val, &mut tally);
                if u == start {
                    start_key = M::start_key(val, self.km);
                }
                continue;
            }
            let rec = self.records[tag as usize - 1];
            if rec.key != key {
                continue;
            }
            tally.pops += 1;
            // A key computed with the current start and km equals the fresh one exactly (g only
            // changes when a vertex is expanded), so it is recomputed only after a move; an old
            // key is a lower bound of the fresh one.
            if self.stale_keys {
                let fresh = self.key_at(cu, ru, rec.g, rec.rhs);
                if key < fresh {
                    self.records[tag as usize - 1].key = fresh;
                    self.open.push(fresh, u);
                    tally.pushes += 1;
                    continue;
                }
            }
            if rec.g > rec.rhs {
                tally.expansions += 1;
                tally.records += 1;
                self.free_record(u, tag, rec.rhs);
                self.expand_overconsistent(u, cu, ru, rec.rhs, &mut tally);
            } else {
                if tally.raised >= raise_limit {
                    self.restart_compute(&mut tally, &mut raise_limit, &mut start_key);
                    continue;
                }
                tally.expansions += 1;
                tally.records += 1;
                tally.raised += 1;
                self.exact_fresh = false;
                self.expand_underconsistent(u, tag, cu, ru, rec.g, rec.rhs);
            }
            if u == start {
                start_key = M::start_key(self.g_of(start), self.km);
            }
        }
        // Fresh expansions settle a cell, underconsistent ones raise one.
        self.settled =
            (self.settled + (tally.expansions - tally.records)).saturating_sub(tally.raised);
        self.stats.expansions += tally.expansions;
        self.stats.heap_pops += tally.pops;
        self.stats.heap_pushes += tally.pushes;
        self.stats.vertex_updates += tally.updates;
        let gs = self.g_of(start);
        self.found = gs < M::INF && gs == self.rhs(start);
        self.finish(t0);
        self.found
    }

    /// Abandons this incremental compute for a search from scratch ([`Core::restart`]), which
    /// the rest of the compute runs with no limit (at most one restart per compute). The expansions done so far stay counted; the
    /// tree they repaired is gone.
    #[cold]
    fn restart_compute(
        &mut self,
        tally: &mut Tally,
        raise_limit: &mut u64,
        start_key: &mut M::Key,
    ) {
        self.stats.expansions += tally.expansions;
        *tally = Tally {
            pops: tally.pops,
            pushes: tally.pushes,
            updates: tally.updates,
            ..Tally::default()
        };
        self.restart();
        self.pending = false;
        *raise_limit = u64::MAX;
        *start_key = M::start_key(M::INF, self.km);
    }

    fn finish(&mut self, t0: Instant) {
        let dt = t0.elapsed();
        self.stats.last_compute = dt;
        self.stats.total_compute += dt;
    }

    /// `u`'s goal distance is now known and set (`gnew`): lower the rhs of its predecessors (the
    /// graph is undirected; entering `u` costs the step plus its penalty).
    ///
    /// Inside the map's border, the eight neighbours are read at once and tested without a
    /// branch (a neighbour already expanded, the common case, is rejected by one comparison
    /// that no longer needs predicting); only the ones to lower, and cells with records, are
    /// then visited, in the order of the moves, as on the border.
    #[inline(always)]
    fn expand_overconsistent(&mut self, u: u32, cu: u32, ru: u32, gnew: M, tally: &mut Tally) {
        let uc = self.layout.cell(u, cu, ru) as usize;
        let c_in = M::table(&self.costs)[self.costs.level(uc) as usize];
        let mask = self.costs.moves(uc);
        let (w, h) = (self.costs.width() as u32, self.costs.height() as u32);
        if inside(cu, ru, w, h) {
            let words = self.g.around(&self.layout, u, cu, w);
            let mut lower = 0u8;
            for (k, (&word, step)) in words.iter().zip(M::STEP).enumerate() {
                // Added in the order of `compute_rhs` and of the test of
                // `expand_underconsistent` (with `f64` costs the sums must be equal to the bit).
                let cand = step.add(c_in).add(gnew);
                lower |= u8::from(may_lower(word, cand)) << k;
            }
            let mut todo = lower & mask;
            while todo != 0 {
                let k = todo.trailing_zeros() as usize;
                todo &= todo - 1;
                let cand = M::STEP[k].add(c_in).add(gnew);
                let (val, tag) = decode(words[k]);
                self.relax(
                    u.wrapping_add(self.layout.offset(cu, k)),
                    cu,
                    ru,
                    k,
                    cand,
                    val,
                    tag,
                    tally,
                );
            }
            return;
        }
        let mut mask = mask;
        while mask != 0 {
            let k = mask.trailing_zeros() as usize;
            mask &= mask - 1;
            let cand = M::STEP[k].add(c_in).add(gnew);
            let s = u.wrapping_add(self.layout.offset(cu, k));
            let (val, tag) = self.g.get_both(s);
            if rhs_is_value(tag) && cand >= val {
                continue;
            }
            self.relax(s, cu, ru, k, cand, val, tag, tally);
        }
    }

    /// The neighbour `s` of `u` (at `(cu, ru)`) by move `k`, with value `val` and tag `tag`, may
    /// get the lower rhs `cand`: below its value if consistent or fresh (tested by the caller),
    /// or to be tested against its record. No test for the goal: its rhs is always 0 and a
    /// candidate at least 1, so it is never lowered here.
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    fn relax(
        &mut self,
        s: u32,
        cu: u32,
        ru: u32,
        k: usize,
        cand: M,
        val: M,
        tag: u32,
        tally: &mut Tally,
    ) {
        if rhs_is_value(tag) {
            tally.updates += 1;
            let (cs, rs) = neighbour_coords(cu, ru, k);
            if tag == FRESH || val == M::INF {
                // g stays infinite, rhs becomes cand: fresh.
                self.open_count += usize::from(tag == 0);
                self.g.set_both(s, cand, FRESH);
                let key = self.key_at(cs, rs, M::INF, cand);
                self.open.push(key, s);
                tally.pushes += 1;
            } else {
                // Consistent at a finite g above cand: overconsistent, with a record.
                let key = self.key_at(cs, rs, val, cand);
                self.set_record(s, 0, val, cand, key);
            }
            return;
        }
        let rec = self.records[tag as usize - 1];
        if cand < rec.rhs {
            tally.updates += 1;
            if cand == rec.g {
                self.free_record(s, tag, rec.g);
            } else {
                let (cs, rs) = neighbour_coords(cu, ru, k);
                let key = self.key_at(cs, rs, rec.g, cand);
                self.set_record(s, tag, rec.g, cand, key);
            }
        }
    }

    /// Underconsistent `u` (tag `tag`, g `gold` below its rhs `rhs`): raise it to infinity and
    /// repair the predecessors whose rhs relied on its old g value.
    ///
    /// Inside the border the neighbours' words are read at once and the ones whose rhs may be
    /// `gold` plus the step found without a branch (a consistent or fresh cell's rhs is in its
    /// word; a recorded cell's is looked up); only those are visited.
    fn expand_underconsistent(&mut self, u: u32, tag: u32, cu: u32, ru: u32, gold: M, rhs: M) {
        self.free_record(u, tag, M::INF);
        self.set_rhs(u, cu, ru, rhs);
        let uc = self.layout.cell(u, cu, ru) as usize;
        let c_in = M::table(&self.costs)[self.costs.level(uc) as usize];
        let mask = self.costs.moves(uc);
        let (w, h) = (self.costs.width() as u32, self.costs.height() as u32);
        let mut todo = mask;
        if inside(cu, ru, w, h) {
            let words = self.g.around(&self.layout, u, cu, w);
            let mut maybe = 0u8;
            for (k, (&word, step)) in words.iter().zip(M::STEP).enumerate() {
                let cand = step.add(c_in).add(gold);
                maybe |= u8::from(is_record::<M>(word) || rhs_bits(word) == cand.to_bits()) << k;
            }
            todo &= maybe;
        }
        while todo != 0 {
            let k = todo.trailing_zeros() as usize;
            todo &= todo - 1;
            let s = u.wrapping_add(self.layout.offset(cu, k));
            // The goal's rhs (0) never equals a positive cost: it is never recomputed here.
            if self.rhs(s) == M::STEP[k].add(c_in).add(gold) {
                let (cs, rs) = neighbour_coords(cu, ru, k);
                let r = self.compute_rhs(s, cs, rs);
                self.set_rhs(s, cs, rs, r);
            }
        }
    }

    /// rhs of `v`.
    #[inline(always)]
    pub(super) fn rhs(&self, v: u32) -> M {
        match self.g.get_both(v) {
            (val, tag) if rhs_is_value(tag) => val,
            (_, tag) => self.records[tag as usize - 1].rhs,
        }
    }

    /// `v` (tag `tag`: 0 or a record's) has the finite g `g` and is inconsistent with rhs `rhs`
    /// and key `key`: records it, and puts an entry in the open list unless its newest one has
    /// that key.
    #[inline(always)]
    fn set_record(&mut self, v: u32, tag: u32, g: M, rhs: M, key: M::Key) {
        if tag == 0 {
            let rec = Record { g, rhs, key };
            let i = match self.free.pop() {
                Some(i) => {
                    self.records[i as usize] = rec;
                    i
                }
                None => {
                    if self.records.len() < self.records.capacity() {
                        self.records.push(rec);
                    } else {
                        grow_and_push(&mut self.records, rec);
                    }
                    self.records.len() as u32 - 1
                }
            };
            self.g.set_both(v, g, i + 1);
            self.open_count += 1;
        } else {
            let rec = &mut self.records[tag as usize - 1];
            rec.rhs = rhs;
            if rec.key == key {
                return;
            }
            rec.key = key;
        }
        self.open.push(key, v);
        self.stats.heap_pushes += 1;
    }

    /// `v` (with record tag `tag`) is consistent at the value `g`: its record is freed, and its
    /// open-list entries are stale.
    #[inline(always)]
    fn free_record(&mut self, v: u32, tag: u32, g: M) {
        if self.free.len() < self.free.capacity() {
            self.free.push(tag - 1);
        } else {
            grow_and_push(&mut self.free, tag - 1);
        }
        self.g.set_both(v, g, 0);
        self.open_count -= 1;
    }

    /// Sets rhs(v) = r (`v` at `(cv, rv)`): the cell becomes consistent, fresh or recorded.
    pub(super) fn set_rhs(&mut self, v: u32, cv: u32, rv: u32, r: M) {
        self.stats.vertex_updates += 1;
        let (val, tag) = self.g.get_both(v);
        let g = self.g_from(val, tag);
        if r == g {
            match tag {
                0 => {}
                FRESH => {
                    self.g.set_both(v, M::INF, 0);
                    self.open_count -= 1;
                }
                _ => self.free_record(v, tag, g),
            }
        } else if g == M::INF {
            // rhs finite (it differs from g): fresh. (A recorded cell has a finite g.)
            if tag == FRESH && val == r {
                return;
            }
            self.open_count += usize::from(tag == 0);
            self.g.set_both(v, r, FRESH);
            let key = self.key_at(cv, rv, M::INF, r);
            self.open.push(key, v);
            self.stats.heap_pushes += 1;
        } else {
            let key = self.key_at(cv, rv, g, r);
            self.set_record(v, tag, g, r, key);
        }
    }

    /// min over successors s' of c(v, s') + g(s') (`v` at `(cv, rv)`).
    #[inline(always)]
    pub(super) fn compute_rhs(&self, v: u32, cv: u32, rv: u32) -> M {
        self.best_successor::<false>(v, cv, rv).0
    }

    /// min over successors s' of c(v, s') + g(s') (`v` at `(cv, rv)`) and, with `ARG`, the
    /// first move in the order of [`crate::cost::MOVES`] that reaches it with a finite value
    /// (8 if none does).
    ///
    /// Inside the border, the eight neighbours' words and levels are read as three rows each and
    /// the minimum over the allowed moves taken without a branch (a fresh cell counts as
    /// infinite; a recorded cell's g, in its record, is looked up afterwards).
    #[inline(always)]
    pub(super) fn best_successor<const ARG: bool>(&self, v: u32, cv: u32, rv: u32) -> (M, usize) {
        let table = M::table(&self.costs);
        let vc = self.layout.cell(v, cv, rv);
        let mask = self.costs.moves(vc as usize);
        let (w, h) = (self.costs.width() as u32, self.costs.height() as u32);
        let mut best = M::INF;
        let mut arg = 8;
        let mut todo = mask;
        if inside(cv, rv, w, h) {
            let words = self.g.around(&self.layout, v, cv, w);
            let levels = window(self.costs.levels(), vc, w);
            let mut records = 0u8;
            for k in 0..8 {
                let word = words[k];
                records |= u8::from(is_record::<M>(word)) << k;
                // A fresh or recorded cell's word is above infinity's bits.
                let g = M::from_bits(word.min(M::INF.to_bits()));
                let x = M::STEP[k].add(table[levels[k] as usize]).add(g);
                let better = mask & (1 << k) != 0 && x < best;
                best = if better { x } else { best };
                if ARG {
                    arg = if better { k } else { arg };
                }
            }
            todo &= records;
        }
        while todo != 0 {
            let k = todo.trailing_zeros() as usize;
            todo &= todo - 1;
            let j = v.wrapping_add(self.layout.offset(cv, k));
            let level = self.costs.level(vc.wrapping_add(self.grid.offset(cv, k)) as usize);
            let x = M::STEP[k].add(table[level as usize]).add(self.g_of(j));
            // A recorded neighbour comes after the others: on a tie, the earlier move wins.
            if x < best || (ARG && x == best && x < M::INF && k < arg) {
                best = x;
                arg = k;
            }
        }
        (best, arg)
    }

    /// The key of a vertex at `(c, r)` with values `g` and `rhs`.
    #[inline(always)]
    pub(super) fn key_at(&self, c: u32, r: u32, g: M, rhs: M) -> M::Key {
        let h = M::octile(c.abs_diff(self.start_col), r.abs_diff(self.start_row));
        M::key(g, rhs, h, self.km)
    }

    /// Advances km for a start that moved since the last synchronisation; rekeys if km is large.
    pub(super) fn sync_km(&mut self) {
        if self.last != self.start {
            let (lc, lr) = self.layout.coords(self.last);
            self.km =
                self.km.add(M::octile(lc.abs_diff(self.start_col), lr.abs_diff(self.start_row)));
            self.last = self.start;
            self.stale_keys = true;
        }
        if self.km > M::KM_REKEY {
            self.km = M::ZERO;
            self.rebuild_open_list();
        }
    }

    /// One open-list entry per inconsistent vertex, with its key for the current start and km.
    /// Every inconsistent vertex has at least one entry, so the cells of the old entries are all
    /// there is to look at.
    fn rebuild_open_list(&mut self) {
        let mut cells = Vec::with_capacity(self.open.len());
        self.open.drain_cells(&mut cells);
        self.exact_fresh = true;
        // In the order of the cells on the cost map (the order of the entries among equal keys).
        cells.sort_unstable_by_key(|&v| {
            let (c, r) = self.layout.coords(v);
            self.layout.cell(v, c, r)
        });
        cells.dedup();
        for v in cells {
            let (val, tag) = self.g.get_both(v);
            if tag == 0 {
                continue;
            }
            let (c, r) = self.layout.coords(v);
            let key = if tag == FRESH {
                self.key_at(c, r, M::INF, val)
            } else {
                let i = tag as usize - 1;
                let key = self.key_at(c, r, self.records[i].g, self.records[i].rhs);
                self.records[i].key = key;
                key
            };
            self.open.push(key, v);
        }
        self.stale_keys = false;
    }
}

/// Counts of one compute, added to the planner's statistics at its end (kept in registers, not
/// in the planner, while the search runs).
#[derive(Default)]
struct Tally {
    expansions: u64,
    /// Expansions of recorded cells (a finite g), and of those the underconsistent ones.
    records: u64,
    raised: u64,
    pops: u64,
    pushes: u64,
    updates: u64,
}

/// Records (and free-record indices) a planner gets room for at once: doubling from the standard
/// library's first capacity (4) would cost several reallocations on every short search.
const FIRST_RECORDS: usize = 256;

/// Doubles the capacity of the records or the free list (at least [`FIRST_RECORDS`]) and appends
/// `rec`.
#[cold]
#[inline(never)]
fn grow_and_push<T>(v: &mut Vec<T>, rec: T) {
    v.reserve_exact(v.capacity().max(FIRST_RECORDS));
    v.push(rec);
}
