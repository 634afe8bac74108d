//! Per-student variants of an exercise: each student's own state, drawn from
//! ranges the instructor gives, so that no two students share the numbers of
//! an item asked at the state.
//!
//! ```text
//! "variants": { "q":   [[-0.5, 0.5], [0.2, 1.2], null, [0, 0.8], null],   // SI, per joint
//!               "qd":  [[-1, 1], ...],                                      // optional
//!               "qdd": [[-2, 2], ...] }                                     // optional
//! ```
//!
//! A `null` range keeps the exercise's own value for that joint. A student's
//! variant is drawn from a seed made of the exercise's link and the student's
//! ID (case and spaces do not count), so it is the same on the student's page
//! and the instructor's, on any machine, and needs no server. Each value is
//! rounded to whole degrees (whole millimetres for a sliding joint; per
//! second and per second squared for rates and accelerations), so a student
//! working by hand reads it exactly, and kept inside its range and the joint's
//! limits.

use fnv::FnvHasher;
use serde_json::{json, Value};
use std::hash::Hasher;

use super::fields::{describe, numbers, Object};
use super::JointState;
use crate::model::{JointType, Model};

/// The ranges a student's state is drawn from: per joint, `None` to keep the
/// exercise's value.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Variants {
    /// Joint values, SI (rad, or m).
    pub q: Vec<Option<(f64, f64)>>,
    /// Joint rates.
    pub qd: Vec<Option<(f64, f64)>>,
    /// Joint accelerations.
    pub qdd: Vec<Option<(f64, f64)>>,
}

/// The seed's first words: the form of the draw.
const SEED_V1: &[u8] = b"littlera-variant/1\0";

impl Variants {
    /// Reads `{ q?, qd?, qdd? }`, each an array of `[lo, hi]` or `null` per joint.
    pub fn read(v: &Value, place: &str, model: &Model) -> Result<Variants, String> {
        let o = Object::read(v, place, &["q", "qd", "qdd"])?;
        let n = model.dof();
        let ranges = |key: &str| -> Result<Vec<Option<(f64, f64)>>, String> {
            let Some(list) = o.get(key) else {
                return Ok(vec![None; n]);
            };
            let Value::Array(items) = list else {
                return Err(format!(
                    "{}: expected an array of [lo, hi] or null, one per joint, got {}",
                    o.place(key),
                    describe(list)
                ));
            };
            if items.len() != n {
                return Err(format!(
                    "{}: {} entries but {} has {n} joints",
                    o.place(key),
                    items.len(),
                    model.name
                ));
            }
            items
                .iter()
                .enumerate()
                .map(|(i, r)| {
                    let at = format!("{}[{i}]", o.place(key));
                    if r.is_null() {
                        return Ok(None);
                    }
                    let pair = numbers(r, &at, Some(2))?;
                    if pair[0] > pair[1] {
                        return Err(format!(
                            "{at}: the low end {} is above the high end {}",
                            pair[0], pair[1]
                        ));
                    }
                    Ok(Some((pair[0], pair[1])))
                })
                .collect()
        };
        let out = Variants {
            q: ranges("q")?,
            qd: ranges("qd")?,
            qdd: ranges("qdd")?,
        };
        for (i, r) in out.q.iter().enumerate() {
            let j = &model.joints[i];
            if let Some((lo, hi)) = r {
                if *hi < j.lower || *lo > j.upper {
                    return Err(format!(
                        "{}.q[{i}]: the range [{lo}, {hi}] lies outside joint {}'s limits [{}, {}]",
                        place,
                        i + 1,
                        j.lower,
                        j.upper
                    ));
                }
            }
        }
        Ok(out)
    }

    /// The JSON [`Variants::read`] reads.
    #[must_use]
    pub fn to_json(&self) -> Value {
        let list = |v: &[Option<(f64, f64)>]| -> Value {
            v.iter()
                .map(|r| r.map_or(Value::Null, |(lo, hi)| json!([lo, hi])))
                .collect()
        };
        let mut out = json!({});
        for (key, v) in [("q", &self.q), ("qd", &self.qd), ("qdd", &self.qdd)] {
            if v.iter().any(Option::is_some) {
                out[key] = list(v);
            }
        }
        out
    }

    /// Student `id`'s state: `base` (the exercise's) with each ranged value
    /// drawn. `link` is the exercise's link, so another exercise draws anew.
    #[must_use]
    pub fn draw(&self, model: &Model, base: &JointState, link: &str, id: &str) -> JointState {
        let mut h = FnvHasher::default();
        h.write(SEED_V1);
        h.write(link.as_bytes());
        h.write(b"\0");
        h.write(normalise_id(id).as_bytes());
        let mut rng = fastrand::Rng::with_seed(h.finish());
        let mut pick = |ranges: &[Option<(f64, f64)>], base: &[f64], limits: bool| -> Vec<f64> {
            base.iter()
                .enumerate()
                .map(|(i, &b)| {
                    // Every joint draws, ranged or not, so one range changed
                    // leaves the other joints' values as they were.
                    let u = rng.f64();
                    let Some((lo, hi)) = ranges.get(i).copied().flatten() else {
                        return b;
                    };
                    let j = &model.joints[i];
                    let (lo, hi) = if limits {
                        (lo.max(j.lower), hi.min(j.upper))
                    } else {
                        (lo, hi)
                    };
                    round_in(lo + u * (hi - lo), lo, hi, unit(j.kind))
                })
                .collect()
        };
        JointState {
            q: pick(&self.q, &base.q, true),
            qd: pick(&self.qd, &base.qd, false),
            qdd: pick(&self.qdd, &base.qdd, false),
        }
    }
}

/// A student's ID as it counts: spaces collapsed, case ignored.
#[must_use]
pub fn normalise_id(id: &str) -> String {
    id.split_whitespace()
        .collect::<Vec<_>>()
        .join(" ")
        .to_lowercase()
}

/// What a drawn value is rounded to: one degree, or one millimetre.
fn unit(kind: JointType) -> f64 {
    match kind {
        JointType::Revolute => 1f64.to_radians(),
        JointType::Prismatic => 1e-3,
    }
}

/// `x` rounded to a whole number of `step`, inside `[lo, hi]` (the nearest
/// multiple inside; `x` itself if no multiple lies inside).
fn round_in(x: f64, lo: f64, hi: f64, step: f64) -> f64 {
    let r = (x / step).round() * step;
    if r >= lo && r <= hi {
        return r;
    }
    let inside = if r < lo {
        (lo / step).ceil() * step
    } else {
        (hi / step).floor() * step
    };
    if inside >= lo && inside <= hi {
        inside
    } else {
        x
    }
}
