//! Known values and closed forms of curves:
//!
//! * The NURBS Book (Piegl & Tiller), Ex. 2.3/2.4: the quadratic basis on
//!   U = {0,0,0,1,2,3,4,4,5,5,5}, its values (N₂,₂ = 1/8, N₃,₂ = 6/8,
//!   N₄,₂ = 1/8 at u = 5/2), its closed-form pieces and their derivatives;
//! * circles as rational quadratics (arcs and the 9-point NURBS circle):
//!   points on the circle, curvature 1/R exactly, torsion 0, osculating
//!   plane, and the osculating conic of an elevated circle;
//! * the twisted cubic (t, t², t³) and a projective image of it (a
//!   genuinely rational cubic): curvature κ = ‖c′×c″‖/‖c′‖³ and torsion in
//!   closed form from the power-basis derivatives;
//! * curvature and torsion against finite differences of the Cartesian
//!   point, on the fixtures and on random rational curves;
//! * a quarter circle and the tangent planes of a cylinder along it, built
//!   from their frames.
//!
//! The dual fixtures (the osculating planes of the twisted cubic, cones and
//! cylinders) are in `developable::fixtures`.

use developable::{
    BSplineCurve, BezierCurve, Element, KnotVector, Plane, PlaneCurve, Point, PointCurve,
    RationalBSpline, RationalBezier, RationalCurve,
};
use glam::{DMat4, DVec3, DVec4};
use proptest::prelude::*;

use super::SkewedDerivative;
use crate::support::*;

// ---------------------------------------------------------------------------
// The NURBS Book, Ex. 2.3 and 2.4
// ---------------------------------------------------------------------------

fn nurbs_book_knots() -> KnotVector {
    KnotVector::new(2, vec![0., 0., 0., 1., 2., 3., 4., 4., 5., 5., 5.]).unwrap()
}

/// The closed forms of N_{i,2} and N′_{i,2} on U = {0,0,0,1,2,3,4,4,5,5,5}
/// (Piegl & Tiller, Ex. 2.2–2.4), as (value, derivative) on the span
/// containing u; (0, 0) off the support.
fn nurbs_book_basis(i: usize, u: f64) -> (f64, f64) {
    let span = (u.floor() as i64).clamp(0, 4);
    match (i, span) {
        (0, 0) => ((1.0 - u).powi(2), -2.0 * (1.0 - u)),
        (1, 0) => (2.0 * u - 1.5 * u * u, 2.0 - 3.0 * u),
        (1, 1) => (0.5 * (2.0 - u).powi(2), -(2.0 - u)),
        (2, 0) => (0.5 * u * u, u),
        (2, 1) => (-1.5 + 3.0 * u - u * u, 3.0 - 2.0 * u),
        (2, 2) => (0.5 * (3.0 - u).powi(2), -(3.0 - u)),
        (3, 1) => (0.5 * (u - 1.0).powi(2), u - 1.0),
        (3, 2) => (-5.5 + 5.0 * u - u * u, 5.0 - 2.0 * u),
        (3, 3) => (0.5 * (4.0 - u).powi(2), -(4.0 - u)),
        (4, 2) => (0.5 * (u - 2.0).powi(2), u - 2.0),
        (4, 3) => (-16.0 + 10.0 * u - 1.5 * u * u, 10.0 - 3.0 * u),
        (5, 3) => ((u - 3.0).powi(2), 2.0 * (u - 3.0)),
        (5, 4) => ((5.0 - u).powi(2), -2.0 * (5.0 - u)),
        (6, 4) => (2.0 * (u - 4.0) * (5.0 - u), 18.0 - 4.0 * u),
        (7, 4) => ((u - 4.0).powi(2), 2.0 * (u - 4.0)),
        _ => (0.0, 0.0),
    }
}

/// Ex. 2.3: at u = 5/2 the non-zero functions are N₂,₂ = 1/8, N₃,₂ = 6/8,
/// N₄,₂ = 1/8 on span 4. These are dyadic and the recursion on this knot
/// vector is exact up to an ulp or two: tolerance 4ε.
#[test]
fn nurbs_book_example_2_3() {
    let kv = nurbs_book_knots();
    assert_eq!(kv.domain(), (0.0, 5.0));
    assert_eq!(kv.control_count(), 8);
    assert_eq!(kv.span(2.5).unwrap(), 4);
    let mut n = [0.0; 3];
    assert_eq!(kv.basis(2.5, &mut n).unwrap(), 4);
    let expected = [1.0 / 8.0, 6.0 / 8.0, 1.0 / 8.0];
    for (j, (&got, &want)) in n.iter().zip(&expected).enumerate() {
        assert!(
            (got - want).abs() <= 4.0 * f64::EPSILON,
            "N_{},2 = {got}",
            j + 2
        );
        let single = kv.basis_function(j + 2, 2.5).unwrap();
        assert!(
            (single - want).abs() <= 4.0 * f64::EPSILON,
            "N_{},2 = {single}",
            j + 2
        );
    }
    for i in [0, 1, 5, 6, 7] {
        assert_eq!(kv.basis_function(i, 2.5).unwrap(), 0.0);
    }
    assert_eq!(kv.multiplicity(4.0), 2);
    assert!(kv.is_clamped());
}

/// Ex. 2.4: N′₂,₂(5/2) = −1/2, N′₃,₂(5/2) = 0, N′₄,₂(5/2) = 1/2, read off as
/// the x-coordinate of the derivative of the B-spline with control vectors
/// (δᵢⱼ, 0, 0, 1) (x(t) = `N_j(t)` since the basis sums to 1 in w).
#[test]
fn nurbs_book_example_2_4_derivatives() {
    for (j, want) in [(2, -0.5), (3, 0.0), (4, 0.5)] {
        let curve = indicator_curve(j);
        let d = curve.derivative(2.5, 1).unwrap();
        assert!((d.x - want).abs() <= 1e-14, "N′_{j},2(5/2) = {}", d.x);
        assert!(d.w.abs() <= 1e-14, "Σ N′ = {}", d.w);
    }
}

fn indicator_curve(j: usize) -> RationalBSpline<Point> {
    let control = (0..8)
        .map(|i| DVec4::new(if i == j { 1.0 } else { 0.0 }, 0.0, 0.0, 1.0))
        .collect();
    RationalBSpline::new(nurbs_book_knots(), control).unwrap()
}

/// All eight closed-form pieces and their derivatives on a grid that
/// includes the knots (right-continuous at interior knots, left limit at
/// u = 5). Values are O(1) polynomials: 1e-14 absolute; derivatives ≤ 4.
#[test]
fn nurbs_book_closed_forms() {
    let kv = nurbs_book_knots();
    let curves: Vec<_> = (0..8).map(indicator_curve).collect();
    for step in 0..=100 {
        let u = step as f64 * 0.05;
        for (i, curve) in curves.iter().enumerate() {
            let (value, slope) = nurbs_book_basis(i, u);
            let n = kv.basis_function(i, u).unwrap();
            assert!(
                (n - value).abs() <= 1e-14,
                "N_{i},2({u}) = {n}, closed form {value}"
            );
            let d = curve.derivative(u, 1).unwrap();
            assert!(
                (d.x - slope).abs() <= 1e-13,
                "N′_{i},2({u}) = {}, closed form {slope}",
                d.x
            );
        }
    }
}

// ---------------------------------------------------------------------------
// Circles
// ---------------------------------------------------------------------------

/// The frame in which the test circles lie: centre, two orthonormal
/// in-plane directions and the normal (a tilted, off-origin plane).
fn circle_frame() -> (DVec3, DVec3, DVec3, DVec3) {
    let center = DVec3::new(1.5, -2.0, 0.75);
    let u = DVec3::new(1.0, 2.0, 2.0) / 3.0;
    let v = DVec3::new(2.0, 1.0, -2.0) / 3.0;
    (center, u, v, u.cross(v))
}

/// The arc of opening angle 2θ of the circle of radius r, symmetric about
/// the direction u, as a rational quadratic: end points at angles ∓θ, the
/// middle control point at distance r/cos θ, weights 1, cos θ, 1.
fn arc(r: f64, theta: f64) -> BezierCurve {
    let (c, u, v, _) = circle_frame();
    let (s, k) = theta.sin_cos();
    let p = [
        c + r * (k * u - s * v),
        c + (r / k) * u,
        c + r * (k * u + s * v),
    ];
    BezierCurve::from_weighted(&p, &[1.0, k, 1.0]).unwrap()
}

/// Curvature and position tolerances: the rational quadratic is evaluated
/// by de Casteljau and the curvature by the quotient rule, a few dozen
/// operations on O(r) data: relative error ≲ 1e-14; 1e-12 is safe (with
/// the conditioning factors stated below for tiny arcs far from the origin).
#[test]
fn circular_arcs() {
    let (center, _, _, normal) = circle_frame();
    let plane = Plane::from_point_normal(center, normal).unwrap();
    for r in [0.01, 1.0, 250.0] {
        for theta in [0.1, 0.5, std::f64::consts::FRAC_PI_4, 1.2, 1.5] {
            let c = arc(r, theta);
            for step in 0..=20 {
                let t = step as f64 / 20.0;
                let p = c.point(t).unwrap();
                assert!(
                    ((p - center).length() - r).abs() <= 1e-12 * r,
                    "r = {r}, θ = {theta}, t = {t}"
                );
                // Cartesian derivatives (A′ − w′c)/w cancel when the arc is
                // small compared with its distance D from the origin: the
                // relative error of κ grows like ε·(D/r)².
                let scaled = (center.length() + r) / r;
                let tol = (1e-13 * scaled * scaled).max(1e-12);
                let kappa = c.curvature(t).unwrap();
                assert!(
                    (kappa * r - 1.0).abs() <= tol,
                    "κ = {kappa}, 1/r = {}",
                    1.0 / r
                );
                let tau = c.torsion(t).unwrap();
                assert!(tau.abs() * r <= tol, "τ = {tau}");
                // The tangent is perpendicular to the radius.
                let [_, d1, _, _] = c.cartesian_derivatives(t).unwrap();
                assert!(d1.normalize().dot((p - center).normalize()).abs() <= 1e-12);
                // The osculating plane is the wedge of three homogeneous
                // points at distance ≤ D from the origin spanning a triangle
                // of sides ~rθ and height ~rθ²: its relative rounding error
                // is ~ε·(D/rθ)·(D/rθ²) (tiny arcs far from the origin are
                // ill-conditioned in homogeneous form); 100× that, ≥ 1e-12.
                let d = center.length() + r;
                let tol = (100.0 * f64::EPSILON * (d / (r * theta)) * (d / (r * theta * theta)))
                    .max(1e-12);
                let op = c.osculating_plane(t).unwrap();
                assert!(
                    op.coincides_within(plane, tol),
                    "r = {r}, θ = {theta}, t = {t}: {op:?}"
                );
                assert!(plane.contains(c.eval(t).unwrap()));
            }
        }
    }
}

/// The 9-point NURBS circle (degree 2, knots 0,0,0,¼,¼,½,½,¾,¾,1,1,1,
/// weights 1, √2/2 alternating): every point lies on the circle, κ = 1/r,
/// and the curve is closed. Elevated to degree 3, its osculating conic at
/// any t still has curvature 1/r (second-order contact).
#[test]
fn nurbs_full_circle() {
    let (c, u, v, _) = circle_frame();
    let r = 2.5;
    let w = std::f64::consts::FRAC_1_SQRT_2;
    let corners = [
        (1., 0.),
        (1., 1.),
        (0., 1.),
        (-1., 1.),
        (-1., 0.),
        (-1., -1.),
        (0., -1.),
        (1., -1.),
        (1., 0.),
    ];
    let points: Vec<DVec3> = corners
        .iter()
        .map(|&(x, y)| c + r * (x * u + y * v))
        .collect();
    let weights = [1.0, w, 1.0, w, 1.0, w, 1.0, w, 1.0];
    let knots = KnotVector::new(
        2,
        vec![0., 0., 0., 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1., 1., 1.],
    )
    .unwrap();
    let circle = BSplineCurve::from_weighted(knots, &points, &weights).unwrap();
    let elevated = circle.elevated().unwrap();
    assert_eq!(elevated.degree(), 3);
    for step in 0..=64 {
        let t = step as f64 / 64.0;
        let p = circle.point(t).unwrap();
        assert!(((p - c).length() - r).abs() <= 1e-12 * r, "t = {t}: {p}");
        assert!(
            (circle.curvature(t).unwrap() * r - 1.0).abs() <= 1e-12,
            "t = {t}"
        );
        assert!(((elevated.point(t).unwrap() - c).length() - r).abs() <= 1e-12 * r);
        let conic = elevated.osculating_conic(t).unwrap();
        let s0 = 0.0; // the contact point is the conic's parameter 0
        assert!(
            (conic.point(s0).unwrap() - p).length() <= 1e-12 * r,
            "t = {t}"
        );
        // The conic is in general not the circle, but it has its curvature.
        let kappa = conic.curvature(s0).unwrap();
        assert!(
            (kappa * r - 1.0).abs() <= 1e-10,
            "t = {t}: conic κ·r = {}",
            kappa * r
        );
    }
    assert!((circle.point(0.0).unwrap() - circle.point(1.0).unwrap()).length() <= 1e-15 * r);
}

/// The quarter circle built from its frame points (`docs/math.md` §2): the
/// frame of leg (P₀, P₁) with weights 1, 1/√2 is (P₀ + P₁/√2)/(1 + 1/√2).
/// The curve from frames is the circle, and its frames are the given ones.
#[test]
fn quarter_circle_from_frames() {
    let w = std::f64::consts::FRAC_1_SQRT_2;
    let p = |x: f64, y: f64| Point::from_cartesian(DVec3::new(x, y, 0.0)).unwrap();
    let f0 = Point::from_cartesian(DVec3::new(1.0 + w, w, 0.0) / (1.0 + w)).unwrap();
    let f1 = Point::from_cartesian(DVec3::new(w, 1.0 + w, 0.0) / (1.0 + w)).unwrap();
    let c =
        RationalBezier::from_frames(&[p(1.0, 0.0), p(1.0, 1.0), p(0.0, 1.0)], &[f0, f1]).unwrap();
    for step in 0..=10 {
        let t = step as f64 / 10.0;
        assert!((c.point(t).unwrap().length() - 1.0).abs() <= 1e-14);
        assert!((c.curvature(t).unwrap() - 1.0).abs() <= 1e-12);
    }
    assert!(c.frame(0).unwrap().coincides(f0) && c.frame(1).unwrap().coincides(f1));
    // Dually: tangent planes of the cylinder x² + y² = 1 along the arc. The
    // dual of the control point (1, 1) is the chord x + y = 1, with the same
    // weight 1/√2; a plane (a, b, 0, d) is tangent iff a² + b² = d².
    let h = |x: f64, y: f64| Plane::from_equation(x, y, 0.0, -1.0).unwrap();
    let planes = [h(1.0, 0.0), h(1.0, 1.0), h(0.0, 1.0)];
    let v = planes.map(|p| p.homogeneous());
    let frames = [v[0] + w * v[1], w * v[1] + v[2]].map(|f| Plane::from_homogeneous(f).unwrap());
    let u = RationalBezier::<Plane>::from_frames(&planes, &frames).unwrap();
    let axis = Point::at_infinity(DVec3::Z).unwrap();
    for step in 0..=10 {
        let t = step as f64 / 10.0;
        let x = u.eval_homogeneous(t).unwrap();
        assert!(
            (x.x * x.x + x.y * x.y - x.w * x.w).abs() <= 1e-14 * x.length_squared(),
            "t = {t}: {x}"
        );
        assert!(x.z == 0.0);
        assert!(u.regression_point(t).unwrap().coincides_within(axis, 1e-12));
    }
}

// ---------------------------------------------------------------------------
// The twisted cubic and a projective image of it
// ---------------------------------------------------------------------------

/// κ(t) = 2√(9t⁴ + 9t² + 1)/(1 + 4t² + 9t⁴)^{3/2}, τ(t) = 3/(9t⁴ + 9t² + 1)
/// for (t, t², t³): c′ × c″ = (6t², −6t, 2), c‴ = (0, 0, 6).
fn twisted_cubic_closed_form(t: f64) -> (f64, f64) {
    let q = 9.0 * t.powi(4) + 9.0 * t * t + 1.0;
    let speed2 = 1.0 + 4.0 * t * t + 9.0 * t.powi(4);
    (2.0 * q.sqrt() / speed2.powf(1.5), 3.0 / q)
}

/// Tolerance: de Casteljau with coefficients 1/3, 2/3 (one rounding each)
/// and the quotient-rule formulas, tens of operations on O(1) values:
/// relative error ≲ 1e-14; 1e-13 is safe.
#[test]
fn twisted_cubic_curvature_and_torsion() {
    let c = twisted_cubic();
    for step in 0..=40 {
        let t = step as f64 / 40.0;
        let p = c.point(t).unwrap();
        assert!(
            (p - DVec3::new(t, t * t, t * t * t)).length() <= 1e-15,
            "t = {t}: {p}"
        );
        let (kappa, tau) = twisted_cubic_closed_form(t);
        let got = c.curvature(t).unwrap();
        assert!(
            (got - kappa).abs() <= 1e-13 * kappa,
            "t = {t}: κ = {got}, closed form {kappa}"
        );
        let got = c.torsion(t).unwrap();
        assert!(
            (got - tau).abs() <= 1e-13 * tau,
            "t = {t}: τ = {got}, closed form {tau}"
        );
    }
}

/// A fixed perspective map (last row not (0,0,0,1)), well conditioned and
/// with positive w on the image of the cubic over [0, 1].
fn perspective() -> DMat4 {
    DMat4::from_cols(
        DVec4::new(1.0, 0.2, -0.1, 0.3),
        DVec4::new(0.1, 0.9, 0.3, -0.2),
        DVec4::new(-0.2, 0.1, 1.1, 0.25),
        DVec4::new(0.3, -0.5, 0.2, 1.0),
    )
}

/// The image X(t) = M·(t, t², t³, 1) = a₀ + a₁t + a₂t² + a₃t³ of the
/// twisted cubic, a rational cubic with non-constant weight. Its Bézier
/// control vectors are M·Bᵢ (computed here with glam, not with the
/// library's `transformed`). The closed forms use the power-basis
/// derivatives X⁽ʲ⁾ and the explicit quotient rule
///
/// ```text
/// c′ = (A′w − Aw′)/w²,   c″ = (A″w² − 2A′ww′ − Aww″ + 2Aw′²)/w³,
/// τ = −det[X, X′, X″, X‴] / (w⁴·‖c′ × c″‖²)
/// ```
///
/// (the determinant identity follows from X = w·(c, 1) by Leibniz' rule and
/// column operations), independent of the library's recursive formulas.
#[test]
fn rational_cubic_closed_forms() {
    let m = perspective();
    let base = twisted_cubic();
    let control: Vec<DVec4> = base.control_vectors().iter().map(|&b| m * b).collect();
    let c = BezierCurve::new(control).unwrap();
    let a = [m * DVec4::W, m * DVec4::X, m * DVec4::Y, m * DVec4::Z];
    for step in 0..=40 {
        let t = step as f64 / 40.0;
        let x = [
            a[0] + t * a[1] + t * t * a[2] + t.powi(3) * a[3],
            a[1] + 2.0 * t * a[2] + 3.0 * t * t * a[3],
            2.0 * a[2] + 6.0 * t * a[3],
            6.0 * a[3],
        ];
        let (w, w1, w2) = (x[0].w, x[1].w, x[2].w);
        let (p, p1, p2) = (x[0].truncate(), x[1].truncate(), x[2].truncate());
        assert!(w > 0.1, "fixture: w({t}) = {w}");
        let point = p / w;
        let c1 = (p1 * w - p * w1) / (w * w);
        let c2 = (p2 * w * w - 2.0 * p1 * w * w1 - p * w * w2 + 2.0 * p * w1 * w1) / w.powi(3);
        let b = c1.cross(c2);
        let kappa = b.length() / c1.length().powi(3);
        let tau = -DMat4::from_cols(x[0], x[1], x[2], x[3]).determinant()
            / (w.powi(4) * b.length_squared());
        let got = c.point(t).unwrap();
        assert!(
            (got - point).length() <= 1e-14 * point.length().max(1.0),
            "t = {t}"
        );
        let got = c.curvature(t).unwrap();
        assert!(
            (got - kappa).abs() <= 1e-12 * kappa,
            "t = {t}: κ = {got}, closed form {kappa}"
        );
        let got = c.torsion(t).unwrap();
        assert!(
            (got - tau).abs() <= 1e-12 * tau.abs(),
            "t = {t}: τ = {got}, closed form {tau}"
        );
    }
}

// ---------------------------------------------------------------------------
// Curvature and torsion against finite differences of the Cartesian point
// ---------------------------------------------------------------------------

/// Fourth-order central differences of the Cartesian point c(t):
///
/// ```text
/// c′  ≈ (−c₂ + 8c₁ − 8c₋₁ + c₋₂)/(12h)
/// c″  ≈ (−c₂ + 16c₁ − 30c₀ + 16c₋₁ − c₋₂)/(12h²)
/// c‴  ≈ (−c₃ + 8c₂ − 13c₁ + 13c₋₁ − 8c₋₂ + c₋₃)/(8h³)
/// ```
///
/// (cₖ = c(t + kh)), returned with the largest ‖cₖ‖ used.
fn fd_derivatives<C: PointCurve>(c: &C, t: f64, h: f64) -> Option<([DVec3; 3], f64)> {
    let mut p = [DVec3::ZERO; 7];
    for (k, pk) in p.iter_mut().enumerate() {
        *pk = c.point(t + (k as f64 - 3.0) * h).ok()?;
    }
    let [m3, m2, m1, z, p1, p2, p3] = p;
    let d1 = (-p2 + 8.0 * p1 - 8.0 * m1 + m2) / (12.0 * h);
    let d2 = (-p2 + 16.0 * p1 - 30.0 * z + 16.0 * m1 - m2) / (12.0 * h * h);
    let d3 = (-p3 + 8.0 * p2 - 13.0 * p1 + 13.0 * m1 - 8.0 * m2 + m3) / (8.0 * h * h * h);
    let size = p.iter().map(|x| x.length()).fold(0.0, f64::max);
    Some(([d1, d2, d3], size))
}

fn kappa_tau(d: [DVec3; 3]) -> (f64, f64) {
    let b = d[0].cross(d[1]);
    (
        b.length() / d[0].length().powi(3),
        b.dot(d[2]) / b.length_squared(),
    )
}

/// Checks one quantity q (κ or τ) against its finite-difference values at
/// steps h, 2h, 4h. With fourth-order formulas and h in the asymptotic
/// range, the errors scale by 16 per doubling, so |q(h) − q(2h)| ≈ 15·err(h)
/// and (q(2h) − q(4h))/(q(h) − q(2h)) ≈ 16. Two regimes are accepted:
///
/// * truncation-dominated, the observed ratio in [8, 32]: then
///   |q(h) − exact| ≤ |q(h) − q(2h)| (a margin of ~15);
/// * rounding-dominated, |q(h) − q(2h)| ≤ 3·R (R the rounding bound):
///   then |q(h) − exact| ≤ 3·R + |q(h) − q(2h)| + |q(2h) − q(4h)|/15 (the
///   last term bounds the truncation error, which is at most that at 2h).
///
/// Otherwise (step not in the asymptotic range for these data) the sample
/// is inconclusive: `Ok(false)`.
fn check_fd_quantity(name: &str, exact: f64, q: [f64; 3], rounding: f64) -> Result<bool, String> {
    let (d1, d2) = ((q[0] - q[1]).abs(), (q[1] - q[2]).abs());
    let err = (q[0] - exact).abs();
    let bound = if d1 <= 3.0 * rounding {
        // Truncation at h is at most that at 2h, about d2/15.
        3.0 * rounding + d1 + d2 / 15.0
    } else if (8.0..=32.0).contains(&(d2 / d1)) {
        d1
    } else {
        return Ok(false);
    };
    if err > bound {
        return Err(format!(
            "{name} = {exact}, differences {q:?} (steps h, 2h, 4h), error {err:e} > {bound:e}"
        ));
    }
    Ok(true)
}

/// Compares κ and τ with finite differences of the Cartesian point at step
/// h (see [`check_fd_quantity`]). Rounding bounds: the points carry an
/// absolute error E ≈ 40ε·max‖cₖ‖ (de Casteljau of degree ≤ 5 and one
/// division), so the differences err by r₁ = 18E/12h, r₂ = 64E/12h²,
/// r₃ = 44E/8h³ (sums of the stencil weights), propagated to first order
/// to κ = ‖b‖/‖c′‖³ and τ = b·c‴/‖b‖² (b = c′×c″). A wrong derivative
/// formula is an O(1) relative error, far above either bound. Returns
/// whether both comparisons were conclusive.
fn compare_with_fd<C: PointCurve>(c: &C, t: f64, h: f64) -> Result<bool, String> {
    let mut k = [0.0; 3];
    let mut tq = [0.0; 3];
    let mut first = None;
    for (i, step) in [h, 2.0 * h, 4.0 * h].into_iter().enumerate() {
        let Some((d, size)) = fd_derivatives(c, t, step) else {
            return Ok(false); // a stencil leaves the domain
        };
        (k[i], tq[i]) = kappa_tau(d);
        first.get_or_insert((d, size));
    }
    let (d, size) = first.expect("three steps");
    let kappa = c.curvature(t).map_err(|e| e.to_string())?;
    let tau = c.torsion(t).map_err(|e| e.to_string())?;
    let e = 40.0 * f64::EPSILON * size;
    let r1 = 18.0 * e / (12.0 * h);
    let r2 = 64.0 * e / (12.0 * h * h);
    let r3 = 44.0 * e / (8.0 * h.powi(3));
    let (s1, s2, s3) = (d[0].length(), d[1].length(), d[2].length());
    let b = d[0].cross(d[1]).length();
    let db = s1 * r2 + s2 * r1;
    let round_k = db / s1.powi(3) + 3.0 * kappa * r1 / s1;
    let round_t = r3 / b + s3 * db / (b * b) + 2.0 * tau.abs() * db / b;
    let ok_k = check_fd_quantity("κ", kappa, k, round_k).map_err(|e| format!("t = {t}: {e}"))?;
    let ok_t = check_fd_quantity("τ", tau, tq, round_t).map_err(|e| format!("t = {t}: {e}"))?;
    Ok(ok_k && ok_t)
}

#[test]
fn curvature_and_torsion_by_finite_differences_on_fixtures() {
    let cubic = twisted_cubic();
    let rational = BezierCurve::new(
        cubic
            .control_vectors()
            .iter()
            .map(|&b| perspective() * b)
            .collect(),
    )
    .unwrap();
    let arc = arc(1.0, 1.0);
    // t ± 12h must stay in [0, 1] (steps up to 4h, 7-point stencils).
    for step in 3..=17 {
        let t = step as f64 / 20.0;
        for (name, curve) in [("twisted cubic", &cubic), ("rational cubic", &rational)] {
            assert!(
                compare_with_fd(curve, t, 1e-2).unwrap_or_else(|e| panic!("{name}: {e}")),
                "{name}: skipped at {t}"
            );
        }
        // The arc: torsion 0 (compare κ only; τ is ~ε/κ-noise on both sides).
        let (k1, _) = kappa_tau(fd_derivatives(&arc, t, 1e-2).unwrap().0);
        assert!(
            (k1 - arc.curvature(t).unwrap()).abs() <= 1e-7,
            "arc κ at {t}: {k1}"
        );
    }
}

proptest! {
    #![proptest_config(config(CASES))]

    /// Random rational Bézier curves of degree 3–5 with positive weights in
    /// [1/2, 2] (finite, so the Cartesian point is defined): κ and τ agree
    /// with finite differences of the Cartesian point.
    #[test]
    fn curvature_and_torsion_by_finite_differences(
        c in bezier_with::<Point, _>(3..=MAX_TEST_DEGREE, weighted_point),
        s in 0.13f64..0.87, // t ± 12h inside [0, 1]
    ) {
        let [_, d1, d2, _] = c.cartesian_derivatives(s)?;
        // Skip near-stationary points and near-inflections, where κ and τ
        // are ill-conditioned (they divide by ‖c′‖³ and ‖c′×c″‖²).
        prop_assume!(d1.length() >= 0.1);
        prop_assume!(d1.cross(d2).length() >= 1e-2 * d1.length() * d2.length());
        let ok = compare_with_fd(&c, s, 1e-2).map_err(TestCaseError::fail)?;
        prop_assume!(ok); // FD step too coarse for this curve
    }
}

/// Negative control for the finite-difference check: a curve whose third
/// derivative is off by a relative 1e-6 (so only its torsion is wrong;
/// positions and the differences are unchanged) must be caught.
#[test]
fn finite_difference_check_detects_a_wrong_torsion() {
    let good = twisted_cubic();
    assert!(compare_with_fd(&good, 0.5, 1e-2).unwrap());
    let bad = SkewedDerivative(twisted_cubic(), 3);
    assert!((bad.torsion(0.5).unwrap() / good.torsion(0.5).unwrap() - 1.0).abs() > 5e-7);
    assert!(compare_with_fd(&bad, 0.5, 1e-2).is_err());
}
