//! `arm.simulate(spec)` and `arm.statics(q, wrench)` in the browser (a module of
//! the wasm_api test binary, so the browser starts once):
//!
//! - The answer's series are the core's run of the same spec, number for number,
//!   as `Float64Array`s of the documented lengths; events and warnings as plain
//!   objects.
//! - A trajectory's spec or its result is a reference as it is (the result's
//!   extra fields ignored).
//! - Statics equal `rne` at rest with the tip wrench, less gravity.
//! - Every bad spec throws an `Error` naming the field; junk never panics and the
//!   `Robot` keeps working.

use glam::DVec3;
use js_sys::{Array, Float64Array, Reflect};
use littlera::api::Robot;
use littlera::model::presets::preset;
use littlera::simulation::{simulate, Controller, Gains, Integrator, Reference, Spec};
use littlera::{trajectory, Data};
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::*;

use super::{array, assert_error, get, js, numbers};

/// The numbers of a `Float64Array` field.
fn series(v: &JsValue, key: &str) -> Vec<f64> {
    let x = get(v, key);
    assert!(
        x.is_instance_of::<Float64Array>(),
        "{key} is a Float64Array"
    );
    x.unchecked_into::<Float64Array>().to_vec()
}

/// A quintic as `arm.trajectory` gives it (21 samples, t, q, qd, qdd as
/// Float64Arrays among other fields), and the core's plan of the same.
fn quintic(arm: &Robot, a: &[f64], b: &[f64], duration: f64) -> (JsValue, Reference) {
    let spec = js(r#"{ "kind": "quintic", "samples": 21 }"#);
    set(&spec, "from", &array(a));
    set(&spec, "to", &array(b));
    set(&spec, "duration", &JsValue::from_f64(duration));
    let planned = arm.trajectory(spec).unwrap();
    let model = preset(&arm.name()).unwrap();
    let core = trajectory::plan(
        &model,
        &mut Data::new(&model),
        &trajectory::Spec::new(trajectory::Motion::quintic(
            a.to_vec(),
            b.to_vec(),
            duration,
        ))
        .with_samples(21),
    )
    .unwrap();
    (planned, Reference::from(&core))
}

/// Sets `key` of `object`.
fn set(object: &JsValue, key: &str, value: &JsValue) {
    Reflect::set(object, &JsValue::from_str(key), value).unwrap();
}

#[wasm_bindgen_test]
fn the_answer_is_the_cores_run() {
    let arm = Robot::preset(JsValue::from_str("littlera")).unwrap();
    let a = [0.0, 0.3, -0.5, 0.2, 0.0];
    let b = [0.6, 0.9, -1.0, 0.6, 0.5];
    let (reference, core_reference) = quintic(&arm, &a, &b, 1.0);
    let spec = js(
        r#"{ "controller": { "kind": "computed-torque", "naturalFrequency": 25 },
                       "duration": 1.2, "step": 0.002, "controlRate": 250,
                       "torqueLimit": [2, 0.3, 1, 0.5, 0.05] }"#,
    );
    set(&spec, "reference", &reference);
    let run = arm.simulate(spec).unwrap();
    // The core, on the same spec.
    let model = preset("littlera").unwrap();
    let mut core = Spec::new(Controller::ComputedTorque(Gains::Frequency {
        natural_frequency: 25.0,
        damping: 1.0,
    }));
    core.reference = core_reference;
    core.duration = Some(1.2);
    core.integrator = Integrator::Rk4 { step: 0.002 };
    core.control_rate = Some(250.0);
    core.torque_limit = Some(vec![2.0, 0.3, 1.0, 0.5, 0.05]);
    let want = simulate(&model, &core).unwrap();
    let samples = want.len();
    assert_eq!(get(&run, "samples").as_f64(), Some(samples as f64));
    assert_eq!(get(&run, "dof").as_f64(), Some(5.0));
    for (key, values, width) in [
        ("t", &want.t, 1),
        ("q", &want.q, 5),
        ("qd", &want.qd, 5),
        ("tauCommanded", &want.tau_commanded, 5),
        ("tauApplied", &want.tau_applied, 5),
        ("error", &want.error, 5),
        ("tool", &want.tool, 3),
        ("toolReference", &want.tool_reference, 3),
        ("contactForce", &want.contact_force, 3),
        ("energy", &want.energy, 1),
        ("work", &want.work, 1),
    ] {
        let got = series(&run, key);
        assert_eq!(got.len(), samples * width, "{key}");
        assert_eq!(&got, values, "{key}");
    }
    assert_eq!(get(&run, "energyDrift").as_f64(), Some(want.energy_drift));
    assert_eq!(get(&run, "completed").as_bool(), Some(true));
    // The shoulder's 0.3 N m cannot hold the arm up: it saturates, and the arm
    // falls to its stop. Events as plain objects.
    let events: Vec<JsValue> = get(&run, "events")
        .unchecked_into::<Array>()
        .iter()
        .collect();
    assert_eq!(events.len(), want.events.len());
    let first = &events[0];
    assert_eq!(
        get(first, "kind").as_string().unwrap(),
        want.events[0].kind.name()
    );
    assert_eq!(get(first, "t").as_f64(), Some(want.events[0].t));
    assert!(get(first, "message")
        .as_string()
        .unwrap()
        .contains("saturates"));
    assert!(
        events.iter().any(
            |e| get(e, "kind").as_string().as_deref() == Some("saturationStart")
                && get(e, "joint").as_f64() == Some(1.0)
        ),
        "the shoulder saturates"
    );
    assert!(events.iter().any(|e| {
        get(e, "kind").as_string().as_deref() == Some("limitStopEnter")
            && get(e, "side").as_string().as_deref() == Some("lower")
    }));
    let warnings = get(&run, "warnings").unchecked_into::<Array>();
    assert_eq!(warnings.length() as usize, want.warnings.len());
}

#[wasm_bindgen_test]
fn a_trajectory_or_its_result_is_a_reference() {
    let arm = Robot::preset(JsValue::from_str("littlera")).unwrap();
    let quintic = r#"{ "kind": "quintic", "from": [0, 0.3, -0.5, 0.2, 0],
                       "to": [0.6, 0.9, -1.0, 0.6, 0.5], "duration": 1 }"#;
    let planned = arm.trajectory(js(quintic)).unwrap();
    let with_result = js(r#"{ "controller": { "kind": "computed-torque" } }"#);
    set(&with_result, "reference", &planned);
    let a = arm.simulate(with_result).unwrap();
    let with_spec = js(r#"{ "controller": { "kind": "computed-torque" } }"#);
    set(&with_spec, "reference", &js(quintic));
    let b = arm.simulate(with_spec).unwrap();
    // Until the trajectory's end (1 s), from its start at rest, and the same run.
    assert_eq!(get(&a, "samples").as_f64(), Some(1001.0));
    assert_eq!(series(&a, "q"), series(&b, "q"));
    assert_eq!(&series(&a, "q")[..5], &[0.0, 0.3, -0.5, 0.2, 0.0]);
    let worst = series(&a, "error")
        .iter()
        .fold(0.0f64, |m, e| m.max(e.abs()));
    assert!(
        worst < 1e-6,
        "computed torque tracks the quintic: {worst:e}"
    );
    // The trajectory's own checks, named under spec.reference.
    let bad = js(
        r#"{ "reference": { "kind": "quintic", "from": [0, 0, 0, 0, 0],
                                     "to": [1, 1, 1, 1, 1], "duration": -1 } }"#,
    );
    let message = String::from(arm.simulate(bad).unwrap_err().message());
    assert!(message.starts_with("spec.reference.duration:"), "{message}");
    let bad = js(
        r#"{ "reference": { "kind": "quintic", "from": [0, 0], "to": [1, 1], "duration": 1 } }"#,
    );
    let message = String::from(arm.simulate(bad).unwrap_err().message());
    assert!(message.starts_with("spec.reference.from:"), "{message}");
}

#[wasm_bindgen_test]
fn set_points_walls_and_plain_arrays_work() {
    let arm = Robot::preset(JsValue::from_str("planar2r")).unwrap();
    // Impedance against a wall, the reference a set point of plain numbers.
    let run = arm
        .simulate(js(
            r#"{ "controller": { "kind": "impedance", "stiffness": 300, "target": [1.25, -0.3, 0] },
                          "from": [-0.9, 1.6], "duration": 1.5,
                          "wall": { "point": [1.2, 0, 0], "normal": [-1, 0, 0] },
                          "integrator": "rk45", "rtol": 1e-6, "atol": 1e-8 }"#,
        ))
        .unwrap();
    let n = get(&run, "samples").as_f64().unwrap() as usize;
    let f = series(&run, "contactForce");
    let tool = series(&run, "tool");
    let (force, x) = (DVec3::from_slice(&f[3 * (n - 1)..]), tool[3 * (n - 1)]);
    // At rest: the wall's k delta and the impedance's K e balance.
    let k = littlera::simulation::wall::DEFAULT_WALL_STIFFNESS;
    assert!(
        (force.x + k * (x - 1.2)).abs() < 1e-3 * force.length(),
        "{force} at {x}"
    );
    assert!((force.x - 300.0 * (x - 1.25)).abs() < 1e-3 * force.length());
    let kinds: Vec<String> = get(&run, "events")
        .unchecked_into::<Array>()
        .iter()
        .map(|e| get(&e, "kind").as_string().unwrap())
        .collect();
    assert_eq!(kinds.first().map(String::as_str), Some("contactMade"));
    // A hold at from, with no controller: the planar arm falls, and the record
    // says how accurate it was.
    let run = arm
        .simulate(js(
            r#"{ "from": [0.3, 0.2], "duration": 0.5, "stops": false, "friction": false }"#,
        ))
        .unwrap();
    let drift = get(&run, "energyDrift").as_f64().unwrap();
    assert!(drift > 0.0 && drift < 1e-8, "drift {drift}");
    let energy = series(&run, "energy");
    let work = series(&run, "work");
    assert!(
        work.iter().all(|w| w.abs() < 1e-9),
        "no work without a controller"
    );
    assert!((energy[energy.len() - 1] - energy[0]).abs() < 1e-6);
}

#[wasm_bindgen_test]
fn statics_equal_newton_euler_at_rest() {
    let arm = Robot::preset(JsValue::from_str("puma560")).unwrap();
    let q = array(&[0.3, -0.6, 0.4, 0.2, -0.5, 0.1]);
    let z = || array(&[0.0; 6]);
    let wrench = js(r#"{ "force": [3, -4, 10], "moment": [0.2, 0.5, -0.1] }"#);
    let tau = numbers(&arm.statics(q.clone(), wrench.clone()).unwrap());
    let options = js(r#"{ "steps": false }"#);
    set(&options, "tipWrench", &wrench);
    let with = numbers(&get(
        &arm.rne(q.clone(), z(), z(), Some(options)).unwrap(),
        "tau",
    ));
    let g = numbers(&arm.gravity(q.clone()).unwrap());
    for i in 0..6 {
        assert!((tau[i] - (with[i] - g[i])).abs() < 1e-10, "joint {i}");
    }
    // The same wrench in the base frame gives the same torques.
    let model = preset("puma560").unwrap();
    let r = littlera::kinematics::tool_pose(&model, &[0.3, -0.6, 0.4, 0.2, -0.5, 0.1]).matrix3;
    let (f, m) = (
        r * DVec3::new(3.0, -4.0, 10.0),
        r * DVec3::new(0.2, 0.5, -0.1),
    );
    let base = js(r#"{ "frame": "base" }"#);
    set(&base, "force", &array(&f.to_array()));
    set(&base, "moment", &array(&m.to_array()));
    let tau_base = numbers(&arm.statics(q, base).unwrap());
    for i in 0..6 {
        assert!((tau_base[i] - tau[i]).abs() < 1e-10, "joint {i}");
    }
}

#[wasm_bindgen_test]
fn bad_specs_throw_errors_naming_the_field() {
    let arm = Robot::preset(JsValue::from_str("littlera")).unwrap();
    let bad = |spec: &str, message: &str| assert_error(arm.simulate(js(spec)), message);
    bad(
        "null",
        "spec: missing (an object { controller, reference, duration, ... })",
    );
    bad(r#"{ "duration": 1, "colour": 1 }"#, "spec.colour: unknown field (expected one of controller, reference, from, duration, step, controlRate, outputStep, integrator, rtol, atol, maxStep, payload, wall, friction, stops, torqueLimit)");
    bad(
        "{}",
        "spec.duration: missing (s; needed unless the reference moves)",
    );
    bad(
        r#"{ "duration": -1 }"#,
        "spec.duration: must be a finite number > 0 (got -1)",
    );
    bad(
        r#"{ "duration": "1" }"#,
        "spec.duration: expected a number, got the text \"1\"",
    );
    bad(
        r#"{ "duration": 1, "from": [0, 0] }"#,
        "spec.from: 2 entries but littlera has 5 joints",
    );
    bad(
        r#"{ "duration": 1, "step": 0 }"#,
        "spec.step: must be a finite number > 0 (got 0)",
    );
    bad(r#"{ "duration": 1, "integrator": "euler" }"#, "spec.integrator: unknown integrator \"euler\" (expected \"rk4\", \"semi-implicit-euler\" or \"rk45\")");
    bad(
        r#"{ "duration": 1, "rtol": 1e-6 }"#,
        "spec.rtol: only for integrator \"rk45\" (this run uses \"rk4\")",
    );
    bad(
        r#"{ "duration": 1, "integrator": "rk45", "step": 0.001 }"#,
        "spec.step: rk45 chooses its own steps (bound them with spec.maxStep)",
    );
    bad(r#"{ "duration": 1, "controller": {} }"#, "spec.controller.kind: missing (\"none\", \"pd\", \"pd-gravity\", \"computed-torque\", \"impedance\" or \"hybrid\")");
    bad(r#"{ "duration": 1, "controller": { "kind": "pid" } }"#, "spec.controller.kind: unknown controller \"pid\" (expected \"none\", \"pd\", \"pd-gravity\", \"computed-torque\", \"impedance\" or \"hybrid\")");
    bad(r#"{ "duration": 1, "controller": { "kind": "pd", "force": 3 } }"#, "spec.controller.force: unknown field for a pd controller (expected one of kind, kp, kd, naturalFrequency, damping)");
    bad(
        r#"{ "duration": 1, "controller": { "kind": "pd", "kp": [1, 2] } }"#,
        "spec.controller.kp: 2 entries but littlera has 5 joints",
    );
    bad(
        r#"{ "duration": 1, "controller": { "kind": "pd", "kp": -3 } }"#,
        "spec.controller.kp[0]: must be >= 0 (got -3)",
    );
    bad(
        r#"{ "duration": 1, "controller": { "kind": "pd", "kd": 3 } }"#,
        "spec.controller.kd: given without kp (give both, kp alone, or naturalFrequency)",
    );
    bad(
        r#"{ "duration": 1, "controller": { "kind": "pd", "kp": 3, "naturalFrequency": 9 } }"#,
        "spec.controller.naturalFrequency: give kp (and kd) or naturalFrequency, not both",
    );
    bad(
        r#"{ "duration": 1, "controller": { "kind": "computed-torque", "naturalFrequency": 0 } }"#,
        "spec.controller.naturalFrequency: must be a finite number > 0 (got 0)",
    );
    bad(
        r#"{ "duration": 1, "controller": { "kind": "hybrid", "force": 5 } }"#,
        "spec.controller: hybrid control needs a wall (spec.wall) to press on",
    );
    bad(
        r#"{ "duration": 1, "controller": { "kind": "hybrid" }, "wall": { "point": [0.3, 0, 0], "normal": [-1, 0, 0] } }"#,
        "spec.controller.force: missing (N, the force to press on the wall with)",
    );
    bad(
        r#"{ "duration": 1, "controller": { "kind": "impedance", "stiffness": [1, 2] } }"#,
        "spec.controller.stiffness: expected 3 numbers, got 2",
    );
    bad(
        r#"{ "duration": 1, "wall": { "point": [0, 0, 0] } }"#,
        "spec.wall.normal: missing (3 numbers: the wall's normal, out of the wall)",
    );
    bad(
        r#"{ "duration": 1, "wall": { "point": [0, 0, 0], "normal": [0, 0, 0] } }"#,
        "spec.wall.normal: must not be zero",
    );
    bad(
        r#"{ "duration": 1, "wall": { "point": [0, 0, 0], "normal": [1, 0, 0], "stiffness": -5 } }"#,
        "spec.wall.stiffness: must be a finite number > 0 (got -5)",
    );
    bad(
        r#"{ "duration": 1, "payload": -2 }"#,
        "spec.payload.mass: must be a finite number >= 0 (got -2)",
    );
    bad(
        r#"{ "duration": 1, "payload": { "kg": 2 } }"#,
        "spec.payload.kg: unknown field (expected one of mass, com)",
    );
    bad(
        r#"{ "duration": 1, "friction": { "viscous": [1, 1, 1, -1, 1] } }"#,
        "spec.friction.viscous[3]: must be >= 0 (got -1)",
    );
    bad(
        r#"{ "duration": 1, "friction": "yes" }"#,
        "spec.friction: expected an object, got the text \"yes\"",
    );
    bad(
        r#"{ "duration": 1, "stops": { "naturalFrequency": -1 } }"#,
        "spec.stops.naturalFrequency: must be a finite number > 0 (got -1)",
    );
    bad(
        r#"{ "duration": 1, "torqueLimit": 0 }"#,
        "spec.torqueLimit[0]: must be > 0 (got 0)",
    );
    bad(
        r#"{ "duration": 1, "controlRate": 0 }"#,
        "spec.controlRate: must be a finite number > 0 (got 0)",
    );
    bad(r#"{ "duration": 1, "reference": [0, 0, 0, 0, 0] }"#, "spec.reference: expected an object ({ q } to hold, a trajectory spec, or a trajectory's { t, q, qd, qdd }), got an array of 5");
    // Numbers beyond what an arm can see, which would overflow the controller's products.
    bad(
        r#"{ "duration": 1, "controller": { "kind": "pd", "kp": 1e300 } }"#,
        "spec.controller.kp: must be from -1e12 to 1e12 (got 1e+300)",
    );
    bad(
        r#"{ "duration": 1e7 }"#,
        "spec.duration: must be from -1e6 to 1e6 (got 10000000)",
    );
    bad(
        r#"{ "duration": 1, "wall": { "point": [1e9, 0, 0], "normal": [1, 0, 0] } }"#,
        "spec.wall.point[0]: 1000000000 is out of range (at most 1e6 in size, m)",
    );
    bad(
        r#"{ "duration": 1, "reference": { "q": [0, 0] } }"#,
        "spec.reference.q: 2 entries but littlera has 5 joints",
    );
    bad(
        r#"{ "duration": 1, "reference": { "qq": [0, 0] } }"#,
        "spec.reference.qq: unknown field (expected one of q)",
    );
    bad(
        r#"{ "reference": { "t": [0, 1], "q": [0, 0, 0, 0, 0, 1, 1, 1, 1, 1] } }"#,
        "spec.reference.qd: missing (samples x 5 numbers, row-major)",
    );
    bad(
        r#"{ "reference": { "t": [0, 1], "q": [0, 0, 0, 0, 0, 1, 1, 1, 1], "qd": [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], "qdd": [0, 0, 0, 0, 0, 0, 0, 0, 0, 0] } }"#,
        "spec.reference.q: 9 numbers, but 2 samples of 5 joints need 10",
    );
    bad(
        r#"{ "reference": { "t": [1, 0], "q": [0, 0, 0, 0, 0, 1, 1, 1, 1, 1], "qd": [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], "qdd": [0, 0, 0, 0, 0, 0, 0, 0, 0, 0] } }"#,
        "spec.reference.t[1]: must be later than t[0] (0 <= 1)",
    );
    bad(
        r#"{ "reference": { "t": [0, 1], "q": [0, 0, 0, 0, 0, 1, 1, "x", 1, 1], "qd": [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], "qdd": [0, 0, 0, 0, 0, 0, 0, 0, 0, 0] } }"#,
        "spec.reference.q[7]: expected a number, got the text \"x\"",
    );
    bad(r#"{ "duration": 1, "outputStep": 1e-7 }"#, "spec.outputStep: 1 s every 0.0000001 s is 10000002 samples; at most 200001 (record less often)");
    // Non-finite numbers in a typed array are named too.
    let spec = js(r#"{}"#);
    let reference =
        js(r#"{ "qd": [0, 0, 0, 0, 0, 0, 0, 0, 0, 0], "qdd": [0, 0, 0, 0, 0, 0, 0, 0, 0, 0] }"#);
    set(&reference, "t", &Float64Array::from(&[0.0, 1.0][..]));
    set(
        &reference,
        "q",
        &Float64Array::from(&[0.0, 0.0, f64::NAN, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0, 1.0][..]),
    );
    set(&spec, "reference", &reference);
    assert_error(
        arm.simulate(spec),
        "spec.reference.q[2]: not a finite number (NaN)",
    );
    let bad_statics =
        |q: JsValue, w: &str, message: &str| assert_error(arm.statics(q, js(w)), message);
    bad_statics(
        array(&[0.0; 5]),
        "null",
        "wrench: missing (an object { force, moment, frame })",
    );
    bad_statics(
        array(&[0.0; 5]),
        r#"{ "force": [1, 2] }"#,
        "wrench.force: expected 3 numbers, got 2",
    );
    bad_statics(
        array(&[0.0; 5]),
        r#"{ "frame": "world" }"#,
        "wrench.frame: unknown frame \"world\" (expected \"tool\" or \"base\")",
    );
    bad_statics(
        array(&[0.0; 3]),
        "{}",
        "q: 3 entries but littlera has 5 joints",
    );
}

#[wasm_bindgen_test]
fn junk_never_panics_and_leaves_the_robot_working() {
    let junk: Vec<JsValue> = vec![
        JsValue::UNDEFINED,
        JsValue::NULL,
        JsValue::TRUE,
        JsValue::from_f64(f64::NAN),
        JsValue::from_f64(1e308),
        JsValue::from_str("rk4"),
        js("[]"),
        js("{}"),
        js(r#"{ "kind": "hybrid" }"#),
        js(r#"{ "t": [0], "q": [], "qd": [], "qdd": [] }"#),
        Array::new_with_length(1_000_000).into(),
        js_sys::eval("(() => { const a = {}; Object.defineProperty(a, 'kind', { get() { throw 1 } }); return a })()").unwrap(),
        js_sys::Function::new_no_args("return 1").into(),
        js_sys::Symbol::for_("q").into(),
        JsValue::bigint_from_str("5"),
    ];
    let arm = Robot::preset(JsValue::from_str("littlera")).unwrap();
    let keys = [
        "controller",
        "reference",
        "from",
        "duration",
        "step",
        "controlRate",
        "outputStep",
        "integrator",
        "payload",
        "wall",
        "friction",
        "stops",
        "torqueLimit",
    ];
    let mut answered = 0;
    for j in &junk {
        for key in keys {
            let spec = js(r#"{ "duration": 0.01 }"#);
            set(&spec, key, j);
            answered += usize::from(arm.simulate(spec).is_ok());
        }
        let _ = arm.simulate(j.clone());
        let _ = arm.statics(array(&[0.0; 5]), j.clone());
        let _ = arm.statics(j.clone(), js("{}"));
        // Still working: a short run from rest at zero.
        let run = arm.simulate(js(r#"{ "duration": 0.01 }"#)).unwrap();
        assert_eq!(get(&run, "samples").as_f64(), Some(11.0));
    }
    assert!(
        answered < keys.len() * junk.len() / 2,
        "most junk is refused ({answered} answered)"
    );
    // A huge wall stiffness blows the run up: an answer with a warning, not a panic.
    let run = arm
        .simulate(js(r#"{ "from": [0, 1.5, 0, 0, 0], "duration": 1, "step": 0.01,
                          "wall": { "point": [0.2, 0, 0], "normal": [-1, 0, 0], "stiffness": 1e12 } }"#))
        .unwrap();
    let kinds: Vec<String> = get(&run, "warnings")
        .unchecked_into::<Array>()
        .iter()
        .map(|w| get(&w, "kind").as_string().unwrap())
        .collect();
    assert!(kinds.iter().any(|k| k == "stepTooCoarse"), "{kinds:?}");
}
