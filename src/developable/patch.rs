//! Conversion of a dual Bézier or B-spline developable into the rational
//! tensor-product form of degree (2m − 2, 1) ([Pottmann & Farin 1995], §5,
//! eq. 9–12; [notes](crate::math) §4).
//!
//! [Pottmann & Farin 1995]: https://doi.org/10.1016/0167-8396(94)00031-M

use glam::DVec4;

use super::products::{JoinedSpans, Piece, regression_vectors, tangent_wedge_raw};
use crate::curve::{bernstein_roots, bezier_value};
use crate::error::ReferencePlane;
use crate::projective::wedge_vectors;
use crate::{CurveForm, Element, Error, KnotVector, Plane};

/// Relative size below which a row vector at a root of its weight counts
/// as zero (a base point rather than a point at infinity). The weight's
/// root is found to a few ulps and the row passes through zero linearly,
/// so a base point leaves ‖C(t*)‖ ≈ 1e-16·scale; a true point at infinity
/// leaves a value of the order of the scale.
const BASE_POINT_TOLERANCE: f64 = 1e-9;

/// Options of [`ToTensorProduct::to_tensor_product_with`](crate::ToTensorProduct::to_tensor_product_with).
///
/// ```
/// use developable::Conversion;
/// let c = Conversion { ratio: 2.0, ..Conversion::default() };
/// assert!(!c.allow_cuspidal_edge);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Conversion {
    /// The ratio λ > 0 of the β row to the α row (eq. 12): it only
    /// reparameterizes the generators, u ↦ λu/((1 − u) + λu). Default 1.
    pub ratio: f64,
    /// Convert a patch that contains part of the line of regression (the
    /// cuspidal edge, where the surface folds back) instead of failing
    /// with [`Error::CuspidalEdge`]. Default `false`.
    pub allow_cuspidal_edge: bool,
}

impl Default for Conversion {
    fn default() -> Self {
        Conversion {
            ratio: 1.0,
            allow_cuspidal_edge: false,
        }
    }
}

fn check_inputs(m: usize, alpha: Plane, beta: Plane, ratio: f64) -> Result<(), Error> {
    super::products::check_product_degree(m, 2, 2)?;
    if !(ratio > 0.0 && ratio.is_finite()) {
        return Err(Error::InvalidArgument {
            what: crate::Argument::RowRatio,
            value: ratio,
        });
    }
    // Exact coincidence only (within rounding): the homogeneous angle of two
    // planes far from the origin is tiny even when they are far apart.
    if alpha.coincides_within(beta, crate::DEPENDENCE_TOLERANCE) {
        return Err(Error::CoincidentReferencePlanes);
    }
    Ok(())
}

/// The first parameter where a row's weight vanishes, and whether the
/// whole row vector vanishes there (a base point).
fn first_weight_root(pieces: &[Piece]) -> Option<(f64, bool)> {
    let scale = pieces
        .iter()
        .flat_map(|p| p.vectors.iter().map(|x| x.length()))
        .fold(0.0_f64, f64::max);
    let mut best: Option<(f64, bool)> = None;
    for Piece { a, b, vectors } in pieces {
        let w: Vec<f64> = vectors.iter().map(|v| v.w).collect();
        let mut roots = Vec::new();
        if !bernstein_roots(&w, *a, *b, scale, &mut roots) {
            roots.push(*a); // the weight vanishes on the whole span
        }
        for t in roots {
            if best.is_some_and(|(t0, _)| t0 <= t) {
                continue;
            }
            let value = bezier_value(vectors, (t - a) / (b - a));
            best = Some((t, value.length() <= BASE_POINT_TOLERANCE * scale));
        }
    }
    best
}

/// The two rows of eq. 12 (the sections with α and β) after checking the
/// inputs, base points and infinity: errors for α = β, a bad ratio, a
/// generator jump, a reference plane containing a generator (or both, or an
/// undefined generator) and a section through infinity, each with the first
/// such parameter.
fn finite_rows<C: CurveForm<Element = Plane>>(
    curve: &C,
    alpha: Plane,
    beta: Plane,
    ratio: f64,
) -> Result<[JoinedSpans; 2], Error> {
    check_inputs(curve.degree(), alpha, beta, ratio)?;
    let rows = [
        tangent_wedge_raw(curve, alpha.homogeneous())?,
        tangent_wedge_raw(curve, beta.homogeneous())?,
    ];
    let roots = [
        first_weight_root(&rows[0].pieces),
        first_weight_root(&rows[1].pieces),
    ];
    let (start, end) = curve.domain();
    if let (Some((ta, true)), Some((tb, true))) = (roots[0], roots[1])
        && (ta - tb).abs() <= 1e-9 * (end - start)
    {
        // Both rows vanish: either the generator itself is undefined there
        // (two coincident planes of the penultimate step, e.g. equal
        // consecutive control planes at an end) or α ∩ β is that generator.
        curve
            .tangent(ta)
            .map_err(|e| super::products::coincident_end_elements(curve, ta).unwrap_or(e))?;
        return Err(Error::SharedGenerator { t: ta });
    }
    for (root, plane) in roots
        .iter()
        .zip([ReferencePlane::Alpha, ReferencePlane::Beta])
    {
        match *root {
            Some((t, true)) => return Err(Error::ReferenceContainsGenerator { t, plane }),
            Some((t, false)) => return Err(Error::PatchAtInfinity { t, plane }),
            None => {}
        }
    }
    // A reference plane through a cone's vertex gives the vertex alone as
    // its row — a valid boundary (the patch runs from the apex) unless a
    // Bernstein coefficient of the row's weight vanishes: a zero vector.
    for (row, (gamma, plane)) in rows
        .iter()
        .zip([(alpha, ReferencePlane::Alpha), (beta, ReferencePlane::Beta)])
    {
        if row.control.contains(&DVec4::ZERO)
            && let Some(e) =
                super::products::through_fixed_osculant(curve, gamma.homogeneous(), plane)
        {
            return Err(e);
        }
    }
    Ok(rows)
}

/// The control net of the (2m − 2, 1) patch between α and β (eq. 12), as
/// the surface layer builds it into a `RationalSurface`: the t-knot vector
/// and, per t-index, the points in α (u = 0) and in β (u = 1).
pub(crate) struct PatchNet {
    pub knots: KnotVector,
    pub net: Vec<Vec<DVec4>>,
}

/// The net of the developable patch between α and β (eq. 12; see
/// `ToTensorProduct::to_tensor_product`): the rows after the checks of
/// [`finite_rows`] and the cuspidal-edge check, oriented so that u ∈ [0, 1]
/// runs through the finite segment between α and β, with the ratio applied.
pub(crate) fn patch_net<C: CurveForm<Element = Plane>>(
    curve: &C,
    alpha: Plane,
    beta: Plane,
    options: &Conversion,
) -> Result<PatchNet, Error> {
    let [a, b] = finite_rows(curve, alpha, beta, options.ratio)?;
    if !options.allow_cuspidal_edge
        && let Some(&(start, end)) = cuspidal_in(curve, alpha, beta, &a.pieces, &b.pieces).first()
    {
        return Err(Error::CuspidalEdge { start, end });
    }
    // No root: each weight has one sign over the domain. Equal signs make
    // (1 − u)·w_α + u·w_β ≠ 0 for u ∈ [0, 1].
    // The weight at the start of the domain is the first Bézier weight.
    let (wa, wb) = (
        a.pieces[0].vectors[0].w.signum(),
        b.pieces[0].vectors[0].w.signum(),
    );
    // Same sign for both rows, and positive weights (what NURBS consumers expect).
    let ratio = options.ratio;
    let (fa, fb) = (wa, if wa == wb { ratio * wa } else { -ratio * wa });
    let net = a
        .control
        .into_iter()
        .zip(b.control)
        .map(|(x, y)| vec![x * fa, y * fb])
        .collect();
    Ok(PatchNet {
        knots: a.knots,
        net,
    })
}

/// The parameter intervals where the line of regression lies inside the
/// patch between α and β (see [`cuspidal_intervals`]), from the rows'
/// Bézier pieces.
pub(crate) fn cuspidal_in<C: CurveForm<Element = Plane>>(
    curve: &C,
    alpha: Plane,
    beta: Plane,
    rows_a: &[Piece],
    rows_b: &[Piece],
) -> Vec<(f64, f64)> {
    let (al, be) = (alpha.homogeneous(), beta.homogeneous());
    let common = super::products::common_factor(curve.control_vectors());
    // The Bernstein coefficients of R (degree 3m − 6 ≤ 45 for m ≤ 17,
    // within the root finder's MAX_ROOT_DEGREE).
    let mut regression = Vec::new();
    curve.visit_bezier_pieces(&mut |_, _, bezier| {
        let scaled: Vec<DVec4> = bezier.iter().map(|v| *v / common).collect();
        regression.push(regression_vectors(&scaled));
    });
    let scale = |v: &[DVec4]| v.iter().map(|x| x.length()).fold(0.0_f64, f64::max);
    let mut out: Vec<(f64, f64)> = Vec::new();
    for ((r, pa), pb) in regression.iter().zip(rows_a).zip(rows_b) {
        let (lo, hi) = (pa.a, pa.b);
        // Sign changes of the inside test happen only at roots of its
        // factors α·R, β·R, β·A, α·B (A, B: the rows; their weights have
        // no roots once the patch is finite).
        let mut breaks = vec![lo, hi];
        let factors = [(&pa.vectors, be), (&pb.vectors, al), (r, al), (r, be)];
        for (vectors, plane) in factors {
            let f: Vec<f64> = vectors.iter().map(|v| v.dot(plane)).collect();
            // A factor that vanishes identically makes the test false on the span.
            bernstein_roots(&f, lo, hi, scale(vectors) * plane.length(), &mut breaks);
        }
        breaks.retain(|t| t.is_finite());
        breaks.sort_by(f64::total_cmp);
        breaks.dedup();
        for w in breaks.windows(2) {
            let (t0, t1) = (w[0], w[1]);
            let t = 0.5 * (t0 + t1);
            let s = (t - lo) / (hi - lo);
            // R(t) from the antepenultimate planes (the same point as the
            // Bernstein form, up to a positive factor).
            let Ok([u0, u1, u2]) = curve.antepenultimate(t) else {
                continue;
            };
            let r = wedge_vectors(u0 / common, u1 / common, u2 / common);
            let x = [
                r,
                bezier_value(&pa.vectors, s),
                bezier_value(&pb.vectors, s),
            ];
            if inside(x, al, be) {
                match out.last_mut() {
                    Some(last) if last.1 >= t0 => last.1 = t1,
                    _ => out.push((t0, t1)),
                }
            }
        }
    }
    out
}

/// Whether the point R lies strictly inside the segment of its generator
/// between A ∈ α and B ∈ β (all on one line): with Â = A/`w_A`, B̂ = B/`w_B`,
/// R̂ = (1 − u)·Â + u·B̂ has u = α·R̂/α·B̂ and 1 − u = β·R̂/β·Â, so
///
/// ```text
/// 0 < u < 1   ⇔   (α·R)(β·R)(α·B)(β·A)·w_A·w_B > 0
/// ```
///
/// (the squares `w_R`² and the two weights' squares dropped). Each factor
/// counts as zero below 1e-12 of its scale (then: not inside).
fn inside([r, a, b]: [DVec4; 3], alpha: DVec4, beta: DVec4) -> bool {
    let sign = |x: f64, scale: f64| {
        if x.abs() <= 1e-12 * scale {
            0.0
        } else {
            x.signum()
        }
    };
    let (la, lb) = (alpha.length(), beta.length());
    let factors = [
        sign(alpha.dot(r), la * r.length()),
        sign(beta.dot(r), lb * r.length()),
        sign(alpha.dot(b), la * b.length()),
        sign(beta.dot(a), lb * a.length()),
        sign(a.w, a.length()),
        sign(b.w, b.length()),
    ];
    factors.iter().product::<f64>() > 0.0
}

/// The parameter intervals [t₀, t₁] on which the patch between α and β
/// contains the line of regression (see
/// [`PlaneCurve::cuspidal_intervals`](crate::PlaneCurve::cuspidal_intervals)).
pub(crate) fn cuspidal_intervals<C: CurveForm<Element = Plane>>(
    curve: &C,
    alpha: Plane,
    beta: Plane,
) -> Result<Vec<(f64, f64)>, Error> {
    let [a, b] = finite_rows(curve, alpha, beta, 1.0)?;
    Ok(cuspidal_in(curve, alpha, beta, &a.pieces, &b.pieces))
}
