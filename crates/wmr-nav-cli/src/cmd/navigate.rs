//! `wmr-nav navigate`: the whole mission of the paper's Example 2.

use crate::common::{self, GlobalArgs, MapArgs};
use crate::mission_spec::{self, MissionSpec};
use std::path::PathBuf;
use std::process::ExitCode;
use wmr_nav::config::Config;
use wmr_nav::control::ControllerKind;
use wmr_nav::cost::CostMode;
use wmr_nav::sim::Scenario;

/// Arguments of `wmr-nav navigate`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// What the robot knows: a ROS YAML, a Moving AI .map, or builtin:floor (or `--map-bag`).
    #[arg(long, value_name = "FILE|builtin:floor", required_unless_present = "map_bag")]
    pub map: Option<String>,
    /// Start, `X,Y[,THETA]` in world metres (and rad); default heading: along the first segment.
    #[arg(long, allow_hyphen_values = true)]
    pub start: Option<String>,
    /// Goal, `X,Y` in world metres.
    #[arg(long, allow_hyphen_values = true)]
    pub goal: Option<String>,
    /// What is really there (same size, resolution and origin as the map); default: the map.
    #[arg(long, value_name = "FILE")]
    pub world: Option<String>,
    /// Dynamic controller (default from the config: tsk).
    #[arg(long)]
    pub controller: Option<String>,
    /// Scenario of the plant (default from the config: nominal).
    #[arg(long)]
    pub scenario: Option<String>,
    /// Cost layer (default band, on every kind of map: the robot needs clearance from the walls).
    #[arg(long)]
    pub cost: Option<CostMode>,
    /// Folder for log.csv, summary.json and the figures.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    #[command(flatten)]
    pub map_args: MapArgs,
    #[command(flatten)]
    pub map_bag: crate::bags::MapBagArgs,
    #[command(flatten)]
    pub bag: crate::bags::BagArgs,
}

/// Merges the mission flags into the configuration.
pub fn merge_flags(a: &Args, config: &mut Config) -> anyhow::Result<()> {
    a.map_args.merge_into(&mut config.map);
    if let Some(c) = &a.controller {
        config.mission.controller = c.parse::<ControllerKind>()?;
    }
    if let Some(s) = &a.scenario {
        config.mission.scenario = s.parse::<Scenario>()?;
    }
    if let Some(mode) = a.cost {
        config.cost.mode = Some(mode);
    }
    Ok(())
}

/// Runs the command.
pub fn run(g: &GlobalArgs, a: Args) -> anyhow::Result<ExitCode> {
    let mut config = common::load_config(g)?;
    merge_flags(&a, &mut config)?;
    let grid = a.map_bag.load(&config.map)?;
    let bag_name = a.map_bag.map_bag.as_ref().map(|d| d.display().to_string());
    let spec = MissionSpec {
        map: a.map.as_deref().or(bag_name.as_deref()).unwrap_or_default(),
        grid,
        world: a.world.as_deref(),
        start: a.start.as_deref(),
        goal: a.goal.as_deref(),
        example2: false,
    };
    let m = mission_spec::build(&spec, &config)?;
    if let Some(dir) = &a.out {
        common::ensure_out_dir(dir)?;
    }
    let bar = common::progress_bar("navigate");
    let progress = |t: f64| bar.set_message(format!("t = {t:.0} s"));
    let r = crate::bags::run_mission(&m, a.bag.bag.as_deref(), progress)?;
    bar.finish_and_clear();
    let summary = r.summary();
    if let Some(dir) = &a.out {
        wmr_nav_report::figures::mission_outputs(dir, &m, &r, &summary)?;
    }
    if g.json {
        outln!("{}", serde_json::to_string(&summary)?);
    } else {
        let resumed = match r.resumes {
            0 => String::new(),
            n => format!(" | set out again after {n} scan stop{}", if n == 1 { "" } else { "s" }),
        };
        outln!(
            "{}: {} | {:.1} m in {:.1} s | replans {}{resumed} | collisions {} | RMS tracking error {:.3} m",
            if r.reached_goal { "reached the goal" } else { "did not reach the goal" },
            r.reason,
            r.distance_m,
            r.time_s,
            r.replans,
            r.collisions,
            r.metrics.rms_position_error_m
        );
    }
    Ok(if r.reached_goal { ExitCode::SUCCESS } else { ExitCode::from(1) })
}
