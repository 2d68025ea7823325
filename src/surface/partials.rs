//! Homogeneous and Cartesian partial derivatives of a rational surface.

use crate::error::Undefined;
use glam::{DVec3, DVec4};

use super::{RationalSurface, with_zeroed};
use crate::Error;
use crate::curve::bspline_derivatives;
use crate::projective::DEPENDENCE_TOLERANCE;

/// The Cartesian point of a rational surface and its partial derivatives up
/// to order two at one parameter pair, from the homogeneous partials of
/// X = (A, w) by the quotient rule (Leibniz' rule applied to A = w·S):
///
/// ```text
/// S    = A / w
/// S_t  = (A_t − w_t·S) / w,                  S_u  = (A_u − w_u·S) / w
/// S_tt = (A_tt − 2·w_t·S_t − w_tt·S) / w
/// S_tu = (A_tu − w_t·S_u − w_u·S_t − w_tu·S) / w
/// S_uu = (A_uu − 2·w_u·S_u − w_uu·S) / w
/// ```
///
/// A first partial below the rounding error of its own numerator
/// (`|A_t − w_t·S|∞ ≤ τ·(|A_t|∞ + |w_t·S|∞)`, τ = [`DEPENDENCE_TOLERANCE`]) is
/// returned as exactly zero, so that a vanishing tangent (a collapsed row
/// of the net) is recognized as singular rather than returned as noise.
/// Its methods give the unit normal, the fundamental forms and the
/// curvatures ([`CartesianPartials::gaussian_curvature`],
/// [`CartesianPartials::mean_curvature`]).
///
/// ```
/// use developable::RationalSurface;
/// use glam::{DVec3, DVec4};
/// // The bilinear patch z = xy over [0, 1]²: S = (t, u, tu).
/// let p = |x: f64, y: f64, z: f64| DVec4::new(x, y, z, 1.0);
/// let s = RationalSurface::from_bezier_net(vec![vec![p(0., 0., 0.), p(0., 1., 0.)],
///     vec![p(1., 0., 0.), p(1., 1., 1.)]]).unwrap();
/// let d = s.cartesian_partials(0.25, 0.5).unwrap();
/// assert_eq!(d.s_t, DVec3::new(1.0, 0.0, 0.5));
/// assert_eq!(d.s_u, DVec3::new(0.0, 1.0, 0.25));
/// assert_eq!((d.s_tt, d.s_tu, d.s_uu), (DVec3::ZERO, DVec3::Z, DVec3::ZERO));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CartesianPartials {
    /// The point S.
    pub point: DVec3,
    /// ∂S/∂t.
    pub s_t: DVec3,
    /// ∂S/∂u.
    pub s_u: DVec3,
    /// ∂²S/∂t².
    pub s_tt: DVec3,
    /// ∂²S/∂t∂u.
    pub s_tu: DVec3,
    /// ∂²S/∂u².
    pub s_uu: DVec3,
}

impl CartesianPartials {
    /// The quotient rule of the type's formula on [X, `X_t`, `X_u`, `X_tt`,
    /// `X_tu`, `X_uu`]; `None` at infinity (|w| ≤ τ·‖X‖,
    /// τ = [`DEPENDENCE_TOLERANCE`]) or when a result is not finite.
    pub(super) fn from_homogeneous(h: &[DVec4; 6]) -> Option<CartesianPartials> {
        let [x, x_t, x_u, x_tt, x_tu, x_uu] = *h;
        let (s, s_t, s_u) = first_order(x, x_t, x_u)?;
        let w = x.w;
        let d = CartesianPartials {
            point: s,
            s_t,
            s_u,
            s_tt: (x_tt.truncate() - 2.0 * x_t.w * s_t - x_tt.w * s) / w,
            s_tu: (x_tu.truncate() - x_t.w * s_u - x_u.w * s_t - x_tu.w * s) / w,
            s_uu: (x_uu.truncate() - 2.0 * x_u.w * s_u - x_uu.w * s) / w,
        };
        (d.s_tt.is_finite() && d.s_tu.is_finite() && d.s_uu.is_finite()).then_some(d)
    }
}

/// (S, `S_t`, `S_u`) from (X, `X_t`, `X_u`) by the first-order quotient rule;
/// `None` at infinity or for a non-finite result.
fn first_order(x: DVec4, x_t: DVec4, x_u: DVec4) -> Option<(DVec3, DVec3, DVec3)> {
    let w = x.w;
    if !(w.abs() > DEPENDENCE_TOLERANCE * x.length()) {
        return None;
    }
    let s = x.truncate() / w;
    let (s_t, s_u) = (tangent(x_t, s, w), tangent(x_u, s, w));
    (s.is_finite() && s_t.is_finite() && s_u.is_finite()).then_some((s, s_t, s_u))
}

/// A first partial `(A_d − w_d·S)/w`, exactly zero when the difference is
/// below its own rounding error, `|A_d − w_d·S|∞ ≤ τ·(|A_d|∞ + |w_d·S|∞)`
/// with τ = [`DEPENDENCE_TOLERANCE`] (max norms, free of overflow): a
/// tangent that vanishes (a collapsed row such as a sphere's pole, where
/// `A_u` = `w_u·S`) must not come out as rounding noise of arbitrary
/// direction.
fn tangent(x_d: DVec4, s: DVec3, w: f64) -> DVec3 {
    let (a, b) = (x_d.truncate(), x_d.w * s);
    let d = a - b;
    let norm = |v: DVec3| v.abs().max_element();
    if norm(d) <= DEPENDENCE_TOLERANCE * (norm(a) + norm(b)) {
        DVec3::ZERO
    } else {
        d / w
    }
}

impl RationalSurface {
    /// The position of ∂^{a+b}X/∂tᵃ∂uᵇ in the buffers of
    /// [`RationalSurface::homogeneous_partials_into`]: graded by total order
    /// k = a + b, and by the order in u within a grade,
    ///
    /// ```text
    /// index(a, b) = k(k + 1)/2 + b:   X, X_t, X_u, X_tt, X_tu, X_uu, X_ttt, …
    /// ```
    ///
    /// so all partials of order ≤ d take index(0, d) + 1 = (d + 1)(d + 2)/2
    /// entries. Saturates to `usize::MAX` for orders beyond any buffer.
    ///
    /// ```
    /// use developable::RationalSurface;
    /// assert_eq!(RationalSurface::partial_index(0, 0), 0);
    /// assert_eq!(RationalSurface::partial_index(1, 1), 4); // X_tu
    /// assert_eq!(RationalSurface::partial_index(0, 2) + 1, 6); // six partials of order ≤ 2
    /// assert_eq!(RationalSurface::partial_index(usize::MAX, 1), usize::MAX);
    /// ```
    #[must_use]
    pub const fn partial_index(a: usize, b: usize) -> usize {
        let Some(k) = a.checked_add(b) else {
            return usize::MAX;
        };
        let Some(k1) = k.checked_add(1) else {
            return usize::MAX;
        };
        let Some(product) = k.checked_mul(k1) else {
            return usize::MAX;
        };
        match (product / 2).checked_add(b) {
            Some(index) => index,
            None => usize::MAX,
        }
    }

    /// Writes all homogeneous partial derivatives of total order ≤ `order`,
    ///
    /// ```text
    /// ∂^{a+b}X/∂tᵃ∂uᵇ = Σᵢ Σⱼ (Nᵢᵖ)⁽ᵃ⁾(t)·(Nⱼ^q)⁽ᵇ⁾(u)·Pᵢⱼ,   a + b ≤ order,
    /// ```
    ///
    /// into `out[partial_index(a, b)]` (see
    /// [`RationalSurface::partial_index`]; orders a > p or b > q are zero).
    /// Tensor-product evaluation: the t-derivatives of orders ≤ min(order, p)
    /// of the q + 1 active control columns by the curve kernel (derivative
    /// control vectors, then de Boor), then, for each a, the u-derivatives of
    /// those values by the same kernel. Never allocates. Errors for a buffer
    /// shorter than (order + 1)(order + 2)/2 or (t, u) outside the domain.
    ///
    /// ```
    /// use developable::RationalSurface;
    /// use glam::DVec4;
    /// let p = |x: f64, y: f64, z: f64| DVec4::new(x, y, z, 1.0);
    /// let s = RationalSurface::from_bezier_net(vec![vec![p(0., 0., 0.), p(0., 1., 0.)],
    ///     vec![p(1., 0., 0.), p(1., 1., 1.)]]).unwrap(); // z = xy
    /// let mut d = [DVec4::ZERO; 10];
    /// s.homogeneous_partials_into(0.5, 0.5, 3, &mut d).unwrap();
    /// // The twist X_tu of a bilinear patch is the constant P₀₀ − P₁₀ − P₀₁ + P₁₁.
    /// assert_eq!(d[RationalSurface::partial_index(1, 1)], DVec4::new(0.0, 0.0, 1.0, 0.0));
    /// assert_eq!(d[RationalSurface::partial_index(2, 0)], DVec4::ZERO); // linear in t
    /// assert!(s.homogeneous_partials_into(0.5, 0.5, 3, &mut d[..9]).is_err());
    /// ```
    pub fn homogeneous_partials_into(
        &self,
        t: f64,
        u: f64,
        order: usize,
        out: &mut [DVec4],
    ) -> Result<(), Error> {
        let needed = Self::partial_index(0, order).saturating_add(1);
        if out.len() < needed {
            return Err(Error::BufferLength {
                expected: needed,
                found: out.len(),
            });
        }
        let (span_t, span_u) = self.spans(t, u)?;
        let out = &mut out[..needed];
        out.fill(DVec4::ZERO);
        let (p, q) = self.degrees();
        let orders_t = order.min(p) + 1;
        let columns = q + 1;
        // table[a·(q + 1) + jj] = ∂ᵃ/∂tᵃ of control column span_u − q + jj.
        with_zeroed(orders_t * columns, |table| {
            for jj in 0..columns {
                let local = self.local_column(span_u - q + jj, span_t);
                with_zeroed(orders_t, |d| {
                    bspline_derivatives(local, self.knots_t.knots(), span_t, t, d);
                    for (a, v) in d.iter().enumerate() {
                        table[a * columns + jj] = *v;
                    }
                });
            }
            for a in 0..orders_t {
                let orders_u = (order - a).min(q) + 1;
                let local = &table[a * columns..(a + 1) * columns];
                with_zeroed(orders_u, |d| {
                    bspline_derivatives(local, self.knots_u.knots(), span_u, u, d);
                    for (b, v) in d.iter().enumerate() {
                        out[Self::partial_index(a, b)] = *v;
                    }
                });
            }
        });
        Ok(())
    }

    /// The Cartesian point and its partials up to order two,
    /// [`CartesianPartials`] (quotient rule in the type's docs, applied to
    /// [`RationalSurface::homogeneous_partials_into`] of order 2). Errors
    /// outside the domain and at a point at infinity or a base point
    /// ([`Error::Degenerate`]; |w| ≤ τ·‖X‖,
    /// τ = [`DEPENDENCE_TOLERANCE`]).
    ///
    /// ```
    /// use developable::RationalSurface;
    /// use glam::DVec4;
    /// let w = std::f64::consts::FRAC_1_SQRT_2;
    /// let col = |x: f64, y: f64, c: f64| vec![DVec4::new(c * x, c * y, 0.0, c), DVec4::new(c * x, c * y, 3.0 * c, c)];
    /// let s = RationalSurface::from_bezier_net(vec![col(2.0, 0.0, 1.0), col(2.0, 2.0, w), col(0.0, 2.0, 1.0)]).unwrap();
    /// let d = s.cartesian_partials(0.3, 0.6).unwrap();
    /// // On the cylinder x² + y² = 4: S_t is horizontal and tangent to the circle, S_u = (0, 0, 3).
    /// assert!(d.s_t.z.abs() < 1e-15 && d.s_t.dot(d.point.with_z(0.0)).abs() < 1e-13);
    /// assert!((d.s_u - glam::DVec3::new(0.0, 0.0, 3.0)).length() < 1e-14);
    /// assert!(d.s_uu.length() < 1e-14 && d.s_tu.length() < 1e-14); // straight generators
    /// ```
    pub fn cartesian_partials(&self, t: f64, u: f64) -> Result<CartesianPartials, Error> {
        let mut h = [DVec4::ZERO; 6];
        self.homogeneous_partials_into(t, u, 2, &mut h)?;
        CartesianPartials::from_homogeneous(&h).ok_or(Error::Degenerate {
            what: Undefined::FinitePoint,
            t,
            u: Some(u),
        })
    }

    /// (S, `S_t`, `S_u`) by the first-order quotient rule; errors as
    /// [`RationalSurface::cartesian_partials`].
    pub(super) fn first_partials(&self, t: f64, u: f64) -> Result<(DVec3, DVec3, DVec3), Error> {
        let mut h = [DVec4::ZERO; 3];
        self.homogeneous_partials_into(t, u, 1, &mut h)?;
        first_order(h[0], h[1], h[2]).ok_or(Error::Degenerate {
            what: Undefined::FinitePoint,
            t,
            u: Some(u),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::super::fixtures;
    use super::*;

    /// Central differences with step h = 1e-5 have truncation error
    /// h²/6·|f‴| ≈ 2e-11·|f‴| and rounding error ≈ ε·|f|/h ≈ 2e-11·|f|; the
    /// fixtures' values and derivatives up to order 4 are below ~1e3, so
    /// 1e-6 relative to max(1, |analytic|) separates a wrong derivative
    /// (an O(1) error) from the scheme's own error by orders of magnitude.
    const H: f64 = 1e-5;
    const TOL: f64 = 1e-6;

    fn close3(fd: DVec3, exact: DVec3, what: &str) {
        let err = (fd - exact).length();
        assert!(
            err <= TOL * exact.length().max(1.0),
            "{what}: fd {fd} exact {exact} (err {err:e})"
        );
    }

    fn close4(fd: DVec4, exact: DVec4, what: &str) {
        let err = (fd - exact).length();
        assert!(
            err <= TOL * exact.length().max(1.0),
            "{what}: fd {fd} exact {exact} (err {err:e})"
        );
    }

    /// Parameter pairs at least 10·H away from every knot of the fixture.
    const SAMPLES: [(f64, f64); 4] = [(0.15, 0.2), (0.5, 0.65), (0.85, 0.9), (0.62, 0.07)];

    #[test]
    fn homogeneous_partials_match_finite_differences() {
        let order = 3;
        let len = RationalSurface::partial_index(0, order) + 1;
        for s in [
            fixtures::general(),
            fixtures::sphere_octant(1.5),
            fixtures::saddle((-1.0, 2.0), (0.5, 1.5)),
        ] {
            for &(t, u) in &SAMPLES {
                let mut d = [DVec4::ZERO; 10];
                s.homogeneous_partials_into(t, u, order, &mut d[..len])
                    .unwrap();
                let at = |t: f64, u: f64| {
                    let mut e = [DVec4::ZERO; 10];
                    s.homogeneous_partials_into(t, u, order, &mut e).unwrap();
                    e
                };
                let (tp, tm, up, um) = (at(t + H, u), at(t - H, u), at(t, u + H), at(t, u - H));
                // Every partial of order < 3 against the differences of it in t and in u.
                for k in 0..order {
                    for b in 0..=k {
                        let a = k - b;
                        let i = RationalSurface::partial_index(a, b);
                        let dt = (tp[i] - tm[i]) / (2.0 * H);
                        let du = (up[i] - um[i]) / (2.0 * H);
                        close4(
                            dt,
                            d[RationalSurface::partial_index(a + 1, b)],
                            &format!("d/dt of ({a},{b}) at ({t},{u})"),
                        );
                        close4(
                            du,
                            d[RationalSurface::partial_index(a, b + 1)],
                            &format!("d/du of ({a},{b}) at ({t},{u})"),
                        );
                    }
                }
                assert_eq!(d[0], s.eval_homogeneous(t, u).unwrap());
            }
        }
    }

    #[test]
    fn cartesian_partials_match_finite_differences() {
        for s in [
            fixtures::general(),
            fixtures::cylinder(2.0, 3.0),
            fixtures::sphere_octant(1.5),
            fixtures::cone(1.0, 2.0),
        ] {
            for &(t, u) in &SAMPLES {
                let d = s.cartesian_partials(t, u).unwrap();
                let at = |t, u| s.cartesian_partials(t, u).unwrap();
                let (tp, tm, up, um) = (at(t + H, u), at(t - H, u), at(t, u + H), at(t, u - H));
                let ddt = |f: fn(&CartesianPartials) -> DVec3| (f(&tp) - f(&tm)) / (2.0 * H);
                let ddu = |f: fn(&CartesianPartials) -> DVec3| (f(&up) - f(&um)) / (2.0 * H);
                close3(ddt(|c| c.point), d.s_t, "S_t");
                close3(ddu(|c| c.point), d.s_u, "S_u");
                close3(ddt(|c| c.s_t), d.s_tt, "S_tt");
                close3(ddu(|c| c.s_t), d.s_tu, "S_tu (from S_t)");
                close3(ddt(|c| c.s_u), d.s_tu, "S_tu (from S_u)");
                close3(ddu(|c| c.s_u), d.s_uu, "S_uu");
                assert_eq!(d.point, s.point(t, u).unwrap());
                let (p, st, su) = s.first_partials(t, u).unwrap();
                assert_eq!((p, st, su), (d.point, d.s_t, d.s_u));
            }
        }
    }

    #[test]
    fn orders_above_the_degrees_vanish_and_buffers_are_checked() {
        let s = fixtures::cylinder(1.0, 1.0); // degrees (2, 1)
        let mut d = [DVec4::splat(7.0); 28]; // order 6
        s.homogeneous_partials_into(0.4, 0.3, 6, &mut d).unwrap();
        for k in 0..=6 {
            for b in 0..=k {
                let a = k - b;
                let v = d[RationalSurface::partial_index(a, b)];
                if a > 2 || b > 1 {
                    assert_eq!(v, DVec4::ZERO, "({a},{b})");
                }
            }
        }
        assert_eq!(
            s.homogeneous_partials_into(0.4, 0.3, 2, &mut d[..5])
                .unwrap_err(),
            Error::BufferLength {
                expected: 6,
                found: 5
            }
        );
        assert!(matches!(
            s.homogeneous_partials_into(0.4, 0.3, usize::MAX, &mut d),
            Err(Error::BufferLength {
                expected: usize::MAX,
                ..
            })
        ));
        assert!(s.homogeneous_partials_into(0.4, 0.3, 0, &mut []).is_err());
        assert!(matches!(
            s.homogeneous_partials_into(0.4, 1.0 + 1e-12, 1, &mut d),
            Err(Error::ParameterOutOfDomain {
                parameter: crate::Parameter::U,
                ..
            })
        ));
        // High degrees take the large scratch table without trouble.
        let big = RationalSurface::from_bezier_net(vec![
            (0..=crate::MAX_DEGREE)
                .map(|j| DVec4::new(j as f64, 0.0, 0.0, 1.0))
                .collect();
            crate::MAX_DEGREE + 1
        ])
        .unwrap();
        let mut e = vec![DVec4::ZERO; RationalSurface::partial_index(0, 40) + 1];
        big.homogeneous_partials_into(0.3, 0.6, 40, &mut e).unwrap();
        // x = 32·u (a line written with degree 32): X = (32u, 0, 0, 1),
        // X_u = (32, 0, 0, 0). Every row is the same, so all t-derivatives
        // are exactly zero; the u-derivatives of order k ≥ 2 vanish up to
        // rounding amplified by 32!/(32 − k)!: below 1e3·ε·32!/(32 − k)!·max|x|.
        assert!((e[0] - DVec4::new(19.2, 0.0, 0.0, 1.0)).length() < 1e-13);
        assert!((e[2] - DVec4::new(32.0, 0.0, 0.0, 0.0)).length() < 1e-13);
        for k in 1..=40 {
            for a in 1..=k {
                assert_eq!(e[RationalSurface::partial_index(a, k - a)], DVec4::ZERO);
            }
        }
        let mut falling = 32.0;
        for k in 2..=6 {
            falling *= (33 - k) as f64;
            let bound = 1e3 * f64::EPSILON * falling * 32.0;
            let v = e[RationalSurface::partial_index(0, k)].length();
            assert!(v < bound, "order {k}: {v:e} ≥ {bound:e}");
        }
    }

    #[test]
    fn at_infinity_is_an_error_not_nan() {
        let s = fixtures::through_infinity();
        assert!(matches!(
            s.cartesian_partials(0.5, 0.5),
            Err(Error::Degenerate {
                what: crate::Undefined::FinitePoint,
                ..
            })
        ));
        assert!(s.first_partials(0.5, 0.5).is_err());
        assert!(s.cartesian_partials(0.5, 0.2).is_ok());
    }
}
