//! Developables in dual form (`src/developable`, `docs/math.md` §3–5, Pottmann &
//! Farin 1995 §4–5):
//!
//! * `properties`: random dual Bézier and dual B-spline curves of degree
//!   2–5 built from random control planes and frame planes on their legs
//!   (`from_frames`): the dual variation-diminishing bound, the line of
//!   regression as a curve equals the points of regression, planar
//!   sections;
//! * `conversion`: the tensor-product conversion of such random
//!   developables (developable, on the tangent planes, bounded by the
//!   reference planes, generators as u-lines, row ratio, projective maps,
//!   per-span conversion);
//! * `cuspidal`: `cuspidal_intervals` of such random developables against
//!   an independent Cartesian oracle (the point of regression between the
//!   generator's points on α and β), and its agreement with the
//!   conversion's `CuspidalEdge` error;
//! * `fixtures`: analytic developables — the tangent surface of the twisted
//!   cubic, right circular cones and cylinders (classification, line of
//!   regression, exact conversion), a cylinder perturbed by 1e-9;
//! * `joins_and_frames`: G¹ joins (`g1_continuation`), G² by splitting,
//!   `geometric_continuity`, the two-view helper, default frame planes and
//!   the convexity criterion;
//! * `one_span`: a dual Bézier curve and the one-span dual B-spline
//!   `from_bezier` give the same sections, line of regression, cuspidal
//!   intervals and conversion, bit for bit;
//! * `point_curves`: the developables of random curves of points — the
//!   projecting cone from a point and the osculating developable — against
//!   the curve's tangent lines, osculating planes and points;
//! * `robustness`: every error path of the developable API (degree,
//!   reference planes, generator jumps, ratios, frames) and extreme sizes.
//!
//! Tolerances are scale-free and stated with their reason. In the
//! properties, samples where a computed value is the difference of much
//! larger terms (near a base point, near the line of regression, near
//! infinity) are skipped; a case where too few samples remain is assumed
//! away.

mod conversion;
mod cuspidal;
mod fixtures;
mod joins_and_frames;
mod one_span;
mod point_curves;
mod properties;
mod robustness;

use developable::{Plane, RationalSurface};
use glam::DVec4;
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;

use crate::support::*;

/// Cases per developable property (passed explicitly to
/// [`config_with_rejects`]): the suite must stay well under two minutes on
/// two cores.
const DEVELOPABLE_CASES: u32 = 256;

/// Scale-free incidence tolerance of a surface point and a plane. The
/// values are computed from wedges of control planes with ≲ 20 rounding
/// steps of relative size ε = 2.2e-16 each, on samples whose size is at
/// least 1e-3 of the bound of their terms (see [`usable`]): ≲ 1e-11.
const INCIDENCE: f64 = 1e-10;

/// Whether a computed value is well-conditioned enough to be compared
/// with a relative tolerance: its size is at least `1e-3` of the bound
/// `scale` of the terms it is summed from, so cancellation costs at most
/// three digits.
fn usable(value: DVec4, scale: f64) -> bool {
    value.length() >= 1e-3 * scale
}

/// The bound of the homogeneous points of a converted surface: every
/// control point `P_k`(γ) is an average of wedges Bᵢ ∧ Bⱼ₊₁ ∧ γ (the
/// binomial weights of eq. 11 sum to one), each at most ‖B‖²·‖γ‖; the
/// B-spline rows are divided by the span length h.
fn point_scale<D: Developable>(c: &D, alpha: Plane, beta: Plane) -> f64 {
    let h_min = spans(c)
        .iter()
        .map(|(a, b)| b - a)
        .fold(f64::INFINITY, f64::min);
    let gamma = alpha
        .homogeneous()
        .length()
        .max(beta.homogeneous().length());
    c.scale().powi(2) * gamma / h_min.min(1.0)
}

/// The patch between two reference planes built from the seeds (see
/// [`reference_planes`]), with the two assumptions every conversion
/// property makes. Any conversion error other than the assumed-away ones
/// fails.
fn patch<D: Developable>(
    c: &D,
    seeds: &ReferenceSeeds,
) -> Result<(Plane, Plane, RationalSurface), TestCaseError> {
    let planes = reference_planes(c, seeds);
    // Assumption 1: the generators have a common transversal direction
    // (cosine ≥ 0.1 with all of them) and the middle one is finite. When
    // the generators turn by about a half-turn or more, every plane is
    // parallel to some generator, so no pair of reference planes bounds a
    // finite patch; random control planes produce that often (about half
    // the samples).
    prop_assume!(planes.is_some(), "no plane across all generators");
    let (alpha, beta) = planes.unwrap();
    let converted = c.convert(alpha, beta, 1.0);
    // Assumption 2: planes across all sampled generators give finite
    // sections; should a section still reach infinity (a generator between
    // the samples) or pass through a generator, the conversion is right to
    // refuse it — those errors have their own tests in
    // `developable::robustness`.
    prop_assume!(
        !matches!(&converted, Err(e) if is_reference_rejection(e)),
        "reference planes rejected for a geometric reason: {:?}",
        converted
    );
    let s = converted.map_err(|e| fail(format!("conversion failed: {e}")))?;
    Ok((alpha, beta, s))
}

/// Assumes away a case where fewer than a quarter of the samples were
/// usable (well-conditioned): the property would be checked on too little.
fn enough(checked: usize, total: usize, what: &str) -> Result<(), TestCaseError> {
    let msg = format!("{what}: only {checked} of {total} samples well-conditioned");
    prop_assume!(4 * checked >= total, "{}", msg);
    Ok(())
}
