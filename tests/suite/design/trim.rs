//! Trimmed (N, 1) patches (§5): random dual Bézier and B-spline
//! developables converted between random reference planes, trimmed along
//! random polynomial graphs u₀(t) < u₁(t) over the whole t-domain. The
//! boundaries are S(t, uⱼ(t)) evaluated on the original patch, every point
//! lies on the original tangent plane and generator, the result is
//! developable, the knots gain the trim degree, and u₀ ≡ 0, u₁ ≡ 1 gives
//! back the net (Bézier) or the point set (B-spline).

use developable::prelude::*;
use proptest::collection::vec;
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;

use crate::support::*;

/// Scale-free tolerance of the pointwise comparisons (Bernstein products
/// and elevations of ≤ 9 terms on well-conditioned samples): ≲ 1e-13.
const GAP: f64 = 1e-10;

/// Tolerance of `developability_defect` (unit columns, 0 ≤ δ ≤ 1) on rows
/// well-conditioned to three digits, as in the conversion properties.
const DEFECT: f64 = 1e-9;

/// Tolerance of the boundaries and of the identity trim against the
/// original rows, relative to the largest control vector: a Bernstein
/// product, an elevation, the span join and two de Boor evaluations of
/// ≤ 13 terms, each a convex combination (rounding ≲ 20ε; measured
/// ≤ 9e-16 over 2 000 cases of each form).
const SAME_POINT: f64 = 1e-13;

fn developable_patch<C: ToTensorProduct>(
    c: &C,
    seeds: &ReferenceSeeds,
) -> Result<RationalSurface, TestCaseError> {
    let planes = reference_planes(c, seeds);
    prop_assume!(planes.is_some(), "no plane across all generators");
    let (alpha, beta) = planes.unwrap();
    let options = Conversion {
        allow_cuspidal_edge: true,
        ..Conversion::default()
    };
    let s = c.to_tensor_product_with(alpha, beta, &options);
    prop_assume!(
        !matches!(&s, Err(e) if is_reference_rejection(e)),
        "reference planes rejected: {:?}",
        s
    );
    s.map_err(fail)
}

/// The properties shared by both forms; returns the trimmed patch.
fn check_trimmed<C: ToTensorProduct>(
    u: &C,
    s: &RationalSurface,
    u0: &ScalarBezier,
    u1: &ScalarBezier,
) -> Result<RationalSurface, TestCaseError> {
    let trimmed = trimmed_patch(s, u0, u1);
    // Extending beyond α or β may reach infinity: then refused.
    prop_assume!(
        !matches!(
            trimmed,
            Err(Error::TrimCurveAtInfinity { .. } | Error::TrimSegmentAtInfinity { .. })
        ),
        "{:?}",
        trimmed
    );
    let x = trimmed.map_err(fail)?;
    let p = s.degrees().0;
    let d = u0.degree().max(u1.degree());
    prop_assert_eq!(x.degrees(), (p + d, 1));
    prop_assert_eq!(x.domain_t(), s.domain_t());
    let (a, b) = s.domain_t();
    // Every interior knot of multiplicity μ appears D + μ times, no other.
    let inside = |k: &KnotVector| -> Vec<(f64, usize)> {
        k.distinct()
            .into_iter()
            .filter(|&(value, _)| value > a && value < b)
            .collect()
    };
    let expected: Vec<(f64, usize)> = inside(s.knots_t())
        .into_iter()
        .map(|(value, mu)| (value, mu + d))
        .collect();
    prop_assert_eq!(inside(x.knots_t()), expected);
    let scale = s.net().iter().map(|v| v.length()).fold(0.0, f64::max);
    let (ra, rb) = (s.column_curve(0).unwrap(), s.column_curve(1).unwrap());
    // S(t, u) = (1 − u)·A(t) + u·B(t) for any real u (evaluated here
    // directly: the surface's own evaluation is limited to u ∈ [0, 1]).
    let compose = |t: f64, u: f64| {
        (1.0 - u) * ra.eval_homogeneous(t).unwrap() + u * rb.eval_homogeneous(t).unwrap()
    };
    let mut checked = 0;
    for t in params(u) {
        // The trim functions' parameter: [a, b] mapped onto [0, 1].
        let s_of = ((t - a) / (b - a)).clamp(0.0, 1.0);
        // The boundaries are the compositions S(t, uⱼ(t)), exactly (same scale).
        for (v, f) in [(0.0, u0), (1.0, u1)] {
            let y = x.eval_homogeneous(t, v).unwrap();
            let z = compose(t, f.eval(s_of).unwrap());
            prop_assert!(
                (y - z).length() <= SAME_POINT * scale,
                "boundary {} at {}: {} vs {}",
                v,
                t,
                y,
                z
            );
        }
        let plane_t = u.eval(t).unwrap().homogeneous();
        let g = u.generator(t).unwrap();
        for v in U_SAMPLES {
            let y = x.eval_homogeneous(t, v).unwrap();
            if !(y.length() >= 1e-3 * scale) {
                continue;
            }
            checked += 1;
            prop_assert!(incidence(plane_t, y) <= GAP, "off U({}) at v = {}", t, v);
            prop_assert!(
                line_point_incidence(g, y) <= GAP,
                "off the generator at {}",
                t
            );
        }
    }
    prop_assume!(checked >= 20, "too few well-conditioned samples");
    let rows = [x.column_curve(0).unwrap(), x.column_curve(1).unwrap()];
    let worst = rows
        .iter()
        .map(|row| {
            (0..=32)
                .map(|k| {
                    let t = (a + (b - a) * k as f64 / 32.0).min(b);
                    row.eval_homogeneous(t).unwrap().length() / row.scale()
                })
                .fold(f64::INFINITY, f64::min)
        })
        .fold(f64::INFINITY, f64::min);
    if worst >= 1e-3 {
        let defect = x.developability_defect().map_err(fail)?;
        prop_assert!(defect <= DEFECT, "developability defect {:e}", defect);
    }
    Ok(x)
}

proptest! {
    #![proptest_config(config_with_rejects(CASES))]

    #[test]
    fn trimmed_patches_lie_on_the_surface(
        c in dual_bezier(2..=4, true),
        seeds in reference_seeds(),
        lo in vec(-0.3f64..0.45, 1..=4),
        hi in vec(0.55f64..1.3, 1..=4),
    ) {
        let u = &c.curve;
        let s = developable_patch(u, &seeds)?;
        let (u0, u1) = (ScalarBezier::new(lo).unwrap(), ScalarBezier::new(hi).unwrap());
        check_trimmed(u, &s, &u0, &u1)?;
        let scale = s.net().iter().map(|v| v.length()).fold(0.0, f64::max);
        // The identity trim is the net, degree elevated (exactly, up to rounding).
        let zero = ScalarBezier::constant(0.0).unwrap();
        let one = ScalarBezier::new(vec![1.0; u1.degree() + 1]).unwrap();
        let id = trimmed_patch(&s, &zero, &one).map_err(fail)?;
        let n = id.degrees().0;
        let mut elevated = s.column_curve(0).unwrap();
        let mut elevated1 = s.column_curve(1).unwrap();
        while elevated.degree() < n {
            elevated = elevated.elevated().unwrap();
            elevated1 = elevated1.elevated().unwrap();
        }
        for (a, b) in id.column(0).unwrap().iter().zip(elevated.control_vectors()) {
            prop_assert!((*a - *b).length() <= 1e-14 * scale);
        }
        for (a, b) in id.column(1).unwrap().iter().zip(elevated1.control_vectors()) {
            prop_assert!((*a - *b).length() <= 1e-14 * scale);
        }
    }

    #[test]
    fn trimmed_bspline_patches_lie_on_the_surface(
        c in dual_bspline(2..=4, true, below_degree),
        seeds in reference_seeds(),
        lo in vec(-0.3f64..0.45, 1..=4),
        hi in vec(0.55f64..1.3, 1..=4),
    ) {
        let u = &c.curve;
        let s = developable_patch(u, &seeds)?;
        let (u0, u1) = (ScalarBezier::new(lo).unwrap(), ScalarBezier::new(hi).unwrap());
        check_trimmed(u, &s, &u0, &u1)?;
        // The identity trim is the same point set (and the same homogeneous
        // vectors: nothing is rescaled).
        let scale = s.net().iter().map(|v| v.length()).fold(0.0, f64::max);
        let zero = ScalarBezier::constant(0.0).unwrap();
        let one = ScalarBezier::new(vec![1.0; u1.degree() + 1]).unwrap();
        let id = trimmed_patch(&s, &zero, &one).map_err(fail)?;
        for t in params(u) {
            for v in U_SAMPLES {
                let (x, y) = (id.eval_homogeneous(t, v).unwrap(), s.eval_homogeneous(t, v).unwrap());
                prop_assert!((x - y).length() <= SAME_POINT * scale, "identity at ({}, {}): {} vs {}", t, v, x, y);
            }
        }
    }
}

#[test]
fn crossing_trim_curves_are_refused() {
    let u = general_cubic();
    let s = u
        .to_tensor_product(Plane::XY, pl(0.0, 0.0, 1.0, -0.5))
        .unwrap();
    let u0 = ScalarBezier::new(vec![0.0, 1.0, 0.0]).unwrap();
    let u1 = ScalarBezier::constant(0.5).unwrap();
    // 2t(1 − t) = 1/2 at t = 1/2 (a double root: the curves touch).
    assert!(
        matches!(trimmed_patch(&s, &u0, &u1), Err(Error::TrimCurvesMeet { t }) if (t - 0.5).abs() < 1e-6)
    );
}
