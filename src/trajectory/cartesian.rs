//! Cartesian paths (Craig 7.5): the tool origin along a straight line or a
//! circular arc, its orientation turned about one fixed axis at a rate that
//! follows the path, both timed by a quintic `s(t)` from 0 to 1 (Craig (7.19)
//! with zero end velocities and accelerations), and the joints found by inverse
//! kinematics at every sample.
//!
//! # Orientation
//! From the start's `R0` to the end's `R1`: `R(s) = Rot(k, s theta) R0` with
//! `theta k = log(R1 R0^T)`, Craig's angle-axis interpolation (Craig 7.5; the
//! same rotations as quaternion slerp, Shoemake 1985). When only the tool's z
//! axis counts (`position+axis`), `R1` is the least turn of `R0` that brings its
//! z axis onto the end's, so the axis moves along a great circle.
//!
//! # The joints
//! The position is the task that must hold: the path is the tool origin's.
//! The orientation comes second, as closely as the arm allows in what freedom
//! the position leaves (exactly, for an arm of 6 or more joints away from
//! singularities; in the least-squares sense for LittleRA's 5 axes, which
//! cannot take every orientation at every point). Each Newton step on the
//! joints is the task-priority solution (Nakamura, Hanafusa & Yoshikawa 1987;
//! Siciliano & Slotine 1991)
//! `dq = J1^+ e1 + (J2 N1)^+ (e2 - J2 J1^+ e1)`, `N1 = I - J1^+ J1`,
//! with `J1`, `e1` the position rows of the Jacobian and the position error,
//! `J2`, `e2` the orientation rows (`log(R_d R^T)`, or the axis error along two
//! directions perpendicular to the target axis) and `^+` the pseudo-inverse.
//!
//! The joints are continued from the start, never solved afresh, so they stay
//! on the start's IK branch: the joint path `Q(s)` at each step is predicted by
//! Taylor's `Q + Q' ds + Q'' ds^2 / 2` and corrected by those Newton steps.
//! The rates follow by the chain rule, `qd = Q' sdot`, `qdd = Q'' sdot^2 + Q' sddot`.
//! Where the task is met whole by one configuration (as many task rows as
//! joints, the orientation reached), `Q'` and `Q''` solve `J Q' = x'` and
//! `J Q'' = x'' - J' Q'` (`J' Q'` from Newton-Euler's outward pass). Elsewhere (a
//! redundant arm, whose least-norm rates do not integrate to its least-norm
//! path, or an orientation the arm cannot take) they are central differences of
//! the joint path itself, the joints solved at `s +- delta`. Either way `qd` and
//! `qdd` are the rates of the very `q` sampled. A coarse sampling is followed in
//! finer steps in between.
//!
//! # Stopping short
//! The path stops at the first sample where
//! - Newton's method does not bring the tool onto the path: if inverse
//!   kinematics from scratch cannot reach the point either, the path has left the
//!   workspace (`unreachable`); otherwise it cannot be followed on this branch
//!   (`singular`);
//! - the manipulability falls below the spec's threshold (`singular`), that of
//!   the position rows or of the whole task (the product of its singular values,
//!   as many as the task has at a general configuration; Yoshikawa 1985), with the
//!   position rows divided by the arm's reach so it has no units; or
//! - a joint would jump (a correction of more than a tenth, or a step of more
//!   than a quarter, of a radian or metre): a branch change at a singularity
//!   (`singular`).
//!
//! After a singular stop the rest of the path's points are solved from scratch,
//! and the first one out of reach is reported too. Samples past the stop are
//! left out: the trajectory never holds a jump in q.

use glam::{DMat3, DVec3};

use crate::dynamics::coriolis;
use crate::ik::{self, angle_between, IkOptions, Status as IkStatus, Target, TargetMode};
use crate::kinematics::{jacobian, tool_pose};
use crate::linalg::{self, MAX_SQUARE, RANK_TOLERANCE};
use crate::model::{JointType, Model, MAX_DOF};
use crate::transforms::rotation_log;
use crate::Data;

use super::along::Trajectory;
use super::limits::show;
use super::polynomial::{Basis, Degree};
use super::report::{Warning, WarningKind};
use super::spec::{Motion, Pose, Spec};

/// The orientation counts as met, and the rates are found from the task's
/// Jacobian rather than by differences, within this, rad.
const ORIENTATION_REACHED: f64 = 1e-10;
/// On the path: the tool origin within this of it, m.
const POSITION_TOLERANCE: f64 = 1e-11;
/// Newton has converged when its step is below this (rad or m).
const STEP_TOLERANCE: f64 = 1e-13;
/// ... or, after the most iterations, below this.
const LOOSE_STEP_TOLERANCE: f64 = 1e-10;
/// Newton iterations per solve.
const MAX_NEWTON: usize = 30;
/// The largest correction Newton's method may make to the predicted q (rad or m).
const MAX_CORRECTION: f64 = 0.1;
/// The largest change of a joint from one step to the next (rad or m).
const MAX_STEP: f64 = 0.25;
/// A path is followed in steps of at most this much of it.
const MAX_DS: f64 = 1.0 / 200.0;
/// The step in `s` of the central differences for `Q'` and `Q''`.
const DELTA: f64 = 1e-4;

/// Where the tool origin goes, as a function of the path parameter `s`
/// (0 to 1 from start to end; the formulas hold a little beyond, for the
/// differences at the ends).
#[derive(Clone, Copy, Debug)]
enum Curve {
    /// `p0 + s (p1 - p0)`.
    Line { p0: DVec3, delta: DVec3 },
    /// `c + r (cos(s phi) e1 + sin(s phi) e2)`.
    Arc {
        centre: DVec3,
        radius: f64,
        e1: DVec3,
        e2: DVec3,
        angle: f64,
    },
}

impl Curve {
    /// The circle through `p0`, `pm` and `p1`, from `p0` through `pm` to `p1`.
    fn arc(p0: DVec3, pm: DVec3, p1: DVec3) -> Result<Curve, String> {
        // The circumcentre: with a = p0 - p1, b = pm - p1,
        // c = p1 + ((|a|^2 b - |b|^2 a) x (a x b)) / (2 |a x b|^2).
        let (a, b) = (p0 - p1, pm - p1);
        let axb = a.cross(b);
        let scale = a.length_squared().max(b.length_squared());
        if scale == 0.0 || axb.length_squared() <= 1e-20 * scale * scale {
            return Err("spec.via.position: the start, via and end positions lie on one line (or two coincide), so no circle passes through them; use kind \"line\"".into());
        }
        let centre = p1
            + (a.length_squared() * b - b.length_squared() * a).cross(axb)
                / (2.0 * axb.length_squared());
        let radius = (p0 - centre).length();
        let e1 = (p0 - centre) / radius;
        // The sense of travel: start, via, end counterclockwise about e3.
        let e3 = (pm - p0).cross(p1 - pm).normalize();
        let e2 = e3.cross(e1);
        let to = p1 - centre;
        let mut angle = to.dot(e2).atan2(to.dot(e1));
        if angle <= 0.0 {
            angle += std::f64::consts::TAU;
        }
        Ok(Curve::Arc {
            centre,
            radius,
            e1,
            e2,
            angle,
        })
    }

    /// `p(s)`, `dp/ds`, `d^2p/ds^2`.
    fn at(&self, s: f64) -> (DVec3, DVec3, DVec3) {
        match *self {
            Curve::Line { p0, delta } => (p0 + s * delta, delta, DVec3::ZERO),
            Curve::Arc {
                centre,
                radius,
                e1,
                e2,
                angle,
            } => {
                let (sin, cos) = (s * angle).sin_cos();
                let radial = cos * e1 + sin * e2;
                let tangent = -sin * e1 + cos * e2;
                (
                    centre + radius * radial,
                    radius * angle * tangent,
                    -radius * angle * angle * radial,
                )
            }
        }
    }
}

/// A Cartesian path, ready to follow.
#[derive(Clone, Debug)]
pub struct CartesianPath {
    curve: Curve,
    /// The start's orientation.
    r0: DMat3,
    /// The turn to the end's: unit axis (base frame) and angle.
    axis: DVec3,
    angle: f64,
    duration: f64,
    mode: TargetMode,
    /// The arm's reach, m: the position rows of the Jacobian are divided by it
    /// for the manipulability.
    reach: f64,
    /// The rank of the position rows and of the whole task at a general
    /// configuration.
    ranks: (usize, usize),
}

impl CartesianPath {
    /// The path of a `Line` or `Arc` motion for `model`, followed in `mode`
    /// (`None` for the other motions).
    pub fn of(
        model: &Model,
        data: &mut Data,
        motion: &Motion,
        mode: TargetMode,
    ) -> Result<Option<CartesianPath>, String> {
        let (from, to, via, duration) = match motion {
            Motion::Line { from, to, duration } => (from, to, None, *duration),
            Motion::Arc {
                from,
                via,
                to,
                duration,
            } => (from, to, Some(*via), *duration),
            _ => return Ok(None),
        };
        let start = tool_pose(model, from);
        let p0 = start.translation;
        let curve = match via {
            None => Curve::Line {
                p0,
                delta: to.position - p0,
            },
            Some(pm) => Curve::arc(p0, pm, to.position)?,
        };
        let (axis, angle) = turn(&start.matrix3, to, mode);
        let reach = reach(model);
        Ok(Some(CartesianPath {
            curve,
            r0: start.matrix3,
            axis,
            angle,
            duration,
            mode,
            reach,
            ranks: general_ranks(model, data, mode, reach),
        }))
    }

    /// The tool's target at `s`, with its derivatives in `s`.
    fn at(&self, s: f64) -> Along {
        let (position, dp, ddp) = self.curve.at(s);
        Along {
            position,
            dp,
            ddp,
            rotation: DMat3::from_axis_angle(self.axis, s * self.angle) * self.r0,
            turn: self.angle * self.axis,
        }
    }

    /// `s(t)`, `sdot`, `sddot`: the quintic from 0 to 1, at rest at both ends
    /// (Craig (7.19)).
    fn timing(&self, t: f64) -> (f64, f64, f64) {
        let tau = (t / self.duration).clamp(0.0, 1.0);
        Basis::at(Degree::Quintic, tau, self.duration).apply(&[0.0, 0.0, 0.0, 1.0, 0.0, 0.0])
    }
}

/// The tool's target at one `s`: position and rotation, and their rates in `s`
/// (the angular rate `theta k` is constant, its own rate zero).
#[derive(Clone, Copy, Debug)]
struct Along {
    position: DVec3,
    dp: DVec3,
    ddp: DVec3,
    rotation: DMat3,
    turn: DVec3,
}

/// The turn from `r0` to the end's orientation: unit axis and angle (0 if the
/// end keeps the start's orientation, or only the position counts).
fn turn(r0: &DMat3, to: &Pose, mode: TargetMode) -> (DVec3, f64) {
    let Some(r1) = to.rotation else {
        return (DVec3::Z, 0.0);
    };
    let w = match mode {
        TargetMode::Position => DVec3::ZERO,
        TargetMode::Pose => rotation_log(&(r1 * r0.transpose())),
        TargetMode::PositionAxis => {
            // The least turn of the z axis: about z0 x z1 by the angle between them.
            let (z0, z1) = (r0.z_axis, r1.z_axis);
            let angle = angle_between(z0, z1);
            let k = z0.cross(z1);
            if k.length() > 1e-12 {
                k.normalize() * angle
            } else if angle > 1.0 {
                z0.any_orthonormal_vector() * angle // opposite axes: any perpendicular turn
            } else {
                DVec3::ZERO
            }
        }
    };
    let angle = w.length();
    if angle > 0.0 {
        (w / angle, angle)
    } else {
        (DVec3::Z, 0.0)
    }
}

/// A bound on how far the tool can be from the base: the D-H lengths and
/// offsets, the prismatic strokes and the tool's offset, added up.
fn reach(model: &Model) -> f64 {
    let joints: f64 = model
        .joints
        .iter()
        .map(|j| {
            let stroke = match j.kind {
                JointType::Prismatic => j.lower.abs().max(j.upper.abs()),
                JointType::Revolute => 0.0,
            };
            j.a.abs() + j.d.abs() + stroke
        })
        .sum();
    (joints + model.tool.translation.length()).max(1e-3)
}

/// The ranks of the position rows and of the whole task at a general
/// configuration: the largest found at a few fixed random ones within the limits.
fn general_ranks(model: &Model, data: &mut Data, mode: TargetMode, reach: f64) -> (usize, usize) {
    let mut rng = fastrand::Rng::with_seed(7);
    let mut q = [0.0; MAX_DOF];
    let mut ranks = (0, 0);
    for _ in 0..5 {
        for (j, (lo, hi)) in model.limits().enumerate() {
            q[j] = lo + (hi - lo) * rng.f64();
        }
        jacobian(model, data, &q[..model.dof()]);
        let rotation = data.tool.matrix3;
        let task = Task::at(mode, data, data.tool.translation, rotation);
        let (rows, m) = task.scaled_rows(reach);
        let n = model.dof();
        let rank = |w: [f64; 6]| w.iter().take_while(|&&x| x > RANK_TOLERANCE * w[0]).count();
        ranks = (
            ranks
                .0
                .max(rank(linalg::singular_values(&rows[..3 * n], 3, n))),
            ranks
                .1
                .max(rank(linalg::singular_values(&rows[..m * n], m, n))),
        );
    }
    ranks
}

/// The task at one configuration: the rows of the Jacobian and the errors.
struct Task {
    /// Position rows, `3 x n`, row-major.
    position: [f64; 3 * MAX_DOF],
    /// Orientation rows, `orientation_rows x n`.
    orientation: [f64; 3 * MAX_DOF],
    orientation_rows: usize,
    /// The position error, target less tool.
    e1: [f64; 3],
    /// The orientation error in the orientation rows' terms.
    e2: [f64; 3],
    position_error: f64,
    orientation_error: f64,
    /// The tool's z axis and, for `position+axis`, the two directions
    /// perpendicular to the target axis that the orientation rows measure along.
    z: DVec3,
    tangents: [DVec3; 2],
    n: usize,
}

impl Task {
    /// The task rows at the configuration `data` holds (after [`jacobian`]), for
    /// the target position `p` and rotation `r`.
    fn at(mode: TargetMode, data: &Data, p: DVec3, r: DMat3) -> Task {
        let n = data.dof;
        let mut task = Task {
            position: [0.0; 3 * MAX_DOF],
            orientation: [0.0; 3 * MAX_DOF],
            orientation_rows: 0,
            e1: [0.0; 3],
            e2: [0.0; 3],
            position_error: 0.0,
            orientation_error: 0.0,
            z: data.tool.matrix3.z_axis,
            tangents: [DVec3::ZERO; 2],
            n,
        };
        let dp = p - data.tool.translation;
        task.e1 = dp.to_array();
        task.position_error = dp.length();
        for j in 0..n {
            for row in 0..3 {
                task.position[row * n + j] = data.jacobian[j][row];
            }
        }
        let rotation = data.tool.matrix3;
        match mode {
            TargetMode::Position => {}
            TargetMode::Pose => {
                // The orientation error as a rotation vector in the base frame,
                // log(R_d R^T), removed by the angular velocity rows.
                let w = rotation_log(&(r * rotation.transpose()));
                task.e2 = w.to_array();
                task.orientation_error = w.length();
                for j in 0..n {
                    for row in 0..3 {
                        task.orientation[row * n + j] = data.jacobian[j][3 + row];
                    }
                }
                task.orientation_rows = 3;
            }
            TargetMode::PositionAxis => {
                // The tool's z axis z onto the target axis a: b . z = 0 for two b
                // perpendicular to a, whose rates are b . (omega x z) = (z x b) . omega.
                let (a, z) = (r.z_axis, rotation.z_axis);
                let (b1, b2) = a.any_orthonormal_pair();
                task.tangents = [b1, b2];
                for (k, b) in [b1, b2].into_iter().enumerate() {
                    task.e2[k] = -b.dot(z);
                    let zb = z.cross(b);
                    for j in 0..n {
                        let c = &data.jacobian[j];
                        task.orientation[k * n + j] = zb.x * c[3] + zb.y * c[4] + zb.z * c[5];
                    }
                }
                task.orientation_error = angle_between(z, a);
                task.orientation_rows = 2;
            }
        }
        task
    }

    /// The task's rows with the position rows divided by `reach`, so that they
    /// have no units: `(rows, count)`, the position rows first.
    fn scaled_rows(&self, reach: f64) -> ([f64; 6 * MAX_DOF], usize) {
        let n = self.n;
        let mut rows = [0.0; 6 * MAX_DOF];
        for (k, x) in self.position[..3 * n].iter().enumerate() {
            rows[k] = x / reach;
        }
        let m2 = self.orientation_rows;
        rows[3 * n..(3 + m2) * n].copy_from_slice(&self.orientation[..m2 * n]);
        (rows, 3 + m2)
    }

    /// The smaller manipulability of the position rows and of the whole task,
    /// each the product of its `ranks` largest singular values.
    fn manipulability(&self, reach: f64, ranks: (usize, usize)) -> f64 {
        let (rows, m) = self.scaled_rows(reach);
        let n = self.n;
        manipulability(&rows[..3 * n], 3, n, ranks.0).min(manipulability(
            &rows[..m * n],
            m,
            n,
            ranks.1,
        ))
    }
}

/// The task-priority solution of a task's rows (see the module docs):
/// `dq = J1^+ r1 + (J2 N1)^+ (r2 - J2 J1^+ r1)` for any right sides `r1` (position
/// rows) and `r2` (orientation rows), the pseudo-inverses formed once.
#[derive(Clone, Copy)]
struct Priority {
    /// `J1^+`, `n x 3`.
    j1p: [f64; 3 * MAX_DOF],
    /// `J2 J1^+`, `m2 x 3`.
    j2j1p: [f64; 9],
    /// `(J2 N1)^+`, `n x m2`.
    bp: [f64; 3 * MAX_DOF],
    m2: usize,
    n: usize,
}

impl Priority {
    fn of(task: &Task) -> Priority {
        let (n, m2) = (task.n, task.orientation_rows);
        let mut p = Priority {
            j1p: [0.0; 3 * MAX_DOF],
            j2j1p: [0.0; 9],
            bp: [0.0; 3 * MAX_DOF],
            m2,
            n,
        };
        linalg::pseudo_inverse(&task.position, 3, n, 0.0, &mut p.j1p);
        if m2 == 0 {
            return p;
        }
        // B = J2 N1 = J2 - (J2 J1^+) J1.
        for r in 0..m2 {
            for c in 0..3 {
                p.j2j1p[r * 3 + c] = (0..n)
                    .map(|k| task.orientation[r * n + k] * p.j1p[k * 3 + c])
                    .sum();
            }
        }
        let mut b = [0.0; 3 * MAX_DOF];
        for r in 0..m2 {
            for j in 0..n {
                b[r * n + j] = task.orientation[r * n + j]
                    - (0..3)
                        .map(|c| p.j2j1p[r * 3 + c] * task.position[c * n + j])
                        .sum::<f64>();
            }
        }
        // B's entries are J2's less their part along J1's rows: measure its rank
        // against J2's size, for when nothing is left (no freedom beyond the position).
        let scale = task.orientation[..m2 * n]
            .iter()
            .map(|x| x * x)
            .sum::<f64>()
            .sqrt();
        linalg::pseudo_inverse(&b[..m2 * n], m2, n, scale, &mut p.bp);
        p
    }

    /// `J1^+ r1 + (J2 N1)^+ (r2 - J2 J1^+ r1)` into `out`.
    fn solve(&self, r1: &[f64; 3], r2: &[f64; 3], out: &mut [f64; MAX_DOF]) {
        let (n, m2) = (self.n, self.m2);
        for j in 0..n {
            out[j] = (0..3).map(|k| self.j1p[j * 3 + k] * r1[k]).sum();
        }
        let mut rest = [0.0; 3];
        for r in 0..m2 {
            rest[r] = r2[r] - (0..3).map(|c| self.j2j1p[r * 3 + c] * r1[c]).sum::<f64>();
        }
        for j in 0..n {
            out[j] += (0..m2).map(|k| self.bp[j * m2 + k] * rest[k]).sum::<f64>();
        }
    }
}

/// The product of the `rank` largest singular values of `a` (`m x n`): with
/// every one of them, `sqrt(det(A A^T))` (or `A^T A`), Yoshikawa's measure.
fn manipulability(a: &[f64], m: usize, n: usize, rank: usize) -> f64 {
    let mut g = [0.0; MAX_SQUARE];
    let size = linalg::gram(a, m, n, &mut g);
    if rank >= size {
        linalg::determinant(&mut g[..size * size], size)
            .max(0.0)
            .sqrt()
    } else {
        linalg::singular_values(a, m, n)[..rank].iter().product()
    }
}

/// Why following stopped.
struct Stop {
    kind: WarningKind,
    message: String,
}

/// What a solve found besides q.
struct Solved {
    /// The smaller of the two manipulabilities (infinite when not measured).
    manipulability: f64,
    /// How far the orientation is from its target, rad.
    orientation_error: f64,
    /// The task at the solution, and its task-priority solver.
    task: Task,
    priority: Priority,
}

/// Solves the joints at path parameter `s` by Newton's method from `q`; with
/// `measure`, measures the manipulability there too.
fn solve(
    model: &Model,
    data: &mut Data,
    path: &CartesianPath,
    s: f64,
    q: &mut [f64; MAX_DOF],
    measure: bool,
) -> Result<Solved, Stop> {
    let n = model.dof();
    let target = path.at(s);
    let mut dq = [0.0; MAX_DOF];
    for iteration in 0..=MAX_NEWTON {
        jacobian(model, data, &q[..n]);
        let task = Task::at(path.mode, data, target.position, target.rotation);
        let priority = Priority::of(&task);
        priority.solve(&task.e1, &task.e2, &mut dq);
        let size = dq[..n].iter().fold(0.0_f64, |m, x| m.max(x.abs()));
        let on_path = task.position_error <= POSITION_TOLERANCE;

        if on_path
            && (size <= STEP_TOLERANCE || (iteration == MAX_NEWTON && size <= LOOSE_STEP_TOLERANCE))
        {
            let manipulability = if measure {
                task.manipulability(path.reach, path.ranks)
            } else {
                f64::INFINITY
            };
            return Ok(Solved {
                manipulability,
                orientation_error: task.orientation_error,
                task,
                priority,
            });
        }
        if iteration == MAX_NEWTON || !size.is_finite() {
            return Err(Stop {
                kind: WarningKind::Unreachable, // or singular: `report` decides
                message: format!(
                    "inverse kinematics could not keep the tool on the path (it stays {} m from it)",
                    show(task.position_error)
                ),
            });
        }
        for j in 0..n {
            q[j] += dq[j];
        }
    }
    unreachable!("the loop returns")
}

/// The joint path's state at one `s`: `Q`, `Q'`, `Q''`.
#[derive(Clone, Copy)]
struct Point {
    s: f64,
    q: [f64; MAX_DOF],
    d1: [f64; MAX_DOF],
    d2: [f64; MAX_DOF],
}

impl Point {
    /// Taylor's prediction of the joints at `s`.
    fn predict(&self, s: f64, n: usize) -> [f64; MAX_DOF] {
        let ds = s - self.s;
        let mut q = self.q;
        for j in 0..n {
            q[j] += self.d1[j] * ds + 0.5 * self.d2[j] * ds * ds;
        }
        q
    }
}

/// Follows `path` into `out` (already reset): every sample's time, `q`, `qd`,
/// `qdd` and orientation error, until the end or the first problem, which it
/// reports.
pub fn follow(
    model: &Model,
    data: &mut Data,
    path: &CartesianPath,
    from: &[f64],
    spec: &Spec,
    out: &mut Trajectory,
) {
    let n = model.dof();
    let samples = spec.samples;
    let mut last = Point {
        s: 0.0,
        q: [0.0; MAX_DOF],
        d1: [0.0; MAX_DOF],
        d2: [0.0; MAX_DOF],
    };
    last.q[..n].copy_from_slice(from);
    for k in 0..samples {
        let t = sample_time(path.duration, k, samples);
        let (s, sd, sdd) = path.timing(t);
        match advance(model, data, path, spec, &mut last, s) {
            Ok(solved) => {
                let (mut qd, mut qdd) = ([0.0; MAX_DOF], [0.0; MAX_DOF]);
                for j in 0..n {
                    // The chain rule: qd = Q' sdot, qdd = Q'' sdot^2 + Q' sddot.
                    qd[j] = last.d1[j] * sd;
                    qdd[j] = last.d2[j] * sd * sd + last.d1[j] * sdd;
                }
                out.push(t, &last.q[..n], &qd[..n], &qdd[..n]);
                out.orientation_error.push(solved.orientation_error);
                out.manipulability.push(solved.manipulability);
            }
            Err(stop) => {
                report(model, data, path, spec, out, k, t, stop, &last.q[..n]);
                if out.is_empty() {
                    // The start is always kept: it is `from`, at rest.
                    out.push(0.0, from, &[0.0; MAX_DOF][..n], &[0.0; MAX_DOF][..n]);
                    out.orientation_error.push(0.0);
                    out.manipulability.push(0.0);
                }
                return;
            }
        }
    }
}

/// Moves `last` along the path to `s`, in steps of at most [`MAX_DS`], each
/// solved and checked; then `Q'` and `Q''` at `s`. Returns what the solve at `s`
/// measured.
fn advance(
    model: &Model,
    data: &mut Data,
    path: &CartesianPath,
    spec: &Spec,
    last: &mut Point,
    s: f64,
) -> Result<Solved, Stop> {
    let n = model.dof();
    let from = *last;
    let steps = (((s - from.s) / MAX_DS).ceil() as usize).max(1);
    let mut previous = from.q;
    let mut solved = None;
    for step in 1..=steps {
        let si = if step == steps {
            s
        } else {
            from.s + (s - from.s) * step as f64 / steps as f64
        };
        let predicted = from.predict(si, n);
        let mut q = predicted;
        let found = solve(model, data, path, si, &mut q, true)?;
        let jump = |a: &[f64; MAX_DOF], b: &[f64; MAX_DOF], limit: f64| {
            (0..n).find(|&j| (a[j] - b[j]).abs() > limit)
        };
        if let Some(j) =
            jump(&q, &predicted, MAX_CORRECTION).or_else(|| jump(&q, &previous, MAX_STEP))
        {
            return Err(Stop {
                kind: WarningKind::Singular,
                message: format!(
                    "joints[{j}] would jump by {} (a change of IK branch at a singularity)",
                    show(q[j] - previous[j])
                ),
            });
        }
        if found.manipulability < spec.min_manipulability {
            return Err(Stop {
                kind: WarningKind::Singular,
                message: format!(
                    "the manipulability {} is below {} (near a singularity)",
                    show(found.manipulability),
                    show(spec.min_manipulability)
                ),
            });
        }
        previous = q;
        solved = Some(found);
    }
    let solved = solved.expect("at least one step");
    // The Jacobian's rates are exact where the task has one solution: met
    // whole, and no joints to spare. (For a redundant arm the derivative of the
    // least-norm rate is not the least-norm acceleration.)
    let unique = path.ranks.1 == n;
    let met = path.mode == TargetMode::Position || solved.orientation_error <= ORIENTATION_REACHED;
    let (d1, d2) = if unique && met {
        rates(model, data, path, s, &previous, &solved)
    } else {
        rates_by_differences(model, data, path, &from, s, &previous)
    };
    *last = Point {
        s,
        q: previous,
        d1,
        d2,
    };
    Ok(solved)
}

/// `Q'` and `Q''` at `s` where the whole task is met (the orientation too) by
/// one configuration and no other nearby (as many task rows as joints):
/// the task-priority solutions of `J Q' = x'` and `J Q'' = x'' - J' Q'`, with
/// `J' Q'` the tool's acceleration at `Q'' = 0` (Newton-Euler's outward pass
/// without gravity, Craig (6.45)-(6.47), run by [`coriolis`] with `Q'` as the
/// rates, moved from the last frame to the tool point).
fn rates(
    model: &Model,
    data: &mut Data,
    path: &CartesianPath,
    s: f64,
    q: &[f64; MAX_DOF],
    solved: &Solved,
) -> ([f64; MAX_DOF], [f64; MAX_DOF]) {
    let n = model.dof();
    let target = path.at(s);
    let task = &solved.task;
    let a = target.rotation.z_axis;
    let (mut d1, mut d2) = ([0.0; MAX_DOF], [0.0; MAX_DOF]);
    // First rates: the position's dp/ds; the rotation's theta k, or the target
    // axis's a' = theta k x a along each tangent.
    let mut r2 = [0.0; 3];
    match path.mode {
        TargetMode::Position => {}
        TargetMode::Pose => r2 = target.turn.to_array(),
        TargetMode::PositionAxis => {
            let da = target.turn.cross(a);
            for (k, b) in task.tangents.iter().enumerate() {
                r2[k] = b.dot(da);
            }
        }
    }
    solved.priority.solve(&target.dp.to_array(), &r2, &mut d1);
    // The tool's acceleration at Q'' = 0. `jacobian` left the frames at q.
    let rotation = data.joint_world[n - 1].matrix3;
    let tool_point = model.tool_in_last_joint().translation;
    coriolis(model, data, &q[..n], &d1[..n]);
    let (w, wd, vd) = (data.omega[n - 1], data.omegadot[n - 1], data.vdot[n - 1]);
    let accel0 = rotation * (vd + wd.cross(tool_point) + w.cross(w.cross(tool_point)));
    let (alpha0, omega) = (rotation * wd, rotation * w);
    let mut r2 = [0.0; 3];
    match path.mode {
        TargetMode::Position => {}
        // theta k is constant: its own rate is zero.
        TargetMode::Pose => r2 = (-alpha0).to_array(),
        TargetMode::PositionAxis => {
            // z'' = alpha x z + omega x (omega x z) must be the axis's
            // a'' = theta k x (theta k x a), along each tangent b.
            let dda = target.turn.cross(target.turn.cross(a));
            let z = task.z;
            for (k, b) in task.tangents.iter().enumerate() {
                r2[k] = b.dot(dda) - b.dot(omega.cross(omega.cross(z))) - z.cross(*b).dot(alpha0);
            }
        }
    }
    solved
        .priority
        .solve(&(target.ddp - accel0).to_array(), &r2, &mut d2);
    (d1, d2)
}

/// `Q'` and `Q''` at `s` by central differences of the joint path, for where
/// the orientation is not met exactly: the joints solved at `s +- delta` from
/// Taylor's prediction; one-sided where the path cannot be followed beyond an
/// end. `from` is the previous point (for its derivatives).
fn rates_by_differences(
    model: &Model,
    data: &mut Data,
    path: &CartesianPath,
    from: &Point,
    s: f64,
    q: &[f64; MAX_DOF],
) -> ([f64; MAX_DOF], [f64; MAX_DOF]) {
    let n = model.dof();
    // Taylor's derivatives here, to predict the joints at s +- delta.
    let mut here = Point { s, q: *q, ..*from };
    for j in 0..n {
        here.d1[j] += from.d2[j] * (s - from.s);
    }
    let mut side = |ds: f64| -> Option<[f64; MAX_DOF]> {
        let mut q = here.predict(s + ds, n);
        solve(model, data, path, s + ds, &mut q, false)
            .ok()
            .map(|_| q)
    };
    match (side(DELTA), side(-DELTA)) {
        (Some(plus), Some(minus)) => differences(&minus, &here.q, &plus, DELTA, n),
        (Some(plus), None) => match side(2.0 * DELTA) {
            Some(plus2) => differences_one_sided(&here.q, &plus, &plus2, DELTA, n),
            None => (from.d1, from.d2),
        },
        (None, Some(minus)) => match side(-2.0 * DELTA) {
            Some(minus2) => differences_one_sided(&here.q, &minus, &minus2, -DELTA, n),
            None => (from.d1, from.d2),
        },
        (None, None) => (from.d1, from.d2),
    }
}

/// `Q' = (Q+ - Q-) / 2h`, `Q'' = (Q+ - 2 Q + Q-) / h^2`.
fn differences(
    minus: &[f64; MAX_DOF],
    q: &[f64; MAX_DOF],
    plus: &[f64; MAX_DOF],
    h: f64,
    n: usize,
) -> ([f64; MAX_DOF], [f64; MAX_DOF]) {
    let (mut d1, mut d2) = ([0.0; MAX_DOF], [0.0; MAX_DOF]);
    for j in 0..n {
        d1[j] = (plus[j] - minus[j]) / (2.0 * h);
        d2[j] = (plus[j] - 2.0 * q[j] + minus[j]) / (h * h);
    }
    (d1, d2)
}

/// From `Q`, `Q(s + h)`, `Q(s + 2h)` (`h` of either sign):
/// `Q' = (-3 Q + 4 Q1 - Q2) / 2h`, `Q'' = (Q - 2 Q1 + Q2) / h^2`.
fn differences_one_sided(
    q: &[f64; MAX_DOF],
    q1: &[f64; MAX_DOF],
    q2: &[f64; MAX_DOF],
    h: f64,
    n: usize,
) -> ([f64; MAX_DOF], [f64; MAX_DOF]) {
    let (mut d1, mut d2) = ([0.0; MAX_DOF], [0.0; MAX_DOF]);
    for j in 0..n {
        d1[j] = (-3.0 * q[j] + 4.0 * q1[j] - q2[j]) / (2.0 * h);
        d2[j] = (q[j] - 2.0 * q1[j] + q2[j]) / (h * h);
    }
    (d1, d2)
}

/// Time of sample `k` of `samples` over `duration`, the last exactly `duration`.
pub(super) fn sample_time(duration: f64, k: usize, samples: usize) -> f64 {
    if k + 1 == samples {
        duration
    } else {
        duration * k as f64 / (samples - 1) as f64
    }
}

/// Reports a stop at sample `k` (time `t`); then, after a singular stop, the
/// first later sample out of reach.
#[allow(clippy::too_many_arguments)]
fn report(
    model: &Model,
    data: &mut Data,
    path: &CartesianPath,
    spec: &Spec,
    out: &mut Trajectory,
    k: usize,
    t: f64,
    stop: Stop,
    last: &[f64],
) {
    // Reachable: some configuration puts the tool origin on the point.
    let options = IkOptions {
        seed: Some(last.to_vec()),
        max_restarts: 10,
        ..IkOptions::default()
    };
    let reachable = |data: &mut Data, t: f64| {
        let p = path.at(path.timing(t).0).position;
        let target = Target::new(TargetMode::Position, p, DMat3::IDENTITY);
        ik::solve_with(model, data, &target, &options).is_ok_and(|a| a.status == IkStatus::Reached)
    };
    let (mut kind, mut message) = (stop.kind, stop.message);
    if kind == WarningKind::Unreachable {
        if reachable(data, t) {
            kind = WarningKind::Singular;
            message += ", though the point is reachable on another IK branch: a singularity";
        } else {
            message = format!("the path's point at t = {} s is out of reach", show(t));
        }
    }
    out.warn(Warning {
        sample: k,
        t,
        kind,
        joint: None,
        message: format!("{message}; the path stops before this sample"),
    });
    if kind == WarningKind::Singular {
        let time = |j| sample_time(path.duration, j, spec.samples);
        if let Some(j) = (k..spec.samples).find(|&j| !reachable(data, time(j))) {
            out.warn(Warning {
                sample: j,
                t: time(j),
                kind: WarningKind::Unreachable,
                joint: None,
                message: format!(
                    "the path's point at t = {} s is out of reach",
                    show(time(j))
                ),
            });
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::presets::preset;

    #[test]
    fn the_rates_from_the_jacobian_are_the_differences_of_the_joint_path() {
        // A PUMA line with a turn of the tool, and a planar arm's position task.
        for (name, mode, from, to) in [
            (
                "puma560",
                TargetMode::Pose,
                [0.3, -0.9, 0.6, 0.4, 0.7, -0.2],
                [0.5, -0.7, 0.4, 0.6, 0.5, 0.0],
            ),
            (
                "puma560",
                TargetMode::PositionAxis,
                [0.3, -0.9, 0.6, 0.4, 0.7, -0.2],
                [0.5, -0.7, 0.4, 0.6, 0.5, 0.0],
            ),
            (
                "planar2r",
                TargetMode::Position,
                [0.3, 1.2, 0.0, 0.0, 0.0, 0.0],
                [0.6, 0.9, 0.0, 0.0, 0.0, 0.0],
            ),
        ] {
            let arm = preset(name).unwrap();
            let n = arm.dof();
            let mut data = Data::new(&arm);
            let end = tool_pose(&arm, &to[..n]);
            let motion = Motion::Line {
                from: from[..n].to_vec(),
                to: Pose {
                    position: end.translation,
                    rotation: Some(end.matrix3),
                },
                duration: 1.0,
            };
            let path = CartesianPath::of(&arm, &mut data, &motion, mode)
                .unwrap()
                .unwrap();
            // Follow to s = 0.4, then compare both ways of finding Q' and Q''.
            let mut point = Point {
                s: 0.0,
                q: [0.0; MAX_DOF],
                d1: [0.0; MAX_DOF],
                d2: [0.0; MAX_DOF],
            };
            point.q[..n].copy_from_slice(&from[..n]);
            let spec = Spec::new(motion.clone());
            for k in 0..=40 {
                advance(&arm, &mut data, &path, &spec, &mut point, k as f64 / 100.0)
                    .ok()
                    .unwrap();
            }
            let solved = solve(&arm, &mut data, &path, 0.4, &mut point.q.clone(), false)
                .ok()
                .unwrap();
            let (a1, a2) = rates(&arm, &mut data, &path, 0.4, &point.q, &solved);
            let (f1, f2) = rates_by_differences(&arm, &mut data, &path, &point, 0.4, &point.q);
            for j in 0..n {
                assert!(
                    (a1[j] - f1[j]).abs() < 1e-7 * (1.0 + a1[j].abs()),
                    "{name} {mode:?} Q'[{j}]: {} vs {}",
                    a1[j],
                    f1[j]
                );
                assert!(
                    (a2[j] - f2[j]).abs() < 1e-5 * (1.0 + a2[j].abs()),
                    "{name} {mode:?} Q''[{j}]: {} vs {}",
                    a2[j],
                    f2[j]
                );
            }
        }
    }
}
