//! The multilinear wedge products of Bernstein sums behind the section
//! curves (eq. 10–11) and the line of regression (`MATH.md` §3–4).

use glam::DVec4;

use crate::{Error, MAX_DEGREE};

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
use crate::projective::wedge_vectors;

/// The Bézier points of a planar section C(t) = `U_l`(t) ∧ `U_r`(t) ∧ γ of a
/// dual Bézier curve of degree m (eq. 9–11):
///
/// ```text
/// P_k(γ) = 1/C(2m−2, k) · Σ_{i+j=k, 0≤i,j≤m−1} C(m−1, i)·C(m−1, j) · Bᵢ* ∧ Bⱼ₊₁* ∧ γ,   k = 0 … 2m−2
/// ```
///
/// Requires m ≥ 1 (m = 1 gives the single point B₀* ∧ B₁* ∧ γ). The
/// caller divides the control vectors by one common factor beforehand (see
/// [`common_scale`]) so that the triple products cannot overflow.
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
/// degree m ≥ 2 (`MATH.md` §3), the wedge of the three planes of the
/// antepenultimate de Casteljau step:
///
/// ```text
/// R_l = Σ_{i+j+k=l} C(m−2, i)·C(m−2, j)·C(m−2, k) / C(3m−6, l) · Bᵢ* ∧ Bⱼ₊₁* ∧ Bₖ₊₂*,   l = 0 … 3m−6
/// ```
/// (control vectors pre-scaled by one common factor, see [`common_scale`]).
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

/// The factor that [`common_scale`] divides by: 1 while the largest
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

/// The control vectors divided by [`common_factor`] (one factor for all,
/// so the curve is unchanged): products of three of them can then neither
/// overflow nor underflow.
pub(crate) fn common_scale(control: &[DVec4]) -> Vec<DVec4> {
    let s = common_factor(control);
    control.iter().map(|v| *v / s).collect()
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

/// A joined B-spline point curve before validation: its knot vector, raw
/// control vectors (possibly zero) and the raw per-span Bézier points.
pub(crate) struct JoinedSpans {
    pub knots: crate::KnotVector,
    pub control: Vec<DVec4>,
    pub pieces: Vec<(f64, f64, Vec<DVec4>)>,
}

/// Per-span point curves computed from the Bézier pieces of a dual
/// B-spline, joined over the clamped knot vector of the given degree whose
/// interior knots have multiplicity `multiplicity(μ)` (μ: the knot's
/// multiplicity in the dual curve). Each span's Bézier points `piece(b)`
/// are in the span's local parameter s = (t − a)/h; a product of r
/// derivatives picks up hʳ, so they are divided by `h^power` (`MATH.md`
/// §4: the span-length factor) before joining. Returns the knot vector,
/// the raw control vectors (possibly zero) and the raw per-span Bézier
/// points with their spans.
pub(crate) fn join_spans_raw(
    curve: &crate::DualBSpline,
    degree: usize,
    multiplicity: impl Fn(usize) -> usize,
    power: i32,
    piece: impl Fn(&[DVec4]) -> Vec<DVec4>,
) -> Result<JoinedSpans, crate::Error> {
    use crate::{KnotVector, RationalCurve};
    let (a, b) = curve.domain();
    let mut knots = vec![a; degree + 1];
    for (value, mu) in curve.knots().distinct() {
        if value > a && value < b {
            knots.extend(std::iter::repeat_n(value, multiplicity(mu)));
        }
    }
    knots.extend(std::iter::repeat_n(b, degree + 1));
    let knots = KnotVector::try_new(knots, degree)?;
    let mut pieces = Vec::new();
    // One common factor for all spans keeps the joined curve continuous.
    let common = common_factor(curve.control_vectors());
    curve.visit_bezier_pieces(&mut |lo, hi, bezier| {
        let scale = (hi - lo).powi(power);
        let scaled: Vec<DVec4> = bezier.iter().map(|v| *v / common).collect();
        let vectors: Vec<DVec4> = piece(&scaled).into_iter().map(|v| v / scale).collect();
        pieces.push((lo, hi, vectors));
    });
    let raw: Vec<&[DVec4]> = pieces.iter().map(|(_, _, v)| v.as_slice()).collect();
    let control = crate::curve::assemble_pieces(&knots, &raw)?;
    Ok(JoinedSpans {
        knots,
        control,
        pieces,
    })
}

/// [`join_spans_raw`] validated as a B-spline point curve.
pub(crate) fn join_spans(
    curve: &crate::DualBSpline,
    degree: usize,
    multiplicity: impl Fn(usize) -> usize,
    power: i32,
    piece: impl Fn(&[DVec4]) -> Vec<DVec4>,
) -> Result<crate::BSplineCurve, crate::Error> {
    let mut joined = join_spans_raw(curve, degree, multiplicity, power, piece)?;
    prefer_positive_weights(&mut joined.control);
    crate::BSplineCurve::try_new(joined.knots, joined.control)
}
