//! The triple wedge product of three homogeneous 4-vectors.

use glam::{DVec3, DVec4};

use super::{DEPENDENCE_TOLERANCE, Element};

/// The raw triple wedge K = A∧B∧C: the 4-vector with
///
/// ```text
/// K·X = det[A, B, C, X]   for every X ∈ ℝ⁴,
/// K = (−det[A,B,C]₁₂₃, det[A,B,C]₀₂₃, −det[A,B,C]₀₁₃, det[A,B,C]₀₁₂)
/// ```
///
/// (subscripts: the rows kept in the 3×3 minor). Zero exactly when A, B, C
/// are linearly dependent. [notes](crate::math) §1.
#[inline]
#[must_use]
pub(crate) fn wedge_vectors(a: DVec4, b: DVec4, c: DVec4) -> DVec4 {
    let det3 = |i: usize, j: usize, k: usize| {
        let r = |v: DVec4| DVec3::new(v[i], v[j], v[k]);
        r(a).dot(r(b).cross(r(c)))
    };
    DVec4::new(-det3(1, 2, 3), det3(0, 2, 3), -det3(0, 1, 3), det3(0, 1, 2))
}

/// The triple wedge of three elements of one kind, an element of the dual
/// kind: three points span a plane, three planes meet in a point
/// (principle of duality, [notes](crate::math) §1).
///
/// ```text
/// K = A∧B∧C,   K·X = det[A, B, C, X]
/// ```
///
/// so K is incident with A, B and C. Returns `None` when the three are
/// dependent within [`DEPENDENCE_TOLERANCE`], i.e.
/// `‖K‖ ≤ τ·‖A‖‖B‖‖C‖` (collinear points, planes through a common line).
///
/// Each input is first divided by its largest modulus, so the result is the
/// right *element* for inputs of any scale, but its vector is K only up to
/// a positive factor. Use this for robust incidence constructions (joins,
/// meets); use [`wedge_homogeneous`] when the scale of K matters (weights,
/// frame vectors, determinants).
///
/// ```
/// use developable::{Element, Plane, Point, wedge};
/// // The three coordinate planes meet at the origin.
/// let o = wedge(Plane::YZ, Plane::ZX, Plane::XY).unwrap();
/// assert_eq!(o.to_cartesian(), Some(glam::DVec3::ZERO));
/// // Dually, three points span a plane that contains them.
/// let p = |x, y, z| Point::from_cartesian(glam::DVec3::new(x, y, z)).unwrap();
/// let (a, b, c) = (p(1.0, 0.0, 0.0), p(0.0, 1.0, 0.0), p(0.0, 0.0, 1.0));
/// let h: Plane = wedge(a, b, c).unwrap();
/// assert!(h.contains(a) && h.contains(b) && h.contains(c));
/// ```
#[must_use]
pub fn wedge<E: Element>(a: E, b: E, c: E) -> Option<E::Dual> {
    // Elements are defined up to scale: rescale so nothing over- or underflows.
    let (va, vb, vc) = (
        super::rescaled(a.vector()),
        super::rescaled(b.vector()),
        super::rescaled(c.vector()),
    );
    let k = wedge_vectors(va, vb, vc);
    let scale = va.length() * vb.length() * vc.length();
    if !(k.length() > DEPENDENCE_TOLERANCE * scale) {
        return None;
    }
    E::Dual::from_vector(k).ok()
}

/// The exact multilinear triple wedge K = A∧B∧C of three homogeneous
/// vectors, keeping their scales (the 4D cross product, [notes](crate::math) §1):
///
/// ```text
/// K·X = det[A, B, C, X]   for every X ∈ ℝ⁴,
/// K = (−det[A,B,C]₁₂₃, det[A,B,C]₀₂₃, −det[A,B,C]₀₁₃, det[A,B,C]₀₁₂)
/// ```
///
/// (subscripts: the rows kept in the 3×3 minor). K is linear in each input
/// and alternating: `wedge_homogeneous(λA, B, C) = λ·wedge_homogeneous(A, B, C)`
/// (exactly in floating point for λ a power of two), swapping two inputs
/// negates K, and K = 0 exactly when A, B, C are linearly dependent — a
/// zero K is returned as `Some(DVec4::ZERO)`, not as an error, since this
/// is algebra, not a construction. The vectors need not be valid elements
/// (zero is allowed).
///
/// Use it where the factor of K carries meaning: weights of frame
/// elements, ratios of determinants, the exact vector det[A, B, C, ·]. For
/// the plane through three points or the point of three planes use
/// [`wedge`], which rescales its inputs (immune to over- and underflow) and
/// reports near-dependence with a scale-free tolerance.
///
/// `None` when K (or one of its intermediate products) is not finite: a NaN
/// or infinite input, or an overflow (once the product of the three
/// inputs' largest moduli nears 1e308). Correspondingly, very small inputs
/// may underflow to a zero or subnormal K.
///
/// ```
/// use developable::{Plane, Point, wedge_homogeneous};
/// use glam::{DMat4, DVec3, DVec4};
/// let p = |x, y, z| Point::from_cartesian(DVec3::new(x, y, z)).unwrap().homogeneous();
/// let (a, b, c) = (p(1.0, 0.0, 0.0), p(0.0, 1.0, 0.0), p(0.0, 0.0, 1.0));
/// let k = wedge_homogeneous(a, b, c).unwrap();
/// // K·X is the determinant [A, B, C, X]: zero on the plane x + y + z = 1 …
/// let x = p(0.5, 0.25, 0.25);
/// assert!(k.dot(x).abs() < 1e-15);
/// assert!(Plane::from_homogeneous(k).unwrap().contains(Point::from_homogeneous(x).unwrap()));
/// // … and the volume form elsewhere: det[A, B, C, origin].
/// assert_eq!(k.dot(DVec4::W), DMat4::from_cols(a, b, c, DVec4::W).determinant());
/// // Linear in each input, unlike `wedge`.
/// assert_eq!(wedge_homogeneous(2.0 * a, b, c), Some(2.0 * k));
/// assert_eq!(wedge_homogeneous(b, a, c), Some(-k));
/// assert_eq!(wedge_homogeneous(a, b, a + b), Some(DVec4::ZERO));
/// assert_eq!(wedge_homogeneous(1e200 * a, b, 1e200 * c), None); // overflow
/// ```
#[must_use]
pub fn wedge_homogeneous(a: DVec4, b: DVec4, c: DVec4) -> Option<DVec4> {
    let k = wedge_vectors(a, b, c);
    k.is_finite().then_some(k)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Plane, Point};
    use glam::DMat4;

    #[test]
    fn wedge_is_the_determinant_form() {
        let a = DVec4::new(1.0, 2.0, -1.0, 0.5);
        let b = DVec4::new(0.0, 1.0, 3.0, 2.0);
        let c = DVec4::new(-2.0, 0.5, 1.0, 1.0);
        let k = wedge_vectors(a, b, c);
        for x in [
            DVec4::X,
            DVec4::Y,
            DVec4::Z,
            DVec4::W,
            DVec4::new(1.0, -3.0, 2.0, 0.7),
        ] {
            let det = DMat4::from_cols(a, b, c, x).determinant();
            assert!((k.dot(x) - det).abs() < 1e-12, "{} vs {det}", k.dot(x));
        }
        assert!(k.dot(a).abs() < 1e-12 && k.dot(b).abs() < 1e-12 && k.dot(c).abs() < 1e-12);
        assert!(wedge_vectors(a, b, a + b).length() < 1e-12);
    }

    #[test]
    fn homogeneous_wedge_is_multilinear() {
        let a = DVec4::new(1.0, 2.0, -1.0, 0.5);
        let b = DVec4::new(0.0, 1.0, 3.0, 2.0);
        let c = DVec4::new(-2.0, 0.5, 1.0, 1.0);
        let d = DVec4::new(0.3, -0.7, 0.2, 1.1);
        let k = wedge_homogeneous(a, b, c).unwrap();
        assert_eq!(k, wedge_vectors(a, b, c));
        for (l, m) in [(3.0, -0.25), (1e-5, 7.0)] {
            let lin = wedge_homogeneous(l * a + m * d, b, c).unwrap();
            let sum = l * k + m * wedge_homogeneous(d, b, c).unwrap();
            assert!((lin - sum).length() <= 1e-13 * (lin.length() + sum.length()));
            let lin = wedge_homogeneous(a, b, l * c + m * d).unwrap();
            let sum = l * k + m * wedge_homogeneous(a, b, d).unwrap();
            assert!((lin - sum).length() <= 1e-13 * (lin.length() + sum.length()));
        }
        assert_eq!(wedge_homogeneous(a, c, b), Some(-k));
        assert_eq!(wedge_homogeneous(c, a, b), Some(k));
        // The rescaling wedge gives the same element, not the same vector.
        let p = wedge(
            Point::from_homogeneous(4.0 * a).unwrap(),
            Point::from_homogeneous(b).unwrap(),
            Point::from_homogeneous(c).unwrap(),
        )
        .unwrap();
        assert!(p.coincides(Plane::from_homogeneous(k).unwrap()));
        assert!(p.homogeneous() != 4.0 * k);
        // Non-finite input or overflow: None, never a NaN or ∞ inside Some.
        assert_eq!(wedge_homogeneous(1e110 * a, 1e110 * b, 1e110 * c), None);
        let tiny = wedge_homogeneous(1e-110 * a, 1e-110 * b, 1e-110 * c).unwrap();
        assert!(tiny.is_finite() && tiny.length() < 1e-300);
        assert_eq!(wedge_homogeneous(DVec4::splat(f64::NAN), b, c), None);
        assert_eq!(
            wedge_homogeneous(DVec4::new(f64::INFINITY, 0.0, 0.0, 0.0), b, c),
            None
        );
        assert_eq!(wedge_homogeneous(DVec4::ZERO, b, c), Some(DVec4::ZERO));
        assert_eq!(wedge_homogeneous(DVec4::MAX, DVec4::MAX, DVec4::MIN), None);
    }
}
