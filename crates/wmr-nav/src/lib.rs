//! # wmr-nav
//!
//! Indoor navigation for wheeled mobile robots, after Li, Chien, Wang and Kao, *Hybrid Intelligent
//! Algorithm for Indoor Path Planning and Trajectory-Tracking Control of Wheeled Mobile Robot*,
//! Int. J. Fuzzy Syst. 18 (2016).
//!
//! | module | what it holds | paper |
//! |---|---|---|
//! | [`map`] | occupancy grids, ROS / Moving AI loaders, the built-in floor | Sect. 4, Fig. 3, Example 2 |
//! | [`cost`] | the planner's graph and the wall-clearance cost layers | Sect. 4, Figs. 3-4 |
//! | [`plan`] | improved D* Lite and the A* oracle | Sect. 4, eq. (34), Steps 1-4 |
//! | [`traj`] | reference trajectories: the eight, CSV, paths to trajectories | eqs. (35)-(36), Fig. 5 |
//! | [`robot`] | limits, kinematics and velocity dynamics | eqs. (1), (6)-(12) |
//! | [`control`] | kinematic backstepping law and the dynamic controllers | eqs. (3)-(5), (13)-(22) |
//! | [`sim`] | the closed-loop simulator, odometry, scenarios | Sect. 5 |
//! | [`sense`] | the range sensor that discovers obstacles | Sect. 4, Step 3 |
//! | [`metrics`] | tracking-error metrics | Sect. 5 |
//! | [`geom`] | angles, poses, planar geometry (bottom layer) | |
//! | [`rng`] | the seeded random generator (bottom layer) | |
//! | [`param`] | the parameter error every `validate()` returns (bottom layer) | |
#![deny(missing_docs)]

pub mod control;
pub mod cost;
pub mod geom;
pub mod map;
pub mod metrics;
pub mod mission;
pub mod param;
pub mod plan;
pub mod rng;
pub mod robot;
pub mod sense;
pub mod sim;
pub mod traj;
