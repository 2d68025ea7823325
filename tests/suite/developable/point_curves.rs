//! The developables of a curve of points (`PointCurveDevelopables`), on
//! random rational Bézier and B-spline curves of points with arbitrary
//! homogeneous control points (weights of either sign, points at infinity
//! included: the statements are projective):
//!
//! * `projecting_cone(V)`: every tangent plane U(t) contains V, the
//!   curve's point C(t) and its tangent line at the same t, and the
//!   cone's point of regression is V;
//! * `osculating_developable()` (degree ≥ 3): U(t) is the osculating
//!   plane at t, its generator the tangent line, its point of regression
//!   the curve point.
//!
//! Samples where one of the compared elements is ill-conditioned (an
//! inflection, a singular point, a vertex on a tangent line, a base point
//! of one of the curves) are skipped, as the developable properties do; a
//! case where fewer than a quarter of the samples remain is assumed away.

use approx::abs_diff_eq;
use developable::prelude::*;
use developable::projective_distance;
use glam::DVec4;
use proptest::collection::vec;
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;

use super::{DEVELOPABLE_CASES, INCIDENCE, enough, usable};
use crate::support::*;

/// A random rational B-spline curve of points of degree in `degrees` over
/// [`dual_knot_vector`] (interior multiplicities ≤ `max_mult(m)`), with
/// arbitrary homogeneous control points.
fn point_bspline(
    degrees: std::ops::RangeInclusive<usize>,
    max_mult: fn(usize) -> usize,
) -> impl Strategy<Value = BSplineCurve> {
    degrees
        .prop_flat_map(move |m| dual_knot_vector(m, max_mult))
        .prop_flat_map(|kv| {
            let n = kv.control_count();
            (Just(kv), vec(homogeneous(), n))
        })
        .prop_map(|(kv, c)| BSplineCurve::new(kv, c).expect("valid control vectors"))
}

/// The shortest span of a curve, at most 1 (the B-spline products divide
/// each span's Bézier vectors by a power of its length).
fn shortest_span<C: RationalCurve>(c: &C) -> f64 {
    spans(c)
        .iter()
        .map(|(a, b)| b - a)
        .fold(f64::INFINITY, f64::min)
        .min(1.0)
}

/// The scale-free incidence of a line (d, m) and a plane V: the norm of
/// their meet (m × n + v₀·d, −d·n), n = (V₁, V₂, V₃), v₀ = V₄, divided by
/// ‖(d, m)‖·‖V‖ — zero exactly when the line lies in the plane (the dual of
/// [`line_point_incidence`]).
fn line_plane_incidence(line: Line, v: DVec4) -> f64 {
    let (d, m) = (line.direction(), line.moment());
    let n = v.truncate();
    let meet = (m.cross(n) + v.w * d).extend(-d.dot(n));
    let norm = (d.length_squared() + m.length_squared()).sqrt();
    meet.length() / (norm * v.length())
}

// ---------------------------------------------------------------------------
// The projecting cone
// ---------------------------------------------------------------------------

/// Tolerance of the cone's point of regression against V (largest
/// difference of unit-normalized coordinates, the `approx` ε). The cone's
/// planes are sums of wedges Cᵢ ∧ Cⱼ ∧ V, kept where they are at least
/// 1e-3 of their bound (so their relative error is ≲ 1e3 · 20ε ≈ 5e-12);
/// the meet of three planes of dependence ≥ 1e-3 amplifies that by at most
/// 3/1e-3: ≲ 1.5e-8 in the worst case; measured ≤ 1.7e-11 over 2 × 20 000
/// cases (and ≤ 2e-13 for the incidences checked against [`INCIDENCE`]).
const CONE_VERTEX: f64 = 1e-8;

/// `projecting_cone(V)`: U(t)·V = 0, U(t)·C(t) = 0, the tangent line at t
/// lies in U(t), and the cone's point of regression at t is V.
fn check_cone<C: CurveForm<Element = Point>>(c: &C, v: DVec4) -> Result<(), TestCaseError> {
    let vertex = point(v);
    let cone = match c.projecting_cone(vertex) {
        Ok(cone) => cone,
        // V on the first or last tangent line, or that tangent undefined
        // (two coincident penultimate points at an end): null sets for
        // random data, with their own tests.
        Err(e @ (Error::ReferenceContainsGenerator { .. } | Error::Degenerate { .. })) => {
            return Err(TestCaseError::reject(format!("cone refused: {e:?}")));
        }
        Err(e) => return Err(fail(format!("projecting_cone failed: {e}"))),
    };
    prop_assert_eq!(cone.degree(), 2 * c.degree() - 2);
    prop_assert_eq!(cone.domain(), c.domain());
    // Every Bernstein plane is an average of wedges of two control points
    // and V, each at most ‖Cᵢ‖‖Cⱼ‖‖V‖ ≤ 4·scale²·‖V‖ (scale = the largest
    // coordinate), divided by the span length for a B-spline.
    let bound = 4.0 * c.scale().powi(2) * v.length() / shortest_span(c);
    let ts = interior_params(c, &SAMPLES);
    let (mut tangent_checked, mut vertex_checked) = (0, 0);
    for &t in &ts {
        let u = cone.eval_homogeneous(t).map_err(fail)?;
        if !usable(u, bound) {
            continue; // near V on the tangent line, or a base point of C
        }
        let e = incidence(u, v);
        prop_assert!(e <= INCIDENCE, "U({t}) misses the vertex: {e:e}");
        let x = c.eval_homogeneous(t).map_err(fail)?;
        if usable(x, 2.0 * c.scale()) {
            let e = incidence(u, x);
            prop_assert!(e <= INCIDENCE, "U({t}) misses C({t}): {e:e}");
        }
        let [p, q] = c.penultimate(t).map_err(fail)?;
        if projective_distance(p, q) >= 1e-3 {
            tangent_checked += 1;
            let line = c.tangent_line(t).map_err(fail)?;
            let e = line_plane_incidence(line, u);
            prop_assert!(e <= INCIDENCE, "tangent line at {t} not in U({t}): {e:e}");
        }
        let planes = cone.antepenultimate(t).map_err(fail)?;
        if planes.iter().all(|w| usable(*w, bound))
            && dependence(planes[0], planes[1], planes[2]) >= 1e-3
        {
            vertex_checked += 1;
            let r = cone.regression_point(t).map_err(fail)?;
            prop_assert!(
                abs_diff_eq!(r, vertex, epsilon = CONE_VERTEX),
                "regression point at {t}: {r:?}, vertex {vertex:?} (distance {:e})",
                projective_distance(r.homogeneous(), v)
            );
        }
    }
    enough(tangent_checked, ts.len(), "tangent samples")?;
    enough(vertex_checked, ts.len(), "vertex samples")
}

proptest! {
    #![proptest_config(config_with_rejects(DEVELOPABLE_CASES))]

    #[test]
    fn bezier_projecting_cone(
        c in bezier_with::<Point, _>(2..=5, homogeneous),
        v in homogeneous(),
    ) {
        check_cone(&c, v)?;
    }

    #[test]
    fn bspline_projecting_cone(c in point_bspline(2..=5, below_degree), v in homogeneous()) {
        check_cone(&c, v)?;
    }
}

// ---------------------------------------------------------------------------
// The osculating developable
// ---------------------------------------------------------------------------

/// Tolerance of U(t) against `osculating_plane(t)` (the `approx` ε on
/// unit-normalized coordinates). Both are the plane of the three
/// antepenultimate points of C (U(t) summed from the Bernstein wedges,
/// the other their wedge directly), compared where those points have
/// dependence ≥ 1e-3 and U(t) is at least 1e-3 of its bound: relative
/// errors ≲ 1e3 · 30ε each, ≲ 1e-11 together; measured ≤ 1.3e-14 over
/// 2 × 20 000 cases.
const OSCULATING: f64 = 1e-10;

/// Tolerance of the generator against the tangent line, and of the point
/// of regression against C(t) (the `approx` ε). The generator is the meet
/// of the two penultimate planes of U, which lie at projective distance
/// ≥ 1e-3 from each other (a distance that shrinks with the torsion); the
/// point of regression the meet of three planes of dependence ≥ 1e-3. The
/// planes carry relative errors ≲ 1e3 · 30ε ≈ 7e-12 (kept where usable);
/// the meets amplify them by ≲ 3/1e-3: ≲ 2e-8 in the worst case; measured
/// ≤ 1e-12 (generators) and ≤ 1.6e-12 (points) over 2 × 20 000 cases.
const OSCULATING_MEET: f64 = 1e-7;

/// `osculating_developable()`: U(t) is the osculating plane, its generator
/// the tangent line, its point of regression C(t).
fn check_osculating<C: CurveForm<Element = Point>>(c: &C) -> Result<(), TestCaseError> {
    let u = match c.osculating_developable() {
        Ok(u) => u,
        // A Bézier point of U that vanishes (an osculating plane undefined
        // at a control point of a piece): a null set for random data.
        Err(e @ Error::ZeroVector { .. }) => {
            return Err(TestCaseError::reject(format!("refused: {e:?}")));
        }
        Err(e) => return Err(fail(format!("osculating_developable failed: {e}"))),
    };
    let m = c.degree();
    prop_assert_eq!(u.degree(), 3 * m - 6);
    prop_assert_eq!(u.domain(), c.domain());
    // Every Bernstein plane is an average of wedges of three control
    // points, each ≤ (2·scale)³, divided by h³ for a B-spline.
    let bound = 8.0 * c.scale().powi(3) / shortest_span(c).powi(3);
    let ts = interior_params(c, &SAMPLES);
    let (mut planes_checked, mut lines_checked, mut points_checked) = (0, 0, 0);
    for &t in &ts {
        let x = c.eval_homogeneous(t).map_err(fail)?;
        let values = u.eval_homogeneous(t).map_err(fail)?;
        let [a, b, d] = c.antepenultimate(t).map_err(fail)?;
        if !(usable(values, bound) && usable(x, 2.0 * c.scale()) && dependence(a, b, d) >= 1e-3) {
            continue; // an inflection, a base point, or U near zero
        }
        planes_checked += 1;
        let plane_u: Plane = plane(values);
        let osculating = c.osculating_plane(t).map_err(fail)?;
        prop_assert!(
            abs_diff_eq!(plane_u, osculating, epsilon = OSCULATING),
            "U({t}) = {plane_u:?} is not the osculating plane {osculating:?}"
        );
        // The generator U ∩ U′ and the tangent line C ∨ C′: both
        // well-conditioned (the torsion keeps U′ away from U).
        let [p, q] = c.penultimate(t).map_err(fail)?;
        let [f, g] = u.penultimate(t).map_err(fail)?;
        if projective_distance(p, q) >= 1e-3
            && usable(f, bound)
            && usable(g, bound)
            && projective_distance(f, g) >= 1e-3
        {
            lines_checked += 1;
            let generator = u.generator(t).map_err(fail)?;
            let tangent = c.tangent_line(t).map_err(fail)?;
            prop_assert!(
                abs_diff_eq!(generator, tangent, epsilon = OSCULATING_MEET),
                "generator at {t}: {generator:?}, tangent line {tangent:?}"
            );
        }
        let planes = u.antepenultimate(t).map_err(fail)?;
        if planes.iter().all(|w| usable(*w, bound))
            && dependence(planes[0], planes[1], planes[2]) >= 1e-3
        {
            points_checked += 1;
            let r = u.regression_point(t).map_err(fail)?;
            let curve_point = point(x);
            prop_assert!(
                abs_diff_eq!(r, curve_point, epsilon = OSCULATING_MEET),
                "regression point at {t}: {r:?}, curve point {curve_point:?}"
            );
        }
    }
    enough(planes_checked, ts.len(), "osculating plane samples")?;
    enough(lines_checked, ts.len(), "generator samples")?;
    enough(points_checked, ts.len(), "regression point samples")
}

proptest! {
    #![proptest_config(config_with_rejects(DEVELOPABLE_CASES))]

    #[test]
    fn bezier_osculating_developable(c in bezier_with::<Point, _>(3..=5, homogeneous)) {
        check_osculating(&c)?;
    }

    #[test]
    fn bspline_osculating_developable(c in point_bspline(3..=5, below_degree_minus_one)) {
        check_osculating(&c)?;
    }
}
