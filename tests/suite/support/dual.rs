//! Random dual Bézier and dual B-spline developables built from control
//! planes and frame planes on their legs, the operations the properties
//! need on both curve types, and reference planes across the generators.

use std::ops::RangeInclusive;

use developable::{
    Conversion, DualBSpline, DualBezier, Error, Plane, PlaneCurve, Projectivity, RationalCurve,
    RationalSurface, ToTensorProduct, projective_distance,
};
use glam::{DVec3, DVec4};
use proptest::collection::vec;
use proptest::prelude::*;

use super::{dual_knot_vector, factor, plane, plane_vector, spans};

// ---------------------------------------------------------------------------
// Developables from control planes and frame planes
// ---------------------------------------------------------------------------

/// Coefficients (a, b) of a frame plane F = a·Dᵢ + b·Dᵢ₊₁ on its leg:
/// magnitudes in [1/2, 2], both positive or of random signs. With the
/// plane scales of [`planes_and_frames`] the weight ratio of a leg stays
/// within a few hundred, so the normalized vectors of a degree-5 curve stay
/// within a range that double precision handles without loss.
fn frame_coefficients(signed: bool) -> impl Strategy<Value = (f64, f64)> {
    (0.5f64..2.0, 0.5f64..2.0, any::<bool>(), any::<bool>()).prop_map(move |(a, b, sa, sb)| {
        if signed {
            (if sa { a } else { -a }, if sb { b } else { -b })
        } else {
            (a, b)
        }
    })
}

/// A developable given by its control planes and frame planes, with the
/// curve `from_frames` built from them.
#[derive(Clone, Debug)]
pub struct Framed<C> {
    /// The curve (normalized control vectors).
    pub curve: C,
    /// The control planes as given (arbitrary scales).
    #[expect(dead_code, reason = "only printed (Debug) with a failing case")]
    pub planes: Vec<Plane>,
    /// The frame planes as given, Fᵢ = a·Dᵢ + b·Dᵢ₊₁.
    pub frames: Vec<Plane>,
}

/// Control planes (scaled by random factors of either sign, magnitude in
/// [1/4, 4]: `from_frames` must not care) and frame planes on their legs;
/// consecutive planes are kept apart (projective distance ≥ 0.2), since a
/// leg of two nearly equal planes is ill-conditioned.
fn planes_and_frames(
    count: usize,
    signed: bool,
) -> impl Strategy<Value = (Vec<Plane>, Vec<Plane>)> {
    (
        vec(plane_vector(), count),
        vec(factor(0.25..4.0), count),
        vec(frame_coefficients(signed), count - 1),
    )
        .prop_filter("consecutive control planes too close", |(d, _, _)| {
            d.windows(2).all(|w| projective_distance(w[0], w[1]) >= 0.2)
        })
        .prop_map(|(d, s, ab)| {
            let d: Vec<DVec4> = d.iter().zip(&s).map(|(v, f)| *v * *f).collect();
            let frames = ab
                .iter()
                .enumerate()
                .map(|(i, &(a, b))| plane(a * d[i] + b * d[i + 1]))
                .collect();
            (d.into_iter().map(plane).collect(), frames)
        })
}

/// A random dual Bézier developable of degree in `degrees`, built with
/// [`DualBezier::from_frames`] from random control planes and frame planes
/// on their legs (coefficients positive, or of random sign when `signed`).
pub fn dual_bezier(
    degrees: RangeInclusive<usize>,
    signed: bool,
) -> impl Strategy<Value = Framed<DualBezier>> {
    degrees
        .prop_flat_map(move |m| planes_and_frames(m + 1, signed))
        .prop_map(|(planes, frames)| Framed {
            curve: DualBezier::from_frames(&planes, &frames).expect("frames on their legs"),
            planes,
            frames,
        })
}

/// A random dual B-spline developable of degree in `degrees` over
/// [`dual_knot_vector`], from control planes and frame planes on their legs.
pub fn dual_bspline(
    degrees: RangeInclusive<usize>,
    signed: bool,
    max_mult: fn(usize) -> usize,
) -> impl Strategy<Value = Framed<DualBSpline>> {
    degrees
        .prop_flat_map(move |m| dual_knot_vector(m, max_mult))
        .prop_flat_map(move |kv| {
            let n = kv.control_count();
            (Just(kv), planes_and_frames(n, signed))
        })
        .prop_map(|(kv, (planes, frames))| Framed {
            curve: DualBSpline::from_frames(kv, &planes, &frames).expect("frames on their legs"),
            planes,
            frames,
        })
}

// ---------------------------------------------------------------------------
// Conversion on both curve types
// ---------------------------------------------------------------------------

/// The operations the properties need, on dual Bézier and B-spline curves:
/// what `PlaneCurve` offers for both, written once, and the two
/// constructions that differ by type.
pub trait Developable: PlaneCurve + std::fmt::Debug {
    /// `to_tensor_product_with` with the ratio λ, a patch with a cuspidal
    /// edge included (the properties check the formula, which holds there
    /// too; `cuspidal_intervals` has its own properties).
    fn convert(&self, alpha: Plane, beta: Plane, ratio: f64) -> Result<RationalSurface, Error> {
        let options = Conversion {
            ratio,
            allow_cuspidal_edge: true,
        };
        self.to_tensor_product_with(alpha, beta, &options)
    }
    /// The homogeneous values of `section(γ)` at the parameters.
    fn section_values(&self, gamma: Plane, ts: &[f64]) -> Result<Vec<DVec4>, Error> {
        let c = self.section(gamma)?;
        ts.iter().map(|&t| c.eval_homogeneous(t)).collect()
    }
    /// `section_lines(γ)`: the traces of the control and frame planes.
    fn lines(&self, gamma: Plane) -> Result<developable::SectionLines, Error> {
        self.section_lines(gamma)
    }
    /// The image under a projective map: control vectors M⁻ᵀ·Dᵢ exactly.
    fn mapped(&self, map: &Projectivity) -> Self;
    /// The control vectors of the library's `transformed(map)`.
    fn transformed_by_library(&self, map: &Projectivity) -> Result<Vec<DVec4>, Error>;
}

impl Developable for DualBezier {
    fn mapped(&self, map: &Projectivity) -> Self {
        DualBezier::new(mapped_planes(self.control_vectors(), map)).expect("invertible map")
    }
    fn transformed_by_library(&self, map: &Projectivity) -> Result<Vec<DVec4>, Error> {
        Ok(self.transformed(map)?.control_vectors().to_vec())
    }
}

impl Developable for DualBSpline {
    fn mapped(&self, map: &Projectivity) -> Self {
        DualBSpline::new(
            self.knots().clone(),
            mapped_planes(self.control_vectors(), map),
        )
        .expect("invertible map")
    }
    fn transformed_by_library(&self, map: &Projectivity) -> Result<Vec<DVec4>, Error> {
        Ok(self.transformed(map)?.control_vectors().to_vec())
    }
}

/// The plane vectors M⁻ᵀ·Dᵢ (the image of a curve of planes under M, by
/// the definition of `docs/math.md` §1, with no rescaling).
pub fn mapped_planes(control: &[DVec4], map: &Projectivity) -> Vec<DVec4> {
    let m = map.inverse_transpose();
    control.iter().map(|v| m * *v).collect()
}

/// Whether a conversion error is one of the geometric rejections of a
/// particular pair of reference planes (a patch through infinity, a base
/// point), as opposed to a failure of the library.
pub fn is_reference_rejection(e: &Error) -> bool {
    matches!(
        e,
        Error::PatchAtInfinity { .. }
            | Error::ReferenceContainsGenerator { .. }
            | Error::SharedGenerator { .. }
    )
}

// ---------------------------------------------------------------------------
// Reference planes across the generators
// ---------------------------------------------------------------------------

/// Raw material for two reference planes: unit-ish perturbations of the
/// normal and offsets along it.
#[derive(Clone, Copy, Debug)]
pub struct ReferenceSeeds {
    /// Perturbations of the two normals.
    pub tilt: [DVec3; 2],
    /// Offsets of α (negative) and β (positive) along the mean generator.
    pub offset: [f64; 2],
    /// Whether to negate the plane vectors of α and β (the same planes,
    /// oriented either way: the raw rows' weights then get either sign).
    pub flip: [bool; 2],
}

/// Random [`ReferenceSeeds`]: tilts in [−0.6, 0.6]³, offsets in ±[0.3, 2],
/// random orientations.
pub fn reference_seeds() -> impl Strategy<Value = ReferenceSeeds> {
    (
        prop::array::uniform3(-0.6f64..0.6),
        prop::array::uniform3(-0.6f64..0.6),
        0.3f64..2.0,
        0.3f64..2.0,
        any::<[bool; 2]>(),
    )
        .prop_map(|(a, b, oa, ob, flip)| ReferenceSeeds {
            tilt: [DVec3::from_array(a), DVec3::from_array(b)],
            offset: [-oa, ob],
            flip,
        })
}

/// Unit directions n(U(t)) × n(U′(t)) of the generators at dense samples
/// (64 per span and the span ends); `None` if one vanishes (a generator at
/// infinity, or U(t), U′(t) with parallel normals).
pub fn generator_directions<C: RationalCurve + ?Sized>(c: &C) -> Option<Vec<DVec3>> {
    let mut out = Vec::new();
    for (a, b) in spans(c) {
        for k in 0..=64 {
            // Stay a hair inside the span: one-sided derivatives at knots.
            let s = 1e-9 + (1.0 - 2e-9) * k as f64 / 64.0;
            let mut d = [DVec4::ZERO; 2];
            c.derivatives_into(a + s * (b - a), &mut d).ok()?;
            let g = d[0].truncate().cross(d[1].truncate());
            let scale = d[0].truncate().length() * d[1].truncate().length();
            if !(g.length() > 1e-6 * scale) {
                return None;
            }
            out.push(g / g.length());
        }
    }
    Some(out)
}

/// Two reference planes α, β across the generators: a normal n0 making a
/// positive angle with every generator direction (their normalized mean,
/// when that works: margin = min cos ≥ 0.1), tilted at random by at most
/// half the margin, so that no generator is parallel to α or β and the
/// patch between them is finite; the planes pass through the points at the
/// two random offsets along the middle generator from its point nearest
/// the origin. `None` when the generators have no such common transversal
/// direction (they turn by about a half-turn or more) or one lies at
/// infinity.
pub fn reference_planes<C: PlaneCurve>(c: &C, seeds: &ReferenceSeeds) -> Option<(Plane, Plane)> {
    let dirs = generator_directions(c)?;
    let mean: DVec3 = dirs.iter().copied().sum();
    let n0 = mean.try_normalize()?;
    let margin = dirs
        .iter()
        .map(|d| n0.dot(*d))
        .fold(f64::INFINITY, f64::min);
    if !(margin >= 0.1) {
        return None;
    }
    let (a, b) = c.domain();
    let g = c.generator(0.5 * (a + b)).ok()?;
    let d = g.direction();
    if !(d.length() > 1e-6 * g.moment().length()) {
        return None;
    }
    // Point of the line nearest the origin: d × m / ‖d‖².
    let p0 = d.cross(g.moment()) / d.length_squared();
    let d = d / d.length();
    let make = |k: usize| {
        let n = n0 + 0.5 * margin * seeds.tilt[k] / 1.04;
        let p = p0 + seeds.offset[k] * d;
        let h = Plane::from_point_normal(p, n).ok()?;
        Some(if seeds.flip[k] {
            plane(-h.homogeneous())
        } else {
            h
        })
    };
    Some((make(0)?, make(1)?))
}
