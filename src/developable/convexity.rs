//! The convexity criterion of §4 ([Pottmann & Farin 1995]): the part of a
//! developable between two half-spaces is convex if its control and frame
//! planes and the two bounding planes support a convex polyhedron whose
//! edges contain the lines Dᵢ* ∩ Dᵢ₊₁*.
//!
//! [Pottmann & Farin 1995]: https://doi.org/10.1016/0167-8396(94)00031-M

use glam::DVec4;

use crate::projective::DEPENDENCE_TOLERANCE;
use crate::{Line, Plane};

/// The interval of s for which the finite points p + s·d satisfy
/// `V·(p + s d, 1) ≤ 0`, intersected into (lo, hi) with the index of the
/// constraint that set each bound.
fn clip(
    v: DVec4,
    p: DVec4,
    d: DVec4,
    id: usize,
    lo: &mut (f64, usize),
    hi: &mut (f64, usize),
) -> bool {
    let (a, b) = (v.dot(p), v.dot(d));
    let scale = v.length() * (p.length() + d.length());
    if b.abs() <= DEPENDENCE_TOLERANCE * scale {
        return a <= DEPENDENCE_TOLERANCE * scale; // parallel: all or nothing
    }
    let s = -a / b;
    if b > 0.0 {
        if s < hi.0 {
            *hi = (s, id);
        }
    } else if s > lo.0 {
        *lo = (s, id);
    }
    true
}

/// The criterion on normalized control vectors (see
/// [`PlaneCurve::satisfies_convexity_criterion`](crate::PlaneCurve::satisfies_convexity_criterion)).
pub(crate) fn convexity_criterion(control: &[DVec4], alpha: Plane, beta: Plane) -> bool {
    let n = control.len();
    if n < 2 {
        return false;
    }
    let (va, vb) = (alpha.homogeneous(), beta.homogeneous());
    // Orientations: all control planes one way (σ), α and β each either way.
    for sigma in [1.0, -1.0] {
        for sa in [1.0, -1.0] {
            for sb in [1.0, -1.0] {
                let ok = (0..n - 1).all(|i| {
                    let (Ok(a), Ok(b)) = (
                        Plane::from_homogeneous(control[i]),
                        Plane::from_homogeneous(control[i + 1]),
                    ) else {
                        return false;
                    };
                    let Some(line) = Line::from_planes(a, b) else {
                        return false;
                    };
                    if line.is_at_infinity() {
                        return false;
                    }
                    let (p, q) = line.points();
                    let (Some(p), true) = (p.with_unit_weight(), q.is_at_infinity()) else {
                        return false;
                    };
                    let (p, d) = (p.homogeneous(), q.homogeneous());
                    let mut lo = (f64::NEG_INFINITY, usize::MAX);
                    let mut hi = (f64::INFINITY, usize::MAX);
                    let mut feasible = true;
                    for (j, v) in control.iter().enumerate() {
                        if j != i && j != i + 1 {
                            feasible &= clip(sigma * *v, p, d, j, &mut lo, &mut hi);
                        }
                    }
                    feasible &= clip(sa * va, p, d, n, &mut lo, &mut hi);
                    feasible &= clip(sb * vb, p, d, n + 1, &mut lo, &mut hi);
                    let ends = [lo.1, hi.1];
                    feasible && lo.0 < hi.0 && ends.contains(&n) && ends.contains(&(n + 1))
                });
                if ok {
                    return true;
                }
            }
        }
    }
    false
}
