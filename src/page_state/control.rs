//! The Control panel's choices: the controller, its gains, the payload the
//! controller does not know of, the wall and the instant shown (`state.control`).
//! The panel runs `arm.simulate` (`crate::simulation`) with them, following the
//! Motion panel's motion (`state.motion`) when there is one.
//!
//! - In a link: `control=computed-torque,20,1,0.2,1,1000,0.5`: the controller,
//!   the natural frequency (rad/s), the damping ratio, the payload (kg), the wall
//!   (1 or 0), the control rate (Hz, 0 for continuous control) and the time shown (s).
//! - In a widget's `control` attribute, words: `computed-torque wn 20 zeta 1
//!   payload 0.2 wall rate 1000` (any of the pairs, in any order, after the kind).

use serde::{Deserialize, Serialize};

use super::{numbers, Motion};
use crate::kinematics::tool_pose;
use crate::model::Model;
use crate::simulation::{Controller, Gains, Impedance, Integrator, Payload, Reference, Spec, Wall};
use crate::trajectory::{Motion as Plan, Spec as PlanSpec};

/// The controllers the panel offers (the API's `controller.kind`): hybrid
/// control needs a planar arm on a wall of its own, so it is the API's only.
pub const CONTROLLERS: [&str; 5] = ["none", "pd", "pd-gravity", "computed-torque", "impedance"];

/// The natural frequencies the panel takes, rad/s.
pub const FREQUENCIES: (f64, f64) = (0.5, 500.0);
/// The damping ratios.
pub const DAMPINGS: (f64, f64) = (0.0, 10.0);
/// The payloads, kg.
pub const PAYLOADS: (f64, f64) = (0.0, 100.0);
/// The control rates, Hz (0: continuous control).
pub const RATES: (f64, f64) = (0.0, 1e5);

/// The run's integration step (RK4), s.
pub const STEP: f64 = 1e-3;
/// The spacing of its recorded samples, s.
pub const OUTPUT_STEP: f64 = 5e-3;
/// How long a run goes on after its reference ends, s.
pub const SETTLE: f64 = 0.5;
/// The wall the panel puts in: its stiffness, N/m, and damping, N s/m.
pub const WALL_STIFFNESS: f64 = 2e3;
/// See [`WALL_STIFFNESS`].
pub const WALL_DAMPING: f64 = 20.0;
/// How far the default reference moves joints 2 and 3, rad (30°), and in how long, s.
pub const DEFAULT_MOVE: (f64, f64) = (std::f64::consts::PI / 6.0, 1.5);

/// The Control panel's choices.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", default)]
pub struct Control {
    /// One of [`CONTROLLERS`].
    pub controller: String,
    /// The closed loop's natural frequency, rad/s (the gains follow from it, see
    /// the README's "Simulation").
    pub natural_frequency: f64,
    /// The damping ratio (1: critically damped).
    pub damping: f64,
    /// A payload at the tool, kg, that the plant carries and the controller's model
    /// does not (0: the exact model).
    pub payload: f64,
    /// A wall in front of the tool, for the impedance controller to push on.
    pub wall: bool,
    /// The controller's sample rate, Hz, with a zero-order hold (0: continuous).
    pub control_rate: f64,
    /// The instant shown, s.
    pub time: f64,
}

impl Default for Control {
    /// Computed torque at 20 rad/s, critically damped, the exact model, no wall,
    /// continuous control.
    fn default() -> Self {
        Control {
            controller: "computed-torque".into(),
            natural_frequency: 20.0,
            damping: 1.0,
            payload: 0.0,
            wall: false,
            control_rate: 0.0,
            time: 0.0,
        }
    }
}

impl Control {
    /// Makes the choices fit their ranges and says what it changed; `Err` for an
    /// unknown controller (the state drops the section).
    pub fn fit(&mut self) -> Result<Vec<String>, String> {
        if !CONTROLLERS.contains(&self.controller.as_str()) {
            return Err(format!(
                "control.controller: {:?} is not one of {}",
                self.controller,
                CONTROLLERS.join(", ")
            ));
        }
        let mut problems = Vec::new();
        let mut clamp = |what: &str, x: &mut f64, (lo, hi): (f64, f64), default: f64| {
            if !x.is_finite() {
                problems.push(format!("control.{what}: not a finite number"));
                *x = default;
            } else if *x < lo || *x > hi {
                problems.push(format!(
                    "control.{what}: {x} is outside {lo} to {hi}, moved to the nearest"
                ));
                *x = x.clamp(lo, hi);
            }
        };
        let d = Control::default();
        clamp(
            "naturalFrequency",
            &mut self.natural_frequency,
            FREQUENCIES,
            d.natural_frequency,
        );
        clamp("damping", &mut self.damping, DAMPINGS, d.damping);
        clamp("payload", &mut self.payload, PAYLOADS, d.payload);
        clamp("controlRate", &mut self.control_rate, RATES, d.control_rate);
        clamp("time", &mut self.time, (0.0, 1e6), 0.0);
        Ok(problems)
    }

    /// The controller of the choices: gains from the natural frequency and the
    /// damping ratio (see `simulation::control::gains`).
    #[must_use]
    pub fn controller(&self) -> Controller {
        let gains = Gains::Frequency {
            natural_frequency: self.natural_frequency,
            damping: self.damping,
        };
        match self.controller.as_str() {
            "pd" => Controller::Pd(gains),
            "pd-gravity" => Controller::PdGravity(gains),
            "impedance" => Controller::Impedance(Impedance {
                natural_frequency: self.natural_frequency,
                damping: self.damping,
                ..Impedance::default()
            }),
            "none" => Controller::None,
            _ => Controller::ComputedTorque(gains),
        }
    }

    /// The Control panel's run on `model`: its controller along `reference`
    /// ([`reference`]), RK4 at [`STEP`], samples every [`OUTPUT_STEP`], [`SETTLE`]
    /// after the reference ends; the payload the controller's model lacks; the
    /// control rate; and with the wall, [`wall`] between the reference's ends.
    #[must_use]
    pub fn spec(
        &self,
        model: &Model,
        reference: &Reference,
        ends: (&[f64], &[f64]),
        duration: f64,
    ) -> Spec {
        let mut spec = Spec::new(self.controller());
        spec.reference = reference.clone();
        spec.duration = Some(duration + SETTLE);
        spec.integrator = Integrator::Rk4 { step: STEP };
        spec.output_step = Some(OUTPUT_STEP);
        if self.payload > 0.0 {
            spec.payload = Some(Payload {
                mass: self.payload,
                com: glam::DVec3::ZERO,
            });
        }
        if self.control_rate > 0.0 {
            spec.control_rate = Some(self.control_rate);
        }
        if self.wall {
            spec.wall = wall(model, ends.0, ends.1);
        }
        spec
    }

    /// [`Control::spec`] along the page's motion, if there is one, else the
    /// default move from `home` ([`reference`]).
    pub fn run_spec(
        &self,
        model: &Model,
        motion: Option<&Motion>,
        home: &[f64],
    ) -> Result<Spec, String> {
        let (reference, from, to, duration) = reference(model, motion, home)?;
        Ok(self.spec(model, &reference, (&from, &to), duration))
    }
}

/// What the Control panel follows: the Motion panel's motion (`state.motion`),
/// else a quintic from `home` moving joints 2 and 3 by [`DEFAULT_MOVE`] (within
/// their limits); with its start, end and duration.
pub fn reference(
    model: &Model,
    motion: Option<&Motion>,
    home: &[f64],
) -> Result<(Reference, Vec<f64>, Vec<f64>, f64), String> {
    if home.len() != model.dof() {
        return Err(format!(
            "home: {} entries but {} has {} joints",
            home.len(),
            model.name,
            model.dof()
        ));
    }
    let (from, to, plan) = match motion {
        Some(m) => (m.from.clone(), m.to.clone(), m.spec(model)),
        None => {
            let (angle, duration) = DEFAULT_MOVE;
            let to: Vec<f64> = home
                .iter()
                .zip(&model.joints)
                .enumerate()
                .map(|(i, (&x, j))| {
                    let step = match i {
                        1 => angle,
                        2 => -angle,
                        _ => 0.0,
                    };
                    (x + step).clamp(j.lower, j.upper)
                })
                .collect();
            let plan = PlanSpec::new(Plan::quintic(home.to_vec(), to.clone(), duration));
            (home.to_vec(), to, plan)
        }
    };
    let duration = motion.map_or(DEFAULT_MOVE.1, |m| m.duration);
    Ok((Reference::Trajectory(Box::new(plan)), from, to, duration))
}

/// The panel's wall: through the point half way from `from`'s tool point to
/// `to`'s, facing `from`'s (so a controller following the reference pushes into
/// it); none if the two points coincide.
#[must_use]
pub fn wall(model: &Model, from: &[f64], to: &[f64]) -> Option<Wall> {
    let a = tool_pose(model, from).translation;
    let b = tool_pose(model, to).translation;
    let d = b - a;
    (d.length() > 1e-6).then(|| Wall {
        point: a + 0.5 * d,
        normal: -d.normalize(),
        stiffness: WALL_STIFFNESS,
        damping: WALL_DAMPING,
    })
}

/// The link's text (see the module's doc).
#[must_use]
pub fn write_link(c: &Control, short: fn(f64) -> String) -> String {
    [
        c.controller.clone(),
        short(c.natural_frequency),
        short(c.damping),
        short(c.payload),
        if c.wall { "1" } else { "0" }.into(),
        short(c.control_rate),
        short(c.time),
    ]
    .join(",")
}

/// The choices of a link's text, whole or an error.
pub fn read_link(text: &str) -> Result<Control, String> {
    let what = format!(
        "expected a controller ({}), then the natural frequency (rad/s), the damping ratio, the payload (kg), the wall (0 or 1), the control rate (Hz) and the time (s)",
        CONTROLLERS.join(", ")
    );
    let (kind, rest) = text.split_once(',').ok_or_else(|| what.clone())?;
    let v = numbers(rest).ok_or_else(|| what.clone())?;
    if v.len() != 6 || !(v[3] == 0.0 || v[3] == 1.0) {
        return Err(what);
    }
    let mut c = Control {
        controller: kind.to_string(),
        natural_frequency: v[0],
        damping: v[1],
        payload: v[2],
        wall: v[3] == 1.0,
        control_rate: v[4],
        time: v[5],
    };
    c.fit()?;
    Ok(c)
}

/// The choices of a widget's `control` attribute: the controller, then any of
/// `wn <rad/s>`, `zeta <ratio>`, `payload <kg>`, `rate <Hz>` and `wall`.
pub fn from_attribute(text: &str) -> Result<Control, String> {
    let mut words = text.split_whitespace();
    let mut c = Control {
        controller: words
            .next()
            .ok_or_else(|| format!("empty (expected one of {})", CONTROLLERS.join(", ")))?
            .to_string(),
        ..Control::default()
    };
    while let Some(word) = words.next() {
        if word == "wall" {
            c.wall = true;
            continue;
        }
        let slot = match word {
            "wn" => &mut c.natural_frequency,
            "zeta" => &mut c.damping,
            "payload" => &mut c.payload,
            "rate" => &mut c.control_rate,
            other => {
                return Err(format!(
                    "“{other}” is not one of wn, zeta, payload, rate, wall"
                ))
            }
        };
        *slot = words
            .next()
            .and_then(|x| x.parse::<f64>().ok())
            .filter(|x| x.is_finite())
            .ok_or_else(|| format!("“{word}” needs a number after it"))?;
    }
    let problems = c.fit()?;
    match problems.first() {
        Some(p) => Err(p.clone()),
        None => Ok(c),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn short(x: f64) -> String {
        format!("{x}")
    }

    #[test]
    fn a_link_carries_every_choice_and_reads_back() {
        let c = Control {
            controller: "pd-gravity".into(),
            natural_frequency: 12.5,
            damping: 0.7,
            payload: 0.2,
            wall: true,
            control_rate: 1000.0,
            time: 0.75,
        };
        let text = write_link(&c, short);
        assert_eq!(text, "pd-gravity,12.5,0.7,0.2,1,1000,0.75");
        assert_eq!(read_link(&text).unwrap(), c);
        assert!(read_link("pid,1,1,0,0,0,0").is_err());
        assert!(read_link("pd,1,1,0,2,0,0").is_err());
        assert!(read_link("pd,1,1").is_err());
        // Out of range: moved to the nearest, not refused.
        assert_eq!(
            read_link("pd,1e9,1,0,0,0,0").unwrap().natural_frequency,
            500.0
        );
    }

    #[test]
    fn the_attribute_reads_words() {
        let c = from_attribute("computed-torque wn 30 payload 0.1 wall rate 500").unwrap();
        assert_eq!(c.controller, "computed-torque");
        assert_eq!(
            (
                c.natural_frequency,
                c.damping,
                c.payload,
                c.wall,
                c.control_rate
            ),
            (30.0, 1.0, 0.1, true, 500.0)
        );
        assert!(from_attribute("").is_err());
        assert!(from_attribute("pd wn")
            .unwrap_err()
            .contains("needs a number"));
        assert!(from_attribute("pd gain 3").unwrap_err().contains("gain"));
        assert!(from_attribute("pd payload -1")
            .unwrap_err()
            .contains("payload"));
    }
}
