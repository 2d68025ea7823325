//! The developables a curve of points defines, by the same products that
//! give a developable's sections and line of regression (duality,
//! [Pottmann & Farin 1995], §2–4; [notes](crate::math) §3).
//!
//! [Pottmann & Farin 1995]: https://doi.org/10.1016/0167-8396(94)00031-M

use crate::{CurveForm, Error, Plane, Point};

/// Developables built from a rational curve of points (implemented for
/// every Bézier and B-spline curve of [`Point`]s): the dual statements of
/// [`PlaneCurve::section`](crate::PlaneCurve::section) and
/// [`PlaneCurve::line_of_regression`](crate::PlaneCurve::line_of_regression),
/// computed by the same code.
///
/// ```
/// use developable::prelude::*;
/// use glam::DVec3;
/// // The cone from the apex (0, 0, 1) over a unit quarter circle in z = 0.
/// let w = std::f64::consts::FRAC_1_SQRT_2;
/// let c = BezierCurve::from_weighted(&[DVec3::X, DVec3::new(1.0, 1.0, 0.0), DVec3::Y], &[1.0, w, 1.0]).unwrap();
/// let apex = Point::from_cartesian(DVec3::Z).unwrap();
/// let cone = c.projecting_cone(apex).unwrap();
/// assert!(cone.regression_point(0.4).unwrap().coincides(apex));
/// ```
pub trait PointCurveDevelopables: CurveForm<Element = Point> {
    /// The cone of planes from a point V over the curve, the dual of a
    /// planar section: the planes through V tangent to the curve,
    ///
    /// ```text
    /// U(t) = C(t) ∧ C′(t) ∧ V     (degree 2m − 2, the same Bézier points as eq. 10–11)
    /// ```
    ///
    /// a developable (a cone with vertex V) in the same form as the curve.
    /// Errors for m < 2, a knot of multiplicity m (the tangent jumps) and
    /// where V lies on the first or last tangent line (the dual of a section
    /// plane through an end generator, reported as
    /// [`Error::ReferenceContainsGenerator`] with
    /// [`ReferencePlane::Section`](crate::ReferencePlane::Section)).
    ///
    /// ```
    /// use developable::prelude::*;
    /// use glam::DVec3;
    /// let c = BezierCurve::from_weighted(&[DVec3::X, DVec3::new(1.0, 1.0, 0.0), DVec3::Y], &[1.0; 3]).unwrap();
    /// let v = Point::from_cartesian(DVec3::new(0.0, 0.0, 2.0)).unwrap();
    /// let cone = c.projecting_cone(v).unwrap();
    /// // The tangent plane at t contains the vertex and the curve's tangent line.
    /// let (plane, line) = (cone.eval(0.3).unwrap(), c.tangent_line(0.3).unwrap());
    /// assert!(plane.contains(v) && line.lies_in(plane));
    /// ```
    fn projecting_cone(&self, vertex: Point) -> Result<Self::With<Plane>, Error> {
        super::products::tangent_wedge(self, vertex)
    }

    /// The osculating planes of a space curve as a curve of planes: the
    /// dual description of its tangent developable (the surface of its
    /// tangent lines), whose line of regression is the curve itself,
    ///
    /// ```text
    /// U(t) ∝ C(t) ∧ C′(t) ∧ C″(t)     (degree 3m − 6)
    /// ```
    ///
    /// in the same form as the curve. Errors for m < 3 (a conic is planar),
    /// for a knot of multiplicity ≥ m − 1 and where an osculating plane is
    /// undefined at a Bézier point (a zero vector).
    ///
    /// ```
    /// use developable::prelude::*;
    /// use glam::DVec3;
    /// // The twisted cubic (t, t², t³): its osculating developable has it as line of regression.
    /// let c = BezierCurve::from_weighted(&[DVec3::ZERO, DVec3::new(1.0 / 3.0, 0.0, 0.0),
    ///     DVec3::new(2.0 / 3.0, 1.0 / 3.0, 0.0), DVec3::ONE], &[1.0; 4]).unwrap();
    /// let u = c.osculating_developable().unwrap();
    /// let r = u.regression_point(0.5).unwrap().to_cartesian().unwrap();
    /// assert!((r - DVec3::new(0.5, 0.25, 0.125)).length() < 1e-14);
    /// ```
    fn osculating_developable(&self) -> Result<Self::With<Plane>, Error> {
        super::products::osculating_wedge(self)
    }
}

impl<C: CurveForm<Element = Point>> PointCurveDevelopables for C {}

#[cfg(test)]
mod tests {
    use glam::{DVec3, DVec4};

    use super::*;
    use crate::{
        BSplineCurve, BezierCurve, Element, KnotVector, PlaneCurve, PointCurve, RationalCurve,
    };

    #[test]
    fn the_projecting_cone_is_tangent_along_the_curve_and_has_its_vertex() {
        let c = BSplineCurve::from_weighted(
            KnotVector::clamped_uniform(3, 5).unwrap(),
            &[
                DVec3::ZERO,
                DVec3::X,
                DVec3::new(2.0, 1.0, 0.5),
                DVec3::new(2.0, 3.0, 1.0),
                DVec3::new(0.0, 4.0, 2.0),
            ],
            &[1.0, 2.0, 0.5, 1.0, 1.5],
        )
        .unwrap();
        let v = Point::from_cartesian(DVec3::new(-1.0, -2.0, 5.0)).unwrap();
        let cone = c.projecting_cone(v).unwrap();
        assert_eq!(cone.degree(), 4);
        for t in [0.0, 0.2, 0.5, 0.77, 1.0] {
            let plane: Plane = cone.eval(t).unwrap();
            assert!(plane.contains(v), "t = {t}");
            assert!(c.tangent_line(t).unwrap().lies_in(plane), "t = {t}");
            assert!(cone.regression_point(t).unwrap().coincides(v), "t = {t}");
        }
    }

    #[test]
    fn the_osculating_developable_has_the_curve_as_line_of_regression() {
        // A rational cubic space curve (weights ≠ 1).
        let c = BezierCurve::from_weighted(
            &[
                DVec3::ZERO,
                DVec3::new(1.0, 0.0, 0.0),
                DVec3::new(1.0, 1.0, 0.0),
                DVec3::new(1.0, 1.0, 1.0),
            ],
            &[1.0, 0.7, 1.3, 1.0],
        )
        .unwrap();
        let u = c.osculating_developable().unwrap();
        assert_eq!(u.degree(), 3);
        for t in [0.0, 0.4, 1.0] {
            assert!(u.regression_point(t).unwrap().coincides(c.eval(t).unwrap()));
            assert!(
                u.generator(t)
                    .unwrap()
                    .coincides(c.tangent_line(t).unwrap())
            );
            assert!(u.eval(t).unwrap().coincides(c.osculating_plane(t).unwrap()));
        }
        // A conic is planar: degree 2 has no osculating developable.
        let conic = BezierCurve::new(vec![
            DVec4::W,
            DVec4::new(1.0, 0.0, 0.0, 1.0),
            DVec4::new(1.0, 1.0, 0.0, 1.0),
        ])
        .unwrap();
        assert!(matches!(
            conic.osculating_developable(),
            Err(Error::Degree { .. })
        ));
    }
}
