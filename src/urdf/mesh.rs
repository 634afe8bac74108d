//! Mesh files as triangles the renderer can upload: STL (binary and ASCII) and
//! OBJ read into one indexed mesh, scaled, cut to a triangle budget
//! ([`super::decimate`]) and given normals.
//!
//! - **STL** is read here, not by the `stl_io` crate: that crate takes any file
//!   whose first bytes are `solid ` for ASCII, but binary STL files often begin so
//!   (SolidWorks writes `solid <part name>` into the 80-byte binary header), and it
//!   refuses an ASCII file that opens with a bare `solid`. A file is binary when
//!   its length is `84 + 50 n` for the `n` its header gives, as the format
//!   defines (or, the header's count being wrong, when it is not text and its
//!   body is whole 50-byte records); otherwise it is ASCII, whose `vertex x y z`
//!   lines are read three to a facet.
//! - **OBJ** is read by `tobj` (polygons fanned into triangles, negative indices,
//!   several objects); materials are not read (the URDF gives the colour).
//! - **Normals** are per vertex, shared only across edges where the surface bends
//!   by less than [`CREASE_ANGLE`]: CAD parts are boxes and cylinders, whose sharp
//!   edges would look soft with every normal shared, and whose curved faces would
//!   look faceted with none.

use glam::{DVec3, Vec3};

use super::decimate::decimate;
use super::indexed::groups;
pub use super::indexed::IndexedMesh;
use super::visuals::MeshFormat;

/// The most triangles a mesh gives by default: see [`MeshOptions::max_triangles`].
pub const DEFAULT_MAX_TRIANGLES: usize = 20_000;
/// The most triangles anyone may ask for.
pub const MAX_TRIANGLES: usize = 1_000_000;
/// The largest mesh file read: 10 million triangles (500 MB of binary STL).
pub const MAX_SOURCE_TRIANGLES: usize = 10_000_000;
/// Faces meeting at more than this angle (rad, 40 deg) keep separate normals.
pub const CREASE_ANGLE: f64 = 40.0 * std::f64::consts::PI / 180.0;

/// Triangles ready to draw: flat arrays, as the JavaScript API gives them.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Triangles {
    /// x, y, z per vertex, m.
    pub positions: Vec<f32>,
    /// Unit normal per vertex.
    pub normals: Vec<f32>,
    /// Three vertex indices per triangle, counter-clockwise seen from outside.
    pub indices: Vec<u32>,
    /// How many triangles the file had, before the budget.
    pub source_triangles: usize,
}

impl Triangles {
    /// Number of triangles.
    #[must_use]
    pub fn count(&self) -> usize {
        self.indices.len() / 3
    }
}

/// How to turn a file into [`Triangles`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MeshOptions {
    /// The file's format (`None`: found from its bytes).
    pub format: Option<MeshFormat>,
    /// Multiplies each coordinate (a URDF `<mesh scale>`: often 0.001 for mm).
    pub scale: DVec3,
    /// The most triangles to give: a larger mesh is simplified to this
    /// ([`super::decimate`]). 20,000 by default, so the seven or so meshes of an
    /// arm stay near 150,000 triangles however large the files (a 20 MB STL holds
    /// 400,000).
    pub max_triangles: usize,
}

impl Default for MeshOptions {
    fn default() -> Self {
        MeshOptions {
            format: None,
            scale: DVec3::ONE,
            max_triangles: DEFAULT_MAX_TRIANGLES,
        }
    }
}

/// Reads a mesh file and makes it drawable: scaled, cut to the budget, with
/// normals. An error names what is wrong with the file.
pub fn triangles(bytes: &[u8], options: &MeshOptions) -> Result<Triangles, String> {
    if options.max_triangles == 0 || options.max_triangles > MAX_TRIANGLES {
        return Err(format!(
            "maxTriangles: expected 1 to {MAX_TRIANGLES}, got {}",
            options.max_triangles
        ));
    }
    if options
        .scale
        .to_array()
        .iter()
        .any(|s| !s.is_finite() || *s == 0.0)
    {
        return Err("scale: each of the 3 factors must be a finite number other than 0".into());
    }
    let format = options.format.unwrap_or_else(|| sniff(bytes));
    let mut mesh = match format {
        MeshFormat::Stl => read_stl(bytes)?,
        MeshFormat::Obj => read_obj(bytes)?,
    };
    let source_triangles = mesh.triangles.len();
    let scale = options.scale.as_vec3();
    for p in &mut mesh.positions {
        *p *= scale;
    }
    // A mirroring scale (one or three factors negative) turns the triangles inside out.
    if scale.x * scale.y * scale.z < 0.0 {
        for t in &mut mesh.triangles {
            t.swap(1, 2);
        }
    }
    let mesh = decimate(&mesh, options.max_triangles);
    let mut out = with_normals(&mesh, CREASE_ANGLE);
    out.source_triangles = source_triangles;
    Ok(out)
}

/// STL when the bytes look like binary STL or start with `solid`, else OBJ.
#[must_use]
pub fn sniff(bytes: &[u8]) -> MeshFormat {
    let binary = binary_stl_count(bytes).or_else(|| miscounted_binary_stl(bytes));
    if binary.is_some() || bytes.trim_ascii_start().starts_with(b"solid") {
        MeshFormat::Stl
    } else {
        MeshFormat::Obj
    }
}

/// The triangle count of a binary STL file, if its length is the one the format
/// gives for that count (80-byte header, u32 count, 50 bytes per triangle).
fn binary_stl_count(bytes: &[u8]) -> Option<usize> {
    let count = u32::from_le_bytes(bytes.get(80..84)?.try_into().ok()?) as usize;
    (bytes.len() as u64 == 84 + 50 * count as u64).then_some(count)
}

/// The triangle count of a binary STL file whose header's count is wrong (some
/// exporters leave it 0): one that is not text (binary floats are not UTF-8)
/// and whose body is a whole number of 50-byte records.
fn miscounted_binary_stl(bytes: &[u8]) -> Option<usize> {
    let body = bytes.len().checked_sub(84)?;
    (body > 0 && body % 50 == 0 && std::str::from_utf8(bytes).is_err()).then_some(body / 50)
}

/// Triangles given corner by corner (STL repeats each vertex for every triangle
/// it is in) as an indexed mesh: corners at the same coordinates become one
/// vertex, so the mesh has shared edges for normals and simplification; a
/// triangle left with two corners the same (no area, no normal) is dropped.
fn welded(corners: &[[Vec3; 3]]) -> IndexedMesh {
    let points: Vec<Vec3> = corners.iter().flatten().copied().collect();
    // -0.0 and 0.0 are the same point.
    let keys: Vec<[u32; 3]> = points
        .iter()
        .map(|p| (*p + Vec3::ZERO).to_array().map(f32::to_bits))
        .collect();
    let (vertex, count) = groups(&keys);
    let mut positions = vec![Vec3::ZERO; count];
    for (p, &v) in points.iter().zip(&vertex) {
        positions[v as usize] = *p;
    }
    let triangles = vertex
        .chunks_exact(3)
        .map(|t| [t[0], t[1], t[2]])
        .filter(|t| t[0] != t[1] && t[1] != t[2] && t[0] != t[2])
        .collect();
    IndexedMesh {
        positions,
        triangles,
    }
}

/// Reads STL, binary or ASCII (see the module docs).
pub fn read_stl(bytes: &[u8]) -> Result<IndexedMesh, String> {
    if let Some(count) = binary_stl_count(bytes).or_else(|| miscounted_binary_stl(bytes)) {
        if count > MAX_SOURCE_TRIANGLES {
            return Err(format!(
                "binary STL of {count} triangles: the kit reads at most {MAX_SOURCE_TRIANGLES}"
            ));
        }
        let mut corners = Vec::with_capacity(count);
        for (k, record) in bytes[84..].chunks_exact(50).enumerate() {
            // Each record: normal (ignored: recomputed), three vertices, attribute.
            let f = |i: usize| f32::from_le_bytes(record[i..i + 4].try_into().expect("4 bytes"));
            let v = |i: usize| Vec3::new(f(i), f(i + 4), f(i + 8));
            let triangle = [v(12), v(24), v(36)];
            if triangle.iter().any(|c| !c.is_finite()) {
                return Err(format!(
                    "binary STL: triangle {k} has a coordinate that is not a finite number"
                ));
            }
            corners.push(triangle);
        }
        return Ok(welded(&corners));
    }
    let text = std::str::from_utf8(bytes).map_err(|_| {
        format!(
            "not an STL file: {} bytes, which is not 84 + 50 n for a binary STL's n triangles, and not text for an ASCII STL",
            bytes.len()
        )
    })?;
    if !text.trim_start().starts_with("solid") {
        return Err("not an STL file: an ASCII STL starts with \"solid\", and the length is not a binary STL's".into());
    }
    let mut triangles = Vec::with_capacity(text.len() / 200);
    let mut corners = Vec::with_capacity(3);
    for (number, line) in text.lines().enumerate() {
        let mut words = line.split_ascii_whitespace();
        match words.next() {
            Some("vertex") => {
                let mut xyz = [0.0f32; 3];
                for c in &mut xyz {
                    *c = words
                        .next()
                        .and_then(|w| w.parse().ok())
                        .filter(|x: &f32| x.is_finite())
                        .ok_or_else(|| {
                            format!("ASCII STL line {}: expected \"vertex x y z\" with 3 finite numbers", number + 1)
                        })?;
                }
                corners.push(Vec3::from_array(xyz));
                if corners.len() > 3 {
                    return Err(format!(
                        "ASCII STL line {}: a facet has more than 3 vertices",
                        number + 1
                    ));
                }
            }
            Some("endloop") | Some("endfacet") if !corners.is_empty() => {
                if corners.len() != 3 {
                    return Err(format!(
                        "ASCII STL line {}: a facet has {} vertices (3 expected)",
                        number + 1,
                        corners.len()
                    ));
                }
                triangles.push([corners[0], corners[1], corners[2]]);
                corners.clear();
                if triangles.len() > MAX_SOURCE_TRIANGLES {
                    return Err(format!(
                        "ASCII STL: more than {MAX_SOURCE_TRIANGLES} triangles"
                    ));
                }
            }
            _ => {}
        }
    }
    if !corners.is_empty() {
        return Err("ASCII STL: the file ends inside a facet".into());
    }
    Ok(welded(&triangles))
}

/// Reads Wavefront OBJ with `tobj`, every object into one mesh.
pub fn read_obj(bytes: &[u8]) -> Result<IndexedMesh, String> {
    let options = tobj::LoadOptions {
        triangulate: true,
        single_index: false,
        ignore_points: true,
        ignore_lines: true,
    };
    let mut reader = std::io::BufReader::new(bytes);
    // Materials are the URDF's business: an `mtllib` is not followed.
    let (models, _) = tobj::load_obj_buf(&mut reader, &options, |_| Ok(Default::default()))
        .map_err(|e| format!("not a readable OBJ file: {e}"))?;
    let mut mesh = IndexedMesh::default();
    for model in &models {
        let m = &model.mesh;
        let first = mesh.positions.len() as u32;
        let count = m.positions.len() / 3;
        mesh.positions.extend(
            m.positions
                .chunks_exact(3)
                .map(|p| Vec3::new(p[0], p[1], p[2])),
        );
        for t in m.indices.chunks_exact(3) {
            if t.iter().any(|&i| i as usize >= count) {
                return Err(format!(
                    "OBJ object {:?}: a face refers to a vertex it does not have",
                    model.name
                ));
            }
            if t[0] != t[1] && t[1] != t[2] && t[0] != t[2] {
                mesh.triangles
                    .push([first + t[0], first + t[1], first + t[2]]);
            }
        }
        if mesh.triangles.len() > MAX_SOURCE_TRIANGLES {
            return Err(format!("OBJ: more than {MAX_SOURCE_TRIANGLES} triangles"));
        }
    }
    if mesh.positions.iter().any(|p| !p.is_finite()) {
        return Err("OBJ: a vertex coordinate is not a finite number".into());
    }
    if mesh.triangles.is_empty() {
        return Err("OBJ: no faces".into());
    }
    Ok(mesh)
}

/// Flat arrays with per-vertex normals: a vertex is split where the faces around
/// it bend by more than `crease` (rad), and shared where they do not. Each normal
/// is the area-weighted mean of its faces' (Gouraud's, with area weights).
#[must_use]
pub fn with_normals(mesh: &IndexedMesh, crease: f64) -> Triangles {
    let cos_crease = crease.cos() as f32;
    let p = &mesh.positions;
    // Face normals, their length twice the area.
    let face: Vec<Vec3> = mesh
        .triangles
        .iter()
        .map(|&[a, b, c]| {
            let (a, b, c) = (p[a as usize], p[b as usize], p[c as usize]);
            (b - a).cross(c - a)
        })
        .collect();
    let unit: Vec<Vec3> = face.iter().map(|n| n.normalize_or_zero()).collect();
    // The faces around each vertex (compressed rows).
    let mut start = vec![0u32; p.len() + 1];
    for t in &mesh.triangles {
        for &v in t {
            start[v as usize + 1] += 1;
        }
    }
    for v in 0..p.len() {
        start[v + 1] += start[v];
    }
    let mut fill = start.clone();
    let mut around = vec![0u32; mesh.triangles.len() * 3];
    for (f, t) in mesh.triangles.iter().enumerate() {
        for &v in t {
            around[fill[v as usize] as usize] = f as u32;
            fill[v as usize] += 1;
        }
    }
    let mut out = Triangles {
        positions: Vec::with_capacity(p.len() * 3),
        normals: Vec::with_capacity(p.len() * 3),
        indices: Vec::with_capacity(mesh.triangles.len() * 3),
        source_triangles: mesh.triangles.len(),
    };
    // For each (vertex, face) corner, the output vertex it uses.
    let mut corner_vertex = vec![u32::MAX; mesh.triangles.len() * 3];
    for v in 0..p.len() {
        let faces = &around[start[v] as usize..start[v + 1] as usize];
        // Greedy groups: a face joins the first group whose first face it is
        // within the crease angle of.
        let mut groups: Vec<(u32, Vec3, u32)> = Vec::new(); // (seed face, normal sum, output index)
        for &f in faces {
            let n = unit[f as usize];
            let slot = groups
                .iter()
                .position(|&(seed, _, _)| unit[seed as usize].dot(n) >= cos_crease);
            let k = match slot {
                Some(k) => {
                    groups[k].1 += face[f as usize];
                    k
                }
                None => {
                    groups.push((f, face[f as usize], 0));
                    groups.len() - 1
                }
            };
            let corner = mesh.triangles[f as usize]
                .iter()
                .position(|&u| u as usize == v)
                .expect("the face has this vertex");
            corner_vertex[f as usize * 3 + corner] = k as u32;
        }
        // Emit one vertex per group; corners point at it.
        for g in &mut groups {
            g.2 = (out.positions.len() / 3) as u32;
            out.positions.extend(p[v].to_array());
            let n = g.1.normalize_or_zero();
            out.normals.extend(n.to_array());
        }
        for &f in faces {
            let corner = mesh.triangles[f as usize]
                .iter()
                .position(|&u| u as usize == v)
                .expect("the face has this vertex");
            let k = corner_vertex[f as usize * 3 + corner] as usize;
            corner_vertex[f as usize * 3 + corner] = groups[k].2;
        }
    }
    out.indices = corner_vertex;
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A unit cube's 12 triangles as binary STL, with a header that starts like
    /// an ASCII file (as SolidWorks writes them).
    fn cube_binary_stl() -> Vec<u8> {
        let mut bytes = b"solid cube exported as binary".to_vec();
        bytes.resize(80, b' ');
        let quads = [
            [[0., 0., 0.], [0., 1., 0.], [1., 1., 0.], [1., 0., 0.]],
            [[0., 0., 1.], [1., 0., 1.], [1., 1., 1.], [0., 1., 1.]],
            [[0., 0., 0.], [1., 0., 0.], [1., 0., 1.], [0., 0., 1.]],
            [[0., 1., 0.], [0., 1., 1.], [1., 1., 1.], [1., 1., 0.]],
            [[0., 0., 0.], [0., 0., 1.], [0., 1., 1.], [0., 1., 0.]],
            [[1., 0., 0.], [1., 1., 0.], [1., 1., 1.], [1., 0., 1.]],
        ];
        bytes.extend(12u32.to_le_bytes());
        for q in quads {
            for t in [[q[0], q[1], q[2]], [q[0], q[2], q[3]]] {
                bytes.extend([0u8; 12]);
                for c in t {
                    for x in c {
                        bytes.extend((x as f32).to_le_bytes());
                    }
                }
                bytes.extend([0u8; 2]);
            }
        }
        bytes
    }

    #[test]
    fn a_binary_stl_whose_header_says_solid_is_read_as_binary() {
        // Also when the header's count is 0, as some exporters leave it.
        let mut miscounted = cube_binary_stl();
        miscounted[..5].copy_from_slice(b"CAD  ");
        miscounted[80..84].copy_from_slice(&0u32.to_le_bytes());
        assert_eq!(read_stl(&miscounted).unwrap().triangles.len(), 12);
        assert_eq!(sniff(&miscounted), MeshFormat::Stl);
        let mesh = read_stl(&cube_binary_stl()).unwrap();
        assert_eq!((mesh.positions.len(), mesh.triangles.len()), (8, 12));
        // Every normal points out of the cube: sharp edges keep 3 normals a corner.
        let t = with_normals(&mesh, CREASE_ANGLE);
        assert_eq!((t.positions.len() / 3, t.count()), (24, 12));
        for (k, n) in t.normals.chunks(3).enumerate() {
            let p = Vec3::from_slice(&t.positions[3 * k..3 * k + 3]) - Vec3::splat(0.5);
            let n = Vec3::from_slice(n);
            assert!(
                (n.length() - 1.0).abs() < 1e-6 && n.dot(p) > 0.0,
                "{n} at {p}"
            );
        }
    }
}
