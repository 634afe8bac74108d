//! A seeded-mutation fuzz test on stable Rust, bounded in time, run by `make test`
//! (the long runs are the `cargo fuzz` targets in fuzz/; see the README).
//!
//! - **The model loader**: the presets' JSON, mutated (numbers made extreme,
//!   values of the wrong type, keys dropped or added, arrays cut, the text cut or
//!   its bytes changed). `Model::from_json` must answer without panicking; a
//!   model it accepts must save and load again, and the core must compute on it,
//!   at arguments inside the JavaScript API's ranges (src/api/ranges.rs), without
//!   panicking, and IK's answers must report the errors forward kinematics
//!   measures.
//! - **Inverse kinematics**: random reachable targets for LittleRA and the PUMA
//!   560 with random seeds: whatever the closed form reaches, the numeric solver
//!   must reach too (issue 11 found one it missed).
//!
//! Each part runs a fixed number of cases (3,000 models, 2,000 targets;
//! `LITTLERA_FUZZ_CASES` sets another), so every run, debug or release, on a
//! fast machine or a busy one, covers the same inputs. `LITTLERA_FUZZ_SECONDS`
//! (default 60 per part) is only a cap against a machine far slower than
//! expected: a run it cuts short says so. `LITTLERA_FUZZ_SEED` (default 1)
//! picks the run. A finding panics with the case
//! number, the seed and the input, which `LITTLERA_FUZZ_SEED=s LITTLERA_FUZZ_CASE=n`
//! replays alone.
#![cfg(not(target_arch = "wasm32"))]

use std::panic::{catch_unwind, AssertUnwindSafe};
use std::time::{Duration, Instant};

use littlera::dynamics::{self, Wrench};
use littlera::ik::{self, errors, IkOptions, Solver, Status, Target, TargetMode};
use littlera::kinematics::{forward_kinematics, jacobian};
use littlera::model::presets::{preset, preset_json, PRESETS};
use littlera::{Data, Model};
use serde_json::Value;

#[path = "../src/api/ranges.rs"]
#[allow(dead_code)]
mod ranges;

/// The run's settings, from the environment.
struct Run {
    seed: u64,
    budget: Duration,
    count: Option<u64>,
    only: Option<u64>,
}

impl Run {
    fn from_env() -> Run {
        let var = |name: &str| std::env::var(name).ok().and_then(|v| v.parse::<u64>().ok());
        Run {
            seed: var("LITTLERA_FUZZ_SEED").unwrap_or(1),
            budget: Duration::from_secs(var("LITTLERA_FUZZ_SECONDS").unwrap_or(60)),
            count: var("LITTLERA_FUZZ_CASES"),
            only: var("LITTLERA_FUZZ_CASE"),
        }
    }

    /// Runs `case(n, rng)` for n = 0 .. `count` (the part's own, unless the
    /// environment sets one; or only the case asked for), stopping early only
    /// at the time cap, which it reports; each case has its own generator, so
    /// it replays alone. Returns the number of cases run.
    fn cases(&self, part: u64, count: u64, mut case: impl FnMut(u64, &mut fastrand::Rng)) -> u64 {
        let start = Instant::now();
        let rng_of = |n: u64| {
            fastrand::Rng::with_seed(
                self.seed ^ (part << 56) ^ n.wrapping_mul(0x9e37_79b9_7f4a_7c15),
            )
        };
        if let Some(n) = self.only {
            case(n, &mut rng_of(n));
            return 1;
        }
        let count = self.count.unwrap_or(count);
        for n in 0..count {
            if start.elapsed() >= self.budget {
                println!(
                    "the time cap of {:?} stopped part {part} after {n} of {count} cases",
                    self.budget
                );
                return n;
            }
            case(n, &mut rng_of(n));
        }
        count
    }
}

/// A number a mutation puts in place of another: the edges of f64, zeros,
/// integers, and ordinary values scaled wildly.
fn extreme_number(rng: &mut fastrand::Rng) -> Value {
    let x = match rng.u32(..10) {
        0 => 0.0,
        1 => -0.0,
        2 => 1e308,
        3 => -1e308,
        4 => 5e-324,
        5 => f64::MAX,
        6 => 1e-300 * rng.f64(),
        7 => (rng.i64(..) >> rng.u32(0..60)) as f64,
        8 => (rng.f64() - 0.5) * 10f64.powi(rng.i32(-30..30)),
        _ => rng.f64(),
    };
    serde_json::Number::from_f64(x).map_or(Value::Null, Value::Number)
}

/// A value of any type.
fn any_value(rng: &mut fastrand::Rng) -> Value {
    match rng.u32(..8) {
        0 => Value::Null,
        1 => Value::Bool(rng.bool()),
        2 => Value::String(
            ["revolute", "prismatic", "modified", "standard", "", "x"][rng.usize(..6)].into(),
        ),
        3 => Value::Array((0..rng.usize(0..8)).map(|_| extreme_number(rng)).collect()),
        4 => Value::Object(serde_json::Map::new()),
        5 => Value::String("9".repeat(rng.usize(0..400))),
        _ => extreme_number(rng),
    }
}

/// Changes one place of `v`, chosen at random along a random path.
fn mutate(v: &mut Value, rng: &mut fastrand::Rng) {
    match v {
        Value::Object(map) if !map.is_empty() && rng.u32(..4) != 0 => {
            let keys: Vec<String> = map.keys().cloned().collect();
            let key = &keys[rng.usize(..keys.len())];
            match rng.u32(..12) {
                0 => {
                    map.remove(key);
                }
                1 => {
                    map.insert(format!("{key}x"), any_value(rng));
                }
                _ => mutate(map.get_mut(key).expect("a key of the map"), rng),
            }
        }
        Value::Array(items) if !items.is_empty() && rng.u32(..4) != 0 => match rng.u32(..10) {
            0 => items.truncate(rng.usize(..items.len())),
            1 => {
                let item = items[rng.usize(..items.len())].clone();
                items.push(item);
            }
            _ => {
                let k = rng.usize(..items.len());
                mutate(&mut items[k], rng);
            }
        },
        Value::Number(_) if rng.bool() => *v = extreme_number(rng),
        _ => *v = any_value(rng),
    }
}

/// A mutated model text: structural mutations of a preset, sometimes followed by
/// a cut or a changed byte of the text.
fn mutated_model(rng: &mut fastrand::Rng) -> String {
    let name = PRESETS[rng.usize(..PRESETS.len())];
    let mut v: Value = serde_json::from_str(preset_json(name).expect("a preset")).expect("JSON");
    for _ in 0..rng.usize(1..5) {
        mutate(&mut v, rng);
    }
    let mut text = v.to_string();
    match rng.u32(..8) {
        0 => {
            // A cut on a char boundary (the presets' notes hold non-ASCII text).
            let mut k = rng.usize(..=text.len());
            while !text.is_char_boundary(k) {
                k -= 1;
            }
            text.truncate(k);
        }
        1 if !text.is_empty() => {
            let mut bytes = text.into_bytes();
            let k = rng.usize(..bytes.len());
            let replacements = b"{}[],:\"0e-.9x \\";
            bytes[k] = replacements[rng.usize(..replacements.len())];
            text = String::from_utf8_lossy(&bytes).into_owned();
        }
        _ => {}
    }
    // `from_str` rejects some cuts on a char boundary; the text stays valid UTF-8.
    text
}

/// A vector of `n` numbers inside `range`, often at its edges.
fn in_range(n: usize, range: ranges::Range, rng: &mut fastrand::Rng) -> Vec<f64> {
    (0..n)
        .map(|_| match rng.u32(..6) {
            0 => range.max,
            1 => -range.max,
            2 => 0.0,
            _ => (rng.f64() * 2.0 - 1.0) * range.max.min(10.0),
        })
        .collect()
}

/// Every computation of the core on `model`, at arguments the JS API accepts;
/// IK's answers must report what forward kinematics measures.
fn compute_everything(model: &Model, rng: &mut fastrand::Rng) {
    let n = model.dof();
    let mut data = Data::new(model);
    let q = in_range(n, ranges::JOINT_VALUES, rng);
    let qd = in_range(n, ranges::JOINT_VELOCITIES, rng);
    let qdd = in_range(n, ranges::JOINT_ACCELERATIONS, rng);
    let tau = in_range(n, ranges::JOINT_TORQUES, rng);
    forward_kinematics(model, &mut data, &q);
    jacobian(model, &mut data, &q);
    let tip = Wrench {
        force: glam::DVec3::from_slice(&in_range(3, ranges::FORCES, rng)),
        moment: glam::DVec3::from_slice(&in_range(3, ranges::MOMENTS, rng)),
    };
    dynamics::rnea_with_wrench(model, &mut data, &q, &qd, &qdd, tip);
    let _ = dynamics::rnea_breakdown(model, &mut data, &q, &qd, &qdd, tip);
    dynamics::mass_matrix(model, &mut data, &q);
    dynamics::gravity(model, &mut data, &q);
    let _ = dynamics::forward_dynamics(model, &mut data, &q, &qd, &tau);
    let _ = dynamics::kinetic_energy(model, &q, &qd);
    let _ = dynamics::potential_energy(model, &q);
    // IK at a point near the arm, in every mode, with few restarts.
    let position = glam::DVec3::from_slice(&in_range(3, ranges::POSITIONS, rng)) * 1e-6;
    for mode in [
        TargetMode::Pose,
        TargetMode::PositionAxis,
        TargetMode::Position,
    ] {
        let target = Target::new(mode, position, glam::DMat3::IDENTITY);
        let options = IkOptions {
            max_restarts: 2,
            ..IkOptions::default()
        };
        if let Ok(answer) = ik::solve(model, &target, &options) {
            let measured = errors(model, &target, &answer.q);
            if measured.0.is_finite() && measured.1.is_finite() {
                assert_eq!(
                    (answer.position_error, answer.orientation_error),
                    measured,
                    "IK reports other errors than forward kinematics measures"
                );
            }
            if answer.status == Status::Reached {
                assert!(
                    measured.0 <= options.position_tolerance
                        && measured.1 <= options.orientation_tolerance
                );
            }
        }
    }
}

#[test]
fn the_model_loader_and_the_core_never_panic_on_mutated_models() {
    let run = Run::from_env();
    let (mut accepted, mut refused) = (0, 0);
    let count = run.cases(1, 3000, |n, rng| {
        let text = mutated_model(rng);
        let outcome = catch_unwind(AssertUnwindSafe(|| match Model::from_json(&text) {
            Err(e) => {
                assert!(!e.to_string().is_empty(), "an empty message");
                false
            }
            Ok(model) => {
                // What is accepted saves, and loads again as the same model.
                let saved = model.to_json();
                let again = Model::from_json(&saved).expect("a saved model loads");
                assert_eq!(
                    again.to_json(),
                    saved,
                    "save -> load -> save changed the text"
                );
                compute_everything(&model, rng);
                true
            }
        }));
        match outcome {
            Ok(true) => accepted += 1,
            Ok(false) => refused += 1,
            Err(_) => panic!(
                "finding: case {n} (LITTLERA_FUZZ_SEED={} LITTLERA_FUZZ_CASE={n}), input:\n{text}",
                run.seed
            ),
        }
    });
    println!("{count} mutated models: {accepted} accepted, {refused} refused");
    // (A run cut short by the time cap may see too few to say.)
    if count >= 1000 {
        assert!(
            accepted > 0 && refused > 0,
            "the mutations should give both"
        );
    }
}

#[test]
fn the_numeric_solver_reaches_whatever_the_closed_form_reaches() {
    let run = Run::from_env();
    let mut compared = 0;
    let count = run.cases(2, 2000, |n, rng| {
        let (name, mode) = [("littlera", TargetMode::PositionAxis), ("puma560", TargetMode::Pose)][rng.usize(..2)];
        let arm = preset(name).expect("a preset");
        let q: Vec<f64> = arm.limits().map(|(lo, hi)| lo + (hi - lo) * rng.f64()).collect();
        let seed: Vec<f64> = arm.limits().map(|(lo, hi)| lo + (hi - lo) * rng.f64()).collect();
        let target = Target::from_pose(mode, &arm, &q);
        let random_seed = rng.u64(..1 << 53);
        let options = |solver| IkOptions {
            solver,
            seed: Some(seed.clone()),
            random_seed,
            ..IkOptions::default()
        };
        let closed = ik::solve(&arm, &target, &options(Solver::Closed)).expect("valid");
        if closed.status != Status::Reached {
            return;
        }
        compared += 1;
        let numeric = ik::solve(&arm, &target, &options(Solver::Numeric)).expect("valid");
        assert_eq!(
            numeric.status,
            Status::Reached,
            "finding: case {n} (LITTLERA_FUZZ_SEED={} LITTLERA_FUZZ_CASE={n}): {name} {} target from q = {q:?}, seed {seed:?}: {numeric:?}",
            run.seed,
            mode.name()
        );
    });
    println!("{count} targets, {compared} reached in closed form, every one numerically too");
}
