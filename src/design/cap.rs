//! Conical end caps of a connecting developable ([Pottmann & Farin 1995],
//! §6, Fig. 10): where the end tangents of two open curves do not meet,
//! the cone from the end point of the curve that ends first over the rest
//! of the other curve continues the surface, G¹ along the shared generator.
//!
//! [Pottmann & Farin 1995]: https://doi.org/10.1016/0167-8396(94)00031-M

use glam::{DVec3, DVec4};

use crate::design::connect::{Smoothness, Span, SpanSource, angle_between, foot, refine_max};
use crate::design::hermite_g2::conic_weight;
use crate::{
    BSplineCurve, Conversion, DualBezier, Error, Plane, Point, PointCurve, RationalCurve,
    RationalSurface, ToTensorProduct, hermite_g2_cubic,
};

/// Which end of C₀ a cap continues.
///
/// ```
/// use developable::CurveEnd;
/// assert_ne!(CurveEnd::Start, CurveEnd::End);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CurveEnd {
    /// Before C₀'s start (the surface's first span).
    Start,
    /// After C₀'s end (the surface's last span).
    End,
}

/// A conical end cap of a [`connect`](crate::connect) result: the cone with
/// its vertex at the end point of the curve that ends first, over the rest
/// of the other curve.
///
/// ```text
/// S(t, u) on the cone V ∨ C(s(t)),   s(t) = s₀ + σ·(t − t₀),  σ = ±1
/// ```
///
/// ```
/// use developable::{CurveEnd, EndCap};
/// fn at(cap: &EndCap) -> CurveEnd { cap.at }
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EndCap {
    /// Which end of C₀.
    pub at: CurveEnd,
    /// The vertex (an end point of C₀ or of C₁).
    pub vertex: Point,
    /// The curve the vertex lies on (0: C₀, the cap covers the rest of C₁;
    /// 1: C₁, the cap covers the rest of C₀).
    pub vertex_on: usize,
    /// The parameter interval of the covered curve.
    pub covered: (f64, f64),
    /// The cap's interval of the surface's parameter t.
    pub t_range: (f64, f64),
}

/// The spans of one cap: the cone from `vertex` over `curve`, whose
/// parameter is s(t) = s₀ + σ·(t − t₀) on the cap's t-interval.
pub(super) struct CapSource<'a> {
    pub(super) curve: &'a BSplineCurve,
    /// 0: the covered curve is C₀ (row u = 0), 1: C₁ (row u = 1).
    pub(super) row: usize,
    pub(super) vertex: DVec3,
    pub(super) t0: f64,
    pub(super) s0: f64,
    pub(super) sigma: f64,
    pub(super) periodic: bool,
    pub(super) alpha: Plane,
    pub(super) beta: Plane,
    pub(super) continuity: Smoothness,
    pub(super) samples: usize,
}

impl CapSource<'_> {
    fn param(&self, t: f64) -> f64 {
        self.s0 + self.sigma * (t - self.t0)
    }

    fn wrap(&self, s: f64) -> f64 {
        let (a, b) = self.curve.domain();
        if self.periodic {
            a + (s - a).rem_euclid(b - a)
        } else {
            s.clamp(a, b)
        }
    }

    /// The cone's osculating dual conic at t: τ = (n, −n·V), n = C′ × (C − V),
    /// τ′ = σ·(n′, −n′·V), n′ = C″ × (C − V), τ″ = (n″, −n″·V),
    /// n″ = C‴ × (C − V) + C″ × C′.
    fn cone(&self, t: f64) -> Result<DualBezier, Error> {
        let [c, d1, d2, d3] = self.curve.cartesian_derivatives(self.wrap(self.param(t)))?;
        let r = c - self.vertex;
        let (n, n1, n2) = (d1.cross(r), d2.cross(r), d3.cross(r) + d2.cross(d1));
        let plane = |m: DVec3| DVec4::from((m, -m.dot(self.vertex)));
        let (v, v1, v2) = (plane(n), self.sigma * plane(n1), plane(n2));
        DualBezier::new(vec![v, v + v1 / 2.0, v + v1 + v2 / 2.0])
    }

    /// Row, curve and tangent-plane errors at local s of a cap patch.
    fn sample(
        &self,
        rows: &[BSplineCurve; 2],
        s: f64,
        a: f64,
        b: f64,
    ) -> Result<([f64; 2], f64), Error> {
        let (pa, pb) = (self.param(a), self.param(b));
        let guess = pa + s * (pb - pa);
        let x = rows[self.row].point(s)?;
        let (f, d) = foot(self.curve, x, guess, pa.min(pb), pa.max(pb), self.periodic)?;
        let (_, e) = foot(
            &rows[self.row],
            self.curve.point(self.wrap(guess))?,
            s,
            0.0,
            1.0,
            false,
        )?;
        let v = (rows[1 - self.row].point(s)? - self.vertex).length();
        let [c, c1, ..] = self.curve.cartesian_derivatives(f)?;
        let exact = c1.cross(c - self.vertex);
        let [_, r1, ..] = rows[self.row].cartesian_derivatives(s)?;
        let n = r1.cross(x - self.vertex);
        let mut out = [0.0; 2];
        out[self.row] = d.max(e);
        out[1 - self.row] = v;
        Ok((out, angle_between(n, exact)))
    }
}

impl SpanSource for CapSource<'_> {
    fn continuity(&self) -> Smoothness {
        self.continuity
    }

    fn patch(&self, a: f64, b: f64) -> Result<RationalSurface, Error> {
        let (ca, cb) = (self.cone(a)?, self.cone(b)?);
        // The cone's vertex (its line of regression) is the cap's boundary
        // row in α or β: on the edge of the patch, not inside it, but the
        // cuspidal-edge test cannot tell at the rounding floor.
        let conversion = Conversion {
            allow_cuspidal_edge: true,
            ..Conversion::default()
        };
        let (alpha, beta) = (self.alpha, self.beta);
        match self.continuity {
            Smoothness::G2 => {
                hermite_g2_cubic(&ca, &cb)?.to_tensor_product_with(alpha, beta, &conversion)
            }
            Smoothness::G1 => {
                let (m, w) = conic_weight(&ca, &cb)?.ok_or(Error::G2Hermite(
                    crate::G2HermiteDefect::RegressionOnGenerator { end: 0 },
                ))?;
                let (t0, t1) = (ca.control_vectors()[0], cb.control_vectors()[0]);
                DualBezier::new(vec![t0, w * m, t1])?.to_tensor_product_with(
                    alpha,
                    beta,
                    &conversion,
                )
            }
        }
    }

    fn screen(&self, patch: &RationalSurface, a: f64, b: f64, limit: f64) -> Result<f64, Error> {
        let rows = [patch.column_curve(0)?, patch.column_curve(1)?];
        let mut worst = 0.0f64;
        for k in [4, 2, 6, 1, 3, 5, 7] {
            let (d, _) = self.sample(&rows, k as f64 / 8.0, a, b)?;
            worst = worst.max(d[0]).max(d[1]);
            if worst > limit {
                break;
            }
        }
        Ok(worst)
    }

    fn span_of(&self, patch: RationalSurface, a: f64, b: f64) -> Result<Span, Error> {
        let rows = [patch.column_curve(0)?, patch.column_curve(1)?];
        let n = self.samples;
        let mut dist = [vec![0.0; n + 1], vec![0.0; n + 1]];
        let mut ang = vec![0.0; n + 1];
        for k in 1..n {
            let (d, g) = self.sample(&rows, k as f64 / n as f64, a, b)?;
            dist[0][k] = d[0];
            dist[1][k] = d[1];
            ang[k] = g;
        }
        let mut distance = [0.0; 2];
        for (j, d) in dist.iter().enumerate() {
            distance[j] = refine_max(d, |s| Ok(self.sample(&rows, s, a, b)?.0[j]))?;
        }
        let angle = refine_max(&ang, |s| Ok(self.sample(&rows, s, a, b)?.1))?;
        Ok(Span {
            a,
            b,
            patch,
            distance,
            angle,
        })
    }
}
