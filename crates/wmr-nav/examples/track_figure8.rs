//! Tracks the paper's eight-shaped trajectory (35)-(36) with the adaptive TSK controller on the
//! nominal Pioneer 3-DX model and prints the RMS position error (Example 1).
use wmr_nav::config::Config;
use wmr_nav::control::ControllerKind;
use wmr_nav::metrics::Metrics;
use wmr_nav::sim::{self, Scenario};
use wmr_nav::traj::Figure8;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let track = Config::default().track();
    let eight = Figure8::paper();
    let log = sim::run(&eight, "figure8", ControllerKind::Tsk, Scenario::Nominal, &track)?;
    let m = Metrics::of(&log);
    println!("TSK on the paper's eight: RMS position error {:.3} mm", m.rms_position_error_m * 1e3);
    Ok(())
}
