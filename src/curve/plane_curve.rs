//! What only a curve of planes has: the generator and the point of the
//! line of regression ([Pottmann & Farin 1995], §4; `MATH.md` §3).
//!
//! [Pottmann & Farin 1995]: https://doi.org/10.1016/0167-8396(94)00031-M

use super::RationalCurve;
use crate::developable::{CLASSIFICATION_TOLERANCE, Classification};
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
    ///
    /// ```
    /// use developable::{DualBezier, Plane, PlaneCurve};
    /// use glam::DVec4;
    /// let u = DualBezier::try_new(vec![DVec4::X, DVec4::Y]).unwrap();
    /// assert_eq!(u.tangent_plane(0.0).unwrap(), Plane::YZ);
    /// ```
    fn tangent_plane(&self, t: f64) -> Result<Plane, Error> {
        self.eval(t)
    }

    /// The generator (ruling) at t: the line of the two planes of the
    /// penultimate step. Errors where they coincide.
    ///
    /// ```
    /// use developable::{DualBezier, Plane, PlaneCurve};
    /// use glam::DVec4;
    /// // The first generator is the line of the first two control planes.
    /// let u = DualBezier::try_new(vec![DVec4::X, DVec4::Y, DVec4::new(0.0, 0.0, 1.0, -1.0)]).unwrap();
    /// let g = u.generator(0.0).unwrap();
    /// assert!(g.lies_in(Plane::YZ) && g.lies_in(Plane::ZX));
    /// ```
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
    ///
    /// ```
    /// use developable::{DualBezier, PlaneCurve};
    /// use glam::{DVec3, DVec4};
    /// // D₀*, D₁*, D₂* meet in the first point of regression: here (0, 0, 1).
    /// let u = DualBezier::try_new(vec![DVec4::X, DVec4::Y, DVec4::new(0.0, 0.0, 1.0, -1.0)]).unwrap();
    /// assert_eq!(u.regression_point(0.0).unwrap().to_cartesian(), Some(DVec3::Z));
    /// ```
    fn regression_point(&self, t: f64) -> Result<Point, Error> {
        let [a, b, c] = self.antepenultimate(t)?;
        let deg = || Error::Degenerate {
            what: "point of regression",
            t,
        };
        let p = |v| Plane::try_from_homogeneous(v).map_err(|_| deg());
        wedge(p(a)?, p(b)?, p(c)?).ok_or_else(deg)
    }

    /// The kind of developable (plane, pencil, cone, cylinder, tangent
    /// surface) with the default [`CLASSIFICATION_TOLERANCE`]; see
    /// [`Classification`] for the scale-free measure.
    ///
    /// ```
    /// use developable::{DevelopableKind, DualBezier, PlaneCurve};
    /// use glam::{DVec3, DVec4};
    /// // Three tangent planes of the cylinder x² + y² = 1.
    /// let u = DualBezier::try_new(vec![DVec4::new(1.0, 0.0, 0.0, -1.0),
    ///     DVec4::new(1.0, 1.0, 0.0, -1.0), DVec4::new(0.0, 1.0, 0.0, -1.0)]).unwrap();
    /// match u.classify().kind {
    ///     DevelopableKind::Cylinder(d) => assert!(d.cross(DVec3::Z).length() < 1e-15),
    ///     k => panic!("{k:?}"),
    /// }
    /// ```
    fn classify(&self) -> Classification {
        crate::developable::classify(self, CLASSIFICATION_TOLERANCE, None)
    }

    /// [`PlaneCurve::classify`] with a caller's tolerance on the singular
    /// value ratios σₖ/σ₁.
    ///
    /// ```
    /// use developable::{DevelopableKind, DualBezier, PlaneCurve};
    /// use glam::DVec4;
    /// // Three planes through the z-axis, one tilted by 1e-7: a pencil within 1e-6.
    /// let u = DualBezier::try_new(vec![DVec4::X, DVec4::Y, DVec4::new(1.0, 1.0, 1e-7, 0.0)]).unwrap();
    /// assert!(matches!(u.classify_within(1e-6).kind, DevelopableKind::Pencil(_)));
    /// assert!(!matches!(u.classify().kind, DevelopableKind::Pencil(_)));
    /// ```
    fn classify_within(&self, tol: f64) -> Classification {
        crate::developable::classify(self, tol, None)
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
    /// let u = DualBezier::try_new(vec![DVec4::new(1.0, 0.0, 1.0, -1.0),
    ///     DVec4::new(0.0, 1.0, 1.0, -1.0), DVec4::new(-1.0, 0.0, 1.0, -1.0 + 1e-9),
    ///     DVec4::new(0.0, -1.0, 1.0, -1.0)]).unwrap();
    /// assert!(matches!(u.classify_with_size(1.0, 1e-6).kind, DevelopableKind::Cone(_)));
    /// assert_eq!(u.classify_with_size(1.0, 1e-12).kind, DevelopableKind::Tangent);
    /// ```
    fn classify_with_size(&self, size: f64, tol: f64) -> Classification {
        let size = (size > 0.0 && size.is_finite()).then_some(size);
        crate::developable::classify(self, tol, size)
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
    /// use developable::{DualBezier, FrameChoice, Plane, PlaneCurve, Point};
    /// use glam::DVec3;
    /// // A convex tent of three planes through the x-axis direction … between y = 0 and y = 1.
    /// let pl = |a, b, c, d| Plane::from_equation(a, b, c, d).unwrap();
    /// let planes = [pl(1.0, 0.0, 1.0, -1.0), pl(0.2, 0.0, 1.0, -1.2), pl(-1.0, 0.0, 1.0, -1.0)];
    /// let inside = Point::from_cartesian(DVec3::new(0.0, 0.5, 0.0)).unwrap();
    /// let convex = DualBezier::with_default_frames(&planes, &FrameChoice::Convex { inside }).unwrap();
    /// let (alpha, beta) = (Plane::ZX, pl(0.0, 1.0, 0.0, -1.0));
    /// assert!(convex.satisfies_convexity_criterion(alpha, beta));
    /// let other = DualBezier::with_default_frames(&planes, &FrameChoice::Signs(vec![false, true])).unwrap();
    /// assert!(!other.satisfies_convexity_criterion(alpha, beta));
    /// ```
    fn satisfies_convexity_criterion(&self, alpha: Plane, beta: Plane) -> bool {
        crate::developable::convexity_criterion(self.control_vectors(), alpha, beta)
    }
}

impl<C: RationalCurve<Element = Plane> + ?Sized> PlaneCurve for C {}
