//! Rational tensor-product surfaces (`src/surface`): tessellation and grid
//! evaluation of an exact cylinder; on random converted developables
//! (`converted`): `transposed` (an involution, S′(u, t) = S(t, u)), the
//! Cartesian round trip `from_weighted` ∘ (`cartesian_rows`, `weights`),
//! G¹ `contact_along` the knot generator of the two halves of a split dual
//! B-spline, and `is_developable` (true for conversions, false for twisted
//! bilinear patches).
//!
//! The surface evaluators (points, partials, normals, Gaussian and mean
//! curvature, `developability_defect`) are also checked on every converted
//! developable, in `developable::conversion` (random) and
//! `developable::fixtures` (cones, cylinders, the tangent surface of the
//! twisted cubic).

use developable::{Plane, ToTensorProduct};
use glam::DVec4;

use crate::support::{cylinder, pl};

#[test]
fn cylinder_tessellation_and_grid() {
    let r = 2.0;
    let s = cylinder(r)
        .to_tensor_product(Plane::XY, pl(0.0, 0.0, 1.0, -3.0))
        .unwrap();
    let mesh = s.tessellate(10, 2).unwrap();
    assert_eq!((mesh.vertices.len(), mesh.triangles.len()), (33, 40));
    for (p, n) in mesh.vertices.iter().zip(&mesh.normals) {
        assert!((p.truncate().length() - r).abs() <= 1e-14 * r);
        assert!(n.cross(p.with_z(0.0) / r).length() <= 1e-13);
    }
    let ts = [0.0, 0.2, 0.5, 0.9, 1.0];
    let us = [0.0, 0.5, 1.0];
    let mut a = [DVec4::ZERO; 15];
    let mut b = [DVec4::ZERO; 15];
    s.grid_into(&ts, &us, &mut a).unwrap();
    s.grid_pointwise_into(&ts, &us, &mut b).unwrap();
    assert_eq!(a, b);
    for (k, x) in a.iter().enumerate() {
        assert_eq!(*x, s.eval_homogeneous(ts[k / 3], us[k % 3]).unwrap());
    }
}

/// Properties of the surfaces of random converted developables (dual
/// Bézier and B-spline curves of degree 2–5 between reference planes
/// across their generators, as in `developable::conversion`): transposing,
/// the Cartesian form of files, G¹ contact of the two halves of a split
/// curve, and the developability test.
mod converted {
    use developable::prelude::*;
    use glam::{DMat4, DVec3};
    use proptest::prelude::*;

    use crate::support::*;

    /// The patch of a random developable between the reference planes of
    /// the seeds, cuspidal edges allowed; the cases without a finite patch
    /// are assumed away, as in `developable::conversion`.
    fn converted<D: Developable>(
        c: &D,
        seeds: &ReferenceSeeds,
    ) -> Result<(Plane, Plane, RationalSurface), TestCaseError> {
        let planes = reference_planes(c, seeds);
        // No plane across all generators (they turn by a half-turn).
        prop_assume!(planes.is_some(), "no plane across all generators");
        let (alpha, beta) = planes.unwrap();
        match c.convert(alpha, beta, 1.0) {
            Ok(s) => Ok((alpha, beta, s)),
            // A section through infinity or a generator between the
            // sampled ones: rightly refused (`developable::robustness`).
            Err(e) if is_reference_rejection(&e) => Err(TestCaseError::reject(format!(
                "reference planes rejected: {e:?}"
            ))),
            Err(e) => Err(fail(format!("conversion failed: {e}"))),
        }
    }

    /// The largest homogeneous control point, the bound of |S(t, u)|: a
    /// converted net is clamped in both parameters, so S is a convex
    /// combination of its control points.
    fn net_scale(s: &RationalSurface) -> f64 {
        s.net().iter().map(|v| v.length()).fold(0.0, f64::max)
    }

    /// Tolerance of S′(u, t) = S(t, u) relative to [`net_scale`]: the two
    /// evaluations blend the same control points in the other order
    /// (de Boor along t, then along u, and vice versa), convex
    /// combinations of degree ≤ 8 in t and 1 in u, each with a relative
    /// rounding error of a few (p + q)·ε ≈ 2e-15 (measured: ≤ 6.1e-16 over
    /// 2 × 10 000 cases).
    const TRANSPOSED: f64 = 1e-13;

    // -----------------------------------------------------------------------
    // Transposing
    // -----------------------------------------------------------------------

    /// `transposed()` swaps the parameters: twice is the identity (exactly),
    /// the net and the knot vectors are swapped, S′(u, t) = S(t, u), and
    /// the developability figures agree (documented: the same figure).
    fn check_transposed(s: &RationalSurface, at: &[(f64, f64)]) -> Result<(), TestCaseError> {
        let r = s.transposed();
        prop_assert_eq!(&r.transposed(), s, "transposed twice");
        let (p, q) = s.degrees();
        prop_assert_eq!(r.degrees(), (q, p));
        let (nt, nu) = s.control_counts();
        prop_assert_eq!(r.control_counts(), (nu, nt));
        prop_assert_eq!(r.knots_t(), s.knots_u());
        prop_assert_eq!(r.knots_u(), s.knots_t());
        prop_assert_eq!((r.domain_t(), r.domain_u()), (s.domain_u(), s.domain_t()));
        let (rows, swapped) = (s.rows(), r.rows());
        for (i, row) in rows.iter().enumerate() {
            for (j, v) in row.iter().enumerate() {
                prop_assert_eq!(swapped[j][i], *v, "P′[{}][{}]", j, i);
            }
        }
        let scale = net_scale(s);
        let ((t0, t1), (u0, u1)) = (s.domain_t(), s.domain_u());
        for &(a, b) in at {
            let (t, u) = (t0 + a * (t1 - t0), u0 + b * (u1 - u0));
            let x = s.eval_homogeneous(t, u).map_err(fail)?;
            let y = r.eval_homogeneous(u, t).map_err(fail)?;
            let e = (x - y).length();
            prop_assert!(
                e <= TRANSPOSED * scale,
                "S′({u}, {t}) = {y} ≠ S({t}, {u}) = {x} (error {e:e}, scale {scale:e})"
            );
        }
        prop_assert_eq!(r.developability_defect(), s.developability_defect());
        prop_assert_eq!(r.is_developable(1e-9), s.is_developable(1e-9));
        Ok(())
    }

    proptest! {
        #![proptest_config(config_with_rejects(CASES))]

        #[test]
        fn transposing_converted_bezier_developables(
            c in dual_bezier(2..=5, true),
            seeds in reference_seeds(),
            at in unit_square_samples(),
        ) {
            let (_, _, s) = converted(&c.curve, &seeds)?;
            check_transposed(&s, &at)?;
        }

        #[test]
        fn transposing_converted_bspline_developables(
            c in dual_bspline(2..=5, true, below_degree),
            seeds in reference_seeds(),
            at in unit_square_samples(),
        ) {
            let (_, _, s) = converted(&c.curve, &seeds)?;
            check_transposed(&s, &at)?;
        }
    }

    // -----------------------------------------------------------------------
    // The Cartesian form: points and weights
    // -----------------------------------------------------------------------

    /// Tolerance of the rebuilt net, relative to each control point: the
    /// Cartesian point p = X/w and the rebuilt w·p round each coordinate
    /// twice (≤ 2ε ≈ 4.4e-16 relative), the weight passes unchanged
    /// (measured: ≤ 2.1e-16 over 10 000 cases).
    const CARTESIAN_NET: f64 = 1e-15;

    /// `from_weighted(knots, knots, cartesian_rows(), weights())` rebuilds
    /// the net (weights exactly, points to rounding) and the surface.
    fn check_cartesian_round_trip(
        s: &RationalSurface,
        at: &[(f64, f64)],
    ) -> Result<(), TestCaseError> {
        let rows = s.cartesian_rows();
        // A control point at infinity (|w| ≤ 1e-12·‖P‖) has no Cartesian
        // form: `from_weighted` cannot express that net.
        prop_assume!(
            rows.iter().flatten().all(Option::is_some),
            "a control point at infinity"
        );
        let points: Vec<Vec<DVec3>> = rows
            .into_iter()
            .map(|row| row.into_iter().map(Option::unwrap).collect())
            .collect();
        let weights = s.weights();
        for (i, row) in s.rows().iter().enumerate() {
            for (j, v) in row.iter().enumerate() {
                prop_assert_eq!(weights[i][j], v.w);
                prop_assert_eq!(s.weight(i, j), Some(v.w));
            }
        }
        let again = RationalSurface::from_weighted(
            s.knots_t().clone(),
            s.knots_u().clone(),
            &points,
            &weights,
        )
        .map_err(fail)?;
        prop_assert_eq!(again.knots_t(), s.knots_t());
        prop_assert_eq!(again.knots_u(), s.knots_u());
        prop_assert_eq!(again.weights(), weights);
        for (a, b) in again.net().iter().zip(s.net()) {
            let e = (*a - *b).length();
            prop_assert!(
                e <= CARTESIAN_NET * b.length(),
                "rebuilt control point {a} ≠ {b} (error {e:e})"
            );
        }
        // The surface: convex combinations of control points that moved by
        // ≤ 1e-15 of the largest (plus both evaluations' rounding).
        let scale = net_scale(s);
        let ((t0, t1), (u0, u1)) = (s.domain_t(), s.domain_u());
        for &(a, b) in at {
            let (t, u) = (t0 + a * (t1 - t0), u0 + b * (u1 - u0));
            let (x, y) = (
                s.eval_homogeneous(t, u).map_err(fail)?,
                again.eval_homogeneous(t, u).map_err(fail)?,
            );
            prop_assert!(
                (x - y).length() <= TRANSPOSED * scale,
                "S({t}, {u}): {x} vs rebuilt {y}"
            );
        }
        Ok(())
    }

    proptest! {
        #![proptest_config(config_with_rejects(CASES))]

        #[test]
        fn converted_nets_round_trip_through_points_and_weights(
            c in dual_bezier(2..=5, true),
            d in dual_bspline(2..=5, true, below_degree),
            seeds in reference_seeds(),
            at in unit_square_samples(),
        ) {
            // One of the two is enough for a case (most pairs of seeds
            // fit one developable only).
            let mut any = false;
            for result in [converted(&c.curve, &seeds), converted(&d.curve, &seeds)] {
                match result {
                    Ok((_, _, s)) => {
                        any = true;
                        check_cartesian_round_trip(&s, &at)?;
                    }
                    Err(TestCaseError::Reject(_)) => {}
                    Err(e) => return Err(e),
                }
            }
            prop_assume!(any, "neither developable has a finite patch");
        }
    }

    // -----------------------------------------------------------------------
    // G¹ contact of the halves of a split developable
    // -----------------------------------------------------------------------

    /// Contact tolerances: distances relative to the model size and angles
    /// in radians. The two halves share the generator at the knot up to the
    /// rounding of knot insertion (≈ 1e-15 relative) and their tangent
    /// plane along it (the curve is C² there, so `S_t` is continuous); the
    /// documented floor for one surface split in two is 1e-16 … 1e-13, and
    /// the recommended tolerance 1e-9 (measured over 10 000 cases: distances
    /// ≤ 4e-14, angles ≤ 3.6e-11 — the largest next to a point of
    /// regression, where the across-edge direction is short).
    const CONTACT: f64 = 1e-9;

    /// Splitting the dual curve at an interior knot k and converting both
    /// halves between the same planes gives two patches that meet with G¹
    /// contact along the generator at k (the last of the first, the first
    /// of the second, running the same way), each the whole patch on its
    /// half; the two first generators do not meet. Patches with a cuspidal
    /// edge included: the tangent plane along a generator is the same on
    /// both sides of its point of regression, and `S_t` is continuous at k
    /// (interior multiplicities ≤ m − 2), so the kink angle vanishes there
    /// too (only a sample within ~1e-6 of the point of regression, where
    /// the across-edge direction nearly vanishes, would be ill-conditioned).
    fn check_split(
        c: &DualBSpline,
        seeds: &ReferenceSeeds,
        pick: prop::sample::Index,
    ) -> Result<(), TestCaseError> {
        let (a, b) = c.domain();
        let interior = |c: &DualBSpline| -> Vec<f64> {
            c.knots()
                .distinct()
                .into_iter()
                .map(|(k, _)| k)
                .filter(|&k| k > a && k < b)
                .collect()
        };
        // A curve without interior knots gets one in the middle (a simple
        // knot: the same curve, C^{m−1} there).
        let c = if interior(c).is_empty() {
            c.insert_knot(0.5 * (a + b)).map_err(fail)?
        } else {
            c.clone()
        };
        let knots = interior(&c);
        let k = knots[pick.index(knots.len())];
        let (alpha, beta, whole) = converted(&c, seeds)?;
        let (left, right) = c.split(k).map_err(fail)?;
        prop_assert_eq!((left.domain(), right.domain()), ((a, k), (k, b)));
        // Parts of a finite patch: both convert.
        let first = left
            .convert(alpha, beta, 1.0)
            .map_err(|e| fail(format!("[{a}, {k}] does not convert: {e}")))?;
        let second = right
            .convert(alpha, beta, 1.0)
            .map_err(|e| fail(format!("[{k}, {b}] does not convert: {e}")))?;
        let contact = first
            .contact_along(Edge::TEnd, &second, Edge::TStart, CONTACT, CONTACT)
            .map_err(fail)?;
        prop_assert!(
            contact.is_g1() && !contact.reversed,
            "split at {k}: {contact:?}"
        );
        // Not vacuous: the first generators of the halves (at a and at k,
        // k − a ≥ 1/8) are other lines (measured: ≥ 4e-5 of the model size
        // apart over 10 000 cases).
        let apart = first
            .contact_along(Edge::TStart, &second, Edge::TStart, CONTACT, CONTACT)
            .map_err(fail)?;
        prop_assert!(!apart.is_g0(), "first generators at {a} and {k}: {apart:?}");
        // Each half is the whole patch on its part of the domain (the same
        // rows, oriented alike): S_half(t, u) = S(t, u) up to the rounding
        // of knot insertion and of the blossoms, relative to the net
        // (a few dozen roundings: ≲ 1e-13; measured ≤ 6.8e-14).
        let scale = net_scale(&whole)
            .max(net_scale(&first))
            .max(net_scale(&second));
        for (half, lo, hi) in [(&first, a, k), (&second, k, b)] {
            for &x in &SAMPLES {
                for &u in &U_SAMPLES {
                    let t = lo + x * (hi - lo);
                    let (p, q) = (
                        whole.eval_homogeneous(t, u).map_err(fail)?,
                        half.eval_homogeneous(t, u).map_err(fail)?,
                    );
                    prop_assert!(
                        (p - q).length() <= 1e-11 * scale,
                        "half on [{lo}, {hi}] at ({t}, {u}): {q} vs whole {p}"
                    );
                }
            }
        }
        Ok(())
    }

    proptest! {
        #![proptest_config(config_with_rejects(CASES))]

        #[test]
        fn halves_of_a_split_developable_meet_with_g1_contact(
            c in dual_bspline(3..=5, true, below_degree_minus_one),
            seeds in reference_seeds(),
            pick in any::<prop::sample::Index>(),
        ) {
            check_split(&c.curve, &seeds, pick)?;
        }
    }

    // -----------------------------------------------------------------------
    // The developability test
    // -----------------------------------------------------------------------

    /// Converted developables are developable at the recommended 1e-9, and
    /// so are their transposes (the assumption of
    /// `developable::conversion`: both rows stay ≥ 1e-3 of their scale away
    /// from zero, since the defect normalizes its columns and a row near a
    /// base point is the difference of much larger terms). Measured: the
    /// figure δ̃ of `is_developable` stays ≤ 3.5e-13 over 2 × 5 000 cases.
    fn check_developable(
        c: &impl Developable,
        seeds: &ReferenceSeeds,
    ) -> Result<(), TestCaseError> {
        let (_, _, s) = converted(c, seeds)?;
        let ts = interior_params(c, &SAMPLES);
        for j in 0..2 {
            let row = s.column_curve(j).map_err(fail)?;
            let worst = ts
                .iter()
                .map(|&t| row.eval_homogeneous(t).map(|v| v.length() / row.scale()))
                .collect::<Result<Vec<f64>, _>>()
                .map_err(fail)?
                .into_iter()
                .fold(f64::INFINITY, f64::min);
            prop_assume!(worst >= 1e-3, "a row comes close to a base point");
        }
        prop_assert_eq!(s.is_developable(1e-9), Ok(true));
        prop_assert_eq!(s.transposed().is_developable(1e-9), Ok(true));
        Ok(())
    }

    /// The hyperbolic paraboloid z = xy over [0, 1]² (a bilinear patch of
    /// four non-coplanar corners, twisted: δ̃ ≈ 0.5) moved by an affine map
    /// of Hadamard ratio ≥ 0.2 is clearly not developable; the affine image
    /// of a flat quadrilateral (corners (0,0), (1,0), (0,1), (1.3, 0.8) in
    /// z = 0) is. Both are ruled in t and u.
    fn check_bilinear(map: &Projectivity) -> Result<(), TestCaseError> {
        let m: DMat4 = map.matrix();
        let net = |p: [[DVec3; 2]; 2]| {
            let rows = p
                .iter()
                .map(|row| row.iter().map(|x| m * x.extend(1.0)).collect())
                .collect();
            RationalSurface::from_bezier_net(rows).map_err(fail)
        };
        let twisted = net([
            [DVec3::new(0.0, 0.0, 0.0), DVec3::new(0.0, 1.0, 0.0)],
            [DVec3::new(1.0, 0.0, 0.0), DVec3::new(1.0, 1.0, 1.0)],
        ])?;
        prop_assert_eq!(twisted.is_developable(1e-9), Ok(false));
        prop_assert_eq!(twisted.transposed().is_developable(1e-9), Ok(false));
        // Far from the threshold, not at it (measured over 5 000 maps:
        // 0.011 ≤ δ̃ ≤ 0.9).
        prop_assert_eq!(twisted.is_developable(1e-3), Ok(false));
        let flat = net([
            [DVec3::new(0.0, 0.0, 0.0), DVec3::new(0.0, 1.0, 0.0)],
            [DVec3::new(1.0, 0.0, 0.0), DVec3::new(1.3, 0.8, 0.0)],
        ])?;
        prop_assert_eq!(flat.is_developable(1e-9), Ok(true));
        prop_assert_eq!(flat.transposed().is_developable(1e-9), Ok(true));
        Ok(())
    }

    proptest! {
        #![proptest_config(config_with_rejects(CASES))]

        #[test]
        fn converted_bezier_developables_are_developable(
            c in dual_bezier(2..=5, true),
            seeds in reference_seeds(),
        ) {
            check_developable(&c.curve, &seeds)?;
        }

        #[test]
        fn converted_bspline_developables_are_developable(
            c in dual_bspline(2..=5, true, below_degree),
            seeds in reference_seeds(),
        ) {
            check_developable(&c.curve, &seeds)?;
        }

        #[test]
        fn twisted_bilinear_patches_are_not_developable(map in affinity()) {
            check_bilinear(&map)?;
        }
    }
}
