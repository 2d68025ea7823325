//! Joining Bézier patches of degree (p, 1) that share their boundary
//! generators into one rational B-spline surface (used by the Hermite
//! interpolants, [Pottmann & Farin 1995], §6).
//!
//! [Pottmann & Farin 1995]: https://doi.org/10.1016/0167-8396(94)00031-M

use glam::DVec4;

use crate::{Error, KnotVector, PointCurve, RationalSurface};

/// The Bézier patches Sₖ of degree (p, 1), k = 0, …, N − 1, where the last
/// column of Sₖ₋₁ and the first column of Sₖ represent the same two points
/// (the shared generator's points in α and β), joined into one surface of
/// degree (p, 1) over the breakpoints t₀ < … < t(N), every interior knot
/// with multiplicity p (C⁰ in t; the geometric continuity is the patches').
///
/// ```text
/// cₖ = (Pₖ₋₁·P′ₖ)/(P′ₖ·P′ₖ),   dₖ = (Qₖ₋₁·Q′ₖ)/(Q′ₖ·Q′ₖ)
/// row α of Sₖ ← cₖ·(row α),   row β of Sₖ ← dₖ·(row β)
/// ```
///
/// (Pₖ₋₁, Qₖ₋₁) is the joined net's last column so far and (P′ₖ, Q′ₖ) the
/// first column of Sₖ. Scaling both rows by cₖ is a change of the patch's
/// common factor; the ratio dₖ/cₖ is a Möbius reparameterization in u
/// (X = (1 − u)·P + u·σQ runs over the same segment of each generator for
/// σ > 0), so the point set of every patch is unchanged. The shared column
/// is taken from the earlier patch.
///
/// `ts` has N + 1 strictly increasing finite entries (checked by the
/// callers); the errors are those of [`KnotVector::new`] (spans too short
/// relative to the range) and [`RationalSurface::new`] (a factor that
/// over- or underflows on a very long chain).
pub(crate) fn join_patches(
    patches: &[RationalSurface],
    ts: &[f64],
) -> Result<RationalSurface, Error> {
    debug_assert!(!patches.is_empty() && ts.len() == patches.len() + 1);
    let p = patches[0].degrees().0;
    let mut rows: Vec<Vec<DVec4>> = Vec::with_capacity(p * patches.len() + 1);
    for patch in patches {
        let r = patch.rows();
        let (c, d) = match rows.last() {
            Some(last) => (ratio(last[0], r[0][0]), ratio(last[1], r[0][1])),
            None => {
                rows.push(r[0].clone());
                (1.0, 1.0)
            }
        };
        for row in &r[1..] {
            rows.push(vec![c * row[0], d * row[1]]);
        }
    }
    let mut knots = vec![ts[0]; p + 1];
    for &t in &ts[1..ts.len() - 1] {
        knots.extend(std::iter::repeat_n(t, p));
    }
    knots.extend(std::iter::repeat_n(ts[ts.len() - 1], p + 1));
    RationalSurface::new(KnotVector::new(p, knots)?, KnotVector::bezier(1)?, rows)
}

/// The first joint where neighbouring patches leave their shared generator
/// on the same side (the surface folds back there): the index of the patch
/// after it and the cosine between the two patches' boundary tangents at
/// the joint (≤ 0), taken on the row whose tangents are longer (a row may
/// be a cone's vertex). The Hermite data cannot show this: the tangent
/// plane (and the shape invariant) are blind to the sense.
///
/// ```text
/// cos = (Sₖ₋₁,t(1, j) · Sₖ,t(0, j)) / (‖Sₖ₋₁,t‖ ‖Sₖ,t‖)
/// ```
pub(crate) fn first_fold(patches: &[RationalSurface]) -> Result<Option<(usize, f64)>, Error> {
    for (k, pair) in patches.windows(2).enumerate() {
        let mut best = (0.0, 1.0);
        for j in 0..2 {
            let [_, a, ..] = pair[0].column_curve(j)?.cartesian_derivatives(1.0)?;
            let [_, b, ..] = pair[1].column_curve(j)?.cartesian_derivatives(0.0)?;
            let size = a.length() * b.length();
            if size > best.0 {
                best = (size, a.dot(b) / size);
            }
        }
        if !(best.1 > 0.0) {
            return Ok(Some((k + 1, best.1)));
        }
    }
    Ok(None)
}

/// The factor λ with a ≈ λ·b (least squares, a·b/b·b).
fn ratio(a: DVec4, b: DVec4) -> f64 {
    a.dot(b) / b.dot(b)
}

/// The breakpoints, checked: one per datum, finite, strictly increasing;
/// `None` gives tₖ = k/(n − 1) on [0, 1].
pub(crate) fn checked_parameters(p: Option<&[f64]>, n: usize) -> Result<Vec<f64>, Error> {
    use crate::{Counted, Index};
    let Some(p) = p else {
        return Ok((0..n).map(|k| k as f64 / (n - 1) as f64).collect());
    };
    if p.len() != n {
        return Err(Error::Count {
            what: Counted::HermiteParameters,
            expected: n,
            found: p.len(),
        });
    }
    if let Some((i, &value)) = p.iter().enumerate().find(|(_, v)| !v.is_finite()) {
        return Err(Error::NonFinite {
            at: Index::Element(i),
            value,
        });
    }
    if let Some(i) = (1..n).find(|&i| !(p[i] > p[i - 1])) {
        return Err(Error::ParametersNotIncreasing {
            index: i,
            previous: p[i - 1],
            value: p[i],
        });
    }
    Ok(p.to_vec())
}
