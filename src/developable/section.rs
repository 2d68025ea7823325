//! Planar sections of developables (the intersection property), their
//! dual, the cones over point curves, and the two-view design helper
//! ([Pottmann & Farin 1995], §4; [notes](crate::math) §3).
//!
//! [Pottmann & Farin 1995]: https://doi.org/10.1016/0167-8396(94)00031-M

use crate::error::{ReferencePlane, TwoViewDefect};
use crate::{Element, ElementDefect, Error, INCIDENCE_TOLERANCE, Line, Plane, Point};

/// The control and frame lines of a planar section (`SectionLines`): the
/// section plane γ meets each control plane Dᵢ* and frame plane Fᵢ* in a
/// line; the section curve's control points and frame points lie on them
/// (eq. 10). Dually, for a curve of points and a point γ, the lines γ ∨ Dᵢ
/// and γ ∨ Fᵢ.
#[derive(Clone, Debug, PartialEq)]
pub struct SectionLines {
    /// γ ∩ Dᵢ*, one per control element.
    pub control: Vec<Line>,
    /// γ ∩ Fᵢ* (Fᵢ = Dᵢ + Dᵢ₊₁), one per leg.
    pub frames: Vec<Line>,
}

/// [`SectionLines`] of control vectors and an element γ of the same kind.
pub(crate) fn section_lines_of<E: Element>(
    control: &[glam::DVec4],
    gamma: E,
) -> Result<SectionLines, Error> {
    let line =
        |e: E, what, index| E::line_of(e, gamma).ok_or(Error::DegenerateElement { what, index });
    let lines = control
        .iter()
        .enumerate()
        .map(|(i, v)| line(E::from_vector(*v)?, ElementDefect::SectionPlaneCoincides, i))
        .collect::<Result<Vec<_>, _>>()?;
    let frames = control
        .windows(2)
        .enumerate()
        .map(|(i, w)| {
            // Dᵢ₊₁ = −Dᵢ: the two ends of the leg are one element.
            let f =
                E::from_vector(w[0] + w[1]).map_err(|_| Error::CoincidentElements { index: i })?;
            line(f, ElementDefect::SectionPlaneIsFrame, i)
        })
        .collect::<Result<Vec<_>, _>>()?;
    Ok(SectionLines {
        control: lines,
        frames,
    })
}

/// The two-view design helper of §4: given a line g by its points
/// G^α ∈ α and G^β ∈ β, and a further point P in α or β, the plane
/// U = g ∨ P and its traces u^α = U ∩ α, u^β = U ∩ β.
///
/// ```text
/// U = (G^α ∨ G^β) ∨ P,   u^α = U ∩ α,   u^β = U ∩ β
/// ```
///
/// Built from joins and meets only, it never forms the point α ∩ β ∩ U,
/// so it works when that point lies far outside any window or at infinity
/// (parallel α, β give parallel traces). Errors ([`Error::TwoView`] with a
/// [`TwoViewDefect`]; scale-free [`INCIDENCE_TOLERANCE`]): a point off
/// its plane, G^α = G^β, P on g, U equal to α or β, α = β.
///
/// ```
/// use developable::{Plane, Point, two_view_traces};
/// use glam::DVec3;
/// let alpha = Plane::XY;
/// let beta = Plane::from_equation(0.0, 0.0, 1.0, -1.0).unwrap(); // z = 1, parallel
/// let p = |x, y, z| Point::from_cartesian(DVec3::new(x, y, z)).unwrap();
/// let v = two_view_traces(alpha, beta, p(0.0, 0.0, 0.0), p(0.0, 1.0, 1.0), p(1.0, 0.0, 0.0)).unwrap();
/// let (u, ua, ub) = (v.tangent_plane, v.trace_alpha, v.trace_beta);
/// assert!(ua.lies_in(u) && ub.lies_in(u) && ua.lies_in(alpha) && ub.lies_in(beta));
/// assert!(ua.direction().cross(ub.direction()).length() < 1e-15); // parallel traces
/// ```
pub fn two_view_traces(
    alpha: Plane,
    beta: Plane,
    g_alpha: Point,
    g_beta: Point,
    further: Point,
) -> Result<TwoViewTraces, Error> {
    use crate::Element;
    let fail = |d| Err(Error::TwoView(d));
    if alpha.coincides_within(beta, crate::DEPENDENCE_TOLERANCE) {
        return fail(TwoViewDefect::CoincidentReferencePlanes);
    }
    let on = |plane: Plane, point: Point| plane.contains_within(point, INCIDENCE_TOLERANCE);
    if !on(alpha, g_alpha) {
        return fail(TwoViewDefect::GAlphaOffAlpha);
    }
    if !on(beta, g_beta) {
        return fail(TwoViewDefect::GBetaOffBeta);
    }
    if !(on(alpha, further) || on(beta, further)) {
        return fail(TwoViewDefect::FurtherPointOffReferencePlanes);
    }
    let Some(g) = Line::from_points(g_alpha, g_beta) else {
        return fail(TwoViewDefect::CoincidentGeneratorPoints);
    };
    let Some(u) = g.join(further) else {
        return fail(TwoViewDefect::FurtherPointOnGenerator);
    };
    let trace = |plane: Plane, which| {
        Line::from_planes(u, plane).ok_or(Error::TwoView(TwoViewDefect::TangentPlaneIsReference(
            which,
        )))
    };
    Ok(TwoViewTraces {
        tangent_plane: u,
        trace_alpha: trace(alpha, ReferencePlane::Alpha)?,
        trace_beta: trace(beta, ReferencePlane::Beta)?,
    })
}

/// The result of [`two_view_traces`]: the tangent plane U = g ∨ P and its
/// traces in the two reference planes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TwoViewTraces {
    /// The plane U through the generator g and the further point.
    pub tangent_plane: Plane,
    /// Its trace u^α = U ∩ α.
    pub trace_alpha: Line,
    /// Its trace u^β = U ∩ β.
    pub trace_beta: Line,
}
impl crate::DualBSpline {
    /// Splits the curve at its interior knots of multiplicity m, where the
    /// tangent planes are continuous but the generator jumps, into pieces
    /// that each convert to one NURBS surface. A curve without such knots
    /// comes back whole.
    ///
    /// ```
    /// use developable::{DualBSpline, KnotVector, Plane, PlaneCurve};
    /// use glam::DVec4;
    /// let knots = KnotVector::new(2, vec![0., 0., 0., 0.5, 0.5, 1., 1., 1.]).unwrap();
    /// let u = DualBSpline::new(knots, vec![DVec4::new(1.0, 0.0, 0.2, -1.0),
    ///     DVec4::new(0.3, 1.0, 0.0, -1.0), DVec4::new(-1.0, 0.1, 0.4, -1.0),
    ///     DVec4::new(-0.2, -1.0, 0.3, -1.0), DVec4::new(0.5, -0.5, 0.1, -1.0)]).unwrap();
    /// assert!(u.section(Plane::XY).is_err());
    /// let pieces = u.split_at_generator_jumps().unwrap();
    /// assert_eq!(pieces.len(), 2);
    /// assert!(pieces.iter().all(|p| p.section(Plane::XY).is_ok()));
    /// ```
    pub fn split_at_generator_jumps(&self) -> Result<Vec<crate::DualBSpline>, Error> {
        use crate::RationalCurve;
        let m = self.degree();
        let (a, b) = self.domain();
        let mut cuts: Vec<f64> = vec![a];
        cuts.extend(
            self.knots()
                .distinct()
                .into_iter()
                .filter(|&(value, mu)| value > a && value < b && mu >= m)
                .map(|(value, _)| value),
        );
        cuts.push(b);
        if cuts.len() == 2 {
            return Ok(vec![self.clone()]);
        }
        cuts.windows(2).map(|w| self.segment(w[0], w[1])).collect()
    }
}
