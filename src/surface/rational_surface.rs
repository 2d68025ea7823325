//! The rational tensor-product B-spline surface: control net, knot vectors,
//! evaluation of the homogeneous point.

use crate::error::{Counted, Undefined};
use glam::{DVec3, DVec4};

use super::with_zeroed;
use crate::curve::{de_boor_steps, with_copy};
use crate::projective::DEPENDENCE_TOLERANCE;
use crate::{Error, KnotVector, Point, RationalBSpline};

/// A rational tensor-product B-spline surface of degree p in t and q in u
/// ([Pottmann & Farin 1995], §5, eq. 12; [notes](crate::math) §4),
///
/// ```text
/// X(t, u) = Σᵢ Σⱼ Nᵢᵖ(t)·Nⱼ^q(u)·Pᵢⱼ,   S(t, u) = (X₁, X₂, X₃)/X₄,
/// (t, u) ∈ [t_p, t_{n+1}] × [u_q, u_{l+1}]
/// ```
///
/// with homogeneous control points Pᵢⱼ = (w·x, w·y, w·z, w) (weight last,
/// [notes](crate::math) §1; any sign, w = 0 a point at infinity) over two validated
/// [`KnotVector`]s, clamped or not. A rational Bézier patch of degrees
/// (p, q) is the special case of the knot vectors [`KnotVector::bezier`];
/// a developable from [`DualBezier`](crate::DualBezier) conversion is a
/// (2m − 2, 1) patch whose u = const lines are the generators.
///
/// Storage: the net is kept **column by column**, each column being the
/// control polygon of one t-curve (fixed u-index j), so that the de Boor
/// kernel in t reads a contiguous slice:
///
/// ```text
/// net[j·(n + 1) + i] = Pᵢⱼ,   0 ≤ i ≤ n (t-index), 0 ≤ j ≤ l (u-index)
/// ```
///
/// ```
/// use developable::RationalSurface;
/// use glam::{DVec3, DVec4};
/// // A quarter of the cylinder x² + y² = 4, 0 ≤ z ≤ 3: the rational
/// // quadratic quarter circle (weights 1, √½, 1) times a segment, degrees (2, 1).
/// let w = std::f64::consts::FRAC_1_SQRT_2;
/// let col = |x: f64, y: f64, c: f64| vec![DVec4::new(c * x, c * y, 0.0, c), DVec4::new(c * x, c * y, 3.0 * c, c)];
/// let s = RationalSurface::from_bezier_net(vec![col(2.0, 0.0, 1.0), col(2.0, 2.0, w), col(0.0, 2.0, 1.0)]).unwrap();
/// assert_eq!(s.degrees(), (2, 1));
/// let p = s.point(0.3, 0.7).unwrap();
/// assert!((p.truncate().length() - 2.0).abs() < 1e-14 && (p.z - 2.1).abs() < 1e-14);
/// ```
///
/// [Pottmann & Farin 1995]: https://doi.org/10.1016/0167-8396(94)00031-M
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(try_from = "RawSurface", into = "RawSurface")
)]
pub struct RationalSurface {
    /// Knots in t (degree p, n + 1 control points per column).
    pub(super) knots_t: KnotVector,
    /// Knots in u (degree q, l + 1 control columns).
    pub(super) knots_u: KnotVector,
    /// Homogeneous control points, column-major: `net[j·(n+1) + i]` = `P_ij`.
    pub(super) net: Vec<DVec4>,
}

/// The serialized form of a [`RationalSurface`]: knot vectors and
/// `rows[i][j]` as in [`RationalSurface::new`].
#[cfg(feature = "serde")]
#[derive(serde::Serialize, serde::Deserialize)]
struct RawSurface {
    knots_t: KnotVector,
    knots_u: KnotVector,
    rows: Vec<Vec<DVec4>>,
}

#[cfg(feature = "serde")]
impl TryFrom<RawSurface> for RationalSurface {
    type Error = Error;
    fn try_from(r: RawSurface) -> Result<Self, Error> {
        RationalSurface::new(r.knots_t, r.knots_u, r.rows)
    }
}

#[cfg(feature = "serde")]
impl From<RationalSurface> for RawSurface {
    fn from(s: RationalSurface) -> RawSurface {
        RawSurface {
            rows: s.rows(),
            knots_t: s.knots_t,
            knots_u: s.knots_u,
        }
    }
}

impl RationalSurface {
    /// A surface from its knot vectors and control net, `rows[i][j]` being
    /// the homogeneous control point `P_ij` with t-index i and u-index j.
    /// Errors ([`Error::Count`]) unless there are as many rows as `knots_t`
    /// has control points and every row has as many points as `knots_u` has;
    /// errors naming (i, j) ([`Index::Net`](crate::Index::Net)) for a
    /// non-finite ([`Error::NonFinite`]) or zero ([`Error::ZeroVector`])
    /// vector.
    ///
    /// ```
    /// use developable::{Error, Index, KnotVector, RationalSurface};
    /// use glam::DVec4;
    /// let (kt, ku) = (KnotVector::clamped_uniform(2, 4).unwrap(), KnotVector::bezier(1).unwrap());
    /// let rows: Vec<Vec<DVec4>> = (0..4).map(|i| vec![DVec4::new(i as f64, 0.0, 0.0, 1.0),
    ///     DVec4::new(i as f64, 1.0, 0.0, 1.0)]).collect();
    /// let s = RationalSurface::new(kt.clone(), ku.clone(), rows.clone()).unwrap();
    /// // A planar net gives a planar surface: z = 0 everywhere.
    /// assert_eq!(s.point(0.37, 0.5).unwrap().z, 0.0);
    /// let mut bad = rows;
    /// bad[2][1] = DVec4::ZERO;
    /// assert_eq!(RationalSurface::new(kt, ku, bad).unwrap_err(), Error::ZeroVector { at: Index::Net { i: 2, j: 1 } });
    /// ```
    pub fn new(
        knots_t: KnotVector,
        knots_u: KnotVector,
        rows: Vec<Vec<DVec4>>,
    ) -> Result<Self, Error> {
        let (nt, nu) = (knots_t.control_count(), knots_u.control_count());
        if rows.len() != nt {
            return Err(Error::Count {
                what: Counted::NetRows,
                expected: nt,
                found: rows.len(),
            });
        }
        if let Some(row) = rows.iter().find(|row| row.len() != nu) {
            return Err(Error::Count {
                what: Counted::NetColumns,
                expected: nu,
                found: row.len(),
            });
        }
        for (i, row) in rows.iter().enumerate() {
            for (j, v) in row.iter().enumerate() {
                if let Some(&value) = v.to_array().iter().find(|c| !c.is_finite()) {
                    return Err(Error::NonFinite {
                        at: crate::Index::Net { i, j },
                        value,
                    });
                }
                if *v == DVec4::ZERO {
                    return Err(Error::ZeroVector {
                        at: crate::Index::Net { i, j },
                    });
                }
            }
        }
        let mut net = Vec::with_capacity(nt * nu);
        for j in 0..nu {
            net.extend(rows.iter().map(|row| row[j]));
        }
        Ok(RationalSurface {
            knots_t,
            knots_u,
            net,
        })
    }

    /// A rational Bézier patch of degrees (`rows.len()` − 1,
    /// `rows[0].len()` − 1) over [0, 1]²: [`RationalSurface::new`] with
    /// the knot vectors [`KnotVector::bezier`]. Errors for fewer than two
    /// rows or columns, ragged rows, a degree above
    /// [`MAX_DEGREE`](crate::MAX_DEGREE), or a bad point.
    ///
    /// ```
    /// use developable::RationalSurface;
    /// use glam::{DVec3, DVec4};
    /// // The bilinear patch through four corners interpolates them.
    /// let p = |x: f64, y: f64, z: f64| DVec4::new(x, y, z, 1.0);
    /// let s = RationalSurface::from_bezier_net(vec![vec![p(0., 0., 0.), p(0., 1., 0.)],
    ///     vec![p(1., 0., 0.), p(1., 1., 1.)]]).unwrap();
    /// assert_eq!(s.point(1.0, 1.0).unwrap(), DVec3::ONE);
    /// assert_eq!(s.point(0.5, 0.5).unwrap(), DVec3::new(0.5, 0.5, 0.25)); // z = xy
    /// ```
    pub fn from_bezier_net(rows: Vec<Vec<DVec4>>) -> Result<Self, Error> {
        if rows.len() < 2 {
            return Err(Error::TooFew {
                what: crate::Counted::NetRows,
                min: 2,
                found: rows.len(),
            });
        }
        let first = rows.first().map_or(0, Vec::len);
        if first < 2 {
            return Err(Error::TooFew {
                what: crate::Counted::NetColumns,
                min: 2,
                found: first,
            });
        }
        let (p, q) = (rows.len() - 1, first - 1);
        Self::new(KnotVector::bezier(p)?, KnotVector::bezier(q)?, rows)
    }

    /// The degrees (p, q) in t and u.
    ///
    /// ```
    /// use developable::RationalSurface;
    /// use glam::DVec4;
    /// let s = RationalSurface::from_bezier_net(vec![vec![DVec4::W; 2]; 3]).unwrap();
    /// assert_eq!(s.degrees(), (2, 1)); // three rows: quadratic in t
    /// ```
    #[inline]
    #[must_use]
    pub fn degrees(&self) -> (usize, usize) {
        (self.knots_t.degree(), self.knots_u.degree())
    }

    /// The numbers (n + 1, l + 1) of control points in t and u.
    ///
    /// ```
    /// use developable::{KnotVector, RationalSurface};
    /// use glam::DVec4;
    /// let s = RationalSurface::new(KnotVector::clamped_uniform(2, 5).unwrap(),
    ///     KnotVector::bezier(1).unwrap(), vec![vec![DVec4::W; 2]; 5]).unwrap();
    /// assert_eq!(s.control_counts(), (5, 2));
    /// ```
    #[inline]
    #[must_use]
    pub fn control_counts(&self) -> (usize, usize) {
        (self.knots_t.control_count(), self.knots_u.control_count())
    }

    /// The knot vector in t.
    ///
    /// ```
    /// use developable::RationalSurface;
    /// use glam::DVec4;
    /// let s = RationalSurface::from_bezier_net(vec![vec![DVec4::W; 2]; 3]).unwrap();
    /// assert_eq!(s.knots_t().knots(), &[0.0, 0.0, 0.0, 1.0, 1.0, 1.0]);
    /// ```
    #[inline]
    #[must_use]
    pub fn knots_t(&self) -> &KnotVector {
        &self.knots_t
    }

    /// The knot vector in u.
    ///
    /// ```
    /// use developable::RationalSurface;
    /// use glam::DVec4;
    /// let s = RationalSurface::from_bezier_net(vec![vec![DVec4::W; 2]; 3]).unwrap();
    /// assert_eq!(s.knots_u().knots(), &[0.0, 0.0, 1.0, 1.0]);
    /// ```
    #[inline]
    #[must_use]
    pub fn knots_u(&self) -> &KnotVector {
        &self.knots_u
    }

    /// The parameter domain `[t_p, t_{n+1}]` in t.
    ///
    /// ```
    /// use developable::{KnotVector, RationalSurface};
    /// use glam::DVec4;
    /// let kt = KnotVector::new(1, vec![0., 1., 2., 3.]).unwrap();
    /// let s = RationalSurface::new(kt, KnotVector::bezier(1).unwrap(), vec![vec![DVec4::W; 2]; 2]).unwrap();
    /// assert_eq!(s.domain_t(), (1.0, 2.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn domain_t(&self) -> (f64, f64) {
        self.knots_t.domain()
    }

    /// The parameter domain `[u_q, u_{l+1}]` in u.
    ///
    /// ```
    /// use developable::{KnotVector, RationalSurface};
    /// use glam::DVec4;
    /// let ku = KnotVector::new(1, vec![-1., -1., 4., 4.]).unwrap();
    /// let s = RationalSurface::new(KnotVector::bezier(1).unwrap(), ku, vec![vec![DVec4::W; 2]; 2]).unwrap();
    /// assert_eq!(s.domain_u(), (-1.0, 4.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn domain_u(&self) -> (f64, f64) {
        self.knots_u.domain()
    }

    /// The homogeneous control point `P_ij` (t-index i, u-index j), `None`
    /// when an index is out of range.
    ///
    /// ```
    /// use developable::RationalSurface;
    /// use glam::DVec4;
    /// let p = |x: f64, y: f64| DVec4::new(x, y, 0.0, 1.0);
    /// let s = RationalSurface::from_bezier_net(vec![vec![p(0., 0.), p(0., 1.)], vec![p(1., 0.), p(1., 1.)]]).unwrap();
    /// assert_eq!(s.control_point(1, 0), Some(p(1.0, 0.0)));
    /// assert_eq!(s.control_point(2, 0), None);
    /// ```
    #[must_use]
    pub fn control_point(&self, i: usize, j: usize) -> Option<DVec4> {
        let (nt, nu) = self.control_counts();
        if i >= nt || j >= nu {
            return None;
        }
        self.net.get(j * nt + i).copied()
    }

    /// The control net in the layout of [`RationalSurface::new`]:
    /// `rows()[i][j]` = `P_ij` (allocates; the surface stores columns).
    ///
    /// ```
    /// use developable::{KnotVector, RationalSurface};
    /// use glam::DVec4;
    /// let rows = vec![vec![DVec4::W, DVec4::X], vec![DVec4::Y, DVec4::new(1.0, 1.0, 0.0, 1.0)]];
    /// let s = RationalSurface::from_bezier_net(rows.clone()).unwrap();
    /// assert_eq!(s.rows(), rows);
    /// ```
    #[must_use]
    pub fn rows(&self) -> Vec<Vec<DVec4>> {
        let (nt, nu) = self.control_counts();
        (0..nt)
            .map(|i| (0..nu).map(|j| self.net[j * nt + i]).collect())
            .collect()
    }

    /// The whole net in storage order, column by column:
    /// `net()[j·(n + 1) + i]` = `P_ij`.
    ///
    /// ```
    /// use developable::RationalSurface;
    /// use glam::DVec4;
    /// let s = RationalSurface::from_bezier_net(vec![vec![DVec4::W, DVec4::X], vec![DVec4::Y, DVec4::Z]]).unwrap();
    /// assert_eq!(s.net(), &[DVec4::W, DVec4::Y, DVec4::X, DVec4::Z]);
    /// ```
    #[inline]
    #[must_use]
    pub fn net(&self) -> &[DVec4] {
        &self.net
    }

    /// Control column j: the control polygon `P_0j` … `P_nj` of the t-curve
    /// of u-index j, contiguous in storage; `None` for j out of range.
    ///
    /// ```
    /// use developable::RationalSurface;
    /// use glam::DVec4;
    /// let s = RationalSurface::from_bezier_net(vec![vec![DVec4::W, DVec4::X], vec![DVec4::Y, DVec4::Z]]).unwrap();
    /// assert_eq!(s.column(1), Some(&[DVec4::X, DVec4::Z][..]));
    /// assert_eq!(s.column(2), None);
    /// ```
    #[must_use]
    pub fn column(&self, j: usize) -> Option<&[DVec4]> {
        let (nt, nu) = self.control_counts();
        if j >= nu {
            return None;
        }
        self.net.get(j * nt..(j + 1) * nt)
    }

    /// Control column j as a rational B-spline curve of points over the
    /// t-knots,
    ///
    /// ```text
    /// Rⱼ(t) = Σᵢ Nᵢᵖ(t)·Pᵢⱼ
    /// ```
    ///
    /// — for a (2m − 2, 1) developable the paper's row `P_{k,j}` (eq. 12):
    /// j = 0 is the section with α (u = 0 on a Bézier u-knot vector), j = 1
    /// the section with β. Errors ([`Error::Count`]) for j out of range.
    ///
    /// ```
    /// use developable::{PointCurve, RationalSurface};
    /// use glam::DVec4;
    /// let w = std::f64::consts::FRAC_1_SQRT_2;
    /// let col = |x: f64, y: f64, c: f64| vec![DVec4::new(c * x, c * y, 0.0, c), DVec4::new(c * x, c * y, 3.0 * c, c)];
    /// let s = RationalSurface::from_bezier_net(vec![col(2.0, 0.0, 1.0), col(2.0, 2.0, w), col(0.0, 2.0, 1.0)]).unwrap();
    /// // The top boundary of the quarter cylinder is a circle of radius 2: curvature 1/2.
    /// let top = s.column_curve(1).unwrap();
    /// assert!((top.curvature(0.4).unwrap() - 0.5).abs() < 1e-13);
    /// assert!((top.point(0.4).unwrap() - s.point(0.4, 1.0).unwrap()).length() < 1e-14);
    /// ```
    pub fn column_curve(&self, j: usize) -> Result<RationalBSpline<Point>, Error> {
        let column = self.column(j).ok_or(Error::IndexOutOfRange {
            what: crate::Counted::NetColumns,
            index: j,
            count: self.knots_u.control_count(),
        })?;
        RationalBSpline::new(self.knots_t.clone(), column.to_vec())
    }

    /// The homogeneous point X(t, u) = Σᵢ Σⱼ Nᵢᵖ(t)·Nⱼ^q(u)·Pᵢⱼ: de Boor in
    /// t on the q + 1 control columns of the u-span, then de Boor in u on
    /// their values. Never allocates. It may be zero (a base point) or have
    /// w = 0 (at infinity). Errors for (t, u) outside the domain (or NaN).
    ///
    /// ```
    /// use developable::RationalSurface;
    /// use glam::DVec4;
    /// let p = |x: f64, y: f64, z: f64, w: f64| DVec4::new(w * x, w * y, w * z, w);
    /// let s = RationalSurface::from_bezier_net(vec![vec![p(0., 0., 0., 1.), p(0., 1., 0., 3.)],
    ///     vec![p(1., 0., 0., 1.), p(1., 1., 0., 3.)]]).unwrap();
    /// // The weight is bilinear too: 1 at u = 0, 3 at u = 1.
    /// assert_eq!(s.eval_homogeneous(0.5, 0.5).unwrap().w, 2.0);
    /// assert!(s.eval_homogeneous(0.5, 1.5).is_err());
    /// ```
    pub fn eval_homogeneous(&self, t: f64, u: f64) -> Result<DVec4, Error> {
        let (span_t, span_u) = self.spans(t, u)?;
        Ok(self.point_on_spans(span_t, span_u, t, u))
    }

    /// The Cartesian point S(t, u) = (X₁, X₂, X₃)/X₄. Errors outside the
    /// domain and at a point at infinity or a base point
    /// ([`Error::Degenerate`] when |w| ≤ τ·‖X‖,
    /// τ = [`DEPENDENCE_TOLERANCE`]).
    ///
    /// ```
    /// use developable::{Error, RationalSurface};
    /// use glam::DVec4;
    /// // The weight changes sign along u: the patch passes through infinity at u = 1/2.
    /// let s = RationalSurface::from_bezier_net(vec![vec![DVec4::W, -DVec4::new(0.0, 1.0, 0.0, 1.0)],
    ///     vec![DVec4::new(1.0, 0.0, 0.0, 1.0), -DVec4::new(1.0, 1.0, 0.0, 1.0)]]).unwrap();
    /// assert!(matches!(s.point(0.3, 0.5), Err(Error::Degenerate { .. })));
    /// // S = (t, −u/(1 − 2u), 0): for u < 1/2 it runs away from the row y = 1, to y → −∞.
    /// assert_eq!(s.point(0.3, 0.25).unwrap().y, -0.5);
    /// ```
    pub fn point(&self, t: f64, u: f64) -> Result<DVec3, Error> {
        let x = self.eval_homogeneous(t, u)?;
        let at_infinity = Error::Degenerate {
            what: Undefined::FinitePoint,
            t,
            u: Some(u),
        };
        if !(x.w.abs() > DEPENDENCE_TOLERANCE * x.length()) {
            return Err(at_infinity);
        }
        let p = x.truncate() / x.w;
        if p.is_finite() {
            Ok(p)
        } else {
            Err(at_infinity)
        }
    }

    /// The spans of (t, u), or the error naming the parameter outside its
    /// domain.
    pub(super) fn spans(&self, t: f64, u: f64) -> Result<(usize, usize), Error> {
        Ok((
            span_of(&self.knots_t, crate::Parameter::T, t)?,
            span_of(&self.knots_u, crate::Parameter::U, u)?,
        ))
    }

    /// The p + 1 control points of column j that act on t-span k.
    #[inline]
    pub(super) fn local_column(&self, j: usize, span_t: usize) -> &[DVec4] {
        let p = self.knots_t.degree();
        let start = j * self.knots_t.control_count() + span_t - p;
        &self.net[start..=start + p]
    }

    /// The value at t of the t-curve of control column j (t in span k).
    #[inline]
    pub(super) fn column_value(&self, j: usize, span_t: usize, t: f64) -> DVec4 {
        let p = self.knots_t.degree();
        with_copy(self.local_column(j, span_t), |pts| {
            de_boor_steps(pts, self.knots_t.knots(), span_t, p, |_| t);
            pts[p]
        })
    }

    /// De Boor in u on the q + 1 column values `local` of u-span k. For
    /// q = 1 this is the blend (1 − λ)·A + λ·B with
    /// λ = (u − `u_k`)/(`u_{k+1}` − `u_k`) (the same arithmetic as the kernel's
    /// single step).
    #[inline]
    pub(super) fn blend_u(&self, local: &[DVec4], span_u: usize, u: f64) -> DVec4 {
        let q = self.knots_u.degree();
        let knots = self.knots_u.knots();
        if q == 1 {
            let (lo, hi) = (knots[span_u], knots[span_u + 1]);
            return local[0].lerp(local[1], (u - lo) / (hi - lo));
        }
        with_copy(local, |pts| {
            de_boor_steps(pts, knots, span_u, q, |_| u);
            pts[q]
        })
    }

    /// X(t, u) on known spans: the q + 1 column values, then de Boor in u.
    pub(super) fn point_on_spans(&self, span_t: usize, span_u: usize, t: f64, u: f64) -> DVec4 {
        let q = self.knots_u.degree();
        with_zeroed(q + 1, |local| {
            for (jj, v) in local.iter_mut().enumerate() {
                *v = self.column_value(span_u - q + jj, span_t, t);
            }
            self.blend_u(local, span_u, u)
        })
    }
}

/// The span of a surface parameter, or [`Error::ParameterOutOfDomain`].
pub(super) fn span_of(
    knots: &KnotVector,
    parameter: crate::Parameter,
    value: f64,
) -> Result<usize, Error> {
    knots.span(value).map_err(|_| {
        let (start, end) = knots.domain();
        Error::ParameterOutOfDomain {
            parameter,
            value,
            start,
            end,
        }
    })
}

#[cfg(test)]
mod tests {
    use super::super::fixtures;
    use super::*;

    #[test]
    fn net_layout_is_column_major_and_round_trips() {
        let s = fixtures::general();
        let (nt, nu) = s.control_counts();
        let rows = s.rows();
        assert_eq!((rows.len(), rows[0].len()), (nt, nu));
        for (i, row) in rows.iter().enumerate() {
            for (j, v) in row.iter().enumerate() {
                assert_eq!(s.net()[j * nt + i], *v);
                assert_eq!(s.control_point(i, j), Some(*v));
                assert_eq!(s.column(j).unwrap()[i], *v);
            }
        }
        let again = RationalSurface::new(s.knots_t().clone(), s.knots_u().clone(), rows).unwrap();
        assert_eq!(again, s);
        assert_eq!(s.control_point(nt, 0), None);
        assert_eq!(s.control_point(0, nu), None);
        assert_eq!(s.control_point(usize::MAX, usize::MAX), None);
        assert_eq!(s.column(usize::MAX), None);
    }

    #[test]
    fn bad_counts_and_points_are_reported() {
        let kt = KnotVector::clamped_uniform(2, 4).unwrap();
        let ku = KnotVector::bezier(1).unwrap();
        let good = vec![vec![DVec4::W; 2]; 4];
        assert_eq!(
            RationalSurface::new(kt.clone(), ku.clone(), good[..3].to_vec()).unwrap_err(),
            Error::Count {
                what: Counted::NetRows,
                expected: 4,
                found: 3
            }
        );
        let mut ragged = good.clone();
        ragged[1].push(DVec4::W);
        assert_eq!(
            RationalSurface::new(kt.clone(), ku.clone(), ragged).unwrap_err(),
            Error::Count {
                what: Counted::NetColumns,
                expected: 2,
                found: 3
            }
        );
        let mut nan = good.clone();
        nan[3][0].y = f64::NAN;
        assert!(matches!(
            RationalSurface::new(kt.clone(), ku.clone(), nan),
            Err(Error::NonFinite {
                at: crate::Index::Net { i: 3, j: 0 },
                value
            }) if value.is_nan()
        ));
        let mut inf = good.clone();
        inf[0][1].w = f64::INFINITY;
        assert_eq!(
            RationalSurface::new(kt.clone(), ku.clone(), inf).unwrap_err(),
            Error::NonFinite {
                at: crate::Index::Net { i: 0, j: 1 },
                value: f64::INFINITY
            }
        );
        // Bézier nets: empty, one row, empty rows, too high a degree.
        assert!(matches!(
            RationalSurface::from_bezier_net(vec![]),
            Err(Error::TooFew { .. })
        ));
        assert!(matches!(
            RationalSurface::from_bezier_net(vec![vec![]; 3]),
            Err(Error::TooFew { .. })
        ));
        assert!(matches!(
            RationalSurface::from_bezier_net(vec![vec![DVec4::W; 2]]),
            Err(Error::TooFew { found: 1, .. })
        ));
        assert!(matches!(
            RationalSurface::from_bezier_net(vec![vec![DVec4::W; 2]; crate::MAX_DEGREE + 2]),
            Err(Error::Degree { .. })
        ));
        // Points at infinity are valid control points.
        assert!(RationalSurface::new(kt, ku, vec![vec![DVec4::X; 2]; 4]).is_ok());
    }

    #[test]
    fn row_curves_are_the_boundaries() {
        let s = fixtures::general();
        let (nt, nu) = s.control_counts();
        for j in 0..nu {
            let c = s.column_curve(j).unwrap();
            assert_eq!(
                crate::RationalCurve::control_vectors(&c),
                s.column(j).unwrap()
            );
            assert_eq!(crate::RationalCurve::control_vectors(&c).len(), nt);
        }
        assert!(matches!(
            s.column_curve(nu),
            Err(Error::IndexOutOfRange { .. })
        ));
        // The general fixture's u-knots are unclamped, so no column is a
        // boundary; for the clamped cylinder column 0 is the boundary u = 0.
        let c = fixtures::cylinder(2.0, 3.0);
        let bottom = c.column_curve(0).unwrap();
        for k in 0..=10 {
            let t = k as f64 / 10.0;
            let a = crate::RationalCurve::eval_homogeneous(&bottom, t).unwrap();
            let b = c.eval_homogeneous(t, 0.0).unwrap();
            assert!((a - b).length() <= 1e-15 * a.length(), "t = {t}");
        }
    }

    #[test]
    fn evaluation_errors_name_the_parameter() {
        let s = fixtures::cylinder(1.0, 1.0);
        assert_eq!(
            s.eval_homogeneous(1.5, 0.5).unwrap_err(),
            Error::ParameterOutOfDomain {
                parameter: crate::Parameter::T,
                value: 1.5,
                start: 0.0,
                end: 1.0
            }
        );
        assert!(matches!(
            s.point(0.5, f64::NAN),
            Err(Error::ParameterOutOfDomain {
                parameter: crate::Parameter::U,
                ..
            })
        ));
        assert!(matches!(
            s.point(f64::NEG_INFINITY, 0.0),
            Err(Error::ParameterOutOfDomain {
                parameter: crate::Parameter::T,
                ..
            })
        ));
        let far = fixtures::through_infinity();
        assert_eq!(
            far.point(0.25, 0.5).unwrap_err(),
            Error::Degenerate {
                what: Undefined::FinitePoint,
                t: 0.25,
                u: Some(0.5),
            }
        );
    }

    #[test]
    fn unclamped_general_surface_matches_the_basis_functions() {
        // X(t), u) = Σ Nᵢ(t)·Nⱼ(u)·Pᵢⱼ from KnotVector::basis_function,
        // independent of the de Boor path; rounding only (1e-14 relative).
        let s = fixtures::general();
        let (nt, nu) = s.control_counts();
        for &(t, u) in &[
            (0.0, 0.0),
            (0.15, 0.2),
            (0.3, 0.4),
            (0.77, 0.91),
            (1.0, 1.0),
        ] {
            let mut sum = DVec4::ZERO;
            for i in 0..nt {
                for j in 0..nu {
                    let b = s.knots_t().basis_function(i, t).unwrap()
                        * s.knots_u().basis_function(j, u).unwrap();
                    sum += b * s.control_point(i, j).unwrap();
                }
            }
            let x = s.eval_homogeneous(t, u).unwrap();
            assert!((x - sum).length() <= 1e-14 * sum.length(), "({t}, {u})");
        }
    }
}
