//! What the 3D view draws, as plain data: the arm, its D-H frames, the chosen
//! joint's D-H construction and the current Newton-Euler step's vectors.
//!
//! [`build`] turns a [`Model`] and the page's state ([`PageState`]: joint values,
//! the chosen joint and step, toggles, units, theme, the IK target, the motion's
//! tool path) into a [`Scene`]: segments, arrows, cylinders, markers, arcs, thin lines and
//! label anchors, all in the base frame, in metres. Nothing here touches a GPU:
//! [`mesh`] turns a scene into triangles and lines, [`camera`] holds the orbit
//! camera's maths, and the renderer (`crate::render`, in the browser) only uploads
//! and draws them. So what the view shows is tested natively, like the core.
//!
//! The pieces follow Craig's figures: links along the D-H segments (the `a`
//! segment along `x_{i-1}`, the `d` segment along `z_i`, figure 3.5), a triad at
//! every frame origin (x red, y green, z blue), and the Newton-Euler vectors where
//! they act (section 6.5).

pub mod camera;
mod dh;
pub mod mesh;
mod motion;
mod newton_euler;
mod parts;
pub mod visuals;

use glam::DVec3;

use crate::dynamics::Wrench;
use crate::model::Model;
use crate::page_state::{number, PageState, Theme};

pub use newton_euler::{step_link, step_quantities, steps_of};

/// A colour, linear RGB in 0..1 (the renderer writes it to an sRGB target).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rgb(pub [f32; 3]);

impl Rgb {
    /// A colour from its sRGB hex code, e.g. `0xd62728`.
    #[must_use]
    pub fn hex(code: u32) -> Self {
        // The sRGB transfer function, IEC 61966-2-1.
        let lin = |c: u32| {
            let c = c as f32 / 255.0;
            if c <= 0.04045 {
                c / 12.92
            } else {
                ((c + 0.055) / 1.055).powf(2.4)
            }
        };
        Rgb([
            lin((code >> 16) & 0xff),
            lin((code >> 8) & 0xff),
            lin(code & 0xff),
        ])
    }

    /// The colour as an sRGB hex string (`#d62728`), for the page's legend.
    #[must_use]
    pub fn css(self) -> String {
        let enc = |c: f32| {
            let c = c.clamp(0.0, 1.0);
            let s = if c <= 0.003_130_8 {
                c * 12.92
            } else {
                1.055 * c.powf(1.0 / 2.4) - 0.055
            };
            (s * 255.0).round() as u8
        };
        let [r, g, b] = self.0;
        format!("#{:02x}{:02x}{:02x}", enc(r), enc(g), enc(b))
    }

    /// This colour mixed towards `background`: `amount` 0 keeps it, 1 is the
    /// background (a negative amount moves away from it).
    #[must_use]
    pub fn faded_to(self, background: Rgb, amount: f32) -> Self {
        let bg = background.0;
        let [r, g, b] = self.0;
        Rgb([
            r + (bg[0] - r) * amount,
            g + (bg[1] - g) * amount,
            b + (bg[2] - b) * amount,
        ])
    }
}

/// The view's colours.
pub mod palette {
    use super::Rgb;

    /// The clear colour of the light theme (a light grey-blue; sRGB #f4f6fa).
    pub const BACKGROUND: Rgb = Rgb([0.905, 0.922, 0.955]);
    /// The clear colour of the dark theme (sRGB #1e222a).
    pub fn background_dark() -> Rgb {
        Rgb::hex(0x1e222a)
    }
    /// The clear colour of a theme (dark, or light).
    pub fn background(dark: bool) -> Rgb {
        if dark {
            background_dark()
        } else {
            BACKGROUND
        }
    }
    /// The IK target.
    pub fn target() -> Rgb {
        Rgb::hex(0xc2185b)
    }
    /// Frame x axes.
    pub fn x_axis() -> Rgb {
        Rgb::hex(0xd62728)
    }
    /// Frame y axes.
    pub fn y_axis() -> Rgb {
        Rgb::hex(0x2ca02c)
    }
    /// Frame z axes.
    pub fn z_axis() -> Rgb {
        Rgb::hex(0x1f5fd6)
    }
    /// Links.
    pub fn link() -> Rgb {
        Rgb::hex(0xb4bcc8)
    }
    /// Revolute joint axes.
    pub fn revolute() -> Rgb {
        Rgb::hex(0x7d8aa0)
    }
    /// Prismatic joint axes.
    pub fn prismatic() -> Rgb {
        Rgb::hex(0xe09a48)
    }
    /// The base.
    pub fn base() -> Rgb {
        Rgb::hex(0x9aa1ad)
    }
    /// Ground grid lines, on a light or a dark background.
    pub fn grid(dark: bool) -> Rgb {
        Rgb::hex(if dark { 0x3a414e } else { 0xc5cbd6 })
    }
    /// The chosen joint's D-H construction.
    pub fn dh() -> Rgb {
        Rgb::hex(0xe6a100)
    }
    /// The motion's tool path.
    pub fn path() -> Rgb {
        Rgb::hex(0x8e44ad)
    }
    /// The Control panel's reference arm (Okabe-Ito sky blue: apart from the
    /// links' grey and the path's purple for colour-blind readers too).
    pub fn reference() -> Rgb {
        Rgb::hex(0x56b4e9)
    }
    /// The tool's wrench on its environment (the statics' F in τ = Jᵀ F).
    pub fn wrench() -> Rgb {
        Rgb::hex(0xc2185b)
    }
    /// The Control panel's wall.
    pub fn wall() -> Rgb {
        Rgb::hex(0xa0662a)
    }
    /// Ghost lines (axes copied to where an angle is measured).
    pub fn ghost() -> Rgb {
        Rgb::hex(0x7f8794)
    }
}

/// A solid segment, drawn as a thin cylinder from `from` to `to`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Segment {
    /// Start point, m.
    pub from: DVec3,
    /// End point, m.
    pub to: DVec3,
    /// Radius, m.
    pub radius: f64,
    /// Colour.
    pub color: Rgb,
}

/// An arrow: a shaft and a cone, or two cones for an angular quantity (a moment,
/// an angular velocity), as Craig draws moments.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Arrow {
    /// Tail, m.
    pub from: DVec3,
    /// Tail to tip, m.
    pub vector: DVec3,
    /// Shaft radius, m (the head is 2.5 times wider).
    pub radius: f64,
    /// Two heads: an angular quantity.
    pub double_head: bool,
    /// Colour.
    pub color: Rgb,
}

/// How a joint axis is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AxisShape {
    /// A round cylinder: a revolute joint.
    Round,
    /// A square prism: a prismatic joint.
    Square,
}

/// A joint axis or the base: a solid along `axis`, centred on `center`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cylinder {
    /// Centre, m.
    pub center: DVec3,
    /// Unit axis.
    pub axis: DVec3,
    /// Length along the axis, m.
    pub length: f64,
    /// Radius (half the side for a square prism), m.
    pub radius: f64,
    /// Round or square.
    pub shape: AxisShape,
    /// Colour.
    pub color: Rgb,
}

/// A centre-of-mass marker: a sphere in two colours by octant (the usual symbol).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Marker {
    /// Centre, m.
    pub center: DVec3,
    /// Radius, m.
    pub radius: f64,
    /// The two colours.
    pub colors: [Rgb; 2],
}

/// A circular arc about `axis` through `center`, starting along `start`, turning
/// by `angle` (right-hand rule), drawn as a thin tube with an arrowhead at its end.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Arc {
    /// Centre, m.
    pub center: DVec3,
    /// Unit axis the arc turns about.
    pub axis: DVec3,
    /// Unit start direction, perpendicular to `axis`.
    pub start: DVec3,
    /// Signed angle, rad.
    pub angle: f64,
    /// Radius, m.
    pub radius: f64,
    /// Tube radius, m.
    pub thickness: f64,
    /// Colour.
    pub color: Rgb,
}

/// A one-pixel line (the grid, ghost axes).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Line {
    /// Start point, m.
    pub from: DVec3,
    /// End point, m.
    pub to: DVec3,
    /// Colour.
    pub color: Rgb,
}

/// What a label names; the page styles each kind.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LabelKind {
    /// A frame, `{2}`.
    Frame,
    /// A D-H parameter of the chosen joint, `a₁ = 20 mm`.
    Dh,
    /// A Newton-Euler vector, `²F₂ 1.2 N`.
    Vector,
    /// A centre of mass, `C₂`.
    Com,
    /// The inverse-kinematics target.
    Target,
}

impl LabelKind {
    /// `"frame"`, `"dh"`, `"vector"`, `"com"` or `"target"`.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            LabelKind::Frame => "frame",
            LabelKind::Dh => "dh",
            LabelKind::Vector => "vector",
            LabelKind::Com => "com",
            LabelKind::Target => "target",
        }
    }
}

/// A text placed over the view at a 3D point (the page projects it to pixels).
#[derive(Clone, Debug, PartialEq)]
pub struct Label {
    /// The point, m.
    pub anchor: DVec3,
    /// The text, plain Unicode (`{tool}`, `θ₂ = 30°`).
    pub text: String,
    /// What it names.
    pub kind: LabelKind,
    /// Its colour (the colour of what it names).
    pub color: Rgb,
}

/// One entry of the Newton-Euler legend: a quantity's colour and arrow scale.
#[derive(Clone, Debug, PartialEq)]
pub struct LegendEntry {
    /// The API's name of the quantity (`omega`, `F`, `tau`).
    pub quantity: &'static str,
    /// Its symbol for link i (`ω`, `F`, `τ`).
    pub symbol: &'static str,
    /// Its SI unit.
    pub unit: &'static str,
    /// Its colour.
    pub color: Rgb,
    /// Arrow length per unit of the quantity, m (0 when nothing is drawn).
    pub metres_per_unit: f64,
    /// Whether it is drawn at the current step.
    pub shown: bool,
}

/// Everything the view draws, in the base frame, in metres.
#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    /// Links and D-H segments.
    pub segments: Vec<Segment>,
    /// Frame axes and Newton-Euler vectors.
    pub arrows: Vec<Arrow>,
    /// Joint axes and the base.
    pub cylinders: Vec<Cylinder>,
    /// Centres of mass.
    pub markers: Vec<Marker>,
    /// Angles of the D-H construction, joint torques.
    pub arcs: Vec<Arc>,
    /// Grid and ghost lines.
    pub lines: Vec<Line>,
    /// Labels.
    pub labels: Vec<Label>,
    /// The Newton-Euler legend (empty without a step).
    pub legend: Vec<LegendEntry>,
    /// A sphere around the arm (not the grid), to frame the camera: centre.
    pub center: DVec3,
    /// ... and radius, m.
    pub radius: f64,
    /// The world's up direction (against gravity).
    pub up: DVec3,
    /// The grid's spacing, m (0 without a grid).
    pub grid_spacing: f64,
    /// The clear colour (the theme's).
    pub background: Rgb,
    /// Whether the theme is dark.
    pub dark: bool,
    /// `^WT_i` of the model's frames 1..n as drawn, where an imported arm's
    /// meshes are placed ([`visuals::place`]).
    pub frames: Vec<glam::DAffine3>,
}

impl Default for Scene {
    fn default() -> Self {
        Scene {
            segments: Vec::new(),
            arrows: Vec::new(),
            cylinders: Vec::new(),
            markers: Vec::new(),
            arcs: Vec::new(),
            lines: Vec::new(),
            labels: Vec::new(),
            legend: Vec::new(),
            center: DVec3::ZERO,
            radius: 0.0,
            up: DVec3::Z,
            grid_spacing: 0.0,
            background: palette::BACKGROUND,
            dark: false,
            frames: Vec::new(),
        }
    }
}

/// The scene for `model` in `state`. The theme `auto` draws as `light` (the
/// page resolves it to the one around it before it shows the state).
///
/// Bad input (a joint vector of the wrong length, a non-finite value) gives the
/// scene of the nearest good state: missing values count as 0, non-finite ones as
/// 0, so the view never breaks while a field is half typed.
#[must_use]
pub fn build(model: &Model, state: &PageState) -> Scene {
    let n = model.dof();
    let clean = |v: &[f64]| -> Vec<f64> {
        (0..n)
            .map(|i| v.get(i).copied().filter(|x| x.is_finite()).unwrap_or(0.0))
            .collect()
    };
    let (q, qd, qdd) = (clean(&state.q), clean(&state.qd), clean(&state.qdd));
    let finite = |v: DVec3| if v.is_finite() { v } else { DVec3::ZERO };
    let t = state.tip;
    let tip = Wrench {
        force: finite(DVec3::new(t[0], t[1], t[2])),
        moment: finite(DVec3::new(t[3], t[4], t[5])),
    };
    let mut data = crate::Data::new(model);
    crate::kinematics::forward_kinematics(model, &mut data, &q);

    let sizes = parts::Sizes::of(model);
    let dark = state.theme == Theme::Dark;
    let mut scene = Scene {
        up: parts::up_of(model),
        background: palette::background(dark),
        dark,
        ..Scene::default()
    };
    parts::arm(model, &data, &sizes, state, &mut scene);
    if state.view.dh && (1..=n).contains(&state.joint) {
        dh::construction(model, &data, &sizes, state, &mut scene);
    }
    if (1..=2 * n).contains(&state.step) {
        newton_euler::step(
            model,
            &q,
            &qd,
            &qdd,
            tip,
            state.step - 1,
            &sizes,
            state,
            &mut scene,
        );
    }
    if let Some(goal) = &state.target {
        parts::target(goal, &sizes, &mut scene);
    }
    if let Some(m) = &state.motion {
        motion::path(m, &sizes, &mut scene);
    }
    if state.reference.len() == n {
        parts::reference_arm(model, &clean(&state.reference), &sizes, &mut scene);
    }
    if tip.force.length() > 1e-9 || tip.moment.length() > 1e-9 {
        parts::tip_wrench(&data, &tip, &sizes, &mut scene);
    }
    if let [x, y, z, nx, ny, nz] = state.wall[..] {
        parts::wall(
            DVec3::new(x, y, z),
            DVec3::new(nx, ny, nz),
            &sizes,
            &mut scene,
        );
    }
    if !state.view.labels {
        scene.labels.clear();
    }
    parts::bounds(&data, &sizes, &mut scene);
    scene.frames = data.world;
    scene
}

#[cfg(test)]
mod tests;
