//! One run's result, and the CSV text of a run list: one row per run. The numbers are printed by
//! the formatter the writer passes (`wmr-nav` passes `wmr_nav_report::format_f64`, the number
//! format of every CSV it writes), which must read back to the same bits, so that a merged sweep
//! summarises exactly the numbers its shards computed.

use super::spec::{RunSpec, SweepSpec};
use crate::BenchError;
use serde::Serialize;
use wmr_nav::control::ControllerKind;
use wmr_nav::mission::StopReason;
use wmr_nav::sim::{PlantModel, Scenario};

/// The result of one run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RunRecord {
    /// Place in the sweep's run list.
    pub index: usize,
    /// The plant.
    pub plant: PlantModel,
    /// The trajectory's or map's name.
    pub target: String,
    /// The scenario.
    pub scenario: Scenario,
    /// The controller.
    pub controller: ControllerKind,
    /// The seed.
    pub seed: u64,
    /// Tracking: the final position error is at most [`super::TRACK_SUCCESS_MAX_M`]; mission:
    /// the goal reached (true pose) without a collision.
    pub success: bool,
    /// RMS position error over the run (against ground truth), m.
    pub rms_position_error_m: f64,
    /// Largest position error, m.
    pub max_position_error_m: f64,
    /// Tracking: the final position error; mission: the true final distance to the goal, m.
    pub final_error_m: f64,
    /// RMS position error of the odometry estimate against the reference (what the controllers
    /// see and act on), m.
    pub rms_estimate_error_m: f64,
    /// RMS of the odometry's own error |p_est - p| (the drift the robot cannot see), m.
    pub rms_odometry_error_m: f64,
    /// Why the run ended: a mission's [`wmr_nav::mission::StopReason::name`]
    /// (`goal_reached`, `collision_imminent`, `bumper`, ...); [`TRACK_END`] for a tracking run.
    pub stop: String,
}

/// The `stop` of a tracking run, which always runs its trajectory to the end.
pub const TRACK_END: &str = "completed";

/// The CSV header; the third column is `trajectory` or `map`.
pub fn header(spec: &SweepSpec) -> String {
    format!(
        "index,plant,{},scenario,controller,seed,success,rms_position_error_m,\
         max_position_error_m,final_error_m,rms_estimate_error_m,rms_odometry_error_m,stop",
        spec.kind.key()
    )
}

impl RunRecord {
    /// The CSV row (no line break), numbers formatted by `num`.
    pub fn csv_row(&self, num: fn(f64) -> String) -> String {
        format!(
            "{},{},{},{},{},{},{},{},{},{},{},{},{}",
            self.index,
            self.plant.name(),
            self.target,
            self.scenario.name(),
            self.controller.name(),
            self.seed,
            u8::from(self.success),
            num(self.rms_position_error_m),
            num(self.max_position_error_m),
            num(self.final_error_m),
            num(self.rms_estimate_error_m),
            num(self.rms_odometry_error_m),
            self.stop
        )
    }

    /// Whether the record is the result of `run` of `spec`.
    pub fn matches(&self, run: &RunSpec, spec: &SweepSpec) -> bool {
        self.index == run.index
            && self.plant == run.plant
            && self.target == spec.targets[run.target]
            && self.scenario == run.scenario
            && self.controller == run.controller
            && self.seed == run.seed
    }
}

/// The CSV text of `records` (header and one line per record), numbers formatted by `num`,
/// which must round-trip through `str::parse::<f64>`.
pub fn to_csv(spec: &SweepSpec, records: &[RunRecord], num: fn(f64) -> String) -> String {
    let mut s = header(spec);
    s.push('\n');
    for r in records {
        s.push_str(&r.csv_row(num));
        s.push('\n');
    }
    s
}

/// Parses the CSV text written by [`to_csv`] for `spec`; `what` names the file in errors.
///
/// # Errors
/// [`BenchError::Input`] for another header, a malformed row, or a row that is not the run of
/// `spec` at its index.
pub fn parse_csv(text: &str, spec: &SweepSpec, what: &str) -> Result<Vec<RunRecord>, BenchError> {
    let mut lines = text.lines();
    if lines.next() != Some(header(spec).as_str()) {
        return Err(BenchError::Input(format!("{what}: not the run list of this sweep (header)")));
    }
    let runs = spec.runs();
    let mut out = Vec::new();
    for (n, line) in lines.enumerate() {
        let bad = |why: &str| BenchError::Input(format!("{what} line {}: {why}", n + 2));
        let f: Vec<&str> = line.split(',').collect();
        if f.len() != 13 {
            return Err(bad("expected 13 fields"));
        }
        let num = |s: &str| s.parse::<f64>().map_err(|_| bad("not a number"));
        let int = |s: &str| s.parse::<u64>().map_err(|_| bad("not an integer"));
        let index = int(f[0])? as usize;
        let rec = RunRecord {
            index,
            plant: PlantModel::from_name(f[1]).map_err(|_| bad("unknown plant"))?,
            target: f[2].to_string(),
            scenario: f[3].parse().map_err(|_| bad("unknown scenario"))?,
            controller: f[4].parse().map_err(|_| bad("unknown controller"))?,
            seed: int(f[5])?,
            success: match f[6] {
                "1" => true,
                "0" => false,
                _ => return Err(bad("success is not 0 or 1")),
            },
            rms_position_error_m: num(f[7])?,
            max_position_error_m: num(f[8])?,
            final_error_m: num(f[9])?,
            rms_estimate_error_m: num(f[10])?,
            rms_odometry_error_m: num(f[11])?,
            stop: if f[12] == TRACK_END || StopReason::NAMES.contains(&f[12]) {
                f[12].to_string()
            } else {
                return Err(bad("unknown stop reason"));
            },
        };
        if !runs.get(index).is_some_and(|r| rec.matches(r, spec)) {
            return Err(bad("not the run of this sweep at its index"));
        }
        out.push(rec);
    }
    Ok(out)
}
