//! Points of P³ in homogeneous coordinates, weight last.

use glam::{DVec3, DVec4};

use super::{DEPENDENCE_TOLERANCE, Plane};
use crate::Error;
use crate::error::check_homogeneous;

/// A point of real projective 3-space: a non-zero, finite homogeneous vector
/// `X = (x, y, z, w)`, weight **last** ([notes](crate::math) §1).
///
/// ```text
/// Cartesian point (x/w, y/w, z/w) for w ≠ 0;   w = 0: a point at infinity
/// λX is the same point for every λ ≠ 0
/// ```
///
/// `Point` and [`Plane`] are distinct types although both wrap a `DVec4`:
/// adding a point to a plane has no meaning, while the incidence `V·X`
/// does. The invariant (finite, non-zero) is checked by every constructor.
///
/// ```
/// use developable::Point;
/// use glam::{DVec3, DVec4};
/// let p = Point::from_weighted(DVec3::new(1.0, 2.0, 3.0), 2.0).unwrap();
/// assert_eq!(p.homogeneous(), DVec4::new(2.0, 4.0, 6.0, 2.0));
/// assert_eq!(p.to_cartesian(), Some(DVec3::new(1.0, 2.0, 3.0)));
/// ```
///
/// # Equality
///
/// Three comparisons, from strict to geometric:
///
/// * `==` compares the raw homogeneous vectors, so `Point(2X) != Point(X)`
///   although both are the same point.
/// * The `approx` traits ([`approx::abs_diff_eq!`], [`approx::relative_eq!`],
///   [`approx::ulps_eq!`] and their `assert_` forms) compare projectively, at
///   rounding level, the unit-normalized vectors up to one sign:
///
///   ```text
///   X̂ = (X/m) / ‖X/m‖,  m = maxᵢ |Xᵢ|        (no overflow, any scale)
///   X ≈ Y  ⇔  ∀i: |X̂ᵢ − Ŷᵢ| ≤ ε   or   ∀i: |X̂ᵢ + Ŷᵢ| ≤ ε
///   ```
///
///   ε is an absolute bound on coordinates in [−1, 1], hence scale-free;
///   the default `8·f64::EPSILON` ≈ 1.8e-15 covers the rounding of the
///   normalization. The relative and ulps forms apply `f64`'s own test to
///   each pair (X̂ᵢ, ±Ŷᵢ), so tolerance edge cases (NaN, negative) behave as
///   for `f64`; a vector with a NaN or infinite coordinate (which no
///   constructor accepts) equals nothing.
/// * [`coincides`](crate::Element::coincides) and
///   [`coincides_within`](crate::Element::coincides_within) compare
///   projectively at a *geometric* tolerance: the sine of the angle between
///   the lines spanned in ℝ⁴ ([`projective_distance`](crate::projective_distance))
///   is at most `tol`, [`INCIDENCE_TOLERANCE`](crate::INCIDENCE_TOLERANCE)
///   = 1e-9 by default. The two tolerances bound each other (up to
///   rounding): `coincides_within(t)` ⇒ `abs_diff_eq(√2·t)`, and
///   `abs_diff_eq(ε)` ⇒ `coincides_within(2ε)`.
///
/// ```
/// use approx::assert_relative_eq;
/// use developable::{Element, Point};
/// use glam::DVec4;
/// let x = DVec4::new(1.0, 2.0, 3.0, 1.0);
/// let (p, q) = (Point::from_homogeneous(x).unwrap(), Point::from_homogeneous(2.0 * x).unwrap());
/// assert_ne!(p, q); // different vectors …
/// assert_relative_eq!(p, q); // … of the same point
/// assert!(p.coincides(q));
/// assert_eq!(p.to_cartesian(), q.to_cartesian());
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(try_from = "DVec4", into = "DVec4")
)]
pub struct Point(pub(crate) DVec4);

impl TryFrom<DVec4> for Point {
    type Error = Error;

    /// Validates a homogeneous vector (finite, non-zero).
    fn try_from(v: DVec4) -> Result<Self, Error> {
        Point::from_homogeneous(v)
    }
}

impl From<Point> for DVec4 {
    fn from(x: Point) -> DVec4 {
        x.0
    }
}

impl Point {
    /// The origin (0, 0, 0, 1).
    pub const ORIGIN: Point = Point(DVec4::W);

    /// A point from homogeneous coordinates; errors when they are zero or
    /// not finite.
    ///
    /// ```
    /// use developable::{Error, Index, Point};
    /// use glam::DVec4;
    /// assert!(Point::from_homogeneous(DVec4::new(0.0, 0.0, 1.0, 0.0)).unwrap().is_at_infinity());
    /// assert_eq!(Point::from_homogeneous(DVec4::ZERO), Err(Error::ZeroVector { at: Index::Element(0) }));
    /// ```
    pub fn from_homogeneous(v: DVec4) -> Result<Point, Error> {
        check_homogeneous(v, 0)?;
        Ok(Point(v))
    }

    /// The point (x, y, z, 1) of a Cartesian point.
    ///
    /// ```
    /// use developable::Point;
    /// use glam::DVec3;
    /// assert_eq!(Point::from_cartesian(DVec3::ZERO).unwrap(), Point::ORIGIN);
    /// assert!(Point::from_cartesian(DVec3::new(f64::NAN, 0.0, 0.0)).is_err());
    /// ```
    pub fn from_cartesian(p: DVec3) -> Result<Point, Error> {
        Point::from_homogeneous(p.extend(1.0))
    }

    /// The weighted point (ω·p, ω) of a Cartesian point p with weight ω
    /// (the homogeneous form of a rational control point). ω = 0 gives the
    /// zero vector unless p is infinite, and is an error.
    ///
    /// ```
    /// use developable::Point;
    /// use glam::DVec3;
    /// let p = Point::from_weighted(DVec3::X, -0.5).unwrap();
    /// assert_eq!(p.to_cartesian(), Some(DVec3::X));
    /// assert!(Point::from_weighted(DVec3::X, 0.0).is_err());
    /// ```
    pub fn from_weighted(p: DVec3, weight: f64) -> Result<Point, Error> {
        Point::from_homogeneous((p * weight).extend(weight))
    }

    /// The point at infinity (d, 0) in direction d.
    ///
    /// ```
    /// use developable::Point;
    /// use glam::DVec3;
    /// let d = Point::at_infinity(DVec3::Z).unwrap();
    /// assert!(d.is_at_infinity() && d.to_cartesian().is_none());
    /// ```
    pub fn at_infinity(direction: DVec3) -> Result<Point, Error> {
        Point::from_homogeneous(direction.extend(0.0))
    }

    /// The homogeneous vector.
    ///
    /// ```
    /// use developable::Point;
    /// use glam::{DVec3, DVec4};
    /// assert_eq!(Point::from_cartesian(DVec3::ONE).unwrap().homogeneous(), DVec4::ONE);
    /// ```
    #[inline]
    #[must_use]
    pub fn homogeneous(self) -> DVec4 {
        self.0
    }

    /// The weight w (last coordinate).
    ///
    /// ```
    /// use developable::Point;
    /// use glam::DVec3;
    /// assert_eq!(Point::from_weighted(DVec3::ONE, 0.5).unwrap().weight(), 0.5);
    /// assert_eq!(Point::at_infinity(DVec3::X).unwrap().weight(), 0.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn weight(self) -> f64 {
        self.0.w
    }

    /// Whether the point lies at infinity within the scale-free tolerance
    /// `|w| ≤ τ·‖X‖` with τ = [`DEPENDENCE_TOLERANCE`].
    ///
    /// ```
    /// use developable::Point;
    /// use glam::DVec4;
    /// assert!(!Point::ORIGIN.is_at_infinity());
    /// assert!(Point::from_homogeneous(DVec4::new(1.0, 0.0, 0.0, 1e-15)).unwrap().is_at_infinity());
    /// ```
    #[must_use]
    pub fn is_at_infinity(self) -> bool {
        let v = super::rescaled(self.0);
        v.w.abs() <= DEPENDENCE_TOLERANCE * v.length()
    }

    /// The Cartesian point (x/w, y/w, z/w), or `None` at infinity
    /// (see [`Point::is_at_infinity`]).
    ///
    /// ```
    /// use developable::Point;
    /// use glam::{DVec3, DVec4};
    /// let p = Point::from_homogeneous(DVec4::new(2.0, 4.0, 6.0, 2.0)).unwrap();
    /// assert_eq!(p.to_cartesian(), Some(DVec3::new(1.0, 2.0, 3.0)));
    /// assert_eq!(Point::at_infinity(DVec3::X).unwrap().to_cartesian(), None);
    /// ```
    #[must_use]
    pub fn to_cartesian(self) -> Option<DVec3> {
        if self.is_at_infinity() {
            return None;
        }
        let c = self.0.truncate() / self.0.w;
        c.is_finite().then_some(c)
    }

    /// The same point with unit homogeneous vector `X/‖X‖`.
    ///
    /// ```
    /// use developable::Point;
    /// use glam::DVec3;
    /// let p = Point::from_weighted(DVec3::new(3.0, 0.0, 4.0), 10.0).unwrap().unit_vector();
    /// assert!((p.homogeneous().length() - 1.0).abs() < 1e-15);
    /// ```
    #[must_use]
    pub fn unit_vector(self) -> Point {
        // A finite non-zero vector may still overflow `length`: rescale first.
        let v = self.0 / self.0.abs().max_element();
        Point(v / v.length())
    }

    /// The same point with weight 1, or `None` at infinity.
    ///
    /// ```
    /// use developable::Point;
    /// use glam::{DVec3, DVec4};
    /// let p = Point::from_weighted(DVec3::ONE, 4.0).unwrap();
    /// assert_eq!(p.with_unit_weight().unwrap().homogeneous(), DVec4::ONE);
    /// ```
    #[must_use]
    pub fn with_unit_weight(self) -> Option<Point> {
        self.to_cartesian().map(|c| Point(c.extend(1.0)))
    }

    /// The Euclidean distance of two finite points, `None` if either is at
    /// infinity.
    ///
    /// ```
    /// use developable::Point;
    /// use glam::DVec3;
    /// let a = Point::from_cartesian(DVec3::ZERO).unwrap();
    /// let b = Point::from_weighted(DVec3::new(3.0, 4.0, 0.0), 7.0).unwrap();
    /// assert_eq!(a.distance(b), Some(5.0));
    /// ```
    #[must_use]
    pub fn distance(self, other: Point) -> Option<f64> {
        Some(self.to_cartesian()?.distance(other.to_cartesian()?))
    }

    /// The common point of three planes, `None` if they share a line
    /// (dual of [`Plane::through`]; see [`crate::wedge`]).
    ///
    /// ```
    /// use developable::{Plane, Point};
    /// let o = Point::meet(Plane::XY, Plane::YZ, Plane::ZX).unwrap();
    /// assert_eq!(o.to_cartesian(), Some(glam::DVec3::ZERO));
    /// ```
    #[must_use]
    pub fn meet(a: Plane, b: Plane, c: Plane) -> Option<Point> {
        super::wedge(a, b, c)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn constructors_validate() {
        assert!(Point::from_homogeneous(DVec4::new(f64::INFINITY, 0.0, 0.0, 1.0)).is_err());
        assert!(Point::from_weighted(DVec3::ONE, f64::NAN).is_err());
        assert!(Point::at_infinity(DVec3::ZERO).is_err());
        let huge = Point::from_homogeneous(DVec4::splat(1e300)).unwrap();
        assert!(huge.unit_vector().homogeneous().is_finite());
        let tiny = Point::from_homogeneous(DVec4::new(1.0, 1.0, 1.0, 1e-300)).unwrap();
        assert!(tiny.to_cartesian().is_none());
    }
}
