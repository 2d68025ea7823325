//! The evaluation kernels, written once over raw homogeneous vectors: they
//! serve curves of points and curves of planes alike (principle of duality,
//! [notes](crate::math) §2). Nothing here allocates; scratch space lives on the stack.

use glam::DVec4;

/// The largest degree the crate supports. Evaluation works in fixed stack
/// buffers of `MAX_DEGREE + 1` vectors, so that it never allocates.
///
/// ```
/// use developable::{MAX_DEGREE, RationalBezier, Point};
/// use glam::DVec4;
/// assert!(RationalBezier::<Point>::new(vec![DVec4::W; MAX_DEGREE + 2]).is_err());
/// ```
pub const MAX_DEGREE: usize = 32;

/// Stack scratch space for one de Casteljau / de Boor pyramid.
pub(crate) type Scratch = [DVec4; MAX_DEGREE + 1];

/// Curves with at most this many control vectors per span (degree ≤ 7,
/// the common case) work in a small stack buffer.
const SMALL: usize = 8;

/// Runs `f` on a stack copy of `src`, in a buffer sized for the common
/// degrees when it fits (zeroing a full [`Scratch`] costs more than a
/// cubic evaluation).
#[inline]
pub(crate) fn with_copy<R>(src: &[DVec4], f: impl FnOnce(&mut [DVec4]) -> R) -> R {
    let n = src.len();
    if n <= SMALL {
        let mut buf = [DVec4::ZERO; SMALL];
        buf[..n].copy_from_slice(src);
        f(&mut buf[..n])
    } else {
        let mut buf: Scratch = [DVec4::ZERO; MAX_DEGREE + 1];
        buf[..n].copy_from_slice(src);
        f(&mut buf[..n])
    }
}

/// The vectors of one intermediate step of the de Casteljau or de Boor
/// algorithm: level r of a degree-m curve holds m − r + 1 vectors
/// ([notes](crate::math) §2). Level m is the curve point; level m − 1 spans the
/// tangent (points) or the generator (planes); level m − 2 spans the
/// osculating plane (points) or meets in the point of regression (planes).
///
/// ```
/// use developable::{Point, RationalBezier, RationalCurve};
/// use glam::DVec4;
/// let c = RationalBezier::<Point>::new(vec![DVec4::W, DVec4::new(1.0, 0.0, 0.0, 1.0),
///     DVec4::new(1.0, 1.0, 0.0, 1.0)]).unwrap();
/// let level = c.level(0.5, 1).unwrap();
/// assert_eq!(level.as_slice().len(), 2);
/// assert_eq!(level.as_slice()[0], DVec4::new(0.5, 0.0, 0.0, 1.0));
/// ```
#[derive(Clone, Copy, Debug)]
pub struct Level {
    len: usize,
    data: Scratch,
}

impl Level {
    pub(crate) fn from_slice(v: &[DVec4]) -> Level {
        let mut data = [DVec4::ZERO; MAX_DEGREE + 1];
        data[..v.len()].copy_from_slice(v);
        Level { len: v.len(), data }
    }

    /// The vectors of this level, in order.
    ///
    /// ```
    /// use developable::{DualBezier, RationalCurve};
    /// use glam::DVec4;
    /// let u = DualBezier::new(vec![DVec4::X, DVec4::Y, DVec4::Z]).unwrap();
    /// assert_eq!(u.level(0.5, 2).unwrap().as_slice(), &[u.eval_homogeneous(0.5).unwrap()]);
    /// ```
    #[must_use]
    pub fn as_slice(&self) -> &[DVec4] {
        &self.data[..self.len]
    }
}

/// Runs `levels` steps of de Casteljau's algorithm in place,
///
/// ```text
/// bᵢʳ = (1 − xᵣ)·bᵢʳ⁻¹ + xᵣ·bᵢ₊₁ʳ⁻¹,   r = 1 … levels
/// ```
///
/// with a possibly different argument xᵣ = `arg(r)` per step (equal
/// arguments: evaluation; different ones: the blossom). On return
/// `pts[..len − levels]` holds the level.
#[inline]
pub(crate) fn de_casteljau_steps(pts: &mut [DVec4], levels: usize, arg: impl Fn(usize) -> f64) {
    let n = pts.len();
    debug_assert!(levels < n, "de Casteljau: {levels} levels of {n} points");
    for r in 1..=levels {
        let x = arg(r);
        for i in 0..n - r {
            pts[i] = pts[i].lerp(pts[i + 1], x);
        }
    }
}

/// Runs `levels` steps of de Boor's algorithm in place on the local
/// vectors `pts = [P_{k−p}, …, P_k]` of span k (`u_k` ≤ t < `u_{k+1}`),
///
/// ```text
/// P_jʳ = (1 − α)·P_{j−1}ʳ⁻¹ + α·P_jʳ⁻¹,   α = (xᵣ − u_i)/(u_{i+p+1−r} − u_i),   i = k − p + j
/// ```
///
/// for j = p … r, r = 1 … levels (Piegl & Tiller, A3.1 and eq. 5.33),
/// with argument xᵣ = `arg(r)`. On return `pts[levels..]` holds the level.
/// The denominators are positive for a non-empty span.
#[inline]
pub(crate) fn de_boor_steps(
    pts: &mut [DVec4],
    knots: &[f64],
    span: usize,
    levels: usize,
    arg: impl Fn(usize) -> f64,
) {
    let p = pts.len() - 1;
    debug_assert!(levels <= p && span >= p, "de Boor: span {span}, degree {p}");
    for r in 1..=levels {
        let x = arg(r);
        for j in (r..=p).rev() {
            let i = span - p + j;
            let (lo, hi) = (knots[i], knots[i + p + 1 - r]);
            let alpha = (x - lo) / (hi - lo);
            pts[j] = pts[j - 1].lerp(pts[j], alpha);
        }
    }
}

/// Binomial coefficient C(n, k) as f64 (exact for the degrees used here).
#[must_use]
pub(crate) fn binomial(n: usize, k: usize) -> f64 {
    if k > n {
        return 0.0;
    }
    let k = k.min(n - k);
    let mut c = 1.0;
    for i in 0..k {
        c = c * (n - i) as f64 / (i + 1) as f64;
    }
    c.round()
}

/// The Bernstein polynomial
///
/// ```text
/// Bᵢᵐ(t) = C(m, i)·tⁱ·(1 − t)^{m−i}
/// ```
///
/// (0 for i > m), the basis of the Bézier form, evaluated directly (for
/// checks; curves evaluate by de Casteljau's algorithm). Errors for a
/// degree above [`MAX_DEGREE`] or a non-finite t.
///
/// ```
/// use developable::bernstein;
/// assert_eq!(bernstein(2, 1, 0.5).unwrap(), 0.5);
/// let sum: f64 = (0..=5).map(|i| bernstein(5, i, 0.3).unwrap()).sum();
/// assert!((sum - 1.0).abs() < 1e-15);
/// assert!(bernstein(1000, 3, 0.5).is_err());
/// ```
pub fn bernstein(degree: usize, i: usize, t: f64) -> Result<f64, crate::Error> {
    if degree > MAX_DEGREE {
        return Err(crate::Error::Degree {
            min: 0,
            max: MAX_DEGREE,
            found: degree,
        });
    }
    if !t.is_finite() {
        return Err(crate::Error::InvalidArgument {
            what: crate::Argument::Parameter,
            value: t,
        });
    }
    if i > degree {
        return Ok(0.0);
    }
    let value = binomial(degree, i) * t.powi(i as i32) * (1.0 - t).powi((degree - i) as i32);
    if value.is_finite() {
        Ok(value)
    } else {
        Err(crate::Error::NonFinite {
            at: crate::Index::Element(i),
            value,
        })
    }
}

/// The k-th forward difference Δᵏb₀ = Σᵢ (−1)^{k−i} C(k, i) bᵢ of
/// b₀ … bₖ (binomials by the exact recurrence C(k, i) = C(k, i−1)·(k−i+1)/i).
#[inline]
pub(crate) fn forward_difference(b: &[DVec4]) -> DVec4 {
    let k = b.len() - 1;
    let mut c = 1.0;
    let mut sum = DVec4::ZERO;
    for (i, v) in b.iter().enumerate() {
        if i > 0 {
            c = c * (k + 1 - i) as f64 / i as f64;
        }
        let sign = if (k - i).is_multiple_of(2) { 1.0 } else { -1.0 };
        sum += (sign * c) * *v;
    }
    sum
}

/// All homogeneous derivatives C⁽ʲ⁾(t), j < `out.len()`, of a Bézier curve
/// from one de Casteljau pyramid:
///
/// ```text
/// C⁽ʲ⁾(t) = m!/(m−j)! · Δʲ b₀^{m−j}(t)    (j ≤ m; zero for j > m)
/// ```
pub(crate) fn bezier_derivatives(control: &[DVec4], t: f64, out: &mut [DVec4]) {
    let m = control.len() - 1;
    for o in out.iter_mut() {
        *o = DVec4::ZERO;
    }
    with_copy(control, |pts| {
        // factor = m!/(m−j)!, built up as j grows (r falls).
        let mut factor = [1.0; MAX_DEGREE + 1];
        for j in 1..=m {
            factor[j] = factor[j - 1] * (m + 1 - j) as f64;
        }
        for r in 0..=m {
            if r > 0 {
                de_casteljau_steps_once(&mut pts[..=m + 1 - r], t);
            }
            let j = m - r;
            if j < out.len() {
                out[j] = factor[j] * forward_difference(&pts[..=j]);
            }
        }
    });
}

/// One de Casteljau step over `pts` (the level shrinks by one).
#[inline]
fn de_casteljau_steps_once(pts: &mut [DVec4], t: f64) {
    for i in 0..pts.len() - 1 {
        pts[i] = pts[i].lerp(pts[i + 1], t);
    }
}

/// All homogeneous derivatives C⁽ʲ⁾(t), j < `out.len()`, of a B-spline on
/// span k from the derivative control vectors of the span (Piegl & Tiller,
/// eq. 3.8 with the knot denominators of eq. 5.33):
///
/// ```text
/// Qᵢ⁽ʲ⁾ = (m − j + 1)/(u_{i+m−j+1} − uᵢ) · (Qᵢ⁽ʲ⁻¹⁾ − Qᵢ₋₁⁽ʲ⁻¹⁾),   C⁽ʲ⁾(t) = de Boor of degree m − j
/// ```
pub(crate) fn bspline_derivatives(
    local: &[DVec4],
    knots: &[f64],
    span: usize,
    t: f64,
    out: &mut [DVec4],
) {
    let m = local.len() - 1;
    with_copy(local, |q| {
        for (j, o) in out.iter_mut().enumerate() {
            if j > m {
                *o = DVec4::ZERO;
                continue;
            }
            if j > 0 {
                // Differences of order j, stored in q[j..=m] (global i = span − m + idx).
                let p = m - j + 1; // degree of the previous level
                for idx in (j..=m).rev() {
                    let i = span - m + idx;
                    let denom = knots[i + p] - knots[i];
                    q[idx] = p as f64 / denom * (q[idx] - q[idx - 1]);
                }
            }
            let deg = m - j;
            *o = with_copy(&q[j..=m], |pts| {
                de_boor_steps(pts, knots, span, deg, |_| t);
                pts[deg]
            });
        }
    });
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn binomials() {
        assert_eq!(binomial(5, 2), 10.0);
        assert_eq!(binomial(32, 16), 601_080_390.0);
        assert_eq!(binomial(3, 4), 0.0);
    }

    #[test]
    fn derivative_of_a_line() {
        let c = [DVec4::ZERO, DVec4::new(2.0, 0.0, 0.0, 1.0)];
        let mut out = [DVec4::ZERO; 3];
        bezier_derivatives(&c, 0.25, &mut out);
        assert_eq!(out[0], DVec4::new(0.5, 0.0, 0.0, 0.25));
        assert_eq!(out[1], DVec4::new(2.0, 0.0, 0.0, 1.0));
        assert_eq!(out[2], DVec4::ZERO);
    }
}
