//! G² continuations (points and planes) and the contact order beyond G²:
//! every G² continuation joins with contact of order exactly 2 for generic
//! further control elements, split curves have contact of every order, and
//! the osculants (lines of regression) of split developables agree.

use developable::prelude::*;
use developable::{G2Continuation, contact_order, osculant_contact, projective_distance};
use glam::DVec4;
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;

use crate::support::*;

fn check_join<E: Element>(
    c: &RationalBezier<E>,
    degree: usize,
    join: G2Continuation,
    tail: &[DVec4],
) -> Result<(), TestCaseError> {
    prop_assume!(c.degree() >= 2);
    let v = c.control_vectors();
    let m = v.len();
    // Well-conditioned ends only (see the osculating-conic properties).
    prop_assume!(projective_distance(v[m - 1], v[m - 2]) >= 1e-2);
    prop_assume!(wedge4(unit(v[m - 1]), unit(v[m - 2]), unit(v[m - 3])).length() >= 1e-2);
    let Ok([c0, c1, c2]) = c.g2_continuation(degree, join) else {
        return Ok(());
    };
    let mut control = vec![c0.vector(), c1.vector(), c2.vector()];
    control.extend_from_slice(&tail[..degree - 2]);
    let d = RationalBezier::<E>::new(control)?;
    prop_assume!(wedge4(unit(c0.vector()), unit(c1.vector()), unit(c2.vector())).length() >= 1e-2);
    prop_assert_eq!(geometric_continuity(c, &d), Continuity::G2, "{:?}", join);
    prop_assert_eq!(contact_order(c, &d, 2), Some(2));
    Ok(())
}

proptest! {
    #![proptest_config(config(CASES))]

    #[test]
    fn g2_continuations_of_point_curves(c in bezier::<Point>(), degree in 2usize..5,
        ratio in 0.2f64..3.0, shift in -1.0f64..1.0, weight in -0.5f64..0.5,
        tail in proptest::collection::vec(weighted_point(), 3)) {
        check_join(&c, degree, G2Continuation { ratio, shift, weight }, &tail)?;
    }

    #[test]
    fn g2_continuations_of_developables(c in bezier::<Plane>(), degree in 2usize..5,
        ratio in 0.2f64..3.0, shift in -1.0f64..1.0, weight in -0.5f64..0.5,
        tail in proptest::collection::vec(plane_vector(), 3)) {
        check_join(&c, degree, G2Continuation { ratio, shift, weight }, &tail)?;
    }

    #[test]
    fn split_curves_have_contact_of_every_order(c in bezier::<Point>(), t in 0.2f64..0.8) {
        prop_assume!(c.degree() >= 2);
        let (a, b) = c.split(t)?;
        let d = a.control_vectors();
        let n = d.len();
        prop_assume!(projective_distance(d[n - 1], d[n - 2]) >= 1e-2);
        prop_assert_eq!(contact_order(&a, &b, 4), Some(4));
    }
}

#[test]
fn a_wrong_third_vector_is_only_g1() {
    // Negative control: the coefficient of R off by 10 %.
    let c = sample_bezier::<Point>();
    let [c0, c1, c2] = c.g2_continuation(3, G2Continuation::new(1.0)).unwrap();
    let v = c.control_vectors();
    let r = v[v.len() - 3];
    let wrong = c2.vector() + 0.1 * r;
    let d = BezierCurve::new(vec![c0.vector(), c1.vector(), wrong, DVec4::W]).unwrap();
    assert_eq!(geometric_continuity(&c, &d), Continuity::G1);
    assert_eq!(contact_order(&c, &d, 4), Some(1));
}

#[test]
fn split_developables_have_osculating_lines_of_regression() {
    let u = general_cubic();
    let (a, b) = u.split(0.45).unwrap();
    assert!(osculant_contact(&a, &b, 3).is_second_order());
}
