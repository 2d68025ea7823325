//! Gauss–Legendre rules on [0, 1]: the nodes and weights, the collocation
//! (Butcher) matrix of the Gauss Runge–Kutta method built on them, and an
//! adaptive scalar quadrature for the isometry report.

use std::sync::OnceLock;

use crate::Error;

/// The number of nodes s of every rule: the collocation step has order
/// 2s = 16 and the quadrature is exact for polynomials of degree 2s − 1.
pub(super) const STAGES: usize = 8;

/// The s-point Gauss–Legendre rule on [0, 1] and its collocation matrix
///
/// ```text
/// cⱼ: roots of Pₛ(2x − 1),   bⱼ = ∫₀¹ ℓⱼ(x) dx,   aⱼₖ = ∫₀^{cⱼ} ℓₖ(x) dx
/// ```
///
/// with ℓₖ the Lagrange polynomials of the nodes.
pub(super) struct Rule {
    /// The nodes cⱼ, increasing.
    pub(super) nodes: [f64; STAGES],
    /// The weights bⱼ (sum 1).
    pub(super) weights: [f64; STAGES],
    /// aⱼₖ: the integral over [0, cⱼ] of the interpolant through the node
    /// values is Σₖ aⱼₖ·fₖ.
    pub(super) collocation: [[f64; STAGES]; STAGES],
}

/// The rule, built once.
pub(super) fn rule() -> &'static Rule {
    static RULE: OnceLock<Rule> = OnceLock::new();
    RULE.get_or_init(build)
}

/// Newton's method on the Legendre polynomial Pₛ (three-term recurrence)
/// from the Chebyshev-like guesses cos(π(i + 3/4)/(s + 1/2)).
fn build() -> Rule {
    let n = STAGES;
    let mut nodes = [0.0; STAGES];
    let mut weights = [0.0; STAGES];
    for i in 0..n {
        let mut x = (std::f64::consts::PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
        let mut derivative = 1.0;
        for _ in 0..100 {
            let (mut p0, mut p1) = (1.0, x);
            for k in 2..=n {
                let k = k as f64;
                let p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
                p0 = p1;
                p1 = p2;
            }
            derivative = n as f64 * (x * p1 - p0) / (x * x - 1.0);
            let dx = p1 / derivative;
            x -= dx;
            if dx.abs() < 1e-17 {
                break;
            }
        }
        // x decreases with i: store increasing nodes on [0, 1].
        nodes[n - 1 - i] = 0.5 * (1.0 + x);
        weights[n - 1 - i] = 1.0 / ((1.0 - x * x) * derivative * derivative);
    }
    let lagrange = |k: usize, x: f64| {
        (0..n)
            .filter(|&m| m != k)
            .map(|m| (x - nodes[m]) / (nodes[k] - nodes[m]))
            .product::<f64>()
    };
    let mut collocation = [[0.0; STAGES]; STAGES];
    for (j, row) in collocation.iter_mut().enumerate() {
        for (k, a) in row.iter_mut().enumerate() {
            // ℓₖ has degree s − 1: the s-point rule on [0, cⱼ] is exact.
            *a = (0..n)
                .map(|m| weights[m] * nodes[j] * lagrange(k, nodes[j] * nodes[m]))
                .sum();
        }
    }
    Rule {
        nodes,
        weights,
        collocation,
    }
}

/// The deepest bisection of [`adaptive`].
const MAX_DEPTH: usize = 30;

/// ∫ₐᵇ f by adaptive Gauss–Legendre quadrature: the s-point value on an
/// interval is compared with the sum over its halves, accepted (the
/// halves' sum) when they differ by at most `tol`·(length / (b − a)) or
/// by 64 ulps of the value, bisected otherwise (at most [`MAX_DEPTH`] times:
/// then the halves' sum is taken as it is).
pub(super) fn adaptive(
    f: &mut impl FnMut(f64) -> Result<f64, Error>,
    a: f64,
    b: f64,
    tol: f64,
) -> Result<f64, Error> {
    let whole = gauss(f, a, b)?;
    refine(
        f,
        a,
        b,
        whole,
        tol / (b - a).abs().max(f64::MIN_POSITIVE),
        0,
    )
}

/// One level of [`adaptive`]; `density` is the tolerance per unit length.
fn refine(
    f: &mut impl FnMut(f64) -> Result<f64, Error>,
    a: f64,
    b: f64,
    whole: f64,
    density: f64,
    depth: usize,
) -> Result<f64, Error> {
    let m = 0.5 * (a + b);
    let (left, right) = (gauss(f, a, m)?, gauss(f, m, b)?);
    let fine = left + right;
    let error = (fine - whole).abs();
    // The rounding floor: 64 ulps of the integral of |f| (the integrand's
    // own rounding is about 1e-15 relative), so noise cannot drive the
    // bisection.
    let floor = 64.0 * f64::EPSILON * (left.abs() + right.abs());
    if error <= density * (b - a).abs() || error <= floor || depth >= MAX_DEPTH {
        return Ok(fine);
    }
    Ok(refine(f, a, m, left, density, depth + 1)? + refine(f, m, b, right, density, depth + 1)?)
}

/// The s-point Gauss–Legendre value of ∫ₐᵇ f.
fn gauss(f: &mut impl FnMut(f64) -> Result<f64, Error>, a: f64, b: f64) -> Result<f64, Error> {
    let r = rule();
    let h = b - a;
    let mut sum = 0.0;
    for (c, w) in r.nodes.iter().zip(&r.weights) {
        sum += w * f(a + c * h)?;
    }
    Ok(h * sum)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_rule_integrates_polynomials_of_degree_fifteen_exactly() {
        let r = rule();
        assert!((r.weights.iter().sum::<f64>() - 1.0).abs() < 1e-15);
        for k in 0..2 * STAGES {
            let q: f64 = r
                .nodes
                .iter()
                .zip(&r.weights)
                .map(|(c, w)| w * c.powi(k as i32))
                .sum();
            assert!((q - 1.0 / (k + 1) as f64).abs() < 1e-15, "x^{k}: {q}");
        }
        // Degree 16 is not exact: the rule has order 16, not more.
        let q: f64 = r
            .nodes
            .iter()
            .zip(&r.weights)
            .map(|(c, w)| w * c.powi(16))
            .sum();
        assert!((q - 1.0 / 17.0).abs() > 1e-12);
    }

    #[test]
    fn collocation_integrates_the_interpolant_to_every_node() {
        // Σₖ aⱼₖ·cₖ^d = cⱼ^{d+1}/(d + 1) for d < s.
        let r = rule();
        for d in 0..STAGES {
            for j in 0..STAGES {
                let q: f64 = (0..STAGES)
                    .map(|k| r.collocation[j][k] * r.nodes[k].powi(d as i32))
                    .sum();
                let exact = r.nodes[j].powi(d as i32 + 1) / (d + 1) as f64;
                assert!((q - exact).abs() < 1e-15, "d = {d}, j = {j}");
            }
        }
    }

    #[test]
    fn adaptive_quadrature_reaches_the_tolerance() {
        // ∫₀¹ 1/(1 + 100x²) = atan(10)/10, a peaked integrand.
        let mut f = |x: f64| Ok(1.0 / (1.0 + 100.0 * x * x));
        let q = adaptive(&mut f, 0.0, 1.0, 1e-15).unwrap();
        assert!((q - 10f64.atan() / 10.0).abs() < 1e-15);
        // Errors of the integrand are passed on.
        let mut bad = |_: f64| Err(Error::CoincidentReferencePlanes);
        assert!(adaptive(&mut bad, 0.0, 1.0, 1e-15).is_err());
    }
}
