//! Rewrites that leave the curve unchanged up to one common factor:
//! subdivision (`split`, `segment`), knot insertion, refinement, degree
//! elevation, Bézier extraction, clamping, reversal, reparameterization,
//! on random curves of points and of planes over random, explicitly
//! clamped and explicitly unclamped knot vectors.

use developable::{
    Element, KnotVector, Plane, Point, RationalBSpline, RationalBezier, RationalCurve,
};
use glam::DVec4;
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;

use super::{TOL_SAME, is_failure};
use crate::support::*;

fn check_bezier_subdivision<E: Element>(
    c: &RationalBezier<E>,
    s: f64,
    a: f64,
    b: f64,
) -> Result<(), TestCaseError> {
    let (l, r) = c.split(s)?;
    prop_assert_eq!(l.degree(), c.degree());
    prop_assert_eq!(r.degree(), c.degree());
    assert_same_curve(&l, c, &params(&l), |x| s * x, TOL_SAME, "split left")?;
    assert_same_curve(
        &r,
        c,
        &params(&r),
        |x| s + (1.0 - s) * x,
        TOL_SAME,
        "split right",
    )?;
    // The pieces join at C(s).
    let m = c.degree();
    let joint = c.eval_homogeneous(s)?;
    let (lj, rj) = (l.control_vectors()[m], r.control_vectors()[0]);
    prop_assert!(
        projective_gap(lj, joint) <= TOL_SAME * c.scale(),
        "{lj} vs C(s) = {joint}"
    );
    prop_assert!(
        projective_gap(rj, joint) <= TOL_SAME * c.scale(),
        "{rj} vs C(s) = {joint}"
    );

    // A piece [a, b] (reversed when a > b).
    prop_assume!((a - b).abs() >= 1e-3); // a = b is an error, tested in `robustness`
    let piece = c.segment(a, b)?;
    assert_same_curve(
        &piece,
        c,
        &params(&piece),
        |x| a + (b - a) * x,
        TOL_SAME,
        "segment",
    )?;
    let whole = c.segment(0.0, 1.0)?;
    assert_same_curve(&whole, c, &params(c), |x| x, TOL_SAME, "segment(0, 1)")?;
    Ok(())
}

fn check_bspline_subdivision<E: Element>(
    c: &RationalBSpline<E>,
    s: f64,
    x: f64,
    y: f64,
) -> Result<(), TestCaseError> {
    let (a, b) = c.domain();
    let t = a + s * (b - a);
    let (l, r) = c.split(t)?;
    prop_assert_eq!(l.domain(), (a, t));
    prop_assert_eq!(r.domain(), (t, b));
    prop_assert!(l.knots().is_clamped() && r.knots().is_clamped());
    assert_same_curve(&l, c, &params(&l), |x| x, TOL_SAME, "split left")?;
    assert_same_curve(&r, c, &params(&r), |x| x, TOL_SAME, "split right")?;

    let (p, q) = (a + x.min(y) * (b - a), a + x.max(y) * (b - a));
    prop_assume!(q - p >= 1e-3 * (b - a)); // p = q is an error, tested in `robustness`
    let piece = c.segment(p, q)?;
    prop_assert_eq!(piece.domain(), (p, q));
    prop_assert!(piece.knots().is_clamped());
    assert_same_curve(&piece, c, &params(&piece), |x| x, TOL_SAME, "segment")?;

    let clamped = c.clamped()?;
    prop_assert!(clamped.knots().is_clamped());
    prop_assert_eq!(clamped.domain(), c.domain());
    assert_same_curve(c, &clamped, &params(c), |x| x, TOL_SAME, "clamped")?;
    Ok(())
}

/// A parameter for knot insertion: an existing knot value of the domain
/// (to exercise multiplicities) or a random one.
fn insertion_parameter(kv: &KnotVector, existing: bool, pick: usize, s: f64) -> f64 {
    let (a, b) = kv.domain();
    let inside: Vec<f64> = kv
        .knots()
        .iter()
        .copied()
        .filter(|&u| u >= a && u <= b)
        .collect();
    if existing {
        inside[pick % inside.len()]
    } else {
        a + s * (b - a)
    }
}

/// The largest multiplicity a knot value may have (see `KnotVector`).
fn max_multiplicity(kv: &KnotVector, t: f64) -> usize {
    let u = kv.knots();
    if t == u[0] || t == u[u.len() - 1] {
        kv.degree() + 1
    } else {
        kv.degree()
    }
}

/// Knot insertion: Ok exactly when the refined knot vector is valid, which
/// requires the multiplicity bound to allow t and t not to be an end of
/// the domain (inserting `u_m` or `u_{n+1}` would empty an end span, which
/// `KnotVector` forbids; for clamped ends the multiplicity bound is reached
/// anyway), and no span to become too short.
fn check_insert_knot<E: Element>(c: &RationalBSpline<E>, t: f64) -> Result<(), TestCaseError> {
    let kv = c.knots();
    let before = kv.multiplicity(t);
    let (a, b) = c.domain();
    let mut expected = kv.knots().to_vec();
    expected.push(t);
    expected.sort_by(f64::total_cmp);
    let valid = KnotVector::new(kv.degree(), expected.clone()).is_ok();
    if valid {
        prop_assert!(before < max_multiplicity(kv, t) && t != a && t != b);
    }
    match c.insert_knot(t) {
        Ok(d) => {
            prop_assert!(
                valid,
                "inserted {t} (multiplicity {before}, domain [{a}, {b}])"
            );
            prop_assert_eq!(d.knots().multiplicity(t), before + 1);
            prop_assert_eq!(d.control_vectors().len(), c.control_vectors().len() + 1);
            prop_assert_eq!(d.knots().knots(), &expected[..]);
            prop_assert_eq!(d.domain(), c.domain());
            assert_same_curve(c, &d, &params(c), |x| x, TOL_SAME, "insert_knot")?;
        }
        // The refusal must be a knot-vector error, not anything else.
        Err(e) => prop_assert!(
            !valid,
            "insert_knot({t}) (multiplicity {before}) failed: {e}"
        ),
    }
    Ok(())
}

fn check_refine<E: Element>(
    c: &RationalBSpline<E>,
    picks: &[(bool, usize, f64)],
) -> Result<(), TestCaseError> {
    let kv = c.knots();
    let new: Vec<f64> = picks
        .iter()
        .map(|&(existing, pick, s)| insertion_parameter(kv, existing, pick, s))
        .collect();
    let mut expected = kv.knots().to_vec();
    expected.extend(&new);
    expected.sort_by(f64::total_cmp);
    match c.refine(&new) {
        Ok(d) => {
            prop_assert_eq!(d.knots().knots(), &expected[..]);
            assert_same_curve(c, &d, &params(c), |x| x, TOL_SAME, "refine")?;
        }
        // Only a knot vector that breaks the multiplicity bounds may be refused.
        Err(e) => prop_assert!(
            KnotVector::new(kv.degree(), expected.clone()).is_err(),
            "refine({new:?}) failed: {e}"
        ),
    }
    Ok(())
}

fn check_bezier_elevation<E: Element>(c: &RationalBezier<E>) -> Result<(), TestCaseError> {
    let e = c.elevated()?;
    prop_assert_eq!(e.degree(), c.degree() + 1);
    assert_same_curve(c, &e, &params(c), |x| x, TOL_SAME, "elevated")?;
    let e2 = e.elevated()?;
    assert_same_curve(c, &e2, &params(c), |x| x, TOL_SAME, "elevated twice")?;
    Ok(())
}

fn check_bspline_elevation<E: Element>(c: &RationalBSpline<E>) -> Result<(), TestCaseError> {
    let e = c.elevated()?;
    prop_assert_eq!(e.degree(), c.degree() + 1);
    prop_assert_eq!(e.domain(), c.domain());
    // Every distinct knot of the clamped curve gains one multiplicity.
    let clamped = c.clamped()?;
    let expected: Vec<(f64, usize)> = clamped
        .knots()
        .distinct()
        .into_iter()
        .map(|(u, k)| (u, k + 1))
        .collect();
    prop_assert_eq!(e.knots().distinct(), expected);
    assert_same_curve(c, &e, &params(c), |x| x, TOL_SAME, "elevated")?;
    Ok(())
}

fn check_bezier_extraction<E: Element>(c: &RationalBSpline<E>) -> Result<(), TestCaseError> {
    // The non-empty spans, from the knots (not from the code under test).
    let (a, b) = c.domain();
    let values: Vec<f64> = c
        .knots()
        .distinct()
        .into_iter()
        .map(|(u, _)| u)
        .filter(|&u| u >= a && u <= b)
        .collect();
    let pieces = c.bezier_segments()?;
    prop_assert_eq!(pieces.len(), values.len() - 1);
    for (i, segment) in pieces.iter().enumerate() {
        let (p, q, piece) = (segment.start, segment.end, &segment.curve);
        prop_assert_eq!((p, q), (values[i], values[i + 1]));
        prop_assert_eq!(piece.degree(), c.degree());
        assert_same_curve(
            piece,
            c,
            &params(piece),
            |s| p + s * (q - p),
            TOL_SAME,
            "piece",
        )?;
    }
    // And back: the B-spline over the same knots with these pieces.
    let bare: Vec<RationalBezier<E>> = pieces.into_iter().map(|s| s.curve).collect();
    let back = RationalBSpline::from_bezier_pieces(c.knots().clone(), &bare)?;
    assert_same_curve(c, &back, &params(c), |x| x, TOL_SAME, "from_bezier_pieces")?;
    for (x, y) in c.control_vectors().iter().zip(back.control_vectors()) {
        prop_assert!(
            (*x - *y).length() <= TOL_SAME * c.scale(),
            "control {x} vs {y}"
        );
    }
    Ok(())
}

fn check_bezier_reversal<E: Element>(c: &RationalBezier<E>) -> Result<(), TestCaseError> {
    let r = c.reversed();
    assert_same_curve(&r, c, &params(&r), |x| 1.0 - x, TOL_SAME, "reversed")?;
    prop_assert_eq!(&r.reversed(), c);
    Ok(())
}

fn check_bspline_reversal<E: Element>(c: &RationalBSpline<E>) -> Result<(), TestCaseError> {
    let r = c.reversed();
    let (a, b) = c.domain();
    let (ra, rb) = r.domain();
    prop_assert!(
        (ra - a).abs() <= 4.0 * f64::EPSILON * a.abs().max(b.abs())
            && (rb - b).abs() <= 4.0 * f64::EPSILON * a.abs().max(b.abs()),
        "reversed domain ({ra}, {rb}) vs ({a}, {b})"
    );
    // Compare on the reversed curve's own domain; t ↦ a + b − t may round
    // one ulp outside [a, b], which is a parameter rounding, not a change.
    assert_same_curve(
        &r,
        c,
        &params(&r),
        |x| (a + b - x).clamp(a, b),
        TOL_SAME,
        "reversed",
    )?;
    Ok(())
}

fn check_reparameterization<E: Element>(
    c: &RationalBSpline<E>,
    p: f64,
    len: f64,
) -> Result<(), TestCaseError> {
    let (a, b) = c.domain();
    let q = p + len;
    let v = c.reparameterized(p, q)?;
    let (va, vb) = v.domain();
    prop_assert!(
        (va - p).abs() <= 4.0 * f64::EPSILON * p.abs().max(q.abs())
            && (vb - q).abs() <= 4.0 * f64::EPSILON * p.abs().max(q.abs()),
        "domain ({va}, {vb}) vs ({p}, {q})"
    );
    assert_same_curve(
        &v,
        c,
        &params(&v),
        |x| (a + (x - va) * (b - a) / (vb - va)).clamp(a, b),
        TOL_SAME,
        "reparameterized",
    )?;
    Ok(())
}

fn check_from_bezier<E: Element>(c: &RationalBezier<E>) -> Result<(), TestCaseError> {
    let s = RationalBSpline::from_bezier(c);
    prop_assert_eq!(s.domain(), (0.0, 1.0));
    prop_assert!(s.knots().is_clamped());
    assert_same_curve(c, &s, &params(c), |x| x, TOL_SAME, "from_bezier")?;
    Ok(())
}

proptest! {
    #![proptest_config(config(CASES))]

    #[test]
    fn bezier_subdivision_points(c in bezier::<Point>(), s in 0.05f64..0.95, a in 0.0f64..=1.0, b in 0.0f64..=1.0) {
        check_bezier_subdivision(&c, s, a, b)?;
    }

    #[test]
    fn bezier_subdivision_planes(c in bezier::<Plane>(), s in 0.05f64..0.95, a in 0.0f64..=1.0, b in 0.0f64..=1.0) {
        check_bezier_subdivision(&c, s, a, b)?;
    }

    #[test]
    fn bspline_subdivision_points(c in bspline::<Point>(), s in 0.05f64..0.95, x in 0.0f64..=1.0, y in 0.0f64..=1.0) {
        check_bspline_subdivision(&c, s, x, y)?;
    }

    #[test]
    fn bspline_subdivision_planes(c in bspline::<Plane>(), s in 0.05f64..0.95, x in 0.0f64..=1.0, y in 0.0f64..=1.0) {
        check_bspline_subdivision(&c, s, x, y)?;
    }

    #[test]
    fn knot_insertion_points(c in bspline::<Point>(), existing: bool, pick: usize, s in 0.0f64..=1.0) {
        let t = insertion_parameter(c.knots(), existing, pick, s);
        check_insert_knot(&c, t)?;
    }

    #[test]
    fn knot_insertion_planes(c in bspline::<Plane>(), existing: bool, pick: usize, s in 0.0f64..=1.0) {
        let t = insertion_parameter(c.knots(), existing, pick, s);
        check_insert_knot(&c, t)?;
    }

    /// Inserting at the ends of the domain, the boundary case of Boehm's
    /// algorithm (t = u_m, t = u_{n+1}; for unclamped knots it is allowed).
    #[test]
    fn knot_insertion_at_domain_ends(c in bspline::<Point>(), u in bspline::<Plane>()) {
        for t in [c.domain().0, c.domain().1] {
            check_insert_knot(&c, t)?;
        }
        for t in [u.domain().0, u.domain().1] {
            check_insert_knot(&u, t)?;
        }
    }

    #[test]
    fn refinement_points(c in bspline::<Point>(), picks in prop::collection::vec((any::<bool>(), any::<usize>(), 0.0f64..=1.0), 1..6)) {
        check_refine(&c, &picks)?;
    }

    #[test]
    fn refinement_planes(c in bspline::<Plane>(), picks in prop::collection::vec((any::<bool>(), any::<usize>(), 0.0f64..=1.0), 1..6)) {
        check_refine(&c, &picks)?;
    }

    #[test]
    fn bezier_elevation_points(c in bezier::<Point>()) {
        check_bezier_elevation(&c)?;
    }

    #[test]
    fn bezier_elevation_planes(c in bezier::<Plane>()) {
        check_bezier_elevation(&c)?;
    }

    #[test]
    fn bspline_elevation_points(c in bspline::<Point>()) {
        check_bspline_elevation(&c)?;
    }

    #[test]
    fn bspline_elevation_planes(c in bspline::<Plane>()) {
        check_bspline_elevation(&c)?;
    }

    #[test]
    fn bezier_extraction_points(c in bspline::<Point>()) {
        check_bezier_extraction(&c)?;
    }

    #[test]
    fn bezier_extraction_planes(c in bspline::<Plane>()) {
        check_bezier_extraction(&c)?;
    }

    #[test]
    fn reversal_points(c in bezier::<Point>(), s in bspline::<Point>()) {
        check_bezier_reversal(&c)?;
        check_bspline_reversal(&s)?;
    }

    #[test]
    fn reversal_planes(c in bezier::<Plane>(), s in bspline::<Plane>()) {
        check_bezier_reversal(&c)?;
        check_bspline_reversal(&s)?;
    }

    #[test]
    fn reparameterization_points(c in bspline::<Point>(), p in -10.0f64..10.0, len in 0.1f64..20.0) {
        check_reparameterization(&c, p, len)?;
    }

    #[test]
    fn reparameterization_planes(c in bspline::<Plane>(), p in -10.0f64..10.0, len in 0.1f64..20.0) {
        check_reparameterization(&c, p, len)?;
    }

    #[test]
    fn bezier_as_bspline(c in bezier::<Point>(), d in bezier::<Plane>()) {
        check_from_bezier(&c)?;
        check_from_bezier(&d)?;
    }
}

/// All rewrites on curves over explicitly clamped and explicitly unclamped
/// (distinct end knots) vectors, so that both cases are covered in every
/// run whatever the mix drawn by `knot_vector`.
fn check_all_rewrites<E: Element>(
    c: &RationalBSpline<E>,
    s: f64,
    x: f64,
    y: f64,
) -> Result<(), TestCaseError> {
    let (a, b) = c.domain();
    check_insert_knot(c, a + s * (b - a))?;
    check_refine(c, &[(false, 0, s), (true, 1, 0.0), (false, 0, x)])?;
    check_bspline_elevation(c)?;
    check_bezier_extraction(c)?;
    check_bspline_reversal(c)?;
    check_bspline_subdivision(c, s.clamp(0.05, 0.95), x, y)?;
    Ok(())
}

proptest! {
    #![proptest_config(config(CASES))]

    #[test]
    fn rewrites_on_clamped_knots(c in bspline_over::<Point, _>(clamped_knot_vector), u in bspline_over::<Plane, _>(clamped_knot_vector), s in 0.0f64..=1.0, x in 0.0f64..=1.0, y in 0.0f64..=1.0) {
        prop_assert!(c.knots().is_clamped() && u.knots().is_clamped());
        check_all_rewrites(&c, s, x, y)?;
        check_all_rewrites(&u, s, x, y)?;
    }

    #[test]
    fn rewrites_on_unclamped_knots(c in bspline_over::<Point, _>(unclamped_knot_vector), u in bspline_over::<Plane, _>(unclamped_knot_vector), s in 0.0f64..=1.0, x in 0.0f64..=1.0, y in 0.0f64..=1.0) {
        prop_assert!(!c.knots().is_clamped() && !u.knots().is_clamped());
        check_all_rewrites(&c, s, x, y)?;
        check_all_rewrites(&u, s, x, y)?;
    }
}

/// The curve keeps its value at the ends of its documented domain after
/// reversal and reparameterization: `eval` at the documented domain ends
/// must succeed (the domain is "the same" / "[c, d]").
fn check_documented_domain_ends<E: Element>(
    c: &RationalBSpline<E>,
    p: f64,
    len: f64,
) -> Result<(), TestCaseError> {
    let (a, b) = c.domain();
    let r = c.reversed();
    for t in [a, b] {
        r.eval_homogeneous(t)
            .map_err(|e| fail(format!("reversed curve at the domain end {t}: {e}")))?;
    }
    let q = p + len;
    let v = c.reparameterized(p, q)?;
    for t in [p, q] {
        v.eval_homogeneous(t)
            .map_err(|e| fail(format!("reparameterized({p}, {q}) at {t}: {e}")))?;
    }
    Ok(())
}

/// Regression (found by `documented_domain_ends_are_kept`): knots
/// {0.1, 0.1, 0.3, 0.3}, degree 1. Computing the reversed knots as
/// a + b − u gives (0.1 + 0.3) − 0.3 = 0.10000000000000003, so the reversed
/// curve's domain no longer started at 0.1 and evaluating it at the
/// documented domain end failed with `ParameterOutOfDomain`.
#[test]
fn reversed_keeps_the_domain_ends() {
    let kv = KnotVector::new(1, vec![0.1, 0.1, 0.3, 0.3]).unwrap();
    let u = RationalBSpline::<Plane>::new(kv, vec![DVec4::X, DVec4::Y]).unwrap();
    let r = u.reversed();
    assert_eq!(r.domain(), (0.1, 0.3));
    assert!(r.eval_homogeneous(0.1).is_ok());
}

/// Regression: domain [0, 1] reparameterized to [0.2, 0.9]; the last knot
/// computed as 0.2 + 1·(0.9 − 0.2)/1 = 0.8999999999999999 made `eval(0.9)`
/// fail although the documented domain is [0.2, 0.9].
#[test]
fn reparameterized_keeps_the_domain_ends() {
    let kv = KnotVector::clamped_uniform(1, 2).unwrap();
    let u = RationalBSpline::<Plane>::new(kv, vec![DVec4::X, DVec4::Y]).unwrap();
    let v = u.reparameterized(0.2, 0.9).unwrap();
    assert_eq!(v.domain(), (0.2, 0.9));
    assert!(v.eval_homogeneous(0.9).is_ok());
}

proptest! {
    #![proptest_config(config(CASES))]

    #[test]
    fn documented_domain_ends_are_kept(c in bspline::<Plane>(), p in -10.0f64..10.0, len in 0.1f64..20.0) {
        check_documented_domain_ends(&c, p, len)?;
    }
}

// ---------------------------------------------------------------------------
// Negative control: the same-curve check can fail
// ---------------------------------------------------------------------------

/// `assert_same_curve` notices a change of one weight by 1e-6, and a
/// curve rescaled piecewise (not by one common factor).
#[test]
fn same_curve_check_detects_small_changes() {
    let c = sample_bezier::<Point>();
    let mut v = c.control_vectors().to_vec();
    v[1] *= 1.0 + 1e-6;
    let d = RationalBezier::<Point>::new(v).unwrap();
    let ts = params(&c);
    assert!(is_failure(assert_same_curve(
        &c,
        &d,
        &ts,
        |x| x,
        TOL_SAME,
        "weight"
    )));
    let scaled =
        RationalBezier::<Point>::new(c.control_vectors().iter().map(|&x| -3.0 * x).collect())
            .unwrap();
    assert!(assert_same_curve(&c, &scaled, &ts, |x| x, TOL_SAME, "factor").is_ok());
    let f: Vec<DVec4> = ts.iter().map(|&t| c.eval_homogeneous(t).unwrap()).collect();
    let g: Vec<DVec4> = ts
        .iter()
        .zip(&f)
        .map(|(&t, &x)| if t < 0.5 { x } else { 2.0 * x })
        .collect();
    assert!(assert_proportional(&f, &g, c.scale(), 2.0 * c.scale(), TOL_SAME, "pieces").is_err());
}
