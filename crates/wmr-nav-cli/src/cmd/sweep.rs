//! `wmr-nav sweep`: a Monte Carlo sweep of `wmr_nav_bench::sweep` (seeds x trajectories or maps
//! x scenarios x controllers x plants), with a progress bar on stderr; `--shard K/N` runs one
//! slice of the run list; `wmr-nav sweep merge DIR...` joins the slices' folders.

use crate::common::{GlobalArgs, MapArgs};
use crate::mission_spec::MissionSpec;
use anyhow::Context;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use wmr_nav::control::ControllerKind;
use wmr_nav::sim::{PlantModel, Scenario};
use wmr_nav::traj::{load_csv, Figure8, Trajectory};
use wmr_nav_bench::sweep::{self, Manifest, MissionRunner, Runner, Shard, Summary, SweepSpec};
use wmr_nav_bench::sweep::{TargetKind, TrackRunner};

/// Options of `wmr-nav sweep`.
#[derive(Debug, clap::Args)]
#[command(args_conflicts_with_subcommands = true)]
pub struct Args {
    /// `merge DIR...`: join the folders of a sharded sweep.
    #[command(subcommand)]
    pub merge: Option<Sub>,
    /// Trajectories, comma-separated (figure8, figure8-fast, figure8-fast-raw or CSV files).
    /// Default figure8-fast (unless --maps is given).
    #[arg(long, value_name = "LIST", conflicts_with = "maps")]
    pub trajectories: Option<String>,
    /// Maps instead of trajectories, comma-separated (builtin:floor, ROS YAML or Moving AI
    /// files): Example 2 missions with an obstacle closing a corridor of the first plan.
    #[arg(long, value_name = "LIST")]
    pub maps: Option<String>,
    /// Scenarios, comma-separated (nominal, mismatch, payload, disturbance, noise, offset, all).
    #[arg(long, value_name = "LIST", default_value = "nominal,all")]
    pub scenarios: String,
    /// Controllers, comma-separated; the summary pairs every controller with each listed after it.
    #[arg(long, value_name = "LIST", default_value = "tsk,adaptive,inverse-dynamics,kinematic")]
    pub controllers: String,
    /// Plant models, comma-separated (see `[plant] model`).
    #[arg(long, value_name = "LIST", default_value = "velocity-model")]
    pub plant: String,
    /// Seeds: N, A-B or a comma-separated list of both.
    #[arg(long, value_name = "LIST", default_value = "1-10")]
    pub seeds: String,
    /// Scale every plant parameter by an independent uniform factor in [1 - S, 1 + S] per seed
    /// (default: `[plant] param_spread` of the configuration).
    #[arg(long, value_name = "S")]
    pub param_spread: Option<f64>,
    /// Run only the K-th of N slices of the run list (runs i with i mod N = K - 1); needs --out.
    #[arg(long, value_name = "K/N")]
    pub shard: Option<String>,
    /// Output folder: runs.csv and sweep.json; for a whole sweep also summary.json, box plots
    /// and index.html.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Map-loading flags for --maps.
    #[command(flatten)]
    pub map: MapArgs,
}

/// `wmr-nav sweep merge`.
#[derive(Debug, clap::Subcommand)]
pub enum Sub {
    /// Join the output folders of the shards of one sweep into its summary.
    Merge {
        /// The shards' output folders.
        #[arg(required = true, value_name = "DIR")]
        dirs: Vec<PathBuf>,
        /// Where to write the merged sweep (runs, summary, figures, page).
        #[arg(long, value_name = "DIR")]
        out: Option<PathBuf>,
    },
}

fn list<T>(s: &str, parse: impl Fn(&str) -> anyhow::Result<T>) -> anyhow::Result<Vec<T>> {
    s.split(',').map(|x| parse(x.trim())).collect()
}

fn spec(g: &GlobalArgs, a: &Args) -> anyhow::Result<SweepSpec> {
    let config = crate::common::load_config(g)?;
    let (kind, targets) = match &a.maps {
        Some(m) => (TargetKind::Map, list(m, |s| Ok(s.to_string()))?),
        None => {
            let t = a.trajectories.as_deref().unwrap_or("figure8-fast");
            (TargetKind::Trajectory, list(t, |s| Ok(s.to_string()))?)
        }
    };
    let spec = SweepSpec {
        kind,
        targets,
        scenarios: list(&a.scenarios, |s| Ok(s.parse::<Scenario>()?))?,
        controllers: list(&a.controllers, |s| Ok(s.parse::<ControllerKind>()?))?,
        plants: list(&a.plant, |s| Ok(PlantModel::from_name(s)?))?,
        seeds: sweep::parse_seeds(&a.seeds)?,
        param_spread: a.param_spread.unwrap_or(config.plant.param_spread),
    };
    spec.validate()?;
    Ok(spec)
}

fn trajectory(name: &str) -> anyhow::Result<Box<dyn Trajectory + Send + Sync>> {
    Ok(match Figure8::named(name) {
        Some(f) => Box::new(f),
        None if !Path::new(name).exists() => anyhow::bail!(
            "trajectory `{name}`: not figure8, figure8-fast or figure8-fast-raw, and no such file"
        ),
        None => Box::new(load_csv(Path::new(name))?),
    })
}

fn runner(g: &GlobalArgs, a: &Args, spec: &SweepSpec) -> anyhow::Result<Box<dyn Runner>> {
    let mut config = crate::common::load_config(g)?;
    if spec.kind == TargetKind::Trajectory {
        let trajectories = spec.targets.iter().map(|t| trajectory(t)).collect::<Result<_, _>>()?;
        return Ok(Box::new(TrackRunner { cfg: config.track(), trajectories }));
    }
    a.map.merge_into(&mut config.map);
    let missions = spec
        .targets
        .iter()
        .map(|m| {
            let ms = MissionSpec { map: m, example2: true, ..MissionSpec::default() };
            crate::mission_spec::build(&ms, &config).with_context(|| format!("map {m}"))
        })
        .collect::<anyhow::Result<_>>()?;
    Ok(Box::new(MissionRunner { missions }))
}

/// Runs the command.
pub fn run(g: &GlobalArgs, a: Args) -> anyhow::Result<ExitCode> {
    if let Some(Sub::Merge { dirs, out }) = &a.merge {
        return merge(g, dirs, out.as_deref());
    }
    let spec = spec(g, &a)?;
    let shard = a.shard.as_deref().map(Shard::parse).transpose()?.unwrap_or(Shard::WHOLE);
    if shard != Shard::WHOLE && a.out.is_none() {
        anyhow::bail!("--shard needs --out DIR (the shard's runs are its output)");
    }
    if let Some(dir) = &a.out {
        crate::common::ensure_out_dir(dir)?;
    }
    let runner = runner(g, &a, &spec)?;
    let manifest = Manifest::new(&spec, shard);
    let bar = indicatif::ProgressBar::new(manifest.runs_here as u64);
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "sweep {bar:40} {pos}/{len} runs {elapsed} (eta {eta})",
        )
        .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    let records = sweep::execute(&spec, shard, runner.as_ref(), &|_| bar.inc(1))?;
    bar.finish_and_clear();
    if let Some(dir) = &a.out {
        wmr_nav_report::sweep::write_runs(dir, &manifest, &records)?;
    }
    if shard != Shard::WHOLE {
        if g.json {
            let out = a.out.as_ref().map(|d| d.display().to_string());
            let v = serde_json::json!({ "runs": records.len(), "shard": format!("{}/{}", shard.k, shard.n), "out": out });
            outln!("{v}");
        } else {
            outln!(
                "shard {}/{}: {} of {} runs written; join the shards with `wmr-nav sweep merge`",
                shard.k,
                shard.n,
                records.len(),
                spec.len()
            );
        }
        return Ok(ExitCode::SUCCESS);
    }
    finish(g, &spec, &records, a.out.as_deref())
}

fn merge(g: &GlobalArgs, dirs: &[PathBuf], out: Option<&Path>) -> anyhow::Result<ExitCode> {
    let parts = dirs.iter().map(|d| sweep::read_part(d)).collect::<Result<Vec<_>, _>>()?;
    let (spec, records) = sweep::merge(&parts)?;
    if let Some(dir) = out {
        crate::common::ensure_out_dir(dir)?;
        wmr_nav_report::sweep::write_runs(dir, &Manifest::new(&spec, Shard::WHOLE), &records)?;
    }
    finish(g, &spec, &records, out)
}

fn finish(
    g: &GlobalArgs,
    spec: &SweepSpec,
    records: &[sweep::RunRecord],
    out: Option<&Path>,
) -> anyhow::Result<ExitCode> {
    let summary = sweep::summarise(spec, records);
    if let Some(dir) = out {
        wmr_nav_report::sweep::write_summary(dir, spec, records, &summary)?;
    }
    if g.json {
        outln!("{}", serde_json::to_string(&summary)?);
    } else {
        print(spec, &summary)?;
    }
    Ok(ExitCode::SUCCESS)
}

fn print(spec: &SweepSpec, s: &Summary) -> anyhow::Result<()> {
    let key = spec.kind.key();
    outln!("{} runs", s.runs);
    outln!(
        "{:<16} {:<18} {:<12} {:<17} {:>5} {:>8} {:>10} {:>10} {:>10} {:>10} {:>10}",
        "plant",
        key,
        "scenario",
        "controller",
        "runs",
        "success",
        "RMS med mm",
        "mean mm",
        "p95 mm",
        "est med mm",
        "drift mm"
    );
    for c in &s.cells {
        outln!(
            "{:<16} {:<18} {:<12} {:<17} {:>5} {:>8.2} {:>10.3} {:>10.3} {:>10.3} {:>10.3} {:>10.3}",
            c.plant.name(),
            c.target.name(),
            c.scenario.name(),
            c.controller.name(),
            c.runs,
            c.success_rate,
            1e3 * c.rms_median_m,
            1e3 * c.rms_mean_m,
            1e3 * c.rms_p95_m,
            1e3 * c.estimate_rms_median_m,
            1e3 * c.odometry_rms_median_m
        );
    }
    // Why runs that did not end as planned ended (missions at the goal and tracking runs are
    // left out).
    let ends = |c: &wmr_nav_bench::sweep::summary::Cell| {
        let other: Vec<String> = c
            .stops
            .iter()
            .filter(|(k, _)| !matches!(k.as_str(), "goal_reached" | "completed"))
            .map(|(k, n)| format!("{k} {n}"))
            .collect();
        other.join(", ")
    };
    if s.cells.iter().any(|c| !ends(c).is_empty()) {
        outln!("\nRuns that ended otherwise, by reason");
        for c in s.cells.iter().filter(|c| !ends(c).is_empty()) {
            outln!(
                "{:<16} {:<18} {:<12} {:<17} {}",
                c.plant.name(),
                c.target.name(),
                c.scenario.name(),
                c.controller.name(),
                ends(c)
            );
        }
    }
    outln!(
        "\nPaired RMS ratios a / b over seeds: median [bootstrap 95 % interval], win rate of a; \
         then the same of the estimate-relative RMS"
    );
    for p in &s.pairs {
        outln!(
            "{:<16} {:<18} {:<12} {:>17} / {:<17} {:>6.3} [{:.3}, {:.3}]  {:.2}   est {:>6.3} [{:.3}, {:.3}]  {:.2}",
            p.plant.name(),
            p.target.name(),
            p.scenario.name(),
            p.a.name(),
            p.b.name(),
            p.median_ratio,
            p.ci95[0],
            p.ci95[1],
            p.win_rate,
            p.estimate_median_ratio,
            p.estimate_ci95[0],
            p.estimate_ci95[1],
            p.estimate_win_rate
        );
    }
    Ok(())
}
