//! Developables the duality gives for free ([Pottmann & Farin 1995], §2
//! and §4 with Fig. 3; [notes](crate::math) §3): the tangent developable of
//! a space curve in point form, the cylinder over a curve, and a
//! developable designed from its traces in two views.
//!
//! The cone over a curve from a vertex and the curve's osculating
//! developable (the tangent surface in dual form) are
//! [`PointCurveDevelopables::projecting_cone`] and
//! [`PointCurveDevelopables::osculating_developable`].
//!
//! [Pottmann & Farin 1995]: https://doi.org/10.1016/0167-8396(94)00031-M

use glam::{DVec3, DVec4};

use crate::error::{Argument, ReferencePlane, TwoViewDefect};
use crate::projective::wedge_vectors;
use crate::{
    CurveForm, DEPENDENCE_TOLERANCE, DualBezier, Element, Error, KnotVector, Line, MAX_DEGREE,
    Plane, Point, PointCurveDevelopables, RationalCurve, RationalSurface,
};

/// The tangent developable of a rational Bézier or B-spline curve C of
/// degree n ≥ 2 in point form: the rational (n, 1) surface whose rows are
/// the curve X(t) and the curve X(t) + h·X′(t) of points on its tangents,
///
/// ```text
/// S(t, u) = X(t) + u·h·X′(t),   rows  Bᵢ  and  Bᵢ + h·Eᵢ,
/// Eᵢ = (i/n)·Δᵢ₋₁ + (1 − i/n)·Δᵢ,   Δᵢ = n·(Bᵢ₊₁ − Bᵢ)/(t₁ − t₀)   (X′ raised to degree n)
/// knot of multiplicity μ in C  →  μ + 1 in the surface (X′ is C^(n − 1 − μ))
/// ```
///
/// with Bᵢ the Bézier points of each span [t₀, t₁] (for a Bézier curve the
/// one span [0, 1], and the net is B and B + h·E). A B-spline is
/// converted span by span and joined over the clamped knot vector with
/// every interior knot once more than in C: X is C^(n − μ) there but
/// X + h·X′ only C^(n − 1 − μ), so the first row is C with that knot
/// inserted (the same curve) and the second has degree n and
/// multiplicity n − (n − 1 − μ) = μ + 1.
///
/// In Cartesian terms, with X = (w·c, w),
/// S = c + (u·h·w / (w + u·h·w′))·c′: each line t = const is the tangent
/// of C at C(t) (the generator; C is the line of regression), and for a
/// polynomial curve (all weights equal) S = c + u·h·c′ exactly. The degree
/// stays (n, 1) because X′(t) is itself a point of the tangent line (the
/// homogeneous derivative; at infinity for a polynomial curve — then
/// X + h·X′ is the finite point c + h·c′). The dual description is
/// [`PointCurveDevelopables::osculating_developable`] (degree 3n − 6).
///
/// Errors: n < 2, h zero or not finite, a zero row vector, an interior
/// knot of multiplicity n ([`Error::GeneratorJump`]: the tangent jumps),
/// and [`Error::TangentPatchAtInfinity`] where the patch u ∈ [0, 1]
/// reaches infinity (a row's weight vanishes at some t, or the two rows'
/// weights have opposite signs, so w + u·h·w′ vanishes between them).
///
/// ```
/// use developable::prelude::*;
/// use developable::tangent_developable;
/// use glam::DVec3;
/// // The twisted cubic (t, t², t³).
/// let c = BezierCurve::from_weighted(&[DVec3::ZERO, DVec3::new(1.0 / 3.0, 0.0, 0.0),
///     DVec3::new(2.0 / 3.0, 1.0 / 3.0, 0.0), DVec3::ONE], &[1.0; 4]).unwrap();
/// let s = tangent_developable(&c, 0.5).unwrap();
/// assert_eq!(s.degrees(), (3, 1));
/// let (t, u) = (0.4, 0.8);
/// let expected = DVec3::new(t, t * t, t * t * t) + u * 0.5 * DVec3::new(1.0, 2.0 * t, 3.0 * t * t);
/// assert!((s.point(t, u).unwrap() - expected).length() < 1e-15);
/// ```
///
/// A polynomial cubic B-spline over [0, 2] with a simple knot at 1: the
/// surface has the knot twice, and S = c + u·h·c′ on both spans.
///
/// ```
/// use developable::prelude::*;
/// use developable::tangent_developable;
/// use glam::DVec3;
/// let knots = KnotVector::new(3, vec![0.0, 0.0, 0.0, 0.0, 1.0, 2.0, 2.0, 2.0, 2.0]).unwrap();
/// let c = RationalBSpline::<Point>::from_weighted(knots, &[DVec3::ZERO, DVec3::X,
///     DVec3::new(1.0, 1.0, 0.0), DVec3::new(0.0, 1.0, 1.0), DVec3::ONE], &[1.0; 5]).unwrap();
/// let s = tangent_developable(&c, 0.25).unwrap();
/// assert_eq!((s.degrees(), s.knots_t().multiplicity(1.0)), ((3, 1), 2));
/// for t in [0.3, 1.0, 1.6] {
///     // Weights 1: the homogeneous derivative is (c′, 0).
///     let expected = c.point(t).unwrap() + 0.7 * 0.25 * c.derivative(t, 1).unwrap().truncate();
///     assert!((s.point(t, 0.7).unwrap() - expected).length() < 1e-14);
/// }
/// ```
pub fn tangent_developable<C: CurveForm<Element = Point>>(
    curve: &C,
    length: f64,
) -> Result<RationalSurface, Error> {
    let n = curve.degree();
    if n < 2 {
        return Err(Error::Degree {
            min: 2,
            max: MAX_DEGREE,
            found: n,
        });
    }
    if !(length.is_finite() && length != 0.0) {
        return Err(Error::InvalidArgument {
            what: Argument::TangentLength,
            value: length,
        });
    }
    let (ta, tb) = curve.domain();
    let interior: Vec<(f64, usize)> = curve
        .knot_vector()
        .distinct()
        .into_iter()
        .filter(|&(value, _)| value > ta && value < tb)
        .collect();
    if let Some(&(knot, _)) = interior.iter().find(|&&(_, mu)| mu >= n) {
        return Err(Error::GeneratorJump { knot });
    }
    let nf = n as f64;
    let (mut first, mut second) = (Vec::new(), Vec::new());
    curve.visit_bezier_pieces(&mut |lo, hi, b| {
        // h·X′ on the span: the piece's derivative over [0, 1] / (hi − lo).
        let h = length / (hi - lo);
        let delta: Vec<DVec4> = b.windows(2).map(|w| nf * (w[1] - w[0])).collect();
        let row: Vec<DVec4> = (0..=n)
            .map(|i| {
                let f = i as f64 / nf;
                let mut e = DVec4::ZERO;
                if i > 0 {
                    e += f * delta[i - 1];
                }
                if i < n {
                    e += (1.0 - f) * delta[i];
                }
                b[i] + h * e
            })
            .collect();
        first.push(b.to_vec());
        second.push(row);
    });
    let mut knots = vec![ta; n + 1];
    for &(value, mu) in &interior {
        knots.extend(std::iter::repeat_n(value, mu + 1));
    }
    knots.extend(std::iter::repeat_n(tb, n + 1));
    let knots = KnotVector::new(n, knots)?;
    let join = |pieces: Vec<Vec<DVec4>>| -> Result<Vec<DVec4>, Error> {
        if pieces.len() == 1 {
            // One span: the Bézier points are the control vectors.
            Ok(pieces.into_iter().next().unwrap_or_default())
        } else {
            let raw: Vec<&[DVec4]> = pieces.iter().map(Vec::as_slice).collect();
            crate::curve::assemble_pieces(&knots, &raw)
        }
    };
    let (b, second) = (join(first)?, join(second)?);
    let row = C::assemble::<Point>(knots.clone(), second.clone())?;
    for roots in [
        curve.roots(Plane::AT_INFINITY),
        row.roots(Plane::AT_INFINITY),
    ] {
        match roots {
            None => return Err(Error::TangentPatchAtInfinity { t: ta }),
            Some(roots) if !roots.is_empty() => {
                return Err(Error::TangentPatchAtInfinity { t: roots[0] });
            }
            Some(_) => {}
        }
    }
    if b[0].w * second[0].w < 0.0 {
        return Err(Error::TangentPatchAtInfinity { t: ta });
    }
    let net = b.iter().zip(&second).map(|(p, q)| vec![*p, *q]).collect();
    RationalSurface::new(knots, KnotVector::bezier(1)?, net)
}

/// The cylinder over a curve of points in the direction d: the projecting
/// cone from the point at infinity (d, 0),
///
/// ```text
/// U(t) = C(t) ∧ C′(t) ∧ (d, 0)     (degree 2m − 2)
/// ```
///
/// in the same form as the curve (see
/// [`PointCurveDevelopables::projecting_cone`], whose errors it shares;
/// also errors for d zero or not finite). The generator at t is the line
/// through C(t) in the direction d, so the section of the cylinder with
/// the plane of a planar curve is the curve itself, parameter by
/// parameter.
///
/// ```
/// use developable::prelude::*;
/// use developable::cylinder;
/// use glam::DVec3;
/// let w = std::f64::consts::FRAC_1_SQRT_2;
/// let c = BezierCurve::from_weighted(&[DVec3::X, DVec3::new(1.0, 1.0, 0.0), DVec3::Y], &[1.0, w, 1.0]).unwrap();
/// let u = cylinder(&c, DVec3::new(0.2, 0.1, 1.0)).unwrap();
/// let section = u.section(Plane::XY).unwrap();
/// assert!((section.point(0.3).unwrap() - c.point(0.3).unwrap()).length() < 1e-15);
/// assert!(matches!(u.classify().kind, DevelopableKind::Cylinder(_)));
/// ```
pub fn cylinder<C: PointCurveDevelopables>(
    curve: &C,
    direction: DVec3,
) -> Result<C::With<Plane>, Error> {
    curve.projecting_cone(Point::at_infinity(direction)?)
}

/// The plane of a pair of trace lines, u^α in α and u^β in β, which meet
/// on a = α ∩ β (§4, Fig. 3: a control or frame plane given by its two
/// views):
///
/// ```text
/// U = u^α ∨ u^β,   U ∩ α = u^α,   U ∩ β = u^β
/// ```
///
/// Built from joins only (no point α ∩ β ∩ U is formed, so parallel α, β
/// with parallel traces work). Errors ([`Error::TwoView`]; scale-free
/// [`INCIDENCE_TOLERANCE`](crate::INCIDENCE_TOLERANCE)): α = β, a trace
/// off its plane, skew traces, coinciding traces (both a), and a plane
/// U equal to α or β (one trace is a).
///
/// ```
/// use developable::prelude::*;
/// use developable::plane_from_traces;
/// use glam::DVec3;
/// let (alpha, beta) = (Plane::XY, Plane::from_equation(0.0, 0.0, 1.0, -1.0).unwrap());
/// let p = |x, y, z| Point::from_cartesian(DVec3::new(x, y, z)).unwrap();
/// let ua = Line::from_points(p(0.0, 0.0, 0.0), p(1.0, 0.0, 0.0)).unwrap();
/// let ub = Line::from_points(p(0.0, 1.0, 1.0), p(1.0, 1.0, 1.0)).unwrap();
/// let u = plane_from_traces(alpha, beta, ua, ub).unwrap();
/// assert!(ua.lies_in(u) && ub.lies_in(u));
/// ```
pub fn plane_from_traces(
    alpha: Plane,
    beta: Plane,
    trace_alpha: Line,
    trace_beta: Line,
) -> Result<Plane, Error> {
    let fail = |d| Err(Error::TwoView(d));
    if alpha.coincides_within(beta, DEPENDENCE_TOLERANCE) {
        return fail(TwoViewDefect::CoincidentReferencePlanes);
    }
    if !trace_alpha.lies_in(alpha) {
        return fail(TwoViewDefect::TraceOffAlpha);
    }
    if !trace_beta.lies_in(beta) {
        return fail(TwoViewDefect::TraceOffBeta);
    }
    if trace_alpha.coincides(trace_beta) {
        return fail(TwoViewDefect::TracesCoincide);
    }
    let unit = |p: Point| {
        let v = p.vector();
        v / v.length()
    };
    let (p, q) = trace_alpha.points();
    let (r, s) = trace_beta.points();
    let (p, q) = (unit(p), unit(q));
    // The point of u^β farther from u^α spans the plane with it.
    let (kr, ks) = (wedge_vectors(p, q, unit(r)), wedge_vectors(p, q, unit(s)));
    let k = if kr.length() >= ks.length() { kr } else { ks };
    let plane = Plane::from_homogeneous(k)?;
    if !trace_beta.lies_in(plane) {
        return fail(TwoViewDefect::TracesSkew);
    }
    for (reference, which) in [(alpha, ReferencePlane::Alpha), (beta, ReferencePlane::Beta)] {
        if plane.coincides_within(reference, DEPENDENCE_TOLERANCE) {
            return fail(TwoViewDefect::TangentPlaneIsReference(which));
        }
    }
    Ok(plane)
}

/// A dual Bézier developable from two views (§4, Fig. 3): control planes
/// Dᵢ* and frame planes Fᵢ* each given by a pair of trace lines
/// (u^α, u^β) in α and β ([`plane_from_traces`]), then normalized as in
/// [`DualBezier::from_frames`]:
///
/// ```text
/// Dᵢ* = dᵢ^α ∨ dᵢ^β,   Fᵢ* = fᵢ^α ∨ fᵢ^β,   Fᵢ* ∝ Dᵢ* + Dᵢ₊₁*
/// ```
///
/// The sections of the result with α and β have the given traces as
/// control and frame lines (the intersection property). Errors as
/// [`plane_from_traces`] and [`DualBezier::from_frames`] (a frame plane
/// off the pencil of its leg: its traces must pass through the points
/// dᵢ^α ∩ dᵢ₊₁^α and dᵢ^β ∩ dᵢ₊₁^β).
///
/// ```
/// use developable::prelude::*;
/// use developable::developable_from_traces;
/// use glam::DVec4;
/// let (alpha, beta) = (Plane::XY, Plane::from_equation(0.0, 0.0, 1.0, -1.0).unwrap());
/// let u = DualBezier::new(vec![DVec4::new(1.0, 0.0, 0.2, -1.0), DVec4::new(0.3, 1.0, 0.0, -1.0),
///     DVec4::new(-1.0, 0.1, 0.4, -1.0)]).unwrap();
/// let traces = |v: DVec4| { let e = Plane::from_homogeneous(v).unwrap();
///     (Line::from_planes(e, alpha).unwrap(), Line::from_planes(e, beta).unwrap()) };
/// let b = u.control_vectors();
/// let control: Vec<_> = b.iter().map(|v| traces(*v)).collect();
/// let frames: Vec<_> = b.windows(2).map(|w| traces(w[0] + w[1])).collect();
/// let v = developable_from_traces(alpha, beta, &control, &frames).unwrap();
/// assert!(v.eval(0.3).unwrap().coincides(u.eval(0.3).unwrap()));
/// ```
pub fn developable_from_traces(
    alpha: Plane,
    beta: Plane,
    control: &[(Line, Line)],
    frames: &[(Line, Line)],
) -> Result<DualBezier, Error> {
    let planes = |pairs: &[(Line, Line)]| {
        pairs
            .iter()
            .map(|&(a, b)| plane_from_traces(alpha, beta, a, b))
            .collect::<Result<Vec<_>, _>>()
    };
    DualBezier::from_frames(&planes(control)?, &planes(frames)?)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{BezierCurve, PlaneCurve, PointCurve, RationalBSpline};

    fn bspline_curve() -> RationalBSpline<Point> {
        let knots =
            KnotVector::new(3, vec![-1.0, -0.5, 0.0, 0.5, 1.2, 1.2, 2.0, 2.5, 3.0, 3.5]).unwrap();
        let p = [
            DVec4::new(0.0, 0.0, 0.0, 1.0),
            DVec4::new(1.0, 0.2, 0.0, 1.2),
            DVec4::new(1.5, 1.0, 0.3, 0.9),
            DVec4::new(0.5, 1.5, 1.0, 1.1),
            DVec4::new(-0.2, 1.0, 1.6, 1.0),
            DVec4::new(0.3, 0.1, 2.0, 0.8),
        ];
        RationalBSpline::new(knots, p.to_vec()).unwrap()
    }

    #[test]
    fn bspline_tangent_developable_is_made_of_tangents() {
        let c = bspline_curve();
        let s = tangent_developable(&c, 0.3).unwrap();
        assert_eq!(s.degrees(), (3, 1));
        assert_eq!(s.domain_t(), c.domain());
        // Unclamped C: the surface is clamped over its domain [0.5, 2].
        assert_eq!(s.knots_t().multiplicity(0.5), 4);
        assert_eq!(s.knots_t().multiplicity(1.2), 3);
        let scale = s.net().iter().map(|v| v.length()).fold(0.0, f64::max);
        let (a, b) = c.domain();
        for k in 0..=40 {
            let t = (a + (b - a) * k as f64 / 40.0).min(b);
            let x = c.eval_homogeneous(t).unwrap();
            assert!((s.eval_homogeneous(t, 0.0).unwrap() - x).length() <= 1e-14 * scale);
            // Row 1 is X + h·X′ (homogeneous, same scale).
            let y = x + 0.3 * c.derivative(t, 1).unwrap();
            assert!((s.eval_homogeneous(t, 1.0).unwrap() - y).length() <= 1e-14 * scale);
            let line = c.tangent_line(t).unwrap();
            for u in [0.25, 0.6] {
                let p = Point::from_homogeneous(s.eval_homogeneous(t, u).unwrap()).unwrap();
                assert!(line.contains(p));
            }
        }
        assert!(s.developability_defect().unwrap() < 1e-13);
    }

    #[test]
    fn bezier_net_is_the_raised_derivative() {
        let c = BezierCurve::new(vec![
            DVec4::new(0.0, 0.0, 0.0, 1.0),
            DVec4::new(1.0, 0.2, 0.0, 1.2),
            DVec4::new(1.5, 1.0, 0.3, 0.9),
        ])
        .unwrap();
        let s = tangent_developable(&c, 0.5).unwrap();
        let b = c.control_vectors();
        let d = [2.0 * (b[1] - b[0]), 2.0 * (b[2] - b[1])];
        let expected = [
            b[0] + 0.5 * d[0],
            b[1] + 0.5 * (0.5 * d[0] + 0.5 * d[1]),
            b[2] + 0.5 * d[1],
        ];
        assert_eq!(*s.knots_t(), KnotVector::bezier(2).unwrap());
        assert_eq!(s.column(0).unwrap(), b);
        assert_eq!(s.column(1).unwrap(), expected.as_slice());
    }

    #[test]
    fn tangent_jumps_are_refused() {
        let knots = KnotVector::new(2, vec![0.0, 0.0, 0.0, 1.0, 1.0, 2.0, 2.0, 2.0]).unwrap();
        let c = RationalBSpline::<Point>::new(
            knots,
            vec![
                DVec4::W,
                DVec4::new(1.0, 0.0, 0.0, 1.0),
                DVec4::new(1.0, 1.0, 0.0, 1.0),
                DVec4::new(1.0, 1.0, 1.0, 1.0),
                DVec4::new(2.0, 1.0, 1.0, 1.0),
            ],
        )
        .unwrap();
        assert_eq!(
            tangent_developable(&c, 0.5),
            Err(Error::GeneratorJump { knot: 1.0 })
        );
    }

    #[test]
    fn tangent_developable_rows_span_the_tangents() {
        let c = BezierCurve::from_weighted(
            &[
                DVec3::ZERO,
                DVec3::new(1.0, 0.0, 0.0),
                DVec3::new(1.0, 1.0, 0.0),
                DVec3::new(1.0, 1.0, 1.0),
            ],
            &[1.0, 0.7, 1.3, 1.0],
        )
        .unwrap();
        let s = tangent_developable(&c, 0.3).unwrap();
        for t in [0.0, 0.25, 0.6, 1.0] {
            let tangent = c.tangent_line(t).unwrap();
            for u in [0.0, 0.5, 1.0] {
                let p = Point::from_cartesian(s.point(t, u).unwrap()).unwrap();
                assert!(tangent.contains(p), "t = {t}, u = {u}");
            }
            assert!((s.point(t, 0.0).unwrap() - c.point(t).unwrap()).length() < 1e-15);
        }
        assert!(s.developability_defect().unwrap() < 1e-13);
        assert!(tangent_developable(&c, 0.0).is_err());
        assert!(tangent_developable(&c, f64::INFINITY).is_err());
        // Far along the tangents the weight w + h·w′ changes sign.
        assert!(matches!(
            tangent_developable(&c, 50.0),
            Err(Error::TangentPatchAtInfinity { .. })
        ));
    }

    #[test]
    fn traces_errors() {
        let (alpha, beta) = (Plane::XY, Plane::YZ);
        let axis = Line::from_planes(alpha, beta).unwrap();
        let p = |x, y, z| Point::from_cartesian(DVec3::new(x, y, z)).unwrap();
        let ua = Line::from_points(p(0.0, 1.0, 0.0), p(1.0, 0.0, 0.0)).unwrap();
        let ub = Line::from_points(p(0.0, 1.0, 0.0), p(0.0, 0.0, 1.0)).unwrap();
        let u = plane_from_traces(alpha, beta, ua, ub).unwrap();
        assert!(u.contains(p(1.0, 0.0, 0.0)) && u.contains(p(0.0, 0.0, 1.0)));
        let skew = Line::from_points(p(0.0, 2.0, 0.0), p(0.0, 0.0, 1.0)).unwrap();
        assert_eq!(
            plane_from_traces(alpha, beta, ua, skew),
            Err(Error::TwoView(TwoViewDefect::TracesSkew))
        );
        assert_eq!(
            plane_from_traces(alpha, beta, ub, ub),
            Err(Error::TwoView(TwoViewDefect::TraceOffAlpha))
        );
        assert_eq!(
            plane_from_traces(alpha, beta, ua, ua),
            Err(Error::TwoView(TwoViewDefect::TraceOffBeta))
        );
        assert_eq!(
            plane_from_traces(alpha, beta, axis, axis),
            Err(Error::TwoView(TwoViewDefect::TracesCoincide))
        );
        assert_eq!(
            plane_from_traces(alpha, beta, axis, ub),
            Err(Error::TwoView(TwoViewDefect::TangentPlaneIsReference(
                ReferencePlane::Beta
            )))
        );
        assert_eq!(
            plane_from_traces(alpha, alpha, ua, ua),
            Err(Error::TwoView(TwoViewDefect::CoincidentReferencePlanes))
        );
    }

    #[test]
    fn cylinder_section_is_the_curve() {
        let c = BezierCurve::from_weighted(
            &[DVec3::X, DVec3::new(1.0, 1.0, 0.0), DVec3::Y],
            &[1.0, 0.4, 1.0],
        )
        .unwrap();
        let u = cylinder(&c, DVec3::new(-0.3, 0.5, 2.0)).unwrap();
        let section = u.section(Plane::XY).unwrap();
        for t in [0.0, 0.3, 0.8, 1.0] {
            assert!((section.point(t).unwrap() - c.point(t).unwrap()).length() < 1e-15);
        }
        assert!(cylinder(&c, DVec3::ZERO).is_err());
    }
}
