//! What the student switches in the view, kept in the page's state and its link:
//! which parts are drawn ([`Toggles`], the "view" toggles), the units lengths and
//! angles are shown in ([`Units`], with [`number`], how a label writes a number),
//! and how an imported arm's meshes are drawn ([`MeshView`]). The scene reads them;
//! they are defined here, with the state, so the state needs nothing of the scene.

/// Which parts of the view are on. The page's "view" toggles.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Toggles {
    /// A triad at every frame origin.
    pub frames: bool,
    /// Label anchors (frame names, D-H symbols, vector names).
    pub labels: bool,
    /// The chosen joint's D-H construction.
    pub dh: bool,
    /// Centre-of-mass markers.
    pub com: bool,
    /// The ground grid.
    pub grid: bool,
    /// The Newton-Euler step's vectors.
    pub dynamics: bool,
}

impl Default for Toggles {
    fn default() -> Self {
        Toggles {
            frames: true,
            labels: true,
            dh: true,
            com: true,
            grid: true,
            dynamics: true,
        }
    }
}

impl Toggles {
    /// The toggles' names, in the order of [`Toggles::bits`].
    pub const NAMES: [&'static str; 6] = ["frames", "labels", "dh", "com", "grid", "rne"];

    /// Everything off.
    pub const NONE: Toggles = Toggles {
        frames: false,
        labels: false,
        dh: false,
        com: false,
        grid: false,
        dynamics: false,
    };

    /// The toggles as a bit set, bit k for `NAMES[k]`.
    #[must_use]
    pub fn bits(self) -> u32 {
        [
            self.frames,
            self.labels,
            self.dh,
            self.com,
            self.grid,
            self.dynamics,
        ]
        .iter()
        .enumerate()
        .map(|(k, &on)| u32::from(on) << k)
        .sum()
    }

    /// The toggles of a bit set (see [`Toggles::bits`]).
    #[must_use]
    pub fn from_bits(bits: u32) -> Self {
        let on = |k: u32| bits & (1 << k) != 0;
        Toggles {
            frames: on(0),
            labels: on(1),
            dh: on(2),
            com: on(3),
            grid: on(4),
            dynamics: on(5),
        }
    }

    /// The names of the toggles that are on, in the order of [`Toggles::NAMES`].
    #[must_use]
    pub fn names(self) -> Vec<&'static str> {
        Self::NAMES
            .iter()
            .enumerate()
            .filter(|(k, _)| self.bits() & (1 << k) != 0)
            .map(|(_, n)| *n)
            .collect()
    }

    /// Turns the toggle called `name` (one of [`Toggles::NAMES`]) on or off;
    /// `false` for an unknown name.
    pub fn set(&mut self, name: &str, on: bool) -> bool {
        match Self::NAMES.iter().position(|&n| n == name) {
            Some(k) => {
                let bits = self.bits() & !(1 << k) | (u32::from(on) << k);
                *self = Self::from_bits(bits);
                true
            }
            None => false,
        }
    }
}

/// The toggles travel as the list of names that are on: `["frames", "labels"]`.
impl serde::Serialize for Toggles {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_seq(self.names())
    }
}

impl<'de> serde::Deserialize<'de> for Toggles {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let names = Vec::<String>::deserialize(d)?;
        let mut on = Toggles::NONE;
        for name in &names {
            if !on.set(name, true) {
                return Err(serde::de::Error::custom(format!(
                    "view: unknown toggle {name:?} (known: {})",
                    Toggles::NAMES.join(", ")
                )));
            }
        }
        Ok(on)
    }
}

/// How lengths and angles are shown.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
pub enum Units {
    /// Millimetres and degrees (the page's default), `"mm"`.
    #[default]
    #[serde(rename = "mm")]
    MmDeg,
    /// Metres and radians, `"si"`.
    #[serde(rename = "si")]
    Si,
}

impl Units {
    /// A length in metres as the label writes it: `20 mm` or `0.02 m`.
    #[must_use]
    pub fn length(self, metres: f64) -> String {
        match self {
            Units::MmDeg => format!("{} mm", number(metres * 1000.0, 1)),
            Units::Si => format!("{} m", number(metres, 4)),
        }
    }

    /// An angle in radians as the label writes it: `90°` or `1.5708 rad`.
    #[must_use]
    pub fn angle(self, radians: f64) -> String {
        match self {
            Units::MmDeg => format!("{}°", number(radians.to_degrees(), 1)),
            Units::Si => format!("{} rad", number(radians, 4)),
        }
    }
}

/// `x` with at most `decimals` decimals, trailing zeros removed, and no `-0`.
#[must_use]
pub fn number(x: f64, decimals: usize) -> String {
    let s = format!("{x:.decimals$}");
    let s = if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    };
    if s == "-0" {
        "0".into()
    } else {
        s.replace('-', "\u{2212}")
    }
}

/// How the view draws an arm that came with meshes.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum MeshView {
    /// The skeleton, with the meshes translucent over it.
    #[default]
    Both,
    /// The meshes alone (opaque), without the links and joint axes of the skeleton.
    Meshes,
    /// The D-H skeleton alone.
    Skeleton,
}

impl MeshView {
    /// The names, as a link and the widget's `meshes` attribute write them.
    pub const NAMES: [&'static str; 3] = ["both", "meshes", "skeleton"];

    /// The name (`"both"`).
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            MeshView::Both => "both",
            MeshView::Meshes => "meshes",
            MeshView::Skeleton => "skeleton",
        }
    }

    /// The view of a name, if it is one.
    #[must_use]
    pub fn named(name: &str) -> Option<Self> {
        match name {
            "both" => Some(MeshView::Both),
            "meshes" => Some(MeshView::Meshes),
            "skeleton" => Some(MeshView::Skeleton),
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_mesh_view_reads_back_from_its_name() {
        assert_eq!(MeshView::named("meshes"), Some(MeshView::Meshes));
        assert_eq!(MeshView::named("x"), None);
        assert!(MeshView::NAMES
            .iter()
            .all(|n| MeshView::named(n).unwrap().name() == *n));
    }
}
