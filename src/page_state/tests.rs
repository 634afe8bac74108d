use super::attributes::{self, Changed, Figure};
use super::link::{checksum, from_link, link_model, to_link, LinkModel};
use super::*;
use crate::model::presets;

fn littlera_state() -> (Model, PageState) {
    let arm = presets::littlera();
    let s = PageState::new("littlera", &arm);
    (arm, s)
}

fn deg(v: &[f64]) -> Vec<f64> {
    v.iter().map(|d| d.to_radians()).collect()
}

#[test]
fn defaults_are_written_once() {
    let (arm, s) = littlera_state();
    assert_eq!(s.q, vec![0.0; 5]);
    assert_eq!(s.qd, vec![0.5; 5], "a gentle motion, so every term shows");
    assert_eq!(s.qdd, vec![0.0; 5]);
    assert_eq!((s.joint, s.step), (2, 1));
    assert_eq!(s.view, Toggles::default());
    assert_eq!(
        (s.units, s.theme, s.camera, s.lang),
        (Units::MmDeg, Theme::Auto, None, None)
    );
    // A prismatic joint moves at 0.05 m/s; a joint whose limits exclude 0 starts at the nearest limit.
    let stanford = presets::preset("stanford").unwrap();
    let k = stanford
        .joints
        .iter()
        .position(|j| j.kind == JointType::Prismatic)
        .unwrap();
    let st = PageState::new("stanford", &stanford);
    assert_eq!(st.qd[k], 0.05);
    assert!(st.q[k] >= stanford.joints[k].lower);
    let panda = presets::preset("panda").unwrap();
    let p = PageState::new("panda", &panda);
    assert_eq!(p.q[3], panda.joints[3].upper, "Panda's joint 4 excludes 0");
    // The defaults fit.
    let mut again = s.clone();
    assert!(again.fit(&arm).is_empty());
    assert_eq!(again, s);
}

#[test]
fn fitting_replaces_bad_vectors_whole_and_clamps_into_the_limits() {
    let (arm, mut s) = littlera_state();
    s.q = vec![1.0, 2.0];
    s.qd = vec![0.0, f64::NAN, 0.0, 0.0, 0.0];
    s.joint = 9;
    s.step = 0;
    s.camera = Some([0.0, 0.0, -1.0, 0.0, 0.0, 0.0]);
    let problems = s.fit(&arm).join("\n");
    assert_eq!(s.q, vec![0.0; 5], "never half applied");
    assert_eq!(s.qd, vec![0.5; 5]);
    assert_eq!((s.joint, s.step, s.camera), (2, 1, None));
    for expected in [
        "q: 2 values but littlera has 5 joints",
        "qd[1]: not a finite number",
        "joint: 9 but littlera has 5 joints",
        "step: 0 is not one of 1 to 10",
        "camera: not a usable camera",
    ] {
        assert!(
            problems.contains(expected),
            "{expected:?} not in\n{problems}"
        );
    }
    s.q = vec![10.0, 0.0, 0.0, 0.0, 0.0];
    let problems = s.fit(&arm);
    assert_eq!(s.q[0], arm.joints[0].upper);
    assert_eq!(
        problems,
        ["q[0]: outside joint 1's limits, moved to the nearest"]
    );
}

#[test]
fn a_state_carries_to_another_arm_when_it_fits() {
    let (arm, mut s) = littlera_state();
    s.q = deg(&[10.0, 20.0, 30.0, 40.0, 50.0]);
    s.step = 7;
    s.units = Units::Si;
    s.camera = Some([0.1, 0.2, 0.5, 0.0, 0.0, 0.0]);
    s.target = Some(IkGoal {
        position: [0.2, 0.0, 0.1],
        rpy: [0.0; 3],
        mode: "pose".into(),
    });
    // An edited LittleRA keeps the pose; the camera frames it anew.
    let edited = s.carried_to("custom", &arm, true);
    assert_eq!(
        (edited.q.clone(), edited.step, edited.model.as_str()),
        (s.q.clone(), 7, "custom")
    );
    assert_eq!((edited.camera, edited.target.clone()), (None, None));
    // The PUMA has six joints: its defaults, the choices kept.
    let puma = presets::preset("puma560").unwrap();
    let p = s.carried_to("puma560", &puma, true);
    assert_eq!(
        s.carried_to("littlera", &arm, false).q,
        vec![0.0; 5],
        "a preset picked starts at rest"
    );
    assert_eq!((p.q.len(), p.step, p.units), (6, 1, Units::Si));
}

#[test]
fn the_state_travels_to_javascript_as_camel_case_json() {
    let (_, mut s) = littlera_state();
    s.view.com = false;
    s.lang = Some(Lang::ZhCn);
    let json = serde_json::to_value(&s).unwrap();
    assert_eq!(
        json["view"],
        serde_json::json!(["frames", "labels", "dh", "grid", "rne"])
    );
    assert_eq!(json["units"], "mm");
    assert_eq!(json["lang"], "zh-CN");
    assert_eq!(json["theme"], "auto");
    assert_eq!(json["camera"], serde_json::Value::Null);
    let back: PageState = serde_json::from_value(json).unwrap();
    assert_eq!(back, s);
    // Fields left out take their defaults (room for sections a page does not know).
    let partial: PageState = serde_json::from_str(r#"{"model":"puma560","step":3}"#).unwrap();
    assert_eq!((partial.step, partial.joint, partial.q.len()), (3, 2, 0));
    let bad = serde_json::from_str::<PageState>(r#"{"view":["frames","sparkles"]}"#).unwrap_err();
    assert!(
        bad.to_string().contains("unknown toggle \"sparkles\""),
        "{bad}"
    );
}

#[test]
fn a_link_round_trips_the_state() {
    let (arm, mut s) = littlera_state();
    s.q = deg(&[0.0, 30.0, -45.0, 20.0, 0.5]);
    s.qd[1] = 10f64.to_radians();
    s.joint = 4;
    s.step = 8;
    s.view.com = false;
    s.units = Units::Si;
    s.theme = Theme::Dark;
    s.lang = Some(Lang::ZhCn);
    s.tip = [0.0, 0.0, -1.5, 0.0, 0.0, 0.0];
    s.camera = Some([
        (-60f64).to_radians(),
        20f64.to_radians(),
        0.45,
        0.12,
        0.0,
        0.06,
    ]);
    s.target = Some(IkGoal {
        position: [0.28, 0.0, 0.07],
        rpy: deg(&[0.0, 90.0, 0.0]).try_into().unwrap(),
        mode: "position+axis".into(),
    });
    let hash = to_link(&s, &arm, None).unwrap();
    let body = "v=2&model=littlera&q=0,30,-45,20,0.5&qd=28.64789,10,28.64789,28.64789,28.64789&qdd=0,0,0,0,0\
                &tip=0,0,-1.5,0,0,0&joint=4&step=8&view=frames,labels,dh,grid,rne&units=si\
                &cam=-60,20,450,120,0,60&lang=zh-CN&theme=dark&target=axis,280,0,70,0,90,0";
    assert_eq!(hash, format!("c={}&{body}", checksum(body)));
    assert_eq!(link_model(&hash), LinkModel::Preset("littlera".into()));
    let back = from_link(&format!("#{hash}"), "littlera", &arm);
    assert!(back.problems.is_empty(), "{:?}", back.problems);
    assert_eq!(back.check, Some(true));
    let close = |a: &[f64], b: &[f64]| a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-8);
    assert!(close(&back.state.q, &s.q) && close(&back.state.qd, &s.qd));
    assert!(close(&back.state.camera.unwrap(), &s.camera.unwrap()));
    let (g, h) = (
        back.state.target.clone().unwrap(),
        s.target.clone().unwrap(),
    );
    assert!(close(&g.position, &h.position) && close(&g.rpy, &h.rpy) && g.mode == h.mode);
    assert_eq!(
        PageState {
            q: s.q.clone(),
            qd: s.qd.clone(),
            camera: s.camera,
            target: s.target.clone(),
            ..back.state
        },
        s
    );
}

#[test]
fn an_edited_model_travels_packed() {
    let (arm, mut s) = littlera_state();
    s.model = "custom".into();
    assert!(to_link(&s, &arm, None).unwrap_err().contains("packed"));
    let hash = to_link(&s, &arm, Some("q1ZKzs8tyM9LzStRsiopKk3VUcrMS8nMS1WyAgA")).unwrap();
    assert!(
        hash.contains("&m=q1ZKzs8tyM9LzStRsiopKk3VUcrMS8nMS1WyAgA&"),
        "{hash}"
    );
    assert!(!hash.contains("model="));
    assert_eq!(
        link_model(&hash),
        LinkModel::Packed("q1ZKzs8tyM9LzStRsiopKk3VUcrMS8nMS1WyAgA".into())
    );
    assert!(matches!(link_model("#m=not%20base64"), LinkModel::Bad(_)));
    assert!(
        matches!(link_model("#model=r2d2"), LinkModel::Bad(why) if why.contains("unknown preset \"r2d2\""))
    );
    assert_eq!(link_model(""), LinkModel::Default);
}

#[test]
fn a_bad_field_is_ignored_whole_and_named() {
    let arm = presets::littlera();
    // q cut short (the link of the issue: "q=1,2" was partly applied), a joint
    // out of range, an unknown toggle, a stray field.
    let r = from_link(
        "#v=2&model=littlera&q=1,2&qd=5,5,5,5,5&joint=9&view=frames,bogus&step=3&colour=red",
        "littlera",
        &arm,
    );
    assert_eq!(r.state.q, vec![0.0; 5], "q is not half applied");
    assert_eq!(r.state.qd, deg(&[5.0; 5]), "the good fields are");
    assert_eq!((r.state.joint, r.state.step), (2, 3));
    assert_eq!(r.state.view, Toggles::default());
    assert_eq!(r.check, None, "no check: a hand-written link");
    let text = r.problems.join("\n");
    for expected in [
        "q: 2 values but littlera has 5 joints; ignored",
        "joint: expected 0 (none) to 5; ignored",
        "view: unknown toggle \"bogus\"",
        "colour: not a field of a link, ignored",
    ] {
        assert!(text.contains(expected), "{expected:?} not in\n{text}");
    }
    // A joint value outside the limits is not silently moved: the field is ignored.
    let r = from_link("#v=2&q=0,300,0,0,0", "littlera", &arm);
    assert_eq!(r.state.q, vec![0.0; 5]);
    assert_eq!(r.problems, ["q: joint 2 is outside its limits; ignored"]);
}

#[test]
fn the_check_catches_a_link_cut_short_or_changed() {
    let (arm, mut s) = littlera_state();
    s.step = 6;
    s.camera = Some([0.0, 0.3, 0.5, 0.0, 0.0, 0.0]);
    let hash = to_link(&s, &arm, None).unwrap();
    // Cut after the step: every field it still has is good, but the check says so.
    let cut = &hash[..hash.find("&view").unwrap()];
    let r = from_link(cut, "littlera", &arm);
    assert!(r.problems.is_empty());
    assert_eq!((r.state.step, r.check), (6, Some(false)));
    let changed = hash.replace("step=6", "step=5");
    assert_eq!(from_link(&changed, "littlera", &arm).check, Some(false));
    assert_eq!(from_link(&hash, "littlera", &arm).check, Some(true));
}

#[test]
fn links_of_the_first_form_are_still_read() {
    // Before v=2: step counted from 0, an edited model as percent-encoded JSON.
    let arm = presets::littlera();
    let r = from_link(
        "#model=littlera&q=0,30,-45,20,0&joint=4&step=7&view=frames,labels,dh&units=si",
        "littlera",
        &arm,
    );
    assert!(r.problems.is_empty(), "{:?}", r.problems);
    assert_eq!(
        (r.state.step, r.state.joint, r.state.units),
        (8, 4, Units::Si)
    );
    let json = presets::preset_json("planar2r").unwrap();
    let hash = format!("#model=custom&json={}", link::encode(json));
    assert_eq!(link_model(&hash), LinkModel::Json(json.to_string()));
}

#[test]
fn prismatic_joints_are_written_in_millimetres() {
    let arm = presets::preset("stanford").unwrap();
    let mut s = PageState::new("stanford", &arm);
    let k = arm
        .joints
        .iter()
        .position(|j| j.kind == JointType::Prismatic)
        .unwrap();
    s.q[k] = 0.5;
    let hash = to_link(&s, &arm, None).unwrap();
    let q = hash.split('&').find(|p| p.starts_with("q=")).unwrap();
    assert_eq!(q.trim_start_matches("q=").split(',').nth(k), Some("500"));
    assert_eq!(from_link(&hash, "stanford", &arm).state.q[k], 0.5);
}

fn changed(pairs: &[(&str, Option<&str>)]) -> Changed {
    pairs
        .iter()
        .map(|(k, v)| (k.to_string(), v.map(str::to_string)))
        .collect()
}

#[test]
fn attributes_set_the_state_in_their_units() {
    let (arm, mut s) = littlera_state();
    let mut f = Figure::default();
    let problems = attributes::apply(
        &mut s,
        &mut f,
        &changed(&[
            ("q", Some("0 30 -45 20 0")),
            ("view", Some("rne")),
            ("step", Some("7")),
            ("controls", Some("all")),
            ("height", Some("5000")),
            ("theme", Some("dark")),
        ]),
        &arm,
    );
    assert!(problems.is_empty(), "{problems:?}");
    assert_eq!(s.q, deg(&[0.0, 30.0, -45.0, 20.0, 0.0]));
    assert_eq!((s.step, s.theme), (7, Theme::Dark));
    assert_eq!(s.view, attributes::toggles_of("rne"));
    assert!(s.view.dynamics && !attributes::toggles_of("fk").dynamics);
    assert_eq!(
        f,
        Figure {
            view: "rne".into(),
            controls: "all".into(),
            height: 2000
        }
    );
    // In radians; a bad attribute keeps the last good value and says why.
    let problems = attributes::apply(
        &mut s,
        &mut f,
        &changed(&[
            ("units", Some("rad")),
            ("qd", Some("1, 2, 3")),
            ("view", Some("movie")),
            ("joint", Some("3")),
        ]),
        &arm,
    );
    assert_eq!(s.units, Units::Si);
    assert_eq!(s.qd, vec![0.5; 5]);
    assert_eq!((f.view.as_str(), s.joint), ("rne", 3));
    assert_eq!(
        problems,
        [
            "view: “movie” (frames, fk, ik, rne, motion, control)",
            "qd: 3 entries but littlera has 5 joints"
        ]
    );
    // A removed attribute takes its default; a value past a limit is clamped, and said.
    let problems = attributes::apply(
        &mut s,
        &mut f,
        &changed(&[("step", None), ("q", Some("4 0 0 0 0"))]),
        &arm,
    );
    assert_eq!(s.step, 1);
    assert_eq!(s.q[0], arm.joints[0].upper);
    assert_eq!(
        problems,
        ["q: joint 1 was outside its limits and was moved to the nearest limit"]
    );
}

#[test]
fn an_exercise_travels_in_the_link_and_hidden_vectors_do_not() {
    let (arm, mut s) = littlera_state();
    s.exercise = Some("v1.eyJ0aXRsZSI6IkEifQ".into());
    s.hidden = vec!["tau:3".into()];
    let hash = to_link(&s, &arm, None).unwrap();
    assert!(hash.ends_with("&exercise=v1.eyJ0aXRsZSI6IkEifQ"), "{hash}");
    let back = from_link(&hash, "littlera", &arm);
    assert_eq!(back.check, Some(true));
    assert_eq!(back.state.exercise, s.exercise);
    assert!(
        back.state.hidden.is_empty(),
        "hidden is the page's, not the link's"
    );
    assert!(s.hides("tau", 3) && !s.hides("tau", 2) && !s.hides("f", 3));
    // The instructor's link holds the exercise alone.
    let alone = from_link("#exercise=v1.eyJ0aXRsZSI6IkEifQ", "littlera", &arm);
    assert!(alone.problems.is_empty(), "{:?}", alone.problems);
    assert_eq!(
        alone.state.exercise.as_deref(),
        Some("v1.eyJ0aXRsZSI6IkEifQ")
    );
    // A code that is no exercise's is left out, and said.
    for bad in ["v2.abc", "v1.", "v1.a b", "v1.a%2Fb"] {
        let r = from_link(&format!("exercise={bad}"), "littlera", &arm);
        assert_eq!(r.state.exercise, None, "{bad}");
        assert!(
            r.problems.iter().any(|p| p.starts_with("exercise: ")),
            "{bad}: {:?}",
            r.problems
        );
    }
    let mut fitted = s.clone();
    fitted.exercise = Some("x".into());
    assert!(fitted
        .fit(&arm)
        .iter()
        .any(|p| p.starts_with("exercise: not an exercise code")));
    assert_eq!(fitted.exercise, None);
}

#[test]
fn a_widget_takes_an_exercise_attribute() {
    let (arm, mut s) = littlera_state();
    let mut figure = Figure::default();
    let mut changed = Changed::new();
    changed.insert("exercise".into(), Some(" v1.eyJ0aXRsZSI6IkEifQ ".into()));
    assert!(attributes::apply(&mut s, &mut figure, &changed, &arm).is_empty());
    assert_eq!(s.exercise.as_deref(), Some("v1.eyJ0aXRsZSI6IkEifQ"));
    changed.insert("exercise".into(), Some("not-a-code".into()));
    let problems = attributes::apply(&mut s, &mut figure, &changed, &arm);
    assert_eq!(
        problems,
        ["exercise: not an exercise code (it starts with v1.)"]
    );
    assert_eq!(
        s.exercise.as_deref(),
        Some("v1.eyJ0aXRsZSI6IkEifQ"),
        "the last good one stays"
    );
    changed.insert("exercise".into(), None);
    attributes::apply(&mut s, &mut figure, &changed, &arm);
    assert_eq!(s.exercise, None);
}

#[test]
fn the_mesh_view_travels_in_a_link_and_an_attribute() {
    let arm = presets::littlera();
    let mut s = PageState::new("littlera", &arm);
    // The default is not written.
    assert!(!to_link(&s, &arm, None).unwrap().contains("meshes="));
    s.meshes = MeshView::Meshes;
    let hash = to_link(&s, &arm, None).unwrap();
    assert!(hash.contains("&meshes=meshes"), "{hash}");
    let back = from_link(&format!("#{hash}"), "littlera", &arm);
    assert!(back.problems.is_empty(), "{:?}", back.problems);
    assert_eq!(back.state.meshes, MeshView::Meshes);
    let r = from_link("#v=2&meshes=solid", "littlera", &arm);
    assert_eq!(
        r.problems,
        ["meshes: expected one of both, meshes, skeleton; ignored"]
    );
    let mut figure = attributes::Figure::default();
    let mut changed = attributes::Changed::new();
    changed.insert("meshes".into(), Some("skeleton".into()));
    assert!(attributes::apply(&mut s, &mut figure, &changed, &arm).is_empty());
    assert_eq!(s.meshes, MeshView::Skeleton);
    changed.insert("meshes".into(), Some("ghost".into()));
    let problems = attributes::apply(&mut s, &mut figure, &changed, &arm);
    assert_eq!(problems.len(), 1);
    assert!(problems[0].starts_with("meshes: "), "{problems:?}");
    assert_eq!(s.meshes, MeshView::Skeleton, "the last good value stays");
}

/// A quintic motion of LittleRA, with a sampled tool path of two points.
fn quintic_motion() -> Motion {
    let deg = |v: &[f64]| -> Vec<f64> { v.iter().map(|d| d.to_radians()).collect() };
    Motion {
        kind: "quintic".into(),
        from: vec![0.0; 5],
        to: deg(&[0.0, 60.0, -90.0, 30.0, 0.0]),
        duration: 2.0,
        time: 0.5,
        path: vec![0.1, 0.0, 0.2, 0.12, 0.01, 0.19],
    }
}

#[test]
fn a_link_carries_the_motion_and_its_time_but_not_the_path() {
    let arm = presets::littlera();
    let mut s = PageState::new("littlera", &arm);
    s.motion = Some(quintic_motion());
    let hash = to_link(&s, &arm, None).unwrap();
    assert!(
        hash.contains("&motion=quintic,2,0.5,0,0,0,0,0,0,60,-90,30,0"),
        "{hash}"
    );
    let back = from_link(&hash, "littlera", &arm);
    assert!(back.problems.is_empty(), "{:?}", back.problems);
    let m = back.state.motion.unwrap();
    assert_eq!((m.kind.as_str(), m.duration, m.time), ("quintic", 2.0, 0.5));
    for (a, b) in m.to.iter().zip(&quintic_motion().to) {
        assert!((a - b).abs() < 1e-12);
    }
    assert!(m.path.is_empty(), "the panel plans the path again");
}

#[test]
fn a_bad_motion_in_a_link_is_ignored_whole_and_named() {
    let arm = presets::littlera();
    for (text, why) in [
        ("jump,2,0,0,0,0,0,0,0,0,0,0,0", "motion.kind: \"jump\""),
        ("quintic,2,0,0,0,0", "then 10 joint values"),
        (
            "quintic,0,0,0,0,0,0,0,0,0,0,0,0",
            "motion.duration: expected",
        ),
        ("quintic,2,x,0,0,0,0,0,0,0,0,0,0", "expected a kind"),
    ] {
        let r = from_link(&format!("v=2&motion={text}"), "littlera", &arm);
        assert!(r.state.motion.is_none(), "{text}");
        let p = r.problems.join("\n");
        assert!(p.contains("motion: ") && p.contains(why), "{text}: {p}");
    }
}

#[test]
fn a_motion_attribute_is_set_reported_and_removed() {
    let arm = presets::littlera();
    let words = "quintic 0 0 0 0 0 to 0 60 -90 30 0 in 2 s";
    let mut s = PageState::new("littlera", &arm);
    let mut figure = Figure::default();
    let attrs = |pairs: &[(&str, Option<&str>)]| -> Changed {
        pairs
            .iter()
            .map(|(k, v)| ((*k).to_string(), v.map(str::to_string)))
            .collect()
    };
    let p = attributes::apply(
        &mut s,
        &mut figure,
        &attrs(&[("view", Some("motion")), ("motion", Some(words))]),
        &arm,
    );
    assert!(p.is_empty(), "{p:?}");
    assert_eq!(figure.view, "motion");
    assert_eq!(s.motion.as_ref().map(|m| m.duration), Some(2.0));
    let p = attributes::apply(&mut s, &mut figure, &attrs(&[("motion", Some("x"))]), &arm);
    assert!(p[0].starts_with("motion: expected"), "{p:?}");
    assert!(s.motion.is_some(), "the last good motion stays");
    attributes::apply(&mut s, &mut figure, &attrs(&[("motion", None)]), &arm);
    assert!(s.motion.is_none());
}

#[test]
fn the_time_stays_in_the_motion_and_the_ends_in_the_limits() {
    let arm = presets::littlera();
    let mut m = quintic_motion();
    m.time = 7.0;
    m.from[1] = 100.0;
    let problems = m.fit(&arm).unwrap();
    assert_eq!(m.time, 2.0);
    assert_eq!(m.from[1], arm.joints[1].upper);
    assert_eq!(
        problems,
        ["motion.from[1]: outside joint 2's limits, moved to the nearest"]
    );
    let mut short = quintic_motion();
    short.to.pop();
    assert_eq!(
        short.fit(&arm).unwrap_err(),
        "motion.to: 4 values but littlera has 5 joints"
    );
    let mut s = PageState::new("littlera", &arm);
    s.motion = Some(short);
    assert_eq!(
        s.fit(&arm),
        ["motion.to: 4 values but littlera has 5 joints"]
    );
    assert!(s.motion.is_none());
}
