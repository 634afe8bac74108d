//! `arm.check(quantity, answer, options)` and `Exercise`, tested where they run:
//! compiled to WebAssembly with the `check` feature, in headless Chromium (run by
//! `make test-wasm`: `cargo test --target wasm32-unknown-unknown --features check
//! --test wasm_check`).
//!
//! - The LittleRA document's ³₄T and ⁴₅T, typed exactly as its LaTeX, are
//!   flagged at (3,3) alone and at (1,4), (2,4), (3,4) alone.
//! - Every quantity kind with a right and a wrong answer (the velocities v
//!   and vc included); the unit and θ
//!   readings; the symbol table; parse errors with their (UTF-16) positions.
//! - Every bad argument throws an `Error` naming its field, and the `Robot`
//!   keeps working.
//! - An exercise round-trips through its link, its items are checked, its code
//!   verifies.
#![cfg(all(target_arch = "wasm32", feature = "check"))]

use js_sys::{Array, Reflect, JSON};
use littlera::api::{Exercise, Robot};
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

/// The document's equations, copied verbatim from shared/seed.
const DOCUMENT: &str = include_str!("fixtures/littlera_document.tex");

fn document_line(lhs: &str) -> &'static str {
    DOCUMENT
        .lines()
        .find(|l| l.contains(lhs))
        .expect("a line of the document")
}

fn js(text: &str) -> JsValue {
    JSON::parse(text).unwrap_or_else(|_| panic!("bad JSON in the test: {text}"))
}

fn get(v: &JsValue, key: &str) -> JsValue {
    Reflect::get(v, &JsValue::from_str(key)).unwrap()
}

fn items(v: &JsValue) -> Vec<JsValue> {
    v.unchecked_ref::<Array>().iter().collect()
}

fn text(v: &JsValue) -> String {
    v.as_string().unwrap_or_default()
}

/// `(row, col)` of the entries not right.
fn flagged(report: &JsValue) -> Vec<(u32, u32)> {
    items(&get(report, "entries"))
        .iter()
        .filter(|e| text(&get(e, "status")) != "right")
        .map(|e| {
            (
                get(e, "row").as_f64().unwrap() as u32,
                get(e, "col").as_f64().unwrap() as u32,
            )
        })
        .collect()
}

fn entry(report: &JsValue, row: u32, col: u32) -> JsValue {
    items(&get(report, "entries"))
        .into_iter()
        .find(|e| {
            get(e, "row").as_f64() == Some(row as f64) && get(e, "col").as_f64() == Some(col as f64)
        })
        .expect("the entry")
}

fn all_right(report: &JsValue) -> bool {
    get(report, "allRight").as_bool().unwrap()
}

fn littlera() -> Robot {
    Robot::preset(JsValue::from_str("littlera")).unwrap()
}

fn check(arm: &mut Robot, quantity: &str, answer: &str, options: &str) -> JsValue {
    arm.check(js(quantity), JsValue::from_str(answer), Some(js(options)))
        .unwrap_or_else(|e| panic!("check threw: {}", text(&e.message().into())))
}

/// The message of the Error a call threw.
fn error(result: Result<JsValue, js_sys::Error>) -> String {
    match result {
        Ok(v) => panic!("expected an Error, got {v:?}"),
        Err(e) => text(&e.message().into()),
    }
}

const MM: &str = r#"{ "units": "mm" }"#;

#[wasm_bindgen_test]
fn the_documents_3_4t_and_4_5t_are_flagged_at_their_wrong_entries() {
    let mut arm = littlera();
    let q4 = r#"{ "kind": "link-transform", "joint": 4 }"#;
    let r = check(&mut arm, q4, document_line("{}^3_4T"), MM);
    assert_eq!(flagged(&r), [(3, 3)]);
    let e = entry(&r, 3, 3);
    assert_eq!(get(&e, "expected").as_f64(), Some(-1.0));
    assert_eq!(get(&e, "got").as_f64(), Some(1.0));
    assert!(text(&get(&e, "hint")).starts_with("sign flip"));
    assert_eq!(
        get(&e, "position"),
        JsValue::NULL,
        "fields are there, null when empty"
    );
    assert_eq!(items(&get(&get(&e, "at"), "q")).len(), 5);
    // A right entry has no hint.
    assert_eq!(get(&entry(&r, 1, 1), "hint"), JsValue::NULL);
    let q5 = r#"{ "kind": "link-transform", "joint": 5 }"#;
    let r = check(&mut arm, q5, document_line("{}^4_5T"), MM);
    assert_eq!(flagged(&r), [(1, 4), (2, 4), (3, 4)]);
    assert!(text(&get(&entry(&r, 2, 4), "hint")).starts_with("d lies along z"));
    assert_eq!(text(&get(&r, "title")), "⁴₅T");
}

#[wasm_bindgen_test]
fn every_quantity_kind_right_and_wrong() {
    let mut arm = littlera();
    let none = "{}";
    // A chain to the tool, its position part, in mm (NOTES.md's closed form).
    let tool = r#"{ "kind": "transform", "from": 0, "to": "tool", "part": "position" }"#;
    let r_expr = "(20 + 105c2 + 95c23 + 70(cos(t2 + t3 - t4) - sin(t2 + t3 - t4)))";
    let z = "105 s2 + 95 s23 + 70(sin(t2 + t3 - t4) + cos(t2 + t3 - t4))";
    assert!(all_right(&check(
        &mut arm,
        tool,
        &format!("{r_expr} c1\n{r_expr} s1\n{z}"),
        MM
    )));
    let r = check(
        &mut arm,
        tool,
        &format!("{r_expr} c1\n{r_expr} s1\n{z} + 60"),
        MM,
    );
    assert_eq!(flagged(&r), [(3, 1)]);
    // A Jacobian column: joint 1 turns about z0.
    let column = r#"{ "kind": "jacobian", "column": 1 }"#;
    let answer = format!("-{r_expr} s1; {r_expr} c1; 0; 0; 0; 1");
    assert!(all_right(&check(&mut arm, column, &answer, MM)));
    let r = check(
        &mut arm,
        column,
        &format!("{r_expr} s1; {r_expr} c1; 0; 0; 0; 1"),
        MM,
    );
    assert_eq!(flagged(&r), [(1, 1)]);
    // Newton-Euler: the document's 2Ψ2 through its symbols, wrong in x and y.
    let symbols = r#"{ "units": "mm", "symbols": { "\\omega_i": "qd_i", "\\psi_i": "qdd_i" } }"#;
    let omegadot = r#"{ "kind": "rne", "quantity": "omegadot", "link": 2 }"#;
    let r = check(&mut arm, omegadot, document_line("{}^2\\Psi_2 ="), symbols);
    assert_eq!(flagged(&r), [(1, 1), (2, 1)]);
    // The velocity pass (issue 17): the document's 2V_C2 is wrong in z alone,
    // its 3V3 in every component.
    let vc = r#"{ "kind": "rne", "quantity": "vc", "link": 2 }"#;
    let r = check(&mut arm, vc, document_line("{}^2V_{C2} ="), symbols);
    assert_eq!(flagged(&r), [(3, 1)]);
    let v = r#"{ "kind": "rne", "quantity": "v", "link": 3 }"#;
    let r = check(&mut arm, v, document_line("{}^3V_3 &="), symbols);
    assert_eq!(flagged(&r), [(1, 1), (2, 1), (3, 1)]);
    let craig = "[\"s2 qdd1 + c2 qd1 qd2\", \"c2 qdd1 - s2 qd1 qd2\", \"qdd2\"]";
    assert!(all_right(&check(&mut arm, omegadot, craig, none)));
    // tau and M(q) at a state, in numbers.
    let state = r#"{ "state": { "q": [0.1, 0.6, -0.9, 0.3, 0.2], "qd": [0.5, -0.4, 0.3, 0.2, -0.1], "qdd": [1, -1, 0.5, 0.2, 0.3] } }"#;
    let q = js("[0.1, 0.6, -0.9, 0.3, 0.2]");
    let qd = js("[0.5, -0.4, 0.3, 0.2, -0.1]");
    let qdd = js("[1, -1, 0.5, 0.2, 0.3]");
    let tau: Vec<f64> = items(&get(&arm.rne(q.clone(), qd, qdd, None).unwrap(), "tau"))
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    let typed = |v: &[f64]| {
        v.iter()
            .map(|x| format!("{x:.5e}"))
            .collect::<Vec<_>>()
            .join(", ")
    };
    assert!(all_right(&check(
        &mut arm,
        r#"{ "kind": "tau" }"#,
        &typed(&tau),
        state
    )));
    let mut wrong = tau.clone();
    wrong[0] *= 1.1;
    assert_eq!(
        flagged(&check(
            &mut arm,
            r#"{ "kind": "tau" }"#,
            &typed(&wrong),
            state
        )),
        [(1, 1)]
    );
    let g: Vec<f64> = items(&arm.gravity(q.clone()).unwrap())
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    assert!(all_right(&check(
        &mut arm,
        r#"{ "kind": "gravity" }"#,
        &typed(&g),
        state
    )));
    // The planar 2R arm's mass matrix in names (Spong (7.86)).
    let mut planar = Robot::preset(JsValue::from_str("planar2r")).unwrap();
    let m11 = "m1 xc1^2 + m2 (a1^2 + xc2^2 + 2 a1 xc2 c2) + Izz1 + Izz2";
    let m12 = "m2 (xc2^2 + a1 xc2 c2) + Izz2";
    let m = format!("{m11}, {m12}\n{m12}, m2 xc2^2 + Izz2");
    assert!(all_right(&check(
        &mut planar,
        r#"{ "kind": "mass-matrix" }"#,
        &m,
        none
    )));
    let m = format!("{m11}, {m12}\n{m12}, m2 xc2^2");
    assert_eq!(
        flagged(&check(
            &mut planar,
            r#"{ "kind": "mass-matrix" }"#,
            &m,
            none
        )),
        [(2, 2)]
    );
    // An answer given as a JS array of rows.
    let rows = js(r#"[["c1", "-s1", 0, 0], ["s1", "c1", 0, 0], [0, 0, 1, 0]]"#);
    let r = arm
        .check(
            js(r#"{ "kind": "link-transform", "joint": 1 }"#),
            rows,
            None,
        )
        .unwrap();
    assert!(all_right(&r));
    assert_eq!(get(&r, "rows").as_f64(), Some(3.0));
}

#[wasm_bindgen_test]
fn parse_errors_units_readings_and_symbols() {
    let mut arm = littlera();
    let q1 = r#"{ "kind": "link-transform", "joint": 1 }"#;
    // θ before the error: the offset counts UTF-16 units, as JS strings do.
    let answer = "cθ1, -sθ1, 0, 0\nsθ1, \\cos(θ1 + ), 0, 0\n0, 0, 1, 0";
    let r = check(&mut arm, q1, answer, "{}");
    let e = entry(&r, 2, 2);
    assert_eq!(text(&get(&e, "status")), "unparsed");
    let p = get(&e, "position");
    let offset = get(&p, "offset").as_f64().unwrap() as u32;
    let js_answer = js_sys::JsString::from(answer);
    assert_eq!(js_answer.char_code_at(offset), ')' as u32 as f64);
    assert_eq!(get(&p, "line").as_f64(), Some(2.0));
    assert!(text(&get(&e, "message")).contains("expected a term after '+'"));
    // mm read as m: the hint says so.
    let q3 = r#"{ "kind": "link-transform", "joint": 3 }"#;
    let r = check(&mut arm, q3, document_line("{}^2_3T"), "{}");
    assert_eq!(
        text(&get(&entry(&r, 1, 4), "hint")),
        "right in mm, not m (option units: \"mm\")"
    );
    // θ as the full D-H angle.
    let q4 = r#"{ "kind": "link-transform", "joint": 4 }"#;
    let dh = "c4, -s4, 0, 95\n-s4, -c4, 0, 0\n0, 0, -1, 0";
    assert!(all_right(&check(
        &mut arm,
        q4,
        dh,
        r#"{ "units": "mm", "theta": "dh" }"#
    )));
    let r = check(&mut arm, q4, dh, MM);
    assert!(text(&get(&entry(&r, 1, 1), "hint")).contains("theta: \"dh\""));
    // The symbol table.
    let omega = r#"{ "kind": "rne", "quantity": "omega", "link": 2 }"#;
    let line = document_line("{}^2\\Omega_2 =");
    assert!(all_right(&check(
        &mut arm,
        omega,
        line,
        r#"{ "symbols": { "\\omega_i": "qd_i" } }"#
    )));
    let r = check(&mut arm, omega, line, "{}");
    assert!(text(&get(&entry(&r, 1, 1), "message")).contains("unknown name 'omega1'"));
    // A long entry is read, a pathological one refused, and nothing breaks.
    let long = format!("0{}", "+1-1".repeat(249));
    let r = check(
        &mut arm,
        q1,
        &format!("c1, -s1, 0, {long}\ns1, c1, 0, 0\n0, 0, 1, 0"),
        "{}",
    );
    assert!(all_right(&r));
    let deep = format!("{}1{}", "(".repeat(100), ")".repeat(100));
    let r = check(
        &mut arm,
        q1,
        &format!("c1, -s1, 0, {deep}\ns1, c1, 0, 0\n0, 0, 1, 0"),
        "{}",
    );
    assert!(text(&get(&entry(&r, 1, 4), "message")).contains("less nesting"));
}

#[wasm_bindgen_test]
fn bad_arguments_throw_errors_naming_the_field() {
    let mut arm = littlera();
    let answer = || JsValue::from_str("1");
    let q1 = || js(r#"{ "kind": "link-transform", "joint": 1 }"#);
    let cases: Vec<(JsValue, JsValue, Option<JsValue>, &str)> = vec![
        (JsValue::UNDEFINED, answer(), None, "quantity: missing"),
        (
            js(r#"{ "kind": "link-transform", "joint": 7 }"#),
            answer(),
            None,
            "quantity.joint: expected a whole number from 1 to 5, got the number 7",
        ),
        (
            js(r#"{ "kind": "torque" }"#),
            answer(),
            None,
            "quantity.kind: unknown kind \"torque\"",
        ),
        (
            js(r#"{ "kind": "rne", "quantity": "omega", "link": 2, "colour": 1 }"#),
            answer(),
            None,
            "quantity.colour: unknown field",
        ),
        (
            q1(),
            JsValue::from_f64(3.0),
            None,
            "answer: expected the answer's text",
        ),
        (
            q1(),
            answer(),
            Some(js(r#"{ "units": "cm" }"#)),
            "options.units: unknown unit \"cm\"",
        ),
        (
            q1(),
            answer(),
            Some(js(r#"{ "theta": "full" }"#)),
            "options.theta: unknown reading \"full\"",
        ),
        (
            q1(),
            answer(),
            Some(js(r#"{ "symbols": { "w": "qd9" } }"#)),
            "options.symbols[\"w\"]: in the value \"qd9\"",
        ),
        (
            q1(),
            answer(),
            Some(js(r#"{ "state": { "q": [0, 0] } }"#)),
            "options.state.q: 2 entries but littlera has 5 joints",
        ),
        (
            q1(),
            answer(),
            Some(js(r#"{ "samples": 0 }"#)),
            "options.samples: expected a whole number from 2 to 1000",
        ),
        (
            q1(),
            answer(),
            Some(js(r#"{ "speed": 1 }"#)),
            "options.speed: unknown field",
        ),
    ];
    for (quantity, answer, options, want) in cases {
        let message = error(arm.check(quantity, answer, options));
        assert!(
            message.starts_with(want),
            "{message:?} should start with {want:?}"
        );
    }
    // NaN in a state: JSON has no NaN, and the message says so.
    let nan = js_sys::Object::new();
    let state = js_sys::Object::new();
    let q: Array = [0.0, f64::NAN, 0.0, 0.0, 0.0]
        .iter()
        .map(|x| JsValue::from_f64(*x))
        .collect();
    Reflect::set(&state, &"q".into(), &q).unwrap();
    Reflect::set(&nan, &"state".into(), &state).unwrap();
    let message = error(arm.check(q1(), answer(), Some(nan.into())));
    assert!(
        message.starts_with("options.state.q[1]: expected a number, got null (NaN"),
        "{message}"
    );
    // The same Robot still works.
    assert!(all_right(&check(
        &mut arm,
        r#"{ "kind": "rne", "quantity": "omega", "link": 1 }"#,
        "0; 0; qd1",
        "{}"
    )));
}

#[wasm_bindgen_test]
fn an_exercise_round_trips_and_its_code_verifies() {
    let description = r#"{
        "title": "LittleRA: the wrist", "arm": "littlera", "options": { "units": "mm" },
        "state": { "q": [0.1, 0.6, -0.9, 0.3, 0.2] },
        "items": [
            { "quantity": { "kind": "link-transform", "joint": 4 }, "symbolic": true, "prompt": "Derive ³₄T" },
            { "quantity": { "kind": "link-transform", "joint": 5 }, "symbolic": true },
            { "quantity": { "kind": "gravity" } }
        ] }"#;
    let ex = Exercise::from_json(js(description)).unwrap();
    let link = ex.link();
    assert!(link.starts_with("v1."));
    let back = Exercise::from_link(&format!("https://example.org/#exercise={link}")).unwrap();
    assert_eq!(
        JSON::stringify(&back.to_json().unwrap()).unwrap(),
        JSON::stringify(&ex.to_json().unwrap()).unwrap()
    );
    assert_eq!(back.item_count(), 3);
    assert_eq!(
        back.item_title(JsValue::from_f64(1.0)).unwrap(),
        "⁴₅T, symbolically"
    );
    // The student's page: the arm, then each item checked.
    let arm = back.robot();
    let r = back
        .check(
            &arm,
            JsValue::from_f64(1.0),
            JsValue::from_str(document_line("{}^4_5T")),
            None,
            None,
        )
        .unwrap();
    assert_eq!(flagged(&r), [(1, 4), (2, 4), (3, 4)]);
    let g: Vec<String> = items(&arm.gravity(js("[0.1, 0.6, -0.9, 0.3, 0.2]")).unwrap())
        .iter()
        .map(|x| format!("{:.5e}", x.as_f64().unwrap() * 1e6))
        .collect();
    // In mm a torque is in kg mm^2/s^2.
    let r = back
        .check(
            &arm,
            JsValue::from_f64(2.0),
            JsValue::from_str(&g.join(", ")),
            None,
            None,
        )
        .unwrap();
    assert!(all_right(&r), "{:?}", JSON::stringify(&r));
    // A wrong answer at the state: wrong, and the kit's value is not in the report.
    let r = back
        .check(
            &arm,
            JsValue::from_f64(2.0),
            JsValue::from_str("0, 0, 0, 0, 0"),
            None,
            None,
        )
        .unwrap();
    assert!(!all_right(&r));
    let entries = js_sys::Array::from(&get(&r, "entries"));
    assert_eq!(entries.length(), 5);
    assert!(entries.iter().all(|e| get(&e, "expected").is_null()));
    // Another arm is refused.
    let other = Robot::preset(JsValue::from_str("puma560")).unwrap();
    let message = text(
        &back
            .check(
                &other,
                JsValue::from_f64(0.0),
                JsValue::from_str("1"),
                None,
                None,
            )
            .unwrap_err()
            .message()
            .into(),
    );
    assert!(
        message.starts_with("robot: not this exercise's arm"),
        "{message}"
    );
    // The code, and what it stands for.
    let right = js("[false, true, true]");
    let code = back.code(right.clone(), Some("Ana Li".into())).unwrap();
    let found = back.verify(&code, Some("ana li".into())).unwrap();
    assert_eq!(
        JSON::stringify(&found).unwrap(),
        r#"["open","right","right"]"#
    );
    // Outcomes by name, a revealed one among them: in the code and back.
    let outcome = js(r#"["revealed", "right", "open"]"#);
    let code = back.code(outcome.clone(), Some("Ana Li".into())).unwrap();
    let found = back.verify(&code, Some("Ana Li".into())).unwrap();
    assert_eq!(
        JSON::stringify(&found).unwrap(),
        r#"["revealed","right","open"]"#
    );
    let summary = back.summary(outcome, Some("Ana Li".into())).unwrap();
    assert!(
        summary.contains("1 of 3 right, 1 revealed. Code: "),
        "{summary}"
    );
    let e = text(
        &back
            .code(js(r#"["right", "shown", "open"]"#), None)
            .unwrap_err()
            .message()
            .into(),
    );
    assert!(
        e.starts_with("outcome[1]: unknown outcome \"shown\""),
        "{e}"
    );
    assert_eq!(
        back.verify(&code, Some("Bo".into())).unwrap(),
        JsValue::NULL
    );
    let summary = back.summary(right, Some("Ana Li".into())).unwrap();
    assert!(summary.contains("2 of 3 right. Code: "), "{summary}");
    // Bad arguments.
    let e = text(&back.code(js("[true]"), None).unwrap_err().message().into());
    assert!(
        e.starts_with("outcome: 1 entries but the exercise has 3 items"),
        "{e}"
    );
    let e = text(&Exercise::from_link("v1.@@").err().unwrap().message().into());
    assert!(e.starts_with("exercise link: damaged"), "{e}");
    let e = text(&Exercise::from_json(js(r#"{ "arm": "littlera", "items": [{ "quantity": { "kind": "link-transform", "joint": 9 } }] }"#)).err().unwrap().message().into());
    assert!(e.starts_with("exercise.items[0].quantity.joint:"), "{e}");
}

#[wasm_bindgen_test]
fn a_class_variants_hand_ins_and_the_gradebook() {
    let ex = Exercise::from_json(js(r#"{
        "title": "Gravity", "arm": "littlera", "options": { "units": "m" },
        "state": { "q": [0.1, 0.6, -0.9, 0.3, 0.2] },
        "variants": { "q": [[-0.5, 0.5], [0.3, 1.0], null, null, null] },
        "items": [ { "quantity": { "kind": "gravity" }, "symbolic": false } ] }"#))
    .unwrap();
    assert!(ex.has_variants());
    let arm = ex.robot();
    let state = ex.variant("s1001").unwrap();
    let again = ex.variant(" S1001").unwrap();
    assert_eq!(
        JSON::stringify(&state).unwrap(),
        JSON::stringify(&again).unwrap()
    );
    let q = get(&state, "q");
    assert_ne!(
        JSON::stringify(&q).unwrap(),
        JSON::stringify(&get(&ex.variant("s1002").unwrap(), "q")).unwrap()
    );
    // g(q) at s1001's variant: right for s1001, wrong for the exercise's own state.
    let g: Vec<String> = items(&arm.gravity(q).unwrap())
        .iter()
        .map(|x| format!("{:.9e}", x.as_f64().unwrap()))
        .collect();
    let answer = JsValue::from_str(&g.join(", "));
    let zero = JsValue::from_f64(0.0);
    assert!(all_right(
        &ex.check(
            &arm,
            zero.clone(),
            answer.clone(),
            None,
            Some("s1001".into())
        )
        .unwrap()
    ));
    assert!(!all_right(
        &ex.check(&arm, zero.clone(), answer, None, None).unwrap()
    ));
    // The hand-in, and the instructor's re-grading of it and of a blank one.
    let item = |answer: &str, outcome: &str| {
        format!(r#"[{{ "answer": {answer:?}, "outcome": "{outcome}" }}]"#)
    };
    let right = ex
        .hand_in(
            "Ana Li",
            "s1001",
            "2026-12-25T10:00:00Z",
            js(&item(&g.join(", "), "right")),
        )
        .unwrap();
    assert!(
        text(&get(&right, "code")).len() == 11,
        "{}",
        text(&get(&right, "code"))
    );
    let blank = ex
        .hand_in("Bo", "s1002", "2026-12-25T10:01:00Z", js(&item("", "open")))
        .unwrap();
    let list = js_sys::Array::of2(
        &right,
        &JsValue::from_str(&JSON::stringify(&blank).unwrap().as_string().unwrap()),
    );
    let graded = ex.grade(&arm, list.into()).unwrap();
    let rows = js_sys::Array::from(&get(&graded, "rows"));
    assert_eq!(
        JSON::stringify(&get(&rows.get(0), "marks")).unwrap(),
        r#"["right"]"#
    );
    assert_eq!(
        JSON::stringify(&get(&rows.get(1), "marks")).unwrap(),
        r#"["blank"]"#
    );
    let csv = text(&get(&graded, "csv"));
    assert!(csv.starts_with("Student,ID,Score,Out of,\"1. g(q), at the exercise's state\",Handed in,Flags\r\nAna Li,s1001,1,1,right,"), "{csv}");
    // Bad input names its place.
    // A hand-in that is not one gets a row saying why; the others are graded.
    let graded = ex
        .grade(
            &arm,
            js(r#"["not json", { "exercise": "v1.x", "items": [] }]"#),
        )
        .unwrap();
    let rows = js_sys::Array::from(&get(&graded, "rows"));
    let problem = |k: u32| text(&get(&rows.get(k), "problem"));
    assert!(
        problem(0).starts_with("handIns[0]: not JSON"),
        "{}",
        problem(0)
    );
    assert!(
        problem(1).starts_with("handIns[1].handIn: missing"),
        "{}",
        problem(1)
    );
    let e = text(
        &ex.hand_in("Ana", "s1", "", js("[]"))
            .unwrap_err()
            .message()
            .into(),
    );
    assert!(
        e.starts_with("items: 0 entries but the exercise has 1 items"),
        "{e}"
    );
    // The roster, and CSV out.
    let roster = js_sys::Array::from(&ex.roster("name,id\nAna Li,s1001\nBo,s1002\n").unwrap());
    assert_eq!(roster.length(), 2);
    assert_eq!(
        JSON::stringify(&get(&get(&roster.get(0), "state"), "q")).unwrap(),
        JSON::stringify(&get(&state, "q")).unwrap()
    );
    let e = text(&ex.roster("Ana Li\n").unwrap_err().message().into());
    assert!(e.starts_with("roster line 1: 1 fields"), "{e}");
    assert_eq!(
        Exercise::to_csv(js(r#"[["Li, Bo", "s2"]]"#)).unwrap(),
        "\"Li, Bo\",s2\r\n"
    );
}
