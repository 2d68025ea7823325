//! Analytic fixtures of developables in dual form and every error path of
//! the developable API (`MATH.md` §3–5, Pottmann & Farin 1995 §4–5):
//!
//! * the tangent surface of the twisted cubic (t, t², t³) — its osculating
//!   planes as a dual cubic: classification, line of regression,
//!   generators, the converted surface between x = −1 and x = 2;
//! * a right circular cone and a cylinder as dual quadratics: kind, vertex
//!   and direction, exactness of the converted surface (points, K = 0,
//!   mean curvature), tessellation; a cylinder perturbed by 1e-9;
//! * G¹ joins (`g1_continuation`), G² by splitting, `geometric_continuity`;
//! * the two-view helper with intersecting and parallel reference planes;
//! * default frame planes (`Sum`, `Signs`, `Convex`) and the convexity
//!   criterion;
//! * the errors: degree, coincident reference planes, a reference plane
//!   through a generator (one or both), a patch through infinity, a
//!   generator jump and `split_at_generator_jumps`, bad ratios, frames off
//!   their legs, default frames at infinity, bad two-view input.
//!
//! Tolerances are stated with their reason; the closed forms are exact, so
//! most comparisons are at rounding level (≈ 1e-14 relative).

mod common_dev;

use std::f64::consts::FRAC_PI_3;

use common_dev::{dependence, incidence, line_point_incidence, plane};
use developable::{
    Continuity, DevelopableKind, DualBSpline, DualBezier, Element, Error, FrameChoice, KnotVector,
    Line, MAX_DEGREE, Plane, PlaneCurve, Point, PointCurve, Projectivity, RationalCurve,
    RationalSurface, default_frame_planes, geometric_continuity, projective_distance,
    two_view_traces,
};
use glam::{DVec3, DVec4};

/// A plane from its equation ax + by + cz + d = 0.
fn pl(a: f64, b: f64, c: f64, d: f64) -> Plane {
    Plane::from_equation(a, b, c, d).unwrap()
}

/// A finite point.
fn pt(x: f64, y: f64, z: f64) -> Point {
    Point::from_cartesian(DVec3::new(x, y, z)).unwrap()
}

/// The Cartesian point of a homogeneous vector known to be finite.
fn cart(x: DVec4) -> DVec3 {
    x.truncate() / x.w
}

/// Parameters 0, 1/n, …, 1.
fn grid(n: usize) -> impl Iterator<Item = f64> {
    (0..=n).map(move |k| k as f64 / n as f64)
}

// ---------------------------------------------------------------------------
// The tangent surface of the twisted cubic
// ---------------------------------------------------------------------------

/// c(t) = (t, t², t³) and its first two derivatives.
fn cubic(t: f64) -> [DVec3; 3] {
    [
        DVec3::new(t, t * t, t * t * t),
        DVec3::new(1.0, 2.0 * t, 3.0 * t * t),
        DVec3::new(0.0, 2.0, 6.0 * t),
    ]
}

/// The osculating planes of the twisted cubic as a dual cubic: Bernstein
/// control planes (0,0,−1,0), (0,1,−1,0), (−1,2,−1,0), (−3,3,−1,1), i.e.
/// U(t) = (−3t², 3t, −1, t³).
fn osculating_planes() -> DualBezier {
    DualBezier::try_new(vec![
        DVec4::new(0.0, 0.0, -1.0, 0.0),
        DVec4::new(0.0, 1.0, -1.0, 0.0),
        DVec4::new(-1.0, 2.0, -1.0, 0.0),
        DVec4::new(-3.0, 3.0, -1.0, 1.0),
    ])
    .unwrap()
}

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
    let s = u.to_tensor_product(alpha, beta).unwrap();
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
    let (lines, frames) = u.section_lines(gamma).unwrap();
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

// ---------------------------------------------------------------------------
// Cone and cylinder
// ---------------------------------------------------------------------------

/// Half the opening angle of the arcs of the cone and cylinder fixtures.
const THETA: f64 = FRAC_PI_3;

/// The generator direction of the cone x² + y² = z² at angle φ.
fn cone_generator(phi: f64) -> DVec3 {
    DVec3::new(phi.cos(), phi.sin(), 1.0)
}

/// The right circular cone x² + y² = z² over the angles [−θ, θ] as a dual
/// quadratic. Control planes: the tangent planes along the generators at
/// ±θ, (cos θ, ∓sin θ, −1, 0), and in the middle their polar plane (the
/// plane through both contact generators, x = z·cos θ) — the dual of the
/// control point where the end tangents of a conic arc meet. Frame
/// planes: the planes through the contact generator of an end and the
/// middle generator (φ = 0), dual to the frame points of a circular arc
/// (where the middle tangent meets the legs). Three tangent planes at
/// three angles could not serve as control planes: the middle control
/// plane of a dual quadratic is not tangent to it.
fn cone() -> DualBezier {
    let (c, s) = (THETA.cos(), THETA.sin());
    let planes = [
        pl(c, -s, -1.0, 0.0),
        pl(1.0, 0.0, -c, 0.0),
        pl(c, s, -1.0, 0.0),
    ];
    let frame = |a: f64, b: f64| {
        let n = cone_generator(a).cross(cone_generator(b));
        pl(n.x, n.y, n.z, 0.0)
    };
    DualBezier::from_frames(&planes, &[frame(-THETA, 0.0), frame(0.0, THETA)]).unwrap()
}

/// The cylinder x² + y² = R² over the angles [−θ, θ] as a dual quadratic:
/// tangent planes at ±θ, the polar plane x = R·cos θ in the middle, all
/// with unit normals, and the bisector frames V̂ᵢ + V̂ᵢ₊₁ — which are the
/// exact frames here: V̂₀ + V̂₁ ∝ (cos θ/2, −sin θ/2, 0, −R cos θ/2) is the
/// plane through the contact lines at −θ and 0, the dual of a circular
/// arc's frame point (unit normals are the circle's weights).
fn cylinder(r: f64) -> DualBezier {
    let (c, s) = (THETA.cos(), THETA.sin());
    let planes = [
        pl(c, -s, 0.0, -r),
        pl(1.0, 0.0, 0.0, -r * c),
        pl(c, s, 0.0, -r),
    ];
    DualBezier::with_default_frames(&planes, &FrameChoice::Sum).unwrap()
}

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

#[test]
fn cylinder_tessellation_and_grid() {
    let r = 2.0;
    let s = cylinder(r)
        .to_tensor_product(Plane::XY, pl(0.0, 0.0, 1.0, -3.0))
        .unwrap();
    let mesh = s.tessellate(10, 2).unwrap();
    assert_eq!((mesh.vertices.len(), mesh.triangles.len()), (33, 40));
    for (p, n) in mesh.vertices.iter().zip(&mesh.normals) {
        assert!((p.truncate().length() - r).abs() <= 1e-14 * r);
        assert!(n.cross(p.with_z(0.0) / r).length() <= 1e-13);
    }
    let ts = [0.0, 0.2, 0.5, 0.9, 1.0];
    let us = [0.0, 0.5, 1.0];
    let mut a = [DVec4::ZERO; 15];
    let mut b = [DVec4::ZERO; 15];
    s.grid_into(&ts, &us, &mut a).unwrap();
    s.grid_pointwise_into(&ts, &us, &mut b).unwrap();
    assert_eq!(a, b);
    for (k, x) in a.iter().enumerate() {
        assert_eq!(*x, s.eval_homogeneous(ts[k / 3], us[k % 3]).unwrap());
    }
}

/// The exact cylinder written with degree 3 (four control planes, all
/// parallel to z), with the z-component of one control plane's normal
/// changed by δ relative to its length.
fn perturbed_cylinder(r: f64, delta: f64) -> DualBezier {
    let e = cylinder(r).elevated().unwrap();
    let mut v = e.control_vectors().to_vec();
    v[1].z += delta * v[1].truncate().length();
    DualBezier::try_new(v).unwrap()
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
    let u = DualBezier::try_new(vec![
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

// ---------------------------------------------------------------------------
// Continuity
// ---------------------------------------------------------------------------

fn general_cubic() -> DualBezier {
    DualBezier::try_new(vec![
        DVec4::new(1.0, 0.0, 0.2, -1.0),
        DVec4::new(0.3, 1.0, 0.0, -1.0),
        DVec4::new(-1.0, 0.1, 0.4, -1.0),
        DVec4::new(-0.3, -1.0, 0.5, -1.2),
    ])
    .unwrap()
}

#[test]
fn g1_continuation_joins_along_the_last_generator() {
    let u = general_cubic();
    let v = u.control_vectors();
    for ratio in [0.5, 1.0, 3.0] {
        let [c0, c1] = u.g1_continuation(ratio).unwrap();
        // C₀ is the last plane; C₁ lies in the pencil of the last two.
        assert!(c0.coincides(plane(v[3])));
        assert!(dependence(v[2], v[3], c1.homogeneous()) <= 1e-15);
        let w = DualBezier::try_new(vec![
            c0.homogeneous(),
            c1.homogeneous(),
            DVec4::new(0.2, -0.4, 1.0, -0.8),
        ])
        .unwrap();
        assert!(
            w.generator(0.0)
                .unwrap()
                .coincides(u.generator(1.0).unwrap())
        );
        assert!(w.eval(0.0).unwrap().coincides(u.eval(1.0).unwrap()));
        assert_eq!(
            geometric_continuity(&u, &w),
            Continuity::G1,
            "ratio {ratio}"
        );
        // The converted patches share the generator and the tangent plane along it.
        let (alpha, beta) = (pl(0.0, 0.0, 1.0, 0.5), pl(0.0, 0.0, 1.0, -1.0));
        let (s, q) = (
            u.to_tensor_product(alpha, beta).unwrap(),
            w.to_tensor_product(alpha, beta).unwrap(),
        );
        for e in [0.0, 1.0] {
            let (a, b) = (s.point(1.0, e).unwrap(), q.point(0.0, e).unwrap());
            assert!((a - b).length() <= 1e-13, "corner u = {e}: {a} vs {b}");
        }
        let (n, m) = (s.normal(1.0, 0.5).unwrap(), q.normal(0.0, 0.5).unwrap());
        assert!(n.cross(m).length() <= 1e-12);
    }
    // C¹: ρ = m/m′ (equal degrees: 1) gives equal first derivatives.
    let [c0, c1] = u.g1_continuation(1.0).unwrap();
    let w =
        DualBezier::try_new(vec![c0.homogeneous(), c1.homogeneous(), DVec4::Z, DVec4::X]).unwrap();
    let (a, b) = (u.derivative(1.0, 1).unwrap(), w.derivative(0.0, 1).unwrap());
    assert!((a - b).length() <= 1e-14, "{a} vs {b}");
}

#[test]
fn g1_continuation_of_an_unclamped_dual_bspline() {
    // The continuation starts from the penultimate de Boor planes at the
    // end of the domain, not from the last control planes.
    let kv = KnotVector::try_new(vec![0., 1., 2., 3., 4., 5., 6., 7.], 3).unwrap();
    let u = DualBSpline::try_new(
        kv,
        vec![
            DVec4::new(1.0, 0.0, 0.2, -1.0),
            DVec4::new(0.3, 1.0, 0.0, -1.0),
            DVec4::new(-1.0, 0.1, 0.4, -1.0),
            DVec4::new(-0.3, -1.0, 0.5, -1.2),
        ],
    )
    .unwrap();
    let (_, end) = u.domain();
    let [c0, c1] = u.g1_continuation(1.5).unwrap();
    assert!(c0.coincides(u.eval(end).unwrap()));
    let w = DualBezier::try_new(vec![
        c0.homogeneous(),
        c1.homogeneous(),
        DVec4::new(0.2, -0.4, 1.0, -0.8),
    ])
    .unwrap();
    assert!(
        w.generator(0.0)
            .unwrap()
            .coincides(u.generator(end).unwrap())
    );
    assert_eq!(geometric_continuity(&u, &w), Continuity::G1);
}

#[test]
fn contact_orders() {
    let u = general_cubic();
    let (a, b) = u.split(0.4).unwrap();
    assert_eq!(geometric_continuity(&a, &b), Continuity::G2);
    // The same for a dual B-spline split at an interior point.
    let spline = DualBSpline::try_new(
        KnotVector::clamped_uniform(3, 6).unwrap(),
        vec![
            DVec4::new(1.0, 0.0, 0.2, -1.0),
            DVec4::new(0.3, 1.0, 0.0, -1.0),
            DVec4::new(-1.0, 0.1, 0.4, -1.0),
            DVec4::new(-0.3, -1.0, 0.5, -1.2),
            DVec4::new(0.5, -0.8, 0.3, -1.0),
            DVec4::new(0.9, 0.2, 0.1, -1.1),
        ],
    )
    .unwrap();
    let (l, r) = spline.split(0.6).unwrap();
    assert_eq!(geometric_continuity(&l, &r), Continuity::G2);
    // The same join with the second curve's degree elevated (other control
    // planes, the same curve) is still G² …
    assert_eq!(
        geometric_continuity(&a, &b.elevated().unwrap()),
        Continuity::G2
    );
    // … and with a rational reparameterization (Bᵢ ↦ ρⁱ·Bᵢ: the same planes
    // at other parameters, U(s) ∝ U(t) for s/(1 − s) = t/(ρ(1 − t))):
    // contact is geometric.
    let rho: Vec<DVec4> = b
        .control_vectors()
        .iter()
        .enumerate()
        .map(|(i, v)| 2f64.powi(i as i32) * *v)
        .collect();
    let moved = DualBezier::try_new(rho).unwrap();
    assert!(
        moved
            .eval(1.0 / 3.0)
            .unwrap()
            .coincides(b.eval(0.5).unwrap())
    );
    assert_eq!(geometric_continuity(&a, &moved), Continuity::G2);
    // … and with all plane vectors negated (the same planes).
    let negated: Vec<DVec4> = b.control_vectors().iter().map(|v| -*v).collect();
    assert_eq!(
        geometric_continuity(&a, &DualBezier::try_new(negated).unwrap()),
        Continuity::G2
    );
    // G¹ but not G²: the right piece with its third plane moved by 1e-6
    // (the curvature of the joint changes by about that much).
    let mut v = b.control_vectors().to_vec();
    let bump = 1e-6 * v[2].length() * DVec4::new(0.3, -0.5, 0.8, 0.1);
    v[2] += bump;
    let near = DualBezier::try_new(v).unwrap();
    assert_eq!(geometric_continuity(&a, &near), Continuity::G1);
    // G⁰: the same tangent plane, another generator.
    let w = DualBezier::try_new(vec![
        u.control_vectors()[3],
        DVec4::new(0.0, 0.0, 1.0, -2.0),
        DVec4::new(1.0, 1.0, 0.0, -3.0),
    ])
    .unwrap();
    assert_eq!(geometric_continuity(&u, &w), Continuity::G0);
    // No common plane.
    assert_eq!(geometric_continuity(&b, &a), Continuity::None);
    assert!(Continuity::None < Continuity::G0 && Continuity::G1 < Continuity::G2);
}

#[test]
fn g1_continuation_rejects_bad_ratios() {
    let u = general_cubic();
    for ratio in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert!(
            matches!(u.g1_continuation(ratio), Err(Error::InvalidArgument { .. })),
            "ratio {ratio}"
        );
    }
}

// ---------------------------------------------------------------------------
// The two-view helper
// ---------------------------------------------------------------------------

#[test]
fn two_view_traces_with_intersecting_planes() {
    let alpha = Plane::XY; // z = 0
    let beta = pl(1.0, 0.0, 1.0, -2.0); // x + z = 2
    let (ga, gb) = (pt(1.0, 1.0, 0.0), pt(0.5, 2.0, 1.5));
    for further in [pt(3.0, -1.0, 0.0), pt(-1.0, 0.5, 3.0)] {
        let (u, ta, tb) = two_view_traces(alpha, beta, ga, gb, further).unwrap();
        for p in [ga, gb, further] {
            assert!(u.contains(p));
        }
        assert!(ta.lies_in(u) && ta.lies_in(alpha) && ta.contains(ga));
        assert!(tb.lies_in(u) && tb.lies_in(beta) && tb.contains(gb));
        assert!(if alpha.contains(further) {
            ta.contains(further)
        } else {
            tb.contains(further)
        });
        // The traces meet on α ∩ β (they are coplanar in U).
        let x = ta.meet(beta).unwrap();
        assert!(tb.contains(x) && alpha.contains(x) && beta.contains(x));
    }
    // U ∩ α ∩ β at infinity (U: x = z is parallel to α ∩ β, the line
    // x = 2, z = 0): the traces are still exact, without forming that point.
    let (u, ta, tb) = two_view_traces(
        alpha,
        beta,
        pt(0.0, 0.0, 0.0),
        pt(1.0, 0.0, 1.0),
        pt(0.0, 1.0, 0.0),
    )
    .unwrap();
    assert!(ta.lies_in(u) && tb.lies_in(u));
    let x = ta.meet(beta).unwrap();
    assert!(tb.contains(x));
}

#[test]
fn two_view_traces_with_parallel_planes() {
    let alpha = Plane::XY;
    let beta = pl(0.0, 0.0, 2.0, -2.0); // z = 1
    let (ga, gb) = (pt(0.0, 0.0, 0.0), pt(1.0, 2.0, 1.0));
    let (u, ta, tb) = two_view_traces(alpha, beta, ga, gb, pt(1.0, -1.0, 0.0)).unwrap();
    assert!(ta.lies_in(u) && ta.lies_in(alpha) && tb.lies_in(u) && tb.lies_in(beta));
    assert!(ta.contains(pt(1.0, -1.0, 0.0)) && tb.contains(gb));
    let (da, db) = (ta.direction().normalize(), tb.direction().normalize());
    assert!(
        da.cross(db).length() <= 1e-15,
        "traces not parallel: {da} {db}"
    );
    // The common point of α, β and U is at infinity, on both traces.
    let x = ta.meet(beta);
    assert!(x.is_none() || x.unwrap().is_at_infinity());
}

#[test]
fn two_view_traces_errors() {
    let alpha = Plane::XY;
    let beta = pl(0.0, 0.0, 1.0, -1.0);
    let (ga, gb, p) = (pt(0.0, 0.0, 0.0), pt(1.0, 0.0, 1.0), pt(0.0, 1.0, 0.0));
    assert_eq!(
        two_view_traces(alpha, alpha, ga, gb, p),
        Err(Error::CoincidentReferencePlanes)
    );
    assert!(matches!(
        two_view_traces(alpha, beta, pt(0.0, 0.0, 0.5), gb, p),
        Err(Error::DegenerateElement { index: 0, .. })
    ));
    assert!(matches!(
        two_view_traces(alpha, beta, ga, pt(1.0, 0.0, 0.0), p),
        Err(Error::DegenerateElement { index: 1, .. })
    ));
    assert!(matches!(
        two_view_traces(alpha, beta, ga, gb, pt(0.0, 1.0, 0.5)),
        Err(Error::DegenerateElement { index: 2, .. })
    ));
    // The further point on g (G^α itself: in α and on g).
    assert!(matches!(
        two_view_traces(alpha, beta, ga, gb, ga),
        Err(Error::DegenerateElement { index: 2, .. })
    ));
    // G^α = G^β: a point of α ∩ β given twice.
    let gamma = pl(1.0, 0.0, 0.0, 0.0); // x = 0, meets α in the y-axis
    let q = pt(0.0, 3.0, 0.0);
    assert_eq!(
        two_view_traces(alpha, gamma, q, q, pt(1.0, 1.0, 0.0)),
        Err(Error::CoincidentElements { index: 0 })
    );
    // U = α: g in α (both points on α ∩ γ) and the further point in α.
    assert!(matches!(
        two_view_traces(
            alpha,
            gamma,
            pt(0.0, 1.0, 0.0),
            pt(0.0, -2.0, 0.0),
            pt(1.0, 1.0, 0.0)
        ),
        Err(Error::DegenerateElement { index: 0, .. })
    ));
}

// ---------------------------------------------------------------------------
// Default frames and the convexity criterion
// ---------------------------------------------------------------------------

/// Tangent planes of the unit cylinder at the angles 0, 0.5, 1, 1.5, given
/// with mixed orientations and scales.
fn prism_planes() -> Vec<Plane> {
    [0.0f64, 0.5, 1.0, 1.5]
        .iter()
        .zip([1.0, -2.0, 0.5, -1.0])
        .map(|(&a, k)| pl(k * a.cos(), k * a.sin(), 0.0, -k))
        .collect()
}

#[test]
fn default_frames_are_bisectors() {
    let planes = prism_planes();
    let unit: Vec<DVec4> = planes
        .iter()
        .map(|p| p.unit().unwrap().homogeneous())
        .collect();
    let sum = default_frame_planes(&planes, &FrameChoice::Sum).unwrap();
    let signs =
        default_frame_planes(&planes, &FrameChoice::Signs(vec![true, false, true])).unwrap();
    for i in 0..3 {
        let line = Line::from_planes(planes[i], planes[i + 1]).unwrap();
        assert!(sum[i].coincides(plane(unit[i] + unit[i + 1])));
        for f in [sum[i], signs[i]] {
            // In the pencil of the leg, at equal angles to both planes.
            assert!(line.lies_in(f));
            let n = f.normal().normalize();
            let (a, b) = (unit[i].truncate(), unit[i + 1].truncate());
            assert!((n.dot(a).abs() - n.dot(b).abs()).abs() <= 1e-15);
        }
    }
    // Signs: `false` picks the other bisector, perpendicular to the first.
    assert!(signs[0].coincides(sum[0]) && signs[2].coincides(sum[2]));
    assert!(signs[1].coincides(plane(unit[1] - unit[2])));
    assert!(signs[1].normal().dot(sum[1].normal()).abs() <= 1e-15);
    // The curves built with default frames carry exactly these frames.
    let u = DualBezier::with_default_frames(&planes, &FrameChoice::Signs(vec![true, false, true]))
        .unwrap();
    for (i, f) in signs.iter().enumerate() {
        assert!(u.frame(i).unwrap().coincides(*f));
    }
}

#[test]
fn convex_frames_support_the_polyhedron() {
    let planes = prism_planes();
    let inside = Point::ORIGIN;
    let convex = default_frame_planes(&planes, &FrameChoice::Convex { inside }).unwrap();
    // The inside point as a vector of negative weight is the same point.
    let negative = Point::try_from_homogeneous(-DVec4::W).unwrap();
    let again = default_frame_planes(&planes, &FrameChoice::Convex { inside: negative }).unwrap();
    for (f, g) in convex.iter().zip(&again) {
        assert!(f.coincides(*g));
    }
    let (c, s) = (0.25f64.cos(), 0.25f64.sin());
    // The exterior bisector at the vertex between the angles 0 and 0.5 is the
    // plane through that vertex with the radial normal at 0.25.
    assert!(convex[0].coincides(pl(c, s, 0.0, -1.0 / c)));
    for (i, f) in convex.iter().enumerate() {
        // A support plane keeps the inside point strictly on one side ...
        assert!(f.signed_distance(inside).unwrap().abs() > 0.5, "frame {i}");
        // ... the other bisector is the radial plane through the axis.
        let mut choice = vec![true; 3];
        choice[i] = false;
        let sum = default_frame_planes(&planes, &FrameChoice::Sum).unwrap();
        let other = if sum[i].coincides(*f) {
            default_frame_planes(&planes, &FrameChoice::Signs(choice)).unwrap()[i]
        } else {
            sum[i]
        };
        assert!(other.contains(inside), "frame {i}");
    }
    // On a dual B-spline too.
    let spline = DualBSpline::with_default_frames(
        KnotVector::clamped_uniform(2, 4).unwrap(),
        &planes,
        &FrameChoice::Convex { inside },
    )
    .unwrap();
    for (i, f) in convex.iter().enumerate() {
        assert!(spline.frame(i).unwrap().coincides(*f));
    }
}

#[test]
fn convexity_criterion() {
    let planes = prism_planes();
    let inside = Point::ORIGIN;
    let (alpha, beta) = (Plane::XY, pl(0.0, 0.0, 1.0, -1.0));
    let convex = DualBezier::with_default_frames(&planes, &FrameChoice::Convex { inside }).unwrap();
    assert!(convex.satisfies_convexity_criterion(alpha, beta));
    // Convex: through a point of the slab at most two tangent planes (the
    // variation-diminishing corollary of §4), none through the inside point.
    assert_eq!(convex.sign_changes(inside), 0);
    assert_eq!(convex.roots(inside).unwrap().len(), 0);
    for k in 0..40 {
        let a = k as f64 * 0.157;
        let p = pt(1.5 * a.cos(), 1.5 * a.sin(), 0.5);
        assert!(convex.roots(p).unwrap().len() <= 2, "point {k}");
    }
    // The same planes with the other bisector on one leg: not convex.
    let sum = default_frame_planes(&planes, &FrameChoice::Sum).unwrap();
    let convex_frames = default_frame_planes(&planes, &FrameChoice::Convex { inside }).unwrap();
    for leg in 0..3 {
        let mut frames = convex_frames.clone();
        frames[leg] = if sum[leg].coincides(frames[leg]) {
            let mut choice = vec![true; 3];
            choice[leg] = false;
            default_frame_planes(&planes, &FrameChoice::Signs(choice)).unwrap()[leg]
        } else {
            sum[leg]
        };
        let other = DualBezier::from_frames(&planes, &frames).unwrap();
        assert!(
            !other.satisfies_convexity_criterion(alpha, beta),
            "leg {leg}"
        );
    }
    // A cone x² + y² = (z − ½)² through four tangent planes, with the
    // convex frames: convex between z = 1 and z = 2, not across its vertex
    // (there the edges Dᵢ ∩ Dᵢ₊₁ end at the vertex, not at α).
    let tent: Vec<Plane> = [0.0f64, 0.5, 1.0, 1.5]
        .iter()
        .map(|&a| pl(a.cos(), a.sin(), -1.0, 0.5))
        .collect();
    let cone = DualBezier::with_default_frames(
        &tent,
        &FrameChoice::Convex {
            inside: pt(0.0, 0.0, 1.5),
        },
    )
    .unwrap();
    assert!(cone.satisfies_convexity_criterion(pl(0.0, 0.0, 1.0, -1.0), pl(0.0, 0.0, 1.0, -2.0)));
    assert!(!cone.satisfies_convexity_criterion(Plane::XY, pl(0.0, 0.0, 1.0, -1.0)));
    // The criterion does not depend on the orientation or order of α and
    // β, nor on a similarity of the whole figure.
    let flipped = plane(-beta.homogeneous());
    assert!(convex.satisfies_convexity_criterion(flipped, alpha));
    let map = Projectivity::rotation(DVec3::new(1.0, 2.0, -0.5), 0.7)
        .unwrap()
        .then(&Projectivity::translation(DVec3::new(3.0, -1.0, 2.0)).unwrap())
        .then(&Projectivity::scale(DVec3::splat(2.5)).unwrap());
    let moved = convex.transformed(&map).unwrap();
    assert!(moved.satisfies_convexity_criterion(map.apply_plane(alpha), map.apply_plane(beta)));
    // A dual B-spline with the convex frames.
    let spline = DualBSpline::with_default_frames(
        KnotVector::clamped_uniform(2, 4).unwrap(),
        &planes,
        &FrameChoice::Convex { inside },
    )
    .unwrap();
    assert!(spline.satisfies_convexity_criterion(alpha, beta));
}

// ---------------------------------------------------------------------------
// Error paths
// ---------------------------------------------------------------------------

#[test]
fn degree_limits() {
    let line = DualBezier::try_new(vec![DVec4::X, DVec4::new(0.0, 1.0, 0.0, -1.0)]).unwrap();
    let (alpha, beta) = (Plane::XY, pl(0.0, 0.0, 1.0, -1.0));
    let expected = Error::Degree {
        min: 2,
        max: MAX_DEGREE / 2 + 1,
        found: 1,
    };
    assert_eq!(line.to_tensor_product(alpha, beta), Err(expected.clone()));
    assert_eq!(
        line.to_tensor_product_with_ratio(alpha, beta, 2.0),
        Err(expected.clone())
    );
    assert_eq!(line.section(alpha), Err(expected.clone()));
    let spline = DualBSpline::try_new(
        KnotVector::clamped_uniform(1, 3).unwrap(),
        vec![
            DVec4::X,
            DVec4::new(0.0, 1.0, 0.0, -1.0),
            DVec4::new(1.0, 1.0, 0.0, -3.0),
        ],
    )
    .unwrap();
    assert_eq!(spline.to_tensor_product(alpha, beta), Err(expected.clone()));
    assert_eq!(spline.section(alpha), Err(expected));
    // The other end: the net of degree 2m − 2 and the regression curve of
    // degree 3m − 6 must fit MAX_DEGREE.
    let high = |m: usize| {
        DualBezier::try_new(
            (0..=m)
                .map(|i| {
                    let a = i as f64 / m as f64;
                    DVec4::new(a.cos(), a.sin(), a * a, -1.0 - a)
                })
                .collect(),
        )
        .unwrap()
    };
    let m = MAX_DEGREE / 2 + 2;
    assert_eq!(
        high(m).to_tensor_product(alpha, beta),
        Err(Error::Degree {
            min: 2,
            max: MAX_DEGREE / 2 + 1,
            found: m
        })
    );
    let m = MAX_DEGREE / 3 + 3;
    assert_eq!(
        high(m).line_of_regression(),
        Err(Error::Degree {
            min: 3,
            max: MAX_DEGREE / 3 + 2,
            found: m
        })
    );
    assert_eq!(
        high(MAX_DEGREE / 3 + 2)
            .line_of_regression()
            .unwrap()
            .degree(),
        3 * (MAX_DEGREE / 3 + 2) - 6
    );
    // The line of regression needs m ≥ 3, and a pencil has no point of regression.
    assert!(matches!(
        line.regression_point(0.5),
        Err(Error::Degree {
            min: 2,
            found: 1,
            ..
        })
    ));
    assert!(matches!(
        spline.line_of_regression(),
        Err(Error::Degree {
            min: 3,
            found: 1,
            ..
        })
    ));
    // Three planes of one pencil (through the z-axis): no point of
    // regression, and the classification says so.
    let pencil =
        DualBezier::try_new(vec![DVec4::X, DVec4::Y, DVec4::new(1.0, 1.0, 0.0, 0.0)]).unwrap();
    assert_eq!(
        pencil.regression_point(0.5),
        Err(Error::Degenerate {
            what: "point of regression",
            t: 0.5
        })
    );
    match pencil.classify().kind {
        DevelopableKind::Pencil(l) => assert!(l.lies_in(Plane::YZ) && l.lies_in(Plane::ZX)),
        k => panic!("{k:?}"),
    }
}

#[test]
fn coincident_reference_planes() {
    let u = general_cubic();
    let alpha = pl(0.0, 0.0, 1.0, -0.5);
    for beta in [alpha, pl(0.0, 0.0, -2.0, 1.0)] {
        assert_eq!(
            u.to_tensor_product(alpha, beta),
            Err(Error::CoincidentReferencePlanes)
        );
        let s = DualBSpline::from_bezier(&u);
        assert_eq!(
            s.to_tensor_product(alpha, beta),
            Err(Error::CoincidentReferencePlanes)
        );
    }
}

/// The plane through the generator of `u` at t and a point off it.
fn plane_through_generator<C: PlaneCurve>(u: &C, t: f64, off: Point) -> Plane {
    let g = u.generator(t).unwrap();
    assert!(!g.contains(off));
    g.join(off).unwrap()
}

/// The point c(1/2) + k of the twisted cubic's tangent surface context.
fn off_point(k: DVec3) -> Point {
    let c = cubic(0.5)[0] + k;
    pt(c.x, c.y, c.z)
}

#[test]
fn reference_plane_containing_a_generator() {
    let u = osculating_planes();
    // Through the generator at 1/2 and c(1/2) + (0.3, 0.3, −0.2): the plane
    // x − y = 1/4, whose normal (1, −1, 0) is orthogonal to c′(t) only at
    // t = 1/2, so that is the only parameter where it meets a generator
    // at infinity or contains one.
    let alpha = plane_through_generator(&u, 0.5, off_point(DVec3::new(0.3, 0.3, -0.2)));
    assert!(alpha.coincides(pl(1.0, -1.0, 0.0, -0.25)));
    let beta = pl(1.0, 0.0, 0.0, -2.0);
    // Root of the weight, refined to a few ulps.
    let near = |t: f64| (t - 0.5).abs() <= 1e-12;
    match u.to_tensor_product(alpha, beta) {
        Err(Error::ReferenceContainsGenerator { t, plane: 0 }) if near(t) => {}
        other => panic!("expected a base point of α at 1/2, got {other:?}"),
    }
    match u.to_tensor_product(beta, alpha) {
        Err(Error::ReferenceContainsGenerator { t, plane: 1 }) if near(t) => {}
        other => panic!("expected a base point of β at 1/2, got {other:?}"),
    }
    // The same for the curve written as a dual B-spline, with 1/2 inside a
    // span and with 1/2 a knot.
    for knots in [vec![0.3], vec![0.5], vec![0.25, 0.5, 0.5]] {
        let s = DualBSpline::from_bezier(&u).refine(&knots).unwrap();
        match s.to_tensor_product(alpha, beta) {
            Err(Error::ReferenceContainsGenerator { t, plane: 0 }) if near(t) => {}
            other => panic!("knots {knots:?}: got {other:?}"),
        }
    }
    // Through the first generator (the tangent at c(0), the x-axis): the
    // plane y = 0 contains no other generator and is parallel to none.
    let first = plane_through_generator(&u, 0.0, pt(0.0, 0.0, 1.0));
    assert!(first.coincides(Plane::ZX));
    assert_eq!(
        u.to_tensor_product(first, beta),
        Err(Error::ReferenceContainsGenerator { t: 0.0, plane: 0 })
    );
    // The last one (t = 1: the tangent at (1, 1, 1) along (1, 2, 3)) and
    // (0, −1, 0): the plane 2x − y = 1, parallel to c′(t) only at t = 1.
    let last = plane_through_generator(&u, 1.0, pt(0.0, -1.0, 0.0));
    assert!(last.coincides(pl(2.0, -1.0, 0.0, -1.0)));
    match u.to_tensor_product(beta, last) {
        Err(Error::ReferenceContainsGenerator { t, plane: 1 }) if (t - 1.0).abs() <= 1e-12 => {}
        other => panic!("expected a base point of β at 1, got {other:?}"),
    }
    // The section through the first generator has a zero Bézier point.
    assert_eq!(u.section(first), Err(Error::ZeroVector { index: 0 }));
}

#[test]
fn both_reference_planes_through_one_generator() {
    let u = osculating_planes();
    // Two planes through the generator at 1/2: x − y = 1/4 and
    // 0.75x − z = 1/4 (normal orthogonal to c′(t) at t = ±1/2 only).
    let alpha = plane_through_generator(&u, 0.5, off_point(DVec3::new(0.3, 0.3, -0.2)));
    let beta = plane_through_generator(&u, 0.5, off_point(DVec3::new(1.0, 0.0, 0.75)));
    assert!(beta.coincides(pl(0.75, 0.0, -1.0, -0.25)));
    assert!(u.generator(0.5).unwrap().lies_in(alpha) && u.generator(0.5).unwrap().lies_in(beta));
    match u.to_tensor_product(alpha, beta) {
        Err(Error::SharedGenerator { t }) if (t - 0.5).abs() <= 1e-12 => {}
        other => panic!("expected a shared generator at 1/2, got {other:?}"),
    }
    let closed = pl(0.75, 0.0, -1.0, -0.25);
    match u.to_tensor_product(pl(1.0, -1.0, 0.0, -0.25), closed) {
        Err(Error::SharedGenerator { t }) if (t - 0.5).abs() <= 1e-12 => {}
        other => panic!("expected a shared generator at 1/2, got {other:?}"),
    }
}

#[test]
fn section_through_infinity() {
    let u = osculating_planes();
    // x − y = −5: parallel to the generator at 1/2 (normal ⟂ c′(1/2)) but
    // not containing it — the section point runs off to infinity there.
    let alpha = pl(1.0, -1.0, 0.0, 5.0);
    let beta = pl(1.0, 0.0, 0.0, -2.0);
    let near = |t: f64| (t - 0.5).abs() <= 1e-12;
    match u.to_tensor_product(alpha, beta) {
        Err(Error::PatchAtInfinity { t, plane: 0 }) if near(t) => {}
        other => panic!("expected α's section at infinity at 1/2, got {other:?}"),
    }
    match u.to_tensor_product_with_ratio(beta, alpha, 3.0) {
        Err(Error::PatchAtInfinity { t, plane: 1 }) if near(t) => {}
        other => panic!("expected β's section at infinity at 1/2, got {other:?}"),
    }
    // As a dual B-spline, with 1/2 inside a span and with 1/2 a knot.
    for knots in [vec![0.2, 0.7], vec![0.5], vec![0.5, 0.5]] {
        let s = DualBSpline::from_bezier(&u).refine(&knots).unwrap();
        match s.to_tensor_product(alpha, beta) {
            Err(Error::PatchAtInfinity { t, plane: 0 }) if near(t) => {}
            other => panic!("B-spline with knots {knots:?}: got {other:?}"),
        }
    }
    // A plane parallel to the generator at 1/2 only to second order: its
    // normal n = (3/4, −3/2, 1) gives n·c′(t) = 3(t − ½)², which touches
    // zero without changing sign — the weight of the row has a double root.
    let touching = pl(0.75, -1.5, 1.0, 5.0);
    match u.to_tensor_product(touching, beta) {
        Err(Error::PatchAtInfinity { t, plane: 0 }) if (t - 0.5).abs() <= 1e-7 => {}
        other => panic!("expected a double root at infinity at 1/2, got {other:?}"),
    }
    // The section itself exists (a curve through infinity).
    let c = u.section(alpha).unwrap();
    assert!(c.eval(0.5).unwrap().is_at_infinity());
}

#[test]
fn reference_plane_parallel_to_all_generators() {
    // A cylinder's generators are all parallel to x = 0: that section is
    // the cylinder's vertex at infinity for every t (weight ≡ 0).
    let u = cylinder(2.0);
    assert_eq!(
        u.to_tensor_product(Plane::YZ, pl(0.0, 0.0, 1.0, -1.0)),
        Err(Error::PatchAtInfinity { t: 0.0, plane: 0 })
    );
    // A plane through a cone's vertex: the row is the vertex itself, a
    // valid (degenerate) boundary — the patch runs from the apex.
    let c = cone();
    let s = c
        .to_tensor_product(Plane::XY, pl(0.0, 0.0, 1.0, -1.0))
        .unwrap();
    for t in grid(6) {
        assert!(s.point(t, 0.0).unwrap().length() <= 1e-15);
        let p = s.point(t, 0.7).unwrap();
        assert!((p.x * p.x + p.y * p.y - p.z * p.z).abs() <= 1e-14);
        assert!(matches!(
            s.normal(t, 0.0),
            Err(Error::SurfaceDegenerate { .. })
        ));
    }
}

#[test]
fn plane_at_infinity_as_reference() {
    // Every generator meets the plane at infinity at infinity.
    assert_eq!(
        osculating_planes().to_tensor_product(Plane::AT_INFINITY, Plane::XY),
        Err(Error::PatchAtInfinity { t: 0.0, plane: 0 })
    );
}

#[test]
fn regression_curve_with_a_zero_bezier_point() {
    // R₁ = B₀∧B₁∧B₃/3 for m = 3 (MATH.md §3): when B₃ contains the first
    // generator B₀ ∩ B₁, the Bézier point R₁ vanishes (R′(0) ∥ R(0): a cusp
    // of the line of regression at t = 0). The points of regression are all
    // defined, but the curve type cannot hold a zero control vector: with
    // exact data `line_of_regression` reports it (documented) …
    let exact = DualBezier::try_new(vec![
        DVec4::X,
        DVec4::Y,
        DVec4::new(0.0, 0.0, 1.0, -1.0),
        DVec4::new(1.0, 1.0, 0.0, 0.0),
    ])
    .unwrap();
    assert_eq!(
        exact.line_of_regression(),
        Err(Error::ZeroVector { index: 1 })
    );
    // … while with rounded data R₁ is rounding noise, accepted as a
    // control vector; the curve is then still the line of regression.
    let b0 = DVec4::new(1.0, 0.0, 0.2, -1.0);
    let b1 = DVec4::new(0.3, 1.0, 0.0, -1.0);
    let u = DualBezier::try_new(vec![
        b0,
        b1,
        DVec4::new(-1.0, 0.1, 0.4, -1.0),
        0.7 * b0 - 1.3 * b1,
    ])
    .unwrap();
    match u.line_of_regression() {
        Err(e) => assert_eq!(e, Error::ZeroVector { index: 1 }),
        Ok(r) => {
            assert!(r.control_vectors()[1].length() <= 1e-15 * r.scale());
            for t in [0.0, 0.2, 0.5, 0.9, 1.0] {
                let x = u.regression_point(t).unwrap();
                let y = r.eval_homogeneous(t).unwrap();
                assert!(
                    projective_distance(x.homogeneous(), y) <= 1e-12,
                    "R({t}) is not the point of regression"
                );
            }
        }
    }
}

#[test]
fn generator_jump_and_splitting() {
    let planes = vec![
        DVec4::new(1.0, 0.0, 0.2, -1.0),
        DVec4::new(0.3, 1.0, 0.0, -1.0),
        DVec4::new(-1.0, 0.1, 0.4, -1.0),
        DVec4::new(-0.2, -1.0, 0.3, -1.0),
        DVec4::new(0.5, -0.5, 0.1, -1.0),
    ];
    let (alpha, beta) = (pl(0.0, 0.0, 1.0, 0.5), pl(0.0, 0.0, 1.0, -0.5));
    for (m, knots) in [
        (2, vec![0., 0., 0., 0.5, 0.5, 1., 1., 1.]),
        (3, vec![0., 0., 0., 0., 0.4, 0.4, 0.4, 1., 1., 1., 1.]),
    ] {
        let kv = KnotVector::try_new(knots, m).unwrap();
        let n = kv.control_count();
        let mut control = planes.clone();
        control.extend([
            DVec4::new(0.7, 0.6, 0.2, -1.3),
            DVec4::new(0.1, 0.9, 0.5, -1.1),
        ]);
        control.truncate(n);
        let u = DualBSpline::try_new(kv, control).unwrap();
        let knot = if m == 2 { 0.5 } else { 0.4 };
        assert_eq!(
            u.to_tensor_product(alpha, beta),
            Err(Error::GeneratorJump { knot })
        );
        assert_eq!(u.section(alpha), Err(Error::GeneratorJump { knot }));
        // The tangent plane is continuous at the knot, the generator jumps.
        let (l, r) = (
            u.generator(knot - 1e-12).unwrap(),
            u.generator(knot).unwrap(),
        );
        assert!(!l.coincides(r), "degree {m}: no jump");
        let pieces = u.split_at_generator_jumps().unwrap();
        assert_eq!(pieces.len(), 2);
        assert_eq!(pieces[0].domain(), (0.0, knot));
        assert_eq!(pieces[1].domain(), (knot, 1.0));
        for piece in &pieces {
            let s = piece.to_tensor_product(alpha, beta).unwrap();
            let (a, b) = piece.domain();
            for k in 0..=8 {
                let t = a + (b - a) * k as f64 / 8.0;
                // Each piece is the curve on its interval.
                let (x, y) = (
                    piece.eval_homogeneous(t).unwrap(),
                    u.eval_homogeneous(t).unwrap(),
                );
                assert!((x - y).length() <= 1e-14 * y.length(), "piece at {t}");
                let p = s.eval_homogeneous(t, 0.5).unwrap();
                assert!(incidence(y, p) <= 1e-13);
                assert!(line_point_incidence(piece.generator(t).unwrap(), p) <= 1e-13);
            }
        }
        // The last generator of the left piece is the left limit, the
        // first of the right piece the right limit.
        assert!(pieces[0].generator(knot).unwrap().coincides(l));
        assert!(pieces[1].generator(knot).unwrap().coincides(r));
    }
    // An unclamped curve: degree 2, knot 3 of multiplicity 2 inside the
    // domain [2, 4].
    let kv = KnotVector::try_new(vec![0., 1., 2., 3., 3., 4., 5., 6.], 2).unwrap();
    let u = DualBSpline::try_new(kv, planes.clone()).unwrap();
    assert_eq!(u.domain(), (2.0, 4.0));
    assert_eq!(
        u.to_tensor_product(alpha, beta),
        Err(Error::GeneratorJump { knot: 3.0 })
    );
    let pieces = u.split_at_generator_jumps().unwrap();
    let domains: Vec<(f64, f64)> = pieces.iter().map(|p| p.domain()).collect();
    assert_eq!(domains, vec![(2.0, 3.0), (3.0, 4.0)]);
    for piece in &pieces {
        assert!(piece.knots().is_clamped());
        let s = piece.to_tensor_product(alpha, beta).unwrap();
        let t = 0.5 * (piece.domain().0 + piece.domain().1);
        let x = s.eval_homogeneous(t, 0.3).unwrap();
        assert!(incidence(u.eval_homogeneous(t).unwrap(), x) <= 1e-13);
    }
    // Without such knots the curve comes back whole.
    let whole = DualBSpline::try_new(KnotVector::clamped_uniform(2, 5).unwrap(), planes).unwrap();
    assert_eq!(
        whole.split_at_generator_jumps().unwrap(),
        vec![whole.clone()]
    );
    assert!(whole.to_tensor_product(alpha, beta).is_ok());
}

#[test]
fn line_of_regression_needs_simple_enough_knots() {
    // A knot of multiplicity m − 1: the point of regression jumps there.
    let kv = KnotVector::try_new(vec![0., 0., 0., 0., 0.5, 0.5, 1., 1., 1., 1.], 3).unwrap();
    let u = DualBSpline::try_new(
        kv,
        vec![
            DVec4::new(1.0, 0.0, 0.2, -1.0),
            DVec4::new(0.3, 1.0, 0.0, -1.0),
            DVec4::new(-1.0, 0.1, 0.4, -1.0),
            DVec4::new(-0.2, -1.0, 0.3, -1.0),
            DVec4::new(0.5, -0.5, 0.1, -1.0),
            DVec4::new(0.7, 0.6, 0.2, -1.3),
        ],
    )
    .unwrap();
    assert_eq!(
        u.line_of_regression(),
        Err(Error::KnotMultiplicity {
            value: 0.5,
            max: 1,
            found: 2
        })
    );
    // The conversion only needs μ < m.
    assert!(
        u.to_tensor_product(pl(0.0, 0.0, 1.0, 0.5), pl(0.0, 0.0, 1.0, -0.5))
            .is_ok()
    );
}

#[test]
fn bad_ratios() {
    let u = general_cubic();
    let s = DualBSpline::from_bezier(&u);
    let (alpha, beta) = (pl(0.0, 0.0, 1.0, 0.5), pl(0.0, 0.0, 1.0, -1.0));
    for ratio in [0.0, -1.0, -0.0, f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let ok = |r: Result<RationalSurface, Error>| matches!(r, Err(Error::InvalidArgument { value, .. }) if value.to_bits() == ratio.to_bits());
        assert!(
            ok(u.to_tensor_product_with_ratio(alpha, beta, ratio)),
            "Bézier, ratio {ratio}"
        );
        assert!(
            ok(s.to_tensor_product_with_ratio(alpha, beta, ratio)),
            "B-spline, ratio {ratio}"
        );
    }
    assert!(u.to_tensor_product_with_ratio(alpha, beta, 1e-3).is_ok());
}

#[test]
fn frames_off_their_legs() {
    let planes = [
        pl(1.0, 0.0, 0.0, -1.0),
        pl(0.0, 1.0, 0.0, -1.0),
        pl(0.0, 0.0, 1.0, -1.0),
    ];
    let on = |i: usize, a: f64, b: f64| {
        plane(a * planes[i].homogeneous() + b * planes[i + 1].homogeneous())
    };
    assert!(DualBezier::from_frames(&planes, &[on(0, 1.0, 2.0), on(1, 1.0, -0.5)]).is_ok());
    // Leg 1's frame tilted off the pencil of planes 1 and 2.
    let off = plane(on(1, 1.0, 1.0).homogeneous() + DVec4::new(0.1, 0.0, 0.0, 0.0));
    assert!(matches!(
        DualBezier::from_frames(&planes, &[on(0, 1.0, 1.0), off]),
        Err(Error::FrameOffLeg { index: 1, distance }) if distance > 1e-3
    ));
    // A frame equal to a control plane gives a zero weight.
    assert_eq!(
        DualBezier::from_frames(&planes, &[planes[0], on(1, 1.0, 1.0)]),
        Err(Error::FrameAtEndpoint { index: 0 })
    );
    assert_eq!(
        DualBezier::from_frames(
            &[planes[0], planes[0], planes[2]],
            &[planes[1], on(1, 1.0, 1.0)]
        ),
        Err(Error::CoincidentElements { index: 0 })
    );
    assert!(matches!(
        DualBezier::from_frames(&planes, &[on(0, 1.0, 1.0)]),
        Err(Error::Count {
            expected: 2,
            found: 1,
            ..
        })
    ));
    let kv = KnotVector::clamped_uniform(2, 3).unwrap();
    assert!(matches!(
        DualBSpline::from_frames(kv, &planes, &[on(0, 1.0, 1.0), off]),
        Err(Error::FrameOffLeg { index: 1, .. })
    ));
}

#[test]
fn default_frames_errors() {
    let planes = prism_planes();
    let mut with_infinity = planes.clone();
    with_infinity[2] = Plane::AT_INFINITY;
    assert!(matches!(
        default_frame_planes(&with_infinity, &FrameChoice::Sum),
        Err(Error::DegenerateElement { index: 2, .. })
    ));
    assert!(matches!(
        DualBezier::with_default_frames(&with_infinity, &FrameChoice::Sum),
        Err(Error::DegenerateElement { index: 2, .. })
    ));
    assert!(matches!(
        DualBSpline::with_default_frames(
            KnotVector::clamped_uniform(2, 4).unwrap(),
            &with_infinity,
            &FrameChoice::Convex {
                inside: Point::ORIGIN
            }
        ),
        Err(Error::DegenerateElement { index: 2, .. })
    ));
    assert!(matches!(
        default_frame_planes(&planes, &FrameChoice::Signs(vec![true; 2])),
        Err(Error::Count {
            expected: 3,
            found: 2,
            ..
        })
    ));
    assert!(matches!(
        default_frame_planes(&planes[..1], &FrameChoice::Sum),
        Err(Error::Count { .. })
    ));
    // The inside point on a control plane.
    assert!(matches!(
        default_frame_planes(
            &planes,
            &FrameChoice::Convex {
                inside: pt(1.0, 0.0, 0.3)
            }
        ),
        Err(Error::DegenerateElement { index: 0, .. })
    ));
    // The same plane twice, oppositely oriented: V̂ + V̂′ = 0.
    let flipped = plane(-planes[0].homogeneous());
    assert_eq!(
        default_frame_planes(&[planes[0], flipped], &FrameChoice::Sum),
        Err(Error::CoincidentElements { index: 0 })
    );
}

#[test]
fn section_lines_errors() {
    let u = general_cubic();
    let d2 = plane(u.control_vectors()[2]);
    assert!(matches!(
        u.section_lines(d2),
        Err(Error::DegenerateElement { index: 2, .. })
    ));
    let s = DualBSpline::from_bezier(&u);
    assert!(matches!(
        s.section_lines(d2),
        Err(Error::DegenerateElement { index: 2, .. })
    ));
}
