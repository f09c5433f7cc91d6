//! Running a sweep's runs in parallel (rayon): tracking runs of trajectories, or navigation
//! missions on maps, each with the run's plant, scenario, controller and seed.

use super::record::{RunRecord, TRACK_END};
use super::spec::{RunSpec, Shard, SweepSpec, TargetKind};
use crate::BenchError;
use rayon::prelude::*;
use wmr_nav::metrics::Metrics;
use wmr_nav::mission::Mission;
use wmr_nav::sim::{PlantParams, TrackConfig};
use wmr_nav::traj::Trajectory;

/// The largest final position error of a tracking run that counts as a success, m (the
/// mission benchmark's RMS bound; every controller ends the eights within 5 mm, so only a run
/// that has lost the reference fails).
pub const TRACK_SUCCESS_MAX_M: f64 = 0.05;

/// What runs one run of a sweep.
pub trait Runner: Sync {
    /// The kind of target it runs.
    fn kind(&self) -> TargetKind;
    /// How many targets it has (the spec's targets, in order).
    fn targets(&self) -> usize;
    /// Runs `run` of `spec`.
    ///
    /// # Errors
    /// A configuration that does not run.
    fn run(&self, run: &RunSpec, spec: &SweepSpec) -> Result<RunRecord, BenchError>;
}

/// The run's plant: the configured `[plant]` table (the wheel-motor's parameters among it) with
/// the run's model and the sweep's spread.
fn plant(base: &PlantParams, spec: &SweepSpec, run: &RunSpec) -> PlantParams {
    PlantParams { model: run.plant, param_spread: spec.param_spread, ..*base }
}

fn record(
    spec: &SweepSpec,
    run: &RunSpec,
    success: bool,
    m: &Metrics,
    fin: f64,
    stop: &str,
) -> RunRecord {
    RunRecord {
        index: run.index,
        plant: run.plant,
        target: spec.targets[run.target].clone(),
        scenario: run.scenario,
        controller: run.controller,
        seed: run.seed,
        success,
        rms_position_error_m: m.rms_position_error_m,
        max_position_error_m: m.max_position_error_m,
        final_error_m: fin,
        rms_estimate_error_m: m.rms_estimate_error_m,
        rms_odometry_error_m: m.rms_odometry_error_m,
        stop: stop.to_string(),
    }
}

/// Tracking runs: one trajectory per target of the spec, in its order, with a base
/// configuration whose seed and plant each run replaces.
pub struct TrackRunner {
    /// The base configuration.
    pub cfg: TrackConfig,
    /// The trajectories, one per [`SweepSpec::targets`] entry.
    pub trajectories: Vec<Box<dyn Trajectory + Send + Sync>>,
}

impl Runner for TrackRunner {
    fn kind(&self) -> TargetKind {
        TargetKind::Trajectory
    }

    fn targets(&self) -> usize {
        self.trajectories.len()
    }

    fn run(&self, run: &RunSpec, spec: &SweepSpec) -> Result<RunRecord, BenchError> {
        let mut cfg = self.cfg.clone();
        cfg.sim.seed = run.seed;
        cfg.plant = plant(&cfg.plant, spec, run);
        let name = &spec.targets[run.target];
        let traj = self.trajectories[run.target].as_ref();
        let log = wmr_nav::sim::run(traj, name, run.controller, run.scenario, &cfg)?;
        let m = Metrics::of(&log);
        let fin = m.final_position_error_m;
        let ok = m.rms_position_error_m.is_finite() && fin <= TRACK_SUCCESS_MAX_M;
        Ok(record(spec, run, ok, &m, fin, TRACK_END))
    }
}

/// Navigation missions: one built mission per target of the spec, in its order; each run sets
/// its controller, scenario, seed and plant.
pub struct MissionRunner {
    /// The missions, one per [`SweepSpec::targets`] entry.
    pub missions: Vec<Mission>,
}

impl Runner for MissionRunner {
    fn kind(&self) -> TargetKind {
        TargetKind::Map
    }

    fn targets(&self) -> usize {
        self.missions.len()
    }

    fn run(&self, run: &RunSpec, spec: &SweepSpec) -> Result<RunRecord, BenchError> {
        let mut m = self.missions[run.target].clone();
        m.params.controller = run.controller;
        m.params.scenario = run.scenario;
        m.track.sim.seed = run.seed;
        m.track.plant = plant(&m.track.plant, spec, run);
        let r = wmr_nav::mission::run(&m, |_| {})?;
        let ok = r.reached_goal && r.collisions == 0;
        Ok(record(spec, run, ok, &r.metrics, r.final_goal_distance_m, r.reason.name()))
    }
}

/// Runs the runs of `shard` of `spec` in parallel and returns their records in index order;
/// `done` is called after each run (from the worker threads).
///
/// # Errors
/// An invalid spec, a runner of the other target kind or with the wrong number of targets, or
/// the first run that fails to run.
pub fn execute(
    spec: &SweepSpec,
    shard: Shard,
    runner: &dyn Runner,
    done: &(dyn Fn(&RunRecord) + Sync),
) -> Result<Vec<RunRecord>, BenchError> {
    spec.validate()?;
    if runner.kind() != spec.kind || runner.targets() != spec.targets.len() {
        return Err(BenchError::Input(format!(
            "sweep: a runner of {} {}s for {} {}s",
            runner.targets(),
            runner.kind().key(),
            spec.targets.len(),
            spec.kind.key()
        )));
    }
    let runs: Vec<RunSpec> = spec.runs().into_iter().filter(|r| shard.contains(r.index)).collect();
    runs.par_iter()
        .map(|r| {
            let rec = runner.run(r, spec)?;
            done(&rec);
            Ok(rec)
        })
        .collect()
}
