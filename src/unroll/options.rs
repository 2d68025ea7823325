//! The options of [`unroll`](crate::unroll).

use crate::{Argument, Error};

/// The options of [`unroll`](crate::unroll) ([notes](crate::math) §7;
/// [Pottmann & Farin 1995], Remark 6.2). Every tolerance is scale-free:
///
/// ```text
/// developability:  δ̃ ≤ developability_tolerance        (δ̃ of RationalSurface::is_developable)
/// integration:     |error of the flat map| ≤ tolerance · size
/// polylines:       |chord − flat curve| ≤ chord_tolerance · size
/// ```
///
/// with size the diagonal of the bounding box of the two rows (sampled at
/// nine points per span). Defaults: 1e-9, 1e-13, 1e-6, ten rulings per
/// span, no best effort, regression contact refused.
///
/// ```
/// use developable::UnrollOptions;
/// let o = UnrollOptions::new();
/// assert_eq!((o.developability_tolerance, o.tolerance, o.chord_tolerance), (1e-9, 1e-13, 1e-6));
/// assert_eq!(o.rulings_per_span, 10);
/// assert!(!o.best_effort && o.refuse_regression);
/// assert_eq!(o, UnrollOptions::default());
/// ```
///
/// [Pottmann & Farin 1995]: https://doi.org/10.1016/0167-8396(94)00031-M
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct UnrollOptions {
    /// The largest developability defect δ̃ accepted (that of
    /// [`RationalSurface::is_developable`](crate::RationalSurface::is_developable),
    /// dimensionless). Default 1e-9: exact constructions sit at 1e-16 …
    /// 1e-14, skew ruled surfaces at 0.1 … 0.5.
    pub developability_tolerance: f64,
    /// Unroll a surface whose defect exceeds the tolerance anyway (the
    /// isometry report then shows the distortion). Default `false`.
    pub best_effort: bool,
    /// Refuse a patch that reaches its line of regression (a ruling whose
    /// point of regression lies at u ∈ [0, 1], where the surface folds
    /// back), with [`UnrollDefect::ReachesRegression`](crate::UnrollDefect::ReachesRegression).
    /// When `false` the pattern is computed (each ruling passes through its
    /// point of regression as a straight segment) and the contact reported
    /// by [`FlatPattern::regression_contacts`](crate::FlatPattern::regression_contacts).
    /// A cone's apex row is not a contact. Default `true`.
    pub refuse_regression: bool,
    /// The integration tolerance relative to the part size, at least 1e-15.
    /// Default 1e-13.
    pub tolerance: f64,
    /// The chord tolerance of polylines relative to the part size,
    /// positive. Default 1e-6.
    pub chord_tolerance: f64,
    /// The rulings drawn per span by
    /// [`FlatPattern::rulings`](crate::FlatPattern::rulings), besides the
    /// creases. Default 10.
    pub rulings_per_span: usize,
}

impl UnrollOptions {
    /// The default options (see the type).
    ///
    /// ```
    /// use developable::UnrollOptions;
    /// let o = UnrollOptions { best_effort: true, ..UnrollOptions::new() };
    /// assert!(o.best_effort && o.tolerance == 1e-13);
    /// ```
    #[must_use]
    pub const fn new() -> UnrollOptions {
        UnrollOptions {
            developability_tolerance: 1e-9,
            best_effort: false,
            refuse_regression: true,
            tolerance: 1e-13,
            chord_tolerance: 1e-6,
            rulings_per_span: 10,
        }
    }

    /// [`Error::InvalidArgument`] ([`Argument::Tolerance`]) for a tolerance
    /// that is NaN, infinite, negative, an integration tolerance below
    /// 1e-15 or a chord tolerance of zero.
    pub(super) fn check(&self) -> Result<(), Error> {
        let bad = |value: f64| Error::InvalidArgument {
            what: Argument::Tolerance,
            value,
        };
        let d = self.developability_tolerance;
        if !(d >= 0.0 && d.is_finite()) {
            return Err(bad(d));
        }
        if !(self.tolerance >= 1e-15 && self.tolerance.is_finite()) {
            return Err(bad(self.tolerance));
        }
        if !(self.chord_tolerance > 0.0 && self.chord_tolerance.is_finite()) {
            return Err(bad(self.chord_tolerance));
        }
        Ok(())
    }
}

impl Default for UnrollOptions {
    fn default() -> Self {
        UnrollOptions::new()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_tolerances_are_refused() {
        assert!(UnrollOptions::new().check().is_ok());
        for o in [
            UnrollOptions {
                tolerance: 1e-16,
                ..UnrollOptions::new()
            },
            UnrollOptions {
                tolerance: f64::NAN,
                ..UnrollOptions::new()
            },
            UnrollOptions {
                chord_tolerance: 0.0,
                ..UnrollOptions::new()
            },
            UnrollOptions {
                developability_tolerance: -1.0,
                ..UnrollOptions::new()
            },
            UnrollOptions {
                developability_tolerance: f64::INFINITY,
                ..UnrollOptions::new()
            },
        ] {
            assert!(matches!(
                o.check(),
                Err(Error::InvalidArgument {
                    what: Argument::Tolerance,
                    ..
                })
            ));
        }
    }
}
