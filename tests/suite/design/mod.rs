//! The design constructions (`src/design/`): one module per construction.
//!
//! * `direct`: the (2, 1) patch from first-order Hermite data (§5, Fig. 8–10);
//! * `reduce`: lower degree for reference planes through generators or
//!   tangent planes (§5);
//! * `trim`: trimmed (N, 1) patches with non-planar boundaries (§5);
//! * `class3`: conics on class-3 developables and the cubic developable
//!   through two conics (§5, eq. 14–16);
//! * `envelope`: the developable connecting two curves, traced (§6);
//! * `envelope_jet`: its second-order data, cusps and convex start (§6);
//! * `hermite_g2`: second-order Hermite interpolation by class-3 dual
//!   cubics, the (4, 1) G² B-spline (§6);
//! * `free`: the developables duality gives for free (§2).

mod class3;
mod connect;
mod direct;
mod envelope;
mod envelope_jet;
mod free;
mod hermite;
mod hermite_g2;
mod reduce;
mod trim;

use developable::RationalSurface;
use glam::DVec3;

/// The rounding floor of the developability defect relative to the size
/// of the boundaries: the corner points come from intersections with an
/// absolute error ≈ ε·(distance from the origin), so a boundary conic of
/// relative size ρ (see [`spread`]) has tangents off by ≈ ε/ρ.
pub(crate) const ROUNDING: f64 = 1e-14;

/// The conditioning ρ of the boundaries: for the worse of the two, the
/// diameter of its Cartesian control points over max(1, their distance
/// from the origin) (a small conic far out: its corner points carry an
/// absolute error ≈ ε·distance), times its flatness ‖(P₁ − P₀) × (P₂ − P₀)‖
/// / diameter² (a nearly straight arc: its tangents are ill-defined), both
/// at most 1.
pub(crate) fn spread(s: &RationalSurface) -> f64 {
    let rows = s.cartesian_rows();
    let mut worst = f64::INFINITY;
    for j in 0..2 {
        let p: Vec<DVec3> = rows.iter().map(|r| r[j].unwrap()).collect();
        let size = p.iter().map(|x| x.length()).fold(1.0f64, f64::max);
        let d = (p[0] - p[1])
            .length()
            .max((p[1] - p[2]).length())
            .max((p[0] - p[2]).length());
        let flat = (p[1] - p[0]).cross(p[2] - p[0]).length() / (d * d);
        worst = worst.min((d / size).min(1.0) * flat.min(1.0));
    }
    worst
}
