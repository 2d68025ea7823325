//! # developable
//!
//! Developable rational Bézier and B-spline surfaces in dual form, after
//! H. Pottmann and G. Farin, *Developable rational Bézier and B-spline
//! surfaces*, Computer Aided Geometric Design 12 (1995) 513–531
//! ([Pottmann & Farin 1995]).
//!
//! A developable surface is the envelope of a one-parameter family of
//! planes U(t) = Σ Nᵢ(t)·Dᵢ*: a *curve of planes*. By the principle of
//! duality every projective curve algorithm (de Casteljau, de Boor, frame
//! points, variation diminishing, osculating conics) serves curves of
//! points and curves of planes alike; in this crate each is written once
//! over homogeneous vectors.
//!
//! * Projective primitives: [`Point`], [`Plane`], [`Line`] (Plücker
//!   coordinates), the triple [`wedge`] (and its scale-keeping multilinear
//!   form [`wedge_homogeneous`]), [`Projectivity`]; the `approx` traits
//!   compare them projectively (up to a factor and sign).
//! * Rational curves over either kind: [`RationalBezier`],
//!   [`RationalBSpline`] (with the aliases [`BezierCurve`], [`DualBezier`],
//!   [`BSplineCurve`], [`DualBSpline`]), validated [`KnotVector`]s, the
//!   shared interface [`RationalCurve`], and the kind-specific
//!   [`PointCurve`] (curvature, torsion, tangent) and [`PlaneCurve`]
//!   (tangent plane, generator, point of regression, classification,
//!   convexity criterion).
//! * Developables (§4): the signs of the control planes
//!   ([`orient_planes`]), default frame planes ([`FrameChoice`]), the
//!   [`DevelopableKind`] (pencil, cone, cylinder, tangent surface), the line
//!   of regression, planar sections, the two-view helper
//!   [`two_view_traces`], G¹ continuations and [`geometric_continuity`].
//! * Conversion (§5): `to_tensor_product` turns a dual Bézier or B-spline
//!   developable into a [`RationalSurface`] of degree (2m − 2, 1) between two
//!   reference planes, exactly and without the line of regression; the
//!   surface evaluates points, partial derivatives, normals and curvatures,
//!   tessellates to a [`Mesh`] (OBJ), and [`developability_defect`] checks
//!   any rational ruled surface; [`RationalSurface::from_weighted`] reads
//!   the Cartesian points and weights of a file, and
//!   [`RationalSurface::contact_along`] measures the G⁰/G¹ contact of two
//!   patches along an [`Edge`].
//! * Exchange files ([notes](crate::exchange)): [`write_step`] (STEP AP214,
//!   read back by [`read_step`]) and [`write_iges`] (IGES 5.3) write the
//!   net of [`exchange_net`] (clamped knots, positive weights, exact
//!   decimals), [`Mesh::write_stl_binary`] and [`Mesh::write_stl_ascii`]
//!   meshes, [`write_dxf`] (DXF R12) and [`write_svg`] flat [`Drawing`]s on
//!   the [`Layer`]s CUT, BEND, RULING, LABEL.
//! * Feature `serde`: validated Serialize/Deserialize for the public types.
//!
//! Conventions ([notes](crate::math) §1): homogeneous vectors put the weight **last**,
//! a plane (a, b, c, d) is ax + by + cz + dw = 0, and every tolerance is
//! scale-free (see [`INCIDENCE_TOLERANCE`], [`DEPENDENCE_TOLERANCE`]).
//!
//! ```
//! use developable::prelude::*;
//! use glam::{DVec3, DVec4};
//!
//! // A dual quadratic: three tangent planes of the cone x² + y² = z²
//! // (vertex at the origin) as control planes.
//! let u = DualBezier::new(vec![
//!     DVec4::new(1.0, 0.0, -1.0, 0.0),
//!     DVec4::new(0.0, 1.0, 0.0, 0.0),
//!     DVec4::new(-1.0, 0.0, -1.0, 0.0),
//! ]).unwrap();
//! // Every tangent plane contains the vertex, the point of regression.
//! let vertex = u.regression_point(0.3).unwrap();
//! assert!(vertex.coincides(Point::ORIGIN));
//! // The generator lies in its tangent plane.
//! assert!(u.generator(0.3).unwrap().lies_in(u.eval(0.3).unwrap()));
//!
//! // The patch of the cone between the planes z = 1 and z = 2, as a
//! // rational (2, 1) tensor-product surface: its points lie on the cone.
//! let (alpha, beta) = (Plane::from_equation(0.0, 0.0, 1.0, -1.0).unwrap(),
//!     Plane::from_equation(0.0, 0.0, 1.0, -2.0).unwrap());
//! let surface = u.to_tensor_product(alpha, beta).unwrap();
//! let p = surface.point(0.3, 0.5).unwrap();
//! assert!(((p.x * p.x + p.y * p.y).sqrt() - p.z).abs() < 1e-14);
//! ```
//!
//! [Pottmann & Farin 1995]: https://doi.org/10.1016/0167-8396(94)00031-M

mod curve;
mod design;
mod developable;
mod error;
mod export;
#[cfg(test)]
mod fixtures;
mod projective;
mod surface;
mod unroll;

#[doc = include_str!("../docs/math.md")]
pub mod math {}

#[doc = include_str!("../docs/exchange.md")]
pub mod exchange {}

/// The README's quick start, compiled and run as a doc test.
#[doc = include_str!("../README.md")]
#[cfg(doctest)]
pub struct ReadmeDoctests;

pub use curve::{
    BSplineCurve, BezierCurve, BezierSegment, Continuity, CurveForm, DualBSpline, DualBezier,
    G2Continuation, KnotVector, Level, MAX_CONTACT_ORDER, MAX_DEGREE, OsculantContact,
    OsculatingConics, PointCurve, RationalBSpline, RationalBezier, RationalCurve, bernstein,
    contact_order, geometric_continuity, is_closed, osculant_contact,
};
pub use design::{
    BASE_POINT_REMOVAL_TOLERANCE, BaseParameter, BasePointRemoval, ConicJoin, CubicThroughConics,
    ReducedPatch, SECTION_BLOSSOM_MAX_DEGREE, ScalarBezier, WeightAdjustment,
    cubic_developable_through_conics, section_blossom, tangent_plane_conic,
    to_tensor_product_reduced, to_tensor_product_reduced_with, trimmed_patch,
};
pub use design::{
    CONNECT_MAX_PATCHES, ConnectOptions, Connection, CurveEnd, EndCap, Smoothness, connect,
};
pub use design::{
    Envelope, EnvelopeFrame, EnvelopeJet, HermiteEnd, TraceEnd, TraceOptions, direct_patch,
    plane_of,
};
pub use design::{cylinder, developable_from_traces, plane_from_traces, tangent_developable};
pub use design::{hermite_g1, hermite_g2, hermite_g2_cubic};
pub use developable::{
    Bisector, CLASSIFICATION_TOLERANCE, Classification, Conversion, DevelopableKind, FrameChoice,
    Orientation, PlaneCurve, PointCurveDevelopables, SectionLines, TwoViewTraces,
    default_frame_planes, orient_planes, two_view_traces,
};
pub use error::{
    Argument, ConicCondition, ConicDefect, ConnectDefect, Counted, DirectPatchDefect,
    ElementDefect, EnvelopeDefect, Error, ExportDefect, G2HermiteDefect, Index, Parameter,
    ReferencePlane, TrimCurve, TwoViewDefect, Undefined, UnrollDefect,
};
pub use export::{
    Drawing, IgesOptions, Label, Layer, MAX_WEIGHT_REFINEMENTS, Polyline, StepOptions,
    exchange_net, read_step, write_dxf, write_iges, write_iges_with_curves, write_step, write_svg,
};
pub use projective::{
    DEPENDENCE_TOLERANCE, Element, INCIDENCE_TOLERANCE, Line, Plane, Point, Projectivity,
    projective_distance, wedge, wedge_homogeneous,
};
pub use surface::{
    CartesianPartials, Edge, EdgeContact, Mesh, RationalSurface, ToTensorProduct,
    developability_defect,
};
pub use unroll::{
    FlatPattern, Isometry, RegressionContact, UnrollOptions, unroll, unroll_developable,
};

/// Everything a program that uses the crate needs in scope: the types, and
/// the traits whose methods they carry ([`RationalCurve`], [`PointCurve`],
/// [`PlaneCurve`], [`PointCurveDevelopables`], [`CurveForm`], [`Element`],
/// [`ToTensorProduct`]).
/// `use developable::prelude::*;` is enough to call every method.
///
/// ```
/// use developable::prelude::*;
/// use glam::DVec4;
/// let u = DualBezier::new(vec![DVec4::X, DVec4::Y, DVec4::new(0.0, 0.0, 1.0, -1.0)]).unwrap();
/// assert!(u.generator(0.5).unwrap().lies_in(u.tangent_plane(0.5).unwrap()));
/// ```
pub mod prelude {
    pub use crate::{
        BSplineCurve, BezierCurve, Bisector, ConnectOptions, Connection, Continuity, Conversion,
        CurveForm, DevelopableKind, Drawing, DualBSpline, DualBezier, Edge, Element, Envelope,
        EnvelopeFrame, EnvelopeJet, Error, FlatPattern, FrameChoice, G2Continuation, HermiteEnd,
        IgesOptions, KnotVector, Layer, Line, Mesh, Orientation, OsculatingConics, Plane,
        PlaneCurve, Point, PointCurve, PointCurveDevelopables, Projectivity, RationalBSpline,
        RationalBezier, RationalCurve, RationalSurface, ReducedPatch, ScalarBezier, Smoothness,
        StepOptions, ToTensorProduct, TraceEnd, TraceOptions, UnrollOptions, connect,
        contact_order, developability_defect, direct_patch, exchange_net, geometric_continuity,
        hermite_g1, hermite_g2, hermite_g2_cubic, is_closed, orient_planes, osculant_contact,
        plane_of, read_step, to_tensor_product_reduced, to_tensor_product_reduced_with,
        trimmed_patch, unroll, wedge, write_dxf, write_iges, write_step, write_svg,
    };
}
