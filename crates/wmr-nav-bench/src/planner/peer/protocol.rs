//! The external peer in a child process.
//!
//! The parent starts the child with the run's spec, `MAP-PATH|SET-UP|CROP|SEED` (a Moving AI map,
//! `freespace` or `known-map`, the side of the centre crop, the seed). The child rebuilds the same
//! run (everything in it is deterministic), replays it with the peer and writes one JSON line per
//! plan, `{"i": INDEX, "s": SECONDS, "cost": COST-OR-NULL}`, then `{"done": true}`. The parent reads
//! the lines until the child ends or the budget runs out, then kills it.

use super::super::cases::{crop_case, load_cases};
use super::super::replay::replay;
use super::super::world::{worlds, Setup};
use super::{dstar, PeerCommand};
use crate::BenchError;
use serde::{Deserialize, Serialize};
use std::io::{BufRead, BufReader, Write};
use std::path::PathBuf;
use std::process::{Command, Stdio};
use std::sync::mpsc::RecvTimeoutError;
use std::time::{Duration, Instant};

/// The run a child replays.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct PeerSpec {
    /// The Moving AI map (the run is on its centre crop).
    pub(crate) map_path: PathBuf,
    pub(crate) setup: Setup,
    /// Side of the centre crop, cells.
    pub(crate) crop: usize,
    pub(crate) seed: u64,
}

impl PeerSpec {
    /// The spec as the child's last argument.
    pub(crate) fn encode(&self) -> String {
        format!("{}|{}|{}|{}", self.map_path.display(), self.setup.name(), self.crop, self.seed)
    }

    /// Parses [`PeerSpec::encode`]'s form.
    pub(crate) fn parse(spec: &str) -> Result<Self, BenchError> {
        let bad = || BenchError::Peer(format!("bad --peer-run spec `{spec}`"));
        let parts: Vec<&str> = spec.split('|').collect();
        let [path, setup, crop, seed] = parts[..] else { return Err(bad()) };
        let setup = Setup::from_name(setup)
            .ok_or_else(|| BenchError::Peer(format!("bad set-up `{setup}`")))?;
        Ok(Self {
            map_path: PathBuf::from(path),
            setup,
            crop: crop.parse().map_err(|_| bad())?,
            seed: seed.parse().map_err(|_| bad())?,
        })
    }
}

/// One line from the child.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
enum Line {
    /// The end of the run.
    Done { done: bool },
    /// Plan `i` took `s` seconds and found a path of `cost` (`None`: no path).
    Plan { i: usize, s: f64, cost: Option<f64> },
}

/// What the peer did within its budget.
#[derive(Debug, Default, Clone)]
pub(crate) struct PeerResult {
    pub(crate) events_done: usize,
    pub(crate) seconds: f64,
    pub(crate) finished: bool,
    pub(crate) cost_above_ours: usize,
    pub(crate) no_path: usize,
    pub(crate) first_plan_s: Option<f64>,
}

/// Runs the child on `spec` and compares its plans with ours (`ours`: our cost of each plan)
/// until it ends or `budget_s` runs out.
pub(crate) fn run(
    cmd: &PeerCommand,
    spec: &PeerSpec,
    ours: &[Option<f64>],
    budget_s: f64,
) -> Result<PeerResult, BenchError> {
    let mut child = Command::new(&cmd.program)
        .args(&cmd.args)
        .arg(spec.encode())
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .map_err(|e| BenchError::io("cannot start the peer child process", e))?;
    let stdout = child.stdout.take().ok_or_else(|| BenchError::Peer("no pipe".into()))?;
    let (tx, rx) = std::sync::mpsc::channel::<String>();
    std::thread::spawn(move || {
        for line in BufReader::new(stdout).lines().map_while(Result::ok) {
            if tx.send(line).is_err() {
                break;
            }
        }
    });
    let budget = Duration::try_from_secs_f64(budget_s).unwrap_or(Duration::ZERO);
    let start = Instant::now();
    let mut r = PeerResult::default();
    loop {
        let left = budget.saturating_sub(start.elapsed());
        match rx.recv_timeout(left) {
            Ok(line) => match serde_json::from_str::<Line>(&line) {
                Ok(Line::Done { .. }) => {
                    r.finished = true;
                    break;
                }
                Ok(Line::Plan { i, s, cost }) => record(&mut r, ours, i, s, cost),
                Err(_) => {}
            },
            Err(RecvTimeoutError::Timeout | RecvTimeoutError::Disconnected) => break,
        }
    }
    let _ = child.kill();
    let _ = child.wait();
    Ok(r)
}

fn record(r: &mut PeerResult, ours: &[Option<f64>], i: usize, dt: f64, cost: Option<f64>) {
    r.seconds += dt;
    if i == 0 {
        r.first_plan_s = Some(dt);
    }
    r.events_done = i + 1;
    match (cost, ours.get(i).copied().flatten()) {
        (Some(c), Some(o)) if c > o + 1e-9 * o.max(1.0) => r.cost_above_ours += 1,
        (None, Some(_)) => r.no_path += 1,
        _ => {}
    }
}

/// The child side: rebuilds the run of `spec`, replays it with the peer and writes the lines to
/// `out`.
pub(crate) fn child(spec: &str, out: &mut dyn Write) -> Result<(), BenchError> {
    let spec = PeerSpec::parse(spec)?;
    let no_map = || BenchError::Peer(format!("map {} not found", spec.map_path.display()));
    let dir = spec.map_path.parent().ok_or_else(no_map)?;
    let name = spec.map_path.file_name().ok_or_else(no_map)?.to_string_lossy().into_owned();
    let cases = load_cases(dir, &[name.trim_end_matches(".map").to_string()], &mut |_| {})?;
    let full = cases.into_iter().find(|c| c.path == spec.map_path).ok_or_else(no_map)?;
    let (case, s, g) = crop_case(&full, spec.crop)
        .ok_or_else(|| BenchError::Peer("no free cell in the crop".into()))?;
    let (truth, known) = worlds(&case, spec.setup, s, g, spec.seed);
    let run = replay(&truth, known.clone(), s, g, false);
    let write = |out: &mut dyn Write, line: &Line| -> Result<(), BenchError> {
        let text = serde_json::to_string(line).expect("a line serialises");
        writeln!(out, "{text}")
            .and_then(|()| out.flush())
            .map_err(|e| BenchError::io("cannot write the peer's output", e))
    };
    dstar::replay(&known, g, &run.events, |i, s, cost| write(out, &Line::Plan { i, s, cost }))?;
    write(out, &Line::Done { done: true })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spec_round_trip() {
        let spec = PeerSpec {
            map_path: PathBuf::from("maps/arena.map"),
            setup: Setup::KnownMap,
            crop: 24,
            seed: 7,
        };
        assert_eq!(spec.encode(), "maps/arena.map|known-map|24|7");
        assert_eq!(PeerSpec::parse(&spec.encode()).unwrap(), spec);
        assert!(PeerSpec::parse("a|freespace|24").is_err());
        assert!(PeerSpec::parse("a|nowhere|24|1").is_err());
        assert!(PeerSpec::parse("a|freespace|x|1").is_err());
    }

    #[test]
    fn lines_round_trip() {
        for line in [Line::Done { done: true }, Line::Plan { i: 3, s: 0.5, cost: None }] {
            let text = serde_json::to_string(&line).unwrap();
            assert_eq!(serde_json::from_str::<Line>(&text).unwrap(), line);
        }
        let plan: Line = serde_json::from_str(r#"{"i": 0, "s": 0.25, "cost": 12.5}"#).unwrap();
        assert_eq!(plan, Line::Plan { i: 0, s: 0.25, cost: Some(12.5) });
    }

    #[test]
    fn plans_are_compared_with_ours() {
        let mut r = PeerResult::default();
        let ours = [Some(10.0), Some(10.0), Some(10.0)];
        record(&mut r, &ours, 0, 0.5, Some(10.0));
        record(&mut r, &ours, 1, 0.25, Some(11.0));
        record(&mut r, &ours, 2, 0.25, None);
        assert_eq!((r.events_done, r.cost_above_ours, r.no_path), (3, 1, 1));
        assert_eq!((r.seconds, r.first_plan_s), (1.0, Some(0.5)));
    }
}
