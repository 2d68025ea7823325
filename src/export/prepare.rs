//! The net as STEP and IGES files hold it: clamped knot vectors and
//! positive weights, obtained by knot insertion without changing the surface.

use glam::DVec4;

use crate::curve::RationalCurve;
use crate::error::ExportDefect;
use crate::{Error, KnotVector, RationalSurface};

/// At most this many rounds of knot insertion (each halves the spans under
/// the non-positive weights) before [`ExportDefect::WeightRefinementLimit`].
pub const MAX_WEIGHT_REFINEMENTS: usize = 24;

/// At most this many control points in the refined net.
const MAX_REFINED_POINTS: usize = 1 << 20;

/// Samples of the weight function per non-empty span, per parameter.
const SAMPLES_PER_SPAN: usize = 16;

/// The net that [`write_step`](crate::write_step) and
/// [`write_iges`](crate::write_iges) write for a surface: the same surface
/// with clamped knot vectors (the boundary curves are then the first and
/// last rows and columns) and every weight positive,
///
/// ```text
/// w(t, u) = Σᵢ Σⱼ Nᵢᵖ(t)·Nⱼ^q(u)·wᵢⱼ > 0   ⇒   after refinement every wᵢⱼ > 0
/// ```
///
/// STEP and IGES require positive weights, while a converted developable
/// ([Pottmann & Farin 1995], §5, eq. 12) may have weights of either sign
/// with a weight function of one sign. The steps:
///
/// 1. an unclamped knot vector is clamped over the same domain
///    ([`RationalBSpline::clamped`](crate::RationalBSpline::clamped) on
///    every row or column);
/// 2. the weight function is sampled (16 samples per non-empty span and
///    parameter); if it is negative everywhere the whole net is negated
///    (the same points); a sample that is zero or of the other sign gives
///    [`ExportDefect::NonPositiveWeight`] with that weight and its (t, u);
/// 3. while a weight wᵢⱼ ≤ 0 remains, the midpoints of the non-empty
///    t-spans in the support of Nᵢᵖ are inserted in every column (and,
///    when q ≥ 2, likewise in u: for q = 1 the weights of column j are the
///    values of w on the line u = u_{j+1} and converge under refinement in t
///    alone). Refined control values converge to the function at O(h²), so
///    a positive function gets positive weights after finitely many rounds;
///    after [`MAX_WEIGHT_REFINEMENTS`] rounds (or 2²⁰ control points) the
///    error is [`ExportDefect::WeightRefinementLimit`].
///
/// A surface with clamped knots and positive weights is returned unchanged.
/// Knot insertion is exact up to rounding: the refined surface agrees with
/// the given one to about 1e-15 relative.
///
/// ```
/// use developable::{KnotVector, RationalSurface, exchange_net};
/// use glam::DVec4;
/// // A bilinear-in-u, quadratic-in-t net whose middle weight is −0.2: the
/// // weight function (1 − t)² − 0.4·t(1 − t) + t² is still positive.
/// let p = |x: f64, y: f64, w: f64| DVec4::new(w * x, w * y, 0.0, w);
/// let rows = vec![vec![p(0.0, 0.0, 1.0), p(0.0, 1.0, 1.0)],
///     vec![p(1.0, 0.0, -0.2), p(1.0, 1.0, -0.2)], vec![p(2.0, 0.0, 1.0), p(2.0, 1.0, 1.0)]];
/// let s = RationalSurface::from_bezier_net(rows).unwrap();
/// let e = exchange_net(&s).unwrap();
/// assert!(e.weights().iter().flatten().all(|&w| w > 0.0));
/// let (a, b) = (s.point(0.3, 0.6).unwrap(), e.point(0.3, 0.6).unwrap());
/// assert!((a - b).length() < 1e-14);
/// ```
///
/// [Pottmann & Farin 1995]: https://doi.org/10.1016/0167-8396(94)00031-M
pub fn exchange_net(surface: &RationalSurface) -> Result<RationalSurface, Error> {
    let mut s = clamped_t(surface)?;
    if !s.knots_u().is_clamped() {
        s = clamped_t(&s.transposed())?.transposed();
    }
    if all_positive(&s) {
        return Ok(s);
    }
    let (sign, worst) = weight_sign(&s)?;
    if let Some((weight, t, u)) = worst {
        return Err(Error::Export(ExportDefect::NonPositiveWeight {
            weight,
            t,
            u,
        }));
    }
    if sign < 0.0 {
        let rows = s
            .rows()
            .into_iter()
            .map(|row| row.into_iter().map(|v| -v).collect())
            .collect();
        s = RationalSurface::new(s.knots_t().clone(), s.knots_u().clone(), rows)?;
    }
    let mut rounds = 0;
    while !all_positive(&s) {
        if rounds == MAX_WEIGHT_REFINEMENTS || s.net().len() > MAX_REFINED_POINTS {
            return Err(limit(&s, rounds));
        }
        rounds += 1;
        let (nt, nu) = s.control_counts();
        let bad: Vec<(usize, usize)> = (0..nt)
            .flat_map(|i| (0..nu).map(move |j| (i, j)))
            .filter(|&(i, j)| !(s.weight(i, j).unwrap_or(0.0) > 0.0))
            .collect();
        let new_t = midpoints(s.knots_t(), bad.iter().map(|&(i, _)| i));
        s = match refine_t(&s, &new_t) {
            Ok(r) => r,
            Err(Error::KnotSpanTooShort { .. }) => return Err(limit(&s, rounds)),
            Err(e) => return Err(e),
        };
        if s.degrees().1 >= 2 {
            let new_u = midpoints(s.knots_u(), bad.iter().map(|&(_, j)| j));
            s = match refine_t(&s.transposed(), &new_u) {
                Ok(r) => r.transposed(),
                Err(Error::KnotSpanTooShort { .. }) => return Err(limit(&s, rounds)),
                Err(e) => return Err(e),
            };
        }
    }
    Ok(s)
}

/// The error after `rounds` rounds: the smallest weight left.
fn limit(s: &RationalSurface, rounds: usize) -> Error {
    let weight = s.net().iter().map(|v| v.w).fold(f64::INFINITY, f64::min);
    Error::Export(ExportDefect::WeightRefinementLimit {
        insertions: rounds,
        weight,
    })
}

/// Whether every weight is positive.
fn all_positive(s: &RationalSurface) -> bool {
    s.net().iter().all(|v| v.w > 0.0)
}

/// The sign of the weight function (that of its sample of largest
/// magnitude) and, if a sample is zero or of the other sign, the worst one
/// as (weight·sign, t, u).
#[allow(clippy::type_complexity)]
fn weight_sign(s: &RationalSurface) -> Result<(f64, Option<(f64, f64, f64)>), Error> {
    let (ts, us) = (samples(s.knots_t()), samples(s.knots_u()));
    let mut values = Vec::with_capacity(ts.len() * us.len());
    for &t in &ts {
        for &u in &us {
            values.push((s.eval_homogeneous(t, u)?.w, t, u));
        }
    }
    let sign = values
        .iter()
        .fold((0.0f64, 0.0f64), |(best, sign), &(w, _, _)| {
            if w.abs() > best {
                (w.abs(), w.signum())
            } else {
                (best, sign)
            }
        })
        .1;
    let worst = values
        .iter()
        .map(|&(w, t, u)| (w * sign, t, u))
        .fold(None::<(f64, f64, f64)>, |acc, v| match acc {
            Some(a) if a.0 <= v.0 => Some(a),
            _ => Some(v),
        })
        .filter(|&(w, _, _)| !(w > 0.0));
    Ok((if sign == 0.0 { 1.0 } else { sign }, worst))
}

/// Sample parameters: the ends and `SAMPLES_PER_SPAN` points of every
/// non-empty span.
fn samples(knots: &KnotVector) -> Vec<f64> {
    let (a, b) = knots.domain();
    let mut out = Vec::new();
    let distinct: Vec<f64> = knots
        .distinct()
        .into_iter()
        .map(|(v, _)| v)
        .filter(|&v| v >= a && v <= b)
        .collect();
    for w in distinct.windows(2) {
        for k in 0..SAMPLES_PER_SPAN {
            out.push(w[0] + (w[1] - w[0]) * (k as f64 / SAMPLES_PER_SPAN as f64));
        }
    }
    out.push(b);
    out
}

/// The midpoints of the non-empty spans, inside the domain, in the
/// supports of the basis functions `indices` (sorted, without repeats).
fn midpoints(knots: &KnotVector, indices: impl Iterator<Item = usize>) -> Vec<f64> {
    let (a, b) = knots.domain();
    let v = knots.knots();
    let p = knots.degree();
    let mut out: Vec<f64> = Vec::new();
    for i in indices {
        for k in i..=i + p {
            let (lo, hi) = (v[k].max(a), v[k + 1].min(b));
            if lo < hi {
                out.push(0.5 * (lo + hi));
            }
        }
    }
    out.sort_by(f64::total_cmp);
    out.dedup();
    out
}

/// The surface with every column refined by the knots `new` in t.
fn refine_t(s: &RationalSurface, new: &[f64]) -> Result<RationalSurface, Error> {
    let (_, nu) = s.control_counts();
    let mut columns = Vec::with_capacity(nu);
    for j in 0..nu {
        columns.push(s.column_curve(j)?.refine(new)?);
    }
    surface_from_columns(columns, s.knots_u().clone())
}

/// The surface with every column clamped in t.
fn clamped_t(s: &RationalSurface) -> Result<RationalSurface, Error> {
    if s.knots_t().is_clamped() {
        return Ok(s.clone());
    }
    let (_, nu) = s.control_counts();
    let mut columns = Vec::with_capacity(nu);
    for j in 0..nu {
        columns.push(s.column_curve(j)?.clamped()?);
    }
    surface_from_columns(columns, s.knots_u().clone())
}

/// A surface from its t-curves (all over one knot vector) and the u-knots.
fn surface_from_columns(
    columns: Vec<crate::RationalBSpline<crate::Point>>,
    knots_u: KnotVector,
) -> Result<RationalSurface, Error> {
    let knots_t = columns[0].knots().clone();
    let nt = knots_t.control_count();
    let rows: Vec<Vec<DVec4>> = (0..nt)
        .map(|i| columns.iter().map(|c| c.control_vectors()[i]).collect())
        .collect();
    RationalSurface::new(knots_t, knots_u, rows)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A (2, 1) patch with the middle row's weights `w`.
    fn dipped(w: f64) -> RationalSurface {
        let p = |x: f64, y: f64, c: f64| DVec4::new(c * x, c * y, 0.1 * x * y * c, c);
        RationalSurface::from_bezier_net(vec![
            vec![p(0.0, 0.0, 1.0), p(0.0, 1.0, 1.3)],
            vec![p(1.0, 0.2, w), p(1.2, 1.0, w)],
            vec![p(2.0, 0.0, 1.0), p(2.0, 1.0, 0.8)],
        ])
        .unwrap()
    }

    /// A small deterministic generator of parameters in [0, 1).
    fn params(n: usize) -> Vec<(f64, f64)> {
        let mut x: u64 = 0x9E37_79B9_7F4A_7C15;
        (0..n)
            .map(|_| {
                let mut next = || {
                    x ^= x << 13;
                    x ^= x >> 7;
                    x ^= x << 17;
                    (x >> 11) as f64 / (1u64 << 53) as f64
                };
                (next(), next())
            })
            .collect()
    }

    #[test]
    fn insertion_makes_weights_positive_and_keeps_the_surface() {
        for w in [-0.2, -0.6, -0.9] {
            let s = dipped(w);
            let e = exchange_net(&s).unwrap();
            assert!(e.net().iter().all(|v| v.w > 0.0), "w = {w}");
            assert!(e.control_counts().0 > 3);
            for (t, u) in params(200) {
                let (a, b) = (s.point(t, u).unwrap(), e.point(t, u).unwrap());
                assert!(
                    (a - b).length() <= 1e-14 * a.length().max(1.0),
                    "w = {w}: {a} vs {b}"
                );
            }
        }
    }

    #[test]
    fn negative_function_is_negated_and_positive_net_kept() {
        let s = dipped(0.5);
        assert_eq!(exchange_net(&s).unwrap(), s);
        let rows = s
            .rows()
            .into_iter()
            .map(|r| r.into_iter().map(|v| -v).collect())
            .collect();
        let neg = RationalSurface::from_bezier_net(rows).unwrap();
        assert_eq!(exchange_net(&neg).unwrap(), s);
    }

    #[test]
    fn a_weight_function_with_a_zero_is_refused() {
        // (1 − t)² − 2·t(1 − t) + t² = (1 − 2t)²·… has w(1/2) = 0 at w = −1.
        let err = exchange_net(&dipped(-1.0)).unwrap_err();
        match err {
            Error::Export(ExportDefect::NonPositiveWeight { weight, t, .. }) => {
                assert!(weight <= 0.0 && (t - 0.5).abs() < 1e-12, "{weight} at {t}");
            }
            e => panic!("unexpected {e:?}"),
        }
        assert!(matches!(
            exchange_net(&dipped(-3.0)),
            Err(Error::Export(ExportDefect::NonPositiveWeight { .. }))
        ));
    }

    #[test]
    fn unclamped_knots_are_clamped() {
        let kt = KnotVector::new(2, vec![0., 1., 2., 3., 4., 5.]).unwrap();
        let p = |x: f64, y: f64| DVec4::new(x, y, x * y, 1.0);
        let rows = vec![
            vec![p(0., 0.), p(0., 1.)],
            vec![p(1., 0.), p(1., 2.)],
            vec![p(2., 1.), p(3., 1.)],
        ];
        let s = RationalSurface::new(kt, KnotVector::bezier(1).unwrap(), rows).unwrap();
        let e = exchange_net(&s).unwrap();
        assert!(e.knots_t().is_clamped() && e.domain_t() == s.domain_t());
        let (a, b) = (s.point(2.4, 0.3).unwrap(), e.point(2.4, 0.3).unwrap());
        assert!((a - b).length() < 1e-14);
    }
}
