//! The closed loop, stepped one controller sample at a time: odometry -> kinematic law (5) ->
//! dynamic controller -> limits -> the true plant ([`TruePlant`]: (1)+(6), or the wheel-motor
//! robot, by `[plant] model`) under a zero-order hold, integrated by RK4.
//!
//! Within one sample at t_k: read the odometry (pose estimate, V measured from the encoder
//! differences over the last sample), compute the posture error (3) against the reference at t_k
//! and V_c by (5); dV_c/dt by the finite difference (V_c(k) - V_c(k-1))/T (zero at k = 0); the
//! dynamic controller gives V_d, held for the sample; record; apply a pending parameter change
//! (payload) whose time has come; integrate the plant over [t_k, t_k + T] with RK4 steps of
//! `dt_plant`, the disturbance evaluated at the start of each step (its noise part drawn once per
//! sample). Deterministic: the same configuration and seed give the same log bit for bit.

use super::log::{Log, SampleRecord};
use super::odometry::{Odometry, OdometryReading};
use super::plant_choice::{PlantModel, PlantParams};
use super::scenario::{Disturbance, Scenario, ScenarioParams};
use super::true_plant::{PlantChange, PlantUpdate, TruePlant};
use super::SimError;
use crate::control::{
    build_controller, posture_error, ControlInput, ControllerKind, ControllerParams,
    DynamicController, KinematicGains,
};
use crate::geom::Pose;
use crate::param::{positive, InvalidParam};
use crate::rng::Rng;
use crate::robot::{Plant, PlantState, RobotParams, WheelMotorPlant};
use crate::traj::{RefState, Trajectory};
use serde::{Deserialize, Serialize};

/// Simulation settings (the `[sim]` table).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(default, deny_unknown_fields)]
pub struct SimParams {
    /// RK4 step of the plant, s. Must divide `dt_control`. Default 0.001.
    pub dt_plant: f64,
    /// Controller sample period, s (the Pioneer's 100 ms cycle). Default 0.1.
    pub dt_control: f64,
    /// Seed of every random draw (noise); the command-line `--seed` overrides it. Default 1.
    pub seed: u64,
}

impl Default for SimParams {
    fn default() -> Self {
        Self { dt_plant: 0.001, dt_control: 0.1, seed: 1 }
    }
}

impl SimParams {
    /// Substeps per sample.
    ///
    /// # Errors
    /// [`SimError::Invalid`] for a step that is not finite and positive, or a `dt_plant` that does
    /// not divide `dt_control` into 1 to 10^7 substeps.
    pub fn substeps(&self) -> Result<usize, SimError> {
        positive("sim.dt_plant", self.dt_plant)?;
        positive("sim.dt_control", self.dt_control)?;
        let n = (self.dt_control / self.dt_plant).round();
        if n < 1.0
            || ((n * self.dt_plant - self.dt_control).abs() > 1e-9 * self.dt_control)
            || n > 1e7
        {
            let rule = format!(
                "`sim.dt_control` ({} s) divided by a whole number of substeps from 1 to 10^7",
                self.dt_control
            );
            return Err(InvalidParam::new("sim.dt_plant", self.dt_plant, rule).into());
        }
        Ok(n as usize)
    }
}

/// Every parameter of a tracking run, one field per configuration table.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct TrackConfig {
    /// `[robot]`.
    pub robot: RobotParams,
    /// `[kinematic]`.
    pub kinematic: KinematicGains,
    /// `[inverse_dynamics]` and `[tsk]`.
    pub controllers: ControllerParams,
    /// `[sim]`.
    pub sim: SimParams,
    /// `[scenario]`.
    pub scenario: ScenarioParams,
    /// `[plant]`: the world's plant (the controllers never read it).
    pub plant: PlantParams,
}

impl TrackConfig {
    /// Validates every table (all controllers, so a bad `[tsk]` is reported even when another
    /// controller is chosen).
    ///
    /// # Errors
    /// The first invalid parameter.
    pub fn validate(&self) -> Result<(), SimError> {
        self.robot.validate()?;
        self.kinematic.validate()?;
        self.controllers.inverse_dynamics.validate()?;
        self.controllers.tsk.validate()?;
        self.controllers.adaptive.validate()?;
        self.sim.substeps()?;
        self.plant.validate()?;
        self.scenario.validate()
    }
}

/// The closed-loop simulator, stepped one controller sample at a time.
pub struct Simulator {
    dt: f64,
    h: f64,
    substeps: usize,
    plant: TruePlant,
    odometry: Odometry,
    kinematic: KinematicGains,
    controller: Box<dyn DynamicController>,
    disturbance: Disturbance,
    step_time: f64,
    change: Option<PlantChange>,
    rng: Rng,
    k: u64,
    last_v_c: Option<[f64; 2]>,
    /// The command V_d sent in the last sample (zero before the first).
    last_v_d: [f64; 2],
    /// The odometry read for the coming sample ([`Simulator::sense`]), used by the next act.
    reading: Option<OdometryReading>,
}

impl std::fmt::Debug for Simulator {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Simulator")
            .field("t", &self.time())
            .field("plant", &self.plant)
            .field("controller", &self.controller.name())
            .finish_non_exhaustive()
    }
}

/// The environment of a run: disturbances and a parameter change.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Environment {
    /// Disturbances on (6).
    pub disturbance: Disturbance,
    /// Time of the disturbance's step, s.
    pub step_time: f64,
    /// A parameter change during the run.
    pub change: Option<PlantChange>,
}

impl Simulator {
    /// A simulator from its parts. The time starts at zero.
    ///
    /// # Errors
    /// [`SimError::Invalid`] for invalid sample periods or kinematic gains.
    pub fn new(
        sim: &SimParams,
        plant: TruePlant,
        odometry: Odometry,
        kinematic: KinematicGains,
        controller: Box<dyn DynamicController>,
        env: Environment,
    ) -> Result<Self, SimError> {
        let substeps = sim.substeps()?;
        kinematic.validate()?;
        Ok(Self {
            dt: sim.dt_control,
            h: sim.dt_control / substeps as f64,
            substeps,
            plant,
            odometry,
            kinematic,
            controller,
            disturbance: env.disturbance,
            step_time: env.step_time,
            change: env.change,
            rng: Rng::stream(sim.seed, 0xd15),
            k: 0,
            last_v_c: None,
            last_v_d: [0.0; 2],
            reading: None,
        })
    }

    /// A simulator for `scenario` with controller `kind`, the robot at rest at `start` (the
    /// trajectory's initial pose; the scenario's offset, given in the frame of `start`, is
    /// added), on a run of `duration` s.
    ///
    /// # Errors
    /// Invalid configuration.
    pub fn for_scenario(
        cfg: &TrackConfig,
        kind: ControllerKind,
        scenario: Scenario,
        start: Pose,
        duration: f64,
    ) -> Result<Self, SimError> {
        cfg.validate()?;
        let nominal = cfg.robot.dynamics()?;
        let mut setup = scenario.setup(&cfg.scenario, nominal, duration)?;
        let o = setup.offset;
        let (s, c) = start.theta.sin_cos();
        let pose = Pose::new(
            start.x + c * o.x - s * o.y,
            start.y + s * o.x + c * o.y,
            start.theta + o.theta,
        );
        let (plant, change) = match cfg.plant.model {
            PlantModel::VelocityModel => {
                let drawn = cfg.plant.draw_dyn(setup.plant, cfg.sim.seed);
                let change = setup.change.map(|ch| {
                    let scale = std::array::from_fn(|i| ch.params.k[i] / setup.plant.k[i]);
                    PlantChange { t: ch.t, params: PlantUpdate::Velocity(drawn.scaled(scale)) }
                });
                setup.plant = drawn;
                (TruePlant::Velocity(Plant::new(drawn, PlantState::at_rest(pose))), change)
            }
            PlantModel::WheelMotor => {
                let mismatch = matches!(scenario, Scenario::Mismatch | Scenario::All);
                let base = cfg.plant.wheel_motor;
                let base = if mismatch { base.mismatched() } else { base };
                let drawn = cfg.plant.draw_wheel_motor(base, cfg.sim.seed);
                let change = setup.change.map(|ch| PlantChange {
                    t: ch.t,
                    params: PlantUpdate::WheelMotor(drawn.with_payload()),
                });
                let h = cfg.sim.dt_control / cfg.sim.substeps()? as f64;
                (TruePlant::WheelMotor(Box::new(WheelMotorPlant::new(drawn, pose, h))), change)
            }
        };
        let odometry = Odometry::new(cfg.robot.encoder, setup.noise, pose, cfg.sim.seed);
        let controller = build_controller(kind, &cfg.controllers, setup.nominal, cfg.robot.limits)?;
        let env =
            Environment { disturbance: setup.disturbance, step_time: setup.step_time, change };
        Self::new(&cfg.sim, plant, odometry, cfg.kinematic, controller, env)
    }

    /// Time of the next sample, s.
    pub fn time(&self) -> f64 {
        self.k as f64 * self.dt
    }

    /// Controller sample period, s.
    pub fn dt(&self) -> f64 {
        self.dt
    }

    /// The true state (for sensing and collision checks; the controllers never see it).
    pub fn true_state(&self) -> PlantState {
        self.plant.state()
    }

    /// The true pose, theta wrapped.
    pub fn true_pose(&self) -> Pose {
        self.plant.state().pose()
    }

    /// The odometry's current pose estimate, theta wrapped.
    pub fn estimate(&self) -> Pose {
        self.odometry.pose()
    }

    /// The velocity command V_d = [v, w] the robot sent in the last sample (m/s, rad/s; zero
    /// before the first): the robot's own knowledge of what its wheels are being driven to.
    pub fn last_command(&self) -> [f64; 2] {
        self.last_v_d
    }

    /// Tells the simulator the reference was rebuilt (a replan): the next sample takes dV_c/dt as
    /// zero instead of differencing across the jump in V_c.
    pub fn reference_restarted(&mut self) {
        self.last_v_c = None;
    }

    /// The odometry, e.g. to correct it at a known point ([`Odometry::correct`]).
    pub fn odometry_mut(&mut self) -> &mut Odometry {
        &mut self.odometry
    }

    /// The dynamic controller.
    pub fn controller(&self) -> &dyn DynamicController {
        self.controller.as_ref()
    }

    /// The true plant (parameters and state).
    pub fn plant(&self) -> &TruePlant {
        &self.plant
    }

    /// Runs one controller sample toward `reference` (the reference at [`Simulator::time`]) and
    /// returns its record (the state at the start of the sample and the command applied over it):
    /// [`Simulator::sense`], then [`Simulator::act`].
    pub fn step_sample(&mut self, reference: &RefState) -> SampleRecord {
        self.sense();
        self.act(reference)
    }

    /// Reads the encoders at the start of the coming sample and returns the odometry's estimate
    /// and measured velocities: what the robot knows of itself when it decides. Reading twice
    /// before [`Simulator::act`] returns the same reading.
    pub fn sense(&mut self) -> OdometryReading {
        if let Some(r) = self.reading {
            return r;
        }
        let dt = if self.k == 0 { 0.0 } else { self.dt };
        let r = match &self.plant {
            TruePlant::Velocity(p) => self.odometry.read(&p.state, dt),
            wheels => self.odometry.read_travel(wheels.wheel_travel(self.odometry.track()), dt),
        };
        self.reading = Some(r);
        r
    }

    /// Replaces the estimate by a position fix taken at the start of the coming sample.
    pub fn correct_estimate(&mut self, pose: Pose) {
        self.sense();
        self.odometry.correct(pose);
        if let Some(r) = &mut self.reading {
            r.pose = self.odometry.pose();
        }
    }

    /// Runs the coming sample toward `reference`: the kinematic law and the dynamic controller
    /// act on the odometry's reading ([`Simulator::sense`], taken now if it was not), and the
    /// plant moves for one period. Returns the sample's record.
    pub fn act(&mut self, reference: &RefState) -> SampleRecord {
        let t = self.time();
        let reading = self.sense();
        self.reading = None;
        let e = posture_error(reading.pose, reference);
        let v_c = self.kinematic.command(e, reference);
        let v_c_dot = match self.last_v_c {
            Some(p) => [(v_c[0] - p[0]) / self.dt, (v_c[1] - p[1]) / self.dt],
            None => [0.0; 2],
        };
        self.last_v_c = Some(v_c);
        let cmd = self.controller.command(&ControlInput {
            v_c,
            v_c_dot,
            v_meas: reading.velocity,
            dt: self.dt,
        });

        let noise = self.draw_noise();
        let st = self.plant.state();
        let truth = self.plant.dyn_params();
        let record = SampleRecord {
            t,
            ref_pose: reference.pose().wrapped(),
            ref_vel: [reference.v, reference.omega],
            pose: st.pose(),
            vel: [st.v, st.omega],
            est_pose: reading.pose,
            meas_vel: reading.velocity,
            posture_error: e,
            v_c,
            v_d: cmd.v_d,
            saturated: cmd.saturated,
            disturbance: self.disturbance.value(t, self.step_time, noise),
            plant_k12: [truth.k[0], truth.k[1]],
            adaptive: self.controller.adaptive_params(),
            m2: self.controller.lyapunov_m2([st.v - v_c[0], st.omega - v_c[1]], &truth),
        };
        self.advance(t, cmd.v_d, noise);
        record
    }

    /// Runs the coming sample with the command `v_d` sent as it is, without the kinematic law
    /// and the dynamic controller (an open-loop experiment, e.g. an identification's excitation):
    /// returns the odometry's reading at the start of the sample ([`Simulator::sense`]) and
    /// moves the plant for one period. Disturbances, parameter changes and noise act as in
    /// [`Simulator::act`].
    pub fn act_command(&mut self, v_d: [f64; 2]) -> OdometryReading {
        let t = self.time();
        let reading = self.sense();
        self.reading = None;
        self.last_v_c = None;
        let noise = self.draw_noise();
        self.advance(t, v_d, noise);
        reading
    }

    fn draw_noise(&mut self) -> [f64; 2] {
        [
            self.disturbance.noise_std[0]
                * if self.disturbance.noise_std[0] > 0.0 { self.rng.normal() } else { 0.0 },
            self.disturbance.noise_std[1]
                * if self.disturbance.noise_std[1] > 0.0 { self.rng.normal() } else { 0.0 },
        ]
    }

    /// Applies a parameter change whose time has come and integrates the plant over the sample
    /// starting at `t` with the command `v_d` and the sample's disturbance noise.
    fn advance(&mut self, t: f64, v_d: [f64; 2], noise: [f64; 2]) {
        self.last_v_d = v_d;
        if let Some(ch) = self.change {
            if t >= ch.t {
                self.plant.update(ch.params);
                self.change = None;
            }
        }
        self.plant.send_command(v_d);
        for i in 0..self.substeps {
            let ts = t + i as f64 * self.h;
            let d = self.disturbance.value(ts, self.step_time, noise);
            self.plant.step(v_d, d, self.h);
        }
        self.k += 1;
    }
}

/// Runs `trajectory` from t = 0 to its duration with controller `kind` under `scenario`.
///
/// # Errors
/// Invalid configuration, or a trajectory whose duration is not finite and positive.
pub fn run(
    trajectory: &dyn Trajectory,
    trajectory_name: &str,
    kind: ControllerKind,
    scenario: Scenario,
    cfg: &TrackConfig,
) -> Result<Log, SimError> {
    let duration = trajectory.duration();
    if !(duration.is_finite() && duration > 0.0 && duration < 1e7) {
        let e = InvalidParam::new("trajectory duration", duration, "finite and in (0, 1e7) s");
        return Err(e.into());
    }
    let r0 = trajectory.sample(0.0);
    let mut sim = Simulator::for_scenario(cfg, kind, scenario, r0.pose(), duration)?;
    let n = (duration / cfg.sim.dt_control + 1e-9).floor() as usize;
    let mut records = Vec::with_capacity(n + 1);
    for _ in 0..=n {
        let r = trajectory.sample(sim.time());
        records.push(sim.step_sample(&r));
    }
    Ok(Log {
        controller: kind.name().into(),
        scenario: scenario.name().into(),
        trajectory: trajectory_name.into(),
        dt_control: cfg.sim.dt_control,
        limits: cfg.robot.limits,
        records,
    })
}
