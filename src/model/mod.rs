//! The model: what an arm *is* (its D-H table, links, tool and gravity), constant
//! once built. Computations keep their scratch space apart, in
//! [`Data`](crate::Data), as Pinocchio separates `Model` from `Data`.
//!
//! # Conventions
//! - **Modified D-H (Craig)**: row i holds `alpha_{i-1}, a_{i-1}, theta_i, d_i` and
//!   `^{i-1}T_i = RotX(alpha_{i-1}) TransX(a_{i-1}) RotZ(theta_i) TransZ(d_i)`
//!   (Craig (3.6)). Joint i turns about `z_i`; frame i sits on joint i's axis.
//! - **Standard D-H**: row i holds `theta_i, d_i, a_i, alpha_i` and
//!   `^{i-1}T_i = RotZ(theta_i) TransZ(d_i) TransX(a_i) RotX(alpha_i)`. Joint i
//!   turns about `z_{i-1}`; frame i sits at the far end of link i.
//!
//! Either way the kit also keeps, per joint, its **joint frame**: the frame whose z
//! axis is the joint's axis and that moves with the joint's link. For the modified
//! convention it is frame i itself. For the standard convention it is frame i-1
//! turned by `theta_i` and slid by `d_i` (origin where `x_i` meets `z_{i-1}`, axes
//! `x_i`, `z_{i-1}`): exactly the frame the modified convention would give the same
//! joint. Jacobians and Newton-Euler run in joint frames, so one recursion, written
//! as Craig writes it, serves both conventions.

mod convention;
mod json;
pub mod presets;
pub mod validate;

pub use json::ModelError;

use glam::{DAffine3, DMat3, DVec3};

use crate::problems::Problems;
use crate::transforms::{screw_x, screw_z};

/// The most joints a model may have: the size of the kit's fixed-size scratch
/// (defined with it, in `linalg`, so the bottom layer imports nothing above it).
pub use crate::linalg::MAX_DOF;

/// Which D-H convention a table uses (see the module docs).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Convention {
    /// Craig's modified D-H: `RotX(alpha_{i-1}) TransX(a_{i-1}) RotZ(theta_i) TransZ(d_i)`.
    Modified,
    /// Standard (distal) D-H: `RotZ(theta_i) TransZ(d_i) TransX(a_i) RotX(alpha_i)`.
    Standard,
}

/// How a joint moves.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum JointType {
    /// Turns about its z axis; the joint variable adds to `theta`.
    Revolute,
    /// Slides along its z axis; the joint variable adds to `d`.
    Prismatic,
}

/// One row of the D-H table, with the joint's limits and what is known of its drive.
///
/// The drive's fields (`velocity_limit`, `acceleration_limit`, `torque_limit`,
/// `friction`) and the `name` are optional: the model only carries them, for the
/// computations that use them (trajectories, simulation, a URDF's joint names).
#[derive(Clone, Debug, PartialEq)]
pub struct Joint {
    /// Revolute or prismatic.
    pub kind: JointType,
    /// Link twist in rad (`alpha_{i-1}` modified, `alpha_i` standard).
    pub alpha: f64,
    /// Link length in m (`a_{i-1}` modified, `a_i` standard).
    pub a: f64,
    /// Joint angle in rad: the offset added to q for a revolute joint, fixed otherwise.
    pub theta: f64,
    /// Link offset in m: the offset added to q for a prismatic joint, fixed otherwise.
    pub d: f64,
    /// Lowest joint value (rad or m).
    pub lower: f64,
    /// Highest joint value (rad or m).
    pub upper: f64,
    /// The joint's own name, such as a URDF joint name (`None`: unnamed).
    pub name: Option<String>,
    /// The highest joint speed `|qd|`, rad/s or m/s (`None`: not given).
    pub velocity_limit: Option<f64>,
    /// The highest joint acceleration `|qdd|`, rad/s^2 or m/s^2 (`None`: not given).
    pub acceleration_limit: Option<f64>,
    /// The highest drive torque `|tau|`, N m (revolute) or N (prismatic) (`None`: not given).
    pub torque_limit: Option<f64>,
    /// Friction in the joint (`None`: none modelled).
    pub friction: Option<Friction>,
}

impl Default for Joint {
    /// A revolute joint with every D-H parameter 0, limits -pi..pi, and no drive data:
    /// what the JSON form gives a joint that only says `"type": "revolute"`.
    fn default() -> Self {
        Joint {
            kind: JointType::Revolute,
            alpha: 0.0,
            a: 0.0,
            theta: 0.0,
            d: 0.0,
            lower: -std::f64::consts::PI,
            upper: std::f64::consts::PI,
            name: None,
            velocity_limit: None,
            acceleration_limit: None,
            torque_limit: None,
            friction: None,
        }
    }
}

/// Joint friction: the torque (or force) that opposes the joint's motion,
/// `tau_f = viscous qd + coulomb sign(qd)`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Friction {
    /// Viscous coefficient, N m s/rad (revolute) or N s/m (prismatic).
    pub viscous: f64,
    /// Coulomb (dry) friction, N m (revolute) or N (prismatic).
    pub coulomb: f64,
}

impl Joint {
    /// `theta_i` and `d_i` at joint value `q`.
    #[inline]
    #[must_use]
    pub fn theta_d(&self, q: f64) -> (f64, f64) {
        match self.kind {
            JointType::Revolute => (self.theta + q, self.d),
            JointType::Prismatic => (self.theta, self.d + q),
        }
    }
}

/// The rigid link a joint moves: mass, centre of mass and inertia tensor, all in
/// the link's own D-H frame (frame i).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Link {
    /// Mass in kg.
    pub mass: f64,
    /// Centre of mass in frame i, m.
    pub com: DVec3,
    /// Inertia tensor about the centre of mass, in frame i's axes, kg m^2.
    pub inertia: DMat3,
}

/// A joint as the algorithms see it: where its joint frame sits on the previous
/// joint frame, and its link's inertia in the joint frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Body {
    /// The fixed transform from the previous joint frame (the base for joint 1) to
    /// this joint frame before the joint moves: `RotX(alpha_{i-1}) TransX(a_{i-1})`.
    pub before: DAffine3,
    /// `cos(alpha_{i-1})`, `sin(alpha_{i-1})` and `a_{i-1}` of `before`, for the
    /// closed form of the joint transform.
    pub before_params: (f64, f64, f64),
    /// This joint frame to the user's frame i: identity for modified D-H,
    /// `TransX(a_i) RotX(alpha_i)` for standard D-H.
    pub after: DAffine3,
    /// `cos(alpha_i)`, `sin(alpha_i)` and `a_i` of `after` (1, 0, 0 for modified D-H).
    pub after_params: (f64, f64, f64),
    /// Revolute or prismatic.
    pub kind: JointType,
    /// Link mass, kg.
    pub mass: f64,
    /// Centre of mass in the joint frame, m.
    pub com: DVec3,
    /// Inertia about the centre of mass, joint-frame axes, kg m^2.
    pub inertia: DMat3,
    /// The same mass properties as one spatial inertia about the joint frame's
    /// origin, as the mass matrix adds them up.
    pub spatial: crate::spatial::Inertia,
}

/// A serial arm: 1 to [`MAX_DOF`] joints, one link per joint, a tool, a base and
/// gravity.
///
/// Build one with [`Model::new`] (validates; [`Model::with_base`] to place it in the
/// world), [`Model::from_json`] or a [preset](presets::preset). The fields are
/// public to read; the derived joint frames are rebuilt only by the constructors,
/// so keep a model immutable.
#[derive(Clone, Debug, PartialEq)]
pub struct Model {
    /// A short name ("littlera").
    pub name: String,
    /// Where the numbers come from.
    pub note: String,
    /// Which D-H convention the table uses.
    pub convention: Convention,
    /// The D-H table, one row per joint.
    pub joints: Vec<Joint>,
    /// One link per joint.
    pub links: Vec<Link>,
    /// `^{n}T_{tool}`: the last frame to the tool frame.
    pub tool: DAffine3,
    /// `^{W}T_0`: frame {0} (the table's base frame) in the world. Identity unless
    /// the arm stands elsewhere or turned: forward kinematics, Jacobians and IK
    /// targets are in the world frame.
    pub base: DAffine3,
    /// Gravity in the world frame, m/s^2 (`[0, 0, -9.81]` when z points up).
    pub gravity: DVec3,
    bodies: Vec<Body>,
    tool_in_last_joint: DAffine3,
    gravity_in_frame0: DVec3,
}

impl Model {
    /// A validated model standing at the world's origin (`base` the identity), or
    /// every problem found (see [`ModelError`]).
    pub fn new(
        name: impl Into<String>,
        convention: Convention,
        joints: Vec<Joint>,
        links: Vec<Link>,
        tool: DAffine3,
        gravity: DVec3,
    ) -> Result<Self, ModelError> {
        Model::unchecked(name.into(), convention, joints, links, tool, gravity)
            .checked(Problems::new())
    }

    /// The same arm with frame {0} at `base` in the world (`^{W}T_0`), validated:
    /// a base that is not a rigid transform is an error naming `base`.
    pub fn with_base(mut self, base: DAffine3) -> Result<Self, ModelError> {
        self.base = base;
        self.checked(Problems::new())
    }

    /// The same model with a note on where its numbers come from.
    #[must_use]
    pub fn with_note(mut self, note: impl Into<String>) -> Self {
        self.note = note.into();
        self
    }

    /// The model as given, not yet validated, with no derived parts: the one place
    /// a `Model` is written out. Only [`Model::checked`] turns it into a usable one.
    fn unchecked(
        name: String,
        convention: Convention,
        joints: Vec<Joint>,
        links: Vec<Link>,
        tool: DAffine3,
        gravity: DVec3,
    ) -> Model {
        Model {
            name,
            note: String::new(),
            convention,
            joints,
            links,
            tool,
            base: DAffine3::IDENTITY,
            gravity,
            bodies: Vec::new(),
            tool_in_last_joint: DAffine3::IDENTITY,
            gravity_in_frame0: gravity,
        }
    }

    /// Validates the model, adding to `problems` (those found reading it, if any),
    /// and derives its joint frames; every problem if there are any.
    fn checked(mut self, mut problems: Problems) -> Result<Self, ModelError> {
        validate::check(&self, &mut problems);
        if !problems.is_empty() {
            return Err(problems.into());
        }
        self.derive_bodies();
        Ok(self)
    }

    /// The number of joints.
    #[inline]
    #[must_use]
    pub fn dof(&self) -> usize {
        self.joints.len()
    }

    /// The joints as the algorithms see them, in joint frames.
    #[inline]
    #[must_use]
    pub fn bodies(&self) -> &[Body] {
        &self.bodies
    }

    /// The tool frame in the last joint frame.
    #[inline]
    #[must_use]
    pub fn tool_in_last_joint(&self) -> DAffine3 {
        self.tool_in_last_joint
    }

    /// Gravity in frame {0}, `^0R_W g`, as the Newton-Euler recursion takes it
    /// (equal to `gravity` when the base does not turn the arm).
    #[inline]
    #[must_use]
    pub fn gravity_in_frame0(&self) -> DVec3 {
        self.gravity_in_frame0
    }

    /// The same arm with its lengths in another unit: every length times `s`
    /// (1000 for mm), inertias times `s^2`, gravity and a prismatic joint's limits
    /// times `s`. For computing in that unit (the answer checker reads a student's
    /// millimetres), not for loading: the physical ranges a model is checked
    /// against are SI's, so the result is not checked again (the arm is `self`).
    #[must_use]
    pub fn in_length_unit(&self, s: f64) -> Model {
        let mut arm = self.clone();
        for j in &mut arm.joints {
            j.a *= s;
            j.d *= s;
            if j.kind == JointType::Prismatic {
                (j.lower, j.upper) = (j.lower * s, j.upper * s);
            }
        }
        for l in &mut arm.links {
            l.com *= s;
            l.inertia *= s * s;
        }
        arm.tool.translation *= s;
        arm.base.translation *= s;
        arm.gravity *= s;
        arm.derive_bodies();
        arm
    }

    /// The same arm with frame {0} as its world: no base, gravity given in frame {0}.
    /// What a computation that works in frame {0} (a closed-form IK) takes.
    #[must_use]
    pub fn without_base(&self) -> Model {
        let mut arm = self.clone();
        arm.base = DAffine3::IDENTITY;
        arm.gravity = self.gravity_in_frame0;
        arm
    }

    /// Whether frame {0} is somewhere other than the world's origin and axes.
    #[inline]
    #[must_use]
    pub fn has_base(&self) -> bool {
        self.base != DAffine3::IDENTITY
    }

    /// `^{i-1}T_i` in the user's convention, for joint index `i` (0-based) at value `q`.
    #[must_use]
    pub fn link_transform(&self, i: usize, q: f64) -> DAffine3 {
        let joint = &self.joints[i];
        let (theta, d) = joint.theta_d(q);
        match self.convention {
            // Craig (3.6).
            Convention::Modified => screw_x(joint.alpha, joint.a) * screw_z(theta, d),
            Convention::Standard => screw_z(theta, d) * screw_x(joint.alpha, joint.a),
        }
    }

    /// `^{i-1}T_i` between joint frames for joint index `i` (0-based) at value `q`:
    /// `RotX(alpha_{i-1}) TransX(a_{i-1}) RotZ(theta_i) TransZ(d_i)` multiplied out,
    /// Craig (3.6).
    #[inline]
    #[must_use]
    pub fn joint_local(&self, i: usize, q: f64) -> DAffine3 {
        crate::transforms::x_then_z(self.bodies[i].before_params, self.joint_screw_z(i, q))
    }

    /// `(cos theta_i, sin theta_i, d_i)` of joint index `i` at value `q`: the
    /// joint's own motion `Z(theta_i, d_i)`.
    #[inline]
    #[must_use]
    pub fn joint_screw_z(&self, i: usize, q: f64) -> (f64, f64, f64) {
        let (theta, d) = self.joints[i].theta_d(q);
        let (st, ct) = crate::transforms::sin_cos(theta);
        (ct, st, d)
    }

    /// Joint limits as `(lower, upper)` pairs.
    pub fn limits(&self) -> impl Iterator<Item = (f64, f64)> + '_ {
        self.joints.iter().map(|j| (j.lower, j.upper))
    }

    /// Checks a joint vector: its length and that every entry is finite.
    /// `what` names the argument in the message ("q", "qd").
    pub fn check_joint_vector(&self, what: &str, v: &[f64]) -> Result<(), String> {
        if v.len() != self.dof() {
            return Err(format!(
                "{what}: {} entries but {} has {} joints",
                v.len(),
                self.name,
                self.dof()
            ));
        }
        if let Some(i) = v.iter().position(|x| !x.is_finite()) {
            return Err(format!("{what}[{i}]: not a finite number ({})", v[i]));
        }
        Ok(())
    }

    fn derive_bodies(&mut self) {
        let n = self.dof();
        self.bodies.clear();
        for i in 0..n {
            let joint = &self.joints[i];
            let (before, after) = match self.convention {
                Convention::Modified => (screw_x(joint.alpha, joint.a), DAffine3::IDENTITY),
                Convention::Standard => {
                    let before = if i == 0 {
                        DAffine3::IDENTITY
                    } else {
                        let prev = &self.joints[i - 1];
                        screw_x(prev.alpha, prev.a)
                    };
                    (before, screw_x(joint.alpha, joint.a))
                }
            };
            let link = &self.links[i];
            // The link's inertia moved from frame i into the joint frame:
            // c' = T c, I' = R I R^T (Craig (6.25)).
            let r = after.matrix3;
            let (ca, sa, a) = match self.convention {
                Convention::Modified => (joint.alpha.cos(), joint.alpha.sin(), joint.a),
                Convention::Standard if i == 0 => (1.0, 0.0, 0.0),
                Convention::Standard => {
                    let prev = &self.joints[i - 1];
                    (prev.alpha.cos(), prev.alpha.sin(), prev.a)
                }
            };
            let after_params = match self.convention {
                Convention::Modified => (1.0, 0.0, 0.0),
                Convention::Standard => (joint.alpha.cos(), joint.alpha.sin(), joint.a),
            };
            let com = after.transform_point3(link.com);
            let inertia = r * link.inertia * r.transpose();
            self.bodies.push(Body {
                before,
                before_params: (ca, sa, a),
                after,
                after_params,
                kind: joint.kind,
                mass: link.mass,
                com,
                inertia,
                spatial: crate::spatial::Inertia::new(link.mass, com, &inertia),
            });
        }
        self.tool_in_last_joint = self.bodies[n - 1].after * self.tool;
        // ^0R_W g; without a base, g itself (bit for bit, not a product with 1s).
        self.gravity_in_frame0 = if self.base.matrix3 == DMat3::IDENTITY {
            self.gravity
        } else {
            self.base.matrix3.transpose() * self.gravity
        };
    }
}
