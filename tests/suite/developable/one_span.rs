//! A dual Bézier curve is the one-span dual B-spline over [0^{m+1},
//! 1^{m+1}]: on random dual Bézier curves u of degree 2–5, the B-spline
//! `DualBSpline::from_bezier(&u)` has the same sections, line of
//! regression, cuspidal intervals and tensor-product conversion — the same
//! control vectors bit for bit (one code path serves both forms, span by
//! span, and a span of length 1 divides by 1), or the same error.

use developable::prelude::*;
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;

use super::DEVELOPABLE_CASES;
use crate::support::*;

/// Both results are the same curve (equal control vectors, the B-spline
/// over the Bézier knot vector of its degree) or the same error.
fn same_curve<P: Element>(
    bezier: Result<RationalBezier<P>, Error>,
    bspline: Result<RationalBSpline<P>, Error>,
    what: &str,
) -> Result<(), TestCaseError> {
    match (bezier, bspline) {
        (Ok(x), Ok(y)) => {
            prop_assert_eq!(
                y.knots(),
                &KnotVector::bezier(x.degree()).unwrap(),
                "{}: knots",
                what
            );
            prop_assert_eq!(x.control_vectors(), y.control_vectors(), "{}", what);
        }
        (Err(x), Err(y)) => prop_assert_eq!(x, y, "{}: errors", what),
        (x, y) => {
            return Err(fail(format!("{what}: Bézier {x:?} but B-spline {y:?}")));
        }
    }
    Ok(())
}

fn check_one_span(
    u: &DualBezier,
    gamma: Plane,
    others: (Plane, Plane),
    seeds: &ReferenceSeeds,
) -> Result<(), TestCaseError> {
    let b = DualBSpline::from_bezier(u);
    prop_assert_eq!(b.knot_vector(), KnotVector::bezier(u.degree()).unwrap());
    prop_assert_eq!(b.control_vectors(), u.control_vectors());
    prop_assert_eq!(b.domain(), (0.0, 1.0));
    same_curve(u.section(gamma), b.section(gamma), "section")?;
    same_curve(
        u.line_of_regression(),
        b.line_of_regression(),
        "line of regression",
    )?;
    // Reference planes across the generators (a finite patch) when there
    // are such planes, and two random planes (mostly refused: the same
    // error for both) in any case.
    let mut pairs = vec![others];
    pairs.extend(reference_planes(u, seeds));
    let folded = Conversion {
        allow_cuspidal_edge: true,
        ..Conversion::default()
    };
    for (alpha, beta) in pairs {
        prop_assert_eq!(
            u.to_tensor_product(alpha, beta),
            b.to_tensor_product(alpha, beta),
            "to_tensor_product"
        );
        prop_assert_eq!(
            u.to_tensor_product_with(alpha, beta, &folded),
            b.to_tensor_product_with(alpha, beta, &folded),
            "to_tensor_product_with(allow_cuspidal_edge)"
        );
        prop_assert_eq!(
            u.cuspidal_intervals(alpha, beta),
            b.cuspidal_intervals(alpha, beta),
            "cuspidal_intervals"
        );
    }
    Ok(())
}

proptest! {
    #![proptest_config(config(DEVELOPABLE_CASES))]

    #[test]
    fn bezier_is_the_one_span_bspline(
        u in dual_bezier(2..=5, true),
        gamma in plane_vector(),
        alpha in plane_vector(),
        beta in plane_vector(),
        seeds in reference_seeds(),
    ) {
        check_one_span(&u.curve, plane(gamma), (plane(alpha), plane(beta)), &seeds)?;
    }
}
