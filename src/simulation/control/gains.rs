//! A joint controller's gains: given directly, or from the natural frequency and
//! damping ratio the closed loop should have.
//!
//! A joint with inertia `m` under `tau = kp e + kd edot` moves as
//! `m edd + kd edot + kp e = 0`: natural frequency `wn = sqrt(kp / m)`, damping
//! ratio `zeta = kd / (2 sqrt(kp m))`, critically damped at `zeta = 1`
//! (Craig sections 9.3-9.4: the second-order system and its critical damping).
//!
//! - **Computed torque** divides the arm's inertia out (Craig 10.4-10.6), so its
//!   error obeys `edd + kd edot + kp e = 0` with `m = 1`: `kp = wn^2`, `kd = 2 zeta wn`.
//! - **PD and PD plus gravity** see each joint's own inertia, taken as the
//!   diagonal of the mass matrix at the start: `kp_i = M_ii(q0) wn^2`,
//!   `kd_i = 2 zeta wn M_ii(q0)`. Equal gains on every joint would give LittleRA's
//!   light wrist a far faster loop than its shoulder (64 N m/rad rings the 0.06 kg
//!   wrist at ~800 rad/s).
//!
//! Given `kp` without `kd`, `kd` is chosen for damping ratio `zeta` the same way:
//! `kd = 2 zeta sqrt(kp m)`.

use crate::model::{Model, MAX_DOF};

/// The natural frequency of the closed loop when a spec gives no gains, rad/s.
pub const DEFAULT_NATURAL_FREQUENCY: f64 = 20.0;

/// How a joint controller's gains are given.
#[derive(Clone, Debug, PartialEq)]
pub enum Gains {
    /// `kp` per joint (N m/rad, or 1/s^2 for computed torque), and `kd` per joint
    /// (`None`: for damping ratio `damping`).
    Direct {
        /// Proportional gains, one per joint, >= 0.
        kp: Vec<f64>,
        /// Derivative gains, one per joint, >= 0.
        kd: Option<Vec<f64>>,
        /// The damping ratio `kd` is chosen for when it is not given.
        damping: f64,
    },
    /// From the loop's natural frequency (rad/s) and damping ratio.
    Frequency {
        /// `wn`, rad/s, > 0.
        natural_frequency: f64,
        /// `zeta`, >= 0 (1: critically damped).
        damping: f64,
    },
}

impl Default for Gains {
    /// `wn = 20 rad/s`, critically damped.
    fn default() -> Self {
        Gains::Frequency {
            natural_frequency: DEFAULT_NATURAL_FREQUENCY,
            damping: 1.0,
        }
    }
}

impl Gains {
    /// Checks the numbers; `place` is the field's name (`spec.controller`).
    pub fn validate(&self, model: &Model, place: &str) -> Result<(), String> {
        let non_negative = |what: &str, v: &[f64]| -> Result<(), String> {
            let what = format!("{place}.{what}");
            model.check_joint_vector(&what, v)?;
            match v.iter().position(|x| *x < 0.0) {
                Some(i) => Err(format!("{what}[{i}]: must be >= 0 (got {})", v[i])),
                None => Ok(()),
            }
        };
        match self {
            Gains::Direct { kp, kd, damping } => {
                non_negative("kp", kp)?;
                if let Some(kd) = kd {
                    non_negative("kd", kd)?;
                }
                crate::problems::non_negative(&format!("{place}.damping"), *damping)
            }
            Gains::Frequency {
                natural_frequency,
                damping,
            } => {
                crate::problems::positive(
                    &format!("{place}.naturalFrequency"),
                    *natural_frequency,
                )?;
                crate::problems::non_negative(&format!("{place}.damping"), *damping)
            }
        }
    }

    /// The gains per joint, into `kp` and `kd`. `inertia` is each joint's inertia
    /// (`M_ii(q0)` for PD; all 1 for computed torque).
    pub fn resolve(&self, inertia: &[f64], kp: &mut [f64; MAX_DOF], kd: &mut [f64; MAX_DOF]) {
        for (i, &m) in inertia.iter().enumerate() {
            (kp[i], kd[i]) = match self {
                Gains::Direct {
                    kp: p,
                    kd: d,
                    damping,
                } => (
                    p[i],
                    d.as_ref()
                        .map_or_else(|| 2.0 * damping * (p[i] * m).sqrt(), |d| d[i]),
                ),
                Gains::Frequency {
                    natural_frequency: wn,
                    damping: zeta,
                } => (m * wn * wn, 2.0 * zeta * wn * m),
            };
        }
    }
}
