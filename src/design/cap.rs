//! Conical end caps of a connecting developable ([Pottmann & Farin 1995],
//! §6, Fig. 10): where the end tangents of two open curves do not meet,
//! the cone from the end point of the curve that ends first over the rest
//! of the other curve continues the surface, G¹ along the shared generator.
//!
//! [Pottmann & Farin 1995]: https://doi.org/10.1016/0167-8396(94)00031-M

use glam::{DVec3, DVec4};

use crate::design::connect::{
    Candidate, Smoothness, SpanSource, angle_between, foot, plane_normal,
};
use crate::design::hermite_g2::conic_weight;
use crate::{
    BSplineCurve, Conversion, DualBezier, Error, Plane, Point, PointCurve, RationalCurve,
    ToTensorProduct, hermite_g2_cubic,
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
/// use developable::prelude::*;
/// use developable::{CurveEnd, EndCap};
/// use glam::DVec3;
/// // A half circle under a quarter circle on one axis: the quarter ends
/// // first, so a cone from its end point covers the rest of the half circle.
/// let c0 = BSplineCurve::ellipse(DVec3::ZERO, DVec3::X, DVec3::Y).unwrap().segment(0.0, 2.0).unwrap();
/// let c1 = BSplineCurve::ellipse(DVec3::Z, 2.0 * DVec3::X, 2.0 * DVec3::Y).unwrap().segment(0.0, 1.0).unwrap();
/// let mut o = ConnectOptions::new(Smoothness::G1, 1e-9);
/// o.end_caps = true;
/// let c = connect(&c0, &c1, &o).unwrap();
/// let cap: EndCap = c.caps[0];
/// assert_eq!((cap.at, cap.vertex_on), (CurveEnd::End, 1));
/// assert!(cap.vertex.to_cartesian().unwrap().distance(DVec3::new(0.0, 2.0, 1.0)) < 1e-12);
/// assert!(c.surface.point(1.5, 1.0).unwrap().distance(DVec3::new(0.0, 2.0, 1.0)) < 1e-12);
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
}

impl SpanSource for CapSource<'_> {
    fn continuity(&self) -> Smoothness {
        self.continuity
    }

    fn samples(&self) -> usize {
        self.samples
    }

    fn candidate(&self, a: f64, b: f64) -> Result<Candidate, Error> {
        let (ca, cb) = (self.cone(a)?, self.cone(b)?);
        // The cone's vertex (its line of regression) is the cap's boundary
        // row in α or β: on the edge of the patch, not inside it, but the
        // cuspidal-edge test cannot tell at the rounding floor.
        let conversion = Conversion {
            allow_cuspidal_edge: true,
            ..Conversion::default()
        };
        let (alpha, beta) = (self.alpha, self.beta);
        let patch = match self.continuity {
            Smoothness::G2 => {
                hermite_g2_cubic(&ca, &cb)?.to_tensor_product_with(alpha, beta, &conversion)?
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
                )?
            }
        };
        Candidate::new(patch, (a, b, self.param(a), self.param(b)))
    }

    /// The covered row against its curve; the vertex row against the vertex.
    fn row_error(&self, c: &Candidate, s: f64, j: usize, both: bool) -> Result<f64, Error> {
        let x = c.rows[j].point(s)?;
        if j != self.row {
            return Ok((x - self.vertex).length());
        }
        let (_, _, pa, pb) = c.range;
        let guess = pa + s * (pb - pa);
        let (_, d) = foot(self.curve, x, guess, pa.min(pb), pa.max(pb), self.periodic)?;
        Ok(if both {
            let y = self.curve.point(self.wrap(guess))?;
            d.max(foot(&c.rows[j], y, s, 0.0, 1.0, false)?.1)
        } else {
            d
        })
    }

    /// Against the cone's tangent plane through the foot point's tangent.
    fn angle_error(&self, c: &Candidate, s: f64) -> Result<f64, Error> {
        let (_, _, pa, pb) = c.range;
        let [x0, r0, ..] = c.rows[0].cartesian_derivatives(s)?;
        let [x1, r1, ..] = c.rows[1].cartesian_derivatives(s)?;
        let x = if self.row == 0 { x0 } else { x1 };
        let (f, _) = foot(
            self.curve,
            x,
            pa + s * (pb - pa),
            pa.min(pb),
            pa.max(pb),
            self.periodic,
        )?;
        let [p, t, ..] = self.curve.cartesian_derivatives(f)?;
        let exact = t.cross(p - self.vertex);
        Ok(angle_between(plane_normal(x1 - x0, r0, r1), exact))
    }
}
