//! The `approx` traits for knot vectors and rational curves.
//!
//! A rational curve C(t) = Σ Nᵢ(t)·Dᵢ is the same parameterized curve of
//! projective elements when **all** its control vectors are multiplied by
//! one common factor λ ≠ 0 (of either sign): λ·C(t) is the same element for
//! every t. Multiplying a single vector by its own factor changes its
//! weight, and so the curve. The traits therefore compare the control
//! vectors of a curve as one long vector, projectively:
//!
//! ```text
//! D = (D₀, D₁, …, D_n) ∈ ℝ^{4(n+1)},   D̂ = (D/m) / ‖D/m‖,   m = max |coordinate|
//! C ≈ C̃   ⇔   equal degree, knots within ε, and ∀k: D̂ₖ ≈ Êₖ  or  ∀k: D̂ₖ ≈ −Êₖ
//! ```
//!
//! for curves C and C̃ with control vectors D and E, Ê normalized like D̂
//! and k running over the 4(n+1) coordinates: the same normalization as
//! for [`Point`](crate::Point) and [`Plane`](crate::Plane). The test on
//! each coordinate pair is `approx`'s own for `f64` (absolute, relative or
//! in ulps). ε is absolute both for the knots (parameter
//! units) and for the coordinates of D̂ (which lie in [−1, 1], so the bound
//! is relative to the largest control vector: the coordinates of much
//! smaller vectors are compared only to that precision).
//!
//! Curves that trace the same elements under another parameterization
//! (after a Möbius reparameterization, degree elevation or knot insertion)
//! are *not* approximately equal: the traits compare representations, like
//! `==`, only up to rounding and the common factor.

use approx::{AbsDiffEq, RelativeEq, UlpsEq};
use glam::DVec4;

use super::{KnotVector, RationalBSpline, RationalBezier, RationalCurve};
use crate::Element;
use crate::projective::{DEFAULT_EPSILON, equal_up_to_factor};

/// The coordinates of a sequence of control vectors, in order.
fn coordinates(control: &[DVec4]) -> impl Iterator<Item = f64> + Clone + '_ {
    control.iter().flat_map(|v| v.to_array())
}

/// Equal degree and length, and `close` on every pair of knots.
fn knots_close(a: &KnotVector, b: &KnotVector, close: impl Fn(f64, f64) -> bool) -> bool {
    a.degree() == b.degree()
        && a.knots().len() == b.knots().len()
        && a.knots().iter().zip(b.knots()).all(|(x, y)| close(*x, *y))
}

/// Knot vectors of equal degree and length whose knots agree within ε,
/// `|uᵢ − ũᵢ| ≤ ε` (parameter units; the default is `8·f64::EPSILON`).
///
/// ```
/// use approx::{assert_abs_diff_eq, assert_abs_diff_ne};
/// use developable::KnotVector;
/// let k = KnotVector::clamped_uniform(2, 5).unwrap(); // interior knots 1/3, 2/3
/// let third = 1.0 / 3.0;
/// let l = KnotVector::new(2, vec![0., 0., 0., third, 1.0 - third, 1., 1., 1.]).unwrap();
/// assert_abs_diff_eq!(k, l);
/// // The same knots for another degree are another vector.
/// assert_abs_diff_ne!(k, KnotVector::new(1, vec![0., 0., third, 1.0 - third, 1., 1.]).unwrap());
/// ```
impl AbsDiffEq for KnotVector {
    type Epsilon = f64;

    /// `8·f64::EPSILON`.
    fn default_epsilon() -> f64 {
        DEFAULT_EPSILON
    }

    /// Equal degree and length, `|uᵢ − ũᵢ| ≤ ε` for every knot.
    fn abs_diff_eq(&self, other: &Self, epsilon: f64) -> bool {
        knots_close(self, other, |x, y| x.abs_diff_eq(&y, epsilon))
    }
}

/// Knot vectors of equal degree and length whose knots pass `f64`'s
/// relative test.
///
/// ```
/// use approx::assert_relative_eq;
/// use developable::KnotVector;
/// let k = KnotVector::new(1, vec![0., 0., 1e6, 2e6, 2e6]).unwrap();
/// let l = KnotVector::new(1, vec![0., 0., 1e6 + 1e-4, 2e6, 2e6]).unwrap();
/// assert_relative_eq!(k, l, max_relative = 1e-9);
/// assert_eq!(k.domain(), l.domain());
/// ```
impl RelativeEq for KnotVector {
    /// `8·f64::EPSILON`.
    fn default_max_relative() -> f64 {
        DEFAULT_EPSILON
    }

    /// Equal degree and length, `f64::relative_eq` on every knot.
    fn relative_eq(&self, other: &Self, epsilon: f64, max_relative: f64) -> bool {
        knots_close(self, other, |x, y| x.relative_eq(&y, epsilon, max_relative))
    }
}

/// Knot vectors of equal degree and length whose knots pass `f64`'s ulps
/// test.
///
/// ```
/// use approx::assert_ulps_eq;
/// use developable::KnotVector;
/// let k = KnotVector::clamped_uniform(3, 4).unwrap();
/// assert_ulps_eq!(k, KnotVector::bezier(3).unwrap()); // four control points: one Bézier piece
/// ```
impl UlpsEq for KnotVector {
    /// 4, as for `f64`.
    fn default_max_ulps() -> u32 {
        4
    }

    /// Equal degree and length, `f64::ulps_eq` on every knot.
    fn ulps_eq(&self, other: &Self, epsilon: f64, max_ulps: u32) -> bool {
        knots_close(self, other, |x, y| x.ulps_eq(&y, epsilon, max_ulps))
    }
}

/// The same parameterized Bézier curve: equal degree, and control vectors
/// equal up to **one** common factor λ ≠ 0 of either sign (λ·C(t) is the
/// same element as C(t) for every t). The control vectors are compared as
/// one concatenated vector, projectively, as for [`Point`](crate::Point):
///
/// ```text
/// D = (D₀, …, D_m) ∈ ℝ^{4(m+1)},   D̂ = (D/s) / ‖D/s‖,   s = max |coordinate|
/// C ≈ C̃   ⇔   ∀k: |D̂ₖ − Êₖ| ≤ ε   or   ∀k: |D̂ₖ + Êₖ| ≤ ε     (E, Ê likewise for C̃)
/// ```
///
/// ε is absolute on coordinates in [−1, 1], so relative to the largest
/// control vector; the default is `8·f64::EPSILON`. Scaling one control
/// vector alone changes its weight and the curve: not equal. A
/// reparameterization (reversal, a Möbius change of weights, degree
/// elevation) traces the same elements but is another representation,
/// not equal either.
///
/// ```
/// use approx::{assert_abs_diff_eq, assert_abs_diff_ne};
/// use developable::{BezierCurve, RationalCurve};
/// use glam::DVec3;
/// let pts = [DVec3::X, DVec3::new(1.0, 1.0, 0.0), DVec3::Y];
/// let w = std::f64::consts::FRAC_1_SQRT_2;
/// let arc = BezierCurve::from_weighted(&pts, &[1.0, w, 1.0]).unwrap(); // a quarter circle
/// // All weights times −3: the same circle, point for point.
/// let same = BezierCurve::from_weighted(&pts, &[-3.0, -3.0 * w, -3.0]).unwrap();
/// assert_abs_diff_eq!(arc, same);
/// let (p, q) = (arc.eval(0.3).unwrap(), same.eval(0.3).unwrap());
/// assert!((p.to_cartesian().unwrap() - q.to_cartesian().unwrap()).length() < 1e-15);
/// // The middle weight alone times 3: another curve (no longer a circle).
/// let other = BezierCurve::from_weighted(&pts, &[1.0, 3.0 * w, 1.0]).unwrap();
/// assert_abs_diff_ne!(arc, other, epsilon = 1e-3);
/// assert!((other.eval(0.5).unwrap().to_cartesian().unwrap().length() - 1.0).abs() > 0.1);
/// ```
impl<E: Element> AbsDiffEq for RationalBezier<E> {
    type Epsilon = f64;

    /// `8·f64::EPSILON`, a few roundings of the normalization.
    fn default_epsilon() -> f64 {
        DEFAULT_EPSILON
    }

    /// Equal degree and `|D̂ₖ − (±Êₖ)| ≤ ε` for every coordinate, one sign.
    fn abs_diff_eq(&self, other: &Self, epsilon: f64) -> bool {
        let (a, b) = (self.control_vectors(), other.control_vectors());
        equal_up_to_factor(coordinates(a), coordinates(b), |x, y| {
            x.abs_diff_eq(&y, epsilon)
        })
    }
}

/// The same parameterized Bézier curve, with `f64`'s relative test on the
/// unit-normalized control coordinates.
///
/// ```
/// use approx::assert_relative_eq;
/// use developable::{DualBezier, Plane, PlaneCurve, RationalCurve};
/// use glam::DVec4;
/// let u = DualBezier::new(vec![DVec4::new(1.0, 0.0, -1.0, 0.0), DVec4::Y,
///     DVec4::new(-1.0, 0.0, -1.0, 0.0)]).unwrap();
/// // The reversed curve reversed is the curve.
/// assert_relative_eq!(u.reversed().reversed(), u);
/// // Doubling the control planes keeps the developable and its point of regression.
/// let v = DualBezier::new(u.control_vectors().iter().map(|d| 2.0 * *d).collect()).unwrap();
/// assert_relative_eq!(u, v);
/// assert_relative_eq!(u.regression_point(0.4).unwrap(), v.regression_point(0.4).unwrap());
/// ```
impl<E: Element> RelativeEq for RationalBezier<E> {
    /// `8·f64::EPSILON`.
    fn default_max_relative() -> f64 {
        DEFAULT_EPSILON
    }

    /// Equal degree and `f64::relative_eq` on every coordinate pair
    /// (D̂ₖ, ±Êₖ), one sign.
    fn relative_eq(&self, other: &Self, epsilon: f64, max_relative: f64) -> bool {
        let (a, b) = (self.control_vectors(), other.control_vectors());
        equal_up_to_factor(coordinates(a), coordinates(b), |x, y| {
            x.relative_eq(&y, epsilon, max_relative)
        })
    }
}

/// The same parameterized Bézier curve, with `f64`'s ulps test on the
/// unit-normalized control coordinates.
///
/// ```
/// use approx::{assert_ulps_eq, assert_ulps_ne};
/// use developable::{Point, RationalBezier, RationalCurve};
/// use glam::DVec4;
/// let c = RationalBezier::<Point>::new(vec![DVec4::W, DVec4::new(1.0, 0.0, 0.0, 2.0)]).unwrap();
/// let d = RationalBezier::<Point>::new(vec![DVec4::new(0.0, 0.0, 0.0, 2.0),
///     DVec4::new(2.0, 0.0, 0.0, 4.0)]).unwrap();
/// assert_ulps_eq!(c, d);
/// // Same control points, traversed backwards: another parameterization.
/// assert_ulps_ne!(c, c.reversed());
/// assert!(c.eval(0.0).unwrap() != c.reversed().eval(0.0).unwrap());
/// ```
impl<E: Element> UlpsEq for RationalBezier<E> {
    /// 4, as for `f64`.
    fn default_max_ulps() -> u32 {
        4
    }

    /// Equal degree and `f64::ulps_eq` on every coordinate pair
    /// (D̂ₖ, ±Êₖ), one sign.
    fn ulps_eq(&self, other: &Self, epsilon: f64, max_ulps: u32) -> bool {
        let (a, b) = (self.control_vectors(), other.control_vectors());
        equal_up_to_factor(coordinates(a), coordinates(b), |x, y| {
            x.ulps_eq(&y, epsilon, max_ulps)
        })
    }
}

/// The same parameterized B-spline curve: equal knot vectors within ε
/// ([`KnotVector`]'s test, so equal degree and knot count; ε in parameter
/// units), and control vectors equal up to **one** common factor λ ≠ 0 of
/// either sign, compared as one concatenated, unit-normalized vector
/// exactly as for [`RationalBezier`] (ε the largest absolute coordinate
/// difference, one sign for all). A factor per control vector, moved
/// knots or inserted knots give another representation: not equal.
///
/// ```
/// use approx::{assert_abs_diff_eq, assert_abs_diff_ne};
/// use developable::{BSplineCurve, KnotVector, RationalCurve};
/// use glam::DVec3;
/// let k = KnotVector::clamped_uniform(2, 4).unwrap();
/// let pts = [DVec3::ZERO, DVec3::X, DVec3::new(1.0, 1.0, 0.0), DVec3::Y];
/// let c = BSplineCurve::from_weighted(k.clone(), &pts, &[1.0, 2.0, 1.0, 1.0]).unwrap();
/// let d = BSplineCurve::from_weighted(k.clone(), &pts, &[0.5, 1.0, 0.5, 0.5]).unwrap();
/// assert_abs_diff_eq!(c, d);
/// assert_eq!(c.eval(0.7).unwrap().to_cartesian(), d.eval(0.7).unwrap().to_cartesian());
/// let e = BSplineCurve::from_weighted(k, &pts, &[1.0, 1.0, 1.0, 1.0]).unwrap();
/// assert_abs_diff_ne!(c, e, epsilon = 1e-3);
/// ```
impl<E: Element> AbsDiffEq for RationalBSpline<E> {
    type Epsilon = f64;

    /// `8·f64::EPSILON`, a few roundings of the normalization.
    fn default_epsilon() -> f64 {
        DEFAULT_EPSILON
    }

    /// Knots within ε and `|D̂ₖ − (±Êₖ)| ≤ ε` for every coordinate.
    fn abs_diff_eq(&self, other: &Self, epsilon: f64) -> bool {
        let (a, b) = (self.control_vectors(), other.control_vectors());
        self.knots().abs_diff_eq(other.knots(), epsilon)
            && equal_up_to_factor(coordinates(a), coordinates(b), |x, y| {
                x.abs_diff_eq(&y, epsilon)
            })
    }
}

/// The same parameterized B-spline curve, with `f64`'s relative test on
/// the knots and on the unit-normalized control coordinates.
///
/// ```
/// use approx::assert_relative_eq;
/// use developable::{BezierCurve, BSplineCurve, RationalCurve};
/// use glam::DVec3;
/// let b = BezierCurve::from_weighted(&[DVec3::ZERO, DVec3::X, DVec3::Y], &[1.0, 4.0, 1.0]).unwrap();
/// let s = BSplineCurve::from_bezier(&b);
/// // Its single Bézier segment is the curve again.
/// let piece = s.bezier_segments().unwrap().remove(0).curve;
/// assert_relative_eq!(BSplineCurve::from_bezier(&piece), s);
/// ```
impl<E: Element> RelativeEq for RationalBSpline<E> {
    /// `8·f64::EPSILON`.
    fn default_max_relative() -> f64 {
        DEFAULT_EPSILON
    }

    /// Knots and control coordinates pass `f64::relative_eq`.
    fn relative_eq(&self, other: &Self, epsilon: f64, max_relative: f64) -> bool {
        let (a, b) = (self.control_vectors(), other.control_vectors());
        self.knots()
            .relative_eq(other.knots(), epsilon, max_relative)
            && equal_up_to_factor(coordinates(a), coordinates(b), |x, y| {
                x.relative_eq(&y, epsilon, max_relative)
            })
    }
}

/// The same parameterized B-spline curve, with `f64`'s ulps test on the
/// knots and on the unit-normalized control coordinates.
///
/// ```
/// use approx::{assert_ulps_eq, assert_ulps_ne};
/// use developable::{DualBSpline, KnotVector, Plane};
/// let planes = [Plane::XY, Plane::YZ, Plane::ZX];
/// let u = DualBSpline::from_elements(KnotVector::clamped_uniform(1, 3).unwrap(), &planes).unwrap();
/// let v = DualBSpline::from_elements(KnotVector::new(1, vec![0., 0., 0.5, 1., 1.]).unwrap(),
///     &planes).unwrap();
/// assert_ulps_eq!(u, v);
/// // Moving the interior knot reparameterizes: another curve.
/// let w = DualBSpline::from_elements(KnotVector::new(1, vec![0., 0., 0.25, 1., 1.]).unwrap(),
///     &planes).unwrap();
/// assert_ulps_ne!(u, w);
/// ```
impl<E: Element> UlpsEq for RationalBSpline<E> {
    /// 4, as for `f64`.
    fn default_max_ulps() -> u32 {
        4
    }

    /// Knots and control coordinates pass `f64::ulps_eq`.
    fn ulps_eq(&self, other: &Self, epsilon: f64, max_ulps: u32) -> bool {
        let (a, b) = (self.control_vectors(), other.control_vectors());
        self.knots().ulps_eq(other.knots(), epsilon, max_ulps)
            && equal_up_to_factor(coordinates(a), coordinates(b), |x, y| {
                x.ulps_eq(&y, epsilon, max_ulps)
            })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{BSplineCurve, BezierCurve, DualBezier};
    use glam::DVec3;

    fn bezier(control: Vec<DVec4>) -> DualBezier {
        DualBezier::new(control).unwrap()
    }

    #[test]
    fn one_common_factor() {
        let c = vec![
            DVec4::new(1.0, 0.0, -1.0, 0.0),
            DVec4::new(0.0, 1.0, 0.0, 0.3),
            DVec4::new(-1.0, 0.0, -1.0, 0.0),
        ];
        let u = bezier(c.clone());
        for lambda in [-1.0, 3.7, -1e-200, 1e200, 2.5e-7] {
            let v = bezier(c.iter().map(|d| lambda * *d).collect());
            assert!(u.abs_diff_eq(&v, DEFAULT_EPSILON), "λ = {lambda}");
            assert!(u.relative_eq(&v, DEFAULT_EPSILON, DEFAULT_EPSILON));
            assert!(u.ulps_eq(&v, DEFAULT_EPSILON, 4));
        }
        // A factor per vector (here a sign on one) is a different curve.
        let mut flipped = c.clone();
        flipped[1] = -flipped[1];
        let f = bezier(flipped);
        assert!(!u.abs_diff_eq(&f, 0.1) && !u.relative_eq(&f, 0.1, 0.1));
        // The frame plane between the first two control planes changes.
        assert!(!u.frame(0).unwrap().coincides(f.frame(0).unwrap()));
        // Different degrees.
        assert!(!u.abs_diff_eq(&u.elevated().unwrap(), 1.0));
    }

    #[test]
    fn long_curves_at_the_default() {
        // Many control vectors of very different sizes, scaled by awkward factors.
        let pts: Vec<DVec3> = (0..40)
            .map(|i| DVec3::new((i as f64).sin(), (i as f64 * 0.7).cos(), i as f64 / 7.0))
            .collect();
        let w: Vec<f64> = (0..40)
            .map(|i| 0.1 + (i as f64 * 1.3).sin().abs())
            .collect();
        let k = KnotVector::clamped_uniform(3, 40).unwrap();
        let c = BSplineCurve::from_weighted(k.clone(), &pts, &w).unwrap();
        for lambda in [-3.3, 1.0 / 3.0, 7e-123, -9.1e88] {
            let d = BSplineCurve::new(
                k.clone(),
                c.control_vectors().iter().map(|v| lambda * *v).collect(),
            )
            .unwrap();
            assert!(c.abs_diff_eq(&d, DEFAULT_EPSILON), "λ = {lambda}");
            assert!(c.ulps_eq(&d, DEFAULT_EPSILON, 4));
        }
        let other_knots = KnotVector::clamped_uniform(2, 40).unwrap();
        let e = BSplineCurve::new(other_knots, c.control_vectors().to_vec()).unwrap();
        assert!(!c.abs_diff_eq(&e, 1e-3));
    }

    #[test]
    fn knots_are_compared_in_parameter_units() {
        let k = KnotVector::new(1, vec![0., 0., 1., 2., 2.]).unwrap();
        let l = KnotVector::new(1, vec![0., 0., 1.0 + 1e-6, 2., 2.]).unwrap();
        assert!(k.abs_diff_eq(&l, 2e-6) && !k.abs_diff_eq(&l, 1e-7));
        assert!(!k.abs_diff_eq(&l, f64::NAN));
        let b = BezierCurve::from_weighted(&[DVec3::ZERO, DVec3::X], &[1.0, 1.0]).unwrap();
        let s = crate::BSplineCurve::from_bezier(&b);
        assert!(!s.abs_diff_eq(&s, f64::NAN));
        assert!(s.abs_diff_eq(&s, 0.0));
    }
}
