//! Second-order data of the connecting developable ([Pottmann & Farin
//! 1995], §6, Fig. 10; [notes](crate::math) §6): the jet of its tangent
//! planes τ, τ′, τ″, the osculating cone, the cusps of its line of
//! regression, and an automatic start for two convex curves.
//!
//! [Pottmann & Farin 1995]: https://doi.org/10.1016/0167-8396(94)00031-M

use glam::{DVec3, DVec4};

use super::envelope::{det, theta_grid};
use crate::error::EnvelopeDefect;
use crate::{DualBezier, Envelope, EnvelopeFrame, Error, PointCurve, TraceOptions};

/// ‖R′‖ relative to the sum of the sizes of the terms it is computed from,
/// at or below which the point of regression counts as stationary and the
/// cusp function as 0 (rounding of a cone's R′ = 0 is ≈ 1e-16 of them).
const STATIONARY_TOLERANCE: f64 = 1e-10;

/// Subsamples per trace interval at which [`Envelope::cusps`] looks for
/// sign changes of the cusp function.
const CUSP_SUBSAMPLES: usize = 8;

/// Largest |cusp function| over the whole trace at which the line of
/// regression is taken as stationary (a cone or a cylinder: R′ ∥ R
/// everywhere, the function is rounding noise).
const STATIONARY_FLOOR: f64 = 1e-9;

/// Scale-free worst-case distance accepted as "both curves on one side"
/// by [`Envelope::trace_convex`].
const SUPPORT_TOLERANCE: f64 = 1e-9;

/// Samples per knot span for the root scan of F(θ₀, ·) and the one-side
/// test of [`Envelope::trace_convex`].
const CONVEX_SAMPLES: usize = 32;

/// The second-order data of the connecting developable at one θ (§6): the
/// frame, φ″, the homogeneous tangent plane τ with its first two
/// θ-derivatives, and the cusp function of the line of regression.
///
/// ```text
/// F_θθ + 2F_θφ·φ′ + F_φφ·φ′² + F_φ·φ″ = 0
/// τ = (n, −n·P₀),  τ′ = (n′, −n′·P₀),  τ″ = (n″, −n″·P₀ − n′·C₀′)
/// n = C₀′ × D,  n′ = C₀″ × D + C₀′ × D′,  n″ = C₀‴ × D + 2C₀″ × D′ + C₀′ × D″
/// D′ = φ′C₁′ − C₀′,  D″ = φ″C₁′ + φ′²C₁″ − C₀″
/// ```
///
/// ```
/// use developable::prelude::*;
/// use glam::DVec3;
/// // A line C₀ under a parabola C₁ (a cone with its vertex at the parabola's vertex).
/// let c0 = BezierCurve::from_weighted(&[DVec3::new(-1.0, 0.0, 0.0), DVec3::new(1.0, 0.0, 0.0)], &[1.0; 2]).unwrap();
/// let c1 = BezierCurve::from_weighted(&[DVec3::new(-1.0, 1.0, 1.0), DVec3::new(0.0, -1.0, 1.0),
///     DVec3::new(1.0, 1.0, 1.0)], &[1.0; 3]).unwrap();
/// let j = Envelope::trace(&c0, &c1, (0.5, 0.5), TraceOptions::default()).unwrap().jet(0.3).unwrap();
/// // τ, τ′, τ″ all pass through the point of regression.
/// let r = j.frame.regression_point.homogeneous();
/// for v in j.planes {
///     assert!(v.dot(r).abs() <= 1e-12 * v.length() * r.length());
/// }
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EnvelopeJet {
    /// The first-order frame at θ ([`Envelope::at`]).
    pub frame: EnvelopeFrame,
    /// φ″ = −(`F_θθ` + 2`F_θφ`·φ′ + `F_φφ`·φ′²)/`F_φ`.
    pub phi_second: f64,
    /// τ, τ′, τ″: the homogeneous tangent plane τ(θ) = (n, −n·P₀),
    /// n = C₀′ × D, D = C₁(φ(θ)) − C₀(θ), and its first two θ-derivatives
    /// (closed form).
    pub planes: [DVec4; 3],
    /// The scale-free cusp function (r₀s₁ − r₁s₀)/(‖r‖‖s‖) ∈ [−1, 1]
    /// ([`Envelope::cusps`]); 0 where R′ = 0 to rounding (‖R′‖ ≤ 1e-10 of its terms).
    pub cusp: f64,
}

impl EnvelopeJet {
    /// The osculating cone: the quadratic dual Bézier curve with second-order
    /// contact with the envelope at its start (parameter 0 ↔ θ, unit speed
    /// in θ); its vertex is the point of regression R and its generator at
    /// 0 the envelope's generator (§4: a dual quadratic is a cone).
    ///
    /// ```text
    /// v₀ = τ,  v₁ = τ + τ′/2,  v₂ = τ + τ′ + τ″/2
    /// U(0) = τ,  U′(0) = 2(v₁ − v₀) = τ′,  U″(0) = 2(v₂ − 2v₁ + v₀) = τ″
    /// ```
    ///
    /// Errors: the control vectors of [`DualBezier::new`] (a zero vector
    /// cannot occur for a valid jet, τ ≠ 0). Where τ′ ∥ τ (a plane that is
    /// stationary to first order) the cone degenerates and its generator is
    /// undefined; the curve is still returned.
    ///
    /// ```
    /// use developable::prelude::*;
    /// use glam::DVec3;
    /// let c0 = BezierCurve::from_weighted(&[DVec3::new(-1.0, 0.0, 0.0), DVec3::new(1.0, 0.0, 0.0)], &[1.0; 2]).unwrap();
    /// let c1 = BezierCurve::from_weighted(&[DVec3::new(-1.0, 1.0, 1.0), DVec3::new(0.0, -1.0, 1.0),
    ///     DVec3::new(1.0, 1.0, 1.0)], &[1.0; 3]).unwrap();
    /// // The plane y = 0 is constant along this family (τ′ = 0): its cone degenerates.
    /// let flat = Envelope::trace(&c0, &c1, (0.5, 0.5), TraceOptions::default()).unwrap().jet(0.3).unwrap();
    /// assert!(flat.osculating_cone().unwrap().generator(0.0).is_err());
    /// // Two coaxial circles (radii 1, 2 in z = 0, 1): the cone itself, vertex (0, 0, −1).
    /// fn circle(r: f64, z: f64) -> BSplineCurve {
    ///     BSplineCurve::ellipse(DVec3::new(0.0, 0.0, z), r * DVec3::X, r * DVec3::Y).unwrap()
    /// }
    /// let e = Envelope::trace(&circle(1.0, 0.0), &circle(2.0, 1.0), (0.0, 0.0), TraceOptions::default()).unwrap();
    /// let j = e.jet(1.3).unwrap();
    /// let cone = j.osculating_cone().unwrap();
    /// let vertex = cone.regression_point(0.0).unwrap().to_cartesian().unwrap();
    /// assert!(vertex.distance(DVec3::new(0.0, 0.0, -1.0)) < 1e-12);
    /// assert!(cone.eval(0.0).unwrap().coincides(j.frame.tangent_plane));
    /// assert!(cone.generator(0.0).unwrap().coincides(j.frame.generator));
    /// ```
    pub fn osculating_cone(&self) -> Result<DualBezier, Error> {
        let [t0, t1, t2] = self.planes;
        DualBezier::new(vec![t0, t0 + 0.5 * t1, t0 + t1 + 0.5 * t2])
    }
}

impl<A: PointCurve, B: PointCurve> Envelope<A, B> {
    /// The second-order data at θ: φ″, τ, τ′, τ″ in closed form and the
    /// cusp function ([`EnvelopeJet`]).
    ///
    /// ```text
    /// F_θθ = det(−C₀′, C₀″, C₁′) + det(D, C₀‴, C₁′),   F_θφ = det(D, C₀″, C₁″)
    /// F_φφ = det(C₁′, C₀′, C₁″) + det(D, C₀′, C₁‴)
    /// φ″ = −(F_θθ + 2F_θφ·φ′ + F_φφ·φ′²)/F_φ
    /// ```
    ///
    /// Errors as [`Envelope::at`], and a non-finite φ″ ([`EnvelopeDefect::Fold`]).
    ///
    /// ```
    /// use developable::prelude::*;
    /// use glam::DVec3;
    /// // A line C₀ under a parabola C₁ with the vertex tangent parallel to it: φ ≡ ½.
    /// let c0 = BezierCurve::from_weighted(&[DVec3::new(-1.0, 0.0, 0.0), DVec3::new(1.0, 0.0, 0.0)], &[1.0; 2]).unwrap();
    /// let c1 = BezierCurve::from_weighted(&[DVec3::new(-1.0, 1.0, 1.0), DVec3::new(0.0, -1.0, 1.0),
    ///     DVec3::new(1.0, 1.0, 1.0)], &[1.0; 3]).unwrap();
    /// let j = Envelope::trace(&c0, &c1, (0.5, 0.5), TraceOptions::default()).unwrap().jet(0.7).unwrap();
    /// assert!(j.frame.phi_prime.abs() < 1e-12 && j.phi_second.abs() < 1e-12);
    /// ```
    pub fn jet(&self, theta: f64) -> Result<EnvelopeJet, Error> {
        let frame = self.at(theta)?;
        self.jet_of(frame)
    }

    /// The jet at a solved frame.
    fn jet_of(&self, frame: EnvelopeFrame) -> Result<EnvelopeJet, Error> {
        let (theta, phi, phi1) = (frame.theta, frame.phi, frame.phi_prime);
        let [p0, a1, a2, a3] = self.first().cartesian_derivatives(theta)?;
        let [p1, b1, b2, b3] = self.second().cartesian_derivatives(phi)?;
        let d = p1 - p0;
        let f_phi = det(d, a1, b2);
        let f_tt = det(-a1, a2, b1) + det(d, a3, b1);
        let f_tp = det(d, a2, b2);
        let f_pp = det(b1, a1, b2) + det(d, a1, b3);
        let phi2 = -(f_tt + 2.0 * f_tp * phi1 + f_pp * phi1 * phi1) / f_phi;
        if !phi2.is_finite() {
            return Err(Error::Envelope(EnvelopeDefect::Fold { theta, phi }));
        }
        let d1 = phi1 * b1 - a1;
        let d2 = phi2 * b1 + phi1 * phi1 * b2 - a2;
        let n = a1.cross(d);
        let n1 = a2.cross(d) + a1.cross(d1);
        let n2 = a3.cross(d) + 2.0 * a2.cross(d1) + a1.cross(d2);
        let planes = [
            DVec4::from((n, -n.dot(p0))),
            DVec4::from((n1, -n1.dot(p0))),
            DVec4::from((n2, -n2.dot(p0) - n1.dot(a1))),
        ];
        // The line of regression R = r₀P̂₀ + r₁P̂₁ and its derivative.
        let m = b1.cross(d);
        let m1 = phi1 * b2.cross(d) + b1.cross(d1);
        let (a, b) = (n.length_squared(), phi1 * n.dot(m));
        let a_1 = 2.0 * n.dot(n1);
        let b_1 = phi2 * n.dot(m) + phi1 * (n1.dot(m) + n.dot(m1));
        let terms = [a_1 * p1, a * phi1 * b1, b_1 * p0, b * a1];
        let x = terms[0] + terms[1] - terms[2] - terms[3];
        let w = a_1 - b_1;
        // R′ at the rounding floor of its own terms: R is stationary (a
        // cone's or a cylinder's vertex), and rounding must not make sign
        // changes there.
        let floor = STATIONARY_TOLERANCE
            * (terms.iter().map(|t| t.length()).sum::<f64>() + a_1.abs() + b_1.abs());
        let cusp = if x.length().hypot(w) <= floor {
            0.0
        } else {
            cusp_function([-b, a], (x, w), p0, d)
        };
        if planes.iter().any(|v| !v.is_finite()) || !cusp.is_finite() {
            return Err(Error::Envelope(EnvelopeDefect::NoTangentPlane {
                theta,
                phi,
            }));
        }
        Ok(EnvelopeJet {
            frame,
            phi_second: phi2,
            planes,
            cusp,
        })
    }

    /// The cusps of the line of regression: the θ (increasing, inside
    /// [`Envelope::theta_range`]) where R′ ∥ R, i.e. the Cartesian point of
    /// regression is stationary.
    ///
    /// ```text
    /// R = r₀P̂₀ + r₁P̂₁,  P̂ = (P, 1),  r₀ = −B,  r₁ = A
    /// R′ = (A′P₁ + Aφ′C₁′ − B′P₀ − BC₀′, A′ − B′) = s₀P̂₀ + s₁P̂₁
    /// A′ = 2n·n′,  B′ = φ″·n·(C₁′×D) + φ′·(n′·(C₁′×D) + n·(φ′C₁″×D + C₁′×D′))
    /// s₀ + s₁ = w(R′),  s₁ = D·(x(R′) − w(R′)·P₀)/‖D‖²   (least squares along D)
    /// cusp = (r₀s₁ − r₁s₀)/(‖r‖‖s‖) ∈ [−1, 1]
    /// ```
    ///
    /// A cusp is a sign change of the cusp function, looked for at
    /// 8 subsamples per trace interval (an exact 0 at a subsample counts
    /// when its neighbours differ in sign) and refined by bisection to
    /// ≈ 10⁻¹⁴ relative in θ. The function is smooth where R passes through
    /// infinity (A = B), so that is no cusp. When the function is at most
    /// 10⁻⁹ over the whole trace R is stationary everywhere (a cone or a
    /// cylinder) and there are no cusps: `vec![]`. When C₀ is closed, the
    /// trace covers its domain and P₁ returns to its start, the envelope is
    /// closed: the function is taken as periodic and a cusp at the seam is
    /// reported once, at the domain start.
    ///
    /// Errors as [`Envelope::jet`] at a subsample.
    ///
    /// ```
    /// use developable::prelude::*;
    /// use glam::DVec3;
    /// fn ellipse(a: f64, b: f64, z: f64) -> BSplineCurve {
    ///     BSplineCurve::ellipse(DVec3::new(0.0, 0.0, z), a * DVec3::X, b * DVec3::Y).unwrap()
    /// }
    /// let (c0, c1) = (ellipse(1.0, 1.0, 0.0), ellipse(1.5, 0.8, 1.0));
    /// let cusps = Envelope::trace_convex(&c0, &c1, TraceOptions::default()).unwrap().cusps().unwrap();
    /// assert_eq!(cusps.len(), 4);
    /// for (k, t) in cusps.iter().enumerate() {
    ///     assert!((t - k as f64).abs() < 1e-12);
    /// }
    /// ```
    pub fn cusps(&self) -> Result<Vec<f64>, Error> {
        let samples = self.samples();
        let mut grid = vec![samples[0].0];
        for w in samples.windows(2) {
            for k in 1..=CUSP_SUBSAMPLES {
                grid.push(w[0].0 + (w[1].0 - w[0].0) * k as f64 / CUSP_SUBSAMPLES as f64);
            }
        }
        let (start, end) = self.theta_range();
        // Values at the floor count as 0: a cone's R′ is parallel to R
        // (R = ρ(θ)·V), so the function is rounding there, of either sign.
        let values: Vec<f64> = grid
            .iter()
            .map(|&t| {
                let c = self.jet(t)?.cusp;
                Ok(if c.abs() <= STATIONARY_FLOOR { 0.0 } else { c })
            })
            .collect::<Result<_, Error>>()?;
        if values.iter().all(|c| c.abs() <= STATIONARY_FLOOR) {
            return Ok(Vec::new());
        }
        let closed = self.is_closed_envelope()?;
        // For a closed envelope, the end sample is the start sample.
        let count = if closed { grid.len() - 1 } else { grid.len() };
        let next = |i: usize| {
            if closed {
                Some((i + 1) % count)
            } else {
                (i + 1 < count).then_some(i + 1)
            }
        };
        let mut roots = Vec::new();
        for i in 0..count {
            let Some(j) = next(i) else { break };
            let (ci, cj) = (values[i], values[j]);
            if ci == 0.0 {
                // An exact zero: a cusp when the nearest nonzero values differ.
                let prev = (1..count)
                    .map(|k| (i + count - k) % count)
                    .find(|&k| (closed || k < i) && values[k] != 0.0);
                let after = (1..count)
                    .map(|k| (i + k) % count)
                    .find(|&k| (closed || k > i) && values[k] != 0.0);
                let first_of_run = i == 0 && !closed || values[(i + count - 1) % count] != 0.0;
                if let (Some(p), Some(q)) = (prev, after)
                    && first_of_run
                    && values[p].signum() != values[q].signum()
                {
                    roots.push(grid[i]);
                }
                continue;
            }
            if cj == 0.0 || ci.signum() == cj.signum() {
                continue;
            }
            let (lo, hi) = (grid[i], if j == 0 { end } else { grid[j] });
            roots.push(self.refine_cusp(lo, hi, ci)?);
        }
        let merge = 1e-9 * (end - start);
        if closed {
            for r in roots.iter_mut() {
                if *r >= end - merge {
                    *r = start;
                }
            }
        }
        roots.sort_by(f64::total_cmp);
        roots.dedup_by(|a, b| (*a - *b).abs() <= merge);
        Ok(roots)
    }

    /// Bisection on the sign of the cusp function in [lo, hi], where it
    /// has the sign of `c_lo` at lo and the other sign at hi.
    fn refine_cusp(&self, mut lo: f64, mut hi: f64, c_lo: f64) -> Result<f64, Error> {
        let scale = lo.abs().max(hi.abs()).max(hi - lo);
        for _ in 0..200 {
            let m = 0.5 * (lo + hi);
            if m <= lo || m >= hi || hi - lo <= 1e-14 * scale {
                break;
            }
            let c = self.jet(m)?.cusp;
            if c == 0.0 {
                return Ok(m);
            }
            if c.signum() == c_lo.signum() {
                lo = m;
            } else {
                hi = m;
            }
        }
        Ok(0.5 * (lo + hi))
    }

    /// Whether the traced envelope closes up: C₀ closed, the trace over
    /// its whole domain, and P₁ back at its start (within 10⁻⁹ of the
    /// generator's length).
    fn is_closed_envelope(&self) -> Result<bool, Error> {
        if !crate::is_closed(self.first()) || self.theta_range() != self.first().domain() {
            return Ok(false);
        }
        let (start, end) = self.theta_range();
        let (a, b) = (self.at(start)?, self.at(end)?);
        Ok(a.p1.distance(b.p1) <= 1e-9 * (a.p1 - a.p0).length())
    }

    /// Traces the connecting developable of two convex curves from an
    /// automatic start: θ₀ = the start of C₀'s domain and φ₀ the root of
    /// F(θ₀, ·) whose tangent plane has both curves on one side (the
    /// boundary of their convex hull, §6, Fig. 10).
    ///
    /// ```text
    /// roots: sign changes (and exact zeros) of F(θ₀, ·) at 32 samples per
    ///        knot span of C₁, refined by bisection
    /// score(φ) = max(min σ, −max σ)/L,  σ = signed distances of 32 samples per
    ///        knot span of both curves from τ(θ₀, φ),  L = their bounding-box diagonal
    /// φ₀ = the root of largest score (score ≥ −10⁻⁹ required)
    /// ```
    ///
    /// Errors: those of [`Envelope::trace`], and
    /// [`EnvelopeDefect::NoSupportingPlane`] when no root of F(θ₀, ·) has
    /// both curves on one side.
    ///
    /// ```
    /// use developable::prelude::*;
    /// use glam::DVec3;
    /// fn ellipse(a: f64, b: f64, z: f64) -> BSplineCurve {
    ///     BSplineCurve::ellipse(DVec3::new(0.0, 0.0, z), a * DVec3::X, b * DVec3::Y).unwrap()
    /// }
    /// let (c0, c1) = (ellipse(1.0, 1.0, 0.0), ellipse(1.5, 0.8, 1.0));
    /// let e = Envelope::trace_convex(&c0, &c1, TraceOptions::default()).unwrap();
    /// let f = e.at(0.0).unwrap();
    /// assert!(f.p0.distance(DVec3::X) < 1e-15);
    /// assert!(f.p1.distance(DVec3::new(1.5, 0.0, 1.0)) < 1e-12);
    /// ```
    pub fn trace_convex(c0: &A, c1: &B, options: TraceOptions) -> Result<Self, Error>
    where
        A: Clone,
        B: Clone,
    {
        let theta = c0.domain().0;
        let (s, _) = c1.domain();
        if !(options.tolerance >= 0.0 && options.tolerance.is_finite())
            || options.steps_per_span == 0
        {
            return Self::trace(c0, c1, (theta, s), options); // its argument errors
        }
        let probe = Self::untraced(c0, c1, options.tolerance);
        let f = |phi: f64| probe.eval(theta, phi).ok().map(|e| e.f);
        let grid = theta_grid(c1, CONVEX_SAMPLES);
        let values: Vec<Option<f64>> = grid.iter().map(|&p| f(p)).collect();
        let mut roots = Vec::new();
        for (i, &p) in grid.iter().enumerate() {
            if values[i] == Some(0.0) {
                roots.push(p);
            }
            if let (Some(fa), Some(fb)) = (values[i], values.get(i + 1).copied().flatten())
                && fa != 0.0
                && fb != 0.0
                && fa.signum() != fb.signum()
            {
                let (mut lo, mut hi) = (p, grid[i + 1]);
                for _ in 0..200 {
                    let m = 0.5 * (lo + hi);
                    if m <= lo || m >= hi {
                        break;
                    }
                    match f(m) {
                        Some(0.0) => {
                            (lo, hi) = (m, m);
                            break;
                        }
                        Some(fm) if fm.signum() == fa.signum() => lo = m,
                        Some(_) => hi = m,
                        None => break,
                    }
                }
                roots.push(0.5 * (lo + hi));
            }
        }
        let points: Vec<DVec3> = sample_points(c0)
            .into_iter()
            .chain(sample_points(c1))
            .collect();
        let size = diagonal(&points);
        let mut best: Option<(f64, f64)> = None;
        for phi in roots {
            let Ok(e) = probe.eval(theta, phi) else {
                continue;
            };
            let n = e.d0.cross(e.p1 - e.p0).normalize();
            let (lo, hi) = points
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), x| {
                    let sd = n.dot(*x - e.p0);
                    (lo.min(sd), hi.max(sd))
                });
            let score = lo.max(-hi) / size;
            if score.is_finite() && best.is_none_or(|(_, b)| score > b) {
                best = Some((phi, score));
            }
        }
        match best {
            Some((phi, score)) if score >= -SUPPORT_TOLERANCE => {
                Self::trace(c0, c1, (theta, probe.wrap(phi)), options)
            }
            other => Err(Error::Envelope(EnvelopeDefect::NoSupportingPlane {
                theta,
                worst: other.map_or(f64::NEG_INFINITY, |(_, s)| s),
            })),
        }
    }
}

/// The scale-free (r₀s₁ − r₁s₀)/(‖r‖‖s‖) with s the coordinates of
/// R′ = (x, w) in the basis P̂₀ = (P₀, 1), P̂₁ = (P₀ + D, 1): exact in w,
/// least squares along D for the Cartesian part.
fn cusp_function(r: [f64; 2], (x, w): (DVec3, f64), p0: DVec3, d: DVec3) -> f64 {
    let s1 = d.dot(x - w * p0) / d.length_squared();
    let s0 = w - s1;
    let det = r[0] * s1 - r[1] * s0;
    let norm = r[0].hypot(r[1]) * s0.hypot(s1);
    if norm == 0.0 {
        0.0
    } else {
        (det / norm).clamp(-1.0, 1.0)
    }
}

/// 32 Cartesian points per knot span of a point curve (points at infinity
/// skipped).
fn sample_points<C: PointCurve>(c: &C) -> Vec<DVec3> {
    theta_grid(c, CONVEX_SAMPLES)
        .into_iter()
        .filter_map(|t| c.point(t).ok())
        .collect()
}

/// The diagonal of the bounding box of points (1 when there are none or
/// it is zero).
fn diagonal(points: &[DVec3]) -> f64 {
    let (lo, hi) = points.iter().fold(
        (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY)),
        |(lo, hi), p| (lo.min(*p), hi.max(*p)),
    );
    let l = (hi - lo).length();
    if l > 0.0 && l.is_finite() { l } else { 1.0 }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{BSplineCurve, Element, PlaneCurve, Point, RationalCurve};

    /// The ellipse a × b about `center` in the plane of the orthonormal
    /// `ex`, `ey`, starting at `center + a·ex`.
    fn ellipse(a: f64, b: f64, center: DVec3, ex: DVec3, ey: DVec3) -> BSplineCurve {
        BSplineCurve::ellipse(center, a * ex, b * ey).unwrap()
    }

    fn flat(a: f64, b: f64, z: f64) -> BSplineCurve {
        ellipse(a, b, DVec3::new(0.0, 0.0, z), DVec3::X, DVec3::Y)
    }

    /// τ = (n, −n·P₀) from a frame, independently of the jet.
    fn tau(e: &Envelope<BSplineCurve, BSplineCurve>, theta: f64) -> DVec4 {
        let f = e.at(theta).unwrap();
        let [_, d0, ..] = e.first().cartesian_derivatives(theta).unwrap();
        let n = d0.cross(f.p1 - f.p0);
        DVec4::from((n, -n.dot(f.p0)))
    }

    #[test]
    fn jet_matches_finite_differences() {
        let (c0, c1) = (
            flat(1.0, 1.0, 0.0),
            ellipse(1.5, 0.8, DVec3::new(0.2, -0.1, 1.0), DVec3::X, DVec3::Y),
        );
        let e = Envelope::trace_convex(&c0, &c1, TraceOptions::default()).unwrap();
        let h = 1e-4;
        for theta in [0.3, 0.55, 1.4, 2.7, 3.2] {
            let j = e.jet(theta).unwrap();
            let (m, p) = (e.jet(theta - h).unwrap(), e.jet(theta + h).unwrap());
            let phi_fd = (p.frame.phi - m.frame.phi) / (2.0 * h);
            let phi2_fd = (p.frame.phi_prime - m.frame.phi_prime) / (2.0 * h);
            assert!((phi_fd - j.frame.phi_prime).abs() < 1e-7, "{theta}");
            assert!(
                (phi2_fd - j.phi_second).abs() < 1e-6 * (1.0 + j.phi_second.abs()),
                "{theta}: {phi2_fd} {}",
                j.phi_second
            );
            let (tm, t0, tp) = (tau(&e, theta - h), tau(&e, theta), tau(&e, theta + h));
            assert!((t0 - j.planes[0]).length() <= 1e-14 * t0.length());
            let d1 = (tp - tm) / (2.0 * h);
            let d2 = (tp - 2.0 * t0 + tm) / (h * h);
            let scale = t0.length() + j.planes[1].length() + j.planes[2].length();
            assert!(
                (d1 - j.planes[1]).length() < 1e-7 * scale,
                "{theta}: {d1} {}",
                j.planes[1]
            );
            assert!(
                (d2 - j.planes[2]).length() < 1e-5 * scale,
                "{theta}: {d2} {}",
                j.planes[2]
            );
            // τ, τ′, τ″ pass through R.
            let r = j.frame.regression_point.homogeneous();
            for v in j.planes {
                assert!(v.dot(r).abs() <= 1e-12 * v.length() * r.length(), "{theta}");
            }
            let cone = j.osculating_cone().unwrap();
            assert!(cone.eval(0.0).unwrap().coincides(j.frame.tangent_plane));
            assert!(cone.generator(0.0).unwrap().coincides(j.frame.generator));
            let vertex = cone.regression_point(0.0).unwrap();
            assert!(vertex.coincides(j.frame.regression_point));
        }
    }

    #[test]
    fn cusps_of_circle_and_ellipse() {
        let (c0, c1) = (flat(1.0, 1.0, 0.0), flat(1.5, 0.8, 1.0));
        let e = Envelope::trace_convex(&c0, &c1, TraceOptions::default()).unwrap();
        let cusps = e.cusps().unwrap();
        assert_eq!(cusps.len(), 4, "{cusps:?}");
        for (k, t) in cusps.iter().enumerate() {
            assert!((t - k as f64).abs() < 1e-13, "{cusps:?}");
        }
        // Started elsewhere the same cusps come out.
        let e = Envelope::trace(&c0, &c1, (2.0, 2.0), TraceOptions::default()).unwrap();
        let again = e.cusps().unwrap();
        assert_eq!(again.len(), 4, "{again:?}");
    }

    #[test]
    fn cone_and_cylinder_have_no_cusps() {
        let cone = Envelope::trace_convex(
            &flat(1.0, 1.0, 0.0),
            &flat(2.0, 2.0, 1.0),
            TraceOptions::default(),
        )
        .unwrap();
        assert_eq!(cone.cusps().unwrap(), Vec::<f64>::new());
        let cylinder = Envelope::trace_convex(
            &flat(1.0, 1.0, 0.0),
            &flat(1.0, 1.0, 1.0),
            TraceOptions::default(),
        )
        .unwrap();
        assert_eq!(cylinder.cusps().unwrap(), Vec::<f64>::new());
        let r = cylinder.at(1.3).unwrap().regression_point;
        assert!(r.homogeneous().w.abs() < 1e-12 * r.homogeneous().length());
    }

    #[test]
    fn closed_second_curve_is_followed_through_its_seam() {
        // The ellipse's parameter starts at (−1.5, 0): circle angle 0 ↔ φ = 2,
        // and φ crosses the seam at θ = 2.
        let c0 = flat(1.0, 1.0, 0.0);
        let c1 = ellipse(1.5, 0.8, DVec3::new(0.0, 0.0, 1.0), -DVec3::X, -DVec3::Y);
        let e = Envelope::trace(&c0, &c1, (0.0, 2.0), TraceOptions::default()).unwrap();
        assert_eq!(e.ends(), [crate::TraceEnd::Complete; 2]);
        assert_eq!(e.theta_range(), (0.0, 4.0));
        let last = e.samples().last().unwrap().1;
        assert!((last - 6.0).abs() < 1e-12, "{last}");
        let (a, b) = (e.phi(0.0).unwrap(), e.phi(4.0).unwrap());
        assert!(((a - b).rem_euclid(4.0)).min(4.0 - (a - b).rem_euclid(4.0)) < 1e-12);
        for k in 0..=40 {
            let f = e.at(0.1 * k as f64).unwrap();
            assert!((0.0..=4.0).contains(&f.phi));
            let alpha = f.p0.y.atan2(f.p0.x);
            let beta = (0.8 * alpha.sin()).atan2(1.5 * alpha.cos());
            let expected = DVec3::new(1.5 * beta.cos(), 0.8 * beta.sin(), 1.0);
            assert!(f.p1.distance(expected) < 1e-10, "{}: {}", f.theta, f.p1);
        }
    }

    #[test]
    fn convex_start_refuses_crossing_curves() {
        // Two linked circles: every plane touching both cuts one of them.
        let c0 = flat(1.0, 1.0, 0.0);
        let c1 = ellipse(1.0, 1.0, DVec3::new(1.0, 0.0, 0.0), DVec3::X, DVec3::Z);
        match Envelope::trace_convex(&c0, &c1, TraceOptions::default()) {
            Err(Error::Envelope(EnvelopeDefect::NoSupportingPlane { theta, worst })) => {
                assert_eq!(theta, 0.0);
                assert!(worst < -1e-3, "{worst}");
            }
            other => panic!("{other:?}"),
        }
        let _ = Point::ORIGIN;
        let _ = c0.degree();
    }
}
