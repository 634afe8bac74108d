//! The JavaScript API: the core compiled to WebAssembly, as one class, `Robot`.
//!
//! ```js
//! import init, { Robot } from "./pkg/littlera.js";
//! await init();                        // in Node or a Worker: init({ module_or_path: bytes })
//! const arm = Robot.preset("littlera");
//! arm.fk([0, 0, 0, 0, 0]).tool         // 16 numbers, row-major: the tool at (0.290, 0, 0.070) m
//! arm.rne(q, qd, qdd).steps            // every term of Newton-Euler, labelled
//! ```
//!
//! This module is only glue: each method reads its arguments ([`input`]), runs
//! the core on the `Robot`'s own scratch space ([`Data`], allocated when the
//! `Robot` is made, so repeated calls need no new one), and writes the answer as
//! plain JS numbers, arrays and objects ([`output`]). The numbers are the core's:
//! SI units (m, rad, kg, N, N m, s), per-link vectors in link frame i (the joint
//! frame, Craig's frame i for a modified-D-H arm), gravity entering as the base's
//! upward acceleration.
//!
//! Every bad argument throws a JavaScript `Error` naming it (`q: 3 entries but
//! littlera has 5 joints`), and so does an argument whose reading throws (a
//! getter, a revoked `Proxy`: `q[1]: could not be read (its getter threw ...)`)
//! and an answer that would overflow. Nothing panics, no exception of the
//! caller's passes through the module, and the same `Robot` keeps working after
//! any bad call ([`guard`] says how, and what a JS exception would otherwise do).
//!
//! # Writing a method
//! Every method of `Robot` takes `&self` and does three things, in this order:
//!
//! ```ignore
//! pub fn gravity(&self, q: JsValue) -> Result<JsValue, Error> {
//!     // 1. Every argument, read into Rust values (input's readers, which catch).
//!     let q = self.joints("q", input::JOINT_VALUES, &q)?;
//!     // 2. The computation, on the scratch space lent to this call.
//!     let mut s = self.scratch();
//!     let g = dynamics::gravity(&self.model, &mut s.data, &q);
//!     // 3. The answer, checked finite and written.
//!     finite("gravity", g.iter().copied(), |i| format!("g[{i}]"))?;
//!     to_js(g)
//! }
//! ```
//!
//! Keep JavaScript values out of step 2: read them all in step 1, through
//! [`input`] (or through a binding marked `catch`); a JS call that can throw
//! while the scratch space is lent would lose it (and, without [`guard`], lock
//! the module's stack). Never take `&mut self`: wasm-bindgen would then hold an
//! exclusive borrow for the call.
//!
//! The module's initialisation touches no DOM, so it runs in a page, a Web Worker
//! and Node alike.

#[cfg(feature = "check")]
mod check;
#[cfg(feature = "check")]
mod exercise;
pub(crate) mod guard;
pub(crate) mod input;
mod output;
mod ranges;
#[cfg(feature = "simulate")]
mod simulate;
#[cfg(feature = "motion")]
mod trajectory;
#[cfg(feature = "urdf")]
mod urdf;

#[cfg(feature = "check")]
pub use exercise::Exercise;

use std::cell::Cell;
use std::ops::{Deref, DerefMut};

use glam::{DAffine3, DVec3};
use js_sys::Error;
use wasm_bindgen::prelude::*;

use crate::dynamics::{self, Wrench};
use crate::ik::{self, IkOptions, Solver, Target, TargetMode};
use crate::kinematics;
use crate::model::presets::{self, PRESETS};
use crate::model::{Convention, Model};
use crate::transforms::{from_roll_pitch_yaw, rotation_from_row_major, rotation_to_row_major};
use crate::Data;

use input::{fail, finite, joint_vector, Fields, JointVector, Range};
use input::{JOINT_ACCELERATIONS, JOINT_TORQUES, JOINT_VALUES, JOINT_VELOCITIES};
use output::to_js;

/// The most restarts and iterations `ik` accepts: more would freeze a page's tab.
const MAX_RESTARTS: u64 = 10_000;
const MAX_ITERATIONS: u64 = 100_000;

/// The range of an IK target's weights: their ratio is what counts, and 1e12
/// between them is more than any use needs.
const WEIGHTS: (f64, f64) = (1e-6, 1e6);

// The shapes of the results, for TypeScript users and editors (the .d.ts file).
#[wasm_bindgen(typescript_custom_section)]
const TYPES: &str = r#"
/** Joint values, one per joint (rad for revolute joints, m for prismatic ones). */
export type JointValues = number[] | Float64Array | Float32Array;
/** 16 numbers: a 4x4 homogeneous transform, row-major (translation in entries 3, 7, 11). */
export type Transform = number[];
/** Roll-pitch-yaw [roll gamma, pitch beta, yaw alpha], rad: X-Y-Z fixed angles,
 *  R = RotZ(alpha) RotY(beta) RotX(gamma), Craig (2.64); alpha = 0 at beta = +-90 deg. */
export type Rpy = number[];
/** Forward kinematics: each frame i in the world (^WT_i = base ^0T_i, the model's
 *  D-H convention), ^{i-1}T_i, ^WT_tool, the tool's rotation (9 numbers, row-major)
 *  and the roll-pitch-yaw angles of the tool and of each frame. */
export interface Fk {
  frames: Transform[]; links: Transform[]; tool: Transform;
  toolRotation: number[]; toolRpy: Rpy; framesRpy: Rpy[];
}
/** A wrench the tool exerts on its environment, in the tool frame (N, N m). */
export interface TipWrench { force?: number[]; moment?: number[]; }
/** Options of rne: a tip wrench, and whether to record the steps (default true). */
export interface RneOptions { tipWrench?: TipWrench; steps?: boolean; }
/** One link's velocities and Newton-Euler quantities, in link frame i: v and vc
 *  are the linear velocities of the frame's origin and of the centre of mass. */
export interface LinkDynamics {
  omega: number[]; v: number[]; vc: number[]; omegadot: number[]; vdot: number[]; vcdot: number[];
  F: number[]; N: number[]; f: number[]; n: number[]; tau: number;
}
/** One term of a step: its label (plain and LaTeX) and value (3 numbers, 1 for tau). */
export interface StepTerm { label: string; latex: string; value: number[]; }
/** One step of the recursion: a quantity of one link as the sum of its terms.
 *  `group` is the stepper step that shows it: 0..n-1 outward links 1..n (each
 *  omega, v, vc, omegadot, vdot, vcdot, F, N), then n..2n-1 inward links n..1
 *  (f, n, tau). `symbol` / `symbolLatex` are the equation's left-hand side
 *  (`¹ω̇₁`); `unit` is SI (`rad/s`, `m/s`, `rad/s²`, `m/s²`, `N`, `N·m`; a
 *  prismatic joint's tau is a force, `N`). */
export interface Step {
  pass: "outward" | "inward"; link: number; group: number;
  joint: "revolute" | "prismatic";
  quantity: "omega" | "v" | "vc" | "omegadot" | "vdot" | "vcdot" | "F" | "N" | "f" | "n" | "tau";
  symbol: string; symbolLatex: string; unit: string;
  equation: string; latex: string; source: string; terms: StepTerm[]; value: number[];
}
/** Newton-Euler: joint torques, each link's quantities and every step. */
export interface Rne { tau: number[]; links: LinkDynamics[]; steps?: Step[]; }
/** An inverse-kinematics target in the world frame (frame {0} when the model has
 *  no base); the orientation as a rotation (9 numbers, row-major) or as
 *  roll-pitch-yaw angles, not both. */
export interface IkTarget {
  mode: "pose" | "position" | "position+axis"; position: number[];
  rotation?: number[]; rpy?: Rpy;
  positionWeight?: number; orientationWeight?: number;
}
/** Inverse-kinematics options. */
export interface IkOptions {
  solver?: "auto" | "closed" | "numeric"; seed?: number[]; all?: boolean;
  randomSeed?: number; maxRestarts?: number; maxIterations?: number;
  positionTolerance?: number; orientationTolerance?: number;
}
/** An inverse-kinematics answer, with errors measured by forward kinematics. */
export interface IkResult {
  q: number[]; status: "reached" | "nearest" | "failed"; positionError: number;
  orientationError: number; iterations: number; restarts: number;
  solver: "closed" | "numeric"; solutions: number[][];
  /** Distinct branches found (a closed form's: 8 for a PUMA pose), and how many fit the limits. */
  branches: number; withinLimits: number;
}
"#;

/// Sends a panic's message to the console (once, when the module starts).
/// A panic would be a bug in the kit: bad input is always an `Error`.
fn install_panic_hook() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| std::panic::set_hook(Box::new(console_error_panic_hook::hook)));
}

/// A robot arm: its model and the scratch space its computations reuse.
#[wasm_bindgen]
pub struct Robot {
    model: Model,
    /// The scratch space, taken out for each call and put back after it
    /// ([`Robot::scratch`]). It is `None` while a call has it, or after a call
    /// that a JS exception abandoned (which lost it); the next call makes a new one.
    scratch: Cell<Option<Box<Scratch>>>,
}

/// What one call writes: the core's workspace and `rne`'s buffers.
struct Scratch {
    data: Data,
    /// The shape and labels of `rne`'s steps, written on its first call with steps.
    rne_shape: Option<output::RneShape>,
    /// The buffer `rne` writes its numbers into.
    numbers: Vec<f64>,
}

/// The scratch space lent to one call; dropping it puts it back in the `Robot`.
struct Lent<'a> {
    robot: &'a Robot,
    scratch: Option<Box<Scratch>>,
}

impl Deref for Lent<'_> {
    type Target = Scratch;
    fn deref(&self) -> &Scratch {
        self.scratch.as_ref().expect("lent until dropped")
    }
}

impl DerefMut for Lent<'_> {
    fn deref_mut(&mut self) -> &mut Scratch {
        self.scratch.as_mut().expect("lent until dropped")
    }
}

impl Drop for Lent<'_> {
    fn drop(&mut self) {
        self.robot.scratch.set(self.scratch.take());
    }
}

impl Robot {
    /// A `Robot` for a validated model, with its scratch space.
    fn of(model: Model) -> Robot {
        let scratch = Scratch {
            data: Data::new(&model),
            rne_shape: None,
            numbers: Vec::new(),
        };
        Robot {
            model,
            scratch: Cell::new(Some(Box::new(scratch))),
        }
    }

    /// The scratch space, lent to the calling method until the value is dropped.
    /// (A call made from inside another on the same `Robot`, which only a
    /// JavaScript callback could make, gets a scratch space of its own.)
    fn scratch(&self) -> Lent<'_> {
        let scratch = self.scratch.take().unwrap_or_else(|| {
            Box::new(Scratch {
                data: Data::new(&self.model),
                rne_shape: None,
                numbers: Vec::new(),
            })
        });
        Lent {
            robot: self,
            scratch: Some(scratch),
        }
    }

    /// A joint vector argument, its entries in `range`.
    fn joints(&self, what: &str, range: Range, v: &JsValue) -> Result<JointVector, Error> {
        joint_vector(&self.model, what, range, v)
    }
}

/// The 12 numbers of a transform (rotation columns, then translation).
fn transform_numbers(t: &DAffine3) -> impl Iterator<Item = f64> {
    let mut out = [0.0; 12];
    out[..9].copy_from_slice(&t.matrix3.to_cols_array());
    out[9..].copy_from_slice(&t.translation.to_array());
    out.into_iter()
}

/// Checks every number of `rne`'s answer is finite: the torques and the link
/// vectors (the steps' terms sum to these, so a term that overflowed shows here).
fn check_rne(data: &Data) -> Result<(), Error> {
    finite("rne", data.tau.iter().copied(), |i| format!("tau[{i}]"))?;
    for i in 0..data.dof {
        finite(
            "rne",
            output::link_vectors(data, i)
                .iter()
                .flat_map(|v| v.to_array()),
            |k| format!("links[{i}].{}", output::LINK_VECTORS[k / 3]),
        )?;
    }
    Ok(())
}

#[wasm_bindgen]
impl Robot {
    /// The names of the ready-made arms, LittleRA first.
    #[wasm_bindgen(unchecked_return_type = "string[]")]
    pub fn presets() -> Result<JsValue, Error> {
        to_js(&PRESETS)
    }

    /// A ready-made arm by name (one of `Robot.presets()`).
    pub fn preset(
        #[wasm_bindgen(unchecked_param_type = "string")] name: JsValue,
    ) -> Result<Robot, Error> {
        let name = input::text(&name, "name")?;
        if name.chars().count() > 40 {
            // No preset has so long a name; the message echoes only its start.
            return Err(fail(format!(
                "preset: unknown preset {} (known: {})",
                input::quote(&name),
                PRESETS.join(", ")
            )));
        }
        let model = presets::preset(&name).map_err(|e| fail(e.to_string()))?;
        Ok(Robot::of(model))
    }

    /// An arm from its model JSON (the text, or the object `arm.model()` gives).
    /// Throws with every problem found, each with its place:
    /// `joints[3].alpha: not a finite number`.
    #[wasm_bindgen(js_name = fromJson)]
    pub fn from_json(
        #[wasm_bindgen(unchecked_param_type = "string | object")] text: JsValue,
    ) -> Result<Robot, Error> {
        let text = if let Some(s) = text.as_string() {
            s
        } else if text.is_object() && !text.is_function() {
            // A model object: its JSON text, as JSON.stringify writes it (a
            // getter or toJSON that throws is an Error).
            input::write_json(&text)
                .map_err(|e| {
                    fail(format!(
                        "text: this object cannot be written as JSON ({})",
                        input::exception_text(&e)
                    ))
                })?
                .ok_or_else(|| fail("text: this object cannot be written as JSON"))?
        } else {
            return Err(fail(format!(
                "text: expected the model's JSON text, got {}",
                input::describe(&text)
            )));
        };
        let model = Model::from_json(&text).map_err(|e| fail(e.to_string()))?;
        Ok(Robot::of(model))
    }

    /// The same physical arm in the other D-H convention, `"standard"` or
    /// `"modified"`, as a new `Robot`: the other convention's D-H rows, the base
    /// and the tool absorbing what the rows cannot hold, each link's centre of mass
    /// and inertia re-expressed in its new frame, offsets and limits kept. Its tool
    /// pose, Jacobian, torques, mass matrix and gravity torques are this arm's.
    #[wasm_bindgen(js_name = toConvention)]
    pub fn to_convention(
        &self,
        #[wasm_bindgen(unchecked_param_type = "\"standard\" | \"modified\"")] convention: JsValue,
    ) -> Result<Robot, Error> {
        let name = input::text(&convention, "convention")?;
        let convention = match name.as_str() {
            "standard" => Convention::Standard,
            "modified" => Convention::Modified,
            _ => {
                return Err(fail(format!(
                    "convention: unknown convention {} (expected \"standard\" or \"modified\")",
                    crate::problems::quote(&name)
                )))
            }
        };
        let model = self
            .model
            .to_convention(convention)
            .map_err(|e| fail(e.to_string()))?;
        Ok(Robot::of(model))
    }

    /// The model's JSON text; `Robot.fromJson` reads it back unchanged.
    #[wasm_bindgen(js_name = toJson)]
    pub fn to_json(&self) -> String {
        self.model.to_json()
    }

    /// The model as a plain object, the same as `JSON.parse(arm.toJson())`.
    #[wasm_bindgen(unchecked_return_type = "object")]
    pub fn model(&self) -> Result<JsValue, Error> {
        js_sys::JSON::parse(&self.model.to_json())
            .map_err(|_| fail("internal error: the model's JSON did not parse"))
    }

    /// The number of joints.
    #[wasm_bindgen(getter)]
    pub fn dof(&self) -> usize {
        self.model.dof()
    }

    /// The arm's name ("littlera").
    #[wasm_bindgen(getter)]
    pub fn name(&self) -> String {
        self.model.name.clone()
    }

    /// The joint limits, `[[lower, upper], ...]`, one pair per joint (rad or m).
    #[wasm_bindgen(unchecked_return_type = "number[][]")]
    pub fn limits(&self) -> Result<JsValue, Error> {
        let pairs: Vec<[f64; 2]> = self.model.limits().map(|(lo, hi)| [lo, hi]).collect();
        to_js(&pairs)
    }

    /// The rotation (9 numbers, row-major) of roll-pitch-yaw angles
    /// `[roll gamma, pitch beta, yaw alpha]` in rad: X-Y-Z fixed angles,
    /// `R = RotZ(alpha) RotY(beta) RotX(gamma)`, Craig (2.64). `fk` gives the
    /// angles back (`toolRpy`, Craig (2.66)).
    #[wasm_bindgen(js_name = rotationFromRpy, unchecked_return_type = "number[]")]
    pub fn rotation_from_rpy(
        #[wasm_bindgen(unchecked_param_type = "number[]")] rpy: JsValue,
    ) -> Result<JsValue, Error> {
        let rpy = DVec3::from_array(input::numbers(&rpy, "rpy", JOINT_VALUES)?);
        to_js(&rotation_to_row_major(&from_roll_pitch_yaw(rpy)))
    }

    /// The roll-pitch-yaw angles `[gamma, beta, alpha]` (rad, Craig (2.66)) of a
    /// rotation (9 numbers, row-major): what [`Robot::rotation_from_rpy`] undoes.
    /// The page's model panel shows a base frame's orientation with it.
    #[wasm_bindgen(js_name = rpyFromRotation, unchecked_return_type = "number[]")]
    pub fn rpy_from_rotation(
        #[wasm_bindgen(unchecked_param_type = "number[]")] rotation: JsValue,
    ) -> Result<JsValue, Error> {
        let r = input::numbers::<9>(&rotation, "rotation", input::ROTATION_ENTRIES)?;
        to_js(&crate::transforms::roll_pitch_yaw(&rotation_from_row_major(&r)).to_array())
    }

    /// Forward kinematics at joint values `q`: `{ frames, links, tool, toolRotation,
    /// toolRpy, framesRpy }`, each transform 16 numbers row-major. `frames[i]` is
    /// frame i+1 in the world (`^WT_0 ^0T_{i+1}`, with the model's `base` as
    /// `^WT_0`), `links[i]` is `^{i}T_{i+1}`, in the model's own D-H convention;
    /// `toolRotation` is the tool's rotation (9 numbers, row-major), `toolRpy` and
    /// `framesRpy[i]` the roll-pitch-yaw angles `[gamma, beta, alpha]` (Craig (2.66))
    /// of the tool and of `frames[i]`.
    #[wasm_bindgen(unchecked_return_type = "Fk")]
    pub fn fk(
        &self,
        #[wasm_bindgen(unchecked_param_type = "JointValues")] q: JsValue,
    ) -> Result<JsValue, Error> {
        let q = self.joints("q", JOINT_VALUES, &q)?;
        let mut s = self.scratch();
        kinematics::forward_kinematics(&self.model, &mut s.data, &q);
        let d = &s.data;
        finite("fk", d.world.iter().flat_map(transform_numbers), |k| {
            format!("frames[{}]", k / 12)
        })?;
        finite("fk", d.local.iter().flat_map(transform_numbers), |k| {
            format!("links[{}]", k / 12)
        })?;
        finite("fk", transform_numbers(&d.tool), |_| "tool".into())?;
        to_js(&output::Fk(d))
    }

    /// The geometric Jacobian of the tool origin in the world frame: 6 rows
    /// (vx, vy, vz, wx, wy, wz) of one number per joint.
    #[wasm_bindgen(unchecked_return_type = "number[][]")]
    pub fn jacobian(
        &self,
        #[wasm_bindgen(unchecked_param_type = "JointValues")] q: JsValue,
    ) -> Result<JsValue, Error> {
        let q = self.joints("q", JOINT_VALUES, &q)?;
        let mut s = self.scratch();
        kinematics::jacobian(&self.model, &mut s.data, &q);
        finite("jacobian", s.data.jacobian.iter().flatten().copied(), |k| {
            format!("column {}", k / 6)
        })?;
        to_js(&output::JacobianRows(&s.data))
    }

    /// Recursive Newton-Euler (Craig 6.5): the joint torques for `q, qd, qdd`, each
    /// link's quantities (with its linear velocities `v`, `vc`, Craig 5.6) and,
    /// unless `options.steps` is `false`, every step with its labelled terms. `options.tipWrench = { force, moment }` is what the tool
    /// exerts on its environment, in the tool frame.
    #[wasm_bindgen(unchecked_return_type = "Rne")]
    pub fn rne(
        &self,
        #[wasm_bindgen(unchecked_param_type = "JointValues")] q: JsValue,
        #[wasm_bindgen(unchecked_param_type = "JointValues")] qd: JsValue,
        #[wasm_bindgen(unchecked_param_type = "JointValues")] qdd: JsValue,
        // Optional; left untyped so TypeScript sees `options?` (an RneOptions).
        #[wasm_bindgen(param_description = "RneOptions: { tipWrench?, steps? }")] options: Option<
            JsValue,
        >,
    ) -> Result<JsValue, Error> {
        let q = self.joints("q", JOINT_VALUES, &q)?;
        let qd = self.joints("qd", JOINT_VELOCITIES, &qd)?;
        let qdd = self.joints("qdd", JOINT_ACCELERATIONS, &qdd)?;
        let (tip, record) = rne_options(&options.unwrap_or(JsValue::UNDEFINED))?;
        let mut s = self.scratch();
        let Scratch {
            data,
            rne_shape,
            numbers,
        } = &mut *s;
        if record {
            let breakdown = dynamics::rnea_breakdown(&self.model, data, &q, &qd, &qdd, tip);
            check_rne(data)?;
            let shape = match rne_shape.take() {
                Some(shape) if shape.fits(&breakdown.steps) => shape,
                _ => output::RneShape::of(&breakdown.steps, self.model.dof())?,
            };
            let answer = output::rne(data, Some((&breakdown.steps, &shape)), numbers);
            *rne_shape = Some(shape);
            answer
        } else {
            dynamics::rnea_with_wrench(&self.model, data, &q, &qd, &qdd, tip);
            // The fast recursion leaves the linear velocities out; the links have them.
            dynamics::velocities(&self.model, data, &q, &qd);
            check_rne(data)?;
            output::rne(data, None, numbers)
        }
    }

    /// The joint-space mass matrix `M(q)`: one row of numbers per joint.
    #[wasm_bindgen(js_name = massMatrix, unchecked_return_type = "number[][]")]
    pub fn mass_matrix(
        &self,
        #[wasm_bindgen(unchecked_param_type = "JointValues")] q: JsValue,
    ) -> Result<JsValue, Error> {
        let q = self.joints("q", JOINT_VALUES, &q)?;
        let n = self.model.dof();
        let mut s = self.scratch();
        let m = dynamics::mass_matrix(&self.model, &mut s.data, &q);
        finite("massMatrix", m.iter().copied(), |k| {
            format!("M[{}][{}]", k / n, k % n)
        })?;
        to_js(&output::SquareRows(m, n))
    }

    /// The gravity torques `g(q)`: what holds the arm still at `q`.
    #[wasm_bindgen(unchecked_return_type = "number[]")]
    pub fn gravity(
        &self,
        #[wasm_bindgen(unchecked_param_type = "JointValues")] q: JsValue,
    ) -> Result<JsValue, Error> {
        let q = self.joints("q", JOINT_VALUES, &q)?;
        let mut s = self.scratch();
        let g = dynamics::gravity(&self.model, &mut s.data, &q);
        finite("gravity", g.iter().copied(), |i| format!("g[{i}]"))?;
        to_js(g)
    }

    /// Forward dynamics: the joint accelerations `qdd` that torques `tau` cause at
    /// `q, qd` (with gravity), `M^-1 (tau - C qd - g)`.
    #[wasm_bindgen(js_name = forwardDynamics, unchecked_return_type = "number[]")]
    pub fn forward_dynamics(
        &self,
        #[wasm_bindgen(unchecked_param_type = "JointValues")] q: JsValue,
        #[wasm_bindgen(unchecked_param_type = "JointValues")] qd: JsValue,
        #[wasm_bindgen(unchecked_param_type = "JointValues")] tau: JsValue,
    ) -> Result<JsValue, Error> {
        let q = self.joints("q", JOINT_VALUES, &q)?;
        let qd = self.joints("qd", JOINT_VELOCITIES, &qd)?;
        let tau = self.joints("tau", JOINT_TORQUES, &tau)?;
        let mut s = self.scratch();
        let qdd =
            dynamics::forward_dynamics(&self.model, &mut s.data, &q, &qd, &tau).map_err(fail)?;
        finite("forwardDynamics", qdd.iter().copied(), |i| {
            format!("qdd[{i}]")
        })?;
        to_js(qdd)
    }

    /// The kinetic energy at `q, qd`, J.
    #[wasm_bindgen(js_name = kineticEnergy)]
    pub fn kinetic_energy(
        &self,
        #[wasm_bindgen(unchecked_param_type = "JointValues")] q: JsValue,
        #[wasm_bindgen(unchecked_param_type = "JointValues")] qd: JsValue,
    ) -> Result<f64, Error> {
        let q = self.joints("q", JOINT_VALUES, &q)?;
        let qd = self.joints("qd", JOINT_VELOCITIES, &qd)?;
        let energy = dynamics::kinetic_energy(&self.model, &q, &qd);
        finite("kineticEnergy", [energy], |_| "the energy".into())?;
        Ok(energy)
    }

    /// The potential energy at `q`, J (zero with every centre of mass at the base origin).
    #[wasm_bindgen(js_name = potentialEnergy)]
    pub fn potential_energy(
        &self,
        #[wasm_bindgen(unchecked_param_type = "JointValues")] q: JsValue,
    ) -> Result<f64, Error> {
        let q = self.joints("q", JOINT_VALUES, &q)?;
        let energy = dynamics::potential_energy(&self.model, &q);
        finite("potentialEnergy", [energy], |_| "the energy".into())?;
        Ok(energy)
    }

    /// Inverse kinematics: joint values that put the tool at `target`. An
    /// unreachable target is an answer (status "nearest"), not an error; the
    /// errors are measured by forward kinematics on the answer.
    #[wasm_bindgen(unchecked_return_type = "IkResult")]
    pub fn ik(
        &self,
        #[wasm_bindgen(unchecked_param_type = "IkTarget")] target: JsValue,
        // Optional; left untyped so TypeScript sees `options?` (an IkOptions).
        #[wasm_bindgen(
            param_description = "IkOptions: { solver?, seed?, all?, randomSeed?, maxRestarts?, ... }"
        )]
        options: Option<JsValue>,
    ) -> Result<JsValue, Error> {
        let target = ik_target(&target)?;
        let options = ik_options(&self.model, &options.unwrap_or(JsValue::UNDEFINED))?;
        let mut s = self.scratch();
        let answer = ik::solve_with(&self.model, &mut s.data, &target, &options).map_err(fail)?;
        finite(
            "ik",
            [answer.position_error, answer.orientation_error],
            |k| ["positionError", "orientationError"][k].into(),
        )?;
        to_js(&output::Ik(&answer))
    }
}

/// Reads `rne`'s options: the tip wrench (zero if absent) and whether to record
/// the steps (yes if absent).
fn rne_options(options: &JsValue) -> Result<(Wrench, bool), Error> {
    let mut tip = Wrench::default();
    let mut record = true;
    if let Some(fields) = Fields::read(options, "options", "option", &["tipWrench", "steps"])? {
        if let Some(w) = fields.get("tipWrench")? {
            let place = fields.place("tipWrench");
            if let Some(wrench) = Fields::read(&w, &place, "field", &["force", "moment"])? {
                if let Some(f) = wrench.get("force")? {
                    let force = input::numbers(&f, &wrench.place("force"), input::FORCES)?;
                    tip.force = DVec3::from_array(force);
                }
                if let Some(m) = wrench.get("moment")? {
                    let moment = input::numbers(&m, &wrench.place("moment"), input::MOMENTS)?;
                    tip.moment = DVec3::from_array(moment);
                }
            }
        }
        if let Some(s) = fields.get("steps")? {
            record = input::boolean(&s, &fields.place("steps"))?;
        }
    }
    Ok((tip, record))
}

/// Reads an IK target: `{ mode, position, rotation | rpy, positionWeight,
/// orientationWeight }`. The orientation is either `rotation` (9 numbers,
/// row-major) or `rpy` (`[roll gamma, pitch beta, yaw alpha]`, rad, X-Y-Z fixed
/// angles, Craig (2.64)), not both.
fn ik_target(target: &JsValue) -> Result<Target, Error> {
    let known = [
        "mode",
        "position",
        "rotation",
        "rpy",
        "positionWeight",
        "orientationWeight",
    ];
    let fields = Fields::read(target, "target", "field", &known)?
        .ok_or_else(|| fail("target: missing (an object { mode, position, rotation })"))?;
    let modes = "\"pose\", \"position\" or \"position+axis\"";
    let mode_name = input::text(&fields.require("mode", modes)?, &fields.place("mode"))?;
    let mode = TargetMode::from_name(&mode_name).ok_or_else(|| {
        fail(format!(
            "target.mode: unknown mode {} (expected {modes})",
            input::quote(&mode_name)
        ))
    })?;
    let position = input::numbers::<3>(
        &fields.require("position", "3 numbers, m")?,
        &fields.place("position"),
        input::POSITIONS,
    )?;
    // The orientation counts for "pose" and "position+axis"; "position" may leave it out.
    let rotation = match (fields.get("rotation")?, fields.get("rpy")?) {
        (Some(_), Some(_)) => {
            return Err(fail(
                "target.rpy: give the orientation as rotation or as rpy, not both",
            ))
        }
        (Some(r), None) => rotation_from_row_major(&input::numbers::<9>(
            &r,
            &fields.place("rotation"),
            input::ROTATION_ENTRIES,
        )?),
        (None, Some(a)) => from_roll_pitch_yaw(DVec3::from_array(input::numbers(
            &a,
            &fields.place("rpy"),
            input::JOINT_VALUES,
        )?)),
        (None, None) if mode == TargetMode::Position => glam::DMat3::IDENTITY,
        (None, None) => {
            return Err(fail(format!(
                "target.rotation: missing (9 numbers, row-major, or rpy: [roll, pitch, yaw]; needed for mode {mode_name:?})"
            )))
        }
    };
    let mut out = Target::new(mode, DVec3::from_array(position), rotation);
    let (lo, hi) = WEIGHTS;
    if let Some(w) = fields.get("positionWeight")? {
        out.position_weight = input::number_between(&w, &fields.place("positionWeight"), lo, hi)?;
    }
    if let Some(w) = fields.get("orientationWeight")? {
        out.orientation_weight =
            input::number_between(&w, &fields.place("orientationWeight"), lo, hi)?;
    }
    // The core's own checks: a rotation that is one, weights > 0.
    out.validate().map_err(fail)?;
    Ok(out)
}

/// Reads IK options; anything left out keeps the core's default.
fn ik_options(model: &Model, options: &JsValue) -> Result<IkOptions, Error> {
    let known = [
        "solver",
        "seed",
        "all",
        "randomSeed",
        "maxRestarts",
        "maxIterations",
        "positionTolerance",
        "orientationTolerance",
    ];
    let mut out = IkOptions::default();
    let Some(fields) = Fields::read(options, "options", "option", &known)? else {
        return Ok(out);
    };
    if let Some(v) = fields.get("solver")? {
        let name = input::text(&v, &fields.place("solver"))?;
        out.solver = match name.as_str() {
            "auto" => Solver::Auto,
            "closed" => Solver::Closed,
            "numeric" => Solver::Numeric,
            _ => {
                return Err(fail(format!(
                "options.solver: unknown solver {} (expected \"auto\", \"closed\" or \"numeric\")",
                input::quote(&name)
            )))
            }
        };
    }
    if let Some(v) = fields.get("seed")? {
        let seed = joint_vector(model, &fields.place("seed"), JOINT_VALUES, &v)?;
        out.seed = Some(seed.to_vec());
    }
    if let Some(v) = fields.get("all")? {
        out.all = input::boolean(&v, &fields.place("all"))?;
    }
    if let Some(v) = fields.get("randomSeed")? {
        // Integers above 2^53 are not exact in a JS number.
        out.random_seed = input::count(&v, &fields.place("randomSeed"), (1 << 53) - 1)?;
    }
    if let Some(v) = fields.get("maxRestarts")? {
        out.max_restarts = input::count(&v, &fields.place("maxRestarts"), MAX_RESTARTS)? as usize;
    }
    if let Some(v) = fields.get("maxIterations")? {
        out.max_iterations =
            input::count(&v, &fields.place("maxIterations"), MAX_ITERATIONS)? as usize;
    }
    for (key, slot) in [
        ("positionTolerance", &mut out.position_tolerance),
        ("orientationTolerance", &mut out.orientation_tolerance),
    ] {
        if let Some(v) = fields.get(key)? {
            let x = input::number(&v, &fields.place(key))?;
            if x <= 0.0 {
                return Err(fail(format!(
                    "options.{key}: must be a number > 0 (got {})",
                    input::js_number(x)
                )));
            }
            *slot = x;
        }
    }
    Ok(out)
}
