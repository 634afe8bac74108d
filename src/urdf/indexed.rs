//! The indexed triangle mesh that the mesh readers make and the simplifier
//! ([`super::decimate`]) works on, and the grouping of equal keys both use (to
//! weld an STL's repeated corners, to merge a cluster's vertices).

use glam::Vec3;

/// An indexed triangle mesh: positions and counter-clockwise triangles.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct IndexedMesh {
    pub positions: Vec<Vec3>,
    pub triangles: Vec<[u32; 3]>,
}

/// Groups equal keys: each key's group (numbered from 0 in the keys' order) and
/// the number of groups. By sorting, not hashing: no hash table in the wasm, and
/// faster for the hundreds of thousands of keys of a large mesh.
pub(super) fn groups<K: Ord + Copy>(keys: &[K]) -> (Vec<u32>, usize) {
    let mut order: Vec<u32> = (0..keys.len() as u32).collect();
    order.sort_unstable_by_key(|&i| keys[i as usize]);
    let mut group = vec![0u32; keys.len()];
    let mut count = 0;
    for (k, &i) in order.iter().enumerate() {
        if k > 0 && keys[order[k - 1] as usize] != keys[i as usize] {
            count += 1;
        }
        group[i as usize] = count;
    }
    (
        group,
        if keys.is_empty() {
            0
        } else {
            count as usize + 1
        },
    )
}
