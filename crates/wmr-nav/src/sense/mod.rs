//! Range sensing (paper Sect. 4, Step 3): the simulated robot's sensor that discovers obstacles
//! the map does not show.
//!
//! - [`raycast`]: exact grid traversal of one ray (Amanatides and Woo).
//! - [`sensor`]: a configurable 2D laser or Pioneer-like sonar ring: scans (ranges per beam) and
//!   the cells a scan saw free or occupied, for D* Lite's `update_cells`.

pub mod raycast;
pub mod sensor;

pub use raycast::{cast_ray, trace_ray, RayEnd, RayHit};
pub use sensor::{
    Beam, Observation, RangeSensor, Reading, Scan, SenseError, SensorKind, SensorParams,
};
