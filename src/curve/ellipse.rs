//! The full ellipse (and circle) as the standard rational quadratic
//! B-spline of four quarter arcs ([notes](crate::math) §2: conics as
//! rational quadratics, the weight of a quarter arc cos(π/4) = √½).

use glam::DVec3;

use crate::{Argument, BSplineCurve, Error, KnotVector, RationalBSpline};

impl RationalBSpline<crate::Point> {
    /// The ellipse with centre `center` and conjugate semi-diameters `u`,
    /// `v` (orthogonal for the principal axes; |u| = |v| ⊥ for a circle) as
    /// nine control points, weights 1, √½, 1, … and double interior knots:
    ///
    /// ```text
    /// C(t) = center + cos(π t/2)·u + sin(π t/2)·v   at t = 0, ½, 1, …, 4
    /// control points  center + (±u or 0) + (±v or 0),  knots 0 0 0 1 1 2 2 3 3 4 4 4
    /// ```
    ///
    /// So t = k is the angle kπ/2, each span a quarter arc, C(0) = C(4) =
    /// center + u, and the curve is closed with a G∞ seam (it is only C¹
    /// in t at the knots: the speed varies inside each quarter).
    ///
    /// Errors: a non-finite input ([`Error::InvalidArgument`] with
    /// [`Argument::Parameter`]), and u, v spanning no plane: |u × v| not
    /// above 1e-12·|u|·|v| ([`Argument::Size`], with |u × v|).
    ///
    /// ```
    /// use developable::prelude::*;
    /// use glam::DVec3;
    /// let (c, u, v) = (DVec3::new(1.0, 2.0, 3.0), DVec3::new(1.5, 0.0, 0.0), DVec3::new(0.0, 0.8, 0.6));
    /// let e = BSplineCurve::ellipse(c, u, v).unwrap();
    /// for k in 0..=40 {
    ///     let p = e.point(k as f64 / 10.0).unwrap() - c;
    ///     let (x, y) = (p.dot(u) / u.length_squared(), p.dot(v) / v.length_squared());
    ///     assert!((x.hypot(y) - 1.0).abs() < 1e-15);
    ///     assert!((p - x * u - y * v).length() < 1e-15); // in the plane of u, v
    /// }
    /// let q = e.point(1.5).unwrap() - c; // angle 3π/4
    /// assert!((q - (v - u) * std::f64::consts::FRAC_1_SQRT_2).length() < 1e-15);
    /// assert!(is_closed(&e));
    /// ```
    pub fn ellipse(center: DVec3, u: DVec3, v: DVec3) -> Result<BSplineCurve, Error> {
        for value in center
            .to_array()
            .into_iter()
            .chain(u.to_array())
            .chain(v.to_array())
        {
            if !value.is_finite() {
                return Err(Error::InvalidArgument {
                    what: Argument::Parameter,
                    value,
                });
            }
        }
        let area = u.cross(v).length();
        if !(area > 1e-12 * u.length() * v.length()) {
            return Err(Error::InvalidArgument {
                what: Argument::Size,
                value: area,
            });
        }
        let w = std::f64::consts::FRAC_1_SQRT_2;
        let p = [
            (1.0, 0.0),
            (1.0, 1.0),
            (0.0, 1.0),
            (-1.0, 1.0),
            (-1.0, 0.0),
            (-1.0, -1.0),
            (0.0, -1.0),
            (1.0, -1.0),
            (1.0, 0.0),
        ]
        .map(|(x, y)| center + x * u + y * v);
        let knots = KnotVector::new(
            2,
            vec![0.0, 0.0, 0.0, 1.0, 1.0, 2.0, 2.0, 3.0, 3.0, 4.0, 4.0, 4.0],
        )?;
        RationalBSpline::from_weighted(knots, &p, &[1.0, w, 1.0, w, 1.0, w, 1.0, w, 1.0])
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::PointCurve;

    #[test]
    fn quarter_points_and_errors() {
        let e = BSplineCurve::ellipse(DVec3::ZERO, DVec3::X, 2.0 * DVec3::Y).unwrap();
        for (t, p) in [
            (0.0, DVec3::X),
            (1.0, 2.0 * DVec3::Y),
            (2.0, -DVec3::X),
            (3.0, -2.0 * DVec3::Y),
        ] {
            assert!((e.point(t).unwrap() - p).length() < 1e-15);
        }
        let bad = |u: DVec3, v: DVec3| BSplineCurve::ellipse(DVec3::ZERO, u, v).unwrap_err();
        assert!(matches!(
            bad(DVec3::X, 3.0 * DVec3::X),
            Error::InvalidArgument {
                what: Argument::Size,
                ..
            }
        ));
        assert!(matches!(
            bad(DVec3::ZERO, DVec3::Y),
            Error::InvalidArgument {
                what: Argument::Size,
                ..
            }
        ));
        assert!(matches!(
            bad(DVec3::new(f64::NAN, 0.0, 0.0), DVec3::Y),
            Error::InvalidArgument {
                what: Argument::Parameter,
                ..
            }
        ));
    }
}
