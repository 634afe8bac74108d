//! What to plan: the kind of motion, its ends, its duration and how finely to
//! sample it, with the checks that name the field at fault.
//!
//! The field names in messages are the JavaScript API's (`spec.fromVelocity[2]`),
//! so the browser and a Rust program read the same words.

use glam::{DMat3, DVec3};

use crate::ik::{Target, TargetMode};
use crate::model::Model;
use crate::problems::{finite3, positive};

/// The most samples one trajectory may have (a bigger one would freeze a page).
pub const MAX_SAMPLES: usize = 100_000;

/// The samples a spec has when it does not say.
pub const DEFAULT_SAMPLES: usize = 101;

/// How the velocities at a spline's via points are chosen (Craig 7.3).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ViaVelocities {
    /// Chosen so the acceleration is continuous at every via point: the cubic
    /// spline.
    Continuous,
    /// Craig's heuristic: zero where the path turns back, else the mean of the
    /// slopes on either side. The acceleration may jump at a via point.
    Heuristic,
}

impl ViaVelocities {
    /// `"continuous"` or `"heuristic"`.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            ViaVelocities::Continuous => "continuous",
            ViaVelocities::Heuristic => "heuristic",
        }
    }
}

/// A tool pose a Cartesian motion goes to, in the base frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose {
    /// The tool origin, m.
    pub position: DVec3,
    /// `^0R_tool`; `None` keeps the start's orientation.
    pub rotation: Option<DMat3>,
}

/// The kinds of motion (Craig sections 7.3 and 7.5).
#[derive(Clone, Debug, PartialEq)]
pub enum Motion {
    /// A quintic per joint from `from` to `to`: position, velocity and acceleration
    /// given at both ends (Craig (7.18)-(7.19)).
    Quintic {
        /// Start joint values.
        from: Vec<f64>,
        /// End joint values.
        to: Vec<f64>,
        /// s.
        duration: f64,
        /// Start velocities (zero if `None`).
        from_velocity: Option<Vec<f64>>,
        /// End velocities (zero if `None`).
        to_velocity: Option<Vec<f64>>,
        /// Start accelerations (zero if `None`).
        from_acceleration: Option<Vec<f64>>,
        /// End accelerations (zero if `None`).
        to_acceleration: Option<Vec<f64>>,
    },
    /// A cubic per joint: position and velocity given at both ends (Craig (7.11)).
    Cubic {
        /// Start joint values.
        from: Vec<f64>,
        /// End joint values.
        to: Vec<f64>,
        /// s.
        duration: f64,
        /// Start velocities (zero if `None`).
        from_velocity: Option<Vec<f64>>,
        /// End velocities (zero if `None`).
        to_velocity: Option<Vec<f64>>,
    },
    /// Linear segments with parabolic blends: a trapezoidal velocity profile
    /// (Craig (7.21)-(7.24)). Give `velocity` and `acceleration` (the fastest move
    /// within both, every joint arriving together; a longer `duration` may be
    /// given too), or `duration` alone or with one of them.
    Lspb {
        /// Start joint values.
        from: Vec<f64>,
        /// End joint values.
        to: Vec<f64>,
        /// Largest speed per joint (rad/s or m/s).
        velocity: Option<Vec<f64>>,
        /// Blend acceleration per joint (rad/s^2 or m/s^2).
        acceleration: Option<Vec<f64>>,
        /// s.
        duration: Option<f64>,
    },
    /// Through via points at given times: one cubic per segment (Craig 7.3).
    Spline {
        /// The joint values to pass, first and last included.
        via: Vec<Vec<f64>>,
        /// When to pass them, s, increasing.
        times: Vec<f64>,
        /// How the via velocities are chosen.
        via_velocities: ViaVelocities,
        /// Start velocities (zero if `None`).
        from_velocity: Option<Vec<f64>>,
        /// End velocities (zero if `None`).
        to_velocity: Option<Vec<f64>>,
    },
    /// The tool origin along a straight line from where `from` puts it to `to`
    /// (Craig 7.5).
    Line {
        /// Start joint values (also the IK branch to stay on).
        from: Vec<f64>,
        /// End pose.
        to: Pose,
        /// s.
        duration: f64,
    },
    /// The tool origin along the circle through the start, `via` and `to`'s
    /// position, from the start through `via` to `to`.
    Arc {
        /// Start joint values (also the IK branch to stay on).
        from: Vec<f64>,
        /// A point the arc passes between the ends, m.
        via: DVec3,
        /// End pose.
        to: Pose,
        /// s.
        duration: f64,
    },
}

impl Motion {
    /// A quintic from rest at `from` to rest at `to` in `duration` s (Craig
    /// (7.18)-(7.19) with zero velocities and accelerations at both ends).
    #[must_use]
    pub fn quintic(from: Vec<f64>, to: Vec<f64>, duration: f64) -> Motion {
        Motion::Quintic {
            from,
            to,
            duration,
            from_velocity: None,
            to_velocity: None,
            from_acceleration: None,
            to_acceleration: None,
        }
    }

    /// The kind's name in the API: `quintic cubic lspb spline line arc`.
    #[must_use]
    pub fn kind(&self) -> &'static str {
        match self {
            Motion::Quintic { .. } => "quintic",
            Motion::Cubic { .. } => "cubic",
            Motion::Lspb { .. } => "lspb",
            Motion::Spline { .. } => "spline",
            Motion::Line { .. } => "line",
            Motion::Arc { .. } => "arc",
        }
    }

    /// Whether the motion is planned in Cartesian space (solved by IK per sample).
    #[must_use]
    pub fn is_cartesian(&self) -> bool {
        matches!(self, Motion::Line { .. } | Motion::Arc { .. })
    }

    /// The same motion taking `k` times as long: durations and times times `k`, an
    /// LSPB's velocities over `k` and accelerations over `k^2`. End velocities and
    /// accelerations given as conditions stay as they are.
    #[must_use]
    pub fn stretched(&self, k: f64) -> Motion {
        let mut m = self.clone();
        match &mut m {
            Motion::Quintic { duration, .. }
            | Motion::Cubic { duration, .. }
            | Motion::Line { duration, .. }
            | Motion::Arc { duration, .. } => *duration *= k,
            Motion::Lspb {
                velocity,
                acceleration,
                duration,
                ..
            } => {
                if let Some(d) = duration {
                    *d *= k;
                }
                if let Some(v) = velocity {
                    v.iter_mut().for_each(|x| *x /= k);
                }
                if let Some(a) = acceleration {
                    a.iter_mut().for_each(|x| *x /= k * k);
                }
            }
            Motion::Spline { times, .. } => {
                let t0 = times[0];
                for t in times.iter_mut().skip(1) {
                    *t = t0 + (*t - t0) * k;
                }
            }
        }
        m
    }
}

/// A trajectory to plan: the motion and how to sample and check it.
#[derive(Clone, Debug, PartialEq)]
pub struct Spec {
    /// What moves, and how.
    pub motion: Motion,
    /// Samples, both ends included (at least 2).
    pub samples: usize,
    /// Lengthen the duration until no velocity, acceleration or torque limit is
    /// exceeded.
    pub stretch: bool,
    /// Compute the torques, their split and the energies (`false`: only the motion
    /// and the tool, a quick preview; torque limits then go unchecked).
    pub dynamics: bool,
    /// What the tool follows on a Cartesian path besides its position, which it
    /// follows exactly: the whole orientation (`Pose`, the default), only its z
    /// axis (`PositionAxis`), or nothing (`Position`). The orientation is followed
    /// as closely as the arm allows: exactly with 6 or more joints away from
    /// singularities.
    pub mode: Option<TargetMode>,
    /// A Cartesian path stops where the manipulability of its task Jacobian (the
    /// position rows divided by the arm's reach, so it has no units) falls below
    /// this (Yoshikawa 1985). 0 turns the check off.
    pub min_manipulability: f64,
}

/// The manipulability under which a Cartesian path is called singular, unless a
/// spec says otherwise. For scale, the median over random configurations within
/// the limits is 0.025 for LittleRA, 0.027 for the PUMA 560, 0.0065 for the
/// UR5e, 0.011 for the Panda; fewer than 5 % of them fall below 1e-4 (UR5e) or
/// 1e-3 (the others).
pub const DEFAULT_MIN_MANIPULABILITY: f64 = 1e-4;

impl Spec {
    /// A spec of `motion` with the defaults: 101 samples, no stretching, the
    /// dynamics computed, the orientation followed as well as the position.
    #[must_use]
    pub fn new(motion: Motion) -> Self {
        Spec {
            motion,
            samples: DEFAULT_SAMPLES,
            stretch: false,
            dynamics: true,
            mode: None,
            min_manipulability: DEFAULT_MIN_MANIPULABILITY,
        }
    }

    /// The same spec with `samples` samples.
    #[must_use]
    pub fn with_samples(mut self, samples: usize) -> Self {
        self.samples = samples;
        self
    }

    /// The target mode a Cartesian path uses.
    #[must_use]
    pub fn mode(&self) -> TargetMode {
        self.mode.unwrap_or(TargetMode::Pose)
    }

    /// Checks every field; the message names the first one at fault.
    pub fn validate(&self, model: &Model) -> Result<(), String> {
        if self.samples < 2 || self.samples > MAX_SAMPLES {
            return Err(format!(
                "spec.samples: must be a whole number from 2 to {MAX_SAMPLES} (got {})",
                self.samples
            ));
        }
        if !(self.min_manipulability.is_finite() && self.min_manipulability >= 0.0) {
            return Err(format!(
                "spec.minManipulability: must be a finite number >= 0 (got {})",
                self.min_manipulability
            ));
        }
        let joints = |what: &str, v: &[f64]| model.check_joint_vector(&format!("spec.{what}"), v);
        let optional = |what: &str, v: &Option<Vec<f64>>| match v {
            Some(v) => joints(what, v),
            None => Ok(()),
        };
        // A polynomial's ends: positions, duration and the velocities if given.
        let ends = |from: &[f64],
                    to: &[f64],
                    duration: f64,
                    v0: &Option<Vec<f64>>,
                    v1: &Option<Vec<f64>>| {
            joints("from", from)?;
            joints("to", to)?;
            positive("spec.duration", duration)?;
            optional("fromVelocity", v0)?;
            optional("toVelocity", v1)
        };
        match &self.motion {
            Motion::Quintic {
                from,
                to,
                duration,
                from_velocity,
                to_velocity,
                from_acceleration,
                to_acceleration,
            } => {
                ends(from, to, *duration, from_velocity, to_velocity)?;
                optional("fromAcceleration", from_acceleration)?;
                optional("toAcceleration", to_acceleration)?;
            }
            Motion::Cubic {
                from,
                to,
                duration,
                from_velocity,
                to_velocity,
            } => ends(from, to, *duration, from_velocity, to_velocity)?,
            Motion::Lspb {
                from,
                to,
                velocity,
                acceleration,
                duration,
            } => {
                joints("from", from)?;
                joints("to", to)?;
                for (what, v) in [("velocity", velocity), ("acceleration", acceleration)] {
                    if let Some(v) = v {
                        joints(what, v)?;
                        if let Some(i) = v.iter().position(|x| *x <= 0.0) {
                            return Err(format!("spec.{what}[{i}]: must be > 0 (got {})", v[i]));
                        }
                    }
                }
                if let Some(d) = duration {
                    positive("spec.duration", *d)?;
                } else if velocity.is_none() || acceleration.is_none() {
                    return Err("spec.duration: missing (an lspb needs a duration, or both velocity and acceleration)".into());
                }
                // Whether the numbers admit a profile is checked as it is built.
            }
            Motion::Spline {
                via,
                times,
                from_velocity,
                to_velocity,
                ..
            } => {
                if via.len() < 2 {
                    return Err(format!(
                        "spec.via: needs at least 2 joint vectors (got {})",
                        via.len()
                    ));
                }
                for (k, q) in via.iter().enumerate() {
                    joints(&format!("via[{k}]"), q)?;
                }
                if times.len() != via.len() {
                    return Err(format!(
                        "spec.times: {} entries but {} via points",
                        times.len(),
                        via.len()
                    ));
                }
                if let Some(k) = times.iter().position(|t| !t.is_finite()) {
                    return Err(format!(
                        "spec.times[{k}]: not a finite number ({})",
                        times[k]
                    ));
                }
                if let Some(k) = (1..times.len()).find(|&k| times[k] <= times[k - 1]) {
                    return Err(format!(
                        "spec.times[{k}]: must be later than times[{}] ({} <= {})",
                        k - 1,
                        times[k],
                        times[k - 1]
                    ));
                }
                optional("fromVelocity", from_velocity)?;
                optional("toVelocity", to_velocity)?;
            }
            Motion::Line { from, to, duration } => {
                joints("from", from)?;
                pose("spec.to", to)?;
                positive("spec.duration", *duration)?;
            }
            Motion::Arc {
                from,
                via,
                to,
                duration,
            } => {
                joints("from", from)?;
                finite3("spec.via.position", *via)?;
                pose("spec.to", to)?;
                positive("spec.duration", *duration)?;
            }
        }
        Ok(())
    }
}

/// A finite position and, if given, a rotation matrix (the IK target's checks).
fn pose(what: &str, p: &Pose) -> Result<(), String> {
    finite3(&format!("{what}.position"), p.position)?;
    if let Some(r) = p.rotation {
        Target::new(TargetMode::Pose, p.position, r)
            .validate()
            .map_err(|e| e.replacen("target", what, 1))?;
    }
    Ok(())
}
