//! The projective primitives (`src/projective`: points, planes, lines, the
//! triple wedge, projectivities). Bad input gives an `Err` (or `None`),
//! never a panic: NaN/∞ coordinates, zero vectors, singular matrices,
//! degenerate geometry (collinear points, planes of one pencil, coincident
//! elements). Homogeneous vectors are defined up to a factor and every
//! tolerance is documented as scale-free, so results must not change when
//! the input is multiplied by 10^±200.
//!
//! The properties of projective maps acting on curves are in
//! `curve::invariance`, and the arbitrary-input proptests that also call
//! every constructor and evaluator of the primitives are in
//! `curve::arbitrary_input`.

use developable::{
    Element, Error, Index, Line, Plane, Point, Projectivity, projective_distance, wedge,
};
use glam::{DMat4, DVec3, DVec4};

use crate::support::{INF, NAN, SCALES, bad_vectors, pt};

// ---------------------------------------------------------------------------
// Constructors and degenerate geometry
// ---------------------------------------------------------------------------

#[test]
fn point_and_plane_constructors_reject_bad_vectors() {
    for v in bad_vectors() {
        assert!(Point::from_homogeneous(v).is_err(), "{v}");
        assert!(Plane::from_homogeneous(v).is_err(), "{v}");
        assert!(Plane::from_equation(v.x, v.y, v.z, v.w).is_err(), "{v}");
    }
    assert_eq!(
        Point::from_homogeneous(DVec4::ZERO),
        Err(Error::ZeroVector {
            at: Index::Element(0)
        })
    );
    assert!(matches!(
        Point::from_homogeneous(DVec4::new(NAN, 0.0, 0.0, 1.0)),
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
    let (a, b) = (pt(0.0, 0.0, 0.0), pt(1.0, 2.0, 3.0));
    let c = pt(2.0, 4.0, 6.0); // collinear with a, b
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
        Line::from_planes(u, Plane::from_homogeneous(-3.0 * u.homogeneous()).unwrap()).is_none()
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
    let h = Plane::through(a, b, pt(0.0, 1.0, 0.0)).unwrap();
    assert!(l.meet(h).is_none()); // the line lies in h
    assert!(l.meet_two(h, Plane::XY).is_none());
    assert!(Plane::AT_INFINITY.hesse_form().is_none());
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
        assert!(Projectivity::new(m).is_err(), "{m}");
    }
    assert!(matches!(
        Projectivity::new(singular),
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

/// Regression test from the independent review (formerly in
/// `tests/review_regressions.rs`): a homogeneous vector of size 1e300 is a
/// finite element with the right Cartesian point and distance.
#[test]
fn elements_of_extreme_size() {
    let p = Point::from_homogeneous(DVec4::new(1.0, 2.0, 3.0, 1.0) * 1e300).unwrap();
    assert!(!p.is_at_infinity());
    assert!((p.to_cartesian().unwrap() - DVec3::new(1.0, 2.0, 3.0)).length() < 1e-14);
    let h = Plane::from_homogeneous(DVec4::new(1.0, 0.0, 0.0, -1.0) * 1e300).unwrap();
    assert!(!h.is_at_infinity());
    assert!(h.signed_distance(Point::ORIGIN).unwrap() + 1.0 < 1e-15);
}

// ---------------------------------------------------------------------------
// Extreme but valid scales (scale-free tolerances)
// ---------------------------------------------------------------------------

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
            Point::from_homogeneous(x).unwrap(),
            Point::from_homogeneous(s * x).unwrap(),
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
        let p = |v: DVec4| Point::from_homogeneous(s * v).unwrap();
        let h = wedge(p(a), p(b), p(c)).unwrap_or_else(|| panic!("λ = {s}: None"));
        assert!(
            projective_distance(
                h.homogeneous() / h.homogeneous().abs().max_element(),
                expected.homogeneous()
            ) < 1e-15
        );
    }
}

/// `Projectivity::new` is documented with the scale-free test
/// |det M| ≤ τ·Π‖columnᵢ‖; λ·I is the identity map for every λ ≠ 0.
/// Regression: `Projectivity::new(DMat4::from_diagonal(DVec4::splat(1e-100)))`
/// returned `Err(SingularMatrix { scaled_det: 0.0 })` (det and Π‖colᵢ‖
/// underflow; likewise for 1e±80).
#[test]
fn projectivity_is_scale_free() {
    for s in [1e-100, 1e-80, 1e80, 1e100] {
        let m = DMat4::from_diagonal(DVec4::splat(s));
        let map = Projectivity::new(m).unwrap_or_else(|e| panic!("λ = {s}: {e}"));
        let p = pt(1.0, 2.0, 3.0);
        assert!(map.apply_point(p).coincides_within(p, 1e-15));
    }
}

/// Regression test from the independent review (formerly in
/// `tests/review_regressions.rs`): a chain of 32 scalings by 1e10 stays
/// invertible and keeps incidence.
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
