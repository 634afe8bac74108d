//! One view: what it shows (the model and the page's state, turned into a [`Scene`]), from
//! where (the [`Camera`]), and the GPU buffers of its mesh. A view draws into any
//! [`Target`], so several views can share one device (issue 6's widgets).

use crate::model::Model;
use crate::page_state::MeshView;
use crate::page_state::PageState;
use crate::scene::camera::Camera;
use crate::scene::mesh::Mesh;
use crate::scene::visuals::{self, ArmMesh};
use crate::scene::{self, Scene};

use super::gpu::{Gpu, GLOBALS_SIZE};
use super::target::Target;

/// A vertex buffer that grows as needed.
struct Buffer {
    buffer: Option<wgpu::Buffer>,
    count: u32,
}

impl Buffer {
    fn upload(&mut self, gpu: &Gpu, bytes: &[u8], count: usize) {
        let needed = (bytes.len() as u64).max(4);
        let small = self.buffer.as_ref().is_none_or(|b| b.size() < needed);
        if small {
            self.buffer = Some(gpu.device.create_buffer(&wgpu::BufferDescriptor {
                label: Some("vertices"),
                size: needed.next_power_of_two(),
                usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            }));
        }
        if let Some(b) = &self.buffer {
            if !bytes.is_empty() {
                gpu.queue.write_buffer(b, 0, bytes);
            }
        }
        self.count = count as u32;
    }
}

/// A view: model, state, camera, scene and buffers.
pub struct View {
    pub model: Model,
    pub state: PageState,
    pub camera: Camera,
    pub scene: Scene,
    /// The scene must be built again (the state changed).
    scene_stale: bool,
    /// The buffers must be filled again (the scene was rebuilt).
    mesh_stale: bool,
    /// Something changed since the last frame.
    pub needs_frame: bool,
    triangles: Buffer,
    lines: Buffer,
    /// An imported arm's meshes (`Viewer.setMeshes`), placed on the arm in
    /// `placed`: opaque in `triangles` for the meshes alone, translucent here over
    /// the skeleton for both.
    pub meshes: Vec<ArmMesh>,
    ghosts: Buffer,
    globals: wgpu::Buffer,
    group: wgpu::BindGroup,
    bytes: Vec<u8>,
}

impl View {
    /// A view of `model` for `gpu`, framed on the arm.
    pub fn new(gpu: &Gpu, model: Model, width: f64, height: f64) -> Self {
        let (globals, group) = gpu.globals();
        let mut view = View {
            state: PageState::new(&model.name, &model),
            model,
            camera: Camera {
                width,
                height,
                ..Camera::default()
            },
            scene: Scene::default(),
            scene_stale: true,
            mesh_stale: true,
            needs_frame: true,
            triangles: Buffer {
                buffer: None,
                count: 0,
            },
            lines: Buffer {
                buffer: None,
                count: 0,
            },
            meshes: Vec::new(),
            ghosts: Buffer {
                buffer: None,
                count: 0,
            },
            globals,
            group,
            bytes: Vec::new(),
        };
        view.rebuild();
        view.frame_all();
        view
    }

    /// Marks the state changed: the scene is built again before the next frame.
    pub fn state_changed(&mut self) {
        self.scene_stale = true;
        self.needs_frame = true;
    }

    /// The scene, built again if the state changed.
    pub fn rebuild(&mut self) -> &Scene {
        if self.scene_stale {
            self.scene = scene::build(&self.model, &self.state_drawn());
            self.camera.up = self.scene.up;
            self.scene_stale = false;
            self.mesh_stale = true;
            self.needs_frame = true;
        }
        &self.scene
    }

    /// The state as drawn: the skeleton alone when there are no meshes to show.
    fn state_drawn(&self) -> std::borrow::Cow<'_, PageState> {
        if self.meshes.is_empty() && self.state.meshes != MeshView::Skeleton {
            let mut s = self.state.clone();
            s.meshes = MeshView::Skeleton;
            std::borrow::Cow::Owned(s)
        } else {
            std::borrow::Cow::Borrowed(&self.state)
        }
    }

    /// Points the camera at the whole arm.
    pub fn frame_all(&mut self) {
        self.rebuild();
        self.camera.frame(self.scene.center, self.scene.radius);
        self.needs_frame = true;
    }

    /// Draws into `target`; `false` if the frame was skipped (no texture now).
    pub fn draw(&mut self, gpu: &Gpu, target: &mut Target) -> bool {
        self.rebuild();
        if self.mesh_stale {
            self.mesh_stale = false;
            let mut mesh = Mesh::of(&self.scene);
            let mut ghosts = Mesh::default();
            match self.state.meshes {
                MeshView::Meshes => {
                    visuals::place(&self.meshes, &self.scene.frames, &mut mesh.triangles)
                }
                MeshView::Both => {
                    visuals::place(&self.meshes, &self.scene.frames, &mut ghosts.triangles)
                }
                MeshView::Skeleton => {}
            }
            self.bytes.clear();
            mesh.triangle_bytes(&mut self.bytes);
            self.triangles
                .upload(gpu, &self.bytes, mesh.triangles.len());
            self.bytes.clear();
            ghosts.triangle_bytes(&mut self.bytes);
            self.ghosts.upload(gpu, &self.bytes, ghosts.triangles.len());
            self.bytes.clear();
            mesh.line_bytes(&mut self.bytes);
            self.lines.upload(gpu, &self.bytes, mesh.lines.len());
        }
        gpu.queue
            .write_buffer(&self.globals, 0, &globals_bytes(&self.camera, gpu.encodes));

        let Some(frame) = target.frame(gpu) else {
            return false;
        };
        let (color, resolve, depth) = target.views(gpu, &frame);
        let mut encoder = gpu
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("frame"),
            });
        {
            // The clear colour is written as is: encoded by hand where the GPU does not.
            let [r, g, b] = self.scene.background.0.map(|c| {
                if gpu.encodes {
                    f64::from(srgb_encode(c))
                } else {
                    f64::from(c)
                }
            });
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("view"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view: &color,
                    depth_slice: None,
                    resolve_target: resolve.as_ref(),
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(wgpu::Color { r, g, b, a: 1.0 }),
                        store: wgpu::StoreOp::Store,
                    },
                })],
                depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                    view: depth,
                    depth_ops: Some(wgpu::Operations {
                        load: wgpu::LoadOp::Clear(1.0),
                        store: wgpu::StoreOp::Discard,
                    }),
                    stencil_ops: None,
                }),
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            pass.set_bind_group(0, &self.group, &[]);
            // The translucent meshes last, over what is drawn (they write no depth).
            for (pipeline, buffer) in [
                (&gpu.lines, &self.lines),
                (&gpu.lit, &self.triangles),
                (&gpu.ghost, &self.ghosts),
            ] {
                if let (Some(b), n) = (&buffer.buffer, buffer.count) {
                    if n > 0 {
                        pass.set_pipeline(pipeline);
                        pass.set_vertex_buffer(0, b.slice(..));
                        pass.draw(0..n, 0..1);
                    }
                }
            }
        }
        gpu.queue.submit([encoder.finish()]);
        gpu.queue.present(frame);
        self.needs_frame = false;
        true
    }
}

/// The shader's `Globals` for `camera`: view-projection, eye, up, whether to encode.
fn globals_bytes(camera: &Camera, encode: bool) -> [u8; GLOBALS_SIZE] {
    let mut out = [0u8; GLOBALS_SIZE];
    let m = camera.view_proj().as_mat4().to_cols_array();
    let eye = camera.eye().as_vec3();
    let up = camera.up.as_vec3();
    let flag = if encode { 1.0 } else { 0.0 };
    let values = m.iter().copied().chain([
        eye.x, eye.y, eye.z, 1.0, up.x, up.y, up.z, 0.0, flag, 0.0, 0.0, 0.0,
    ]);
    for (k, x) in values.enumerate() {
        out[4 * k..4 * k + 4].copy_from_slice(&x.to_le_bytes());
    }
    out
}

/// Linear to sRGB, IEC 61966-2-1 (the shader's `encode` does the same).
fn srgb_encode(c: f32) -> f32 {
    if c <= 0.003_130_8 {
        c * 12.92
    } else {
        1.055 * c.powf(1.0 / 2.4) - 0.055
    }
}
