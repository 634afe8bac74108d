//! The state from a `<littlera-arm>` widget's attributes, in the units its author
//! writes them:
//!
//! ```html
//! <littlera-arm model="littlera" q="0 30 -45 20 0" units="deg" view="frames" joint="4"
//!               step="7" controls="sliders" height="360" theme="auto"></littlera-arm>
//! <littlera-arm view="motion" motion="quintic 0 0 0 0 0 to 0 60 -90 30 0 in 2 s"></littlera-arm>
//! <littlera-arm exercise="v1.eyJ0aXRsZSI6..." view="frames" joint="4"></littlera-arm>
//! ```
//!
//! `exercise` is an exercise link's code (see [`crate::check::exercise`]): the
//! widget shows its items and hides their answers; its arm and state are the
//! exercise's, which the widget loads as it loads `model`.
//!
//! The widget hands over the attributes that changed (a removed one as `null`),
//! and [`apply`] applies them to its state. A bad value is reported and the last
//! good one stays; a removed one takes its default. Joint values are read again
//! only when their text changes, so a slider the reader moved is not undone by
//! another attribute changing. `model` and `lang` are the widget's to read (a
//! model is loaded before this runs; the language comes from the page around).

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use super::{default_rate, joint_values, MeshView, PageState, Theme, Toggles, Units};
use crate::model::Model;

/// What a widget shows: its panel, its controls, its height. Attributes, like
/// the state, but the widget's own (a page shows every panel).
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct Figure {
    /// `frames` (the D-H frames, `joint`'s construction), `fk` (the tool pose),
    /// `ik` (inverse kinematics), `rne` (Newton-Euler at `step`), `motion` (a
    /// trajectory on a timeline, the `motion` attribute), `control` (the arm
    /// under a controller, the `control` attribute).
    pub view: String,
    /// `none`, `sliders` (joint sliders), `all` (sliders and the view's panel).
    pub controls: String,
    /// The 3D view's height, CSS pixels.
    pub height: u32,
}

impl Default for Figure {
    fn default() -> Self {
        Figure {
            view: "frames".into(),
            controls: "none".into(),
            height: 360,
        }
    }
}

/// The widget's views, and what the 3D view draws in each.
pub const VIEWS: [(&str, &[&str]); 6] = [
    ("frames", &["frames", "labels", "dh", "grid"]),
    ("fk", &["frames", "labels", "grid"]),
    ("ik", &["frames", "labels", "grid"]),
    ("rne", &["frames", "labels", "com", "grid", "rne"]),
    ("motion", &["frames", "grid"]),
    ("control", &["frames", "grid"]),
];

/// The widget's controls.
pub const CONTROLS: [&str; 3] = ["none", "sliders", "all"];

/// The height's range, CSS pixels.
pub const HEIGHTS: (u32, u32) = (120, 2000);

/// The toggles of a view.
#[must_use]
pub fn toggles_of(view: &str) -> Toggles {
    let mut on = Toggles::NONE;
    if let Some((_, names)) = VIEWS.iter().find(|(v, _)| *v == view) {
        for name in names.iter() {
            on.set(name, true);
        }
    }
    on
}

/// The changed attributes: a name and its text, `None` when it was removed.
pub type Changed = BTreeMap<String, Option<String>>;

/// Applies the changed attributes to `state` and `figure` for `model`; returns
/// each problem, as `attribute: problem`.
pub fn apply(
    state: &mut PageState,
    figure: &mut Figure,
    changed: &Changed,
    model: &Model,
) -> Vec<String> {
    let n = model.dof();
    let mut problems = Vec::new();
    let text = |name: &str| -> Option<Option<&str>> {
        changed
            .get(name)
            .map(|v| v.as_deref().map(str::trim).filter(|t| !t.is_empty()))
    };
    let mut bad = |name: &str, why: String| problems.push(format!("{name}: {why}"));

    // `units` first: the joint values are written in them.
    if let Some(v) = text("units") {
        match v.unwrap_or("deg") {
            "deg" => state.units = Units::MmDeg,
            "rad" => state.units = Units::Si,
            other => bad("units", format!("“{other}” (deg or rad)")),
        }
    }
    if let Some(v) = text("view") {
        let view = v.unwrap_or("frames");
        if VIEWS.iter().any(|(name, _)| *name == view) {
            figure.view = view.into();
            state.view = toggles_of(view);
        } else {
            let names: Vec<&str> = VIEWS.iter().map(|(name, _)| *name).collect();
            bad("view", format!("“{view}” ({})", names.join(", ")));
        }
    }
    if let Some(v) = text("controls") {
        let controls = v.unwrap_or("none");
        if CONTROLS.contains(&controls) {
            figure.controls = controls.into();
        } else {
            bad(
                "controls",
                format!("“{controls}” ({})", CONTROLS.join(", ")),
            );
        }
    }
    if let Some(v) = text("height") {
        match v.map(str::parse::<f64>) {
            None => figure.height = Figure::default().height,
            Some(Ok(h)) if h.is_finite() => {
                let (lo, hi) = HEIGHTS;
                figure.height = (h.round() as u32).clamp(lo, hi);
            }
            Some(_) => bad("height", "not a number of pixels".into()),
        }
    }
    if let Some(v) = text("theme") {
        let name = v.unwrap_or("auto");
        match Theme::from_name(name) {
            Some(t) => state.theme = t,
            None => bad("theme", format!("“{name}” ({})", Theme::NAMES.join(", "))),
        }
    }
    if let Some(v) = text("exercise") {
        // The exercise's arm is the widget's to load (as `model`); its code is kept here.
        match v.map(|code| super::exercise_code(code).map(|()| code.to_string())) {
            None => state.exercise = None,
            Some(Ok(code)) => state.exercise = Some(code),
            Some(Err(why)) => bad("exercise", why),
        }
    }
    if let Some(v) = text("meshes") {
        let name = v.unwrap_or("both");
        match MeshView::named(name) {
            Some(m) => state.meshes = m,
            None => bad(
                "meshes",
                format!("“{name}” ({})", MeshView::NAMES.join(", ")),
            ),
        }
    }
    let defaults = PageState::new(&state.model, model);
    for name in ["q", "qd", "qdd"] {
        let Some(v) = text(name) else { continue };
        let default = match name {
            "q" => defaults.q.clone(),
            "qd" => model.joints.iter().map(|j| default_rate(j.kind)).collect(),
            _ => defaults.qdd.clone(),
        };
        let value = match v {
            None => Ok(default),
            Some(t) => joint_values(t, state.units, model),
        };
        match value {
            Ok(mut v) => {
                if name == "q" {
                    for (i, (x, (lo, hi))) in v.iter_mut().zip(model.limits()).enumerate() {
                        if *x < lo - 1e-12 || *x > hi + 1e-12 {
                            bad("q", format!("joint {} was outside its limits and was moved to the nearest limit", i + 1));
                        }
                        *x = x.clamp(lo, hi);
                    }
                }
                match name {
                    "q" => state.q = v,
                    "qd" => state.qd = v,
                    _ => state.qdd = v,
                }
            }
            Err(why) => bad(name, why),
        }
    }
    if let Some(v) = text("motion") {
        match v.map(|t| super::motion::from_attribute(t, state.units, model)) {
            None => state.motion = None,
            Some(Ok(m)) => state.motion = Some(m),
            Some(Err(why)) => bad("motion", why),
        }
    }
    if let Some(v) = text("control") {
        match v.map(super::control::from_attribute) {
            None => state.control = None,
            Some(Ok(c)) => state.control = Some(c),
            Some(Err(why)) => bad("control", why),
        }
    }
    if let Some(v) = text("joint") {
        match v.map(str::parse::<usize>) {
            None => state.joint = 0,
            Some(Ok(j)) if j <= n => state.joint = j,
            Some(_) => bad("joint", format!("“{}” (1 to {n})", v.unwrap_or_default())),
        }
    }
    if let Some(v) = text("step") {
        match v.map(str::parse::<usize>) {
            None => state.step = 1,
            Some(Ok(s)) if (1..=2 * n).contains(&s) => state.step = s,
            Some(_) => bad(
                "step",
                format!("“{}” (1 to {})", v.unwrap_or_default(), 2 * n),
            ),
        }
    }
    problems.extend(state.fit(model));
    problems
}
