//! The planners' view of a move: the index offset and the coordinates of the neighbour it leads
//! to. Which moves a cell allows is the cost layer's byte ([`crate::cost::CostMap::moves`]); a
//! search walks its set bits, and the neighbour by an allowed move is always on the map, so
//! neither needs a bounds or corner check.

use crate::cost::MOVES;

/// The index offset of each move on a map `width` cells wide, as a `u32` to add with wrapping
/// (the neighbour of an allowed move is always on the map, so the sum is its index).
pub(crate) fn offsets(width: usize) -> [u32; 8] {
    MOVES.map(|(dc, dr, _)| (i64::from(dr) * width as i64 + i64::from(dc)) as u32)
}

/// Column and row of the neighbour of `(col, row)` by move `k` (an allowed one).
#[inline(always)]
pub(crate) fn neighbour_coords(col: u32, row: u32, k: usize) -> (u32, u32) {
    let (dc, dr, _) = MOVES[k];
    (col.wrapping_add_signed(dc), row.wrapping_add_signed(dr))
}

/// The eight neighbours of cell `i` in a row-major table `w` cells wide, in the order of
/// [`MOVES`], for a cell with a neighbour on every side: three reads of three cells, one per
/// row, so three bounds checks instead of eight.
#[inline(always)]
pub(crate) fn window<T: Copy>(cells: &[T], i: u32, w: u32) -> [T; 8] {
    let row = |a: u32| -> &[T; 3] { cells[a as usize..][..3].try_into().expect("three cells") };
    let (n, m, s) = (row(i - w - 1), row(i - 1), row(i + w - 1));
    // E, S, W, N, SE, SW, NW, NE.
    [m[2], s[1], m[0], n[1], s[2], s[0], n[0], n[2]]
}

/// Whether cell `(col, row)` has a neighbour on every side on a map `w` x `h` cells (then
/// [`window`] applies).
#[inline(always)]
pub(crate) fn inside(col: u32, row: u32, w: u32, h: u32) -> bool {
    col.wrapping_sub(1) < w.wrapping_sub(2) && row.wrapping_sub(1) < h.wrapping_sub(2)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cost::CostMap;

    /// The window of a cell inside the border lists its neighbours by each move's offset, and
    /// `inside` holds exactly for those cells.
    #[test]
    fn window_lists_the_neighbours_in_move_order() {
        for (w, h) in [(1, 1), (2, 5), (3, 3), (6, 4)] {
            let cells: Vec<u32> = (0..(w * h) as u32).collect();
            let off = offsets(w);
            for i in 0..w * h {
                let (c, r) = (i % w, i / w);
                let has_all = c > 0 && r > 0 && c + 1 < w && r + 1 < h;
                assert_eq!(inside(c as u32, r as u32, w as u32, h as u32), has_all);
                if has_all {
                    let got = window(&cells, i as u32, w as u32);
                    assert_eq!(got, off.map(|o| (i as u32).wrapping_add(o)));
                }
            }
        }
    }

    /// Offsets and neighbour coordinates lead to the neighbours of [`CostMap::neighbor`].
    #[test]
    fn offsets_and_coordinates_match_the_cost_map() {
        for (w, h) in [(1, 1), (3, 2), (5, 7), (8, 3)] {
            let m = CostMap::from_blocked(w, h, &vec![false; w * h]);
            let off = offsets(w);
            for i in 0..w * h {
                let (c, r) = m.coords(i);
                for (k, &o) in off.iter().enumerate() {
                    if let Some(j) = m.neighbor(i, k) {
                        assert_eq!((i as u32).wrapping_add(o) as usize, j);
                        let (nc, nr) = neighbour_coords(c as u32, r as u32, k);
                        assert_eq!(m.coords(j), (nc as usize, nr as usize));
                    }
                }
            }
        }
    }
}
