//! Helpers that set up a navigation mission on any map: a far-apart start and goal, and an
//! obstacle that closes a corridor of the planned route while another route remains (the
//! paper's Example 2 had the robot replan around the unexpected).

use super::obstacles::Shape;
use crate::cost::CostLayer;
use crate::map::{Occupancy, OccupancyGrid};
use crate::plan::astar;
use std::collections::VecDeque;

/// Two cells far apart in the same free region, both with at least `min_clearance_m` of
/// clearance: the cell farthest (in steps) from a seed, then the cell farthest from that one
/// (the classic double sweep). The region is the connected part of the traversable cells that
/// holds the most cells with that clearance (a map can have small closed pockets with more
/// clearance than its corridors); the seed is its cell with the largest clearance. Returns world
/// positions of the cell centres.
pub fn far_apart_pair(
    map: &OccupancyGrid,
    layer: &CostLayer,
    min_clearance_m: f64,
) -> Option<([f64; 2], [f64; 2])> {
    let cm = layer.costmap();
    let clr = layer.clearance();
    let ok = |i: usize| !cm.is_blocked(i) && f64::from(clr[i]) >= min_clearance_m;
    // Label the connected regions; keep the one with the most usable cells.
    let mut region = vec![u32::MAX; cm.len()];
    let (mut best_count, mut seed) = (0usize, None);
    let mut next = 0u32;
    for start in 0..cm.len() {
        if region[start] != u32::MAX || cm.is_blocked(start) {
            continue;
        }
        let (mut count, mut top) = (0usize, None::<usize>);
        region[start] = next;
        let mut q = VecDeque::from([start]);
        while let Some(i) = q.pop_front() {
            if ok(i) {
                count += 1;
                if top.is_none_or(|t| clr[i] > clr[t]) {
                    top = Some(i);
                }
            }
            for m in 0..8 {
                if let Some(j) = cm.neighbor(i, m) {
                    if region[j] == u32::MAX {
                        region[j] = next;
                        q.push_back(j);
                    }
                }
            }
        }
        if count > best_count {
            (best_count, seed) = (count, top);
        }
        next += 1;
    }
    let seed = seed?;
    let a = farthest(layer, seed, &ok)?;
    let b = farthest(layer, a, &ok)?;
    if a == b {
        return None;
    }
    Some((map.cell_to_world(map.cell_at(a)), map.cell_to_world(map.cell_at(b))))
}

fn farthest(layer: &CostLayer, from: usize, ok: &dyn Fn(usize) -> bool) -> Option<usize> {
    let cm = layer.costmap();
    let mut dist = vec![u32::MAX; cm.len()];
    let mut q = VecDeque::from([from]);
    dist[from] = 0;
    let mut best = from;
    while let Some(i) = q.pop_front() {
        if ok(i) && dist[i] > dist[best] {
            best = i;
        }
        for m in 0..8 {
            if let Some(j) = cm.neighbor(i, m) {
                if dist[j] == u32::MAX {
                    dist[j] = dist[i] + 1;
                    q.push_back(j);
                }
            }
        }
    }
    Some(best)
}

/// An axis-aligned wall of cells across the corridor the `path` (cell indices of `map`) runs
/// through, at one of a few places along it (the middle first), chosen so that another route
/// from the path's start to its end remains on the map. `None` if no such place exists.
pub fn corridor_closure(map: &OccupancyGrid, layer: &CostLayer, path: &[usize]) -> Option<Shape> {
    if path.len() < 12 {
        return None;
    }
    let cm = layer.costmap();
    let (start, goal) = (path[0], path[path.len() - 1]);
    for f in [0.5, 0.4, 0.6, 0.3, 0.7, 0.25, 0.75] {
        let k = ((path.len() as f64 * f) as usize).clamp(3, path.len() - 4);
        let (c0, r0) = cm.coords(path[k - 3]);
        let (c1, r1) = cm.coords(path[k + 3]);
        let (c, r) = cm.coords(path[k]);
        let horizontal_run = c0.abs_diff(c1) >= r0.abs_diff(r1);
        // The wall runs across the direction of travel, from wall to wall.
        let free = |col: usize, row: usize| {
            map.get(crate::map::Cell::new(col as u32, row as u32)) == Occupancy::Free
        };
        let cells: Vec<(usize, usize)> = if horizontal_run {
            let mut lo = r;
            while lo > 0 && free(c, lo - 1) {
                lo -= 1;
            }
            let mut hi = r;
            while hi + 1 < map.height() && free(c, hi + 1) {
                hi += 1;
            }
            if lo == 0 || hi + 1 == map.height() {
                continue;
            }
            (lo..=hi).map(|row| (c, row)).collect()
        } else {
            let mut lo = c;
            while lo > 0 && free(lo - 1, r) {
                lo -= 1;
            }
            let mut hi = c;
            while hi + 1 < map.width() && free(hi + 1, r) {
                hi += 1;
            }
            if lo == 0 || hi + 1 == map.width() {
                continue;
            }
            (lo..=hi).map(|col| (col, r)).collect()
        };
        let idx: Vec<usize> = cells.iter().map(|&(col, row)| cm.index(col, row)).collect();
        if idx.contains(&start) || idx.contains(&goal) || idx.len() > 40 {
            continue;
        }
        let mut blocked = cm.clone();
        for &i in &idx {
            blocked.set_level(i, crate::cost::LETHAL);
        }
        let alive = astar(&blocked, start, goal).ok().and_then(|r| r.found).is_some();
        if !alive {
            continue;
        }
        let res = map.resolution();
        let o = map.origin();
        let h = map.height();
        let (cmin, cmax) = (cells.iter().map(|p| p.0).min()?, cells.iter().map(|p| p.0).max()?);
        let (rmin, rmax) = (cells.iter().map(|p| p.1).min()?, cells.iter().map(|p| p.1).max()?);
        // Shrink by a hair so the rectangle covers exactly these cells.
        let e = res * 1e-6;
        return Some(Shape::Rect {
            x0: o[0] + cmin as f64 * res + e,
            x1: o[0] + (cmax + 1) as f64 * res - e,
            y0: o[1] + (h - 1 - rmax) as f64 * res + e,
            y1: o[1] + (h - rmin) as f64 * res - e,
        });
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cost::{build, CostParams};
    use crate::map::floor::floor;
    use crate::plan::DStarLite;

    #[test]
    fn closure_on_the_floor_leaves_another_route() {
        let map = floor();
        let layer = build(&map, &CostParams::default(), true).unwrap();
        let (s, g) = far_apart_pair(&map, &layer, 0.6).unwrap();
        let (si, gi) =
            (map.index(map.world_to_cell(s).unwrap()), map.index(map.world_to_cell(g).unwrap()));
        let mut p = DStarLite::new(layer.costmap().clone(), si, gi).unwrap();
        assert!(p.compute());
        let path = p.path().unwrap();
        let shape = corridor_closure(&map, &layer, &path).expect("a closure");
        let mut world = map.clone();
        let painted = shape.paint(&mut world);
        assert!(!painted.is_empty());
        // The painted wall cuts the planned path ...
        assert!(path.iter().any(|&i| world.cells()[i] == Occupancy::Occupied));
        // ... and the goal stays reachable.
        let wl = build(&world, &CostParams::default(), true).unwrap();
        assert!(astar(wl.costmap(), si, gi).unwrap().found.is_some());
    }

    /// A closed room with more clearance than the long corridor beside it: the pair is chosen in
    /// the corridor, the region with the most usable cells, not in the room.
    #[test]
    fn pair_is_in_the_largest_region() {
        let (w, h) = (100usize, 14usize);
        let mut rows = vec![vec![b'@'; w]; h];
        // A 9 x 9 closed room (rows 1-9, columns 1-9) and a corridor 3 cells wide (rows 11-13
        // would touch the border, so rows 10-12) along the whole map, both 0.4 m cells.
        for row in rows.iter_mut().take(10).skip(1) {
            row[1..10].fill(b'.');
        }
        for row in rows.iter_mut().take(13).skip(10) {
            row[12..w - 1].fill(b'.');
        }
        let mut text = format!("type octile\nheight {h}\nwidth {w}\nmap\n");
        for r in &rows {
            text.push_str(std::str::from_utf8(r).unwrap());
            text.push('\n');
        }
        let map = crate::map::movingai::parse_map(text.as_bytes(), 0.4).unwrap();
        let layer = build(&map, &CostParams::default(), true).unwrap();
        let (a, b) = far_apart_pair(&map, &layer, 0.5).unwrap();
        let dist = ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt();
        assert!(dist > 15.0, "pair {a:?} {b:?} only {dist} m apart");
    }
}
