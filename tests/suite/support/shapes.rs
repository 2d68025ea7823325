//! Analytic shapes and sample input used by more than one subject: the
//! twisted cubic (t, t², t³) as a curve of points and its osculating planes
//! as a dual cubic, a right circular cone and a cylinder as dual
//! quadratics, a general dual cubic, tangent planes of a prism, and the
//! bad, extreme and sample input of the error paths.

use std::f64::consts::FRAC_PI_3;

use developable::{
    BezierCurve, DualBezier, Element, FrameChoice, KnotVector, Plane, Point, RationalBSpline,
    RationalBezier,
};
use glam::{DVec3, DVec4};

// ---------------------------------------------------------------------------
// Small constructors
// ---------------------------------------------------------------------------

/// A plane from its equation ax + by + cz + d = 0.
pub fn pl(a: f64, b: f64, c: f64, d: f64) -> Plane {
    Plane::from_equation(a, b, c, d).unwrap()
}

/// A finite point.
pub fn pt(x: f64, y: f64, z: f64) -> Point {
    Point::from_cartesian(DVec3::new(x, y, z)).unwrap()
}

/// Parameters 0, 1/n, …, 1.
pub fn grid(n: usize) -> impl Iterator<Item = f64> {
    (0..=n).map(move |k| k as f64 / n as f64)
}

// ---------------------------------------------------------------------------
// The twisted cubic and its osculating planes
// ---------------------------------------------------------------------------

/// (t, t², t³) on [0, 1] as a Bézier curve: control points from the power
/// basis, 0, (1/3, 0, 0), (2/3, 1/3, 0), (1, 1, 1), weights 1.
pub fn twisted_cubic() -> BezierCurve {
    BezierCurve::from_weighted(
        &[
            DVec3::ZERO,
            DVec3::new(1.0 / 3.0, 0.0, 0.0),
            DVec3::new(2.0 / 3.0, 1.0 / 3.0, 0.0),
            DVec3::ONE,
        ],
        &[1.0; 4],
    )
    .unwrap()
}

/// c(t) = (t, t², t³) and its first two derivatives.
pub fn cubic(t: f64) -> [DVec3; 3] {
    [
        DVec3::new(t, t * t, t * t * t),
        DVec3::new(1.0, 2.0 * t, 3.0 * t * t),
        DVec3::new(0.0, 2.0, 6.0 * t),
    ]
}

/// The Bernstein control planes of [`osculating_planes`].
const OSCULATING_PLANES: [DVec4; 4] = [
    DVec4::new(0.0, 0.0, -1.0, 0.0),
    DVec4::new(0.0, 1.0, -1.0, 0.0),
    DVec4::new(-1.0, 2.0, -1.0, 0.0),
    DVec4::new(-3.0, 3.0, -1.0, 1.0),
];

/// The osculating planes of the twisted cubic as a dual cubic: Bernstein
/// control planes (0,0,−1,0), (0,1,−1,0), (−1,2,−1,0), (−3,3,−1,1), i.e.
/// U(t) = (−3t², 3t, −1, t³).
pub fn osculating_planes() -> DualBezier {
    osculating_planes_scaled(1.0)
}

/// [`osculating_planes`] with every control vector multiplied by `scale`
/// (the same curve of planes, stored at an extreme size).
pub fn osculating_planes_scaled(scale: f64) -> DualBezier {
    DualBezier::new(OSCULATING_PLANES.map(|v| v * scale).to_vec()).unwrap()
}

// ---------------------------------------------------------------------------
// Cone and cylinder
// ---------------------------------------------------------------------------

/// Half the opening angle of the arcs of the cone and cylinder fixtures.
pub const THETA: f64 = FRAC_PI_3;

/// The generator direction of the cone x² + y² = z² at angle φ.
pub fn cone_generator(phi: f64) -> DVec3 {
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
pub fn cone() -> DualBezier {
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
pub fn cylinder(r: f64) -> DualBezier {
    let (c, s) = (THETA.cos(), THETA.sin());
    let planes = [
        pl(c, -s, 0.0, -r),
        pl(1.0, 0.0, 0.0, -r * c),
        pl(c, s, 0.0, -r),
    ];
    DualBezier::with_default_frames(&planes, &FrameChoice::Sum).unwrap()
}

// ---------------------------------------------------------------------------
// Other dual curves
// ---------------------------------------------------------------------------

/// A dual cubic of four general planes (no two parallel, no three through a
/// line).
pub fn general_cubic() -> DualBezier {
    DualBezier::new(vec![
        DVec4::new(1.0, 0.0, 0.2, -1.0),
        DVec4::new(0.3, 1.0, 0.0, -1.0),
        DVec4::new(-1.0, 0.1, 0.4, -1.0),
        DVec4::new(-0.3, -1.0, 0.5, -1.2),
    ])
    .unwrap()
}

/// Tangent planes of the unit cylinder at the angles 0, 0.5, 1, 1.5, given
/// with mixed orientations and scales.
pub fn prism_planes() -> Vec<Plane> {
    [0.0f64, 0.5, 1.0, 1.5]
        .iter()
        .zip([1.0, -2.0, 0.5, -1.0])
        .map(|(&a, k)| pl(k * a.cos(), k * a.sin(), 0.0, -k))
        .collect()
}

// ---------------------------------------------------------------------------
// Bad, extreme and sample input for the error paths
// ---------------------------------------------------------------------------

pub const NAN: f64 = f64::NAN;
pub const INF: f64 = f64::INFINITY;

pub fn bad_vectors() -> Vec<DVec4> {
    vec![
        DVec4::ZERO,
        DVec4::new(NAN, 0.0, 0.0, 1.0),
        DVec4::new(0.0, INF, 0.0, 1.0),
        DVec4::new(0.0, 0.0, 0.0, -INF),
        DVec4::splat(NAN),
    ]
}

/// Scale factors far from 1: λ·(data of size ~1) is representable, but
/// ‖λv‖² or a product of three or four such norms is not — the range where
/// an implementation that does not rescale first breaks down.
pub const SCALES: [f64; 4] = [1e-200, 1e-160, 1e160, 1e200];

/// A rational cubic of either kind (as points: finite, positive weights).
pub fn sample_bezier<E: Element>() -> RationalBezier<E> {
    RationalBezier::new(vec![
        DVec4::new(0.0, 0.0, 0.0, 1.0),
        DVec4::new(2.0, 0.5, 0.0, 2.0),
        DVec4::new(1.0, 2.0, 0.5, 0.5),
        DVec4::new(2.0, 3.0, 1.0, 1.0),
    ])
    .unwrap()
}

/// A rational quadratic B-spline of either kind with a double interior
/// knot.
pub fn sample_bspline<E: Element>() -> RationalBSpline<E> {
    let kv = KnotVector::new(2, vec![0., 0., 0., 1., 2., 2., 3., 3., 3.]).unwrap();
    RationalBSpline::new(
        kv,
        vec![
            DVec4::new(0.0, 0.0, 0.0, 1.0),
            DVec4::new(2.0, 0.5, 0.0, 2.0),
            DVec4::new(1.0, 2.0, 0.5, 0.5),
            DVec4::new(2.0, 3.0, 1.0, 1.0),
            DVec4::new(-1.0, 1.0, 2.0, 1.5),
            DVec4::new(0.5, -1.0, 1.0, 1.0),
        ],
    )
    .unwrap()
}
