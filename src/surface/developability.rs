//! The developability check of a rational ruled surface given by two rows
//! ([Pottmann & Farin 1995], §5; [notes](crate::math) §4).
//!
//! [Pottmann & Farin 1995]: https://doi.org/10.1016/0167-8396(94)00031-M

use crate::error::Undefined;
use std::f64::consts::PI;

use glam::{DMat4, DVec4};

use super::RationalSurface;
use crate::{Error, Point, RationalBSpline, RationalCurve};

/// The scale-free developability defect of the rational ruled surface
/// X(t, u) = (1 − u)·A(t) + u·B(t) spanned by two rows (homogeneous curves
/// of points on a common domain):
///
/// ```text
/// δ(A, B) = max over samples t of  |det[A, A′, B, B′](t)| / (‖A‖·‖A′‖·‖B‖·‖B′‖)
/// ```
///
/// (a sample with a zero factor in the denominator counts as 0, since the
/// determinant vanishes with it). The ruled surface is developable exactly
/// when det[A, A′, B, B′] ≡ 0 ([notes](crate::math) §4: the tangent plane is the same
/// along each generator; in Cartesian terms det(`S_t`, `S_u`, `S_tu`) = 0,
/// i.e. K = 0). By Hadamard's inequality 0 ≤ δ ≤ 1, and δ is invariant
/// under scaling either row by a constant; δ is rounding-sized (≈ 1e-15)
/// for a developable and of order one for a skew ruled surface (≈ 0.5
/// for the hyperbolic paraboloid z = xy over [0, 1]²).
///
/// On each span the determinant is a polynomial of degree at most
/// 2(a + b) − 2 for rows of degrees a and b (4p − 2 for two rows of degree
/// p), so 2(a + b) − 1 distinct samples decide whether it vanishes
/// identically; the figure takes N = 2(a + b) + 2 Chebyshev nodes
///
/// ```text
/// t_k = t₀ + (t₁ − t₀)·(1 − cos(π(k + ½)/N))/2,   k = 0 … N − 1
/// ```
///
/// inside every non-empty span [t₀, t₁] of the union of both knot vectors
/// (interior nodes: the derivatives are one-sided at knots). Columns are
/// normalized before the determinant, so no coordinates overflow. Errors
/// ([`Error::DomainMismatch`]) unless both curves have exactly the same
/// domain.
///
/// ```
/// use developable::{KnotVector, Point, RationalBSpline, developability_defect};
/// use glam::DVec4;
/// let line = |a: DVec4, b: DVec4| RationalBSpline::<Point>::new(KnotVector::bezier(1).unwrap(), vec![a, b]).unwrap();
/// // z = xy: the rows y = 0 and y = 1 of a bilinear patch are skew lines.
/// let a = line(DVec4::new(0.0, 0.0, 0.0, 1.0), DVec4::new(1.0, 0.0, 0.0, 1.0));
/// let b = line(DVec4::new(0.0, 1.0, 0.0, 1.0), DVec4::new(1.0, 1.0, 1.0, 1.0));
/// assert!(developability_defect(&a, &b).unwrap() > 0.4);
/// // Two parallel lines span a plane: developable.
/// let c = line(DVec4::new(0.0, 1.0, 0.0, 1.0), DVec4::new(1.0, 1.0, 0.0, 1.0));
/// assert!(developability_defect(&a, &c).unwrap() < 1e-15);
/// ```
pub fn developability_defect(
    a: &RationalBSpline<Point>,
    b: &RationalBSpline<Point>,
) -> Result<f64, Error> {
    let (first, second) = (a.domain(), b.domain());
    if first != second {
        return Err(Error::DomainMismatch { first, second });
    }
    let (start, end) = first;
    let mut breaks = vec![start, end];
    breaks.extend(
        a.knots()
            .knots()
            .iter()
            .chain(b.knots().knots())
            .copied()
            .filter(|&k| k > start && k < end),
    );
    breaks.sort_by(f64::total_cmp);
    breaks.dedup();
    let samples = 2 * (a.degree() + b.degree()) + 2;
    let mut worst = 0.0_f64;
    for span in breaks.windows(2) {
        let (lo, hi) = (span[0], span[1]);
        for k in 0..samples {
            let x = 0.5 * (1.0 - (PI * (k as f64 + 0.5) / samples as f64).cos());
            let t = lo + (hi - lo) * x;
            worst = worst.max(defect_at(a, b, t)?);
        }
    }
    Ok(worst)
}

/// |det[Â, Â′, B̂, B̂′]| at t with unit columns (0 for a zero column).
fn defect_at(a: &RationalBSpline<Point>, b: &RationalBSpline<Point>, t: f64) -> Result<f64, Error> {
    let (mut da, mut db) = ([DVec4::ZERO; 2], [DVec4::ZERO; 2]);
    a.derivatives_into(t, &mut da)?;
    b.derivatives_into(t, &mut db)?;
    let mut columns = [DVec4::ZERO; 4];
    for (c, v) in columns.iter_mut().zip([da[0], da[1], db[0], db[1]]) {
        let m = v.abs().max_element();
        if m == 0.0 {
            return Ok(0.0);
        }
        if !m.is_finite() {
            return Err(Error::Degenerate {
                what: Undefined::FiniteDerivative,
                t,
                u: None,
            });
        }
        let v = v / m;
        *c = v / v.length();
    }
    Ok(
        DMat4::from_cols(columns[0], columns[1], columns[2], columns[3])
            .determinant()
            .abs(),
    )
}

impl RationalSurface {
    /// The developability defect of a ruled surface. For u-degree 1: the
    /// largest [`developability_defect`] of consecutive control columns
    /// j, j + 1 (each pair spans one ruled strip; for a (2m − 2, 1) Bézier
    /// developable the only pair is the paper's two rows, eq. 12, the
    /// sections with α and β). For degrees (1, p), p > 1 (generators along
    /// t): the same figure of [`RationalSurface::transposed`], i.e. of
    /// consecutive rows i, i + 1. A (1, 1) surface is checked along u.
    /// Errors ([`Error::NotRuled`] with the degrees) for a surface of
    /// degree 1 in neither parameter. See also
    /// [`RationalSurface::is_developable`].
    ///
    /// ```
    /// use developable::RationalSurface;
    /// use glam::DVec4;
    /// let w = std::f64::consts::FRAC_1_SQRT_2;
    /// let col = |x: f64, y: f64, c: f64| vec![DVec4::new(c * x, c * y, 0.0, c), DVec4::new(c * x, c * y, 3.0 * c, c)];
    /// let cylinder = RationalSurface::from_bezier_net(vec![col(2.0, 0.0, 1.0), col(2.0, 2.0, w), col(0.0, 2.0, 1.0)]).unwrap();
    /// assert!(cylinder.developability_defect().unwrap() < 1e-14);
    /// let p = |x: f64, y: f64| DVec4::new(x, y, x * y, 1.0);
    /// let saddle = RationalSurface::from_bezier_net(vec![vec![p(0., 0.), p(0., 1.)], vec![p(1., 0.), p(1., 1.)]]).unwrap();
    /// assert!(saddle.developability_defect().unwrap() > 0.4);
    /// // Ruled in t, degrees (1, 2): checked along t.
    /// assert!(cylinder.transposed().developability_defect().unwrap() < 1e-14);
    /// ```
    pub fn developability_defect(&self) -> Result<f64, Error> {
        let (p, q) = self.degrees();
        if q != 1 {
            if p == 1 {
                return self.transposed().developability_defect();
            }
            return Err(Error::NotRuled { degrees: (p, q) });
        }
        let mut worst = 0.0_f64;
        for j in 1..self.knots_u.control_count() {
            let defect = developability_defect(&self.column_curve(j - 1)?, &self.column_curve(j)?)?;
            worst = worst.max(defect);
        }
        Ok(worst)
    }
}

#[cfg(test)]
mod tests {
    use super::super::fixtures;
    use super::*;
    use crate::KnotVector;
    use crate::ToTensorProduct;

    #[test]
    fn developables_have_rounding_sized_defect() {
        // Exact rational data: the defect is a determinant of nearly
        // dependent unit columns, rounding only (≤ 1e-14).
        for s in [
            fixtures::cylinder(2.0, 3.0),
            fixtures::cone(1.0, 2.0),
            fixtures::cone_to_apex(),
        ] {
            let d = s.developability_defect().unwrap();
            assert!(d < 1e-14, "defect {d}");
        }
    }

    #[test]
    fn the_hyperbolic_paraboloid_is_clearly_not_developable() {
        // On [0, 1]²: det = −1, the figure 1/(2(1 + t²)) peaks near 1/2.
        let s = fixtures::saddle((0.0, 1.0), (0.0, 1.0));
        let d = s.developability_defect().unwrap();
        assert!(d > 0.49 && d <= 0.5, "defect {d}");
        // Multi-strip surfaces: one skew strip is enough.
        assert!(fixtures::strips().developability_defect().unwrap() > 0.1);
    }

    #[test]
    fn tangent_surface_of_the_twisted_cubic_is_developable() {
        // S = c + u·c′, c = (t, t², t³) ([notes](crate::math) §5): exact polynomial
        // rows, so rounding only. Moving one control point of the row
        // u = 1 by 0.1 makes it a skew ruled surface.
        let s = fixtures::tangent_surface();
        assert!(s.developability_defect().unwrap() < 1e-14);
        let mut rows = s.rows();
        rows[2][1].y += 0.1;
        let skew = RationalSurface::from_bezier_net(rows).unwrap();
        assert!(skew.developability_defect().unwrap() > 1e-3);
    }

    #[test]
    fn b_spline_rows_with_different_knots_and_degrees() {
        // A cubic B-spline row and its translate along z, the translate
        // written with one knot inserted and elevated to degree 4: the same
        // cylinder, so developable; the spans of both knot vectors are sampled.
        let knots = KnotVector::new(3, vec![0., 0., 0., 0., 0.4, 1., 1., 1., 1.]).unwrap();
        let c = vec![
            DVec4::new(0.0, 0.0, 0.0, 1.0),
            DVec4::new(1.0, 2.0, 0.5, 2.0),
            DVec4::new(2.0, -1.0, 1.0, 1.0),
            DVec4::new(3.0, 1.0, -0.5, 0.5),
            DVec4::new(4.0, 0.0, 0.0, 1.0),
        ];
        let shift = |v: &DVec4| *v + DVec4::new(0.0, 0.0, v.w, 0.0); // z += 1
        let a = RationalBSpline::<Point>::new(knots.clone(), c.clone()).unwrap();
        let b = RationalBSpline::<Point>::new(knots.clone(), c.iter().map(shift).collect())
            .unwrap()
            .insert_knot(0.7)
            .unwrap()
            .elevated()
            .unwrap();
        assert_eq!(b.degree(), 4);
        assert!(developability_defect(&a, &b).unwrap() < 1e-13);
        let mut moved: Vec<DVec4> = c.iter().map(shift).collect();
        moved[2].y += 0.5;
        let b = RationalBSpline::<Point>::new(knots, moved).unwrap();
        assert!(developability_defect(&a, &b).unwrap() > 1e-3);
    }

    #[test]
    fn converted_dual_curves_are_developable() {
        // [notes](crate::math) §4: the (2m − 2, 1) net of a dual curve between two
        // reference planes has det[A, A′, B, B′] ≡ 0 and K = 0 away from
        // the line of regression. Rounding of the conversion's wedges and
        // of the quotient rule only (observed: defect ≈ 5e-17, |K| ≈ 1e-31 on
        // a patch of size ≈ 1), so defect ≤ 1e-14 and |K| ≤ 1e-12.
        use crate::{DualBSpline, DualBezier, Plane};
        let planes = vec![
            DVec4::new(1.0, 0.0, 0.2, -1.0),
            DVec4::new(0.3, 1.0, 0.0, -1.0),
            DVec4::new(-1.0, 0.1, 0.4, -1.0),
            DVec4::new(-0.3, -1.0, 0.5, -1.2),
        ];
        let beta = Plane::from_equation(0.0, 0.0, 1.0, -0.5).unwrap();
        let bezier = DualBezier::new(planes.clone()).unwrap();
        let mut extended = planes;
        extended.push(DVec4::new(0.5, -0.8, 0.3, -1.0));
        let bspline =
            DualBSpline::new(KnotVector::clamped_uniform(3, 5).unwrap(), extended).unwrap();
        for s in [
            bezier.to_tensor_product(Plane::XY, beta).unwrap(),
            bspline.to_tensor_product(Plane::XY, beta).unwrap(),
        ] {
            let d = s.developability_defect().unwrap();
            assert!(d < 1e-14, "defect {d}");
            for (t, u) in [(0.2, 0.3), (0.55, 0.7), (0.9, 0.5)] {
                let k = s.gaussian_curvature(t, u).unwrap();
                assert!(k.abs() < 1e-12, "K = {k} at ({t}, {u})");
            }
        }
        // A generic ruled surface with the same rows is not: perturb one row point.
        let s = bezier.to_tensor_product(Plane::XY, beta).unwrap();
        let mut rows = s.rows();
        let w = rows[2][1].w;
        rows[2][1].y += 0.05 * w;
        let skew = RationalSurface::from_bezier_net(rows).unwrap();
        assert!(skew.developability_defect().unwrap() > 1e-4);
    }

    #[test]
    fn the_figure_is_scale_free_and_domains_must_match() {
        let s = fixtures::saddle((0.0, 1.0), (0.0, 1.0));
        let (a, b) = (s.column_curve(0).unwrap(), s.column_curve(1).unwrap());
        let scale = |c: &RationalBSpline<Point>, f: f64| {
            RationalBSpline::<Point>::new(
                c.knots().clone(),
                c.control_vectors().iter().map(|v| f * *v).collect(),
            )
            .unwrap()
        };
        let d = developability_defect(&a, &b).unwrap();
        let d2 = developability_defect(&scale(&a, 1e200), &scale(&b, -1e-200)).unwrap();
        assert!((d - d2).abs() < 1e-15);
        let c = b.reparameterized(0.0, 2.0).unwrap();
        assert_eq!(
            developability_defect(&a, &c).unwrap_err(),
            Error::DomainMismatch {
                first: (0.0, 1.0),
                second: (0.0, 2.0)
            }
        );
        assert!(matches!(
            fixtures::sphere_octant(1.0).developability_defect(),
            Err(Error::NotRuled { degrees: (2, 2) })
        ));
    }
}
