//! The answer checker (src/check/): every quantity kind with right and wrong
//! answers, the LittleRA document's own matrices flagged at exactly their wrong
//! entries, parse errors with their positions, the unit and θ readings, the
//! symbol table, the hints, and exercises with their links and codes.

mod common;

use littlera::check::dynamics_units::{Family, Unit};
use littlera::check::exercise::{
    Exercise, Outcome, Outcome::Open, Outcome::Revealed, Outcome::Right,
};
use littlera::check::hand_in::{
    csv, csv as csv_rows, gradebook_csv, read_roster, Answered, HandIn, Mark,
};
use littlera::check::quantity::{Frame, Part, RneItem};
use littlera::check::report::short as check_short;
use littlera::check::{
    check, Answer, CheckOptions, JointState, Quantity, Reading, Report, Status, Units,
};
use littlera::dynamics::{self, Wrench};
use littlera::ik::{self, IkOptions, Target, TargetMode};
use littlera::model::presets::{littlera, preset};
use littlera::{Data, Model};
use serde_json::json;

/// The document's equations, as its author typed them (copied verbatim from
/// shared/seed/000_fbe3b991974aaf5c.txt).
const DOCUMENT: &str = include_str!("fixtures/littlera_document.tex");

/// The document's line that defines `lhs` (e.g. `{}^3_4T =`).
fn document_line(lhs: &str) -> &'static str {
    DOCUMENT
        .lines()
        .find(|l| l.contains(lhs))
        .unwrap_or_else(|| panic!("the document has no line {lhs}"))
}

fn mm() -> CheckOptions {
    CheckOptions {
        units: Units::Millimetre,
        ..Default::default()
    }
}

fn run(arm: &Model, quantity: &Quantity, answer: &str, options: &CheckOptions) -> Report {
    let mut data = Data::new(arm);
    check(
        arm,
        &mut data,
        quantity,
        &Answer::Text(answer.to_string()),
        options,
    )
    .expect("checks")
}

/// The entries (row, col) that are not right.
fn flagged(r: &Report) -> Vec<(usize, usize)> {
    r.entries
        .iter()
        .filter(|e| e.status != Status::Right)
        .map(|e| (e.row, e.col))
        .collect()
}

fn entry(r: &Report, row: usize, col: usize) -> &littlera::check::Entry {
    r.entries
        .iter()
        .find(|e| e.row == row && e.col == col)
        .unwrap_or_else(|| panic!("no entry ({row}, {col})"))
}

fn link(joint: usize) -> Quantity {
    Quantity::LinkTransform {
        joint,
        part: Part::Full,
    }
}

fn rne(quantity: &str, link: usize) -> Quantity {
    Quantity::Rne(RneItem::Named {
        quantity: quantity.into(),
        link,
    })
}

/// A LaTeX pmatrix of these rows.
fn pmatrix(rows: &[&[&str]]) -> String {
    let body: Vec<String> = rows.iter().map(|r| r.join(" & ")).collect();
    format!(
        "\\begin{{pmatrix}} {} \\end{{pmatrix}}",
        body.join(" \\\\ ")
    )
}

/// The document's symbols: ω_i and ψ_i are joint i's rate and acceleration, and
/// its gravity enters as (0, 0, -g), the opposite of the kit's sign.
fn document_symbols() -> Vec<(String, String)> {
    vec![
        ("\\omega_i".into(), "qd_i".into()),
        ("\\psi_i".into(), "qdd_i".into()),
        ("g".into(), "-g".into()),
    ]
}

// ---- The document's matrices. ----

#[test]
fn the_documents_first_three_link_transforms_are_right() {
    let arm = littlera();
    for (joint, lhs) in [(1, "{}^0_1T"), (2, "{}^1_2T"), (3, "{}^2_3T")] {
        let r = run(&arm, &link(joint), document_line(lhs), &mm());
        assert!(r.all_right, "{lhs}: {:?}", flagged(&r));
        assert_eq!((r.rows, r.cols, r.entries.len()), (4, 4, 16));
    }
}

#[test]
fn the_documents_3_4t_is_flagged_at_3_3_alone() {
    let r = run(&littlera(), &link(4), document_line("{}^3_4T"), &mm());
    assert_eq!(flagged(&r), [(3, 3)]);
    let e = entry(&r, 3, 3);
    assert_eq!(
        (e.text.as_str(), e.expected, e.got),
        ("1", Some(-1.0), Some(1.0))
    );
    assert!(
        e.hint.as_deref().unwrap().starts_with("sign flip"),
        "{:?}",
        e.hint
    );
    assert!(
        r.notes.iter().any(|n| n.contains("determinant -1")),
        "{:?}",
        r.notes
    );
    assert_eq!(r.title, "³₄T");
}

#[test]
fn the_documents_4_5t_is_flagged_at_its_last_column_alone() {
    let r = run(&littlera(), &link(5), document_line("{}^4_5T"), &mm());
    assert_eq!(flagged(&r), [(1, 4), (2, 4), (3, 4)]);
    for (row, want) in [(1, 70.0), (2, 10.0), (3, 0.0)] {
        let e = entry(&r, row, 4);
        assert!((e.expected.unwrap() - want).abs() < 1e-9, "{e:?}");
        assert!(
            e.hint.as_deref().unwrap().starts_with("d lies along z"),
            "({row}, 4): {:?}",
            e.hint
        );
        // The state where it differs is given, in degrees for the message.
        assert_eq!(e.at.as_ref().unwrap().q.len(), 5);
        assert!(e.message.contains("q = ("), "{}", e.message);
    }
}

#[test]
fn the_documents_newton_euler_terms_through_its_symbols() {
    let arm = littlera();
    let options = CheckOptions {
        units: Units::Millimetre,
        symbols: document_symbols(),
        ..Default::default()
    };
    // Right: 1Ω1, 2Ω2, 3Ω3, 2a2 and 1a_pc1 (the velocity and acceleration steps
    // the document got right).
    for (quantity, link, lhs) in [
        ("omega", 1, "{}^1\\Omega_1 ="),
        ("omega", 2, "{}^2\\Omega_2 ="),
        ("vdot", 2, "{}^2a_2 ="),
        ("vcdot", 1, "{}^1a_{pc1} ="),
    ] {
        let r = run(&arm, &rne(quantity, link), document_line(lhs), &options);
        assert!(r.all_right, "{lhs}: {:?}", r.entries);
    }
    // 2Ψ2 crosses ψ where Craig crosses ω: wrong in x and y, and the hint says so.
    let r = run(
        &arm,
        &rne("omegadot", 2),
        document_line("{}^2\\Psi_2 ="),
        &options,
    );
    assert_eq!(flagged(&r), [(1, 1), (2, 1)]);
    assert!(
        entry(&r, 1, 1)
            .hint
            .as_deref()
            .unwrap()
            .contains("crosses the angular acceleration"),
        "{:?}",
        entry(&r, 1, 1).hint
    );
    // 2a_pc2: its y has 10 S2 for 20 S2 (NOTES.md), its z follows 2Ψ2's slip.
    let r = run(
        &arm,
        &rne("vcdot", 2),
        document_line("{}^2a_{pc2} ="),
        &options,
    );
    assert_eq!(flagged(&r), [(2, 1), (3, 1)]);
    // Without the symbol table ω is unknown: the entry says where and what is known.
    let r = run(
        &arm,
        &rne("omega", 1),
        document_line("{}^1\\Omega_1 ="),
        &mm(),
    );
    let e = entry(&r, 3, 1);
    assert_eq!(e.status, Status::Unparsed);
    assert!(e.message.contains("unknown name 'omega1'"), "{}", e.message);
    assert!(e.hint.as_deref().unwrap().contains("qd1"), "{:?}", e.hint);
}

#[test]
fn the_documents_velocities_are_flagged_at_their_wrong_components() {
    let arm = littlera();
    let options = CheckOptions {
        units: Units::Millimetre,
        symbols: document_symbols(),
        ..Default::default()
    };
    // 2V_C2: z is -5(4 + 15 C2) omega1, not -5(-4 + 15 C2) omega1.
    let r = run(&arm, &rne("vc", 2), document_line("{}^2V_{C2} ="), &options);
    assert_eq!(flagged(&r), [(3, 1)]);
    // 3V3: x and y use 150 for 105; z is -(20 + 105 C2) omega1, not omega1.
    let block = DOCUMENT
        .lines()
        .find(|l| l.contains("{}^3V_3 &="))
        .expect("the document's 3V3 line");
    let r = run(&arm, &rne("v", 3), block, &options);
    assert_eq!(flagged(&r), [(1, 1), (2, 1), (3, 1)]);
}

// ---- Every quantity kind, right and wrong. ----

#[test]
fn chains_rotations_and_positions() {
    let arm = littlera();
    // 0T2 = 0_1T 1_2T, in m.
    let right = [
        ["c1 c2", "-c1 s2", "s1", "a1 c1"],
        ["s1 c2", "-s1 s2", "-c1", "a1 s1"],
        ["s2", "c2", "0", "0"],
        ["0", "0", "0", "1"],
    ];
    let text = |rows: &[[&str; 4]]| {
        rows.iter()
            .map(|r| r.join(", "))
            .collect::<Vec<_>>()
            .join("\n")
    };
    let chain = Quantity::Transform {
        from: Frame::Index(0),
        to: Frame::Index(2),
        part: Part::Full,
    };
    assert!(run(&arm, &chain, &text(&right), &Default::default()).all_right);
    let mut wrong = right;
    wrong[1][2] = "c1";
    let r = run(&arm, &chain, &text(&wrong), &Default::default());
    assert_eq!(flagged(&r), [(2, 3)]);
    assert!(entry(&r, 2, 3)
        .hint
        .as_deref()
        .unwrap()
        .starts_with("sign flip"));
    // The rotation part, transposed: every off-diagonal entry says so.
    let rotation = Quantity::Transform {
        from: Frame::Index(0),
        to: Frame::Index(2),
        part: Part::Rotation,
    };
    let transposed = "c1 c2, s1 c2, s2; -c1 s2, -s1 s2, c2; s1, -c1, 0";
    let r = run(&arm, &rotation, transposed, &Default::default());
    assert_eq!(r.rows, 3);
    assert_eq!(flagged(&r).len(), 6);
    assert!(entry(&r, 1, 2)
        .hint
        .as_deref()
        .unwrap()
        .contains("transposed"));
    assert!(
        r.notes.iter().any(|n| n.contains("transposed")),
        "{:?}",
        r.notes
    );
    // The tool point, from NOTES.md's closed form, in mm.
    let position = Quantity::Transform {
        from: Frame::Index(0),
        to: Frame::Tool,
        part: Part::Position,
    };
    let r_expr = "(20 + 105c2 + 95c23 + 70(cos(t2 + t3 - t4) - sin(t2 + t3 - t4)))";
    let answer = format!(
        "[\"{r_expr} c1\", \"{r_expr} s1\", \"105 s2 + 95 s23 + 70(sin(t2 + t3 - t4) + cos(t2 + t3 - t4))\"]"
    );
    let r = run(&arm, &position, &answer, &mm());
    assert!(r.all_right, "{:?}", r.entries);
    // The document's 0T6 has neither the table's rotation nor its position.
    let tool = Quantity::Transform {
        from: Frame::Index(0),
        to: Frame::Tool,
        part: Part::Full,
    };
    let r = run(&arm, &tool, document_line("{}^0T_{-1}"), &mm());
    assert!(flagged(&r).contains(&(1, 4)) && flagged(&r).contains(&(3, 4)));
    assert!(
        flagged(&r).contains(&(1, 1)),
        "it inherits 3_4T's reflection"
    );
}

#[test]
fn jacobian_columns_and_the_whole_matrix() {
    // The planar 2R arm: l1 = a1 = 1 m, the tool 1 m past joint 2.
    let arm = preset("planar2r").unwrap();
    let whole = "[-a1 s1 - s12, -s12]\n[a1 c1 + c12, c12]\n[0, 0]\n[0, 0]\n[0, 0]\n[1, 1]";
    let r = run(
        &arm,
        &Quantity::Jacobian { column: None },
        whole,
        &Default::default(),
    );
    assert!(r.all_right, "{:?}", r.entries);
    let column = Quantity::Jacobian { column: Some(2) };
    assert!(run(&arm, &column, "-s12; c12; 0; 0; 0; 1", &Default::default()).all_right);
    let r = run(&arm, &column, "-c12; s12; 0; 0; 0; 1", &Default::default());
    assert_eq!(flagged(&r), [(1, 1), (2, 1)]);
    assert!(entry(&r, 1, 1)
        .hint
        .as_deref()
        .unwrap()
        .contains("sin and cos swapped"));
}

#[test]
fn newton_euler_quantities_symbolically() {
    let arm = littlera();
    // Link 1 turns about z0: omega, omegadot, F = m1 vcdot1 and the torque's step.
    assert!(run(&arm, &rne("omega", 1), "[0, 0, qd1]", &Default::default()).all_right);
    assert!(
        run(
            &arm,
            &rne("omegadot", 1),
            "[0, 0, qdd1]",
            &Default::default()
        )
        .all_right
    );
    let f1 = "[-m1 xc1 qd1^2, m1 xc1 qdd1, m1 g]";
    assert!(run(&arm, &rne("F", 1), f1, &Default::default()).all_right);
    // With xc1 for xc2 the value at the arm's numbers differs too (10 mm vs 75).
    let r = run(
        &arm,
        &rne("F", 1),
        "[-m1 xc2 qd1^2, m1 xc1 qdd1, m1 g]",
        &Default::default(),
    );
    assert_eq!(flagged(&r), [(1, 1)]);
    // N1 = I1 omegadot1 + omega1 x I1 omega1; left without the gyroscopic term
    // on link 2 (as the document writes N_i), the hint names it.
    let n2 = "[Ixx2 (s2 qdd1 + c2 qd1 qd2), Iyy2 (c2 qdd1 - s2 qd1 qd2), Izz2 qdd2]";
    let r = run(&arm, &rne("N", 2), n2, &Default::default());
    assert!(!r.all_right);
    let hinted = r
        .entries
        .iter()
        .filter(|e| {
            e.hint
                .as_deref()
                .is_some_and(|h| h.contains("²ω₂ × ᶜ²I₂ ²ω₂ is missing"))
        })
        .count();
    assert!(hinted >= 2, "{:?}", r.entries);
    // The first step is omega_1; the quantity's name and step agree.
    let step = Quantity::Rne(RneItem::Step(1));
    assert!(run(&arm, &step, "0 \\\\ 0 \\\\ qd1", &Default::default()).all_right);
}

#[test]
fn newton_euler_and_dynamics_at_one_state_in_numbers() {
    let arm = littlera();
    let state = JointState {
        q: vec![0.1, 0.6, -0.9, 0.3, 0.2],
        qd: vec![0.5, -0.4, 0.3, 0.2, -0.1],
        qdd: vec![1.0, -1.0, 0.5, 0.2, 0.3],
    };
    let options = CheckOptions {
        state: Some(state.clone()),
        ..Default::default()
    };
    let mut data = Data::new(&arm);
    let b = dynamics::rnea_breakdown(
        &arm,
        &mut data,
        &state.q,
        &state.qd,
        &state.qdd,
        Wrench::default(),
    );
    // Every quantity of every link, typed to four significant figures: right;
    // one entry 2 % off: wrong there alone.
    for step in &b.steps {
        let values = step.value_slice();
        let typed: Vec<String> = values.iter().map(|v| format!("{v:.4e}")).collect();
        let q = rne(step.quantity.name(), step.link);
        let r = run(&arm, &q, &typed.join("; "), &options);
        assert!(
            r.all_right,
            "{} {}: {:?}",
            step.quantity.name(),
            step.link,
            r.entries
        );
        if values[0].abs() > 1e-6 {
            let mut off = typed.clone();
            off[0] = format!("{:.4e}", values[0] * 1.02);
            let r = run(&arm, &q, &off.join("; "), &options);
            assert_eq!(
                flagged(&r),
                [(1, 1)],
                "{} {}",
                step.quantity.name(),
                step.link
            );
        }
    }
    // tau, g(q) and M(q) likewise.
    let tau = dynamics::rnea(&arm, &mut data, &state.q, &state.qd, &state.qdd).to_vec();
    let numbers = |v: &[f64]| {
        v.iter()
            .map(|x| format!("{x:.5e}"))
            .collect::<Vec<_>>()
            .join(", ")
    };
    assert!(run(&arm, &Quantity::Tau, &numbers(&tau), &options).all_right);
    let mut wrong = tau.clone();
    wrong[1] = -wrong[1];
    let r = run(&arm, &Quantity::Tau, &numbers(&wrong), &options);
    assert_eq!(flagged(&r), [(2, 1)]);
    assert!(entry(&r, 2, 1)
        .hint
        .as_deref()
        .unwrap()
        .starts_with("sign flip"));
    let g = dynamics::gravity(&arm, &mut data, &state.q).to_vec();
    assert!(run(&arm, &Quantity::Gravity, &numbers(&g), &options).all_right);
    let m = dynamics::mass_matrix(&arm, &mut data, &state.q).to_vec();
    let rows: Vec<String> = m.chunks(5).map(numbers).collect();
    assert!(run(&arm, &Quantity::MassMatrix, &rows.join("\n"), &options).all_right);
}

#[test]
fn planar_2r_dynamics_symbolically_with_its_constants_moved() {
    // Spong, Hutchinson & Vidyasagar (7.86)-(7.87) in the kit's names:
    // l1 = a1, lc_i = xc_i, I_i = Izz_i. Every constant named is moved at half
    // the states, so a constant in the wrong place is caught even where the
    // preset's values coincide (m1 = m2, xc1 = xc2, Izz1 = Izz2).
    let arm = preset("planar2r").unwrap();
    let m11 = "m1 xc1^2 + m2 (a1^2 + xc2^2 + 2 a1 xc2 c2) + Izz1 + Izz2";
    let m12 = "m2 (xc2^2 + a1 xc2 c2) + Izz2";
    let m22 = "m2 xc2^2 + Izz2";
    let right = format!("{m11}, {m12}\n{m12}, {m22}");
    let r = run(&arm, &Quantity::MassMatrix, &right, &Default::default());
    assert!(r.all_right, "{:?}", r.entries);
    let swapped = format!("{m11}, {m12}\n{m12}, m1 xc2^2 + Izz2");
    let r = run(&arm, &Quantity::MassMatrix, &swapped, &Default::default());
    assert_eq!(flagged(&r), [(2, 2)]);
    let e = entry(&r, 2, 2);
    assert!(
        e.hint
            .as_deref()
            .unwrap()
            .starts_with("right with this arm's numbers"),
        "{:?}",
        e.hint
    );
    assert!(!e.at.as_ref().unwrap().constants.is_empty());
    let g1 = "(m1 xc1 + m2 a1) g c1 + m2 xc2 g c12";
    let g2 = "m2 xc2 g c12";
    let r = run(
        &arm,
        &Quantity::Gravity,
        &format!("{g1}; {g2}"),
        &Default::default(),
    );
    assert!(r.all_right, "{:?}", r.entries);
    let h = "m2 a1 xc2 s2";
    let tau1 = format!("({m11}) qdd1 + ({m12}) qdd2 - {h} (2 qd1 qd2 + qd2^2) + {g1}");
    let tau2 = format!("({m12}) qdd1 + ({m22}) qdd2 + {h} qd1^2 + {g2}");
    let r = run(
        &arm,
        &Quantity::Tau,
        &format!("[\"{tau1}\", \"{tau2}\"]"),
        &Default::default(),
    );
    assert!(r.all_right, "{:?}", r.entries);
    let r = run(
        &arm,
        &Quantity::Tau,
        &format!("[\"{tau1}\", \"{g2}\"]"),
        &Default::default(),
    );
    assert_eq!(flagged(&r), [(2, 1)]);
}

#[test]
fn inverse_kinematics_branches() {
    let arm = littlera();
    let q = [0.4, 0.9, -0.7, 0.3, 0.5];
    let target = Target::from_pose(TargetMode::PositionAxis, &arm, &q);
    // The target's JSON as arm.ik takes it: the orientation as rotation or as rpy
    // (what the Exercise panel composes from the IK panel's target), not both.
    let rpy = littlera::transforms::roll_pitch_yaw(&target.rotation).to_array();
    let p = target.position.to_array();
    let by_rpy = Quantity::read(
        &json!({ "kind": "ik", "target": { "mode": "position+axis", "position": p, "rpy": rpy } }),
        "quantity",
        &arm,
    )
    .unwrap();
    let Quantity::Ik(read) = &by_rpy else {
        panic!("{by_rpy:?}")
    };
    let gap = (read.rotation - target.rotation)
        .to_cols_array()
        .iter()
        .fold(0.0f64, |m, x| m.max(x.abs()));
    assert!(gap < 1e-12, "{gap}");
    let both = Quantity::read(
        &json!({ "kind": "ik", "target": { "mode": "position+axis", "position": p, "rpy": rpy,
        "rotation": [1, 0, 0, 0, 1, 0, 0, 0, 1] } }),
        "quantity",
        &arm,
    )
    .unwrap_err();
    assert!(
        both.starts_with(
            "quantity.target.rpy: give the orientation as rotation or as rpy, not both"
        ),
        "{both}"
    );
    let all = ik::solve(
        &arm,
        &target,
        &IkOptions {
            all: true,
            ..Default::default()
        },
    )
    .unwrap();
    assert!(all.solutions.len() >= 2, "{:?}", all.solutions);
    let rows: Vec<String> = all
        .solutions
        .iter()
        .map(|s| {
            s.iter()
                .map(|x| format!("{:.4}", x))
                .collect::<Vec<_>>()
                .join(", ")
        })
        .collect();
    let quantity = Quantity::Ik(target);
    let r = run(&arm, &quantity, &rows.join("\n"), &Default::default());
    assert!(r.all_right, "{:?} {:?}", r.entries, r.notes);
    // One branch left out: the rows given are right, the answer is not.
    let r = run(&arm, &quantity, &rows[1..].join("\n"), &Default::default());
    assert!(!r.all_right);
    assert!(r.entries.iter().all(|e| e.status == Status::Right));
    assert!(
        r.notes.iter().any(|n| n.contains("1 of the")),
        "{:?}",
        r.notes
    );
    // Degrees are read with °; a wrong angle is flagged where it is.
    let mut first: Vec<String> = all.solutions[0]
        .iter()
        .map(|x| format!("{:.3}°", x.to_degrees()))
        .collect();
    first[2] = "10°".into();
    let r = run(&arm, &quantity, &first.join(", "), &Default::default());
    assert_eq!(flagged(&r), [(1, 3)]);
}

// ---- Parse errors, readings, units, symbols, hints. ----

#[test]
fn parse_errors_point_at_the_character() {
    let arm = littlera();
    let text = "\\begin{pmatrix} c\\theta_1 & -s\\theta_1 & 0 & 0 \\\\ s\\theta_1 & \\sin(\\theta_1 + ) & 0 & 0 \\\\ 0 & 0 & 1 & 0 \\end{pmatrix}";
    let r = run(&arm, &link(1), text, &Default::default());
    let e = entry(&r, 2, 2);
    assert_eq!(e.status, Status::Unparsed);
    let p = e.position.as_ref().unwrap();
    assert_eq!(
        &text[p.offset..p.offset + 1],
        ")",
        "the offset is at the ')'"
    );
    assert!(!p.in_entry);
    assert_eq!(
        e.message,
        "at character 17 of the entry: expected a term after '+', found ')'"
    );
    // The other entries are still checked: the 3-row answer is all right otherwise.
    assert_eq!(flagged(&r), [(2, 2)]);
    // An unknown name: its place and the names known.
    let r = run(
        &arm,
        &link(1),
        "c1, -s1, 0, 0\nx1, c1, 0, 0\n0, 0, 1, 0",
        &Default::default(),
    );
    let e = entry(&r, 2, 1);
    assert_eq!(e.status, Status::Unparsed);
    assert_eq!(
        (
            e.position.as_ref().unwrap().line,
            e.position.as_ref().unwrap().column
        ),
        (2, 1)
    );
    assert!(
        e.hint.as_deref().unwrap().contains("s1 c1 s23"),
        "{:?}",
        e.hint
    );
    // A missing entry and an extra row.
    let r = run(
        &arm,
        &link(1),
        "c1, -s1, 0\ns1, c1, 0, 0\n0, 0, 1, 0\n0, 0, 0, 1\n1, 2, 3, 4",
        &Default::default(),
    );
    assert!(entry(&r, 1, 4).message.starts_with("missing"));
    assert!(
        r.notes.iter().any(|n| n.contains("5 rows")),
        "{:?}",
        r.notes
    );
    // In a JSON array, positions count within the entry's own string.
    let mut data = Data::new(&arm);
    let json = Answer::Json(json!([["c1", "-s1 *", 0, 0]]));
    let r = check(&arm, &mut data, &link(1), &json, &Default::default()).unwrap();
    let p = entry(&r, 1, 2).position.clone().unwrap();
    assert!(p.in_entry);
    assert_eq!(p.offset, 5);
    // An unclosed environment.
    let r = run(
        &arm,
        &link(1),
        "\\begin{pmatrix} 1 & 0",
        &Default::default(),
    );
    assert!(r.entries.iter().all(|e| e.status == Status::Unparsed));
    assert!(r.notes[0].contains("not closed"), "{:?}", r.notes);
}

#[test]
fn theta_reads_as_the_joint_variable_or_the_full_dh_angle() {
    let arm = littlera();
    // 3_4T with θ4 the full D-H angle: RotX(-180) RotZ(θ4).
    let dh = pmatrix(&[
        &["c\\theta_4", "-s\\theta_4", "0", "95"],
        &["-s\\theta_4", "-c\\theta_4", "0", "0"],
        &["0", "0", "-1", "0"],
        &["0", "0", "0", "1"],
    ]);
    let as_dh = CheckOptions {
        units: Units::Millimetre,
        theta: Reading::Dh,
        ..Default::default()
    };
    assert!(run(&arm, &link(4), &dh, &as_dh).all_right);
    // Read the default way, each trigonometric entry is right only the other way.
    let r = run(&arm, &link(4), &dh, &mm());
    assert_eq!(flagged(&r), [(1, 1), (1, 2), (2, 1), (2, 2)]);
    for (row, col) in flagged(&r) {
        let hint = entry(&r, row, col).hint.clone().unwrap();
        assert!(hint.contains("theta: \"dh\""), "({row}, {col}): {hint}");
    }
    // The document's own 3_4T is right the default way, and so wrong read as D-H.
    let r = run(&arm, &link(4), document_line("{}^3_4T"), &as_dh);
    assert!(entry(&r, 1, 1)
        .hint
        .as_deref()
        .unwrap()
        .contains("theta: \"joint\""));
    // q is the joint variable either way: cos q4 for (1,1) leaves the offset out.
    let r = run(
        &arm,
        &link(4),
        "cos(q4), -sin(q4), 0, 95\n-sin(q4), -cos(q4), 0, 0\n0, 0, -1, 0",
        &mm(),
    );
    let hint = entry(&r, 1, 1).hint.clone().unwrap();
    assert!(
        hint.starts_with("right without the joint offsets (θ4 -90°)"),
        "{hint}"
    );
}

#[test]
fn lengths_in_mm_or_m() {
    let arm = littlera();
    let document = document_line("{}^2_3T");
    // The document's 2_3T in mm, read in m: the 105 is flagged, in mm it is right.
    let r = run(&arm, &link(3), document, &Default::default());
    assert_eq!(flagged(&r), [(1, 4)]);
    let hint = entry(&r, 1, 4).hint.clone().unwrap();
    assert_eq!(hint, "right in mm, not m (option units: \"mm\")");
    // The same in m, read in mm.
    let r = run(
        &arm,
        &link(3),
        "c3, -s3, 0, 0.105\ns3, c3, 0, 0\n0, 0, 1, 0",
        &mm(),
    );
    assert_eq!(
        entry(&r, 1, 4).hint.as_deref(),
        Some("right in m, not mm (option units: \"m\")")
    );
    // Names are in the answer's unit: a2 is 105 in mm, 0.105 in m.
    assert!(
        run(
            &arm,
            &link(3),
            "c3, -s3, 0, a2\ns3, c3, 0, 0\n0, 0, 1, 0",
            &mm()
        )
        .all_right
    );
    assert!(
        run(
            &arm,
            &link(3),
            "c3, -s3, 0, a2\ns3, c3, 0, 0\n0, 0, 1, 0",
            &Default::default()
        )
        .all_right
    );
    // Gravity in mm/s^2: m1 g for F1's z in kg mm/s^2.
    let r = run(
        &arm,
        &rne("F", 1),
        "[-0.25 * 10 qd1^2, 0.25 * 10 qdd1, 0.25 * 9810]",
        &mm(),
    );
    assert!(r.all_right, "{:?}", r.entries);
}

#[test]
fn symbol_tables_map_a_students_notation() {
    let arm = littlera();
    let options = |pairs: &[(&str, &str)]| CheckOptions {
        units: Units::Millimetre,
        symbols: pairs
            .iter()
            .map(|(k, v)| (k.to_string(), v.to_string()))
            .collect(),
        ..Default::default()
    };
    let omega2 = document_line("{}^2\\Omega_2 =");
    // Each name, or every index at once.
    let one_by_one = options(&[("\\omega_1", "qd1"), ("\\omega_2", "qd2")]);
    assert!(run(&arm, &rne("omega", 2), omega2, &one_by_one).all_right);
    assert!(
        run(
            &arm,
            &rne("omega", 2),
            omega2,
            &options(&[("\\omega_i", "qd_i")])
        )
        .all_right
    );
    // A student's own constants: L1 for the second link's length, in names or numbers.
    let own = options(&[("L_1", "a2"), ("L_0", "20")]);
    assert!(
        run(
            &arm,
            &link(3),
            "c3, -s3, 0, L_1\ns3, c3, 0, 0\n0, 0, 1, 0",
            &own
        )
        .all_right
    );
    // A table whose value does not read is an error of the call.
    let bad = options(&[("w", "qd9")]);
    let mut data = Data::new(&arm);
    let e = check(&arm, &mut data, &link(1), &Answer::Text("1".into()), &bad).unwrap_err();
    assert!(e.starts_with("options.symbols[\"w\"]"), "{e}");
}

#[test]
fn hints_for_the_usual_slips() {
    let arm = littlera();
    // 1_2T: sin for cos, a number in degrees, d3 where d4... belongs elsewhere.
    let r = run(
        &arm,
        &link(2),
        "s2, -s2, 0, 20\ncos(90), 0, -1, 0\ns2, c2, 0, 0",
        &mm(),
    );
    assert!(entry(&r, 1, 1)
        .hint
        .as_deref()
        .unwrap()
        .contains("sin and cos swapped"));
    assert!(
        entry(&r, 2, 1).hint.as_deref().unwrap().contains("degrees"),
        "{:?}",
        entry(&r, 2, 1)
    );
    // 3_4T's (3,4) is cos(alpha3) d4 = -d4 = 0: typed as d3 it is right only
    // while d3 keeps its value, 0.
    let r = run(
        &arm,
        &link(4),
        "s4, c4, 0, 95\nc4, -s4, 0, 0\n0, 0, -1, d3",
        &mm(),
    );
    assert_eq!(flagged(&r), [(3, 4)]);
    let e = entry(&r, 3, 4);
    assert!(
        e.hint.as_deref().unwrap().contains("when d3 change"),
        "{:?}",
        e.hint
    );
    assert!(e.at.as_ref().unwrap().constants.contains_key("d3"));
    // The standard convention's formula for a modified table.
    let standard = "c2, 0, s2, 20 c2\ns2, 0, -c2, 20 s2\n0, 1, 0, 0";
    let r = run(&arm, &link(2), standard, &mm());
    assert!(
        r.entries
            .iter()
            .filter(|e| e.status == Status::Wrong)
            .all(|e| e
                .hint
                .as_deref()
                .is_some_and(|h| h.contains("standard D-H"))),
        "{:?}",
        r.entries
    );
}

// ---- Exercises. ----

fn exercise_json() -> serde_json::Value {
    json!({
        "title": "LittleRA: the wrist",
        "arm": "littlera",
        "state": { "q": [0.1, 0.6, -0.9, 0.3, 0.2], "qd": [0.5, -0.4, 0.3, 0.2, -0.1], "qdd": [1, -1, 0.5, 0.2, 0.3] },
        "options": { "units": "mm" },
        "items": [
            { "quantity": { "kind": "link-transform", "joint": 4 }, "symbolic": true, "prompt": "Derive ³₄T" },
            { "quantity": { "kind": "link-transform", "joint": 5 }, "symbolic": true },
            { "quantity": { "kind": "tau" } },
            { "quantity": { "kind": "rne", "step": 7 } }
        ]
    })
}

#[test]
fn an_exercise_round_trips_through_its_link() {
    let ex = Exercise::read(&exercise_json()).unwrap();
    let link = ex.link();
    assert!(link.starts_with("v1."));
    // No answer is in it, and its items are not readable at a glance.
    assert!(!link.contains("link-transform"));
    let back = Exercise::from_link(&format!("https://example.org/kit/#exercise={link}")).unwrap();
    assert_eq!(back, ex);
    assert_eq!(back.link(), link);
    assert_eq!(Exercise::read(&ex.to_json()).unwrap(), ex);
    // A custom arm travels in the link too.
    let mut custom = exercise_json();
    custom["arm"] = serde_json::from_str(&preset("planar2r").unwrap().to_json()).unwrap();
    custom["state"] = json!({ "q": [0.3, 0.4] });
    custom["items"] = json!([{ "quantity": { "kind": "mass-matrix" }, "symbolic": true }]);
    let ex = Exercise::read(&custom).unwrap();
    assert_eq!(Exercise::from_link(&ex.link()).unwrap(), ex);
    // Damage is reported, not guessed around.
    assert!(Exercise::from_link("v1.eyJub3QgYW4")
        .unwrap_err()
        .starts_with("exercise link: damaged"));
    let e = Exercise::read(&json!({ "arm": "littlera", "items": [{ "quantity": { "kind": "tau" }, "symbolic": false }] })).unwrap_err();
    assert!(e.contains("the exercise has none"), "{e}");
}

#[test]
fn exercise_items_are_checked_and_their_code_verifies() {
    let ex = Exercise::read(&exercise_json()).unwrap();
    let arm = ex.model().unwrap();
    let mut data = Data::new(&arm);
    // Item 0 with the document's 3_4T: wrong at (3,3), as ever.
    let answer = Answer::Text(document_line("{}^3_4T").to_string());
    let r = ex.check(&arm, &mut data, 0, &answer, None).unwrap();
    assert_eq!(flagged(&r), [(3, 3)]);
    // Item 2, tau at the exercise's state, in numbers.
    let s = ex.state.clone().unwrap();
    let tau = dynamics::rnea(&arm, &mut data, &s.q, &s.qd, &s.qdd).to_vec();
    let typed: Vec<String> = tau.iter().map(|x| format!("{:.4e}", x * 1e6)).collect();
    // In mm, a torque is in kg mm^2/s^2: 10^6 times the N m value.
    let r = ex
        .check(&arm, &mut data, 2, &Answer::Text(typed.join(", ")), None)
        .unwrap();
    assert!(r.all_right, "{:?}", r.entries);
    let title = ex.item_title(3, &arm);
    assert!(
        title.starts_with("step 7: ") && title.ends_with(", at the exercise's state"),
        "{title}"
    );
    // The student's options lie over the exercise's: units stay mm.
    let own = ex.options_with(&json!({ "theta": "dh" }), &arm).unwrap();
    assert_eq!((own.units, own.theta), (Units::Millimetre, Reading::Dh));
    let r = ex.check(&arm, &mut data, 0, &answer, Some(&own)).unwrap();
    assert!(entry(&r, 1, 1)
        .hint
        .as_deref()
        .unwrap()
        .contains("theta: \"joint\""));
    assert!(ex
        .options_with(&json!({ "units": "cm" }), &arm)
        .unwrap_err()
        .starts_with("options.units"));
    // The code: the same for the same outcome and name, another for another.
    let right = [Open, Right, Right, Open];
    let code = ex.code(&right, "Ana Li").unwrap();
    assert_eq!(code.len(), 12, "{code}"); // XXXX-XXXX-YY: four items, two characters
    assert_eq!(ex.code(&right, "  ana   li ").unwrap(), code);
    assert_ne!(
        ex.code(&[Right, Right, Right, Open], "Ana Li").unwrap(),
        code
    );
    assert_ne!(ex.code(&right, "Bo").unwrap(), code);
    assert_eq!(ex.verify(&code, "Ana Li"), Some(right.to_vec()));
    assert_eq!(
        ex.verify(&code.to_lowercase().replace('-', " "), "ana li"),
        Some(right.to_vec())
    );
    assert_eq!(ex.verify(&code, "Bo"), None);
    let other = Exercise::read(&json!({ "arm": "littlera", "items": [{ "quantity": { "kind": "link-transform", "joint": 4 } }] })).unwrap();
    assert_ne!(other.verify(&code, "Ana Li"), Some(right.to_vec()));
    let summary = ex.summary(&arm, &right, "Ana Li").unwrap();
    assert!(
        summary.starts_with(
            "LittleRA: the wrist — Ana Li\n1. Derive ³₄T: not yet\n2. ⁴₅T, symbolically: right"
        ),
        "{summary}"
    );
    assert!(summary.ends_with(&format!("2 of 4 right. Code: {code}\n")));
}

#[test]
fn a_revealed_item_is_in_the_code_and_never_counts_as_right() {
    let ex = Exercise::read(&exercise_json()).unwrap();
    let arm = ex.model().unwrap();
    let revealed = [Right, Revealed, Open, Revealed];
    let code = ex.code(&revealed, "Ana Li").unwrap();
    assert_eq!(ex.verify(&code, "ana li"), Some(revealed.to_vec()));
    // The same items right instead of revealed: another code, and the
    // revealed code's tail cannot be edited into it (the hash no longer fits).
    let honest = ex.code(&[Right, Right, Open, Right], "Ana Li").unwrap();
    assert_ne!(honest, code);
    let forged = format!("{}{}", &code[..10], &honest[10..]);
    assert_eq!(ex.verify(&forged, "Ana Li"), None, "{forged}");
    // Every outcome of four items has its own code, and each verifies to itself.
    let mut codes = std::collections::BTreeSet::new();
    for k in 0..81usize {
        let o: Vec<Outcome> = (0..4)
            .map(|i| Outcome::ALL[(k / 3usize.pow(i)) % 3])
            .collect();
        let c = ex.code(&o, "Ana Li").unwrap();
        assert_eq!(ex.verify(&c, "Ana Li"), Some(o.clone()), "{c}");
        codes.insert(c);
    }
    assert_eq!(codes.len(), 81);
    let summary = ex.summary(&arm, &revealed, "Ana Li").unwrap();
    assert!(
        summary.contains("2. ⁴₅T, symbolically: revealed (does not count)\n"),
        "{summary}"
    );
    assert!(
        summary.ends_with(&format!("1 of 4 right, 2 revealed. Code: {code}\n")),
        "{summary}"
    );
    // Outcomes from JSON: names, and true/false as before.
    assert_eq!(Outcome::read(&json!("revealed"), "o").unwrap(), Revealed);
    assert_eq!(Outcome::read(&json!(true), "o").unwrap(), Right);
    assert_eq!(Outcome::read(&json!(false), "o").unwrap(), Open);
    let e = Outcome::read(&json!("shown"), "outcome[1]").unwrap_err();
    assert!(
        e.starts_with("outcome[1]: unknown outcome \"shown\""),
        "{e}"
    );
    assert!(ex
        .code(&[Right], "Ana Li")
        .unwrap_err()
        .starts_with("outcome: 1 entries but the exercise has 4 items"));
}

/// A code the kit made before outcomes were recorded (main at b719d48, the
/// first form: right or not, 8 characters) still verifies.
#[test]
fn a_code_of_the_first_form_still_verifies() {
    let ex = Exercise::read(&exercise_json()).unwrap();
    assert_eq!(
        ex.verify("Q2A0-Q6GR", "Ana Li"),
        Some(vec![Open, Right, Right, Open])
    );
    assert_eq!(ex.verify("Q2A0-Q6GR", "Bo"), None);
    // A tail that is no outcome (Z is 31; three items' digits reach 26): no code.
    let code = ex.code(&[Open, Right, Right, Open], "Ana Li").unwrap();
    let forged = format!("{}Z", &code[..code.len() - 1]);
    assert_eq!(ex.verify(&forged, "Ana Li"), None, "{forged}");
    // One character too many or too few: no code.
    assert_eq!(ex.verify(&format!("{code}0"), "Ana Li"), None);
    assert_eq!(ex.verify(&code[..code.len() - 1], "Ana Li"), None);
}

#[test]
fn an_exercise_check_never_gives_the_kits_value() {
    let ex = Exercise::read(&exercise_json()).unwrap();
    let arm = ex.model().unwrap();
    let mut data = Data::new(&arm);
    let s = ex.state.clone().unwrap();
    let tau = dynamics::rnea(&arm, &mut data, &s.q, &s.qd, &s.qdd).to_vec();
    // tau at the exercise's state, all zeros: wrong where tau is not 0, and
    // neither the entries nor their messages hold the kit's value.
    let r = ex
        .check(
            &arm,
            &mut data,
            2,
            &Answer::Text("0, 0, 0, 0, 0".into()),
            None,
        )
        .unwrap();
    assert!(!r.all_right);
    for (e, t) in r.entries.iter().zip(&tau) {
        assert_eq!(e.expected, None);
        let kit = check_short(t * 1e6);
        assert!(!e.message.contains(&kit), "{} holds {kit}", e.message);
        if e.status == Status::Wrong {
            assert!(
                e.message
                    .starts_with("not the kit's value: 0 typed, at q = ("),
                "{}",
                e.message
            );
        }
    }
    // The same answer through arm.check's own options: the value is given.
    let options = CheckOptions {
        state: ex.state.clone(),
        units: Units::Millimetre,
        ..CheckOptions::default()
    };
    let quantity = &ex.items[2].quantity;
    let open = check(
        &arm,
        &mut data,
        quantity,
        &Answer::Text("0, 0, 0, 0, 0".into()),
        &options,
    )
    .unwrap();
    let wrong = open
        .entries
        .iter()
        .find(|e| e.status == Status::Wrong)
        .unwrap();
    assert!(
        wrong.expected.is_some() && wrong.message.contains("expected"),
        "{}",
        wrong.message
    );
    // withhold: true does what the exercise does, for the page's own boxes.
    let options = CheckOptions {
        withhold: true,
        ..options
    };
    let held = check(
        &arm,
        &mut data,
        quantity,
        &Answer::Text("0, 0, 0, 0, 0".into()),
        &options,
    )
    .unwrap();
    assert!(held.entries.iter().all(|e| e.expected.is_none()));
    assert_eq!(
        held.entries.iter().map(|e| e.status).collect::<Vec<_>>(),
        open.entries.iter().map(|e| e.status).collect::<Vec<_>>()
    );
    // An IK item likewise: the branch it was compared with is not given.
    let ik = Exercise::read(
        &json!({ "arm": "littlera", "items": [{ "quantity": { "kind": "ik",
        "target": { "mode": "position", "position": [0.2, 0.0, 0.1] } } }] }),
    )
    .unwrap();
    let r = ik
        .check(
            &arm,
            &mut data,
            0,
            &Answer::Text("0, 0, 0, 0, 0".into()),
            None,
        )
        .unwrap();
    assert!(r.entries.iter().all(|e| e.expected.is_none()));
    assert!(
        r.entries
            .iter()
            .any(|e| e.message.starts_with("not the kit's value: 0 typed")),
        "{:?}",
        r.entries
    );
}

// ---- Per-student variants, hand-ins and re-grading. ----

/// A practice exercise (`"graded": false`) shows the kit's value after a wrong
/// try, as `arm.check` does; a graded one (the default) never does; the flag
/// round-trips through the link and a bad value names its place.
#[test]
fn a_practice_exercise_shows_the_kits_value_and_a_graded_one_does_not() {
    let graded = Exercise::read(&exercise_json()).unwrap();
    assert!(graded.graded, "graded unless said otherwise");
    assert!(graded.to_json().get("graded").is_none());
    let mut practice_json = exercise_json();
    practice_json["graded"] = json!(false);
    let practice = Exercise::read(&practice_json).unwrap();
    assert!(!practice.graded);
    assert_eq!(practice.to_json()["graded"], json!(false));
    assert!(!Exercise::from_link(&practice.link()).unwrap().graded);
    let arm = practice.model().unwrap();
    let mut data = Data::new(&arm);
    let s = practice.state.clone().unwrap();
    let tau = dynamics::rnea(&arm, &mut data, &s.q, &s.qd, &s.qdd).to_vec();
    let zeros = Answer::Text("0, 0, 0, 0, 0".into());
    let shown = practice.check(&arm, &mut data, 2, &zeros, None).unwrap();
    let held = graded.check(&arm, &mut data, 2, &zeros, None).unwrap();
    for ((p, g), t) in shown.entries.iter().zip(&held.entries).zip(&tau) {
        assert_eq!(g.expected, None);
        if t.abs() > 1e-12 {
            // The exercise is in mm: τ in kg mm²/s², 10⁶ times N m.
            let kit = p.expected.expect("practice gives the kit's value");
            assert!(
                (kit - t * 1e6).abs() <= 1e-9 * (t * 1e6).abs(),
                "{kit} vs {}",
                t * 1e6
            );
        }
    }
    practice_json["graded"] = json!("yes");
    assert_eq!(
        Exercise::read(&practice_json).unwrap_err(),
        "exercise.graded: expected true or false, got the text \"yes\""
    );
}

/// Each student's own inverse-kinematics target: the pose at the item's joint
/// values moved by offsets drawn from `targetJoints` (whole degrees, reachable by
/// construction), the same from the same ID, another for another; checked
/// against their own branches; an exercise of IK items alone needs no state.
#[test]
fn each_student_has_their_own_ik_target() {
    let arm = littlera();
    let q = [0.4, 0.9, -0.7, 0.3, 0.5];
    let base = Target::from_pose(TargetMode::PositionAxis, &arm, &q);
    let rpy = littlera::transforms::roll_pitch_yaw(&base.rotation).to_array();
    let json = json!({
        "arm": "littlera",
        "items": [{ "quantity": { "kind": "ik", "target": {
            "mode": "position+axis", "position": base.position.to_array(), "rpy": rpy } } }],
        "variants": { "targetJoints": [[-0.2, 0.2], [-0.2, 0.2], [-0.2, 0.2], null, null] },
    });
    let ex = Exercise::read(&json).unwrap();
    assert_eq!(
        Exercise::from_link(&ex.link()).unwrap().variants,
        ex.variants,
        "the ranges travel in the link"
    );
    // The item's target as read (its rotation from rpy, to rounding the pose's).
    let Quantity::Ik(own) = ex.items[0].quantity.clone() else {
        panic!("an IK item")
    };
    let target_of = |id: &str| match ex.quantity_for(&arm, 0, id).unwrap() {
        Quantity::Ik(t) => t,
        other => panic!("{other:?}"),
    };
    assert_eq!(target_of(""), own, "no ID: the item's own target");
    let ana = target_of("s1001");
    assert_eq!(target_of("  S1001 "), ana, "the same ID, the same target");
    let targets: Vec<Target> = (0..20)
        .map(|k| target_of(&format!("s{}", 2000 + k)))
        .collect();
    let distinct: std::collections::BTreeSet<String> = targets
        .iter()
        .map(|t| format!("{:?}", t.position.to_array()))
        .collect();
    assert!(
        distinct.len() >= 15,
        "{} distinct targets of 20",
        distinct.len()
    );
    let reach = |t: &Target| {
        ik::solve(
            &arm,
            t,
            &IkOptions {
                all: true,
                ..Default::default()
            },
        )
        .unwrap()
    };
    let own_q = reach(&own).q;
    for t in &targets {
        assert_eq!(t.mode, own.mode);
        // Reached, at joint values whole degrees away from the item's own on joints 1-3.
        let r = reach(t);
        assert_eq!(r.status, ik::Status::Reached);
        let near = r.solutions.iter().any(|s| {
            (0..5).all(|i| {
                let d = (s[i] - own_q[i]).to_degrees();
                let whole = (d - d.round()).abs() < 1e-6 && d.abs() <= 0.2f64.to_degrees() + 1e-9;
                if i < 3 {
                    whole
                } else {
                    d.abs() < 1e-6
                }
            })
        });
        assert!(near, "{:?} from {own_q:?}", r.solutions);
    }
    // s1001's own branches are right for s1001, not for the item's own target.
    let all = ik::solve(
        &arm,
        &ana,
        &IkOptions {
            all: true,
            ..Default::default()
        },
    )
    .unwrap();
    let rows: Vec<String> = all
        .solutions
        .iter()
        .map(|s| {
            s.iter()
                .map(|x| format!("{x:.6}"))
                .collect::<Vec<_>>()
                .join(", ")
        })
        .collect();
    let answer = Answer::Text(rows.join("\n"));
    let mut data = Data::new(&arm);
    let mine = ex
        .check_for(&arm, &mut data, 0, &answer, None, "s1001")
        .unwrap();
    assert!(mine.all_right, "{:?} {:?}", mine.entries, mine.notes);
    let theirs = ex
        .check_for(&arm, &mut data, 0, &answer, None, "s2000")
        .unwrap();
    assert!(!theirs.all_right);
    // Re-graded: s1001's branches handed in by s1001 are right; handed in by
    // s2000, wrong and flagged as right for s1001's target.
    let hand_in = |name: &str, id: &str| -> Result<HandIn, String> {
        ex.hand_in(
            name,
            id,
            "2026-12-25T10:00:00Z",
            vec![Answered {
                answer: rows.join("\n"),
                options: json!({}),
                outcome: Outcome::Right,
            }],
        )
    };
    let graded = ex.grade(
        &arm,
        &mut data,
        &[hand_in("Ana", "s1001"), hand_in("Bo", "s2000")],
    );
    assert_eq!(graded[0].marks, [Mark::Right]);
    assert_eq!(graded[1].marks, [Mark::Wrong]);
    assert!(
        graded[1]
            .flags
            .iter()
            .any(|f| f == "item 1: right for Ana (s1001)'s variant, not their own"),
        "{:?}",
        graded[1].flags
    );
    // One range per joint.
    let mut bad = json.clone();
    bad["variants"]["targetJoints"] = json!([[-0.2, 0.2], null]);
    assert_eq!(
        Exercise::read(&bad).unwrap_err(),
        "exercise.variants.targetJoints: 2 entries but littlera has 5 joints"
    );
}

/// The exercise of [`exercise_json`] with each student's q₁, q₂, q₃ and q̇₁ drawn.
fn varied_exercise() -> Exercise {
    let mut v = exercise_json();
    v["variants"] = json!({
        "q": [[-0.8, 0.8], [0.2, 1.2], [-1.4, -0.3], null, null],
        "qd": [[-1.0, 1.0], null, null, null, null]
    });
    Exercise::read(&v).unwrap()
}

#[test]
fn each_student_has_their_own_variant_and_it_reproduces_from_the_id() {
    let ex = varied_exercise();
    let arm = ex.model().unwrap();
    let base = ex.state.clone().unwrap();
    let ana = ex.state_for(&arm, "s1001").unwrap();
    // The same ID (case and spaces aside) draws the same state, on any machine.
    assert_eq!(ex.state_for(&arm, "  S1001 ").unwrap(), ana);
    assert_eq!(
        Exercise::from_link(&ex.link())
            .unwrap()
            .state_for(&arm, "s1001")
            .unwrap(),
        ana
    );
    // Ranged values are whole degrees inside their ranges; the rest are the exercise's.
    let ranges = [(-0.8, 0.8), (0.2, 1.2), (-1.4, -0.3)];
    for (i, (lo, hi)) in ranges.iter().enumerate() {
        let deg = ana.q[i].to_degrees();
        assert!((deg - deg.round()).abs() < 1e-9, "q{} = {deg}°", i + 1);
        assert!(
            ana.q[i] >= *lo && ana.q[i] <= *hi,
            "q{} = {}",
            i + 1,
            ana.q[i]
        );
    }
    assert_eq!(&ana.q[3..], &base.q[3..]);
    assert_eq!(&ana.qd[1..], &base.qd[1..]);
    assert_eq!(ana.qdd, base.qdd);
    // Sixty IDs: sixty states, none the exercise's own, and no two alike.
    let states: Vec<_> = (0..60)
        .map(|k| ex.state_for(&arm, &format!("s{}", 1000 + k)).unwrap())
        .collect();
    for (a, s) in states.iter().enumerate() {
        assert_ne!(s.q[..3], base.q[..3]);
        for t in &states[a + 1..] {
            assert_ne!((&s.q, &s.qd), (&t.q, &t.qd));
        }
    }
    // No ID, or an exercise without variants: the exercise's state.
    assert_eq!(ex.state_for(&arm, "").unwrap(), base);
    let plain = Exercise::read(&exercise_json()).unwrap();
    assert_eq!(plain.state_for(&arm, "s1001").unwrap(), base);
    // tau at Ana's variant checks right for Ana only.
    let mut data = Data::new(&arm);
    let tau = dynamics::rnea(&arm, &mut data, &ana.q, &ana.qd, &ana.qdd).to_vec();
    let typed = Answer::Text(
        tau.iter()
            .map(|x| format!("{:.6e}", x * 1e6))
            .collect::<Vec<_>>()
            .join(", "),
    );
    assert!(
        ex.check_for(&arm, &mut data, 2, &typed, None, "s1001")
            .unwrap()
            .all_right
    );
    assert!(
        !ex.check_for(&arm, &mut data, 2, &typed, None, "s1002")
            .unwrap()
            .all_right
    );
    assert!(
        !ex.check(&arm, &mut data, 2, &typed, None)
            .unwrap()
            .all_right
    );
    // Bad ranges name their place.
    let mut bad = exercise_json();
    bad["variants"] = json!({ "q": [[0.5, 0.1], null, null, null, null] });
    let e = Exercise::read(&bad).unwrap_err();
    assert!(
        e.starts_with("exercise.variants.q[0]: the low end 0.5 is above the high end 0.1"),
        "{e}"
    );
    bad["variants"] = json!({ "q": [[0.1, 0.5]] });
    let e = Exercise::read(&bad).unwrap_err();
    assert!(
        e.starts_with("exercise.variants.q: 1 entries but littlera has 5 joints"),
        "{e}"
    );
    bad["variants"] = json!({ "q": [[0.1, 0.5], null, null, null, null] });
    bad.as_object_mut().unwrap().remove("state");
    let e = Exercise::read(&bad).unwrap_err();
    assert!(e.contains("the exercise has none"), "{e}");
}

/// A hand-in for student `k` of `ex`: item 0 (³₄T) right or the document's,
/// item 2 (τ at their variant) right, zeros, blank or revealed, as `kind` says.
fn hand_in_of(ex: &Exercise, arm: &Model, k: usize, kind: &str) -> HandIn {
    let id = format!("s{}", 1000 + k);
    let s = ex.state_for(arm, &id).unwrap();
    let mut data = Data::new(arm);
    let tau = dynamics::rnea(arm, &mut data, &s.q, &s.qd, &s.qdd).to_vec();
    let tau_text = tau
        .iter()
        .map(|x| format!("{:.8e}", x * 1e6))
        .collect::<Vec<_>>()
        .join(", ");
    let right_t34 = document_line("{}^3_4T").replace("0 & 0 & 1 & 0", "0 & 0 & -1 & 0");
    let item = |answer: &str, outcome: Outcome| Answered {
        answer: answer.to_string(),
        options: json!({}),
        outcome,
    };
    let items = match kind {
        "right" => vec![
            item(&right_t34, Right),
            item("", Open),
            item(&tau_text, Right),
            item("", Open),
        ],
        "wrong" => vec![
            item(document_line("{}^3_4T"), Open),
            item("", Open),
            item("0, 0, 0, 0, 0", Open),
            item("", Open),
        ],
        "revealed" => vec![
            item(&right_t34, Right),
            item("", Open),
            item(&tau_text, Revealed),
            item("", Open),
        ],
        _ => vec![
            item("", Open),
            item("", Open),
            item("", Open),
            item("", Open),
        ],
    };
    ex.hand_in(&format!("Student {k}"), &id, "2026-12-25T10:00:00Z", items)
        .unwrap()
}

#[test]
fn sixty_hand_ins_are_regraded_into_a_gradebook_with_the_copies_flagged() {
    let ex = varied_exercise();
    let arm = ex.model().unwrap();
    let kinds = ["right", "wrong", "blank", "revealed"];
    let mut hand_ins: Vec<HandIn> = (0..60)
        .map(|k| hand_in_of(&ex, &arm, k, kinds[k % 4]))
        .collect();
    // A hand-in's JSON reads back as it was.
    let back = HandIn::read(&hand_ins[0].to_json(), "handIn").unwrap();
    assert_eq!(back, hand_ins[0]);
    // Student 56 copied student 0's τ (their numbers, at student 0's variant).
    hand_ins[56].items[2] = hand_ins[0].items[2].clone();
    hand_ins[56].items[2].outcome = Open;
    // Student 57 edited the hand-in by hand: τ (zeros) claimed right.
    hand_ins[57].items[2].outcome = Right;
    let mut data = Data::new(&arm);
    // Student 58 handed in twice, once under student 59's ID.
    hand_ins[59].id = " S1058".into();
    let read: Vec<Result<HandIn, String>> = hand_ins.iter().cloned().map(Result::Ok).collect();
    let graded = ex.grade(&arm, &mut data, &read);
    assert_eq!(graded.len(), 60);
    use Mark::{Blank, Revealed as Shown, Right as Ok, Wrong};
    for (k, g) in graded.iter().enumerate().take(56) {
        let want = match kinds[k % 4] {
            "right" => vec![Ok, Blank, Ok, Blank],
            "wrong" => vec![Wrong, Blank, Wrong, Blank],
            "revealed" => vec![Ok, Blank, Shown, Blank],
            _ => vec![Blank, Blank, Blank, Blank],
        };
        assert_eq!(g.marks, want, "student {k}");
        assert_eq!(g.score, want.iter().filter(|m| **m == Ok).count());
    }
    assert_eq!(
        graded[56].marks[2], Wrong,
        "right numbers, but another student's"
    );
    assert!(
        graded[56]
            .flags
            .iter()
            .any(|f| f == "item 3: right for Student 0 (s1000)'s variant, not their own"),
        "{:?}",
        graded[56].flags
    );
    assert_eq!(graded[57].marks[2], Wrong);
    assert!(
        graded[57]
            .flags
            .iter()
            .any(|f| f.starts_with("the code does not stand for these outcomes")),
        "{:?}",
        graded[57].flags
    );
    assert!(
        graded[57]
            .flags
            .iter()
            .any(|f| f == "item 3: right on the student's page, wrong on re-grading"),
        "{:?}",
        graded[57].flags
    );
    // The wrong ones share the document's ³₄T and τ = 0: each flagged with the others.
    assert!(
        graded[1].flags.iter().any(|f| f
            == "item 1: the same wrong answer as Student 5 (s1005), Student 9 (s1009), Student 13 (s1013) and 11 more"),
        "{:?}",
        graded[1].flags
    );
    let same = graded[1]
        .flags
        .iter()
        .filter(|f| f.starts_with("item 1: the same"));
    assert_eq!(same.count(), 1, "one flag an item, naming them all");
    assert!(
        graded[1].marks[0] == Wrong && graded[1].notes[0].starts_with("(3, 3): "),
        "{:?}",
        graded[1].notes
    );
    assert!(graded[0].flags.is_empty(), "{:?}", graded[0].flags);
    // The gradebook.
    let csv = gradebook_csv(&ex, &arm, &graded);
    let lines: Vec<&str> = csv.split("\r\n").collect();
    assert_eq!(
        lines.len(),
        62,
        "a heading, 60 rows, and the last line's end"
    );
    assert_eq!(lines[0], "Student,ID,Score,Out of,1. Derive ³₄T,\"2. ⁴₅T, symbolically\",\"3. τ, at the exercise's state\",\"4. step 7: ¹F₁, at the exercise's state\",Handed in,Flags");
    assert_eq!(
        lines[1],
        "Student 0,s1000,2,4,right,blank,right,blank,2026-12-25T10:00:00Z,"
    );
    assert_eq!(
        lines[4],
        "Student 3,s1003,1,4,right,blank,revealed,blank,2026-12-25T10:00:00Z,"
    );
    assert!(
        graded[58]
            .flags
            .iter()
            .any(|f| f == "the same ID as Student 59 (S1058)"),
        "{:?}",
        graded[58].flags
    );
    // Another exercise's hand-in, and one that is no hand-in: a row each says
    // why, and the rest are graded.
    let other = Exercise::read(&exercise_json()).unwrap();
    let stray = hand_in_of(&other, &arm, 0, "right");
    let three: [Result<HandIn, String>; 3] = [
        Result::Ok(hand_ins[0].clone()),
        Result::Ok(stray),
        Err("handIns[2]: not JSON".into()),
    ];
    let rows = ex.grade(&arm, &mut data, &three);
    assert_eq!(rows[0].marks, [Ok, Blank, Ok, Blank]);
    assert!(
        rows[1]
            .problem
            .starts_with("handIns[1]: a hand-in of another exercise"),
        "{}",
        rows[1].problem
    );
    assert_eq!(rows[2].problem, "handIns[2]: not JSON");
    let csv = gradebook_csv(&ex, &arm, &rows);
    assert!(csv.contains("\r\nStudent 0,s1000,,4,,,,,2026-12-25T10:00:00Z,\"not graded: handIns[1]: a hand-in of another exercise"), "{csv}");
    // A hand-in's options are checked when it is made.
    let bad = Answered {
        answer: "1".into(),
        options: json!({ "units": "cm" }),
        outcome: Outcome::Open,
    };
    let e = ex
        .hand_in(
            "Ana",
            "s1",
            "",
            vec![bad.clone(), bad.clone(), bad.clone(), bad],
        )
        .unwrap_err();
    assert!(
        e.starts_with("items[0].options.units: unknown unit \"cm\""),
        "{e}"
    );
    // Names that a spreadsheet would run as formulas are not.
    assert_eq!(
        csv_rows(&[vec![
            "=HYPERLINK(1)".into(),
            "-s1".into(),
            "+1".into(),
            "@x".into()
        ]]),
        "'=HYPERLINK(1),'-s1,'+1,'@x\r\n"
    );
}

#[test]
fn a_roster_is_read_from_csv() {
    let rows = read_roster(
        "name,id\r\nAna Li,s1001\n\"Li, Bo\",s1002\n\n\"Chen \"\"CJ\"\" Jie\", s1003\n",
    )
    .unwrap();
    assert_eq!(
        rows,
        [
            ("Ana Li".to_string(), "s1001".to_string()),
            ("Li, Bo".to_string(), "s1002".to_string()),
            ("Chen \"CJ\" Jie".to_string(), "s1003".to_string()),
        ]
    );
    assert_eq!(
        read_roster("Ana Li\n").unwrap_err(),
        "roster line 1: 1 fields; a roster line is name,id"
    );
    assert_eq!(
        read_roster("Ana,\n").unwrap_err(),
        "roster line 1: \"Ana\" has no ID"
    );
    assert_eq!(
        read_roster("\"Ana,s1\n").unwrap_err(),
        "roster line 1: a quote is not closed"
    );
    // The CSV writer quotes what needs it, and the reader reads it back.
    let text = csv(&[vec!["Li, Bo".into(), "s\"2".into()]]);
    assert_eq!(text, "\"Li, Bo\",\"s\"\"2\"\r\n");
    assert_eq!(
        read_roster(&text).unwrap(),
        [("Li, Bo".to_string(), "s\"2".to_string())]
    );
    // An Excel export's byte-order mark before the heading.
    assert_eq!(
        read_roster("\u{feff}name,id\nAna,s1\n").unwrap(),
        [("Ana".to_string(), "s1".to_string())]
    );
}

/// "Right in m, not mm" only for a value right in m: the other unit's test uses
/// that unit's own scale (it once took the mm floor, 1000 times too wide, and
/// called 0.5 right for 0.5746).
#[test]
fn the_other_unit_hint_is_given_only_where_the_other_unit_fits() {
    let arm = littlera();
    let mut data = Data::new(&arm);
    let s = JointState {
        q: vec![0.1, 0.6, -0.9, 0.3, 0.2],
        qd: vec![0.5, -0.4, 0.3, 0.2, -0.1],
        qdd: vec![1.0, -1.0, 0.5, 0.2, 0.3],
    };
    let tau = dynamics::rnea(&arm, &mut data, &s.q, &s.qd, &s.qdd).to_vec();
    let k = (0..5)
        .max_by(|&a, &b| tau[a].abs().total_cmp(&tau[b].abs()))
        .unwrap();
    let options = CheckOptions {
        units: Units::Millimetre,
        state: Some(s),
        ..CheckOptions::default()
    };
    let typed = |entry: String| {
        let mut cells: Vec<String> = tau.iter().map(|x| format!("{:.9e}", x * 1e6)).collect();
        cells[k] = entry;
        Answer::Text(cells.join(", "))
    };
    // τ_k in N m, to four figures: right in N m (which, for a torque, is what
    // "right in m" meant).
    let r = check(
        &arm,
        &mut data,
        &Quantity::Tau,
        &typed(format!("{:.4}", tau[k])),
        &options,
    )
    .unwrap();
    let e = &r.entries[k];
    assert_eq!(e.status, Status::Wrong);
    assert!(
        e.hint
            .as_deref()
            .is_some_and(|h| h == "right in N m, not kg mm²/s² (µN m) (option torque: \"N m\")"),
        "{:?}",
        e.hint
    );
    // 0.87 of it: wrong in either unit, and no hint says otherwise.
    let r = check(
        &arm,
        &mut data,
        &Quantity::Tau,
        &typed(format!("{:.4}", 0.87 * tau[k])),
        &options,
    )
    .unwrap();
    let e = &r.entries[k];
    assert_eq!(e.status, Status::Wrong);
    assert!(
        !e.hint.as_deref().is_some_and(|h| h.starts_with("right in")),
        "{:?}",
        e.hint
    );
}

/// Torques in N·m, N·mm or kg·cm and forces in N with lengths in mm, entry by
/// entry; a unit typed after the number; a hint naming the unit an entry is
/// right in.
#[test]
fn torques_and_forces_in_the_units_a_course_uses() {
    let arm = littlera();
    let mut data = Data::new(&arm);
    let s = JointState {
        q: vec![0.1, 0.6, -0.9, 0.3, 0.2],
        qd: vec![0.5, -0.4, 0.3, 0.2, -0.1],
        qdd: vec![1.0, -1.0, 0.5, 0.2, 0.3],
    };
    let tau = dynamics::rnea(&arm, &mut data, &s.q, &s.qd, &s.qdd).to_vec();
    let at = |extra: serde_json::Value| {
        let mut v = json!({ "units": "mm", "state": { "q": s.q, "qd": s.qd, "qdd": s.qdd } });
        for (k, x) in extra.as_object().unwrap() {
            v[k] = x.clone();
        }
        CheckOptions::read(&v, "options", &arm).unwrap()
    };
    let text = |scale: f64, unit: &str| {
        Answer::Text(
            tau.iter()
                .map(|x| format!("{:.9e}{unit}", x * scale))
                .collect::<Vec<_>>()
                .join(", "),
        )
    };
    let verdicts = |r: &Report| r.entries.iter().map(|e| e.status).collect::<Vec<_>>();
    let all = |r: &Report| r.all_right;
    // Each unit, entry by entry: the same torques, in N·m, N·mm, kg·cm, and kg mm²/s² (the default with mm).
    let kgf_cm = 0.0980665;
    for (option, scale) in [
        ("N m", 1.0),
        ("N·mm", 1e3),
        ("kg cm", 1.0 / kgf_cm),
        ("consistent", 1e6),
    ] {
        let options = at(json!({ "torque": option }));
        let r = check(&arm, &mut data, &Quantity::Tau, &text(scale, ""), &options).unwrap();
        assert!(all(&r), "{option}: {:?}", verdicts(&r));
        assert_eq!(
            options.to_json()["torque"].as_str().unwrap_or("consistent"),
            Unit::from_name(Family::Torque, option).unwrap().name()
        );
    }
    // A unit typed after each number wins over the option's: kg·cm typed, N·m asked.
    let options = at(json!({ "torque": "N m" }));
    let r = check(
        &arm,
        &mut data,
        &Quantity::Tau,
        &text(1.0 / kgf_cm, " kg cm"),
        &options,
    )
    .unwrap();
    assert!(all(&r), "{:?}", r.entries);
    let r = check(
        &arm,
        &mut data,
        &Quantity::Tau,
        &text(1e3, " N·mm"),
        &at(json!({})),
    )
    .unwrap();
    assert!(
        all(&r),
        "typed N·mm, read against the default kg mm²/s²: {:?}",
        r.entries
    );
    // N·m values where kg·cm is asked: wrong, and the hint names both units.
    let r = check(
        &arm,
        &mut data,
        &Quantity::Tau,
        &text(1.0, ""),
        &at(json!({ "torque": "kg cm" })),
    )
    .unwrap();
    assert!(r.entries.iter().all(|e| e.status == Status::Wrong));
    assert_eq!(
        r.entries[1].hint.as_deref(),
        Some("right in N m, not kg cm (option torque: \"N m\")")
    );
    // The N·m values against the default with mm: the hint says so too.
    let r = check(
        &arm,
        &mut data,
        &Quantity::Tau,
        &text(1.0, ""),
        &at(json!({})),
    )
    .unwrap();
    assert_eq!(
        r.entries[1].hint.as_deref(),
        Some("right in N m, not kg mm²/s² (µN m) (option torque: \"N m\")")
    );
    // A force: ⁴f₄ in N with lengths in mm, by the option or typed.
    let f4 = Quantity::Rne(RneItem::Named {
        quantity: "f".into(),
        link: 4,
    });
    let b = dynamics::rnea_breakdown(&arm, &mut data, &s.q, &s.qd, &s.qdd, Wrench::default());
    let f = b
        .steps
        .iter()
        .find(|st| st.link == 4 && st.quantity.name() == "f")
        .unwrap()
        .value_slice()
        .to_vec();
    let in_n = |unit: &str| {
        Answer::Text(
            f.iter()
                .map(|x| format!("{x:.9e}{unit}"))
                .collect::<Vec<_>>()
                .join(", "),
        )
    };
    assert!(all(&check(
        &arm,
        &mut data,
        &f4,
        &in_n(""),
        &at(json!({ "force": "N" }))
    )
    .unwrap()));
    assert!(all(&check(
        &arm,
        &mut data,
        &f4,
        &in_n(" N"),
        &at(json!({}))
    )
    .unwrap()));
    let r = check(&arm, &mut data, &f4, &in_n(""), &at(json!({}))).unwrap();
    assert_eq!(
        r.entries[0].hint.as_deref(),
        Some("right in N, not kg mm/s² (mN) (option force: \"N\")"),
        "{:?}",
        r.entries[0]
    );
    // A torque's unit on a force cannot be read, and says why.
    let r = check(&arm, &mut data, &f4, &in_n(" N m"), &at(json!({}))).unwrap();
    assert_eq!(r.entries[0].status, Status::Unparsed);
    assert_eq!(
        r.entries[0].message,
        "the unit N m is a torque's, but this entry is a force"
    );
    // An unknown unit names its place.
    let e = CheckOptions::read(&json!({ "torque": "ft lb" }), "options", &arm).unwrap_err();
    assert!(
        e.starts_with("options.torque: unknown unit \"ft lb\""),
        "{e}"
    );
}

/// Velocities, accelerations and mass-matrix entries in SI while the lengths are
/// in mm, by the options `velocity`, `acceleration` and `inertia` or typed after
/// the number; M(q)'s entries of a prismatic joint in kg m and kg (Craig (6.59):
/// q̇ᵀ M q̇ is an energy whatever the joints), each unit's hint naming both.
#[test]
fn velocities_accelerations_and_inertias_in_the_units_a_course_uses() {
    let arm = littlera();
    let mut data = Data::new(&arm);
    let s = JointState {
        q: vec![0.1, 0.6, -0.9, 0.3, 0.2],
        qd: vec![0.5, -0.4, 0.3, 0.2, -0.1],
        qdd: vec![1.0, -1.0, 0.5, 0.2, 0.3],
    };
    let at = |model: &Model, s: &JointState, extra: serde_json::Value| {
        let mut v = json!({ "units": "mm", "state": { "q": s.q, "qd": s.qd, "qdd": s.qdd } });
        for (k, x) in extra.as_object().unwrap() {
            v[k] = x.clone();
        }
        CheckOptions::read(&v, "options", model).unwrap()
    };
    let text = |values: &[f64], scale: f64, unit: &str| {
        Answer::Text(
            values
                .iter()
                .map(|x| format!("{:.9e}{unit}", x * scale))
                .collect::<Vec<_>>()
                .join(", "),
        )
    };
    let b = dynamics::rnea_breakdown(&arm, &mut data, &s.q, &s.qd, &s.qdd, Wrench::default());
    let value = |name: &str, link: usize| {
        b.steps
            .iter()
            .find(|st| st.link == link && st.quantity.name() == name)
            .unwrap()
            .value_slice()
            .to_vec()
    };
    let item = |name: &str, link: usize| {
        Quantity::Rne(RneItem::Named {
            quantity: name.into(),
            link,
        })
    };
    let all = |r: &Report| r.all_right;
    // A matrix's rows, one a line.
    let rows = |values: &[f64], n: usize, scale: f64| {
        Answer::Text(
            values
                .chunks(n)
                .map(|row| {
                    row.iter()
                        .map(|x| format!("{:.9e}", x * scale))
                        .collect::<Vec<_>>()
                        .join(", ")
                })
                .collect::<Vec<_>>()
                .join("\n"),
        )
    };
    // ³v̇₃ in m/s² (SI): by the option, typed, or 1000 times that in mm/s² (the default with mm).
    let (vdot3, q3) = (value("vdot", 3), item("vdot", 3));
    assert!(vdot3.iter().all(|x| x.abs() > 1e-3), "{vdot3:?}");
    let m_s2 = at(&arm, &s, json!({ "acceleration": "m/s^2" }));
    assert_eq!(m_s2.to_json()["acceleration"], "m/s²");
    assert!(all(&check(
        &arm,
        &mut data,
        &q3,
        &text(&vdot3, 1.0, ""),
        &m_s2
    )
    .unwrap()));
    let mm = at(&arm, &s, json!({}));
    assert!(all(&check(
        &arm,
        &mut data,
        &q3,
        &text(&vdot3, 1e3, ""),
        &mm
    )
    .unwrap()));
    assert!(all(&check(
        &arm,
        &mut data,
        &q3,
        &text(&vdot3, 1.0, " m/s²"),
        &mm
    )
    .unwrap()));
    assert!(all(&check(
        &arm,
        &mut data,
        &q3,
        &text(&vdot3, 1e3, " mm/s^2"),
        &m_s2
    )
    .unwrap()));
    let r = check(&arm, &mut data, &q3, &text(&vdot3, 1.0, ""), &mm).unwrap();
    assert!(!r.all_right);
    assert_eq!(
        r.entries[0].hint.as_deref(),
        Some("right in m/s², not mm/s² (option acceleration: \"m/s²\")")
    );
    // ³v_C3 in m/s typed while mm/s is asked.
    let (vc3, c3) = (value("vc", 3), item("vc", 3));
    assert!(all(&check(
        &arm,
        &mut data,
        &c3,
        &text(&vc3, 1.0, " m/s"),
        &mm
    )
    .unwrap()));
    assert!(all(&check(
        &arm,
        &mut data,
        &c3,
        &text(&vc3, 1.0, ""),
        &at(&arm, &s, json!({ "velocity": "m/s" }))
    )
    .unwrap()));
    // An acceleration's unit on a velocity says why it cannot be read.
    let r = check(&arm, &mut data, &c3, &text(&vc3, 1.0, " m/s²"), &mm).unwrap();
    assert_eq!(r.entries[0].status, Status::Unparsed);
    assert_eq!(
        r.entries[0].message,
        "the unit m/s² is an acceleration's, but this entry is a velocity"
    );
    // M(q) of LittleRA (five revolute joints): kg m² by the option, 10⁶ times that in kg mm².
    let mass: Vec<f64> = dynamics::mass_matrix(&arm, &mut data, &s.q).to_vec();
    let kg_m2 = at(&arm, &s, json!({ "inertia": "kg m²" }));
    let mq = Quantity::MassMatrix;
    let r = check(&arm, &mut data, &mq, &rows(&mass, 5, 1.0), &kg_m2).unwrap();
    assert!(
        all(&r),
        "{:?}",
        r.entries
            .iter()
            .map(|e| (e.status, e.message.clone(), e.hint.clone()))
            .collect::<Vec<_>>()
    );
    assert!(all(
        &check(&arm, &mut data, &mq, &rows(&mass, 5, 1e6), &mm).unwrap()
    ));
    let r = check(&arm, &mut data, &mq, &rows(&mass, 5, 1.0), &mm).unwrap();
    assert_eq!(
        r.entries[0].hint.as_deref(),
        Some("right in kg m², not kg mm² (option inertia: \"kg m²\")")
    );
    // The Stanford arm's third joint slides: M₃₃ is in kg, M₁₃ in kg·length, M₁₁ in kg·length².
    let stanford = preset("stanford").unwrap();
    let mut sd = Data::new(&stanford);
    let n = stanford.dof();
    let ss = JointState {
        q: (0..n).map(|k| 0.2 + 0.1 * k as f64).collect(),
        qd: vec![0.0; n],
        qdd: vec![0.0; n],
    };
    let m: Vec<f64> = dynamics::mass_matrix(&stanford, &mut sd, &ss.q).to_vec();
    let mm_s = at(&stanford, &ss, json!({}));
    // In mm, entry (i, j) is 1000^r times its SI value, r the revolute joints among i and j.
    let revolute: Vec<i32> = stanford
        .joints
        .iter()
        .map(|j| i32::from(j.kind == littlera::model::JointType::Revolute))
        .collect();
    assert_eq!(revolute[2], 0, "joint 3 slides");
    let scaled: Vec<f64> = (0..n * n)
        .map(|k| m[k] * 1e3f64.powi(revolute[k / n] + revolute[k % n]))
        .collect();
    assert!(all(&check(
        &stanford,
        &mut sd,
        &mq,
        &rows(&scaled, n, 1.0),
        &mm_s
    )
    .unwrap()));
    let kg_m2_s = at(&stanford, &ss, json!({ "inertia": "kg m²" }));
    assert!(all(&check(
        &stanford,
        &mut sd,
        &mq,
        &rows(&m, n, 1.0),
        &kg_m2_s
    )
    .unwrap()));
    // An unknown unit names its place and what it takes.
    let e = CheckOptions::read(&json!({ "acceleration": "g" }), "options", &arm).unwrap_err();
    assert_eq!(
        e,
        "options.acceleration: unknown unit \"g\" (expected \"m/s²\", \"mm/s²\" or \"consistent\")"
    );
}
