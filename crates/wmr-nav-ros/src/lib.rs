//! # wmr-nav-ros
//!
//! wmr-nav's runs as ROS 2 bags, and a robot's bags read back: a rosbag2 folder
//! (`metadata.yaml` + MCAP storage, CDR serialisation, message definitions embedded as `ros2msg`
//! schemas) that `ros2 bag play`, Foxglove and RViz take as they take a recorded robot; and the
//! map, odometry and velocity commands of a bag in MCAP or sqlite3 storage.
//!
//! ```
//! use wmr_nav::config::Config;
//! use wmr_nav::mission::{MissionBuilder, Site};
//! use wmr_nav_ros::{read, Bag, BagRecorder};
//!
//! let mut config = Config::default();
//! config.mission.max_time_s = 3.0;
//! let mission = MissionBuilder::new(&config, Site::floor()).example2().build()?;
//! let dir = tempfile::tempdir()?;
//! let mut recorder = BagRecorder::create(dir.path().join("run"), &mission)?;
//! let mut run = mission.start()?;
//! while !run.is_finished() {
//!     let events = run.step()?;
//!     recorder.record_step(&run, &events)?;
//! }
//! recorder.finish()?;
//!
//! let bag = Bag::open(dir.path().join("run"))?;
//! let map = read::last_map(&bag, "/map", &Default::default())?;
//! assert_eq!(map.width(), mission.map.width());
//! let rows = read::aligned_rows(&bag, "/odom", "/cmd_vel")?;
//! assert_eq!(rows.len(), run.log().records.len());
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! | module | what it holds |
//! |---|---|
//! | [`cdr`] | XCDR1 little-endian encoder and decoder (our own, fully tested) |
//! | [`msg`] | the standard messages as Rust types ([`msg::RosMessage`]) |
//! | [`schema`] | their `.msg` definitions and the concatenated `ros2msg` schemas |
//! | [`bag`] | [`BagWriter`] (MCAP) and [`Bag`] (MCAP and sqlite3 reading); QoS; metadata |
//! | [`record`] | [`BagRecorder`] for missions, [`record_log`] for tracking runs |
//! | [`read`] | a bag's last map as the project's grid; odometry and commands on one clock |
//! | [`grid`], [`frames`], [`topics`] | map conversion; frame names and pose algebra; topic names |
//!
//! ## Topics of a recorded run
//!
//! Every stamp is simulated time (t = 0 at the start of the run), in the headers and as the
//! bag's receive time.
//!
//! | topic | type | when | QoS |
//! |---|---|---|---|
//! | `/map` | `nav_msgs/msg/OccupancyGrid` | at the start, then after sensing changed the robot's map (at most once a second; the final map always) | transient local, depth 1 |
//! | `/plan` | `nav_msgs/msg/Path` | every plan and replan | transient local, depth 1 |
//! | `/reference` | `nav_msgs/msg/Path` | every trajectory built (a tracking run: once) | transient local, depth 1 |
//! | `/reference_pose` | `geometry_msgs/msg/PoseStamped` | every controller sample | volatile |
//! | `/odom` | `nav_msgs/msg/Odometry` | every controller sample: the odometry estimate (pose in `map`, measured twist in `base_link`) | volatile |
//! | `/ground_truth` | `nav_msgs/msg/Odometry` | every controller sample: the true pose and velocities | volatile |
//! | `/cmd_vel` | `geometry_msgs/msg/TwistStamped` | every controller sample: the command sent (held until the next) | volatile |
//! | `/scan` | `sensor_msgs/msg/LaserScan` | every scan of the mission's sensor | volatile |
//! | `/tf` | `tf2_msgs/msg/TFMessage` | every controller sample: `map -> odom`, `odom -> base_link` | volatile, depth 100 |
//! | `/tf_static` | `tf2_msgs/msg/TFMessage` | once: `base_link -> laser` | transient local, depth 1 |
//! | `/tracking_error` | `geometry_msgs/msg/Vector3Stamped` | every controller sample: posture error (3) `[e1, e2, e3]` in `base_link` | volatile |
//! | `/adaptive_params` | `std_msgs/msg/Float64MultiArray` | every controller sample of the TSK controller: `a11..b22` | volatile |
//!
//! All topics are reliable, keep-last (depth 10 unless said), as `ros2 bag record` records a
//! default publisher; the profiles are in `metadata.yaml` and each MCAP channel's
//! `offered_qos_profiles`, so `ros2 bag play` offers `/map` and `/tf_static` latched.
//!
//! ## Frames (REP 105)
//!
//! `map` is the mission's map frame; `odom -> base_link` is the robot's odometry, continuous;
//! `map -> odom` is the identity until a position fix corrects the odometry, and then takes the
//! correction. `/odom` gives the estimate itself (`map -> base_link`, frame `map`), so its poses
//! are the log's estimated poses, sample for sample. `laser` sits at the robot's centre.
//!
//! ## `/cmd_vel`: TwistStamped
//!
//! Nav2 publishes its velocity commands through `nav2_util::TwistPublisher`, whose type is set by
//! the `enable_stamped_cmd_vel` parameter: `geometry_msgs/msg/Twist` by default up to Jazzy,
//! `geometry_msgs/msg/TwistStamped` by default from Kilted, the current release (Nav2's
//! `nav2_util` documentation for Jazzy and Kilted). The recorder follows Kilted; the reader
//! takes either.
//!
//! ## Formats
//!
//! - CDR: XCDR1 little-endian with its encapsulation header (see [`cdr`]).
//! - MCAP: profile `ros2`, message encoding `cdr`, schema encoding `ros2msg`, zstd chunks
//!   (MCAP specification and its ROS 2 profile).
//! - rosbag2 metadata version 9 (rosbag2 of Jazzy and Kilted); `type_description_hash` is left
//!   empty (as in bags of releases before Jazzy, which have none).
//! - Reading: metadata versions 4 to 9, storage `mcap` (chunks uncompressed, zstd or lz4) and
//!   `sqlite3`, several storage files per bag.
#![deny(missing_docs)]
#![forbid(unsafe_code)]

pub mod bag;
pub mod cdr;
pub mod error;
pub mod frames;
pub mod grid;
pub mod msg;
pub mod read;
pub mod record;
pub mod schema;
pub mod topics;

pub use bag::{Bag, BagSummary, BagWriter};
pub use error::BagError;
pub use record::{record_log, BagRecorder};
