//! The two forms of a rational curve, Bézier and B-spline, as one
//! interface: what the algorithms that build new curves from old ones
//! (sections, lines of regression, cones, conversions) need to return a
//! curve of the same form over the other kind of element.

use glam::DVec4;

use crate::{Element, Error, KnotVector, RationalBSpline, RationalBezier, RationalCurve};

pub(crate) mod sealed {
    /// Seals [`CurveForm`](super::CurveForm): Bézier and B-spline are the only forms.
    pub trait Sealed {}
    impl<E: crate::Element> Sealed for crate::RationalBezier<E> {}
    impl<E: crate::Element> Sealed for crate::RationalBSpline<E> {}
}

/// A rational curve in Bézier form ([`RationalBezier`]) or B-spline form
/// ([`RationalBSpline`]). A Bézier curve is the one-span B-spline over the
/// knots [0^{m+1}, 1^{m+1}], so every algorithm that builds a curve from a
/// curve is written once, span by span, and returns the same form:
/// [`CurveForm::With`]`<F>` is `RationalBezier<F>` for a Bézier curve and
/// `RationalBSpline<F>` for a B-spline. Sealed.
///
/// ```
/// use developable::{CurveForm, DualBezier, KnotVector};
/// use glam::DVec4;
/// let u = DualBezier::new(vec![DVec4::X, DVec4::Y, DVec4::Z]).unwrap();
/// assert_eq!(u.knot_vector(), KnotVector::bezier(2).unwrap());
/// ```
pub trait CurveForm: RationalCurve + Clone + sealed::Sealed {
    /// The same form with elements of kind `F`.
    type With<F: Element>: CurveForm<Element = F>;

    /// The knot vector: the curve's own for a B-spline, [0^{m+1}, 1^{m+1}]
    /// for a Bézier curve of degree m.
    ///
    /// ```
    /// use developable::{CurveForm, KnotVector, Plane, RationalBSpline};
    /// let k = KnotVector::clamped_uniform(2, 4).unwrap();
    /// let u = RationalBSpline::from_elements(k.clone(), &[Plane::XY, Plane::YZ, Plane::ZX, Plane::XY]).unwrap();
    /// assert_eq!(u.knot_vector(), k);
    /// ```
    fn knot_vector(&self) -> KnotVector;

    /// A curve of this form over `F` from a knot vector and raw control
    /// vectors (validated). For the Bézier form the knot vector must be a
    /// single clamped span over [0, 1]; it errors otherwise.
    ///
    /// ```
    /// use developable::{BezierCurve, CurveForm, DualBezier, KnotVector, Point};
    /// use glam::DVec4;
    /// let c = DualBezier::assemble::<Point>(KnotVector::bezier(1).unwrap(), vec![DVec4::W, DVec4::X]).unwrap();
    /// assert_eq!(c, BezierCurve::new(vec![DVec4::W, DVec4::X]).unwrap());
    /// assert!(DualBezier::assemble::<Point>(KnotVector::clamped_uniform(1, 3).unwrap(),
    ///     vec![DVec4::W; 3]).is_err());
    /// ```
    fn assemble<F: Element>(knots: KnotVector, control: Vec<DVec4>)
    -> Result<Self::With<F>, Error>;

    /// The blossom (polar form) `b(x₁, …, x_m)` of the curve (Remark 5.2):
    /// symmetric, affine in each argument, the curve on the diagonal, and
    /// the control vectors at the knots,
    ///
    /// ```text
    /// b(t, …, t) = C(t),   Bᵢ = b(0^{m−i}, 1^i) (Bézier),   Dᵢ = b(u_{i+1}, …, u_{i+m}) (B-spline)
    /// ```
    ///
    /// computed by de Casteljau's / de Boor's algorithm with the argument
    /// xᵣ in step r. A B-spline has one polynomial per span: this is the
    /// blossom of the piece on the span that contains the midpoint
    /// (min xᵣ + max xᵣ)/2 of the arguments, clamped to the domain (at an
    /// interior knot the span to its right, at the end the last span: the
    /// span evaluation uses, so the diagonal is the curve). For consecutive
    /// knots that span lies in the support of Dᵢ. To pick the span, use
    /// [`RationalBSpline::piece_blossom`](crate::RationalBSpline::piece_blossom).
    /// Any finite arguments are allowed (the piece's polynomial is
    /// continued). Errors: not exactly m arguments ([`Error::Count`] of
    /// [`Counted::BlossomArguments`](crate::Counted::BlossomArguments)), a
    /// non-finite argument ([`Error::InvalidArgument`]), an overflowing
    /// value ([`Error::NonFinite`]).
    ///
    /// ```
    /// use developable::prelude::*;
    /// use glam::DVec4;
    /// let c = BezierCurve::new(vec![DVec4::W, DVec4::new(1.0, 0.0, 0.0, 1.0),
    ///     DVec4::new(1.0, 2.0, 0.0, 2.0)]).unwrap();
    /// // Symmetric, the curve on the diagonal, the Bézier points at (0…0, 1…1).
    /// assert_eq!(c.blossom(&[0.2, 0.7]).unwrap(), c.blossom(&[0.7, 0.2]).unwrap());
    /// assert_eq!(c.blossom(&[0.4, 0.4]).unwrap(), c.eval_homogeneous(0.4).unwrap());
    /// assert_eq!(c.blossom(&[0.0, 1.0]).unwrap(), c.control_vectors()[1]);
    /// assert!(c.blossom(&[0.5]).is_err());
    /// ```
    fn blossom(&self, args: &[f64]) -> Result<DVec4, Error>;
}

impl<E: Element> CurveForm for RationalBezier<E> {
    type With<F: Element> = RationalBezier<F>;

    fn knot_vector(&self) -> KnotVector {
        KnotVector::bezier_of_valid_degree(self.degree())
    }

    fn assemble<F: Element>(
        knots: KnotVector,
        control: Vec<DVec4>,
    ) -> Result<RationalBezier<F>, Error> {
        let single = KnotVector::bezier(knots.degree())?;
        if knots != single {
            // Not the single span [0, 1]: the Bézier form cannot hold it.
            return Err(Error::NotBezierKnots {
                domain: knots.domain(),
                spans: knots.distinct().len().saturating_sub(1),
            });
        }
        if control.len() != knots.control_count() {
            return Err(Error::Count {
                what: crate::Counted::ControlElements,
                expected: knots.control_count(),
                found: control.len(),
            });
        }
        RationalBezier::new(control)
    }

    fn blossom(&self, args: &[f64]) -> Result<DVec4, Error> {
        super::blossom::bezier_blossom(self.control_vectors(), args)
    }
}

impl<E: Element> CurveForm for RationalBSpline<E> {
    type With<F: Element> = RationalBSpline<F>;

    fn knot_vector(&self) -> KnotVector {
        self.knots().clone()
    }

    fn assemble<F: Element>(
        knots: KnotVector,
        control: Vec<DVec4>,
    ) -> Result<RationalBSpline<F>, Error> {
        RationalBSpline::new(knots, control)
    }

    fn blossom(&self, args: &[f64]) -> Result<DVec4, Error> {
        super::blossom::bspline_blossom(self, args)
    }
}
