//! `wmr-nav bench tracking`: every controller x scenario x trajectory with the same seed, the
//! kinematic gain sweep, the cost of one TSK step and the simulation speed.

use crate::cmd::track::load_track_config;
use crate::common::GlobalArgs;
use rayon::prelude::*;
use serde_json::{json, Value};
use std::hint::black_box;
use std::process::ExitCode;
use std::time::Instant;
use wmr_nav::control::{ControlInput, ControllerKind, DynamicController, KinematicGains, Tsk};
use wmr_nav::metrics::Metrics;
use wmr_nav::sim::{Scenario, TrackConfig};
use wmr_nav::traj::{Figure8, Trajectory};

/// Options of `wmr-nav bench tracking`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Skip the kinematic gain sweep.
    #[arg(long)]
    pub no_sweep: bool,
}

const TRAJECTORIES: [&str; 3] = ["figure8", "figure8-fast", "figure8-fast-raw"];

fn traj(name: &str) -> Figure8 {
    Figure8::named(name).unwrap_or_else(Figure8::paper)
}

struct Row {
    trajectory: &'static str,
    scenario: Scenario,
    controller: ControllerKind,
    m: Metrics,
}

fn rows(cfg: &TrackConfig) -> anyhow::Result<Vec<Row>> {
    let jobs: Vec<_> = TRAJECTORIES
        .iter()
        .flat_map(|&t| {
            Scenario::ALL
                .into_iter()
                .flat_map(move |s| ControllerKind::ALL.into_iter().map(move |c| (t, s, c)))
        })
        .collect();
    jobs.into_par_iter()
        .map(|(t, s, c)| {
            let log = wmr_nav::sim::run(&traj(t), t, c, s, cfg)?;
            Ok(Row { trajectory: t, scenario: s, controller: c, m: Metrics::of(&log) })
        })
        .collect()
}

/// The largest RMS tracking error a navigation mission may have for a gain set to be admissible,
/// m: twice the 2-2.5 cm every controller achieves on every map with well-behaved gains. A set
/// near the edge of stability still reaches some goals while oscillating (a1 = 4 tracks
/// basement_hallways at 7.5 cm RMS, where a1 = 3 gives 2.5 cm); such gains leave no margin for
/// anything the simulation does not model.
const MISSION_RMS_MAX_M: f64 = 0.05;

/// Whether Example 2 succeeds with a gain set: every mission of `bench navigation` reaches its
/// goal without a collision, tracked within [`MISSION_RMS_MAX_M`], with each of the three
/// controllers (the set is shared by all three, so it must be usable by all three; the
/// kinematic-only runs go first, and the ranking among usable sets is the kinematic-only RMS).
#[derive(Debug, Clone, PartialEq)]
enum MissionCheck {
    /// Not run: a better admissible set was found first.
    NotRun,
    Passed,
    /// Failed on this map, with this controller.
    Failed(String),
}

struct SweepPoint {
    gains: [f64; 3],
    nominal: f64,
    mismatch: f64,
    payload: f64,
    offset_final: f64,
    /// a1 T <= [`MAX_A1_T`] for the controller period T.
    well_sampled: bool,
    mission: MissionCheck,
}

/// The largest a1 T (T: the controller period) a gain set may have. With perfect velocity
/// tracking the sampled longitudinal loop is e1(k+1) = (1 - a1 T) e1(k): a1 T = 1 is deadbeat and
/// anything near it rings with the robot's 0.25 s velocity lag and amplifies encoder noise
/// (a1 = 10 at 10 Hz multiplies the chattering of V_d under `noise` by 3 to 10 and saturates the
/// command on most samples). 0.5 puts the loop's pole at 0.5, the usual margin for a sampled design.
const MAX_A1_T: f64 = 0.5;

impl SweepPoint {
    fn worst(&self) -> f64 {
        self.nominal.max(self.mismatch).max(self.payload)
    }
    fn converges(&self) -> bool {
        self.offset_final < 5e-3
    }
    fn admissible(&self) -> bool {
        self.converges() && self.well_sampled && self.mission == MissionCheck::Passed
    }
    fn note(&self) -> String {
        let mut n = Vec::new();
        if !self.converges() {
            n.push("offset does not converge".to_string());
        }
        if !self.well_sampled {
            n.push(format!("a1 T > {MAX_A1_T}"));
        }
        match &self.mission {
            MissionCheck::Failed(map) => n.push(format!("Example 2 fails on {map}")),
            MissionCheck::NotRun if self.converges() && self.well_sampled => {
                n.push("missions not run".into());
            }
            _ => {}
        }
        if n.is_empty() {
            String::new()
        } else {
            format!("  ({})", n.join("; "))
        }
    }
}

/// The kinematic-only sweep on figure8-fast: RMS position error under nominal, mismatch and
/// payload, and the final error from the offset start, for every gain set; then, best first
/// among the sets that converge from the offset and keep a1 T <= [`MAX_A1_T`], the navigation
/// missions of `bench navigation` (0.3 m/s, the built-in floor and the real maps of the data
/// folder) with the gains and each controller, until a set passes them all: the best admissible
/// set.
fn sweep(g: &GlobalArgs, cfg: &TrackConfig) -> anyhow::Result<Vec<SweepPoint>> {
    let mut grid = Vec::new();
    for a1 in [0.5, 1.0, 2.0, 3.0, 4.0, 5.0, 10.0] {
        for a2 in [8.0, 16.0, 24.0, 32.0, 48.0, 64.0] {
            for a3 in [3.0, 6.0, 8.0, 10.0, 12.0, 16.0] {
                grid.push([a1, a2, a3]);
            }
        }
    }
    let with = |g: [f64; 3]| {
        let mut c = cfg.clone();
        c.kinematic = KinematicGains { a1: g[0], a2: g[1], a3: g[2], ..cfg.kinematic };
        c
    };
    let mut points = grid
        .into_par_iter()
        .map(|g| {
            let c = with(g);
            let m = |s| -> anyhow::Result<Metrics> {
                let f = Figure8::fast();
                let log = wmr_nav::sim::run(&f, "figure8-fast", ControllerKind::Kinematic, s, &c)?;
                Ok(Metrics::of(&log))
            };
            Ok(SweepPoint {
                gains: g,
                nominal: m(Scenario::Nominal)?.rms_position_error_m,
                mismatch: m(Scenario::Mismatch)?.rms_position_error_m,
                payload: m(Scenario::Payload)?.rms_position_error_m,
                offset_final: m(Scenario::Offset)?.final_position_error_m,
                well_sampled: g[0] * cfg.sim.dt_control <= MAX_A1_T + 1e-12,
                mission: MissionCheck::NotRun,
            })
        })
        .collect::<anyhow::Result<Vec<_>>>()?;
    let quiet = GlobalArgs { json: false, config: g.config.clone(), seed: g.seed };
    let missions = crate::cmd::bench::navigation::missions(&crate::common::load_config(&quiet)?)?;
    let mut order: Vec<usize> =
        (0..points.len()).filter(|&i| points[i].converges() && points[i].well_sampled).collect();
    order.sort_by(|&a, &b| points[a].worst().total_cmp(&points[b].worst()));
    // Candidates in parallel, a batch per round, each running the missions one by one and
    // stopping at its first failure; the best passing set of a round ends the search.
    let batch = rayon::current_num_threads().max(1);
    for chunk in order.chunks(batch) {
        let results: Vec<MissionCheck> = chunk
            .par_iter()
            .map(|&i| -> anyhow::Result<MissionCheck> {
                let c = with(points[i].gains);
                for kind in ControllerKind::ALL {
                    for (name, m, _) in &missions {
                        let mut m = m.clone();
                        m.track = c.clone();
                        m.params.controller = kind;
                        let r = wmr_nav::mission::run(&m, |_| {})?;
                        let ok = r.reached_goal
                            && r.collisions == 0
                            && r.metrics.rms_position_error_m <= MISSION_RMS_MAX_M;
                        if !ok {
                            return Ok(MissionCheck::Failed(format!("{name} ({kind})")));
                        }
                    }
                }
                Ok(MissionCheck::Passed)
            })
            .collect::<anyhow::Result<_>>()?;
        let mut found = false;
        for (&i, r) in chunk.iter().zip(results) {
            if found {
                break;
            }
            found = r == MissionCheck::Passed;
            points[i].mission = r;
        }
        if found {
            break;
        }
    }
    Ok(points)
}

/// Mean cost of one TSK step, ns, over many calls with varying inputs.
fn tsk_step_ns(cfg: &TrackConfig) -> anyhow::Result<f64> {
    let model = cfg.robot.dynamics()?;
    let mut c = Tsk::new(cfg.controllers.tsk, model, cfg.robot.limits)?;
    let n = 2_000_000u32;
    let start = Instant::now();
    for i in 0..n {
        let s = f64::from(i % 1000) * 1e-3;
        let inp = ControlInput {
            v_c: [0.2 + 0.05 * s, 0.3 - 0.6 * s],
            v_c_dot: [0.01, -0.02],
            v_meas: [0.2 + 0.04 * s, 0.3 - 0.5 * s],
            dt: 0.1,
        };
        black_box(c.command(black_box(&inp)));
    }
    Ok(start.elapsed().as_secs_f64() * 1e9 / f64::from(n))
}

/// Simulated seconds per wall second, one thread, the paper's eight with the TSK controller.
fn sim_speedup(cfg: &TrackConfig) -> anyhow::Result<f64> {
    let t = Figure8::paper();
    let start = Instant::now();
    let log = wmr_nav::sim::run(&t, "figure8", ControllerKind::Tsk, Scenario::All, cfg)?;
    black_box(&log);
    Ok(t.duration() / start.elapsed().as_secs_f64())
}

fn find<'a>(rows: &'a [Row], t: &str, s: Scenario, c: ControllerKind) -> &'a Metrics {
    &rows
        .iter()
        .find(|r| r.trajectory == t && r.scenario == s && r.controller == c)
        .expect("every row ran")
        .m
}

fn goals(rows: &[Row], step_ns: f64) -> Vec<Value> {
    use ControllerKind::{InverseDynamics as Id, Kinematic as Kin, Tsk as T};
    let rms = |t, s, c| find(rows, t, s, c).rms_position_error_m;
    let mut g = vec![];
    let mut goal = |name: &str, value: f64, limit: f64| {
        g.push(json!({ "goal": name, "value": value, "limit": limit, "met": value <= limit }));
    };
    goal(
        "figure8/nominal: tsk RMS position error (m) <= 0.001",
        rms("figure8", Scenario::Nominal, T),
        1e-3,
    );
    goal(
        "figure8/nominal: tsk RMS / kinematic RMS <= 0.5",
        rms("figure8", Scenario::Nominal, T) / rms("figure8", Scenario::Nominal, Kin),
        0.5,
    );
    goal(
        "figure8-fast/all: tsk RMS / kinematic RMS <= 0.5",
        rms("figure8-fast", Scenario::All, T) / rms("figure8-fast", Scenario::All, Kin),
        0.5,
    );
    goal(
        "figure8-fast/all: tsk RMS / inverse-dynamics RMS <= 0.8",
        rms("figure8-fast", Scenario::All, T) / rms("figure8-fast", Scenario::All, Id),
        0.8,
    );
    for t in TRAJECTORIES {
        for c in ControllerKind::ALL {
            goal(
                &format!("{t}/offset: {c} final position error (m) < 0.005"),
                find(rows, t, Scenario::Offset, c).final_position_error_m,
                0.005,
            );
        }
    }
    goal("one TSK step (ns) <= 1000", step_ns, 1000.0);
    g
}

/// The same ratios on the raw fast eight (not goals): whole run, and after its infeasible steps.
fn raw_comparisons(rows: &[Row]) -> Vec<Value> {
    use ControllerKind::{InverseDynamics as Id, Kinematic as Kin, Tsk as T};
    let t = "figure8-fast-raw";
    let m = |c| find(rows, t, Scenario::All, c);
    let mut out = vec![];
    for (what, f) in [
        ("whole run", (|m: &Metrics| m.rms_position_error_m) as fn(&Metrics) -> f64),
        ("after transients", |m: &Metrics| m.rms_position_error_feasible_m),
    ] {
        for (base, c) in [("kinematic", Kin), ("inverse-dynamics", Id)] {
            out.push(json!({
                "comparison": format!("{t}/all, {what}: tsk RMS / {base} RMS"),
                "value": f(m(T)) / f(m(c)),
            }));
        }
    }
    out
}

/// Runs the benchmark.
pub fn run(g: &GlobalArgs, a: Args) -> anyhow::Result<ExitCode> {
    let cfg = load_track_config(g)?;
    let t0 = Instant::now();
    let rows = rows(&cfg)?;
    let batch_s = t0.elapsed().as_secs_f64();
    let sweep = if a.no_sweep { Vec::new() } else { sweep(g, &cfg)? };
    let step_ns = tsk_step_ns(&cfg)?;
    let speedup = sim_speedup(&cfg)?;
    let goals = goals(&rows, step_ns);
    let comparisons = raw_comparisons(&rows);
    let best =
        sweep.iter().filter(|p| p.admissible()).min_by(|a, b| a.worst().total_cmp(&b.worst()));

    if g.json {
        let rows_json: Vec<Value> = rows
            .iter()
            .map(|r| {
                let mut v = serde_json::to_value(r.m).unwrap_or_default();
                if let Some(o) = v.as_object_mut() {
                    o.insert("trajectory".into(), r.trajectory.into());
                    o.insert("scenario".into(), r.scenario.name().into());
                    o.insert("controller".into(), r.controller.name().into());
                }
                v
            })
            .collect();
        let sweep_json: Vec<Value> = sweep
            .iter()
            .map(|p| {
                json!({ "a1": p.gains[0], "a2": p.gains[1], "a3": p.gains[2],
                    "rms_nominal_m": p.nominal, "rms_mismatch_m": p.mismatch, "rms_payload_m": p.payload,
                    "worst_rms_m": p.worst(), "offset_final_m": p.offset_final, "offset_converges": p.converges(),
                    "missions": match &p.mission { MissionCheck::NotRun => Value::Null, MissionCheck::Passed => "passed".into(), MissionCheck::Failed(m) => format!("failed on {m}").into() },
                    "admissible": p.admissible() })
            })
            .collect();
        let k = cfg.kinematic;
        println!(
            "{}",
            json!({
                "seed": cfg.sim.seed,
                "rows": rows_json,
                "sweep": sweep_json,
                "sweep_best": best.map(|p| json!({ "a1": p.gains[0], "a2": p.gains[1], "a3": p.gains[2], "worst_rms_m": p.worst() })),
                "kinematic_gains": { "a1": k.a1, "a2": k.a2, "a3": k.a3 },
                "controller_step_ns": step_ns,
                "sim_speedup": speedup,
                "batch_wall_s": batch_s,
                "goals": goals,
                "raw_comparisons": comparisons,
            })
        );
        return Ok(ExitCode::SUCCESS);
    }

    println!("Tracking benchmark (seed {}; kinematic gains a1 = {}, a2 = {}, a3 = {} for every controller)",
        cfg.sim.seed, cfg.kinematic.a1, cfg.kinematic.a2, cfg.kinematic.a3);
    println!("RMS* = RMS over samples more than {} s after the reference stepped faster than the limits allow.",
        wmr_nav::metrics::SETTLE_S);
    println!(
        "{:16} {:12} {:17} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9} {:>8} {:>8} {:>5}",
        "trajectory",
        "scenario",
        "controller",
        "RMS mm",
        "RMS* mm",
        "max mm",
        "final mm",
        "head mrad",
        "est mm",
        "chat v",
        "chat w",
        "sat"
    );
    for r in &rows {
        let m = &r.m;
        println!(
            "{:16} {:12} {:17} {:9.3} {:9.3} {:9.3} {:9.3} {:9.3} {:9.3} {:8.3} {:8.3} {:5}",
            r.trajectory,
            r.scenario.name(),
            r.controller.name(),
            m.rms_position_error_m * 1e3,
            m.rms_position_error_feasible_m * 1e3,
            m.max_position_error_m * 1e3,
            m.final_position_error_m * 1e3,
            m.rms_heading_error_rad * 1e3,
            m.rms_estimate_error_m * 1e3,
            m.chattering_v,
            m.chattering_omega,
            m.saturation_count
        );
    }
    if !sweep.is_empty() {
        println!("\nKinematic gain sweep (kinematic controller, figure8-fast; worst RMS of nominal, mismatch, payload):");
        let mut sorted: Vec<&SweepPoint> = sweep.iter().collect();
        sorted.sort_by(|a, b| a.worst().total_cmp(&b.worst()));
        println!(
            "{:>5} {:>5} {:>5} {:>10} {:>10} {:>10} {:>10} {:>14}",
            "a1", "a2", "a3", "worst mm", "nominal", "mismatch", "payload", "offset final"
        );
        // The best sets, every set whose missions were run, and two reference sets (Kanayama's
        // and a slow one).
        let shown = sorted.iter().enumerate().filter(|(i, p)| {
            *i < 8
                || p.mission != MissionCheck::NotRun
                || [[10.0, 64.0, 16.0], [1.0, 8.0, 3.0]].contains(&p.gains)
        });
        for (_, p) in shown {
            println!(
                "{:5} {:5} {:5} {:10.3} {:10.3} {:10.3} {:10.3} {:11.3} mm{}",
                p.gains[0],
                p.gains[1],
                p.gains[2],
                p.worst() * 1e3,
                p.nominal * 1e3,
                p.mismatch * 1e3,
                p.payload * 1e3,
                p.offset_final * 1e3,
                p.note()
            );
        }
        if let Some(b) = best {
            let k = cfg.kinematic;
            let same = b.gains == [k.a1, k.a2, k.a3];
            println!(
                "best admissible: a1 = {}, a2 = {}, a3 = {} ({})",
                b.gains[0],
                b.gains[1],
                b.gains[2],
                if same {
                    "the set the table above used"
                } else {
                    "NOT the set the table above used"
                }
            );
        } else {
            println!("no admissible set in the grid");
        }
    }
    println!("\nOne TSK controller step: {step_ns:.0} ns");
    println!("Simulation speed: {speedup:.0} simulated s per wall s (one thread, 1 ms RK4); batch of {} runs in {batch_s:.2} s", rows.len());
    println!("\nGoals:");
    for g in &goals {
        println!(
            "  [{}] {} : {:.4} (limit {})",
            if g["met"].as_bool() == Some(true) { "met" } else { "NOT met" },
            g["goal"].as_str().unwrap_or(""),
            g["value"].as_f64().unwrap_or(f64::NAN),
            g["limit"]
        );
    }
    println!("\nFor comparison, the raw fast eight (full speed from rest, w_r jumps; not goals):");
    for c in &comparisons {
        println!(
            "  {} : {:.4}",
            c["comparison"].as_str().unwrap_or(""),
            c["value"].as_f64().unwrap_or(f64::NAN)
        );
    }
    Ok(ExitCode::SUCCESS)
}
