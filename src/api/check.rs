//! `arm.check(quantity, answer, options)`: a student's hand derivation, checked
//! entry by entry (the core is [`crate::check`]).
//!
//! ```js
//! const report = arm.check({ kind: "link-transform", joint: 4 },
//!                          "\\begin{pmatrix} s\\theta_4 & c\\theta_4 & 0 & 95 \\\\ ... \\end{pmatrix}",
//!                          { units: "mm" });
//! report.allRight                     // false
//! report.entries.filter(e => e.status !== "right")   // [{ row: 3, col: 3, hint: "sign flip: ...", ... }]
//! ```
//!
//! The quantity and the options are read by the same rules as an exercise's
//! (through their JSON form), so a bad field gets the same message either way:
//! `quantity.joint: expected a whole number from 1 to 5, got the number 7`.

use js_sys::Error;
use serde::Serialize;
use serde_json::Value;
use wasm_bindgen::prelude::*;

use super::input::{describe, fail};
use super::Robot;
use crate::check::{self, Answer, CheckOptions, Quantity};

#[wasm_bindgen(typescript_custom_section)]
const TYPES: &str = r#"
/** What a student derived: a transform, a Jacobian, a Newton-Euler quantity, M(q), g(q), IK branches. */
export type CheckQuantity =
  | { kind: "link-transform"; joint: number; part?: "full" | "rotation" | "position" }
  | { kind: "transform"; from: number | "tool"; to: number | "tool"; part?: "full" | "rotation" | "position" }
  | { kind: "jacobian"; column?: number }
  | { kind: "rne"; quantity: string; link: number }
  | { kind: "rne"; step: number }
  | { kind: "tau" } | { kind: "gravity" } | { kind: "mass-matrix" }
  | { kind: "ik"; target: IkTarget };
/** A joint state, SI: rad (m for a prismatic joint), rad/s, rad/s^2. */
export interface CheckJointState { q: number[]; qd?: number[]; qdd?: number[]; }
/** How an answer is read: length unit, how theta reads, the student's own names, where it is checked. */
export interface CheckOptions {
  units?: "mm" | "m"; theta?: "joint" | "dh"; symbols?: Record<string, string | number>;
  state?: CheckJointState; samples?: number; seed?: number; tolerance?: number;
  /** Leave the kit's values out of the report (an exercise's rule): verdicts, hints and states stay. */
  withhold?: boolean;
}
/** Where an unparsed entry stopped: UTF-16 offset and length (as JS strings count), line and column. */
export interface CheckPosition { offset: number; length: number; line: number; column: number; inEntry: boolean; }
/** The state where an entry was evaluated, in the answer's units, with any constants moved. */
export interface CheckState { q: number[]; qd: number[] | null; qdd: number[] | null; constants: Record<string, number>; }
/** One entry's verdict; rows and columns count from 1. */
export interface CheckEntry {
  row: number; col: number; status: "right" | "wrong" | "unparsed"; text: string;
  expected: number | null; got: number | null; at: CheckState | null;
  hint: string | null; message: string; position: CheckPosition | null;
}
/** The verdict on a whole answer. */
export interface CheckReport { allRight: boolean; title: string; rows: number; cols: number; entries: CheckEntry[]; notes: string[]; }
"#;

#[wasm_bindgen]
impl Robot {
    /// Checks a student's answer for `quantity` entry by entry: the answer is a
    /// LaTeX matrix, rows of plain text or a JSON array (as text, or an array),
    /// each entry an expression in `q1`, `θ1`, `s23`, `qd1`, `a2`, `m2`, `g`, ...
    /// Each entry comes back right, wrong (with a state where it differs) or
    /// unparsed (with where reading stopped), with a hint where one is known.
    #[wasm_bindgen(unchecked_return_type = "CheckReport")]
    pub fn check(
        &self,
        #[wasm_bindgen(unchecked_param_type = "CheckQuantity")] quantity: JsValue,
        #[wasm_bindgen(
            unchecked_param_type = "string | (string | number)[] | (string | number)[][]"
        )]
        answer: JsValue,
        // Optional; left untyped so TypeScript sees `options?` (a CheckOptions).
        #[wasm_bindgen(
            param_description = "CheckOptions: { units?, theta?, symbols?, state?, ... }"
        )]
        options: Option<JsValue>,
    ) -> Result<JsValue, Error> {
        let quantity = quantity_argument(&self.model, &quantity)?;
        let answer = answer_argument(&answer)?;
        let options = options_argument(&self.model, options)?.unwrap_or_default();
        let mut scratch = self.scratch();
        let report = check::check(&self.model, &mut scratch.data, &quantity, &answer, &options)
            .map_err(fail)?;
        to_js_with_nulls(&report)
    }
}

/// A JS object as JSON: through `JSON.stringify`, which catches (a getter that
/// throws, a cycle) and turns NaN into null.
pub(super) fn json_of(v: &JsValue, what: &str, expected: &str) -> Result<Value, Error> {
    if v.is_undefined() || v.is_null() {
        return Err(fail(format!("{what}: missing ({expected})")));
    }
    let text = js_sys::JSON::stringify(v)
        .ok()
        .and_then(|s| s.as_string())
        .ok_or_else(|| fail(format!("{what}: expected {expected}, got {}", describe(v))))?;
    serde_json::from_str(&text).map_err(|e| fail(format!("{what}: could not be read ({e})")))
}

/// `quantity`: `{ kind, ... }` for this arm.
pub(super) fn quantity_argument(model: &crate::Model, v: &JsValue) -> Result<Quantity, Error> {
    let json = json_of(v, "quantity", "an object { kind, ... }")?;
    Quantity::read(&json, "quantity", model).map_err(fail)
}

/// `answer`: the text, or an array of entries or of rows of entries.
pub(super) fn answer_argument(v: &JsValue) -> Result<Answer, Error> {
    if let Some(text) = v.as_string() {
        return Ok(Answer::Text(text));
    }
    if js_sys::Array::is_array(v) {
        return Ok(Answer::Json(json_of(v, "answer", "an array")?));
    }
    Err(fail(format!(
        "answer: expected the answer's text (LaTeX, rows or JSON) or an array of entries, got {}",
        describe(v)
    )))
}

/// `options`, the defaults if left out.
pub(super) fn options_argument(
    model: &crate::Model,
    v: Option<JsValue>,
) -> Result<Option<CheckOptions>, Error> {
    match v {
        None => Ok(None),
        Some(v) if v.is_undefined() || v.is_null() => Ok(None),
        Some(v) => {
            let json = json_of(&v, "options", "an object { units, theta, symbols, ... }")?;
            CheckOptions::read(&json, "options", model)
                .map(Some)
                .map_err(fail)
        }
    }
}

/// Like `output::to_js`, with `None` written as `null` (the report's fields are
/// always there, so a page can test `entry.hint !== null`).
pub(super) fn to_js_with_nulls<T: Serialize + ?Sized>(value: &T) -> Result<JsValue, Error> {
    let serializer = serde_wasm_bindgen::Serializer::new()
        .serialize_maps_as_objects(true)
        .serialize_missing_as_null(true);
    value
        .serialize(&serializer)
        .map_err(|e| fail(format!("internal error while writing the result: {e}")))
}
