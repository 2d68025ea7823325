//! All osculating conics of a rational curve at a parameter, and dually all
//! osculating quadratic cones of a developable along a generator
//! ([Pottmann & Farin 1995], §2, §3 with Fig. 2, §4; [notes](crate::math) §2).
//!
//! The special osculating conic K₀ of eq. 5 has the homogeneous Bézier
//! vectors e₀ = B₀, e₁ = B₁, e₂ = (2(m − 1)/m)·B₂ of the curve's piece
//! starting at the contact parameter. Every other osculating conic is the
//! image of K₀ under a perspective collineation with the tangent e₀e₁ as
//! axis and a centre Z on it (§3, Fig. 2): X ↦ X + (h·X)·Z with a plane
//! h through the axis. It fixes e₀ and e₁ and sends e₂ to e₂ + μ·e₀ + ν·e₁,
//! so the osculating conics are exactly the rational quadratics
//!
//! ```text
//! K(μ, ν) = [e₀, e₁, e₂ + μ·e₀ + ν·e₁],   (μ, ν) ∈ ℝ²
//! ```
//!
//! one for each (μ, ν) (the two-parameter family of §3). In the
//! coordinates (x, y, z) of the basis e₀, e₁, e₂ of the osculating plane,
//! K(μ, ν) is the conic y² − 4xz − 2ν·yz + (ν² + 4μ)·z² = 0: the special
//! conic y² = 4xz plus the tangent z = 0 times a line through e₀. Every
//! construction here is linear algebra on homogeneous vectors, so it holds
//! for elements at infinity and serves curves of planes unchanged.
//!
//! [Pottmann & Farin 1995]: https://doi.org/10.1016/0167-8396(94)00031-M

use std::marker::PhantomData;

use glam::{DVec3, DVec4};

use super::{RationalBSpline, RationalBezier, RationalCurve};
use crate::error::{Argument, ConicDefect};
use crate::projective::{DEPENDENCE_TOLERANCE, wedge_vectors};
use crate::{Element, Error, INCIDENCE_TOLERANCE, Line, Plane, Point};

/// All osculating conics of a curve at one parameter (for a curve of
/// planes: all osculating quadratic cones of the developable along one
/// generator), built from the special conic of eq. 5 by the perspective
/// collineations of Fig. 2 (module docs):
///
/// ```text
/// K(μ, ν) = [e₀, e₁, e₂ + μ·e₀ + ν·e₁],   e₀, e₁, e₂ = B₀, B₁, (2(m−1)/m)·B₂
/// ```
///
/// Three ways to pick one: by the collineation's parameters
/// ([`member`](Self::member)), by an element and the conic's tangent there
/// ([`touching`](Self::touching): "the conic that touches ℓ at A", unique),
/// or by the conic's Bézier triangle ([`through`](Self::through): the
/// segment from the contact point to Q with middle point T on the
/// tangent). Dually for planes, and
/// [`touching_trace`](OsculatingConics::touching_trace) gives the cone
/// whose trace in α touches a = α ∩ β at a point A (§6).
///
/// ```
/// use developable::prelude::*;
/// use glam::DVec3;
/// let c = BezierCurve::from_weighted(&[DVec3::ZERO, DVec3::X, DVec3::new(2.0, 1.0, 0.0),
///     DVec3::new(2.0, 3.0, 1.0)], &[1.0, 2.0, 0.5, 1.0]).unwrap();
/// let family = c.osculating_conics(0.4).unwrap();
/// let k = family.member(0.7, -1.3).unwrap();
/// let (head, _) = c.split(0.4).unwrap();
/// assert_eq!(geometric_continuity(&head, &k), Continuity::G2);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OsculatingConics<E: Element> {
    /// e₀, e₁, e₂ of the special conic, divided by one common factor.
    basis: [DVec4; 3],
    /// The osculant O = e₀ ∧ e₁ ∧ e₂ (a vector of the dual kind).
    osculant: DVec4,
    kind: PhantomData<E>,
}

impl<E: Element> OsculatingConics<E> {
    /// The family of the special conic with control vectors `special`
    /// (contact at parameter 0). Errors where the tangent or the osculant
    /// is undefined (at the contact parameter `t`, for the message).
    fn from_special(special: &[DVec4], t: f64) -> Result<Self, Error> {
        let scale = special
            .iter()
            .map(|v| v.abs().max_element())
            .fold(0.0, f64::max);
        let [e0, e1, e2] = [special[0] / scale, special[1] / scale, special[2] / scale];
        let tangent = || Error::Degenerate {
            what: <E as crate::projective::Sealed>::TANGENT,
            t,
            u: None,
        };
        if !(crate::projective_distance(e0, e1) > DEPENDENCE_TOLERANCE) {
            return Err(tangent());
        }
        let osculant = wedge_vectors(e0, e1, e2);
        if !(osculant.length() > DEPENDENCE_TOLERANCE * e0.length() * e1.length() * e2.length()) {
            return Err(Error::Degenerate {
                what: <E as crate::projective::Sealed>::OSCULANT,
                t,
                u: None,
            });
        }
        Ok(OsculatingConics {
            basis: [e0, e1, e2],
            osculant,
            kind: PhantomData,
        })
    }

    /// The contact element e₀ (the curve's element at the parameter).
    ///
    /// ```
    /// use developable::prelude::*;
    /// use glam::DVec3;
    /// let c = BezierCurve::from_weighted(&[DVec3::ZERO, DVec3::X, DVec3::Y], &[1.0, 2.0, 1.0]).unwrap();
    /// assert!(c.osculating_conics(0.3).unwrap().contact().coincides(c.eval(0.3).unwrap()));
    /// ```
    #[must_use]
    pub fn contact(&self) -> E {
        crate::projective::wrap(self.basis[0])
    }

    /// The common tangent e₀ ∨ e₁ of the curve and all its osculating
    /// conics (for planes: the common generator e₀ ∩ e₁).
    ///
    /// ```
    /// use developable::prelude::*;
    /// use glam::DVec3;
    /// let c = BezierCurve::from_weighted(&[DVec3::ZERO, DVec3::X, DVec3::Y], &[1.0, 2.0, 1.0]).unwrap();
    /// let family = c.osculating_conics(0.3).unwrap();
    /// assert!(family.tangent().coincides(c.tangent_line(0.3).unwrap()));
    /// ```
    #[must_use]
    pub fn tangent(&self) -> Line {
        let e = |v| crate::projective::wrap::<E>(v);
        <E as crate::projective::Sealed>::line_of(e(self.basis[0]), e(self.basis[1]))
            .expect("checked: e₀ and e₁ are independent")
    }

    /// The common osculant O = e₀ ∧ e₁ ∧ e₂: the osculating plane of a
    /// curve of points, the point of regression (the cones' common vertex)
    /// of a curve of planes.
    ///
    /// ```
    /// use developable::prelude::*;
    /// use glam::DVec4;
    /// let u = DualBezier::new(vec![DVec4::X, DVec4::Y, DVec4::new(0.0, 0.0, 1.0, -1.0),
    ///     DVec4::new(1.0, 1.0, 1.0, -3.0)]).unwrap();
    /// let family = u.osculating_cones(0.25).unwrap();
    /// assert!(family.osculant().coincides(u.regression_point(0.25).unwrap()));
    /// ```
    #[must_use]
    pub fn osculant(&self) -> E::Dual {
        crate::projective::wrap(self.osculant)
    }

    /// The special osculating conic of eq. 5, K(0, 0) (the one
    /// [`RationalBezier::osculating_conic`] returns).
    ///
    /// ```
    /// use developable::prelude::*;
    /// use glam::DVec3;
    /// let c = BezierCurve::from_weighted(&[DVec3::ZERO, DVec3::X, DVec3::Y, DVec3::Z], &[1.0; 4]).unwrap();
    /// let k = c.osculating_conics(0.5).unwrap().special();
    /// assert!((k.curvature(0.0).unwrap() - c.curvature(0.5).unwrap()).abs() < 1e-12);
    /// ```
    #[must_use]
    pub fn special(&self) -> RationalBezier<E> {
        RationalBezier::new(self.basis.to_vec()).expect("checked: finite and independent")
    }

    /// The image of the special conic under the perspective collineation
    /// X ↦ X + (h·X)·Z with axis e₀e₁ and centre Z on it (Fig. 2), written
    /// with (μ, ν) for (h·e₂)·Z = μ·e₀ + ν·e₁:
    ///
    /// ```text
    /// K(μ, ν) = [e₀, e₁, e₂ + μ·e₀ + ν·e₁]
    /// ```
    ///
    /// Every osculating conic is K(μ, ν) for exactly one (μ, ν); K(0, 0) is
    /// the special conic. Contact is at parameter 0. Errors for μ or ν not
    /// finite, or a third vector that overflows.
    ///
    /// ```
    /// use developable::prelude::*;
    /// use glam::DVec3;
    /// let c = BezierCurve::from_weighted(&[DVec3::ZERO, DVec3::X, DVec3::new(2.0, 1.0, 0.0),
    ///     DVec3::new(2.0, 3.0, 1.0)], &[1.0, 2.0, 0.5, 1.0]).unwrap();
    /// let k = c.osculating_conics(0.2).unwrap().member(3.0, 2.0).unwrap();
    /// // Same point, tangent, osculating plane and curvature at the contact.
    /// assert!((k.curvature(0.0).unwrap() - c.curvature(0.2).unwrap()).abs() < 1e-12);
    /// assert!(k.osculating_plane(0.0).unwrap().coincides(c.osculating_plane(0.2).unwrap()));
    /// ```
    pub fn member(&self, mu: f64, nu: f64) -> Result<RationalBezier<E>, Error> {
        for value in [mu, nu] {
            if !value.is_finite() {
                return Err(Error::InvalidArgument {
                    what: Argument::ConicParameter,
                    value,
                });
            }
        }
        let [e0, e1, e2] = self.basis;
        RationalBezier::new(vec![e0, e1, e2 + mu * e0 + nu * e1])
    }

    /// The osculating conic that touches the line ℓ at the element A (for
    /// planes: the cone with tangent plane A along the generator ℓ), as the
    /// segment from the contact element (parameter 0) to A (parameter 1),
    /// running from the contact in the curve's direction:
    ///
    /// ```text
    /// K = [e₀,  √|a₂|·(e₁ − (l₁/l₀)·e₀),  sign(a₂)·A]
    /// ```
    ///
    /// where A = a₀e₀ + a₁e₁ + a₂e₂ and l = (l₀, l₁, l₂) are the line
    /// coordinates of ℓ in the basis e₀, e₁, e₂ of the osculant. Derivation:
    /// the conic's middle point is T = ℓ ∩ e₀e₁ ∝ l₁e₀ − l₀e₁; in the basis
    /// (e₀, T, A) an osculating conic y² − 4xz + z(αy + βz) = 0 through A
    /// with tangent ℓ reads l₀²·u₁² − 4a₂·u₀u₂ = 0 whatever α, β, and the
    /// Bézier segment [e₀, w·T, s·A] reads u₁² = (4w²/s)·u₀u₂. Exactly one
    /// osculating conic touches ℓ at A (two conditions on the two-parameter
    /// family).
    ///
    /// Errors ([`Error::OsculatingConic`], scale-free
    /// [`INCIDENCE_TOLERANCE`] on unit vectors): A not incident with the
    /// osculant, A on the tangent, ℓ not through A or not incident with the
    /// osculant, ℓ through the contact element.
    ///
    /// ```
    /// use developable::prelude::*;
    /// use glam::DVec3;
    /// // The parabola (t, t², 0) at t = 0: the osculating conic touching the line
    /// // x = 1 at A = (1, 2, 0) is the ellipse through A with vertical tangent there.
    /// let c = BezierCurve::from_weighted(&[DVec3::new(0.0, 0.0, 0.0), DVec3::new(0.5, 0.0, 0.0),
    ///     DVec3::new(1.0, 1.0, 0.0)], &[1.0; 3]).unwrap();
    /// let p = |x, y| Point::from_cartesian(DVec3::new(x, y, 0.0)).unwrap();
    /// let ell = Line::from_points(p(1.0, 2.0), p(1.0, 0.0)).unwrap();
    /// let k = c.osculating_conics(0.0).unwrap().touching(p(1.0, 2.0), ell).unwrap();
    /// assert!((k.point(1.0).unwrap() - DVec3::new(1.0, 2.0, 0.0)).length() < 1e-15);
    /// assert!(k.tangent_line(1.0).unwrap().coincides(ell));
    /// assert!((k.curvature(0.0).unwrap() - c.curvature(0.0).unwrap()).abs() < 1e-14);
    /// ```
    pub fn touching(&self, element: E, tangent: Line) -> Result<RationalBezier<E>, Error> {
        let fail = |d| Err(Error::OsculatingConic(d));
        let unit = |v: DVec4| v / v.length();
        let a = unit(crate::projective::rescaled(element.vector()));
        let o = unit(self.osculant);
        if !(o.dot(a).abs() <= INCIDENCE_TOLERANCE) {
            return fail(ConicDefect::OffOsculant);
        }
        let [e0, e1, _] = self.basis;
        let (u0, u1) = (unit(e0), unit(e1));
        if !(wedge_vectors(u0, u1, a).length() > INCIDENCE_TOLERANCE) {
            return fail(ConicDefect::OnTangent);
        }
        let [p, q] = span_of::<E>(tangent).map(unit);
        if !(o.dot(p).abs() <= INCIDENCE_TOLERANCE
            && o.dot(q).abs() <= INCIDENCE_TOLERANCE
            && wedge_vectors(p, q, a).length() <= INCIDENCE_TOLERANCE)
        {
            return fail(ConicDefect::TangentNotIncident);
        }
        if !(wedge_vectors(p, q, u0).length() > INCIDENCE_TOLERANCE) {
            return fail(ConicDefect::TangentThroughContact);
        }
        let l = self.coordinates(p).cross(self.coordinates(q));
        let a2 = self.coordinates(a).z;
        let middle = a2.abs().sqrt() * (e1 - (l.y / l.x) * e0);
        let end = if a2 < 0.0 { -a } else { a };
        RationalBezier::new(vec![e0, middle, end])
    }

    /// The osculating conic segment with the Bézier triangle (e₀, T, Q):
    /// from the contact element to Q, with middle element T on the tangent
    /// (so the conic's tangent at Q passes through T). The same as
    /// [`touching`](Self::touching)`(Q, Q ∨ T)` (for planes Q ∩ T); the
    /// osculating conics through Q form a one-parameter family, and T
    /// picks one of them.
    ///
    /// ```text
    /// K = [e₀, w·T, s·Q],   w, s fixed by second-order contact (see touching)
    /// ```
    ///
    /// Errors as [`touching`](Self::touching), and
    /// [`ConicDefect::MiddleOffTangent`] when T is off the tangent or
    /// [`ConicDefect::TangentThroughContact`] when T is the contact element.
    ///
    /// ```
    /// use developable::prelude::*;
    /// use glam::DVec3;
    /// let w = std::f64::consts::FRAC_1_SQRT_2;
    /// // A quarter circle: its osculating conic through (−1, 0, 0) with middle point
    /// // (1, 2, 0) on the tangent x = 1 at (1, 0, 0).
    /// let c = BezierCurve::from_weighted(&[DVec3::X, DVec3::new(1.0, 1.0, 0.0), DVec3::Y], &[1.0, w, 1.0]).unwrap();
    /// let p = |x, y| Point::from_cartesian(DVec3::new(x, y, 0.0)).unwrap();
    /// let k = c.osculating_conics(0.0).unwrap().through(p(-1.0, 0.0), p(1.0, 2.0)).unwrap();
    /// assert!((k.point(1.0).unwrap() - DVec3::new(-1.0, 0.0, 0.0)).length() < 1e-15);
    /// assert!((k.curvature(0.0).unwrap() - 1.0).abs() < 1e-14);
    /// ```
    pub fn through(&self, element: E, middle: E) -> Result<RationalBezier<E>, Error> {
        let unit = |v: DVec4| v / v.length();
        let [e0, e1, _] = self.basis;
        let t = unit(crate::projective::rescaled(middle.vector()));
        if !(wedge_vectors(unit(e0), unit(e1), t).length() <= INCIDENCE_TOLERANCE) {
            return Err(Error::OsculatingConic(ConicDefect::MiddleOffTangent));
        }
        if !(crate::projective_distance(e0, t) > INCIDENCE_TOLERANCE) {
            return Err(Error::OsculatingConic(ConicDefect::TangentThroughContact));
        }
        let line = <E as crate::projective::Sealed>::line_of(element, middle)
            .ok_or(Error::OsculatingConic(ConicDefect::OnTangent))?;
        self.touching(element, line)
    }

    /// Coordinates of a vector of the osculant in the basis e₀, e₁, e₂:
    /// Cramer's rule with O as the fourth column, aᵢ = det[…, v, …, O]/(O·O).
    fn coordinates(&self, v: DVec4) -> DVec3 {
        let [e0, e1, e2] = self.basis;
        let o = self.osculant;
        let d = o.dot(o);
        DVec3::new(
            wedge_vectors(v, e1, e2).dot(o) / d,
            wedge_vectors(e0, v, e2).dot(o) / d,
            wedge_vectors(e0, e1, v).dot(o) / d,
        )
    }
}

impl OsculatingConics<Plane> {
    /// The osculating quadratic cone whose trace in α touches the line
    /// a = α ∩ β at the point A (§6, Fig. 10: the cone connecting the
    /// osculating conics of two boundary curves that touch a at A). With V
    /// the point of regression (the cones' vertex), it is the cone that
    /// touches the plane V ∨ a along the generator V ∨ A:
    ///
    /// ```text
    /// K = touching(V ∨ a, V ∨ A)
    /// ```
    ///
    /// as a dual quadratic from the generator (parameter 0) to the plane
    /// V ∨ a (parameter 1). Errors: α = β
    /// ([`Error::CoincidentReferencePlanes`]); A not on a, V on a
    /// ([`Error::OsculatingConic`]); and as [`touching`](Self::touching).
    ///
    /// ```
    /// use developable::prelude::*;
    /// use glam::{DVec3, DVec4};
    /// let u = DualBezier::new(vec![DVec4::new(1.0, 0.0, 0.2, -1.0), DVec4::new(0.3, 1.0, 0.0, -1.0),
    ///     DVec4::new(-1.0, 0.1, 0.4, -1.0), DVec4::new(-0.3, -1.0, 0.5, -1.2)]).unwrap();
    /// let (alpha, beta) = (Plane::XY, Plane::YZ);
    /// let a_point = Point::from_cartesian(DVec3::new(0.0, 4.0, 0.0)).unwrap(); // on the y-axis = α ∩ β
    /// let cone = u.osculating_cones(0.5).unwrap().touching_trace(alpha, beta, a_point).unwrap();
    /// let trace = cone.section(alpha).unwrap();
    /// let axis = Line::from_planes(alpha, beta).unwrap();
    /// assert!(trace.eval(1.0).unwrap().coincides(a_point));
    /// assert!(trace.tangent_line(1.0).unwrap().coincides(axis));
    /// ```
    pub fn touching_trace(
        &self,
        alpha: Plane,
        beta: Plane,
        point: Point,
    ) -> Result<RationalBezier<Plane>, Error> {
        let axis = Line::from_planes(alpha, beta).ok_or(Error::CoincidentReferencePlanes)?;
        if !axis.contains(point) {
            return Err(Error::OsculatingConic(ConicDefect::PointOffAxis));
        }
        let vertex = self.osculant();
        let plane = axis
            .join(vertex)
            .ok_or(Error::OsculatingConic(ConicDefect::RegressionPointOnAxis))?;
        let generator = Line::from_points(vertex, point)
            .ok_or(Error::OsculatingConic(ConicDefect::RegressionPointOnAxis))?;
        self.touching(plane, generator)
    }
}

/// Two vectors of the element kind spanning a line: two points on it, or
/// two planes through it.
fn span_of<E: Element>(line: Line) -> [DVec4; 2] {
    if E::KIND == <Point as Element>::KIND {
        let (p, q) = line.points();
        [p.vector(), q.vector()]
    } else {
        let (u, v) = line.planes();
        [u.vector(), v.vector()]
    }
}

impl<E: Element> RationalBezier<E> {
    /// All osculating conics (for planes: osculating quadratic cones) at
    /// the parameter t, from the special conic of
    /// [`RationalBezier::osculating_conic`] (eq. 5) and the perspective
    /// collineations of Fig. 2; see [`OsculatingConics`]. Errors for degree
    /// 1, t outside [0, 1], and where the tangent or the osculant (the
    /// osculating plane; the point of regression) is undefined.
    ///
    /// ```
    /// use developable::prelude::*;
    /// use glam::DVec3;
    /// let c = BezierCurve::from_weighted(&[DVec3::ZERO, DVec3::X, DVec3::new(2.0, 1.0, 0.0),
    ///     DVec3::new(2.0, 3.0, 1.0)], &[1.0, 2.0, 0.5, 1.0]).unwrap();
    /// let k = c.osculating_conics(0.6).unwrap().member(-0.5, 0.25).unwrap();
    /// assert!((k.curvature(0.0).unwrap() - c.curvature(0.6).unwrap()).abs() < 1e-11);
    /// ```
    pub fn osculating_conics(&self, t: f64) -> Result<OsculatingConics<E>, Error> {
        OsculatingConics::from_special(self.osculating_conic(t)?.control_vectors(), t)
    }
}

impl<E: Element> RationalBSpline<E> {
    /// All osculating conics (for planes: cones) at t, from the special
    /// conic of [`RationalBSpline::osculating_conic`]; see
    /// [`RationalBezier::osculating_conics`].
    ///
    /// ```
    /// use developable::prelude::*;
    /// use glam::DVec3;
    /// let c = BSplineCurve::from_weighted(KnotVector::clamped_uniform(3, 5).unwrap(),
    ///     &[DVec3::ZERO, DVec3::X, DVec3::new(2.0, 1.0, 0.0), DVec3::new(2.0, 3.0, 1.0), DVec3::Z],
    ///     &[1.0, 2.0, 0.5, 1.0, 1.0]).unwrap();
    /// let k = c.osculating_conics(0.7).unwrap().member(1.0, 1.0).unwrap();
    /// assert!((k.curvature(0.0).unwrap() - c.curvature(0.7).unwrap()).abs() < 1e-10);
    /// ```
    pub fn osculating_conics(&self, t: f64) -> Result<OsculatingConics<E>, Error> {
        OsculatingConics::from_special(self.osculating_conic(t)?.control_vectors(), t)
    }
}

impl RationalBezier<Plane> {
    /// All osculating quadratic cones of the developable along the
    /// generator at t (the plane-curve name of
    /// [`RationalBezier::osculating_conics`]).
    ///
    /// ```
    /// use developable::prelude::*;
    /// use glam::DVec4;
    /// let u = DualBezier::new(vec![DVec4::X, DVec4::Y, DVec4::new(0.0, 0.0, 1.0, -1.0),
    ///     DVec4::new(1.0, 1.0, 1.0, -3.0)]).unwrap();
    /// let cone = u.osculating_cones(0.5).unwrap().member(0.3, 0.1).unwrap();
    /// assert!(cone.generator(0.0).unwrap().coincides(u.generator(0.5).unwrap()));
    /// ```
    pub fn osculating_cones(&self, t: f64) -> Result<OsculatingConics<Plane>, Error> {
        self.osculating_conics(t)
    }
}

impl RationalBSpline<Plane> {
    /// All osculating quadratic cones along the generator at t (see
    /// [`RationalBezier::osculating_cones`]).
    ///
    /// ```
    /// use developable::prelude::*;
    /// use glam::DVec4;
    /// let u = DualBSpline::new(KnotVector::clamped_uniform(3, 5).unwrap(), vec![
    ///     DVec4::new(0.0, 0.0, -1.0, 0.0), DVec4::new(0.0, 1.0, -1.0, 0.0),
    ///     DVec4::new(-1.0, 2.0, -1.0, 0.0), DVec4::new(-3.0, 3.0, -1.0, 1.0),
    ///     DVec4::new(-4.0, 1.0, 0.5, 1.0)]).unwrap();
    /// let family = u.osculating_cones(0.7).unwrap();
    /// assert!(family.osculant().coincides(u.regression_point(0.7).unwrap()));
    /// ```
    pub fn osculating_cones(&self, t: f64) -> Result<OsculatingConics<Plane>, Error> {
        self.osculating_conics(t)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Continuity, DualBezier, PlaneCurve, PointCurve, geometric_continuity};

    #[test]
    fn members_osculate_and_differ() {
        let c = crate::fixtures::rational_cubic();
        let (head, _) = c.split(0.35).unwrap();
        let family = c.osculating_conics(0.35).unwrap();
        for (mu, nu) in [(0.0, 0.0), (1.0, 0.0), (0.0, -2.0), (5.0, 3.0)] {
            let k = family.member(mu, nu).unwrap();
            assert_eq!(geometric_continuity(&head, &k), Continuity::G2, "{mu} {nu}");
        }
        // Distinct parameters, distinct conics: a point of one is off the other.
        let k1 = family.member(1.0, 0.0).unwrap();
        let p = k1.eval(0.7).unwrap();
        let osc = c.osculating_plane(0.35).unwrap();
        assert!(osc.contains(p));
        assert!(family.member(f64::NAN, 0.0).is_err());
    }

    #[test]
    fn touching_is_unique_and_checked() {
        let c = crate::fixtures::rational_cubic();
        let family = c.osculating_conics(0.5).unwrap();
        let osc = c.osculating_plane(0.5).unwrap();
        let k = family.member(0.4, -0.7).unwrap();
        // The conic touching k's tangent at k's point is k itself.
        let (a, ell) = (k.eval(0.6).unwrap(), k.tangent_line(0.6).unwrap());
        let k2 = family.touching(a, ell).unwrap();
        for s in [0.1, 0.5, 0.9] {
            assert!(osc.contains(k2.eval(s).unwrap()));
        }
        // The segment is on k: touching again at one of its own points
        // ends there.
        let q = k2.eval(0.3).unwrap();
        let m = family.touching(q, k2.tangent_line(0.3).unwrap()).unwrap();
        assert!(m.eval(1.0).unwrap().coincides(q));
        let (head, _) = c.split(0.5).unwrap();
        assert_eq!(geometric_continuity(&head, &k2), Continuity::G2);
        // Errors.
        let off = Point::from_cartesian(DVec3::new(7.0, -3.0, 11.0)).unwrap();
        assert_eq!(
            family.touching(off, ell),
            Err(Error::OsculatingConic(ConicDefect::OffOsculant))
        );
        let on_tangent = c.tangent_line(0.5).unwrap().points().0;
        assert_eq!(
            family.touching(on_tangent, ell),
            Err(Error::OsculatingConic(ConicDefect::OnTangent))
        );
        let through_contact = Line::from_points(a, c.eval(0.5).unwrap()).unwrap();
        assert_eq!(
            family.touching(a, through_contact),
            Err(Error::OsculatingConic(ConicDefect::TangentThroughContact))
        );
        assert_eq!(
            family.touching(a, c.tangent_line(0.5).unwrap()),
            Err(Error::OsculatingConic(ConicDefect::TangentNotIncident))
        );
    }

    #[test]
    fn cones_touching_a_trace() {
        let u = DualBezier::new(vec![
            DVec4::new(1.0, 0.0, 0.2, -1.0),
            DVec4::new(0.3, 1.0, 0.0, -1.0),
            DVec4::new(-1.0, 0.1, 0.4, -1.0),
            DVec4::new(-0.3, -1.0, 0.5, -1.2),
        ])
        .unwrap();
        let family = u.osculating_cones(0.3).unwrap();
        let (alpha, beta) = (
            Plane::XY,
            Plane::from_equation(0.0, 0.0, 1.0, -2.0).unwrap(),
        );
        // Parallel planes: a is at infinity, A a point at infinity on it.
        let a = Point::at_infinity(DVec3::new(1.0, 2.0, 0.0)).unwrap();
        let cone = family.touching_trace(alpha, beta, a).unwrap();
        let trace = cone.section(alpha).unwrap();
        assert!(trace.eval(1.0).unwrap().coincides(a));
        assert!(
            trace
                .tangent_line(1.0)
                .unwrap()
                .coincides(Line::from_planes(alpha, beta).unwrap())
        );
        let (head, _) = u.split(0.3).unwrap();
        assert_eq!(geometric_continuity(&head, &cone), Continuity::G2);
        assert_eq!(
            family.touching_trace(alpha, alpha, a),
            Err(Error::CoincidentReferencePlanes)
        );
        assert_eq!(
            family.touching_trace(alpha, beta, Point::ORIGIN),
            Err(Error::OsculatingConic(ConicDefect::PointOffAxis))
        );
    }
}
