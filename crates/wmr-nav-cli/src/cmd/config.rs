//! `wmr-nav config`: prints the default configuration as TOML, every table a config file may
//! have, each key under a comment with the first sentence of its documentation.
//!
//! The comments are read from the library's own doc comments (its parameter sources are built
//! into the binary), so they cannot drift from the documentation; a test checks every key has
//! one.

use crate::common::GlobalArgs;
use std::process::ExitCode;

/// Arguments of `wmr-nav config`.
#[derive(Debug, clap::Args)]
pub struct Args {}

/// The default configuration as TOML text.
pub fn default_toml() -> anyhow::Result<String> {
    use wmr_nav::*;
    let mut out = String::from(
        "# wmr-nav default configuration. Every table and key is optional; a config file sets only\n\
         # what it changes. Units are SI (m, s, rad); planner costs are in cell lengths.\n",
    );
    let mut table = |name: &str, about: &str, v: toml::Value| -> anyhow::Result<()> {
        out.push_str(&format!("\n# {about}\n"));
        let mut t = toml::Table::new();
        t.insert(name.to_string(), v);
        out.push_str(&annotate(&toml::to_string(&t)?));
        Ok(())
    };
    table(
        "map",
        "Map loading (wmr_nav::map::MapParams).",
        toml::Value::try_from(map::MapParams::default())?,
    )?;
    table(
        "cost",
        "Cost layer (wmr_nav::cost::CostParams).",
        toml::Value::try_from(cost::CostParams::default())?,
    )?;
    table(
        "robot",
        "Robot model, limits, encoders (wmr_nav::robot::RobotParams).",
        toml::Value::try_from(robot::RobotParams::default())?,
    )?;
    table(
        "kinematic",
        "Kinematic law (5) gains (wmr_nav::control::kinematic::KinematicGains).",
        toml::Value::try_from(control::kinematic::KinematicGains::default())?,
    )?;
    table(
        "inverse_dynamics",
        "Inverse-dynamics controller (wmr_nav::control::inverse_dynamics).",
        toml::Value::try_from(control::ControllerParams::default().inverse_dynamics)?,
    )?;
    table(
        "tsk",
        "Adaptive TSK fuzzy controller (15)-(22) (wmr_nav::control::tsk::TskParams).",
        toml::Value::try_from(control::ControllerParams::default().tsk)?,
    )?;
    table(
        "sim",
        "Simulation steps and seed (wmr_nav::sim::SimParams).",
        toml::Value::try_from(sim::SimParams::default())?,
    )?;
    table(
        "scenario",
        "Scenario magnitudes (wmr_nav::sim::ScenarioParams).",
        toml::Value::try_from(sim::ScenarioParams::default())?,
    )?;
    table(
        "trajectory",
        "Path to trajectory (wmr_nav::traj::path::PathToTrajectoryParams).",
        toml::Value::try_from(traj::path::PathToTrajectoryParams::default())?,
    )?;
    table(
        "sensor",
        "Range sensor (wmr_nav::sense::SensorParams).",
        toml::Value::try_from(sense::SensorParams::default())?,
    )?;
    table(
        "mission",
        "Navigation mission (wmr_nav::mission::MissionParams); obstacles as [[mission.obstacles]].",
        toml::Value::try_from(mission::MissionParams::default())?,
    )?;
    table(
        "localization",
        "Odometry drift and known points (wmr_nav::mission::LocalizationParams).",
        toml::Value::try_from(mission::LocalizationParams::default())?,
    )?;
    Ok(out)
}

/// The library sources that define the parameter structs of the tables.
const SOURCES: &[&str] = &[
    include_str!("../../../wmr-nav/src/map/params.rs"),
    include_str!("../../../wmr-nav/src/cost/params.rs"),
    include_str!("../../../wmr-nav/src/robot/mod.rs"),
    include_str!("../../../wmr-nav/src/robot/encoder.rs"),
    include_str!("../../../wmr-nav/src/robot/limits.rs"),
    include_str!("../../../wmr-nav/src/control/kinematic.rs"),
    include_str!("../../../wmr-nav/src/control/inverse_dynamics.rs"),
    include_str!("../../../wmr-nav/src/control/tsk.rs"),
    include_str!("../../../wmr-nav/src/sim/simulator.rs"),
    include_str!("../../../wmr-nav/src/sim/scenario.rs"),
    include_str!("../../../wmr-nav/src/sim/odometry.rs"),
    include_str!("../../../wmr-nav/src/traj/path/mod.rs"),
    include_str!("../../../wmr-nav/src/sense/sensor.rs"),
    include_str!("../../../wmr-nav/src/mission/runner.rs"),
];

/// The struct behind each TOML table header.
const TABLE_STRUCTS: &[(&str, &str)] = &[
    ("map", "MapParams"),
    ("cost", "CostParams"),
    ("robot", "RobotParams"),
    ("robot.encoder", "EncoderParams"),
    ("robot.limits", "Limits"),
    ("kinematic", "KinematicGains"),
    ("inverse_dynamics", "InverseDynamicsParams"),
    ("tsk", "TskParams"),
    ("sim", "SimParams"),
    ("scenario", "ScenarioParams"),
    ("scenario.disturbance", "Disturbance"),
    ("scenario.noise", "OdometryNoise"),
    ("trajectory", "PathToTrajectoryParams"),
    ("sensor", "SensorParams"),
    ("mission", "MissionParams"),
    ("localization", "LocalizationParams"),
];

/// The first sentence of the doc comment of field `field` of `pub struct name`, if found.
fn field_doc(name: &str, field: &str) -> Option<String> {
    let head = format!("pub struct {name} {{");
    for src in SOURCES {
        let Some(at) = src.find(&head) else { continue };
        let mut doc = Vec::new();
        for line in src[at + head.len()..].lines() {
            let l = line.trim();
            if l == "}" {
                break;
            }
            if let Some(d) = l.strip_prefix("///") {
                doc.push(d.trim().to_string());
            } else if let Some(rest) = l.strip_prefix("pub ") {
                if rest.split(':').next().map(str::trim) == Some(field) {
                    return Some(first_sentence(&doc.join(" ")));
                }
                doc.clear();
            } else if !l.starts_with("#[") {
                doc.clear();
            }
        }
    }
    None
}

/// Text up to the first full stop that ends a sentence (followed by a space and a capital or a
/// backquote, or the end), without rustdoc link brackets.
fn first_sentence(text: &str) -> String {
    let b = text.as_bytes();
    let mut end = text.len();
    for i in 0..b.len() {
        if b[i] == b'.'
            && (i + 1 == b.len()
                || (b[i + 1] == b' '
                    && i + 2 < b.len()
                    && (b[i + 2].is_ascii_uppercase() || b[i + 2] == b'`')))
        {
            end = i + 1;
            break;
        }
    }
    text[..end].replace("[`", "`").replace("`]", "`")
}

/// `text` as comment lines of at most 99 characters.
fn comment(text: &str) -> String {
    let mut out = String::new();
    let mut line = String::from("#");
    for word in text.split_whitespace() {
        if line.len() + 1 + word.len() > 99 && line.len() > 1 {
            out.push_str(&line);
            out.push('\n');
            line = String::from("#");
        }
        line.push(' ');
        line.push_str(word);
    }
    out.push_str(&line);
    out.push('\n');
    out
}

/// TOML text with each `key = value` line under its field's doc comment.
fn annotate(toml_text: &str) -> String {
    let mut out = String::new();
    let mut strukt: Option<&str> = None;
    for line in toml_text.lines() {
        let t = line.trim();
        if let Some(h) = t.strip_prefix('[').and_then(|h| h.strip_suffix(']')) {
            let h = h.trim_matches(|c| c == '[' || c == ']');
            strukt = TABLE_STRUCTS.iter().find(|(n, _)| *n == h).map(|(_, s)| *s);
        } else if let (Some(s), Some((key, _))) = (strukt, t.split_once(" = ")) {
            if let Some(doc) = field_doc(s, key.trim()) {
                out.push_str(&comment(&doc));
            }
        }
        out.push_str(line);
        out.push('\n');
    }
    out
}

/// Runs the command.
pub fn run(_g: &GlobalArgs, _a: Args) -> anyhow::Result<ExitCode> {
    print!("{}", default_toml()?);
    Ok(ExitCode::SUCCESS)
}

#[cfg(test)]
mod tests {
    #[test]
    fn defaults_parse_back() {
        let text = super::default_toml().unwrap();
        let cfg = crate::config::ConfigFile::parse(&text).unwrap();
        let m: wmr_nav::mission::MissionParams = cfg.section("mission").unwrap();
        assert_eq!(m, wmr_nav::mission::MissionParams::default());
        crate::common::track_config(&cfg).unwrap();
    }

    /// Every key of every table has a comment read from the library's docs.
    #[test]
    fn every_key_is_documented() {
        let text = super::default_toml().unwrap();
        let mut prev = "";
        let mut keys = 0;
        for line in text.lines() {
            if line.contains(" = ") && !line.starts_with('#') && !line.starts_with('[') {
                keys += 1;
                assert!(prev.starts_with("# "), "no comment above `{line}`");
            }
            prev = line;
        }
        assert!(keys > 60, "{keys} keys");
        assert!(text.contains("# a1, gain on the longitudinal error e1, 1/s."));
    }

    #[test]
    fn first_sentence_stops_at_a_sentence_end() {
        use super::first_sentence;
        assert_eq!(first_sentence("Speed, m/s. Default 0.3 m/s."), "Speed, m/s.");
        assert_eq!(first_sentence("Gain 0.5 of e.g. x. More"), "Gain 0.5 of e.g. x.");
        assert_eq!(first_sentence("No end"), "No end");
        assert_eq!(first_sentence("See [`Foo`]. Then"), "See `Foo`.");
    }
}
