//! What to simulate: the controller, the reference, the start, how long, how to
//! integrate, and the world around the arm (a payload, a wall, friction, the
//! joint-limit stops), with the checks that name the field at fault.
//!
//! The field names in messages are the JavaScript API's (`spec.controller.kp[2]`),
//! so the browser and a Rust program read the same words.

use glam::DVec3;

use super::control::Controller;
use super::reference::Reference;
use super::wall::Wall;
use crate::model::Model;
use crate::problems::{finite3, non_negative, positive};

/// The most integration steps one run may take (a longer run would freeze a page).
pub const MAX_STEPS: usize = 5_000_000;

/// The most recorded samples one run may have.
pub const MAX_SAMPLES: usize = 200_001;

/// The integration step when a spec does not say, s.
pub const DEFAULT_STEP: f64 = 1e-3;

/// The spacing of recorded samples when a spec does not say, s (1 kHz).
pub const DEFAULT_OUTPUT_STEP: f64 = 1e-3;

/// How the equations of motion are integrated.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Integrator {
    /// The classical fourth-order Runge-Kutta method, fixed step `step` (s).
    Rk4 {
        /// s.
        step: f64,
    },
    /// Semi-implicit (symplectic) Euler, fixed step: the velocity first, then the
    /// position with the new velocity. First order, but its energy error stays
    /// bounded instead of drifting.
    SemiImplicitEuler {
        /// s.
        step: f64,
    },
    /// Dormand-Prince 5(4) with adaptive steps (MATLAB's `ode45`, SciPy's
    /// `solve_ivp(method="RK45")`): each step's error estimate is kept below
    /// `atol + rtol |x|` per state entry, in the RMS norm SciPy uses.
    Rk45 {
        /// Relative tolerance (SciPy's default 1e-3).
        rtol: f64,
        /// Absolute tolerance (SciPy's default 1e-6), in the state's units (rad,
        /// rad/s, m, m/s, J).
        atol: f64,
        /// The longest step, s (`f64::INFINITY`: no bound).
        max_step: f64,
    },
}

impl Integrator {
    /// The name in the API: `rk4`, `semi-implicit-euler` or `rk45`.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Integrator::Rk4 { .. } => "rk4",
            Integrator::SemiImplicitEuler { .. } => "semi-implicit-euler",
            Integrator::Rk45 { .. } => "rk45",
        }
    }

    /// The fixed step, or `None` for the adaptive method.
    #[must_use]
    pub fn fixed_step(self) -> Option<f64> {
        match self {
            Integrator::Rk4 { step } | Integrator::SemiImplicitEuler { step } => Some(step),
            Integrator::Rk45 { .. } => None,
        }
    }

    /// RK45 with SciPy's default tolerances (rtol 1e-3, atol 1e-6) and no step bound.
    #[must_use]
    pub fn rk45() -> Self {
        Integrator::Rk45 {
            rtol: 1e-3,
            atol: 1e-6,
            max_step: f64::INFINITY,
        }
    }
}

/// A mass the plant carries at its tool but the controller does not know of: the
/// model mismatch that shows what model-based control loses with a wrong model.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Payload {
    /// kg, >= 0.
    pub mass: f64,
    /// Where it sits, in the tool frame, m (a point mass).
    pub com: DVec3,
}

/// Which joint friction the plant has.
#[derive(Clone, Debug, PartialEq)]
pub struct FrictionSpec {
    /// Whether there is any.
    pub enabled: bool,
    /// Per joint, replacing the model's (`None`: the model's, 0 where it has none).
    pub viscous: Option<Vec<f64>>,
    /// Per joint, replacing the model's.
    pub coulomb: Option<Vec<f64>>,
    /// The speed over which Coulomb friction rises from 0 to its full value,
    /// rad/s or m/s (see [`super::friction`]).
    pub smoothing: f64,
}

/// The Coulomb smoothing speed when a spec does not say, rad/s (or m/s).
pub const DEFAULT_FRICTION_SMOOTHING: f64 = 0.01;

impl Default for FrictionSpec {
    /// The model's friction.
    fn default() -> Self {
        FrictionSpec {
            enabled: true,
            viscous: None,
            coulomb: None,
            smoothing: DEFAULT_FRICTION_SMOOTHING,
        }
    }
}

/// The joint-limit stops: a stiff, damped spring beyond each limit whose stiffness
/// and damping are scaled by the joint's inertia at the start, so every joint stops
/// alike (see [`super::stops`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StopsSpec {
    /// The stop's natural frequency, rad/s.
    pub natural_frequency: f64,
    /// Its damping ratio (1: critically damped, a bounce at e^-2 of the speed).
    pub damping: f64,
}

impl Default for StopsSpec {
    fn default() -> Self {
        StopsSpec {
            natural_frequency: 100.0,
            damping: 1.0,
        }
    }
}

/// A simulation to run.
#[derive(Clone, Debug, PartialEq)]
pub struct Spec {
    /// What computes the joint torques.
    pub controller: Controller,
    /// What the controller follows (`Reference::Hold`: stay at `from`).
    pub reference: Reference,
    /// Where the arm starts, at rest (`None`: where the reference starts).
    pub from: Option<Vec<f64>>,
    /// How long, s (`None`: until the reference ends; required without one).
    pub duration: Option<f64>,
    /// How the motion is integrated.
    pub integrator: Integrator,
    /// The controller's sampling rate, Hz: its torques are held between samples (a
    /// zero-order hold). `None`: continuous control, the law evaluated at every
    /// integrator stage.
    pub control_rate: Option<f64>,
    /// The spacing of the recorded samples, s (`None`: 1 ms, or the step if longer).
    pub output_step: Option<f64>,
    /// A mass at the tool that only the plant carries.
    pub payload: Option<Payload>,
    /// A wall the tool can touch.
    pub wall: Option<Wall>,
    /// Joint friction.
    pub friction: FrictionSpec,
    /// The joint-limit stops (`None`: the joints pass their limits freely).
    pub stops: Option<StopsSpec>,
    /// Per-joint torque limits replacing the model's `torqueLimit`
    /// (`f64::INFINITY`: none).
    pub torque_limit: Option<Vec<f64>>,
}

impl Spec {
    /// A spec for `controller` with the defaults: holding `from`, RK4 at 1 ms,
    /// continuous control, the model's friction and torque limits, the stops on.
    #[must_use]
    pub fn new(controller: Controller) -> Self {
        Spec {
            controller,
            reference: Reference::Hold,
            from: None,
            duration: None,
            integrator: Integrator::Rk4 { step: DEFAULT_STEP },
            control_rate: None,
            output_step: None,
            payload: None,
            wall: None,
            friction: FrictionSpec::default(),
            stops: Some(StopsSpec::default()),
            torque_limit: None,
        }
    }

    /// The start, at rest: `from`, else the reference's start, else zeros.
    #[must_use]
    pub fn start(&self, model: &Model) -> Vec<f64> {
        if let Some(from) = &self.from {
            return from.clone();
        }
        let mut q = vec![0.0; model.dof()];
        self.reference.start(&mut q);
        q
    }

    /// How long the run lasts, s.
    pub fn run_time(&self) -> Result<f64, String> {
        match (self.duration, self.reference.end_time()) {
            (Some(d), _) => Ok(d),
            (None, Some(t)) if t > 0.0 => Ok(t),
            _ => Err("spec.duration: missing (s; needed unless the reference moves)".into()),
        }
    }

    /// The spacing of the recorded samples, s.
    #[must_use]
    pub fn sample_step(&self) -> f64 {
        self.output_step
            .unwrap_or_else(|| match self.integrator.fixed_step() {
                Some(h) if h > DEFAULT_OUTPUT_STEP => h,
                Some(h) => h * (DEFAULT_OUTPUT_STEP / h).round().max(1.0),
                None => DEFAULT_OUTPUT_STEP,
            })
    }

    /// Checks every field; the message names the first one at fault. A trajectory
    /// as the reference is planned to check it (and its duration).
    pub fn validate(&self, model: &Model) -> Result<(), String> {
        if let Reference::Trajectory(_) = self.reference {
            let mut planned = self.clone();
            planned.reference = self.reference.planned(model)?;
            return planned.validate(model);
        }
        let n = model.dof();
        if let Some(from) = &self.from {
            model.check_joint_vector("spec.from", from)?;
        }
        self.reference.validate(model)?;
        if let Some(d) = self.duration {
            positive("spec.duration", d)?;
        }
        let duration = self.run_time()?;
        match self.integrator {
            Integrator::Rk4 { step } | Integrator::SemiImplicitEuler { step } => {
                positive("spec.step", step)?;
                let steps = (duration / step).ceil();
                if steps > MAX_STEPS as f64 {
                    return Err(format!(
                        "spec.step: {duration} s in steps of {step} s is {steps} steps; at most {MAX_STEPS}"
                    ));
                }
            }
            Integrator::Rk45 {
                rtol,
                atol,
                max_step,
            } => {
                positive("spec.rtol", rtol)?;
                positive("spec.atol", atol)?;
                if rtol < 1e-13 {
                    return Err(format!(
                        "spec.rtol: must be >= 1e-13, the most f64 arithmetic can hold (got {rtol})"
                    ));
                }
                if max_step.is_nan() || max_step <= 0.0 {
                    return Err(format!("spec.maxStep: must be > 0 (got {max_step})"));
                }
            }
        }
        if let Some(rate) = self.control_rate {
            positive("spec.controlRate", rate)?;
            let samples = duration * rate;
            if samples > MAX_STEPS as f64 {
                return Err(format!(
                    "spec.controlRate: {rate} Hz over {duration} s is {samples} control samples; at most {MAX_STEPS}"
                ));
            }
        }
        if let Some(h) = self.output_step {
            positive("spec.outputStep", h)?;
        }
        let samples = (duration / self.sample_step()).floor() + 2.0;
        if samples > MAX_SAMPLES as f64 {
            return Err(format!(
                "spec.outputStep: {duration} s every {} s is {samples} samples; at most {MAX_SAMPLES} (record less often)",
                self.sample_step()
            ));
        }
        if let Some(p) = &self.payload {
            if !(p.mass.is_finite() && p.mass >= 0.0) {
                return Err(format!(
                    "spec.payload.mass: must be a finite number >= 0 (got {})",
                    p.mass
                ));
            }
            finite3("spec.payload.com", p.com)?;
        }
        if let Some(w) = &self.wall {
            finite3("spec.wall.point", w.point)?;
            finite3("spec.wall.normal", w.normal)?;
            if w.normal.length() < 1e-12 {
                return Err("spec.wall.normal: must not be zero".into());
            }
            positive("spec.wall.stiffness", w.stiffness)?;
            non_negative("spec.wall.damping", w.damping)?;
        }
        let f = &self.friction;
        for (what, v) in [("viscous", &f.viscous), ("coulomb", &f.coulomb)] {
            if let Some(v) = v {
                let place = format!("spec.friction.{what}");
                model.check_joint_vector(&place, v)?;
                if let Some(i) = v.iter().position(|x| *x < 0.0) {
                    return Err(format!("{place}[{i}]: must be >= 0 (got {})", v[i]));
                }
            }
        }
        positive("spec.friction.smoothing", f.smoothing)?;
        if let Some(s) = &self.stops {
            positive("spec.stops.naturalFrequency", s.natural_frequency)?;
            non_negative("spec.stops.damping", s.damping)?;
        }
        if let Some(limits) = &self.torque_limit {
            if limits.len() != n {
                return Err(format!(
                    "spec.torqueLimit: {} entries but {} has {n} joints",
                    limits.len(),
                    model.name
                ));
            }
            if let Some(i) = limits.iter().position(|x| x.is_nan() || *x <= 0.0) {
                return Err(format!(
                    "spec.torqueLimit[{i}]: must be > 0 (got {})",
                    limits[i]
                ));
            }
        }
        self.controller.validate(model, self.wall.as_ref())
    }
}
