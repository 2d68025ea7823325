//! Closed point curves: the end meets the start with the same tangent
//! direction ([notes](crate::math) §6, the connecting developable of a
//! closed curve is traced through its seam).

use glam::DVec3;

use super::PointCurve;
use crate::projective::DEPENDENCE_TOLERANCE;

/// Scale-free distance of C(end) from C(start) accepted as equal.
const SEAM_DISTANCE: f64 = 1e-12;

/// Angle (radians) between the end tangents accepted as one direction.
const SEAM_ANGLE: f64 = 1e-9;

/// Whether a point curve is closed: its end point is its start point and
/// its end tangents have the same direction (a G¹ seam; the speeds may
/// differ).
///
/// ```text
/// ‖C(b) − C(a)‖ ≤ 10⁻¹²·L,   ∠(C′(a), C′(b)) ≤ 10⁻⁹ rad
/// L = diagonal of the bounding box of the finite control points
/// ```
///
/// `false` where an end is at infinity, an end derivative is zero or the
/// curve has no size (every control point equal). Used by
/// [`Envelope::trace`](crate::Envelope::trace) (§6) to follow a closed
/// second curve periodically.
///
/// ```
/// use developable::prelude::*;
/// use developable::is_closed;
/// use glam::DVec3;
/// let w = std::f64::consts::FRAC_1_SQRT_2;
/// let circle = BSplineCurve::ellipse(DVec3::ZERO, DVec3::X, DVec3::Y).unwrap();
/// assert!(is_closed(&circle));
/// // A quarter arc is not closed.
/// let arc = BezierCurve::from_weighted(&[DVec3::X, DVec3::new(1.0, 1.0, 0.0), DVec3::Y], &[1.0, w, 1.0]).unwrap();
/// assert!(!is_closed(&arc));
/// ```
#[must_use]
pub fn is_closed<C: PointCurve + ?Sized>(curve: &C) -> bool {
    let (a, b) = curve.domain();
    let (Ok([p, dp, ..]), Ok([q, dq, ..])) = (
        curve.cartesian_derivatives(a),
        curve.cartesian_derivatives(b),
    ) else {
        return false;
    };
    let (mut lo, mut hi) = (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY));
    for v in curve.control_vectors() {
        if v.w.abs() > DEPENDENCE_TOLERANCE * v.length() {
            let x = v.truncate() / v.w;
            lo = lo.min(x);
            hi = hi.max(x);
        }
    }
    let size = (hi - lo).length();
    if !(size > 0.0 && size.is_finite()) || dp == DVec3::ZERO || dq == DVec3::ZERO {
        return false;
    }
    let angle = dp.cross(dq).length().atan2(dp.dot(dq));
    p.distance(q) <= SEAM_DISTANCE * size && angle <= SEAM_ANGLE
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{BezierCurve, RationalBSpline};

    fn circle(a: f64) -> RationalBSpline<crate::Point> {
        RationalBSpline::ellipse(DVec3::ZERO, a * DVec3::X, DVec3::Y).unwrap()
    }

    #[test]
    fn ellipses_are_closed_and_open_curves_are_not() {
        assert!(is_closed(&circle(1.0)));
        assert!(is_closed(&circle(1.5)));
        // A closed polygon with a corner at the seam: same point, other tangent.
        let corner =
            BezierCurve::from_weighted(&[DVec3::ZERO, DVec3::X, DVec3::Y, DVec3::ZERO], &[1.0; 4])
                .unwrap();
        assert!(!is_closed(&corner));
        // Every control point equal: no size.
        let point = BezierCurve::from_weighted(&[DVec3::ONE; 3], &[1.0; 3]).unwrap();
        assert!(!is_closed(&point));
        // A seam gap of 10⁻⁹: open.
        let gap = BezierCurve::from_weighted(
            &[DVec3::ZERO, DVec3::X, DVec3::Y, DVec3::new(1e-9, 0.0, 0.0)],
            &[1.0; 4],
        )
        .unwrap();
        assert!(!is_closed(&gap));
    }
}
