//! The plane of a planar point curve ([notes](crate::math) §6: the
//! connecting developable of two planar curves, [Pottmann & Farin 1995]
//! §6, Fig. 10, needs each curve's plane).
//!
//! [Pottmann & Farin 1995]: https://doi.org/10.1016/0167-8396(94)00031-M

use glam::{DVec3, DVec4};

use crate::developable::svd::singular_values;
use crate::projective::DEPENDENCE_TOLERANCE;
use crate::{Argument, Error, Plane, PointCurve};

/// σ₃/σ₁ at or below which a curve's control vectors span at most a line:
/// the plane through it is not unique.
const STRAIGHT_TOLERANCE: f64 = 1e-12;

/// The plane through a planar point curve: the null vector of its
/// homogeneous control vectors, found as the right singular vector of the
/// smallest singular value of the n × 4 matrix of the control vectors
/// after moving the centroid c of the finite control points to the origin,
/// dividing by their size L (bounding-box diagonal) and normalizing each
/// row.
///
/// ```text
/// Xᵢ′ = ((wᵢxᵢ − wᵢc)/L, wᵢ) / ‖·‖,   Xᵢ′·V′ = 0  (V′ = v₄ of the SVD)
/// V = (n′, L·d′ − c·n′)               (back to the curve's coordinates)
/// deviation = max |n̂·xᵢ + d̂|          (finite control points)
///           = L·asin|n̂·ûᵢ|             (control vectors (uᵢ, 0) at infinity)
/// ```
///
/// `tolerance` is an absolute distance in the curve's units. Errors: a
/// negative or non-finite tolerance ([`Error::InvalidArgument`]), a
/// straight curve or a point, whose plane is not unique (σ₃ ≤ 10⁻¹²·σ₁,
/// [`Error::PlaneNotUnique`]), and a deviation above the tolerance
/// ([`Error::NotPlanar`]). A planar curve lies in the plane of its control
/// points (§3: a rational curve is a combination of its control vectors).
///
/// ```
/// use developable::prelude::*;
/// use developable::plane_of;
/// use glam::DVec3;
/// // A parabolic arc through X and Y with its middle control point Z:
/// // in the plane x + y + z = 1.
/// let c = BezierCurve::from_weighted(&[DVec3::X, DVec3::Z, DVec3::Y], &[1.0; 3]).unwrap();
/// let p = plane_of(&c, 1e-12).unwrap();
/// assert!(p.coincides(Plane::from_equation(1.0, 1.0, 1.0, -1.0).unwrap()));
/// // Lift the middle point off that plane by 0.1 along its normal: refused.
/// let lifted = DVec3::Z + 0.1 * DVec3::ONE.normalize();
/// let bent = BezierCurve::from_weighted(&[DVec3::X, lifted, DVec3::Y], &[1.0; 3]).unwrap();
/// let p = plane_of(&bent, 1e-12).unwrap(); // three points always span a plane
/// assert!(p.contains(Point::from_cartesian(lifted).unwrap()));
/// let twisted = BezierCurve::from_weighted(&[DVec3::X, DVec3::Z, DVec3::Y, DVec3::ZERO], &[1.0; 4]).unwrap();
/// assert!(matches!(plane_of(&twisted, 1e-3), Err(Error::NotPlanar { .. })));
/// ```
pub fn plane_of<C: PointCurve + ?Sized>(curve: &C, tolerance: f64) -> Result<Plane, Error> {
    if !(tolerance >= 0.0 && tolerance.is_finite()) {
        return Err(Error::InvalidArgument {
            what: Argument::Tolerance,
            value: tolerance,
        });
    }
    let vectors = curve.control_vectors();
    let finite = |v: &DVec4| v.w.abs() > DEPENDENCE_TOLERANCE * v.length();
    let points: Vec<DVec3> = vectors
        .iter()
        .filter(|v| finite(v))
        .map(|v| v.truncate() / v.w)
        .collect();
    let (center, size) = if points.is_empty() {
        (DVec3::ZERO, 1.0)
    } else {
        let (lo, hi) = points.iter().fold(
            (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY)),
            |(lo, hi), p| (lo.min(*p), hi.max(*p)),
        );
        let c = points.iter().sum::<DVec3>() / points.len() as f64;
        let l = (hi - lo).length();
        (c, if l > 0.0 && l.is_finite() { l } else { 1.0 })
    };
    let rows: Vec<DVec4> = vectors
        .iter()
        .map(|v| {
            let r = DVec4::from(((v.truncate() - center * v.w) / size, v.w));
            r / r.length()
        })
        .collect();
    let (sigma, basis) = singular_values(&rows);
    let ratio = sigma[2] / sigma[0];
    if !(ratio > STRAIGHT_TOLERANCE) {
        return Err(Error::PlaneNotUnique {
            ratio: if ratio.is_finite() { ratio } else { 0.0 },
        });
    }
    let v = basis[3];
    let normal = v.truncate();
    let unit = normal.length();
    // Deviations in the rescaled frame, back to the curve's units.
    let deviation = vectors
        .iter()
        .map(|x| {
            if finite(x) {
                let p = (x.truncate() / x.w - center) / size;
                (normal.dot(p) + v.w).abs() / unit * size
            } else {
                let u = x.truncate();
                (normal.dot(u).abs() / (unit * u.length())).min(1.0).asin() * size
            }
        })
        .fold(0.0f64, f64::max);
    if !(deviation <= tolerance) {
        return Err(Error::NotPlanar {
            deviation,
            tolerance,
        });
    }
    Plane::from_homogeneous(DVec4::from((
        normal / unit,
        (size * v.w - center.dot(normal)) / unit,
    )))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{BSplineCurve, BezierCurve, Element};

    /// The unit circle about `center` in the plane spanned by the
    /// orthonormal `ex`, `ey`.
    fn circle(center: DVec3, ex: DVec3, ey: DVec3) -> BSplineCurve {
        BSplineCurve::ellipse(center, ex, ey).unwrap()
    }

    #[test]
    fn tilted_circle_gives_its_plane() {
        let ex = DVec3::new(1.0, 2.0, 2.0) / 3.0;
        let ey = DVec3::new(2.0, 1.0, -2.0) / 3.0;
        let normal = ex.cross(ey);
        let center = DVec3::new(0.3, -0.7, 0.2);
        let c = circle(center, ex, ey);
        let p = plane_of(&c, 1e-12).unwrap();
        let v = p.homogeneous();
        let n = v.truncate();
        let sign = n.dot(normal).signum();
        let d = -normal.dot(center);
        let (nerr, derr) = ((sign * n - normal).length(), (sign * v.w - d).abs());
        assert!(nerr <= 1e-15 && derr <= 1e-15, "{nerr:e} {derr:e}");
    }

    #[test]
    fn helix_like_cubic_is_refused() {
        let c = BezierCurve::from_weighted(
            &[
                DVec3::new(1.0, 0.0, 0.0),
                DVec3::new(1.0, 1.0, 0.25),
                DVec3::new(-1.0, 1.0, 0.5),
                DVec3::new(-1.0, 0.0, 0.75),
            ],
            &[1.0; 4],
        )
        .unwrap();
        match plane_of(&c, 1e-9) {
            Err(Error::NotPlanar {
                deviation,
                tolerance,
            }) => {
                assert_eq!(tolerance, 1e-9);
                assert!(deviation > 0.05 && deviation < 1.0, "{deviation}");
            }
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn straight_and_bad_input_are_refused() {
        let line = BezierCurve::from_weighted(&[DVec3::ZERO, DVec3::ONE], &[1.0; 2]).unwrap();
        assert!(matches!(
            plane_of(&line, 1e-9),
            Err(Error::PlaneNotUnique { .. })
        ));
        let collinear = BezierCurve::from_weighted(
            &[DVec3::ZERO, DVec3::ONE, DVec3::splat(3.0)],
            &[1.0, 2.0, 1.0],
        )
        .unwrap();
        assert!(matches!(
            plane_of(&collinear, 1e-9),
            Err(Error::PlaneNotUnique { .. })
        ));
        let c = circle(DVec3::ZERO, DVec3::X, DVec3::Y);
        for t in [-1.0, f64::NAN, f64::INFINITY] {
            assert!(matches!(
                plane_of(&c, t),
                Err(Error::InvalidArgument { .. })
            ));
        }
        assert!(plane_of(&c, 0.0).unwrap().coincides(Plane::XY));
    }
}
