//! Checking a student's hand derivation entry by entry.
//!
//! A student types a matrix or a vector the way they derived it, as LaTeX
//! (`\begin{pmatrix} c\theta_1 & -s\theta_1 & ... \end{pmatrix}`), rows of plain
//! text or a JSON array, with names such as `q1`, `θ1`, `s23`, `qd1`, `a2`, `m2`
//! and `g`. The checker reads each entry ([`grammar`], [`names`]), evaluates it
//! at many random states within the joint limits, with the constants it names
//! moved a little ([`states`], [`eval`]), and compares it with the kit's value
//! of the same quantity there ([`quantity`]). Each entry is then right, wrong
//! (with one state where it differs, the right value and the typed one) or
//! unparsed (with where reading stopped and what was expected), and a wrong one
//! gets a hint where the mistake is a known one ([`hints`]): a sign flip, sine
//! and cosine swapped, the other length unit, the offset not applied, a
//! transposed rotation, a term of a Newton-Euler step left out.
//!
//! ```
//! use littlera::check::{check, Answer, CheckOptions, Quantity, Status, Units};
//! use littlera::model::presets::littlera;
//! use littlera::Data;
//!
//! let arm = littlera();
//! let mut data = Data::new(&arm);
//! // The LittleRA document's ^3_4T, as its author typed it (mm).
//! let typed = r"\begin{pmatrix} s\theta_4 & c\theta_4 & 0 & 95 \\ c\theta_4 & -s\theta_4 & 0 & 0 \\
//!               0 & 0 & 1 & 0 \\ 0 & 0 & 0 & 1 \end{pmatrix}";
//! let quantity = Quantity::LinkTransform { joint: 4, part: Default::default() };
//! let options = CheckOptions { units: Units::Millimetre, ..Default::default() };
//! let report = check(&arm, &mut data, &quantity, &Answer::Text(typed.into()), &options).unwrap();
//! let wrong: Vec<(usize, usize)> = report.entries.iter()
//!     .filter(|e| e.status != Status::Right).map(|e| (e.row, e.col)).collect();
//! assert_eq!(wrong, [(3, 3)]);   // RotX(-180) makes it -1
//! ```
//!
//! Everything here runs natively and in the browser (`arm.check(...)` in the
//! JavaScript API); [`exercise`] describes exercises an instructor sends as a link.

pub mod answer;
pub mod dynamics_units;
pub mod eval;
pub mod exercise;
pub mod fields;
pub mod grammar;
pub mod hand_in;
pub mod hints;
pub mod ik_branches;
pub mod names;
pub mod quantity;
pub mod report;
pub mod states;
pub mod variant;

use std::collections::BTreeMap;

use serde_json::{json, Value};

pub use answer::Answer;
pub use names::Reading;
pub use quantity::Quantity;
pub use report::{At, Entry, Position, Report, Status};
pub use states::{JointState, Units};

use answer::Cell;
use dynamics_units::{DynamicsUnits, Kind};
use eval::{Env, Formula, Param};
use fields::Object;
use hints::{Context, Hint, Suspect};
use names::{Symbols, Vocabulary};
use quantity::{Matrix, Part};
use report::{short, wrong_message};
use states::Sample;

use crate::model::{JointType, Model};
use crate::Data;

/// How an answer is read and checked.
#[derive(Clone, Debug, PartialEq)]
pub struct CheckOptions {
    /// The answer's length unit.
    pub units: Units,
    /// How θ reads.
    pub theta: Reading,
    /// The student's own names: `(name, expression in the kit's names)`.
    pub symbols: Vec<(String, String)>,
    /// Check at this one state (SI) instead of random ones: for answers worked
    /// out in numbers.
    pub state: Option<JointState>,
    /// How many random states (half of them with the named constants moved).
    pub samples: usize,
    /// Seeds the random states: the same seed, the same states.
    pub seed: u64,
    /// The relative tolerance, if not the default: 1e-7 for entries of whole
    /// numbers, names and functions, 5e-3 (three significant figures) for an
    /// entry with a decimal number in it.
    pub tolerance: Option<f64>,
    /// Leave the kit's values out of the report (verdicts, hints and states
    /// stay): an exercise's check, where the value at its state is the answer.
    pub withhold: bool,
    /// The units of velocities, accelerations, forces, torques (N·m, N·mm,
    /// kg·cm) and inertias, apart from the lengths' ([`dynamics_units`]).
    pub dynamics: DynamicsUnits,
}

impl Default for CheckOptions {
    fn default() -> Self {
        CheckOptions {
            units: Units::Metre,
            theta: Reading::Joint,
            symbols: Vec::new(),
            state: None,
            samples: 16,
            seed: 1,
            tolerance: None,
            withhold: false,
            dynamics: DynamicsUnits::default(),
        }
    }
}

/// The most random states a check takes (more would freeze a page).
pub const MAX_SAMPLES: usize = 1000;

impl CheckOptions {
    /// The options of JSON `{ units, theta, symbols, state, samples, seed,
    /// tolerance }` (each optional) for `model`; `place` names them in messages.
    pub fn read(v: &Value, place: &str, model: &Model) -> Result<CheckOptions, String> {
        let mut out = CheckOptions::default();
        if v.is_null() {
            return Ok(out);
        }
        let known = [
            "units",
            "theta",
            "symbols",
            "state",
            "samples",
            "seed",
            "tolerance",
            "withhold",
            "velocity",
            "acceleration",
            "force",
            "torque",
            "inertia",
        ];
        let o = Object::read(v, place, &known)?;
        out.units = match o.text("units")? {
            None | Some("m") => Units::Metre,
            Some("mm") => Units::Millimetre,
            Some(u) => {
                return Err(format!(
                    "{}: unknown unit {u:?} (expected \"mm\" or \"m\")",
                    o.place("units")
                ))
            }
        };
        out.theta = match o.text("theta")? {
            None | Some("joint") => Reading::Joint,
            Some("dh") => Reading::Dh,
            Some(t) => {
                return Err(format!(
                    "{}: unknown reading {t:?} (expected \"joint\" or \"dh\")",
                    o.place("theta")
                ))
            }
        };
        if let Some(s) = o.get("symbols") {
            let Value::Object(map) = s else {
                return Err(format!(
                    "{}: expected an object {{ \"\\\\omega_1\": \"qd1\", ... }}, got {}",
                    o.place("symbols"),
                    fields::describe(s)
                ));
            };
            for (key, value) in map {
                let text = match value {
                    Value::String(t) => t.clone(),
                    Value::Number(n) => n.to_string(),
                    other => {
                        return Err(format!(
                            "{}[{key:?}]: expected an expression (a string) or a number, got {}",
                            o.place("symbols"),
                            fields::describe(other)
                        ))
                    }
                };
                out.symbols.push((key.clone(), text));
            }
            // Checked now, so a bad table is an error of the call, with its place.
            Symbols::new(&out.symbols, model, &o.place("symbols"))?;
        }
        if let Some(s) = o.get("state") {
            out.state = Some(read_state(s, &o.place("state"), model)?);
        }
        if let Some(n) = o.whole("samples", 2, MAX_SAMPLES as u64)? {
            out.samples = n as usize;
        }
        if let Some(seed) = o.whole("seed", 0, (1 << 53) - 1)? {
            out.seed = seed;
        }
        if let Some(t) = o.get("tolerance") {
            let t = fields::number(t, &o.place("tolerance"))?;
            if !(t > 0.0 && t < 1.0) {
                return Err(format!(
                    "{}: must be between 0 and 1 (got {t})",
                    o.place("tolerance")
                ));
            }
            out.tolerance = Some(t);
        }
        out.dynamics = DynamicsUnits::read(&o)?;
        if let Some(w) = o.get("withhold") {
            out.withhold = w.as_bool().ok_or_else(|| {
                format!(
                    "{}: expected true or false, got {}",
                    o.place("withhold"),
                    fields::describe(w)
                )
            })?;
        }
        Ok(out)
    }

    /// The options as [`CheckOptions::read`] reads them (defaults left out).
    #[must_use]
    pub fn to_json(&self) -> Value {
        let mut v = json!({});
        if self.units != Units::Metre {
            v["units"] = json!(self.units.name());
        }
        if self.theta != Reading::Joint {
            v["theta"] = json!(self.theta.name());
        }
        if !self.symbols.is_empty() {
            let map: serde_json::Map<String, Value> = self
                .symbols
                .iter()
                .map(|(k, e)| (k.clone(), json!(e)))
                .collect();
            v["symbols"] = Value::Object(map);
        }
        if let Some(s) = &self.state {
            v["state"] = state_json(s);
        }
        if self.samples != 16 {
            v["samples"] = json!(self.samples);
        }
        if self.seed != 1 {
            v["seed"] = json!(self.seed);
        }
        if let Some(t) = self.tolerance {
            v["tolerance"] = json!(t);
        }
        if self.withhold {
            v["withhold"] = json!(true);
        }
        self.dynamics.write(&mut v);
        v
    }
}

/// A joint state from JSON `{ q, qd?, qdd? }` (SI; rates and accelerations 0 if absent).
pub fn read_state(v: &Value, place: &str, model: &Model) -> Result<JointState, String> {
    let o = Object::read(v, place, &["q", "qd", "qdd"])?;
    let n = model.dof();
    let vector = |key: &str, required: bool| -> Result<Vec<f64>, String> {
        match o.get(key) {
            None if required => Err(format!("{}: missing ({n} joint values)", o.place(key))),
            None => Ok(vec![0.0; n]),
            Some(x) => {
                let values = fields::numbers(x, &o.place(key), None)?;
                if values.len() != n {
                    return Err(format!(
                        "{}: {} entries but {} has {n} joints",
                        o.place(key),
                        values.len(),
                        model.name
                    ));
                }
                Ok(values)
            }
        }
    };
    Ok(JointState {
        q: vector("q", true)?,
        qd: vector("qd", false)?,
        qdd: vector("qdd", false)?,
    })
}

/// A joint state as [`read_state`] reads it.
#[must_use]
pub fn state_json(s: &JointState) -> Value {
    json!({ "q": s.q, "qd": s.qd, "qdd": s.qdd })
}

/// Checks `answer` against `quantity` of `model`. An error is a bad argument
/// (the options' symbol table); everything about the answer itself is in the
/// report.
pub fn check(
    model: &Model,
    data: &mut Data,
    quantity: &Quantity,
    answer: &Answer,
    options: &CheckOptions,
) -> Result<Report, String> {
    let mut report = match quantity {
        Quantity::Ik(target) => ik_branches::check(model, data, target, answer, options)?,
        _ => check_entries(model, data, quantity, answer, options)?,
    };
    if options.withhold {
        report.withhold_values();
    }
    Ok(report)
}

/// [`check`] of a matrix or vector quantity, entry by entry.
fn check_entries(
    model: &Model,
    data: &mut Data,
    quantity: &Quantity,
    answer: &Answer,
    options: &CheckOptions,
) -> Result<Report, String> {
    let symbols = Symbols::new(&options.symbols, model, "options.symbols")?;
    let title = quantity.title(model);
    let (rows, cols) = quantity.shape(model);
    let source = match answer {
        Answer::Text(t) => t.as_str(),
        Answer::Json(_) => "",
    };
    let grid = match answer::read(answer, rows, cols) {
        Ok(g) => g,
        Err(e) => return Ok(unreadable(&title, rows, cols, source, &e)),
    };
    let layout = fit(&grid, rows, cols, quantity, &title);
    let mut notes = layout.notes.clone();
    notes.extend(grid.note.clone());

    // Read every entry.
    let vocab = Vocabulary {
        model,
        reading: options.theta,
        symbols: &symbols,
    };
    let other_vocab = Vocabulary {
        reading: options.theta.other(),
        ..vocab
    };
    // What each entry measures (a force, an acceleration, ...), for the units chosen for them.
    let kinds = dynamics_units::kinds(quantity, model, data);
    let mut slots: Vec<Slot<'_>> = Vec::new();
    for r in 0..layout.rows {
        for c in 0..cols {
            let cell = layout.cells[r * cols + c];
            slots.push(prepare(
                r,
                c,
                cell,
                kinds.get(r * cols + c).copied().unwrap_or(Kind::Other),
                source,
                &vocab,
                &other_vocab,
                options,
                &title,
                rows,
                cols,
            ));
        }
    }

    // Evaluate, one group of entries per set of constants named.
    let samples = states::samples(model, options.state.as_ref(), options.samples, options.seed);
    let mut groups: BTreeMap<Vec<Param>, Vec<usize>> = BTreeMap::new();
    for (k, slot) in slots.iter().enumerate() {
        if let Slot::Parsed(p) = slot {
            groups.entry(p.params.clone()).or_default().push(k);
        }
    }
    let contexts: BTreeMap<Vec<Param>, Vec<Ctx>> = groups
        .keys()
        .map(|params| {
            let ctxs = samples
                .iter()
                .map(|s| {
                    Ctx::new(
                        model,
                        data,
                        quantity,
                        params,
                        s,
                        options,
                        &kinds,
                        layout.rows,
                    )
                })
                .collect();
            (params.clone(), ctxs)
        })
        .collect();
    let big = contexts
        .values()
        .flatten()
        .fold(0.0f64, |m, x| m.max(x.expected.scale()));
    let other_big = contexts
        .values()
        .flatten()
        .fold(0.0f64, |m, x| m.max(x.other_expected.scale()));

    let mut entries = Vec::with_capacity(slots.len());
    for slot in slots {
        let p = match slot {
            Slot::Done(e) => {
                entries.push(e);
                continue;
            }
            Slot::Parsed(p) => p,
        };
        let ctxs = &contexts[&p.params];
        let (r, c) = (p.row, p.col);
        let scale = ctxs
            .iter()
            .fold(0.0f64, |m, x| m.max(x.expected.get(r, c).abs()));
        // Relative to the value (or to a thousandth of the entry's size, near its
        // zeros), plus the kit's own rounding: 1e-10 of the quantity's largest value.
        let floor = 1e-3 * scale;
        let rounding = 1e-10 * big + 1e-15;
        let close =
            |t: f64, e: f64| t == e || (t - e).abs() <= p.rtol * e.abs().max(floor) + rounding;
        // The same test in the other length unit, with that unit's own floor and
        // rounding: the primary unit's would be 1000 times too wide or narrow.
        let other_scale = ctxs
            .iter()
            .fold(0.0f64, |m, x| m.max(x.other_expected.get(r, c).abs()));
        let (other_floor, other_rounding) = (1e-3 * other_scale, 1e-10 * other_big + 1e-15);
        let close_other = |t: f64, e: f64| {
            t == e || (t - e).abs() <= p.rtol * e.abs().max(other_floor) + other_rounding
        };
        let typed: Vec<f64> = ctxs.iter().map(|x| p.formula.eval(&x.env())).collect();
        let first_wrong = ctxs
            .iter()
            .zip(&typed)
            .position(|(x, t)| !close(*t, x.expected.get(r, c)));
        let Some(k) = first_wrong else {
            let x = &ctxs[0];
            entries.push(Entry {
                row: r + 1,
                col: c + 1,
                status: Status::Right,
                text: p.cell.text.clone(),
                expected: Some(x.expected.get(r, c)),
                got: Some(typed[0]),
                at: Some(x.at(quantity)),
                hint: None,
                message: "right".to_string(),
                position: None,
            });
            continue;
        };
        let exact_right = ctxs
            .iter()
            .zip(&typed)
            .all(|(x, t)| !x.exact_for(&p.params) || close(*t, x.expected.get(r, c)));
        // Right in another unit of its kind (kg cm for N m, m/s² for mm/s², say).
        let kind = kinds.get(r * cols + c).copied().unwrap_or(Kind::Other);
        let effort = dynamics_units::right_in(kind, options.units, &options.dynamics, |ratio| {
            ctxs.iter()
                .zip(&typed)
                .all(|(x, t)| close(*t / ratio, x.expected.get(r, c)))
        });
        let hint = if let Some((right, asked, option)) = effort {
            Some(Hint::OtherEffortUnit {
                right,
                asked,
                option,
            })
        } else if exact_right && !p.params.is_empty() {
            Some(Hint::NotSymbolic(
                p.params.iter().map(|q| q.name(model)).collect(),
            ))
        } else {
            let variants: Vec<Vec<(hints::Variant, Matrix)>> = ctxs
                .iter()
                .map(|x| {
                    let mut v = hints::variants(quantity, &x.arm, data, &x.joints);
                    for (_, m) in &mut v {
                        dynamics_units::convert(m, &kinds, options.units, &options.dynamics);
                    }
                    v
                })
                .collect();
            let hctx: Vec<Context<'_>> = ctxs
                .iter()
                .zip(&variants)
                .map(|(x, v)| Context {
                    env: x.env(),
                    expected: &x.expected,
                    variants: v,
                    other_env: x.other_env(),
                    other_expected: &x.other_expected,
                })
                .collect();
            let suspect = Suspect {
                row: r,
                col: c,
                formula: &p.formula,
                other_reading: p.other.as_ref(),
                reading: options.theta,
                units: options.units,
                text: &p.cell.text,
                rotation: quantity.rotation_block(),
            };
            hints::find(&suspect, &hctx, &close, &close_other)
        };
        let x = &ctxs[k];
        let (e, t) = (x.expected.get(r, c), typed[k]);
        entries.push(Entry {
            row: r + 1,
            col: c + 1,
            status: Status::Wrong,
            text: p.cell.text.clone(),
            expected: Some(e),
            got: Some(t),
            at: Some(x.at(quantity)),
            hint: hint.as_ref().map(Hint::message),
            message: wrong_message(
                Some(e),
                t,
                Some(&x.describe(quantity, options.units)),
                options.withhold,
            ),
            position: None,
        });
    }
    notes.extend(answer_notes(quantity, &entries, &wrong_entries(&entries)));
    Ok(Report {
        all_right: entries.iter().all(|e| e.status == Status::Right),
        title,
        rows: layout.rows,
        cols,
        entries,
        notes,
    })
}

/// An entry as read, before it is evaluated.
struct Prepared<'g> {
    row: usize,
    col: usize,
    cell: &'g Cell,
    formula: Formula,
    /// The formula under the other θ reading, if it differs.
    other: Option<Formula>,
    /// The constants it names that checking moves, sorted.
    params: Vec<Param>,
    /// Its relative tolerance.
    rtol: f64,
}

enum Slot<'g> {
    /// Unparsed or missing: its verdict is known.
    Done(Entry),
    Parsed(Prepared<'g>),
}

#[allow(clippy::too_many_arguments)]
fn prepare<'g>(
    r: usize,
    c: usize,
    cell: Option<&'g Cell>,
    kind: Kind,
    source: &str,
    vocab: &Vocabulary<'_>,
    other_vocab: &Vocabulary<'_>,
    options: &CheckOptions,
    title: &str,
    rows: usize,
    cols: usize,
) -> Slot<'g> {
    let unparsed =
        |text: &str, message: String, hint: Option<String>, position: Option<Position>| {
            Slot::Done(Entry {
                row: r + 1,
                col: c + 1,
                status: Status::Unparsed,
                text: text.to_string(),
                expected: None,
                got: None,
                at: None,
                hint,
                message,
                position,
            })
        };
    let Some(cell) = cell else {
        return unparsed(
            "",
            format!("missing: the answer has no entry here ({title} is {rows} × {cols})"),
            None,
            None,
        );
    };
    if let Some(problem) = &cell.problem {
        return unparsed(&cell.text, problem.clone(), None, None);
    }
    // Where a part of the entry sits, in the answer's text or the entry's own.
    let place = |span: std::ops::Range<usize>| match cell.start {
        Some(s) => Position::of(source, s + span.start, s + span.end, false),
        None => Position::of(&cell.text, span.start, span.end, true),
    };
    // A unit typed after the number (`0.5685 N m`): read apart, the value converted.
    let (body, ratio) =
        match dynamics_units::typed_unit(&cell.text, kind, options.units, &options.dynamics) {
            Ok(Some((len, ratio))) => (&cell.text[..len], ratio),
            Ok(None) => (cell.text.as_str(), 1.0),
            Err(message) => return unparsed(&cell.text, message, None, None),
        };
    let tree = match grammar::parse(body) {
        Ok(t) => t,
        Err(e) => {
            let k = cell.text[..e.offset.min(cell.text.len())].chars().count() + 1;
            let len = cell.text[e.offset.min(cell.text.len())..]
                .chars()
                .next()
                .map_or(0, char::len_utf8);
            let message = if cell.text.is_empty() {
                "empty: expected a value".to_string()
            } else {
                format!(
                    "at character {k} of the entry: expected {}, found {}",
                    e.expected, e.found
                )
            };
            return unparsed(
                &cell.text,
                message,
                None,
                Some(place(e.offset..e.offset + len)),
            );
        }
    };
    let scaled = |f: Formula| {
        if ratio == 1.0 {
            f
        } else {
            Formula::Binary(
                grammar::Op::Mul,
                Box::new(f),
                Box::new(Formula::Number(ratio)),
            )
        }
    };
    let formula = match vocab.resolve(&tree) {
        Ok(f) => scaled(f),
        Err(e) => {
            let k = cell.text[..e.span.start].chars().count() + 1;
            return unparsed(
                &cell.text,
                format!("at character {k} of the entry: {}", e.message),
                Some(format!("expected {}", e.expected)),
                Some(place(e.span.clone())),
            );
        }
    };
    let other = other_vocab
        .resolve(&tree)
        .ok()
        .map(scaled)
        .filter(|f| *f != formula);
    let params = formula.varying_params();
    let decimal = has_decimal(&cell.text);
    let rtol = options
        .tolerance
        .unwrap_or(if decimal { 5e-3 } else { 1e-7 });
    Slot::Parsed(Prepared {
        row: r,
        col: c,
        cell,
        formula,
        other,
        params,
        rtol,
    })
}

/// Whether the text has a decimal number (`0.707`, `.5`).
fn has_decimal(text: &str) -> bool {
    let b = text.as_bytes();
    (0..b.len()).any(|k| b[k] == b'.' && b.get(k + 1).is_some_and(u8::is_ascii_digit))
}

/// One state of the check, for one group of entries.
struct Ctx {
    arm: Model,
    other_arm: Model,
    joints: JointState,
    other_joints: JointState,
    expected: Matrix,
    other_expected: Matrix,
    moved: Vec<(Param, f64)>,
    sample_moved: bool,
}

impl Ctx {
    #[allow(clippy::too_many_arguments)]
    fn new(
        model: &Model,
        data: &mut Data,
        quantity: &Quantity,
        params: &[Param],
        sample: &Sample,
        options: &CheckOptions,
        kinds: &[Kind],
        rows: usize,
    ) -> Ctx {
        let units = options.units;
        let (arm, moved) = states::arm(model, params, sample, units);
        let (other_arm, _) = states::arm(model, params, sample, units.other());
        let joints = sample.joints.in_units(model, units);
        let other_joints = sample.joints.in_units(model, units.other());
        let mut expected = quantity.expected(&arm, data, &joints);
        let mut other_expected = quantity.expected(&other_arm, data, &other_joints);
        dynamics_units::convert(&mut expected, kinds, units, &options.dynamics);
        dynamics_units::convert(&mut other_expected, kinds, units.other(), &options.dynamics);
        // A transform typed without its last row: 3 rows checked.
        expected.rows = expected.rows.min(rows.max(1));
        other_expected.rows = other_expected.rows.min(rows.max(1));
        Ctx {
            arm,
            other_arm,
            joints,
            other_joints,
            expected,
            other_expected,
            moved,
            sample_moved: sample.moved,
        }
    }

    fn env(&self) -> Env<'_> {
        Env {
            model: &self.arm,
            q: &self.joints.q,
            qd: &self.joints.qd,
            qdd: &self.joints.qdd,
        }
    }

    fn other_env(&self) -> Env<'_> {
        Env {
            model: &self.other_arm,
            q: &self.other_joints.q,
            qd: &self.other_joints.qd,
            qdd: &self.other_joints.qdd,
        }
    }

    /// Whether the constants of `params` keep the arm's values here.
    fn exact_for(&self, params: &[Param]) -> bool {
        params.is_empty() || !self.sample_moved || self.moved.is_empty()
    }

    fn at(&self, quantity: &Quantity) -> At {
        let rates = quantity.uses_rates();
        At {
            q: self.joints.q.clone(),
            qd: rates.then(|| self.joints.qd.clone()),
            qdd: rates.then(|| self.joints.qdd.clone()),
            constants: self
                .moved
                .iter()
                .map(|(p, v)| (p.name(&self.arm), *v))
                .collect(),
        }
    }

    /// The state for a message: `q = (12.3°, -45°, ...)`, rates if they count,
    /// moved constants.
    fn describe(&self, quantity: &Quantity, units: Units) -> String {
        let joint = |i: usize, v: f64, per: &str| match self.arm.joints[i].kind {
            JointType::Revolute if per.is_empty() => format!("{}°", short(v.to_degrees())),
            JointType::Revolute => short(v),
            JointType::Prismatic => format!("{} {}{per}", short(v), units.name()),
        };
        let list = |v: &[f64], per: &str| {
            v.iter()
                .enumerate()
                .map(|(i, x)| joint(i, *x, per))
                .collect::<Vec<_>>()
                .join(", ")
        };
        let mut s = format!("q = ({})", list(&self.joints.q, ""));
        if quantity.uses_rates() {
            s.push_str(&format!(
                ", qd = ({}) rad/s, qdd = ({}) rad/s²",
                list(&self.joints.qd, "/s"),
                list(&self.joints.qdd, "/s²")
            ));
        }
        if !self.moved.is_empty() {
            let constants: Vec<String> = self
                .moved
                .iter()
                .map(|(p, v)| format!("{} = {}", p.name(&self.arm), short(*v)))
                .collect();
            s.push_str(&format!(" with {}", constants.join(", ")));
        }
        s
    }
}

/// How the answer's grid fits the quantity's shape.
struct Layout<'g> {
    rows: usize,
    cells: Vec<Option<&'g Cell>>,
    notes: Vec<String>,
}

fn fit<'g>(
    grid: &'g answer::Grid,
    rows: usize,
    cols: usize,
    quantity: &Quantity,
    title: &str,
) -> Layout<'g> {
    let mut g: Vec<Vec<&Cell>> = grid.rows.iter().map(|r| r.iter().collect()).collect();
    // A vector typed as one row reads as the column it is.
    if cols == 1 && rows > 1 && g.len() == 1 && g[0].len() == rows {
        g = g[0].iter().map(|c| vec![*c]).collect();
    }
    // A transform without its constant last row.
    let full_transform = quantity
        .transform_ends()
        .is_some_and(|(_, _, part)| part == Part::Full);
    let checked = if full_transform && g.len() == 3 {
        3
    } else {
        rows
    };
    let mut cells = Vec::with_capacity(checked * cols);
    for r in 0..checked {
        for c in 0..cols {
            cells.push(g.get(r).and_then(|row| row.get(c)).copied());
        }
    }
    let mut notes = Vec::new();
    if g.len() > checked {
        notes.push(format!(
            "the answer has {} rows; {title} has {rows}, so the rest were left out",
            g.len()
        ));
    }
    if let Some((r, row)) = g.iter().enumerate().find(|(_, row)| row.len() > cols) {
        notes.push(format!(
            "row {} of the answer has {} entries; {title} has {cols} columns, so the rest were left out",
            r + 1,
            row.len()
        ));
    }
    Layout {
        rows: checked,
        cells,
        notes,
    }
}

/// A report for an answer that could not be split into entries.
fn unreadable(
    title: &str,
    rows: usize,
    cols: usize,
    source: &str,
    e: &answer::AnswerError,
) -> Report {
    let position = Position::of(source, e.offset, e.offset + 1, false);
    let entries = (0..rows * cols)
        .map(|k| Entry {
            row: k / cols + 1,
            col: k % cols + 1,
            status: Status::Unparsed,
            text: String::new(),
            expected: None,
            got: None,
            at: None,
            hint: None,
            message: format!("the answer could not be read: {}", e.message),
            position: Some(position.clone()),
        })
        .collect();
    Report {
        all_right: false,
        title: title.to_string(),
        rows,
        cols,
        entries,
        notes: vec![format!("the answer could not be read: {}", e.message)],
    }
}

/// The wrong entries: row, column and hint.
fn wrong_entries(entries: &[Entry]) -> Vec<(usize, usize, Option<String>)> {
    entries
        .iter()
        .filter(|e| e.status == Status::Wrong)
        .map(|e| (e.row, e.col, e.hint.clone()))
        .collect()
}

/// Remarks on the whole answer: a reflection typed where a rotation belongs,
/// a transposed rotation, every wrong entry right in the other unit.
fn answer_notes(
    quantity: &Quantity,
    entries: &[Entry],
    wrong: &[(usize, usize, Option<String>)],
) -> Vec<String> {
    let mut notes = Vec::new();
    if quantity.rotation_block().is_some() {
        // The typed rotation at the first state checked.
        let value = |r: usize, c: usize| {
            entries
                .iter()
                .find(|e| e.row == r + 1 && e.col == c + 1)
                .and_then(|e| e.got)
        };
        let mut m = [[0.0; 3]; 3];
        let mut complete = true;
        for (r, row) in m.iter_mut().enumerate() {
            for (c, slot) in row.iter_mut().enumerate() {
                match value(r, c) {
                    Some(v) => *slot = v,
                    None => complete = false,
                }
            }
        }
        if complete {
            let det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
                - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
                + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
            if (det + 1.0).abs() < 1e-3 {
                notes.push(
                    "the typed rotation has determinant -1: a reflection, not a rotation"
                        .to_string(),
                );
            }
        }
        let transposed = wrong
            .iter()
            .filter(|(_, _, h)| h.as_deref().is_some_and(|h| h.contains("transposed")))
            .count();
        if transposed >= 2 && transposed == wrong.len() {
            notes.push("the rotation looks transposed: ^a_bR^T is ^b_aR".to_string());
        }
    }
    if wrong.len() >= 2 {
        if let Some(Some(first)) = wrong.first().map(|w| w.2.clone()) {
            if first.starts_with("right in ")
                && wrong.iter().all(|w| w.2.as_deref() == Some(&first))
            {
                notes.push(format!("every wrong entry is {first}"));
            }
        }
    }
    notes
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decimals_are_spotted() {
        assert!(has_decimal("0.707 c1"));
        assert!(has_decimal(".5"));
        assert!(!has_decimal("105 c2"));
        assert!(!has_decimal("a2 c2."));
    }
}
