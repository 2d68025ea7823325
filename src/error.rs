//! The crate's one error type.

use std::fmt;

/// Everything that can go wrong when building or querying the crate's objects.
///
/// Structural mistakes in the input (wrong counts, bad knots, non-finite
/// coordinates) and degenerate geometry that makes a requested result
/// undefined are both reported here; every variant carries the numbers that
/// identify the problem.
///
/// ```
/// use developable::{Error, KnotVector};
/// let err = KnotVector::try_new(vec![0.0, 1.0, 0.5, 2.0], 1).unwrap_err();
/// assert_eq!(err, Error::KnotsDecreasing { index: 2, previous: 1.0, value: 0.5 });
/// assert!(err.to_string().contains("decrease"));
/// ```
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum Error {
    /// A coordinate is NaN or infinite.
    NonFinite {
        /// Index of the offending element (0 for a single value).
        index: usize,
        /// The offending value.
        value: f64,
    },
    /// A homogeneous vector is zero (it represents no point or plane).
    ZeroVector {
        /// Index of the offending element (0 for a single vector).
        index: usize,
    },
    /// A count does not match what the structure requires.
    Count {
        /// What is counted ("control elements", "knots", "weights", ...).
        what: &'static str,
        /// The count the structure requires.
        expected: usize,
        /// The count that was given.
        found: usize,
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
    /// A knot is smaller than its predecessor.
    KnotsDecreasing {
        /// Index of the knot that decreases.
        index: usize,
        /// The knot before it.
        previous: f64,
        /// The knot itself.
        value: f64,
    },
    /// A knot value occurs more often than the degree allows.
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
    /// A parameter lies outside the curve's domain (or is NaN).
    ParameterOutOfDomain {
        /// The parameter.
        t: f64,
        /// Start of the domain.
        start: f64,
        /// End of the domain.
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
    /// object is undefined (e.g. a tangent line where the derivative is
    /// parallel to the point, a curvature at a point at infinity).
    Degenerate {
        /// What could not be formed.
        what: &'static str,
        /// The parameter.
        t: f64,
    },
    /// An element of the input is degenerate for this construction (a plane
    /// at infinity has no bisector, a reference point lies on a control
    /// plane, …).
    DegenerateElement {
        /// What is wrong with it.
        what: &'static str,
        /// Index of the element.
        index: usize,
    },
    /// The two reference planes α and β of a conversion coincide.
    CoincidentReferencePlanes,
    /// A reference plane contains the generator at t, so its row of the
    /// tensor-product net has a base point (a zero vector) there.
    ReferenceContainsGenerator {
        /// The parameter of the generator.
        t: f64,
        /// 0 for α (u = 0), 1 for β (u = 1).
        plane: usize,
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
        /// 0 for α (u = 0), 1 for β (u = 1).
        plane: usize,
    },
    /// An interior knot of multiplicity m of a dual B-spline of degree m:
    /// the tangent planes are continuous there but the generator jumps, so
    /// the curve must be split there before conversion.
    GeneratorJump {
        /// The knot value.
        knot: f64,
    },
    /// A numeric argument is outside its allowed range (a row ratio or a
    /// continuation ratio that is not positive and finite, say).
    InvalidArgument {
        /// Which argument, and what it must be.
        what: &'static str,
        /// The value given.
        value: f64,
    },
    /// Two buffers that must have equal lengths do not.
    BufferLength {
        /// Length required.
        expected: usize,
        /// Length given.
        found: usize,
    },
    /// A parameter of a surface lies outside its domain (or is NaN).
    SurfaceParameterOutOfDomain {
        /// Which parameter: `"t"` or `"u"`.
        parameter: &'static str,
        /// The parameter's value.
        value: f64,
        /// Start of that parameter's domain.
        start: f64,
        /// End of that parameter's domain.
        end: f64,
    },
    /// The surface is degenerate at (t, u), so the requested object is
    /// undefined (a point at infinity, a normal where `S_t × S_u` vanishes).
    SurfaceDegenerate {
        /// What could not be formed.
        what: &'static str,
        /// The first parameter.
        t: f64,
        /// The second parameter.
        u: f64,
    },
    /// A control point of a surface net has a NaN or infinite coordinate.
    ControlPointNonFinite {
        /// Its index in the t-direction.
        i: usize,
        /// Its index in the u-direction.
        j: usize,
        /// The offending value.
        value: f64,
    },
    /// A control point of a surface net is the zero vector (no point).
    ControlPointZero {
        /// Its index in the t-direction.
        i: usize,
        /// Its index in the u-direction.
        j: usize,
    },
    /// Two curves that must share their parameter domain do not.
    DomainMismatch {
        /// The domain of the first curve.
        first: (f64, f64),
        /// The domain of the second curve.
        second: (f64, f64),
    },
    /// A requested tessellation has more vertices than `u32` indices can
    /// address, or than memory can hold.
    MeshTooLarge {
        /// Intervals in t.
        nt: usize,
        /// Intervals in u.
        nu: usize,
    },
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::NonFinite { index, value } => {
                write!(f, "non-finite value {value} at index {index}")
            }
            Error::ZeroVector { index } => write!(f, "zero homogeneous vector at index {index}"),
            Error::Count {
                what,
                expected,
                found,
            } => write!(f, "expected {expected} {what}, found {found}"),
            Error::Degree { min, max, found } => {
                write!(
                    f,
                    "degree {found} outside the supported range {min}..={max}"
                )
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
            Error::Degenerate { what, t } => {
                write!(f, "degenerate geometry at t = {t}: no {what}")
            }
            Error::KnotSpanTooShort { index, length, min } => write!(
                f,
                "knot span ending at index {index} has length {length:e}, below the minimum {min:e}"
            ),
            Error::EmptyDomain { start, end } => {
                write!(f, "empty parameter domain [{start}, {end}]")
            }
            Error::ParameterOutOfDomain { t, start, end } => {
                write!(f, "parameter {t} outside the domain [{start}, {end}]")
            }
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
            Error::CoincidentReferencePlanes => write!(f, "the reference planes coincide"),
            Error::ReferenceContainsGenerator { t, plane } => write!(
                f,
                "reference plane {} contains the generator at t = {t} (a base point)",
                ["alpha", "beta"][(*plane).min(1)]
            ),
            Error::SharedGenerator { t } => {
                write!(f, "both reference planes contain the generator at t = {t}")
            }
            Error::PatchAtInfinity { t, plane } => write!(
                f,
                "the section with reference plane {} reaches infinity at t = {t}",
                ["alpha", "beta"][(*plane).min(1)]
            ),
            Error::GeneratorJump { knot } => write!(
                f,
                "knot {knot} has multiplicity equal to the degree: the generator jumps there (split the curve first)"
            ),
            Error::InvalidArgument { what, value } => write!(f, "invalid {what}: {value}"),
            Error::BufferLength { expected, found } => {
                write!(f, "buffer of length {found}, expected {expected}")
            }
            Error::SurfaceParameterOutOfDomain {
                parameter,
                value,
                start,
                end,
            } => write!(
                f,
                "surface parameter {parameter} = {value} outside its domain [{start}, {end}]"
            ),
            Error::SurfaceDegenerate { what, t, u } => {
                write!(f, "degenerate surface at (t, u) = ({t}, {u}): no {what}")
            }
            Error::ControlPointNonFinite { i, j, value } => {
                write!(f, "non-finite value {value} in control point ({i}, {j})")
            }
            Error::ControlPointZero { i, j } => {
                write!(f, "control point ({i}, {j}) is the zero vector")
            }
            Error::DomainMismatch { first, second } => write!(
                f,
                "the domains [{}, {}] and [{}, {}] differ",
                first.0, first.1, second.0, second.1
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
    for value in v.to_array() {
        if !value.is_finite() {
            return Err(Error::NonFinite { index, value });
        }
    }
    Ok(())
}

/// Checks that a homogeneous vector is finite and non-zero.
pub(crate) fn check_homogeneous(v: glam::DVec4, index: usize) -> Result<(), Error> {
    check_finite(v, index)?;
    if v == glam::DVec4::ZERO {
        return Err(Error::ZeroVector { index });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn display_names_the_numbers() {
        let e = Error::Count {
            what: "knots",
            expected: 7,
            found: 6,
        };
        assert_eq!(e.to_string(), "expected 7 knots, found 6");
        let e = Error::ParameterOutOfDomain {
            t: 2.0,
            start: 0.0,
            end: 1.0,
        };
        assert!(e.to_string().contains('2'));
    }

    #[test]
    fn checks() {
        assert!(check_homogeneous(glam::DVec4::ZERO, 3) == Err(Error::ZeroVector { index: 3 }));
        assert!(matches!(
            check_homogeneous(glam::DVec4::new(f64::NAN, 0.0, 0.0, 1.0), 1),
            Err(Error::NonFinite { index: 1, .. })
        ));
        assert!(check_homogeneous(glam::DVec4::W, 0).is_ok());
    }
}
