//! `wmr-nav demo`: both examples of the paper on built-in defaults, with a self-contained HTML
//! report. Example 1: the eight-shaped trajectory (35)-(36), three controllers side by side under
//! `nominal` and `all`, on the paper's eight and the fast one. Example 2: the navigation mission
//! on the built-in floor (or `--map FILE`) with obstacles the map does not show, one of them
//! closing a hallway.

use crate::common::{self, GlobalArgs, MapArgs};
use crate::figures;
use crate::mission_spec::{self, MissionSpec};
use anyhow::Context;
use rayon::prelude::*;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;
use wmr_nav::config::Config;
use wmr_nav::control::ControllerKind;
use wmr_nav::metrics::Metrics;
use wmr_nav::metrics::RunSummary;
use wmr_nav::mission::{self, Mission, MissionResult, MissionSummary};
use wmr_nav::sim::{Log, Scenario, TrackConfig};
use wmr_nav::traj::Figure8;
use wmr_nav_report::html::{Better, MetricRow};
use wmr_nav_report::{MetricsTable, Report, Section};

/// Arguments of `wmr-nav demo`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Output folder (created): report.html, figures (SVG, PNG), CSV logs, summary.json.
    #[arg(long, value_name = "DIR", default_value = "wmr-nav-demo")]
    pub out: PathBuf,
    /// Run Example 2 on this building map (ROS YAML or Moving AI .map) instead of the built-in
    /// floor; start, goal and a corridor-closing obstacle are chosen automatically unless given.
    #[arg(long, value_name = "FILE")]
    pub map: Option<String>,
    /// Example 2 start `X,Y[,THETA]`, world metres.
    #[arg(long, allow_hyphen_values = true)]
    pub start: Option<String>,
    /// Example 2 goal `X,Y`, world metres.
    #[arg(long, allow_hyphen_values = true)]
    pub goal: Option<String>,
    #[command(flatten)]
    pub map_args: MapArgs,
}

const TRAJECTORIES: [&str; 2] = ["figure8", "figure8-fast"];
const SCENARIOS: [Scenario; 2] = [Scenario::Nominal, Scenario::All];

struct Example1 {
    runs: Vec<(String, Scenario, ControllerKind, Log, Metrics)>,
}

struct Example2 {
    mission: Mission,
    results: Vec<(ControllerKind, MissionResult)>,
    name: String,
}

/// Runs the command.
pub fn run(g: &GlobalArgs, a: Args) -> anyhow::Result<ExitCode> {
    let t0 = Instant::now();
    let mut config = common::load_config(g)?;
    a.map_args.merge_into(&mut config.map);
    let track = config.track();
    let out = a.out.clone();
    common::ensure_out_dir(&out)?;
    let (ex1_dir, ex2_dir) = (out.join("example1"), out.join("example2"));
    common::ensure_out_dir(&ex1_dir)?;
    common::ensure_out_dir(&ex2_dir)?;

    let bar = common::progress_bar("demo");
    bar.set_message("Example 1: eight-shaped trajectory, 3 controllers x 2 scenarios x 2 eights");
    let ex1 = example1(&track)?;
    bar.set_message("Example 2: navigation mission");
    let spec = MissionSpec {
        map: a.map.as_deref().unwrap_or(wmr_nav::map::floor::FLOOR_SPEC),
        start: a.start.as_deref(),
        goal: a.goal.as_deref(),
        example2: true,
        ..MissionSpec::default()
    };
    let mission = mission_spec::build(&spec, &config)?;
    let results: Vec<(ControllerKind, MissionResult)> = ControllerKind::ALL
        .par_iter()
        .map(|&k| {
            let mut m = mission.clone();
            m.params.controller = k;
            mission::run(&m, |_| {}).map(|r| (k, r))
        })
        .collect::<Result<_, _>>()?;
    let ex2 = Example2 {
        mission,
        results,
        name: a.map.clone().unwrap_or_else(|| "the built-in floor".to_string()),
    };
    bar.set_message("writing figures, logs and the report");
    write_example1(&ex1_dir, &ex1)?;
    write_example2(&ex2_dir, &ex2)?;
    let report = build_report(&ex1, &ex2, &config, t0.elapsed().as_secs_f64())?;
    report.write(out.join("report.html")).context("report.html")?;
    let summary = summary(&ex1, &ex2);
    common::write_atomic(
        &out.join("summary.json"),
        serde_json::to_string_pretty(&summary)?.as_bytes(),
    )?;
    bar.finish_and_clear();

    if g.json {
        outln!("{}", serde_json::to_string(&summary)?);
    } else {
        print_summary(&ex1, &ex2)?;
        outln!("\nreport: {}", out.join("report.html").display());
        outln!("done in {:.1} s", t0.elapsed().as_secs_f64());
    }
    let ok = ex2.results.iter().any(|(k, r)| *k == ControllerKind::Tsk && r.reached_goal);
    Ok(if ok { ExitCode::SUCCESS } else { ExitCode::from(1) })
}

fn example1(track: &TrackConfig) -> anyhow::Result<Example1> {
    let jobs: Vec<(&str, Scenario, ControllerKind)> = TRAJECTORIES
        .iter()
        .flat_map(|&t| {
            SCENARIOS.iter().flat_map(move |&s| ControllerKind::ALL.iter().map(move |&k| (t, s, k)))
        })
        .collect();
    let runs = jobs
        .par_iter()
        .map(|&(t, s, k)| {
            let traj = Figure8::named(t).unwrap_or_else(Figure8::paper);
            let log = wmr_nav::sim::run(&traj, t, k, s, track)?;
            let m = Metrics::of(&log);
            Ok((t.to_string(), s, k, log, m))
        })
        .collect::<anyhow::Result<Vec<_>>>()?;
    Ok(Example1 { runs })
}

fn log_name(t: &str, s: Scenario, k: ControllerKind) -> String {
    format!("{t}_{}_{}", s.name(), k.name())
}

fn write_example1(dir: &Path, ex: &Example1) -> anyhow::Result<()> {
    for (t, s, k, log, _) in &ex.runs {
        common::write_log(&dir.join(format!("{}.csv", log_name(t, *s, *k))), log)?;
    }
    for t in TRAJECTORIES {
        for s in SCENARIOS {
            let runs = select(ex, t, s);
            let stem = format!("{t}_{}", s.name());
            figures::save(
                &figures::paths_figure(
                    &format!("Reference and actual paths: {t}, {}", s.name()),
                    &runs,
                ),
                dir,
                &format!("{stem}_paths"),
            )?;
            figures::save(
                &figures::errors_figure(&format!("Tracking errors: {t}, {}", s.name()), &runs),
                dir,
                &format!("{stem}_errors"),
            )?;
            figures::save(
                &figures::velocities_figure(&format!("Velocities: {t}, {}", s.name()), &runs),
                dir,
                &format!("{stem}_velocities"),
            )?;
            if let Some((_, log)) = runs.iter().find(|(n, _)| *n == "tsk") {
                figures::save(
                    &figures::commands_figure(&format!("TSK commands: {t}, {}", s.name()), log),
                    dir,
                    &format!("{stem}_tsk_commands"),
                )?;
                if let Some(f) = figures::adaptive_figure(
                    &format!("TSK adaptive parameters: {t}, {}", s.name()),
                    log,
                ) {
                    figures::save(&f, dir, &format!("{stem}_tsk_adaptive"))?;
                }
            }
        }
    }
    Ok(())
}

fn select<'a>(ex: &'a Example1, t: &str, s: Scenario) -> Vec<(&'static str, &'a Log)> {
    ex.runs.iter().filter(|r| r.0 == t && r.1 == s).map(|r| (r.2.name(), &r.3)).collect()
}

fn write_example2(dir: &Path, ex: &Example2) -> anyhow::Result<()> {
    for (k, r) in &ex.results {
        common::write_log(&dir.join(format!("log_{}.csv", k.name())), &r.log)?;
    }
    if let Some((_, r)) = ex.results.iter().find(|(k, _)| *k == ControllerKind::Tsk) {
        figures::save(
            &figures::mission_map(
                &ex.mission,
                r,
                "Example 2: planned, replanned and actual paths (TSK)",
            )?,
            dir,
            "map",
        )?;
        figures::save(
            &figures::commands_figure("Example 2: commands (TSK)", &r.log),
            dir,
            "tsk_commands",
        )?;
    }
    let runs: Vec<(&str, &Log)> = ex.results.iter().map(|(k, r)| (k.name(), &r.log)).collect();
    figures::save(&figures::errors_figure("Example 2: tracking errors", &runs), dir, "errors")?;
    figures::save(&figures::velocities_figure("Example 2: velocities", &runs), dir, "velocities")?;
    Ok(())
}

fn metrics_table(caption: &str, runs: &[(&str, &Metrics)]) -> MetricsTable {
    let cols: Vec<String> = runs.iter().map(|(n, _)| (*n).to_string()).collect();
    let row = |label: &str, unit: &str, f: &dyn Fn(&Metrics) -> f64| {
        let v: Vec<f64> = runs.iter().map(|(_, m)| f(m)).collect();
        MetricRow::from_values(label, unit, &v).better(Better::Lower)
    };
    let mut t = MetricsTable::new(caption, cols)
        .with_row(row("RMS position error", "mm", &|m| m.rms_position_error_m * 1e3))
        .with_row(row("max position error", "mm", &|m| m.max_position_error_m * 1e3))
        .with_row(row("final position error", "mm", &|m| m.final_position_error_m * 1e3))
        .with_row(row("RMS heading error", "mrad", &|m| m.rms_heading_error_rad * 1e3))
        .with_row(row("RMS linear velocity error", "mm/s", &|m| {
            m.rms_linear_velocity_error_mps * 1e3
        }))
        .with_row(row("RMS angular velocity error", "mrad/s", &|m| {
            m.rms_angular_velocity_error_radps * 1e3
        }))
        .with_row(row("IAE position", "m s", &|m| m.iae_position))
        .with_row(row("chattering of v_d (total variation)", "m/s", &|m| m.chattering_v))
        .with_row(row("saturated samples", "", &|m| m.saturation_count as f64));
    t.highlight_best = true;
    t
}

fn build_report(
    ex1: &Example1,
    ex2: &Example2,
    config: &Config,
    elapsed: f64,
) -> anyhow::Result<Report> {
    let tsk = ex2.results.iter().find(|(k, _)| *k == ControllerKind::Tsk).map(|(_, r)| r);
    let find = |t: &str, s: Scenario, k: ControllerKind| {
        ex1.runs.iter().find(|r| r.0 == t && r.1 == s && r.2 == k).map(|r| r.4)
    };
    let mm = |m: Option<Metrics>| {
        m.map(|m| format!("{:.3} mm", m.rms_position_error_m * 1e3)).unwrap_or_default()
    };
    let mut report = Report::new("wmr-nav: hybrid intelligent navigation of a wheeled mobile robot")
        .subtitle("The two examples of Li, Chien, Wang and Kao (Int. J. Fuzzy Syst. 2016), simulated: improved D* Lite with the wall-clearance band, path-to-trajectory conversion, kinematic backstepping (5) and the adaptive TSK fuzzy dynamic controller (19)-(22) on a Pioneer 3-DX model (6).")
        .summary("Example 1, figure8 / nominal, TSK RMS error", mm(find("figure8", Scenario::Nominal, ControllerKind::Tsk)))
        .summary("Example 1, figure8 / nominal, kinematic-only", mm(find("figure8", Scenario::Nominal, ControllerKind::Kinematic)));
    if let Some(r) = tsk {
        report = report
            .summary("Example 2, TSK", r.reason.to_string())
            .summary("Example 2 replans / collisions", format!("{} / {}", r.replans, r.collisions))
            .summary("Example 2 distance", format!("{:.1} m in {:.0} s", r.distance_m, r.time_s));
    }
    let s1 = example1_section(ex1)?;
    let s2 = example2_section(ex2, tsk)?;
    let s3 = Section::new("Configuration")
        .paragraph("The configuration this run used, every key under its documentation (wmr-nav config prints the defaults; --config FILE overrides any of them).")
        .code("config.toml", config.annotated());
    Ok(report
        .section(s1)
        .section(s2)
        .section(s3)
        .footer(format!("Generated by wmr-nav {} in {elapsed:.1} s.", env!("CARGO_PKG_VERSION"))))
}

/// The report's section on Example 1: figures and metrics per eight and scenario.
fn example1_section(ex1: &Example1) -> anyhow::Result<Section> {
    let mut s1 = Section::new("Example 1: the eight-shaped trajectory").paragraph(
        "The reference of eqs. (35)-(36): two circles of radius 0.775 m, one eight in 240 s (v_r = 4.06 cm/s), starting at the origin heading along +x. Beyond the paper, figure8-fast runs the same shape with 20 s per circle (two eights, v_r = 0.24 m/s), made feasible for the Pioneer: it starts from rest with a 2 s speed-up, and quintic blends within 0.15 m of the junctions (at most 0.62 mm from the circles) keep w_r continuous where the circles meet. Three dynamic controllers share one kinematic gain set: kinematic (V_d = V_c, the baseline the paper argues against), inverse-dynamics (exact inversion of (6) with the nominal 2008 Pioneer parameters) and the paper's adaptive TSK controller. Scenario \"all\" combines parameter mismatch (the plant uses the 2018 identified set), a payload change, disturbances on (6) and encoder noise.",
    );
    for t in TRAJECTORIES {
        for s in SCENARIOS {
            let runs = select(ex1, t, s);
            let ms: Vec<(&str, &Metrics)> = ex1
                .runs
                .iter()
                .filter(|r| r.0 == t && r.1 == s)
                .map(|r| (r.2.name(), &r.4))
                .collect();
            s1 = s1.subheading(format!("{t}, scenario {}", s.name()));
            s1 = s1.figure(
                &figures::paths_figure(
                    &format!("Reference and actual paths ({t}, {})", s.name()),
                    &runs,
                ),
                "Reference (dashed) and actual paths (ground truth), like the paper's Fig. 7.",
            )?;
            s1 = s1.figure(&figures::errors_figure(&format!("Tracking errors ({t}, {})", s.name()), &runs), "Position errors e_x, e_y and heading error e_θ (reference minus ground truth), like Fig. 9.")?;
            s1 = s1.figure(
                &figures::velocities_figure(&format!("Velocities ({t}, {})", s.name()), &runs),
                "Linear and angular velocity against v_r, ω_r, like Fig. 10.",
            )?;
            s1 = s1.metrics(metrics_table(
                &format!("Tracking metrics, {t} / {} (best in bold)", s.name()),
                &ms,
            ));
        }
    }
    if let Some(r) = ex1
        .runs
        .iter()
        .find(|r| r.0 == "figure8-fast" && r.1 == Scenario::All && r.2 == ControllerKind::Tsk)
    {
        if let Some(f) =
            figures::adaptive_figure("TSK adaptive parameters (figure8-fast, all)", &r.3)
        {
            s1 = s1.figure(&f, "The blended estimates A-hat and B-hat of the virtual linearized system (13) under update laws (21)-(22); the payload change shows as a step in the plant.")?;
        }
    }
    Ok(s1)
}

/// The report's section on Example 2: the mission map, errors, velocities and results.
fn example2_section(ex2: &Example2, tsk: Option<&MissionResult>) -> anyhow::Result<Section> {
    let mut s2 = Section::new("Example 2: navigation with replanning").paragraph(format!(
        "The long run of Example 2 on {}: the improved D* Lite plans on the map with the paper's band cost (+1 cell length for each cell entered outside the ring 0.4-0.8 m from the walls), the path becomes a smooth trajectory within the robot's limits, the robot's laser senses obstacles the map does not show, D* Lite updates only the affected vertices and replans from the robot's cell, and the odometry (with tyre-wear drift) is corrected at known points. One obstacle closes a hallway of the first plan completely.",
        ex2.name
    ));
    if let Some(r) = tsk {
        s2 = s2.figure(&figures::mission_map(&ex2.mission, r, "Planned, replanned and actual paths (TSK)")?, "The map the robot knows, the obstacles it discovers (orange), the first plan, every replanned path and the actual (ground-truth) trajectory, like Figs. 14-15.")?;
    }
    let runs: Vec<(&str, &Log)> = ex2.results.iter().map(|(k, r)| (k.name(), &r.log)).collect();
    s2 = s2.figure(&figures::errors_figure("Tracking errors during the mission", &runs), "e_x, e_y, e_θ against the reference in force (reference minus ground truth), like Fig. 16; a replan restarts the reference at the robot's estimated pose.")?;
    s2 = s2.figure(
        &figures::velocities_figure("Velocities during the mission", &runs),
        "v and ω against the reference, like Fig. 17.",
    )?;
    let cols: Vec<String> = ex2.results.iter().map(|(k, _)| k.name().to_string()).collect();
    let vals = |f: &dyn Fn(&MissionResult) -> f64| {
        ex2.results.iter().map(|(_, r)| f(r)).collect::<Vec<f64>>()
    };
    let mut t2 = MetricsTable::new("Mission results per dynamic controller", cols)
        .with_row(
            MetricRow::from_values(
                "reached the goal (1 = yes)",
                "",
                &vals(&|r| f64::from(u8::from(r.reached_goal))),
            )
            .better(Better::Higher),
        )
        .with_row(
            MetricRow::from_values(
                "final distance to goal",
                "m",
                &vals(&|r| r.final_goal_distance_m),
            )
            .better(Better::Lower),
        )
        .with_row(
            MetricRow::from_values("collisions", "", &vals(&|r| f64::from(r.collisions)))
                .better(Better::Lower),
        )
        .with_row(MetricRow::from_values("replans", "", &vals(&|r| f64::from(r.replans))))
        .with_row(MetricRow::from_values("distance travelled", "m", &vals(&|r| r.distance_m)))
        .with_row(
            MetricRow::from_values("mission time", "s", &vals(&|r| r.time_s)).better(Better::Lower),
        )
        .with_row(
            MetricRow::from_values(
                "RMS position error (ground truth)",
                "m",
                &vals(&|r| r.metrics.rms_position_error_m),
            )
            .better(Better::Lower),
        )
        .with_row(
            MetricRow::from_values(
                "RMS error against the estimate",
                "m",
                &vals(&|r| r.metrics.rms_estimate_error_m),
            )
            .better(Better::Lower),
        )
        .with_row(
            MetricRow::from_values(
                "mean planning time per compute",
                "ms",
                &vals(&|r| r.planning_ms.iter().sum::<f64>() / r.planning_ms.len().max(1) as f64),
            )
            .better(Better::Lower),
        );
    t2.highlight_best = true;
    s2 = s2.metrics(t2);
    if let Some(r) = tsk {
        s2 = s2.key_values([
            ("why the run ended (TSK)".to_string(), r.reason.to_string()),
            ("odometry corrections".to_string(), r.corrections.len().to_string()),
            (
                "cells found blocked that the map showed free".to_string(),
                r.discovered_obstacles.len().to_string(),
            ),
            (
                "planning times (ms)".to_string(),
                r.planning_ms.iter().map(|v| format!("{v:.2}")).collect::<Vec<_>>().join(", "),
            ),
        ]);
    }
    Ok(s2)
}

/// One mission of Example 2 in `summary.json`.
#[derive(serde::Serialize)]
struct ControllerMission {
    controller: &'static str,
    #[serde(flatten)]
    summary: MissionSummary,
}

/// What `summary.json` holds and `--json` prints.
#[derive(serde::Serialize)]
struct DemoSummary {
    example1: Vec<RunSummary>,
    example2: Vec<ControllerMission>,
    example2_map: String,
}

fn summary(ex1: &Example1, ex2: &Example2) -> DemoSummary {
    DemoSummary {
        example1: ex1.runs.iter().map(|(_, _, _, log, m)| RunSummary::new(log, *m, None)).collect(),
        example2: ex2
            .results
            .iter()
            .map(|(k, r)| ControllerMission { controller: k.name(), summary: r.summary() })
            .collect(),
        example2_map: ex2.name.clone(),
    }
}

fn print_summary(ex1: &Example1, ex2: &Example2) -> anyhow::Result<()> {
    outln!("Example 1: RMS position error, mm");
    outln!(
        "{:<14} {:<9} {:>22} {:>22} {:>22}",
        "trajectory",
        "scenario",
        "kinematic",
        "inverse-dynamics",
        "tsk"
    );
    for t in TRAJECTORIES {
        for s in SCENARIOS {
            let cell = |k: ControllerKind| {
                ex1.runs
                    .iter()
                    .find(|r| r.0 == t && r.1 == s && r.2 == k)
                    .map(|r| format!("{:.3}", r.4.rms_position_error_m * 1e3))
                    .unwrap_or_default()
            };
            outln!(
                "{:<14} {:<9} {:>22} {:>22} {:>22}",
                t,
                s.name(),
                cell(ControllerKind::Kinematic),
                cell(ControllerKind::InverseDynamics),
                cell(ControllerKind::Tsk)
            );
        }
    }
    outln!("\nExample 2 on {}:", ex2.name);
    outln!(
        "{:<17} {:>7} {:>10} {:>8} {:>10} {:>8} {:>12}  reason",
        "controller",
        "reached",
        "collisions",
        "replans",
        "distance",
        "time",
        "RMS error"
    );
    for (k, r) in &ex2.results {
        outln!(
            "{:<17} {:>7} {:>10} {:>8} {:>8.1} m {:>6.0} s {:>10.3} m  {}",
            k.name(),
            if r.reached_goal { "yes" } else { "no" },
            r.collisions,
            r.replans,
            r.distance_m,
            r.time_s,
            r.metrics.rms_position_error_m,
            r.reason
        );
    }
    Ok(())
}
