//! What can be checked, and its right value at one state.
//!
//! | `kind` | fields | the matrix |
//! |---|---|---|
//! | `link-transform` | `joint` (1..n), `part`? | `^{i-1}_iT`, 4 x 4 (the last row may be left out) |
//! | `transform` | `from`, `to` (0..n or `"tool"`), `part`? | `^{from}T_{to}` |
//! | `jacobian` | `column`? (1..n) | the geometric Jacobian of the tool origin in the base frame, 6 x n, or one column |
//! | `rne` | `quantity` and `link` (1..n), or `step` (1..) | a quantity of the Newton-Euler recursion in link frame i, 3 x 1 (1 x 1 for `tau`) |
//! | `tau` | | the joint torques, n x 1 |
//! | `gravity` | | `g(q)`, n x 1 |
//! | `mass-matrix` | | `M(q)`, n x n |
//! | `ik` | `target` | the inverse-kinematics branches, one row each (see [`super::ik_branches`]) |
//!
//! `part` is `"rotation"` (3 x 3) or `"position"` (3 x 1) of a transform.
//!
//! The Newton-Euler quantities are taken from the recorded breakdown by name
//! ([`crate::dynamics::Quantity::name`]), so any quantity the recursion records
//! can be checked: `omega v vc omegadot vdot vcdot F N f n tau` today.

use glam::DAffine3;
use serde_json::{json, Value};

use super::fields::{describe, whole, Object};
use super::states::JointState;
use crate::dynamics::breakdown::{sub, sup};
use crate::dynamics::{self, Breakdown, Wrench};
use crate::ik::{Target, TargetMode};
use crate::kinematics::{forward_kinematics, jacobian};
use crate::model::Model;
use crate::transforms::{from_roll_pitch_yaw, rotation_from_row_major, rotation_to_row_major};
use crate::Data;

/// A frame of a chain: 0 the base, i frame i, or the tool.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Frame {
    /// Frame i (0 is the base).
    Index(usize),
    /// The tool frame.
    Tool,
}

/// Which part of a transform.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Part {
    /// The whole 4 x 4 matrix.
    #[default]
    Full,
    /// The rotation, 3 x 3.
    Rotation,
    /// The position, 3 x 1.
    Position,
}

/// A Newton-Euler quantity: by name and link, or by its step's number.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum RneItem {
    /// `omegadot` of link 2, for example.
    Named {
        /// The quantity's name in the breakdown.
        quantity: String,
        /// 1-based.
        link: usize,
    },
    /// Step k of the recursion, 1-based, in the order computed.
    Step(usize),
}

/// Something a student can derive.
#[derive(Clone, Debug, PartialEq)]
pub enum Quantity {
    /// `^{i-1}_iT`, joint i (1-based).
    LinkTransform {
        /// 1-based.
        joint: usize,
        /// Which part.
        part: Part,
    },
    /// `^{from}T_{to}`.
    Transform {
        /// From this frame.
        from: Frame,
        /// To this frame.
        to: Frame,
        /// Which part.
        part: Part,
    },
    /// The Jacobian, or one column (1-based).
    Jacobian {
        /// 1-based, or `None` for the whole matrix.
        column: Option<usize>,
    },
    /// A Newton-Euler quantity.
    Rne(RneItem),
    /// The joint torques.
    Tau,
    /// The gravity torques `g(q)`.
    Gravity,
    /// The mass matrix `M(q)`.
    MassMatrix,
    /// The branches of inverse kinematics for a target.
    Ik(Target),
}

/// A small dense matrix, row-major.
#[derive(Clone, Debug, PartialEq)]
pub struct Matrix {
    /// Rows.
    pub rows: usize,
    /// Columns.
    pub cols: usize,
    /// `rows * cols` values, row by row.
    pub values: Vec<f64>,
}

impl Matrix {
    /// Entry `(r, c)`, 0-based (NaN outside the matrix, which no right answer equals).
    #[must_use]
    pub fn get(&self, r: usize, c: usize) -> f64 {
        if r >= self.rows || c >= self.cols {
            return f64::NAN;
        }
        self.values
            .get(r * self.cols + c)
            .copied()
            .unwrap_or(f64::NAN)
    }

    /// The largest magnitude.
    #[must_use]
    pub fn scale(&self) -> f64 {
        self.values.iter().fold(0.0, |m, x| m.max(x.abs()))
    }
}

const KINDS: &str = "\"link-transform\", \"transform\", \"jacobian\", \"rne\", \"tau\", \"gravity\", \"mass-matrix\" or \"ik\"";

impl Quantity {
    /// Reads a quantity for `model`; `place` names it in messages.
    pub fn read(v: &Value, place: &str, model: &Model) -> Result<Quantity, String> {
        let n = model.dof() as u64;
        if !v.is_object() {
            return Err(format!(
                "{place}: expected an object {{ kind, ... }}, got {}",
                describe(v)
            ));
        }
        let kind = match v.get("kind") {
            Some(Value::String(k)) => k.as_str(),
            Some(other) => {
                return Err(format!(
                    "{place}.kind: expected a string ({KINDS}), got {}",
                    describe(other)
                ))
            }
            None => return Err(format!("{place}.kind: missing ({KINDS})")),
        };
        let fields = |known: &[&str]| -> Result<Object<'_>, String> {
            let mut all = vec!["kind"];
            all.extend_from_slice(known);
            Object::read(v, place, &all)
        };
        Ok(match kind {
            "link-transform" => {
                let o = fields(&["joint", "part"])?;
                let joint = whole(
                    o.require("joint", "a joint number")?,
                    &o.place("joint"),
                    1,
                    n,
                )?;
                Quantity::LinkTransform {
                    joint: joint as usize,
                    part: part(&o)?,
                }
            }
            "transform" => {
                let o = fields(&["from", "to", "part"])?;
                let from = frame(
                    o.require("from", "a frame: 0 to n, or \"tool\"")?,
                    &o.place("from"),
                    n,
                )?;
                let to = frame(
                    o.require("to", "a frame: 0 to n, or \"tool\"")?,
                    &o.place("to"),
                    n,
                )?;
                Quantity::Transform {
                    from,
                    to,
                    part: part(&o)?,
                }
            }
            "jacobian" => {
                let o = fields(&["column"])?;
                Quantity::Jacobian {
                    column: o.whole("column", 1, n)?.map(|c| c as usize),
                }
            }
            "rne" => {
                let o = fields(&["quantity", "link", "step"])?;
                let names = rne_names(model);
                if let Some(step) = o.get("step") {
                    if o.get("quantity").is_some() || o.get("link").is_some() {
                        return Err(format!(
                            "{}: give either step or quantity and link, not both",
                            place
                        ));
                    }
                    let count = names.len() as u64 * n;
                    Quantity::Rne(RneItem::Step(
                        whole(step, &o.place("step"), 1, count)? as usize
                    ))
                } else {
                    let list = names
                        .iter()
                        .map(|s| format!("\"{s}\""))
                        .collect::<Vec<_>>()
                        .join(", ");
                    let name = o.text("quantity")?.ok_or_else(|| {
                        format!("{}: missing (one of {list})", o.place("quantity"))
                    })?;
                    if !names.contains(&name) {
                        return Err(format!(
                            "{}: unknown quantity {name:?} (expected one of {list})",
                            o.place("quantity")
                        ));
                    }
                    let link = whole(o.require("link", "a link number")?, &o.place("link"), 1, n)?;
                    Quantity::Rne(RneItem::Named {
                        quantity: name.to_string(),
                        link: link as usize,
                    })
                }
            }
            "tau" => {
                fields(&[])?;
                Quantity::Tau
            }
            "gravity" => {
                fields(&[])?;
                Quantity::Gravity
            }
            "mass-matrix" => {
                fields(&[])?;
                Quantity::MassMatrix
            }
            "ik" => {
                let o = fields(&["target"])?;
                Quantity::Ik(target(
                    o.require("target", "{ mode, position, rotation }")?,
                    &o.place("target"),
                )?)
            }
            other => {
                return Err(format!(
                    "{place}.kind: unknown kind {other:?} (expected {KINDS})"
                ))
            }
        })
    }

    /// The quantity as [`Quantity::read`] reads it.
    #[must_use]
    pub fn to_json(&self) -> Value {
        let part_name = |p: &Part| match p {
            Part::Full => None,
            Part::Rotation => Some("rotation"),
            Part::Position => Some("position"),
        };
        let frame_json = |f: &Frame| match f {
            Frame::Index(i) => json!(i),
            Frame::Tool => json!("tool"),
        };
        let mut v = match self {
            Quantity::LinkTransform { joint, part } => {
                let mut v = json!({ "kind": "link-transform", "joint": joint });
                if let Some(p) = part_name(part) {
                    v["part"] = json!(p);
                }
                v
            }
            Quantity::Transform { from, to, part } => {
                let mut v =
                    json!({ "kind": "transform", "from": frame_json(from), "to": frame_json(to) });
                if let Some(p) = part_name(part) {
                    v["part"] = json!(p);
                }
                v
            }
            Quantity::Jacobian { column } => json!({ "kind": "jacobian", "column": column }),
            Quantity::Rne(RneItem::Named { quantity, link }) => {
                json!({ "kind": "rne", "quantity": quantity, "link": link })
            }
            Quantity::Rne(RneItem::Step(k)) => json!({ "kind": "rne", "step": k }),
            Quantity::Tau => json!({ "kind": "tau" }),
            Quantity::Gravity => json!({ "kind": "gravity" }),
            Quantity::MassMatrix => json!({ "kind": "mass-matrix" }),
            Quantity::Ik(t) => {
                // What is left out reads back as the default: no rotation for a
                // position target, weights of 1.
                let mut target =
                    json!({ "mode": t.mode.name(), "position": t.position.to_array() });
                if t.mode != TargetMode::Position {
                    target["rotation"] = json!(rotation_to_row_major(&t.rotation));
                }
                for (key, w) in [
                    ("positionWeight", t.position_weight),
                    ("orientationWeight", t.orientation_weight),
                ] {
                    if w != 1.0 {
                        target[key] = json!(w);
                    }
                }
                json!({ "kind": "ik", "target": target })
            }
        };
        if let Value::Object(map) = &mut v {
            map.retain(|_, x| !x.is_null());
        }
        v
    }

    /// Rows and columns of the right answer (for `ik`, one row per branch is
    /// decided by the answer; this gives one).
    #[must_use]
    pub fn shape(&self, model: &Model) -> (usize, usize) {
        let n = model.dof();
        match self {
            Quantity::LinkTransform { part, .. } | Quantity::Transform { part, .. } => match part {
                Part::Full => (4, 4),
                Part::Rotation => (3, 3),
                Part::Position => (3, 1),
            },
            Quantity::Jacobian { column: Some(_) } => (6, 1),
            Quantity::Jacobian { column: None } => (6, n),
            Quantity::Rne(item) => {
                if self.rne_is_tau(model, item) {
                    (1, 1)
                } else {
                    (3, 1)
                }
            }
            Quantity::Tau | Quantity::Gravity => (n, 1),
            Quantity::MassMatrix => (n, n),
            Quantity::Ik(_) => (1, n),
        }
    }

    fn rne_is_tau(&self, model: &Model, item: &RneItem) -> bool {
        match item {
            RneItem::Named { quantity, .. } => quantity == "tau",
            RneItem::Step(k) => {
                let mut data = Data::new(model);
                let z = JointState::zero(model.dof());
                let b = breakdown(model, &mut data, &z);
                b.steps
                    .get(k - 1)
                    .is_some_and(|s| s.value_slice().len() == 1)
            }
        }
    }

    /// Whether the value depends on joint rates and accelerations.
    #[must_use]
    pub fn uses_rates(&self) -> bool {
        matches!(self, Quantity::Rne(_) | Quantity::Tau)
    }

    /// Where the rotation sits in the matrix (its top-left entry), if it has one.
    #[must_use]
    pub fn rotation_block(&self) -> Option<(usize, usize)> {
        match self {
            Quantity::LinkTransform { part, .. } | Quantity::Transform { part, .. } => {
                (*part != Part::Position).then_some((0, 0))
            }
            _ => None,
        }
    }

    /// Whether the matrix is a transform or a part of one.
    #[must_use]
    pub fn transform_ends(&self) -> Option<(Frame, Frame, Part)> {
        match *self {
            Quantity::LinkTransform { joint, part } => {
                Some((Frame::Index(joint - 1), Frame::Index(joint), part))
            }
            Quantity::Transform { from, to, part } => Some((from, to, part)),
            _ => None,
        }
    }

    /// The quantity's name as Craig writes it: `³₄T`, `⁰T₅`, `⁰T_tool`, `²ω̇₂`, `M(q)`.
    #[must_use]
    pub fn title(&self, model: &Model) -> String {
        let frame_sub = |f: &Frame| match f {
            Frame::Index(i) => sub(*i),
            Frame::Tool => "_tool".to_string(),
        };
        let frame_sup = |f: &Frame| match f {
            Frame::Index(i) => sup(*i),
            Frame::Tool => "ᵗᵒᵒˡ".to_string(),
        };
        let part_suffix = |p: &Part| match p {
            Part::Full => "",
            Part::Rotation => " (rotation)",
            Part::Position => " (position)",
        };
        match self {
            Quantity::LinkTransform { joint, part } => {
                format!("{}{}T{}", sup(joint - 1), sub(*joint), part_suffix(part))
            }
            Quantity::Transform { from, to, part } => {
                format!("{}T{}{}", frame_sup(from), frame_sub(to), part_suffix(part))
            }
            Quantity::Jacobian { column: Some(c) } => format!("J, column {c}"),
            Quantity::Jacobian { column: None } => "J".to_string(),
            Quantity::Rne(item) => {
                let mut data = Data::new(model);
                let z = JointState::zero(model.dof());
                let b = breakdown(model, &mut data, &z);
                match step_index(&b, item) {
                    Some(k) => {
                        let (plain, _) = b.steps[k].equation();
                        let lhs = plain.split(" = ").next().unwrap_or_default().to_string();
                        match item {
                            RneItem::Step(s) => format!("step {s}: {lhs}"),
                            RneItem::Named { .. } => lhs,
                        }
                    }
                    None => "Newton-Euler".to_string(),
                }
            }
            Quantity::Tau => "τ".to_string(),
            Quantity::Gravity => "g(q)".to_string(),
            Quantity::MassMatrix => "M(q)".to_string(),
            Quantity::Ik(_) => "the inverse-kinematics branches".to_string(),
        }
    }

    /// The right value at `state` on `model` (in the model's units; `state` in
    /// them too). Not for `ik` (see [`super::ik_branches`]).
    #[must_use]
    pub fn expected(&self, model: &Model, data: &mut Data, state: &JointState) -> Matrix {
        let n = model.dof();
        match self {
            Quantity::LinkTransform { .. } | Quantity::Transform { .. } => {
                let (from, to, part) =
                    self.transform_ends()
                        .unwrap_or((Frame::Index(0), Frame::Index(0), Part::Full));
                forward_kinematics(model, data, &state.q);
                let at = |f: Frame| match f {
                    Frame::Index(0) => DAffine3::IDENTITY,
                    Frame::Index(i) => data.world[i - 1],
                    Frame::Tool => data.tool,
                };
                let t = if let Quantity::LinkTransform { joint, .. } = self {
                    model.link_transform(joint - 1, state.q[joint - 1])
                } else {
                    at(from).inverse() * at(to)
                };
                transform_part(&t, part)
            }
            Quantity::Jacobian { column } => {
                jacobian(model, data, &state.q);
                match column {
                    Some(c) => Matrix {
                        rows: 6,
                        cols: 1,
                        values: data.jacobian[c - 1].to_vec(),
                    },
                    None => Matrix {
                        rows: 6,
                        cols: n,
                        values: (0..6)
                            .flat_map(|r| data.jacobian.iter().map(move |col| col[r]))
                            .collect(),
                    },
                }
            }
            Quantity::Rne(item) => {
                let b = breakdown(model, data, state);
                let values = step_index(&b, item)
                    .map(|k| b.steps[k].value_slice().to_vec())
                    .unwrap_or_default();
                Matrix {
                    rows: values.len(),
                    cols: 1,
                    values,
                }
            }
            Quantity::Tau => {
                let tau = dynamics::rnea(model, data, &state.q, &state.qd, &state.qdd);
                column_of(tau)
            }
            Quantity::Gravity => column_of(dynamics::gravity(model, data, &state.q)),
            Quantity::MassMatrix => Matrix {
                rows: n,
                cols: n,
                values: dynamics::mass_matrix(model, data, &state.q).to_vec(),
            },
            Quantity::Ik(_) => Matrix {
                rows: 0,
                cols: n,
                values: Vec::new(),
            },
        }
    }
}

/// A transform's part as a matrix.
#[must_use]
pub fn transform_part(t: &DAffine3, part: Part) -> Matrix {
    let m = crate::transforms::to_rows(t);
    match part {
        Part::Full => Matrix {
            rows: 4,
            cols: 4,
            values: m.iter().flatten().copied().collect(),
        },
        Part::Rotation => Matrix {
            rows: 3,
            cols: 3,
            values: m[..3].iter().flat_map(|r| r[..3].iter().copied()).collect(),
        },
        Part::Position => Matrix {
            rows: 3,
            cols: 1,
            values: m[..3].iter().map(|r| r[3]).collect(),
        },
    }
}

fn column_of(v: &[f64]) -> Matrix {
    Matrix {
        rows: v.len(),
        cols: 1,
        values: v.to_vec(),
    }
}

/// The Newton-Euler breakdown at `state` (no tip wrench).
#[must_use]
pub fn breakdown(model: &Model, data: &mut Data, state: &JointState) -> Breakdown {
    dynamics::rnea_breakdown(
        model,
        data,
        &state.q,
        &state.qd,
        &state.qdd,
        Wrench::default(),
    )
}

/// The index of an item's step in a breakdown.
#[must_use]
pub fn step_index(b: &Breakdown, item: &RneItem) -> Option<usize> {
    match item {
        RneItem::Step(k) => (*k >= 1 && *k <= b.steps.len()).then(|| k - 1),
        RneItem::Named { quantity, link } => b
            .steps
            .iter()
            .position(|s| s.link == *link && s.quantity.name() == quantity),
    }
}

/// The names of the quantities the breakdown records, in the order computed.
#[must_use]
pub fn rne_names(model: &Model) -> Vec<&'static str> {
    let mut data = Data::new(model);
    let b = breakdown(model, &mut data, &JointState::zero(model.dof()));
    let mut names: Vec<&'static str> = Vec::new();
    for s in &b.steps {
        let name = s.quantity.name();
        if !names.contains(&name) {
            names.push(name);
        }
    }
    names
}

fn part(o: &Object<'_>) -> Result<Part, String> {
    Ok(match o.text("part")? {
        None | Some("full") => Part::Full,
        Some("rotation") => Part::Rotation,
        Some("position") => Part::Position,
        Some(other) => {
            return Err(format!(
                "{}: unknown part {other:?} (expected \"full\", \"rotation\" or \"position\")",
                o.place("part")
            ))
        }
    })
}

fn frame(v: &Value, place: &str, n: u64) -> Result<Frame, String> {
    match v {
        Value::String(s) if s == "tool" => Ok(Frame::Tool),
        Value::String(s) if s == "base" => Ok(Frame::Index(0)),
        Value::Number(_) => Ok(Frame::Index(whole(v, place, 0, n)? as usize)),
        other => Err(format!(
            "{place}: expected a frame number from 0 to {n}, or \"tool\", got {}",
            describe(other)
        )),
    }
}

/// An IK target from JSON: `{ mode, position, rotation? | rpy?, positionWeight?,
/// orientationWeight? }`, as `arm.ik` takes it: the orientation as `rotation`
/// (9 numbers, row-major) or `rpy` (roll, pitch, yaw, rad, Craig (2.64)), not both.
fn target(v: &Value, place: &str) -> Result<Target, String> {
    use super::fields::{number, numbers};
    let o = Object::read(
        v,
        place,
        &[
            "mode",
            "position",
            "rotation",
            "rpy",
            "positionWeight",
            "orientationWeight",
        ],
    )?;
    let modes = "\"pose\", \"position\" or \"position+axis\"";
    let mode_name = o
        .text("mode")?
        .ok_or_else(|| format!("{}: missing ({modes})", o.place("mode")))?;
    let mode = TargetMode::from_name(mode_name).ok_or_else(|| {
        format!(
            "{}: unknown mode {mode_name:?} (expected {modes})",
            o.place("mode")
        )
    })?;
    let p = numbers(
        o.require("position", "3 numbers, m")?,
        &o.place("position"),
        Some(3),
    )?;
    let rotation = match (o.get("rotation"), o.get("rpy")) {
        (Some(_), Some(_)) => {
            return Err(format!(
                "{}: give the orientation as rotation or as rpy, not both",
                o.place("rpy")
            ))
        }
        (Some(r), None) => {
            let m = numbers(r, &o.place("rotation"), Some(9))?;
            let mut a = [0.0; 9];
            a.copy_from_slice(&m);
            rotation_from_row_major(&a)
        }
        (None, Some(r)) => {
            let m = numbers(r, &o.place("rpy"), Some(3))?;
            from_roll_pitch_yaw(glam::DVec3::new(m[0], m[1], m[2]))
        }
        (None, None) if mode == TargetMode::Position => glam::DMat3::IDENTITY,
        (None, None) => {
            return Err(format!(
                "{}: missing (9 numbers, row-major, or rpy: [roll, pitch, yaw]; needed for mode {mode_name:?})",
                o.place("rotation")
            ))
        }
    };
    let mut t = Target::new(mode, glam::DVec3::new(p[0], p[1], p[2]), rotation);
    if let Some(w) = o.get("positionWeight") {
        t.position_weight = number(w, &o.place("positionWeight"))?;
    }
    if let Some(w) = o.get("orientationWeight") {
        t.orientation_weight = number(w, &o.place("orientationWeight"))?;
    }
    t.validate().map_err(|e| format!("{place}: {e}"))?;
    Ok(t)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::presets::littlera;

    fn read(v: Value) -> Result<Quantity, String> {
        Quantity::read(&v, "quantity", &littlera())
    }

    #[test]
    fn reads_every_kind_and_round_trips() {
        for v in [
            json!({ "kind": "link-transform", "joint": 4 }),
            json!({ "kind": "transform", "from": 0, "to": "tool", "part": "position" }),
            json!({ "kind": "jacobian", "column": 2 }),
            json!({ "kind": "jacobian" }),
            json!({ "kind": "rne", "quantity": "omegadot", "link": 2 }),
            json!({ "kind": "rne", "step": 7 }),
            json!({ "kind": "tau" }),
            json!({ "kind": "gravity" }),
            json!({ "kind": "mass-matrix" }),
        ] {
            let q = read(v.clone()).unwrap();
            assert_eq!(q.to_json(), v);
        }
    }

    #[test]
    fn bad_quantities_name_the_field() {
        let e = read(json!({ "kind": "link-transform", "joint": 7 })).unwrap_err();
        assert_eq!(
            e,
            "quantity.joint: expected a whole number from 1 to 5, got the number 7"
        );
        let e = read(json!({ "kind": "rne", "quantity": "omegadott", "link": 2 })).unwrap_err();
        assert!(
            e.starts_with("quantity.quantity: unknown quantity \"omegadott\""),
            "{e}"
        );
        let e = read(json!({ "kind": "transform", "from": 0 })).unwrap_err();
        assert!(e.starts_with("quantity.to: missing"), "{e}");
        let e = read(json!({ "kind": "tau", "link": 1 })).unwrap_err();
        assert!(e.starts_with("quantity.link: unknown field"), "{e}");
        let e = read(json!({ "kind": "torque" })).unwrap_err();
        assert!(
            e.starts_with("quantity.kind: unknown kind \"torque\""),
            "{e}"
        );
        let e = read(json!("tau")).unwrap_err();
        assert!(e.starts_with("quantity: expected an object"), "{e}");
    }

    #[test]
    fn shapes_and_titles() {
        let arm = littlera();
        let t = read(json!({ "kind": "link-transform", "joint": 4 })).unwrap();
        assert_eq!((t.shape(&arm), t.title(&arm).as_str()), ((4, 4), "³₄T"));
        let t = read(json!({ "kind": "rne", "quantity": "omegadot", "link": 2 })).unwrap();
        assert_eq!((t.shape(&arm), t.title(&arm).as_str()), ((3, 1), "²ω̇₂"));
        // The last step is τ1 (the inward pass ends at link 1): one number.
        let last = rne_names(&arm).len() * arm.dof();
        let t = read(json!({ "kind": "rne", "step": last })).unwrap();
        assert_eq!(t.shape(&arm), (1, 1));
        assert_eq!(t.title(&arm), format!("step {last}: τ₁"));
        assert!(read(json!({ "kind": "rne", "step": last + 1 })).is_err());
        assert_eq!(
            read(json!({ "kind": "mass-matrix" })).unwrap().shape(&arm),
            (5, 5)
        );
    }
}
