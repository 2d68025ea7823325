//! Sign changes and roots of polynomials in Bernstein form: the tools that
//! make the projective variation-diminishing property testable
//! ([notes](crate::math) §2).

use super::MAX_DEGREE;

/// The most Bernstein coefficients the root finder takes: degree 3·`MAX_DEGREE`,
/// enough for the products of the crate (a line of regression of a dual
/// curve of degree m ≤ 17, degree 3m − 6, besides curves of degree ≤ `MAX_DEGREE`).
pub(crate) const MAX_ROOT_DEGREE: usize = 3 * MAX_DEGREE;
use crate::projective::DEPENDENCE_TOLERANCE;

/// The number of sign changes of a sequence, skipping zeros.
pub(crate) fn count_sign_changes(values: impl Iterator<Item = f64>) -> usize {
    let mut last = 0.0_f64;
    let mut count = 0;
    for v in values {
        if v == 0.0 || v.is_nan() {
            continue;
        }
        if last != 0.0 && (v > 0.0) != (last > 0.0) {
            count += 1;
        }
        last = v;
    }
    count
}

/// Appends to `out` the roots in [a, b] of `f(s) = Σ cᵢ Bᵢᵐ(s)` mapped to
/// t = a + s·(b − a). `scale` is the size of the coefficients' inputs
/// (values below `DEPENDENCE_TOLERANCE·scale` are zero). Returns `false`
/// when all coefficients are zero (f ≡ 0).
pub(crate) fn bernstein_roots(c: &[f64], a: f64, b: f64, scale: f64, out: &mut Vec<f64>) -> bool {
    if c.iter().all(|&x| x == 0.0) {
        return false;
    }
    // Longer inputs do not occur in the crate (see MAX_ROOT_DEGREE); they
    // would be truncated, so refuse them loudly in debug builds.
    debug_assert!(c.len() <= MAX_ROOT_DEGREE + 1, "{} coefficients", c.len());
    let c = &c[..c.len().min(MAX_ROOT_DEGREE + 1)];
    let m = c.len() - 1;
    let mut coeffs = [0.0; MAX_ROOT_DEGREE + 1];
    let max = c.iter().fold(0.0_f64, |acc, x| acc.max(x.abs()));
    for (k, &x) in coeffs.iter_mut().zip(c) {
        *k = x / max;
    }
    let zero = DEPENDENCE_TOLERANCE * scale / max;
    // Values at the rounding level of the inputs are zeros (a root exactly
    // at a span end, say).
    for k in coeffs.iter_mut().take(m + 1) {
        if k.abs() <= zero {
            *k = 0.0;
        }
    }
    if coeffs[0] == 0.0 {
        out.push(a);
    }
    if coeffs[m] == 0.0 {
        out.push(b);
    }
    interior_roots(&coeffs[..=m], a, b, zero.max(f64::EPSILON), 0, out);
    true
}

/// Removes a zero end coefficient, i.e. divides by s (or 1 − s):
///
/// ```text
/// c₀ = 0:  Σ cᵢ Bᵢᵐ = s · Σ (m/i)·cᵢ B_{i−1}^{m−1}
/// cₘ = 0:  Σ cᵢ Bᵢᵐ = (1 − s) · Σ (m/(m−i))·cᵢ Bᵢ^{m−1}
/// ```
///
/// which leaves the roots inside (0, 1) unchanged. Returns the new length.
fn deflate(c: &mut [f64]) -> usize {
    let mut len = c.len();
    while len > 1 && c[0] == 0.0 {
        let m = (len - 1) as f64;
        for i in 1..len {
            c[i - 1] = c[i] * m / i as f64;
        }
        len -= 1;
    }
    while len > 1 && c[len - 1] == 0.0 {
        let m = (len - 1) as f64;
        for (i, ci) in c.iter_mut().enumerate().take(len - 1) {
            *ci *= m / (m - i as f64);
        }
        len -= 1;
    }
    len
}

/// The value of a Bernstein polynomial at s by de Casteljau.
fn bernstein_value(c: &[f64], s: f64) -> f64 {
    let mut b = [0.0; MAX_ROOT_DEGREE + 1];
    let n = c.len();
    b[..n].copy_from_slice(c);
    for r in 1..n {
        for i in 0..n - r {
            b[i] = b[i] * (1.0 - s) + b[i + 1] * s;
        }
    }
    b[0]
}

/// Roots strictly inside (a, b). `zero`: threshold for a negligible value
/// relative to the coefficients' scale (about 1).
fn interior_roots(c: &[f64], a: f64, b: f64, zero: f64, depth: usize, out: &mut Vec<f64>) {
    let mut buf = [0.0; MAX_ROOT_DEGREE + 1];
    buf[..c.len()].copy_from_slice(c);
    let len = deflate(&mut buf[..c.len()]);
    let c = &buf[..len];
    if len < 2 {
        return;
    }
    let changes = count_sign_changes(c.iter().copied());
    if changes == 0 {
        return;
    }
    if changes == 1 {
        // Descartes' rule in Bernstein form: exactly one simple root.
        out.push(a + (b - a) * single_root(c));
        return;
    }
    let width = b - a;
    if depth >= 64 || width <= 8.0 * f64::EPSILON * a.abs().max(b.abs()).max(1e-300) {
        out.push(0.5 * (a + b)); // a cluster, or a multiple root
        return;
    }
    // Split at the midpoint by de Casteljau.
    let n = len;
    let mut left = [0.0; MAX_ROOT_DEGREE + 1];
    let mut right = [0.0; MAX_ROOT_DEGREE + 1];
    let mut pts = [0.0; MAX_ROOT_DEGREE + 1];
    pts[..n].copy_from_slice(c);
    for r in 0..n {
        left[r] = pts[0];
        right[n - 1 - r] = pts[n - 1 - r];
        for i in 0..n - 1 - r {
            pts[i] = 0.5 * (pts[i] + pts[i + 1]);
        }
    }
    let mid = 0.5 * (a + b);
    if left[n - 1].abs() <= zero {
        out.push(mid);
        left[n - 1] = 0.0;
        right[0] = 0.0;
    }
    interior_roots(&left[..n], a, mid, zero, depth + 1, out);
    interior_roots(&right[..n], mid, b, zero, depth + 1, out);
}

/// The single root in (0, 1) of a Bernstein polynomial with c₀·cₘ < 0, by
/// the Illinois variant of regula falsi with bisection steps: it keeps a
/// bracket and converges superlinearly.
fn single_root(c: &[f64]) -> f64 {
    let (mut lo, mut hi) = (0.0_f64, 1.0_f64);
    let (mut flo, mut fhi) = (c[0], c[c.len() - 1]);
    let mut side = 0i8;
    for iter in 0..200 {
        if hi - lo <= 2.0 * f64::EPSILON * hi.abs().max(lo.abs()).max(f64::MIN_POSITIVE) {
            break;
        }
        let secant = (lo * fhi - hi * flo) / (fhi - flo);
        let x = if iter % 4 == 3 || !(secant > lo && secant < hi) {
            0.5 * (lo + hi)
        } else {
            secant
        };
        let fx = bernstein_value(c, x);
        if fx == 0.0 {
            return x;
        }
        if (fx > 0.0) == (flo > 0.0) {
            lo = x;
            flo = fx;
            if side == -1 {
                fhi *= 0.5;
            }
            side = -1;
        } else {
            hi = x;
            fhi = fx;
            if side == 1 {
                flo *= 0.5;
            }
            side = 1;
        }
    }
    if flo.abs() < fhi.abs() { lo } else { hi }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sign_changes() {
        assert_eq!(count_sign_changes([1.0, 0.0, -1.0, 2.0].into_iter()), 2);
        assert_eq!(count_sign_changes([0.0, 0.0].into_iter()), 0);
    }

    #[test]
    fn roots_of_a_cubic() {
        // (s − 0.2)(s − 0.5)(s − 0.9) in Bernstein form via sampling-free
        // conversion: power coefficients → Bernstein.
        let roots = [0.2, 0.5, 0.9];
        // p(s) = s³ − 1.6 s² + 0.73 s − 0.09
        let (p0, p1, p2, p3) = (-0.09, 0.73, -1.6, 1.0);
        let c = [
            p0,
            p0 + p1 / 3.0,
            p0 + 2.0 * p1 / 3.0 + p2 / 3.0,
            p0 + p1 + p2 + p3,
        ];
        let mut out = Vec::new();
        assert!(bernstein_roots(&c, 0.0, 1.0, 1.0, &mut out));
        out.sort_by(f64::total_cmp);
        assert_eq!(out.len(), 3);
        for (r, e) in out.iter().zip(roots) {
            assert!((r - e).abs() < 1e-14, "{r} vs {e}");
        }
    }

    #[test]
    fn double_root_and_zero_polynomial() {
        // (s − 0.5)² = 0.25 − s + s²: Bernstein 0.25, −0.25, 0.25
        let mut out = Vec::new();
        bernstein_roots(&[0.25, -0.25, 0.25], 0.0, 1.0, 1.0, &mut out);
        assert_eq!(out.len(), 1);
        assert!((out[0] - 0.5).abs() < 1e-7);
        assert!(!bernstein_roots(&[0.0, 0.0], 0.0, 1.0, 1.0, &mut out));
    }
}
