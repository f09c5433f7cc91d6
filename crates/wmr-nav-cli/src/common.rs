//! What every command shares: global flags, error formatting, output helpers.

use std::path::PathBuf;

/// `println!` that returns a failed write as an error (`?`) instead of panicking, so that a
/// closed stdout ends the run quietly ([`is_broken_pipe`]).
macro_rules! outln {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        writeln!(std::io::stdout().lock(), $($arg)*)?
    }};
}

/// `print!` as [`outln!`] is `println!`.
macro_rules! out {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        write!(std::io::stdout().lock(), $($arg)*)?
    }};
}

/// A line on stdout from a progress callback, which cannot return an error: a failed write is
/// dropped here, and the command's next [`outln!`] reports it.
macro_rules! progress_ln {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        let _ = writeln!(std::io::stdout().lock(), $($arg)*);
    }};
}

/// True if the error is a write to a closed pipe (the reader of stdout went away).
pub fn is_broken_pipe(e: &anyhow::Error) -> bool {
    e.chain().any(|c| {
        c.downcast_ref::<std::io::Error>()
            .is_some_and(|io| io.kind() == std::io::ErrorKind::BrokenPipe)
    })
}

/// Flags every command takes.
#[derive(Debug, Clone, clap::Args)]
pub struct GlobalArgs {
    /// Print one JSON object on stdout (also on failure, with an `error` field).
    #[arg(long, global = true)]
    pub json: bool,
    /// Configuration file (TOML); `wmr-nav config` prints the defaults.
    #[arg(long, global = true, value_name = "FILE")]
    pub config: Option<PathBuf>,
    /// Seed for every random choice (noise, obstacles); a run is reproducible from it.
    #[arg(long, global = true, value_name = "N")]
    pub seed: Option<u64>,
}

/// An error and its causes on one line, separated by ": ".
pub fn one_line(e: &anyhow::Error) -> String {
    let mut parts: Vec<String> = Vec::new();
    for cause in e.chain() {
        let s = cause.to_string().replace('\n', " ");
        if !parts.iter().any(|p| p.contains(&s)) {
            parts.push(s);
        }
    }
    parts.join(": ")
}

use anyhow::{bail, Context};
use wmr_nav::config::Config;
use wmr_nav::cost::{CostLayer, CostMode, CostParams};
use wmr_nav::map::{MapParams, OccupancyGrid};
use wmr_nav::mission::Site;

/// Map-loading flags shared by `plan`, `navigate` and `demo`.
#[derive(Debug, Clone, Default, clap::Args)]
pub struct MapArgs {
    /// Coarser cell size to resample the map to, m (keeps every occupied pixel).
    #[arg(long, value_name = "M")]
    pub cell_size: Option<f64>,
    /// ROS maps: override the YAML's occupied_thresh (probability, 0..1).
    #[arg(long, value_name = "P")]
    pub occupied_thresh: Option<f64>,
    /// ROS maps: override the YAML's free_thresh (probability, 0..1).
    #[arg(long, value_name = "P")]
    pub free_thresh: Option<f64>,
    /// How unknown cells count for planning.
    #[arg(long, value_name = "blocked|free")]
    pub unknown: Option<UnknownArg>,
    /// Cell edge length for maps without one (Moving AI), m; default 1.
    #[arg(long, value_name = "M")]
    pub resolution: Option<f64>,
}

/// How unknown cells count.
#[derive(Debug, Clone, Copy, clap::ValueEnum)]
pub enum UnknownArg {
    /// Unknown cells are obstacles (default).
    Blocked,
    /// Unknown cells are free.
    Free,
}

impl MapArgs {
    /// Merges the flags that are given into the `[map]` table.
    pub fn merge_into(&self, map: &mut MapParams) {
        map.cell_size = self.cell_size.or(map.cell_size);
        map.occupied_thresh = self.occupied_thresh.or(map.occupied_thresh);
        map.free_thresh = self.free_thresh.or(map.free_thresh);
        map.resolution = self.resolution.or(map.resolution);
        match self.unknown {
            Some(UnknownArg::Blocked) => map.unknown_blocked = true,
            Some(UnknownArg::Free) => map.unknown_blocked = false,
            None => {}
        }
    }
}

/// Loads a map spec with the given parameters; the error names the map.
pub fn load_map(spec: &str, params: &MapParams) -> anyhow::Result<OccupancyGrid> {
    let grid = wmr_nav::map::load(spec, params).with_context(|| format!("map `{spec}`"))?;
    if grid.is_empty() {
        bail!("map `{spec}` has no cells");
    }
    Ok(grid)
}

/// True if the spec names a Moving AI map.
pub fn is_movingai(spec: &str) -> bool {
    spec.to_ascii_lowercase().ends_with(".map")
}

/// The cost mode of a one-shot plan: the flag, else the config's if it sets one, else `uniform`
/// for Moving AI maps (whose benchmark lengths are uniform-cost) and `band` otherwise.
pub fn plan_cost_mode(flag: Option<CostMode>, config: Option<CostMode>, spec: &str) -> CostMode {
    match flag.or(config) {
        Some(m) => m,
        None if is_movingai(spec) => CostMode::Uniform,
        None => CostMode::Band,
    }
}

/// Builds the cost layer, naming the map in the error.
pub fn build_costs(
    grid: &OccupancyGrid,
    params: &CostParams,
    unknown_blocked: bool,
) -> anyhow::Result<CostLayer> {
    wmr_nav::cost::build(grid, params, unknown_blocked).context("cost layer")
}

/// Parses `X,Y` or `X,Y,THETA` (all finite numbers).
pub fn parse_point(s: &str, what: &str, allow_theta: bool) -> anyhow::Result<Vec<f64>> {
    let parts: Vec<&str> = s.split(',').map(str::trim).collect();
    let ok_len = parts.len() == 2 || (allow_theta && parts.len() == 3);
    if !ok_len {
        let form = if allow_theta { "X,Y or X,Y,THETA" } else { "X,Y" };
        bail!("{what} `{s}`: expected {form}");
    }
    parts
        .iter()
        .map(|p| match p.parse::<f64>() {
            Ok(v) if v.is_finite() => Ok(v),
            _ => bail!("{what} `{s}`: `{p}` is not a finite number"),
        })
        .collect()
}

/// The configuration: `--config FILE` (read and validated) or the defaults, with `--seed`
/// merged in.
pub fn load_config(g: &GlobalArgs) -> anyhow::Result<Config> {
    let mut c = match &g.config {
        Some(path) => Config::from_path(path)?,
        None => Config::default(),
    };
    if let Some(seed) = g.seed {
        c.sim.seed = seed;
    }
    Ok(c)
}

/// The mission site of a map spec: the built-in floor with its own start, goal, known points and
/// obstacles, or a map file with nothing of its own. The map is loaded with `params`.
pub fn load_site(spec: &str, params: &MapParams) -> anyhow::Result<Site> {
    let map = load_map(spec, params)?;
    Ok(if spec == wmr_nav::map::floor::FLOOR_SPEC {
        Site { map, ..Site::floor() }
    } else {
        Site::new(map)
    })
}

/// Creates the output folder (and parents) and checks it can be written to.
pub fn ensure_out_dir(dir: &std::path::Path) -> anyhow::Result<()> {
    std::fs::create_dir_all(dir)
        .with_context(|| format!("cannot create output folder {}", dir.display()))?;
    let probe = dir.join(".wmr-nav-write-test");
    std::fs::write(&probe, b"")
        .with_context(|| format!("output folder {} is not writable", dir.display()))?;
    let _ = std::fs::remove_file(probe);
    Ok(())
}

/// A spinner on stderr for long runs (hidden when stderr is not a terminal).
pub fn progress_bar(what: &str) -> indicatif::ProgressBar {
    let bar = indicatif::ProgressBar::new_spinner();
    bar.set_style(
        indicatif::ProgressStyle::with_template("{spinner} {prefix} {elapsed} {msg}")
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_spinner()),
    );
    bar.set_prefix(what.to_string());
    bar.enable_steady_tick(std::time::Duration::from_millis(120));
    bar
}
