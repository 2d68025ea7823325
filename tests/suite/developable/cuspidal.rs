//! `cuspidal_intervals` against an independent oracle, on random dual
//! Bézier and dual B-spline developables of degree 2–5 between random
//! reference planes across their generators:
//!
//! * the oracle: at sample parameters t, the Cartesian point of regression
//!   R̂ = `regression_point(t)` is written as R̂ = (1 − u)·Â + u·B̂ on the
//!   generator g = `generator(t)`, with Â = g ∩ α, B̂ = g ∩ β
//!   (`Line::meet`); R lies inside the patch exactly when 0 < u < 1, which
//!   must be exactly when t lies in a returned interval;
//! * the intervals are sorted, disjoint and inside the domain, and do not
//!   change when α and β are swapped or α is rescaled by −2 (the same
//!   pair of planes);
//! * `to_tensor_product` refuses the patch with `Error::CuspidalEdge`
//!   naming the first interval exactly when there is one (and converts it
//!   otherwise), and `allow_cuspidal_edge` converts it.
//!
//! Negative controls on the tangent surface of the twisted cubic show that
//! the oracle check fails for wrong intervals.

use developable::prelude::*;
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;

use super::{DEVELOPABLE_CASES, enough};
use crate::support::*;

/// Sample positions per span of the oracle (relative, strictly inside the
/// span: at a knot of multiplicity m − 1 the point of regression jumps, and
/// which side `regression_point` takes there is a convention).
fn oracle_positions() -> Vec<f64> {
    const PER_SPAN: usize = 40;
    (0..PER_SPAN)
        .map(|k| (k as f64 + 0.5) / PER_SPAN as f64)
        .collect()
}

/// Half-width of the window around each interval end, relative to the
/// length of the domain, in which samples are not compared. An end is a
/// root of one factor of the inside test, located by the Bernstein root
/// finder to a few ulps (to about √ε ≈ 1e-8 of the span for a double
/// root, where the test does not change sign and no end is reported): at a
/// sample closer to an end than that, the library's membership and the
/// oracle's may legitimately differ. 1e-7 is ten times the √ε accuracy.
/// (Measured: 2 × 50 000 cases agree even with this margin and
/// [`U_MARGIN`] both at 1e-13, so the margins hide nothing of size.)
const END_MARGIN: f64 = 1e-7;

/// Samples with u within this of 0 or 1 are not compared. There R lies on
/// α or β up to rounding: the oracle's u is a ratio of Cartesian
/// differences of points computed with relative errors of ~1e-13 (meets of
/// a line and a plane, wedges of three planes, on models of size ~1), and
/// the library's sign of α·R or β·R counts as zero below 1e-12 of its
/// scale. Away from an interval end (see [`END_MARGIN`]) |u| is this small
/// only where R touches α or β without crossing (an even root).
const U_MARGIN: f64 = 1e-9;

/// Samples where the generator meets α and β at nearly the same point are
/// not compared: there the generator passes close to the line α ∩ β, the
/// segment AB degenerates and u is the quotient of two tiny numbers (the
/// test's factors α·B and β·A vanish together). Relative to the size of
/// the points.
const SEGMENT_MARGIN: f64 = 1e-6;

/// The oracle's parameter u of R̂ = (1 − u)·Â + u·B̂ at t (the projection of
/// R̂ on the line ÂB̂), `None` where R is undefined or at infinity, the
/// generator undefined, or the segment degenerate (see [`SEGMENT_MARGIN`]).
fn oracle_u<C: PlaneCurve>(c: &C, alpha: Plane, beta: Plane, t: f64) -> Option<f64> {
    let r = c.regression_point(t).ok()?.to_cartesian()?;
    let g = c.generator(t).ok()?;
    let a = g.meet(alpha)?.to_cartesian()?;
    let b = g.meet(beta)?.to_cartesian()?;
    let d = b - a;
    if !(d.length() > SEGMENT_MARGIN * a.length().max(b.length()).max(1.0)) {
        return None;
    }
    let u = (r - a).dot(d) / d.length_squared();
    u.is_finite().then_some(u)
}

/// Whether t lies in one of the closed intervals.
fn member(intervals: &[(f64, f64)], t: f64) -> bool {
    intervals.iter().any(|&(t0, t1)| t0 <= t && t <= t1)
}

/// How many samples the oracle compared, and how many of them it found
/// inside the patch.
#[derive(Clone, Copy, Debug, Default)]
struct Compared {
    total: usize,
    checked: usize,
    inside: usize,
}

/// The intervals are sorted, disjoint, non-empty and inside the domain,
/// and agree with the oracle at every sample away from their ends and from
/// u = 0, 1.
fn check_against_oracle<C: PlaneCurve>(
    c: &C,
    alpha: Plane,
    beta: Plane,
    intervals: &[(f64, f64)],
) -> Result<Compared, TestCaseError> {
    let (a, b) = c.domain();
    for (k, &(t0, t1)) in intervals.iter().enumerate() {
        prop_assert!(
            a <= t0 && t0 < t1 && t1 <= b,
            "interval {k} = [{t0}, {t1}] not a non-empty part of the domain [{a}, {b}]: {intervals:?}"
        );
        if k > 0 {
            let prev = intervals[k - 1].1;
            prop_assert!(
                prev < t0,
                "intervals {} and {k} not sorted and disjoint: {intervals:?}",
                k - 1
            );
        }
    }
    let margin = END_MARGIN * (b - a);
    let near_end = |t: f64| {
        intervals
            .iter()
            .any(|&(t0, t1)| (t - t0).abs() <= margin || (t - t1).abs() <= margin)
    };
    let ts = interior_params(c, &oracle_positions());
    let mut out = Compared {
        total: ts.len(),
        ..Compared::default()
    };
    for &t in &ts {
        if near_end(t) {
            continue;
        }
        let Some(u) = oracle_u(c, alpha, beta, t) else {
            continue;
        };
        if u.abs() <= U_MARGIN || (u - 1.0).abs() <= U_MARGIN {
            continue;
        }
        out.checked += 1;
        let inside = u > 0.0 && u < 1.0;
        out.inside += usize::from(inside);
        prop_assert_eq!(
            inside,
            member(intervals, t),
            "t = {}: the point of regression is at u = {} of the segment between α and β, \
             but the intervals are {:?} (α = {:?}, β = {:?})",
            t,
            u,
            intervals,
            alpha,
            beta
        );
    }
    Ok(out)
}

/// The conversion agrees with the intervals: `Error::CuspidalEdge` with
/// the first one (also for another row ratio) when there is one, the
/// folded surface when asked for; otherwise the default conversion is the
/// folded one.
fn check_conversion<C: PlaneCurve>(
    c: &C,
    alpha: Plane,
    beta: Plane,
    intervals: &[(f64, f64)],
) -> Result<(), TestCaseError> {
    let folded = Conversion {
        allow_cuspidal_edge: true,
        ..Conversion::default()
    };
    // `cuspidal_intervals` succeeded, so every input check of the
    // conversion passed: the folded conversion must succeed.
    let surface = c
        .to_tensor_product_with(alpha, beta, &folded)
        .map_err(|e| fail(format!("allow_cuspidal_edge conversion failed: {e}")))?;
    let strict = c.to_tensor_product(alpha, beta);
    let ratio = Conversion {
        ratio: 3.0,
        ..Conversion::default()
    };
    let strict_ratio = c.to_tensor_product_with(alpha, beta, &ratio);
    match intervals.first() {
        Some(&(start, end)) => {
            let expected = Error::CuspidalEdge { start, end };
            prop_assert_eq!(strict, Err(expected.clone()));
            prop_assert_eq!(strict_ratio.map(|_| ()), Err(expected));
        }
        None => {
            prop_assert_eq!(strict, Ok(surface));
            prop_assert!(strict_ratio.is_ok(), "ratio 3 refused: {:?}", strict_ratio);
        }
    }
    Ok(())
}

/// The whole property on one developable and one pair of seeds.
fn check_cuspidal<D: Developable>(c: &D, seeds: &ReferenceSeeds) -> Result<(), TestCaseError> {
    let planes = reference_planes(c, seeds);
    // As in `conversion`: without a common transversal direction of the
    // generators no pair of planes bounds a finite patch.
    prop_assume!(planes.is_some(), "no plane across all generators");
    let (alpha, beta) = planes.unwrap();
    let intervals = match c.cuspidal_intervals(alpha, beta) {
        Ok(i) => i,
        // A section through infinity or a generator between the sampled
        // ones: rightly refused (tested in `robustness`).
        Err(e) if is_reference_rejection(&e) => {
            return Err(TestCaseError::reject(format!(
                "reference planes rejected: {e:?}"
            )));
        }
        Err(e) => return Err(fail(format!("cuspidal_intervals failed: {e}"))),
    };
    let compared = check_against_oracle(c, alpha, beta, &intervals)?;
    enough(compared.checked, compared.total, "oracle samples")?;
    // The same pair of planes given otherwise: swapped, and α as −2·α (a
    // power of two: every intermediate value scales exactly).
    let swapped = c.cuspidal_intervals(beta, alpha).map_err(fail)?;
    prop_assert_eq!(&swapped, &intervals, "α and β swapped");
    let scaled = plane(-2.0 * alpha.homogeneous());
    let rescaled = c.cuspidal_intervals(scaled, beta).map_err(fail)?;
    prop_assert_eq!(&rescaled, &intervals, "α rescaled by −2");
    check_conversion(c, alpha, beta, &intervals)
}

proptest! {
    #![proptest_config(config_with_rejects(DEVELOPABLE_CASES))]

    #[test]
    fn bezier_cuspidal_intervals_match_the_oracle(
        c in dual_bezier(2..=5, true),
        seeds in reference_seeds(),
    ) {
        check_cuspidal(&c.curve, &seeds)?;
    }

    #[test]
    fn bspline_cuspidal_intervals_match_the_oracle(
        c in dual_bspline(2..=5, true, below_degree),
        seeds in reference_seeds(),
    ) {
        check_cuspidal(&c.curve, &seeds)?;
    }
}

// ---------------------------------------------------------------------------
// Negative controls: the oracle check fails for wrong intervals
// ---------------------------------------------------------------------------

/// The plane x = c.
fn x_plane(c: f64) -> Plane {
    pl(1.0, 0.0, 0.0, -c)
}

#[test]
fn the_oracle_rejects_wrong_intervals() {
    // The tangent surface of the twisted cubic (t, t², t³): R(t) = c(t) at
    // x = t, the generator c + s·c′ meets x = k at s = k − t, so with
    // α: x = k₀, β: x = k₁ the oracle's u is (t − k₀)/(k₁ − k₀).
    let u: DualBezier = osculating_planes();
    let is_failure = |r: Result<Compared, TestCaseError>| matches!(r, Err(TestCaseError::Fail(_)));
    // x = −1 … 2: inside for every t.
    let (a, b) = (x_plane(-1.0), x_plane(2.0));
    let truth = u.cuspidal_intervals(a, b).unwrap();
    assert_eq!(truth, [(0.0, 1.0)]);
    let c = check_against_oracle(&u, a, b, &truth).unwrap();
    assert_eq!((c.checked, c.inside), (c.total, c.total));
    assert!(is_failure(check_against_oracle(&u, a, b, &[])));
    assert!(is_failure(check_against_oracle(&u, a, b, &[(0.0, 0.5)])));
    // x = 0.5 … 2: inside for t > 0.5 only.
    let (a, b) = (x_plane(0.5), x_plane(2.0));
    let truth = u.cuspidal_intervals(a, b).unwrap();
    let c = check_against_oracle(&u, a, b, &truth).unwrap();
    assert!(c.inside > 0 && c.inside < c.checked, "{c:?}");
    assert!(is_failure(check_against_oracle(&u, a, b, &[(0.0, 1.0)])));
    assert!(is_failure(check_against_oracle(&u, a, b, &[(0.5, 0.9)])));
    // Malformed lists fail the structural checks.
    let (a, b) = (x_plane(-1.0), x_plane(2.0));
    for bad in [
        vec![(0.5, 1.0), (0.0, 0.5)],
        vec![(0.0, 0.6), (0.4, 1.0)],
        vec![(-0.5, 1.0)],
        vec![(0.0, 1.5)],
        vec![(0.3, 0.3)],
    ] {
        assert!(
            is_failure(check_against_oracle(&u, a, b, &bad)),
            "{bad:?} accepted"
        );
    }
    // x = 1.2 … 2: never inside; a cone with its vertex outside the strip.
    let (a, b) = (x_plane(1.2), x_plane(2.0));
    assert!(u.cuspidal_intervals(a, b).unwrap().is_empty());
    let c = check_against_oracle(&u, a, b, &[]).unwrap();
    assert_eq!((c.checked, c.inside), (c.total, 0));
    assert!(is_failure(check_against_oracle(&u, a, b, &[(0.0, 1.0)])));
}
