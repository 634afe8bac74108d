//! The controllers: what turns the reference and the measured state into joint
//! torques (Craig chapters 9-11).
//!
//! - [`joint`]: independent-joint PD, PD plus gravity compensation, computed
//!   torque, with gains from [`gains`].
//! - [`task_space`]: the tool's position as the controlled quantity, shared by
//!   [`impedance`] control against a wall and [`hybrid`] position/force control
//!   on it.
//!
//! Each law runs on the controller's own model (without a payload the plant
//! carries) and its own scratch space.

pub mod gains;
pub(crate) mod hybrid;
pub(crate) mod impedance;
pub(crate) mod joint;
pub(crate) mod task_space;

use glam::DVec3;

pub use gains::{Gains, DEFAULT_NATURAL_FREQUENCY};

use super::wall::Contact;
use super::wall::Wall;
use crate::dynamics::mass_and_bias;
use crate::kinematics::{jacobian, tool_pose};
use crate::model::{Model, MAX_DOF};
use crate::problems::{finite3, non_negative, positive};
use crate::Data;
use hybrid::HybridLaw;
use impedance::ImpedanceLaw;
use task_space::{tool_reference, TaskSpace};

/// Impedance control's settings (see [`impedance`]).
#[derive(Clone, Debug, PartialEq)]
pub struct Impedance {
    /// Stiffness along the base's x, y, z, N/m (`None`: from `natural_frequency`
    /// and the task's apparent mass at the start).
    pub stiffness: Option<DVec3>,
    /// rad/s: the tool's natural frequency (and, for a redundant arm, the
    /// posture's).
    pub natural_frequency: f64,
    /// The damping ratio.
    pub damping: f64,
    /// A fixed point for the tool, base frame (`None`: the reference's tool).
    pub target: Option<DVec3>,
}

impl Default for Impedance {
    fn default() -> Self {
        Impedance {
            stiffness: None,
            natural_frequency: DEFAULT_NATURAL_FREQUENCY,
            damping: 1.0,
            target: None,
        }
    }
}

/// Hybrid position/force control's settings (see [`hybrid`]); it needs a wall.
#[derive(Clone, Debug, PartialEq)]
pub struct Hybrid {
    /// The force to press on the wall with, N, >= 0.
    pub force: f64,
    /// The position loop's natural frequency along the wall, rad/s.
    pub natural_frequency: f64,
    /// Its damping ratio.
    pub damping: f64,
    /// The force loop's natural frequency, rad/s (`None`: `natural_frequency`).
    pub force_frequency: Option<f64>,
    /// Its damping ratio (`None`: `damping`).
    pub force_damping: Option<f64>,
    /// The wall stiffness the law assumes, N/m (`None`: the wall's own).
    pub environment_stiffness: Option<f64>,
    /// A fixed point for the tool along the wall, base frame (`None`: the
    /// reference's tool).
    pub target: Option<DVec3>,
}

impl Default for Hybrid {
    fn default() -> Self {
        Hybrid {
            force: 0.0,
            natural_frequency: DEFAULT_NATURAL_FREQUENCY,
            damping: 1.0,
            force_frequency: None,
            force_damping: None,
            environment_stiffness: None,
            target: None,
        }
    }
}

/// Which control law, with its settings.
#[derive(Clone, Debug, PartialEq)]
pub enum Controller {
    /// No torque: the arm moves under gravity (and friction, stops, the wall).
    None,
    /// Independent-joint PD.
    Pd(Gains),
    /// PD plus gravity compensation.
    PdGravity(Gains),
    /// Computed torque.
    ComputedTorque(Gains),
    /// Impedance control of the tool.
    Impedance(Impedance),
    /// Hybrid position/force control on the wall.
    Hybrid(Hybrid),
}

impl Controller {
    /// The name in the API: `none pd pd-gravity computed-torque impedance hybrid`.
    #[must_use]
    pub fn kind(&self) -> &'static str {
        match self {
            Controller::None => "none",
            Controller::Pd(_) => "pd",
            Controller::PdGravity(_) => "pd-gravity",
            Controller::ComputedTorque(_) => "computed-torque",
            Controller::Impedance(_) => "impedance",
            Controller::Hybrid(_) => "hybrid",
        }
    }

    /// Checks the settings.
    pub fn validate(&self, model: &Model, wall: Option<&Wall>) -> Result<(), String> {
        let place = "spec.controller";
        let field = |f: &str| format!("{place}.{f}");
        match self {
            Controller::None => Ok(()),
            Controller::Pd(g) | Controller::PdGravity(g) | Controller::ComputedTorque(g) => {
                g.validate(model, place)
            }
            Controller::Impedance(c) => {
                if let Some(s) = c.stiffness {
                    finite3(&field("stiffness"), s)?;
                    if let Some(k) = s.to_array().iter().position(|x| *x < 0.0) {
                        return Err(format!(
                            "{place}.stiffness[{k}]: must be >= 0 (got {})",
                            s[k]
                        ));
                    }
                }
                positive(&field("naturalFrequency"), c.natural_frequency)?;
                non_negative(&field("damping"), c.damping)?;
                if let Some(t) = c.target {
                    finite3(&field("target"), t)?;
                }
                Ok(())
            }
            Controller::Hybrid(c) => {
                if wall.is_none() {
                    return Err(format!(
                        "{place}: hybrid control needs a wall (spec.wall) to press on"
                    ));
                }
                non_negative(&field("force"), c.force)?;
                positive(&field("naturalFrequency"), c.natural_frequency)?;
                non_negative(&field("damping"), c.damping)?;
                if let Some(w) = c.force_frequency {
                    positive(&field("forceFrequency"), w)?;
                }
                if let Some(z) = c.force_damping {
                    non_negative(&field("forceDamping"), z)?;
                }
                if let Some(k) = c.environment_stiffness {
                    positive(&field("environmentStiffness"), k)?;
                }
                if let Some(t) = c.target {
                    finite3(&field("target"), t)?;
                }
                Ok(())
            }
        }
    }
}

/// What a control law reads at one instant.
pub(crate) struct Input<'a> {
    /// The measured joint values and rates.
    pub q: &'a [f64],
    /// rad/s or m/s.
    pub qd: &'a [f64],
    /// The reference and its rates.
    pub q_ref: &'a [f64],
    /// rad/s or m/s.
    pub qd_ref: &'a [f64],
    /// rad/s^2 or m/s^2.
    pub qdd_ref: &'a [f64],
    /// The plant's `M(q)` (factored) and `C qd + g` at `(q, qd)`, with Newton-Euler's
    /// outward pass, as [`mass_and_bias`] leaves them: given when the controller's
    /// model is the plant's, so the law need not compute them again.
    pub terms: Option<&'a Data>,
    /// The plant's kinematics at `q` (Jacobian filled), for the task-space laws.
    pub kin: &'a Data,
    /// The tool's velocity, base frame.
    pub tool_velocity: DVec3,
    /// The wall's push on the tool (what a force sensor reads).
    pub contact: Contact,
}

/// The law, as it runs.
enum Kind {
    None,
    Pd,
    PdGravity,
    ComputedTorque,
    Impedance(Box<ImpedanceLaw>),
    Hybrid(Box<HybridLaw>),
}

/// A control law ready to run: its kind, gains, model and scratch space.
pub(crate) struct Law {
    kind: Kind,
    /// The controller's model (the plant's without the payload).
    model: Model,
    data: Data,
    /// Scratch space for the reference's tool (task-space laws).
    reference_data: Data,
    /// Joint gains (for the task-space laws, the posture's).
    kp: [f64; MAX_DOF],
    kd: [f64; MAX_DOF],
}

/// A speed the closed loop moves at: `omega2` the squared natural frequency,
/// `rate` the fastest damping rate (both 1/s units, for the step warnings).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct Speed {
    pub omega2: f64,
    pub rate: f64,
}

impl Law {
    /// The law for `controller` on the controller's `model`, starting at `q0`
    /// (where PD's gains are scaled and the task space is chosen).
    pub fn new(
        controller: &Controller,
        model: Model,
        q0: &[f64],
        wall: Option<&Wall>,
    ) -> Result<Law, String> {
        let n = model.dof();
        let mut data = Data::new(&model);
        let mut reference_data = Data::new(&model);
        let (mut kp, mut kd) = ([0.0; MAX_DOF], [0.0; MAX_DOF]);
        let diagonal = mass_diagonal(&model, &mut data, q0);
        let ones = [1.0; MAX_DOF];
        let kind = match controller {
            Controller::None => Kind::None,
            Controller::Pd(g) => {
                g.resolve(&diagonal[..n], &mut kp, &mut kd);
                Kind::Pd
            }
            Controller::PdGravity(g) => {
                g.resolve(&diagonal[..n], &mut kp, &mut kd);
                Kind::PdGravity
            }
            Controller::ComputedTorque(g) => {
                g.resolve(&ones[..n], &mut kp, &mut kd);
                Kind::ComputedTorque
            }
            Controller::Impedance(c) => {
                let task = start_task_space(&model, &mut data, &mut reference_data, q0)?;
                posture_gains(c.natural_frequency, c.damping, n, &mut kp, &mut kd);
                Kind::Impedance(Box::new(ImpedanceLaw::new(
                    task,
                    c.stiffness,
                    c.natural_frequency,
                    c.damping,
                    c.target,
                )))
            }
            Controller::Hybrid(c) => {
                let wall = wall.ok_or("spec.controller: hybrid control needs a wall")?;
                let task = start_task_space(&model, &mut data, &mut reference_data, q0)?;
                let normal = wall.unit_normal();
                let across = task.to_task(normal);
                let length2: f64 = across.iter().map(|x| x * x).sum();
                if length2 < 1.0 - 1e-6 {
                    return Err(format!(
                        "spec.wall.normal: must lie in the plane {} moves in (the task directions {:?} and {:?})",
                        model.name,
                        task.basis[0].to_array(),
                        task.basis[1].to_array()
                    ));
                }
                posture_gains(c.natural_frequency, c.damping, n, &mut kp, &mut kd);
                let (wn, zeta) = (c.natural_frequency, c.damping);
                let wf = c.force_frequency.unwrap_or(wn);
                let zf = c.force_damping.unwrap_or(zeta);
                Kind::Hybrid(Box::new(HybridLaw {
                    task,
                    normal,
                    force: c.force,
                    kp: wn * wn,
                    kd: 2.0 * zeta * wn,
                    kpf: wf * wf,
                    kvf: 2.0 * zf * wf,
                    environment_stiffness: c.environment_stiffness.unwrap_or(wall.stiffness),
                    target: c.target,
                }))
            }
        };
        Ok(Law {
            kind,
            model,
            data,
            reference_data,
            kp,
            kd,
        })
    }

    /// Whether the law reads the tool (and so needs the plant's Jacobian).
    pub fn needs_kinematics(&self) -> bool {
        matches!(self.kind, Kind::Impedance(_) | Kind::Hybrid(_))
    }

    /// The joint torques, into `tau`.
    pub fn torque(&mut self, input: &Input, tau: &mut [f64]) -> Result<(), String> {
        let model = &self.model;
        let n = model.dof();
        let (kp, kd) = (&self.kp[..n], &self.kd[..n]);
        // M and C qd + g of the controller's model: the plant's if they are the
        // same, else its own (only the laws that use them).
        let uses_terms = !matches!(self.kind, Kind::None | Kind::Pd | Kind::PdGravity);
        let terms: &Data = match input.terms {
            Some(terms) => terms,
            None if uses_terms => {
                mass_and_bias(model, &mut self.data, input.q, input.qd)?;
                &self.data
            }
            None => &self.data,
        };
        match &mut self.kind {
            Kind::None => tau.fill(0.0),
            Kind::Pd => joint::pd(kp, kd, input, tau),
            Kind::PdGravity => joint::pd_gravity(model, &mut self.data, kp, kd, input, tau),
            Kind::ComputedTorque => joint::computed_torque(terms, kp, kd, input, tau),
            Kind::Impedance(law) => {
                let refs = (model, &mut self.reference_data, terms);
                task_law(law.as_mut(), refs, kp, kd, input, tau)?;
            }
            Kind::Hybrid(law) => {
                let refs = (model, &mut self.reference_data, terms);
                task_law(law.as_mut(), refs, kp, kd, input, tau)?;
            }
        }
        Ok(())
    }

    /// For a task-space law, how far the arm is from a singularity at the last
    /// evaluation (see [`TaskSpace::conditioning`]); `None` for the joint laws.
    pub fn conditioning(&self) -> Option<f64> {
        match &self.kind {
            Kind::Impedance(law) => Some(law.task.conditioning),
            Kind::Hybrid(law) => Some(law.task.conditioning),
            _ => None,
        }
    }

    /// Where the law wants the tool: its fixed target, else the tool of the
    /// reference joint values.
    pub fn tool_target(&self, q_ref: &[f64]) -> DVec3 {
        match &self.kind {
            Kind::Impedance(law) if law.target.is_some() => law.target.unwrap_or_default(),
            Kind::Hybrid(law) if law.target.is_some() => law.target.unwrap_or_default(),
            _ => tool_pose(&self.model, q_ref).translation,
        }
    }

    /// How fast the closed loop moves near `q0`, for the warnings: the joint
    /// stiffness and damping the law adds, against the mass matrix `mass` there.
    pub fn speed(&self, mass: &[f64]) -> Speed {
        let n = self.model.dof();
        let max = |v: &[f64]| v.iter().fold(0.0f64, |a, &b| a.max(b));
        match &self.kind {
            Kind::None => Speed::default(),
            // M qdd = -diag(kp) q - diag(kd) qd: the eigenvalues of M^-1 K, M^-1 D.
            Kind::Pd | Kind::PdGravity => Speed {
                omega2: super::warnings::largest_generalized_eigenvalue(
                    mass,
                    &diagonal_matrix(&self.kp[..n]),
                    n,
                ),
                rate: super::warnings::largest_generalized_eigenvalue(
                    mass,
                    &diagonal_matrix(&self.kd[..n]),
                    n,
                ),
            },
            // The error dynamics edd + kd edot + kp e = 0, joint by joint.
            Kind::ComputedTorque => Speed {
                omega2: max(&self.kp[..n]),
                rate: max(&self.kd[..n]),
            },
            // K_a / m_a per task direction, and the posture's computed-torque gains.
            Kind::Impedance(law) => {
                let t = &law.task;
                let mut s = Speed {
                    omega2: max(&self.kp[..n]),
                    rate: max(&self.kd[..n]),
                };
                for a in 0..t.dim {
                    s.omega2 = s.omega2.max(law.k[a][a] * t.lambda_inv[a][a]);
                    s.rate = s.rate.max(law.d[a] * t.lambda_inv[a][a]);
                }
                s
            }
            // Craig's error dynamics, per unit mass: position and force loops.
            Kind::Hybrid(law) => Speed {
                omega2: law.kp.max(law.kpf).max(max(&self.kp[..n])),
                rate: law.kd.max(law.kvf).max(max(&self.kd[..n])),
            },
        }
    }
}

/// A control law on the tool's position: its task space, its fixed target if it
/// has one, and the task force it asks for.
pub(crate) trait TaskLaw {
    /// The task space and the fixed target.
    fn task(&mut self) -> (&mut TaskSpace, Option<DVec3>);
    /// The task force for the tool's reference `r` (position, velocity,
    /// acceleration, task coordinates), the task space brought to `input`'s state.
    fn force(&self, r: &[[f64; 3]; 3], input: &Input) -> [f64; 3];
}

impl TaskLaw for ImpedanceLaw {
    fn task(&mut self) -> (&mut TaskSpace, Option<DVec3>) {
        (&mut self.task, self.target)
    }
    fn force(&self, r: &[[f64; 3]; 3], _: &Input) -> [f64; 3] {
        ImpedanceLaw::force(self, &r[0], &r[1], &r[2])
    }
}

impl TaskLaw for HybridLaw {
    fn task(&mut self) -> (&mut TaskSpace, Option<DVec3>) {
        (&mut self.task, self.target)
    }
    fn force(&self, r: &[[f64; 3]; 3], input: &Input) -> [f64; 3] {
        self.task_force(
            &r[0],
            &r[1],
            &r[2],
            input.contact.force,
            input.tool_velocity,
        )
    }
}

/// Runs a task-space law: the task space brought to `input`'s state, the tool's
/// reference in its coordinates (a fixed target at rest, or the reference joint
/// values' tool, computed on the scratch `Data`), the law's task force, and the
/// torques `J_t^T F + C qd + g` with the posture's null-space torque.
fn task_law<L: TaskLaw>(
    law: &mut L,
    (model, reference_data, terms): (&Model, &mut Data, &Data),
    kp: &[f64],
    kd: &[f64],
    input: &Input,
    tau: &mut [f64],
) -> Result<(), String> {
    let (task, target) = law.task();
    let (x, v, a) = tool_reference(
        model,
        reference_data,
        target,
        input.q_ref,
        input.qd_ref,
        input.qdd_ref,
    );
    task.update(model, terms, input.kin, input.qd)?;
    let r = [task.to_task(x), task.to_task(v), task.to_task(a)];
    let f = law.force(&r, input);
    let (task, _) = law.task();
    task.torques(terms, &f, tau);
    task.add_posture(terms, kp, kd, input, tau);
    Ok(())
}

/// `diag(M(q))`.
fn mass_diagonal(model: &Model, data: &mut Data, q: &[f64]) -> [f64; MAX_DOF] {
    let n = model.dof();
    let m = crate::dynamics::mass_matrix(model, data, q);
    let mut out = [0.0; MAX_DOF];
    for i in 0..n {
        out[i] = m[i * n + i];
    }
    out
}

/// A diagonal `n x n` matrix, row-major.
fn diagonal_matrix(d: &[f64]) -> Vec<f64> {
    let n = d.len();
    let mut m = vec![0.0; n * n];
    for i in 0..n {
        m[i * n + i] = d[i];
    }
    m
}

/// The posture loop of a redundant arm under a task-space law: computed-torque
/// gains `wn^2`, `2 zeta wn` on the joints.
fn posture_gains(wn: f64, zeta: f64, n: usize, kp: &mut [f64; MAX_DOF], kd: &mut [f64; MAX_DOF]) {
    for i in 0..n {
        kp[i] = wn * wn;
        kd[i] = 2.0 * zeta * wn;
    }
}

/// The task space at the start, its inertia evaluated at `q0` at rest.
fn start_task_space(
    model: &Model,
    data: &mut Data,
    kin: &mut Data,
    q0: &[f64],
) -> Result<TaskSpace, String> {
    jacobian(model, kin, q0);
    let mut task = TaskSpace::new(model, kin);
    let zeros = [0.0; MAX_DOF];
    let at_rest = &zeros[..model.dof()];
    mass_and_bias(model, data, q0, at_rest).map_err(|e| format!("spec.from: {e}"))?;
    task.update(model, data, kin, at_rest)
        .map_err(|e| format!("spec.from: {e}"))?;
    Ok(task)
}
