//! The library's integration tests, one module per topic, built as one test binary (one link
//! of the library and its dependencies instead of one per file). Run one topic with
//! `cargo test -p wmr-nav --test it TOPIC`, e.g. `mission_recorded`.

mod control_closed_loop;
mod cost_layers;
mod identify_recovery;
mod maps_floor;
mod maps_ros_data;
mod maps_ros_files;
mod mission_braking;
mod mission_estimate;
mod mission_live_obstacle;
mod mission_paper_method;
mod mission_recorded;
mod mission_resume;
mod planner_band;
mod planner_fixed_point;
mod planner_props;
mod planner_random;
mod planner_regressions;
mod planner_restart;
mod scen_movingai;
mod sense_raycast;
mod sense_sensor;
mod sim_config;
mod sim_invariants;
mod sim_wheel_motor;
mod traj_path_paper;
mod traj_path_smooth;
mod tsk_lyapunov;
