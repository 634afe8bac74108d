//! Small dense linear algebra on row-major slices (n <= 12), without allocation:
//! what the mass matrix, forward dynamics, inverse kinematics and Cartesian
//! trajectories need, and the eigenvalues of a symmetric 3x3 matrix (an
//! inertia's principal moments).

use glam::DMat3;

/// The most joints a model may have (`model::MAX_DOF` hands it on): every
/// fixed-size matrix and vector here is sized by it, so the hot paths need no heap.
pub const MAX_DOF: usize = 12;

/// Room for the largest square matrix the kit forms (a 12 x 12 mass matrix).
pub const MAX_SQUARE: usize = MAX_DOF * MAX_DOF;

/// The determinant of `m` (`n x n`, row-major), by LU decomposition with partial
/// pivoting (Golub & Van Loan, algorithm 3.4.1). `m` is overwritten.
pub fn determinant(m: &mut [f64], n: usize) -> f64 {
    let mut det = 1.0;
    for k in 0..n {
        let pivot = (k..n)
            .max_by(|&a, &b| m[a * n + k].abs().total_cmp(&m[b * n + k].abs()))
            .unwrap_or(k);
        if m[pivot * n + k] == 0.0 {
            return 0.0;
        }
        if pivot != k {
            for c in 0..n {
                m.swap(k * n + c, pivot * n + c);
            }
            det = -det;
        }
        let d = m[k * n + k];
        det *= d;
        for r in k + 1..n {
            let factor = m[r * n + k] / d;
            for c in k..n {
                m[r * n + c] -= factor * m[k * n + c];
            }
        }
    }
    det
}

/// Cholesky factor `L` (lower triangular, `A = L L^T`) of a symmetric positive
/// definite `a`, written into `l`. Returns `false` if `a` is not positive definite.
pub fn cholesky(a: &[f64], l: &mut [f64], n: usize) -> bool {
    for i in 0..n {
        for j in 0..=i {
            let mut s = a[i * n + j];
            for k in 0..j {
                s -= l[i * n + k] * l[j * n + k];
            }
            if i == j {
                if s <= 0.0 || !s.is_finite() {
                    return false;
                }
                l[i * n + i] = s.sqrt();
            } else {
                l[i * n + j] = s / l[j * n + j];
            }
        }
        for j in i + 1..n {
            l[i * n + j] = 0.0;
        }
    }
    true
}

/// Solves `L L^T x = b` in place (`b` becomes `x`), given the factor from [`cholesky`].
pub fn cholesky_solve(l: &[f64], b: &mut [f64], n: usize) {
    for i in 0..n {
        let mut s = b[i];
        for k in 0..i {
            s -= l[i * n + k] * b[k];
        }
        b[i] = s / l[i * n + i];
    }
    for i in (0..n).rev() {
        let mut s = b[i];
        for k in i + 1..n {
            s -= l[k * n + i] * b[k];
        }
        b[i] = s / l[i * n + i];
    }
}

/// The eigenvalues and eigenvectors of a symmetric `n x n` matrix `a` (row-major,
/// `n <= MAX_DOF`), by the cyclic Jacobi method (Golub & Van Loan, *Matrix
/// Computations*, algorithm 8.5.3): plane rotations zero the off-diagonal entries
/// one by one until they vanish. `a` is overwritten; the eigenvalues are written
/// into `values` in descending order and the unit eigenvectors into the columns of
/// `vectors` (row-major `n x n`), in the same order.
pub fn symmetric_eigen(a: &mut [f64], n: usize, values: &mut [f64], vectors: &mut [f64]) {
    let mut v = [0.0; MAX_SQUARE];
    for i in 0..n {
        v[i * n + i] = 1.0;
    }
    let norm: f64 = a[..n * n].iter().map(|x| x * x).sum();
    for _sweep in 0..50 {
        let mut off = 0.0;
        for p in 0..n {
            for q in p + 1..n {
                off += 2.0 * a[p * n + q] * a[p * n + q];
            }
        }
        // Converged when the off-diagonal part is below rounding: Golub & Van
        // Loan's stopping rule, off(A) <= tol ||A||_F (both squared here).
        if off <= 1e-30 * norm {
            break;
        }
        for p in 0..n {
            for q in p + 1..n {
                let apq = a[p * n + q];
                if apq.abs() <= 1e-18 * (a[p * n + p] * a[q * n + q]).abs().sqrt() {
                    continue;
                }
                // The rotation that zeroes a_pq: tan of its angle t, the smaller root
                // of t^2 + 2 theta t - 1 = 0 (Golub & Van Loan, algorithm 8.5.1).
                let theta = (a[q * n + q] - a[p * n + p]) / (2.0 * apq);
                let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
                let t = if theta == 0.0 { 1.0 } else { t };
                let c = 1.0 / (t * t + 1.0).sqrt();
                let s = t * c;
                for k in 0..n {
                    // A J: columns p and q.
                    let (akp, akq) = (a[k * n + p], a[k * n + q]);
                    a[k * n + p] = c * akp - s * akq;
                    a[k * n + q] = s * akp + c * akq;
                }
                for k in 0..n {
                    // J^T A: rows p and q.
                    let (apk, aqk) = (a[p * n + k], a[q * n + k]);
                    a[p * n + k] = c * apk - s * aqk;
                    a[q * n + k] = s * apk + c * aqk;
                }
                for k in 0..n {
                    let (vkp, vkq) = (v[k * n + p], v[k * n + q]);
                    v[k * n + p] = c * vkp - s * vkq;
                    v[k * n + q] = s * vkp + c * vkq;
                }
            }
        }
    }
    // Sort descending.
    let mut order = [0usize; MAX_DOF];
    for (i, o) in order.iter_mut().enumerate().take(n) {
        *o = i;
    }
    order[..n].sort_by(|&i, &j| a[j * n + j].total_cmp(&a[i * n + i]));
    for (k, &i) in order[..n].iter().enumerate() {
        values[k] = a[i * n + i];
        for r in 0..n {
            vectors[r * n + k] = v[r * n + i];
        }
    }
}

/// The smaller Gram matrix of `a` (`m x n`, row-major): `A A^T` (`m x m`) if
/// `m <= n`, else `A^T A` (`n x n`), into `g`; returns its size. Its eigenvalues
/// are the squares of `a`'s singular values.
pub fn gram(a: &[f64], m: usize, n: usize, g: &mut [f64]) -> usize {
    let size = m.min(n);
    for r in 0..size {
        for c in 0..=r {
            let x: f64 = if m <= n {
                (0..n).map(|k| a[r * n + k] * a[c * n + k]).sum()
            } else {
                (0..m).map(|k| a[k * n + r] * a[k * n + c]).sum()
            };
            g[r * size + c] = x;
            g[c * size + r] = x;
        }
    }
    size
}

/// Singular values below this fraction of the largest count as zero in
/// [`pseudo_inverse`].
pub const RANK_TOLERANCE: f64 = 1e-6;

/// The Moore-Penrose pseudo-inverse `A^+` (`n x m`, row-major, into `out`) of `A`
/// (`m x n`, row-major, `m, n <= MAX_DOF`), from the eigen-decomposition of the
/// smaller Gram matrix: `A^+ = A^T (A A^T)^+` when `m <= n`, `(A^T A)^+ A^T`
/// otherwise, singular values below [`RANK_TOLERANCE`] of the largest, or of
/// `scale` if that is larger, taken as zero (Golub & Van Loan 5.5.2). `scale` is
/// for a matrix that may be all rounding, such as a product with a projector
/// onto nothing: it gives the size its entries would have if they were not. For
/// a rank-deficient `A` this is the least-squares solution of least norm; for a
/// full-rank one, the usual inverse formulas. Returns the rank.
pub fn pseudo_inverse(a: &[f64], m: usize, n: usize, scale: f64, out: &mut [f64]) -> usize {
    let mut g = [0.0; MAX_SQUARE];
    let size = gram(a, m, n, &mut g);
    let mut gp = [0.0; MAX_SQUARE];
    let trace: f64 = (0..size).map(|k| g[k * size + k]).sum();
    let cut = trace.max(scale * scale) * RANK_TOLERANCE * RANK_TOLERANCE;
    let mut factor = [0.0; MAX_SQUARE];
    let rank = if cholesky(&g[..size * size], &mut factor[..size * size], size)
        && (0..size).all(|k| factor[k * size + k] * factor[k * size + k] > cut)
    {
        // Clearly of full rank (every pivot above the cut): the inverse, column
        // by column from the Cholesky factor, is quicker than the eigenvectors.
        for c in 0..size {
            let mut e = [0.0; MAX_DOF];
            e[c] = 1.0;
            cholesky_solve(&factor[..size * size], &mut e[..size], size);
            for r in 0..size {
                gp[r * size + c] = e[r];
            }
        }
        size
    } else {
        // The Gram's pseudo-inverse, the sum over kept eigenvalues of v v^T / lambda.
        let mut values = [0.0; MAX_DOF];
        let mut vectors = [0.0; MAX_SQUARE];
        symmetric_eigen(&mut g[..size * size], size, &mut values, &mut vectors);
        let cut = values[0].max(scale * scale).max(0.0) * RANK_TOLERANCE * RANK_TOLERANCE;
        let rank = values[..size]
            .iter()
            .take_while(|&&l| l > cut && l > 0.0)
            .count();
        for r in 0..size {
            for c in 0..size {
                gp[r * size + c] = (0..rank)
                    .map(|k| vectors[r * size + k] * vectors[c * size + k] / values[k])
                    .sum();
            }
        }
        rank
    };
    for r in 0..n {
        for c in 0..m {
            out[r * m + c] = if m <= n {
                // (A^T G^+)_rc = sum_k A_kr G^+_kc
                (0..m).map(|k| a[k * n + r] * gp[k * m + c]).sum()
            } else {
                // (G^+ A^T)_rc = sum_k G^+_rk A_ck
                (0..n).map(|k| gp[r * n + k] * a[c * n + k]).sum()
            };
        }
    }
    rank
}

/// Eigenvalues of a symmetric 3x3 matrix (its lower triangle is read), ascending,
/// by cyclic Jacobi rotations (Golub & Van Loan, algorithm 8.5.3; the rotation of
/// Numerical Recipes' `jacobi`, section 11.1). Each rotation is exact up to
/// rounding, so the eigenvalues are accurate to a few units of rounding of the
/// largest, repeated ones included (where the closed form of the characteristic
/// cubic loses half its digits), and at any scale: the matrix is first divided by
/// its largest entry, so no square overflows or underflows.
#[must_use]
pub fn symmetric_eigenvalues(m: &DMat3) -> [f64; 3] {
    let entries = m.to_cols_array();
    let scale = entries.iter().fold(0.0_f64, |acc, x| acc.max(x.abs()));
    if !scale.is_finite() {
        return [f64::NAN; 3];
    }
    if scale == 0.0 {
        return [0.0; 3];
    }
    // Divided, not multiplied by 1 / scale, which overflows for a subnormal scale.
    let mut d = [m.x_axis.x / scale, m.y_axis.y / scale, m.z_axis.z / scale];
    // off[k]: the entry off the diagonal opposite d[k]: (1,2), (0,2), (0,1).
    let mut off = [m.y_axis.z / scale, m.x_axis.z / scale, m.x_axis.y / scale];
    for _sweep in 0..32 {
        if off.iter().all(|&x| x == 0.0) {
            break;
        }
        for (p, q, r) in [(0, 1, 2), (0, 2, 1), (1, 2, 0)] {
            // Zero the (p, q) entry, off[r], with a rotation in the p-q plane.
            let apq = off[r];
            if apq == 0.0 {
                continue;
            }
            let theta = (d[q] - d[p]) / (2.0 * apq);
            let t = if theta.abs() > 1e150 {
                0.5 / theta
            } else {
                theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt())
            };
            let c = 1.0 / (t * t + 1.0).sqrt();
            let s = t * c;
            d[p] -= t * apq;
            d[q] += t * apq;
            off[r] = 0.0;
            // The entries (r, p) and (r, q): off[q] and off[p].
            let (arp, arq) = (off[q], off[p]);
            off[q] = c * arp - s * arq;
            off[p] = s * arp + c * arq;
        }
    }
    d.sort_by(f64::total_cmp);
    d.map(|x| x * scale)
}

/// Solves `A x = b` for a symmetric positive definite `A` (row-major `n x n`; its
/// lower triangle is overwritten) by `A = L D L^T` (Golub & Van Loan 2013,
/// sections 4.1-4.2): no square roots, and one division per column (the
/// reciprocals of `D` are kept). The 6 x 6 solve is a large part of an iteration,
/// and this one made the Panda's solves a quarter faster than [`cholesky`]
/// and [`cholesky_solve`] with its two triangular solves, which divide at every row.
/// Returns `false` if `A` is not positive definite. Used by the numeric IK
/// solver's Levenberg-Marquardt step.
pub fn ldl_solve(a: &mut [f64], b: &mut [f64], n: usize) -> bool {
    let n = n.min(MAX_DOF);
    let mut d = [0.0; MAX_DOF];
    let mut inv = [0.0; MAX_DOF];
    let mut v = [0.0; MAX_DOF];
    for j in 0..n {
        // D_j = A_jj - sum_k L_jk^2 D_k, with v_k = L_jk D_k.
        let mut dj = a[j * n + j];
        for k in 0..j {
            v[k] = a[j * n + k] * d[k];
            dj -= a[j * n + k] * v[k];
        }
        if !(dj > 0.0 && dj.is_finite()) {
            return false;
        }
        d[j] = dj;
        inv[j] = 1.0 / dj;
        // L_ij = (A_ij - sum_k L_ik v_k) / D_j.
        for i in j + 1..n {
            let mut t = a[i * n + j];
            for k in 0..j {
                t -= a[i * n + k] * v[k];
            }
            a[i * n + j] = t * inv[j];
        }
    }
    // L y = b, z = D^-1 y, L^T x = z.
    for i in 0..n {
        let mut s = b[i];
        for k in 0..i {
            s -= a[i * n + k] * b[k];
        }
        b[i] = s;
    }
    for i in 0..n {
        b[i] *= inv[i];
    }
    for i in (0..n).rev() {
        let mut s = b[i];
        for k in i + 1..n {
            s -= a[k * n + i] * b[k];
        }
        b[i] = s;
    }
    true
}

/// The singular values of `a` (`m x n`, `m <= 6`), descending, zero-padded to 6:
/// the square roots of the eigenvalues of the smaller Gram matrix (a Jacobian's
/// rank and manipulability for Cartesian paths).
pub fn singular_values(a: &[f64], m: usize, n: usize) -> [f64; 6] {
    let mut g = [0.0; MAX_SQUARE];
    let size = gram(a, m, n, &mut g);
    let mut values = [0.0; MAX_DOF];
    let mut vectors = [0.0; MAX_SQUARE];
    symmetric_eigen(&mut g[..size * size], size, &mut values, &mut vectors);
    let mut out = [0.0; 6];
    for k in 0..size.min(6) {
        out[k] = values[k].max(0.0).sqrt();
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec3;

    #[test]
    fn ldl_solve_solves_a_symmetric_positive_definite_system() {
        // A = [[4, 2, 0], [2, 5, 1], [0, 1, 3]], x = (1, -2, 3): b = A x = (0, -5, 7).
        let a0 = [4.0, 2.0, 0.0, 2.0, 5.0, 1.0, 0.0, 1.0, 3.0];
        let mut a = a0;
        let mut b = [0.0, -5.0, 7.0];
        assert!(ldl_solve(&mut a, &mut b, 3));
        for (x, want) in b.iter().zip([1.0, -2.0, 3.0]) {
            assert!((x - want).abs() < 1e-14, "{x} vs {want}");
        }
        // Not positive definite: refused.
        let mut bad = [1.0, 2.0, 2.0, 1.0];
        assert!(!ldl_solve(&mut bad, &mut [1.0, 1.0], 2));
    }

    #[test]
    fn singular_values_of_known_matrices() {
        // A rotation scaled by 3 and 2 along its axes: singular values 3, 2.
        let (c, s) = (0.6, 0.8);
        let a = [3.0 * c, -2.0 * s, 0.0, 3.0 * s, 2.0 * c, 0.0];
        let v = singular_values(&a, 2, 3);
        assert!(
            (v[0] - 3.0).abs() < 1e-12 && (v[1] - 2.0).abs() < 1e-12,
            "{v:?}"
        );
        assert_eq!(&v[2..], &[0.0; 4]);
        // A rank-1 matrix u v^T with |u| = 5, |v| = 1: one singular value, 5.
        let r1 = [3.0, 0.0, 4.0, 0.0];
        let v = singular_values(&r1, 2, 2);
        assert!((v[0] - 5.0).abs() < 1e-12 && v[1].abs() < 1e-7, "{v:?}");
    }

    #[test]
    fn symmetric_eigenvalues_at_any_scale() {
        // [[1, 2, 0], [2, 1, 0], [0, 0, 1]] has eigenvalues -1, 1, 3.
        let m = DMat3::from_cols(
            DVec3::new(1.0, 2.0, 0.0),
            DVec3::new(2.0, 1.0, 0.0),
            DVec3::new(0.0, 0.0, 1.0),
        );
        for scale in [1.0, 1e200, 1e-200, 1e300, 1e-310] {
            let got = symmetric_eigenvalues(&(m * scale));
            for (g, want) in got.iter().zip([-1.0, 1.0, 3.0]) {
                assert!((g / scale - want).abs() < 1e-12, "scale {scale}: {got:?}");
            }
        }
        assert_eq!(symmetric_eigenvalues(&DMat3::ZERO), [0.0; 3]);
        // A thin rod turned 30 degrees about z: moments 0, 1, 1 (a repeated one).
        let (s, c) = (0.5, 0.75f64.sqrt());
        let rod = DMat3::from_cols(
            DVec3::new(s * s, -s * c, 0.0),
            DVec3::new(-s * c, c * c, 0.0),
            DVec3::new(0.0, 0.0, 1.0),
        );
        let [l1, l2, l3] = symmetric_eigenvalues(&rod);
        assert!(l1.abs() < 1e-15 && (l2 - 1.0).abs() < 1e-15 && (l3 - 1.0).abs() < 1e-15);
        let diagonal = DMat3::from_diagonal(DVec3::new(3.0, -1.0, 2.0));
        assert_eq!(symmetric_eigenvalues(&diagonal), [-1.0, 2.0, 3.0]);
    }

    #[test]
    fn determinant_of_a_known_matrix() {
        let mut m = [2.0, -1.0, 0.0, -1.0, 2.0, -1.0, 0.0, -1.0, 2.0];
        assert!((determinant(&mut m, 3) - 4.0).abs() < 1e-14);
        let mut swap = [0.0, 1.0, 1.0, 0.0];
        assert_eq!(determinant(&mut swap, 2), -1.0);
    }

    #[test]
    fn cholesky_solves_and_rejects_indefinite() {
        let a = [4.0, 2.0, 2.0, 3.0];
        let mut l = [0.0; 4];
        assert!(cholesky(&a, &mut l, 2));
        let mut b = [2.0, 1.0];
        cholesky_solve(&l, &mut b, 2);
        // 4x + 2y = 2, 2x + 3y = 1  ->  x = 0.5, y = 0.
        assert!((b[0] - 0.5).abs() < 1e-15 && b[1].abs() < 1e-15);
        assert!(!cholesky(&[1.0, 2.0, 2.0, 1.0], &mut l, 2));
    }

    #[test]
    fn jacobi_finds_the_eigenvalues_and_vectors_of_a_symmetric_matrix() {
        // [[2, 1, 0], [1, 2, 0], [0, 0, 5]]: eigenvalues 5, 3, 1.
        let m = [2.0, 1.0, 0.0, 1.0, 2.0, 0.0, 0.0, 0.0, 5.0];
        let (mut a, mut values, mut vectors) = (m, [0.0; 3], [0.0; 9]);
        symmetric_eigen(&mut a, 3, &mut values, &mut vectors);
        for (got, want) in values.iter().zip([5.0, 3.0, 1.0]) {
            assert!((got - want).abs() < 1e-14, "{values:?}");
        }
        for k in 0..3 {
            // M v = lambda v for each column.
            for r in 0..3 {
                let mv: f64 = (0..3).map(|c| m[r * 3 + c] * vectors[c * 3 + k]).sum();
                assert!((mv - values[k] * vectors[r * 3 + k]).abs() < 1e-14);
            }
        }
    }

    #[test]
    fn the_pseudo_inverse_of_a_rank_deficient_matrix_gives_the_least_norm_fit() {
        // A = [[1, 1], [2, 2], [0, 0]] has rank 1, its one singular value sqrt(10): A^+ = A^T / 10.
        let a = [1.0, 1.0, 2.0, 2.0, 0.0, 0.0];
        let mut p = [0.0; 6];
        assert_eq!(pseudo_inverse(&a, 3, 2, 0.0, &mut p), 1);
        let want = [0.1, 0.2, 0.0, 0.1, 0.2, 0.0];
        for (got, want) in p.iter().zip(want) {
            assert!((got - want).abs() < 1e-15, "{p:?}");
        }
        // All rounding, against the scale it should have: nothing.
        assert_eq!(pseudo_inverse(&[1e-17, 2e-17], 1, 2, 1.0, &mut p), 0);
        assert_eq!(&p[..2], &[0.0, 0.0]);
        // A wide full-rank one: the right inverse, A A^+ = I.
        let a = [1.0, 2.0, 3.0, 0.0, 1.0, 4.0];
        assert_eq!(pseudo_inverse(&a, 2, 3, 0.0, &mut p), 2);
        for r in 0..2 {
            for c in 0..2 {
                let x: f64 = (0..3).map(|k| a[r * 3 + k] * p[k * 2 + c]).sum();
                assert!((x - if r == c { 1.0 } else { 0.0 }).abs() < 1e-14);
            }
        }
    }
}
