//! Planes of P³ in homogeneous coordinates.

use glam::{DVec3, DVec4};

use super::{DEPENDENCE_TOLERANCE, INCIDENCE_TOLERANCE, Point, is_negligible};
use crate::Error;
use crate::error::check_homogeneous;

/// A plane of real projective 3-space: a non-zero, finite homogeneous vector
/// `V = (a, b, c, d)` ([notes](crate::math) §1),
///
/// ```text
/// V = { X : V·X = a·x + b·y + c·z + d·w = 0 },   Euclidean normal n = (a, b, c)
/// ```
///
/// (0, 0, 0, 1) is the plane at infinity. λV is the same plane for λ ≠ 0.
/// A plane is the dual of a [`Point`]: every curve algorithm serves both,
/// and a curve of planes is a developable surface.
///
/// ```
/// use developable::{Plane, Point};
/// use glam::DVec3;
/// let h = Plane::from_equation(0.0, 0.0, 1.0, -2.0).unwrap(); // z = 2
/// assert!(h.contains(Point::from_cartesian(DVec3::new(5.0, -1.0, 2.0)).unwrap()));
/// ```
///
/// # Equality
///
/// As for [`Point`]: `==` compares the raw vectors (so `Plane(2V) !=
/// Plane(V)`, and `−V`, the same plane with the opposite normal, differs
/// too); the `approx` traits ([`approx::relative_eq!`], …) compare the
/// unit-normalized vectors `V̂ = (V/m)/‖V/m‖` up to one sign, ε being the
/// largest absolute coordinate difference (default `8·f64::EPSILON`);
/// [`coincides`](crate::Element::coincides) /
/// [`coincides_within`](crate::Element::coincides_within) test the sine of
/// the angle between the vectors ([`projective_distance`](crate::projective_distance))
/// against a geometric tolerance (1e-9 by default). None of them sees the
/// orientation; see [`orient_planes`](crate::orient_planes) for choosing it.
///
/// ```
/// use approx::assert_relative_eq;
/// use developable::{Element, Plane};
/// let h = Plane::from_equation(0.0, 0.0, 1.0, -2.0).unwrap(); // z = 2
/// let k = Plane::from_equation(0.0, 0.0, -3.0, 6.0).unwrap(); // z = 2, normal −z
/// assert_ne!(h, k);
/// assert_relative_eq!(h, k);
/// assert!(h.coincides(k) && h.normal().dot(k.normal()) < 0.0);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(try_from = "DVec4", into = "DVec4")
)]
pub struct Plane(pub(crate) DVec4);

impl TryFrom<DVec4> for Plane {
    type Error = Error;

    /// Validates a homogeneous vector (finite, non-zero).
    fn try_from(v: DVec4) -> Result<Self, Error> {
        Plane::from_homogeneous(v)
    }
}

impl From<Plane> for DVec4 {
    fn from(x: Plane) -> DVec4 {
        x.0
    }
}

impl Plane {
    /// The plane z = 0.
    pub const XY: Plane = Plane(DVec4::Z);
    /// The plane x = 0.
    pub const YZ: Plane = Plane(DVec4::X);
    /// The plane y = 0.
    pub const ZX: Plane = Plane(DVec4::Y);
    /// The plane at infinity w = 0.
    pub const AT_INFINITY: Plane = Plane(DVec4::W);

    /// A plane from homogeneous coordinates; errors when they are zero or
    /// not finite.
    ///
    /// ```
    /// use developable::Plane;
    /// use glam::DVec4;
    /// assert_eq!(Plane::from_homogeneous(DVec4::W).unwrap(), Plane::AT_INFINITY);
    /// assert!(Plane::from_homogeneous(DVec4::ZERO).is_err());
    /// ```
    pub fn from_homogeneous(v: DVec4) -> Result<Plane, Error> {
        check_homogeneous(v, 0)?;
        Ok(Plane(v))
    }

    /// The plane a·x + b·y + c·z + d = 0.
    ///
    /// ```
    /// use developable::Plane;
    /// assert_eq!(Plane::from_equation(0.0, 0.0, 1.0, 0.0).unwrap(), Plane::XY);
    /// ```
    pub fn from_equation(a: f64, b: f64, c: f64, d: f64) -> Result<Plane, Error> {
        Plane::from_homogeneous(DVec4::new(a, b, c, d))
    }

    /// The plane through the Cartesian point p with normal n:
    /// `V = (n, −n·p)`. Errors for a zero normal or non-finite input.
    ///
    /// ```
    /// use developable::{Plane, Point};
    /// use glam::DVec3;
    /// let p = DVec3::new(1.0, 2.0, 3.0);
    /// let h = Plane::from_point_normal(p, DVec3::new(0.0, 1.0, 1.0)).unwrap();
    /// assert!(h.contains(Point::from_cartesian(p).unwrap()));
    /// ```
    pub fn from_point_normal(point: DVec3, normal: DVec3) -> Result<Plane, Error> {
        if normal == DVec3::ZERO {
            return Err(Error::ZeroVector {
                at: crate::Index::Element(0),
            });
        }
        Plane::from_homogeneous(normal.extend(-normal.dot(point)))
    }

    /// The plane through three points, `None` if they are collinear
    /// (dual of [`Point::meet`]; see [`crate::wedge`]).
    ///
    /// ```
    /// use developable::{Plane, Point};
    /// use glam::DVec3;
    /// let p = |x, y, z| Point::from_cartesian(DVec3::new(x, y, z)).unwrap();
    /// let h = Plane::through(p(0.0, 0.0, 1.0), p(1.0, 0.0, 1.0), p(0.0, 1.0, 1.0)).unwrap();
    /// assert!(h.contains(p(7.0, -3.0, 1.0)));
    /// ```
    #[must_use]
    pub fn through(a: Point, b: Point, c: Point) -> Option<Plane> {
        super::wedge(a, b, c)
    }

    /// The homogeneous vector (a, b, c, d).
    ///
    /// ```
    /// use developable::Plane;
    /// assert_eq!(Plane::from_equation(1.0, 2.0, 3.0, 4.0).unwrap().homogeneous(), glam::DVec4::new(1.0, 2.0, 3.0, 4.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn homogeneous(self) -> DVec4 {
        self.0
    }

    /// The Euclidean normal (a, b, c), not normalized.
    ///
    /// ```
    /// use developable::Plane;
    /// assert_eq!(Plane::from_equation(0.0, 2.0, 0.0, -1.0).unwrap().normal(), glam::DVec3::new(0.0, 2.0, 0.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn normal(self) -> DVec3 {
        self.0.truncate()
    }

    /// Whether this is the plane at infinity within the scale-free
    /// tolerance `‖n‖ ≤ τ·‖V‖`, τ = [`DEPENDENCE_TOLERANCE`].
    ///
    /// ```
    /// use developable::Plane;
    /// assert!(Plane::AT_INFINITY.is_at_infinity() && !Plane::XY.is_at_infinity());
    /// ```
    #[must_use]
    pub fn is_at_infinity(self) -> bool {
        let v = super::rescaled(self.0);
        v.truncate().length() <= DEPENDENCE_TOLERANCE * v.length()
    }

    /// The same plane with unit homogeneous vector `V/‖V‖`.
    ///
    /// ```
    /// use developable::Plane;
    /// let h = Plane::from_equation(0.0, 3.0, 0.0, 4.0).unwrap().unit_vector();
    /// assert!((h.homogeneous().length() - 1.0).abs() < 1e-15);
    /// ```
    #[must_use]
    pub fn unit_vector(self) -> Plane {
        let v = self.0 / self.0.abs().max_element();
        Plane(v / v.length())
    }

    /// The Euclidean normalization `V/‖n‖` (Hesse normal form: unit normal,
    /// d = minus the distance from the origin), `None` for the plane at
    /// infinity.
    ///
    /// ```
    /// use developable::Plane;
    /// let h = Plane::from_equation(0.0, 0.0, -2.0, 4.0).unwrap().hesse_form().unwrap(); // z = 2
    /// assert_eq!(h.homogeneous(), glam::DVec4::new(0.0, 0.0, -1.0, 2.0));
    /// ```
    #[must_use]
    pub fn hesse_form(self) -> Option<Plane> {
        if self.is_at_infinity() {
            return None;
        }
        let v = self.0 / self.0.abs().max_element();
        Some(Plane(v / v.truncate().length()))
    }

    /// Incidence with the default scale-free tolerance:
    /// `|V·X| ≤ τ·‖V‖‖X‖`, τ = [`INCIDENCE_TOLERANCE`].
    ///
    /// ```
    /// use developable::{Plane, Point};
    /// use glam::DVec3;
    /// assert!(Plane::XY.contains(Point::at_infinity(DVec3::X).unwrap()));
    /// assert!(!Plane::XY.contains(Point::from_cartesian(DVec3::Z).unwrap()));
    /// ```
    #[must_use]
    pub fn contains(self, point: Point) -> bool {
        self.contains_within(point, INCIDENCE_TOLERANCE)
    }

    /// Incidence with a caller's scale-free tolerance:
    /// `|V·X| ≤ tol·‖V‖‖X‖`.
    ///
    /// ```
    /// use developable::{Plane, Point};
    /// use glam::DVec3;
    /// let p = Point::from_cartesian(DVec3::new(0.0, 0.0, 1e-6)).unwrap();
    /// assert!(Plane::XY.contains_within(p, 1e-5) && !Plane::XY.contains_within(p, 1e-7));
    /// ```
    #[must_use]
    pub fn contains_within(self, point: Point, tol: f64) -> bool {
        let (v, x) = (
            super::rescaled(self.0),
            super::rescaled(point.homogeneous()),
        );
        is_negligible(v.dot(x), v.length() * x.length(), tol)
    }

    /// The signed Euclidean distance of a finite point,
    ///
    /// ```text
    /// dist(X) = (V·X) / (‖n‖ · w)
    /// ```
    ///
    /// positive on the side the normal points to; `None` for the plane at
    /// infinity or a point at infinity.
    ///
    /// ```
    /// use developable::{Plane, Point};
    /// use glam::DVec3;
    /// let h = Plane::from_equation(0.0, 0.0, 2.0, -2.0).unwrap(); // z = 1
    /// let p = Point::from_weighted(DVec3::new(4.0, 4.0, 3.0), -3.0).unwrap();
    /// assert!((h.signed_distance(p).unwrap() - 2.0).abs() < 1e-15);
    /// ```
    #[must_use]
    pub fn signed_distance(self, point: Point) -> Option<f64> {
        let unit = self.hesse_form()?;
        let c = point.to_cartesian()?;
        Some(unit.0.dot(c.extend(1.0)))
    }

    /// The two planes of symmetry (bisector planes) of two planes,
    ///
    /// ```text
    /// V̂₁ + V̂₂ and V̂₁ − V̂₂,   V̂ = V/‖n‖
    /// ```
    ///
    /// ([notes](crate::math) §3, the default frame planes). For parallel planes one of
    /// them is the mid-plane and the other the plane at infinity. `None`
    /// when either plane is at infinity or the two coincide (then one
    /// bisector is undefined).
    ///
    /// ```
    /// use developable::{Plane, Point};
    /// use glam::DVec3;
    /// let [s, t] = Plane::XY.bisectors(Plane::YZ).unwrap();
    /// let p = Point::from_cartesian(DVec3::new(1.0, 5.0, 1.0)).unwrap();
    /// let q = Point::from_cartesian(DVec3::new(-1.0, 5.0, 1.0)).unwrap();
    /// assert!(s.contains(p) ^ t.contains(p));
    /// assert!(s.contains(q) ^ t.contains(q));
    /// ```
    #[must_use]
    pub fn bisectors(self, other: Plane) -> Option<[Plane; 2]> {
        let (a, b) = (self.hesse_form()?.0, other.hesse_form()?.0);
        let (s, d) = (a + b, a - b);
        let tiny = |v: DVec4| v.length() <= DEPENDENCE_TOLERANCE * a.length().max(b.length());
        if tiny(s) || tiny(d) {
            return None;
        }
        Some([Plane(s), Plane(d)])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parallel_bisectors() {
        let a = Plane::from_equation(0.0, 0.0, 1.0, 0.0).unwrap();
        let b = Plane::from_equation(0.0, 0.0, -3.0, 6.0).unwrap(); // z = 2, reversed
        let [s, d] = a.bisectors(b).unwrap();
        let mid = Point::from_cartesian(DVec3::new(0.3, 0.2, 1.0)).unwrap();
        assert!(s.contains(mid) || d.contains(mid));
        assert!(s.is_at_infinity() || d.is_at_infinity());
        assert!(a.bisectors(a).is_none());
        assert!(a.bisectors(Plane::AT_INFINITY).is_none());
    }

    #[test]
    fn distances() {
        assert!(Plane::AT_INFINITY.signed_distance(Point::ORIGIN).is_none());
        assert!(Plane::from_point_normal(DVec3::ONE, DVec3::ZERO).is_err());
    }
}
