//! Default frame planes: the planes of symmetry of consecutive control
//! planes ([Pottmann & Farin 1995], end of §4; [notes](crate::math) §3).
//!
//! [Pottmann & Farin 1995]: https://doi.org/10.1016/0167-8396(94)00031-M

use crate::error::Counted;
use glam::DVec4;

use crate::{DualBSpline, DualBezier, Error, KnotVector, Plane, Point};

/// How to pick one of the two bisector planes V̂ᵢ ± V̂ᵢ₊₁ of each leg as
/// its frame plane (V̂ = V/‖n‖, the Euclidean normalization).
///
/// ```
/// use developable::{FrameChoice, Plane, default_frame_planes};
/// let planes = [Plane::XY, Plane::YZ];
/// let f = default_frame_planes(&planes, &FrameChoice::Sum).unwrap();
/// assert_eq!(f[0].homogeneous(), glam::DVec4::new(1.0, 0.0, 1.0, 0.0));
/// ```
#[derive(Clone, Debug, PartialEq)]
pub enum FrameChoice {
    /// Fᵢ = V̂ᵢ + V̂ᵢ₊₁ for every leg, with the planes oriented as given.
    Sum,
    /// The bisector given for each leg (one per leg).
    PerLeg(Vec<Bisector>),
    /// The choice the convexity criterion of §4 asks for: orient every
    /// control plane so that the point `inside` (on the concave side of
    /// the surface, inside the polyhedron Π bounded by the control
    /// planes) lies on its negative side, then take V̂ᵢ + V̂ᵢ₊₁ — the
    /// bisector of the exterior dihedral angle of Π at the edge
    /// Dᵢ ∩ Dᵢ₊₁, which is a support plane of Π. The other bisector cuts
    /// through Π.
    Convex {
        /// A point inside the polyhedron of the control planes.
        inside: Point,
    },
}

/// One of the two bisector planes of a leg, for [`FrameChoice::PerLeg`].
///
/// ```
/// use developable::{Bisector, FrameChoice, Plane, default_frame_planes};
/// let f = default_frame_planes(&[Plane::XY, Plane::YZ], &FrameChoice::PerLeg(vec![Bisector::Difference])).unwrap();
/// assert_eq!(f[0].homogeneous(), glam::DVec4::new(-1.0, 0.0, 1.0, 0.0)); // V̂₀ − V̂₁
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Bisector {
    /// Fᵢ = V̂ᵢ + V̂ᵢ₊₁.
    Sum,
    /// Fᵢ = V̂ᵢ − V̂ᵢ₊₁.
    Difference,
}

/// The default frame planes of a sequence of control planes (§4: "planes
/// of symmetry of Dᵢ* and Dᵢ₊₁*"), one per leg, chosen by `choice`:
///
/// ```text
/// Fᵢ = V̂ᵢ ± V̂ᵢ₊₁,   V̂ = V/‖n‖
/// ```
///
/// Errors: a control plane at infinity (no bisector), two consecutive
/// planes that coincide, a per-leg list of the wrong length, or for
/// [`FrameChoice::Convex`] an `inside` point on a control plane
/// ([`crate::INCIDENCE_TOLERANCE`]).
///
/// ```
/// use developable::{FrameChoice, Plane, Point, default_frame_planes};
/// use glam::DVec3;
/// let a = Plane::from_equation(1.0, 0.0, 1.0, -1.0).unwrap();
/// let b = Plane::from_equation(-1.0, 0.0, 1.0, -1.0).unwrap();
/// // Roof planes z = 1 − |x|: the support bisector is horizontal.
/// let inside = Point::from_cartesian(DVec3::new(0.0, 0.0, 0.5)).unwrap();
/// let f = default_frame_planes(&[a, b], &FrameChoice::Convex { inside }).unwrap();
/// assert!(f[0].normal().cross(DVec3::Z).length() < 1e-15);
/// ```
pub fn default_frame_planes(planes: &[Plane], choice: &FrameChoice) -> Result<Vec<Plane>, Error> {
    if planes.len() < 2 {
        return Err(Error::TooFew {
            what: Counted::ControlElements,
            min: 2,
            found: planes.len(),
        });
    }
    let legs = planes.len() - 1;
    let mut unit: Vec<DVec4> = Vec::with_capacity(planes.len());
    for (index, p) in planes.iter().enumerate() {
        let u = p.hesse_form().ok_or(Error::DegenerateElement {
            what: crate::ElementDefect::PlaneAtInfinity,
            index,
        })?;
        unit.push(u.homogeneous());
    }
    let signs: Vec<f64> = match choice {
        FrameChoice::Sum => vec![1.0; legs],
        FrameChoice::PerLeg(s) => {
            if s.len() != legs {
                return Err(Error::Count {
                    what: Counted::LegChoices,
                    expected: legs,
                    found: s.len(),
                });
            }
            s.iter()
                .map(|b| match b {
                    Bisector::Sum => 1.0,
                    Bisector::Difference => -1.0,
                })
                .collect()
        }
        FrameChoice::Convex { inside } => {
            for (index, (u, p)) in unit.iter_mut().zip(planes).enumerate() {
                if p.contains(*inside) {
                    return Err(Error::DegenerateElement {
                        what: crate::ElementDefect::PointOnPlane,
                        index,
                    });
                }
                // Make V̂·X < 0 with X normalized to positive weight (or as given at infinity).
                let x = inside.homogeneous();
                let x = if x.w < 0.0 { -x } else { x };
                if u.dot(x) > 0.0 {
                    *u = -*u;
                }
            }
            vec![1.0; legs]
        }
    };
    (0..legs)
        .map(|i| {
            let f = unit[i] + signs[i] * unit[i + 1];
            if f.length() <= crate::DEPENDENCE_TOLERANCE * 2.0 {
                return Err(Error::CoincidentElements { index: i });
            }
            Plane::from_homogeneous(f)
        })
        .collect()
}

impl DualBezier {
    /// A dual Bézier developable from control planes with default frame
    /// planes (see [`default_frame_planes`]).
    ///
    /// ```
    /// use developable::{DualBezier, FrameChoice, Plane, PlaneCurve, RationalCurve};
    /// let pl = |a, b, c, d| Plane::from_equation(a, b, c, d).unwrap();
    /// let u = DualBezier::with_default_frames(
    ///     &[pl(1.0, 0.0, 1.0, -1.0), pl(0.0, 1.0, 1.0, -1.0), pl(-1.0, 0.0, 1.0, -1.0)],
    ///     &FrameChoice::Sum).unwrap();
    /// // All three planes pass through (0, 0, 1): a cone with that vertex.
    /// let v = u.regression_point(0.4).unwrap().to_cartesian().unwrap();
    /// assert!((v - glam::DVec3::Z).length() < 1e-14);
    /// ```
    pub fn with_default_frames(planes: &[Plane], choice: &FrameChoice) -> Result<Self, Error> {
        DualBezier::from_frames(planes, &default_frame_planes(planes, choice)?)
    }
}

impl DualBSpline {
    /// A dual B-spline developable from control planes with default frame
    /// planes (see [`default_frame_planes`]).
    ///
    /// ```
    /// use developable::{Bisector, DualBSpline, FrameChoice, KnotVector, Plane, RationalCurve};
    /// let pl = |a, b, c, d| Plane::from_equation(a, b, c, d).unwrap();
    /// let planes = [pl(1.0, 0.0, 1.0, -1.0), pl(0.0, 1.0, 1.0, -1.0), pl(-1.0, 0.0, 1.0, -1.0),
    ///     pl(0.0, -1.0, 1.0, -1.2)];
    /// let u = DualBSpline::with_default_frames(KnotVector::clamped_uniform(2, 4).unwrap(), &planes,
    ///     &FrameChoice::PerLeg(vec![Bisector::Sum; 3])).unwrap();
    /// assert_eq!(u.control_vectors().len(), 4);
    /// ```
    pub fn with_default_frames(
        knots: KnotVector,
        planes: &[Plane],
        choice: &FrameChoice,
    ) -> Result<Self, Error> {
        DualBSpline::from_frames(knots, planes, &default_frame_planes(planes, choice)?)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec3;

    #[test]
    fn convex_choice_picks_the_support_bisector() {
        let a = Plane::from_equation(1.0, 0.0, 1.0, -1.0).unwrap();
        let b = Plane::from_equation(-1.0, 0.0, 1.0, -1.0).unwrap();
        let inside = Point::from_cartesian(DVec3::new(0.0, 0.0, 0.5)).unwrap();
        let f = default_frame_planes(&[a, b], &FrameChoice::Convex { inside }).unwrap()[0];
        // The support bisector z = 1 keeps the inside point strictly on one side.
        let v = f.hesse_form().unwrap().homogeneous();
        assert!((v.dot(inside.homogeneous()).abs() - 0.5).abs() < 1e-15);
        // The other choice is x = 0, through the inside point.
        let g = default_frame_planes(&[a, b], &FrameChoice::PerLeg(vec![Bisector::Difference]))
            .unwrap()[0];
        assert!(g.contains(inside));
    }

    #[test]
    fn errors() {
        assert!(matches!(
            default_frame_planes(&[Plane::XY, Plane::AT_INFINITY], &FrameChoice::Sum),
            Err(Error::DegenerateElement { index: 1, .. })
        ));
        assert!(matches!(
            default_frame_planes(&[Plane::XY], &FrameChoice::Sum),
            Err(Error::TooFew { min: 2, .. })
        ));
        assert!(matches!(
            default_frame_planes(&[Plane::XY, Plane::YZ], &FrameChoice::PerLeg(vec![])),
            Err(Error::Count { .. })
        ));
        let flipped = Plane::from_equation(0.0, 0.0, -1.0, 0.0).unwrap();
        assert_eq!(
            default_frame_planes(&[Plane::XY, flipped], &FrameChoice::Sum),
            Err(Error::CoincidentElements { index: 0 })
        );
        assert!(matches!(
            default_frame_planes(
                &[Plane::XY, Plane::YZ],
                &FrameChoice::Convex {
                    inside: Point::ORIGIN
                }
            ),
            Err(Error::DegenerateElement { index: 0, .. })
        ));
    }
}
