//! Regression tests for the findings of the independent review: extreme
//! sizes, long chains of maps, contact checks that depended on the scale of
//! the vectors or of the parameter, and size arguments that overflowed.

use developable::{
    BezierCurve, Continuity, DualBezier, Element, KnotVector, Plane, Point, PointCurve,
    Projectivity, RationalBSpline, RationalCurve, geometric_continuity,
};
use glam::{DVec3, DVec4};

fn cubic_planes(scale: f64) -> DualBezier {
    DualBezier::try_new(
        [
            DVec4::new(0.0, 0.0, -1.0, 0.0),
            DVec4::new(0.0, 1.0, -1.0, 0.0),
            DVec4::new(-1.0, 2.0, -1.0, 0.0),
            DVec4::new(-3.0, 3.0, -1.0, 1.0),
        ]
        .map(|v| v * scale)
        .to_vec(),
    )
    .unwrap()
}

#[test]
fn huge_degrees_and_counts_are_errors_not_aborts() {
    assert!(KnotVector::clamped_uniform(usize::MAX, 3).is_err());
    assert!(KnotVector::bezier(usize::MAX).is_err());
    assert!(KnotVector::bezier(1 << 40).is_err());
    assert!(KnotVector::clamped_uniform(1 << 40, (1 << 40) + 1).is_err());
}

#[test]
fn products_of_extreme_control_vectors() {
    let reference = cubic_planes(1.0).line_of_regression().unwrap();
    let (alpha, beta) = (
        Plane::from_equation(1.0, 0.0, 0.0, 1.0).unwrap(),
        Plane::from_equation(1.0, 0.0, 0.0, -2.0).unwrap(),
    );
    let patch = cubic_planes(1.0).to_tensor_product(alpha, beta).unwrap();
    for scale in [1e110, 1e155, 1e-120, 1e-160, 1e-170] {
        let u = cubic_planes(scale);
        let r = u.line_of_regression().unwrap();
        let s = u.to_tensor_product(alpha, beta).unwrap();
        for t in [0.1, 0.5, 0.9] {
            let (a, b) = (r.point(t).unwrap(), reference.point(t).unwrap());
            assert!((a - b).length() < 1e-14, "scale {scale}: {a} vs {b}");
            let (p, q) = (s.point(t, 0.3).unwrap(), patch.point(t, 0.3).unwrap());
            assert!((p - q).length() < 1e-13, "scale {scale}: {p} vs {q}");
        }
    }
}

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
            BezierCurve::try_new(b.control_vectors().iter().map(|v| *v * scale).collect()).unwrap();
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
    let u = cubic_planes(1.0);
    assert_eq!(geometric_continuity(&u, &u.reversed()), Continuity::G0);
}

#[test]
fn elements_of_extreme_size() {
    let p = Point::try_from_homogeneous(DVec4::new(1.0, 2.0, 3.0, 1.0) * 1e300).unwrap();
    assert!(!p.is_at_infinity());
    assert!((p.to_cartesian().unwrap() - DVec3::new(1.0, 2.0, 3.0)).length() < 1e-14);
    let h = Plane::try_from_homogeneous(DVec4::new(1.0, 0.0, 0.0, -1.0) * 1e300).unwrap();
    assert!(!h.is_at_infinity());
    assert!(h.signed_distance(Point::ORIGIN).unwrap() + 1.0 < 1e-15);
}

#[test]
fn long_chains_of_maps_keep_incidence() {
    let s = Projectivity::scale(DVec3::splat(1e10)).unwrap();
    let mut chain = Projectivity::IDENTITY;
    for _ in 0..32 {
        chain = chain.then(&s);
    }
    let h = Plane::from_equation(1.0, 0.0, 0.0, -1.0).unwrap();
    let x = Point::from_cartesian(DVec3::new(1.0, 5.0, -2.0)).unwrap();
    let (mh, mx) = (chain.apply_plane(h), chain.apply_point(x));
    assert!(mh.contains(mx));
    assert!(!mh.coincides(h), "the map must act on the plane");
    assert!(chain.inverse().matrix().is_finite());
}
