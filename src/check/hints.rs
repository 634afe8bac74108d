//! Hints: what a wrong entry probably got wrong, found by trying the usual
//! mistakes and seeing which one the typed entry equals at every state.
//!
//! Each candidate is either another right value (the entry with the joint
//! offsets left out, with `d` along x, with a term of the Newton-Euler step left
//! out, the negative, another entry of the matrix) compared with what was typed,
//! or the typed entry read another way (θ as the full D-H angle, sine and
//! cosine swapped, numbers in sin and cos as degrees, the other length unit)
//! compared with the right value. The first candidate that fits at every state
//! is the hint.

use glam::{DAffine3, DVec3};

use super::eval::{Env, Formula};
use super::grammar::Span;
use super::names::Reading;
use super::quantity::{breakdown, step_index, transform_part, Frame, Matrix, Part, Quantity};
use super::states::{JointState, Units};
use crate::dynamics::breakdown::Term;
use crate::dynamics::Quantity as Q;
use crate::model::{Convention, JointType, Model};
use crate::transforms::{rot_z, screw_x, screw_z, trans_x};
use crate::Data;

/// A known mistake: the value a quantity's entry has when it is made.
#[derive(Clone, Debug, PartialEq)]
pub enum Variant {
    /// The joint offsets left out of the chain (the list says which).
    NoOffsets(String),
    /// The other D-H convention's formula used for each link.
    OtherConvention(Convention),
    /// `d` put along x (`TransX(d)`) instead of z.
    DAlongX,
    /// A term of the step left out (its label).
    MissingTerm(String),
    /// A term of the step with the wrong sign.
    FlippedTerm(String),
    /// Craig (6.46)'s `R ω × θ̇ Z` written with `ω̇` in place of `ω`.
    OmegaDotCrossed,
}

/// What a wrong entry probably got wrong.
#[derive(Clone, Debug, PartialEq)]
pub enum Hint {
    /// A known mistake of the quantity.
    Variant(Variant),
    /// Right if θ read the other way.
    OtherReading(Reading),
    /// Right in the other length unit.
    OtherUnit(Units),
    /// An entry with a unit (a force, a torque, an acceleration, ...) right in
    /// another unit than the one asked ([`super::dynamics_units`]): its label,
    /// the asked one's, the option to give.
    OtherEffortUnit {
        /// The unit it is right in.
        right: String,
        /// The unit asked.
        asked: String,
        /// The option that reads it so (`torque: "N m"`).
        option: String,
    },
    /// Right with the arm's numbers, but the named constants do not fit.
    NotSymbolic(Vec<String>),
    /// The negative of the right value.
    SignFlip,
    /// Sine and cosine swapped: everywhere, or in the call typed as this.
    SwappedSinCos(Option<String>),
    /// A number in sin or cos typed in degrees.
    Degrees,
    /// Equal to another entry (1-based), perhaps negated; in a rotation, at the
    /// transposed place.
    OtherEntry {
        /// 1-based row.
        row: usize,
        /// 1-based column.
        col: usize,
        /// Negated.
        negated: bool,
        /// At the transposed place of a rotation.
        transposed: bool,
    },
}

impl Hint {
    /// One line for the student.
    #[must_use]
    pub fn message(&self) -> String {
        match self {
            Hint::Variant(Variant::NoOffsets(list)) => format!(
                "right without the joint offsets ({list}): the D-H angle is the joint variable plus its offset"
            ),
            Hint::Variant(Variant::OtherConvention(c)) => match c {
                Convention::Modified => "right for the modified (Craig) D-H convention, but this arm's table is standard: RotZ(θ_i) TransZ(d_i) TransX(a_i) RotX(α_i)".to_string(),
                Convention::Standard => "right for the standard D-H convention, but this arm's table is modified (Craig): RotX(α_{i-1}) TransX(a_{i-1}) RotZ(θ_i) TransZ(d_i)".to_string(),
            },
            Hint::Variant(Variant::DAlongX) => {
                "d lies along z (TransZ(d)); this entry is what TransX(d), along x, gives".to_string()
            }
            Hint::Variant(Variant::MissingTerm(t)) => format!("the term {t} is missing"),
            Hint::Variant(Variant::FlippedTerm(t)) => format!("the term {t} has the wrong sign"),
            Hint::Variant(Variant::OmegaDotCrossed) => "Craig (6.46) crosses the angular velocity with the joint rate, R ω × θ̇ Z; this entry crosses the angular acceleration, R ω̇ × θ̇ Z".to_string(),
            Hint::OtherReading(Reading::Dh) => "right if θ reads as the full D-H angle, joint variable plus offset (option theta: \"dh\"); read as the joint variable, the offset belongs inside the entry".to_string(),
            Hint::OtherReading(Reading::Joint) => "right if θ reads as the joint variable, the offset applied inside the matrix (option theta: \"joint\")".to_string(),
            Hint::OtherUnit(u) => format!(
                "right in {}, not {} (option units: \"{}\")",
                u.name(),
                u.other().name(),
                u.name()
            ),
            Hint::OtherEffortUnit { right, asked, option } => {
                format!("right in {right}, not {asked} (option {option})")
            }
            Hint::NotSymbolic(names) => format!(
                "right with this arm's numbers, but not as a formula: when {} change it differs; is a constant in the wrong place?",
                names.join(", ")
            ),
            Hint::SignFlip => "sign flip: this is minus the right value".to_string(),
            Hint::SwappedSinCos(None) => "sin and cos swapped".to_string(),
            Hint::SwappedSinCos(Some(call)) => format!("sin and cos swapped in {call}"),
            Hint::Degrees => "a number in sin or cos was read as radians; in degrees the entry is right (write 90°, 90^\\circ or pi/2)".to_string(),
            Hint::OtherEntry {
                row,
                col,
                negated,
                transposed,
            } => {
                let minus = if *negated { "minus " } else { "" };
                if *transposed {
                    format!("this is {minus}entry ({row}, {col}): is the rotation transposed?")
                } else {
                    format!("this is {minus}the value of entry ({row}, {col})")
                }
            }
        }
    }
}

/// One state as the hints see it.
pub struct Context<'a> {
    /// The arm and state in the answer's units.
    pub env: Env<'a>,
    /// The right values there.
    pub expected: &'a Matrix,
    /// The known mistakes' values there.
    pub variants: &'a [(Variant, Matrix)],
    /// The arm and state in the other unit.
    pub other_env: Env<'a>,
    /// The right values in the other unit.
    pub other_expected: &'a Matrix,
}

/// A wrong entry.
pub struct Suspect<'a> {
    /// 0-based.
    pub row: usize,
    /// 0-based.
    pub col: usize,
    /// The entry as read.
    pub formula: &'a Formula,
    /// The entry with θ read the other way, if that differs.
    pub other_reading: Option<&'a Formula>,
    /// The reading used.
    pub reading: Reading,
    /// The units used.
    pub units: Units,
    /// The entry's text, to quote a call.
    pub text: &'a str,
    /// Where the quantity's rotation sits, if it has one.
    pub rotation: Option<(usize, usize)>,
}

/// The first known mistake the entry fits at every state. `close(typed, value)`
/// is the entry's tolerance.
/// `close` compares in the answer's units, `close_other` in the other length
/// unit (for [`Hint::OtherUnit`]).
pub fn find(
    s: &Suspect<'_>,
    contexts: &[Context<'_>],
    close: &dyn Fn(f64, f64) -> bool,
    close_other: &dyn Fn(f64, f64) -> bool,
) -> Option<Hint> {
    let (r, c) = (s.row, s.col);
    let typed: Vec<f64> = contexts.iter().map(|x| s.formula.eval(&x.env)).collect();
    let fits = |value: &dyn Fn(&Context<'_>) -> f64| {
        contexts
            .iter()
            .zip(&typed)
            .all(|(x, t)| close(*t, value(x)))
    };
    let fits_typed = |f: &Formula| {
        contexts
            .iter()
            .all(|x| close(f.eval(&x.env), x.expected.get(r, c)))
    };
    let varies = |value: &dyn Fn(&Context<'_>) -> f64| {
        let v: Vec<f64> = contexts.iter().map(value).collect();
        let (lo, hi) = v
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
                (a.min(*x), b.max(*x))
            });
        hi - lo > 1e-9 * hi.abs().max(lo.abs()).max(1e-300)
    };
    let nonzero =
        |value: &dyn Fn(&Context<'_>) -> f64| contexts.iter().any(|x| !close(0.0, value(x)));

    // θ typed for the other reading: the student's notation, not a slip.
    if let Some(other) = s.other_reading {
        if fits_typed(other) {
            return Some(Hint::OtherReading(s.reading.other()));
        }
    }
    // Known mistakes of the quantity.
    if let Some(first) = contexts.first() {
        for (k, (variant, _)) in first.variants.iter().enumerate() {
            if fits(&|x| x.variants[k].1.get(r, c)) {
                return Some(Hint::Variant(variant.clone()));
            }
        }
    }
    if contexts
        .iter()
        .all(|x| close_other(s.formula.eval(&x.other_env), x.other_expected.get(r, c)))
    {
        return Some(Hint::OtherUnit(s.units.other()));
    }
    if nonzero(&|x| x.expected.get(r, c)) && fits(&|x| -x.expected.get(r, c)) {
        return Some(Hint::SignFlip);
    }
    let calls = s.formula.trig_calls();
    if !calls.is_empty() && fits_typed(&s.formula.swap_sin_cos(None)) {
        return Some(Hint::SwappedSinCos(None));
    }
    if calls.len() > 1 {
        for span in &calls {
            if fits_typed(&s.formula.swap_sin_cos(Some(span))) {
                return Some(Hint::SwappedSinCos(Some(quote(s.text, span))));
            }
        }
    }
    if let Some(degrees) = s.formula.trig_in_degrees() {
        if fits_typed(&degrees) {
            return Some(Hint::Degrees);
        }
    }
    let (rows, cols) = contexts
        .first()
        .map_or((0, 0), |x| (x.expected.rows, x.expected.cols));
    for r2 in 0..rows {
        for c2 in 0..cols {
            if (r2, c2) == (r, c) || !varies(&|x| x.expected.get(r2, c2)) {
                continue;
            }
            for negated in [false, true] {
                let sign = if negated { -1.0 } else { 1.0 };
                if fits(&|x| sign * x.expected.get(r2, c2)) {
                    let transposed = s.rotation.is_some_and(|(r0, c0)| {
                        (r2, c2) == (c - c0 + r0, r - r0 + c0) && r < r0 + 3 && c < c0 + 3
                    });
                    return Some(Hint::OtherEntry {
                        row: r2 + 1,
                        col: c2 + 1,
                        negated,
                        transposed,
                    });
                }
            }
        }
    }
    None
}

/// `sθ5`, quoted from the entry's text.
fn quote(text: &str, span: &Span) -> String {
    text.get(span.clone())
        .map_or_else(|| "one call".to_string(), |t| format!("'{t}'"))
}

/// The known mistakes of `quantity` at `state` on `model` (both in the answer's
/// units), each as the matrix it would give.
#[must_use]
pub fn variants(
    quantity: &Quantity,
    model: &Model,
    data: &mut Data,
    state: &JointState,
) -> Vec<(Variant, Matrix)> {
    let mut out = Vec::new();
    if let Some((from, to, part)) = quantity.transform_ends() {
        transform_variants(model, state, from, to, part, &mut out);
    }
    if let Quantity::Rne(item) = quantity {
        let b = breakdown(model, data, state);
        if let Some(k) = step_index(&b, item) {
            let step = &b.steps[k];
            let width = step.value_slice().len();
            let matrix = |v: DVec3| Matrix {
                rows: width,
                cols: 1,
                values: v.to_array()[..width].to_vec(),
            };
            if step.terms.len() > 1 {
                for (t, term) in step.terms.iter().enumerate() {
                    let label = step.term_label(t).0;
                    out.push((
                        Variant::MissingTerm(label.clone()),
                        matrix(step.value - term.value),
                    ));
                    out.push((
                        Variant::FlippedTerm(label),
                        matrix(step.value - 2.0 * term.value),
                    ));
                }
            }
            if step.quantity == Q::OmegaDot {
                let term =
                    |which: Term| step.terms.iter().find(|t| t.term == which).map(|t| t.value);
                if let (Some(coupling), Some(rotated)) =
                    (term(Term::RateCoupling), term(Term::RotatedOmegaDot))
                {
                    let rate = state.qd[step.link - 1] * DVec3::Z;
                    out.push((
                        Variant::OmegaDotCrossed,
                        matrix(step.value - coupling + rotated.cross(rate)),
                    ));
                }
            }
        }
    }
    out
}

/// The chain `from -> to` built with other link formulas: offsets left out, the
/// other convention, `d` along x.
fn transform_variants(
    model: &Model,
    state: &JointState,
    from: Frame,
    to: Frame,
    part: Part,
    out: &mut Vec<(Variant, Matrix)>,
) {
    let n = model.dof();
    let index = |f: Frame| match f {
        Frame::Index(i) => i,
        Frame::Tool => n,
    };
    let (lo, hi) = (index(from).min(index(to)), index(from).max(index(to)));
    let chain_links = lo..hi;
    let chain = |link: &dyn Fn(usize) -> DAffine3| {
        let upto = |f: Frame| {
            let mut t = (0..index(f)).fold(DAffine3::IDENTITY, |t, i| t * link(i));
            if f == Frame::Tool {
                t *= model.tool;
            }
            t
        };
        transform_part(&(upto(from).inverse() * upto(to)), part)
    };
    let row = |i: usize, q: f64, with_offset: bool| {
        let j = &model.joints[i];
        let (theta, d) = match (j.kind, with_offset) {
            (_, true) => j.theta_d(q),
            (JointType::Revolute, false) => (q, j.d),
            (JointType::Prismatic, false) => (j.theta, q),
        };
        (j.alpha, j.a, theta, d)
    };
    let modified =
        |(alpha, a, theta, d): (f64, f64, f64, f64)| screw_x(alpha, a) * screw_z(theta, d);
    let standard =
        |(alpha, a, theta, d): (f64, f64, f64, f64)| screw_z(theta, d) * screw_x(alpha, a);
    let own = |p| match model.convention {
        Convention::Modified => modified(p),
        Convention::Standard => standard(p),
    };
    let q = &state.q;

    let offsets: Vec<String> = chain_links
        .clone()
        .filter_map(|i| {
            let j = &model.joints[i];
            let (offset, name) = match j.kind {
                JointType::Revolute => (j.theta, "θ"),
                JointType::Prismatic => (j.d, "d"),
            };
            (offset.abs() > 1e-12).then(|| match j.kind {
                JointType::Revolute => format!(
                    "{name}{} {:+}°",
                    i + 1,
                    super::report::short(offset.to_degrees())
                ),
                JointType::Prismatic => {
                    format!("{name}{} {:+}", i + 1, super::report::short(offset))
                }
            })
        })
        .collect();
    if !offsets.is_empty() {
        out.push((
            Variant::NoOffsets(offsets.join(", ")),
            chain(&|i| own(row(i, q[i], false))),
        ));
    }
    if !chain_links.is_empty() {
        let other = match model.convention {
            Convention::Modified => Convention::Standard,
            Convention::Standard => Convention::Modified,
        };
        let formula = |p| match other {
            Convention::Modified => modified(p),
            Convention::Standard => standard(p),
        };
        out.push((
            Variant::OtherConvention(other),
            chain(&|i| formula(row(i, q[i], true))),
        ));
    }
    if chain_links.clone().any(|i| {
        model.joint_local(i, q[i]).translation.length() > 0.0 && row(i, q[i], true).3.abs() > 1e-12
    }) {
        let along_x = |(alpha, a, theta, d): (f64, f64, f64, f64)| match model.convention {
            Convention::Modified => screw_x(alpha, a) * rot_z(theta) * trans_x(d),
            Convention::Standard => rot_z(theta) * trans_x(d) * screw_x(alpha, a),
        };
        out.push((Variant::DAlongX, chain(&|i| along_x(row(i, q[i], true)))));
    }
}
