//! What only a curve of planes has: the generator and the point of the
//! line of regression ([Pottmann & Farin 1995], §4; `MATH.md` §3).
//!
//! [Pottmann & Farin 1995]: https://doi.org/10.1016/0167-8396(94)00031-M

use super::RationalCurve;
use crate::{Error, Line, Plane, Point, wedge};

/// The envelope geometry of a rational curve of planes U(t), i.e. of a
/// developable surface in dual form (implemented for every
/// [`RationalCurve`] of [`Plane`]s):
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
/// let u = DualBezier::try_new(vec![DVec4::new(1.0, 0.0, -1.0, 0.0),
///     DVec4::new(0.0, 1.0, -1.0, 0.0), DVec4::new(-1.0, 0.0, -1.0, 0.0)]).unwrap();
/// let g = u.generator(0.5).unwrap();
/// assert!(g.lies_in(u.eval(0.5).unwrap()));
/// assert_eq!(u.regression_point(0.5).unwrap().to_cartesian(), Some(glam::DVec3::ZERO));
/// ```
pub trait PlaneCurve: RationalCurve<Element = Plane> {
    /// The tangent plane U(t) (an alias of [`RationalCurve::eval`]).
    fn tangent_plane(&self, t: f64) -> Result<Plane, Error> {
        self.eval(t)
    }

    /// The generator (ruling) at t: the line of the two planes of the
    /// penultimate step. Errors where they coincide.
    fn generator(&self, t: f64) -> Result<Line, Error> {
        let [a, b] = self.penultimate(t)?;
        let deg = || Error::Degenerate {
            what: "generator",
            t,
        };
        let (u, v) = (
            Plane::try_from_homogeneous(a).map_err(|_| deg())?,
            Plane::try_from_homogeneous(b).map_err(|_| deg())?,
        );
        Line::from_planes(u, v).ok_or_else(deg)
    }

    /// The point of the line of regression at t: the common point of the
    /// three planes of the antepenultimate step (a cone's vertex; at
    /// infinity for a cylinder). Errors for degree 1 (a pencil of planes)
    /// and where the three planes share a line.
    fn regression_point(&self, t: f64) -> Result<Point, Error> {
        let [a, b, c] = self.antepenultimate(t)?;
        let deg = || Error::Degenerate {
            what: "point of regression",
            t,
        };
        let p = |v| Plane::try_from_homogeneous(v).map_err(|_| deg());
        wedge(p(a)?, p(b)?, p(c)?).ok_or_else(deg)
    }
}

impl<C: RationalCurve<Element = Plane> + ?Sized> PlaneCurve for C {}
