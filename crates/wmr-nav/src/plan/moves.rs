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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cost::CostMap;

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
