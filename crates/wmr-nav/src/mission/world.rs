//! The world's side of a mission: the true world grid, the robot's sensors as physics makes their
//! readings (odometry with position fixes, range scans, the bumper), and the evaluation that
//! needs the truth (distance travelled, collisions). It turns the simulation's state into the
//! [`Perception`] the robot decides on; nothing of it reaches the robot's decisions otherwise.

use super::collision::disc_collides;
use super::events::Event;
use super::localization::FixSource;
use super::perception::Perception;
use crate::geom::distance;
use crate::map::OccupancyGrid;
use crate::sense::RangeSensor;
use crate::sim::Simulator;

/// The world, the sensors' physics and the ground-truth tally.
#[derive(Debug, Clone)]
pub(super) struct WorldSide {
    /// The world: the mission's world grid with its obstacles painted in.
    pub(super) grid: OccupancyGrid,
    sensor: RangeSensor,
    /// Scan every this many controller samples.
    sense_every: u64,
    pub(super) fixes: FixSource,
    radius_m: f64,
    in_contact: bool,
    /// Collision events (the disc starting to overlap an obstacle).
    pub(super) collisions: u32,
    /// Distance travelled (ground truth), m.
    pub(super) distance_m: f64,
    /// The true position after the last sample, m.
    pub(super) last_pos: [f64; 2],
    /// Times and places of the position fixes.
    pub(super) corrections: Vec<(f64, [f64; 2])>,
}

impl WorldSide {
    pub(super) fn new(
        grid: OccupancyGrid,
        sensor: RangeSensor,
        sense_every: u64,
        fixes: FixSource,
        radius_m: f64,
        start: [f64; 2],
    ) -> Self {
        Self {
            grid,
            sensor,
            sense_every,
            fixes,
            radius_m,
            in_contact: false,
            collisions: 0,
            distance_m: 0.0,
            last_pos: start,
            corrections: Vec::new(),
        }
    }

    /// What the robot's sensors give at the start of sample `k`: the odometry reading (reset to
    /// the true pose first when a position fix is due, reported as [`Event::OdometryCorrected`]),
    /// a scan from the true pose when one is due (readings in the robot frame only), and the
    /// bumper.
    pub(super) fn perceive(
        &mut self,
        k: u64,
        sim: &mut Simulator,
        events: &mut Vec<Event>,
    ) -> Perception {
        let t = sim.time();
        let before = sim.sense().pose;
        let truth = sim.true_pose();
        let fix = self.fixes.due(truth.position(), self.distance_m);
        if let Some(at) = fix {
            sim.correct_estimate(truth);
            self.corrections.push((t, at));
            events.push(Event::OdometryCorrected { t, at, before, after: sim.estimate() });
        }
        let reading = sim.sense();
        let scan = k
            .is_multiple_of(self.sense_every)
            .then(|| self.sensor.scan(&self.grid, truth).readings());
        Perception {
            t,
            estimate: reading.pose,
            velocity: reading.velocity,
            command: sim.last_command(),
            scan,
            bumper: self.in_contact,
            fixed: fix.is_some(),
        }
    }

    /// Paints `shape` into the world grid; returns the cells that became occupied.
    pub(super) fn add_obstacle(&mut self, shape: &super::Shape) -> usize {
        shape.paint(&mut self.grid).len()
    }

    /// The truth after a sample that started at `t`: distance travelled, and a collision when
    /// the robot's disc starts to overlap an obstacle (its bumper is pressed from then on).
    pub(super) fn account(&mut self, t: f64, sim: &Simulator, events: &mut Vec<Event>) {
        let pos = sim.true_pose().position();
        self.distance_m += distance(pos, self.last_pos);
        self.last_pos = pos;
        let touching = disc_collides(&self.grid, pos, self.radius_m);
        if touching && !self.in_contact {
            self.collisions += 1;
            events.push(Event::Collision { t, at: pos });
        }
        self.in_contact = touching;
    }
}
