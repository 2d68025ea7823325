//! Batch evaluation of a rational surface on a parameter grid.

use glam::DVec4;

use super::RationalSurface;
use super::rational_surface::span_of;
use crate::{Error, MAX_DEGREE};

impl RationalSurface {
    /// Checks the output length (`ts.len()`·`us.len()`) and every parameter.
    fn check_grid(&self, ts: &[f64], us: &[f64], out: &[DVec4]) -> Result<(), Error> {
        let expected = ts.len().saturating_mul(us.len());
        if out.len() != expected {
            return Err(Error::BufferLength {
                expected,
                found: out.len(),
            });
        }
        for &t in ts {
            span_of(&self.knots_t, crate::Parameter::T, t)?;
        }
        for &u in us {
            span_of(&self.knots_u, crate::Parameter::U, u)?;
        }
        Ok(())
    }

    /// The homogeneous points X(t, u) on the grid `ts` × `us`, row-major by
    /// t: `out[i·us.len() + j]` = X(`ts[i]`, `us[j]`). Never allocates.
    ///
    /// Per t the t-curves of the q + 1 control columns of the current u-span
    /// are evaluated once (de Boor in t) and reused for every u in that span
    /// (de Boor in u on the column values). For u-degree 1 — the
    /// (2m − 2, 1) developables, whose u-lines are the generators — each
    /// value is then only the blend
    ///
    /// ```text
    /// X(t, u) = (1 − λ)·A(t) + λ·B(t),   λ = (u − u_k)/(u_{k+1} − u_k)
    /// ```
    ///
    /// of the two column values A, B ([notes](crate::math) §4: the generator is the
    /// line A(t)B(t)). Sorted `us` change span least often, but any order
    /// is correct. The output equals [`RationalSurface::grid_pointwise_into`]
    /// bit for bit. Errors (before writing anything) on a length mismatch or
    /// a parameter outside the domain.
    ///
    /// ```
    /// use developable::RationalSurface;
    /// use glam::DVec4;
    /// let w = std::f64::consts::FRAC_1_SQRT_2;
    /// let col = |x: f64, y: f64, c: f64| vec![DVec4::new(c * x, c * y, 0.0, c), DVec4::new(c * x, c * y, 3.0 * c, c)];
    /// let s = RationalSurface::from_bezier_net(vec![col(2.0, 0.0, 1.0), col(2.0, 2.0, w), col(0.0, 2.0, 1.0)]).unwrap();
    /// let (ts, us) = ([0.0, 0.25, 0.5, 1.0], [0.0, 0.5, 1.0]);
    /// let mut out = [DVec4::ZERO; 12];
    /// s.grid_into(&ts, &us, &mut out).unwrap();
    /// for (k, x) in out.iter().enumerate() {
    ///     let p = x.truncate() / x.w; // every sample on the cylinder x² + y² = 4
    ///     assert!((p.truncate().length() - 2.0).abs() < 1e-14);
    ///     assert!((p.z - 3.0 * us[k % 3]).abs() < 1e-14);
    /// }
    /// assert!(s.grid_into(&ts, &us, &mut out[..11]).is_err());
    /// ```
    pub fn grid_into(&self, ts: &[f64], us: &[f64], out: &mut [DVec4]) -> Result<(), Error> {
        self.check_grid(ts, us, out)?;
        if us.is_empty() {
            return Ok(());
        }
        let q = self.knots_u.degree();
        let mut columns = [DVec4::ZERO; MAX_DEGREE + 1];
        for (row, &t) in out.chunks_exact_mut(us.len()).zip(ts) {
            let span_t = self.knots_t.span_unchecked(t);
            let mut cached = None;
            for (o, &u) in row.iter_mut().zip(us) {
                let span_u = self.knots_u.span_unchecked(u);
                if cached != Some(span_u) {
                    for (jj, v) in columns[..=q].iter_mut().enumerate() {
                        *v = self.column_value(span_u - q + jj, span_t, t);
                    }
                    cached = Some(span_u);
                }
                *o = self.blend_u(&columns[..=q], span_u, u);
            }
        }
        Ok(())
    }

    /// The same grid as [`RationalSurface::grid_into`], evaluated point by
    /// point with [`RationalSurface::eval_homogeneous`] (all q + 1 column
    /// values recomputed at every sample). The reference for tests and
    /// benches; prefer `grid_into`.
    ///
    /// ```
    /// use developable::RationalSurface;
    /// use glam::DVec4;
    /// let p = |x: f64, y: f64| DVec4::new(x, y, x * y, 1.0);
    /// let s = RationalSurface::from_bezier_net(vec![vec![p(0., 0.), p(0., 1.)], vec![p(1., 0.), p(1., 1.)]]).unwrap();
    /// let (ts, us) = ([0.1, 0.9], [0.3, 0.6, 0.2]);
    /// let (mut a, mut b) = ([DVec4::ZERO; 6], [DVec4::ZERO; 6]);
    /// s.grid_into(&ts, &us, &mut a).unwrap();
    /// s.grid_pointwise_into(&ts, &us, &mut b).unwrap();
    /// assert_eq!(a, b);
    /// assert!((b[5].z - 0.9 * 0.2).abs() < 1e-15); // on z = xy
    /// ```
    pub fn grid_pointwise_into(
        &self,
        ts: &[f64],
        us: &[f64],
        out: &mut [DVec4],
    ) -> Result<(), Error> {
        self.check_grid(ts, us, out)?;
        if us.is_empty() {
            return Ok(());
        }
        for (row, &t) in out.chunks_exact_mut(us.len()).zip(ts) {
            for (o, &u) in row.iter_mut().zip(us) {
                *o = self.eval_homogeneous(t, u)?;
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::super::fixtures;
    use super::*;

    #[test]
    fn grid_equals_pointwise_bit_for_bit() {
        // Unsorted u with repeats, knots and domain ends, several u-spans
        // (general: q = 2, unclamped), q = 1 (cylinder, cone, multi-strip), q = 2 (sphere).
        let ts = [0.0, 0.3, 0.7, 0.31, 1.0, 0.05, 0.999];
        let us = [0.9, 0.0, 0.4, 0.41, 1.0, 0.1, 0.4, 0.77, 0.2];
        for s in [
            fixtures::general(),
            fixtures::cylinder(2.0, 3.0),
            fixtures::cone(1.0, 2.0),
            fixtures::sphere_octant(1.0),
            fixtures::strips(),
        ] {
            let mut a = vec![DVec4::splat(f64::NAN); ts.len() * us.len()];
            let mut b = a.clone();
            s.grid_into(&ts, &us, &mut a).unwrap();
            s.grid_pointwise_into(&ts, &us, &mut b).unwrap();
            assert_eq!(a, b);
            for (i, &t) in ts.iter().enumerate() {
                for (j, &u) in us.iter().enumerate() {
                    assert_eq!(a[i * us.len() + j], s.eval_homogeneous(t, u).unwrap());
                }
            }
        }
    }

    #[test]
    fn grid_errors_leave_the_buffer_untouched() {
        let s = fixtures::cylinder(1.0, 1.0);
        let mut out = [DVec4::ONE; 4];
        assert_eq!(
            s.grid_into(&[0.0, 1.0], &[0.0, 1.0, 0.5], &mut out)
                .unwrap_err(),
            Error::BufferLength {
                expected: 6,
                found: 4
            }
        );
        assert!(matches!(
            s.grid_into(&[0.0, 1.0], &[0.0, 1.5], &mut out),
            Err(Error::ParameterOutOfDomain {
                parameter: crate::Parameter::U,
                value: 1.5,
                ..
            })
        ));
        assert!(matches!(
            s.grid_pointwise_into(&[f64::NAN, 1.0], &[0.0, 0.5], &mut out),
            Err(Error::ParameterOutOfDomain {
                parameter: crate::Parameter::T,
                ..
            })
        ));
        assert_eq!(out, [DVec4::ONE; 4]);
        // Empty grids are fine; an empty u-list with t's needs no output.
        assert!(s.grid_into(&[], &[0.5], &mut []).is_ok());
        assert!(s.grid_into(&[0.5], &[], &mut []).is_ok());
        assert!(s.grid_pointwise_into(&[0.5], &[], &mut []).is_ok());
        assert!(s.grid_into(&[2.0], &[], &mut []).is_err());
    }
}
