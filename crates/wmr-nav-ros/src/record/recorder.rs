//! [`BagRecorder`]: a mission recorded as it runs, fed after each step with the step's events
//! and the mission's log.

use super::{paths::path, samples::SampleTopics, scan::laser_scan, write_tf_static};
use crate::bag::{BagSummary, BagWriter, Qos, Topic};
use crate::error::BagError;
use crate::frames::{OdomFrame, LASER, MAP};
use crate::grid::to_ros;
use crate::msg::builtin::{nanos_of_seconds, Time};
use crate::msg::{std_msgs::Header, LaserScan, OccupancyGrid as RosGrid, Path};
use crate::topics;
use std::path::Path as FsPath;
use wmr_nav::map::OccupancyGrid;
use wmr_nav::mission::{Event, Mission, MissionRun};

/// The map is republished at most this often, s (the latest map, once it has changed).
pub const MAP_PERIOD_S: f64 = 1.0;

/// Records a mission. Create it from the mission before starting it, call
/// [`BagRecorder::record_step`] after every [`MissionRun::step`], then [`BagRecorder::finish`].
///
/// Topics: `/map` (the robot's map at the start, then after sensing changed it: at most once
/// per [`MAP_PERIOD_S`], and at the end if it changed since), `/plan` (every plan and replan), `/reference` (every
/// trajectory built), `/scan` (each scan, at the sensor's rate), `/tf_static`, and per
/// controller sample the topics of [`SampleTopics`].
///
/// The scans are the readings the robot perceived ([`MissionRun::perception`]), stamped with the
/// sample they belong to. A position fix ([`Event::OdometryCorrected`]) happens at the start of
/// its sample, so it moves `map -> odom` before that sample is written.
///
/// ```
/// use wmr_nav::config::Config;
/// use wmr_nav::mission::{MissionBuilder, Site};
/// use wmr_nav_ros::record::BagRecorder;
/// let mut config = Config::default();
/// config.mission.max_time_s = 2.0;
/// let mission = MissionBuilder::new(&config, Site::floor()).example2().build().unwrap();
/// let dir = tempfile::tempdir().unwrap();
/// let mut rec = BagRecorder::create(dir.path().join("bag"), &mission).unwrap();
/// let mut run = mission.start().unwrap();
/// while !run.is_finished() {
///     let events = run.step().unwrap();
///     rec.record_step(&run, &events).unwrap();
/// }
/// let bag = rec.finish().unwrap();
/// assert_eq!(bag.count("/odom"), run.log().records.len() as u64);
/// ```
pub struct BagRecorder {
    w: BagWriter,
    map: Topic<RosGrid>,
    plan: Topic<Path>,
    reference: Topic<Path>,
    scan: Topic<LaserScan>,
    samples: SampleTopics,
    frames: OdomFrame,
    range_max: f64,
    scan_period_s: f64,
    last_scan_t: Option<f64>,
    written: usize,
    map_changed: bool,
    last_map_t: f64,
}

impl std::fmt::Debug for BagRecorder {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("BagRecorder").field("written", &self.written).finish_non_exhaustive()
    }
}

impl BagRecorder {
    /// Creates the bag `dir` for `mission` and writes `/tf_static` and the first `/map`.
    ///
    /// # Errors
    /// Those of [`BagWriter`].
    pub fn create(dir: impl AsRef<FsPath>, mission: &Mission) -> Result<Self, BagError> {
        let mut w = BagWriter::create(dir)?;
        write_tf_static(&mut w)?;
        let map = w.add_topic(topics::MAP, Qos::latched())?;
        w.write(map, 0, &to_ros(&mission.map, Time::default(), MAP))?;
        let plan = w.add_topic(topics::PLAN, Qos::latched())?;
        let reference = w.add_topic(topics::REFERENCE, Qos::latched())?;
        let scan = w.add_topic(topics::SCAN, Qos::default())?;
        let samples = SampleTopics::add(&mut w)?;
        Ok(Self {
            w,
            map,
            plan,
            reference,
            scan,
            samples,
            frames: OdomFrame::default(),
            range_max: mission.sensor.range_m,
            scan_period_s: 1.0 / mission.sensor.rate_hz,
            last_scan_t: None,
            written: 0,
            map_changed: false,
            last_map_t: 0.0,
        })
    }

    /// Records one step: its position fixes, the scan it perceived, the log's new samples, then
    /// its other events.
    ///
    /// # Errors
    /// Those of [`BagWriter::write`].
    pub fn record_step(&mut self, run: &MissionRun, events: &[Event]) -> Result<(), BagError> {
        for e in events {
            if let Event::OdometryCorrected { before, after, .. } = e {
                self.frames.correct(*before, *after);
            }
        }
        if let Some(p) = run.perception() {
            if let Some(readings) = p.scan.as_ref().filter(|_| self.last_scan_t != Some(p.t)) {
                let ns = nanos_of_seconds(p.t);
                let header = Header::new(Time::from_nanos(ns), LASER);
                let msg = laser_scan(readings, header, self.range_max, self.scan_period_s);
                self.w.write(self.scan, ns, &msg)?;
                self.last_scan_t = Some(p.t);
            }
        }
        let records = &run.log().records;
        for r in records.iter().skip(self.written) {
            self.samples.write(&mut self.w, r, &self.frames)?;
        }
        self.written = records.len();
        for e in events {
            self.record_event(e)?;
        }
        let t = run.time();
        let due = t - self.last_map_t >= MAP_PERIOD_S || run.is_finished();
        if self.map_changed && due {
            self.write_map(run.belief(), t)?;
        }
        Ok(())
    }

    fn record_event(&mut self, e: &Event) -> Result<(), BagError> {
        match e {
            Event::Planned { t, path: p } | Event::Replanned { t, path: p } => {
                let ns = nanos_of_seconds(*t);
                self.w.write(self.plan, ns, &path(&p.points, Time::from_nanos(ns)))?;
            }
            Event::TrajectoryRebuilt { t, points, .. } => {
                let ns = nanos_of_seconds(*t);
                self.w.write(self.reference, ns, &path(points, Time::from_nanos(ns)))?;
            }
            Event::CellsSensed { .. } => self.map_changed = true,
            _ => {}
        }
        Ok(())
    }

    fn write_map(&mut self, belief: &OccupancyGrid, t: f64) -> Result<(), BagError> {
        let ns = nanos_of_seconds(t);
        self.w.write(self.map, ns, &to_ros(belief, Time::from_nanos(ns), MAP))?;
        self.map_changed = false;
        self.last_map_t = t;
        Ok(())
    }

    /// Finishes the bag (writes its metadata).
    ///
    /// # Errors
    /// Those of [`BagWriter::finish`].
    pub fn finish(self) -> Result<BagSummary, BagError> {
        self.w.finish()
    }
}
