//! The line of regression of a developable as a rational point curve
//! ([Pottmann & Farin 1995], §4; `MATH.md` §3).
//!
//! [Pottmann & Farin 1995]: https://doi.org/10.1016/0167-8396(94)00031-M

use super::products::{common_scale, join_spans, prefer_positive_weights, regression_vectors};
use crate::{BSplineCurve, BezierCurve, DualBSpline, DualBezier, Error, RationalCurve};

fn check_degree(m: usize) -> Result<(), Error> {
    super::products::check_product_degree(m, 3, 6)
}

impl DualBezier {
    /// The line of regression as a rational Bézier curve of degree 3m − 6:
    ///
    /// ```text
    /// R(t) = Σₗ B_l^{3m−6}(t)·R_l,
    /// R_l = Σ_{i+j+k=l} C(m−2,i)·C(m−2,j)·C(m−2,k)/C(3m−6,l) · Bᵢ*∧Bⱼ₊₁*∧Bₖ₊₂*
    /// ```
    ///
    /// R(t) is the common point of the three planes of the antepenultimate
    /// de Casteljau step (`MATH.md` §3), so R(t) =
    /// [`regression_point`](crate::PlaneCurve::regression_point)(t). For a
    /// cone every R(t) is the vertex (classify first: see
    /// [`PlaneCurve::classify`](crate::PlaneCurve::classify)). Errors for
    /// m < 3 (a dual quadratic is a cone: its regression "curve" is the
    /// single point B₀*∧B₁*∧B₂*) and when an Rₗ vanishes.
    ///
    /// ```
    /// use developable::{DualBezier, PointCurve};
    /// use glam::{DVec3, DVec4};
    /// // The osculating planes of the twisted cubic (t, t², t³).
    /// let u = DualBezier::try_new(vec![DVec4::new(0.0, 0.0, -1.0, 0.0), DVec4::new(0.0, 1.0, -1.0, 0.0),
    ///     DVec4::new(-1.0, 2.0, -1.0, 0.0), DVec4::new(-3.0, 3.0, -1.0, 1.0)]).unwrap();
    /// let r = u.line_of_regression().unwrap();
    /// let p = r.point(0.5).unwrap();
    /// assert!((p - DVec3::new(0.5, 0.25, 0.125)).length() < 1e-15);
    /// ```
    pub fn line_of_regression(&self) -> Result<BezierCurve, Error> {
        check_degree(self.degree())?;
        let mut r = regression_vectors(&common_scale(self.control_vectors()));
        prefer_positive_weights(&mut r);
        BezierCurve::try_new(r)
    }
}

impl DualBSpline {
    /// The line of regression as a rational B-spline of degree 3m − 6 over
    /// the clamped domain; R = U ∧ U′ ∧ U″ (up to a constant) is
    /// C^{m−μ−2} at a knot of multiplicity μ, which appears with
    /// multiplicity 2m − 4 + μ. Each span is the Bézier line of regression
    /// of the span divided by h³ (h: span length). Errors for m < 3 and
    /// for a knot with μ ≥ m − 1 (the point of regression jumps there:
    /// split the curve first).
    ///
    /// ```
    /// use developable::{DualBSpline, KnotVector, PlaneCurve, PointCurve, RationalCurve};
    /// use glam::DVec4;
    /// let planes = vec![DVec4::new(0.0, 0.0, -1.0, 0.0), DVec4::new(0.0, 1.0, -1.0, 0.0),
    ///     DVec4::new(-1.0, 2.0, -1.0, 0.0), DVec4::new(-3.0, 3.0, -1.0, 1.0),
    ///     DVec4::new(-4.0, 1.0, 0.5, 1.0)];
    /// let u = DualBSpline::try_new(KnotVector::clamped_uniform(3, 5).unwrap(), planes).unwrap();
    /// let r = u.line_of_regression().unwrap();
    /// let x = u.regression_point(0.7).unwrap().to_cartesian().unwrap();
    /// assert!((r.point(0.7).unwrap() - x).length() < 1e-12);
    /// ```
    pub fn line_of_regression(&self) -> Result<BSplineCurve, Error> {
        let m = self.degree();
        check_degree(m)?;
        let (a, b) = self.domain();
        for (value, mu) in self.knots().distinct() {
            if value > a && value < b && mu >= m - 1 {
                return Err(Error::KnotMultiplicity {
                    value,
                    max: m - 2,
                    found: mu,
                });
            }
        }
        join_spans(self, 3 * m - 6, |mu| 2 * m - 4 + mu, 3, regression_vectors)
    }
}
