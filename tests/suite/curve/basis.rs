//! Evaluation against the explicit bases: de Casteljau equals the
//! Bernstein sum, de Boor equals the Cox–de Boor basis sum, partition of
//! unity, non-negativity and local support of the bases.

use developable::{
    Element, KnotVector, MAX_DEGREE, Plane, Point, RationalBSpline, RationalBezier, RationalCurve,
    bernstein,
};
use glam::DVec4;
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;

use super::TOL_EVAL;
use crate::support::*;

fn check_bernstein_sum<E: Element>(c: &RationalBezier<E>, extra: f64) -> Result<(), TestCaseError> {
    let m = c.degree();
    let b = c.control_vectors();
    let tol = TOL_EVAL * c.scale();
    let mut ts = params(c);
    ts.push(extra);
    for t in ts {
        let direct = (0..=m).fold(DVec4::ZERO, |acc, i| {
            acc + bernstein(m, i, t).unwrap() * b[i]
        });
        let v = c.eval_homogeneous(t)?;
        prop_assert!(
            (v - direct).length() <= tol,
            "t = {t}: de Casteljau {v} vs Bernstein sum {direct}"
        );
        let d0 = c.derivative(t, 0)?;
        prop_assert!((d0 - direct).length() <= tol, "t = {t}: derivative 0 {d0}");
    }
    Ok(())
}

fn check_basis_sum<E: Element>(c: &RationalBSpline<E>, extra: f64) -> Result<(), TestCaseError> {
    let kv = c.knots();
    let m = kv.degree();
    let u = kv.knots();
    let count = kv.control_count();
    let d = c.control_vectors();
    let tol = TOL_EVAL * c.scale();
    let (a, b) = c.domain();
    let mut ts = params(c);
    ts.push(a + extra * (b - a));
    for t in ts {
        // The span: u_k ≤ t < u_{k+1}, or the last span at the end of the domain.
        let mut local = [0.0; MAX_TEST_DEGREE + 1];
        let k = kv.basis(t, &mut local)?;
        prop_assert_eq!(k, kv.span(t)?);
        prop_assert!(k >= m && k < count, "span {k} outside [m, n]");
        prop_assert!(
            u[k] <= t && (t < u[k + 1] || (k == count - 1 && t == u[k + 1])),
            "t = {t} not in span {k} = [{}, {})",
            u[k],
            u[k + 1]
        );
        // Cox–de Boor, one function at a time.
        let mut sum = DVec4::ZERO;
        let mut total = 0.0;
        for (i, &di) in d.iter().enumerate().take(count) {
            let n = kv.basis_function(i, t)?;
            prop_assert!(n >= 0.0, "N_{i}({t}) = {n} < 0");
            if i + m < k || i > k {
                prop_assert_eq!(n, 0.0, "N_{}({}) outside its support", i, t);
            } else {
                let j = i + m - k;
                prop_assert!(
                    (n - local[j]).abs() <= 1e-14,
                    "N_{i}({t}): basis_function {n} vs basis {}",
                    local[j]
                );
            }
            sum += n * di;
            total += n;
        }
        // Partition of unity: m + 1 values, each with error ≤ a few m·ε.
        prop_assert!((total - 1.0).abs() <= 1e-14, "Σ N_i({t}) = {total}");
        let local_total: f64 = local[..=m].iter().sum();
        prop_assert!(
            (local_total - 1.0).abs() <= 1e-14,
            "Σ basis({t}) = {local_total}"
        );
        let local_sum = (0..=m).fold(DVec4::ZERO, |acc, j| acc + local[j] * d[k - m + j]);
        let v = c.eval_homogeneous(t)?;
        prop_assert!(
            (v - sum).length() <= tol,
            "t = {t}: de Boor {v} vs Σ N_i D_i {sum}"
        );
        prop_assert!(
            (v - local_sum).length() <= tol,
            "t = {t}: de Boor {v} vs basis sum"
        );
    }
    Ok(())
}

proptest! {
    #![proptest_config(config(CASES))]

    #[test]
    fn de_casteljau_is_the_bernstein_sum_points(c in bezier::<Point>(), t in 0.0f64..=1.0) {
        check_bernstein_sum(&c, t)?;
    }

    #[test]
    fn de_casteljau_is_the_bernstein_sum_planes(c in bezier::<Plane>(), t in 0.0f64..=1.0) {
        check_bernstein_sum(&c, t)?;
    }

    #[test]
    fn de_boor_is_the_basis_sum_points(c in bspline::<Point>(), s in 0.0f64..=1.0) {
        check_basis_sum(&c, s)?;
    }

    #[test]
    fn de_boor_is_the_basis_sum_planes(c in bspline::<Plane>(), s in 0.0f64..=1.0) {
        check_basis_sum(&c, s)?;
    }

    /// Bernstein polynomials of every supported degree: non-negative on
    /// [0, 1], a partition of unity (≤ 33 terms with relative error
    /// ≤ ~m·ε each: 1e-13), symmetric Bᵢᵐ(t) = B_{m−i}ᵐ(1 − t), and equal to
    /// the B-splines over the Bézier knot vector (two independent codes).
    #[test]
    fn bernstein_basis(m in 1..=MAX_DEGREE, t in 0.0f64..=1.0) {
        let mut sum = 0.0;
        let kv = KnotVector::bezier(m)?;
        for i in 0..=m {
            let b = bernstein(m, i, t).unwrap();
            prop_assert!(b >= 0.0);
            sum += b;
            let mirrored = bernstein(m, m - i, 1.0 - t).unwrap();
            prop_assert!((b - mirrored).abs() <= 1e-13, "B_{i}^{m}({t}) = {b} vs {mirrored}");
            let n = kv.basis_function(i, t)?;
            prop_assert!((b - n).abs() <= 1e-13, "B_{i}^{m}({t}) = {b} vs N = {n}");
        }
        prop_assert!((sum - 1.0).abs() <= 1e-13, "Σ B = {sum}");
        prop_assert_eq!(bernstein(m, m + 1, t).unwrap(), 0.0);
    }

    /// Partition of unity and non-negativity of the B-spline basis for
    /// degrees up to 8 (beyond the curve tests), at random parameters.
    #[test]
    fn basis_partition_of_unity(kv in (1usize..=8).prop_flat_map(knot_vector), s in 0.0f64..=1.0) {
        let (a, b) = kv.domain();
        let t = a + s * (b - a);
        let m = kv.degree();
        let mut n = [0.0; 9];
        kv.basis(t, &mut n)?;
        prop_assert!(n[..=m].iter().all(|&x| x >= 0.0), "{n:?}");
        let sum: f64 = n[..=m].iter().sum();
        prop_assert!((sum - 1.0).abs() <= 1e-13, "Σ = {sum}");
        let all: f64 = (0..kv.control_count()).map(|i| kv.basis_function(i, t).unwrap()).sum();
        prop_assert!((all - 1.0).abs() <= 1e-13, "Σ = {all}");
    }
}
