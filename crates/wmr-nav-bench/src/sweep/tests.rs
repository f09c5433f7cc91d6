//! The sweep as a whole: sharded and merged through the CSV text gives the summary of the
//! unsharded sweep, byte for byte; hand-worked cells and pairs.

use super::*;
use wmr_nav::control::ControllerKind;
use wmr_nav::sim::{PlantModel, Scenario};

/// A runner whose RMS is a known function of the run (kinematic twice TSK's, with a seed
/// pattern), so the summary can be checked by hand; irrational-looking values test that the
/// CSV round trip keeps every bit.
struct Fake;

impl Runner for Fake {
    fn kind(&self) -> TargetKind {
        TargetKind::Trajectory
    }
    fn targets(&self) -> usize {
        2
    }
    fn run(&self, run: &RunSpec, spec: &SweepSpec) -> Result<RunRecord, crate::BenchError> {
        let base = 0.001 * (1.0 + (run.seed as f64).sqrt() / 7.0) * (1.0 + run.target as f64);
        let rms = match run.controller {
            ControllerKind::Kinematic => 2.0 * base,
            ControllerKind::Tsk => base,
            _ => base * if run.seed.is_multiple_of(2) { 0.5 } else { 1.5 },
        };
        Ok(RunRecord {
            index: run.index,
            plant: run.plant,
            target: spec.targets[run.target].clone(),
            scenario: run.scenario,
            controller: run.controller,
            seed: run.seed,
            success: run.seed != 3,
            rms_position_error_m: rms,
            max_position_error_m: 3.0 * rms,
            final_error_m: rms / 3.0,
            rms_estimate_error_m: rms / 4.0,
            rms_odometry_error_m: 0.01,
            stop: if run.seed == 3 { "bumper" } else { "goal_reached" }.to_string(),
        })
    }
}

fn spec() -> SweepSpec {
    SweepSpec {
        kind: TargetKind::Trajectory,
        targets: vec!["figure8".into(), "figure8-fast".into()],
        scenarios: vec![Scenario::Nominal, Scenario::All],
        controllers: vec![ControllerKind::Tsk, ControllerKind::Adaptive, ControllerKind::Kinematic],
        plants: vec![PlantModel::VelocityModel],
        seeds: parse_seeds("1-10").unwrap(),
        param_spread: 0.3,
    }
}

#[test]
fn sharded_and_merged_gives_the_same_summary_bytes() {
    let s = spec();
    let whole = execute(&s, Shard::WHOLE, &Fake, &|_| {}).unwrap();
    let expected = serde_json::to_string(&summarise(&s, &whole)).unwrap();
    for n in [2, 3, 7] {
        // Each shard through its files' text, given to the merge in reverse order.
        let mut parts: Vec<Part> = (1..=n)
            .map(|k| {
                let shard = Shard { k, n };
                let recs = execute(&s, shard, &Fake, &|_| {}).unwrap();
                let manifest_text = serde_json::to_string(&Manifest::new(&s, shard)).unwrap();
                let manifest: Manifest = serde_json::from_str(&manifest_text).unwrap();
                let csv = record::to_csv(&s, &recs, |v| format!("{v:e}"));
                Part { records: record::parse_csv(&csv, &manifest.spec, "runs").unwrap(), manifest }
            })
            .collect();
        parts.reverse();
        let (spec2, recs) = merge(&parts).unwrap();
        assert_eq!(recs, whole);
        assert_eq!(serde_json::to_string(&summarise(&spec2, &recs)).unwrap(), expected);
        // A missing or doubled shard is refused.
        let short = &parts[1..];
        assert!(merge(short).unwrap_err().to_string().contains("missing"));
        let mut twice = parts.clone();
        twice.push(parts[0].clone());
        assert!(merge(&twice).unwrap_err().to_string().contains("twice"));
    }
    assert!(merge(&[]).is_err());
}

#[test]
fn cells_and_pairs_by_hand() {
    let s = spec();
    let recs = execute(&s, Shard::WHOLE, &Fake, &|_| {}).unwrap();
    let sum = summarise(&s, &recs);
    assert_eq!(sum.runs, 2 * 2 * 3 * 10);
    assert_eq!(sum.cells.len(), 2 * 2 * 3);
    assert_eq!(sum.pairs.len(), 2 * 2 * 3);
    let c = &sum.cells[0];
    assert_eq!((c.controller, c.scenario, c.runs), (ControllerKind::Tsk, Scenario::Nominal, 10));
    // Seed 3 fails: 9 of 10.
    assert_eq!(c.success_rate, 0.9);
    // TSK's RMS on figure8 is 0.001 (1 + sqrt(seed) / 7): the median over seeds 1..10 is the
    // mean of seeds 5 and 6, the p95 (rank ceil(9.5) = 10) seed 10.
    let f = |seed: f64| 0.001 * (1.0 + seed.sqrt() / 7.0);
    assert!((c.rms_median_m - 0.5 * (f(5.0) + f(6.0))).abs() < 1e-15);
    assert_eq!(c.rms_p95_m, f(10.0));
    // tsk / kinematic is 0.5 on every seed: median 0.5, a degenerate interval, every seed won.
    let p = sum
        .pairs
        .iter()
        .find(|p| p.a == ControllerKind::Tsk && p.b == ControllerKind::Kinematic)
        .unwrap();
    assert_eq!((p.median_ratio, p.ci95, p.win_rate, p.seeds), (0.5, [0.5, 0.5], 1.0, 10));
    // The estimate-relative RMS is a quarter of the truth's on every run: the same ratio.
    assert_eq!(
        (p.estimate_median_ratio, p.estimate_ci95, p.estimate_win_rate),
        (0.5, [0.5, 0.5], 1.0)
    );
    assert!((c.estimate_rms_median_m - c.rms_median_m / 4.0).abs() < 1e-15);
    assert_eq!(c.odometry_rms_median_m, 0.01);
    // tsk / adaptive is 2 on even seeds and 2/3 on odd ones: median (2/3 + 2) / 2 over the
    // middle pair, won on the five odd seeds.
    let p = sum
        .pairs
        .iter()
        .find(|p| p.a == ControllerKind::Tsk && p.b == ControllerKind::Adaptive)
        .unwrap();
    assert!((p.median_ratio - (2.0 / 3.0 + 2.0) / 2.0).abs() < 1e-12);
    assert_eq!(p.win_rate, 0.5);
    assert!(p.ci95[0] <= p.median_ratio && p.median_ratio <= p.ci95[1]);
    let v = serde_json::to_value(&sum).unwrap();
    assert_eq!(v["cells"][0]["trajectory"], "figure8");
    assert_eq!(v["pairs"][0]["a"], "tsk");
    assert!(v["pairs"][0]["ci95"].is_array());
}

#[test]
fn csv_rows_of_another_sweep_are_refused() {
    let s = spec();
    let recs = execute(&s, Shard::WHOLE, &Fake, &|_| {}).unwrap();
    let csv = record::to_csv(&s, &recs, |v| format!("{v:e}"));
    let mut other = s.clone();
    other.seeds = vec![1, 2];
    assert!(record::parse_csv(&csv, &other, "runs.csv").is_err());
    let broken = csv.replacen(",tsk,", ",pid,", 1);
    assert!(record::parse_csv(&broken, &s, "runs.csv").unwrap_err().to_string().contains("line 2"));
}

#[test]
fn a_real_tracking_sweep_runs_every_controller() {
    use wmr_nav::traj::Figure8;
    let mut s = spec();
    s.targets = vec!["figure8-fast".into()];
    s.scenarios = vec![Scenario::All];
    s.controllers = ControllerKind::ALL.to_vec();
    s.seeds = vec![1, 2];
    let runner = TrackRunner {
        cfg: wmr_nav::config::Config::default().track(),
        trajectories: vec![Box::new(Figure8::named("figure8-fast").unwrap())],
    };
    let recs = execute(&s, Shard::WHOLE, &runner, &|_| {}).unwrap();
    assert_eq!(recs.len(), 8);
    assert!(recs.iter().all(|r| r.success && r.rms_position_error_m < 0.05), "{recs:?}");
    // Different seeds draw different plants.
    assert_ne!(recs[0].rms_position_error_m, recs[1].rms_position_error_m);
    // The decomposition: the truth's error is at most the estimate's error plus the drift at
    // every sample, so by Minkowski's inequality its RMS is at most the sum of theirs; and the
    // estimate's error is at most the truth's plus the drift.
    for r in &recs {
        let (t, e, d) = (r.rms_position_error_m, r.rms_estimate_error_m, r.rms_odometry_error_m);
        assert!(t <= e + d + 1e-12 && e <= t + d + 1e-12, "{r:?}");
        assert!(e > 0.0 && d >= 0.0);
    }
    let wrong = TrackRunner { cfg: runner.cfg.clone(), trajectories: Vec::new() };
    assert!(execute(&s, Shard::WHOLE, &wrong, &|_| {}).is_err());
}
