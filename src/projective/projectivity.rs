//! Projective maps of P³.

use glam::{DMat4, DVec3, DVec4};

use super::{DEPENDENCE_TOLERANCE, Element, Plane, Point};
use crate::Error;

/// An invertible projective map of P³, a 4×4 matrix M acting by
///
/// ```text
/// points:  X ↦ M·X        planes:  V ↦ M⁻ᵀ·V
/// ```
///
/// so that incidence is kept: `(M⁻ᵀV)·(MX) = V·X` (`MATH.md` §1). The
/// inverse is computed once, at construction.
///
/// ```
/// use developable::{Plane, Point, Projectivity};
/// use glam::DVec3;
/// let map = Projectivity::rotation(DVec3::new(1.0, 1.0, 0.0), 0.7).unwrap()
///     .then(&Projectivity::translation(DVec3::new(0.0, 2.0, -1.0)).unwrap());
/// let p = Point::from_cartesian(DVec3::new(1.0, -2.0, 0.0)).unwrap();
/// assert!(map.apply_plane(Plane::XY).contains(map.apply_point(p)));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(try_from = "DMat4", into = "DMat4")
)]
pub struct Projectivity {
    matrix: DMat4,
    inverse: DMat4,
}

impl TryFrom<DMat4> for Projectivity {
    type Error = Error;
    /// See [`Projectivity::try_new`].
    fn try_from(m: DMat4) -> Result<Self, Error> {
        Projectivity::try_new(m)
    }
}

impl From<Projectivity> for DMat4 {
    fn from(p: Projectivity) -> DMat4 {
        p.matrix
    }
}

impl Projectivity {
    /// The identity map.
    pub const IDENTITY: Projectivity = Projectivity {
        matrix: DMat4::IDENTITY,
        inverse: DMat4::IDENTITY,
    };

    /// A general projective map from its matrix, stored scaled to largest
    /// entry ±1 (λM is the same map). Errors when an entry is not finite,
    /// or when the matrix is singular in the scale-free sense
    ///
    /// ```text
    /// |det M| ≤ τ · Π ‖columnᵢ‖,   τ = DEPENDENCE_TOLERANCE (1e-12)
    /// ```
    ///
    /// ```
    /// use developable::{Error, Projectivity};
    /// use glam::{DMat4, DVec4};
    /// let m = DMat4::from_cols(DVec4::X, DVec4::Y, DVec4::Z, DVec4::new(0.0, 0.0, 1.0, 0.0));
    /// assert!(matches!(Projectivity::try_new(m), Err(Error::SingularMatrix { .. })));
    /// assert!(Projectivity::try_new(DMat4::from_diagonal(DVec4::new(1.0, 2.0, 3.0, 4.0))).is_ok());
    /// ```
    pub fn try_new(matrix: DMat4) -> Result<Projectivity, Error> {
        for (i, col) in [matrix.x_axis, matrix.y_axis, matrix.z_axis, matrix.w_axis]
            .into_iter()
            .enumerate()
        {
            crate::error::check_finite(col, i)?;
        }
        // A projective map is defined up to a factor: work with the matrix
        // scaled to largest entry 1, so that neither the determinant nor the
        // inverse over- or underflows for λ·M.
        let largest = [matrix.x_axis, matrix.y_axis, matrix.z_axis, matrix.w_axis]
            .iter()
            .map(|c| c.abs().max_element())
            .fold(0.0_f64, f64::max);
        if !(largest > 0.0) {
            return Err(Error::SingularMatrix { scaled_det: 0.0 });
        }
        let matrix = DMat4::from_cols(
            matrix.x_axis / largest,
            matrix.y_axis / largest,
            matrix.z_axis / largest,
            matrix.w_axis / largest,
        );
        let scale = matrix.x_axis.length()
            * matrix.y_axis.length()
            * matrix.z_axis.length()
            * matrix.w_axis.length();
        let det = matrix.determinant();
        let scaled_det = if scale > 0.0 { det / scale } else { 0.0 };
        if !(scaled_det.abs() > DEPENDENCE_TOLERANCE) || !det.is_finite() {
            return Err(Error::SingularMatrix { scaled_det });
        }
        let inverse = matrix.inverse();
        if !inverse.is_finite() {
            return Err(Error::SingularMatrix { scaled_det });
        }
        Ok(Projectivity { matrix, inverse })
    }

    /// The translation by t.
    ///
    /// ```
    /// use developable::{Point, Projectivity};
    /// use glam::DVec3;
    /// let t = Projectivity::translation(DVec3::new(1.0, 2.0, 3.0)).unwrap();
    /// assert_eq!(t.apply_point(Point::ORIGIN).to_cartesian(), Some(DVec3::new(1.0, 2.0, 3.0)));
    /// ```
    pub fn translation(t: DVec3) -> Result<Projectivity, Error> {
        Projectivity::try_new(DMat4::from_translation(t))
    }

    /// The rotation by `angle` radians about an axis through the origin.
    /// Errors for a zero or non-finite axis or angle.
    ///
    /// ```
    /// use developable::{Point, Projectivity};
    /// use glam::DVec3;
    /// let r = Projectivity::rotation(DVec3::Z, std::f64::consts::FRAC_PI_2).unwrap();
    /// let p = r.apply_point(Point::from_cartesian(DVec3::X).unwrap()).to_cartesian().unwrap();
    /// assert!((p - DVec3::Y).length() < 1e-15);
    /// ```
    pub fn rotation(axis: DVec3, angle: f64) -> Result<Projectivity, Error> {
        crate::error::check_finite(axis.extend(angle), 0)?;
        let axis = axis.try_normalize().ok_or(Error::ZeroVector { index: 0 })?;
        Projectivity::try_new(DMat4::from_axis_angle(axis, angle))
    }

    /// The scaling by the factors s (error if one is zero).
    ///
    /// ```
    /// use developable::{Point, Projectivity};
    /// use glam::DVec3;
    /// let s = Projectivity::scale(DVec3::new(2.0, 3.0, 4.0)).unwrap();
    /// let p = s.apply_point(Point::from_cartesian(DVec3::ONE).unwrap());
    /// assert_eq!(p.to_cartesian(), Some(DVec3::new(2.0, 3.0, 4.0)));
    /// assert!(Projectivity::scale(DVec3::new(1.0, 0.0, 1.0)).is_err());
    /// ```
    pub fn scale(s: DVec3) -> Result<Projectivity, Error> {
        Projectivity::try_new(DMat4::from_scale(s))
    }

    /// The matrix M, scaled to largest entry ±1.
    #[inline]
    #[must_use]
    pub fn matrix(&self) -> DMat4 {
        self.matrix
    }

    /// The matrix M⁻ᵀ that acts on planes.
    #[inline]
    #[must_use]
    pub fn inverse_transpose(&self) -> DMat4 {
        self.inverse.transpose()
    }

    /// The inverse map.
    ///
    /// ```
    /// use developable::{Element, Point, Projectivity};
    /// use glam::DVec3;
    /// let t = Projectivity::translation(DVec3::new(1.0, 2.0, 3.0)).unwrap();
    /// let p = Point::from_cartesian(DVec3::new(-1.0, 0.5, 2.0)).unwrap();
    /// assert!(t.inverse().apply_point(t.apply_point(p)).coincides(p));
    /// ```
    #[must_use]
    pub fn inverse(&self) -> Projectivity {
        Projectivity {
            matrix: self.inverse,
            inverse: self.matrix,
        }
    }

    /// The composition "first `self`, then `next`": `X ↦ N·(M·X)`.
    ///
    /// ```
    /// use developable::{Point, Projectivity};
    /// use glam::DVec3;
    /// let s = Projectivity::scale(DVec3::splat(2.0)).unwrap();
    /// let t = Projectivity::translation(DVec3::X).unwrap();
    /// let p = s.then(&t).apply_point(Point::from_cartesian(DVec3::X).unwrap());
    /// assert_eq!(p.to_cartesian(), Some(DVec3::new(3.0, 0.0, 0.0)));
    /// ```
    #[must_use]
    pub fn then(&self, next: &Projectivity) -> Projectivity {
        Projectivity {
            matrix: next.matrix * self.matrix,
            inverse: self.inverse * next.inverse,
        }
    }

    /// Applies the map to a raw vector of the given kind, rescaling the
    /// input first if the product would overflow.
    pub(crate) fn apply_vector<E: Element>(&self, v: DVec4) -> DVec4 {
        let image = E::map_vector(self, v);
        if image.is_finite() {
            image
        } else {
            E::map_vector(self, v / v.abs().max_element())
        }
    }

    /// The image `M·X` of a point.
    #[must_use]
    pub fn apply_point(&self, point: Point) -> Point {
        self.apply(point)
    }

    /// The image `M⁻ᵀ·V` of a plane.
    #[must_use]
    pub fn apply_plane(&self, plane: Plane) -> Plane {
        self.apply(plane)
    }

    /// The image of an element of either kind.
    ///
    /// ```
    /// use developable::{Plane, Projectivity};
    /// use glam::DVec3;
    /// let t = Projectivity::translation(DVec3::new(0.0, 0.0, 1.0)).unwrap();
    /// let h = t.apply(Plane::XY); // z = 1
    /// assert_eq!(h.homogeneous(), glam::DVec4::new(0.0, 0.0, 1.0, -1.0));
    /// ```
    #[must_use]
    pub fn apply<E: Element>(&self, element: E) -> E {
        let v = self.apply_vector::<E>(element.vector());
        // An invertible map sends a non-zero vector to a non-zero one; the
        // fallback only guards against rounding to zero in extreme cases.
        E::try_from_vector(v).unwrap_or(element)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn incidence_is_kept() {
        let m = DMat4::from_cols(
            DVec4::new(1.0, 0.2, 0.0, 0.1),
            DVec4::new(0.0, 1.0, 0.3, 0.0),
            DVec4::new(0.5, 0.0, 2.0, 0.2),
            DVec4::new(0.0, 1.0, 0.0, 1.0),
        );
        let map = Projectivity::try_new(m).unwrap();
        let p = Point::from_cartesian(DVec3::new(1.0, 2.0, 0.0)).unwrap();
        assert!(map.apply_plane(Plane::XY).contains(map.apply_point(p)));
        let back = map.then(&map.inverse());
        assert!((back.matrix() - DMat4::IDENTITY).abs_diff_eq(DMat4::ZERO, 1e-14));
    }

    #[test]
    fn bad_matrices() {
        assert!(Projectivity::try_new(DMat4::ZERO).is_err());
        let mut m = DMat4::IDENTITY;
        m.x_axis.x = f64::NAN;
        assert!(matches!(
            Projectivity::try_new(m),
            Err(Error::NonFinite { .. })
        ));
        assert!(Projectivity::rotation(DVec3::ZERO, 1.0).is_err());
        assert!(Projectivity::rotation(DVec3::X, f64::INFINITY).is_err());
    }
}
