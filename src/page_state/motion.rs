//! The motion on the timeline: what the Motion panel plans (`arm.trajectory`,
//! `crate::trajectory`) and the instant it shows. Its three forms:
//!
//! - in the state, [`Motion`] (`state.motion`): the kind, the end joint vectors
//!   (SI), the duration and the time, and the tool's path as the panel sampled it
//!   (drawn by the 3D view, `crate::scene`; never in a link, the panel plans it
//!   again);
//! - in a link, `motion=quintic,2,0.5,0,0,0,0,0,0,60,-90,30,0`: the kind, the
//!   duration and the time (s), then the start's and the end's joint values as the
//!   page shows them (degrees, millimetres), see [`write_link`];
//! - in a widget's `motion` attribute, `quintic 0 0 0 0 0 to 0 60 -90 30 0 in 2 s`
//!   in the widget's `units` (a JSON spec the widget fetched by URL is written in
//!   these words first), see [`from_attribute`].
//!
//! The end of a `line` is the tool pose of `to` (the Cartesian line runs from the
//! start's tool pose to it), so every kind's ends are joint vectors a reader can
//! take from the current pose or an IK solution.

use serde::{Deserialize, Serialize};

use super::{from_display, numbers, to_display, Units};
use crate::kinematics::tool_pose;
use crate::model::{JointType, Model};
use crate::trajectory::{Motion as Plan, Pose, Spec as PlanSpec};

/// The kinds the timeline plans: the API's names (`arm.trajectory`'s `kind`).
pub const KINDS: [&str; 4] = ["quintic", "cubic", "lspb", "line"];

/// Durations the timeline takes, s (the API's range for `duration`).
pub const DURATIONS: (f64, f64) = (1e-3, 1e6);

/// The most path points the state carries (the panel samples fewer).
pub const MAX_PATH: usize = 2000;

/// A motion between two joint vectors, and the instant shown.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct Motion {
    /// `quintic`, `cubic`, `lspb` or `line` ([`KINDS`]).
    pub kind: String,
    /// The start's joint values, SI.
    pub from: Vec<f64>,
    /// The end's joint values, SI (for `line`, the end's tool pose is the goal).
    pub to: Vec<f64>,
    /// How long the motion takes, s.
    pub duration: f64,
    /// The instant shown, s, in `0..=duration`.
    #[serde(default)]
    pub time: f64,
    /// The tool's path, base frame, m, as planned (drawn by the 3D view): x, y, z
    /// of each point in turn (a flat list, as `arm.trajectory`'s `tool`).
    #[serde(default)]
    pub path: Vec<f64>,
}

impl Motion {
    /// What `arm.trajectory` plans for the motion on `model` (the default number of
    /// samples): the kind between the two joint vectors, a line to the tool's pose
    /// at `to` (Craig 7.5), an LSPB of the duration alone.
    #[must_use]
    pub fn spec(&self, model: &Model) -> PlanSpec {
        let (from, to, duration) = (self.from.clone(), self.to.clone(), self.duration);
        PlanSpec::new(match self.kind.as_str() {
            "cubic" => Plan::Cubic {
                from,
                to,
                duration,
                from_velocity: None,
                to_velocity: None,
            },
            "lspb" => Plan::Lspb {
                from,
                to,
                velocity: None,
                acceleration: None,
                duration: Some(duration),
            },
            "line" => {
                let end = tool_pose(model, &to);
                Plan::Line {
                    from,
                    to: Pose {
                        position: end.translation,
                        rotation: Some(end.matrix3),
                    },
                    duration,
                }
            }
            _ => Plan::quintic(from, to, duration),
        })
    }

    /// Makes the motion fit `model` and says what it changed; `Err` when it
    /// cannot fit (an unknown kind, ends of the wrong length or not finite, a
    /// duration out of range): the state drops it.
    pub fn fit(&mut self, model: &Model) -> Result<Vec<String>, String> {
        let n = model.dof();
        if !KINDS.contains(&self.kind.as_str()) {
            return Err(format!(
                "motion.kind: {:?} is not one of {}",
                self.kind,
                KINDS.join(", ")
            ));
        }
        for (key, v) in [("from", &self.from), ("to", &self.to)] {
            if v.len() != n {
                return Err(format!(
                    "motion.{key}: {} values but {} has {n} joints",
                    v.len(),
                    model.name
                ));
            }
            if let Some(i) = v.iter().position(|x| !x.is_finite()) {
                return Err(format!("motion.{key}[{i}]: not a finite number"));
            }
        }
        let (lo, hi) = DURATIONS;
        if !(self.duration.is_finite() && (lo..=hi).contains(&self.duration)) {
            return Err(format!("motion.duration: expected {lo} to {hi} s"));
        }
        let mut problems = Vec::new();
        for (key, v) in [("from", &mut self.from), ("to", &mut self.to)] {
            for (i, (x, (lo, hi))) in v.iter_mut().zip(model.limits()).enumerate() {
                if *x < lo - 1e-12 || *x > hi + 1e-12 {
                    problems.push(format!(
                        "motion.{key}[{i}]: outside joint {}'s limits, moved to the nearest",
                        i + 1
                    ));
                }
                *x = x.clamp(lo, hi);
            }
        }
        if !self.time.is_finite() {
            problems.push("motion.time: not a finite number".into());
            self.time = 0.0;
        }
        self.time = self.time.clamp(0.0, self.duration);
        if self.path.len() > 3 * MAX_PATH
            || self.path.len() % 3 != 0
            || self.path.iter().any(|x| !x.is_finite())
        {
            self.path.clear(); // the panel plans it again
        }
        Ok(problems)
    }
}

/// The link's text of `m` (see the module's doc).
#[must_use]
pub fn write_link(m: &Motion, model: &Model, short: fn(f64) -> String) -> String {
    let mut parts = vec![m.kind.clone(), short(m.duration), short(m.time)];
    for v in [&m.from, &m.to] {
        for (x, j) in v.iter().zip(&model.joints) {
            parts.push(short(to_display(*x, j.kind, Units::MmDeg)));
        }
    }
    parts.join(",")
}

/// The motion of a link's text, whole or an error.
pub fn read_link(text: &str, model: &Model) -> Result<Motion, String> {
    let n = model.dof();
    let what = format!(
        "expected a kind ({}), the duration and the time (s), then {} joint values",
        KINDS.join(", "),
        2 * n
    );
    let (kind, rest) = text.split_once(',').ok_or_else(|| what.clone())?;
    let v = numbers(rest).ok_or_else(|| what.clone())?;
    if v.len() != 2 + 2 * n {
        return Err(what);
    }
    let kinds: Vec<JointType> = model.joints.iter().map(|j| j.kind).collect();
    let joints = |s: &[f64]| -> Vec<f64> {
        s.iter()
            .zip(&kinds)
            .map(|(&x, &k)| from_display(x, k, Units::MmDeg))
            .collect()
    };
    let mut m = Motion {
        kind: kind.to_string(),
        from: joints(&v[2..2 + n]),
        to: joints(&v[2 + n..]),
        duration: v[0],
        time: v[1],
        path: Vec::new(),
    };
    m.fit(model)?;
    Ok(m)
}

/// The motion of a widget's `motion` attribute: `KIND FROM... to TO... in T [s]`
/// with joint values in `units`, or a spec's JSON `{ kind, from, to, duration }`
/// in SI (what the widget fetched from the attribute's URL; other fields, an
/// `arm.trajectory` spec's, are left to it).
pub fn from_attribute(text: &str, units: Units, model: &Model) -> Result<Motion, String> {
    let text = text.trim();
    if text.starts_with('{') {
        let mut m = from_json(text, model)?;
        m.fit(model)?;
        return Ok(m);
    }
    let mut m = {
        let form =
            "expected “KIND q… to q… in T s”, e.g. “quintic 0 0 0 0 0 to 0 60 -90 30 0 in 2 s”";
        let (kind, rest) = text.split_once(char::is_whitespace).ok_or(form)?;
        let (from, rest) = rest.split_once(" to ").ok_or(form)?;
        let (to, duration) = rest.split_once(" in ").ok_or(form)?;
        let duration = duration.trim();
        let duration = duration.strip_suffix('s').unwrap_or(duration).trim();
        let joints = |t: &str, key: &str| {
            super::joint_values(t, units, model).map_err(|e| format!("{key}: {e}"))
        };
        Motion {
            kind: kind.to_string(),
            from: joints(from, "the start")?,
            to: joints(to, "the end")?,
            duration: duration
                .parse::<f64>()
                .map_err(|_| format!("the duration: “{duration}” is not a number of seconds"))?,
            time: 0.0,
            path: Vec::new(),
        }
    };
    m.fit(model)?;
    Ok(m)
}

/// A motion from a spec's JSON `{ kind, from, to, duration }`, SI.
fn from_json(text: &str, model: &Model) -> Result<Motion, String> {
    let v: serde_json::Value = serde_json::from_str(text).map_err(|e| format!("not JSON ({e})"))?;
    let n = model.dof();
    let joints = |key: &str| -> Result<Vec<f64>, String> {
        let values: Option<Vec<f64>> = v[key]
            .as_array()
            .filter(|a| a.len() == n)
            .and_then(|a| a.iter().map(serde_json::Value::as_f64).collect());
        values
            .filter(|x| x.iter().all(|x| x.is_finite()))
            .ok_or_else(|| format!("{key}: expected {n} numbers (SI)"))
    };
    let (Some(kind), Some(duration)) = (v["kind"].as_str(), v["duration"].as_f64()) else {
        return Err("expected { kind, from, to, duration }".into());
    };
    Ok(Motion {
        kind: kind.to_string(),
        from: joints("from")?,
        to: joints("to")?,
        duration,
        time: 0.0,
        path: Vec::new(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::presets;

    #[test]
    fn the_widget_reads_a_motion_spec_in_json_si() {
        let arm = presets::littlera();
        let json = r#"{ "kind": "quintic", "from": [0, 0, 0, 0, 0], "to": [0, 1, -1.5, 0.5, 0], "duration": 2, "samples": 51 }"#;
        let m = from_attribute(json, Units::MmDeg, &arm).unwrap();
        assert_eq!((m.kind.as_str(), m.duration), ("quintic", 2.0));
        assert_eq!(
            m.to,
            vec![0.0, 1.0, -1.5, 0.5, 0.0],
            "SI whatever the units"
        );
        for (text, why) in [
            ("{ \"kind\": \"quintic\" ", "not JSON"),
            (
                r#"{ "kind": "quintic", "from": [0, 0], "to": [0, 0, 0, 0, 0], "duration": 1 }"#,
                "from: expected 5 numbers (SI)",
            ),
            (
                r#"{ "from": [0, 0, 0, 0, 0] }"#,
                "expected { kind, from, to, duration }",
            ),
            (
                r#"{ "kind": "spin", "from": [0, 0, 0, 0, 0], "to": [0, 0, 0, 0, 0], "duration": 1 }"#,
                "motion.kind",
            ),
        ] {
            let e = from_attribute(text, Units::MmDeg, &arm).unwrap_err();
            assert!(e.contains(why), "{text}: {e}");
        }
    }

    #[test]
    fn the_widget_reads_the_motion_in_words() {
        let arm = presets::littlera();
        let words = "quintic 0 0 0 0 0 to 0 60 -90 30 0 in 2 s";
        let m = from_attribute(words, Units::MmDeg, &arm).unwrap();
        assert_eq!((m.kind.as_str(), m.duration, m.time), ("quintic", 2.0, 0.0));
        assert!((m.to[2] + 90f64.to_radians()).abs() < 1e-15);
        let rad =
            from_attribute("line 0 0 0 0 0 to 0 1 -1.5 0.5 0 in 1.5", Units::Si, &arm).unwrap();
        assert_eq!(
            (rad.kind.as_str(), rad.duration, rad.to[1]),
            ("line", 1.5, 1.0)
        );
        for (text, why) in [
            (
                "quintic 0 0 0 to 0 60 -90 30 0 in 2 s",
                "the start: 3 entries",
            ),
            ("quintic 0 0 0 0 0 0 60 -90 30 0", "expected “KIND"),
            (
                "quintic 0 0 0 0 0 to 0 60 -90 30 0 in two s",
                "the duration: “two”",
            ),
            ("spin 0 0 0 0 0 to 0 60 -90 30 0 in 2 s", "motion.kind"),
        ] {
            let e = from_attribute(text, Units::MmDeg, &arm).unwrap_err();
            assert!(e.contains(why), "{text}: {e}");
        }
    }
}
