use glam::{DQuat, DVec3};

use super::camera::Camera;
use super::mesh::{Mesh, Vertex};
use super::*;
use crate::dynamics::{rnea_breakdown, Pass, Quantity};
use crate::model::presets::{littlera, preset};
use crate::page_state::{IkGoal, PageState, Theme, Toggles, Units};
use crate::Data;

const MM: f64 = 1e-3;

/// A state at these joint values, no joint chosen, no Newton-Euler vectors.
fn input(q: &[f64], qd: &[f64], qdd: &[f64]) -> PageState {
    let mut s = PageState::new("littlera", &littlera());
    s.q = q.to_vec();
    s.qd = qd.to_vec();
    s.qdd = qdd.to_vec();
    s.joint = 0;
    s.view.dynamics = false;
    s
}

fn label<'s>(scene: &'s Scene, text: &str) -> &'s Label {
    scene
        .labels
        .iter()
        .find(|l| l.text == text)
        .unwrap_or_else(|| {
            let all: Vec<_> = scene.labels.iter().map(|l| l.text.as_str()).collect();
            panic!("no label {text:?} in {all:?}")
        })
}

fn near(a: DVec3, b: DVec3, tol: f64) -> bool {
    (a - b).length() <= tol
}

#[test]
fn littlera_frames_sit_where_the_table_puts_them() {
    let arm = littlera();
    let z = [0.0; 5];
    let scene = build(&arm, &input(&z, &z, &z));
    // {0} and {1} coincide (alpha0 = a0 = d1 = 0) and share one label.
    assert!(near(label(&scene, "{0},{1}").anchor, DVec3::ZERO, 1e-12));
    let at = |t: &str| label(&scene, t).anchor / MM;
    assert!(near(at("{2}"), DVec3::new(20.0, 0.0, 0.0), 1e-9));
    assert!(near(at("{3}"), DVec3::new(125.0, 0.0, 0.0), 1e-9));
    assert!(near(at("{4}"), DVec3::new(220.0, 0.0, 0.0), 1e-9));
    assert!(near(at("{5}"), DVec3::new(230.0, 0.0, 70.0), 1e-9));
    assert!(near(at("{tool}"), DVec3::new(290.0, 0.0, 70.0), 1e-9));
    // A triad (3 arrows) for each of the 7 frames, nothing else with the step off.
    assert_eq!(scene.arrows.len(), 3 * 7);
    // Five revolute joint axes and the base.
    assert_eq!(scene.cylinders.len(), 6);
    assert!(scene.cylinders.iter().all(|c| c.shape == AxisShape::Round));
    // The links: the D-H lengths 20 + 105 + 95 + 70 + 10 mm, then the 60 mm tool.
    let total: f64 = scene
        .segments
        .iter()
        .map(|s| (s.to - s.from).length())
        .sum();
    assert!((total / MM - 360.0).abs() < 1e-9, "{total}");
    // Every centre of mass is marked and named.
    assert_eq!(scene.markers.len(), 5);
    let c2 = label(&scene, "C₂").anchor / MM;
    assert!(near(c2, DVec3::new(95.0, 0.0, 0.0), 1e-9), "{c2}");
    assert_eq!(scene.up, DVec3::Z);
}

#[test]
fn frames_follow_the_joints() {
    let arm = littlera();
    let q = [0.4, 0.9, -0.7, 0.3, 1.1];
    let scene = build(&arm, &input(&q, &[0.0; 5], &[0.0; 5]));
    let mut data = Data::new(&arm);
    crate::kinematics::forward_kinematics(&arm, &mut data, &q);
    for i in 2..=5 {
        let l = label(&scene, &format!("{{{i}}}"));
        assert!(near(l.anchor, data.world[i - 1].translation, 1e-12));
    }
    assert!(near(
        label(&scene, "{tool}").anchor,
        data.tool.translation,
        1e-12
    ));
    // The triad of {3} points along frame 3's axes: arrows 3*3.. (after {0} {1} {2}).
    let x3 = scene.arrows[9].vector.normalize();
    assert!(near(x3, data.world[2].matrix3.x_axis, 1e-12));
    assert_eq!(scene.arrows[9].color, palette::x_axis());
    assert_eq!(scene.arrows[11].color, palette::z_axis());
}

#[test]
fn dh_construction_of_joint_2_shows_its_row() {
    let arm = littlera();
    let q = [0.0, 30f64.to_radians(), 0.0, 0.0, 0.0];
    let z = [0.0; 5];
    let mut inp = input(&q, &z, &z);
    inp.joint = 2;
    let scene = build(&arm, &inp);
    // Row 2 of LittleRA's table: alpha1 = 90 deg, a1 = 20 mm, theta2 = q2, d2 = 0.
    let a = label(&scene, "a₁ = 20 mm");
    assert!(near(a.anchor / MM, DVec3::new(10.0, 0.0, 0.0), 1e-9));
    label(&scene, "α₁ = 90°");
    label(&scene, "θ₂ = 30°");
    label(&scene, "d₂ = 0 mm");
    for axis in ["x₁", "z₁", "x₂", "z₂"] {
        label(&scene, axis);
    }
    // The alpha arc turns z1 into z2 about x1; the theta arc x1 into x2 about z2.
    let mut data = Data::new(&arm);
    crate::kinematics::forward_kinematics(&arm, &mut data, &q);
    let (f1, f2) = (data.world[0], data.world[1]);
    assert_eq!(scene.arcs.len(), 2);
    let end = |arc: &Arc| DQuat::from_axis_angle(arc.axis, arc.angle) * arc.start;
    let alpha = &scene.arcs[0];
    assert!(near(alpha.axis, f1.matrix3.x_axis, 1e-12));
    assert!(near(end(alpha), f2.matrix3.z_axis, 1e-12));
    let theta = &scene.arcs[1];
    assert!(near(theta.axis, f2.matrix3.z_axis, 1e-12));
    assert!(near(end(theta), f2.matrix3.x_axis, 1e-12));
    assert!((theta.angle - 30f64.to_radians()).abs() < 1e-12);
    // The a1 segment is drawn over the link, in the construction's colour.
    assert!(scene.segments.iter().any(|s| s.color == palette::dh()
        && near((s.to - s.from) / MM, DVec3::new(20.0, 0.0, 0.0), 1e-9)));
}

#[test]
fn dh_labels_follow_the_units_and_the_offsets() {
    let arm = littlera();
    let q = [0.0; 5];
    let mut inp = input(&q, &q, &q);
    inp.joint = 4;
    inp.units = Units::Si;
    let scene = build(&arm, &inp);
    // Row 4: alpha3 = -180 deg, a3 = 95 mm, theta4 = q4 - 90 deg, d4 = 0.
    label(&scene, "a₃ = 0.095 m");
    label(&scene, "α₃ = \u{2212}3.1416 rad");
    label(&scene, "θ₄ = \u{2212}1.5708 rad");
    inp.units = Units::MmDeg;
    inp.joint = 5;
    let scene = build(&arm, &inp);
    label(&scene, "α₄ = \u{2212}90°");
    label(&scene, "a₄ = 70 mm");
    label(&scene, "θ₅ = 90°");
    label(&scene, "d₅ = 10 mm");
}

#[test]
fn standard_dh_and_prismatic_joints_are_drawn_their_way() {
    // The Stanford arm has a prismatic joint 3.
    let arm = preset("stanford").unwrap();
    let n = arm.dof();
    let q = vec![0.2; n];
    let z = vec![0.0; n];
    let mut inp = input(&q, &z, &z);
    inp.joint = 3;
    let scene = build(&arm, &inp);
    let squares: Vec<_> = scene
        .cylinders
        .iter()
        .filter(|c| c.shape == AxisShape::Square)
        .collect();
    assert_eq!(squares.len(), 1);
    assert_eq!(squares[0].color, palette::prismatic());
    // The D-H segments end at the frame origins, whatever the convention.
    let mut data = Data::new(&arm);
    crate::kinematics::forward_kinematics(&arm, &mut data, &q);
    let segs = parts::dh_segments(&arm, &data);
    for i in 0..n {
        assert!(near(segs[2 * i + 1].1, data.world[i].translation, 1e-12));
        let start = if i == 0 {
            DVec3::ZERO
        } else {
            data.world[i - 1].translation
        };
        assert!(near(segs[2 * i].0, start, 1e-12));
    }
    // A PUMA (standard D-H in its preset? either way): the joint-3 row is labelled.
    let d3 = arm.joints[2].theta_d(q[2]).1;
    let text = format!("d₃ = {}", Units::MmDeg.length(d3));
    label(&scene, &text);
}

#[test]
fn stepper_walks_outward_then_inward() {
    assert_eq!(steps_of(5), 10);
    let order: Vec<_> = (0..10).map(|s| step_link(5, s)).collect();
    assert_eq!(order[0], (Pass::Outward, 1));
    assert_eq!(order[4], (Pass::Outward, 5));
    assert_eq!(order[5], (Pass::Inward, 5));
    assert_eq!(order[9], (Pass::Inward, 1));
    // Craig's order: the velocities (5.45)-(5.47), then (6.45)-(6.50).
    assert_eq!(
        step_quantities(Pass::Outward),
        &[
            Quantity::Omega,
            Quantity::V,
            Quantity::Vc,
            Quantity::OmegaDot,
            Quantity::VDot,
            Quantity::VcDot,
            Quantity::Force,
            Quantity::Moment
        ]
    );
    assert_eq!(
        step_quantities(Pass::Inward),
        &[Quantity::LinkForce, Quantity::LinkMoment, Quantity::Tau]
    );
}

#[test]
fn newton_euler_vectors_are_the_breakdowns_in_the_base_frame() {
    let arm = littlera();
    let q = [0.3, 0.8, -0.6, 0.4, 0.2];
    let qd = [0.5, -0.4, 0.9, 0.3, -0.2];
    let qdd = [1.0, 0.5, -0.8, 0.2, 0.4];
    let mut inp = input(&q, &qd, &qdd);
    inp.view = Toggles {
        frames: false,
        dh: false,
        com: false,
        ..Toggles::default()
    };
    let mut data = Data::new(&arm);
    let breakdown = rnea_breakdown(&arm, &mut data, &q, &qd, &qdd, Wrench::default());
    crate::kinematics::forward_kinematics(&arm, &mut data, &q);

    // Step 2: outward, link 3 (link 2 faint).
    inp.step = 3;
    let scene = build(&arm, &inp);
    assert_eq!(scene.legend.len(), 8);
    let f3 = breakdown
        .steps
        .iter()
        .find(|s| s.link == 3 && s.quantity == Quantity::Force)
        .unwrap();
    let world = data.joint_world[2].matrix3 * f3.value;
    let color = scene
        .legend
        .iter()
        .find(|e| e.quantity == "F")
        .unwrap()
        .color;
    let arrow = scene
        .arrows
        .iter()
        .find(|a| a.color == color)
        .expect("an F arrow");
    // Along F, from the centre of mass, as long as the legend's scale says.
    assert!(near(arrow.vector.normalize(), world.normalize(), 1e-9));
    let com = data.joint_world[2].transform_point3(arm.bodies()[2].com);
    assert!(near(arrow.from, com, 1e-12));
    let scale = scene
        .legend
        .iter()
        .find(|e| e.quantity == "F")
        .unwrap()
        .metres_per_unit;
    assert!((arrow.vector.length() - world.length() * scale).abs() < 1e-9);
    // The label names it and gives its size.
    let text = format!("³F₃ {} N", newton_euler::sig3(world.length()));
    assert_eq!(label(&scene, &text).kind, LabelKind::Vector);
    // v at frame 3's origin, v_C at the centre of mass, each along the breakdown's
    // value turned into the world, as long as the legend's scale says.
    for (quantity, name, at) in [
        (Quantity::V, "v", data.joint_world[2].translation),
        (Quantity::Vc, "vc", com),
    ] {
        let st = breakdown
            .steps
            .iter()
            .find(|s| s.link == 3 && s.quantity == quantity)
            .unwrap();
        let world = data.joint_world[2].matrix3 * st.value;
        let entry = scene.legend.iter().find(|e| e.quantity == name).unwrap();
        assert_eq!(entry.unit, "m/s");
        let arrow = scene
            .arrows
            .iter()
            .find(|a| a.color == entry.color)
            .unwrap_or_else(|| panic!("a {name} arrow"));
        assert!(near(arrow.from, at, 1e-12), "{name} from {:?}", arrow.from);
        assert!(near(arrow.vector.normalize(), world.normalize(), 1e-9));
        assert!((arrow.vector.length() - world.length() * entry.metres_per_unit).abs() < 1e-9);
        assert!(!arrow.double_head);
        let text = format!(
            "{} {} m/s",
            st.symbol().0,
            newton_euler::sig3(world.length())
        );
        assert_eq!(label(&scene, &text).kind, LabelKind::Vector);
    }
    // The velocities' colours are not the frames' axes'.
    for e in &scene.legend {
        for axis in [palette::x_axis(), palette::y_axis(), palette::z_axis()] {
            assert_ne!(e.color, axis, "{} drawn in an axis colour", e.quantity);
        }
    }
    // Current and previous link: eight quantities each, the previous faint.
    assert_eq!(scene.arrows.len(), 16);
    assert!(scene
        .arrows
        .iter()
        .any(|a| a.color == color.faded_to(palette::BACKGROUND, 0.6)));

    // Step 9: inward, link 1: f1, n1 and the torque as a turning arrow.
    inp.step = 10;
    let scene = build(&arm, &inp);
    let tau1 = breakdown
        .steps
        .iter()
        .find(|s| s.link == 1 && s.quantity == Quantity::Tau)
        .unwrap()
        .value
        .x;
    label(&scene, &format!("τ₁ = {} N·m", newton_euler::sig3(tau1)));
    assert_eq!(scene.arcs.len(), 2, "tau1 and the faint tau2");
    assert_eq!(scene.arcs[1].angle.signum(), tau1.signum());
}

#[test]
fn toggles_turn_parts_off() {
    let arm = littlera();
    let z = [0.0; 5];
    let mut inp = input(&z, &z, &z);
    inp.view = Toggles::NONE;
    inp.joint = 2;
    inp.step = 1;
    let scene = build(&arm, &inp);
    assert!(scene.labels.is_empty());
    assert!(scene.lines.is_empty(), "no grid");
    assert!(scene.markers.is_empty());
    assert!(scene.arrows.is_empty());
    assert!(scene.arcs.is_empty());
    // The arm stays: links, joint axes, base.
    assert_eq!(scene.cylinders.len(), 6);
    assert!(!scene.segments.is_empty());

    let mut t = Toggles::default();
    assert!(t.set("rne", false));
    assert!(!t.dynamics);
    assert!(!t.set("nonsense", true));
    assert_eq!(Toggles::from_bits(t.bits()), t);
    assert_eq!(Toggles::default().bits(), 0b11_1111);
}

#[test]
fn the_ik_target_is_marked_with_the_approach_it_asks_for() {
    let arm = littlera();
    let z = [0.0; 5];
    let mut inp = input(&z, &z, &z);
    inp.view = Toggles::NONE;
    let bare = build(&arm, &inp);
    inp.target = Some(IkGoal {
        position: [0.25, 0.0, 0.1],
        rpy: [0.0, std::f64::consts::FRAC_PI_2, 0.0],
        mode: "position+axis".into(),
    });
    let scene = build(&arm, &inp);
    assert_eq!(scene.markers.len(), bare.markers.len() + 1);
    let m = scene.markers.last().unwrap();
    assert!(near(m.center, DVec3::new(0.25, 0.0, 0.1), 1e-12));
    assert_eq!(m.colors[0], palette::target());
    // One arrow: the approach, RotY(90 deg) z = +x.
    assert_eq!(scene.arrows.len(), bare.arrows.len() + 1);
    assert!(near(
        scene.arrows.last().unwrap().vector.normalize(),
        DVec3::X,
        1e-12
    ));
    assert!(scene.labels.is_empty(), "labels off");
    inp.view.labels = true;
    inp.target.as_mut().unwrap().mode = "pose".into();
    let scene = build(&arm, &inp);
    assert_eq!(
        scene.arrows.len(),
        bare.arrows.len() + 2,
        "pose: the x axis too"
    );
    assert_eq!(label(&scene, "target").kind, LabelKind::Target);
}

#[test]
fn the_dark_theme_draws_on_dark_grey() {
    let arm = littlera();
    let z = [0.0; 5];
    let mut inp = input(&z, &z, &z);
    assert_eq!(build(&arm, &inp).background, palette::BACKGROUND);
    inp.theme = Theme::Dark;
    let scene = build(&arm, &inp);
    assert_eq!(scene.background.css(), "#1e222a");
    assert!(scene.lines.iter().all(|l| l.color != palette::grid(false)));
}

#[test]
fn bad_joint_values_draw_the_nearest_good_state() {
    let arm = littlera();
    let z = [0.0; 5];
    let good = build(&arm, &input(&z, &z, &z));
    let bad = build(&arm, &input(&[f64::NAN, 0.0], &[], &[f64::INFINITY; 5]));
    assert_eq!(good.labels, bad.labels);
    assert_eq!(good.segments, bad.segments);
}

#[test]
fn grid_lies_below_the_base_with_a_round_spacing() {
    let arm = littlera();
    let z = [0.0; 5];
    let scene = build(&arm, &input(&z, &z, &z));
    // LittleRA is 0.36 m across: a 50 mm grid, 0.12 * 0.36 m below frame 0.
    assert!((scene.grid_spacing - 0.05).abs() < 1e-12);
    assert!(scene
        .lines
        .iter()
        .all(|l| (l.from.z + 0.0432).abs() < 1e-12 && (l.to.z + 0.0432).abs() < 1e-12));
    assert_eq!(parts::nice(0.36 / 6.0), 0.05);
    assert_eq!(parts::nice(0.019), 0.01);
}

#[test]
fn numbers_read_well() {
    assert_eq!(number(20.0000001, 1), "20");
    assert_eq!(number(-0.00001, 1), "0");
    assert_eq!(number(-90.0, 1), "\u{2212}90");
    assert_eq!(newton_euler::sig3(0.012345), "0.0123");
    assert_eq!(newton_euler::sig3(1234.6), "1235");
    assert_eq!(newton_euler::sig3(-0.0000845), "\u{2212}8.45e\u{2212}5");
    assert_eq!(Rgb::hex(0xd62728).css(), "#d62728");
}

#[test]
fn mesh_has_unit_normals_and_the_gpu_layout() {
    let arm = littlera();
    let q = [0.1, 0.7, -0.4, 0.2, 0.5];
    let mut inp = input(&q, &q, &q);
    inp.joint = 3;
    inp.step = 8;
    inp.view.dynamics = true;
    let scene = build(&arm, &inp);
    let mesh = Mesh::of(&scene);
    assert_eq!(mesh.triangles.len() % 3, 0);
    assert_eq!(mesh.lines.len(), 2 * scene.lines.len());
    for v in &mesh.triangles {
        let n = glam::Vec3::from(v.normal).length();
        assert!((n - 1.0).abs() < 1e-4, "normal of length {n}");
    }
    let mut bytes = Vec::new();
    mesh.triangle_bytes(&mut bytes);
    assert_eq!(bytes.len(), mesh.triangles.len() * Vertex::SIZE);
    let first = f32::from_le_bytes(bytes[0..4].try_into().unwrap());
    assert_eq!(first, mesh.triangles[0].position[0]);
    // Every vertex of the arm lies within the framing sphere (plus the arrows' reach).
    for v in &mesh.triangles {
        let p = glam::Vec3::from(v.position).as_dvec3();
        assert!((p - scene.center).length() < scene.radius + 0.3 * 0.36);
    }
}

#[test]
fn camera_projects_orbits_and_frames() {
    let mut cam = Camera {
        width: 800.0,
        height: 500.0,
        ..Camera::default()
    };
    cam.frame(DVec3::new(0.1, 0.0, 0.05), 0.2);
    // The target is at the canvas centre.
    let c = cam.project(cam.target).unwrap();
    assert!((c[0] - 400.0).abs() < 1e-9 && (c[1] - 250.0).abs() < 1e-9);
    assert!(c[2] > 0.0 && c[2] < 1.0);
    // The framed sphere's core (the sphere is a loose bound) is on the canvas.
    for d in [
        DVec3::X,
        DVec3::Y,
        DVec3::Z,
        -DVec3::X,
        -DVec3::Y,
        -DVec3::Z,
    ] {
        let p = cam.project(cam.target + d * 0.16).unwrap();
        assert!(
            p[0] >= 0.0 && p[0] <= 800.0 && p[1] >= 0.0 && p[1] <= 500.0,
            "{p:?}"
        );
    }
    // Up is up on screen, and +x points to the right from the default view.
    let above = cam.project(cam.target + DVec3::Z * 0.1).unwrap();
    assert!(above[1] < c[1]);
    let right = cam.project(cam.target + DVec3::X * 0.1).unwrap();
    assert!(right[0] > c[0]);
    // Orbiting keeps the distance; panning keeps the view direction.
    let d0 = (cam.eye() - cam.target).length();
    cam.orbit(120.0, -40.0);
    assert!(((cam.eye() - cam.target).length() - d0).abs() < 1e-12);
    let dir = (cam.target - cam.eye()).normalize();
    // The point under the canvas centre follows the pointer, 30 px to the right.
    let old = cam.target;
    cam.pan(30.0, 0.0);
    assert!(near((cam.target - cam.eye()).normalize(), dir, 1e-12));
    let after = cam.project(old).unwrap();
    assert!(
        (after[0] - 430.0).abs() < 1e-6 && (after[1] - 250.0).abs() < 1e-6,
        "{after:?}"
    );
    cam.zoom(0.5);
    assert!((cam.distance - 0.5 * d0).abs() < 1e-12);
    // Behind the eye: nothing.
    let behind = cam.eye() - dir;
    assert!(cam.project(behind).is_none());
}

#[test]
fn rounding_noise_reads_zero_in_the_labels() {
    // LittleRA at rest with its arm straight up: joint 1's axis is vertical, so
    // gravity gives it no torque; the recursion leaves rounding noise there.
    let arm = littlera();
    let z = [0.0; 5];
    let mut inp = input(&z, &z, &z);
    inp.view.dynamics = true;
    inp.view.frames = false;
    let mut data = Data::new(&arm);
    let breakdown = rnea_breakdown(&arm, &mut data, &z, &z, &z, Wrench::default());
    let tau1 = breakdown
        .steps
        .iter()
        .find(|s| s.link == 1 && s.quantity == Quantity::Tau)
        .unwrap()
        .value
        .x;
    // -6.16e-33 here: what the widget's label showed before.
    assert!(tau1 != 0.0 && tau1.abs() < 1e-12, "tau1 {tau1}");
    inp.step = 10;
    let scene = build(&arm, &inp);
    label(&scene, "τ₁ = 0 N·m");
    assert!(
        scene.labels.iter().all(|l| !l.text.contains('e')),
        "{:?}",
        scene.labels
    );
    // No turning arrow for a torque that reads 0 (tau2 is drawn faint).
    assert_eq!(scene.arcs.len(), 1);
    assert_eq!(newton_euler::shown(-6.16e-33, 0.0), 0.0);
    assert_eq!(newton_euler::shown(2e-13, 1.0), 0.0);
    assert_eq!(newton_euler::shown(1e-9, 1.0), 1e-9);
    assert_eq!(newton_euler::shown(1e-3, 1e12), 0.0);
}

#[test]
fn a_base_draws_the_world_and_frame_zero() {
    let plain = littlera();
    let mut inp = input(&[0.0; 5], &[0.0; 5], &[0.0; 5]);
    inp.view.frames = true;
    inp.view.labels = true;
    let scene = build(&plain, &inp);
    assert!(scene.labels.iter().all(|l| !l.text.contains("world")));

    // {0} raised 0.3 m and turned 90° about the world's z.
    let base = glam::DAffine3::from_rotation_translation(
        DQuat::from_rotation_z(std::f64::consts::FRAC_PI_2),
        DVec3::new(0.0, 0.0, 0.3),
    );
    let arm = littlera().with_base(base).unwrap();
    let scene = build(&arm, &inp);
    let world = label(&scene, "{world}");
    assert_eq!(world.kind, LabelKind::Frame);
    assert!(near(world.anchor, DVec3::ZERO, 1e-12));
    let zero = scene
        .labels
        .iter()
        .find(|l| l.text.starts_with("{0}"))
        .expect("{0}'s label");
    assert!(near(zero.anchor, DVec3::new(0.0, 0.0, 0.3), 1e-12));
    // A triad more than without a base, the world's along its own axes.
    let plain_arrows = build(&plain, &inp).arrows.len();
    assert_eq!(scene.arrows.len(), plain_arrows + 3);
    assert!(scene.arrows.iter().any(|a| a.from == DVec3::ZERO
        && a.color == palette::x_axis()
        && a.vector.normalize() == DVec3::X));
    // {0}'s x axis is the world's y.
    assert!(scene
        .arrows
        .iter()
        .any(|a| near(a.from, DVec3::new(0.0, 0.0, 0.3), 1e-12)
            && a.color == palette::x_axis()
            && near(a.vector.normalize(), DVec3::Y, 1e-12)));
    // The line from the world's origin to {0}'s.
    assert!(scene
        .lines
        .iter()
        .any(|l| l.from == DVec3::ZERO && near(l.to, DVec3::new(0.0, 0.0, 0.3), 1e-12)));
}

#[test]
fn hidden_vectors_are_not_drawn() {
    // An exercise asks for 4f4: at step 7 (inward, link 4) its arrow and label go,
    // n4 and tau4 stay; at step 6 (inward, link 5) the faint 4f4 is not drawn either.
    let arm = littlera();
    let q = [0.3, 0.8, -0.6, 0.4, 0.2];
    let qd = [0.5, -0.4, 0.9, 0.3, -0.2];
    let mut inp = input(&q, &qd, &[0.0; 5]);
    inp.view.dynamics = true;
    inp.view.labels = true;
    inp.step = 7;
    let shown = build(&arm, &inp);
    inp.hidden = vec!["f:4".into()];
    let hidden = build(&arm, &inp);
    assert_eq!(hidden.arrows.len() + 1, shown.arrows.len());
    assert_eq!(hidden.arcs.len(), shown.arcs.len());
    let f4 = |s: &Scene| s.labels.iter().any(|l| l.text.starts_with("⁴f₄"));
    assert!(f4(&shown) && !f4(&hidden));
    assert!(hidden.labels.iter().any(|l| l.text.starts_with("⁴n₄")));
    // The legend still explains the colour (the reader sees what is missing).
    assert_eq!(hidden.legend.len(), shown.legend.len());
    inp.step = 8;
    let faint_hidden = build(&arm, &inp);
    inp.hidden.clear();
    let faint_shown = build(&arm, &inp);
    assert_eq!(faint_hidden.arrows.len() + 1, faint_shown.arrows.len());
}

#[test]
fn the_reference_arm_is_drawn_at_its_own_joint_values() {
    let arm = littlera();
    let z = [0.0; 5];
    let plain = build(&arm, &input(&z, &z, &z));
    let mut s = input(&z, &z, &z);
    // Joint 1 at 90 degrees: the reference's tool at (0, 290, 70) mm, the arm's at (290, 0, 70).
    s.reference = vec![std::f64::consts::FRAC_PI_2, 0.0, 0.0, 0.0, 0.0];
    let scene = build(&arm, &s);
    let color = palette::reference();
    let links: Vec<_> = scene.segments.iter().filter(|g| g.color == color).collect();
    // The same 360 mm of links as the arm, turned about z0.
    let total: f64 = links.iter().map(|g| (g.to - g.from).length()).sum();
    assert!((total / MM - 360.0).abs() < 1e-9, "{total}");
    let tool = scene
        .markers
        .iter()
        .find(|m| m.colors[0] == color)
        .expect("a marker at the reference's tool");
    assert!(
        near(tool.center / MM, DVec3::new(0.0, 290.0, 70.0), 1e-9),
        "{}",
        tool.center
    );
    // The arm itself is unchanged: everything else is as without a reference.
    assert_eq!(scene.segments.len(), plain.segments.len() + links.len());
    assert_eq!(scene.markers.len(), plain.markers.len() + 1);
    assert_eq!(&scene.segments[..plain.segments.len()], &plain.segments[..]);
}

#[test]
fn a_reference_of_the_wrong_length_is_dropped_by_fit() {
    let arm = littlera();
    let mut s = PageState::new("littlera", &arm);
    s.reference = vec![0.1, 0.2];
    let problems = s.fit(&arm);
    assert!(s.reference.is_empty());
    assert!(
        problems.iter().any(|p| p.starts_with("reference:")),
        "{problems:?}"
    );
    s.reference = vec![0.1, f64::NAN, 0.0, 0.0, 0.0];
    s.fit(&arm);
    assert!(s.reference.is_empty());
    s.reference = vec![0.1; 5];
    assert!(s.fit(&arm).is_empty());
    assert_eq!(s.reference, vec![0.1; 5]);
}

#[test]
fn the_wall_is_a_hatched_square_in_its_plane() {
    let arm = littlera();
    let z = [0.0; 5];
    let mut s = input(&z, &z, &z);
    let point = DVec3::new(0.25, 0.0, 0.07);
    let normal = DVec3::new(-2.0, 0.0, 0.0); // any length: drawn with the unit normal
    s.wall = vec![point.x, point.y, point.z, normal.x, normal.y, normal.z];
    assert!(s.fit(&arm).is_empty());
    let scene = build(&arm, &s);
    let lines: Vec<_> = scene
        .lines
        .iter()
        .filter(|l| l.color == palette::wall())
        .collect();
    // 7 lines each way, and the normal.
    assert_eq!(lines.len(), 15);
    let half = 0.25 * parts::Sizes::of(&arm).arm;
    for l in &lines[..14] {
        for p in [l.from, l.to] {
            assert!((p.x - point.x).abs() < 1e-12, "{p} off the plane x = 0.25");
            assert!(
                (p - point).abs().max_element() <= half + 1e-12,
                "{p} outside the square"
            );
        }
    }
    let out = lines[14].to - lines[14].from;
    assert!(out.normalize().abs_diff_eq(DVec3::NEG_X, 1e-12), "{out}");
    // A normal of zero length is no wall.
    s.wall[3..].copy_from_slice(&[0.0, 0.0, 0.0]);
    assert!(s.fit(&arm).iter().any(|p| p.starts_with("wall:")));
    assert!(s.wall.is_empty());
}

#[test]
fn the_tip_wrench_is_drawn_at_the_tool_in_the_base_frame() {
    let arm = littlera();
    let z = [0.0; 5];
    let mut s = input(&z, &z, &z);
    let plain = build(&arm, &s);
    // 1.5 N along the tool's z, 0.2 N m about its x, at q = 0.
    s.tip = [0.0, 0.0, 1.5, 0.2, 0.0, 0.0];
    let scene = build(&arm, &s);
    let mut data = Data::new(&arm);
    crate::kinematics::forward_kinematics(&arm, &mut data, &z);
    let drawn: Vec<_> = scene
        .arrows
        .iter()
        .filter(|a| a.color == palette::wrench())
        .collect();
    assert_eq!(drawn.len(), 2);
    assert_eq!(scene.arrows.len(), plain.arrows.len() + 2);
    for (a, local, double) in [(drawn[0], DVec3::Z, false), (drawn[1], DVec3::X, true)] {
        assert!(near(a.from, data.tool.translation, 1e-12));
        let want = data.tool.matrix3 * local;
        assert!(
            a.vector.normalize().abs_diff_eq(want, 1e-12),
            "{} vs {want}",
            a.vector
        );
        assert_eq!(a.double_head, double);
    }
    label(&scene, "f_tool 1.5 N");
    label(&scene, "n_tool 0.2 N·m");
}
