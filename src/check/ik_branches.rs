//! Checking the branches of inverse kinematics a student found for a target:
//! one row per branch, one number (or expression in `pi`, degrees and the arm's
//! constants) per joint.
//!
//! Each row is matched with the nearest of the kit's branches (angles compared
//! modulo a full turn); its entries are right when they are within the tolerance
//! (5e-3 rad or units of length by default). Branches the kit found that no row
//! matches are counted in the notes, and the answer is all right only when every
//! branch is there.

use super::answer::{self, Answer};
use super::eval::{Env, Var};
use super::names::{Symbols, Vocabulary};
use super::report::{short, wrong_message, At, Entry, Position, Report, Status};
use super::states::Units;
use super::CheckOptions;
use crate::ik::{self, wrap_angle, IkOptions, Status as IkStatus, Target};
use crate::model::{JointType, Model};
use crate::Data;

/// The report for `answer`, the branches for `target`.
pub fn check(
    model: &Model,
    data: &mut Data,
    target: &Target,
    answer: &Answer,
    options: &CheckOptions,
) -> Result<Report, String> {
    let symbols = Symbols::new(&options.symbols, model, "options.symbols")?;
    let n = model.dof();
    let title = "the inverse-kinematics branches".to_string();
    let source = match answer {
        Answer::Text(t) => t.as_str(),
        Answer::Json(_) => "",
    };
    let ik_options = IkOptions {
        all: true,
        ..IkOptions::default()
    };
    let solved = ik::solve_with(model, data, target, &ik_options)?;
    let reachable = solved.status == IkStatus::Reached;
    let units = options.units;
    let in_units = |q: &[f64]| -> Vec<f64> {
        q.iter()
            .zip(&model.joints)
            .map(|(v, j)| match j.kind {
                JointType::Prismatic => v * units.per_metre(),
                JointType::Revolute => *v,
            })
            .collect()
    };
    let branches: Vec<Vec<f64>> = if reachable {
        solved.solutions.iter().map(|q| in_units(q)).collect()
    } else {
        Vec::new()
    };
    let arm = super::states::scaled(model, units);
    let vocab = Vocabulary {
        model: &arm,
        reading: options.theta,
        symbols: &symbols,
    };
    let tolerance = options.tolerance.unwrap_or(5e-3);
    let grid = match answer::read(answer, 1, n) {
        Ok(g) => g,
        Err(e) => {
            return Ok(Report {
                all_right: false,
                title,
                rows: 0,
                cols: n,
                entries: Vec::new(),
                notes: vec![format!("the answer could not be read: {}", e.message)],
            })
        }
    };
    let mut entries = Vec::new();
    let mut matched = vec![false; branches.len()];
    let mut notes = Vec::new();
    for (r, row) in grid.rows.iter().enumerate() {
        // The row's values, or the first problem in it.
        let mut values = Vec::with_capacity(n);
        let mut problems: Vec<Option<(String, Option<Position>)>> = Vec::new();
        for c in 0..n {
            let Some(cell) = row.get(c) else {
                problems.push(Some((
                    format!("missing: a branch has {n} joint values"),
                    None,
                )));
                values.push(f64::NAN);
                continue;
            };
            let place = |span: std::ops::Range<usize>| match cell.start {
                Some(s) => Position::of(source, s + span.start, s + span.end, false),
                None => Position::of(&cell.text, span.start, span.end, true),
            };
            let read = super::grammar::parse(&cell.text)
                .map_err(|e| {
                    (
                        format!("expected {}, found {}", e.expected, e.found),
                        Some(place(e.offset..e.offset + 1)),
                    )
                })
                .and_then(|tree| {
                    vocab
                        .resolve(&tree)
                        .map_err(|e| (e.message, Some(place(e.span))))
                })
                .and_then(|f| {
                    if f.vars().iter().any(|v| !matches!(v, Var::Param(_))) {
                        Err((
                            "a branch is numbers: joint variables have no value here".to_string(),
                            None,
                        ))
                    } else {
                        Ok(f)
                    }
                });
            match read {
                Ok(f) => {
                    let zeros = vec![0.0; n];
                    values.push(f.eval(&Env {
                        model: &arm,
                        q: &zeros,
                        qd: &zeros,
                        qdd: &zeros,
                    }));
                    problems.push(None);
                }
                Err(p) => {
                    values.push(f64::NAN);
                    problems.push(Some(p));
                }
            }
        }
        let difference = |a: f64, b: f64, j: usize| match model.joints[j].kind {
            JointType::Revolute => wrap_angle(a - b).abs(),
            JointType::Prismatic => (a - b).abs(),
        };
        let distance = |b: &[f64]| -> f64 {
            (0..n)
                .map(|j| {
                    let d = difference(values[j], b[j], j);
                    if d.is_finite() {
                        d * d
                    } else {
                        0.0
                    }
                })
                .sum()
        };
        let nearest = (0..branches.len())
            .min_by(|&a, &b| distance(&branches[a]).total_cmp(&distance(&branches[b])));
        let fits = |b: &[f64]| {
            (0..n).all(|j| difference(values[j], b[j], j) <= tolerance * b[j].abs().max(1.0))
        };
        let row_right = nearest.is_some_and(|k| fits(&branches[k]));
        if let (true, Some(k)) = (row_right, nearest) {
            if matched[k] {
                notes.push(format!("row {} repeats a branch given above", r + 1));
            }
            matched[k] = true;
        }
        let reaches = values.iter().all(|v| v.is_finite()) && {
            let si: Vec<f64> = values
                .iter()
                .zip(&model.joints)
                .map(|(v, j)| match j.kind {
                    JointType::Prismatic => v / units.per_metre(),
                    JointType::Revolute => *v,
                })
                .collect();
            let (p, o) = ik::errors(model, target, &si);
            p < 1e-4 && o < 1e-3
        };
        for c in 0..n {
            let text = row.get(c).map(|x| x.text.clone()).unwrap_or_default();
            if let Some(Some((message, position))) = problems.get(c) {
                entries.push(Entry {
                    row: r + 1,
                    col: c + 1,
                    status: Status::Unparsed,
                    text,
                    expected: None,
                    got: None,
                    at: None,
                    hint: None,
                    message: message.clone(),
                    position: position.clone(),
                });
                continue;
            }
            let expected = nearest.map(|k| branches[k][c]);
            let right = expected
                .is_some_and(|e| difference(values[c], e, c) <= tolerance * e.abs().max(1.0));
            let hint = if right {
                None
            } else if !reachable {
                Some(format!(
                    "the target is out of reach: the nearest pose misses it by {} mm",
                    short(solved.position_error * 1000.0)
                ))
            } else if reaches {
                Some(
                    "this row reaches the target, but no branch within the joint limits is it"
                        .to_string(),
                )
            } else {
                Some(format!(
                    "compared with the nearest of the {} branches",
                    branches.len()
                ))
            };
            entries.push(Entry {
                row: r + 1,
                col: c + 1,
                status: if right { Status::Right } else { Status::Wrong },
                text,
                expected,
                got: Some(values[c]),
                at: None::<At>,
                hint,
                message: if right {
                    "right".to_string()
                } else {
                    wrong_message(expected, values[c], None, options.withhold)
                },
                position: None,
            });
        }
        if row.len() > n {
            notes.push(format!(
                "row {} has {} entries; {} has {n} joints, so the rest were left out",
                r + 1,
                row.len(),
                model.name
            ));
        }
    }
    let missing = matched.iter().filter(|m| !**m).count();
    if missing > 0 {
        notes.push(format!(
            "{missing} of the {} branches are missing",
            branches.len()
        ));
    }
    if !reachable {
        notes.push(format!(
            "the target is out of reach: the nearest pose misses it by {} mm, so there is no branch",
            short(solved.position_error * 1000.0)
        ));
    }
    let unit_note =
        units != Units::Metre && model.joints.iter().any(|j| j.kind == JointType::Prismatic);
    if unit_note {
        notes.push(format!("prismatic joints are read in {}", units.name()));
    }
    Ok(Report {
        all_right: missing == 0 && entries.iter().all(|e| e.status == Status::Right),
        title,
        rows: grid.rows.len(),
        cols: n,
        entries,
        notes,
    })
}
