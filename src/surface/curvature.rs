//! Unit normal, fundamental forms, Gaussian and mean curvature of a
//! rational surface (classical differential geometry; [notes](crate::math) §4:
//! a developable has K = 0 away from its line of regression).

use crate::error::Undefined;
use glam::DVec3;

use super::{CartesianPartials, RationalSurface};
use crate::Error;
use crate::projective::DEPENDENCE_TOLERANCE;

/// The unit normal `(S_t × S_u)/‖S_t × S_u‖`, `None` where the tangent
/// vectors are dependent: `‖S_t × S_u‖ ≤ τ·‖S_t‖·‖S_u‖` (the sine of their
/// angle below τ = [`DEPENDENCE_TOLERANCE`], scale-free; this includes
/// `S_t = 0` or `S_u = 0`). Computed on the unit tangents, so that neither
/// huge nor tiny coordinates overflow or underflow.
fn unit_normal(s_t: DVec3, s_u: DVec3) -> Option<DVec3> {
    let c = unit(s_t)?.cross(unit(s_u)?);
    let len = c.length();
    if !(len > DEPENDENCE_TOLERANCE) {
        return None;
    }
    Some(c / len)
}

/// v/‖v‖ without overflow (divided by its largest component first); `None`
/// for a zero or non-finite v.
fn unit(v: DVec3) -> Option<DVec3> {
    let m = v.abs().max_element();
    if !(m > 0.0 && m.is_finite()) {
        return None;
    }
    let v = v / m;
    Some(v / v.length())
}

/// The unit normal from first partials, or the zero vector where it is
/// undefined (for meshes).
pub(super) fn normal_or_zero(s_t: DVec3, s_u: DVec3) -> DVec3 {
    unit_normal(s_t, s_u).unwrap_or(DVec3::ZERO)
}

impl CartesianPartials {
    /// The unit normal
    ///
    /// ```text
    /// n = (S_t × S_u) / ‖S_t × S_u‖
    /// ```
    ///
    /// `None` at a singular point: `‖S_t × S_u‖ ≤ τ·‖S_t‖·‖S_u‖`,
    /// τ = [`DEPENDENCE_TOLERANCE`] (scale-free).
    ///
    /// ```
    /// use developable::CartesianPartials;
    /// use glam::DVec3;
    /// let d = CartesianPartials { point: DVec3::ZERO, s_t: 2.0 * DVec3::X, s_u: DVec3::new(5.0, 3.0, 0.0),
    ///     s_tt: DVec3::ZERO, s_tu: DVec3::ZERO, s_uu: DVec3::ZERO };
    /// assert_eq!(d.normal(), Some(DVec3::Z)); // perpendicular to both tangents
    /// assert_eq!(CartesianPartials { s_u: -7.0 * DVec3::X, ..d }.normal(), None);
    /// ```
    #[must_use]
    pub fn normal(&self) -> Option<DVec3> {
        unit_normal(self.s_t, self.s_u)
    }

    /// The coefficients (E, F, G) of the first fundamental form,
    ///
    /// ```text
    /// E = S_t·S_t,   F = S_t·S_u,   G = S_u·S_u
    /// ```
    ///
    /// ```
    /// use developable::CartesianPartials;
    /// use glam::DVec3;
    /// let d = CartesianPartials { point: DVec3::ZERO, s_t: DVec3::new(1.0, 0.0, 1.0), s_u: DVec3::Y,
    ///     s_tt: DVec3::ZERO, s_tu: DVec3::ZERO, s_uu: DVec3::ZERO };
    /// assert_eq!(d.first_fundamental_form(), (2.0, 0.0, 1.0)); // orthogonal parameter lines
    /// ```
    #[must_use]
    pub fn first_fundamental_form(&self) -> (f64, f64, f64) {
        (
            self.s_t.dot(self.s_t),
            self.s_t.dot(self.s_u),
            self.s_u.dot(self.s_u),
        )
    }

    /// The coefficients (L, M, N) of the second fundamental form with
    /// respect to the unit normal n of [`CartesianPartials::normal`],
    ///
    /// ```text
    /// L = S_tt·n,   M = S_tu·n,   N = S_uu·n
    /// ```
    ///
    /// `None` at a singular point.
    ///
    /// ```
    /// use developable::CartesianPartials;
    /// use glam::DVec3;
    /// // z = xy at the origin: S_t = x, S_u = y, S_tu = z.
    /// let d = CartesianPartials { point: DVec3::ZERO, s_t: DVec3::X, s_u: DVec3::Y,
    ///     s_tt: DVec3::ZERO, s_tu: DVec3::Z, s_uu: DVec3::ZERO };
    /// assert_eq!(d.second_fundamental_form(), Some((0.0, 1.0, 0.0)));
    /// ```
    #[must_use]
    pub fn second_fundamental_form(&self) -> Option<(f64, f64, f64)> {
        let n = self.normal()?;
        Some((self.s_tt.dot(n), self.s_tu.dot(n), self.s_uu.dot(n)))
    }

    /// The Gaussian curvature
    ///
    /// ```text
    /// K = (LN − M²) / (EG − F²),   EG − F² = ‖S_t × S_u‖²  (Lagrange's identity)
    /// ```
    ///
    /// (the denominator computed as the right-hand side, free of
    /// cancellation). K = 0 on a developable away from its line of
    /// regression ([notes](crate::math) §4). `None` at a singular point or when the
    /// result is not finite.
    ///
    /// ```
    /// use developable::CartesianPartials;
    /// use glam::DVec3;
    /// // The paraboloid z = (x² + y²)/2 at its vertex: K = 1.
    /// let d = CartesianPartials { point: DVec3::ZERO, s_t: DVec3::X, s_u: DVec3::Y,
    ///     s_tt: DVec3::Z, s_tu: DVec3::ZERO, s_uu: DVec3::Z };
    /// assert_eq!(d.gaussian_curvature(), Some(1.0));
    /// ```
    #[must_use]
    pub fn gaussian_curvature(&self) -> Option<f64> {
        let d = self.rescaled()?;
        let (l, m, n) = d.second_fundamental_form()?;
        let k = (l * n - m * m) / d.s_t.cross(d.s_u).length_squared();
        k.is_finite().then_some(k)
    }

    /// The mean curvature with respect to the normal n = `S_t × S_u`/‖…‖,
    ///
    /// ```text
    /// H = (EN − 2FM + GL) / (2(EG − F²)),   EG − F² = ‖S_t × S_u‖²
    /// ```
    ///
    /// so that H·n is the mean curvature vector (it points to the concave
    /// side: H = −1/(2R) on a cylinder of radius R with outward n). `None` at
    /// a singular point or when the result is not finite.
    ///
    /// ```
    /// use developable::CartesianPartials;
    /// use glam::DVec3;
    /// // The paraboloid z = (x² + y²)/2 at its vertex, upward normal: H = 1.
    /// let d = CartesianPartials { point: DVec3::ZERO, s_t: DVec3::X, s_u: DVec3::Y,
    ///     s_tt: DVec3::Z, s_tu: DVec3::ZERO, s_uu: DVec3::Z };
    /// assert_eq!(d.mean_curvature(), Some(1.0));
    /// ```
    #[must_use]
    pub fn mean_curvature(&self) -> Option<f64> {
        let d = self.rescaled()?;
        let (l, m, n) = d.second_fundamental_form()?;
        let (e, f, g) = d.first_fundamental_form();
        let h = (e * n - 2.0 * f * m + g * l) / (2.0 * d.s_t.cross(d.s_u).length_squared());
        h.is_finite().then_some(h)
    }

    /// The partials of the same surface in the parameters (s·t, s·u), s the
    /// largest component of `S_t`, `S_u`: first partials divided by s, second
    /// ones by s². K and H are invariant under this change of parameter;
    /// it keeps the fourth powers in their formulas in range for huge or
    /// tiny coordinates.
    fn rescaled(&self) -> Option<CartesianPartials> {
        let s = self
            .s_t
            .abs()
            .max_element()
            .max(self.s_u.abs().max_element());
        if !(s > 0.0 && s.is_finite()) {
            return None;
        }
        let d = CartesianPartials {
            point: self.point,
            s_t: self.s_t / s,
            s_u: self.s_u / s,
            s_tt: self.s_tt / s / s,
            s_tu: self.s_tu / s / s,
            s_uu: self.s_uu / s / s,
        };
        Some(d)
    }
}

/// The error for a singular point of the surface.
fn singular(t: f64, u: f64) -> Error {
    Error::Degenerate {
        what: Undefined::TangentPlane,
        t,
        u: Some(u),
    }
}

impl RationalSurface {
    /// The unit normal `(S_t × S_u)/‖S_t × S_u‖` at (t, u) (see
    /// [`CartesianPartials::normal`]). Errors outside the domain, at
    /// infinity, and at a singular point (`‖S_t × S_u‖ ≤ τ·‖S_t‖·‖S_u‖`,
    /// τ = [`DEPENDENCE_TOLERANCE`]; [`Error::Degenerate`]).
    ///
    /// ```
    /// use developable::{Error, RationalSurface};
    /// use glam::DVec4;
    /// let w = std::f64::consts::FRAC_1_SQRT_2;
    /// let col = |x: f64, y: f64, c: f64| vec![DVec4::new(c * x, c * y, 0.0, c), DVec4::new(c * x, c * y, 3.0 * c, c)];
    /// let s = RationalSurface::from_bezier_net(vec![col(2.0, 0.0, 1.0), col(2.0, 2.0, w), col(0.0, 2.0, 1.0)]).unwrap();
    /// let (p, n) = (s.point(0.3, 0.6).unwrap(), s.normal(0.3, 0.6).unwrap());
    /// // The cylinder's normal is radial (outward here) and perpendicular to S_t.
    /// assert!((n - p.with_z(0.0) / 2.0).length() < 1e-14);
    /// assert!(n.dot(s.cartesian_partials(0.3, 0.6).unwrap().s_t).abs() < 1e-14);
    /// // A cone patch has a singular apex.
    /// let apex = RationalSurface::from_bezier_net(vec![vec![DVec4::W, DVec4::new(1.0, 0.0, 1.0, 1.0)],
    ///     vec![DVec4::W, DVec4::new(0.0, 1.0, 1.0, 1.0)]]).unwrap();
    /// assert!(matches!(apex.normal(0.5, 0.0), Err(Error::Degenerate { .. })));
    /// ```
    pub fn normal(&self, t: f64, u: f64) -> Result<DVec3, Error> {
        let (_, s_t, s_u) = self.first_partials(t, u)?;
        unit_normal(s_t, s_u).ok_or_else(|| singular(t, u))
    }

    /// The Gaussian curvature K = (LN − M²)/(EG − F²) at (t, u) (see
    /// [`CartesianPartials::gaussian_curvature`]); 0 on developables.
    /// Errors outside the domain, at infinity and at a singular point.
    ///
    /// ```
    /// use developable::RationalSurface;
    /// use glam::DVec4;
    /// let w = std::f64::consts::FRAC_1_SQRT_2;
    /// let col = |x: f64, y: f64, c: f64| vec![DVec4::new(c * x, c * y, 0.0, c), DVec4::new(c * x, c * y, 3.0 * c, c)];
    /// let s = RationalSurface::from_bezier_net(vec![col(2.0, 0.0, 1.0), col(2.0, 2.0, w), col(0.0, 2.0, 1.0)]).unwrap();
    /// assert!(s.gaussian_curvature(0.3, 0.6).unwrap().abs() < 1e-13); // a cylinder is developable
    /// let p = |x: f64, y: f64| DVec4::new(x, y, x * y, 1.0);
    /// let saddle = RationalSurface::from_bezier_net(vec![vec![p(0., 0.), p(0., 1.)], vec![p(1., 0.), p(1., 1.)]]).unwrap();
    /// assert!((saddle.gaussian_curvature(0.0, 0.0).unwrap() + 1.0).abs() < 1e-15); // z = xy: K = −1/(1 + x² + y²)²
    /// ```
    pub fn gaussian_curvature(&self, t: f64, u: f64) -> Result<f64, Error> {
        self.cartesian_partials(t, u)?
            .gaussian_curvature()
            .ok_or_else(|| singular(t, u))
    }

    /// The mean curvature H = (EN − 2FM + GL)/(2(EG − F²)) at (t, u) with
    /// respect to the normal of [`RationalSurface::normal`] (see
    /// [`CartesianPartials::mean_curvature`]). Errors outside the domain, at
    /// infinity and at a singular point.
    ///
    /// ```
    /// use developable::RationalSurface;
    /// use glam::DVec4;
    /// let w = std::f64::consts::FRAC_1_SQRT_2;
    /// let col = |x: f64, y: f64, c: f64| vec![DVec4::new(c * x, c * y, 0.0, c), DVec4::new(c * x, c * y, 3.0 * c, c)];
    /// let s = RationalSurface::from_bezier_net(vec![col(2.0, 0.0, 1.0), col(2.0, 2.0, w), col(0.0, 2.0, 1.0)]).unwrap();
    /// // Radius 2, outward normal: H = −1/(2R) = −1/4.
    /// assert!((s.mean_curvature(0.3, 0.6).unwrap() + 0.25).abs() < 1e-13);
    /// ```
    pub fn mean_curvature(&self, t: f64, u: f64) -> Result<f64, Error> {
        self.cartesian_partials(t, u)?
            .mean_curvature()
            .ok_or_else(|| singular(t, u))
    }
}

#[cfg(test)]
mod tests {
    use super::super::fixtures;
    use super::*;

    /// Parameters spread over the domain, including its corners.
    fn grid() -> impl Iterator<Item = (f64, f64)> {
        (0..=8).flat_map(|i| (0..=8).map(move |j| (i as f64 / 8.0, j as f64 / 8.0)))
    }

    #[test]
    fn cylinder_k_zero_h_half_inverse_radius() {
        // Exact rational circle × line: only rounding (a few ulps through
        // the quotient rule), so 1e-12 relative to 1/R.
        for r in [0.5, 2.0, 7.0] {
            let s = fixtures::cylinder(r, 3.0);
            for (t, u) in grid() {
                let d = s.cartesian_partials(t, u).unwrap();
                let p = d.point;
                assert!((p.truncate().length() - r).abs() < 1e-13 * r);
                let n = s.normal(t, u).unwrap();
                assert!(
                    (n - p.with_z(0.0) / r).length() < 1e-13,
                    "outward radial normal"
                );
                assert!(n.dot(d.s_t).abs() < 1e-13 * d.s_t.length());
                assert!(n.dot(d.s_u).abs() < 1e-13 * d.s_u.length());
                let k = s.gaussian_curvature(t, u).unwrap();
                assert!(k.abs() < 1e-12 / (r * r), "K = {k}");
                let h = s.mean_curvature(t, u).unwrap();
                assert!((h + 0.5 / r).abs() < 1e-12 / r, "H = {h}, R = {r}");
            }
        }
    }

    #[test]
    fn saddle_k_and_h_closed_forms() {
        // z = xy: K = −1/(1 + x² + y²)², H = −xy/(1 + x² + y²)^{3/2} for the
        // upward normal (S_t × S_u ∝ (−y, −x, 1) since Δx·Δy > 0).
        let s = fixtures::saddle((-1.0, 2.0), (0.5, 1.5));
        for (t, u) in grid() {
            let p = s.point(t, u).unwrap();
            let (x, y) = (p.x, p.y);
            assert!((p.z - x * y).abs() < 1e-14);
            let q = 1.0 + x * x + y * y;
            let k = s.gaussian_curvature(t, u).unwrap();
            assert!((k + 1.0 / (q * q)).abs() < 1e-13, "K at ({x}, {y})");
            let h = s.mean_curvature(t, u).unwrap();
            assert!((h + x * y / q.powf(1.5)).abs() < 1e-13, "H at ({x}, {y})");
            let n = s.normal(t, u).unwrap();
            assert!((n - DVec3::new(-y, -x, 1.0) / q.sqrt()).length() < 1e-14);
        }
    }

    #[test]
    fn sphere_k_inverse_square_h_inverse_radius_and_pole() {
        // The octant of the sphere of radius R as an exact (2, 2) surface of
        // revolution. The normal S_t × S_u points inward here, so
        // H = +1/R and H·n = −S/R² (the mean curvature vector points to the centre).
        let r = 1.5;
        let s = fixtures::sphere_octant(r);
        for (t, u) in grid().filter(|&(t, _)| t < 1.0) {
            let p = s.point(t, u).unwrap();
            assert!((p.length() - r).abs() < 1e-14);
            let k = s.gaussian_curvature(t, u).unwrap();
            assert!((k - 1.0 / (r * r)).abs() < 1e-12, "K = {k} at ({t}, {u})");
            let h = s.mean_curvature(t, u).unwrap();
            let n = s.normal(t, u).unwrap();
            assert!((h * n + p / (r * r)).length() < 1e-12, "H n at ({t}, {u})");
        }
        // t = 1 is the pole: the whole row collapses, S_u = 0.
        for u in [0.0, 0.3, 1.0] {
            assert!(matches!(s.normal(1.0, u), Err(Error::Degenerate { .. })));
            assert!(s.gaussian_curvature(1.0, u).is_err());
            assert!(s.mean_curvature(1.0, u).is_err());
        }
    }

    #[test]
    fn cone_is_flat_and_singular_only_at_the_apex() {
        let s = fixtures::cone(1.0, 2.0);
        for (t, u) in grid() {
            assert!(s.gaussian_curvature(t, u).unwrap().abs() < 1e-12);
        }
        // The full cone to its apex: the row u = 0 collapses.
        let apex = fixtures::cone_to_apex();
        assert!(apex.normal(0.5, 0.0).is_err());
        assert!(apex.normal(0.5, 0.5).is_ok());
    }

    #[test]
    fn normal_and_curvature_are_scale_free() {
        // Scaling space by λ keeps the normal and multiplies K by 1/λ², H
        // by 1/λ, also where ‖S_t × S_u‖² would underflow (λ = 1e-150).
        // (Coordinates beyond 1e12·|w| count as infinity, [notes](crate::math) §1.)
        let s = fixtures::saddle((-1.0, 2.0), (0.5, 1.5));
        let (n, k, h) = (
            s.normal(0.3, 0.4).unwrap(),
            s.gaussian_curvature(0.3, 0.4).unwrap(),
            s.mean_curvature(0.3, 0.4).unwrap(),
        );
        for scale in [1e-150, 1e-9, 1e9] {
            let rows = s
                .rows()
                .into_iter()
                .map(|row| {
                    row.into_iter()
                        .map(|v| (v.truncate() * scale).extend(v.w))
                        .collect()
                })
                .collect();
            let scaled = RationalSurface::from_bezier_net(rows).unwrap();
            assert!((scaled.normal(0.3, 0.4).unwrap() - n).length() < 1e-14);
            let ks = scaled.gaussian_curvature(0.3, 0.4).unwrap() * scale * scale;
            assert!((ks - k).abs() < 1e-13 * k.abs(), "K at scale {scale}");
            let hs = scaled.mean_curvature(0.3, 0.4).unwrap() * scale;
            assert!((hs - h).abs() < 1e-13 * h.abs(), "H at scale {scale}");
        }
    }

    #[test]
    fn singular_partials_give_none() {
        let d = CartesianPartials {
            point: DVec3::ZERO,
            s_t: DVec3::ZERO,
            s_u: DVec3::Y,
            s_tt: DVec3::X,
            s_tu: DVec3::ZERO,
            s_uu: DVec3::Z,
        };
        assert_eq!(d.normal(), None);
        assert_eq!(d.second_fundamental_form(), None);
        assert_eq!(d.gaussian_curvature(), None);
        assert_eq!(d.mean_curvature(), None);
        assert_eq!(normal_or_zero(d.s_t, d.s_u), DVec3::ZERO);
        let nan = CartesianPartials {
            s_t: DVec3::new(f64::NAN, 0.0, 0.0),
            ..d
        };
        assert_eq!(nan.normal(), None);
        assert_eq!(nan.mean_curvature(), None);
    }
}
