//! Property tests of the rational curve algorithms, run for both element
//! kinds (curves of points and curves of planes) on random rational Bézier
//! and B-spline curves of degrees 1–5 with clamped and unclamped knot
//! vectors:
//!
//! * evaluation: de Casteljau equals the Bernstein sum, de Boor equals the
//!   Cox–de Boor basis sum, partition of unity and local support;
//! * shape-preserving rewrites leave the curve unchanged up to one common
//!   factor: subdivision (`split`, `segment`), knot insertion, refinement,
//!   degree elevation, Bézier extraction, clamping, reversal,
//!   reparameterization;
//! * derivatives against central finite differences, and the de Casteljau /
//!   de Boor levels (penultimate step spans the tangent / generator);
//! * frame elements ↔ weights round trips;
//! * projective invariance (map then evaluate = evaluate then map);
//! * the projective variation-diminishing bound for `roots` and
//!   `sign_changes`, and that reported roots are roots;
//! * osculating conics (points) and osculating quadratic cones (planes):
//!   second-order contact at the level of homogeneous vectors, and the
//!   Cartesian position, tangent and curvature for point curves.

mod common;

use common::*;
use developable::{
    Element, KnotVector, MAX_DEGREE, Plane, PlaneCurve, Point, PointCurve, Projectivity,
    RationalBSpline, RationalBezier, RationalCurve, bernstein, projective_distance,
};
use glam::{DVec3, DVec4};
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;

/// Tolerance (relative to the curves' scale) for "the rewritten curve is the
/// same curve". Every rewrite here is a short chain of affine combinations
/// of the control vectors; inside a span the combinations are convex, and
/// blossoming at knots outside the span extrapolates by factors bounded by
/// the ratio support/span (≤ 6·4 for the test knot vectors). The rounding
/// error is then at most about 1e3·m·ε·scale ≈ 1e-12·scale; 1e-10 leaves a
/// margin of 100 while any real mistake (a wrong knot, a wrong weight) moves
/// the curve by O(scale).
const TOL_SAME: f64 = 1e-10;

/// Tolerance (relative to the scale) for two evaluations of the same
/// polynomial by two stable algorithms (de Casteljau vs the explicit
/// Bernstein sum, de Boor vs the Cox–de Boor sum): both make relative
/// errors of a few m·ε in ≤ 6 terms of size ≤ scale, so 1e-13 ≈ 450·ε.
const TOL_EVAL: f64 = 1e-13;

fn fail(what: impl std::fmt::Display) -> TestCaseError {
    TestCaseError::fail(what.to_string())
}

// ---------------------------------------------------------------------------
// Evaluation against the explicit bases
// ---------------------------------------------------------------------------

fn check_bernstein_sum<E: Element>(c: &RationalBezier<E>, extra: f64) -> Result<(), TestCaseError> {
    let m = c.degree();
    let b = c.control_vectors();
    let tol = TOL_EVAL * c.scale();
    let mut ts = params(c);
    ts.push(extra);
    for t in ts {
        let direct = (0..=m).fold(DVec4::ZERO, |acc, i| {
            acc + bernstein(m, i, t).unwrap() * b[i]
        });
        let v = c.eval_homogeneous(t)?;
        prop_assert!(
            (v - direct).length() <= tol,
            "t = {t}: de Casteljau {v} vs Bernstein sum {direct}"
        );
        let d0 = c.derivative(t, 0)?;
        prop_assert!((d0 - direct).length() <= tol, "t = {t}: derivative 0 {d0}");
    }
    Ok(())
}

fn check_basis_sum<E: Element>(c: &RationalBSpline<E>, extra: f64) -> Result<(), TestCaseError> {
    let kv = c.knots();
    let m = kv.degree();
    let u = kv.knots();
    let count = kv.control_count();
    let d = c.control_vectors();
    let tol = TOL_EVAL * c.scale();
    let (a, b) = c.domain();
    let mut ts = params(c);
    ts.push(a + extra * (b - a));
    for t in ts {
        // The span: u_k ≤ t < u_{k+1}, or the last span at the end of the domain.
        let mut local = [0.0; MAX_TEST_DEGREE + 1];
        let k = kv.basis(t, &mut local)?;
        prop_assert_eq!(k, kv.span(t)?);
        prop_assert!(k >= m && k < count, "span {k} outside [m, n]");
        prop_assert!(
            u[k] <= t && (t < u[k + 1] || (k == count - 1 && t == u[k + 1])),
            "t = {t} not in span {k} = [{}, {})",
            u[k],
            u[k + 1]
        );
        // Cox–de Boor, one function at a time.
        let mut sum = DVec4::ZERO;
        let mut total = 0.0;
        for (i, &di) in d.iter().enumerate().take(count) {
            let n = kv.basis_function(i, t)?;
            prop_assert!(n >= 0.0, "N_{i}({t}) = {n} < 0");
            if i + m < k || i > k {
                prop_assert_eq!(n, 0.0, "N_{}({}) outside its support", i, t);
            } else {
                let j = i + m - k;
                prop_assert!(
                    (n - local[j]).abs() <= 1e-14,
                    "N_{i}({t}): basis_function {n} vs basis {}",
                    local[j]
                );
            }
            sum += n * di;
            total += n;
        }
        // Partition of unity: m + 1 values, each with error ≤ a few m·ε.
        prop_assert!((total - 1.0).abs() <= 1e-14, "Σ N_i({t}) = {total}");
        let local_total: f64 = local[..=m].iter().sum();
        prop_assert!(
            (local_total - 1.0).abs() <= 1e-14,
            "Σ basis({t}) = {local_total}"
        );
        let local_sum = (0..=m).fold(DVec4::ZERO, |acc, j| acc + local[j] * d[k - m + j]);
        let v = c.eval_homogeneous(t)?;
        prop_assert!(
            (v - sum).length() <= tol,
            "t = {t}: de Boor {v} vs Σ N_i D_i {sum}"
        );
        prop_assert!(
            (v - local_sum).length() <= tol,
            "t = {t}: de Boor {v} vs basis sum"
        );
    }
    Ok(())
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn de_casteljau_is_the_bernstein_sum_points(c in bezier::<Point>(), t in 0.0f64..=1.0) {
        check_bernstein_sum(&c, t)?;
    }

    #[test]
    fn de_casteljau_is_the_bernstein_sum_planes(c in bezier::<Plane>(), t in 0.0f64..=1.0) {
        check_bernstein_sum(&c, t)?;
    }

    #[test]
    fn de_boor_is_the_basis_sum_points(c in bspline::<Point>(), s in 0.0f64..=1.0) {
        check_basis_sum(&c, s)?;
    }

    #[test]
    fn de_boor_is_the_basis_sum_planes(c in bspline::<Plane>(), s in 0.0f64..=1.0) {
        check_basis_sum(&c, s)?;
    }

    /// Bernstein polynomials of every supported degree: non-negative on
    /// [0, 1], a partition of unity (≤ 33 terms with relative error
    /// ≤ ~m·ε each: 1e-13), symmetric Bᵢᵐ(t) = B_{m−i}ᵐ(1 − t), and equal to
    /// the B-splines over the Bézier knot vector (two independent codes).
    #[test]
    fn bernstein_basis(m in 1..=MAX_DEGREE, t in 0.0f64..=1.0) {
        let mut sum = 0.0;
        let kv = KnotVector::bezier(m)?;
        for i in 0..=m {
            let b = bernstein(m, i, t).unwrap();
            prop_assert!(b >= 0.0);
            sum += b;
            let mirrored = bernstein(m, m - i, 1.0 - t).unwrap();
            prop_assert!((b - mirrored).abs() <= 1e-13, "B_{i}^{m}({t}) = {b} vs {mirrored}");
            let n = kv.basis_function(i, t)?;
            prop_assert!((b - n).abs() <= 1e-13, "B_{i}^{m}({t}) = {b} vs N = {n}");
        }
        prop_assert!((sum - 1.0).abs() <= 1e-13, "Σ B = {sum}");
        prop_assert_eq!(bernstein(m, m + 1, t).unwrap(), 0.0);
    }

    /// Partition of unity and non-negativity of the B-spline basis for
    /// degrees up to 8 (beyond the curve tests), at random parameters.
    #[test]
    fn basis_partition_of_unity(kv in (1usize..=8).prop_flat_map(knot_vector), s in 0.0f64..=1.0) {
        let (a, b) = kv.domain();
        let t = a + s * (b - a);
        let m = kv.degree();
        let mut n = [0.0; 9];
        kv.basis(t, &mut n)?;
        prop_assert!(n[..=m].iter().all(|&x| x >= 0.0), "{n:?}");
        let sum: f64 = n[..=m].iter().sum();
        prop_assert!((sum - 1.0).abs() <= 1e-13, "Σ = {sum}");
        let all: f64 = (0..kv.control_count()).map(|i| kv.basis_function(i, t).unwrap()).sum();
        prop_assert!((all - 1.0).abs() <= 1e-13, "Σ = {all}");
    }
}

// ---------------------------------------------------------------------------
// Rewrites that leave the curve unchanged
// ---------------------------------------------------------------------------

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
    prop_assume!((a - b).abs() >= 1e-3); // a = b is an error, tested in robustness.rs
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
    prop_assume!(q - p >= 1e-3 * (b - a)); // p = q is an error, tested in robustness.rs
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
    let valid = KnotVector::try_new(expected.clone(), kv.degree()).is_ok();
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
            KnotVector::try_new(expected.clone(), kv.degree()).is_err(),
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
    for (i, (p, q, piece)) in pieces.iter().enumerate() {
        prop_assert_eq!((*p, *q), (values[i], values[i + 1]));
        prop_assert_eq!(piece.degree(), c.degree());
        let (p, q) = (*p, *q);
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
    let bare: Vec<RationalBezier<E>> = pieces.into_iter().map(|(_, _, b)| b).collect();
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
    #![proptest_config(config())]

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
    #![proptest_config(config())]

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
    let kv = KnotVector::try_new(vec![0.1, 0.1, 0.3, 0.3], 1).unwrap();
    let u = RationalBSpline::<Plane>::try_new(kv, vec![DVec4::X, DVec4::Y]).unwrap();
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
    let u = RationalBSpline::<Plane>::try_new(kv, vec![DVec4::X, DVec4::Y]).unwrap();
    let v = u.reparameterized(0.2, 0.9).unwrap();
    assert_eq!(v.domain(), (0.2, 0.9));
    assert!(v.eval_homogeneous(0.9).is_ok());
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn documented_domain_ends_are_kept(c in bspline::<Plane>(), p in -10.0f64..10.0, len in 0.1f64..20.0) {
        check_documented_domain_ends(&c, p, len)?;
    }
}

// ---------------------------------------------------------------------------
// Derivatives and levels
// ---------------------------------------------------------------------------

/// Compares the homogeneous derivatives with central differences of the
/// derivative of one order lower, `(C⁽ʲ⁻¹⁾(t+h) − C⁽ʲ⁻¹⁾(t−h))/2h`, at
/// points strictly inside each span (where the curve is one polynomial).
///
/// Step and tolerance: on a span of length L the Bézier form in the local
/// parameter has coefficients ≤ S = `scale()`, so ‖C⁽ʲ⁾‖ ≤ βⱼ = (2m/L)ʲ·S.
/// With h = ηL the truncation error of the central difference of a
/// polynomial is Σ_{odd k ≥ 3} h^{k−1}/k!·C⁽ʲ⁻¹⁺ᵏ⁾ ≤ βⱼ·(2mη)²/6 ≈ 1.7e-9·βⱼ
/// for η = 1e-5, m = 5; the rounding error is about
/// (m+j)·ε·βⱼ₋₁/h ≈ 5e-11·βⱼ. Hence |error| ≤ 1e-8·βⱼ; a wrong factor or
/// knot difference in a derivative is an error of order βⱼ.
fn check_derivatives<C: RationalCurve>(c: &C) -> Result<(), TestCaseError> {
    let m = c.degree();
    let scale = c.scale();
    for (a, b) in spans(c) {
        let l = b - a;
        for s in [0.013, 0.3, 0.5, 0.77, 0.987] {
            let t = a + s * l;
            let (tp, tm) = (t + 1e-5 * l, t - 1e-5 * l);
            let mut d = [DVec4::ZERO; MAX_TEST_DEGREE + 2];
            let mut plus = d;
            let mut minus = d;
            c.derivatives_into(t, &mut d[..m + 2])?;
            c.derivatives_into(tp, &mut plus[..m + 2])?;
            c.derivatives_into(tm, &mut minus[..m + 2])?;
            prop_assert_eq!(d[m + 1], DVec4::ZERO, "order m + 1 must vanish");
            prop_assert_eq!(c.derivative(t, m + 1)?, DVec4::ZERO);
            prop_assert_eq!(c.derivative(t, 1000)?, DVec4::ZERO);
            let value = c.eval_homogeneous(t)?;
            prop_assert!(
                (value - d[0]).length() <= TOL_EVAL * scale,
                "C({t}): {value} vs {}",
                d[0]
            );
            for j in 1..=m {
                let beta = (2.0 * m as f64 / l).powi(j as i32) * scale;
                // The actual step tp − tm (exact here) rather than 2h.
                let fd = (plus[j - 1] - minus[j - 1]) / (tp - tm);
                let err = (fd - d[j]).length();
                prop_assert!(
                    err <= 1e-8 * beta,
                    "t = {t}, order {j}: derivative {} vs difference {fd} (error {err:e}, β = {beta:e})",
                    d[j]
                );
                // `derivative` agrees with `derivatives_into`.
                let single = c.derivative(t, j)?;
                prop_assert!(
                    (single - d[j]).length() <= 1e-14 * beta,
                    "derivative({t}, {j})"
                );
            }
        }
    }
    Ok(())
}

/// The de Casteljau / de Boor levels at t: level r has m − r + 1 vectors;
/// level m is C(t); the two vectors P₀, P₁ of level m − 1 span the tangent
/// (points) / generator (planes), precisely C′(t) = m/L·(P₁ − P₀) on a span
/// of length L (blossom b(tᵐ⁻¹, ·) is affine between the span's ends); the
/// three vectors of level m − 2 lie in the span of C, C′, C″ (osculating
/// plane / point of regression), tested as incidence with the wedge
/// C∧C′∧C″ computed independently.
fn check_levels<C: RationalCurve>(c: &C) -> Result<(), TestCaseError> {
    let m = c.degree();
    let scale = c.scale();
    for (a, b) in spans(c) {
        let l = b - a;
        for s in [0.013, 0.3, 0.5, 0.77, 0.987] {
            let t = a + s * l;
            let mut d = [DVec4::ZERO; 3];
            c.derivatives_into(t, &mut d)?;
            for r in 0..=m {
                prop_assert_eq!(c.level(t, r)?.as_slice().len(), m - r + 1);
            }
            prop_assert!(c.level(t, m + 1).is_err());
            let top = c.level(t, m)?.as_slice()[0];
            prop_assert!(
                (top - d[0]).length() <= TOL_EVAL * scale,
                "level m {top} vs C {}",
                d[0]
            );

            let [p0, p1] = c.penultimate(t)?;
            let tangent = (m as f64 / l) * (p1 - p0);
            let beta = 2.0 * m as f64 / l * scale;
            prop_assert!(
                (tangent - d[1]).length() <= 1e-12 * beta,
                "t = {t}: m/L·(P₁ − P₀) = {tangent} vs C′ = {}",
                d[1]
            );
            let value = ((b - t) * p0 + (t - a) * p1) / l;
            prop_assert!(
                (value - d[0]).length() <= 1e-12 * scale,
                "C from the penultimate step"
            );

            if m >= 2 {
                let q = c.antepenultimate(t)?;
                let w = wedge4(unit(d[0]), unit(d[1]), unit(d[2]));
                // Skip where C, C′, C″ are nearly dependent (inflection or
                // cone-like point): the span, hence the test, is ill-defined.
                if w.length() < 1e-3 {
                    continue;
                }
                let w = unit(w);
                for v in q {
                    prop_assert!(
                        w.dot(v).abs() <= 1e-10 * scale,
                        "t = {t}: level m−2 vector {v} off span(C, C′, C″) ({:e})",
                        w.dot(v)
                    );
                }
            } else {
                prop_assert!(c.antepenultimate(t).is_err());
            }
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn derivatives_bezier_points(c in bezier::<Point>()) {
        check_derivatives(&c)?;
    }

    #[test]
    fn derivatives_bezier_planes(c in bezier::<Plane>()) {
        check_derivatives(&c)?;
    }

    #[test]
    fn derivatives_bspline_points(c in bspline::<Point>()) {
        check_derivatives(&c)?;
    }

    #[test]
    fn derivatives_bspline_planes(c in bspline::<Plane>()) {
        check_derivatives(&c)?;
    }

    #[test]
    fn levels_bezier_points(c in bezier::<Point>()) {
        check_levels(&c)?;
    }

    #[test]
    fn levels_bezier_planes(c in bezier::<Plane>()) {
        check_levels(&c)?;
    }

    #[test]
    fn levels_bspline_points(c in bspline::<Point>()) {
        check_levels(&c)?;
    }

    #[test]
    fn levels_bspline_planes(c in bspline::<Plane>()) {
        check_levels(&c)?;
    }
}

// ---------------------------------------------------------------------------
// Frame elements and weights
// ---------------------------------------------------------------------------

/// Scale-free conditioning of the legs: consecutive control elements at a
/// projective distance (sine of their angle in ℝ⁴) ≥ 1/10. Near-coincident
/// elements make the leg line, and with it the frame normalization,
/// ill-conditioned (the 2×2 least-squares system has determinant ∝ sin²),
/// so skipping them is legitimate; the error case itself is in
/// robustness.rs.
fn legs_well_conditioned(v: &[DVec4]) -> bool {
    v.windows(2).all(|w| projective_distance(w[0], w[1]) >= 0.1)
}

fn rescaled<E: Element>(elements: impl Iterator<Item = E>, factors: &[f64]) -> Vec<E> {
    elements
        .zip(factors.iter().cycle())
        .map(|(e, &f)| E::try_from_vector(f * e.vector()).expect("non-zero"))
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
            E::try_from_vector(alpha * v[i] + beta * v[i + 1]).expect("non-zero frame")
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
    let c = (0.2f64..5.0, any::<bool>()).prop_map(|(x, n)| if n { -x } else { x });
    prop::collection::vec((c.clone(), c), 1..8)
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn frames_round_trip_bezier_points(c in bezier::<Point>(), f in prop::collection::vec(factor(), 2..8), k in frame_coefficients()) {
        check_frames(&c, c.elements().collect(), RationalBezier::from_frames,
            |v| RationalBezier::try_new(v).unwrap(), &f, &k)?;
    }

    #[test]
    fn frames_round_trip_bezier_planes(c in bezier::<Plane>(), f in prop::collection::vec(factor(), 2..8), k in frame_coefficients()) {
        check_frames(&c, c.elements().collect(), RationalBezier::from_frames,
            |v| RationalBezier::try_new(v).unwrap(), &f, &k)?;
    }

    #[test]
    fn frames_round_trip_bspline_points(c in bspline::<Point>(), f in prop::collection::vec(factor(), 2..8), k in frame_coefficients()) {
        let kv = c.knots().clone();
        check_frames(&c, c.elements().collect(), |e, f| RationalBSpline::from_frames(kv.clone(), e, f),
            |v| RationalBSpline::try_new(kv.clone(), v).unwrap(), &f, &k)?;
    }

    #[test]
    fn frames_round_trip_bspline_planes(c in bspline::<Plane>(), f in prop::collection::vec(factor(), 2..8), k in frame_coefficients()) {
        let kv = c.knots().clone();
        check_frames(&c, c.elements().collect(), |e, f| RationalBSpline::from_frames(kv.clone(), e, f),
            |v| RationalBSpline::try_new(kv.clone(), v).unwrap(), &f, &k)?;
    }
}

// ---------------------------------------------------------------------------
// Projective invariance
// ---------------------------------------------------------------------------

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
    #![proptest_config(config())]

    #[test]
    fn projective_invariance_bezier_points(c in bezier::<Point>(), map in projectivity(), h in plane()) {
        check_invariance(&c, &c.transformed(&map)?, &map, h)?;
    }

    #[test]
    fn projective_invariance_bezier_planes(c in bezier::<Plane>(), map in projectivity(), h in point()) {
        check_invariance(&c, &c.transformed(&map)?, &map, h)?;
    }

    #[test]
    fn projective_invariance_bspline_points(c in bspline::<Point>(), map in projectivity(), h in plane()) {
        check_invariance(&c, &c.transformed(&map)?, &map, h)?;
    }

    #[test]
    fn projective_invariance_bspline_planes(c in bspline::<Plane>(), map in projectivity(), h in point()) {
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

// ---------------------------------------------------------------------------
// Variation diminishing, roots and sign changes
// ---------------------------------------------------------------------------

/// Root residual tolerance, relative to ‖H‖·scale: a simple root is
/// located to a few ulps of t (|t| ≤ ~20 here), so |H·C(r)| ≤ |f′|·δ plus
/// evaluation rounding ≤ (2m/L)·1e-14 + 10ε ≲ 1e-12; a multiple root is
/// located to ~√ε but f is flat there (|f| ≲ f″·ε). 1e-11 leaves a margin.
const TOL_ROOT: f64 = 1e-11;

/// The number of roots of H·C(t) strictly inside the domain is at most the
/// number of sign changes of H·Dᵢ (projective variation diminishing
/// property); every reported root is a root; the roots are sorted, in the
/// domain; and every sign change of H·C on a fine grid brackets a root.
fn check_variation_diminishing<C: RationalCurve>(
    c: &C,
    h: <C::Element as Element>::Dual,
) -> Result<Vec<f64>, TestCaseError> {
    let hv = h.vector();
    let scale = hv.length() * c.scale();
    // f ≡ 0 on a span needs H incident with a whole piece: not for random data.
    let roots = c
        .roots(h)
        .ok_or_else(|| fail("roots reported f ≡ 0 for a random dual element"))?;
    let (a, b) = c.domain();
    prop_assert!(roots.windows(2).all(|w| w[0] < w[1]), "unsorted {roots:?}");
    prop_assert!(
        roots.iter().all(|&r| r >= a && r <= b),
        "outside the domain {roots:?}"
    );
    let inner = roots.iter().filter(|&&r| r > a && r < b).count();
    let changes = c.sign_changes(h);
    prop_assert!(
        inner <= changes,
        "{inner} roots {roots:?} inside the domain but {changes} sign changes"
    );
    for &r in &roots {
        let f = hv.dot(c.eval_homogeneous(r)?);
        prop_assert!(
            f.abs() <= TOL_ROOT * scale,
            "H·C({r}) = {f:e} is not a root"
        );
    }
    // Grid: a strict sign change between samples (both values clearly
    // non-zero) contains a root, which must have been reported.
    let n = 400;
    // (clamped: a + (b − a)·1 may round past b)
    let ts: Vec<f64> = (0..=n)
        .map(|i| (a + (b - a) * i as f64 / n as f64).min(b))
        .collect();
    let fs: Vec<f64> = ts
        .iter()
        .map(|&t| hv.dot(c.eval_homogeneous(t).unwrap()))
        .collect();
    for i in 0..n {
        let clear = 1e-9 * scale;
        if fs[i].abs() > clear && fs[i + 1].abs() > clear && (fs[i] > 0.0) != (fs[i + 1] > 0.0) {
            prop_assert!(
                roots.iter().any(|&r| r >= ts[i] && r <= ts[i + 1]),
                "sign change of H·C in [{}, {}] but roots {roots:?}",
                ts[i],
                ts[i + 1]
            );
        }
    }
    Ok(roots)
}

/// A dual element through the curve element C(t₀) must give a root at t₀.
/// H is a random vector made orthogonal to C(t₀). Conditioning: only when
/// |f′(t₀)| ≥ 1e-3·‖H‖·scale (a transversal intersection) is the root
/// determined to |f(t₀)|/|f′| ≲ 10ε/1e-3 ≈ 2e-12; tangential contact is
/// skipped legitimately. The root must then be found within 1e-9.
fn check_root_through_curve<C: RationalCurve>(
    c: &C,
    raw: DVec4,
    s: f64,
) -> Result<(), TestCaseError> {
    let (a, b) = c.domain();
    let t0 = a + s * (b - a);
    let mut d = [DVec4::ZERO; 2];
    c.derivatives_into(t0, &mut d)?;
    prop_assume!(d[0].length() >= 0.1 * c.scale()); // not near a base point
    let p = unit(d[0]);
    let hv = raw - raw.dot(p) * p;
    prop_assume!(hv.length() >= 0.1); // raw not nearly ∥ C(t₀)
    let slope = hv.dot(d[1]).abs();
    prop_assume!(slope >= 1e-3 * hv.length() * c.scale());
    let h = <C::Element as Element>::Dual::try_from_vector(hv)?;
    let roots = check_variation_diminishing(c, h)?;
    prop_assert!(
        roots.iter().any(|&r| (r - t0).abs() <= 1e-9),
        "root at t₀ = {t0} not found in {roots:?}"
    );
    Ok(())
}

/// A curve inside the dual element H (a point curve in a plane, a
/// developable whose tangent planes all pass through a point): H·C ≡ 0 and
/// `roots` says so with `None`.
fn check_roots_identically_zero<E: Element>(
    control: Vec<DVec4>,
    raw: DVec4,
    build: impl Fn(Vec<DVec4>) -> Option<Box<dyn RationalCurve<Element = E>>>,
) -> Result<(), TestCaseError> {
    let h = unit(raw);
    let projected: Vec<DVec4> = control.iter().map(|&v| v - v.dot(h) * h).collect();
    prop_assume!(projected.iter().all(|v| v.length() >= 0.1)); // keep valid elements
    let Some(curve) = build(projected) else {
        return Err(fail("curve rejected"));
    };
    let dual = E::Dual::try_from_vector(h)?;
    prop_assert!(
        curve.roots(dual).is_none(),
        "expected None, got {:?}",
        curve.roots(dual)
    );
    prop_assert_eq!(curve.sign_changes(dual), 0);
    Ok(())
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn variation_diminishing_bezier_points(c in bezier::<Point>(), h in plane()) {
        check_variation_diminishing(&c, h)?;
    }

    #[test]
    fn variation_diminishing_bezier_planes(c in bezier::<Plane>(), h in point()) {
        check_variation_diminishing(&c, h)?;
    }

    #[test]
    fn variation_diminishing_bspline_points(c in bspline::<Point>(), h in plane()) {
        check_variation_diminishing(&c, h)?;
    }

    #[test]
    fn variation_diminishing_bspline_planes(c in bspline::<Plane>(), h in point()) {
        check_variation_diminishing(&c, h)?;
    }

    #[test]
    fn root_through_a_curve_point_bezier(c in bezier::<Point>(), u in bezier::<Plane>(), raw in homogeneous(), s in 0.02f64..0.98) {
        check_root_through_curve(&c, raw, s)?;
        check_root_through_curve(&u, raw, s)?;
    }

    #[test]
    fn root_through_a_curve_point_bspline_points(c in bspline::<Point>(), raw in homogeneous(), s in 0.02f64..0.98) {
        check_root_through_curve(&c, raw, s)?;
    }

    #[test]
    fn root_through_a_curve_point_bspline_planes(c in bspline::<Plane>(), raw in homogeneous(), s in 0.02f64..0.98) {
        check_root_through_curve(&c, raw, s)?;
    }

    #[test]
    fn roots_of_a_curve_inside_the_dual_element(c in bspline::<Point>(), u in bezier::<Plane>(), raw in homogeneous()) {
        let kv = c.knots().clone();
        check_roots_identically_zero::<Point>(c.control_vectors().to_vec(), raw, |v| {
            RationalBSpline::<Point>::try_new(kv.clone(), v).ok().map(|c| Box::new(c) as _)
        })?;
        check_roots_identically_zero::<Plane>(u.control_vectors().to_vec(), raw, |v| {
            RationalBezier::<Plane>::try_new(v).ok().map(|c| Box::new(c) as _)
        })?;
    }
}

// ---------------------------------------------------------------------------
// Osculating conics and osculating quadratic cones
// ---------------------------------------------------------------------------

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
        return Ok(()); // no conic for degree 1: an error, tested in robustness.rs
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
    #![proptest_config(config())]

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
// Negative controls: the checks above can fail
// ---------------------------------------------------------------------------

fn is_failure(r: Result<(), TestCaseError>) -> bool {
    matches!(r, Err(TestCaseError::Fail(_)))
}

fn sample_cubic() -> RationalBezier<Point> {
    RationalBezier::try_new(vec![
        DVec4::new(0.0, 0.0, 0.0, 1.0),
        DVec4::new(2.0, 0.5, 0.0, 2.0),
        DVec4::new(1.0, 2.0, 0.5, 0.5),
        DVec4::new(2.0, 3.0, 1.0, 1.0),
    ])
    .unwrap()
}

/// The contact check rejects the conic B₀, B₁, B₂ (factor 1 instead of
/// 2(m−1)/m = 4/3): same point, tangent and osculating plane, wrong
/// curvature. It accepts the library's conic.
#[test]
fn contact_check_detects_a_wrong_conic() {
    let c = sample_cubic();
    let b = c.control_vectors();
    let wrong = RationalBezier::<Point>::try_new(vec![b[0], b[1], b[2]]).unwrap();
    let u = derivs3(&c, 0.0).unwrap();
    assert!(is_failure(check_contact(
        u,
        derivs3(&wrong, 0.0).unwrap(),
        "wrong"
    )));
    let right = c.osculating_conic_at_start().unwrap();
    assert!(check_contact(u, derivs3(&right, 0.0).unwrap(), "right").is_ok());
}

/// `assert_same_curve` notices a change of one weight by 1e-6, and a
/// curve rescaled piecewise (not by one common factor).
#[test]
fn same_curve_check_detects_small_changes() {
    let c = sample_cubic();
    let mut v = c.control_vectors().to_vec();
    v[1] *= 1.0 + 1e-6;
    let d = RationalBezier::<Point>::try_new(v).unwrap();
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
        RationalBezier::<Point>::try_new(c.control_vectors().iter().map(|&x| -3.0 * x).collect())
            .unwrap();
    assert!(assert_same_curve(&c, &scaled, &ts, |x| x, TOL_SAME, "factor").is_ok());
    let f: Vec<DVec4> = ts.iter().map(|&t| c.eval_homogeneous(t).unwrap()).collect();
    let g: Vec<DVec4> = ts
        .iter()
        .zip(&f)
        .map(|(&t, &x)| if t < 0.5 { x } else { 2.0 * x })
        .collect();
    assert!(assert_common_factor(&f, &g, c.scale(), 2.0 * c.scale(), TOL_SAME, "pieces").is_err());
}

/// A Bézier curve whose second derivative is off by a relative 1e-6: the
/// finite-difference check of the derivatives must catch it.
struct SkewedSecondDerivative(RationalBezier<Point>);

impl RationalCurve for SkewedSecondDerivative {
    type Element = Point;
    fn degree(&self) -> usize {
        self.0.degree()
    }
    fn domain(&self) -> (f64, f64) {
        self.0.domain()
    }
    fn control_vectors(&self) -> &[DVec4] {
        self.0.control_vectors()
    }
    fn derivatives_into(&self, t: f64, out: &mut [DVec4]) -> Result<(), developable::Error> {
        self.0.derivatives_into(t, out)?;
        if let Some(d2) = out.get_mut(2) {
            *d2 *= 1.0 + 1e-6;
        }
        Ok(())
    }
    fn level_into(&self, t: f64, r: usize, out: &mut [DVec4]) -> Result<usize, developable::Error> {
        self.0.level_into(t, r, out)
    }
    fn visit_bezier_pieces(&self, visit: &mut dyn FnMut(f64, f64, &[DVec4])) {
        self.0.visit_bezier_pieces(visit)
    }
}

#[test]
fn derivative_check_detects_a_wrong_derivative() {
    assert!(check_derivatives(&sample_cubic()).is_ok());
    assert!(is_failure(check_derivatives(&SkewedSecondDerivative(
        sample_cubic()
    ))));
}
