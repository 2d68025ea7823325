//! The ruled strip between the rows u = 0 and u = 1 of a (p, 1) surface,
//! span by span: the Cartesian rows, their tangents, the ruling and the
//! tangent-plane normal at one parameter t ([notes](crate::math) §7).

use glam::{DVec2, DVec3, DVec4};

use crate::error::UnrollDefect;
use crate::projective::DEPENDENCE_TOLERANCE;
use crate::{Error, RationalCurve, RationalSurface, projective_distance};

/// The rows of one non-empty t-span as Bézier pieces over s ∈ [0, 1].
pub(super) struct Span {
    /// The span's first parameter.
    pub(super) start: f64,
    /// The span's last parameter.
    pub(super) end: f64,
    /// Row u = 0 on the span.
    a: crate::BezierCurve,
    /// Row u = 1 on the span.
    b: crate::BezierCurve,
}

/// The strip: spans, the rows that collapse to a point (a cone's apex),
/// the part size and the u-domain.
pub(super) struct Strip {
    pub(super) spans: Vec<Span>,
    /// Whether row 0, row 1 is a single point (every control vector the same
    /// projective point, within [`DEPENDENCE_TOLERANCE`]).
    pub(super) apex: [bool; 2],
    /// The diagonal of the bounding box of the rows sampled at nine points
    /// per span.
    pub(super) size: f64,
    /// The u-domain.
    pub(super) u_domain: (f64, f64),
}

/// The strip at one parameter t: the t-tangents of the rows A, B,
/// the weights, the ruling D = B − A and the normals `A′ × D`, `B′ × D`.
#[derive(Clone, Copy, Debug)]
pub(super) struct Sample {
    pub(super) a_t: DVec3,
    pub(super) d: DVec3,
    pub(super) d_t: DVec3,
    pub(super) weights: [f64; 2],
    pub(super) normal_a: DVec3,
    pub(super) normal_b: DVec3,
}

/// The frame of the flat map at t for an oriented unit normal n:
///
/// ```text
/// L = |D|,  e = D/L,  f = n × e,  φ′ = det(e, D′, n)/L,  g = (A′·e, A′·f)
/// ```
#[derive(Clone, Copy, Debug)]
pub(super) struct Frame {
    pub(super) length: f64,
    pub(super) length_t: f64,
    pub(super) turning: f64,
    pub(super) velocity: DVec2,
}

impl Strip {
    /// The strip of a (p, 1) surface with two control columns: Bézier
    /// pieces of both rows, apex rows, size; errors for another shape, a row
    /// point at infinity on the samples, a break where the rows jump.
    pub(super) fn new(surface: &RationalSurface) -> Result<Strip, Error> {
        let (p, q) = surface.degrees();
        let (_, columns) = surface.control_counts();
        if q != 1 || columns != 2 {
            return Err(Error::Unroll(UnrollDefect::Shape {
                degrees: (p, q),
                columns,
            }));
        }
        let rows = [surface.column_curve(0)?, surface.column_curve(1)?];
        let apex = [0, 1].map(|j| {
            let v = rows[j].control_vectors();
            v.iter()
                .all(|x| projective_distance(*x, v[0]) <= DEPENDENCE_TOLERANCE)
        });
        let (pa, pb) = (rows[0].bezier_segments()?, rows[1].bezier_segments()?);
        let spans: Vec<Span> = pa
            .into_iter()
            .zip(pb)
            .map(|(a, b)| Span {
                start: a.start,
                end: a.end,
                a: a.curve,
                b: b.curve,
            })
            .collect();
        let mut strip = Strip {
            spans,
            apex,
            size: 0.0,
            u_domain: surface.domain_u(),
        };
        let (mut lo, mut hi) = (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY));
        for span in &strip.spans {
            for k in 0..=8 {
                let t = span.start + (span.end - span.start) * k as f64 / 8.0;
                for row in [&span.a, &span.b] {
                    let s = (t - span.start) / (span.end - span.start);
                    let (p, _) = row_jet(row, s.clamp(0.0, 1.0), 1.0, t)?;
                    lo = lo.min(p);
                    hi = hi.max(p);
                }
            }
        }
        strip.size = (hi - lo).length();
        if !(strip.size > 0.0 && strip.size.is_finite()) {
            let t = strip.spans.first().map_or(0.0, |s| s.start);
            return Err(Error::Unroll(UnrollDefect::RulingCollapsed { t }));
        }
        for k in 1..strip.spans.len() {
            let (left, right) = (&strip.spans[k - 1], &strip.spans[k]);
            for (l, r) in [(&left.a, &right.a), (&left.b, &right.b)] {
                let (x, _) = row_jet(l, 1.0, 1.0, left.end)?;
                let (y, _) = row_jet(r, 0.0, 1.0, right.start)?;
                let gap = (x - y).length() / strip.size;
                if !(gap <= 1e-12) {
                    return Err(Error::Unroll(UnrollDefect::Disconnected {
                        t: right.start,
                        gap,
                    }));
                }
            }
        }
        Ok(strip)
    }

    /// The strip at t on span k (one-sided at the span's ends). Errors:
    /// a row point at infinity or weights of opposite signs (the ruling
    /// passes through infinity), a ruling of length ≤ 1e-13·size, no
    /// tangent plane (both normals below 1e-12 of |D|·max(|A′|, |B′|)).
    pub(super) fn sample(&self, k: usize, t: f64) -> Result<Sample, Error> {
        let span = &self.spans[k];
        let h = span.end - span.start;
        let s = ((t - span.start) / h).clamp(0.0, 1.0);
        let (a, mut a_t, wa) = row_jet_weighted(&span.a, s, h, t)?;
        let (b, mut b_t, wb) = row_jet_weighted(&span.b, s, h, t)?;
        if !(wa * wb > 0.0) {
            return Err(Error::Unroll(UnrollDefect::RulingAtInfinity { t }));
        }
        if self.apex[0] {
            a_t = DVec3::ZERO;
        }
        if self.apex[1] {
            b_t = DVec3::ZERO;
        }
        let d = b - a;
        if !(d.length() > 1e-13 * self.size) {
            return Err(Error::Unroll(UnrollDefect::RulingCollapsed { t }));
        }
        let (normal_a, normal_b) = (a_t.cross(d), b_t.cross(d));
        let scale = d.length() * a_t.length().max(b_t.length());
        if !(normal_a.length().max(normal_b.length()) > DEPENDENCE_TOLERANCE * scale) {
            return Err(Error::Unroll(UnrollDefect::NoTangentPlane { t }));
        }
        Ok(Sample {
            a_t,
            d,
            d_t: b_t - a_t,
            weights: [wa, wb],
            normal_a,
            normal_b,
        })
    }
}

impl Sample {
    /// The unoriented normal of the tangent plane, `A′ × D ± B′ × D` with the
    /// sign that adds the two (parallel on a developable).
    pub(super) fn raw_normal(&self) -> DVec3 {
        if self.normal_a.dot(self.normal_b) >= 0.0 {
            self.normal_a + self.normal_b
        } else {
            self.normal_a - self.normal_b
        }
    }

    /// The parametric normal at the middle of the ruling, (A′ + B′) × D
    /// (the sign of `S_t × S_u` at σ = 1/2).
    pub(super) fn parametric_normal(&self) -> DVec3 {
        self.normal_a + self.normal_b
    }

    /// The unit normal oriented like `reference` (dot ≥ 0): inside a span
    /// the tangent plane turns continuously, so each normal is continued
    /// from the previous one.
    pub(super) fn oriented_normal(&self, reference: DVec3) -> DVec3 {
        let n = self.raw_normal().normalize();
        if n.dot(reference) < 0.0 { -n } else { n }
    }

    /// The unit normal at the start of a span: like the parametric normal
    /// `S_t × S_u` when that has one sign along the whole ruling (`A′ × D`
    /// and `B′ × D` not opposite: the point of regression is off the
    /// segment), so the flat map keeps the orientation of (t, u) across a
    /// knot; like `reference` (the previous span's last normal) otherwise.
    pub(super) fn start_normal(&self, reference: DVec3) -> DVec3 {
        if self.normal_a.dot(self.normal_b) >= 0.0 {
            self.oriented_normal(self.parametric_normal())
        } else {
            self.oriented_normal(reference)
        }
    }

    /// The conditioning of the turning rate φ′ = det(e, D′, n)/|D|: its
    /// rounding per ulp, from the difference D′ = B′ − A′ and from the
    /// normal n (whose direction is good to (|A′| + |B′|)·|D|/|N| ulps),
    ///
    /// ```text
    /// κ = (|A′| + |B′|)/|D| · (1 + (|A′| + |B′|)·|D|/|N|)
    /// ```
    pub(super) fn conditioning(&self) -> f64 {
        let speed = self.a_t.length() + (self.a_t + self.d_t).length();
        let length = self.d.length();
        speed / length * (1.0 + speed * length / self.raw_normal().length())
    }

    /// The frame of the flat map for the oriented unit normal n.
    pub(super) fn frame(&self, n: DVec3) -> Frame {
        let length = self.d.length();
        let e = self.d / length;
        let f = n.cross(e);
        Frame {
            length,
            length_t: e.dot(self.d_t),
            turning: e.cross(self.d_t).dot(n) / length,
            velocity: DVec2::new(self.a_t.dot(e), self.a_t.dot(f)),
        }
    }

    /// The parameter σ ∈ [0, 1] along the ruling of the surface parameter
    /// with local value λ = (u − u₀)/(u₁ − u₀):
    /// σ = λ·`w_B` / ((1 − λ)·`w_A` + λ·`w_B`).
    pub(super) fn sigma(&self, lambda: f64) -> f64 {
        let [wa, wb] = self.weights;
        if lambda <= 0.0 {
            return 0.0;
        }
        if lambda >= 1.0 {
            return 1.0;
        }
        lambda * wb / ((1.0 - lambda) * wa + lambda * wb)
    }

    /// The local u ∈ [0, 1] of the point of regression of the ruling when
    /// it lies on the closed segment between the rows (its σ = a/(a − b)
    /// with a, b the components of `A′ × D`, `B′ × D` along n), `None`
    /// otherwise or when a row is an apex.
    pub(super) fn regression(&self, n: DVec3, apex: [bool; 2]) -> Option<f64> {
        if apex[0] || apex[1] {
            return None;
        }
        let (a, b) = (self.normal_a.dot(n), self.normal_b.dot(n));
        if !(a * b <= 0.0) || a == b {
            return None;
        }
        let sigma = (a / (a - b)).clamp(0.0, 1.0);
        let [wa, wb] = self.weights;
        Some(sigma * wa / (sigma * wa + (1.0 - sigma) * wb))
    }
}

/// The Cartesian point and t-tangent of a row piece at s (`h` the span
/// length), with its weight.
fn row_jet_weighted(
    row: &crate::BezierCurve,
    s: f64,
    h: f64,
    t: f64,
) -> Result<(DVec3, DVec3, f64), Error> {
    let mut x = [DVec4::ZERO; 2];
    let at_infinity = Error::Unroll(UnrollDefect::RulingAtInfinity { t });
    row.derivatives_into(s, &mut x)
        .map_err(|_| at_infinity.clone())?;
    let w = x[0].w;
    if !(w.abs() > DEPENDENCE_TOLERANCE * x[0].length()) {
        return Err(at_infinity);
    }
    let p = x[0].truncate() / w;
    let p_t = (x[1].truncate() - x[1].w * p) / (w * h);
    if !(p.is_finite() && p_t.is_finite()) {
        return Err(at_infinity);
    }
    Ok((p, p_t, w))
}

/// [`row_jet_weighted`] without the weight.
fn row_jet(row: &crate::BezierCurve, s: f64, h: f64, t: f64) -> Result<(DVec3, DVec3), Error> {
    let (p, p_t, _) = row_jet_weighted(row, s, h, t)?;
    Ok((p, p_t))
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::fixtures::quarter_cylinder;

    #[test]
    fn the_cylinder_frame_is_a_unit_speed_rectangle_frame() {
        let strip = Strip::new(&quarter_cylinder()).unwrap();
        assert_eq!(strip.apex, [false, false]);
        // The box of the quarter: [0, 2]² × [0, 3].
        assert!((strip.size - 17f64.sqrt()).abs() < 1e-14);
        let s = strip.sample(0, 0.3).unwrap();
        let n = s.oriented_normal(s.parametric_normal());
        let f = s.frame(n);
        // Generators do not turn, the base circle runs across them. D′ is
        // the difference of two row tangents of length ≈ 3 computed apart:
        // rounding of 1e-15 relative to them.
        let speed = s.a_t.length();
        assert!(
            f.turning.abs() < 1e-15 * speed && f.length_t.abs() < 1e-15 * speed,
            "{f:?}"
        );
        assert!((f.length - 3.0).abs() < 1e-15);
        assert!(f.velocity.x.abs() < 1e-14);
        assert_eq!(s.regression(n, strip.apex), None);
        assert_eq!(s.sigma(0.5), 0.5);
    }

    #[test]
    fn bad_shapes_and_points_are_refused() {
        let p = |x: f64, y: f64, z: f64| DVec4::new(x, y, z, 1.0);
        // Degrees (1, 2): three columns.
        let s = RationalSurface::from_bezier_net(vec![
            vec![p(0., 0., 0.), p(0., 1., 0.), p(0., 2., 0.)],
            vec![p(1., 0., 0.), p(1., 1., 0.), p(1., 2., 0.)],
        ])
        .unwrap();
        assert!(matches!(
            Strip::new(&s),
            Err(Error::Unroll(UnrollDefect::Shape {
                degrees: (1, 2),
                columns: 3
            }))
        ));
        // Weights of opposite signs at the two rows: rulings through infinity.
        let s = RationalSurface::from_bezier_net(vec![
            vec![p(0., 0., 0.), -p(0., 1., 0.)],
            vec![p(1., 0., 0.), -p(1., 1., 0.)],
        ])
        .unwrap();
        let strip = Strip::new(&s).unwrap();
        assert!(matches!(
            strip.sample(0, 0.5),
            Err(Error::Unroll(UnrollDefect::RulingAtInfinity { .. }))
        ));
    }
}
