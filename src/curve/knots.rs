//! Validated knot vectors.

use crate::Error;

use super::MAX_DEGREE;

/// The shortest non-empty span allowed, relative to the knot range.
const MIN_SPAN: f64 = 1e-12;

/// The shortest non-empty span allowed in absolute terms: the smallest
/// normal f64 over the machine epsilon (≈ 1.0e-292), so that a span and its
/// differences with a parameter are normal numbers with full precision and
/// the reciprocals in the basis recursion stay finite.
const MIN_ABSOLUTE_SPAN: f64 = f64::MIN_POSITIVE / f64::EPSILON;

/// A validated knot vector u₀ ≤ u₁ ≤ … ≤ `u_{n+m+1}` of a B-spline of degree m
/// with n + 1 control elements ([notes](crate::math) §2; Piegl & Tiller, ch. 2).
///
/// ```text
/// domain [u_m, u_{n+1}],   span k: u_k ≤ t < u_{k+1},  m ≤ k ≤ n
/// ```
///
/// Invariants checked by [`KnotVector::new`]: all knots finite,
/// non-decreasing, 1 ≤ m ≤ [`MAX_DEGREE`](crate::MAX_DEGREE), at least
/// 2m + 2 knots; the first and last knot values occur at most m + 1 times,
/// every other value at most m times (so that the curve is continuous);
/// a non-empty span is at least 1e-12 times the whole knot range long and at
/// least `f64::MIN_POSITIVE / f64::EPSILON` ≈ 1.0e-292 (shorter spans have no
/// usable parameter resolution and would make the basis functions overflow);
/// the first and last spans of the domain, `[u_m, u_{m+1}]` and
/// `[u_n, u_{n+1}]`, are non-empty (otherwise a control element would have
/// no influence on the curve). Clamped (ends of multiplicity m + 1) and
/// unclamped vectors are both allowed.
///
/// ```
/// use developable::KnotVector;
/// // The NURBS Book, Ex. 2.3.
/// let u = KnotVector::new(2, vec![0., 0., 0., 1., 2., 3., 4., 4., 5., 5., 5.]).unwrap();
/// assert_eq!(u.domain(), (0.0, 5.0));
/// assert_eq!(u.span(2.5).unwrap(), 4);
/// assert!(u.is_clamped());
/// ```
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(try_from = "RawKnots", into = "RawKnots")
)]
pub struct KnotVector {
    knots: Vec<f64>,
    degree: usize,
}

/// The serialized form of a [`KnotVector`].
#[cfg(feature = "serde")]
#[derive(serde::Serialize, serde::Deserialize)]
struct RawKnots {
    degree: usize,
    knots: Vec<f64>,
}

#[cfg(feature = "serde")]
impl TryFrom<RawKnots> for KnotVector {
    type Error = Error;
    fn try_from(r: RawKnots) -> Result<Self, Error> {
        KnotVector::new(r.degree, r.knots)
    }
}

#[cfg(feature = "serde")]
impl From<KnotVector> for RawKnots {
    fn from(k: KnotVector) -> RawKnots {
        RawKnots {
            degree: k.degree,
            knots: k.knots,
        }
    }
}

impl KnotVector {
    /// Validates a knot vector for degree m (see the type's invariants).
    ///
    /// ```
    /// use developable::{Error, KnotVector};
    /// assert!(matches!(KnotVector::new(2, vec![0., 0., 0., 1., 1., 1.]), Ok(_)));
    /// assert_eq!(KnotVector::new(2, vec![0., 0., 0., 0., 1., 1., 1.]).unwrap_err(),
    ///     Error::KnotMultiplicity { value: 0.0, max: 3, found: 4 });
    /// ```
    pub fn new(degree: usize, knots: Vec<f64>) -> Result<KnotVector, Error> {
        if degree == 0 || degree > MAX_DEGREE {
            return Err(Error::Degree {
                min: 1,
                max: MAX_DEGREE,
                found: degree,
            });
        }
        if knots.len() < 2 * degree + 2 {
            return Err(Error::TooFew {
                what: crate::Counted::Knots,
                min: 2 * degree + 2,
                found: knots.len(),
            });
        }
        for (index, &value) in knots.iter().enumerate() {
            if !value.is_finite() {
                return Err(Error::NonFinite {
                    at: crate::Index::Element(index),
                    value,
                });
            }
            if index > 0 && value < knots[index - 1] {
                return Err(Error::KnotsDecreasing {
                    index,
                    previous: knots[index - 1],
                    value,
                });
            }
        }
        let (first, last) = (knots[0], knots[knots.len() - 1]);
        let mut i = 0;
        while i < knots.len() {
            let value = knots[i];
            let mut j = i;
            while j < knots.len() && knots[j] == value {
                j += 1;
            }
            let found = j - i;
            let max = if value == first || value == last {
                degree + 1
            } else {
                degree
            };
            if found > max {
                return Err(Error::KnotMultiplicity { value, max, found });
            }
            i = j;
        }
        // Spans shorter than τ·(u_last − u_first), τ = 1e-12, carry no usable
        // parameter resolution and make the basis functions overflow; spans
        // below MIN_ABSOLUTE_SPAN are subnormal or nearly so.
        let range = last - first;
        let min = (MIN_SPAN * range).max(MIN_ABSOLUTE_SPAN);
        for index in 1..knots.len() {
            let length = knots[index] - knots[index - 1];
            if length > 0.0 && !(length >= min) {
                return Err(Error::KnotSpanTooShort { index, length, min });
            }
        }
        let n = knots.len() - degree - 2;
        let (start, end) = (knots[degree], knots[n + 1]);
        if !(start < end) {
            return Err(Error::EmptyDomain { start, end });
        }
        for k in [degree, n] {
            if knots[k] == knots[k + 1] {
                return Err(Error::EmptyEndSpan {
                    index: k,
                    value: knots[k],
                });
            }
        }
        Ok(KnotVector { knots, degree })
    }

    /// The clamped knot vector with uniform interior knots on [0, 1] for
    /// `count` control elements: 0 (m + 1 times), 1/(n − m + 1), …, 1 (m + 1 times).
    ///
    /// ```
    /// use developable::KnotVector;
    /// let u = KnotVector::clamped_uniform(2, 4).unwrap();
    /// assert_eq!(u.knots(), &[0.0, 0.0, 0.0, 0.5, 1.0, 1.0, 1.0]);
    /// ```
    pub fn clamped_uniform(degree: usize, count: usize) -> Result<KnotVector, Error> {
        if degree == 0 || degree > MAX_DEGREE {
            return Err(Error::Degree {
                min: 1,
                max: MAX_DEGREE,
                found: degree,
            });
        }
        if count < degree + 1 {
            return Err(Error::TooFew {
                what: crate::Counted::ControlElements,
                min: degree + 1,
                found: count,
            });
        }
        let spans = count - degree;
        let mut knots = Vec::new();
        if knots.try_reserve(count.saturating_add(degree + 1)).is_err() {
            return Err(Error::AllocationFailed {
                what: crate::Counted::Knots,
                count: count.saturating_add(degree + 1),
            });
        }
        knots.extend(std::iter::repeat_n(0.0, degree + 1));
        knots.extend((1..spans).map(|i| i as f64 / spans as f64));
        knots.extend(std::iter::repeat_n(1.0, degree + 1));
        KnotVector::new(degree, knots)
    }

    /// The Bézier knot vector 0 (m + 1 times), 1 (m + 1 times).
    ///
    /// ```
    /// use developable::KnotVector;
    /// assert_eq!(KnotVector::bezier(1).unwrap().knots(), &[0.0, 0.0, 1.0, 1.0]);
    /// ```
    pub fn bezier(degree: usize) -> Result<KnotVector, Error> {
        KnotVector::clamped_uniform(degree, degree.saturating_add(1))
    }

    /// [0^{m+1}, 1^{m+1}] for a degree the caller has validated (a curve's).
    pub(crate) fn bezier_of_valid_degree(degree: usize) -> KnotVector {
        debug_assert!((1..=MAX_DEGREE).contains(&degree));
        let mut knots = vec![0.0; degree + 1];
        knots.extend(std::iter::repeat_n(1.0, degree + 1));
        KnotVector { knots, degree }
    }

    /// The Bézier knot vector for a degree already known to be valid.
    pub(crate) fn bezier_unchecked(degree: usize) -> KnotVector {
        let mut knots = vec![0.0; degree + 1];
        knots.extend(std::iter::repeat_n(1.0, degree + 1));
        KnotVector { knots, degree }
    }

    /// The knots.
    ///
    /// ```
    /// use developable::KnotVector;
    /// assert_eq!(KnotVector::clamped_uniform(1, 3).unwrap().knots(), &[0.0, 0.0, 0.5, 1.0, 1.0]);
    /// ```
    #[must_use]
    pub fn knots(&self) -> &[f64] {
        &self.knots
    }

    /// The degree m.
    ///
    /// ```
    /// use developable::KnotVector;
    /// assert_eq!(KnotVector::clamped_uniform(3, 5).unwrap().degree(), 3);
    /// ```
    #[must_use]
    pub fn degree(&self) -> usize {
        self.degree
    }

    /// The number n + 1 of control elements this vector serves
    /// (knot count − m − 1).
    ///
    /// ```
    /// use developable::KnotVector;
    /// let u = KnotVector::new(2, vec![0., 0., 0., 1., 2., 3., 4., 4., 5., 5., 5.]).unwrap();
    /// assert_eq!(u.control_count(), 8); // 11 knots − degree − 1
    /// ```
    #[must_use]
    pub fn control_count(&self) -> usize {
        self.knots.len() - self.degree - 1
    }

    /// The parameter domain `[u_m, u_{n+1}]`.
    ///
    /// ```
    /// use developable::KnotVector;
    /// let u = KnotVector::new(2, vec![0., 1., 2., 3., 4., 5.]).unwrap(); // unclamped
    /// assert_eq!(u.domain(), (2.0, 3.0));
    /// ```
    #[must_use]
    pub fn domain(&self) -> (f64, f64) {
        let n = self.control_count() - 1;
        (self.knots[self.degree], self.knots[n + 1])
    }

    /// Whether both ends have multiplicity m + 1 (the curve interpolates
    /// its first and last control elements).
    ///
    /// ```
    /// use developable::KnotVector;
    /// assert!(KnotVector::clamped_uniform(2, 5).unwrap().is_clamped());
    /// assert!(!KnotVector::new(2, vec![0., 1., 2., 3., 4., 5.]).unwrap().is_clamped());
    /// ```
    #[must_use]
    pub fn is_clamped(&self) -> bool {
        let (a, b) = self.domain();
        self.multiplicity(a) == self.degree + 1 && self.multiplicity(b) == self.degree + 1
    }

    /// The number of knots equal to `value`.
    ///
    /// ```
    /// use developable::KnotVector;
    /// let u = KnotVector::new(2, vec![0., 0., 0., 1., 2., 3., 4., 4., 5., 5., 5.]).unwrap();
    /// assert_eq!((u.multiplicity(4.0), u.multiplicity(0.5)), (2, 0));
    /// ```
    #[must_use]
    pub fn multiplicity(&self, value: f64) -> usize {
        self.knots.iter().filter(|&&u| u == value).count()
    }

    /// The distinct knot values with their multiplicities, in order.
    ///
    /// ```
    /// use developable::KnotVector;
    /// let u = KnotVector::new(1, vec![0., 0., 1., 1.]).unwrap();
    /// assert_eq!(u.distinct(), vec![(0.0, 2), (1.0, 2)]);
    /// ```
    #[must_use]
    pub fn distinct(&self) -> Vec<(f64, usize)> {
        let mut out: Vec<(f64, usize)> = Vec::new();
        for &u in &self.knots {
            match out.last_mut() {
                Some((v, count)) if *v == u => *count += 1,
                _ => out.push((u, 1)),
            }
        }
        out
    }

    /// Checks that t lies in the domain (NaN does not).
    pub(crate) fn check_parameter(&self, t: f64) -> Result<(), Error> {
        let (start, end) = self.domain();
        if t >= start && t <= end {
            Ok(())
        } else {
            Err(Error::ParameterOutOfDomain {
                parameter: crate::Parameter::T,
                value: t,
                start,
                end,
            })
        }
    }

    /// The span index k with `u_k` ≤ t < `u_{k+1}` and m ≤ k ≤ n; at the end of
    /// the domain, the last span n. Errors for t outside the domain.
    /// Binary search, O(log n).
    ///
    /// ```
    /// use developable::KnotVector;
    /// let u = KnotVector::new(2, vec![0., 0., 0., 1., 2., 2., 2.]).unwrap();
    /// assert_eq!(u.span(0.0).unwrap(), 2);
    /// assert_eq!(u.span(1.0).unwrap(), 3);
    /// assert_eq!(u.span(2.0).unwrap(), 3);
    /// assert!(u.span(2.5).is_err());
    /// ```
    pub fn span(&self, t: f64) -> Result<usize, Error> {
        self.check_parameter(t)?;
        Ok(self.span_unchecked(t))
    }

    /// [`KnotVector::span`] for t already known to be in the domain.
    pub(crate) fn span_unchecked(&self, t: f64) -> usize {
        let m = self.degree;
        let n = self.control_count() - 1;
        if t >= self.knots[n + 1] {
            return n; // the last span is non-empty by the invariants
        }
        // Largest k in [m, n] with u_k ≤ t.
        let (mut lo, mut hi) = (m, n + 1);
        while hi - lo > 1 {
            let mid = (lo + hi) / 2;
            if self.knots[mid] <= t {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        lo
    }

    /// The m + 1 B-spline basis functions `N_{k−m,m}`(t), …, `N_{k,m}`(t) that
    /// do not vanish on span k, written into `out[..m+1]`; returns k.
    /// Cox–de Boor recursion in the triangular form of Piegl & Tiller A2.2:
    ///
    /// ```text
    /// N_{i,0} = [u_i ≤ t < u_{i+1}],
    /// N_{i,p} = (t − u_i)/(u_{i+p} − u_i)·N_{i,p−1} + (u_{i+p+1} − t)/(u_{i+p+1} − u_{i+1})·N_{i+1,p−1}
    /// ```
    ///
    /// ```
    /// use developable::KnotVector;
    /// // The NURBS Book, Ex. 2.3: N₂,₂ = 1/8, N₃,₂ = 6/8, N₄,₂ = 1/8 at u = 5/2.
    /// let u = KnotVector::new(2, vec![0., 0., 0., 1., 2., 3., 4., 4., 5., 5., 5.]).unwrap();
    /// let mut n = [0.0; 3];
    /// assert_eq!(u.basis(2.5, &mut n).unwrap(), 4);
    /// assert_eq!(n, [0.125, 0.75, 0.125]);
    /// ```
    pub fn basis(&self, t: f64, out: &mut [f64]) -> Result<usize, Error> {
        let m = self.degree;
        if out.len() < m + 1 {
            return Err(Error::BufferLength {
                expected: m + 1,
                found: out.len(),
            });
        }
        let k = self.span(t)?;
        let u = &self.knots;
        let mut left = [0.0; MAX_DEGREE + 1];
        let mut right = [0.0; MAX_DEGREE + 1];
        out[0] = 1.0;
        for j in 1..=m {
            left[j] = t - u[k + 1 - j];
            right[j] = u[k + j] - t;
            let mut saved = 0.0;
            for r in 0..j {
                let temp = out[r] / (right[r + 1] + left[j - r]);
                out[r] = saved + right[r + 1] * temp;
                saved = left[j - r] * temp;
            }
            out[j] = saved;
        }
        check_basis_values(&out[..=m], t)?;
        Ok(k)
    }

    /// The non-zero basis functions of span k and their derivatives up to
    /// `order` at t (Piegl & Tiller, A2.3), written row by row into `out`:
    /// `out[d·(m+1) + j]` = N⁽ᵈ⁾_{k−m+j,m}(t) for d = 0 … order (orders
    /// above m are zero); returns k. Derivatives follow from
    ///
    /// ```text
    /// N′_{i,p} = p/(u_{i+p} − u_i)·N_{i,p−1} − p/(u_{i+p+1} − u_{i+1})·N_{i+1,p−1}
    /// ```
    ///
    /// applied repeatedly on the triangular table of the recursion. Errors
    /// for t outside the domain or a buffer shorter than (order + 1)(m + 1).
    ///
    /// ```
    /// use developable::KnotVector;
    /// // The NURBS Book, Ex. 2.4: at u = 5/2, N′₂,₂ = −½, N′₃,₂ = 0, N′₄,₂ = ½.
    /// let u = KnotVector::new(2, vec![0., 0., 0., 1., 2., 3., 4., 4., 5., 5., 5.]).unwrap();
    /// let mut d = [0.0; 9];
    /// assert_eq!(u.basis_derivatives(2.5, 2, &mut d).unwrap(), 4);
    /// assert_eq!(&d[..3], &[0.125, 0.75, 0.125]);
    /// assert_eq!(&d[3..6], &[-0.5, 0.0, 0.5]);
    /// assert_eq!(&d[6..], &[1.0, -2.0, 1.0]);
    /// ```
    pub fn basis_derivatives(&self, t: f64, order: usize, out: &mut [f64]) -> Result<usize, Error> {
        let m = self.degree;
        let needed = order.saturating_add(1).saturating_mul(m + 1);
        if out.len() < needed {
            return Err(Error::BufferLength {
                expected: needed,
                found: out.len(),
            });
        }
        let k = self.span(t)?;
        let u = &self.knots;
        const N: usize = MAX_DEGREE + 1;
        // ndu[j][r]: basis functions (upper triangle incl. diagonal) and
        // knot differences (lower triangle), as in A2.3.
        let mut ndu = [[0.0; N]; N];
        let mut left = [0.0; N];
        let mut right = [0.0; N];
        ndu[0][0] = 1.0;
        for j in 1..=m {
            left[j] = t - u[k + 1 - j];
            right[j] = u[k + j] - t;
            let mut saved = 0.0;
            for r in 0..j {
                ndu[j][r] = right[r + 1] + left[j - r];
                let temp = ndu[r][j - 1] / ndu[j][r];
                ndu[r][j] = saved + right[r + 1] * temp;
                saved = left[j - r] * temp;
            }
            ndu[j][j] = saved;
        }
        for v in out[..needed].iter_mut() {
            *v = 0.0;
        }
        for j in 0..=m {
            out[j] = ndu[j][m];
        }
        let top = order.min(m);
        let mut a = [[0.0; N]; 2];
        for r in 0..=m {
            let (mut s1, mut s2) = (0, 1);
            a[0][0] = 1.0;
            for kk in 1..=top {
                let mut d = 0.0;
                let rk = r as isize - kk as isize;
                let pk = m - kk;
                if r >= kk {
                    a[s2][0] = a[s1][0] / ndu[pk + 1][rk as usize];
                    d = a[s2][0] * ndu[rk as usize][pk];
                }
                let j1 = if rk >= -1 { 1 } else { (-rk) as usize };
                let j2 = if r <= pk + 1 { kk - 1 } else { m - r };
                for j in j1..=j2 {
                    let idx = (rk + j as isize) as usize;
                    a[s2][j] = (a[s1][j] - a[s1][j - 1]) / ndu[pk + 1][idx];
                    d += a[s2][j] * ndu[idx][pk];
                }
                if r <= pk {
                    a[s2][kk] = -a[s1][kk - 1] / ndu[pk + 1][r];
                    d += a[s2][kk] * ndu[r][pk];
                }
                out[kk * (m + 1) + r] = d;
                std::mem::swap(&mut s1, &mut s2);
            }
        }
        // Multiply by m!/(m − kk)!.
        let mut factor = m as f64;
        for kk in 1..=top {
            for j in 0..=m {
                out[kk * (m + 1) + j] *= factor;
            }
            factor *= (m - kk) as f64;
        }
        check_basis_values(&out[..needed], t)?;
        Ok(k)
    }

    /// A single basis function `N_{i,m}`(t) by the Cox–de Boor recursion
    /// (0/0 := 0), independent of [`KnotVector::basis`] (for checks).
    /// At the right end of the domain the half-open convention is closed so
    /// that the basis sums to one there too. Errors for i > n or t outside
    /// the domain.
    ///
    /// ```
    /// use developable::KnotVector;
    /// let u = KnotVector::new(2, vec![0., 0., 0., 1., 2., 3., 4., 4., 5., 5., 5.]).unwrap();
    /// assert_eq!(u.basis_function(3, 2.5).unwrap(), 0.75);
    /// ```
    pub fn basis_function(&self, i: usize, t: f64) -> Result<f64, Error> {
        let count = self.control_count();
        if i >= count {
            return Err(Error::IndexOutOfRange {
                what: crate::Counted::BasisFunctions,
                index: i,
                count,
            });
        }
        self.check_parameter(t)?;
        let k = self.span_unchecked(t);
        let u = &self.knots;
        let m = self.degree;
        let mut n = [0.0; MAX_DEGREE + 1];
        for (j, nj) in n.iter_mut().enumerate().take(m + 1) {
            *nj = if i + j == k { 1.0 } else { 0.0 };
        }
        for p in 1..=m {
            for j in 0..=m - p {
                let a = i + j;
                let d1 = u[a + p] - u[a];
                let d2 = u[a + p + 1] - u[a + 1];
                let l = if d1 > 0.0 {
                    (t - u[a]) / d1 * n[j]
                } else {
                    0.0
                };
                let r = if d2 > 0.0 {
                    (u[a + p + 1] - t) / d2 * n[j + 1]
                } else {
                    0.0
                };
                n[j] = l + r;
            }
        }
        Ok(n[0])
    }

    /// The knot vector of the same curve on the reversed parameter,
    /// u'ᵢ = a + b − `u_{N−i}` with [a, b] the domain.
    pub(crate) fn reversed(&self) -> KnotVector {
        let (a, b) = self.domain();
        // u ↦ a + (b − u), with the domain ends mapped exactly (a + b − b
        // need not round to a) and the result kept monotone.
        let knots = self
            .knots
            .iter()
            .rev()
            .map(|&u| {
                if u == b {
                    a
                } else if u == a {
                    b
                } else {
                    let v = a + (b - u);
                    if u > a && u < b { v.clamp(a, b) } else { v }
                }
            })
            .collect();
        KnotVector {
            knots,
            degree: self.degree,
        }
    }

    /// The knots mapped by the affine map sending the domain onto [c, d].
    pub(crate) fn mapped(&self, c: f64, d: f64) -> Result<KnotVector, Error> {
        let (a, b) = self.domain();
        let s = (d - c) / (b - a);
        // Domain ends map exactly onto c and d; interior knots stay inside.
        let knots = self
            .knots
            .iter()
            .map(|&u| {
                if u == a {
                    c
                } else if u == b {
                    d
                } else {
                    let v = c + (u - a) * s;
                    if u > a && u < b { v.clamp(c, d) } else { v }
                }
            })
            .collect();
        KnotVector::new(self.degree, knots)
    }
}

/// Errors (never ∞ or NaN as a value) when a basis value or derivative
/// overflows: high derivatives over short spans grow like m!/hᵏ.
fn check_basis_values(values: &[f64], t: f64) -> Result<(), Error> {
    if values.iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(Error::Degenerate {
            what: crate::Undefined::FiniteDerivative,
            t,
            u: None,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_vectors() {
        assert!(matches!(
            KnotVector::new(1, vec![0.0, 0.0, 1.0, f64::NAN]),
            Err(Error::NonFinite {
                at: crate::Index::Element(3),
                ..
            })
        ));
        assert!(matches!(
            KnotVector::new(1, vec![0.0, 0.0, 1.0]),
            Err(Error::TooFew { min: 4, .. })
        ));
        assert!(matches!(
            KnotVector::new(0, vec![0.0, 0.0, 1.0, 1.0]),
            Err(Error::Degree { .. })
        ));
        assert!(matches!(
            KnotVector::new(1, vec![0.0, 0.0, 0.0, 0.0]),
            Err(Error::KnotMultiplicity { .. })
        ));
        // interior multiplicity m + 1 = 3 for degree 2
        assert_eq!(
            KnotVector::new(2, vec![0., 0., 0., 1., 1., 1., 2., 2., 2.]).unwrap_err(),
            Error::KnotMultiplicity {
                value: 1.0,
                max: 2,
                found: 3
            }
        );
        // unclamped with an empty first span
        assert!(matches!(
            KnotVector::new(2, vec![0., 1., 2., 2., 3., 4., 5.]),
            Err(Error::EmptyEndSpan { index: 2, .. })
        ));
    }

    #[test]
    fn basis_derivatives_match_curve_derivatives() {
        use crate::{Point, RationalBSpline, RationalCurve};
        use glam::DVec4;
        let u = KnotVector::new(4, vec![0., 0.5, 1., 1., 2., 3., 4.5, 5., 6., 6.5, 7.]).unwrap();
        let (a, b) = u.domain();
        let n = u.control_count();
        for s in 0..=12 {
            let t = a + (b - a) * s as f64 / 12.0;
            let mut d = [0.0; 6 * 5];
            let k = u.basis_derivatives(t, 5, &mut d).unwrap();
            for j in 0..=4 {
                // The curve with control vectors δᵢⱼ·(1, 0, 0, 0) + (0, 0, 0, 1)
                // has x-coordinate N_{i,4}(t) in homogeneous form.
                let i = k - 4 + j;
                let control = (0..n)
                    .map(|l| DVec4::new(if l == i { 1.0 } else { 0.0 }, 0.0, 0.0, 1.0))
                    .collect();
                let c = RationalBSpline::<Point>::new(u.clone(), control).unwrap();
                let mut h = [DVec4::ZERO; 6];
                c.derivatives_into(t, &mut h).unwrap();
                for (order, hv) in h.iter().enumerate() {
                    let got = d[order * 5 + j];
                    assert!(
                        (got - hv.x).abs() <= 1e-12 * (1.0 + hv.x.abs()),
                        "t = {t}, N^({order})_{i} = {got} vs {}",
                        hv.x
                    );
                }
            }
        }
        assert!(u.basis_derivatives(0.5, 2, &mut [0.0; 14]).is_err());
        assert!(u.basis_derivatives(100.0, 2, &mut [0.0; 15]).is_err());
    }

    #[test]
    fn basis_sums_to_one_and_matches_single_functions() {
        let u = KnotVector::new(3, vec![0., 0.5, 1., 1., 2., 3., 4.5, 5., 6.]).unwrap();
        let (a, b) = u.domain();
        for s in 0..=20 {
            let t = a + (b - a) * s as f64 / 20.0;
            let mut n = [0.0; 4];
            let k = u.basis(t, &mut n).unwrap();
            assert!((n.iter().sum::<f64>() - 1.0).abs() < 1e-14);
            for (j, nj) in n.iter().enumerate() {
                let single = u.basis_function(k - 3 + j, t).unwrap();
                assert!((single - nj).abs() < 1e-14, "t={t} j={j}");
            }
        }
    }

    /// Regression (issue 10, item 1): spans tiny in absolute terms are
    /// rejected, and overflowing basis derivatives are errors.
    #[test]
    fn absolutely_tiny_spans_and_overflowing_derivatives() {
        assert!(matches!(
            KnotVector::new(1, vec![0., 0., 5e-324, 5e-324]),
            Err(Error::KnotSpanTooShort { .. })
        ));
        assert!(matches!(
            KnotVector::new(
                1,
                vec![-2.9380188003615206e-307, -2.1676366441672e-310, 0.0, 0.0]
            ),
            Err(Error::KnotSpanTooShort { .. })
        ));
        let k = KnotVector::new(2, vec![0., 0., 0., 1e-160, 1e-160, 1e-160]).unwrap();
        let mut out = [0.0; 9];
        assert!(matches!(
            k.basis_derivatives(0.5e-160, 2, &mut out),
            Err(Error::Degenerate { .. })
        ));
        let mut b = [0.0; 3];
        assert_eq!(k.basis(0.5e-160, &mut b).unwrap(), 2);
        assert!((b.iter().sum::<f64>() - 1.0).abs() < 1e-15);
    }
}
