//! Lower degree for special reference planes ([Pottmann & Farin 1995], §5,
//! the remark on class 3 after eq. 13; [notes](crate::math) §4).
//!
//! The row of a reference plane γ is the section C(t) = U(t) ∧ U′(t) ∧ γ
//! (up to the factor 1/m), of degree 2m − 2. Where γ contains the
//! generator g(t₀) = U(t₀) ∩ U′(t₀), the whole vector C(t₀) vanishes (a
//! base point): C(t) = (t − t₀)·C̃(t). Where γ is the tangent plane U(t₀)
//! itself, C′(t₀) = U ∧ U″ ∧ U = 0 too, so the factor is (t − t₀)². In both
//! cases the first non-zero derivative at t₀ is a multiple of
//! R(t₀) = U ∧ U′ ∧ U″, so the reduced row passes through the point of
//! regression on g(t₀): the residual section curve meets the line of
//! regression there. Geometrically the section of the developable with γ
//! splits into the generator (once, or twice for a tangent plane) and a
//! curve of degree 2m − 3 (resp. 2m − 4).
//!
//! A tensor-product patch needs both rows of one degree, so the patch has
//! degree 2m − 2 − min(kα, kβ), k the number of linear factors removed
//! from a row (with multiplicity); the row that lost more is degree
//! elevated. This is what the paper states for class m = 3: two planes
//! each containing a generator without being tangent give cubic boundary
//! curves and a (3, 1) patch; two tangent planes give conics (the conics
//! on a developable of class 3 lie in its tangent planes) and a (2, 1)
//! patch.
//!
//! [Pottmann & Farin 1995]: https://doi.org/10.1016/0167-8396(94)00031-M

use glam::DVec4;

use crate::curve::{bernstein_roots, bezier_value, binomial};
use crate::developable::{Piece, common_factor, cuspidal_in, section_vectors};
use crate::{
    Conversion, DEPENDENCE_TOLERANCE, DualBezier, Element, Error, MAX_DEGREE, Plane, RationalCurve,
    RationalSurface, ReferencePlane,
};

/// Relative size below which a row's value at a candidate root counts as
/// zero: ‖C(t*)‖ ≤ 1e-11·‖C‖max, with ‖C‖max the largest Bézier
/// vector of the row (before any division). A true base point leaves the
/// rounding of the wedges, ≈ 1e-16·‖C‖max·p; a reference plane that
/// misses every generator by more than this relative amount keeps its
/// full degree. The factor dropped with the remainder is of this size, so
/// the reduced patch is exact to the same relative level.
pub const BASE_POINT_REMOVAL_TOLERANCE: f64 = 1e-11;

/// Two roots closer than this (as unit vectors (x₀, x₁) of the projective
/// parameter line, x₀ = 1 − t, x₁ = t) are reported as one root with the
/// multiplicities added: a double root splits into two roots ≈ √ε apart
/// under rounding.
const CLUSTER: f64 = 1e-6;

/// The parameter of a removed base point on the projective parameter line.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum BaseParameter {
    /// A finite parameter t (inside the domain [0, 1] or outside it).
    Finite(f64),
    /// t = ∞: the row's Bernstein polynomial is the degree elevation of one
    /// of lower degree (its power form has degree below p).
    Infinity,
}

/// One base point divided out of a row by
/// [`to_tensor_product_reduced`]: the reference plane contains the
/// generator at that parameter (a tangent plane: multiplicity 2).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BasePointRemoval {
    /// Which reference plane's row.
    pub plane: ReferencePlane,
    /// Where: a parameter inside [0, 1] is a base point of the patch that
    /// [`ToTensorProduct::to_tensor_product`](crate::ToTensorProduct::to_tensor_product)
    /// refuses; one outside only lowers the degree.
    pub t: BaseParameter,
    /// How many linear factors (t − t₀) were divided out.
    pub multiplicity: usize,
}

/// The result of [`to_tensor_product_reduced`]: the patch and the base
/// points removed from its rows.
#[derive(Clone, Debug, PartialEq)]
pub struct ReducedPatch {
    /// The rational Bézier patch of degree (2m − 2 − min(kα, kβ), 1).
    pub surface: RationalSurface,
    /// The base points divided out, row α first, in the order found.
    pub removed: Vec<BasePointRemoval>,
}

impl ReducedPatch {
    /// The number k of linear factors removed from the row of a plane.
    ///
    /// ```
    /// use developable::prelude::*;
    /// use developable::ReferencePlane;
    /// use glam::DVec4;
    /// let u = DualBezier::new(vec![DVec4::new(1.0, 0.0, 0.2, -1.0), DVec4::new(0.3, 1.0, 0.0, -1.0),
    ///     DVec4::new(-1.0, 0.1, 0.4, -1.0)]).unwrap();
    /// let beta = Plane::from_equation(0.0, 0.0, 1.0, -0.5).unwrap();
    /// let r = to_tensor_product_reduced(&u, Plane::XY, beta).unwrap();
    /// assert_eq!(r.removed_from(ReferencePlane::Alpha), 0); // a generic plane
    /// ```
    #[must_use]
    pub fn removed_from(&self, plane: ReferencePlane) -> usize {
        self.removed
            .iter()
            .filter(|r| r.plane == plane)
            .map(|r| r.multiplicity)
            .sum()
    }
}

/// [`to_tensor_product_reduced_with`] with the default [`Conversion`]
/// (ratio 1, a cuspidal edge refused).
///
/// ```text
/// C_γ(t) = U(t) ∧ U′(t) ∧ γ = Π (t − tᵢ)^{kᵢ} · C̃_γ(t),   S(t, u) = (1 − u)·C̃_α(t) + u·λ·C̃_β(t)
/// ```
///
/// ```
/// use developable::prelude::*;
/// use developable::ReferencePlane;
/// use glam::DVec4;
/// // The osculating planes of the twisted cubic c(t) = (t, t², t³): class 3.
/// let u = DualBezier::new(vec![DVec4::new(0.0, 0.0, -1.0, 0.0), DVec4::new(0.0, 1.0, -1.0, 0.0),
///     DVec4::new(-1.0, 2.0, -1.0, 0.0), DVec4::new(-3.0, 3.0, -1.0, 1.0)]).unwrap();
/// // α contains the generator at t = 0 (the x-axis) but is not tangent:
/// // y + z/10 = 0. Both planes cut the generators on the side s < 0 of c(t).
/// let alpha = Plane::from_equation(0.0, 1.0, 0.1, 0.0).unwrap();
/// let beta = Plane::from_equation(1.0, 0.0, 0.0, 1.0).unwrap(); // x = −1
/// assert!(u.to_tensor_product(alpha, beta).is_err()); // a base point at t = 0
/// let r = to_tensor_product_reduced(&u, alpha, beta).unwrap();
/// assert_eq!(r.removed_from(ReferencePlane::Alpha), 1);
/// // β contains the generator at t = ∞ (the line at infinity of the planes
/// // x = const), outside the domain: it loses a factor too, so (3, 1).
/// assert_eq!(r.removed_from(ReferencePlane::Beta), 1);
/// assert_eq!(r.surface.degrees(), (3, 1));
/// // Its points lie on the tangent planes; the α row starts at c(0), the point of regression.
/// let x = Point::from_homogeneous(r.surface.eval_homogeneous(0.4, 0.3).unwrap()).unwrap();
/// assert!(u.eval(0.4).unwrap().contains(x) && u.generator(0.4).unwrap().contains(x));
/// assert!(r.surface.point(0.0, 0.0).unwrap().length() < 1e-15);
/// ```
pub fn to_tensor_product_reduced(
    curve: &DualBezier,
    alpha: Plane,
    beta: Plane,
) -> Result<ReducedPatch, Error> {
    to_tensor_product_reduced_with(curve, alpha, beta, &Conversion::default())
}

/// The developable patch between α and β with every base point of the two
/// rows divided out ([Pottmann & Farin 1995], §5): the rational Bézier
/// patch of degree (2m − 2 − min(kα, kβ), 1), where kγ counts the
/// linear factors (t − t₀) of the section `C_γ(t) = U ∧ U′ ∧ γ` (a generator
/// in γ: one factor; γ a tangent plane U(t₀): two). The row that lost more
/// factors is degree elevated to the common degree. Base points are
/// searched on the whole projective parameter line, so a plane through a
/// generator outside [0, 1] lowers the degree too (the conversion accepts
/// such a plane, but its (2m − 2, 1) net is then degree-elevated).
///
/// ```text
/// C_γ(t) = (t − t₀)·C̃_γ(t),   C̃_γ(t₀) ∝ R(t₀) = U ∧ U′ ∧ U″ (t₀)   (the point of regression)
/// forward  q_k   = (c_k − (k/p)·l₁·q_{k−1}) · p/((p − k)·l₀)        k < f = round(p·|l₀|)
/// backward q_{k−1} = (c_k − ((p − k)/p)·l₀·q_k) · p/(k·l₁)          k > f
/// ```
///
/// (synthetic division of the Bernstein coefficients cₖ by the linear
/// factor with Bernstein coefficients (l₀, l₁) = (−t₀, 1 − t₀), each
/// coefficient from the direction in which the recursion does not grow;
/// for t₀ = 0 it is exact: `q_{k−1} = (p/k)·c_k`.) Where a row lost a base
/// point inside [0, 1], its boundary curve passes through the point of
/// regression there: the patch touches the cuspidal edge at that boundary
/// point.
///
/// The options are those of [`ToTensorProduct::to_tensor_product_with`](crate::ToTensorProduct::to_tensor_product_with)
/// (ratio λ, and whether a patch containing part of the line of regression
/// is converted; a tangent plane U(t₀) with t₀ inside the domain always
/// has the edge inside on one side of t₀, since the line of regression
/// crosses its osculating plane). Only the Bézier form: in a B-spline the
/// factor (t − t₀) belongs to one span, and dividing the other spans by
/// it leaves rational functions (convert the Bézier segment instead).
///
/// Errors (the base points that cannot be removed without losing the
/// patch): α = β ([`Error::CoincidentReferencePlanes`]); both rows with a
/// base point at the same t₀ ([`Error::SharedGenerator`]: α ∩ β is the
/// generator, both reduced rows pass through R(t₀), so the generator
/// segment has length zero there; [`Error::Degenerate`] if the generator
/// is undefined); a reduced row whose weight still vanishes in [0, 1]
/// ([`Error::PatchAtInfinity`] — in particular a base point whose point of
/// regression is at infinity, as for every plane through a generator of a
/// cylinder: that patch is unbounded); a row that vanishes at a point in
/// [0, 1] the search could not remove ([`Error::ReferenceContainsGenerator`],
/// e.g. γ containing every generator, or a root of multiplicity above two
/// with an undefined point of regression); a cuspidal edge
/// ([`Error::CuspidalEdge`]); m < 2 or 2m − 2 > [`MAX_DEGREE`]
/// ([`Error::Degree`]); a bad ratio ([`Error::InvalidArgument`]).
///
/// ```
/// use developable::prelude::*;
/// use developable::ReferencePlane;
/// use glam::DVec4;
/// // Twisted cubic again: α, β its osculating planes at t = 0 and t = 1 carry
/// // conics (Fig. 7), and the line of regression lies between them.
/// let u = DualBezier::new(vec![DVec4::new(0.0, 0.0, -1.0, 0.0), DVec4::new(0.0, 1.0, -1.0, 0.0),
///     DVec4::new(-1.0, 2.0, -1.0, 0.0), DVec4::new(-3.0, 3.0, -1.0, 1.0)]).unwrap();
/// let (alpha, beta) = (u.eval(0.0).unwrap(), u.eval(1.0).unwrap());
/// assert!(matches!(to_tensor_product_reduced(&u, alpha, beta), Err(Error::CuspidalEdge { .. })));
/// let folded = Conversion { allow_cuspidal_edge: true, ..Conversion::default() };
/// let r = to_tensor_product_reduced_with(&u, alpha, beta, &folded).unwrap();
/// assert_eq!(r.surface.degrees(), (2, 1));
/// assert_eq!((r.removed_from(ReferencePlane::Alpha), r.removed_from(ReferencePlane::Beta)), (2, 2));
/// // On the generator at t the row points are c(t) + s·c′(t) with s = −t/3 and s = (1 − t)/3.
/// let t: f64 = 0.6;
/// let p = r.surface.point(t, 0.0).unwrap();
/// let s = -t / 3.0;
/// assert!((p - glam::DVec3::new(t + s, t * t + 2.0 * t * s, t.powi(3) + 3.0 * t * t * s)).length() < 1e-14);
/// ```
pub fn to_tensor_product_reduced_with(
    curve: &DualBezier,
    alpha: Plane,
    beta: Plane,
    options: &Conversion,
) -> Result<ReducedPatch, Error> {
    let m = curve.degree();
    if m < 2 || 2 * m - 2 > MAX_DEGREE {
        return Err(Error::Degree {
            min: 2,
            max: (MAX_DEGREE + 2) / 2,
            found: m,
        });
    }
    let ratio = options.ratio;
    if !(ratio > 0.0 && ratio.is_finite()) {
        return Err(Error::InvalidArgument {
            what: crate::Argument::RowRatio,
            value: ratio,
        });
    }
    if alpha.coincides_within(beta, DEPENDENCE_TOLERANCE) {
        return Err(Error::CoincidentReferencePlanes);
    }
    let common = common_factor(curve.control_vectors());
    let scaled: Vec<DVec4> = curve
        .control_vectors()
        .iter()
        .map(|v| *v / common)
        .collect();
    let mut removed = Vec::new();
    let mut rows = Vec::with_capacity(2);
    for (gamma, which) in [(alpha, ReferencePlane::Alpha), (beta, ReferencePlane::Beta)] {
        let row = section_vectors(&scaled, gamma.homogeneous());
        let (row, roots) = remove_base_points(row).ok_or(Error::ReferenceContainsGenerator {
            t: 0.0,
            plane: which,
        })?;
        removed.extend(roots.into_iter().map(|(t, multiplicity)| BasePointRemoval {
            plane: which,
            t,
            multiplicity,
        }));
        rows.push(row);
    }
    let inside = |r: &BasePointRemoval| match r.t {
        BaseParameter::Finite(t) => (0.0..=1.0).contains(&t).then_some(t),
        BaseParameter::Infinity => None,
    };
    for ra in removed.iter().filter(|r| r.plane == ReferencePlane::Alpha) {
        for rb in removed.iter().filter(|r| r.plane == ReferencePlane::Beta) {
            if let (Some(ta), Some(tb)) = (inside(ra), inside(rb))
                && (ta - tb).abs() <= CLUSTER
            {
                curve.tangent(ta)?;
                return Err(Error::SharedGenerator { t: ta });
            }
        }
    }
    let mut b = rows.pop().unwrap_or_default();
    let mut a = rows.pop().unwrap_or_default();
    let degree = (a.len().max(b.len())).saturating_sub(1);
    a = elevate_vectors(&a, degree);
    b = elevate_vectors(&b, degree);
    for (row, plane) in [(&a, ReferencePlane::Alpha), (&b, ReferencePlane::Beta)] {
        check_weight(row, plane)?;
    }
    let (wa, wb) = (a[0].w.signum(), b[0].w.signum());
    let (fa, fb) = (wa, if wa == wb { ratio * wa } else { -ratio * wa });
    if !options.allow_cuspidal_edge {
        let piece = |v: &[DVec4]| Piece {
            a: 0.0,
            b: 1.0,
            vectors: v.to_vec(),
        };
        if let Some(&(start, end)) =
            cuspidal_in(curve, alpha, beta, &[piece(&a)], &[piece(&b)]).first()
        {
            return Err(Error::CuspidalEdge { start, end });
        }
    }
    let net = a
        .iter()
        .zip(&b)
        .map(|(x, y)| vec![*x * fa, *y * fb])
        .collect();
    Ok(ReducedPatch {
        surface: RationalSurface::from_bezier_net(net)?,
        removed,
    })
}

/// Errors where the weight of a (reduced) row vanishes in [0, 1]: a base
/// point left there (the row itself zero within
/// [`BASE_POINT_REMOVAL_TOLERANCE`] relative, the level at which
/// [`remove_base_points`] would have divided it out), or otherwise the
/// section passing through infinity. (A plane through g(t₀) at a small
/// pencil angle ψ from U(t₀) has C ≈ (t − t₀)(ψ + κ(t − t₀))·R(t₀): the
/// reduced row is small, ≈ ψ²/κ² relative, but not zero near t₀ − ψ/κ, and
/// its weight changes sign there. A looser threshold, 1e-9, called these
/// sections base points.)
fn check_weight(row: &[DVec4], plane: ReferencePlane) -> Result<(), Error> {
    let scale = max_length(row);
    let w: Vec<f64> = row.iter().map(|v| v.w).collect();
    let mut roots = Vec::new();
    if !bernstein_roots(&w, 0.0, 1.0, scale, &mut roots) {
        roots.push(0.0);
    }
    roots.sort_by(f64::total_cmp);
    if let Some(&t) = roots.first() {
        let value = bezier_value(row, t).length();
        return Err(if value <= BASE_POINT_REMOVAL_TOLERANCE * scale {
            Error::ReferenceContainsGenerator { t, plane }
        } else {
            Error::PatchAtInfinity { t, plane }
        });
    }
    Ok(())
}

fn max_length(v: &[DVec4]) -> f64 {
    v.iter().map(|x| x.length()).fold(0.0_f64, f64::max)
}

/// A root of a row on the projective parameter line, in one of two charts
/// over [0, 1]: `Inside(t)` at (x₀, x₁) = (1 − t, t), `Outside(σ)` at
/// (1 − σ, −σ) (t = −σ/(1 − 2σ): σ ∈ (0, ½) gives t < 0, σ ∈ (½, 1) t > 1).
/// In the second chart the row's Bernstein coefficients are (−1)ᵏ·cₖ.
#[derive(Clone, Copy, Debug)]
enum Root {
    Inside(f64),
    Outside(f64),
}

impl Root {
    /// The unit vector (x₀, x₁) with x₀ ≥ 0.
    fn unit(self) -> [f64; 2] {
        let (x0, x1) = match self {
            Root::Inside(t) => (1.0 - t, t),
            Root::Outside(s) => (1.0 - s, -s),
        };
        let n = x0.hypot(x1);
        let sign = if x0 < 0.0 { -1.0 } else { 1.0 };
        [sign * x0 / n, sign * x1 / n]
    }

    /// The Bernstein coefficients (l₀, l₁) of the linear factor vanishing here.
    fn factor(self) -> (f64, f64) {
        match self {
            Root::Inside(t) => (-t, 1.0 - t),
            Root::Outside(s) => (s, 1.0 - s),
        }
    }

    fn parameter(self) -> BaseParameter {
        match self {
            Root::Inside(t) => BaseParameter::Finite(t),
            Root::Outside(s) if 1.0 - 2.0 * s == 0.0 => BaseParameter::Infinity,
            Root::Outside(s) => BaseParameter::Finite(-s / (1.0 - 2.0 * s)),
        }
    }

    fn distance(self, other: Root) -> f64 {
        let (a, b) = (self.unit(), other.unit());
        (a[0] - b[0]).hypot(a[1] - b[1])
    }
}

/// The row's coefficients in a chart (see [`Root`]).
fn chart(c: &[DVec4], outside: bool) -> Vec<DVec4> {
    c.iter()
        .enumerate()
        .map(|(k, v)| if outside && k % 2 == 1 { -*v } else { *v })
        .collect()
}

/// A removed root and its multiplicity.
type RootCount = (BaseParameter, usize);

/// Divides every base point out of a row: the reduced row and the roots
/// with their multiplicities; `None` if the row vanishes identically.
fn remove_base_points(mut c: Vec<DVec4>) -> Option<(Vec<DVec4>, Vec<RootCount>)> {
    let mut bound = max_length(&c);
    if bound == 0.0 {
        return None;
    }
    let mut found: Vec<(Root, usize)> = Vec::new();
    while c.len() > 1 {
        let Some(root) = best_root(&c, bound) else {
            break;
        };
        c = divide_linear(&c, root.factor());
        let size = max_length(&c);
        if !(size > 0.0 && size.is_finite()) {
            return None;
        }
        bound = bound.max(size);
        match found.iter_mut().find(|(r, _)| r.distance(root) <= CLUSTER) {
            Some((_, k)) => *k += 1,
            None => found.push((root, 1)),
        }
    }
    let roots = found.into_iter().map(|(r, k)| (r.parameter(), k)).collect();
    Some((c, roots))
}

/// The candidate root where the row is smallest, if it is zero within
/// [`BASE_POINT_REMOVAL_TOLERANCE`]: candidates are the roots of each
/// component and of its derivative (a double root is a simple root of the
/// derivative) in both charts.
fn best_root(c: &[DVec4], bound: f64) -> Option<Root> {
    let p = c.len() - 1;
    let mut best: Option<(f64, Root)> = None;
    for outside in [false, true] {
        let v = chart(c, outside);
        let mut candidates = Vec::new();
        for axis in 0..4 {
            let f: Vec<f64> = v.iter().map(|x| x[axis]).collect();
            bernstein_roots(&f, 0.0, 1.0, bound, &mut candidates);
            if p >= 1 {
                let d: Vec<f64> = f.windows(2).map(|w| p as f64 * (w[1] - w[0])).collect();
                bernstein_roots(&d, 0.0, 1.0, 2.0 * p as f64 * bound, &mut candidates);
            }
        }
        for s in candidates.into_iter().filter(|s| s.is_finite()) {
            let value = bezier_value(&v, s).length();
            if value <= BASE_POINT_REMOVAL_TOLERANCE * bound && best.is_none_or(|(b, _)| value < b)
            {
                let root = if outside {
                    Root::Outside(s)
                } else {
                    Root::Inside(s)
                };
                best = Some((value, root));
            }
        }
    }
    best.map(|(_, r)| r)
}

/// Synthetic division of a Bernstein polynomial of degree p by the linear
/// factor with Bernstein coefficients (l₀, l₁), |l₀| + |l₁| = 1: the q of
/// degree p − 1 with c = (l₀(1 − s) + l₁s)·q, the remainder dropped. From
/// the product rule `c_k = (k/p)·l₁·q_{k−1} + ((p − k)/p)·l₀·q_k`, `q_k` is
/// taken forward for k < f and backward for k > f, f = round(p·|l₀|);
/// equation k = f is the unused remainder. Both floor and ceiling of
/// p·|l₀| keep every growth factor, k|l₁|/((p − k)|l₀|) forward and
/// (p − k)|l₀|/(k|l₁|) backward, below 1; the rounding also bounds the
/// factors p/((p − k)|l₀|) and p/(k|l₁|) on the cₖ by 2p². (The ceiling
/// took q₀ = c₀/l₀ forward for every t₀ > 0: a root at t₀ = 1e-5 amplified
/// the rounding of c₀ by 1e5, and a tangent plane there lost only one of
/// its two factors.)
fn divide_linear(c: &[DVec4], (l0, l1): (f64, f64)) -> Vec<DVec4> {
    let p = c.len() - 1;
    let pf = p as f64;
    let forward = ((pf * l0.abs() / (l0.abs() + l1.abs())).round() as usize).min(p);
    let mut q = vec![DVec4::ZERO; p];
    for k in 0..forward {
        let prev = if k == 0 { DVec4::ZERO } else { q[k - 1] };
        q[k] = (c[k] - (k as f64 / pf) * l1 * prev) * (pf / ((p - k) as f64 * l0));
    }
    for k in ((forward + 1)..=p).rev() {
        let next = if k == p { DVec4::ZERO } else { q[k] };
        q[k - 1] = (c[k] - ((p - k) as f64 / pf) * l0 * next) * (pf / (k as f64 * l1));
    }
    q
}

/// Degree elevation of Bernstein coefficients to degree `n` ≥ their degree
/// (repeated one-step elevation, `c'_k = (k/(p+1))·c_{k−1} + (1 − k/(p+1))·c_k`).
pub(super) fn elevate_vectors(c: &[DVec4], n: usize) -> Vec<DVec4> {
    let mut v = c.to_vec();
    while v.len() < n + 1 {
        let p1 = v.len() as f64;
        let mut next = Vec::with_capacity(v.len() + 1);
        next.push(v[0]);
        for k in 1..v.len() {
            let a = k as f64 / p1;
            next.push(a * v[k - 1] + (1.0 - a) * v[k]);
        }
        next.push(v[v.len() - 1]);
        v = next;
    }
    v
}

/// The Bernstein coefficients of the product of a scalar and a vector
/// Bernstein polynomial: (f·g)_k = Σ_{i+j=k} C(q,i)·C(p,j)/C(p+q,k)·fᵢ·gⱼ.
pub(super) fn product(f: &[f64], g: &[DVec4]) -> Vec<DVec4> {
    let (q, p) = (f.len() - 1, g.len() - 1);
    let mut out = vec![DVec4::ZERO; p + q + 1];
    for (i, fi) in f.iter().enumerate() {
        for (j, gj) in g.iter().enumerate() {
            out[i + j] += (binomial(q, i) * binomial(p, j) * fi) * *gj;
        }
    }
    for (k, v) in out.iter_mut().enumerate() {
        *v /= binomial(p + q, k);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ToTensorProduct;

    #[test]
    fn division_by_a_linear_factor_is_exact_for_a_product() {
        let q = [
            DVec4::new(1.0, -2.0, 0.5, 3.0),
            DVec4::new(0.3, 1.0, -1.0, 2.0),
            DVec4::new(-0.7, 0.2, 2.0, 1.0),
            DVec4::new(0.1, 0.4, 0.9, -1.0),
        ];
        for t0 in [0.0, 1e-3, 0.3, 0.77, 1.0] {
            let c = product(&[-t0, 1.0 - t0], &q);
            let back = divide_linear(&c, (-t0, 1.0 - t0));
            for (a, b) in back.iter().zip(&q) {
                assert!((*a - *b).length() < 1e-14, "t0 = {t0}: {a} vs {b}");
            }
        }
        for s in [0.1, 0.5, 0.9] {
            let c = product(&[s, 1.0 - s], &q);
            let back = divide_linear(&c, (s, 1.0 - s));
            for (a, b) in back.iter().zip(&q) {
                assert!((*a - *b).length() < 1e-14, "σ = {s}");
            }
        }
    }

    #[test]
    fn a_generator_outside_the_domain_lowers_the_degree() {
        let u = crate::fixtures::twisted_cubic_planes();
        // Planes through the generators at t = 1.5 and t = −0.5, each with a
        // far point off the surface.
        let through = |t: f64, extra: DVec4| {
            let c = DVec4::new(t, t * t, t * t * t, 1.0);
            let d = DVec4::new(1.0, 2.0 * t, 3.0 * t * t, 0.0);
            Plane::from_homogeneous(crate::projective::wedge_vectors(c, d, extra)).unwrap()
        };
        let alpha = through(1.5, DVec4::new(0.0, 0.0, 5.0, 1.0));
        let beta = through(-0.5, DVec4::new(0.0, 0.0, -5.0, 1.0));
        let plain = u.to_tensor_product_with(
            alpha,
            beta,
            &Conversion {
                allow_cuspidal_edge: true,
                ..Conversion::default()
            },
        );
        let reduced = to_tensor_product_reduced_with(
            &u,
            alpha,
            beta,
            &Conversion {
                allow_cuspidal_edge: true,
                ..Conversion::default()
            },
        )
        .unwrap();
        assert_eq!(reduced.surface.degrees(), (3, 1));
        assert!(plain.is_ok());
        let ts: Vec<f64> = reduced
            .removed
            .iter()
            .map(|r| match r.t {
                BaseParameter::Finite(t) => t,
                BaseParameter::Infinity => f64::NAN,
            })
            .collect();
        assert!(
            (ts[0] - 1.5).abs() < 1e-9 && (ts[1] + 0.5).abs() < 1e-9,
            "{ts:?}"
        );
    }

    #[test]
    fn a_cylinder_plane_through_a_generator_is_unbounded() {
        let cylinder = DualBezier::new(vec![
            DVec4::new(1.0, 0.0, 0.0, -1.0),
            DVec4::new(1.0, 1.0, 0.0, -1.0),
            DVec4::new(0.0, 1.0, 0.0, -1.0),
        ])
        .unwrap();
        // x = 1 is the tangent plane at t = 0; z = 0.5 is a generic section.
        let alpha = Plane::from_equation(1.0, 0.0, 0.0, -1.0).unwrap();
        let beta = Plane::from_equation(0.0, 0.0, 1.0, -0.5).unwrap();
        assert!(matches!(
            to_tensor_product_reduced(&cylinder, alpha, beta),
            Err(Error::PatchAtInfinity {
                plane: ReferencePlane::Alpha,
                ..
            })
        ));
    }

    #[test]
    fn shared_generator_is_refused() {
        let u = crate::fixtures::twisted_cubic_planes();
        // Two planes through the generator at t = 0.5.
        let t = 0.5;
        let c = DVec4::new(t, t * t, t * t * t, 1.0);
        let d = DVec4::new(1.0, 2.0 * t, 3.0 * t * t, 0.0);
        let pl =
            |e: DVec4| Plane::from_homogeneous(crate::projective::wedge_vectors(c, d, e)).unwrap();
        let r = to_tensor_product_reduced(
            &u,
            pl(DVec4::new(0.0, 0.0, 5.0, 1.0)),
            pl(DVec4::new(3.0, 0.0, 0.0, 1.0)),
        );
        assert!(
            matches!(r, Err(Error::SharedGenerator { t }) if (t - 0.5).abs() < 1e-9),
            "{r:?}"
        );
    }

    /// The two planes of the penultimate de Casteljau step at t and the
    /// tangent plane U(t), as the property test builds its planes.
    fn penultimate(control: &[DVec4], t: f64) -> ([DVec4; 2], DVec4) {
        let mut v = control.to_vec();
        let n = v.len() - 1;
        for r in 1..n {
            for i in 0..=n - r {
                v[i] = (1.0 - t) * v[i] + t * v[i + 1];
            }
        }
        ([v[0], v[1]], (1.0 - t) * v[0] + t * v[1])
    }

    #[test]
    fn division_near_a_span_end_does_not_amplify_rounding() {
        // Regression (proptest case): a tangent plane U(t₀) with t₀ ≈ 1.6e-5
        // lost only one of its two factors. The first division took q₀ from
        // the equation c₀ = l₀·q₀ (|l₀| = t₀), amplifying the rounding of c₀
        // by 1/t₀, so the quotient missed its second root by 2e-11 relative.
        let control = [
            DVec4::new(
                0.4173803688015782,
                -0.1755236191504471,
                -0.5258449712466106,
                0.7200501045580361,
            ),
            DVec4::new(
                0.1804666760697549,
                -0.2629923246204904,
                -0.11516464626875905,
                -0.3217009315967654,
            ),
            DVec4::new(
                -0.10763166379614628,
                -0.17179134003586535,
                -0.20898816689116334,
                -0.31948232402172855,
            ),
            DVec4::new(
                -0.33026021527346533,
                0.22893202040745741,
                0.18343795690929476,
                0.2864057527807427,
            ),
            DVec4::new(
                0.1154287490464563,
                0.1836884264651486,
                0.034563622805359163,
                0.14733269822773823,
            ),
            DVec4::new(
                0.1936894161288995,
                0.2815922409254507,
                -0.657998248547649,
                0.30496060931501245,
            ),
        ];
        let t0 = 1.558694779114888e-5;
        let (_, tangent) = penultimate(&control, t0);
        let row = section_vectors(&control, tangent.normalize());
        let (reduced, roots) = remove_base_points(row).unwrap();
        assert_eq!(roots.len(), 1, "{roots:?}");
        assert!(
            matches!(roots[0], (BaseParameter::Finite(t), 2) if (t - t0).abs() < 1e-9),
            "{roots:?}"
        );
        assert_eq!(reduced.len(), 2 * 5 - 2 - 2 + 1);
        // And the division itself, for roots at 1e-5 from either end.
        let q = [
            DVec4::new(1.0, -2.0, 0.5, 3.0),
            DVec4::new(0.3, 1.0, -1.0, 2.0),
            DVec4::new(-0.7, 0.2, 2.0, 1.0),
        ];
        for t0 in [1e-5, 1.0 - 1e-5] {
            // c with rounding-level noise in every coefficient.
            let c: Vec<DVec4> = product(&[-t0, 1.0 - t0], &q)
                .iter()
                .map(|v| *v + DVec4::splat(1e-16))
                .collect();
            for (a, b) in divide_linear(&c, (-t0, 1.0 - t0)).iter().zip(&q) {
                assert!((*a - *b).length() < 1e-14, "t0 = {t0}: {a} vs {b}");
            }
        }
    }

    #[test]
    fn a_plane_near_a_tangent_plane_reaches_infinity_not_a_generator() {
        // Regression (proptest case): α through the generator at t₀ but within
        // a pencil angle ψ ≈ 1.6e-5 of the tangent plane U(t₀). The residual
        // section q = C/(t − t₀) is small near t₀ (C ≈ (t − t₀)(ψ + κ(t − t₀))·R),
        // and its weight vanishes at t ≈ 0.3732302 where ‖q‖ ≈ 5e-11·‖q‖max —
        // far above rounding, so not a base point: the section passes through
        // infinity. The classification used 1e-9 (not the removal tolerance)
        // and reported ReferenceContainsGenerator.
        let control = [
            DVec4::new(
                -0.5050072259005675,
                -0.19180363415730317,
                0.6215811237854387,
                0.5672882638182245,
            ),
            DVec4::new(
                0.07491956630726448,
                0.4009132549362055,
                0.17368421002332327,
                0.383083616056196,
            ),
            DVec4::new(
                -0.1905016451941269,
                0.03406772100033722,
                -0.24889032102710631,
                -0.11524325295953979,
            ),
            DVec4::new(
                -0.3081580656348069,
                0.09717300881443063,
                -0.17419657743949665,
                0.4044401256593265,
            ),
        ];
        let (ta, phi): (f64, f64) = (0.37323754315655794, 0.29566869370029475);
        let ([a, b], _) = penultimate(&control, ta);
        let alpha =
            Plane::from_homogeneous(phi.cos() * a.normalize() + phi.sin() * b.normalize()).unwrap();
        let beta = Plane::from_homogeneous(penultimate(&control, 0.0).0[0].normalize()).unwrap();
        let u = DualBezier::new(control.to_vec()).unwrap();
        let options = Conversion {
            allow_cuspidal_edge: true,
            ..Conversion::default()
        };
        let r = to_tensor_product_reduced_with(&u, alpha, beta, &options);
        assert!(
            matches!(r, Err(Error::PatchAtInfinity { t, plane: ReferencePlane::Alpha }) if (t - 0.3732302).abs() < 1e-6),
            "{r:?}"
        );
    }
}
