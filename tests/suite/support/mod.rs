//! The helpers shared by every subject of the suite:
//!
//! * the proptest configuration ([`config`], [`config_with_rejects`]) with
//!   the `DEV_CASES` override;
//! * sample parameters on the spans of a curve;
//! * scale-free projective comparisons (common factors, incidences,
//!   wedges computed independently of the library);
//! * random strategies (`strategies`: vectors, elements, projectivities,
//!   knot vectors, curves of points and of planes; `dual`: developables
//!   built from control and frame planes, reference planes);
//! * analytic shapes used by more than one subject (`shapes`).

use developable::{Line, Plane, Point, RationalCurve, projective_distance};
use glam::{DMat4, DVec4};
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;

mod dual;
mod shapes;
mod strategies;

pub use dual::*;
pub use shapes::*;
pub use strategies::*;

// ---------------------------------------------------------------------------
// Configuration
// ---------------------------------------------------------------------------

/// Cases per property: modest, so that the whole suite stays fast on two cores.
pub const CASES: u32 = 256;

/// The proptest configuration of a property with `cases` cases.
/// Failures are not persisted to regression files: the suite runs from
/// several checkouts, and a failing case is printed in full anyway.
/// `DEV_CASES=n` in the environment overrides the count (for a long run).
pub fn config(cases: u32) -> ProptestConfig {
    let cases = std::env::var("DEV_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(cases);
    ProptestConfig {
        failure_persistence: None,
        ..ProptestConfig::with_cases(cases)
    }
}

/// [`config`] with room for the rejections of random developables without
/// a finite patch (see [`reference_planes`]: up to three in four samples),
/// relative to the count after the `DEV_CASES` override.
pub fn config_with_rejects(cases: u32) -> ProptestConfig {
    let config = config(cases);
    ProptestConfig {
        max_global_rejects: 4096.max(8 * config.cases),
        max_local_rejects: 65536.max(64 * config.cases),
        ..config
    }
}

/// A failed test case with a message.
pub fn fail(what: impl std::fmt::Display) -> TestCaseError {
    TestCaseError::fail(what.to_string())
}

// ---------------------------------------------------------------------------
// Elements from vectors known to be valid
// ---------------------------------------------------------------------------

/// A plane from a vector known to be valid.
pub fn plane(v: DVec4) -> Plane {
    Plane::from_homogeneous(v).expect("valid plane vector")
}

/// A point from a vector known to be valid.
pub fn point(v: DVec4) -> Point {
    Point::from_homogeneous(v).expect("valid point vector")
}

// ---------------------------------------------------------------------------
// Parameters
// ---------------------------------------------------------------------------

/// The non-empty spans [a, b] of a curve's domain (one for a Bézier curve).
pub fn spans<C: RationalCurve + ?Sized>(c: &C) -> Vec<(f64, f64)> {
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

/// Parameters strictly inside every span (where every derivative is the
/// polynomial piece's own), at the given relative positions.
pub fn interior_params<C: RationalCurve + ?Sized>(c: &C, at: &[f64]) -> Vec<f64> {
    let mut out = Vec::new();
    for (a, b) in spans(c) {
        out.extend(at.iter().map(|s| a + s * (b - a)));
    }
    out
}

/// Relative positions used by most developable properties.
pub const SAMPLES: [f64; 7] = [0.03, 0.17, 0.31, 0.5, 0.64, 0.83, 0.97];

/// u-values used on the generators.
pub const U_SAMPLES: [f64; 5] = [0.0, 0.25, 0.5, 0.75, 1.0];

// ---------------------------------------------------------------------------
// Projective comparisons (independent of the library's own tests)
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
/// factor λ (least squares, returned): every sample within
/// `tol · max(|λ|·scale_f, scale_g)`, where the scales bound the sizes of
/// the values (so the bound is the rounding error of computations on data
/// of that size, also near a zero of the curve). This is stronger than
/// comparing sample by sample up to a factor each: it also catches pieces
/// of a curve rescaled by different factors.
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
    assert_proportional(&f, &g, c.scale(), d.scale(), tol, what).map(|_| ())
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
