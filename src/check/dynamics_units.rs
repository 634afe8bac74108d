//! The units of an answer's velocities, accelerations, forces, torques and
//! inertias, chosen apart from its lengths.
//!
//! A check computes every quantity on the arm scaled to the answer's length unit,
//! so with lengths in mm a velocity comes out in mm/s, an acceleration in mm/s², a
//! force in kg·mm/s² (mN), a torque in kg·mm²/s² (µN·m) and a mass-matrix entry
//! in kg·mm²: consistent for a formula, but a course writes torques in N·m, N·mm
//! or, as the LittleRA document sizes its servos, kg·cm (kilogram-force
//! centimetres), forces in N, and often accelerations in m/s² while the D-H table
//! is in mm. The options `velocity`, `acceleration`, `force`, `torque` and
//! `inertia` say which; absent (or `"consistent"`), the unit consistent with the
//! lengths stays (for lengths in m that is SI, so nothing changes).
//!
//! Each entry of a quantity has a kind ([`kinds`]): ⁱvᵢ and ⁱv_Cᵢ are velocities,
//! ⁱv̇ᵢ and ⁱv̇_Cᵢ accelerations, ⁱFᵢ and ⁱfᵢ forces, ⁱNᵢ and ⁱnᵢ torques, τᵢ and
//! gᵢ(q) a torque at a revolute joint and a force at a prismatic one (Craig
//! (6.53)), and M(q)ᵢⱼ is in kg·length^r with r the revolute joints among i and j
//! (Craig (6.59): the kinetic energy ½ q̇ᵀ M q̇ is in joules whatever the joints).

use serde_json::{json, Value};

use super::fields::Object;
use super::quantity::{breakdown, step_index, Matrix, Quantity};
use super::states::{JointState, Units};
use crate::model::{JointType, Model};
use crate::Data;

/// What an entry measures, for its unit.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// None of the kinds below: its unit follows the lengths (or it has none).
    Other,
    /// A linear velocity.
    Velocity,
    /// A linear acceleration.
    Acceleration,
    /// A force.
    Force,
    /// A torque (a moment).
    Torque,
    /// A mass-matrix entry, kg·length^r (r = 0, 1 or 2).
    Inertia(u8),
}

/// The families of units an option chooses, by the option's key.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Family {
    /// `velocity`: m/s, mm/s.
    Velocity,
    /// `acceleration`: m/s², mm/s².
    Acceleration,
    /// `force`: N.
    Force,
    /// `torque`: N·m, N·mm, kg·cm.
    Torque,
    /// `inertia`: kg·m², kg·mm² (the mass matrix).
    Inertia,
}

impl Family {
    /// Every family, in the order the options are written.
    pub const ALL: [Family; 5] = [
        Family::Velocity,
        Family::Acceleration,
        Family::Force,
        Family::Torque,
        Family::Inertia,
    ];

    /// The option's key.
    #[must_use]
    pub fn key(self) -> &'static str {
        match self {
            Family::Velocity => "velocity",
            Family::Acceleration => "acceleration",
            Family::Force => "force",
            Family::Torque => "torque",
            Family::Inertia => "inertia",
        }
    }

    /// What an entry of the family is, as a message says it.
    fn what(self) -> &'static str {
        match self {
            Family::Velocity => "a velocity",
            Family::Acceleration => "an acceleration",
            Family::Force => "a force",
            Family::Torque => "a torque",
            Family::Inertia => "a mass-matrix entry",
        }
    }
}

impl Kind {
    /// Its family, if it has one.
    #[must_use]
    pub fn family(self) -> Option<Family> {
        match self {
            Kind::Other => None,
            Kind::Velocity => Some(Family::Velocity),
            Kind::Acceleration => Some(Family::Acceleration),
            Kind::Force => Some(Family::Force),
            Kind::Torque => Some(Family::Torque),
            Kind::Inertia(_) => Some(Family::Inertia),
        }
    }

    /// The power of length in its consistent unit (kg·length²/s² for a torque: 2).
    fn length_power(self) -> i32 {
        match self {
            Kind::Other => 0,
            Kind::Velocity | Kind::Acceleration | Kind::Force => 1,
            Kind::Torque => 2,
            Kind::Inertia(r) => i32::from(r),
        }
    }
}

/// A unit an option names.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Unit {
    /// The one consistent with the lengths (kg, length, s).
    #[default]
    Consistent,
    /// m/s.
    MetrePerSecond,
    /// mm/s.
    MillimetrePerSecond,
    /// m/s².
    MetrePerSecondSquared,
    /// mm/s².
    MillimetrePerSecondSquared,
    /// N.
    Newton,
    /// N·m.
    NewtonMetre,
    /// N·mm.
    NewtonMillimetre,
    /// kg·cm, kilogram-force centimetres (servo datasheets, the LittleRA document).
    KilogramCentimetre,
    /// kg·m² (kg·m and kg for the entries of a prismatic joint).
    KilogramMetreSquared,
    /// kg·mm² (kg·mm and kg likewise).
    KilogramMillimetreSquared,
}

/// Standard gravity, m/s², the kilogram-force's (CGPM 1901).
const STANDARD_GRAVITY: f64 = 9.80665;

/// Each named unit: its family and the name an option writes it by.
const NAMED: [(Family, &str, Unit); 10] = [
    (Family::Velocity, "m/s", Unit::MetrePerSecond),
    (Family::Velocity, "mm/s", Unit::MillimetrePerSecond),
    (Family::Acceleration, "m/s²", Unit::MetrePerSecondSquared),
    (
        Family::Acceleration,
        "mm/s²",
        Unit::MillimetrePerSecondSquared,
    ),
    (Family::Force, "N", Unit::Newton),
    (Family::Torque, "N m", Unit::NewtonMetre),
    (Family::Torque, "N mm", Unit::NewtonMillimetre),
    (Family::Torque, "kg cm", Unit::KilogramCentimetre),
    (Family::Inertia, "kg m²", Unit::KilogramMetreSquared),
    (Family::Inertia, "kg mm²", Unit::KilogramMillimetreSquared),
];

impl Unit {
    /// The unit of `family` an option names (`"N m"`, `"N·m"`, `"Nm"`, `"m/s^2"`,
    /// `"kgf cm"`, `"consistent"`, ...), if it is one.
    #[must_use]
    pub fn from_name(family: Family, name: &str) -> Option<Unit> {
        let key = squeeze(name);
        if key == "consistent" {
            return Some(Unit::Consistent);
        }
        if family == Family::Torque && key == "kgfcm" {
            return Some(Unit::KilogramCentimetre);
        }
        NAMED
            .iter()
            .find(|(f, n, _)| *f == family && squeeze(n) == key)
            .map(|(_, _, u)| *u)
    }

    /// Its name as an option writes it (`"consistent"` for the lengths' own).
    #[must_use]
    pub fn name(self) -> &'static str {
        NAMED
            .iter()
            .find(|(_, _, u)| *u == self)
            .map_or("consistent", |(_, n, _)| n)
    }

    /// The names `family` takes, as an option's error lists them.
    fn names(family: Family) -> String {
        let mut names: Vec<String> = NAMED
            .iter()
            .filter(|(f, _, _)| *f == family)
            .map(|(_, n, _)| format!("\"{n}\""))
            .collect();
        names.push("\"consistent\"".into());
        let last = names.pop().unwrap_or_default();
        if names.is_empty() {
            last
        } else {
            format!("{} or {last}", names.join(", "))
        }
    }

    /// SI units (m/s, m/s², N, N·m, kg·m^r) per one of this unit, for an entry of `kind`.
    fn si(self, kind: Kind, lengths: Units) -> f64 {
        match self {
            Unit::Consistent => lengths.per_metre().powi(-kind.length_power()),
            Unit::MetrePerSecond
            | Unit::MetrePerSecondSquared
            | Unit::Newton
            | Unit::NewtonMetre
            | Unit::KilogramMetreSquared => 1.0,
            Unit::MillimetrePerSecond | Unit::MillimetrePerSecondSquared => 1e-3,
            Unit::NewtonMillimetre => 1e-3,
            Unit::KilogramCentimetre => STANDARD_GRAVITY * 1e-2,
            Unit::KilogramMillimetreSquared => 1e-3f64.powi(kind.length_power()),
        }
    }

    /// The unit as a message names it for an entry of `kind`: `N m`, `kg cm`,
    /// `kg mm²/s² (µN m)`, `m/s²`, `kg m` (an inertia entry of one revolute joint).
    #[must_use]
    pub fn label(self, kind: Kind, lengths: Units) -> String {
        let mm = lengths == Units::Millimetre;
        let inertia = |metres: bool, r: u8| match (metres, r) {
            (_, 0) => "kg".to_string(),
            (true, 1) => "kg m".into(),
            (false, 1) => "kg mm".into(),
            (true, _) => "kg m²".into(),
            (false, _) => "kg mm²".into(),
        };
        match (self, kind) {
            (Unit::Consistent, Kind::Velocity) => if mm { "mm/s" } else { "m/s" }.into(),
            (Unit::Consistent, Kind::Acceleration) => if mm { "mm/s²" } else { "m/s²" }.into(),
            (Unit::Consistent, Kind::Force) => if mm { "kg mm/s² (mN)" } else { "N" }.into(),
            (Unit::Consistent, Kind::Torque) => if mm { "kg mm²/s² (µN m)" } else { "N m" }.into(),
            (Unit::Consistent, Kind::Inertia(r)) => inertia(!mm, r),
            (Unit::KilogramMetreSquared, Kind::Inertia(r)) => inertia(true, r),
            (Unit::KilogramMillimetreSquared, Kind::Inertia(r)) => inertia(false, r),
            (Unit::Consistent, Kind::Other) => String::new(),
            (u, _) => u.name().into(),
        }
    }
}

/// A unit's name without spaces, dots, carets or case, squares as `2`: `N·m` is
/// `nm`, `m/s^2` and `m/s²` are `m/s2`.
fn squeeze(name: &str) -> String {
    name.chars()
        .filter(|c| !c.is_whitespace() && !matches!(c, '·' | '.' | '*' | '⋅' | '^'))
        .map(|c| if c == '²' { '2' } else { c })
        .flat_map(char::to_lowercase)
        .collect()
}

/// The units an answer's velocities, accelerations, forces, torques and inertias
/// are in: the options `velocity`, `acceleration`, `force`, `torque`, `inertia`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct DynamicsUnits {
    /// Of ⁱvᵢ, ⁱv_Cᵢ.
    pub velocity: Unit,
    /// Of ⁱv̇ᵢ, ⁱv̇_Cᵢ.
    pub acceleration: Unit,
    /// Of ⁱFᵢ, ⁱfᵢ, and τ, g(q) at a prismatic joint.
    pub force: Unit,
    /// Of ⁱNᵢ, ⁱnᵢ, and τ, g(q) at a revolute joint.
    pub torque: Unit,
    /// Of M(q).
    pub inertia: Unit,
}

impl DynamicsUnits {
    /// The option keys, as [`DynamicsUnits::read`] takes them.
    pub const KEYS: [&'static str; 5] = ["velocity", "acceleration", "force", "torque", "inertia"];

    /// The unit of `family`.
    #[must_use]
    pub fn of(&self, family: Family) -> Unit {
        match family {
            Family::Velocity => self.velocity,
            Family::Acceleration => self.acceleration,
            Family::Force => self.force,
            Family::Torque => self.torque,
            Family::Inertia => self.inertia,
        }
    }

    /// The same with `family`'s unit `unit`.
    #[must_use]
    pub fn with(mut self, family: Family, unit: Unit) -> Self {
        match family {
            Family::Velocity => self.velocity = unit,
            Family::Acceleration => self.acceleration = unit,
            Family::Force => self.force = unit,
            Family::Torque => self.torque = unit,
            Family::Inertia => self.inertia = unit,
        }
        self
    }

    /// The unit of an entry of `kind`.
    #[must_use]
    pub fn unit(&self, kind: Kind) -> Unit {
        kind.family().map_or(Unit::Consistent, |f| self.of(f))
    }

    /// Reads the options' keys of [`DynamicsUnits::KEYS`] that `o` has; an
    /// unknown unit is an error naming the option and what it takes.
    pub fn read(o: &Object<'_>) -> Result<DynamicsUnits, String> {
        let mut out = DynamicsUnits::default();
        for family in Family::ALL {
            let key = family.key();
            if let Some(name) = o.text(key)? {
                let unit = Unit::from_name(family, name).ok_or_else(|| {
                    format!(
                        "{}: unknown unit {name:?} (expected {})",
                        o.place(key),
                        Unit::names(family)
                    )
                })?;
                out = out.with(family, unit);
            }
        }
        Ok(out)
    }

    /// Writes every unit that is not the consistent one into `v`.
    pub fn write(&self, v: &mut Value) {
        for family in Family::ALL {
            let unit = self.of(family);
            if unit != Unit::Consistent {
                v[family.key()] = json!(unit.name());
            }
        }
    }
}

/// The kind of every entry of `quantity` on `model`, row by row (its full shape).
#[must_use]
pub fn kinds(quantity: &Quantity, model: &Model, data: &mut Data) -> Vec<Kind> {
    let (rows, cols) = quantity.shape(model);
    let effort = |j: &crate::model::Joint| match j.kind {
        JointType::Revolute => Kind::Torque,
        JointType::Prismatic => Kind::Force,
    };
    match quantity {
        Quantity::Tau | Quantity::Gravity => model.joints.iter().map(effort).collect(),
        Quantity::MassMatrix => {
            let revolute: Vec<u8> = model
                .joints
                .iter()
                .map(|j| u8::from(j.kind == JointType::Revolute))
                .collect();
            revolute
                .iter()
                .flat_map(|&ri| revolute.iter().map(move |&rj| Kind::Inertia(ri + rj)))
                .collect()
        }
        Quantity::Rne(item) => {
            let b = breakdown(model, data, &JointState::zero(model.dof()));
            let Some(step) = step_index(&b, item).map(|k| &b.steps[k]) else {
                return vec![Kind::Other; rows * cols];
            };
            let kind = match step.quantity.name() {
                "v" | "vc" => Kind::Velocity,
                "vdot" | "vcdot" => Kind::Acceleration,
                "F" | "f" => Kind::Force,
                "N" | "n" => Kind::Torque,
                "tau" => effort(&model.joints[step.link - 1]),
                _ => Kind::Other,
            };
            vec![kind; rows * cols]
        }
        _ => vec![Kind::Other; rows * cols],
    }
}

/// How many of the chosen unit one unit consistent with `lengths` makes, for an
/// entry of `kind`.
#[must_use]
pub fn factor(kind: Kind, lengths: Units, units: &DynamicsUnits) -> f64 {
    Unit::Consistent.si(kind, lengths) / units.unit(kind).si(kind, lengths)
}

/// `m` (computed in units consistent with `lengths`) in the chosen units, entry by entry.
pub fn convert(m: &mut Matrix, kinds: &[Kind], lengths: Units, units: &DynamicsUnits) {
    for (v, k) in m.values.iter_mut().zip(kinds) {
        *v *= factor(*k, lengths, units);
    }
}

/// For a wrong entry with a unit: another unit of its family it is right in, as
/// `(that unit's label, the unit asked's label, the option that would read it
/// so)`. `fits(ratio)` says whether the typed value is the kit's times `ratio` at
/// every state checked.
pub fn right_in(
    kind: Kind,
    lengths: Units,
    units: &DynamicsUnits,
    fits: impl Fn(f64) -> bool,
) -> Option<(String, String, String)> {
    let family = kind.family()?;
    let asked = factor(kind, lengths, units);
    NAMED
        .iter()
        .filter(|(f, _, _)| *f == family)
        .map(|(_, name, u)| (*name, *u))
        .chain([("consistent", Unit::Consistent)])
        .find_map(|(name, u)| {
            let ratio = factor(kind, lengths, &units.with(family, u)) / asked;
            ((ratio - 1.0).abs() > 1e-9 && fits(ratio)).then(|| {
                (
                    u.label(kind, lengths),
                    units.unit(kind).label(kind, lengths),
                    format!("{}: \"{name}\"", family.key()),
                )
            })
        })
}

/// The units a student may type after an entry's number, each spelling:
/// longest first where one ends another (`N mm` before `N m`, `mm/s` before
/// `m/s`); an inertia's with the power of length it is for.
const TYPED: [(&str, Family, Unit, Option<u8>); 41] = [
    ("kgf·cm", Family::Torque, Unit::KilogramCentimetre, None),
    ("kgf cm", Family::Torque, Unit::KilogramCentimetre, None),
    ("kg·cm", Family::Torque, Unit::KilogramCentimetre, None),
    ("kg.cm", Family::Torque, Unit::KilogramCentimetre, None),
    ("kg cm", Family::Torque, Unit::KilogramCentimetre, None),
    ("kgfcm", Family::Torque, Unit::KilogramCentimetre, None),
    ("kgcm", Family::Torque, Unit::KilogramCentimetre, None),
    (
        "kg·mm^2",
        Family::Inertia,
        Unit::KilogramMillimetreSquared,
        Some(2),
    ),
    (
        "kg mm2",
        Family::Inertia,
        Unit::KilogramMillimetreSquared,
        Some(2),
    ),
    (
        "kg·mm²",
        Family::Inertia,
        Unit::KilogramMillimetreSquared,
        Some(2),
    ),
    (
        "kg mm²",
        Family::Inertia,
        Unit::KilogramMillimetreSquared,
        Some(2),
    ),
    (
        "kg mm^2",
        Family::Inertia,
        Unit::KilogramMillimetreSquared,
        Some(2),
    ),
    (
        "kg·m^2",
        Family::Inertia,
        Unit::KilogramMetreSquared,
        Some(2),
    ),
    (
        "kg m2",
        Family::Inertia,
        Unit::KilogramMetreSquared,
        Some(2),
    ),
    (
        "kg·m²",
        Family::Inertia,
        Unit::KilogramMetreSquared,
        Some(2),
    ),
    (
        "kg m²",
        Family::Inertia,
        Unit::KilogramMetreSquared,
        Some(2),
    ),
    (
        "kg m^2",
        Family::Inertia,
        Unit::KilogramMetreSquared,
        Some(2),
    ),
    (
        "mm/s²",
        Family::Acceleration,
        Unit::MillimetrePerSecondSquared,
        None,
    ),
    (
        "mm/s^2",
        Family::Acceleration,
        Unit::MillimetrePerSecondSquared,
        None,
    ),
    (
        "mm/s2",
        Family::Acceleration,
        Unit::MillimetrePerSecondSquared,
        None,
    ),
    (
        "m/s²",
        Family::Acceleration,
        Unit::MetrePerSecondSquared,
        None,
    ),
    (
        "m/s^2",
        Family::Acceleration,
        Unit::MetrePerSecondSquared,
        None,
    ),
    (
        "m/s2",
        Family::Acceleration,
        Unit::MetrePerSecondSquared,
        None,
    ),
    ("mm/s", Family::Velocity, Unit::MillimetrePerSecond, None),
    ("m/s", Family::Velocity, Unit::MetrePerSecond, None),
    ("N*mm", Family::Torque, Unit::NewtonMillimetre, None),
    ("N·mm", Family::Torque, Unit::NewtonMillimetre, None),
    ("N mm", Family::Torque, Unit::NewtonMillimetre, None),
    ("N.mm", Family::Torque, Unit::NewtonMillimetre, None),
    ("Nmm", Family::Torque, Unit::NewtonMillimetre, None),
    ("N*m", Family::Torque, Unit::NewtonMetre, None),
    ("N·m", Family::Torque, Unit::NewtonMetre, None),
    ("N m", Family::Torque, Unit::NewtonMetre, None),
    ("N.m", Family::Torque, Unit::NewtonMetre, None),
    ("Nm", Family::Torque, Unit::NewtonMetre, None),
    (
        "kg·mm",
        Family::Inertia,
        Unit::KilogramMillimetreSquared,
        Some(1),
    ),
    (
        "kg mm",
        Family::Inertia,
        Unit::KilogramMillimetreSquared,
        Some(1),
    ),
    ("kg·m", Family::Inertia, Unit::KilogramMetreSquared, Some(1)),
    ("kg m", Family::Inertia, Unit::KilogramMetreSquared, Some(1)),
    ("kg", Family::Inertia, Unit::KilogramMetreSquared, Some(0)),
    ("N", Family::Force, Unit::Newton, None),
];

/// Whether `head` ends with a number (`2.4`, `1e-3`) or a bracket, not a name
/// that ends in digits (`qd1`): what a unit may follow.
fn follows_value(head: &str) -> bool {
    let Some(last) = head.chars().last() else {
        return false;
    };
    if matches!(last, ')' | '}' | ']') {
        return true;
    }
    // The number's mantissa and exponent, read backwards.
    let bytes = head.as_bytes();
    let mut k = bytes.len();
    let digits = |k: &mut usize| {
        let end = *k;
        while *k > 0 && (bytes[*k - 1].is_ascii_digit() || bytes[*k - 1] == b'.') {
            *k -= 1;
        }
        end - *k
    };
    if digits(&mut k) == 0 {
        return false;
    }
    // An exponent: digits, a sign perhaps, an e, then the mantissa's digits.
    let mut e = k;
    if e > 0 && matches!(bytes[e - 1], b'+' | b'-') {
        e -= 1;
    }
    if e > 0 && matches!(bytes[e - 1], b'e' | b'E') {
        let mut m = e - 1;
        if digits(&mut m) > 0 {
            k = m;
        }
    }
    k == 0 || !(bytes[k - 1].is_ascii_alphanumeric() || bytes[k - 1] == b'_')
}

/// A unit typed after an entry's number (`0.5685 N m`, `58 kg cm`, `2.4 N`,
/// `9.81 m/s²`): the entry's text without it, and what to multiply its value by to
/// have it in the units asked. `Ok(None)` if no unit is typed; an error names a
/// unit that does not fit the entry (a torque's unit on a force).
pub fn typed_unit(
    text: &str,
    kind: Kind,
    lengths: Units,
    units: &DynamicsUnits,
) -> Result<Option<(usize, f64)>, String> {
    let body = text.trim_end();
    for (suffix, family, unit, power) in TYPED {
        let Some(before) = body.strip_suffix(suffix) else {
            continue;
        };
        // A unit follows a number or a bracket, after a space or not (`2.4N`,
        // `(a + b) N`); `qd1 N` or `+ N` are no units.
        let head = before.trim_end();
        if !follows_value(head) {
            continue;
        }
        let what = kind.family().map_or(
            "not one with a unit of its own (a velocity, acceleration, force, torque or mass-matrix entry)",
            Family::what,
        );
        let fits_power = match (kind, power) {
            (Kind::Inertia(r), Some(p)) => r == p,
            _ => true,
        };
        if kind.family() != Some(family) || !fits_power {
            let entry = if kind.family() == Some(family) {
                format!("{what} in {}", Unit::Consistent.label(kind, Units::Metre))
            } else {
                what.to_string()
            };
            return Err(format!(
                "the unit {suffix} is {}'s, but this entry is {entry}",
                family.what()
            ));
        }
        let ratio = factor(kind, lengths, units) / factor(kind, lengths, &units.with(family, unit));
        return Ok(Some((head.len(), ratio)));
    }
    Ok(None)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_unit_follows_a_number_or_a_bracket_not_a_name() {
        for head in ["2.4", "1e-3", "2.5E+2", "(a + b)", "x]", "3 * 2"] {
            assert!(follows_value(head), "{head}");
        }
        for head in ["qd1", "a_2", "+", "", "m2", "theta_1e3"] {
            assert!(!follows_value(head), "{head}");
        }
        // Typed after a number, not after a name.
        let units = DynamicsUnits::default();
        assert!(typed_unit("2.4 N", Kind::Force, Units::Metre, &units)
            .unwrap()
            .is_some());
        assert!(typed_unit("qd1 N", Kind::Force, Units::Metre, &units)
            .unwrap()
            .is_none());
        // The spellings an option takes, typed after a number too.
        for (text, kind) in [
            ("2 N*m", Kind::Torque),
            ("2 kg.cm", Kind::Torque),
            ("0.01 kg m2", Kind::Inertia(2)),
            ("0.01 kg·m^2", Kind::Inertia(2)),
            ("3 mm/s2", Kind::Acceleration),
        ] {
            assert!(
                typed_unit(text, kind, Units::Metre, &units)
                    .unwrap()
                    .is_some(),
                "{text}"
            );
        }
    }
}
