//! The crate's one error type.

use std::fmt;

/// Everything that can go wrong when building or querying the crate's objects.
///
/// Structural mistakes in the input (wrong counts, bad knots, non-finite
/// coordinates) and degenerate geometry that makes a requested result
/// undefined are both reported here. Every variant carries the numbers that
/// identify the problem, and every "what" is a small enum ([`Counted`],
/// [`Undefined`], [`ElementDefect`], [`Argument`], …), so a caller matches
/// on it instead of comparing strings. The `Display` text names the cause.
///
/// ```
/// use developable::{Error, KnotVector};
/// let err = KnotVector::new(1, vec![0.0, 1.0, 0.5, 2.0]).unwrap_err();
/// assert_eq!(err, Error::KnotsDecreasing { index: 2, previous: 1.0, value: 0.5 });
/// assert!(err.to_string().contains("decrease"));
/// ```
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum Error {
    /// A coordinate is NaN or infinite.
    NonFinite {
        /// Where: an element's index (0 for a single value) or a net's (i, j).
        at: Index,
        /// The offending value.
        value: f64,
    },
    /// A homogeneous vector is zero (it represents no point or plane).
    ZeroVector {
        /// Where: an element's index (0 for a single vector) or a net's (i, j).
        at: Index,
    },
    /// A count differs from the one the structure requires.
    Count {
        /// What is counted.
        what: Counted,
        /// The count the structure requires.
        expected: usize,
        /// The count that was given.
        found: usize,
    },
    /// Fewer items than the structure needs.
    TooFew {
        /// What is counted.
        what: Counted,
        /// The smallest count allowed.
        min: usize,
        /// The count that was given.
        found: usize,
    },
    /// Memory for the requested number of items could not be reserved.
    AllocationFailed {
        /// What was to be stored.
        what: Counted,
        /// How many.
        count: usize,
    },
    /// The degree is outside the supported range.
    Degree {
        /// The smallest degree allowed here.
        min: usize,
        /// The largest degree allowed here.
        max: usize,
        /// The degree that was given.
        found: usize,
    },
    /// A level r of the de Casteljau / de Boor pyramid above the degree.
    LevelOutOfRange {
        /// The level asked for.
        level: usize,
        /// The curve's degree (the highest level).
        degree: usize,
    },
    /// An index (of a basis function, a leg, a control column) outside its range.
    IndexOutOfRange {
        /// What is indexed.
        what: Counted,
        /// The index given.
        index: usize,
        /// The number of valid indices.
        count: usize,
    },
    /// A knot is smaller than its predecessor.
    KnotsDecreasing {
        /// Index of the knot that decreases.
        index: usize,
        /// The knot before it.
        previous: f64,
        /// The knot itself.
        value: f64,
    },
    /// A knot value occurs more often than the degree (or the operation) allows.
    KnotMultiplicity {
        /// The knot value.
        value: f64,
        /// The largest multiplicity allowed for it.
        max: usize,
        /// Its multiplicity.
        found: usize,
    },
    /// The first or last span of a knot vector's domain is empty, so a
    /// control element would have no influence on the curve.
    EmptyEndSpan {
        /// Index k of the empty span `[u_k, u_{k+1}]` (k = m or k = n).
        index: usize,
        /// The knot value `u_k` = `u_{k+1}`.
        value: f64,
    },
    /// Two consecutive distinct knots are closer than the smallest span
    /// allowed (a fixed fraction of the knot range).
    KnotSpanTooShort {
        /// Index i of the knot ending the span `[u_{i−1}, u_i]`.
        index: usize,
        /// The span's length.
        length: f64,
        /// The smallest length allowed.
        min: f64,
    },
    /// The parameter domain has zero length.
    EmptyDomain {
        /// Start of the domain.
        start: f64,
        /// End of the domain.
        end: f64,
    },
    /// A parameter lies outside its domain (or is NaN).
    ParameterOutOfDomain {
        /// Which parameter: t (curves, and the first of a surface) or u.
        parameter: Parameter,
        /// The parameter's value.
        value: f64,
        /// Start of that parameter's domain.
        start: f64,
        /// End of that parameter's domain.
        end: f64,
    },
    /// A frame element does not lie on the line spanned by its two control
    /// elements.
    FrameOffLeg {
        /// Leg index i (the frame element between elements i and i + 1).
        index: usize,
        /// Scale-free distance of the frame element from the leg.
        distance: f64,
    },
    /// A frame element coincides with one of the two control elements of
    /// its leg, which would give a zero or infinite weight.
    FrameAtEndpoint {
        /// Leg index i.
        index: usize,
    },
    /// Two consecutive control elements coincide, so a leg is undefined.
    CoincidentElements {
        /// Index i of the first of the two elements i and i + 1.
        index: usize,
    },
    /// A matrix that must be invertible is singular (scale-free measure
    /// |det| / Π‖columnᵢ‖ below the tolerance).
    SingularMatrix {
        /// The scale-free determinant.
        scaled_det: f64,
    },
    /// The curve passes through the zero vector at this parameter, so it
    /// has no element there (a base point).
    BasePoint {
        /// The parameter.
        t: f64,
    },
    /// The geometry is degenerate at this parameter, so the requested
    /// object is undefined (a tangent line where the derivative is parallel
    /// to the point, a curvature at a point at infinity, a surface normal
    /// where `S_t × S_u` vanishes).
    Degenerate {
        /// What could not be formed.
        what: Undefined,
        /// The (first) parameter.
        t: f64,
        /// The second parameter, for surfaces.
        u: Option<f64>,
    },
    /// An element of the input is degenerate for this construction.
    DegenerateElement {
        /// What is wrong with it.
        what: ElementDefect,
        /// Index of the element.
        index: usize,
    },
    /// The data of the two-view construction ([`two_view_traces`](crate::two_view_traces))
    /// do not determine a tangent plane.
    TwoView(TwoViewDefect),
    /// The end data of a direct (2, 1) patch
    /// ([`direct_patch`](crate::direct_patch)) determine no developable
    /// patch between the end generators and between α and β.
    DirectPatch(DirectPatchDefect),
    /// The class-3 Hermite interval of
    /// [`hermite_g2_cubic`](crate::hermite_g2_cubic) has no solution.
    G2Hermite(G2HermiteDefect),
    /// The developable connecting two curves
    /// ([`connect`](crate::connect), §6) cannot be built as asked.
    Connect(ConnectDefect),
    /// A surface cannot be unrolled into a flat pattern as asked.
    Unroll(UnrollDefect),
    /// A surface or drawing cannot be written in an exchange format
    /// (STEP, IGES, STL, DXF, SVG).
    Export(ExportDefect),
    /// The direct patch of one interval of a Hermite interpolation
    /// ([`hermite_g1`](crate::hermite_g1)) fails: interval `index` runs from
    /// datum `index` to datum `index + 1`.
    HermiteInterval {
        /// The interval's index k.
        index: usize,
        /// The [`direct_patch`](crate::direct_patch) error of that interval.
        cause: Box<Error>,
    },
    /// Interpolation parameters that are not strictly increasing.
    ParametersNotIncreasing {
        /// Index of the parameter that does not exceed its predecessor.
        index: usize,
        /// The parameter before it.
        previous: f64,
        /// The parameter itself.
        value: f64,
    },
    /// The two reference planes α and β of a conversion (or of a direct
    /// patch) coincide.
    CoincidentReferencePlanes,
    /// A reference or section plane contains the generator at t, so its
    /// row of the tensor-product net (its section curve) has a base point
    /// (a zero vector) there.
    ReferenceContainsGenerator {
        /// The parameter of the generator.
        t: f64,
        /// Which plane.
        plane: ReferencePlane,
    },
    /// Both reference planes contain the generator at t (α ∩ β is a
    /// generator of the surface).
    SharedGenerator {
        /// The parameter of the generator.
        t: f64,
    },
    /// The section with a reference plane passes through infinity at t,
    /// so the patch between α and β is not finite.
    PatchAtInfinity {
        /// The parameter where the row's weight vanishes.
        t: f64,
        /// Which plane.
        plane: ReferencePlane,
    },
    /// The two trim curves T₀ and T₁ of a trimmed patch meet at t
    /// (u₀(t) = u₁(t)): the generator segment between them has length zero.
    TrimCurvesMeet {
        /// The first such parameter.
        t: f64,
    },
    /// A trim curve of a trimmed patch passes through infinity at t (its
    /// weight vanishes there).
    TrimCurveAtInfinity {
        /// The first such parameter.
        t: f64,
        /// Which trim curve.
        curve: TrimCurve,
    },
    /// The weights of the two trim curves have opposite signs, so the
    /// generator segment between them passes through infinity (the surface's
    /// weight vanishes between u₀(t) and u₁(t)).
    TrimSegmentAtInfinity {
        /// A parameter where it does.
        t: f64,
    },
    /// The patch between α and β contains part of the line of regression
    /// (the cuspidal edge, where the surface folds back on itself) for
    /// t ∈ [start, end] (the first such interval). Converting such a patch
    /// is exact, but the result is not a manufacturable sheet; ask for it
    /// with [`Conversion::allow_cuspidal_edge`](crate::Conversion::allow_cuspidal_edge).
    CuspidalEdge {
        /// Start of the first parameter interval where the edge lies in the patch.
        start: f64,
        /// End of that interval.
        end: f64,
    },
    /// A reference plane of a conversion or section passes through the
    /// vertex of a cone: its section is the vertex alone (every generator
    /// meets the plane there), V·w(t), and here a Bernstein coefficient of
    /// w vanishes, so the row has a zero control vector. (When none
    /// vanishes, the patch converts: it runs from the apex.)
    PlaneThroughVertex {
        /// Which plane.
        plane: ReferencePlane,
    },
    /// The vertex of a projecting cone lies in the plane of a planar curve:
    /// the "cone" is that plane.
    VertexInCurvePlane,
    /// The vertex of a projecting cone lies on the first or last tangent
    /// line of the curve, so the cone's tangent plane there is undefined.
    VertexOnTangent {
        /// The end of the domain.
        t: f64,
    },
    /// A knot vector that is not the single span [0, 1], where a Bézier
    /// curve was asked for.
    NotBezierKnots {
        /// The knot vector's domain.
        domain: (f64, f64),
        /// Its number of distinct knot values minus one.
        spans: usize,
    },
    /// An interior knot of multiplicity m of a dual B-spline of degree m:
    /// the tangent planes are continuous there but the generator jumps, so
    /// the curve must be split there before conversion.
    GeneratorJump {
        /// The knot value.
        knot: f64,
    },
    /// A numeric argument is outside its allowed range.
    InvalidArgument {
        /// Which argument (the message says what it must be).
        what: Argument,
        /// The value given.
        value: f64,
    },
    /// An output buffer is shorter (or a pair of buffers differ in length).
    BufferLength {
        /// Length required.
        expected: usize,
        /// Length given.
        found: usize,
    },
    /// The operation needs a ruled surface (degree 1 in one parameter).
    NotRuled {
        /// The surface's degrees (p, q) in t and u.
        degrees: (usize, usize),
    },
    /// Two curves that must share their parameter domain do not.
    DomainMismatch {
        /// The domain of the first curve.
        first: (f64, f64),
        /// The domain of the second curve.
        second: (f64, f64),
    },
    /// The data of an osculating conic (cone) do not determine one
    /// ([`OsculatingConics`](crate::OsculatingConics)).
    OsculatingConic(ConicDefect),
    /// A patch of a tangent developable in point form reaches infinity
    /// (the weight of a row, or of the segment between the rows, vanishes).
    TangentPatchAtInfinity {
        /// The parameter where it does.
        t: f64,
    },
    /// A requested tessellation has more vertices than `u32` indices can
    /// address, or than memory can hold.
    MeshTooLarge {
        /// Intervals in t.
        nt: usize,
        /// Intervals in u.
        nu: usize,
    },
    /// Two conic segments do not bound a developable of class 3
    /// ([`cubic_developable_through_conics`](crate::cubic_developable_through_conics),
    /// §5, eq. 14–16): the named condition fails by the given scale-free size.
    ConicPair {
        /// The condition that fails.
        condition: ConicCondition,
        /// Its scale-free size (see [`ConicCondition`] for each measure).
        size: f64,
    },
    /// The connecting developable of two curves ([`Envelope`](crate::Envelope),
    /// §6) cannot be traced or evaluated: the correspondence θ ↦ φ fails.
    Envelope(EnvelopeDefect),
    /// A point curve is not planar ([`plane_of`](crate::plane_of)): a control
    /// point lies farther from the fitted plane than the tolerance (a
    /// control vector at infinity: its direction's angle with the plane
    /// times the curve's size).
    NotPlanar {
        /// The largest distance of a control point from the fitted plane.
        deviation: f64,
        /// The accepted distance.
        tolerance: f64,
    },
    /// A point curve lies on more than one plane ([`plane_of`](crate::plane_of)):
    /// it is straight or a single point, so its plane is not unique
    /// (ratio: the third singular value of its rescaled control vectors
    /// over the first).
    PlaneNotUnique {
        /// σ₃/σ₁ of the rescaled control vectors.
        ratio: f64,
    },
}

/// Why the correspondence θ ↦ φ of a connecting developable
/// ([`Error::Envelope`], §6) fails; the numbers locate it.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum EnvelopeDefect {
    /// Newton's method and the bracketing fallback found no φ with
    /// F(θ, φ) = 0 near the branch (residual: the smallest scale-free
    /// |F|/(‖D‖‖C₀′‖‖C₁′‖) reached).
    NoConvergence {
        /// The parameter θ of the first curve.
        theta: f64,
        /// The smallest scale-free residual reached.
        residual: f64,
    },
    /// `F_φ = 0` on the branch: the correspondence folds back (`φ′ = −F_θ/F_φ`
    /// is infinite), so θ ↦ φ is not a function there.
    Fold {
        /// The parameter θ of the first curve.
        theta: f64,
        /// The parameter φ of the second curve.
        phi: f64,
    },
    /// The two curves lie in one plane (size: the scale-free distance of the
    /// control vectors from the best 3-space they span), so every plane of
    /// the family is that plane.
    CoplanarCurves {
        /// The scale-free size of the fourth dimension.
        size: f64,
    },
    /// A start parameter, or an option, is NaN or infinite.
    NonFinite {
        /// The offending value.
        value: f64,
    },
    /// The tangent plane is undefined at (θ, φ): P₀ = P₁, or C₀′ is zero or
    /// parallel to the generator, so n = C₀′ × (P₁ − P₀) vanishes.
    NoTangentPlane {
        /// The parameter θ of the first curve.
        theta: f64,
        /// The parameter φ of the second curve.
        phi: f64,
    },
    /// No plane touching both curves at θ with both curves on one side
    /// ([`Envelope::trace_convex`](crate::Envelope::trace_convex)): every
    /// root φ of F(θ, ·) gives a plane that cuts a curve (worst: the best
    /// root's worst-case signed distance relative to the size, below
    /// −10⁻⁹; −∞ when F(θ, ·) has no root at all).
    NoSupportingPlane {
        /// The parameter θ of the first curve.
        theta: f64,
        /// The best worst-case scale-free signed distance found.
        worst: f64,
    },
}

impl fmt::Display for EnvelopeDefect {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            EnvelopeDefect::NoConvergence { theta, residual } => write!(
                f,
                "no corresponding parameter φ found at θ = {theta} (residual {residual:e})"
            ),
            EnvelopeDefect::Fold { theta, phi } => write!(
                f,
                "the correspondence folds at θ = {theta}, φ = {phi} (F_φ = 0)"
            ),
            EnvelopeDefect::CoplanarCurves { size } => {
                write!(f, "the two curves lie in one plane (size {size:e})")
            }
            EnvelopeDefect::NonFinite { value } => {
                write!(f, "a start parameter or option is not finite: {value}")
            }
            EnvelopeDefect::NoTangentPlane { theta, phi } => write!(
                f,
                "no tangent plane at θ = {theta}, φ = {phi}: the points coincide or the tangent of the first curve runs along the generator"
            ),
            EnvelopeDefect::NoSupportingPlane { theta, worst } => write!(
                f,
                "no plane touching both curves at θ = {theta} has both curves on one side (best worst-case distance {worst:e})"
            ),
        }
    }
}

/// Where a bad vector sits: in a list, or in a surface's control net.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Index {
    /// Index of an element in a list (0 for a single value).
    Element(usize),
    /// Control point Pᵢⱼ of a net: t-index i, u-index j.
    Net {
        /// Index in the t-direction.
        i: usize,
        /// Index in the u-direction.
        j: usize,
    },
}

/// What [`Error::Count`], [`Error::TooFew`], [`Error::AllocationFailed`]
/// and [`Error::IndexOutOfRange`] count.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Counted {
    /// Control points or planes of a curve.
    ControlElements,
    /// Frame elements (one per leg).
    FrameElements,
    /// Per-leg bisector choices of [`FrameChoice::PerLeg`](crate::FrameChoice::PerLeg).
    LegChoices,
    /// Knots of a knot vector.
    Knots,
    /// Weights (one per point).
    Weights,
    /// Bézier pieces (one per non-empty span).
    BezierPieces,
    /// Basis functions of a knot vector.
    BasisFunctions,
    /// Rows of a control net (the t-direction).
    NetRows,
    /// Control points per row of a net (the u-direction).
    NetColumns,
    /// Rows of a grid of weights (the t-direction).
    WeightRows,
    /// Weights per row of a grid (the u-direction).
    WeightColumns,
    /// Samples along a surface edge.
    EdgeSamples,
    /// Intervals of a tessellation in t.
    IntervalsT,
    /// Intervals of a tessellation in u.
    IntervalsU,
    /// Arguments of a blossom (one per degree).
    BlossomArguments,
    /// Geometric Hermite data (generator and tangent plane) of an interpolation.
    HermiteData,
    /// Parameters of a Hermite interpolation (one per datum).
    HermiteParameters,
}

/// Which parameter of [`Error::ParameterOutOfDomain`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Parameter {
    /// The curve parameter, or a surface's first parameter (along the generators' family).
    T,
    /// A surface's second parameter (along the generators).
    U,
}

/// Which plane of a conversion or section.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ReferencePlane {
    /// The first reference plane α (row u = 0).
    Alpha,
    /// The second reference plane β (row u = 1).
    Beta,
    /// The plane of a planar section.
    Section,
}

/// Which trim curve of a trimmed patch ([`Error::TrimCurveAtInfinity`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TrimCurve {
    /// T₀, the image of u₀ (row v = 0 of the trimmed patch).
    Lower,
    /// T₁, the image of u₁ (row v = 1).
    Upper,
}

impl fmt::Display for TrimCurve {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            TrimCurve::Lower => "trim curve T₀",
            TrimCurve::Upper => "trim curve T₁",
        })
    }
}

/// What [`Error::Degenerate`] could not form.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Undefined {
    /// A finite point (the curve or surface is at infinity there).
    FinitePoint,
    /// A finite homogeneous derivative (it overflows).
    FiniteDerivative,
    /// The tangent line of a point curve (the penultimate points coincide).
    TangentLine,
    /// The osculating plane of a point curve (the antepenultimate points are collinear).
    OsculatingPlane,
    /// The generator of a curve of planes (the penultimate planes coincide).
    Generator,
    /// The point of regression (the antepenultimate planes share a line).
    RegressionPoint,
    /// The curvature (a stationary point, c′ = 0).
    Curvature,
    /// The torsion (an undefined osculating plane, or an overflow).
    Torsion,
    /// The tangent plane of a surface (`S_t × S_u` vanishes).
    TangentPlane,
    /// A line from Plücker coordinates (zero, non-finite or off the Klein quadric).
    Line,
    /// The conic of a class-3 developable in one of its tangent planes (the
    /// developable is a cone or a cylinder there: the conic shrinks to a point).
    TangentPlaneConic,
}

/// What [`Error::DegenerateElement`] found wrong with an input element.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum ElementDefect {
    /// A plane at infinity has no Euclidean normal, so no bisector.
    PlaneAtInfinity,
    /// The reference point lies on this plane, so it is on neither side.
    PointOnPlane,
    /// The section plane coincides with this control plane.
    SectionPlaneCoincides,
    /// The section plane coincides with the frame plane of this leg.
    SectionPlaneIsFrame,
    /// Plücker coordinates that are zero, not finite or off the Klein quadric.
    NotALine,
}

/// Why the data of [`two_view_traces`](crate::two_view_traces) fail.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TwoViewDefect {
    /// The two reference planes coincide.
    CoincidentReferencePlanes,
    /// G^α does not lie in α.
    GAlphaOffAlpha,
    /// G^β does not lie in β.
    GBetaOffBeta,
    /// G^α and G^β coincide, so they span no generator.
    CoincidentGeneratorPoints,
    /// The further point lies in neither α nor β.
    FurtherPointOffReferencePlanes,
    /// The further point lies on the generator.
    FurtherPointOnGenerator,
    /// The tangent plane through g and the further point is a reference plane.
    TangentPlaneIsReference(ReferencePlane),
    /// A trace line given for α does not lie in α.
    TraceOffAlpha,
    /// A trace line given for β does not lie in β.
    TraceOffBeta,
    /// The two trace lines do not meet (on α ∩ β), so no plane contains both.
    TracesSkew,
    /// The two trace lines coincide (both are α ∩ β), so they span no plane.
    TracesCoincide,
}

/// Why [`OsculatingConics`](crate::OsculatingConics) cannot build the
/// requested osculating conic (for planes: quadratic cone).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum ConicDefect {
    /// The element is not incident with the osculant (a point off the
    /// osculating plane; a plane not through the point of regression).
    OffOsculant,
    /// The element lies on the curve's tangent (a point on the tangent
    /// line; a plane through the generator).
    OnTangent,
    /// The given tangent is not incident with the element, or not with the
    /// osculant (a line not in the osculating plane; a line not through the
    /// point of regression).
    TangentNotIncident,
    /// The given tangent passes through the contact element (no conic
    /// through it touches that line elsewhere).
    TangentThroughContact,
    /// The middle element is not on the curve's tangent.
    MiddleOffTangent,
    /// The point is not on the line α ∩ β.
    PointOffAxis,
    /// The point of regression lies on α ∩ β, so no tangent plane of a cone
    /// with that vertex contains the line α ∩ β in a unique way.
    RegressionPointOnAxis,
}

/// Why the data of [`direct_patch`](crate::direct_patch) fail. `end` is 0
/// for the data (g₀, τ₀) at t = 0 and 1 for (g₁, τ₁) at t = 1; the numbers
/// are the scale-free measures that were tested (see the function's docs).
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum DirectPatchDefect {
    /// The end generator does not lie in its tangent plane: the largest
    /// scale-free incidence |τ·X|/(‖τ‖‖X‖) of two points X of the line.
    GeneratorOffTangentPlane {
        /// Which end.
        end: usize,
        /// The incidence measure (above the tolerance).
        incidence: f64,
    },
    /// The end generator lies in a reference plane (it has no point there).
    GeneratorInReference {
        /// Which end.
        end: usize,
        /// Which plane.
        plane: ReferencePlane,
    },
    /// The end generator is parallel to a reference plane: it meets it at
    /// infinity, so that boundary would pass through infinity.
    GeneratorParallelToReference {
        /// Which end.
        end: usize,
        /// Which plane.
        plane: ReferencePlane,
    },
    /// The end generator meets the line a = α ∩ β: its points in α and β
    /// coincide, and no conic through that point of a can touch a.
    GeneratorMeetsAxis {
        /// Which end.
        end: usize,
        /// The scale-free incidence of its point in α with β.
        incidence: f64,
    },
    /// The Bézier points of the boundary in a reference plane are
    /// collinear, so they span no conic segment: a tangent plane contains
    /// the other end's point in that plane (both generators in τ₀ or τ₁,
    /// τ₀ = τ₁, the generators meeting in the plane, or τ₀ ∩ τ₁ lying in it).
    NoConicSegment {
        /// Which plane.
        plane: ReferencePlane,
        /// The scale-free dependence ‖A₀∧A₁∧A₂‖/(‖A₀‖‖A₁‖‖A₂‖) of the three points.
        dependence: f64,
    },
    /// The end tangents in α meet on a = α ∩ β (for parallel α, β: they are
    /// parallel), so no conic segment between them touches a.
    EndTangentsMeetOnAxis {
        /// The scale-free incidence of τ₀ ∩ τ₁ ∩ α with β.
        incidence: f64,
    },
    /// Two neighbouring patches of a chain ([`hermite_g1`](crate::hermite_g1))
    /// leave their shared generator on the same side: the surface folds back
    /// there.
    Fold {
        /// The cosine between the two patches' boundary tangents at the
        /// joint (≤ 0).
        cosine: f64,
    },
    /// The quadratic E₁₂c² + E₀₂c + E₀₁ = 0 for the Möbius factor of the β
    /// row has no positive root: the conics in α and β touch a on opposite
    /// sides, so no patch between the end generators is developable.
    NoPositiveRoot {
        /// The two roots (their common real part if rounding makes them
        /// complex; ±∞ for a vanishing leading coefficient).
        roots: [f64; 2],
    },
}

/// Why the second-order Hermite interval of
/// [`hermite_g2_cubic`](crate::hermite_g2_cubic) ([`Error::G2Hermite`], §6)
/// has no solution; `end` is 0 for the start cone, 1 for the end cone.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum G2HermiteDefect {
    /// The cone is a dual curve of degree < 2: it carries no second-order data.
    NotSecondOrder {
        /// Which end.
        end: usize,
        /// Its degree.
        degree: usize,
    },
    /// The cone's start planes Γ, Γ′, Γ″ pass through one line: no point
    /// of regression.
    NoRegressionPoint {
        /// Which end.
        end: usize,
        /// The scale-free dependence ‖Γ∧Γ′∧Γ″‖ of the rescaled vectors.
        dependence: f64,
    },
    /// The other end's point of regression lies on this end's generator,
    /// so the inner control plane through both is undefined.
    RegressionOnGenerator {
        /// Which end's generator.
        end: usize,
    },
    /// The tangent plane and the two inner planes at an end are dependent.
    DependentPlanes {
        /// Which end.
        end: usize,
        /// The scale-free volume of the three normalized planes.
        volume: f64,
    },
    /// The cubics on both sides of a joint leave the shared generator on
    /// the same side: second-order contact, but the surface folds back
    /// there (the shape invariant does not see the sense).
    Fold {
        /// The cosine between the two patches' boundary tangents at the
        /// joint (≤ 0).
        cosine: f64,
    },
    /// The shape invariant K = a·c/b² at an end vanishes or is not finite.
    Shape {
        /// Which end.
        end: usize,
        /// The invariant.
        value: f64,
    },
}

impl fmt::Display for G2HermiteDefect {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            G2HermiteDefect::NotSecondOrder { end, degree } => {
                write!(f, "cone {end} has degree {degree} < 2")
            }
            G2HermiteDefect::NoRegressionPoint { end, dependence } => write!(
                f,
                "cone {end} has no point of regression (dependence {dependence:e})"
            ),
            G2HermiteDefect::RegressionOnGenerator { end } => write!(
                f,
                "the other end's point of regression lies on generator {end}"
            ),
            G2HermiteDefect::DependentPlanes { end, volume } => write!(
                f,
                "dependent control planes at end {end} (volume {volume:e})"
            ),
            G2HermiteDefect::Fold { cosine } => write!(
                f,
                "the neighbouring cubics fold back at the joint (cosine {cosine:e})"
            ),
            G2HermiteDefect::Shape { end, value } => {
                write!(
                    f,
                    "shape invariant {value:e} at end {end} is zero or not finite"
                )
            }
        }
    }
}

/// Why [`connect`](crate::connect) fails ([`Error::Connect`], §6), with
/// the figures.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum ConnectDefect {
    /// Open curves whose correspondence does not pair their ends: at C₀'s
    /// `end` (0: start, 1: end) the traced θ or the corresponding φ is not
    /// at an end of its curve (the end tangents do not meet).
    IncompatibleEnd {
        /// Which end of the trace.
        end: usize,
        /// C₀'s parameter there.
        theta: f64,
        /// C₁'s parameter there.
        phi: f64,
    },
    /// The tolerances are not met within the patch count allowed (or a
    /// span cannot be bisected further).
    ToleranceNotMet {
        /// Patches in use when refinement stopped.
        patches: usize,
        /// The start θ of the span that failed.
        theta: f64,
        /// Its measured largest boundary distance (∞: no patch there).
        distance: f64,
        /// Its measured largest angle (∞: no patch there).
        angle: f64,
    },
}

impl fmt::Display for ConnectDefect {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            ConnectDefect::IncompatibleEnd { end, theta, phi } => write!(
                f,
                "the ends do not correspond: at end {end} of the trace θ = {theta}, φ = {phi} (without end caps)"
            ),
            ConnectDefect::ToleranceNotMet {
                patches,
                theta,
                distance,
                angle,
            } => write!(
                f,
                "tolerance not met with {patches} patches: the span from θ = {theta} has distance {distance:e}, angle {angle:e} rad"
            ),
        }
    }
}

/// Why a surface cannot be unrolled ([`Error::Unroll`]), with the figures.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum UnrollDefect {
    /// The surface's developability defect exceeds the tolerance (and a
    /// best-effort unrolling was not asked for).
    NotDevelopable {
        /// The measured, scale-free defect.
        defect: f64,
        /// The tolerance it was compared with.
        tolerance: f64,
    },
    /// The surface is not a single ruled strip of degrees (p, 1) with two
    /// control columns (the rows u₀ and u₁).
    Shape {
        /// The degrees (p, q) found.
        degrees: (usize, usize),
        /// The number of control columns found.
        columns: usize,
    },
    /// The ruling at t passes through infinity: a row point at infinity,
    /// or weights of opposite signs at its two ends.
    RulingAtInfinity {
        /// The parameter of the ruling.
        t: f64,
    },
    /// The rows meet at t: a ruling of length at most 1e-13 of the size,
    /// or rows that cross near t (the ruling reverses: the patch pinches
    /// to a point).
    RulingCollapsed {
        /// The parameter of the ruling.
        t: f64,
    },
    /// No tangent plane along the ruling at t: both rows are tangent to it
    /// there (or stand still).
    NoTangentPlane {
        /// The parameter of the ruling.
        t: f64,
    },
    /// The ruling at t has its point of regression at u on the patch
    /// (u ∈ [u₀, u₁]): the patch reaches its line of regression, where the
    /// surface folds back, and that was refused.
    ReachesRegression {
        /// The parameter of the ruling.
        t: f64,
        /// The surface parameter u of its point of regression.
        u: f64,
    },
    /// A row jumps at the knot t (an inner knot of multiplicity p + 1):
    /// the strip falls apart there.
    Disconnected {
        /// The knot.
        t: f64,
        /// The jump relative to the size of the part.
        gap: f64,
    },
    /// The integration step at t cannot reach the tolerance in 40
    /// bisections (a singular integrand).
    IntegrationStalled {
        /// The start of the step.
        t: f64,
        /// The error estimate reached, relative to the size of the part.
        estimate: f64,
    },
}

impl fmt::Display for UnrollDefect {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            UnrollDefect::NotDevelopable { defect, tolerance } => write!(
                f,
                "not developable: defect {defect:e} exceeds the tolerance {tolerance:e}"
            ),
            UnrollDefect::Shape { degrees, columns } => write!(
                f,
                "not a (p, 1) strip with two control columns: degrees ({}, {}), {columns} columns (transpose a (1, q) surface first)",
                degrees.0, degrees.1
            ),
            UnrollDefect::RulingAtInfinity { t } => {
                write!(f, "the ruling at t = {t} passes through infinity")
            }
            UnrollDefect::RulingCollapsed { t } => {
                write!(f, "the rows meet at t = {t} (a ruling of length zero)")
            }
            UnrollDefect::NoTangentPlane { t } => write!(
                f,
                "no tangent plane along the ruling at t = {t} (both rows tangent to it)"
            ),
            UnrollDefect::ReachesRegression { t, u } => write!(
                f,
                "the patch reaches its line of regression: the ruling at t = {t} has its point of regression at u = {u}"
            ),
            UnrollDefect::Disconnected { t, gap } => write!(
                f,
                "a row jumps at the knot t = {t} (by {gap:e} of the part size)"
            ),
            UnrollDefect::IntegrationStalled { t, estimate } => write!(
                f,
                "the integration stalls at t = {t} (error estimate {estimate:e} of the part size)"
            ),
        }
    }
}

/// Why a surface or drawing cannot be written ([`Error::Export`]), with
/// the figures.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum ExportDefect {
    /// The weight function has a zero or negative value, so no knot
    /// insertion makes every weight positive (STEP and IGES need positive
    /// weights): the smallest weight found, at the surface parameters.
    NonPositiveWeight {
        /// The weight.
        weight: f64,
        /// The parameter t where it was found.
        t: f64,
        /// The parameter u where it was found.
        u: f64,
    },
    /// Knot insertion did not make every weight positive within its cap
    /// ([`MAX_WEIGHT_REFINEMENTS`](crate::MAX_WEIGHT_REFINEMENTS) rounds or
    /// 2²⁰ control points) although the sampled weight function is positive:
    /// the rounds done and the smallest weight left.
    WeightRefinementLimit {
        /// Rounds of insertion done.
        insertions: usize,
        /// The smallest weight of the refined net.
        weight: f64,
    },
    /// A control point of a net to be written lies at infinity (its weight
    /// is too small for a Cartesian point): surface index and (i, j).
    ControlPointAtInfinity {
        /// Index of the surface in the slice given.
        surface: usize,
        /// Index in the t-direction.
        i: usize,
        /// Index in the u-direction.
        j: usize,
    },
    /// Control point i of curve `curve` (its index in the slice given) has
    /// a weight that is not positive, or lies at infinity: IGES entity 126
    /// needs positive weights and finite points.
    CurveControlPoint {
        /// Index of the curve in the slice given.
        curve: usize,
        /// Index of the control point.
        i: usize,
        /// Its weight.
        weight: f64,
    },
    /// No surface to write (a STEP shell or IGES file needs at least one).
    NoSurfaces,
    /// A STEP file that is not ISO 10303-21 text (or has no DATA section):
    /// the line where reading stopped.
    StepSyntax {
        /// The 1-based line.
        line: usize,
    },
    /// A STEP surface instance whose attributes, or the points it
    /// references, are missing or of another form than the reader's subset.
    StepInstance {
        /// The instance id (#id).
        id: usize,
    },
    /// A text field of an IGES global section longer than a record allows.
    IgesText {
        /// Its length in characters.
        length: usize,
        /// The longest allowed.
        max: usize,
    },
    /// A triangle of a mesh refers to a vertex that does not exist.
    VertexIndex {
        /// The triangle's index.
        triangle: usize,
        /// The vertex index it holds.
        index: u32,
        /// The number of vertices.
        count: usize,
    },
    /// A mesh vertex with a coordinate that is not finite as a 32-bit float
    /// (STL stores f32).
    NonFiniteVertex {
        /// The vertex's index.
        index: usize,
    },
    /// A polyline of a drawing with too few points (two for an open one,
    /// three for a closed outline).
    PolylinePoints {
        /// The smallest number allowed.
        min: usize,
        /// The number of points given.
        found: usize,
    },
    /// A text label whose height is not positive and finite.
    LabelHeight {
        /// The height given.
        height: f64,
    },
}

impl fmt::Display for ExportDefect {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            ExportDefect::NonPositiveWeight { weight, t, u } => write!(
                f,
                "the weight function is not positive: {weight:e} at (t, u) = ({t}, {u})"
            ),
            ExportDefect::WeightRefinementLimit { insertions, weight } => write!(
                f,
                "{insertions} rounds of knot insertion left a weight of {weight:e}: the weight function is too close to zero"
            ),
            ExportDefect::ControlPointAtInfinity { surface, i, j } => write!(
                f,
                "control point ({i}, {j}) of surface {surface} lies at infinity (its weight is too small)"
            ),
            ExportDefect::CurveControlPoint { curve, i, weight } => write!(
                f,
                "control point {i} of curve {curve} has weight {weight:e}: IGES needs positive weights and finite points"
            ),
            ExportDefect::NoSurfaces => write!(f, "no surface to write"),
            ExportDefect::StepSyntax { line } => {
                write!(
                    f,
                    "not a STEP (ISO 10303-21) file: syntax error at line {line}"
                )
            }
            ExportDefect::StepInstance { id } => write!(
                f,
                "STEP instance #{id} is not a B-spline surface of the supported form (or refers to a missing point)"
            ),
            ExportDefect::IgesText { length, max } => write!(
                f,
                "an IGES text field of {length} characters is longer than the {max} allowed"
            ),
            ExportDefect::VertexIndex {
                triangle,
                index,
                count,
            } => write!(
                f,
                "triangle {triangle} refers to vertex {index}, but the mesh has {count} vertices"
            ),
            ExportDefect::NonFiniteVertex { index } => {
                write!(f, "mesh vertex {index} is not finite as a 32-bit float")
            }
            ExportDefect::PolylinePoints { min, found } => {
                write!(
                    f,
                    "this polyline needs at least {min} points, {found} given"
                )
            }
            ExportDefect::LabelHeight { height } => {
                write!(
                    f,
                    "a label's height must be positive and finite, {height} given"
                )
            }
        }
    }
}

/// Which numeric argument of [`Error::InvalidArgument`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Argument {
    /// The ratio λ of the two rows of a conversion (positive and finite).
    RowRatio,
    /// The ratio ρ of a G¹ continuation (positive and finite).
    ContinuationRatio,
    /// A tolerance (non-negative and finite).
    Tolerance,
    /// A parameter value (finite).
    Parameter,
    /// A model size (positive and finite).
    Size,
    /// An argument of a blossom (finite).
    BlossomArgument,
    /// A parameter of an osculating conic (finite).
    ConicParameter,
    /// A shift of the third vector of a G² continuation (finite).
    ContinuationShift,
    /// The length factor h of a tangent developable (non-zero and finite).
    TangentLength,
    /// A count (at least its minimum, at most its documented cap).
    Count,
}

/// Which condition of the cubic developable through two conics
/// ([`Error::ConicPair`], §5 eq. 14–16) fails, with the measure reported
/// as its size. Conic 1 has control points A₀, A₁, A₂ in the plane π₁,
/// conic 2 has C₀, C₁, C₂ in π₂; all measures are scale-free (each
/// homogeneous vector divided by its norm).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum ConicCondition {
    /// The control points of conic 1 are collinear (size: ‖Â₀∧Â₁∧Â₂‖).
    FirstConicDegenerate,
    /// The control points of conic 2 are collinear (size: ‖Ĉ₀∧Ĉ₁∧Ĉ₂‖).
    SecondConicDegenerate,
    /// The two conics lie in one plane (size: the projective distance of π₁ and π₂).
    SamePlane,
    /// A₀, C₀, A₁, C₁ are not coplanar, so they span no osculating plane of
    /// the line of regression at B₀ (size: |det[Â₀, Ĉ₀, Â₁, Ĉ₁]|).
    FirstOsculatingPlane,
    /// A₁, C₁, A₂, C₂ are not coplanar (osculating plane at B₃; size:
    /// |det[Â₁, Ĉ₁, Â₂, Ĉ₂]|).
    LastOsculatingPlane,
    /// Aᵢ and Cᵢ coincide for the index given (no edge line BᵢBᵢ₊₁; size:
    /// their projective distance).
    CoincidentControlPoints(usize),
    /// The edge lines through A₀C₀, A₁C₁ (index 0) or A₁C₁, A₂C₂ (index 1)
    /// coincide, so B₁ (B₂) is undefined (size: the scale-free norm of the
    /// computed intersection).
    EdgesCoincide(usize),
    /// The cross ratio of eq. 15 is degenerate, 0, 1 or ∞ (size: the
    /// smallest coordinate of A₁, C₁ on the edge B₁B₂, or the cross ratio):
    /// a point Aᵢ or Cᵢ at a vertex Bᵢ (a conic in an end plane of the
    /// patch), or Aᵢ = Cᵢ (the quadratic-cone case).
    CrossRatio,
    /// The line π₁ ∩ π₂ does not touch conic 1: the weight condition (size:
    /// the relative discriminant (f₁² − f₀f₂)/(f₁² + |f₀f₂|), fᵢ = π₂·Aᵢ;
    /// a middle weight off by a factor ω gives (ω² − 1)/(ω² + 1)).
    FirstTangency,
    /// The line π₁ ∩ π₂ does not touch conic 2 (the weight condition; size
    /// as for [`ConicCondition::FirstTangency`] with the roles swapped).
    SecondTangency,
    /// The weight adjustment is impossible for the conic given (0: conic 1,
    /// 1: conic 2): the line π₁ ∩ π₂ separates its end points or passes
    /// through its middle control point (size: the tangency defect).
    WeightAdjustment(usize),
    /// The two segments lie on opposite arcs of the developable (their
    /// generators run over complementary parameter intervals of the line
    /// of regression; size: the Möbius factor, negative).
    OppositeArcs,
}

impl fmt::Display for ConicCondition {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ConicCondition::FirstConicDegenerate => {
                f.write_str("the control points of the first conic are collinear")
            }
            ConicCondition::SecondConicDegenerate => {
                f.write_str("the control points of the second conic are collinear")
            }
            ConicCondition::SamePlane => f.write_str("the two conics lie in one plane"),
            ConicCondition::FirstOsculatingPlane => {
                f.write_str("A₀, C₀, A₁, C₁ are not coplanar (no osculating plane at B₀)")
            }
            ConicCondition::LastOsculatingPlane => {
                f.write_str("A₁, C₁, A₂, C₂ are not coplanar (no osculating plane at B₃)")
            }
            ConicCondition::CoincidentControlPoints(i) => {
                write!(
                    f,
                    "A{i} and C{i} coincide (no edge of the regression polygon)"
                )
            }
            ConicCondition::EdgesCoincide(i) => {
                write!(f, "the edge lines meeting in B{} coincide", i + 1)
            }
            ConicCondition::CrossRatio => {
                f.write_str("the cross ratio of eq. 15 is degenerate (0, 1 or ∞)")
            }
            ConicCondition::FirstTangency => {
                f.write_str("the line of the two planes does not touch the first conic (weights)")
            }
            ConicCondition::SecondTangency => {
                f.write_str("the line of the two planes does not touch the second conic (weights)")
            }
            ConicCondition::WeightAdjustment(i) => write!(
                f,
                "no middle weight makes conic {} touch the line of the two planes",
                i + 1
            ),
            ConicCondition::OppositeArcs => {
                f.write_str("the two segments lie on opposite arcs of the developable")
            }
        }
    }
}

impl fmt::Display for Index {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Index::Element(i) => write!(f, "element {i}"),
            Index::Net { i, j } => write!(f, "control point ({i}, {j})"),
        }
    }
}

impl fmt::Display for Counted {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Counted::ControlElements => "control elements",
            Counted::FrameElements => "frame elements (one per leg)",
            Counted::LegChoices => "per-leg bisector choices (one per leg)",
            Counted::Knots => "knots",
            Counted::Weights => "weights",
            Counted::BezierPieces => "Bézier pieces (one per non-empty span)",
            Counted::BasisFunctions => "basis functions",
            Counted::NetRows => "rows of control points (t-direction)",
            Counted::NetColumns => "control points per row (u-direction)",
            Counted::WeightRows => "rows of weights (t-direction)",
            Counted::WeightColumns => "weights per row (u-direction)",
            Counted::EdgeSamples => "samples along the edge",
            Counted::IntervalsT => "tessellation intervals in t",
            Counted::IntervalsU => "tessellation intervals in u",
            Counted::BlossomArguments => "blossom arguments (one per degree)",
            Counted::HermiteData => "Hermite data (generator and tangent plane)",
            Counted::HermiteParameters => "interpolation parameters (one per datum)",
        })
    }
}

impl fmt::Display for Parameter {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Parameter::T => "t",
            Parameter::U => "u",
        })
    }
}

impl fmt::Display for ReferencePlane {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            ReferencePlane::Alpha => "reference plane α",
            ReferencePlane::Beta => "reference plane β",
            ReferencePlane::Section => "the section plane",
        })
    }
}

impl fmt::Display for Undefined {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Undefined::FinitePoint => "finite point (the point is at infinity)",
            Undefined::FiniteDerivative => "finite derivative (it overflows)",
            Undefined::TangentLine => "tangent line (the points of the penultimate step coincide)",
            Undefined::OsculatingPlane => {
                "osculating plane (the points of the antepenultimate step are collinear)"
            }
            Undefined::Generator => "generator (the planes of the penultimate step coincide)",
            Undefined::RegressionPoint => {
                "point of regression (the planes of the antepenultimate step share a line)"
            }
            Undefined::Curvature => "curvature (a stationary point)",
            Undefined::Torsion => "torsion (no osculating plane, or an overflow)",
            Undefined::TangentPlane => "tangent plane (S_t × S_u vanishes)",
            Undefined::Line => "line (zero, non-finite or off the Klein quadric)",
            Undefined::TangentPlaneConic => {
                "conic in the tangent plane (its control points are collinear: a cone or cylinder)"
            }
        })
    }
}

impl fmt::Display for ElementDefect {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            ElementDefect::PlaneAtInfinity => "a plane at infinity has no bisector",
            ElementDefect::PointOnPlane => "the reference point lies on this plane",
            ElementDefect::SectionPlaneCoincides => "the section plane coincides with this plane",
            ElementDefect::SectionPlaneIsFrame => {
                "the section plane coincides with the frame plane of this leg"
            }
            ElementDefect::NotALine => "not a line (zero, non-finite or off the Klein quadric)",
        })
    }
}

impl fmt::Display for TwoViewDefect {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            TwoViewDefect::CoincidentReferencePlanes => {
                f.write_str("the reference planes coincide")
            }
            TwoViewDefect::GAlphaOffAlpha => f.write_str("G^α does not lie in α"),
            TwoViewDefect::GBetaOffBeta => f.write_str("G^β does not lie in β"),
            TwoViewDefect::CoincidentGeneratorPoints => {
                f.write_str("G^α and G^β coincide, so they span no generator")
            }
            TwoViewDefect::FurtherPointOffReferencePlanes => {
                f.write_str("the further point lies in neither α nor β")
            }
            TwoViewDefect::FurtherPointOnGenerator => {
                f.write_str("the further point lies on the generator")
            }
            TwoViewDefect::TraceOffAlpha => f.write_str("the trace given for α does not lie in α"),
            TwoViewDefect::TraceOffBeta => f.write_str("the trace given for β does not lie in β"),
            TwoViewDefect::TracesSkew => {
                f.write_str("the two traces do not meet, so no plane contains both")
            }
            TwoViewDefect::TracesCoincide => {
                f.write_str("the two traces coincide, so they span no plane")
            }
            TwoViewDefect::TangentPlaneIsReference(p) => {
                write!(
                    f,
                    "the plane through the generator and the further point is {p}"
                )
            }
        }
    }
}

impl fmt::Display for DirectPatchDefect {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            DirectPatchDefect::GeneratorOffTangentPlane { end, incidence } => write!(
                f,
                "generator g{end} does not lie in its tangent plane (incidence {incidence:e})"
            ),
            DirectPatchDefect::GeneratorInReference { end, plane } => {
                write!(f, "generator g{end} lies in {plane}")
            }
            DirectPatchDefect::GeneratorParallelToReference { end, plane } => write!(
                f,
                "generator g{end} is parallel to {plane} (the boundary would pass through infinity)"
            ),
            DirectPatchDefect::GeneratorMeetsAxis { end, incidence } => write!(
                f,
                "generator g{end} meets the line α ∩ β (incidence {incidence:e}): no conic touching it"
            ),
            DirectPatchDefect::NoConicSegment { plane, dependence } => write!(
                f,
                "the Bézier points in {plane} are collinear (dependence {dependence:e}): no conic segment"
            ),
            DirectPatchDefect::EndTangentsMeetOnAxis { incidence } => write!(
                f,
                "the end tangents in α meet on α ∩ β (parallel for parallel planes; incidence {incidence:e}): no conic touches it"
            ),
            DirectPatchDefect::Fold { cosine } => write!(
                f,
                "the neighbouring patches fold back at the joint (cosine {cosine:e})"
            ),
            DirectPatchDefect::NoPositiveRoot { roots } => write!(
                f,
                "no positive Möbius factor (roots {}, {}): the boundary conics touch α ∩ β on opposite sides",
                roots[0], roots[1]
            ),
        }
    }
}

impl fmt::Display for ConicDefect {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            ConicDefect::OffOsculant => {
                "the element is off the osculating plane (for planes: misses the point of regression)"
            }
            ConicDefect::OnTangent => {
                "the element lies on the curve's tangent (for planes: contains the generator)"
            }
            ConicDefect::TangentNotIncident => {
                "the given tangent misses the element or the osculating plane (point of regression)"
            }
            ConicDefect::TangentThroughContact => {
                "the given tangent passes through the contact element"
            }
            ConicDefect::MiddleOffTangent => "the middle element is off the curve's tangent",
            ConicDefect::PointOffAxis => "the point is not on the line α ∩ β",
            ConicDefect::RegressionPointOnAxis => "the point of regression lies on α ∩ β",
        })
    }
}

impl fmt::Display for Argument {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Argument::RowRatio => "row ratio (must be positive and finite)",
            Argument::ContinuationRatio => "continuation ratio (must be positive and finite)",
            Argument::Tolerance => "tolerance (must be non-negative and finite)",
            Argument::Count => "count (must be at least its minimum and within its cap)",
            Argument::Parameter => "parameter (must be finite)",
            Argument::Size => "model size (must be positive and finite)",
            Argument::BlossomArgument => "blossom argument (must be finite)",
            Argument::ConicParameter => "osculating conic parameter (must be finite)",
            Argument::ContinuationShift => "continuation shift (must be finite)",
            Argument::TangentLength => "tangent length (must be non-zero and finite)",
        })
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::NonFinite { at, value } => write!(f, "non-finite value {value} in {at}"),
            Error::ZeroVector { at } => write!(f, "{at} is the zero vector (no point or plane)"),
            Error::Count {
                what,
                expected,
                found,
            } => write!(f, "expected {expected} {what}, found {found}"),
            Error::TooFew { what, min, found } => {
                write!(f, "expected at least {min} {what}, found {found}")
            }
            Error::AllocationFailed { what, count } => {
                write!(f, "cannot allocate {count} {what}")
            }
            Error::Degree { min, max, found } => {
                write!(
                    f,
                    "degree {found} outside the supported range {min}..={max}"
                )
            }
            Error::LevelOutOfRange { level, degree } => write!(
                f,
                "level {level} of the de Casteljau pyramid asked for, the degree is {degree}"
            ),
            Error::IndexOutOfRange { what, index, count } => {
                write!(f, "index {index} outside the {count} {what}")
            }
            Error::KnotsDecreasing {
                index,
                previous,
                value,
            } => write!(
                f,
                "knots decrease at index {index}: {value} follows {previous}"
            ),
            Error::KnotMultiplicity { value, max, found } => write!(
                f,
                "knot {value} has multiplicity {found}, at most {max} allowed"
            ),
            Error::EmptyEndSpan { index, value } => write!(
                f,
                "the end span {index} of the domain is empty (knot {value} repeated)"
            ),
            Error::Degenerate { what, t, u } => match u {
                None => write!(f, "degenerate geometry at t = {t}: no {what}"),
                Some(u) => write!(f, "degenerate surface at (t, u) = ({t}, {u}): no {what}"),
            },
            Error::KnotSpanTooShort { index, length, min } => write!(
                f,
                "knot span ending at index {index} has length {length:e}, below the minimum {min:e}"
            ),
            Error::EmptyDomain { start, end } => {
                write!(f, "empty parameter domain [{start}, {end}]")
            }
            Error::ParameterOutOfDomain {
                parameter,
                value,
                start,
                end,
            } => write!(
                f,
                "parameter {parameter} = {value} outside its domain [{start}, {end}]"
            ),
            Error::FrameOffLeg { index, distance } => write!(
                f,
                "frame element {index} is off the line of control elements {index} and {} (distance {distance:e})",
                index + 1
            ),
            Error::FrameAtEndpoint { index } => write!(
                f,
                "frame element {index} coincides with an end of its leg ({index}, {})",
                index + 1
            ),
            Error::CoincidentElements { index } => {
                write!(f, "control elements {index} and {} coincide", index + 1)
            }
            Error::SingularMatrix { scaled_det } => {
                write!(f, "singular matrix (scale-free determinant {scaled_det:e})")
            }
            Error::BasePoint { t } => write!(f, "the curve has a base point at t = {t}"),
            Error::DegenerateElement { what, index } => {
                write!(f, "element {index} is degenerate: {what}")
            }
            Error::TwoView(defect) => write!(f, "two-view construction: {defect}"),
            Error::DirectPatch(defect) => write!(f, "direct (2, 1) patch: {defect}"),
            Error::G2Hermite(defect) => write!(f, "class-3 Hermite interval: {defect}"),
            Error::Connect(defect) => write!(f, "connect: {defect}"),
            Error::Unroll(defect) => write!(f, "unroll: {defect}"),
            Error::Export(defect) => write!(f, "export: {defect}"),
            Error::HermiteInterval { index, cause } => write!(
                f,
                "Hermite interval {index} (data {index} to {}): {cause}",
                index + 1
            ),
            Error::ParametersNotIncreasing {
                index,
                previous,
                value,
            } => write!(
                f,
                "parameter {index} ({value}) does not exceed its predecessor ({previous})"
            ),
            Error::CoincidentReferencePlanes => write!(f, "the reference planes coincide"),
            Error::ReferenceContainsGenerator { t, plane } => write!(
                f,
                "{plane} contains the generator at t = {t} (its section has a base point there)"
            ),
            Error::SharedGenerator { t } => write!(
                f,
                "both reference planes contain the generator at t = {t} (α ∩ β is a generator)"
            ),
            Error::PatchAtInfinity { t, plane } => {
                write!(f, "the section with {plane} reaches infinity at t = {t}")
            }
            Error::TrimCurvesMeet { t } => write!(
                f,
                "the trim curves meet at t = {t} (u₀(t) = u₁(t): a generator segment of length zero)"
            ),
            Error::TrimCurveAtInfinity { t, curve } => {
                write!(f, "{curve} passes through infinity at t = {t}")
            }
            Error::TrimSegmentAtInfinity { t } => write!(
                f,
                "the generator segment between the trim curves passes through infinity at t = {t} (their weights have opposite signs)"
            ),
            Error::CuspidalEdge { start, end } => write!(
                f,
                "the patch contains the line of regression (a cuspidal edge) for t in [{start}, {end}]"
            ),
            Error::PlaneThroughVertex { plane } => write!(
                f,
                "{plane} passes through the vertex of the cone: its section is the vertex alone"
            ),
            Error::VertexInCurvePlane => {
                write!(
                    f,
                    "the vertex lies in the plane of the curve: the cone is that plane"
                )
            }
            Error::VertexOnTangent { t } => write!(
                f,
                "the vertex lies on the tangent line at t = {t}: no tangent plane of the cone there"
            ),
            Error::NotBezierKnots { domain, spans } => write!(
                f,
                "a Bézier curve needs the single span [0, 1], the knots have {spans} spans over [{}, {}]",
                domain.0, domain.1
            ),
            Error::GeneratorJump { knot } => write!(
                f,
                "knot {knot} has multiplicity equal to the degree: the tangent element (a developable's generator, a curve's tangent) jumps there (split the curve first)"
            ),
            Error::InvalidArgument { what, value } => write!(f, "invalid {what}: {value}"),
            Error::BufferLength { expected, found } => {
                write!(f, "buffer of length {found}, expected {expected}")
            }
            Error::NotRuled { degrees } => write!(
                f,
                "a ruled surface (degree 1 in t or u) is needed, the degrees are {degrees:?}"
            ),
            Error::DomainMismatch { first, second } => write!(
                f,
                "the domains [{}, {}] and [{}, {}] differ",
                first.0, first.1, second.0, second.1
            ),
            Error::ConicPair { condition, size } => write!(
                f,
                "no cubic developable through the two conics: {condition} (size {size:e})"
            ),
            Error::OsculatingConic(defect) => write!(f, "osculating conic: {defect}"),
            Error::Envelope(defect) => write!(f, "connecting developable: {defect}"),
            Error::NotPlanar {
                deviation,
                tolerance,
            } => write!(
                f,
                "the curve is not planar: a control point lies {deviation:e} from the fitted plane (tolerance {tolerance:e})"
            ),
            Error::PlaneNotUnique { ratio } => write!(
                f,
                "the curve is straight or a point: its plane is not unique (σ₃/σ₁ = {ratio:e})"
            ),
            Error::TangentPatchAtInfinity { t } => write!(
                f,
                "the tangent-developable patch reaches infinity at t = {t}"
            ),
            Error::MeshTooLarge { nt, nu } => {
                write!(f, "a tessellation with {nt} × {nu} intervals is too large")
            }
        }
    }
}

impl std::error::Error for Error {}

/// Checks that every component of a vector is finite.
pub(crate) fn check_finite(v: glam::DVec4, index: usize) -> Result<(), Error> {
    check_finite_at(v, Index::Element(index))
}

/// [`check_finite`] with any location.
pub(crate) fn check_finite_at(v: glam::DVec4, at: Index) -> Result<(), Error> {
    for value in v.to_array() {
        if !value.is_finite() {
            return Err(Error::NonFinite { at, value });
        }
    }
    Ok(())
}

/// Checks that a homogeneous vector is finite and non-zero.
pub(crate) fn check_homogeneous(v: glam::DVec4, index: usize) -> Result<(), Error> {
    check_homogeneous_at(v, Index::Element(index))
}

/// [`check_homogeneous`] with any location.
pub(crate) fn check_homogeneous_at(v: glam::DVec4, at: Index) -> Result<(), Error> {
    check_finite_at(v, at)?;
    if v == glam::DVec4::ZERO {
        return Err(Error::ZeroVector { at });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn display_names_the_numbers() {
        let e = Error::Count {
            what: Counted::Knots,
            expected: 7,
            found: 6,
        };
        assert_eq!(e.to_string(), "expected 7 knots, found 6");
        let e = Error::ParameterOutOfDomain {
            parameter: Parameter::T,
            value: 2.0,
            start: 0.0,
            end: 1.0,
        };
        assert!(e.to_string().contains('2'));
    }

    #[test]
    fn checks() {
        assert!(
            check_homogeneous(glam::DVec4::ZERO, 3)
                == Err(Error::ZeroVector {
                    at: Index::Element(3)
                })
        );
        assert!(matches!(
            check_homogeneous(glam::DVec4::new(f64::NAN, 0.0, 0.0, 1.0), 1),
            Err(Error::NonFinite {
                at: Index::Element(1),
                ..
            })
        ));
        assert!(check_homogeneous(glam::DVec4::W, 0).is_ok());
    }
}
