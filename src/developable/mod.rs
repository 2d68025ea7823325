//! Developable surfaces as dual curves of planes ([Pottmann & Farin 1995],
//! §4–5; [notes](crate::math) §3–4).
//!
//! A developable is a [`DualBezier`](crate::DualBezier) or
//! [`DualBSpline`](crate::DualBSpline): the family of its tangent planes.
//! The curve machinery gives tangent planes, generators, points of
//! regression and osculating quadratic cones; this module adds what is
//! specific to surfaces: the orientation of control planes, default frame
//! planes, the line of regression, the classification, planar sections,
//! the two-view design helper, the convexity criterion, the net of the
//! tensor-product patch between two reference planes with its checks (base
//! points, infinity, cuspidal edges; the surface layer wraps it into a
//! `RationalSurface`), and the same products for point curves (cones,
//! osculating developables).
//!
//! [Pottmann & Farin 1995]: https://doi.org/10.1016/0167-8396(94)00031-M

mod classify;
mod convexity;
mod default_frames;
mod orient;
mod patch;
mod plane_curve;
mod point_developables;
mod products;
mod section;
pub(crate) mod svd;

pub(crate) use classify::classify;
pub(crate) use convexity::convexity_criterion;
pub(crate) use patch::cuspidal_in;
pub(crate) use products::{Piece, common_factor, section_vectors};

pub use classify::{CLASSIFICATION_TOLERANCE, Classification, DevelopableKind};
pub use default_frames::{Bisector, FrameChoice, default_frame_planes};
pub use orient::{Orientation, orient_planes};
pub use patch::Conversion;
pub(crate) use patch::{PatchNet, patch_net};
pub use plane_curve::PlaneCurve;
pub use point_developables::PointCurveDevelopables;
pub use section::two_view_traces;
pub use section::{SectionLines, TwoViewTraces};
