//! A student's own arm: a URDF (what SolidWorks, Fusion and Onshape export) as
//! the kit's D-H model, with its meshes as data for the 3D view.
//!
//! ```text
//! URDF text --xml--> links, joints --tree--> chain base..tip, bodies
//!           --dh--> frames by common normals, modified D-H table
//!           --inertia--> each body's mass, centre and tensor in its D-H frame
//!           --visuals--> mesh references in the D-H frames
//! ```
//!
//! - [`import`] (and [`Model::from_urdf`] for the model alone) reads a URDF and
//!   gives the model, the mesh references, an explanation of every row of the
//!   table, notes on what was decided, and how closely the table reproduces the
//!   URDF ([`Deviation`]).
//! - [`links`] lists the URDF's links and leaves, for choosing `base` and `tip`.
//! - [`mesh::triangles`] turns a fetched mesh file (STL or OBJ) into triangles
//!   cut to a budget; [`shapes::mesh_of`] does the same for boxes, cylinders and
//!   spheres.
//!
//! The choices the derivation makes where the textbook procedure leaves one are
//! documented in [`dh`]; the chain and what is lumped into it in [`tree`].
//! Everything is in SI units; the world is the `base` link's frame, z up as URDF
//! has it, so the model's gravity is `[0, 0, -9.81]`.

pub mod decimate;
pub mod dh;
pub mod explain;
mod indexed;
mod inertia;
pub mod mesh;
pub mod shapes;
mod tree;
pub mod visuals;
mod xml;

use std::fmt;

use glam::{DAffine3, DMat3, DVec3};

use crate::kinematics::forward_kinematics;
use crate::model::validate::MIN_MASS;
use crate::model::{Convention, Friction, Joint, JointType, Link, Model, ModelError, MAX_DOF};
use crate::transforms::rotation_angle_between;
use crate::Data;

pub use dh::Relation;
pub use explain::RowExplanation;
pub use visuals::{MeshFormat, MeshPaths, Visual, VisualShape};

use inertia::{lump, Part};
use tree::{joint_element, Chain, Tree};
use xml::{JointKind, Urdf};

/// A problem with a URDF: the element it is in, with its line, and what is wrong.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct UrdfError {
    /// The 1-based line of the element, if the problem is in one.
    pub line: Option<u32>,
    /// The element (`<joint name="elbow">`, `<origin> of <link name="base">`), or
    /// the option (`tip`) the problem is with.
    pub element: String,
    /// What is wrong.
    pub problem: String,
}

impl UrdfError {
    /// A problem in the element on `line`.
    fn at(line: u32, element: impl Into<String>, problem: impl Into<String>) -> Self {
        UrdfError {
            line: Some(line),
            element: element.into(),
            problem: problem.into(),
        }
    }

    /// A problem with the document as a whole or with an option.
    fn whole(element: impl Into<String>, problem: impl Into<String>) -> Self {
        UrdfError {
            line: None,
            element: element.into(),
            problem: problem.into(),
        }
    }
}

impl fmt::Display for UrdfError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let Some(line) = self.line {
            write!(f, "URDF line {line}: ")?;
        } else {
            f.write_str("URDF: ")?;
        }
        if !self.element.is_empty() {
            write!(f, "{}: ", self.element)?;
        }
        f.write_str(&self.problem)
    }
}

impl std::error::Error for UrdfError {}

/// Where the tool frame is.
#[derive(Clone, Debug, Default, PartialEq)]
pub enum ToolFrame {
    /// At the tip link's frame.
    #[default]
    TipLink,
    /// At another link fixed to the tip (a `tool0` or `tcp` frame).
    Link(String),
    /// At this transform in the tip link's frame.
    Transform(DAffine3),
}

/// How to read a URDF.
#[derive(Clone, Debug, PartialEq)]
pub struct UrdfOptions {
    /// The link the chain starts from (frame {0} is placed on it): the root if `None`.
    pub base: Option<String>,
    /// The link the chain ends at: if `None`, the one leaf reached without a
    /// branch (an Error lists the leaves when the tree branches).
    pub tip: Option<String>,
    /// Where the tool frame is, relative to the tip.
    pub tool: ToolFrame,
    /// The D-H convention of the model: modified (Craig) as derived, or
    /// standard through [`Model::to_convention`].
    pub convention: Convention,
    /// The model's name: the URDF's robot name if `None`.
    pub name: Option<String>,
    /// Where mesh files are.
    pub paths: MeshPaths,
}

impl Default for UrdfOptions {
    fn default() -> Self {
        UrdfOptions {
            base: None,
            tip: None,
            tool: ToolFrame::TipLink,
            convention: Convention::Modified,
            name: None,
            paths: MeshPaths::default(),
        }
    }
}

/// How far the D-H model's frames are from the URDF's own, over sampled joint
/// values: zero but for rounding, unless axes were taken as parallel or
/// intersecting within the tolerances of [`dh`].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Deviation {
    /// The largest distance between a link's frame (or the tool) as the model
    /// places it and as the URDF does, m.
    pub position: f64,
    /// The largest angle between them, rad.
    pub rotation: f64,
}

/// What [`import`] found: the model and everything the page shows beside it.
#[derive(Clone, Debug)]
pub struct UrdfImport {
    pub model: Model,
    /// The chain's links: `base`, then each joint's child, then `tip`.
    pub base_link: String,
    pub tip_link: String,
    /// Each model joint's URDF child link (the link its body is named after).
    pub joint_links: Vec<String>,
    /// Why each row of the table is what it is.
    pub explain: Vec<RowExplanation>,
    /// What to draw, in model frames.
    pub visuals: Vec<Visual>,
    /// What the import decided, in sentences: about the model (also in its note),
    /// then about the meshes.
    pub notes: Vec<String>,
    pub deviation: Deviation,
}

/// A link of the URDF tree, for choosing `base` and `tip`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct TreeLink {
    pub name: String,
    /// The joint whose child it is, and that joint's type (`None` for the root).
    pub joint: Option<(String, &'static str)>,
    /// Its parent link (`None` for the root).
    pub parent: Option<String>,
    /// Its child links.
    pub children: Vec<String>,
}

/// The URDF's links, root first (depth first), for choosing `base` and `tip`.
pub fn links(text: &str) -> Result<Vec<TreeLink>, UrdfError> {
    let urdf = xml::read(text)?;
    let tree = Tree::of(&urdf)?;
    let mut out = Vec::new();
    let mut stack = vec![tree.root];
    while let Some(l) = stack.pop() {
        let joint = tree.parent_joint[l].map(|j| &urdf.joints[j]);
        out.push(TreeLink {
            name: urdf.links[l].name.clone(),
            joint: joint.map(|j| (j.name.clone(), j.kind.name())),
            parent: joint.map(|j| j.parent.clone()),
            children: tree.child_joints[l]
                .iter()
                .map(|&j| urdf.joints[j].child.clone())
                .collect(),
        });
        // Document order when popped.
        stack.extend(
            tree.child_joints[l]
                .iter()
                .rev()
                .map(|&j| tree.joint_links[j].1),
        );
    }
    Ok(out)
}

/// The options the `so101` preset is imported with from
/// `tests/fixtures/urdf/so101/so101_new_calib.urdf`: the five arm joints (tip
/// `gripper_link`, the jaw locked at zero), the tool at the URDF's
/// `gripper_frame_link`.
#[must_use]
pub fn so101_preset_options() -> UrdfOptions {
    UrdfOptions {
        tip: Some("gripper_link".into()),
        tool: ToolFrame::Link("gripper_frame_link".into()),
        name: Some("so101".into()),
        ..UrdfOptions::default()
    }
}

impl Model {
    /// The D-H model of a URDF's chain (see [`import`] for everything else it gives).
    pub fn from_urdf(text: &str, options: &UrdfOptions) -> Result<Model, UrdfError> {
        import(text, options).map(|i| i.model)
    }
}

/// Reads a URDF as a D-H model, with its meshes, explanations and notes.
pub fn import(text: &str, options: &UrdfOptions) -> Result<UrdfImport, UrdfError> {
    let urdf = xml::read(text)?;
    let tree = Tree::of(&urdf)?;
    let base = match &options.base {
        Some(name) => tree.link(name, "base")?,
        None => tree.root,
    };
    let tip = match &options.tip {
        Some(name) => tree.link(name, "tip")?,
        None => tree.default_tip(base)?,
    };
    let chain = Chain::of(&tree, base, tip)?;
    let n = chain.dof();
    if n > MAX_DOF {
        return Err(UrdfError::whole(
            "tip",
            format!("{n} moving joints from base to tip; the kit models at most {MAX_DOF}"),
        ));
    }
    let mut notes = Vec::new();

    // The table, from the axes at zero (frames in the base link's frame).
    let axes: Vec<dh::Line> = (0..n).map(|k| chain.axis(&tree, k)).collect();
    let derivation = dh::derive(&axes);
    let base_frame = derivation.placed[0].frame;
    let frames = dh::frames_of_table(base_frame, &derivation.rows);
    let joints: Vec<Joint> = (0..n)
        .map(|k| joint_of(&urdf, chain.joints[k], derivation.rows[k], &mut notes))
        .collect();

    // Each body's mass, lumped in its D-H frame at zero.
    let mut parts = vec![Vec::new(); n];
    for (l, link) in urdf.links.iter().enumerate() {
        let body = chain.body_of_link[l];
        if let (true, Some(inertial)) = (body > 0, &link.inertial) {
            let in_frame = frames[body].inverse() * chain.poses[l];
            parts[body - 1].push(Part::of(inertial, &in_frame));
        }
    }
    let links: Vec<Link> = parts
        .iter()
        .enumerate()
        .map(|(k, p)| {
            let body = lump(p);
            if body.mass > 0.0 && body.mass < MIN_MASS {
                notes.push(format!(
                    "The body of joint {:?} weighs {:e} kg, below the kit's smallest mass ({MIN_MASS:e} kg): taken as massless",
                    urdf.joints[chain.joints[k]].name, body.mass
                ));
                return Link { mass: 0.0, com: DVec3::ZERO, inertia: DMat3::ZERO };
            }
            Link { mass: body.mass, com: body.com, inertia: body.inertia }
        })
        .collect();

    let tool_in_tip = tool_offset(&tree, &chain, &options.tool)?;
    let tool = frames[n].inverse() * chain.poses[tip] * tool_in_tip;
    let name = options.name.clone().unwrap_or_else(|| {
        if urdf.name.is_empty() {
            "urdf".into()
        } else {
            urdf.name.clone()
        }
    });
    let modified = Model::new(
        name,
        Convention::Modified,
        joints,
        links,
        tool,
        DVec3::new(0.0, 0.0, -9.81),
    )
    .and_then(|m| m.with_base(base_frame))
    .map_err(|e| model_error(&e, &urdf, &chain))?;
    let model = modified
        .to_convention(options.convention)
        .map_err(|e| model_error(&e, &urdf, &chain))?;

    // Where each link sits in the model frame it moves with.
    let mut data = Data::new(&model);
    forward_kinematics(&model, &mut data, &vec![0.0; n]);
    let attach: Vec<DAffine3> = (0..urdf.links.len())
        .map(|l| match chain.body_of_link[l] {
            0 => chain.poses[l],
            b => data.world[b - 1].inverse() * chain.poses[l],
        })
        .collect();
    let deviation = deviation(&model, &tree, &chain, &attach, &tool_in_tip);

    // What is drawn has notes of its own, kept out of the model's.
    let mut visuals = Vec::new();
    let mut mesh_notes = Vec::new();
    for (l, link) in urdf.links.iter().enumerate() {
        visuals.extend(visuals::of_link(
            &urdf,
            link,
            chain.body_of_link[l],
            &attach[l],
            &options.paths,
            &mut mesh_notes,
        ));
    }
    describe_decisions(&urdf, &chain, &model, &derivation, deviation, &mut notes);
    let explain = explain::explain(&model, &derivation);
    let summary = format!(
        "Imported from the URDF of robot {:?}: the chain {:?} to {:?}, joints {}; the D-H table derived from the joint axes by common normals (README, \"Importing a URDF\").",
        urdf.name,
        urdf.links[base].name,
        urdf.links[tip].name,
        chain
            .joints
            .iter()
            .map(|&j| format!("{:?}", urdf.joints[j].name))
            .collect::<Vec<_>>()
            .join(", ")
    );
    let note = std::iter::once(summary)
        .chain(notes.iter().cloned())
        .collect::<Vec<_>>()
        .join(" ");
    notes.extend(mesh_notes);
    Ok(UrdfImport {
        model: model.with_note(note),
        base_link: urdf.links[base].name.clone(),
        tip_link: urdf.links[tip].name.clone(),
        joint_links: chain
            .body_links
            .iter()
            .map(|&l| urdf.links[l].name.clone())
            .collect(),
        explain,
        visuals,
        notes,
        deviation,
    })
}

/// The model's joint for URDF joint `j`, with D-H row `[alpha, a, theta, d]`.
fn joint_of(urdf: &Urdf, j: usize, row: [f64; 4], notes: &mut Vec<String>) -> Joint {
    let joint = &urdf.joints[j];
    let [alpha, a, theta, d] = row;
    let kind = match joint.kind {
        JointKind::Prismatic => JointType::Prismatic,
        _ => JointType::Revolute,
    };
    let limit = joint.limit.unwrap_or_default();
    let (lower, upper) = match (
        joint.kind,
        limit.lower.unwrap_or(0.0),
        limit.upper.unwrap_or(0.0),
    ) {
        (JointKind::Continuous, _, _) => {
            notes.push(format!(
                "Joint {:?} is continuous (it turns without end): its limits are taken as -180° to 180°.",
                joint.name
            ));
            (-std::f64::consts::PI, std::f64::consts::PI)
        }
        (_, 0.0, 0.0) => {
            let (range, unit) = match kind {
                JointType::Revolute => (std::f64::consts::PI, "-180° to 180°"),
                JointType::Prismatic => (1.0, "-1 m to 1 m"),
            };
            notes.push(format!(
                "Joint {:?} gives no range (its <limit> lower and upper are absent or 0): taken as {unit}.",
                joint.name
            ));
            (-range, range)
        }
        (_, lo, hi) => (lo, hi),
    };
    let positive = |x: Option<f64>| x.filter(|v| *v > 0.0);
    let friction = joint
        .dynamics
        .filter(|(damping, friction)| *damping != 0.0 || *friction != 0.0)
        .map(|(viscous, coulomb)| Friction { viscous, coulomb });
    Joint {
        kind,
        alpha,
        a,
        theta,
        d,
        lower,
        upper,
        name: Some(joint.name.clone()),
        velocity_limit: positive(limit.velocity),
        acceleration_limit: None,
        torque_limit: positive(limit.effort),
        friction,
    }
}

/// The tool frame in the tip link's frame.
fn tool_offset(tree: &Tree, chain: &Chain, tool: &ToolFrame) -> Result<DAffine3, UrdfError> {
    match tool {
        ToolFrame::TipLink => Ok(DAffine3::IDENTITY),
        ToolFrame::Transform(t) => Ok(*t),
        ToolFrame::Link(name) => {
            let link = tree.link(name, "tool")?;
            // Fixed to the tip: joined to it by fixed joints only, below or above it.
            let fixed = |from: usize, to: usize| {
                tree.path(from, to).is_ok_and(|path| {
                    path.iter()
                        .all(|&j| tree.urdf.joints[j].kind == JointKind::Fixed)
                })
            };
            if fixed(chain.tip, link) || fixed(link, chain.tip) {
                Ok(chain.poses[chain.tip].inverse() * chain.poses[link])
            } else {
                Err(UrdfError::whole(
                    "tool",
                    format!(
                        "link {name:?} is not fixed to the tip {:?} (joined to it by fixed joints only)",
                        tree.urdf.links[chain.tip].name
                    ),
                ))
            }
        }
    }
}

/// A model's problems as a URDF error, each place named by its URDF element.
fn model_error(e: &ModelError, urdf: &Urdf, chain: &Chain) -> UrdfError {
    let mut line = None;
    let mut element = String::new();
    let problems: Vec<String> = e
        .problems
        .iter()
        .map(|(place, problem)| {
            // "joints[2].x" or "links[2].x": joint 3's URDF joint, or its body's links.
            let index = place
                .split_once('[')
                .and_then(|(_, rest)| rest.split_once(']'))
                .and_then(|(k, _)| k.parse::<usize>().ok());
            let which = match (place.split('[').next(), index) {
                (Some("joints"), Some(k)) if k < chain.dof() => {
                    let joint = &urdf.joints[chain.joints[k]];
                    line.get_or_insert(joint.line);
                    if element.is_empty() {
                        element = joint_element(joint);
                    }
                    format!(" (URDF joint {:?})", joint.name)
                }
                (Some("links"), Some(k)) if k < chain.dof() => {
                    let names: Vec<String> = (0..urdf.links.len())
                        .filter(|&l| {
                            chain.body_of_link[l] == k + 1 && urdf.links[l].inertial.is_some()
                        })
                        .map(|l| format!("{:?}", urdf.links[l].name))
                        .collect();
                    let first = chain.body_links[k];
                    line.get_or_insert(urdf.links[first].line);
                    if element.is_empty() {
                        element = format!("<link name={:?}>", urdf.links[first].name);
                    }
                    format!(" (the body of URDF links {})", names.join(", "))
                }
                _ => String::new(),
            };
            format!("{place}{which}: {problem}")
        })
        .collect();
    UrdfError {
        line,
        element,
        problem: format!("the imported model is not valid: {}", problems.join("; ")),
    }
}

/// How far the model's frames are from the URDF's: at q = 0 and at 24 joint
/// vectors spread over the limits (a fixed sequence), every link that moves and
/// the tool, placed by the model and by the URDF's own joint transforms.
fn deviation(
    model: &Model,
    tree: &Tree,
    chain: &Chain,
    attach: &[DAffine3],
    tool_in_tip: &DAffine3,
) -> Deviation {
    let n = model.dof();
    let mut rng = fastrand::Rng::with_seed(15);
    let mut data = Data::new(model);
    let mut worst = Deviation::default();
    let mut q = vec![0.0; n];
    for sample in 0..25 {
        if sample > 0 {
            for (k, (lo, hi)) in model.limits().enumerate() {
                q[k] = lo + (hi - lo) * rng.f64();
            }
        }
        forward_kinematics(model, &mut data, &q);
        let urdf = chain.poses_at(tree, &q);
        let mut compare = |kit: DAffine3, theirs: DAffine3| {
            worst.position = worst
                .position
                .max((kit.translation - theirs.translation).length());
            worst.rotation = worst
                .rotation
                .max(rotation_angle_between(&kit.matrix3, &theirs.matrix3));
        };
        for (l, pose) in urdf.iter().enumerate() {
            let body = chain.body_of_link[l];
            if body > 0 {
                compare(data.world[body - 1] * attach[l], *pose);
            }
        }
        compare(data.tool, urdf[chain.tip] * *tool_in_tip);
    }
    worst
}

/// Sentences on what the import decided: where frame {0} is, which joints off the
/// chain were locked, and how closely the table reproduces the URDF.
fn describe_decisions(
    urdf: &Urdf,
    chain: &Chain,
    model: &Model,
    derivation: &dh::Derivation,
    deviation: Deviation,
    notes: &mut Vec<String>,
) {
    let z0 = derivation.placed[0].frame.matrix3.z_axis;
    let first = &urdf.joints[chain.joints[0]].name;
    if z0.z < -0.5 {
        notes.push(format!(
            "Joint {first:?}'s axis points down (along {:?} in the base link), so z₀ and z₁ point down too and `base` turns frame {{0}} over: D-H turns a joint about +z, and z₁ along the URDF's axis keeps q₁ the URDF's.",
            round3(z0)
        ));
    } else if z0.z < 1.0 - 1e-12 {
        notes.push(format!(
            "Joint {first:?}'s axis is along {:?} in the base link, so `base` turns frame {{0}} to it.",
            round3(z0)
        ));
    }
    if model.base.translation.length() > 1e-12 {
        notes.push(format!(
            "Frame {{0}} is at {:?} m in the base link (where its origin projects onto joint {first:?}'s axis).",
            round3(model.base.translation)
        ));
    }
    for &j in &chain.locked {
        let joint = &urdf.joints[j];
        notes.push(format!(
            "Joint {:?} ({}) is off the chain: locked at 0 and its link lumped into the body it hangs from{}.",
            joint.name,
            joint.kind.name(),
            match &joint.mimic {
                Some((leader, _)) => format!(" (it mimics {leader:?}, which the model does not follow)"),
                None => String::new(),
            }
        ));
    }
    if deviation.position > 1e-9 || deviation.rotation > 1e-9 {
        notes.push(format!(
            "Axes within the tolerances of parallel or intersecting (1e-5 rad, 1e-6 m) were taken as such, so the D-H table reproduces the URDF's link frames to {:.1e} m and {:.1e} rad, not exactly.",
            deviation.position, deviation.rotation
        ));
    }
}

/// A vector to 3 decimals, for notes.
fn round3(v: DVec3) -> [f64; 3] {
    v.to_array().map(|x| {
        let r = (x * 1e3).round() / 1e3;
        if r == 0.0 {
            0.0
        } else {
            r
        }
    })
}
