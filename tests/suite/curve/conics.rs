//! Osculating conics (points) and osculating quadratic cones (planes):
//! second-order contact at the level of homogeneous vectors, and the
//! Cartesian position, tangent and curvature for point curves.

use developable::{
    Element, Plane, PlaneCurve, Point, PointCurve, RationalBSpline, RationalBezier, RationalCurve,
    projective_distance,
};
use glam::{DVec3, DVec4};
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;

use super::{TOL_SAME, is_failure};
use crate::support::*;

/// Tolerance of the contact relations. The conic's vectors come from a
/// subdivision (blossoming inside the span: convex combinations) and the
/// derivatives from de Casteljau; the Gram–Schmidt below divides by
/// quantities ≥ 1e-3 of the norms (checked), and short pieces near the end
/// of a span cost at most another 1/(1 − s)² ≤ 1e2. The rounding error is
/// thus ≲ 1e5·ε ≈ 2e-11 relative; 1e-8 leaves a wide margin, while a wrong
/// factor 2(m−1)/m breaks the curvature relation by O(1).
const TOL_CONTACT: f64 = 1e-8;

/// Second-order contact of two curves at the level of homogeneous vectors,
/// the same statement for points and for planes (duality). With
/// U = (U₀, U₁, U₂) the curve's value and derivatives at t and K those of
/// the conic at its contact parameter, second-order contact means
/// g(t)·K(φ(t)) = U(t) + O(t³) for a scalar g and a reparameterization φ.
/// Comparing orders 0, 1, 2 with g₀ = g(0), p = φ′(0):
///
/// ```text
/// U₀ = g₀·K₀,   U₁ = g₁K₀ + g₀p·K₁,   U₂ = (…)K₀ + (…)K₁ + g₀p²·K₂
/// ```
///
/// so U₀ ∝ K₀, U₁ ∈ span(K₀, K₁), U₂ ∈ span(K₀, K₁, K₂) (same point,
/// tangent / generator, osculating plane / point of regression), and with
/// b = coefficient of K₁ in U₁, e = coefficient of K₂ in U₂: e·g₀ = b²
/// (the curvature condition, which no flag condition implies).
fn check_contact(u: [DVec4; 3], k: [DVec4; 3], what: &str) -> Result<(), TestCaseError> {
    // Gram–Schmidt: K₀ = r₀₀q₀, K₁ = r₀₁q₀ + r₁₁q₁, K₂ = r₀₂q₀ + r₁₂q₁ + r₂₂q₂.
    let r00 = k[0].length();
    let q0 = k[0] / r00;
    let w1 = k[1] - q0.dot(k[1]) * q0;
    let r11 = w1.length();
    // Skip conics whose tangent or plane is nearly undefined (singular or
    // inflection point of the curve): the contact data are ill-conditioned.
    prop_assume!(r11 >= 1e-3 * k[1].length());
    let q1 = w1 / r11;
    let w2 = k[2] - q0.dot(k[2]) * q0 - q1.dot(k[2]) * q1;
    let r22 = w2.length();
    prop_assume!(r22 >= 1e-3 * k[2].length());
    let q2 = w2 / r22;

    let res0 = (u[0] - q0.dot(u[0]) * q0).length();
    prop_assert!(
        res0 <= TOL_CONTACT * u[0].length(),
        "{what}: U₀ not ∝ K₀ ({res0:e})"
    );
    let g0 = q0.dot(u[0]) / r00;

    let y1 = q1.dot(u[1]);
    let res1 = (u[1] - q0.dot(u[1]) * q0 - y1 * q1).length();
    prop_assert!(
        res1 <= TOL_CONTACT * u[1].length(),
        "{what}: U₁ ∉ span(K₀, K₁) ({res1:e})"
    );
    // Same conditioning for the curve: a well-defined tangent direction.
    prop_assume!(y1.abs() >= 1e-3 * u[1].length());
    let b = y1 / r11;

    let y2 = q2.dot(u[2]);
    let res2 = (u[2] - q0.dot(u[2]) * q0 - q1.dot(u[2]) * q1 - y2 * q2).length();
    prop_assert!(
        res2 <= TOL_CONTACT * u[2].length(),
        "{what}: U₂ ∉ span(K₀, K₁, K₂) ({res2:e})"
    );
    let e = y2 / r22;
    prop_assert!(
        (e * g0 - b * b).abs() <= TOL_CONTACT * b * b,
        "{what}: curvature condition e·g₀ = {} vs b² = {}",
        e * g0,
        b * b
    );
    Ok(())
}

fn derivs3<C: RationalCurve + ?Sized>(c: &C, t: f64) -> Result<[DVec4; 3], TestCaseError> {
    let mut d = [DVec4::ZERO; 3];
    c.derivatives_into(t, &mut d)?;
    Ok(d)
}

/// The conic and its contact parameter for a Bézier curve at t.
fn bezier_conic<E: Element>(
    c: &RationalBezier<E>,
    t: f64,
) -> Result<(RationalBezier<E>, f64), TestCaseError> {
    let k = if t == 0.0 {
        c.osculating_conic_at_start()?
    } else {
        c.osculating_conic(t)?
    };
    Ok((k, 0.0)) // the contact point is the conic's parameter 0
}

/// The conic and its contact parameter for a B-spline curve at t.
fn bspline_conic<E: Element>(
    c: &RationalBSpline<E>,
    t: f64,
) -> Result<(RationalBezier<E>, f64), TestCaseError> {
    let k = c.osculating_conic(t)?;
    Ok((k, 0.0)) // the contact point is the conic's parameter 0
}

fn check_conic_contact<E: Element, C: RationalCurve<Element = E>>(
    c: &C,
    ts: &[f64],
    conic: impl Fn(f64) -> Result<(RationalBezier<E>, f64), TestCaseError>,
) -> Result<(), TestCaseError> {
    if c.degree() < 2 {
        return Ok(()); // no conic for degree 1: an error, tested in `robustness`
    }
    for &t in ts {
        let (k, s0) = conic(t)?;
        prop_assert_eq!(k.degree(), 2);
        check_contact(derivs3(c, t)?, derivs3(&k, s0)?, &format!("t = {t}"))?;
    }
    Ok(())
}

/// Whether the conic's control triangle is far from degenerate (normalized
/// wedge ≥ 1e-3). Near an inflection of the curve (or for a conic built
/// from nearly equal control vectors) the triangle is nearly flat, and the
/// osculating plane / vertex computed from it carries a relative error
/// ~ε/wedge: conditioning of the data, not an error, so such samples are
/// skipped for the curvature / plane / vertex comparisons (the contact
/// check has its own guard).
fn well_shaped<E: Element>(k: &RationalBezier<E>) -> bool {
    let v = k.control_vectors();
    wedge4(unit(v[0]), unit(v[1]), unit(v[2])).length() >= 1e-3
}

/// The Cartesian statement for point curves (finite, positive weights):
/// the conic passes through C(t) with the same tangent line, osculating
/// plane and curvature κ = ‖c′×c″‖/‖c′‖³. The data lie in [−1, 1]³ with
/// weights in [1/2, 2], so curvature and positions are O(1) and compared
/// with tolerance 1e-9 relative to max(κ, 1) (contact errors ≲ 1e-11, see
/// `TOL_CONTACT`); stationary points (‖c′‖ < 1e-2) are skipped, where
/// curvature is ill-conditioned.
fn check_point_conic<C: PointCurve>(
    c: &C,
    ts: &[f64],
    conic: impl Fn(f64) -> Result<(RationalBezier<Point>, f64), TestCaseError>,
) -> Result<(), TestCaseError> {
    if c.degree() < 2 {
        return Ok(());
    }
    for &t in ts {
        let (k, s0) = conic(t)?;
        let [p, d1, d2, _] = c.cartesian_derivatives(t)?;
        let [kp, kd1, _, _] = k.cartesian_derivatives(s0)?;
        if d1.length() < 1e-2 {
            continue;
        }
        prop_assert!(
            (kp - p).length() <= 1e-12,
            "t = {t}: conic at {kp} vs curve at {p}"
        );
        let sine = d1.normalize().cross(kd1.normalize()).length();
        prop_assert!(sine <= 1e-9, "t = {t}: tangents {d1} vs {kd1}");
        if !well_shaped(&k) {
            continue; // curvature, planes: ill-conditioned conic data, see `well_shaped`
        }
        let (kc, kk) = (c.curvature(t)?, k.curvature(s0)?);
        prop_assert!(
            (kc - kk).abs() <= 1e-9 * kc.max(1.0),
            "t = {t}: curvature {kc} vs conic {kk}"
        );
        let pen = c.penultimate(t)?;
        if projective_distance(pen[0], pen[1]) >= 1e-2 {
            prop_assert!(
                c.tangent_line(t)?.coincides(k.tangent_line(s0)?),
                "t = {t}: tangent lines"
            );
        }
        if d1.cross(d2).length() >= 1e-3 * d1.length() * d2.length() {
            let (a, b) = (c.osculating_plane(t)?, k.osculating_plane(s0)?);
            prop_assert!(
                a.coincides_within(b, 1e-8),
                "t = {t}: osculating planes {a:?} vs {b:?}"
            );
        }
    }
    Ok(())
}

/// The dual statement for developables: the osculating quadratic cone at
/// its contact parameter is the curve's tangent plane, its generator
/// (penultimate span) is the curve's generator, and its vertex is the
/// curve's point of regression (U∧U′∧U″). Near-degenerate configurations
/// (penultimate planes at projective distance < 1e-2, antepenultimate
/// planes nearly through a line) are skipped: lines and points built from
/// them are ill-conditioned and the library's tolerances are fixed.
fn check_plane_cone<C: PlaneCurve>(
    c: &C,
    ts: &[f64],
    conic: impl Fn(f64) -> Result<(RationalBezier<Plane>, f64), TestCaseError>,
) -> Result<(), TestCaseError> {
    if c.degree() < 2 {
        return Ok(());
    }
    for &t in ts {
        let (k, s0) = conic(t)?;
        let Ok(plane) = c.eval(t) else {
            continue; // a base point
        };
        let cone_plane = k.eval(s0)?;
        prop_assert!(
            cone_plane.coincides_within(plane, 1e-10),
            "t = {t}: tangent planes"
        );
        let pen = c.penultimate(t)?;
        if projective_distance(pen[0], pen[1]) >= 1e-2 {
            let (g, kg) = (c.generator(t)?, k.generator(s0)?);
            prop_assert!(g.coincides(kg), "t = {t}: generators {g:?} vs {kg:?}");
            prop_assert!(g.lies_in(plane));
        }
        let d = derivs3(c, t)?;
        if wedge4(unit(d[0]), unit(d[1]), unit(d[2])).length() >= 1e-3 {
            let ante = c.antepenultimate(t)?;
            if wedge4(unit(ante[0]), unit(ante[1]), unit(ante[2])).length() >= 1e-3
                && well_shaped(&k)
            {
                let (r, kr) = (c.regression_point(t)?, k.regression_point(s0)?);
                prop_assert!(
                    r.coincides_within(kr, 1e-8),
                    "t = {t}: regression points {r:?} vs {kr:?}"
                );
            }
        }
    }
    Ok(())
}

fn conic_params_bezier(extra: f64) -> Vec<f64> {
    vec![0.0, 0.25, 0.5, 0.9, 1.0, extra]
}

fn conic_params_bspline<E: Element>(c: &RationalBSpline<E>, extra: f64) -> Vec<f64> {
    let (a, b) = c.domain();
    let mut ts: Vec<f64> = spans(c)
        .into_iter()
        .flat_map(|(p, q)| [p, 0.5 * (p + q)])
        .collect();
    ts.push(b);
    ts.push(a + extra * (b - a));
    ts
}

proptest! {
    #![proptest_config(config(CASES))]

    #[test]
    fn osculating_conic_contact_bezier_points(c in bezier::<Point>(), s in 0.0f64..0.95) {
        check_conic_contact(&c, &conic_params_bezier(s), |t| bezier_conic(&c, t))?;
    }

    #[test]
    fn osculating_cone_contact_bezier_planes(c in bezier::<Plane>(), s in 0.0f64..0.95) {
        check_conic_contact(&c, &conic_params_bezier(s), |t| bezier_conic(&c, t))?;
    }

    #[test]
    fn osculating_conic_contact_bspline_points(c in bspline::<Point>(), s in 0.0f64..=1.0) {
        check_conic_contact(&c, &conic_params_bspline(&c, s), |t| bspline_conic(&c, t))?;
    }

    #[test]
    fn osculating_cone_contact_bspline_planes(c in bspline::<Plane>(), s in 0.0f64..=1.0) {
        check_conic_contact(&c, &conic_params_bspline(&c, s), |t| bspline_conic(&c, t))?;
    }

    #[test]
    fn osculating_conic_cartesian_bezier(c in bezier_with::<Point, _>(2..=MAX_TEST_DEGREE, weighted_point), s in 0.0f64..0.95) {
        check_point_conic(&c, &conic_params_bezier(s), |t| bezier_conic(&c, t))?;
    }

    #[test]
    fn osculating_conic_cartesian_bspline(c in bspline_with::<Point, _>(2..=MAX_TEST_DEGREE, weighted_point), s in 0.0f64..=1.0) {
        check_point_conic(&c, &conic_params_bspline(&c, s), |t| bspline_conic(&c, t))?;
    }

    #[test]
    fn osculating_cone_bezier(c in bezier_with::<Plane, _>(2..=MAX_TEST_DEGREE, homogeneous), s in 0.0f64..0.95) {
        check_plane_cone(&c, &conic_params_bezier(s), |t| bezier_conic(&c, t))?;
    }

    #[test]
    fn osculating_cone_bspline(c in bspline_with::<Plane, _>(2..=MAX_TEST_DEGREE, homogeneous), s in 0.0f64..=1.0) {
        check_plane_cone(&c, &conic_params_bspline(&c, s), |t| bspline_conic(&c, t))?;
    }

    /// The end conic of a Bézier curve is the start conic of the reversed
    /// curve, reversed.
    #[test]
    fn osculating_conic_at_end_is_reversed_start(c in bezier_with::<Point, _>(2..=MAX_TEST_DEGREE, homogeneous)) {
        let end = c.osculating_conic_at_end()?;
        let start = c.reversed().osculating_conic_at_start()?.reversed();
        assert_same_curve(&end, &start, &params(&end), |x| x, TOL_SAME, "end conic")?;
        check_contact(derivs3(&c, 1.0)?, derivs3(&end, 1.0)?, "end")?;
    }
}

/// Accuracy near the end of a span: the cubic of the `osculating_conic`
/// doc example at t = 1 − 10⁻⁴ … 1 − 10⁻⁸. A conic built from the Bézier
/// points of the short piece [t, 1] (nearly equal vectors, second
/// differences with errors ~ε/(1 − t)²) had a curvature error of 4e-5 at
/// 1 − 1e-6 and 0.6 at 1 − 1e-8; the conic must have the curve's
/// curvature to ~1e-10 (both are O(1) here, computed stably).
#[test]
fn osculating_conic_near_the_end_is_accurate() {
    let c = RationalBezier::<Point>::from_weighted(
        &[
            DVec3::ZERO,
            DVec3::X,
            DVec3::new(2.0, 1.0, 0.0),
            DVec3::new(2.0, 3.0, 1.0),
        ],
        &[1.0, 2.0, 0.5, 1.0],
    )
    .unwrap();
    for t in [1.0 - 1e-4, 1.0 - 1e-6, 1.0 - 1e-8] {
        let k = c.osculating_conic(t).unwrap();
        let (a, b) = (c.curvature(t).unwrap(), k.curvature(0.0).unwrap());
        assert!(
            (a - b).abs() <= 1e-10 * a,
            "t = {t}: curvature {a} vs conic {b}"
        );
    }
}

// ---------------------------------------------------------------------------
// Negative control: the contact check can fail
// ---------------------------------------------------------------------------

/// The contact check rejects the conic B₀, B₁, B₂ (factor 1 instead of
/// 2(m−1)/m = 4/3): same point, tangent and osculating plane, wrong
/// curvature. It accepts the library's conic.
#[test]
fn contact_check_detects_a_wrong_conic() {
    let c = sample_bezier::<Point>();
    let b = c.control_vectors();
    let wrong = RationalBezier::<Point>::new(vec![b[0], b[1], b[2]]).unwrap();
    let u = derivs3(&c, 0.0).unwrap();
    assert!(is_failure(check_contact(
        u,
        derivs3(&wrong, 0.0).unwrap(),
        "wrong"
    )));
    let right = c.osculating_conic_at_start().unwrap();
    assert!(check_contact(u, derivs3(&right, 0.0).unwrap(), "right").is_ok());
}
