//! Motion under control (Craig chapters 9-11): the arm simulated under a
//! controller, with friction, joint-limit stops, torque limits, a payload the
//! controller does not know of, and a wall to press on.
//!
//! - [`spec`]: what to simulate; [`reference`]: what the controller follows.
//! - [`control`]: PD, PD plus gravity, computed torque, impedance, hybrid
//!   position/force control.
//! - The plant's parts: [`friction`], [`stops`], [`wall`], [`payload`].
//! - [`integrator`]: RK4, semi-implicit Euler, adaptive Dormand-Prince.
//! - [`warnings`]: when a step is too coarse, and the energy balance.
//! - [`record`]: what a run gives back; [`simulate`] runs one.
//!
//! Set-up allocates (the plant's and controller's scratch space, the record's
//! rows); the steps do not.
//!
//! ```
//! use littlera::model::presets;
//! use littlera::simulation::{simulate, Controller, Gains, Reference, Spec};
//!
//! let arm = presets::littlera();
//! // Computed torque holding a set point, from the zero pose.
//! let mut spec = Spec::new(Controller::ComputedTorque(Gains::default()));
//! spec.from = Some(vec![0.0; 5]);
//! spec.reference = Reference::SetPoint(vec![0.3, 0.5, -0.4, 0.2, 0.0]);
//! spec.duration = Some(1.0);
//! let run = simulate(&arm, &spec).unwrap();
//! assert_eq!(run.len(), 1001); // 1 kHz samples, both ends
//! // Critically damped at 20 rad/s: after 1 s the error is all but gone.
//! assert!(run.max_error_from(run.len() - 1) < 1e-6);
//! assert!(run.warnings.is_empty());
//! ```

pub mod control;
pub mod friction;
pub mod integrator;
pub mod payload;
pub mod record;
pub mod reference;
mod run;
pub mod spec;
pub mod stops;
pub mod summary;
mod system;
pub mod wall;
pub mod warnings;

pub use control::{Controller, Gains, Hybrid, Impedance};
pub use record::{Event, EventKind, Simulation};
pub use reference::Reference;
pub use run::simulate;
pub use spec::{FrictionSpec, Integrator, Payload, Spec, StopsSpec};
pub use summary::{Peak, Summary};
pub use wall::Wall;
pub use warnings::{Warning, WarningKind};
