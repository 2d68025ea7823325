//! The development of a developable (p, 1) patch: the integration of the
//! flat ruling directions and the flat base curve, and the flat map
//! ([Pottmann & Farin 1995], Remark 6.2; [notes](crate::math) §7).
//!
//! [Pottmann & Farin 1995]: https://doi.org/10.1016/0167-8396(94)00031-M

use glam::{DVec2, DVec3};

use super::UnrollOptions;
use super::quadrature::{STAGES, rule};
use super::strip::{Sample, Strip};
use crate::error::UnrollDefect;
use crate::{Edge, Error, Parameter, RationalSurface};

/// The sine of the angle between the one-sided tangent planes at a break
/// above which the break is a crease (a fold of the pattern).
const CREASE_SINE: f64 = 1e-9;

/// The deepest bisection of a span by the integration (2⁻⁴⁰ of the span).
const MAX_DEPTH: usize = 40;

/// The rounding floor of a step's error estimate, as a multiple of the
/// rounding of the increments it compares and of the integrands (see
/// [`Step::noise`]): a step whose halves agree to it is accepted, since
/// bisecting cannot do better (near rows that almost meet, φ′ =
/// det(e, D′, n)/|D| loses digits to the difference D′ = B′ − A′).
const ROUNDING: f64 = 64.0;

/// The most strip evaluations one integration may take.
const MAX_EVALUATIONS: usize = 200_000;

/// Where a patch reaches its line of regression: the rulings with
/// parameters in [`start`, `end`] (integration nodes; `start` = `end` for a
/// single node) have their point of regression on the segment between the
/// rows, u ∈ [u₀, u₁] ([notes](crate::math) §7: with a, b the components
/// of `A′ × D` and `B′ × D` along the normal, the point of regression is at
/// σ = a/(a − b), inside the ruling when a·b ≤ 0).
///
/// ```text
/// σ* = a / (a − b) ∈ [0, 1],   a = (A′ × D)·n,   b = (B′ × D)·n
/// ```
///
/// ```
/// use developable::prelude::*;
/// use developable::{RegressionContact, UnrollOptions, unroll};
/// use glam::DVec4;
/// // The tangent surface of the twisted cubic c(t) = (t, t², t³), rows
/// // c(t) − c′(t)/2 and c(t) + c′(t)/2: every ruling passes through c(t).
/// let row = |t: f64, h: f64| DVec4::new(t + h, t * t + 2.0 * h * t, t * t * t + 3.0 * h * t * t, 1.0);
/// let knots = KnotVector::clamped_uniform(1, 9).unwrap();
/// let rows = (0..9).map(|i| { let t = 0.2 + 0.1 * i as f64; vec![row(t, -0.5), row(t, 0.5)] }).collect();
/// // (Chords of the rows: a ruled surface, not developable; best effort.)
/// let s = RationalSurface::new(knots, KnotVector::bezier(1).unwrap(), rows).unwrap();
/// let options = UnrollOptions { refuse_regression: false, best_effort: true, ..UnrollOptions::new() };
/// let pattern = unroll(&s, &options).unwrap();
/// let contacts: &[RegressionContact] = pattern.regression_contacts();
/// assert!(!contacts.is_empty() && contacts[0].start <= contacts[0].end);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RegressionContact {
    /// The first integration node of the run whose ruling reaches the line
    /// of regression.
    pub start: f64,
    /// The last such node of the run.
    pub end: f64,
}

/// A stored point of the integration: the state (φ, c) at t, the span it
/// starts, and the oriented normal that continues from it.
#[derive(Clone, Copy, Debug)]
pub(super) struct Node {
    pub(super) t: f64,
    pub(super) span: usize,
    pub(super) phi: f64,
    pub(super) point: DVec2,
    pub(super) normal: DVec3,
}

/// One Gauss collocation step in the local frame (φ = 0, c = 0 at its
/// start): the increments of φ and c, the oriented normal at its last node
/// and, per node, the local u of a point of regression on the ruling.
struct Step {
    /// The rounding of the step's φ increment from its integrand,
    /// h·Σ bⱼ·ε·(|A′| + |B′|)/|D| (relative to the part size: its rounding
    /// of c is that times the size).
    noise: f64,
    dphi: f64,
    da: DVec2,
    normal: DVec3,
    contact: [Option<f64>; STAGES],
}

/// The state of the flat map at one parameter t.
#[derive(Clone, Copy, Debug)]
pub(super) struct State {
    pub(super) phi: f64,
    pub(super) point: DVec2,
    pub(super) sample: Sample,
    pub(super) normal: DVec3,
}

/// The development of a developable patch: the flat map of its parameter
/// rectangle [t₀, t₁] × [u₀, u₁] onto the plane, an isometry
/// ([Pottmann & Farin 1995], Remark 6.2; [notes](crate::math) §7):
///
/// ```text
/// P(t, u) = c(t) + σ(t, u)·|D(t)|·(cos φ(t), sin φ(t)),   D = B − A,  σ = λ·w_B/((1 − λ)·w_A + λ·w_B)
/// φ′ = det(e, D′, n)/|D|,   c′ = R(φ)·(A′·e, A′·f),   e = D/|D|,  f = n × e
/// c(t₀) = 0,  φ(t₀) = 0
/// ```
///
/// with A, B the rows u₀, u₁, λ = (u − u₀)/(u₁ − u₀) and n the unit
/// tangent-plane normal: the flat rulings turn as the rulings do within
/// the tangent plane, and the base row keeps its speed and its angle with
/// each ruling. The first ruling lies on the positive x-axis from the
/// origin; the map keeps the orientation of (t, u), so the outline runs
/// counter-clockwise. Built by [`unroll`].
///
/// ```
/// use developable::{unroll, RationalSurface, UnrollOptions};
/// use glam::{DVec2, DVec4};
/// // A quarter of the cylinder of radius 2 and height 3: a π × 3 rectangle.
/// let w = std::f64::consts::FRAC_1_SQRT_2;
/// let col = |x: f64, y: f64, c: f64| vec![DVec4::new(c * x, c * y, 0.0, c), DVec4::new(c * x, c * y, 3.0 * c, c)];
/// let s = RationalSurface::from_bezier_net(vec![col(2.0, 0.0, 1.0), col(2.0, 2.0, w), col(0.0, 2.0, 1.0)]).unwrap();
/// let pattern = unroll(&s, &UnrollOptions::new()).unwrap();
/// let corner = pattern.map(1.0, 1.0).unwrap();
/// assert!((corner - DVec2::new(3.0, -std::f64::consts::PI)).length() < 1e-13);
/// ```
///
/// [Pottmann & Farin 1995]: https://doi.org/10.1016/0167-8396(94)00031-M
pub struct FlatPattern {
    pub(super) surface: RationalSurface,
    pub(super) strip: Strip,
    pub(super) nodes: Vec<Node>,
    pub(super) creases: Vec<f64>,
    pub(super) contacts: Vec<RegressionContact>,
    pub(super) defect: f64,
    pub(super) options: UnrollOptions,
    pub(super) evaluations: usize,
}

impl std::fmt::Debug for FlatPattern {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("FlatPattern")
            .field("domain_t", &self.surface.domain_t())
            .field("domain_u", &self.surface.domain_u())
            .field("nodes", &self.nodes.len())
            .field("creases", &self.creases)
            .field("contacts", &self.contacts)
            .field("defect", &self.defect)
            .finish_non_exhaustive()
    }
}

/// Unrolls a developable (p, 1) patch into the plane ([Pottmann & Farin
/// 1995], Remark 6.2: the developed boundaries are in general not
/// rational, so they are integrated; [notes](crate::math) §7). Along the
/// row u₀ the flat ruling direction φ and the flat base point c are
/// integrated span by span,
///
/// ```text
/// φ′ = det(e, D′, n)/|D|,   c′ = R(φ)·(A′·e, A′·f)        (e = D/|D|, f = n × e, D = B − A)
/// ```
///
/// by Gauss collocation (the 8-stage Gauss–Legendre Runge–Kutta method,
/// order 16) on steps bisected until one step and its two halves agree to
/// `tolerance`·size·max(h/(t₁ − t₀), 1/64) (the halves are kept). Each
/// ruling keeps its length and direction in the flat frame, so the row u₁
/// and every point follow ([`FlatPattern::map`]). φ and c are continuous
/// across the knots; at a crease (a break where the one-sided tangent
/// planes differ, sine above 1e-9, or where the surface folds back onto
/// itself) the normal on each side is oriented like the parametric normal
/// `S_t × S_u`, so the two sides unfold to opposite sides of the crease
/// ruling: the pattern is one connected piece, and the map keeps the
/// orientation of (t, u) wherever the point of regression is off the
/// ruling (where it is on it, the normal is continued from the previous
/// ruling). A closed surface is cut along its seam ruling t₀ = t₁.
/// A row that is a single point (a cone's apex) maps to one point.
///
/// Input: a [`RationalSurface`] of degrees (p, 1) with two control columns
/// (the rows u₀, u₁; any conversion of a dual Bézier or B-spline curve, any
/// such NURBS). Errors (all [`Error::Unroll`] unless noted):
/// [`UnrollDefect::Shape`] for another shape; [`UnrollDefect::NotDevelopable`]
/// when the scale-free defect δ̃ of
/// [`RationalSurface::is_developable`] exceeds
/// `developability_tolerance` (unless `best_effort`);
/// [`UnrollDefect::ReachesRegression`] for a ruling whose point of
/// regression lies at u ∈ [u₀, u₁] (unless `refuse_regression` is off);
/// [`UnrollDefect::RulingAtInfinity`], [`UnrollDefect::RulingCollapsed`]
/// (also where the rows cross between samples: the patch pinches),
/// [`UnrollDefect::NoTangentPlane`], [`UnrollDefect::Disconnected`],
/// [`UnrollDefect::IntegrationStalled`] (a step 2⁻⁴⁰ of its span long
/// still off by more than `tolerance`·size) for degenerate data; and
/// [`Error::InvalidArgument`] for bad options.
///
/// ```
/// use developable::{unroll, Edge, RationalSurface, UnrollOptions};
/// use glam::DVec4;
/// // A quarter cylinder of radius 2, height 3: its flat base row is a
/// // straight segment of length π (the quarter circle's arc length).
/// let w = std::f64::consts::FRAC_1_SQRT_2;
/// let col = |x: f64, y: f64, c: f64| vec![DVec4::new(c * x, c * y, 0.0, c), DVec4::new(c * x, c * y, 3.0 * c, c)];
/// let s = RationalSurface::from_bezier_net(vec![col(2.0, 0.0, 1.0), col(2.0, 2.0, w), col(0.0, 2.0, 1.0)]).unwrap();
/// let pattern = unroll(&s, &UnrollOptions::new()).unwrap();
/// let end = pattern.map(1.0, 0.0).unwrap();
/// assert!((end.length() - std::f64::consts::PI).abs() < 1e-13 && end.x.abs() < 1e-13);
/// // A twisted patch is refused.
/// let mut rows = s.rows();
/// rows[2][1].x += 0.1;
/// let twisted = RationalSurface::from_bezier_net(rows).unwrap();
/// assert!(unroll(&twisted, &UnrollOptions::new()).is_err());
/// ```
///
/// [Pottmann & Farin 1995]: https://doi.org/10.1016/0167-8396(94)00031-M
pub fn unroll(surface: &RationalSurface, options: &UnrollOptions) -> Result<FlatPattern, Error> {
    options.check()?;
    let strip = Strip::new(surface)?;
    let defect = surface.unit_size_defect()?;
    if !(defect <= options.developability_tolerance) && !options.best_effort {
        return Err(Error::Unroll(UnrollDefect::NotDevelopable {
            defect,
            tolerance: options.developability_tolerance,
        }));
    }
    let mut builder = Builder {
        strip: &strip,
        options,
        total: surface.domain_t().1 - surface.domain_t().0,
        phi: 0.0,
        point: DVec2::ZERO,
        nodes: Vec::new(),
        creases: Vec::new(),
        contacts: Vec::new(),
        run: None,
        evaluations: 0,
    };
    builder.run()?;
    let Builder {
        nodes,
        creases,
        mut contacts,
        run,
        evaluations,
        ..
    } = builder;
    if let Some((start, end)) = run {
        contacts.push(RegressionContact { start, end });
    }
    Ok(FlatPattern {
        surface: surface.clone(),
        strip,
        nodes,
        creases,
        contacts,
        defect,
        options: *options,
        evaluations,
    })
}

/// The integration of [`unroll`], span by span, left to right.
struct Builder<'a> {
    strip: &'a Strip,
    options: &'a UnrollOptions,
    total: f64,
    phi: f64,
    point: DVec2,
    nodes: Vec<Node>,
    creases: Vec<f64>,
    contacts: Vec<RegressionContact>,
    run: Option<(f64, f64)>,
    evaluations: usize,
}

impl Builder<'_> {
    fn run(&mut self) -> Result<(), Error> {
        let strip = self.strip;
        let mut chain: Option<DVec3> = None;
        for k in 0..strip.spans.len() {
            let start = strip.sample(k, strip.spans[k].start)?;
            let normal = match chain {
                None => start.start_normal(start.parametric_normal()),
                Some(chain) => {
                    let before = strip.sample(k - 1, strip.spans[k - 1].end)?;
                    let n_before = before.oriented_normal(chain);
                    let n = start.start_normal(n_before);
                    if n_before.cross(n).length() > CREASE_SINE || n_before.dot(n) < 0.0 {
                        self.creases.push(strip.spans[k].start);
                    }
                    n
                }
            };
            self.evaluations += 2;
            chain = Some(self.span(k, normal)?);
        }
        let last = strip.spans.len() - 1;
        self.nodes.push(Node {
            t: strip.spans[last].end,
            span: last,
            phi: self.phi,
            point: self.point,
            normal: chain.unwrap_or(DVec3::Z),
        });
        Ok(())
    }

    /// Integrates span k from the oriented normal at its start; returns the
    /// oriented normal at its end.
    fn span(&mut self, k: usize, normal: DVec3) -> Result<DVec3, Error> {
        let (a, b) = (self.strip.spans[k].start, self.strip.spans[k].end);
        let coarse = step(self.strip, k, a, b - a, normal)?;
        self.evaluations += STAGES;
        self.refine(k, a, b, &coarse, normal, 0)
    }

    fn refine(
        &mut self,
        k: usize,
        a: f64,
        b: f64,
        coarse: &Step,
        normal: DVec3,
        depth: usize,
    ) -> Result<DVec3, Error> {
        let m = 0.5 * (a + b);
        let left = step(self.strip, k, a, m - a, normal)?;
        let right = step(self.strip, k, m, b - m, left.normal)?;
        self.evaluations += 2 * STAGES;
        let dphi = left.dphi + right.dphi;
        let da = left.da + DVec2::from_angle(left.dphi).rotate(right.da);
        let size = self.strip.size;
        let estimate = (da - coarse.da).length() + size * (dphi - coarse.dphi).abs();
        let rounding = (da.length() + size * dphi.abs()) * f64::EPSILON
            + size * (coarse.noise + left.noise + right.noise);
        let threshold = (self.options.tolerance * size * ((b - a) / self.total).max(1.0 / 64.0))
            .max(ROUNDING * rounding);
        if self.evaluations > MAX_EVALUATIONS {
            return Err(self.stalled(k, a, b, estimate));
        }
        if estimate <= threshold || depth >= MAX_DEPTH || !(m > a && b > m) {
            // At the deepest bisection a step is still kept when its error
            // is within the whole tolerance (a discontinuity of a rounding-
            // sized integrand); beyond that the integration has failed.
            let whole = self.options.tolerance * size;
            if !(estimate <= threshold.max(whole)) && !self.options.best_effort {
                return Err(self.stalled(k, a, b, estimate));
            }
            self.accept(k, a, m, &left, normal)?;
            self.accept(k, m, b, &right, left.normal)?;
            return Ok(right.normal);
        }
        let middle = self.refine(k, a, m, &left, normal, depth + 1)?;
        self.refine(k, m, b, &right, middle, depth + 1)
    }

    /// The error of a step [a, b] that cannot reach the tolerance:
    /// [`UnrollDefect::RulingCollapsed`] when the ruling reverses over it
    /// (D(a)·D(b) < 0: the rows cross, the patch pinches to a point
    /// between two samples), [`UnrollDefect::IntegrationStalled`] otherwise.
    fn stalled(&self, k: usize, a: f64, b: f64, estimate: f64) -> Error {
        let reversed = match (self.strip.sample(k, a), self.strip.sample(k, b)) {
            (Ok(x), Ok(y)) => x.d.dot(y.d) < 0.0,
            _ => false,
        };
        Error::Unroll(if reversed {
            UnrollDefect::RulingCollapsed { t: 0.5 * (a + b) }
        } else {
            UnrollDefect::IntegrationStalled {
                t: a,
                estimate: estimate / self.strip.size,
            }
        })
    }

    /// Stores the node at a, checks and records the step's contacts,
    /// advances the state over [a, b].
    fn accept(
        &mut self,
        k: usize,
        a: f64,
        b: f64,
        step: &Step,
        normal: DVec3,
    ) -> Result<(), Error> {
        self.nodes.push(Node {
            t: a,
            span: k,
            phi: self.phi,
            point: self.point,
            normal,
        });
        let (u0, u1) = self.strip.u_domain;
        for (c, contact) in rule().nodes.iter().zip(&step.contact) {
            let t = a + c * (b - a);
            match contact {
                Some(lambda) => {
                    if self.options.refuse_regression {
                        return Err(Error::Unroll(UnrollDefect::ReachesRegression {
                            t,
                            u: u0 + lambda * (u1 - u0),
                        }));
                    }
                    self.run = Some(self.run.map_or((t, t), |(s, _)| (s, t)));
                }
                None => {
                    if let Some((start, end)) = self.run.take() {
                        self.contacts.push(RegressionContact { start, end });
                    }
                }
            }
        }
        self.point += DVec2::from_angle(self.phi).rotate(step.da);
        self.phi += step.dphi;
        Ok(())
    }
}

/// One 8-stage Gauss collocation step over [t₀, t₀ + h] on span k, from
/// the oriented normal `normal` (each node's normal oriented like the
/// previous one's): with cⱼ, bⱼ, aⱼₖ of the Gauss–Legendre rule,
///
/// ```text
/// Φⱼ = h Σₖ aⱼₖ φ′(τₖ),   Δφ = h Σⱼ bⱼ φ′(τⱼ),   Δc = h Σⱼ bⱼ R(Φⱼ)·g(τⱼ)
/// ```
fn step(strip: &Strip, k: usize, t0: f64, h: f64, normal: DVec3) -> Result<Step, Error> {
    let r = rule();
    let mut n = normal;
    let mut turning = [0.0; STAGES];
    let mut velocity = [DVec2::ZERO; STAGES];
    let mut contact = [None; STAGES];
    let mut noise = 0.0;
    let mut previous: Option<DVec3> = None;
    for j in 0..STAGES {
        let t = t0 + r.nodes[j] * h;
        let s = strip.sample(k, t)?;
        // A ruling that reverses between neighbouring nodes while short
        // (below 1e-3 of the size): the rows cross, the patch pinches.
        if let Some(d) = previous
            && d.dot(s.d) < 0.0
            && d.length().min(s.d.length()) < 1e-3 * strip.size
        {
            return Err(Error::Unroll(UnrollDefect::RulingCollapsed { t }));
        }
        previous = Some(s.d);
        noise += r.weights[j] * s.conditioning();
        n = s.oriented_normal(n);
        let f = s.frame(n);
        turning[j] = f.turning;
        velocity[j] = f.velocity;
        contact[j] = s.regression(n, strip.apex);
    }
    let mut dphi = 0.0;
    let mut da = DVec2::ZERO;
    for j in 0..STAGES {
        let phi: f64 = (0..STAGES)
            .map(|m| r.collocation[j][m] * turning[m])
            .sum::<f64>()
            * h;
        da += r.weights[j] * DVec2::from_angle(phi).rotate(velocity[j]);
        dphi += r.weights[j] * turning[j];
    }
    Ok(Step {
        noise: h.abs() * noise * f64::EPSILON,
        dphi: h * dphi,
        da: h * da,
        normal: n,
        contact,
    })
}

impl FlatPattern {
    /// The state (φ, c, the strip and the oriented normal) at t: one
    /// collocation step from the stored node at or before t.
    pub(super) fn state_at(&self, t: f64) -> Result<State, Error> {
        let (t0, t1) = self.surface.domain_t();
        if !(t >= t0 && t <= t1) {
            return Err(Error::ParameterOutOfDomain {
                parameter: Parameter::T,
                value: t,
                start: t0,
                end: t1,
            });
        }
        let i = self.nodes.partition_point(|n| n.t <= t).saturating_sub(1);
        let node = self.nodes[i];
        let (phi, point, normal) = if t > node.t {
            let s = step(&self.strip, node.span, node.t, t - node.t, node.normal)?;
            (
                node.phi + s.dphi,
                node.point + DVec2::from_angle(node.phi).rotate(s.da),
                s.normal,
            )
        } else {
            (node.phi, node.point, node.normal)
        };
        let sample = self.strip.sample(node.span, t)?;
        Ok(State {
            phi,
            point,
            normal: sample.oriented_normal(normal),
            sample,
        })
    }

    /// The local u-parameter λ ∈ [0, 1] of u, or the domain error.
    fn lambda(&self, u: f64) -> Result<f64, Error> {
        let (u0, u1) = self.surface.domain_u();
        if !(u >= u0 && u <= u1) {
            return Err(Error::ParameterOutOfDomain {
                parameter: Parameter::U,
                value: u,
                start: u0,
                end: u1,
            });
        }
        Ok((u - u0) / (u1 - u0))
    }

    /// The image P(t, u) of the surface point S(t, u) in the plane, exact
    /// to the integration tolerance (one collocation step from the stored
    /// node at or before t, never longer than an accepted step; no
    /// allocation):
    ///
    /// ```text
    /// P(t, u) = c(t) + σ(t, u)·|D(t)|·(cos φ(t), sin φ(t))
    /// ```
    ///
    /// ([notes](crate::math) §7, Remark 6.2). Errors
    /// ([`Error::ParameterOutOfDomain`]) for t or u outside the domain.
    ///
    /// ```
    /// use developable::{unroll, RationalSurface, UnrollOptions};
    /// use glam::DVec4;
    /// let w = std::f64::consts::FRAC_1_SQRT_2;
    /// let col = |x: f64, y: f64, c: f64| vec![DVec4::new(c * x, c * y, 0.0, c), DVec4::new(c * x, c * y, 3.0 * c, c)];
    /// let s = RationalSurface::from_bezier_net(vec![col(2.0, 0.0, 1.0), col(2.0, 2.0, w), col(0.0, 2.0, 1.0)]).unwrap();
    /// let pattern = unroll(&s, &UnrollOptions::new()).unwrap();
    /// // Distances across a ruling are kept: |P(t, 1) − P(t, 0)| = 3.
    /// let (p, q) = (pattern.map(0.4, 0.0).unwrap(), pattern.map(0.4, 1.0).unwrap());
    /// assert!(((q - p).length() - 3.0).abs() < 1e-14);
    /// assert!(pattern.map(1.5, 0.0).is_err());
    /// ```
    pub fn map(&self, t: f64, u: f64) -> Result<DVec2, Error> {
        let lambda = self.lambda(u)?;
        let state = self.state_at(t)?;
        let sigma = state.sample.sigma(lambda);
        Ok(state.point + sigma * state.sample.d.length() * DVec2::from_angle(state.phi))
    }

    /// The image of a row (0: u₀, 1: u₁) at t and its t-derivative, from
    /// the flat frame: with ε = (cos φ, sin φ) and ε⊥ its left normal,
    ///
    /// ```text
    /// row 0:  P = c,          P_t = R(φ)·g
    /// row 1:  P = c + L·ε,    P_t = R(φ)·g + L′·ε + L·φ′·ε⊥
    /// ```
    pub(super) fn edge_jet(&self, t: f64, row: usize) -> Result<(DVec2, DVec2, DVec2), Error> {
        let state = self.state_at(t)?;
        let f = state.sample.frame(state.normal);
        let rot = DVec2::from_angle(state.phi);
        let (p, p_t) = if row == 0 {
            (state.point, rot.rotate(f.velocity))
        } else {
            (
                state.point + f.length * rot,
                rot.rotate(f.velocity) + f.length_t * rot + f.length * f.turning * rot.perp(),
            )
        };
        Ok((p, p_t, rot))
    }

    /// The polyline of one boundary curve, every vertex on the exact flat
    /// boundary ([`FlatPattern::map`]) and each chord within
    /// `chord_tolerance`·size of the curve (checked at its midpoint and
    /// quarter points; each stored integration interval is bisected until
    /// then): `UStart`, `UEnd` run with increasing t, `TStart`, `TEnd` (the
    /// flat images of the first and last rulings, straight) with
    /// increasing u. An apex row is one point.
    ///
    /// ```text
    /// UStart: t ↦ P(t, u₀)   TEnd: u ↦ P(t₁, u)   UEnd: t ↦ P(t, u₁)   TStart: u ↦ P(t₀, u)
    /// ```
    ///
    /// ([notes](crate::math) §7.) Errors as [`FlatPattern::map`] (only for
    /// evaluation failures of the surface).
    ///
    /// ```
    /// use developable::{unroll, Edge, RationalSurface, UnrollOptions};
    /// use glam::DVec4;
    /// let w = std::f64::consts::FRAC_1_SQRT_2;
    /// let col = |x: f64, y: f64, c: f64| vec![DVec4::new(c * x, c * y, 0.0, c), DVec4::new(c * x, c * y, 3.0 * c, c)];
    /// let s = RationalSurface::from_bezier_net(vec![col(2.0, 0.0, 1.0), col(2.0, 2.0, w), col(0.0, 2.0, 1.0)]).unwrap();
    /// let pattern = unroll(&s, &UnrollOptions::new()).unwrap();
    /// // The developed base circle is straight: a chord sum of length π.
    /// let line = pattern.boundary(Edge::UStart).unwrap();
    /// let length: f64 = line.windows(2).map(|w| (w[1] - w[0]).length()).sum();
    /// assert!((length - std::f64::consts::PI).abs() < 1e-13);
    /// assert_eq!(pattern.boundary(Edge::TEnd).unwrap().len(), 2);
    /// ```
    pub fn boundary(&self, edge: Edge) -> Result<Vec<glam::DVec2>, Error> {
        let (t0, t1) = self.surface.domain_t();
        let (u0, u1) = self.surface.domain_u();
        let u = match edge {
            Edge::TStart => return Ok(vec![self.map(t0, u0)?, self.map(t0, u1)?]),
            Edge::TEnd => return Ok(vec![self.map(t1, u0)?, self.map(t1, u1)?]),
            Edge::UStart => u0,
            Edge::UEnd => u1,
        };
        if self.strip.apex[usize::from(edge == Edge::UEnd)] {
            return Ok(vec![self.map(t0, u)?]);
        }
        let tolerance = self.options.chord_tolerance * self.strip.size;
        let mut out = vec![self.map(t0, u)?];
        for w in self.nodes.windows(2) {
            let (ta, tb) = (w[0].t, w[1].t);
            let (pa, pb) = (*out.last().unwrap_or(&DVec2::ZERO), self.map(tb, u)?);
            let tm = 0.5 * (ta + tb);
            let pm = self.map(tm, u)?;
            self.chords(u, [ta, tm, tb], [pa, pm, pb], tolerance, 0, &mut out)?;
        }
        out.dedup();
        Ok(out)
    }

    /// Appends the vertices after `p[0]` of the polyline of [t₀, t₂] (t₁
    /// its midpoint), bisecting until the midpoint and the quarter points
    /// are within `tolerance` of the chord.
    fn chords(
        &self,
        u: f64,
        t: [f64; 3],
        p: [DVec2; 3],
        tolerance: f64,
        depth: usize,
        out: &mut Vec<DVec2>,
    ) -> Result<(), Error> {
        let (tq, tr) = (0.5 * (t[0] + t[1]), 0.5 * (t[1] + t[2]));
        let (q, r) = (self.map(tq, u)?, self.map(tr, u)?);
        let flat = [p[1], q, r]
            .iter()
            .all(|x| segment_distance(*x, p[0], p[2]) <= tolerance);
        if flat || depth >= MAX_DEPTH || !(tq > t[0] && tr < t[2]) {
            out.push(p[2]);
            return Ok(());
        }
        self.chords(
            u,
            [t[0], tq, t[1]],
            [p[0], q, p[1]],
            tolerance,
            depth + 1,
            out,
        )?;
        self.chords(
            u,
            [t[1], tr, t[2]],
            [p[1], r, p[2]],
            tolerance,
            depth + 1,
            out,
        )
    }

    /// The closed outline, counter-clockwise (the orientation of (t, u)):
    /// the polylines of [`FlatPattern::boundary`] for `UStart`, `TEnd`,
    /// `UEnd` reversed and `TStart` reversed, joined at the four corners
    /// (each a vertex; the last vertex is not repeated, and coincident
    /// vertices such as a cone's apex appear once).
    ///
    /// ```text
    /// P(t₀, u₀) → P(t₁, u₀) → P(t₁, u₁) → P(t₀, u₁) → (back to P(t₀, u₀))
    /// ```
    ///
    /// ([notes](crate::math) §7.) Errors as [`FlatPattern::map`].
    ///
    /// ```
    /// use developable::{unroll, RationalSurface, UnrollOptions};
    /// use glam::DVec4;
    /// let w = std::f64::consts::FRAC_1_SQRT_2;
    /// let col = |x: f64, y: f64, c: f64| vec![DVec4::new(c * x, c * y, 0.0, c), DVec4::new(c * x, c * y, 3.0 * c, c)];
    /// let s = RationalSurface::from_bezier_net(vec![col(2.0, 0.0, 1.0), col(2.0, 2.0, w), col(0.0, 2.0, 1.0)]).unwrap();
    /// let outline = unroll(&s, &UnrollOptions::new()).unwrap().outline().unwrap();
    /// // Shoelace: the rectangle π × 3, counter-clockwise (positive area).
    /// let area: f64 = (0..outline.len()).map(|i| outline[i].perp_dot(outline[(i + 1) % outline.len()])).sum::<f64>() / 2.0;
    /// assert!((area - 3.0 * std::f64::consts::PI).abs() < 1e-12);
    /// ```
    pub fn outline(&self) -> Result<Vec<DVec2>, Error> {
        let mut out = self.boundary(Edge::UStart)?;
        out.extend(self.boundary(Edge::TEnd)?);
        out.extend(self.boundary(Edge::UEnd)?.into_iter().rev());
        out.extend(self.boundary(Edge::TStart)?.into_iter().rev());
        out.dedup();
        if out.len() > 1 && out.first() == out.last() {
            out.pop();
        }
        Ok(out)
    }

    /// The parameters of the rulings drawn by [`FlatPattern::rulings`]:
    /// every crease, and `rulings_per_span` rulings evenly inside each span,
    /// tₖ + j·(tₖ₊₁ − tₖ)/(n + 1), j = 1 … n, increasing.
    fn ruling_parameters(&self) -> Vec<f64> {
        let n = self.options.rulings_per_span;
        let mut out = Vec::new();
        for span in &self.strip.spans {
            if self.creases.contains(&span.start) {
                out.push(span.start);
            }
            let h = span.end - span.start;
            out.extend((1..=n).map(|j| span.start + h * j as f64 / (n + 1) as f64));
        }
        out
    }

    /// The flat images of rulings, each from the row u₀ to the row u₁:
    /// every crease ([`FlatPattern::creases`]) and `rulings_per_span`
    /// evenly spaced rulings inside each span, in increasing t,
    ///
    /// ```text
    /// [P(t, u₀), P(t, u₁)],   |P(t, u₁) − P(t, u₀)| = |B(t) − A(t)|
    /// ```
    ///
    /// ([notes](crate::math) §7.) Errors as [`FlatPattern::map`].
    ///
    /// ```
    /// use developable::{unroll, RationalSurface, UnrollOptions};
    /// use glam::DVec4;
    /// let w = std::f64::consts::FRAC_1_SQRT_2;
    /// let col = |x: f64, y: f64, c: f64| vec![DVec4::new(c * x, c * y, 0.0, c), DVec4::new(c * x, c * y, 3.0 * c, c)];
    /// let s = RationalSurface::from_bezier_net(vec![col(2.0, 0.0, 1.0), col(2.0, 2.0, w), col(0.0, 2.0, 1.0)]).unwrap();
    /// let rulings = unroll(&s, &UnrollOptions::new()).unwrap().rulings().unwrap();
    /// assert_eq!(rulings.len(), 10);
    /// // The cylinder's rulings unroll to parallel segments of length 3.
    /// assert!(rulings.iter().all(|[a, b]| (*b - *a - glam::DVec2::new(3.0, 0.0)).length() < 1e-13));
    /// ```
    pub fn rulings(&self) -> Result<Vec<[DVec2; 2]>, Error> {
        let (u0, u1) = self.surface.domain_u();
        self.ruling_parameters()
            .into_iter()
            .map(|t| Ok([self.map(t, u0)?, self.map(t, u1)?]))
            .collect()
    }

    /// The parameters t of the creases: the breaks between spans where the
    /// one-sided tangent planes differ (sine of their angle above 1e-9),
    /// e.g. every inner knot of a folded plate of degree 1,
    ///
    /// ```text
    /// |n(t⁻) × n(t⁺)| > 1e-9
    /// ```
    ///
    /// ([notes](crate::math) §7). The pattern stays one connected piece
    /// across a crease; the flat angles on both sides are kept.
    ///
    /// ```
    /// use developable::{unroll, KnotVector, RationalSurface, UnrollOptions};
    /// use glam::DVec4;
    /// // A plate folded along x = 1 (from z = 0 up a 45° slope), rulings along y.
    /// let p = |x: f64, z: f64, y: f64| DVec4::new(x, y, z, 1.0);
    /// let rows = vec![vec![p(0., 0., 0.), p(0., 0., 1.)], vec![p(1., 0., 0.), p(1., 0., 1.)], vec![p(2., 1., 0.), p(2., 1., 1.)]];
    /// let s = RationalSurface::new(KnotVector::new(1, vec![0., 0., 1., 2., 2.]).unwrap(), KnotVector::bezier(1).unwrap(), rows).unwrap();
    /// let pattern = unroll(&s, &UnrollOptions::new()).unwrap();
    /// assert_eq!(pattern.creases(), &[1.0]);
    /// // Flat: a strip of width 1 + √2.
    /// assert!((pattern.map(2.0, 0.0).unwrap().length() - (1.0 + 2f64.sqrt())).abs() < 1e-14);
    /// ```
    #[must_use]
    pub fn creases(&self) -> &[f64] {
        &self.creases
    }

    /// Where the patch reaches its line of regression (only when
    /// `refuse_regression` is off; a refused patch is an error): runs of
    /// integration nodes whose rulings carry their point of regression at
    /// u ∈ [u₀, u₁], see [`RegressionContact`],
    ///
    /// ```text
    /// (A′ × D)·n · (B′ × D)·n ≤ 0
    /// ```
    ///
    /// ([notes](crate::math) §7). Empty for a patch clear of it (a cone's
    /// apex row is not a contact).
    ///
    /// ```
    /// use developable::{unroll, RationalSurface, UnrollOptions};
    /// use glam::DVec4;
    /// let w = std::f64::consts::FRAC_1_SQRT_2;
    /// let col = |x: f64, y: f64, c: f64| vec![DVec4::new(c * x, c * y, 0.0, c), DVec4::new(c * x, c * y, 3.0 * c, c)];
    /// let s = RationalSurface::from_bezier_net(vec![col(2.0, 0.0, 1.0), col(2.0, 2.0, w), col(0.0, 2.0, 1.0)]).unwrap();
    /// // A cylinder's line of regression is at infinity.
    /// assert!(unroll(&s, &UnrollOptions::new()).unwrap().regression_contacts().is_empty());
    /// ```
    #[must_use]
    pub fn regression_contacts(&self) -> &[RegressionContact] {
        &self.contacts
    }

    /// The developability defect δ̃ measured before unrolling (that of
    /// [`RationalSurface::is_developable`]: scale-free, rounding-sized for
    /// a developable),
    ///
    /// ```text
    /// δ̃ = max |det[Â, Â′, B̂, B̂′]|   (net moved to unit size)
    /// ```
    ///
    /// ([notes](crate::math) §4, §7).
    ///
    /// ```
    /// use developable::{unroll, RationalSurface, UnrollOptions};
    /// use glam::DVec4;
    /// let w = std::f64::consts::FRAC_1_SQRT_2;
    /// let col = |x: f64, y: f64, c: f64| vec![DVec4::new(c * x, c * y, 0.0, c), DVec4::new(c * x, c * y, 3.0 * c, c)];
    /// let s = RationalSurface::from_bezier_net(vec![col(2.0, 0.0, 1.0), col(2.0, 2.0, w), col(0.0, 2.0, 1.0)]).unwrap();
    /// assert!(unroll(&s, &UnrollOptions::new()).unwrap().developability_defect() < 1e-14);
    /// ```
    #[must_use]
    pub fn developability_defect(&self) -> f64 {
        self.defect
    }

    /// The part size all tolerances are relative to: the diagonal of the
    /// bounding box of the rows sampled at nine points per span,
    ///
    /// ```text
    /// size = |max − min| over A(tₖ), B(tₖ)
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
    /// // The quarter cylinder fills the box [0, 2]² × [0, 3].
    /// assert!((unroll(&s, &UnrollOptions::new()).unwrap().size() - 17f64.sqrt()).abs() < 1e-14);
    /// ```
    #[must_use]
    pub fn size(&self) -> f64 {
        self.strip.size
    }

    /// The number of strip evaluations (rows, tangents, ruling, normal at
    /// one t) the integration took, the measure of its cost: 8 per
    /// collocation step, three steps per bisection,
    ///
    /// ```text
    /// evaluations = 2·spans + 8·(spans + 2·bisections)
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
    /// let n = unroll(&s, &UnrollOptions::new()).unwrap().evaluations();
    /// assert!(n >= 26 && n < 2000);
    /// ```
    #[must_use]
    pub fn evaluations(&self) -> usize {
        self.evaluations
    }
}

/// The distance of x from the segment [a, b].
fn segment_distance(x: DVec2, a: DVec2, b: DVec2) -> f64 {
    let d = b - a;
    let l2 = d.length_squared();
    if !(l2 > 0.0) {
        return (x - a).length();
    }
    let s = ((x - a).dot(d) / l2).clamp(0.0, 1.0);
    (x - a - s * d).length()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::KnotVector;
    use glam::DVec4;
    use std::f64::consts::{FRAC_1_SQRT_2, PI};

    /// A quarter of the cylinder of radius r and height h.
    fn cylinder(r: f64, h: f64) -> RationalSurface {
        let col = |x: f64, y: f64, c: f64| {
            vec![
                DVec4::new(c * r * x, c * r * y, 0.0, c),
                DVec4::new(c * r * x, c * r * y, h * c, c),
            ]
        };
        RationalSurface::from_bezier_net(vec![
            col(1.0, 0.0, 1.0),
            col(1.0, 1.0, FRAC_1_SQRT_2),
            col(0.0, 1.0, 1.0),
        ])
        .unwrap()
    }

    #[test]
    fn a_cylinder_unrolls_to_a_rectangle() {
        // Exact data: every figure at the rounding floor (≤ 1e-14 of size).
        let (r, h) = (2.0, 3.0);
        let p = unroll(&cylinder(r, h), &UnrollOptions::new()).unwrap();
        let arc = 0.5 * PI * r;
        for (t, u, x) in [(0.0, 0.0, DVec2::ZERO), (1.0, 1.0, DVec2::new(h, -arc))] {
            assert!((p.map(t, u).unwrap() - x).length() < 1e-14 * p.size());
        }
        // Points keep their arc-length position: y = −r·angle.
        let q = p.map(0.5, 0.25).unwrap();
        assert!((q - DVec2::new(0.75, -0.5 * arc)).length() < 1e-14 * p.size());
        assert!(p.creases().is_empty());
        assert!(p.evaluations() < 200, "{} evaluations", p.evaluations());
    }

    #[test]
    fn a_folded_plate_keeps_its_flat_angles() {
        // Two unit squares folded by 120° along the ruling x = 1: still one
        // strip 2 wide, both halves on opposite sides of the crease.
        let fold = 120f64.to_radians();
        let p = |x: f64, z: f64, y: f64| DVec4::new(x, y, z, 1.0);
        let rows = vec![
            vec![p(0., 0., 0.), p(0., 0., 1.)],
            vec![p(1., 0., 0.), p(1., 0., 1.)],
            vec![
                p(1. + fold.cos(), fold.sin(), 0.),
                p(1. + fold.cos(), fold.sin(), 1.),
            ],
        ];
        let s = RationalSurface::new(
            KnotVector::new(1, vec![0., 0., 1., 2., 2.]).unwrap(),
            KnotVector::bezier(1).unwrap(),
            rows,
        )
        .unwrap();
        let pattern = unroll(&s, &UnrollOptions::new()).unwrap();
        assert_eq!(pattern.creases(), &[1.0]);
        let end = pattern.map(2.0, 0.0).unwrap();
        assert!((end - DVec2::new(0.0, -2.0)).length() < 1e-14, "{end}");
        assert_eq!(pattern.rulings().unwrap().len(), 21);
        let outline = pattern.outline().unwrap();
        let area: f64 = (0..outline.len())
            .map(|i| outline[i].perp_dot(outline[(i + 1) % outline.len()]))
            .sum::<f64>()
            / 2.0;
        assert!((area - 2.0).abs() < 1e-14, "area {area}");
    }

    #[test]
    fn refusals_and_domain_errors() {
        let s = cylinder(1.0, 1.0);
        let mut rows = s.rows();
        rows[1][1].x += 0.01;
        let twisted = RationalSurface::from_bezier_net(rows).unwrap();
        assert!(matches!(
            unroll(&twisted, &UnrollOptions::new()),
            Err(Error::Unroll(UnrollDefect::NotDevelopable { .. }))
        ));
        let best = UnrollOptions {
            best_effort: true,
            ..UnrollOptions::new()
        };
        let p = unroll(&twisted, &best).unwrap();
        assert!(p.developability_defect() > 1e-6);
        let p = unroll(&s, &UnrollOptions::new()).unwrap();
        for (t, u) in [
            (f64::NAN, 0.0),
            (0.5, 1.5),
            (-0.1, 0.0),
            (0.5, f64::INFINITY),
        ] {
            assert!(matches!(
                p.map(t, u),
                Err(Error::ParameterOutOfDomain { .. })
            ));
        }
        assert!(format!("{p:?}").contains("FlatPattern"));
    }
}
