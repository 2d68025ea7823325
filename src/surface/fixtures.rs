//! Exact analytic surfaces for the unit tests of this module.

use std::f64::consts::FRAC_1_SQRT_2;

use glam::DVec4;

use super::RationalSurface;
use crate::KnotVector;

/// The homogeneous vector (c·x, c·y, c·z, c) of (x, y, z) with weight c.
fn weighted(x: f64, y: f64, z: f64, c: f64) -> DVec4 {
    DVec4::new(c * x, c * y, c * z, c)
}

/// The quarter circle of radius 1 from (1, 0) to (0, 1) as a rational
/// quadratic: control points and weights.
const QUARTER: [(f64, f64, f64); 3] = [(1.0, 0.0, 1.0), (1.0, 1.0, FRAC_1_SQRT_2), (0.0, 1.0, 1.0)];

/// A quarter of the cylinder x² + y² = r², 0 ≤ z ≤ h: degrees (2, 1).
pub(super) fn cylinder(r: f64, h: f64) -> RationalSurface {
    let rows = QUARTER
        .iter()
        .map(|&(x, y, c)| vec![weighted(r * x, r * y, 0.0, c), weighted(r * x, r * y, h, c)])
        .collect();
    RationalSurface::from_bezier_net(rows).unwrap()
}

/// A quarter of the frustum between the circle of radius r at z = 0 and
/// the circle of radius r/2 at z = h (the cone with apex (0, 0, 2h)):
/// degrees (2, 1).
pub(super) fn cone(r: f64, h: f64) -> RationalSurface {
    let rows = QUARTER
        .iter()
        .map(|&(x, y, c)| {
            vec![
                weighted(r * x, r * y, 0.0, c),
                weighted(0.5 * r * x, 0.5 * r * y, h, c),
            ]
        })
        .collect();
    RationalSurface::from_bezier_net(rows).unwrap()
}

/// A quarter of the cone z² = x² + y², 0 ≤ z ≤ 1, from its apex (the row
/// u = 0) to the unit circle at z = 1: degrees (2, 1).
pub(super) fn cone_to_apex() -> RationalSurface {
    let rows = QUARTER
        .iter()
        .map(|&(x, y, c)| vec![weighted(0.0, 0.0, 0.0, c), weighted(x, y, 1.0, c)])
        .collect();
    RationalSurface::from_bezier_net(rows).unwrap()
}

/// The hyperbolic paraboloid z = xy over [x0, x1] × [y0, y1] as a bilinear
/// patch, S(t, u) = (x(t), y(u), x·y).
pub(super) fn saddle((x0, x1): (f64, f64), (y0, y1): (f64, f64)) -> RationalSurface {
    let p = |x: f64, y: f64| DVec4::new(x, y, x * y, 1.0);
    RationalSurface::from_bezier_net(vec![vec![p(x0, y0), p(x0, y1)], vec![p(x1, y0), p(x1, y1)]])
        .unwrap()
}

/// The octant x, y, z ≥ 0 of the sphere of radius r as the (2, 2) surface
/// of revolution of the meridian quarter circle (t: equator → pole) about
/// the z-axis (u: from the xz- to the yz-plane): `P_ij` = wᵢwⱼ·(rᵢ·cⱼ, zᵢ, 1).
/// The row t = 1 collapses to the pole.
pub(super) fn sphere_octant(r: f64) -> RationalSurface {
    let rows = QUARTER
        .iter()
        .map(|&(radius, z, wi)| {
            QUARTER
                .iter()
                .map(|&(cx, cy, wj)| weighted(r * radius * cx, r * radius * cy, r * z, wi * wj))
                .collect()
        })
        .collect();
    RationalSurface::from_bezier_net(rows).unwrap()
}

/// The tangent surface S = c + u·c′ of the twisted cubic c = (t, t², t³)
/// ([notes](crate::math) §5): rows c and c + c′ in Bézier form, degrees (3, 1). The
/// row u = 0 is its line of regression (singular).
pub(super) fn tangent_surface() -> RationalSurface {
    let p = |x: f64, y: f64, z: f64| DVec4::new(x, y, z, 1.0);
    let third = 1.0 / 3.0;
    RationalSurface::from_bezier_net(vec![
        vec![p(0.0, 0.0, 0.0), p(1.0, 0.0, 0.0)],
        vec![p(third, 0.0, 0.0), p(4.0 * third, 2.0 * third, 0.0)],
        vec![p(2.0 * third, third, 0.0), p(5.0 * third, 5.0 * third, 1.0)],
        vec![p(1.0, 1.0, 1.0), p(2.0, 3.0, 4.0)],
    ])
    .unwrap()
}

/// A general NURBS surface: degrees (3, 2), clamped non-uniform t-knots
/// (interior 0.3, 0.7), unclamped u-knots with domain [0, 1] (interior
/// 0.4), positive non-constant weights, 6 × 4 control points.
pub(super) fn general() -> RationalSurface {
    let kt = KnotVector::new(3, vec![0., 0., 0., 0., 0.3, 0.7, 1., 1., 1., 1.]).unwrap();
    let ku = KnotVector::new(2, vec![-1., -0.5, 0., 0.4, 1., 1.5, 2.]).unwrap();
    let rows = (0..6)
        .map(|i| {
            (0..4)
                .map(|j| {
                    let (fi, fj) = (i as f64, j as f64);
                    let w = 1.0 + 0.3 * (1.7 * fi + 0.9 * fj).sin();
                    weighted(
                        fi + 0.3 * fj.sin(),
                        fj + 0.2 * fi * fi,
                        0.5 * (fi + fj).cos(),
                        w,
                    )
                })
                .collect()
        })
        .collect();
    RationalSurface::new(kt, ku, rows).unwrap()
}

/// A bilinear patch whose weight 1 − 2u changes sign: S = (t, −u/(1 − 2u), 0)
/// passes through infinity at u = 1/2.
pub(super) fn through_infinity() -> RationalSurface {
    RationalSurface::from_bezier_net(vec![
        vec![DVec4::W, -DVec4::new(0.0, 1.0, 0.0, 1.0)],
        vec![
            DVec4::new(1.0, 0.0, 0.0, 1.0),
            -DVec4::new(1.0, 1.0, 0.0, 1.0),
        ],
    ])
    .unwrap()
}

/// A surface of u-degree 1 with three control columns (u-knots 0, 0, ½,
/// 1, 1): the lines (t, 0, 0), (t, 1, 0), (t, 2, t). The first strip is
/// planar, the second a hyperbolic paraboloid.
pub(super) fn strips() -> RationalSurface {
    let ku = KnotVector::new(1, vec![0., 0., 0.5, 1., 1.]).unwrap();
    let p = |x: f64, y: f64, z: f64| DVec4::new(x, y, z, 1.0);
    RationalSurface::new(
        KnotVector::bezier(1).unwrap(),
        ku,
        vec![
            vec![p(0.0, 0.0, 0.0), p(0.0, 1.0, 0.0), p(0.0, 2.0, 0.0)],
            vec![p(1.0, 0.0, 0.0), p(1.0, 1.0, 0.0), p(1.0, 2.0, 1.0)],
        ],
    )
    .unwrap()
}
