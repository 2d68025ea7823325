//! Geometric Hermite interpolation of developables of second order
//! ([Pottmann & Farin 1995], §6; [notes](crate::math) §6): one class-3
//! dual cubic per interval, with second-order contact at both ends, and
//! the (4, 1) patches joined into one rational B-spline surface.
//!
//! [Pottmann & Farin 1995]: https://doi.org/10.1016/0167-8396(94)00031-M

use glam::{DVec3, DVec4};

use crate::design::join::{checked_parameters, first_fold, join_patches};
use crate::developable::common_factor;
use crate::error::G2HermiteDefect;
use crate::projective::{DEPENDENCE_TOLERANCE, rescaled, wedge_vectors};
use crate::{Counted, DualBezier, Error, Plane, RationalCurve, RationalSurface, ToTensorProduct};

/// The second-order jet (U, U′, U″) at t = 0 of a dual Bézier curve of
/// degree m ≥ 2 (its osculating cone), with its point of regression.
struct Jet {
    /// The start plane as given (its scale and sign are the cubic's end vector).
    plane: DVec4,
    /// U, U′, U″ divided by a common factor (K does not depend on it).
    planes: [DVec4; 3],
    regression: DVec4,
}

fn jet(curve: &DualBezier, end: usize) -> Result<Jet, Error> {
    let m = curve.degree();
    if m < 2 {
        return Err(Error::G2Hermite(G2HermiteDefect::NotSecondOrder {
            end,
            degree: m,
        }));
    }
    let b = curve.control_vectors();
    // A common factor keeps products of the jet's vectors in range (K and
    // the point of regression do not depend on it).
    let (m, s) = (m as f64, common_factor(&b[..3]));
    let u = b[0] / s;
    let d1 = m * (b[1] - b[0]) / s;
    let d2 = m * (m - 1.0) * (b[2] - 2.0 * b[1] + b[0]) / s;
    let r = wedge_vectors(rescaled(u), rescaled(d1), rescaled(d2));
    let dependence = r.length();
    if !(dependence > DEPENDENCE_TOLERANCE) {
        return Err(Error::G2Hermite(G2HermiteDefect::NoRegressionPoint {
            end,
            dependence,
        }));
    }
    Ok(Jet {
        plane: b[0],
        planes: [u, d1, d2],
        regression: r / dependence,
    })
}

/// The scale-free incidence |(b·x)a − (a·x)b| (a, b orthonormal, x unit)
/// at or below which a point counts as lying on the line (1e-12): near a
/// cusp of the line of regression the other end's point lies legitimately
/// within O(h³) of the generator, so spans shorter than about 1e-4 of a
/// turn next to a cusp are refused rather than built from rounding.
const PENCIL_TOLERANCE: f64 = DEPENDENCE_TOLERANCE;

/// The plane of the pencil spanned by `a` and `b` (a line) through the
/// point `x`, normalized; `None` when x lies on the line.
fn pencil_plane_through(a: DVec4, b: DVec4, x: DVec4) -> Option<DVec4> {
    let (a, b) = orthonormal_pencil(a, b);
    let p = b.dot(x) * a - a.dot(x) * b;
    let incidence = p.length();
    (incidence > PENCIL_TOLERANCE).then(|| p / incidence)
}

/// The class-3 dual cubic with second-order contact with the osculating
/// cones Γ₀ (at its start) and Γ₁ (at its end) ([Pottmann & Farin 1995],
/// §6; [notes](crate::math) §6). Each Γ is a dual Bézier curve of degree ≥ 2
/// whose start carries the data: the tangent plane τ = Γ(0), the generator
/// τ ∧ Γ′(0), the point of regression R = Γ ∧ Γ′ ∧ Γ″ (0) and the shape
/// invariant below; a quadratic cone (degree 2) is the natural carrier.
///
/// Dual to a space curve, second-order contact fixes the plane, the
/// generator (tangent line of the dual curve), the point of regression
/// (its osculating plane) and one number: in the basis (B₀, B₁, B₂) of the
/// planes through R, with U = a·B₀, U′ ≡ b·B₁ and U″ ≡ c·B₂ (mod earlier
/// basis vectors), the invariant of reparameterization and scaling
///
/// ```text
/// K = a·c / b²        (a cubic's own value at t = 0: 2/3)
/// ```
///
/// (invariant under U ↦ ρ(t)·U and under reparameterization).
///
/// So B₀ = τ₀, B₃ = τ₁ (the cones' vectors as given: their relative sign
/// picks the arc), B₁ = λ₁·(g₀ ∨ R₁) (through the start generator and the
/// end's point of regression: it must lie in both osculating bundles),
/// B₂ = λ₂·(g₁ ∨ R₀), and the two shape conditions
///
/// ```text
/// K₀·λ₁²/(λ₂‖τ₀‖) = 2/3,   K₁·λ₂²/(λ₁‖τ₁‖) = 2/3
/// ⇒  λ₁ = ∛(A²B),  λ₂ = ∛(B²A),   A = 2‖τ₀‖/(3K₀),  B = 2‖τ₁‖/(3K₁)
/// ```
///
/// (K₀ from Γ₀ in the basis of unit vectors (τ̂₀, g₀ ∨ R₁, g₁ ∨ R₀), K₁
/// likewise from Γ₁),
/// a unique real solution. This is the counting of a rational cubic in
/// P³: 14 degrees of freedom, 7 conditions of second-order contact at each
/// end. The coordinates b and c come from a QR factorization of the basis
/// (τ, B₁, B₂), which becomes nearly dependent (volume ∝ h³) on a short
/// span: the normal equations squared that condition and lost up to 6e-3
/// relative on spans 0.01 long; measured on the circle–ellipse connection,
/// the error of a span of 1/400 of the curve went from 1e-8 to 1e-14.
///
/// **Conical data.** When R₀ = R₁ (sine of the angle between their unit
/// vectors ≤ 1e-9) the generators meet at R and B₁ = g₀ ∨ R₁ is undefined:
/// then B₁, B₂ are taken from the dual conic (τ₀, w·M, τ₁) elevated to
/// degree 3 (M the common plane of both generators, w matching the shape
/// invariants), and λ₁, λ₂ are re-matched as above — data from one quadratic
/// cone or cylinder give that cone exactly.
///
/// Errors ([`Error::G2Hermite`]): a cone of degree < 2, a cone whose
/// start jet spans no point of regression (τ, τ′, τ″ through one line:
/// scale-free dependence ≤ [`DEPENDENCE_TOLERANCE`]), an end's point of
/// regression on the other end's generator for non-conical data
/// (scale-free incidence ≤ [`DEPENDENCE_TOLERANCE`]; near a cusp of the
/// line of regression the offset is legitimately O(h³)), dependent
/// planes at an end (the product of the QR heights ≤ 1e-24), a vanishing or non-finite
/// shape invariant, and invariants of opposite signs for conical data.
///
/// ```
/// use developable::prelude::*;
/// use developable::hermite_g2_cubic;
/// use glam::DVec4;
/// // A dual cubic reproduces itself from its own osculating cones at both ends.
/// let u = DualBezier::new(vec![DVec4::new(1.0, 0.0, 0.2, -1.0), DVec4::new(0.3, 1.0, 0.0, -1.0),
///     DVec4::new(-1.0, 0.1, 0.4, -1.0), DVec4::new(0.2, -0.5, 1.0, -1.0)]).unwrap();
/// let (start, end) = (u.segment(0.0, 0.1).unwrap(), u.reversed().segment(0.0, 0.1).unwrap());
/// let c = hermite_g2_cubic(&start, &end).unwrap();
/// for t in [0.2, 0.5, 0.9] {
///     assert!(c.eval(t).unwrap().coincides(u.eval(t).unwrap()));
/// }
/// ```
///
/// [Pottmann & Farin 1995]: https://doi.org/10.1016/0167-8396(94)00031-M
pub fn hermite_g2_cubic(start: &DualBezier, end: &DualBezier) -> Result<DualBezier, Error> {
    let (j0, j1) = (jet(start, 0)?, jet(end, 1)?);
    if let Some(m) = conical(&j0, &j1) {
        return conical_cubic(&j0, &j1, m);
    }
    let on = |end| {
        move |p: Option<DVec4>| {
            p.ok_or(Error::G2Hermite(G2HermiteDefect::RegressionOnGenerator {
                end,
            }))
        }
    };
    // B₁ ∈ pencil(g₀) through R₁; B₂ ∈ pencil(g₁) through R₀.
    let b1 = on(0)(pencil_plane_through(
        j0.planes[0],
        j0.planes[1],
        j1.regression,
    ))?;
    let b2 = on(1)(pencil_plane_through(
        j1.planes[0],
        j1.planes[1],
        j0.regression,
    ))?;
    solve_weights(&j0, &j1, b1, b2)
}

/// The sine of the angle between the unit vectors of the two points of
/// regression below which they count as one point: the data are those of a
/// cone (or a cylinder), whose generators all meet at R.
pub(crate) const CONE_TOLERANCE: f64 = 1e-9;

/// For conical data (R₀ = R₁ within [`CONE_TOLERANCE`]): the
/// plane M = g₀ ∨ g₁ through both generators, normalized.
fn conical(j0: &Jet, j1: &Jet) -> Option<DVec4> {
    let (r0, r1) = (j0.regression, j1.regression);
    if (r0 - r0.dot(r1) * r1).length() > CONE_TOLERANCE {
        return None;
    }
    common_plane(j0, j1)
}

/// The plane M of pencil(g₀) closest to pencil(g₁) (their common plane
/// when the generators meet).
fn common_plane(j0: &Jet, j1: &Jet) -> Option<DVec4> {
    // M ⊃ g₀ through the point X of g₁ farthest from g₀ (g₁'s other points
    // approach V ∈ g₀): X maximizes (a₀·X)² + (b₀·X)² over the unit points
    // of g₁, the orthogonal complement of its pencil.
    let (a0, b0) = orthonormal_pencil(j0.planes[0], j0.planes[1]);
    let (a1, b1) = orthonormal_pencil(j1.planes[0], j1.planes[1]);
    // Gram–Schmidt of the coordinate vectors against a₁, b₁, taking the
    // longest remainder each time (at least 1/2 long: the remainders' squares
    // sum to the dimension left).
    let mut basis: Vec<DVec4> = Vec::with_capacity(2);
    for _ in 0..2 {
        let best = [DVec4::X, DVec4::Y, DVec4::Z, DVec4::W]
            .map(|e| {
                let mut v = e - e.dot(a1) * a1 - e.dot(b1) * b1;
                for q in &basis {
                    v -= v.dot(*q) * *q;
                }
                v
            })
            .into_iter()
            .max_by(|x, y| x.length().total_cmp(&y.length()))?;
        basis.push(best / best.length());
    }
    let (e1, e2) = (basis[0], basis[1]);
    // G = [[a₀·e₁, a₀·e₂], [b₀·e₁, b₀·e₂]]: the top right singular vector of G.
    let g = [[a0.dot(e1), a0.dot(e2)], [b0.dot(e1), b0.dot(e2)]];
    let p = g[0][0] * g[0][0] + g[1][0] * g[1][0];
    let q = g[0][0] * g[0][1] + g[1][0] * g[1][1];
    let r = g[0][1] * g[0][1] + g[1][1] * g[1][1];
    let l = 0.5 * (p + r) + (0.25 * (p - r) * (p - r) + q * q).sqrt();
    let (x, y) = if (l - p).abs() >= (l - r).abs() {
        (q, l - p)
    } else {
        (l - r, q)
    };
    let len = x.hypot(y);
    if !(len > 0.0) {
        return None;
    }
    let point = (x * e1 + y * e2) / len;
    let m = b0.dot(point) * a0 - a0.dot(point) * b0;
    // The sign that puts M between τ₀ and τ₁ (the arc (τ₀, w·M, τ₁), w > 0,
    // that the cubic follows), as τ₀ + τ₁ is for a short arc.
    let mid = j0.planes[0] / j0.planes[0].length() + j1.planes[0] / j1.planes[0].length();
    let m = if m.dot(mid) < 0.0 { -m } else { m };
    let len = m.length();
    (len > 0.0 && len.is_finite()).then(|| m / len)
}

/// An orthonormal basis of the 2-space spanned by two vectors.
fn orthonormal_pencil(a: DVec4, b: DVec4) -> (DVec4, DVec4) {
    let a = a / a.length();
    let b = b - b.dot(a) * a;
    (a, b / b.length())
}

/// For conical data ([`conical`]): the common plane M and the weight w of
/// the dual conic (τ₀, w·M, τ₁) whose shape invariant (1/2 for a conic in
/// the basis (τ₀, w·M, τ₁)) matches both ends: w² = ‖τ₀‖‖τ₁‖/(2K), K the
/// geometric mean of the ends' invariants in the unit basis (τ̂, M, τ̂′);
/// `None` for data that are not conical. Errors when the invariants have
/// opposite signs.
pub(crate) fn conic_weight(
    start: &DualBezier,
    end: &DualBezier,
) -> Result<Option<(DVec4, f64)>, Error> {
    let (j0, j1) = (jet(start, 0)?, jet(end, 1)?);
    conical(&j0, &j1)
        .map(|m| Ok((m, conic_weight_of(&j0, &j1, m)?)))
        .transpose()
}

/// The weight w of [`conic_weight`] for the plane M.
fn conic_weight_of(j0: &Jet, j1: &Jet, m: DVec4) -> Result<f64, Error> {
    let t0 = j0.planes[0] / j0.planes[0].length();
    let t1 = j1.planes[0] / j1.planes[0].length();
    let k0 = shape(j0, m, t1, 0)?;
    let k1 = shape(j1, m, t0, 1)?;
    let w2 = j0.plane.length() * j1.plane.length() / (2.0 * (k0 * k1).sqrt());
    if !(k0 * k1 > 0.0 && w2 > 0.0 && w2.is_finite()) {
        return Err(Error::G2Hermite(G2HermiteDefect::Shape {
            end: 0,
            value: k0,
        }));
    }
    Ok(w2.sqrt())
}

/// The conical branch of [`hermite_g2_cubic`]: the dual conic
/// (τ₀, w·M, τ₁) elevated to degree 3 fixes B₁, B₂; the weights then match
/// both shape invariants exactly (for data from one quadratic cone: that
/// cone).
fn conical_cubic(j0: &Jet, j1: &Jet, m: DVec4) -> Result<DualBezier, Error> {
    let wm = conic_weight_of(j0, j1, m)? * m;
    let c1 = (j0.plane + 2.0 * wm) / 3.0;
    let c2 = (2.0 * wm + j1.plane) / 3.0;
    solve_weights(j0, j1, c1 / c1.length(), c2 / c2.length())
}

/// The cubic (τ₀, λ₁B₁, λ₂B₂, τ₁) whose shape invariants match the jets.
fn solve_weights(j0: &Jet, j1: &Jet, b1: DVec4, b2: DVec4) -> Result<DualBezier, Error> {
    // K in the basis of unit vectors (τ̂, B₁, B₂); the cubic's basis
    // (τ₀, λ₁B₁, λ₂B₂) has a = 1/‖τ₀‖ relative to it.
    let k0 = shape(j0, b1, b2, 0)?;
    let k1 = shape(j1, b2, b1, 1)?;
    let (a, b) = (
        2.0 * j0.plane.length() / (3.0 * k0),
        2.0 * j1.plane.length() / (3.0 * k1),
    );
    let (l1, l2) = ((a * a * b).cbrt(), (b * b * a).cbrt());
    let control = vec![j0.plane, l1 * b1, l2 * b2, j1.plane];
    if control.iter().any(|v| !v.is_finite()) {
        return Err(Error::G2Hermite(G2HermiteDefect::Shape {
            end: 0,
            value: k0,
        }));
    }
    DualBezier::new(control)
}

/// The shape invariant K = a·c/b² of a jet in the basis (τ, b₁, b₂).
fn shape(j: &Jet, b1: DVec4, b2: DVec4, end: usize) -> Result<f64, Error> {
    let [u, d1, d2] = j.planes;
    let tau = u / u.length();
    let bad = |value| Error::G2Hermite(G2HermiteDefect::Shape { end, value });
    let (r, x1) = coordinates([tau, b1, b2], d1).ok_or(bad(f64::NAN))?;
    let (_, x2) = coordinates([tau, b1, b2], d2).ok_or(bad(f64::NAN))?;
    // The basis's own conditioning: the diagonal of R (the heights of B₁
    // over τ and of B₂ over both), ∝ h and h² for data h apart.
    let volume = r[0] * r[1] * r[2];
    if !(volume > DEPENDENCE_TOLERANCE * DEPENDENCE_TOLERANCE) {
        return Err(Error::G2Hermite(G2HermiteDefect::DependentPlanes {
            end,
            volume,
        }));
    }
    // a = ‖U‖ (U = ‖U‖·τ̂), b = x1.y, c = x2.z.
    let k = u.length() * x2.z / (x1.y * x1.y);
    if !k.is_finite() || k == 0.0 {
        return Err(bad(k));
    }
    Ok(k)
}

/// Coordinates of `v` in the basis (e₀, e₁, e₂) of a 3-space of ℝ⁴ (least
/// squares; unit basis vectors) by a QR factorization (Gram–Schmidt, each
/// step repeated once), with the diagonal of R: the normal equations would
/// square the condition number of the basis, which grows like h⁻³ for data
/// h apart.
fn coordinates(basis: [DVec4; 3], v: DVec4) -> Option<([f64; 3], DVec3)> {
    let mut q = [DVec4::ZERO; 3];
    let mut r = [[0.0; 3]; 3];
    for j in 0..3 {
        let mut w = basis[j];
        for _ in 0..2 {
            for i in 0..j {
                let c = q[i].dot(w);
                r[i][j] += c;
                w -= c * q[i];
            }
        }
        r[j][j] = w.length();
        q[j] = w / r[j][j];
    }
    let y = [q[0].dot(v), q[1].dot(v), q[2].dot(v)];
    let x2 = y[2] / r[2][2];
    let x1 = (y[1] - r[1][2] * x2) / r[1][1];
    let x0 = (y[0] - r[0][1] * x1 - r[0][2] * x2) / r[0][0];
    let x = DVec3::new(x0, x1, x2);
    x.is_finite().then_some(([r[0][0], r[1][1], r[2][2]], x))
}

/// The G² developable of degree (4, 1) through the second-order geometric
/// Hermite data Γₖ, k = 0, …, N − 1 (osculating cones, see
/// [`hermite_g2_cubic`]), between the reference planes α (row u = 0) and
/// β (row u = 1) ([Pottmann & Farin 1995], §6): the class-3 dual cubic of
/// every interval, converted
/// ([`ToTensorProduct::to_tensor_product`]) and joined into ONE rational
/// B-spline surface.
///
/// ```text
/// t-knots:  t₀ ×5,  t₁ ×4,  …,  t_{N−2} ×4,  t_{N−1} ×5      (u: 0 0 1 1)
/// ```
///
/// Parameters tₖ as in [`hermite_g1`](crate::hermite_g1) (given, or
/// k/(N − 1)). **Continuity**: neighbouring dual cubics share the plane,
/// generator, point of regression and shape invariant at tₖ, so the
/// surface is G² there (second-order contact of the dual curves: the same
/// osculating cone). Each converted patch has its own parameterization,
/// so the joined net is only C⁰ in t (knots of multiplicity 4 = degree);
/// its columns are matched by a common factor and a Möbius factor of the
/// β row per patch, as in [`hermite_g1`](crate::hermite_g1).
///
/// **Errors**: [`Error::TooFew`] for N < 2; the parameter errors of
/// [`hermite_g1`](crate::hermite_g1); [`Error::HermiteInterval`] with the
/// interval's index and the error of [`hermite_g2_cubic`] or of the
/// conversion as its cause (no solution; a fold at the joint where interval
/// k starts — the cubics on both sides leave the shared generator on the
/// same side, [`G2HermiteDefect::Fold`]; the patch through infinity
/// ([`Error::PatchAtInfinity`]), a cuspidal edge between α and β
/// ([`Error::CuspidalEdge`]), a reference plane through a generator).
///
/// ```
/// use developable::prelude::*;
/// use developable::hermite_g2;
/// use glam::DVec4;
/// // Osculating cones of a dual cubic at three parameters rebuild it exactly.
/// let u = DualBezier::new(vec![DVec4::new(1.0, 0.0, 0.2, -1.0), DVec4::new(0.3, 1.0, 0.0, -1.0),
///     DVec4::new(-1.0, 0.1, 0.4, -1.0), DVec4::new(0.2, -0.5, 1.0, -1.0)]).unwrap();
/// let cones: Vec<DualBezier> = [0.0, 0.4, 1.0].iter().map(|&t| {
///     let [v, d1, d2] = [0, 1, 2].map(|k| u.derivative(t, k).unwrap());
///     DualBezier::new(vec![v, v + d1 / 2.0, v + d1 + d2 / 2.0]).unwrap()
/// }).collect();
/// let beta = Plane::from_equation(0.0, 0.0, 1.0, -0.5).unwrap();
/// let s = hermite_g2(Plane::XY, beta, &cones, Some(&[0.0, 0.4, 1.0])).unwrap();
/// let exact = u.to_tensor_product(Plane::XY, beta).unwrap();
/// assert_eq!(s.degrees(), (4, 1));
/// assert!(s.developability_defect().unwrap() < 1e-12);
/// for t in [0.1, 0.4, 0.7] {
///     // Same generators, reparameterized along u only.
///     assert!((s.point(t, 0.0).unwrap() - exact.point(t, 0.0).unwrap()).length() < 1e-12);
/// }
/// ```
///
/// [Pottmann & Farin 1995]: https://doi.org/10.1016/0167-8396(94)00031-M
pub fn hermite_g2(
    alpha: Plane,
    beta: Plane,
    cones: &[DualBezier],
    params: Option<&[f64]>,
) -> Result<RationalSurface, Error> {
    let n = cones.len();
    if n < 2 {
        return Err(Error::TooFew {
            what: Counted::HermiteData,
            min: 2,
            found: n,
        });
    }
    let ts = checked_parameters(params, n)?;
    let patches = cones
        .windows(2)
        .enumerate()
        .map(|(k, pair)| {
            hermite_g2_cubic(&pair[0], &pair[1])
                .and_then(|c| c.to_tensor_product(alpha, beta))
                .map_err(|e| Error::HermiteInterval {
                    index: k,
                    cause: Box::new(e),
                })
        })
        .collect::<Result<Vec<_>, Error>>()?;
    if let Some((index, cosine)) = first_fold(&patches)? {
        return Err(Error::HermiteInterval {
            index,
            cause: Box::new(Error::G2Hermite(G2HermiteDefect::Fold { cosine })),
        });
    }
    join_patches(&patches, &ts)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cubic() -> DualBezier {
        DualBezier::new(vec![
            DVec4::new(1.0, 0.0, 0.2, -1.0),
            DVec4::new(0.3, 1.0, 0.0, -1.0),
            DVec4::new(-1.0, 0.1, 0.4, -1.0),
            DVec4::new(0.2, -0.5, 1.0, -1.0),
        ])
        .unwrap()
    }

    fn cone(u: &DualBezier, t: f64) -> DualBezier {
        let [v, d1, d2] = [0, 1, 2].map(|k| u.derivative(t, k).unwrap());
        DualBezier::new(vec![v, v + d1 / 2.0, v + d1 + d2 / 2.0]).unwrap()
    }

    #[test]
    fn a_cubic_is_its_own_interpolant() {
        let u = cubic();
        let c = hermite_g2_cubic(&cone(&u, 0.0), &cone(&u, 1.0)).unwrap();
        for (a, b) in c.control_vectors().iter().zip(u.control_vectors()) {
            assert!((*a - *b).length() < 1e-13 * b.length(), "{a} {b}");
        }
    }

    fn cone_jet(phi: f64) -> DualBezier {
        let (c, s) = (phi.cos(), phi.sin());
        let (v, d1, d2) = (
            DVec4::new(c, s, -1.0, 0.0),
            DVec4::new(-s, c, 0.0, 0.0),
            DVec4::new(-c, -s, 0.0, 0.0),
        );
        DualBezier::new(vec![v, v + d1 / 2.0, v + d1 + d2 / 2.0]).unwrap()
    }

    #[test]
    fn conical_data_give_the_cone() {
        for (a, b) in [(0.0, 1.0), (-0.3, 1.4), (2.0, 3.5)] {
            let c = hermite_g2_cubic(&cone_jet(a), &cone_jet(b)).unwrap();
            for k in 0..=10 {
                let v = c.eval_homogeneous(k as f64 / 10.0).unwrap();
                let v = v / v.length();
                assert!((v.x.hypot(v.y) - v.z.abs()).abs() < 1e-14, "{v}");
                assert!(v.w.abs() < 1e-15);
            }
        }
    }

    #[test]
    fn a_short_segment_is_reproduced() {
        // Data 0.01 apart: the basis (τ̂, B₁, B₂) is ill-conditioned
        // (≈ h⁻³), which the normal equations squared.
        let u = cubic();
        let s = u.segment(0.3, 0.31).unwrap();
        let c = hermite_g2_cubic(&cone(&u, 0.3), &cone(&u, 0.31)).unwrap();
        let scale = s
            .control_vectors()
            .iter()
            .map(|v| v.length())
            .fold(0.0, f64::max);
        for (a, b) in c.control_vectors().iter().zip(s.control_vectors()) {
            assert!((*a - *b).length() < 1e-9 * scale, "{a} {b}");
        }
    }

    #[test]
    fn data_that_turn_back_are_a_fold() {
        // Data at t = 0, 0.5, 0.25 of one dual cubic: the second interval
        // runs back over the first, so the joint at 0.5 folds.
        let u = cubic();
        let cones = [cone(&u, 0.0), cone(&u, 0.5), cone(&u, 0.25)];
        let beta = crate::Plane::from_equation(0.0, 0.0, 1.0, -0.5).unwrap();
        let e = hermite_g2(crate::Plane::XY, beta, &cones, None).unwrap_err();
        assert!(
            matches!(&e, Error::HermiteInterval { index: 1, cause }
                if matches!(**cause, Error::G2Hermite(G2HermiteDefect::Fold { cosine }) if cosine < -0.99)),
            "{e}"
        );
        // In order, the same data join.
        let cones = [cone(&u, 0.0), cone(&u, 0.25), cone(&u, 0.5)];
        assert!(hermite_g2(crate::Plane::XY, beta, &cones, None).is_ok());
    }
}
