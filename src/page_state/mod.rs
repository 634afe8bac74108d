//! The page's state: everything a view of an arm shows besides the arm itself.
//! One state for the kit's page and for every `<littlera-arm>` widget, with its
//! defaults, its limits and its forms in one place:
//!
//! - [`PageState`]: which model, the joint values, rates and accelerations, the tip
//!   wrench, the chosen joint, the Newton-Euler step, the view toggles, the units,
//!   the camera, the language, the theme and the inverse-kinematics target. It is
//!   serde-derived: JavaScript holds it as a plain object (`camelCase` fields), and
//!   the renderer is told the whole of it (`viewer.show(state)`, `crate::render`).
//! - [`PageState::new`] (the defaults for a model) and [`PageState::fit`] (a state
//!   made to fit a model: lengths, limits, ranges), the only places defaults and
//!   clamping are written.
//! - [`link`]: the state as a URL hash (a shared link), every field read whole or
//!   ignored with a message, never half-applied.
//! - [`attributes`]: the state from a widget's attributes (`q="0 30 -45 20 0"`).
//!
//! A new section of the state (a trajectory, an exercise) is a new field here with
//! `#[serde(default)]`, one entry in [`link::FIELDS`], and, if the widget sets it,
//! one attribute in [`attributes`].

pub mod attributes;
pub mod control;
#[cfg(target_arch = "wasm32")]
mod js;
pub mod link;
pub mod motion;
mod view_options;

use glam::DVec3;
use serde::{Deserialize, Serialize};

use crate::ik::TargetMode;
use crate::model::{JointType, Model};
pub use control::Control;
pub use motion::Motion;
pub use view_options::{number, MeshView, Toggles, Units};

/// The page's languages.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Lang {
    /// English, `en`.
    #[serde(rename = "en")]
    En,
    /// Simplified Chinese, `zh-CN`.
    #[serde(rename = "zh-CN")]
    ZhCn,
}

impl Lang {
    /// The BCP 47 tag: `en` or `zh-CN`.
    #[must_use]
    pub fn tag(self) -> &'static str {
        match self {
            Lang::En => "en",
            Lang::ZhCn => "zh-CN",
        }
    }

    /// `en` or `zh-CN` (letter case ignored, `_` taken for `-`), else `None`.
    #[must_use]
    pub fn from_tag(tag: &str) -> Option<Lang> {
        match tag.to_ascii_lowercase().replace('_', "-").as_str() {
            "en" => Some(Lang::En),
            "zh-cn" => Some(Lang::ZhCn),
            _ => None,
        }
    }
}

/// Light or dark colours, or those of the page around (a widget in a dark book).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Theme {
    /// The host page's: mdBook's dark themes, `color-scheme`, else the reader's
    /// `prefers-color-scheme` (resolved in the browser, see `web/ui/theme.js`).
    #[default]
    Auto,
    /// Dark ink on light panels, the 3D view on light grey.
    Light,
    /// Light ink on dark panels, the 3D view on dark grey.
    Dark,
}

impl Theme {
    /// The names, in the order of the variants.
    pub const NAMES: [&'static str; 3] = ["auto", "light", "dark"];

    /// The theme of a name.
    #[must_use]
    pub fn from_name(name: &str) -> Option<Theme> {
        match name {
            "auto" => Some(Theme::Auto),
            "light" => Some(Theme::Light),
            "dark" => Some(Theme::Dark),
            _ => None,
        }
    }

    /// The name: `auto`, `light` or `dark`.
    #[must_use]
    pub fn name(self) -> &'static str {
        Self::NAMES[self as usize]
    }
}

/// An inverse-kinematics target: where the tool should go, in the base frame.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct IkGoal {
    /// The tool point, m.
    pub position: [f64; 3],
    /// Roll, pitch, yaw (gamma, beta, alpha: X-Y-Z fixed angles, Craig (2.64)), rad.
    pub rpy: [f64; 3],
    /// What is asked: `pose`, `position+axis` or `position` (the API's names).
    pub mode: String,
}

impl IkGoal {
    /// The target mode, or `None` for an unknown name.
    #[must_use]
    pub fn target_mode(&self) -> Option<TargetMode> {
        TargetMode::from_name(&self.mode)
    }

    fn is_finite(&self) -> bool {
        self.position.iter().chain(&self.rpy).all(|x| x.is_finite())
    }
}

/// Everything a view of an arm shows besides the arm. Values are SI (rad, m, per
/// second); the Newton-Euler `step` and the `joint` count from 1, as the reader does.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", default)]
pub struct PageState {
    /// The model: a preset's name, or `custom` for an edited or imported one
    /// (whose JSON travels beside the state, packed in a link).
    pub model: String,
    /// Joint values.
    pub q: Vec<f64>,
    /// Joint rates.
    pub qd: Vec<f64>,
    /// Joint accelerations.
    pub qdd: Vec<f64>,
    /// The tool's wrench on its environment, force then moment, in the tool frame (N, N m).
    pub tip: [f64; 6],
    /// The chosen joint, whose D-H construction is drawn: 1..n, or 0 for none.
    pub joint: usize,
    /// The Newton-Euler step: 1..n outward links 1..n, then n+1..2n inward links n..1.
    pub step: usize,
    /// What the 3D view draws.
    pub view: Toggles,
    /// How lengths and angles are shown.
    pub units: Units,
    /// The camera, `[yaw, pitch, distance, target x, y, z]` (rad, m); `None`
    /// frames the arm.
    pub camera: Option<[f64; 6]>,
    /// The language chosen with the page's switch (else the browser's decides).
    pub lang: Option<Lang>,
    /// The colours.
    pub theme: Theme,
    /// The inverse-kinematics target, drawn in the view when set.
    pub target: Option<IkGoal>,
    /// The motion on the Motion panel's timeline, its tool path drawn in the view.
    pub motion: Option<Motion>,
    /// The exercise the page shows: its link's code (`v1.` and base64url, see
    /// [`crate::check::exercise`]), read by the extra package; in the link as
    /// `exercise=`, so a student's reload keeps it.
    pub exercise: Option<String>,
    /// The student's ID in an exercise with per-student variants (its seed, see
    /// [`crate::check::variant`]): in the link as `student=`, so an
    /// instructor's personal link opens each student's own variant.
    pub student: Option<String>,
    /// The Newton-Euler vectors the 3D view leaves out, as `quantity:link`
    /// (`f:4`, `tau:2`; the breakdown's names): an exercise's answers not yet
    /// checked right or revealed. Set by the page, never in a link. (Strings,
    /// not a struct: the first load's wasm does not grow by a deserializer.)
    pub hidden: Vec<String>,
    /// An imported arm's meshes, the D-H skeleton, or both (the view draws the
    /// skeleton alone when it has no meshes).
    pub meshes: MeshView,
    /// The Control panel's controller, gains, payload and wall.
    pub control: Option<Control>,
    /// The reference arm's joint values at the instant the Control panel shows
    /// (the simulated arm is `q`), drawn pale beside it so the reader sees the
    /// tracking error in space; empty for none. Set by the page, never in a link.
    pub reference: Vec<f64>,
    /// The Control panel's wall, drawn as a hatched square where the tool meets
    /// it: a point on it and its unit normal, base frame (m), six numbers; empty
    /// for none. Set by the page, never in a link.
    pub wall: Vec<f64>,
}

impl PageState {
    /// Whether the view leaves out `quantity` (a breakdown name) of `link`.
    #[must_use]
    pub fn hides(&self, quantity: &str, link: usize) -> bool {
        self.hidden.iter().any(|h| {
            h.split_once(':')
                .is_some_and(|(q, l)| q == quantity && l.parse() == Ok(link))
        })
    }
}

impl Default for PageState {
    /// LittleRA's state without its joint vectors (filled by [`PageState::fit`]).
    fn default() -> Self {
        PageState {
            model: "littlera".into(),
            q: Vec::new(),
            qd: Vec::new(),
            qdd: Vec::new(),
            tip: [0.0; 6],
            joint: 2,
            step: 1,
            view: Toggles::default(),
            units: Units::MmDeg,
            camera: None,
            lang: None,
            theme: Theme::Auto,
            target: None,
            motion: None,
            exercise: None,
            student: None,
            hidden: Vec::new(),
            meshes: MeshView::Both,
            control: None,
            reference: Vec::new(),
            wall: Vec::new(),
        }
    }
}

/// The default joint rate: a gentle motion, so every Newton-Euler term shows
/// (0.5 rad/s for a revolute joint, 0.05 m/s for a prismatic one).
#[must_use]
pub fn default_rate(kind: JointType) -> f64 {
    match kind {
        JointType::Revolute => 0.5,
        JointType::Prismatic => 0.05,
    }
}

impl PageState {
    /// The defaults for `model` (called `name`: a preset or `custom`): joints at
    /// zero moved into their limits, moving gently ([`default_rate`]), no
    /// acceleration, joint 2 chosen (LittleRA's first row with both a twist and a
    /// length; 1 for a one-joint arm), the first step, every toggle on, mm and degrees.
    #[must_use]
    pub fn new(name: &str, model: &Model) -> Self {
        let n = model.dof();
        PageState {
            model: name.to_string(),
            q: zero_in_limits(model),
            qd: model.joints.iter().map(|j| default_rate(j.kind)).collect(),
            qdd: vec![0.0; n],
            joint: n.min(2),
            ..PageState::default()
        }
    }

    /// Makes the state fit `model` and says what it changed: a joint vector of the
    /// wrong length or with a non-finite value takes the default (whole, never
    /// partly), joint values move into their limits, the joint and the step into
    /// their ranges, a bad camera or target is dropped.
    pub fn fit(&mut self, model: &Model) -> Vec<String> {
        let n = model.dof();
        let defaults = PageState::new(&self.model, model);
        let mut problems = Vec::new();
        for (key, v, default) in [
            ("q", &mut self.q, &defaults.q),
            ("qd", &mut self.qd, &defaults.qd),
            ("qdd", &mut self.qdd, &defaults.qdd),
        ] {
            if v.len() != n {
                if !v.is_empty() {
                    problems.push(format!(
                        "{key}: {} values but {} has {n} joints",
                        v.len(),
                        model.name
                    ));
                }
                v.clone_from(default);
            } else if let Some(i) = v.iter().position(|x| !x.is_finite()) {
                problems.push(format!("{key}[{i}]: not a finite number"));
                v.clone_from(default);
            }
        }
        for (i, (x, (lo, hi))) in self.q.iter_mut().zip(model.limits()).enumerate() {
            if *x < lo || *x > hi {
                problems.push(format!(
                    "q[{i}]: outside joint {}'s limits, moved to the nearest",
                    i + 1
                ));
                *x = x.clamp(lo, hi);
            }
        }
        if !self.reference.is_empty()
            && (self.reference.len() != n || self.reference.iter().any(|x| !x.is_finite()))
        {
            problems.push(format!(
                "reference: not {n} finite joint values, so no reference arm is drawn"
            ));
            self.reference.clear();
        }
        if !self.wall.is_empty()
            && (self.wall.len() != 6
                || self.wall.iter().any(|x| !x.is_finite())
                || DVec3::new(self.wall[3], self.wall[4], self.wall[5]).length() < 1e-9)
        {
            problems.push(
                "wall: not a point and a normal (six finite numbers), so no wall is drawn".into(),
            );
            self.wall.clear();
        }
        if self.tip.iter().any(|x| !x.is_finite()) {
            problems.push("tip: not finite numbers".into());
            self.tip = [0.0; 6];
        }
        if self.joint > n {
            problems.push(format!(
                "joint: {} but {} has {n} joints",
                self.joint, model.name
            ));
            self.joint = defaults.joint;
        }
        if self.step == 0 || self.step > 2 * n {
            problems.push(format!("step: {} is not one of 1 to {}", self.step, 2 * n));
            self.step = 1;
        }
        if let Some(c) = self.camera {
            if !camera_is_valid(&c) {
                problems.push("camera: not a usable camera".into());
                self.camera = None;
            }
        }
        if let Some(t) = &self.target {
            if !t.is_finite() || t.target_mode().is_none() {
                problems.push("target: not finite numbers and a known mode".into());
                self.target = None;
            }
        }
        if let Some(m) = &mut self.motion {
            match m.fit(model) {
                Ok(changed) => problems.extend(changed),
                Err(why) => {
                    problems.push(why);
                    self.motion = None;
                }
            }
        }
        if let Some(code) = &self.exercise {
            if let Err(why) = exercise_code(code) {
                problems.push(format!("exercise: {why}"));
                self.exercise = None;
            }
        }
        if let Some(c) = &mut self.control {
            match c.fit() {
                Ok(changed) => problems.extend(changed),
                Err(why) => {
                    problems.push(why);
                    self.control = None;
                }
            }
        }
        problems
    }

    /// This state carried over to another model (a preset picked, a table
    /// edited, a file loaded): with `keep_motion`, the joint vectors, joint and
    /// step stay when the joint count does (moved into the new limits), else they
    /// take the defaults; the camera frames the new arm; the IK target is dropped
    /// with its arm (the motion stays with the joint vectors); the choices (toggles, units, language, theme) stay.
    #[must_use]
    pub fn carried_to(&self, name: &str, model: &Model, keep_motion: bool) -> PageState {
        let mut next = PageState::new(name, model);
        if keep_motion && self.q.len() == model.dof() {
            next.q.clone_from(&self.q);
            next.qd.clone_from(&self.qd);
            next.qdd.clone_from(&self.qdd);
            next.joint = self.joint;
            next.step = self.step;
            next.motion.clone_from(&self.motion);
        }
        next.tip = self.tip;
        next.view = self.view;
        next.units = self.units;
        next.lang = self.lang;
        next.theme = self.theme;
        next.meshes = self.meshes;
        next.fit(model);
        next
    }
}

/// Whether `code` can be an exercise link's code: `v1.` then base64url. Only
/// its form is checked here (the extra package reads it), so the first load
/// does not carry the checker.
pub fn exercise_code(code: &str) -> Result<(), String> {
    let body = code
        .strip_prefix("v1.")
        .ok_or("not an exercise code (it starts with v1.)")?;
    if body.is_empty()
        || !body
            .bytes()
            .all(|b| b.is_ascii_alphanumeric() || b == b'-' || b == b'_')
    {
        return Err("damaged (an exercise code is v1. and base64url)".into());
    }
    Ok(())
}

/// Joint values at zero, moved into the limits.
fn zero_in_limits(model: &Model) -> Vec<f64> {
    model
        .limits()
        .map(|(lo, hi)| 0.0f64.clamp(lo, hi))
        .collect()
}

/// A camera the view can use: finite numbers and a distance above zero.
fn camera_is_valid(c: &[f64; 6]) -> bool {
    c.iter().all(|x| x.is_finite()) && c[2] > 0.0
}

/// An SI joint value as the page shows it in a link or an attribute (mm and
/// degrees): degrees for a revolute joint, millimetres for a prismatic one.
#[must_use]
pub fn to_display(x: f64, kind: JointType, units: Units) -> f64 {
    match (units, kind) {
        (Units::Si, _) => x,
        (Units::MmDeg, JointType::Revolute) => x.to_degrees(),
        (Units::MmDeg, JointType::Prismatic) => x * 1000.0,
    }
}

/// A shown joint value in SI (the inverse of [`to_display`]).
#[must_use]
pub fn from_display(x: f64, kind: JointType, units: Units) -> f64 {
    match (units, kind) {
        (Units::Si, _) => x,
        (Units::MmDeg, JointType::Revolute) => x.to_radians(),
        (Units::MmDeg, JointType::Prismatic) => x / 1000.0,
    }
}

/// Joint values typed as numbers separated by spaces (an attribute's, a motion's
/// ends), in `units`, as SI; one per joint of `model`.
pub(super) fn joint_values(text: &str, units: Units, model: &Model) -> Result<Vec<f64>, String> {
    let v = numbers(text).ok_or("expected numbers separated by spaces")?;
    if v.len() != model.dof() {
        return Err(format!(
            "{} entries but {} has {} joints",
            v.len(),
            model.name,
            model.dof()
        ));
    }
    Ok(v.iter()
        .zip(&model.joints)
        .map(|(&x, j)| from_display(x, j.kind, units))
        .collect())
}

/// Numbers separated by commas, spaces or semicolons (`"0 30 -45"`, `"1,2"`),
/// a true minus sign allowed; `None` if any is not a finite number.
#[must_use]
pub fn numbers(text: &str) -> Option<Vec<f64>> {
    text.split(|c: char| c == ',' || c == ';' || c.is_whitespace())
        .filter(|s| !s.is_empty())
        .map(|s| {
            s.replace('\u{2212}', "-")
                .parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
        })
        .collect()
}

#[cfg(test)]
mod tests;
