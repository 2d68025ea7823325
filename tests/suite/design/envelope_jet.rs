//! Second-order data of the connecting developable
//! (`src/design/envelope_jet.rs`, §6): the jet τ, τ′, τ″ against finite
//! differences, the osculating cone, the automatic convex start, over
//! random circle / ellipse pairs in parallel planes, rigidly rotated.

use developable::prelude::*;
use glam::{DQuat, DVec3, DVec4};
use proptest::prelude::*;

use crate::support::*;

/// The ellipse with semi-axes a, b about `center` in the plane spanned by
/// the orthonormal `ex`, `ey` (quarter arcs, weights 1, √½, 1).
fn ellipse(a: f64, b: f64, center: DVec3, ex: DVec3, ey: DVec3) -> BSplineCurve {
    BSplineCurve::ellipse(center, a * ex, b * ey).unwrap()
}

/// τ = (n, −n·P₀), n = C₀′ × (P₁ − P₀), from [`Envelope::at`] alone.
fn tau(c0: &BSplineCurve, e: &Envelope<BSplineCurve, BSplineCurve>, theta: f64) -> DVec4 {
    let f = e.at(theta).unwrap();
    let [_, d0, ..] = c0.cartesian_derivatives(theta).unwrap();
    let n = d0.cross(f.p1 - f.p0);
    DVec4::from((n, -n.dot(f.p0)))
}

proptest! {
    #![proptest_config(config(CASES / 8))]

    /// A circle in z = 0 and an axis-parallel ellipse with an offset centre
    /// in z = h, both rotated rigidly (so their knots correspond: the
    /// parallel-tangent map sends axis points to axis points). The trace
    /// from the automatic convex start: τ′, τ″ of the jet agree with central
    /// differences of τ (h = 10⁻⁴: truncation ≈ h²‖τ‴‖, rounding ≈ ε/h²,
    /// both ≤ 10⁻⁷ of the scale), the osculating cone starts with τ, the
    /// generator and the vertex R, and every plane of the trace touches
    /// both curves with both on one side. A dropped term of n′, n″ or
    /// φ″ fails at O(1).
    #[test]
    fn jets_cones_and_supporting_planes(r in 0.5f64..2.0, a in 0.5f64..2.0, b in 0.5f64..2.0,
        cx in -0.3f64..0.3, cy in -0.3f64..0.3, h in 0.5f64..2.0,
        axis in (-1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0), angle in -3.0f64..3.0,
        at in prop::collection::vec((0usize..4, 0.1f64..0.9), 3)) {
        let axis = DVec3::new(axis.0, axis.1, axis.2);
        prop_assume!(axis.length() > 0.1);
        let q = DQuat::from_axis_angle(axis.normalize(), angle);
        let (ex, ey) = (q * DVec3::X, q * DVec3::Y);
        let c0 = ellipse(r, r, DVec3::ZERO, ex, ey);
        let c1 = ellipse(a, b, q * DVec3::new(cx, cy, h), ex, ey);
        let e = Envelope::trace_convex(&c0, &c1, TraceOptions::default()).map_err(fail)?;
        prop_assert_eq!(e.ends(), [TraceEnd::Complete; 2]);
        let step = 1e-4;
        for &(span, frac) in &at {
            let theta = span as f64 + frac;
            let j = e.jet(theta).map_err(fail)?;
            let (tm, t0, tp) = (tau(&c0, &e, theta - step), tau(&c0, &e, theta), tau(&c0, &e, theta + step));
            let scale = t0.length() + j.planes[1].length() + j.planes[2].length();
            prop_assert!((t0 - j.planes[0]).length() <= 1e-14 * scale);
            let d1 = (tp - tm) / (2.0 * step);
            let d2 = (tp - 2.0 * t0 + tm) / (step * step);
            prop_assert!((d1 - j.planes[1]).length() <= 1e-7 * scale, "τ′ at {}: {} vs {}", theta, d1, j.planes[1]);
            prop_assert!((d2 - j.planes[2]).length() <= 1e-6 * scale, "τ″ at {}: {} vs {}", theta, d2, j.planes[2]);
            let cone = j.osculating_cone().map_err(fail)?;
            let start = cone.eval(0.0).map_err(fail)?;
            prop_assert!(projective_gap(start.homogeneous(), j.planes[0]) <= 1e-14);
            let g = cone.generator(0.0).map_err(fail)?;
            let on = [j.frame.p0, j.frame.p1].map(|p| line_point_incidence(g, DVec4::from((p, 1.0))));
            // τ ∧ τ′ is as accurate as the angle between τ and τ′ allows:
            // rounding ε·‖τ‖ moves the line by ≈ ε/sin∠(τ, τ′).
            let (u, v) = (j.planes[0].normalize(), j.planes[1].normalize());
            let sin = (v - u * u.dot(v)).length();
            let bound = 1e-14 * (1.0 + 1.0 / sin);
            // P₁ solves F = 0 only to the trace tolerance (10⁻¹², the sine of
            // C₁′'s angle with τ), so it is off τ ∧ τ′ by that much more.
            let traced = 16.0 * TraceOptions::default().tolerance;
            prop_assert!(on[0] <= bound && on[1] <= bound + traced, "generator at {}: {:?} (sin {:e})", theta, on, sin);
            let vertex = cone.regression_point(0.0).map_err(fail)?;
            prop_assert!(projective_gap(vertex.homogeneous(), j.frame.regression_point.homogeneous()) <= 1e-9,
                "vertex {:?} vs R {:?}", vertex, j.frame.regression_point);
        }
        // Every traced plane touches both curves, both on one side.
        let size = 2.0 * (r.max(a).max(b) + h);
        let points: Vec<DVec3> = (0..=256)
            .flat_map(|k| {
                let t = 4.0 * k as f64 / 256.0;
                [c0.point(t).unwrap(), c1.point(t).unwrap()]
            })
            .collect();
        for &(theta, _) in e.samples() {
            let f = e.at(theta).map_err(fail)?;
            let [_, d0, ..] = c0.cartesian_derivatives(theta).unwrap();
            let [_, d1, ..] = c1.cartesian_derivatives(f.phi).unwrap();
            let n = f.tangent_plane.normal().normalize();
            let v = f.tangent_plane.homogeneous() / f.tangent_plane.normal().length();
            for p in [f.p0, f.p1] {
                prop_assert!((n.dot(p) + v.w).abs() <= 1e-12 * size);
            }
            prop_assert!(n.dot(d0.normalize()).abs() <= 1e-12 && n.dot(d1.normalize()).abs() <= 1e-11);
            let (lo, hi) = points.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
                let s = n.dot(*p) + v.w;
                (lo.min(s), hi.max(s))
            });
            prop_assert!(lo.max(-hi) >= -1e-12 * size, "θ = {}: the plane cuts a curve ({:e}, {:e})", theta, lo, hi);
        }
    }
}

/// The fixture of the task: circle r = 1 in z = 0, ellipse 1.5 × 0.8 in
/// z = 1: the line of regression has its cusps at the circle's axis points
/// θ = 0, 1, 2, 3 (the seam once, at the start); a cone and a cylinder
/// have none.
#[test]
fn cusps_of_the_fixture() {
    let c0 = ellipse(1.0, 1.0, DVec3::ZERO, DVec3::X, DVec3::Y);
    let c1 = ellipse(1.5, 0.8, DVec3::Z, DVec3::X, DVec3::Y);
    let e = Envelope::trace_convex(&c0, &c1, TraceOptions::default()).unwrap();
    let cusps = e.cusps().unwrap();
    assert_eq!(cusps.len(), 4, "{cusps:?}");
    for (k, t) in cusps.iter().enumerate() {
        assert!((t - k as f64).abs() <= 1e-13, "{cusps:?}");
    }
    for radius in [2.0, 1.0] {
        let c1 = ellipse(radius, radius, DVec3::Z, DVec3::X, DVec3::Y);
        let e = Envelope::trace_convex(&c0, &c1, TraceOptions::default()).unwrap();
        assert_eq!(e.cusps().unwrap(), Vec::<f64>::new());
    }
}
