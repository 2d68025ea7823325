//! Lower degree for special reference planes (§5): random dual Bézier
//! developables of degree 3–5 with α, β through the generators at random
//! parameters (inside or outside the domain), or tangent planes there.
//! The reduced patch has degree 2m − 2 − min(kα, kβ); its rows are the
//! sections with α and β point by point (computed here independently from
//! the de Casteljau planes), pass through the point of regression at a
//! base point inside the domain, and its points lie on the tangent planes.

use developable::prelude::*;
use developable::{BaseParameter, ReferencePlane, to_tensor_product_reduced_with};
use glam::DVec4;
use proptest::prelude::*;

use crate::support::*;

/// Scale-free tolerance of the pointwise comparisons: the rows come from
/// wedges and one or two synthetic divisions (growth ≤ 1 per step) on
/// samples at least 1e-3 of the bound of their terms: ≲ 1e-12.
const GAP: f64 = 1e-9;

/// The two planes of the penultimate de Casteljau step at any real t
/// (extrapolation outside [0, 1]), and the tangent plane U(t).
fn penultimate(control: &[DVec4], t: f64) -> ([DVec4; 2], DVec4) {
    let mut v = control.to_vec();
    let n = v.len() - 1;
    for r in 1..n {
        for i in 0..=n - r {
            v[i] = (1.0 - t) * v[i] + t * v[i + 1];
        }
    }
    ([v[0], v[1]], (1.0 - t) * v[0] + t * v[1])
}

/// A plane through the generator at t (angle φ in the pencil of the two
/// penultimate planes), or the tangent plane U(t).
fn special_plane(control: &[DVec4], t: f64, phi: f64, tangent: bool) -> DVec4 {
    let ([a, b], u) = penultimate(control, t);
    if tangent {
        unit(u)
    } else {
        phi.cos() * unit(a) + phi.sin() * unit(b)
    }
}

fn removed_at(r: &ReducedPatch, plane: ReferencePlane) -> Vec<(f64, usize)> {
    r.removed
        .iter()
        .filter(|x| x.plane == plane)
        .map(|x| match x.t {
            BaseParameter::Finite(t) => (t, x.multiplicity),
            BaseParameter::Infinity => (f64::INFINITY, x.multiplicity),
        })
        .collect()
}

proptest! {
    #![proptest_config(config_with_rejects(CASES))]

    #[test]
    fn planes_through_generators_lower_the_degree(
        c in dual_bezier(3..=5, true),
        ta in -0.5f64..1.5,
        tb in -0.5f64..1.5,
        phi in prop::array::uniform2(0.0f64..std::f64::consts::PI),
        tangent in any::<[bool; 2]>(),
    ) {
        prop_assume!((ta - tb).abs() >= 0.05);
        let u = &c.curve;
        let m = u.degree();
        let control = u.control_vectors();
        let va = special_plane(control, ta, phi[0], tangent[0]);
        let vb = special_plane(control, tb, phi[1], tangent[1]);
        // A plane through g(t₀) at a small pencil angle ψ from the tangent
        // plane U(t₀) has the section C = U ∧ U′ ∧ γ = (t − t₀)·((ψ + κ(t − t₀))·R(t₀)
        // + O((t − t₀)²)): both leading terms are multiples of R(t₀), so C has a
        // second zero, up to O(δ³), at t₁ ≈ t₀ − ψ/κ, δ = |t₁ − t₀| (two tangents
        // of the cuspidal edge δ apart are coplanar to third order). For small ψ
        // γ contains g(t₁) within the removal tolerance and the row rightly loses
        // two factors (measured: ψ = 1e-5, t₁ − t₀ = 5.5e-5, a second base point);
        // for ψ = 1e-5 … 2e-3 the reduced row at t₁ measured 1e-11 … 1e-9
        // relative, so planes with ψ < 1e-3 are left out (about 6e-4 of them).
        for (v, t0, t) in [(va, ta, tangent[0]), (vb, tb, tangent[1])] {
            let u0 = unit(penultimate(control, t0).1);
            let psi = (unit(v) - unit(v).dot(u0) * u0).length();
            prop_assume!(t || psi >= 1e-3, "pencil angle from U(t₀): {:?}", (psi, t0));
        }
        let (alpha, beta) = (plane(va), plane(vb));
        let options = Conversion { allow_cuspidal_edge: true, ..Conversion::default() };
        let r = to_tensor_product_reduced_with(u, alpha, beta, &options);
        // A random plane through a generator often cuts another generator at
        // infinity (the section reaches infinity): the refusal is right.
        prop_assume!(!matches!(r, Err(Error::PatchAtInfinity { .. })), "{:?}", r);
        let r = r.map_err(fail)?;
        let (ka, kb) = (1 + tangent[0] as usize, 1 + tangent[1] as usize);
        prop_assert_eq!(r.surface.degrees(), (2 * m - 2 - ka.min(kb), 1));
        for (plane_id, t0, k) in [(ReferencePlane::Alpha, ta, ka), (ReferencePlane::Beta, tb, kb)] {
            let found = removed_at(&r, plane_id);
            prop_assert_eq!(found.len(), 1, "{:?}: {:?}", plane_id, found);
            prop_assert!((found[0].0 - t0).abs() <= 1e-6, "{:?}: {:?} vs {}", plane_id, found, t0);
            prop_assert_eq!(found[0].1, k);
        }
        // The rows are the sections point by point: Ã(t) ∝ U_l ∧ U_r ∧ α.
        let rows = [r.surface.column_curve(0).unwrap(), r.surface.column_curve(1).unwrap()];
        let mut checked = 0;
        for k in 0..=20 {
            let t = k as f64 / 20.0;
            let ([l, rr], tangent_plane) = penultimate(control, t);
            for (row, (gamma, t0)) in rows.iter().zip([(va, ta), (vb, tb)]) {
                let x = row.eval_homogeneous(t).unwrap();
                prop_assert!(incidence(gamma, x) <= GAP, "row off its plane at {}", t);
                prop_assert!(incidence(tangent_plane, x) <= GAP, "row off U({})", t);
                let section = wedge4(unit(l), unit(rr), gamma);
                if (t - t0).abs() < 0.02 || section.length() < 1e-3 {
                    continue;
                }
                checked += 1;
                prop_assert!(projective_gap(unit(section), unit(x)) <= GAP,
                    "row at {} is not the section: {} vs {}", t, x, section);
            }
            let x = r.surface.eval_homogeneous(t, 0.5).unwrap();
            prop_assert!(incidence(tangent_plane, x) <= GAP);
        }
        prop_assume!(checked >= 10, "too few well-conditioned samples");
        // At a base point inside the domain the reduced row is the point of regression.
        for (row, t0) in rows.iter().zip([ta, tb]) {
            if (0.0..=1.0).contains(&t0) && let Ok(p) = u.regression_point(t0) {
                let x = row.eval_homogeneous(t0).unwrap();
                let rp = p.homogeneous();
                prop_assert!(projective_gap(unit(rp), unit(x)) <= 1e-6,
                    "row at {} is {}, the point of regression {}", t0, x, rp);
            }
        }
    }
}

#[test]
fn class_three_gives_cubics_and_conics() {
    let u = osculating_planes();
    let options = Conversion {
        allow_cuspidal_edge: true,
        ..Conversion::default()
    };
    let control = u.control_vectors().to_vec();
    // Generators at 0.2 and 0.9: (3, 1); tangent planes: (2, 1); mixed: (3, 1).
    for (tangent, degree) in [([false, false], 3), ([true, true], 2), ([true, false], 3)] {
        // (φ chosen so that neither section reaches infinity.)
        let a = plane(special_plane(&control, 0.2, 1.8, tangent[0]));
        let b = plane(special_plane(&control, 0.9, 2.3, tangent[1]));
        let r = to_tensor_product_reduced_with(&u, a, b, &options).unwrap();
        assert_eq!(r.surface.degrees(), (degree, 1), "{tangent:?}");
        assert!(r.surface.developability_defect().unwrap() < 1e-12);
        // The plain conversion refuses these planes.
        assert!(matches!(
            u.to_tensor_product_with(a, b, &options),
            Err(Error::ReferenceContainsGenerator { .. })
        ));
    }
}

#[test]
fn generic_planes_keep_the_plain_net() {
    let u = general_cubic();
    let beta = pl(0.0, 0.0, 1.0, -0.5);
    let options = Conversion {
        allow_cuspidal_edge: true,
        ..Conversion::default()
    };
    let plain = u.to_tensor_product_with(Plane::XY, beta, &options).unwrap();
    let r = to_tensor_product_reduced_with(&u, Plane::XY, beta, &options).unwrap();
    assert!(r.removed.is_empty());
    assert_eq!(r.surface, plain);
}
