//! What only a curve of points has: Cartesian derivatives, curvature,
//! torsion, tangent line and osculating plane.

use crate::error::Undefined;
use glam::{DVec3, DVec4};

use super::RationalCurve;
use crate::projective::DEPENDENCE_TOLERANCE;
use crate::{Error, Line, Plane, Point};

/// Cartesian differential geometry of a rational curve of points
/// (implemented for every [`RationalCurve`] of [`Point`]s).
///
/// With the homogeneous curve X(t) = (A(t), w(t)) and c = A/w, the
/// Cartesian derivatives follow from Leibniz' rule applied to A = w·c:
///
/// ```text
/// c′   = (A′ − w′c) / w
/// c″   = (A″ − 2w′c′ − w″c) / w
/// c‴   = (A‴ − 3w′c″ − 3w″c′ − w‴c) / w
/// κ = ‖c′ × c″‖ / ‖c′‖³,    τ = (c′ × c″)·c‴ / ‖c′ × c″‖²
/// ```
///
/// ```
/// use developable::{BezierCurve, PointCurve};
/// use glam::DVec3;
/// // A quarter of the unit circle: curvature 1, torsion 0.
/// let w = std::f64::consts::FRAC_1_SQRT_2;
/// let c = BezierCurve::from_weighted(&[DVec3::X, DVec3::new(1.0, 1.0, 0.0), DVec3::Y], &[1.0, w, 1.0]).unwrap();
/// assert!((c.curvature(0.4).unwrap() - 1.0).abs() < 1e-13);
/// assert!(c.torsion(0.4).unwrap().abs() < 1e-13);
/// ```
pub trait PointCurve: RationalCurve<Element = Point> {
    /// The Cartesian point C(t); errors at a point at infinity.
    ///
    /// ```
    /// use developable::{BezierCurve, PointCurve};
    /// use glam::DVec3;
    /// let c = BezierCurve::from_weighted(&[DVec3::ZERO, DVec3::new(2.0, 0.0, 0.0)], &[1.0, 1.0]).unwrap();
    /// assert_eq!(c.point(0.25).unwrap(), DVec3::new(0.5, 0.0, 0.0));
    /// ```
    fn point(&self, t: f64) -> Result<DVec3, Error> {
        // Order 0 only: one de Boor pyramid, not the derivative tower.
        let mut h = [DVec4::ZERO; 1];
        self.derivatives_into(t, &mut h)?;
        match cartesian_from_homogeneous(h) {
            Some([p]) => Ok(p),
            None => Err(Error::Degenerate {
                what: Undefined::FinitePoint,
                t,
                u: None,
            }),
        }
    }

    /// The Cartesian point and its first three derivatives
    /// [c, c′, c″, c‴] at t. Errors outside the domain and where the curve
    /// is at infinity (|w| ≤ τ·‖X‖, τ = [`DEPENDENCE_TOLERANCE`]).
    ///
    /// ```
    /// use developable::{BezierCurve, PointCurve};
    /// use glam::DVec3;
    /// let c = BezierCurve::from_weighted(&[DVec3::ZERO, DVec3::X, DVec3::new(2.0, 2.0, 0.0)],
    ///     &[1.0, 1.0, 1.0]).unwrap(); // (2t, 2t², 0)
    /// let [p, d1, d2, d3] = c.cartesian_derivatives(0.5).unwrap();
    /// assert_eq!((p, d1, d2, d3), (DVec3::new(1.0, 0.5, 0.0), DVec3::new(2.0, 2.0, 0.0),
    ///     DVec3::new(0.0, 4.0, 0.0), DVec3::ZERO));
    /// ```
    fn cartesian_derivatives(&self, t: f64) -> Result<[DVec3; 4], Error> {
        let mut h = [DVec4::ZERO; 4];
        self.derivatives_into(t, &mut h)?;
        cartesian_from_homogeneous(h).ok_or(Error::Degenerate {
            what: Undefined::FinitePoint,
            t,
            u: None,
        })
    }

    /// The curvature κ(t) = ‖c′ × c″‖/‖c′‖³; errors at infinity or where
    /// c′ = 0.
    ///
    /// ```
    /// use developable::{BezierCurve, PointCurve};
    /// use glam::DVec3;
    /// // The parabola (2t, 2t², 0) = (x, x²/2): curvature 1 at the vertex.
    /// let c = BezierCurve::from_weighted(&[DVec3::ZERO, DVec3::X, DVec3::new(2.0, 2.0, 0.0)], &[1.0; 3]).unwrap();
    /// assert!((c.curvature(0.0).unwrap() - 1.0).abs() < 1e-15);
    /// let line = BezierCurve::from_weighted(&[DVec3::ZERO, DVec3::X], &[1.0; 2]).unwrap();
    /// assert_eq!(line.curvature(0.5).unwrap(), 0.0);
    /// ```
    fn curvature(&self, t: f64) -> Result<f64, Error> {
        let [_, d1, d2, _] = self.cartesian_derivatives(t)?;
        let speed = d1.length();
        let k = d1.cross(d2).length() / (speed * speed * speed);
        if speed == 0.0 || !k.is_finite() {
            return Err(Error::Degenerate {
                what: Undefined::Curvature,
                t,
                u: None,
            });
        }
        Ok(k)
    }

    /// The torsion τ(t) = (c′ × c″)·c‴/‖c′ × c″‖²; errors where the
    /// osculating plane is undefined (‖c′ × c″‖ ≤ τ·‖c′‖‖c″‖ with
    /// τ = [`DEPENDENCE_TOLERANCE`]: an inflection or a straight piece).
    ///
    /// ```
    /// use developable::{BezierCurve, PointCurve};
    /// use glam::DVec3;
    /// // The twisted cubic (t, t², t³) on [0, 1]: τ(0) = 3.
    /// let c = BezierCurve::from_weighted(&[DVec3::ZERO, DVec3::new(1.0 / 3.0, 0.0, 0.0),
    ///     DVec3::new(2.0 / 3.0, 1.0 / 3.0, 0.0), DVec3::ONE], &[1.0; 4]).unwrap();
    /// assert!((c.torsion(0.0).unwrap() - 3.0).abs() < 1e-13);
    /// ```
    fn torsion(&self, t: f64) -> Result<f64, Error> {
        let [_, d1, d2, d3] = self.cartesian_derivatives(t)?;
        let b = d1.cross(d2);
        if !(b.length() > DEPENDENCE_TOLERANCE * d1.length() * d2.length()) {
            return Err(Error::Degenerate {
                what: Undefined::Torsion,
                t,
                u: None,
            });
        }
        let tau = b.dot(d3) / b.length_squared();
        if !tau.is_finite() {
            return Err(Error::Degenerate {
                what: Undefined::Torsion,
                t,
                u: None,
            });
        }
        Ok(tau)
    }

    /// The tangent line at t, spanned by the two points of the penultimate
    /// de Casteljau / de Boor step ([notes](crate::math) §2): the point-curve name of
    /// [`RationalCurve::tangent`]. Errors where they coincide (a singular
    /// point).
    ///
    /// ```
    /// use developable::{BezierCurve, PointCurve, RationalCurve};
    /// use glam::DVec3;
    /// let c = BezierCurve::from_weighted(&[DVec3::ZERO, DVec3::X, DVec3::Y], &[1.0, 2.0, 1.0]).unwrap();
    /// let l = c.tangent_line(0.3).unwrap();
    /// assert!(l.contains(c.eval(0.3).unwrap()));
    /// ```
    fn tangent_line(&self, t: f64) -> Result<Line, Error> {
        self.tangent(t)
    }

    /// The osculating plane at t, spanned by the three points of the
    /// antepenultimate step: the point-curve name of
    /// [`RationalCurve::osculant`]. Errors for degree 1 and where they are
    /// collinear.
    ///
    /// ```
    /// use developable::{BezierCurve, Plane, PointCurve};
    /// use glam::DVec3;
    /// let c = BezierCurve::from_weighted(&[DVec3::ZERO, DVec3::X, DVec3::Y], &[1.0, 2.0, 1.0]).unwrap();
    /// assert!(c.osculating_plane(0.7).unwrap().coincides_within(Plane::XY, 1e-12));
    /// # use developable::Element;
    /// ```
    fn osculating_plane(&self, t: f64) -> Result<Plane, Error> {
        self.osculant(t)
    }
}

impl<C: RationalCurve<Element = Point> + ?Sized> PointCurve for C {}

/// [c, c′, …] from [X, X′, …] (N ≤ 4 derivatives of a homogeneous point
/// curve X = (w·c, w)), `None` at infinity or for a non-finite result:
///
/// ```text
/// c⁽ᵏ⁾ = (a⁽ᵏ⁾ − Σᵢ₌₁..ₖ C(k, i)·w⁽ⁱ⁾·c⁽ᵏ⁻ⁱ⁾) / w      (Leibniz rule for a = w·c)
/// ```
pub(crate) fn cartesian_from_homogeneous<const N: usize>(h: [DVec4; N]) -> Option<[DVec3; N]> {
    const BINOMIAL: [[f64; 4]; 4] = [
        [1.0, 0.0, 0.0, 0.0],
        [1.0, 1.0, 0.0, 0.0],
        [1.0, 2.0, 1.0, 0.0],
        [1.0, 3.0, 3.0, 1.0],
    ];
    debug_assert!((1..=4).contains(&N));
    let w0 = h[0].w;
    if !(w0.abs() > DEPENDENCE_TOLERANCE * h[0].length()) {
        return None;
    }
    let mut out = [DVec3::ZERO; N];
    for k in 0..N {
        let mut a = h[k].truncate();
        for i in 1..=k {
            a -= BINOMIAL[k][i] * h[i].w * out[k - i];
        }
        out[k] = a / w0;
    }
    out.iter().all(|v| v.is_finite()).then_some(out)
}
