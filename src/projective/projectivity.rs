//! Projective maps of P³.

use glam::{DMat4, DVec3};

use super::{DEPENDENCE_TOLERANCE, Element, Plane, Point};
use crate::Error;

/// An invertible projective map of P³, a 4×4 matrix M acting by
///
/// ```text
/// points:  X ↦ M·X        planes:  V ↦ M⁻ᵀ·V
/// ```
///
/// so that incidence is kept: `(M⁻ᵀV)·(MX) = V·X` ([notes](crate::math) §1). The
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

/// The largest modulus of an entry.
fn largest_entry(m: DMat4) -> f64 {
    [m.x_axis, m.y_axis, m.z_axis, m.w_axis]
        .iter()
        .map(|c| c.abs().max_element())
        .fold(0.0_f64, f64::max)
}

/// The matrix divided by its largest modulus (λM is the same projective
/// map); unchanged if that is zero or not finite.
fn normalized(m: DMat4) -> DMat4 {
    let largest = largest_entry(m);
    if largest > 0.0 && largest.is_finite() {
        DMat4::from_cols(
            m.x_axis / largest,
            m.y_axis / largest,
            m.z_axis / largest,
            m.w_axis / largest,
        )
    } else {
        m
    }
}

impl TryFrom<DMat4> for Projectivity {
    type Error = Error;
    /// See [`Projectivity::new`].
    fn try_from(m: DMat4) -> Result<Self, Error> {
        Projectivity::new(m)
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

    /// A general projective map from its matrix (kept as given, with its
    /// inverse; if the inverse is not representable, both are stored scaled,
    /// λM being the same map). Errors when an entry is not finite, or when
    /// the matrix is singular in the scale-free sense
    ///
    /// ```text
    /// |det M| ≤ τ · Π ‖columnᵢ‖,   τ = DEPENDENCE_TOLERANCE (1e-12)
    /// ```
    ///
    /// ```
    /// use developable::{Error, Projectivity};
    /// use glam::{DMat4, DVec4};
    /// let m = DMat4::from_cols(DVec4::X, DVec4::Y, DVec4::Z, DVec4::new(0.0, 0.0, 1.0, 0.0));
    /// assert!(matches!(Projectivity::new(m), Err(Error::SingularMatrix { .. })));
    /// assert!(Projectivity::new(DMat4::from_diagonal(DVec4::new(1.0, 2.0, 3.0, 4.0))).is_ok());
    /// ```
    pub fn new(matrix: DMat4) -> Result<Projectivity, Error> {
        for (i, col) in [matrix.x_axis, matrix.y_axis, matrix.z_axis, matrix.w_axis]
            .into_iter()
            .enumerate()
        {
            crate::error::check_finite(col, i)?;
        }
        // A projective map is defined up to a factor: test singularity on
        // the matrix scaled to largest entry 1, so that the determinant can
        // neither over- nor underflow for λ·M.
        let largest = largest_entry(matrix);
        if !(largest > 0.0) {
            return Err(Error::SingularMatrix { scaled_det: 0.0 });
        }
        let unit = normalized(matrix);
        let scale = unit.x_axis.length()
            * unit.y_axis.length()
            * unit.z_axis.length()
            * unit.w_axis.length();
        let det = unit.determinant();
        // A zero column makes both zero: report 0, not 0/0.
        let scaled_det = if scale > 0.0 { det / scale } else { 0.0 };
        if !(scaled_det.abs() > DEPENDENCE_TOLERANCE) || !det.is_finite() {
            return Err(Error::SingularMatrix { scaled_det });
        }
        let unit_inverse = unit.inverse();
        if !unit_inverse.is_finite() {
            return Err(Error::SingularMatrix { scaled_det });
        }
        // Keep M as given and its true inverse M⁻¹ = (M/s)⁻¹/s when that is
        // representable (so that apply_point is exactly M·X); otherwise
        // the scaled pair, which is the same map.
        let inverse = unit_inverse * (1.0 / largest);
        Ok(if inverse.is_finite() && largest_entry(inverse) > 0.0 {
            Projectivity { matrix, inverse }
        } else {
            Projectivity {
                matrix: unit,
                inverse: normalized(unit_inverse),
            }
        })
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
        Projectivity::new(DMat4::from_translation(t))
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
        let axis = axis.try_normalize().ok_or(Error::ZeroVector {
            at: crate::Index::Element(0),
        })?;
        Projectivity::new(DMat4::from_axis_angle(axis, angle))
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
        Projectivity::new(DMat4::from_scale(s))
    }

    /// The matrix M.
    ///
    /// ```
    /// use developable::Projectivity;
    /// use glam::{DMat4, DVec3};
    /// let t = Projectivity::translation(DVec3::X).unwrap();
    /// assert_eq!(t.matrix(), DMat4::from_translation(DVec3::X));
    /// ```
    #[inline]
    #[must_use]
    pub fn matrix(&self) -> DMat4 {
        self.matrix
    }

    /// The matrix M⁻ᵀ that acts on planes.
    ///
    /// ```
    /// use developable::Projectivity;
    /// use glam::{DMat4, DVec3};
    /// let s = Projectivity::scale(DVec3::splat(2.0)).unwrap();
    /// assert!(s.inverse_transpose().abs_diff_eq(DMat4::from_scale(DVec3::splat(0.5)), 1e-15));
    /// ```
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
        // The products as they are, unless their entries leave
        // [1e-100, 1e100]: then rescaled to largest entry ±1 (a projective
        // map is defined up to a factor), so long chains neither over- nor
        // underflow.
        let tame = |m: DMat4| {
            if super::taming_factor(largest_entry(m)) == 1.0 {
                m
            } else {
                normalized(m)
            }
        };
        Projectivity {
            matrix: tame(next.matrix * self.matrix),
            inverse: tame(self.inverse * next.inverse),
        }
    }

    /// The image `M·X` of a point.
    ///
    /// ```
    /// use developable::{Point, Projectivity};
    /// use glam::DVec3;
    /// let r = Projectivity::rotation(DVec3::Z, std::f64::consts::PI).unwrap();
    /// let p = r.apply_point(Point::from_cartesian(DVec3::X).unwrap()).to_cartesian().unwrap();
    /// assert!((p - DVec3::NEG_X).length() < 1e-15);
    /// ```
    #[must_use]
    pub fn apply_point(&self, point: Point) -> Point {
        self.apply(point)
    }

    /// The image `M⁻ᵀ·V` of a plane.
    ///
    /// ```
    /// use developable::{Element, Plane, Projectivity};
    /// use glam::DVec3;
    /// // A rotation about z keeps the plane z = 0.
    /// let r = Projectivity::rotation(DVec3::Z, 0.3).unwrap();
    /// assert!(r.apply_plane(Plane::XY).coincides(Plane::XY));
    /// ```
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
        // M·X as it is; if that overflows, the same with X rescaled to
        // largest modulus 1 (the same element). An invertible map that
        // passed the scale-free singularity test keeps the image non-zero,
        // so the fallback is unreachable for maps built by this type.
        let v = element.vector();
        let image = E::map_vector(self, v);
        let image = if image.is_finite() {
            image
        } else {
            E::map_vector(self, super::rescaled(v))
        };
        E::from_vector(image).unwrap_or(element)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec4;

    #[test]
    fn incidence_is_kept() {
        let m = DMat4::from_cols(
            DVec4::new(1.0, 0.2, 0.0, 0.1),
            DVec4::new(0.0, 1.0, 0.3, 0.0),
            DVec4::new(0.5, 0.0, 2.0, 0.2),
            DVec4::new(0.0, 1.0, 0.0, 1.0),
        );
        let map = Projectivity::new(m).unwrap();
        let p = Point::from_cartesian(DVec3::new(1.0, 2.0, 0.0)).unwrap();
        assert!(map.apply_plane(Plane::XY).contains(map.apply_point(p)));
        let back = map.then(&map.inverse());
        assert!((back.matrix() - DMat4::IDENTITY).abs_diff_eq(DMat4::ZERO, 1e-14));
    }

    #[test]
    fn bad_matrices() {
        assert!(Projectivity::new(DMat4::ZERO).is_err());
        let mut m = DMat4::IDENTITY;
        m.x_axis.x = f64::NAN;
        assert!(matches!(Projectivity::new(m), Err(Error::NonFinite { .. })));
        assert!(Projectivity::rotation(DVec3::ZERO, 1.0).is_err());
        assert!(Projectivity::rotation(DVec3::X, f64::INFINITY).is_err());
    }
}
