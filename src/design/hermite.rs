//! Geometric Hermite interpolation of developables of first order
//! ([Pottmann & Farin 1995], §5, Fig. 8; §6): one direct (2, 1) patch per
//! interval of a sequence of generators and tangent planes, joined into
//! one rational B-spline surface.
//!
//! [Pottmann & Farin 1995]: https://doi.org/10.1016/0167-8396(94)00031-M

use crate::design::direct::{HermiteEnd, direct_patch};
use crate::design::join::{checked_parameters, first_fold, join_patches};
use crate::{Counted, DirectPatchDefect, Error, Plane, RationalSurface};

/// The G¹ developable of degree (2, 1) through the first-order geometric
/// Hermite data (gₖ, τₖ), k = 0, …, N − 1, between the reference planes α
/// (row u = 0) and β (row u = 1) ([Pottmann & Farin 1995], §5, Fig. 8,
/// and the spline remark of §6): the [`direct_patch`] of every interval,
/// joined into ONE rational B-spline surface.
///
/// **Knots.** Parameters t₀ < t₁ < … < t_{N−1}: `params` when given
/// (finite, strictly increasing, one per datum), else tₖ = k/(N − 1) on
/// [0, 1]. The t-knot vector of degree 2 has every interior knot twice,
///
/// ```text
/// t₀ t₀ t₀  t₁ t₁  …  t_{N−2} t_{N−2}  t_{N−1} t_{N−1} t_{N−1}     (u: 0 0 1 1)
/// ```
///
/// so the span [tₖ, tₖ₊₁] is the Bézier patch of rows 2k, 2k + 1, 2k + 2
/// (affinely reparameterized), and the generator gₖ is the image of tₖ.
///
/// **Joining the nets.** The direct patch of interval k has rows
/// Pᵏ (in α) and Qᵏ (in β) with w(P₀ᵏ) = w(P₂ᵏ) = w(Q₀ᵏ) = 1 and
/// w(Q₂ᵏ) = c-dependent (see [`direct_patch`]). Its first column represents
/// the same points as the last column of patch k − 1, but the two columns
/// differ by the factors λₖ (α) and μₖ (β). One common factor per patch
/// does **not** suffice in general: λₖ = 1 while μₖ = w(Q₂ᵏ⁻¹)·σₖ₋₁ ≠ 1
/// (the direct patch normalizes both rows to weight 1 at its start, and
/// its Möbius factor c leaves the β row with an end weight ≠ 1; a Möbius
/// reparameterization in t scales both end vectors alike and cannot change
/// their ratio). The ratio is fixed by the Möbius reparameterization in u,
/// the β row times σₖ > 0 (X = (1 − u)·P + u·σₖQ is the same segment of
/// each generator, so the patch's point set is unchanged):
///
/// ```text
/// σ₀ = 1,   σₖ = σₖ₋₁·(Q₂ᵏ⁻¹·Q₀ᵏ)/(Q₀ᵏ·Q₀ᵏ)      (> 0: both weights positive)
/// row α of span k: P₁ᵏ, P₂ᵏ;   row β: σₖQ₁ᵏ, σₖQ₂ᵏ   (the shared column once)
/// ```
///
/// **Continuity.** The net is continuous, so the surface is C⁰ in t; it is
/// G¹: neighbouring spans share the generator gₖ and the tangent plane τₖ
/// along it (both are the direct patch's end data; where the two spans lie
/// on the same side of gₖ, a fold, the interval after it is refused with
/// [`DirectPatchDefect::Fold`]). It is **not C¹ in t in
/// general**: the knot tₖ has multiplicity 2 = degree, and C¹ would need
/// the shared vector Xₖ = xₖ·X₁ᵏ⁻¹ + yₖ·X₁ᵏ (Xₖ, X₁ᵏ⁻¹, X₁ᵏ are collinear
/// in both rows, on τₖ ∩ α and τₖ ∩ β) with xₖ : yₖ = hₖ : hₖ₋₁ and
/// xₖ + yₖ = 1 in BOTH rows at once. A t-Möbius factor per patch and the
/// span lengths hₖ can satisfy this for the α row alone, but the β row
/// then needs (x, y) of the β row to equal those of the α row, which holds
/// when neighbouring patches lie on one quadratic cone (their rows
/// correspond by a central projection, a linear map) and not for general
/// data; so the parameters are left as given.
///
/// **Errors**: [`Error::TooFew`] ([`Counted::HermiteData`]) for N < 2;
/// for `params`: [`Error::Count`] ([`Counted::HermiteParameters`]) unless
/// one per datum, [`Error::NonFinite`] (its index), [`Error::ParametersNotIncreasing`];
/// [`Error::HermiteInterval`] with the interval's index k (data k and
/// k + 1) and the [`direct_patch`] error as its cause (the first failing
/// interval); then the errors of [`KnotVector::new`](crate::KnotVector::new) (spans too short
/// relative to the range) and [`RationalSurface::new`] (a β factor σₖ
/// that over- or underflows on a very long chain).
///
/// **Tolerances**: those of [`direct_patch`]; the shared column is taken
/// from the earlier patch, the later one's first column agreeing with it
/// (after the factors) to rounding.
///
/// ```
/// use developable::prelude::*;
/// use developable::{hermite_g1, HermiteEnd};
/// use glam::DVec3;
/// // The cone x² + y² = z² between the planes x + z = 1 and x + z = 2,
/// // parallel to its tangent plane along φ = π: it is reproduced exactly.
/// let end = |phi: f64| {
///     let (c, s) = (phi.cos(), phi.sin());
///     let p = Point::from_cartesian(DVec3::new(c, s, 1.0)).unwrap();
///     HermiteEnd::new(Line::from_points(Point::ORIGIN, p).unwrap(),
///         Plane::from_equation(c, s, -1.0, 0.0).unwrap())
/// };
/// let data: Vec<HermiteEnd> = [-2.0, -0.7, 0.4, 1.8].into_iter().map(end).collect();
/// let alpha = Plane::from_equation(1.0, 0.0, 1.0, -1.0).unwrap();
/// let beta = Plane::from_equation(1.0, 0.0, 1.0, -2.0).unwrap();
/// let s = hermite_g1(alpha, beta, &data, None).unwrap();
/// assert_eq!((s.degrees(), s.control_counts()), ((2, 1), (7, 2)));
/// assert_eq!(s.knots_t().multiplicity(1.0 / 3.0), 2);
/// assert!(s.developability_defect().unwrap() < 1e-13);
/// for k in 0..=12 {
///     let p = s.point(k as f64 / 12.0, 0.3).unwrap();
///     assert!((p.x.hypot(p.y) - p.z).abs() < 1e-13 * p.z.abs().max(1.0));
/// }
/// assert!(hermite_g1(alpha, beta, &data[..1], None).is_err());
/// ```
///
/// [Pottmann & Farin 1995]: https://doi.org/10.1016/0167-8396(94)00031-M
pub fn hermite_g1(
    alpha: Plane,
    beta: Plane,
    data: &[HermiteEnd],
    params: Option<&[f64]>,
) -> Result<RationalSurface, Error> {
    let n = data.len();
    if n < 2 {
        return Err(Error::TooFew {
            what: Counted::HermiteData,
            min: 2,
            found: n,
        });
    }
    let ts = checked_parameters(params, n)?;
    let patches = data
        .windows(2)
        .enumerate()
        .map(|(k, pair)| {
            direct_patch(alpha, beta, pair[0], pair[1]).map_err(|e| Error::HermiteInterval {
                index: k,
                cause: Box::new(e),
            })
        })
        .collect::<Result<Vec<_>, Error>>()?;
    if let Some((index, cosine)) = first_fold(&patches)? {
        return Err(Error::HermiteInterval {
            index,
            cause: Box::new(Error::DirectPatch(DirectPatchDefect::Fold { cosine })),
        });
    }
    join_patches(&patches, &ts)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Index, Line, Point};
    use glam::DVec3;

    fn pl(a: f64, b: f64, c: f64, d: f64) -> Plane {
        Plane::from_equation(a, b, c, d).unwrap()
    }

    /// Tangent data of the cylinder x² + y² = 1 at φ.
    fn cylinder_end(phi: f64) -> HermiteEnd {
        let (c, s) = (phi.cos(), phi.sin());
        let p = |z| Point::from_cartesian(DVec3::new(c, s, z)).unwrap();
        HermiteEnd::new(
            Line::from_points(p(0.0), p(1.0)).unwrap(),
            pl(c, s, 0.0, -1.0),
        )
    }

    #[test]
    fn cylinder_chain_is_one_continuous_net() {
        let (alpha, beta) = (pl(0.0, 0.0, 1.0, 0.0), pl(1.0, 0.0, -2.0, 1.0));
        let data: Vec<HermiteEnd> = [-1.0, 0.0, 1.2, 2.0].map(cylinder_end).to_vec();
        let s = hermite_g1(alpha, beta, &data, Some(&[0.0, 1.0, 3.0, 4.0])).unwrap();
        assert_eq!(s.control_counts(), (7, 2));
        assert_eq!(s.domain_t(), (0.0, 4.0));
        for k in 0..=40 {
            for u in [0.0, 0.5, 1.0] {
                let p = s.point(0.1 * k as f64, u).unwrap();
                assert!((p.x.hypot(p.y) - 1.0).abs() < 1e-14);
            }
        }
        // A cylinder: β row = a parallel projection of the α row, factors 1.
        assert!(s.rows().iter().all(|r| (r[1].w - r[0].w).abs() < 1e-14));
    }

    /// Tangent line and osculating plane of the twisted cubic (t, t², t³).
    fn cubic_end(t: f64) -> HermiteEnd {
        let c = DVec3::new(t, t * t, t * t * t);
        let d = DVec3::new(1.0, 2.0 * t, 3.0 * t * t);
        let n = DVec3::new(3.0 * t * t, -3.0 * t, 1.0);
        let p = |x| Point::from_cartesian(x).unwrap();
        HermiteEnd::new(
            Line::from_points(p(c), p(c + d)).unwrap(),
            Plane::from_point_normal(c, n).unwrap(),
        )
    }

    #[test]
    fn columns_are_shared_with_the_beta_factor() {
        let (alpha, beta) = (cubic_end(-2.0).tangent_plane, cubic_end(-1.0).tangent_plane);
        let data: Vec<HermiteEnd> = [0.2, 0.45, 0.7, 0.9].map(cubic_end).to_vec();
        let s = hermite_g1(alpha, beta, &data, None).unwrap();
        assert!(s.developability_defect().unwrap() < 1e-13);
        // The direct patch's α end weight is 1 (standard form).
        let p = direct_patch(alpha, beta, data[0], data[1]).unwrap().rows();
        assert!((p[2][0].w - 1.0).abs() < 1e-14);
        // The joined net's column at t₁ is patch 0's last column, and patch 1's
        // first column times (1, σ₁).
        let q = direct_patch(alpha, beta, data[1], data[2]).unwrap().rows();
        let rows = s.rows();
        assert_eq!(rows[2], p[2]);
        let sigma = rows[2][1].w / q[0][1].w;
        assert!((rows[2][0] - q[0][0]).length() < 1e-14 * rows[2][0].length());
        assert!((rows[2][1] - sigma * q[0][1]).length() < 1e-14 * rows[2][1].length());
        assert!((rows[3][1] - sigma * q[1][1]).length() < 1e-14 * rows[3][1].length());
    }

    #[test]
    fn errors_are_named() {
        let (alpha, beta) = (pl(0.0, 0.0, 1.0, 0.0), pl(1.0, 0.0, -2.0, 1.0));
        let data: Vec<HermiteEnd> = [-1.0, 0.0, 1.0].map(cylinder_end).to_vec();
        let err = |d: &[HermiteEnd], p: Option<&[f64]>| hermite_g1(alpha, beta, d, p).unwrap_err();
        assert_eq!(
            err(&data[..1], None),
            Error::TooFew {
                what: Counted::HermiteData,
                min: 2,
                found: 1
            }
        );
        assert!(matches!(
            err(&data, Some(&[0.0, 1.0])),
            Error::Count {
                what: Counted::HermiteParameters,
                expected: 3,
                found: 2
            }
        ));
        assert!(matches!(
            err(&data, Some(&[0.0, f64::NAN, 1.0])),
            Error::NonFinite {
                at: Index::Element(1),
                ..
            }
        ));
        assert_eq!(
            err(&data, Some(&[0.0, 1.0, 1.0])),
            Error::ParametersNotIncreasing {
                index: 2,
                previous: 1.0,
                value: 1.0
            }
        );
        // Interval 1 repeats a datum: no conic segment there.
        let bad = [data[0], data[1], data[1]];
        let e = err(&bad, None);
        assert!(matches!(
            &e,
            Error::HermiteInterval { index: 1, cause }
                if matches!(**cause, Error::DirectPatch(DirectPatchDefect::NoConicSegment { .. }))
        ));
        assert!(e.to_string().contains("interval 1"));
    }

    #[test]
    fn data_that_turn_back_are_a_fold() {
        let (alpha, beta) = (pl(0.0, 0.0, 1.0, 0.0), pl(1.0, 0.0, -2.0, 1.0));
        // The third datum lies between the first two: the second interval
        // runs back over the first.
        let data: Vec<HermiteEnd> = [-1.0, 0.8, 0.0].map(cylinder_end).to_vec();
        let e = hermite_g1(alpha, beta, &data, None).unwrap_err();
        assert!(
            matches!(&e, Error::HermiteInterval { index: 1, cause }
                if matches!(**cause, Error::DirectPatch(DirectPatchDefect::Fold { cosine }) if cosine < -0.99)),
            "{e}"
        );
        let data: Vec<HermiteEnd> = [-1.0, 0.0, 0.8].map(cylinder_end).to_vec();
        assert!(hermite_g1(alpha, beta, &data, None).is_ok());
    }
}
