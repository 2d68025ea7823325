//! Every error path of the developable API: the degree limits, coincident
//! reference planes, a reference plane through a generator (one or both),
//! a patch through infinity, a zero Bézier point of the line of
//! regression, a generator jump and `split_at_generator_jumps`, bad
//! ratios, frames off their legs, default frames at infinity, bad section
//! planes; and products of control vectors of extreme size.

use developable::{
    Bisector, Conversion, DevelopableKind, DualBSpline, DualBezier, Element, Error, FrameChoice,
    Index, KnotVector, MAX_DEGREE, Plane, PlaneCurve, Point, PointCurve, RationalCurve,
    RationalSurface, ReferencePlane, ToTensorProduct, Undefined, default_frame_planes,
    projective_distance,
};
use glam::{DVec3, DVec4};

use crate::support::*;

// ---------------------------------------------------------------------------
// Degrees and reference planes
// ---------------------------------------------------------------------------

#[test]
fn degree_limits() {
    let line = DualBezier::new(vec![DVec4::X, DVec4::new(0.0, 1.0, 0.0, -1.0)]).unwrap();
    let (alpha, beta) = (Plane::XY, pl(0.0, 0.0, 1.0, -1.0));
    let expected = Error::Degree {
        min: 2,
        max: MAX_DEGREE / 2 + 1,
        found: 1,
    };
    assert_eq!(line.to_tensor_product(alpha, beta), Err(expected.clone()));
    assert_eq!(
        line.to_tensor_product_with(
            alpha,
            beta,
            &Conversion {
                ratio: 2.0,
                ..Conversion::default()
            }
        ),
        Err(expected.clone())
    );
    assert_eq!(line.section(alpha), Err(expected.clone()));
    let spline = DualBSpline::new(
        KnotVector::clamped_uniform(1, 3).unwrap(),
        vec![
            DVec4::X,
            DVec4::new(0.0, 1.0, 0.0, -1.0),
            DVec4::new(1.0, 1.0, 0.0, -3.0),
        ],
    )
    .unwrap();
    assert_eq!(spline.to_tensor_product(alpha, beta), Err(expected.clone()));
    assert_eq!(spline.section(alpha), Err(expected));
    // The other end: the net of degree 2m − 2 and the regression curve of
    // degree 3m − 6 must fit MAX_DEGREE.
    let high = |m: usize| {
        DualBezier::new(
            (0..=m)
                .map(|i| {
                    let a = i as f64 / m as f64;
                    DVec4::new(a.cos(), a.sin(), a * a, -1.0 - a)
                })
                .collect(),
        )
        .unwrap()
    };
    let m = MAX_DEGREE / 2 + 2;
    assert_eq!(
        high(m).to_tensor_product(alpha, beta),
        Err(Error::Degree {
            min: 2,
            max: MAX_DEGREE / 2 + 1,
            found: m
        })
    );
    let m = MAX_DEGREE / 3 + 3;
    assert_eq!(
        high(m).line_of_regression(),
        Err(Error::Degree {
            min: 3,
            max: MAX_DEGREE / 3 + 2,
            found: m
        })
    );
    assert_eq!(
        high(MAX_DEGREE / 3 + 2)
            .line_of_regression()
            .unwrap()
            .degree(),
        3 * (MAX_DEGREE / 3 + 2) - 6
    );
    // The line of regression needs m ≥ 3, and a pencil has no point of regression.
    assert!(matches!(
        line.regression_point(0.5),
        Err(Error::Degree {
            min: 2,
            found: 1,
            ..
        })
    ));
    assert!(matches!(
        spline.line_of_regression(),
        Err(Error::Degree {
            min: 3,
            found: 1,
            ..
        })
    ));
    // Three planes of one pencil (through the z-axis): no point of
    // regression, and the classification says so.
    let pencil = DualBezier::new(vec![DVec4::X, DVec4::Y, DVec4::new(1.0, 1.0, 0.0, 0.0)]).unwrap();
    assert_eq!(
        pencil.regression_point(0.5),
        Err(Error::Degenerate {
            what: Undefined::RegressionPoint,
            u: None,
            t: 0.5
        })
    );
    match pencil.classify().kind {
        DevelopableKind::Pencil(l) => assert!(l.lies_in(Plane::YZ) && l.lies_in(Plane::ZX)),
        k => panic!("{k:?}"),
    }
}

#[test]
fn coincident_reference_planes() {
    let u = general_cubic();
    let alpha = pl(0.0, 0.0, 1.0, -0.5);
    for beta in [alpha, pl(0.0, 0.0, -2.0, 1.0)] {
        assert_eq!(
            u.to_tensor_product(alpha, beta),
            Err(Error::CoincidentReferencePlanes)
        );
        let s = DualBSpline::from_bezier(&u);
        assert_eq!(
            s.to_tensor_product(alpha, beta),
            Err(Error::CoincidentReferencePlanes)
        );
    }
}

/// The plane through the generator of `u` at t and a point off it.
fn plane_through_generator<C: PlaneCurve>(u: &C, t: f64, off: Point) -> Plane {
    let g = u.generator(t).unwrap();
    assert!(!g.contains(off));
    g.join(off).unwrap()
}

/// The point c(1/2) + k of the twisted cubic's tangent surface context.
fn off_point(k: DVec3) -> Point {
    let c = cubic(0.5)[0] + k;
    pt(c.x, c.y, c.z)
}

#[test]
fn reference_plane_containing_a_generator() {
    let u = osculating_planes();
    // Through the generator at 1/2 and c(1/2) + (0.3, 0.3, −0.2): the plane
    // x − y = 1/4, whose normal (1, −1, 0) is orthogonal to c′(t) only at
    // t = 1/2, so that is the only parameter where it meets a generator
    // at infinity or contains one.
    let alpha = plane_through_generator(&u, 0.5, off_point(DVec3::new(0.3, 0.3, -0.2)));
    assert!(alpha.coincides(pl(1.0, -1.0, 0.0, -0.25)));
    let beta = pl(1.0, 0.0, 0.0, -2.0);
    // Root of the weight, refined to a few ulps.
    let near = |t: f64| (t - 0.5).abs() <= 1e-12;
    match u.to_tensor_product(alpha, beta) {
        Err(Error::ReferenceContainsGenerator {
            t,
            plane: ReferencePlane::Alpha,
        }) if near(t) => {}
        other => panic!("expected a base point of α at 1/2, got {other:?}"),
    }
    match u.to_tensor_product(beta, alpha) {
        Err(Error::ReferenceContainsGenerator {
            t,
            plane: ReferencePlane::Beta,
        }) if near(t) => {}
        other => panic!("expected a base point of β at 1/2, got {other:?}"),
    }
    // The same for the curve written as a dual B-spline, with 1/2 inside a
    // span and with 1/2 a knot.
    for knots in [vec![0.3], vec![0.5], vec![0.25, 0.5, 0.5]] {
        let s = DualBSpline::from_bezier(&u).refine(&knots).unwrap();
        match s.to_tensor_product(alpha, beta) {
            Err(Error::ReferenceContainsGenerator {
                t,
                plane: ReferencePlane::Alpha,
            }) if near(t) => {}
            other => panic!("knots {knots:?}: got {other:?}"),
        }
    }
    // Through the first generator (the tangent at c(0), the x-axis): the
    // plane y = 0 contains no other generator and is parallel to none.
    let first = plane_through_generator(&u, 0.0, pt(0.0, 0.0, 1.0));
    assert!(first.coincides(Plane::ZX));
    assert_eq!(
        u.to_tensor_product(first, beta),
        Err(Error::ReferenceContainsGenerator {
            t: 0.0,
            plane: ReferencePlane::Alpha
        })
    );
    // The last one (t = 1: the tangent at (1, 1, 1) along (1, 2, 3)) and
    // (0, −1, 0): the plane 2x − y = 1, parallel to c′(t) only at t = 1.
    let last = plane_through_generator(&u, 1.0, pt(0.0, -1.0, 0.0));
    assert!(last.coincides(pl(2.0, -1.0, 0.0, -1.0)));
    match u.to_tensor_product(beta, last) {
        Err(Error::ReferenceContainsGenerator {
            t,
            plane: ReferencePlane::Beta,
        }) if (t - 1.0).abs() <= 1e-12 => {}
        other => panic!("expected a base point of β at 1, got {other:?}"),
    }
    // The section through the first generator: named, not a zero Bézier point.
    assert_eq!(
        u.section(first),
        Err(Error::ReferenceContainsGenerator {
            t: 0.0,
            plane: ReferencePlane::Section
        })
    );
}

#[test]
fn both_reference_planes_through_one_generator() {
    let u = osculating_planes();
    // Two planes through the generator at 1/2: x − y = 1/4 and
    // 0.75x − z = 1/4 (normal orthogonal to c′(t) at t = ±1/2 only).
    let alpha = plane_through_generator(&u, 0.5, off_point(DVec3::new(0.3, 0.3, -0.2)));
    let beta = plane_through_generator(&u, 0.5, off_point(DVec3::new(1.0, 0.0, 0.75)));
    assert!(beta.coincides(pl(0.75, 0.0, -1.0, -0.25)));
    assert!(u.generator(0.5).unwrap().lies_in(alpha) && u.generator(0.5).unwrap().lies_in(beta));
    match u.to_tensor_product(alpha, beta) {
        Err(Error::SharedGenerator { t }) if (t - 0.5).abs() <= 1e-12 => {}
        other => panic!("expected a shared generator at 1/2, got {other:?}"),
    }
    let closed = pl(0.75, 0.0, -1.0, -0.25);
    match u.to_tensor_product(pl(1.0, -1.0, 0.0, -0.25), closed) {
        Err(Error::SharedGenerator { t }) if (t - 0.5).abs() <= 1e-12 => {}
        other => panic!("expected a shared generator at 1/2, got {other:?}"),
    }
}

#[test]
fn section_through_infinity() {
    let u = osculating_planes();
    // x − y = −5: parallel to the generator at 1/2 (normal ⟂ c′(1/2)) but
    // not containing it — the section point runs off to infinity there.
    let alpha = pl(1.0, -1.0, 0.0, 5.0);
    let beta = pl(1.0, 0.0, 0.0, -2.0);
    let near = |t: f64| (t - 0.5).abs() <= 1e-12;
    match u.to_tensor_product(alpha, beta) {
        Err(Error::PatchAtInfinity {
            t,
            plane: ReferencePlane::Alpha,
        }) if near(t) => {}
        other => panic!("expected α's section at infinity at 1/2, got {other:?}"),
    }
    match u.to_tensor_product_with(
        beta,
        alpha,
        &Conversion {
            ratio: 3.0,
            ..Conversion::default()
        },
    ) {
        Err(Error::PatchAtInfinity {
            t,
            plane: ReferencePlane::Beta,
        }) if near(t) => {}
        other => panic!("expected β's section at infinity at 1/2, got {other:?}"),
    }
    // As a dual B-spline, with 1/2 inside a span and with 1/2 a knot.
    for knots in [vec![0.2, 0.7], vec![0.5], vec![0.5, 0.5]] {
        let s = DualBSpline::from_bezier(&u).refine(&knots).unwrap();
        match s.to_tensor_product(alpha, beta) {
            Err(Error::PatchAtInfinity {
                t,
                plane: ReferencePlane::Alpha,
            }) if near(t) => {}
            other => panic!("B-spline with knots {knots:?}: got {other:?}"),
        }
    }
    // A plane parallel to the generator at 1/2 only to second order: its
    // normal n = (3/4, −3/2, 1) gives n·c′(t) = 3(t − ½)², which touches
    // zero without changing sign — the weight of the row has a double root.
    let touching = pl(0.75, -1.5, 1.0, 5.0);
    match u.to_tensor_product(touching, beta) {
        Err(Error::PatchAtInfinity {
            t,
            plane: ReferencePlane::Alpha,
        }) if (t - 0.5).abs() <= 1e-7 => {}
        other => panic!("expected a double root at infinity at 1/2, got {other:?}"),
    }
    // The section itself exists (a curve through infinity).
    let c = u.section(alpha).unwrap();
    assert!(c.eval(0.5).unwrap().is_at_infinity());
}

#[test]
fn reference_plane_parallel_to_all_generators() {
    // A cylinder's generators are all parallel to x = 0: that section is
    // the cylinder's vertex at infinity for every t (weight ≡ 0).
    let u = cylinder(2.0);
    assert_eq!(
        u.to_tensor_product(Plane::YZ, pl(0.0, 0.0, 1.0, -1.0)),
        Err(Error::PatchAtInfinity {
            t: 0.0,
            plane: ReferencePlane::Alpha
        })
    );
    // A plane through a cone's vertex: the row is the vertex itself, a
    // valid (degenerate) boundary — the patch runs from the apex.
    let c = cone();
    let s = c
        .to_tensor_product(Plane::XY, pl(0.0, 0.0, 1.0, -1.0))
        .unwrap();
    for t in grid(6) {
        assert!(s.point(t, 0.0).unwrap().length() <= 1e-15);
        let p = s.point(t, 0.7).unwrap();
        assert!((p.x * p.x + p.y * p.y - p.z * p.z).abs() <= 1e-14);
        assert!(matches!(s.normal(t, 0.0), Err(Error::Degenerate { .. })));
    }
}

#[test]
fn plane_at_infinity_as_reference() {
    // Every generator meets the plane at infinity at infinity.
    assert_eq!(
        osculating_planes().to_tensor_product(Plane::AT_INFINITY, Plane::XY),
        Err(Error::PatchAtInfinity {
            t: 0.0,
            plane: ReferencePlane::Alpha
        })
    );
}

// ---------------------------------------------------------------------------
// Line of regression, knots, ratios and frames
// ---------------------------------------------------------------------------

#[test]
fn regression_curve_with_a_zero_bezier_point() {
    // R₁ = B₀∧B₁∧B₃/3 for m = 3 (docs/math.md §3): when B₃ contains the first
    // generator B₀ ∩ B₁, the Bézier point R₁ vanishes (R′(0) ∥ R(0): a cusp
    // of the line of regression at t = 0). The points of regression are all
    // defined, but the curve type cannot hold a zero control vector: with
    // exact data `line_of_regression` reports it (documented) …
    let exact = DualBezier::new(vec![
        DVec4::X,
        DVec4::Y,
        DVec4::new(0.0, 0.0, 1.0, -1.0),
        DVec4::new(1.0, 1.0, 0.0, 0.0),
    ])
    .unwrap();
    assert_eq!(
        exact.line_of_regression(),
        Err(Error::ZeroVector {
            at: Index::Element(1)
        })
    );
    // … while with rounded data R₁ is rounding noise, accepted as a
    // control vector; the curve is then still the line of regression.
    let b0 = DVec4::new(1.0, 0.0, 0.2, -1.0);
    let b1 = DVec4::new(0.3, 1.0, 0.0, -1.0);
    let u = DualBezier::new(vec![
        b0,
        b1,
        DVec4::new(-1.0, 0.1, 0.4, -1.0),
        0.7 * b0 - 1.3 * b1,
    ])
    .unwrap();
    match u.line_of_regression() {
        Err(e) => assert_eq!(
            e,
            Error::ZeroVector {
                at: Index::Element(1)
            }
        ),
        Ok(r) => {
            assert!(r.control_vectors()[1].length() <= 1e-15 * r.scale());
            for t in [0.0, 0.2, 0.5, 0.9, 1.0] {
                let x = u.regression_point(t).unwrap();
                let y = r.eval_homogeneous(t).unwrap();
                assert!(
                    projective_distance(x.homogeneous(), y) <= 1e-12,
                    "R({t}) is not the point of regression"
                );
            }
        }
    }
}

#[test]
fn generator_jump_and_splitting() {
    let planes = vec![
        DVec4::new(1.0, 0.0, 0.2, -1.0),
        DVec4::new(0.3, 1.0, 0.0, -1.0),
        DVec4::new(-1.0, 0.1, 0.4, -1.0),
        DVec4::new(-0.2, -1.0, 0.3, -1.0),
        DVec4::new(0.5, -0.5, 0.1, -1.0),
    ];
    let (alpha, beta) = (pl(0.0, 0.0, 1.0, 0.5), pl(0.0, 0.0, 1.0, -0.5));
    for (m, knots) in [
        (2, vec![0., 0., 0., 0.5, 0.5, 1., 1., 1.]),
        (3, vec![0., 0., 0., 0., 0.4, 0.4, 0.4, 1., 1., 1., 1.]),
    ] {
        let kv = KnotVector::new(m, knots).unwrap();
        let n = kv.control_count();
        let mut control = planes.clone();
        control.extend([
            DVec4::new(0.7, 0.6, 0.2, -1.3),
            DVec4::new(0.1, 0.9, 0.5, -1.1),
        ]);
        control.truncate(n);
        let u = DualBSpline::new(kv, control).unwrap();
        let knot = if m == 2 { 0.5 } else { 0.4 };
        assert_eq!(
            u.to_tensor_product(alpha, beta),
            Err(Error::GeneratorJump { knot })
        );
        assert_eq!(u.section(alpha), Err(Error::GeneratorJump { knot }));
        // The tangent plane is continuous at the knot, the generator jumps.
        let (l, r) = (
            u.generator(knot - 1e-12).unwrap(),
            u.generator(knot).unwrap(),
        );
        assert!(!l.coincides(r), "degree {m}: no jump");
        let pieces = u.split_at_generator_jumps().unwrap();
        assert_eq!(pieces.len(), 2);
        assert_eq!(pieces[0].domain(), (0.0, knot));
        assert_eq!(pieces[1].domain(), (knot, 1.0));
        for piece in &pieces {
            let s = piece.to_tensor_product(alpha, beta).unwrap();
            let (a, b) = piece.domain();
            for k in 0..=8 {
                let t = a + (b - a) * k as f64 / 8.0;
                // Each piece is the curve on its interval.
                let (x, y) = (
                    piece.eval_homogeneous(t).unwrap(),
                    u.eval_homogeneous(t).unwrap(),
                );
                assert!((x - y).length() <= 1e-14 * y.length(), "piece at {t}");
                let p = s.eval_homogeneous(t, 0.5).unwrap();
                assert!(incidence(y, p) <= 1e-13);
                assert!(line_point_incidence(piece.generator(t).unwrap(), p) <= 1e-13);
            }
        }
        // The last generator of the left piece is the left limit, the
        // first of the right piece the right limit.
        assert!(pieces[0].generator(knot).unwrap().coincides(l));
        assert!(pieces[1].generator(knot).unwrap().coincides(r));
    }
    // An unclamped curve: degree 2, knot 3 of multiplicity 2 inside the
    // domain [2, 4].
    let kv = KnotVector::new(2, vec![0., 1., 2., 3., 3., 4., 5., 6.]).unwrap();
    let u = DualBSpline::new(kv, planes.clone()).unwrap();
    assert_eq!(u.domain(), (2.0, 4.0));
    assert_eq!(
        u.to_tensor_product(alpha, beta),
        Err(Error::GeneratorJump { knot: 3.0 })
    );
    let pieces = u.split_at_generator_jumps().unwrap();
    let domains: Vec<(f64, f64)> = pieces.iter().map(|p| p.domain()).collect();
    assert_eq!(domains, vec![(2.0, 3.0), (3.0, 4.0)]);
    for piece in &pieces {
        assert!(piece.knots().is_clamped());
        let s = piece.to_tensor_product(alpha, beta).unwrap();
        let t = 0.5 * (piece.domain().0 + piece.domain().1);
        let x = s.eval_homogeneous(t, 0.3).unwrap();
        assert!(incidence(u.eval_homogeneous(t).unwrap(), x) <= 1e-13);
    }
    // Without such knots the curve comes back whole.
    let whole = DualBSpline::new(KnotVector::clamped_uniform(2, 5).unwrap(), planes).unwrap();
    assert_eq!(
        whole.split_at_generator_jumps().unwrap(),
        vec![whole.clone()]
    );
    assert!(whole.to_tensor_product(alpha, beta).is_ok());
}

#[test]
fn line_of_regression_needs_simple_enough_knots() {
    // A knot of multiplicity m − 1: the point of regression jumps there.
    let kv = KnotVector::new(3, vec![0., 0., 0., 0., 0.5, 0.5, 1., 1., 1., 1.]).unwrap();
    let u = DualBSpline::new(
        kv,
        vec![
            DVec4::new(1.0, 0.0, 0.2, -1.0),
            DVec4::new(0.3, 1.0, 0.0, -1.0),
            DVec4::new(-1.0, 0.1, 0.4, -1.0),
            DVec4::new(-0.2, -1.0, 0.3, -1.0),
            DVec4::new(0.5, -0.5, 0.1, -1.0),
            DVec4::new(0.7, 0.6, 0.2, -1.3),
        ],
    )
    .unwrap();
    assert_eq!(
        u.line_of_regression(),
        Err(Error::KnotMultiplicity {
            value: 0.5,
            max: 1,
            found: 2
        })
    );
    // The conversion only needs μ < m.
    assert!(
        u.to_tensor_product(pl(0.0, 0.0, 1.0, 0.5), pl(0.0, 0.0, 1.0, -0.5))
            .is_ok()
    );
}

#[test]
fn bad_ratios() {
    let u = general_cubic();
    let s = DualBSpline::from_bezier(&u);
    let (alpha, beta) = (pl(0.0, 0.0, 1.0, 0.5), pl(0.0, 0.0, 1.0, -1.0));
    for ratio in [0.0, -1.0, -0.0, f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let ok = |r: Result<RationalSurface, Error>| matches!(r, Err(Error::InvalidArgument { value, .. }) if value.to_bits() == ratio.to_bits());
        assert!(
            ok(u.to_tensor_product_with(
                alpha,
                beta,
                &Conversion {
                    ratio,
                    ..Conversion::default()
                }
            )),
            "Bézier, ratio {ratio}"
        );
        assert!(
            ok(s.to_tensor_product_with(
                alpha,
                beta,
                &Conversion {
                    ratio,
                    ..Conversion::default()
                }
            )),
            "B-spline, ratio {ratio}"
        );
    }
    assert!(
        u.to_tensor_product_with(
            alpha,
            beta,
            &Conversion {
                ratio: 1e-3,
                ..Conversion::default()
            }
        )
        .is_ok()
    );
}

#[test]
fn frames_off_their_legs() {
    let planes = [
        pl(1.0, 0.0, 0.0, -1.0),
        pl(0.0, 1.0, 0.0, -1.0),
        pl(0.0, 0.0, 1.0, -1.0),
    ];
    let on = |i: usize, a: f64, b: f64| {
        plane(a * planes[i].homogeneous() + b * planes[i + 1].homogeneous())
    };
    assert!(DualBezier::from_frames(&planes, &[on(0, 1.0, 2.0), on(1, 1.0, -0.5)]).is_ok());
    // Leg 1's frame tilted off the pencil of planes 1 and 2.
    let off = plane(on(1, 1.0, 1.0).homogeneous() + DVec4::new(0.1, 0.0, 0.0, 0.0));
    assert!(matches!(
        DualBezier::from_frames(&planes, &[on(0, 1.0, 1.0), off]),
        Err(Error::FrameOffLeg { index: 1, distance }) if distance > 1e-3
    ));
    // A frame equal to a control plane gives a zero weight.
    assert_eq!(
        DualBezier::from_frames(&planes, &[planes[0], on(1, 1.0, 1.0)]),
        Err(Error::FrameAtEndpoint { index: 0 })
    );
    assert_eq!(
        DualBezier::from_frames(
            &[planes[0], planes[0], planes[2]],
            &[planes[1], on(1, 1.0, 1.0)]
        ),
        Err(Error::CoincidentElements { index: 0 })
    );
    assert!(matches!(
        DualBezier::from_frames(&planes, &[on(0, 1.0, 1.0)]),
        Err(Error::Count {
            expected: 2,
            found: 1,
            ..
        })
    ));
    let kv = KnotVector::clamped_uniform(2, 3).unwrap();
    assert!(matches!(
        DualBSpline::from_frames(kv, &planes, &[on(0, 1.0, 1.0), off]),
        Err(Error::FrameOffLeg { index: 1, .. })
    ));
}

#[test]
fn default_frames_errors() {
    let planes = prism_planes();
    let mut with_infinity = planes.clone();
    with_infinity[2] = Plane::AT_INFINITY;
    assert!(matches!(
        default_frame_planes(&with_infinity, &FrameChoice::Sum),
        Err(Error::DegenerateElement { index: 2, .. })
    ));
    assert!(matches!(
        DualBezier::with_default_frames(&with_infinity, &FrameChoice::Sum),
        Err(Error::DegenerateElement { index: 2, .. })
    ));
    assert!(matches!(
        DualBSpline::with_default_frames(
            KnotVector::clamped_uniform(2, 4).unwrap(),
            &with_infinity,
            &FrameChoice::Convex {
                inside: Point::ORIGIN
            }
        ),
        Err(Error::DegenerateElement { index: 2, .. })
    ));
    assert!(matches!(
        default_frame_planes(&planes, &FrameChoice::PerLeg(vec![Bisector::Sum; 2])),
        Err(Error::Count {
            expected: 3,
            found: 2,
            ..
        })
    ));
    assert!(matches!(
        default_frame_planes(&planes[..1], &FrameChoice::Sum),
        Err(Error::TooFew { min: 2, .. })
    ));
    // The inside point on a control plane.
    assert!(matches!(
        default_frame_planes(
            &planes,
            &FrameChoice::Convex {
                inside: pt(1.0, 0.0, 0.3)
            }
        ),
        Err(Error::DegenerateElement { index: 0, .. })
    ));
    // The same plane twice, oppositely oriented: V̂ + V̂′ = 0.
    let flipped = plane(-planes[0].homogeneous());
    assert_eq!(
        default_frame_planes(&[planes[0], flipped], &FrameChoice::Sum),
        Err(Error::CoincidentElements { index: 0 })
    );
}

#[test]
fn section_lines_errors() {
    let u = general_cubic();
    let d2 = plane(u.control_vectors()[2]);
    assert!(matches!(
        u.section_lines(d2),
        Err(Error::DegenerateElement { index: 2, .. })
    ));
    let s = DualBSpline::from_bezier(&u);
    assert!(matches!(
        s.section_lines(d2),
        Err(Error::DegenerateElement { index: 2, .. })
    ));
}

// ---------------------------------------------------------------------------
// Extreme sizes
// ---------------------------------------------------------------------------

/// Regression test from the independent review (formerly in
/// `tests/review_regressions.rs`): the line of regression and the converted
/// surface of control vectors of size 1e±110 … 1e±170 equal those of the
/// unscaled curve (the triple and quadruple products are rescaled).
#[test]
fn products_of_extreme_control_vectors() {
    let reference = osculating_planes_scaled(1.0).line_of_regression().unwrap();
    let (alpha, beta) = (
        Plane::from_equation(1.0, 0.0, 0.0, 1.0).unwrap(),
        Plane::from_equation(1.0, 0.0, 0.0, -2.0).unwrap(),
    );
    // Between x = −1 and x = 2: both sheets, the cuspidal edge included.
    let patch = osculating_planes_scaled(1.0)
        .convert(alpha, beta, 1.0)
        .unwrap();
    for scale in [1e110, 1e155, 1e-120, 1e-160, 1e-170] {
        let u = osculating_planes_scaled(scale);
        let r = u.line_of_regression().unwrap();
        let s = u.convert(alpha, beta, 1.0).unwrap();
        for t in [0.1, 0.5, 0.9] {
            let (a, b) = (r.point(t).unwrap(), reference.point(t).unwrap());
            assert!((a - b).length() < 1e-14, "scale {scale}: {a} vs {b}");
            let (p, q) = (s.point(t, 0.3).unwrap(), patch.point(t, 0.3).unwrap());
            assert!((p - q).length() < 1e-13, "scale {scale}: {p} vs {q}");
        }
    }
}
