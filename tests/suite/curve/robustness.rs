//! Robustness of knot vectors and curves: bad input gives an `Err` (or
//! `None`), never a panic, and no silent NaN.
//!
//! * Explicit cases for every public constructor and evaluator of knot
//!   vectors and curves: NaN/∞ coordinates, zero vectors, decreasing knots,
//!   wrong counts, degree 0 and beyond `MAX_DEGREE`, parameters outside the
//!   domain (NaN included), degenerate geometry (base points, stationary
//!   points, coincident elements).
//! * Extreme but valid scales: results must not change when the control
//!   vectors or the dual element are multiplied by 10^±200; tiny knot spans
//!   and overflowing derivatives give errors, not infinities.

use developable::{
    DualBezier, Element, Error, KnotVector, MAX_DEGREE, Plane, PlaneCurve, Point, PointCurve,
    RationalBSpline, RationalBezier, RationalCurve, bernstein,
};
use glam::{DVec3, DVec4};

use crate::support::{INF, NAN, SCALES, bad_vectors, sample_bezier, sample_bspline};

/// Bad parameters for a curve on [0, 1].
const BAD_PARAMETERS: [f64; 7] = [NAN, INF, -INF, -0.1, 1.1, -1e300, 1e300];

// ---------------------------------------------------------------------------
// Knot vectors
// ---------------------------------------------------------------------------

#[test]
fn knot_vector_rejects_bad_input() {
    let ok = vec![0., 0., 0., 1., 2., 2., 2.];
    assert!(KnotVector::new(2, ok.clone()).is_ok());
    for bad in [NAN, INF, -INF] {
        for i in 0..ok.len() {
            let mut k = ok.clone();
            k[i] = bad;
            assert!(
                matches!(KnotVector::new(2, k.clone()), Err(Error::NonFinite { .. })),
                "{k:?}"
            );
        }
    }
    assert!(matches!(
        KnotVector::new(2, vec![0., 0., 0., 2., 1., 2., 2.]),
        Err(Error::KnotsDecreasing { index: 4, .. })
    ));
    assert!(matches!(
        KnotVector::new(0, vec![0., 0., 1., 1.]),
        Err(Error::Degree { .. })
    ));
    assert!(matches!(
        KnotVector::new(MAX_DEGREE + 1, vec![0.0; 2 * MAX_DEGREE + 4]),
        Err(Error::Degree { .. })
    ));
    assert!(matches!(
        KnotVector::new(2, vec![0., 0., 1., 1.]),
        Err(Error::TooFew { .. })
    ));
    assert!(matches!(
        KnotVector::new(1, vec![]),
        Err(Error::TooFew { .. })
    ));
    assert!(matches!(
        KnotVector::new(2, vec![0., 0., 0., 0., 1., 1., 1.]),
        Err(Error::KnotMultiplicity { .. })
    ));
    assert!(matches!(
        KnotVector::new(2, vec![0., 0., 0., 1., 1., 1., 2., 2., 2.]),
        Err(Error::KnotMultiplicity { .. })
    ));
    assert!(KnotVector::new(2, vec![1.0; 6]).is_err()); // empty domain
    assert!(matches!(
        KnotVector::new(2, vec![0., 1., 2., 2., 3., 4., 5.]),
        Err(Error::EmptyEndSpan { .. })
    ));
    assert!(KnotVector::clamped_uniform(0, 3).is_err());
    assert!(KnotVector::clamped_uniform(2, 2).is_err());
    assert!(KnotVector::clamped_uniform(MAX_DEGREE + 1, 40).is_err());
    assert!(KnotVector::bezier(0).is_err());
    assert!(KnotVector::bezier(MAX_DEGREE + 1).is_err());
}

#[test]
fn knot_vector_queries_reject_bad_parameters() {
    let kv = KnotVector::new(2, vec![0., 0., 0., 1., 2., 2., 2.]).unwrap();
    let mut n = [0.0; 3];
    for t in [NAN, INF, -INF, -0.5, 2.5] {
        assert!(
            matches!(kv.span(t), Err(Error::ParameterOutOfDomain { .. })),
            "{t}"
        );
        assert!(kv.basis(t, &mut n).is_err(), "{t}");
        assert!(kv.basis_function(0, t).is_err(), "{t}");
    }
    assert!(matches!(
        kv.basis(0.5, &mut [0.0; 2]),
        Err(Error::BufferLength { .. })
    ));
    assert!(kv.basis_function(kv.control_count(), 0.5).is_err());
    assert!(kv.basis_function(usize::MAX, 0.5).is_err());
    assert_eq!(kv.multiplicity(NAN), 0);
}

/// Regression test from the independent review (formerly in
/// `tests/review_regressions.rs`): degrees and counts near `usize::MAX` are
/// errors, not aborts (allocation or arithmetic overflow).
#[test]
fn huge_degrees_and_counts_are_errors_not_aborts() {
    assert!(KnotVector::clamped_uniform(usize::MAX, 3).is_err());
    assert!(KnotVector::bezier(usize::MAX).is_err());
    assert!(KnotVector::bezier(1 << 40).is_err());
    assert!(KnotVector::clamped_uniform(1 << 40, (1 << 40) + 1).is_err());
}

// ---------------------------------------------------------------------------
// Curves: constructors
// ---------------------------------------------------------------------------

fn check_bezier_constructors<E: Element>() {
    assert!(RationalBezier::<E>::new(vec![]).is_err());
    assert!(matches!(
        RationalBezier::<E>::new(vec![DVec4::W]),
        Err(Error::TooFew {
            min: 2,
            found: 1,
            ..
        })
    ));
    assert!(matches!(
        RationalBezier::<E>::new(vec![DVec4::W; MAX_DEGREE + 2]),
        Err(Error::Degree { .. })
    ));
    assert!(RationalBezier::<E>::new(vec![DVec4::W; MAX_DEGREE + 1]).is_ok());
    for bad in bad_vectors() {
        for i in 0..3 {
            let mut v = vec![DVec4::W, DVec4::X, DVec4::Y];
            v[i] = bad;
            assert!(RationalBezier::<E>::new(v).is_err(), "{bad} at {i}");
        }
    }
    assert!(RationalBezier::<E>::from_elements(&[]).is_err());
    let e = E::from_vector(DVec4::W).unwrap();
    assert!(RationalBezier::<E>::from_elements(&[e]).is_err());
}

fn check_bspline_constructors<E: Element>() {
    let kv = KnotVector::clamped_uniform(2, 4).unwrap();
    assert!(matches!(
        RationalBSpline::<E>::new(kv.clone(), vec![DVec4::W; 3]),
        Err(Error::Count { .. })
    ));
    assert!(RationalBSpline::<E>::new(kv.clone(), vec![DVec4::W; 5]).is_err());
    assert!(RationalBSpline::<E>::new(kv.clone(), vec![]).is_err());
    for bad in bad_vectors() {
        let mut v = vec![DVec4::W; 4];
        v[2] = bad;
        assert!(RationalBSpline::<E>::new(kv.clone(), v).is_err(), "{bad}");
    }
    let e = E::from_vector(DVec4::W).unwrap();
    assert!(RationalBSpline::<E>::from_elements(kv.clone(), &[e; 3]).is_err());
}

/// Frames: count mismatch, too few elements, a frame off its leg, a frame
/// at an end of its leg, two coincident consecutive elements.
fn check_frame_errors<E: Element>() {
    let el = |v: DVec4| E::from_vector(v).unwrap();
    let (a, b, c) = (
        el(DVec4::W),
        el(DVec4::new(1.0, 0.0, 0.0, 1.0)),
        el(DVec4::new(1.0, 1.0, 0.0, 1.0)),
    );
    let f = el(DVec4::new(1.0, 0.0, 0.0, 2.0));
    assert!(matches!(
        RationalBezier::from_frames(&[a, b, c], &[f]),
        Err(Error::Count { .. })
    ));
    assert!(matches!(
        RationalBezier::from_frames(&[a], &[]),
        Err(Error::TooFew { .. })
    ));
    assert!(RationalBezier::<E>::from_frames(&[], &[]).is_err());
    assert!(matches!(
        RationalBezier::from_frames(&[a, b], &[c]),
        Err(Error::FrameOffLeg { index: 0, .. })
    ));
    assert!(matches!(
        RationalBezier::from_frames(&[a, b], &[b]),
        Err(Error::FrameAtEndpoint { index: 0 })
    ));
    assert!(matches!(
        RationalBezier::from_frames(&[a, a], &[b]),
        Err(Error::CoincidentElements { index: 0 })
    ));
    let scaled_a = el(-5.0 * DVec4::W);
    assert!(matches!(
        RationalBezier::from_frames(&[a, scaled_a], &[f]),
        Err(Error::CoincidentElements { index: 0 })
    ));
    let kv = KnotVector::clamped_uniform(1, 3).unwrap();
    assert!(RationalBSpline::from_frames(kv.clone(), &[a, b], &[f]).is_err());
    assert!(RationalBSpline::from_frames(kv.clone(), &[a, b, c], &[f]).is_err());
    assert!(matches!(
        RationalBSpline::from_frames(kv, &[a, b, c], &[f, a]),
        Err(Error::FrameOffLeg { index: 1, .. })
    ));
}

#[test]
fn curve_constructors_reject_bad_input() {
    check_bezier_constructors::<Point>();
    check_bezier_constructors::<Plane>();
    check_bspline_constructors::<Point>();
    check_bspline_constructors::<Plane>();
    check_frame_errors::<Point>();
    check_frame_errors::<Plane>();
    let pts = [DVec3::ZERO, DVec3::X, DVec3::Y];
    assert!(matches!(
        RationalBezier::from_weighted(&pts, &[1.0, 1.0]),
        Err(Error::Count { .. })
    ));
    assert!(RationalBezier::from_weighted(&pts, &[1.0, 0.0, 1.0]).is_err());
    assert!(RationalBezier::from_weighted(&pts, &[1.0, NAN, 1.0]).is_err());
    assert!(RationalBezier::from_weighted(&[DVec3::ZERO, DVec3::splat(INF)], &[1.0, 1.0]).is_err());
    assert!(RationalBezier::from_weighted(&[], &[]).is_err());
    let kv = KnotVector::clamped_uniform(1, 3).unwrap();
    assert!(RationalBSpline::from_weighted(kv.clone(), &pts, &[1.0; 2]).is_err());
    assert!(RationalBSpline::from_weighted(kv.clone(), &pts[..2], &[1.0; 2]).is_err());
    assert!(RationalBSpline::from_weighted(kv, &pts, &[1.0, INF, 1.0]).is_err());
}

// ---------------------------------------------------------------------------
// Curves: evaluators and operations
// ---------------------------------------------------------------------------

fn check_bad_parameters<C: RationalCurve>(c: &C) {
    let (a, b) = c.domain();
    let m = c.degree();
    let mut ts = vec![
        NAN,
        INF,
        -INF,
        a - 1e-9 * (b - a).max(1.0),
        b + 1e-9 * (b - a).max(1.0),
    ];
    ts.extend(
        BAD_PARAMETERS
            .iter()
            .map(|&x| if x.is_finite() { a + (b - a) * x } else { x }),
    );
    for t in ts {
        assert!(
            matches!(
                c.eval_homogeneous(t),
                Err(Error::ParameterOutOfDomain { .. })
            ),
            "{t}"
        );
        assert!(c.eval(t).is_err(), "{t}");
        assert!(c.derivatives_into(t, &mut [DVec4::ZERO; 3]).is_err(), "{t}");
        assert!(
            c.derivatives_into(t, &mut []).is_err(),
            "{t} (empty buffer)"
        );
        assert!(c.derivative(t, 1).is_err(), "{t}");
        assert!(c.derivative(t, 1000).is_err(), "{t} (high order)");
        assert!(c.level(t, 0).is_err(), "{t}");
        assert!(
            c.level_into(t, 0, &mut [DVec4::ZERO; MAX_DEGREE + 1])
                .is_err(),
            "{t}"
        );
        assert!(c.penultimate(t).is_err(), "{t}");
        assert!(c.antepenultimate(t).is_err(), "{t}");
        assert!(
            c.eval_many(&[0.5 * (a + b), t], &mut [DVec4::ZERO; 2])
                .is_err(),
            "{t}"
        );
    }
    let mid = 0.5 * (a + b);
    assert!(matches!(
        c.level(mid, m + 1),
        Err(Error::LevelOutOfRange { .. })
    ));
    assert!(c.level(mid, usize::MAX).is_err());
    assert!(matches!(
        c.level_into(mid, 0, &mut [DVec4::ZERO; 1]),
        Err(Error::BufferLength { .. })
    ));
    assert!(matches!(
        c.eval_many(&[mid; 3], &mut [DVec4::ZERO; 2]),
        Err(Error::BufferLength { .. })
    ));
    assert!(c.frame(usize::MAX).is_none());
    assert!(c.frame(c.control_vectors().len() - 1).is_none());
}

fn check_bezier_operations<E: Element>(c: &RationalBezier<E>) {
    check_bad_parameters(c);
    for t in [0.0, 1.0, -0.0, NAN, INF, -0.5, 1.5] {
        assert!(c.split(t).is_err(), "split({t})");
    }
    for (a, b) in [
        (0.3, 0.3),
        (NAN, 1.0),
        (0.0, NAN),
        (-0.1, 1.0),
        (0.0, 1.1),
        (INF, 0.0),
    ] {
        assert!(c.segment(a, b).is_err(), "segment({a}, {b})");
    }
    for t in [NAN, -0.1, 1.1, INF] {
        assert!(c.osculating_conic(t).is_err(), "osculating_conic({t})");
    }
    let top = RationalBezier::<E>::new(vec![DVec4::W; MAX_DEGREE + 1]).unwrap();
    assert!(matches!(top.elevated(), Err(Error::Degree { .. })));
    let line = RationalBezier::<E>::new(vec![DVec4::W, DVec4::X]).unwrap();
    assert!(line.osculating_conic_at_start().is_err());
    assert!(line.osculating_conic_at_end().is_err());
    assert!(line.osculating_conic(0.5).is_err());
    assert!(matches!(
        line.antepenultimate(0.5),
        Err(Error::Degree { .. })
    ));
}

fn check_bspline_operations<E: Element>(c: &RationalBSpline<E>) {
    check_bad_parameters(c);
    let (a, b) = c.domain();
    for t in [NAN, INF, a - 1.0, b + 1.0] {
        assert!(c.insert_knot(t).is_err(), "insert_knot({t})");
        assert!(c.refine(&[0.5 * (a + b), t]).is_err(), "refine([…, {t}])");
        assert!(c.split(t).is_err(), "split({t})");
        assert!(c.osculating_conic(t).is_err(), "osculating_conic({t})");
    }
    assert!(c.split(a).is_err() && c.split(b).is_err());
    // A knot of full multiplicity cannot be inserted again.
    let m = c.degree();
    let mut d = c.clone();
    let mid = c.knots().knots()[m + 1];
    while d.knots().multiplicity(mid) < m {
        d = d.insert_knot(mid).unwrap();
    }
    assert!(matches!(
        d.insert_knot(mid),
        Err(Error::KnotMultiplicity { .. })
    ));
    for (p, q) in [
        (a, a),
        (b, a),
        (NAN, b),
        (a, NAN),
        (a - 1.0, b),
        (a, b + 1.0),
    ] {
        assert!(c.segment(p, q).is_err(), "segment({p}, {q})");
    }
    for (p, q) in [
        (1.0, 1.0),
        (2.0, 1.0),
        (NAN, 1.0),
        (0.0, NAN),
        (0.0, INF),
        (-INF, 0.0),
        (-1e308, 1e308),
    ] {
        assert!(
            c.reparameterized(p, q).is_err(),
            "reparameterized({p}, {q})"
        );
    }
    let kv = KnotVector::clamped_uniform(MAX_DEGREE, MAX_DEGREE + 1).unwrap();
    let top = RationalBSpline::<E>::new(kv, vec![DVec4::W; MAX_DEGREE + 1]).unwrap();
    assert!(matches!(top.elevated(), Err(Error::Degree { .. })));
    let kv = KnotVector::clamped_uniform(1, 3).unwrap();
    let polyline = RationalBSpline::<E>::new(kv, vec![DVec4::W, DVec4::X, DVec4::Y]).unwrap();
    assert!(polyline.osculating_conic(0.5).is_err());
    assert!(RationalBSpline::<E>::from_bezier_pieces(c.knots().clone(), &[]).is_err());
}

fn check_point_curve_parameters<C: PointCurve>(c: &C) {
    let (a, b) = c.domain();
    for t in [NAN, INF, -INF, a - 1.0, b + 1.0] {
        assert!(c.point(t).is_err(), "point({t})");
        assert!(
            c.cartesian_derivatives(t).is_err(),
            "cartesian_derivatives({t})"
        );
        assert!(c.curvature(t).is_err(), "curvature({t})");
        assert!(c.torsion(t).is_err(), "torsion({t})");
        assert!(c.tangent_line(t).is_err(), "tangent_line({t})");
        assert!(c.osculating_plane(t).is_err(), "osculating_plane({t})");
    }
}

fn check_plane_curve_parameters<C: PlaneCurve>(c: &C) {
    let (a, b) = c.domain();
    for t in [NAN, INF, -INF, a - 1.0, b + 1.0] {
        assert!(c.tangent_plane(t).is_err(), "tangent_plane({t})");
        assert!(c.generator(t).is_err(), "generator({t})");
        assert!(c.regression_point(t).is_err(), "regression_point({t})");
    }
}

#[test]
fn curve_evaluators_reject_bad_parameters() {
    check_bezier_operations(&sample_bezier::<Point>());
    check_bezier_operations(&sample_bezier::<Plane>());
    check_bspline_operations(&sample_bspline::<Point>());
    check_bspline_operations(&sample_bspline::<Plane>());
    check_point_curve_parameters(&sample_bezier::<Point>());
    check_point_curve_parameters(&sample_bspline::<Point>());
    check_plane_curve_parameters(&sample_bezier::<Plane>());
    check_plane_curve_parameters(&sample_bspline::<Plane>());
}

#[test]
fn degenerate_curve_geometry_gives_errors() {
    // A base point: C(1/2) = 0.
    let c = RationalBezier::<Point>::new(vec![
        DVec4::new(1.0, 2.0, 0.0, 1.0),
        DVec4::new(-1.0, -2.0, 0.0, -1.0),
    ])
    .unwrap();
    assert!(matches!(c.eval(0.5), Err(Error::BasePoint { .. })));
    assert!(c.point(0.5).is_err() && c.curvature(0.5).is_err());
    let u = RationalBezier::<Plane>::new(vec![DVec4::X, -DVec4::X, DVec4::Y]).unwrap();
    let _ = u.split(0.5); // a base point at the split: any result, but no panic
    // A point at infinity: w(t) = 1 − 2t vanishes at 1/2.
    let c = RationalBezier::<Point>::new(vec![
        DVec4::new(0.0, 0.0, 0.0, 1.0),
        DVec4::new(1.0, 1.0, 0.0, -1.0),
    ])
    .unwrap();
    assert!(c.eval(0.5).unwrap().is_at_infinity());
    assert!(c.point(0.5).is_err());
    assert!(c.cartesian_derivatives(0.5).is_err());
    assert!(c.curvature(0.5).is_err() && c.torsion(0.5).is_err());
    // A stationary point: B₀ = B₁ gives C′(0) = 0.
    let c = RationalBezier::<Point>::new(vec![DVec4::W, DVec4::W, DVec4::new(1.0, 1.0, 0.0, 1.0)])
        .unwrap();
    assert!(c.curvature(0.0).is_err());
    assert!(c.tangent_line(0.0).is_err());
    // A straight line: no osculating plane, no torsion.
    let c = RationalBezier::<Point>::new(vec![
        DVec4::W,
        DVec4::new(1.0, 0.0, 0.0, 2.0),
        DVec4::new(3.0, 0.0, 0.0, 1.0),
    ])
    .unwrap();
    assert_eq!(c.curvature(0.3).unwrap(), 0.0);
    assert!(c.torsion(0.3).is_err());
    assert!(c.osculating_plane(0.3).is_err());
    let line = RationalBezier::<Point>::new(vec![DVec4::W, DVec4::X]).unwrap();
    assert!(line.osculating_plane(0.5).is_err());
    // Plane curves: a pencil (degree 1) has no point of regression; three
    // planes of one pencil share a line; coincident penultimate planes.
    let pencil = DualBezier::new(vec![DVec4::X, DVec4::Y]).unwrap();
    assert!(pencil.regression_point(0.5).is_err());
    let flat = DualBezier::new(vec![DVec4::X, DVec4::Y, DVec4::new(1.0, 1.0, 0.0, 0.0)]).unwrap();
    assert!(flat.regression_point(0.5).is_err());
    let cusp = DualBezier::new(vec![DVec4::X, DVec4::X, DVec4::Y]).unwrap();
    assert!(cusp.generator(0.0).is_err());
    for t in [NAN, 2.0] {
        assert!(flat.tangent_plane(t).is_err() && flat.generator(t).is_err());
        assert!(flat.regression_point(t).is_err());
    }
    // roots of a curve lying in the dual element: None, not an endless list.
    let c = RationalBezier::<Point>::new(vec![DVec4::W, DVec4::new(1.0, 1.0, 0.0, 1.0)]).unwrap();
    assert!(c.roots(Plane::XY).is_none());
}

// ---------------------------------------------------------------------------
// Extreme but valid scales (scale-free tolerances)
// ---------------------------------------------------------------------------

/// A curve is the same curve when all its control vectors are multiplied
/// by one factor; `eval` (base-point test ‖C(t)‖ ≤ τ·scale) and `roots`
/// (coefficients below τ·‖H‖·‖bᵢ‖ count as zero) are documented as
/// scale-free. Regression: for control vectors 1e200·(0,0,0,1),
/// 1e200·(1,0,0,1), `eval(0.5)` gave `Err(BasePoint)` because `scale()`
/// overflowed to ∞ (0 for 1e-200); `roots(1e200·H)` gave `None` ("f ≡ 0")
/// and `sign_changes` 0.
#[test]
fn curves_are_scale_free() {
    let c = sample_bezier::<Point>();
    let h = Plane::from_equation(0.3, -1.0, 0.5, 0.4).unwrap();
    let roots = c.roots(h).unwrap();
    assert!(!roots.is_empty(), "fixture must have roots");
    for s in SCALES {
        let scaled =
            RationalBezier::<Point>::new(c.control_vectors().iter().map(|&v| s * v).collect())
                .unwrap();
        for t in [0.0, 0.3, 1.0] {
            let p = scaled
                .eval(t)
                .unwrap_or_else(|e| panic!("λ = {s}, t = {t}: {e}"));
            assert!(p.coincides(c.eval(t).unwrap()), "λ = {s}, t = {t}");
        }
        assert!(
            scaled.scale().is_finite() && scaled.scale() > 0.0,
            "λ = {s}: scale {}",
            scaled.scale()
        );
        assert_eq!(scaled.sign_changes(h), c.sign_changes(h), "λ = {s}");
        let r = scaled
            .roots(h)
            .unwrap_or_else(|| panic!("λ = {s}: roots None"));
        assert_eq!(r.len(), roots.len(), "λ = {s}: {r:?} vs {roots:?}");
        let big_h = Plane::from_homogeneous(s * h.homogeneous()).unwrap();
        let r = c
            .roots(big_h)
            .unwrap_or_else(|| panic!("λ = {s}: roots None for λH"));
        assert_eq!(r.len(), roots.len(), "λ = {s}: {r:?} vs {roots:?}");
    }
}

/// `bernstein` is finite for every supported degree and errs beyond
/// `MAX_DEGREE` (where C(m, i) would overflow into ∞·0 = NaN) and for a
/// non-finite t.
#[test]
fn bernstein_within_the_supported_degrees_is_finite() {
    for m in 0..=MAX_DEGREE {
        for i in 0..=m {
            for t in [0.0, 1e-300, 0.5, 1.0 - 1e-16, 1.0] {
                assert!(bernstein(m, i, t).unwrap().is_finite(), "B_{i}^{m}({t})");
            }
        }
    }
    assert!(bernstein(1100, 550, 0.5).is_err());
    assert!(bernstein(usize::MAX, 3, 0.5).is_err());
    assert!(bernstein(3, 1, f64::NAN).is_err());
}

/// Knot vectors with a tiny (subnormal) span, e.g. {0, 5e-324, 1, 1}
/// (degree 1) and {0, 0, 0, 5e-324, 1, 1, 1} (degree 2): the basis would
/// divide by the span and give ∞·0 = NaN. Either the vector is rejected
/// (an `Err`) or every basis value is finite.
#[test]
fn subnormal_knot_spans_give_finite_basis() {
    if let Ok(kv) = KnotVector::new(1, vec![0.0, 5e-324, 1.0, 1.0]) {
        let n = kv.basis_function(0, 0.5).unwrap();
        assert!(n.is_finite(), "N₀(0.5) = {n}");
    }
    if let Ok(kv) = KnotVector::new(2, vec![0.0, 0.0, 0.0, 5e-324, 1.0, 1.0, 1.0]) {
        let mut out = [0.0; 3];
        if kv.basis(0.0, &mut out).is_ok() {
            assert!(out.iter().all(|x| x.is_finite()), "basis(0) = {out:?}");
        }
    }
}

/// A derivative whose value overflows must be an `Err`, not `Ok(∞/NaN)`:
/// degree 2 on the domain [0, 1e-150] with an interior knot at 1e-160
/// (span ratios 1e-10, so a valid vector); on the first span
/// C″ ~ 1/(1e-160·1e-150) = 1e310 is not representable. (Knots
/// {0, 0, 0, 1e-200, 1, 1, 1}, where `derivative(0.5e-200, 2)` used to
/// return `Ok(DVec4(-inf, 2e200, 0, inf))`, are now rejected as too short
/// a span.)
#[test]
fn overflowing_derivatives_are_errors() {
    let knots = [
        vec![0.0, 0.0, 0.0, 1e-200, 1.0, 1.0, 1.0],
        vec![0.0, 0.0, 0.0, 1e-160, 1e-150, 1e-150, 1e-150],
    ];
    for k in knots {
        let Ok(kv) = KnotVector::new(2, k.clone()) else {
            continue; // rejected: fine
        };
        let t = 0.5 * kv.knots()[3];
        let c = RationalBSpline::<Point>::new(kv, vec![DVec4::W, DVec4::X, DVec4::Y, DVec4::Z])
            .unwrap();
        let d = c.derivative(t, 2);
        assert!(d.as_ref().map_or(true, |v| v.is_finite()), "{k:?}: {d:?}");
        let mut out = [DVec4::ZERO; 3];
        if c.derivatives_into(t, &mut out).is_ok() {
            assert!(out.iter().all(|v| v.is_finite()), "{k:?}: {out:?}");
        }
        let cd = c.cartesian_derivatives(t);
        assert!(
            cd.as_ref()
                .map_or(true, |v| v.iter().all(|x| x.is_finite())),
            "{cd:?}"
        );
    }
}
