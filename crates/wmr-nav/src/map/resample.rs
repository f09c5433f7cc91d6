//! Conservative resampling of an occupancy grid to a coarser cell size.
//!
//! A coarse cell covers the square of side `cell_size` whose lower-left corner lies at
//! `origin + (i, j) * cell_size` (the origin, the map's lower-left corner, is kept). Every fine
//! cell that overlaps that square with a positive area counts, so ratios need not be integers. The
//! coarse cell is [`Occupancy::Occupied`] if *any* covered fine cell is occupied, else
//! [`Occupancy::Unknown`] if any is unknown, else [`Occupancy::Free`]: a one-pixel wall survives.
//!
//! The coarse grid has `ceil(width * res / cell_size)` columns (rows likewise). Where the map's size
//! is not a multiple of the cell size, the last column (top row) sticks out past the map's right
//! (top) edge; only the fine cells it covers decide its state, the part beyond the map counting as
//! nothing, as the map border does for the cost layers.

use super::{MapError, Occupancy, OccupancyGrid};
use crate::param::{positive, InvalidParam};

/// Relative tolerance on the cell-size ratio (a 0.4 / 0.05 computed in floating point is 8).
const EPS: f64 = 1e-9;

fn rank(o: Occupancy) -> u8 {
    match o {
        Occupancy::Free => 0,
        Occupancy::Unknown => 1,
        Occupancy::Occupied => 2,
    }
}

const BY_RANK: [Occupancy; 3] = [Occupancy::Free, Occupancy::Unknown, Occupancy::Occupied];

/// For each coarse index along one axis, the range of fine indices it overlaps.
fn spans(fine: usize, ratio: f64) -> Vec<(usize, usize)> {
    let coarse = ((fine as f64 / ratio) - EPS).ceil().max(1.0) as usize;
    (0..coarse)
        .map(|i| {
            let lo = (i as f64 * ratio + EPS).floor() as usize;
            let hi = (((i + 1) as f64 * ratio - EPS).ceil() as usize).min(fine);
            (lo.min(fine - 1), hi.max(lo + 1).min(fine))
        })
        .collect()
}

/// Resamples `grid` to cells of `cell_size` metres (see the module docs).
///
/// A cell size equal to the resolution (within 1e-9 relative) returns a copy.
///
/// # Errors
/// [`MapError::Invalid`] if `cell_size` is not finite and positive, or smaller than the
/// grid's resolution (resampling only coarsens).
pub fn resample(grid: &OccupancyGrid, cell_size: f64) -> Result<OccupancyGrid, MapError> {
    let res = grid.resolution();
    positive("map.cell_size", cell_size)?;
    let mut ratio = cell_size / res;
    if ratio < 1.0 - EPS {
        let rule =
            format!("no finer than the map's resolution ({res} m): resampling only coarsens");
        return Err(InvalidParam::new("map.cell_size", cell_size, rule).into());
    }
    if (ratio - ratio.round()).abs() < EPS * ratio {
        ratio = ratio.round();
    }
    if ratio == 1.0 {
        return Ok(grid.clone());
    }
    if grid.is_empty() {
        return Ok(OccupancyGrid::from_cells(0, 0, cell_size, grid.origin(), Vec::new()));
    }
    let (w, h) = (grid.width(), grid.height());
    let cols = spans(w, ratio);
    // Rows are spanned from the bottom (the origin is the lower-left corner).
    let rows_up = spans(h, ratio);
    let (cw, ch) = (cols.len(), rows_up.len());
    let fine = grid.cells();
    let mut out = vec![Occupancy::Free; cw * ch];
    let mut acc = vec![0u8; cw];
    for (v, &(u_lo, u_hi)) in rows_up.iter().enumerate() {
        acc.iter_mut().for_each(|a| *a = 0);
        for u in u_lo..u_hi {
            let row = &fine[(h - 1 - u) * w..(h - u) * w];
            for (a, &(c_lo, c_hi)) in acc.iter_mut().zip(&cols) {
                if *a == 2 {
                    continue;
                }
                for &o in &row[c_lo..c_hi] {
                    *a = (*a).max(rank(o));
                }
            }
        }
        let crow = ch - 1 - v;
        for (o, &a) in out[crow * cw..(crow + 1) * cw].iter_mut().zip(&acc) {
            *o = BY_RANK[a as usize];
        }
    }
    Ok(OccupancyGrid::from_cells(cw, ch, cell_size, grid.origin(), out))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::map::Cell;

    #[test]
    fn spans_cover_by_area() {
        assert_eq!(spans(8, 4.0), vec![(0, 4), (4, 8)]);
        assert_eq!(spans(9, 4.0), vec![(0, 4), (4, 8), (8, 9)]);
        // Ratio 1.5: coarse 0 covers [0, 1.5) -> fine 0, 1; coarse 1 covers [1.5, 3) -> fine 1, 2.
        assert_eq!(spans(3, 1.5), vec![(0, 2), (1, 3)]);
    }

    #[test]
    fn any_occupied_wins_then_unknown() {
        let mut g = OccupancyGrid::new(4, 4, 0.1, [1.0, 2.0], Occupancy::Free);
        g.set(Cell::new(3, 0), Occupancy::Occupied); // top-right block
        g.set(Cell::new(0, 3), Occupancy::Unknown); // bottom-left block
        let c = resample(&g, 0.2).unwrap();
        assert_eq!((c.width(), c.height()), (2, 2));
        assert_eq!(c.origin(), [1.0, 2.0]);
        assert_eq!(c.get(Cell::new(1, 0)), Occupancy::Occupied);
        assert_eq!(c.get(Cell::new(0, 1)), Occupancy::Unknown);
        assert_eq!(c.get(Cell::new(0, 0)), Occupancy::Free);
        assert_eq!(c.get(Cell::new(1, 1)), Occupancy::Free);
    }

    #[test]
    fn partial_top_row_keeps_the_origin() {
        // 3 rows of 0.1 m resampled to 0.2 m: 2 coarse rows; the top one covers fine row 0 only.
        let mut g = OccupancyGrid::new(2, 3, 0.1, [0.0, 0.0], Occupancy::Free);
        g.set(Cell::new(0, 0), Occupancy::Occupied);
        let c = resample(&g, 0.2).unwrap();
        assert_eq!((c.width(), c.height()), (1, 2));
        assert_eq!(c.get(Cell::new(0, 0)), Occupancy::Occupied);
        assert_eq!(c.get(Cell::new(0, 1)), Occupancy::Free);
        // The fine top-left cell centre (0.05, 0.25) falls in the coarse top cell.
        assert_eq!(c.world_to_cell([0.05, 0.25]), Some(Cell::new(0, 0)));
    }

    #[test]
    fn rejects_finer_or_bad_sizes() {
        let g = OccupancyGrid::new(2, 2, 0.1, [0.0, 0.0], Occupancy::Free);
        assert!(resample(&g, 0.05).is_err());
        assert!(resample(&g, 0.0).is_err());
        assert!(resample(&g, f64::NAN).is_err());
        assert_eq!(resample(&g, 0.1).unwrap(), g);
    }
}
