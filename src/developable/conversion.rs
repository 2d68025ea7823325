//! Conversion of a dual Bézier or B-spline developable into the rational
//! tensor-product form of degree (2m − 2, 1) ([Pottmann & Farin 1995], §5,
//! eq. 9–12; `MATH.md` §4).
//!
//! [Pottmann & Farin 1995]: https://doi.org/10.1016/0167-8396(94)00031-M

use glam::DVec4;

use super::products::{common_scale, join_spans_raw, section_vectors};
use crate::curve::bernstein_roots;
use crate::{
    DualBSpline, DualBezier, Element, Error, KnotVector, Plane, RationalCurve, RationalSurface,
};

/// Relative size below which a row vector at a root of its weight counts
/// as zero (a base point rather than a point at infinity). The weight's
/// root is found to a few ulps and the row passes through zero linearly,
/// so a base point leaves ‖C(t*)‖ ≈ 1e-16·scale; a true point at infinity
/// leaves a value of the order of the scale.
const BASE_POINT_TOLERANCE: f64 = 1e-9;

/// Two raw rows over their knot vector, with the per-span Bézier points
/// (span, vectors) of each row for the root search.
struct Rows {
    knots: KnotVector,
    rows: [Vec<DVec4>; 2],
    pieces: [Vec<(f64, f64, Vec<DVec4>)>; 2],
}

fn check_inputs(m: usize, alpha: Plane, beta: Plane, ratio: f64) -> Result<(), Error> {
    super::products::check_product_degree(m, 2, 2)?;
    if !(ratio > 0.0 && ratio.is_finite()) {
        return Err(Error::InvalidArgument {
            what: "row ratio (must be positive and finite)",
            value: ratio,
        });
    }
    // Exact coincidence only (within rounding): the homogeneous angle of two
    // planes far from the origin is tiny even when they are far apart.
    if alpha.coincides_within(beta, crate::DEPENDENCE_TOLERANCE) {
        return Err(Error::CoincidentReferencePlanes);
    }
    Ok(())
}

/// The first parameter where a row's weight vanishes, and whether the
/// whole row vector vanishes there (a base point).
fn first_weight_root(pieces: &[(f64, f64, Vec<DVec4>)]) -> Option<(f64, bool)> {
    let scale = pieces
        .iter()
        .flat_map(|(_, _, v)| v.iter().map(|x| x.length()))
        .fold(0.0_f64, f64::max);
    let mut best: Option<(f64, bool)> = None;
    for (a, b, piece) in pieces {
        let w: Vec<f64> = piece.iter().map(|v| v.w).collect();
        let mut roots = Vec::new();
        if !bernstein_roots(&w, *a, *b, scale, &mut roots) {
            roots.push(*a); // the weight vanishes on the whole span
        }
        for t in roots {
            if best.is_some_and(|(t0, _)| t0 <= t) {
                continue;
            }
            let value = crate::curve::bezier_value(piece, (t - a) / (b - a));
            best = Some((t, value.length() <= BASE_POINT_TOLERANCE * scale));
        }
    }
    best
}

/// Checks base points and infinity, orients the rows so that u ∈ [0, 1]
/// runs through the finite segment between α and β, applies the ratio
/// and builds the surface.
fn finish(mut rows: Rows, ratio: f64) -> Result<RationalSurface, Error> {
    let roots = [
        first_weight_root(&rows.pieces[0]),
        first_weight_root(&rows.pieces[1]),
    ];
    if let (Some((ta, true)), Some((tb, true))) = (roots[0], roots[1])
        && (ta - tb).abs() <= 1e-9 * (rows.knots.domain().1 - rows.knots.domain().0)
    {
        return Err(Error::SharedGenerator { t: ta });
    }
    for (plane, root) in roots.iter().enumerate() {
        match *root {
            Some((t, true)) => return Err(Error::ReferenceContainsGenerator { t, plane }),
            Some((t, false)) => return Err(Error::PatchAtInfinity { t, plane }),
            None => {}
        }
    }
    // No root: each weight has one sign over the domain. Equal signs make
    // (1 − u)·w_α + u·w_β ≠ 0 for u ∈ [0, 1].
    // The weight at the start of the domain is the first Bézier weight.
    let (wa, wb) = (
        rows.pieces[0][0].2[0].w.signum(),
        rows.pieces[1][0].2[0].w.signum(),
    );
    // Same sign for both rows, and positive weights (what NURBS consumers expect).
    let (fa, fb) = (wa, if wa == wb { ratio * wa } else { -ratio * wa });
    for v in rows.rows[0].iter_mut() {
        *v *= fa;
    }
    for v in rows.rows[1].iter_mut() {
        *v *= fb;
    }
    let [a, b] = rows.rows;
    let net: Vec<Vec<DVec4>> = a.into_iter().zip(b).map(|(x, y)| vec![x, y]).collect();
    let knots_u = KnotVector::bezier(1)?;
    RationalSurface::try_new(rows.knots, knots_u, net)
}

impl DualBezier {
    /// The developable patch between two reference planes α and β as a
    /// rational tensor-product Bézier surface of degree (2m − 2, 1)
    /// (eq. 12): row u = 0 is the section with α, row u = 1 the section with
    /// β ([`DualBezier::section`], eq. 11), so the lines t = const are the
    /// generators:
    ///
    /// ```text
    /// S(t, u) = Σₖ Σⱼ B_k^{2m−2}(t)·B_j^1(u)·P_{k,j},   P_{k,0} = P_k(α),  P_{k,1} = λ·P_k(β)
    /// ```
    ///
    /// It never uses the line of regression, so cones, cylinders and
    /// surfaces near them convert exactly. The sign of λ is chosen so that
    /// u ∈ [0, 1] spans the finite segment between α and β (the weights of
    /// both rows get the same sign), |λ| = 1; see
    /// [`DualBezier::to_tensor_product_with_ratio`]. Errors: m < 2, α = β
    /// ([`Error::CoincidentReferencePlanes`]), a reference plane containing a
    /// generator ([`Error::ReferenceContainsGenerator`], both:
    /// [`Error::SharedGenerator`]), a section through infinity
    /// ([`Error::PatchAtInfinity`]), each with the first such parameter.
    ///
    /// ```
    /// use developable::{DualBezier, Plane, PlaneCurve, Point, RationalCurve};
    /// use glam::DVec4;
    /// let u = DualBezier::try_new(vec![DVec4::new(1.0, 0.0, 0.2, -1.0), DVec4::new(0.3, 1.0, 0.0, -1.0),
    ///     DVec4::new(-1.0, 0.1, 0.4, -1.0), DVec4::new(-0.3, -1.0, 0.5, -1.2)]).unwrap();
    /// let beta = Plane::from_equation(0.0, 0.0, 1.0, -0.5).unwrap(); // z = 0.5
    /// let s = u.to_tensor_product(Plane::XY, beta).unwrap();
    /// assert_eq!(s.degrees(), (4, 1));
    /// let x = Point::try_from_homogeneous(s.eval_homogeneous(0.3, 0.6).unwrap()).unwrap();
    /// assert!(u.eval(0.3).unwrap().contains(x) && u.generator(0.3).unwrap().contains(x));
    /// ```
    pub fn to_tensor_product(&self, alpha: Plane, beta: Plane) -> Result<RationalSurface, Error> {
        self.to_tensor_product_with_ratio(alpha, beta, 1.0)
    }

    /// [`DualBezier::to_tensor_product`] with the β row scaled by λ > 0
    /// (the paper's remark after eq. 12: the ratio of the two rows only
    /// reparameterizes the generators, u ↦ λu/((1 − u) + λu)).
    ///
    /// ```
    /// use developable::{DualBezier, Plane};
    /// use glam::DVec4;
    /// let u = DualBezier::try_new(vec![DVec4::new(1.0, 0.0, 0.2, -1.0), DVec4::new(0.3, 1.0, 0.0, -1.0),
    ///     DVec4::new(-1.0, 0.1, 0.4, -1.0)]).unwrap();
    /// let beta = Plane::from_equation(0.0, 0.0, 1.0, -0.5).unwrap();
    /// let (a, b) = (u.to_tensor_product(Plane::XY, beta).unwrap(),
    ///     u.to_tensor_product_with_ratio(Plane::XY, beta, 3.0).unwrap());
    /// // Same generator, other point on it: u = ¼ with λ = 3 is u = ½ with λ = 1.
    /// let (p, q) = (a.point(0.4, 0.5).unwrap(), b.point(0.4, 0.25).unwrap());
    /// assert!((p - q).length() < 1e-14);
    /// assert!(u.to_tensor_product_with_ratio(Plane::XY, beta, -1.0).is_err());
    /// ```
    pub fn to_tensor_product_with_ratio(
        &self,
        alpha: Plane,
        beta: Plane,
        ratio: f64,
    ) -> Result<RationalSurface, Error> {
        check_inputs(self.degree(), alpha, beta, ratio)?;
        let b = common_scale(self.control_vectors());
        let row = |g: Plane| section_vectors(&b, g.homogeneous());
        let (a_row, b_row) = (row(alpha), row(beta));
        let p = a_row.len() - 1;
        finish(
            Rows {
                knots: KnotVector::bezier(p)?,
                pieces: [
                    vec![(0.0, 1.0, a_row.clone())],
                    vec![(0.0, 1.0, b_row.clone())],
                ],
                rows: [a_row, b_row],
            },
            ratio,
        )
    }
}

impl DualBSpline {
    /// The developable between α and β as one NURBS surface of degree
    /// (2m − 2, 1): the rows are the sections with α and β
    /// ([`DualBSpline::section`]): C^{m−μ−1} at a knot of multiplicity μ,
    /// which appears with multiplicity m − 1 + μ; each span reproduces the
    /// Bézier conversion of the span (divided by the span length, `MATH.md`
    /// §4). Orientation, ratio and errors as for
    /// [`DualBezier::to_tensor_product`], plus [`Error::GeneratorJump`] for
    /// a knot of multiplicity m (see
    /// [`DualBSpline::split_at_generator_jumps`]).
    ///
    /// ```
    /// use developable::{DualBSpline, KnotVector, Plane, PlaneCurve, Point, RationalCurve};
    /// use glam::DVec4;
    /// let u = DualBSpline::try_new(KnotVector::clamped_uniform(3, 5).unwrap(), vec![
    ///     DVec4::new(1.0, 0.0, 0.2, -1.0), DVec4::new(0.3, 1.0, 0.0, -1.0),
    ///     DVec4::new(-1.0, 0.1, 0.4, -1.0), DVec4::new(-0.3, -1.0, 0.5, -1.2),
    ///     DVec4::new(0.5, -0.8, 0.3, -1.0)]).unwrap();
    /// let beta = Plane::from_equation(0.0, 0.0, 1.0, -0.5).unwrap();
    /// let s = u.to_tensor_product(Plane::XY, beta).unwrap();
    /// assert_eq!(s.knots_t().multiplicity(0.5), 3); // m − 1 + μ = 2 + 1
    /// let x = Point::try_from_homogeneous(s.eval_homogeneous(0.7, 0.4).unwrap()).unwrap();
    /// assert!(u.generator(0.7).unwrap().contains(x));
    /// ```
    pub fn to_tensor_product(&self, alpha: Plane, beta: Plane) -> Result<RationalSurface, Error> {
        self.to_tensor_product_with_ratio(alpha, beta, 1.0)
    }

    /// [`DualBSpline::to_tensor_product`] with the β row scaled by λ > 0
    /// (see [`DualBezier::to_tensor_product_with_ratio`]).
    ///
    /// ```
    /// use developable::{DualBSpline, KnotVector, Plane};
    /// use glam::DVec4;
    /// let u = DualBSpline::try_new(KnotVector::clamped_uniform(2, 4).unwrap(), vec![
    ///     DVec4::new(1.0, 0.0, 0.2, -1.0), DVec4::new(0.3, 1.0, 0.0, -1.0),
    ///     DVec4::new(-1.0, 0.1, 0.4, -1.0), DVec4::new(-0.2, -1.0, 0.3, -1.0)]).unwrap();
    /// let beta = Plane::from_equation(0.0, 0.0, 1.0, -0.5).unwrap();
    /// let s = u.to_tensor_product_with_ratio(Plane::XY, beta, 2.0).unwrap();
    /// assert!((s.point(0.6, 1.0).unwrap().z - 0.5).abs() < 1e-15); // row u = 1 lies in β
    /// ```
    pub fn to_tensor_product_with_ratio(
        &self,
        alpha: Plane,
        beta: Plane,
        ratio: f64,
    ) -> Result<RationalSurface, Error> {
        let m = self.degree();
        check_inputs(m, alpha, beta, ratio)?;
        self.check_generator_jumps()?;
        let join = |g: Plane| {
            let g = g.homogeneous();
            join_spans_raw(
                self,
                2 * m - 2,
                |mu| m - 1 + mu,
                1,
                |b| section_vectors(b, g),
            )
        };
        let (a, b) = (join(alpha)?, join(beta)?);
        finish(
            Rows {
                knots: a.knots,
                rows: [a.control, b.control],
                pieces: [a.pieces, b.pieces],
            },
            ratio,
        )
    }
}
