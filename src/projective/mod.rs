//! Homogeneous projective geometry in P³: points, planes, lines and
//! projective maps ([Pottmann & Farin 1995], §2; conventions in [notes](crate::math) §1).
//!
//! [Pottmann & Farin 1995]: https://doi.org/10.1016/0167-8396(94)00031-M

mod element;
mod line;
mod plane;
mod point;
mod projective_eq;
mod projectivity;
mod tolerance;
mod wedge;

pub use element::Element;
pub(crate) use element::sealed::Sealed;
pub use line::Line;
pub use plane::Plane;
pub use point::Point;
pub use projectivity::Projectivity;
pub use tolerance::{DEPENDENCE_TOLERANCE, INCIDENCE_TOLERANCE, projective_distance};
pub use wedge::{wedge, wedge_homogeneous};

pub(crate) use projective_eq::{DEFAULT_EPSILON, equal_up_to_factor};
pub(crate) use tolerance::{is_negligible, rescaled, taming_factor};
pub(crate) use wedge::wedge_vectors;

/// Wraps a vector known to be finite and non-zero (a curve's control vector).
pub(crate) fn wrap<E: Element>(v: glam::DVec4) -> E {
    debug_assert!(
        v.is_finite() && v != glam::DVec4::ZERO,
        "wrap: invalid vector {v}"
    );
    <E as element::sealed::Sealed>::wrap(v)
}
