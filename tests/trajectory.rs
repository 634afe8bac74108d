//! Trajectories (Craig chapter 7) and the dynamics along them: boundary
//! conditions met exactly, limits respected and reported, Cartesian paths on
//! their curves (or stopped honestly), torques equal to Newton-Euler's at every
//! sample, energy conserved, and no allocation per sample.

mod common;

use common::{assert_all_close, assert_close, random_q, random_vec, rng};
use glam::{DMat3, DVec3};
use littlera::dynamics::{
    coriolis, gravity, kinetic_energy, mass_matrix, potential_energy, rnea, rnea_split, Quantity,
    TorqueSplit,
};
use littlera::kinematics::{jacobian, tool_pose};
use littlera::model::presets::{preset, PRESETS};
use littlera::trajectory::polynomial::Segments;
use littlera::trajectory::{
    plan, plan_into, JointProfile, Limits, Motion, Pose, Spec, Status, Trajectory, ViaVelocities,
    WarningKind,
};
use littlera::{Data, Model};

// ---- Counting allocations on this thread (tests/common/counting.rs), for the
// allocation-free check. ----

#[path = "common/counting.rs"]
mod counting;
use counting::allocations;

#[global_allocator]
static COUNTING: counting::Counting = counting::Counting;

// ---- Helpers. ----

/// A quintic from `from` to `to`, at rest at both ends.
fn quintic(from: &[f64], to: &[f64], duration: f64) -> Motion {
    Motion::quintic(from.to_vec(), to.to_vec(), duration)
}

/// A pose and a motion from it for each preset: a start inside the limits,
/// away from singularities, and an end a few tenths of a radian away.
fn move_of(arm: &Model) -> (Vec<f64>, Vec<f64>) {
    let from: Vec<f64> = arm
        .limits()
        .enumerate()
        .map(|(i, (lo, hi))| lo + (hi - lo) * (0.3 + 0.07 * i as f64))
        .collect();
    let to = from
        .iter()
        .enumerate()
        .map(|(i, x)| x + if i % 2 == 0 { 0.2 } else { -0.2 })
        .collect();
    (from, to)
}

/// The line from where `from` puts the tool to the tool pose at `to`.
fn line_between(arm: &Model, from: &[f64], to: &[f64], duration: f64) -> Motion {
    let end = tool_pose(arm, to);
    Motion::Line {
        from: from.to_vec(),
        to: Pose {
            position: end.translation,
            rotation: Some(end.matrix3),
        },
        duration,
    }
}

/// `integral f dt` over the samples by Simpson's rule (with Simpson's 3/8 rule on
/// the last three intervals when their number is odd).
fn simpson(t: &[f64], f: &[f64]) -> f64 {
    let n = t.len() - 1;
    let h = (t[n] - t[0]) / n as f64;
    let (even, tail) = if n % 2 == 0 { (n, 0) } else { (n - 3, 3) };
    let mut sum = 0.0;
    for k in (0..even).step_by(2) {
        sum += h / 3.0 * (f[k] + 4.0 * f[k + 1] + f[k + 2]);
    }
    if tail == 3 {
        let k = even;
        sum += 3.0 * h / 8.0 * (f[k] + 3.0 * f[k + 1] + 3.0 * f[k + 2] + f[k + 3]);
    }
    sum
}

/// Per-sample sums of a joint quantity times qd, over the joints.
fn dot_qd(tr: &Trajectory, values: &[f64]) -> Vec<f64> {
    (0..tr.len())
        .map(|k| {
            tr.row(values, k)
                .iter()
                .zip(tr.row(&tr.qd, k))
                .map(|(a, b)| a * b)
                .sum()
        })
        .collect()
}

/// The largest entry's size.
fn largest(v: &[f64]) -> f64 {
    v.iter().fold(0.0_f64, |m, x| m.max(x.abs()))
}

// ---- The split of the torques, one pass. ----

/// The presets, and LittleRA mounted on a wall: its base turned and lifted, so
/// gravity is not along frame {0}'s z.
fn arms() -> Vec<Model> {
    let mut arms: Vec<Model> = PRESETS.iter().map(|name| preset(name).unwrap()).collect();
    let wall = glam::DAffine3::from_rotation_translation(
        glam::DQuat::from_rotation_y(1.3),
        DVec3::new(0.2, -0.1, 0.8),
    );
    let mounted = preset("littlera").unwrap().with_base(wall).unwrap();
    arms.push(mounted);
    arms
}

#[test]
fn one_pass_splits_the_torques_into_m_qdd_c_qd_and_g_and_measures_the_energies() {
    for (k, arm) in arms().into_iter().enumerate() {
        let name = &arm.name.clone();
        let n = arm.dof();
        let mut data = Data::new(&arm);
        let mut r = rng(500 + k as u64);
        for _ in 0..20 {
            let q = random_q(&arm, &mut r);
            let qd = random_vec(n, 2.0, &mut r);
            let qdd = random_vec(n, 3.0, &mut r);
            let mut split = TorqueSplit::default();
            rnea_split(&arm, &mut data, &q, &qd, &qdd, &mut split);
            let sum = data.tau.clone();
            let tool = data.tool.translation;
            let tau = rnea(&arm, &mut data, &q, &qd, &qdd).to_vec();
            let scale = 1.0 + largest(&tau);
            let tol = 1e-12 * scale;
            assert_all_close(&sum, &tau, tol, &format!("{name} tau"));
            let g = gravity(&arm, &mut data, &q).to_vec();
            assert_all_close(&split.gravity[..n], &g, tol, &format!("{name} g"));
            let c = coriolis(&arm, &mut data, &q, &qd).to_vec();
            assert_all_close(&split.coriolis[..n], &c, tol, &format!("{name} C qd"));
            let m = mass_matrix(&arm, &mut data, &q).to_vec();
            let mqdd: Vec<f64> = (0..n)
                .map(|i| (0..n).map(|j| m[i * n + j] * qdd[j]).sum())
                .collect();
            assert_all_close(&split.inertial[..n], &mqdd, tol, &format!("{name} M qdd"));
            assert_close(split.kinetic, kinetic_energy(&arm, &q, &qd), tol, "T");
            assert_close(split.potential, potential_energy(&arm, &q), tol, "U");
            jacobian(&arm, &mut data, &q);
            assert!((tool - data.tool.translation).length() < 1e-14);
            for row in 0..3 {
                let v: f64 = (0..n).map(|j| data.jacobian[j][row] * qd[j]).sum();
                assert_close(split.tool_velocity[row], v, tol, "tool velocity");
            }
        }
    }
}

// ---- Boundary conditions, exactly. ----

#[test]
fn quintic_and_cubic_meet_their_end_conditions_exactly() {
    let arm = preset("littlera").unwrap();
    let mut data = Data::new(&arm);
    let from = vec![0.1, 0.3, -0.7, 0.2, 0.0];
    let to = vec![0.9, 1.3, -1.9, 0.6, 1.1];
    let v0 = vec![0.1, -0.2, 0.3, 0.0, 0.05];
    let v1 = vec![-0.3, 0.1, 0.0, 0.2, -0.1];
    let a0 = vec![0.5, 0.0, -0.4, 0.1, 0.3];
    let a1 = vec![0.0, -0.6, 0.2, 0.3, -0.2];
    let spec = Spec::new(Motion::Quintic {
        from: from.clone(),
        to: to.clone(),
        duration: 1.7,
        from_velocity: Some(v0.clone()),
        to_velocity: Some(v1.clone()),
        from_acceleration: Some(a0.clone()),
        to_acceleration: Some(a1.clone()),
    })
    .with_samples(33);
    let tr = plan(&arm, &mut data, &spec).unwrap();
    let last = tr.len() - 1;
    assert_eq!((tr.t[0], tr.t[last]), (0.0, 1.7));
    assert_eq!(tr.row(&tr.q, 0), &from[..]);
    assert_eq!(tr.row(&tr.qd, 0), &v0[..]);
    assert_eq!(tr.row(&tr.qdd, 0), &a0[..]);
    assert_eq!(tr.row(&tr.q, last), &to[..]);
    assert_eq!(tr.row(&tr.qd, last), &v1[..]);
    assert_eq!(tr.row(&tr.qdd, last), &a1[..]);

    let spec = Spec::new(Motion::Cubic {
        from: from.clone(),
        to: to.clone(),
        duration: 0.9,
        from_velocity: Some(v0.clone()),
        to_velocity: Some(v1.clone()),
    });
    let tr = plan(&arm, &mut data, &spec).unwrap();
    let last = tr.len() - 1;
    assert_eq!(tr.row(&tr.q, 0), &from[..]);
    assert_eq!(tr.row(&tr.qd, 0), &v0[..]);
    assert_eq!(tr.row(&tr.q, last), &to[..]);
    assert_eq!(tr.row(&tr.qd, last), &v1[..]);
    // A cubic's acceleration is a straight line in t, Craig (7.11): its second
    // difference vanishes.
    for k in 1..last {
        for j in 0..5 {
            let d =
                tr.row(&tr.qdd, k + 1)[j] - 2.0 * tr.row(&tr.qdd, k)[j] + tr.row(&tr.qdd, k - 1)[j];
            assert!(d.abs() < 1e-9, "cubic qdd not linear: {d}");
        }
    }
}

#[test]
fn quintic_at_rest_has_craigs_peak_velocity() {
    // Craig (7.19) at rest: q(t) = q0 + d (10 s^3 - 15 s^4 + 6 s^5), peak speed
    // 15 d / (8 T) at the middle, peak acceleration 10 d / (sqrt(3) T^2) at
    // s = 1/2 -+ sqrt(3)/6.
    let arm = preset("planar2r").unwrap();
    let mut data = Data::new(&arm);
    let tr = plan(
        &arm,
        &mut data,
        &Spec::new(quintic(&[0.0, 0.0], &[1.0, -2.0], 2.0)).with_samples(101),
    )
    .unwrap();
    assert_close(tr.row(&tr.qd, 50)[0], 15.0 / 16.0, 1e-14, "peak speed");
    assert_close(tr.row(&tr.qd, 50)[1], -15.0 / 8.0, 1e-14, "peak speed");
    let peak = largest(&tr.qdd.iter().step_by(2).copied().collect::<Vec<_>>());
    assert!(
        peak <= 10.0 / (3.0_f64.sqrt() * 4.0) + 1e-12
            && peak > 0.99 * 10.0 / (3.0_f64.sqrt() * 4.0)
    );
}

/// A path through via points for tests: 4 points, uneven times, one joint turning back.
fn via_motion(method: ViaVelocities) -> Motion {
    Motion::Spline {
        via: vec![
            vec![0.0, 0.5, -0.3],
            vec![0.4, 0.9, -0.1],
            vec![0.7, 0.6, 0.2],
            vec![1.0, 1.2, 0.25],
        ],
        times: vec![0.0, 1.0, 2.5, 3.0],
        via_velocities: method,
        from_velocity: Some(vec![0.1, 0.0, 0.0]),
        to_velocity: None,
    }
}

#[test]
fn splines_pass_every_via_point_exactly_with_continuous_acceleration() {
    let Motion::Spline { via, times, .. } = via_motion(ViaVelocities::Continuous) else {
        unreachable!()
    };
    let Some(JointProfile::Polynomial(segments)) =
        JointProfile::of(&via_motion(ViaVelocities::Continuous)).unwrap()
    else {
        panic!("a spline is polynomial segments")
    };
    let state = |seg: &Segments, k: usize, s: f64| {
        let (mut q, mut qd, mut qdd) = ([0.0; 3], [0.0; 3], [0.0; 3]);
        seg.eval_segment(k, s, &mut q, &mut qd, &mut qdd);
        (q, qd, qdd)
    };
    for k in 0..via.len() {
        let (q, qd, _) = state(&segments, k.min(2), if k == 3 { 1.0 } else { 0.0 });
        assert_eq!(&q[..], &via[k][..], "via point {k}");
        if k == 0 {
            assert_eq!(qd, [0.1, 0.0, 0.0]);
        }
        if k == 3 {
            assert_eq!(qd, [0.0; 3]);
        }
        if (1..3).contains(&k) {
            // Both segments meeting at via point k agree on q, qd and qdd exactly.
            assert_eq!(
                state(&segments, k - 1, 1.0),
                state(&segments, k, 0.0),
                "via {k}"
            );
        }
    }
    // The accelerations are those of the cubics (7.11) through the same points:
    // at the start of each segment, 6 d / h^2 - (4 v0 + 2 v1) / h.
    for k in 0..3 {
        let h = times[k + 1] - times[k];
        let (_, v0, a0) = state(&segments, k, 0.0);
        let (_, v1, a1) = state(&segments, k, 1.0);
        for j in 0..3 {
            let d = via[k + 1][j] - via[k][j];
            assert_close(
                a0[j],
                6.0 * d / (h * h) - (4.0 * v0[j] + 2.0 * v1[j]) / h,
                1e-12,
                "start accel",
            );
            assert_close(
                a1[j],
                -6.0 * d / (h * h) + (2.0 * v0[j] + 4.0 * v1[j]) / h,
                1e-12,
                "end accel",
            );
        }
        // ... and a cubic's jerk is constant: the middle of the quintic form agrees
        // with the cubic through the end values.
        let (q, _, _) = state(&segments, k, 0.5);
        for j in 0..3 {
            let cubic = 0.5 * (via[k][j] + via[k + 1][j]) + h * (v0[j] - v1[j]) / 8.0;
            assert_close(q[j], cubic, 1e-12, "a cubic at mid-segment");
        }
    }
    // Sampled so that the via times fall on samples (0.5 s apart): exactly there too.
    let arm = preset("stanford").unwrap();
    let arm = Model::new(
        "three",
        arm.convention,
        arm.joints[..3].to_vec(),
        arm.links[..3].to_vec(),
        arm.tool,
        arm.gravity,
    )
    .unwrap();
    let mut data = Data::new(&arm);
    let spec = Spec::new(via_motion(ViaVelocities::Continuous)).with_samples(7);
    let tr = plan(&arm, &mut data, &spec).unwrap();
    for (k, sample) in [(0, 0), (1, 2), (2, 5), (3, 6)] {
        assert_eq!(tr.t[sample], times[k]);
        assert_eq!(tr.row(&tr.q, sample), &via[k][..]);
    }
}

#[test]
fn the_heuristic_stops_where_a_joint_turns_back_and_averages_the_slopes_elsewhere() {
    let Some(JointProfile::Polynomial(segments)) =
        JointProfile::of(&via_motion(ViaVelocities::Heuristic)).unwrap()
    else {
        panic!()
    };
    let Motion::Spline { via, times, .. } = via_motion(ViaVelocities::Heuristic) else {
        unreachable!()
    };
    for k in 1..3 {
        let (mut q, mut qd, mut qdd) = ([0.0; 3], [0.0; 3], [0.0; 3]);
        segments.eval_segment(k, 0.0, &mut q, &mut qd, &mut qdd);
        let (mut q1, mut qd1) = ([0.0; 3], [0.0; 3]);
        segments.eval_segment(k - 1, 1.0, &mut q1, &mut qd1, &mut qdd);
        assert_eq!(&q[..], &via[k][..]);
        assert_eq!((q, qd), (q1, qd1), "q and qd continuous at via {k}");
        for j in 0..3 {
            let before = (via[k][j] - via[k - 1][j]) / (times[k] - times[k - 1]);
            let after = (via[k + 1][j] - via[k][j]) / (times[k + 1] - times[k]);
            let want = if before * after > 0.0 {
                0.5 * (before + after)
            } else {
                0.0
            };
            assert_eq!(qd[j], want, "via {k} joint {j}");
        }
    }
    // Joint 1 turns back at via 1 (0.5 -> 0.9 -> 0.6) and joint 0 does not.
    let (mut q, mut qd, mut qdd) = ([0.0; 3], [0.0; 3], [0.0; 3]);
    segments.eval_segment(1, 0.0, &mut q, &mut qd, &mut qdd);
    assert_eq!(qd[1], 0.0);
    assert!(qd[0] > 0.0);
}

// ---- LSPB. ----

#[test]
fn lspb_respects_its_velocity_and_acceleration_limits_and_arrives_together() {
    let arm = preset("puma560").unwrap();
    let mut data = Data::new(&arm);
    let mut r = rng(77);
    for case in 0..30 {
        let from = random_q(&arm, &mut r);
        let to = random_q(&arm, &mut r);
        let v: Vec<f64> = (0..6).map(|_| 0.3 + 2.0 * r.f64()).collect();
        let a: Vec<f64> = (0..6).map(|_| 0.5 + 5.0 * r.f64()).collect();
        let spec = Spec::new(Motion::Lspb {
            from: from.clone(),
            to: to.clone(),
            velocity: Some(v.clone()),
            acceleration: Some(a.clone()),
            duration: None,
        })
        .with_samples(2001);
        let tr = plan(&arm, &mut data, &spec).unwrap();
        let last = tr.len() - 1;
        assert_eq!(tr.row(&tr.q, 0), &from[..]);
        assert_eq!(tr.row(&tr.q, last), &to[..]);
        assert_eq!(tr.row(&tr.qd, last), &[0.0; 6]);
        let duration = tr.t[last];
        let mut limiting = false;
        for j in 0..6 {
            let speed = largest(&tr.qd.iter().skip(j).step_by(6).copied().collect::<Vec<_>>());
            let accel = largest(
                &tr.qdd
                    .iter()
                    .skip(j)
                    .step_by(6)
                    .copied()
                    .collect::<Vec<_>>(),
            );
            assert!(
                speed <= v[j] * (1.0 + 1e-12),
                "case {case} joint {j}: {speed} > {}",
                v[j]
            );
            assert!(
                accel <= a[j] * (1.0 + 1e-12),
                "case {case} joint {j}: {accel} > {}",
                a[j]
            );
            // The fastest this joint could go alone: trapezoid or triangle.
            let d = (to[j] - from[j]).abs();
            let alone = if d * a[j] >= v[j] * v[j] {
                d / v[j] + v[j] / a[j]
            } else {
                2.0 * (d / a[j]).sqrt()
            };
            assert!(alone <= duration * (1.0 + 1e-12));
            limiting |= (alone - duration).abs() < 1e-12 * duration;
        }
        assert!(limiting, "case {case}: the slowest joint sets the duration");
        // Continuous position and velocity: no step larger than the speed allows.
        let dt = duration / last as f64;
        for k in 1..=last {
            for j in 0..6 {
                let step = (tr.row(&tr.q, k)[j] - tr.row(&tr.q, k - 1)[j]).abs();
                assert!(step <= v[j] * dt * (1.0 + 1e-9));
                let dv = (tr.row(&tr.qd, k)[j] - tr.row(&tr.qd, k - 1)[j]).abs();
                assert!(dv <= a[j] * dt * (1.0 + 1e-9));
            }
        }
    }
}

#[test]
fn lspb_from_a_duration_follows_craig() {
    let arm = preset("planar2r").unwrap();
    let mut data = Data::new(&arm);
    // Duration and acceleration: the blend time of Craig (7.24).
    let (d, t, acc) = (1.2, 2.0, 2.0);
    let spec = Spec::new(Motion::Lspb {
        from: vec![0.0, 0.0],
        to: vec![d, 0.0],
        velocity: None,
        acceleration: Some(vec![acc, 1.0]),
        duration: Some(t),
    })
    .with_samples(401);
    let tr = plan(&arm, &mut data, &spec).unwrap();
    let tb = t / 2.0 - (acc * acc * t * t - 4.0 * acc * d).sqrt() / (2.0 * acc);
    assert_close(
        largest(&tr.qd.iter().step_by(2).copied().collect::<Vec<_>>()),
        acc * tb,
        1e-12,
        "coasting speed",
    );
    // Duration alone: 1.5 times the mean speed.
    let spec = Spec::new(Motion::Lspb {
        from: vec![0.0, 0.0],
        to: vec![d, -d],
        velocity: None,
        acceleration: None,
        duration: Some(t),
    });
    let tr = plan(&arm, &mut data, &spec).unwrap();
    assert_close(tr.row(&tr.qd, 50)[0], 1.5 * d / t, 1e-12, "1.5 x mean");
    assert_close(tr.row(&tr.qd, 50)[1], -1.5 * d / t, 1e-12, "1.5 x mean");
    // Too little acceleration for the time: Craig (7.23), named.
    let spec = Spec::new(Motion::Lspb {
        from: vec![0.0, 0.0],
        to: vec![d, 0.0],
        velocity: None,
        acceleration: Some(vec![0.5, 1.0]),
        duration: Some(t),
    });
    let e = plan(&arm, &mut data, &spec).unwrap_err();
    assert!(
        e.starts_with("spec.acceleration[0]: 0.5 is too small"),
        "{e}"
    );
    assert!(e.contains("1.2"), "{e}");
}

// ---- Newton-Euler along every kind. ----

#[test]
fn tau_at_every_sample_is_newton_eulers_and_its_parts_sum_to_it() {
    for name in PRESETS {
        let arm = preset(name).unwrap();
        let mut data = Data::new(&arm);
        let (from, to) = move_of(&arm);
        let n = arm.dof();
        for motion in [
            quintic(&from, &to, 1.5),
            Motion::Lspb {
                from: from.clone(),
                to: to.clone(),
                velocity: None,
                acceleration: None,
                duration: Some(1.0),
            },
            line_between(&arm, &from, &to, 1.2),
        ] {
            let tr = plan(&arm, &mut data, &Spec::new(motion).with_samples(41)).unwrap();
            assert_eq!(tr.status, Status::Ok, "{name}: {:?}", tr.warnings);
            for k in 0..tr.len() {
                let (q, qd, qdd) = (tr.row(&tr.q, k), tr.row(&tr.qd, k), tr.row(&tr.qdd, k));
                let want = rnea(&arm, &mut data, q, qd, qdd).to_vec();
                let scale = 1.0 + largest(&want);
                assert_all_close(tr.row(&tr.tau, k), &want, 1e-12 * scale, name);
                for i in 0..n {
                    let parts = tr.row(&tr.tau_inertial, k)[i]
                        + tr.row(&tr.tau_coriolis, k)[i]
                        + tr.row(&tr.tau_gravity, k)[i];
                    assert_close(parts, tr.row(&tr.tau, k)[i], 1e-12 * scale, "parts");
                    assert_eq!(tr.row(&tr.power, k)[i], tr.row(&tr.tau, k)[i] * qd[i]);
                }
                let g = gravity(&arm, &mut data, q).to_vec();
                assert_all_close(tr.row(&tr.tau_gravity, k), &g, 1e-12 * scale, "g");
                assert_close(
                    tr.kinetic[k],
                    kinetic_energy(&arm, q, qd),
                    1e-12 * scale,
                    "T",
                );
                assert_close(
                    tr.potential[k],
                    potential_energy(&arm, q),
                    1e-12 * scale,
                    "U",
                );
                let p = tool_pose(&arm, q).translation;
                assert!((DVec3::from_slice(&tr.tool[3 * k..3 * k + 3]) - p).length() < 1e-13);
            }
            // The timeline's breakdown at a sample is Newton-Euler's, step by step.
            let steps = tr.breakdown(&arm, &mut data, 20).unwrap().steps;
            let taus: Vec<f64> = steps
                .iter()
                .filter(|s| s.quantity == Quantity::Tau)
                .map(|s| s.value.x)
                .collect();
            // Inward from the tip: the last joint's torque first.
            let mut want = tr.row(&tr.tau, 20).to_vec();
            want.reverse();
            assert_all_close(&taus, &want, 1e-12 * (1.0 + largest(&want)), "breakdown");
            assert!(tr.breakdown(&arm, &mut data, tr.len()).is_none());
        }
    }
}

#[test]
fn the_energy_balance_holds_along_a_thousand_samples() {
    // With gravity, the joints' work is the change of kinetic plus potential
    // energy: integral tau . qd dt = delta (T + U); the gravity part alone
    // does delta U (g is U's gradient), the rest delta T.
    for arm in arms() {
        let name = &arm.name.clone();
        let mut data = Data::new(&arm);
        let (from, to) = move_of(&arm);
        for (kind, motion, tol) in [
            ("quintic", quintic(&from, &to, 1.3), 1e-6),
            ("line", line_between(&arm, &from, &to, 1.3), 1e-6),
        ] {
            let tr = plan(&arm, &mut data, &Spec::new(motion).with_samples(1000)).unwrap();
            assert_eq!(tr.len(), 1000, "{name} {kind}: {:?}", tr.warnings);
            let last = tr.len() - 1;
            let work = simpson(&tr.t, &dot_qd(&tr, &tr.tau));
            let de = tr.kinetic[last] + tr.potential[last] - tr.kinetic[0] - tr.potential[0];
            let scale = simpson(
                &tr.t,
                &dot_qd(&tr, &tr.tau)
                    .iter()
                    .map(|p| p.abs())
                    .collect::<Vec<_>>(),
            );
            assert!(
                (work - de).abs() <= tol * scale,
                "{name} {kind}: work {work} vs delta E {de} (scale {scale})"
            );
            let gravity_work = simpson(&tr.t, &dot_qd(&tr, &tr.tau_gravity));
            let du = tr.potential[last] - tr.potential[0];
            assert!(
                (gravity_work - du).abs() <= tol * scale,
                "{name} {kind}: {gravity_work} vs {du}"
            );
        }
    }
}

// ---- Cartesian paths. ----

/// A line from `from` to the tool pose at `to`, planned with `samples`, which must
/// be followed to its end.
fn planned_line(
    arm: &Model,
    data: &mut Data,
    from: &[f64],
    to: &[f64],
    samples: usize,
) -> Trajectory {
    let spec = Spec::new(line_between(arm, from, to, 2.0)).with_samples(samples);
    let tr = plan(arm, data, &spec).unwrap();
    assert_eq!(
        (tr.status, tr.len()),
        (Status::Ok, samples),
        "{}: {:?}",
        arm.name,
        tr.warnings
    );
    tr
}

/// The largest distance of the tool origin from the segment `a`-`b` over the samples.
fn off_segment(arm: &Model, tr: &Trajectory, a: DVec3, b: DVec3) -> f64 {
    (0..tr.len())
        .map(|k| distance_to_segment(tool_pose(arm, tr.row(&tr.q, k)).translation, a, b))
        .fold(0.0, f64::max)
}

/// Distance from `p` to the segment from `a` to `b`.
fn distance_to_segment(p: DVec3, a: DVec3, b: DVec3) -> f64 {
    let d = b - a;
    let s = ((p - a).dot(d) / d.length_squared()).clamp(0.0, 1.0);
    (p - (a + s * d)).length()
}

#[test]
fn a_reached_line_keeps_the_tool_on_its_segment_and_its_rates_are_those_of_q() {
    for arm in arms() {
        let name = &arm.name.clone();
        let mut data = Data::new(&arm);
        let (from, to) = move_of(&arm);
        let tr = planned_line(&arm, &mut data, &from, &to, 301);
        let a = tool_pose(&arm, &from).translation;
        let b = tool_pose(&arm, &to).translation;
        let d = off_segment(&arm, &tr, a, b);
        assert!(d <= 1e-9, "{name}: {d} m off the line");
        assert!((tool_pose(&arm, tr.row(&tr.q, 300)).translation - b).length() < 1e-9);
        // 6 joints or more take the orientation exactly.
        if arm.dof() >= 6 {
            assert!(largest(&tr.orientation_error) < 1e-9, "{name}");
            let end = tool_pose(&arm, tr.row(&tr.q, 300)).matrix3;
            let want = tool_pose(&arm, &to).matrix3;
            assert!(littlera::transforms::rotation_angle_between(&end, &want) < 1e-9);
        }
        // At rest at both ends, and qd is the rate of q (central differences).
        assert!(largest(tr.row(&tr.qd, 0)) == 0.0 && largest(tr.row(&tr.qd, 300)) == 0.0);
        let dt = tr.t[1] - tr.t[0];
        for k in 1..300 {
            for j in 0..arm.dof() {
                let fd = (tr.row(&tr.q, k + 1)[j] - tr.row(&tr.q, k - 1)[j]) / (2.0 * dt);
                assert!(
                    (fd - tr.row(&tr.qd, k)[j]).abs() < 1e-3,
                    "{name} sample {k}"
                );
            }
        }
    }
}

#[test]
fn an_arc_passes_its_via_point_on_one_circle() {
    let arm = preset("ur5e").unwrap();
    let mut data = Data::new(&arm);
    // Elbow bent, wrist clear of its singularities.
    let from = vec![-0.5, -1.5, 1.6, -1.0, -1.5, 0.3];
    let to = vec![0.2, -1.2, 1.2, -1.3, -1.4, 0.6];
    let a = tool_pose(&arm, &from).translation;
    let b = tool_pose(&arm, &to).translation;
    // A via point off the chord's middle, towards the base (the start is near
    // the arm's reach).
    let (mid, chord) = (0.5 * (a + b), (b - a).normalize());
    let inward = (-mid - (-mid).dot(chord) * chord).normalize();
    let via = mid + 0.3 * (b - a).length() * inward;
    let spec = Spec::new(Motion::Arc {
        from: from.clone(),
        via,
        to: Pose {
            position: b,
            rotation: None,
        },
        duration: 2.0,
    })
    .with_samples(201);
    let tr = plan(&arm, &mut data, &spec).unwrap();
    assert_eq!(tr.status, Status::Ok, "{:?}", tr.warnings);
    // The circle's centre: equidistant from a, via and b, in their plane.
    let normal = (via - a).cross(b - a).normalize();
    let points: Vec<DVec3> = (0..tr.len())
        .map(|k| tool_pose(&arm, tr.row(&tr.q, k)).translation)
        .collect();
    let centre = {
        // Solve |c - a| = |c - via| = |c - b| with c in the plane.
        let (u, v) = (via - a, b - a);
        let (uu, vv, uv) = (u.dot(u), v.dot(v), u.dot(v));
        let det = 2.0 * (uu * vv - uv * uv);
        let (x, y) = ((uu * vv - vv * uv) / det, (vv * uu - uu * uv) / det);
        a + x * u + y * v
    };
    let radius = (a - centre).length();
    let mut passed_via = f64::INFINITY;
    for p in &points {
        assert!(((*p - centre).length() - radius).abs() < 1e-9);
        assert!((*p - a).dot(normal).abs() < 1e-9);
        passed_via = passed_via.min((*p - via).length());
    }
    assert!(
        passed_via < 0.02 * radius,
        "the arc passes near its via point"
    );
    // The orientation is held (no end rotation given).
    assert!(largest(&tr.orientation_error) < 1e-9);
    // Three points on one line have no circle: a named error.
    let spec = Spec::new(Motion::Arc {
        from,
        via: 0.5 * (a + b),
        to: Pose {
            position: b,
            rotation: None,
        },
        duration: 2.0,
    });
    let e = plan(&arm, &mut data, &spec).unwrap_err();
    assert!(e.starts_with("spec.via.position: "), "{e}");
}

#[test]
fn a_line_out_of_the_workspace_stops_where_it_leaves_it() {
    // The planar arm reaches 2 m. A line from (1.2, 0.5) to (2.4, 1.0) leaves
    // its reach where |p| = 2.
    let arm = preset("planar2r").unwrap();
    let mut data = Data::new(&arm);
    let start = littlera::ik::solve(
        &arm,
        &littlera::ik::Target::new(
            littlera::ik::TargetMode::Position,
            DVec3::new(1.2, 0.5, 0.0),
            DMat3::IDENTITY,
        ),
        &Default::default(),
    )
    .unwrap();
    let (a, b) = (DVec3::new(1.2, 0.5, 0.0), DVec3::new(2.4, 1.0, 0.0));
    let spec = Spec::new(Motion::Line {
        from: start.q.clone(),
        to: Pose {
            position: b,
            rotation: None,
        },
        duration: 1.0,
    })
    .with_samples(501);
    let tr = plan(&arm, &mut data, &spec).unwrap();
    assert_eq!(tr.status, Status::Unreachable, "{:?}", tr.warnings);
    let out = tr
        .warnings
        .iter()
        .find(|w| w.kind == WarningKind::Unreachable)
        .unwrap();
    // The first sample out of reach is the first whose point is beyond 2 m.
    let point = |k: usize| {
        // Sample k at t = k / 500 s of 1 s, along the quintic timing s(t).
        let t = k as f64 / 500.0;
        let s = 10.0 * t.powi(3) - 15.0 * t.powi(4) + 6.0 * t.powi(5);
        a + s * (b - a)
    };
    assert!(point(out.sample).length() > 2.0);
    assert!(point(out.sample - 1).length() <= 2.0);
    // The samples kept stop before it, all on the line, with no jump.
    assert!(tr.len() <= out.sample && tr.len() > 100);
    assert!(off_segment(&arm, &tr, a, b) < 1e-9);
    // Coming to the edge, the arm straightens: the singular warning is at or
    // before the point leaving the reach, and says why.
    let first = &tr.warnings[0];
    assert!(first.sample <= out.sample && first.sample == tr.len());
    assert!(
        first.message.contains("stops before this sample"),
        "{}",
        first.message
    );
}

#[test]
fn a_line_through_the_wrist_singularity_stops_there() {
    // The PUMA's wrist is singular at theta5 = 0. The line between the poses at
    // theta5 = +0.2 and -0.2 (the other joints the same) turns the tool about
    // the fifth axis, through theta5 = 0.
    let arm = preset("puma560").unwrap();
    let mut data = Data::new(&arm);
    let base = [0.3, -0.9, 0.6, 0.4, 0.0, -0.2];
    let (mut from, mut to) = (base.to_vec(), base.to_vec());
    from[4] = 0.2;
    to[4] = -0.2;
    let tr = plan(
        &arm,
        &mut data,
        &Spec::new(line_between(&arm, &from, &to, 1.0)).with_samples(1001),
    )
    .unwrap();
    assert_eq!(tr.status, Status::Singular, "{:?}", tr.warnings);
    assert_eq!(
        tr.warnings.len(),
        1,
        "every point is reachable: {:?}",
        tr.warnings
    );
    let w = &tr.warnings[0];
    assert_eq!(
        (w.kind, w.joint, w.sample),
        (WarningKind::Singular, None, tr.len())
    );
    assert!(w.message.contains("manipulability"), "{}", w.message);
    // It stops near the middle, with theta5 near zero and the manipulability falling.
    assert!((400..=500).contains(&tr.len()), "{}", tr.len());
    let last = tr.len() - 1;
    assert!(
        tr.row(&tr.q, last)[4].abs() < 0.02,
        "{:?}",
        tr.row(&tr.q, last)
    );
    assert!(tr.manipulability[last] < tr.manipulability[0] / 10.0);
    // With the check off, q never jumps: either the path is followed through, or
    // it stops at the branch change.
    let mut spec = Spec::new(line_between(&arm, &from, &to, 1.0)).with_samples(1001);
    spec.min_manipulability = 0.0;
    let tr = plan(&arm, &mut data, &spec).unwrap();
    for k in 1..tr.len() {
        for j in 0..6 {
            assert!((tr.row(&tr.q, k)[j] - tr.row(&tr.q, k - 1)[j]).abs() < 0.25);
        }
    }
}

#[test]
fn littleras_five_axes_follow_a_line_exactly_and_the_orientation_as_near_as_they_can() {
    let arm = preset("littlera").unwrap();
    let mut data = Data::new(&arm);
    let from = vec![0.0, 1.2, -1.4, 0.5, 0.0];
    let to = vec![0.6, 1.0, -1.1, 0.3, 0.4];
    let tr = planned_line(&arm, &mut data, &from, &to, 201);
    let (a, b) = (
        tool_pose(&arm, &from).translation,
        tool_pose(&arm, &to).translation,
    );
    assert!(off_segment(&arm, &tr, a, b) < 1e-9);
    // Both ends' orientations are the arm's own, so they are met; in between the
    // arm cannot take every orientation of the interpolation, and says by how much.
    assert!(tr.orientation_error[0] < 1e-9 && tr.orientation_error[200] < 1e-6);
    let worst = largest(&tr.orientation_error);
    assert!(worst > 1e-6 && worst < 0.2, "{worst}");
}

// ---- Limits and stretching. ----

#[test]
fn limits_are_reported_at_their_first_sample_and_stretching_removes_them() {
    let arm = preset("littlera").unwrap();
    let mut data = Data::new(&arm);
    let from = vec![0.0, 1.2, -1.4, 0.5, 0.0];
    let to = vec![1.0, 0.6, -0.5, 0.0, 1.5];
    let duration = 0.3;
    let mut limits = Limits::none(5);
    // The quintic's peak speed is 15 d / (8 T): 6.25 rad/s for joint 0, 9.375
    // for joint 4. Allow 5 and 6.
    limits.velocity[0] = Some(5.0);
    limits.velocity[4] = Some(6.0);
    let spec = Spec::new(quintic(&from, &to, duration)).with_samples(201);
    let mut tr = Trajectory::default();
    plan_into(&arm, &mut data, &spec, &Limits::none(5), &mut tr).unwrap();
    // A torque limit for the shoulder between what holding still needs along the
    // path and what the move needs.
    let holding = largest(
        &tr.tau_gravity
            .iter()
            .skip(1)
            .step_by(5)
            .copied()
            .collect::<Vec<_>>(),
    );
    let moving = largest(
        &tr.tau
            .iter()
            .skip(1)
            .step_by(5)
            .copied()
            .collect::<Vec<_>>(),
    );
    assert!(moving > 1.2 * holding, "{moving} {holding}");
    let torque_limit = 0.5 * (holding + moving);
    limits.torque[1] = Some(torque_limit);
    plan_into(&arm, &mut data, &spec, &limits, &mut tr).unwrap();
    assert_eq!(tr.status, Status::Limit);
    let speed: Vec<_> = tr
        .warnings
        .iter()
        .filter(|w| w.kind == WarningKind::VelocityLimit)
        .collect();
    assert_eq!(speed.len(), 2);
    for w in &speed {
        let j = w.joint.unwrap();
        let v = limits.velocity[j].unwrap();
        let k = w.sample;
        assert!(tr.row(&tr.qd, k)[j].abs() > v);
        assert!(tr.row(&tr.qd, k - 1)[j].abs() <= v, "the first sample over");
        assert_eq!(w.t, tr.t[k]);
        assert!(
            w.message.starts_with(&format!("joints[{j}]: speed ")),
            "{}",
            w.message
        );
    }
    // Stretched: the factor the speeds ask, 9.375 / 6 for joint 4, unless the
    // torque asks more; then nothing is exceeded.
    let mut stretched = spec.clone();
    stretched.stretch = true;
    plan_into(&arm, &mut data, &stretched, &limits, &mut tr).unwrap();
    assert!(tr.warnings.is_empty(), "{:?}", tr.warnings);
    assert!(tr.stretch >= 9.375 / 6.0 * (1.0 - 1e-9));
    assert_close(tr.t[tr.len() - 1], duration * tr.stretch, 1e-12, "duration");
    assert!(
        largest(&tr.qd.iter().skip(4).step_by(5).copied().collect::<Vec<_>>())
            <= 6.0 * (1.0 + 1e-9)
    );
    let torque = largest(
        &tr.tau
            .iter()
            .skip(1)
            .step_by(5)
            .copied()
            .collect::<Vec<_>>(),
    );
    assert!(torque <= torque_limit * (1.0 + 1e-9), "{torque}");
    // Only the speeds: exactly their factor.
    limits.torque[1] = None;
    plan_into(&arm, &mut data, &stretched, &limits, &mut tr).unwrap();
    assert_close(tr.stretch, 9.375 / 6.0, 1e-8, "stretch");
    // A torque gravity alone exceeds: no duration helps, and the message says so.
    limits.torque[1] = Some(0.5 * holding);
    plan_into(&arm, &mut data, &stretched, &limits, &mut tr).unwrap();
    let w = tr
        .warnings
        .iter()
        .find(|w| w.kind == WarningKind::TorqueLimit)
        .unwrap();
    assert_eq!(w.joint, Some(1));
    assert!(
        w.message.contains("no duration is slow enough"),
        "{}",
        w.message
    );
    // Joint ranges are always checked: LittleRA's joint 1 stops at -30 degrees.
    let spec = Spec::new(quintic(&from, &[0.0, -1.0, -1.4, 0.5, 0.0], 1.0));
    let tr = plan(&arm, &mut data, &spec).unwrap();
    let w = &tr.warnings[0];
    assert_eq!((w.kind, w.joint), (WarningKind::JointLimit, Some(1)));
    assert!(tr.row(&tr.q, w.sample)[1] < arm.joints[1].lower);
    assert!(tr.row(&tr.q, w.sample - 1)[1] >= arm.joints[1].lower);
}

#[test]
fn the_models_own_limits_are_the_ones_checked() {
    // LittleRA with limits in its JSON, as a user would write them.
    let mut json: serde_json::Value =
        serde_json::from_str(&preset("littlera").unwrap().to_json()).unwrap();
    json["joints"][2]["velocityLimit"] = 1.0.into();
    json["joints"][3]["accelerationLimit"] = 2.0.into();
    json["joints"][1]["torqueLimit"] = 100.0.into();
    let arm = Model::from_json(&json.to_string()).unwrap();
    let limits = Limits::of(&arm);
    assert_eq!(limits.velocity, vec![None, None, Some(1.0), None, None]);
    assert_eq!(limits.acceleration[3], Some(2.0));
    let mut data = Data::new(&arm);
    let from = vec![0.0, 1.2, -1.4, 0.5, 0.0];
    let to = vec![0.0, 1.2, -0.2, -0.5, 0.0];
    let mut spec = Spec::new(quintic(&from, &to, 1.0));
    let tr = plan(&arm, &mut data, &spec).unwrap();
    let kinds: Vec<_> = tr.warnings.iter().map(|w| (w.kind, w.joint)).collect();
    // Peak speed 15 * 1.2 / 8 = 2.25 > 1 for joint 2; peak acceleration
    // 10 / sqrt(3) = 5.77 > 2 for joint 3; 100 N m is plenty.
    assert_eq!(
        kinds,
        vec![
            (WarningKind::AccelerationLimit, Some(3)),
            (WarningKind::VelocityLimit, Some(2)),
        ]
    );
    spec.stretch = true;
    let tr = plan(&arm, &mut data, &spec).unwrap();
    assert_eq!(tr.status, Status::Ok);
    // Speed asks 2.25, acceleration sqrt(5.77 / 2) = 1.70: the speed wins.
    assert_close(tr.stretch, 2.25, 1e-8, "stretch");
}

// ---- Bad specs. ----

#[test]
fn bad_specs_are_errors_naming_the_field() {
    let arm = preset("littlera").unwrap();
    let mut data = Data::new(&arm);
    let q = vec![0.0; 5];
    let check = |spec: Spec, message: &str| {
        let e = plan(&arm, &mut Data::new(&arm), &spec).unwrap_err();
        assert!(
            e.starts_with(message),
            "{e:?} does not start with {message:?}"
        );
    };
    check(
        Spec::new(quintic(&q, &q, 1.0)).with_samples(1),
        "spec.samples: must be a whole number from 2 to 100000 (got 1)",
    );
    check(
        Spec::new(quintic(&q, &q, 0.0)),
        "spec.duration: must be a finite number > 0 (got 0)",
    );
    check(
        Spec::new(quintic(&q, &q, f64::NAN)),
        "spec.duration: must be a finite number > 0 (got NaN)",
    );
    check(
        Spec::new(quintic(&q[..3], &q, 1.0)),
        "spec.from: 3 entries but littlera has 5 joints",
    );
    check(
        Spec::new(quintic(&q, &[0.0, 0.0, f64::INFINITY, 0.0, 0.0], 1.0)),
        "spec.to[2]: not a finite number (inf)",
    );
    check(
        Spec::new(Motion::Cubic {
            from: q.clone(),
            to: q.clone(),
            duration: 1.0,
            from_velocity: Some(vec![0.0; 4]),
            to_velocity: None,
        }),
        "spec.fromVelocity: 4 entries",
    );
    check(
        Spec::new(Motion::Lspb {
            from: q.clone(),
            to: q.clone(),
            velocity: Some(vec![1.0; 5]),
            acceleration: None,
            duration: None,
        }),
        "spec.duration: missing",
    );
    check(
        Spec::new(Motion::Lspb {
            from: q.clone(),
            to: q.clone(),
            velocity: Some(vec![1.0, 1.0, -1.0, 1.0, 1.0]),
            acceleration: Some(vec![1.0; 5]),
            duration: None,
        }),
        "spec.velocity[2]: must be > 0 (got -1)",
    );
    check(
        Spec::new(Motion::Lspb {
            from: q.clone(),
            to: vec![1.0; 5],
            velocity: Some(vec![1.0; 5]),
            acceleration: Some(vec![1.0; 5]),
            duration: Some(0.5),
        }),
        "spec.duration: 0.5 s is shorter than the 2 s",
    );
    let spline = |via: Vec<Vec<f64>>, times: Vec<f64>| {
        Spec::new(Motion::Spline {
            via,
            times,
            via_velocities: ViaVelocities::Continuous,
            from_velocity: None,
            to_velocity: None,
        })
    };
    check(
        spline(vec![q.clone()], vec![0.0]),
        "spec.via: needs at least 2 joint vectors (got 1)",
    );
    check(
        spline(vec![q.clone(), vec![0.0; 6]], vec![0.0, 1.0]),
        "spec.via[1]: 6 entries",
    );
    check(
        spline(vec![q.clone(), q.clone()], vec![0.0]),
        "spec.times: 1 entries but 2 via points",
    );
    check(
        spline(vec![q.clone(), q.clone(), q.clone()], vec![0.0, 1.0, 1.0]),
        "spec.times[2]: must be later than times[1] (1 <= 1)",
    );
    let pose = |rotation| Pose {
        position: DVec3::new(0.2, 0.0, 0.1),
        rotation,
    };
    check(
        Spec::new(Motion::Line {
            from: q.clone(),
            to: pose(Some(DMat3::from_diagonal(DVec3::new(1.0, 1.0, 2.0)))),
            duration: 1.0,
        }),
        "spec.to.rotation: not a rotation matrix",
    );
    check(
        Spec::new(Motion::Line {
            from: q.clone(),
            to: Pose {
                position: DVec3::new(0.2, f64::NAN, 0.1),
                rotation: None,
            },
            duration: 1.0,
        }),
        "spec.to.position[1]: not a finite number",
    );
    let mut spec = Spec::new(quintic(&q, &q, 1.0));
    spec.min_manipulability = -1.0;
    check(
        spec,
        "spec.minManipulability: must be a finite number >= 0 (got -1)",
    );
    // The same Data keeps working after every error.
    let tr = plan(&arm, &mut data, &Spec::new(quintic(&q, &[0.1; 5], 1.0))).unwrap();
    assert_eq!(tr.len(), 101);
}

// ---- Allocation. ----

#[test]
fn planning_again_allocates_nothing_per_sample() {
    let arm = preset("ur5e").unwrap();
    let mut data = Data::new(&arm);
    let (from, to) = move_of(&arm);
    let limits = Limits::none(6);
    for motion in [
        quintic(&from, &to, 1.0),
        line_between(&arm, &from, &to, 1.0),
    ] {
        let mut counts = Vec::new();
        for samples in [11, 1001] {
            let spec = Spec::new(motion.clone()).with_samples(samples);
            let mut tr = Trajectory::default();
            plan_into(&arm, &mut data, &spec, &limits, &mut tr).unwrap();
            counts.push(allocations(|| {
                plan_into(&arm, &mut data, &spec, &limits, &mut tr).unwrap();
            }));
            assert_eq!(tr.len(), samples);
        }
        assert_eq!(
            counts[0],
            counts[1],
            "{}: allocations with 11 and 1001 samples",
            motion.kind()
        );
        assert!(counts[0] < 20, "{counts:?}");
    }
}
