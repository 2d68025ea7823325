//! Exchange files (`src/export`): on random converted developables (dual
//! Bézier and B-spline curves of degree 2–5 with control planes of either
//! sign, between reference planes across their generators, as in
//! `surface::converted`), `exchange_net` gives positive weights and the
//! same surface, `write_step` → `read_step` gives back its Cartesian net
//! bit for bit, and the binary and ASCII STL files of its mesh hold the
//! same numbers. Reading the files with `OpenCASCADE` and ezdxf is
//! `scripts/readback.py` (CI).

use developable::prelude::*;
use developable::{ExportDefect, StepOptions, exchange_net, read_step, write_step};
use glam::DVec3;
use proptest::prelude::*;

use crate::support::*;

/// The patch of a random developable between the reference planes of the
/// seeds; the cases without a finite patch are assumed away.
fn converted<D: Developable>(
    c: &D,
    seeds: &ReferenceSeeds,
) -> Result<RationalSurface, TestCaseError> {
    let planes = reference_planes(c, seeds);
    prop_assume!(planes.is_some(), "no plane across all generators");
    let (alpha, beta) = planes.unwrap();
    match c.convert(alpha, beta, 1.0) {
        Ok(s) => Ok(s),
        Err(e) if is_reference_rejection(&e) => Err(TestCaseError::reject(format!(
            "reference planes rejected: {e:?}"
        ))),
        Err(e) => Err(fail(format!("conversion failed: {e}"))),
    }
}

/// The surface as a file stores it and a reader rebuilds it: the Cartesian
/// poles and weights of the net given to `from_weighted`.
fn cartesian_form(s: &RationalSurface) -> RationalSurface {
    let points: Vec<Vec<DVec3>> = s
        .cartesian_rows()
        .into_iter()
        .map(|row| row.into_iter().map(|p| p.expect("finite pole")).collect())
        .collect();
    RationalSurface::from_weighted(
        s.knots_t().clone(),
        s.knots_u().clone(),
        &points,
        &s.weights(),
    )
    .unwrap()
}

/// Tolerance of the refined surface against the given one, relative to the
/// largest Cartesian pole of the refined net (a bound of |S| there, the
/// weights being positive). Each inserted knot rewrites the local poles
/// by convex combinations (error ≈ 2ε per insertion on the homogeneous
/// vectors); the division by w adds the condition of the weights, which
/// may be small where the given net changed sign. Measured: ≤ 1.3e-15
/// over 2 × 2 000 cases, 45 % of them refined (mixed signs), none refused.
const REFINED: f64 = 1e-13;

fn check(s: &RationalSurface, at: &[(f64, f64)]) -> Result<(), TestCaseError> {
    let e = match exchange_net(s) {
        Ok(e) => e,
        // A weight function this close to zero inside the patch: rightly
        // refused (the unit tests check the cases).
        Err(Error::Export(
            ExportDefect::WeightRefinementLimit { .. } | ExportDefect::NonPositiveWeight { .. },
        )) => {
            return Err(TestCaseError::reject("weight function too close to zero"));
        }
        Err(err) => return Err(fail(format!("exchange_net: {err}"))),
    };
    prop_assert!(
        e.weights().iter().flatten().all(|&w| w > 0.0),
        "weights {:?}",
        e.weights()
    );
    prop_assert!(e.knots_t().is_clamped() && e.knots_u().is_clamped());
    prop_assert_eq!((e.domain_t(), e.domain_u()), (s.domain_t(), s.domain_u()));
    let scale = e
        .cartesian_rows()
        .iter()
        .flatten()
        .flatten()
        .map(|p| p.length())
        .fold(0.0, f64::max);
    let ((t0, t1), (u0, u1)) = (s.domain_t(), s.domain_u());
    for &(a, b) in at {
        let (t, u) = (t0 + a * (t1 - t0), u0 + b * (u1 - u0));
        let (Ok(x), Ok(y)) = (s.point(t, u), e.point(t, u)) else {
            return Err(fail(format!("no point at ({t}, {u})")));
        };
        let err = (x - y).length();
        prop_assert!(
            err <= REFINED * scale,
            "S({t}, {u}): {x} vs {y} (error {err:e}, scale {scale:e})"
        );
    }
    let text = write_step(std::slice::from_ref(s), &StepOptions::default()).map_err(fail)?;
    prop_assert_eq!(text.matches("RATIONAL_B_SPLINE_SURFACE(").count(), 1);
    let back = read_step(&text).map_err(fail)?;
    prop_assert_eq!(back, vec![cartesian_form(&e)], "read_step ∘ write_step");
    // STL: ASCII and binary hold the same f32 figures.
    let mesh = s.tessellate(6, 2).map_err(fail)?;
    let (mut bin, mut ascii) = (Vec::new(), Vec::new());
    mesh.write_stl_binary(&mut bin).map_err(fail)?;
    mesh.write_stl_ascii(&mut ascii).map_err(fail)?;
    prop_assert_eq!(bin.len(), 84 + 50 * mesh.triangles.len());
    let text = String::from_utf8(ascii).map_err(fail)?;
    let from_ascii: Vec<u32> = text
        .lines()
        .filter_map(|l| {
            l.trim()
                .strip_prefix("facet normal ")
                .or_else(|| l.trim().strip_prefix("vertex "))
        })
        .flat_map(|l| {
            l.split(' ')
                .map(|x| x.parse::<f32>().map(f32::to_bits).unwrap_or(u32::MAX))
        })
        .collect();
    let from_binary: Vec<u32> = bin[84..]
        .chunks(50)
        .flat_map(|r| {
            (0..12).map(move |k| {
                u32::from_le_bytes([r[4 * k], r[4 * k + 1], r[4 * k + 2], r[4 * k + 3]])
            })
        })
        .collect();
    prop_assert_eq!(from_ascii, from_binary);
    Ok(())
}

proptest! {
    #![proptest_config(config_with_rejects(CASES))]

    #[test]
    fn step_round_trip_of_converted_bezier_developables(
        c in dual_bezier(2..=5, true),
        seeds in reference_seeds(),
        at in unit_square_samples(),
    ) {
        let s = converted(&c.curve, &seeds)?;
        check(&s, &at)?;
    }

    #[test]
    fn step_round_trip_of_converted_bspline_developables(
        c in dual_bspline(2..=5, true, below_degree),
        seeds in reference_seeds(),
        at in unit_square_samples(),
    ) {
        let s = converted(&c.curve, &seeds)?;
        check(&s, &at)?;
    }
}

/// A net with a negative weight in every row of a converted developable
/// shape: the refined net is positive, the surface and the file agree.
#[test]
fn negative_middle_weights_are_refined_away() {
    let p = |x: f64, y: f64, z: f64, w: f64| glam::DVec4::new(w * x, w * y, w * z, w);
    let s = RationalSurface::from_bezier_net(vec![
        vec![p(1.0, 0.0, 0.0, 1.0), p(1.0, 0.0, 3.0, 1.0)],
        vec![p(1.0, 1.0, 0.0, -0.6), p(1.0, 1.0, 3.0, -0.6)],
        vec![p(0.0, 1.0, 0.0, 1.0), p(0.0, 1.0, 3.0, 1.0)],
    ])
    .unwrap();
    let e = exchange_net(&s).unwrap();
    assert!(e.control_counts().0 > 3 && e.weights().iter().flatten().all(|&w| w > 0.0));
    let back = read_step(&write_step(&[s], &StepOptions::default()).unwrap()).unwrap();
    assert_eq!(back, vec![cartesian_form(&e)]);
}
