//! Cutting a mesh to a triangle budget, so a 20 MB arm stays interactive.
//!
//! Vertex clustering with error quadrics (P. Lindstrom, "Out-of-core
//! simplification of large polygonal models", SIGGRAPH 2000): the mesh's box is
//! cut into a grid of cubic cells, the vertices in one cell become one, and the
//! triangles whose corners all fall in different cells are kept (each once).
//! Each cell's vertex is put where the planes of the triangles around it meet
//! best (Garland and Heckbert's quadric error), which keeps a CAD part's flat
//! faces flat and its edges sharp, as a cell's mean would not.
//!
//! The grid is the finest whose result fits the budget, found by halving the
//! interval of cells per side; the output never has more triangles than asked.
//! It runs in time linear in the triangles per grid tried (about a dozen).

use glam::{DMat3, DVec3, Vec3};

use super::indexed::{groups, IndexedMesh};

/// The finest grid tried: cells along the box's longest side.
const FINEST: u32 = 4096;

/// `mesh` with at most `max_triangles` triangles (itself if it has no more).
#[must_use]
pub fn decimate(mesh: &IndexedMesh, max_triangles: usize) -> IndexedMesh {
    if mesh.triangles.len() <= max_triangles || mesh.positions.is_empty() {
        return mesh.clone();
    }
    let (lo, hi) = bounds(&mesh.positions);
    let side = (hi - lo).max_element().max(f32::MIN_POSITIVE);
    let count = |cells: u32| clustered(mesh, lo, side, cells).1.len();
    // The largest grid in [1, FINEST] whose result fits (1 cell always does: 0).
    let (mut fits, mut too_fine) = (1, FINEST + 1);
    if count(FINEST) <= max_triangles {
        fits = FINEST;
    } else {
        while too_fine - fits > 1 {
            let mid = fits + (too_fine - fits) / 2;
            if count(mid) <= max_triangles {
                fits = mid;
            } else {
                too_fine = mid;
            }
        }
    }
    let (cluster_of, triangles, clusters) = clustered(mesh, lo, side, fits);
    let positions = representatives(mesh, &cluster_of, clusters, lo, side / fits as f32);
    IndexedMesh {
        positions,
        triangles,
    }
}

/// The box around the points.
fn bounds(points: &[Vec3]) -> (Vec3, Vec3) {
    points.iter().fold(
        (Vec3::splat(f32::INFINITY), Vec3::splat(f32::NEG_INFINITY)),
        |(lo, hi), p| (lo.min(*p), hi.max(*p)),
    )
}

/// Clusters the vertices on a grid of `cells` cells along the longest side:
/// each vertex's cluster, the triangles that survive (in cluster numbers, each
/// set of three corners once), and the number of clusters.
fn clustered(
    mesh: &IndexedMesh,
    lo: Vec3,
    side: f32,
    cells: u32,
) -> (Vec<u32>, Vec<[u32; 3]>, usize) {
    let size = side / cells as f32;
    let cells_of: Vec<[u32; 3]> = mesh
        .positions
        .iter()
        .map(|p| {
            let c = ((*p - lo) / size)
                .floor()
                .as_uvec3()
                .min(glam::UVec3::splat(cells - 1));
            c.to_array()
        })
        .collect();
    let (cluster_of, clusters) = groups(&cells_of);
    let kept: Vec<[u32; 3]> = mesh
        .triangles
        .iter()
        .map(|t| t.map(|v| cluster_of[v as usize]))
        .filter(|c| c[0] != c[1] && c[1] != c[2] && c[0] != c[2])
        .collect();
    // The same three clusters, either winding, make one triangle: the first kept.
    let sorted: Vec<[u32; 3]> = kept
        .iter()
        .map(|c| {
            let mut key = *c;
            key.sort_unstable();
            key
        })
        .collect();
    let (copy, distinct) = groups(&sorted);
    let mut seen = vec![false; distinct];
    let triangles = kept
        .into_iter()
        .zip(copy)
        .filter(|&(_, k)| !std::mem::replace(&mut seen[k as usize], true))
        .map(|(c, _)| c)
        .collect();
    (cluster_of, triangles, clusters)
}

/// Each cluster's point: the minimiser of the summed squared distances to the
/// planes of the triangles around its vertices (area-weighted), pulled a little
/// towards the vertices' mean so a flat or straight cluster has one answer, and
/// kept inside its cell's neighbourhood.
fn representatives(
    mesh: &IndexedMesh,
    cluster_of: &[u32],
    clusters: usize,
    lo: Vec3,
    cell: f32,
) -> Vec<Vec3> {
    // Per cluster: A = sum w n n^T, b = sum w (n . p0) n, the vertices' sum and count.
    let mut a = vec![DMat3::ZERO; clusters];
    let mut b = vec![DVec3::ZERO; clusters];
    let mut sum = vec![DVec3::ZERO; clusters];
    let mut count = vec![0u32; clusters];
    for (v, p) in mesh.positions.iter().enumerate() {
        let c = cluster_of[v] as usize;
        sum[c] += p.as_dvec3();
        count[c] += 1;
    }
    for t in &mesh.triangles {
        let [p0, p1, p2] = t.map(|v| mesh.positions[v as usize].as_dvec3());
        let normal = (p1 - p0).cross(p2 - p0);
        let area2 = normal.length();
        if area2 == 0.0 {
            continue;
        }
        let n = normal / area2;
        let outer = DMat3::from_cols(n * n.x, n * n.y, n * n.z) * area2;
        let offset = n * (n.dot(p0) * area2);
        for v in t {
            let c = cluster_of[*v as usize] as usize;
            a[c] += outer;
            b[c] += offset;
        }
    }
    (0..clusters)
        .map(|c| {
            let mean = sum[c] / f64::from(count[c].max(1));
            let trace = a[c].x_axis.x + a[c].y_axis.y + a[c].z_axis.z;
            if trace <= 0.0 {
                return mean.as_vec3();
            }
            // (A + l E) p = b + l mean: Tikhonov regularisation towards the mean.
            let l = 1e-3 * trace;
            let m = a[c] + DMat3::from_diagonal(DVec3::splat(l));
            let p = m.inverse() * (b[c] + mean * l);
            // Inside the cell, give or take half a cell (a spike otherwise).
            let corner = lo.as_dvec3()
                + ((mean - lo.as_dvec3()) / f64::from(cell)).floor() * f64::from(cell);
            let margin = 0.5 * f64::from(cell);
            let clamped = p.clamp(corner - margin, corner + f64::from(cell) + margin);
            if clamped.is_finite() { clamped } else { mean }.as_vec3()
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A flat square grid of `k` x `k` quads (2 k^2 triangles) in the plane z = 0.
    fn plate(k: u32) -> IndexedMesh {
        let mut mesh = IndexedMesh::default();
        for j in 0..=k {
            for i in 0..=k {
                mesh.positions
                    .push(Vec3::new(i as f32 / k as f32, j as f32 / k as f32, 0.0));
            }
        }
        let at = |i: u32, j: u32| j * (k + 1) + i;
        for j in 0..k {
            for i in 0..k {
                mesh.triangles
                    .push([at(i, j), at(i + 1, j), at(i + 1, j + 1)]);
                mesh.triangles
                    .push([at(i, j), at(i + 1, j + 1), at(i, j + 1)]);
            }
        }
        mesh
    }

    #[test]
    fn a_plate_is_cut_to_the_budget_and_stays_flat() {
        let mesh = plate(100); // 20,000 triangles
        let small = decimate(&mesh, 500);
        assert!(
            small.triangles.len() <= 500 && small.triangles.len() > 250,
            "{}",
            small.triangles.len()
        );
        assert!(small.positions.iter().all(|p| p.z.abs() < 1e-6));
        // Under the budget: unchanged.
        assert_eq!(decimate(&mesh, 20_000), mesh);
    }
}
