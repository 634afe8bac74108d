//! Numeric inverse kinematics for any arm of the kit: Levenberg-Marquardt on the
//! weighted pose residual, inside the joint limits, with random restarts.
//!
//! # Why Levenberg-Marquardt
//! Newton-Raphson on the Jacobian (KDL's solver) takes huge steps at a singular
//! configuration and fails on targets it cannot reach; plain damped least squares
//! with a fixed damping is either slow (large damping) or unstable near
//! singularities (small damping). Levenberg-Marquardt minimises the weighted
//! squared error `E(q) = 1/2 e(q)^T e(q)` with a damping that adapts:
//! Sugihara's choice `lambda = E_k + w_N` (Sugihara 2011) is large far from the
//! target, where Gauss-Newton's linear model is poor, and vanishes (down to the
//! small bias `w_N`) near it, where Gauss-Newton converges quadratically. Because it
//! minimises `E` rather than solving `e = 0`, it converges whether or not the
//! target is reachable ("solvability-unconcerned"): for a pose a 5-axis arm cannot
//! take it ends at the least-squares nearest pose, which is what the kit reports
//! (status `Nearest`, with the errors that remain).
//!
//! # Steps
//! Each iteration solves `(H + lambda I) h = g`, with `H = J^T J` and `g = J^T e`
//! (Madsen, Nielsen & Tingleff 2004, eq. (3.13)), by an `L D L^T` factorization.
//! The trial point `q + h` is kept inside the joint limits and accepted only if it
//! lowers `E`. A rejected step raises the damping by Nielsen's rule
//! (`mu *= nu, nu *= 2`), an accepted one lowers it by the gain ratio (Nielsen
//! 1999; Madsen, Nielsen & Tingleff 2004, algorithm 3.16), down to a tenth of
//! Sugihara's `E_k + w_N`.
//!
//! # Joint limits
//! A revolute joint whose step leaves its range comes back a whole turn lower or
//! higher if that fits (the pose is the same). Otherwise the joint is held at the
//! stop and the step solved again for the other joints, so that they make up for
//! it; a joint that the descent direction presses against its stop stays there for
//! the step (the active set of Bertsekas 1982's projected Newton method). Clamping
//! after the fact instead would waste the step of every joint.
//!
//! # Restarts, and when to stop
//! An attempt ends when the target is reached, when it has converged elsewhere
//! (the gradient, the step or the progress is nothing: a local minimum), when it
//! is on a plateau (it has gained little over its last few steps while still far:
//! almost always against a joint limit, and a restart is cheaper than the crawl),
//! or when its iterations are spent. The first attempt starts at the seed, the
//! others at random configurations inside the limits, from a fixed-seed generator
//! (the same `random_seed`, the same answer), as TRAC-IK restarts KDL's solver
//! (Beeson & Ames 2015).
//!
//! The joint limits make local minima of their own: an attempt that descends
//! into a stop stays there, pressed against it, when the solution lies beyond a
//! long way round. For a LittleRA target whose one solution has three joints near
//! their stops, 98.6 % of random starts ended so. So an attempt that stops
//! against a limit without reaching the target is followed by one from the same
//! start with the revolute joints' stops taken away (each turns freely): that
//! descent reaches a solution from most starts, and it counts if whole turns
//! bring every angle inside its limits (23 % of the starts for that target).
//! The retry counts as a restart.
//!
//! A reached configuration gets one more step, nearly Gauss-Newton, which
//! usually takes its errors from just under the tolerance to rounding level. If no
//! attempt reaches the target, the best one is finished without the plateau rule
//! and with a larger budget, to the least-squares nearest configuration.
//!
//! Nothing here allocates except the returned [`IkSolution`]: the workspace is a
//! few fixed-size arrays on the stack and the caller's [`Data`].

use std::f64::consts::TAU;

use glam::{DAffine3, DVec3};

use super::{
    angle_between, errors, fit_to_limits, joint_distance, status_of, IkOptions, IkSolution, Solver,
    Status, Target, TargetMode,
};
use crate::kinematics::jacobian;
use crate::linalg::MAX_SQUARE;
use crate::model::{JointType, Model, MAX_DOF};
use crate::transforms::rotation_log;
use crate::Data;

/// Sugihara's bias `w_N` in the damping `E_k + w_N`: it keeps `H + lambda I`
/// positive definite at a singularity and when `E_k` reaches zero. Sugihara 2011
/// takes 1e-3 for a human-sized arm; the kit's arms are smaller (LittleRA reaches
/// 0.3 m, so `J^T J` has entries near 0.01), and with 1e-3 the last iterations
/// crawl (measured on the presets: 1-6 % of random targets not reached at all,
/// against none with 1e-6).
const BIAS: f64 = 1e-6;

/// The lowest damping multiplier `mu` in `lambda = mu (E_k + w_N)`. Sugihara's
/// damping is `mu = 1`; letting Nielsen's rule lower it to a tenth after good steps
/// cuts the iterations by about a third on the presets (0.01 and below gain
/// nothing more and cost iterations on the Panda).
const MU_MIN: f64 = 0.1;

/// A damping multiplier beyond which the step is nothing: the attempt has stalled.
const MU_MAX: f64 = 1e14;

/// A step (largest joint change, rad or m) this small means the attempt has stalled.
const STEP_MIN: f64 = 1e-12;

/// The attempt is at a stationary point of `E` (first-order optimal, the gradient
/// test of Madsen, Nielsen & Tingleff 2004, eq. (3.15), made scale-free) when every
/// free joint's Jacobian column is this close to orthogonal to the residual:
/// `|g_j| <= STATIONARY |J_j| |e|`. At the least-squares nearest pose of an
/// unreachable target the steps need not shrink (a redundant arm slides along a
/// whole set of equally near configurations), but this holds.
const STATIONARY: f64 = 1e-7;

/// An accepted step that lowers `E` by less than this fraction of it also means
/// the attempt has converged, to the precision that matters (the remaining slow
/// approach to an unreachable target's nearest pose, at the arm's stretched-out
/// boundary where Gauss-Newton's model lacks the curvature, moves the tool by
/// nanometres).
const PROGRESS_MIN: f64 = 1e-10;

/// The iteration budget of the last attempt, which finishes the best one when no
/// attempt reached the target, in multiples of `max_iterations`: the convergence to
/// a nearest pose is only linear.
const FINISH_BUDGET: usize = 10;

/// An exploring attempt that has lowered its cost by less than [`PLATEAU_RATIO`]
/// over its last `PLATEAU_STEPS` accepted steps is on a plateau: almost always a
/// local minimum against a joint limit, which an attempt crawls along for tens of
/// iterations. A restart is cheaper.
const PLATEAU_STEPS: usize = 3;

/// See [`PLATEAU_STEPS`].
const PLATEAU_RATIO: f64 = 0.8;

/// Accepted steps before the plateau rule applies: from a singular seed (the planar
/// arm stretched out) the first steps gain little, and then converge.
const PLATEAU_GRACE: usize = 5;

/// The plateau rule applies only while an error is above this (m or rad, or the
/// tolerance if that is larger): nearer, a slow approach (to a solution at a
/// singularity, where the convergence is only linear) is worth finishing.
const PLATEAU_NEAR: f64 = 1e-3;

/// Distinct solutions differ by more than this joint distance (Euclidean, rad or m).
const DISTINCT: f64 = 1e-3;

/// How an attempt ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum End {
    /// The tool is on the target within the tolerances.
    Reached,
    /// The step shrank to nothing: a minimum of the error (local or, for an
    /// unreachable target, the least-squares nearest pose).
    Stalled,
    /// The plateau rule gave up on an exploring attempt (see [`PLATEAU_STEPS`]).
    Plateau,
    /// The iteration budget ran out while the error was still falling.
    Budget,
}

/// How an attempt ended, and where.
#[derive(Clone, Copy, Debug)]
struct Outcome {
    end: End,
    /// The cost `E` at the attempt's configuration.
    cost: f64,
    /// Its position error, m.
    position: f64,
    /// Its orientation error, rad.
    orientation: f64,
    /// Forward kinematics and Jacobians evaluated.
    iterations: usize,
}

/// The weighted residual at one configuration.
#[derive(Clone, Copy, Debug)]
struct Residual {
    /// `e`: weighted position error (3 rows), then weighted orientation or axis
    /// error (3 rows, zero for `Position`).
    e: [f64; 6],
    /// `E = 1/2 e^T e`, the cost Levenberg-Marquardt lowers.
    cost: f64,
    /// Unweighted position error, m.
    position: f64,
    /// Unweighted orientation error, rad (as [`errors`] measures it).
    orientation: f64,
}

/// What every attempt of one solve shares.
struct Problem<'a> {
    model: &'a Model,
    target: &'a Target,
    /// The target's approach, made unit length.
    approach: DVec3,
    /// Joints.
    n: usize,
    /// Per joint: lower, upper limit, and whether whole turns may wrap it.
    lower: [f64; MAX_DOF],
    upper: [f64; MAX_DOF],
    wraps: [bool; MAX_DOF],
    position_tolerance: f64,
    orientation_tolerance: f64,
    max_iterations: usize,
}

/// The workspace of the iterations, on the stack.
struct Work {
    /// Weighted Jacobian of the residual's model, column j = joint j.
    cols: [[f64; 6]; MAX_DOF],
    /// `H = J^T J`, row-major `n x n`.
    h: [f64; MAX_SQUARE],
    /// `H + lambda I`, with the rows and columns of held joints made unit ones.
    a: [f64; MAX_SQUARE],
    /// `g = J^T e`, the steepest-descent direction of `E`.
    g: [f64; MAX_DOF],
    /// The step.
    step: [f64; MAX_DOF],
    /// The trial configuration.
    trial: [f64; MAX_DOF],
}

impl Work {
    fn new() -> Self {
        Work {
            cols: [[0.0; 6]; MAX_DOF],
            h: [0.0; MAX_SQUARE],
            a: [0.0; MAX_SQUARE],
            g: [0.0; MAX_DOF],
            step: [0.0; MAX_DOF],
            trial: [0.0; MAX_DOF],
        }
    }
}

/// Solves `target` numerically from `seed` (see the module docs for the method).
///
/// The answer's `q` is the first configuration that reaches the target (or, with
/// `options.all`, the reached one nearest the seed), each revolute angle moved by
/// whole turns to the value inside its limits nearest the seed. If no attempt
/// reaches it, `q` is the configuration of lowest weighted error found, with status
/// `Nearest` if some attempt converged there and `Failed` if every attempt ran out
/// of iterations first. The errors are measured by forward kinematics on `q`.
/// `iterations` counts every forward-kinematics-and-Jacobian evaluation over all
/// attempts; `restarts` the random restarts made.
///
/// Never panics and never returns NaN: a target or seed that does not fit the model
/// (the checks of [`super::solve`] bypassed) gives `Failed` with infinite errors.
pub fn solve(
    model: &Model,
    data: &mut Data,
    target: &Target,
    seed: &[f64],
    options: &IkOptions,
) -> IkSolution {
    let n = model.dof();
    if n == 0 || n > MAX_DOF || seed.len() != n || target.validate().is_err() {
        return unusable(model, seed);
    }
    let mut own_data;
    let data = if data.dof == n {
        data
    } else {
        own_data = Data::new(model);
        &mut own_data
    };
    let problem = Problem::new(model, target, options);

    // The seed, moved into the limits (non-finite entries replaced by the range's
    // middle).
    let mut start = [0.0; MAX_DOF];
    for j in 0..n {
        let x = if seed[j].is_finite() {
            seed[j]
        } else {
            0.5 * (problem.lower[j] + problem.upper[j])
        };
        start[j] = problem.project(j, x).0;
    }

    let near = seed_or(&start[..n], seed);
    let mut rng = fastrand::Rng::with_seed(options.random_seed);
    let mut work = Work::new();
    let mut q = [0.0; MAX_DOF];
    let mut best = start;
    let mut best_cost = f64::INFINITY;
    // The errors of `best`, once measured by forward kinematics.
    let mut best_errors = None;
    let mut converged = false;
    let mut iterations = 0;
    let mut restarts = 0;
    let mut solutions: Vec<Vec<f64>> = Vec::new();

    // An attempt that stops against a joint limit without reaching the target is
    // followed by one from the same start with the revolute joints' stops taken
    // away (`relaxed`), which counts as a restart.
    let relaxed = problem.relaxed();
    let mut retry_relaxed: Option<[f64; MAX_DOF]> = None;
    for attempt in 0..=options.max_restarts {
        let from = retry_relaxed.take();
        let free = from.is_some();
        if let Some(from) = from {
            q = from;
        } else if attempt == 0 {
            q = start;
        } else {
            for j in 0..n {
                q[j] = problem.lower[j] + (problem.upper[j] - problem.lower[j]) * rng.f64();
            }
        }
        if attempt > 0 {
            restarts += 1;
        }
        let began = q;
        let outcome = if free {
            relaxed.attempt(data, &mut work, &mut q, true)
        } else {
            problem.attempt(data, &mut work, &mut q, true)
        };
        iterations += outcome.iterations;
        if free {
            // Only a solution that whole turns bring inside the limits counts; its
            // polishing step must fit too, or the solution stands unpolished.
            if outcome.end != End::Reached || !fit_to_limits(model, &mut q[..n], near) {
                continue;
            }
            if !fit_to_limits(model, &mut work.trial[..n], near) {
                work.trial = q;
            }
        } else if outcome.end != End::Reached && problem.against_a_stop(&q) {
            retry_relaxed = Some(began);
        }
        if outcome.end == End::Reached {
            let measured = problem.polished(&mut q, &work.trial, &outcome, near);
            if !options.all {
                best = q;
                best_errors = Some(measured);
                break;
            }
            if solutions
                .iter()
                .all(|s| joint_distance(s, &q[..n]) > DISTINCT * DISTINCT)
            {
                solutions.push(q[..n].to_vec());
            }
        } else {
            converged |= outcome.end == End::Stalled;
            if solutions.is_empty() && outcome.cost < best_cost {
                best = q;
                best_cost = outcome.cost;
            }
        }
    }

    if !solutions.is_empty() {
        // Every distinct solution, nearest the seed first.
        solutions.sort_by(|a, b| joint_distance(a, near).total_cmp(&joint_distance(b, near)));
        best[..n].copy_from_slice(&solutions[0]);
    } else if best_errors.is_none() && best_cost.is_finite() {
        // Nothing reached: finish the best attempt without the plateau rule, to the
        // least-squares nearest configuration (or, rarely, to the target).
        q = best;
        let outcome = problem.attempt(data, &mut work, &mut q, false);
        iterations += outcome.iterations;
        converged |= outcome.end == End::Stalled;
        if outcome.end == End::Reached {
            best_errors = Some(problem.polished(&mut q, &work.trial, &outcome, near));
            best = q;
        } else if outcome.cost <= best_cost {
            best = q;
        }
    }
    let q = best[..n].to_vec();
    let (position_error, orientation_error) =
        finite(best_errors.unwrap_or_else(|| errors(model, target, &q)));
    let status = match status_of((position_error, orientation_error), options) {
        Status::Reached => Status::Reached,
        _ if converged => Status::Nearest,
        _ => Status::Failed,
    };
    if solutions.is_empty() || status != Status::Reached {
        solutions = vec![q.clone()];
    }
    // The numeric solver stays within the limits: every solution it reached fits.
    let found = if status == Status::Reached {
        solutions.len()
    } else {
        0
    };
    IkSolution {
        q,
        status,
        position_error,
        orientation_error,
        iterations,
        restarts,
        solutions,
        solver: Solver::Numeric,
        branches: found,
        within_limits: found,
    }
}

/// The seed to order solutions by: the caller's when it is usable, else the start.
fn seed_or<'a>(start: &'a [f64], seed: &'a [f64]) -> &'a [f64] {
    if seed.iter().all(|x| x.is_finite()) {
        seed
    } else {
        start
    }
}

/// Errors with anything non-finite made infinite: never NaN in an answer.
fn finite((p, o): (f64, f64)) -> (f64, f64) {
    let f = |x: f64| if x.is_finite() { x } else { f64::INFINITY };
    (f(p), f(o))
}

/// The answer to a problem that cannot be posed: `Failed`, infinite errors, the
/// seed (fitted to the model's length, non-finite entries zeroed) as `q`.
fn unusable(model: &Model, seed: &[f64]) -> IkSolution {
    let q: Vec<f64> = (0..model.dof())
        .map(|j| {
            seed.get(j)
                .copied()
                .filter(|x| x.is_finite())
                .unwrap_or(0.0)
        })
        .collect();
    IkSolution {
        q: q.clone(),
        status: Status::Failed,
        position_error: f64::INFINITY,
        orientation_error: f64::INFINITY,
        iterations: 0,
        restarts: 0,
        solutions: vec![q],
        solver: Solver::Numeric,
        branches: 0,
        within_limits: 0,
    }
}

impl<'a> Problem<'a> {
    fn new(model: &'a Model, target: &'a Target, options: &IkOptions) -> Self {
        let n = model.dof();
        let mut lower = [0.0; MAX_DOF];
        let mut upper = [0.0; MAX_DOF];
        let mut wraps = [false; MAX_DOF];
        for (j, joint) in model.joints.iter().enumerate() {
            lower[j] = joint.lower;
            upper[j] = joint.upper;
            // A revolute joint whose range spans a whole turn never meets a stop:
            // past one limit it continues, a turn lower, from the other.
            wraps[j] = joint.kind == JointType::Revolute && joint.upper - joint.lower >= TAU;
        }
        Problem {
            model,
            target,
            approach: target.approach().normalize_or(DVec3::Z),
            n,
            lower,
            upper,
            wraps,
            position_tolerance: options.position_tolerance,
            orientation_tolerance: options.orientation_tolerance,
            max_iterations: options.max_iterations,
        }
    }

    /// The same problem with the revolute joints' stops taken away: each turns
    /// freely (a prismatic joint keeps its limits: no whole turn moves it back).
    fn relaxed(&self) -> Self {
        let mut free = Problem { ..*self };
        for j in 0..self.n {
            if self.model.joints[j].kind == JointType::Revolute {
                free.lower[j] = f64::NEG_INFINITY;
                free.upper[j] = f64::INFINITY;
                free.wraps[j] = true;
            }
        }
        free
    }

    /// Whether a joint of `q` that cannot wrap sits at one of its stops.
    fn against_a_stop(&self, q: &[f64; MAX_DOF]) -> bool {
        (0..self.n).any(|j| !self.wraps[j] && (q[j] <= self.lower[j] || q[j] >= self.upper[j]))
    }

    /// Joint `j`'s value `x` moved into its limits: by whole turns if that fits (a
    /// revolute joint, same pose), else clamped. Returns the value and the change
    /// the pose sees (`x` minus the turns), for the quadratic model.
    #[inline]
    fn project(&self, j: usize, x: f64) -> (f64, f64) {
        let (lo, hi) = (self.lower[j], self.upper[j]);
        if x >= lo && x <= hi {
            return (x, x);
        }
        if self.model.joints[j].kind == JointType::Revolute {
            // The smallest whole number of turns that lifts x to lo or above.
            let turns = ((lo - x) / TAU).ceil();
            let y = x + turns * TAU;
            if y >= lo && y <= hi {
                return (y, x);
            }
        }
        let c = x.clamp(lo, hi);
        (c, c)
    }

    /// The weighted residual of the tool pose `tool` (Sugihara 2011: position error
    /// `p_target - p` and the rotation vector of `R_target R^T`, each weighted).
    fn residual(&self, tool: &DAffine3) -> Residual {
        let t = self.target;
        let mut e = [0.0; 6];
        let dp = t.position - tool.translation;
        let wp = t.position_weight;
        e[0] = wp * dp.x;
        e[1] = wp * dp.y;
        e[2] = wp * dp.z;
        let wo = t.orientation_weight;
        let orientation = match t.mode {
            TargetMode::Position => 0.0,
            TargetMode::Pose => {
                // The rotation that takes the tool's orientation to the target's,
                // as axis times angle, in the base frame: log(R_t R^T)^v
                // (Siciliano et al. 2009, sec. 3.7.3).
                let w = rotation_log(&(t.rotation * tool.matrix3.transpose()));
                e[3] = wo * w.x;
                e[4] = wo * w.y;
                e[5] = wo * w.z;
                w.length()
            }
            TargetMode::PositionAxis => {
                // The approach error a_t - a: zero exactly when the axes agree, and
                // smooth everywhere (its size is 2 sin(angle / 2)).
                let a = tool.matrix3.z_axis;
                let d = self.approach - a;
                e[3] = wo * d.x;
                e[4] = wo * d.y;
                e[5] = wo * d.z;
                angle_between(a, self.approach)
            }
        };
        let cost = 0.5 * dot6(&e, &e);
        Residual {
            e,
            cost,
            position: dp.length(),
            orientation,
        }
    }

    #[inline]
    fn reached(&self, r: &Residual) -> bool {
        r.position <= self.position_tolerance && r.orientation <= self.orientation_tolerance
    }

    /// The weighted Jacobian of the residual's model from `data.jacobian` (columns
    /// `[v; w]`, filled by [`jacobian`]) and the tool pose in `data.tool`.
    fn weighted_jacobian(&self, data: &Data, cols: &mut [[f64; 6]; MAX_DOF]) {
        let t = self.target;
        let (wp, wo) = (t.position_weight, t.orientation_weight);
        let a = data.tool.matrix3.z_axis;
        for j in 0..self.n {
            let c = &data.jacobian[j];
            let col = &mut cols[j];
            col[0] = wp * c[0];
            col[1] = wp * c[1];
            col[2] = wp * c[2];
            match t.mode {
                TargetMode::Position => {
                    col[3] = 0.0;
                    col[4] = 0.0;
                    col[5] = 0.0;
                }
                // The rotation vector moves with the tool's angular velocity, to
                // first order (Sugihara 2011; exact at the target).
                TargetMode::Pose => {
                    col[3] = wo * c[3];
                    col[4] = wo * c[4];
                    col[5] = wo * c[5];
                }
                // A vector fixed in the tool turns as da/dt = w x a, so
                // da/dq_j = w_j x a, w_j the angular part of column j
                // (Siciliano et al. 2009, sec. 3.1.1).
                TargetMode::PositionAxis => {
                    let d = DVec3::new(c[3], c[4], c[5]).cross(a);
                    col[3] = wo * d.x;
                    col[4] = wo * d.y;
                    col[5] = wo * d.z;
                }
            }
        }
    }

    /// The Levenberg-Marquardt step from `q` with damping `lambda`: solves
    /// `(H + lambda I) h = g` (Madsen, Nielsen & Tingleff 2004, eq. (3.13)) by
    /// [`ldl_solve`], puts `q + h` projected into the limits in `w.trial` and the change
    /// the pose sees in `w.step`. Returns the largest joint change, or `None` if the
    /// matrix is not positive definite (only rounding can make it so).
    ///
    /// Joints in `frozen` stay put. A joint the step would carry past a stop is
    /// held at the stop and the step solved again for the others, which then make
    /// up for it (`(H_ff + lambda I) h_f = g_f - H_fc h_c`, the reduced Newton step
    /// of Bertsekas 1982), instead of being clamped after the fact.
    fn step(
        &self,
        w: &mut Work,
        q: &[f64; MAX_DOF],
        lambda: f64,
        frozen: &[bool; MAX_DOF],
    ) -> Option<f64> {
        let n = self.n;
        let mut held = *frozen;
        // The change of each held joint: none when frozen, to the stop when clamped.
        let mut change = [0.0; MAX_DOF];
        // Each pass holds at least one more joint, so n + 1 passes always suffice.
        for _ in 0..=n {
            for i in 0..n {
                if held[i] {
                    w.a[i * n..i * n + n].fill(0.0);
                    w.a[i * n + i] = 1.0;
                    w.step[i] = change[i];
                    continue;
                }
                let mut rhs = w.g[i];
                for j in 0..n {
                    let hij = w.h[i * n + j];
                    if held[j] {
                        w.a[i * n + j] = 0.0;
                        rhs -= hij * change[j];
                    } else {
                        w.a[i * n + j] = hij;
                    }
                }
                w.a[i * n + i] += lambda;
                w.step[i] = rhs;
            }
            if !crate::linalg::ldl_solve(&mut w.a, &mut w.step, n) {
                return None;
            }
            let mut clamped = false;
            for j in 0..n {
                if held[j] {
                    continue;
                }
                if !w.step[j].is_finite() {
                    return None;
                }
                let x = q[j] + w.step[j];
                let (_, seen) = self.project(j, x);
                if seen != x {
                    held[j] = true;
                    change[j] = seen - q[j];
                    clamped = true;
                }
            }
            if !clamped {
                break;
            }
        }
        let mut largest = 0.0_f64;
        for j in 0..n {
            let (value, seen) = self.project(j, q[j] + w.step[j]);
            w.trial[j] = value;
            w.step[j] = seen - q[j];
            largest = largest.max(w.step[j].abs());
        }
        Some(largest)
    }

    /// One attempt from `q`, updated in place to the attempt's last accepted
    /// configuration. `explore` ends it early on a plateau (see [`PLATEAU_STEPS`]).
    ///
    /// On `Reached` it also leaves in `w.trial` one more step from there, with the
    /// least damping: near the solution Gauss-Newton converges quadratically, so it
    /// usually takes the error from below the tolerance to rounding level, for the
    /// price of a solve and no Jacobian ([`Problem::polished`] checks it).
    fn attempt(
        &self,
        data: &mut Data,
        w: &mut Work,
        q: &mut [f64; MAX_DOF],
        explore: bool,
    ) -> Outcome {
        let n = self.n;
        let budget = if explore {
            self.max_iterations
        } else {
            self.max_iterations.saturating_mul(FINISH_BUDGET)
        };
        jacobian(self.model, data, &q[..n]);
        let mut r = self.residual(&data.tool);
        let mut iterations = 1;
        // Damping multiplier and its growth factor (Nielsen 1999).
        let mut mu = MU_MIN;
        let mut nu = 2.0;
        // Costs of the last accepted steps, for the plateau rule.
        let mut history = [0.0; PLATEAU_STEPS];
        let mut accepted = 0;
        let outcome = |end, r: &Residual, iterations| Outcome {
            end,
            cost: r.cost,
            position: r.position,
            orientation: r.orientation,
            iterations,
        };
        loop {
            let reached = self.reached(&r);
            // H = J^T J and g = J^T e at q (Madsen, Nielsen & Tingleff 2004, eq. (3.13)).
            // Always over 6 rows: for `Position` the last 3 are zero.
            self.weighted_jacobian(data, &mut w.cols);
            for i in 0..n {
                let ci = w.cols[i];
                w.g[i] = dot6(&ci, &r.e);
                for j in 0..=i {
                    let v = dot6(&ci, &w.cols[j]);
                    w.h[i * n + j] = v;
                    w.h[j * n + i] = v;
                }
            }
            // Joints the descent direction g pushes against a stop stay put this
            // step (Bertsekas 1982's active set).
            let mut frozen = [false; MAX_DOF];
            for j in 0..n {
                if !self.wraps[j] {
                    frozen[j] = (q[j] <= self.lower[j] && w.g[j] < 0.0)
                        || (q[j] >= self.upper[j] && w.g[j] > 0.0);
                }
            }
            if reached {
                if self.step(w, q, MU_MIN * (r.cost + BIAS), &frozen).is_none() {
                    w.trial = *q;
                }
                return outcome(End::Reached, &r, iterations);
            }
            // g_j^2 <= STATIONARY^2 |J_j|^2 |e|^2, with |J_j|^2 = H_jj, |e|^2 = 2 E.
            let bound = STATIONARY * STATIONARY * 2.0 * r.cost;
            if (0..n).all(|j| frozen[j] || w.g[j] * w.g[j] <= bound * w.h[j * n + j]) {
                return outcome(End::Stalled, &r, iterations);
            }
            // Try steps, raising the damping until one lowers the cost.
            loop {
                if iterations >= budget {
                    return outcome(End::Budget, &r, iterations);
                }
                // Sugihara 2011: W_N = E_k I + w_N I, scaled by Nielsen's multiplier.
                let lambda = mu * (r.cost + BIAS);
                let Some(largest) = self.step(w, q, lambda, &frozen) else {
                    mu *= nu;
                    nu *= 2.0;
                    if mu > MU_MAX {
                        return outcome(End::Stalled, &r, iterations);
                    }
                    continue;
                };
                if largest <= STEP_MIN {
                    return outcome(End::Stalled, &r, iterations);
                }
                // The decrease the quadratic model predicts for the projected step:
                // L(0) - L(h) = h^T g - 1/2 h^T H h.
                let mut predicted = 0.0;
                for i in 0..n {
                    let row = &w.h[i * n..i * n + n];
                    let hh: f64 = (0..n).map(|j| row[j] * w.step[j]).sum();
                    predicted += w.step[i] * (w.g[i] - 0.5 * hh);
                }
                jacobian(self.model, data, &w.trial[..n]);
                iterations += 1;
                let trial = self.residual(&data.tool);
                if trial.cost < r.cost {
                    // Accepted: lower the damping by the gain ratio rho (Nielsen 1999;
                    // Madsen, Nielsen & Tingleff 2004, algorithm 3.16).
                    let rho = if predicted > 0.0 {
                        (r.cost - trial.cost) / predicted
                    } else {
                        1.0
                    };
                    let t = 2.0 * rho - 1.0;
                    mu = (mu * (1.0 / 3.0_f64).max(1.0 - t * t * t)).max(MU_MIN);
                    nu = 2.0;
                    q[..n].copy_from_slice(&w.trial[..n]);
                    let far = trial.position > PLATEAU_NEAR.max(self.position_tolerance)
                        || trial.orientation > PLATEAU_NEAR.max(self.orientation_tolerance);
                    let before = history[accepted % PLATEAU_STEPS];
                    history[accepted % PLATEAU_STEPS] = r.cost;
                    accepted += 1;
                    let progress = r.cost - trial.cost;
                    r = trial;
                    if progress <= PROGRESS_MIN * (r.cost + progress) && !self.reached(&r) {
                        return outcome(End::Stalled, &r, iterations);
                    }
                    // The plateau rule: the cost PLATEAU_STEPS accepted steps ago,
                    // `before`, has fallen by less than PLATEAU_RATIO.
                    if explore
                        && far
                        && accepted > PLATEAU_GRACE.max(PLATEAU_STEPS)
                        && r.cost > PLATEAU_RATIO * before
                    {
                        return outcome(End::Plateau, &r, iterations);
                    }
                    break;
                }
                // Rejected (data now holds the trial's Jacobian; H and g are kept).
                mu *= nu;
                nu *= 2.0;
                if mu > MU_MAX {
                    return outcome(End::Stalled, &r, iterations);
                }
            }
        }
    }

    /// `q`, reached by the iterations' own measure, or the polishing step
    /// `candidate` after it if that is at least as good; `q` becomes the choice,
    /// its revolute angles moved by whole turns nearest `near` ([`fit_to_limits`]).
    /// Returns its errors, measured by forward kinematics ([`errors`]).
    fn polished(
        &self,
        q: &mut [f64; MAX_DOF],
        candidate: &[f64; MAX_DOF],
        reached: &Outcome,
        near: &[f64],
    ) -> (f64, f64) {
        let n = self.n;
        let t = self.target;
        let score = |p: f64, o: f64| t.position_weight * p + t.orientation_weight * o;
        let mut c = *candidate;
        fit_to_limits(self.model, &mut c[..n], near);
        let measured = errors(self.model, t, &c[..n]);
        if measured.0 <= self.position_tolerance
            && measured.1 <= self.orientation_tolerance
            && score(measured.0, measured.1) <= score(reached.position, reached.orientation)
        {
            *q = c;
            measured
        } else {
            fit_to_limits(self.model, &mut q[..n], near);
            errors(self.model, t, &q[..n])
        }
    }
}

/// `a . b` for 6-vectors.
#[inline]
fn dot6(a: &[f64; 6], b: &[f64; 6]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3] + a[4] * b[4] + a[5] * b[5]
}
