//! Unrolling a developable given in dual form: the curve of its tangent
//! planes and two reference planes ([Pottmann & Farin 1995], §5 and
//! Remark 6.2).
//!
//! [Pottmann & Farin 1995]: https://doi.org/10.1016/0167-8396(94)00031-M

use super::{FlatPattern, UnrollOptions, unroll};
use crate::{Conversion, Error, Plane, ToTensorProduct};

/// The flat pattern of a developable given as a curve of planes U(t) with
/// its reference planes α and β: the (2m − 2, 1) patch between them
/// ([`ToTensorProduct::to_tensor_product_with`], converted even where it
/// holds its cuspidal edge, so that [`unroll`] refuses it with the
/// figures, or reports it when [`UnrollOptions::refuse_regression`] is
/// off), unrolled ([notes](crate::math) §5, §7).
///
/// ```text
/// U(t) = Σ Nᵢ(t)·Dᵢ*   ⟶   S(t, u) between α and β (eq. 12)   ⟶   unroll(S)
/// ```
///
/// Errors: those of the conversion and of [`unroll`].
///
/// ```
/// use developable::prelude::*;
/// use developable::unroll_developable;
/// use glam::DVec4;
/// // The planes touching the cylinder x² + y² = 4 over a quarter turn, from z = 0 to z = 3:
/// // a rectangle π × 3.
/// let w = std::f64::consts::FRAC_1_SQRT_2;
/// let u = DualBezier::new(vec![
///     DVec4::new(1.0, 0.0, 0.0, -2.0),
///     DVec4::new(w, w, 0.0, -2.0 * w),
///     DVec4::new(0.0, 1.0, 0.0, -2.0),
/// ]).unwrap();
/// let top = Plane::from_equation(0.0, 0.0, 1.0, -3.0).unwrap();
/// let flat = unroll_developable(&u, Plane::XY, top, &UnrollOptions::default()).unwrap();
/// let l = flat.boundary_lengths_flat().unwrap();
/// let pi = std::f64::consts::PI;
/// for (got, want) in l.iter().zip([pi, 3.0, pi, 3.0]) {
///     assert!((got - want).abs() < 1e-12 * want, "{l:?}");
/// }
/// assert!((flat.area_flat().unwrap() - 3.0 * pi).abs() < 1e-12 * 3.0 * pi);
/// ```
pub fn unroll_developable<C: ToTensorProduct>(
    curve: &C,
    alpha: Plane,
    beta: Plane,
    options: &UnrollOptions,
) -> Result<FlatPattern, Error> {
    let conversion = Conversion {
        allow_cuspidal_edge: true,
        ..Conversion::default()
    };
    unroll(
        &curve.to_tensor_product_with(alpha, beta, &conversion)?,
        options,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{DualBezier, UnrollDefect};
    use glam::DVec4;

    /// The osculating planes of the twisted cubic between x = −1 and x = 2
    /// hold its line of regression: refused by default, reported when
    /// allowed.
    #[test]
    fn a_patch_through_its_line_of_regression_is_refused_or_reported() {
        let u = DualBezier::new(vec![
            DVec4::new(0.0, 0.0, -1.0, 0.0),
            DVec4::new(0.0, 1.0, -1.0, 0.0),
            DVec4::new(-1.0, 2.0, -1.0, 0.0),
            DVec4::new(-3.0, 3.0, -1.0, 1.0),
        ])
        .unwrap();
        let alpha = Plane::from_equation(1.0, 0.0, 0.0, 1.0).unwrap();
        let beta = Plane::from_equation(1.0, 0.0, 0.0, -2.0).unwrap();
        let refused = unroll_developable(&u, alpha, beta, &UnrollOptions::default());
        assert!(
            matches!(
                refused,
                Err(Error::Unroll(UnrollDefect::ReachesRegression { .. }))
            ),
            "{refused:?}"
        );
        let allowed = UnrollOptions {
            refuse_regression: false,
            ..UnrollOptions::default()
        };
        let flat = unroll_developable(&u, alpha, beta, &allowed).unwrap();
        assert!(!flat.regression_contacts().is_empty());
    }
}
