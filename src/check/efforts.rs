//! The units of forces and torques in an answer, chosen apart from lengths.
//!
//! A check computes every quantity on the arm scaled to the answer's length
//! unit, so a force comes out in kg·mm/s² (mN) and a torque in kg·mm²/s²
//! (µN·m) when lengths are in mm: consistent for a formula, but no textbook
//! writes numbers so. A course writes torques in N·m, N·mm or, as the LittleRA
//! document sizes its servos, kg·cm (kilogram-force centimetres), and forces
//! in N. The options `torque` and `force` say which; absent, the unit
//! consistent with the lengths stays (kg·m²/s² is N·m, kg·m/s² is N, so for
//! lengths in m nothing changes).
//!
//! Each entry of a quantity is a force, a torque or neither ([`kinds`]):
//! ⁱFᵢ and ⁱfᵢ are forces, ⁱNᵢ and ⁱnᵢ torques, and τᵢ and gᵢ(q) a torque at
//! a revolute joint and a force at a prismatic one (Craig (6.53)).

use super::quantity::{breakdown, step_index, Matrix, Quantity};
use super::states::{JointState, Units};
use crate::model::{JointType, Model};
use crate::Data;

/// What an entry is, for its unit.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// Not a force or a torque: its unit follows the lengths (or has none).
    Other,
    /// A force.
    Force,
    /// A torque (a moment).
    Torque,
}

/// The unit of the torques in an answer.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum TorqueUnit {
    /// kg·(length unit)²/s²: N·m for lengths in m, µN·m for mm.
    #[default]
    Consistent,
    /// N·m.
    NewtonMetre,
    /// N·mm.
    NewtonMillimetre,
    /// kg·cm, kilogram-force centimetres (servo datasheets, the LittleRA document).
    KilogramCentimetre,
}

/// The unit of the forces in an answer.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum ForceUnit {
    /// kg·(length unit)/s²: N for lengths in m, mN for mm.
    #[default]
    Consistent,
    /// N.
    Newton,
}

/// Standard gravity, m/s², the kilogram-force's (CGPM 1901).
const STANDARD_GRAVITY: f64 = 9.80665;

impl TorqueUnit {
    /// The names an option takes, each unit's first as it is written back.
    pub const NAMES: [(&'static str, TorqueUnit); 4] = [
        ("N m", TorqueUnit::NewtonMetre),
        ("N mm", TorqueUnit::NewtonMillimetre),
        ("kg cm", TorqueUnit::KilogramCentimetre),
        ("consistent", TorqueUnit::Consistent),
    ];

    /// The unit an option names (`"N m"`, `"N·m"`, `"Nm"`, `"kg cm"`, ...).
    #[must_use]
    pub fn from_name(name: &str) -> Option<TorqueUnit> {
        // The names of [`TorqueUnit::NAMES`], however spaced or dotted, and kgf·cm.
        let key = squeeze(name);
        if key == "kgfcm" {
            return Some(TorqueUnit::KilogramCentimetre);
        }
        Self::NAMES
            .iter()
            .find(|(n, _)| squeeze(n) == key)
            .map(|(_, u)| *u)
    }

    /// Its name as an option writes it.
    #[must_use]
    pub fn name(self) -> &'static str {
        Self::NAMES
            .iter()
            .find(|(_, u)| *u == self)
            .map_or("consistent", |(n, _)| n)
    }

    /// N·m per unit.
    fn newton_metres(self, lengths: Units) -> f64 {
        match self {
            TorqueUnit::Consistent => lengths.per_metre().powi(-2),
            TorqueUnit::NewtonMetre => 1.0,
            TorqueUnit::NewtonMillimetre => 1e-3,
            TorqueUnit::KilogramCentimetre => STANDARD_GRAVITY * 1e-2,
        }
    }
}

impl ForceUnit {
    /// The unit an option names (`"N"`, or `"consistent"`).
    #[must_use]
    pub fn from_name(name: &str) -> Option<ForceUnit> {
        match squeeze(name).as_str() {
            "n" => Some(ForceUnit::Newton),
            "consistent" => Some(ForceUnit::Consistent),
            _ => None,
        }
    }

    /// Its name as an option writes it.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            ForceUnit::Consistent => "consistent",
            ForceUnit::Newton => "N",
        }
    }

    /// N per unit.
    fn newtons(self, lengths: Units) -> f64 {
        match self {
            ForceUnit::Consistent => 1.0 / lengths.per_metre(),
            ForceUnit::Newton => 1.0,
        }
    }
}

/// A unit's name without spaces, dots or case: `N·m` is `nm`.
fn squeeze(name: &str) -> String {
    name.chars()
        .filter(|c| !c.is_whitespace() && !matches!(c, '·' | '.' | '*' | '⋅'))
        .flat_map(char::to_lowercase)
        .collect()
}

/// The kind of every entry of `quantity` on `model`, row by row (its full shape).
#[must_use]
pub fn kinds(quantity: &Quantity, model: &Model, data: &mut Data) -> Vec<Kind> {
    let (rows, cols) = quantity.shape(model);
    let per_joint = |model: &Model| -> Vec<Kind> {
        model
            .joints
            .iter()
            .map(|j| match j.kind {
                JointType::Revolute => Kind::Torque,
                JointType::Prismatic => Kind::Force,
            })
            .collect()
    };
    match quantity {
        Quantity::Tau | Quantity::Gravity => per_joint(model),
        Quantity::Rne(item) => {
            let b = breakdown(model, data, &JointState::zero(model.dof()));
            let Some(step) = step_index(&b, item).map(|k| &b.steps[k]) else {
                return vec![Kind::Other; rows * cols];
            };
            let kind = match step.quantity.name() {
                "F" | "f" => Kind::Force,
                "N" | "n" => Kind::Torque,
                "tau" => per_joint(model)[step.link - 1],
                _ => Kind::Other,
            };
            vec![kind; rows * cols]
        }
        _ => vec![Kind::Other; rows * cols],
    }
}

/// How many of the chosen unit one unit consistent with `lengths` makes, for
/// an entry of `kind`.
#[must_use]
pub fn factor(kind: Kind, lengths: Units, torque: TorqueUnit, force: ForceUnit) -> f64 {
    match kind {
        Kind::Other => 1.0,
        Kind::Torque => {
            TorqueUnit::Consistent.newton_metres(lengths) / torque.newton_metres(lengths)
        }
        Kind::Force => ForceUnit::Consistent.newtons(lengths) / force.newtons(lengths),
    }
}

/// `m` (computed in units consistent with `lengths`) in the chosen units,
/// entry by entry.
pub fn convert(
    m: &mut Matrix,
    kinds: &[Kind],
    lengths: Units,
    torque: TorqueUnit,
    force: ForceUnit,
) {
    for (v, k) in m.values.iter_mut().zip(kinds) {
        *v *= factor(*k, lengths, torque, force);
    }
}

impl TorqueUnit {
    /// The unit as a message names it: `N m`, `kg cm`, `kg mm²/s² (µN m)`.
    #[must_use]
    pub fn label(self, lengths: Units) -> &'static str {
        match (self, lengths) {
            (TorqueUnit::Consistent, Units::Metre) | (TorqueUnit::NewtonMetre, _) => "N m",
            (TorqueUnit::Consistent, Units::Millimetre) => "kg mm²/s² (µN m)",
            (TorqueUnit::NewtonMillimetre, _) => "N mm",
            (TorqueUnit::KilogramCentimetre, _) => "kg cm",
        }
    }
}

impl ForceUnit {
    /// The unit as a message names it: `N`, `kg mm/s² (mN)`.
    #[must_use]
    pub fn label(self, lengths: Units) -> &'static str {
        match (self, lengths) {
            (ForceUnit::Consistent, Units::Millimetre) => "kg mm/s² (mN)",
            _ => "N",
        }
    }
}

/// For a wrong force or torque entry: another unit it is right in, as
/// `(that unit's label, the unit asked's label, the option that would read it
/// so)`. `fits(ratio)` says whether the typed value is the kit's times
/// `ratio` at every state checked.
pub fn right_in(
    kind: Kind,
    lengths: Units,
    torque: TorqueUnit,
    force: ForceUnit,
    fits: impl Fn(f64) -> bool,
) -> Option<(&'static str, &'static str, String)> {
    let found = |ratio: f64| (ratio - 1.0).abs() > 1e-9 && fits(ratio);
    match kind {
        Kind::Other => None,
        Kind::Torque => TorqueUnit::NAMES.iter().find_map(|(name, u)| {
            let ratio = factor(kind, lengths, *u, force) / factor(kind, lengths, torque, force);
            found(ratio).then(|| {
                (
                    u.label(lengths),
                    torque.label(lengths),
                    format!("torque: \"{name}\""),
                )
            })
        }),
        Kind::Force => [ForceUnit::Newton, ForceUnit::Consistent]
            .into_iter()
            .find_map(|u| {
                let ratio = factor(kind, lengths, torque, u) / factor(kind, lengths, torque, force);
                found(ratio).then(|| {
                    (
                        u.label(lengths),
                        force.label(lengths),
                        format!("force: \"{}\"", u.name()),
                    )
                })
            }),
    }
}

/// A unit typed after an entry's number (`0.5685 N m`, `58 kg cm`, `2.4 N`):
/// the entry's text without it, and what to multiply its value by to have it
/// in the units asked. `Ok(None)` if no unit is typed; an error names a unit
/// that does not fit the entry (a torque's unit on a force).
pub fn typed_unit(
    text: &str,
    kind: Kind,
    lengths: Units,
    torque: TorqueUnit,
    force: ForceUnit,
) -> Result<Option<(usize, f64)>, String> {
    // Longest first, so `N mm` is not read as `N m` and a trailing `m`.
    const SUFFIXES: [(&str, Kind, Option<TorqueUnit>); 15] = [
        ("kgf·cm", Kind::Torque, Some(TorqueUnit::KilogramCentimetre)),
        ("kgf cm", Kind::Torque, Some(TorqueUnit::KilogramCentimetre)),
        ("kg·cm", Kind::Torque, Some(TorqueUnit::KilogramCentimetre)),
        ("kg cm", Kind::Torque, Some(TorqueUnit::KilogramCentimetre)),
        ("kgfcm", Kind::Torque, Some(TorqueUnit::KilogramCentimetre)),
        ("kgcm", Kind::Torque, Some(TorqueUnit::KilogramCentimetre)),
        ("N·mm", Kind::Torque, Some(TorqueUnit::NewtonMillimetre)),
        ("N mm", Kind::Torque, Some(TorqueUnit::NewtonMillimetre)),
        ("N.mm", Kind::Torque, Some(TorqueUnit::NewtonMillimetre)),
        ("Nmm", Kind::Torque, Some(TorqueUnit::NewtonMillimetre)),
        ("N·m", Kind::Torque, Some(TorqueUnit::NewtonMetre)),
        ("N m", Kind::Torque, Some(TorqueUnit::NewtonMetre)),
        ("N.m", Kind::Torque, Some(TorqueUnit::NewtonMetre)),
        ("Nm", Kind::Torque, Some(TorqueUnit::NewtonMetre)),
        ("N", Kind::Force, None),
    ];
    let body = text.trim_end();
    for (suffix, unit_kind, unit) in SUFFIXES {
        let Some(before) = body.strip_suffix(suffix) else {
            continue;
        };
        // A unit follows a number or a bracket, after a space or not (`2.4N`,
        // `(a + b) N`); `qd1 N` or `+ N` are no units.
        let head = before.trim_end();
        let follows_value = head
            .chars()
            .last()
            .is_some_and(|c| c.is_ascii_digit() || matches!(c, ')' | '}' | ']' | '.'));
        if !follows_value {
            continue;
        }
        if unit_kind != kind {
            let what = |k: Kind| match k {
                Kind::Torque => "a torque",
                Kind::Force => "a force",
                Kind::Other => "neither a force nor a torque",
            };
            return Err(format!(
                "the unit {suffix} is {}'s, but this entry is {}",
                what(unit_kind),
                what(kind)
            ));
        }
        let ratio = match unit {
            Some(u) => factor(kind, lengths, torque, force) / factor(kind, lengths, u, force),
            None => {
                factor(kind, lengths, torque, force)
                    / factor(kind, lengths, torque, ForceUnit::Newton)
            }
        };
        return Ok(Some((head.len(), ratio)));
    }
    Ok(None)
}
