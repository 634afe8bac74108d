//! The JavaScript API, tested where it runs: compiled to WebAssembly, in headless
//! Chromium (wasm-bindgen-test, driven by ChromeDriver).
//!
//! `cargo test --target wasm32-unknown-unknown --test wasm_api` (or `make test-wasm`).
//!
//! - The answers for every preset at fixed random states equal the native core's
//!   (`tests/fixtures/api_cases.json`, written and checked by `tests/api_fixture.rs`)
//!   to 1e-12.
//! - The Newton-Euler breakdown's terms sum to their values, and its values are
//!   the per-link quantities and torques.
//! - Inverse kinematics gives the core's answer, and reached answers reach.
//! - Every bad input throws a JavaScript `Error` whose message names the argument
//!   and the problem, and the same `Robot` keeps working afterwards: arguments
//!   whose reading throws (revoked Proxies, throwing getters), values out of their
//!   physical range, overlong names. (tests/node/exceptions.test.mjs checks the same
//!   through wasm-bindgen's JavaScript glue, with the memory and the stack pointer.)
#![cfg(target_arch = "wasm32")]

mod common;

use glam::{DMat3, DVec3};
use js_sys::{Array, Float64Array, Object, Reflect, JSON};
use littlera::api::Robot;
use littlera::ik::{self, IkOptions, Target, TargetMode};
use littlera::model::presets::{preset, PRESETS};
use littlera::transforms::rotation_from_row_major;
use littlera::Model;
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

// arm.trajectory (the `motion` feature): a module of this test binary, so the
// browser starts once.
#[cfg(feature = "motion")]
#[path = "wasm_api/trajectory.rs"]
mod trajectory;
// arm.simulate and arm.statics (the `simulate` feature), likewise.
#[cfg(feature = "simulate")]
#[path = "wasm_api/simulate.rs"]
mod simulate;

/// The native core's answers.
const FIXTURE: &str = include_str!("fixtures/api_cases.json");

/// Numbers agree when `|a - b| <= TOLERANCE * max(1, |a|, |b|)`, as in
/// `tests/api_fixture.rs`.
const TOLERANCE: f64 = 1e-12;

// ---- Small helpers for building and reading JS values. ----

/// A JS value from JSON text (no NaN in JSON: use `array` for those).
fn js(text: &str) -> JsValue {
    JSON::parse(text).unwrap_or_else(|_| panic!("bad JSON in the test: {text}"))
}

/// A plain JS array of numbers.
fn array(values: &[f64]) -> JsValue {
    values
        .iter()
        .map(|&x| JsValue::from_f64(x))
        .collect::<Array>()
        .into()
}

/// Field `key` of a JS object.
fn get(v: &JsValue, key: &str) -> JsValue {
    Reflect::get(v, &JsValue::from_str(key)).unwrap()
}

/// The numbers of a JS array.
fn numbers(v: &JsValue) -> Vec<f64> {
    v.unchecked_ref::<Array>()
        .iter()
        .map(|x| x.as_f64().expect("a number"))
        .collect()
}

/// The entries of a JS array.
fn items(v: &JsValue) -> Vec<JsValue> {
    v.unchecked_ref::<Array>().iter().collect()
}

/// The fixture's cases.
fn cases() -> Vec<JsValue> {
    items(&js(FIXTURE))
}

/// The first difference between an API answer and the native one, with its path.
/// With `exact_fields` the objects must have the same fields; without, every
/// field of `want` must be in `got` (the fixture leaves labels out of some cases).
fn difference(got: &JsValue, want: &JsValue, path: &str, exact_fields: bool) -> Option<String> {
    if let Some(b) = want.as_f64() {
        let Some(a) = got.as_f64() else {
            return Some(format!("{path}: {got:?} vs the number {b}"));
        };
        let scale = 1f64.max(a.abs()).max(b.abs());
        return ((a - b).abs() > TOLERANCE * scale).then(|| format!("{path}: {a} vs {b}"));
    }
    if Array::is_array(want) {
        if !Array::is_array(got) {
            return Some(format!("{path}: {got:?} is not an array"));
        }
        let (a, b) = (items(got), items(want));
        if a.len() != b.len() {
            return Some(format!("{path}: {} entries vs {}", a.len(), b.len()));
        }
        return a
            .iter()
            .zip(&b)
            .enumerate()
            .find_map(|(k, (x, y))| difference(x, y, &format!("{path}[{k}]"), exact_fields));
    }
    if want.is_object() {
        if !got.is_object() || Array::is_array(got) {
            return Some(format!("{path}: {got:?} is not an object"));
        }
        let keys = |v: &JsValue| -> Vec<String> {
            let mut k: Vec<String> = Object::keys(v.unchecked_ref::<Object>())
                .iter()
                .map(|k| k.as_string().unwrap())
                .collect();
            k.sort();
            k
        };
        let (ka, kb) = (keys(got), keys(want));
        if exact_fields && ka != kb {
            return Some(format!("{path}: fields {ka:?} vs {kb:?}"));
        }
        return kb.iter().find_map(|k| {
            if !ka.contains(k) {
                return Some(format!("{path}.{k}: missing"));
            }
            difference(
                &get(got, k),
                &get(want, k),
                &format!("{path}.{k}"),
                exact_fields,
            )
        });
    }
    // Strings, booleans, null: equal as JS values.
    (!Object::is(got, want)).then(|| format!("{path}: {got:?} vs {want:?}"))
}

/// Asserts the API's answer equals the native one.
#[track_caller]
fn assert_same(got: &JsValue, want: &JsValue, path: &str, exact_fields: bool) {
    if let Some(d) = difference(got, want, path, exact_fields) {
        panic!("the API differs from the native core: {d}");
    }
}

/// LittleRA's tool position at `q = 0` through the API: (0.290, 0, 0.070) m.
/// Used after each bad call to show the same `Robot` still works.
#[track_caller]
fn assert_littlera_still_works(arm: &Robot) {
    let tool = numbers(&get(&arm.fk(array(&[0.0; 5])).unwrap(), "tool"));
    for (k, want) in [(3, 0.290), (7, 0.0), (11, 0.070)] {
        assert!((tool[k] - want).abs() < 1e-12, "tool[{k}] = {}", tool[k]);
    }
    let tau = numbers(&arm.gravity(array(&[0.0, 0.5, 0.0, 0.0, 0.0])).unwrap());
    assert!(tau[1] > 0.1, "the shoulder holds the arm up: {tau:?}");
}

// ---- The answers. ----

#[wasm_bindgen_test]
fn the_preset_list_is_the_cores() {
    let names: Vec<String> = items(&Robot::presets().unwrap())
        .iter()
        .map(|v| v.as_string().unwrap())
        .collect();
    assert_eq!(names, PRESETS);
    assert_eq!(names[0], "littlera");
}

#[wasm_bindgen_test]
fn answers_equal_the_native_cores_for_every_preset() {
    let cases = cases();
    assert_eq!(cases.len(), 3 * PRESETS.len(), "three cases per preset");
    let mut seen = Vec::new();
    for (k, case) in cases.iter().enumerate() {
        let name = get(case, "preset").as_string().unwrap();
        let exact = get(case, "labels").as_bool().unwrap();
        let at = |what: &str| format!("case {k} ({name}) {what}");
        let arm = Robot::preset(JsValue::from_str(&name)).unwrap();
        let (q, qd, qdd) = (get(case, "q"), get(case, "qd"), get(case, "qdd"));

        assert_same(
            &arm.fk(q.clone()).unwrap(),
            &get(case, "fk"),
            &at("fk"),
            true,
        );
        assert_same(
            &arm.jacobian(q.clone()).unwrap(),
            &get(case, "jacobian"),
            &at("jacobian"),
            true,
        );
        let rne = arm
            .rne(
                q.clone(),
                qd.clone(),
                qdd.clone(),
                Some(get(case, "rneOptions")),
            )
            .unwrap();
        assert_same(&rne, &get(case, "rne"), &at("rne"), exact);
        assert_same(
            &arm.mass_matrix(q.clone()).unwrap(),
            &get(case, "massMatrix"),
            &at("massMatrix"),
            true,
        );
        assert_same(
            &arm.gravity(q.clone()).unwrap(),
            &get(case, "gravity"),
            &at("gravity"),
            true,
        );
        assert_same(
            &arm.forward_dynamics(q.clone(), qd.clone(), get(case, "tau"))
                .unwrap(),
            &get(case, "forwardDynamics"),
            &at("forwardDynamics"),
            true,
        );
        assert_same(
            &JsValue::from_f64(arm.kinetic_energy(q.clone(), qd.clone()).unwrap()),
            &get(case, "kineticEnergy"),
            &at("kineticEnergy"),
            true,
        );
        assert_same(
            &JsValue::from_f64(arm.potential_energy(q.clone()).unwrap()),
            &get(case, "potentialEnergy"),
            &at("potentialEnergy"),
            true,
        );
        seen.push(name);
    }
    seen.dedup();
    assert_eq!(seen, PRESETS, "every preset is tested");
}

#[wasm_bindgen_test]
fn the_breakdown_terms_sum_to_their_values_which_are_the_links_quantities() {
    for case in cases() {
        let name = get(&case, "preset").as_string().unwrap();
        let arm = Robot::preset(JsValue::from_str(&name)).unwrap();
        let n = arm.dof();
        let rne = arm
            .rne(
                get(&case, "q"),
                get(&case, "qd"),
                get(&case, "qdd"),
                Some(get(&case, "rneOptions")),
            )
            .unwrap();
        let steps = items(&get(&rne, "steps"));
        let links = items(&get(&rne, "links"));
        let tau = numbers(&get(&rne, "tau"));
        // Eight steps per link outward, three inward.
        assert_eq!(steps.len(), 11 * n, "{name}");
        for (k, step) in steps.iter().enumerate() {
            let value = numbers(&get(step, "value"));
            let quantity = get(step, "quantity").as_string().unwrap();
            let link = get(step, "link").as_f64().unwrap() as usize;
            let pass = get(step, "pass").as_string().unwrap();
            assert_eq!(
                pass,
                if k < 8 * n { "outward" } else { "inward" },
                "{name} step {k}"
            );
            let terms: Vec<Vec<f64>> = items(&get(step, "terms"))
                .iter()
                .map(|t| numbers(&get(t, "value")))
                .collect();
            assert!(!terms.is_empty());
            for c in 0..value.len() {
                // Summed in the order the core sums them.
                let sum = terms.iter().fold(0.0, |s, t| s + t[c]);
                assert!(
                    (sum - value[c]).abs() <= 1e-12 * 1f64.max(value[c].abs()),
                    "{name} step {k} ({quantity} of link {link}): terms sum to {sum}, value {}",
                    value[c]
                );
            }
            // The step's value is the link's quantity (tau: one number).
            let of_link = get(&links[link - 1], &quantity);
            if quantity == "tau" {
                assert_eq!(value.len(), 1);
                assert_eq!(value[0], of_link.as_f64().unwrap());
                assert_eq!(value[0], tau[link - 1]);
            } else {
                assert_eq!(value, numbers(&of_link), "{name} {quantity} of link {link}");
            }
        }
    }
}

#[wasm_bindgen_test]
fn rne_without_steps_gives_the_same_torques() {
    let case = &cases()[1];
    let arm = Robot::preset(get(case, "preset")).unwrap();
    let (q, qd, qdd) = (get(case, "q"), get(case, "qd"), get(case, "qdd"));
    let full = arm.rne(q.clone(), qd.clone(), qdd.clone(), None).unwrap();
    let fast = arm
        .rne(q, qd, qdd, Some(js(r#"{"steps": false}"#)))
        .unwrap();
    assert!(get(&fast, "steps").is_undefined());
    assert_eq!(numbers(&get(&fast, "tau")), numbers(&get(&full, "tau")));
    assert_same(&get(&fast, "links"), &get(&full, "links"), "links", true);
}

#[wasm_bindgen_test]
fn typed_arrays_work_like_arrays() {
    let arm = Robot::preset(JsValue::from_str("puma560")).unwrap();
    let q = [0.1, -0.4, 0.3, 1.0, -0.5, 0.2];
    let typed = Float64Array::from(&q[..]);
    assert_same(
        &arm.fk(typed.into()).unwrap(),
        &arm.fk(array(&q)).unwrap(),
        "fk",
        true,
    );
}

#[wasm_bindgen_test]
fn models_round_trip_and_describe_the_arm() {
    for name in PRESETS {
        let arm = Robot::preset(JsValue::from_str(name)).unwrap();
        let core = preset(name).unwrap();
        assert_eq!(arm.name(), name);
        assert_eq!(arm.dof(), core.dof());
        // toJson -> fromJson and model() -> fromJson give the same arm back.
        let again = Robot::from_json(JsValue::from_str(&arm.to_json())).unwrap();
        assert_eq!(again.to_json(), arm.to_json());
        let object = arm.model().unwrap();
        assert_same(&object, &js(&arm.to_json()), "model", true);
        let from_object = Robot::from_json(object).unwrap();
        assert_eq!(Model::from_json(&from_object.to_json()).unwrap(), core);
        // Limits are the model's, one [lower, upper] pair per joint.
        let limits: Vec<Vec<f64>> = items(&arm.limits().unwrap()).iter().map(numbers).collect();
        let want: Vec<Vec<f64>> = core.limits().map(|(lo, hi)| vec![lo, hi]).collect();
        assert_eq!(limits, want, "{name}");
    }
}

/// The IK target the tool pose of a fixture case reaches, as JS and as the core's.
fn target_at(case: &JsValue, mode: &str) -> (JsValue, Target) {
    let t = numbers(&get(&get(case, "fk"), "tool"));
    let position = [t[3], t[7], t[11]];
    let rotation = [t[0], t[1], t[2], t[4], t[5], t[6], t[8], t[9], t[10]];
    let target = Object::new();
    Reflect::set(&target, &"mode".into(), &mode.into()).unwrap();
    Reflect::set(&target, &"position".into(), &array(&position)).unwrap();
    Reflect::set(&target, &"rotation".into(), &array(&rotation)).unwrap();
    let core = Target::new(
        TargetMode::from_name(mode).unwrap(),
        DVec3::from_array(position),
        rotation_from_row_major(&rotation),
    );
    (target.into(), core)
}

#[wasm_bindgen_test]
fn ik_gives_the_cores_answer_and_reached_answers_reach() {
    for case in cases().iter().skip(1).step_by(3) {
        let name = get(case, "preset").as_string().unwrap();
        let arm = Robot::preset(JsValue::from_str(&name)).unwrap();
        let model = preset(&name).unwrap();
        // What each arm can control: all 6 for 6 or more joints.
        let mode = match model.dof() {
            6.. => "pose",
            5 => "position+axis",
            _ => "position",
        };
        let (target, core_target) = target_at(case, mode);
        let options = js(r#"{"all": true, "randomSeed": 7, "maxRestarts": 20}"#);
        let core_options = IkOptions {
            all: true,
            random_seed: 7,
            max_restarts: 20,
            ..IkOptions::default()
        };
        let answer = arm.ik(target, Some(options)).unwrap();
        let core = ik::solve(&model, &core_target, &core_options).unwrap();
        let want = js(&format!(
            r#"{{"q": {:?}, "status": "{}", "positionError": {:e}, "orientationError": {:e},
                "iterations": {}, "restarts": {}, "solver": "{}", "solutions": {:?},
                "branches": {}, "withinLimits": {}}}"#,
            core.q,
            core.status.name(),
            core.position_error,
            core.orientation_error,
            core.iterations,
            core.restarts,
            core.solver.name(),
            core.solutions,
            core.branches,
            core.within_limits
        ));
        assert_same(&answer, &want, &format!("{name} ik"), true);
        // The target was made from a reachable pose. The closed forms (LittleRA,
        // PUMA 560) must reach it; whatever says "reached" must be on it.
        let status = get(&answer, "status").as_string().unwrap();
        if name == "littlera" || name == "puma560" {
            assert_eq!(status, "reached", "{name}");
            assert_eq!(
                get(&answer, "solver").as_string().unwrap(),
                "closed",
                "{name}"
            );
        }
        if status == "reached" {
            let tool = numbers(&get(&arm.fk(get(&answer, "q")).unwrap(), "tool"));
            let reached = DVec3::new(tool[3], tool[7], tool[11]);
            assert!(
                (reached - core_target.position).length() < 1e-6,
                "{name}: {reached}"
            );
        }
    }
}

// ---- Errors. ----

/// Asserts `result` is a JavaScript `Error` with exactly `message`.
#[track_caller]
fn assert_error<T>(result: Result<T, js_sys::Error>, message: &str) {
    let Err(error) = result else {
        panic!("expected an Error {message:?}, got an answer");
    };
    let value: JsValue = error.clone().into();
    assert!(
        value.is_instance_of::<js_sys::Error>(),
        "not an Error: {value:?}"
    );
    assert_eq!(String::from(error.message()), message);
}

#[wasm_bindgen_test]
fn bad_joint_vectors_throw_errors_naming_them() {
    let arm = Robot::preset(JsValue::from_str("littlera")).unwrap();
    let zero = || array(&[0.0; 5]);
    assert_error(
        arm.fk(array(&[1.0, 2.0, 3.0])),
        "q: 3 entries but littlera has 5 joints",
    );
    assert_littlera_still_works(&arm);
    assert_error(
        arm.rne(zero(), array(&[0.0, 0.0, f64::NAN, 0.0, 0.0]), zero(), None),
        "qd[2]: not a finite number (NaN)",
    );
    assert_littlera_still_works(&arm);
    assert_error(
        arm.jacobian(array(&[0.0, 0.0, 0.0, f64::INFINITY, 0.0])),
        "q[3]: not a finite number (Infinity)",
    );
    assert_error(
        arm.rne(
            zero(),
            zero(),
            array(&[f64::NEG_INFINITY, 0.0, 0.0, 0.0, 0.0]),
            None,
        ),
        "qdd[0]: not a finite number (-Infinity)",
    );
    assert_error(
        arm.fk(JsValue::from_str("abc")),
        "q: expected an array of numbers, got the text \"abc\"",
    );
    assert_error(
        arm.fk(JsValue::UNDEFINED),
        "q: expected an array of numbers, got undefined",
    );
    assert_error(
        arm.kinetic_energy(zero(), JsValue::NULL),
        "qd: expected an array of numbers, got null",
    );
    assert_error(
        arm.mass_matrix(js(r#"{"0": 1}"#)),
        "q: expected an array of numbers, got an object",
    );
    assert_error(
        arm.potential_energy(js(r#"[0, 0, "1", 0, 0]"#)),
        "q[2]: expected a number, got the text \"1\"",
    );
    assert_error(
        arm.gravity(js("[0, 0, null, 0, 0]")),
        "q[2]: expected a number, got null",
    );
    assert_error(
        arm.forward_dynamics(zero(), zero(), array(&[f64::NAN; 5])),
        "tau[0]: not a finite number (NaN)",
    );
    assert_error(
        arm.forward_dynamics(zero(), zero(), array(&[0.0; 7])),
        "tau: 7 entries but littlera has 5 joints",
    );
    // A sparse array's holes are undefined.
    let holes = Array::new_with_length(5);
    assert_error(
        arm.fk(holes.into()),
        "q[0]: expected a number, got undefined",
    );
    assert_littlera_still_works(&arm);
}

#[wasm_bindgen_test]
fn bad_models_and_presets_throw_the_cores_messages() {
    assert_error(
        Robot::preset(JsValue::from_str("kuka")),
        "preset: unknown preset \"kuka\" (known: littlera, puma560, stanford, ur5e, panda, planar2r, craig2r, so101)",
    );
    assert_error(
        Robot::preset(JsValue::from_f64(3.0)),
        "name: expected a string, got the number 3",
    );
    for text in [
        "{",
        "[]",
        r#"{"joints": []}"#,
        r#"{"joints": [{"type": "revolute", "alpha": "x"}], "links": [{"mass": -1}], "colour": 1}"#,
    ] {
        let want = Model::from_json(text).unwrap_err().to_string();
        assert_error(Robot::from_json(JsValue::from_str(text)), &want);
    }
    // A field of a preset broken: the message has its place.
    let mut model: serde_json::Value =
        serde_json::from_str(&preset("littlera").unwrap().to_json()).unwrap();
    model["links"][2]["inertia"][0] = serde_json::json!(-1.0);
    let text = model.to_string();
    let want = Model::from_json(&text).unwrap_err().to_string();
    assert!(want.starts_with("links[2].inertia"), "{want}");
    assert_error(Robot::from_json(JsValue::from_str(&text)), &want);
    assert_error(
        Robot::from_json(JsValue::from_f64(42.0)),
        "text: expected the model's JSON text, got the number 42",
    );
    // The module keeps working.
    let arm = Robot::preset(JsValue::from_str("littlera")).unwrap();
    assert_littlera_still_works(&arm);
}

#[wasm_bindgen_test]
fn bad_options_throw_errors_naming_them() {
    let arm = Robot::preset(JsValue::from_str("littlera")).unwrap();
    let zero = || array(&[0.0; 5]);
    let rne = |arm: &Robot, options: JsValue| arm.rne(zero(), zero(), zero(), Some(options));
    assert_error(
        rne(&arm, js(r#"{"tipwrench": {}}"#)),
        "options.tipwrench: unknown option (expected one of tipWrench, steps)",
    );
    assert_error(
        rne(&arm, js(r#"{"tipWrench": {"force": [1, 2]}}"#)),
        "options.tipWrench.force: expected 3 numbers, got 2",
    );
    assert_error(
        rne(
            &arm,
            js(r#"{"tipWrench": {"force": [1, 2, 3], "torque": [0, 0, 0]}}"#),
        ),
        "options.tipWrench.torque: unknown field (expected one of force, moment)",
    );
    assert_error(
        rne(&arm, js(r#"{"tipWrench": [1, 2, 3]}"#)),
        "options.tipWrench: expected an object, got an array of 3",
    );
    assert_error(
        rne(&arm, js(r#"{"steps": "no"}"#)),
        "options.steps: expected true or false, got the text \"no\"",
    );
    assert_error(
        rne(&arm, JsValue::from_f64(5.0)),
        "options: expected an object, got the number 5",
    );
    // A getter that throws is an Error too, not an exception through the module.
    let throwing = js_sys::eval("({ get steps() { throw new Error('boom') } })").unwrap();
    assert_error(
        rne(&arm, throwing),
        "options.steps: could not be read (its getter threw Error: boom)",
    );
    assert_littlera_still_works(&arm);
}

#[wasm_bindgen_test]
fn bad_ik_targets_and_options_throw_errors_naming_them() {
    let arm = Robot::preset(JsValue::from_str("littlera")).unwrap();
    let ik = |arm: &Robot, target: &str, options: &str| arm.ik(js(target), Some(js(options)));
    let good = r#"{"mode": "position", "position": [0.2, 0, 0.1]}"#;
    assert_error(
        arm.ik(JsValue::UNDEFINED, None),
        "target: missing (an object { mode, position, rotation })",
    );
    assert_error(
        ik(&arm, r#"{"mode": "pos", "position": [0, 0, 0]}"#, "{}"),
        "target.mode: unknown mode \"pos\" (expected \"pose\", \"position\" or \"position+axis\")",
    );
    assert_error(
        ik(&arm, r#"{"position": [0, 0, 0]}"#, "{}"),
        "target.mode: missing (\"pose\", \"position\" or \"position+axis\")",
    );
    assert_error(
        ik(&arm, r#"{"mode": "pose", "position": [0, 0, 0]}"#, "{}"),
        "target.rotation: missing (9 numbers, row-major, or rpy: [roll, pitch, yaw]; needed for mode \"pose\")",
    );
    assert_error(
        ik(&arm, r#"{"mode": "position", "position": [0, 0]}"#, "{}"),
        "target.position: expected 3 numbers, got 2",
    );
    assert_error(
        ik(&arm, r#"{"mode": "position", "position": [0, 0, 0], "weight": 1}"#, "{}"),
        "target.weight: unknown field (expected one of mode, position, rotation, rpy, positionWeight, orientationWeight)",
    );
    // The core's own checks: a rotation that is one, weights > 0.
    let not_rotation = Target::new(
        TargetMode::Pose,
        DVec3::ZERO,
        DMat3::from_diagonal(DVec3::new(2.0, 1.0, 1.0)),
    );
    assert_error(
        ik(
            &arm,
            r#"{"mode": "pose", "position": [0, 0, 0], "rotation": [2, 0, 0, 0, 1, 0, 0, 0, 1]}"#,
            "{}",
        ),
        &not_rotation.validate().unwrap_err(),
    );
    assert_error(
        ik(
            &arm,
            r#"{"mode": "position", "position": [0, 0, 0], "positionWeight": 0}"#,
            "{}",
        ),
        "target.positionWeight: must be from 1e-6 to 1e6 (got 0)",
    );
    assert_error(
        ik(&arm, good, r#"{"solver": "fast"}"#),
        "options.solver: unknown solver \"fast\" (expected \"auto\", \"closed\" or \"numeric\")",
    );
    assert_error(
        ik(&arm, good, r#"{"seed": [0, 0]}"#),
        "options.seed: 2 entries but littlera has 5 joints",
    );
    assert_error(
        ik(&arm, good, r#"{"maxRestarts": -1}"#),
        "options.maxRestarts: expected a whole number from 0 to 10000, got -1",
    );
    assert_error(
        ik(&arm, good, r#"{"randomSeed": 1.5}"#),
        "options.randomSeed: expected a whole number from 0 to 9007199254740991, got 1.5",
    );
    assert_error(
        ik(&arm, good, r#"{"all": "yes"}"#),
        "options.all: expected true or false, got the text \"yes\"",
    );
    assert_error(
        ik(&arm, good, r#"{"positionTolerance": 0}"#),
        "options.positionTolerance: must be a number > 0 (got 0)",
    );
    assert_error(
        ik(&arm, good, r#"{"restarts": 3}"#),
        "options.restarts: unknown option (expected one of solver, seed, all, randomSeed, maxRestarts, maxIterations, positionTolerance, orientationTolerance)",
    );
    assert_littlera_still_works(&arm);
    // An error of the solver itself (here: no closed form for the Panda) is its message.
    let panda = Robot::preset(JsValue::from_str("panda")).unwrap();
    let model = preset("panda").unwrap();
    let options = IkOptions {
        solver: ik::Solver::Closed,
        ..IkOptions::default()
    };
    let target = Target::new(
        TargetMode::Position,
        DVec3::new(0.3, 0.0, 0.5),
        DMat3::IDENTITY,
    );
    let want = ik::solve(&model, &target, &options).expect_err("the Panda has no closed form");
    assert_error(
        panda.ik(
            js(r#"{"mode": "position", "position": [0.3, 0, 0.5]}"#),
            Some(js(r#"{"solver": "closed"}"#)),
        ),
        &want,
    );
}

#[wasm_bindgen_test]
fn junk_never_panics_and_leaves_the_robot_working() {
    // Every method with every kind of wrong value: each call must answer or throw
    // an Error; a panic would abort the test.
    let junk: Vec<JsValue> = vec![
        JsValue::UNDEFINED,
        JsValue::NULL,
        JsValue::TRUE,
        JsValue::from_f64(f64::NAN),
        JsValue::from_str(""),
        JsValue::from_str("[0,0,0,0,0]"),
        js("[]"),
        js("[[0], [0], [0], [0], [0]]"),
        js("[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]"),
        js("[1e308, -1e308, 1e308, 1e308, 1e308]"),
        js("{}"),
        js(r#"{"mode": "pose", "position": [1e308, 0, 0], "rotation": [1, 0, 0, 0, 1, 0, 0, 0, 1]}"#),
        js(r#"{"tipWrench": {"force": [1e308, 1e308, 1e308]}}"#),
        Array::new_with_length(1_000_000).into(),
        js_sys::eval("(() => { const a = [0, 0, 0, 0, 0]; Object.defineProperty(a, 1, { get() { throw 1 } }); return a })()").unwrap(),
        js_sys::Function::new_no_args("return 1").into(),
        js_sys::Symbol::for_("q").into(),
        JsValue::bigint_from_str("5"),
    ];
    let arm = Robot::preset(JsValue::from_str("littlera")).unwrap();
    let zero = || array(&[0.0; 5]);
    let mut errors = 0;
    let mut count = |ok: bool| errors += usize::from(!ok);
    for j in &junk {
        count(arm.fk(j.clone()).is_ok());
        count(arm.jacobian(j.clone()).is_ok());
        count(arm.rne(j.clone(), zero(), zero(), None).is_ok());
        count(arm.rne(zero(), zero(), zero(), Some(j.clone())).is_ok());
        count(arm.mass_matrix(j.clone()).is_ok());
        count(arm.gravity(j.clone()).is_ok());
        count(arm.forward_dynamics(zero(), j.clone(), zero()).is_ok());
        count(arm.kinetic_energy(j.clone(), zero()).is_ok());
        count(arm.potential_energy(j.clone()).is_ok());
        // (Few restarts: an unreachable target makes the numeric solver use them all.)
        count(arm.ik(j.clone(), Some(js(r#"{"maxRestarts": 2}"#))).is_ok());
        count(
            arm.ik(
                js(r#"{"mode": "position", "position": [0.2, 0, 0.1]}"#),
                Some(j.clone()),
            )
            .is_ok(),
        );
        count(Robot::from_json(j.clone()).is_ok());
        count(Robot::preset(j.clone()).is_ok());
        assert_littlera_still_works(&arm);
    }
    assert!(
        errors > 10 * junk.len(),
        "most junk is refused ({errors} errors)"
    );
}

// ---- What the page needs, so it does no maths of its own (issue 9). ----

/// The page's own JavaScript (web/panels/kinematics.js `rollPitchYaw`,
/// web/panels/ik.js `rotationOf`, web/panels/dynamics.js `stepLink` and `UNITS`),
/// copied verbatim: the API must give exactly what they computed.
const PAGE_JS: &str = r#"({
  rollPitchYaw(m) {
    const [r11, r12, , , r21, r22, , , r31, r32, r33] = [m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8], m[9], m[10]];
    const cb = Math.hypot(r11, r21);
    const beta = Math.atan2(-r31, cb);
    if (cb < 1e-12) {
      const gamma = beta > 0 ? Math.atan2(r12, r22) : -Math.atan2(r12, r22);
      return [gamma, beta, 0];
    }
    return [Math.atan2(r32, r33), beta, Math.atan2(r21, r11)];
  },
  rotationOf([g, b, a]) {
    const [cg, sg, cb, sb, ca, sa] = [Math.cos(g), Math.sin(g), Math.cos(b), Math.sin(b), Math.cos(a), Math.sin(a)];
    return [
      ca * cb, ca * sb * sg - sa * cg, ca * sb * cg + sa * sg,
      sa * cb, sa * sb * sg + ca * cg, sa * sb * cg - ca * sg,
      -sb, cb * sg, cb * cg,
    ];
  },
  stepLink(n, s) {
    return s < n ? { pass: "outward", link: s + 1 } : { pass: "inward", link: 2 * n - s };
  },
  UNITS: { omega: "rad/s", v: "m/s", vc: "m/s", omegadot: "rad/s²", vdot: "m/s²", vcdot: "m/s²", F: "N", N: "N·m", f: "N", n: "N·m", tau: "N·m" },
})"#;

/// Calls function `name` of [`PAGE_JS`] with `args`.
fn page_js(name: &str, args: &[JsValue]) -> JsValue {
    let page = js_sys::eval(PAGE_JS).unwrap();
    let f: js_sys::Function = get(&page, name).unchecked_into();
    f.apply(&page, &args.iter().collect::<Array>()).unwrap()
}

/// Asserts two lists of numbers agree to `tol`.
#[track_caller]
fn assert_numbers_close(got: &[f64], want: &[f64], tol: f64, what: &str) {
    assert_eq!(got.len(), want.len(), "{what}: lengths");
    for (k, (a, b)) in got.iter().zip(want).enumerate() {
        assert!((a - b).abs() <= tol, "{what}[{k}]: {a} vs {b}");
    }
}

#[wasm_bindgen_test]
fn fk_gives_the_tools_rotation_and_the_roll_pitch_yaw_the_page_computed() {
    for case in cases() {
        let name = get(&case, "preset").as_string().unwrap();
        let arm = Robot::preset(JsValue::from_str(&name)).unwrap();
        let fk = arm.fk(get(&case, "q")).unwrap();
        let tool = numbers(&get(&fk, "tool"));
        let rotation = numbers(&get(&fk, "toolRotation"));
        let want: Vec<f64> = [0, 1, 2, 4, 5, 6, 8, 9, 10]
            .iter()
            .map(|&k| tool[k])
            .collect();
        assert_eq!(
            rotation, want,
            "{name}: the tool's rotation is its 3x3 part"
        );
        // Exactly the page's roll-pitch-yaw, for the tool and for every frame.
        let rpy = numbers(&get(&fk, "toolRpy"));
        let page = numbers(&page_js("rollPitchYaw", &[get(&fk, "tool")]));
        assert_numbers_close(&rpy, &page, 1e-15, &format!("{name} toolRpy"));
        let frames = items(&get(&fk, "frames"));
        let frames_rpy = items(&get(&fk, "framesRpy"));
        assert_eq!(frames_rpy.len(), arm.dof(), "{name}");
        for (k, (t, a)) in frames.iter().zip(&frames_rpy).enumerate() {
            let page = numbers(&page_js("rollPitchYaw", std::slice::from_ref(t)));
            assert_numbers_close(&numbers(a), &page, 1e-15, &format!("{name} framesRpy[{k}]"));
        }
        // The angles give the rotation back (Craig (2.64) undoes (2.66)).
        let back = numbers(&Robot::rotation_from_rpy(array(&rpy)).unwrap());
        assert_numbers_close(&back, &rotation, 1e-12, &format!("{name} rotationFromRpy"));
    }
}

#[wasm_bindgen_test]
fn rotation_from_rpy_is_the_pages_rotation_and_checks_its_argument() {
    // Craig's X-Y-Z fixed angles: roll gamma about x, then pitch beta about y, then
    // yaw alpha about z, all about fixed axes. Pure rotations first:
    let quarter = std::f64::consts::FRAC_PI_2;
    let yaw = numbers(&Robot::rotation_from_rpy(array(&[0.0, 0.0, quarter])).unwrap());
    assert_numbers_close(
        &yaw,
        &[0., -1., 0., 1., 0., 0., 0., 0., 1.],
        1e-15,
        "yaw 90",
    );
    let roll = numbers(&Robot::rotation_from_rpy(array(&[quarter, 0.0, 0.0])).unwrap());
    assert_numbers_close(
        &roll,
        &[1., 0., 0., 0., 0., -1., 0., 1., 0.],
        1e-15,
        "roll 90",
    );
    for rpy in [[0.3, -0.2, 1.1], [-2.5, 1.2, 0.4], [1.0, quarter, -0.7]] {
        let got = numbers(&Robot::rotation_from_rpy(array(&rpy)).unwrap());
        let page = numbers(&page_js("rotationOf", &[array(&rpy)]));
        assert_numbers_close(&got, &page, 1e-15, &format!("{rpy:?}"));
    }
    assert_error(
        Robot::rotation_from_rpy(array(&[0.1, 0.2])),
        "rpy: expected 3 numbers, got 2",
    );
    assert_error(
        Robot::rotation_from_rpy(array(&[0.1, f64::NAN, 0.0])),
        "rpy[1]: not a finite number (NaN)",
    );
}

#[wasm_bindgen_test]
fn an_ik_target_may_give_its_orientation_as_roll_pitch_yaw() {
    let arm = Robot::preset(JsValue::from_str("puma560")).unwrap();
    let fk = arm.fk(array(&[0.3, -0.6, 0.4, 0.5, -0.7, 0.2])).unwrap();
    let tool = numbers(&get(&fk, "tool"));
    let position = array(&[tool[3], tool[7], tool[11]]);
    let target = |key: &str, value: JsValue| {
        let t = Object::new();
        Reflect::set(&t, &"mode".into(), &"pose".into()).unwrap();
        Reflect::set(&t, &"position".into(), &position).unwrap();
        Reflect::set(&t, &key.into(), &value).unwrap();
        JsValue::from(t)
    };
    let options = || Some(js(r#"{"all": true}"#));
    let by_rotation = arm
        .ik(target("rotation", get(&fk, "toolRotation")), options())
        .unwrap();
    let by_rpy = arm
        .ik(target("rpy", get(&fk, "toolRpy")), options())
        .unwrap();
    assert_eq!(get(&by_rpy, "status").as_string().unwrap(), "reached");
    assert_same(&by_rpy, &by_rotation, "ik by rpy", true);
    // Both at once is ambiguous; a wrong length names the field.
    let both = target("rpy", get(&fk, "toolRpy"));
    Reflect::set(&both, &"rotation".into(), &get(&fk, "toolRotation")).unwrap();
    assert_error(
        arm.ik(both, None),
        "target.rpy: give the orientation as rotation or as rpy, not both",
    );
    assert_error(
        arm.ik(target("rpy", array(&[0.0, 0.0])), None),
        "target.rpy: expected 3 numbers, got 2",
    );
}

#[wasm_bindgen_test]
fn steps_carry_their_group_symbol_unit_and_joint() {
    for name in ["littlera", "stanford"] {
        let arm = Robot::preset(JsValue::from_str(name)).unwrap();
        let n = arm.dof();
        let model = preset(name).unwrap();
        let rne = arm
            .rne(
                array(&vec![0.2; n]),
                array(&vec![0.4; n]),
                array(&vec![0.1; n]),
                None,
            )
            .unwrap();
        let units = get(&js_sys::eval(PAGE_JS).unwrap(), "UNITS");
        let mut groups = Vec::new();
        for step in items(&get(&rne, "steps")) {
            let text = |key: &str| get(&step, key).as_string().unwrap();
            let link = get(&step, "link").as_f64().unwrap() as usize;
            let group = get(&step, "group").as_f64().unwrap();
            // The group is the stepper step the page's stepLink maps to this link.
            let walk = page_js("stepLink", &[JsValue::from(n as f64), JsValue::from(group)]);
            assert_eq!(get(&walk, "pass").as_string().unwrap(), text("pass"));
            assert_eq!(get(&walk, "link").as_f64().unwrap() as usize, link);
            groups.push(group as usize);
            // The left-hand side, without splitting the equation.
            assert_eq!(
                Some(text("symbol").as_str()),
                text("equation").split(" = ").next()
            );
            assert_eq!(
                Some(text("symbolLatex").as_str()),
                text("latex").split(" = ").next()
            );
            let joint = match model.joints[link - 1].kind {
                littlera::JointType::Revolute => "revolute",
                littlera::JointType::Prismatic => "prismatic",
            };
            assert_eq!(text("joint"), joint);
            // The page's unit table, but a prismatic joint's force in N.
            let quantity = text("quantity");
            let unit = if quantity == "tau" && joint == "prismatic" {
                "N".to_string()
            } else {
                get(&units, &quantity).as_string().unwrap()
            };
            assert_eq!(text("unit"), unit, "{name}: {}", text("equation"));
        }
        // Groups run 0..2n-1 in order, each with its link's steps together.
        groups.dedup();
        assert_eq!(groups, (0..2 * n).collect::<Vec<_>>(), "{name}");
    }
}

#[wasm_bindgen_test]
fn term_labels_keep_their_accents() {
    // Step 1's terms, as a new user saw them without dots on the page.
    let arm = Robot::preset(JsValue::from_str("littlera")).unwrap();
    let zero = || array(&[0.0; 5]);
    let rne = arm.rne(zero(), zero(), zero(), None).unwrap();
    let steps = items(&get(&rne, "steps"));
    let term = |s: usize, k: usize, key: &str| {
        let terms = items(&get(&steps[s], "terms"));
        get(&terms[k], key).as_string().unwrap()
    };
    assert_eq!(term(0, 1, "label"), "θ\u{307}₁ ¹Ẑ₁");
    assert_eq!(term(0, 1, "latex"), "\\dot\\theta_{1}\\,{}^{1}\\hat Z_{1}");
    let omegadot = (0..steps.len())
        .find(|&s| get(&steps[s], "quantity").as_string().unwrap() == "omegadot")
        .unwrap();
    assert_eq!(term(omegadot, 0, "label"), "¹₀R ⁰ω\u{307}₀");
    assert_eq!(
        term(omegadot, 0, "latex"),
        "{}^{1}_{0}R\\,{}^{0}\\dot\\omega_{0}"
    );
}

// ---- Each link's velocities (issue 17). ----

/// A 4x4 row-major transform's rotation and translation.
fn rotation_translation(t: &[f64]) -> (DMat3, DVec3) {
    let r = [t[0], t[1], t[2], t[4], t[5], t[6], t[8], t[9], t[10]];
    (rotation_from_row_major(&r), DVec3::new(t[3], t[7], t[11]))
}

#[wasm_bindgen_test]
fn rne_gives_each_links_velocities_with_their_steps() {
    // LittleRA and the PUMA are modified D-H: fk's frames are the recursion's frames.
    for name in ["littlera", "puma560"] {
        let arm = Robot::preset(JsValue::from_str(name)).unwrap();
        let n = arm.dof();
        let q: Vec<f64> = (0..n).map(|i| 0.3 - 0.2 * i as f64).collect();
        let qd: Vec<f64> = (0..n).map(|i| 0.5 + 0.3 * i as f64).collect();
        let rne = arm
            .rne(array(&q), array(&qd), array(&vec![0.2; n]), None)
            .unwrap();
        let links = items(&get(&rne, "links"));
        let steps = items(&get(&rne, "steps"));
        // Each outward link step: its velocities, then their rates and the forces.
        let order = ["omega", "v", "vc", "omegadot", "vdot", "vcdot", "F", "N"];
        for (k, step) in steps[..8 * n].iter().enumerate() {
            let quantity = get(step, "quantity").as_string().unwrap();
            assert_eq!(quantity, order[k % 8], "{name} step {k}");
            assert_eq!(get(step, "group").as_f64().unwrap() as usize, k / 8);
            if quantity == "v" || quantity == "vc" {
                assert_eq!(get(step, "unit").as_string().unwrap(), "m/s");
            }
        }
        let vc2 = steps.iter().find(|s| {
            get(s, "quantity").as_string().unwrap() == "vc" && get(s, "link").as_f64() == Some(2.0)
        });
        assert_eq!(
            get(vc2.unwrap(), "equation").as_string().unwrap(),
            "²vC₂ = ²v₂ + ²ω₂ × ²PC₂"
        );
        // The tool's velocity from the last link (Craig (5.46)) is J qd.
        let fk = arm.fk(array(&q)).unwrap();
        let (r_n, p_n) = rotation_translation(&numbers(&items(&get(&fk, "frames"))[n - 1]));
        let (_, p_tool) = rotation_translation(&numbers(&get(&fk, "tool")));
        let last = &links[n - 1];
        let w = DVec3::from_slice(&numbers(&get(last, "omega")));
        let v = DVec3::from_slice(&numbers(&get(last, "v")));
        let lever = r_n.transpose() * (p_tool - p_n);
        let tool_v = r_n * (v + w.cross(lever));
        let jacobian: Vec<Vec<f64>> = items(&arm.jacobian(array(&q)).unwrap())
            .iter()
            .map(numbers)
            .collect();
        let jqd: Vec<f64> = jacobian
            .iter()
            .map(|row| row.iter().zip(&qd).map(|(a, b)| a * b).sum())
            .collect();
        assert_numbers_close(
            &tool_v.to_array(),
            &jqd[..3],
            1e-12,
            &format!("{name} J qd"),
        );
        assert_numbers_close(
            &(r_n * w).to_array(),
            &jqd[3..],
            1e-12,
            &format!("{name} J qd"),
        );
        // Without the steps the links have their velocities all the same.
        let fast = arm
            .rne(
                array(&q),
                array(&qd),
                array(&vec![0.2; n]),
                Some(js(r#"{"steps": false}"#)),
            )
            .unwrap();
        for (i, link) in items(&get(&fast, "links")).iter().enumerate() {
            for key in ["v", "vc"] {
                assert_eq!(
                    numbers(&get(link, key)),
                    numbers(&get(&links[i], key)),
                    "{name} {key}"
                );
            }
        }
    }
}

// ---- Issue 10: the other convention, a base, point masses. ----

/// The numbers of a JS array of arrays, flattened.
fn rows(v: &JsValue) -> Vec<f64> {
    items(v).iter().flat_map(numbers).collect()
}

/// Asserts two lists of numbers agree to `TOLERANCE`, relative to their size.
#[track_caller]
fn assert_relatively_close(got: &[f64], want: &[f64], what: &str) {
    assert_eq!(got.len(), want.len(), "{what}: lengths");
    for (k, (a, b)) in got.iter().zip(want).enumerate() {
        let scale = 1f64.max(a.abs()).max(b.abs());
        assert!(
            (a - b).abs() <= TOLERANCE * scale,
            "{what}[{k}]: {a} vs {b}"
        );
    }
}

#[wasm_bindgen_test]
fn to_convention_gives_the_same_arm_and_converts_back_on_every_preset() {
    for case in cases() {
        let name = get(&case, "preset").as_string().unwrap();
        let mut arm = Robot::preset(JsValue::from_str(&name)).unwrap();
        let convention = get(&arm.model().unwrap(), "convention")
            .as_string()
            .unwrap();
        let other = if convention == "modified" {
            "standard"
        } else {
            "modified"
        };
        let mut converted = arm.to_convention(JsValue::from_str(other)).unwrap();
        assert_eq!(
            get(&converted.model().unwrap(), "convention")
                .as_string()
                .unwrap(),
            other
        );
        let (q, qd, qdd) = (get(&case, "q"), get(&case, "qd"), get(&case, "qdd"));
        let what = format!("{name} in {other} D-H");
        assert_relatively_close(
            &numbers(&get(&converted.fk(q.clone()).unwrap(), "tool")),
            &numbers(&get(&arm.fk(q.clone()).unwrap(), "tool")),
            &format!("{what}: tool"),
        );
        assert_relatively_close(
            &rows(&converted.jacobian(q.clone()).unwrap()),
            &rows(&arm.jacobian(q.clone()).unwrap()),
            &format!("{what}: J"),
        );
        let no_steps = || Some(js(r#"{"steps": false}"#));
        let tau = |r: &mut Robot| {
            numbers(&get(
                &r.rne(q.clone(), qd.clone(), qdd.clone(), no_steps())
                    .unwrap(),
                "tau",
            ))
        };
        assert_relatively_close(
            &tau(&mut converted),
            &tau(&mut arm),
            &format!("{what}: tau"),
        );
        assert_relatively_close(
            &rows(&converted.mass_matrix(q.clone()).unwrap()),
            &rows(&arm.mass_matrix(q.clone()).unwrap()),
            &format!("{what}: M"),
        );
        assert_relatively_close(
            &numbers(&converted.gravity(q.clone()).unwrap()),
            &numbers(&arm.gravity(q.clone()).unwrap()),
            &format!("{what}: g"),
        );
        // Back again: the original rows.
        let back = converted
            .to_convention(JsValue::from_str(&convention))
            .unwrap();
        assert_same(
            &get(&back.model().unwrap(), "joints"),
            &get(&arm.model().unwrap(), "joints"),
            &format!("{what}: back"),
            true,
        );
    }
    let arm = Robot::preset(JsValue::from_str("littlera")).unwrap();
    assert_error(
        arm.to_convention(JsValue::from_str("craig")),
        "convention: unknown convention \"craig\" (expected \"standard\" or \"modified\")",
    );
    assert_error(
        arm.to_convention(JsValue::UNDEFINED),
        "convention: expected a string, got undefined",
    );
}

#[wasm_bindgen_test]
fn a_base_is_part_of_the_model_and_bad_bases_throw_errors_naming_it() {
    let arm = Robot::preset(JsValue::from_str("littlera")).unwrap();
    // model() includes the base: the identity for a preset.
    assert_eq!(
        rows(&get(&arm.model().unwrap(), "base")),
        [1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0]
    );
    let with_base = |base: &str| {
        let mut model: serde_json::Value = serde_json::from_str(&arm.to_json()).unwrap();
        model["base"] = serde_json::from_str(base).unwrap();
        Robot::from_json(JsValue::from_str(&model.to_string()))
    };
    // Turned 90 degrees about x and raised: the tool moves with it.
    let turned = with_base("[[1, 0, 0, 0], [0, 0, -1, 0], [0, 1, 0, 0.5], [0, 0, 0, 1]]").unwrap();
    let tool = numbers(&get(&turned.fk(array(&[0.0; 5])).unwrap(), "tool"));
    // (290, 0, 70) mm in frame {0} is (290, -70, 500) mm in the world.
    assert_relatively_close(&[tool[3], tool[7], tool[11]], &[0.29, -0.07, 0.5], "tool");
    for (base, message) in [
        ("[[1, 0, 0], [0, 1, 0], [0, 0, 1]]", "base: expected 4 rows of 4 numbers, got 3 rows"),
        (
            "[[1, 0, 0, 0], [0, 3, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]",
            "base: the rotation part is not a rotation (orthonormal, determinant +1), so this is not a rigid transform",
        ),
        (
            "[[1, 0, 0, 0], [0, 1, 0, \"x\"], [0, 0, 1, 0], [0, 0, 0, 1]]",
            "base[1][3]: not a finite number (the text \"x\")",
        ),
        (
            "[[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [1, 0, 0, 1]]",
            "base[3]: the last row of a transform must be [0, 0, 0, 1]",
        ),
    ] {
        assert_error(with_base(base), message);
    }
}

#[wasm_bindgen_test]
fn point_masses_and_massless_links_work_in_the_browser() {
    // craig2r against Craig (6.60) at one state.
    let arm = Robot::preset(JsValue::from_str("craig2r")).unwrap();
    let (q, qd, qdd): ([f64; 2], [f64; 2], [f64; 2]) = ([0.4, -0.9], [1.2, -0.5], [0.3, 2.0]);
    let [tau1, tau2] = common::craig_6_60((1.0, 0.8, 2.0, 1.0, 9.81), &q, &qd, &qdd);
    let answer = arm.rne(array(&q), array(&qd), array(&qdd), None).unwrap();
    assert_relatively_close(&numbers(&get(&answer, "tau")), &[tau1, tau2], "tau (6.60)");
    // LittleRA with a massless last link: forward dynamics throws, naming joint 5;
    // rne, gravity and the mass matrix answer.
    let mut model: serde_json::Value =
        serde_json::from_str(&preset("littlera").unwrap().to_json()).unwrap();
    model["links"][4] = serde_json::json!({ "mass": 0, "inertia": [0, 0, 0, 0, 0, 0] });
    let arm = Robot::from_json(JsValue::from_str(&model.to_string())).unwrap();
    let zero = || array(&[0.0; 5]);
    let result = arm.forward_dynamics(zero(), zero(), zero());
    let Err(error) = result else {
        panic!("forward dynamics of a singular M answered");
    };
    let message = String::from(error.message());
    assert!(message.contains("the row of joint 5 is empty"), "{message}");
    assert_eq!(numbers(&arm.gravity(zero()).unwrap())[4], 0.0);
    assert_eq!(rows(&arm.mass_matrix(zero()).unwrap())[24], 0.0);
    assert!(arm.rne(zero(), zero(), zero(), None).is_ok());
    assert_littlera_still_works(&Robot::preset(JsValue::from_str("littlera")).unwrap());
}

// ---- Arguments whose reading throws (issue 11). ----

/// A JS value made by a snippet of JavaScript.
fn eval(code: &str) -> JsValue {
    js_sys::eval(code).unwrap_or_else(|_| panic!("bad JavaScript in the test: {code}"))
}

/// A Proxy of `target` (JavaScript), revoked: even `Array.isArray` throws on it.
fn revoked(target: &str) -> JsValue {
    eval(&format!(
        "(() => {{ const {{ proxy, revoke }} = Proxy.revocable({target}, {{}}); revoke(); return proxy; }})()"
    ))
}

#[wasm_bindgen_test]
fn arguments_whose_reading_throws_are_errors_naming_them() {
    // Before the fix `Array.isArray` on a revoked Proxy threw through the module:
    // here, through this test's frames, failing it.
    let arm = Robot::preset(JsValue::from_str("littlera")).unwrap();
    let zero = || array(&[0.0; 5]);
    let revoked_array = "q: could not be read (TypeError: Cannot perform 'IsArray' on a proxy that has been revoked)";
    assert_error(arm.fk(revoked("[]")), revoked_array);
    assert_error(
        arm.rne(zero(), zero(), zero(), Some(revoked("{}"))),
        "options: could not be read (TypeError: Cannot perform 'IsArray' on a proxy that has been revoked)",
    );
    let getter = eval(
        "(() => { const a = [0, 0, 0, 0, 0]; Object.defineProperty(a, 2, { get() { throw new RangeError('no') } }); return a })()",
    );
    assert_error(
        arm.forward_dynamics(zero(), getter.clone(), zero()),
        "qd[2]: could not be read (its getter threw RangeError: no)",
    );
    assert_error(
        arm.ik(eval("({ get mode() { throw 'no mode' } })"), None),
        "target.mode: could not be read (its getter threw \"no mode\")",
    );
    assert_error(
        Robot::from_json(eval("({ toJSON() { throw new Error('no JSON') } })")),
        "text: this object cannot be written as JSON (Error: no JSON)",
    );
    assert_error(
        Robot::preset(revoked("{}")),
        "name: expected a string, got an object that cannot be read (a revoked Proxy?)",
    );
    // Many of them, and the arm still answers.
    for _ in 0..1000 {
        assert!(arm.fk(revoked("[]")).is_err());
        assert!(arm.kinetic_energy(zero(), getter.clone()).is_err());
    }
    assert_littlera_still_works(&arm);
}

#[wasm_bindgen_test]
fn arguments_out_of_range_are_errors_and_answers_are_finite() {
    // Issue 11: qd >= 1e155 and qdd = 1e308 gave NaN and Infinity without an Error.
    let arm = Robot::preset(JsValue::from_str("littlera")).unwrap();
    let q = || array(&[0.3, 0.6, -0.9, 0.4, 0.2]);
    let big = |x: f64| array(&[0.0, x, 0.0, 0.0, 0.0]);
    let qd_range = "(at most 1e6 in size, rad/s or m/s)";
    assert_error(
        arm.rne(q(), big(1e155), q(), None),
        &format!("qd[1]: 1e+155 is out of range {qd_range}"),
    );
    assert_error(
        arm.kinetic_energy(q(), big(1e200)),
        &format!("qd[1]: 1e+200 is out of range {qd_range}"),
    );
    assert_error(
        arm.forward_dynamics(q(), big(-1e155), q()),
        &format!("qd[1]: -1e+155 is out of range {qd_range}"),
    );
    assert_error(
        arm.rne(q(), q(), big(1e308), None),
        "qdd[1]: 1e+308 is out of range (at most 1e12 in size, rad/s^2 or m/s^2)",
    );
    // At the edges of the ranges every number is finite.
    let edge = |x: f64| array(&[x, -x, x, -x, x]);
    let tau = get(
        &arm.rne(edge(1e6), edge(1e6), edge(1e12), None).unwrap(),
        "tau",
    );
    assert!(numbers(&tau).iter().all(|x| x.is_finite()), "{tau:?}");
    assert!(arm
        .kinetic_energy(edge(1e6), edge(1e6))
        .unwrap()
        .is_finite());
    let qdd = arm
        .forward_dynamics(edge(1e6), edge(1e6), edge(1e12))
        .unwrap();
    assert!(numbers(&qdd).iter().all(|x| x.is_finite()), "{qdd:?}");
}

#[wasm_bindgen_test]
fn a_long_preset_name_is_echoed_cut_short() {
    // Issue 11: a 1-million-character name gave a 1-million-character message.
    let name = "x".repeat(1_000_000);
    let Err(error) = Robot::preset(JsValue::from_str(&name)) else {
        panic!("no such preset");
    };
    let message = String::from(error.message());
    assert!(message.len() < 200, "{} characters", message.len());
    assert!(message.contains("(1000000 characters)"), "{message}");
}
