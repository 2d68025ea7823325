//! Analytic fixtures of the constructions around a developable:
//!
//! * G¹ joins (`g1_continuation`), G² by splitting, `geometric_continuity`
//!   (also of point curves, at extreme vector and parameter scales);
//! * the two-view helper with intersecting and parallel reference planes,
//!   and its errors;
//! * default frame planes (`Sum`, `PerLeg`, `Convex`) and the convexity
//!   criterion.

use developable::{
    BezierCurve, Bisector, Continuity, DualBSpline, DualBezier, Element, Error, FrameChoice,
    KnotVector, Line, Plane, PlaneCurve, Point, Projectivity, RationalBSpline, RationalCurve,
    ReferencePlane, TwoViewDefect, TwoViewTraces, default_frame_planes, geometric_continuity,
    two_view_traces,
};
use glam::{DVec3, DVec4};

use crate::support::*;

// ---------------------------------------------------------------------------
// Continuity
// ---------------------------------------------------------------------------

#[test]
fn g1_continuation_joins_along_the_last_generator() {
    let u = general_cubic();
    let v = u.control_vectors();
    for ratio in [0.5, 1.0, 3.0] {
        let [c0, c1] = u.g1_continuation(ratio).unwrap();
        // C₀ is the last plane; C₁ lies in the pencil of the last two.
        assert!(c0.coincides(plane(v[3])));
        assert!(dependence(v[2], v[3], c1.homogeneous()) <= 1e-15);
        let w = DualBezier::new(vec![
            c0.homogeneous(),
            c1.homogeneous(),
            DVec4::new(0.2, -0.4, 1.0, -0.8),
        ])
        .unwrap();
        assert!(
            w.generator(0.0)
                .unwrap()
                .coincides(u.generator(1.0).unwrap())
        );
        assert!(w.eval(0.0).unwrap().coincides(u.eval(1.0).unwrap()));
        assert_eq!(
            geometric_continuity(&u, &w),
            Continuity::G1,
            "ratio {ratio}"
        );
        // The converted patches share the generator and the tangent plane along it.
        let (alpha, beta) = (pl(0.0, 0.0, 1.0, 0.5), pl(0.0, 0.0, 1.0, -1.0));
        let (s, q) = (
            u.convert(alpha, beta, 1.0).unwrap(),
            w.convert(alpha, beta, 1.0).unwrap(),
        );
        for e in [0.0, 1.0] {
            let (a, b) = (s.point(1.0, e).unwrap(), q.point(0.0, e).unwrap());
            assert!((a - b).length() <= 1e-13, "corner u = {e}: {a} vs {b}");
        }
        let (n, m) = (s.normal(1.0, 0.5).unwrap(), q.normal(0.0, 0.5).unwrap());
        assert!(n.cross(m).length() <= 1e-12);
    }
    // C¹: ρ = m/m′ (equal degrees: 1) gives equal first derivatives.
    let [c0, c1] = u.g1_continuation(1.0).unwrap();
    let w = DualBezier::new(vec![c0.homogeneous(), c1.homogeneous(), DVec4::Z, DVec4::X]).unwrap();
    let (a, b) = (u.derivative(1.0, 1).unwrap(), w.derivative(0.0, 1).unwrap());
    assert!((a - b).length() <= 1e-14, "{a} vs {b}");
}

#[test]
fn g1_continuation_of_an_unclamped_dual_bspline() {
    // The continuation starts from the penultimate de Boor planes at the
    // end of the domain, not from the last control planes.
    let kv = KnotVector::new(3, vec![0., 1., 2., 3., 4., 5., 6., 7.]).unwrap();
    let u = DualBSpline::new(
        kv,
        vec![
            DVec4::new(1.0, 0.0, 0.2, -1.0),
            DVec4::new(0.3, 1.0, 0.0, -1.0),
            DVec4::new(-1.0, 0.1, 0.4, -1.0),
            DVec4::new(-0.3, -1.0, 0.5, -1.2),
        ],
    )
    .unwrap();
    let (_, end) = u.domain();
    let [c0, c1] = u.g1_continuation(1.5).unwrap();
    assert!(c0.coincides(u.eval(end).unwrap()));
    let w = DualBezier::new(vec![
        c0.homogeneous(),
        c1.homogeneous(),
        DVec4::new(0.2, -0.4, 1.0, -0.8),
    ])
    .unwrap();
    assert!(
        w.generator(0.0)
            .unwrap()
            .coincides(u.generator(end).unwrap())
    );
    assert_eq!(geometric_continuity(&u, &w), Continuity::G1);
}

#[test]
fn contact_orders() {
    let u = general_cubic();
    let (a, b) = u.split(0.4).unwrap();
    assert_eq!(geometric_continuity(&a, &b), Continuity::G2);
    // The same for a dual B-spline split at an interior point.
    let spline = DualBSpline::new(
        KnotVector::clamped_uniform(3, 6).unwrap(),
        vec![
            DVec4::new(1.0, 0.0, 0.2, -1.0),
            DVec4::new(0.3, 1.0, 0.0, -1.0),
            DVec4::new(-1.0, 0.1, 0.4, -1.0),
            DVec4::new(-0.3, -1.0, 0.5, -1.2),
            DVec4::new(0.5, -0.8, 0.3, -1.0),
            DVec4::new(0.9, 0.2, 0.1, -1.1),
        ],
    )
    .unwrap();
    let (l, r) = spline.split(0.6).unwrap();
    assert_eq!(geometric_continuity(&l, &r), Continuity::G2);
    // The same join with the second curve's degree elevated (other control
    // planes, the same curve) is still G² …
    assert_eq!(
        geometric_continuity(&a, &b.elevated().unwrap()),
        Continuity::G2
    );
    // … and with a rational reparameterization (Bᵢ ↦ ρⁱ·Bᵢ: the same planes
    // at other parameters, U(s) ∝ U(t) for s/(1 − s) = t/(ρ(1 − t))):
    // contact is geometric.
    let rho: Vec<DVec4> = b
        .control_vectors()
        .iter()
        .enumerate()
        .map(|(i, v)| 2f64.powi(i as i32) * *v)
        .collect();
    let moved = DualBezier::new(rho).unwrap();
    assert!(
        moved
            .eval(1.0 / 3.0)
            .unwrap()
            .coincides(b.eval(0.5).unwrap())
    );
    assert_eq!(geometric_continuity(&a, &moved), Continuity::G2);
    // … and with all plane vectors negated (the same planes).
    let negated: Vec<DVec4> = b.control_vectors().iter().map(|v| -*v).collect();
    assert_eq!(
        geometric_continuity(&a, &DualBezier::new(negated).unwrap()),
        Continuity::G2
    );
    // G¹ but not G²: the right piece with its third plane moved by 1e-6
    // (the curvature of the joint changes by about that much).
    let mut v = b.control_vectors().to_vec();
    let bump = 1e-6 * v[2].length() * DVec4::new(0.3, -0.5, 0.8, 0.1);
    v[2] += bump;
    let near = DualBezier::new(v).unwrap();
    assert_eq!(geometric_continuity(&a, &near), Continuity::G1);
    // G⁰: the same tangent plane, another generator.
    let w = DualBezier::new(vec![
        u.control_vectors()[3],
        DVec4::new(0.0, 0.0, 1.0, -2.0),
        DVec4::new(1.0, 1.0, 0.0, -3.0),
    ])
    .unwrap();
    assert_eq!(geometric_continuity(&u, &w), Continuity::G0);
    // No common plane.
    assert_eq!(geometric_continuity(&b, &a), Continuity::None);
    assert!(Continuity::None < Continuity::G0 && Continuity::G1 < Continuity::G2);
}

/// Regression test from the independent review (formerly in
/// `tests/review_regressions.rs`): contact orders do not depend on the
/// scale of the control vectors or of the parameter, and a fold is G⁰.
#[test]
fn contact_does_not_depend_on_vector_or_parameter_scale() {
    let c = BezierCurve::from_weighted(
        &[
            DVec3::ZERO,
            DVec3::X,
            DVec3::new(2.0, 1.0, 0.0),
            DVec3::new(2.0, 3.0, 1.0),
        ],
        &[1.0, 2.0, 0.5, 1.0],
    )
    .unwrap();
    let (a, b) = c.split(0.4).unwrap();
    for scale in [1e200, 1e-200] {
        let scaled =
            BezierCurve::new(b.control_vectors().iter().map(|v| *v * scale).collect()).unwrap();
        assert_eq!(
            geometric_continuity(&a, &scaled),
            Continuity::G2,
            "×{scale}"
        );
    }
    let sa = RationalBSpline::from_bezier(&a)
        .reparameterized(0.0, 1e13)
        .unwrap();
    let sb = RationalBSpline::from_bezier(&b)
        .reparameterized(1e13, 2e13)
        .unwrap();
    assert_eq!(geometric_continuity(&sa, &sb), Continuity::G2);
    // Turning back along the same tangent is a fold, not a smooth join.
    assert_eq!(geometric_continuity(&a, &a.reversed()), Continuity::G0);
    let u = osculating_planes();
    assert_eq!(geometric_continuity(&u, &u.reversed()), Continuity::G0);
}

#[test]
fn g1_continuation_rejects_bad_ratios() {
    let u = general_cubic();
    for ratio in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert!(
            matches!(u.g1_continuation(ratio), Err(Error::InvalidArgument { .. })),
            "ratio {ratio}"
        );
    }
}

// ---------------------------------------------------------------------------
// The two-view helper
// ---------------------------------------------------------------------------

#[test]
fn two_view_traces_with_intersecting_planes() {
    let alpha = Plane::XY; // z = 0
    let beta = pl(1.0, 0.0, 1.0, -2.0); // x + z = 2
    let (ga, gb) = (pt(1.0, 1.0, 0.0), pt(0.5, 2.0, 1.5));
    for further in [pt(3.0, -1.0, 0.0), pt(-1.0, 0.5, 3.0)] {
        let TwoViewTraces {
            tangent_plane: u,
            trace_alpha: ta,
            trace_beta: tb,
        } = two_view_traces(alpha, beta, ga, gb, further).unwrap();
        for p in [ga, gb, further] {
            assert!(u.contains(p));
        }
        assert!(ta.lies_in(u) && ta.lies_in(alpha) && ta.contains(ga));
        assert!(tb.lies_in(u) && tb.lies_in(beta) && tb.contains(gb));
        assert!(if alpha.contains(further) {
            ta.contains(further)
        } else {
            tb.contains(further)
        });
        // The traces meet on α ∩ β (they are coplanar in U).
        let x = ta.meet(beta).unwrap();
        assert!(tb.contains(x) && alpha.contains(x) && beta.contains(x));
    }
    // U ∩ α ∩ β at infinity (U: x = z is parallel to α ∩ β, the line
    // x = 2, z = 0): the traces are still exact, without forming that point.
    let TwoViewTraces {
        tangent_plane: u,
        trace_alpha: ta,
        trace_beta: tb,
    } = two_view_traces(
        alpha,
        beta,
        pt(0.0, 0.0, 0.0),
        pt(1.0, 0.0, 1.0),
        pt(0.0, 1.0, 0.0),
    )
    .unwrap();
    assert!(ta.lies_in(u) && tb.lies_in(u));
    let x = ta.meet(beta).unwrap();
    assert!(tb.contains(x));
}

#[test]
fn two_view_traces_with_parallel_planes() {
    let alpha = Plane::XY;
    let beta = pl(0.0, 0.0, 2.0, -2.0); // z = 1
    let (ga, gb) = (pt(0.0, 0.0, 0.0), pt(1.0, 2.0, 1.0));
    let TwoViewTraces {
        tangent_plane: u,
        trace_alpha: ta,
        trace_beta: tb,
    } = two_view_traces(alpha, beta, ga, gb, pt(1.0, -1.0, 0.0)).unwrap();
    assert!(ta.lies_in(u) && ta.lies_in(alpha) && tb.lies_in(u) && tb.lies_in(beta));
    assert!(ta.contains(pt(1.0, -1.0, 0.0)) && tb.contains(gb));
    let (da, db) = (ta.direction().normalize(), tb.direction().normalize());
    assert!(
        da.cross(db).length() <= 1e-15,
        "traces not parallel: {da} {db}"
    );
    // The common point of α, β and U is at infinity, on both traces.
    let x = ta.meet(beta);
    assert!(x.is_none() || x.unwrap().is_at_infinity());
}

#[test]
fn two_view_traces_errors() {
    let alpha = Plane::XY;
    let beta = pl(0.0, 0.0, 1.0, -1.0);
    let (ga, gb, p) = (pt(0.0, 0.0, 0.0), pt(1.0, 0.0, 1.0), pt(0.0, 1.0, 0.0));
    assert_eq!(
        two_view_traces(alpha, alpha, ga, gb, p),
        Err(Error::TwoView(TwoViewDefect::CoincidentReferencePlanes))
    );
    assert!(matches!(
        two_view_traces(alpha, beta, pt(0.0, 0.0, 0.5), gb, p),
        Err(Error::TwoView(TwoViewDefect::GAlphaOffAlpha))
    ));
    assert!(matches!(
        two_view_traces(alpha, beta, ga, pt(1.0, 0.0, 0.0), p),
        Err(Error::TwoView(TwoViewDefect::GBetaOffBeta))
    ));
    assert!(matches!(
        two_view_traces(alpha, beta, ga, gb, pt(0.0, 1.0, 0.5)),
        Err(Error::TwoView(
            TwoViewDefect::FurtherPointOffReferencePlanes
        ))
    ));
    // The further point on g (G^α itself: in α and on g).
    assert!(matches!(
        two_view_traces(alpha, beta, ga, gb, ga),
        Err(Error::TwoView(TwoViewDefect::FurtherPointOnGenerator))
    ));
    // G^α = G^β: a point of α ∩ β given twice.
    let gamma = pl(1.0, 0.0, 0.0, 0.0); // x = 0, meets α in the y-axis
    let q = pt(0.0, 3.0, 0.0);
    assert_eq!(
        two_view_traces(alpha, gamma, q, q, pt(1.0, 1.0, 0.0)),
        Err(Error::TwoView(TwoViewDefect::CoincidentGeneratorPoints))
    );
    // U = α: g in α (both points on α ∩ γ) and the further point in α.
    assert!(matches!(
        two_view_traces(
            alpha,
            gamma,
            pt(0.0, 1.0, 0.0),
            pt(0.0, -2.0, 0.0),
            pt(1.0, 1.0, 0.0)
        ),
        Err(Error::TwoView(TwoViewDefect::TangentPlaneIsReference(
            ReferencePlane::Alpha
        )))
    ));
}

// ---------------------------------------------------------------------------
// Default frames and the convexity criterion
// ---------------------------------------------------------------------------

#[test]
fn default_frames_are_bisectors() {
    let planes = prism_planes();
    let unit: Vec<DVec4> = planes
        .iter()
        .map(|p| p.hesse_form().unwrap().homogeneous())
        .collect();
    let sum = default_frame_planes(&planes, &FrameChoice::Sum).unwrap();
    let signs = default_frame_planes(
        &planes,
        &FrameChoice::PerLeg(vec![Bisector::Sum, Bisector::Difference, Bisector::Sum]),
    )
    .unwrap();
    for i in 0..3 {
        let line = Line::from_planes(planes[i], planes[i + 1]).unwrap();
        assert!(sum[i].coincides(plane(unit[i] + unit[i + 1])));
        for f in [sum[i], signs[i]] {
            // In the pencil of the leg, at equal angles to both planes.
            assert!(line.lies_in(f));
            let n = f.normal().normalize();
            let (a, b) = (unit[i].truncate(), unit[i + 1].truncate());
            assert!((n.dot(a).abs() - n.dot(b).abs()).abs() <= 1e-15);
        }
    }
    // PerLeg: `Difference` picks the other bisector, perpendicular to the first.
    assert!(signs[0].coincides(sum[0]) && signs[2].coincides(sum[2]));
    assert!(signs[1].coincides(plane(unit[1] - unit[2])));
    assert!(signs[1].normal().dot(sum[1].normal()).abs() <= 1e-15);
    // The curves built with default frames carry exactly these frames.
    let u = DualBezier::with_default_frames(
        &planes,
        &FrameChoice::PerLeg(vec![Bisector::Sum, Bisector::Difference, Bisector::Sum]),
    )
    .unwrap();
    for (i, f) in signs.iter().enumerate() {
        assert!(u.frame(i).unwrap().coincides(*f));
    }
}

#[test]
fn convex_frames_support_the_polyhedron() {
    let planes = prism_planes();
    let inside = Point::ORIGIN;
    let convex = default_frame_planes(&planes, &FrameChoice::Convex { inside }).unwrap();
    // The inside point as a vector of negative weight is the same point.
    let negative = Point::from_homogeneous(-DVec4::W).unwrap();
    let again = default_frame_planes(&planes, &FrameChoice::Convex { inside: negative }).unwrap();
    for (f, g) in convex.iter().zip(&again) {
        assert!(f.coincides(*g));
    }
    let (c, s) = (0.25f64.cos(), 0.25f64.sin());
    // The exterior bisector at the vertex between the angles 0 and 0.5 is the
    // plane through that vertex with the radial normal at 0.25.
    assert!(convex[0].coincides(pl(c, s, 0.0, -1.0 / c)));
    for (i, f) in convex.iter().enumerate() {
        // A support plane keeps the inside point strictly on one side ...
        assert!(f.signed_distance(inside).unwrap().abs() > 0.5, "frame {i}");
        // ... the other bisector is the radial plane through the axis.
        let mut choice = vec![true; 3];
        choice[i] = false;
        let sum = default_frame_planes(&planes, &FrameChoice::Sum).unwrap();
        let other = if sum[i].coincides(*f) {
            default_frame_planes(&planes, &FrameChoice::PerLeg(bisectors(&choice))).unwrap()[i]
        } else {
            sum[i]
        };
        assert!(other.contains(inside), "frame {i}");
    }
    // On a dual B-spline too.
    let spline = DualBSpline::with_default_frames(
        KnotVector::clamped_uniform(2, 4).unwrap(),
        &planes,
        &FrameChoice::Convex { inside },
    )
    .unwrap();
    for (i, f) in convex.iter().enumerate() {
        assert!(spline.frame(i).unwrap().coincides(*f));
    }
}

#[test]
fn convexity_criterion() {
    let planes = prism_planes();
    let inside = Point::ORIGIN;
    let (alpha, beta) = (Plane::XY, pl(0.0, 0.0, 1.0, -1.0));
    let convex = DualBezier::with_default_frames(&planes, &FrameChoice::Convex { inside }).unwrap();
    assert!(convex.satisfies_convexity_criterion(alpha, beta));
    // Convex: through a point of the slab at most two tangent planes (the
    // variation-diminishing corollary of §4), none through the inside point.
    assert_eq!(convex.sign_changes(inside), 0);
    assert_eq!(convex.roots(inside).unwrap().len(), 0);
    for k in 0..40 {
        let a = k as f64 * 0.157;
        let p = pt(1.5 * a.cos(), 1.5 * a.sin(), 0.5);
        assert!(convex.roots(p).unwrap().len() <= 2, "point {k}");
    }
    // The same planes with the other bisector on one leg: not convex.
    let sum = default_frame_planes(&planes, &FrameChoice::Sum).unwrap();
    let convex_frames = default_frame_planes(&planes, &FrameChoice::Convex { inside }).unwrap();
    for leg in 0..3 {
        let mut frames = convex_frames.clone();
        frames[leg] = if sum[leg].coincides(frames[leg]) {
            let mut choice = vec![true; 3];
            choice[leg] = false;
            default_frame_planes(&planes, &FrameChoice::PerLeg(bisectors(&choice))).unwrap()[leg]
        } else {
            sum[leg]
        };
        let other = DualBezier::from_frames(&planes, &frames).unwrap();
        assert!(
            !other.satisfies_convexity_criterion(alpha, beta),
            "leg {leg}"
        );
    }
    // A cone x² + y² = (z − ½)² through four tangent planes, with the
    // convex frames: convex between z = 1 and z = 2, not across its vertex
    // (there the edges Dᵢ ∩ Dᵢ₊₁ end at the vertex, not at α).
    let tent: Vec<Plane> = [0.0f64, 0.5, 1.0, 1.5]
        .iter()
        .map(|&a| pl(a.cos(), a.sin(), -1.0, 0.5))
        .collect();
    let cone = DualBezier::with_default_frames(
        &tent,
        &FrameChoice::Convex {
            inside: pt(0.0, 0.0, 1.5),
        },
    )
    .unwrap();
    assert!(cone.satisfies_convexity_criterion(pl(0.0, 0.0, 1.0, -1.0), pl(0.0, 0.0, 1.0, -2.0)));
    assert!(!cone.satisfies_convexity_criterion(Plane::XY, pl(0.0, 0.0, 1.0, -1.0)));
    // The criterion does not depend on the orientation or order of α and
    // β, nor on a similarity of the whole figure.
    let flipped = plane(-beta.homogeneous());
    assert!(convex.satisfies_convexity_criterion(flipped, alpha));
    let map = Projectivity::rotation(DVec3::new(1.0, 2.0, -0.5), 0.7)
        .unwrap()
        .then(&Projectivity::translation(DVec3::new(3.0, -1.0, 2.0)).unwrap())
        .then(&Projectivity::scale(DVec3::splat(2.5)).unwrap());
    let moved = convex.transformed(&map).unwrap();
    assert!(moved.satisfies_convexity_criterion(map.apply_plane(alpha), map.apply_plane(beta)));
    // A dual B-spline with the convex frames.
    let spline = DualBSpline::with_default_frames(
        KnotVector::clamped_uniform(2, 4).unwrap(),
        &planes,
        &FrameChoice::Convex { inside },
    )
    .unwrap();
    assert!(spline.satisfies_convexity_criterion(alpha, beta));
}

/// The per-leg bisectors for a list of signs (`true`: the sum).
fn bisectors(signs: &[bool]) -> Vec<Bisector> {
    signs
        .iter()
        .map(|&s| {
            if s {
                Bisector::Sum
            } else {
                Bisector::Difference
            }
        })
        .collect()
}
