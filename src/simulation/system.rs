//! The closed loop as one system of equations, `dx/dt = f(t, x)` with
//! `x = [q, qd, W]`: the plant (the arm, with its payload, friction, stops and the
//! wall), the drive (torque saturation) and the controller.
//!
//! At each evaluation, in this order:
//! 1. the reference at `t`;
//! 2. the plant's `M(q)` and `C(q, qd) qd + g(q)` (the first half of forward
//!    dynamics), which the controller reuses when its model is the plant's;
//! 3. the tool's position and velocity and the wall's contact force (when a wall
//!    or a task-space controller needs them);
//! 4. the control law's torque `tau_c` (at every evaluation for continuous
//!    control; with a zero-order hold only at the sample instants, held between);
//! 5. the drive's torque `tau_a = clamp(tau_c, -tau_max, tau_max)`;
//! 6. everything else on the joints: `tau = tau_a - tau_friction + tau_stops +
//!    J_v^T F_wall`;
//! 7. the plant's accelerations `qdd = M^-1 (tau - C qd - g)` (Craig (6.59)
//!    solved for qdd), and the power `dW/dt = qd . tau` of all but gravity, so
//!    that `T + U - W` stays constant (Craig (6.69)-(6.75): `d(T + U)/dt = qd . tau`).

use glam::DVec3;

use super::control::{Input, Law, Speed};
use super::friction::JointFriction;
use super::integrator::Dynamics;
use super::payload::with_payload;
use super::reference::Reference;
use super::spec::Spec;
use super::stops::Stops;
use super::wall::Contact;
use super::wall::Wall;
use super::warnings::largest_generalized_eigenvalue;
use crate::dynamics::{mass_and_bias, mass_matrix, rnea_split, solve_accelerations, TorqueSplit};
use crate::kinematics::{jacobian, wrench_torques};
use crate::linalg::{cholesky, cholesky_solve};
use crate::model::{Model, MAX_DOF};
use crate::Data;

/// What the last evaluation found, at its `(t, x)`: what a run records.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Now {
    /// The reference and its rates.
    pub q_ref: [f64; MAX_DOF],
    /// rad/s or m/s.
    pub qd_ref: [f64; MAX_DOF],
    /// The controller's torque.
    pub tau_commanded: [f64; MAX_DOF],
    /// The drive's torque (after saturation).
    pub tau_applied: [f64; MAX_DOF],
    /// The wall's push on the tool.
    pub contact: Contact,
}

/// How fast each effect makes the arm move near the start (see
/// [`super::warnings`]): the controller, the stops, the wall, friction.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct Rates {
    pub controller: Speed,
    pub stops: Speed,
    pub wall: Speed,
    pub friction: Speed,
}

/// The closed loop.
pub(crate) struct System {
    n: usize,
    /// The arm as it really is (with the payload).
    pub plant: Model,
    data: Data,
    /// The plant's kinematics at the evaluated q (when needed).
    kin: Data,
    /// Scratch space for the recorded samples' energies and tool.
    scratch: Data,
    /// The controller, on its own model.
    pub law: Law,
    reference: Reference,
    from: [f64; MAX_DOF],
    cursor: usize,
    qdd_ref: [f64; MAX_DOF],
    friction: JointFriction,
    stops: Option<Stops>,
    wall: Option<Wall>,
    /// The drive's limits (infinite where none).
    pub torque_limit: [f64; MAX_DOF],
    /// Whether the law runs at every evaluation (no zero-order hold).
    continuous: bool,
    /// Whether the controller's model is the plant's (no payload), so it may use
    /// the plant's `M` and `C qd + g`.
    shared_model: bool,
    needs_kinematics: bool,
    /// Evaluations of `f` so far.
    pub evaluations: usize,
    /// When the state stopped being finite.
    pub diverged_at: Option<f64>,
    /// The last evaluation's findings.
    pub now: Now,
}

impl System {
    /// The closed loop of `spec` on `model`, starting at rest at `q0`.
    pub fn new(model: &Model, spec: &Spec, q0: &[f64]) -> Result<System, String> {
        let n = model.dof();
        let plant = match &spec.payload {
            Some(p) => with_payload(model, p)?,
            None => model.clone(),
        };
        let mut data = Data::new(&plant);
        let law = Law::new(&spec.controller, model.clone(), q0, spec.wall.as_ref())?;
        let m = mass_matrix(&plant, &mut data, q0).to_vec();
        let inertia = held_inertias(&m, n);
        let stops = spec.stops.map(|s| Stops::new(&plant, &inertia[..n], &s));
        let mut torque_limit = [f64::INFINITY; MAX_DOF];
        for (i, joint) in plant.joints.iter().enumerate() {
            torque_limit[i] = joint.torque_limit.unwrap_or(f64::INFINITY);
        }
        if let Some(limits) = &spec.torque_limit {
            torque_limit[..n].copy_from_slice(limits);
        }
        let mut from = [0.0; MAX_DOF];
        from[..n].copy_from_slice(q0);
        let needs_kinematics = spec.wall.is_some() || law.needs_kinematics();
        Ok(System {
            n,
            kin: Data::new(&plant),
            scratch: Data::new(&plant),
            data,
            law,
            reference: spec.reference.clone(),
            from,
            cursor: 0,
            qdd_ref: [0.0; MAX_DOF],
            friction: JointFriction::of(&plant, &spec.friction),
            stops,
            wall: spec.wall,
            torque_limit,
            continuous: spec.control_rate.is_none(),
            shared_model: plant == *model,
            needs_kinematics,
            evaluations: 0,
            diverged_at: None,
            now: Now {
                q_ref: [0.0; MAX_DOF],
                qd_ref: [0.0; MAX_DOF],
                tau_commanded: [0.0; MAX_DOF],
                tau_applied: [0.0; MAX_DOF],
                contact: Contact::default(),
            },
            plant,
        })
    }

    /// The stops, if any.
    pub fn stops(&self) -> Option<&Stops> {
        self.stops.as_ref()
    }

    /// `f(t, x)` into `xdot`; with `sample`, the control law is evaluated even
    /// under a zero-order hold (a sample instant) and its torque held from here.
    pub fn evaluate(
        &mut self,
        t: f64,
        x: &[f64],
        xdot: &mut [f64],
        sample: bool,
    ) -> Result<(), String> {
        let n = self.n;
        self.evaluations += 1;
        if x.iter().any(|v| !v.is_finite()) {
            self.diverged_at.get_or_insert(t);
            return Err(format!("the motion blew up at t = {t} s"));
        }
        let (q, qd) = (&x[..n], &x[n..2 * n]);
        let now = &mut self.now;
        self.reference.at(
            t,
            &self.from[..n],
            &mut self.cursor,
            &mut now.q_ref[..n],
            &mut now.qd_ref[..n],
            &mut self.qdd_ref[..n],
        );
        // The plant's M and C qd + g at (q, qd).
        mass_and_bias(&self.plant, &mut self.data, q, qd).map_err(|e| format!("t = {t} s: {e}"))?;
        // The tool, and the wall's push on it.
        let mut tool_velocity = DVec3::ZERO;
        if self.needs_kinematics {
            jacobian(&self.plant, &mut self.kin, q);
            tool_velocity = self
                .kin
                .jacobian
                .iter()
                .zip(qd)
                .map(|(c, &r)| DVec3::new(c[0], c[1], c[2]) * r)
                .sum();
            now.contact = match &self.wall {
                Some(w) => w.contact(self.kin.tool.translation, tool_velocity),
                None => Contact::default(),
            };
        }
        // The control law.
        if self.continuous || sample {
            let input = Input {
                q,
                qd,
                q_ref: &now.q_ref[..n],
                qd_ref: &now.qd_ref[..n],
                qdd_ref: &self.qdd_ref[..n],
                terms: self.shared_model.then_some(&self.data),
                kin: &self.kin,
                tool_velocity,
                contact: now.contact,
            };
            self.law.torque(&input, &mut now.tau_commanded[..n])?;
        }
        // The drive, then every torque on the joints.
        let mut tau = [0.0; MAX_DOF];
        for i in 0..n {
            let limit = self.torque_limit[i];
            now.tau_applied[i] = now.tau_commanded[i].clamp(-limit, limit);
        }
        let mut other = [0.0; MAX_DOF];
        self.friction.torque(qd, &mut other[..n]);
        for i in 0..n {
            tau[i] = now.tau_applied[i] - other[i];
        }
        if let Some(stops) = &self.stops {
            stops.torque(q, qd, &mut other[..n]);
            for i in 0..n {
                tau[i] += other[i];
            }
        }
        if now.contact.touching() {
            // tau = J_v^T F (Craig section 5.9).
            wrench_torques(&self.kin, now.contact.force, DVec3::ZERO, &mut other[..n]);
            for i in 0..n {
                tau[i] += other[i];
            }
        }
        // An acceleration that overflows is the motion blowing up, as a state
        // that stops being finite is.
        let qdd = match solve_accelerations(&mut self.data, &tau[..n]) {
            Ok(qdd) => qdd,
            Err(e) => {
                self.diverged_at.get_or_insert(t);
                return Err(format!("t = {t} s: {e}"));
            }
        };
        xdot[..n].copy_from_slice(qd);
        xdot[n..2 * n].copy_from_slice(qdd);
        xdot[2 * n] = (0..n).map(|i| qd[i] * tau[i]).sum();
        Ok(())
    }

    /// The tool origin (base frame), the kinetic and the potential energy of the
    /// plant at `q, qd`: one Newton-Euler pass (each joint's trig once).
    pub fn tool_and_energy(&mut self, q: &[f64], qd: &[f64]) -> (DVec3, f64, f64) {
        let zeros = [0.0; MAX_DOF];
        let mut split = TorqueSplit::default();
        rnea_split(
            &self.plant,
            &mut self.scratch,
            q,
            qd,
            &zeros[..self.n],
            &mut split,
        );
        (
            self.scratch.tool.translation,
            split.kinetic,
            split.potential,
        )
    }

    /// How fast each effect makes the arm move near `q0` (see [`super::warnings`]).
    pub fn rates(&mut self, q0: &[f64]) -> Rates {
        let n = self.n;
        let mass = mass_matrix(&self.plant, &mut self.data, q0).to_vec();
        let mut rates = Rates {
            controller: self.law.speed(&mass),
            ..Rates::default()
        };
        // (M^-1)_ii: each joint's own response to a torque on it.
        let inertia = held_inertias(&mass, n);
        let inverse_diagonal = inertia.map(|m| if m > 0.0 { 1.0 / m } else { 0.0 });
        let faster = |a: Speed, omega2: f64, rate: f64| Speed {
            omega2: a.omega2.max(omega2),
            rate: a.rate.max(rate),
        };
        if let Some(s) = &self.stops {
            for i in 0..n {
                let w = inverse_diagonal[i];
                rates.stops = faster(rates.stops, s.stiffness[i] * w, s.damping[i] * w);
            }
        }
        for i in 0..n {
            let rate = self.friction.slope_at_rest(i) * inverse_diagonal[i];
            rates.friction = faster(rates.friction, 0.0, rate);
        }
        if let Some(wall) = &self.wall {
            // 1 / m_n = n^T J_v M^-1 J_v^T n: the stiffness J^T k n n^T J, rank one.
            jacobian(&self.plant, &mut self.kin, q0);
            let normal = wall.unit_normal();
            let across: Vec<f64> = self
                .kin
                .jacobian
                .iter()
                .map(|c| DVec3::new(c[0], c[1], c[2]).dot(normal))
                .collect();
            let mut stiffness = vec![0.0; n * n];
            for i in 0..n {
                for j in 0..n {
                    stiffness[i * n + j] = across[i] * across[j];
                }
            }
            let inv_mass = largest_generalized_eigenvalue(&mass, &stiffness, n);
            rates.wall = Speed {
                omega2: wall.stiffness * inv_mass,
                rate: wall.damping * inv_mass,
            };
        }
        rates
    }
}

/// Each joint's inertia when it alone is held and the others move freely,
/// `1 / (M^-1)_ii` (0 if `m` is not positive definite).
fn held_inertias(m: &[f64], n: usize) -> [f64; MAX_DOF] {
    let mut factor = [0.0; MAX_DOF * MAX_DOF];
    let mut out = [0.0; MAX_DOF];
    if cholesky(m, &mut factor[..n * n], n) {
        for i in 0..n {
            let mut e = [0.0; MAX_DOF];
            e[i] = 1.0;
            cholesky_solve(&factor[..n * n], &mut e[..n], n);
            out[i] = 1.0 / e[i];
        }
    }
    out
}

impl Dynamics for System {
    fn derivative(&mut self, t: f64, x: &[f64], xdot: &mut [f64]) -> Result<(), String> {
        self.evaluate(t, x, xdot, false)
    }
}
