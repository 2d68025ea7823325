//! Scale-free tolerances for homogeneous vectors.
//!
//! Homogeneous vectors are defined up to a factor, so every threshold in the
//! crate compares a quantity with the product of the norms of the vectors it
//! is built from. A test `|V·X| ≤ τ·‖V‖·‖X‖` means the same whatever the
//! scale of V and X.

use glam::DVec4;

/// Default scale-free tolerance of incidence tests:
///
/// ```text
/// V ∋ X   ⇔   |V·X| ≤ τ · ‖V‖ · ‖X‖,   τ = 1e-9
/// ```
///
/// i.e. the angle between the vector X and the hyperplane V^⊥ of ℝ⁴ is at
/// most about 1e-9 rad. It tolerates the rounding of long chains of
/// evaluations on data of moderate size.
///
/// The test is projective, not Euclidean: for a finite point at distance r
/// from the origin and a plane at distance D from it, it accepts a
/// Euclidean distance up to about τ·√(1 + r²)·√(1 + D²) (lengths in model
/// units). Near the origin that is 1e-9 units; a model placed 10⁵ units
/// away (a hull in millimetres) gets about 10 units. Keep models near the
/// origin — translate them there, every construction commutes with the
/// translation — or, for Euclidean questions, compare
/// [`Plane::signed_distance`](crate::Plane::signed_distance) with a
/// tolerance of your own.
///
/// ```
/// use developable::{INCIDENCE_TOLERANCE, Plane, Point};
/// use glam::DVec3;
/// let xy = Plane::XY;
/// let near = Point::from_cartesian(DVec3::new(1.0, 2.0, 0.5 * INCIDENCE_TOLERANCE)).unwrap();
/// assert!(xy.contains(near));
/// ```
pub const INCIDENCE_TOLERANCE: f64 = 1e-9;

/// Scale-free tolerance below which a wedge (or cross) product of unit
/// vectors counts as zero, i.e. the factors as linearly dependent:
///
/// ```text
/// A, B, C dependent   ⇔   ‖A∧B∧C‖ ≤ τ · ‖A‖‖B‖‖C‖,   τ = 1e-12
/// ```
///
/// Close to dependence the result of a wedge is dominated by rounding
/// (its relative error is about ε/τ·… with ε = 2.2e-16), so `None` is the
/// honest answer below this bound.
///
/// ```
/// use developable::{DEPENDENCE_TOLERANCE, Plane, Point};
/// use glam::DVec3;
/// let a = Point::from_cartesian(DVec3::ZERO).unwrap();
/// let b = Point::from_cartesian(DVec3::X).unwrap();
/// let c = Point::from_cartesian(DVec3::new(2.0, 0.1 * DEPENDENCE_TOLERANCE, 0.0)).unwrap();
/// assert!(Plane::through(a, b, c).is_none()); // collinear within the tolerance
/// ```
pub const DEPENDENCE_TOLERANCE: f64 = 1e-12;

/// The scale-free distance of two homogeneous vectors as projective
/// elements: the sine of the angle between the lines they span in ℝ⁴,
///
/// ```text
/// d(A, B) = ‖Â − (Â·B̂) B̂‖,   Â = A/‖A‖, B̂ = B/‖B‖,
/// ```
///
/// 0 when A = λB for some λ ≠ 0 (of either sign), 1 when A ⊥ B. Zero or
/// non-finite input gives `f64::INFINITY`.
///
/// ```
/// use developable::projective_distance;
/// use glam::DVec4;
/// let a = DVec4::new(1.0, 2.0, 3.0, 4.0);
/// assert!(projective_distance(a, -2.5 * a) < 1e-15);
/// assert!((projective_distance(DVec4::X, DVec4::Y) - 1.0).abs() < 1e-15);
/// ```
#[must_use]
pub fn projective_distance(a: DVec4, b: DVec4) -> f64 {
    // Rescale by the largest modulus first so that lengths cannot overflow.
    let (ma, mb) = (a.abs().max_element(), b.abs().max_element());
    if !(ma > 0.0 && ma.is_finite() && mb > 0.0 && mb.is_finite()) {
        return f64::INFINITY;
    }
    let (a, b) = (a / ma, b / mb);
    let (la, lb) = (a.length(), b.length());
    if !(la.is_finite() && lb.is_finite()) || la == 0.0 || lb == 0.0 {
        return f64::INFINITY;
    }
    let (a, b) = (a / la, b / lb);
    (a - a.dot(b) * b).length()
}

/// The vector divided by its largest modulus (finite, non-zero input), so
/// that products of a few such vectors can neither overflow nor underflow.
#[inline]
pub(crate) fn rescaled(v: DVec4) -> DVec4 {
    let m = v.abs().max_element();
    if m > 0.0 && m.is_finite() { v / m } else { v }
}

/// The factor to divide by so that values of size `s` (the largest modulus
/// of a set of vectors that must keep their ratios, e.g. a curve's control
/// vectors) stay moderate: 1 for s in [1e-100, 1e100] — then products of a
/// few of them stay within 1e±300 and the values are used exactly as given —
/// and s itself outside that range (or 1 for 0 and non-finite s).
#[inline]
pub(crate) fn taming_factor(s: f64) -> f64 {
    if (1e-100..=1e100).contains(&s) || !(s > 0.0 && s.is_finite()) {
        1.0
    } else {
        s
    }
}

/// `|value| ≤ tol · scale`, robust to NaN (NaN is never negligible).
#[inline]
pub(crate) fn is_negligible(value: f64, scale: f64, tol: f64) -> bool {
    value.abs() <= tol * scale
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn distance_is_projective() {
        let a = DVec4::new(1.0, -2.0, 0.5, 3.0);
        let b = DVec4::new(0.3, 1.0, 2.0, -1.0);
        let d = projective_distance(a, b);
        assert!((projective_distance(1e6 * a, -1e-6 * b) - d).abs() < 1e-14);
        assert_eq!(projective_distance(DVec4::ZERO, b), f64::INFINITY);
        assert!(!is_negligible(f64::NAN, 1.0, 1.0));
    }
}
