//! Rational B-spline curves of points or planes ([Pottmann & Farin 1995], §3).
//!
//! [Pottmann & Farin 1995]: https://doi.org/10.1016/0167-8396(94)00031-M

use crate::error::Counted;
use std::marker::PhantomData;

use glam::{DVec3, DVec4};

use super::kernel::{MAX_DEGREE, Scratch, bspline_derivatives, de_boor_steps, with_copy};
use super::{KnotVector, RationalBezier, RationalCurve};
use crate::error::check_homogeneous;
use crate::{Element, Error, Plane, Point, Projectivity};

/// A rational B-spline curve of degree m over homogeneous elements,
///
/// ```text
/// C(t) = Σᵢ Nᵢᵐ(t)·Dᵢ,   t ∈ [u_m, u_{n+1}]
/// ```
///
/// over a validated [`KnotVector`] (clamped or not), with `E` = [`Point`]
/// or [`Plane`] (a dual B-spline developable). Evaluation is de Boor's
/// algorithm on the homogeneous vectors.
///
/// ```
/// use developable::{KnotVector, Point, RationalBSpline, RationalCurve};
/// use glam::DVec3;
/// let knots = KnotVector::clamped_uniform(2, 4).unwrap();
/// let pts = [DVec3::ZERO, DVec3::X, DVec3::new(1.0, 1.0, 0.0), DVec3::Y];
/// let c = RationalBSpline::<Point>::from_weighted(knots, &pts, &[1.0; 4]).unwrap();
/// assert_eq!(c.eval(0.0).unwrap().to_cartesian(), Some(DVec3::ZERO));
/// assert_eq!(c.eval(1.0).unwrap().to_cartesian(), Some(DVec3::Y));
/// ```
///
/// # Serialized form (feature `serde`)
///
/// One JSON schema for every curve of the crate, of points or planes, and
/// for the input of the `convert` example:
///
/// ```text
/// {"degree": m, "knots": [u₀, …], "control": [[x, y, z, w] or [a, b, c, d], …]}
/// ```
///
/// The control vectors are the normalized homogeneous vectors as stored
/// (their signs and scales are weights: see [the notes](crate::math), §8).
/// A [`RationalBezier`] has the same form without `"knots"`. Reading
/// validates like [`RationalBSpline::new`].
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(try_from = "RawBSpline", into = "RawBSpline", bound = "")
)]
pub struct RationalBSpline<E: Element> {
    knots: KnotVector,
    control: Vec<DVec4>,
    kind: PhantomData<E>,
}

/// The serialized form of a [`RationalBSpline`] (see the type's docs):
/// `{"degree": m, "knots": [...], "control": [[x, y, z, w], ...]}`.
#[cfg(feature = "serde")]
#[derive(serde::Serialize, serde::Deserialize)]
struct RawBSpline {
    degree: usize,
    knots: Vec<f64>,
    control: Vec<DVec4>,
}

#[cfg(feature = "serde")]
impl<E: Element> TryFrom<RawBSpline> for RationalBSpline<E> {
    type Error = Error;
    fn try_from(r: RawBSpline) -> Result<Self, Error> {
        RationalBSpline::new(KnotVector::new(r.degree, r.knots)?, r.control)
    }
}

#[cfg(feature = "serde")]
impl<E: Element> From<RationalBSpline<E>> for RawBSpline {
    fn from(c: RationalBSpline<E>) -> RawBSpline {
        RawBSpline {
            degree: c.knots.degree(),
            knots: c.knots.knots().to_vec(),
            control: c.control,
        }
    }
}

/// One Bézier piece of a B-spline ([`RationalBSpline::bezier_segments`]):
/// the curve on the span [start, end], in the local parameter
/// s = (t − start)/(end − start).
#[derive(Clone, Debug, PartialEq)]
pub struct BezierSegment<E: Element> {
    /// Start of the span.
    pub start: f64,
    /// End of the span.
    pub end: f64,
    /// The curve on the span, over s ∈ [0, 1].
    pub curve: RationalBezier<E>,
}

/// A rational B-spline curve of points (a NURBS curve).
pub type BSplineCurve = RationalBSpline<Point>;
/// A rational B-spline curve of planes: a dual B-spline developable. The
/// signs of the control planes' vectors act as weights, as for
/// [`DualBezier`](crate::DualBezier) (see its "Orientation of planes").
pub type DualBSpline = RationalBSpline<Plane>;

impl<E: Element> RationalBSpline<E> {
    /// A curve from a knot vector and n + 1 homogeneous control vectors
    /// (normalized). Errors on a count mismatch, a zero or non-finite
    /// vector.
    ///
    /// ```
    /// use developable::{Counted, Error, KnotVector, Plane, RationalBSpline};
    /// use glam::DVec4;
    /// let knots = KnotVector::clamped_uniform(2, 4).unwrap();
    /// assert_eq!(RationalBSpline::<Plane>::new(knots, vec![DVec4::X; 3]).unwrap_err(),
    ///     Error::Count { what: Counted::ControlElements, expected: 4, found: 3 });
    /// ```
    pub fn new(knots: KnotVector, control: Vec<DVec4>) -> Result<Self, Error> {
        if control.len() != knots.control_count() {
            return Err(Error::Count {
                what: Counted::ControlElements,
                expected: knots.control_count(),
                found: control.len(),
            });
        }
        for (i, v) in control.iter().enumerate() {
            check_homogeneous(*v, i)?;
        }
        Ok(RationalBSpline {
            knots,
            control,
            kind: PhantomData,
        })
    }

    /// A curve whose control vectors are the elements' vectors as given.
    ///
    /// ```
    /// use developable::{KnotVector, Plane, RationalBSpline, RationalCurve};
    /// let u = RationalBSpline::from_elements(KnotVector::clamped_uniform(1, 3).unwrap(),
    ///     &[Plane::XY, Plane::YZ, Plane::ZX]).unwrap();
    /// assert_eq!(u.eval(0.5).unwrap(), Plane::YZ); // interpolates the middle plane at its knot
    /// ```
    pub fn from_elements(knots: KnotVector, elements: &[E]) -> Result<Self, Error> {
        Self::new(knots, elements.iter().map(|e| e.vector()).collect())
    }

    /// A curve from control elements given up to scale and one frame
    /// element per leg ([notes](crate::math) §2), see
    /// [`RationalBezier::from_frames`].
    ///
    /// ```
    /// use developable::{Element, KnotVector, Plane, RationalBSpline, RationalCurve};
    /// let pl = |a, b, c, d| Plane::from_equation(a, b, c, d).unwrap();
    /// let d = [pl(1., 0., 0., 0.), pl(0., 1., 0., 0.), pl(0., 0., 1., -1.)];
    /// let f = [pl(1., 2., 0., 0.), pl(0., 1., 1., -1.)];
    /// let u = RationalBSpline::from_frames(KnotVector::clamped_uniform(1, 3).unwrap(), &d, &f).unwrap();
    /// assert!(u.frame(0).unwrap().coincides(f[0]) && u.frame(1).unwrap().coincides(f[1]));
    /// ```
    pub fn from_frames(knots: KnotVector, elements: &[E], frames: &[E]) -> Result<Self, Error> {
        Self::new(
            knots,
            super::frame_elements::normalize_with_frames(elements, frames)?,
        )
    }

    /// The Bézier curve as a B-spline on [0, 1].
    ///
    /// ```
    /// use developable::{Point, RationalBezier, RationalBSpline, RationalCurve};
    /// use glam::DVec4;
    /// let b = RationalBezier::<Point>::new(vec![DVec4::W, DVec4::new(1.0, 0.0, 0.0, 2.0)]).unwrap();
    /// let s = RationalBSpline::from_bezier(&b);
    /// assert_eq!(s.eval_homogeneous(0.3).unwrap(), b.eval_homogeneous(0.3).unwrap());
    /// ```
    #[must_use]
    pub fn from_bezier(curve: &RationalBezier<E>) -> Self {
        let m = curve.degree();
        let knots = KnotVector::bezier_unchecked(m);
        RationalBSpline {
            knots,
            control: curve.control_vectors().to_vec(),
            kind: PhantomData,
        }
    }

    /// The B-spline over `knots` whose pieces are the given Bézier curves,
    /// one per non-empty span of `knots` in order (each on its span with
    /// local parameter s = (t − a)/(b − a)). The control vectors are blossom
    /// values of the pieces (de Boor–Fix / blossoming principle),
    ///
    /// ```text
    /// Dᵢ = b_j((v_{i+1} − a_j)/h_j, …, (v_{i+p} − a_j)/h_j)   for a non-empty span j of the support of Dᵢ
    /// ```
    ///
    /// so the result reproduces the pieces exactly when they join with the
    /// continuity C^{p−μ} that the knot multiplicities μ allow (otherwise
    /// it is the B-spline sharing their blossoms on one side). Errors on a
    /// count or degree mismatch.
    ///
    /// ```
    /// use developable::{KnotVector, Point, RationalBSpline, RationalCurve};
    /// use glam::DVec3;
    /// let c = RationalBSpline::<Point>::from_weighted(KnotVector::clamped_uniform(3, 6).unwrap(),
    ///     &[DVec3::ZERO, DVec3::X, DVec3::Y, DVec3::Z, DVec3::ONE, DVec3::NEG_X], &[1.0, 2.0, 1.0, 0.5, 1.0, 1.0]).unwrap();
    /// let pieces: Vec<_> = c.bezier_segments().unwrap().into_iter().map(|s| s.curve).collect();
    /// let d = RationalBSpline::from_bezier_pieces(c.knots().clone(), &pieces).unwrap();
    /// for (x, y) in c.control_vectors().iter().zip(d.control_vectors()) {
    ///     assert!((*x - *y).length() < 1e-14);
    /// }
    /// ```
    pub fn from_bezier_pieces(
        knots: KnotVector,
        pieces: &[RationalBezier<E>],
    ) -> Result<Self, Error> {
        let raw: Vec<&[DVec4]> = pieces.iter().map(|b| b.control_vectors()).collect();
        let control = assemble_pieces(&knots, &raw)?;
        Self::new(knots, control)
    }

    /// The knot vector.
    ///
    /// ```
    /// use developable::{KnotVector, Plane, RationalBSpline};
    /// let k = KnotVector::clamped_uniform(2, 4).unwrap();
    /// let u = RationalBSpline::from_elements(k.clone(), &[Plane::XY, Plane::YZ, Plane::ZX, Plane::XY]).unwrap();
    /// assert_eq!(u.knots(), &k);
    /// ```
    #[must_use]
    pub fn knots(&self) -> &KnotVector {
        &self.knots
    }

    /// The control elements (the projective points or planes Dᵢ).
    ///
    /// ```
    /// use developable::{Element, KnotVector, Plane, RationalBSpline};
    /// let planes = [Plane::XY, Plane::YZ, Plane::ZX];
    /// let u = RationalBSpline::from_elements(KnotVector::clamped_uniform(2, 3).unwrap(), &planes).unwrap();
    /// assert!(u.elements().zip(planes).all(|(a, b)| a.coincides(b)));
    /// ```
    pub fn elements(&self) -> impl ExactSizeIterator<Item = E> + '_ {
        self.control
            .iter()
            .map(|v| crate::projective::wrap::<E>(*v)) // valid by the invariant
    }

    /// The m + 1 control vectors `D_{k−m}` … `D_k` of span k.
    #[inline]
    fn local(&self, span: usize) -> &[DVec4] {
        let m = self.knots.degree();
        &self.control[span - m..=span]
    }

    /// The blossom of the polynomial piece on span k, `b_k(x₁, …, x_m)`.
    fn blossom_on_span(&self, span: usize, arg: impl Fn(usize) -> f64) -> DVec4 {
        let m = self.knots.degree();
        with_copy(self.local(span), |pts| {
            de_boor_steps(pts, self.knots.knots(), span, m, arg);
            pts[m]
        })
    }

    /// Inserts the knot t once (Boehm's algorithm):
    ///
    /// ```text
    /// Qᵢ = (1 − aᵢ)·Dᵢ₋₁ + aᵢ·Dᵢ,   aᵢ = (t − uᵢ)/(u_{i+m} − uᵢ),   k − m + 1 ≤ i ≤ k − s
    /// ```
    ///
    /// (k: span of t, s: multiplicity of t), Qᵢ = Dᵢ before and Dᵢ₋₁ after.
    /// The curve is unchanged. Errors for t outside the domain, when the
    /// multiplicity would exceed its bound, and for t at a domain end of an
    /// unclamped curve ([`Error::EmptyEndSpan`]: the end span would be
    /// empty; use [`RationalBSpline::clamped`] to clamp), and for t so
    /// close to a knot that the new span would be shorter than allowed
    /// ([`Error::KnotSpanTooShort`]).
    ///
    /// ```
    /// use developable::{KnotVector, Plane, RationalBSpline, RationalCurve};
    /// use glam::DVec4;
    /// let u = RationalBSpline::<Plane>::new(KnotVector::clamped_uniform(2, 3).unwrap(),
    ///     vec![DVec4::X, DVec4::new(1.0, 1.0, 0.0, 1.0), DVec4::Y]).unwrap();
    /// let v = u.insert_knot(0.4).unwrap();
    /// assert_eq!(v.control_vectors().len(), 4);
    /// assert!((u.eval_homogeneous(0.7).unwrap() - v.eval_homogeneous(0.7).unwrap()).length() < 1e-15);
    /// ```
    pub fn insert_knot(&self, t: f64) -> Result<Self, Error> {
        self.knots.check_parameter(t)?;
        let m = self.knots.degree();
        let k = self.knots.span_unchecked(t);
        let s = self.knots.multiplicity(t);
        let u = self.knots.knots();
        let mut new_knots = Vec::with_capacity(u.len() + 1);
        new_knots.extend_from_slice(&u[..=k]);
        new_knots.push(t);
        new_knots.extend_from_slice(&u[k + 1..]);
        let knots = KnotVector::new(m, new_knots)?;
        let d = &self.control;
        let mut q = Vec::with_capacity(d.len() + 1);
        for i in 0..=d.len() {
            let v = if i + m <= k {
                d[i]
            } else if i + s <= k {
                let a = (t - u[i]) / (u[i + m] - u[i]);
                d[i - 1].lerp(d[i], a)
            } else {
                d[i - 1]
            };
            q.push(v);
        }
        Self::new(knots, q)
    }

    /// Inserts several knots (knot refinement), in any order; repeated
    /// values are inserted repeatedly. The curve is unchanged.
    ///
    /// ```
    /// use developable::{KnotVector, Point, RationalBSpline, RationalCurve};
    /// use glam::DVec3;
    /// let c = RationalBSpline::<Point>::from_weighted(KnotVector::clamped_uniform(3, 5).unwrap(),
    ///     &[DVec3::ZERO, DVec3::X, DVec3::Y, DVec3::Z, DVec3::ONE], &[1.0, 2.0, 0.5, 1.0, 1.0]).unwrap();
    /// let r = c.refine(&[0.25, 0.25, 0.9]).unwrap();
    /// assert_eq!(r.knots().multiplicity(0.25), 2);
    /// let (a, b) = (c.eval(0.6).unwrap().to_cartesian().unwrap(), r.eval(0.6).unwrap().to_cartesian().unwrap());
    /// assert!((a - b).length() < 1e-14);
    /// ```
    pub fn refine(&self, knots: &[f64]) -> Result<Self, Error> {
        let mut sorted = knots.to_vec();
        sorted.sort_by(f64::total_cmp);
        let mut curve = self.clone();
        for &t in &sorted {
            curve = curve.insert_knot(t)?;
        }
        Ok(curve)
    }

    /// Rewrites the curve over a new knot vector whose domain lies in the
    /// old one and whose pieces are pieces of the old curve (a refinement,
    /// a clamped sub-interval, or with `elevate` the degree-elevated
    /// vector), by the blossoming principle: the new control vector i is
    ///
    /// ```text
    /// D̂ᵢ = b(v_{i+1}, …, v_{i+p})                              (same degree)
    /// D̂ᵢ = 1/(m+1) Σⱼ b(v_{i+1}, …, v̂_{i+1+j}, …, v_{i+m+1})   (elevated)
    /// ```
    ///
    /// with b the blossom of the old piece over any non-empty new span of
    /// the support of D̂ᵢ.
    fn reknot(&self, knots: KnotVector, elevate: bool) -> Result<Self, Error> {
        let v = knots.knots();
        let p = knots.degree();
        let count = knots.control_count();
        let m = self.knots.degree();
        let mut control = Vec::with_capacity(count);
        for i in 0..count {
            // A non-empty span j of the new vector with i ≤ j ≤ i + p in the domain.
            let lo = i.max(p);
            let hi = (i + p).min(count - 1);
            // The knot vector invariants guarantee such a span; report
            // rather than panic should that ever fail.
            let Some(j) = (lo..=hi).find(|&j| v[j] < v[j + 1]) else {
                return Err(Error::EmptyDomain {
                    start: v[lo],
                    end: v[hi + 1],
                });
            };
            let span = self.knots.span_unchecked(0.5 * (v[j] + v[j + 1]));
            let args = &v[i + 1..=i + p];
            let value = if elevate {
                let mut sum = DVec4::ZERO;
                for drop in 0..=m {
                    sum += self.blossom_on_span(span, |r| {
                        let r = r - 1;
                        if r < drop { args[r] } else { args[r + 1] }
                    });
                }
                sum / (m + 1) as f64
            } else {
                self.blossom_on_span(span, |r| args[r - 1])
            };
            control.push(value);
        }
        Self::new(knots, control)
    }

    /// The piece of the curve over [a, b] (inside the domain, a < b) as a
    /// clamped B-spline with the interior knots of (a, b).
    ///
    /// ```
    /// use developable::{KnotVector, Plane, RationalBSpline, RationalCurve};
    /// use glam::DVec4;
    /// let knots = KnotVector::new(3, vec![0., 1., 2., 3., 4., 5., 6., 7.]).unwrap(); // unclamped
    /// let u = RationalBSpline::<Plane>::new(knots,
    ///     vec![DVec4::X, DVec4::Y, DVec4::Z, DVec4::new(1.0, 1.0, 0.0, 1.0)]).unwrap();
    /// let s = u.segment(3.2, 3.9).unwrap();
    /// assert!(s.knots().is_clamped());
    /// assert!((s.eval_homogeneous(3.5).unwrap() - u.eval_homogeneous(3.5).unwrap()).length() < 1e-15);
    /// ```
    pub fn segment(&self, a: f64, b: f64) -> Result<Self, Error> {
        self.knots.check_parameter(a)?;
        self.knots.check_parameter(b)?;
        if !(a < b) {
            return Err(Error::EmptyDomain { start: a, end: b });
        }
        let m = self.knots.degree();
        let mut v = vec![a; m + 1];
        v.extend(self.knots.knots().iter().filter(|&&u| u > a && u < b));
        v.extend(std::iter::repeat_n(b, m + 1));
        self.reknot(KnotVector::new(m, v)?, false)
    }

    /// The same curve with a clamped knot vector over the same domain.
    ///
    /// ```
    /// use developable::{KnotVector, Plane, RationalBSpline, RationalCurve};
    /// use glam::DVec4;
    /// let knots = KnotVector::new(2, vec![0., 1., 2., 3., 4., 5.]).unwrap(); // unclamped, domain [2, 3]
    /// let u = RationalBSpline::<Plane>::new(knots, vec![DVec4::X, DVec4::Y, DVec4::Z]).unwrap();
    /// let c = u.clamped().unwrap();
    /// assert!(c.knots().is_clamped() && c.domain() == u.domain());
    /// assert!((c.eval_homogeneous(2.5).unwrap() - u.eval_homogeneous(2.5).unwrap()).length() < 1e-15);
    /// ```
    pub fn clamped(&self) -> Result<Self, Error> {
        if self.knots.is_clamped() {
            return Ok(self.clone());
        }
        let (a, b) = self.knots.domain();
        self.segment(a, b)
    }

    /// Splits the curve at an interior parameter into two clamped curves
    /// on [a, t] and [t, b].
    ///
    /// ```
    /// use developable::{KnotVector, Plane, RationalBSpline, RationalCurve};
    /// use glam::DVec4;
    /// let u = RationalBSpline::<Plane>::new(KnotVector::clamped_uniform(2, 4).unwrap(),
    ///     vec![DVec4::X, DVec4::Y, DVec4::Z, DVec4::new(1.0, 1.0, 0.0, 1.0)]).unwrap();
    /// let (a, b) = u.split(0.3).unwrap();
    /// assert_eq!((a.domain(), b.domain()), ((0.0, 0.3), (0.3, 1.0)));
    /// assert!((a.eval_homogeneous(0.3).unwrap() - b.eval_homogeneous(0.3).unwrap()).length() < 1e-15);
    /// ```
    pub fn split(&self, t: f64) -> Result<(Self, Self), Error> {
        let (a, b) = self.knots.domain();
        Ok((self.segment(a, t)?, self.segment(t, b)?))
    }

    /// The Bézier pieces of the curve (Bézier extraction): for every
    /// non-empty span `[u_k, u_{k+1}]` the interval and the rational Bézier
    /// curve equal to C on it, with local parameter s = (t − `u_k`)/(`u_{k+1}` − `u_k`).
    /// Errors when a piece has a zero control vector.
    ///
    /// ```
    /// use developable::{KnotVector, Point, RationalBSpline, RationalCurve};
    /// use glam::DVec3;
    /// let c = RationalBSpline::<Point>::from_weighted(KnotVector::clamped_uniform(2, 4).unwrap(),
    ///     &[DVec3::ZERO, DVec3::X, DVec3::Y, DVec3::Z], &[1.0, 2.0, 1.0, 1.0]).unwrap();
    /// let pieces = c.bezier_segments().unwrap();
    /// assert_eq!(pieces.len(), 2);
    /// let piece = &pieces[1];
    /// assert_eq!((piece.start, piece.end), (0.5, 1.0));
    /// assert!((piece.curve.eval_homogeneous(0.5).unwrap() - c.eval_homogeneous(0.75).unwrap()).length() < 1e-15);
    /// ```
    pub fn bezier_segments(&self) -> Result<Vec<BezierSegment<E>>, Error> {
        let mut out = Vec::new();
        let mut error = None;
        self.visit_bezier_pieces(
            &mut |start, end, piece| match RationalBezier::new(piece.to_vec()) {
                Ok(curve) => out.push(BezierSegment { start, end, curve }),
                Err(e) => {
                    error.get_or_insert(e);
                }
            },
        );
        match error {
            Some(e) => Err(e),
            None => Ok(out),
        }
    }

    /// The same curve traversed backwards over the same domain,
    /// C̃(t) = C(a + b − t).
    ///
    /// ```
    /// use developable::{KnotVector, Plane, RationalBSpline, RationalCurve};
    /// use glam::DVec4;
    /// let u = RationalBSpline::<Plane>::new(KnotVector::clamped_uniform(1, 3).unwrap(),
    ///     vec![DVec4::X, DVec4::Y, DVec4::Z]).unwrap();
    /// let (a, b) = (u.reversed().eval_homogeneous(0.2).unwrap(), u.eval_homogeneous(0.8).unwrap());
    /// assert!((a - b).length() < 1e-15);
    /// ```
    #[must_use]
    pub fn reversed(&self) -> Self {
        let mut control = self.control.clone();
        control.reverse();
        RationalBSpline {
            knots: self.knots.reversed(),
            control,
            kind: PhantomData,
        }
    }

    /// The same curve on the domain [c, d] by the affine change of
    /// parameter t ↦ c + (t − a)·(d − c)/(b − a). Errors unless c < d.
    ///
    /// ```
    /// use developable::{KnotVector, Plane, RationalBSpline, RationalCurve};
    /// use glam::DVec4;
    /// let u = RationalBSpline::<Plane>::new(KnotVector::clamped_uniform(1, 2).unwrap(),
    ///     vec![DVec4::X, DVec4::Y]).unwrap();
    /// let v = u.reparameterized(10.0, 20.0).unwrap();
    /// assert_eq!(v.domain(), (10.0, 20.0));
    /// assert_eq!(v.eval_homogeneous(15.0).unwrap(), u.eval_homogeneous(0.5).unwrap());
    /// ```
    pub fn reparameterized(&self, c: f64, d: f64) -> Result<Self, Error> {
        if !(c < d) {
            return Err(Error::EmptyDomain { start: c, end: d });
        }
        Ok(RationalBSpline {
            knots: self.knots.mapped(c, d)?,
            control: self.control.clone(),
            kind: PhantomData,
        })
    }

    /// The same curve with degree m + 1: every knot value's multiplicity
    /// grows by one (an unclamped curve is clamped first), control vectors
    /// by blossoming. Errors beyond [`MAX_DEGREE`].
    ///
    /// ```
    /// use developable::{KnotVector, Point, RationalBSpline, RationalCurve};
    /// use glam::DVec3;
    /// let c = RationalBSpline::<Point>::from_weighted(KnotVector::clamped_uniform(2, 4).unwrap(),
    ///     &[DVec3::ZERO, DVec3::X, DVec3::Y, DVec3::Z], &[1.0, 2.0, 1.0, 3.0]).unwrap();
    /// let e = c.elevated().unwrap();
    /// assert_eq!((e.degree(), e.knots().multiplicity(0.5)), (3, 2));
    /// let (a, b) = (c.eval(0.3).unwrap().to_cartesian().unwrap(), e.eval(0.3).unwrap().to_cartesian().unwrap());
    /// assert!((a - b).length() < 1e-14);
    /// ```
    pub fn elevated(&self) -> Result<Self, Error> {
        let m = self.knots.degree();
        if m + 1 > MAX_DEGREE {
            return Err(Error::Degree {
                min: 1,
                max: MAX_DEGREE,
                found: m + 1,
            });
        }
        let clamped = self.clamped()?;
        let mut v = Vec::new();
        for (value, mult) in clamped.knots.distinct() {
            v.extend(std::iter::repeat_n(value, mult + 1));
        }
        clamped.reknot(KnotVector::new(m + 1, v)?, true)
    }

    /// The image under a projective map (points `M·Dᵢ`, planes `M⁻ᵀ·Dᵢ`).
    /// Control vectors of extreme size (outside 1e±100) are divided by one
    /// common factor first (which leaves the curve unchanged), so the images
    /// cannot overflow; errors only if an image underflows to zero (control
    /// vectors whose sizes differ by some 300 orders of magnitude).
    ///
    /// ```
    /// use developable::{Element, KnotVector, Plane, Projectivity, RationalBSpline, RationalCurve};
    /// use glam::{DVec3, DVec4};
    /// let u = RationalBSpline::<Plane>::new(KnotVector::clamped_uniform(1, 2).unwrap(),
    ///     vec![DVec4::X, DVec4::Z]).unwrap();
    /// let map = Projectivity::rotation(DVec3::Y, 0.4).unwrap();
    /// assert!(u.transformed(&map).unwrap().eval(0.5).unwrap().coincides(map.apply(u.eval(0.5).unwrap())));
    /// ```
    pub fn transformed(&self, map: &Projectivity) -> Result<Self, Error> {
        Self::new(
            self.knots.clone(),
            super::map_control::<E>(&self.control, self.scale(), map),
        )
    }
}

impl<E: Element> RationalCurve for RationalBSpline<E> {
    type Element = E;

    #[inline]
    fn degree(&self) -> usize {
        self.knots.degree()
    }

    #[inline]
    fn domain(&self) -> (f64, f64) {
        self.knots.domain()
    }

    #[inline]
    fn control_vectors(&self) -> &[DVec4] {
        &self.control
    }

    /// Derivative control vectors of the span, then de Boor.
    fn derivatives_into(&self, t: f64, out: &mut [DVec4]) -> Result<(), Error> {
        let span = self.knots.span(t)?;
        bspline_derivatives(self.local(span), self.knots.knots(), span, t, out);
        super::check_finite_values(out)
    }

    #[inline]
    fn eval_homogeneous(&self, t: f64) -> Result<DVec4, Error> {
        let span = self.knots.span(t)?;
        let v = self.blossom_on_span(span, |_| t);
        super::check_finite_values(&[v])?;
        Ok(v)
    }

    fn level_into(&self, t: f64, r: usize, out: &mut [DVec4]) -> Result<usize, Error> {
        let span = self.knots.span(t)?;
        let m = self.knots.degree();
        let len = super::check_level(m, r, out.len())?;
        with_copy(self.local(span), |pts| {
            de_boor_steps(pts, self.knots.knots(), span, r, |_| t);
            out[..len].copy_from_slice(&pts[r..=m]);
        });
        Ok(len)
    }

    /// Per non-empty span [a, b]: Bézier points `b_k(a^{m−i}, bⁱ)`.
    fn visit_bezier_pieces(&self, visit: &mut dyn FnMut(f64, f64, &[DVec4])) {
        let m = self.knots.degree();
        let u = self.knots.knots();
        let n = self.control.len() - 1;
        let mut piece: Scratch = [DVec4::ZERO; MAX_DEGREE + 1];
        for k in m..=n {
            let (a, b) = (u[k], u[k + 1]);
            if a == b {
                continue;
            }
            for (i, p) in piece.iter_mut().enumerate().take(m + 1) {
                *p = self.blossom_on_span(k, |r| if r <= m - i { a } else { b });
            }
            visit(a, b, &piece[..=m]);
        }
    }
}

impl RationalBSpline<Point> {
    /// A point curve from Cartesian control points and weights,
    /// Dᵢ = (ωᵢ·pᵢ, ωᵢ).
    ///
    /// ```
    /// use developable::{KnotVector, PointCurve, RationalBSpline};
    /// use glam::DVec3;
    /// let c = RationalBSpline::from_weighted(KnotVector::clamped_uniform(1, 3).unwrap(),
    ///     &[DVec3::ZERO, DVec3::X, DVec3::Y], &[1.0, 3.0, 1.0]).unwrap();
    /// assert_eq!(c.point(0.5).unwrap(), DVec3::X);
    /// assert!(RationalBSpline::from_weighted(KnotVector::clamped_uniform(1, 3).unwrap(),
    ///     &[DVec3::ZERO, DVec3::X, DVec3::Y], &[1.0, 3.0]).is_err());
    /// ```
    pub fn from_weighted(
        knots: KnotVector,
        points: &[DVec3],
        weights: &[f64],
    ) -> Result<Self, Error> {
        Self::new(knots, super::weighted_vectors(points, weights)?)
    }
}

/// The control vectors of the B-spline over `knots` whose pieces on the
/// non-empty spans are the Bézier curves with the given raw control
/// vectors (see [`RationalBSpline::from_bezier_pieces`]); the vectors may
/// be zero (no validation).
pub(crate) fn assemble_pieces(
    knots: &KnotVector,
    pieces: &[&[DVec4]],
) -> Result<Vec<DVec4>, Error> {
    let v = knots.knots();
    let p = knots.degree();
    let count = knots.control_count();
    // Index of the piece of every span j (None for empty spans).
    let mut piece_of = vec![None; count];
    let mut next = 0;
    for (j, slot) in piece_of.iter_mut().enumerate().skip(p) {
        if v[j] < v[j + 1] {
            *slot = Some(next);
            next += 1;
        }
    }
    if next != pieces.len() {
        return Err(Error::Count {
            what: Counted::BezierPieces,
            expected: next,
            found: pieces.len(),
        });
    }
    if let Some(bad) = pieces.iter().find(|b| b.len() != p + 1) {
        return Err(Error::Count {
            what: Counted::ControlElements,
            expected: p + 1,
            found: bad.len(),
        });
    }
    let mut control = Vec::with_capacity(count);
    for i in 0..count {
        let lo = i.max(p);
        let hi = (i + p).min(count - 1);
        let Some((j, k)) = (lo..=hi).find_map(|j| piece_of[j].map(|k| (j, k))) else {
            return Err(Error::EmptyDomain {
                start: v[lo],
                end: v[hi + 1],
            });
        };
        let (a, h) = (v[j], v[j + 1] - v[j]);
        let args = &v[i + 1..=i + p];
        control.push(with_copy(pieces[k], |pts| {
            super::kernel::de_casteljau_steps(pts, p, |r| (args[r - 1] - a) / h);
            pts[0]
        }));
    }
    Ok(control)
}
