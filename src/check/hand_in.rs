//! Hand-ins the instructor re-grades: what a student hands in (every typed
//! answer, checked or not, and which items they revealed), re-checked on the
//! instructor's page by the same checker at the student's own variant, into a
//! gradebook.
//!
//! A static page holds no secret, so a student's page cannot certify a mark:
//! a verification code can be forged by anyone who reads the kit's source.
//! The hand-in carries the answers themselves, and grading checks them again,
//! so what counts is what the student typed. Grading also flags what a page
//! alone cannot stop: a code that does not match the outcomes handed in, an
//! item claimed right that does not check right, two hand-ins with the same
//! wrong answer, and an answer that is wrong for the student's own variant but
//! right for another student's (copied numbers).
//!
//! ```text
//! { "handIn": 1, "exercise": "v1.eyJ...", "student": "Ana Li", "id": "s1234",
//!   "time": "2026-12-25T10:00:00Z", "code": "57G9-N6BE-A2",
//!   "items": [ { "answer": "c1, -s1, 0, 0; ...", "units": "mm", "theta": "joint",
//!                "torque": "N m", "force": "N", "outcome": "right" }, ... ] }
//! ```

use serde::Serialize;
use serde_json::{json, Map, Value};

use super::dynamics_units::DynamicsUnits;
use super::exercise::{Exercise, Outcome};
use super::fields::{describe, Object};
use super::quantity::Quantity;
use super::variant::normalise_id;
use super::{Answer, Status};
use crate::model::Model;
use crate::Data;

/// The hand-in format this module writes.
pub const FORMAT: u64 = 1;

/// One item as handed in.
#[derive(Clone, Debug, PartialEq)]
pub struct Answered {
    /// The answer as typed ("" if none).
    pub answer: String,
    /// How it is read: `{ units, theta, symbols, torque, force }` as the student chose them
    /// (the exercise's own where absent).
    pub options: Value,
    /// Right, open or revealed, as the student's page had it.
    pub outcome: Outcome,
}

/// A student's hand-in.
#[derive(Clone, Debug, PartialEq)]
pub struct HandIn {
    /// The exercise's link code (`v1.…`).
    pub exercise: String,
    /// The student's name, as typed.
    pub student: String,
    /// The student's ID (their variant's seed), "" if none.
    pub id: String,
    /// When it was handed in, as the student's browser gave it (ISO 8601).
    pub time: String,
    /// The verification code the page made for these outcomes.
    pub code: String,
    /// One per item.
    pub items: Vec<Answered>,
}

impl HandIn {
    /// Reads a hand-in's JSON (see the module docs).
    pub fn read(v: &Value, place: &str) -> Result<HandIn, String> {
        let o = Object::read(
            v,
            place,
            &[
                "handIn", "exercise", "student", "id", "time", "code", "items",
            ],
        )?;
        match o.get("handIn") {
            Some(Value::Number(n)) if n.as_u64() == Some(FORMAT) => {}
            Some(other) => {
                return Err(format!(
                    "{}: format {} is not one this kit reads (1)",
                    o.place("handIn"),
                    describe(other)
                ))
            }
            None => {
                return Err(format!(
                    "{}: missing (a hand-in starts {{ \"handIn\": 1, ... }})",
                    o.place("handIn")
                ))
            }
        }
        let text = |key: &str| -> Result<String, String> {
            Ok(o.text(key)?.unwrap_or_default().to_string())
        };
        let exercise = o
            .text("exercise")?
            .ok_or_else(|| format!("{}: missing (the exercise's link)", o.place("exercise")))?
            .to_string();
        let items = read_items(
            o.require("items", "an array of { answer, outcome, ... }")?,
            &o.place("items"),
        )?;
        Ok(HandIn {
            exercise,
            student: text("student")?,
            id: text("id")?,
            time: text("time")?,
            code: text("code")?,
            items,
        })
    }

    /// The JSON [`HandIn::read`] reads.
    #[must_use]
    pub fn to_json(&self) -> Value {
        json!({
            "handIn": FORMAT,
            "exercise": self.exercise,
            "student": self.student,
            "id": self.id,
            "time": self.time,
            "code": self.code,
            "items": self.items.iter().map(|i| {
                let mut v = i.options.clone();
                v["answer"] = json!(i.answer);
                v["outcome"] = json!(i.outcome.name());
                v
            }).collect::<Vec<_>>(),
        })
    }
}

/// The items of a hand-in: `[{ answer, units?, theta?, symbols?, torque?,
/// force?, outcome? }]`, the options as `arm.check` takes them (`symbols` an
/// object).
pub fn read_items(v: &Value, place: &str) -> Result<Vec<Answered>, String> {
    let Value::Array(list) = v else {
        return Err(format!(
            "{place}: expected an array of {{ answer, outcome, ... }}, got {}",
            describe(v)
        ));
    };
    let mut items = Vec::with_capacity(list.len());
    for (k, item) in list.iter().enumerate() {
        let at = format!("{place}[{k}]");
        // The keys of an answer's options it carries: the lengths, θ, the
        // symbols, and the units of DynamicsUnits.
        let carried: Vec<&str> = ["units", "theta", "symbols"]
            .into_iter()
            .chain(DynamicsUnits::KEYS)
            .collect();
        let known: Vec<&str> = carried
            .iter()
            .copied()
            .chain(["answer", "outcome"])
            .collect();
        let i = Object::read(item, &at, &known)?;
        let mut options = Map::new();
        for &key in &carried {
            match i.get(key) {
                None | Some(Value::Null) => {}
                Some(Value::String(s)) if s.is_empty() => {}
                Some(v) => {
                    options.insert(key.to_string(), v.clone());
                }
            }
        }
        let outcome = match i.get("outcome") {
            Some(v) => Outcome::read(v, &i.place("outcome"))?,
            None => Outcome::Open,
        };
        items.push(Answered {
            answer: i.text("answer")?.unwrap_or_default().to_string(),
            options: Value::Object(options),
            outcome,
        });
    }
    Ok(items)
}

/// An item's mark on re-grading.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Mark {
    /// Checks right at the student's own variant, and was not revealed.
    Right,
    /// Does not check right (or could not be read).
    Wrong,
    /// Nothing typed.
    Blank,
    /// The student revealed it: it never counts, whatever was typed.
    Revealed,
}

/// One hand-in re-graded.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Graded {
    /// The student's name.
    pub student: String,
    /// Their ID.
    pub id: String,
    /// When they handed in.
    pub time: String,
    /// One per item.
    pub marks: Vec<Mark>,
    /// Per item, the first hint or message of an entry not right ("" if none).
    pub notes: Vec<String>,
    /// Items right.
    pub score: usize,
    /// What grading found that a mark does not say.
    pub flags: Vec<String>,
    /// Why this hand-in could not be graded ("" if it was): not a hand-in, one
    /// of another exercise, an option the checker does not know. One such
    /// hand-in never stops the others.
    pub problem: String,
}

impl Graded {
    /// The row of a hand-in that could not be graded.
    fn refused(student: &str, id: &str, time: &str, problem: String) -> Graded {
        Graded {
            student: student.to_string(),
            id: id.to_string(),
            time: time.to_string(),
            marks: Vec::new(),
            notes: Vec::new(),
            score: 0,
            flags: Vec::new(),
            problem,
        }
    }
}

impl Exercise {
    /// A hand-in of this exercise: the answers and outcomes, and the code
    /// the page gives for them.
    pub fn hand_in(
        &self,
        student: &str,
        id: &str,
        time: &str,
        items: Vec<Answered>,
    ) -> Result<HandIn, String> {
        let outcome: Vec<Outcome> = items.iter().map(|i| i.outcome).collect();
        let code = self.code(&outcome, student)?;
        // Options the checker will read at grading, checked now, with their place.
        let model = self.model()?;
        for (k, item) in items.iter().enumerate() {
            self.options_with(&item.options, &model)
                .map_err(|e| format!("items[{k}].{e}"))?;
        }
        Ok(HandIn {
            exercise: self.link(),
            student: student.trim().to_string(),
            id: id.trim().to_string(),
            time: time.to_string(),
            code,
            items,
        })
    }

    /// Re-grades `hand_ins` as read (each a hand-in, or why it could not be
    /// read): each answer checked again at its student's variant, then the
    /// flags across the class (see the module docs). A hand-in that is not
    /// one of this exercise's gets a row that says why; the others are graded.
    pub fn grade(
        &self,
        model: &Model,
        data: &mut Data,
        hand_ins: &[Result<HandIn, String>],
    ) -> Vec<Graded> {
        let link = self.link();
        let n = self.items.len();
        let mut out = Vec::with_capacity(hand_ins.len());
        let mut graded: Vec<(usize, &HandIn)> = Vec::new();
        for (h, read) in hand_ins.iter().enumerate() {
            let hand_in = match read {
                Ok(x) => x,
                Err(e) => {
                    out.push(Graded::refused("", "", "", e.clone()));
                    continue;
                }
            };
            let refuse = |problem: String| {
                Graded::refused(&hand_in.student, &hand_in.id, &hand_in.time, problem)
            };
            let problem = match Exercise::from_link(&hand_in.exercise) {
                Err(e) => Some(format!("handIns[{h}]: {e}")),
                Ok(theirs) if theirs.link() != link => Some(format!(
                    "handIns[{h}]: a hand-in of another exercise ({:?})",
                    theirs.title
                )),
                Ok(_) if hand_in.items.len() != n => Some(format!(
                    "handIns[{h}]: {} items but the exercise has {n}",
                    hand_in.items.len()
                )),
                Ok(_) => None,
            };
            if let Some(p) = problem {
                out.push(refuse(p));
                continue;
            }
            match self.grade_one(model, data, hand_in) {
                Ok(g) => {
                    graded.push((out.len(), hand_in));
                    out.push(g);
                }
                Err(e) => out.push(refuse(format!("handIns[{h}]: {e}"))),
            }
        }
        self.flag_copies(model, data, &graded, &mut out);
        out
    }

    fn grade_one(&self, model: &Model, data: &mut Data, h: &HandIn) -> Result<Graded, String> {
        let mut marks = Vec::with_capacity(h.items.len());
        let mut notes = Vec::with_capacity(h.items.len());
        let mut flags = Vec::new();
        if self.variants.is_some() && h.id.is_empty() {
            flags.push("no ID: graded at the exercise's own state".to_string());
        }
        let outcome: Vec<Outcome> = h.items.iter().map(|i| i.outcome).collect();
        if self.verify(&h.code, &h.student).as_deref() != Some(&outcome[..]) {
            flags.push(
                "the code does not stand for these outcomes (changed by hand, or another name)"
                    .to_string(),
            );
        }
        for (k, item) in h.items.iter().enumerate() {
            let (mark, note) = self.mark(model, data, k, item, &h.id)?;
            if item.outcome == Outcome::Right && mark == Mark::Wrong {
                flags.push(format!(
                    "item {}: right on the student's page, wrong on re-grading",
                    k + 1
                ));
            }
            marks.push(mark);
            notes.push(note);
        }
        Ok(Graded {
            student: h.student.clone(),
            id: h.id.clone(),
            time: h.time.clone(),
            score: marks.iter().filter(|m| **m == Mark::Right).count(),
            marks,
            notes,
            flags,
            problem: String::new(),
        })
    }

    /// Item `k`'s mark for `item` at student `id`'s variant, with its note.
    fn mark(
        &self,
        model: &Model,
        data: &mut Data,
        k: usize,
        item: &Answered,
        id: &str,
    ) -> Result<(Mark, String), String> {
        if item.outcome == Outcome::Revealed {
            return Ok((Mark::Revealed, String::new()));
        }
        if item.answer.trim().is_empty() {
            return Ok((Mark::Blank, String::new()));
        }
        let options = self
            .options_with(&item.options, model)
            .map_err(|e| format!("item {}: {e}", k + 1))?;
        let report = self.check_for(
            model,
            data,
            k,
            &Answer::Text(item.answer.clone()),
            Some(&options),
            id,
        )?;
        if report.all_right {
            return Ok((Mark::Right, String::new()));
        }
        let first = report.entries.iter().find(|e| e.status != Status::Right);
        let note = first.map_or_else(String::new, |e| {
            let what = e.hint.clone().unwrap_or_else(|| e.message.clone());
            format!("({}, {}): {what}", e.row, e.col)
        });
        Ok((Mark::Wrong, note))
    }

    /// Flags two hand-ins with the same wrong answer to an item, two with the
    /// same ID, and an answer at the state that is wrong for its student's
    /// variant but right for another student's. `hand_ins` are the graded
    /// ones, each with its row in `graded`.
    fn flag_copies(
        &self,
        model: &Model,
        data: &mut Data,
        hand_ins: &[(usize, &HandIn)],
        graded: &mut [Graded],
    ) {
        let squeeze = |s: &str| s.split_whitespace().collect::<String>();
        for &(row, h) in hand_ins {
            let id = normalise_id(&h.id);
            let same: Vec<String> = hand_ins
                .iter()
                .filter(|(r, g)| *r != row && !id.is_empty() && normalise_id(&g.id) == id)
                .map(|(_, g)| who(g))
                .collect();
            if !same.is_empty() {
                graded[row]
                    .flags
                    .push(format!("the same ID as {}", some_of(&same)));
            }
        }
        for k in 0..self.items.len() {
            let wrong: Vec<(usize, &HandIn)> = hand_ins
                .iter()
                .copied()
                .filter(|&(row, _)| graded[row].marks[k] == Mark::Wrong)
                .collect();
            for &(row, h) in &wrong {
                let same: Vec<String> = wrong
                    .iter()
                    .filter(|&&(r, g)| {
                        r != row && squeeze(&h.items[k].answer) == squeeze(&g.items[k].answer)
                    })
                    .map(|(_, g)| who(g))
                    .collect();
                if !same.is_empty() {
                    graded[row].flags.push(format!(
                        "item {}: the same wrong answer as {}",
                        k + 1,
                        some_of(&same)
                    ));
                }
            }
            // What varies per student: the state of an item at the state, the
            // target of an IK item (with `targetJoints`).
            let varies = match (&self.items[k].quantity, &self.variants) {
                (_, None) => false,
                (Quantity::Ik(_), Some(v)) => v.target_joints.iter().any(Option::is_some),
                (_, Some(v)) => !self.items[k].symbolic && v.varies_state(),
            };
            if !varies {
                continue;
            }
            for &(row, h) in &wrong {
                let own = normalise_id(&h.id);
                for &(_, other) in hand_ins {
                    let theirs = normalise_id(&other.id);
                    if theirs.is_empty() || theirs == own {
                        continue;
                    }
                    let right = self
                        .mark(model, data, k, &h.items[k], &other.id)
                        .is_ok_and(|(m, _)| m == Mark::Right);
                    if right {
                        graded[row].flags.push(format!(
                            "item {}: right for {}'s variant, not their own",
                            k + 1,
                            who(other)
                        ));
                        break;
                    }
                }
            }
        }
    }
}

/// Names as a flag lists them: the first three, then how many more.
fn some_of(names: &[String]) -> String {
    match names.len() {
        0..=3 => names.join(", "),
        n => format!("{} and {} more", names[..3].join(", "), n - 3),
    }
}

/// A student as flags name them: "Ana Li (s1234)".
fn who(h: &HandIn) -> String {
    let (name, id) = (h.student.trim(), h.id.trim());
    match (name.is_empty(), id.is_empty()) {
        (false, false) => format!("{name} ({id})"),
        (false, true) => name.to_string(),
        (true, false) => id.to_string(),
        (true, true) => "a student with no name".to_string(),
    }
}

/// The gradebook as CSV (RFC 4180): a row per student, `Student, ID, Score,
/// Out of`, each item's mark, the time handed in and the flags; columns a
/// Canvas or Moodle import maps by name.
#[must_use]
pub fn gradebook_csv(exercise: &Exercise, model: &Model, graded: &[Graded]) -> String {
    let mut rows = Vec::with_capacity(graded.len() + 1);
    let mut head = vec![
        "Student".to_string(),
        "ID".to_string(),
        "Score".to_string(),
        "Out of".to_string(),
    ];
    head.extend(
        (0..exercise.items.len()).map(|k| format!("{}. {}", k + 1, exercise.item_title(k, model))),
    );
    head.push("Handed in".to_string());
    head.push("Flags".to_string());
    rows.push(head);
    for g in graded {
        let mut row = vec![
            g.student.clone(),
            g.id.clone(),
            g.score.to_string(),
            exercise.items.len().to_string(),
        ];
        if g.problem.is_empty() {
            row.extend(g.marks.iter().map(|m| mark_name(*m).to_string()));
        } else {
            row[2] = String::new();
            row.extend(exercise.items.iter().map(|_| String::new()));
        }
        row.push(g.time.clone());
        let mut flags = g.flags.clone();
        if !g.problem.is_empty() {
            flags.insert(0, format!("not graded: {}", g.problem));
        }
        row.push(flags.join("; "));
        rows.push(row);
    }
    csv(&rows)
}

/// A mark's word in the gradebook.
#[must_use]
pub fn mark_name(m: Mark) -> &'static str {
    match m {
        Mark::Right => "right",
        Mark::Wrong => "wrong",
        Mark::Blank => "blank",
        Mark::Revealed => "revealed",
    }
}

/// Rows as CSV: a field with a comma, a quote or a line break is quoted,
/// its quotes doubled; lines end in CRLF. A field a spreadsheet would run as
/// a formula (it starts with `=`, `+`, `-`, `@`, a tab or a carriage return:
/// names and IDs come from students) starts with an apostrophe instead, as
/// OWASP advises for CSV injection.
#[must_use]
pub fn csv(rows: &[Vec<String>]) -> String {
    let field = |f: &String| {
        let f = if f.starts_with(['=', '+', '-', '@', '\t', '\r']) {
            format!("'{f}")
        } else {
            f.clone()
        };
        if f.contains([',', '"', '\n', '\r']) {
            format!("\"{}\"", f.replace('"', "\"\""))
        } else {
            f
        }
    };
    rows.iter()
        .map(|r| r.iter().map(field).collect::<Vec<_>>().join(",") + "\r\n")
        .collect()
}

/// A roster's rows from CSV text: each line a name and an ID (a first line
/// `name,id` is a heading, left out); quoted fields as [`csv`] writes them.
pub fn read_roster(text: &str) -> Result<Vec<(String, String)>, String> {
    let mut out = Vec::new();
    // A spreadsheet's export may begin with a byte-order mark.
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    for (k, line) in text.lines().enumerate() {
        if line.trim().is_empty() {
            continue;
        }
        let fields = split_csv_line(line).map_err(|e| format!("roster line {}: {e}", k + 1))?;
        let [name, id] = fields.as_slice() else {
            return Err(format!(
                "roster line {}: {} fields; a roster line is name,id",
                k + 1,
                fields.len()
            ));
        };
        let (name, id) = (name.trim().to_string(), id.trim().to_string());
        if out.is_empty() && name.eq_ignore_ascii_case("name") && id.eq_ignore_ascii_case("id") {
            continue;
        }
        if id.is_empty() {
            return Err(format!("roster line {}: {name:?} has no ID", k + 1));
        }
        out.push((name, id));
    }
    Ok(out)
}

fn split_csv_line(line: &str) -> Result<Vec<String>, String> {
    let mut fields = vec![String::new()];
    let mut quoted = false;
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        let last = fields.last_mut().expect("one field at least");
        match (c, quoted) {
            ('"', true) if chars.peek() == Some(&'"') => {
                chars.next();
                last.push('"');
            }
            ('"', true) => quoted = false,
            ('"', false) if last.trim().is_empty() => quoted = true,
            (',', false) => fields.push(String::new()),
            (c, _) => last.push(c),
        }
    }
    if quoted {
        return Err("a quote is not closed".to_string());
    }
    Ok(fields)
}
