//! Strategies and helpers for the developable tests (`tests/developables.rs`,
//! `tests/developable_fixtures.rs`): random dual Bézier and dual B-spline
//! developables built from control planes and frame planes on their legs,
//! knot vectors without generator jumps, projectivities, and scale-free
//! projective comparisons (incidence, common factors, wedges computed
//! independently of the library).

// Each test crate uses a different subset of these helpers.
#![allow(dead_code)]

use std::ops::RangeInclusive;

use developable::{
    DualBSpline, DualBezier, Error, KnotVector, Line, Plane, Point, Projectivity, RationalCurve,
    RationalSurface, projective_distance,
};
use glam::{DMat4, DVec3, DVec4};
use proptest::collection::vec;
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;

/// The proptest configuration: `cases` cases, no regression files (the
/// suite runs from several checkouts; a failing case is printed in full),
/// and room for the rejections of random developables without a finite
/// patch (see [`reference_planes`]: up to three in four samples).
/// `DEV_CASES=n` in the environment overrides the count (for a long run).
pub fn config(cases: u32) -> ProptestConfig {
    let cases = std::env::var("DEV_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(cases);
    ProptestConfig {
        failure_persistence: None,
        max_global_rejects: 4096.max(8 * cases),
        max_local_rejects: 65536.max(64 * cases),
        ..ProptestConfig::with_cases(cases)
    }
}

/// A failed test case with a message.
pub fn fail(what: impl std::fmt::Display) -> TestCaseError {
    TestCaseError::fail(what.to_string())
}

// ---------------------------------------------------------------------------
// Elements
// ---------------------------------------------------------------------------

/// A finite plane vector (n, d): coordinates in [−1, 1] with ‖n‖ ≥ 0.3, so
/// the plane is at distance ≤ |d|/‖n‖ ≤ 3.4 from the origin — a model of
/// size about one, far from the plane at infinity.
pub fn plane_vector() -> impl Strategy<Value = DVec4> {
    prop::array::uniform4(-1.0f64..1.0)
        .prop_map(DVec4::from_array)
        .prop_filter("normal too short (plane near infinity)", |v| {
            v.truncate().length() >= 0.3
        })
}

/// A homogeneous point vector with coordinates in [−1, 1] (any weight,
/// points at infinity included) and norm ≥ 1/4.
pub fn point_vector() -> impl Strategy<Value = DVec4> {
    prop::array::uniform4(-1.0f64..1.0)
        .prop_map(DVec4::from_array)
        .prop_filter("too close to the zero vector", |v| v.length() >= 0.25)
}

/// A non-zero factor of either sign, magnitude in [1/4, 4]: the scale of a
/// control plane as given to `from_frames` (which must not care).
pub fn factor() -> impl Strategy<Value = f64> {
    (0.25f64..4.0, any::<bool>()).prop_map(|(x, neg)| if neg { -x } else { x })
}

/// Coefficients (a, b) of a frame plane F = a·Dᵢ + b·Dᵢ₊₁ on its leg:
/// magnitudes in [1/2, 2], both positive or of random signs. With the
/// plane scales of [`factor`] the weight ratio of a leg stays within a
/// few hundred, so the normalized vectors of a degree-5 curve stay within
/// a range that double precision handles without loss.
pub fn frame_coefficients(signed: bool) -> impl Strategy<Value = (f64, f64)> {
    (0.5f64..2.0, 0.5f64..2.0, any::<bool>(), any::<bool>()).prop_map(move |(a, b, sa, sb)| {
        if signed {
            (if sa { a } else { -a }, if sb { b } else { -b })
        } else {
            (a, b)
        }
    })
}

/// A developable given by its control planes and frame planes, with the
/// curve `from_frames` built from them.
#[derive(Clone, Debug)]
pub struct Framed<C> {
    /// The curve (normalized control vectors).
    pub curve: C,
    /// The control planes as given (arbitrary scales).
    pub planes: Vec<Plane>,
    /// The frame planes as given, Fᵢ = a·Dᵢ + b·Dᵢ₊₁.
    pub frames: Vec<Plane>,
}

/// Control planes (scaled by random factors) and frame planes on their
/// legs; consecutive planes are kept apart (projective distance ≥ 0.2),
/// since a leg of two nearly equal planes is ill-conditioned.
fn planes_and_frames(
    count: usize,
    signed: bool,
) -> impl Strategy<Value = (Vec<Plane>, Vec<Plane>)> {
    (
        vec(plane_vector(), count),
        vec(factor(), count),
        vec(frame_coefficients(signed), count - 1),
    )
        .prop_filter("consecutive control planes too close", |(d, _, _)| {
            d.windows(2).all(|w| projective_distance(w[0], w[1]) >= 0.2)
        })
        .prop_map(|(d, s, ab)| {
            let d: Vec<DVec4> = d.iter().zip(&s).map(|(v, f)| *v * *f).collect();
            let frames = ab
                .iter()
                .enumerate()
                .map(|(i, &(a, b))| plane(a * d[i] + b * d[i + 1]))
                .collect();
            (d.into_iter().map(plane).collect(), frames)
        })
}

/// A plane from a vector known to be valid.
pub fn plane(v: DVec4) -> Plane {
    Plane::try_from_homogeneous(v).expect("valid plane vector")
}

/// A point from a vector known to be valid.
pub fn point(v: DVec4) -> Point {
    Point::try_from_homogeneous(v).expect("valid point vector")
}

/// A random dual Bézier developable of degree in `degrees`, built with
/// [`DualBezier::from_frames`] from random control planes and frame planes
/// on their legs (coefficients positive, or of random sign when `signed`).
pub fn dual_bezier(
    degrees: RangeInclusive<usize>,
    signed: bool,
) -> impl Strategy<Value = Framed<DualBezier>> {
    degrees
        .prop_flat_map(move |m| planes_and_frames(m + 1, signed))
        .prop_map(|(planes, frames)| Framed {
            curve: DualBezier::from_frames(&planes, &frames).expect("frames on their legs"),
            planes,
            frames,
        })
}

/// A random valid knot vector of degree m: clamped or unclamped ends, 0–3
/// interior knot values of multiplicity 1 … `max_mult(m)` (at most m − 1:
/// no generator jumps), gaps between distinct values in [1/4, 1] (span
/// ratios ≤ 4), first knot in [−2, 2].
pub fn knot_vector(m: usize, max_mult: fn(usize) -> usize) -> impl Strategy<Value = KnotVector> {
    let top = max_mult(m).max(1);
    (
        any::<bool>(),
        any::<bool>(),
        vec(1..=top, 0..=3),
        vec(0.25f64..1.0, 2 * m + 6),
        -2.0f64..2.0,
    )
        .prop_map(move |(clamp_left, clamp_right, interior, gaps, start)| {
            let mut mults = if clamp_left {
                vec![m + 1]
            } else {
                vec![1; m + 1]
            };
            mults.extend(interior);
            mults.extend(if clamp_right {
                vec![m + 1]
            } else {
                vec![1; m + 1]
            });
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

/// Interior multiplicities up to m − 1 (the conversion's limit).
pub fn below_degree(m: usize) -> usize {
    m - 1
}

/// Interior multiplicities up to m − 2 (the line of regression's limit).
pub fn below_degree_minus_one(m: usize) -> usize {
    m.saturating_sub(2)
}

/// A random dual B-spline developable of degree in `degrees` over
/// [`knot_vector`], from control planes and frame planes on their legs.
pub fn dual_bspline(
    degrees: RangeInclusive<usize>,
    signed: bool,
    max_mult: fn(usize) -> usize,
) -> impl Strategy<Value = Framed<DualBSpline>> {
    degrees
        .prop_flat_map(move |m| knot_vector(m, max_mult))
        .prop_flat_map(move |kv| {
            let n = kv.control_count();
            (Just(kv), planes_and_frames(n, signed))
        })
        .prop_map(|(kv, (planes, frames))| Framed {
            curve: DualBSpline::from_frames(kv, &planes, &frames).expect("frames on their legs"),
            planes,
            frames,
        })
}

/// The Hadamard ratio |det M| / Π‖columnᵢ‖ ∈ [0, 1].
pub fn hadamard_ratio(m: &DMat4) -> f64 {
    let cols = [m.x_axis, m.y_axis, m.z_axis, m.w_axis];
    let scale: f64 = cols.iter().map(|c| c.length()).product();
    m.determinant().abs() / scale
}

/// A random projectivity (perspective maps included), entries in [−1, 1],
/// Hadamard ratio ≥ 0.1 (condition number ≲ 160).
pub fn projectivity() -> impl Strategy<Value = Projectivity> {
    prop::array::uniform16(-1.0f64..1.0)
        .prop_map(|a| DMat4::from_cols_array(&a))
        .prop_filter("ill-conditioned matrix", |m| hadamard_ratio(m) >= 0.1)
        .prop_map(|m| Projectivity::try_new(m).expect("well-conditioned matrix"))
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
        .prop_map(|m| Projectivity::try_new(m).expect("well-conditioned matrix"))
}

// ---------------------------------------------------------------------------
// Parameters
// ---------------------------------------------------------------------------

/// The non-empty spans [a, b] of a curve's domain.
pub fn spans<C: RationalCurve + ?Sized>(c: &C) -> Vec<(f64, f64)> {
    let mut out = Vec::new();
    c.visit_bezier_pieces(&mut |a, b, _| out.push((a, b)));
    out
}

/// Parameters strictly inside every span (where every derivative is the
/// polynomial piece's own), at the given relative positions.
pub fn interior_params<C: RationalCurve + ?Sized>(c: &C, at: &[f64]) -> Vec<f64> {
    let mut out = Vec::new();
    for (a, b) in spans(c) {
        out.extend(at.iter().map(|s| a + s * (b - a)));
    }
    out
}

/// Relative positions used by most properties.
pub const SAMPLES: [f64; 7] = [0.03, 0.17, 0.31, 0.5, 0.64, 0.83, 0.97];

/// u-values used on the generators.
pub const U_SAMPLES: [f64; 5] = [0.0, 0.25, 0.5, 0.75, 1.0];

// ---------------------------------------------------------------------------
// Projective comparisons (independent of the library's own tests)
// ---------------------------------------------------------------------------

/// The triple wedge A∧B∧C from its definition K·X = det[A, B, C, X]:
/// Kᵢ = det[A, B, C, eᵢ].
pub fn wedge4(a: DVec4, b: DVec4, c: DVec4) -> DVec4 {
    let e = [DVec4::X, DVec4::Y, DVec4::Z, DVec4::W];
    DVec4::from_array(e.map(|x| DMat4::from_cols(a, b, c, x).determinant()))
}

/// The scale-free incidence |V·X| / (‖V‖·‖X‖) of a plane and a point
/// vector (0 for incident elements, at most 1).
pub fn incidence(v: DVec4, x: DVec4) -> f64 {
    v.dot(x).abs() / (v.length() * x.length())
}

/// The scale-free distance of a point X from a line (d, m): the norm of the
/// plane vector (d × x + w·m, −m·x) joining them, divided by ‖(d, m)‖·‖X‖
/// (0 exactly when X lies on the line).
pub fn line_point_incidence(line: Line, x: DVec4) -> f64 {
    let (d, m) = (line.direction(), line.moment());
    let p = x.truncate();
    let join = (d.cross(p) + x.w * m).extend(-m.dot(p));
    let norm = (d.length_squared() + m.length_squared()).sqrt();
    join.length() / (norm * x.length())
}

/// The scale-free measure of dependence ‖A∧B∧C‖ / (‖A‖‖B‖‖C‖) ∈ [0, 1].
pub fn dependence(a: DVec4, b: DVec4, c: DVec4) -> f64 {
    wedge4(a, b, c).length() / (a.length() * b.length() * c.length())
}

/// Asserts g ≈ λ·f for one common factor λ (least squares, returned):
/// every sample within `tol · max(|λ|·scale_f, scale_g)`, where the scales
/// bound the sizes of the values (so the bound is the rounding error of
/// computations on data of that size, also near a zero of the curve).
pub fn assert_proportional(
    f: &[DVec4],
    g: &[DVec4],
    scale_f: f64,
    scale_g: f64,
    tol: f64,
    what: &str,
) -> Result<f64, TestCaseError> {
    prop_assert_eq!(f.len(), g.len());
    let ff: f64 = f.iter().map(|v| v.length_squared()).sum();
    prop_assert!(ff > 0.0, "{}: all reference samples vanish", what);
    let fg: f64 = f.iter().zip(g).map(|(a, b)| a.dot(*b)).sum();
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

// ---------------------------------------------------------------------------
// Conversion on both curve types
// ---------------------------------------------------------------------------

/// The operations the properties need, on dual Bézier and B-spline curves.
pub trait Developable: developable::PlaneCurve + Clone + std::fmt::Debug {
    /// `to_tensor_product_with_ratio`.
    fn convert(&self, alpha: Plane, beta: Plane, ratio: f64) -> Result<RationalSurface, Error>;
    /// The homogeneous values of `section(γ)` at the parameters.
    fn section_values(&self, gamma: Plane, ts: &[f64]) -> Result<Vec<DVec4>, Error>;
    /// The image under a projective map: control vectors M⁻ᵀ·Dᵢ exactly.
    fn mapped(&self, map: &Projectivity) -> Self;
    /// The control vectors of the library's `transformed(map)`.
    fn transformed_by_library(&self, map: &Projectivity) -> Result<Vec<DVec4>, Error>;
    /// `section_lines(γ)`: the traces of the control and frame planes.
    fn lines(&self, gamma: Plane) -> Result<(Vec<Line>, Vec<Line>), Error>;
}

impl Developable for DualBezier {
    fn convert(&self, alpha: Plane, beta: Plane, ratio: f64) -> Result<RationalSurface, Error> {
        self.to_tensor_product_with_ratio(alpha, beta, ratio)
    }
    fn section_values(&self, gamma: Plane, ts: &[f64]) -> Result<Vec<DVec4>, Error> {
        let c = self.section(gamma)?;
        ts.iter().map(|&t| c.eval_homogeneous(t)).collect()
    }
    fn mapped(&self, map: &Projectivity) -> Self {
        DualBezier::try_new(mapped_planes(self.control_vectors(), map)).expect("invertible map")
    }
    fn transformed_by_library(&self, map: &Projectivity) -> Result<Vec<DVec4>, Error> {
        Ok(self.transformed(map)?.control_vectors().to_vec())
    }
    fn lines(&self, gamma: Plane) -> Result<(Vec<Line>, Vec<Line>), Error> {
        self.section_lines(gamma)
    }
}

impl Developable for DualBSpline {
    fn convert(&self, alpha: Plane, beta: Plane, ratio: f64) -> Result<RationalSurface, Error> {
        self.to_tensor_product_with_ratio(alpha, beta, ratio)
    }
    fn section_values(&self, gamma: Plane, ts: &[f64]) -> Result<Vec<DVec4>, Error> {
        let c = self.section(gamma)?;
        ts.iter().map(|&t| c.eval_homogeneous(t)).collect()
    }
    fn mapped(&self, map: &Projectivity) -> Self {
        DualBSpline::try_new(
            self.knots().clone(),
            mapped_planes(self.control_vectors(), map),
        )
        .expect("invertible map")
    }
    fn transformed_by_library(&self, map: &Projectivity) -> Result<Vec<DVec4>, Error> {
        Ok(self.transformed(map)?.control_vectors().to_vec())
    }
    fn lines(&self, gamma: Plane) -> Result<(Vec<Line>, Vec<Line>), Error> {
        self.section_lines(gamma)
    }
}

/// The plane vectors M⁻ᵀ·Dᵢ (the image of a curve of planes under M, by
/// the definition of `MATH.md` §1, with no rescaling).
pub fn mapped_planes(control: &[DVec4], map: &Projectivity) -> Vec<DVec4> {
    let m = map.inverse_transpose();
    control.iter().map(|v| m * *v).collect()
}

/// Whether a conversion error is one of the geometric rejections of a
/// particular pair of reference planes (a patch through infinity, a base
/// point), as opposed to a failure of the library.
pub fn is_reference_rejection(e: &Error) -> bool {
    matches!(
        e,
        Error::PatchAtInfinity { .. }
            | Error::ReferenceContainsGenerator { .. }
            | Error::SharedGenerator { .. }
    )
}

/// Raw material for two reference planes: unit-ish perturbations of the
/// normal and offsets along it.
#[derive(Clone, Copy, Debug)]
pub struct ReferenceSeeds {
    /// Perturbations of the two normals.
    pub tilt: [DVec3; 2],
    /// Offsets of α (negative) and β (positive) along the mean generator.
    pub offset: [f64; 2],
    /// Whether to negate the plane vectors of α and β (the same planes,
    /// oriented either way: the raw rows' weights then get either sign).
    pub flip: [bool; 2],
}

/// Random [`ReferenceSeeds`]: tilts in [−0.6, 0.6]³, offsets in ±[0.3, 2],
/// random orientations.
pub fn reference_seeds() -> impl Strategy<Value = ReferenceSeeds> {
    (
        prop::array::uniform3(-0.6f64..0.6),
        prop::array::uniform3(-0.6f64..0.6),
        0.3f64..2.0,
        0.3f64..2.0,
        any::<[bool; 2]>(),
    )
        .prop_map(|(a, b, oa, ob, flip)| ReferenceSeeds {
            tilt: [DVec3::from_array(a), DVec3::from_array(b)],
            offset: [-oa, ob],
            flip,
        })
}

/// Unit directions n(U(t)) × n(U′(t)) of the generators at dense samples
/// (64 per span and the span ends); `None` if one vanishes (a generator at
/// infinity, or U(t), U′(t) with parallel normals).
pub fn generator_directions<C: RationalCurve + ?Sized>(c: &C) -> Option<Vec<DVec3>> {
    let mut out = Vec::new();
    for (a, b) in spans(c) {
        for k in 0..=64 {
            // Stay a hair inside the span: one-sided derivatives at knots.
            let s = 1e-9 + (1.0 - 2e-9) * k as f64 / 64.0;
            let mut d = [DVec4::ZERO; 2];
            c.derivatives_into(a + s * (b - a), &mut d).ok()?;
            let g = d[0].truncate().cross(d[1].truncate());
            let scale = d[0].truncate().length() * d[1].truncate().length();
            if !(g.length() > 1e-6 * scale) {
                return None;
            }
            out.push(g / g.length());
        }
    }
    Some(out)
}

/// Two reference planes α, β across the generators: a normal n0 making a
/// positive angle with every generator direction (their normalized mean,
/// when that works: margin = min cos ≥ 0.1), tilted at random by at most
/// half the margin, so that no generator is parallel to α or β and the
/// patch between them is finite; the planes pass through the points at the
/// two random offsets along the middle generator from its point nearest
/// the origin. `None` when the generators have no such common transversal
/// direction (they turn by about a half-turn or more) or one lies at
/// infinity.
pub fn reference_planes<C: developable::PlaneCurve + ?Sized>(
    c: &C,
    seeds: &ReferenceSeeds,
) -> Option<(Plane, Plane)> {
    let dirs = generator_directions(c)?;
    let mean: DVec3 = dirs.iter().copied().sum();
    let n0 = mean.try_normalize()?;
    let margin = dirs
        .iter()
        .map(|d| n0.dot(*d))
        .fold(f64::INFINITY, f64::min);
    if !(margin >= 0.1) {
        return None;
    }
    let (a, b) = c.domain();
    let g = c.generator(0.5 * (a + b)).ok()?;
    let d = g.direction();
    if !(d.length() > 1e-6 * g.moment().length()) {
        return None;
    }
    // Point of the line nearest the origin: d × m / ‖d‖².
    let p0 = d.cross(g.moment()) / d.length_squared();
    let d = d / d.length();
    let make = |k: usize| {
        let n = n0 + 0.5 * margin * seeds.tilt[k] / 1.04;
        let p = p0 + seeds.offset[k] * d;
        let h = Plane::from_point_normal(p, n).ok()?;
        Some(if seeds.flip[k] {
            plane(-h.homogeneous())
        } else {
            h
        })
    };
    Some((make(0)?, make(1)?))
}
