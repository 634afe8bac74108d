//! The page state in JavaScript: `StateRules`, the state's rules for one arm, and
//! `linkModel(hash)`. The state itself is a plain JS object (the serde form of
//! [`PageState`]); these functions make it, fit it, and read and write its link
//! and the widget's attributes.
//!
//! ```js
//! const src = linkModel(location.hash);          // { preset } | { packed } | { json } | { problem } | {}
//! const rules = new StateRules(robot.toJson(), "littlera");
//! const { state, problems, check } = rules.fromLink(location.hash);
//! state.q[1] = 0.5;
//! const fitted = rules.fit(state).state;         // lengths, limits, ranges
//! location.hash = rules.toLink(fitted, packedModelOrNull);
//! ```

use serde::Serialize;
use wasm_bindgen::prelude::*;

use super::attributes::{self, Changed, Figure};
use super::link::{self, LinkModel};
use super::{IkGoal, PageState};
use crate::ik::TargetMode;
use crate::kinematics::forward_kinematics;
use crate::model::Model;
use crate::transforms::roll_pitch_yaw;
use crate::Data;

fn to_js<T: Serialize>(value: &T) -> Result<JsValue, JsError> {
    let s = serde_wasm_bindgen::Serializer::new()
        .serialize_maps_as_objects(true)
        .serialize_missing_as_null(true);
    value
        .serialize(&s)
        .map_err(|e| JsError::new(&format!("state: {e}")))
}

fn state_of(value: JsValue) -> Result<PageState, JsError> {
    serde_wasm_bindgen::from_value(value).map_err(|e| JsError::new(&format!("state: {e}")))
}

/// A state and what was changed to make it fit.
#[derive(Serialize)]
struct Fitted {
    state: PageState,
    problems: Vec<String>,
}

/// What a link held.
#[derive(Serialize)]
struct FromLink {
    state: PageState,
    problems: Vec<String>,
    /// `true`: the link's check matches; `false`: cut short or changed; `null`: none.
    check: Option<bool>,
}

/// A widget's state after its attributes.
#[derive(Serialize)]
struct FromAttributes {
    state: PageState,
    figure: Figure,
    problems: Vec<String>,
}

/// The model a link names: `{ preset }`, `{ packed }` (base64url deflate-raw, for
/// `web/ui/link.js` to unpack), `{ json }` (a link of the first form), `{ problem }`,
/// or `{}` for LittleRA.
#[wasm_bindgen(js_name = linkModel)]
pub fn link_model(hash: &str) -> Result<JsValue, JsError> {
    #[derive(Serialize)]
    #[serde(rename_all = "lowercase")]
    enum Out {
        Preset(String),
        Packed(String),
        Json(String),
        Problem(String),
    }
    #[derive(Serialize)]
    struct Nothing {}
    match link::link_model(hash) {
        LinkModel::Default => to_js(&Nothing {}),
        LinkModel::Preset(p) => to_js(&Out::Preset(p)),
        LinkModel::Packed(p) => to_js(&Out::Packed(p)),
        LinkModel::Json(j) => to_js(&Out::Json(j)),
        LinkModel::Bad(why) => to_js(&Out::Problem(why)),
    }
}

/// The state's rules for one arm: its defaults, its limits, its link and its
/// attributes.
#[wasm_bindgen]
pub struct StateRules {
    model: Model,
    name: String,
}

#[wasm_bindgen]
impl StateRules {
    /// The rules for the model of this JSON, called `name` (a preset's name, or
    /// `custom`). Throws with the core's message on a bad model.
    #[wasm_bindgen(constructor)]
    pub fn new(model_json: &str, name: &str) -> Result<StateRules, JsError> {
        let model = Model::from_json(model_json).map_err(|e| JsError::new(&e.to_string()))?;
        Ok(StateRules {
            model,
            name: name.to_string(),
        })
    }

    /// The rules the panels carry, each defined once in the core: the state's
    /// vocabularies (`toggles`, `Toggles::NAMES`; the Control panel's
    /// `controllers`; the Motion panel's `motions`; `meshViews`; `themes`), the
    /// Control panel's run (`controlRun`: `{ step, outputStep, settle, moveAngle,
    /// moveDuration }`, s and rad, `page_state::control`) and the ranges a model's
    /// cells take (`modelLimits`: `{ length, angle, mass, minMass, inertia,
    /// gravity, drive }`, SI, `model::validate`), for a form that checks a cell
    /// before the core does.
    pub fn constants() -> Result<JsValue, JsError> {
        use super::control as c;
        use crate::model::validate as v;
        #[derive(Serialize)]
        #[serde(rename_all = "camelCase")]
        struct ControlRun {
            step: f64,
            output_step: f64,
            settle: f64,
            move_angle: f64,
            move_duration: f64,
        }
        #[derive(Serialize)]
        #[serde(rename_all = "camelCase")]
        struct ModelLimits {
            length: f64,
            angle: f64,
            mass: f64,
            min_mass: f64,
            inertia: f64,
            gravity: f64,
            drive: f64,
        }
        #[derive(Serialize)]
        #[serde(rename_all = "camelCase")]
        struct Constants {
            toggles: &'static [&'static str],
            controllers: &'static [&'static str],
            motions: &'static [&'static str],
            mesh_views: &'static [&'static str],
            themes: &'static [&'static str],
            control_run: ControlRun,
            model_limits: ModelLimits,
        }
        let constants = Constants {
            toggles: &super::Toggles::NAMES,
            controllers: &c::CONTROLLERS,
            motions: &super::motion::KINDS,
            mesh_views: &super::MeshView::NAMES,
            themes: &super::Theme::NAMES,
            control_run: ControlRun {
                step: c::STEP,
                output_step: c::OUTPUT_STEP,
                settle: c::SETTLE,
                move_angle: c::DEFAULT_MOVE.0,
                move_duration: c::DEFAULT_MOVE.1,
            },
            model_limits: ModelLimits {
                length: v::MAX_LENGTH,
                angle: v::MAX_ANGLE,
                mass: v::MAX_MASS,
                min_mass: v::MIN_MASS,
                inertia: v::MAX_INERTIA,
                gravity: v::MAX_GRAVITY,
                drive: v::MAX_DRIVE,
            },
        };
        constants
            .serialize(&serde_wasm_bindgen::Serializer::json_compatible())
            .map_err(|e| JsError::new(&e.to_string()))
    }

    /// The default state for this arm.
    pub fn defaults(&self) -> Result<JsValue, JsError> {
        to_js(&PageState::new(&self.name, &self.model))
    }

    /// `{ state, problems }`: the state made to fit this arm (see `PageState::fit`).
    pub fn fit(&self, state: JsValue) -> Result<JsValue, JsError> {
        let mut state = state_of(state)?;
        state.model.clone_from(&self.name);
        let problems = state.fit(&self.model);
        to_js(&Fitted { state, problems })
    }

    /// Another arm's state carried to this one (see `PageState::carried_to`):
    /// `keepMotion` keeps the joint values, joint and step when the joint count allows.
    pub fn carry(&self, previous: JsValue, keep_motion: bool) -> Result<JsValue, JsError> {
        to_js(&state_of(previous)?.carried_to(&self.name, &self.model, keep_motion))
    }

    /// `{ state, problems, check }` of a URL hash (the model it names already
    /// loaded into these rules).
    #[wasm_bindgen(js_name = fromLink)]
    pub fn read_link(&self, hash: &str) -> Result<JsValue, JsError> {
        let r = link::from_link(hash, &self.name, &self.model);
        to_js(&FromLink {
            state: r.state,
            problems: r.problems,
            check: r.check,
        })
    }

    /// The URL hash (without `#`) of a state; `packed` is the packed model JSON
    /// for an edited model.
    #[wasm_bindgen(js_name = toLink)]
    pub fn to_link(&self, state: JsValue, packed: Option<String>) -> Result<String, JsError> {
        let state = state_of(state)?;
        link::to_link(&state, &self.model, packed.as_deref()).map_err(|e| JsError::new(&e))
    }

    /// `{ state, figure, problems }`: a widget's state and figure after the
    /// attributes that changed (`{ name: text or null }`).
    #[wasm_bindgen(js_name = applyAttributes)]
    pub fn apply_attributes(
        &self,
        state: JsValue,
        figure: JsValue,
        changed: JsValue,
    ) -> Result<JsValue, JsError> {
        let mut state = if state.is_null() || state.is_undefined() {
            PageState::new(&self.name, &self.model)
        } else {
            state_of(state)?
        };
        state.model.clone_from(&self.name);
        let mut figure: Figure = if figure.is_null() || figure.is_undefined() {
            Figure::default()
        } else {
            serde_wasm_bindgen::from_value(figure)
                .map_err(|e| JsError::new(&format!("figure: {e}")))?
        };
        let changed: Changed = serde_wasm_bindgen::from_value(changed)
            .map_err(|e| JsError::new(&format!("attributes: {e}")))?;
        let problems = attributes::apply(&mut state, &mut figure, &changed, &self.model);
        to_js(&FromAttributes {
            state,
            figure,
            problems,
        })
    }

    /// The tool's pose at the state's `q` as an IK target of `mode` (the API's
    /// names): what "use the tool's pose" fills in.
    #[wasm_bindgen(js_name = targetAtTool)]
    pub fn target_at_tool(&self, state: JsValue, mode: &str) -> Result<JsValue, JsError> {
        let state = state_of(state)?;
        self.model
            .check_joint_vector("q", &state.q)
            .map_err(|e| JsError::new(&e))?;
        let mut data = Data::new(&self.model);
        forward_kinematics(&self.model, &mut data, &state.q);
        let t = data.tool;
        let mode = TargetMode::from_name(mode)
            .ok_or_else(|| JsError::new(&format!("mode: unknown mode {mode:?}")))?;
        to_js(&IkGoal {
            position: t.translation.to_array(),
            rpy: roll_pitch_yaw(&t.matrix3).to_array(),
            mode: mode.name().into(),
        })
    }
}
