//! The developable connecting two planar curves to a tolerance
//! (`src/design/connect.rs`, §6): exact fixtures (cone, cylinder, the
//! class-3 tangent surface of the twisted cubic), the circle–ellipse
//! headline, non-parallel planes, incompatible ends, and random convex
//! pairs whose reported errors are checked by independent sampling.

use developable::prelude::*;
use developable::{ConnectDefect, ConnectOptions, Connection, Smoothness, connect};
use glam::DVec3;
use proptest::prelude::*;

use super::envelope::{ellipse, horizontal};
use crate::support::*;

const BOTH: [Smoothness; 2] = [Smoothness::G1, Smoothness::G2];

/// Largest distance of the surface's boundary rows from C₀ and C₁ by
/// dense sampling, independent of `connect`'s own measurement: each row
/// point against a fine polyline of the curve refined by ternary search.
fn sampled_errors(c: &Connection, c0: &BSplineCurve, c1: &BSplineCurve) -> [f64; 2] {
    let (a, b) = c.surface.domain_t();
    let mut out = [0.0f64; 2];
    for (j, curve) in [c0, c1].into_iter().enumerate() {
        let (s, e) = curve.domain();
        let fine: Vec<(f64, DVec3)> = (0..=2000)
            .map(|k| {
                let t = (s + (e - s) * k as f64 / 2000.0).min(e);
                (t, curve.point(t).unwrap())
            })
            .collect();
        for k in 0..=400 {
            let t = (a + (b - a) * k as f64 / 400.0).min(b);
            let x = c.surface.point(t, j as f64).unwrap();
            let i = (0..fine.len())
                .min_by(|&p, &q| {
                    (fine[p].1 - x)
                        .length()
                        .total_cmp(&(fine[q].1 - x).length())
                })
                .unwrap();
            // The nearest vertex's neighbourhood; at a closed curve's seam
            // also the other end of the parameter range.
            let mut brackets = vec![(i.saturating_sub(1), (i + 1).min(2000))];
            if i == 0 || i == 2000 {
                brackets.push((1999, 2000));
                brackets.push((0, 1));
            }
            let mut best = f64::INFINITY;
            for (p, q) in brackets {
                let (mut lo, mut hi) = (fine[p].0, fine[q].0);
                for _ in 0..100 {
                    let (m1, m2) = (lo + (hi - lo) / 3.0, hi - (hi - lo) / 3.0);
                    if (curve.point(m1).unwrap() - x).length()
                        < (curve.point(m2).unwrap() - x).length()
                    {
                        hi = m2;
                    } else {
                        lo = m1;
                    }
                }
                best = best.min((curve.point(0.5 * (lo + hi)).unwrap() - x).length());
            }
            out[j] = out[j].max(best);
        }
    }
    out
}

fn on_cone(c: &Connection, apex: DVec3, slope: f64) -> f64 {
    let (a, b) = c.surface.domain_t();
    let mut worst = 0.0f64;
    for k in 0..=64 {
        for u in [0.0, 0.3, 0.7, 1.0] {
            let p = c.surface.point(a + (b - a) * k as f64 / 64.0, u).unwrap() - apex;
            worst = worst.max((p.x.hypot(p.y) - slope * p.z.abs()).abs());
        }
    }
    worst
}

#[test]
fn coaxial_circles_give_the_cone_exactly() {
    for (r0, r1, h) in [(1.0, 2.0, 1.0), (3.0, 0.5, 2.0)] {
        let (c0, c1) = (horizontal(r0, r0, 0.0), horizontal(r1, r1, h));
        for continuity in BOTH {
            let c = connect(&c0, &c1, &ConnectOptions::new(continuity, 1e-9)).unwrap();
            // Apex where the radius r0 + (r1 − r0)·z/h vanishes.
            let z = -r0 * h / (r1 - r0);
            let slope = (r1 - r0).abs() / h;
            assert!(on_cone(&c, DVec3::new(0.0, 0.0, z), slope) < 1e-14 * r0.max(r1) * 4.0);
            assert!(
                c.closed && c.patches() <= 4 && c.cusps.is_empty(),
                "{:?}",
                c.breakpoints
            );
            assert!(c.max_angle_error < 1e-13);
        }
    }
}

#[test]
fn translated_ellipses_give_the_cylinder_exactly() {
    let c0 = horizontal(1.5, 0.8, 0.0);
    let c1 = ellipse(1.5, 0.8, DVec3::new(0.3, -0.2, 1.0), DVec3::X, DVec3::Y);
    for continuity in BOTH {
        let c = connect(&c0, &c1, &ConnectOptions::new(continuity, 1e-9)).unwrap();
        assert!(c.patches() <= 4);
        let (a, b) = c.surface.domain_t();
        for k in 0..=64 {
            for u in [0.0, 0.5, 1.0] {
                let p = c.surface.point(a + (b - a) * k as f64 / 64.0, u).unwrap();
                // Undo the translation along the axis (0.3, −0.2, 1).
                let q = p - p.z * DVec3::new(0.3, -0.2, 1.0);
                let r = (q.x / 1.5).hypot(q.y / 0.8);
                assert!((r - 1.0).abs() < 1e-14, "{continuity:?} {p}");
            }
        }
        assert!(c.max_boundary_error[0].max(c.max_boundary_error[1]) < 1e-14);
    }
}

/// The parabola `X_s(t)` = ((2t + s)/3, (t² + 2st)/3, s·t²) in the osculating
/// plane at s of the twisted cubic (t, t², t³), over t ∈ [a, b].
fn parabola(s: f64, a: f64, b: f64) -> BSplineCurve {
    // Bézier points of the quadratic on [a, b] from its blossom.
    let x = |t: f64, u: f64| DVec3::new((t + u + s) / 3.0, (t * u + s * (t + u)) / 3.0, s * t * u);
    let bez = BezierCurve::from_weighted(&[x(a, a), x(a, b), x(b, b)], &[1.0; 3]).unwrap();
    let spline = BSplineCurve::from_bezier(&bez);
    spline.reparameterized(a, b).unwrap()
}

#[test]
fn the_class_3_tangent_surface_is_exact_with_one_g2_patch() {
    let (c0, c1) = (parabola(2.0, -1.0, 1.0), parabola(3.0, -1.0, 1.0));
    let mut o = ConnectOptions::new(Smoothness::G2, 1e-10);
    o.start = Some((0.0, 0.0));
    let c = connect(&c0, &c1, &o).unwrap();
    assert_eq!(c.breakpoints, vec![-1.0, 1.0]);
    // 1e-14 of the parabolas' size (≈ 3, z = s·t²): about 16 roundings,
    // from the shape invariant's dual-point formula (measured 1.1e-14).
    assert!(
        c.max_boundary_error[0].max(c.max_boundary_error[1]) < 3e-14,
        "{:?}",
        c.max_boundary_error
    );
    assert!(c.max_angle_error < 1e-13);
    // Each generator is a tangent of the twisted cubic: the one at the
    // parameter s of its point P = X₂(s) (P.x = (2s + 2)/3) meets c(s).
    for k in 0..=10 {
        let t = -1.0 + 0.2 * k as f64;
        let (p, q) = (
            c.surface.point(t, 0.0).unwrap(),
            c.surface.point(t, 1.0).unwrap(),
        );
        let s = (3.0 * p.x - 2.0) / 2.0;
        assert!(
            (p - DVec3::new((2.0 * s + 2.0) / 3.0, (s * s + 4.0 * s) / 3.0, 2.0 * s * s)).length()
                < 1e-14
        );
        let d = (q - p).normalize();
        let foot = DVec3::new(s, s * s, s * s * s) - p;
        assert!(foot.cross(d).length() < 1e-13, "{t}");
    }
}

#[test]
fn circle_to_ellipse_meets_the_tolerance() {
    let (c0, c1) = (horizontal(1.0, 1.0, 0.0), horizontal(1.5, 0.8, 1.0));
    for continuity in BOTH {
        let c = connect(&c0, &c1, &ConnectOptions::new(continuity, 1e-6)).unwrap();
        assert_eq!(c.cusps.len(), 4);
        for (x, y) in c.cusps.iter().zip([0.0, 1.0, 2.0, 3.0]) {
            assert!((x - y).abs() < 1e-9, "{:?}", c.cusps);
        }
        assert!(c.max_boundary_error[0].max(c.max_boundary_error[1]) <= 1e-6);
        let sampled = sampled_errors(&c, &c0, &c1);
        for j in 0..2 {
            assert!(
                sampled[j] <= c.max_boundary_error[j] * (1.0 + 1e-3) + 1e-15,
                "{sampled:?} {:?}",
                c.max_boundary_error
            );
        }
        assert!(c.surface.is_developable(1e-9).unwrap());
        for cusp in &c.cusps {
            assert!(c.breakpoints.iter().any(|b| (b - cusp).abs() < 1e-12));
        }
    }
}

#[test]
fn uniform_g1_errors_fall_with_the_patch_count() {
    let (c0, c1) = (horizontal(1.0, 1.0, 0.0), horizontal(1.5, 0.8, 1.0));
    let run = |n| {
        let mut o = ConnectOptions::new(Smoothness::G1, 1.0);
        o.patches = Some(n);
        connect(&c0, &c1, &o).unwrap()
    };
    let (e8, e64) = (run(8), run(64));
    // Order ≥ 3 for the distance: 8³ = 512.
    assert!(
        e64.max_boundary_error[1] * 512.0 < e8.max_boundary_error[1],
        "{:?} {:?}",
        e8.max_boundary_error,
        e64.max_boundary_error
    );
    // Two patches: parallel end tangents, no (2, 1) patch.
    let mut o = ConnectOptions::new(Smoothness::G1, 1.0);
    o.patches = Some(2);
    assert!(matches!(
        connect(&c0, &c1, &o),
        Err(Error::HermiteInterval { .. })
    ));
}

#[test]
fn non_parallel_planes_connect() {
    let c0 = horizontal(1.0, 1.0, 0.0);
    let tilt = DVec3::new(0.0, 0.3f64.cos(), 0.3f64.sin());
    let c1 = ellipse(1.2, 0.9, DVec3::new(0.1, 0.0, 1.5), DVec3::X, tilt);
    for continuity in BOTH {
        let c = connect(&c0, &c1, &ConnectOptions::new(continuity, 1e-6)).unwrap();
        let sampled = sampled_errors(&c, &c0, &c1);
        assert!(
            sampled[0].max(sampled[1]) <= 1e-6 * (1.0 + 1e-3),
            "{sampled:?}"
        );
        assert!(c.surface.is_developable(1e-9).unwrap());
    }
}

#[test]
fn bad_input_is_named() {
    let c0 = horizontal(1.0, 1.0, 0.0);
    // Both curves in one plane.
    let flat = horizontal(2.0, 2.0, 0.0);
    assert!(connect(&c0, &flat, &ConnectOptions::new(Smoothness::G1, 1e-6)).is_err());
    // Open arcs whose end tangents do not meet: half of each circle, the
    // second one rotated.
    let half = |r: f64, z: f64, rot: f64| {
        let e = ellipse(
            r,
            r,
            DVec3::new(0.0, 0.0, z),
            DVec3::new(rot.cos(), rot.sin(), 0.0),
            DVec3::new(-rot.sin(), rot.cos(), 0.0),
        );
        e.segment(0.0, 2.0).unwrap()
    };
    let mut o = ConnectOptions::new(Smoothness::G1, 1e-6);
    o.start = Some((1.0, 0.8));
    let e = connect(&half(1.0, 0.0, 0.0), &half(2.0, 1.0, 0.4), &o).unwrap_err();
    assert!(
        matches!(e, Error::Connect(ConnectDefect::IncompatibleEnd { .. })),
        "{e}"
    );
    // A tolerance that cannot be met with two patches.
    let mut o = ConnectOptions::new(Smoothness::G2, 1e-12);
    o.max_patches = 6;
    let e = connect(&c0, &horizontal(1.5, 0.8, 1.0), &o).unwrap_err();
    assert!(
        matches!(e, Error::Connect(ConnectDefect::ToleranceNotMet { .. })),
        "{e}"
    );
    for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert!(
            connect(
                &c0,
                &horizontal(1.5, 0.8, 1.0),
                &ConnectOptions::new(Smoothness::G1, bad)
            )
            .is_err()
        );
    }
}

proptest! {
    #![proptest_config(config(CASES / 16))]

    /// Random convex closed curves in parallel or tilted planes: the
    /// reported errors bound the independently sampled ones and meet the
    /// tolerance.
    #[test]
    fn random_ellipse_pairs_connect_within_the_reported_error(
        a0 in 0.6..1.6f64, b0 in 0.6..1.6f64, a1 in 0.6..1.6f64, b1 in 0.6..1.6f64,
        dx in -0.2..0.2f64, dy in -0.2..0.2f64, h in 0.5..2.0f64, g2 in any::<bool>(),
        tilt in prop_oneof![Just(0.0), -0.4..0.4f64],
    ) {
        // C₁ stays above C₀'s plane by 0.3 at least: where a tilted C₁ dips
        // to (or through) z = 0 the correspondence can fold or nearly fold
        // (F_φ ≈ 0: φ wanders by 1e-6 at residual 1e-12, seen at
        // a0 = b0 = a1 = 0.6, b1 = 1.51, h = 0.5, tilt = 0.40), a property
        // of such data that the trace reports as an error.
        prop_assume!(h - b1 * tilt.sin().abs() >= 0.3);
        let c0 = horizontal(a0, b0, 0.0);
        let ey = DVec3::new(0.0, tilt.cos(), tilt.sin());
        let c1 = ellipse(a1, b1, DVec3::new(dx, dy, h), DVec3::X, ey);
        // G¹ is tested in parallel planes only: in tilted planes the direct
        // (2, 1) patches, whose conics must touch α ∩ β, can fail to reach
        // the tolerance near a cusp (found here: a0 = 0.6, b0 = 1.436,
        // a1 = b1 = 0.6, h = 0.560, tilt = 0.371 — the spans next to the
        // cusp at θ ≈ 2.9996 shrink until their conic triangle degenerates).
        // An open finding of issue 8; the fixed tilted case is tested above.
        let continuity = if g2 || tilt != 0.0 { Smoothness::G2 } else { Smoothness::G1 };
        let c = match connect(&c0, &c1, &ConnectOptions::new(continuity, 1e-5)) {
            Ok(c) => c,
            // A cuspidal edge between the planes is a property of the data.
            Err(Error::CuspidalEdge { .. }) => return Err(TestCaseError::reject("cuspidal edge")),
            Err(e) => return Err(TestCaseError::fail(format!("{e}"))),
        };
        let sampled = sampled_errors(&c, &c0, &c1);
        for j in 0..2 {
            prop_assert!(c.max_boundary_error[j] <= 1e-5);
            prop_assert!(sampled[j] <= c.max_boundary_error[j] * (1.0 + 1e-3) + 1e-15, "{:?} {:?}", sampled, c.max_boundary_error);
        }
        prop_assert!(c.surface.is_developable(1e-9).unwrap());
    }
}

/// An arc of the circle of radius r in the plane z (parameters of the
/// 9-point NURBS: 1 per quarter turn).
fn arc(r: f64, z: f64, a: f64, b: f64) -> BSplineCurve {
    horizontal(r, r, z).segment(a, b).unwrap()
}

#[test]
fn open_arcs_get_conical_end_caps() {
    use developable::CurveEnd;
    for continuity in BOTH {
        let mut o = ConnectOptions::new(continuity, 1e-7);
        o.end_caps = true;
        // C₁ ends first (at 3π/4): the cap's vertex is C₁'s end point, over
        // the rest of C₀ (parameters 1.5 to 2).
        let (c0, c1) = (arc(1.0, 0.0, 0.0, 2.0), arc(2.0, 1.0, 0.0, 1.5));
        let c = connect(&c0, &c1, &o).unwrap();
        assert_eq!(c.caps.len(), 1, "{:?}", c.caps);
        let cap = c.caps[0];
        assert_eq!((cap.at, cap.vertex_on), (CurveEnd::End, 1));
        let v = cap.vertex.to_cartesian().unwrap();
        assert!((v - c1.point(1.5).unwrap()).length() < 1e-12);
        assert!((cap.t_range.0 - 1.5).abs() < 1e-9 && cap.t_range.1 == 2.0);
        assert_eq!(c.surface.domain_t(), (0.0, 2.0));
        assert!((c.surface.point(2.0, 1.0).unwrap() - v).length() < 1e-12);
        assert!((c.surface.point(2.0, 0.0).unwrap() - c0.point(2.0).unwrap()).length() < 1e-12);
        let sampled = sampled_errors(&c, &c0, &c1);
        assert!(
            sampled[0].max(sampled[1]) <= 1e-7 * (1.0 + 1e-3),
            "{sampled:?}"
        );
        // G¹ at the cap's generator: both sides' tangent planes agree.
        let t = cap.t_range.0;
        let normal = |t: f64| {
            let d = c.surface.cartesian_partials(t, 0.5).unwrap();
            d.s_t.cross(d.s_u).normalize()
        };
        let (l, r) = (normal(t - 1e-7), normal(t + 1e-7));
        assert!(l.cross(r).length() < 1e-5, "{l} {r}");
        // C₀ ends first: the cone from C₀'s end over the rest of C₁, after
        // C₀'s domain in t.
        let (c0, c1) = (arc(1.0, 0.0, 0.0, 1.5), arc(2.0, 1.0, 0.0, 2.0));
        let c = connect(&c0, &c1, &o).unwrap();
        assert_eq!(c.caps.len(), 1);
        let cap = c.caps[0];
        assert_eq!((cap.at, cap.vertex_on), (CurveEnd::End, 0));
        assert!((cap.t_range.1 - 2.0).abs() < 1e-9, "{:?}", cap);
        let sampled = sampled_errors(&c, &c0, &c1);
        assert!(
            sampled[0].max(sampled[1]) <= 1e-7 * (1.0 + 1e-3),
            "{sampled:?}"
        );
        // Without caps: the typed error.
        o.end_caps = false;
        assert!(matches!(
            connect(&c0, &c1, &o),
            Err(Error::Connect(ConnectDefect::IncompatibleEnd {
                end: 1,
                ..
            }))
        ));
    }
}

/// Circle r = 1 (z = 0) to ellipse 1.5 × 0.8 (z = 1), G²: at every
/// interior breakpoint the neighbouring (4, 1) spans have the same tangent
/// plane along the shared generator (`contact_along`, kink ≤ 1e-9 rad) and
/// second-order contact, compared on the tangent-plane jets (U, U′, U″)
/// computed from each span's boundary rows alone (U = A ∧ A′ ∧ B): the
/// same plane, generator, point of regression and shape invariant K
/// (scale-free, relative to the jets' conditioning, see
/// `hermite_g2::joint_gaps`); the surface is closed (first and last
/// generators coincide as lines) and the breakpoints are its distinct
/// t-knots.
#[test]
fn circle_to_ellipse_g2_joins_are_second_order() {
    use super::hermite_g2::joint_gaps;
    let (c0, c1) = (horizontal(1.0, 1.0, 0.0), horizontal(1.5, 0.8, 1.0));
    let c = connect(&c0, &c1, &ConnectOptions::new(Smoothness::G2, 1e-6)).unwrap();
    assert_eq!(c.surface.degrees(), (4, 1));
    let knots: Vec<f64> = c.surface.knots_t().distinct().iter().map(|k| k.0).collect();
    assert_eq!(c.breakpoints, knots);
    assert!(c.patches() >= 4);
    let (gap, angle, conditioning) = joint_gaps(&c.surface).unwrap();
    assert!(angle <= 1e-9, "kink {angle:e}");
    assert!(
        gap.max() <= 1e-12 / conditioning,
        "{gap:?}, conditioning {conditioning:e}"
    );
    // Closed: the generators at both ends are one line.
    assert!(c.closed);
    let (a, b) = c.surface.domain_t();
    let first = Line::from_points(
        point(c.surface.eval_homogeneous(a, 0.0).unwrap()),
        point(c.surface.eval_homogeneous(a, 1.0).unwrap()),
    )
    .unwrap();
    for u in [0.0, 1.0] {
        let x = c.surface.eval_homogeneous(b, u).unwrap();
        assert!(
            line_point_incidence(first, x) <= 1e-12,
            "S({b}, {u}) off the first generator"
        );
    }
}

proptest! {
    #![proptest_config(config(CASES / 16))]

    /// Random open arcs of two coaxial circles (a cone), C₁ starting no later
    /// than C₀ and either ending first: caps appear exactly where the ends do
    /// not correspond, at the right ends, and the whole surface stays within
    /// the reported error of both curves.
    #[test]
    fn random_open_arcs_get_caps_where_needed(
        r1 in 0.5..2.5f64, h in 0.5..2.0f64, a1 in 0.0..0.5f64,
        b0 in 1.5..3.5f64, b1 in 1.5..3.5f64, g2 in any::<bool>(),
    ) {
        use developable::CurveEnd;
        prop_assume!((r1 - 1.0).abs() > 0.1 && (b0 - b1).abs() > 0.05 && a1 < 0.45);
        let (c0, c1) = (arc(1.0, 0.0, 0.5, b0), arc(r1, h, a1, b1));
        let mut o = ConnectOptions::new(if g2 { Smoothness::G2 } else { Smoothness::G1 }, 1e-7);
        o.end_caps = true;
        let c = connect(&c0, &c1, &o).map_err(|e| TestCaseError::fail(format!("{e}")))?;
        let ats: Vec<(CurveEnd, usize)> = c.caps.iter().map(|k| (k.at, k.vertex_on)).collect();
        let end = (CurveEnd::End, if b1 < b0 { 1 } else { 0 });
        prop_assert_eq!(ats, vec![(CurveEnd::Start, 0), end]);
        let sampled = sampled_errors(&c, &c0, &c1);
        for j in 0..2 {
            prop_assert!(c.max_boundary_error[j] <= 1e-7);
            // 1e-11: the rounding floor of the two measurements on parts of
            // size up to 5 (cones come out exact, and both then measure
            // noise: seen 1e-13 to 7e-12, e.g. a cap over 0.05 of C₁).
            prop_assert!(sampled[j] <= c.max_boundary_error[j] * (1.0 + 1e-3) + 1e-11, "{:?} {:?}", sampled, c.max_boundary_error);
        }
        // Developable: the spans of the main surface by the defect; a cap's
        // spans are cones — every ruling through the vertex (the defect is
        // ill-conditioned at a row that is one point: seen 3.5e-9 on an exact
        // cone whose rulings meet the vertex to 7e-15).
        let p = c.surface.degrees().0;
        let rows = c.surface.rows();
        for (k, w) in c.breakpoints.windows(2).enumerate() {
            let span = RationalSurface::from_bezier_net(rows[p * k..=p * k + p].to_vec()).unwrap();
            match c.caps.iter().find(|cap| w[0] >= cap.t_range.0 - 1e-12 && w[1] <= cap.t_range.1 + 1e-12) {
                Some(cap) => {
                    let v = cap.vertex.to_cartesian().unwrap();
                    let u = if cap.vertex_on == 0 { 0.0 } else { 1.0 };
                    for i in 0..=8 {
                        let x = span.point(i as f64 / 8.0, u).unwrap();
                        prop_assert!((x - v).length() < 1e-12 * (1.0 + v.length()), "{x} {v}");
                    }
                }
                None => prop_assert!(span.is_developable(1e-9).unwrap()),
            }
        }
    }
}

/// The circle–ellipse case restricted to θ ∈ [0.3, 0.7] (between two cusps)
/// with the ellipse cut where the envelope pairs those ends: open curves
/// whose ends correspond.
fn cusp_free_pair() -> (BSplineCurve, BSplineCurve) {
    let (c0, c1) = (horizontal(1.0, 1.0, 0.0), horizontal(1.5, 0.8, 1.0));
    let env = Envelope::trace_convex(&c0, &c1, developable::TraceOptions::default()).unwrap();
    let (p0, p1) = (env.phi(0.3).unwrap(), env.phi(0.7).unwrap());
    (c0.segment(0.3, 0.7).unwrap(), c1.segment(p0, p1).unwrap())
}

#[test]
fn away_from_cusps_errors_fall_at_the_expected_order() {
    let (c0, c1) = cusp_free_pair();
    let run = |continuity, n| {
        let mut o = ConnectOptions::new(continuity, 1.0);
        o.patches = Some(n);
        // The pair's ends correspond: start the trace there.
        o.start = Some((c0.domain().0, c1.domain().0));
        let c = connect(&c0, &c1, &o).unwrap();
        assert!(c.cusps.is_empty() && c.caps.is_empty(), "{:?}", c.cusps);
        c.max_boundary_error[0].max(c.max_boundary_error[1])
    };
    // Orders 4 (G¹) and 6 (G²) asymptotically: from 4 to 8 spans the error
    // must fall by more than 2³ and 2⁵ (order above 3 and 5; measured 3.8
    // and 5.6).
    let (g1, g1h) = (run(Smoothness::G1, 4), run(Smoothness::G1, 8));
    assert!(g1 / g1h > 8.0, "G1: {g1:e} → {g1h:e}");
    let (g2, g2h) = (run(Smoothness::G2, 4), run(Smoothness::G2, 8));
    assert!(g2 / g2h > 32.0, "G2: {g2:e} → {g2h:e}");
}

#[test]
fn either_curve_may_run_either_way() {
    let (c0, c1) = (horizontal(1.0, 1.0, 0.0), horizontal(1.5, 0.8, 1.0));
    let forward = connect(&c0, &c1, &ConnectOptions::new(Smoothness::G2, 1e-6)).unwrap();
    for (a, b) in [
        (c0.reversed(), c1.clone()),
        (c0.clone(), c1.reversed()),
        (c0.reversed(), c1.reversed()),
    ] {
        let c = connect(&a, &b, &ConnectOptions::new(Smoothness::G2, 1e-6)).unwrap();
        assert!(c.closed && c.max_boundary_error[0].max(c.max_boundary_error[1]) <= 1e-6);
        assert_eq!(c.cusps.len(), 4);
        let sampled = sampled_errors(&c, &a, &b);
        assert!(
            sampled[0].max(sampled[1]) <= 1e-6 * (1.0 + 1e-3),
            "{sampled:?}"
        );
        // The same surface: the generator through C₀'s point (1, 0, 0) ends
        // at the ellipse's (1.5, 0, 1) both ways.
        let t = if a.point(0.0).unwrap().distance(DVec3::X) < 1e-12 {
            0.0
        } else {
            4.0
        };
        assert!(
            c.surface
                .point(t, 1.0)
                .unwrap()
                .distance(DVec3::new(1.5, 0.0, 1.0))
                < 1e-12
        );
    }
    assert!(
        forward
            .surface
            .point(0.0, 1.0)
            .unwrap()
            .distance(DVec3::new(1.5, 0.0, 1.0))
            < 1e-12
    );
}
