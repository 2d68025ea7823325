//! Exchange files: STEP AP214 and IGES 5.3 for surfaces, STL meshes, and
//! DXF R12 and SVG drawings of flat patterns (layers CUT, BEND, RULING,
//! LABEL), written by short writers of our own
//! ([notes on exchange files](crate::exchange)).
//!
//! * [`exchange_net`]: the net the files hold — clamped knots and positive
//!   weights, by knot insertion where a converted developable
//!   ([Pottmann & Farin 1995], §5, eq. 12) has weights of either sign;
//! * [`write_step`] / [`read_step`] ([`StepOptions`]): one `ADVANCED_FACE`
//!   per surface with its B-spline boundary, in an `OPEN_SHELL` of a
//!   `SHELL_BASED_SURFACE_MODEL` with the product chain and millimetre units;
//!   the reader reads back that subset bit for bit;
//! * [`write_iges`] ([`IgesOptions`]): entity 128 per surface, 80-column
//!   records; [`write_iges_with_curves`] adds entity 126 per curve;
//! * [`Mesh::write_stl_binary`](crate::Mesh::write_stl_binary) and
//!   [`Mesh::write_stl_ascii`](crate::Mesh::write_stl_ascii);
//! * [`Drawing`] (polylines by [`Layer`], labels) and its writers
//!   [`write_dxf`] and [`write_svg`].
//!
//! Numbers are written as shortest round-trip decimals, so a reader that
//! parses correctly rounded (`OpenCASCADE`, ezdxf, Rust, Python) gets the
//! exact f64 figures back; STL alone stores f32.
//!
//! This layer uses the projective, curve and surface layers; the unroll
//! layer uses its drawings.
//!
//! [Pottmann & Farin 1995]: https://doi.org/10.1016/0167-8396(94)00031-M

mod drawing;
mod iges;
mod number;
mod prepare;
mod step;
mod stl;

pub use drawing::{Drawing, Label, Layer, Polyline, write_dxf, write_svg};
pub use iges::{IgesOptions, write_iges, write_iges_with_curves};
pub use prepare::{MAX_WEIGHT_REFINEMENTS, exchange_net};
pub use step::{StepOptions, read_step, write_step};
