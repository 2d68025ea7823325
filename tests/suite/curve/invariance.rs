//! Projective invariance of curves of points and of planes: map then
//! evaluate = evaluate then map, sign changes against a dual element are
//! invariant, and tangent lines and generators map to those of the image.

use developable::{
    Element, Plane, PlaneCurve, Point, PointCurve, Projectivity, RationalCurve, projective_distance,
};
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;

use crate::support::*;

/// Map then evaluate = evaluate then map: `image = c.transformed(map)`
/// evaluated at t is the image `map.apply(c.eval(t))` (points M·X, planes
/// M⁻ᵀ·V). Both are M·C(t) up to rounding; the error is a few ε times
/// ‖M‖·scale (the mapped control vectors and the mapped value each carry
/// one matrix product, evaluation adds m·ε), so 1e-12·‖M‖·scale ≈ 5000·ε
/// is safe. Also the sign-change counts for a dual element H and its image
/// agree (the values H·Dᵢ are invariant: (M⁻ᵀH)·(MDᵢ) = H·Dᵢ).
fn check_invariance<C: RationalCurve>(
    c: &C,
    image: &C,
    map: &Projectivity,
    h: <C::Element as Element>::Dual,
) -> Result<(), TestCaseError> {
    let norm = action_norm::<C::Element>(map);
    let tol = 1e-12 * norm * c.scale();
    for t in params(c) {
        let Ok(x) = c.eval(t) else {
            continue; // a base point has no element to map
        };
        let mapped = map.apply(x).vector();
        let direct = image.eval_homogeneous(t)?;
        prop_assert!(
            projective_gap(direct, mapped) <= tol,
            "t = {t}: transformed curve {direct} vs mapped value {mapped}"
        );
    }
    // Sign changes: skip H nearly incident with a control element, where a
    // rounding of |H·Dᵢ| across the skip threshold could change the count.
    let hv = h.vector();
    let robust = c
        .control_vectors()
        .iter()
        .all(|d| hv.dot(*d).abs() >= 1e-6 * hv.length() * d.length());
    if robust {
        prop_assert_eq!(c.sign_changes(h), image.sign_changes(map.apply(h)));
    }
    Ok(())
}

proptest! {
    #![proptest_config(config(CASES))]

    #[test]
    fn projective_invariance_bezier_points(c in bezier::<Point>(), map in projectivity(), h in arb_plane()) {
        check_invariance(&c, &c.transformed(&map)?, &map, h)?;
    }

    #[test]
    fn projective_invariance_bezier_planes(c in bezier::<Plane>(), map in projectivity(), h in arb_point()) {
        check_invariance(&c, &c.transformed(&map)?, &map, h)?;
    }

    #[test]
    fn projective_invariance_bspline_points(c in bspline::<Point>(), map in projectivity(), h in arb_plane()) {
        check_invariance(&c, &c.transformed(&map)?, &map, h)?;
    }

    #[test]
    fn projective_invariance_bspline_planes(c in bspline::<Plane>(), map in projectivity(), h in arb_point()) {
        check_invariance(&c, &c.transformed(&map)?, &map, h)?;
    }

    /// Lines built from the curves are mapped too: the tangent line of the
    /// image point curve is the image of the tangent line, and the
    /// generator of the image developable is the image of the generator.
    #[test]
    fn projective_invariance_of_tangents_and_generators(
        c in bspline::<Point>(),
        u in bspline::<Plane>(),
        map in projectivity(),
        s in 0.0f64..=1.0,
    ) {
        for (a, b, what) in [(c.domain().0, c.domain().1, "tangent"), (u.domain().0, u.domain().1, "generator")] {
            let t = a + s * (b - a);
            let (line, image_line, pen) = if what == "tangent" {
                (c.tangent_line(t), c.transformed(&map)?.tangent_line(t), c.penultimate(t)?)
            } else {
                (u.generator(t), u.transformed(&map)?.generator(t), u.penultimate(t)?)
            };
            // Skip nearly coincident penultimate elements: the line through
            // them is ill-conditioned (error ∝ ε/sin), and Line::coincides
            // has a fixed 1e-9 tolerance.
            prop_assume!(projective_distance(pen[0], pen[1]) >= 1e-2);
            let (line, image_line) = (line?, image_line?);
            let mapped = line.transformed(&map);
            prop_assert!(
                mapped.is_some_and(|l| l.coincides(image_line)),
                "{what} at {t}: {:?} vs {:?}", mapped, image_line
            );
        }
    }
}
