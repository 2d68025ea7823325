//! G² joins of rational curves — for curves of planes, of developables
//! along a common generator — and the order of geometric contact beyond
//! G² ([Pottmann & Farin 1995], §2–4; [notes](crate::math) §3).
//!
//! [Pottmann & Farin 1995]: https://doi.org/10.1016/0167-8396(94)00031-M

use glam::{DVec3, DVec4};

use super::{MAX_DEGREE, RationalBSpline, RationalBezier, RationalCurve, binomial};
use crate::error::Argument;
use crate::projective::{DEPENDENCE_TOLERANCE, wedge_vectors};
use crate::{Element, Error, INCIDENCE_TOLERANCE, projective_distance};

/// The highest contact order [`contact_order`] and [`osculant_contact`]
/// examine (larger requests are clamped to it).
pub const MAX_CONTACT_ORDER: usize = 8;

/// The free parameters of a G² continuation (see
/// [`RationalBezier::g2_continuation`]): with P = Bₘ, Q = Bₘ₋₁,
/// R = Bₘ₋₂ the last three Bézier vectors of the first curve (degree m)
/// and m′ the degree of the next curve,
///
/// ```text
/// C₀ = P
/// C₁ = P + ρ·(P − Q)                                   ρ = ratio > 0
/// C₂ = 2C₁ − C₀ + r·(P − 2Q + R) + λ·(P − Q) + κ·P,   λ = shift, κ = weight
/// r  = ρ²·(m − 1)·m′ / (m·(m′ − 1))
/// ```
///
/// ρ is the ratio of the first leg (as for G¹); λ moves C₂ along the
/// tangent direction (for weights 1: parallel to the tangent, the
/// β₂-parameter of polynomial G² joins); κ changes the weight of C₂ (the
/// extra freedom of rational curves). λ = κ = 0 and ρ = (m/m′)·(h′/h) for
/// parameter lengths h, h′ give a C² join.
///
/// ```
/// use developable::G2Continuation;
/// let join = G2Continuation::new(1.5);
/// assert_eq!((join.ratio, join.shift, join.weight), (1.5, 0.0, 0.0));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct G2Continuation {
    /// ρ > 0: C₁ − C₀ = ρ·(P − Q).
    pub ratio: f64,
    /// λ: C₂ moves by λ·(P − Q).
    pub shift: f64,
    /// κ: C₂ moves by κ·P.
    pub weight: f64,
}

impl G2Continuation {
    /// The continuation with ratio ρ and no shifts (λ = κ = 0).
    ///
    /// ```
    /// use developable::G2Continuation;
    /// assert_eq!(G2Continuation::new(2.0).shift, 0.0);
    /// ```
    #[must_use]
    pub fn new(ratio: f64) -> Self {
        G2Continuation {
            ratio,
            shift: 0.0,
            weight: 0.0,
        }
    }
}

/// The first three control vectors of a G² continuation (see
/// [`G2Continuation`]), from the last Bézier piece of any curve.
fn g2_continuation<C: RationalCurve + ?Sized>(
    curve: &C,
    degree: usize,
    join: G2Continuation,
) -> Result<[C::Element; 3], Error> {
    let m = curve.degree();
    for d in [m, degree] {
        if !(2..=MAX_DEGREE).contains(&d) {
            return Err(Error::Degree {
                min: 2,
                max: MAX_DEGREE,
                found: d,
            });
        }
    }
    let rho = join.ratio;
    if !(rho > 0.0 && rho.is_finite()) {
        return Err(Error::InvalidArgument {
            what: Argument::ContinuationRatio,
            value: rho,
        });
    }
    for value in [join.shift, join.weight] {
        if !value.is_finite() {
            return Err(Error::InvalidArgument {
                what: Argument::ContinuationShift,
                value,
            });
        }
    }
    let mut last = [DVec4::ZERO; 3];
    curve.visit_bezier_pieces(&mut |_, _, piece| {
        let n = piece.len();
        last = [piece[n - 3], piece[n - 2], piece[n - 1]];
    });
    let [r, q, p] = last;
    let (m, m2) = (m as f64, degree as f64);
    let k = rho * rho * (m - 1.0) * m2 / (m * (m2 - 1.0));
    let c1 = p + rho * (p - q);
    let c2 = 2.0 * c1 - p + k * (p - 2.0 * q + r) + join.shift * (p - q) + join.weight * p;
    Ok([
        C::Element::from_vector(p)?,
        C::Element::from_vector(c1)?,
        C::Element::from_vector(c2)?,
    ])
}

impl<E: Element> RationalBezier<E> {
    /// The first three control elements C₀, C₁, C₂ (normalized vectors, so
    /// the frames C₀ + C₁, C₁ + C₂ follow) of a curve of degree m′ that
    /// continues this one with second-order contact at its end — for
    /// planes, a developable that joins this one G² along the last
    /// generator (the same osculating cones, §2, §4):
    ///
    /// ```text
    /// C₀ = P,   C₁ = P + ρ(P − Q),
    /// C₂ = 2C₁ − C₀ + ρ²(m−1)m′/(m(m′−1))·(P − 2Q + R) + λ(P − Q) + κP
    /// ```
    ///
    /// with P, Q, R = Bₘ, Bₘ₋₁, Bₘ₋₂ (see [`G2Continuation`]). Derivation
    /// from the de Casteljau geometry (§3, eq. 5): the next curve's special
    /// osculating conic [C₀, C₁, (2(m′−1)/m′)·C₂] must be one of this
    /// curve's osculating conics at P, which in the basis
    /// e = (P, Q, (2(m−1)/m)·R) of the osculating plane are
    /// y² − 4xz + z(αy + βz) = 0. In the basis (P, C₁, (2(m′−1)/m′)·C₂)
    /// such a conic reads ρ²·u₁² − 4γ₂·u₀u₂ with γ₂ the e₂-coordinate of
    /// (2(m′−1)/m′)·C₂, and the Bézier conic reads u₁² = 4u₀u₂: so
    /// γ₂ = ρ², i.e. the coefficient of R in C₂ is ρ²(m−1)m′/(m(m′−1)),
    /// while the coefficients of P and Q are free (λ, κ). Errors for a
    /// degree m or m′ below 2, ρ ≤ 0, a non-finite λ or κ, and zero or
    /// overflowing vectors.
    ///
    /// ```
    /// use developable::prelude::*;
    /// use glam::DVec4;
    /// let u = DualBezier::new(vec![DVec4::new(1.0, 0.0, 0.2, -1.0), DVec4::new(0.3, 1.0, 0.0, -1.0),
    ///     DVec4::new(-1.0, 0.1, 0.4, -1.0), DVec4::new(-0.3, -1.0, 0.5, -1.2)]).unwrap();
    /// let join = G2Continuation { ratio: 0.8, shift: 0.3, weight: -0.2 };
    /// let [c0, c1, c2] = u.g2_continuation(4, join).unwrap();
    /// let v = DualBezier::new(vec![c0.vector(), c1.vector(), c2.vector(),
    ///     DVec4::new(0.2, -0.4, 1.0, -2.0), DVec4::new(0.5, 0.5, 1.0, -1.0)]).unwrap();
    /// assert_eq!(geometric_continuity(&u, &v), Continuity::G2);
    /// assert_eq!(contact_order(&u, &v, 4), Some(2));
    /// ```
    pub fn g2_continuation(&self, degree: usize, join: G2Continuation) -> Result<[E; 3], Error> {
        g2_continuation(self, degree, join)
    }
}

impl<E: Element> RationalBSpline<E> {
    /// The G² continuation of the curve's end, from the Bézier piece of its
    /// last span; see [`RationalBezier::g2_continuation`].
    ///
    /// ```
    /// use developable::prelude::*;
    /// use glam::DVec3;
    /// let c = BSplineCurve::from_weighted(KnotVector::clamped_uniform(3, 5).unwrap(),
    ///     &[DVec3::ZERO, DVec3::X, DVec3::new(2.0, 1.0, 0.0), DVec3::new(2.0, 3.0, 1.0), DVec3::Z],
    ///     &[1.0, 2.0, 0.5, 1.0, 1.0]).unwrap();
    /// let [c0, c1, c2] = c.g2_continuation(2, G2Continuation::new(1.0)).unwrap();
    /// let d = BezierCurve::new(vec![c0.vector(), c1.vector(), c2.vector()]).unwrap();
    /// assert_eq!(geometric_continuity(&c, &d), Continuity::G2);
    /// ```
    pub fn g2_continuation(&self, degree: usize, join: G2Continuation) -> Result<[E; 3], Error> {
        g2_continuation(self, degree, join)
    }
}

/// The order k of geometric contact (G^k) between the end of `first` and
/// the start of `second`, two curves of the same kind, examined up to
/// `max_order` (clamped to 1 ..= [`MAX_CONTACT_ORDER`]); `None` when they do
/// not meet. Projectively invariant, and for curves of planes the contact
/// of the two developables along the common generator (duality, §2).
///
/// Method: the joint is mapped to an affine chart as in
/// [`geometric_continuity`](crate::geometric_continuity) (the coordinate of
/// largest modulus becomes the weight, so the joint's Cartesian coordinates
/// are at most 1 in modulus), both curves are written as graphs over the
/// common tangent, in an orthonormal frame (e₁ the unit tangent of
/// `first`), by reverting the Taylor series of x(t) = e₁·(c(t) − c(0)):
///
/// ```text
/// (y, z)(x) = Σₙ gₙ·xⁿ,   G^k  ⇔  gₙ(first) = gₙ(second) for 2 ≤ n ≤ k
/// ```
///
/// (gₙ are invariant under reparameterization; G⁰ and G¹ are tested as in
/// `geometric_continuity`, regular joints only, same sense). Tolerance,
/// scale-free in the chart: ‖Δgₙ‖ ≤ τₙ·(1 + max ‖gₙ‖) with
/// τₙ = [`INCIDENCE_TOLERANCE`]·10^(n−2) (the rounding error of the n-th
/// Taylor coefficient grows with n). A genuine difference of order n shows
/// as O(1) there, far above τₙ.
///
/// ```
/// use developable::prelude::*;
/// use glam::DVec3;
/// let c = BezierCurve::from_weighted(&[DVec3::ZERO, DVec3::X, DVec3::new(2.0, 1.0, 0.0),
///     DVec3::new(2.0, 3.0, 1.0)], &[1.0, 2.0, 0.5, 1.0]).unwrap();
/// let (a, b) = c.split(0.3).unwrap();
/// assert_eq!(contact_order(&a, &b, 6), Some(6)); // one curve: contact of every order
/// let conic = c.osculating_conic(0.3).unwrap();
/// assert_eq!(contact_order(&a, &conic, 6), Some(2));
/// assert_eq!(contact_order(&b, &a, 6), None);
/// ```
pub fn contact_order<A, B>(first: &A, second: &B, max_order: usize) -> Option<usize>
where
    A: RationalCurve + ?Sized,
    B: RationalCurve<Element = A::Element> + ?Sized,
{
    let n = max_order.clamp(1, MAX_CONTACT_ORDER);
    let mut x = [DVec4::ZERO; MAX_CONTACT_ORDER + 1];
    let mut y = [DVec4::ZERO; MAX_CONTACT_ORDER + 1];
    if first
        .derivatives_into(first.domain().1, &mut x[..=n])
        .is_err()
        || second
            .derivatives_into(second.domain().0, &mut y[..=n])
            .is_err()
    {
        return None;
    }
    jet_contact(&x[..=n], &y[..=n])
}

/// The contact of two curves and of their osculants at a joint (see
/// [`osculant_contact`]): for developables, of the surfaces along the
/// common generator and of their lines of regression at the common point.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct OsculantContact {
    /// The contact order of the curves (developables), as [`contact_order`].
    pub curves: Option<usize>,
    /// The contact order of their osculants: the lines of regression of
    /// developables (the osculating developables of point curves).
    pub osculants: Option<usize>,
}

impl OsculantContact {
    /// Whether both the curves and their osculants have second-order
    /// contact: for two tangent surfaces, the join of §2 whose lines of
    /// regression meet with curvature and torsion continuity and the same
    /// Frenet frames.
    ///
    /// ```
    /// use developable::OsculantContact;
    /// assert!(OsculantContact { curves: Some(3), osculants: Some(2) }.is_second_order());
    /// assert!(!OsculantContact { curves: Some(2), osculants: Some(1) }.is_second_order());
    /// ```
    #[must_use]
    pub fn is_second_order(&self) -> bool {
        self.curves.is_some_and(|k| k >= 2) && self.osculants.is_some_and(|k| k >= 2)
    }
}

/// The contact orders, up to `max_order` (clamped to 1 ..=
/// [`MAX_CONTACT_ORDER`]), of two curves at the end of `first` and the start
/// of `second`, and of their osculant curves — for two developables, of the
/// surfaces and of their lines of regression (the stronger join of §2:
/// both of order two exactly when the lines of regression meet with
/// curvature and torsion continuity and the same Frenet frames). The
/// osculant O = U ∧ U′ ∧ U″ and its derivatives come from the curve's
/// derivatives by the Leibniz rule of the trilinear wedge,
///
/// ```text
/// O⁽ⁿ⁾ = Σ_{a+b+c=n} n!/(a!·b!·c!) · U⁽ᵃ⁾ ∧ U⁽ᵇ⁺¹⁾ ∧ U⁽ᶜ⁺²⁾
/// ```
///
/// and are compared as in [`contact_order`]. A cone's line of regression
/// is a single point (O′ ∥ O): its osculant contact stops at `Some(0)`.
///
/// ```
/// use developable::prelude::*;
/// use glam::DVec4;
/// let u = DualBezier::new(vec![DVec4::new(1.0, 0.0, 0.2, -1.0), DVec4::new(0.3, 1.0, 0.0, -1.0),
///     DVec4::new(-1.0, 0.1, 0.4, -1.0), DVec4::new(-0.3, -1.0, 0.5, -1.2),
///     DVec4::new(0.2, -0.5, 1.0, -1.0)]).unwrap();
/// let (a, b) = u.split(0.5).unwrap();
/// assert!(osculant_contact(&a, &b, 3).is_second_order());
/// // A G² join with other shifts: the surfaces osculate, the lines of regression do not.
/// let [c0, c1, c2] = a.g2_continuation(4, G2Continuation { ratio: 1.0, shift: 0.5, weight: 0.0 }).unwrap();
/// let v = DualBezier::new(vec![c0.vector(), c1.vector(), c2.vector(),
///     DVec4::new(0.2, -0.4, 1.0, -2.0), DVec4::new(0.5, 0.5, 1.0, -1.0)]).unwrap();
/// let contact = osculant_contact(&a, &v, 3);
/// assert_eq!(contact.curves, Some(2));
/// assert!(!contact.is_second_order());
/// ```
pub fn osculant_contact<A, B>(first: &A, second: &B, max_order: usize) -> OsculantContact
where
    A: RationalCurve + ?Sized,
    B: RationalCurve<Element = A::Element> + ?Sized,
{
    let n = max_order.clamp(1, MAX_CONTACT_ORDER);
    let curves = contact_order(first, second, n);
    let mut x = [DVec4::ZERO; MAX_CONTACT_ORDER + 3];
    let mut y = [DVec4::ZERO; MAX_CONTACT_ORDER + 3];
    let osculants = if first
        .derivatives_into(first.domain().1, &mut x[..=n + 2])
        .is_err()
        || second
            .derivatives_into(second.domain().0, &mut y[..=n + 2])
            .is_err()
    {
        None
    } else {
        let (ox, oy) = (osculant_jet(&x[..=n + 2]), osculant_jet(&y[..=n + 2]));
        jet_contact(&ox[..=n], &oy[..=n])
    };
    OsculantContact { curves, osculants }
}

/// The derivatives O⁽ⁿ⁾, n ≤ len − 3, of O = U ∧ U′ ∧ U″ from those of U
/// (each jet first divided by its largest modulus: one common factor).
fn osculant_jet(u: &[DVec4]) -> [DVec4; MAX_CONTACT_ORDER + 1] {
    let scale = u.iter().map(|v| v.abs().max_element()).fold(0.0, f64::max);
    let s = if scale > 0.0 && scale.is_finite() {
        scale
    } else {
        1.0
    };
    let mut out = [DVec4::ZERO; MAX_CONTACT_ORDER + 1];
    for (n, o) in out.iter_mut().enumerate().take(u.len() - 2) {
        for a in 0..=n {
            for b in 0..=n - a {
                let c = n - a - b;
                let coefficient = binomial(n, a) * binomial(n - a, b);
                *o += coefficient * wedge_vectors(u[a] / s, u[b + 1] / s, u[c + 2] / s);
            }
        }
    }
    out
}

/// A truncated power series: coefficients of x⁰ … x^N.
type Series = [f64; MAX_CONTACT_ORDER + 1];

/// The product of two truncated series.
fn series_product(a: &Series, b: &Series, n: usize) -> Series {
    let mut out = [0.0; MAX_CONTACT_ORDER + 1];
    for i in 0..=n {
        for j in 0..=n - i {
            out[i + j] += a[i] * b[j];
        }
    }
    out
}

/// Σ_{j≥1} f[j]·T^j for a series T without constant term.
fn series_compose(f: &Series, t: &Series, n: usize) -> Series {
    let mut out = [0.0; MAX_CONTACT_ORDER + 1];
    let mut power = *t;
    for &fj in f.iter().take(n + 1).skip(1) {
        for (o, p) in out.iter_mut().zip(&power) {
            *o += fj * p;
        }
        power = series_product(&power, t, n);
    }
    out
}

/// The graph coefficients gₙ (n = 0 … N, as (y, z) pairs) of a curve with
/// Taylor coefficients `taylor` (of c(t) − c(0)) in the frame (e₁, e₂, e₃).
fn graph_coefficients(
    taylor: &[DVec3],
    frame: [DVec3; 3],
    n: usize,
) -> Option<[DVec3; MAX_CONTACT_ORDER + 1]> {
    let mut xs = [0.0; MAX_CONTACT_ORDER + 1];
    let mut ys = [0.0; MAX_CONTACT_ORDER + 1];
    let mut zs = [0.0; MAX_CONTACT_ORDER + 1];
    for j in 1..=n {
        xs[j] = frame[0].dot(taylor[j]);
        ys[j] = frame[1].dot(taylor[j]);
        zs[j] = frame[2].dot(taylor[j]);
    }
    if !(xs[1] > 0.0) {
        return None;
    }
    // Reversion: t(x) = Σ bⱼ xʲ with x(t(x)) = x, order by order.
    let mut b = [0.0; MAX_CONTACT_ORDER + 1];
    b[1] = 1.0 / xs[1];
    for k in 2..=n {
        let partial = series_compose(&xs, &b, k);
        b[k] = -partial[k] / xs[1];
    }
    let (gy, gz) = (series_compose(&ys, &b, n), series_compose(&zs, &b, n));
    let mut out = [DVec3::ZERO; MAX_CONTACT_ORDER + 1];
    for k in 0..=n {
        out[k] = DVec3::new(gy[k], gz[k], 0.0);
    }
    out.iter().all(|v| v.is_finite()).then_some(out)
}

/// The contact order of two homogeneous jets [X, X′, …, X⁽ᴺ⁾] at a joint
/// (see [`contact_order`]).
fn jet_contact(x: &[DVec4], y: &[DVec4]) -> Option<usize> {
    let n = x.len() - 1;
    if !(projective_distance(x[0], y[0]) <= INCIDENCE_TOLERANCE) {
        return None;
    }
    let regular = |h: &[DVec4]| projective_distance(h[0], h[1]) > DEPENDENCE_TOLERANCE;
    if !(regular(x) && regular(y)) {
        return Some(0);
    }
    let k = (0..4)
        .max_by(|&i, &j| x[0][i].abs().total_cmp(&x[0][j].abs()))
        .unwrap_or(3);
    let (Some(cx), Some(cy)) = (taylor_in_chart(x, k), taylor_in_chart(y, k)) else {
        return Some(0);
    };
    let unit = |v: DVec3| {
        let s = v.length();
        (s > 0.0 && s.is_finite()).then(|| v / s)
    };
    let (Some(tx), Some(ty)) = (unit(cx[1]), unit(cy[1])) else {
        return Some(0);
    };
    if !(tx.cross(ty).length() <= INCIDENCE_TOLERANCE && tx.dot(ty) > 0.0) {
        return Some(0);
    }
    if n == 1 {
        return Some(1);
    }
    let (e2, e3) = tx.any_orthonormal_pair();
    let frame = [tx, e2, e3];
    let (Some(gx), Some(gy)) = (
        graph_coefficients(&cx, frame, n),
        graph_coefficients(&cy, frame, n),
    ) else {
        return Some(1);
    };
    let mut order = 1;
    let mut tolerance = INCIDENCE_TOLERANCE;
    for j in 2..=n {
        let scale = 1.0 + gx[j].length().max(gy[j].length());
        if !((gx[j] - gy[j]).length() <= tolerance * scale) {
            break;
        }
        order = j;
        tolerance *= 10.0;
    }
    Some(order)
}

/// The Taylor coefficients c⁽ʲ⁾/j! of the Cartesian curve in the chart
/// where homogeneous coordinate `k` is the weight (Leibniz' rule on
/// A = w·c), the jet first divided by its largest modulus; `None` where
/// the weight vanishes or a value overflows.
fn taylor_in_chart(h: &[DVec4], k: usize) -> Option<[DVec3; MAX_CONTACT_ORDER + 1]> {
    let scale = h[0].abs().max_element();
    let chart = |v: DVec4| {
        let mut a = (v / scale).to_array();
        a.swap(k, 3);
        DVec4::from_array(a)
    };
    let n = h.len() - 1;
    let mut w = [0.0; MAX_CONTACT_ORDER + 1];
    let mut a = [DVec3::ZERO; MAX_CONTACT_ORDER + 1];
    for j in 0..=n {
        let v = chart(h[j]);
        w[j] = v.w;
        a[j] = v.truncate();
    }
    if !(w[0].abs() > DEPENDENCE_TOLERANCE * chart(h[0]).length()) {
        return None;
    }
    let mut c = [DVec3::ZERO; MAX_CONTACT_ORDER + 1];
    for j in 0..=n {
        let mut v = a[j];
        for i in 1..=j {
            v -= binomial(j, i) * w[i] * c[j - i];
        }
        c[j] = v / w[0];
    }
    // Taylor coefficients of c(t) − c(0).
    let mut factorial = 1.0;
    let mut out = [DVec3::ZERO; MAX_CONTACT_ORDER + 1];
    for j in 1..=n {
        factorial *= j as f64;
        out[j] = c[j] / factorial;
    }
    out.iter().all(|v| v.is_finite()).then_some(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{BezierCurve, Continuity, DualBezier, geometric_continuity};

    #[test]
    fn g2_joins_of_every_shift_are_g2_and_generically_not_g3() {
        let c = crate::fixtures::rational_cubic();
        for degree in [2, 3, 5] {
            for join in [
                G2Continuation::new(1.0),
                G2Continuation::new(0.3),
                G2Continuation {
                    ratio: 2.0,
                    shift: -0.7,
                    weight: 0.4,
                },
            ] {
                let [c0, c1, c2] = c.g2_continuation(degree, join).unwrap();
                let mut v = vec![c0.vector(), c1.vector(), c2.vector()];
                for i in 3..=degree {
                    v.push(DVec4::new(i as f64, -1.0, 0.5 * i as f64, 1.0));
                }
                let d = BezierCurve::new(v).unwrap();
                assert_eq!(
                    geometric_continuity(&c, &d),
                    Continuity::G2,
                    "{degree} {join:?}"
                );
                assert_eq!(contact_order(&c, &d, 5), Some(2), "{degree} {join:?}");
            }
        }
    }

    #[test]
    fn same_degree_unit_ratio_is_c2() {
        // ρ = 1, m = m′, no shifts: the de Casteljau extrapolation (C²).
        let c = crate::fixtures::rational_cubic();
        let [c0, c1, c2] = c.g2_continuation(3, G2Continuation::new(1.0)).unwrap();
        let b = c.control_vectors();
        assert_eq!(c0.vector(), b[3]);
        assert_eq!(c1.vector(), 2.0 * b[3] - b[2]);
        assert_eq!(c2.vector(), 4.0 * b[3] - 4.0 * b[2] + b[1]);
    }

    #[test]
    fn bad_arguments_are_errors() {
        let c = crate::fixtures::rational_cubic();
        assert!(c.g2_continuation(1, G2Continuation::new(1.0)).is_err());
        assert!(c.g2_continuation(3, G2Continuation::new(0.0)).is_err());
        assert!(
            c.g2_continuation(
                3,
                G2Continuation {
                    ratio: 1.0,
                    shift: f64::NAN,
                    weight: 0.0
                }
            )
            .is_err()
        );
        let line = BezierCurve::new(vec![DVec4::W, DVec4::X + DVec4::W]).unwrap();
        assert!(matches!(
            line.g2_continuation(3, G2Continuation::new(1.0)),
            Err(Error::Degree { found: 1, .. })
        ));
    }

    #[test]
    fn osculants_of_split_developables_agree() {
        let u = DualBezier::new(vec![
            DVec4::new(1.0, 0.0, 0.2, -1.0),
            DVec4::new(0.3, 1.0, 0.0, -1.0),
            DVec4::new(-1.0, 0.1, 0.4, -1.0),
            DVec4::new(-0.3, -1.0, 0.5, -1.2),
            DVec4::new(0.2, -0.5, 1.0, -1.0),
        ])
        .unwrap();
        let (a, b) = u.split(0.4).unwrap();
        let contact = osculant_contact(&a, &b, 4);
        assert_eq!(contact.curves, Some(4));
        assert_eq!(contact.osculants, Some(4));
        // A cone: the osculant is one point.
        let cone = DualBezier::new(vec![
            DVec4::new(1.0, 0.0, -1.0, 0.0),
            DVec4::new(0.0, 1.0, -1.0, 0.0),
            DVec4::new(-1.0, 0.0, -1.0, 0.0),
        ])
        .unwrap();
        let (a, b) = cone.split(0.5).unwrap();
        assert_eq!(osculant_contact(&a, &b, 3).osculants, Some(0));
    }
}
