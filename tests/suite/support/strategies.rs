//! Random homogeneous vectors, points, planes, projectivities, knot
//! vectors (clamped and unclamped, with random multiplicities) and rational
//! Bézier / B-spline curves of points and of planes of degrees 1–5.

use std::ops::{Range, RangeInclusive};

use developable::{
    Element, KnotVector, Plane, Point, Projectivity, RationalBSpline, RationalBezier,
};
use glam::{DMat4, DVec3, DVec4};
use proptest::collection::vec;
use proptest::prelude::*;

/// Highest degree of the random curves.
pub const MAX_TEST_DEGREE: usize = 5;

// ---------------------------------------------------------------------------
// Vectors and elements
// ---------------------------------------------------------------------------

/// A 4-vector with coordinates in [−1, 1].
fn cube_vector() -> impl Strategy<Value = DVec4> {
    prop::array::uniform4(-1.0f64..1.0).prop_map(DVec4::from_array)
}

/// A homogeneous 4-vector with coordinates in [−1, 1] and norm ≥ 1/4 (so it
/// is a valid point or plane, not close to the zero vector). Weights of
/// either sign occur, points and planes at infinity included: the
/// algorithms are projective and must not care.
pub fn homogeneous() -> impl Strategy<Value = DVec4> {
    cube_vector().prop_filter("too close to the zero vector", |v| v.length() >= 0.25)
}

/// A finite plane vector (n, d): coordinates in [−1, 1] with ‖n‖ ≥ 0.3, so
/// the plane is at distance ≤ |d|/‖n‖ ≤ 3.4 from the origin — a model of
/// size about one, far from the plane at infinity.
pub fn plane_vector() -> impl Strategy<Value = DVec4> {
    cube_vector().prop_filter("normal too short (plane near infinity)", |v| {
        v.truncate().length() >= 0.3
    })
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
    homogeneous().prop_map(|v| E::from_vector(v).expect("valid vector"))
}

/// A random point (any weight, possibly at infinity).
pub fn arb_point() -> impl Strategy<Value = Point> {
    element::<Point>()
}

/// A random plane (possibly the plane at infinity).
pub fn arb_plane() -> impl Strategy<Value = Plane> {
    element::<Plane>()
}

/// A non-zero factor of either sign with magnitude in `magnitude`.
pub fn factor(magnitude: Range<f64>) -> impl Strategy<Value = f64> + Clone {
    (magnitude, any::<bool>()).prop_map(|(x, neg)| if neg { -x } else { x })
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
        .prop_map(|m| Projectivity::new(m).expect("well-conditioned matrix"))
}

/// A random affine map x ↦ A·x + b (last row (0, 0, 0, 1)), A with entries
/// in [−1, 1] and Hadamard ratio ≥ 0.2, b ∈ [−2, 2]³.
pub fn affinity() -> impl Strategy<Value = Projectivity> {
    (
        prop::array::uniform9(-1.0f64..1.0),
        prop::array::uniform3(-2.0f64..2.0),
    )
        .prop_map(|(a, b)| {
            DMat4::from_cols(
                DVec4::new(a[0], a[1], a[2], 0.0),
                DVec4::new(a[3], a[4], a[5], 0.0),
                DVec4::new(a[6], a[7], a[8], 0.0),
                DVec3::from_array(b).extend(1.0),
            )
        })
        .prop_filter("ill-conditioned linear part", |m| {
            let cols = [
                m.x_axis.truncate(),
                m.y_axis.truncate(),
                m.z_axis.truncate(),
            ];
            let scale: f64 = cols.iter().map(|c| c.length()).product();
            m.determinant().abs() >= 0.2 * scale
        })
        .prop_map(|m| Projectivity::new(m).expect("well-conditioned matrix"))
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

/// Any of the three kinds of ends.
fn any_end() -> impl Strategy<Value = End> {
    prop_oneof![Just(End::Clamped), Just(End::Distinct), Just(End::Random)]
}

/// A clamped or a distinct end, with equal probability.
fn clamped_or_distinct() -> impl Strategy<Value = End> {
    prop_oneof![Just(End::Clamped), Just(End::Distinct)]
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
/// invariants of [`KnotVector::new`] by construction (the unwrap is a
/// test of the validator): the m + 1 knots up to `u_m` and the m + 1 knots
/// from `u_{n+1}` on form the two ends (`left`, `right`), so the end spans
/// `[u_m, u_{m+1}]` and `[u_n, u_{n+1}]` are never empty; `interior` knot
/// values of random multiplicity 1 … `max_mult` lie in between. Gaps
/// between distinct values lie in [1/4, 1] (span ratios ≤ 4, which keeps
/// blossoming well conditioned); the first knot lies in `start`.
fn knot_vector_with(
    m: usize,
    left: impl Strategy<Value = End>,
    right: impl Strategy<Value = End>,
    interior: RangeInclusive<usize>,
    max_mult: usize,
    start: Range<f64>,
) -> impl Strategy<Value = KnotVector> {
    (
        left,
        right,
        vec(any::<bool>(), m),
        vec(any::<bool>(), m),
        vec(1..=max_mult, interior),
        vec(0.25f64..1.0, 2 * m + 8),
        start,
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
            KnotVector::new(m, knots.clone())
                .unwrap_or_else(|e| panic!("valid knot vector {knots:?} rejected: {e}"))
        })
}

/// A random valid knot vector of degree m ([`knot_vector_with`]): ends
/// clamped, distinct or randomly grouped, 0–4 interior knot values of
/// multiplicity 1 … m, first knot in [−3, 3].
pub fn knot_vector(m: usize) -> impl Strategy<Value = KnotVector> {
    knot_vector_with(m, any_end(), any_end(), 0..=4, m, -3.0..3.0)
}

/// [`knot_vector`] with both ends clamped.
pub fn clamped_knot_vector(m: usize) -> impl Strategy<Value = KnotVector> {
    knot_vector_with(
        m,
        Just(End::Clamped),
        Just(End::Clamped),
        0..=4,
        m,
        -3.0..3.0,
    )
}

/// [`knot_vector`] with both ends unclamped (distinct end knots).
pub fn unclamped_knot_vector(m: usize) -> impl Strategy<Value = KnotVector> {
    knot_vector_with(
        m,
        Just(End::Distinct),
        Just(End::Distinct),
        0..=4,
        m,
        -3.0..3.0,
    )
}

/// A random valid knot vector of degree m for a developable: each end
/// clamped or unclamped (distinct knots), 0–3 interior knot values of
/// multiplicity 1 … `max_mult(m)` (at most m − 1: no generator jumps),
/// first knot in [−2, 2].
pub fn dual_knot_vector(
    m: usize,
    max_mult: fn(usize) -> usize,
) -> impl Strategy<Value = KnotVector> {
    knot_vector_with(
        m,
        clamped_or_distinct(),
        clamped_or_distinct(),
        0..=3,
        max_mult(m).max(1),
        -2.0..2.0,
    )
}

/// Interior multiplicities up to m − 1 (the conversion's limit).
pub fn below_degree(m: usize) -> usize {
    m - 1
}

/// Interior multiplicities up to m − 2 (the line of regression's limit).
pub fn below_degree_minus_one(m: usize) -> usize {
    m.saturating_sub(2)
}

// ---------------------------------------------------------------------------
// Curves of points and of planes
// ---------------------------------------------------------------------------

/// A rational Bézier curve of kind E, degree in `degrees`, control vectors
/// drawn from `vector`.
pub fn bezier_with<E: Element, S: Strategy<Value = DVec4> + 'static>(
    degrees: RangeInclusive<usize>,
    vector: fn() -> S,
) -> impl Strategy<Value = RationalBezier<E>> {
    degrees
        .prop_flat_map(move |m| vec(vector(), m + 1))
        .prop_map(|c| RationalBezier::<E>::new(c).expect("valid control vectors"))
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
        .prop_map(|(kv, c)| RationalBSpline::<E>::new(kv, c).expect("valid control vectors"))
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
        .prop_map(|(kv, c)| RationalBSpline::<E>::new(kv, c).expect("valid control vectors"))
}

/// A random rational B-spline curve of kind E, degree 1–5, clamped or
/// unclamped knots with random multiplicities, arbitrary control vectors.
pub fn bspline<E: Element>() -> impl Strategy<Value = RationalBSpline<E>> {
    bspline_with::<E, _>(1..=MAX_TEST_DEGREE, homogeneous)
}

/// Eight parameter pairs (t, u) in the unit square (a patch's domain).
pub fn unit_square_samples() -> impl Strategy<Value = Vec<(f64, f64)>> {
    vec((0.0f64..=1.0, 0.0f64..=1.0), 8)
}
