//! The blossom of a planar section of a developable, computed directly
//! from the blossom of its dual form ([Pottmann & Farin 1995], Remark 5.2,
//! eq. 13).
//!
//! [Pottmann & Farin 1995]: https://doi.org/10.1016/0167-8396(94)00031-M

use glam::DVec4;

use crate::curve::{binomial, check_blossom_arguments, penultimate_polar, span_of_arguments};
use crate::projective::wedge_vectors;
use crate::{Error, MAX_DEGREE, Plane, PlaneCurve};

/// The largest degree m of the dual curve for which
/// [`section_blossom`] sums eq. 13 (C(2m − 2, m − 1) = 3432 terms at m = 8).
pub const SECTION_BLOSSOM_MAX_DEGREE: usize = 8;

/// The blossom P(x₁, …, x_{2m−2}) of the section C = U ∩ γ of a
/// developable U (a dual Bézier or B-spline curve of degree m) with a
/// plane γ, from the dual blossom P* alone (Remark 5.2, eq. 13):
///
/// ```text
/// P(x₁, …, x_{2m−2}) = 1/(h·C(2m−2, m−1)) · Σ_I P*_l(x_{i₁}, …, x_{i_{m−1}}) ∧ P*_r(x_{i_m}, …, x_{i_{2m−2}}) ∧ γ
/// P*_l(y) = P*(y₁, …, y_{m−1}, u_k),   P*_r(y) = P*(y₁, …, y_{m−1}, u_{k+1})
/// ```
///
/// summed over the C(2m − 2, m − 1) partitions I of {1, …, 2m − 2} into
/// two sets of m − 1 indices: `P*_l`, `P*_r` are the two planes of the
/// penultimate polar step on the span [`u_k`, `u_{k+1}`] (for a Bézier curve
/// P*(…, 0) and P*(…, 1)), and h = `u_{k+1}` − `u_k` (1 for Bézier). The
/// product `P*_l(y) ∧ P*_r(z) ∧ γ` is multi-affine and on the diagonal
/// equals `U_l(t) ∧ U_r(t) ∧ γ`, the section point (eq. 9–11); the sum
/// symmetrizes it. The span is chosen as by
/// [`CurveForm::blossom`](crate::CurveForm::blossom): the one containing
/// the midpoint of the arguments, clamped to the domain; the section has
/// the same spans. The factors 1/h and 1/C(2m−2, m−1) make the result the
/// blossom of [`PlaneCurve::section`] itself, up to its sign (the section
/// flips all signs for positive weights) and, for control vectors beyond
/// 1e±100, its common rescaling.
///
/// Errors: degree m < 2 or m > [`SECTION_BLOSSOM_MAX_DEGREE`]
/// ([`Error::Degree`]), not exactly 2m − 2 arguments ([`Error::Count`]),
/// a non-finite argument ([`Error::InvalidArgument`]) or value
/// ([`Error::NonFinite`]).
///
/// ```
/// use developable::prelude::*;
/// use developable::section_blossom;
/// use glam::DVec4;
/// let u = DualBezier::new(vec![DVec4::new(1.0, 0.0, 0.2, -1.0), DVec4::new(0.3, 1.0, 0.0, -1.0),
///     DVec4::new(-1.0, 0.1, 0.4, -1.0), DVec4::new(-0.3, -1.0, 0.5, -1.2)]).unwrap();
/// let gamma = Plane::XY;
/// let c = u.section(gamma).unwrap();
/// // The Bézier points of the section are the blossom at (0^{4−k}, 1^k) …
/// let p = section_blossom(&u, gamma, &[0.0, 0.0, 1.0, 1.0]).unwrap();
/// assert!((p.abs() - c.control_vectors()[2].abs()).length() < 1e-15);
/// // … and the diagonal is the section curve, a curve in γ.
/// let x = section_blossom(&u, gamma, &[0.3; 4]).unwrap();
/// assert!((x.abs() - c.eval_homogeneous(0.3).unwrap().abs()).length() < 1e-15);
/// assert!(gamma.homogeneous().dot(x).abs() < 1e-15);
/// ```
pub fn section_blossom<C: PlaneCurve>(
    curve: &C,
    gamma: Plane,
    args: &[f64],
) -> Result<DVec4, Error> {
    let m = curve.degree();
    if !(2..=SECTION_BLOSSOM_MAX_DEGREE.min(MAX_DEGREE)).contains(&m) {
        return Err(Error::Degree {
            min: 2,
            max: SECTION_BLOSSOM_MAX_DEGREE,
            found: m,
        });
    }
    let n = 2 * m - 2;
    check_blossom_arguments(n, args)?;
    let g = gamma.homogeneous();
    let knots = curve.knot_vector();
    let control = curve.control_vectors();
    let span = span_of_arguments(&knots, args);
    let mut sum = DVec4::ZERO;
    let (mut left, mut right) = ([0.0; MAX_DEGREE], [0.0; MAX_DEGREE]);
    // Every subset of m − 1 of the n ≤ 14 indices goes to P*_l, the rest to P*_r.
    for mask in 0u32..(1u32 << n) {
        if mask.count_ones() as usize != m - 1 {
            continue;
        }
        let (mut nl, mut nr) = (0, 0);
        for (i, &x) in args.iter().enumerate() {
            if mask & (1 << i) != 0 {
                left[nl] = x;
                nl += 1;
            } else {
                right[nr] = x;
                nr += 1;
            }
        }
        let [l, _] = penultimate_polar(&knots, control, span, &left[..m - 1]);
        let [_, r] = penultimate_polar(&knots, control, span, &right[..m - 1]);
        sum += wedge_vectors(l, r, g);
    }
    let u = knots.knots();
    let h = u[span + 1] - u[span];
    let v = sum / (binomial(n, m - 1) * h);
    crate::error::check_finite(v, 0)?;
    Ok(v)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{CurveForm, DualBSpline, DualBezier, KnotVector, RationalCurve};

    #[test]
    fn a_quadratic_section_blossom_is_the_symmetrized_pair() {
        // m = 2: P(x, y) = ½(P*(x, 0) ∧ P*(y, 1) + P*(y, 0) ∧ P*(x, 1)) ∧ γ.
        let u = DualBezier::new(vec![
            DVec4::new(1.0, 0.0, 0.2, -1.0),
            DVec4::new(0.3, 1.0, 0.0, -1.0),
            DVec4::new(-1.0, 0.1, 0.4, -1.0),
        ])
        .unwrap();
        let g = Plane::XY;
        let b = |a: f64, c: f64| u.blossom(&[a, c]).unwrap();
        let (x, y) = (0.3, -0.8);
        let expected = 0.5
            * (wedge_vectors(b(x, 0.0), b(y, 1.0), g.homogeneous())
                + wedge_vectors(b(y, 0.0), b(x, 1.0), g.homogeneous()));
        let p = section_blossom(&u, g, &[x, y]).unwrap();
        assert!((p - expected).length() <= 1e-15 * expected.length());
    }

    #[test]
    fn b_spline_spans_give_the_section_control_vectors() {
        let knots = KnotVector::new(2, vec![0., 0., 0., 1., 3., 3., 3.]).unwrap();
        let u = DualBSpline::new(
            knots,
            vec![
                DVec4::new(1.0, 0.0, 0.2, -1.0),
                DVec4::new(0.3, 1.0, 0.0, -1.0),
                DVec4::new(-1.0, 0.1, 0.4, -1.0),
                DVec4::new(-0.3, -1.0, 0.5, -1.2),
            ],
        )
        .unwrap();
        let c = u.section(Plane::XY).unwrap();
        let v = c.knots().knots().to_vec();
        let sign = c.control_vectors()[0].dot(section_blossom(&u, Plane::XY, &v[1..3]).unwrap());
        let sign = sign.signum();
        for (i, d) in c.control_vectors().iter().enumerate() {
            let p = section_blossom(&u, Plane::XY, &v[i + 1..i + 3]).unwrap();
            assert!((sign * p - *d).length() <= 1e-14 * d.length(), "D{i}");
        }
    }

    #[test]
    fn degrees_and_arguments_are_checked() {
        let pencil = DualBezier::new(vec![DVec4::X, DVec4::Y]).unwrap();
        assert!(matches!(
            section_blossom(&pencil, Plane::XY, &[]),
            Err(Error::Degree { .. })
        ));
        let u = DualBezier::new(vec![DVec4::X, DVec4::Y, DVec4::Z]).unwrap();
        assert!(matches!(
            section_blossom(&u, Plane::XY, &[0.5]),
            Err(Error::Count { .. })
        ));
        assert!(matches!(
            section_blossom(&u, Plane::XY, &[0.5, f64::INFINITY]),
            Err(Error::InvalidArgument { .. })
        ));
        assert_eq!(u.knot_vector().degree(), 2);
    }
}
