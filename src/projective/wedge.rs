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
/// are linearly dependent. `MATH.md` §1.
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
/// (principle of duality, `MATH.md` §1).
///
/// ```text
/// K = A∧B∧C,   K·X = det[A, B, C, X]
/// ```
///
/// so K is incident with A, B and C. Returns `None` when the three are
/// dependent within [`DEPENDENCE_TOLERANCE`], i.e.
/// `‖K‖ ≤ τ·‖A‖‖B‖‖C‖` (collinear points, planes through a common line).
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
    E::Dual::try_from_vector(k).ok()
}

#[cfg(test)]
mod tests {
    use super::*;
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
}
