//! Osculating conics of rational curves, and dually osculating quadratic
//! cones of developables ([Pottmann & Farin 1995], §3, eq. 4–5 and
//! Remark 3.1; [notes](crate::math) §2).
//!
//! [Pottmann & Farin 1995]: https://doi.org/10.1016/0167-8396(94)00031-M

use super::{MAX_DEGREE, RationalBSpline, RationalBezier, RationalCurve};
use crate::{Element, Error, Plane};

impl<E: Element> RationalBezier<E> {
    /// The special osculating conic at the start B₀ (eq. 4–5): the
    /// rational quadratic with homogeneous control vectors
    ///
    /// ```text
    /// B₀,  B₁,  (2(m − 1)/m)·B₂
    /// ```
    ///
    /// which has second-order contact with the curve at t = 0 (its frame
    /// point F̄₁ ∝ (m/(2(m−1)))·B₁ + B₂). For a curve of planes it is the
    /// special osculating quadratic cone along the first generator.
    /// Errors for degree 1.
    ///
    /// ```
    /// use developable::{BezierCurve, PointCurve};
    /// use glam::DVec3;
    /// let c = BezierCurve::from_weighted(&[DVec3::ZERO, DVec3::X, DVec3::new(2.0, 1.0, 0.0),
    ///     DVec3::new(2.0, 3.0, 1.0)], &[1.0, 2.0, 0.5, 1.0]).unwrap();
    /// let k = c.osculating_conic_at_start().unwrap();
    /// assert!((k.curvature(0.0).unwrap() - c.curvature(0.0).unwrap()).abs() < 1e-12);
    /// ```
    pub fn osculating_conic_at_start(&self) -> Result<RationalBezier<E>, Error> {
        let m = self.degree();
        if m < 2 {
            return Err(Error::Degree {
                min: 2,
                max: MAX_DEGREE,
                found: m,
            });
        }
        let b = self.control_vectors();
        let factor = 2.0 * (m - 1) as f64 / m as f64;
        RationalBezier::new(vec![b[0], b[1], factor * b[2]])
    }

    /// The special osculating conic at the end Bₘ: control vectors
    /// (2(m−1)/m)·`B_{m−2}`, `B_{m−1}`, `B_m` (the start conic of the reversed
    /// curve, traversed forwards), with contact at its parameter 1.
    ///
    /// ```
    /// use developable::{BezierCurve, PointCurve};
    /// use glam::DVec3;
    /// let c = BezierCurve::from_weighted(&[DVec3::ZERO, DVec3::X, DVec3::new(2.0, 1.0, 0.0),
    ///     DVec3::new(2.0, 3.0, 1.0)], &[1.0, 2.0, 0.5, 1.0]).unwrap();
    /// let k = c.osculating_conic_at_end().unwrap();
    /// assert!((k.curvature(1.0).unwrap() - c.curvature(1.0).unwrap()).abs() < 1e-12);
    /// ```
    pub fn osculating_conic_at_end(&self) -> Result<RationalBezier<E>, Error> {
        Ok(self.reversed().osculating_conic_at_start()?.reversed())
    }

    /// An osculating conic at the parameter t, with the contact point at
    /// its parameter 0 and running in the curve's direction: the special
    /// conic (eq. 4–5) at the start of the piece [t, t + ½] of the curve's
    /// polynomial (continued past 1 for t > ½; subdivision and Remark 3.1).
    /// The fixed piece length keeps the digits — a short piece has nearly
    /// equal control vectors — and makes the conic depend smoothly on t.
    ///
    /// ```
    /// use developable::{BezierCurve, PointCurve};
    /// use glam::DVec3;
    /// let c = BezierCurve::from_weighted(&[DVec3::ZERO, DVec3::X, DVec3::new(2.0, 1.0, 0.0),
    ///     DVec3::new(2.0, 3.0, 1.0)], &[1.0, 2.0, 0.5, 1.0]).unwrap();
    /// let k = c.osculating_conic(0.4).unwrap();
    /// assert!((k.point(0.0).unwrap() - c.point(0.4).unwrap()).length() < 1e-14);
    /// assert!((k.curvature(0.0).unwrap() - c.curvature(0.4).unwrap()).abs() < 1e-11);
    /// let k = c.osculating_conic(0.9).unwrap();
    /// assert!((k.point(0.0).unwrap() - c.point(0.9).unwrap()).length() < 1e-14);
    /// assert!((k.curvature(0.0).unwrap() - c.curvature(0.9).unwrap()).abs() < 1e-11);
    /// ```
    pub fn osculating_conic(&self, t: f64) -> Result<RationalBezier<E>, Error> {
        if !(0.0..=1.0).contains(&t) {
            return Err(Error::ParameterOutOfDomain {
                parameter: crate::Parameter::T,
                value: t,
                start: 0.0,
                end: 1.0,
            });
        }
        // The piece [t, t + ½] of the polynomial curve (continued past 1 for
        // t > ½): a fixed length keeps the digits (a short piece has nearly
        // equal control vectors) and makes the conic depend smoothly on t.
        let m = self.degree();
        let end = t + 0.5;
        let piece = (0..=m)
            .map(|i| self.blossom_with(|r| if r <= m - i { t } else { end }))
            .collect();
        RationalBezier::new(piece)?.osculating_conic_at_start()
    }
}

impl RationalBezier<Plane> {
    /// The osculating quadratic cone of the developable along the generator
    /// at t: the dual of the osculating conic, a dual quadratic (planes
    /// B₀*, B₁*, (2(m−1)/m)·B₂* of the piece starting at t), touching the
    /// surface to second order along that generator (§2, §4); see
    /// [`RationalBezier::osculating_conic`].
    ///
    /// ```
    /// use developable::{DualBezier, PlaneCurve, RationalCurve};
    /// use glam::DVec4;
    /// let u = DualBezier::new(vec![DVec4::new(0.0, 0.0, -1.0, 0.0), DVec4::new(0.0, 1.0, -1.0, 0.0),
    ///     DVec4::new(-1.0, 2.0, -1.0, 0.0), DVec4::new(-3.0, 3.0, -1.0, 1.0)]).unwrap();
    /// let cone = u.osculating_cone(0.3).unwrap();
    /// // Its vertex is the point of regression at t, and it shares the generator.
    /// let (v, r) = (cone.regression_point(0.0).unwrap(), u.regression_point(0.3).unwrap());
    /// assert!((v.to_cartesian().unwrap() - r.to_cartesian().unwrap()).length() < 1e-14);
    /// assert!(cone.generator(0.0).unwrap().coincides(u.generator(0.3).unwrap()));
    /// ```
    ///
    /// ```
    /// use developable::{DualBSpline, KnotVector, PlaneCurve, RationalCurve};
    /// use glam::DVec4;
    /// let u = DualBSpline::new(KnotVector::clamped_uniform(3, 5).unwrap(), vec![
    ///     DVec4::new(0.0, 0.0, -1.0, 0.0), DVec4::new(0.0, 1.0, -1.0, 0.0),
    ///     DVec4::new(-1.0, 2.0, -1.0, 0.0), DVec4::new(-3.0, 3.0, -1.0, 1.0),
    ///     DVec4::new(-4.0, 1.0, 0.5, 1.0)]).unwrap();
    /// let cone = u.osculating_cone(0.7).unwrap();
    /// assert!(cone.generator(0.0).unwrap().coincides(u.generator(0.7).unwrap()));
    /// ```
    pub fn osculating_cone(&self, t: f64) -> Result<RationalBezier<Plane>, Error> {
        self.osculating_conic(t)
    }
}

impl RationalBSpline<Plane> {
    /// The osculating quadratic cone along the generator at t (see
    /// [`RationalBezier::osculating_cone`]).
    pub fn osculating_cone(&self, t: f64) -> Result<RationalBezier<Plane>, Error> {
        self.osculating_conic(t)
    }
}

impl<E: Element> RationalBSpline<E> {
    /// The special osculating conic (for planes: quadratic cone) at t, from
    /// the Bézier piece of the span containing t; see
    /// [`RationalBezier::osculating_conic`]. Its parameter 0 is the
    /// contact point.
    ///
    /// ```
    /// use developable::{KnotVector, PointCurve, RationalBSpline};
    /// use glam::DVec3;
    /// let c = RationalBSpline::from_weighted(KnotVector::clamped_uniform(3, 5).unwrap(),
    ///     &[DVec3::ZERO, DVec3::X, DVec3::new(2.0, 1.0, 0.0), DVec3::new(2.0, 3.0, 1.0), DVec3::Z],
    ///     &[1.0, 2.0, 0.5, 1.0, 1.0]).unwrap();
    /// let k = c.osculating_conic(0.7).unwrap();
    /// assert!((k.curvature(0.0).unwrap() - c.curvature(0.7).unwrap()).abs() < 1e-10);
    /// ```
    pub fn osculating_conic(&self, t: f64) -> Result<RationalBezier<E>, Error> {
        let span = self.knots().span(t)?;
        let u = self.knots().knots();
        let (a, b) = (u[span], u[span + 1]);
        let piece = self.segment(a, b)?;
        let bezier = RationalBezier::new(piece.control_vectors().to_vec())?;
        bezier.osculating_conic((t - a) / (b - a))
    }
}
