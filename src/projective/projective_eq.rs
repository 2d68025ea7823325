//! Projective equality for the `approx` traits ([`AbsDiffEq`],
//! [`RelativeEq`], [`UlpsEq`]) on points, planes and lines.
//!
//! A homogeneous vector stands for its element up to a non-zero factor of
//! either sign, so the traits compare *normalized* vectors, and both signs:
//!
//! ```text
//! X̂ = (X / m) / ‖X / m‖,   m = maxᵢ |Xᵢ|        (unit Euclidean length, no overflow)
//! A ≈ B   ⇔   ∀i: Âᵢ ≈ B̂ᵢ   or   ∀i: Âᵢ ≈ −B̂ᵢ
//! ```
//!
//! where `≈` on coordinates is `approx`'s own test for `f64` (absolute,
//! relative or in ulps) with the caller's tolerances. The coordinates of X̂
//! lie in [−1, 1], so ε is an absolute, scale-free bound: the same whatever
//! the scale of A and B. Vectors with a NaN or infinite coordinate, and the
//! zero vector, equal nothing (not even themselves).

use approx::{AbsDiffEq, RelativeEq, UlpsEq};

use super::{Line, Plane, Point};

/// The default ε (and maximal relative difference) of the projective
/// comparisons: `8·f64::EPSILON` ≈ 1.8e-15, a few rounding errors of the
/// normalization (the tests see at most half of it), so that `λ·X ≈ X`
/// holds at the default for λ ≠ 0 whose product λ·X neither overflows nor
/// underflows (subnormal coordinates lose digits).
pub(crate) const DEFAULT_EPSILON: f64 = 8.0 * f64::EPSILON;

/// The factors (m, ℓ) of the unit normalization x ↦ (x/m)/ℓ of a vector
/// (m its largest modulus, ℓ the length of v/m, in [1, √n]); `None` for a
/// vector with a non-finite coordinate or the zero vector.
fn unit_factors(v: impl Iterator<Item = f64> + Clone) -> Option<(f64, f64)> {
    let mut m = 0.0_f64;
    for x in v.clone() {
        if !x.is_finite() {
            return None;
        }
        m = m.max(x.abs());
    }
    if m == 0.0 {
        return None;
    }
    let l = v.map(|x| (x / m) * (x / m)).sum::<f64>().sqrt();
    Some((m, l))
}

/// Whether two vectors of equal length are equal up to one non-zero factor
/// of either sign: their unit normalizations agree coordinatewise (by
/// `close`) up to a common sign. `false` for different lengths, a
/// non-finite coordinate or a zero vector.
pub(crate) fn equal_up_to_factor<A, B>(a: A, b: B, close: impl Fn(f64, f64) -> bool) -> bool
where
    A: Iterator<Item = f64> + Clone,
    B: Iterator<Item = f64> + Clone,
{
    if a.clone().count() != b.clone().count() {
        return false;
    }
    let (Some((ma, la)), Some((mb, lb))) = (unit_factors(a.clone()), unit_factors(b.clone()))
    else {
        return false;
    };
    let pairs = || {
        a.clone()
            .zip(b.clone())
            .map(|(x, y)| (x / ma / la, y / mb / lb))
    };
    pairs().all(|(x, y)| close(x, y)) || pairs().all(|(x, y)| close(x, -y))
}

/// The coordinates compared for a line: its Plücker 6-vector (d, m).
fn line_coordinates(l: &Line) -> impl Iterator<Item = f64> + Clone {
    l.plucker().into_iter()
}

macro_rules! projective_approx {
    ($ty:ty, $coords:expr, $abs_doc:literal, $rel_doc:literal, $ulps_doc:literal) => {
        #[doc = $abs_doc]
        impl AbsDiffEq for $ty {
            type Epsilon = f64;

            /// `8·f64::EPSILON`, a few roundings of the normalization.
            fn default_epsilon() -> f64 {
                DEFAULT_EPSILON
            }

            /// `|Âᵢ − (±B̂ᵢ)| ≤ ε` for every coordinate of the unit-normalized
            /// vectors, with one sign for all of them.
            fn abs_diff_eq(&self, other: &Self, epsilon: f64) -> bool {
                equal_up_to_factor($coords(self), $coords(other), |x, y| {
                    x.abs_diff_eq(&y, epsilon)
                })
            }
        }

        #[doc = $rel_doc]
        impl RelativeEq for $ty {
            /// `8·f64::EPSILON`, as [`AbsDiffEq::default_epsilon`].
            fn default_max_relative() -> f64 {
                DEFAULT_EPSILON
            }

            /// `f64::relative_eq` on every pair of unit-normalized
            /// coordinates (Âᵢ, ±B̂ᵢ), one sign for all of them.
            fn relative_eq(&self, other: &Self, epsilon: f64, max_relative: f64) -> bool {
                equal_up_to_factor($coords(self), $coords(other), |x, y| {
                    x.relative_eq(&y, epsilon, max_relative)
                })
            }
        }

        #[doc = $ulps_doc]
        impl UlpsEq for $ty {
            /// 4, as for `f64`.
            fn default_max_ulps() -> u32 {
                4
            }

            /// `f64::ulps_eq` on every pair of unit-normalized coordinates
            /// (Âᵢ, ±B̂ᵢ), one sign for all of them.
            fn ulps_eq(&self, other: &Self, epsilon: f64, max_ulps: u32) -> bool {
                equal_up_to_factor($coords(self), $coords(other), |x, y| {
                    x.ulps_eq(&y, epsilon, max_ulps)
                })
            }
        }
    };
}

projective_approx!(
    Point,
    |p: &Point| p.0.to_array().into_iter(),
    "Projective equality of points: the homogeneous vectors agree up to a
non-zero factor of either sign, ε being the largest absolute difference of
the unit-normalized coordinates (see the [`Point`] docs, *Equality*).

```
use approx::{assert_abs_diff_eq, assert_abs_diff_ne};
use developable::Point;
use glam::DVec3;
let p = Point::from_weighted(DVec3::new(1.0, 2.0, 3.0), 1.0).unwrap();
// The same Cartesian point with weight −1e200: the same projective point.
let q = Point::from_weighted(DVec3::new(1.0, 2.0, 3.0), -1e200).unwrap();
assert_ne!(p, q); // `==` compares the raw vectors
assert_abs_diff_eq!(p, q);
let r = Point::from_cartesian(DVec3::new(1.0, 2.0, 3.0 + 1e-9)).unwrap();
assert_abs_diff_ne!(p, r);
assert_abs_diff_eq!(p, r, epsilon = 1e-9);
```",
    "Projective equality of points with `f64`'s relative test on the
unit-normalized coordinates.

```
use approx::assert_relative_eq;
use developable::Point;
use glam::{DVec3, DVec4};
let x = DVec4::new(0.3, -1.7, 2.9, 0.1);
let p = Point::from_homogeneous(x).unwrap();
let q = Point::from_homogeneous(-3.7e-150 * x).unwrap();
assert_relative_eq!(p, q);
// Both represent the same Cartesian point.
assert!((p.to_cartesian().unwrap() - q.to_cartesian().unwrap()).length() < 1e-13);
```",
    "Projective equality of points with `f64`'s ulps test on the
unit-normalized coordinates.

```
use approx::{assert_ulps_eq, assert_ulps_ne};
use developable::Point;
use glam::DVec3;
let d = Point::at_infinity(DVec3::new(0.0, 4.0, 0.0)).unwrap();
assert_ulps_eq!(d, Point::at_infinity(DVec3::NEG_Y).unwrap()); // one point at infinity per line
assert_ulps_ne!(d, Point::at_infinity(DVec3::X).unwrap());
```"
);

projective_approx!(
    Plane,
    |p: &Plane| p.0.to_array().into_iter(),
    "Projective equality of planes: the vectors (a, b, c, d) agree up to a
non-zero factor of either sign, ε being the largest absolute difference of
the unit-normalized coordinates (see the [`Plane`] docs, *Equality*).

```
use approx::{assert_abs_diff_eq, assert_abs_diff_ne};
use developable::Plane;
// −2z + 4 = 0 is the plane z = 2, with the opposite normal.
let h = Plane::from_equation(0.0, 0.0, -2.0, 4.0).unwrap();
assert_abs_diff_eq!(h, Plane::from_equation(0.0, 0.0, 1.0, -2.0).unwrap());
assert_abs_diff_ne!(h, Plane::from_equation(0.0, 0.0, 1.0, 2.0).unwrap()); // z = −2
```",
    "Projective equality of planes with `f64`'s relative test on the
unit-normalized coordinates.

```
use approx::assert_relative_eq;
use developable::{Plane, Point};
use glam::DVec3;
let p = |x, y, z| Point::from_cartesian(DVec3::new(x, y, z)).unwrap();
// The plane through three points is x + y + z = 1, whatever their order.
let h = Plane::through(p(1.0, 0.0, 0.0), p(0.0, 1.0, 0.0), p(0.0, 0.0, 1.0)).unwrap();
let k = Plane::through(p(0.0, 1.0, 0.0), p(1.0, 0.0, 0.0), p(0.0, 0.0, 1.0)).unwrap();
assert_relative_eq!(h, k);
assert_relative_eq!(h, Plane::from_equation(1.0, 1.0, 1.0, -1.0).unwrap());
```",
    "Projective equality of planes with `f64`'s ulps test on the
unit-normalized coordinates.

```
use approx::assert_ulps_eq;
use developable::Plane;
assert_ulps_eq!(Plane::AT_INFINITY, Plane::from_equation(0.0, 0.0, 0.0, -1e-300).unwrap());
```"
);

projective_approx!(
    Line,
    line_coordinates,
    "Projective equality of lines: the Plücker 6-vectors (d, m) agree up to
a non-zero factor of either sign, ε being the largest absolute difference
of the unit-normalized coordinates (see the [`Line`] docs, *Equality*).

```
use approx::{assert_abs_diff_eq, assert_abs_diff_ne};
use developable::{Line, Plane, Point};
use glam::DVec3;
let p = |x, y, z| Point::from_cartesian(DVec3::new(x, y, z)).unwrap();
// The x-axis, as a join of two points and as a meet of two planes.
let a = Line::from_points(p(2.0, 0.0, 0.0), p(-1.0, 0.0, 0.0)).unwrap();
let b = Line::from_planes(Plane::XY, Plane::ZX).unwrap();
assert_abs_diff_eq!(a, b);
assert_abs_diff_ne!(a, Line::from_planes(Plane::XY, Plane::YZ).unwrap());
```",
    "Projective equality of lines with `f64`'s relative test on the
unit-normalized Plücker coordinates.

```
use approx::assert_relative_eq;
use developable::Line;
use glam::DVec3;
let l = Line::from_plucker(DVec3::new(1.0, 2.0, 0.0), DVec3::new(0.0, 0.0, 3.0)).unwrap();
let m = Line::from_plucker(DVec3::new(-1e-3, -2e-3, 0.0), DVec3::new(0.0, 0.0, -3e-3)).unwrap();
assert_relative_eq!(l, m);
```",
    "Projective equality of lines with `f64`'s ulps test on the
unit-normalized Plücker coordinates.

```
use approx::assert_ulps_eq;
use developable::{Line, Plane};
// Two planes meet in the same line in either order (the sign flips).
assert_ulps_eq!(Line::from_planes(Plane::XY, Plane::YZ).unwrap(),
    Line::from_planes(Plane::YZ, Plane::XY).unwrap());
```"
);

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Element, projective_distance};
    use glam::{DVec3, DVec4};

    /// A deterministic pseudo-random stream in [0, 1).
    fn stream(mut s: u64) -> impl FnMut() -> f64 {
        move || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    fn point(v: DVec4) -> Point {
        Point::from_homogeneous(v).unwrap()
    }

    #[test]
    fn scaled_vectors_are_equal_at_the_default() {
        let mut r = stream(0x9e37_79b9_7f4a_7c15);
        let mut worst = 0.0_f64;
        for _ in 0..20_000 {
            let v = DVec4::new(r() - 0.5, r() - 0.5, r() - 0.5, r() - 0.5) * (10.0 * r());
            if v == DVec4::ZERO {
                continue;
            }
            let lambda = (if r() < 0.5 { -1.0 } else { 1.0 }) * 10f64.powf(400.0 * r() - 200.0);
            let w = v * lambda;
            if !w.is_finite() || w.abs().max_element() < 1e-290 {
                continue;
            }
            let (a, b) = (point(v), point(w));
            assert!(a.abs_diff_eq(&b, DEFAULT_EPSILON), "{v} vs {w}");
            assert!(a.relative_eq(&b, DEFAULT_EPSILON, DEFAULT_EPSILON));
            assert!(a.ulps_eq(&b, DEFAULT_EPSILON, 4));
            // The smallest ε that accepts the pair, for the record below.
            let e = (0..=60)
                .map(|k| f64::EPSILON * k as f64 / 8.0)
                .find(|e| a.abs_diff_eq(&b, *e))
                .unwrap();
            worst = worst.max(e);
        }
        // The default has a margin over the worst rounding seen.
        assert!(worst <= 0.5 * DEFAULT_EPSILON, "worst {worst:e}");
    }

    #[test]
    fn sign_and_kind() {
        let v = DVec4::new(1.0, -2.0, 3.0, 0.5);
        assert!(point(v).abs_diff_eq(&point(-v), 0.0));
        let h = Plane::from_homogeneous(v).unwrap();
        assert!(h.relative_eq(&Plane::from_homogeneous(-7.0 * v).unwrap(), 0.0, 1e-15));
        // Mixed signs per coordinate are not a common factor.
        let w = DVec4::new(1.0, 2.0, 3.0, 0.5);
        assert!(!point(v).abs_diff_eq(&point(w), 1e-3));
        // The reference sign must be one for all coordinates.
        assert!(
            !point(DVec4::new(1.0, 1.0, 0.0, 0.0))
                .abs_diff_eq(&point(DVec4::new(1.0, -1.0, 0.0, 0.0)), 0.5)
        );
    }

    #[test]
    fn non_finite_and_bad_tolerances_are_never_equal() {
        assert!(!equal_up_to_factor(
            [f64::NAN, 0.0].into_iter(),
            [f64::NAN, 0.0].into_iter(),
            |x, y| x == y
        ));
        assert!(!equal_up_to_factor(
            [f64::INFINITY, 0.0].into_iter(),
            [1.0, 0.0].into_iter(),
            |_, _| true
        ));
        assert!(!equal_up_to_factor(
            [0.0; 2].into_iter(),
            [0.0; 2].into_iter(),
            |_, _| true
        ));
        assert!(!equal_up_to_factor(
            [1.0].into_iter(),
            [1.0, 0.0].into_iter(),
            |_, _| true
        ));
        let p = Point::ORIGIN;
        assert!(!p.abs_diff_eq(&p, f64::NAN));
        assert!(!p.abs_diff_eq(&Point(DVec4::new(1e-3, 0.0, 0.0, 1.0)), f64::NAN));
        assert!(!p.relative_eq(&Point(DVec4::new(1e-3, 0.0, 0.0, 1.0)), f64::NAN, f64::NAN));
        assert!(!p.ulps_eq(&Point(DVec4::new(1e-3, 0.0, 0.0, 1.0)), f64::NAN, u32::MAX));
        assert!(!p.abs_diff_eq(&p, -1.0));
        // An invalid vector smuggled in by the crate is never equal.
        let bad = Point(DVec4::new(f64::NAN, 0.0, 0.0, 1.0));
        assert!(!bad.abs_diff_eq(&bad, 1.0) && !bad.relative_eq(&bad, 1.0, 1.0));
        assert!(!bad.ulps_eq(&bad, 1.0, u32::MAX));
    }

    #[test]
    fn extreme_scales() {
        let huge = point(DVec4::splat(f64::MAX));
        let tiny = point(DVec4::splat(f64::from_bits(1))); // the smallest subnormal
        assert!(huge.abs_diff_eq(&tiny, 0.0));
        assert!(huge.abs_diff_eq(&point(DVec4::splat(-1.0)), DEFAULT_EPSILON));
        let l = Line::from_plucker(DVec3::new(1e150, 0.0, 0.0), DVec3::new(0.0, 1e150, 0.0));
        let l = l.unwrap();
        assert!(l.ulps_eq(&Line::from_plucker(DVec3::X, DVec3::Y).unwrap(), 0.0, 0));
    }

    /// ε and the sine tolerance of `coincides_within` bound each other:
    /// `coincides_within(t)` ⇒ `abs_diff_eq(√2·t)`, and `abs_diff_eq(e)` ⇒
    /// `coincides_within(√n·e)` (n = 4 for points and planes, 6 for lines).
    #[test]
    fn relation_with_coincides_within() {
        let mut r = stream(42);
        for _ in 0..5_000 {
            let v = DVec4::new(r() - 0.5, r() - 0.5, r() - 0.5, r() - 0.5);
            let dv =
                DVec4::new(r() - 0.5, r() - 0.5, r() - 0.5, r() - 0.5) * 10f64.powf(-8.0 * r());
            let (a, b) = (point(v), point(-3.0 * (v + dv)));
            let t = projective_distance(a.vector(), b.vector());
            let slack = 1.0 + 1e-6;
            assert!(a.abs_diff_eq(&b, 2f64.sqrt() * t * slack + 1e-15));
            let e = (0..200)
                .map(|k| 1e-9 * 1.1f64.powi(k))
                .find(|e| a.abs_diff_eq(&b, *e));
            if let Some(e) = e {
                assert!(a.coincides_within(b, 2.0 * e * slack + 1e-15));
            }
        }
        let x_axis = Line::from_planes(Plane::XY, Plane::ZX).unwrap();
        let q = Point::from_cartesian(DVec3::new(1.0, 1e-6, 0.0)).unwrap();
        let turned = Line::from_points(Point::ORIGIN, q).unwrap();
        assert!(x_axis.coincides_within(turned, 1.01e-6));
        assert!(x_axis.abs_diff_eq(&turned, 1.01e-6 * 2f64.sqrt()));
        assert!(!x_axis.abs_diff_eq(&turned, 0.99e-6 / 6f64.sqrt()));
    }
}
