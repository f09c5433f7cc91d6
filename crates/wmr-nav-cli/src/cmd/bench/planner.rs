//! `wmr-nav bench planner [--json]`: the planner benchmark, side by side with the baselines.
//!
//! (a) **First plan**: our D* Lite (construction + first `compute`) and our A*, each against
//! `pathfinding::directed::astar::astar` on the same grid and costs, over a seeded sample of
//! scenarios of every Moving AI map found (plus each map's longest scenario); all three costs
//! must agree (and match the `.scen` optimal length).
//!
//! (b) **Navigation with replanning**: the robot moves one cell at a time along its current path
//! and senses the true map within 10 cells (Euclidean). (b1) freespace assumption: it starts
//! knowing nothing (all free); (b2) it knows the map, and seeded random blobs of obstacles that are
//! not on it (about 5 % of the free cells, never on the start or the goal) are sensed. After every
//! sensed change, D* Lite replans incrementally (`update_cells`, `move_start`, `compute`) and A*
//! replans from scratch on the same knowledge; both must give the same cost. The external
//! incremental peer, `rust_robotics_planning::d_star_lite::DStarLite`, replays the same runs on the
//! small maps in a child process with a time budget.
//!
//! (c) **Memory**: all bytes allocated by D* Lite (its cost map included) during construction and
//! the first plan, at the peak, per cell, through the counting global allocator; ns per expansion.
//!
//! Exit 1 if any cost disagreement is found.

use super::super::scen::{data_dir, uniform_costs};
use crate::alloc_count;
use crate::common::GlobalArgs;
use anyhow::{bail, Context};
use serde_json::{json, Value};
use std::io::{BufRead, BufReader, Write};
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode, Stdio};
use std::time::{Duration, Instant};
use wmr_nav::cost::{CostMap, CostParams, FREE, LETHAL, SQRT2};
use wmr_nav::map::movingai::{self, Scenario};
use wmr_nav::map::MapParams;
use wmr_nav::plan::{astar, AStarResult, DStarLite};
use wmr_nav::rng::Rng;

/// Options of `wmr-nav bench planner`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Only the maps whose file name contains one of these (comma-separated).
    #[arg(long, value_delimiter = ',', value_name = "NAME,...")]
    pub maps: Vec<String>,
    /// Quick run: 3 sampled scenarios per map, one timing repetition, navigation runs on the small
    /// maps only.
    #[arg(long)]
    pub quick: bool,
    /// Scenarios sampled per map for the first-plan comparison (the longest is added).
    #[arg(long, default_value_t = 8, value_name = "N")]
    pub samples: usize,
    /// Timing repetitions of each first plan (the fastest is kept).
    #[arg(long, default_value_t = 3, value_name = "N")]
    pub reps: usize,
    /// Skip the navigation runs (b) and the external peer.
    #[arg(long)]
    pub first_plan_only: bool,
    /// Wall-clock budget of the external D* Lite peer per navigation run, seconds.
    #[arg(long, default_value_t = 30.0, value_name = "S")]
    pub peer_budget: f64,
    /// Internal: replay one navigation run with the external peer (child process).
    #[arg(long, hide = true, value_name = "SPEC")]
    pub peer_run: Option<String>,
}

/// Sensor range, cells.
const SENSE_RADIUS: i64 = 10;
/// Fraction of the free cells covered by unknown obstacles in (b2).
const BLOB_FRACTION: f64 = 0.05;
/// Side of the crop of the smallest map the external peer runs on (cells).
const PEER_CROP: usize = 24;
/// Maps on which navigation runs in a quick run (cells).
const QUICK_NAV_MAX_CELLS: usize = 70_000;
/// Navigation runs skip maps larger than this by default (cells): repeated A* on them is slow.
const NAV_MAX_CELLS: usize = 300_000;

/// f64 cost with the total order, for the `pathfinding` crate.
#[derive(Debug, Clone, Copy, PartialEq)]
struct OrdCost(f64);
impl Eq for OrdCost {}
impl PartialOrd for OrdCost {
    fn partial_cmp(&self, other: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for OrdCost {
    fn cmp(&self, other: &Self) -> std::cmp::Ordering {
        self.0.total_cmp(&other.0)
    }
}
impl std::ops::Add for OrdCost {
    type Output = Self;
    fn add(self, o: Self) -> Self {
        OrdCost(self.0 + o.0)
    }
}
impl pathfinding::num_traits::Zero for OrdCost {
    fn zero() -> Self {
        OrdCost(0.0)
    }
    fn is_zero(&self) -> bool {
        self.0 == 0.0
    }
}

/// The successors of `u` for `pathfinding`, computed as a user of the crate would: coordinates once,
/// bounds and corner checks inline, no allocation.
fn successors(costs: &CostMap, u: usize) -> impl Iterator<Item = (usize, OrdCost)> + '_ {
    let mut out = [(0usize, OrdCost(0.0)); 8];
    let mut n = 0;
    let lv = costs.levels();
    if lv[u] != LETHAL {
        let w = costs.width();
        let (c, r) = (u % w, u / w);
        let free = |i: usize| lv[i] != LETHAL;
        let fe = c + 1 < w && free(u + 1);
        let fw = c > 0 && free(u - 1);
        let fs = r + 1 < costs.height() && free(u + w);
        let fn_ = r > 0 && free(u - w);
        let cand = [
            (fe, u + 1, 1.0),
            (fs, u + w, 1.0),
            (fw, u.wrapping_sub(1), 1.0),
            (fn_, u.wrapping_sub(w), 1.0),
            (fe && fs, u + w + 1, SQRT2),
            (fw && fs, (u + w).wrapping_sub(1), SQRT2),
            (fw && fn_, u.wrapping_sub(w + 1), SQRT2),
            (fe && fn_, u.wrapping_sub(w).wrapping_add(1), SQRT2),
        ];
        for (ok, j, step) in cand {
            if ok && (step == 1.0 || free(j)) {
                out[n] = (j, OrdCost(step + costs.penalty(j)));
                n += 1;
            }
        }
    }
    out.into_iter().take(n)
}

/// `pathfinding`'s A*: cost and expansions (calls of the successor function).
fn pathfinding_astar(costs: &CostMap, s: usize, g: usize) -> (Option<f64>, u64) {
    let mut calls = 0u64;
    let r = pathfinding::directed::astar::astar(
        &s,
        |&u| {
            calls += 1;
            successors(costs, u)
        },
        |&u| OrdCost(costs.octile(u, g)),
        |&u| u == g,
    );
    (r.map(|(_, c)| c.0), calls)
}

fn same_cost(a: Option<f64>, b: Option<f64>) -> bool {
    match (a, b) {
        (None, None) => true,
        (Some(x), Some(y)) => (x - y).abs() <= 1e-9 * x.abs().max(1.0),
        _ => false,
    }
}

/// A Moving AI map and its scenarios.
struct MapCase {
    name: String,
    path: PathBuf,
    costs: CostMap,
    scens: Vec<Scenario>,
}

fn load_cases(dir: &Path, filter: &[String]) -> anyhow::Result<Vec<MapCase>> {
    let mut scen_files: Vec<PathBuf> = std::fs::read_dir(dir)
        .with_context(|| format!("cannot list {}", dir.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "scen"))
        .collect();
    scen_files.sort();
    let mut out = Vec::new();
    for sf in scen_files {
        let scens = movingai::load_scen(&sf)?;
        let Some(first) = scens.first() else { continue };
        let map_path = dir.join(first.map_basename());
        let name = first.map_basename().trim_end_matches(".map").to_string();
        if !filter.is_empty() && !filter.iter().any(|f| name.contains(f.as_str())) {
            continue;
        }
        if !map_path.is_file() {
            eprintln!("skipping {}: map {} not found", sf.display(), map_path.display());
            continue;
        }
        let grid = movingai::load_map(&map_path)?;
        super::super::scen::check_scenarios(&grid, &scens)?;
        out.push(MapCase { name, path: map_path, costs: uniform_costs(&grid), scens });
    }
    out.sort_by_key(|c| c.costs.len());
    Ok(out)
}

/// The seeded sample of scenario indices (with a path), plus the longest.
fn sample(case: &MapCase, k: usize, seed: u64) -> (Vec<usize>, usize) {
    let with_path: Vec<usize> =
        (0..case.scens.len()).filter(|&i| case.scens[i].optimal >= 0.0).collect();
    let longest = *with_path
        .iter()
        .max_by(|&&a, &&b| case.scens[a].optimal.total_cmp(&case.scens[b].optimal))
        .unwrap_or(&0);
    let mut rng = Rng::new(seed ^ fxhash(&case.name));
    let mut picked: Vec<usize> = Vec::new();
    while picked.len() < k.min(with_path.len()) {
        let i = with_path[rng.below(with_path.len())];
        if !picked.contains(&i) && i != longest {
            picked.push(i);
        }
        if picked.len() + 1 >= with_path.len() {
            break;
        }
    }
    picked.push(longest);
    (picked, longest)
}

fn fxhash(s: &str) -> u64 {
    s.bytes().fold(0xcbf2_9ce4_8422_2325u64, |h, b| (h ^ b as u64).wrapping_mul(0x1000_0000_01b3))
}

#[derive(Debug, Default, Clone)]
struct FirstPlan {
    dstar_s: f64,
    dstar_compute_s: f64,
    astar_s: f64,
    pf_s: f64,
    dstar_exp: u64,
    astar_exp: u64,
    pf_exp: u64,
    disagreements: usize,
    mismatched_optimal: usize,
    longest: Value,
    bytes_per_cell: f64,
}

fn time_min<T>(reps: usize, mut f: impl FnMut() -> T) -> (T, f64) {
    let mut best = f64::INFINITY;
    let mut out = None;
    for _ in 0..reps.max(1) {
        let t = Instant::now();
        let r = f();
        best = best.min(t.elapsed().as_secs_f64());
        out = Some(r);
    }
    (out.expect("at least one repetition"), best)
}

fn first_plan(case: &MapCase, picks: &[usize], longest: usize, reps: usize) -> FirstPlan {
    let mut fp = FirstPlan::default();
    let costs = &case.costs;
    for &i in picks {
        let sc = &case.scens[i];
        let (s, g) = (costs.index(sc.start.0, sc.start.1), costs.index(sc.goal.0, sc.goal.1));
        // D* Lite: construction (the cost map is moved in; cloned outside the timing) + compute.
        let mut clones: Vec<CostMap> = (0..reps.max(1)).map(|_| costs.clone()).collect();
        let ((d_cost, d_exp, d_compute), d_t) = time_min(reps, || {
            let mut p = DStarLite::new(clones.pop().expect("one clone per rep"), s, g)
                .expect("scenario on the map");
            let found = p.compute();
            (found.then(|| p.cost()), p.stats().expansions, p.stats().last_compute)
        });
        fp.dstar_compute_s += d_compute.as_secs_f64();
        let (a, a_t) = time_min(reps, || astar(costs, s, g).expect("scenario on the map"));
        let ((p_cost, p_exp), p_t) = time_min(reps, || pathfinding_astar(costs, s, g));
        let a_cost = a.found.as_ref().map(|(_, c)| *c);
        if !same_cost(d_cost, a_cost) || !same_cost(d_cost, p_cost) {
            fp.disagreements += 1;
            eprintln!(
                "  COST DISAGREEMENT {} line {}: D* Lite {d_cost:?}, A* {a_cost:?}, pathfinding {p_cost:?}",
                case.name, sc.line
            );
        }
        if !super::super::scen::matches(sc.optimal, d_cost) {
            fp.mismatched_optimal += 1;
        }
        fp.dstar_s += d_t;
        fp.astar_s += a_t;
        fp.pf_s += p_t;
        fp.dstar_exp += d_exp;
        fp.astar_exp += a.expansions;
        fp.pf_exp += p_exp;
        if i == longest {
            fp.longest = json!({
                "line": sc.line, "optimal": sc.optimal,
                "dstar_ms": d_t * 1e3, "astar_ms": a_t * 1e3, "pathfinding_ms": p_t * 1e3,
                "dstar_expansions": d_exp, "astar_expansions": a.expansions,
                "pathfinding_expansions": p_exp,
            });
            // (c) memory, on the longest scenario.
            let c = costs.clone();
            let base = alloc_count::reset_peak();
            let held = {
                let mut p = DStarLite::new(c, s, g).expect("scenario on the map");
                p.compute();
                std::hint::black_box(p.memory_bytes())
            };
            let _ = held;
            let peak = alloc_count::peak_bytes().saturating_sub(base);
            // The clone above was made before the baseline: add the cost map it carries.
            let total = peak + costs.heap_bytes();
            fp.bytes_per_cell = total as f64 / costs.len() as f64;
        }
    }
    fp
}

/// Which navigation set-up.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Setup {
    /// (b1) starts knowing nothing.
    Freespace,
    /// (b2) knows the map; unknown obstacles in blobs.
    KnownMap,
}

impl Setup {
    fn name(self) -> &'static str {
        match self {
            Setup::Freespace => "freespace",
            Setup::KnownMap => "known-map",
        }
    }
}

/// A replan event: the robot's cell and the cells newly found blocked there.
#[derive(Debug, Clone)]
struct Event {
    robot: usize,
    blocked: Vec<usize>,
}

#[derive(Debug, Default, Clone)]
struct NavResult {
    steps: usize,
    replans: usize,
    reached: bool,
    dstar_s: f64,
    astar_s: f64,
    dstar_exp: u64,
    astar_exp: u64,
    disagreements: usize,
    events: Vec<Event>,
    costs: Vec<Option<f64>>,
}

/// The true map and the robot's initial knowledge for a set-up.
fn worlds(case: &MapCase, setup: Setup, s: usize, g: usize, seed: u64) -> (CostMap, CostMap) {
    let map = &case.costs;
    let (w, h) = (map.width(), map.height());
    match setup {
        Setup::Freespace => {
            (map.clone(), CostMap::from_levels(w, h, vec![FREE; w * h], *map.table()))
        }
        Setup::KnownMap => {
            // Seeded blobs; if they cut the start from the goal, the blob cells on the path that
            // crosses the fewest of them are cleared again.
            let mut truth = blobs(case, s, g, seed);
            if !astar(&truth, s, g).is_ok_and(|r| r.found.is_some()) {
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
                    // The path's cells and, for its diagonal steps, the two side cells.
                    for w2 in p.windows(2) {
                        let ((ax, ay), (bx, by)) = (map.coords(w2[0]), map.coords(w2[1]));
                        for c in [w2[0], w2[1], map.index(bx, ay), map.index(ax, by)] {
                            truth.set_level(c, map.level(c));
                        }
                    }
                }
            }
            (truth, map.clone())
        }
    }
}

/// The true map of (b2): the map plus random-walk blobs over about 5 % of its free cells.
fn blobs(case: &MapCase, s: usize, g: usize, seed: u64) -> CostMap {
    let map = &case.costs;
    let (w, h) = (map.width(), map.height());
    {
        {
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
    }
}

fn sense(truth: &CostMap, known: &CostMap, robot: usize, offsets: &[(i64, i64)]) -> Vec<usize> {
    let (x, y) = truth.coords(robot);
    let (w, h) = (truth.width() as i64, truth.height() as i64);
    let mut out = Vec::new();
    for &(dx, dy) in offsets {
        let (nx, ny) = (x as i64 + dx, y as i64 + dy);
        if nx >= 0 && ny >= 0 && nx < w && ny < h {
            let i = truth.index(nx as usize, ny as usize);
            if truth.level(i) != known.level(i) {
                out.push(i);
            }
        }
    }
    out
}

fn sense_offsets() -> Vec<(i64, i64)> {
    let r = SENSE_RADIUS;
    let mut v = Vec::new();
    for dy in -r..=r {
        for dx in -r..=r {
            if dx * dx + dy * dy <= r * r {
                v.push((dx, dy));
            }
        }
    }
    v
}

/// One navigation run: D* Lite drives, A* replans from scratch on the same knowledge.
fn navigate(truth: &CostMap, known: CostMap, s: usize, g: usize, with_astar: bool) -> NavResult {
    let offsets = sense_offsets();
    let mut res = NavResult::default();
    let mut planner = DStarLite::new(known, s, g).expect("scenario on the map");
    let mut robot = s;
    let limit = 20 * truth.len() + 100;
    let mut path: Vec<usize> = Vec::new();
    let mut at = 0usize;
    loop {
        let blocked = sense(truth, planner.costs(), robot, &offsets);
        let first = res.events.is_empty();
        if first || !blocked.is_empty() {
            let changes: Vec<(usize, u8)> = blocked.iter().map(|&i| (i, truth.level(i))).collect();
            let before = *planner.stats();
            let t = Instant::now();
            planner.move_start(robot).expect("on the map");
            planner.update_cells(&changes).expect("on the map");
            let found = planner.compute();
            res.dstar_s += t.elapsed().as_secs_f64();
            res.dstar_exp += planner.stats().expansions - before.expansions;
            res.replans += 1;
            let d_cost = found.then(|| planner.cost());
            if with_astar {
                let t = Instant::now();
                let a = astar(planner.costs(), robot, g).expect("on the map");
                res.astar_s += t.elapsed().as_secs_f64();
                res.astar_exp += a.expansions;
                if !same_cost(d_cost, a.found.as_ref().map(|(_, c)| *c)) {
                    res.disagreements += 1;
                }
            }
            res.costs.push(d_cost);
            res.events.push(Event {
                robot,
                blocked: changes.iter().filter(|c| c.1 == LETHAL).map(|c| c.0).collect(),
            });
            match planner.path() {
                Some(p) => {
                    path = p;
                    at = 0;
                }
                None => break,
            }
        }
        if robot == g || res.steps >= limit {
            break;
        }
        at += 1;
        robot = path[at];
        res.steps += 1;
    }
    res.reached = robot == g;
    res
}

#[derive(Debug, Default, Clone)]
struct PeerResult {
    events_done: usize,
    events_total: usize,
    seconds: f64,
    finished: bool,
    cost_above_ours: usize,
    no_path: usize,
    first_plan_s: Option<f64>,
}

/// Runs the external peer in a child process on the run `spec` = "map-path|setup|scenario-line|seed"
/// and collects its per-event lines until it ends or the budget runs out (then it is killed:
/// the peer's path extraction has no loop guard and can cycle between two cells forever).
fn run_peer(spec: &str, ours: &[Option<f64>], budget: f64) -> anyhow::Result<PeerResult> {
    let exe = std::env::current_exe().context("cannot find the wmr-nav executable")?;
    let mut child = Command::new(exe)
        .args(["bench", "planner", "--peer-run", spec])
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .context("cannot start the peer child process")?;
    let stdout = child.stdout.take().context("no pipe")?;
    let (tx, rx) = std::sync::mpsc::channel::<String>();
    std::thread::spawn(move || {
        for line in BufReader::new(stdout).lines().map_while(Result::ok) {
            if tx.send(line).is_err() {
                break;
            }
        }
    });
    let deadline = Instant::now() + Duration::from_secs_f64(budget);
    let mut r = PeerResult { events_total: ours.len(), ..Default::default() };
    loop {
        let left = deadline.saturating_duration_since(Instant::now());
        match rx.recv_timeout(left) {
            Ok(line) => {
                let v: Value = serde_json::from_str(&line).unwrap_or(Value::Null);
                if v.get("done").is_some() {
                    r.finished = true;
                    break;
                }
                let i = v["i"].as_u64().unwrap_or(0) as usize;
                let dt = v["s"].as_f64().unwrap_or(0.0);
                r.seconds += dt;
                if i == 0 {
                    r.first_plan_s = Some(dt);
                }
                r.events_done = i + 1;
                match (v["cost"].as_f64(), ours.get(i).copied().flatten()) {
                    (Some(c), Some(o)) if c > o + 1e-9 * o.max(1.0) => r.cost_above_ours += 1,
                    (None, Some(_)) => r.no_path += 1,
                    _ => {}
                }
            }
            Err(std::sync::mpsc::RecvTimeoutError::Timeout) => break,
            Err(std::sync::mpsc::RecvTimeoutError::Disconnected) => break,
        }
    }
    let _ = child.kill();
    let _ = child.wait();
    Ok(r)
}

fn parse_spec(spec: &str) -> anyhow::Result<(PathBuf, Setup, usize, u64)> {
    let parts: Vec<&str> = spec.split('|').collect();
    if parts.len() != 4 {
        bail!("bad --peer-run spec `{spec}`");
    }
    let setup = match parts[1] {
        "freespace" => Setup::Freespace,
        "known-map" => Setup::KnownMap,
        s => bail!("bad set-up `{s}`"),
    };
    Ok((PathBuf::from(parts[0]), setup, parts[2].parse()?, parts[3].parse()?))
}

/// The centre `n x n` of a map, as a map of its own with one scenario: from the free cell nearest
/// its top-left corner to the reachable cell farthest from it (the external peer is quadratic in
/// the number of cells, so it only runs on such a crop).
fn crop_case(case: &MapCase, n: usize) -> Option<(MapCase, usize, usize)> {
    let m = &case.costs;
    let (w, h) = (n.min(m.width()), n.min(m.height()));
    let (x0, y0) = ((m.width() - w) / 2, (m.height() - h) / 2);
    let levels: Vec<u8> = (0..w * h).map(|i| m.level(m.index(x0 + i % w, y0 + i / w))).collect();
    let costs = CostMap::from_levels(w, h, levels, *m.table());
    let s = (0..w * h).filter(|&i| !costs.is_blocked(i)).min_by_key(|&i| (i % w) + (i / w))?;
    let g = (0..w * h)
        .filter_map(|i| astar(&costs, s, i).ok()?.found.map(|(_, c)| (i, c)))
        .max_by(|a, b| a.1.total_cmp(&b.1))?
        .0;
    let name = format!("{}-centre{n}", case.name);
    Some((MapCase { name, path: case.path.clone(), costs, scens: Vec::new() }, s, g))
}

/// The child side of [`run_peer`]: rebuilds the run (deterministic), replays it with the peer and
/// prints one JSON line per replan event.
fn peer_child(spec: &str) -> anyhow::Result<ExitCode> {
    let (map_path, setup, crop, seed) = parse_spec(spec)?;
    let dir = map_path.parent().context("map path")?;
    let name = map_path.file_name().context("map name")?.to_string_lossy().into_owned();
    let cases = load_cases(dir, &[name.trim_end_matches(".map").to_string()])?;
    let full = cases.into_iter().find(|c| c.path == map_path).context("map not found")?;
    let (case, s, g) = crop_case(&full, crop).context("no free cell in the crop")?;
    let costs = &case.costs;
    let (truth, known) = worlds(&case, setup, s, g, seed);
    let run = navigate(&truth, known.clone(), s, g, false);
    // The peer: obstacles given as coordinates; a wall around the map fixes its extent.
    let (w, h) = (costs.width() as i32, costs.height() as i32);
    let (mut ox, mut oy) = (Vec::new(), Vec::new());
    for x in -1..=w {
        for y in [-1, h] {
            ox.push(x);
            oy.push(y);
        }
    }
    for y in 0..h {
        for x in [-1, w] {
            ox.push(x);
            oy.push(y);
        }
    }
    for i in (0..known.len()).filter(|&i| known.is_blocked(i)) {
        let (x, y) = known.coords(i);
        ox.push(x as i32);
        oy.push(y as i32);
    }
    let mut peer = rust_robotics_planning::d_star_lite::DStarLite::new(&ox, &oy);
    let (gx, gy) = known.coords(g);
    let out = std::io::stdout();
    for (i, ev) in run.events.iter().enumerate() {
        let t = Instant::now();
        for &b in &ev.blocked {
            let (x, y) = known.coords(b);
            peer.add_obstacle(x as i32, y as i32);
        }
        let (rx, ry) = known.coords(ev.robot);
        let p = peer.plan_xy(rx as i32, ry as i32, gx as i32, gy as i32);
        let dt = t.elapsed().as_secs_f64();
        let cost = p.map(|p| {
            p.windows(2)
                .map(|w| (((w[0].0 - w[1].0).pow(2) + (w[0].1 - w[1].1).pow(2)) as f64).sqrt())
                .sum::<f64>()
        });
        let mut o = out.lock();
        writeln!(o, "{}", json!({ "i": i, "s": dt, "cost": cost }))?;
        o.flush()?;
    }
    println!("{}", json!({ "done": true }));
    Ok(ExitCode::SUCCESS)
}

/// A map without scenarios (a ROS map or the built-in floor) with band costs: seeded random pairs
/// of free cells joined by a path, their "optimal" lengths from our A*.
fn building_case(spec: &str, name: &str, pairs: usize, seed: u64) -> anyhow::Result<MapCase> {
    let params = MapParams::default();
    let grid = wmr_nav::map::load(spec, &params).with_context(|| format!("cannot load {spec}"))?;
    let layer = wmr_nav::cost::build(&grid, &CostParams::default(), params.unknown_blocked)
        .with_context(|| format!("cannot build the band cost layer of {spec}"))?;
    let costs = layer.costmap().clone();
    let free: Vec<usize> = (0..costs.len()).filter(|&i| !costs.is_blocked(i)).collect();
    let mut rng = Rng::new(seed ^ fxhash(name));
    let mut scens = Vec::new();
    let mut tries = 0;
    while scens.len() < pairs + 1 && tries < 50 * (pairs + 1) && !free.is_empty() {
        tries += 1;
        let (s, g) = (free[rng.below(free.len())], free[rng.below(free.len())]);
        if let Some((_, c)) = astar(&costs, s, g).ok().and_then(|r| r.found) {
            scens.push(Scenario {
                line: scens.len() + 1,
                bucket: 0,
                map_name: name.to_string(),
                width: costs.width(),
                height: costs.height(),
                start: costs.coords(s),
                goal: costs.coords(g),
                optimal: c,
                optimal_decimals: 16,
            });
        }
    }
    Ok(MapCase { name: name.to_string(), path: PathBuf::from(spec), costs, scens })
}

fn median(mut v: Vec<f64>) -> f64 {
    v.retain(|x| x.is_finite());
    if v.is_empty() {
        return f64::NAN;
    }
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

fn ratio(a: f64, b: f64) -> f64 {
    if b > 0.0 {
        a / b
    } else {
        f64::NAN
    }
}

fn js(x: f64) -> Value {
    if x.is_finite() {
        json!(x)
    } else {
        Value::Null
    }
}

/// Runs the benchmark.
pub fn run(g: &GlobalArgs, a: Args) -> anyhow::Result<ExitCode> {
    if let Some(spec) = &a.peer_run {
        return peer_child(spec);
    }
    let seed = g.seed.unwrap_or(1);
    let dir = data_dir()
        .map(|d| d.join("movingai"))
        .filter(|d| d.is_dir())
        .context("no Moving AI data: set WMR_NAV_DATA to the folder holding movingai/")?;
    eprintln!("bench planner: data in {}", dir.display());
    let movingai_cases = load_cases(&dir, &a.maps)?;
    let peer_case = movingai_cases.first().and_then(|c| crop_case(c, PEER_CROP));
    let mut cases = movingai_cases;
    // A real building map and the built-in floor, with the paper's band costs.
    let ros = dir.parent().map(|d| d.join("ros-maps/willow-2010-02-18-0.10.yaml"));
    let mut specs = vec![("builtin:floor".to_string(), "floor-band".to_string())];
    if let Some(r) = ros.filter(|r| r.is_file()) {
        specs.push((r.display().to_string(), "willow-0.10-band".to_string()));
    }
    for (spec, name) in specs {
        if !a.maps.is_empty() && !a.maps.iter().any(|f| name.contains(f.as_str())) {
            continue;
        }
        cases.push(building_case(&spec, &name, a.samples.max(3), seed)?);
    }
    cases.sort_by_key(|c| c.costs.len());
    if cases.is_empty() {
        bail!("no map selected in {}", dir.display());
    }
    let (samples, reps) = if a.quick { (3, 1) } else { (a.samples, a.reps) };
    let mut rows = Vec::new();
    let mut disagreements = 0usize;
    let (mut d_ratios, mut a_ratios) = (Vec::new(), Vec::new());
    let (mut d_s_all, mut d_exp_all) = (0.0f64, 0u64);
    let mut bytes_max = 0.0f64;
    let mut nav_tot = [(0.0f64, 0.0f64, 0u64, 0u64); 2];
    let mut berlin_longest_ms = None;
    let mut table = Vec::new();
    if !g.json {
        println!(
            "first plan: D* Lite (new + compute), our A*, pathfinding::astar; sums over the sampled scenarios (best of {reps})\n\
             navigation: replans, D* Lite / repeated A* time and expansions, goal reached\n"
        );
        println!(
            "{:<34} {:>8} {:>9} {:>9} {:>9} {:>6} {:>6} {:>6} | {:^23} | {:^23}",
            "map",
            "cells",
            "D*L ms",
            "A* ms",
            "pf ms",
            "D*/pf",
            "A*/pf",
            "B/cell",
            "freespace (b1)",
            "known map (b2)"
        );
    }
    for case in &cases {
        let (picks, longest) = sample(case, samples, seed);
        eprintln!(
            "[{}] {} cells: first plans of {} scenarios",
            case.name,
            case.costs.len(),
            picks.len()
        );
        let fp = first_plan(case, &picks, longest, reps);
        disagreements += fp.disagreements + fp.mismatched_optimal;
        let dr = ratio(fp.dstar_s, fp.pf_s);
        let ar = ratio(fp.astar_s, fp.pf_s);
        d_ratios.push(dr);
        a_ratios.push(ar);
        d_s_all += fp.dstar_compute_s;
        d_exp_all += fp.dstar_exp;
        bytes_max = fp.bytes_per_cell; // cases are sorted by size: the largest map's value
        if case.name == "Berlin_0_1024" {
            berlin_longest_ms = fp.longest["dstar_ms"].as_f64();
        }
        let mut row = json!({
            "map": case.name, "width": case.costs.width(), "height": case.costs.height(),
            "cells": case.costs.len(), "first_plan_scenarios": picks.len(),
            "dstar_ms": fp.dstar_s * 1e3, "astar_ms": fp.astar_s * 1e3, "pathfinding_ms": fp.pf_s * 1e3,
            "dstar_expansions": fp.dstar_exp, "astar_expansions": fp.astar_exp,
            "pathfinding_expansions": fp.pf_exp,
            "first_plan_ratio_vs_pathfinding": js(dr), "astar_ratio_vs_pathfinding": js(ar),
            "cost_disagreements": fp.disagreements, "optimal_mismatches": fp.mismatched_optimal,
            "bytes_per_cell": fp.bytes_per_cell, "longest": fp.longest,
        });
        let mut line = format!(
            "{:<34} {:>8} {:>9.1} {:>9.1} {:>9.1} {:>6.2} {:>6.2} {:>6.1}",
            case.name,
            case.costs.len(),
            fp.dstar_s * 1e3,
            fp.astar_s * 1e3,
            fp.pf_s * 1e3,
            dr,
            ar,
            fp.bytes_per_cell
        );
        // (b) navigation runs.
        let nav_ok = if a.first_plan_only {
            false
        } else if a.quick {
            case.costs.len() <= QUICK_NAV_MAX_CELLS
        } else {
            case.costs.len() <= NAV_MAX_CELLS || !a.maps.is_empty()
        };
        for (k, setup) in [Setup::Freespace, Setup::KnownMap].into_iter().enumerate() {
            if !nav_ok {
                line.push_str(&format!(" {:>23}", "-"));
                continue;
            }
            let sc = &case.scens[longest];
            let costs = &case.costs;
            let (s, gl) = (costs.index(sc.start.0, sc.start.1), costs.index(sc.goal.0, sc.goal.1));
            eprintln!("[{}] navigation ({}) on scenario line {}", case.name, setup.name(), sc.line);
            let (truth, known) = worlds(case, setup, s, gl, seed);
            let r = navigate(&truth, known, s, gl, true);
            disagreements += r.disagreements;
            nav_tot[k].0 += r.dstar_s;
            nav_tot[k].1 += r.astar_s;
            nav_tot[k].2 += r.dstar_exp;
            nav_tot[k].3 += r.astar_exp;
            let tr = ratio(r.dstar_s, r.astar_s);
            let er = ratio(r.dstar_exp as f64, r.astar_exp as f64);
            line.push_str(&format!(
                " {:>5} {:>5.3} {:>5.3} {:>5}",
                r.replans,
                tr,
                er,
                if r.reached { "yes" } else { "no" }
            ));
            let nav = json!({
                "scenario_line": sc.line, "steps": r.steps, "replans": r.replans, "reached_goal": r.reached,
                "dstar_ms": r.dstar_s * 1e3, "astar_ms": r.astar_s * 1e3,
                "dstar_expansions": r.dstar_exp, "astar_expansions": r.astar_exp,
                "time_ratio": js(tr), "expansion_ratio": js(er), "cost_disagreements": r.disagreements,
            });
            row[match setup {
                Setup::Freespace => "navigation_freespace",
                Setup::KnownMap => "navigation_known_map",
            }] = nav;
        }
        if !g.json {
            println!("{line}");
        }
        rows.push(row);
    }
    // The external incremental peer, on the centre of the smallest map.
    let mut peer_rows = Vec::new();
    if !a.first_plan_only && a.peer_budget > 0.0 {
        if let Some((case, s, gl)) = peer_case {
            for setup in [Setup::Freespace, Setup::KnownMap] {
                eprintln!(
                    "[{}] external peer ({}), budget {} s",
                    case.name,
                    setup.name(),
                    a.peer_budget
                );
                let (truth, known) = worlds(&case, setup, s, gl, seed);
                let r = navigate(&truth, known, s, gl, true);
                disagreements += r.disagreements;
                let spec =
                    format!("{}|{}|{}|{}", case.path.display(), setup.name(), PEER_CROP, seed);
                match run_peer(&spec, &r.costs, a.peer_budget) {
                    Ok(p) => {
                        peer_rows.push(json!({
                            "map": case.name, "setup": setup.name(), "cells": case.costs.len(),
                            "crate": "rust_robotics_planning 0.1 d_star_lite::DStarLite",
                            "replans": r.replans, "dstar_ms": r.dstar_s * 1e3, "astar_ms": r.astar_s * 1e3,
                            "peer_replans_done": p.events_done, "peer_finished": p.finished,
                            "peer_ms": p.seconds * 1e3,
                            "peer_first_plan_ms": p.first_plan_s.map(|x| x * 1e3),
                            "peer_time_ratio_vs_ours": js(ratio(p.seconds, r.dstar_s)),
                            "peer_replans_cost_above_ours": p.cost_above_ours,
                            "peer_replans_no_path": p.no_path,
                        }));
                        table.push(format!(
                            "  {} ({}, {} cells): ours {} replans in {:.2} ms (A* {:.2} ms); peer {}/{} in {:.1} ms (first plan {}; {}); peer cost above ours (despite corner cutting) in {}, no path in {}",
                            case.name, setup.name(), case.costs.len(), r.replans, r.dstar_s * 1e3, r.astar_s * 1e3,
                            p.events_done, p.events_total, p.seconds * 1e3,
                            p.first_plan_s.map_or("not finished".into(), |x| format!("{:.1} ms", x * 1e3)),
                            if p.finished { "finished" } else { "stopped: budget, or stuck cycling in its path extraction" },
                            p.cost_above_ours, p.no_path
                        ));
                    }
                    Err(e) => eprintln!("  peer failed: {e:#}"),
                }
            }
        }
    }
    let out = json!({
        "peer": peer_rows,
        "first_plan_ratio_vs_pathfinding": js(median(d_ratios)),
        "astar_ratio_vs_pathfinding": js(median(a_ratios)),
        "replan_time_ratio_vs_repeated_astar": js(ratio(nav_tot[0].0, nav_tot[0].1)),
        "replan_expansion_ratio_vs_repeated_astar": js(ratio(nav_tot[0].2 as f64, nav_tot[0].3 as f64)),
        "replan_time_ratio_vs_repeated_astar_known_map": js(ratio(nav_tot[1].0, nav_tot[1].1)),
        "replan_expansion_ratio_vs_repeated_astar_known_map": js(ratio(nav_tot[1].2 as f64, nav_tot[1].3 as f64)),
        "ns_per_expansion": js(d_s_all * 1e9 / d_exp_all.max(1) as f64),
        "bytes_per_cell": bytes_max,
        "bytes_per_cell_map": cases.last().map(|c| c.name.clone()),
        "berlin_0_1024_longest_ms": berlin_longest_ms,
        "cost_disagreements": disagreements,
        "maps": rows,
    });
    if g.json {
        println!("{out}");
    } else {
        if !table.is_empty() {
            println!("\nexternal incremental peer, same runs (navigation b1/b2):");
        }
        for t in &table {
            println!("{t}");
        }
        println!(
            "\nfirst plan, median over maps: D* Lite / pathfinding {:.3}, our A* / pathfinding {:.3}",
            out["first_plan_ratio_vs_pathfinding"].as_f64().unwrap_or(f64::NAN),
            out["astar_ratio_vs_pathfinding"].as_f64().unwrap_or(f64::NAN)
        );
        println!(
            "replanning, whole runs summed: freespace time {:.4} expansions {:.4}; known map time {:.4} expansions {:.4} (D* Lite / repeated A*)",
            out["replan_time_ratio_vs_repeated_astar"].as_f64().unwrap_or(f64::NAN),
            out["replan_expansion_ratio_vs_repeated_astar"].as_f64().unwrap_or(f64::NAN),
            out["replan_time_ratio_vs_repeated_astar_known_map"].as_f64().unwrap_or(f64::NAN),
            out["replan_expansion_ratio_vs_repeated_astar_known_map"].as_f64().unwrap_or(f64::NAN)
        );
        println!(
            "D* Lite: {:.1} ns per expansion (first plans, compute only), {:.2} bytes per cell on the largest map (peak of all allocations, cost map included)",
            out["ns_per_expansion"].as_f64().unwrap_or(f64::NAN),
            bytes_max
        );
        if let Some(ms) = berlin_longest_ms {
            println!("longest scenario of Berlin_0_1024: {ms:.1} ms");
        }
        println!(
            "peer notes: rust_robotics_planning's D* Lite allows corner cutting, costs Euclidean steps, has no km/move_start,\n\
             \x20 rebuilds its open list on every vertex update and runs each search until its open list is empty; it is run\n\
             \x20 in a child process on the centre {PEER_CROP} x {PEER_CROP} cells of the smallest map and killed at the budget."
        );
        println!("cost disagreements: {disagreements}");
    }
    Ok(if disagreements == 0 { ExitCode::SUCCESS } else { ExitCode::from(1) })
}
