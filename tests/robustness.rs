//! Robustness: bad input gives an `Err` (or `None`), never a panic, and no
//! silent NaN.
//!
//! * Explicit cases for every public constructor and evaluator of the
//!   projective primitives, knot vectors and curves: NaN/∞ coordinates,
//!   zero vectors, decreasing knots, wrong counts, degree 0 and beyond
//!   `MAX_DEGREE`, parameters outside the domain (NaN included), degenerate
//!   geometry (base points, stationary points, coincident elements).
//! * Extreme but valid scales: homogeneous vectors are defined up to a
//!   factor and every tolerance is documented as scale-free, so results
//!   must not change when the input is multiplied by 10^±200.
//! * Proptests over arbitrary `f64` input (`proptest::num::f64::ANY`,
//!   NaN and infinities included) that call every public constructor and
//!   evaluator: they must return without panicking, and every `Ok`/`Some`
//!   value must be finite.

mod common;

use std::fmt::Debug;

use common::*;
use developable::{
    DualBezier, Element, Error, KnotVector, Level, Line, MAX_DEGREE, Plane, PlaneCurve, Point,
    PointCurve, Projectivity, RationalBSpline, RationalBezier, RationalCurve, bernstein,
    projective_distance, wedge,
};
use glam::{DMat4, DVec3, DVec4};
use proptest::prelude::*;

const NAN: f64 = f64::NAN;
const INF: f64 = f64::INFINITY;

/// Bad parameters for a curve on [0, 1].
const BAD_PARAMETERS: [f64; 7] = [NAN, INF, -INF, -0.1, 1.1, -1e300, 1e300];

fn bad_vectors() -> Vec<DVec4> {
    vec![
        DVec4::ZERO,
        DVec4::new(NAN, 0.0, 0.0, 1.0),
        DVec4::new(0.0, INF, 0.0, 1.0),
        DVec4::new(0.0, 0.0, 0.0, -INF),
        DVec4::splat(NAN),
    ]
}

fn p3(x: f64, y: f64, z: f64) -> Point {
    Point::from_cartesian(DVec3::new(x, y, z)).unwrap()
}

fn sample_bezier<E: Element>() -> RationalBezier<E> {
    RationalBezier::try_new(vec![
        DVec4::new(0.0, 0.0, 0.0, 1.0),
        DVec4::new(2.0, 0.5, 0.0, 2.0),
        DVec4::new(1.0, 2.0, 0.5, 0.5),
        DVec4::new(2.0, 3.0, 1.0, 1.0),
    ])
    .unwrap()
}

fn sample_bspline<E: Element>() -> RationalBSpline<E> {
    let kv = KnotVector::try_new(vec![0., 0., 0., 1., 2., 2., 3., 3., 3.], 2).unwrap();
    RationalBSpline::try_new(
        kv,
        vec![
            DVec4::new(0.0, 0.0, 0.0, 1.0),
            DVec4::new(2.0, 0.5, 0.0, 2.0),
            DVec4::new(1.0, 2.0, 0.5, 0.5),
            DVec4::new(2.0, 3.0, 1.0, 1.0),
            DVec4::new(-1.0, 1.0, 2.0, 1.5),
            DVec4::new(0.5, -1.0, 1.0, 1.0),
        ],
    )
    .unwrap()
}

// ---------------------------------------------------------------------------
// Projective primitives
// ---------------------------------------------------------------------------

#[test]
fn point_and_plane_constructors_reject_bad_vectors() {
    for v in bad_vectors() {
        assert!(Point::try_from_homogeneous(v).is_err(), "{v}");
        assert!(Plane::try_from_homogeneous(v).is_err(), "{v}");
        assert!(Plane::from_equation(v.x, v.y, v.z, v.w).is_err(), "{v}");
    }
    assert_eq!(
        Point::try_from_homogeneous(DVec4::ZERO),
        Err(Error::ZeroVector { index: 0 })
    );
    assert!(matches!(
        Point::try_from_homogeneous(DVec4::new(NAN, 0.0, 0.0, 1.0)),
        Err(Error::NonFinite { .. })
    ));
    for p in [
        DVec3::new(NAN, 0.0, 0.0),
        DVec3::new(0.0, INF, 0.0),
        DVec3::splat(-INF),
    ] {
        assert!(Point::from_cartesian(p).is_err());
        assert!(Point::from_weighted(p, 1.0).is_err());
        assert!(Point::from_weighted(p, 0.0).is_err()); // ∞·0 = NaN
        assert!(Point::at_infinity(p).is_err());
        assert!(Plane::from_point_normal(p, DVec3::Z).is_err());
        assert!(Plane::from_point_normal(DVec3::ZERO, p).is_err());
    }
    assert!(Point::from_weighted(DVec3::ONE, 0.0).is_err());
    assert!(Point::from_weighted(DVec3::ONE, NAN).is_err());
    assert!(Point::from_weighted(DVec3::ONE, INF).is_err());
    assert!(Point::from_weighted(DVec3::splat(1e300), 1e300).is_err()); // overflows to ∞
    assert!(Point::at_infinity(DVec3::ZERO).is_err());
    assert!(Plane::from_point_normal(DVec3::ONE, DVec3::ZERO).is_err());
    // d = −n·p overflows to −∞: an error, not an infinite plane.
    assert!(Plane::from_point_normal(DVec3::splat(1e308), DVec3::ONE).is_err());
}

#[test]
fn degenerate_geometry_gives_none() {
    let (a, b) = (p3(0.0, 0.0, 0.0), p3(1.0, 2.0, 3.0));
    let c = p3(2.0, 4.0, 6.0); // collinear with a, b
    assert!(Plane::through(a, b, c).is_none());
    assert!(wedge(a, b, c).is_none());
    assert!(wedge(a, a, b).is_none());
    let u = Plane::from_equation(1.0, 0.0, 0.0, -1.0).unwrap();
    let v = Plane::from_equation(0.0, 1.0, 0.0, 0.0).unwrap();
    let w = Plane::from_equation(1.0, 1.0, 0.0, -1.0).unwrap(); // same pencil as u, v
    assert!(Point::meet(u, v, w).is_none());
    assert!(Line::from_points(a, a).is_none());
    assert!(
        Line::from_points(
            b,
            Point::from_weighted(DVec3::new(1.0, 2.0, 3.0), -7.0).unwrap()
        )
        .is_none()
    );
    assert!(Line::from_planes(u, u).is_none());
    assert!(
        Line::from_planes(
            u,
            Plane::try_from_homogeneous(-3.0 * u.homogeneous()).unwrap()
        )
        .is_none()
    );
    for (d, m) in [
        (DVec3::ZERO, DVec3::ZERO),
        (DVec3::X, DVec3::X),
        (DVec3::new(NAN, 0.0, 0.0), DVec3::Y),
        (DVec3::X, DVec3::new(0.0, INF, 0.0)),
    ] {
        assert!(Line::from_plucker(d, m).is_none(), "({d}, {m})");
        assert!(Line::from_plane_coordinates(m, d).is_none(), "({m}, {d})");
    }
    let l = Line::from_points(a, b).unwrap();
    assert!(l.join(c).is_none()); // c on the line
    let h = Plane::through(a, b, p3(0.0, 1.0, 0.0)).unwrap();
    assert!(l.meet(h).is_none()); // the line lies in h
    assert!(l.meet_two(h, Plane::XY).is_none());
    assert!(Plane::AT_INFINITY.unit().is_none());
    assert!(Plane::AT_INFINITY.signed_distance(a).is_none());
    let far = Point::at_infinity(DVec3::X).unwrap();
    assert!(Plane::XY.signed_distance(far).is_none());
    assert!(far.to_cartesian().is_none() && far.with_unit_weight().is_none());
    assert!(far.distance(a).is_none() && a.distance(far).is_none());
    assert!(u.bisectors(u).is_none());
    assert!(u.bisectors(Plane::AT_INFINITY).is_none());
    // projective_distance: zero or non-finite input gives ∞ (documented).
    assert_eq!(projective_distance(DVec4::ZERO, DVec4::X), INF);
    assert_eq!(projective_distance(DVec4::X, DVec4::splat(NAN)), INF);
}

#[test]
fn projectivity_constructors_reject_bad_matrices() {
    let mut nan = DMat4::IDENTITY;
    nan.z_axis.y = NAN;
    let mut inf = DMat4::IDENTITY;
    inf.w_axis.w = INF;
    let singular = DMat4::from_cols(DVec4::X, DVec4::Y, DVec4::X + DVec4::Y, DVec4::W);
    let nearly = DMat4::from_cols(
        DVec4::X,
        DVec4::Y,
        DVec4::Z,
        DVec4::new(0.0, 0.0, 1.0, 1e-14),
    );
    for m in [
        nan,
        inf,
        DMat4::ZERO,
        singular,
        nearly,
        DMat4::from_diagonal(DVec4::new(1.0, 1.0, 0.0, 1.0)),
    ] {
        assert!(Projectivity::try_new(m).is_err(), "{m}");
    }
    assert!(matches!(
        Projectivity::try_new(singular),
        Err(Error::SingularMatrix { .. })
    ));
    for t in [DVec3::new(NAN, 0.0, 0.0), DVec3::splat(INF)] {
        assert!(Projectivity::translation(t).is_err());
        assert!(Projectivity::scale(t).is_err());
        assert!(Projectivity::rotation(t, 0.5).is_err());
    }
    // A translation by 1e300 is finite; if accepted, its images must be too.
    if let Ok(m) = Projectivity::translation(DVec3::splat(1e300)) {
        assert!(m.apply_point(Point::ORIGIN).homogeneous().is_finite());
    }
    assert!(Projectivity::scale(DVec3::new(1.0, 0.0, 2.0)).is_err());
    assert!(Projectivity::rotation(DVec3::ZERO, 0.5).is_err());
    for angle in [NAN, INF, -INF] {
        assert!(Projectivity::rotation(DVec3::Z, angle).is_err());
    }
}

// ---------------------------------------------------------------------------
// Knot vectors
// ---------------------------------------------------------------------------

#[test]
fn knot_vector_rejects_bad_input() {
    let ok = vec![0., 0., 0., 1., 2., 2., 2.];
    assert!(KnotVector::try_new(ok.clone(), 2).is_ok());
    for bad in [NAN, INF, -INF] {
        for i in 0..ok.len() {
            let mut k = ok.clone();
            k[i] = bad;
            assert!(
                matches!(
                    KnotVector::try_new(k.clone(), 2),
                    Err(Error::NonFinite { .. })
                ),
                "{k:?}"
            );
        }
    }
    assert!(matches!(
        KnotVector::try_new(vec![0., 0., 0., 2., 1., 2., 2.], 2),
        Err(Error::KnotsDecreasing { index: 4, .. })
    ));
    assert!(matches!(
        KnotVector::try_new(vec![0., 0., 1., 1.], 0),
        Err(Error::Degree { .. })
    ));
    assert!(matches!(
        KnotVector::try_new(vec![0.0; 2 * MAX_DEGREE + 4], MAX_DEGREE + 1),
        Err(Error::Degree { .. })
    ));
    assert!(matches!(
        KnotVector::try_new(vec![0., 0., 1., 1.], 2),
        Err(Error::Count { .. })
    ));
    assert!(matches!(
        KnotVector::try_new(vec![], 1),
        Err(Error::Count { .. })
    ));
    assert!(matches!(
        KnotVector::try_new(vec![0., 0., 0., 0., 1., 1., 1.], 2),
        Err(Error::KnotMultiplicity { .. })
    ));
    assert!(matches!(
        KnotVector::try_new(vec![0., 0., 0., 1., 1., 1., 2., 2., 2.], 2),
        Err(Error::KnotMultiplicity { .. })
    ));
    assert!(KnotVector::try_new(vec![1.0; 6], 2).is_err()); // empty domain
    assert!(matches!(
        KnotVector::try_new(vec![0., 1., 2., 2., 3., 4., 5.], 2),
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
    let kv = KnotVector::try_new(vec![0., 0., 0., 1., 2., 2., 2.], 2).unwrap();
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

// ---------------------------------------------------------------------------
// Curves: constructors
// ---------------------------------------------------------------------------

fn check_bezier_constructors<E: Element>() {
    assert!(RationalBezier::<E>::try_new(vec![]).is_err());
    assert!(matches!(
        RationalBezier::<E>::try_new(vec![DVec4::W]),
        Err(Error::Degree { .. })
    ));
    assert!(matches!(
        RationalBezier::<E>::try_new(vec![DVec4::W; MAX_DEGREE + 2]),
        Err(Error::Degree { .. })
    ));
    assert!(RationalBezier::<E>::try_new(vec![DVec4::W; MAX_DEGREE + 1]).is_ok());
    for bad in bad_vectors() {
        for i in 0..3 {
            let mut v = vec![DVec4::W, DVec4::X, DVec4::Y];
            v[i] = bad;
            assert!(RationalBezier::<E>::try_new(v).is_err(), "{bad} at {i}");
        }
    }
    assert!(RationalBezier::<E>::from_elements(&[]).is_err());
    let e = E::try_from_vector(DVec4::W).unwrap();
    assert!(RationalBezier::<E>::from_elements(&[e]).is_err());
}

fn check_bspline_constructors<E: Element>() {
    let kv = KnotVector::clamped_uniform(2, 4).unwrap();
    assert!(matches!(
        RationalBSpline::<E>::try_new(kv.clone(), vec![DVec4::W; 3]),
        Err(Error::Count { .. })
    ));
    assert!(RationalBSpline::<E>::try_new(kv.clone(), vec![DVec4::W; 5]).is_err());
    assert!(RationalBSpline::<E>::try_new(kv.clone(), vec![]).is_err());
    for bad in bad_vectors() {
        let mut v = vec![DVec4::W; 4];
        v[2] = bad;
        assert!(
            RationalBSpline::<E>::try_new(kv.clone(), v).is_err(),
            "{bad}"
        );
    }
    let e = E::try_from_vector(DVec4::W).unwrap();
    assert!(RationalBSpline::<E>::from_elements(kv.clone(), &[e; 3]).is_err());
}

/// Frames: count mismatch, too few elements, a frame off its leg, a frame
/// at an end of its leg, two coincident consecutive elements.
fn check_frame_errors<E: Element>() {
    let el = |v: DVec4| E::try_from_vector(v).unwrap();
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
        Err(Error::Count { .. })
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
    assert!(matches!(c.level(mid, m + 1), Err(Error::Degree { .. })));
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
    let top = RationalBezier::<E>::try_new(vec![DVec4::W; MAX_DEGREE + 1]).unwrap();
    assert!(matches!(top.elevated(), Err(Error::Degree { .. })));
    let line = RationalBezier::<E>::try_new(vec![DVec4::W, DVec4::X]).unwrap();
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
    let top = RationalBSpline::<E>::try_new(kv, vec![DVec4::W; MAX_DEGREE + 1]).unwrap();
    assert!(matches!(top.elevated(), Err(Error::Degree { .. })));
    let kv = KnotVector::clamped_uniform(1, 3).unwrap();
    let polyline = RationalBSpline::<E>::try_new(kv, vec![DVec4::W, DVec4::X, DVec4::Y]).unwrap();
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
    let c = RationalBezier::<Point>::try_new(vec![
        DVec4::new(1.0, 2.0, 0.0, 1.0),
        DVec4::new(-1.0, -2.0, 0.0, -1.0),
    ])
    .unwrap();
    assert!(matches!(c.eval(0.5), Err(Error::BasePoint { .. })));
    assert!(c.point(0.5).is_err() && c.curvature(0.5).is_err());
    let u = RationalBezier::<Plane>::try_new(vec![DVec4::X, -DVec4::X, DVec4::Y]).unwrap();
    let _ = u.split(0.5); // a base point at the split: any result, but no panic
    // A point at infinity: w(t) = 1 − 2t vanishes at 1/2.
    let c = RationalBezier::<Point>::try_new(vec![
        DVec4::new(0.0, 0.0, 0.0, 1.0),
        DVec4::new(1.0, 1.0, 0.0, -1.0),
    ])
    .unwrap();
    assert!(c.eval(0.5).unwrap().is_at_infinity());
    assert!(c.point(0.5).is_err());
    assert!(c.cartesian_derivatives(0.5).is_err());
    assert!(c.curvature(0.5).is_err() && c.torsion(0.5).is_err());
    // A stationary point: B₀ = B₁ gives C′(0) = 0.
    let c =
        RationalBezier::<Point>::try_new(vec![DVec4::W, DVec4::W, DVec4::new(1.0, 1.0, 0.0, 1.0)])
            .unwrap();
    assert!(c.curvature(0.0).is_err());
    assert!(c.tangent_line(0.0).is_err());
    // A straight line: no osculating plane, no torsion.
    let c = RationalBezier::<Point>::try_new(vec![
        DVec4::W,
        DVec4::new(1.0, 0.0, 0.0, 2.0),
        DVec4::new(3.0, 0.0, 0.0, 1.0),
    ])
    .unwrap();
    assert_eq!(c.curvature(0.3).unwrap(), 0.0);
    assert!(c.torsion(0.3).is_err());
    assert!(c.osculating_plane(0.3).is_err());
    let line = RationalBezier::<Point>::try_new(vec![DVec4::W, DVec4::X]).unwrap();
    assert!(line.osculating_plane(0.5).is_err());
    // Plane curves: a pencil (degree 1) has no point of regression; three
    // planes of one pencil share a line; coincident penultimate planes.
    let pencil = DualBezier::try_new(vec![DVec4::X, DVec4::Y]).unwrap();
    assert!(pencil.regression_point(0.5).is_err());
    let flat =
        DualBezier::try_new(vec![DVec4::X, DVec4::Y, DVec4::new(1.0, 1.0, 0.0, 0.0)]).unwrap();
    assert!(flat.regression_point(0.5).is_err());
    let cusp = DualBezier::try_new(vec![DVec4::X, DVec4::X, DVec4::Y]).unwrap();
    assert!(cusp.generator(0.0).is_err());
    for t in [NAN, 2.0] {
        assert!(flat.tangent_plane(t).is_err() && flat.generator(t).is_err());
        assert!(flat.regression_point(t).is_err());
    }
    // roots of a curve lying in the dual element: None, not an endless list.
    let c =
        RationalBezier::<Point>::try_new(vec![DVec4::W, DVec4::new(1.0, 1.0, 0.0, 1.0)]).unwrap();
    assert!(c.roots(Plane::XY).is_none());
}

// ---------------------------------------------------------------------------
// Extreme but valid scales (scale-free tolerances)
// ---------------------------------------------------------------------------

/// Scale factors far from 1: λ·(data of size ~1) is representable, but
/// ‖λv‖² or a product of three or four such norms is not — the range where
/// an implementation that does not rescale first breaks down.
const SCALES: [f64; 4] = [1e-200, 1e-160, 1e160, 1e200];

/// `coincides` is documented as scale-free: λX and X are the same element.
/// Regression: for X = (1, 2, 3, 4) and 1e200·X, computing ‖a‖ = √(a·a)
/// without rescaling overflows (or underflows to 0 for 1e-200), and
/// `projective_distance` returned ∞ ("zero or non-finite input"), so an
/// element did not even coincide with itself.
#[test]
fn coincides_is_scale_free() {
    let x = DVec4::new(1.0, 2.0, 3.0, 4.0);
    for s in SCALES {
        let (p, q) = (
            Point::try_from_homogeneous(x).unwrap(),
            Point::try_from_homogeneous(s * x).unwrap(),
        );
        assert!(
            p.coincides(q) && q.coincides(p) && q.coincides(q),
            "λ = {s}"
        );
        assert!(
            projective_distance(s * x, x) < 1e-15,
            "λ = {s}: {}",
            projective_distance(s * x, x)
        );
    }
}

/// `wedge` is documented with the scale-free test ‖K‖ ≤ τ·‖A‖‖B‖‖C‖; three
/// generic points scaled by 10^±200 must still span their plane.
/// Regression: the points (1,0,0,1), (0,1,0,1), (0,0,1,1) scaled by
/// 1e-200 (or by anything beyond ~1e±103): the 3×3 minors under/overflow
/// and `wedge` returned `None`.
#[test]
fn wedge_is_scale_free() {
    let (a, b, c) = (
        DVec4::new(1.0, 0.0, 0.0, 1.0),
        DVec4::new(0.0, 1.0, 0.0, 1.0),
        DVec4::new(0.0, 0.0, 1.0, 1.0),
    );
    let expected = Plane::from_equation(1.0, 1.0, 1.0, -1.0).unwrap();
    for s in SCALES {
        let p = |v: DVec4| Point::try_from_homogeneous(s * v).unwrap();
        let h = wedge(p(a), p(b), p(c)).unwrap_or_else(|| panic!("λ = {s}: None"));
        assert!(
            projective_distance(
                h.homogeneous() / h.homogeneous().abs().max_element(),
                expected.homogeneous()
            ) < 1e-15
        );
    }
}

/// `Projectivity::try_new` is documented with the scale-free test
/// |det M| ≤ τ·Π‖columnᵢ‖; λ·I is the identity map for every λ ≠ 0.
/// Regression: `Projectivity::try_new(DMat4::from_diagonal(DVec4::splat(1e-100)))`
/// returned `Err(SingularMatrix { scaled_det: 0.0 })` (det and Π‖colᵢ‖
/// underflow; likewise for 1e±80).
#[test]
fn projectivity_is_scale_free() {
    for s in [1e-100, 1e-80, 1e80, 1e100] {
        let m = DMat4::from_diagonal(DVec4::splat(s));
        let map = Projectivity::try_new(m).unwrap_or_else(|e| panic!("λ = {s}: {e}"));
        let p = p3(1.0, 2.0, 3.0);
        assert!(map.apply_point(p).coincides_within(p, 1e-15));
    }
}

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
            RationalBezier::<Point>::try_new(c.control_vectors().iter().map(|&v| s * v).collect())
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
        let big_h = Plane::try_from_homogeneous(s * h.homogeneous()).unwrap();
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
    if let Ok(kv) = KnotVector::try_new(vec![0.0, 5e-324, 1.0, 1.0], 1) {
        let n = kv.basis_function(0, 0.5).unwrap();
        assert!(n.is_finite(), "N₀(0.5) = {n}");
    }
    if let Ok(kv) = KnotVector::try_new(vec![0.0, 0.0, 0.0, 5e-324, 1.0, 1.0, 1.0], 2) {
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
        let Ok(kv) = KnotVector::try_new(k.clone(), 2) else {
            continue; // rejected: fine
        };
        let t = 0.5 * kv.knots()[3];
        let c = RationalBSpline::<Point>::try_new(kv, vec![DVec4::W, DVec4::X, DVec4::Y, DVec4::Z])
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

// ---------------------------------------------------------------------------
// Arbitrary input: no panic, no silent NaN
// ---------------------------------------------------------------------------

/// Values that must be finite when a function returns them successfully.
trait Finite {
    fn finite(&self) -> bool;
}

impl Finite for f64 {
    fn finite(&self) -> bool {
        self.is_finite()
    }
}
impl Finite for usize {
    fn finite(&self) -> bool {
        true
    }
}
impl Finite for () {
    fn finite(&self) -> bool {
        true
    }
}
impl Finite for DVec3 {
    fn finite(&self) -> bool {
        self.is_finite()
    }
}
impl Finite for DVec4 {
    fn finite(&self) -> bool {
        self.is_finite()
    }
}
impl Finite for Point {
    fn finite(&self) -> bool {
        self.homogeneous().is_finite() && self.homogeneous() != DVec4::ZERO
    }
}
impl Finite for Plane {
    fn finite(&self) -> bool {
        self.homogeneous().is_finite() && self.homogeneous() != DVec4::ZERO
    }
}
impl Finite for Line {
    fn finite(&self) -> bool {
        self.plucker().iter().all(|x| x.is_finite()) && self.plucker().iter().any(|&x| x != 0.0)
    }
}
impl Finite for Projectivity {
    fn finite(&self) -> bool {
        self.matrix().is_finite() && self.inverse_transpose().is_finite()
    }
}
impl Finite for KnotVector {
    fn finite(&self) -> bool {
        self.knots().iter().all(|x| x.is_finite())
    }
}
impl Finite for Level {
    fn finite(&self) -> bool {
        self.as_slice().iter().all(|v| v.is_finite())
    }
}
impl<E: Element> Finite for RationalBezier<E> {
    fn finite(&self) -> bool {
        self.control_vectors().iter().all(|v| v.is_finite())
    }
}
impl<E: Element> Finite for RationalBSpline<E> {
    fn finite(&self) -> bool {
        self.knots().finite() && self.control_vectors().iter().all(|v| v.is_finite())
    }
}
impl<T: Finite> Finite for Vec<T> {
    fn finite(&self) -> bool {
        self.iter().all(Finite::finite)
    }
}
impl<T: Finite, const N: usize> Finite for [T; N] {
    fn finite(&self) -> bool {
        self.iter().all(Finite::finite)
    }
}
impl<A: Finite, B: Finite> Finite for (A, B) {
    fn finite(&self) -> bool {
        self.0.finite() && self.1.finite()
    }
}
impl<A: Finite, B: Finite, C: Finite> Finite for (A, B, C) {
    fn finite(&self) -> bool {
        self.0.finite() && self.1.finite() && self.2.finite()
    }
}

/// Records every successful result that is not finite.
#[derive(Default)]
struct Audit {
    strict: bool,
    violations: Vec<String>,
}

impl Audit {
    fn value<T: Finite + Debug>(&mut self, what: &str, v: T) -> T {
        if self.strict && !v.finite() {
            self.violations.push(format!("{what} = {v:?}"));
        }
        v
    }

    fn ok<T: Finite + Debug>(&mut self, what: &str, r: Result<T, Error>) -> Option<T> {
        r.ok().map(|v| self.value(what, v))
    }

    fn some<T: Finite + Debug>(&mut self, what: &str, r: Option<T>) -> Option<T> {
        r.map(|v| self.value(what, v))
    }
}

/// The input of one arbitrary case: raw numbers (any f64), small integers.
#[derive(Clone, Debug)]
struct Raw {
    x: Vec<f64>,
    degree: usize,
    count: usize,
    index: usize,
}

fn raw(values: impl Strategy<Value = f64> + Clone) -> impl Strategy<Value = Raw> {
    (
        prop::collection::vec(values, 64),
        prop_oneof![8 => 0usize..=6, 1 => Just(MAX_DEGREE), 1 => Just(MAX_DEGREE + 1)],
        0usize..=9,
        0usize..=12,
        any::<bool>(),
    )
        .prop_map(|(mut x, degree, count, index, sanitize)| {
            // Half of the cases keep NaN/∞ only at every 7th position, so
            // that valid curves (with extreme but finite values) are built
            // often and their evaluators run, not only the rejections.
            if sanitize {
                for (i, v) in x.iter_mut().enumerate() {
                    if !v.is_finite() && i % 7 != 0 {
                        *v = 0.37 * (i as f64 + 1.0);
                    }
                }
            }
            Raw {
                x,
                degree,
                count,
                index,
            }
        })
}

/// "Tame but special" values: NaN, ±∞, ±0, the smallest subnormal,
/// moderate values (|x| ≤ 1e6): no intermediate result can overflow
/// except through tiny knot spans (see the subnormal test above).
fn tame() -> impl Strategy<Value = f64> + Clone {
    prop_oneof![
        4 => -1e3f64..1e3,
        1 => -1e6f64..1e6,
        1 => prop_oneof![Just(NAN), Just(INF), Just(-INF), Just(0.0), Just(-0.0), Just(5e-324), Just(1.0), Just(-1.0)],
    ]
}

impl Raw {
    fn at(&self, i: usize) -> f64 {
        self.x[i % self.x.len()]
    }
    fn v3(&self, i: usize) -> DVec3 {
        DVec3::new(self.at(i), self.at(i + 1), self.at(i + 2))
    }
    fn v4(&self, i: usize) -> DVec4 {
        DVec4::new(self.at(i), self.at(i + 1), self.at(i + 2), self.at(i + 3))
    }
    fn mat(&self, i: usize) -> DMat4 {
        DMat4::from_cols(self.v4(i), self.v4(i + 4), self.v4(i + 8), self.v4(i + 12))
    }
    /// A parameter derived from a raw value: as is, or mapped into [a, b]
    /// (so that valid evaluations are exercised too).
    fn param(&self, i: usize, a: f64, b: f64) -> f64 {
        let x = self.at(i);
        if i.is_multiple_of(3) || !x.is_finite() {
            x
        } else {
            a + (b - a) * x.abs().fract()
        }
    }
    /// Knots: raw (mostly invalid) or sorted (often valid).
    fn knots(&self, i: usize, n: usize) -> Vec<f64> {
        let mut k: Vec<f64> = (0..n).map(|j| self.at(i + j)).collect();
        if i.is_multiple_of(2) {
            k.sort_by(f64::total_cmp);
        }
        k
    }
}

fn exercise_primitives(r: &Raw, audit: &mut Audit) {
    let pts: Vec<Point> = (0..4)
        .filter_map(|i| {
            audit.ok(
                "Point::try_from_homogeneous",
                Point::try_from_homogeneous(r.v4(4 * i)),
            )
        })
        .collect();
    let pls: Vec<Plane> = (0..4)
        .filter_map(|i| {
            audit.ok(
                "Plane::try_from_homogeneous",
                Plane::try_from_homogeneous(r.v4(4 * i + 16)),
            )
        })
        .collect();
    audit.ok("Point::from_cartesian", Point::from_cartesian(r.v3(0)));
    audit.ok(
        "Point::from_weighted",
        Point::from_weighted(r.v3(1), r.at(5)),
    );
    audit.ok("Point::at_infinity", Point::at_infinity(r.v3(2)));
    audit.ok(
        "Plane::from_equation",
        Plane::from_equation(r.at(0), r.at(1), r.at(2), r.at(3)),
    );
    audit.ok(
        "Plane::from_point_normal",
        Plane::from_point_normal(r.v3(4), r.v3(7)),
    );
    // ∞ is the documented answer for zero or non-finite input; never NaN.
    let d = projective_distance(r.v4(0), r.v4(4));
    if d != INF {
        audit.value("projective_distance", d);
    }
    for &p in &pts {
        audit.value("Point::normalized", p.normalized());
        audit.value("Point::weight", p.weight());
        let _ = p.is_at_infinity();
        audit.some("Point::to_cartesian", p.to_cartesian());
        audit.some("Point::with_unit_weight", p.with_unit_weight());
        for &q in &pts {
            audit.some("Point::distance", p.distance(q));
            audit.some("Line::from_points", Line::from_points(p, q));
            let _ = p.coincides(q);
            let _ = p.coincides_within(q, r.at(9));
        }
        for &h in &pls {
            let _ = h.contains(p);
            let _ = h.contains_within(p, r.at(10));
            let _ = p.is_incident_within(h, r.at(11));
            let _ = p.incidence(h);
            audit.some("Plane::signed_distance", h.signed_distance(p));
        }
    }
    for &h in &pls {
        audit.value("Plane::normalized", h.normalized());
        audit.some("Plane::unit", h.unit());
        let _ = h.normal();
        let _ = h.is_at_infinity();
        for &g in &pls {
            audit.some("Plane::bisectors", h.bisectors(g));
            audit.some("Line::from_planes", Line::from_planes(h, g));
        }
    }
    if pts.len() >= 3 {
        audit.some("wedge(points)", wedge(pts[0], pts[1], pts[2]));
        audit.some("Plane::through", Plane::through(pts[0], pts[1], pts[2]));
    }
    if pls.len() >= 3 {
        audit.some("Point::meet", Point::meet(pls[0], pls[1], pls[2]));
    }
    let mut lines: Vec<Line> = Vec::new();
    lines.extend(audit.some("Line::from_plucker", Line::from_plucker(r.v3(0), r.v3(3))));
    lines.extend(audit.some(
        "Line::from_plane_coordinates",
        Line::from_plane_coordinates(r.v3(6), r.v3(9)),
    ));
    if pts.len() >= 2 {
        lines.extend(Line::from_points(pts[0], pts[1]));
    }
    if pls.len() >= 2 {
        lines.extend(Line::from_planes(pls[0], pls[1]));
    }
    let map = audit.ok("Projectivity::try_new", Projectivity::try_new(r.mat(0)));
    let maps: Vec<Projectivity> = [
        map,
        audit.ok(
            "Projectivity::translation",
            Projectivity::translation(r.v3(1)),
        ),
        audit.ok(
            "Projectivity::rotation",
            Projectivity::rotation(r.v3(2), r.at(7)),
        ),
        audit.ok("Projectivity::scale", Projectivity::scale(r.v3(3))),
    ]
    .into_iter()
    .flatten()
    .collect();
    for l in &lines {
        let _ = (
            l.direction(),
            l.moment(),
            l.plucker(),
            l.plane_coordinates(),
        );
        audit.value("Line::klein_defect", l.klein_defect());
        let _ = l.is_at_infinity();
        audit.value("Line::points", l.points());
        audit.value("Line::planes", l.planes());
        for &p in &pts {
            audit.some("Line::join", l.join(p));
            let _ = l.contains(p);
        }
        for &h in &pls {
            audit.some("Line::meet", l.meet(h));
            let _ = l.lies_in(h);
            audit.some("Line::meet_two", l.meet_two(h, Plane::XY));
        }
        for k in &lines {
            let _ = l.coincides(*k);
        }
        for m in &maps {
            audit.some("Line::transformed", l.transformed(m));
        }
    }
    for m in &maps {
        audit.value("Projectivity::inverse", m.inverse());
        audit.value("Projectivity::then", m.then(&m.inverse()));
        for &p in &pts {
            audit.value("Projectivity::apply_point", m.apply_point(p));
            audit.value("Point::transformed", p.transformed(m));
        }
        for &h in &pls {
            audit.value("Projectivity::apply_plane", m.apply_plane(h));
            audit.value("Projectivity::apply", m.apply(h));
        }
    }
}

fn exercise_knots(r: &Raw, audit: &mut Audit) -> Vec<KnotVector> {
    let mut out = Vec::new();
    let m = r.degree;
    for (i, n) in [(0, 2 * m + 2 + r.count), (7, r.count + m), (13, 2 * m + 2)] {
        if let Some(kv) = audit.ok("KnotVector::try_new", KnotVector::try_new(r.knots(i, n), m)) {
            out.push(kv);
        }
    }
    out.extend(audit.ok(
        "KnotVector::clamped_uniform",
        KnotVector::clamped_uniform(m, r.count),
    ));
    out.extend(audit.ok("KnotVector::bezier", KnotVector::bezier(m)));
    for kv in &out {
        let (a, b) = audit.value("KnotVector::domain", kv.domain());
        let _ = (
            kv.degree(),
            kv.control_count(),
            kv.is_clamped(),
            kv.knots(),
            kv.distinct(),
        );
        let _ = kv.multiplicity(r.at(3));
        for i in 0..6 {
            let t = r.param(i, a, b);
            audit.ok("KnotVector::span", kv.span(t));
            let mut n = vec![0.0; kv.degree() + 1 + (i % 2)];
            if kv.basis(t, &mut n).is_ok() {
                audit.value("KnotVector::basis", n);
            }
            audit.ok(
                "KnotVector::basis_function",
                kv.basis_function(r.index + i, t),
            );
        }
    }
    out
}

/// Every method of the shared curve interface.
fn exercise_curve<C: RationalCurve>(
    c: &C,
    r: &Raw,
    dual: Option<<C::Element as Element>::Dual>,
    audit: &mut Audit,
) {
    let (a, b) = audit.value("domain", c.domain());
    let _ = (c.degree(), c.control_vectors());
    audit.value("scale", c.scale());
    let mut pieces = 0;
    c.visit_bezier_pieces(&mut |_, _, _| pieces += 1);
    for i in 0..6 {
        let t = r.param(i + 20, a, b);
        audit.ok("eval_homogeneous", c.eval_homogeneous(t));
        audit.ok("eval", c.eval(t).map(|e| e.vector()));
        let mut out = vec![DVec4::ZERO; (r.index + i) % 8];
        if c.derivatives_into(t, &mut out).is_ok() {
            audit.value("derivatives_into", out);
        }
        audit.ok("derivative", c.derivative(t, r.index + i));
        audit.ok("level", c.level(t, (r.index + i) % (c.degree() + 2)));
        let mut buf = vec![DVec4::ZERO; r.count + i];
        if let Some(n) = audit.ok(
            "level_into",
            c.level_into(t, r.index % (c.degree() + 2), &mut buf),
        ) {
            audit.value("level_into values", buf[..n].to_vec());
        }
        audit.ok("penultimate", c.penultimate(t));
        audit.ok("antepenultimate", c.antepenultimate(t));
        let mut many = [DVec4::ZERO; 2];
        if c.eval_many(&[t, r.param(i + 1, a, b)], &mut many).is_ok() {
            audit.value("eval_many", many);
        }
    }
    audit.some("frame", c.frame(r.index).map(|e| e.vector()));
    if let Some(h) = dual {
        let _ = c.sign_changes(h);
        audit.some("roots", c.roots(h));
    }
}

fn exercise_point_curve<C: PointCurve>(c: &C, r: &Raw, audit: &mut Audit) {
    let (a, b) = c.domain();
    for i in 0..4 {
        let t = r.param(i + 30, a, b);
        audit.ok("point", c.point(t));
        audit.ok("cartesian_derivatives", c.cartesian_derivatives(t));
        audit.ok("curvature", c.curvature(t));
        audit.ok("torsion", c.torsion(t));
        audit.ok("tangent_line", c.tangent_line(t));
        audit.ok("osculating_plane", c.osculating_plane(t));
    }
}

fn exercise_plane_curve<C: PlaneCurve>(c: &C, r: &Raw, audit: &mut Audit) {
    let (a, b) = c.domain();
    for i in 0..4 {
        let t = r.param(i + 40, a, b);
        audit.ok("tangent_plane", c.tangent_plane(t));
        audit.ok("generator", c.generator(t));
        audit.ok("regression_point", c.regression_point(t));
    }
}

fn exercise_bezier<E: Element>(c: &RationalBezier<E>, r: &Raw, audit: &mut Audit) {
    let _ = c.elements().count();
    audit.value("reversed", c.reversed());
    audit.ok("elevated", c.elevated());
    for i in 0..3 {
        let t = r.param(i + 50, 0.0, 1.0);
        audit.ok("split", c.split(t));
        audit.ok("segment", c.segment(t, r.param(i + 51, 0.0, 1.0)));
        audit.ok("osculating_conic", c.osculating_conic(t));
    }
    audit.ok("osculating_conic_at_start", c.osculating_conic_at_start());
    audit.ok("osculating_conic_at_end", c.osculating_conic_at_end());
    if let Ok(map) = Projectivity::try_new(r.mat(8)) {
        audit.ok("transformed", c.transformed(&map));
    }
    let elements: Vec<E> = c.elements().collect();
    let frames: Vec<E> = (0..elements.len().saturating_sub(1))
        .filter_map(|i| c.frame(i))
        .collect();
    audit.ok(
        "from_frames",
        RationalBezier::from_frames(&elements, &frames),
    );
    audit.ok("from_elements", RationalBezier::from_elements(&elements));
    let s = RationalBSpline::from_bezier(c);
    audit.value("from_bezier", s);
}

fn exercise_bspline<E: Element>(c: &RationalBSpline<E>, r: &Raw, audit: &mut Audit) {
    let (a, b) = c.domain();
    let _ = c.elements().count();
    audit.value("reversed", c.reversed());
    audit.ok("elevated", c.elevated());
    audit.ok("clamped", c.clamped());
    audit.ok("bezier_segments", c.bezier_segments());
    audit.ok("reparameterized", c.reparameterized(r.at(55), r.at(56)));
    for i in 0..3 {
        let t = r.param(i + 57, a, b);
        audit.ok("insert_knot", c.insert_knot(t));
        audit.ok("refine", c.refine(&[t, r.param(i + 58, a, b)]));
        audit.ok("split", c.split(t));
        audit.ok("segment", c.segment(t, r.param(i + 59, a, b)));
        audit.ok("osculating_conic", c.osculating_conic(t));
    }
    if let Ok(map) = Projectivity::try_new(r.mat(8)) {
        audit.ok("transformed", c.transformed(&map));
    }
    let elements: Vec<E> = c.elements().collect();
    let frames: Vec<E> = (0..elements.len().saturating_sub(1))
        .filter_map(|i| c.frame(i))
        .collect();
    audit.ok(
        "from_frames",
        RationalBSpline::from_frames(c.knots().clone(), &elements, &frames),
    );
    audit.ok(
        "from_elements",
        RationalBSpline::from_elements(c.knots().clone(), &elements),
    );
    if let Ok(pieces) = c.bezier_segments() {
        let pieces: Vec<_> = pieces.into_iter().map(|(_, _, p)| p).collect();
        audit.ok(
            "from_bezier_pieces",
            RationalBSpline::from_bezier_pieces(c.knots().clone(), &pieces),
        );
    }
}

fn exercise_kind<E: Element>(
    r: &Raw,
    knots: &[KnotVector],
    audit: &mut Audit,
) -> (Vec<RationalBezier<E>>, Vec<RationalBSpline<E>>) {
    let n = r.degree + 1;
    let control: Vec<DVec4> = (0..n).map(|i| r.v4(4 * i + r.index)).collect();
    let mut beziers = Vec::new();
    beziers.extend(audit.ok(
        "RationalBezier::try_new",
        RationalBezier::<E>::try_new(control.clone()),
    ));
    let elements: Vec<E> = (0..n)
        .filter_map(|i| E::try_from_vector(r.v4(4 * i)).ok())
        .collect();
    let frames: Vec<E> = (0..n.saturating_sub(1))
        .filter_map(|i| E::try_from_vector(r.v4(4 * i + 2)).ok())
        .collect();
    beziers.extend(audit.ok(
        "RationalBezier::from_frames",
        RationalBezier::from_frames(&elements, &frames),
    ));
    let mut splines = Vec::new();
    for kv in knots {
        let count = kv.control_count();
        let control: Vec<DVec4> = (0..count).map(|i| r.v4(3 * i + r.index)).collect();
        splines.extend(audit.ok(
            "RationalBSpline::try_new",
            RationalBSpline::<E>::try_new(kv.clone(), control),
        ));
        let elements: Vec<E> = (0..count)
            .filter_map(|i| E::try_from_vector(r.v4(3 * i + 1)).ok())
            .collect();
        let frames: Vec<E> = (0..count.saturating_sub(1))
            .filter_map(|i| E::try_from_vector(r.v4(3 * i + 2)).ok())
            .collect();
        splines.extend(audit.ok(
            "RationalBSpline::from_frames",
            RationalBSpline::from_frames(kv.clone(), &elements, &frames),
        ));
    }
    (beziers, splines)
}

fn exercise_everything(r: &Raw, strict: bool) -> Vec<String> {
    let mut audit = Audit {
        strict,
        ..Audit::default()
    };
    exercise_primitives(r, &mut audit);
    let knots = exercise_knots(r, &mut audit);
    for i in 0..4 {
        let _ = bernstein(r.degree.min(MAX_DEGREE), i, r.at(i));
    }
    let plane = Plane::try_from_homogeneous(r.v4(33)).ok();
    let point = Point::try_from_homogeneous(r.v4(37)).ok();
    let (beziers, splines) = exercise_kind::<Point>(r, &knots, &mut audit);
    for c in &beziers {
        exercise_curve(c, r, plane, &mut audit);
        exercise_point_curve(c, r, &mut audit);
        exercise_bezier(c, r, &mut audit);
    }
    for c in &splines {
        exercise_curve(c, r, plane, &mut audit);
        exercise_point_curve(c, r, &mut audit);
        exercise_bspline(c, r, &mut audit);
    }
    let pts = [DVec3::ZERO, r.v3(0), r.v3(3), r.v3(6)];
    let w = [r.at(9), r.at(10), r.at(11), r.at(12)];
    let k = r.degree.min(3) + 1;
    if let Some(c) = audit.ok(
        "RationalBezier::from_weighted",
        RationalBezier::from_weighted(&pts[..k], &w[..k]),
    ) {
        exercise_point_curve(&c, r, &mut audit);
    }
    for kv in &knots {
        let n = kv.control_count();
        let p: Vec<DVec3> = (0..n).map(|i| r.v3(3 * i)).collect();
        let w: Vec<f64> = (0..n).map(|i| r.at(i + 40)).collect();
        if let Some(c) = audit.ok(
            "RationalBSpline::from_weighted",
            RationalBSpline::from_weighted(kv.clone(), &p, &w),
        ) {
            exercise_point_curve(&c, r, &mut audit);
        }
    }
    let (beziers, splines) = exercise_kind::<Plane>(r, &knots, &mut audit);
    for c in &beziers {
        exercise_curve(c, r, point, &mut audit);
        exercise_plane_curve(c, r, &mut audit);
        exercise_bezier(c, r, &mut audit);
    }
    for c in &splines {
        exercise_curve(c, r, point, &mut audit);
        exercise_plane_curve(c, r, &mut audit);
        exercise_bspline(c, r, &mut audit);
    }
    audit.violations
}

proptest! {
    // Cheap cases (most inputs are rejected early): 4× the default count.
    #![proptest_config(ProptestConfig { cases: 4 * CASES, ..config() })]

    /// Any f64 (NaN, ±∞, subnormals, huge and tiny magnitudes) into every
    /// public constructor and evaluator: nothing panics.
    #[test]
    fn arbitrary_input_never_panics(r in raw(proptest::num::f64::ANY)) {
        exercise_everything(&r, false);
    }

    /// NaN, ±∞, ±0, subnormals and moderate magnitudes (|x| ≤ 1e6, so that
    /// intermediate results cannot overflow): every `Ok`/`Some` value is
    /// finite.
    #[test]
    fn special_input_gives_no_silent_nan(r in raw(tame())) {
        let violations = exercise_everything(&r, true);
        prop_assert!(violations.is_empty(), "non-finite results: {violations:#?}");
    }

    /// The same for arbitrary f64 input, huge and tiny magnitudes included.
    #[test]
    fn arbitrary_input_gives_no_silent_nan(r in raw(proptest::num::f64::ANY)) {
        let violations = exercise_everything(&r, true);
        prop_assert!(violations.is_empty(), "non-finite results: {violations:#?}");
    }
}
