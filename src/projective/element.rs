//! The two kinds of elements a curve can be made of: points and planes.

use std::fmt::Debug;

use glam::DVec4;

use super::{Plane, Point, Projectivity, projective_distance};
use crate::Error;

pub(crate) mod sealed {
    use glam::DVec4;

    /// Seals [`Element`](super::Element) and lets the crate wrap vectors
    /// it knows to be valid without re-checking them.
    pub trait Sealed: Sized {
        /// What a curve of this kind lacks where its tangent (the line of
        /// two consecutive elements) is undefined.
        const TANGENT: crate::Undefined;
        /// What it lacks where its osculant (the dual element of three
        /// consecutive elements) is undefined.
        const OSCULANT: crate::Undefined;
        /// Wraps a vector known to be finite and non-zero.
        fn wrap(v: DVec4) -> Self;
        /// The line of two elements: their join (points) or meet (planes).
        fn line_of(a: Self, b: Self) -> Option<crate::Line>;
    }
    impl Sealed for super::Point {
        const TANGENT: crate::Undefined = crate::Undefined::TangentLine;
        const OSCULANT: crate::Undefined = crate::Undefined::OsculatingPlane;
        fn wrap(v: DVec4) -> Self {
            super::Point(v)
        }
        fn line_of(a: Self, b: Self) -> Option<crate::Line> {
            crate::Line::from_points(a, b)
        }
    }
    impl Sealed for super::Plane {
        const TANGENT: crate::Undefined = crate::Undefined::Generator;
        const OSCULANT: crate::Undefined = crate::Undefined::RegressionPoint;
        fn wrap(v: DVec4) -> Self {
            super::Plane(v)
        }
        fn line_of(a: Self, b: Self) -> Option<crate::Line> {
            crate::Line::from_planes(a, b)
        }
    }
}

/// A projective element represented by a non-zero homogeneous 4-vector:
/// a [`Point`] or a [`Plane`].
///
/// By the principle of duality every curve algorithm of the crate is written
/// once over the raw vectors and serves both kinds; this trait only says how
/// to wrap and unwrap a vector and how a projective map acts on it
/// (`X ↦ M·X` for points, `V ↦ M⁻ᵀ·V` for planes, so that incidence
/// `V·X = 0` is kept). It is sealed: points and planes are the only kinds.
///
/// ```
/// use developable::{Element, Plane, Point};
/// use glam::DVec3;
/// let p = Point::from_cartesian(DVec3::new(1.0, 2.0, 0.0)).unwrap();
/// // A point and a plane are incident when their vectors are orthogonal.
/// assert_eq!(p.incidence(Plane::XY), 0.0);
/// assert_eq!(<Point as Element>::KIND, "point");
/// ```
pub trait Element: Copy + Debug + PartialEq + sealed::Sealed + 'static {
    /// The dual kind: planes for points, points for planes.
    type Dual: Element<Dual = Self>;

    /// "point" or "plane", for messages.
    const KIND: &'static str;

    /// The homogeneous vector (weight last for points, (a, b, c, d) for planes).
    ///
    /// ```
    /// use developable::{Element, Plane};
    /// assert_eq!(Plane::XY.vector(), glam::DVec4::Z);
    /// ```
    fn vector(self) -> DVec4;

    /// Wraps a vector; errors when it is zero or not finite.
    ///
    /// ```
    /// use developable::{Element, Point};
    /// use glam::DVec4;
    /// assert_eq!(<Point as Element>::from_vector(DVec4::W).unwrap(), Point::ORIGIN);
    /// assert!(<Point as Element>::from_vector(DVec4::ZERO).is_err());
    /// ```
    fn from_vector(v: DVec4) -> Result<Self, Error>;

    /// The action of a projective map on a vector of this kind.
    ///
    /// ```
    /// use developable::{Element, Plane, Point, Projectivity};
    /// use glam::{DVec3, DVec4};
    /// let t = Projectivity::translation(DVec3::Z).unwrap();
    /// assert_eq!(<Point as Element>::map_vector(&t, DVec4::W), DVec4::new(0.0, 0.0, 1.0, 1.0));
    /// assert_eq!(<Plane as Element>::map_vector(&t, DVec4::Z), DVec4::new(0.0, 0.0, 1.0, -1.0));
    /// ```
    fn map_vector(map: &Projectivity, v: DVec4) -> DVec4;

    /// The image under a projective map.
    ///
    /// ```
    /// use developable::{Element, Point, Projectivity};
    /// use glam::DVec3;
    /// let t = Projectivity::translation(DVec3::X).unwrap();
    /// assert_eq!(Point::ORIGIN.transformed(&t).to_cartesian(), Some(DVec3::X));
    /// ```
    #[must_use]
    fn transformed(self, map: &Projectivity) -> Self;

    /// The incidence form `self · other`; zero when the element lies on
    /// its dual (a point on a plane, a plane through a point).
    ///
    /// ```
    /// use developable::{Element, Plane, Point};
    /// use glam::DVec3;
    /// let p = Point::from_cartesian(DVec3::new(0.0, 0.0, 2.0)).unwrap();
    /// assert_eq!(p.incidence(Plane::XY), 2.0); // z·w
    /// assert_eq!(Plane::XY.incidence(p), 2.0);
    /// ```
    #[inline]
    #[must_use]
    fn incidence(self, other: Self::Dual) -> f64 {
        self.vector().dot(other.vector())
    }

    /// Scale-free incidence test `|V·X| ≤ tol·‖V‖·‖X‖`.
    ///
    /// ```
    /// use developable::{Element, Plane, Point};
    /// use glam::DVec3;
    /// let p = Point::from_cartesian(DVec3::new(1.0, 0.0, 1e-6)).unwrap();
    /// assert!(p.is_incident_within(Plane::XY, 1e-5) && !p.is_incident_within(Plane::XY, 1e-8));
    /// ```
    #[inline]
    #[must_use]
    fn is_incident_within(self, other: Self::Dual, tol: f64) -> bool {
        let (a, b) = (
            super::rescaled(self.vector()),
            super::rescaled(other.vector()),
        );
        super::is_negligible(a.dot(b), a.length() * b.length(), tol)
    }

    /// Whether two elements are the same projective element within the
    /// default scale-free [`INCIDENCE_TOLERANCE`](crate::INCIDENCE_TOLERANCE)
    /// (see [`projective_distance`]).
    ///
    /// ```
    /// use developable::{Element, Plane};
    /// let h = Plane::from_equation(0.0, 0.0, -3.0, 0.0).unwrap();
    /// assert!(h.coincides(Plane::XY) && !h.coincides(Plane::YZ));
    /// ```
    #[inline]
    #[must_use]
    fn coincides(self, other: Self) -> bool {
        self.coincides_within(other, super::INCIDENCE_TOLERANCE)
    }

    /// Whether two elements are the same projective element, up to a
    /// scale-free tolerance ([`projective_distance`] ≤ `tol`).
    ///
    /// ```
    /// use developable::{Element, Point};
    /// use glam::DVec3;
    /// let p = Point::from_cartesian(DVec3::new(1.0, 0.0, 0.0)).unwrap();
    /// let q = Point::from_cartesian(DVec3::new(1.0, 1e-6, 0.0)).unwrap();
    /// assert!(p.coincides_within(q, 1e-5) && !p.coincides_within(q, 1e-8));
    /// ```
    #[inline]
    #[must_use]
    fn coincides_within(self, other: Self, tol: f64) -> bool {
        projective_distance(self.vector(), other.vector()) <= tol
    }
}

impl Element for Point {
    type Dual = Plane;
    const KIND: &'static str = "point";

    #[inline]
    fn vector(self) -> DVec4 {
        self.homogeneous()
    }

    fn from_vector(v: DVec4) -> Result<Self, Error> {
        Point::from_homogeneous(v)
    }

    #[inline]
    fn map_vector(map: &Projectivity, v: DVec4) -> DVec4 {
        map.matrix() * v
    }

    fn transformed(self, map: &Projectivity) -> Self {
        map.apply_point(self)
    }
}

impl Element for Plane {
    type Dual = Point;
    const KIND: &'static str = "plane";

    #[inline]
    fn vector(self) -> DVec4 {
        self.homogeneous()
    }

    fn from_vector(v: DVec4) -> Result<Self, Error> {
        Plane::from_homogeneous(v)
    }

    #[inline]
    fn map_vector(map: &Projectivity, v: DVec4) -> DVec4 {
        map.inverse_transpose() * v
    }

    fn transformed(self, map: &Projectivity) -> Self {
        map.apply_plane(self)
    }
}
