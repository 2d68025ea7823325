//! Shared proptest strategies and comparison helpers for the integration
//! tests: random homogeneous vectors, points, planes, projectivities, knot
//! vectors (clamped and unclamped, with random multiplicities) and rational
//! Bézier / B-spline curves of points and of planes of degrees 1–5.

// Every test crate uses a different subset of these helpers.
#![allow(dead_code)]

use std::ops::RangeInclusive;

use developable::{
    Element, KnotVector, Plane, Point, Projectivity, RationalBSpline, RationalBezier,
    RationalCurve, projective_distance,
};
use glam::{DMat4, DVec3, DVec4};
use proptest::collection::vec;
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;

/// Highest degree of the random curves.
pub const MAX_TEST_DEGREE: usize = 5;

/// Cases per property: modest, so that the whole suite stays fast on two cores.
pub const CASES: u32 = 256;

/// The proptest configuration of every property in the suite.
/// Failures are not persisted to regression files: the suite runs from
/// several checkouts, and a failing case is printed in full anyway.
/// `DEV_CASES=n` in the environment overrides the count (for a long run).
pub fn config() -> ProptestConfig {
    let cases = std::env::var("DEV_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(CASES);
    ProptestConfig {
        failure_persistence: None,
        ..ProptestConfig::with_cases(cases)
    }
}

// ---------------------------------------------------------------------------
// Vectors and elements
// ---------------------------------------------------------------------------

/// A homogeneous 4-vector with coordinates in [−1, 1] and norm ≥ 1/4 (so it
/// is a valid point or plane, not close to the zero vector). Weights of
/// either sign occur: the algorithms are projective and must not care.
pub fn homogeneous() -> impl Strategy<Value = DVec4> {
    prop::array::uniform4(-1.0f64..1.0)
        .prop_map(DVec4::from_array)
        .prop_filter("too close to the zero vector", |v| v.length() >= 0.25)
}

/// The homogeneous vector (ω·p, ω) of a Cartesian point p ∈ [−1, 1]³ with a
/// positive weight ω ∈ [1/2, 2]: the curves built from these stay finite,
/// so that their Cartesian geometry (curvature, torsion) is defined.
pub fn weighted_point() -> impl Strategy<Value = DVec4> {
    (prop::array::uniform3(-1.0f64..1.0), 0.5f64..2.0)
        .prop_map(|(p, w)| (DVec3::from_array(p) * w).extend(w))
}

/// A random element (point or plane) of the given kind.
pub fn element<E: Element>() -> impl Strategy<Value = E> {
    homogeneous().prop_map(|v| E::try_from_vector(v).expect("valid vector"))
}

/// A random point (any weight, possibly at infinity).
pub fn point() -> impl Strategy<Value = Point> {
    element::<Point>()
}

/// A random plane (possibly the plane at infinity).
pub fn plane() -> impl Strategy<Value = Plane> {
    element::<Plane>()
}

/// A non-zero factor of either sign with magnitude in [1/10, 10].
pub fn factor() -> impl Strategy<Value = f64> {
    (0.1f64..10.0, any::<bool>()).prop_map(|(x, neg)| if neg { -x } else { x })
}

// ---------------------------------------------------------------------------
// Projectivities
// ---------------------------------------------------------------------------

/// The Hadamard ratio |det M| / Π‖columnᵢ‖ ∈ [0, 1] (1 for orthogonal
/// columns, 0 for a singular matrix).
pub fn hadamard_ratio(m: &DMat4) -> f64 {
    let cols = [m.x_axis, m.y_axis, m.z_axis, m.w_axis];
    let scale: f64 = cols.iter().map(|c| c.length()).product();
    m.determinant().abs() / scale
}

/// A random projectivity, entries in [−1, 1], kept away from singularity by
/// a Hadamard ratio ≥ 1/10. With columns of norm ≤ 2 this bounds the
/// condition number by about 16/0.1 = 160, so mapped data loses at most
/// two or three digits. Perspective (last row ≠ (0,0,0,1)) maps occur.
pub fn projectivity() -> impl Strategy<Value = Projectivity> {
    prop::array::uniform16(-1.0f64..1.0)
        .prop_map(|a| DMat4::from_cols_array(&a))
        .prop_filter("ill-conditioned matrix", |m| hadamard_ratio(m) >= 0.1)
        .prop_map(|m| Projectivity::try_new(m).expect("well-conditioned matrix"))
}

/// The Frobenius norm of the matrix by which a projectivity acts on vectors
/// of kind E (M for points, M⁻ᵀ for planes).
pub fn action_norm<E: Element>(map: &Projectivity) -> f64 {
    [DVec4::X, DVec4::Y, DVec4::Z, DVec4::W]
        .iter()
        .map(|&e| E::map_vector(map, e).length_squared())
        .sum::<f64>()
        .sqrt()
}

// ---------------------------------------------------------------------------
// Knot vectors
// ---------------------------------------------------------------------------

/// How one end of a random knot vector looks.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum End {
    /// One knot value of multiplicity m + 1.
    Clamped,
    /// m + 1 distinct knot values.
    Distinct,
    /// m + 1 knots grouped at random (clamped when no group boundary is drawn).
    Random,
}

fn end() -> impl Strategy<Value = End> {
    prop_oneof![Just(End::Clamped), Just(End::Distinct), Just(End::Random)]
}

/// Multiplicities of the m + 1 end knots (`u_0 … u_m` or `u_{n+1} … u_{n+m+1}`).
fn end_groups(m: usize, end: End, breaks: &[bool]) -> Vec<usize> {
    match end {
        End::Clamped => vec![m + 1],
        End::Distinct => vec![1; m + 1],
        End::Random => {
            let mut groups = vec![1];
            for &b in &breaks[..m] {
                if b {
                    groups.push(1);
                } else {
                    *groups.last_mut().expect("non-empty") += 1;
                }
            }
            groups
        }
    }
}

/// A random valid knot vector of degree m, built so that it satisfies the
/// invariants of [`KnotVector::try_new`] by construction (the unwrap is a
/// test of the validator): the m + 1 knots up to `u_m` and the m + 1 knots
/// from `u_{n+1}` on form the two ends (clamped, distinct or randomly
/// grouped), so the end spans `[u_m, u_{m+1}]` and `[u_n, u_{n+1}]` are never
/// empty; 0–4 interior knot values of random multiplicity 1…m lie in
/// between. Gaps between distinct values lie in [1/4, 1] (span ratios ≤ 4,
/// which keeps blossoming well conditioned); the first knot lies in [−3, 3].
pub fn knot_vector(m: usize) -> impl Strategy<Value = KnotVector> {
    knot_vector_with(m, end(), end())
}

/// [`knot_vector`] with both ends clamped.
pub fn clamped_knot_vector(m: usize) -> impl Strategy<Value = KnotVector> {
    knot_vector_with(m, Just(End::Clamped), Just(End::Clamped))
}

/// [`knot_vector`] with both ends unclamped (distinct end knots).
pub fn unclamped_knot_vector(m: usize) -> impl Strategy<Value = KnotVector> {
    knot_vector_with(m, Just(End::Distinct), Just(End::Distinct))
}

fn knot_vector_with(
    m: usize,
    left: impl Strategy<Value = End>,
    right: impl Strategy<Value = End>,
) -> impl Strategy<Value = KnotVector> {
    (
        left,
        right,
        vec(any::<bool>(), m),
        vec(any::<bool>(), m),
        vec(1..=m, 0..=4),
        vec(0.25f64..1.0, 2 * m + 8),
        -3.0f64..3.0,
    )
        .prop_map(move |(l, r, lb, rb, interior, gaps, start)| {
            let mut mults = end_groups(m, l, &lb);
            mults.extend(interior);
            mults.extend(end_groups(m, r, &rb));
            let mut knots = Vec::new();
            let mut x = start;
            for (g, &mult) in mults.iter().enumerate() {
                knots.extend(std::iter::repeat_n(x, mult));
                x += gaps[g];
            }
            KnotVector::try_new(knots.clone(), m)
                .unwrap_or_else(|e| panic!("valid knot vector {knots:?} rejected: {e}"))
        })
}

// ---------------------------------------------------------------------------
// Curves
// ---------------------------------------------------------------------------

/// A rational Bézier curve of kind E, degree in `degrees`, control vectors
/// drawn from `vector`.
pub fn bezier_with<E: Element, S: Strategy<Value = DVec4> + 'static>(
    degrees: RangeInclusive<usize>,
    vector: fn() -> S,
) -> impl Strategy<Value = RationalBezier<E>> {
    degrees
        .prop_flat_map(move |m| vec(vector(), m + 1))
        .prop_map(|c| RationalBezier::<E>::try_new(c).expect("valid control vectors"))
}

/// A random rational Bézier curve of kind E, degree 1–5, arbitrary
/// homogeneous control vectors.
pub fn bezier<E: Element>() -> impl Strategy<Value = RationalBezier<E>> {
    bezier_with::<E, _>(1..=MAX_TEST_DEGREE, homogeneous)
}

/// A rational B-spline curve of kind E over a random knot vector
/// ([`knot_vector`]), degree in `degrees`, control vectors from `vector`.
pub fn bspline_with<E: Element, S: Strategy<Value = DVec4> + 'static>(
    degrees: RangeInclusive<usize>,
    vector: fn() -> S,
) -> impl Strategy<Value = RationalBSpline<E>> {
    degrees
        .prop_flat_map(knot_vector)
        .prop_flat_map(move |kv| {
            let n = kv.control_count();
            (Just(kv), vec(vector(), n))
        })
        .prop_map(|(kv, c)| RationalBSpline::<E>::try_new(kv, c).expect("valid control vectors"))
}

/// A rational B-spline curve of kind E over knot vectors from `knots`
/// (degree 1–5), arbitrary homogeneous control vectors.
pub fn bspline_over<E: Element, K: Strategy<Value = KnotVector> + 'static>(
    knots: fn(usize) -> K,
) -> impl Strategy<Value = RationalBSpline<E>> {
    (1..=MAX_TEST_DEGREE)
        .prop_flat_map(knots)
        .prop_flat_map(|kv| {
            let n = kv.control_count();
            (Just(kv), vec(homogeneous(), n))
        })
        .prop_map(|(kv, c)| RationalBSpline::<E>::try_new(kv, c).expect("valid control vectors"))
}

/// A random rational B-spline curve of kind E, degree 1–5, clamped or
/// unclamped knots with random multiplicities, arbitrary control vectors.
pub fn bspline<E: Element>() -> impl Strategy<Value = RationalBSpline<E>> {
    bspline_with::<E, _>(1..=MAX_TEST_DEGREE, homogeneous)
}

/// The spans [a, b] of a curve's domain (one for a Bézier curve).
pub fn spans<C: RationalCurve>(c: &C) -> Vec<(f64, f64)> {
    let mut out = Vec::new();
    c.visit_bezier_pieces(&mut |a, b, _| out.push((a, b)));
    out
}

/// Sample parameters: every span's ends and five interior points of every
/// span, sorted (so knots, where errors like to hide, are always included).
pub fn params<C: RationalCurve>(c: &C) -> Vec<f64> {
    let mut out = Vec::new();
    for (a, b) in spans(c) {
        out.push(a);
        for s in [0.1, 0.3, 0.5, 0.7, 0.9] {
            out.push(a + s * (b - a));
        }
        out.push(b);
    }
    out.sort_by(f64::total_cmp);
    out.dedup();
    out
}

/// The same as [`params`] but strictly inside the spans, where a curve is
/// a polynomial in a neighbourhood of the parameter.
pub fn interior_params<C: RationalCurve>(c: &C) -> Vec<f64> {
    let mut out = Vec::new();
    for (a, b) in spans(c) {
        for s in [0.013, 0.3, 0.5, 0.77, 0.987] {
            out.push(a + s * (b - a));
        }
    }
    out
}

// ---------------------------------------------------------------------------
// Projective comparisons
// ---------------------------------------------------------------------------

/// How far two homogeneous vectors are from representing the same element:
/// the distance of the longer one from the line ℝ·(other),
/// `projective_distance(a, b) · max(‖a‖, ‖b‖)`. It is small compared with a
/// scale exactly when a ≈ λ·b for some λ; unlike the bare projective
/// distance it stays meaningful near a base point, where both are tiny.
pub fn projective_gap(a: DVec4, b: DVec4) -> f64 {
    let len = a.length().max(b.length());
    if a == DVec4::ZERO || b == DVec4::ZERO {
        return len;
    }
    projective_distance(a, b) * len
}

/// Asserts that the sampled values `g[i]` equal `λ·f[i]` for **one** common
/// factor λ (least squares), within `tol · max(|λ|·scale_f, scale_g)`. This
/// is stronger than comparing sample by sample up to a factor each: it
/// also catches pieces of a curve rescaled by different factors.
pub fn assert_common_factor(
    f: &[DVec4],
    g: &[DVec4],
    scale_f: f64,
    scale_g: f64,
    tol: f64,
    what: &str,
) -> Result<f64, TestCaseError> {
    prop_assert_eq!(f.len(), g.len());
    let ff: f64 = f.iter().map(|v| v.length_squared()).sum();
    let fg: f64 = f.iter().zip(g).map(|(a, b)| a.dot(*b)).sum();
    prop_assert!(ff > 0.0, "{what}: all reference samples vanish");
    let lambda = fg / ff;
    let bound = tol * (lambda.abs() * scale_f).max(scale_g);
    for (i, (a, b)) in f.iter().zip(g).enumerate() {
        let err = (*b - lambda * *a).length();
        prop_assert!(
            err <= bound,
            "{what}: sample {i}: {b} ≠ {lambda}·{a} (error {err:e}, bound {bound:e})"
        );
    }
    Ok(lambda)
}

/// Asserts that two curves are the same up to one common factor,
/// comparing `d(map(t))` with `c(t)` at the parameters `ts`.
pub fn assert_same_curve<C: RationalCurve, D: RationalCurve>(
    c: &C,
    d: &D,
    ts: &[f64],
    map: impl Fn(f64) -> f64,
    tol: f64,
    what: &str,
) -> Result<(), TestCaseError> {
    let mut f = Vec::with_capacity(ts.len());
    let mut g = Vec::with_capacity(ts.len());
    for &t in ts {
        f.push(
            c.eval_homogeneous(t)
                .map_err(|e| TestCaseError::fail(format!("{what}: original at {t}: {e}")))?,
        );
        let s = map(t);
        g.push(
            d.eval_homogeneous(s)
                .map_err(|e| TestCaseError::fail(format!("{what}: result at {s}: {e}")))?,
        );
    }
    assert_common_factor(&f, &g, c.scale(), d.scale(), tol, what).map(|_| ())
}

/// The triple wedge A∧B∧C computed independently of the library from its
/// definition K·X = det[A, B, C, X]: Kᵢ = det[A, B, C, eᵢ].
pub fn wedge4(a: DVec4, b: DVec4, c: DVec4) -> DVec4 {
    let e = [DVec4::X, DVec4::Y, DVec4::Z, DVec4::W];
    DVec4::from_array(e.map(|x| DMat4::from_cols(a, b, c, x).determinant()))
}

/// `v / ‖v‖` (or zero).
pub fn unit(v: DVec4) -> DVec4 {
    let l = v.length();
    if l > 0.0 { v / l } else { DVec4::ZERO }
}
