//! The arm itself: base, ground grid, links along the D-H segments, joint axes,
//! centres of mass and a triad at every frame.

use glam::{DAffine3, DVec3};

use super::{
    palette, Arrow, AxisShape, Cylinder, Label, LabelKind, Line, Marker, Rgb, Scene, Segment,
};
use crate::ik::TargetMode;
use crate::model::{Convention, JointType, Model};
use crate::page_state::IkGoal;
use crate::page_state::MeshView;
use crate::page_state::PageState;
use crate::transforms::from_roll_pitch_yaw;
use crate::Data;

/// Sizes of the drawn parts, all proportional to the arm's size so a 0.3 m hobby
/// arm and a 1.5 m industrial one look alike.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Sizes {
    /// The arm's size: the sum of its D-H lengths and the tool offset, m.
    pub arm: f64,
    /// Link radius.
    pub link: f64,
    /// Joint-axis solid: radius and length.
    pub joint_radius: f64,
    pub joint_length: f64,
    /// Frame triads: axis length and shaft radius.
    pub triad: f64,
    pub triad_radius: f64,
    /// Centre-of-mass marker radius.
    pub com: f64,
    /// How far below the base the ground is.
    pub ground: f64,
}

impl Sizes {
    pub(super) fn of(model: &Model) -> Self {
        let mut arm: f64 = model
            .joints
            .iter()
            .map(|j| {
                let travel = match j.kind {
                    JointType::Prismatic => j.lower.abs().max(j.upper.abs()).min(2.0),
                    JointType::Revolute => 0.0,
                };
                j.a.abs() + j.d.abs() + travel
            })
            .sum::<f64>()
            + model.tool.translation.length();
        if !(arm.is_finite() && arm > 0.05) {
            arm = 0.05;
        }
        Sizes {
            arm,
            link: 0.012 * arm,
            joint_radius: 0.02 * arm,
            joint_length: 0.07 * arm,
            triad: 0.13 * arm,
            triad_radius: 0.0035 * arm,
            com: 0.016 * arm,
            ground: 0.12 * arm,
        }
    }
}

/// The world's up: against gravity, or `+z` for an arm without gravity.
pub(super) fn up_of(model: &Model) -> DVec3 {
    let g = model.gravity;
    if g.is_finite() && g.length() > 1e-9 {
        -g.normalize()
    } else {
        DVec3::Z
    }
}

/// `{0}`, `{3}`, `{tool}`.
pub(super) fn frame_name(i: usize) -> String {
    format!("{{{i}}}")
}

/// Digits as subscripts: `12` becomes `₁₂`.
pub(super) fn sub(i: usize) -> String {
    i.to_string()
        .chars()
        .map(|c| char::from_u32(0x2080 + (c as u32 - '0' as u32)).unwrap_or(c))
        .collect()
}

/// The frames the D-H table defines, as `(name, ^WT)`: `{world}` when the model
/// has a base (issue 10: frame {0} placed elsewhere in the world), `{0}` (at the
/// model's `base` in the world), `{1}`..`{n}` in the model's convention, then `{tool}`.
pub(super) fn frames(model: &Model, data: &Data) -> Vec<(String, DAffine3)> {
    let mut out = Vec::with_capacity(model.dof() + 3);
    if model.has_base() {
        out.push(("{world}".to_string(), DAffine3::IDENTITY));
    }
    out.push((frame_name(0), model.base));
    out.extend(
        data.world
            .iter()
            .enumerate()
            .map(|(i, t)| (frame_name(i + 1), *t)),
    );
    out.push(("{tool}".to_string(), data.tool));
    out
}

/// The arm: base, grid, links, joint axes, centres of mass and frame triads.
pub(super) fn arm(model: &Model, data: &Data, sizes: &Sizes, input: &PageState, scene: &mut Scene) {
    let up = scene.up;
    let ground = -up * sizes.ground;
    // The meshes alone: no pedestal, links or joint axes (the frames stay, as toggled).
    let skeleton = input.meshes != MeshView::Meshes;

    // The base: a pedestal from the ground up to just below joint 1's solid.
    let top = -up * (0.5 * sizes.joint_length);
    let height = (top - ground).length();
    if skeleton {
        scene.cylinders.push(Cylinder {
            center: (top + ground) * 0.5,
            axis: up,
            length: height,
            radius: 0.07 * sizes.arm,
            shape: AxisShape::Round,
            color: palette::base(),
        });
    }

    if input.view.grid {
        grid(ground, up, sizes, scene);
    }

    // Links along the D-H segments between consecutive frame origins.
    if skeleton {
        links(
            model,
            data,
            sizes.link,
            sizes.link * 0.8,
            palette::link(),
            scene,
        );

        // Joint axes along each joint frame's z (the axis the joint turns about or
        // slides along, for either convention).
        for (i, frame) in data.joint_world.iter().enumerate() {
            let (shape, color, radius) = match model.joints[i].kind {
                JointType::Revolute => (AxisShape::Round, palette::revolute(), sizes.joint_radius),
                JointType::Prismatic => (
                    AxisShape::Square,
                    palette::prismatic(),
                    sizes.joint_radius * 0.85,
                ),
            };
            scene.cylinders.push(Cylinder {
                center: frame.translation,
                axis: frame.matrix3.z_axis,
                length: sizes.joint_length,
                radius,
                shape,
                color,
            });
        }
    }

    if input.view.com {
        for (i, link) in model.links.iter().enumerate() {
            let c = data.world[i].transform_point3(link.com);
            scene.markers.push(Marker {
                center: c,
                radius: sizes.com,
                colors: [Rgb::hex(0x202020), Rgb::hex(0xf2c200)],
            });
            scene.labels.push(Label {
                anchor: c,
                text: format!("C{}", sub(i + 1)),
                kind: LabelKind::Com,
                color: Rgb::hex(0x202020),
            });
        }
    }

    if input.view.frames {
        let frames = frames(model, data);
        for (_, t) in &frames {
            triad(t, sizes.triad, sizes.triad_radius, 0.0, scene);
        }
        // ^W P_0: a thin line from the world's origin to {0}'s, in the base's colour.
        if model.base.translation.length() > 1e-9 {
            scene.lines.push(Line {
                from: DVec3::ZERO,
                to: model.base.translation,
                color: palette::base(),
            });
        }
        // One label per place: frames that coincide ({0} and {1} of LittleRA)
        // share it, `{0},{1}`.
        let mut placed: Vec<(DVec3, String)> = Vec::new();
        for (name, t) in frames {
            let p = t.translation;
            match placed
                .iter_mut()
                .find(|(q, _)| (*q - p).length() < 1e-3 * sizes.arm)
            {
                Some((_, text)) => {
                    text.push(',');
                    text.push_str(&name);
                }
                None => placed.push((p, name)),
            }
        }
        for (anchor, text) in placed {
            scene.labels.push(Label {
                anchor,
                text,
                kind: LabelKind::Frame,
                color: Rgb::hex(0x1d2330),
            });
        }
    }
}

/// A frame's three axes as arrows, x red, y green, z blue; `fade` mixes them
/// towards the background.
pub(super) fn triad(t: &DAffine3, length: f64, radius: f64, fade: f32, scene: &mut Scene) {
    let colors = [palette::x_axis(), palette::y_axis(), palette::z_axis()];
    let axes = [t.matrix3.x_axis, t.matrix3.y_axis, t.matrix3.z_axis];
    for (axis, color) in axes.into_iter().zip(colors) {
        scene.arrows.push(Arrow {
            from: t.translation,
            vector: axis * length,
            radius,
            double_head: false,
            color: color.faded_to(scene.background, fade),
        });
    }
}

/// The D-H segments as `(from, to)` pairs, two per joint: for modified D-H the `a`
/// segment along `x_{i-1}` then the `d` segment along `z_i` (Craig figure 3.5);
/// for standard D-H the `d` segment along `z_{i-1}` then the `a` segment along `x_i`.
pub(super) fn dh_segments(model: &Model, data: &Data) -> Vec<(DVec3, DVec3)> {
    let mut out = Vec::with_capacity(2 * model.dof());
    let mut prev = model.base;
    for (i, joint) in model.joints.iter().enumerate() {
        let here = data.world[i];
        let corner = match model.convention {
            // O_{i-1} + a_{i-1} x_{i-1}, where x_{i-1} meets z_i.
            Convention::Modified => prev.translation + joint.a * prev.matrix3.x_axis,
            // O_{i-1} + d_i z_{i-1}, where z_{i-1} meets x_i.
            // (O_i = that point + a_i x_i.)
            Convention::Standard => here.translation - joint.a * here.matrix3.x_axis,
        };
        out.push((prev.translation, corner));
        out.push((corner, here.translation));
        prev = here;
    }
    out
}

/// An arm's links at the pose of `data`: along the D-H segments (`radius`), then
/// from the last frame to the tool point (`tool_radius`); zero lengths left out.
fn links(model: &Model, data: &Data, radius: f64, tool_radius: f64, color: Rgb, scene: &mut Scene) {
    let last = data.world.last().map_or(DVec3::ZERO, |t| t.translation);
    let tool = (last, data.tool.translation, tool_radius);
    let segments = dh_segments(model, data)
        .into_iter()
        .map(|(a, b)| (a, b, radius));
    for (from, to, radius) in segments.chain([tool]) {
        if (to - from).length() > 1e-9 {
            scene.segments.push(Segment {
                from,
                to,
                radius,
                color,
            });
        }
    }
}

/// The Control panel's reference arm at `q_ref`: thinner links along the same D-H
/// segments, in the reference colour, and a marker at its tool point. Where the
/// controller tracks well it hides inside the simulated arm; where it lags, it
/// shows beside it, the tracking error in space.
pub(super) fn reference_arm(model: &Model, q_ref: &[f64], sizes: &Sizes, scene: &mut Scene) {
    let mut data = Data::new(model);
    crate::kinematics::forward_kinematics(model, &mut data, q_ref);
    let color = palette::reference();
    let radius = sizes.link * 0.55;
    links(model, &data, radius, radius, color, scene);
    scene.markers.push(Marker {
        center: data.tool.translation,
        radius: sizes.com * 0.8,
        colors: [color, Rgb::hex(0xffffff)],
    });
}

/// The tool's wrench on its environment (`state.tip`, given in the tool frame):
/// its force as an arrow from the tool point, its moment as a double-headed one,
/// each a fixed length along its direction with its size in the label (Craig
/// 6.5: ⁿ⁺¹fₙ₊₁ and ⁿ⁺¹nₙ₊₁, the force and moment the hand exerts; statics
/// τ = Jᵀ F, Craig section 5.10).
pub(super) fn tip_wrench(
    data: &Data,
    tip: &crate::dynamics::Wrench,
    sizes: &Sizes,
    scene: &mut Scene,
) {
    let at = data.tool.translation;
    let color = palette::wrench();
    for (v, double_head, name, unit) in
        [(tip.force, false, "f", "N"), (tip.moment, true, "n", "N·m")]
    {
        let size = v.length();
        if size <= 1e-9 {
            continue;
        }
        let world = data.tool.matrix3 * v / size;
        let vector = world * (0.2 * sizes.arm);
        scene.arrows.push(Arrow {
            from: at,
            vector,
            radius: sizes.triad_radius * 1.3,
            double_head,
            color,
        });
        scene.labels.push(Label {
            anchor: at + vector,
            text: format!("{name}_tool {} {unit}", super::number(size, 3)),
            kind: LabelKind::Vector,
            color,
        });
    }
}

/// The Control panel's wall through `point` with normal `normal`: a hatched
/// square half the arm's size across, centred where the tool meets it, and a
/// short line along the normal on the side it pushes back from.
pub(super) fn wall(point: DVec3, normal: DVec3, sizes: &Sizes, scene: &mut Scene) {
    let n = normal.normalize();
    // Two unit vectors in the plane: any vector not along n, crossed with it.
    let helper = if n.x.abs() < 0.9 { DVec3::X } else { DVec3::Y };
    let u = n.cross(helper).normalize();
    let v = n.cross(u);
    let half = 0.25 * sizes.arm;
    let color = palette::wall();
    let steps = 6;
    for k in 0..=steps {
        let s = -half + 2.0 * half * f64::from(k) / f64::from(steps);
        for (along, across) in [(u, v), (v, u)] {
            scene.lines.push(Line {
                from: point + along * s - across * half,
                to: point + along * s + across * half,
                color,
            });
        }
    }
    scene.lines.push(Line {
        from: point,
        to: point + n * (0.3 * half),
        color,
    });
}

/// The inverse-kinematics target: a marker (magenta and white, unlike a centre
/// of mass's black and yellow) at the point, the approach it asks for (the tool's
/// z axis) as an arrow for `pose` and `position+axis`, and the tool's x axis too
/// for `pose`.
pub(super) fn target(goal: &IkGoal, sizes: &Sizes, scene: &mut Scene) {
    let p = DVec3::from_array(goal.position);
    let r = from_roll_pitch_yaw(DVec3::from_array(goal.rpy));
    let color = palette::target();
    scene.markers.push(Marker {
        center: p,
        radius: sizes.com * 1.3,
        colors: [color, Rgb::hex(0xffffff)],
    });
    let axes: &[(DVec3, Rgb)] = match goal.target_mode() {
        Some(TargetMode::Pose) => &[(r.z_axis, color), (r.x_axis, palette::x_axis())],
        Some(TargetMode::PositionAxis) => &[(r.z_axis, color)],
        _ => &[],
    };
    for &(axis, c) in axes {
        scene.arrows.push(Arrow {
            from: p,
            vector: axis * sizes.triad,
            radius: sizes.triad_radius * 1.3,
            double_head: false,
            color: c,
        });
    }
    scene.labels.push(Label {
        anchor: p,
        text: "target".into(),
        kind: LabelKind::Target,
        color,
    });
}

/// The ground grid: lines in the plane through `origin` perpendicular to `up`.
fn grid(origin: DVec3, up: DVec3, sizes: &Sizes, scene: &mut Scene) {
    let spacing = nice(sizes.arm / 6.0);
    let count = (1.1 * sizes.arm / spacing).ceil() as i32;
    let half = f64::from(count) * spacing;
    let (u, v) = plane_axes(up);
    for k in -count..=count {
        let s = f64::from(k) * spacing;
        let color = if k == 0 {
            palette::grid(scene.dark).faded_to(scene.background, -0.35)
        } else {
            palette::grid(scene.dark)
        };
        scene.lines.push(Line {
            from: origin + u * s - v * half,
            to: origin + u * s + v * half,
            color,
        });
        scene.lines.push(Line {
            from: origin + v * s - u * half,
            to: origin + v * s + u * half,
            color,
        });
    }
    scene.grid_spacing = spacing;
}

/// Two unit axes spanning the plane perpendicular to `up`: base x and y for a
/// z-up world.
pub(super) fn plane_axes(up: DVec3) -> (DVec3, DVec3) {
    let u = (DVec3::X - up * up.dot(DVec3::X))
        .try_normalize()
        .unwrap_or_else(|| (DVec3::Y - up * up.dot(DVec3::Y)).normalize());
    (u, up.cross(u))
}

/// The number of the 1-2-5 series nearest `x` from below (for grid spacings).
pub(super) fn nice(x: f64) -> f64 {
    let decade = 10f64.powf(x.log10().floor());
    let m = x / decade;
    let step = if m >= 5.0 {
        5.0
    } else if m >= 2.0 {
        2.0
    } else {
        1.0
    };
    step * decade
}

/// The sphere the camera frames: every frame origin, the tool, the centres of
/// mass and the base.
pub(super) fn bounds(data: &Data, sizes: &Sizes, scene: &mut Scene) {
    let mut points: Vec<DVec3> = vec![DVec3::ZERO, -scene.up * sizes.ground, data.tool.translation];
    points.extend(data.world.iter().map(|t| t.translation));
    points.extend(scene.markers.iter().map(|m| m.center));
    let (mut lo, mut hi) = (points[0], points[0]);
    for p in &points {
        lo = lo.min(*p);
        hi = hi.max(*p);
    }
    let center = (lo + hi) * 0.5;
    let radius = points
        .iter()
        .map(|p| (*p - center).length())
        .fold(0.0, f64::max);
    scene.center = center;
    scene.radius = radius + sizes.triad;
}
