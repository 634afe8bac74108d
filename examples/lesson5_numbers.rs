//! Every number lesson 5 ("Controlling LittleRA", web/lessons/*/05-control.html)
//! quotes, computed by the kit's simulation (`littlera::simulation`), as JSON.
//!
//! `cargo run --example lesson5_numbers` prints it; `scripts/lessons/build.py` reads
//! it (through `kitnumbers.control()`), and `make test-lessons` fails when the
//! committed lesson quotes a number the kit no longer gives.
//!
//! Each run is the one a lesson figure's widget makes: the Control panel's spec
//! (`page_state::Control::spec`, which `arm.simulateControl` runs): RK4 at 1 ms, samples every 5 ms, the
//! reference's duration plus 0.5 s, the gains from the natural frequency and damping
//! ratio, a payload at the tool origin, and the wall half way along the tool's path,
//! facing the start, 2000 N/m and 20 N s/m. So the figures' status lines show the
//! numbers the text quotes. Joint values in degrees where the text gives degrees
//! (`_deg`), else SI: rad, N m, N, m, s.

use std::f64::consts::PI;

use glam::DVec3;
use littlera::dynamics::{gravity, mass_matrix};
use littlera::kinematics::{jacobian, tool_pose};
use littlera::model::presets::littlera;
use littlera::simulation::payload::with_payload;
use littlera::simulation::{
    simulate, Controller, Gains, Impedance, Payload, Reference, Simulation, Spec, Wall,
};
use littlera::trajectory::{plan, Motion, Spec as Plan};
use littlera::{Data, Model};
use serde_json::{json, Value};

const DEG: f64 = PI / 180.0;
// The Control panel's run, as the core makes it for the panel (page_state::control):
// its step, sample spacing, settling time and wall.
use littlera::page_state::control::{self as panel, OUTPUT_STEP, SETTLE, STEP, WALL_STIFFNESS};

fn rad(q_deg: &[f64]) -> Vec<f64> {
    q_deg.iter().map(|x| x * DEG).collect()
}

/// The gains a widget's `wn` and `zeta` give (the kit's default: critically damped).
fn frequency(wn: f64) -> Gains {
    Gains::Frequency {
        natural_frequency: wn,
        damping: 1.0,
    }
}

/// The quintic the figures follow, as the Control panel passes it: an
/// `arm.trajectory` spec planned when the run starts.
fn quintic(from: &[f64], to: &[f64], duration: f64) -> Reference {
    Reference::Trajectory(Box::new(Plan::new(Motion::quintic(
        from.to_vec(),
        to.to_vec(),
        duration,
    ))))
}

/// The largest difference between computed torque's commanded torques along `run`
/// and the inverse dynamics of its reference (lesson 4's torques, `arm.trajectory`),
/// at the reference's samples, N m: zero when the model is exact and the error stays 0.
fn torque_against_inverse_dynamics(arm: &Model, reference: &Reference, run: &Simulation) -> f64 {
    let Reference::Trajectory(spec) = reference else {
        unreachable!("a planned reference")
    };
    let m = plan(arm, &mut Data::new(arm), spec).expect("a plannable quintic");
    (0..m.len())
        .map(|j| {
            let k = (m.t[j] / OUTPUT_STEP).round() as usize;
            assert!((run.t[k] - m.t[j]).abs() < 1e-9, "a common sample");
            m.row(&m.tau, j)
                .iter()
                .zip(run.row(&run.tau_commanded, k))
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max)
        })
        .fold(0.0, f64::max)
}

/// The Control panel's spec along the quintic (`page_state::Control::spec`, what
/// `arm.simulateControl` runs), with `controller` in place of the panel's choice
/// (the lesson also runs gains the panel does not offer).
fn panel_spec(
    arm: &Model,
    controller: Controller,
    from: &[f64],
    to: &[f64],
    duration: f64,
) -> Spec {
    let choices = littlera::page_state::Control::default();
    let mut spec = choices.spec(arm, &quintic(from, to, duration), (from, to), duration);
    spec.controller = controller;
    spec
}

/// The panel's wall (`page_state::control::wall`): half way from the start's tool
/// point to the end's, facing the start.
fn panel_wall(arm: &Model, from: &[f64], to: &[f64]) -> Wall {
    panel::wall(arm, from, to).expect("the ends' tool points differ")
}

fn run(arm: &Model, spec: &Spec) -> Simulation {
    let r = simulate(arm, spec).expect("a valid spec");
    assert!(r.completed, "the run completed");
    r
}

/// What a run's status line and table show (`Simulation::summary`, the panel's
/// own), and more: the last row, the warnings and the events.
fn summary(r: &Simulation) -> Value {
    let s = r.summary();
    let last = r.len() - 1;
    json!({
        "worst": s.worst.value,
        "worst_joint": s.worst.joint + 1,
        "worst_t": s.worst.t,
        "worst_per_joint": s.worst_error,
        "final_error": s.final_error,
        "final_q": r.row(&r.q, last),
        "tau_worst": s.worst_tau_commanded,
        "max_contact": s.max_contact,
        "samples": s.samples,
        "t_end": s.t_end,
        "warnings": r.warnings.iter().map(|w| w.message.clone()).collect::<Vec<_>>(),
        "events": r.events.iter().map(|e| e.message(None)).collect::<Vec<_>>(),
    })
}

/// `M(q)`, row-major.
fn mass(arm: &Model, q: &[f64]) -> Vec<f64> {
    mass_matrix(arm, &mut Data::new(arm), q).to_vec()
}

/// `g(q)`.
fn gravity_at(arm: &Model, q: &[f64]) -> Vec<f64> {
    gravity(arm, &mut Data::new(arm), q).to_vec()
}

/// Solves `a x = b` (a square, row-major) by Gaussian elimination with partial pivoting.
fn solve(a: &[f64], b: &[f64]) -> Vec<f64> {
    let n = b.len();
    let mut m: Vec<Vec<f64>> = (0..n)
        .map(|i| {
            let mut row = a[i * n..(i + 1) * n].to_vec();
            row.push(b[i]);
            row
        })
        .collect();
    for c in 0..n {
        let p = (c..n)
            .max_by(|x, y| m[*x][c].abs().total_cmp(&m[*y][c].abs()))
            .expect("rows");
        m.swap(c, p);
        for r in c + 1..n {
            let f = m[r][c] / m[c][c];
            for k in c..=n {
                m[r][k] -= f * m[c][k];
            }
        }
    }
    let mut x = vec![0.0; n];
    for r in (0..n).rev() {
        let s: f64 = (r + 1..n).map(|k| m[r][k] * x[k]).sum();
        x[r] = (m[r][n] - s) / m[r][r];
    }
    x
}

/// PD's resting error along a set point `q_r`: `kp_i e_i = g_i(q_r - e)` (Craig 9.7's
/// steady-state error, `e = f_dist / kp`, with gravity as the disturbance), by
/// fixed-point iteration from `e = kp^-1 g(q_r)`.
fn pd_rest(arm: &Model, kp: &[f64], q_r: &[f64]) -> Vec<f64> {
    let n = q_r.len();
    let mut e = vec![0.0; n];
    for _ in 0..200 {
        let q: Vec<f64> = (0..n).map(|i| q_r[i] - e[i]).collect();
        let g = gravity_at(arm, &q);
        e = (0..n).map(|i| g[i] / kp[i]).collect();
    }
    e
}

/// Computed torque's resting error with a payload only the plant carries: at rest
/// the plant needs `g_plant(q)` and the law gives `M(q) kp e + g(q)` (its own model's
/// `M` and `g`), so `e = M(q)^-1 (g_plant(q) - g(q)) / kp`, by fixed-point iteration.
fn computed_torque_rest(arm: &Model, plant: &Model, kp: f64, q_r: &[f64]) -> Vec<f64> {
    let n = q_r.len();
    let mut e = vec![0.0; n];
    for _ in 0..200 {
        let q: Vec<f64> = (0..n).map(|i| q_r[i] - e[i]).collect();
        let (gp, g) = (gravity_at(plant, &q), gravity_at(arm, &q));
        let dg: Vec<f64> = (0..n).map(|i| (gp[i] - g[i]) / kp).collect();
        e = solve(&mass(arm, &q), &dg);
    }
    e
}

/// The impedance controller's stiffness along the base's x, y, z: `wn^2` times the
/// tool's apparent mass in each direction at the start, `m_a = 1 / (J_v M^-1
/// J_v^T)_aa` (src/simulation/control/impedance.rs), N/m.
fn impedance_stiffness(arm: &Model, q0: &[f64], wn: f64) -> [f64; 3] {
    let n = q0.len();
    let mut data = Data::new(arm);
    jacobian(arm, &mut data, q0);
    let jv: Vec<[f64; 3]> = data.jacobian.iter().map(|c| [c[0], c[1], c[2]]).collect();
    let m = mass(arm, q0);
    let mut k = [0.0; 3];
    for (a, ka) in k.iter_mut().enumerate() {
        let row: Vec<f64> = (0..n).map(|i| jv[i][a]).collect();
        let minv_row = solve(&m, &row);
        let lambda_inv: f64 = (0..n).map(|i| row[i] * minv_row[i]).sum();
        *ka = wn * wn / lambda_inv;
    }
    k
}

/// Impedance control into the panel's wall (`stiffness` N/m) along the quintic
/// `from` to `to`: the run, and the balance at its end (the contact force against
/// the wall's spring and against the controller's).
fn wall_push(
    arm: &Model,
    (from, to): (&[f64], &[f64]),
    duration: f64,
    wn: f64,
    stiffness: f64,
) -> Value {
    let wall = Wall {
        stiffness,
        ..panel_wall(arm, from, to)
    };
    let mut s = panel_spec(
        arm,
        Controller::Impedance(Impedance {
            natural_frequency: wn,
            damping: 1.0,
            ..Impedance::default()
        }),
        from,
        to,
        duration,
    );
    s.wall = Some(wall);
    let push = run(arm, &s);
    let last = push.len() - 1;
    let at = |series: &[f64]| DVec3::from_slice(&series[3 * last..3 * last + 3]);
    let (f, p, x_d) = (
        at(&push.contact_force),
        at(&push.tool),
        at(&push.tool_reference),
    );
    let n = wall.unit_normal();
    let k = impedance_stiffness(arm, from, wn);
    // The controller's compliance along the wall's normal, n^T K^-1 n, m/N.
    let compliance = n.x * n.x / k[0] + n.y * n.y / k[1] + n.z * n.z / k[2];
    // How far the tool's reference lies behind the wall, m.
    let depth = (wall.point - x_d).dot(n);
    let touch = push
        .events
        .iter()
        .find(|e| e.kind == littlera::simulation::EventKind::ContactMade)
        .map(|e| e.t);
    let rates = push
        .row(&push.qd, last)
        .iter()
        .fold(0.0f64, |a, b| a.max(b.abs()));
    json!({
        "wn": wn,
        "wall_stiffness": stiffness,
        "run": summary(&push),
        "touch_t": touch,
        "force": f.to_array(),
        "force_size": f.length(),
        "tool": p.to_array(),
        "target": x_d.to_array(),
        "penetration": (wall.point - p).dot(n),
        "depth": depth,
        "stiffness_xyz": k,
        "stiffness_normal": 1.0 / compliance,
        "spring_force": (DVec3::from_array(k) * (x_d - p)).to_array(),
        // The two springs in series along the normal: f = depth / (1/k_wall + n^T K^-1 n).
        "series_force": depth / (1.0 / wall.stiffness + compliance),
        "final_max_rate": rates,
    })
}

fn main() {
    let arm = littlera();
    // Lesson 4's lift, in 1 s: the shoulder and elbow move against gravity.
    let from_deg = [0.0, 70.0, -120.0, 40.0, 0.0];
    let to_deg = [60.0, 20.0, -40.0, 10.0, 30.0];
    let duration = 1.0;
    let (from, to) = (rad(&from_deg), rad(&to_deg));
    let wn = 20.0;
    let ct_kp = wn * wn;

    // The gains from wn = 20 rad/s, zeta = 1 (src/simulation/control/gains.rs).
    let m0 = mass(&arm, &from);
    let diag: Vec<f64> = (0..5).map(|i| m0[i * 5 + i]).collect();
    let kp_pd: Vec<f64> = diag.iter().map(|m| m * wn * wn).collect();
    let kd_pd: Vec<f64> = diag.iter().map(|m| 2.0 * wn * m).collect();
    let m_end = mass(&arm, &to);

    let spec = |c: Controller| panel_spec(&arm, c, &from, &to, duration);
    let longer = |c: Controller| {
        let mut s = spec(c);
        s.duration = Some(duration + 5.0);
        s
    };
    let pd = run(&arm, &spec(Controller::Pd(frequency(wn))));
    let pdg = run(&arm, &spec(Controller::PdGravity(frequency(wn))));
    let ct_spec = spec(Controller::ComputedTorque(frequency(wn)));
    let ct = run(&arm, &ct_spec);
    // Held 5 s longer: PD settles on its predicted sag, PD plus gravity on the goal.
    let pd_long = run(&arm, &longer(Controller::Pd(frequency(wn))));
    let pdg_long = run(&arm, &longer(Controller::PdGravity(frequency(wn))));
    let g_end = gravity_at(&arm, &to);

    // A 50 g payload at the tool (lesson 3's load) that the controller's model lacks.
    let payload = Payload {
        mass: 0.05,
        com: DVec3::ZERO,
    };
    let plant = with_payload(&arm, &payload).expect("a valid plant");
    let loaded = |c: Controller, long: bool| {
        let mut s = if long { longer(c) } else { spec(c) };
        s.payload = Some(payload);
        run(&arm, &s)
    };
    let ct_load = loaded(Controller::ComputedTorque(frequency(wn)), false);
    let ct_load_long = loaded(Controller::ComputedTorque(frequency(wn)), true);
    let pdg_load = loaded(Controller::PdGravity(frequency(wn)), false);
    let pdg_load_long = loaded(Controller::PdGravity(frequency(wn)), true);
    let gp_end = gravity_at(&plant, &to);

    // Pushing on a wall: a short reach of the forearm, in the arm's plane at q1 = 30 deg.
    let reach_from_deg = [30.0, 60.0, -90.0, 20.0, 0.0];
    let reach_to_deg = [30.0, 40.0, -60.0, 20.0, 0.0];
    let (reach_from, reach_to) = (rad(&reach_from_deg), rad(&reach_to_deg));
    let reach = (reach_from.as_slice(), reach_to.as_slice());
    let wall = panel_wall(&arm, &reach_from, &reach_to);
    let reach_tool = |q: &[f64]| (tool_pose(&arm, q).translation * 1000.0).to_array();

    let out = json!({
        "from_deg": from_deg,
        "to_deg": to_deg,
        "duration": duration,
        "settle": SETTLE,
        "output_step": OUTPUT_STEP,
        "step": STEP,
        "wn": wn,
        "gains": {
            "mass_diagonal": diag,
            "kp_pd": kp_pd,
            "kd_pd": kd_pd,
            "kp_ct": ct_kp,
            "kd_ct": 2.0 * wn,
            // Computed torque's joint stiffness at rest, M(q) kp: its diagonal at the end.
            "ct_stiffness_end": (0..5).map(|i| m_end[i * 5 + i] * ct_kp).collect::<Vec<_>>(),
        },
        "pd": summary(&pd),
        "pd_gravity": summary(&pdg),
        "computed_torque": summary(&ct),
        "pd_long": summary(&pd_long),
        "pd_gravity_long": summary(&pdg_long),
        "pd_predicted_rest": pd_rest(&arm, &kp_pd, &to),
        "ct_torque_vs_inverse_dynamics": torque_against_inverse_dynamics(&arm, &ct_spec.reference, &ct),
        "gravity_end": g_end,
        "payload": {
            "mass": payload.mass,
            "computed_torque": summary(&ct_load),
            "computed_torque_long": summary(&ct_load_long),
            "pd_gravity": summary(&pdg_load),
            "pd_gravity_long": summary(&pdg_load_long),
            "computed_torque_predicted_rest": computed_torque_rest(&arm, &plant, ct_kp, &to),
            "gravity_gap_end": (0..5).map(|i| gp_end[i] - g_end[i]).collect::<Vec<_>>(),
        },
        "wall": {
            "from_deg": reach_from_deg,
            "to_deg": reach_to_deg,
            "duration": duration,
            "start_tool_mm": reach_tool(&reach_from),
            "end_tool_mm": reach_tool(&reach_to),
            "point": wall.point.to_array(),
            "normal": wall.unit_normal().to_array(),
            "stiffness": wall.stiffness,
            "damping": wall.damping,
            "soft": wall_push(&arm, reach, duration, wn, WALL_STIFFNESS),
            "stiff": wall_push(&arm, reach, duration, 2.0 * wn, WALL_STIFFNESS),
            // The kit's default wall, 1e4 N/m (not the panel's): an exercise's answer.
            "hard_wall": wall_push(&arm, reach, duration, wn, littlera::simulation::wall::DEFAULT_WALL_STIFFNESS),
        },
    });
    println!("{}", serde_json::to_string_pretty(&out).expect("JSON"));
}
