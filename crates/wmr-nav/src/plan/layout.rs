//! The layouts of D* Lite's per-cell tables: which index a cell has, and how its neighbours are
//! found from it. The planner's vertices are these indices; the cost map stays row-major.
//!
//! - [`RowMajor`]: the cost map's own indices (`r * w + c`), for maps narrower than
//!   [`STRIPS_FROM`] cells.
//! - [`Strips`], for wider maps: vertical strips of [`STRIP`] columns, each strip row-major. The
//!   entry of cell `(c, r)` is at `(c / STRIP) * STRIP * h + r * STRIP + c % STRIP` (the last
//!   strip padded to the full width). A cell's neighbours above and below are then `STRIP`
//!   entries away whatever the map's width: with 8-byte entries a 4 KB page holds an 8-row block
//!   of a strip, so the three rows an expansion reads lie in one page (two at a block's edge)
//!   where, row-major on a map 4096 cells wide, a row alone spans eight pages. The pages a search
//!   touches, and the address-translation misses it takes, then follow the area it covers rather
//!   than the number of rows it spans.
//!
//! Strips cost a few instructions per expansion (the coordinates from a strip index, the cost
//! map's index from the coordinates, the offsets at a strip's edge columns: 6 % more on
//! `Berlin_1_256`, counted with callgrind). Measured with strips on every map, the time per
//! expansion fell by 14-32 % on the benchmark's building maps 2048 cells wide and more (4 to 17
//! million cells) and rose by 2-10 % on the maps up to 1200 cells wide, whence the threshold (see
//! docs/planner-performance.md).

use super::moves;
use super::row_divider::RowDivider;
use crate::cost::MOVES;
use std::fmt::Debug;

/// Maps at least this many cells wide are laid out in [`Strips`].
pub(crate) const STRIPS_FROM: usize = 2048;

/// A layout of the per-cell tables of a map.
pub(crate) trait Layout: Clone + Debug + Sized {
    /// The layout of a map `w` x `h` cells (`w, h >= 1`), or `None` if it would have `u32::MAX`
    /// entries or more.
    fn new(w: usize, h: usize) -> Option<Self>;
    /// Number of entries of a table in this layout.
    fn len(&self) -> usize;
    /// The index of cell `(c, r)`.
    fn index(&self, c: u32, r: u32) -> u32;
    /// The cell `(c, r)` at index `i`.
    fn coords(&self, i: u32) -> (u32, u32);
    /// The cost map's index of cell `(c, r)`, at index `i`.
    fn cell(&self, i: u32, c: u32, r: u32) -> u32;
    /// The index offset of move `k` of [`MOVES`] from a cell in column `c` (valid for an
    /// allowed move).
    fn offset(&self, c: u32, k: usize) -> u32;
    /// The entries of the eight neighbours of index `i`, a cell in column `c` with a neighbour
    /// on every side on a map `w` cells wide, in the order of [`MOVES`].
    fn around<T: Copy>(&self, table: &[T], i: u32, c: u32, w: u32) -> [T; 8];
}

/// The cost map's own layout.
#[derive(Debug, Clone)]
pub(crate) struct RowMajor {
    width: u32,
    len: u32,
    div: RowDivider,
    offsets: [u32; 8],
}

impl Layout for RowMajor {
    fn new(w: usize, h: usize) -> Option<Self> {
        let len = w.checked_mul(h).filter(|&n| n < u32::MAX as usize)? as u32;
        Some(Self {
            width: w.max(1) as u32,
            len,
            div: RowDivider::new(w.max(1) as u32),
            offsets: moves::offsets(w),
        })
    }

    fn len(&self) -> usize {
        self.len as usize
    }

    #[inline(always)]
    fn index(&self, c: u32, r: u32) -> u32 {
        r * self.width + c
    }

    #[inline(always)]
    fn coords(&self, i: u32) -> (u32, u32) {
        self.div.coords(i)
    }

    #[inline(always)]
    fn cell(&self, i: u32, _c: u32, _r: u32) -> u32 {
        i
    }

    #[inline(always)]
    fn offset(&self, _c: u32, k: usize) -> u32 {
        self.offsets[k]
    }

    /// Three rows of three (see [`moves::window`]).
    #[inline(always)]
    fn around<T: Copy>(&self, table: &[T], i: u32, _c: u32, w: u32) -> [T; 8] {
        moves::window(table, i, w)
    }
}

/// Columns of a strip.
pub(crate) const STRIP: u32 = 64;

/// Which row of `Strips::offsets` a column of a strip uses: 1 for its first, 2 for its last,
/// 0 for the others.
const COLUMN_CLASS: [u8; STRIP as usize] = {
    let mut t = [0u8; STRIP as usize];
    t[0] = 1;
    t[STRIP as usize - 1] = 2;
    t
};

/// The strip layout of a map `w` x `h` cells.
#[derive(Debug, Clone)]
pub(crate) struct Strips {
    /// The map's width.
    width: u32,
    /// Entries per strip, `STRIP * h`.
    strip_len: u32,
    /// Entries in all (cells and the padding of the last strip).
    len: u32,
    /// Divides an index by `strip_len`.
    by_strip: RowDivider,
    /// The index offset of each move of [`MOVES`] from a cell in a strip's inner columns, from
    /// one in its first column and from one in its last (the moves that cross into the next
    /// strip jump by `strip_len - STRIP` more).
    offsets: [[u32; 8]; 3],
}

impl Strips {
    /// The index offsets of the moves from a cell in column `c` (valid for its allowed moves).
    #[inline(always)]
    fn offsets(&self, c: u32) -> &[u32; 8] {
        &self.offsets[usize::from(COLUMN_CLASS[(c % STRIP) as usize])]
    }

    /// [`Layout::around`] for a cell in a strip's first or last column.
    #[cold]
    #[inline(never)]
    fn around_edge<T: Copy>(&self, table: &[T], i: u32, c: u32) -> [T; 8] {
        self.offsets(c).map(|o| table[i.wrapping_add(o) as usize])
    }
}

impl Layout for Strips {
    fn new(w: usize, h: usize) -> Option<Self> {
        let strip_len = u32::try_from(STRIP as usize * h.max(1)).ok()?;
        let len = w
            .max(1)
            .div_ceil(STRIP as usize)
            .checked_mul(strip_len as usize)
            .filter(|&n| n < u32::MAX as usize)? as u32;
        let inner = MOVES.map(|(dc, dr, _)| (dr * STRIP as i32 + dc) as u32);
        let jump = strip_len - STRIP;
        let cross = |dir: i32| {
            let mut o = inner;
            for (k, &(dc, _, _)) in MOVES.iter().enumerate() {
                if dc == dir {
                    o[k] = if dir > 0 { o[k].wrapping_add(jump) } else { o[k].wrapping_sub(jump) };
                }
            }
            o
        };
        Some(Self {
            width: w.max(1) as u32,
            strip_len,
            len,
            by_strip: RowDivider::new(strip_len),
            offsets: [inner, cross(-1), cross(1)],
        })
    }

    fn len(&self) -> usize {
        self.len as usize
    }

    #[inline(always)]
    fn index(&self, c: u32, r: u32) -> u32 {
        (c / STRIP) * self.strip_len + r * STRIP + c % STRIP
    }

    #[inline(always)]
    fn coords(&self, i: u32) -> (u32, u32) {
        let (rest, strip) = self.by_strip.coords(i);
        (strip * STRIP + rest % STRIP, rest / STRIP)
    }

    #[inline(always)]
    fn cell(&self, _i: u32, c: u32, r: u32) -> u32 {
        r * self.width + c
    }

    #[inline(always)]
    fn offset(&self, c: u32, k: usize) -> u32 {
        self.offsets(c)[k]
    }

    /// In a strip's inner columns three rows of three (see [`moves::window`]), at its edges
    /// eight reads.
    #[inline(always)]
    fn around<T: Copy>(&self, table: &[T], i: u32, c: u32, _w: u32) -> [T; 8] {
        if (c % STRIP).wrapping_sub(1) < STRIP - 2 {
            moves::window(table, i, STRIP)
        } else {
            self.around_edge(table, i, c)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cost::CostMap;

    /// Every cell has its own index, `coords` inverts `index`, `cell` gives the cost map's
    /// index, and the offsets and the window lead to the neighbours of [`CostMap::neighbor`]; for
    /// strips on maps narrower than a strip, of one strip, and of several with a partial last
    /// one.
    fn check<L: Layout>(w: usize, h: usize) {
        let s = L::new(w, h).unwrap();
        let m = CostMap::from_blocked(w, h, &vec![false; w * h]);
        let mut cell_of = vec![usize::MAX; s.len()];
        for i in 0..w * h {
            let (c, r) = m.coords(i);
            let x = s.index(c as u32, r as u32) as usize;
            assert_eq!(cell_of[x], usize::MAX, "{w}x{h}: index {x} twice");
            cell_of[x] = i;
        }
        for i in 0..w * h {
            let (c, r) = m.coords(i);
            let (c, r) = (c as u32, r as u32);
            let x = s.index(c, r);
            assert_eq!(s.coords(x), (c, r));
            assert_eq!(s.cell(x, c, r) as usize, i);
            for k in 0..8 {
                if let Some(j) = m.neighbor(i, k) {
                    assert_eq!(cell_of[x.wrapping_add(s.offset(c, k)) as usize], j);
                }
            }
            if c > 0 && r > 0 && (c as usize) + 1 < w && (r as usize) + 1 < h {
                let got = s.around(&cell_of, x, c, w as u32);
                let want: Vec<usize> = (0..8).map(|k| m.neighbor(i, k).unwrap()).collect();
                assert_eq!(got.to_vec(), want, "{w}x{h} cell ({c}, {r})");
            }
        }
    }

    #[test]
    fn indices_offsets_and_windows_follow_the_map() {
        for (w, h) in [(1, 1), (3, 2), (64, 3), (65, 4), (130, 5), (200, 3)] {
            check::<RowMajor>(w, h);
            check::<Strips>(w, h);
        }
    }

    #[test]
    fn too_many_entries_is_none() {
        assert!(Strips::new(1 << 16, 1 << 16).is_none());
        assert!(RowMajor::new(1 << 16, 1 << 16).is_none());
        assert!(Strips::new(64, 1 << 20).is_some());
    }
}
