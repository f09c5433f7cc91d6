//! The summary of a sweep: per cell (controller x target x scenario x plant) the runs, success
//! rate and the median / mean / p95 of the RMS position error; per pair of controllers (a listed
//! before b) and per target x scenario x plant, the paired ratio RMS_a / RMS_b over seeds: its
//! median with a bootstrap 95 % interval, and a's win rate.
//!
//! The RMS error against the ground truth is the headline. Beside it, the decomposition of that
//! error, for a robot whose controllers act on odometry: the RMS error of the odometry estimate
//! against the reference (what the controllers see and can reduce), with its own paired ratio,
//! and the RMS of the odometry's drift (truth minus estimate, which no controller sees). When the
//! drift dominates the truth error, the truth ratio of two controllers tends to 1 whatever their
//! estimate ratio.

use super::record::RunRecord;
use super::spec::{SweepSpec, TargetKind};
use super::stats::{self, BOOTSTRAP_RESAMPLES};
use serde::Serialize;
use std::collections::BTreeMap;
use wmr_nav::control::ControllerKind;
use wmr_nav::sim::{PlantModel, Scenario};

/// What a summary row is about, serialised as `"trajectory": name` or `"map": name`.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Target {
    /// A trajectory.
    Trajectory(String),
    /// A map.
    Map(String),
}

impl Target {
    fn new(kind: TargetKind, name: &str) -> Self {
        match kind {
            TargetKind::Trajectory => Self::Trajectory(name.to_string()),
            TargetKind::Map => Self::Map(name.to_string()),
        }
    }

    /// The trajectory's or map's name.
    pub fn name(&self) -> &str {
        match self {
            Self::Trajectory(n) | Self::Map(n) => n,
        }
    }
}

/// One cell.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Cell {
    /// The controller.
    pub controller: ControllerKind,
    /// The trajectory or map.
    #[serde(flatten)]
    pub target: Target,
    /// The scenario.
    pub scenario: Scenario,
    /// The plant.
    pub plant: PlantModel,
    /// Runs (seeds).
    pub runs: usize,
    /// Fraction of runs that succeeded.
    pub success_rate: f64,
    /// Median RMS position error, m.
    pub rms_median_m: f64,
    /// Mean RMS position error, m.
    pub rms_mean_m: f64,
    /// Nearest-rank 95th percentile of the RMS position error, m.
    pub rms_p95_m: f64,
    /// Median RMS position error of the odometry estimate against the reference, m.
    pub estimate_rms_median_m: f64,
    /// Median RMS of the odometry's drift |p_est - p|, m.
    pub odometry_rms_median_m: f64,
    /// Runs per reason they ended ([`RunRecord::stop`]), by name.
    pub stops: BTreeMap<String, usize>,
}

/// One pair of controllers on one target x scenario x plant.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Pair {
    /// The controller in the numerator.
    pub a: ControllerKind,
    /// The controller in the denominator.
    pub b: ControllerKind,
    /// The trajectory or map.
    #[serde(flatten)]
    pub target: Target,
    /// The scenario.
    pub scenario: Scenario,
    /// The plant.
    pub plant: PlantModel,
    /// Seeds where both RMS errors are finite (and b's positive).
    pub seeds: usize,
    /// Median over seeds of RMS_a / RMS_b.
    pub median_ratio: f64,
    /// Percentile bootstrap 95 % interval of that median.
    pub ci95: [f64; 2],
    /// Fraction of seeds where a's RMS is below b's (ties one half).
    pub win_rate: f64,
    /// Median over seeds of the estimate-relative ratio (RMS of the estimate's error against
    /// the reference, a over b).
    pub estimate_median_ratio: f64,
    /// Percentile bootstrap 95 % interval of that median.
    pub estimate_ci95: [f64; 2],
    /// Fraction of seeds where a's estimate-relative RMS is below b's (ties one half).
    pub estimate_win_rate: f64,
}

/// The whole summary (the `--json` output of `wmr-nav sweep` and `sweep merge`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Summary {
    /// Runs summarised.
    pub runs: usize,
    /// Cells, in the order plant, target, scenario, controller.
    pub cells: Vec<Cell>,
    /// Pairs, in the order plant, target, scenario, (a, b).
    pub pairs: Vec<Pair>,
}

/// The summary of `records` (any order; each run at most once) of the sweep `spec`.
pub fn summarise(spec: &SweepSpec, records: &[RunRecord]) -> Summary {
    let mut sorted: Vec<&RunRecord> = records.iter().collect();
    sorted.sort_by_key(|r| r.index);
    let (mut cells, mut pairs) = (Vec::new(), Vec::new());
    for &plant in &spec.plants {
        for name in &spec.targets {
            let target = Target::new(spec.kind, name);
            for &scenario in &spec.scenarios {
                let of = |c: ControllerKind| -> Vec<&RunRecord> {
                    sorted
                        .iter()
                        .copied()
                        .filter(|r| {
                            r.plant == plant
                                && &r.target == name
                                && r.scenario == scenario
                                && r.controller == c
                        })
                        .collect()
                };
                for &c in &spec.controllers {
                    cells.push(cell(c, &target, scenario, plant, &of(c)));
                }
                for (i, &a) in spec.controllers.iter().enumerate() {
                    for &b in &spec.controllers[i + 1..] {
                        pairs.push(pair(a, b, &target, scenario, plant, &of(a), &of(b)));
                    }
                }
            }
        }
    }
    Summary { runs: records.len(), cells, pairs }
}

fn cell(
    controller: ControllerKind,
    target: &Target,
    scenario: Scenario,
    plant: PlantModel,
    runs: &[&RunRecord],
) -> Cell {
    let rms: Vec<f64> = runs.iter().map(|r| r.rms_position_error_m).collect();
    let est: Vec<f64> = runs.iter().map(|r| r.rms_estimate_error_m).collect();
    let drift: Vec<f64> = runs.iter().map(|r| r.rms_odometry_error_m).collect();
    let ok = runs.iter().filter(|r| r.success).count();
    let mut stops = BTreeMap::new();
    for r in runs {
        *stops.entry(r.stop.clone()).or_insert(0) += 1;
    }
    Cell {
        controller,
        target: target.clone(),
        scenario,
        plant,
        runs: runs.len(),
        success_rate: if runs.is_empty() { f64::NAN } else { ok as f64 / runs.len() as f64 },
        rms_median_m: stats::median(&rms),
        rms_mean_m: stats::mean(&rms),
        rms_p95_m: stats::p95(&rms),
        estimate_rms_median_m: stats::median(&est),
        odometry_rms_median_m: stats::median(&drift),
        stops,
    }
}

/// The per-seed ratios RMS_a / RMS_b and the (a, b) values, over the seeds both have.
pub fn paired(a: &[&RunRecord], b: &[&RunRecord]) -> (Vec<f64>, Vec<(f64, f64)>) {
    paired_by(a, b, |r| r.rms_position_error_m)
}

/// As [`paired`], of the value `f` of each record (e.g. the estimate-relative RMS).
pub fn paired_by(
    a: &[&RunRecord],
    b: &[&RunRecord],
    f: impl Fn(&RunRecord) -> f64,
) -> (Vec<f64>, Vec<(f64, f64)>) {
    let (mut ratios, mut both) = (Vec::new(), Vec::new());
    for ra in a {
        if let Some(rb) = b.iter().find(|rb| rb.seed == ra.seed) {
            let (x, y) = (f(ra), f(rb));
            if x.is_finite() && y.is_finite() && y > 0.0 {
                ratios.push(x / y);
                both.push((x, y));
            }
        }
    }
    (ratios, both)
}

fn pair(
    a: ControllerKind,
    b: ControllerKind,
    target: &Target,
    scenario: Scenario,
    plant: PlantModel,
    ra: &[&RunRecord],
    rb: &[&RunRecord],
) -> Pair {
    let (ratios, both) = paired(ra, rb);
    let (est, est_both) = paired_by(ra, rb, |r| r.rms_estimate_error_m);
    let key = format!("{}/{}/{}/{}/{}", plant.name(), target.name(), scenario.name(), a, b);
    let est_key = format!("{key}/estimate");
    Pair {
        a,
        b,
        target: target.clone(),
        scenario,
        plant,
        seeds: ratios.len(),
        median_ratio: stats::median(&ratios),
        ci95: stats::bootstrap_median_ci(&ratios, BOOTSTRAP_RESAMPLES, stats::seed_of(&key)),
        win_rate: stats::win_rate(&both),
        estimate_median_ratio: stats::median(&est),
        estimate_ci95: stats::bootstrap_median_ci(
            &est,
            BOOTSTRAP_RESAMPLES,
            stats::seed_of(&est_key),
        ),
        estimate_win_rate: stats::win_rate(&est_both),
    }
}
