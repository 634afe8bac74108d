//! Simulation under control: energy conservation, tracking, set points, force
//! control, statics, and the spec's checks, against closed forms and identities.
//!
//! The long runs (5 s at fine steps) are what the bounds are stated for;
//! the whole file takes about 12 s of one core in a debug build.

mod common;

use common::{assert_all_close, assert_close, random_q, random_vec, rng};
use glam::{DMat3, DVec3};
use littlera::dynamics::{gravity, kinetic_energy, mass_matrix, rnea_with_wrench, Wrench};
use littlera::kinematics::{statics, tool_pose};
use littlera::model::presets::{preset, PRESETS};
use littlera::simulation::{
    simulate, Controller, EventKind, FrictionSpec, Gains, Hybrid, Impedance, Integrator, Payload,
    Reference, Simulation, Spec, StopsSpec, Wall, WarningKind,
};
use littlera::trajectory::{plan, Motion, Spec as Plan};
use littlera::transforms::trans_x;
use littlera::{Convention, Data, Joint, JointType, Link, Model};

// ---- Counting allocations on this thread (tests/common/counting.rs). ----

#[path = "common/counting.rs"]
mod counting;
use counting::allocations;

#[global_allocator]
static COUNTING: counting::Counting = counting::Counting;

// ---- Helpers ----

/// A quintic rest-to-rest move from `a` to `b` over `duration` s (Craig (7.19)),
/// as issue 12's trajectory spec: 101 samples.
fn quintic_plan(a: &[f64], b: &[f64], duration: f64) -> Plan {
    Plan::new(Motion::quintic(a.to_vec(), b.to_vec(), duration))
}

/// That quintic as a reference, planned when the run starts.
fn quintic(a: &[f64], b: &[f64], duration: f64) -> Reference {
    Reference::Trajectory(Box::new(quintic_plan(a, b, duration)))
}

/// LittleRA under computed torque (wn = 20) along a quintic through most of its
/// joints' ranges, 2 s, then 0.5 s holding the end.
fn littlera_quintic_spec() -> Spec {
    let a = [0.0, 0.3, -0.5, 0.2, 0.0];
    let b = [1.2, 1.5, -1.6, 1.0, 1.5];
    let mut spec = Spec::new(Controller::ComputedTorque(Gains::default()));
    spec.reference = quintic(&a, &b, 2.0);
    spec.duration = Some(2.5);
    spec
}

/// A passive run: no controller, friction or stops, from `from` for `duration` s.
fn passive(arm: &Model, from: &[f64], duration: f64, integrator: Integrator) -> Simulation {
    let mut spec = Spec::new(Controller::None);
    spec.from = Some(from.to_vec());
    spec.duration = Some(duration);
    spec.stops = None;
    spec.friction.enabled = false;
    spec.integrator = integrator;
    simulate(arm, &spec).expect("a valid passive spec")
}

/// The middle of each joint's range, plus 0.3: a pose the presets swing from
/// without a singularity at the start.
fn swing_pose(arm: &Model) -> Vec<f64> {
    arm.limits().map(|(lo, hi)| 0.5 * (lo + hi) + 0.3).collect()
}

/// A one-joint pendulum in the vertical x-y plane: mass `m` at `l` along the
/// link (horizontal at q = 0, hanging at -pi/2), gravity -y, limits `lower..2`.
fn pendulum(m: f64, l: f64, lower: f64) -> Model {
    let joint = Joint {
        kind: JointType::Revolute,
        lower,
        upper: 2.0,
        ..Joint::default()
    };
    let link = Link {
        mass: m,
        com: DVec3::new(l, 0.0, 0.0),
        inertia: DMat3::from_diagonal(DVec3::new(1e-4, 0.01, 0.01)),
    };
    Model::new(
        "pendulum",
        Convention::Modified,
        vec![joint],
        vec![link],
        trans_x(l),
        DVec3::new(0.0, -9.81, 0.0),
    )
    .expect("a valid pendulum")
}

/// The planar 2R arm's joint values that put its tool at `(x, y)`, elbow down.
fn planar_ik(x: f64, y: f64) -> Vec<f64> {
    // Links of 1 m: cos q2 = (x^2 + y^2 - 2) / 2.
    let c2: f64 = (x * x + y * y - 2.0) / 2.0;
    let q2 = -c2.acos();
    let q1 = y.atan2(x) - q2.sin().atan2(1.0 + q2.cos());
    vec![q1, q2]
}

// ---- Passive energy conservation (issue 13's bounds) ----

/// A passive arm (no friction, no torque, no stops) keeps its energy: PUMA 560 at
/// 1 ms with RK4 over 5 s within 1e-7 of the energy that moved (the issue's
/// reference simulation: 1.2e-8).
#[test]
fn puma_keeps_its_energy_at_1ms() {
    let arm = preset("puma560").unwrap();
    let run = passive(&arm, &swing_pose(&arm), 5.0, Integrator::Rk4 { step: 1e-3 });
    eprintln!("puma560 rk4 1 ms: drift {:.2e}", run.energy_drift);
    assert!(run.energy_drift < 1e-7, "drift {:e}", run.energy_drift);
    assert!(run.energy_drift > 0.0, "the drift is measured");
    // The arm really moved: it fell from rest.
    let kinetic = kinetic_energy(&arm, run.row(&run.q, 2500), run.row(&run.qd, 2500));
    assert!(kinetic > 1.0, "kinetic energy at 2.5 s: {kinetic} J");
    assert!(run.warnings.is_empty(), "{:?}", run.warnings);
}

/// LittleRA's light wrist needs small steps: the drift over 5 s at 1, 0.5 and
/// 0.2 ms (the reference: 5.5e-5, 1.3e-6, 7.8e-8), and halving the step
/// cuts it by at least 10x (RK4 is fourth order).
#[test]
fn littlera_energy_drift_falls_with_the_step() {
    let arm = preset("littlera").unwrap();
    let from = swing_pose(&arm);
    let drift = |h: f64| passive(&arm, &from, 5.0, Integrator::Rk4 { step: h }).energy_drift;
    let (d1, d05, d025, d02) = (drift(1e-3), drift(5e-4), drift(2.5e-4), drift(2e-4));
    eprintln!(
        "littlera rk4: 1 ms {d1:.2e}, 0.5 ms {d05:.2e}, 0.25 ms {d025:.2e}, 0.2 ms {d02:.2e}"
    );
    assert!(d1 < 1e-4, "1 ms: {d1:e}");
    assert!(d05 < 5e-6, "0.5 ms: {d05:e}");
    assert!(d02 < 2e-7, "0.2 ms: {d02:e}");
    assert!(d1 / d05 >= 10.0, "1 -> 0.5 ms: x{}", d1 / d05);
    assert!(d05 / d025 >= 10.0, "0.5 -> 0.25 ms: x{}", d05 / d025);
}

/// Adaptive RK45 at rtol 1e-10 keeps every preset within 1e-6.
#[test]
fn rk45_keeps_every_preset_within_1e_6() {
    for name in PRESETS {
        let arm = preset(name).unwrap();
        let rk45 = Integrator::Rk45 {
            rtol: 1e-10,
            atol: 1e-10,
            max_step: f64::INFINITY,
        };
        let run = passive(&arm, &swing_pose(&arm), 5.0, rk45);
        eprintln!(
            "{name} rk45 rtol 1e-10: drift {:.2e}, {} steps, {} rejected",
            run.energy_drift, run.steps, run.rejected_steps
        );
        assert!(
            run.energy_drift < 1e-6,
            "{name}: drift {:e}",
            run.energy_drift
        );
    }
}

/// Semi-implicit Euler's energy error stays bounded (it is symplectic), where
/// explicit RK4 at a step too long for the arm drifts, and is flagged.
#[test]
fn a_coarse_step_is_flagged() {
    let arm = preset("littlera").unwrap();
    let from = swing_pose(&arm);
    let coarse = passive(&arm, &from, 2.0, Integrator::Rk4 { step: 1e-2 });
    assert!(
        coarse
            .warnings
            .iter()
            .any(|w| w.kind == WarningKind::EnergyDrift),
        "{:?}",
        coarse.warnings
    );
    let fine = passive(&arm, &from, 2.0, Integrator::Rk4 { step: 1e-3 });
    assert!(fine.warnings.is_empty(), "{:?}", fine.warnings);
}

// ---- Computed torque ----

/// With the exact model, the error from a set-point offset obeys
/// `edd + 2 wn edot + wn^2 e = 0`: `e(t) = e0 (1 + wn t) exp(-wn t)`, critically
/// damped (Craig 10.4's error equation).
#[test]
fn computed_torque_error_decays_as_the_closed_form() {
    let arm = preset("littlera").unwrap();
    let goal = [0.3, 0.5, -0.4, 0.2, 0.1];
    let wn = 15.0;
    let mut spec = Spec::new(Controller::ComputedTorque(Gains::Frequency {
        natural_frequency: wn,
        damping: 1.0,
    }));
    spec.from = Some(vec![0.0; 5]);
    spec.reference = Reference::SetPoint(goal.to_vec());
    spec.duration = Some(1.0);
    let run = simulate(&arm, &spec).unwrap();
    for k in [50, 100, 200, 500, 1000] {
        let t = run.t[k];
        let shape = (1.0 + wn * t) * (-wn * t).exp();
        for i in 0..5 {
            let e = run.row(&run.error, k)[i];
            assert_close(e, goal[i] * shape, 1e-9, &format!("e[{i}] at {t} s"));
        }
    }
}

/// Computed torque with the exact model tracks a quintic to 1e-6 rad with
/// continuous control (RK4, 1 ms); with a 1 kHz zero-order hold to 1e-3 rad
/// (the reference: 1.6e-4 at wn = 20), and the error falls as the rate
/// rises.
#[test]
fn computed_torque_tracks_a_quintic() {
    let arm = preset("littlera").unwrap();
    let spec = littlera_quintic_spec();
    let continuous = simulate(&arm, &spec).unwrap();
    let e = continuous.max_error_from(0);
    eprintln!("computed torque, continuous: {e:.2e} rad");
    assert!(e <= 1e-6, "continuous: {e:e}");
    // The start is the reference's, at rest.
    assert_eq!(
        continuous.row(&continuous.q, 0),
        &[0.0, 0.3, -0.5, 0.2, 0.0]
    );
    assert!(continuous.row(&continuous.qd, 0).iter().all(|v| *v == 0.0));
    let held = |rate: f64| {
        let mut s = spec.clone();
        s.control_rate = Some(rate);
        s.integrator = Integrator::Rk4 { step: 1e-4 };
        s.output_step = Some(1e-3);
        simulate(&arm, &s).unwrap().max_error_from(0)
    };
    let (e1, e2, e5) = (held(1000.0), held(2000.0), held(5000.0));
    eprintln!(
        "computed torque, zero-order hold: 1 kHz {e1:.2e}, 2 kHz {e2:.2e}, 5 kHz {e5:.2e} rad"
    );
    assert!(e1 <= 1e-3, "1 kHz: {e1:e}");
    assert!(e1 > e2 && e2 > e5, "{e1:e} {e2:e} {e5:e}");
    assert!(e1 > 10.0 * e, "the hold costs accuracy");
}

/// A payload the controller does not know of spoils computed torque's tracking.
#[test]
fn a_payload_mismatch_costs_computed_torque_its_edge() {
    let arm = preset("littlera").unwrap();
    let mut spec = littlera_quintic_spec();
    let exact = simulate(&arm, &spec).unwrap().max_error_from(0);
    spec.payload = Some(Payload {
        mass: 0.1,
        com: DVec3::ZERO,
    });
    let wrong = simulate(&arm, &spec).unwrap();
    let e = wrong.max_error_from(0);
    eprintln!(
        "computed torque with an unknown 0.1 kg payload: {e:.2e} rad (exact model {exact:.1e})"
    );
    assert!(e > 1e-3 && e > 1000.0 * exact, "{e:e} vs {exact:e}");
    // The plant carries the payload: its energy is the heavier arm's.
    let plant = littlera::simulation::payload::with_payload(
        &arm,
        &Payload {
            mass: 0.1,
            com: DVec3::ZERO,
        },
    )
    .unwrap();
    let (q, qd) = (wrong.row(&wrong.q, 1000), wrong.row(&wrong.qd, 1000));
    let energy = kinetic_energy(&plant, q, qd) + littlera::dynamics::potential_energy(&plant, q);
    assert_close(wrong.energy[1000], energy, 1e-12, "plant energy");
}

// ---- PD and PD plus gravity ----

/// PD plus gravity compensation reaches a set point with zero steady-state error
/// (LittleRA and the PUMA).
#[test]
fn pd_gravity_reaches_the_set_point() {
    for name in ["littlera", "puma560"] {
        let arm = preset(name).unwrap();
        let n = arm.dof();
        let from = vec![0.0; n];
        let goal: Vec<f64> = (0..n).map(|i| 0.4 - 0.15 * i as f64).collect();
        let mut spec = Spec::new(Controller::PdGravity(Gains::default()));
        spec.from = Some(from);
        spec.reference = Reference::SetPoint(goal);
        spec.duration = Some(3.0);
        let run = simulate(&arm, &spec).unwrap();
        let e = run.max_error_from(run.len() - 1);
        eprintln!("{name} pd-gravity: error at 3 s {e:.2e} rad");
        assert!(e < 1e-6, "{name}: {e:e}");
        assert!(run.warnings.is_empty(), "{name}: {:?}", run.warnings);
    }
}

/// PD alone on a one-joint pendulum settles where `kp e = m g l cos(q)`: the
/// steady-state error that `m g l / kp` predicts for small angles.
#[test]
fn pd_alone_sags_by_m_g_l_over_kp() {
    let (m, l, kp) = (1.0, 0.5, 50.0);
    let arm = pendulum(m, l, -2.0);
    let mut spec = Spec::new(Controller::Pd(Gains::Direct {
        kp: vec![kp],
        kd: None,
        damping: 1.0,
    }));
    spec.from = Some(vec![0.0]);
    spec.reference = Reference::SetPoint(vec![0.0]);
    spec.duration = Some(5.0);
    let run = simulate(&arm, &spec).unwrap();
    let e = run.error[run.len() - 1];
    // The exact equilibrium: kp e = m g l cos(-e), by Newton's method.
    let mgl = m * 9.81 * l;
    let mut exact = mgl / kp;
    for _ in 0..20 {
        exact -= (kp * exact - mgl * exact.cos()) / (kp + mgl * exact.sin());
    }
    eprintln!(
        "pd pendulum: e = {e:.9} rad, exact {exact:.9}, m g l / kp = {:.9}",
        mgl / kp
    );
    assert_close(e, exact, 1e-9, "steady-state error");
    assert_close(e, mgl / kp, 1e-3, "m g l / kp");
}

/// A payload the controller does not know of leaves PD plus gravity with the
/// error that balances the unknown weight: `kp e = g_plant(q) - g_model(q)`.
#[test]
fn pd_gravity_with_an_unknown_payload_sags_by_its_weight() {
    let arm = preset("puma560").unwrap();
    let payload = Payload {
        mass: 2.0,
        com: DVec3::ZERO,
    };
    let goal = vec![0.2, -0.5, 0.3, 0.0, 0.4, 0.0];
    let mut spec = Spec::new(Controller::PdGravity(Gains::Direct {
        kp: vec![400.0, 400.0, 200.0, 20.0, 20.0, 20.0],
        kd: None,
        damping: 1.0,
    }));
    spec.from = Some(goal.clone());
    spec.reference = Reference::SetPoint(goal.clone());
    spec.payload = Some(payload);
    spec.duration = Some(4.0);
    let run = simulate(&arm, &spec).unwrap();
    let k = run.len() - 1;
    let q = run.row(&run.q, k);
    let plant = littlera::simulation::payload::with_payload(&arm, &payload).unwrap();
    let g_plant = gravity(&plant, &mut Data::new(&plant), q).to_vec();
    let g_model = gravity(&arm, &mut Data::new(&arm), q).to_vec();
    let kp = [400.0, 400.0, 200.0, 20.0, 20.0, 20.0];
    for i in 0..6 {
        let e = run.row(&run.error, k)[i];
        assert_close(
            kp[i] * e,
            g_plant[i] - g_model[i],
            1e-7,
            &format!("joint {i}"),
        );
    }
    assert!(run.max_error_from(k) > 1e-3, "the payload is felt");
}

// ---- The drive, the stops, friction ----

/// A torque limit clips the drive's torque, and the run says when.
#[test]
fn saturation_clips_and_is_reported() {
    let arm = preset("littlera").unwrap();
    let mut spec = Spec::new(Controller::ComputedTorque(Gains::Frequency {
        natural_frequency: 30.0,
        damping: 1.0,
    }));
    spec.from = Some(vec![0.0; 5]);
    spec.reference = Reference::SetPoint(vec![0.0, 1.0, -1.0, 0.0, 0.0]);
    spec.torque_limit = Some(vec![1.0, 0.8, 0.5, 0.2, 0.1]);
    spec.duration = Some(2.0);
    let run = simulate(&arm, &spec).unwrap();
    for k in 0..run.len() {
        let (c, a) = (run.row(&run.tau_commanded, k), run.row(&run.tau_applied, k));
        for i in 0..5 {
            let limit = [1.0, 0.8, 0.5, 0.2, 0.1][i];
            assert!(a[i].abs() <= limit, "joint {i} at sample {k}");
            assert_eq!(a[i], c[i].clamp(-limit, limit));
        }
    }
    let start = run
        .events
        .iter()
        .find(|e| e.kind == EventKind::SaturationStart)
        .expect("a saturation event");
    assert_eq!(start.t, 0.0);
    assert!(run
        .events
        .iter()
        .any(|e| e.kind == EventKind::SaturationEnd));
    // Saturated, it is slower than unsaturated, but it still gets there.
    assert!(run.max_error_from(run.len() - 1) < 1e-4);
}

/// A pendulum dropped onto its stop (at -1 rad, above where it would hang)
/// bounces off it at e^-2 of its speed (a critically damped stop lets go where
/// its damper would pull, at `wn t = 2`), each bounce smaller, then rests past
/// the limit by the stop's spring deflection, `m g l cos(q) / k`. The run reports
/// each time it meets and leaves the stop.
#[test]
fn a_joint_bounces_then_rests_on_its_stop() {
    let (m, l) = (1.0, 0.5);
    let arm = pendulum(m, l, -1.0);
    let mut spec = Spec::new(Controller::None);
    spec.from = Some(vec![0.0]);
    spec.duration = Some(3.0);
    spec.integrator = Integrator::Rk4 { step: 1e-4 };
    spec.friction.enabled = false;
    // A stop stiff enough (wn = 1000 rad/s, 2 ms of contact) that gravity barely
    // acts during the bounce.
    spec.stops = Some(StopsSpec {
        natural_frequency: 1000.0,
        damping: 1.0,
    });
    let run = simulate(&arm, &spec).unwrap();
    let kinds: Vec<EventKind> = run.events.iter().map(|e| e.kind).collect();
    use EventKind::{LimitStopEnter as Enter, LimitStopLeave as Leave};
    assert!(kinds.len() % 2 == 1 && kinds.len() <= 7, "{:?}", run.events);
    for (k, kind) in kinds.iter().enumerate() {
        assert_eq!(
            *kind,
            if k % 2 == 0 { Enter } else { Leave },
            "{:?}",
            run.events
        );
    }
    assert_eq!((run.events[0].joint, run.events[0].value), (Some(0), -1.0));
    // Speeds as the joint meets and leaves the stop (samples every 1 ms).
    let speed_at = |t: f64| run.qd[(t / 1e-3).round() as usize].abs();
    let (impact, exit) = (speed_at(run.events[0].t), speed_at(run.events[1].t));
    eprintln!(
        "stop: impact {impact:.3} rad/s, exit {exit:.3} rad/s, ratio {:.4}",
        exit / impact
    );
    assert_close(exit / impact, (-2.0f64).exp(), 0.01, "restitution");
    // At rest: the stiffness (1 / (M^-1)_11) wn^2, for one joint M wn^2.
    let q = run.q[run.len() - 1];
    let inertia = mass_matrix(&arm, &mut Data::new(&arm), &[0.0])[0];
    let deflection = m * 9.81 * l * q.cos() / (inertia * 1000.0 * 1000.0);
    assert_close(q, -1.0 - deflection, 1e-9, "resting angle");
}

/// Friction takes energy out, and the energy balance still closes: the work
/// friction does is what the arm loses.
#[test]
fn friction_takes_energy_out_and_the_balance_closes() {
    let arm = pendulum(1.0, 0.5, -2.0);
    let mut spec = Spec::new(Controller::None);
    spec.from = Some(vec![0.5]);
    spec.duration = Some(5.0);
    spec.stops = None;
    spec.friction = FrictionSpec {
        viscous: Some(vec![0.5]),
        coulomb: Some(vec![0.2]),
        ..FrictionSpec::default()
    };
    let run = simulate(&arm, &spec).unwrap();
    let end = run.len() - 1;
    let lost = run.energy[0] - run.energy[end];
    assert!(lost > 0.1, "energy lost {lost}");
    assert_close(run.work[end], -lost, 1e-6 * lost, "work = energy change");
    assert!(run.energy_drift < 1e-6, "drift {:e}", run.energy_drift);
    // It comes to rest at the bottom (within the Coulomb band's creep).
    assert!(run.qd[end].abs() < 0.01, "qd {}", run.qd[end]);
}

// ---- Zero-order hold ----

/// Held torques change only at the control samples, also when the control
/// period is no multiple of the step (300 Hz against 1 ms).
#[test]
fn a_zero_order_hold_changes_only_at_its_samples() {
    let arm = preset("planar2r").unwrap();
    let mut spec = Spec::new(Controller::PdGravity(Gains::default()));
    spec.from = Some(vec![0.0, 0.0]);
    spec.reference = Reference::SetPoint(vec![0.5, -0.5]);
    spec.control_rate = Some(300.0);
    spec.output_step = Some(1e-3);
    spec.duration = Some(1.0);
    let run = simulate(&arm, &spec).unwrap();
    for k in 1..run.len() {
        let changed = run.row(&run.tau_commanded, k) != run.row(&run.tau_commanded, k - 1);
        // A sample at j / 300 s falls in (t[k-1], t[k]].
        let (j0, j1) = (
            (run.t[k - 1] * 300.0 + 1e-9).floor(),
            (run.t[k] * 300.0 + 1e-9).floor(),
        );
        assert_eq!(changed, j1 > j0, "sample {k} at {} s", run.t[k]);
    }
    assert!(run.max_error_from(run.len() - 1) < 1e-3);
}

// ---- Force: statics, the wall, impedance, hybrid ----

/// Statics: `tau = J^T F` equals Newton-Euler at rest with the tip wrench, less
/// gravity, on every preset.
#[test]
fn statics_equal_newton_euler_at_rest() {
    let mut r = rng(13);
    for name in PRESETS {
        let arm = preset(name).unwrap();
        let n = arm.dof();
        let mut data = Data::new(&arm);
        for _ in 0..20 {
            let q = random_q(&arm, &mut r);
            let f = random_vec(3, 20.0, &mut r);
            let m = random_vec(3, 2.0, &mut r);
            let tip = Wrench {
                force: DVec3::new(f[0], f[1], f[2]),
                moment: DVec3::new(m[0], m[1], m[2]),
            };
            let z = vec![0.0; n];
            let with = rnea_with_wrench(&arm, &mut data, &q, &z, &z, tip).to_vec();
            let g = gravity(&arm, &mut data, &q).to_vec();
            let mut tau = vec![0.0; n];
            statics(&arm, &mut data, &q, tip, &mut tau);
            let want: Vec<f64> = with.iter().zip(&g).map(|(a, b)| a - b).collect();
            assert_all_close(&tau, &want, 1e-10, name);
        }
    }
}

/// The planar arm's tool pressed on a wall by impedance control: at rest the
/// contact force is the wall's stiffness times the penetration, and the
/// impedance's spring times how far the target lies behind the tool.
#[test]
fn impedance_against_a_wall_balances_two_springs() {
    let arm = preset("planar2r").unwrap();
    let wall = Wall {
        point: DVec3::new(1.2, 0.0, 0.0),
        normal: DVec3::new(-1.0, 0.0, 0.0),
        stiffness: 5e3,
        damping: 20.0,
    };
    let k = 400.0;
    let target = DVec3::new(1.25, -0.3, 0.0);
    let mut spec = Spec::new(Controller::Impedance(Impedance {
        stiffness: Some(DVec3::splat(k)),
        target: Some(target),
        ..Impedance::default()
    }));
    spec.from = Some(planar_ik(1.1, -0.3));
    spec.wall = Some(wall);
    spec.duration = Some(3.0);
    let run = simulate(&arm, &spec).unwrap();
    let end = run.len() - 1;
    let f = DVec3::from_slice(&run.contact_force[3 * end..]);
    let p = DVec3::from_slice(&run.tool[3 * end..]);
    let penetration = p.x - 1.2;
    eprintln!("impedance on the wall: force {f}, tool {p}, penetration {penetration:e} m");
    assert!(run.events.iter().any(|e| e.kind == EventKind::ContactMade));
    assert!(penetration > 0.0);
    assert_close(
        f.length(),
        wall.stiffness * penetration,
        1e-6,
        "wall: k delta",
    );
    assert_close(f.x, -k * (target.x - p.x), 1e-6, "impedance: K e");
    // Along the wall the tool reaches its target.
    assert_close(p.y, target.y, 1e-6, "y");
}

/// Hybrid position/force control of the planar arm on a wall (Craig 11.6): it
/// holds the commanded normal force within 1 % once settled, while the tool
/// moves along the wall.
#[test]
fn hybrid_control_holds_the_force_while_moving() {
    let arm = preset("planar2r").unwrap();
    let wall = Wall::new(DVec3::new(1.2, 0.0, 0.0), DVec3::new(-1.0, 0.0, 0.0));
    let force = 10.0;
    let (a, b) = (planar_ik(1.2, -0.5), planar_ik(1.2, 0.3));
    let mut spec = Spec::new(Controller::Hybrid(Hybrid {
        force,
        ..Hybrid::default()
    }));
    spec.reference = quintic(&a, &b, 2.0);
    spec.wall = Some(wall);
    spec.duration = Some(2.5);
    let run = simulate(&arm, &spec).unwrap();
    let mut worst: f64 = 0.0;
    for k in 500..run.len() {
        let f = DVec3::from_slice(&run.contact_force[3 * k..3 * k + 3]);
        worst = worst.max((f.length() - force).abs() / force);
    }
    let y = |k: usize| run.tool[3 * k + 1];
    eprintln!(
        "hybrid: worst force error after 0.5 s {:.2e}; tool y {:.3} -> {:.3}",
        worst,
        y(0),
        y(run.len() - 1)
    );
    assert!(worst < 0.01, "force error {worst}");
    assert_close(
        y(run.len() - 1),
        0.3,
        1e-4,
        "the tool reaches the end along the wall",
    );
    assert!(
        (y(1000) - y(0)).abs() > 0.3,
        "it moves along the wall while pressing"
    );
}

// ---- Allocation ----

/// A run allocates at its set-up only: as many allocations for 0.2 s as for 2 s,
/// whatever the controller, integrator or hold.
#[test]
fn steps_allocate_nothing() {
    let arm = preset("planar2r").unwrap();
    let wall = Wall::new(DVec3::new(1.2, 0.0, 0.0), DVec3::new(-1.0, 0.0, 0.0));
    let (a, b) = (planar_ik(1.2, -0.5), planar_ik(1.2, 0.3));
    let mut specs = Vec::new();
    let mut spec = Spec::new(Controller::Hybrid(Hybrid {
        force: 5.0,
        ..Hybrid::default()
    }));
    spec.reference =
        Reference::from(&plan(&arm, &mut Data::new(&arm), &quintic_plan(&a, &b, 2.0)).unwrap());
    spec.wall = Some(wall);
    specs.push(spec.clone());
    spec.controller = Controller::PdGravity(Gains::default());
    spec.control_rate = Some(300.0);
    spec.friction.coulomb = Some(vec![0.1, 0.1]);
    specs.push(spec.clone());
    spec.controller = Controller::ComputedTorque(Gains::default());
    spec.integrator = Integrator::rk45();
    spec.payload = Some(Payload {
        mass: 0.5,
        com: DVec3::ZERO,
    });
    specs.push(spec);
    for spec in specs {
        let count = |duration: f64| {
            let mut s = spec.clone();
            s.duration = Some(duration);
            allocations(|| {
                let run = simulate(&arm, &s).unwrap();
                assert!(run.completed && run.len() > 100);
            })
        };
        let (short, long) = (count(0.2), count(2.0));
        assert_eq!(
            short,
            long,
            "{}: allocations in 0.2 s and 2 s",
            spec.controller.kind()
        );
    }
}

// ---- The spec's checks ----

/// Bad specs are errors that name the field.
#[test]
fn bad_specs_name_their_field() {
    let arm = preset("littlera").unwrap();
    let err = |f: &dyn Fn(&mut Spec)| {
        let mut spec = Spec::new(Controller::ComputedTorque(Gains::default()));
        spec.duration = Some(1.0);
        f(&mut spec);
        simulate(&arm, &spec).unwrap_err()
    };
    assert!(err(&|s| s.duration = Some(-1.0)).starts_with("spec.duration: must be"));
    assert!(err(&|s| s.duration = None).starts_with("spec.duration: missing"));
    assert!(err(&|s| s.from = Some(vec![0.0; 3])).starts_with("spec.from: 3 entries"));
    assert!(err(&|s| s.integrator = Integrator::Rk4 { step: 0.0 }).starts_with("spec.step:"));
    assert!(err(&|s| s.integrator = Integrator::Rk4 { step: 1e-9 }).contains("at most"));
    assert!(err(&|s| s.control_rate = Some(f64::NAN)).starts_with("spec.controlRate:"));
    assert!(err(&|s| s.controller = Controller::Pd(Gains::Direct {
        kp: vec![1.0, 1.0, -1.0, 1.0, 1.0],
        kd: None,
        damping: 1.0
    }))
    .starts_with("spec.controller.kp[2]: must be >= 0"));
    assert!(
        err(&|s| s.controller = Controller::Hybrid(Hybrid::default())).contains("needs a wall")
    );
    assert!(err(&|s| s.wall = Some(Wall::new(DVec3::ZERO, DVec3::ZERO)))
        .starts_with("spec.wall.normal: must not be zero"));
    assert!(err(&|s| s.reference = Reference::Samples {
        t: vec![0.0, 1.0, 1.0],
        q: vec![0.0; 15],
        qd: vec![0.0; 15],
        qdd: vec![0.0; 15]
    })
    .starts_with("spec.reference.t[2]: must be later"));
    assert!(err(&|s| s.reference = Reference::Samples {
        t: vec![0.0, 1.0],
        q: vec![0.0; 9],
        qd: vec![0.0; 10],
        qdd: vec![0.0; 10]
    })
    .starts_with("spec.reference.q: 9 numbers"));
    assert!(err(&|s| s.payload = Some(Payload {
        mass: -1.0,
        com: DVec3::ZERO
    }))
    .starts_with("spec.payload.mass"));
    assert!(
        err(&|s| s.torque_limit = Some(vec![1.0, 1.0, 0.0, 1.0, 1.0]))
            .starts_with("spec.torqueLimit[2]")
    );
}

/// A target out of reach pulls the planar arm into its stretched-out
/// singularity, where a Cartesian law would ask for unbounded forces: the run
/// says so, and the damped law goes on, the arm stretched towards the target.
#[test]
fn a_task_space_law_warns_at_a_singularity_and_goes_on() {
    let arm = preset("planar2r").unwrap();
    let mut spec = Spec::new(Controller::Impedance(Impedance {
        stiffness: Some(DVec3::splat(50.0)),
        target: Some(DVec3::new(3.0, 0.0, 0.0)),
        ..Impedance::default()
    }));
    spec.from = Some(planar_ik(1.5, 0.2));
    spec.duration = Some(3.0);
    let run = simulate(&arm, &spec).unwrap();
    let kinds: Vec<WarningKind> = run.warnings.iter().map(|w| w.kind).collect();
    assert_eq!(kinds, [WarningKind::Singular]);
    assert!(run.completed);
    let end = run.len() - 1;
    let p = DVec3::from_slice(&run.tool[3 * end..]);
    assert!(p.length() > 1.99 && p.y.abs() < 0.01, "tool at {p}");
}

/// A run that blows up is an answer with a warning, not an error: a wall far
/// too stiff for the step.
#[test]
fn a_run_that_blows_up_stops_with_a_warning() {
    let arm = preset("planar2r").unwrap();
    let mut spec = Spec::new(Controller::PdGravity(Gains::default()));
    spec.from = Some(planar_ik(1.1, -0.3));
    spec.reference = Reference::SetPoint(planar_ik(1.3, -0.3));
    spec.wall = Some(Wall {
        stiffness: 1e9,
        ..Wall::new(DVec3::new(1.2, 0.0, 0.0), DVec3::new(-1.0, 0.0, 0.0))
    });
    spec.duration = Some(1.0);
    let run = simulate(&arm, &spec).unwrap();
    let kinds: Vec<WarningKind> = run.warnings.iter().map(|w| w.kind).collect();
    assert!(!run.completed, "{kinds:?}");
    assert_eq!(
        kinds[..2],
        [WarningKind::StepTooCoarse, WarningKind::Diverged]
    );
    assert!(
        run.warnings[0].message.contains("the wall's contact"),
        "{}",
        run.warnings[0].message
    );
    assert!(run.len() < 1001 && run.t.iter().all(|t| t.is_finite()));
}

/// Unscaled gains of 64 N m/rad ring LittleRA's light wrist at thousands of
/// rad/s (its last joint's inertia about its axis is 6.5e-6 kg m^2): a 1 ms step
/// is flagged, naming the controller, and so is a 20 Hz hold; the same loop with
/// gains scaled by the joints' inertias (naturalFrequency) is not.
#[test]
fn fast_loops_are_flagged() {
    let arm = preset("littlera").unwrap();
    let mut spec = Spec::new(Controller::Pd(Gains::Direct {
        kp: vec![64.0; 5],
        kd: Some(vec![0.0; 5]),
        damping: 1.0,
    }));
    spec.from = Some(vec![0.0, 0.5, -0.5, 0.3, 0.0]);
    spec.duration = Some(0.05);
    let run = simulate(&arm, &spec).unwrap();
    let message = &run.warnings.first().expect("a step warning").message;
    eprintln!("{message}");
    assert!(message.starts_with("spec.step: 0.001 s is more than a tenth of the fastest period"));
    assert!(message.contains("the controller's loop"));
    // The wrist alone: sqrt(64 / m_5), its inertia with the others free.
    let omega: f64 = message
        .split(" rad/s)")
        .next()
        .and_then(|head| head.rsplit(' ').next())
        .and_then(|x| x.parse().ok())
        .expect("the frequency in the message");
    let wrist = (64.0f64 / 6.5e-6).sqrt();
    assert!(
        omega >= 0.999 * wrist && omega < 2.0 * wrist,
        "{omega} rad/s"
    );
    let mut scaled = spec.clone();
    scaled.controller = Controller::Pd(Gains::default());
    assert!(simulate(&arm, &scaled).unwrap().warnings.is_empty());
    scaled.controller = Controller::ComputedTorque(Gains::default());
    scaled.control_rate = Some(20.0);
    let run = simulate(&arm, &scaled).unwrap();
    assert_eq!(run.warnings.len(), 1, "{:?}", run.warnings);
    assert_eq!(run.warnings[0].kind, WarningKind::ControlRateTooLow);
}

/// A trajectory spec (issue 12's) is a reference: planned when the run starts,
/// the same as its planned samples, and its errors named under spec.reference.
#[test]
fn a_trajectory_spec_is_a_reference() {
    let arm = preset("littlera").unwrap();
    let motion = quintic_plan(
        &[0.0, 0.3, -0.5, 0.2, 0.0],
        &[0.6, 0.9, -1.0, 0.6, 0.5],
        1.0,
    );
    let mut spec = Spec::new(Controller::ComputedTorque(Gains::default()));
    spec.reference = Reference::Trajectory(Box::new(motion.clone()));
    let run = simulate(&arm, &spec).unwrap();
    assert_eq!(run.len(), 1001, "until the trajectory ends");
    assert!(run.max_error_from(0) < 1e-6);
    let planned = plan(&arm, &mut Data::new(&arm), &motion).unwrap();
    spec.reference = Reference::from(&planned);
    assert_eq!(simulate(&arm, &spec).unwrap().q, run.q);
    let mut bad = motion;
    if let Motion::Quintic { duration, .. } = &mut bad.motion {
        *duration = -1.0;
    }
    spec.reference = Reference::Trajectory(Box::new(bad));
    let e = simulate(&arm, &spec).unwrap_err();
    assert!(e.starts_with("spec.reference.duration:"), "{e}");
}

/// A reference shorter than the run holds its last sample, at rest.
#[test]
fn a_short_reference_holds_its_last_sample() {
    let arm = preset("planar2r").unwrap();
    let mut spec = Spec::new(Controller::ComputedTorque(Gains::default()));
    spec.reference = Reference::Trajectory(Box::new(
        quintic_plan(&[0.0, 0.0], &[0.5, 0.5], 0.5).with_samples(11),
    ));
    spec.duration = Some(1.5);
    let run = simulate(&arm, &spec).unwrap();
    assert_eq!(run.len(), 1501);
    let end = run.len() - 1;
    let q = run.row(&run.q, end);
    assert_all_close(q, &[0.5, 0.5], 1e-6, "held");
    assert_all_close(
        &run.tool_reference[3 * end..],
        &tool_pose(&arm, &[0.5, 0.5]).translation.to_array(),
        1e-12,
        "the reference's tool",
    );
}

/// The Control panel's run is the core's (`page_state::Control::run_spec`, what
/// `arm.simulateControl` and lesson 5 run): RK4 at 1 ms, samples every 5 ms, 0.5 s
/// after a quintic moving joints 2 and 3 by 30° in 1.5 s; with the wall, a plane
/// half way between the ends' tool points facing the start. Its `summary()` is the
/// series' own extremes: the worst error is the largest |q_r - q|, the final row
/// the last, the contact force's peak the largest |F|.
#[test]
fn the_control_panels_run_and_its_summary() {
    use littlera::page_state::control::{self, Control};
    let arm = preset("littlera").unwrap();
    let home = vec![0.0, 0.3, -0.4, 0.2, 0.0];
    let choices = Control::default();
    let spec = choices.run_spec(&arm, None, &home).unwrap();
    assert_eq!(spec.duration, Some(2.0));
    assert_eq!(spec.output_step, Some(control::OUTPUT_STEP));
    assert!(spec.wall.is_none() && spec.payload.is_none());
    let run = simulate(&arm, &spec).unwrap();
    assert!(run.completed);
    let s = run.summary();
    assert_eq!(s.samples, run.len());
    assert_close(s.t_end, 2.0, 1e-12, "t_end");
    let n = arm.dof();
    let mut worst = 0.0f64;
    for k in 0..run.len() {
        for e in run.row(&run.error, k) {
            worst = worst.max(e.abs());
        }
    }
    assert_eq!(s.worst.value, worst);
    assert_eq!(s.worst.value, s.worst_error[s.worst.joint]);
    assert!(
        worst > 0.0 && worst < 1e-3,
        "computed torque with the exact model: {worst} rad"
    );
    assert_eq!(s.final_error, run.row(&run.error, run.len() - 1));
    assert_eq!(s.max_contact, 0.0, "no wall");
    // The reference ends where the default move takes joints 2 and 3.
    let end = run.row(&run.q, run.len() - 1);
    let sixth = std::f64::consts::PI / 6.0;
    let want = [0.0, 0.3 + sixth, -0.4 - sixth, 0.2, 0.0];
    for i in 0..n {
        let reference = end[i] + s.final_error[i];
        assert_close(reference, want[i], 1e-9, &format!("q_r[{i}] at the end"));
    }
    // With the wall and impedance control: the wall half way, facing the start, pushed on.
    let pushing = Control {
        controller: "impedance".into(),
        wall: true,
        ..Control::default()
    };
    let spec = pushing.run_spec(&arm, None, &home).unwrap();
    let wall = spec.wall.expect("a wall");
    let a = tool_pose(&arm, &home).translation;
    let b = tool_pose(&arm, &want).translation;
    assert_close(
        (wall.point - (a + b) / 2.0).length(),
        0.0,
        1e-12,
        "half way",
    );
    assert_close(
        wall.normal.dot((a - b).normalize()),
        1.0,
        1e-12,
        "facing the start",
    );
    assert_eq!(
        (wall.stiffness, wall.damping),
        (control::WALL_STIFFNESS, control::WALL_DAMPING)
    );
    let run = simulate(&arm, &spec).unwrap();
    let s = run.summary();
    let (mut peak, mut when) = (0.0f64, 0.0);
    for k in 0..run.len() {
        let f = DVec3::from_slice(&run.contact_force[3 * k..3 * k + 3]).length();
        if f > peak {
            (peak, when) = (f, run.t[k]);
        }
    }
    assert!(peak > 0.1, "the tool pushes on the wall: {peak} N");
    assert_eq!((s.max_contact, s.max_contact_t), (peak, when));
}
