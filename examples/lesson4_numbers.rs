//! Every number lesson 4 ("The torques along a motion", web/lessons/*/04-motion.html)
//! quotes, computed by the kit's trajectories (`littlera::trajectory`), as JSON.
//!
//! `cargo run --example lesson4_numbers` prints it; `scripts/lessons/build.py` reads
//! it (through `kitnumbers.motion()`), and `make test-lessons` fails when the
//! committed lesson quotes a number the kit no longer gives. Joint values in
//! degrees, lengths in mm, torques in N m, times in s.

use std::f64::consts::PI;

use littlera::kinematics::tool_pose;
use littlera::model::presets::littlera;
use littlera::trajectory::{plan, Motion, Pose, Spec, Status, Trajectory};
use littlera::{Data, Model};
use serde_json::{json, Value};

const DEG: f64 = PI / 180.0;
/// Samples of every motion here (both ends counted): 1 ms apart over 1 s.
const SAMPLES: usize = 1001;

fn rad(q_deg: &[f64]) -> Vec<f64> {
    q_deg.iter().map(|x| x * DEG).collect()
}

fn planned(model: &Model, motion: Motion) -> Trajectory {
    let mut spec = Spec::new(motion);
    spec.samples = SAMPLES;
    let mut data = Data::new(model);
    let m = plan(model, &mut data, &spec).expect("a plannable motion");
    assert_eq!(m.status, Status::Ok, "{:?}", m.warnings);
    m
}

/// The largest |x| of joint `j` along `m` in `values` (samples x dof), and when.
fn peak(m: &Trajectory, values: &[f64], j: usize) -> Value {
    let (k, x) = (0..m.len())
        .map(|k| (k, m.row(values, k)[j]))
        .max_by(|a, b| a.1.abs().total_cmp(&b.1.abs()))
        .expect("samples");
    json!({ "value": x, "t": m.t[k] })
}

/// Peaks of joint `j`: its acceleration (deg/s^2), torque, and the torque's parts.
fn peaks(m: &Trajectory, j: usize) -> Value {
    let qdd: Vec<f64> = m.qdd.iter().map(|x| x / DEG).collect();
    json!({
        "qdd_deg_s2": peak(m, &qdd, j),
        "tau": peak(m, &m.tau, j),
        "inertial": peak(m, &m.tau_inertial, j),
        "coriolis": peak(m, &m.tau_coriolis, j),
        "gravity": peak(m, &m.tau_gravity, j),
        // The jump of the torque in the first sample step: the cubic's starts
        // with a jump of acceleration, the quintic's does not.
        "tau_start": m.row(&m.tau, 0)[j],
        "tau_at_rest": m.row(&m.tau_gravity, 0)[j],
    })
}

/// The largest distance of the tool's samples from the segment between its ends, mm.
fn off_line_mm(m: &Trajectory) -> Value {
    let p = |k: usize| glam::DVec3::from_slice(&m.tool[3 * k..3 * k + 3]);
    let (a, b) = (p(0), p(m.len() - 1));
    let d = (b - a).normalize();
    let (k, off) = (0..m.len())
        .map(|k| {
            let r = p(k) - a;
            (k, (r - d * r.dot(d)).length())
        })
        .max_by(|x, y| x.1.total_cmp(&y.1))
        .expect("samples");
    json!({ "mm": off * 1000.0, "t": m.t[k], "length_mm": (b - a).length() * 1000.0 })
}

/// The fastest joint speed of `m`, deg/s, and which joint (1-based).
fn fastest_joint(m: &Trajectory) -> Value {
    let (i, x) = (0..m.len() * m.dof)
        .map(|i| (i % m.dof, m.qd[i].abs() / DEG))
        .max_by(|a, b| a.1.total_cmp(&b.1))
        .expect("samples");
    json!({ "joint": i + 1, "deg_s": x })
}

fn main() {
    let arm = littlera();
    // A lift: from the upper arm leaning forward and the forearm folded, to the
    // lessons' pose B, in 1 s (fast enough for the motion's own terms to show).
    let from_deg = [0.0, 70.0, -120.0, 40.0, 0.0];
    let to_deg = [60.0, 20.0, -40.0, 10.0, 30.0];
    let (from, to) = (rad(&from_deg), rad(&to_deg));
    let duration = 0.5;
    let cubic = planned(
        &arm,
        Motion::Cubic {
            from: from.clone(),
            to: to.clone(),
            duration,
            from_velocity: None,
            to_velocity: None,
        },
    );
    let quintic = planned(&arm, Motion::quintic(from.clone(), to.clone(), duration));
    // The gravity share of joint 2's torque along the quintic: |g| / |tau| at each
    // sample, and the smallest; the mean of each part's size.
    let j = 1;
    let share: Vec<f64> = (0..quintic.len())
        .map(|k| {
            let g = quintic.row(&quintic.tau_gravity, k)[j];
            let tau = quintic.row(&quintic.tau, k)[j];
            g.abs() / (g.abs() + (tau - g).abs())
        })
        .collect();
    let (k_min, min_share) = share
        .iter()
        .copied()
        .enumerate()
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .expect("samples");
    let mean = |v: &[f64], jj: usize| {
        (0..quintic.len())
            .map(|k| quintic.row(v, k)[jj].abs())
            .sum::<f64>()
            / quintic.len() as f64
    };
    // The same move slowed to 2 s: the motion's terms fall as 1/T^2, gravity's stay.
    let slow = planned(&arm, Motion::quintic(from.clone(), to.clone(), 2.0));

    // A Cartesian line between the same two poses' tool poses, against the
    // joint-space quintic: the tool's path, and what the joints do.
    let end = tool_pose(&arm, &to);
    let start = tool_pose(&arm, &from);
    let line = planned(
        &arm,
        Motion::Line {
            from: from.clone(),
            to: Pose {
                position: end.translation,
                rotation: Some(end.matrix3),
            },
            duration: 2.0,
        },
    );
    let line_end_error_deg: Vec<f64> = line
        .row(&line.q, line.len() - 1)
        .iter()
        .zip(&to)
        .map(|(a, b)| (a - b) / DEG)
        .collect();

    let out = json!({
        "from_deg": from_deg,
        "to_deg": to_deg,
        "duration": duration,
        "samples": SAMPLES,
        "start_tool_mm": (start.translation * 1000.0).to_array(),
        "end_tool_mm": (end.translation * 1000.0).to_array(),
        "cubic": peaks(&cubic, j),
        "quintic": peaks(&quintic, j),
        "cubic_all": (0..5).map(|i| peaks(&cubic, i)).collect::<Vec<_>>(),
        "quintic_all": (0..5).map(|i| peaks(&quintic, i)).collect::<Vec<_>>(),
        "gravity_share": {
            "joint": j + 1,
            "min": min_share,
            "min_t": quintic.t[k_min],
            "start": share[0],
            "mean_gravity": mean(&quintic.tau_gravity, j),
            "mean_inertial": mean(&quintic.tau_inertial, j),
            "mean_coriolis": mean(&quintic.tau_coriolis, j),
        },
        "slow": { "duration": 2.0, "peaks": peaks(&slow, j) },
        "line": {
            "duration": 2.0,
            "joint_space_off_line": off_line_mm(&slow),
            "line_off_line": off_line_mm(&line),
            "fastest_joint_line": fastest_joint(&line),
            "fastest_joint_quintic": fastest_joint(&slow),
            "end_error_deg": line_end_error_deg,
            "max_orientation_error_deg": line.orientation_error.iter().fold(0.0f64, |a, x| a.max(*x)) / DEG,
            "min_manipulability": line.manipulability.iter().fold(f64::INFINITY, |a, x| a.min(*x)),
            "peaks": peaks(&line, j),
        },
    });
    println!("{}", serde_json::to_string_pretty(&out).expect("JSON"));
}
