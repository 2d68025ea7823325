//! Derivatives against central finite differences, and the de Casteljau /
//! de Boor levels (the penultimate step spans the tangent / generator, the
//! antepenultimate one the osculating plane / point of regression).

use developable::{Plane, Point, RationalCurve};
use glam::DVec4;
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;

use super::{SkewedDerivative, TOL_EVAL, is_failure};
use crate::support::*;

/// Compares the homogeneous derivatives with central differences of the
/// derivative of one order lower, `(C⁽ʲ⁻¹⁾(t+h) − C⁽ʲ⁻¹⁾(t−h))/2h`, at
/// points strictly inside each span (where the curve is one polynomial).
///
/// Step and tolerance: on a span of length L the Bézier form in the local
/// parameter has coefficients ≤ S = `scale()`, so ‖C⁽ʲ⁾‖ ≤ βⱼ = (2m/L)ʲ·S.
/// With h = ηL the truncation error of the central difference of a
/// polynomial is Σ_{odd k ≥ 3} h^{k−1}/k!·C⁽ʲ⁻¹⁺ᵏ⁾ ≤ βⱼ·(2mη)²/6 ≈ 1.7e-9·βⱼ
/// for η = 1e-5, m = 5; the rounding error is about
/// (m+j)·ε·βⱼ₋₁/h ≈ 5e-11·βⱼ. Hence |error| ≤ 1e-8·βⱼ; a wrong factor or
/// knot difference in a derivative is an error of order βⱼ.
fn check_derivatives<C: RationalCurve>(c: &C) -> Result<(), TestCaseError> {
    let m = c.degree();
    let scale = c.scale();
    for (a, b) in spans(c) {
        let l = b - a;
        for s in [0.013, 0.3, 0.5, 0.77, 0.987] {
            let t = a + s * l;
            let (tp, tm) = (t + 1e-5 * l, t - 1e-5 * l);
            let mut d = [DVec4::ZERO; MAX_TEST_DEGREE + 2];
            let mut plus = d;
            let mut minus = d;
            c.derivatives_into(t, &mut d[..m + 2])?;
            c.derivatives_into(tp, &mut plus[..m + 2])?;
            c.derivatives_into(tm, &mut minus[..m + 2])?;
            prop_assert_eq!(d[m + 1], DVec4::ZERO, "order m + 1 must vanish");
            prop_assert_eq!(c.derivative(t, m + 1)?, DVec4::ZERO);
            prop_assert_eq!(c.derivative(t, 1000)?, DVec4::ZERO);
            let value = c.eval_homogeneous(t)?;
            prop_assert!(
                (value - d[0]).length() <= TOL_EVAL * scale,
                "C({t}): {value} vs {}",
                d[0]
            );
            for j in 1..=m {
                let beta = (2.0 * m as f64 / l).powi(j as i32) * scale;
                // The actual step tp − tm (exact here) rather than 2h.
                let fd = (plus[j - 1] - minus[j - 1]) / (tp - tm);
                let err = (fd - d[j]).length();
                prop_assert!(
                    err <= 1e-8 * beta,
                    "t = {t}, order {j}: derivative {} vs difference {fd} (error {err:e}, β = {beta:e})",
                    d[j]
                );
                // `derivative` agrees with `derivatives_into`.
                let single = c.derivative(t, j)?;
                prop_assert!(
                    (single - d[j]).length() <= 1e-14 * beta,
                    "derivative({t}, {j})"
                );
            }
        }
    }
    Ok(())
}

/// The de Casteljau / de Boor levels at t: level r has m − r + 1 vectors;
/// level m is C(t); the two vectors P₀, P₁ of level m − 1 span the tangent
/// (points) / generator (planes), precisely C′(t) = m/L·(P₁ − P₀) on a span
/// of length L (blossom b(tᵐ⁻¹, ·) is affine between the span's ends); the
/// three vectors of level m − 2 lie in the span of C, C′, C″ (osculating
/// plane / point of regression), tested as incidence with the wedge
/// C∧C′∧C″ computed independently.
fn check_levels<C: RationalCurve>(c: &C) -> Result<(), TestCaseError> {
    let m = c.degree();
    let scale = c.scale();
    for (a, b) in spans(c) {
        let l = b - a;
        for s in [0.013, 0.3, 0.5, 0.77, 0.987] {
            let t = a + s * l;
            let mut d = [DVec4::ZERO; 3];
            c.derivatives_into(t, &mut d)?;
            for r in 0..=m {
                prop_assert_eq!(c.level(t, r)?.as_slice().len(), m - r + 1);
            }
            prop_assert!(c.level(t, m + 1).is_err());
            let top = c.level(t, m)?.as_slice()[0];
            prop_assert!(
                (top - d[0]).length() <= TOL_EVAL * scale,
                "level m {top} vs C {}",
                d[0]
            );

            let [p0, p1] = c.penultimate(t)?;
            let tangent = (m as f64 / l) * (p1 - p0);
            let beta = 2.0 * m as f64 / l * scale;
            prop_assert!(
                (tangent - d[1]).length() <= 1e-12 * beta,
                "t = {t}: m/L·(P₁ − P₀) = {tangent} vs C′ = {}",
                d[1]
            );
            let value = ((b - t) * p0 + (t - a) * p1) / l;
            prop_assert!(
                (value - d[0]).length() <= 1e-12 * scale,
                "C from the penultimate step"
            );

            if m >= 2 {
                let q = c.antepenultimate(t)?;
                let w = wedge4(unit(d[0]), unit(d[1]), unit(d[2]));
                // Skip where C, C′, C″ are nearly dependent (inflection or
                // cone-like point): the span, hence the test, is ill-defined.
                if w.length() < 1e-3 {
                    continue;
                }
                let w = unit(w);
                for v in q {
                    prop_assert!(
                        w.dot(v).abs() <= 1e-10 * scale,
                        "t = {t}: level m−2 vector {v} off span(C, C′, C″) ({:e})",
                        w.dot(v)
                    );
                }
            } else {
                prop_assert!(c.antepenultimate(t).is_err());
            }
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(config(CASES))]

    #[test]
    fn derivatives_bezier_points(c in bezier::<Point>()) {
        check_derivatives(&c)?;
    }

    #[test]
    fn derivatives_bezier_planes(c in bezier::<Plane>()) {
        check_derivatives(&c)?;
    }

    #[test]
    fn derivatives_bspline_points(c in bspline::<Point>()) {
        check_derivatives(&c)?;
    }

    #[test]
    fn derivatives_bspline_planes(c in bspline::<Plane>()) {
        check_derivatives(&c)?;
    }

    #[test]
    fn levels_bezier_points(c in bezier::<Point>()) {
        check_levels(&c)?;
    }

    #[test]
    fn levels_bezier_planes(c in bezier::<Plane>()) {
        check_levels(&c)?;
    }

    #[test]
    fn levels_bspline_points(c in bspline::<Point>()) {
        check_levels(&c)?;
    }

    #[test]
    fn levels_bspline_planes(c in bspline::<Plane>()) {
        check_levels(&c)?;
    }
}

// ---------------------------------------------------------------------------
// Negative control: the derivative check can fail
// ---------------------------------------------------------------------------

/// A Bézier curve whose second derivative is off by a relative 1e-6: the
/// finite-difference check of the derivatives must catch it.
#[test]
fn derivative_check_detects_a_wrong_derivative() {
    assert!(check_derivatives(&sample_bezier::<Point>()).is_ok());
    assert!(is_failure(check_derivatives(&SkewedDerivative(
        sample_bezier(),
        2
    ))));
}
