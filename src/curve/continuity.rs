//! G¹ joins and the order of geometric contact of two curves at a common
//! element — for curves of planes, of two developables along a common
//! generator ([Pottmann & Farin 1995], §2 and §4; [notes](crate::math) §3).
//!
//! [Pottmann & Farin 1995]: https://doi.org/10.1016/0167-8396(94)00031-M

use glam::{DVec3, DVec4};

use crate::curve::cartesian_from_homogeneous;
use crate::projective::DEPENDENCE_TOLERANCE;
use crate::{Element, Error, INCIDENCE_TOLERANCE, RationalCurve, projective_distance};

/// The order of geometric contact at a joint.
///
/// For curves of planes (developables) G⁰ is a common tangent plane,
/// G¹ adds the common generator (one tangent plane along it), G² the
/// same osculating quadratic cones (§2: "agreement of the set of
/// osculating cones at the common generator").
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Continuity {
    /// The curves do not meet at the joint.
    None,
    /// A common element (point; tangent plane).
    G0,
    /// Also a common tangent (tangent line; generator).
    G1,
    /// Also second-order contact (osculating conics; osculating cones).
    G2,
}

/// The order of geometric contact between the end of `first` and the
/// start of `second`, two curves of the same kind (points or planes).
///
/// Contact of order k is projectively invariant, and by duality the same
/// for a curve of planes as for the curve of points with the same
/// vectors. The test maps the joint to a finite point of an affine chart
/// (the coordinate of largest modulus becomes the weight), then compares,
/// with the scale-free tolerance [`INCIDENCE_TOLERANCE`]:
///
/// ```text
/// G⁰: X(1) ∝ Y(0);   G¹: equal unit tangents c′/‖c′‖ (same sense);
/// G²: equal curvature vectors  k = (c″ − (c″·T)T)/‖c′‖²
/// ```
///
/// (regular joints only: where X′ ∥ X the result stops at G⁰; the G¹
/// test also asks for the same sense of traversal, so a fold is G⁰).
///
/// ```
/// use developable::{Continuity, DualBezier, RationalCurve, geometric_continuity};
/// use glam::DVec4;
/// let u = DualBezier::new(vec![DVec4::new(1.0, 0.0, 0.2, -1.0),
///     DVec4::new(0.3, 1.0, 0.0, -1.0), DVec4::new(-1.0, 0.1, 0.4, -1.0)]).unwrap();
/// let (a, b) = u.split(0.4).unwrap();
/// assert_eq!(geometric_continuity(&a, &b), Continuity::G2);
/// let [c0, c1] = a.g1_continuation(2.0).unwrap();
/// let v = DualBezier::new(vec![c0.homogeneous(), c1.homogeneous(), DVec4::new(0.0, 0.0, 1.0, -3.0)]).unwrap();
/// assert_eq!(geometric_continuity(&a, &v), Continuity::G1);
/// ```
pub fn geometric_continuity<A, B>(first: &A, second: &B) -> Continuity
where
    A: RationalCurve + ?Sized,
    B: RationalCurve<Element = A::Element> + ?Sized,
{
    let mut x = [DVec4::ZERO; 3];
    let mut y = [DVec4::ZERO; 3];
    if first.derivatives_into(first.domain().1, &mut x).is_err()
        || second.derivatives_into(second.domain().0, &mut y).is_err()
    {
        return Continuity::None;
    }
    if !(projective_distance(x[0], y[0]) <= INCIDENCE_TOLERANCE) {
        return Continuity::None;
    }
    // Regular joints only: X′ ∦ X (scale-free, independent of the
    // parameter's scale).
    let regular = |h: &[DVec4; 3]| projective_distance(h[0], h[1]) > DEPENDENCE_TOLERANCE;
    if !(regular(&x) && regular(&y)) {
        return Continuity::G0;
    }
    // Chart: make the largest coordinate of the joint the weight.
    let k = (0..4)
        .max_by(|&i, &j| x[0][i].abs().total_cmp(&x[0][j].abs()))
        .unwrap_or(3);
    let chart = |v: DVec4| {
        let mut a = v.to_array();
        a.swap(k, 3);
        DVec4::from_array(a)
    };
    // Each jet divided by its own largest modulus (one factor per curve,
    // which leaves its geometry unchanged), so nothing overflows.
    let jet = |h: [DVec4; 3]| {
        let scale = h[0].abs().max_element();
        cartesian_from_homogeneous([
            chart(h[0] / scale),
            chart(h[1] / scale),
            chart(h[2] / scale),
            DVec4::ZERO,
        ])
    };
    let (Some(cx), Some(cy)) = (jet(x), jet(y)) else {
        return Continuity::G0;
    };
    let tangent = |c: &[DVec3; 4]| {
        let s = c[1].length();
        (s > 0.0 && s.is_finite()).then(|| c[1] / s)
    };
    let (Some(tx), Some(ty)) = (tangent(&cx), tangent(&cy)) else {
        return Continuity::G0;
    };
    // The same tangent line traversed the same way (a fold, where the
    // second curve turns back, is not a smooth join).
    if !(tx.cross(ty).length() <= INCIDENCE_TOLERANCE && tx.dot(ty) > 0.0) {
        return Continuity::G0;
    }
    let curvature = |c: &[DVec3; 4], t: DVec3| {
        let d2 = c[2] - c[2].dot(t) * t;
        d2 / c[1].length_squared()
    };
    let (kx, ky) = (curvature(&cx, tx), curvature(&cy, ty));
    let scale = 1.0 + kx.length().max(ky.length());
    if (kx - ky).length() <= INCIDENCE_TOLERANCE * scale {
        Continuity::G2
    } else {
        Continuity::G1
    }
}

/// The G¹ continuation of a curve's end ([notes](crate::math) §3): the first two
/// control elements C₀, C₁ of a following curve that meets this one with a
/// common tangent (for planes: a common generator and tangent plane),
///
/// ```text
/// C₀ = Aₘ,   C₁ = Aₘ + ρ·(Aₘ − Aₘ₋₁),   ρ > 0
/// ```
///
/// with Aₘ₋₁, Aₘ the two vectors of the penultimate step at the end of
/// the domain (the last two control vectors of a clamped curve). ρ = m/m′
/// (degrees m and m′, equal parameter lengths) gives a C¹ join; any ρ > 0
/// a G¹ join.
pub(crate) fn g1_continuation<C: RationalCurve + ?Sized>(
    curve: &C,
    ratio: f64,
) -> Result<[C::Element; 2], Error> {
    if !(ratio > 0.0 && ratio.is_finite()) {
        return Err(Error::InvalidArgument {
            what: crate::Argument::ContinuationRatio,
            value: ratio,
        });
    }
    let [a, b] = curve.penultimate(curve.domain().1)?;
    let c1 = b + ratio * (b - a);
    Ok([C::Element::from_vector(b)?, C::Element::from_vector(c1)?])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{BezierCurve, DualBezier};

    #[test]
    fn contact_orders_of_point_curves() {
        let c = BezierCurve::from_weighted(
            &[
                DVec3::ZERO,
                DVec3::X,
                DVec3::new(2.0, 1.0, 0.0),
                DVec3::new(2.0, 3.0, 1.0),
            ],
            &[1.0, 2.0, 0.5, 1.0],
        )
        .unwrap();
        let (a, b) = c.split(0.3).unwrap();
        assert_eq!(geometric_continuity(&a, &b), Continuity::G2);
        assert_eq!(geometric_continuity(&b, &a), Continuity::None);
        // Same point and tangent, other curvature: G¹.
        let [c0, c1] = a.g1_continuation(1.0).unwrap();
        let d = BezierCurve::new(vec![
            c0.homogeneous(),
            c1.homogeneous(),
            DVec4::new(5.0, 0.0, 0.0, 1.0),
        ])
        .unwrap();
        assert_eq!(geometric_continuity(&a, &d), Continuity::G1);
        // The osculating conic continues with G².
        let conic = c.osculating_conic(0.3).unwrap();
        assert_eq!(geometric_continuity(&a, &conic), Continuity::G2);
    }

    #[test]
    fn developables_join_along_a_generator() {
        let u = DualBezier::new(vec![
            DVec4::new(1.0, 0.0, 0.2, -1.0),
            DVec4::new(0.3, 1.0, 0.0, -1.0),
            DVec4::new(-1.0, 0.1, 0.4, -1.0),
            DVec4::new(-0.3, -1.0, 0.5, -1.2),
        ])
        .unwrap();
        let [c0, c1] = g1_continuation(&u, 1.0).unwrap();
        let v = DualBezier::new(vec![
            c0.homogeneous(),
            c1.homogeneous(),
            DVec4::new(0.0, 0.5, 1.0, -2.0),
        ])
        .unwrap();
        use crate::PlaneCurve;
        assert!(
            u.generator(1.0)
                .unwrap()
                .coincides(v.generator(0.0).unwrap())
        );
        assert_eq!(geometric_continuity(&u, &v), Continuity::G1);
        assert!(g1_continuation(&u, -1.0).is_err());
        assert!(g1_continuation(&u, f64::NAN).is_err());
    }
}
