//! Trimmed (N, 1) patches with non-planar boundaries ([Pottmann & Farin
//! 1995], §5, the paragraph after eq. 12; [notes](crate::math) §4).
//!
//! A developable patch S(t, u) = (1 − u)·A(t) + u·B(t) between two planar
//! sections is trimmed along the graphs of two polynomials u₀(t), u₁(t)
//! in its parameter domain. The trim curves Tⱼ(t) = S(t, uⱼ(t)) are
//! polynomial in homogeneous form (Bernstein products, degree p + deg uⱼ);
//! for each t both lie on the generator at t, so connecting corresponding
//! Bézier points of T₀ and T₁ (after elevation to one degree N) gives a
//! developable rational (N, 1) patch bounded by them. A B-spline patch is
//! trimmed span by span and joined again: a knot of multiplicity μ gets
//! multiplicity max(deg uⱼ) + μ.
//!
//! [Pottmann & Farin 1995]: https://doi.org/10.1016/0167-8396(94)00031-M

use glam::DVec4;

use super::reduce::{elevate_vectors, product};
use crate::curve::bernstein_roots;
use crate::{Counted, Error, KnotVector, MAX_DEGREE, RationalCurve, RationalSurface, TrimCurve};

/// A scalar polynomial in Bernstein form over [0, 1], the preimage
/// u = f(t) of a trim curve in a patch's parameter domain:
///
/// ```text
/// f(t) = Σᵢ Bᵢⁿ(t)·cᵢ,   t ∈ [0, 1]
/// ```
///
/// Validated: 1 … [`MAX_DEGREE`] + 1 finite coefficients.
///
/// ```
/// use developable::ScalarBezier;
/// let f = ScalarBezier::new(vec![0.0, 1.0, 0.0]).unwrap(); // 2t(1 − t)
/// assert_eq!(f.eval(0.5).unwrap(), 0.5);
/// assert_eq!(f.degree(), 2);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct ScalarBezier {
    coefficients: Vec<f64>,
}

impl ScalarBezier {
    /// The polynomial with these Bernstein coefficients. Errors for none
    /// ([`Error::TooFew`]), more than [`MAX_DEGREE`] + 1 ([`Error::Degree`])
    /// or a non-finite one ([`Error::NonFinite`]).
    ///
    /// ```
    /// use developable::{Error, ScalarBezier};
    /// assert!(matches!(ScalarBezier::new(vec![0.0, f64::NAN]), Err(Error::NonFinite { .. })));
    /// // The end values are the end coefficients.
    /// let f = ScalarBezier::new(vec![0.2, -3.0, 0.9]).unwrap();
    /// assert_eq!((f.eval(0.0).unwrap(), f.eval(1.0).unwrap()), (0.2, 0.9));
    /// ```
    pub fn new(coefficients: Vec<f64>) -> Result<Self, Error> {
        if coefficients.is_empty() {
            return Err(Error::TooFew {
                what: Counted::ControlElements,
                min: 1,
                found: 0,
            });
        }
        if coefficients.len() > MAX_DEGREE + 1 {
            return Err(Error::Degree {
                min: 0,
                max: MAX_DEGREE,
                found: coefficients.len() - 1,
            });
        }
        for (i, &value) in coefficients.iter().enumerate() {
            if !value.is_finite() {
                return Err(Error::NonFinite {
                    at: crate::Index::Element(i),
                    value,
                });
            }
        }
        Ok(ScalarBezier { coefficients })
    }

    /// The constant c (degree 0). Errors for a non-finite c.
    ///
    /// ```
    /// use developable::ScalarBezier;
    /// assert_eq!(ScalarBezier::constant(0.25).unwrap().eval(0.7).unwrap(), 0.25);
    /// ```
    pub fn constant(c: f64) -> Result<Self, Error> {
        Self::new(vec![c])
    }

    /// The degree n.
    ///
    /// ```
    /// use developable::ScalarBezier;
    /// assert_eq!(ScalarBezier::constant(1.0).unwrap().degree(), 0);
    /// ```
    #[inline]
    #[must_use]
    pub fn degree(&self) -> usize {
        self.coefficients.len() - 1
    }

    /// The Bernstein coefficients c₀ … cₙ.
    ///
    /// ```
    /// use developable::ScalarBezier;
    /// assert_eq!(ScalarBezier::new(vec![1.0, 2.0]).unwrap().coefficients(), &[1.0, 2.0]);
    /// ```
    #[inline]
    #[must_use]
    pub fn coefficients(&self) -> &[f64] {
        &self.coefficients
    }

    /// The value f(t) by de Casteljau. Errors for t outside [0, 1] or NaN
    /// ([`Error::ParameterOutOfDomain`]).
    ///
    /// ```
    /// use developable::ScalarBezier;
    /// let f = ScalarBezier::new(vec![0.0, 1.0]).unwrap(); // f(t) = t
    /// assert_eq!(f.eval(0.3).unwrap(), 0.3);
    /// assert!(f.eval(1.5).is_err());
    /// ```
    pub fn eval(&self, t: f64) -> Result<f64, Error> {
        if !(0.0..=1.0).contains(&t) {
            return Err(Error::ParameterOutOfDomain {
                parameter: crate::Parameter::T,
                value: t,
                start: 0.0,
                end: 1.0,
            });
        }
        let mut c = self.coefficients.clone();
        for r in 1..c.len() {
            for i in 0..c.len() - r {
                c[i] = (1.0 - t) * c[i] + t * c[i + 1];
            }
        }
        Ok(c[0])
    }
}

/// The part of a ruled rational patch S(t, u) = (1 − u)·A(t) + u·B(t)
/// of degree (p, 1) between the trim curves T₀, T₁ over the graphs
/// u = u₀(t), u = u₁(t) ([Pottmann & Farin 1995], §5): the rational
/// patch of degree (N, 1), N = p + D, D = max(deg u₀, deg u₁),
///
/// ```text
/// Tⱼ(t) = (1 − uⱼ(t))·A(t) + uⱼ(t)·B(t)        (Bernstein products per span, degree p + deg uⱼ)
/// X(t, v) = (1 − v)·T₀(t) + v·T₁(t)             (T₀, T₁ elevated to degree N)
/// uⱼ(t) = fⱼ(s),  s = (t − a)/(b − a)           (fⱼ the ScalarBezier, [a, b] the t-domain)
/// knot κ of multiplicity μ in t  →  multiplicity D + μ
/// ```
///
/// The patch may be a B-spline in t (rows A, B over its t-knots); the trim
/// functions are single polynomials over the whole t-domain [a, b], their
/// Bernstein parameter s mapped affinely onto it (for a Bézier patch,
/// s = t). On every Bézier span [tₖ, tₖ₊₁] of the rows, fⱼ is restricted
/// to [sₖ, sₖ₊₁] (blossoming), multiplied with the span's rows in
/// Bernstein form and elevated to degree N; the spans are joined over the
/// clamped knot vector with the patch's interior knots. At a knot of
/// multiplicity μ the rows are C^(p − μ) and uⱼ is C^∞, so the products
/// (and their elevations) are C^(p − μ): of degree N, multiplicity
/// N − (p − μ) = D + μ. A one-span patch gives the Bézier patch of degree
/// (N, 1) over the same domain.
///
/// For each t, T₀(t) and T₁(t) lie on the line of A(t) and B(t), so a
/// developable patch (from [`ToTensorProduct::to_tensor_product`](crate::ToTensorProduct::to_tensor_product)
/// or [`to_tensor_product_reduced`](crate::to_tensor_product_reduced))
/// gives a developable patch with the same generators and non-planar
/// boundaries. The homogeneous form is exact: u is the patch's own
/// parameter, so the rows must be those of the patch as given (the
/// conversion orients them with weights of one sign, so u ∈ [0, 1] is the
/// finite segment between α and β); uⱼ outside [0, 1] extends the patch
/// along its generators. The vectors are not rescaled, so u₀ ≡ 0, u₁ ≡ 1
/// gives back the patch's point set (for a Bézier patch its net, degree
/// elevated).
///
/// Errors: a patch not of degree 1 in u over [0, 1] ([`Error::NotRuled`]);
/// N above [`MAX_DEGREE`] ([`Error::Degree`]); u₀(t) = u₁(t) somewhere in
/// [a, b] ([`Error::TrimCurvesMeet`], the first such t: a generator
/// segment of length zero); a trim curve whose weight vanishes in [a, b]
/// ([`Error::TrimCurveAtInfinity`]); weights of T₀ and T₁ of opposite
/// signs on a span ([`Error::TrimSegmentAtInfinity`], at the span's
/// start: between u₀(t) and u₁(t) the patch passes through infinity). A
/// root counts where the Bernstein coefficients of u₁ − u₀ (resp. the
/// weight on a span) allow one within
/// [`DEPENDENCE_TOLERANCE`](crate::DEPENDENCE_TOLERANCE) of their size.
///
/// ```
/// use developable::prelude::*;
/// use glam::DVec4;
/// let u = DualBezier::new(vec![DVec4::new(1.0, 0.0, 0.2, -1.0), DVec4::new(0.3, 1.0, 0.0, -1.0),
///     DVec4::new(-1.0, 0.1, 0.4, -1.0)]).unwrap();
/// let beta = Plane::from_equation(0.0, 0.0, 1.0, -0.5).unwrap();
/// let s = u.to_tensor_product(Plane::XY, beta).unwrap();
/// let u0 = ScalarBezier::new(vec![0.1, 0.4]).unwrap(); // u₀(t) = 0.1 + 0.3t
/// let u1 = ScalarBezier::new(vec![0.9, 0.5, 0.8]).unwrap();
/// let trimmed = trimmed_patch(&s, &u0, &u1).unwrap();
/// assert_eq!(trimmed.degrees(), (4, 1));
/// // Its boundary v = 0 is S(t, u₀(t)), and its points lie on the tangent planes.
/// let t = 0.35;
/// let a = Point::from_homogeneous(trimmed.eval_homogeneous(t, 0.0).unwrap()).unwrap();
/// let b = Point::from_homogeneous(s.eval_homogeneous(t, u0.eval(t).unwrap()).unwrap()).unwrap();
/// assert!(a.coincides(b));
/// let x = Point::from_homogeneous(trimmed.eval_homogeneous(t, 0.6).unwrap()).unwrap();
/// assert!(u.eval(t).unwrap().contains(x) && u.generator(t).unwrap().contains(x));
/// assert!(trimmed.developability_defect().unwrap() < 1e-12);
/// ```
///
/// A B-spline developable over [0, 2] with a simple interior knot: the
/// trimmed patch has degree 2 + 1 = 3 and the knot twice (D + μ = 1 + 1).
///
/// ```
/// use developable::prelude::*;
/// use glam::DVec4;
/// let knots = KnotVector::new(2, vec![0.0, 0.0, 0.0, 1.0, 2.0, 2.0, 2.0]).unwrap();
/// let u = DualBSpline::new(knots, vec![DVec4::new(1.0, 0.0, 0.2, -1.0),
///     DVec4::new(0.3, 1.0, 0.0, -1.0), DVec4::new(-1.0, 0.1, 0.4, -1.0),
///     DVec4::new(-0.3, -1.0, 0.5, -1.2)]).unwrap();
/// let beta = Plane::from_equation(0.0, 0.0, 1.0, -0.5).unwrap();
/// let s = u.to_tensor_product(Plane::XY, beta).unwrap();
/// let u0 = ScalarBezier::new(vec![0.1, 0.4]).unwrap(); // u₀(t) = 0.1 + 0.3·t/2
/// let u1 = ScalarBezier::constant(0.8).unwrap();
/// let trimmed = trimmed_patch(&s, &u0, &u1).unwrap();
/// assert_eq!(trimmed.degrees().0, s.degrees().0 + 1);
/// assert_eq!(trimmed.knots_t().multiplicity(1.0), s.knots_t().multiplicity(1.0) + 1);
/// for t in [0.3, 1.0, 1.7] {
///     let a = Point::from_homogeneous(trimmed.eval_homogeneous(t, 0.0).unwrap()).unwrap();
///     let b = Point::from_homogeneous(s.eval_homogeneous(t, u0.eval(t / 2.0).unwrap()).unwrap()).unwrap();
///     assert!(a.coincides(b));
///     let x = Point::from_homogeneous(trimmed.eval_homogeneous(t, 0.5).unwrap()).unwrap();
///     assert!(u.eval(t).unwrap().contains(x) && u.generator(t).unwrap().contains(x));
/// }
/// assert!(trimmed.developability_defect().unwrap() < 1e-12);
/// ```
pub fn trimmed_patch(
    patch: &RationalSurface,
    u0: &ScalarBezier,
    u1: &ScalarBezier,
) -> Result<RationalSurface, Error> {
    let (p, q) = patch.degrees();
    if q != 1 || *patch.knots_u() != KnotVector::bezier(1)? {
        return Err(Error::NotRuled { degrees: (p, q) });
    }
    let d = u0.degree().max(u1.degree());
    let n = p + d;
    if n > MAX_DEGREE {
        return Err(Error::Degree {
            min: 1,
            max: MAX_DEGREE,
            found: n,
        });
    }
    let (ta, tb) = patch.domain_t();
    let to_t = |s: f64| ta + s * (tb - ta);
    // Where the generator segment has length zero.
    let (e0, e1) = (
        elevate_scalar(u0.coefficients(), d),
        elevate_scalar(u1.coefficients(), d),
    );
    let gap: Vec<f64> = e1.iter().zip(&e0).map(|(x, y)| x - y).collect();
    let scale = e0.iter().chain(&e1).fold(0.0_f64, |m, x| m.max(x.abs()));
    let mut roots = Vec::new();
    if !bernstein_roots(&gap, 0.0, 1.0, scale, &mut roots) {
        return Err(Error::TrimCurvesMeet { t: ta });
    }
    if let Some(s) = first(&roots) {
        return Err(Error::TrimCurvesMeet { t: to_t(s) });
    }
    let (a, b) = (patch.column_curve(0)?, patch.column_curve(1)?);
    let mut spans: Vec<(f64, f64, Vec<DVec4>)> = Vec::new();
    a.visit_bezier_pieces(&mut |lo, hi, piece| spans.push((lo, hi, piece.to_vec())));
    let mut b_pieces: Vec<Vec<DVec4>> = Vec::new();
    b.visit_bezier_pieces(&mut |_, _, piece| b_pieces.push(piece.to_vec()));
    // The Bernstein pieces of T₀ and T₁ of degree N, span by span.
    let mut pieces: [Vec<Vec<DVec4>>; 2] = [Vec::new(), Vec::new()];
    for ((lo, hi, pa), pb) in spans.iter().zip(&b_pieces) {
        let (s0, s1) = ((lo - ta) / (tb - ta), (hi - ta) / (tb - ta));
        let mut row = [Vec::new(), Vec::new()];
        for ((f, curve), out) in [(u0, TrimCurve::Lower), (u1, TrimCurve::Upper)]
            .into_iter()
            .zip(&mut row)
        {
            let c = restrict(f.coefficients(), s0, s1);
            let one_minus: Vec<f64> = c.iter().map(|x| 1.0 - x).collect();
            let sum: Vec<DVec4> = product(&one_minus, pa)
                .iter()
                .zip(product(&c, pb))
                .map(|(x, y)| *x + y)
                .collect();
            *out = elevate_vectors(&sum, n);
            let w: Vec<f64> = out.iter().map(|v| v.w).collect();
            let size = out.iter().map(|v| v.length()).fold(0.0_f64, f64::max);
            let mut roots = Vec::new();
            if !bernstein_roots(&w, *lo, *hi, size, &mut roots) {
                return Err(Error::TrimCurveAtInfinity { t: *lo, curve });
            }
            if let Some(t) = first(&roots) {
                return Err(Error::TrimCurveAtInfinity { t, curve });
            }
        }
        if row[0][0].w.signum() != row[1][0].w.signum() {
            return Err(Error::TrimSegmentAtInfinity { t: *lo });
        }
        let [r0, r1] = row;
        pieces[0].push(r0);
        pieces[1].push(r1);
    }
    let mut knots = vec![ta; n + 1];
    for (value, mu) in patch.knots_t().distinct() {
        if value > ta && value < tb {
            knots.extend(std::iter::repeat_n(value, d + mu));
        }
    }
    knots.extend(std::iter::repeat_n(tb, n + 1));
    let knots = KnotVector::new(n, knots)?;
    let [c0, c1] = pieces.map(|row| {
        if row.len() == 1 {
            // One span: the Bernstein coefficients are the control vectors.
            Ok(row.into_iter().next().unwrap_or_default())
        } else {
            let raw: Vec<&[DVec4]> = row.iter().map(Vec::as_slice).collect();
            crate::curve::assemble_pieces(&knots, &raw)
        }
    });
    let net = c0?.into_iter().zip(c1?).map(|(x, y)| vec![x, y]).collect();
    RationalSurface::new(knots, KnotVector::bezier(1)?, net)
}

/// The Bernstein coefficients of f restricted to [s₀, s₁] and
/// reparametrized over [0, 1]: cᵢ′ = f[s₀ ⋯ s₀, s₁ ⋯ s₁] (blossom, i
/// arguments s₁). Exact for [s₀, s₁] = [0, 1].
fn restrict(c: &[f64], s0: f64, s1: f64) -> Vec<f64> {
    let d = c.len() - 1;
    (0..=d)
        .map(|i| {
            let mut b = c.to_vec();
            for r in 1..=d {
                let s = if r <= d - i { s0 } else { s1 };
                for k in 0..=d - r {
                    b[k] = (1.0 - s) * b[k] + s * b[k + 1];
                }
            }
            b[0]
        })
        .collect()
}

fn first(roots: &[f64]) -> Option<f64> {
    roots
        .iter()
        .copied()
        .filter(|t| t.is_finite())
        .min_by(f64::total_cmp)
}

/// Degree elevation of scalar Bernstein coefficients to degree `n`.
fn elevate_scalar(c: &[f64], n: usize) -> Vec<f64> {
    let v: Vec<DVec4> = c.iter().map(|&x| DVec4::new(x, 0.0, 0.0, 0.0)).collect();
    elevate_vectors(&v, n).iter().map(|v| v.x).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ToTensorProduct;
    use crate::{DualBSpline, DualBezier, Plane, PlaneCurve, Point};

    fn patch() -> (DualBezier, RationalSurface) {
        let u = DualBezier::new(vec![
            DVec4::new(1.0, 0.0, 0.2, -1.0),
            DVec4::new(0.3, 1.0, 0.0, -1.0),
            DVec4::new(-1.0, 0.1, 0.4, -1.0),
            DVec4::new(-0.3, -1.0, 0.5, -1.2),
        ])
        .unwrap();
        let beta = Plane::from_equation(0.0, 0.0, 1.0, -0.5).unwrap();
        let s = u.to_tensor_product(Plane::XY, beta).unwrap();
        (u, s)
    }

    #[test]
    fn identity_trim_gives_the_elevated_net() {
        let (_, s) = patch();
        let zero = ScalarBezier::new(vec![0.0, 0.0]).unwrap();
        let one = ScalarBezier::constant(1.0).unwrap();
        let t = trimmed_patch(&s, &zero, &one).unwrap();
        assert_eq!(t.degrees(), (5, 1));
        let a = elevate_vectors(s.column(0).unwrap(), 5);
        let b = elevate_vectors(s.column(1).unwrap(), 5);
        for (x, y) in t.column(0).unwrap().iter().zip(&a) {
            assert!((*x - *y).length() <= 1e-15 * y.length().max(1.0));
        }
        for (x, y) in t.column(1).unwrap().iter().zip(&b) {
            assert!((*x - *y).length() <= 1e-15 * y.length().max(1.0));
        }
    }

    #[test]
    fn trim_points_lie_on_the_tangent_planes() {
        let (u, s) = patch();
        let u0 = ScalarBezier::new(vec![-0.2, 0.5, 0.1]).unwrap();
        let u1 = ScalarBezier::new(vec![1.1, 0.7]).unwrap();
        let t = trimmed_patch(&s, &u0, &u1).unwrap();
        for k in 0..=10 {
            let tt = k as f64 / 10.0;
            for v in [0.0, 0.4, 1.0] {
                let x = Point::from_homogeneous(t.eval_homogeneous(tt, v).unwrap()).unwrap();
                assert!(u.eval(tt).unwrap().contains(x));
                assert!(u.generator(tt).unwrap().contains(x));
            }
        }
        assert!(t.developability_defect().unwrap() < 1e-12);
    }

    #[test]
    fn bezier_net_is_the_bernstein_product() {
        // The one-span case is the plain product, elevated (bit for bit).
        let (_, s) = patch();
        let u0 = ScalarBezier::new(vec![-0.2, 0.5, 0.1]).unwrap();
        let u1 = ScalarBezier::new(vec![1.1, 0.7]).unwrap();
        let t = trimmed_patch(&s, &u0, &u1).unwrap();
        let n = s.degrees().0 + 2;
        assert_eq!(*t.knots_t(), KnotVector::bezier(n).unwrap());
        let (a, b) = (s.column(0).unwrap(), s.column(1).unwrap());
        for (j, f) in [&u0, &u1].into_iter().enumerate() {
            let one_minus: Vec<f64> = f.coefficients().iter().map(|c| 1.0 - c).collect();
            let sum: Vec<DVec4> = product(&one_minus, a)
                .iter()
                .zip(product(f.coefficients(), b))
                .map(|(x, y)| *x + y)
                .collect();
            assert_eq!(t.column(j).unwrap(), elevate_vectors(&sum, n).as_slice());
        }
    }

    #[test]
    fn restriction_is_the_polynomial_on_the_subinterval() {
        let c = [0.3, -1.0, 2.0, 0.5];
        let f = ScalarBezier::new(c.to_vec()).unwrap();
        assert_eq!(restrict(&c, 0.0, 1.0), c.to_vec());
        let g = ScalarBezier::new(restrict(&c, 0.25, 0.7)).unwrap();
        for k in 0..=10 {
            let s = k as f64 / 10.0;
            let x = f.eval(0.25 + s * 0.45).unwrap();
            assert!((g.eval(s).unwrap() - x).abs() < 1e-15 * 4.0);
        }
    }

    fn bspline_patch() -> (DualBSpline, RationalSurface) {
        let knots = KnotVector::new(
            3,
            vec![-1.0, -1.0, -1.0, -1.0, 0.0, 0.5, 0.5, 2.0, 2.0, 2.0, 2.0],
        )
        .unwrap();
        let u = DualBSpline::new(
            knots,
            vec![
                DVec4::new(1.0, 0.0, 0.2, -1.0),
                DVec4::new(0.3, 1.0, 0.0, -1.0),
                DVec4::new(-1.0, 0.1, 0.4, -1.0),
                DVec4::new(-0.3, -1.0, 0.5, -1.2),
                DVec4::new(0.6, -0.9, 0.3, -1.1),
                DVec4::new(1.0, 0.2, 0.1, -1.0),
                DVec4::new(0.5, 1.0, 0.3, -0.9),
            ],
        )
        .unwrap();
        let beta = Plane::from_equation(0.0, 0.0, 1.0, -0.5).unwrap();
        let s = u.to_tensor_product(Plane::XY, beta).unwrap();
        (u, s)
    }

    #[test]
    fn bspline_trim_adds_the_trim_degree_to_every_knot() {
        let (u, s) = bspline_patch();
        let p = s.degrees().0;
        let u0 = ScalarBezier::new(vec![0.1, -0.2, 0.3]).unwrap();
        let u1 = ScalarBezier::new(vec![0.9, 1.2]).unwrap();
        let t = trimmed_patch(&s, &u0, &u1).unwrap();
        assert_eq!(t.degrees(), (p + 2, 1));
        assert_eq!(t.domain_t(), s.domain_t());
        for (value, mu) in s.knots_t().distinct() {
            if value > -1.0 && value < 2.0 {
                assert_eq!(t.knots_t().multiplicity(value), mu + 2);
            }
        }
        let scale = s.net().iter().map(|v| v.length()).fold(0.0, f64::max);
        let (ra, rb) = (s.column_curve(0).unwrap(), s.column_curve(1).unwrap());
        // S(t, u) for any real u (the surface evaluates u ∈ [0, 1] only).
        let compose = |t: f64, u: f64| {
            (1.0 - u) * ra.eval_homogeneous(t).unwrap() + u * rb.eval_homogeneous(t).unwrap()
        };
        for k in 0..=30 {
            let tt = -1.0 + 3.0 * k as f64 / 30.0;
            let s_of = (tt + 1.0) / 3.0;
            for (v, f) in [(0.0, &u0), (1.0, &u1)] {
                let x = t.eval_homogeneous(tt, v).unwrap();
                let y = compose(tt, f.eval(s_of).unwrap());
                assert!((x - y).length() <= 1e-14 * scale, "{tt}: {x} vs {y}");
            }
            let x = Point::from_homogeneous(t.eval_homogeneous(tt, 0.3).unwrap()).unwrap();
            assert!(u.eval(tt).unwrap().contains(x));
            assert!(u.generator(tt).unwrap().contains(x));
        }
        assert!(t.developability_defect().unwrap() < 1e-13);
        // The identity trim is the same surface.
        let id = trimmed_patch(
            &s,
            &ScalarBezier::constant(0.0).unwrap(),
            &ScalarBezier::constant(1.0).unwrap(),
        )
        .unwrap();
        assert_eq!(id.knots_t(), s.knots_t());
        for (x, y) in id.net().iter().zip(s.net()) {
            assert!((*x - *y).length() <= 1e-14 * scale);
        }
    }

    #[test]
    fn errors() {
        let (_, s) = patch();
        let a = ScalarBezier::new(vec![0.2, 0.8]).unwrap();
        let b = ScalarBezier::new(vec![0.8, 0.2]).unwrap();
        assert!(matches!(
            trimmed_patch(&s, &a, &b),
            Err(Error::TrimCurvesMeet { t }) if (t - 0.5).abs() < 1e-12
        ));
        assert!(matches!(
            trimmed_patch(&s, &a, &a),
            Err(Error::TrimCurvesMeet { t: 0.0 })
        ));
        assert!(matches!(
            trimmed_patch(&s.transposed(), &a, &b),
            Err(Error::NotRuled { .. })
        ));
        assert!(ScalarBezier::new(vec![]).is_err());
        assert!(ScalarBezier::new(vec![0.0; MAX_DEGREE + 2]).is_err());
    }
}
