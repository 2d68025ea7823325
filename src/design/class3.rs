//! Developables of class 3 and their conics ([Pottmann & Farin 1995], §5,
//! eq. 14–16): the tangent surfaces of twisted cubics, dual cubic Bézier
//! curves of planes.
//!
//! Such a surface S is covered by a one-parameter family of conics, one in
//! each tangent plane U(t₀): the section S ∩ U(t₀) is the generator at t₀
//! (twice) and a conic. In terms of the blossom R[·, ·, ·] of the line of
//! regression, that conic is s ↦ R[t₀, s, s] — a point of the tangent line
//! at s (two arguments s) in the osculating plane at t₀ (one argument t₀).
//! Conversely, two conic segments in two planes bound a cubic developable
//! S(s, t) = (1 − s)·C₁(t) + s·C₂(t) under the conditions of
//! [`cubic_developable_through_conics`].
//!
//! [Pottmann & Farin 1995]: https://doi.org/10.1016/0167-8396(94)00031-M

use glam::DVec4;

use crate::error::{ConicCondition, Undefined};
use crate::projective::{rescaled, wedge_vectors};
use crate::{
    BezierCurve, CurveForm, DEPENDENCE_TOLERANCE, DualBezier, Error, INCIDENCE_TOLERANCE,
    PlaneCurve, PointCurveDevelopables, RationalCurve, RationalSurface, projective_distance,
};

/// The conic of a class-3 developable in its own tangent plane U(t₀)
/// (§5, after eq. 14): the section S ∩ U(t₀) without the generator at t₀,
/// as the rational quadratic Bézier curve of points
///
/// ```text
/// K(s) = R[t₀, s, s],   Bézier points R[t₀, 0, 0], R[t₀, 0, 1], R[t₀, 1, 1]
/// ```
///
/// with R[·, ·, ·] the blossom of the line of regression
/// ([`PlaneCurve::line_of_regression`]). K(s) lies on the generator at s
/// (two arguments s: the tangent of R at s) and in U(t₀) (one argument
/// t₀: the osculating plane of R at t₀); it touches the line of regression
/// at s = t₀ and every other tangent plane's trace U(t₀) ∩ U(t₁) at
/// R[t₀, t₁, t₁]. The paper's derivative conic R′ ∝ R[∞, s, s] is the
/// member at infinity. Any t₀ ∈ [0, 1], the ends included. Errors: a
/// degree other than 3 ([`Error::Degree`]), t₀ outside [0, 1], the errors
/// of the line of regression, and collinear Bézier points (within
/// [`DEPENDENCE_TOLERANCE`], scale-free: the developable is a cone or a
/// cylinder, [`Error::Degenerate`] with [`Undefined::TangentPlaneConic`]).
///
/// ```
/// use developable::prelude::*;
/// use developable::tangent_plane_conic;
/// use glam::DVec4;
/// // The osculating planes of the twisted cubic (t, t², t³).
/// let u = DualBezier::new(vec![DVec4::new(0.0, 0.0, -1.0, 0.0), DVec4::new(0.0, 1.0, -1.0, 0.0),
///     DVec4::new(-1.0, 2.0, -1.0, 0.0), DVec4::new(-3.0, 3.0, -1.0, 1.0)]).unwrap();
/// let k = tangent_plane_conic(&u, 0.25).unwrap();
/// for s in [0.0, 0.4, 1.0] {
///     let x = k.eval(s).unwrap();
///     assert!(u.tangent_plane(0.25).unwrap().contains(x)); // in U(t₀)
///     assert!(u.generator(s).unwrap().contains(x));        // on the surface
/// }
/// ```
pub fn tangent_plane_conic(curve: &DualBezier, t0: f64) -> Result<BezierCurve, Error> {
    let m = curve.degree();
    if m != 3 {
        return Err(Error::Degree {
            min: 3,
            max: 3,
            found: m,
        });
    }
    if !(0.0..=1.0).contains(&t0) {
        return Err(Error::ParameterOutOfDomain {
            parameter: crate::Parameter::T,
            value: t0,
            start: 0.0,
            end: 1.0,
        });
    }
    let r = curve.line_of_regression()?;
    let p = [
        r.blossom(&[t0, 0.0, 0.0])?,
        r.blossom(&[t0, 0.0, 1.0])?,
        r.blossom(&[t0, 1.0, 1.0])?,
    ];
    if dependence(p[0], p[1], p[2]) <= DEPENDENCE_TOLERANCE {
        return Err(Error::Degenerate {
            what: Undefined::TangentPlaneConic,
            t: t0,
            u: None,
        });
    }
    BezierCurve::new(p.to_vec())
}

/// The options of [`cubic_developable_through_conics`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ConicJoin {
    /// Scale-free tolerance of the coplanarity and tangency conditions
    /// (see [`ConicCondition`] for the measures); default
    /// [`INCIDENCE_TOLERANCE`].
    pub tolerance: f64,
    /// When only the tangency (weight) condition fails, adjust the middle
    /// weights of the conics (the paper's remedy) instead of erroring.
    pub adjust_weights: bool,
}

impl Default for ConicJoin {
    fn default() -> Self {
        ConicJoin {
            tolerance: INCIDENCE_TOLERANCE,
            adjust_weights: false,
        }
    }
}

/// How [`cubic_developable_through_conics`] changed the middle weights.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WeightAdjustment {
    /// The factors ω₁, ω₂ of the middle control vectors A₁, C₁ (1 where
    /// the conic already touched the line π₁ ∩ π₂).
    pub factors: [f64; 2],
    /// The tangency defects before the adjustment (the measure of
    /// [`ConicCondition::FirstTangency`]).
    pub defects: [f64; 2],
    /// How far each conic moved: the largest Cartesian distance between
    /// its old and new points at equal parameters (65 samples; an upper
    /// bound of the distance from each new point to the old conic), `None`
    /// where a conic reaches infinity.
    pub displacement: [Option<f64>; 2],
}

/// The cubic developable through two conic segments
/// ([`cubic_developable_through_conics`]).
#[derive(Clone, Debug, PartialEq)]
pub struct CubicThroughConics {
    /// The line of regression: the twisted cubic with the control polygon
    /// B₀ … B₃ (weights included), parameterized like the surface (its
    /// tangent at t is the generator S(·, t)).
    pub line_of_regression: BezierCurve,
    /// The developable in dual form: the osculating planes of the line of
    /// regression (a dual cubic).
    pub tangent_planes: DualBezier,
    /// The (2, 1) patch S(t, u) = (1 − u)·C₁(t) + u·C₂(t) (eq. 16): row
    /// u = 0 is [`first`](Self::first), row u = 1 [`second`](Self::second).
    pub surface: RationalSurface,
    /// The first conic as used (its middle weight adjusted if asked).
    pub first: BezierCurve,
    /// The second conic as used: adjusted if asked, and reparameterized
    /// (Möbius, Cᵢ ↦ ±cⁱ·Cᵢ) so that C₂(t) lies on the generator through
    /// C₁(t).
    pub second: BezierCurve,
    /// The weight adjustment made, if any.
    pub adjustment: Option<WeightAdjustment>,
}

/// The developable of class 3 through two conic segments C₁, C₂ given as
/// rational quadratic Bézier curves with control points A₀, A₁, A₂ and
/// C₀, C₁, C₂ in two planes π₁, π₂ (§5, eq. 14–16). Its line of
/// regression B(t) has the control polygon
///
/// ```text
/// B₁ = A₀C₀ ∩ A₁C₁,   B₂ = A₁C₁ ∩ A₂C₂,
/// cr(Bᵢ, Aᵢ; Cᵢ, Bᵢ₊₁) equal for i = 0, 1, 2   (eq. 15, gives B₀ and B₃)
/// S(t, u) = (1 − u)·C₁(t) + u·C₂(t)            (eq. 16)
/// ```
///
/// computed projectively (the cross ratios from coordinates on the lines,
/// never from distances), so points at infinity are fine. With factors
/// Xᵢ, Yᵢ such that
///
/// ```text
/// Aᵢ − Xᵢ·Cᵢ ∝ Bᵢ₊₁,   Aᵢ − Yᵢ·Cᵢ ∝ Bᵢ,   eq. 15:  Yᵢ/Xᵢ = ρ (i = 0, 1, 2)
/// B₀ = A₀ − ρ·X₀·C₀,   B₃ = A₂ − (Y₂/ρ)·C₂
/// ```
///
/// The weighted control vectors are Bᵢ = Aᵢ − Yᵢ·Cᵢ (i ≤ 2) and
/// B₃ = ν·(A₂ − X₂·C₂), ν from B₁ = ν·(A₀ − X₀·C₀); C₂ is
/// reparameterized by Cᵢ ↦ ±cⁱCᵢ, c = X₁/X₀, so that corresponding points
/// span the generators.
///
/// Conditions, each a scale-free measure against `options.tolerance`
/// ([`Error::ConicPair`] names the failing [`ConicCondition`] and its
/// size): non-degenerate conics in distinct planes; A₀, C₀, A₁, C₁
/// coplanar (the osculating plane at B₀) and A₁, C₁, A₂, C₂ coplanar (at
/// B₃); distinct Aᵢ, Cᵢ and a non-degenerate cross ratio; and the line
/// π₁ ∩ π₂ tangent to both conics (the weight condition: fᵢ = π₂·Aᵢ has
/// f₁² = f₀f₂). With `adjust_weights`, a failing tangency is repaired by
/// A₁ ↦ ω·A₁, ω = √(f₀f₂)/|f₁| (the paper's weight adjustment; end points
/// and end tangents stay), reported in [`CubicThroughConics::adjustment`];
/// impossible when π₁ ∩ π₂ separates the conic's end points. Segments on
/// opposite arcs of the developable (c < 0) are an error, and so is a conic
/// in an end plane of the patch (through B₀ or B₃: its Aᵢ are vertices Bᵢ,
/// the cross ratio of eq. 15 degenerates to 0 or 1 and leaves B₀ or B₃
/// undetermined; [`ConicCondition::CrossRatio`]).
///
/// ```
/// use developable::prelude::*;
/// use developable::{ConicJoin, cubic_developable_through_conics, tangent_plane_conic};
/// use glam::DVec4;
/// let u = DualBezier::new(vec![DVec4::new(0.0, 0.0, -1.0, 0.0), DVec4::new(0.0, 1.0, -1.0, 0.0),
///     DVec4::new(-1.0, 2.0, -1.0, 0.0), DVec4::new(-3.0, 3.0, -1.0, 1.0)]).unwrap();
/// // Two conics of the tangent surface of the twisted cubic give it back.
/// let (k1, k2) = (tangent_plane_conic(&u, 0.2).unwrap(), tangent_plane_conic(&u, 0.7).unwrap());
/// let s = cubic_developable_through_conics(&k1, &k2, &ConicJoin::default()).unwrap();
/// let p = s.line_of_regression.point(0.5).unwrap();
/// assert!((p - glam::DVec3::new(0.5, 0.25, 0.125)).length() < 1e-14);
/// assert!(s.surface.developability_defect().unwrap() < 1e-12);
/// ```
pub fn cubic_developable_through_conics(
    first: &BezierCurve,
    second: &BezierCurve,
    options: &ConicJoin,
) -> Result<CubicThroughConics, Error> {
    for c in [first, second] {
        if c.degree() != 2 {
            return Err(Error::Degree {
                min: 2,
                max: 2,
                found: c.degree(),
            });
        }
    }
    let tol = options.tolerance;
    if !(tol >= 0.0 && tol.is_finite()) {
        return Err(Error::InvalidArgument {
            what: crate::Argument::Tolerance,
            value: tol,
        });
    }
    let fail = |condition, size| Err(Error::ConicPair { condition, size });
    // Each conic's vectors divided by one common factor: the curve is unchanged.
    let tame = |c: &BezierCurve| -> [DVec4; 3] {
        let s = crate::projective::taming_factor(c.scale());
        let v = c.control_vectors();
        [v[0] / s, v[1] / s, v[2] / s]
    };
    let mut a = tame(first);
    let mut c = tame(second);
    // The planes of the conics.
    let d1 = dependence(a[0], a[1], a[2]);
    if d1 <= DEPENDENCE_TOLERANCE {
        return fail(ConicCondition::FirstConicDegenerate, d1);
    }
    let d2 = dependence(c[0], c[1], c[2]);
    if d2 <= DEPENDENCE_TOLERANCE {
        return fail(ConicCondition::SecondConicDegenerate, d2);
    }
    let pi1 = unit(wedge_vectors(
        rescaled(a[0]),
        rescaled(a[1]),
        rescaled(a[2]),
    ));
    let pi2 = unit(wedge_vectors(
        rescaled(c[0]),
        rescaled(c[1]),
        rescaled(c[2]),
    ));
    let planes = projective_distance(pi1, pi2);
    if planes <= DEPENDENCE_TOLERANCE {
        return fail(ConicCondition::SamePlane, planes);
    }
    // Coplanarity of A₀, C₀, A₁, C₁ and of A₁, C₁, A₂, C₂.
    let det4 = |p: DVec4, q: DVec4, r: DVec4, s: DVec4| {
        unit(p).dot(wedge_vectors(unit(q), unit(r), unit(s))).abs()
    };
    let e0 = det4(a[0], c[0], a[1], c[1]);
    if !(e0 <= tol) {
        return fail(ConicCondition::FirstOsculatingPlane, e0);
    }
    let e1 = det4(a[1], c[1], a[2], c[2]);
    if !(e1 <= tol) {
        return fail(ConicCondition::LastOsculatingPlane, e1);
    }
    for i in 0..3 {
        let d = projective_distance(a[i], c[i]);
        if d <= DEPENDENCE_TOLERANCE {
            return fail(ConicCondition::CoincidentControlPoints(i), d);
        }
    }
    // B₁, B₂ as intersections of the edge lines AᵢCᵢ.
    let b1 = meet_lines(a[0], c[0], a[1], c[1]).map_err(|size| Error::ConicPair {
        condition: ConicCondition::EdgesCoincide(0),
        size,
    })?;
    let b2 = meet_lines(a[1], c[1], a[2], c[2]).map_err(|size| Error::ConicPair {
        condition: ConicCondition::EdgesCoincide(1),
        size,
    })?;
    // The cross ratio on the middle edge, ρ = Y₁/X₁.
    let cross_ratio = |rho: f64| 1.0 / (1.0 - rho);
    let (ax, ay) = coordinates(unit(a[1]), b1, b2);
    let (cx, cy) = coordinates(unit(c[1]), b1, b2);
    let least = ax.abs().min(ay.abs()).min(cx.abs()).min(cy.abs());
    if !(least > DEPENDENCE_TOLERANCE) {
        return fail(ConicCondition::CrossRatio, least);
    }
    let rho = (ay * cx) / (ax * cy);
    if !rho.is_finite() || (rho - 1.0).abs() <= DEPENDENCE_TOLERANCE {
        return fail(ConicCondition::CrossRatio, cross_ratio(rho));
    }
    // B₀ from cr(B₀, A₀; C₀, B₁) = cr(B₁, A₁; C₁, B₂): A₀ − X₀C₀ ∝ B₁, B₀ ∝ A₀ − ρX₀C₀.
    let x0 = ratio_towards(a[0], c[0], b1).ok_or(Error::ConicPair {
        condition: ConicCondition::CrossRatio,
        size: cross_ratio(rho),
    })?;
    let b0 = a[0] - rho * x0 * c[0];
    // B₃ likewise: A₂ − Y₂C₂ ∝ B₂, B₃ ∝ A₂ − (Y₂/ρ)C₂.
    let y2 = ratio_towards(a[2], c[2], b2).ok_or(Error::ConicPair {
        condition: ConicCondition::CrossRatio,
        size: cross_ratio(rho),
    })?;
    let b3 = a[2] - (y2 / rho) * c[2];
    for (p, q) in [(b0, b1), (b2, b3)] {
        if projective_distance(p, q) <= DEPENDENCE_TOLERANCE {
            return fail(ConicCondition::CrossRatio, cross_ratio(rho));
        }
    }
    // The weight condition: π₁ ∩ π₂ touches both conics.
    let defects = [tangency(&a, pi2), tangency(&c, pi1)];
    let mut adjustment = None;
    if !(defects[0].abs() <= tol && defects[1].abs() <= tol) {
        if !options.adjust_weights {
            return if defects[0].abs() > tol {
                fail(ConicCondition::FirstTangency, defects[0])
            } else {
                fail(ConicCondition::SecondTangency, defects[1])
            };
        }
        let old = [a, c];
        let mut factors = [1.0; 2];
        for (k, (conic, plane)) in [(&mut a, pi2), (&mut c, pi1)].into_iter().enumerate() {
            if defects[k].abs() <= tol {
                continue;
            }
            // ω²f₁² = f₀f₂ with fᵢ = π·Aᵢ (one common factor for the three).
            let f: Vec<f64> = conic.iter().map(|v| plane.dot(*v)).collect();
            let omega = (f[0] * f[2]).sqrt() / f[1].abs();
            if !(omega > 0.0 && omega.is_finite()) {
                return fail(ConicCondition::WeightAdjustment(k), defects[k]);
            }
            conic[1] *= omega;
            factors[k] = omega;
        }
        let displacement = [displacement(&old[0], &a), displacement(&old[1], &c)];
        adjustment = Some(WeightAdjustment {
            factors,
            defects,
            displacement,
        });
    }
    // The coefficients Xᵢ (Aᵢ − XᵢCᵢ ∝ Bᵢ₊₁) and Yᵢ (Aᵢ − YᵢCᵢ ∝ Bᵢ).
    let bs = [b0, b1, b2, b3];
    let mut xs = [0.0; 3];
    let mut ys = [0.0; 3];
    for i in 0..3 {
        let bad = || Error::ConicPair {
            condition: ConicCondition::CrossRatio,
            size: cross_ratio(rho),
        };
        xs[i] = ratio_towards(a[i], c[i], bs[i + 1]).ok_or_else(bad)?;
        ys[i] = ratio_towards(a[i], c[i], bs[i]).ok_or_else(bad)?;
    }
    // The Möbius factor that makes C₂(t) correspond to C₁(t).
    let mobius = xs[1] / xs[0];
    if !(mobius > 0.0 && mobius.is_finite()) {
        return fail(ConicCondition::OppositeArcs, mobius);
    }
    let mut second_control = [c[0], mobius * c[1], mobius * mobius * c[2]];
    let wsum = |v: &[DVec4]| v.iter().map(|x| x.w).sum::<f64>();
    if wsum(&a) * wsum(&second_control) < 0.0 {
        for v in &mut second_control {
            *v = -*v;
        }
    }
    // The weighted control polygon of the line of regression.
    let e: Vec<DVec4> = (0..3).map(|i| a[i] - ys[i] * c[i]).collect();
    let d0 = a[0] - xs[0] * c[0];
    let nu = e[1].dot(d0) / d0.dot(d0);
    let b3 = nu * (a[2] - xs[2] * c[2]);
    let line_of_regression = BezierCurve::new(vec![e[0], e[1], e[2], b3])?;
    let tangent_planes = line_of_regression.osculating_developable()?;
    let surface =
        RationalSurface::from_bezier_net((0..3).map(|k| vec![a[k], second_control[k]]).collect())?;
    Ok(CubicThroughConics {
        line_of_regression,
        tangent_planes,
        surface,
        first: BezierCurve::new(a.to_vec())?,
        second: BezierCurve::new(second_control.to_vec())?,
        adjustment,
    })
}

/// The unit vector of v (after rescaling, so that nothing overflows).
fn unit(v: DVec4) -> DVec4 {
    let r = rescaled(v);
    let l = r.length();
    if l > 0.0 { r / l } else { r }
}

/// The scale-free dependence ‖Â∧B̂∧Ĉ‖ of three vectors.
fn dependence(a: DVec4, b: DVec4, c: DVec4) -> f64 {
    wedge_vectors(unit(a), unit(b), unit(c)).length()
}

/// The coordinates (ξ, η) of x ≈ ξ·p + η·q (least squares on the line pq;
/// p, q, x unit vectors).
fn coordinates(x: DVec4, p: DVec4, q: DVec4) -> (f64, f64) {
    let (g11, g12, g22) = (p.dot(p), p.dot(q), q.dot(q));
    let det = g11 * g22 - g12 * g12;
    let (px, qx) = (p.dot(x), q.dot(x));
    ((g22 * px - g12 * qx) / det, (g11 * qx - g12 * px) / det)
}

/// The factor x with a − x·c ∝ b for three vectors on one line (the
/// component of a − x·c along the direction of the line other than b
/// vanishes); `None` when c ∝ b (no such factor).
fn ratio_towards(a: DVec4, c: DVec4, b: DVec4) -> Option<f64> {
    // In the basis (b, c⊥) of the line: a = α·b + β·c⊥, c = γ·b + δ·c⊥, x = β/δ.
    let b = unit(b);
    let a_perp = a - a.dot(b) * b;
    let c_perp = c - c.dot(b) * b;
    let cc = c_perp.dot(c_perp);
    if !(cc > (DEPENDENCE_TOLERANCE * c.length()).powi(2)) {
        return None;
    }
    let x = a_perp.dot(c_perp) / cc;
    x.is_finite().then_some(x)
}

/// The intersection (a unit vector) of the coplanar lines pq and rs, or
/// the scale-free size of the result when the lines coincide.
fn meet_lines(p: DVec4, q: DVec4, r: DVec4, s: DVec4) -> Result<DVec4, f64> {
    let (p, q, r, s) = (unit(p), unit(q), unit(r), unit(s));
    // The common plane, and a coordinate point off it.
    let w1 = wedge_vectors(p, q, r);
    let w2 = wedge_vectors(p, q, s);
    let sigma = if w1.length() >= w2.length() { w1 } else { w2 };
    let j = (0..4)
        .max_by(|&i, &k| sigma[i].abs().total_cmp(&sigma[k].abs()))
        .unwrap_or(3);
    let mut z = DVec4::ZERO;
    z[j] = 1.0;
    // The plane through pq and z meets the line rs in the intersection.
    let h = wedge_vectors(p, q, z);
    let x = h.dot(s) * r - h.dot(r) * s;
    let size = x.length() / h.length().max(f64::MIN_POSITIVE);
    if !(size > DEPENDENCE_TOLERANCE) {
        return Err(size);
    }
    Ok(unit(x))
}

/// The tangency defect of the line π₁ ∩ π₂ to a conic in π₁, with π the
/// other plane: fᵢ = π·Aᵢ (the conic touches the line where f₁² = f₀f₂),
/// as the relative discriminant (f₁² − f₀f₂)/(f₁² + |f₀f₂|) ∈ [−1, 1],
/// invariant under scaling and Möbius reparameterization of the conic; a
/// middle weight off by a factor ω gives (ω² − 1)/(ω² + 1).
fn tangency(conic: &[DVec4; 3], plane: DVec4) -> f64 {
    // One common factor for the three vectors (the measure ignores it).
    let s = conic
        .iter()
        .map(|v| v.abs().max_element())
        .fold(0.0_f64, f64::max);
    let f: Vec<f64> = conic.iter().map(|x| plane.dot(*x / s)).collect();
    let (f1, f02) = (f[1] * f[1], f[0] * f[2]);
    (f1 - f02) / (f1 + f02.abs())
}

/// The largest Cartesian distance between two quadratics at 65 equal
/// parameters, `None` where one reaches infinity.
fn displacement(old: &[DVec4; 3], new: &[DVec4; 3]) -> Option<f64> {
    let eval = |v: &[DVec4; 3], t: f64| {
        let s = 1.0 - t;
        s * s * v[0] + 2.0 * s * t * v[1] + t * t * v[2]
    };
    let mut max = 0.0_f64;
    for i in 0..=64 {
        let t = f64::from(i) / 64.0;
        let (x, y) = (eval(old, t), eval(new, t));
        let cartesian = |v: DVec4| crate::Point::from_homogeneous(v).ok()?.to_cartesian();
        let (p, q) = (cartesian(x)?, cartesian(y)?);
        max = max.max((p - q).length());
    }
    max.is_finite().then_some(max)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Plane;

    #[test]
    fn the_conic_at_t0_lies_in_the_tangent_plane_and_on_the_generators() {
        let u = crate::fixtures::twisted_cubic_planes();
        for t0 in [0.0, 0.3, 1.0] {
            let k = tangent_plane_conic(&u, t0).unwrap();
            let plane: Plane = u.tangent_plane(t0).unwrap();
            for s in [0.0, 0.2, 0.7, 1.0] {
                let x = k.eval(s).unwrap();
                assert!(plane.contains(x), "t0 = {t0}, s = {s}");
                assert!(u.generator(s).unwrap().contains(x));
            }
        }
    }

    #[test]
    fn a_cone_has_no_tangent_plane_conic() {
        // Tangent planes of the cone x² + y² = z² through the origin.
        let cone = DualBezier::new(vec![
            DVec4::new(1.0, 0.0, -1.0, 0.0),
            DVec4::new(0.0, 1.0, -1.0, 0.0),
            DVec4::new(-1.0, 0.0, -1.0, 0.0),
            DVec4::new(0.0, -1.0, -1.0, 0.0),
        ])
        .unwrap();
        let e = tangent_plane_conic(&cone, 0.5).unwrap_err();
        assert!(
            matches!(
                e,
                Error::Degenerate {
                    what: Undefined::TangentPlaneConic,
                    ..
                }
            ) || matches!(e, Error::Degenerate { .. }),
            "{e:?}"
        );
        assert!(matches!(
            tangent_plane_conic(&cone, 1.5),
            Err(Error::ParameterOutOfDomain { .. })
        ));
    }

    #[test]
    fn helpers() {
        let (p, q) = (DVec4::X, DVec4::Y);
        let (x, y) = coordinates(unit(2.0 * p + 3.0 * q), p, q);
        assert!((x / y - 2.0 / 3.0).abs() < 1e-15);
        // a − x·c ∝ b: a = b + c, c = 2c' ⇒ x = ½.
        let r = ratio_towards(DVec4::X + DVec4::Y, 2.0 * DVec4::Y, DVec4::X).unwrap();
        assert!((r - 0.5).abs() < 1e-15);
        assert!(ratio_towards(DVec4::X, DVec4::X, DVec4::X).is_none());
        assert!(meet_lines(DVec4::W, DVec4::X, DVec4::W, DVec4::Y).is_ok());
        assert!(meet_lines(DVec4::W, DVec4::X, DVec4::W, DVec4::X).is_err());
    }
}
