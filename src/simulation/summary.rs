//! A run summed up, per joint and over the whole run: what the Control panel's
//! table and status line show and lesson 5 quotes, computed once here so that
//! the page and the lesson cannot disagree.

use glam::DVec3;
use serde::Serialize;

use super::record::Simulation;

/// The largest |value| of a series: the value, its joint (0-based) and when.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct Peak {
    /// The largest |value| (0 for an empty run).
    pub value: f64,
    /// Its joint, 0-based (the first of equals).
    pub joint: usize,
    /// When, s (the first of equals).
    pub t: f64,
}

/// What a run comes to (SI: rad or m, N m or N, N).
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Summary {
    /// Per joint, the largest tracking error |q_r - q| over the samples.
    pub worst_error: Vec<f64>,
    /// The largest tracking error of every joint and sample: the status line's.
    pub worst: Peak,
    /// Per joint, the tracking error at the last sample, signed (q_r - q).
    pub final_error: Vec<f64>,
    /// Per joint, the largest |commanded torque|.
    pub worst_tau_commanded: Vec<f64>,
    /// Per joint, the largest |applied torque| (after the limits).
    pub worst_tau_applied: Vec<f64>,
    /// The largest contact force's magnitude, N, and when (t of the first sample
    /// if there is none).
    pub max_contact: f64,
    /// When the contact force is largest, s.
    pub max_contact_t: f64,
    /// Samples recorded.
    pub samples: usize,
    /// The last sample's time, s.
    pub t_end: f64,
}

impl Simulation {
    /// The run summed up (see [`Summary`]).
    #[must_use]
    pub fn summary(&self) -> Summary {
        let n = self.dof;
        let samples = self.len();
        let per_joint = |series: &[f64]| -> Vec<f64> {
            (0..n)
                .map(|i| {
                    (0..samples)
                        .map(|k| self.row(series, k)[i].abs())
                        .fold(0.0, f64::max)
                })
                .collect()
        };
        let mut worst = Peak::default();
        for k in 0..samples {
            for (i, e) in self.row(&self.error, k).iter().enumerate() {
                if e.abs() > worst.value {
                    worst = Peak {
                        value: e.abs(),
                        joint: i,
                        t: self.t[k],
                    };
                }
            }
        }
        let (mut max_contact, mut max_contact_t) = (0.0, self.t.first().copied().unwrap_or(0.0));
        for k in 0..samples {
            let f = DVec3::from_slice(&self.contact_force[3 * k..3 * k + 3]).length();
            if f > max_contact {
                (max_contact, max_contact_t) = (f, self.t[k]);
            }
        }
        Summary {
            worst_error: per_joint(&self.error),
            worst,
            final_error: if samples > 0 {
                self.row(&self.error, samples - 1).to_vec()
            } else {
                vec![0.0; n]
            },
            worst_tau_commanded: per_joint(&self.tau_commanded),
            worst_tau_applied: per_joint(&self.tau_applied),
            max_contact,
            max_contact_t,
            samples,
            t_end: self.t.last().copied().unwrap_or(0.0),
        }
    }
}
