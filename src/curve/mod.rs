//! Rational Bézier and B-spline curves whose elements are points or planes
//! ([Pottmann & Farin 1995], §3; [notes](crate::math) §2).
//!
//! One implementation serves both kinds: the kernels in `kernel` run on raw
//! homogeneous vectors, and [`RationalCurve`] provides evaluation, levels,
//! frames and the variation-diminishing tools for every curve. What only
//! makes sense for one kind lives in [`PointCurve`] and [`PlaneCurve`].
//!
//! [Pottmann & Farin 1995]: https://doi.org/10.1016/0167-8396(94)00031-M

mod bezier;
mod blossom;
mod bspline;
mod closed;
mod conic;
mod continuity;
mod curve_eq;
mod ellipse;
mod form;
mod frame_elements;
mod joins;
mod kernel;
mod knots;
mod osculating;
mod point_curve;
mod rational_curve;
mod roots;

pub use bezier::{BezierCurve, DualBezier, RationalBezier};
pub use bspline::{BSplineCurve, BezierSegment, DualBSpline, RationalBSpline};
pub use closed::is_closed;
pub use continuity::{Continuity, geometric_continuity};
pub use form::CurveForm;
pub use joins::{
    G2Continuation, MAX_CONTACT_ORDER, OsculantContact, contact_order, osculant_contact,
};
pub use kernel::{Level, MAX_DEGREE, bernstein};
pub use knots::KnotVector;
pub use osculating::OsculatingConics;
pub use point_curve::PointCurve;
pub use rational_curve::RationalCurve;

pub(crate) use blossom::{
    check_arguments as check_blossom_arguments, penultimate_polar, span_of_arguments,
};
pub(crate) use bspline::assemble_pieces;
pub(crate) use kernel::binomial;
pub(crate) use kernel::{bspline_derivatives, de_boor_steps, with_copy};
pub(crate) use point_curve::cartesian_from_homogeneous;
pub(crate) use roots::bernstein_roots;

use crate::error::Counted;
use glam::{DVec3, DVec4};

use crate::Error;

/// The homogeneous vectors (ωᵢ·pᵢ, ωᵢ) of weighted Cartesian points.
fn weighted_vectors(points: &[DVec3], weights: &[f64]) -> Result<Vec<DVec4>, Error> {
    if points.len() != weights.len() {
        return Err(Error::Count {
            what: Counted::Weights,
            expected: points.len(),
            found: weights.len(),
        });
    }
    points
        .iter()
        .zip(weights)
        .enumerate()
        .map(|(i, (p, &w))| {
            crate::error::check_finite(p.extend(w), i)?;
            let v = (*p * w).extend(w);
            crate::error::check_homogeneous(v, i)?;
            Ok(v)
        })
        .collect()
}

/// Checks a level index r ≤ m and an output buffer for its m − r + 1
/// vectors; returns that length.
fn check_level(degree: usize, r: usize, buffer: usize) -> Result<usize, Error> {
    if r > degree {
        return Err(Error::LevelOutOfRange { level: r, degree });
    }
    let len = degree - r + 1;
    if buffer < len {
        return Err(Error::BufferLength {
            expected: len,
            found: buffer,
        });
    }
    Ok(len)
}

/// Errors with the first non-finite coordinate of computed values (an
/// overflowing derivative, say): never return ∞ or NaN as a value.
fn check_finite_values(values: &[DVec4]) -> Result<(), Error> {
    for (index, v) in values.iter().enumerate() {
        crate::error::check_finite(*v, index)?;
    }
    Ok(())
}

/// The images of control vectors under a projective map, after dividing
/// them all by `scale` (a common factor, so the curve is unchanged) when it
/// lies outside [1e-100, 1e100].
fn map_control<E: crate::Element>(
    control: &[DVec4],
    scale: f64,
    map: &crate::Projectivity,
) -> Vec<DVec4> {
    // Exactly M·Dᵢ while the vectors are of moderate size; one common
    // factor otherwise, so that the images cannot overflow.
    let s = crate::projective::taming_factor(scale);
    control.iter().map(|v| E::map_vector(map, *v / s)).collect()
}

/// The value at s of the Bézier polynomial with the given raw control
/// vectors (de Casteljau on a stack copy; the vectors may be zero).
pub(crate) fn bezier_value(control: &[DVec4], s: f64) -> DVec4 {
    let n = control.len();
    kernel::with_copy(control, |pts| {
        kernel::de_casteljau_steps(pts, n - 1, |_| s);
        pts[0]
    })
}
