//! World generation for the replanning runs: the true map and what the robot knows of it at the
//! start, for each set-up. The difference between the two is what the robot senses as it moves,
//! so it fixes the sequence of changes every planner replans on; it depends only on the map, the
//! scenario and the seed.

use super::cases::{fxhash, MapCase};
use serde::Serialize;
use wmr_nav::cost::{CostMap, FREE, LETHAL};
use wmr_nav::plan::{astar, AStarResult};
use wmr_nav::rng::Rng;

/// Fraction of the free cells covered by unknown obstacles in (b2).
pub(crate) const BLOB_FRACTION: f64 = 0.05;

/// Which replanning set-up.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Setup {
    /// (b1) Freespace assumption: the robot starts knowing nothing (every cell free).
    Freespace,
    /// (b2) The robot knows the map; seeded blobs of obstacles that are not on it (about 5 % of
    /// the free cells, never on the start or the goal) are sensed on the way.
    KnownMap,
}

impl Setup {
    /// Both set-ups, in the order of the tables.
    pub const ALL: [Setup; 2] = [Setup::Freespace, Setup::KnownMap];

    /// The name in the tables, the JSON and the peer protocol.
    pub fn name(self) -> &'static str {
        match self {
            Setup::Freespace => "freespace",
            Setup::KnownMap => "known-map",
        }
    }

    /// The set-up of a name.
    pub fn from_name(s: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|k| k.name() == s)
    }
}

impl std::fmt::Display for Setup {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// The true map and the robot's initial knowledge for a set-up, start `s` and goal `g`.
pub(crate) fn worlds(
    case: &MapCase,
    setup: Setup,
    s: usize,
    g: usize,
    seed: u64,
) -> (CostMap, CostMap) {
    let map = &case.costs;
    let (w, h) = (map.width(), map.height());
    match setup {
        Setup::Freespace => {
            (map.clone(), CostMap::from_levels(w, h, vec![FREE; w * h], *map.table()))
        }
        Setup::KnownMap => {
            let mut truth = blobs(case, s, g, seed);
            if !astar(&truth, s, g).is_ok_and(|r| r.found.is_some()) {
                reopen(map, &mut truth, s, g);
            }
            (truth, map.clone())
        }
    }
}

/// Blobs that cut the start from the goal: the blob cells on the path that crosses the fewest of
/// them are cleared again (with, for its diagonal steps, the two side cells).
fn reopen(map: &CostMap, truth: &mut CostMap, s: usize, g: usize) {
    let (w, h) = (map.width(), map.height());
    let mut table = CostMap::default_table();
    table[1] = 1e3;
    let levels: Vec<u8> = (0..map.len())
        .map(|i| match (map.is_blocked(i), truth.is_blocked(i)) {
            (true, _) => LETHAL,
            (false, true) => 1,
            (false, false) => FREE,
        })
        .collect();
    let crossing = CostMap::from_levels(w, h, levels, table);
    if let Ok(AStarResult { found: Some((p, _)), .. }) = astar(&crossing, s, g) {
        for w2 in p.windows(2) {
            let ((ax, ay), (bx, by)) = (map.coords(w2[0]), map.coords(w2[1]));
            for c in [w2[0], w2[1], map.index(bx, ay), map.index(ax, by)] {
                truth.set_level(c, map.level(c));
            }
        }
    }
}

/// The true map of (b2): the map plus random-walk blobs over about [`BLOB_FRACTION`] of its free
/// cells, never on the start `s` or the goal `g`.
pub(crate) fn blobs(case: &MapCase, s: usize, g: usize, seed: u64) -> CostMap {
    let map = &case.costs;
    let (w, h) = (map.width(), map.height());
    let mut truth = map.clone();
    let free: Vec<usize> = (0..map.len()).filter(|&i| !map.is_blocked(i)).collect();
    let target = (free.len() as f64 * BLOB_FRACTION) as usize;
    let mut rng = Rng::new(seed ^ fxhash(&case.name) ^ 0xb10b);
    let mut added = 0;
    let mut guard = 0;
    while added < target && guard < 100 * target + 100 {
        guard += 1;
        // A blob: a random walk of 4..40 cells from a random free cell.
        let mut c = free[rng.below(free.len())];
        for _ in 0..4 + rng.below(37) {
            if c != s && c != g && !truth.is_blocked(c) {
                truth.set_level(c, LETHAL);
                added += 1;
            }
            let (x, y) = truth.coords(c);
            let (dx, dy) = [(1i64, 0i64), (-1, 0), (0, 1), (0, -1)][rng.below(4)];
            let (nx, ny) = (x as i64 + dx, y as i64 + dy);
            if nx >= 0 && ny >= 0 && (nx as usize) < w && (ny as usize) < h {
                c = truth.index(nx as usize, ny as usize);
            }
        }
    }
    truth
}
