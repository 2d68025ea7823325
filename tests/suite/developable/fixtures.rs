//! Analytic fixtures of developables in dual form (`docs/math.md` §3–5,
//! Pottmann & Farin 1995 §4–5):
//!
//! * the tangent surface of the twisted cubic (t, t², t³) — its osculating
//!   planes as a dual cubic: classification, line of regression,
//!   generators, sections, the converted surface between x = −1 and x = 2;
//!   the dual cubic's roots through a point;
//! * right circular cones and cylinders as dual quadratics and cubics:
//!   kind, vertex and direction, exactness of the converted surface
//!   (points, K = 0, mean curvature); a cylinder perturbed by 1e-9;
//!   classification under translations.
//!
//! Tolerances are stated with their reason; the closed forms are exact, so
//! most comparisons are at rounding level (≈ 1e-14 relative).

use developable::{
    Conversion, DevelopableKind, DualBezier, Element, Error, FrameChoice, Line, Plane, PlaneCurve,
    Point, PointCurve, Projectivity, RationalCurve, SectionLines, ToTensorProduct,
};
use glam::{DVec3, DVec4};

use crate::support::*;

/// The Cartesian point of a homogeneous vector known to be finite.
fn cart(x: DVec4) -> DVec3 {
    x.truncate() / x.w
}

// ---------------------------------------------------------------------------
// The tangent surface of the twisted cubic
// ---------------------------------------------------------------------------

#[test]
fn twisted_cubic_osculating_planes() {
    let u = osculating_planes();
    for t in grid(10) {
        let v = u.eval_homogeneous(t).unwrap();
        let expected = DVec4::new(-3.0 * t * t, 3.0 * t, -1.0, t * t * t);
        // Bernstein sums of small integers: rounding only.
        assert!((v - expected).length() <= 1e-15, "U({t}) = {v}");
        // The plane contains c, c′ and c″ (the osculating plane).
        let [c, d1, d2] = cubic(t);
        // Products of numbers ≤ 6: a few ulps of 1.
        assert!(v.dot(c.extend(1.0)).abs() <= 1e-14);
        assert!(v.dot(d1.extend(0.0)).abs() <= 1e-14);
        assert!(v.dot(d2.extend(0.0)).abs() <= 1e-14);
        assert_eq!(u.tangent_plane(t).unwrap(), u.eval(t).unwrap());
    }
}

#[test]
fn twisted_cubic_is_a_tangent_surface() {
    let u = osculating_planes();
    let c = u.classify();
    assert_eq!(c.kind, DevelopableKind::Tangent);
    assert_eq!(c.kind.name(), "tangent");
    // Four independent planes: σ₄/σ₁ is of order one, far above 1e-10.
    assert!(c.ratios[2] > 1e-3, "{:?}", c.ratios);
    assert!(c.ratios[0] >= c.ratios[1] && c.ratios[1] >= c.ratios[2]);
}

#[test]
fn twisted_cubic_line_of_regression_is_the_cubic() {
    let u = osculating_planes();
    let r = u.line_of_regression().unwrap();
    assert_eq!(r.degree(), 3); // 3m − 6
    for t in grid(16) {
        let [c, d1, _] = cubic(t);
        // Wedges of small integer vectors: rounding only.
        let x = r.point(t).unwrap();
        assert!((x - c).length() <= 1e-14, "R({t}) = {x}, c = {c}");
        let y = u.regression_point(t).unwrap().to_cartesian().unwrap();
        assert!((y - c).length() <= 1e-14, "regression point at {t}: {y}");
        // The generator is the tangent line of the cubic.
        let g = u.generator(t).unwrap();
        let tangent =
            Line::from_points(pt(c.x, c.y, c.z), Point::at_infinity(d1).unwrap()).unwrap();
        assert!(g.coincides(tangent), "generator at {t}");
        assert!(g.contains(pt(c.x, c.y, c.z)));
        let d = g.direction().normalize();
        assert!(d.cross(d1.normalize()).length() <= 1e-14);
    }
}

#[test]
fn twisted_cubic_tangent_surface_between_two_planes() {
    let u = osculating_planes();
    let (alpha, beta) = (pl(1.0, 0.0, 0.0, 1.0), pl(1.0, 0.0, 0.0, -2.0)); // x = −1, x = 2
    // Every generator passes its point of regression (x = t) between the
    // planes: the patch holds both sheets and the cuspidal edge, refused by
    // default and exact when asked for.
    assert_eq!(
        u.to_tensor_product(alpha, beta),
        Err(Error::CuspidalEdge {
            start: 0.0,
            end: 1.0
        })
    );
    assert_eq!(u.cuspidal_intervals(alpha, beta).unwrap(), [(0.0, 1.0)]);
    let both_sheets = Conversion {
        allow_cuspidal_edge: true,
        ..Conversion::default()
    };
    let s = u.to_tensor_product_with(alpha, beta, &both_sheets).unwrap();
    assert_eq!(s.degrees(), (4, 1));
    assert_eq!(s.control_counts(), (5, 2));
    for t in grid(12) {
        let [c, d1, _] = cubic(t);
        // The boundaries: the generator c + s·c′ meets x = k at s = k − t.
        let a = s.point(t, 0.0).unwrap();
        let b = s.point(t, 1.0).unwrap();
        let ea = DVec3::new(-1.0, -t * t - 2.0 * t, -2.0 * t.powi(3) - 3.0 * t * t);
        let eb = DVec3::new(2.0, -t * t + 4.0 * t, -2.0 * t.powi(3) + 6.0 * t * t);
        assert!((a - ea).length() <= 1e-14, "S({t}, 0) = {a}, expected {ea}");
        assert!((b - eb).length() <= 1e-14, "S({t}, 1) = {b}, expected {eb}");
        for u_ in grid(8) {
            // Every point is c(t) + s·c′(t) with s = x − t.
            let p = s.point(t, u_).unwrap();
            let q = c + (p.x - t) * d1;
            assert!(
                (p - q).length() <= 1e-13,
                "S({t}, {u_}) = {p} is not on the tangent line"
            );
            assert!((-1.0 - 1e-14..=2.0 + 1e-14).contains(&p.x));
        }
    }
    // Developable: det[A, A′, B, B′] ≡ 0 (integer data: rounding only).
    assert!(s.developability_defect().unwrap() <= 1e-14);
    // K = 0 away from the cuspidal edge (the cubic itself, s = 0).
    for t in [0.1, 0.4, 0.7, 0.95] {
        for u_ in [0.05, 0.2, 0.8, 0.95] {
            let p = s.point(t, u_).unwrap();
            if (p.x - t).abs() < 0.3 {
                continue;
            }
            let k = s.gaussian_curvature(t, u_).unwrap();
            assert!(k.abs() <= 1e-10, "K({t}, {u_}) = {k:e}");
            // The normal is the osculating plane's.
            let n = s.normal(t, u_).unwrap();
            let v = u.eval_homogeneous(t).unwrap().truncate().normalize();
            assert!(n.cross(v).length() <= 1e-12);
        }
    }
}

#[test]
fn twisted_cubic_sections_and_section_lines() {
    let u = osculating_planes();
    let gamma = pl(1.0, 0.0, 0.0, 1.0); // x = −1
    let c = u.section(gamma).unwrap();
    assert_eq!(c.degree(), 4);
    for t in grid(10) {
        let p = c.point(t).unwrap();
        let e = DVec3::new(-1.0, -t * t - 2.0 * t, -2.0 * t.powi(3) - 3.0 * t * t);
        assert!((p - e).length() <= 1e-14, "section at {t}: {p}");
    }
    let SectionLines {
        control: lines,
        frames,
    } = u.section_lines(gamma).unwrap();
    assert_eq!((lines.len(), frames.len()), (4, 3));
    for (i, (l, d)) in lines.iter().zip(u.elements()).enumerate() {
        assert!(l.lies_in(gamma) && l.lies_in(d), "control line {i}");
    }
    for (i, l) in frames.iter().enumerate() {
        assert!(
            l.lies_in(gamma) && l.lies_in(u.frame(i).unwrap()),
            "frame line {i}"
        );
    }
}

/// The osculating planes of (t, t², t³): V(t) = (3t², −3t, 1, −t³), a dual
/// cubic with Bernstein coefficients (0,0,1,0), (0,−1,1,0), (1,−2,1,0),
/// (3,−3,1,−1). Its line of regression is the cubic itself and its
/// generators are the cubic's tangents. (The planes of
/// [`osculating_planes`], oppositely oriented.)
fn dual_twisted_cubic() -> DualBezier {
    DualBezier::new(vec![
        DVec4::new(0.0, 0.0, 1.0, 0.0),
        DVec4::new(0.0, -1.0, 1.0, 0.0),
        DVec4::new(1.0, -2.0, 1.0, 0.0),
        DVec4::new(3.0, -3.0, 1.0, -1.0),
    ])
    .unwrap()
}

#[test]
fn dual_twisted_cubic_regression_and_generators() {
    let u = dual_twisted_cubic();
    let cubic = twisted_cubic();
    for step in 0..=20 {
        let t = step as f64 / 20.0;
        let v = DVec4::new(3.0 * t * t, -3.0 * t, 1.0, -t.powi(3));
        assert!(
            u.tangent_plane(t)
                .unwrap()
                .coincides_within(Plane::from_homogeneous(v).unwrap(), 1e-14)
        );
        let c = DVec3::new(t, t * t, t.powi(3));
        let r = u.regression_point(t).unwrap();
        let rc = r.to_cartesian().unwrap();
        assert!(
            (rc - c).length() <= 1e-13,
            "t = {t}: regression point {rc} vs {c}"
        );
        let g = u.generator(t).unwrap();
        let tangent = cubic.tangent_line(t).unwrap();
        assert!(
            g.coincides(tangent),
            "t = {t}: generator {g:?} vs tangent {tangent:?}"
        );
        // And the cubic's osculating plane is the dual curve's plane.
        assert!(
            cubic
                .osculating_plane(t)
                .unwrap()
                .coincides_within(u.eval(t).unwrap(), 1e-12)
        );
    }
}

/// Tangent planes through P = (1/2, 0.22, 0.08): V(t)·P = −(t − 0.2)(t − 0.5)(t − 0.8),
/// so exactly three, at 0.2, 0.5, 0.8; the control planes give 3 sign
/// changes (0.08, −0.14, 0.14, −0.08). Simple, well-separated roots are
/// refined to a few ulps: 1e-14.
#[test]
fn dual_twisted_cubic_planes_through_a_point() {
    let u = dual_twisted_cubic();
    let p = Point::from_cartesian(DVec3::new(0.5, 0.22, 0.08)).unwrap();
    assert_eq!(u.sign_changes(p), 3);
    let roots = u.roots(p).unwrap();
    assert_eq!(roots.len(), 3, "{roots:?}");
    for (r, e) in roots.iter().zip([0.2, 0.5, 0.8]) {
        assert!((r - e).abs() <= 1e-14, "{r} vs {e}");
    }
}

// ---------------------------------------------------------------------------
// Cone and cylinder
// ---------------------------------------------------------------------------

#[test]
fn cone_control_structure_is_the_circle_dual() {
    let u = cone();
    // The frames fix the weights to those of the circle: 1, 1, 1 relative
    // to the vectors above (the middle weight of a dual circular arc).
    let v = u.control_vectors();
    let (c, s) = (THETA.cos(), THETA.sin());
    let expected = [
        DVec4::new(c, -s, -1.0, 0.0),
        DVec4::new(1.0, 0.0, -c, 0.0),
        DVec4::new(c, s, -1.0, 0.0),
    ];
    let k = v[0].x / expected[0].x;
    for (a, b) in v.iter().zip(&expected) {
        assert!((*a - k * *b).length() <= 1e-15 * a.length(), "{a} vs {b}");
    }
    for t in grid(16) {
        let p = u.eval_homogeneous(t).unwrap();
        // A tangent plane of x² + y² = z² through the vertex: a² + b² = c², d = 0.
        assert!((p.x * p.x + p.y * p.y - p.z * p.z).abs() <= 1e-15 * p.length_squared());
        assert_eq!(p.w, 0.0);
    }
}

#[test]
fn cone_classification_and_vertex() {
    let u = cone();
    let c = u.classify();
    match c.kind {
        DevelopableKind::Cone(v) => {
            let v = v.to_cartesian().unwrap();
            assert!(v.length() <= 1e-14, "vertex {v}");
        }
        k => panic!("expected a cone, got {k:?} ({:?})", c.ratios),
    }
    // Three planes: rank 3, the smallest ratio is zero.
    assert!(c.ratios[1] > 0.1 && c.ratios[2] <= 1e-15, "{:?}", c.ratios);
    for t in grid(8) {
        assert!(u.regression_point(t).unwrap().coincides(Point::ORIGIN));
        assert!(u.generator(t).unwrap().contains(Point::ORIGIN));
    }
    // A dual quadratic has no line of regression curve.
    assert!(matches!(
        u.line_of_regression(),
        Err(Error::Degree {
            min: 3,
            found: 2,
            ..
        })
    ));
}

#[test]
fn cone_converts_exactly() {
    let u = cone();
    let (alpha, beta) = (pl(0.0, 0.0, 1.0, -1.0), pl(0.0, 0.0, 1.0, -2.0)); // z = 1, z = 2
    let s = u.to_tensor_product(alpha, beta).unwrap();
    assert_eq!(s.degrees(), (2, 1));
    assert!(s.developability_defect().unwrap() <= 1e-15);
    for t in grid(12) {
        for v in grid(6) {
            let p = s.point(t, v).unwrap();
            // On the cone, between the planes, inside the arc [−θ, θ].
            assert!(
                (p.x * p.x + p.y * p.y - p.z * p.z).abs() <= 1e-14 * p.z * p.z,
                "S({t}, {v}) = {p}"
            );
            assert!((1.0 - 1e-14..=2.0 + 1e-14).contains(&p.z));
            assert!(p.y.atan2(p.x).abs() <= THETA + 1e-14);
            // Weights of equal sign and equal size (both planes have normal z
            // and the generator's weight is −d·n): z is affine in u.
            assert!((p.z - (1.0 + v)).abs() <= 1e-14);
        }
        // Interior: K = 0 and |H| = cos ψ/(2r) = 1/(2√2·z) (half-angle ψ = 45°, r = z).
        for v in [0.1, 0.5, 0.9] {
            let p = s.point(t, v).unwrap();
            let k = s.gaussian_curvature(t, v).unwrap();
            assert!(k.abs() <= 1e-13, "K = {k:e}");
            let h = s.mean_curvature(t, v).unwrap();
            let expected = 1.0 / (2.0 * 2f64.sqrt() * p.z);
            assert!(
                (h.abs() - expected).abs() <= 1e-13 * expected,
                "H = {h}, expected ±{expected}"
            );
            // The normal is the tangent plane's.
            let n = s.normal(t, v).unwrap();
            let w = u.eval_homogeneous(t).unwrap().truncate().normalize();
            assert!(n.cross(w).length() <= 1e-13);
        }
    }
}

#[test]
fn cone_with_bisector_frames_is_another_cone() {
    // Bisector frames are not the circle's here (the control planes have
    // normals of different lengths relative to the circle's weights): the
    // result is another quadratic cone with the same vertex, touching the
    // end planes along the same generators.
    let (c, s) = (THETA.cos(), THETA.sin());
    let planes = [
        pl(c, -s, -1.0, 0.0),
        pl(1.0, 0.0, -c, 0.0),
        pl(c, s, -1.0, 0.0),
    ];
    let u = DualBezier::with_default_frames(&planes, &FrameChoice::Sum).unwrap();
    assert!(matches!(u.classify().kind, DevelopableKind::Cone(v) if v.coincides(Point::ORIGIN)));
    let end = Line::from_points(
        Point::ORIGIN,
        Point::at_infinity(cone_generator(-THETA)).unwrap(),
    );
    assert!(u.generator(0.0).unwrap().coincides(end.unwrap()));
    let p = u.eval_homogeneous(0.5).unwrap();
    let off = (p.x * p.x + p.y * p.y - p.z * p.z).abs() / p.length_squared();
    assert!(
        off > 1e-3,
        "bisector frames reproduced the circular cone ({off:e})"
    );
}

#[test]
fn cylinder_classification_and_exact_conversion() {
    let r = 2.0;
    let u = cylinder(r);
    let c = u.classify();
    match c.kind {
        DevelopableKind::Cylinder(d) => assert!(d.cross(DVec3::Z).length() <= 1e-15, "{d}"),
        k => panic!("expected a cylinder, got {k:?}"),
    }
    assert!(c.ratios[2] <= 1e-15);
    for t in grid(8) {
        let x = u.regression_point(t).unwrap();
        assert!(x.is_at_infinity());
        assert!(x.homogeneous().truncate().cross(DVec3::Z).length() <= 1e-15);
    }
    // z = 0 and z = 3, the second given with its normal down: the rows'
    // raw weights have opposite signs, and the conversion must still make
    // u ∈ [0, 1] the finite segment between the planes.
    let (alpha, beta) = (Plane::XY, pl(0.0, 0.0, -1.0, 3.0));
    let s = u.to_tensor_product(alpha, beta).unwrap();
    assert!(s.developability_defect().unwrap() <= 1e-15);
    for t in grid(8) {
        let (a, b) = (
            s.eval_homogeneous(t, 0.0).unwrap(),
            s.eval_homogeneous(t, 1.0).unwrap(),
        );
        assert!(a.w * b.w > 0.0, "weights {} and {}", a.w, b.w);
    }
    for t in grid(12) {
        for v in grid(6) {
            let p = s.point(t, v).unwrap();
            assert!(
                (p.truncate().length() - r).abs() <= 1e-14 * r,
                "S({t}, {v}) = {p}"
            );
            assert!((p.z - 3.0 * v).abs() <= 1e-14, "z = {} at u = {v}", p.z);
            assert!(p.y.atan2(p.x).abs() <= THETA + 1e-14);
        }
        for v in [0.0, 0.3, 0.7, 1.0] {
            let k = s.gaussian_curvature(t, v).unwrap();
            assert!(k.abs() <= 1e-13, "K = {k:e}");
            // ±1/(2R): the sign depends on the orientation of S_t × S_u.
            let h = s.mean_curvature(t, v).unwrap();
            assert!((h.abs() - 0.5 / r).abs() <= 1e-13, "H = {h}");
            let n = s.normal(t, v).unwrap();
            let p = s.point(t, v).unwrap();
            assert!(
                n.cross(p.with_z(0.0) / r).length() <= 1e-13,
                "normal {n} not radial"
            );
        }
    }
}

/// A cubic developable cone with vertex V = (1, −2, 3): its control planes
/// all pass through V, so the point of regression is V at every t and every
/// generator passes through V. The dual: a cylinder with direction d (all
/// planes contain the point at infinity (d, 0)) has its point of
/// regression at infinity in direction d.
#[test]
fn cone_and_cylinder() {
    let vertex = DVec3::new(1.0, -2.0, 3.0);
    let normals = [
        DVec3::new(1.0, 0.2, -0.5),
        DVec3::new(0.1, 1.0, 0.4),
        DVec3::new(-0.8, 0.3, 1.0),
        DVec3::new(0.5, -1.0, 0.2),
    ];
    let cone: Vec<DVec4> = normals
        .iter()
        .map(|&n| Plane::from_point_normal(vertex, n).unwrap().homogeneous())
        .collect();
    let cone = DualBezier::new(cone).unwrap();
    let v = Point::from_cartesian(vertex).unwrap();
    let d = DVec3::new(0.3, -0.4, 1.0);
    // Normals orthogonal to d: the planes contain the direction d.
    let cylinder: Vec<DVec4> = normals
        .iter()
        .enumerate()
        .map(|(i, &n)| (n - n.dot(d) / d.length_squared() * d).extend(i as f64 - 1.5))
        .collect();
    let cylinder = DualBezier::new(cylinder).unwrap();
    let direction = Point::at_infinity(d).unwrap();
    for step in 0..=10 {
        let t = step as f64 / 10.0;
        let r = cone.regression_point(t).unwrap();
        assert!(r.coincides_within(v, 1e-12), "t = {t}: {r:?}");
        assert!(cone.generator(t).unwrap().contains(v));
        let r = cylinder.regression_point(t).unwrap();
        assert!(r.coincides_within(direction, 1e-12), "t = {t}: {r:?}");
        assert!(r.is_at_infinity());
        assert!(cylinder.generator(t).unwrap().contains(direction));
    }
}

/// The exact cylinder written with degree 3 (four control planes, all
/// parallel to z), with the z-component of one control plane's normal
/// changed by δ relative to its length.
fn perturbed_cylinder(r: f64, delta: f64) -> DualBezier {
    let e = cylinder(r).elevated().unwrap();
    let mut v = e.control_vectors().to_vec();
    v[1].z += delta * v[1].truncate().length();
    DualBezier::new(v).unwrap()
}

/// The classification measures σ₄/σ₁ relative to the model's size about
/// the model's own centre (`Classification` docs), so moving a model (a
/// rigid motion) must not change its kind or, while the model stays within
/// its coordinates' resolution, its ratios. Regression test: the normalizing
/// length used to be the largest distance of a control plane from the
/// origin, so the twisted cubic's osculating planes translated by
/// (10⁹, 5·10⁸, 0) classified as a cone (σ₄/σ₁ = 5e-11; at the origin 0.13;
/// already 5e-5 after a translation by 10³), and the exact cylinder of
/// radius 2 translated by (10¹⁰, 5·10⁹, 0) as a pencil.
#[test]
fn classification_is_invariant_under_translations() {
    let shift = |d: f64| Projectivity::translation(DVec3::new(d, 0.5 * d, 0.0)).unwrap();
    let cubic = osculating_planes();
    let at_origin = cubic.classify().ratios[2];
    let near = cubic.transformed(&shift(1e3)).unwrap().classify();
    assert!(
        (near.ratios[2] / at_origin - 1.0).abs() <= 0.5,
        "σ₄/σ₁ = {:e} after a translation by 10³, {at_origin:e} at the origin",
        near.ratios[2]
    );
    assert_eq!(
        cubic.transformed(&shift(1e9)).unwrap().classify().kind,
        DevelopableKind::Tangent
    );
    let cylinder = cylinder(2.0).elevated().unwrap();
    let far = cylinder.transformed(&shift(1e10)).unwrap().classify();
    assert!(
        matches!(far.kind, DevelopableKind::Cylinder(_)),
        "{:?}",
        far
    );
}

#[test]
fn perturbed_cylinder_converts_accurately_and_is_classified_honestly() {
    let (r, delta) = (2.0, 1e-9);
    let exact = perturbed_cylinder(r, 0.0);
    assert!(matches!(
        exact.classify().kind,
        DevelopableKind::Cylinder(_)
    ));
    assert_eq!(exact.classify().ratios[2], 0.0); // the z column is exactly zero
    let u = perturbed_cylinder(r, delta);
    let c = u.classify();
    // Four planes no longer through one point: σ₄/σ₁ is of the size of
    // the perturbation (scale-free), above the default tolerance 1e-10 —
    // an honest "tangent surface" — while σ₃/σ₁ stays of order one.
    assert_eq!(c.kind, DevelopableKind::Tangent, "{:?}", c.ratios);
    assert!(
        c.ratios[2] > 0.01 * delta && c.ratios[2] < 10.0 * delta,
        "σ₄/σ₁ = {:e} for δ = {delta:e}",
        c.ratios[2]
    );
    assert!(c.ratios[1] > 0.01, "{:?}", c.ratios);
    // With a tolerance above the perturbation the four planes count as
    // passing through one point: the cylinder's direction at infinity, or
    // (as the library decides "at infinity" with its own fixed 1e-12, not
    // the caller's tolerance) a vertex ~1/δ away along the axis.
    match u.classify_within(1e-7).kind {
        DevelopableKind::Cylinder(d) => assert!(d.cross(DVec3::Z).length() <= 1e-8, "{d}"),
        DevelopableKind::Cone(v) => {
            let v = v.to_cartesian().unwrap();
            assert!(v.length() > 1e6 * r, "vertex {v} not far away");
            assert!(
                v.normalize().cross(DVec3::Z).length() <= 1e-6,
                "vertex {v} off the axis"
            );
        }
        k => panic!("{k:?}"),
    }
    // The conversion does not go through the line of regression (which is
    // ~1/δ away): the surface stays within ~δ-sized distances of the
    // cylinder and exactly in its tangent planes.
    let s = u
        .to_tensor_product(Plane::XY, pl(0.0, 0.0, 1.0, -3.0))
        .unwrap();
    for t in grid(12) {
        let tangent = u.eval_homogeneous(t).unwrap();
        for v in grid(6) {
            let x = s.eval_homogeneous(t, v).unwrap();
            let p = cart(x);
            assert!(
                (p.truncate().length() - r).abs() <= 1e-8,
                "S({t}, {v}) = {p}"
            );
            assert!(incidence(tangent, x) <= 1e-12, "S({t}, {v}) off U(t)");
        }
    }
    assert!(s.developability_defect().unwrap() <= 1e-12);
}

#[test]
fn perturbed_dual_quadratic_cylinder_is_a_far_cone() {
    // Three planes always meet in a point: the perturbed dual quadratic is
    // a cone whose vertex lies ~1/δ away. Vertex of (cos θ, −sin θ, 0, −R),
    // (1, 0, δ, −R cos θ), (cos θ, sin θ, 0, −R): y = 0, x = R/cos θ,
    // z = −R sin²θ/(δ cos θ).
    let (r, delta) = (2.0, 1e-9);
    let (c, s) = (THETA.cos(), THETA.sin());
    let u = DualBezier::new(vec![
        DVec4::new(c, -s, 0.0, -r),
        DVec4::new(1.0, 0.0, delta, -r * c),
        DVec4::new(c, s, 0.0, -r),
    ])
    .unwrap();
    let expected = DVec3::new(r / c, 0.0, -r * s * s / (delta * c));
    match u.classify().kind {
        DevelopableKind::Cone(v) => {
            let v = v.to_cartesian().unwrap();
            // The vertex from a null vector with weight ~δ: relative error ~ε/δ.
            assert!(
                (v - expected).length() <= 1e-5 * expected.length(),
                "{v} vs {expected}"
            );
        }
        k => panic!("expected a far cone, got {k:?}"),
    }
    let v = u.regression_point(0.5).unwrap().to_cartesian().unwrap();
    assert!((v - expected).length() <= 1e-5 * expected.length());
}
