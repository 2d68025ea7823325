//! Orienting a sequence of control planes: choosing the sign of each
//! plane's vector ([Pottmann & Farin 1995], §4; [notes](crate::math) §3).
//!
//! A plane V and −V are the same plane, but as control vectors of a dual
//! curve U(t) = Σ Nᵢ(t)·Dᵢ the sign acts like a weight: flipping one Dᵢ
//! changes the developable, and with default frames
//! [`FrameChoice::Sum`](crate::FrameChoice::Sum) picks the other of the two
//! bisectors V̂ᵢ ± V̂ᵢ₊₁ of each leg touching it. [`orient_planes`] fixes the
//! signs by a rule before the frames are chosen.
//!
//! [Pottmann & Farin 1995]: https://doi.org/10.1016/0167-8396(94)00031-M

use glam::DVec4;

use crate::projective::rescaled;
use crate::{DEPENDENCE_TOLERANCE, Error, Plane, Point};

/// The rule by which [`orient_planes`] picks the sign of each plane.
///
/// ```
/// use developable::{Orientation, Plane, Point, orient_planes};
/// let down = Plane::from_equation(0.0, 0.0, -1.0, 0.0).unwrap(); // z = 0, normal −z
/// let above = Point::from_cartesian(glam::DVec3::Z).unwrap();
/// let [h] = orient_planes(&[down], Orientation::Toward(above)).unwrap()[..] else { panic!() };
/// assert_eq!(h, Plane::XY); // the normal now points to the point
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Orientation {
    /// Orient every plane so that the point lies on its positive side:
    ///
    /// ```text
    /// V·P > 0,   P taken with weight w ≥ 0 (negated when w < 0)
    /// ```
    ///
    /// For a finite point every signed distance
    /// ([`Plane::signed_distance`]) becomes positive; for a point at
    /// infinity (d, 0) every normal gets n·d > 0. A plane through the point
    /// (within [`INCIDENCE_TOLERANCE`](crate::INCIDENCE_TOLERANCE)) has no
    /// positive side: an error naming its index.
    ///
    /// ```
    /// use developable::{Orientation, Plane, Point, orient_planes};
    /// use glam::DVec3;
    /// let p = Point::from_cartesian(DVec3::new(1.0, 2.0, 3.0)).unwrap();
    /// let o = orient_planes(&[Plane::XY, Plane::YZ, Plane::ZX], Orientation::Toward(p)).unwrap();
    /// let d: Vec<f64> = o.iter().map(|h| h.signed_distance(p).unwrap()).collect();
    /// assert_eq!(d, vec![3.0, 1.0, 2.0]);
    /// ```
    Toward(Point),
    /// Keep the first plane as given and orient each next one like its
    /// (already oriented) predecessor: flip it when its unit normal
    /// n̂ = n/‖n‖ makes an obtuse angle with the predecessor's,
    ///
    /// ```text
    /// n̂ᵢ · n̂ᵢ₋₁ ≥ 0,   or, on a tie or at infinity,   V̂ᵢ · V̂ᵢ₋₁ ≥ 0   (V̂ = V/‖V‖)
    /// ```
    ///
    /// The ℝ⁴ dot product decides instead when either plane is the plane at
    /// infinity (no normal, [`Plane::is_at_infinity`]) or the normals are
    /// perpendicular (a tie: `|n̂ᵢ·n̂ᵢ₋₁| ≤` [`DEPENDENCE_TOLERANCE`], where
    /// the sign would be rounding); if that is a tie as well
    /// (`|V̂ᵢ·V̂ᵢ₋₁| ≤ τ`) the plane is kept as given.
    ///
    /// ```
    /// use developable::{Orientation, Plane, orient_planes};
    /// let pl = |a, b, d| Plane::from_equation(a, b, 0.0, d).unwrap();
    /// // Tangent planes of the cylinder x² + y² = 1, the middle one inside out.
    /// let planes = [pl(1.0, 0.0, -1.0), pl(-0.8, -0.6, 1.0), pl(0.6, 0.8, -1.0)];
    /// let o = orient_planes(&planes, Orientation::Continuing).unwrap();
    /// assert_eq!(o[1].homogeneous(), glam::DVec4::new(0.8, 0.6, 0.0, -1.0));
    /// assert!(o.windows(2).all(|w| w[0].normal().dot(w[1].normal()) > 0.0));
    /// ```
    Continuing,
}

/// The planes with their signs chosen by `how` (see [`Orientation`]):
/// each output vector is the input vector or its exact negation, so the
/// planes, and the magnitudes of their vectors, are unchanged; only their
/// orientation (the sign, which acts as a weight of the dual curve) is.
///
/// Errors: for [`Orientation::Toward`], [`Error::DegenerateElement`] with
/// the index of the first plane that contains the point (within
/// [`INCIDENCE_TOLERANCE`](crate::INCIDENCE_TOLERANCE)).
/// [`Orientation::Continuing`] never fails. An empty slice gives an empty
/// vector.
///
/// Orienting toward a point `inside` the polyhedron of the control planes
/// and then taking [`FrameChoice::Sum`](crate::FrameChoice::Sum) gives the
/// support bisectors of [`FrameChoice::Convex`](crate::FrameChoice::Convex)
/// (which orients them away from it: the same frame planes, negated).
///
/// ```
/// use developable::{Element, FrameChoice, Orientation, Plane, Point, default_frame_planes,
///     orient_planes};
/// use glam::DVec3;
/// let pl = |a, b, c, d| Plane::from_equation(a, b, c, d).unwrap();
/// // Planes around the z-axis with arbitrary signs.
/// let planes = [pl(1.0, 0.0, 0.0, -1.0), pl(0.0, -1.0, 0.0, 1.0), pl(1.0, 0.0, 0.0, 1.0)];
/// let p = Point::from_cartesian(DVec3::new(0.0, 0.0, 5.0)).unwrap();
/// let oriented = orient_planes(&planes, Orientation::Toward(p)).unwrap();
/// // Every signed distance of the point is now positive …
/// assert!(oriented.iter().all(|h| h.signed_distance(p).unwrap() > 0.0));
/// // … and the planes themselves are unchanged.
/// assert!(oriented.iter().zip(&planes).all(|(h, g)| h.coincides(*g)));
/// // The Sum frames are then the support bisectors of the convex choice.
/// let sum = default_frame_planes(&oriented, &FrameChoice::Sum).unwrap();
/// let convex = default_frame_planes(&planes, &FrameChoice::Convex { inside: p }).unwrap();
/// assert!(sum.iter().zip(&convex).all(|(f, g)| f.coincides(*g)));
///
/// // Continuing: consecutive unit normals make acute angles.
/// let c = orient_planes(&planes, Orientation::Continuing).unwrap();
/// assert_eq!(c[0], planes[0]);
/// assert!(c.windows(2).all(|w| w[0].normal().dot(w[1].normal()) >= 0.0));
/// ```
pub fn orient_planes(planes: &[Plane], how: Orientation) -> Result<Vec<Plane>, Error> {
    match how {
        Orientation::Toward(point) => {
            let x = point.homogeneous();
            let x = rescaled(if x.w < 0.0 { -x } else { x });
            planes
                .iter()
                .enumerate()
                .map(|(index, plane)| {
                    if plane.contains(point) {
                        return Err(Error::DegenerateElement {
                            what: crate::ElementDefect::PointOnPlane,
                            index,
                        });
                    }
                    // Rescaled vectors: the sign cannot be lost to overflow.
                    let side = rescaled(plane.homogeneous()).dot(x);
                    Ok(if side < 0.0 { negated(*plane) } else { *plane })
                })
                .collect()
        }
        Orientation::Continuing => {
            let mut out: Vec<Plane> = Vec::with_capacity(planes.len());
            for plane in planes {
                let flip = out.last().is_some_and(|prev| opposed(*prev, *plane));
                out.push(if flip { negated(*plane) } else { *plane });
            }
            Ok(out)
        }
    }
}

/// The same plane with the opposite orientation, −V (exact).
fn negated(plane: Plane) -> Plane {
    Plane(-plane.homogeneous())
}

/// Whether `next` is oriented against `prev` in the sense of
/// [`Orientation::Continuing`]: unit normals first, unit ℝ⁴ vectors on a
/// tie or at infinity, `false` on a tie of both.
fn opposed(prev: Plane, next: Plane) -> bool {
    let (a, b): (DVec4, DVec4) = (
        prev.unit_vector().homogeneous(),
        next.unit_vector().homogeneous(),
    );
    if !prev.is_at_infinity() && !next.is_at_infinity() {
        // ‖n‖ > τ·‖V‖ for both, so the normals normalize safely.
        let c = a.truncate().normalize().dot(b.truncate().normalize());
        if c.abs() > DEPENDENCE_TOLERANCE {
            return c < 0.0;
        }
    }
    a.dot(b) < -DEPENDENCE_TOLERANCE
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{DualBezier, Element, FrameChoice, RationalCurve, default_frame_planes};
    use glam::DVec3;

    fn pl(a: f64, b: f64, c: f64, d: f64) -> Plane {
        Plane::from_equation(a, b, c, d).unwrap()
    }

    /// Tangent planes of the cylinder x² + y² = 1 at angles θᵢ, with signs.
    fn cylinder(signs: &[f64]) -> Vec<Plane> {
        signs
            .iter()
            .enumerate()
            .map(|(i, s)| {
                let t = 0.4 * i as f64;
                pl(s * t.cos(), s * t.sin(), 0.0, -s)
            })
            .collect()
    }

    fn same_up_to_sign(a: &[Plane], b: &[Plane]) -> bool {
        a.len() == b.len()
            && a.iter().zip(b).all(|(x, y)| {
                x.homogeneous() == y.homogeneous() || x.homogeneous() == -y.homogeneous()
            })
    }

    #[test]
    fn toward_a_finite_point() {
        let planes = cylinder(&[1.0, -1.0, -2.0, 3.0, -0.5, 1e200, -1e-200]);
        let inside = Point::from_weighted(DVec3::new(0.1, -0.2, 7.0), -3.0).unwrap();
        let o = orient_planes(&planes, Orientation::Toward(inside)).unwrap();
        assert!(same_up_to_sign(&o, &planes));
        for h in &o {
            assert!(h.signed_distance(inside).unwrap() > 0.0);
        }
        // The weight's sign of the point does not matter.
        let same = Point::from_cartesian(inside.to_cartesian().unwrap()).unwrap();
        assert_eq!(
            orient_planes(&planes, Orientation::Toward(same)).unwrap(),
            o
        );
        // Sum after Toward(inside) = Convex { inside }.
        let sum = default_frame_planes(&o, &FrameChoice::Sum).unwrap();
        let convex = default_frame_planes(&planes, &FrameChoice::Convex { inside }).unwrap();
        assert!(sum.iter().zip(&convex).all(|(f, g)| f.coincides(*g)));
    }

    #[test]
    fn toward_a_point_at_infinity() {
        let planes = [
            pl(0.0, 0.0, 1.0, 2.0),
            pl(1.0, 0.0, -1.0, 0.0),
            pl(0.0, 1.0, 1.0, 0.0),
            Plane::AT_INFINITY,
        ];
        // (0, 0, −3, 0) is the point at infinity of the z-axis; as given, it
        // orients the normals toward −z.
        let down = Point::at_infinity(DVec3::new(0.0, 0.0, -3.0)).unwrap();
        let o = orient_planes(&planes[..3], Orientation::Toward(down)).unwrap();
        assert!(same_up_to_sign(&o, &planes[..3]));
        assert!(o.iter().all(|h| h.normal().dot(DVec3::NEG_Z) > 0.0));
        // The plane at infinity contains every point at infinity.
        assert_eq!(
            orient_planes(&planes, Orientation::Toward(down)),
            Err(Error::DegenerateElement {
                what: crate::ElementDefect::PointOnPlane,
                index: 3
            })
        );
        // A finite point orients the plane at infinity to d > 0.
        let o = orient_planes(
            &[pl(0.0, 0.0, 0.0, -2.0)],
            Orientation::Toward(Point::ORIGIN),
        );
        assert_eq!(o.unwrap()[0].homogeneous(), DVec4::new(0.0, 0.0, 0.0, 2.0));
    }

    #[test]
    fn toward_errors_name_the_plane() {
        let planes = cylinder(&[1.0, 1.0, -1.0]);
        let on = Point::from_cartesian(DVec3::new(0.8f64.cos(), 0.8f64.sin(), 4.0)).unwrap();
        assert!(matches!(
            orient_planes(&planes, Orientation::Toward(on)),
            Err(Error::DegenerateElement { index: 2, .. })
        ));
        assert_eq!(orient_planes(&[], Orientation::Toward(on)), Ok(Vec::new()));
    }

    #[test]
    fn continuing_removes_sign_flips() {
        let signs = [1.0, -1.0, -2.0, 3.0, -0.5, 1e200, -1e-200, 1.0];
        let planes = cylinder(&signs);
        let o = orient_planes(&planes, Orientation::Continuing).unwrap();
        assert!(same_up_to_sign(&o, &planes));
        assert_eq!(o[0], planes[0]);
        for w in o.windows(2) {
            let (a, b) = (
                w[0].hesse_form().unwrap().normal(),
                w[1].hesse_form().unwrap().normal(),
            );
            assert!(a.dot(b) > 0.9);
        }
        // Around a convex cylinder, continuing agrees with orienting toward the
        // axis, up to one global sign.
        let axis = Point::from_cartesian(DVec3::new(0.0, 0.0, -2.0)).unwrap();
        let t = orient_planes(&planes, Orientation::Toward(axis)).unwrap();
        let flip = if t[0] == o[0] { 1.0 } else { -1.0 };
        assert!(
            o.iter()
                .zip(&t)
                .all(|(a, b)| a.homogeneous() == flip * b.homogeneous())
        );
        // Orienting is idempotent.
        assert_eq!(orient_planes(&o, Orientation::Continuing).unwrap(), o);
        assert_eq!(orient_planes(&[], Orientation::Continuing), Ok(Vec::new()));
    }

    #[test]
    fn continuing_ties_and_infinity() {
        // Perpendicular normals: the ℝ⁴ dot product decides (d·d' ≥ 0).
        let o = orient_planes(
            &[pl(1.0, 0.0, 0.0, -1.0), pl(0.0, -1.0, 0.0, 1.0)],
            Orientation::Continuing,
        )
        .unwrap();
        assert_eq!(o[1].homogeneous(), DVec4::new(0.0, 1.0, 0.0, -1.0));
        // A tie of both: kept as given.
        let o = orient_planes(
            &[Plane::YZ, to_plane(DVec4::NEG_Y)],
            Orientation::Continuing,
        );
        assert_eq!(o.unwrap()[1].homogeneous(), DVec4::NEG_Y);
        // Next to the plane at infinity: the ℝ⁴ dot product.
        let o = orient_planes(
            &[
                Plane::AT_INFINITY,
                pl(1.0, 0.0, 0.0, -2.0),
                Plane::AT_INFINITY,
            ],
            Orientation::Continuing,
        )
        .unwrap();
        assert_eq!(o[1].homogeneous(), DVec4::new(-1.0, 0.0, 0.0, 2.0));
        assert_eq!(o[2].homogeneous(), DVec4::W);
        // A plane reversed against its predecessor is flipped back.
        let o = orient_planes(
            &[Plane::XY, pl(0.0, 0.0, -4.0, 1.0)],
            Orientation::Continuing,
        );
        assert_eq!(o.unwrap()[1].homogeneous(), DVec4::new(0.0, 0.0, 4.0, -1.0));
    }

    fn to_plane(v: DVec4) -> Plane {
        Plane::from_homogeneous(v).unwrap()
    }

    #[test]
    fn flipping_one_plane_changes_the_developable() {
        let planes = cylinder(&[1.0, 1.0, 1.0]);
        let mut flipped = planes.clone();
        flipped[1] = negated(flipped[1]);
        let u = DualBezier::from_elements(&planes).unwrap();
        let v = DualBezier::from_elements(&flipped).unwrap();
        assert!(!u.eval(0.5).unwrap().coincides(v.eval(0.5).unwrap()));
        let w =
            DualBezier::from_elements(&orient_planes(&flipped, Orientation::Continuing).unwrap());
        assert_eq!(w.unwrap(), u);
    }
}
