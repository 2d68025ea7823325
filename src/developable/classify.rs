//! Classification of a developable by the rank of its control planes:
//! plane, pencil, cone, cylinder or tangent surface ([Pottmann & Farin
//! 1995], §2 and §4; [notes](crate::math) §3).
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
    ///
    /// ```
    /// use developable::{DevelopableKind, DualBezier, PlaneCurve};
    /// use glam::DVec4;
    /// let u = DualBezier::new(vec![DVec4::new(0.0, 0.0, -1.0, 0.0), DVec4::new(0.0, 1.0, -1.0, 0.0),
    ///     DVec4::new(-1.0, 2.0, -1.0, 0.0), DVec4::new(-3.0, 3.0, -1.0, 1.0)]).unwrap();
    /// assert_eq!(u.classify().kind.name(), "tangent");
    /// assert_eq!(DevelopableKind::Tangent.name(), "tangent");
    /// ```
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
/// where Dᵢ* = (nᵢ, dᵢ) is scaled to unit normal n̂ᵢ, the origin is first
/// moved to the model's centre c (the least-squares point of the planes:
/// the vertex of a cone, a point of a cylinder's axis), dᵢ is the distance
/// of plane i from c, and L the largest such distance (1 if all pass
/// through c). Translating to c and scaling by 1/L (a similarity) makes the
/// ratios independent of the position and size of the model; σ₄/σ₁ then
/// measures how far the planes are from passing through one point,
/// relative to the model's size. L is at least 8ε/τ times the coordinates'
/// own size S = max(‖c‖, |dᵢ|), so that their rounding (a few ε·S) stays
/// below the tolerance; at the default τ a model farther than about 5·10⁴
/// of its sizes from the origin is judged on that coarser scale. A cone has
/// no size of its own — all its planes
/// pass through c — so a nearly conical set of planes is judged against
/// that floor; when the size of the model is known (the extent of the
/// patch between the reference planes, say), pass it to
/// [`PlaneCurve::classify_with_size`](crate::PlaneCurve::classify_with_size). A cone whose vertex lies farther than L/τ from c
/// (|w| ≤ τ for the unit null vector) is reported as a cylinder.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Classification {
    /// The kind of surface.
    pub kind: DevelopableKind,
    /// (σ₂/σ₁, σ₃/σ₁, σ₄/σ₁).
    pub ratios: [f64; 3],
}

/// The rounding error of a shifted plane distance relative to the scale of
/// the coordinates, 8ε (see [`classify_vectors`]).
const NOISE: f64 = 8.0 * f64::EPSILON;

/// The centre of a set of Euclidean-normalized planes (n̂ᵢ, d̂ᵢ): the
/// least-squares point of minimum norm, x = −N⁺d̂ with N the matrix of rows
/// n̂ᵢ (pseudo-inverse through the SVD, singular values below 1e-8·σ₁
/// dropped). It is the vertex of a cone, a point of the axis of a cylinder,
/// and otherwise a point the planes pass close to — a centre tied to the
/// model, so that the classification does not depend on where the origin is.
fn centre(units: &[DVec4]) -> DVec3 {
    let normals: Vec<DVec4> = units.iter().map(|u| u.truncate().extend(0.0)).collect();
    let (s, v) = singular_values(&normals);
    let mut x = DVec3::ZERO;
    for k in 0..3 {
        if !(s[k] > 1e-8 * s[0]) {
            continue;
        }
        let vk = v[k].truncate();
        let dot: f64 = units.iter().map(|u| u.truncate().dot(vk) * -u.w).sum();
        x += dot / (s[k] * s[k]) * vk;
    }
    if x.is_finite() { x } else { DVec3::ZERO }
}

/// Classifies control plane vectors with a singular value tolerance.
#[cfg(test)]
pub(crate) fn classify_vectors(control: &[DVec4], tol: f64) -> Classification {
    classify_scaled(control, tol, None)
}

/// Classifies control plane vectors with a singular value tolerance and,
/// optionally, the model's size as the normalizing length L.
pub(crate) fn classify_scaled(control: &[DVec4], tol: f64, size: Option<f64>) -> Classification {
    // Euclidean normalization V/‖n‖ (rescaled first, so nothing overflows);
    // planes at infinity keep (0, 0, 0, ±1).
    let units: Vec<Option<DVec4>> = control
        .iter()
        .map(|v| {
            let v = crate::projective::rescaled(*v);
            let n = v.truncate().length();
            (n > DEPENDENCE_TOLERANCE * v.length()).then(|| v / n)
        })
        .collect();
    let finite: Vec<DVec4> = units.iter().flatten().copied().collect();
    // Move the origin to the model's centre c: d′ = n̂·c + d̂, then scale by
    // L = max |d′| (a similarity of space, which leaves the kind unchanged).
    let c = centre(&finite);
    let shifted = |u: DVec4| u.truncate().extend(u.truncate().dot(c) + u.w);
    // L is floored at 8ε·S/τ with S = max(‖c‖, |d̂ᵢ|) the coordinates' own
    // scale: the shifted distances carry rounding errors of a few ε·S, which
    // must stay below τ·L (for a cone they are nothing but that noise).
    let coordinates = finite.iter().map(|u| u.w.abs()).fold(c.length(), f64::max);
    let length = match size {
        Some(l) => l,
        None => finite
            .iter()
            .map(|u| shifted(*u).w.abs())
            .fold(NOISE * coordinates / tol.max(NOISE), f64::max),
    };
    let length = if length > 0.0 && length.is_finite() {
        length
    } else {
        1.0
    };
    let rows: Vec<DVec4> = units
        .iter()
        .zip(control)
        .map(|(u, v)| {
            let r = match u {
                Some(u) => {
                    let s = shifted(*u);
                    s.truncate().extend(s.w / length)
                }
                None => DVec4::new(0.0, 0.0, 0.0, v.w.signum()),
            };
            r / r.length()
        })
        .collect();
    let (s, v) = singular_values(&rows);
    let ratios = [s[1] / s[0], s[2] / s[0], s[3] / s[0]];
    // Back from the normalized space: a row (n, d′/L) is the plane
    // (n, d′·L − n·c); a null vector (x, w) is the point (x + c·w/L, w/L).
    let point = |v: DVec4| {
        let w = v.w / length;
        Point::from_homogeneous((v.truncate() + c * w).extend(w))
    };
    let plane = |v: DVec4| {
        let n = v.truncate();
        Plane::from_homogeneous(n.extend(v.w * length - n.dot(c)))
    };
    let kind = if !(ratios[0] > tol) {
        plane(v[0]).map(DevelopableKind::Plane).ok()
    } else if !(ratios[1] > tol) {
        match (point(v[2]), point(v[3])) {
            (Ok(a), Ok(b)) => Line::from_points(a, b).map(DevelopableKind::Pencil),
            _ => None,
        }
    } else if !(ratios[2] > tol) {
        // The vertex (x, w) of unit length in the normalized space lies at
        // distance ≈ L/|w| from the centre: a cylinder when that exceeds L/τ.
        let null = v[3];
        if !(null.w.abs() > tol) {
            let d = null.truncate();
            Some(DevelopableKind::Cylinder(d / d.length()))
        } else {
            point(null).ok().map(DevelopableKind::Cone)
        }
    } else {
        Some(DevelopableKind::Tangent)
    };
    Classification {
        kind: kind.unwrap_or(DevelopableKind::Tangent),
        ratios,
    }
}

/// Classification of any curve of planes (see [`PlaneCurve::classify`]).
pub(crate) fn classify<C: PlaneCurve>(curve: &C, tol: f64, size: Option<f64>) -> Classification {
    classify_scaled(curve.control_vectors(), tol, size)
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
        // A cone has no size of its own: judge it at the model size 1.
        for (delta, cone) in [(1e-12, true), (1e-8, false)] {
            v[3] = base + DVec4::new(0.0, 0.0, 0.0, delta * 3.0);
            let c = classify_scaled(&v, CLASSIFICATION_TOLERANCE, Some(1.0));
            assert_eq!(
                matches!(c.kind, DevelopableKind::Cone(_)),
                cone,
                "δ = {delta}: {:?}",
                c
            );
        }
    }
}

#[cfg(test)]
mod invariance {
    use super::*;

    #[test]
    fn translation_does_not_change_the_ratios() {
        let planes = [
            DVec4::new(0.0, 0.0, -1.0, 0.0),
            DVec4::new(0.0, 1.0, -1.0, 0.0),
            DVec4::new(-1.0, 2.0, -1.0, 0.0),
            DVec4::new(-3.0, 3.0, -1.0, 1.0),
        ];
        let base = classify_vectors(&planes, CLASSIFICATION_TOLERANCE);
        for shift in [DVec3::new(1e3, 5e2, 0.0), DVec3::new(-2e2, 0.0, 7e2)] {
            // Plane (n, d) moved by s: (n, d − n·s).
            let moved: Vec<DVec4> = planes
                .iter()
                .map(|v| v.truncate().extend(v.w - v.truncate().dot(shift)))
                .collect();
            let c = classify_vectors(&moved, CLASSIFICATION_TOLERANCE);
            assert_eq!(c.kind, DevelopableKind::Tangent);
            for (a, b) in c.ratios.iter().zip(base.ratios) {
                assert!((a - b).abs() < 1e-9, "{:?} vs {:?}", c.ratios, base.ratios);
            }
        }
    }
}
