//! Lines of P³ in Plücker coordinates.

use glam::{DVec3, DVec4};

use super::{DEPENDENCE_TOLERANCE, INCIDENCE_TOLERANCE, Plane, Point, Projectivity};

/// A line of P³ in Plücker coordinates (direction d, moment m), [notes](crate::math) §1:
///
/// ```text
/// from points P = (p, p_w), Q = (q, q_w):  d = p_w·q − q_w·p,   m = p × q
/// from planes U = (u, u₀), V = (v, v₀):    d = u × v,           m = u₀·v − v₀·u
/// Klein (Plücker) identity:                d · m = 0
/// ```
///
/// Both constructions give the same six numbers up to a factor; the
/// *plane coordinates* (dual Plücker coordinates) of the line are (m, d).
/// Because of this symmetry, join and meet are one formula with the roles
/// of d and m swapped:
///
/// ```text
/// line ∨ point X = (x, w):   plane (d × x + w·m,  −m·x)
/// line ∧ plane V = (v, v₀):  point (m × v + v₀·d, −d·v)
/// ```
///
/// ```
/// use developable::{Line, Plane, Point};
/// use glam::DVec3;
/// // The x-axis as the meet of two planes equals the join of two of its points.
/// let a = Line::from_planes(Plane::XY, Plane::ZX).unwrap();
/// let p = |x| Point::from_cartesian(DVec3::new(x, 0.0, 0.0)).unwrap();
/// let b = Line::from_points(p(1.0), p(-4.0)).unwrap();
/// assert!(a.coincides(b));
/// ```
///
/// # Equality
///
/// `==` compares the raw Plücker coordinates, which depend on how the line
/// was built (the factor and sign of (d, m) change with the points or
/// planes used). The `approx` traits ([`approx::relative_eq!`], …) compare
/// the Plücker 6-vectors projectively, as for [`Point`]: normalized to unit
/// length `(d, m)^ = ((d, m)/s)/‖(d, m)/s‖`, s the largest modulus, and
/// equal up to one sign when every coordinate differs by at most ε (default
/// `8·f64::EPSILON`). [`Line::coincides`] / [`Line::coincides_within`]
/// test the sine of the angle between the 6-vectors against a geometric
/// tolerance (1e-9 by default). Up to rounding, `coincides_within(t)` ⇒
/// `abs_diff_eq(√2·t)` and `abs_diff_eq(ε)` ⇒ `coincides_within(√6·ε)`.
///
/// ```
/// use approx::assert_relative_eq;
/// use developable::{Line, Plane};
/// let a = Line::from_planes(Plane::XY, Plane::ZX).unwrap();
/// let b = Line::from_planes(Plane::ZX, Plane::XY).unwrap(); // (d, m) negated
/// assert_ne!(a, b);
/// assert_relative_eq!(a, b);
/// assert!(a.coincides(b));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(try_from = "LineCoordinates", into = "LineCoordinates")
)]
pub struct Line {
    direction: DVec3,
    moment: DVec3,
}

/// The serialized form of a [`Line`]: its Plücker coordinates.
#[cfg(feature = "serde")]
#[derive(serde::Serialize, serde::Deserialize)]
struct LineCoordinates {
    direction: DVec3,
    moment: DVec3,
}

#[cfg(feature = "serde")]
impl TryFrom<LineCoordinates> for Line {
    type Error = crate::Error;
    fn try_from(c: LineCoordinates) -> Result<Line, crate::Error> {
        Line::from_plucker(c.direction, c.moment).ok_or(crate::Error::DegenerateElement {
            what: crate::ElementDefect::NotALine,
            index: 0,
        })
    }
}

#[cfg(feature = "serde")]
impl From<Line> for LineCoordinates {
    fn from(l: Line) -> LineCoordinates {
        LineCoordinates {
            direction: l.direction,
            moment: l.moment,
        }
    }
}

/// The join of (d, m) with (x, w): the 4-vector (d × x + w·m, −m·x).
#[inline]
fn join_vectors(d: DVec3, m: DVec3, x: DVec4) -> DVec4 {
    let p = x.truncate();
    (d.cross(p) + x.w * m).extend(-m.dot(p))
}

impl Line {
    fn checked(direction: DVec3, moment: DVec3, scale: f64) -> Option<Line> {
        let len = (direction.length_squared() + moment.length_squared()).sqrt();
        (len > DEPENDENCE_TOLERANCE * scale && len.is_finite())
            .then_some(Line { direction, moment })
    }

    /// The line through two points, `None` if they coincide (within
    /// [`DEPENDENCE_TOLERANCE`], scale-free).
    ///
    /// ```
    /// use developable::{Line, Point};
    /// use glam::DVec3;
    /// let a = Point::from_cartesian(DVec3::ZERO).unwrap();
    /// let b = Point::from_cartesian(DVec3::Z).unwrap();
    /// let z = Line::from_points(a, b).unwrap();
    /// assert_eq!(z.direction().normalize(), DVec3::Z); // (d, m) is defined up to a factor
    /// assert!(Line::from_points(a, a).is_none());
    /// ```
    #[must_use]
    pub fn from_points(p: Point, q: Point) -> Option<Line> {
        let (p, q) = (p.unit_vector().homogeneous(), q.unit_vector().homogeneous());
        let d = p.w * q.truncate() - q.w * p.truncate();
        let m = p.truncate().cross(q.truncate());
        Line::checked(d, m, 1.0)
    }

    /// The line in which two planes meet, `None` if they coincide.
    /// Two parallel planes meet in a line at infinity (d = 0).
    ///
    /// ```
    /// use developable::{Line, Plane};
    /// let l = Line::from_planes(Plane::YZ, Plane::ZX).unwrap();
    /// assert!(l.lies_in(Plane::YZ) && l.lies_in(Plane::ZX));
    /// ```
    #[must_use]
    pub fn from_planes(u: Plane, v: Plane) -> Option<Line> {
        let (u, v) = (u.unit_vector().homogeneous(), v.unit_vector().homogeneous());
        let d = u.truncate().cross(v.truncate());
        let m = u.w * v.truncate() - v.w * u.truncate();
        Line::checked(d, m, 1.0)
    }

    /// A line from its six Plücker coordinates (d, m); `None` if they are
    /// zero, not finite, or violate the Klein identity beyond
    /// [`INCIDENCE_TOLERANCE`] (see [`Line::klein_defect`]).
    ///
    /// ```
    /// use developable::Line;
    /// use glam::DVec3;
    /// assert!(Line::from_plucker(DVec3::X, DVec3::Y).is_some());
    /// assert!(Line::from_plucker(DVec3::X, DVec3::X).is_none()); // d·m ≠ 0
    /// ```
    #[must_use]
    pub fn from_plucker(direction: DVec3, moment: DVec3) -> Option<Line> {
        if !(direction.is_finite() && moment.is_finite()) {
            return None;
        }
        let line = Line::checked(direction, moment, 0.0)?;
        (line.klein_defect() <= INCIDENCE_TOLERANCE).then_some(line)
    }

    /// A line from its plane (dual Plücker) coordinates (m, d); the dual of
    /// [`Line::from_plucker`].
    ///
    /// ```
    /// use developable::Line;
    /// use glam::DVec3;
    /// let l = Line::from_plucker(DVec3::Z, DVec3::Y).unwrap();
    /// let [m, d] = [l.plane_coordinates().0, l.plane_coordinates().1];
    /// assert!(Line::from_plane_coordinates(m, d).unwrap().coincides(l));
    /// ```
    #[must_use]
    pub fn from_plane_coordinates(first: DVec3, second: DVec3) -> Option<Line> {
        Line::from_plucker(second, first)
    }

    /// The direction d (zero for a line at infinity).
    ///
    /// ```
    /// use developable::{Line, Point};
    /// use glam::DVec3;
    /// let l = Line::from_points(Point::ORIGIN, Point::from_cartesian(DVec3::new(0.0, 2.0, 0.0)).unwrap()).unwrap();
    /// assert_eq!(l.direction().normalize(), DVec3::Y);
    /// ```
    #[inline]
    #[must_use]
    pub fn direction(self) -> DVec3 {
        self.direction
    }

    /// The moment m (p × d for any finite point p of the line, up to the
    /// common factor of (d, m)).
    ///
    /// ```
    /// use developable::{Line, Point};
    /// use glam::DVec3;
    /// let p = |x, y, z| Point::from_cartesian(DVec3::new(x, y, z)).unwrap();
    /// let l = Line::from_points(p(1.0, 0.0, 0.0), p(1.0, 0.0, 1.0)).unwrap();
    /// // m = p × d for a point p of the line: (1, 0, 0) × d ∥ −y.
    /// assert!(l.moment().normalize().abs_diff_eq(DVec3::NEG_Y, 1e-15));
    /// ```
    #[inline]
    #[must_use]
    pub fn moment(self) -> DVec3 {
        self.moment
    }

    /// The six point (Plücker) coordinates (d, m).
    ///
    /// ```
    /// use developable::{Line, Plane};
    /// let l = Line::from_planes(Plane::YZ, Plane::ZX).unwrap(); // the z-axis
    /// let [dx, dy, dz, mx, my, mz] = l.plucker();
    /// assert_eq!((dx, dy, mx, my, mz), (0.0, 0.0, 0.0, 0.0, 0.0));
    /// assert!(dz != 0.0);
    /// ```
    #[must_use]
    pub fn plucker(self) -> [f64; 6] {
        let (d, m) = (self.direction, self.moment);
        [d.x, d.y, d.z, m.x, m.y, m.z]
    }

    /// The plane coordinates (dual Plücker coordinates) of the line: the
    /// pair (m, d), the coordinates the same line has when built from two
    /// planes by the dual formula.
    ///
    /// ```
    /// use developable::{Line, Plane};
    /// let l = Line::from_planes(Plane::XY, Plane::YZ).unwrap();
    /// let (a, b) = l.plane_coordinates();
    /// assert_eq!((a, b), (l.moment(), l.direction()));
    /// ```
    #[must_use]
    pub fn plane_coordinates(self) -> (DVec3, DVec3) {
        (self.moment, self.direction)
    }

    /// The scale-free Klein defect `|d·m| / (‖d‖‖m‖)` (0 for a valid line,
    /// and when d or m is zero).
    ///
    /// ```
    /// use developable::{Line, Point};
    /// use glam::DVec3;
    /// let p = Point::from_cartesian(DVec3::new(1.0, 2.0, 3.0)).unwrap();
    /// let q = Point::from_cartesian(DVec3::new(-1.0, 0.5, 2.0)).unwrap();
    /// assert!(Line::from_points(p, q).unwrap().klein_defect() < 1e-15);
    /// ```
    #[must_use]
    pub fn klein_defect(self) -> f64 {
        let s = self.direction.length() * self.moment.length();
        if s == 0.0 {
            0.0
        } else {
            self.direction.dot(self.moment).abs() / s
        }
    }

    /// Whether the line lies in the plane at infinity (d = 0 within the
    /// scale-free [`DEPENDENCE_TOLERANCE`]).
    ///
    /// ```
    /// use developable::{Line, Plane};
    /// let far = Line::from_planes(Plane::XY, Plane::from_equation(0.0, 0.0, 1.0, -1.0).unwrap()).unwrap();
    /// assert!(far.is_at_infinity()); // two parallel planes
    /// assert!(!Line::from_planes(Plane::XY, Plane::YZ).unwrap().is_at_infinity());
    /// ```
    #[must_use]
    pub fn is_at_infinity(self) -> bool {
        self.direction.length() <= DEPENDENCE_TOLERANCE * self.moment.length()
    }

    fn norm(self) -> f64 {
        (self.direction.length_squared() + self.moment.length_squared()).sqrt()
    }

    /// The plane through the line and a point, `None` if the point lies on
    /// the line: `(d × x + w·m, −m·x)`.
    ///
    /// ```
    /// use developable::{Element, Line, Plane, Point};
    /// use glam::DVec3;
    /// let z = Line::from_planes(Plane::YZ, Plane::ZX).unwrap();
    /// let h = z.join(Point::from_cartesian(DVec3::X).unwrap()).unwrap();
    /// assert!(h.coincides(Plane::ZX));
    /// ```
    #[must_use]
    pub fn join(self, point: Point) -> Option<Plane> {
        let x = point.unit_vector().homogeneous();
        let v = join_vectors(self.direction, self.moment, x);
        (v.length() > DEPENDENCE_TOLERANCE * self.norm())
            .then(|| Plane::from_homogeneous(v).ok())
            .flatten()
    }

    /// The point where the line meets a plane, `None` if the line lies in
    /// it: `(m × v + v₀·d, −d·v)`.
    ///
    /// ```
    /// use developable::{Line, Plane, Point};
    /// use glam::DVec3;
    /// let p = Point::from_cartesian(DVec3::new(1.0, 1.0, 1.0)).unwrap();
    /// let q = Point::from_cartesian(DVec3::new(2.0, 3.0, 5.0)).unwrap();
    /// let x = Line::from_points(p, q).unwrap().meet(Plane::XY).unwrap();
    /// assert!((x.to_cartesian().unwrap() - DVec3::new(0.75, 0.5, 0.0)).length() < 1e-15);
    /// ```
    #[must_use]
    pub fn meet(self, plane: Plane) -> Option<Point> {
        let v = plane.unit_vector().homogeneous();
        let x = join_vectors(self.moment, self.direction, v);
        (x.length() > DEPENDENCE_TOLERANCE * self.norm())
            .then(|| Point::from_homogeneous(x).ok())
            .flatten()
    }

    /// The two points where the line meets two planes, `None` if it lies in
    /// either of them.
    ///
    /// ```
    /// use developable::{Line, Plane, Point};
    /// use glam::DVec3;
    /// let h = Plane::from_equation(0.0, 0.0, 1.0, -1.0).unwrap(); // z = 1
    /// let l = Line::from_planes(Plane::YZ, Plane::ZX).unwrap(); // z-axis
    /// let (a, b) = l.meet_two(Plane::XY, h).unwrap();
    /// assert_eq!(a.distance(b), Some(1.0));
    /// ```
    #[must_use]
    pub fn meet_two(self, a: Plane, b: Plane) -> Option<(Point, Point)> {
        Some((self.meet(a)?, self.meet(b)?))
    }

    /// Whether a point lies on the line: the join `(d × x + w·m, −m·x)` is
    /// zero within `τ·‖(d, m)‖·‖X‖`, τ = [`INCIDENCE_TOLERANCE`].
    ///
    /// ```
    /// use developable::{Line, Point};
    /// use glam::DVec3;
    /// let p = |x, y, z| Point::from_cartesian(DVec3::new(x, y, z)).unwrap();
    /// let l = Line::from_points(p(0.0, 0.0, 0.0), p(1.0, 1.0, 1.0)).unwrap();
    /// assert!(l.contains(p(-3.0, -3.0, -3.0)) && !l.contains(p(1.0, 0.0, 0.0)));
    /// ```
    #[must_use]
    pub fn contains(self, point: Point) -> bool {
        let x = point.unit_vector().homogeneous();
        let v = join_vectors(self.direction, self.moment, x);
        v.length() <= INCIDENCE_TOLERANCE * self.norm()
    }

    /// Whether the line lies in a plane (the dual of [`Line::contains`]).
    ///
    /// ```
    /// use developable::{Line, Plane};
    /// let x_axis = Line::from_planes(Plane::XY, Plane::ZX).unwrap();
    /// assert!(x_axis.lies_in(Plane::XY) && !x_axis.lies_in(Plane::YZ));
    /// ```
    #[must_use]
    pub fn lies_in(self, plane: Plane) -> bool {
        let v = plane.unit_vector().homogeneous();
        let x = join_vectors(self.moment, self.direction, v);
        x.length() <= INCIDENCE_TOLERANCE * self.norm()
    }

    /// Whether two lines coincide: their Plücker 6-vectors are proportional
    /// within the scale-free [`INCIDENCE_TOLERANCE`].
    ///
    /// ```
    /// use developable::{Line, Plane, Point};
    /// use glam::DVec3;
    /// let a = Line::from_planes(Plane::XY, Plane::YZ).unwrap(); // the y-axis
    /// let b = Line::from_points(Point::ORIGIN, Point::from_cartesian(DVec3::new(0.0, -5.0, 0.0)).unwrap()).unwrap();
    /// assert!(a.coincides(b));
    /// ```
    #[must_use]
    pub fn coincides(self, other: Line) -> bool {
        self.coincides_within(other, INCIDENCE_TOLERANCE)
    }

    /// Whether two lines coincide within a caller's tolerance on the sine
    /// of the angle between their Plücker 6-vectors.
    ///
    /// ```
    /// use developable::{Line, Plane, Point};
    /// use glam::DVec3;
    /// let x_axis = Line::from_planes(Plane::XY, Plane::ZX).unwrap();
    /// // A line through the origin turned by 1e-6 rad.
    /// let q = Point::from_cartesian(DVec3::new(1.0, 1e-6, 0.0)).unwrap();
    /// let turned = Line::from_points(Point::ORIGIN, q).unwrap();
    /// assert!(x_axis.coincides_within(turned, 1e-5) && !x_axis.coincides_within(turned, 1e-7));
    /// ```
    #[must_use]
    pub fn coincides_within(self, other: Line, tol: f64) -> bool {
        // sin∠ = ‖â − (â·b̂)·b̂‖, accurate near 0 (unlike √(1 − cos²)).
        let (na, nb) = (self.norm(), other.norm());
        let a = self.plucker().map(|x| x / na);
        let b = other.plucker().map(|x| x / nb);
        let dot: f64 = a.iter().zip(&b).map(|(x, y)| x * y).sum();
        let sin2: f64 = a.iter().zip(&b).map(|(x, y)| (x - dot * y).powi(2)).sum();
        sin2.sqrt() <= tol
    }

    /// Two distinct points of the line: the finite point nearest the origin
    /// `(d × m, d·d)` and the point at infinity `(d, 0)`; for a line at
    /// infinity, two points at infinity spanning it.
    ///
    /// ```
    /// use developable::{Element, Line, Plane};
    /// let l = Line::from_planes(Plane::XY, Plane::from_equation(0.0, 1.0, 0.0, -2.0).unwrap()).unwrap();
    /// let (p, q) = l.points();
    /// assert!(l.contains(p) && l.contains(q) && !p.coincides(q));
    /// ```
    #[must_use]
    pub fn points(self) -> (Point, Point) {
        let (p, q) = dual_pair(self.direction, self.moment);
        (
            Point::from_homogeneous(p).unwrap_or(Point::ORIGIN),
            Point::from_homogeneous(q).unwrap_or(Point::ORIGIN),
        )
    }

    /// Two distinct planes through the line (the dual of [`Line::points`]).
    ///
    /// ```
    /// use developable::{Line, Point};
    /// use glam::DVec3;
    /// let p = |x, y, z| Point::from_cartesian(DVec3::new(x, y, z)).unwrap();
    /// let l = Line::from_points(p(1.0, 2.0, 3.0), p(0.0, 1.0, -1.0)).unwrap();
    /// let (u, v) = l.planes();
    /// assert!(l.lies_in(u) && l.lies_in(v));
    /// ```
    #[must_use]
    pub fn planes(self) -> (Plane, Plane) {
        let (u, v) = dual_pair(self.moment, self.direction);
        (
            Plane::from_homogeneous(u).unwrap_or(Plane::AT_INFINITY),
            Plane::from_homogeneous(v).unwrap_or(Plane::AT_INFINITY),
        )
    }

    /// The image of the line under a projective map (the join of the images
    /// of two of its points); `None` only if rounding makes the two images
    /// coincide (a nearly singular map).
    ///
    /// ```
    /// use developable::{Line, Plane, Projectivity};
    /// use glam::DVec3;
    /// let l = Line::from_planes(Plane::XY, Plane::ZX).unwrap();
    /// let t = Projectivity::translation(DVec3::new(0.0, 0.0, 2.0)).unwrap();
    /// let h = Plane::from_equation(0.0, 0.0, 1.0, -2.0).unwrap(); // z = 2
    /// assert!(l.transformed(&t).unwrap().lies_in(h));
    /// ```
    #[must_use]
    pub fn transformed(self, map: &Projectivity) -> Option<Line> {
        let (p, q) = self.points();
        Line::from_points(map.apply_point(p), map.apply_point(q))
    }
}

/// Two independent 4-vectors on the line with coordinates (a, b) in the
/// join formula: `(a × b, a·a)` and `(a, 0)`, or, when a = 0 (the line
/// lies in w = 0 for points / passes through the origin for planes), two
/// vectors of the form `(e × b, 0)`.
fn dual_pair(a: DVec3, b: DVec3) -> (DVec4, DVec4) {
    // (a, b) is defined up to a factor: rescale so that a × b cannot overflow.
    let m = a.abs().max_element().max(b.abs().max_element());
    let (a, b) = if m > 0.0 && m.is_finite() {
        (a / m, b / m)
    } else {
        (a, b)
    };
    if a.length() > DEPENDENCE_TOLERANCE * b.length() {
        (a.cross(b).extend(a.length_squared()), a.extend(0.0))
    } else {
        // Line at infinity: points (x, 0) with b·x = 0. glam's
        // `any_orthonormal_pair` needs a unit vector (b is only rescaled).
        let e = b.normalize().any_orthonormal_pair();
        (e.0.extend(0.0), e.1.extend(0.0))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Element;

    #[test]
    fn points_and_planes_give_the_same_line() {
        let p = Point::from_cartesian(DVec3::new(1.0, 0.0, 0.0)).unwrap();
        let q = Point::from_cartesian(DVec3::new(1.0, 0.0, 1.0)).unwrap();
        let a = Line::from_points(p, q).unwrap();
        let u = Plane::from_equation(1.0, 0.0, 0.0, -1.0).unwrap();
        let b = Line::from_planes(u, Plane::ZX).unwrap();
        assert!(a.coincides(b));
        assert!(a.contains(p) && a.contains(q) && a.lies_in(u));
    }

    #[test]
    fn line_at_infinity() {
        let h = Plane::from_equation(0.0, 0.0, 1.0, -5.0).unwrap();
        let l = Line::from_planes(Plane::XY, h).unwrap();
        assert!(l.is_at_infinity());
        let (p, q) = l.points();
        assert!(p.is_at_infinity() && q.is_at_infinity() && !p.coincides_within(q, 1e-3));
        assert!(l.contains(p) && l.contains(q));
        assert!(l.meet(Plane::XY).is_none());
        assert!(Line::from_planes(h, h).is_none());
    }

    #[test]
    fn line_through_origin_planes() {
        let l = Line::from_planes(Plane::XY, Plane::YZ).unwrap();
        let (u, v) = l.planes();
        assert!(l.lies_in(u) && l.lies_in(v) && !u.coincides_within(v, 1e-3));
    }

    /// Regression: the planes of a line through the origin and the points
    /// of a line at infinity, whose second Plücker vector is not a unit
    /// vector, are correct (they used a non-normalized input of glam's
    /// `any_orthonormal_pair`).
    #[test]
    fn pencils_of_lines_through_the_origin_and_at_infinity() {
        let p = Point::from_cartesian(glam::DVec3::new(3.0, -1.0, 2.0)).unwrap();
        let l = Line::from_points(Point::ORIGIN, p).unwrap();
        let (u, v) = l.planes();
        assert!(l.lies_in(u) && l.lies_in(v) && !u.coincides(v));
        let m = Line::from_planes(
            Plane::AT_INFINITY,
            Plane::from_equation(2.0, 5.0, -1.0, 7.0).unwrap(),
        )
        .unwrap();
        let (a, b) = m.points();
        assert!(m.contains(a) && m.contains(b) && !a.coincides(b));
    }
}
