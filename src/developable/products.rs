//! The multilinear wedge products of Bernstein sums behind the section
//! curves (eq. 10–11) and the line of regression ([notes](crate::math) §3–4),
//! written once for both forms (a Bézier curve is a one-span B-spline) and
//! both kinds: C ∧ C′ ∧ γ is the section of a curve of planes with a plane
//! γ and the cone from a point γ over a curve of points; C ∧ C′ ∧ C″ is
//! the line of regression of a curve of planes and the osculating planes
//! of a curve of points.

use glam::DVec4;

use crate::{CurveForm, Element, Error, KnotVector, MAX_DEGREE, RationalCurve};

/// Checks that a dual curve of degree m yields a point curve of degree
/// k·m − c (sections: 2m − 2, the line of regression: 3m − 6) of degree
/// 1 … [`MAX_DEGREE`].
pub(crate) fn check_product_degree(m: usize, k: usize, c: usize) -> Result<(), Error> {
    let min = c / k + 1;
    if m < min || k * m - c > MAX_DEGREE {
        return Err(Error::Degree {
            min,
            max: (MAX_DEGREE + c) / k,
            found: m,
        });
    }
    Ok(())
}

use crate::curve::binomial;
use crate::projective::{rescaled, wedge_vectors};

/// The Bézier points of a planar section C(t) = `U_l`(t) ∧ `U_r`(t) ∧ γ of a
/// dual Bézier curve of degree m (eq. 9–11):
///
/// ```text
/// P_k(γ) = 1/C(2m−2, k) · Σ_{i+j=k, 0≤i,j≤m−1} C(m−1, i)·C(m−1, j) · Bᵢ* ∧ Bⱼ₊₁* ∧ γ,   k = 0 … 2m−2
/// ```
///
/// Requires m ≥ 1 (m = 1 gives the single point B₀* ∧ B₁* ∧ γ). The
/// caller divides the control vectors by one common factor beforehand (see
/// [`common_factor`]) so that the triple products cannot overflow.
pub(crate) fn section_vectors(b: &[DVec4], gamma: DVec4) -> Vec<DVec4> {
    // γ is used as given: its scale sets the ratio of the two rows of a
    // conversion (eq. 12), which the caller controls.
    let m = b.len() - 1;
    let p = 2 * m - 2;
    let mut out = vec![DVec4::ZERO; p + 1];
    for i in 0..m {
        for j in 0..m {
            let w = binomial(m - 1, i) * binomial(m - 1, j);
            out[i + j] += w * wedge_vectors(b[i], b[j + 1], gamma);
        }
    }
    for (k, v) in out.iter_mut().enumerate() {
        *v /= binomial(p, k);
    }
    out
}

/// The Bézier points of the line of regression of a dual Bézier curve of
/// degree m ≥ 2 ([notes](crate::math) §3), the wedge of the three planes of the
/// antepenultimate de Casteljau step:
///
/// ```text
/// R_l = Σ_{i+j+k=l} C(m−2, i)·C(m−2, j)·C(m−2, k) / C(3m−6, l) · Bᵢ* ∧ Bⱼ₊₁* ∧ Bₖ₊₂*,   l = 0 … 3m−6
/// ```
/// (control vectors pre-scaled by one common factor, see [`common_factor`]).
pub(crate) fn regression_vectors(b: &[DVec4]) -> Vec<DVec4> {
    let m = b.len() - 1;
    let a = m - 2;
    let p = 3 * a;
    let mut out = vec![DVec4::ZERO; p + 1];
    for i in 0..=a {
        for j in 0..=a {
            for k in 0..=a {
                let w = binomial(a, i) * binomial(a, j) * binomial(a, k);
                out[i + j + k] += w * wedge_vectors(b[i], b[j + 1], b[k + 2]);
            }
        }
    }
    for (l, v) in out.iter_mut().enumerate() {
        *v /= binomial(p, l);
    }
    out
}

/// The factor that [`common_factor`] divides by: 1 while the largest
/// modulus s of the control vectors lies in [1e-100, 1e100] (then a triple
/// product stays within 1e±300 and the documented identities such as
/// C = U ∧ U′ ∧ γ / m hold with the vectors as given), s otherwise.
pub(crate) fn common_factor(control: &[DVec4]) -> f64 {
    let s = control
        .iter()
        .map(|v| v.abs().max_element())
        .fold(0.0_f64, f64::max);
    crate::projective::taming_factor(s)
}

/// Negates all vectors when their weights sum to a negative number: X and
/// −X describe the same curve, and positive weights are what NURBS
/// consumers expect. Apply to a whole curve, never to one span of it.
pub(crate) fn prefer_positive_weights(v: &mut [DVec4]) {
    if v.iter().map(|x| x.w).sum::<f64>() < 0.0 {
        for x in v.iter_mut() {
            *x = -*x;
        }
    }
}

/// A joined curve before validation: its knot vector, raw control
/// vectors (possibly zero) and the raw per-span Bézier vectors.
pub(crate) struct JoinedSpans {
    pub knots: crate::KnotVector,
    pub control: Vec<DVec4>,
    pub pieces: Vec<Piece>,
}

/// One span [a, b] of a curve with its Bézier vectors in the local
/// parameter s = (t − a)/(b − a).
pub(crate) struct Piece {
    pub a: f64,
    pub b: f64,
    pub vectors: Vec<DVec4>,
}

/// Per-span products computed from the Bézier pieces of a curve (Bézier:
/// one span over [0, 1]), joined over the clamped knot vector of the given
/// degree whose interior knots have multiplicity `multiplicity(μ)` (μ: the
/// knot's multiplicity in the curve). Each span's Bézier vectors
/// `piece(b)` are in the span's local parameter s = (t − a)/h; a product of
/// r derivatives picks up hʳ, so they are divided by `h^power` ([notes](crate::math)
/// §4: the span-length factor) before joining.
pub(crate) fn join_spans_raw<C: CurveForm>(
    curve: &C,
    degree: usize,
    multiplicity: impl Fn(usize) -> usize,
    power: i32,
    piece: impl Fn(&[DVec4]) -> Vec<DVec4>,
) -> Result<JoinedSpans, Error> {
    let (a, b) = curve.domain();
    let mut knots = vec![a; degree + 1];
    for (value, mu) in curve.knot_vector().distinct() {
        if value > a && value < b {
            knots.extend(std::iter::repeat_n(value, multiplicity(mu)));
        }
    }
    knots.extend(std::iter::repeat_n(b, degree + 1));
    let knots = KnotVector::new(degree, knots)?;
    let mut pieces = Vec::new();
    // One common factor for all spans keeps the joined curve continuous.
    let common = common_factor(curve.control_vectors());
    curve.visit_bezier_pieces(&mut |lo, hi, bezier| {
        let scale = (hi - lo).powi(power);
        let scaled: Vec<DVec4> = bezier.iter().map(|v| *v / common).collect();
        let vectors = piece(&scaled).into_iter().map(|v| v / scale).collect();
        pieces.push(Piece {
            a: lo,
            b: hi,
            vectors,
        });
    });
    let raw: Vec<&[DVec4]> = pieces.iter().map(|p| p.vectors.as_slice()).collect();
    let control = crate::curve::assemble_pieces(&knots, &raw)?;
    Ok(JoinedSpans {
        knots,
        control,
        pieces,
    })
}

/// The kind dual to a curve's elements.
pub(crate) type Dual<C> = <<C as RationalCurve>::Element as Element>::Dual;

/// Errors with the first interior knot of multiplicity ≥ m: the tangent
/// element C ∧ C′ jumps there (for a curve of planes: the generator).
pub(crate) fn check_generator_jumps<C: CurveForm>(curve: &C) -> Result<(), Error> {
    let m = curve.degree();
    let (a, b) = curve.domain();
    match curve
        .knot_vector()
        .distinct()
        .into_iter()
        .find(|&(value, mu)| value > a && value < b && mu >= m)
    {
        Some((knot, _)) => Err(Error::GeneratorJump { knot }),
        None => Ok(()),
    }
}

/// The curve of the dual kind C(t) ∧ C′(t) ∧ γ (eq. 9–11): for a curve of
/// planes the section with the plane γ, for a curve of points the cone of
/// planes from the point γ. Degree 2m − 2, knots of multiplicity m − 1 + μ.
pub(crate) fn tangent_wedge<C: CurveForm>(
    curve: &C,
    gamma: C::Element,
) -> Result<C::With<Dual<C>>, Error> {
    check_end_incidence(curve, gamma.vector())?;
    let mut joined = tangent_wedge_raw(curve, gamma.vector())?;
    prefer_positive_weights(&mut joined.control);
    let zero = joined.control.contains(&DVec4::ZERO);
    C::assemble(joined.knots, joined.control).map_err(|e| {
        // A plane through a cone's vertex: the section is the vertex alone.
        if zero {
            through_fixed_osculant(curve, gamma.vector(), crate::ReferencePlane::Section)
                .unwrap_or(e)
        } else {
            e
        }
    })
}

/// Errors where γ contains the first or last tangent element C ∧ C′ (a
/// section plane through an end generator; dually, a vertex on an end
/// tangent line): the product's end vector vanishes there. Scale-free:
/// |A ∧ B ∧ γ| ≤ τ·‖A‖‖B‖‖γ‖ for the penultimate vectors A, B (each
/// rescaled), τ = [`DEPENDENCE_TOLERANCE`](crate::DEPENDENCE_TOLERANCE).
fn check_end_incidence<C: CurveForm>(curve: &C, gamma: DVec4) -> Result<(), Error> {
    let (start, end) = curve.domain();
    let g = rescaled(gamma);
    for t in [start, end] {
        curve
            .tangent(t)
            .map_err(|e| coincident_end_elements(curve, t).unwrap_or(e))?;
        let [a, b] = curve.penultimate(t)?;
        let (a, b) = (rescaled(a), rescaled(b));
        let w = wedge_vectors(a, b, g);
        if w.length() <= crate::DEPENDENCE_TOLERANCE * a.length() * b.length() * g.length() {
            return Err(if <C::Element as Element>::KIND == "point" {
                Error::VertexOnTangent { t }
            } else {
                Error::ReferenceContainsGenerator {
                    t,
                    plane: crate::ReferencePlane::Section,
                }
            });
        }
    }
    Ok(())
}

/// [`Error::CoincidentElements`] when the tangent element at an end of the
/// domain is undefined because the two control elements there coincide
/// (the penultimate elements at the end of a clamped curve are its first
/// or last two control vectors), `None` otherwise.
pub(crate) fn coincident_end_elements<C: RationalCurve>(curve: &C, t: f64) -> Option<Error> {
    let (start, end) = curve.domain();
    let v = curve.control_vectors();
    let n = v.len();
    let index = if t == start {
        0
    } else if t == end {
        n.checked_sub(2)?
    } else {
        return None;
    };
    let pen = curve.penultimate(t).ok()?;
    let same_as_control = pen == [v[index], v[index + 1]];
    let coincide =
        crate::projective_distance(v[index], v[index + 1]) <= crate::DEPENDENCE_TOLERANCE;
    (same_as_control && coincide).then_some(Error::CoincidentElements { index })
}

/// Whether the curve's osculant is one fixed element incident with γ: for a
/// curve of planes, a cone whose vertex lies on the plane γ (every
/// generator meets γ at the vertex, so the section is that point alone);
/// for a curve of points, a planar curve and a point γ in its plane (the
/// projecting "cone" is that plane). Then a product C ∧ C′ ∧ γ has zero
/// Bernstein coefficients. Checked at both ends of the domain, with the
/// scale-free [`INCIDENCE_TOLERANCE`](crate::INCIDENCE_TOLERANCE).
pub(crate) fn fixed_osculant_on<C: RationalCurve>(curve: &C, gamma: DVec4) -> bool {
    let (start, end) = curve.domain();
    let (Ok(p), Ok(q)) = (curve.osculant(start), curve.osculant(end)) else {
        return false;
    };
    let Ok(g) = C::Element::from_vector(gamma) else {
        return false;
    };
    p.coincides(q) && g.is_incident_within(p, crate::INCIDENCE_TOLERANCE)
}

/// The error for a product with a zero Bernstein coefficient caused by
/// [`fixed_osculant_on`], `None` for other causes.
pub(crate) fn through_fixed_osculant<C: RationalCurve>(
    curve: &C,
    gamma: DVec4,
    plane: crate::ReferencePlane,
) -> Option<Error> {
    if !fixed_osculant_on(curve, gamma) {
        return None;
    }
    if <C::Element as Element>::KIND == "point" {
        return Some(Error::VertexInCurvePlane);
    }
    // A cylinder's vertex is at infinity: a plane parallel to its
    // generators gives a section through infinity, reported as such.
    let finite = curve
        .osculant(curve.domain().0)
        .is_ok_and(|v| v.vector().w.abs() > crate::DEPENDENCE_TOLERANCE * v.vector().length());
    finite.then_some(Error::PlaneThroughVertex { plane })
}

/// [`tangent_wedge`] before validation, with γ as a raw vector (its scale
/// sets the ratio of the two rows of a conversion).
pub(crate) fn tangent_wedge_raw<C: CurveForm>(
    curve: &C,
    gamma: DVec4,
) -> Result<JoinedSpans, Error> {
    let m = curve.degree();
    check_product_degree(m, 2, 2)?;
    check_generator_jumps(curve)?;
    join_spans_raw(
        curve,
        2 * m - 2,
        |mu| m - 1 + mu,
        1,
        |b| section_vectors(b, gamma),
    )
}

/// The curve of the dual kind C(t) ∧ C′(t) ∧ C″(t) (up to a factor): for a
/// curve of planes the line of regression, for a curve of points its
/// osculating planes (the dual curve of its tangent developable). Degree
/// 3m − 6, knots of multiplicity 2m − 4 + μ (interior knots of
/// multiplicity ≤ m − 2 only).
pub(crate) fn osculating_wedge<C: CurveForm>(curve: &C) -> Result<C::With<Dual<C>>, Error> {
    let m = curve.degree();
    check_product_degree(m, 3, 6)?;
    let (a, b) = curve.domain();
    for (value, mu) in curve.knot_vector().distinct() {
        if value > a && value < b && mu >= m - 1 {
            return Err(Error::KnotMultiplicity {
                value,
                max: m - 2,
                found: mu,
            });
        }
    }
    // An undefined osculant at an end (e.g. equal consecutive control
    // elements there) would be a zero end vector: name it.
    for t in [a, b] {
        curve
            .osculant(t)
            .map_err(|e| coincident_end_elements(curve, t).unwrap_or(e))?;
    }
    let mut joined = join_spans_raw(curve, 3 * m - 6, |mu| 2 * m - 4 + mu, 3, regression_vectors)?;
    prefer_positive_weights(&mut joined.control);
    C::assemble(joined.knots, joined.control)
}
