//! What only a curve of planes has: the generator and the point of the
//! line of regression ([Pottmann & Farin 1995], §4; [notes](crate::math) §3).
//!
//! [Pottmann & Farin 1995]: https://doi.org/10.1016/0167-8396(94)00031-M

use super::section::SectionLines;
use super::{CLASSIFICATION_TOLERANCE, Classification};
use crate::{CurveForm, Error, Line, Plane, Point};

/// The envelope geometry of a rational curve of planes U(t), i.e. of a
/// developable surface in dual form (implemented for every
/// [`RationalCurve`](crate::RationalCurve) of [`Plane`]s):
///
/// ```text
/// generator      g(t) = U₀^{m−1}(t) ∩ U₁^{m−1}(t)                 (penultimate step)
/// regression     r(t) = U₀^{m−2}(t) ∧ U₁^{m−2}(t) ∧ U₂^{m−2}(t)    (antepenultimate step)
/// ```
///
/// ```
/// use developable::{DualBezier, PlaneCurve, RationalCurve};
/// use glam::DVec4;
/// // Tangent planes of a cone with vertex at the origin.
/// let u = DualBezier::new(vec![DVec4::new(1.0, 0.0, -1.0, 0.0),
///     DVec4::new(0.0, 1.0, -1.0, 0.0), DVec4::new(-1.0, 0.0, -1.0, 0.0)]).unwrap();
/// let g = u.generator(0.5).unwrap();
/// assert!(g.lies_in(u.eval(0.5).unwrap()));
/// assert_eq!(u.regression_point(0.5).unwrap().to_cartesian(), Some(glam::DVec3::ZERO));
/// ```
pub trait PlaneCurve: CurveForm<Element = Plane> {
    /// The tangent plane U(t) (an alias of [`RationalCurve::eval`](crate::RationalCurve::eval)).
    ///
    /// ```
    /// use developable::{DualBezier, Plane, PlaneCurve};
    /// use glam::DVec4;
    /// let u = DualBezier::new(vec![DVec4::X, DVec4::Y]).unwrap();
    /// assert_eq!(u.tangent_plane(0.0).unwrap(), Plane::YZ);
    /// ```
    fn tangent_plane(&self, t: f64) -> Result<Plane, Error> {
        self.eval(t)
    }

    /// The generator (ruling) at t: the line of the two planes of the
    /// penultimate step, the plane-curve name of [`RationalCurve::tangent`](crate::RationalCurve::tangent).
    /// Errors where they coincide.
    ///
    /// ```
    /// use developable::{DualBezier, Plane, PlaneCurve};
    /// use glam::DVec4;
    /// // The first generator is the line of the first two control planes.
    /// let u = DualBezier::new(vec![DVec4::X, DVec4::Y, DVec4::new(0.0, 0.0, 1.0, -1.0)]).unwrap();
    /// let g = u.generator(0.0).unwrap();
    /// assert!(g.lies_in(Plane::YZ) && g.lies_in(Plane::ZX));
    /// ```
    fn generator(&self, t: f64) -> Result<Line, Error> {
        self.tangent(t)
    }

    /// The point of the line of regression at t: the common point of the
    /// three planes of the antepenultimate step (a cone's vertex; at
    /// infinity for a cylinder), the plane-curve name of
    /// [`RationalCurve::osculant`](crate::RationalCurve::osculant). Errors for degree 1 (a pencil of
    /// planes) and where the three planes share a line.
    ///
    /// ```
    /// use developable::{DualBezier, PlaneCurve};
    /// use glam::{DVec3, DVec4};
    /// // D₀*, D₁*, D₂* meet in the first point of regression: here (0, 0, 1).
    /// let u = DualBezier::new(vec![DVec4::X, DVec4::Y, DVec4::new(0.0, 0.0, 1.0, -1.0)]).unwrap();
    /// assert_eq!(u.regression_point(0.0).unwrap().to_cartesian(), Some(DVec3::Z));
    /// ```
    fn regression_point(&self, t: f64) -> Result<Point, Error> {
        self.osculant(t)
    }

    /// The kind of developable (plane, pencil, cone, cylinder, tangent
    /// surface) with the default [`CLASSIFICATION_TOLERANCE`]; see
    /// [`Classification`] for the scale-free measure.
    ///
    /// ```
    /// use developable::{DevelopableKind, DualBezier, PlaneCurve};
    /// use glam::{DVec3, DVec4};
    /// // Three tangent planes of the cylinder x² + y² = 1.
    /// let u = DualBezier::new(vec![DVec4::new(1.0, 0.0, 0.0, -1.0),
    ///     DVec4::new(1.0, 1.0, 0.0, -1.0), DVec4::new(0.0, 1.0, 0.0, -1.0)]).unwrap();
    /// match u.classify().kind {
    ///     DevelopableKind::Cylinder(d) => assert!(d.cross(DVec3::Z).length() < 1e-15),
    ///     k => panic!("{k:?}"),
    /// }
    /// ```
    fn classify(&self) -> Classification {
        super::classify(self, CLASSIFICATION_TOLERANCE, None)
    }

    /// [`PlaneCurve::classify`] with a caller's tolerance on the singular
    /// value ratios σₖ/σ₁.
    ///
    /// ```
    /// use developable::{DevelopableKind, DualBezier, PlaneCurve};
    /// use glam::DVec4;
    /// // Three planes through the z-axis, one tilted by 1e-7: a pencil within 1e-6.
    /// let u = DualBezier::new(vec![DVec4::X, DVec4::Y, DVec4::new(1.0, 1.0, 1e-7, 0.0)]).unwrap();
    /// assert!(matches!(u.classify_within(1e-6).kind, DevelopableKind::Pencil(_)));
    /// assert!(!matches!(u.classify().kind, DevelopableKind::Pencil(_)));
    /// ```
    fn classify_within(&self, tol: f64) -> Classification {
        super::classify(self, tol, None)
    }

    /// [`PlaneCurve::classify_within`] with the model's size (a length,
    /// e.g. the extent of the patch that will be used) as the normalizing
    /// length L of [`Classification`]: the planes count as passing through
    /// one point when they miss it by less than about τ·L, and a vertex
    /// farther than L/τ makes a cylinder.
    ///
    /// ```
    /// use developable::{DevelopableKind, DualBezier, PlaneCurve};
    /// use glam::DVec4;
    /// // Planes through (0, 0, 1), one of them missing it by 1e-9.
    /// let u = DualBezier::new(vec![DVec4::new(1.0, 0.0, 1.0, -1.0),
    ///     DVec4::new(0.0, 1.0, 1.0, -1.0), DVec4::new(-1.0, 0.0, 1.0, -1.0 + 1e-9),
    ///     DVec4::new(0.0, -1.0, 1.0, -1.0)]).unwrap();
    /// assert!(matches!(u.classify_with_size(1.0, 1e-6).kind, DevelopableKind::Cone(_)));
    /// assert_eq!(u.classify_with_size(1.0, 1e-12).kind, DevelopableKind::Tangent);
    /// ```
    fn classify_with_size(&self, size: f64, tol: f64) -> Classification {
        let size = (size > 0.0 && size.is_finite()).then_some(size);
        super::classify(self, tol, size)
    }

    /// A sufficient form of the convexity criterion of §4 (stricter than
    /// the paper's wording, see below): the part of the surface between the
    /// half-spaces bounded by α and β is convex if the control planes, the
    /// frame planes, α and β support a convex polyhedron Π in which every
    /// line Dᵢ* ∩ Dᵢ₊₁* contains an edge. Implemented on the normalized
    /// control vectors (so that every frame plane Fᵢ* = Dᵢ* + Dᵢ₊₁* is a
    /// support plane once its two control planes are): for an orientation
    /// of all control planes and of α and β, each line Dᵢ* ∩ Dᵢ₊₁* must keep
    /// a segment of positive length inside all other half-spaces, bounded
    /// by α at one end and β at the other (the edge crosses the strip).
    /// Sufficient, not necessary; `false` also for degenerate input (a line
    /// Dᵢ* ∩ Dᵢ₊₁* at infinity).
    ///
    /// ```
    /// use developable::{Bisector, DualBezier, FrameChoice, Plane, PlaneCurve, Point};
    /// use glam::DVec3;
    /// // A convex tent of three planes through the x-axis direction … between y = 0 and y = 1.
    /// let pl = |a, b, c, d| Plane::from_equation(a, b, c, d).unwrap();
    /// let planes = [pl(1.0, 0.0, 1.0, -1.0), pl(0.2, 0.0, 1.0, -1.2), pl(-1.0, 0.0, 1.0, -1.0)];
    /// let inside = Point::from_cartesian(DVec3::new(0.0, 0.5, 0.0)).unwrap();
    /// let convex = DualBezier::with_default_frames(&planes, &FrameChoice::Convex { inside }).unwrap();
    /// let (alpha, beta) = (Plane::ZX, pl(0.0, 1.0, 0.0, -1.0));
    /// assert!(convex.satisfies_convexity_criterion(alpha, beta));
    /// let other = DualBezier::with_default_frames(&planes, &FrameChoice::PerLeg(vec![Bisector::Difference, Bisector::Sum])).unwrap();
    /// assert!(!other.satisfies_convexity_criterion(alpha, beta));
    /// ```
    fn satisfies_convexity_criterion(&self, alpha: Plane, beta: Plane) -> bool {
        super::convexity_criterion(self.control_vectors(), alpha, beta)
    }

    /// The section with a plane γ: a rational point curve of degree 2m − 2
    /// lying in γ, in the same form as the developable (eq. 9–11):
    ///
    /// ```text
    /// C(t) = U_l(t) ∧ U_r(t) ∧ γ = Σₖ B_k^{2m−2}(t)·P_k(γ),
    /// P_k(γ) = 1/C(2m−2,k) · Σ_{i+j=k} C(m−1,i)·C(m−1,j) · Bᵢ*∧Bⱼ₊₁*∧γ
    /// ```
    ///
    /// where `U_l`, `U_r` are the two planes of the penultimate step, so
    /// C(t) is the point where the generator at t meets γ. A B-spline
    /// section C = U ∧ U′ ∧ γ / m is C^{m−μ−1} at a knot of multiplicity μ,
    /// which appears with multiplicity m − 1 + μ; each span is the Bézier
    /// section of its piece divided by the span length ([notes](crate::math) §4). The
    /// same code gives the cone over a point curve
    /// ([`PointCurveDevelopables::projecting_cone`](crate::PointCurveDevelopables::projecting_cone)).
    /// Errors for m < 2, for a knot of multiplicity m
    /// ([`Error::GeneratorJump`]; see
    /// [`DualBSpline::split_at_generator_jumps`](crate::DualBSpline::split_at_generator_jumps)),
    /// and where γ contains the first or last generator
    /// ([`Error::ReferenceContainsGenerator`] with
    /// [`ReferencePlane::Section`](crate::ReferencePlane::Section)).
    ///
    /// ```
    /// use developable::prelude::*;
    /// use glam::DVec4;
    /// let u = DualBezier::new(vec![DVec4::new(1.0, 0.0, 0.2, -1.0), DVec4::new(0.3, 1.0, 0.0, -1.0),
    ///     DVec4::new(-1.0, 0.1, 0.4, -1.0)]).unwrap();
    /// let c = u.section(Plane::XY).unwrap();
    /// assert_eq!(c.degree(), 2);
    /// let x = c.eval(0.3).unwrap();
    /// assert!(Plane::XY.contains(x) && u.generator(0.3).unwrap().contains(x));
    /// ```
    fn section(&self, gamma: Plane) -> Result<Self::With<Point>, Error> {
        super::products::tangent_wedge(self, gamma)
    }

    /// The dual form of the section with γ (the intersection property):
    /// its control lines γ ∩ Dᵢ* and frame lines γ ∩ Fᵢ*. Errors when γ is
    /// one of those planes.
    ///
    /// ```
    /// use developable::prelude::*;
    /// use glam::DVec4;
    /// let u = DualBezier::new(vec![DVec4::X, DVec4::Y]).unwrap();
    /// let lines = u.section_lines(Plane::XY).unwrap();
    /// assert_eq!((lines.control.len(), lines.frames.len()), (2, 1));
    /// assert!(lines.control[0].lies_in(Plane::XY) && lines.control[0].lies_in(Plane::YZ));
    /// ```
    fn section_lines(&self, gamma: Plane) -> Result<SectionLines, Error> {
        super::section::section_lines_of(self.control_vectors(), gamma)
    }

    /// The line of regression as a rational point curve of degree 3m − 6
    /// in the same form as the developable:
    ///
    /// ```text
    /// R(t) = Σₗ B_l^{3m−6}(t)·R_l,
    /// R_l = Σ_{i+j+k=l} C(m−2,i)·C(m−2,j)·C(m−2,k)/C(3m−6,l) · Bᵢ*∧Bⱼ₊₁*∧Bₖ₊₂*
    /// ```
    ///
    /// R(t) is the common point of the three planes of the antepenultimate
    /// step ([notes](crate::math) §3), so R(t) = [`regression_point`](PlaneCurve::regression_point)(t).
    /// A B-spline's R = U ∧ U′ ∧ U″ (up to a constant) is C^{m−μ−2} at a
    /// knot of multiplicity μ, which appears with multiplicity 2m − 4 + μ;
    /// each span is divided by h³. The same code gives the osculating
    /// planes of a point curve
    /// ([`PointCurveDevelopables::osculating_developable`](crate::PointCurveDevelopables::osculating_developable)).
    /// For a cone every R(t) is the vertex (classify first). Errors for
    /// m < 3 (a dual quadratic is a cone: its regression "curve" is the
    /// single point B₀*∧B₁*∧B₂*), for a knot with μ ≥ m − 1 (the point of
    /// regression jumps there: split the curve first) and when an Rₗ
    /// vanishes.
    ///
    /// ```
    /// use developable::prelude::*;
    /// use glam::{DVec3, DVec4};
    /// // The osculating planes of the twisted cubic (t, t², t³).
    /// let u = DualBezier::new(vec![DVec4::new(0.0, 0.0, -1.0, 0.0), DVec4::new(0.0, 1.0, -1.0, 0.0),
    ///     DVec4::new(-1.0, 2.0, -1.0, 0.0), DVec4::new(-3.0, 3.0, -1.0, 1.0)]).unwrap();
    /// let r = u.line_of_regression().unwrap();
    /// let p = r.point(0.5).unwrap();
    /// assert!((p - DVec3::new(0.5, 0.25, 0.125)).length() < 1e-15);
    /// ```
    fn line_of_regression(&self) -> Result<Self::With<Point>, Error> {
        super::products::osculating_wedge(self)
    }

    /// The parameter intervals [t₀, t₁] (sorted, disjoint) on which the
    /// patch between α and β contains the line of regression: the
    /// generator's point of regression R(t) lies strictly between its
    /// points A(t) ∈ α and B(t) ∈ β, where the surface folds back along a
    /// cuspidal edge. With Â, B̂ the Cartesian points, R̂ = (1 − u)·Â + u·B̂
    /// and
    ///
    /// ```text
    /// 0 < u < 1   ⇔   (α·R)(β·R)(α·B)(β·A)·w_A·w_B > 0
    /// ```
    ///
    /// a polynomial condition whose sign changes only at roots of the
    /// factors (degree ≤ 3m − 6), which are found per span by the crate's
    /// Bernstein root finder; each factor counts as zero below 1e-12 of its
    /// scale. Empty for cones and cylinders whose vertex lies outside the
    /// strip. Errors as
    /// [`ToTensorProduct::to_tensor_product`](crate::ToTensorProduct::to_tensor_product)
    /// for the inputs.
    ///
    /// ```
    /// use developable::prelude::*;
    /// use glam::DVec4;
    /// // The tangent surface of the twisted cubic (t, t², t³), t ∈ [0, 1]:
    /// // between x = −1 and x = 2 its line of regression (x = t) is inside the patch,
    /// // between x = 1.2 and x = 2 it is not (one smooth sheet).
    /// let u = DualBezier::new(vec![DVec4::new(0.0, 0.0, -1.0, 0.0), DVec4::new(0.0, 1.0, -1.0, 0.0),
    ///     DVec4::new(-1.0, 2.0, -1.0, 0.0), DVec4::new(-3.0, 3.0, -1.0, 1.0)]).unwrap();
    /// let x = |c: f64| Plane::from_equation(1.0, 0.0, 0.0, -c).unwrap();
    /// assert_eq!(u.cuspidal_intervals(x(-1.0), x(2.0)).unwrap(), [(0.0, 1.0)]);
    /// assert!(matches!(u.to_tensor_product(x(-1.0), x(2.0)), Err(Error::CuspidalEdge { .. })));
    /// assert!(u.cuspidal_intervals(x(1.2), x(2.0)).unwrap().is_empty());
    /// ```
    fn cuspidal_intervals(&self, alpha: Plane, beta: Plane) -> Result<Vec<(f64, f64)>, Error> {
        super::patch::cuspidal_intervals(self, alpha, beta)
    }
}

impl<C: CurveForm<Element = Plane>> PlaneCurve for C {}

#[cfg(test)]
mod tests {
    use glam::DVec4;

    use super::*;
    use crate::{DualBSpline, DualBezier, Element, KnotVector, RationalCurve, ReferencePlane};

    fn cubic() -> DualBezier {
        DualBezier::new(vec![
            DVec4::new(1.0, 0.0, 0.2, -1.0),
            DVec4::new(0.3, 1.0, 0.0, -1.0),
            DVec4::new(-1.0, 0.1, 0.4, -1.0),
            DVec4::new(-0.3, -1.0, 0.5, -1.2),
        ])
        .unwrap()
    }

    #[test]
    fn a_section_plane_through_an_end_generator_is_named() {
        let u = cubic();
        for (t, end) in [(0.0, 0), (1.0, 1)] {
            // A plane through the end generator other than the tangent plane.
            let g = u.generator(t).unwrap();
            let (p, q) = g.points();
            let off = crate::Point::from_cartesian(glam::DVec3::new(5.0, -3.0, 7.0)).unwrap();
            let gamma = crate::wedge(p, q, off).unwrap();
            let e = u.section(gamma).unwrap_err();
            assert_eq!(
                e,
                Error::ReferenceContainsGenerator {
                    t,
                    plane: ReferencePlane::Section
                },
                "end {end}"
            );
            assert!(
                e.to_string()
                    .contains("section plane contains the generator")
            );
        }
    }

    #[test]
    fn bezier_and_one_span_bspline_give_the_same_products() {
        let u = cubic();
        let b = DualBSpline::from_bezier(&u);
        assert_eq!(b.knot_vector(), KnotVector::bezier(3).unwrap());
        let beta = Plane::from_equation(0.0, 0.0, 1.0, -0.5).unwrap();
        let (s, t) = (u.section(beta).unwrap(), b.section(beta).unwrap());
        assert_eq!(s.control_vectors(), t.control_vectors());
        let (r, q) = (
            u.line_of_regression().unwrap(),
            b.line_of_regression().unwrap(),
        );
        assert_eq!(r.control_vectors(), q.control_vectors());
        let net =
            |c: &dyn Fn() -> Result<super::super::PatchNet, Error>| c().map(|p| (p.knots, p.net));
        let options = super::super::Conversion::default();
        assert_eq!(
            net(&|| super::super::patch_net(&u, Plane::XY, beta, &options)),
            net(&|| super::super::patch_net(&b, Plane::XY, beta, &options))
        );
    }

    #[test]
    fn generator_and_regression_point_are_the_generic_tangent_and_osculant() {
        let u = cubic();
        for t in [0.0, 0.3, 1.0] {
            assert!(u.generator(t).unwrap().coincides(u.tangent(t).unwrap()));
            assert!(
                u.regression_point(t)
                    .unwrap()
                    .coincides(u.osculant(t).unwrap())
            );
        }
        // A pencil has no point of regression.
        let pencil = DualBezier::new(vec![DVec4::X, DVec4::Y]).unwrap();
        assert!(matches!(
            pencil.regression_point(0.5),
            Err(Error::Degree { .. })
        ));
        // Two equal consecutive planes: no generator at t = 0.
        let flat = DualBezier::new(vec![DVec4::X, DVec4::X, DVec4::Y]).unwrap();
        assert_eq!(
            flat.generator(0.0).unwrap_err(),
            Error::Degenerate {
                what: crate::Undefined::Generator,
                t: 0.0,
                u: None
            }
        );
    }
}
