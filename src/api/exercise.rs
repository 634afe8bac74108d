//! `Exercise`: an exercise an instructor sends as a link (the core is
//! [`crate::check::exercise`]).
//!
//! ```js
//! const ex = Exercise.fromJson({ title: "The wrist", arm: "littlera", options: { units: "mm" },
//!   items: [{ quantity: { kind: "link-transform", joint: 4 }, symbolic: true }] });
//! const link = ex.link();                    // "v1.eyJhcm0iOiJsaXR0b..."
//! const same = Exercise.fromLink(location.hash);   // "#exercise=v1...." works too
//! const arm = same.robot();
//! same.check(arm, 0, studentAnswer).allRight;
//! const code = same.code(["right"], "Ana Li");  // "K7Q2-9XMD-1"
//! same.verify(code, "Ana Li");   // ["right"]; null for a code of another exercise or name
//! // Each item "right", "open" or "revealed": a revealed item never counts as right.
//!
//! // A class: each student's variant, their hand-in, the instructor's re-grading.
//! same.variant("s1001");                     // { q, qd, qdd }: s1001's own state
//! same.target(3, "s1001");                   // an IK item's target for s1001: { mode, position, rpy, axis }
//! same.check(arm, 2, studentAnswer, {}, "s1001");   // at s1001's state
//! const handIn = same.handIn("Ana Li", "s1001", new Date().toISOString(),
//!   [{ answer: "...", units: "mm", outcome: "right" }, ...]);   // JSON for the instructor
//! const { rows, csv } = same.grade(arm, [handIn, ...]);         // re-checked; a gradebook CSV
//! same.roster("name,id\nAna Li,s1001\n");    // [{ name, id, state }]
//! ```

use js_sys::Error;
use serde_json::Value;
use wasm_bindgen::prelude::*;

use super::check::{answer_argument, json_of, to_js_with_nulls};
use super::input::{count, fail};
use super::Robot;
/// The core's exercise: the description an `Exercise` wraps.
use crate::check::exercise::Exercise as Description;
use crate::check::exercise::Outcome;
use crate::check::hand_in::{self, HandIn};

/// An exercise: the arm, the state and the items asked.
#[wasm_bindgen]
pub struct Exercise {
    exercise: Description,
    model: crate::Model,
}

impl Exercise {
    fn new(exercise: Description) -> Result<Exercise, Error> {
        let model = exercise.model().map_err(fail)?;
        Ok(Exercise { exercise, model })
    }

    /// A one-item exercise on the smallest preset, made only to reach the class
    /// for the guard ([`super::guard`]).
    pub(super) fn smallest() -> Result<Exercise, Error> {
        let json = serde_json::json!({
            "arm": "planar2r",
            "items": [{ "quantity": { "kind": "link-transform", "joint": 1 } }],
        });
        Exercise::new(Description::read(&json).map_err(fail)?)
    }

    fn index(&self, v: &JsValue) -> Result<usize, Error> {
        Ok(count(v, "index", self.exercise.items.len() as u64 - 1)? as usize)
    }

    /// `outcome`: one per item, `"right"`, `"open"` or `"revealed"` (or
    /// `true` and `false`, for right and open).
    fn outcome(&self, v: &JsValue) -> Result<Vec<Outcome>, Error> {
        let n = self.exercise.items.len();
        let expected = "an array of \"right\", \"open\" or \"revealed\", one per item";
        let json = json_of(v, "outcome", expected)?;
        let Value::Array(items) = json else {
            return Err(fail(format!("outcome: expected {expected}")));
        };
        if items.len() != n {
            return Err(fail(format!(
                "outcome: {} entries but the exercise has {n} items",
                items.len()
            )));
        }
        items
            .iter()
            .enumerate()
            .map(|(k, x)| Outcome::read(x, &format!("outcome[{k}]")).map_err(fail))
            .collect()
    }
}

#[wasm_bindgen]
impl Exercise {
    /// An exercise from its description (the object, or its JSON text). Throws
    /// with the place of the first problem: `exercise.items[1].quantity.joint: ...`.
    #[wasm_bindgen(js_name = fromJson)]
    pub fn from_json(
        #[wasm_bindgen(unchecked_param_type = "string | object")] description: JsValue,
    ) -> Result<Exercise, Error> {
        let json = match description.as_string() {
            Some(text) => serde_json::from_str(&text)
                .map_err(|e| fail(format!("exercise: not JSON ({e})")))?,
            None => json_of(&description, "exercise", "an object { arm, items, ... }")?,
        };
        Exercise::new(Description::read(&json).map_err(fail)?)
    }

    /// The exercise of a link: its code, or a whole address with `#exercise=`.
    #[wasm_bindgen(js_name = fromLink)]
    pub fn from_link(link: &str) -> Result<Exercise, Error> {
        Exercise::new(Description::from_link(link).map_err(fail)?)
    }

    /// The link's code (`v1.` and base64): what follows `#exercise=`.
    pub fn link(&self) -> String {
        self.exercise.link()
    }

    /// The description, as `Exercise.fromJson` reads it.
    #[wasm_bindgen(js_name = toJson, unchecked_return_type = "object")]
    pub fn to_json(&self) -> Result<JsValue, Error> {
        js_sys::JSON::parse(&self.exercise.to_json().to_string())
            .map_err(|_| fail("internal error: the exercise's JSON did not parse"))
    }

    /// A `Robot` for the exercise's arm.
    pub fn robot(&self) -> Robot {
        Robot::of(self.model.clone())
    }

    /// The title.
    #[wasm_bindgen(getter)]
    pub fn title(&self) -> String {
        self.exercise.title.clone()
    }

    /// How many items.
    #[wasm_bindgen(getter, js_name = itemCount)]
    pub fn item_count(&self) -> usize {
        self.exercise.items.len()
    }

    /// What item `index` (from 0) asks, in words: its prompt, or `³₄T, symbolically`.
    #[wasm_bindgen(js_name = itemTitle)]
    pub fn item_title(&self, index: JsValue) -> Result<String, Error> {
        let k = self.index(&index)?;
        Ok(self.exercise.item_title(k, &self.model))
    }

    /// Checks the answer to item `index` (from 0) as `arm.check` does, at the
    /// exercise's state for an item at its state. `robot` must be the
    /// exercise's arm (`exercise.robot()`); `options` (units, theta, symbols, the
    /// units of dynamics) are laid over the exercise's own, field by field. A
    /// graded exercise's report never holds the kit's values (`expected` is
    /// null): they are the answers; a practice one's (`graded: false`) does.
    #[wasm_bindgen(unchecked_return_type = "CheckReport")]
    pub fn check(
        &self,
        robot: &Robot,
        index: JsValue,
        #[wasm_bindgen(
            unchecked_param_type = "string | (string | number)[] | (string | number)[][]"
        )]
        answer: JsValue,
        #[wasm_bindgen(param_description = "CheckOptions: { units?, theta?, symbols? }")]
        options: Option<JsValue>,
        #[wasm_bindgen(
            param_description = "the student's ID: an item at the state is checked at their variant"
        )]
        student_id: Option<String>,
    ) -> Result<JsValue, Error> {
        if robot.model != self.model {
            return Err(fail(
                "robot: not this exercise's arm (make it with exercise.robot())",
            ));
        }
        let k = self.index(&index)?;
        let answer = answer_argument(&answer)?;
        // The student's options over the exercise's, field by field.
        let options = match options {
            Some(v) if !v.is_undefined() && !v.is_null() => {
                let own = json_of(&v, "options", "an object { units, theta, symbols }")?;
                Some(
                    self.exercise
                        .options_with(&own, &self.model)
                        .map_err(fail)?,
                )
            }
            _ => None,
        };
        let report = self
            .exercise
            .check_for(
                &self.model,
                &mut robot.scratch().data,
                k,
                &answer,
                options.as_ref(),
                student_id.as_deref().unwrap_or(""),
            )
            .map_err(fail)?;
        to_js_with_nulls(&report)
    }

    /// The verification code of each item's outcome (`"right"`, `"open"` or
    /// `"revealed"`; `true` and `false` are right and open) for a student's name.
    pub fn code(
        &self,
        #[wasm_bindgen(unchecked_param_type = "(\"right\" | \"open\" | \"revealed\" | boolean)[]")]
        outcome: JsValue,
        student: Option<String>,
    ) -> Result<String, Error> {
        let outcome = self.outcome(&outcome)?;
        self.exercise
            .code(&outcome, student.as_deref().unwrap_or(""))
            .map_err(fail)
    }

    /// Each item's outcome a code stands for (`"right"`, `"open"`,
    /// `"revealed"`), or `null` if it is no code of this exercise and name.
    /// See the README on what a code does and does not prove.
    #[wasm_bindgen(unchecked_return_type = "(\"right\" | \"open\" | \"revealed\")[] | null")]
    pub fn verify(&self, code: &str, student: Option<String>) -> Result<JsValue, Error> {
        let found = self
            .exercise
            .verify(code, student.as_deref().unwrap_or(""))
            .map(|o| o.iter().map(|x| x.name()).collect::<Vec<_>>());
        to_js_with_nulls(&found)
    }

    /// The summary a student copies: each item's outcome, and the code.
    pub fn summary(
        &self,
        #[wasm_bindgen(unchecked_param_type = "(\"right\" | \"open\" | \"revealed\" | boolean)[]")]
        outcome: JsValue,
        student: Option<String>,
    ) -> Result<String, Error> {
        let outcome = self.outcome(&outcome)?;
        self.exercise
            .summary(&self.model, &outcome, student.as_deref().unwrap_or(""))
            .map_err(fail)
    }

    /// Whether each student has their own state (the exercise has `variants`).
    #[wasm_bindgen(getter, js_name = hasVariants)]
    pub fn has_variants(&self) -> bool {
        self.exercise.variants.is_some()
    }

    /// Student `id`'s state `{ q, qd, qdd }` (SI): their variant, or the
    /// exercise's own state for an exercise without variants; `null` if the
    /// exercise has no state.
    #[wasm_bindgen(unchecked_return_type = "{ q: number[]; qd: number[]; qdd: number[] } | null")]
    pub fn variant(&self, id: &str) -> Result<JsValue, Error> {
        let state = self
            .exercise
            .state_for(&self.model, id)
            .map(|s| crate::check::state_json(&s));
        to_js_with_nulls(&state)
    }

    /// Student `id`'s target for item `k` (0-based), if it is an
    /// inverse-kinematics item: `{ mode, position (m), rpy (rad), axis }` (the
    /// tool's z axis), drawn from their ID (the item's own for an empty ID or an
    /// exercise without `targetJoints`); `null` for another item.
    #[wasm_bindgen(
        unchecked_return_type = "{ mode: string; position: number[]; rpy: number[]; axis: number[] } | null"
    )]
    pub fn target(&self, k: usize, id: &str) -> Result<JsValue, Error> {
        let quantity = self
            .exercise
            .quantity_for(&self.model, k, id)
            .map_err(fail)?;
        let target = match quantity {
            crate::check::quantity::Quantity::Ik(t) => Some(serde_json::json!({
                "mode": t.mode.name(),
                "position": t.position.to_array(),
                "rpy": crate::transforms::roll_pitch_yaw(&t.rotation).to_array(),
                "axis": t.rotation.z_axis.to_array(),
            })),
            _ => None,
        };
        to_js_with_nulls(&target)
    }

    /// A hand-in (an object to save as JSON): the exercise, the student, the
    /// time, and per item the answer as typed, how it is read and its outcome.
    #[wasm_bindgen(js_name = handIn, unchecked_return_type = "object")]
    pub fn hand_in(
        &self,
        student: &str,
        id: &str,
        time: &str,
        #[wasm_bindgen(
            unchecked_param_type = "{ answer: string; units?: string; theta?: string; symbols?: string; outcome: \"right\" | \"open\" | \"revealed\" }[]"
        )]
        items: JsValue,
    ) -> Result<JsValue, Error> {
        let n = self.exercise.items.len();
        let list = json_of(
            &items,
            "items",
            "an array of { answer, outcome, ... }, one per item",
        )?;
        let items = hand_in::read_items(&list, "items").map_err(fail)?;
        if items.len() != n {
            return Err(fail(format!(
                "items: {} entries but the exercise has {n} items",
                items.len()
            )));
        }
        let h = self
            .exercise
            .hand_in(student, id, time, items)
            .map_err(fail)?;
        js_sys::JSON::parse(&h.to_json().to_string())
            .map_err(|_| fail("internal error: the hand-in's JSON did not parse"))
    }

    /// Re-grades hand-ins (objects, or their JSON text) of this exercise:
    /// `{ rows, csv }`, a row per hand-in (`student, id, time, marks, notes,
    /// score, flags, problem`; each mark "right", "wrong", "blank" or
    /// "revealed"; `problem` says why a hand-in could not be graded, and the
    /// others still are) and the gradebook as CSV.
    #[wasm_bindgen(unchecked_return_type = "{ rows: object[]; csv: string }")]
    pub fn grade(
        &self,
        robot: &Robot,
        #[wasm_bindgen(unchecked_param_type = "(string | object)[]")] hand_ins: JsValue,
    ) -> Result<JsValue, Error> {
        if robot.model != self.model {
            return Err(fail(
                "robot: not this exercise's arm (make it with exercise.robot())",
            ));
        }
        let list = json_of(&hand_ins, "handIns", "an array of hand-ins")?;
        let serde_json::Value::Array(list) = list else {
            return Err(fail("handIns: expected an array of hand-ins"));
        };
        // Each hand-in read on its own: one that is not one gets a row saying why.
        let read: Vec<Result<HandIn, String>> = list
            .iter()
            .enumerate()
            .map(|(k, v)| {
                let place = format!("handIns[{k}]");
                let v = match v {
                    serde_json::Value::String(text) => serde_json::from_str(text)
                        .map_err(|e| format!("{place}: not JSON ({e})"))?,
                    other => other.clone(),
                };
                HandIn::read(&v, &place)
            })
            .collect();
        let rows = self
            .exercise
            .grade(&self.model, &mut robot.scratch().data, &read);
        let csv = hand_in::gradebook_csv(&self.exercise, &self.model, &rows);
        to_js_with_nulls(&serde_json::json!({ "rows": rows, "csv": csv }))
    }

    /// A roster (CSV text, a line `name,id` per student) with each student's
    /// variant: `[{ name, id, state: { q, qd, qdd } }]`.
    #[wasm_bindgen(unchecked_return_type = "{ name: string; id: string; state: object | null }[]")]
    pub fn roster(&self, csv: &str) -> Result<JsValue, Error> {
        let rows = hand_in::read_roster(csv).map_err(fail)?;
        let out: Vec<serde_json::Value> = rows
            .iter()
            .map(|(name, id)| {
                let state = self
                    .exercise
                    .state_for(&self.model, id)
                    .map(|s| crate::check::state_json(&s));
                serde_json::json!({ "name": name, "id": id, "state": state })
            })
            .collect();
        to_js_with_nulls(&out)
    }

    /// Rows as CSV text (RFC 4180, quoted where needed): what the page
    /// downloads (the personal links, the gradebook).
    #[wasm_bindgen(js_name = toCsv)]
    pub fn to_csv(
        #[wasm_bindgen(unchecked_param_type = "string[][]")] rows: JsValue,
    ) -> Result<String, Error> {
        let json = json_of(&rows, "rows", "an array of rows, each an array of strings")?;
        let rows: Vec<Vec<String>> = serde_json::from_value(json)
            .map_err(|_| fail("rows: expected an array of rows, each an array of strings"))?;
        Ok(hand_in::csv(&rows))
    }
}
