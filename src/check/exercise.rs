//! Exercises an instructor sends as a link: the arm, the state, and what the
//! student must derive, as data.
//!
//! ```text
//! { "title": "LittleRA: the wrist",
//!   "arm": "littlera",                       // a preset's name, or a model's JSON object
//!   "state": { "q": [...], "qd": [...], "qdd": [...] },   // optional, SI
//!   "options": { "units": "mm" },            // how answers are read (as arm.check's)
//!   "variants": { "q": [[-0.5, 0.5], null, ...] },   // optional: each student's own state
//!                                            // (super::variant), drawn from their ID
//!   "items": [
//!     { "quantity": { "kind": "link-transform", "joint": 4 }, "symbolic": true,
//!       "prompt": "Derive ³₄T" },
//!     { "quantity": { "kind": "tau" } },                  // at the exercise's state
//!     { "quantity": { "kind": "rne", "step": 7 } },
//!     { "quantity": { "kind": "ik", "target": { "mode": "position", "position": [0.2, 0, 0.1] } } }
//!   ] }
//! ```
//!
//! An item is checked at random states when `symbolic` (the default for an
//! exercise without a state), at the exercise's state otherwise.
//!
//! **The link** is `v1.` and the description's compact JSON in URL-safe
//! base64. It carries what is asked, never the answers: the student's page
//! computes those from the arm, as the kit always does. Base64 only keeps the
//! items from being read at a glance; it hides nothing from a student who
//! decodes it, and there is nothing to hide, since the answers are not in it.
//!
//! **A graded exercise's check never gives the kit's value** ([`Exercise::check`]
//! withholds it): at the exercise's state the value is the answer, and one wrong
//! try would print it. The verdict per entry, the hints and the state checked
//! stay. Every exercise is graded unless its description says `"graded": false`
//! (practice, where a wrong try shows the kit's value beside the student's; a
//! revealed item is recorded as revealed all the same).
//!
//! **The verification code** (`K7Q2-9XMD-4B`) is 40 bits of an FNV-1a hash of
//! the exercise's link, the student's name as typed and each item's
//! [`Outcome`] (right, revealed or open), then the outcomes themselves (three
//! items a character). The instructor's page, given the same link and name,
//! reads which items the code stands for and checks the hash. A revealed item
//! stays revealed: checking it afterwards never makes it right. What it does **not** prove: a static
//! page holds no secret, so anyone who reads the kit's source can make a code
//! for any claim. It catches a summary edited by hand, a code from another
//! exercise or made for another name, and typing slips; for proof, ask for the
//! answers themselves and check them with the same link.

use base64::engine::general_purpose::URL_SAFE_NO_PAD;
use base64::Engine;
use fnv::FnvHasher;
use serde_json::{json, Value};
use std::hash::Hasher;

use super::fields::{describe, Object};
use super::variant::Variants;
use super::{check, read_state, state_json, Answer, CheckOptions, JointState, Quantity, Report};
use crate::model::presets::{preset, preset_json};
use crate::model::Model;
use crate::Data;

/// The most items an exercise has (a code stands for one of 2^16 outcomes).
pub const MAX_ITEMS: usize = 16;

/// Where the arm comes from.
#[derive(Clone, Debug, PartialEq)]
pub enum Arm {
    /// A preset, by name.
    Preset(String),
    /// A model of the instructor's own.
    Custom(Box<Model>),
}

/// One thing the student must give.
#[derive(Clone, Debug, PartialEq)]
pub struct Item {
    /// What.
    pub quantity: Quantity,
    /// Checked at random states (a formula) rather than at the exercise's state.
    pub symbolic: bool,
    /// The instructor's wording, if any.
    pub prompt: String,
}

/// An exercise.
#[derive(Clone, Debug, PartialEq)]
pub struct Exercise {
    /// Its title.
    pub title: String,
    /// The arm.
    pub arm: Arm,
    /// The state items not `symbolic` are checked at (SI).
    pub state: Option<JointState>,
    /// How answers are read (units, θ, symbols).
    pub options: CheckOptions,
    /// The ranges each student's own state is drawn from, if the exercise has
    /// per-student variants.
    pub variants: Option<Variants>,
    /// What is asked.
    pub items: Vec<Item>,
    /// Whether it is assessed: a check never gives the kit's value (`true`, the
    /// default); `false` for practice, where a wrong try shows it.
    pub graded: bool,
}

/// Where a student stands on one item.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Outcome {
    /// Not yet checked right, not revealed.
    Open,
    /// Checked right before it was revealed.
    Right,
    /// Its value was shown; it never counts as right.
    Revealed,
}

impl Outcome {
    /// Every outcome, in the order of their digits in a code.
    pub const ALL: [Outcome; 3] = [Outcome::Open, Outcome::Right, Outcome::Revealed];

    /// The outcome's name in JSON and the page: `open`, `right`, `revealed`.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Outcome::Open => "open",
            Outcome::Right => "right",
            Outcome::Revealed => "revealed",
        }
    }

    /// An outcome from JSON: its name, or `true` (right) and `false` (open),
    /// as the kit took them before revealing was recorded.
    pub fn read(v: &Value, place: &str) -> Result<Outcome, String> {
        match v {
            Value::Bool(true) => Ok(Outcome::Right),
            Value::Bool(false) => Ok(Outcome::Open),
            Value::String(s) => Outcome::ALL
                .into_iter()
                .find(|o| o.name() == s)
                .ok_or_else(|| {
                    format!("{place}: unknown outcome {s:?} (expected \"right\", \"open\" or \"revealed\")")
                }),
            other => Err(format!(
                "{place}: expected \"right\", \"open\" or \"revealed\", got {}",
                describe(other)
            )),
        }
    }

    fn digit(self) -> usize {
        match self {
            Outcome::Open => 0,
            Outcome::Right => 1,
            Outcome::Revealed => 2,
        }
    }
}

/// The prefix of the link's current format.
const LINK_PREFIX: &str = "v1.";

impl Exercise {
    /// Reads an exercise's JSON description (see the module docs).
    pub fn read(v: &Value) -> Result<Exercise, String> {
        let place = "exercise";
        let o = Object::read(
            v,
            place,
            &[
                "title", "arm", "state", "options", "variants", "items", "graded",
            ],
        )?;
        let graded = match o.get("graded") {
            None => true,
            Some(Value::Bool(b)) => *b,
            Some(other) => {
                return Err(format!(
                    "{}: expected true or false, got {}",
                    o.place("graded"),
                    describe(other)
                ))
            }
        };
        let title = o.text("title")?.unwrap_or_default().to_string();
        let arm = match o.require("arm", "a preset's name or a model's JSON")? {
            Value::String(name) => {
                preset_json(name).ok_or_else(|| {
                    format!(
                        "{}: unknown preset {name:?} (known: {})",
                        o.place("arm"),
                        crate::model::presets::PRESETS.join(", ")
                    )
                })?;
                Arm::Preset(name.clone())
            }
            m @ Value::Object(_) => Arm::Custom(Box::new(
                Model::from_json(&m.to_string()).map_err(|e| format!("{}: {e}", o.place("arm")))?,
            )),
            other => {
                return Err(format!(
                    "{}: expected a preset's name or a model's JSON object, got {}",
                    o.place("arm"),
                    describe(other)
                ))
            }
        };
        let model = arm_model(&arm)?;
        let state = o
            .get("state")
            .map(|s| read_state(s, &o.place("state"), &model))
            .transpose()?;
        let options = match o.get("options") {
            Some(v) => CheckOptions::read(v, &o.place("options"), &model)?,
            None => CheckOptions::default(),
        };
        let variants = match o.get("variants") {
            Some(v) => {
                let variants = Variants::read(v, &o.place("variants"), &model)?;
                if variants.varies_state() && state.is_none() {
                    return Err(format!(
                        "{}: variants of q, qd and qdd are drawn around the exercise's state, but the exercise has none (add state)",
                        o.place("variants")
                    ));
                }
                Some(variants)
            }
            None => None,
        };
        let Some(Value::Array(list)) = o.get("items") else {
            return Err(format!(
                "{}: missing (an array of items {{ quantity, symbolic?, prompt? }})",
                o.place("items")
            ));
        };
        if list.is_empty() || list.len() > MAX_ITEMS {
            return Err(format!(
                "{}: {} items; an exercise has 1 to {MAX_ITEMS}",
                o.place("items"),
                list.len()
            ));
        }
        let mut items = Vec::with_capacity(list.len());
        for (k, item) in list.iter().enumerate() {
            let at = format!("{}[{k}]", o.place("items"));
            let i = Object::read(item, &at, &["quantity", "symbolic", "prompt"])?;
            let quantity = Quantity::read(
                i.require("quantity", "what to derive")?,
                &i.place("quantity"),
                &model,
            )?;
            let symbolic = match i.get("symbolic") {
                None => state.is_none(),
                Some(Value::Bool(b)) => *b,
                Some(other) => {
                    return Err(format!(
                        "{}: expected true or false, got {}",
                        i.place("symbolic"),
                        describe(other)
                    ))
                }
            };
            let needs_state = !symbolic && !matches!(quantity, Quantity::Ik(_));
            if needs_state && state.is_none() {
                return Err(format!(
                    "{at}: checked at the exercise's state, but the exercise has none (add state, or symbolic: true)"
                ));
            }
            items.push(Item {
                quantity,
                symbolic,
                prompt: i.text("prompt")?.unwrap_or_default().to_string(),
            });
        }
        Ok(Exercise {
            title,
            arm,
            state,
            options,
            variants,
            items,
            graded,
        })
    }

    /// The JSON description, as [`Exercise::read`] reads it.
    #[must_use]
    pub fn to_json(&self) -> Value {
        let mut v = json!({
            "title": self.title,
            "arm": match &self.arm {
                Arm::Preset(name) => json!(name),
                Arm::Custom(m) => serde_json::from_str::<Value>(&m.to_json()).unwrap_or(Value::Null),
            },
            "items": self.items.iter().map(|i| {
                let mut item = json!({ "quantity": i.quantity.to_json(), "symbolic": i.symbolic });
                if !i.prompt.is_empty() {
                    item["prompt"] = json!(i.prompt);
                }
                item
            }).collect::<Vec<_>>(),
        });
        if let Some(s) = &self.state {
            v["state"] = state_json(s);
        }
        let options = self.options.to_json();
        if options.as_object().is_some_and(|o| !o.is_empty()) {
            v["options"] = options;
        }
        if let Some(variants) = &self.variants {
            v["variants"] = variants.to_json();
        }
        if !self.graded {
            v["graded"] = json!(false);
        }
        v
    }

    /// The arm's model.
    pub fn model(&self) -> Result<Model, String> {
        arm_model(&self.arm)
    }

    /// The link's code: `v1.` and the compact JSON in URL-safe base64.
    #[must_use]
    pub fn link(&self) -> String {
        let text = self.to_json().to_string();
        format!("{LINK_PREFIX}{}", URL_SAFE_NO_PAD.encode(text.as_bytes()))
    }

    /// The exercise of a link: the code alone, or a whole address with
    /// `#exercise=...` or `?exercise=...` in it.
    pub fn from_link(link: &str) -> Result<Exercise, String> {
        let link = link.trim();
        let code = match link.find("exercise=") {
            Some(k) => {
                let rest = &link[k + "exercise=".len()..];
                rest.split(['&', '#']).next().unwrap_or_default()
            }
            None => link,
        };
        let Some(body) = code.strip_prefix(LINK_PREFIX) else {
            return Err("exercise link: not an exercise code (it starts with v1.)".to_string());
        };
        let bytes = URL_SAFE_NO_PAD
            .decode(body.trim_end_matches('='))
            .map_err(|e| format!("exercise link: damaged ({e})"))?;
        let text = String::from_utf8(bytes)
            .map_err(|_| "exercise link: damaged (not UTF-8)".to_string())?;
        let v: Value =
            serde_json::from_str(&text).map_err(|e| format!("exercise link: damaged ({e})"))?;
        Exercise::read(&v)
    }

    /// What item `k` asks, in words: its prompt, or `³₄T, symbolically`.
    pub fn item_title(&self, k: usize, model: &Model) -> String {
        let item = &self.items[k];
        if !item.prompt.is_empty() {
            return item.prompt.clone();
        }
        let how = match (&item.quantity, item.symbolic) {
            (Quantity::Ik(_), _) => "",
            (_, true) => ", symbolically",
            (_, false) => ", at the exercise's state",
        };
        format!("{}{how}", item.quantity.title(model))
    }

    /// The exercise's options with a student's own laid over them, field by
    /// field (JSON `{ units, theta, symbols, ... }`, as `arm.check` takes).
    pub fn options_with(&self, student: &Value, model: &Model) -> Result<CheckOptions, String> {
        let mut merged = self.options.to_json();
        match (&mut merged, student) {
            (_, Value::Null) => {}
            (Value::Object(base), Value::Object(own)) => {
                for (key, value) in own {
                    base.insert(key.clone(), value.clone());
                }
            }
            (_, other) => {
                return Err(format!(
                    "options: expected an object {{ units, theta, symbols, ... }}, got {}",
                    describe(other)
                ))
            }
        }
        CheckOptions::read(&merged, "options", model)
    }

    /// The state student `id` works at: their variant, drawn from the ranges
    /// (see [`super::variant`]), or the exercise's own state (for an exercise
    /// without variants, or an empty ID).
    #[must_use]
    pub fn state_for(&self, model: &Model, id: &str) -> Option<JointState> {
        let base = self.state.as_ref()?;
        match &self.variants {
            Some(v) if !id.trim().is_empty() => Some(v.draw(model, base, &self.link(), id)),
            _ => Some(base.clone()),
        }
    }

    /// Checks the answer to item `k` (0-based) on `model` (the exercise's arm).
    /// `options` are how to read it (the exercise's own if `None`; see
    /// [`Exercise::options_with`]); the state is the exercise's for an item at
    /// its state, whatever `options` say.
    pub fn check(
        &self,
        model: &Model,
        data: &mut Data,
        k: usize,
        answer: &Answer,
        options: Option<&CheckOptions>,
    ) -> Result<Report, String> {
        self.check_for(model, data, k, answer, options, "")
    }

    /// [`Exercise::check`] for student `id`: an item at the state is checked
    /// at their variant's state ([`Exercise::state_for`]).
    pub fn check_for(
        &self,
        model: &Model,
        data: &mut Data,
        k: usize,
        answer: &Answer,
        options: Option<&CheckOptions>,
        id: &str,
    ) -> Result<Report, String> {
        let item = self.items.get(k).ok_or_else(|| {
            format!(
                "item: expected a number from 0 to {}, got {k}",
                self.items.len() - 1
            )
        })?;
        let mut options = options.cloned().unwrap_or_else(|| self.options.clone());
        options.state = if item.symbolic {
            None
        } else {
            self.state_for(model, id)
        };
        // The kit's value is the answer: never in a graded exercise's report.
        options.withhold = self.graded;
        let quantity = self.quantity_for(model, k, id)?;
        check(model, data, &quantity, answer, &options)
    }

    /// What item `k` (0-based) asks of student `id`: its quantity, with an
    /// inverse-kinematics target moved by their variant's offset
    /// ([`Variants::draw_target`]; the item's own for an empty ID).
    pub fn quantity_for(&self, model: &Model, k: usize, id: &str) -> Result<Quantity, String> {
        let item = self.items.get(k).ok_or_else(|| {
            format!(
                "item: expected a number from 0 to {}, got {k}",
                self.items.len() - 1
            )
        })?;
        Ok(match (&item.quantity, &self.variants) {
            (Quantity::Ik(target), Some(v)) if !id.trim().is_empty() => {
                Quantity::Ik(v.draw_target(model, target, &self.link(), id, k))
            }
            (q, _) => q.clone(),
        })
    }

    /// The verification code of each item's outcome, for the student named
    /// `student` (as typed; case and spaces do not count): `XXXX-XXXX-YY`, the
    /// hash, then the outcomes, three items a character.
    pub fn code(&self, outcome: &[Outcome], student: &str) -> Result<String, String> {
        self.fits(outcome)?;
        let mut h = FnvHasher::with_key(self.code_prefix(CODE_V2, student));
        for o in outcome {
            h.write(&[b"orv"[o.digit()]]);
        }
        let tail: String = outcome
            .chunks(3)
            .map(|c| {
                let v = c.iter().rev().fold(0, |v, o| v * 3 + o.digit());
                ALPHABET[v] as char
            })
            .collect();
        Ok(format!("{}-{tail}", format_code(h.finish())))
    }

    /// Each item's outcome that a code stands for, or `None` if it is no code
    /// of this exercise and student. A code of the earlier form (`XXXX-XXXX`,
    /// which said only right or not) still verifies, as right or open.
    #[must_use]
    pub fn verify(&self, code: &str, student: &str) -> Option<Vec<Outcome>> {
        let chars = normalise_code(code)?;
        let n = self.items.len();
        if chars.len() == 8 {
            return self.verify_v1(&chars, student);
        }
        if chars.len() != 8 + n.div_ceil(3) {
            return None;
        }
        let mut outcome = Vec::with_capacity(n);
        for (k, c) in chars[8..].iter().enumerate() {
            let mut v = ALPHABET.iter().position(|a| *a as char == *c)?;
            for _ in 0..3 {
                if outcome.len() < n {
                    outcome.push(Outcome::ALL[v % 3]);
                } else if v % 3 != 0 {
                    return None;
                }
                v /= 3;
            }
            if v != 0 || k * 3 >= n {
                return None;
            }
        }
        let want = self.code(&outcome, student).ok()?;
        (normalise_code(&want)? == chars).then_some(outcome)
    }

    /// [`Exercise::verify`] of a code of the first form: a hash of the right
    /// items alone, found among the 2^n outcomes.
    fn verify_v1(&self, chars: &[char], student: &str) -> Option<Vec<Outcome>> {
        let want: String = chars.iter().collect();
        let prefix = self.code_prefix(CODE_V1, student);
        let n = self.items.len();
        (0..1u32 << n).find_map(|bits| {
            let mut h = FnvHasher::with_key(prefix);
            for k in 0..n {
                h.write(if bits & (1 << k) != 0 { b"1" } else { b"0" });
            }
            (format_code(h.finish()).replace('-', "") == want).then(|| {
                (0..n)
                    .map(|k| {
                        if bits & (1 << k) != 0 {
                            Outcome::Right
                        } else {
                            Outcome::Open
                        }
                    })
                    .collect()
            })
        })
    }

    /// A summary the student copies: the title, each item's outcome, the code.
    pub fn summary(
        &self,
        model: &Model,
        outcome: &[Outcome],
        student: &str,
    ) -> Result<String, String> {
        let code = self.code(outcome, student)?;
        let mut s = String::new();
        let title = if self.title.is_empty() {
            "Exercise"
        } else {
            &self.title
        };
        s.push_str(title);
        if !student.trim().is_empty() {
            s.push_str(&format!(" — {}", student.trim()));
        }
        s.push('\n');
        for (k, o) in outcome.iter().enumerate() {
            let mark = match o {
                Outcome::Right => "right",
                Outcome::Open => "not yet",
                Outcome::Revealed => "revealed (does not count)",
            };
            s.push_str(&format!(
                "{}. {}: {mark}\n",
                k + 1,
                self.item_title(k, model)
            ));
        }
        let count = |o: Outcome| outcome.iter().filter(|x| **x == o).count();
        let revealed = count(Outcome::Revealed);
        let revealed = if revealed > 0 {
            format!(", {revealed} revealed")
        } else {
            String::new()
        };
        s.push_str(&format!(
            "{} of {} right{revealed}. Code: {code}\n",
            count(Outcome::Right),
            outcome.len()
        ));
        Ok(s)
    }

    /// One outcome per item, or an error naming the counts.
    fn fits(&self, outcome: &[Outcome]) -> Result<(), String> {
        if outcome.len() == self.items.len() {
            Ok(())
        } else {
            Err(format!(
                "outcome: {} entries but the exercise has {} items",
                outcome.len(),
                self.items.len()
            ))
        }
    }

    /// The hash state after everything but the outcome (FNV's state is its
    /// value, so every guess `verify` makes resumes from it).
    fn code_prefix(&self, version: &[u8], student: &str) -> u64 {
        let mut h = FnvHasher::default();
        h.write(version);
        h.write(self.link().as_bytes());
        h.write(b"\0");
        let name = student
            .split_whitespace()
            .collect::<Vec<_>>()
            .join(" ")
            .to_lowercase();
        h.write(name.as_bytes());
        h.write(b"\0");
        h.finish()
    }
}

/// The hash's first words: the code's form. The first form hashed right or
/// not; the second each item's [`Outcome`].
const CODE_V1: &[u8] = b"littlera-exercise-code/1\0";
const CODE_V2: &[u8] = b"littlera-exercise-code/2\0";

/// Crockford's base32: no I, L, O or U, so a code is read aloud without doubt.
const ALPHABET: &[u8; 32] = b"0123456789ABCDEFGHJKMNPQRSTVWXYZ";

/// 40 bits as `XXXX-XXXX`.
fn format_code(hash: u64) -> String {
    // Fold the high half in: FNV's low bits alone mix less well.
    let bits = (hash ^ (hash >> 29)) & ((1 << 40) - 1);
    let chars: Vec<char> = (0..8)
        .map(|k| ALPHABET[((bits >> (35 - 5 * k)) & 31) as usize] as char)
        .collect();
    format!(
        "{}-{}",
        chars[..4].iter().collect::<String>(),
        chars[4..].iter().collect::<String>()
    )
}

/// A code as typed, its characters in the canonical form (`k7q2 9xmd-4b` is
/// `K7Q29XMD4B`; O reads as 0, I and L as 1), or `None` if it cannot be one.
fn normalise_code(code: &str) -> Option<Vec<char>> {
    let chars: Vec<char> = code
        .chars()
        .filter(|c| !c.is_whitespace() && *c != '-')
        .map(|c| match c.to_ascii_uppercase() {
            'O' => '0',
            'I' | 'L' => '1',
            c => c,
        })
        .collect();
    let valid = chars.len() >= 8
        && chars
            .iter()
            .all(|c| c.is_ascii() && ALPHABET.contains(&(*c as u8)));
    valid.then_some(chars)
}

fn arm_model(arm: &Arm) -> Result<Model, String> {
    match arm {
        Arm::Preset(name) => preset(name).map_err(|e| format!("exercise.arm: {e}")),
        Arm::Custom(m) => Ok((**m).clone()),
    }
}
