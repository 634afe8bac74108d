//! An imported arm's own meshes (a URDF's `<visual>`s), placed on the arm as it
//! stands: each mesh's triangles, in its own frame, moved by the model frame it is
//! attached to (`^WT_k`, the world for frame 0) and its pose in that frame.
//!
//! The triangles are read and decimated elsewhere (`Robot.meshTriangles`, in the
//! lazily loaded package); the view only keeps them ([`ArmMesh`]) and places them
//! whenever the joint values change ([`place`]). The student chooses, with the
//! state's [`MeshView`], between the meshes, the D-H skeleton and both: with both,
//! the meshes are drawn translucent over the skeleton, so the frames show through.

use glam::{DAffine3, DVec3};

use super::mesh::Vertex;
use super::Rgb;

/// The most triangles the view keeps, over all of an arm's meshes: some 1.4
/// million vertices placed again at each change of the joint values (a few ms).
pub const MAX_TRIANGLES: usize = 400_000;

/// One mesh attached to the arm.
#[derive(Clone, Debug, PartialEq)]
pub struct ArmMesh {
    /// The model frame it moves with: 0 the world, k frame k (`fk(q).frames[k-1]`).
    pub frame: usize,
    /// Its pose in that frame.
    pub pose: DAffine3,
    /// Linear RGB.
    pub color: Rgb,
    /// Vertex positions in the mesh's frame, 3 numbers each, m.
    pub positions: Vec<f32>,
    /// A unit normal per vertex (3 numbers each).
    pub normals: Vec<f32>,
    /// Three vertex indices per triangle.
    pub indices: Vec<u32>,
}

impl ArmMesh {
    /// Checks the arrays agree: as many normals as positions, whole triangles,
    /// indices in range, finite numbers. `what` names the mesh in the message.
    pub fn check(&self, what: &str) -> Result<(), String> {
        let n = self.positions.len();
        if n % 3 != 0 {
            return Err(format!("{what}.positions: {n} numbers, not 3 per vertex"));
        }
        if self.normals.len() != n {
            return Err(format!(
                "{what}.normals: {} numbers for {} positions",
                self.normals.len(),
                n
            ));
        }
        if self.indices.len() % 3 != 0 {
            return Err(format!(
                "{what}.indices: {} entries, not 3 per triangle",
                self.indices.len()
            ));
        }
        let vertices = (n / 3) as u32;
        if let Some(i) = self.indices.iter().find(|&&i| i >= vertices) {
            return Err(format!(
                "{what}.indices: {i} but the mesh has {vertices} vertices"
            ));
        }
        if self
            .positions
            .iter()
            .chain(&self.normals)
            .any(|x| !x.is_finite())
        {
            return Err(format!("{what}: not finite numbers"));
        }
        Ok(())
    }

    /// Its triangle count.
    #[must_use]
    pub fn triangles(&self) -> usize {
        self.indices.len() / 3
    }
}

/// Appends the meshes' triangles, placed on the arm, to `out`: mesh k's at
/// `frames[k.frame - 1] * k.pose` (`frames`: `^WT_i` of the model's frames 1..n,
/// as forward kinematics gives them; frame 0 is the world). A mesh whose frame
/// the arm does not have is left out.
pub fn place(meshes: &[ArmMesh], frames: &[DAffine3], out: &mut Vec<Vertex>) {
    for m in meshes {
        let parent = match m.frame {
            0 => DAffine3::IDENTITY,
            k => match frames.get(k - 1) {
                Some(t) => *t,
                None => continue,
            },
        };
        let t = parent * m.pose;
        // A rigid pose: normals turn with the rotation (no inverse transpose needed).
        let vertex = |i: usize| {
            let p = DVec3::new(
                f64::from(m.positions[3 * i]),
                f64::from(m.positions[3 * i + 1]),
                f64::from(m.positions[3 * i + 2]),
            );
            let n = DVec3::new(
                f64::from(m.normals[3 * i]),
                f64::from(m.normals[3 * i + 1]),
                f64::from(m.normals[3 * i + 2]),
            );
            Vertex {
                position: t.transform_point3(p).as_vec3().to_array(),
                normal: t.transform_vector3(n).as_vec3().to_array(),
                color: m.color.0,
            }
        };
        out.reserve(m.indices.len());
        out.extend(m.indices.iter().map(|&i| vertex(i as usize)));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::page_state::MeshView;
    use glam::DQuat;

    fn triangle(frame: usize, pose: DAffine3) -> ArmMesh {
        ArmMesh {
            frame,
            pose,
            color: Rgb([0.5, 0.5, 0.5]),
            positions: vec![0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0],
            normals: vec![0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0],
            indices: vec![0, 1, 2],
        }
    }

    #[test]
    fn a_mesh_moves_with_its_frame_and_pose() {
        // Frame 1 turned 90° about z and moved 1 m along x; the mesh 0.5 m up in it.
        let frame = DAffine3::from_rotation_translation(
            DQuat::from_rotation_z(std::f64::consts::FRAC_PI_2),
            DVec3::X,
        );
        let pose = DAffine3::from_translation(DVec3::new(0.0, 0.0, 0.5));
        let mut out = Vec::new();
        place(&[triangle(1, pose)], &[frame], &mut out);
        assert_eq!(out.len(), 3);
        // The mesh's (1, 0, 0) lands at frame 1's (1, 0, 0.5): world (1, 1, 0.5).
        let p = out[1].position;
        assert!(
            (p[0] - 1.0).abs() < 1e-6 && (p[1] - 1.0).abs() < 1e-6 && (p[2] - 0.5).abs() < 1e-6
        );
        assert!((out[1].normal[2] - 1.0).abs() < 1e-6);
        // Frame 0 is the world; a frame the arm lacks is left out.
        let mut out = Vec::new();
        place(&[triangle(0, pose), triangle(2, pose)], &[frame], &mut out);
        assert_eq!(out.len(), 3);
        assert_eq!(out[1].position, [1.0, 0.0, 0.5]);
    }

    #[test]
    fn the_meshes_alone_leave_out_the_skeleton_but_not_the_frames() {
        let arm = crate::model::presets::littlera();
        let mut state = crate::page_state::PageState::new("littlera", &arm);
        state.joint = 0;
        state.step = 0;
        let both = super::super::build(&arm, &state);
        state.meshes = MeshView::Meshes;
        let alone = super::super::build(&arm, &state);
        // LittleRA: 5 joint axes and the pedestal, and its links, gone.
        assert_eq!(both.cylinders.len(), alone.cylinders.len() + 6);
        assert!(alone.segments.len() < both.segments.len());
        assert_eq!(
            alone.arrows.len(),
            both.arrows.len(),
            "the frames' triads stay"
        );
        assert_eq!(alone.frames.len(), 5);
        assert_eq!(alone.frames, both.frames);
    }

    #[test]
    fn bad_arrays_are_named() {
        let mut m = triangle(0, DAffine3::IDENTITY);
        assert!(m.check("meshes[0]").is_ok());
        m.indices = vec![0, 1, 3];
        assert_eq!(
            m.check("meshes[0]").unwrap_err(),
            "meshes[0].indices: 3 but the mesh has 3 vertices"
        );
        m.indices = vec![0, 1];
        assert!(m.check("m").unwrap_err().contains("not 3 per triangle"));
        m.indices = vec![0, 1, 2];
        m.normals.pop();
        assert!(m
            .check("m")
            .unwrap_err()
            .contains("8 numbers for 9 positions"));
        m.normals.push(f32::NAN);
        assert!(m.check("m").unwrap_err().contains("not finite"));
    }
}
