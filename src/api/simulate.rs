//! `arm.simulate(spec)`: the arm under a controller, over time (the core's
//! [`crate::simulation`]), and `arm.statics(q, wrench)`: the torques that hold a
//! wrench at the tool.
//!
//! ```js
//! const run = arm.simulate({
//!   controller: { kind: "computed-torque", naturalFrequency: 20 },
//!   reference: { kind: "quintic", from, to, duration: 2 },   // or arm.trajectory(...)'s result
//!   duration: 3, step: 1e-3,
//! });
//! run.error    // Float64Array, run.samples x arm.dof, row-major: q_r - q
//! ```
//!
//! As every method (see the module `api`): the spec is read first, field by
//! field, through [`input`]'s readers (which catch), every problem an `Error`
//! naming the field (`spec.controller.kp[2]: must be >= 0 (got -1)`), and the
//! core checks the rest with the same names; then the core runs; then the
//! answer, checked finite, is built in JavaScript from one buffer (no setter of
//! the caller's runs). The series are `Float64Array`s, one copy each.

use glam::DVec3;
use js_sys::{Error, Float32Array, Float64Array};
use wasm_bindgen::prelude::*;

use super::input::{self, fail, finite, joint_vector, Fields, Range};
use super::input::{
    FORCES, JOINT_ACCELERATIONS, JOINT_TORQUES, JOINT_VALUES, JOINT_VELOCITIES, MOMENTS, POSITIONS,
};
use super::output::to_js;
use super::Robot;
use crate::dynamics::Wrench;
use crate::kinematics;
use crate::model::Model;
use crate::simulation::control::{Controller, Gains, Hybrid, Impedance};
use crate::simulation::stops::Side;
use crate::simulation::{
    simulate, FrictionSpec, Integrator, Payload, Reference, Simulation, Spec, StopsSpec, Wall,
};

// The spec's and the answer's shapes, for TypeScript users and editors.
#[wasm_bindgen(typescript_custom_section)]
const TYPES: &str = r#"
/** Numbers, one per joint, or one number for every joint. */
export type PerJoint = number | number[] | Float64Array;
/** What computes the joint torques (see the README's "Simulation" section). */
export interface ControllerSpec {
  kind: "none" | "pd" | "pd-gravity" | "computed-torque" | "impedance" | "hybrid";
  /** Joint controllers: gains directly (kd defaults to critical damping)... */
  kp?: PerJoint; kd?: PerJoint;
  /** ...or from the closed loop's natural frequency (rad/s, default 20) and damping ratio (default 1). */
  naturalFrequency?: number; damping?: number;
  /** Impedance: the tool's stiffness, N/m (one number, or x y z in the base frame). */
  stiffness?: number | number[];
  /** Impedance and hybrid: a fixed point for the tool (base frame, m) instead of the reference's tool. */
  target?: number[];
  /** Hybrid: the force to press on the wall with, N, and the force loop's frequency and damping. */
  force?: number; forceFrequency?: number; forceDamping?: number; environmentStiffness?: number;
}
/** A sampled reference (a trajectory's result): t (n), q, qd, qdd (n x dof, row-major); other fields are ignored. */
export interface SampledReference { t: ArrayLike<number>; q: ArrayLike<number>; qd: ArrayLike<number>; qdd: ArrayLike<number>; }
/** A set point: joint values to hold. */
export interface SetPoint { q: JointValues; }
/** What to simulate. */
export interface SimulateSpec {
  controller?: ControllerSpec; reference?: TrajectorySpec | Trajectory | SampledReference | SetPoint; from?: JointValues;
  duration?: number; step?: number; controlRate?: number; outputStep?: number;
  integrator?: "rk4" | "semi-implicit-euler" | "rk45"; rtol?: number; atol?: number; maxStep?: number;
  payload?: number | { mass: number; com?: number[] };
  wall?: { point: number[]; normal: number[]; stiffness?: number; damping?: number };
  friction?: boolean | { viscous?: PerJoint; coulomb?: PerJoint; smoothing?: number };
  stops?: boolean | { naturalFrequency?: number; damping?: number };
  torqueLimit?: PerJoint;
}
/** Something that began or ended during a run. */
export interface SimulationEvent {
  t: number;
  kind: "saturationStart" | "saturationEnd" | "limitStopEnter" | "limitStopLeave" | "contactMade" | "contactLost";
  joint?: number; side?: "lower" | "upper"; value: number; message: string;
}
/** A run: per-joint series samples x dof, tool series samples x 3, all row-major. */
export interface Simulation {
  dof: number; samples: number; t: Float64Array; q: Float64Array; qd: Float64Array;
  tauCommanded: Float64Array; tauApplied: Float64Array; error: Float64Array;
  tool: Float64Array; toolReference: Float64Array; contactForce: Float64Array;
  energy: Float64Array; work: Float64Array; energyDrift: number;
  events: SimulationEvent[]; warnings: { kind: string; message: string }[];
  steps: number; rejectedSteps: number; evaluations: number; completed: boolean;
}
/** A wrench at the tool: force (N) and moment (N m, about the tool origin), in the tool frame or the base frame. */
export interface StaticsWrench { force?: number[]; moment?: number[]; frame?: "tool" | "base"; }
"#;

/// Durations, steps and times: up to some eleven days in size (the core checks
/// their signs, and bounds the number of steps and samples as well).
const TIMES: Range = Range {
    max: 1e6,
    units: "s",
};
/// Every other number of a spec (gains, stiffnesses, tolerances, rates, masses):
/// at most 1e12 in size, so that the controller's products cannot overflow. The
/// core checks their signs.
const SCALARS: Range = Range {
    max: 1e12,
    units: "in the field's units",
};
/// The most numbers a sampled reference's series may hold.
const MAX_SERIES: usize = crate::simulation::spec::MAX_SAMPLES * crate::model::MAX_DOF;

/// The spec's fields.
const SPEC_FIELDS: [&str; 16] = [
    "controller",
    "reference",
    "from",
    "duration",
    "step",
    "controlRate",
    "outputStep",
    "integrator",
    "rtol",
    "atol",
    "maxStep",
    "payload",
    "wall",
    "friction",
    "stops",
    "torqueLimit",
];

#[wasm_bindgen]
impl Robot {
    /// Simulates the arm under a controller (see `SimulateSpec` and the README):
    /// one row per recorded sample of `t`, `q`, `qd`, `tauCommanded`,
    /// `tauApplied`, `error`, `tool`, `toolReference`, `contactForce`, `energy`,
    /// `work`, as `Float64Array`s, with the `events` and `warnings`.
    #[wasm_bindgen(unchecked_return_type = "Simulation")]
    pub fn simulate(
        &self,
        #[wasm_bindgen(unchecked_param_type = "SimulateSpec")] spec: JsValue,
    ) -> Result<JsValue, Error> {
        // 1. The spec, read into Rust values.
        let spec = read_spec(&self.model, &spec)?;
        run_answer(&self.model, &spec, "simulate")
    }

    /// The Control panel's run (`page_state::Control::run_spec`): the panel's
    /// choices `control` (`{ controller, naturalFrequency, damping, payload, wall,
    /// controlRate }`, the state's `control`), along the page's motion `motion` (the
    /// state's, or `null` for the default move from `home`, the joints the panel
    /// started from), simulated as [`Robot::simulate`] does. Its `summary` is
    /// what the panel's table and status line show; `wall` the wall it put in.
    #[wasm_bindgen(js_name = simulateControl, unchecked_return_type = "Simulation")]
    pub fn simulate_control(
        &self,
        #[wasm_bindgen(unchecked_param_type = "object")] control: JsValue,
        #[wasm_bindgen(unchecked_param_type = "object | null")] motion: JsValue,
        #[wasm_bindgen(unchecked_param_type = "JointValues")] home: JsValue,
    ) -> Result<JsValue, Error> {
        let mut control: crate::page_state::Control =
            serde_wasm_bindgen::from_value(control).map_err(|e| fail(format!("control: {e}")))?;
        control.fit().map_err(fail)?;
        let motion: Option<crate::page_state::Motion> = if motion.is_null() || motion.is_undefined()
        {
            None
        } else {
            let mut m: crate::page_state::Motion =
                serde_wasm_bindgen::from_value(motion).map_err(|e| fail(format!("motion: {e}")))?;
            m.fit(&self.model)
                .map_err(|e| fail(format!("motion: {e}")))?;
            Some(m)
        };
        let home = joint_vector(&self.model, "home", JOINT_VALUES, &home)?;
        let spec = control
            .run_spec(&self.model, motion.as_ref(), &home)
            .map_err(fail)?;
        run_answer(&self.model, &spec, "simulateControl")
    }

    /// Statics (Craig 5.9): the joint torques `tau = J^T F` that let the tool
    /// exert `wrench` on its environment at `q`, gravity aside. The same as
    /// `rne(q, 0, 0, { tipWrench })` less `gravity(q)`. `wrench.frame` is "tool"
    /// (the default, as `tipWrench`) or "base".
    #[wasm_bindgen(unchecked_return_type = "number[]")]
    pub fn statics(
        &self,
        #[wasm_bindgen(unchecked_param_type = "JointValues")] q: JsValue,
        #[wasm_bindgen(unchecked_param_type = "StaticsWrench")] wrench: JsValue,
    ) -> Result<JsValue, Error> {
        // 1. The arguments.
        let n = self.model.dof();
        let q = joint_vector(&self.model, "q", JOINT_VALUES, &q)?;
        let fields = Fields::read(&wrench, "wrench", "field", &["force", "moment", "frame"])?
            .ok_or_else(|| fail("wrench: missing (an object { force, moment, frame })"))?;
        let mut tip = Wrench::default();
        if let Some(f) = fields.get("force")? {
            tip.force = DVec3::from_array(input::numbers(&f, &fields.place("force"), FORCES)?);
        }
        if let Some(m) = fields.get("moment")? {
            tip.moment = DVec3::from_array(input::numbers(&m, &fields.place("moment"), MOMENTS)?);
        }
        let base = match fields.get("frame")? {
            None => false,
            Some(v) => match input::text(&v, &fields.place("frame"))?.as_str() {
                "tool" => false,
                "base" => true,
                other => {
                    return Err(fail(format!(
                        "wrench.frame: unknown frame {} (expected \"tool\" or \"base\")",
                        input::quote(other)
                    )))
                }
            },
        };
        // 2. tau = J^T F, on the scratch space.
        let mut tau = vec![0.0; n];
        {
            let mut s = self.scratch();
            if base {
                kinematics::jacobian(&self.model, &mut s.data, &q);
                kinematics::wrench_torques(&s.data, tip.force, tip.moment, &mut tau);
            } else {
                kinematics::statics(&self.model, &mut s.data, &q, tip, &mut tau);
            }
        }
        // 3. The answer.
        finite("statics", tau.iter().copied(), |i| format!("tau[{i}]"))?;
        to_js(&tau)
    }
}

/// Reads the spec; field by field, each problem named.
fn read_spec(model: &Model, v: &JsValue) -> Result<Spec, Error> {
    let fields = Fields::read(v, "spec", "field", &SPEC_FIELDS)?.ok_or_else(|| {
        fail("spec: missing (an object { controller, reference, duration, ... })")
    })?;
    let wall = match fields.get("wall")? {
        Some(w) => Some(wall(&w)?),
        None => None,
    };
    let controller = match fields.get("controller")? {
        Some(c) => controller(model, &c)?,
        None => Controller::None,
    };
    let mut spec = Spec::new(controller);
    spec.wall = wall;
    if let Some(r) = fields.get("reference")? {
        spec.reference = reference(model, &r)?;
    }
    if let Some(f) = fields.get("from")? {
        spec.from = Some(joint_vector(model, "spec.from", JOINT_VALUES, &f)?.to_vec());
    }
    let number = |key: &str| -> Result<Option<f64>, Error> {
        fields
            .get(key)?
            .map(|v| scalar(&v, &fields.place(key)))
            .transpose()
    };
    let time = |key: &str| -> Result<Option<f64>, Error> {
        fields
            .get(key)?
            .map(|v| bounded(&v, &fields.place(key), TIMES))
            .transpose()
    };
    spec.duration = time("duration")?;
    spec.control_rate = number("controlRate")?;
    spec.output_step = time("outputStep")?;
    let integrator = match fields.get("integrator")? {
        None => "rk4".to_string(),
        Some(v) => input::text(&v, "spec.integrator")?,
    };
    let (step, rtol, atol, max_step) = (
        time("step")?,
        number("rtol")?,
        number("atol")?,
        time("maxStep")?,
    );
    let only_rk45 = |key: &str, given: Option<f64>| match given {
        Some(_) => Err(fail(format!(
            "spec.{key}: only for integrator \"rk45\" (this run uses {})",
            input::quote(&integrator)
        ))),
        None => Ok(()),
    };
    spec.integrator = match integrator.as_str() {
        "rk4" | "semi-implicit-euler" => {
            only_rk45("rtol", rtol)?;
            only_rk45("atol", atol)?;
            only_rk45("maxStep", max_step)?;
            let step = step.unwrap_or(crate::simulation::spec::DEFAULT_STEP);
            if integrator == "rk4" {
                Integrator::Rk4 { step }
            } else {
                Integrator::SemiImplicitEuler { step }
            }
        }
        "rk45" => {
            if step.is_some() {
                return Err(fail(
                    "spec.step: rk45 chooses its own steps (bound them with spec.maxStep)",
                ));
            }
            let Integrator::Rk45 {
                rtol: r0, atol: a0, ..
            } = Integrator::rk45()
            else {
                unreachable!("rk45() is Rk45")
            };
            Integrator::Rk45 {
                rtol: rtol.unwrap_or(r0),
                atol: atol.unwrap_or(a0),
                max_step: max_step.unwrap_or(f64::INFINITY),
            }
        }
        other => {
            return Err(fail(format!(
                "spec.integrator: unknown integrator {} (expected \"rk4\", \"semi-implicit-euler\" or \"rk45\")",
                input::quote(other)
            )))
        }
    };
    if let Some(p) = fields.get("payload")? {
        spec.payload = Some(payload(&p)?);
    }
    if let Some(f) = fields.get("friction")? {
        spec.friction = friction(model, &f)?;
    }
    if let Some(s) = fields.get("stops")? {
        spec.stops = stops(&s)?;
    }
    if let Some(t) = fields.get("torqueLimit")? {
        spec.torque_limit = Some(per_joint(model, &t, "spec.torqueLimit", JOINT_TORQUES)?);
    }
    Ok(spec)
}

/// A number of a spec, at most `range.max` in size.
fn bounded(v: &JsValue, what: &str, range: Range) -> Result<f64, Error> {
    input::number_between(v, what, -range.max, range.max)
}

/// A number of a spec, at most [`SCALARS`] in size.
fn scalar(v: &JsValue, what: &str) -> Result<f64, Error> {
    bounded(v, what, SCALARS)
}

/// One number for every joint, or one per joint, each at most `range.max` in size.
fn per_joint(model: &Model, v: &JsValue, what: &str, range: Range) -> Result<Vec<f64>, Error> {
    if v.as_f64().is_some() {
        return Ok(vec![bounded(v, what, range)?; model.dof()]);
    }
    Ok(joint_vector(model, what, range, v)?.to_vec())
}

/// A series of any length (up to [`MAX_SERIES`]) of finite numbers in `range`:
/// a typed array (one copy, which runs nothing of the caller's) or a plain
/// array (each entry read inside a `try`).
fn number_list(v: &JsValue, what: &str, range: Range) -> Result<Vec<f64>, Error> {
    let out: Vec<f64> = if let Some(a) = v.dyn_ref::<Float64Array>() {
        a.to_vec()
    } else if let Some(a) = v.dyn_ref::<Float32Array>() {
        a.to_vec().into_iter().map(f64::from).collect()
    } else {
        input::list(v, what, MAX_SERIES)?
            .iter()
            .enumerate()
            .map(|(i, x)| input::number(x, &format!("{what}[{i}]")))
            .collect::<Result<_, Error>>()?
    };
    if out.len() > MAX_SERIES {
        return Err(fail(format!(
            "{what}: {} entries, more than the {MAX_SERIES} accepted",
            out.len()
        )));
    }
    for (i, x) in out.iter().enumerate() {
        if !x.is_finite() {
            return Err(fail(format!(
                "{what}[{i}]: not a finite number ({})",
                input::js_number(*x)
            )));
        }
        if x.abs() > range.max {
            return Err(fail(format!(
                "{what}[{i}]: {} is out of range (at most {:e} in size, {})",
                input::js_number(*x),
                range.max,
                range.units
            )));
        }
    }
    Ok(out)
}

/// The reference: a set point `{ q }`, a trajectory spec `{ kind, ... }` (as
/// `arm.trajectory` takes), or samples `{ t, q, qd, qdd }` (a trajectory's
/// result, whose other fields are left alone).
fn reference(model: &Model, v: &JsValue) -> Result<Reference, Error> {
    let what = "spec.reference";
    let expected =
        "an object ({ q } to hold, a trajectory spec, or a trajectory's { t, q, qd, qdd })";
    let array = input::is_array(v).map_err(|e| fail(format!("{what}: could not be read ({e})")))?;
    if !v.is_object() || v.is_function() || array {
        return Err(fail(format!(
            "{what}: expected {expected}, got {}",
            input::describe(v)
        )));
    }
    let get = |key: &str| -> Result<Option<JsValue>, Error> {
        let x = input::read_key(v, key).map_err(|e| {
            fail(format!(
                "{what}.{key}: could not be read (its getter threw {})",
                input::exception_text(&e)
            ))
        })?;
        Ok((!x.is_undefined()).then_some(x))
    };
    if get("kind")?.is_some() && get("t")?.is_none() {
        // A trajectory spec (arm.trajectory's), planned when the run starts; its
        // reader's messages name its fields under spec.reference.
        let spec = super::trajectory::read_spec(model, v)
            .map_err(|e| fail(String::from(e.message()).replacen("spec", "spec.reference", 1)))?;
        return Ok(Reference::Trajectory(Box::new(spec)));
    }
    match get("t")? {
        None => {
            let fields = Fields::read(v, what, "field", &["q"])?
                .ok_or_else(|| fail(format!("{what}: missing")))?;
            let q = fields.require("q", "joint values to hold, or a trajectory's t, q, qd, qdd")?;
            Ok(Reference::SetPoint(
                joint_vector(model, "spec.reference.q", JOINT_VALUES, &q)?.to_vec(),
            ))
        }
        Some(t) => {
            let series = |key: &str, range: Range| -> Result<Vec<f64>, Error> {
                let place = format!("{what}.{key}");
                let x = get(key)?.ok_or_else(|| {
                    fail(format!(
                        "{place}: missing (samples x {} numbers, row-major)",
                        model.dof()
                    ))
                })?;
                number_list(&x, &place, range)
            };
            Ok(Reference::Samples {
                t: number_list(&t, "spec.reference.t", TIMES)?,
                q: series("q", JOINT_VALUES)?,
                qd: series("qd", JOINT_VELOCITIES)?,
                qdd: series("qdd", JOINT_ACCELERATIONS)?,
            })
        }
    }
}

/// The controller: `{ kind, ... }` with the fields of its kind.
fn controller(model: &Model, v: &JsValue) -> Result<Controller, Error> {
    let what = "spec.controller";
    // First the kind, which says which other fields there may be.
    let probe = Fields::read(
        v,
        what,
        "field",
        &[
            "kind",
            "kp",
            "kd",
            "naturalFrequency",
            "damping",
            "stiffness",
            "target",
            "force",
            "forceFrequency",
            "forceDamping",
            "environmentStiffness",
        ],
    )?
    .ok_or_else(|| fail(format!("{what}: missing")))?;
    let kinds =
        "\"none\", \"pd\", \"pd-gravity\", \"computed-torque\", \"impedance\" or \"hybrid\"";
    let kind = input::text(&probe.require("kind", kinds)?, "spec.controller.kind")?;
    let known: &[&str] = match kind.as_str() {
        "none" => &["kind"],
        "pd" | "pd-gravity" | "computed-torque" => {
            &["kind", "kp", "kd", "naturalFrequency", "damping"]
        }
        "impedance" => &["kind", "stiffness", "naturalFrequency", "damping", "target"],
        "hybrid" => &[
            "kind",
            "force",
            "naturalFrequency",
            "damping",
            "forceFrequency",
            "forceDamping",
            "environmentStiffness",
            "target",
        ],
        other => {
            return Err(fail(format!(
                "spec.controller.kind: unknown controller {} (expected {kinds})",
                input::quote(other)
            )))
        }
    };
    let fields = Fields::read(v, what, &format!("field for a {kind} controller"), known)?
        .ok_or_else(|| fail(format!("{what}: missing")))?;
    let number = |key: &str| -> Result<Option<f64>, Error> {
        fields
            .get(key)?
            .map(|x| scalar(&x, &fields.place(key)))
            .transpose()
    };
    let point = |key: &str| -> Result<Option<DVec3>, Error> {
        fields
            .get(key)?
            .map(|x| input::numbers::<3>(&x, &fields.place(key), POSITIONS).map(DVec3::from_array))
            .transpose()
    };
    let frequency = number("naturalFrequency")?;
    let damping = number("damping")?.unwrap_or(1.0);
    let wn = frequency.unwrap_or(crate::simulation::control::DEFAULT_NATURAL_FREQUENCY);
    Ok(match kind.as_str() {
        "none" => Controller::None,
        "impedance" => Controller::Impedance(Impedance {
            stiffness: match fields.get("stiffness")? {
                None => None,
                Some(s) if s.as_f64().is_some() => {
                    Some(DVec3::splat(scalar(&s, "spec.controller.stiffness")?))
                }
                Some(s) => Some(DVec3::from_array(input::numbers::<3>(
                    &s,
                    "spec.controller.stiffness",
                    SCALARS,
                )?)),
            },
            natural_frequency: wn,
            damping,
            target: point("target")?,
        }),
        "hybrid" => Controller::Hybrid(Hybrid {
            force: number("force")?.ok_or_else(|| {
                fail("spec.controller.force: missing (N, the force to press on the wall with)")
            })?,
            natural_frequency: wn,
            damping,
            force_frequency: number("forceFrequency")?,
            force_damping: number("forceDamping")?,
            environment_stiffness: number("environmentStiffness")?,
            target: point("target")?,
        }),
        _ => {
            let gains = match (fields.get("kp")?, fields.get("kd")?) {
                (Some(kp), kd) => {
                    if frequency.is_some() {
                        return Err(fail(
                            "spec.controller.naturalFrequency: give kp (and kd) or naturalFrequency, not both",
                        ));
                    }
                    Gains::Direct {
                        kp: per_joint(model, &kp, "spec.controller.kp", SCALARS)?,
                        kd: kd
                            .map(|kd| per_joint(model, &kd, "spec.controller.kd", SCALARS))
                            .transpose()?,
                        damping,
                    }
                }
                (None, Some(_)) => {
                    return Err(fail(
                        "spec.controller.kd: given without kp (give both, kp alone, or naturalFrequency)",
                    ))
                }
                (None, None) => Gains::Frequency {
                    natural_frequency: wn,
                    damping,
                },
            };
            match kind.as_str() {
                "pd" => Controller::Pd(gains),
                "pd-gravity" => Controller::PdGravity(gains),
                _ => Controller::ComputedTorque(gains),
            }
        }
    })
}

/// `{ point, normal, stiffness, damping }`.
fn wall(v: &JsValue) -> Result<Wall, Error> {
    let fields = Fields::read(
        v,
        "spec.wall",
        "field",
        &["point", "normal", "stiffness", "damping"],
    )?
    .ok_or_else(|| fail("spec.wall: missing"))?;
    let vector = |key: &str, expected: &str| -> Result<DVec3, Error> {
        let x = fields.require(key, expected)?;
        Ok(DVec3::from_array(input::numbers::<3>(
            &x,
            &fields.place(key),
            POSITIONS,
        )?))
    };
    let mut wall = Wall::new(
        vector("point", "3 numbers, m: a point on the wall's plane")?,
        vector("normal", "3 numbers: the wall's normal, out of the wall")?,
    );
    if let Some(k) = fields.get("stiffness")? {
        wall.stiffness = scalar(&k, "spec.wall.stiffness")?;
    }
    if let Some(b) = fields.get("damping")? {
        wall.damping = scalar(&b, "spec.wall.damping")?;
    }
    Ok(wall)
}

/// A mass (kg) at the tool origin, or `{ mass, com }` (`com` in the tool frame).
fn payload(v: &JsValue) -> Result<Payload, Error> {
    if v.as_f64().is_some() {
        return Ok(Payload {
            mass: scalar(v, "spec.payload")?,
            com: DVec3::ZERO,
        });
    }
    let fields = Fields::read(v, "spec.payload", "field", &["mass", "com"])?
        .ok_or_else(|| fail("spec.payload: missing"))?;
    let mass = scalar(&fields.require("mass", "kg")?, "spec.payload.mass")?;
    let com = match fields.get("com")? {
        Some(c) => DVec3::from_array(input::numbers::<3>(&c, "spec.payload.com", POSITIONS)?),
        None => DVec3::ZERO,
    };
    Ok(Payload { mass, com })
}

/// `true` (the model's), `false` (none) or `{ viscous, coulomb, smoothing }`.
fn friction(model: &Model, v: &JsValue) -> Result<FrictionSpec, Error> {
    let mut out = FrictionSpec::default();
    if let Some(b) = v.as_bool() {
        out.enabled = b;
        return Ok(out);
    }
    let fields = Fields::read(
        v,
        "spec.friction",
        "field",
        &["viscous", "coulomb", "smoothing"],
    )?
    .ok_or_else(|| fail("spec.friction: missing"))?;
    if let Some(x) = fields.get("viscous")? {
        out.viscous = Some(per_joint(model, &x, "spec.friction.viscous", SCALARS)?);
    }
    if let Some(x) = fields.get("coulomb")? {
        out.coulomb = Some(per_joint(model, &x, "spec.friction.coulomb", SCALARS)?);
    }
    if let Some(x) = fields.get("smoothing")? {
        out.smoothing = scalar(&x, "spec.friction.smoothing")?;
    }
    Ok(out)
}

/// `true` (the default stops), `false` (none) or `{ naturalFrequency, damping }`.
fn stops(v: &JsValue) -> Result<Option<StopsSpec>, Error> {
    if let Some(b) = v.as_bool() {
        return Ok(b.then(StopsSpec::default));
    }
    let fields = Fields::read(v, "spec.stops", "field", &["naturalFrequency", "damping"])?
        .ok_or_else(|| fail("spec.stops: missing"))?;
    let mut out = StopsSpec::default();
    if let Some(x) = fields.get("naturalFrequency")? {
        out.natural_frequency = scalar(&x, "spec.stops.naturalFrequency")?;
    }
    if let Some(x) = fields.get("damping")? {
        out.damping = scalar(&x, "spec.stops.damping")?;
    }
    Ok(Some(out))
}

/// The run's series, in the order [`answer`] hands them over.
fn series(run: &Simulation) -> [(&'static str, &[f64]); 11] {
    [
        ("t", &run.t),
        ("q", &run.q),
        ("qd", &run.qd),
        ("tauCommanded", &run.tau_commanded),
        ("tauApplied", &run.tau_applied),
        ("error", &run.error),
        ("tool", &run.tool),
        ("toolReference", &run.tool_reference),
        ("contactForce", &run.contact_force),
        ("energy", &run.energy),
        ("work", &run.work),
    ]
}

// The answer is built in JavaScript from a JSON header and one buffer of numbers,
// as arm.trajectory's is: JSON.parse and Object.defineProperty define the fields,
// so no setter of the caller's (on Object.prototype) runs, and a binding marked
// `catch` turns any exception into an Error.
#[wasm_bindgen(module = "/src/api/series.js")]
extern "C" {
    /// The answer object: its JSON `header`, then one `Float64Array` per name,
    /// cut from `numbers` by `sizes`.
    #[wasm_bindgen(js_name = littleraSeriesAnswer, catch)]
    fn series_answer(
        header: &str,
        names: Vec<JsValue>,
        numbers: &[f64],
        sizes: &[u32],
    ) -> Result<JsValue, JsValue>;
}

/// One event as JS sees it.
#[derive(serde::Serialize)]
struct EventOut {
    t: f64,
    kind: &'static str,
    #[serde(skip_serializing_if = "Option::is_none")]
    joint: Option<usize>,
    #[serde(skip_serializing_if = "Option::is_none")]
    side: Option<&'static str>,
    value: f64,
    message: String,
}

/// One warning as JS sees it.
#[derive(serde::Serialize)]
struct WarningOut<'a> {
    kind: &'static str,
    message: &'a str,
}

/// The answer's scalars, events and warnings, as its JSON header says them.
#[derive(serde::Serialize)]
#[serde(rename_all = "camelCase")]
struct Header<'a> {
    dof: usize,
    samples: usize,
    events: Vec<EventOut>,
    warnings: Vec<WarningOut<'a>>,
    energy_drift: f64,
    steps: usize,
    rejected_steps: usize,
    evaluations: usize,
    completed: bool,
    /// The run summed up (`Simulation::summary`): what the Control panel shows.
    summary: crate::simulation::Summary,
    /// The wall, if the spec has one: its point and its normal (base frame).
    wall: Option<[f64; 6]>,
}

/// Runs `spec` and writes its answer, every series checked finite (`what`, the
/// method, names a series that is not). The core makes its own plant and
/// controller models (a payload changes the plant), so no scratch space of the
/// Robot's is needed.
fn run_answer(model: &Model, spec: &Spec, what: &str) -> Result<JsValue, Error> {
    let run = simulate(model, spec).map_err(fail)?;
    for (key, series) in series(&run) {
        finite(what, series.iter().copied(), |i| format!("{key}[{i}]"))?;
    }
    answer(&run, spec, model)
}

/// The answer object: the series as `Float64Array`s, the rest plain values.
fn answer(run: &Simulation, spec: &Spec, model: &Model) -> Result<JsValue, Error> {
    let limit = |j: Option<usize>| -> Option<f64> {
        let j = j?;
        spec.torque_limit
            .as_ref()
            .map(|l| l[j])
            .or(model.joints[j].torque_limit)
    };
    let header = Header {
        dof: run.dof,
        samples: run.len(),
        events: run
            .events
            .iter()
            .map(|e| EventOut {
                t: e.t,
                kind: e.kind.name(),
                joint: e.joint,
                side: e.side.map(|s| match s {
                    Side::Lower => "lower",
                    _ => "upper",
                }),
                value: e.value,
                message: e.message(limit(e.joint)),
            })
            .collect(),
        warnings: run
            .warnings
            .iter()
            .map(|w| WarningOut {
                kind: w.kind.name(),
                message: &w.message,
            })
            .collect(),
        // A drift that cannot be measured (no energy at the start) is NaN in the
        // core; JSON has no NaN, so it reads 0 there.
        energy_drift: if run.energy_drift.is_finite() {
            run.energy_drift
        } else {
            0.0
        },
        steps: run.steps,
        rejected_steps: run.rejected_steps,
        evaluations: run.evaluations,
        completed: run.completed,
        summary: run.summary(),
        wall: spec.wall.map(|w| {
            let n = w.normal.normalize();
            [w.point.x, w.point.y, w.point.z, n.x, n.y, n.z]
        }),
    };
    let header = serde_json::to_string(&header)
        .map_err(|_| fail("internal error while writing the simulation"))?;
    let parts = series(run);
    let names: Vec<JsValue> = parts.iter().map(|(k, _)| JsValue::from_str(k)).collect();
    let sizes: Vec<u32> = parts.iter().map(|(_, v)| v.len() as u32).collect();
    let numbers: Vec<f64> = parts.iter().flat_map(|(_, v)| v.iter().copied()).collect();
    series_answer(&header, names, &numbers, &sizes).map_err(|e| {
        fail(format!(
            "simulate: the answer could not be written ({})",
            input::exception_text(&e)
        ))
    })
}
