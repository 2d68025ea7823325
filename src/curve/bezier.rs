//! Rational Bézier curves of points or planes ([Pottmann & Farin 1995], §3).
//!
//! [Pottmann & Farin 1995]: https://doi.org/10.1016/0167-8396(94)00031-M

use std::marker::PhantomData;

use glam::{DVec3, DVec4};

use super::kernel::{MAX_DEGREE, bezier_derivatives, de_casteljau_steps, with_copy};
use super::{RationalCurve, frame_elements as frames};
use crate::error::check_homogeneous;
use crate::{Element, Error, Plane, Point, Projectivity};

/// A rational Bézier curve of degree m over homogeneous elements,
///
/// ```text
/// C(t) = Σᵢ Bᵢᵐ(t)·Bᵢ,   Bᵢᵐ(t) = C(m, i)·tⁱ(1 − t)^{m−i},   t ∈ [0, 1]
/// ```
///
/// with `E` = [`Point`] (a curve) or [`Plane`] (a developable surface, the
/// dual curve of its tangent planes). All algorithms act on the
/// homogeneous vectors and serve both kinds.
///
/// ```
/// use developable::{Plane, RationalBezier, RationalCurve};
/// use glam::DVec4;
/// // A pencil of planes through the z-axis, from x = 0 to y = 0.
/// let u = RationalBezier::<Plane>::new(vec![DVec4::X, DVec4::Y]).unwrap();
/// let h = u.eval(0.5).unwrap();
/// assert_eq!(h.homogeneous(), DVec4::new(0.5, 0.5, 0.0, 0.0));
/// ```
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(try_from = "RawBezier", into = "RawBezier", bound = "")
)]
pub struct RationalBezier<E: Element> {
    control: Vec<DVec4>,
    kind: PhantomData<E>,
}

/// The serialized form of a [`RationalBezier`]: the B-spline form without
/// knots, `{"degree": m, "control": [[x, y, z, w], ...]}` (the degree is
/// optional on input; when given it must be the number of vectors − 1).
#[cfg(feature = "serde")]
#[derive(serde::Serialize, serde::Deserialize)]
struct RawBezier {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    degree: Option<usize>,
    control: Vec<DVec4>,
}

#[cfg(feature = "serde")]
impl<E: Element> TryFrom<RawBezier> for RationalBezier<E> {
    type Error = Error;
    fn try_from(r: RawBezier) -> Result<Self, Error> {
        if let Some(m) = r.degree
            && r.control.len() != m.saturating_add(1)
        {
            return Err(Error::Count {
                what: crate::Counted::ControlElements,
                expected: m.saturating_add(1),
                found: r.control.len(),
            });
        }
        RationalBezier::new(r.control)
    }
}

#[cfg(feature = "serde")]
impl<E: Element> From<RationalBezier<E>> for RawBezier {
    fn from(c: RationalBezier<E>) -> RawBezier {
        RawBezier {
            degree: Some(c.control.len() - 1),
            control: c.control,
        }
    }
}

/// A rational Bézier curve of points.
pub type BezierCurve = RationalBezier<Point>;
/// A rational Bézier curve of planes: a dual Bézier developable.
///
/// **Orientation of planes.** The control vectors are homogeneous
/// coordinates, so the sign of a control plane's vector acts as a weight:
/// −Dᵢ is the same plane as Dᵢ but gives a different curve of planes, hence
/// a different surface (as a negative weight does for a rational curve),
/// and with default frame planes `FrameChoice::Sum` then picks the other
/// bisector. Orient the planes consistently before building the curve —
/// [`orient_planes`](crate::orient_planes) turns every normal toward a
/// point or continues the previous plane's orientation — or give the frame
/// planes explicitly ([`RationalBezier::from_frames`]), which fixes the
/// vectors whatever the input signs. See [the notes](crate::math), §8.
pub type DualBezier = RationalBezier<Plane>;

impl<E: Element> RationalBezier<E> {
    /// A curve from its homogeneous control vectors (already normalized:
    /// the frame elements are Bᵢ + Bᵢ₊₁). Errors: fewer than 2 or more
    /// than `MAX_DEGREE` + 1 vectors, a zero or non-finite vector.
    ///
    /// ```
    /// use developable::{Error, Index, Point, RationalBezier};
    /// use glam::DVec4;
    /// assert!(RationalBezier::<Point>::new(vec![DVec4::W]).is_err());
    /// assert_eq!(RationalBezier::<Point>::new(vec![DVec4::W, DVec4::ZERO]).unwrap_err(),
    ///     Error::ZeroVector { at: Index::Element(1) });
    /// ```
    pub fn new(control: Vec<DVec4>) -> Result<Self, Error> {
        if control.len() < 2 {
            return Err(Error::TooFew {
                what: crate::Counted::ControlElements,
                min: 2,
                found: control.len(),
            });
        }
        if control.len() > MAX_DEGREE + 1 {
            return Err(Error::Degree {
                min: 1,
                max: MAX_DEGREE,
                found: control.len().saturating_sub(1),
            });
        }
        for (i, v) in control.iter().enumerate() {
            check_homogeneous(*v, i)?;
        }
        Ok(RationalBezier {
            control,
            kind: PhantomData,
        })
    }

    /// A curve whose control vectors are the elements' vectors as given
    /// (their scales act as weights).
    ///
    /// ```
    /// use developable::{Plane, RationalBezier, RationalCurve};
    /// let u = RationalBezier::from_elements(&[Plane::XY, Plane::YZ]).unwrap();
    /// assert_eq!(u.degree(), 1);
    /// assert!(u.eval(0.5).unwrap().homogeneous().x > 0.0);
    /// ```
    pub fn from_elements(elements: &[E]) -> Result<Self, Error> {
        Self::new(elements.iter().map(|e| e.vector()).collect())
    }

    /// A curve from control elements given up to scale and one frame
    /// element per leg ([notes](crate::math) §2). The vectors are normalized so that
    /// `Fᵢ ∝ Bᵢ + Bᵢ₊₁`; errors name the leg whose frame is off the line
    /// of its elements or at one of them.
    ///
    /// ```
    /// use developable::{Point, RationalBezier, RationalCurve, Element};
    /// use glam::DVec3;
    /// let p = |x, y| Point::from_cartesian(DVec3::new(x, y, 0.0)).unwrap();
    /// let w = std::f64::consts::FRAC_1_SQRT_2;
    /// // The frame point of a circular arc's leg: (1, 1) weighted by 1/√2 plus (1, 0).
    /// let f = Point::from_weighted(DVec3::new(1.0 + w, w, 0.0) / (1.0 + w), 1.0).unwrap();
    /// let g = Point::from_weighted(DVec3::new(w, 1.0 + w, 0.0) / (1.0 + w), 1.0).unwrap();
    /// let c = RationalBezier::from_frames(&[p(1.0, 0.0), p(1.0, 1.0), p(0.0, 1.0)], &[f, g]).unwrap();
    /// let q = c.eval(0.37).unwrap().to_cartesian().unwrap();
    /// assert!((q.length() - 1.0).abs() < 1e-14);
    /// assert!(c.frame(0).unwrap().coincides(f));
    /// ```
    pub fn from_frames(elements: &[E], frames: &[E]) -> Result<Self, Error> {
        Self::new(frames::normalize_with_frames(elements, frames)?)
    }

    /// The control elements (the projective points or planes Bᵢ).
    ///
    /// ```
    /// use developable::{Point, RationalBezier};
    /// use glam::DVec3;
    /// let c = RationalBezier::<Point>::from_weighted(&[DVec3::ZERO, DVec3::X], &[2.0, 1.0]).unwrap();
    /// let pts: Vec<_> = c.elements().map(|p| p.to_cartesian().unwrap()).collect();
    /// assert_eq!(pts, vec![DVec3::ZERO, DVec3::X]);
    /// ```
    pub fn elements(&self) -> impl ExactSizeIterator<Item = E> + '_ {
        self.control
            .iter()
            .map(|v| crate::projective::wrap::<E>(*v)) // valid by the invariant
    }

    /// Splits the curve at t ∈ (0, 1) into two curves on [0, 1] each
    /// (de Casteljau subdivision): the left is C on [0, t], the right C on
    /// [t, 1]. Errors for t outside (0, 1) or at a base point.
    ///
    /// ```
    /// use developable::{Point, RationalBezier, RationalCurve};
    /// use glam::DVec4;
    /// let c = RationalBezier::<Point>::new(vec![DVec4::W, DVec4::new(1.0, 2.0, 0.0, 2.0),
    ///     DVec4::new(3.0, 0.0, 1.0, 1.0)]).unwrap();
    /// let (l, r) = c.split(0.25).unwrap();
    /// assert_eq!(l.control_vectors()[2], r.control_vectors()[0]);
    /// let (a, b) = (c.eval_homogeneous(0.625).unwrap(), r.eval_homogeneous(0.5).unwrap());
    /// assert!((a - b).length() < 1e-15);
    /// ```
    pub fn split(&self, t: f64) -> Result<(Self, Self), Error> {
        if !(t > 0.0 && t < 1.0) {
            return Err(Error::ParameterOutOfDomain {
                parameter: crate::Parameter::T,
                value: t,
                start: 0.0,
                end: 1.0,
            });
        }
        let n = self.control.len();
        let mut pts = [DVec4::ZERO; MAX_DEGREE + 1];
        pts[..n].copy_from_slice(&self.control);
        let mut left = Vec::with_capacity(n);
        let mut right = vec![DVec4::ZERO; n];
        for r in 0..n {
            left.push(pts[0]);
            right[n - 1 - r] = pts[n - 1 - r];
            for i in 0..n - 1 - r {
                pts[i] = pts[i].lerp(pts[i + 1], t);
            }
        }
        // A zero end vector of a piece is C(t) itself: a base point there;
        // other errors (an interior zero vector) are reported as they are.
        let check = |v: Vec<DVec4>| {
            let ends_zero = v.first() == Some(&DVec4::ZERO) || v.last() == Some(&DVec4::ZERO);
            Self::new(v).map_err(|e| if ends_zero { Error::BasePoint { t } } else { e })
        };
        Ok((check(left)?, check(right)?))
    }

    /// The piece of the curve over [a, b] ⊆ [0, 1], reparameterized to
    /// [0, 1]; a > b gives the piece reversed. Its control vectors are the
    /// blossom values `b(a^{m−i}, bⁱ)`. Errors for a = b, a parameter
    /// outside [0, 1] or a zero control vector of the result.
    ///
    /// ```
    /// use developable::{Plane, RationalBezier, RationalCurve};
    /// use glam::DVec4;
    /// let u = RationalBezier::<Plane>::new(vec![DVec4::X, DVec4::Y, DVec4::Z]).unwrap();
    /// let piece = u.segment(0.2, 0.6).unwrap();
    /// let (x, y) = (u.eval_homogeneous(0.3).unwrap(), piece.eval_homogeneous(0.25).unwrap());
    /// assert!((x - y).length() < 1e-15);
    /// ```
    pub fn segment(&self, a: f64, b: f64) -> Result<Self, Error> {
        for t in [a, b] {
            if !(0.0..=1.0).contains(&t) {
                return Err(Error::ParameterOutOfDomain {
                    parameter: crate::Parameter::T,
                    value: t,
                    start: 0.0,
                    end: 1.0,
                });
            }
        }
        if a == b {
            return Err(Error::EmptyDomain { start: a, end: b });
        }
        let m = self.degree();
        let control = (0..=m)
            .map(|i| self.blossom_with(|r| if r <= m - i { a } else { b }))
            .collect();
        Self::new(control)
    }

    /// The blossom (polar form) `b(x₁, …, x_m)`, xᵣ = `arg(r)`.
    pub(crate) fn blossom_with(&self, arg: impl Fn(usize) -> f64) -> DVec4 {
        let n = self.control.len();
        with_copy(&self.control, |pts| {
            de_casteljau_steps(pts, n - 1, arg);
            pts[0]
        })
    }

    /// The same curve traversed backwards, C̃(t) = C(1 − t).
    ///
    /// ```
    /// use developable::{Point, RationalBezier, RationalCurve};
    /// use glam::DVec4;
    /// let c = RationalBezier::<Point>::new(vec![DVec4::W, DVec4::new(1.0, 0.0, 0.0, 2.0)]).unwrap();
    /// assert_eq!(c.reversed().eval_homogeneous(0.2).unwrap(), c.eval_homogeneous(0.8).unwrap());
    /// ```
    #[must_use]
    pub fn reversed(&self) -> Self {
        let mut control = self.control.clone();
        control.reverse();
        RationalBezier {
            control,
            kind: PhantomData,
        }
    }

    /// The same curve written with degree m + 1:
    ///
    /// ```text
    /// B̂ᵢ = i/(m+1)·Bᵢ₋₁ + (1 − i/(m+1))·Bᵢ,   i = 0 … m + 1
    /// ```
    ///
    /// Errors beyond [`MAX_DEGREE`] or when a new vector vanishes.
    ///
    /// ```
    /// use developable::{Point, RationalBezier, RationalCurve};
    /// use glam::DVec4;
    /// let c = RationalBezier::<Point>::new(vec![DVec4::W, DVec4::new(1.0, 1.0, 0.0, 2.0)]).unwrap();
    /// let e = c.elevated().unwrap();
    /// assert_eq!(e.degree(), 2);
    /// assert!((e.eval_homogeneous(0.3).unwrap() - c.eval_homogeneous(0.3).unwrap()).length() < 1e-15);
    /// ```
    pub fn elevated(&self) -> Result<Self, Error> {
        let m = self.degree();
        if m + 1 > MAX_DEGREE {
            return Err(Error::Degree {
                min: 1,
                max: MAX_DEGREE,
                found: m + 1,
            });
        }
        let b = &self.control;
        let mut control = Vec::with_capacity(m + 2);
        control.push(b[0]);
        for i in 1..=m {
            let a = i as f64 / (m + 1) as f64;
            control.push(a * b[i - 1] + (1.0 - a) * b[i]);
        }
        control.push(b[m]);
        Self::new(control)
    }

    /// The image under a projective map (points `M·Bᵢ`, planes `M⁻ᵀ·Bᵢ`):
    /// the curve of the images, with the same parameterization. Control
    /// vectors of extreme size (outside 1e±100) are divided by one common
    /// factor first (which leaves the curve unchanged), so the images cannot
    /// overflow; errors only if an image underflows to zero.
    ///
    /// ```
    /// use developable::{Element, Point, Projectivity, RationalBezier, RationalCurve};
    /// use glam::{DVec3, DVec4};
    /// let c = RationalBezier::<Point>::new(vec![DVec4::W, DVec4::new(1.0, 0.0, 0.0, 2.0)]).unwrap();
    /// let map = Projectivity::translation(DVec3::Y).unwrap();
    /// let moved = c.transformed(&map).unwrap();
    /// assert!(moved.eval(0.4).unwrap().coincides(map.apply(c.eval(0.4).unwrap())));
    /// ```
    pub fn transformed(&self, map: &Projectivity) -> Result<Self, Error> {
        Self::new(super::map_control::<E>(&self.control, self.scale(), map))
    }
}

impl<E: Element> RationalCurve for RationalBezier<E> {
    type Element = E;

    #[inline]
    fn degree(&self) -> usize {
        self.control.len() - 1
    }

    #[inline]
    fn domain(&self) -> (f64, f64) {
        (0.0, 1.0)
    }

    #[inline]
    fn control_vectors(&self) -> &[DVec4] {
        &self.control
    }

    /// De Casteljau's pyramid, `C⁽ʲ⁾(t) = m!/(m−j)!·Δʲb₀^{m−j}(t)`.
    fn derivatives_into(&self, t: f64, out: &mut [DVec4]) -> Result<(), Error> {
        check_unit(t)?;
        bezier_derivatives(&self.control, t, out);
        super::check_finite_values(out)
    }

    #[inline]
    fn eval_homogeneous(&self, t: f64) -> Result<DVec4, Error> {
        check_unit(t)?;
        let v = self.blossom_with(|_| t);
        super::check_finite_values(&[v])?;
        Ok(v)
    }

    fn level_into(&self, t: f64, r: usize, out: &mut [DVec4]) -> Result<usize, Error> {
        check_unit(t)?;
        let m = self.degree();
        let len = super::check_level(m, r, out.len())?;
        with_copy(&self.control, |pts| {
            de_casteljau_steps(pts, r, |_| t);
            out[..len].copy_from_slice(&pts[..len]);
        });
        Ok(len)
    }

    fn visit_bezier_pieces(&self, visit: &mut dyn FnMut(f64, f64, &[DVec4])) {
        visit(0.0, 1.0, &self.control);
    }
}

fn check_unit(t: f64) -> Result<(), Error> {
    if (0.0..=1.0).contains(&t) {
        Ok(())
    } else {
        Err(Error::ParameterOutOfDomain {
            parameter: crate::Parameter::T,
            value: t,
            start: 0.0,
            end: 1.0,
        })
    }
}

impl RationalBezier<Point> {
    /// A point curve from Cartesian control points and weights,
    /// Bᵢ = (ωᵢ·pᵢ, ωᵢ). Errors on a count mismatch, a zero weight or
    /// non-finite input.
    ///
    /// ```
    /// use developable::{BezierCurve, RationalCurve};
    /// use glam::DVec3;
    /// let c = BezierCurve::from_weighted(&[DVec3::ZERO, DVec3::X], &[1.0, 3.0]).unwrap();
    /// assert_eq!(c.eval(0.5).unwrap().to_cartesian(), Some(DVec3::new(0.75, 0.0, 0.0)));
    /// ```
    pub fn from_weighted(points: &[DVec3], weights: &[f64]) -> Result<Self, Error> {
        Self::new(super::weighted_vectors(points, weights)?)
    }
}
