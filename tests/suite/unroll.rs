//! Unrolling (`src/unroll`): closed forms (a converted dual cylinder
//! unrolls to a rectangle, a full cone frustum to an annulus sector cut
//! along its seam, a cone with its apex row to a sector), the refusal of
//! a patch through its line of regression, and on random converted
//! developables the isometry report and a finite-difference check of the
//! first fundamental form of the flat map.

use developable::prelude::*;
use developable::{Edge, UnrollDefect, UnrollOptions, unroll};
use glam::{DVec2, DVec3, DVec4};
use std::f64::consts::PI;

use crate::support::{THETA, cylinder, pl};

#[test]
fn a_converted_cylinder_unrolls_to_a_rectangle() {
    // The dual quadratic of x² + y² = r² over [−θ, θ] between z = 0 and
    // z = h: a rectangle of arc length 2θr × h, to rounding.
    let (r, h) = (2.0, 3.0);
    let s = cylinder(r)
        .to_tensor_product(Plane::XY, pl(0.0, 0.0, 1.0, -h))
        .unwrap();
    let p = unroll(&s, &UnrollOptions::new()).unwrap();
    let arc = 2.0 * THETA * r;
    let corners = [
        p.map(0.0, 0.0).unwrap(),
        p.map(1.0, 0.0).unwrap(),
        p.map(1.0, 1.0).unwrap(),
        p.map(0.0, 1.0).unwrap(),
    ];
    let side = |a: DVec2, b: DVec2| (b - a).length();
    assert!((side(corners[0], corners[1]) - arc).abs() <= 1e-12 * arc);
    assert!((side(corners[1], corners[2]) - h).abs() <= 1e-12 * h);
    assert!((side(corners[2], corners[3]) - arc).abs() <= 1e-12 * arc);
    assert!((side(corners[3], corners[0]) - h).abs() <= 1e-12 * h);
    // Right angles, and every row point on its straight edge.
    let (x, y) = (corners[1] - corners[0], corners[3] - corners[0]);
    assert!(x.dot(y).abs() <= 1e-12 * arc * h);
    for t in [0.1, 0.45, 0.8] {
        let q = p.map(t, 0.0).unwrap() - corners[0];
        assert!(q.perp_dot(x).abs() <= 1e-12 * arc * arc, "t = {t}");
    }
    let lengths = p.boundary_lengths_flat().unwrap();
    for (l, e) in lengths.iter().zip([arc, h, arc, h]) {
        assert!((l - e).abs() <= 1e-12 * e, "{l} vs {e}");
    }
    assert!((p.area_flat().unwrap() - arc * h).abs() <= 1e-12 * arc * h);
    let report = p.isometry().unwrap();
    assert!(
        report.length.max(report.area).max(report.angle) <= 1e-12,
        "{report:?}"
    );
}

/// The frustum of the cone with apex (0, 0, 2) between the circle of radius
/// 2 at z = 0 and that of radius 1 at z = 1, over the full circle (the
/// 9-point NURBS circle, t ∈ [0, 4]); the top row is the bottom one scaled
/// by 1/2 towards the apex.
fn frustum() -> RationalSurface {
    let circle = BSplineCurve::ellipse(DVec3::ZERO, 2.0 * DVec3::X, 2.0 * DVec3::Y).unwrap();
    let apex = DVec3::new(0.0, 0.0, 2.0);
    let rows = circle
        .control_vectors()
        .iter()
        .map(|v| {
            let top = 0.5 * (v.truncate() + apex * v.w);
            vec![*v, top.extend(v.w)]
        })
        .collect();
    RationalSurface::new(circle.knots().clone(), KnotVector::bezier(1).unwrap(), rows).unwrap()
}

#[test]
fn a_full_cone_frustum_unrolls_to_an_annulus_sector() {
    // Slant radii ℓ₀ = 2√2 (bottom), ℓ₁ = √2 (top), sector angle
    // 2π·r/ℓ = 2π·2/(2√2) = π√2; the seam ruling t = 0 ≡ 4 is cut.
    let p = unroll(&frustum(), &UnrollOptions::new()).unwrap();
    let (l0, l1) = (2.0 * 2f64.sqrt(), 2f64.sqrt());
    let angle = PI * 2f64.sqrt();
    // The flat apex: on the first ruling, ℓ₀ beyond its bottom end.
    let first = p.map(0.0, 1.0).unwrap() - p.map(0.0, 0.0).unwrap();
    let apex = p.map(0.0, 0.0).unwrap() + l0 * first.normalize();
    for k in 0..=40 {
        let t = 0.1 * k as f64;
        let (a, b) = (p.map(t, 0.0).unwrap(), p.map(t, 1.0).unwrap());
        assert!(((a - apex).length() - l0).abs() <= 1e-12 * l0, "t = {t}");
        assert!(((b - apex).length() - l1).abs() <= 1e-12 * l1, "t = {t}");
    }
    // The last ruling is the first turned by the sector angle about the
    // apex, counter-clockwise: the map keeps the orientation of (t, u),
    // and with u towards the apex, P_t turns counter-clockwise about it.
    let (start, end) = (
        p.map(0.0, 0.0).unwrap() - apex,
        p.map(4.0, 0.0).unwrap() - apex,
    );
    let turned = DVec2::from_angle(angle).rotate(start);
    assert!((turned - end).length() <= 1e-12 * l0, "{turned} vs {end}");
    // Arc length of the flat bottom edge: ℓ₀·angle = 4π, the circle's.
    let lengths = p.boundary_lengths_flat().unwrap();
    assert!((lengths[0] - 4.0 * PI).abs() <= 1e-12 * 4.0 * PI);
    let area = 0.5 * angle * (l0 * l0 - l1 * l1);
    assert!((p.area_flat().unwrap() - area).abs() <= 1e-12 * area);
    assert!(p.creases().is_empty(), "the circle's knots are smooth");
    let report = p.isometry().unwrap();
    assert!(
        report.length.max(report.area).max(report.angle) <= 1e-12,
        "{report:?}"
    );
}

#[test]
fn a_cone_with_its_apex_row_unrolls_to_a_sector() {
    // Row u = 1 is the apex itself: one point of the pattern.
    let circle = BSplineCurve::ellipse(DVec3::ZERO, DVec3::X, DVec3::Y).unwrap();
    let apex = DVec4::new(0.0, 0.0, 1.0, 1.0);
    let rows = circle
        .control_vectors()
        .iter()
        .map(|v| vec![*v, apex * v.w])
        .collect();
    let s =
        RationalSurface::new(circle.knots().clone(), KnotVector::bezier(1).unwrap(), rows).unwrap();
    let p = unroll(&s, &UnrollOptions::new()).unwrap();
    let top = p.boundary(Edge::UEnd).unwrap();
    assert_eq!(top.len(), 1, "the apex row is one point");
    let slant = 2f64.sqrt();
    for t in [0.0, 1.3, 2.7, 4.0] {
        assert!(((p.map(t, 0.0).unwrap() - top[0]).length() - slant).abs() <= 1e-12 * slant);
    }
    let area = 0.5 * slant * slant * (2.0 * PI / slant);
    assert!((p.area_flat().unwrap() - area).abs() <= 1e-12 * area);
    assert!(p.regression_contacts().is_empty());
    let report = p.isometry().unwrap();
    assert!(
        report.length.max(report.area).max(report.angle) <= 1e-12,
        "{report:?}"
    );
}

#[test]
fn a_patch_through_its_line_of_regression_is_refused_or_reported() {
    // The tangent surface of the twisted cubic c(t) = (t, t², t³) converted
    // between the planes x = −0.3 and x = 0.6: the cubic runs between them
    // for t ∈ [0, 0.6], so the cuspidal edge lies on the patch there.
    let u = crate::support::osculating_planes();
    let options = Conversion {
        allow_cuspidal_edge: true,
        ..Conversion::default()
    };
    let s = u
        .to_tensor_product_with(pl(1.0, 0.0, 0.0, 0.3), pl(1.0, 0.0, 0.0, -0.6), &options)
        .unwrap();
    match unroll(&s, &UnrollOptions::new()) {
        Err(Error::Unroll(UnrollDefect::ReachesRegression { t, u })) => {
            assert!(
                (0.0..=1.0).contains(&t) && (0.0..=1.0).contains(&u),
                "t = {t}, u = {u}"
            );
        }
        other => panic!("expected a refusal, got {other:?}"),
    }
    let allow = UnrollOptions {
        refuse_regression: false,
        ..UnrollOptions::new()
    };
    let p = unroll(&s, &allow).unwrap();
    let contacts = p.regression_contacts();
    assert!(!contacts.is_empty());
    assert!(
        contacts[0].start < 0.05 && contacts[0].end > 0.55,
        "{contacts:?}"
    );
    // Still an isometry across the cuspidal edge: each ruling keeps its
    // length (through its point of regression), and the flat metric is
    // the surface's (central differences, step 1e-6: error ≈ 1e-10).
    for t in [0.1, 0.3, 0.5, 0.8] {
        let flat = (p.map(t, 1.0).unwrap() - p.map(t, 0.0).unwrap()).length();
        let solid = (s.point(t, 1.0).unwrap() - s.point(t, 0.0).unwrap()).length();
        assert!((flat - solid).abs() <= 1e-12 * solid, "t = {t}");
        let (u, h) = (0.3, 1e-6);
        let d_t = (p.map(t + h, u).unwrap() - p.map(t - h, u).unwrap()) / (2.0 * h);
        let d_u = (p.map(t, u + h).unwrap() - p.map(t, u - h).unwrap()) / (2.0 * h);
        let (e, f, g) = s.cartesian_partials(t, u).unwrap().first_fundamental_form();
        for (x, y) in [(d_t.dot(d_t), e), (d_t.dot(d_u), f), (d_u.dot(d_u), g)] {
            assert!((x - y).abs() <= 1e-7 * (e + g), "t = {t}: {x} vs {y}");
        }
    }
}

/// Properties of the patterns of random converted developables (dual
/// Bézier and B-spline curves between reference planes across their
/// generators, clear of the line of regression: the default conversion
/// refuses a cuspidal edge).
mod converted {
    use developable::prelude::*;
    use developable::{UnrollOptions, unroll};
    use proptest::prelude::*;

    use crate::support::*;

    /// Whether an unroll error is a rightful refusal of the random patch: its
    /// rows cross (the reference planes meet on the surface, the patch
    /// pinches to a point), which random reference planes sometimes do.
    fn is_pinched(e: &Error) -> bool {
        matches!(
            e,
            Error::Unroll(developable::UnrollDefect::RulingCollapsed { .. })
        )
    }

    /// The patch between the seeds' reference planes, or a rejection.
    fn converted<D: Developable>(
        c: &D,
        seeds: &ReferenceSeeds,
    ) -> Result<RationalSurface, TestCaseError> {
        let planes = reference_planes(c, seeds);
        prop_assume!(planes.is_some(), "no plane across all generators");
        let (alpha, beta) = planes.unwrap();
        match c.to_tensor_product(alpha, beta) {
            Ok(s) => Ok(s),
            Err(e) if is_reference_rejection(&e) || matches!(e, Error::CuspidalEdge { .. }) => Err(
                TestCaseError::reject(format!("reference planes rejected: {e:?}")),
            ),
            Err(e) => Err(fail(format!("conversion failed: {e}"))),
        }
    }

    /// The isometry bound of random conversions. Measured on 17 random
    /// B-spline patches (degree 2–4, 150–1,000 strip evaluations each):
    /// length ≤ 1.3e-15, area ≤ 1.2e-15, angle ≤ 2.9e-14 rad (a few ulps of
    /// the rows' quotient rule, amplified near small weights). The bound
    /// 1e-10 has not been tightened to a measured floor over many cases:
    /// worse-conditioned patches (rows that nearly meet) are rarer and
    /// were not surveyed.
    const ISOMETRY: f64 = 1e-10;

    fn check_isometry(s: &RationalSurface) -> Result<(), TestCaseError> {
        let p = match unroll(s, &UnrollOptions::new()) {
            Ok(p) => p,
            Err(e) if is_pinched(&e) => return Err(TestCaseError::reject(format!("{e}"))),
            Err(e) => return Err(fail(format!("unroll failed: {e}"))),
        };
        let r = match p.isometry() {
            Ok(r) => r,
            Err(e) if is_pinched(&e) => return Err(TestCaseError::reject(format!("{e}"))),
            Err(e) => return Err(fail(format!("isometry failed: {e}"))),
        };
        prop_assert!(
            r.length <= ISOMETRY && r.area <= ISOMETRY && r.angle <= ISOMETRY,
            "{r:?} ({} evaluations)",
            p.evaluations()
        );
        Ok(())
    }

    /// The first fundamental form of the flat map by central differences
    /// (step 1e-5 of the domain: truncation ≈ 1e-10, rounding ≈ 1e-11 of
    /// the size²) against the surface's (E, F, G), relative to E + G.
    fn check_fundamental_form(s: &RationalSurface, at: (f64, f64)) -> Result<(), TestCaseError> {
        let p = match unroll(s, &UnrollOptions::new()) {
            Ok(p) => p,
            Err(e) if is_pinched(&e) => return Err(TestCaseError::reject(format!("{e}"))),
            Err(e) => return Err(fail(format!("unroll failed: {e}"))),
        };
        let (t0, t1) = s.domain_t();
        let h = 1e-5 * (t1 - t0);
        let t = t0 + h + at.0 * (t1 - t0 - 2.0 * h);
        let u = 1e-5 + at.1 * (1.0 - 2e-5);
        let k = 1e-5;
        let d_t = (p.map(t + h, u).map_err(fail)? - p.map(t - h, u).map_err(fail)?) / (2.0 * h);
        let d_u = (p.map(t, u + k).map_err(fail)? - p.map(t, u - k).map_err(fail)?) / (2.0 * k);
        let (e, f, g) = s
            .cartesian_partials(t, u)
            .map_err(fail)?
            .first_fundamental_form();
        let scale = e + g;
        for (flat, solid, name) in [
            (d_t.dot(d_t), e, "E"),
            (d_t.dot(d_u), f, "F"),
            (d_u.dot(d_u), g, "G"),
        ] {
            prop_assert!(
                (flat - solid).abs() <= 1e-6 * scale,
                "{name} at ({t}, {u}): flat {flat} vs surface {solid}"
            );
        }
        Ok(())
    }

    proptest! {
        #![proptest_config(config_with_rejects(CASES / 4))]

        #[test]
        fn converted_bezier_patterns_are_isometric(
            c in dual_bezier(2..=4, true),
            seeds in reference_seeds(),
        ) {
            let s = converted(&c.curve, &seeds)?;
            check_isometry(&s)?;
        }

        #[test]
        fn converted_bspline_patterns_are_isometric(
            c in dual_bspline(2..=4, true, below_degree),
            seeds in reference_seeds(),
        ) {
            let s = converted(&c.curve, &seeds)?;
            check_isometry(&s)?;
        }

        #[test]
        fn the_flat_map_keeps_the_first_fundamental_form(
            c in dual_bspline(2..=4, true, below_degree),
            seeds in reference_seeds(),
            at in (0.0f64..1.0, 0.0f64..1.0),
        ) {
            let s = converted(&c.curve, &seeds)?;
            check_fundamental_form(&s, at)?;
        }
    }
}
