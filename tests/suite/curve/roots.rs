//! Variation diminishing, roots and sign changes: the number of roots of
//! H·C(t) is at most the number of sign changes of H·Dᵢ, every reported
//! root is a root, a dual element through a curve element gives a root
//! there, and a curve inside the dual element has `roots` = `None`.

use developable::{Element, Plane, Point, RationalBSpline, RationalBezier, RationalCurve};
use glam::DVec4;
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;

use crate::support::*;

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
    let h = <C::Element as Element>::Dual::from_vector(hv)?;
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
    let dual = E::Dual::from_vector(h)?;
    prop_assert!(
        curve.roots(dual).is_none(),
        "expected None, got {:?}",
        curve.roots(dual)
    );
    prop_assert_eq!(curve.sign_changes(dual), 0);
    Ok(())
}

proptest! {
    #![proptest_config(config(CASES))]

    #[test]
    fn variation_diminishing_bezier_points(c in bezier::<Point>(), h in arb_plane()) {
        check_variation_diminishing(&c, h)?;
    }

    #[test]
    fn variation_diminishing_bezier_planes(c in bezier::<Plane>(), h in arb_point()) {
        check_variation_diminishing(&c, h)?;
    }

    #[test]
    fn variation_diminishing_bspline_points(c in bspline::<Point>(), h in arb_plane()) {
        check_variation_diminishing(&c, h)?;
    }

    #[test]
    fn variation_diminishing_bspline_planes(c in bspline::<Plane>(), h in arb_point()) {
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
            RationalBSpline::<Point>::new(kv.clone(), v).ok().map(|c| Box::new(c) as _)
        })?;
        check_roots_identically_zero::<Plane>(u.control_vectors().to_vec(), raw, |v| {
            RationalBezier::<Plane>::new(v).ok().map(|c| Box::new(c) as _)
        })?;
    }
}
