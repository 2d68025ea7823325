//! Blossoms (polar forms) of rational Bézier and B-spline curves of points
//! or planes ([Pottmann & Farin 1995], Remark 5.2; Seidel's blossoming
//! principle), written once over homogeneous vectors.
//!
//! The blossom of a degree-m polynomial piece C is the unique function
//! `b(x₁, …, x_m)` that is symmetric, affine in each argument and equal to
//! C on the diagonal, b(t, …, t) = C(t). De Casteljau's and de Boor's
//! algorithms compute it when every step gets its own argument.
//!
//! [Pottmann & Farin 1995]: https://doi.org/10.1016/0167-8396(94)00031-M

use glam::DVec4;

use super::kernel::{de_boor_steps, de_casteljau_steps, with_copy};
use super::{KnotVector, RationalBSpline, RationalCurve};
use crate::error::Argument;
use crate::{Counted, Element, Error};

/// Checks that there are exactly `degree` arguments, all finite.
pub(crate) fn check_arguments(degree: usize, args: &[f64]) -> Result<(), Error> {
    if args.len() != degree {
        return Err(Error::Count {
            what: Counted::BlossomArguments,
            expected: degree,
            found: args.len(),
        });
    }
    if let Some(&value) = args.iter().find(|x| !x.is_finite()) {
        return Err(Error::InvalidArgument {
            what: Argument::BlossomArgument,
            value,
        });
    }
    Ok(())
}

/// Errors with a non-finite coordinate of a computed blossom value (the
/// arguments lie so far outside the span that the value overflows).
fn check_value(v: DVec4) -> Result<DVec4, Error> {
    crate::error::check_finite(v, 0)?;
    Ok(v)
}

/// The blossom of a Bézier polynomial with control vectors `control` at
/// validated arguments (de Casteljau with one argument per step).
pub(crate) fn bezier_blossom(control: &[DVec4], args: &[f64]) -> Result<DVec4, Error> {
    check_arguments(control.len() - 1, args)?;
    let v = with_copy(control, |pts| {
        de_casteljau_steps(pts, args.len(), |r| args[r - 1]);
        pts[0]
    });
    check_value(v)
}

/// The span whose piece [`CurveForm::blossom`](crate::CurveForm::blossom)
/// uses: the span of the midpoint c = (min xᵣ + max xᵣ)/2 of the
/// arguments, c clamped to the domain (the last span at its end, as for
/// evaluation). Arguments already validated.
pub(crate) fn span_of_arguments(knots: &KnotVector, args: &[f64]) -> usize {
    let (a, b) = knots.domain();
    let lo = args.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = args.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    // Halves first: the sum of two large finite arguments may overflow.
    let c = (0.5 * lo + 0.5 * hi).clamp(a, b);
    knots.span_unchecked(c)
}

/// Checks that `span` is a non-empty span k of the domain, m ≤ k ≤ n.
pub(crate) fn check_span(knots: &KnotVector, span: usize) -> Result<(), Error> {
    let m = knots.degree();
    let n = knots.control_count() - 1;
    let u = knots.knots();
    if span < m || span > n || u[span] == u[span + 1] {
        // Count the valid indices as m..=n; an empty span is as invalid as
        // one outside that range.
        return Err(Error::IndexOutOfRange {
            what: Counted::BezierPieces,
            index: span,
            count: n + 1,
        });
    }
    Ok(())
}

/// The first `levels` de Boor steps of span k at the arguments: the
/// vectors `pts[levels..=m]` (validated span and arguments).
pub(crate) fn de_boor_polar<R>(
    knots: &KnotVector,
    control: &[DVec4],
    span: usize,
    args: &[f64],
    levels: usize,
    read: impl FnOnce(&[DVec4]) -> R,
) -> R {
    let m = knots.degree();
    with_copy(&control[span - m..=span], |pts| {
        de_boor_steps(pts, knots.knots(), span, levels, |r| args[r - 1]);
        read(&pts[levels..])
    })
}

impl<E: Element> RationalBSpline<E> {
    /// The blossom of the polynomial piece on the span k = `span`
    /// (`u_k` < `u_{k+1}`, m ≤ k ≤ n): de Boor's algorithm with one argument
    /// per step (eq. 5.33 of Piegl & Tiller with xᵣ in step r),
    ///
    /// ```text
    /// P_jʳ = (1 − α)·P_{j−1}ʳ⁻¹ + α·P_jʳ⁻¹,   α = (xᵣ − uᵢ)/(u_{i+m+1−r} − uᵢ),   i = k − m + j
    /// b_k(x₁, …, x_m) = P_mᵐ
    /// ```
    ///
    /// It is symmetric, multi-affine and `b_k(t, …, t)` = C(t) for t in the
    /// span; the arguments may lie anywhere (the piece's polynomial is
    /// continued). By the de Boor–Fix / blossoming principle the control
    /// vectors are `D_i = b_k(u_{i+1}, …, u_{i+m})` for every span k with
    /// i ≤ k ≤ i + m. Errors: a span outside m … n or empty
    /// ([`Error::IndexOutOfRange`]), not exactly m arguments
    /// ([`Error::Count`] of [`Counted::BlossomArguments`]), a non-finite
    /// argument ([`Error::InvalidArgument`]) or value ([`Error::NonFinite`]).
    ///
    /// ```
    /// use developable::prelude::*;
    /// use glam::DVec4;
    /// let knots = KnotVector::new(2, vec![0., 0., 0., 1., 2., 3., 3., 3.]).unwrap();
    /// let u = DualBSpline::new(knots, vec![DVec4::X, DVec4::Y, DVec4::Z,
    ///     DVec4::new(1.0, 1.0, 0.0, 1.0), DVec4::W]).unwrap();
    /// // D₂ = b_k(u₃, u₄) = b_k(1, 2) on each span k = 2, 3, 4 of its support.
    /// for k in 2..=4 {
    ///     let d = u.piece_blossom(k, &[1.0, 2.0]).unwrap();
    ///     assert!((d - DVec4::Z).length() < 1e-15);
    /// }
    /// ```
    pub fn piece_blossom(&self, span: usize, args: &[f64]) -> Result<DVec4, Error> {
        let knots = self.knots();
        check_span(knots, span)?;
        check_arguments(knots.degree(), args)?;
        let m = knots.degree();
        let v = de_boor_polar(knots, self.control_vectors(), span, args, m, |level| {
            level[0]
        });
        check_value(v)
    }
}

/// [`CurveForm::blossom`](crate::CurveForm::blossom) of a B-spline: the
/// piece on the span of the arguments' midpoint.
pub(crate) fn bspline_blossom<E: Element>(
    curve: &RationalBSpline<E>,
    args: &[f64],
) -> Result<DVec4, Error> {
    let knots = curve.knots();
    check_arguments(knots.degree(), args)?;
    curve.piece_blossom(span_of_arguments(knots, args), args)
}

/// The two vectors of the penultimate polar step of the piece on span k
/// at m − 1 arguments: `b_k(x₁, …, x_{m−1}, u_k)` and
/// `b_k(x₁, …, x_{m−1}, u_{k+1})` (for a Bézier curve `b(…, 0)` and
/// `b(…, 1)`). Span and arguments validated by the caller.
pub(crate) fn penultimate_polar(
    knots: &KnotVector,
    control: &[DVec4],
    span: usize,
    args: &[f64],
) -> [DVec4; 2] {
    let m = knots.degree();
    de_boor_polar(knots, control, span, args, m - 1, |level| {
        [level[0], level[1]]
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{CurveForm, Plane, Point, RationalBezier};

    fn spline() -> RationalBSpline<Plane> {
        let knots = KnotVector::new(3, vec![0., 0., 0., 0., 1., 1., 2., 4., 4., 4., 4.]).unwrap();
        RationalBSpline::new(
            knots,
            vec![
                DVec4::new(1.0, 0.0, 0.2, -1.0),
                DVec4::new(0.3, 1.0, 0.0, -1.0),
                DVec4::new(-1.0, 0.1, 0.4, -1.0),
                DVec4::new(-0.3, -1.0, 0.5, -1.2),
                DVec4::new(0.2, 0.4, -1.0, 0.7),
                DVec4::new(1.5, -0.4, 0.3, 1.0),
                DVec4::new(0.0, 0.5, 1.0, -0.3),
            ],
        )
        .unwrap()
    }

    #[test]
    fn control_vectors_are_blossoms_at_consecutive_knots() {
        let c = spline();
        let u = c.knots().knots().to_vec();
        for (i, d) in c.control_vectors().iter().enumerate() {
            let args = &u[i + 1..=i + 3];
            let b = c.blossom(args).unwrap();
            assert!((b - *d).length() <= 1e-14 * d.length(), "D{i}");
        }
    }

    #[test]
    fn diagonal_is_the_curve_on_both_forms() {
        let c = spline();
        for t in [0.0, 0.5, 1.0, 1.5, 2.0, 3.3, 4.0] {
            let b = c.blossom(&[t; 3]).unwrap();
            assert_eq!(b, c.eval_homogeneous(t).unwrap(), "t = {t}");
        }
        let z = RationalBezier::<Point>::new(vec![DVec4::W, DVec4::X, DVec4::Y]).unwrap();
        assert_eq!(
            z.blossom(&[0.3, 0.3]).unwrap(),
            z.eval_homogeneous(0.3).unwrap()
        );
    }

    #[test]
    fn bad_arguments_and_spans() {
        let c = spline();
        assert_eq!(
            c.blossom(&[0.5, 0.5]).unwrap_err(),
            Error::Count {
                what: Counted::BlossomArguments,
                expected: 3,
                found: 2
            }
        );
        assert!(matches!(
            c.blossom(&[0.5, f64::NAN, 0.1]),
            Err(Error::InvalidArgument {
                what: Argument::BlossomArgument,
                ..
            })
        ));
        // Span 4 is [1, 1]: empty.
        assert!(matches!(
            c.piece_blossom(4, &[1.0; 3]),
            Err(Error::IndexOutOfRange { .. })
        ));
        assert!(c.piece_blossom(2, &[1.0; 3]).is_err());
        assert!(c.piece_blossom(7, &[1.0; 3]).is_err());
        // Overflow is an error, never ∞ in Ok.
        assert!(matches!(
            c.blossom(&[1e300, -1e300, 1e300]),
            Err(Error::NonFinite { .. })
        ));
    }
}
