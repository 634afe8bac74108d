//! Per-student variants of an exercise: each student's own state, drawn from
//! ranges the instructor gives, so that no two students share the numbers of
//! an item asked at the state.
//!
//! ```text
//! "variants": { "q":   [[-0.5, 0.5], [0.2, 1.2], null, [0, 0.8], null],   // SI, per joint
//!               "qd":  [[-1, 1], ...],                                      // optional
//!               "qdd": [[-2, 2], ...],                                      // optional
//!               "targetJoints": [[-0.2, 0.2], [-0.2, 0.2], null, ...] }    // optional
//! ```
//!
//! A `null` range keeps the exercise's own value for that joint. `targetJoints`
//! gives each inverse-kinematics item a target of each student's own: the tool's
//! pose at the joint values that reach the item's target, each moved by an offset
//! drawn from its range (whole degrees or millimetres, each item drawn apart). A
//! target moved in joint space stays one the arm reaches, which a target moved in
//! space need not be: a five-axis arm cannot keep an approach axis while its base
//! turns. A student's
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
use crate::ik::{IkOptions, Status, Target};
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
    /// Offsets of the joint values an inverse-kinematics target is the pose of.
    pub target_joints: Vec<Option<(f64, f64)>>,
}

/// The seed's first words: the form of the draw.
const SEED_V1: &[u8] = b"littlera-variant/1\0";
/// The seed's first words for a target's draw.
const SEED_TARGET_V1: &[u8] = b"littlera-variant-target/1\0";

impl Variants {
    /// Reads `{ q?, qd?, qdd?, targetJoints? }`, each an array of `[lo, hi]` or
    /// `null` per joint.
    pub fn read(v: &Value, place: &str, model: &Model) -> Result<Variants, String> {
        let o = Object::read(v, place, &["q", "qd", "qdd", "targetJoints"])?;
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
            target_joints: ranges("targetJoints")?,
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
        for (key, v) in [
            ("q", &self.q[..]),
            ("qd", &self.qd[..]),
            ("qdd", &self.qdd[..]),
            ("targetJoints", &self.target_joints[..]),
        ] {
            if v.iter().any(Option::is_some) {
                out[key] = list(v);
            }
        }
        out
    }

    /// Whether the joint state varies (`q`, `qd` or `qdd` has a range).
    #[must_use]
    pub fn varies_state(&self) -> bool {
        [&self.q, &self.qd, &self.qdd]
            .iter()
            .any(|v| v.iter().any(Option::is_some))
    }

    /// Student `id`'s target for inverse-kinematics item `item` (0-based) of the
    /// exercise of `link`: the tool's pose (in `base`'s mode) at the joint values
    /// that reach `base`, each moved by an offset drawn from `target_joints`
    /// (whole degrees, or millimetres, inside the joint's limits), so it is
    /// reachable by construction; `base` itself without ranges or if `base` is
    /// not reached.
    #[must_use]
    pub fn draw_target(
        &self,
        model: &Model,
        base: &Target,
        link: &str,
        id: &str,
        item: usize,
    ) -> Target {
        if self.target_joints.iter().all(Option::is_none) {
            return *base;
        }
        let Ok(reached) = crate::ik::solve(model, base, &IkOptions::default()) else {
            return *base;
        };
        if reached.status != Status::Reached {
            return *base;
        }
        let mut h = FnvHasher::default();
        h.write(SEED_TARGET_V1);
        h.write(link.as_bytes());
        h.write(b"\0");
        h.write(normalise_id(id).as_bytes());
        h.write(&(item as u64).to_le_bytes());
        let mut rng = fastrand::Rng::with_seed(h.finish());
        let q: Vec<f64> = reached
            .q
            .iter()
            .enumerate()
            .map(|(i, &b)| {
                let u = rng.f64();
                let Some((lo, hi)) = self.target_joints.get(i).copied().flatten() else {
                    return b;
                };
                let j = &model.joints[i];
                let offset = round_in(lo + u * (hi - lo), lo, hi, unit(j.kind));
                (b + offset).clamp(j.lower, j.upper)
            })
            .collect();
        let mut t = Target::from_pose(base.mode, model, &q);
        t.position_weight = base.position_weight;
        t.orientation_weight = base.orientation_weight;
        t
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
