//! The point form of a developable: the patch of a dual Bézier or B-spline
//! curve between two reference planes as a rational tensor-product surface
//! of degree (2m − 2, 1) ([Pottmann & Farin 1995], §5, eq. 9–12;
//! [notes](crate::math) §4). The net is computed in the developable layer
//! (sections, base points, infinity, cuspidal edges); this file wraps it
//! into a [`RationalSurface`].
//!
//! [Pottmann & Farin 1995]: https://doi.org/10.1016/0167-8396(94)00031-M

use super::RationalSurface;
use crate::developable::PatchNet;
use crate::{Conversion, CurveForm, Error, KnotVector, Plane, PlaneCurve};

/// The conversion of a developable in dual form (any [`PlaneCurve`]:
/// Bézier or B-spline) into the rational tensor-product point form CAD
/// systems read (implemented for every curve of planes; in the prelude).
///
/// ```
/// use developable::prelude::*;
/// use glam::DVec4;
/// let u = DualBezier::new(vec![DVec4::new(1.0, 0.0, 0.2, -1.0), DVec4::new(0.3, 1.0, 0.0, -1.0),
///     DVec4::new(-1.0, 0.1, 0.4, -1.0)]).unwrap();
/// let beta = Plane::from_equation(0.0, 0.0, 1.0, -0.5).unwrap();
/// let s = u.to_tensor_product(Plane::XY, beta).unwrap();
/// assert!(s.developability_defect().unwrap() < 1e-13);
/// ```
pub trait ToTensorProduct: PlaneCurve {
    /// The developable patch between two reference planes α and β as a
    /// rational tensor-product surface of degree (2m − 2, 1) (eq. 12): row
    /// u = 0 is the section with α, row u = 1 the section with β
    /// ([`PlaneCurve::section`](crate::PlaneCurve::section), eq. 11), so the lines t = const are the
    /// generators:
    ///
    /// ```text
    /// S(t, u) = Σₖ Σⱼ N_k^{2m−2}(t)·B_j^1(u)·P_{k,j},   P_{k,0} = P_k(α),  P_{k,1} = λ·P_k(β)
    /// ```
    ///
    /// A dual Bézier curve gives a Bézier patch; a dual B-spline one NURBS
    /// surface, C^{m−μ−1} at a knot of multiplicity μ, which appears with
    /// multiplicity m − 1 + μ. It never uses the line of regression, so
    /// cones, cylinders and surfaces near them convert exactly. The sign of
    /// λ is chosen so that u ∈ [0, 1] spans the finite segment between α
    /// and β (the weights of both rows get the same sign), |λ| = 1.
    ///
    /// Errors: m < 2; α = β ([`Error::CoincidentReferencePlanes`]); a
    /// reference plane containing a generator
    /// ([`Error::ReferenceContainsGenerator`], both:
    /// [`Error::SharedGenerator`]; an undefined generator:
    /// [`Error::Degenerate`]); a section through infinity
    /// ([`Error::PatchAtInfinity`]); a knot of multiplicity m
    /// ([`Error::GeneratorJump`]); and a patch that contains part of the
    /// line of regression, where the surface has a cuspidal edge
    /// ([`Error::CuspidalEdge`] with the first such parameter interval; see
    /// [`PlaneCurve::cuspidal_intervals`](crate::PlaneCurve::cuspidal_intervals), and
    /// [`Conversion::allow_cuspidal_edge`] to convert it anyway).
    ///
    /// ```
    /// use developable::prelude::*;
    /// use glam::DVec4;
    /// let u = DualBezier::new(vec![DVec4::new(1.0, 0.0, 0.2, -1.0), DVec4::new(0.3, 1.0, 0.0, -1.0),
    ///     DVec4::new(-1.0, 0.1, 0.4, -1.0), DVec4::new(-0.3, -1.0, 0.5, -1.2)]).unwrap();
    /// let beta = Plane::from_equation(0.0, 0.0, 1.0, -0.5).unwrap(); // z = 0.5
    /// let s = u.to_tensor_product(Plane::XY, beta).unwrap();
    /// assert_eq!(s.degrees(), (4, 1));
    /// let x = Point::from_homogeneous(s.eval_homogeneous(0.3, 0.6).unwrap()).unwrap();
    /// assert!(u.eval(0.3).unwrap().contains(x) && u.generator(0.3).unwrap().contains(x));
    /// ```
    fn to_tensor_product(&self, alpha: Plane, beta: Plane) -> Result<RationalSurface, Error> {
        from_net(crate::developable::patch_net(
            self,
            alpha,
            beta,
            &Conversion::default(),
        )?)
    }

    /// [`ToTensorProduct::to_tensor_product`] with options: the ratio λ > 0 of
    /// the β row (the paper's remark after eq. 12: it only
    /// reparameterizes the generators, u ↦ λu/((1 − u) + λu)), and whether
    /// a patch with a cuspidal edge is converted.
    ///
    /// ```
    /// use developable::prelude::*;
    /// use glam::DVec4;
    /// let u = DualBezier::new(vec![DVec4::new(1.0, 0.0, 0.2, -1.0), DVec4::new(0.3, 1.0, 0.0, -1.0),
    ///     DVec4::new(-1.0, 0.1, 0.4, -1.0)]).unwrap();
    /// let beta = Plane::from_equation(0.0, 0.0, 1.0, -0.5).unwrap();
    /// let three = Conversion { ratio: 3.0, ..Conversion::default() };
    /// let (a, b) = (u.to_tensor_product(Plane::XY, beta).unwrap(),
    ///     u.to_tensor_product_with(Plane::XY, beta, &three).unwrap());
    /// // Same generator, other point on it: u = ¼ with λ = 3 is u = ½ with λ = 1.
    /// let (p, q) = (a.point(0.4, 0.5).unwrap(), b.point(0.4, 0.25).unwrap());
    /// assert!((p - q).length() < 1e-14);
    /// let bad = Conversion { ratio: -1.0, ..Conversion::default() };
    /// assert!(u.to_tensor_product_with(Plane::XY, beta, &bad).is_err());
    /// ```
    fn to_tensor_product_with(
        &self,
        alpha: Plane,
        beta: Plane,
        options: &Conversion,
    ) -> Result<RationalSurface, Error> {
        from_net(crate::developable::patch_net(self, alpha, beta, options)?)
    }
}

impl<C: CurveForm<Element = Plane>> ToTensorProduct for C {}

/// The (2m − 2, 1) surface of a patch net (linear in u).
fn from_net(p: PatchNet) -> Result<RationalSurface, Error> {
    RationalSurface::new(p.knots, KnotVector::bezier(1)?, p.net)
}

#[cfg(test)]
mod tests {
    use glam::DVec4;

    use super::*;
    use crate::{DualBSpline, DualBezier};

    fn x_plane(x: f64) -> Plane {
        Plane::from_equation(1.0, 0.0, 0.0, -x).unwrap()
    }

    #[test]
    fn cuspidal_intervals_of_the_tangent_surface_of_the_twisted_cubic() {
        let u = crate::fixtures::twisted_cubic_planes();
        // Every generator crosses x = t between x = −1 and x = 2.
        assert_eq!(
            u.cuspidal_intervals(x_plane(-1.0), x_plane(2.0)).unwrap(),
            [(0.0, 1.0)]
        );
        // Beyond x = 1 on both planes: one sheet, no edge.
        assert!(
            u.cuspidal_intervals(x_plane(1.2), x_plane(2.0))
                .unwrap()
                .is_empty()
        );
        assert!(u.to_tensor_product(x_plane(1.2), x_plane(2.0)).is_ok());
        // Between x = 0.5 and x = 2 the edge is inside for t ∈ (0.5, 1].
        let i = u.cuspidal_intervals(x_plane(0.5), x_plane(2.0)).unwrap();
        assert_eq!(i.len(), 1);
        assert!((i[0].0 - 0.5).abs() < 1e-12 && i[0].1 == 1.0, "{i:?}");
        // The same as a B-spline, split at t = 0.25: the intervals join.
        let b = DualBSpline::from_bezier(&u).insert_knot(0.25).unwrap();
        let j = b.cuspidal_intervals(x_plane(-1.0), x_plane(2.0)).unwrap();
        assert_eq!(j, [(0.0, 1.0)]);
        // The conversion refuses it by default and names the interval.
        assert_eq!(
            u.to_tensor_product(x_plane(0.5), x_plane(2.0)).unwrap_err(),
            Error::CuspidalEdge {
                start: i[0].0,
                end: 1.0
            }
        );
        let folded = Conversion {
            allow_cuspidal_edge: true,
            ..Conversion::default()
        };
        assert!(
            u.to_tensor_product_with(x_plane(0.5), x_plane(2.0), &folded)
                .is_ok()
        );
    }

    #[test]
    fn a_cone_has_an_edge_in_the_patch_only_across_its_vertex() {
        // Tangent planes of x² + y² = z² (vertex at the origin).
        let cone = DualBezier::new(vec![
            DVec4::new(1.0, 0.0, -1.0, 0.0),
            DVec4::new(0.0, 1.0, 0.0, 0.0),
            DVec4::new(-1.0, 0.0, -1.0, 0.0),
        ])
        .unwrap();
        let z = |c: f64| Plane::from_equation(0.0, 0.0, 1.0, -c).unwrap();
        assert!(cone.cuspidal_intervals(z(1.0), z(2.0)).unwrap().is_empty());
        assert_eq!(
            cone.cuspidal_intervals(z(-1.0), z(2.0)).unwrap(),
            [(0.0, 1.0)]
        );
        // A cylinder's edge is at infinity: never in a finite patch.
        let cylinder = DualBezier::new(vec![
            DVec4::new(1.0, 0.0, 0.0, -1.0),
            DVec4::new(1.0, 1.0, 0.0, -1.0),
            DVec4::new(0.0, 1.0, 0.0, -1.0),
        ])
        .unwrap();
        assert!(
            cylinder
                .cuspidal_intervals(z(-1.0), z(2.0))
                .unwrap()
                .is_empty()
        );
    }

    /// Review findings: the causes are named, not reported as zero vectors.
    #[test]
    fn degenerate_data_name_their_cause() {
        let z = |c: f64| Plane::from_equation(0.0, 0.0, 1.0, -c).unwrap();
        // Tangent planes of x² + y² = z²: the plane z = 0 passes through the vertex.
        let cone = DualBezier::new(vec![
            DVec4::new(1.0, 0.0, -1.0, 0.0),
            DVec4::new(0.0, 1.0, 0.0, 0.0),
            DVec4::new(-1.0, 0.0, -1.0, 0.0),
        ])
        .unwrap();
        assert_eq!(
            cone.to_tensor_product(Plane::XY, z(1.0)),
            Err(Error::PlaneThroughVertex {
                plane: crate::ReferencePlane::Alpha
            })
        );
        assert_eq!(
            cone.section(Plane::XY),
            Err(Error::PlaneThroughVertex {
                plane: crate::ReferencePlane::Section
            })
        );
        // Equal first control planes: control elements 0 and 1 coincide.
        let p = DVec4::new(1.0, 0.0, 0.2, -1.0);
        let u = DualBezier::new(vec![p, p, DVec4::new(-1.0, 0.1, 0.4, -1.0), DVec4::Z]).unwrap();
        assert_eq!(
            u.to_tensor_product(Plane::XY, z(0.5)),
            Err(Error::CoincidentElements { index: 0 })
        );
        assert_eq!(
            u.section(z(0.5)),
            Err(Error::CoincidentElements { index: 0 })
        );
        assert_eq!(
            u.line_of_regression(),
            Err(Error::CoincidentElements { index: 0 })
        );
    }
}
