//! Blossoms (polar forms) of Bézier and B-spline curves of points and of
//! planes, `CurveForm::blossom` and `RationalBSpline::piece_blossom`:
//! symmetric, multi-affine, the curve on the diagonal, the Bézier points at
//! (0…0, 1…1), the B-spline control vectors at consecutive knots.
//!
//! Tolerance: [`TOL_SAME`] relative to the curve's scale (a chain of m
//! affine combinations; arguments outside the span extrapolate by factors
//! of at most a few, see `curve/mod.rs`).

use developable::{
    CurveForm, Element, Plane, Point, RationalBSpline, RationalBezier, RationalCurve,
};
use glam::DVec4;
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;

use super::{TOL_SAME, is_failure};
use crate::support::*;

/// Arguments in the window [a, b] widened by `spread`·(b − a) on each side.
fn arguments(window: (f64, f64), raw: &[f64], spread: f64) -> Vec<f64> {
    let (a, b) = window;
    raw.iter()
        .map(|x| a + (b - a) * ((1.0 + 2.0 * spread) * x - spread))
        .collect()
}

/// The window of a curve's arguments: the whole domain widened by half its
/// length for a Bézier curve (one polynomial), one span of a B-spline (its
/// polynomial piece; far outside a short span the values grow like
/// (distance/length)^m and the scale-relative tolerance would not apply).
fn window<C: CurveForm>(c: &C, pick: f64) -> ((f64, f64), f64) {
    let knots = c.knot_vector();
    if knots.distinct().len() == 2 && knots.is_clamped() {
        return (c.domain(), 0.5);
    }
    let (a, b) = c.domain();
    let k = knots.span(a + (b - a) * pick).expect("in the domain");
    let u = knots.knots();
    ((u[k], u[k + 1]), 0.0)
}

/// Symmetry, multi-affinity and the diagonal of any curve form.
fn check_polar_form<C: CurveForm>(
    c: &C,
    raw: &[f64],
    lambda: f64,
    swap: usize,
) -> Result<(), TestCaseError> {
    let m = c.degree();
    let ((a, b), spread) = window(c, raw[m + 1]);
    let mut args = arguments((a, b), &raw[..m], spread);
    let mid = c.blossom(&args)?;
    let tol = TOL_SAME * c.scale();
    // Symmetric: a permutation (reversal, then a swap of two) changes nothing.
    let mut perm = args.clone();
    perm.reverse();
    perm.swap(0, swap % m);
    let p = c.blossom(&perm)?;
    prop_assert!((p - mid).length() <= tol, "not symmetric: {p} vs {mid}");
    // Multi-affine in the first argument (with the others fixed, the span
    // of the midpoint may change: compare on the piece of the original).
    let (x, y) = (args[0], a + (b - a) * raw[m]);
    args[0] = (1.0 - lambda) * x + lambda * y;
    let combined = c.blossom(&args);
    args[0] = y;
    let other = c.blossom(&args);
    args[0] = x;
    if let (Ok(combined), Ok(other)) = (combined, other) {
        let expected = (1.0 - lambda) * mid + lambda * other;
        // Only meaningful when the three argument lists share a span.
        if same_span(c, &args, x, y, lambda) {
            prop_assert!(
                (combined - expected).length() <= 4.0 * tol,
                "not affine: {combined} vs {expected}"
            );
        }
    }
    // The diagonal is the curve.
    for t in params(c) {
        let d = c.blossom(&vec![t; m])?;
        let e = c.eval_homogeneous(t)?;
        prop_assert!((d - e).length() <= tol, "diagonal at {t}: {d} vs {e}");
    }
    Ok(())
}

/// Whether replacing the first argument by x, y or their combination keeps
/// the midpoint in one span (always for a Bézier curve).
fn same_span<C: CurveForm>(c: &C, args: &[f64], x: f64, y: f64, lambda: f64) -> bool {
    let knots = c.knot_vector();
    let span = |first: f64| {
        let mut v = args.to_vec();
        v[0] = first;
        let lo = v.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let (a, b) = knots.domain();
        knots.span((0.5 * lo + 0.5 * hi).clamp(a, b)).ok()
    };
    let s = span(x);
    s == span(y) && s == span((1.0 - lambda) * x + lambda * y)
}

/// Bézier points are the blossom at (0^{m−i}, 1^i).
fn check_bezier_points<E: Element>(c: &RationalBezier<E>) -> Result<(), TestCaseError> {
    let m = c.degree();
    for (i, b) in c.control_vectors().iter().enumerate() {
        let mut args = vec![0.0; m - i];
        args.extend(std::iter::repeat_n(1.0, i));
        let p = c.blossom(&args)?;
        prop_assert!((p - *b).length() <= TOL_SAME * c.scale(), "B{i}");
    }
    Ok(())
}

/// Control vectors are the blossom at consecutive knots, through
/// `blossom` and through `piece_blossom` on every span of their support.
fn check_control_vectors<E: Element>(c: &RationalBSpline<E>) -> Result<(), TestCaseError> {
    let m = c.degree();
    let u = c.knots().knots().to_vec();
    let n = c.control_vectors().len() - 1;
    let tol = TOL_SAME * c.scale();
    for (i, d) in c.control_vectors().iter().enumerate() {
        let args = &u[i + 1..=i + m];
        let p = c.blossom(args)?;
        prop_assert!((p - *d).length() <= tol, "D{} = {} vs {}", i, d, p);
        for k in i.max(m)..=(i + m).min(n) {
            if u[k] < u[k + 1] {
                let q = c.piece_blossom(k, args)?;
                prop_assert!((q - *d).length() <= tol, "D{i} on span {k}");
            }
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(config(CASES))]

    #[test]
    fn bezier_blossoms_of_points_and_planes(
        p in bezier::<Point>(),
        q in bezier::<Plane>(),
        raw in prop::collection::vec(0.0f64..1.0, 8),
        lambda in -1.0f64..2.0,
        swap in 0usize..8,
    ) {
        check_polar_form(&p, &raw, lambda, swap)?;
        check_polar_form(&q, &raw, lambda, swap)?;
        check_bezier_points(&p)?;
        check_bezier_points(&q)?;
    }

    #[test]
    fn bspline_blossoms_of_points_and_planes(
        p in bspline::<Point>(),
        q in bspline::<Plane>(),
        raw in prop::collection::vec(0.0f64..1.0, 8),
        lambda in 0.0f64..1.0,
        swap in 0usize..8,
    ) {
        check_polar_form(&p, &raw, lambda, swap)?;
        check_polar_form(&q, &raw, lambda, swap)?;
        check_control_vectors(&p)?;
        check_control_vectors(&q)?;
    }
}

#[test]
fn negative_controls_the_checks_can_fail() {
    // A curve whose "control vectors" are off: the consecutive-knot check fails.
    let c = sample_bspline::<Point>();
    let mut control = c.control_vectors().to_vec();
    control[1] *= 1.0 + 1e-6;
    control[1] += DVec4::new(1e-3, 0.0, 0.0, 0.0);
    let wrong = RationalBSpline::<Point>::new(c.knots().clone(), control).unwrap();
    // Blossoms of the wrong curve compared with the original's vectors.
    let u = c.knots().knots().to_vec();
    let m = c.degree();
    let r: Result<(), TestCaseError> = (|| {
        for (i, d) in c.control_vectors().iter().enumerate() {
            let p = wrong.blossom(&u[i + 1..=i + m])?;
            prop_assert!((p - *d).length() <= TOL_SAME * c.scale());
        }
        Ok(())
    })();
    assert!(is_failure(r));
    // The Bézier points of a reversed curve are not its blossom at (0…0, 1…1).
    let b = sample_bezier::<Plane>();
    let r = (|| {
        let m = b.degree();
        let p = b.blossom(&vec![0.0; m])?;
        let last = b.control_vectors()[m];
        prop_assert!((p - last).length() <= TOL_SAME * b.scale());
        Ok(())
    })();
    assert!(is_failure(r));
}
