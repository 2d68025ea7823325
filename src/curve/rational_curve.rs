//! The interface shared by rational Bézier and B-spline curves of points or
//! planes.

use glam::DVec4;

use super::{Level, roots};
use crate::projective::DEPENDENCE_TOLERANCE;
use crate::{Element, Error};

/// A rational curve over homogeneous elements ([notes](crate::math) §2):
///
/// ```text
/// C(t) = Σᵢ Nᵢᵐ(t)·Dᵢ,   t ∈ [a, b]
/// ```
///
/// with Bernstein polynomials (Bézier) or B-splines (B-spline) as Nᵢᵐ and
/// homogeneous 4-vectors Dᵢ that are points or planes. The required methods
/// are the two evaluation kernels; everything else is provided and serves
/// both element kinds. Evaluation never allocates.
///
/// ```
/// use developable::{Point, RationalBezier, RationalCurve};
/// use glam::{DVec3, DVec4};
/// // A quarter circle as a rational quadratic.
/// let w = std::f64::consts::FRAC_1_SQRT_2;
/// let c = RationalBezier::<Point>::from_weighted(
///     &[DVec3::X, DVec3::new(1.0, 1.0, 0.0), DVec3::Y], &[1.0, w, 1.0]).unwrap();
/// let p = c.eval(0.3).unwrap().to_cartesian().unwrap();
/// assert!((p.length() - 1.0).abs() < 1e-15);
/// ```
pub trait RationalCurve {
    /// Points or planes.
    type Element: Element;

    /// The degree m.
    ///
    /// ```
    /// use developable::{DualBezier, RationalCurve};
    /// use glam::DVec4;
    /// assert_eq!(DualBezier::new(vec![DVec4::X, DVec4::Y, DVec4::Z]).unwrap().degree(), 2);
    /// ```
    fn degree(&self) -> usize;

    /// The parameter domain [a, b] ([0, 1] for Bézier curves).
    ///
    /// ```
    /// use developable::{KnotVector, Plane, RationalBSpline, RationalCurve};
    /// let u = RationalBSpline::from_elements(KnotVector::clamped_uniform(1, 2).unwrap(), &[Plane::XY, Plane::YZ])
    ///     .unwrap().reparameterized(2.0, 5.0).unwrap();
    /// assert_eq!(u.domain(), (2.0, 5.0));
    /// ```
    fn domain(&self) -> (f64, f64);

    /// The homogeneous control vectors Dᵢ (normalized: the frame elements
    /// are Dᵢ + Dᵢ₊₁).
    ///
    /// ```
    /// use developable::{BezierCurve, RationalCurve};
    /// use glam::{DVec3, DVec4};
    /// let c = BezierCurve::from_weighted(&[DVec3::X, DVec3::Y], &[2.0, 1.0]).unwrap();
    /// assert_eq!(c.control_vectors(), &[DVec4::new(2.0, 0.0, 0.0, 2.0), DVec4::new(0.0, 1.0, 0.0, 1.0)]);
    /// ```
    fn control_vectors(&self) -> &[DVec4];

    /// Writes the homogeneous derivatives C⁽ʲ⁾(t), j = 0 … `out.len()` − 1,
    /// into `out` (orders above the degree are zero). Errors for t outside
    /// the domain.
    ///
    /// ```
    /// use developable::{BezierCurve, RationalCurve};
    /// use glam::{DVec3, DVec4};
    /// let c = BezierCurve::from_weighted(&[DVec3::ZERO, DVec3::X, DVec3::Y], &[1.0; 3]).unwrap();
    /// let mut d = [DVec4::ZERO; 3];
    /// c.derivatives_into(0.5, &mut d).unwrap();
    /// assert_eq!(d[1], DVec4::new(0.0, 1.0, 0.0, 0.0)); // 2·(B₂ − B₀)·½ + … = (0, 1, 0, 0)
    /// assert!(c.derivatives_into(2.0, &mut d).is_err());
    /// ```
    fn derivatives_into(&self, t: f64, out: &mut [DVec4]) -> Result<(), Error>;

    /// Writes level r (0 ≤ r ≤ m) of the de Casteljau / de Boor pyramid at
    /// t into `out[..m − r + 1]` and returns that length (errors for
    /// r > m or a short buffer). See [`RationalCurve::level`].
    ///
    /// ```
    /// use developable::{BezierCurve, RationalCurve};
    /// use glam::{DVec3, DVec4};
    /// let c = BezierCurve::from_weighted(&[DVec3::ZERO, DVec3::X, DVec3::Y], &[1.0; 3]).unwrap();
    /// let mut out = [DVec4::ZERO; 3];
    /// assert_eq!(c.level_into(0.5, 1, &mut out).unwrap(), 2);
    /// assert_eq!(out[0], DVec4::new(0.5, 0.0, 0.0, 1.0));
    /// assert!(c.level_into(0.5, 0, &mut out[..2]).is_err()); // needs three slots
    /// ```
    fn level_into(&self, t: f64, r: usize, out: &mut [DVec4]) -> Result<usize, Error>;

    /// Calls `visit(a, b, bezier)` for every non-empty span [a, b] of the
    /// domain with the span's Bézier control vectors (local parameter
    /// s = (t − a)/(b − a)), in order, without allocating.
    ///
    /// ```
    /// use developable::{KnotVector, Plane, RationalBSpline, RationalCurve};
    /// let u = RationalBSpline::from_elements(KnotVector::clamped_uniform(1, 3).unwrap(),
    ///     &[Plane::XY, Plane::YZ, Plane::ZX]).unwrap();
    /// let mut spans = Vec::new();
    /// u.visit_bezier_pieces(&mut |a, b, piece| spans.push((a, b, piece.len())));
    /// assert_eq!(spans, vec![(0.0, 0.5, 2), (0.5, 1.0, 2)]);
    /// ```
    fn visit_bezier_pieces(&self, visit: &mut dyn FnMut(f64, f64, &[DVec4]));

    /// The largest modulus of a control vector coordinate, max ‖Dᵢ‖∞: the
    /// scale of the curve's homogeneous values, used by the scale-free
    /// tolerances (the maximum norm cannot overflow).
    ///
    /// ```
    /// use developable::{BezierCurve, RationalCurve};
    /// use glam::DVec3;
    /// let c = BezierCurve::from_weighted(&[DVec3::new(1.0, -3.0, 0.0), DVec3::X], &[2.0, 1.0]).unwrap();
    /// assert_eq!(c.scale(), 6.0); // |2·(−3)|
    /// ```
    #[must_use]
    fn scale(&self) -> f64 {
        self.control_vectors()
            .iter()
            .map(|v| v.abs().max_element())
            .fold(0.0, f64::max)
    }

    /// The homogeneous value C(t) (it may be zero at a base point).
    ///
    /// ```
    /// use developable::{Plane, RationalBezier, RationalCurve};
    /// use glam::DVec4;
    /// let u = RationalBezier::<Plane>::new(vec![DVec4::X, DVec4::Y]).unwrap();
    /// assert_eq!(u.eval_homogeneous(0.5).unwrap(), DVec4::new(0.5, 0.5, 0.0, 0.0));
    /// assert!(u.eval_homogeneous(1.5).is_err());
    /// ```
    fn eval_homogeneous(&self, t: f64) -> Result<DVec4, Error> {
        let mut out = [DVec4::ZERO];
        self.derivatives_into(t, &mut out)?;
        Ok(out[0])
    }

    /// The element C(t). Errors outside the domain and at a base point
    /// (‖C(t)‖∞ ≤ τ·[`scale`](RationalCurve::scale), τ = [`DEPENDENCE_TOLERANCE`]).
    ///
    /// ```
    /// use developable::{BezierCurve, Error, RationalCurve};
    /// use glam::{DVec3, DVec4};
    /// let c = BezierCurve::from_weighted(&[DVec3::ZERO, DVec3::X], &[1.0, 1.0]).unwrap();
    /// assert_eq!(c.eval(0.5).unwrap().to_cartesian(), Some(DVec3::new(0.5, 0.0, 0.0)));
    /// // X and −X are the same point, but the curve between them passes through 0.
    /// let b = BezierCurve::new(vec![DVec4::W, -DVec4::W]).unwrap();
    /// assert_eq!(b.eval(0.5), Err(Error::BasePoint { t: 0.5 }));
    /// ```
    fn eval(&self, t: f64) -> Result<Self::Element, Error> {
        let v = self.eval_homogeneous(t)?;
        if !(v.abs().max_element() > DEPENDENCE_TOLERANCE * self.scale()) {
            return Err(Error::BasePoint { t });
        }
        Self::Element::from_vector(v)
    }

    /// The homogeneous derivative of the given order at t.
    ///
    /// ```
    /// use developable::{Point, RationalBezier, RationalCurve};
    /// use glam::DVec4;
    /// let c = RationalBezier::<Point>::new(vec![DVec4::W, DVec4::new(1.0, 0.0, 0.0, 1.0)]).unwrap();
    /// assert_eq!(c.derivative(0.7, 1).unwrap(), DVec4::new(1.0, 0.0, 0.0, 0.0));
    /// assert_eq!(c.derivative(0.7, 2).unwrap(), DVec4::ZERO);
    /// ```
    fn derivative(&self, t: f64, order: usize) -> Result<DVec4, Error> {
        if order <= super::MAX_DEGREE {
            let mut out = [DVec4::ZERO; super::MAX_DEGREE + 1];
            self.derivatives_into(t, &mut out[..=order])?;
            Ok(out[order])
        } else {
            self.derivatives_into(t, &mut [DVec4::ZERO])?;
            Ok(DVec4::ZERO)
        }
    }

    /// Evaluates the homogeneous values at many parameters into a caller's
    /// buffer of equal length, without allocating. Errors on a length
    /// mismatch or the first parameter outside the domain.
    ///
    /// ```
    /// use developable::{Point, RationalBezier, RationalCurve};
    /// use glam::DVec4;
    /// let c = RationalBezier::<Point>::new(vec![DVec4::W, DVec4::new(2.0, 0.0, 0.0, 1.0)]).unwrap();
    /// let mut out = [DVec4::ZERO; 3];
    /// c.eval_many(&[0.0, 0.5, 1.0], &mut out).unwrap();
    /// assert_eq!(out[1], DVec4::new(1.0, 0.0, 0.0, 1.0));
    /// ```
    fn eval_many(&self, ts: &[f64], out: &mut [DVec4]) -> Result<(), Error> {
        if ts.len() != out.len() {
            return Err(Error::BufferLength {
                expected: ts.len(),
                found: out.len(),
            });
        }
        for (o, &t) in out.iter_mut().zip(ts) {
            *o = self.eval_homogeneous(t)?;
        }
        Ok(())
    }

    /// Level r (0 ≤ r ≤ m) of the de Casteljau / de Boor pyramid at t:
    /// m − r + 1 vectors spanning, at r = m − 1, the tangent of a point
    /// curve or the generator of a plane curve, and at r = m − 2 its
    /// osculating plane or point of regression.
    ///
    /// ```
    /// use developable::{BezierCurve, RationalCurve};
    /// use glam::DVec3;
    /// let c = BezierCurve::from_weighted(&[DVec3::ZERO, DVec3::X, DVec3::Y], &[1.0; 3]).unwrap();
    /// assert_eq!(c.level(0.3, 0).unwrap().as_slice(), c.control_vectors());
    /// assert!(c.level(0.3, 3).is_err());
    /// ```
    fn level(&self, t: f64, r: usize) -> Result<Level, Error> {
        let mut data = [DVec4::ZERO; super::MAX_DEGREE + 1];
        let len = self.level_into(t, r, &mut data)?;
        Ok(Level::from_slice(&data[..len]))
    }

    /// The two vectors of the penultimate step (level m − 1): for points
    /// they span the tangent line, for planes the generator ([notes](crate::math) §2).
    ///
    /// ```
    /// use developable::{BezierCurve, RationalCurve};
    /// use glam::DVec3;
    /// let c = BezierCurve::from_weighted(&[DVec3::ZERO, DVec3::X, DVec3::Y], &[1.0; 3]).unwrap();
    /// // At t = 0 the penultimate points are the first two control points.
    /// let [a, b] = c.penultimate(0.0).unwrap();
    /// assert_eq!([a, b], [c.control_vectors()[0], c.control_vectors()[1]]);
    /// ```
    fn penultimate(&self, t: f64) -> Result<[DVec4; 2], Error> {
        let mut out = [DVec4::ZERO; 2];
        self.level_into(t, self.degree() - 1, &mut out)?;
        Ok(out)
    }

    /// The three vectors of the antepenultimate step (level m − 2): for
    /// points they span the osculating plane, for planes they meet in the
    /// point of regression. Errors for degree 1.
    ///
    /// ```
    /// use developable::{DualBezier, RationalCurve};
    /// use glam::DVec4;
    /// let u = DualBezier::new(vec![DVec4::X, DVec4::Y, DVec4::Z]).unwrap();
    /// assert_eq!(u.antepenultimate(1.0).unwrap(), [DVec4::X, DVec4::Y, DVec4::Z]);
    /// assert!(DualBezier::new(vec![DVec4::X, DVec4::Y]).unwrap().antepenultimate(0.5).is_err());
    /// ```
    fn antepenultimate(&self, t: f64) -> Result<[DVec4; 3], Error> {
        let m = self.degree();
        if m < 2 {
            return Err(Error::Degree {
                min: 2,
                max: super::MAX_DEGREE,
                found: m,
            });
        }
        let mut out = [DVec4::ZERO; 3];
        self.level_into(t, m - 2, &mut out)?;
        Ok(out)
    }

    /// The tangent at t: the line of the two elements of the penultimate
    /// de Casteljau / de Boor step ([notes](crate::math) §2–3) — for a curve of points
    /// their join, the tangent line ([`PointCurve::tangent_line`]); for a
    /// curve of planes their meet, the generator
    /// (`PlaneCurve::generator`). One algorithm for both kinds, by duality:
    ///
    /// ```text
    /// T(t) = A₀^{m−1}(t) ∨ A₁^{m−1}(t)   (points: join;  planes: meet)
    /// ```
    ///
    /// Errors ([`Error::Degenerate`] with [`Undefined::TangentLine`](crate::Undefined::TangentLine) or
    /// [`Undefined::Generator`](crate::Undefined::Generator)) where the two elements coincide.
    ///
    /// [`PointCurve::tangent_line`]: crate::PointCurve::tangent_line
    ///
    /// ```
    /// use developable::{BezierCurve, DualBezier, Plane, RationalCurve};
    /// use glam::{DVec3, DVec4};
    /// let c = BezierCurve::from_weighted(&[DVec3::ZERO, DVec3::X, DVec3::Y], &[1.0, 2.0, 1.0]).unwrap();
    /// assert!(c.tangent(0.3).unwrap().contains(c.eval(0.3).unwrap()));
    /// // Dually: the generator at t = 0 of a curve of planes is the line of its first two planes.
    /// let u = DualBezier::new(vec![DVec4::X, DVec4::Y, DVec4::new(0.0, 0.0, 1.0, -1.0)]).unwrap();
    /// let g = u.tangent(0.0).unwrap();
    /// assert!(g.lies_in(Plane::YZ) && g.lies_in(Plane::ZX));
    /// ```
    fn tangent(&self, t: f64) -> Result<crate::Line, Error> {
        let [a, b] = self.penultimate(t)?;
        let undefined = || Error::Degenerate {
            what: <Self::Element as crate::projective::Sealed>::TANGENT,
            t,
            u: None,
        };
        let a = Self::Element::from_vector(a).map_err(|_| undefined())?;
        let b = Self::Element::from_vector(b).map_err(|_| undefined())?;
        <Self::Element as crate::projective::Sealed>::line_of(a, b).ok_or_else(undefined)
    }

    /// The osculant at t: the dual element of the three elements of the
    /// antepenultimate step — for a curve of points the plane through
    /// them, the osculating plane; for a curve of planes their common
    /// point, the point of regression (a cone's vertex). One algorithm for
    /// both kinds, by duality:
    ///
    /// ```text
    /// O(t) = A₀^{m−2}(t) ∧ A₁^{m−2}(t) ∧ A₂^{m−2}(t)
    /// ```
    ///
    /// Errors for degree 1 and ([`Error::Degenerate`] with
    /// [`Undefined::OsculatingPlane`](crate::Undefined::OsculatingPlane) or [`Undefined::RegressionPoint`](crate::Undefined::RegressionPoint))
    /// where the three elements are dependent.
    ///
    /// ```
    /// use developable::{DualBezier, RationalCurve};
    /// use glam::{DVec3, DVec4};
    /// // D₀*, D₁*, D₂* meet in the first point of regression, (0, 0, 1).
    /// let u = DualBezier::new(vec![DVec4::X, DVec4::Y, DVec4::new(0.0, 0.0, 1.0, -1.0)]).unwrap();
    /// assert_eq!(u.osculant(0.0).unwrap().to_cartesian(), Some(DVec3::Z));
    /// ```
    fn osculant(&self, t: f64) -> Result<<Self::Element as Element>::Dual, Error> {
        let [a, b, c] = self.antepenultimate(t)?;
        let undefined = || Error::Degenerate {
            what: <Self::Element as crate::projective::Sealed>::OSCULANT,
            t,
            u: None,
        };
        let e = |v| Self::Element::from_vector(v).map_err(|_| undefined());
        crate::wedge(e(a)?, e(b)?, e(c)?).ok_or_else(undefined)
    }

    /// The frame element Fᵢ = Dᵢ + Dᵢ₊₁ of leg i, `None` when i is not a
    /// leg or the vector vanishes (the two elements coincide).
    ///
    /// ```
    /// use developable::{Point, RationalBezier, RationalCurve};
    /// use glam::{DVec3, DVec4};
    /// let c = RationalBezier::<Point>::from_weighted(&[DVec3::ZERO, DVec3::X], &[1.0, 3.0]).unwrap();
    /// let f = c.frame(0).unwrap().to_cartesian().unwrap();
    /// assert_eq!(f, DVec3::new(0.75, 0.0, 0.0)); // divides the leg 3 : 1
    /// assert!(c.frame(1).is_none());
    /// ```
    fn frame(&self, i: usize) -> Option<Self::Element> {
        let f = super::frame_elements::frame_vector(self.control_vectors(), i)?;
        Self::Element::from_vector(f).ok()
    }

    /// The first two control elements C₀, C₁ of a curve that continues
    /// this one with G¹ contact at its end (for planes: a developable
    /// joined along the last generator, [notes](crate::math) §3):
    ///
    /// ```text
    /// C₀ = Aₘ,   C₁ = Aₘ + ρ·(Aₘ − Aₘ₋₁),   ρ > 0
    /// ```
    ///
    /// with Aₘ₋₁, Aₘ the penultimate de Casteljau / de Boor vectors at the
    /// end (the last two control vectors of a clamped curve). ρ = m/m′ for
    /// degrees m, m′ and equal parameter lengths makes the join C¹. Errors
    /// for ρ ≤ 0 or not finite.
    ///
    /// ```
    /// use developable::{DualBezier, PlaneCurve, RationalCurve};
    /// use glam::DVec4;
    /// let u = DualBezier::new(vec![DVec4::new(1.0, 0.0, 0.2, -1.0),
    ///     DVec4::new(0.3, 1.0, 0.0, -1.0), DVec4::new(-1.0, 0.1, 0.4, -1.0)]).unwrap();
    /// let [c0, c1] = u.g1_continuation(1.0).unwrap();
    /// let v = DualBezier::new(vec![c0.homogeneous(), c1.homogeneous(), DVec4::Z]).unwrap();
    /// assert!(u.generator(1.0).unwrap().coincides(v.generator(0.0).unwrap()));
    /// ```
    fn g1_continuation(&self, ratio: f64) -> Result<[Self::Element; 2], Error> {
        super::continuity::g1_continuation(self, ratio)
    }

    /// The point λ of leg i of the projective control polygon ([notes](crate::math) §2,
    /// Fig. 1 of the paper): the segment of the line DᵢDᵢ₊₁ that contains
    /// the frame element,
    ///
    /// ```text
    /// Pᵢ(λ) = (1 − λ)·Dᵢ + λ·Dᵢ₊₁,   λ ∈ [0, 1],   Pᵢ(½) ∝ Fᵢ
    /// ```
    ///
    /// `None` for i not a leg, λ outside [0, 1] or a vanishing vector. For
    /// planes the legs are the sectors of pencils that form the complete dual
    /// control structure of a developable (Fig. 5).
    ///
    /// ```
    /// use developable::{Element, Point, RationalBezier, RationalCurve};
    /// use glam::{DVec3, DVec4};
    /// let c = RationalBezier::<Point>::from_weighted(&[DVec3::ZERO, DVec3::X], &[1.0, 3.0]).unwrap();
    /// assert!(c.leg_point(0, 0.5).unwrap().coincides(c.frame(0).unwrap()));
    /// assert_eq!(c.leg_point(0, 1.0).unwrap().to_cartesian(), Some(DVec3::X));
    /// assert!(c.leg_point(0, 1.5).is_none() && c.leg_point(1, 0.5).is_none());
    /// ```
    fn leg_point(&self, i: usize, lambda: f64) -> Option<Self::Element> {
        if !(0.0..=1.0).contains(&lambda) {
            return None;
        }
        let c = self.control_vectors();
        let (a, b) = (*c.get(i)?, *c.get(i + 1)?);
        let v = a.lerp(b, lambda);
        if !(v.abs().max_element()
            > DEPENDENCE_TOLERANCE * a.abs().max_element().max(b.abs().max_element()))
        {
            return None;
        }
        Self::Element::from_vector(v).ok()
    }

    /// The number of sign changes of `H·D₀, …, H·Dₙ` for a dual element H
    /// (a plane for a point curve, a point for a plane curve), skipping
    /// values with `|H·Dᵢ| ≤ τ·‖H‖‖Dᵢ‖`, τ = [`DEPENDENCE_TOLERANCE`].
    /// By the projective variation-diminishing property ([notes](crate::math) §2) it
    /// bounds the number of roots of `H·C(t)` inside the domain, whatever
    /// the signs of the weights.
    ///
    /// ```
    /// use developable::{Plane, Point, RationalBezier, RationalCurve};
    /// use glam::DVec4;
    /// let c = RationalBezier::<Point>::new(vec![
    ///     DVec4::new(0.0, 0.0, -1.0, 1.0), DVec4::new(1.0, 0.0, 2.0, 1.0),
    ///     DVec4::new(2.0, 0.0, -1.0, 1.0)]).unwrap();
    /// assert_eq!(c.sign_changes(Plane::XY), 2);
    /// assert_eq!(c.roots(Plane::XY).unwrap().len(), 2);
    /// ```
    fn sign_changes(&self, dual: <Self::Element as Element>::Dual) -> usize {
        // H is defined up to scale, the Dᵢ up to one common factor: rescale
        // both so that the products cannot over- or underflow.
        let h = crate::projective::rescaled(dual.vector());
        let hn = h.length();
        let common = self.scale();
        let values = self.control_vectors().iter().map(|d| {
            let d = *d / common;
            let s = h.dot(d);
            if s.abs() <= DEPENDENCE_TOLERANCE * hn * d.length() {
                0.0
            } else {
                s
            }
        });
        roots::count_sign_changes(values)
    }

    /// The parameters in the domain where the curve meets a dual element H
    /// (a point curve meets a plane; a developable's tangent plane passes
    /// through a point): the roots of `f(t) = H·C(t)`, sorted. Isolated by
    /// Bézier subdivision with Descartes' rule of signs on each span's
    /// Bernstein coefficients, then refined by safeguarded regula falsi to
    /// a few ulps; roots of even multiplicity are found to about √ε.
    /// `None` when f vanishes identically on a span (the curve, or a piece
    /// of it, lies in H). Coefficients below τ·‖H‖·‖bᵢ‖
    /// (τ = [`DEPENDENCE_TOLERANCE`]) count as zero.
    ///
    /// ```
    /// use developable::{Plane, Point, RationalBezier, RationalCurve};
    /// use glam::DVec3;
    /// let c = RationalBezier::<Point>::from_weighted(
    ///     &[DVec3::new(0.0, 0.0, -1.0), DVec3::new(1.0, 0.0, 3.0), DVec3::new(2.0, 0.0, -1.0)],
    ///     &[1.0, 1.0, 1.0]).unwrap();
    /// // z(t) = −(1−t)² + 6t(1−t) − t² vanishes at t = (4 ± √8)/8.
    /// let r = c.roots(Plane::XY).unwrap();
    /// assert!((r[0] - (4.0 - 8f64.sqrt()) / 8.0).abs() < 1e-15);
    /// assert!(c.roots(Plane::from_equation(1.0, 0.0, 0.0, 0.0).unwrap()).unwrap() == vec![0.0]);
    /// ```
    fn roots(&self, dual: <Self::Element as Element>::Dual) -> Option<Vec<f64>> {
        let h = crate::projective::rescaled(dual.vector());
        let hn = h.length();
        let common = self.scale();
        let mut out = Vec::new();
        let mut identically_zero = false;
        self.visit_bezier_pieces(&mut |a, b, piece| {
            let mut c = [0.0; super::MAX_DEGREE + 1];
            let mut scale = 0.0_f64;
            for (ci, d) in c.iter_mut().zip(piece) {
                let d = *d / common;
                let s = h.dot(d);
                let bound = hn * d.length();
                scale = scale.max(bound);
                *ci = if s.abs() <= DEPENDENCE_TOLERANCE * bound {
                    0.0
                } else {
                    s
                };
            }
            if !roots::bernstein_roots(&c[..piece.len()], a, b, scale, &mut out) {
                identically_zero = true;
            }
        });
        if identically_zero {
            return None;
        }
        out.sort_by(f64::total_cmp);
        let (a, b) = self.domain();
        let merge = 4.0 * f64::EPSILON * a.abs().max(b.abs()).max(b - a);
        out.dedup_by(|x, y| (*x - *y).abs() <= merge);
        Some(out)
    }
}
