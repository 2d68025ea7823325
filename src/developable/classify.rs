//! Classification of a developable by the rank of its control planes:
//! plane, pencil, cone, cylinder or tangent surface ([Pottmann & Farin
//! 1995], §2 and §4; `MATH.md` §3).
//!
//! [Pottmann & Farin 1995]: https://doi.org/10.1016/0167-8396(94)00031-M

use glam::{DVec3, DVec4};

use super::svd::singular_values;
use crate::projective::DEPENDENCE_TOLERANCE;
use crate::{Line, Plane, PlaneCurve, Point};

/// Default tolerance of [`PlaneCurve::classify`]: a singular value ratio
/// σₖ/σ₁ ≤ 1e-10 of the normalized control planes counts as zero (see
/// [`Classification`]).
///
/// ```
/// use developable::CLASSIFICATION_TOLERANCE;
/// assert_eq!(CLASSIFICATION_TOLERANCE, 1e-10);
/// ```
pub const CLASSIFICATION_TOLERANCE: f64 = 1e-10;

/// What kind of developable a dual curve describes.
///
/// The tangent planes U(t) span the same linear space of ℝ⁴ as the control
/// planes Dᵢ*. Its dimension decides the kind: 1 — every tangent plane is
/// the same plane; 2 — the planes form a pencil through a line (no
/// surface); 3 — they all pass through one point, the vertex of a cone
/// (at infinity: a cylinder); 4 — a tangent surface of a twisted line of
/// regression.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum DevelopableKind {
    /// All tangent planes coincide with this plane.
    Plane(Plane),
    /// All tangent planes pass through this line (a degenerate surface).
    Pencil(Line),
    /// A cone with this finite vertex.
    Cone(Point),
    /// A cylinder whose generators have this direction.
    Cylinder(DVec3),
    /// A tangent surface: the line of regression is a twisted curve.
    Tangent,
}

impl DevelopableKind {
    /// "plane", "pencil", "cone", "cylinder" or "tangent".
    #[must_use]
    pub fn name(&self) -> &'static str {
        match self {
            DevelopableKind::Plane(_) => "plane",
            DevelopableKind::Pencil(_) => "pencil",
            DevelopableKind::Cone(_) => "cone",
            DevelopableKind::Cylinder(_) => "cylinder",
            DevelopableKind::Tangent => "tangent",
        }
    }
}

/// The result of a classification: the kind and the scale-free singular
/// value ratios it was decided on,
///
/// ```text
/// ratios = (σ₂/σ₁, σ₃/σ₁, σ₄/σ₁)   of the rows (n̂ᵢ, dᵢ/L) / ‖(n̂ᵢ, dᵢ/L)‖
/// ```
///
/// where Dᵢ* = (nᵢ, dᵢ) is scaled to unit normal n̂ᵢ and L is the largest
/// distance |dᵢ| of a control plane from the origin (1 if all pass
/// through it). Scaling space by 1/L (a similarity) makes the ratios
/// independent of the size of the model; σ₄/σ₁ then measures how far the
/// planes are from passing through one point, relative to the model's size.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Classification {
    /// The kind of surface.
    pub kind: DevelopableKind,
    /// (σ₂/σ₁, σ₃/σ₁, σ₄/σ₁).
    pub ratios: [f64; 3],
}

/// Classifies control plane vectors with a singular value tolerance.
pub(crate) fn classify_vectors(control: &[DVec4], tol: f64) -> Classification {
    let length = control
        .iter()
        .filter_map(|v| {
            let n = v.truncate().length();
            (n > DEPENDENCE_TOLERANCE * v.length()).then(|| v.w.abs() / n)
        })
        .fold(0.0_f64, f64::max);
    let length = if length > 0.0 && length.is_finite() {
        length
    } else {
        1.0
    };
    let rows: Vec<DVec4> = control
        .iter()
        .map(|v| {
            let n = v.truncate().length();
            let r = if n > DEPENDENCE_TOLERANCE * v.length() {
                (v.truncate() / n).extend(v.w / (n * length))
            } else {
                DVec4::new(0.0, 0.0, 0.0, v.w.signum())
            };
            r / r.length()
        })
        .collect();
    let (s, v) = singular_values(&rows);
    let ratios = [s[1] / s[0], s[2] / s[0], s[3] / s[0]];
    // Back from the scaled space: a row vector (n, d/L) ↔ plane (n, d·L);
    // a null vector (x, w) ↔ point (x, w/L).
    let point = |v: DVec4| Point::try_from_homogeneous(v.truncate().extend(v.w / length));
    let plane = |v: DVec4| Plane::try_from_homogeneous(v.truncate().extend(v.w * length));
    let kind = if !(ratios[0] > tol) {
        plane(v[0]).map(DevelopableKind::Plane).ok()
    } else if !(ratios[1] > tol) {
        match (point(v[2]), point(v[3])) {
            (Ok(a), Ok(b)) => Line::from_points(a, b).map(DevelopableKind::Pencil),
            _ => None,
        }
    } else if !(ratios[2] > tol) {
        point(v[3]).ok().map(|x| {
            if x.is_at_infinity() {
                let d = x.homogeneous().truncate();
                DevelopableKind::Cylinder(d / d.length())
            } else {
                DevelopableKind::Cone(x)
            }
        })
    } else {
        Some(DevelopableKind::Tangent)
    };
    Classification {
        kind: kind.unwrap_or(DevelopableKind::Tangent),
        ratios,
    }
}

/// Classification of any curve of planes (see [`PlaneCurve::classify`]).
pub(crate) fn classify<C: PlaneCurve + ?Sized>(curve: &C, tol: f64) -> Classification {
    classify_vectors(curve.control_vectors(), tol)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn planes_through(x: DVec4, normals: &[DVec3]) -> Vec<DVec4> {
        normals
            .iter()
            .map(|n| {
                // n·p + d·w = 0 for the point x = (p, w).
                let d = if x.w != 0.0 {
                    -n.dot(x.truncate()) / x.w
                } else {
                    1.0
                };
                n.extend(d)
            })
            .collect()
    }

    #[test]
    fn kinds() {
        let normals = [
            DVec3::new(1.0, 0.0, 1.0),
            DVec3::new(0.0, 1.0, 1.0),
            DVec3::new(-1.0, 0.2, 1.0),
            DVec3::new(0.3, -1.0, 1.0),
        ];
        let vertex = DVec4::new(100.0, -50.0, 20.0, 1.0);
        let c = classify_vectors(&planes_through(vertex, &normals), CLASSIFICATION_TOLERANCE);
        match c.kind {
            DevelopableKind::Cone(x) => {
                assert!((x.to_cartesian().unwrap() - vertex.truncate()).length() < 1e-9)
            }
            k => panic!("{k:?} {:?}", c.ratios),
        }
        // A cylinder along z: normals perpendicular to z.
        let cyl: Vec<DVec4> = (0..4)
            .map(|i| {
                let a = i as f64;
                DVec4::new(a.cos(), a.sin(), 0.0, -2.0)
            })
            .collect();
        match classify_vectors(&cyl, CLASSIFICATION_TOLERANCE).kind {
            DevelopableKind::Cylinder(d) => assert!(d.cross(DVec3::Z).length() < 1e-14),
            k => panic!("{k:?}"),
        }
        let twisted = [
            DVec4::new(0.0, 0.0, -1.0, 0.0),
            DVec4::new(0.0, 1.0, -1.0, 0.0),
            DVec4::new(-1.0, 2.0, -1.0, 0.0),
            DVec4::new(-3.0, 3.0, -1.0, 1.0),
        ];
        assert_eq!(
            classify_vectors(&twisted, CLASSIFICATION_TOLERANCE).kind,
            DevelopableKind::Tangent
        );
        let pencil = [DVec4::X, DVec4::Y, DVec4::new(1.0, 1.0, 0.0, 0.0)];
        match classify_vectors(&pencil, CLASSIFICATION_TOLERANCE).kind {
            DevelopableKind::Pencil(l) => assert!(l.lies_in(Plane::YZ) && l.lies_in(Plane::ZX)),
            k => panic!("{k:?}"),
        }
        let same = [DVec4::Z, 2.0 * DVec4::Z];
        assert!(matches!(
            classify_vectors(&same, CLASSIFICATION_TOLERANCE).kind,
            DevelopableKind::Plane(_)
        ));
    }

    #[test]
    fn near_the_cone_boundary() {
        let normals = [
            DVec3::new(1.0, 0.0, 1.0),
            DVec3::new(0.0, 1.0, 1.0),
            DVec3::new(-1.0, 0.2, 1.0),
            DVec3::new(0.3, -1.0, 1.0),
        ];
        let mut v = planes_through(DVec4::new(1.0, 2.0, -1.0, 1.0), &normals);
        // Move one plane off the vertex by δ (relative to the model size).
        let base = v[3];
        for (delta, cone) in [(1e-12, true), (1e-8, false)] {
            v[3] = base + DVec4::new(0.0, 0.0, 0.0, delta * 3.0);
            let c = classify_vectors(&v, CLASSIFICATION_TOLERANCE);
            assert_eq!(
                matches!(c.kind, DevelopableKind::Cone(_)),
                cone,
                "δ = {delta}: {:?}",
                c
            );
        }
    }
}
