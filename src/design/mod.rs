//! Design constructions ([Pottmann & Farin 1995], §2, §3, §5): building
//! developables from the data a designer has — end generators and tangent
//! planes, boundary conics, a vertex and a curve, a space curve — rather
//! than from control planes.
//!
//! This layer uses every layer above it (projective, curve, developable,
//! surface) and nothing uses it.
//!
//! [Pottmann & Farin 1995]: https://doi.org/10.1016/0167-8396(94)00031-M

mod cap;
mod class3;
mod connect;
mod cusp_jet;
mod direct;
mod envelope;
mod envelope_jet;
mod free;
mod hermite;
mod hermite_g2;
mod join;
mod planarity;
mod reduce;
mod section_blossom;
mod trim;

pub use cap::{CurveEnd, EndCap};
pub use class3::{
    ConicJoin, CubicThroughConics, WeightAdjustment, cubic_developable_through_conics,
    tangent_plane_conic,
};
pub use connect::{CONNECT_MAX_PATCHES, ConnectOptions, Connection, Smoothness, connect};
pub use direct::{HermiteEnd, direct_patch};
pub use envelope::{Envelope, EnvelopeFrame, TraceEnd, TraceOptions};
pub use envelope_jet::EnvelopeJet;
pub use free::{cylinder, developable_from_traces, plane_from_traces, tangent_developable};
pub use hermite::hermite_g1;
pub use hermite_g2::{hermite_g2, hermite_g2_cubic};
pub use planarity::plane_of;
pub use reduce::{
    BASE_POINT_REMOVAL_TOLERANCE, BaseParameter, BasePointRemoval, ReducedPatch,
    to_tensor_product_reduced, to_tensor_product_reduced_with,
};
pub use section_blossom::{SECTION_BLOSSOM_MAX_DEGREE, section_blossom};
pub use trim::{ScalarBezier, trimmed_patch};
