//! `wmr-nav track`: tracks a reference trajectory in simulation and reports the metrics.

use crate::common::GlobalArgs;
use anyhow::Context;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use wmr_nav::control::ControllerKind;
use wmr_nav::metrics::{Metrics, RunSummary};
use wmr_nav::sim::{Scenario, TrackConfig};
use wmr_nav::traj::{load_csv, Figure8, Trajectory};

/// Arguments of `wmr-nav track`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The reference: `figure8` (the paper's eight, 240 s), `figure8-fast` (20 s per circle, two
    /// eights, from rest, curvature-continuous junctions, 81 s), `figure8-fast-raw` (the same at
    /// full speed from t = 0 with w_r jumps, 80 s), or a CSV file with columns t,x,y,theta,v,omega.
    #[arg(long, value_name = "figure8|figure8-fast|figure8-fast-raw|FILE.csv")]
    pub trajectory: String,
    /// Dynamic controller: kinematic, inverse-dynamics or tsk.
    #[arg(long, default_value = "tsk")]
    pub controller: String,
    /// Scenario: nominal, mismatch, payload, disturbance, noise, offset or all.
    #[arg(long, default_value = "nominal")]
    pub scenario: String,
    /// Folder for log.csv (every signal, one row per controller sample) and summary.json.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    #[command(flatten)]
    pub bag: crate::bags::BagArgs,
}

/// The tables a tracking run uses (`[robot]`, `[kinematic]`, `[tsk]`, `[inverse_dynamics]`,
/// `[sim]`, `[scenario]`), with `--seed` applied.
pub fn load_track_config(g: &GlobalArgs) -> anyhow::Result<TrackConfig> {
    Ok(crate::common::load_config(g)?.track())
}

/// A trajectory by name or CSV path.
pub fn trajectory(name: &str) -> anyhow::Result<Box<dyn Trajectory>> {
    Ok(match Figure8::named(name) {
        Some(f) => Box::new(f),
        None if !Path::new(name).exists() => anyhow::bail!(
            "trajectory `{name}`: not figure8, figure8-fast or figure8-fast-raw, and no such file"
        ),
        None => Box::new(load_csv(Path::new(name))?),
    })
}

/// Runs the command.
pub fn run(g: &GlobalArgs, a: Args) -> anyhow::Result<ExitCode> {
    let kind: ControllerKind = a.controller.parse()?;
    let scenario: Scenario = a.scenario.parse()?;
    let cfg = load_track_config(g)?;
    let traj = trajectory(&a.trajectory)?;
    let log = wmr_nav::sim::run(traj.as_ref(), &a.trajectory, kind, scenario, &cfg)?;
    let m = Metrics::of(&log);
    let summary = RunSummary::new(&log, m, Some(cfg.sim.seed));
    if let Some(dir) = &a.bag.bag {
        crate::bags::record_track(dir, &log)?;
    }
    if let Some(dir) = &a.out {
        std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
        wmr_nav_report::figures::track_outputs(dir, &log, &summary)?;
    }
    if g.json {
        outln!("{}", serde_json::to_string(&summary)?);
    } else {
        outln!(
            "{} / {} / {}: {} samples, {:.1} s",
            log.trajectory,
            log.scenario,
            log.controller,
            m.samples,
            m.duration_s
        );
        outln!("  position error  RMS {:.3} mm, max {:.3} mm, final {:.3} mm (after transients: RMS {:.3} mm)",
            m.rms_position_error_m * 1e3, m.max_position_error_m * 1e3, m.final_position_error_m * 1e3,
            m.rms_position_error_feasible_m * 1e3);
        outln!("  heading error   RMS {:.4} rad", m.rms_heading_error_rad);
        outln!(
            "  velocity error  RMS {:.4} m/s, {:.4} rad/s",
            m.rms_linear_velocity_error_mps,
            m.rms_angular_velocity_error_radps
        );
        outln!(
            "  IAE {:.4} m s, ISE {:.3e} m^2 s, ITAE {:.3} m s^2",
            m.iae_position,
            m.ise_position,
            m.itae_position
        );
        outln!(
            "  vs odometry     RMS {:.3} mm (odometry's own error RMS {:.3} mm)",
            m.rms_estimate_error_m * 1e3,
            m.rms_odometry_error_m * 1e3
        );
        outln!("  effort {:.4} m^2/s, {:.4} rad^2/s; chattering {:.3} m/s, {:.3} rad/s; saturated samples {}",
            m.control_effort_v, m.control_effort_omega, m.chattering_v, m.chattering_omega, m.saturation_count);
        if let Some(dir) = &a.out {
            outln!("  wrote {}/log.csv and summary.json", dir.display());
        }
    }
    Ok(ExitCode::SUCCESS)
}
