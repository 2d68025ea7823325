//! The exact developable connecting two curves ([Pottmann & Farin 1995],
//! §6, Fig. 10; [notes](crate::math) §6): the envelope of the planes that
//! touch both curves, traced as the correspondence θ ↦ φ of its generators.
//!
//! [Pottmann & Farin 1995]: https://doi.org/10.1016/0167-8396(94)00031-M

use glam::{DVec3, DVec4};

use crate::error::EnvelopeDefect;
use crate::projective::DEPENDENCE_TOLERANCE;
use crate::{Error, Line, Parameter, Plane, Point, PointCurve, RationalCurve};

/// Scale-free size of `F_φ` below which the correspondence is taken to fold:
/// `|F_φ| ≤ ε·‖C₀′‖·(‖D‖‖C₁″‖ + ‖C₁′‖²)`.
const FOLD_TOLERANCE: f64 = 1e-10;

/// Newton iterations per corrector call before the bracketing fallback.
const NEWTON_ITERATIONS: usize = 12;

/// Halvings of a continuation step before the trace gives up.
const STEP_HALVINGS: usize = 30;

/// How [`Envelope::trace`] follows the branch.
///
/// ```text
/// step ≤ (knot span of C₀) / steps_per_span,   converged ⇔ |F|/(‖D‖‖C₀′‖‖C₁′‖) ≤ tolerance
/// ```
///
/// ```
/// use developable::TraceOptions;
/// let o = TraceOptions::default();
/// assert!(o.steps_per_span >= 1 && o.tolerance > 0.0);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TraceOptions {
    /// Continuation steps per non-empty knot span of C₀ (at least 1; each
    /// step is halved as often as needed).
    pub steps_per_span: usize,
    /// Scale-free residual |F|/(‖D‖‖C₀′‖‖C₁′‖) accepted as F = 0
    /// (the sine of the angle between C₁′ and the plane of D and C₀′).
    pub tolerance: f64,
}

impl Default for TraceOptions {
    /// 16 steps per span, tolerance 1e-12 (a few thousand roundings above
    /// the floor of the determinant).
    fn default() -> Self {
        TraceOptions {
            steps_per_span: 16,
            tolerance: 1e-12,
        }
    }
}

/// Where a trace stopped on one side of the start.
///
/// ```
/// use developable::TraceEnd;
/// assert_ne!(TraceEnd::Complete, TraceEnd::SecondCurveEnds { theta: 0.5 });
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum TraceEnd {
    /// The trace reached the end of C₀'s domain.
    Complete,
    /// φ reached the end of C₁'s domain at this θ. Only an open C₁ ends:
    /// a closed one ([`is_closed`](crate::is_closed)) is followed through
    /// its seam periodically.
    SecondCurveEnds {
        /// The last θ of the trace on this side.
        theta: f64,
    },
}

/// The connecting developable at one θ: the corresponding parameter, the
/// touching points, the tangent plane, the generator and the point of
/// regression (§6).
///
/// ```text
/// D = P₁ − P₀,  n = C₀′ × D,  τ = (n, −n·P₀)
/// A = n·(C₀′ × D),  B = φ′·n·(C₁′ × D),  R = (A·P₁ − B·P₀, A − B)
/// ```
///
/// ```
/// use developable::prelude::*;
/// use glam::DVec3;
/// // A line C₀ under a parabola C₁ whose vertex tangent is parallel to it.
/// let c0 = BezierCurve::from_weighted(&[DVec3::new(-1.0, 0.0, 0.0), DVec3::new(1.0, 0.0, 0.0)], &[1.0; 2]).unwrap();
/// let c1 = BezierCurve::from_weighted(&[DVec3::new(-1.0, 1.0, 1.0), DVec3::new(0.0, -1.0, 1.0),
///     DVec3::new(1.0, 1.0, 1.0)], &[1.0; 3]).unwrap();
/// let f = Envelope::trace(&c0, &c1, (0.5, 0.5), TraceOptions::default()).unwrap().at(0.8).unwrap();
/// let (q0, q1) = (Point::from_cartesian(f.p0).unwrap(), Point::from_cartesian(f.p1).unwrap());
/// assert!(f.generator.contains(q0) && f.generator.contains(q1));
/// assert!(f.tangent_plane.contains(q0) && f.tangent_plane.contains(q1));
/// assert!(f.generator.contains(f.regression_point));
/// /// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EnvelopeFrame {
    /// The parameter θ of C₀.
    pub theta: f64,
    /// The corresponding parameter φ of C₁.
    pub phi: f64,
    /// The slope `φ′ = −F_θ/F_φ` of the correspondence.
    pub phi_prime: f64,
    /// P₀ = C₀(θ).
    pub p0: DVec3,
    /// P₁ = C₁(φ).
    pub p1: DVec3,
    /// The tangent plane τ = (n, −n·P₀), n = C₀′ × (P₁ − P₀).
    pub tangent_plane: Plane,
    /// The generator P₀P₁.
    pub generator: Line,
    /// The point of regression R = (A·P₁ − B·P₀, A − B) (at infinity where
    /// A = B: a cylindrical generator).
    pub regression_point: Point,
}

/// The developable connecting two point curves C₀(θ), C₁(φ) (§6, Fig. 10):
/// the envelope of the planes touching both curves, whose generators join
/// corresponding points P₀ = C₀(θ), P₁ = C₁(φ). The correspondence is the
/// branch of
///
/// ```text
/// F(θ, φ) = det[D, C₀′(θ), C₁′(φ)] = 0,    D = C₁(φ) − C₀(θ)
/// F_θ = det[D, C₀″, C₁′],   F_φ = det[D, C₀′, C₁″],   φ′ = −F_θ/F_φ
/// ```
///
/// through a start pair, followed by continuation: the predictor
/// φ + h·φ′, Newton's method on φ as corrector, and a bracketing fallback
/// (a sign change of F in φ near the prediction, refined by bisection)
/// where Newton fails; steps are halved when neither converges or the
/// corrector jumps away from the prediction. Every distinct knot of C₀ is
/// a sample, so no step crosses one. The samples are stored; [`Envelope::at`]
/// interpolates φ linearly between them and refines it by Newton.
/// The connecting developable is in general not rational (§2), so it is
/// represented by this correspondence rather than by control planes.
///
/// ```
/// use developable::prelude::*;
/// use glam::DVec3;
/// // Two circles (radii 1, 2) on one axis in the planes z = 0, z = 1: a cone.
/// fn circle(r: f64, z: f64) -> BSplineCurve {
///     BSplineCurve::ellipse(DVec3::new(0.0, 0.0, z), r * DVec3::X, r * DVec3::Y).unwrap()
/// }
/// let (c0, c1) = (circle(1.0, 0.0), circle(2.0, 1.0));
/// let e = Envelope::trace(&c0, &c1, (0.0, 0.0), TraceOptions::default()).unwrap();
/// let f = e.at(1.3).unwrap();
/// assert!((f.phi - 1.3).abs() < 1e-12);
/// let vertex = f.regression_point.to_cartesian().unwrap();
/// assert!(vertex.distance(DVec3::new(0.0, 0.0, -1.0)) < 1e-12);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Envelope<A, B> {
    c0: A,
    c1: B,
    samples: Vec<(f64, f64)>,
    ends: [TraceEnd; 2],
    tolerance: f64,
    /// The period of φ when C₁ is closed (the length of its domain).
    period: Option<f64>,
}

/// The values of F and its partial derivatives at (θ, φ), with the
/// Cartesian data they came from.
pub(super) struct Eval {
    pub(super) f: f64,
    pub(super) f_theta: f64,
    pub(super) f_phi: f64,
    pub(super) residual: f64,
    pub(super) fold: bool,
    pub(super) p0: DVec3,
    pub(super) d0: DVec3,
    pub(super) p1: DVec3,
    pub(super) d1: DVec3,
}

pub(super) fn det(a: DVec3, b: DVec3, c: DVec3) -> f64 {
    a.dot(b.cross(c))
}

impl<A: PointCurve, B: PointCurve> Envelope<A, B> {
    /// Traces the branch of F(θ, φ) = 0 through `start` = (θ₀, φ₀) over the
    /// whole domain of C₀, forward and backward from θ₀, or on each side
    /// until φ reaches the end of C₁'s domain ([`Envelope::ends`]). When C₁
    /// is closed ([`is_closed`](crate::is_closed)) φ runs on through its seam
    /// periodically and the trace never stops at C₁'s domain end.
    ///
    /// ```text
    /// φ̃ = φₖ + h·φ′(θₖ),  φ ← φ − F/F_φ  (Newton),  else a sign change of F near φ̃
    /// ```
    ///
    /// Errors: a non-finite start or option ([`EnvelopeDefect::NonFinite`]),
    /// `steps_per_span` = 0 or a negative tolerance
    /// ([`Error::InvalidArgument`]), a start outside the domains
    /// ([`Error::ParameterOutOfDomain`]), both curves in one plane
    /// ([`EnvelopeDefect::CoplanarCurves`]), a start with no solution near
    /// it or a branch that is lost ([`EnvelopeDefect::NoConvergence`]),
    /// `F_φ = 0` on the branch ([`EnvelopeDefect::Fold`]), n = 0
    /// ([`EnvelopeDefect::NoTangentPlane`]), and the curves' own errors
    /// (a point at infinity).
    ///
    /// ```
    /// use developable::prelude::*;
    /// use glam::DVec3;
    /// // C₀ = the line (2θ − 1, 0, 0), C₁ = the parabola (2φ − 1, (2φ − 1)², 1) over it
    /// // (a straight C₁ would make F_φ ≡ 0: a fold). The parabola's vertex tangent
    /// // is parallel to the line, so every plane of the family is y = 0.
    /// let c0 = BezierCurve::from_weighted(&[DVec3::new(-1.0, 0.0, 0.0), DVec3::new(1.0, 0.0, 0.0)], &[1.0; 2]).unwrap();
    /// let c1 = BezierCurve::from_weighted(&[DVec3::new(-1.0, 1.0, 1.0), DVec3::new(0.0, -1.0, 1.0),
    ///     DVec3::new(1.0, 1.0, 1.0)], &[1.0; 3]).unwrap();
    /// let e = Envelope::trace(&c0, &c1, (0.5, 0.5), TraceOptions::default()).unwrap();
    /// // The tangent plane along the line touches the parabola at its vertex for every θ.
    /// assert!((e.phi(0.9).unwrap() - 0.5).abs() < 1e-12);
    /// ```
    pub fn trace(c0: &A, c1: &B, start: (f64, f64), options: TraceOptions) -> Result<Self, Error>
    where
        A: Clone,
        B: Clone,
    {
        for value in [start.0, start.1, options.tolerance] {
            if !value.is_finite() {
                return Err(Error::Envelope(EnvelopeDefect::NonFinite { value }));
            }
        }
        if options.steps_per_span == 0 {
            return Err(Error::InvalidArgument {
                what: crate::Argument::Parameter,
                value: 0.0,
            });
        }
        if options.tolerance < 0.0 {
            return Err(Error::InvalidArgument {
                what: crate::Argument::Tolerance,
                value: options.tolerance,
            });
        }
        check_in(start.0, c0.domain(), Parameter::T)?;
        check_in(start.1, c1.domain(), Parameter::U)?;
        check_not_coplanar(c0.control_vectors(), c1.control_vectors())?;
        let mut e = Envelope::untraced(c0, c1, options.tolerance);
        let phi0 = e.correct(start.0, start.1, None)?;
        e.eval(start.0, phi0)?; // fold and tangent-plane checks at the start
        let grid = theta_grid(c0, options.steps_per_span);
        let ahead: Vec<f64> = grid.iter().copied().filter(|&t| t > start.0).collect();
        let behind: Vec<f64> = grid
            .iter()
            .rev()
            .copied()
            .filter(|&t| t < start.0)
            .collect();
        let (back, back_end) = e.follow(start.0, phi0, &behind)?;
        let (fwd, fwd_end) = e.follow(start.0, phi0, &ahead)?;
        let mut samples: Vec<(f64, f64)> = back.into_iter().rev().collect();
        samples.push((start.0, phi0));
        samples.extend(fwd);
        e.samples = samples;
        e.ends = [back_end, fwd_end];
        Ok(e)
    }

    /// The traced samples (θ, φ), in increasing θ; every distinct knot of
    /// C₀ inside the traced range is one of them. For a closed C₁ the φ are
    /// unwrapped (continuous, possibly outside C₁'s domain; C₁ is evaluated
    /// at φ modulo its period).
    ///
    /// ```text
    /// F(θᵢ, φᵢ) = 0 within the trace tolerance
    /// ```
    ///
    /// ```
    /// use developable::prelude::*;
    /// use glam::DVec3;
    /// let c0 = BezierCurve::from_weighted(&[DVec3::new(-1.0, 0.0, 0.0), DVec3::new(1.0, 0.0, 0.0)], &[1.0; 2]).unwrap();
    /// let c1 = BezierCurve::from_weighted(&[DVec3::new(-1.0, 1.0, 1.0), DVec3::new(0.0, -1.0, 1.0),
    ///     DVec3::new(1.0, 1.0, 1.0)], &[1.0; 3]).unwrap();
    /// let e = Envelope::trace(&c0, &c1, (0.5, 0.5), TraceOptions::default()).unwrap();
    /// assert_eq!(e.samples().first().unwrap().0, 0.0);
    /// assert!(e.samples().windows(2).all(|w| w[0].0 < w[1].0));
    /// ```
    #[must_use]
    pub fn samples(&self) -> &[(f64, f64)] {
        &self.samples
    }

    /// Where the trace stopped before and after the start:
    /// [`TraceEnd::Complete`] at the ends of C₀'s domain, or where φ left
    /// C₁'s domain.
    ///
    /// ```text
    /// [end for θ < θ₀, end for θ > θ₀]
    /// ```
    ///
    /// ```
    /// use developable::prelude::*;
    /// use glam::DVec3;
    /// let c0 = BezierCurve::from_weighted(&[DVec3::new(-1.0, 0.0, 0.0), DVec3::new(1.0, 0.0, 0.0)], &[1.0; 2]).unwrap();
    /// let c1 = BezierCurve::from_weighted(&[DVec3::new(-1.0, 1.0, 1.0), DVec3::new(0.0, -1.0, 1.0),
    ///     DVec3::new(1.0, 1.0, 1.0)], &[1.0; 3]).unwrap();
    /// let e = Envelope::trace(&c0, &c1, (0.5, 0.5), TraceOptions::default()).unwrap();
    /// assert_eq!(e.ends(), [TraceEnd::Complete; 2]);
    /// ```
    #[must_use]
    pub fn ends(&self) -> [TraceEnd; 2] {
        self.ends
    }

    /// The θ-interval the trace covers, [θ of the first sample, θ of the last].
    ///
    /// ```text
    /// [θ₋, θ₊] ⊆ domain of C₀
    /// ```
    ///
    /// ```
    /// use developable::prelude::*;
    /// use glam::DVec3;
    /// let c0 = BezierCurve::from_weighted(&[DVec3::new(-1.0, 0.0, 0.0), DVec3::new(1.0, 0.0, 0.0)], &[1.0; 2]).unwrap();
    /// let c1 = BezierCurve::from_weighted(&[DVec3::new(-1.0, 1.0, 1.0), DVec3::new(0.0, -1.0, 1.0),
    ///     DVec3::new(1.0, 1.0, 1.0)], &[1.0; 3]).unwrap();
    /// let e = Envelope::trace(&c0, &c1, (0.5, 0.5), TraceOptions::default()).unwrap();
    /// assert_eq!(e.theta_range(), (0.0, 1.0));
    /// ```
    #[must_use]
    pub fn theta_range(&self) -> (f64, f64) {
        (self.samples[0].0, self.samples[self.samples.len() - 1].0)
    }

    /// The corresponding parameter φ(θ): interpolated linearly between the
    /// samples, then refined by Newton's method on F(θ, ·) (bracketing
    /// between the neighbouring samples' φ as fallback). For a closed C₁
    /// the value is wrapped into C₁'s domain (see [`Envelope::samples`]).
    ///
    /// ```text
    /// F(θ, φ(θ)) = 0
    /// ```
    ///
    /// Errors as [`Envelope::at`].
    ///
    /// ```
    /// use developable::prelude::*;
    /// use glam::DVec3;
    /// let c0 = BezierCurve::from_weighted(&[DVec3::new(-1.0, 0.0, 0.0), DVec3::new(1.0, 0.0, 0.0)], &[1.0; 2]).unwrap();
    /// let c1 = BezierCurve::from_weighted(&[DVec3::new(-1.0, 1.0, 1.0), DVec3::new(0.0, -1.0, 1.0),
    ///     DVec3::new(1.0, 1.0, 1.0)], &[1.0; 3]).unwrap();
    /// let e = Envelope::trace(&c0, &c1, (0.5, 0.5), TraceOptions::default()).unwrap();
    /// assert!((e.phi(0.1).unwrap() - 0.5).abs() < 1e-12);
    /// assert!(e.phi(2.0).is_err());
    /// ```
    pub fn phi(&self, theta: f64) -> Result<f64, Error> {
        if !theta.is_finite() {
            return Err(Error::Envelope(EnvelopeDefect::NonFinite { value: theta }));
        }
        let (start, end) = self.theta_range();
        if !(start..=end).contains(&theta) {
            return Err(Error::ParameterOutOfDomain {
                parameter: Parameter::T,
                value: theta,
                start,
                end,
            });
        }
        let i = self.samples.partition_point(|s| s.0 <= theta);
        let (lo, hi) = if i == 0 {
            (self.samples[0], self.samples[0])
        } else if i == self.samples.len() {
            (self.samples[i - 1], self.samples[i - 1])
        } else {
            (self.samples[i - 1], self.samples[i])
        };
        let guess = if hi.0 > lo.0 {
            lo.1 + (theta - lo.0) / (hi.0 - lo.0) * (hi.1 - lo.1)
        } else {
            lo.1
        };
        let bracket = (lo.1.min(hi.1), lo.1.max(hi.1));
        Ok(self.wrap(self.correct(theta, guess, Some(bracket))?))
    }

    /// φ wrapped into C₁'s domain when C₁ is closed (the identity otherwise).
    pub(crate) fn wrap(&self, phi: f64) -> f64 {
        match self.period {
            Some(p) => {
                let s = self.c1.domain().0;
                let w = s + (phi - s).rem_euclid(p);
                if w >= s + p { s } else { w }
            }
            None => phi,
        }
    }

    /// φ clamped to C₁'s domain when C₁ is open (the identity when closed).
    fn clamp_phi(&self, phi: f64) -> f64 {
        match self.period {
            Some(_) => phi,
            None => {
                let (s, t) = self.c1.domain();
                phi.clamp(s, t)
            }
        }
    }

    /// The first curve C₀.
    pub(crate) fn first(&self) -> &A {
        &self.c0
    }

    /// The second curve C₁.
    pub(crate) fn second(&self) -> &B {
        &self.c1
    }

    /// Everything at θ: φ, φ′, P₀, P₁, the tangent plane, the generator and
    /// the point of regression (formulas at [`EnvelopeFrame`]).
    ///
    /// ```text
    /// s = A/(A − B):  (1 − s)·C₀′ + s·φ′·C₁′ ∥ D   (R = P₀ + s·D)
    /// ```
    ///
    /// Errors: θ non-finite or outside [`Envelope::theta_range`], no
    /// convergence, a fold, n = 0 ([`Error::Envelope`],
    /// [`Error::ParameterOutOfDomain`]).
    ///
    /// ```
    /// use developable::prelude::*;
    /// use glam::DVec3;
    /// let c0 = BezierCurve::from_weighted(&[DVec3::new(-1.0, 0.0, 0.0), DVec3::new(1.0, 0.0, 0.0)], &[1.0; 2]).unwrap();
    /// let c1 = BezierCurve::from_weighted(&[DVec3::new(-1.0, 1.0, 1.0), DVec3::new(0.0, -1.0, 1.0),
    ///     DVec3::new(1.0, 1.0, 1.0)], &[1.0; 3]).unwrap();
    /// let e = Envelope::trace(&c0, &c1, (0.5, 0.5), TraceOptions::default()).unwrap();
    /// let f = e.at(0.25).unwrap();
    /// // The plane y = 0 touches the parabola at its vertex (0, 0, 1), and every
    /// // generator meets the vertex.
    /// assert!(f.generator.contains(Point::from_cartesian(DVec3::new(0.0, 0.0, 1.0)).unwrap()));
    /// assert!(f.tangent_plane.contains(Point::from_cartesian(f.p1).unwrap()));
    /// ```
    pub fn at(&self, theta: f64) -> Result<EnvelopeFrame, Error> {
        let phi = self.phi(theta)?;
        self.frame(theta, phi)
    }

    /// The tangent plane τ(θ) = (n, −n·P₀), n = C₀′ × (P₁ − P₀); see [`Envelope::at`].
    ///
    /// ```text
    /// τ·(P₀, 1) = τ·(P₁, 1) = 0,  τ·(C₀′, 0) = τ·(C₁′, 0) = 0
    /// ```
    ///
    /// ```
    /// use developable::prelude::*;
    /// use glam::DVec3;
    /// let c0 = BezierCurve::from_weighted(&[DVec3::new(-1.0, 0.0, 0.0), DVec3::new(1.0, 0.0, 0.0)], &[1.0; 2]).unwrap();
    /// let c1 = BezierCurve::from_weighted(&[DVec3::new(-1.0, 1.0, 1.0), DVec3::new(0.0, -1.0, 1.0),
    ///     DVec3::new(1.0, 1.0, 1.0)], &[1.0; 3]).unwrap();
    /// let e = Envelope::trace(&c0, &c1, (0.5, 0.5), TraceOptions::default()).unwrap();
    /// let tau = e.tangent_plane(0.7).unwrap();
    /// assert!(tau.coincides(Plane::ZX)); // y = 0
    /// ```
    pub fn tangent_plane(&self, theta: f64) -> Result<Plane, Error> {
        Ok(self.at(theta)?.tangent_plane)
    }

    /// The generator P₀P₁ at θ and its two points; see [`Envelope::at`].
    ///
    /// ```text
    /// g(θ) = P₀ ∨ P₁,  P₀ = C₀(θ),  P₁ = C₁(φ(θ))
    /// ```
    ///
    /// ```
    /// use developable::prelude::*;
    /// use glam::DVec3;
    /// let c0 = BezierCurve::from_weighted(&[DVec3::new(-1.0, 0.0, 0.0), DVec3::new(1.0, 0.0, 0.0)], &[1.0; 2]).unwrap();
    /// let c1 = BezierCurve::from_weighted(&[DVec3::new(-1.0, 1.0, 1.0), DVec3::new(0.0, -1.0, 1.0),
    ///     DVec3::new(1.0, 1.0, 1.0)], &[1.0; 3]).unwrap();
    /// let e = Envelope::trace(&c0, &c1, (0.5, 0.5), TraceOptions::default()).unwrap();
    /// let (g, p0, p1) = e.generator(0.5).unwrap();
    /// assert_eq!(p0, DVec3::ZERO);
    /// assert!(p1.distance(DVec3::new(0.0, 0.0, 1.0)) < 1e-12);
    /// assert!(g.contains(Point::from_cartesian(p1).unwrap()));
    /// ```
    pub fn generator(&self, theta: f64) -> Result<(Line, DVec3, DVec3), Error> {
        let f = self.at(theta)?;
        Ok((f.generator, f.p0, f.p1))
    }

    /// The point of regression R(θ) = (A·P₁ − B·P₀, A − B); see
    /// [`EnvelopeFrame`] and [`Envelope::at`].
    ///
    /// ```text
    /// A = n·(C₀′ × D) = ‖n‖²,  B = φ′·n·(C₁′ × D)
    /// ```
    ///
    /// ```
    /// use developable::prelude::*;
    /// use glam::DVec3;
    /// let c0 = BezierCurve::from_weighted(&[DVec3::new(-1.0, 0.0, 0.0), DVec3::new(1.0, 0.0, 0.0)], &[1.0; 2]).unwrap();
    /// let c1 = BezierCurve::from_weighted(&[DVec3::new(-1.0, 1.0, 1.0), DVec3::new(0.0, -1.0, 1.0),
    ///     DVec3::new(1.0, 1.0, 1.0)], &[1.0; 3]).unwrap();
    /// let e = Envelope::trace(&c0, &c1, (0.5, 0.5), TraceOptions::default()).unwrap();
    /// // φ′ = 0: every generator passes through the parabola's vertex, the cone's apex.
    /// let r = e.regression_point(0.2).unwrap().to_cartesian().unwrap();
    /// assert!(r.distance(DVec3::new(0.0, 0.0, 1.0)) < 1e-12);
    /// ```
    pub fn regression_point(&self, theta: f64) -> Result<Point, Error> {
        Ok(self.at(theta)?.regression_point)
    }

    /// An envelope with no samples yet (for root finding on F before a
    /// trace); the period is set when C₁ is closed.
    pub(super) fn untraced(c0: &A, c1: &B, tolerance: f64) -> Self
    where
        A: Clone,
        B: Clone,
    {
        Envelope {
            c0: c0.clone(),
            c1: c1.clone(),
            samples: Vec::new(),
            ends: [TraceEnd::Complete; 2],
            tolerance,
            period: crate::is_closed(c1).then(|| c1.domain().1 - c1.domain().0),
        }
    }

    /// F and its partials at (θ, φ), with the fold test.
    pub(super) fn eval(&self, theta: f64, phi: f64) -> Result<Eval, Error> {
        let [p0, d0, dd0, _] = self.c0.cartesian_derivatives(theta)?;
        let [p1, d1, dd1, _] = self.c1.cartesian_derivatives(self.wrap(phi))?;
        let d = p1 - p0;
        let f = det(d, d0, d1);
        let f_theta = det(d, dd0, d1);
        let f_phi = det(d, d0, dd1);
        let scale = d.length() * d0.length() * d1.length();
        if d0.cross(d).length() <= DEPENDENCE_TOLERANCE * d0.length() * d.length() || scale == 0.0 {
            return Err(Error::Envelope(EnvelopeDefect::NoTangentPlane {
                theta,
                phi,
            }));
        }
        let residual = f.abs() / scale;
        let fold_scale = d0.length() * (d.length() * dd1.length() + d1.length_squared());
        let fold = f_phi.abs() <= FOLD_TOLERANCE * fold_scale;
        Ok(Eval {
            f,
            f_theta,
            f_phi,
            residual,
            fold,
            p0,
            d0,
            p1,
            d1,
        })
    }

    /// The frame at a solved (θ, φ).
    pub(super) fn frame(&self, theta: f64, phi: f64) -> Result<EnvelopeFrame, Error> {
        let e = self.eval(theta, phi)?;
        if e.fold {
            return Err(Error::Envelope(EnvelopeDefect::Fold { theta, phi }));
        }
        let phi_prime = -e.f_theta / e.f_phi;
        let d = e.p1 - e.p0;
        let n = e.d0.cross(d);
        let a = n.dot(e.d0.cross(d));
        let b = phi_prime * n.dot(e.d1.cross(d));
        let r = DVec4::from(((a * e.p1 - b * e.p0), a - b));
        let undefined = || Error::Envelope(EnvelopeDefect::NoTangentPlane { theta, phi });
        let tangent_plane = Plane::from_homogeneous(DVec4::from((n, -n.dot(e.p0))))?;
        let (q0, q1) = (Point::from_cartesian(e.p0)?, Point::from_cartesian(e.p1)?);
        let generator = Line::from_points(q0, q1).ok_or_else(undefined)?;
        let regression_point = Point::from_homogeneous(r)?;
        Ok(EnvelopeFrame {
            theta,
            phi,
            phi_prime,
            p0: e.p0,
            p1: e.p1,
            tangent_plane,
            generator,
            regression_point,
        })
    }

    /// Solves F(θ, ·) = 0 from `guess`: Newton, then a sign change of F
    /// in `bracket` (or in a window around the guess).
    fn correct(&self, theta: f64, guess: f64, bracket: Option<(f64, f64)>) -> Result<f64, Error> {
        let (s, t) = self.c1.domain();
        let mut phi = self.clamp_phi(guess);
        let mut best = f64::INFINITY;
        for _ in 0..NEWTON_ITERATIONS {
            let e = self.eval(theta, phi)?;
            best = best.min(e.residual);
            if e.residual <= self.tolerance {
                return Ok(phi);
            }
            if e.f_phi == 0.0 {
                break;
            }
            let next = self.clamp_phi(phi - e.f / e.f_phi);
            if !next.is_finite() {
                break;
            }
            phi = next;
        }
        let window = 0.05 * (t - s);
        let (lo, hi) = bracket.unwrap_or((guess - window, guess + window));
        let widen = 1e-3 * (t - s);
        let (lo, hi) = (self.clamp_phi(lo - widen), self.clamp_phi(hi + widen));
        match self.bisect(theta, lo, hi, guess)? {
            Some(phi) => Ok(phi),
            None => Err(Error::Envelope(EnvelopeDefect::NoConvergence {
                theta,
                residual: best,
            })),
        }
    }

    /// The root of F(θ, ·) in [lo, hi] nearest to `guess`, from a scan for
    /// sign changes and bisection; `None` when F keeps its sign.
    fn bisect(&self, theta: f64, lo: f64, hi: f64, guess: f64) -> Result<Option<f64>, Error> {
        const SCAN: usize = 32;
        if !(lo < hi) {
            return Ok(None);
        }
        let at = |k: usize| lo + (hi - lo) * k as f64 / SCAN as f64;
        let mut found: Option<(f64, f64)> = None;
        let mut prev = (lo, self.eval(theta, lo)?.f);
        for k in 1..=SCAN {
            let x = at(k);
            let fx = self.eval(theta, x)?.f;
            if prev.1 == 0.0 || prev.1.signum() != fx.signum() {
                let mid = 0.5 * (prev.0 + x);
                if found.is_none_or(|(a, b)| (mid - guess).abs() < (0.5 * (a + b) - guess).abs()) {
                    found = Some((prev.0, x));
                }
            }
            prev = (x, fx);
        }
        let Some((mut a, mut b)) = found else {
            return Ok(None);
        };
        let mut fa = self.eval(theta, a)?.f;
        for _ in 0..200 {
            let m = 0.5 * (a + b);
            if m <= a || m >= b {
                break;
            }
            let e = self.eval(theta, m)?;
            if e.residual <= self.tolerance {
                return Ok(Some(m));
            }
            if e.f.signum() == fa.signum() && e.f != 0.0 {
                a = m;
                fa = e.f;
            } else {
                b = m;
            }
        }
        let m = 0.5 * (a + b);
        Ok((self.eval(theta, m)?.residual <= self.tolerance).then_some(m))
    }

    /// Continuation from (θ, φ) through the target parameters, in order.
    fn follow(
        &self,
        theta: f64,
        phi: f64,
        targets: &[f64],
    ) -> Result<(Vec<(f64, f64)>, TraceEnd), Error> {
        let (s, t) = self.c1.domain();
        let mut out = Vec::new();
        let (mut th, mut ph) = (theta, phi);
        for &target in targets {
            let mut h = target - th;
            let mut halvings = 0;
            while th != target {
                let e = self.eval(th, ph)?;
                if e.fold {
                    return Err(Error::Envelope(EnvelopeDefect::Fold { theta: th, phi: ph }));
                }
                let slope = -e.f_theta / e.f_phi;
                let next_th = if (th + h - target) * h.signum() > 0.0 {
                    target
                } else {
                    th + h
                };
                let step = next_th - th;
                let raw = ph + step * slope;
                let predicted = self.clamp_phi(raw);
                if raw != predicted && (predicted - ph).abs() <= 1e-9 * (t - s) {
                    // φ is at the end of C₁'s domain and moves on out of it.
                    if self.correct(next_th, predicted, None).is_err() {
                        return Ok((out, TraceEnd::SecondCurveEnds { theta: th }));
                    }
                }
                let bracket = (ph.min(predicted), ph.max(predicted));
                let pad = 2.0 * (predicted - ph).abs();
                let corrected =
                    self.correct(next_th, predicted, Some((bracket.0 - pad, bracket.1 + pad)));
                let accept = match corrected {
                    Ok(p) => {
                        // Reject a jump to another branch: the correction must
                        // be small against the step's own motion in φ.
                        let motion = (predicted - ph).abs() + 1e-6 * (t - s);
                        ((p - predicted).abs() <= motion).then_some(p)
                    }
                    Err(Error::Envelope(EnvelopeDefect::NoConvergence { .. })) => None,
                    Err(other) => return Err(other),
                };
                match accept {
                    Some(p) => {
                        th = next_th;
                        ph = p;
                        if th != target {
                            out.push((th, ph));
                        }
                        h = target - th;
                        halvings = 0;
                    }
                    None if halvings < STEP_HALVINGS => {
                        h = 0.5 * step;
                        halvings += 1;
                    }
                    None if self.period.is_none() && (ph - s).min(t - ph) <= 1e-6 * (t - s) => {
                        return Ok((out, TraceEnd::SecondCurveEnds { theta: th }));
                    }
                    None => {
                        let residual = self.eval(next_th, predicted)?.residual;
                        return Err(Error::Envelope(EnvelopeDefect::NoConvergence {
                            theta: next_th,
                            residual,
                        }));
                    }
                }
            }
            out.push((th, ph));
        }
        Ok((out, TraceEnd::Complete))
    }
}

fn check_in(value: f64, (start, end): (f64, f64), parameter: Parameter) -> Result<(), Error> {
    if (start..=end).contains(&value) {
        Ok(())
    } else {
        Err(Error::ParameterOutOfDomain {
            parameter,
            value,
            start,
            end,
        })
    }
}

/// The θ-grid: every distinct knot of C₀'s domain and `steps` uniform
/// points per span between them.
pub(super) fn theta_grid<A: RationalCurve>(c0: &A, steps: usize) -> Vec<f64> {
    let mut knots = Vec::new();
    c0.visit_bezier_pieces(&mut |a, b, _| {
        if knots.is_empty() {
            knots.push(a);
        }
        knots.push(b);
    });
    let mut grid = vec![knots[0]];
    for w in knots.windows(2) {
        for k in 1..steps {
            grid.push(w[0] + (w[1] - w[0]) * k as f64 / steps as f64);
        }
        grid.push(w[1]);
    }
    grid
}

/// Errors when all control vectors of both curves lie in one plane
/// (rank ≤ 3 of the normalized vectors by Gram–Schmidt).
fn check_not_coplanar(a: &[DVec4], b: &[DVec4]) -> Result<(), Error> {
    let mut basis: Vec<DVec4> = Vec::new();
    let mut largest = 0.0f64;
    for &v in a.iter().chain(b) {
        let mut r = v / v.length();
        for q in &basis {
            r -= q * q.dot(r);
        }
        let size = r.length();
        if basis.len() == 3 {
            largest = largest.max(size);
        } else if size > 1e-9 {
            basis.push(r / size);
        }
    }
    if basis.len() < 3 || largest <= 1e-9 {
        return Err(Error::Envelope(EnvelopeDefect::CoplanarCurves {
            size: largest,
        }));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{BSplineCurve, BezierCurve};

    fn circle(r: f64, z: f64) -> BSplineCurve {
        BSplineCurve::ellipse(DVec3::new(0.0, 0.0, z), r * DVec3::X, r * DVec3::Y).unwrap()
    }

    #[test]
    fn cone_of_two_circles() {
        let e = Envelope::trace(
            &circle(1.0, 0.0),
            &circle(2.0, 1.0),
            (0.0, 0.0),
            TraceOptions::default(),
        )
        .unwrap();
        assert_eq!(e.ends(), [TraceEnd::Complete; 2]);
        assert_eq!(e.theta_range(), (0.0, 4.0));
        for &(t, p) in e.samples() {
            assert!((t - p).abs() < 1e-12, "{t} {p}");
        }
        let f = e.at(2.7).unwrap();
        let r = f.regression_point.to_cartesian().unwrap();
        assert!(r.distance(DVec3::new(0.0, 0.0, -1.0)) < 1e-12);
    }

    #[test]
    fn coplanar_and_bad_input() {
        let c = circle(1.0, 0.0);
        let d = circle(2.0, 0.0);
        assert!(matches!(
            Envelope::trace(&c, &d, (0.0, 0.0), TraceOptions::default()),
            Err(Error::Envelope(EnvelopeDefect::CoplanarCurves { .. }))
        ));
        let d = circle(2.0, 1.0);
        assert!(matches!(
            Envelope::trace(&c, &d, (f64::NAN, 0.0), TraceOptions::default()),
            Err(Error::Envelope(EnvelopeDefect::NonFinite { .. }))
        ));
        assert!(matches!(
            Envelope::trace(&c, &d, (0.0, 9.0), TraceOptions::default()),
            Err(Error::ParameterOutOfDomain { .. })
        ));
        let e = Envelope::trace(&c, &d, (0.0, 0.0), TraceOptions::default()).unwrap();
        assert!(e.at(f64::INFINITY).is_err());
        assert!(e.at(-1.0).is_err());
    }

    #[test]
    fn straight_second_curve_folds() {
        let c0 = BezierCurve::from_weighted(
            &[
                DVec3::ZERO,
                DVec3::new(1.0, 1.0, 0.0),
                DVec3::new(2.0, 0.0, 0.0),
            ],
            &[1.0; 3],
        )
        .unwrap();
        let c1 = BezierCurve::from_weighted(
            &[DVec3::new(0.0, 0.0, 1.0), DVec3::new(2.0, 0.0, 1.0)],
            &[1.0; 2],
        )
        .unwrap();
        assert!(matches!(
            Envelope::trace(&c0, &c1, (0.5, 0.5), TraceOptions::default()),
            Err(Error::Envelope(EnvelopeDefect::Fold { .. }))
        ));
    }
}
