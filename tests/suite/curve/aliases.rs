//! The kind-specific names of the generic tangent and osculant are the
//! same code: on random curves of points, `tangent_line` and
//! `osculating_plane` return exactly what `RationalCurve::tangent` and
//! `RationalCurve::osculant` return; on random curves of planes,
//! `generator`, `regression_point` and `tangent_plane` exactly what
//! `tangent`, `osculant` and `eval` return — values and errors alike
//! (degree 1 has no osculant; a singular point no tangent).

use developable::prelude::*;
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;

use crate::support::*;

/// Parameters: every span's ends and interior points ([`params`]), and
/// the domain's ends.
fn samples<C: RationalCurve>(c: &C) -> Vec<f64> {
    let mut ts = params(c);
    let (a, b) = c.domain();
    ts.extend([a, b]);
    ts
}

fn check_point_names<C: RationalCurve<Element = Point>>(c: &C) -> Result<(), TestCaseError> {
    for t in samples(c) {
        prop_assert_eq!(c.tangent_line(t), c.tangent(t), "tangent_line({})", t);
        prop_assert_eq!(
            c.osculating_plane(t),
            c.osculant(t),
            "osculating_plane({})",
            t
        );
    }
    Ok(())
}

fn check_plane_names<C: PlaneCurve>(c: &C) -> Result<(), TestCaseError> {
    for t in samples(c) {
        prop_assert_eq!(c.generator(t), c.tangent(t), "generator({})", t);
        prop_assert_eq!(
            c.regression_point(t),
            c.osculant(t),
            "regression_point({})",
            t
        );
        prop_assert_eq!(c.tangent_plane(t), c.eval(t), "tangent_plane({})", t);
    }
    Ok(())
}

proptest! {
    #![proptest_config(config(CASES))]

    #[test]
    fn point_curve_names_are_the_generic_tangent_and_osculant(
        c in bezier::<Point>(),
        d in bspline::<Point>(),
    ) {
        check_point_names(&c)?;
        check_point_names(&d)?;
    }

    #[test]
    fn plane_curve_names_are_the_generic_tangent_and_osculant(
        c in bezier::<Plane>(),
        d in bspline::<Plane>(),
    ) {
        check_plane_names(&c)?;
        check_plane_names(&d)?;
    }
}
