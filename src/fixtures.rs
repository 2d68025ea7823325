//! Shared fixtures of the unit tests (compiled for tests only).

use glam::{DVec3, DVec4};

use crate::{BezierCurve, DualBezier, RationalSurface};

/// The osculating planes of the twisted cubic c(t) = (t, t², t³) on [0, 1]
/// as a dual cubic: its point of regression at t is c(t), its generator
/// the tangent c + s·c′.
pub(crate) fn twisted_cubic_planes() -> DualBezier {
    DualBezier::new(vec![
        DVec4::new(0.0, 0.0, -1.0, 0.0),
        DVec4::new(0.0, 1.0, -1.0, 0.0),
        DVec4::new(-1.0, 2.0, -1.0, 0.0),
        DVec4::new(-3.0, 3.0, -1.0, 1.0),
    ])
    .expect("valid control planes")
}

/// A rational cubic space curve with weights 1, 2, ½, 1.
pub(crate) fn rational_cubic() -> BezierCurve {
    BezierCurve::from_weighted(
        &[
            DVec3::ZERO,
            DVec3::X,
            DVec3::new(2.0, 1.0, 0.0),
            DVec3::new(2.0, 3.0, 1.0),
        ],
        &[1.0, 2.0, 0.5, 1.0],
    )
    .expect("valid control points")
}

/// A quarter of the cylinder x² + y² = 4 from z = 0 to z = 3, as a (2, 1)
/// rational Bézier patch (middle weight √½).
pub(crate) fn quarter_cylinder() -> RationalSurface {
    let w = std::f64::consts::FRAC_1_SQRT_2;
    let col = |x: f64, y: f64, c: f64| {
        vec![
            DVec4::new(c * x, c * y, 0.0, c),
            DVec4::new(c * x, c * y, 3.0 * c, c),
        ]
    };
    RationalSurface::from_bezier_net(vec![
        col(2.0, 0.0, 1.0),
        col(2.0, 2.0, w),
        col(0.0, 2.0, 1.0),
    ])
    .expect("valid net")
}
