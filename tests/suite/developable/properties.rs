//! Properties of random dual Bézier and dual B-spline curves themselves
//! (their conversion is in `conversion`):
//!
//! * the dual variation-diminishing bound (tangent planes through a point);
//! * the line of regression as a curve equals the points of regression;
//! * planar sections lie in their plane and on the generators, equal
//!   U ∧ U′ ∧ γ / m, and are the envelopes of the section lines
//!   (intersection property, checked in a planar frame of γ).

use developable::{
    DualBSpline, DualBezier, Plane, PlaneCurve, RationalCurve, SectionLines, projective_distance,
};
use glam::{DVec3, DVec4};
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;

use super::{DEVELOPABLE_CASES, INCIDENCE, enough, usable};
use crate::support::*;

// ---------------------------------------------------------------------------
// Dual variation diminishing
// ---------------------------------------------------------------------------

/// The number of tangent planes through a point P (roots of P·U(t) in the
/// open domain) is at most the number of sign changes of P·Dᵢ over the
/// normalized control planes (`docs/math.md` §3), whatever their signs. Each
/// reported root is a genuine one.
fn check_variation_diminishing<C: PlaneCurve>(c: &C, p: DVec4) -> Result<(), TestCaseError> {
    let p = point(p);
    let roots = c.roots(p);
    // Assumption: P·U does not vanish on a whole span (P on all those
    // tangent planes: a set of measure zero for random data).
    prop_assume!(roots.is_some(), "P on every tangent plane of a span");
    let roots = roots.unwrap();
    let (a, b) = c.domain();
    let inside = roots.iter().filter(|&&t| t > a && t < b).count();
    let changes = c.sign_changes(p);
    prop_assert!(
        inside <= changes,
        "{inside} tangent planes through P in ({a}, {b}), but {changes} sign changes: roots {roots:?}"
    );
    for &t in &roots {
        let v = c.eval_homogeneous(t).unwrap().dot(p.homogeneous());
        // A root located to a few ulps (to √ε at an even root): |P·U| is
        // rounding-sized against ‖P‖ times the curve's scale.
        prop_assert!(
            v.abs() <= 1e-9 * p.homogeneous().length() * c.scale(),
            "P·U({t}) = {v:e} at a reported root"
        );
    }
    Ok(())
}

proptest! {
    #![proptest_config(config_with_rejects(DEVELOPABLE_CASES))]

    #[test]
    fn bezier_tangent_planes_through_a_point(c in dual_bezier(2..=5, true), p in homogeneous()) {
        check_variation_diminishing(&c.curve, p)?;
    }

    #[test]
    fn bspline_tangent_planes_through_a_point(
        c in dual_bspline(2..=5, true, below_degree),
        p in homogeneous(),
    ) {
        check_variation_diminishing(&c.curve, p)?;
    }
}

// ---------------------------------------------------------------------------
// Line of regression
// ---------------------------------------------------------------------------

/// R(t) of `line_of_regression` against the points of regression. For a
/// dual Bézier, R(t) is exactly ± the wedge of the three planes of the
/// antepenultimate de Casteljau step (the multilinear formula of `docs/math.md`
/// §3 summed out), so the common factor has modulus 1.
fn check_bezier_regression(c: &DualBezier) -> Result<(), TestCaseError> {
    let m = c.degree();
    let r = c.line_of_regression().map_err(fail)?;
    prop_assert_eq!(r.degree(), 3 * m - 6);
    let ts: Vec<f64> = (0..=12).map(|k| k as f64 / 12.0).collect();
    let mut f = Vec::new();
    let mut g = Vec::new();
    let mut checked = 0;
    for &t in &ts {
        let [p, q, s] = c.antepenultimate(t).unwrap();
        let w = wedge4(p, q, s);
        f.push(w);
        g.push(r.eval_homogeneous(t).unwrap());
        if dependence(p, q, s) >= 1e-3 {
            checked += 1;
            let x = c.regression_point(t).map_err(fail)?;
            let d = projective_distance(x.homogeneous(), g[g.len() - 1]);
            // The wedge of three planes with dependence ≥ 1e-3: ≲ 1e3·ε.
            prop_assert!(d <= 1e-10, "R({t}) is not the point of regression: {d:e}");
        }
    }
    enough(checked, ts.len(), "regression samples")?;
    // Wedges of three vectors of size ≤ scale: rounding ≲ 1e-14·scale³.
    let scale = c.scale().powi(3);
    let lambda = assert_proportional(&f, &g, scale, scale, 1e-12, "line of regression")?;
    prop_assert!(
        (lambda.abs() - 1.0).abs() <= 1e-9,
        "factor {lambda}, expected ±1"
    );
    Ok(())
}

/// For a dual B-spline (interior multiplicities ≤ m − 2): R(t) is one
/// common factor times U ∧ U′ ∧ U″ over the whole domain — the span
/// normalization by h³ makes the factor the same on every span; it is
/// ±1/(m²(m − 1)) since U∧U′∧U″ = m²(m − 1)·(the wedge of the
/// antepenultimate de Casteljau planes) on a Bézier piece — and R(t) is
/// the point of regression.
fn check_bspline_regression(c: &DualBSpline) -> Result<(), TestCaseError> {
    let m = c.degree();
    let r = c.line_of_regression().map_err(fail)?;
    prop_assert_eq!(r.degree(), 3 * m - 6);
    prop_assert_eq!(r.domain(), c.domain());
    let ts = interior_params(c, &SAMPLES);
    let mut f = Vec::new();
    let mut g = Vec::new();
    let mut scale: f64 = 0.0;
    let mut checked = 0;
    for &t in &ts {
        let mut d = [DVec4::ZERO; 3];
        c.derivatives_into(t, &mut d).unwrap();
        scale = scale.max(d[0].length() * d[1].length() * d[2].length());
        f.push(wedge4(d[0], d[1], d[2]));
        let x = r.eval_homogeneous(t).unwrap();
        g.push(x);
        let [p, q, s] = c.antepenultimate(t).unwrap();
        if dependence(p, q, s) >= 1e-3 && usable(x, r.scale()) {
            checked += 1;
            let y = c.regression_point(t).map_err(fail)?;
            let e = projective_distance(y.homogeneous(), x);
            prop_assert!(e <= 1e-9, "R({t}) is not the point of regression: {e:e}");
        }
    }
    enough(checked, ts.len(), "regression samples")?;
    let lambda = assert_proportional(&f, &g, scale, r.scale(), 1e-10, "line of regression")?;
    let expected = 1.0 / (m * m * (m - 1)) as f64;
    prop_assert!(
        (lambda.abs() / expected - 1.0).abs() <= 1e-8,
        "factor {lambda}, expected ±{expected}"
    );
    Ok(())
}

proptest! {
    #![proptest_config(config_with_rejects(DEVELOPABLE_CASES))]

    #[test]
    fn bezier_line_of_regression_is_the_regression_points(c in dual_bezier(3..=5, true)) {
        check_bezier_regression(&c.curve)?;
    }

    #[test]
    fn bspline_line_of_regression_is_the_regression_points(
        c in dual_bspline(3..=5, true, below_degree_minus_one),
    ) {
        check_bspline_regression(&c.curve)?;
    }
}

// ---------------------------------------------------------------------------
// Planar sections
// ---------------------------------------------------------------------------

/// Three points spanning a plane γ (a planar projective frame): the foot
/// of the perpendicular from the origin and two unit steps in γ.
fn planar_frame(gamma: Plane) -> [DVec4; 3] {
    let n = gamma.normal();
    let d = gamma.homogeneous().w;
    let p = -d * n / n.length_squared();
    let (e1, e2) = n.normalize().any_orthonormal_pair(); // needs a unit vector
    [p.extend(1.0), (p + e1).extend(1.0), (p + e2).extend(1.0)]
}

/// `section(γ)`: C(t) lies in γ and on the generator at t; C is one common
/// factor ±1/m times U ∧ U′ ∧ γ (`U_l` ∧ `U_r` = U ∧ U′/m, `docs/math.md` §4; the
/// span factor h for B-splines); C is the envelope of the planar dual curve
/// of the section lines (intersection property): with points P₀, P₁, P₂
/// spanning γ, a line of γ that is the trace of the plane V has
/// coordinates lₖ = V·Pₖ, and the envelope point of l(t) is
/// Σ (l × l′)ₖ·Pₖ. `section_lines` gives the traces γ ∩ Dᵢ and γ ∩ Fᵢ of
/// the control and the given frame planes.
fn check_section<D: Developable>(
    c: &D,
    frames: &[Plane],
    gamma: Plane,
) -> Result<(), TestCaseError> {
    let m = c.degree();
    let ts = interior_params(c, &SAMPLES);
    let values = c.section_values(gamma, &ts);
    // Assumption: no zero Bézier point (γ containing the first or last
    // generator of a span: a null set of planes).
    prop_assume!(values.is_ok(), "section refused: {:?}", values);
    let values = values.unwrap();
    let g = gamma.homogeneous();
    let frame = planar_frame(gamma);
    let bound = c.scale().powi(2) * g.length()
        / spans(c)
            .iter()
            .map(|(a, b)| b - a)
            .fold(f64::INFINITY, f64::min)
            .min(1.0);
    let (mut f, mut e) = (Vec::new(), Vec::new());
    let mut scale_f: f64 = 0.0;
    let mut scale_e: f64 = 0.0;
    let mut checked = 0;
    for (&t, &x) in ts.iter().zip(&values) {
        let mut d = [DVec4::ZERO; 2];
        c.derivatives_into(t, &mut d).unwrap();
        scale_f = scale_f.max(d[0].length() * d[1].length() * g.length());
        f.push(wedge4(d[0], d[1], g));
        let l = DVec3::new(d[0].dot(frame[0]), d[0].dot(frame[1]), d[0].dot(frame[2]));
        let l1 = DVec3::new(d[1].dot(frame[0]), d[1].dot(frame[1]), d[1].dot(frame[2]));
        let k = l.cross(l1);
        scale_e = scale_e.max(l.length() * l1.length());
        e.push(k.x * frame[0] + k.y * frame[1] + k.z * frame[2]);
        let [a, b] = c.penultimate(t).unwrap();
        if !(usable(x, bound) && projective_distance(a, b) >= 1e-3) {
            continue;
        }
        checked += 1;
        let inc = incidence(g, x);
        prop_assert!(inc <= INCIDENCE, "C({t}) off γ: {inc:e}");
        let ruling = c.generator(t).map_err(fail)?;
        let on = line_point_incidence(ruling, x);
        prop_assert!(on <= INCIDENCE, "C({t}) off the generator: {on:e}");
    }
    enough(checked, ts.len(), "section samples")?;
    let lambda = assert_proportional(&f, &values, scale_f, bound, 1e-11, "U∧U′∧γ")?;
    prop_assert!(
        (lambda.abs() * m as f64 - 1.0).abs() <= 1e-8,
        "section = {lambda}·U∧U′∧γ, expected ±1/m"
    );
    // The frame points have size ≤ ‖frame‖ ≤ 1 + ‖p‖ times the planar values.
    let frame_size = frame.iter().map(|v| v.length()).fold(0.0, f64::max);
    assert_proportional(
        &e,
        &values,
        scale_e * frame_size,
        bound,
        1e-11,
        "planar envelope",
    )?;
    // Section lines: traces of the control planes and of the frame planes.
    let SectionLines {
        control: lines,
        frames: frame_lines,
    } = c.lines(gamma).map_err(fail)?;
    prop_assert_eq!(lines.len(), c.control_vectors().len());
    prop_assert_eq!(frame_lines.len(), frames.len());
    for (i, (l, v)) in lines.iter().zip(c.control_vectors()).enumerate() {
        prop_assert!(l.lies_in(gamma) && l.lies_in(plane(*v)), "control line {i}");
    }
    for (i, l) in frame_lines.iter().enumerate() {
        prop_assert!(l.lies_in(gamma), "frame line {i} not in γ");
        prop_assert!(
            l.lies_in(frames[i]),
            "frame line {i} not in the given frame plane"
        );
    }
    Ok(())
}

proptest! {
    #![proptest_config(config_with_rejects(DEVELOPABLE_CASES))]

    #[test]
    fn bezier_sections(c in dual_bezier(2..=5, true), gamma in plane_vector()) {
        check_section(&c.curve, &c.frames, plane(gamma))?;
    }

    #[test]
    fn bspline_sections(c in dual_bspline(2..=5, true, below_degree), gamma in plane_vector()) {
        check_section(&c.curve, &c.frames, plane(gamma))?;
    }
}
