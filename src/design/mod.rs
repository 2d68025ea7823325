//! Design constructions ([Pottmann & Farin 1995], §2, §3, §5): building
//! developables from the data a designer has — end generators and tangent
//! planes, boundary conics, a vertex and a curve, a space curve — rather
//! than from control planes.
//!
//! This layer uses every layer above it (projective, curve, developable,
//! surface) and nothing uses it.
//!
//! [Pottmann & Farin 1995]: https://doi.org/10.1016/0167-8396(94)00031-M

mod free;

pub use free::{cylinder, developable_from_traces, plane_from_traces, tangent_developable};
