//! Rational tensor-product B-spline surfaces: the point form of a
//! developable ([Pottmann & Farin 1995], §5, eq. 12; [notes](crate::math) §4).
//!
//! A developable given as a curve of planes converts to a rational
//! (2m − 2, 1) Bézier or B-spline surface whose t = const lines are the
//! generators ([`ToTensorProduct`]: the net is computed by the developable
//! layer, this layer wraps it). This module evaluates such surfaces (and any rational
//! tensor-product surface of degrees (p, q)):
//!
//! * [`RationalSurface`]: the control net of homogeneous points, its
//!   homogeneous and Cartesian partial derivatives, unit normal, Gaussian and
//!   mean curvature ([`CartesianPartials`]);
//! * batch evaluation on a parameter grid that evaluates the t-curves once
//!   per t and only blends along the generators;
//! * a triangle [`Mesh`] along the generators, written as OBJ;
//! * the scale-free developability defect of a ruled surface given by two
//!   rows, [`developability_defect`] ([notes](crate::math) §4: det[A, A′, B, B′] ≡ 0),
//!   and the test [`RationalSurface::is_developable`] of a surface ruled in
//!   either parameter ([`RationalSurface::transposed`] swaps them);
//! * the Cartesian form of the net as files store it, points and weights
//!   ([`RationalSurface::from_weighted`], [`RationalSurface::weights`],
//!   [`RationalSurface::cartesian_rows`]);
//! * the G⁰/G¹ contact of two surfaces along boundary curves,
//!   [`RationalSurface::contact_along`] ([`Edge`], [`EdgeContact`]).
//!
//! Everything is evaluated by the crate's de Boor kernels on the
//! homogeneous vectors, first along t (per control column), then along u;
//! no evaluation allocates.
//!
//! [Pottmann & Farin 1995]: https://doi.org/10.1016/0167-8396(94)00031-M

mod contact;
mod conversion;
mod curvature;
mod developability;
mod grid;
mod mesh;
mod partials;
mod rational_surface;
mod transpose;
mod weighted;

#[cfg(test)]
mod fixtures;

pub use contact::{Edge, EdgeContact};
pub use conversion::ToTensorProduct;
pub use developability::developability_defect;
pub use mesh::Mesh;
pub use partials::CartesianPartials;
pub use rational_surface::RationalSurface;

use glam::DVec4;

use crate::MAX_DEGREE;

/// The largest scratch table the evaluation needs: one vector per
/// (derivative order in t, control column in u), both at most
/// `MAX_DEGREE + 1`.
const TABLE: usize = (MAX_DEGREE + 1) * (MAX_DEGREE + 1);

/// Runs `f` on `len` zeroed vectors on the stack, in the smallest of three
/// fixed buffers that holds them (zeroing the largest costs far more than a
/// low-degree evaluation). `len` ≤ [`TABLE`] by the degree bound.
#[inline]
fn with_zeroed<R>(len: usize, f: impl FnOnce(&mut [DVec4]) -> R) -> R {
    debug_assert!(len <= TABLE, "scratch of {len} vectors exceeds {TABLE}");
    if len <= 8 {
        let mut buf = [DVec4::ZERO; 8];
        f(&mut buf[..len])
    } else if len <= MAX_DEGREE + 1 {
        let mut buf = [DVec4::ZERO; MAX_DEGREE + 1];
        f(&mut buf[..len])
    } else {
        let mut buf = [DVec4::ZERO; TABLE];
        f(&mut buf[..len])
    }
}
