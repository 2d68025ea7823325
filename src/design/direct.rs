//! Developable patches of degree (2, 1) built directly from their end
//! generators and end tangent planes ([Pottmann & Farin 1995], §5, Fig. 8
//! and 9): no dual curve, no line of regression.
//!
//! Two reference planes α ≠ β are tangent planes of the patch; its
//! boundaries in them are conics that touch the line a = α ∩ β. From the
//! end generators g₀, g₁ and the end tangent planes τ₀ ⊃ g₀, τ₁ ⊃ g₁
//! (geometric Hermite data of first order) the control net is
//!
//! ```text
//! A₀ = g₀ ∩ α,   A₁ = τ₀ ∧ τ₁ ∧ α,   A₂ = g₁ ∩ α      (row u = 0)
//! B₀ = g₀ ∩ β,   B₁ = τ₀ ∧ τ₁ ∧ β,   B₂ = g₁ ∩ β      (row u = 1)
//! ```
//!
//! with the middle weights fixed by the touching of a and the β row by a
//! Möbius factor c (see [`direct_patch`]). For parallel α ∥ β the line a
//! lies at infinity and the boundaries are parabolas (Fig. 9); the same
//! projective formulas cover that case.
//!
//! [Pottmann & Farin 1995]: https://doi.org/10.1016/0167-8396(94)00031-M

use glam::DVec4;

use crate::curve::bernstein_roots;
use crate::error::{DirectPatchDefect, ReferencePlane};
use crate::projective::{DEPENDENCE_TOLERANCE, INCIDENCE_TOLERANCE, rescaled, wedge_vectors};
use crate::{Element, Error, Line, Plane, PlaneCurve, RationalSurface};

/// Geometric Hermite data of first order at one end of a developable
/// patch: a generator g and a tangent plane τ ⊃ g along it
/// ([Pottmann & Farin 1995], §5).
///
/// ```text
/// g ⊂ τ   (checked by direct_patch within INCIDENCE_TOLERANCE)
/// ```
///
/// ```
/// use developable::prelude::*;
/// use developable::HermiteEnd;
/// use glam::DVec4;
/// // The cone x² + y² = z² along the generator through (1, 0, 1).
/// let cone = DualBezier::new(vec![DVec4::new(1.0, 0.0, -1.0, 0.0), DVec4::new(0.0, 1.0, 0.0, 0.0),
///     DVec4::new(-1.0, 0.0, -1.0, 0.0)]).unwrap();
/// let end = HermiteEnd::of_curve(&cone, 0.0).unwrap();
/// assert!(end.generator.lies_in(end.tangent_plane));
/// assert!(end.tangent_plane.coincides(Plane::from_equation(1.0, 0.0, -1.0, 0.0).unwrap()));
/// ```
///
/// [Pottmann & Farin 1995]: https://doi.org/10.1016/0167-8396(94)00031-M
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HermiteEnd {
    /// The end generator g.
    pub generator: Line,
    /// The tangent plane τ along g.
    pub tangent_plane: Plane,
}

impl HermiteEnd {
    /// The data (g, τ) as given (no check: [`direct_patch`] tests g ⊂ τ).
    ///
    /// ```
    /// use developable::prelude::*;
    /// use developable::HermiteEnd;
    /// let z_axis = Line::from_planes(Plane::YZ, Plane::ZX).unwrap();
    /// let end = HermiteEnd::new(z_axis, Plane::YZ);
    /// assert!(end.generator.lies_in(end.tangent_plane));
    /// ```
    #[inline]
    #[must_use]
    pub fn new(generator: Line, tangent_plane: Plane) -> HermiteEnd {
        HermiteEnd {
            generator,
            tangent_plane,
        }
    }

    /// The generator and tangent plane of a developable in dual form at t,
    ///
    /// ```text
    /// g = generator(t),   τ = U(t)
    /// ```
    ///
    /// ([`PlaneCurve::generator`], [`PlaneCurve::tangent_plane`]). Errors
    /// as those (t outside the domain, an undefined generator).
    ///
    /// ```
    /// use developable::prelude::*;
    /// use developable::HermiteEnd;
    /// use glam::DVec4;
    /// let u = DualBezier::new(vec![DVec4::X, DVec4::Y, DVec4::new(0.0, 0.0, 1.0, -1.0)]).unwrap();
    /// let end = HermiteEnd::of_curve(&u, 0.0).unwrap();
    /// // The first generator is the line of the first two control planes.
    /// assert!(end.generator.lies_in(Plane::YZ) && end.generator.lies_in(Plane::ZX));
    /// assert!(HermiteEnd::of_curve(&u, 2.0).is_err());
    /// ```
    pub fn of_curve<C: PlaneCurve>(curve: &C, t: f64) -> Result<HermiteEnd, Error> {
        Ok(HermiteEnd {
            generator: curve.generator(t)?,
            tangent_plane: curve.tangent_plane(t)?,
        })
    }
}

/// The developable rational (2, 1) Bézier patch between the end
/// generators g₀ (t = 0) and g₁ (t = 1) with tangent planes τ₀, τ₁ there,
/// bounded by conics in the reference planes α (row u = 0) and β (row
/// u = 1), built directly ([Pottmann & Farin 1995], §5, Fig. 8 and 9).
///
/// **Bézier points** (raw homogeneous vectors, A₂ and B₂ negated if needed
/// so that a₀a₂ > 0 and b₀b₂ > 0):
///
/// ```text
/// A₀ = g₀ ∩ α,  A₁ = τ₀ ∧ τ₁ ∧ α,  A₂ = g₁ ∩ α,   aᵢ = β·Aᵢ
/// B₀ = g₀ ∩ β,  B₁ = τ₀ ∧ τ₁ ∧ β,  B₂ = g₁ ∩ β,   bᵢ = α·Bᵢ
/// ```
///
/// **Middle weights.** α and β are tangent planes of the patch, so its
/// boundary conic in α touches a = α ∩ β: the weight polynomial
/// β·C(t) = (1 − t)²a₀ + 2t(1 − t)·w·a₁ + t²a₂ has a double root,
/// (w·a₁)² = a₀a₂. Of the two arcs of that one conic from A₀ to A₂, the
/// sign below takes the one that does not contain the touching point
/// (β·C(t) = ±(√|a₀|(1 − t) + √|a₂|t)² has no root in [0, 1]):
///
/// ```text
/// wα = sign(a₀)·√(a₀a₂)/a₁,   wβ = sign(b₀)·√(b₀b₂)/b₁
/// row α:  A₀, wα·A₁, A₂        row β (before c):  B₀, wβ·B₁, B₂
/// ```
///
/// **Möbius factor.** The rows must correspond: the tangents of both
/// conics at the same t must meet (on a), so that they span the tangent
/// plane — the surface is developable. Both tangents run through the
/// tangent lines of a conic, which cut the common tangent a projectively;
/// the two ranges agree at t = 0 (in τ₀) and t = 1 (in τ₁), so they agree
/// everywhere once the tangents at t = ½ meet (the four tangent theorem).
/// The β row is free up to the reparameterization (B₀, c·B₁', c²·B₂'),
/// Bᵢ' the weighted points, and the tangents at t = ½ (spanned by the frame
/// points F₀ = A₀ + wα·A₁, F₁ = wα·A₁ + A₂ and B₀ + c·B₁', c·B₁' + c²·B₂')
/// are coplanar exactly when
///
/// ```text
/// E₁₂c² + E₀₂c + E₀₁ = 0,   Eᵢⱼ = det[F₀, F₁, Bᵢ', Bⱼ']
/// ```
///
/// One root is c = −√(b₀/b₂) < 0: there the β conic at t = ½ is its
/// touching point with a, whose tangent a lies in α and meets every line
/// of α (no patch). The other root is the patch; c > 0 means that its
/// point at t = ½ lies on the arc from B₀ to B₂, i.e. both conics touch
/// a on the same side of τ₀ ∩ a and τ₁ ∩ a. So the positive root is
/// taken; when there is none ([`DirectPatchDefect::NoPositiveRoot`]) the
/// end data admit no patch between the generators.
///
/// **Result.** `rows[i] = [Pᵢ, Qᵢ]`. The α row is put in standard form
/// first: P = (A₀, wα·A₁, A₂)/w(A₀), then reparameterized by the Möbius
/// factor ρ = 1/√w(P₂) to the end weights 1 and 1 (before c is computed,
/// so that the β row follows it); Q = (B₀/c, wβ·B₁, c·B₂)/w(B₀/c) starts
/// with weight 1 too, so u is affine along g₀. The patch is the
/// segment between α and β of every generator, X(t, u) = (1 − u)·P(t) +
/// u·Q(t); its tangent plane along g₀ is τ₀ and along g₁ is τ₁.
///
/// **Parallel planes** (Fig. 9). For α ∥ β the line a is at infinity and
/// aᵢ, bᵢ are proportional to the weights of Aᵢ, Bᵢ: the formulas give
/// parabolas, the α row a polynomial one (weights 1, 1, 1, by the standard
/// form), the β row weights 1, c', c'² from the Möbius factor (the
/// connection of its frame points parallel to that of the α row). No special case is needed.
///
/// **Cones and cylinders.** When g₀ and g₁ meet (or are parallel) the
/// patch is a quadratic cone (cylinder) and both conics touch a at the
/// same point (Fig. 10). Data taken from a given quadratic cone give back
/// that cone exactly when a lies in one of its tangent planes (outside
/// the patch); for other α, β the result is the cone through the same end
/// data whose sections touch a.
///
/// **Tolerances** (scale-free, [`INCIDENCE_TOLERANCE`] τᵢ = 1e-9 and
/// [`DEPENDENCE_TOLERANCE`] τd = 1e-12): gₖ ⊂ τₖ when the sine of the
/// angle between τₖ and the pencil of planes through gₖ is at most τᵢ
/// (τₖ is then replaced by its projection onto that pencil, so the
/// result is developable to rounding even for data that are incident only
/// within τᵢ); gₖ meets a when |β·Aₖ| ≤ τᵢ·‖β‖‖Aₖ‖, and A₁ lies on a
/// when |β·A₁| ≤ τᵢ·‖β‖‖A₁‖ (likewise B₁ with α); the Bézier points of a
/// boundary are collinear when ‖A₀∧A₁∧A₂‖ ≤ τd·‖A₀‖‖A₁‖‖A₂‖; α = β within
/// τd; Eᵢⱼ vanishes when |Eᵢⱼ| ≤ τd·‖F₀‖‖F₁‖‖Bᵢ'‖‖Bⱼ'‖.
///
/// **Errors**, in this order: [`Error::CoincidentReferencePlanes`];
/// [`Error::DirectPatch`] with [`DirectPatchDefect::GeneratorOffTangentPlane`]
/// (for end 0, then 1), [`DirectPatchDefect::GeneratorInReference`],
/// [`DirectPatchDefect::GeneratorParallelToReference`] (its point at
/// infinity), [`DirectPatchDefect::GeneratorMeetsAxis`],
/// [`DirectPatchDefect::NoConicSegment`] (α, then β),
/// [`DirectPatchDefect::EndTangentsMeetOnAxis`],
/// [`DirectPatchDefect::NoPositiveRoot`]; then [`Error::PatchAtInfinity`]
/// when a boundary conic passes through infinity between the generators
/// (a weight root in [0, 1], the first such t, α before β).
///
/// ```
/// use developable::prelude::*;
/// use developable::{HermiteEnd, direct_patch};
/// use glam::DVec3;
/// // The cylinder x² + y² = 1 along the generators at φ = 0 and φ = π/2.
/// let end = |phi: f64| {
///     let (c, s) = (phi.cos(), phi.sin());
///     let p = Point::from_cartesian(DVec3::new(c, s, 0.0)).unwrap();
///     let q = Point::from_cartesian(DVec3::new(c, s, 1.0)).unwrap();
///     HermiteEnd::new(Line::from_points(p, q).unwrap(), Plane::from_equation(c, s, 0.0, -1.0).unwrap())
/// };
/// // α: z = 0 and β: 2z = x + 1 meet in the line x = −1, z = 0 of the tangent plane x = −1.
/// let alpha = Plane::from_equation(0.0, 0.0, 1.0, 0.0).unwrap();
/// let beta = Plane::from_equation(1.0, 0.0, -2.0, 1.0).unwrap();
/// let s = direct_patch(alpha, beta, end(0.0), end(std::f64::consts::FRAC_PI_2)).unwrap();
/// assert_eq!(s.degrees(), (2, 1));
/// assert!(s.developability_defect().unwrap() < 1e-14);
/// for (t, u) in [(0.0, 0.3), (0.4, 0.0), (0.7, 1.0), (0.5, 0.5)] {
///     let p = s.point(t, u).unwrap();
///     assert!((p.x.hypot(p.y) - 1.0).abs() < 1e-14); // on the cylinder
/// }
/// assert!((s.point(0.0, 1.0).unwrap() - DVec3::new(1.0, 0.0, 1.0)).length() < 1e-15);
/// ```
///
/// [Pottmann & Farin 1995]: https://doi.org/10.1016/0167-8396(94)00031-M
pub fn direct_patch(
    alpha: Plane,
    beta: Plane,
    start: HermiteEnd,
    end: HermiteEnd,
) -> Result<RationalSurface, Error> {
    if alpha.coincides_within(beta, DEPENDENCE_TOLERANCE) {
        return Err(Error::CoincidentReferencePlanes);
    }
    let (al, be) = (rescaled(alpha.homogeneous()), rescaled(beta.homogeneous()));
    let ends = [start, end];
    let mut tau = [DVec4::ZERO; 2];
    for (k, e) in ends.iter().enumerate() {
        tau[k] = tangent_plane_through(e, k)?;
    }
    let mut on_alpha = [DVec4::ZERO; 2];
    let mut on_beta = [DVec4::ZERO; 2];
    for (k, e) in ends.iter().enumerate() {
        on_alpha[k] = generator_point(e.generator, alpha, k, ReferencePlane::Alpha)?;
        on_beta[k] = generator_point(e.generator, beta, k, ReferencePlane::Beta)?;
    }
    for (k, &x) in on_alpha.iter().enumerate() {
        let incidence = scaled_incidence(be, x);
        if incidence <= INCIDENCE_TOLERANCE {
            return Err(defect(DirectPatchDefect::GeneratorMeetsAxis {
                end: k,
                incidence,
            }));
        }
    }
    let a1 = rescaled(wedge_vectors(tau[0], tau[1], al));
    let b1 = rescaled(wedge_vectors(tau[0], tau[1], be));
    let triangle_a = [on_alpha[0], a1, on_alpha[1]];
    let triangle_b = [on_beta[0], b1, on_beta[1]];
    for (points, plane) in [
        (&triangle_a, ReferencePlane::Alpha),
        (&triangle_b, ReferencePlane::Beta),
    ] {
        let dependence = scaled_dependence(points);
        if !(dependence > DEPENDENCE_TOLERANCE) {
            return Err(defect(DirectPatchDefect::NoConicSegment {
                plane,
                dependence,
            }));
        }
    }
    for incidence in [scaled_incidence(be, a1), scaled_incidence(al, b1)] {
        if incidence <= INCIDENCE_TOLERANCE {
            return Err(defect(DirectPatchDefect::EndTangentsMeetOnAxis {
                incidence,
            }));
        }
    }
    let p = standard_form(unit_start_weight(touching_row(triangle_a, be)));
    let q = touching_row(triangle_b, al);
    let c = mobius_factor(&p, &q)?;
    let q = unit_start_weight([q[0] / c, q[1], q[2] * c]);
    for (row, plane) in [(&p, ReferencePlane::Alpha), (&q, ReferencePlane::Beta)] {
        if let Some(t) = first_weight_root(row) {
            return Err(Error::PatchAtInfinity { t, plane });
        }
    }
    RationalSurface::from_bezier_net((0..3).map(|i| vec![p[i], q[i]]).collect())
}

#[inline]
fn defect(d: DirectPatchDefect) -> Error {
    Error::DirectPatch(d)
}

/// |V·X| / (‖V‖‖X‖), 0 for a zero vector.
fn scaled_incidence(v: DVec4, x: DVec4) -> f64 {
    let scale = v.length() * x.length();
    if scale > 0.0 {
        v.dot(x).abs() / scale
    } else {
        0.0
    }
}

/// ‖A∧B∧C‖ / (‖A‖‖B‖‖C‖), 0 when a factor is zero.
fn scaled_dependence([a, b, c]: &[DVec4; 3]) -> f64 {
    let scale = a.length() * b.length() * c.length();
    if scale > 0.0 {
        wedge_vectors(*a, *b, *c).length() / scale
    } else {
        0.0
    }
}

/// τ projected onto the pencil of planes through g, after checking that
/// the sine of the angle between τ and the pencil is at most
/// [`INCIDENCE_TOLERANCE`]. The pencil is spanned by the joins of g with
/// the four basis points of ℝ⁴; an orthonormal basis of it comes from the
/// longest join and the longest residual of the others (Gram–Schmidt).
fn tangent_plane_through(e: &HermiteEnd, end: usize) -> Result<DVec4, Error> {
    let joins: Vec<DVec4> = [DVec4::X, DVec4::Y, DVec4::Z, DVec4::W]
        .into_iter()
        .filter_map(|x| {
            let p = crate::Point::from_homogeneous(x).ok()?;
            Some(e.generator.join(p)?.homogeneous())
        })
        .collect();
    let longest = |v: &[DVec4]| {
        v.iter()
            .copied()
            .max_by(|a, b| a.length().total_cmp(&b.length()))
    };
    let u = longest(&joins).unwrap_or(DVec4::ZERO).normalize_or_zero();
    let residuals: Vec<DVec4> = joins
        .iter()
        .map(|&j| j / j.length() - j.dot(u) / j.length() * u)
        .collect();
    let v = longest(&residuals)
        .unwrap_or(DVec4::ZERO)
        .normalize_or_zero();
    let tau = e.tangent_plane.homogeneous();
    let tau = tau / tau.length();
    let projected = tau.dot(u) * u + tau.dot(v) * v;
    let incidence = (tau - projected).length();
    if !(incidence <= INCIDENCE_TOLERANCE) {
        return Err(defect(DirectPatchDefect::GeneratorOffTangentPlane {
            end,
            incidence,
        }));
    }
    Ok(rescaled(projected))
}

/// g ∩ γ as a rescaled vector, or the defect of a generator in γ or
/// parallel to it.
fn generator_point(
    g: Line,
    gamma: Plane,
    end: usize,
    plane: ReferencePlane,
) -> Result<DVec4, Error> {
    let x = g
        .meet(gamma)
        .ok_or(defect(DirectPatchDefect::GeneratorInReference {
            end,
            plane,
        }))?;
    if x.is_at_infinity() {
        return Err(defect(DirectPatchDefect::GeneratorParallelToReference {
            end,
            plane,
        }));
    }
    Ok(rescaled(x.homogeneous()))
}

/// The Bézier points (X₀, w·X₁, ±X₂) of the conic segment from X₀ to X₂
/// with the tangents X₀X₁, X₁X₂ that touches the line of its plane with
/// `other` and does not contain the touching point: xᵢ = other·Xᵢ,
/// X₂ negated if x₀x₂ < 0, w = sign(x₀)·√(x₀x₂)/x₁.
fn touching_row([x0, x1, x2]: [DVec4; 3], other: DVec4) -> [DVec4; 3] {
    let (a0, a1, mut a2) = (other.dot(x0), other.dot(x1), other.dot(x2));
    let x2 = if a0 * a2 < 0.0 {
        a2 = -a2;
        -x2
    } else {
        x2
    };
    let w = a0.signum() * a0.abs().sqrt() * a2.abs().sqrt() / a1;
    [x0, w * x1, x2]
}

/// det[A, B, C, D].
#[inline]
fn det4(a: DVec4, b: DVec4, c: DVec4, d: DVec4) -> f64 {
    wedge_vectors(a, b, c).dot(d)
}

/// The coefficients (E₀₁, E₀₂, E₁₂) of the Möbius factor's quadratic
/// E₁₂c² + E₀₂c + E₀₁ and their scales ‖F₀‖‖F₁‖‖Bᵢ‖‖Bⱼ‖.
fn mobius_coefficients(p: &[DVec4; 3], q: &[DVec4; 3]) -> ([f64; 3], [f64; 3]) {
    let (f0, f1) = (p[0] + p[1], p[1] + p[2]);
    let s = f0.length() * f1.length();
    let pairs = [(0, 1), (0, 2), (1, 2)];
    let e = pairs.map(|(i, j)| det4(f0, f1, q[i], q[j]));
    let scale = pairs.map(|(i, j)| s * q[i].length() * q[j].length());
    (e, scale)
}

/// The two roots of e₂c² + e₁c + e₀ = 0 by the cancellation-free formula
/// (q = −(e₁ + sign(e₁)·√disc)/2, roots e₀/q and q/e₂); the common real
/// part when rounding makes the discriminant negative, ±∞ for e₂ = 0.
fn quadratic_roots(e2: f64, e1: f64, e0: f64) -> [f64; 2] {
    let disc = (e1 * e1 - 4.0 * e0 * e2).max(0.0);
    let q = -0.5 * (e1 + e1.signum() * disc.sqrt());
    if q == 0.0 {
        return [0.0, 0.0];
    }
    [e0 / q, q / e2]
}

/// The positive root c of E₁₂c² + E₀₂c + E₀₁ = 0 (see [`direct_patch`]).
/// The other root is −√(b₀/b₂) < 0, so a positive one exists exactly when
/// E₀₁ and E₁₂ are non-negligible and of opposite signs.
fn mobius_factor(p: &[DVec4; 3], q: &[DVec4; 3]) -> Result<f64, Error> {
    let ([e01, e02, e12], [s01, _, s12]) = mobius_coefficients(p, q);
    let roots = quadratic_roots(e12, e02, e01);
    let opposite = e01 * e12 < 0.0
        && e01.abs() > DEPENDENCE_TOLERANCE * s01
        && e12.abs() > DEPENDENCE_TOLERANCE * s12;
    match roots.into_iter().find(|&c| c > 0.0 && c.is_finite()) {
        Some(c) if opposite => Ok(c),
        _ => Err(defect(DirectPatchDefect::NoPositiveRoot { roots })),
    }
}

/// The row divided by the weight of its first point (finite, checked).
fn unit_start_weight(row: [DVec4; 3]) -> [DVec4; 3] {
    let w = row[0].w;
    row.map(|x| x / w)
}

/// The row reparameterized by the Möbius factor ρ = 1/√w₂ that makes its
/// end weights equal, (P₀, ρ·P₁, ρ²·P₂), when w₀ = 1 and w₂ > 0 (for
/// w₂ ≤ 0 the conic passes through infinity and the row is kept).
fn standard_form(row: [DVec4; 3]) -> [DVec4; 3] {
    let w2 = row[2].w;
    if !(w2 > 0.0) {
        return row;
    }
    let r = 1.0 / w2.sqrt();
    [row[0], r * row[1], (r * r) * row[2]]
}

/// The first root in [0, 1] of the row's weight polynomial (Bernstein
/// coefficients wᵢ), if any.
fn first_weight_root(row: &[DVec4; 3]) -> Option<f64> {
    let w = row.map(|x| x.w);
    let scale = row.iter().map(|x| x.length()).fold(0.0_f64, f64::max);
    let mut roots = Vec::new();
    if !bernstein_roots(&w, 0.0, 1.0, scale, &mut roots) {
        return Some(0.0);
    }
    roots.into_iter().filter(|t| t.is_finite()).reduce(f64::min)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Point, RationalCurve};
    use glam::DVec3;

    fn pt(x: f64, y: f64, z: f64) -> Point {
        Point::from_cartesian(DVec3::new(x, y, z)).unwrap()
    }

    fn pl(a: f64, b: f64, c: f64, d: f64) -> Plane {
        Plane::from_equation(a, b, c, d).unwrap()
    }

    /// Tangent data of the cylinder x² + y² = 1 at φ.
    fn cylinder_end(phi: f64) -> HermiteEnd {
        let (c, s) = (phi.cos(), phi.sin());
        HermiteEnd::new(
            Line::from_points(pt(c, s, 0.0), pt(c, s, 1.0)).unwrap(),
            pl(c, s, 0.0, -1.0),
        )
    }

    /// A skew configuration: generators of the tangent surface of the
    /// twisted cubic (t, t², t³) at two parameters, with their osculating planes.
    fn cubic_end(t: f64) -> HermiteEnd {
        let c = DVec3::new(t, t * t, t * t * t);
        let d = DVec3::new(1.0, 2.0 * t, 3.0 * t * t);
        let n = DVec3::new(3.0 * t * t, -3.0 * t, 1.0);
        HermiteEnd::new(
            Line::from_points(
                Point::from_cartesian(c).unwrap(),
                Point::from_cartesian(c + d).unwrap(),
            )
            .unwrap(),
            Plane::from_point_normal(c, n).unwrap(),
        )
    }

    /// Whether the plane through p with normal n is an osculating plane of
    /// the twisted cubic (scale-free sine and distance).
    fn osculation_defect(p: DVec3, n: DVec3) -> f64 {
        let s = -n.y / (3.0 * n.z);
        let m = DVec3::new(3.0 * s * s, -3.0 * s, 1.0).normalize();
        let c = DVec3::new(s, s * s, s * s * s);
        n.normalize().cross(m).length().max((p - c).dot(m).abs())
    }

    /// Two osculating planes of the twisted cubic as reference planes: the
    /// tangent surface between its generators at 0.2 and 0.9 is a (2, 1) patch.
    fn cubic_planes() -> (Plane, Plane) {
        (cubic_end(-2.0).tangent_plane, cubic_end(-1.0).tangent_plane)
    }

    #[test]
    fn the_other_root_is_the_line_a() {
        let (alpha, beta) = cubic_planes();
        let (e0, e1) = (cubic_end(0.2), cubic_end(0.9));
        let mut tau = [DVec4::ZERO; 2];
        for (k, e) in [e0, e1].iter().enumerate() {
            tau[k] = tangent_plane_through(e, k).unwrap();
        }
        let (al, be) = (rescaled(alpha.homogeneous()), rescaled(beta.homogeneous()));
        let pts = |g: &HermiteEnd, h: Plane| rescaled(g.generator.meet(h).unwrap().homogeneous());
        let p = touching_row(
            [
                pts(&e0, alpha),
                rescaled(wedge_vectors(tau[0], tau[1], al)),
                pts(&e1, alpha),
            ],
            be,
        );
        let q = touching_row(
            [
                pts(&e0, beta),
                rescaled(wedge_vectors(tau[0], tau[1], be)),
                pts(&e1, beta),
            ],
            al,
        );
        let ([e01, e02, e12], _) = mobius_coefficients(&p, &q);
        let roots = quadratic_roots(e12, e02, e01);
        let negative = roots.into_iter().find(|&c| c < 0.0).unwrap();
        // The predicted root −√(b₀/b₂).
        let (b0, b2) = (al.dot(q[0]), al.dot(q[2]));
        assert!((negative + (b0 / b2).sqrt()).abs() < 1e-12 * negative.abs());
        // At that c, the tangent of the β conic at t = ½ is a = α ∩ β.
        let tangent = Line::from_points(
            Point::from_homogeneous(q[0] + negative * q[1]).unwrap(),
            Point::from_homogeneous(q[1] + negative * q[2]).unwrap(),
        )
        .unwrap();
        assert!(tangent.coincides_within(Line::from_planes(alpha, beta).unwrap(), 1e-12));
        // Both conics touch a: the weight polynomial in the other plane has a double root.
        for (row, other) in [(p, be), (q, al)] {
            let [x0, x1, x2] = row.map(|x| other.dot(x));
            assert!((x1 * x1 - x0 * x2).abs() < 1e-14 * x1 * x1);
        }
        let s = direct_patch(alpha, beta, e0, e1).unwrap();
        assert!(s.developability_defect().unwrap() < 1e-13);
    }

    #[test]
    fn tangent_surface_of_the_twisted_cubic_is_reproduced() {
        let (alpha, beta) = cubic_planes();
        let s = direct_patch(alpha, beta, cubic_end(0.2), cubic_end(0.9)).unwrap();
        for k in 0..=10 {
            for u in [0.0, 0.3, 0.7, 1.0] {
                let (t, p) = (k as f64 / 10.0, s.point(k as f64 / 10.0, u).unwrap());
                let n = s.normal(t, u).unwrap();
                assert!(osculation_defect(p, n) < 1e-14, "({t}, {u})");
            }
        }
    }

    #[test]
    fn patch_has_the_end_data() {
        let (alpha, beta) = cubic_planes();
        let (e0, e1) = (cubic_end(0.2), cubic_end(0.9));
        let s = direct_patch(alpha, beta, e0, e1).unwrap();
        let rows = s.rows();
        for (i, row) in rows.iter().enumerate() {
            assert!(
                alpha.contains(Point::from_homogeneous(row[0]).unwrap()),
                "{i}"
            );
            assert!(
                beta.contains(Point::from_homogeneous(row[1]).unwrap()),
                "{i}"
            );
        }
        for (t, e) in [(0.0, e0), (1.0, e1)] {
            let a = Point::from_homogeneous(s.eval_homogeneous(t, 0.0).unwrap()).unwrap();
            let b = Point::from_homogeneous(s.eval_homogeneous(t, 1.0).unwrap()).unwrap();
            assert!(Line::from_points(a, b).unwrap().coincides(e.generator));
            let n = s.normal(t, 0.5).unwrap();
            let p = s.point(t, 0.5).unwrap();
            let tangent = Plane::from_point_normal(p, n).unwrap();
            assert!(tangent.coincides(e.tangent_plane), "t = {t}");
        }
        // Positive weights at both corners of t = 0.
        assert!(rows[0][0].w == 1.0 && rows[0][1].w == 1.0);
        let w = s.column_curve(0).unwrap();
        assert!(w.control_vectors().iter().all(|x| x.w > 0.0));
    }

    /// Tangent data of the cone x² + y² = z² at φ.
    fn cone_end(phi: f64) -> HermiteEnd {
        let (c, s) = (phi.cos(), phi.sin());
        HermiteEnd::new(
            Line::from_points(Point::ORIGIN, pt(c, s, 1.0)).unwrap(),
            pl(c, s, -1.0, 0.0),
        )
    }

    #[test]
    fn parallel_planes_give_parabolas() {
        // Parallel to the tangent plane x + z = 0 of the cone (along φ = π):
        // the sections are parabolas.
        let (alpha, beta) = (pl(1.0, 0.0, 1.0, -1.0), pl(-2.0, 0.0, -2.0, 4.0));
        let s = direct_patch(alpha, beta, cone_end(-1.0), cone_end(1.5)).unwrap();
        assert!(s.developability_defect().unwrap() < 1e-13);
        for k in 0..=10 {
            for u in [0.0, 0.5, 1.0] {
                let p = s.point(k as f64 / 10.0, u).unwrap();
                assert!((p.x.hypot(p.y) - p.z).abs() < 1e-14 * p.z.abs().max(1.0));
            }
        }
        // A homothety from the vertex maps one parabola onto the other: both polynomial.
        for row in s.rows() {
            assert!((row[0].w - 1.0).abs() < 1e-14 && (row[1].w - 1.0).abs() < 1e-14);
        }
        // Skew generators (of the twisted cubic's tangent surface) between z = 1 and z = 3.
        let (alpha, beta) = (pl(0.0, 0.0, 1.0, -1.0), pl(0.0, 0.0, 1.0, -3.0));
        let s = direct_patch(alpha, beta, cubic_end(0.6), cubic_end(1.0)).unwrap();
        assert!(s.developability_defect().unwrap() < 1e-13);
        // The α row is a polynomial parabola: weights 1, 1, 1.
        let rows = s.rows();
        for row in &rows {
            assert!((row[0].w - 1.0).abs() < 1e-14);
        }
        // The β row: weights 1, c, c² (a parabola, not polynomial in general).
        let (w0, w1, w2) = (rows[0][1].w, rows[1][1].w, rows[2][1].w);
        assert!((w1 * w1 - w0 * w2).abs() < 1e-13 * w1 * w1);
        assert!((w1 - 1.0).abs() > 1e-3);
    }

    #[test]
    fn cylinder_is_reproduced() {
        let (alpha, beta) = (pl(0.0, 0.0, 1.0, 0.0), pl(1.0, 0.0, -2.0, 1.0));
        let s = direct_patch(alpha, beta, cylinder_end(-0.5), cylinder_end(1.9)).unwrap();
        for k in 0..=10 {
            for u in [0.0, 0.5, 1.0] {
                let p = s.point(k as f64 / 10.0, u).unwrap();
                assert!((p.x.hypot(p.y) - 1.0).abs() < 1e-14);
            }
        }
    }

    #[test]
    fn defects_are_named() {
        let (alpha, beta) = (pl(0.0, 0.0, 1.0, 0.0), pl(1.0, 0.0, -2.0, 1.0));
        let (e0, e1) = (cylinder_end(0.0), cylinder_end(1.0));
        let err = |a, b, x, y| direct_patch(a, b, x, y).unwrap_err();
        assert_eq!(err(alpha, alpha, e0, e1), Error::CoincidentReferencePlanes);
        let off = HermiteEnd::new(e1.generator, e0.tangent_plane);
        assert!(matches!(
            err(alpha, beta, e0, off),
            Error::DirectPatch(DirectPatchDefect::GeneratorOffTangentPlane { end: 1, .. })
        ));
        // A generator in α (the tangent line of the circle at φ = 0 lies in τ₀).
        let flat = HermiteEnd::new(
            Line::from_points(pt(1.0, 0.0, 0.0), pt(1.0, 1.0, 0.0)).unwrap(),
            e0.tangent_plane,
        );
        assert_eq!(
            err(alpha, beta, flat, e1),
            Error::DirectPatch(DirectPatchDefect::GeneratorInReference {
                end: 0,
                plane: ReferencePlane::Alpha
            })
        );
        // Parallel to α and β: a horizontal line at height 1 in τ₀, against z = 0 and z = 2.
        let level = HermiteEnd::new(
            Line::from_points(pt(1.0, 0.0, 1.0), pt(1.0, 1.0, 1.0)).unwrap(),
            e0.tangent_plane,
        );
        assert_eq!(
            err(alpha, pl(0.0, 0.0, 1.0, -2.0), e1, level),
            Error::DirectPatch(DirectPatchDefect::GeneratorParallelToReference {
                end: 1,
                plane: ReferencePlane::Alpha
            })
        );
        // The generator at φ = π lies in the plane x = −1 and meets a.
        assert!(matches!(
            err(alpha, beta, cylinder_end(std::f64::consts::PI), e1),
            Error::DirectPatch(DirectPatchDefect::GeneratorMeetsAxis { end: 0, .. })
        ));
        // Equal tangent planes: no triangle.
        assert!(matches!(
            err(alpha, beta, e0, e0),
            Error::DirectPatch(DirectPatchDefect::NoConicSegment {
                plane: ReferencePlane::Alpha,
                ..
            })
        ));
        // φ = ±π/2: the tangent planes y = ±1 are parallel; with parallel α, β
        // (z = 0, z = 1) their lines in α meet at infinity, on a.
        assert!(matches!(
            err(
                alpha,
                pl(0.0, 0.0, 1.0, -1.0),
                cylinder_end(-std::f64::consts::FRAC_PI_2),
                cylinder_end(std::f64::consts::FRAC_PI_2)
            ),
            Error::DirectPatch(DirectPatchDefect::EndTangentsMeetOnAxis { .. })
        ));
        for e in [
            err(alpha, alpha, e0, e1),
            err(alpha, beta, e0, e0),
            err(alpha, beta, e0, off),
        ] {
            assert!(!e.to_string().is_empty());
        }
    }
}
