//! The developable connecting two planar curves, approximated to a stated
//! tolerance by G¹ (2, 1) or G² (4, 1) Hermite patches of the exact
//! envelope ([Pottmann & Farin 1995], §6, Fig. 10–11; [notes](crate::math) §6).
//!
//! [Pottmann & Farin 1995]: https://doi.org/10.1016/0167-8396(94)00031-M

use glam::{DVec3, DVec4};

use crate::design::cap::{CapSource, CurveEnd, EndCap};
use crate::design::cusp_jet::{CuspUnit, Side, cusp_unit};
use crate::design::hermite_g2::conic_weight;
use crate::design::join::join_patches;
use crate::error::ConnectDefect;
use crate::{
    Argument, BSplineCurve, CurveForm, DualBezier, Envelope, EnvelopeJet, Error, HermiteEnd, Plane,
    Point, PointCurve, RationalCurve, RationalSurface, ToTensorProduct, TraceOptions, direct_patch,
    hermite_g2_cubic, is_closed, plane_of,
};

/// The geometric continuity of a [`connect`] result at its breakpoints.
///
/// ```
/// use developable::Smoothness;
/// assert_ne!(Smoothness::G1, Smoothness::G2);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Smoothness {
    /// Tangent planes agree along the shared generators: (2, 1) patches.
    G1,
    /// Osculating cones agree as well: (4, 1) patches (class-3 dual cubics).
    G2,
}

/// What [`connect`] is asked for.
///
/// ```text
/// max over the boundaries of dist(row, curve) ≤ tolerance,   max angle(τ_surface, τ_exact) ≤ angle_tolerance
/// ```
///
/// ```
/// use developable::{ConnectOptions, Smoothness};
/// let o = ConnectOptions::new(Smoothness::G2, 1e-6);
/// assert_eq!(o.max_patches, 256);
/// assert!(o.angle_tolerance.is_infinite() && o.patches.is_none());
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ConnectOptions {
    /// G¹ (2, 1) or G² (4, 1) patches.
    pub continuity: Smoothness,
    /// The largest distance, in the curves' units, of each boundary row
    /// from its curve, measured both ways (positive, finite).
    pub tolerance: f64,
    /// The largest angle in radians between the surface's tangent plane
    /// along a generator and the exact envelope's there (positive; ∞: not
    /// a criterion, only measured).
    pub angle_tolerance: f64,
    /// The most patches the adaptive refinement may use (at least 1).
    pub max_patches: usize,
    /// `Some(n)`: exactly n patches with breakpoints uniform in C₀'s
    /// parameter from its start (no refinement, no cusp breakpoints; the
    /// tolerances are not enforced, only measured).
    pub patches: Option<usize>,
    /// A start pair (θ₀, φ₀) of the correspondence; `None`: the automatic
    /// start for convex curves ([`Envelope::trace_convex`]).
    pub start: Option<(f64, f64)>,
    /// Error samples per patch and boundary (at least 4; the largest is
    /// refined by a parabolic step).
    pub samples: usize,
    /// Open curves whose ends do not correspond: `true` appends conical
    /// end caps ([`EndCap`]), `false` reports
    /// [`ConnectDefect::IncompatibleEnd`].
    pub end_caps: bool,
}

impl ConnectOptions {
    /// The options with this continuity and distance tolerance: no angle
    /// criterion, at most 256 patches, adaptive, automatic start, 12
    /// samples per patch (refined by golden-section search), no end caps.
    #[must_use]
    pub fn new(continuity: Smoothness, tolerance: f64) -> ConnectOptions {
        ConnectOptions {
            continuity,
            tolerance,
            angle_tolerance: f64::INFINITY,
            max_patches: 256,
            patches: None,
            start: None,
            samples: 12,
            end_caps: false,
        }
    }
}

/// The result of [`connect`]: the surface and everything a user needs to
/// trust it without checking.
///
/// ```text
/// S(t, 0) ≈ C₀(t),  S(t, 1) ≈ C₁(φ(t)),  t ∈ [breakpoints₀, breakpoints_N]
/// ```
///
/// ```
/// use developable::prelude::*;
/// use glam::DVec3;
/// // Circles of radii 1 and 2 on one axis: the cone, exact with the four knot spans.
/// let c0 = BSplineCurve::ellipse(DVec3::ZERO, DVec3::X, DVec3::Y).unwrap();
/// let c1 = BSplineCurve::ellipse(DVec3::Z, 2.0 * DVec3::X, 2.0 * DVec3::Y).unwrap();
/// let c: Connection = connect(&c0, &c1, &ConnectOptions::new(Smoothness::G1, 1e-9)).unwrap();
/// assert!(c.closed && c.caps.is_empty() && c.cusps.is_empty());
/// assert!(c.max_boundary_error[0].max(c.max_boundary_error[1]) < 1e-14);
/// assert_eq!(c.surface.point(0.0, 1.0).unwrap(), c1.point(0.0).unwrap());
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Connection {
    /// The developable: degree (2, 1) or (4, 1), t the parameter of C₀,
    /// row u = 0 in the plane of C₀, row u = 1 in the plane of C₁.
    pub surface: RationalSurface,
    /// The continuity at the interior breakpoints.
    pub continuity: Smoothness,
    /// The distinct t-knots of the surface, in order (parameters of C₀).
    pub breakpoints: Vec<f64>,
    /// The cusps of the exact envelope's line of regression
    /// ([`Envelope::cusps`]), parameters of C₀.
    pub cusps: Vec<f64>,
    /// The measured largest distances of the rows u = 0 and u = 1 from C₀
    /// and C₁ (both ways).
    pub max_boundary_error: [f64; 2],
    /// The measured largest angle (radians) between the surface's and the
    /// exact envelope's tangent planes.
    pub max_angle_error: f64,
    /// Whether C₀ is closed (then so is the surface: its first and last
    /// generators coincide).
    pub closed: bool,
    /// The conical end caps, in t order (only with
    /// [`ConnectOptions::end_caps`]); their spans are part of `surface`
    /// and of `breakpoints`, outside C₀'s domain when the cap covers the
    /// rest of C₁.
    pub caps: Vec<EndCap>,
}

impl Connection {
    /// The number of patches (spans between breakpoints).
    ///
    /// ```text
    /// patches = breakpoints.len() − 1
    /// ```
    ///
    /// ```
    /// use developable::prelude::*;
    /// use glam::DVec3;
    /// let c0 = BSplineCurve::ellipse(DVec3::ZERO, DVec3::X, DVec3::Y).unwrap();
    /// let c1 = BSplineCurve::ellipse(DVec3::Z, 1.5 * DVec3::X, 0.8 * DVec3::Y).unwrap();
    /// let mut o = ConnectOptions::new(Smoothness::G2, 1.0);
    /// o.patches = Some(8);
    /// let c = connect(&c0, &c1, &o).unwrap();
    /// assert_eq!(c.patches(), 8);
    /// assert_eq!(c.surface.knots_t().distinct().len(), c.patches() + 1);
    /// ```
    #[must_use]
    pub fn patches(&self) -> usize {
        self.breakpoints.len().saturating_sub(1)
    }
}

/// One patch over [a, b] of C₀'s parameter with its measured errors.
pub(super) struct Span {
    pub(super) a: f64,
    pub(super) b: f64,
    pub(super) patch: RationalSurface,
    pub(super) distance: [f64; 2],
    pub(super) angle: f64,
}

/// The developable connecting two planar curves C₀ and C₁ (rational
/// B-splines, open or closed, in parallel or non-parallel planes, either
/// running in either direction), approximated to the options' tolerances
/// ([Pottmann & Farin 1995], §6).
///
/// 1. The planes α of C₀ and β of C₁ ([`plane_of`], deviation ≤ the
///    distance tolerance) are the reference planes of every patch.
/// 2. The exact envelope is traced ([`Envelope::trace_convex`], or from
///    the start pair given).
/// 3. Breakpoints start at C₀'s domain ends, its knots and the cusps of
///    the line of regression ([`Envelope::cusps`]); on every span the
///    Hermite data of the envelope at its ends give one patch: the direct
///    (2, 1) patch ([`direct_patch`]) for G¹, the class-3 dual cubic
///    ([`hermite_g2_cubic`]) converted to (4, 1) for G². Where the data
///    are conical (the points of regression on the other end's
///    generator), G¹ uses the dual conic with the curvature-matched
///    weight, so cones and cylinders come out exact. For G², the two
///    spans at a cusp breakpoint share a jet chosen to minimise their
///    error instead of the envelope's own (the class-3 cubic cannot
///    follow the cusp's stationary osculating plane: order 4 instead of
///    2; [notes](crate::math) §6); they are settled first.
/// 4. Each patch's errors are **measured** against the exact curves and
///    envelope at `samples` parameters (foot points by Newton's method,
///    the largest refined by a parabolic step); a span over tolerance, or
///    without a solution, is bisected — until every span meets the
///    tolerances or `max_patches` is reached.
/// 5. The patches are joined into one NURBS surface, every interior knot
///    of multiplicity = degree (C⁰ in t, G¹/G² geometrically).
///
/// ```text
/// F(θ, φ) = det[C₁(φ) − C₀(θ), C₀′(θ), C₁′(φ)] = 0,   τ(θ) = (n, −n·C₀(θ)),  n = C₀′ × (C₁(φ) − C₀(θ))
/// ```
///
/// **Errors**: an invalid option ([`Error::InvalidArgument`]); a curve
/// that is not planar, or degenerate ([`plane_of`]); the errors of the
/// trace (coplanar curves, a fold, no start); open curves whose ends do
/// not correspond without [`ConnectOptions::end_caps`]
/// ([`ConnectDefect::IncompatibleEnd`]: the end tangents do not meet); a span that cannot be refined
/// further or a tolerance not met within `max_patches`
/// ([`ConnectDefect::ToleranceNotMet`] with the figures reached); the
/// interval errors of the patches in uniform mode
/// ([`Error::HermiteInterval`]).
///
/// ```
/// use developable::prelude::*;
/// use developable::{connect, ConnectOptions, Smoothness};
/// use glam::DVec3;
/// // Two coaxial circles (radii 1 and 2, planes z = 0 and z = 1): a cone.
/// fn circle(r: f64, z: f64) -> BSplineCurve {
///     BSplineCurve::ellipse(DVec3::new(0.0, 0.0, z), r * DVec3::X, r * DVec3::Y).unwrap()
/// }
/// for continuity in [Smoothness::G1, Smoothness::G2] {
///     let c = connect(&circle(1.0, 0.0), &circle(2.0, 1.0), &ConnectOptions::new(continuity, 1e-9)).unwrap();
///     assert!(c.closed && c.max_boundary_error[1] < 1e-13);
///     assert_eq!(c.breakpoints, vec![0.0, 1.0, 2.0, 3.0, 4.0]); // the knots suffice
///     let p = c.surface.point(0.7, 0.4).unwrap();
///     assert!((p.x.hypot(p.y) - (1.0 + p.z)).abs() < 1e-13); // on the cone r = 1 + z
/// }
/// ```
///
/// [Pottmann & Farin 1995]: https://doi.org/10.1016/0167-8396(94)00031-M
pub fn connect(
    c0: &BSplineCurve,
    c1: &BSplineCurve,
    options: &ConnectOptions,
) -> Result<Connection, Error> {
    check_options(options)?;
    let alpha = plane_of(c0, options.tolerance)?;
    let beta = plane_of(c1, options.tolerance)?;
    let trace = TraceOptions::default();
    let env = match options.start {
        Some(start) => Envelope::trace(c0, c1, start, trace)?,
        None => Envelope::trace_convex(c0, c1, trace)?,
    };
    let closed = is_closed(c0);
    let gaps = check_ends(&env, c0, c1, closed, options.end_caps)?;
    let cusps = env.cusps()?;
    let (ts, te) = env.theta_range();
    let mut ctx = Context::new(&env, [c0, c1], [alpha, beta], options);
    let spans = match options.patches {
        Some(n) => {
            let mut spans = Vec::with_capacity(n);
            for k in 0..n {
                let a = ts + (te - ts) * k as f64 / n as f64;
                let b = if k + 1 == n {
                    te
                } else {
                    ts + (te - ts) * (k + 1) as f64 / n as f64
                };
                spans.push(
                    ctx.candidate(a, b)
                        .and_then(|c| ctx.span_of(c))
                        .map_err(|e| Error::HermiteInterval {
                            index: k,
                            cause: Box::new(e),
                        })?,
                );
            }
            spans
        }
        None => {
            let breaks = initial_breakpoints(c0, &cusps, ts, te);
            let mut all = breaks.clone();
            let mut fixed = Vec::new();
            if options.continuity == Smoothness::G2 {
                for (at, unit) in cusp_units(&ctx, &breaks, &cusps, closed, options) {
                    ctx.cusp_jets.push((at, unit.jet));
                    if closed && at == ts {
                        ctx.cusp_jets.push((te, unit.jet));
                    }
                    all.extend(unit.ends);
                    fixed.extend(unit.spans);
                }
                all.sort_by(f64::total_cmp);
                all.dedup();
            }
            let intervals = all
                .windows(2)
                .map(|w| (w[0], w[1]))
                .filter(|&(a, b)| !fixed.iter().any(|s: &Span| s.a == a && s.b == b))
                .collect();
            let mut spans = refine(&ctx, intervals, &cusps, options, fixed.len())?;
            spans.append(&mut fixed);
            spans
        }
    };
    let mut spans = spans;
    let mut caps = Vec::new();
    for gap in gaps.into_iter().flatten() {
        let (cap, source) = gap.source(c0, c1, alpha, beta, options)?;
        let (lo, hi) = cap.t_range;
        let mut initial = vec![lo, hi];
        let (sa, sb) = source.curve.domain();
        for (k, _) in source.curve.knot_vector().distinct() {
            if k > sa && k < sb {
                let t = source.t0 + (k - source.s0) / source.sigma;
                if t > lo + CUSP_SNAP * (hi - lo) && t < hi - CUSP_SNAP * (hi - lo) {
                    initial.push(t);
                }
            }
        }
        initial.sort_by(f64::total_cmp);
        let intervals = initial.windows(2).map(|w| (w[0], w[1])).collect();
        let mut capped = refine(&source, intervals, &[], options, spans.len())?;
        spans.append(&mut capped);
        caps.push(cap);
    }
    spans.sort_by(|x, y| x.a.total_cmp(&y.a));
    // The joined net takes each shared column from the earlier patch: where
    // the later patch's first column is not exactly the same point (data
    // conical only to a tolerance), its row moves by about that gap, which
    // is added to its measured error.
    for k in 1..spans.len() {
        for j in 0..2 {
            let gap = (spans[k - 1].patch.point(1.0, j as f64)?
                - spans[k].patch.point(0.0, j as f64)?)
            .length();
            spans[k].distance[j] += gap;
        }
    }
    caps.sort_by(|x, y| x.t_range.0.total_cmp(&y.t_range.0));
    let mut breakpoints: Vec<f64> = spans.iter().map(|s| s.a).collect();
    breakpoints.push(spans.last().map_or(te, |s| s.b));
    let patches: Vec<RationalSurface> = spans.iter().map(|s| s.patch.clone()).collect();
    let surface = join_patches(&patches, &breakpoints)?;

    let fold = |f: fn(&Span) -> f64| spans.iter().map(f).fold(0.0, f64::max);
    Ok(Connection {
        surface,
        continuity: options.continuity,
        breakpoints,
        cusps,
        max_boundary_error: [fold(|s| s.distance[0]), fold(|s| s.distance[1])],
        max_angle_error: fold(|s| s.angle),
        closed,
        caps,
    })
}

fn check_options(o: &ConnectOptions) -> Result<(), Error> {
    if !(o.tolerance > 0.0 && o.tolerance.is_finite()) {
        return Err(Error::InvalidArgument {
            what: Argument::Tolerance,
            value: o.tolerance,
        });
    }
    if !(o.angle_tolerance > 0.0) {
        return Err(Error::InvalidArgument {
            what: Argument::Tolerance,
            value: o.angle_tolerance,
        });
    }
    for (count, min) in [
        (o.max_patches, 1),
        (o.samples, 4),
        (o.patches.unwrap_or(1), 1),
    ] {
        if count < min || count > CONNECT_MAX_PATCHES {
            return Err(Error::InvalidArgument {
                what: Argument::Count,
                value: count as f64,
            });
        }
    }
    Ok(())
}

/// The largest patch count and sample count [`connect`] accepts.
pub const CONNECT_MAX_PATCHES: usize = 1 << 16;

/// What the trace leaves uncovered at one end of C₀.
#[derive(Clone, Copy, Debug)]
enum Gap {
    /// C₀ ends first at `theta` (= its domain end) with C₁ at `phi`: the
    /// cone from C₀(θ) over C₁ from φ onwards, in the direction `sigma`.
    RestOfC1 {
        end: CurveEnd,
        theta: f64,
        phi: f64,
        sigma: f64,
        length: f64,
    },
    /// C₁ ends first at C₀'s `theta`: the cone from C₁'s end point over C₀
    /// from θ to C₀'s domain end `limit`.
    RestOfC0 {
        end: CurveEnd,
        theta: f64,
        phi: f64,
        limit: f64,
    },
}

impl Gap {
    /// The cap and the source of its spans.
    fn source<'a>(
        self,
        c0: &'a BSplineCurve,
        c1: &'a BSplineCurve,
        alpha: Plane,
        beta: Plane,
        o: &ConnectOptions,
    ) -> Result<(EndCap, CapSource<'a>), Error> {
        Ok(match self {
            Gap::RestOfC1 {
                end,
                theta,
                phi,
                sigma,
                length,
            } => {
                let vertex = c0.point(theta)?;
                // Before C₀'s start the cap runs backwards in t.
                let t_range = match end {
                    CurveEnd::Start => (theta - length, theta),
                    CurveEnd::End => (theta, theta + length),
                };
                let far = phi
                    + sigma
                        * (if end == CurveEnd::Start {
                            -length
                        } else {
                            length
                        });
                let cap = EndCap {
                    at: end,
                    vertex: Point::from_cartesian(vertex)?,
                    vertex_on: 0,
                    covered: (phi.min(far), phi.max(far)),
                    t_range,
                };
                let source = CapSource {
                    curve: c1,
                    row: 1,
                    vertex,
                    t0: theta,
                    s0: phi,
                    sigma,
                    periodic: false,
                    alpha,
                    beta,
                    continuity: o.continuity,
                    samples: o.samples,
                };
                (cap, source)
            }
            Gap::RestOfC0 {
                end,
                theta,
                phi,
                limit,
            } => {
                let vertex = c1.point(phi)?;
                let t_range = (theta.min(limit), theta.max(limit));
                let cap = EndCap {
                    at: end,
                    vertex: Point::from_cartesian(vertex)?,
                    vertex_on: 1,
                    covered: t_range,
                    t_range,
                };
                let source = CapSource {
                    curve: c0,
                    row: 0,
                    vertex,
                    t0: theta,
                    s0: theta,
                    sigma: 1.0,
                    periodic: false,
                    alpha,
                    beta,
                    continuity: o.continuity,
                    samples: o.samples,
                };
                (cap, source)
            }
        })
    }
}

/// Open curves: the correspondence must pair C₀'s ends with C₁'s ends, or
/// (with caps) the gaps at both ends; a closed C₀ must be traced whole.
fn check_ends(
    env: &Envelope<BSplineCurve, BSplineCurve>,
    c0: &BSplineCurve,
    c1: &BSplineCurve,
    closed: bool,
    caps: bool,
) -> Result<[Option<Gap>; 2], Error> {
    let (a0, b0) = c0.domain();
    let (a1, b1) = c1.domain();
    let (ts, te) = env.theta_range();
    let tol = 1e-9;
    if closed {
        // The trace must run over the whole domain; φ wraps with C₁.
        if ts > a0 + tol * (b0 - a0) || te < b0 - tol * (b0 - a0) {
            let start_short = ts > a0 + tol * (b0 - a0);
            let theta = if start_short { ts } else { te };
            return Err(Error::Connect(ConnectDefect::IncompatibleEnd {
                end: usize::from(!start_short),
                theta,
                phi: env.phi(theta)?,
            }));
        }
        return Ok([None, None]);
    }
    let mut gaps = [None, None];
    for (k, (end, theta, limit)) in [(CurveEnd::Start, ts, a0), (CurveEnd::End, te, b0)]
        .into_iter()
        .enumerate()
    {
        let frame = env.at(theta)?;
        let phi = frame.phi;
        let at_end = (phi - a1).abs().min((phi - b1).abs()) <= tol * (b1 - a1);
        let on_end = (theta - limit).abs() <= tol * (b0 - a0);
        if on_end && at_end {
            continue;
        }
        if !caps {
            return Err(Error::Connect(ConnectDefect::IncompatibleEnd {
                end: k,
                theta,
                phi,
            }));
        }
        gaps[k] = Some(if !on_end {
            Gap::RestOfC0 {
                end,
                theta,
                phi,
                limit,
            }
        } else {
            // Continue C₁ the way the correspondence runs (backwards at the start).
            let forward = frame.phi_prime > 0.0;
            let sigma: f64 = if forward { 1.0 } else { -1.0 };
            let length = match (end, forward) {
                (CurveEnd::End, true) => b1 - phi,
                (CurveEnd::End, false) => phi - a1,
                (CurveEnd::Start, true) => phi - a1,
                (CurveEnd::Start, false) => b1 - phi,
            };
            Gap::RestOfC1 {
                end,
                theta,
                phi,
                sigma,
                length,
            }
        });
    }
    Ok(gaps)
}

/// Distance, relative to the θ-range, within which a cusp is represented by
/// a knot of C₀ (or a domain end) instead of a breakpoint of its own: two
/// breakpoints that close make a span whose patch is built from nearly
/// equal data (no conic segment, rounding-level developability).
const CUSP_SNAP: f64 = 1e-4;

/// The ends of the trace, the distinct knots of C₀ not within [`CUSP_SNAP`]
/// of them, and the cusps not within [`CUSP_SNAP`] of those, without near
/// duplicates (1e-9 of the range).
fn initial_breakpoints(c0: &BSplineCurve, cusps: &[f64], ts: f64, te: f64) -> Vec<f64> {
    let snap = CUSP_SNAP * (te - ts);
    let mut v: Vec<f64> = vec![ts, te];
    // Knots too close to an end of the trace (e.g. where C₁ ends just past
    // one) would make a span too short to carry a patch.
    v.extend(
        c0.knot_vector()
            .distinct()
            .into_iter()
            .map(|(k, _)| k)
            .filter(|&k| k - ts > snap && te - k > snap),
    );
    let fixed = v.clone();
    v.extend(
        cusps
            .iter()
            .copied()
            .filter(|&c| fixed.iter().all(|&k| (k - c).abs() > snap)),
    );
    v.sort_by(f64::total_cmp);
    let eps = 1e-9 * (te - ts);
    let mut out: Vec<f64> = Vec::with_capacity(v.len());
    for t in v {
        match out.last() {
            Some(&l) if t - l <= eps => {
                if t == te {
                    *out.last_mut().expect("non-empty") = te;
                }
            }
            _ => out.push(t),
        }
    }
    out
}

/// The shared jets at the cusp breakpoints of a G² connection
/// ([`cusp_unit`]), with the spans next to them: each side of a cusp
/// breakpoint reaches at most to the neighbouring breakpoint, or halfway
/// to it when that is a cusp breakpoint too; a closed curve's start is
/// also its end. A cusp whose [`cusp_unit`] fails is left out (its
/// breakpoint keeps the envelope's jet).
fn cusp_units(
    ctx: &Context<'_>,
    breaks: &[f64],
    cusps: &[f64],
    closed: bool,
    o: &ConnectOptions,
) -> Vec<(f64, CuspUnit)> {
    let n = breaks.len();
    let (ts, te) = (breaks[0], breaks[n - 1]);
    let snap = CUSP_SNAP * (te - ts);
    let near_cusp = |t: f64| cusps.iter().any(|&c| (c - t).abs() <= snap);
    let at_cusp = |i: usize| {
        near_cusp(breaks[i])
            || (closed && (i == 0 || i == n - 1) && (near_cusp(ts) || near_cusp(te)))
    };
    let limit = |near: f64, other: usize| {
        if at_cusp(other) {
            0.5 * (near + breaks[other])
        } else {
            breaks[other]
        }
    };
    let mut out = Vec::new();
    for (i, &at) in breaks.iter().enumerate() {
        if !at_cusp(i) || (closed && i == n - 1) {
            continue;
        }
        let mut sides = Vec::with_capacity(2);
        if i > 0 {
            sides.push(Side {
                near: at,
                limit: limit(at, i - 1),
            });
        } else if closed {
            sides.push(Side {
                near: te,
                limit: limit(te, n - 2),
            });
        }
        if i + 1 < n {
            sides.push(Side {
                near: at,
                limit: limit(at, i + 1),
            });
        }
        // A cusp whose jet cannot be chosen (an envelope jet that fails
        // inside a side) keeps the envelope's jet: the refinement then
        // treats it as before.
        if let Ok(unit) = cusp_unit(ctx, at, &sides, o) {
            out.push((at, unit));
        }
    }
    out
}

/// Order of convergence assumed for a span that ends at a cusp of the line
/// of regression (measured: ≈ 2 for G², 4 for G¹ on the headline case).
fn cusp_order(c: Smoothness) -> f64 {
    match c {
        Smoothness::G1 => 4.0,
        Smoothness::G2 => 2.0,
    }
}

/// Order assumed away from cusps (measured: 4 for G¹, 6 for G²; taken a
/// little lower so that a split rarely falls short).
fn smooth_order(c: Smoothness) -> f64 {
    match c {
        Smoothness::G1 => 4.0,
        Smoothness::G2 => 6.0,
    }
}

/// Adaptive refinement until every span meets the tolerances. A span over
/// tolerance with error e is split by an error model e ∝ hᵖ aiming at 0.7
/// of the tolerance: at a cusp end (p from [`cusp_order`]) the child next
/// to the cusp gets the predicted length, elsewhere the span is cut into
/// k = ⌈(e/0.7·tol)^{1/p}⌉ equal parts (p from [`smooth_order`], 2 ≤ k ≤ 8).
/// A span without a patch is bisected. Spans are screened first by the
/// row → curve distances alone (stopping at the first sample over the
/// tolerance); only candidates get the full measurement.
fn refine<S: SpanSource>(
    ctx: &S,
    intervals: Vec<(f64, f64)>,
    cusps: &[f64],
    o: &ConnectOptions,
    fixed: usize,
) -> Result<Vec<Span>, Error> {
    let (Some(&(ts, _)), Some(&(_, te))) = (intervals.first(), intervals.last()) else {
        return Ok(Vec::new());
    };
    let mut pending: Vec<(f64, f64)> = intervals.into_iter().rev().collect();
    let mut done: Vec<Span> = Vec::new();
    let eps = 1e-9 * (te - ts);
    let snap = CUSP_SNAP * (te - ts);
    let at_cusp = |t: f64| cusps.iter().any(|&c| (c - t).abs() <= snap);
    while let Some((a, b)) = pending.pop() {
        let count = fixed + done.len() + pending.len() + 1;
        // The span measured in full when it passes the screen; otherwise
        // the screened distance and the candidate, measured only if the
        // refinement has to stop here.
        let (error, measured, unmeasured) = match ctx.candidate(a, b) {
            Ok(c) => {
                let screened = ctx.screen(&c, o.tolerance)?;
                if screened <= o.tolerance {
                    let s = ctx.span_of(c)?;
                    let e = s.distance[0].max(s.distance[1]) / o.tolerance;
                    (e.max(s.angle / o.angle_tolerance), Some(s), None)
                } else {
                    (screened / o.tolerance, None, Some(c))
                }
            }
            Err(_) => (f64::INFINITY, None, None),
        };
        if error <= 1.0
            && let Some(s) = measured
        {
            done.push(s);
            continue;
        }
        // Where to cut.
        let cuts: Vec<f64> = if !error.is_finite() {
            vec![0.5]
        } else if at_cusp(a) || at_cusp(b) {
            let f = (0.7 / error)
                .powf(1.0 / cusp_order(ctx.continuity()))
                .clamp(0.1, 0.5);
            match (at_cusp(a), at_cusp(b)) {
                (true, true) => vec![f, 1.0 - f],
                (true, false) => vec![f],
                _ => vec![1.0 - f],
            }
        } else {
            let k = (error / 0.7)
                .powf(1.0 / smooth_order(ctx.continuity()))
                .ceil()
                .clamp(2.0, 8.0);
            (1..k as usize).map(|i| i as f64 / k).collect()
        };
        if count + cuts.len() > o.max_patches || b - a < 4.0 * eps {
            let span = match (measured, unmeasured) {
                (Some(s), _) => Some(s),
                (None, Some(c)) => Some(ctx.span_of(c)?),
                _ => None,
            };
            let (distance, angle) = span.map_or((f64::INFINITY, f64::INFINITY), |s| {
                (s.distance[0].max(s.distance[1]), s.angle)
            });
            return Err(Error::Connect(ConnectDefect::ToleranceNotMet {
                patches: count,
                theta: a,
                distance,
                angle,
            }));
        }
        let mut points = vec![a];
        points.extend(cuts.iter().map(|f| a + f * (b - a)));
        points.push(b);
        for w in points.windows(2).rev() {
            pending.push((w[0], w[1]));
        }
    }
    Ok(done)
}

/// A family of spans that [`refine`] can build and measure: the envelope
/// between the curves, or an end cap.
/// One candidate span: its patch over [a, b] of the surface's parameter and
/// the parameters (p(a), p(b)) of the covered curve at its ends (C₁'s φ for
/// the envelope, unwrapped across a closed C₁'s seam; the cap's own curve).
pub(super) struct Candidate {
    pub(super) patch: RationalSurface,
    pub(super) rows: [BSplineCurve; 2],
    pub(super) range: (f64, f64, f64, f64),
}

impl Candidate {
    pub(super) fn new(patch: RationalSurface, range: (f64, f64, f64, f64)) -> Result<Self, Error> {
        let rows = [patch.column_curve(0)?, patch.column_curve(1)?];
        Ok(Candidate { patch, rows, range })
    }
}

/// Samples of [`SpanSource::screen`] (the middle first: a Hermite span's
/// error peaks inside).
const SCREEN: [f64; 7] = [0.5, 0.25, 0.75, 0.125, 0.375, 0.625, 0.875];

/// A family of spans that [`refine`] can build and measure: the envelope
/// between the curves, or an end cap. The sources differ in their patches
/// and in what a sample compares; screening and the measurement are shared.
pub(super) trait SpanSource {
    /// G¹ or G².
    fn continuity(&self) -> Smoothness;
    /// Samples per patch of the full measurement.
    fn samples(&self) -> usize;
    /// The candidate patch over [a, b].
    fn candidate(&self, a: f64, b: f64) -> Result<Candidate, Error>;
    /// The distance of row j from its curve at the local parameter s: row →
    /// curve (the foot point of the row point), and with `both` also curve
    /// → row (from the curve point at the proportional parameter).
    fn row_error(&self, c: &Candidate, s: f64, j: usize, both: bool) -> Result<f64, Error>;
    /// The angle between the patch's tangent plane along the generator at
    /// s and the exact one.
    fn angle_error(&self, c: &Candidate, s: f64) -> Result<f64, Error>;

    /// The largest row → curve distance over [`SCREEN`], stopping at the
    /// first sample above `limit` (a cheap test before [`SpanSource::span_of`]).
    fn screen(&self, c: &Candidate, limit: f64) -> Result<f64, Error> {
        let mut worst = 0.0f64;
        for s in SCREEN {
            worst = worst
                .max(self.row_error(c, s, 0, false)?)
                .max(self.row_error(c, s, 1, false)?);
            if worst > limit {
                break;
            }
        }
        Ok(worst)
    }

    /// The measured span: both rows' distances both ways and the angle at
    /// [`SpanSource::samples`] interior samples, each maximum refined by
    /// [`refine_max`].
    fn span_of(&self, c: Candidate) -> Result<Span, Error> {
        let n = self.samples();
        // Interior samples; the ends are the exact data (0).
        let at = |f: &dyn Fn(f64) -> Result<f64, Error>| {
            (0..=n)
                .map(|k| {
                    if k == 0 || k == n {
                        Ok(0.0)
                    } else {
                        f(k as f64 / n as f64)
                    }
                })
                .collect::<Result<Vec<f64>, Error>>()
        };
        let v = [
            at(&|s| self.row_error(&c, s, 0, true))?,
            at(&|s| self.row_error(&c, s, 1, true))?,
            at(&|s| self.angle_error(&c, s))?,
        ];
        let distance = [
            refine_max(&v[0], |s| self.row_error(&c, s, 0, true))?,
            refine_max(&v[1], |s| self.row_error(&c, s, 1, true))?,
        ];
        let angle = refine_max(&v[2], |s| self.angle_error(&c, s))?;
        let (a, b, ..) = c.range;
        Ok(Span {
            a,
            b,
            patch: c.patch,
            distance,
            angle,
        })
    }
}

/// What every span needs.
pub(super) struct Context<'a> {
    pub(super) env: &'a Envelope<BSplineCurve, BSplineCurve>,
    c0: &'a BSplineCurve,
    c1: &'a BSplineCurve,
    alpha: Plane,
    beta: Plane,
    closed1: bool,
    continuity: Smoothness,
    samples: usize,
    /// The shared jets chosen at cusp breakpoints ([`cusp_unit`]), by
    /// parameter (a closed curve's start cusp also at the trace's end).
    cusp_jets: Vec<(f64, EnvelopeJet)>,
}

impl<'a> Context<'a> {
    /// The context of the envelope between `curves` with reference planes
    /// `planes` (α of C₀, β of C₁), no cusp jets yet.
    pub(super) fn new(
        env: &'a Envelope<BSplineCurve, BSplineCurve>,
        curves: [&'a BSplineCurve; 2],
        planes: [Plane; 2],
        options: &ConnectOptions,
    ) -> Self {
        Context {
            env,
            c0: curves[0],
            c1: curves[1],
            alpha: planes[0],
            beta: planes[1],
            closed1: is_closed(curves[1]),
            continuity: options.continuity,
            samples: options.samples,
            cusp_jets: Vec::new(),
        }
    }

    /// The jet at a breakpoint: the one chosen for a cusp there, otherwise
    /// the envelope's.
    fn jet(&self, t: f64) -> Result<EnvelopeJet, Error> {
        match self.cusp_jets.iter().find(|(at, _)| *at == t) {
            Some((_, j)) => Ok(*j),
            None => self.env.jet(t),
        }
    }

    /// The candidate over [a, b] from these jets at its ends.
    pub(super) fn candidate_from(
        &self,
        a: f64,
        b: f64,
        ja: &EnvelopeJet,
        jb: &EnvelopeJet,
    ) -> Result<Candidate, Error> {
        let (patch, (pa, pb)) = self.patch(ja, jb)?;
        Candidate::new(patch, (a, b, pa, pb))
    }

    /// The patch between two jets, and φ at its ends.
    fn patch(
        &self,
        ja: &EnvelopeJet,
        jb: &EnvelopeJet,
    ) -> Result<(RationalSurface, (f64, f64)), Error> {
        let (ca, cb) = (ja.osculating_cone()?, jb.osculating_cone()?);
        let patch = match self.continuity {
            Smoothness::G2 => {
                hermite_g2_cubic(&ca, &cb)?.to_tensor_product(self.alpha, self.beta)?
            }
            Smoothness::G1 => {
                if let Some((m, w)) = conic_weight(&ca, &cb)? {
                    let (t0, t1) = (ca.control_vectors()[0], cb.control_vectors()[0]);
                    DualBezier::new(vec![t0, w * m, t1])?
                        .to_tensor_product(self.alpha, self.beta)?
                } else {
                    let end =
                        |f: &crate::EnvelopeFrame| HermiteEnd::new(f.generator, f.tangent_plane);
                    direct_patch(self.alpha, self.beta, end(&ja.frame), end(&jb.frame))?
                }
            }
        };
        Ok((patch, self.unwrapped(ja.frame.phi, jb.frame.phi)))
    }

    /// φ at a span's ends, unwrapped next to each other for a closed C₁ (a
    /// span may cross C₁'s seam).
    pub(super) fn unwrapped(&self, pa: f64, pb: f64) -> (f64, f64) {
        if !self.closed1 {
            return (pa, pb);
        }
        let (s, e) = self.c1.domain();
        let period = e - s;
        (
            pa,
            pa + (pb - pa + 0.5 * period).rem_euclid(period) - 0.5 * period,
        )
    }

    /// The exact envelope's tangent plane at C₀'s parameter θ, θ clamped to
    /// the traced range (a foot point may lie a rounding beyond a span that
    /// ends where the trace does).
    fn exact_plane(&self, theta: f64) -> Result<DVec4, Error> {
        let (ts, te) = self.env.theta_range();
        Ok(self
            .env
            .at(theta.clamp(ts, te))?
            .tangent_plane
            .homogeneous())
    }

    /// The foot point on its curve of row j's point at s, from the curve
    /// parameter `guess` (Newton's method, [`foot`]): (parameter, distance).
    pub(super) fn row_foot(
        &self,
        c: &Candidate,
        s: f64,
        j: usize,
        guess: f64,
    ) -> Result<(f64, f64), Error> {
        let (a, b, pa, pb) = c.range;
        let x = c.rows[j].point(s)?;
        if j == 0 {
            foot(self.c0, x, guess, a.min(b), a.max(b), false)
        } else {
            foot(self.c1, x, guess, pa.min(pb), pa.max(pb), self.closed1)
        }
    }

    /// C₁'s parameter wrapped into its domain when C₁ is closed.
    fn wrap1(&self, phi: f64) -> f64 {
        let (s, e) = self.c1.domain();
        if self.closed1 {
            s + (phi - s).rem_euclid(e - s)
        } else {
            phi
        }
    }
}

impl SpanSource for Context<'_> {
    fn continuity(&self) -> Smoothness {
        self.continuity
    }

    fn samples(&self) -> usize {
        self.samples
    }

    fn candidate(&self, a: f64, b: f64) -> Result<Candidate, Error> {
        self.candidate_from(a, b, &self.jet(a)?, &self.jet(b)?)
    }

    fn row_error(&self, c: &Candidate, s: f64, j: usize, both: bool) -> Result<f64, Error> {
        let (a, b, pa, pb) = c.range;
        let row = &c.rows[j];
        let x = row.point(s)?;
        Ok(if j == 0 {
            let theta = a + s * (b - a);
            let (_, d) = foot(self.c0, x, theta, a.min(b), a.max(b), false)?;
            if both {
                d.max(foot(row, self.c0.point(theta)?, s, 0.0, 1.0, false)?.1)
            } else {
                d
            }
        } else {
            let phi = pa + s * (pb - pa);
            let (_, d) = foot(self.c1, x, phi, pa.min(pb), pa.max(pb), self.closed1)?;
            if both {
                d.max(foot(row, self.c1.point(self.wrap1(phi))?, s, 0.0, 1.0, false)?.1)
            } else {
                d
            }
        })
    }

    fn angle_error(&self, c: &Candidate, s: f64) -> Result<f64, Error> {
        let (a, b, ..) = c.range;
        let [x0, r0, ..] = c.rows[0].cartesian_derivatives(s)?;
        let [x1, r1, ..] = c.rows[1].cartesian_derivatives(s)?;
        let (th, _) = foot(self.c0, x0, a + s * (b - a), a.min(b), a.max(b), false)?;
        Ok(angle_between(
            plane_normal(x1 - x0, r0, r1),
            self.exact_plane(th)?.truncate(),
        ))
    }
}

/// The normal of a patch's tangent plane along a generator g from the two
/// rows' tangents there (the longer cross product: a row may be a cone's
/// vertex, with zero tangent).
pub(super) fn plane_normal(g: DVec3, r0: DVec3, r1: DVec3) -> DVec3 {
    let (n0, n1) = (r0.cross(g), r1.cross(g));
    if n0.length() >= n1.length() { n0 } else { n1 }
}

/// The unsigned angle between two planes' normals, in [0, π/2].
pub(super) fn angle_between(a: DVec3, b: DVec3) -> f64 {
    a.cross(b).length().atan2(a.dot(b).abs())
}

/// Golden-section iterations per bracket of [`refine_max`]: the bracket of
/// width 2/n shrinks to 0.618⁸ ≈ 2 % of it, then a parabola through the
/// last three points gives the peak (exact for a quadratic peak; the value
/// is never taken below the evaluated ones).
const GOLDEN_ITERATIONS: usize = 8;

/// The largest of the samples `v` (at s = k/n) refined by golden-section
/// search in the brackets [s_{k−1}, s_{k+1}] of the largest interior local
/// maximum and of the second if it is within 10 % of it (a sampled maximum of a smooth error lies up to 1/(2n)
/// from the true one and falls short by up to ~ (π/2n)²/2 of it: 0.2 % for
/// n = 24); never below the largest sample.
fn refine_max(v: &[f64], at: impl Fn(f64) -> Result<f64, Error>) -> Result<f64, Error> {
    let n = v.len() - 1;
    let mut peaks: Vec<usize> = (1..n)
        .filter(|&k| v[k] >= v[k - 1] && v[k] >= v[k + 1])
        .collect();
    peaks.sort_by(|&x, &y| v[y].total_cmp(&v[x]));
    let mut best = v.iter().copied().fold(0.0, f64::max);
    let phi = 0.5 * (5f64.sqrt() - 1.0);
    let top = peaks.first().map_or(0.0, |&k| v[k]);
    for &k in peaks.iter().take(2).filter(|&&k| v[k] >= 0.9 * top) {
        let (mut lo, mut hi) = ((k - 1) as f64 / n as f64, (k + 1) as f64 / n as f64);
        let mut x1 = hi - phi * (hi - lo);
        let mut x2 = lo + phi * (hi - lo);
        let (mut f1, mut f2) = (at(x1)?, at(x2)?);
        for _ in 0..GOLDEN_ITERATIONS {
            if f1 >= f2 {
                hi = x2;
                (x2, f2) = (x1, f1);
                x1 = hi - phi * (hi - lo);
                f1 = at(x1)?;
            } else {
                lo = x1;
                (x1, f1) = (x2, f2);
                x2 = lo + phi * (hi - lo);
                f2 = at(x2)?;
            }
        }
        best = best.max(f1).max(f2);
        // Parabolic step through (lo or hi side), x1, x2 and the better end.
        let (xa, xb) = (x1.min(x2), x1.max(x2));
        let (fa, fb) = if x1 <= x2 { (f1, f2) } else { (f2, f1) };
        let xc = if fa >= fb { lo } else { hi };
        let fc = at(xc)?;
        let (p, q, r) = ((xa, fa), (xb, fb), (xc, fc));
        let den = (q.0 - p.0) * (q.0 - r.0) * (r.0 - p.0);
        if den != 0.0 {
            let num = (q.0 - p.0).powi(2) * (q.1 - r.1) - (q.0 - r.0).powi(2) * (q.1 - p.1);
            let den2 = (q.0 - p.0) * (q.1 - r.1) - (q.0 - r.0) * (q.1 - p.1);
            if den2 != 0.0 {
                let vertex = (q.0 - 0.5 * num / den2).clamp(lo, hi);
                best = best.max(at(vertex)?);
            }
        }
        best = best.max(fc);
    }
    Ok(best)
}

/// The foot point of x on the curve near `guess` within [lo, hi] widened
/// by half its length (periodic for a closed curve): Newton's method on
/// (C(t) − x)·C′(t) = 0; returns (t, distance).
pub(super) fn foot<C: PointCurve>(
    curve: &C,
    x: DVec3,
    guess: f64,
    lo: f64,
    hi: f64,
    periodic: bool,
) -> Result<(f64, f64), Error> {
    let (s, e) = curve.domain();
    let pad = 0.5 * (hi - lo);
    let (lo, hi) = if periodic {
        (lo - pad, hi + pad)
    } else {
        ((lo - pad).max(s), (hi + pad).min(e))
    };
    let wrap = |t: f64| {
        if periodic {
            s + (t - s).rem_euclid(e - s)
        } else {
            t
        }
    };
    let mut t = guess.clamp(lo, hi);
    let mut best = (t, f64::INFINITY);
    let mut h = [DVec4::ZERO; 3];
    for _ in 0..16 {
        curve.derivatives_into(wrap(t), &mut h)?;
        let [p, d, dd] = crate::curve::cartesian_from_homogeneous(h).ok_or(Error::Degenerate {
            what: crate::Undefined::FinitePoint,
            t: wrap(t),
            u: None,
        })?;
        let r = p - x;
        let dist = r.length();
        // Any curve point bounds the distance from above.
        if dist < best.1 {
            best = (t, dist);
        }
        let f = r.dot(d);
        let fp = d.dot(d) + r.dot(dd);
        if !(fp > 0.0) {
            break;
        }
        let next = (t - f / fp).clamp(lo, hi);
        if (next - t).abs() <= 1e-9 * (e - s) {
            // Newton converges quadratically: the next iterate is the foot
            // to ~1e-18 of the range; its distance, not t's (which is off
            // by |C′|·|Δt|), is the one to keep.
            let dist = (curve.point(wrap(next))? - x).length();
            if dist < best.1 {
                best = (next, dist);
            }
            break;
        }
        t = next;
    }
    Ok((wrap(best.0), best.1))
}
