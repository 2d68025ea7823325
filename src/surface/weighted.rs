//! Cartesian control points with weights: the form in which STEP, IGES and
//! 3DM files (and most NURBS libraries) store a rational surface, and the
//! accessors back to it.

use crate::error::{Counted, Index};
use glam::{DVec3, DVec4};

use super::RationalSurface;
use crate::{Error, KnotVector, Point};

impl RationalSurface {
    /// A surface from its knot vectors, Cartesian control points and
    /// weights, `points[i][j]` = pᵢⱼ and `weights[i][j]` = wᵢⱼ (t-index i,
    /// u-index j, the layout of [`RationalSurface::new`]), as a NURBS
    /// importer reads them:
    ///
    /// ```text
    /// Pᵢⱼ = (wᵢⱼ·pᵢⱼ, wᵢⱼ),   S(t, u) = Σᵢ Σⱼ Nᵢᵖ(t)·Nⱼ^q(u)·wᵢⱼ·pᵢⱼ / Σᵢ Σⱼ Nᵢᵖ(t)·Nⱼ^q(u)·wᵢⱼ
    /// ```
    ///
    /// ([Pottmann & Farin 1995], §5, eq. 12, with the homogeneous control
    /// points written out). Weights may have either sign but not be zero: a
    /// control point at infinity has no Cartesian form (give it
    /// homogeneously to [`RationalSurface::new`]).
    ///
    /// Errors, checked in this order:
    /// * [`Error::Count`] unless `points` has one row per control point of
    ///   `knots_t` and every row one point per control point of `knots_u`
    ///   (the messages of [`RationalSurface::new`]), and `weights` has
    ///   exactly the shape of `points`;
    /// * [`Error::NonFinite`] naming (i, j) as [`Index::Net`](crate::Index::Net) for a NaN or
    ///   infinite coordinate or weight, or a product wᵢⱼ·pᵢⱼ that overflows;
    /// * [`Error::ZeroVector`] naming (i, j) for wᵢⱼ = 0 (its
    ///   homogeneous vector (0·p, 0) is the zero vector).
    ///
    /// ```
    /// use developable::{Error, Index, KnotVector, RationalSurface};
    /// use glam::DVec3;
    /// // A quarter of the cylinder x² + y² = 4, 0 ≤ z ≤ 3, as a file stores it:
    /// // the quarter circle's corner point (2, 2) carries the weight √½.
    /// let w = std::f64::consts::FRAC_1_SQRT_2;
    /// let points = vec![
    ///     vec![DVec3::new(2.0, 0.0, 0.0), DVec3::new(2.0, 0.0, 3.0)],
    ///     vec![DVec3::new(2.0, 2.0, 0.0), DVec3::new(2.0, 2.0, 3.0)],
    ///     vec![DVec3::new(0.0, 2.0, 0.0), DVec3::new(0.0, 2.0, 3.0)],
    /// ];
    /// let weights = vec![vec![1.0, 1.0], vec![w, w], vec![1.0, 1.0]];
    /// let (kt, ku) = (KnotVector::bezier(2).unwrap(), KnotVector::bezier(1).unwrap());
    /// let s = RationalSurface::from_weighted(kt.clone(), ku.clone(), &points, &weights).unwrap();
    /// let p = s.point(0.3, 0.7).unwrap();
    /// assert!((p.truncate().length() - 2.0).abs() < 1e-14 && (p.z - 2.1).abs() < 1e-14);
    /// // A zero weight is reported with its indices.
    /// let mut bad = weights.clone();
    /// bad[1][0] = 0.0;
    /// assert_eq!(RationalSurface::from_weighted(kt, ku, &points, &bad).unwrap_err(),
    ///     Error::ZeroVector { at: Index::Net { i: 1, j: 0 } });
    /// ```
    ///
    /// [Pottmann & Farin 1995]: https://doi.org/10.1016/0167-8396(94)00031-M
    pub fn from_weighted(
        knots_t: KnotVector,
        knots_u: KnotVector,
        points: &[Vec<DVec3>],
        weights: &[Vec<f64>],
    ) -> Result<Self, Error> {
        check_shape(
            points,
            knots_t.control_count(),
            knots_u.control_count(),
            Counted::NetRows,
            Counted::NetColumns,
        )?;
        let rows = weighted_rows(points, weights)?;
        Self::new(knots_t, knots_u, rows)
    }

    /// A rational Bézier patch from Cartesian control points and weights:
    /// [`RationalSurface::from_weighted`] with the knot vectors
    /// [`KnotVector::bezier`] of degrees (`points.len()` − 1,
    /// `points[0].len()` − 1), over [0, 1]². The counterpart of
    /// [`RationalSurface::from_bezier_net`]; errors as both.
    ///
    /// ```
    /// use developable::RationalSurface;
    /// use glam::DVec3;
    /// // Bilinear in t and u, the corner (1, 1, 1) pulled by the weight 3:
    /// // the centre is (Σ wᵢⱼ·pᵢⱼ)/(Σ wᵢⱼ) = (4, 4, 3)/6.
    /// let p = |x: f64, y: f64, z: f64| DVec3::new(x, y, z);
    /// let points = vec![vec![p(0., 0., 0.), p(0., 1., 0.)], vec![p(1., 0., 0.), p(1., 1., 1.)]];
    /// let s = RationalSurface::from_weighted_bezier(&points, &[vec![1.0, 1.0], vec![1.0, 3.0]]).unwrap();
    /// assert!((s.point(0.5, 0.5).unwrap() - DVec3::new(4.0, 4.0, 3.0) / 6.0).length() < 1e-15);
    /// assert_eq!(s.point(1.0, 1.0).unwrap(), DVec3::ONE); // corners interpolated
    /// ```
    pub fn from_weighted_bezier(
        points: &[Vec<DVec3>],
        weights: &[Vec<f64>],
    ) -> Result<Self, Error> {
        let rows = points.len();
        let columns = points.first().map_or(0, Vec::len);
        check_shape(points, rows, columns, Counted::NetRows, Counted::NetColumns)?;
        Self::from_bezier_net(weighted_rows(points, weights)?)
    }

    /// The weight wᵢⱼ (the last homogeneous coordinate of `P_ij`, t-index
    /// i, u-index j), `None` when an index is out of range. Zero for a
    /// control point at infinity; a net given to
    /// [`RationalSurface::from_weighted`] returns its weights unchanged.
    ///
    /// ```
    /// use developable::RationalSurface;
    /// use glam::DVec3;
    /// let points = vec![vec![DVec3::ZERO, DVec3::Y], vec![DVec3::X, DVec3::ONE]];
    /// let s = RationalSurface::from_weighted_bezier(&points, &[vec![1.0, 2.0], vec![0.5, 4.0]]).unwrap();
    /// assert_eq!(s.weight(1, 0), Some(0.5));
    /// assert_eq!(s.weight(2, 0), None);
    /// ```
    #[must_use]
    pub fn weight(&self, i: usize, j: usize) -> Option<f64> {
        self.control_point(i, j).map(|v| v.w)
    }

    /// The Cartesian control point pᵢⱼ = (X, Y, Z)/W of `P_ij` (t-index i,
    /// u-index j), `None` when an index is out of range or the point lies
    /// at infinity. "At infinity" is the crate's scale-free test
    /// [`Point::is_at_infinity`], |W| ≤ τ·‖`P_ij`‖ with
    /// τ = [`DEPENDENCE_TOLERANCE`](crate::DEPENDENCE_TOLERANCE), the same
    /// one [`RationalSurface::point`] applies to the surface's points: a
    /// coordinate beyond about 10¹² times the weight counts as infinite.
    /// For a net from [`RationalSurface::from_weighted`] (within that
    /// range) this is the given point up to the rounding of (w·p)/w.
    ///
    /// ```
    /// use developable::RationalSurface;
    /// use glam::{DVec3, DVec4};
    /// let s = RationalSurface::from_bezier_net(vec![vec![DVec4::new(2.0, 4.0, 6.0, 2.0), DVec4::Y],
    ///     vec![DVec4::new(-1.0, 0.0, 0.0, -1.0), DVec4::new(1.0, 1.0, 0.0, 1.0)]]).unwrap();
    /// assert_eq!(s.cartesian_control_point(0, 0), Some(DVec3::new(1.0, 2.0, 3.0)));
    /// assert_eq!(s.cartesian_control_point(1, 0), Some(DVec3::X)); // negative weight
    /// assert_eq!(s.cartesian_control_point(0, 1), None); // the direction y, at infinity
    /// assert_eq!(s.cartesian_control_point(0, 2), None); // out of range
    /// ```
    #[must_use]
    pub fn cartesian_control_point(&self, i: usize, j: usize) -> Option<DVec3> {
        cartesian(self.control_point(i, j)?)
    }

    /// All weights in the layout of [`RationalSurface::new`] and
    /// [`RationalSurface::rows`]: `weights()[i][j]` =
    /// [`weight(i, j)`](RationalSurface::weight) (allocates).
    /// Together with [`RationalSurface::cartesian_rows`] this is the input
    /// of [`RationalSurface::from_weighted`] when no control point lies at
    /// infinity.
    ///
    /// ```
    /// use developable::{KnotVector, RationalSurface};
    /// use glam::DVec3;
    /// let points = vec![vec![DVec3::ZERO, DVec3::Y], vec![DVec3::X, DVec3::ONE], vec![DVec3::Z, DVec3::NEG_Z]];
    /// let weights = vec![vec![1.0, 2.0], vec![0.5, 4.0], vec![1.0, 1.0]];
    /// let s = RationalSurface::from_weighted_bezier(&points, &weights).unwrap();
    /// assert_eq!(s.weights(), weights);
    /// // The round trip through the Cartesian form gives the same surface.
    /// let rows: Vec<Vec<DVec3>> = s.cartesian_rows().into_iter()
    ///     .map(|row| row.into_iter().map(Option::unwrap).collect()).collect();
    /// let again = RationalSurface::from_weighted(s.knots_t().clone(), s.knots_u().clone(), &rows, &s.weights()).unwrap();
    /// assert!((again.point(0.3, 0.6).unwrap() - s.point(0.3, 0.6).unwrap()).length() < 1e-15);
    /// ```
    #[must_use]
    pub fn weights(&self) -> Vec<Vec<f64>> {
        self.rows()
            .into_iter()
            .map(|row| row.into_iter().map(|v| v.w).collect())
            .collect()
    }

    /// All Cartesian control points in the layout of
    /// [`RationalSurface::new`] and [`RationalSurface::rows`]:
    /// `cartesian_rows()[i][j]` =
    /// [`cartesian_control_point(i, j)`](RationalSurface::cartesian_control_point),
    /// `None` for a control point at infinity (allocates).
    ///
    /// ```
    /// use developable::RationalSurface;
    /// use glam::{DVec3, DVec4};
    /// let s = RationalSurface::from_bezier_net(vec![vec![DVec4::new(2.0, 0.0, 0.0, 2.0), DVec4::Z],
    ///     vec![DVec4::new(0.0, 3.0, 0.0, 3.0), DVec4::new(0.0, 0.0, 1.0, 1.0)]]).unwrap();
    /// assert_eq!(s.cartesian_rows(), vec![vec![Some(DVec3::X), None], vec![Some(DVec3::Y), Some(DVec3::Z)]]);
    /// ```
    #[must_use]
    pub fn cartesian_rows(&self) -> Vec<Vec<Option<DVec3>>> {
        self.rows()
            .into_iter()
            .map(|row| row.into_iter().map(cartesian).collect())
            .collect()
    }
}

impl RationalSurface {
    /// The bounding box (min, max) of the finite Cartesian control points,
    /// `None` when every control point lies at infinity.
    pub(super) fn cartesian_bounds(&self) -> Option<(DVec3, DVec3)> {
        self.net
            .iter()
            .filter_map(|v| cartesian(*v))
            .fold(None, |acc, p| match acc {
                None => Some((p, p)),
                Some((lo, hi)) => Some((lo.min(p), hi.max(p))),
            })
    }
}

/// The Cartesian point of a homogeneous control point, `None` at infinity
/// (the zero vector cannot occur in a validated net, and is `None` too).
fn cartesian(v: DVec4) -> Option<DVec3> {
    Point::from_homogeneous(v).ok()?.to_cartesian()
}

/// [`Error::Count`] unless `grid` has `rows` rows of `columns` entries.
fn check_shape<T>(
    grid: &[Vec<T>],
    rows: usize,
    columns: usize,
    what_rows: Counted,
    what_columns: Counted,
) -> Result<(), Error> {
    if grid.len() != rows {
        return Err(Error::Count {
            what: what_rows,
            expected: rows,
            found: grid.len(),
        });
    }
    if let Some(row) = grid.iter().find(|row| row.len() != columns) {
        return Err(Error::Count {
            what: what_columns,
            expected: columns,
            found: row.len(),
        });
    }
    Ok(())
}

/// The homogeneous rows (w·p, w) of a rectangular grid of points (its
/// shape already checked) and weights of the same shape.
fn weighted_rows(points: &[Vec<DVec3>], weights: &[Vec<f64>]) -> Result<Vec<Vec<DVec4>>, Error> {
    let columns = points.first().map_or(0, Vec::len);
    check_shape(
        weights,
        points.len(),
        columns,
        Counted::WeightRows,
        Counted::WeightColumns,
    )?;
    points
        .iter()
        .zip(weights)
        .enumerate()
        .map(|(i, (row, row_weights))| {
            row.iter()
                .zip(row_weights)
                .enumerate()
                .map(|(j, (p, &w))| weighted_point(*p, w, i, j))
                .collect()
        })
        .collect()
}

/// (w·p, w), or the error naming (i, j).
fn weighted_point(p: DVec3, w: f64, i: usize, j: usize) -> Result<DVec4, Error> {
    let non_finite = |v: DVec4| v.to_array().into_iter().find(|c| !c.is_finite());
    if let Some(value) = non_finite(p.extend(w)) {
        return Err(Error::NonFinite {
            at: Index::Net { i, j },
            value,
        });
    }
    if w == 0.0 {
        return Err(Error::ZeroVector {
            at: Index::Net { i, j },
        });
    }
    let v = (p * w).extend(w);
    if let Some(value) = non_finite(v) {
        return Err(Error::NonFinite {
            at: Index::Net { i, j },
            value,
        });
    }
    Ok(v)
}

#[cfg(test)]
mod tests {
    use super::super::fixtures;
    use super::*;

    /// The Cartesian points and weights of a surface none of whose control
    /// points lies at infinity.
    fn split(s: &RationalSurface) -> (Vec<Vec<DVec3>>, Vec<Vec<f64>>) {
        let points = s
            .cartesian_rows()
            .into_iter()
            .map(|row| row.into_iter().map(Option::unwrap).collect())
            .collect();
        (points, s.weights())
    }

    #[test]
    fn round_trip_through_the_cartesian_form() {
        // (w·p)/w and w·((w·p)/w) are within an ulp or two of the input:
        // the rebuilt net agrees to 1e-15 relative, its points to 1e-14.
        for s in [
            fixtures::general(),
            fixtures::sphere_octant(1.5),
            fixtures::cylinder(2.0, 3.0),
        ] {
            let (points, weights) = split(&s);
            let again = RationalSurface::from_weighted(
                s.knots_t().clone(),
                s.knots_u().clone(),
                &points,
                &weights,
            )
            .unwrap();
            assert_eq!(again.weights(), weights);
            assert_eq!(again.knots_t(), s.knots_t());
            for (a, b) in again.net().iter().zip(s.net()) {
                assert!((*a - *b).length() <= 1e-15 * b.length(), "{a} vs {b}");
            }
            for (i, row) in points.iter().enumerate() {
                for (j, &q) in row.iter().enumerate() {
                    assert_eq!(again.weight(i, j), s.weight(i, j));
                    let p = again.cartesian_control_point(i, j).unwrap();
                    assert!((p - q).length() <= 1e-15 * q.length().max(1.0));
                }
            }
            for (t, u) in [(0.1, 0.2), (0.5, 0.5), (0.9, 0.35)] {
                let (p, q) = (again.point(t, u).unwrap(), s.point(t, u).unwrap());
                assert!((p - q).length() <= 1e-14 * q.length().max(1.0));
            }
        }
    }

    #[test]
    fn bezier_form_matches_the_homogeneous_bezier_net() {
        let s = fixtures::sphere_octant(2.0);
        let (points, weights) = split(&s);
        let again = RationalSurface::from_weighted_bezier(&points, &weights).unwrap();
        assert_eq!(again.degrees(), (2, 2));
        for (t, u) in [(0.0, 0.0), (0.3, 0.8), (0.7, 0.1)] {
            let p = again.point(t, u).unwrap();
            assert!((p.length() - 2.0).abs() < 1e-14, "on the sphere");
        }
    }

    #[test]
    fn negative_weights_keep_the_point() {
        // (−2·p, −2) is the same projective point as (p, 1): same surface.
        let p = |x: f64, y: f64, z: f64| DVec3::new(x, y, z);
        let points = vec![
            vec![p(0., 0., 0.), p(0., 1., 0.)],
            vec![p(1., 0., 0.), p(1., 1., 1.)],
        ];
        let plus = RationalSurface::from_weighted_bezier(&points, &vec![vec![1.0; 2]; 2]).unwrap();
        let minus =
            RationalSurface::from_weighted_bezier(&points, &vec![vec![-2.0; 2]; 2]).unwrap();
        assert_eq!(minus.weight(0, 0), Some(-2.0));
        assert_eq!(minus.cartesian_control_point(1, 1), Some(DVec3::ONE));
        let (a, b) = (
            plus.point(0.3, 0.4).unwrap(),
            minus.point(0.3, 0.4).unwrap(),
        );
        assert!((a - b).length() < 1e-15);
    }

    #[test]
    fn shapes_are_checked_before_values() {
        let kt = KnotVector::clamped_uniform(2, 4).unwrap();
        let ku = KnotVector::bezier(1).unwrap();
        let points = vec![vec![DVec3::ONE; 2]; 4];
        let weights = vec![vec![1.0; 2]; 4];
        let build = |p: &[Vec<DVec3>], w: &[Vec<f64>]| {
            RationalSurface::from_weighted(kt.clone(), ku.clone(), p, w)
        };
        assert!(build(&points, &weights).is_ok());
        // A NaN in a net of the wrong shape: the shape is reported.
        let mut short = points[..3].to_vec();
        short[0][0].x = f64::NAN;
        assert_eq!(
            build(&short, &weights).unwrap_err(),
            Error::Count {
                what: Counted::NetRows,
                expected: 4,
                found: 3
            }
        );
        let mut ragged = points.clone();
        ragged[2].pop();
        assert_eq!(
            build(&ragged, &weights).unwrap_err(),
            Error::Count {
                what: Counted::NetColumns,
                expected: 2,
                found: 1
            }
        );
        assert_eq!(
            build(&points, &weights[..2]).unwrap_err(),
            Error::Count {
                what: Counted::WeightRows,
                expected: 4,
                found: 2
            }
        );
        let mut ragged_weights = weights.clone();
        ragged_weights[3].push(1.0);
        assert_eq!(
            build(&points, &ragged_weights).unwrap_err(),
            Error::Count {
                what: Counted::WeightColumns,
                expected: 2,
                found: 3
            }
        );
        // Bézier nets: empty, one row, empty rows, ragged rows.
        assert!(matches!(
            RationalSurface::from_weighted_bezier(&[], &[]),
            Err(Error::TooFew { .. })
        ));
        assert!(matches!(
            RationalSurface::from_weighted_bezier(&vec![vec![]; 2], &vec![vec![]; 2]),
            Err(Error::TooFew { .. })
        ));
        assert!(matches!(
            RationalSurface::from_weighted_bezier(&points[..1], &weights[..1]),
            Err(Error::TooFew { found: 1, .. })
        ));
        assert!(matches!(
            RationalSurface::from_weighted_bezier(&ragged, &weights),
            Err(Error::Count {
                expected: 2,
                found: 1,
                ..
            })
        ));
        assert!(matches!(
            RationalSurface::from_weighted_bezier(&points, &weights[..3]),
            Err(Error::Count {
                expected: 4,
                found: 3,
                ..
            })
        ));
    }

    #[test]
    fn bad_values_name_their_indices() {
        let kt = KnotVector::clamped_uniform(2, 4).unwrap();
        let ku = KnotVector::bezier(1).unwrap();
        let points = vec![vec![DVec3::ONE; 2]; 4];
        let weights = vec![vec![1.0; 2]; 4];
        let build = |p: &[Vec<DVec3>], w: &[Vec<f64>]| {
            RationalSurface::from_weighted(kt.clone(), ku.clone(), p, w)
        };
        let mut nan = points.clone();
        nan[3][1].z = f64::NAN;
        assert!(matches!(
            build(&nan, &weights),
            Err(Error::NonFinite { at: Index::Net { i: 3, j: 1 }, value }) if value.is_nan()
        ));
        let mut inf = weights.clone();
        inf[1][0] = f64::NEG_INFINITY;
        assert_eq!(
            build(&points, &inf).unwrap_err(),
            Error::NonFinite {
                at: Index::Net { i: 1, j: 0 },
                value: f64::NEG_INFINITY
            }
        );
        let mut nan_weight = weights.clone();
        nan_weight[0][1] = f64::NAN;
        assert!(matches!(
            build(&points, &nan_weight),
            Err(Error::NonFinite {
                at: Index::Net { i: 0, j: 1 },
                ..
            })
        ));
        // An infinite point with a zero weight is still non-finite input.
        let mut both = points.clone();
        both[2][0].x = f64::INFINITY;
        let mut zero = weights.clone();
        zero[2][0] = 0.0;
        assert!(matches!(
            build(&both, &zero),
            Err(Error::NonFinite {
                at: Index::Net { i: 2, j: 0 },
                ..
            })
        ));
        zero[2][0] = -0.0;
        assert_eq!(
            build(&points, &zero).unwrap_err(),
            Error::ZeroVector {
                at: Index::Net { i: 2, j: 0 }
            }
        );
        // w·p overflows although both factors are finite.
        let mut big = points.clone();
        big[1][1].y = 1e300;
        let mut heavy = weights.clone();
        heavy[1][1] = 1e10;
        assert_eq!(
            build(&big, &heavy).unwrap_err(),
            Error::NonFinite {
                at: Index::Net { i: 1, j: 1 },
                value: f64::INFINITY
            }
        );
        assert!(build(&big, &weights).is_ok());
    }

    #[test]
    fn accessors_out_of_range_and_at_infinity() {
        let s = fixtures::through_infinity();
        let (nt, nu) = s.control_counts();
        for (i, j) in [(nt, 0), (0, nu), (usize::MAX, usize::MAX)] {
            assert_eq!(s.weight(i, j), None);
            assert_eq!(s.cartesian_control_point(i, j), None);
        }
        assert_eq!(s.weight(0, 1), Some(-1.0));
        assert_eq!(
            s.cartesian_control_point(0, 1),
            Some(DVec3::new(0.0, 1.0, 0.0))
        );
        // Points at infinity: exactly (w = 0) and within the scale-free
        // tolerance (|w| ≤ 1e-12·‖P‖); 2⁻³⁶ ≈ 1.5e-11 is still finite.
        let s = RationalSurface::from_bezier_net(vec![
            vec![DVec4::X, DVec4::new(1.0, 0.0, 0.0, 1e-13)],
            vec![DVec4::W, DVec4::new(1.0, 0.0, 0.0, 2f64.powi(-36))],
        ])
        .unwrap();
        assert_eq!(
            s.cartesian_rows(),
            vec![
                vec![None, None],
                vec![Some(DVec3::ZERO), Some(DVec3::new(2f64.powi(36), 0.0, 0.0))]
            ]
        );
        assert_eq!(
            s.weights(),
            vec![vec![0.0, 1e-13], vec![1.0, 2f64.powi(-36)]]
        );
    }
}
