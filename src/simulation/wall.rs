//! A virtual wall: a plane the tool origin cannot pass without being pushed back.
//!
//! With `n` the wall's outward unit normal, the tool origin `p` is `delta =
//! (point - p) . n` behind the plane; in contact (`delta > 0`) the wall pushes it
//! out with `F = max(0, k delta + b deltadot) n`, `deltadot = -v . n` (a
//! spring-damper penalty contact, clamped so the wall never pulls, after Hunt &
//! Crossley 1975). The force acts on the arm through the Jacobian transpose,
//! `tau = J_v^T F` (Craig section 5.9), and is what a force sensor at the tool
//! would read. At rest the contact force is exactly `k delta`.
//!
//! The wall is frictionless: it pushes only along its normal.

use glam::DVec3;

/// A flat wall the tool can press on: the half-space behind the plane through
/// `point` with outward normal `normal`, pushing the tool origin back with a
/// spring and a damper (see the module docs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Wall {
    /// A point on the plane, base frame, m.
    pub point: DVec3,
    /// The plane's normal, pointing out of the wall into free space (any length
    /// but zero; it is normalised).
    pub normal: DVec3,
    /// N/m, > 0.
    pub stiffness: f64,
    /// N s/m, >= 0.
    pub damping: f64,
}

/// The wall's stiffness when a spec does not say, N/m.
pub const DEFAULT_WALL_STIFFNESS: f64 = 1e4;
/// The wall's damping when a spec does not say, N s/m.
pub const DEFAULT_WALL_DAMPING: f64 = 20.0;

impl Wall {
    /// A wall through `point` facing `normal` with the default stiffness and damping.
    #[must_use]
    pub fn new(point: DVec3, normal: DVec3) -> Self {
        Wall {
            point,
            normal,
            stiffness: DEFAULT_WALL_STIFFNESS,
            damping: DEFAULT_WALL_DAMPING,
        }
    }
}

/// The wall's push on the tool.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Contact {
    /// The force on the tool, base frame, N (zero out of contact).
    pub force: DVec3,
    /// How far the tool origin is behind the plane, m (<= 0: not touching).
    pub penetration: f64,
}

impl Contact {
    /// Whether the tool touches the wall.
    #[inline]
    #[must_use]
    pub fn touching(&self) -> bool {
        self.penetration > 0.0
    }
}

impl Wall {
    /// The outward unit normal.
    #[inline]
    #[must_use]
    pub fn unit_normal(&self) -> DVec3 {
        self.normal.normalize()
    }

    /// The contact at tool origin `p` moving at `v` (base frame).
    #[must_use]
    pub fn contact(&self, p: DVec3, v: DVec3) -> Contact {
        let n = self.unit_normal();
        let penetration = (self.point - p).dot(n);
        if penetration <= 0.0 {
            return Contact {
                force: DVec3::ZERO,
                penetration,
            };
        }
        let push = (self.stiffness * penetration - self.damping * v.dot(n)).max(0.0);
        Contact {
            force: push * n,
            penetration,
        }
    }
}
