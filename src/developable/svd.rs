//! A small one-sided Jacobi singular value decomposition of an n × 4
//! matrix, enough to find the rank and null space of a set of plane
//! vectors to full relative accuracy.

use glam::{DMat4, DVec4};

/// Singular values σ₁ ≥ σ₂ ≥ σ₃ ≥ σ₄ ≥ 0 and the matching right singular
/// vectors (unit, as the columns of V) of the matrix with the given rows.
///
/// One-sided Jacobi (Hestenes): rotate pairs of columns of A until they
/// are orthogonal; then the column norms are the singular values and the
/// accumulated rotations V the right singular vectors. It computes small
/// singular values with an absolute error of a few ε·σ₁, much better than
/// the eigenvalues of `AᵀA` (error ε·σ₁² in σ²).
pub(crate) fn singular_values(rows: &[DVec4]) -> ([f64; 4], [DVec4; 4]) {
    // Columns of A as vectors of length n, stored column-major.
    let mut a: Vec<[f64; 4]> = rows.iter().map(|r| r.to_array()).collect();
    let mut v = DMat4::IDENTITY.to_cols_array_2d(); // v[col][row]
    for _sweep in 0..60 {
        let mut rotated = false;
        for p in 0..3 {
            for q in p + 1..4 {
                let (mut alpha, mut beta, mut gamma) = (0.0, 0.0, 0.0);
                for row in &a {
                    alpha += row[p] * row[p];
                    beta += row[q] * row[q];
                    gamma += row[p] * row[q];
                }
                if gamma == 0.0 || gamma.abs() <= 1e-15 * (alpha * beta).sqrt() {
                    continue;
                }
                rotated = true;
                let zeta = (beta - alpha) / (2.0 * gamma);
                let t = zeta.signum() / (zeta.abs() + (1.0 + zeta * zeta).sqrt());
                let t = if zeta == 0.0 { 1.0 } else { t };
                let c = 1.0 / (1.0 + t * t).sqrt();
                let s = c * t;
                for row in a.iter_mut() {
                    let (x, y) = (row[p], row[q]);
                    row[p] = c * x - s * y;
                    row[q] = s * x + c * y;
                }
                let (vp, vq) = (v[p], v[q]);
                for k in 0..4 {
                    v[p][k] = c * vp[k] - s * vq[k];
                    v[q][k] = s * vp[k] + c * vq[k];
                }
            }
        }
        if !rotated {
            break;
        }
    }
    let mut pairs: Vec<(f64, DVec4)> = (0..4)
        .map(|c| {
            let norm = a.iter().map(|row| row[c] * row[c]).sum::<f64>().sqrt();
            (norm, DVec4::from_array(v[c]))
        })
        .collect();
    pairs.sort_by(|x, y| y.0.total_cmp(&x.0));
    (
        [pairs[0].0, pairs[1].0, pairs[2].0, pairs[3].0],
        [pairs[0].1, pairs[1].1, pairs[2].1, pairs[3].1],
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rank_and_null_vector() {
        // Planes through the point (1, 2, 3, 1).
        let x = DVec4::new(1.0, 2.0, 3.0, 1.0);
        let rows = [
            DVec4::new(1.0, 0.0, 0.0, -1.0),
            DVec4::new(0.0, 1.0, 0.0, -2.0),
            DVec4::new(0.0, 0.0, 1.0, -3.0),
            DVec4::new(1.0, 1.0, 1.0, -6.0),
            DVec4::new(2.0, -1.0, 0.5, -1.5),
        ];
        for r in &rows {
            assert_eq!(r.dot(x), 0.0);
        }
        let (s, v) = singular_values(&rows);
        assert!(s[3] < 1e-15 * s[0], "{s:?}");
        assert!(s[2] > 0.1);
        let null = v[3] / v[3].w;
        assert!((null - x).length() < 1e-14, "{null}");
    }
}
