//! The developable connecting two curves (`src/design/envelope.rs`, §6):
//! the correspondence θ ↦ φ traced over circles and ellipses as rational
//! quadratic B-splines (whose parameter is not the angle: results are
//! compared geometrically).

use developable::prelude::*;
use developable::{TraceEnd, TraceOptions};
use glam::DVec3;
use proptest::prelude::*;

use crate::support::*;

/// The ellipse with semi-axes a, b about `center`, in the plane spanned by
/// `ex`, `ey` (quarter arcs, weights 1, √½, 1, knots of multiplicity 2).
pub(super) fn ellipse(a: f64, b: f64, center: DVec3, ex: DVec3, ey: DVec3) -> BSplineCurve {
    BSplineCurve::ellipse(center, a * ex, b * ey).unwrap()
}

pub(super) fn horizontal(a: f64, b: f64, z: f64) -> BSplineCurve {
    ellipse(a, b, DVec3::new(0.0, 0.0, z), DVec3::X, DVec3::Y)
}

/// The scale-free incidences at θ: F/(‖D‖‖C₀′‖‖C₁′‖) and both unit
/// tangents against the unit normal of τ.
fn defects(c0: &BSplineCurve, c1: &BSplineCurve, f: &developable::EnvelopeFrame) -> [f64; 3] {
    let [p0, d0, ..] = c0.cartesian_derivatives(f.theta).unwrap();
    let [p1, d1, ..] = c1.cartesian_derivatives(f.phi).unwrap();
    let d = p1 - p0;
    let n = f.tangent_plane.normal().normalize();
    [
        d.dot(d0.cross(d1)).abs() / (d.length() * d0.length() * d1.length()),
        n.dot(d0.normalize()).abs(),
        n.dot(d1.normalize()).abs(),
    ]
}

/// Circle r = 1 in z = 0, ellipse 1.5 × 0.8 in z = 1: the corresponding
/// tangents are parallel and equally directed, so the ellipse point is
/// (a cos β, b sin β) with tan β = (b/a)·tan θ on the same quadrant.
#[test]
fn circle_and_ellipse_in_parallel_planes() {
    let (c0, c1) = (horizontal(1.0, 1.0, 0.0), horizontal(1.5, 0.8, 1.0));
    let e = Envelope::trace(&c0, &c1, (0.0, 0.0), TraceOptions::default()).unwrap();
    assert_eq!(e.ends(), [TraceEnd::Complete; 2]);
    for k in 0..=40 {
        let theta = 4.0 * k as f64 / 40.0;
        let f = e.at(theta).unwrap();
        // The circle's tangent at angle α is (−sin α, cos α); the ellipse point
        // (a cos β, b sin β) has tangent ∝ (−a sin β, b cos β), parallel and
        // equally directed for (cos β, sin β) ∝ (a cos α, b sin α), i.e.
        // tan β = (b/a)·tan α in the same quadrant.
        let alpha = f.p0.y.atan2(f.p0.x);
        let beta = (0.8 * alpha.sin()).atan2(1.5 * alpha.cos());
        let expected = DVec3::new(1.5 * beta.cos(), 0.8 * beta.sin(), 1.0);
        assert!(
            f.p1.distance(expected) < 1e-10,
            "θ = {theta}: {} vs {expected}",
            f.p1
        );
        for d in defects(&c0, &c1, &f) {
            assert!(d < 1e-12, "θ = {theta}: {d:e}");
        }
        // The regression point lies on the generator and in τ.
        assert!(f.generator.contains(f.regression_point));
        assert!(f.tangent_plane.contains(f.regression_point));
    }
}

/// A circle in z = 0 and a circle of radius 1.2 in a plane tilted 30° about the y-direction:
/// F = 0, the tangents lie in τ, and the generators at θ and θ + h nearly
/// meet at the point of regression (their common perpendicular's foot on
/// the first converges to R as h → 0).
#[test]
fn circles_in_non_parallel_planes() {
    let c0 = horizontal(1.0, 1.0, 0.0);
    let (s, c) = (30f64.to_radians().sin(), 30f64.to_radians().cos());
    // Tilted about the line through C₁(0) = (1.2, 0, 2) along y, so that
    // (0, 0) still corresponds (both tangents along y).
    let ex = DVec3::new(c, 0.0, s);
    let c1 = ellipse(1.2, 1.2, DVec3::new(1.2, 0.0, 2.0) - 1.2 * ex, ex, DVec3::Y);
    let e = Envelope::trace(&c0, &c1, (0.0, 0.0), TraceOptions::default()).unwrap();
    assert_eq!(e.ends(), [TraceEnd::Complete; 2]);
    for theta in [0.3, 1.1, 2.5, 3.7] {
        let f = e.at(theta).unwrap();
        for d in defects(&c0, &c1, &f) {
            assert!(d < 1e-12, "θ = {theta}: {d:e}");
        }
        let h = 1e-5;
        let g = e.at(theta + h).unwrap();
        let (u, v) = (f.p1 - f.p0, g.p1 - g.p0);
        let w0 = f.p0 - g.p0;
        let (a, b, cc, d, ee) = (u.dot(u), u.dot(v), v.dot(v), u.dot(w0), v.dot(w0));
        let s = (b * ee - cc * d) / (a * cc - b * b);
        let foot = f.p0 + s * u;
        let r = f.regression_point.to_cartesian().unwrap();
        assert!(
            foot.distance(r) < 1e-3 * (1.0 + r.length()),
            "θ = {theta}: {foot} vs {r}"
        );
    }
}

proptest! {
    #![proptest_config(config(CASES / 8))]

    /// Random circle / ellipse pairs (offset centre, height, a tilt about
    /// the tangent at the start point, which keeps F(0, 0) = 0): wherever
    /// the trace succeeds, F = 0 and both curve tangents lie in τ, at the
    /// rounding floor. A wrong F_φ, predictor or normal fails here.
    #[test]
    fn random_pairs_touch_both_curves(r in 0.5f64..2.0, a in 0.5f64..2.0, b in 0.5f64..2.0,
        cx in -0.3f64..0.3, cy in -0.3f64..0.3, z in 0.5f64..3.0, tilt in -0.4f64..0.4,
        at in prop::collection::vec(0.0f64..=4.0, 4)) {
        let c0 = horizontal(r, r, 0.0);
        let ex = DVec3::new(tilt.cos(), 0.0, tilt.sin());
        // Tilt about the line through the start point (cx + a, cy, z) along y.
        let start = DVec3::new(cx + a, cy, z);
        let c1 = ellipse(a, b, start - a * ex, ex, DVec3::Y);
        let e = match Envelope::trace(&c0, &c1, (0.0, 0.0), TraceOptions::default()) {
            Ok(e) => e,
            // A fold or a lost branch is a rejection, counted by proptest
            // (too many rejections fail the test), not a silent pass.
            Err(Error::Envelope(_)) => return Err(TestCaseError::reject("fold or lost branch")),
            Err(other) => return Err(TestCaseError::fail(format!("{other}"))),
        };
        let (lo, hi) = e.theta_range();
        for t in at {
            let theta = lo + (hi - lo) * t / 4.0;
            let f = e.at(theta)?;
            for d in defects(&c0, &c1, &f) {
                prop_assert!(d < 1e-10, "θ = {}: {:e}", theta, d);
            }
        }
    }
}
