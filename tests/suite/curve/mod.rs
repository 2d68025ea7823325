//! Rational curves of points and of planes (`src/curve`), run for both
//! element kinds on random rational Bézier and B-spline curves of degrees
//! 1–5 with clamped and unclamped knot vectors, on analytic fixtures, and
//! on bad and arbitrary input:
//!
//! * `basis`: de Casteljau equals the Bernstein sum, de Boor equals the
//!   Cox–de Boor basis sum, partition of unity and local support;
//! * `rewrites`: shape-preserving rewrites leave the curve unchanged up to
//!   one common factor: subdivision (`split`, `segment`), knot insertion,
//!   refinement, degree elevation, Bézier extraction, clamping, reversal,
//!   reparameterization;
//! * `derivatives`: derivatives against central finite differences, and the
//!   de Casteljau / de Boor levels (penultimate step spans the tangent /
//!   generator);
//! * `aliases`: the point-curve and plane-curve names of the generic
//!   tangent and osculant (`tangent_line`, `osculating_plane`,
//!   `generator`, `regression_point`) return exactly what the generic
//!   methods return;
//! * `frames`: frame elements ↔ weights round trips;
//! * `invariance`: projective invariance (map then evaluate = evaluate then
//!   map);
//! * `roots`: the projective variation-diminishing bound for `roots` and
//!   `sign_changes`, and that reported roots are roots;
//! * `conics`: osculating conics (points) and osculating quadratic cones
//!   (planes): second-order contact at the level of homogeneous vectors,
//!   and the Cartesian position, tangent and curvature for point curves;
//! * `fixtures`: known values and closed forms (The NURBS Book, circles,
//!   the twisted cubic and a projective image of it, curvature and torsion
//!   against finite differences, a quarter circle from its frames);
//! * `robustness`: every constructor and evaluator of knot vectors and
//!   curves rejects bad input with an `Err`, never a panic, and the
//!   documented scale-free tests hold at extreme scales;
//! * `arbitrary_input`: arbitrary `f64` input into every public constructor
//!   and evaluator: no panic, no silent NaN.
//!
//! Each group of properties ends with negative controls where a check could
//! pass vacuously: the checks above can fail.

mod aliases;
mod arbitrary_input;
mod basis;
mod blossom;
mod conics;
mod derivatives;
mod fixtures;
mod frames;
mod invariance;
mod joins;
mod osculating;
mod rewrites;
mod robustness;
mod roots;

use developable::{BezierCurve, RationalCurve};
use glam::DVec4;
use proptest::test_runner::TestCaseError;

/// Tolerance (relative to the curves' scale) for "the rewritten curve is the
/// same curve". Every rewrite here is a short chain of affine combinations
/// of the control vectors; inside a span the combinations are convex, and
/// blossoming at knots outside the span extrapolates by factors bounded by
/// the ratio support/span (≤ 6·4 for the test knot vectors). The rounding
/// error is then at most about 1e3·m·ε·scale ≈ 1e-12·scale; 1e-10 leaves a
/// margin of 100 while any real mistake (a wrong knot, a wrong weight) moves
/// the curve by O(scale).
const TOL_SAME: f64 = 1e-10;

/// Tolerance (relative to the scale) for two evaluations of the same
/// polynomial by two stable algorithms (de Casteljau vs the explicit
/// Bernstein sum, de Boor vs the Cox–de Boor sum): both make relative
/// errors of a few m·ε in ≤ 6 terms of size ≤ scale, so 1e-13 ≈ 450·ε.
const TOL_EVAL: f64 = 1e-13;

// ---------------------------------------------------------------------------
// Negative controls: the checks can fail
// ---------------------------------------------------------------------------

/// Whether a check failed (rather than passed or rejected its input).
fn is_failure(r: Result<(), TestCaseError>) -> bool {
    matches!(r, Err(TestCaseError::Fail(_)))
}

/// A Bézier curve whose derivative of one order (the second field) is off
/// by a relative 1e-6: the negative control of the derivative checks.
struct SkewedDerivative(BezierCurve, usize);

impl RationalCurve for SkewedDerivative {
    type Element = developable::Point;
    fn degree(&self) -> usize {
        self.0.degree()
    }
    fn domain(&self) -> (f64, f64) {
        self.0.domain()
    }
    fn control_vectors(&self) -> &[DVec4] {
        self.0.control_vectors()
    }
    fn derivatives_into(&self, t: f64, out: &mut [DVec4]) -> Result<(), developable::Error> {
        self.0.derivatives_into(t, out)?;
        if let Some(d) = out.get_mut(self.1) {
            *d *= 1.0 + 1e-6;
        }
        Ok(())
    }
    fn level_into(&self, t: f64, r: usize, out: &mut [DVec4]) -> Result<usize, developable::Error> {
        self.0.level_into(t, r, out)
    }
    fn visit_bezier_pieces(&self, visit: &mut dyn FnMut(f64, f64, &[DVec4])) {
        self.0.visit_bezier_pieces(visit)
    }
}
