//! The isometry report of a flat pattern: lengths, angles and areas of the
//! surface against those of the pattern, measured independently of the
//! integration that built it ([notes](crate::math) §7).

use glam::{DVec2, DVec3};

use super::FlatPattern;
use super::quadrature::adaptive;
use crate::Error;

/// The quadrature tolerance of the measurements, relative to the part size
/// (lengths) or its square (areas): far below the figures measured.
const MEASURE_TOLERANCE: f64 = 1e-16;

/// Chords per stored interval at the finest level of the Romberg table of
/// the flat boundary lengths (levels of 2, 4, …, 64 chords).
const ROMBERG_CHORDS: usize = 64;

/// The largest relative errors of a flat pattern as an isometric image of
/// its surface ([notes](crate::math) §7; Remark 6.2), each measured
/// independently of the integration that built the map:
///
/// ```text
/// length = max |L_flat − L_3D| / L_3D   over the four boundary curves and sampled rulings
/// area   = |A_flat − A_3D| / A_3D
/// angle  = max |∠(P_t, P_u) − ∠(S_t, S_u)|   (radians) along the rows u₀, u₁
/// ```
///
/// 3D lengths are Gauss quadratures of |`S_t`| and |`S_u`| and the 3D area
/// one of |`S_t` × `S_u`| (from [`RationalSurface::cartesian_partials`],
/// the surface's own de Boor evaluation); flat boundary lengths are
/// Romberg-extrapolated chord sums of mapped points (2 … 64 chords per
/// stored interval), flat ruling lengths |P(t, u₁) − P(t, u₀)|, the flat
/// area Green's ½∮ (x dy − y dx) on the exact flat boundary (mapped points
/// and the flat tangents of the frame), and flat angles those of the frame
/// tangent `P_t` with the flat ruling. An edge of 3D length below 1e-9 of
/// the size (a cone's apex row) is compared relative to the size.
///
/// ```
/// use developable::{unroll, RationalSurface, UnrollOptions};
/// use glam::DVec4;
/// let w = std::f64::consts::FRAC_1_SQRT_2;
/// let col = |x: f64, y: f64, c: f64| vec![DVec4::new(c * x, c * y, 0.0, c), DVec4::new(c * x, c * y, 3.0 * c, c)];
/// let s = RationalSurface::from_bezier_net(vec![col(2.0, 0.0, 1.0), col(2.0, 2.0, w), col(0.0, 2.0, 1.0)]).unwrap();
/// let report = unroll(&s, &UnrollOptions::new()).unwrap().isometry().unwrap();
/// assert!(report.length < 1e-12 && report.area < 1e-12 && report.angle < 1e-12);
/// ```
///
/// [`RationalSurface::cartesian_partials`]: crate::RationalSurface::cartesian_partials
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Isometry {
    /// The largest relative error of a boundary or ruling length.
    pub length: f64,
    /// The relative error of the area.
    pub area: f64,
    /// The largest error of an angle between a row and a ruling, in radians.
    pub angle: f64,
}

impl FlatPattern {
    /// The stored integration intervals [tᵢ, tᵢ₊₁] (each inside one span).
    fn intervals(&self) -> impl Iterator<Item = (f64, f64)> + '_ {
        self.nodes
            .windows(2)
            .map(|w| (w[0].t, w[1].t))
            .filter(|(a, b)| b > a)
    }

    /// The lengths of the four boundary curves on the surface, in the
    /// order u = u₀, t = t₁, u = u₁, t = t₀ (as [`Edge::UStart`],
    /// [`Edge::TEnd`], [`Edge::UEnd`], [`Edge::TStart`]):
    ///
    /// ```text
    /// ∫ |S_t(t, u₀)| dt,   ∫ |S_u(t₁, u)| du,   ∫ |S_t(t, u₁)| dt,   ∫ |S_u(t₀, u)| du
    /// ```
    ///
    /// by adaptive Gauss–Legendre quadrature on the stored intervals
    /// ([notes](crate::math) §7).
    ///
    /// ```
    /// use developable::{unroll, RationalSurface, UnrollOptions};
    /// use glam::DVec4;
    /// let w = std::f64::consts::FRAC_1_SQRT_2;
    /// let col = |x: f64, y: f64, c: f64| vec![DVec4::new(c * x, c * y, 0.0, c), DVec4::new(c * x, c * y, 3.0 * c, c)];
    /// let s = RationalSurface::from_bezier_net(vec![col(2.0, 0.0, 1.0), col(2.0, 2.0, w), col(0.0, 2.0, 1.0)]).unwrap();
    /// let l = unroll(&s, &UnrollOptions::new()).unwrap().boundary_lengths_3d().unwrap();
    /// assert!((l[0] - std::f64::consts::PI).abs() < 1e-14 && (l[1] - 3.0).abs() < 1e-14);
    /// ```
    ///
    /// [`Edge::UStart`]: crate::Edge::UStart
    /// [`Edge::TEnd`]: crate::Edge::TEnd
    /// [`Edge::UEnd`]: crate::Edge::UEnd
    /// [`Edge::TStart`]: crate::Edge::TStart
    pub fn boundary_lengths_3d(&self) -> Result<[f64; 4], Error> {
        let (t0, t1) = self.surface.domain_t();
        let (u0, u1) = self.surface.domain_u();
        let tol = MEASURE_TOLERANCE * self.strip.size;
        let row = |u: f64| -> Result<f64, Error> {
            let mut f = |t: f64| Ok(self.surface.cartesian_partials(t, u)?.s_t.length());
            let mut sum = 0.0;
            for (a, b) in self.intervals() {
                sum += adaptive(&mut f, a, b, tol)?;
            }
            Ok(sum)
        };
        let (first, third) = (row(u0)?, row(u1)?);
        Ok([
            first,
            self.ruling_length_3d(t1)?,
            third,
            self.ruling_length_3d(t0)?,
        ])
    }

    /// ∫ |`S_u`(t, u)| du over [u₀, u₁].
    fn ruling_length_3d(&self, t: f64) -> Result<f64, Error> {
        let (u0, u1) = self.surface.domain_u();
        let mut f = |u: f64| Ok(self.surface.cartesian_partials(t, u)?.s_u.length());
        adaptive(&mut f, u0, u1, MEASURE_TOLERANCE * self.strip.size)
    }

    /// The lengths of the four flat boundary curves, in the order of
    /// [`FlatPattern::boundary_lengths_3d`], from mapped points only: the
    /// rows by Romberg extrapolation of chord sums with 2, 4, …, 64 chords
    /// per stored interval (the error of a chord sum of a smooth arc is a
    /// series in even powers of the step), the rulings as
    ///
    /// ```text
    /// |P(t₁, u₁) − P(t₁, u₀)|,   |P(t₀, u₁) − P(t₀, u₀)|
    /// ```
    ///
    /// ([notes](crate::math) §7).
    ///
    /// ```
    /// use developable::{unroll, RationalSurface, UnrollOptions};
    /// use glam::DVec4;
    /// let w = std::f64::consts::FRAC_1_SQRT_2;
    /// let col = |x: f64, y: f64, c: f64| vec![DVec4::new(c * x, c * y, 0.0, c), DVec4::new(c * x, c * y, 3.0 * c, c)];
    /// let s = RationalSurface::from_bezier_net(vec![col(2.0, 0.0, 1.0), col(2.0, 2.0, w), col(0.0, 2.0, 1.0)]).unwrap();
    /// let l = unroll(&s, &UnrollOptions::new()).unwrap().boundary_lengths_flat().unwrap();
    /// assert!((l[2] - std::f64::consts::PI).abs() < 1e-13 && (l[3] - 3.0).abs() < 1e-14);
    /// ```
    pub fn boundary_lengths_flat(&self) -> Result<[f64; 4], Error> {
        let (t0, t1) = self.surface.domain_t();
        let (u0, u1) = self.surface.domain_u();
        let row = |u: f64| -> Result<f64, Error> {
            let mut sum = 0.0;
            for (a, b) in self.intervals() {
                sum += self.romberg_length(u, a, b)?;
            }
            Ok(sum)
        };
        let ruling =
            |t: f64| -> Result<f64, Error> { Ok((self.map(t, u1)? - self.map(t, u0)?).length()) };
        Ok([row(u0)?, ruling(t1)?, row(u1)?, ruling(t0)?])
    }

    /// The Romberg-extrapolated length of t ↦ P(t, u) over [a, b].
    fn romberg_length(&self, u: f64, a: f64, b: f64) -> Result<f64, Error> {
        let mut points = [DVec2::ZERO; ROMBERG_CHORDS + 1];
        for (i, p) in points.iter_mut().enumerate() {
            *p = self.map(a + (b - a) * i as f64 / ROMBERG_CHORDS as f64, u)?;
        }
        const LEVELS: usize = ROMBERG_CHORDS.trailing_zeros() as usize;
        let mut table = [[0.0; LEVELS]; LEVELS];
        for (k, row) in table.iter_mut().enumerate() {
            let stride = ROMBERG_CHORDS >> (k + 1);
            row[0] = (0..ROMBERG_CHORDS / stride)
                .map(|i| (points[(i + 1) * stride] - points[i * stride]).length())
                .sum();
        }
        for k in 1..LEVELS {
            let mut factor = 1.0;
            for j in 1..=k {
                factor *= 4.0;
                table[k][j] =
                    table[k][j - 1] + (table[k][j - 1] - table[k - 1][j - 1]) / (factor - 1.0);
            }
        }
        Ok(table[LEVELS - 1][LEVELS - 1])
    }

    /// The area of the surface, ∫∫ |`S_t` × `S_u`| du dt by nested adaptive
    /// Gauss–Legendre quadrature on the stored intervals,
    ///
    /// ```text
    /// A_3D = ∫_{t₀}^{t₁} ∫_{u₀}^{u₁} |S_t × S_u| du dt
    /// ```
    ///
    /// ([notes](crate::math) §7).
    ///
    /// ```
    /// use developable::{unroll, RationalSurface, UnrollOptions};
    /// use glam::DVec4;
    /// let w = std::f64::consts::FRAC_1_SQRT_2;
    /// let col = |x: f64, y: f64, c: f64| vec![DVec4::new(c * x, c * y, 0.0, c), DVec4::new(c * x, c * y, 3.0 * c, c)];
    /// let s = RationalSurface::from_bezier_net(vec![col(2.0, 0.0, 1.0), col(2.0, 2.0, w), col(0.0, 2.0, 1.0)]).unwrap();
    /// let a = unroll(&s, &UnrollOptions::new()).unwrap().area_3d().unwrap();
    /// assert!((a - 3.0 * std::f64::consts::PI).abs() < 1e-13);
    /// ```
    pub fn area_3d(&self) -> Result<f64, Error> {
        let (u0, u1) = self.surface.domain_u();
        let size = self.strip.size;
        let mut outer = |t: f64| {
            let mut inner = |u: f64| {
                let d = self.surface.cartesian_partials(t, u)?;
                Ok(d.s_t.cross(d.s_u).length())
            };
            adaptive(&mut inner, u0, u1, MEASURE_TOLERANCE * size * size)
        };
        let mut sum = 0.0;
        for (a, b) in self.intervals() {
            sum += adaptive(&mut outer, a, b, MEASURE_TOLERANCE * size * size)?;
        }
        Ok(sum)
    }

    /// The area of the pattern by Green's theorem on its exact boundary
    /// (mapped points and the frame's flat tangents, not a polyline):
    ///
    /// ```text
    /// A_flat = ½∮ (x dy − y dx) = ½∫ P×P_t dt |_{u₀} + ½ P(t₁,u₀)×P(t₁,u₁) − ½∫ P×P_t dt |_{u₁} + ½ P(t₀,u₁)×P(t₀,u₀)
    /// ```
    ///
    /// ([notes](crate::math) §7). Signed: positive for the
    /// counter-clockwise outline of an unfolded patch.
    ///
    /// ```
    /// use developable::{unroll, RationalSurface, UnrollOptions};
    /// use glam::DVec4;
    /// let w = std::f64::consts::FRAC_1_SQRT_2;
    /// let col = |x: f64, y: f64, c: f64| vec![DVec4::new(c * x, c * y, 0.0, c), DVec4::new(c * x, c * y, 3.0 * c, c)];
    /// let s = RationalSurface::from_bezier_net(vec![col(2.0, 0.0, 1.0), col(2.0, 2.0, w), col(0.0, 2.0, 1.0)]).unwrap();
    /// let a = unroll(&s, &UnrollOptions::new()).unwrap().area_flat().unwrap();
    /// assert!((a - 3.0 * std::f64::consts::PI).abs() < 1e-13);
    /// ```
    pub fn area_flat(&self) -> Result<f64, Error> {
        let (t0, t1) = self.surface.domain_t();
        let (u0, u1) = self.surface.domain_u();
        let size = self.strip.size;
        let mut sum = 0.0;
        for (row, sign) in [(0, 1.0), (1, -1.0)] {
            let mut f = |t: f64| {
                let (p, p_t, _) = self.edge_jet(t, row)?;
                Ok(0.5 * p.perp_dot(p_t))
            };
            for (a, b) in self.intervals() {
                sum += sign * adaptive(&mut f, a, b, MEASURE_TOLERANCE * size * size)?;
            }
        }
        sum += 0.5 * self.map(t1, u0)?.perp_dot(self.map(t1, u1)?);
        sum += 0.5 * self.map(t0, u1)?.perp_dot(self.map(t0, u0)?);
        Ok(sum)
    }

    /// The isometry report ([`Isometry`]): boundary lengths, ruling lengths
    /// (at the stored nodes and the middles of the stored intervals), the
    /// area, and the angles between the rows and the rulings at the same
    /// parameters,
    ///
    /// ```text
    /// ∠(S_t, S_u) = atan2(|S_t × S_u|, S_t·S_u)   against   ∠(P_t, ε) on the pattern
    /// ```
    ///
    /// ([notes](crate::math) §7). A row point with |`S_t`| below 1e-9 of the
    /// size (an apex) has no angle and is skipped. Costs a few thousand
    /// surface evaluations per stored interval; errors only for evaluation
    /// failures of the surface.
    ///
    /// ```
    /// use developable::{unroll, RationalSurface, UnrollOptions};
    /// use glam::DVec4;
    /// let w = std::f64::consts::FRAC_1_SQRT_2;
    /// let col = |x: f64, y: f64, c: f64| vec![DVec4::new(c * x, c * y, 0.0, c), DVec4::new(c * x, c * y, 3.0 * c, c)];
    /// let s = RationalSurface::from_bezier_net(vec![col(2.0, 0.0, 1.0), col(2.0, 2.0, w), col(0.0, 2.0, 1.0)]).unwrap();
    /// let report = unroll(&s, &UnrollOptions::new()).unwrap().isometry().unwrap();
    /// assert!(report.length.max(report.area).max(report.angle) < 1e-12);
    /// ```
    pub fn isometry(&self) -> Result<Isometry, Error> {
        let size = self.strip.size;
        let relative = |flat: f64, solid: f64| {
            let base = if solid > 1e-9 * size { solid } else { size };
            (flat - solid).abs() / base
        };
        let (l3, lf) = (self.boundary_lengths_3d()?, self.boundary_lengths_flat()?);
        let mut length = (0..4).map(|k| relative(lf[k], l3[k])).fold(0.0, f64::max);
        let (a3, af) = (self.area_3d()?, self.area_flat()?);
        let area = (af - a3).abs() / a3.abs().max(f64::MIN_POSITIVE);
        let (u0, u1) = self.surface.domain_u();
        let mut angle = 0.0_f64;
        let samples: Vec<f64> = self
            .nodes
            .iter()
            .map(|n| n.t)
            .chain(self.intervals().map(|(a, b)| 0.5 * (a + b)))
            .collect();
        for t in samples {
            let flat = (self.map(t, u1)? - self.map(t, u0)?).length();
            length = length.max(relative(flat, self.ruling_length_3d(t)?));
            for (row, u) in [(0, u0), (1, u1)] {
                let d = self.surface.cartesian_partials(t, u)?;
                if !(d.s_t.length() > 1e-9 * size) {
                    continue;
                }
                let (_, p_t, direction) = self.edge_jet(t, row)?;
                angle = angle.max((angle_3d(d.s_t, d.s_u) - angle_2d(p_t, direction)).abs());
            }
        }
        Ok(Isometry {
            length,
            area,
            angle,
        })
    }
}

/// The angle of two vectors in [0, π].
fn angle_3d(a: DVec3, b: DVec3) -> f64 {
    a.cross(b).length().atan2(a.dot(b))
}

/// The angle of two plane vectors in [0, π].
fn angle_2d(a: DVec2, b: DVec2) -> f64 {
    a.perp_dot(b).abs().atan2(a.dot(b))
}

#[cfg(test)]
mod tests {
    use super::super::{UnrollOptions, unroll};
    use crate::RationalSurface;
    use glam::DVec4;
    use std::f64::consts::PI;

    /// The frustum between the circles of radius 2 at z = 0 and 1 at z = 1
    /// (apex (0, 0, 2)), a quarter of it.
    fn frustum_quarter() -> RationalSurface {
        let w = std::f64::consts::FRAC_1_SQRT_2;
        let col = |x: f64, y: f64, c: f64| {
            vec![
                DVec4::new(2.0 * c * x, 2.0 * c * y, 0.0, c),
                DVec4::new(c * x, c * y, c, c),
            ]
        };
        RationalSurface::from_bezier_net(vec![
            col(1.0, 0.0, 1.0),
            col(1.0, 1.0, w),
            col(0.0, 1.0, 1.0),
        ])
        .unwrap()
    }

    #[test]
    fn a_frustum_quarter_unrolls_to_an_annulus_sector() {
        // Slant distances ℓ₀ = 2√5 /2·… : apex (0,0,2), bottom circle at
        // slant √(4 + 4) = 2√2, top at √2; angle 2π·r/ℓ·¼ = (π/2)·2/(2√2).
        let p = unroll(&frustum_quarter(), &UnrollOptions::new()).unwrap();
        let report = p.isometry().unwrap();
        assert!(
            report.length < 1e-13 && report.area < 1e-13 && report.angle < 1e-13,
            "{report:?}"
        );
        let (l0, l1) = (2.0 * 2f64.sqrt(), 2f64.sqrt());
        let angle = 0.5 * PI * 2.0 / l0;
        let apex = p.map(0.0, 0.0).unwrap() + l0 * glam::DVec2::X;
        for t in [0.0, 0.3, 1.0] {
            assert!(((p.map(t, 0.0).unwrap() - apex).length() - l0).abs() < 1e-14);
            assert!(((p.map(t, 1.0).unwrap() - apex).length() - l1).abs() < 1e-14);
        }
        let (a, b) = (
            p.map(0.0, 0.0).unwrap() - apex,
            p.map(1.0, 0.0).unwrap() - apex,
        );
        assert!((a.angle_to(b).abs() - angle).abs() < 1e-14);
        let exact = 0.5 * angle * (l0 * l0 - l1 * l1);
        assert!((p.area_flat().unwrap() - exact).abs() < 1e-13 * exact);
    }
}
