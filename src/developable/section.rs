//! Planar sections of developables (the intersection property) and the
//! two-view design helper ([Pottmann & Farin 1995], §4; `MATH.md` §3).
//!
//! [Pottmann & Farin 1995]: https://doi.org/10.1016/0167-8396(94)00031-M

use super::products::{common_scale, join_spans, prefer_positive_weights, section_vectors};
use crate::{
    BSplineCurve, BezierCurve, DualBSpline, DualBezier, Error, INCIDENCE_TOLERANCE, Line, Plane,
    Point, RationalCurve,
};

fn check_degree(m: usize) -> Result<(), Error> {
    super::products::check_product_degree(m, 2, 2)
}

/// The control and frame lines of a planar section: γ ∩ Dᵢ* and γ ∩ Fᵢ*.
fn section_lines_of(
    control: &[glam::DVec4],
    gamma: Plane,
) -> Result<(Vec<Line>, Vec<Line>), Error> {
    let meet = |v: glam::DVec4, index: usize| {
        let plane = Plane::try_from_homogeneous(v)?;
        Line::from_planes(plane, gamma).ok_or(Error::DegenerateElement {
            what: "the section plane coincides with this plane",
            index,
        })
    };
    let lines = control
        .iter()
        .enumerate()
        .map(|(i, v)| meet(*v, i))
        .collect::<Result<Vec<_>, _>>()?;
    let frames = control
        .windows(2)
        .enumerate()
        .map(|(i, w)| meet(w[0] + w[1], i))
        .collect::<Result<Vec<_>, _>>()?;
    Ok((lines, frames))
}

impl DualBezier {
    /// The section with a plane γ as a rational Bézier point curve of
    /// degree 2m − 2 lying in γ (eq. 9–11):
    ///
    /// ```text
    /// C(t) = U_l(t) ∧ U_r(t) ∧ γ = Σₖ B_k^{2m−2}(t)·P_k(γ),
    /// P_k(γ) = 1/C(2m−2,k) · Σ_{i+j=k} C(m−1,i)·C(m−1,j) · Bᵢ*∧Bⱼ₊₁*∧γ
    /// ```
    ///
    /// where `U_l`, `U_r` are the two planes of the penultimate de Casteljau
    /// step, so C(t) is the point where the generator at t meets γ. Errors
    /// for m < 2 and when a `P_k` vanishes (γ contains the first or last
    /// generator, or an interior Bézier point cancels).
    ///
    /// ```
    /// use developable::{DualBezier, Plane, PlaneCurve, PointCurve, RationalCurve};
    /// use glam::DVec4;
    /// let u = DualBezier::try_new(vec![DVec4::new(1.0, 0.0, 0.2, -1.0), DVec4::new(0.3, 1.0, 0.0, -1.0),
    ///     DVec4::new(-1.0, 0.1, 0.4, -1.0)]).unwrap();
    /// let c = u.section(Plane::XY).unwrap();
    /// assert_eq!(c.degree(), 2);
    /// let x = c.eval(0.3).unwrap();
    /// assert!(Plane::XY.contains(x) && u.generator(0.3).unwrap().contains(x));
    /// ```
    pub fn section(&self, gamma: Plane) -> Result<BezierCurve, Error> {
        check_degree(self.degree())?;
        let mut c = section_vectors(&common_scale(self.control_vectors()), gamma.homogeneous());
        prefer_positive_weights(&mut c);
        BezierCurve::try_new(c)
    }

    /// The dual form of the section with γ (the intersection property):
    /// its control lines γ ∩ Dᵢ* and frame lines γ ∩ Fᵢ*. Errors when γ is
    /// one of those planes.
    ///
    /// ```
    /// use developable::{DualBezier, Plane};
    /// use glam::DVec4;
    /// let u = DualBezier::try_new(vec![DVec4::X, DVec4::Y]).unwrap();
    /// let (lines, frames) = u.section_lines(Plane::XY).unwrap();
    /// assert_eq!((lines.len(), frames.len()), (2, 1));
    /// assert!(lines[0].lies_in(Plane::XY) && lines[0].lies_in(Plane::YZ));
    /// ```
    ///
    /// ```
    /// use developable::{DualBSpline, KnotVector, Plane};
    /// let u = DualBSpline::from_elements(KnotVector::clamped_uniform(1, 3).unwrap(),
    ///     &[Plane::YZ, Plane::ZX, Plane::from_equation(1.0, 1.0, 0.0, -1.0).unwrap()]).unwrap();
    /// let (lines, frames) = u.section_lines(Plane::XY).unwrap();
    /// assert_eq!((lines.len(), frames.len()), (3, 2));
    /// assert!(lines.iter().chain(&frames).all(|l| l.lies_in(Plane::XY)));
    /// ```
    pub fn section_lines(&self, gamma: Plane) -> Result<(Vec<Line>, Vec<Line>), Error> {
        section_lines_of(self.control_vectors(), gamma)
    }
}

impl DualBSpline {
    /// The section with a plane γ as a rational B-spline point curve of
    /// degree 2m − 2 in γ: C(t) = U(t) ∧ U′(t) ∧ γ / m is C^{m−μ−1} at a
    /// knot of multiplicity μ, which appears with multiplicity m − 1 + μ
    /// (`MATH.md` §4). Each span is the Bézier section of its piece divided
    /// by the span length h (the local parameter s = (t − a)/h makes the
    /// derivative h times larger). Errors for m < 2, for a knot of
    /// multiplicity m (the generator jumps; see
    /// [`DualBSpline::split_at_generator_jumps`]) and for a vanishing
    /// control vector.
    ///
    /// ```
    /// use developable::{DualBSpline, KnotVector, Plane, PlaneCurve, RationalCurve};
    /// use glam::DVec4;
    /// let u = DualBSpline::try_new(KnotVector::clamped_uniform(2, 4).unwrap(), vec![
    ///     DVec4::new(1.0, 0.0, 0.2, -1.0), DVec4::new(0.3, 1.0, 0.0, -1.0),
    ///     DVec4::new(-1.0, 0.1, 0.4, -1.0), DVec4::new(-0.2, -1.0, 0.3, -1.0)]).unwrap();
    /// let c = u.section(Plane::XY).unwrap();
    /// assert_eq!((c.degree(), c.knots().multiplicity(0.5)), (2, 2));
    /// let x = c.eval(0.7).unwrap();
    /// assert!(u.generator(0.7).unwrap().contains(x));
    /// ```
    pub fn section(&self, gamma: Plane) -> Result<BSplineCurve, Error> {
        let m = self.degree();
        check_degree(m)?;
        self.check_generator_jumps()?;
        let g = gamma.homogeneous();
        join_spans(
            self,
            2 * m - 2,
            |mu| m - 1 + mu,
            1,
            |b| section_vectors(b, g),
        )
    }

    /// The control and frame lines of the section with γ (see
    /// [`DualBezier::section_lines`]).
    pub fn section_lines(&self, gamma: Plane) -> Result<(Vec<Line>, Vec<Line>), Error> {
        section_lines_of(self.control_vectors(), gamma)
    }

    /// Errors with the first interior knot of multiplicity m.
    pub(crate) fn check_generator_jumps(&self) -> Result<(), Error> {
        let m = self.degree();
        let (a, b) = self.domain();
        match self
            .knots()
            .distinct()
            .into_iter()
            .find(|&(value, mu)| value > a && value < b && mu >= m)
        {
            Some((knot, _)) => Err(Error::GeneratorJump { knot }),
            None => Ok(()),
        }
    }

    /// Splits the curve at its interior knots of multiplicity m, where the
    /// tangent planes are continuous but the generator jumps, into pieces
    /// that each convert to one NURBS surface. A curve without such knots
    /// comes back whole.
    ///
    /// ```
    /// use developable::{DualBSpline, KnotVector, Plane, RationalCurve};
    /// use glam::DVec4;
    /// let knots = KnotVector::try_new(vec![0., 0., 0., 0.5, 0.5, 1., 1., 1.], 2).unwrap();
    /// let u = DualBSpline::try_new(knots, vec![DVec4::new(1.0, 0.0, 0.2, -1.0),
    ///     DVec4::new(0.3, 1.0, 0.0, -1.0), DVec4::new(-1.0, 0.1, 0.4, -1.0),
    ///     DVec4::new(-0.2, -1.0, 0.3, -1.0), DVec4::new(0.5, -0.5, 0.1, -1.0)]).unwrap();
    /// assert!(u.section(Plane::XY).is_err());
    /// let pieces = u.split_at_generator_jumps().unwrap();
    /// assert_eq!(pieces.len(), 2);
    /// assert!(pieces.iter().all(|p| p.section(Plane::XY).is_ok()));
    /// ```
    pub fn split_at_generator_jumps(&self) -> Result<Vec<DualBSpline>, Error> {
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
/// (parallel α, β give parallel traces). Errors (scale-free
/// [`INCIDENCE_TOLERANCE`]): a point off its plane, G^α = G^β, P on g,
/// U equal to α or β, α = β.
///
/// ```
/// use developable::{Plane, Point, two_view_traces};
/// use glam::DVec3;
/// let alpha = Plane::XY;
/// let beta = Plane::from_equation(0.0, 0.0, 1.0, -1.0).unwrap(); // z = 1, parallel
/// let p = |x, y, z| Point::from_cartesian(DVec3::new(x, y, z)).unwrap();
/// let (u, ua, ub) = two_view_traces(alpha, beta, p(0.0, 0.0, 0.0), p(0.0, 1.0, 1.0), p(1.0, 0.0, 0.0)).unwrap();
/// assert!(ua.lies_in(u) && ub.lies_in(u) && ua.lies_in(alpha) && ub.lies_in(beta));
/// assert!(ua.direction().cross(ub.direction()).length() < 1e-15); // parallel traces
/// ```
pub fn two_view_traces(
    alpha: Plane,
    beta: Plane,
    g_alpha: Point,
    g_beta: Point,
    further: Point,
) -> Result<(Plane, Line, Line), Error> {
    use crate::Element;
    if alpha.coincides_within(beta, crate::DEPENDENCE_TOLERANCE) {
        return Err(Error::CoincidentReferencePlanes);
    }
    let on = |plane: Plane, point: Point| plane.contains_within(point, INCIDENCE_TOLERANCE);
    if !on(alpha, g_alpha) {
        return Err(Error::DegenerateElement {
            what: "G^α does not lie in α",
            index: 0,
        });
    }
    if !on(beta, g_beta) {
        return Err(Error::DegenerateElement {
            what: "G^β does not lie in β",
            index: 1,
        });
    }
    if !(on(alpha, further) || on(beta, further)) {
        return Err(Error::DegenerateElement {
            what: "the further point lies in neither α nor β",
            index: 2,
        });
    }
    let g = Line::from_points(g_alpha, g_beta).ok_or(Error::CoincidentElements { index: 0 })?;
    let u = g.join(further).ok_or(Error::DegenerateElement {
        what: "the further point lies on g",
        index: 2,
    })?;
    let trace = |plane: Plane, index: usize| {
        Line::from_planes(u, plane).ok_or(Error::DegenerateElement {
            what: "the plane through g and the point is a reference plane",
            index,
        })
    };
    Ok((u, trace(alpha, 0)?, trace(beta, 1)?))
}
