//! Swapping the two parameters of a surface, and the developability test
//! of a ruled surface whose generators run along either parameter
//! ([Pottmann & Farin 1995], §5; [notes](crate::math) §4).
//!
//! [Pottmann & Farin 1995]: https://doi.org/10.1016/0167-8396(94)00031-M

use glam::DVec4;

use super::RationalSurface;
use crate::Error;

impl RationalSurface {
    /// The same surface with its parameters swapped,
    ///
    /// ```text
    /// S′(u, t) = S(t, u):   knots_t′ = knots_u,  knots_u′ = knots_t,  P′ⱼᵢ = Pᵢⱼ
    /// ```
    ///
    /// of degrees (q, p): `rows()` of the result is the transpose of
    /// `rows()` of `self`, and `transposed().transposed()` is `self`. Files
    /// store a ruled surface with its generators along either parameter;
    /// the crate's developables are (2m − 2, 1) with generators along u, and
    /// this brings a (1, p) surface into that form. The point set is the
    /// same (up to the rounding of evaluating in the other order), the
    /// partials swap (S′ᵤ = `S_t`), so the normal
    /// [`RationalSurface::normal`] changes sign.
    ///
    /// ```
    /// use developable::RationalSurface;
    /// use glam::DVec4;
    /// let w = std::f64::consts::FRAC_1_SQRT_2;
    /// let col = |x: f64, y: f64, c: f64| vec![DVec4::new(c * x, c * y, 0.0, c), DVec4::new(c * x, c * y, 3.0 * c, c)];
    /// let s = RationalSurface::from_bezier_net(vec![col(2.0, 0.0, 1.0), col(2.0, 2.0, w), col(0.0, 2.0, 1.0)]).unwrap();
    /// let r = s.transposed();
    /// assert_eq!(r.degrees(), (1, 2));
    /// assert_eq!(r.control_point(1, 2), s.control_point(2, 1));
    /// // The same quarter cylinder: S′(u, t) = S(t, u), the normal reversed.
    /// assert!((r.point(0.7, 0.3).unwrap() - s.point(0.3, 0.7).unwrap()).length() < 1e-15);
    /// assert!((r.normal(0.7, 0.3).unwrap() + s.normal(0.3, 0.7).unwrap()).length() < 1e-15);
    /// assert_eq!(r.transposed(), s);
    /// ```
    #[must_use]
    pub fn transposed(&self) -> RationalSurface {
        let (nt, nu) = self.control_counts();
        // Column i of the result is row i of self: net′[i·(l + 1) + j] = P_ij.
        let mut net = Vec::with_capacity(self.net.len());
        for i in 0..nt {
            net.extend((0..nu).map(|j| self.net[j * nt + i]));
        }
        RationalSurface {
            knots_t: self.knots_u.clone(),
            knots_u: self.knots_t.clone(),
            net,
        }
    }

    /// Whether this ruled surface is developable within `tol`: the
    /// developability defect of the surface moved to unit size about the
    /// origin,
    ///
    /// ```text
    /// δ̃ ≤ tol,   δ̃ = δ(M·Pᵢⱼ),   δ = max over strips and samples |det[Â, Â′, B̂, B̂′]|
    /// M(x, w) = ((x − c·w)/r, w)
    /// ```
    ///
    /// ([notes](crate::math) §4), with δ as in
    /// [`RationalSurface::developability_defect`] and M the similarity
    /// that maps the bounding box of the finite Cartesian control points
    /// (centre c, half-diagonal r) into the unit ball. M is affine, so it
    /// keeps developability exactly (det[A, A′, B, B′] only gains the
    /// constant factor r⁻³); it is applied because δ of the raw net,
    /// although invariant under scaling a row's homogeneous vectors, depends
    /// on the model's placement and unit: the same twist gives a δ about a
    /// thousand times smaller for a model in millimetres than in metres,
    /// and one far from the origin has A ≈ B. For a model of size about one
    /// centred at the origin δ̃ ≈ δ.
    ///
    /// δ̃ is dimensionless, 0 ≤ δ̃ ≤ 1 (Hadamard), zero exactly when the
    /// tangent plane is constant along every generator, and roughly the
    /// relative size of the twist: moving one control point off a
    /// developable by ε times the size of the net gives δ̃ of order ε
    /// (0.1ε … ε on the unit tests' cylinder).
    ///
    /// Recommended: `tol` = 1e-9. Exact constructions — conversions
    /// (`to_tensor_product` of a [`DualBezier`](crate::DualBezier) or
    /// [`DualBSpline`](crate::DualBSpline)), analytic cylinders and cones —
    /// sit at the rounding floor δ̃ ≈ 1e-16 … 1e-14; skew ruled surfaces at
    /// δ̃ of order 0.1 … 0.5 (the hyperbolic paraboloid z = xy over [0, 1]²:
    /// about 0.5). Data whose coordinates were rounded to k significant
    /// digits needs about `tol` = 10¹⁻ᵏ.
    ///
    /// Errors ([`Error::InvalidArgument`]) for a `tol` that is NaN,
    /// negative or infinite, and as
    /// [`RationalSurface::developability_defect`] ([`Error::NotRuled`] for
    /// a surface of degree 1 in neither parameter).
    ///
    /// ```
    /// use developable::{Error, RationalSurface};
    /// use glam::DVec4;
    /// let w = std::f64::consts::FRAC_1_SQRT_2;
    /// let col = |x: f64, y: f64, c: f64| vec![DVec4::new(c * x, c * y, 0.0, c), DVec4::new(c * x, c * y, 3.0 * c, c)];
    /// let cylinder = RationalSurface::from_bezier_net(vec![col(2.0, 0.0, 1.0), col(2.0, 2.0, w), col(0.0, 2.0, 1.0)]).unwrap();
    /// assert!(cylinder.is_developable(1e-9).unwrap());
    /// assert!(cylinder.transposed().is_developable(1e-9).unwrap()); // ruled in t: the same answer
    /// // Twist one generator: the top corner (0, 2, 3) moved by 1e-4 in x.
    /// let mut rows = cylinder.rows();
    /// rows[2][1].x += 1e-4;
    /// let twisted = RationalSurface::from_bezier_net(rows).unwrap();
    /// assert!(!twisted.is_developable(1e-9).unwrap());
    /// // The same twisted patch in millimetres: the same answer.
    /// let mm = twisted.rows().into_iter()
    ///     .map(|row| row.into_iter().map(|v| (v.truncate() * 1e3).extend(v.w)).collect()).collect();
    /// assert!(!RationalSurface::from_bezier_net(mm).unwrap().is_developable(1e-9).unwrap());
    /// assert!(matches!(cylinder.is_developable(f64::NAN), Err(Error::InvalidArgument { .. })));
    /// ```
    pub fn is_developable(&self, tol: f64) -> Result<bool, Error> {
        if !(tol >= 0.0 && tol.is_finite()) {
            return Err(Error::InvalidArgument {
                what: crate::Argument::Tolerance,
                value: tol,
            });
        }
        Ok(self.unit_size_defect()? <= tol)
    }

    /// δ̃ of [`RationalSurface::is_developable`]: the defect of the net
    /// moved to unit size about the origin; the defect of the net itself
    /// when it has no finite control point, or when the moved net would
    /// not be finite (coordinates beyond about 1e300 only).
    pub(crate) fn unit_size_defect(&self) -> Result<f64, Error> {
        let Some((lo, hi)) = self.cartesian_bounds() else {
            return self.developability_defect();
        };
        let centre = 0.5 * lo + 0.5 * hi;
        let half = 0.5 * hi - 0.5 * lo;
        let m = half.abs().max_element();
        let scale = if m > 0.0 {
            1.0 / (m * (half / m).length())
        } else {
            1.0
        };
        let moved: Vec<DVec4> = self
            .net
            .iter()
            .map(|v| ((v.truncate() - centre * v.w) * scale).extend(v.w))
            .collect();
        if !scale.is_finite() || moved.iter().any(|v| !v.is_finite() || *v == DVec4::ZERO) {
            return self.developability_defect();
        }
        RationalSurface {
            knots_t: self.knots_t.clone(),
            knots_u: self.knots_u.clone(),
            net: moved,
        }
        .developability_defect()
    }
}

#[cfg(test)]
mod tests {
    use super::super::fixtures;
    use super::*;

    #[test]
    fn transposing_swaps_parameters_and_round_trips() {
        for s in [
            fixtures::general(),
            fixtures::sphere_octant(1.5),
            fixtures::strips(),
        ] {
            let r = s.transposed();
            let (p, q) = s.degrees();
            assert_eq!(r.degrees(), (q, p));
            let (nt, nu) = s.control_counts();
            assert_eq!(r.control_counts(), (nu, nt));
            assert_eq!((r.knots_t(), r.knots_u()), (s.knots_u(), s.knots_t()));
            let rows = s.rows();
            for (j, row) in r.rows().iter().enumerate() {
                for (i, v) in row.iter().enumerate() {
                    assert_eq!(*v, rows[i][j]);
                }
            }
            assert_eq!(r.transposed(), s);
            // The storage invariant of the result: column i is row i of s.
            for (i, row) in rows.iter().enumerate() {
                assert_eq!(r.column(i).unwrap(), &row[..]);
            }
            // Evaluating in the other order: rounding only (1e-14 relative).
            let (t0, t1) = s.domain_t();
            let (u0, u1) = s.domain_u();
            for (a, b) in [(0.0, 0.0), (0.2, 0.7), (0.55, 0.3), (1.0, 1.0)] {
                let (t, u) = (t0 + a * (t1 - t0), u0 + b * (u1 - u0));
                let (x, y) = (
                    s.eval_homogeneous(t, u).unwrap(),
                    r.eval_homogeneous(u, t).unwrap(),
                );
                assert!((x - y).length() <= 1e-14 * x.length(), "({t}, {u})");
            }
        }
    }

    #[test]
    fn partials_swap_and_the_normal_flips() {
        let s = fixtures::general();
        let r = s.transposed();
        for (t, u) in [(0.15, 0.2), (0.5, 0.65), (0.85, 0.9)] {
            let (d, e) = (
                s.cartesian_partials(t, u).unwrap(),
                r.cartesian_partials(u, t).unwrap(),
            );
            let close =
                |a: glam::DVec3, b: glam::DVec3| (a - b).length() <= 1e-13 * b.length().max(1.0);
            assert!(close(e.s_t, d.s_u) && close(e.s_u, d.s_t));
            assert!(close(e.s_tt, d.s_uu) && close(e.s_uu, d.s_tt) && close(e.s_tu, d.s_tu));
            let (n, m) = (s.normal(t, u).unwrap(), r.normal(u, t).unwrap());
            assert!((n + m).length() < 1e-13);
            let (k, kr) = (
                s.gaussian_curvature(t, u).unwrap(),
                r.gaussian_curvature(u, t).unwrap(),
            );
            assert!((k - kr).abs() <= 1e-12 * k.abs().max(1.0));
        }
    }

    #[test]
    fn the_defect_of_a_surface_ruled_in_t() {
        // The same developables written (1, p): the same figure, bit for
        // bit (the transpose of the transpose is exactly the (p, 1) net).
        for s in [
            fixtures::cylinder(2.0, 3.0),
            fixtures::cone(1.0, 2.0),
            fixtures::tangent_surface(),
        ] {
            let r = s.transposed();
            let (d, dr) = (
                s.developability_defect().unwrap(),
                r.developability_defect().unwrap(),
            );
            assert_eq!(d.to_bits(), dr.to_bits(), "{:?}", s.degrees());
        }
        let (p, q) = fixtures::tangent_surface().transposed().degrees();
        assert_eq!((p, q), (1, 3));
        // Degree 1 both ways: the u-rulings of each are checked, i.e. the
        // other family after transposing; a skew strip is found either way.
        let strips = fixtures::strips();
        assert!(strips.developability_defect().unwrap() > 0.1);
        assert!(strips.transposed().developability_defect().unwrap() > 0.1);
        // Both rulings of z = xy are skew, both of a plane developable.
        let saddle = fixtures::saddle((0.0, 1.0), (0.0, 1.0));
        assert!(!saddle.is_developable(1e-9).unwrap());
        assert!(!saddle.transposed().is_developable(1e-9).unwrap());
        let p = |x: f64, y: f64| DVec4::new(x, y, 0.5 * x - y, 1.0);
        let plane = RationalSurface::from_bezier_net(vec![
            vec![p(0.0, 0.0), p(0.3, 1.0)],
            vec![p(1.0, 0.2), p(1.5, 2.0)],
        ])
        .unwrap();
        assert!(plane.developability_defect().unwrap() < 1e-15);
        assert!(plane.transposed().developability_defect().unwrap() < 1e-15);
    }

    #[test]
    fn surfaces_ruled_in_neither_parameter_are_an_error() {
        let sphere = fixtures::sphere_octant(1.0);
        let expected = Error::NotRuled { degrees: (2, 2) };
        assert_eq!(sphere.developability_defect(), Err(expected.clone()));
        assert_eq!(
            sphere.transposed().developability_defect(),
            Err(expected.clone())
        );
        assert_eq!(sphere.is_developable(1e-9), Err(expected));
        // (3, 2): the smaller degree is reported.
        assert!(matches!(
            fixtures::general().developability_defect(),
            Err(Error::NotRuled { .. })
        ));
    }

    #[test]
    fn tolerances_are_validated() {
        let s = fixtures::cylinder(1.0, 1.0);
        for tol in [
            f64::NAN,
            -1e-9,
            f64::NEG_INFINITY,
            f64::INFINITY,
            -0.0 - 1e-300,
        ] {
            assert!(matches!(
                s.is_developable(tol),
                Err(Error::InvalidArgument { .. })
            ));
        }
        // 0 is allowed (exactly flat rows give δ = 0) and so is 1 (δ ≤ 1).
        let p = |x: f64, y: f64| DVec4::new(x, y, 0.0, 1.0);
        let flat = RationalSurface::from_bezier_net(vec![
            vec![p(0.0, 0.0), p(0.0, 1.0)],
            vec![p(1.0, 0.0), p(1.0, 1.0)],
        ])
        .unwrap();
        assert_eq!(flat.developability_defect(), Ok(0.0));
        assert!(flat.is_developable(0.0).unwrap());
        assert!(
            fixtures::saddle((0.0, 1.0), (0.0, 1.0))
                .is_developable(1.0)
                .unwrap()
        );
        assert!(flat.is_developable(-0.0).unwrap());
    }

    #[test]
    fn the_unit_size_figure_is_linear_in_the_twist_and_free_of_units() {
        // Moving one control point of the quarter cylinder (box half-diagonal
        // r = √17/2) by ε·r gives δ̃ ≈ 0.44ε for every ε from 1e-12 to 1e-4
        // (observed), while the raw δ changes with the unit and placement of
        // the model: δ ∝ k³ for a model scaled by k ≪ 1, ∝ 1/k for k ≫ 1.
        let s = fixtures::cylinder(2.0, 3.0);
        let r = 17f64.sqrt() / 2.0;
        let perturbed = |eps: f64| {
            let mut rows = s.rows();
            let w = rows[1][1].w;
            rows[1][1].x += eps * r * w;
            RationalSurface::from_bezier_net(rows).unwrap()
        };
        for eps in [1e-12, 1e-9, 1e-6, 1e-4] {
            let d = perturbed(eps).unit_size_defect().unwrap();
            assert!(d > 0.3 * eps && d < 0.6 * eps, "ε = {eps}: δ̃ = {d}");
            assert_eq!(perturbed(eps).is_developable(10.0 * eps), Ok(true));
            assert_eq!(perturbed(eps).is_developable(0.1 * eps), Ok(false));
        }
        let moved = |s: &RationalSurface, f: &dyn Fn(DVec4) -> DVec4| {
            RationalSurface::from_bezier_net(
                s.rows()
                    .into_iter()
                    .map(|row| row.into_iter().map(f).collect())
                    .collect(),
            )
            .unwrap()
        };
        let base = perturbed(1e-5);
        let d = base.unit_size_defect().unwrap();
        let raw = base.developability_defect().unwrap();
        // Scaling by a power of two is exact: the same δ̃ up to rounding.
        for k in [2f64.powi(-30), 2f64.powi(-10), 2f64.powi(10), 2f64.powi(30)] {
            let scaled = moved(&base, &|v| (v.truncate() * k).extend(v.w));
            let ds = scaled.unit_size_defect().unwrap();
            assert!((ds - d).abs() < 1e-9 * d, "scale {k}: {ds} vs {d}");
            assert!(scaled.developability_defect().unwrap() < 1e-2 * raw);
        }
        // Translation costs digits of the coordinates: 1e-6 relative at 1e3.
        for k in [1.0, 1e3] {
            let far = moved(&base, &|v| {
                v + DVec4::new(k * v.w, 0.5 * k * v.w, -0.3 * k * v.w, 0.0)
            });
            let df = far.unit_size_defect().unwrap();
            assert!((df - d).abs() < 1e-6 * d, "translation {k}: {df} vs {d}");
        }
        // Exact developables stay at the rounding floor, skew surfaces of order one.
        for s in [
            fixtures::cylinder(2.0, 3.0),
            fixtures::cone(1.0, 2.0),
            fixtures::cone_to_apex(),
            fixtures::tangent_surface(),
        ] {
            assert!(s.unit_size_defect().unwrap() < 1e-15);
            assert_eq!(s.is_developable(1e-9), Ok(true));
        }
        assert!(
            fixtures::saddle((0.0, 1.0), (0.0, 1.0))
                .unit_size_defect()
                .unwrap()
                > 0.5
        );
        assert!(fixtures::strips().unit_size_defect().unwrap() > 0.4);
    }

    #[test]
    fn nets_at_infinity_and_collapsed_nets() {
        // Every control point at infinity: the raw defect (no box).
        let s = RationalSurface::from_bezier_net(vec![
            vec![DVec4::X, DVec4::Y],
            vec![DVec4::new(1.0, 1.0, 0.0, 0.0), DVec4::Z],
        ])
        .unwrap();
        assert_eq!(s.unit_size_defect(), s.developability_defect());
        // One finite point (a box of size 0): translated only.
        let p = DVec4::new(1.0, 2.0, 3.0, 1.0);
        let s = RationalSurface::from_bezier_net(vec![vec![p, p], vec![p, p]]).unwrap();
        assert_eq!(s.unit_size_defect(), Ok(0.0));
        assert_eq!(s.is_developable(0.0), Ok(true));
    }
}
