//! The contact of two surfaces along a common boundary curve: positional
//! (G⁰) and tangent-plane (G¹) continuity, as measured deviations
//! ([Pottmann & Farin 1995], §2 and §4: developables joined with a common
//! tangent plane along a generator; [notes](crate::math) §3).
//!
//! [Pottmann & Farin 1995]: https://doi.org/10.1016/0167-8396(94)00031-M

use std::f64::consts::PI;

use glam::DVec3;

use super::RationalSurface;
use crate::projective::DEPENDENCE_TOLERANCE;
use crate::{Continuity, Error, KnotVector};

/// One of the four boundary curves of a surface's parameter rectangle
/// [`t_start`, `t_end`] × [`u_start`, `u_end`] (the domains
/// [`RationalSurface::domain_t`], [`RationalSurface::domain_u`]):
///
/// ```text
/// TStart: u ↦ S(t_start, u)    TEnd: u ↦ S(t_end, u)
/// UStart: t ↦ S(t, u_start)    UEnd: t ↦ S(t, u_end)
/// ```
///
/// For a (2m − 2, 1) developable from a dual curve, `TStart` and `TEnd`
/// are the first and last generators and `UStart`, `UEnd` the sections
/// with the reference planes α and β (for clamped u-knots).
///
/// ```
/// use developable::{Edge, RationalSurface};
/// use glam::{DVec3, DVec4};
/// let p = |x: f64, y: f64, z: f64| DVec4::new(x, y, z, 1.0);
/// // Two unit squares in the plane z = 0, side by side along x = 1.
/// let left = RationalSurface::from_bezier_net(vec![vec![p(0., 0., 0.), p(0., 1., 0.)],
///     vec![p(1., 0., 0.), p(1., 1., 0.)]]).unwrap();
/// let right = RationalSurface::from_bezier_net(vec![vec![p(1., 0., 0.), p(1., 1., 0.)],
///     vec![p(2., 0., 0.), p(2., 1., 0.)]]).unwrap();
/// // Find the shared boundary among all pairs of edges.
/// let shared: Vec<(Edge, Edge)> = Edge::ALL.iter()
///     .flat_map(|&a| Edge::ALL.iter().map(move |&b| (a, b)))
///     .filter(|&(a, b)| left.contact_along(a, &right, b, 1e-9, 1e-9).unwrap().is_g1())
///     .collect();
/// assert_eq!(shared, vec![(Edge::TEnd, Edge::TStart)]); // the line x = 1
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Edge {
    /// t = `t_start`, parameterized by u.
    TStart,
    /// t = `t_end`, parameterized by u.
    TEnd,
    /// u = `u_start`, parameterized by t.
    UStart,
    /// u = `u_end`, parameterized by t.
    UEnd,
}

impl Edge {
    /// The four edges, in the order `TStart`, `TEnd`, `UStart`, `UEnd`.
    ///
    /// ```
    /// use developable::{Edge, RationalSurface};
    /// use glam::DVec4;
    /// let p = |x: f64, y: f64| DVec4::new(x, y, 0.0, 1.0);
    /// let square = RationalSurface::from_bezier_net(vec![vec![p(0., 0.), p(0., 1.)],
    ///     vec![p(1., 0.), p(1., 1.)]]).unwrap();
    /// // Every edge of a flat square meets itself folded back (G⁰, not G¹).
    /// for e in Edge::ALL {
    ///     let c = square.contact_along(e, &square, e, 1e-9, 1e-9).unwrap();
    ///     assert!(c.is_g0() && !c.is_g1() && (c.max_angle.unwrap() - std::f64::consts::PI).abs() < 1e-12);
    /// }
    /// ```
    pub const ALL: [Edge; 4] = [Edge::TStart, Edge::TEnd, Edge::UStart, Edge::UEnd];
}

/// The measured contact of two surfaces along a pair of edges, from
/// [`RationalSurface::contact_along`].
///
/// ```
/// use developable::{Continuity, Edge, RationalSurface};
/// use glam::DVec4;
/// let p = |x: f64, y: f64, z: f64| DVec4::new(x, y, z, 1.0);
/// // A unit square in z = 0 and one folded up by 90° along their common side x = 1.
/// let flat = RationalSurface::from_bezier_net(vec![vec![p(0., 0., 0.), p(0., 1., 0.)],
///     vec![p(1., 0., 0.), p(1., 1., 0.)]]).unwrap();
/// let wall = RationalSurface::from_bezier_net(vec![vec![p(1., 1., 0.), p(1., 0., 0.)],
///     vec![p(1., 1., 1.), p(1., 0., 1.)]]).unwrap();
/// let c = flat.contact_along(Edge::TEnd, &wall, Edge::TStart, 1e-9, 1e-9).unwrap();
/// assert_eq!(c.continuity, Continuity::G0);
/// assert!(c.reversed); // y runs 0 → 1 on one edge, 1 → 0 on the other
/// assert!(c.max_distance < 1e-15);
/// assert!((c.max_angle.unwrap() - std::f64::consts::FRAC_PI_2).abs() < 1e-14);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EdgeContact {
    /// [`Continuity::None`] when the edges do not coincide within the
    /// distance tolerance, [`Continuity::G0`] when they do,
    /// [`Continuity::G1`] when the tangent planes also agree within the
    /// angle tolerance (without folding back). Never [`Continuity::G2`]:
    /// curvatures are not compared.
    pub continuity: Continuity,
    /// Whether the two edges run in opposite directions (the parameter of
    /// one increases where that of the other decreases). `false` unless
    /// the edges coincide, and for edges collapsed to a point.
    pub reversed: bool,
    /// The largest distance from a sample of either edge to the other edge
    /// curve, divided by the size of the model (the diagonal of the
    /// bounding box of both control nets): a two-sided, sampled Hausdorff
    /// distance, 0 for coincident edges up to rounding.
    pub max_distance: f64,
    /// The largest kink angle θ ∈ [0, π] between the two surfaces across
    /// the edge, in radians, over the samples where both have a tangent
    /// plane: 0 for a smooth join, π for a fold (the second surface turning
    /// back over the first). The unit normals differ by min(θ, π − θ) up to
    /// sign. `None` when the edges do not coincide or no sample has two
    /// tangent planes (an edge collapsed to a point, say).
    pub max_angle: Option<f64>,
}

impl EdgeContact {
    /// Whether the edges coincide within the distance tolerance (G⁰ or G¹).
    ///
    /// ```
    /// use developable::{Edge, RationalSurface};
    /// use glam::DVec4;
    /// let p = |x: f64, y: f64, z: f64| DVec4::new(x, y, z, 1.0);
    /// let a = RationalSurface::from_bezier_net(vec![vec![p(0., 0., 0.), p(0., 1., 0.)],
    ///     vec![p(1., 0., 0.), p(1., 1., 0.)]]).unwrap();
    /// let b = RationalSurface::from_bezier_net(vec![vec![p(1., 0., 1e-3), p(1., 1., 1e-3)],
    ///     vec![p(2., 0., 0.), p(2., 1., 0.)]]).unwrap();
    /// // A gap of 1e-3 on a model of diagonal √(4 + 1 + 1e-6): not G⁰ at 1e-6, G⁰ at 1e-3.
    /// assert!(!a.contact_along(Edge::TEnd, &b, Edge::TStart, 1e-6, 1e-3).unwrap().is_g0());
    /// assert!(a.contact_along(Edge::TEnd, &b, Edge::TStart, 1e-3, 1e-3).unwrap().is_g0());
    /// ```
    #[must_use]
    pub fn is_g0(&self) -> bool {
        self.continuity >= Continuity::G0
    }

    /// Whether the surfaces also share their tangent planes along the edge
    /// within the angle tolerance (G¹).
    ///
    /// ```
    /// use developable::{Edge, RationalSurface};
    /// use glam::DVec4;
    /// let p = |x: f64, y: f64, z: f64| DVec4::new(x, y, z, 1.0);
    /// let a = RationalSurface::from_bezier_net(vec![vec![p(0., 0., 0.), p(0., 1., 0.)],
    ///     vec![p(1., 0., 0.), p(1., 1., 0.)]]).unwrap();
    /// // The next square rises with slope 1e-3: a kink of atan(1e-3) ≈ 1e-3 rad.
    /// let b = RationalSurface::from_bezier_net(vec![vec![p(1., 0., 0.), p(1., 1., 0.)],
    ///     vec![p(2., 0., 1e-3), p(2., 1., 1e-3)]]).unwrap();
    /// let c = a.contact_along(Edge::TEnd, &b, Edge::TStart, 1e-9, 1e-2).unwrap();
    /// assert!(c.is_g1() && (c.max_angle.unwrap() - 1e-3f64.atan()).abs() < 1e-15);
    /// assert!(!a.contact_along(Edge::TEnd, &b, Edge::TStart, 1e-9, 1e-4).unwrap().is_g1());
    /// ```
    #[must_use]
    pub fn is_g1(&self) -> bool {
        self.continuity >= Continuity::G1
    }
}

impl RationalSurface {
    /// The contact of this surface along `edge` with `other` along
    /// `other_edge`: do the two boundary curves coincide (G⁰), and do the
    /// surfaces share their tangent plane along them without folding back
    /// (G¹)?
    ///
    /// ```text
    /// G⁰:  max_distance = max over samples of dist(sample, other edge curve) / D ≤ distance_tol
    /// G¹:  G⁰ and max_angle = max over samples of ∠(d_A, −d_B) ≤ angle_tol
    /// ```
    ///
    /// **Sampling.** Each edge is sampled at its knots and at the
    /// N = 2(a + b) + 2 Chebyshev nodes
    ///
    /// ```text
    /// s_k = s₀ + (s₁ − s₀)·(1 − cos(π(k + ½)/N))/2,   k = 0 … N − 1
    /// ```
    ///
    /// inside every non-empty knot span [s₀, s₁] along it (a, b the degrees
    /// of the two edges; as in
    /// [`developability_defect`](crate::developability_defect)). Every
    /// sample of either edge is projected onto the other edge curve (the
    /// closest point: the nearest chord of the other edge's samples, then
    /// Newton's method on (C(s) − P)·C′(s) = 0 kept inside the domain), so
    /// the two edges may be parameterized differently — other knots,
    /// degrees, weights or domains, either direction; the direction is
    /// detected from the edge tangents at the matched points
    /// ([`EdgeContact::reversed`]). The measure is two-sided: an edge that
    /// covers only part of the other is not G⁰.
    ///
    /// **Distances** are relative to the size D of the model: the diagonal
    /// of the bounding box of the finite Cartesian control points of both
    /// nets (and of the edge samples, inside it for positive weights);
    /// everything is computed in coordinates divided by D, so the result
    /// does not depend on the unit or placement of the model.
    ///
    /// **Angles.** At each matched pair of points, `d_A` and `d_B` are the
    /// directions into each surface across the edge (the derivative in the
    /// other parameter, pointing into the domain, with its component along
    /// the edge tangent removed); for a smooth join they are opposite, and
    /// the kink angle θ = ∠(`d_A`, −`d_B`) ∈ [0, π] is the angle between the
    /// tangent planes (θ = π: a fold). Samples where either surface has no
    /// tangent plane (the derivatives dependent within
    /// [`DEPENDENCE_TOLERANCE`](crate::DEPENDENCE_TOLERANCE), as for
    /// [`RationalSurface::normal`], or the edge collapsed to a point) are
    /// left out of the angle.
    ///
    /// **Tolerances.** `distance_tol` is relative to D, `angle_tol` in
    /// radians. Exact data (one surface split in two, conversions of one
    /// dual curve, rotated copies of an analytic patch) meet with distances
    /// and angles at the rounding floor, ≈ 1e-16 … 1e-13: use 1e-9 for
    /// both. Data exchanged through files is usually joined to the
    /// modeller's tolerances, typically 1e-6 … 1e-5 of the model size and
    /// 1e-4 … 1e-2 rad (0.005° … 0.5°).
    ///
    /// Errors: [`Error::InvalidArgument`] for a tolerance that is NaN,
    /// negative or infinite; [`Error::Degenerate`] when an edge
    /// passes through infinity (a sample that is not a finite point, or a
    /// weight that changes sign between two samples).
    ///
    /// ```
    /// use developable::{Continuity, Edge, RationalSurface};
    /// use glam::DVec4;
    /// // Two quarters of the cylinder x² + y² = 4, 0 ≤ z ≤ 3: the second is the
    /// // first turned by 90° about the z-axis; they share the generator at (0, 2).
    /// let w = std::f64::consts::FRAC_1_SQRT_2;
    /// let col = |x: f64, y: f64, c: f64| vec![DVec4::new(c * x, c * y, 0.0, c), DVec4::new(c * x, c * y, 3.0 * c, c)];
    /// let a = RationalSurface::from_bezier_net(vec![col(2.0, 0.0, 1.0), col(2.0, 2.0, w), col(0.0, 2.0, 1.0)]).unwrap();
    /// let b = RationalSurface::from_bezier_net(vec![col(0.0, 2.0, 1.0), col(-2.0, 2.0, w), col(-2.0, 0.0, 1.0)]).unwrap();
    /// let c = a.contact_along(Edge::TEnd, &b, Edge::TStart, 1e-9, 1e-9).unwrap();
    /// assert_eq!(c.continuity, Continuity::G1);
    /// assert!(!c.reversed && c.max_distance < 1e-15 && c.max_angle.unwrap() < 1e-14);
    /// // The bottom circle of one and the top circle of the other do not meet.
    /// let d = a.contact_along(Edge::UStart, &b, Edge::UEnd, 1e-9, 1e-9).unwrap();
    /// assert_eq!((d.continuity, d.max_angle), (Continuity::None, None));
    /// assert!(d.max_distance > 0.5); // z = 0 against z = 3, on a model of diagonal 5
    /// ```
    pub fn contact_along(
        &self,
        edge: Edge,
        other: &RationalSurface,
        other_edge: Edge,
        distance_tol: f64,
        angle_tol: f64,
    ) -> Result<EdgeContact, Error> {
        check_tolerance(distance_tol)?;
        check_tolerance(angle_tol)?;
        let (a, b) = (EdgeView::new(self, edge), EdgeView::new(other, other_edge));
        let per_span = 2 * (a.knots.degree() + b.knots.degree()) + 2;
        let mut samples_a = a.samples(per_span)?;
        let mut samples_b = b.samples(per_span)?;
        // Model coordinates divided by the diagonal of the common box.
        let mut bounds = None;
        for &(lo, hi) in [self.cartesian_bounds(), other.cartesian_bounds()]
            .iter()
            .flatten()
        {
            bounds = Some(union(bounds, lo, hi));
        }
        for (_, jet) in samples_a.iter().chain(&samples_b) {
            bounds = Some(union(bounds, jet.point, jet.point));
        }
        let frame = Frame::of(bounds);
        for (_, jet) in samples_a.iter_mut().chain(samples_b.iter_mut()) {
            *jet = frame.apply(*jet);
        }
        let pairs_ab = a.match_samples(&samples_a, &b, &samples_b, &frame)?;
        let pairs_ba = b.match_samples(&samples_b, &a, &samples_a, &frame)?;
        let max_distance = pairs_ab
            .iter()
            .chain(&pairs_ba)
            .map(|p| p.distance)
            .fold(0.0, f64::max);
        if !(max_distance <= distance_tol) {
            return Ok(EdgeContact {
                continuity: Continuity::None,
                reversed: false,
                max_distance,
                max_angle: None,
            });
        }
        // Orientation: the sign of the summed cosines of the edge tangents
        // at the matched points (robust for closed edges too).
        let mut orientation = 0.0;
        let mut max_angle: Option<f64> = None;
        for pair in pairs_ab.iter().chain(&pairs_ba) {
            let (ta, tb) = (unit(pair.here.tangent), unit(pair.there.tangent));
            if let (Some(ta), Some(tb)) = (ta, tb) {
                orientation += ta.dot(tb);
            }
            if let Some(theta) = kink(&pair.here, &pair.there) {
                max_angle = Some(max_angle.map_or(theta, |m| m.max(theta)));
            }
        }
        let continuity = match max_angle {
            Some(theta) if theta <= angle_tol => Continuity::G1,
            _ => Continuity::G0,
        };
        Ok(EdgeContact {
            continuity,
            reversed: orientation < 0.0,
            max_distance,
            max_angle,
        })
    }
}

/// [`Error::InvalidArgument`] unless the tolerance is finite and ≥ 0.
fn check_tolerance(tol: f64) -> Result<(), Error> {
    if tol >= 0.0 && tol.is_finite() {
        Ok(())
    } else {
        Err(Error::InvalidArgument {
            what: crate::Argument::Tolerance,
            value: tol,
        })
    }
}

/// The box (lo, hi) grown by [lo′, hi′].
fn union(bounds: Option<(DVec3, DVec3)>, lo: DVec3, hi: DVec3) -> (DVec3, DVec3) {
    match bounds {
        None => (lo, hi),
        Some((a, b)) => (a.min(lo), b.max(hi)),
    }
}

/// v/‖v‖ without overflow (divided by its largest component first); `None`
/// for a zero or non-finite v.
fn unit(v: DVec3) -> Option<DVec3> {
    let m = v.abs().max_element();
    if !(m > 0.0 && m.is_finite()) {
        return None;
    }
    let v = v / m;
    Some(v / v.length())
}

/// A point of an edge curve, its first and second derivatives and the
/// derivative across it (model units; the point in frame coordinates
/// once [`Frame::apply`] has mapped it).
#[derive(Clone, Copy, Debug)]
struct Jet {
    /// The point C(s).
    point: DVec3,
    /// C′(s), the derivative along the edge.
    tangent: DVec3,
    /// C″(s).
    second: DVec3,
    /// The derivative in the other parameter, pointing into the domain.
    across: DVec3,
}

/// The similarity x ↦ (x − c)/D of the model's box (centre c, diagonal D;
/// D = 1 for a box of one point).
struct Frame {
    centre: DVec3,
    size: f64,
}

impl Frame {
    fn of(bounds: Option<(DVec3, DVec3)>) -> Frame {
        let Some((lo, hi)) = bounds else {
            return Frame {
                centre: DVec3::ZERO,
                size: 1.0,
            };
        };
        let half = 0.5 * hi - 0.5 * lo;
        let m = half.abs().max_element();
        let diagonal = 2.0 * m * (half / m).length();
        let size = if !(m > 0.0) {
            1.0
        } else if diagonal.is_finite() {
            diagonal
        } else {
            m
        };
        Frame {
            centre: 0.5 * lo + 0.5 * hi,
            size,
        }
    }

    /// The jet with its point in frame coordinates. The derivatives stay
    /// in model units: the angles only use their directions, and Newton's
    /// step divides them by D itself (where that overflows, the search
    /// stops at the best point found).
    fn apply(&self, j: Jet) -> Jet {
        Jet {
            point: (j.point - self.centre) / self.size,
            ..j
        }
    }
}

/// A sample of one edge matched with its closest point on the other.
struct Pair {
    /// The jet at the sample.
    here: Jet,
    /// The jet at the closest point of the other edge.
    there: Jet,
    /// Their distance (in the frame's coordinates).
    distance: f64,
}

/// One edge of one surface as a curve s ↦ S(t, u).
struct EdgeView<'a> {
    surface: &'a RationalSurface,
    edge: Edge,
    /// The parameter held fixed (t for `TStart`/`TEnd`, u otherwise).
    fixed: f64,
    /// The knots along the edge.
    knots: &'a KnotVector,
}

impl<'a> EdgeView<'a> {
    fn new(surface: &'a RationalSurface, edge: Edge) -> EdgeView<'a> {
        let (t0, t1) = surface.domain_t();
        let (u0, u1) = surface.domain_u();
        let (fixed, knots) = match edge {
            Edge::TStart => (t0, &surface.knots_u),
            Edge::TEnd => (t1, &surface.knots_u),
            Edge::UStart => (u0, &surface.knots_t),
            Edge::UEnd => (u1, &surface.knots_t),
        };
        EdgeView {
            surface,
            edge,
            fixed,
            knots,
        }
    }

    /// The surface parameters (t, u) of the edge parameter s.
    fn parameters(&self, s: f64) -> (f64, f64) {
        match self.edge {
            Edge::TStart | Edge::TEnd => (self.fixed, s),
            Edge::UStart | Edge::UEnd => (s, self.fixed),
        }
    }

    /// The jet at s (model coordinates); errors where the surface point is
    /// not finite.
    fn jet(&self, s: f64) -> Result<Jet, Error> {
        let (t, u) = self.parameters(s);
        let d = self.surface.cartesian_partials(t, u)?;
        Ok(match self.edge {
            Edge::TStart => Jet {
                point: d.point,
                tangent: d.s_u,
                second: d.s_uu,
                across: d.s_t,
            },
            Edge::TEnd => Jet {
                point: d.point,
                tangent: d.s_u,
                second: d.s_uu,
                across: -d.s_t,
            },
            Edge::UStart => Jet {
                point: d.point,
                tangent: d.s_t,
                second: d.s_tt,
                across: d.s_u,
            },
            Edge::UEnd => Jet {
                point: d.point,
                tangent: d.s_t,
                second: d.s_tt,
                across: -d.s_u,
            },
        })
    }

    /// The sample parameters in increasing order — the distinct knots in
    /// the domain and `per_span` Chebyshev nodes inside every non-empty
    /// span — with their jets (model coordinates).
    fn samples(&self, per_span: usize) -> Result<Vec<(f64, Jet)>, Error> {
        let (start, end) = self.knots.domain();
        let breaks: Vec<f64> = self
            .knots
            .distinct()
            .into_iter()
            .map(|(k, _)| k)
            .filter(|&k| k >= start && k <= end)
            .collect();
        let mut params = Vec::with_capacity(breaks.len() * (per_span + 1));
        for span in breaks.windows(2) {
            let (lo, hi) = (span[0], span[1]);
            params.push(lo);
            for k in 0..per_span {
                let x = 0.5 * (1.0 - (PI * (k as f64 + 0.5) / per_span as f64).cos());
                params.push(lo + (hi - lo) * x);
            }
        }
        params.push(end);
        // The weight is continuous along the edge: a change of sign between
        // two samples is a passage through infinity.
        let mut previous = 0.0_f64;
        params
            .into_iter()
            .map(|s| {
                let (t, u) = self.parameters(s);
                let w = self.surface.eval_homogeneous(t, u)?.w;
                if w * previous < 0.0 {
                    return Err(Error::Degenerate {
                        what: crate::Undefined::FinitePoint,
                        t,
                        u: Some(u),
                    });
                }
                previous = w;
                Ok((s, self.jet(s)?))
            })
            .collect()
    }

    /// Each of `samples` (of this edge) with its closest point on `other`,
    /// whose samples `other_samples` seed the search.
    fn match_samples(
        &self,
        samples: &[(f64, Jet)],
        other: &EdgeView<'_>,
        other_samples: &[(f64, Jet)],
        frame: &Frame,
    ) -> Result<Vec<Pair>, Error> {
        samples
            .iter()
            .map(|&(_, here)| {
                let (there, distance) = other.closest(here.point, other_samples, frame)?;
                Ok(Pair {
                    here,
                    there,
                    distance,
                })
            })
            .collect()
    }

    /// The closest point of this edge to p (frame coordinates): the jet
    /// there and the distance. Seeded by the nearest chord of `samples`,
    /// refined by Newton's method on g(s) = (C(s) − p)·C′(s), clamped to
    /// the domain; the best point evaluated is returned, so the distance
    /// is never underestimated.
    fn closest(
        &self,
        p: DVec3,
        samples: &[(f64, Jet)],
        frame: &Frame,
    ) -> Result<(Jet, f64), Error> {
        let (start, end) = self.knots.domain();
        let mut best = None::<(Jet, f64)>;
        let keep = |jet: Jet, best: &mut Option<(Jet, f64)>| {
            let d = (jet.point - p).length();
            if best.is_none_or(|(_, b)| d < b) {
                *best = Some((jet, d));
            }
        };
        // The nearest sample and the nearest chord.
        let mut seed = start;
        let mut seed_distance = f64::INFINITY;
        for (k, &(s, jet)) in samples.iter().enumerate() {
            keep(jet, &mut best);
            let Some(&(s1, next)) = samples.get(k + 1) else {
                continue;
            };
            let chord = next.point - jet.point;
            let len2 = chord.length_squared();
            let lambda = if len2 > 0.0 {
                ((p - jet.point).dot(chord) / len2).clamp(0.0, 1.0)
            } else {
                0.0
            };
            let d = (jet.point + lambda * chord - p).length();
            if d < seed_distance {
                seed_distance = d;
                seed = s + lambda * (s1 - s);
            }
        }
        let mut s = seed.clamp(start, end);
        for _ in 0..32 {
            // Off the samples the point may fail to be finite: stop there.
            let Ok(jet) = self.jet(s) else { break };
            let jet = frame.apply(jet);
            keep(jet, &mut best);
            let (r, c1, c2) = (
                jet.point - p,
                jet.tangent / frame.size,
                jet.second / frame.size,
            );
            let g = r.dot(c1);
            let h = c1.length_squared() + r.dot(c2);
            if !(h > 0.0) {
                break;
            }
            let next = (s - g / h).clamp(start, end);
            if !next.is_finite() || (next - s).abs() <= 4.0 * f64::EPSILON * (end - start) {
                break;
            }
            s = next;
        }
        // `samples` is never empty (it holds both ends of the domain).
        best.ok_or(Error::TooFew {
            what: crate::Counted::EdgeSamples,
            min: 1,
            found: 0,
        })
    }
}

/// The kink angle ∠(`d_A`, −`d_B`) ∈ [0, π] at a matched pair, `None` where
/// either surface has no tangent plane. The cross-edge directions lose
/// their components along A's edge tangent.
fn kink(a: &Jet, b: &Jet) -> Option<f64> {
    // Both surfaces need an edge tangent (a collapsed edge has no tangent
    // plane); the common edge direction is A's.
    let e = unit(a.tangent)?;
    unit(b.tangent)?;
    let across = |v: DVec3| {
        let v = unit(v)?;
        let d = v - v.dot(e) * e;
        // |d| is the sine of the angle between the edge and the cross direction.
        (d.length() > DEPENDENCE_TOLERANCE).then(|| d / d.length())
    };
    let (da, db) = (across(a.across)?, across(b.across)?);
    Some(da.cross(db).length().atan2(-da.dot(db)))
}

#[cfg(test)]
mod tests {
    use super::super::fixtures;
    use super::*;
    use crate::{Conversion, ToTensorProduct};
    use glam::DVec4;
    use std::f64::consts::{FRAC_1_SQRT_2, FRAC_PI_2};

    fn contact(a: &RationalSurface, ea: Edge, b: &RationalSurface, eb: Edge) -> EdgeContact {
        a.contact_along(ea, b, eb, 1e-9, 1e-9).unwrap()
    }

    /// The net mapped by a function of the homogeneous vectors.
    fn mapped(s: &RationalSurface, f: impl Fn(DVec4) -> DVec4) -> RationalSurface {
        RationalSurface::new(
            s.knots_t().clone(),
            s.knots_u().clone(),
            s.rows()
                .into_iter()
                .map(|row| row.into_iter().map(&f).collect())
                .collect(),
        )
        .unwrap()
    }

    /// The rotation by 90° about the z-axis.
    fn quarter_turn(v: DVec4) -> DVec4 {
        DVec4::new(-v.y, v.x, v.z, v.w)
    }

    #[test]
    fn neighbouring_cylinder_quarters_are_g1_in_either_direction() {
        // Exact data: distances and angles at the rounding floor (≤ 1e-15, 1e-14).
        let a = fixtures::cylinder(2.0, 3.0);
        let b = mapped(&a, quarter_turn);
        let c = contact(&a, Edge::TEnd, &b, Edge::TStart);
        assert_eq!(c.continuity, Continuity::G1);
        assert!(!c.reversed);
        assert!(
            c.max_distance < 1e-15 && c.max_angle.unwrap() < 1e-14,
            "{c:?}"
        );
        // Symmetric in the two surfaces.
        let d = contact(&b, Edge::TStart, &a, Edge::TEnd);
        assert_eq!((d.continuity, d.reversed), (c.continuity, c.reversed));
        // The generators of b reversed (z from 3 to 0): detected.
        let flipped = RationalSurface::from_bezier_net(
            b.rows()
                .into_iter()
                .map(|row| row.into_iter().rev().collect())
                .collect(),
        )
        .unwrap();
        let e = contact(&a, Edge::TEnd, &flipped, Edge::TStart);
        assert_eq!(e.continuity, Continuity::G1);
        assert!(e.reversed);
        // The transposed neighbour: the same generator is its UStart edge.
        let f = contact(&a, Edge::TEnd, &b.transposed(), Edge::UStart);
        assert_eq!((f.continuity, f.reversed), (Continuity::G1, false));
        // The outer generators, at (2, 0) and (−2, 0), do not meet.
        assert_eq!(
            contact(&a, Edge::TStart, &b, Edge::TEnd).continuity,
            Continuity::None
        );
    }

    #[test]
    fn different_parameterizations_of_the_common_edge() {
        // b's generators reparameterized by the weight ratio 3 of its row
        // u = 1 (u ↦ 3u/(1 + 2u), the same point set), and its u-domain
        // moved to [−1, 4]: the samples no longer correspond by parameter,
        // the closest points do.
        let a = fixtures::cylinder(2.0, 3.0);
        let b = mapped(&a, quarter_turn);
        let rows = b
            .rows()
            .into_iter()
            .map(|row| vec![row[0], 3.0 * row[1]])
            .collect();
        let ku = KnotVector::new(1, vec![-1.0, -1.0, 4.0, 4.0]).unwrap();
        let b = RationalSurface::new(b.knots_t().clone(), ku, rows).unwrap();
        let c = contact(&a, Edge::TEnd, &b, Edge::TStart);
        assert_eq!(c.continuity, Continuity::G1, "{c:?}");
        assert!(
            c.max_distance < 1e-15 && c.max_angle.unwrap() < 1e-14,
            "{c:?}"
        );
    }

    #[test]
    fn curved_edges_parameterized_differently() {
        // The quarter cylinder above z = 0 and its mirror image below, the
        // mirror's circle reparameterized by t ↦ 2t/(1 + t) (row i scaled
        // by 2ⁱ, the same point set): the chords of the samples only seed
        // the closest points, Newton's method finds them to rounding.
        let a = fixtures::cylinder(2.0, 3.0);
        let rows = a
            .rows()
            .into_iter()
            .enumerate()
            .map(|(i, row)| {
                let f = 2f64.powi(i as i32);
                row.into_iter()
                    .map(|v| f * DVec4::new(v.x, v.y, -v.z, v.w))
                    .collect()
            })
            .collect();
        let b = RationalSurface::from_bezier_net(rows).unwrap();
        let c = contact(&a, Edge::UStart, &b, Edge::UStart);
        assert_eq!(c.continuity, Continuity::G1, "{c:?}");
        assert!(!c.reversed);
        assert!(
            c.max_distance < 1e-15 && c.max_angle.unwrap() < 1e-14,
            "{c:?}"
        );
        // Reversed: the circle of b traversed the other way.
        let back = RationalSurface::from_bezier_net(b.rows().into_iter().rev().collect()).unwrap();
        let d = contact(&a, Edge::UStart, &back, Edge::UStart);
        assert_eq!((d.continuity, d.reversed), (Continuity::G1, true), "{d:?}");
        // A circle of radius 2 + 1e-7 below: not G⁰ at 1e-9; at 1e-7 it is,
        // and then the kink is below 1e-6 rad.
        let wider = mapped(&b, |v| {
            DVec4::new(v.x * (1.0 + 5e-8), v.y * (1.0 + 5e-8), v.z, v.w)
        });
        let e = contact(&a, Edge::UStart, &wider, Edge::UStart);
        assert_eq!(e.continuity, Continuity::None);
        let expected = 1e-7 / (4.0f64 * (1.0 + 5e-8) * (1.0 + 5e-8) * 2.0 + 36.0).sqrt();
        assert!(
            (e.max_distance - expected).abs() < 1e-3 * expected,
            "{e:?} vs {expected}"
        );
        let e = a
            .contact_along(Edge::UStart, &wider, Edge::UStart, 1e-7, 1e-6)
            .unwrap();
        assert_eq!(e.continuity, Continuity::G1, "{e:?}");
    }

    #[test]
    fn split_developable_joins_along_the_generator() {
        // A dual cubic split at 0.4 and converted between the same planes,
        // the right half with the row ratio 3 (other generator
        // parameterization): one developable, G¹ across the common generator.
        use crate::{DualBezier, Plane};
        let u = DualBezier::new(vec![
            DVec4::new(1.0, 0.0, 0.2, -1.0),
            DVec4::new(0.3, 1.0, 0.0, -1.0),
            DVec4::new(-1.0, 0.1, 0.4, -1.0),
            DVec4::new(-0.3, -1.0, 0.5, -1.2),
        ])
        .unwrap();
        let beta = Plane::from_equation(0.0, 0.0, 1.0, -0.5).unwrap();
        let (left, right) = u.split(0.4).unwrap();
        let a = left.to_tensor_product(Plane::XY, beta).unwrap();
        let b = right
            .to_tensor_product_with(
                Plane::XY,
                beta,
                &Conversion {
                    ratio: 3.0,
                    ..Conversion::default()
                },
            )
            .unwrap();
        let c = contact(&a, Edge::TEnd, &b, Edge::TStart);
        assert_eq!(c.continuity, Continuity::G1, "{c:?}");
        assert!(
            c.max_distance < 1e-14 && c.max_angle.unwrap() < 1e-12,
            "{c:?}"
        );
        // The sections with α of the two halves meet only at one point.
        assert_eq!(
            contact(&a, Edge::UStart, &b, Edge::UStart).continuity,
            Continuity::None
        );
    }

    #[test]
    fn a_developable_continues_across_its_reference_plane() {
        // The same dual B-spline between α = {z = 0} and β = {z = 0.5}, and
        // between α and β′ = {z = −0.5}: the common edge is the section
        // with α (multi-span, cubic B-spline knots), the halves lie on
        // either side of it (G¹); with β″ = {z = 0.3} on the same side the
        // second patch folds back over the first (θ = π, G⁰).
        use crate::{DualBSpline, Plane};
        let planes = vec![
            DVec4::new(1.0, 0.0, 0.2, -1.0),
            DVec4::new(0.3, 1.0, 0.0, -1.0),
            DVec4::new(-1.0, 0.1, 0.4, -1.0),
            DVec4::new(-0.3, -1.0, 0.5, -1.2),
            DVec4::new(0.5, -0.8, 0.3, -1.0),
        ];
        let spline = DualBSpline::new(KnotVector::clamped_uniform(3, 5).unwrap(), planes).unwrap();
        let plane = |d: f64| Plane::from_equation(0.0, 0.0, 1.0, d).unwrap();
        let up = spline.to_tensor_product(Plane::XY, plane(-0.5)).unwrap();
        let down = spline.to_tensor_product(Plane::XY, plane(0.5)).unwrap();
        let c = contact(&up, Edge::UStart, &down, Edge::UStart);
        assert_eq!(c.continuity, Continuity::G1, "{c:?}");
        assert!(!c.reversed);
        assert!(
            c.max_distance < 1e-14 && c.max_angle.unwrap() < 1e-12,
            "{c:?}"
        );
        let same_side = spline.to_tensor_product(Plane::XY, plane(-0.3)).unwrap();
        let f = contact(&up, Edge::UStart, &same_side, Edge::UStart);
        assert_eq!(f.continuity, Continuity::G0);
        assert!((f.max_angle.unwrap() - PI).abs() < 1e-12, "{f:?}");
    }

    #[test]
    fn kinks_folds_and_gaps_are_measured() {
        // The quarter cylinder ends at the generator x = 0, y = 2 with the
        // tangent direction −x; a flat strip leaving it at the angle φ
        // below that direction makes a kink of φ.
        let a = fixtures::cylinder(2.0, 3.0);
        let p = |x: f64, y: f64, z: f64| DVec4::new(x, y, z, 1.0);
        let strip = |phi: f64, gap: f64| {
            let (dx, dy) = (-phi.cos(), -phi.sin());
            RationalSurface::from_bezier_net(vec![
                vec![p(gap, 2.0, 0.0), p(gap, 2.0, 3.0)],
                vec![p(gap + dx, 2.0 + dy, 0.0), p(gap + dx, 2.0 + dy, 3.0)],
            ])
            .unwrap()
        };
        let c = contact(&a, Edge::TEnd, &strip(0.0, 0.0), Edge::TStart);
        assert_eq!(c.continuity, Continuity::G1, "{c:?}");
        for phi in [1e-6, 0.1, FRAC_PI_2, 3.0] {
            let c = contact(&a, Edge::TEnd, &strip(phi, 0.0), Edge::TStart);
            assert_eq!(c.continuity, Continuity::G0);
            let theta = c.max_angle.unwrap();
            assert!((theta - phi).abs() < 1e-13, "φ = {phi}: θ = {theta}");
            // The angle tolerance decides.
            let loose = a
                .contact_along(Edge::TEnd, &strip(phi, 0.0), Edge::TStart, 1e-9, 1.1 * phi)
                .unwrap();
            assert_eq!(loose.continuity, Continuity::G1);
        }
        // Folded straight back (φ = π): the tangent planes agree up to sign,
        // but it is no smooth join.
        let fold = contact(&a, Edge::TEnd, &strip(PI, 0.0), Edge::TStart);
        assert_eq!(fold.continuity, Continuity::G0);
        assert!((fold.max_angle.unwrap() - PI).abs() < 1e-13);
        // A gap of 1e-6 along x: the relative distance is 1e-6/D, with D the
        // diagonal of the common box [−1 + 1e-6, 2] × [0, 2] × [0, 3].
        let diagonal = ((3.0f64 - 1e-6).powi(2) + 4.0 + 9.0).sqrt();
        let g = a
            .contact_along(Edge::TEnd, &strip(0.0, 1e-6), Edge::TStart, 1e-9, 1e-9)
            .unwrap();
        assert_eq!((g.continuity, g.max_angle), (Continuity::None, None));
        let expected = 1e-6 / diagonal;
        assert!((g.max_distance - expected).abs() < 1e-6 * expected, "{g:?}");
        let g = a
            .contact_along(Edge::TEnd, &strip(0.0, 1e-6), Edge::TStart, 1e-6, 1e-9)
            .unwrap();
        assert_eq!(g.continuity, Continuity::G1);
    }

    #[test]
    fn partial_overlap_is_not_g0() {
        // b's generator covers only z ∈ [0, 1.5] of a's: the distance from
        // a's samples above 1.5 to b's edge reaches 1.5/D.
        let a = fixtures::cylinder(2.0, 3.0);
        let b = mapped(&fixtures::cylinder(2.0, 1.5), quarter_turn);
        let c = contact(&a, Edge::TEnd, &b, Edge::TStart);
        assert_eq!(c.continuity, Continuity::None);
        let d = contact(&b, Edge::TStart, &a, Edge::TEnd);
        assert_eq!(d.continuity, Continuity::None);
        assert!((c.max_distance - d.max_distance).abs() < 1e-15);
        assert!(c.max_distance > 0.2, "{c:?}");
    }

    #[test]
    fn the_seam_of_a_closed_cylinder() {
        // The full circle as a rational quadratic B-spline of 9 control
        // points: the generators t = 0 and t = 1 coincide, G¹ across the seam.
        let w = FRAC_1_SQRT_2;
        let circle = [
            (1.0, 0.0, 1.0),
            (1.0, 1.0, w),
            (0.0, 1.0, 1.0),
            (-1.0, 1.0, w),
            (-1.0, 0.0, 1.0),
            (-1.0, -1.0, w),
            (0.0, -1.0, 1.0),
            (1.0, -1.0, w),
            (1.0, 0.0, 1.0),
        ];
        let kt = KnotVector::new(
            2,
            vec![0., 0., 0., 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1., 1., 1.],
        )
        .unwrap();
        let rows: Vec<Vec<DVec3>> = circle
            .iter()
            .map(|&(x, y, _)| vec![DVec3::new(x, y, 0.0), DVec3::new(x, y, 2.0)])
            .collect();
        let weights: Vec<Vec<f64>> = circle.iter().map(|&(_, _, c)| vec![c, c]).collect();
        let s = RationalSurface::from_weighted(kt, KnotVector::bezier(1).unwrap(), &rows, &weights)
            .unwrap();
        let c = contact(&s, Edge::TStart, &s, Edge::TEnd);
        assert_eq!(c.continuity, Continuity::G1, "{c:?}");
        assert!(!c.reversed);
        // The bottom circle against itself: G⁰ (a fold onto itself), with
        // every point matched (a closed edge, 4 spans).
        let d = contact(&s, Edge::UStart, &s, Edge::UStart);
        assert_eq!(d.continuity, Continuity::G0);
        assert!(!d.reversed && d.max_distance == 0.0);
        assert!((d.max_angle.unwrap() - PI).abs() < 1e-14);
    }

    #[test]
    fn collapsed_edges_have_no_angle() {
        // Two quarters of the cone z² = x² + y² meeting at the apex (their
        // UStart edges, each collapsed to the origin): G⁰ with no tangent
        // plane to compare; along the common generator they are G¹.
        let a = fixtures::cone_to_apex();
        let b = mapped(&a, quarter_turn);
        let c = contact(&a, Edge::UStart, &b, Edge::UStart);
        assert_eq!(c.continuity, Continuity::G0);
        assert_eq!((c.reversed, c.max_angle), (false, None));
        assert_eq!(c.max_distance, 0.0);
        let g = contact(&a, Edge::TEnd, &b, Edge::TStart);
        assert_eq!(g.continuity, Continuity::G1, "{g:?}");
    }

    #[test]
    fn multi_span_edges_of_a_general_surface() {
        // The general fixture (unclamped u-knots; 3 spans in t, 2 in u)
        // against itself with every homogeneous vector scaled by −2.5 (the
        // same surface): every edge meets its copy at distance 0 up to
        // rounding, folded (θ = π).
        let s = fixtures::general();
        let t = mapped(&s, |v| -2.5 * v);
        for e in Edge::ALL {
            let c = contact(&s, e, &t, e);
            assert_eq!(c.continuity, Continuity::G0, "{e:?}: {c:?}");
            assert!(c.max_distance < 1e-15);
            assert!((c.max_angle.unwrap() - PI).abs() < 1e-12);
            assert!(!c.reversed);
        }
        // Scale-free: the same figures for the model in other units.
        let big = mapped(&s, |v| (v.truncate() * 1e8).extend(v.w));
        let far = mapped(&s, |v| v + DVec4::new(50.0 * v.w, 0.0, 0.0, 0.0));
        let c = contact(&s, Edge::UEnd, &far, Edge::UEnd);
        assert_eq!(c.continuity, Continuity::None);
        let c2 = contact(
            &big,
            Edge::UEnd,
            &mapped(&big, |v| v + DVec4::new(50e8 * v.w, 0.0, 0.0, 0.0)),
            Edge::UEnd,
        );
        assert!(
            (c.max_distance - c2.max_distance).abs() < 1e-12,
            "{c:?} {c2:?}"
        );
    }

    #[test]
    fn tiny_and_huge_models() {
        // Scaling by powers of two is exact: the same figures at 2⁻⁵⁰⁰
        // (squares of the coordinates underflow) and 2³⁰ (coordinates beyond
        // 1e12 times the weight count as infinite, [notes](crate::math) §1).
        let a = fixtures::cylinder(2.0, 3.0);
        let b = mapped(&a, quarter_turn);
        let reference = contact(&a, Edge::TEnd, &b, Edge::TStart);
        let kinked = mapped(&b, |v| DVec4::new(v.x, v.y + 0.01 * v.x, v.z, v.w));
        let kink = contact(&a, Edge::TEnd, &kinked, Edge::TStart);
        assert_eq!(kink.continuity, Continuity::G0);
        for k in [2f64.powi(-500), 2f64.powi(30)] {
            let scale = |v: DVec4| (v.truncate() * k).extend(v.w);
            let (sa, sb) = (mapped(&a, scale), mapped(&b, scale));
            let c = contact(&sa, Edge::TEnd, &sb, Edge::TStart);
            assert_eq!(c.continuity, Continuity::G1, "scale {k}: {c:?}");
            assert!(c.max_distance <= 1e-15 && c.max_angle.unwrap() <= 1e-14);
            assert_eq!(c.reversed, reference.reversed);
            let d = contact(&sa, Edge::TEnd, &mapped(&kinked, scale), Edge::TStart);
            assert_eq!(d.continuity, Continuity::G0);
            let (theta, expected) = (d.max_angle.unwrap(), kink.max_angle.unwrap());
            assert!(
                (theta - expected).abs() < 1e-14,
                "scale {k}: {theta} vs {expected}"
            );
        }
    }

    #[test]
    fn bad_tolerances_and_edges_through_infinity() {
        let s = fixtures::cylinder(1.0, 1.0);
        for bad in [f64::NAN, -1e-9, f64::INFINITY, f64::NEG_INFINITY] {
            assert!(matches!(
                s.contact_along(Edge::TEnd, &s, Edge::TEnd, bad, 1e-9),
                Err(Error::InvalidArgument { .. })
            ));
            assert!(matches!(
                s.contact_along(Edge::TEnd, &s, Edge::TEnd, 1e-9, bad),
                Err(Error::InvalidArgument { .. })
            ));
        }
        assert!(
            s.contact_along(Edge::TEnd, &s, Edge::TEnd, 0.0, 0.0)
                .is_ok()
        );
        // The through-infinity fixture: its edges t = const pass through
        // infinity at u = 1/2, between two samples (the weight 1 − 2u
        // changes sign): an error, not a huge or NaN figure.
        let far = fixtures::through_infinity();
        assert!(matches!(
            far.contact_along(Edge::TStart, &s, Edge::TEnd, 1e-9, 1e-9),
            Err(Error::Degenerate { .. })
        ));
        assert!(matches!(
            s.contact_along(Edge::TStart, &far, Edge::TEnd, 1e-9, 1e-9),
            Err(Error::Degenerate { .. })
        ));
        // Its edges u = 0 and u = 1 are finite: measured, finite results.
        let c = far
            .contact_along(Edge::UStart, &far, Edge::UEnd, 1e-9, 1e-9)
            .unwrap();
        assert_eq!(c.continuity, Continuity::None);
        assert!(c.max_distance.is_finite());
    }
}
