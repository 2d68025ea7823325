//! Frame elements and weights: the frames of a curve and `from_frames`
//! round trips, for curves of points and of planes.

use developable::{
    Element, Plane, Point, RationalBSpline, RationalBezier, RationalCurve, projective_distance,
};
use glam::DVec4;
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;

use crate::support::*;

/// Scale-free conditioning of the legs: consecutive control elements at a
/// projective distance (sine of their angle in ℝ⁴) ≥ 1/10. Near-coincident
/// elements make the leg line, and with it the frame normalization,
/// ill-conditioned (the 2×2 least-squares system has determinant ∝ sin²),
/// so skipping them is legitimate; the error case itself is in
/// `robustness`.
fn legs_well_conditioned(v: &[DVec4]) -> bool {
    v.windows(2).all(|w| projective_distance(w[0], w[1]) >= 0.1)
}

fn rescaled<E: Element>(elements: impl Iterator<Item = E>, factors: &[f64]) -> Vec<E> {
    elements
        .zip(factors.iter().cycle())
        .map(|(e, &f)| E::from_vector(f * e.vector()).expect("non-zero"))
        .collect()
}

/// Frame tolerance: the normalization solves 2×2 least-squares systems with
/// determinant ≥ sin²(angle) ≥ 1/100 on unit vectors, so each leg loses at
/// most ~100·ε; chained over ≤ 10 legs this is < 1e-12. 1e-10 is safe.
const TOL_FRAME: f64 = 1e-10;

/// Builds the curve from frames in both directions:
/// 1. `elements()` (rescaled arbitrarily) + `frame(i)` (rescaled) reproduce
///    the curve up to one factor, and its frames;
/// 2. given frames Fᵢ = αᵢDᵢ + βᵢDᵢ₊₁ with random α, β of either sign, the
///    built curve has `frame(i)` ≡ Fᵢ, and equals Σ Nᵢ cᵢDᵢ with
///    c₀ = 1, cᵢ₊₁ = cᵢ·βᵢ/αᵢ (the weights the frames prescribe).
fn check_frames<E: Element, C: RationalCurve<Element = E>>(
    c: &C,
    elements: Vec<E>,
    build: impl Fn(&[E], &[E]) -> Result<C, developable::Error>,
    rebuild: impl Fn(Vec<DVec4>) -> C,
    factors: &[f64],
    coeffs: &[(f64, f64)],
) -> Result<(), TestCaseError> {
    let v = c.control_vectors();
    prop_assume!(legs_well_conditioned(v));
    let n = v.len();
    let frames: Vec<E> = (0..n - 1)
        .map(|i| c.frame(i).ok_or_else(|| fail(format!("frame {i} missing"))))
        .collect::<Result<_, _>>()?;
    prop_assert!(c.frame(n - 1).is_none());
    for (i, f) in frames.iter().enumerate() {
        // Fᵢ = Dᵢ + Dᵢ₊₁; the projective distance itself rounds to a few ε.
        prop_assert!(projective_gap(f.vector(), v[i] + v[i + 1]) <= 1e-14 * c.scale());
    }

    // 1. weights → frames → weights.
    let given = rescaled(elements.iter().copied(), factors);
    let given_frames = rescaled(frames.iter().copied(), &factors[1..]);
    let back = build(&given, &given_frames)?;
    for (i, f) in frames.iter().enumerate() {
        let g = back.frame(i).ok_or_else(|| fail("frame missing"))?;
        prop_assert!(g.coincides_within(*f, TOL_FRAME), "leg {i}: {g:?} vs {f:?}");
    }
    assert_same_curve(
        c,
        &back,
        &params(c),
        |x| x,
        TOL_FRAME,
        "from_frames(elements, frames)",
    )?;

    // 2. frames → weights.
    let new_frames: Vec<E> = (0..n - 1)
        .map(|i| {
            let (alpha, beta) = coeffs[i % coeffs.len()];
            E::from_vector(alpha * v[i] + beta * v[i + 1]).expect("non-zero frame")
        })
        .collect();
    let built = build(&elements, &new_frames)?;
    for (i, f) in new_frames.iter().enumerate() {
        let g = built.frame(i).ok_or_else(|| fail("frame missing"))?;
        prop_assert!(
            g.coincides_within(*f, TOL_FRAME),
            "leg {i}: {g:?} vs given {f:?}"
        );
    }
    let mut weight = 1.0;
    let mut expected = vec![v[0]];
    for i in 0..n - 1 {
        let (alpha, beta) = coeffs[i % coeffs.len()];
        weight *= beta / alpha;
        expected.push(weight * v[i + 1]);
    }
    let expected = rebuild(expected);
    assert_same_curve(
        &expected,
        &built,
        &params(c),
        |x| x,
        TOL_FRAME,
        "from_frames(new frames)",
    )?;
    Ok(())
}

fn frame_coefficients() -> impl Strategy<Value = Vec<(f64, f64)>> {
    // |α|, |β| ∈ [0.2, 5]: the frame stays away from the leg's ends.
    let c = factor(0.2..5.0);
    prop::collection::vec((c.clone(), c), 1..8)
}

proptest! {
    #![proptest_config(config(CASES))]

    #[test]
    fn frames_round_trip_bezier_points(c in bezier::<Point>(), f in prop::collection::vec(factor(0.1..10.0), 2..8), k in frame_coefficients()) {
        check_frames(&c, c.elements().collect(), RationalBezier::from_frames,
            |v| RationalBezier::new(v).unwrap(), &f, &k)?;
    }

    #[test]
    fn frames_round_trip_bezier_planes(c in bezier::<Plane>(), f in prop::collection::vec(factor(0.1..10.0), 2..8), k in frame_coefficients()) {
        check_frames(&c, c.elements().collect(), RationalBezier::from_frames,
            |v| RationalBezier::new(v).unwrap(), &f, &k)?;
    }

    #[test]
    fn frames_round_trip_bspline_points(c in bspline::<Point>(), f in prop::collection::vec(factor(0.1..10.0), 2..8), k in frame_coefficients()) {
        let kv = c.knots().clone();
        check_frames(&c, c.elements().collect(), |e, f| RationalBSpline::from_frames(kv.clone(), e, f),
            |v| RationalBSpline::new(kv.clone(), v).unwrap(), &f, &k)?;
    }

    #[test]
    fn frames_round_trip_bspline_planes(c in bspline::<Plane>(), f in prop::collection::vec(factor(0.1..10.0), 2..8), k in frame_coefficients()) {
        let kv = c.knots().clone();
        check_frames(&c, c.elements().collect(), |e, f| RationalBSpline::from_frames(kv.clone(), e, f),
            |v| RationalBSpline::new(kv.clone(), v).unwrap(), &f, &k)?;
    }
}
