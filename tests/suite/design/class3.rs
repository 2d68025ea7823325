//! Polar forms of sections (Remark 5.2, eq. 13) and developables of class
//! 3 with their conics (§5, eq. 14–16): `section_blossom`,
//! `tangent_plane_conic`, `cubic_developable_through_conics`.
//!
//! Tolerances: the section blossom sums C(2m−2, m−1) ≤ 126 wedges of
//! de Casteljau / de Boor values of control vectors of size ≤ 8 (the
//! random developables, degree ≤ 5), compared with the de Casteljau value
//! of the section's own Bézier points: 1e-11 relative to the largest
//! product of norms. The class-3 constructions chain a line of regression,
//! blossoms, two line intersections and two-dimensional solves on data of
//! size ≤ 3 mapped by projectivities of condition ≤ 160: 1e-9 (scale-free).

use developable::{
    ConicCondition, ConicJoin, CurveForm, DualBezier, Error, Plane, PlaneCurve, Projectivity,
    RationalCurve, ToTensorProduct, cubic_developable_through_conics, section_blossom,
    tangent_plane_conic,
};
use glam::{DMat4, DVec4};
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;

use crate::support::*;

/// Tolerance of the section-blossom comparisons (see the module docs).
const TOL_SECTION: f64 = 1e-11;
/// Tolerance of the class-3 constructions (see the module docs).
const TOL_CLASS3: f64 = 1e-9;

/// The blossom of the section of `u` with γ at `args`, by eq. 13 and by
/// the section curve's own blossom, agree up to its sign.
fn check_section_blossom<C: Developable>(
    u: &C,
    gamma: Plane,
    raw: &[f64],
) -> Result<(), TestCaseError> {
    let m = u.degree();
    let c = match u.section(gamma) {
        Ok(c) => c,
        Err(e) => {
            prop_assume!(false, "no section: {}", e);
            unreachable!()
        }
    };
    let (a, b) = u.domain();
    let knots = c.knot_vector();
    let k = knots.span(a + (b - a) * raw[0])?;
    let (lo, hi) = (knots.knots()[k], knots.knots()[k + 1]);
    let args: Vec<f64> = raw[1..2 * m - 1]
        .iter()
        .map(|x| lo + (hi - lo) * x)
        .collect();
    let p = section_blossom(u, gamma, &args)?;
    let q = c.blossom(&args)?;
    let scale = u.scale() * u.scale() * gamma.homogeneous().length() / (hi - lo);
    let err = (p - q).length().min((p + q).length());
    prop_assert!(
        err <= TOL_SECTION * scale,
        "eq. 13 {p} vs the section's blossom {q} (error {err:e}, scale {scale:e})"
    );
    Ok(())
}

/// The Bézier points of the section with α, from eq. 13 at (0^{2m−2−k},
/// 1^k), are the first row of the converted net, up to one common factor.
fn check_net_rows(u: &DualBezier, alpha: Plane, beta: Plane) -> Result<(), TestCaseError> {
    let s = match u.to_tensor_product_with(
        alpha,
        beta,
        &developable::Conversion {
            ratio: 1.0,
            allow_cuspidal_edge: true,
        },
    ) {
        Ok(s) => s,
        Err(e) => {
            prop_assume!(false, "no patch: {}", e);
            unreachable!()
        }
    };
    let n = 2 * u.degree() - 2;
    let rows = s.rows();
    let mut mine = Vec::new();
    let mut theirs = Vec::new();
    for (k, row) in rows.iter().enumerate() {
        let mut args = vec![0.0; n - k];
        args.extend(std::iter::repeat_n(1.0, k));
        mine.push(section_blossom(u, alpha, &args)?);
        theirs.push(row[0]);
    }
    let scale = u.scale() * u.scale() * alpha.homogeneous().length();
    assert_proportional(&mine, &theirs, scale, scale, TOL_SECTION, "net row")?;
    Ok(())
}

/// A conic in U(t₀) of a class-3 developable: in the plane, on the
/// generators, and (for interior t₀) the section U ∩ U(t₀) is
/// (s − t₀)²·K(s) up to one factor.
fn check_tangent_plane_conic(u: &DualBezier, t0: f64) -> Result<(), TestCaseError> {
    let k = match tangent_plane_conic(u, t0) {
        Ok(k) => k,
        Err(e @ Error::Degenerate { .. }) => {
            prop_assume!(false, "{}", e);
            unreachable!()
        }
        Err(e) => return Err(fail(e)),
    };
    let plane = u.tangent_plane(t0)?.homogeneous();
    for s in grid(8) {
        let x = k.eval_homogeneous(s)?;
        prop_assert!(incidence(plane, x) <= TOL_CLASS3, "K({s}) off U(t₀)");
        let g = u.generator(s)?;
        prop_assert!(
            line_point_incidence(g, x) <= TOL_CLASS3,
            "K({s}) off g({s})"
        );
    }
    if t0 > 0.05 && t0 < 0.95 {
        let section = u.section(developable::Plane::from_homogeneous(plane)?)?;
        let ts: Vec<f64> = grid(10).collect();
        let f: Vec<DVec4> = ts
            .iter()
            .map(|&s| (s - t0) * (s - t0) * k.eval_homogeneous(s).unwrap())
            .collect();
        let g: Vec<DVec4> = ts
            .iter()
            .map(|&s| section.eval_homogeneous(s).unwrap())
            .collect();
        assert_proportional(
            &f,
            &g,
            k.scale(),
            section.scale(),
            1e-8,
            "section = (s − t₀)²·K",
        )?;
    }
    Ok(())
}

/// The cubic developable through the conics of `u` at t₀ and t₁ is `u`:
/// the same line of regression and tangent planes (one common factor
/// each), a developable (2, 1) patch on the generators of `u`.
fn check_round_trip(u: &DualBezier, t0: f64, t1: f64) -> Result<(), TestCaseError> {
    let (k0, k1) = (tangent_plane_conic(u, t0)?, tangent_plane_conic(u, t1)?);
    let r = cubic_developable_through_conics(&k0, &k1, &ConicJoin::default())
        .map_err(|e| fail(format!("t₀ = {t0}, t₁ = {t1}: {e}")))?;
    prop_assert!(r.adjustment.is_none());
    let expected = u.line_of_regression()?;
    let ts: Vec<f64> = grid(8).collect();
    assert_same_curve(
        &expected,
        &r.line_of_regression,
        &ts,
        |t| t,
        TOL_CLASS3,
        "line of regression",
    )?;
    assert_same_curve(
        u,
        &r.tangent_planes,
        &ts,
        |t| t,
        TOL_CLASS3,
        "tangent planes",
    )?;
    for &t in &ts {
        let g = u.generator(t)?;
        for v in [0.0, 0.5, 1.0] {
            let x = r.surface.eval_homogeneous(t, v)?;
            prop_assert!(
                line_point_incidence(g, x) <= TOL_CLASS3,
                "S({t}, {v}) off g({t})"
            );
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(config_with_rejects(CASES))]

    #[test]
    fn eq_13_is_the_blossom_of_the_section(
        u in dual_bezier(2..=5, true),
        v in dual_bspline(2..=4, true, below_degree_minus_one),
        gamma in plane_vector(),
        raw in prop::collection::vec(0.0f64..1.0, 9),
    ) {
        check_section_blossom(&u.curve, plane(gamma), &raw)?;
        check_section_blossom(&v.curve, plane(gamma), &raw)?;
    }

    #[test]
    fn eq_13_gives_the_net_rows(u in dual_bezier(2..=5, false), seeds in reference_seeds()) {
        let Some((alpha, beta)) = reference_planes(&u.curve, &seeds) else {
            prop_assume!(false, "no reference planes");
            unreachable!()
        };
        check_net_rows(&u.curve, alpha, beta)?;
    }

    #[test]
    fn conics_in_tangent_planes_of_cubic_developables(
        u in dual_bezier(3..=3, true),
        t0 in 0.0f64..1.0,
        end in any::<bool>(),
    ) {
        check_tangent_plane_conic(&u.curve, if end { t0.round() } else { t0 })?;
    }

    #[test]
    fn two_conics_give_the_tangent_surface_of_the_twisted_cubic_back(
        map in projectivity(),
        t0 in 0.02f64..0.98,
        t1 in 0.02f64..0.98,
    ) {
        prop_assume!((t0 - t1).abs() >= 0.1);
        let u = osculating_planes().transformed(&map)?;
        check_round_trip(&u, t0, t1)?;
    }
}

#[test]
fn the_twisted_cubic_from_its_end_conics_and_with_a_vertex_at_infinity() {
    let u = osculating_planes();
    check_round_trip(&u, 0.05, 0.95).unwrap();
    check_round_trip(&u, 0.9, 0.3).unwrap();
    // Conics in the end planes: eq. 15 leaves B₀ and B₃ undetermined.
    let (k0, k1) = (
        tangent_plane_conic(&u, 0.0).unwrap(),
        tangent_plane_conic(&u, 1.0).unwrap(),
    );
    assert!(matches!(
        cubic_developable_through_conics(&k0, &k1, &ConicJoin::default()),
        Err(Error::ConicPair {
            condition: ConicCondition::CrossRatio,
            ..
        })
    ));
    let k2 = tangent_plane_conic(&u, 0.5).unwrap();
    assert!(cubic_developable_through_conics(&k2, &k1, &ConicJoin::default()).is_err());
    // w′ = w − 3x sends B₁ = (1/3, 0, 0) to infinity.
    let mut m = DMat4::IDENTITY;
    m.x_axis.w = -3.0;
    let map = Projectivity::new(m).unwrap();
    let v = u.transformed(&map).unwrap();
    let r = v.line_of_regression().unwrap();
    assert!(r.control_vectors()[1].w.abs() <= 1e-15 * r.scale());
    check_round_trip(&v, 0.2, 0.9).unwrap();
}

#[test]
fn a_wrong_weight_is_named_and_adjusted_back() {
    let u = osculating_planes();
    let (k0, k1) = (
        tangent_plane_conic(&u, 0.2).unwrap(),
        tangent_plane_conic(&u, 0.8).unwrap(),
    );
    let mut v = k0.control_vectors().to_vec();
    v[1] *= 1.1;
    let bent = developable::BezierCurve::new(v).unwrap();
    let e = cubic_developable_through_conics(&bent, &k1, &ConicJoin::default()).unwrap_err();
    match e {
        Error::ConicPair {
            condition: ConicCondition::FirstTangency,
            size,
        } => assert!((size - (1.21 - 1.0) / (1.21 + 1.0)).abs() < 1e-9, "{size}"),
        e => panic!("{e:?}"),
    }
    assert!(e.to_string().contains("does not touch the first conic"));
    let options = ConicJoin {
        adjust_weights: true,
        ..ConicJoin::default()
    };
    let r = cubic_developable_through_conics(&bent, &k1, &options).unwrap();
    let adj = r.adjustment.unwrap();
    assert!((adj.factors[0] * 1.1 - 1.0).abs() <= 1e-12, "{adj:?}");
    assert_eq!(adj.factors[1], 1.0);
    assert!(adj.displacement[0].unwrap() > 1e-3);
    // The adjusted conic is the original one again.
    for t in grid(8) {
        let (x, y) = (
            r.first.eval_homogeneous(t).unwrap(),
            k0.eval_homogeneous(t).unwrap(),
        );
        assert!(projective_gap(x, y) <= 1e-12 * y.length(), "t = {t}");
    }
    assert!(r.surface.developability_defect().unwrap() <= 1e-12);
}

#[test]
fn failed_conditions_are_named() {
    let u = osculating_planes();
    let (k0, k1) = (
        tangent_plane_conic(&u, 0.2).unwrap(),
        tangent_plane_conic(&u, 0.8).unwrap(),
    );
    let condition = |a: &developable::BezierCurve, b: &developable::BezierCurve| {
        match cubic_developable_through_conics(a, b, &ConicJoin::default()) {
            Err(Error::ConicPair { condition, .. }) => Some(condition),
            _ => None,
        }
    };
    // A₀ moved off the osculating plane at B₀ (within the conic's plane).
    let mut v = k0.control_vectors().to_vec();
    v[0] = v[0] + 0.1 * (v[1] - v[2]);
    let moved = developable::BezierCurve::new(v).unwrap();
    assert_eq!(
        condition(&moved, &k1),
        Some(ConicCondition::FirstOsculatingPlane)
    );
    let mut v = k0.control_vectors().to_vec();
    v[2] = v[2] + 0.1 * (v[1] - v[0]);
    let moved = developable::BezierCurve::new(v).unwrap();
    assert_eq!(
        condition(&moved, &k1),
        Some(ConicCondition::LastOsculatingPlane)
    );
    assert_eq!(condition(&k0, &k0), Some(ConicCondition::SamePlane));
    let line = developable::BezierCurve::new(vec![
        DVec4::W,
        DVec4::new(1.0, 0.0, 0.0, 1.0),
        DVec4::new(2.0, 0.0, 0.0, 1.0),
    ])
    .unwrap();
    assert_eq!(
        condition(&line, &k1),
        Some(ConicCondition::FirstConicDegenerate)
    );
    assert!(matches!(
        cubic_developable_through_conics(
            &u.line_of_regression().unwrap(),
            &k1,
            &ConicJoin::default()
        ),
        Err(Error::Degree { .. })
    ));
}

#[test]
fn negative_controls_the_checks_can_fail() {
    // A different developable's conics do not match the twisted cubic.
    let u = osculating_planes();
    let other = general_cubic();
    let r = (|| {
        let (k0, k1) = (
            tangent_plane_conic(&other, 0.1)?,
            tangent_plane_conic(&other, 0.9)?,
        );
        let r = cubic_developable_through_conics(&k0, &k1, &ConicJoin::default())?;
        let ts: Vec<f64> = grid(8).collect();
        assert_same_curve(
            &u,
            &r.tangent_planes,
            &ts,
            |t| t,
            TOL_CLASS3,
            "tangent planes",
        )
    })();
    assert!(matches!(r, Err(TestCaseError::Fail(_))));
}
