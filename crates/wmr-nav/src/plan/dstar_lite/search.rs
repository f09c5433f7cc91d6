//! ComputeShortestPath and its parts: the expansion of a popped vertex, rhs bookkeeping, keys and
//! the `km` synchronisation.
//!
//! The inner loop works on `u32` cell indices and the allowed-move byte of the popped vertex: its
//! coordinates are found once per pop (without a hardware division), each neighbour's index is
//! the vertex's plus the move's offset and its coordinates the vertex's plus the move's step, so
//! no bounds check, corner check or division is left per neighbour.
//!
//! The open list has lazy deletion: a vertex whose key changes gets a new entry, and an entry is
//! acted on only if its cell is inconsistent and its key is the one in the cell's record.

use super::core::{Core, Record};
use crate::plan::metric::Metric;
use crate::plan::moves::neighbour_coords;
use crate::plan::open_list::Queue;
use std::time::Instant;

impl<M: Metric> Core<M> {
    /// ComputeShortestPath (see `DStarLite::compute`).
    pub fn compute(&mut self) -> bool {
        let t0 = Instant::now();
        self.stats.computes += 1;
        self.pending = false;
        let (start, goal) = (self.start as usize, self.goal as usize);
        if self.costs.is_blocked(start) || self.costs.is_blocked(goal) {
            self.found = false;
            self.finish(t0);
            return false;
        }
        self.sync_km();
        // Stale entries stay in the open list until their key comes up; a search that stops
        // early leaves them there, so the list is rebuilt from the records when they dominate.
        if self.open.len() > 2 * self.open_len() + 4096 {
            self.rebuild_open_list();
        }
        let start = self.start;
        while let Some((key, u)) = self.open.peek() {
            // The key test first: it fails on almost every pop (in a first plan g(start) is
            // infinite until the start is expanded), and then rhs(start) is not looked up.
            let gs = self.g.get(start);
            if key >= M::start_key(gs, self.km) && gs == self.rhs(start) {
                break;
            }
            self.open.pop();
            let (gu, slot) = self.g.get_both(u);
            if slot == 0 {
                continue;
            }
            let rec = self.records[slot as usize - 1];
            if rec.key != key {
                continue;
            }
            self.stats.heap_pops += 1;
            let (cu, ru) = self.div.coords(u);
            // A key computed with the current start and km equals the fresh one exactly (g only
            // changes when a vertex is expanded), so it is recomputed only after a move; an old
            // key is a lower bound of the fresh one.
            if self.stale_keys {
                let fresh = self.key_at(cu, ru, gu, rec.rhs);
                if key < fresh {
                    self.records[slot as usize - 1].key = fresh;
                    self.open.push(fresh, u);
                    self.stats.heap_pushes += 1;
                    continue;
                }
            }
            self.stats.expansions += 1;
            if gu > rec.rhs {
                self.expand_overconsistent(u, slot, cu, ru, rec.rhs);
            } else {
                self.expand_underconsistent(u, cu, ru, gu, rec.rhs);
            }
        }
        if self.open_len() == 0 {
            self.maybe_under = false;
        }
        let gs = self.g.get(start);
        self.found = gs < M::INF && gs == self.rhs(start);
        self.finish(t0);
        self.found
    }

    fn finish(&mut self, t0: Instant) {
        let dt = t0.elapsed();
        self.stats.last_compute = dt;
        self.stats.total_compute += dt;
    }

    /// `u`'s goal distance is now known (`gnew`, its rhs): fix it and lower the rhs of its
    /// predecessors (the graph is undirected; entering `u` costs the step plus its penalty).
    #[inline(always)]
    fn expand_overconsistent(&mut self, u: u32, slot: u32, cu: u32, ru: u32, gnew: M) {
        self.g.set(u, gnew);
        self.free_record(u, slot);
        let c_in = M::table(&self.costs)[self.costs.level(u as usize) as usize];
        let mut mask = self.moves.get(&self.costs, u, cu, ru);
        while mask != 0 {
            let k = mask.trailing_zeros() as usize;
            mask &= mask - 1;
            // No test for the goal: its rhs is always 0 and a candidate at least 1, so it is
            // never lowered here.
            let s = u.wrapping_add(self.off[k]);
            let cand = M::STEP[k].add(c_in).add(gnew);
            // g and the slot share a cache line.
            let (gs, slot_s) = self.g.get_both(s);
            // Without underconsistent vertices every rhs is at most its g: a candidate not below
            // g changes nothing, and the records need not be looked at (the common case of a
            // neighbour already expanded).
            if !self.maybe_under && cand >= gs {
                continue;
            }
            let rhs_s = if slot_s == 0 { gs } else { self.records[slot_s as usize - 1].rhs };
            if cand < rhs_s {
                self.stats.vertex_updates += 1;
                if cand == gs {
                    // slot_s != 0: a consistent s has rhs == g, not above cand.
                    self.free_record(s, slot_s);
                } else {
                    self.maybe_under |= gs < cand;
                    let (cs, rs) = neighbour_coords(cu, ru, k);
                    let key = self.key_at(cs, rs, gs, cand);
                    self.set_record(s, slot_s, cand, key);
                }
            }
        }
    }

    /// Underconsistent `u`: raise it to infinity and repair the predecessors whose rhs relied
    /// on its old g value `gold`.
    fn expand_underconsistent(&mut self, u: u32, cu: u32, ru: u32, gold: M, rhs: M) {
        self.g.set(u, M::INF);
        self.set_rhs(u, cu, ru, rhs);
        let c_in = M::table(&self.costs)[self.costs.level(u as usize) as usize];
        let mut mask = self.moves.get(&self.costs, u, cu, ru);
        while mask != 0 {
            let k = mask.trailing_zeros() as usize;
            mask &= mask - 1;
            let s = u.wrapping_add(self.off[k]);
            // The goal's rhs (0) never equals a positive cost: it is never recomputed here.
            if self.rhs(s) == M::STEP[k].add(c_in).add(gold) {
                let (cs, rs) = neighbour_coords(cu, ru, k);
                let r = self.compute_rhs(s, cs, rs);
                self.set_rhs(s, cs, rs, r);
            }
        }
    }

    /// rhs of `v`: in its record if inconsistent, else equal to g.
    #[inline(always)]
    pub(super) fn rhs(&self, v: u32) -> M {
        match self.g.get_both(v) {
            (g, 0) => g,
            (_, s) => self.records[s as usize - 1].rhs,
        }
    }

    /// `v` (record index plus one `slot`, 0 for none) is inconsistent with rhs `rhs` and key
    /// `key`: records it, and puts an entry in the open list unless its newest one has that key.
    #[inline(always)]
    pub(super) fn set_record(&mut self, v: u32, slot: u32, rhs: M, key: M::Key) {
        if slot == 0 {
            let rec = Record { rhs, key, cell: v };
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
            self.g.set_slot(v, i + 1);
        } else {
            let rec = &mut self.records[slot as usize - 1];
            rec.rhs = rhs;
            if rec.key == key {
                return;
            }
            rec.key = key;
        }
        self.open.push(key, v);
        self.stats.heap_pushes += 1;
    }

    /// `v` (record index plus one `slot`, not 0) is consistent: its record is freed, and its
    /// open-list entries are stale.
    #[inline(always)]
    fn free_record(&mut self, v: u32, slot: u32) {
        self.records[slot as usize - 1].cell = u32::MAX;
        if self.free.len() < self.free.capacity() {
            self.free.push(slot - 1);
        } else {
            grow_and_push(&mut self.free, slot - 1);
        }
        self.g.set_slot(v, 0);
    }

    /// Sets rhs(v) = r (`v` at `(cv, rv)`): records it or frees its record.
    #[inline(always)]
    pub(super) fn set_rhs(&mut self, v: u32, cv: u32, rv: u32, r: M) {
        self.stats.vertex_updates += 1;
        let (gv, slot) = self.g.get_both(v);
        self.maybe_under |= gv < r;
        if r == gv {
            if slot != 0 {
                self.free_record(v, slot);
            }
        } else {
            let key = self.key_at(cv, rv, gv, r);
            self.set_record(v, slot, r, key);
        }
    }

    /// min over successors s' of c(v, s') + g(s'), `v` at `(cv, rv)`.
    pub(super) fn compute_rhs(&mut self, v: u32, cv: u32, rv: u32) -> M {
        let table = M::table(&self.costs);
        let mut best = M::INF;
        let mut mask = self.moves.get(&self.costs, v, cv, rv);
        while mask != 0 {
            let k = mask.trailing_zeros() as usize;
            mask &= mask - 1;
            let j = v.wrapping_add(self.off[k]);
            let x = M::STEP[k].add(table[self.costs.level(j as usize) as usize]).add(self.g.get(j));
            if x < best {
                best = x;
            }
        }
        best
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
            let (lc, lr) = self.div.coords(self.last);
            self.km =
                self.km.add(M::octile(lc.abs_diff(self.start_col), lr.abs_diff(self.start_row)));
            self.last = self.start;
            self.stale_keys = true;
        }
        if self.km > M::KM_REKEY {
            self.km = M::ZERO;
            self.stale_keys = false;
            self.rebuild_open_list();
        }
    }

    /// One open-list entry per inconsistent vertex, with its key for the current start and km.
    fn rebuild_open_list(&mut self) {
        self.open.clear();
        for i in 0..self.records.len() {
            let rec = self.records[i];
            if rec.cell != u32::MAX {
                let (c, r) = self.div.coords(rec.cell);
                let key = self.key_at(c, r, self.g.get(rec.cell), rec.rhs);
                self.records[i].key = key;
                self.open.push(key, rec.cell);
            }
        }
    }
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
