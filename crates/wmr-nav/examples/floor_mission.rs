//! Runs the paper's Example 2 on the built-in floor with the library alone, stepping the mission
//! and printing its events (every one but the frequent sensing updates).
use wmr_nav::config::Config;
use wmr_nav::mission::{Event, MissionBuilder, Site};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let config = Config::default();
    let mission = MissionBuilder::new(&config, Site::floor()).example2().build()?;
    let mut run = mission.start()?;
    while !run.is_finished() {
        for event in run.step()? {
            match event {
                Event::CellsSensed { .. } => {}
                Event::Finished { t, reason, summary } => println!(
                    "t = {t:6.1} s  finished: {reason}; {:.1} m travelled, {} replans, RMS error {:.3} m",
                    summary.distance_m, summary.replans, summary.metrics.rms_position_error_m
                ),
                Event::Planned { t, path } | Event::Replanned { t, path } => {
                    println!("t = {t:6.1} s  path of {} cells, cost {:.1}", path.points.len(), path.cost)
                }
                Event::TrajectoryRebuilt { t, duration_s, .. } => {
                    println!("t = {t:6.1} s  trajectory of {duration_s:.1} s")
                }
                Event::OdometryCorrected { t, at, .. } => {
                    println!("t = {t:6.1} s  odometry corrected at ({:.1}, {:.1})", at[0], at[1])
                }
                Event::SafetyStop { t, reason } => println!("t = {t:6.1} s  stop: {reason}"),
                Event::Resumed { t, count } => println!("t = {t:6.1} s  set out again ({count})"),
                Event::Collision { t, at } => println!("t = {t:6.1} s  collision at {at:?}"),
            }
        }
    }
    Ok(())
}
