//! Unrolling developables into flat patterns ([Pottmann & Farin 1995],
//! Remark 6.2; [notes](crate::math) §7): the planar map that keeps lengths,
//! angles and areas, with an isometry report measured independently of it.
//!
//! * [`unroll`] with [`UnrollOptions`]: integrates the flat ruling
//!   directions and the flat base row of a (p, 1) patch by Gauss
//!   collocation and gives a [`FlatPattern`];
//! * [`FlatPattern`]: the flat map of any surface point, boundary
//!   polylines and the outline, rulings, creases, contacts with the line of
//!   regression ([`RegressionContact`]), and the [`Isometry`] report.
//!
//! This layer uses the projective, curve and surface layers; the design
//! layer does not use it.
//!
//! [Pottmann & Farin 1995]: https://doi.org/10.1016/0167-8396(94)00031-M

mod drawing;
mod dual;
mod isometry;
mod options;
mod pattern;
mod quadrature;
mod strip;

pub use dual::unroll_developable;
pub use isometry::Isometry;
pub use options::UnrollOptions;
pub use pattern::{FlatPattern, RegressionContact, unroll};
