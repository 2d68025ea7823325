//! The tensor-product conversion of random dual Bézier and dual B-spline
//! developables: Gaussian curvature 0 (|K|·L² and the exact
//! `developability_defect`), every surface point on its tangent plane U(t)
//! and on U′(t), boundary rows in α and β, the u-lines equal the dual
//! curve's generators, the row ratio only reparameterizes the generators,
//! conversion commutes with projective maps, the NURBS conversion is the
//! per-span Bézier conversion (span factor 1/h) with knot multiplicities
//! m − 1 + μ inside and 2m − 1 at the ends.

use developable::{DualBSpline, DualBezier, Line, RationalCurve, projective_distance};
use glam::{DVec3, DVec4};
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;

use super::{DEVELOPABLE_CASES, INCIDENCE, enough, patch, point_scale, usable};
use crate::support::*;

// ---------------------------------------------------------------------------
// Developability: K = 0
// ---------------------------------------------------------------------------

/// Threshold of the scale-free curvature |K|·L². For a developable K is
/// rounding noise: with N = `S_uu`·n and M = `S_tu`·n zero up to a relative
/// error δ ≈ 1e-13 of the second derivatives, K ≈ L·N/‖`S_t` × `S_u`‖², and on
/// the samples kept (away from the line of regression and from infinity,
/// see `check_flat`) it stays far below the threshold (measured: at most
/// 1.3e-10 over 3000 random cases). A non-developable ruled surface of size L has |K|·L² of order
/// 1e-2 … 1 (z = xy over [0, 1]²: about 3).
const CURVATURE: f64 = 1e-7;

/// Tolerance of the exact check `developability_defect` (|det[A, A′, B, B′]|
/// with unit columns, 0 ≤ δ ≤ 1): rows well-conditioned to three digits
/// make it ≲ 1e-12; a skew ruled surface gives δ of order 0.1 … 1.
const DEFECT: f64 = 1e-9;

/// The converted surface is developable: the exact defect
/// det[A, A′, B, B′] ≈ 0 of its two rows, and K = 0 at Cartesian samples.
fn check_flat<D: Developable>(c: &D, seeds: &ReferenceSeeds) -> Result<(), TestCaseError> {
    let (alpha, beta, s) = patch(c, seeds)?;
    // Assumption: both rows are well-conditioned, ‖A(t)‖ ≥ 1e-3·max‖Aₖ‖ —
    // near a base point a row is the difference of much larger terms, and
    // the unit columns of the defect carry its relative error.
    let rows = [s.column_curve(0).unwrap(), s.column_curve(1).unwrap()];
    let ts = interior_params(c, &SAMPLES);
    for row in &rows {
        let worst = ts
            .iter()
            .map(|&t| row.eval_homogeneous(t).unwrap().length() / row.scale())
            .fold(f64::INFINITY, f64::min);
        prop_assume!(worst >= 1e-3, "a row comes close to a base point");
    }
    let defect = s.developability_defect().map_err(fail)?;
    prop_assert!(defect <= DEFECT, "developability defect {defect:e}");

    // The Cartesian check: K at samples away from the line of regression
    // and from infinity. L is the size of the finite part sampled.
    let us = [0.1, 0.3, 0.5, 0.7, 0.9];
    let mut finite = Vec::new();
    for &t in &ts {
        for &u in &us {
            let x = s.eval_homogeneous(t, u).unwrap();
            if !(x.w.abs() >= 1e-2 * x.length()) {
                continue; // far out or at infinity: Cartesian values lose digits
            }
            if let Ok(d) = s.cartesian_partials(t, u) {
                finite.push((t, u, d));
            }
        }
    }
    let (lo, hi) = finite.iter().fold(
        (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY)),
        |(lo, hi), (_, _, d)| (lo.min(d.point), hi.max(d.point)),
    );
    let size = (hi - lo).length();
    let (a, b) = c.domain();
    // Near the line of regression the tangent plane is ill-conditioned:
    // there S_t becomes parallel to the generator S_u (tangent surfaces) or
    // vanishes (at a cone's vertex). Keep the samples where the component
    // of S_t across the generator is at least 1e-2 of its typical size
    // L/(b − a), and the angle between S_t and S_u is at least 1e-2.
    let kept: Vec<_> = finite
        .into_iter()
        .filter(|(_, _, d)| {
            let cross = d.s_t.cross(d.s_u).length();
            let sine = cross / (d.s_t.length() * d.s_u.length());
            let across = cross / d.s_u.length();
            sine >= 1e-2 && across * (b - a) >= 1e-2 * size
        })
        .collect();
    enough(kept.len(), ts.len() * us.len(), "curvature samples")?;
    for (t, u, d) in &kept {
        let k = d.gaussian_curvature();
        prop_assert!(k.is_some(), "no curvature at ({t}, {u})");
        let k = k.unwrap();
        prop_assert!(
            k.abs() * size * size <= CURVATURE,
            "|K|·L² = {:e} at ({t}, {u}) (K = {k:e}, L = {size}, α = {alpha:?}, β = {beta:?})",
            k.abs() * size * size
        );
    }
    Ok(())
}

// ---------------------------------------------------------------------------
// Incidences of the surface with the dual curve
// ---------------------------------------------------------------------------

/// Every S(t, u) lies on U(t) and on U′(t) (so on the generator
/// U(t) ∩ U′(t)), homogeneously: |U·X| ≤ tol·‖U‖‖X‖.
fn check_tangent_planes<D: Developable>(
    c: &D,
    seeds: &ReferenceSeeds,
) -> Result<(), TestCaseError> {
    let (alpha, beta, s) = patch(c, seeds)?;
    let scale = point_scale(c, alpha, beta);
    let ts = interior_params(c, &SAMPLES);
    let mut checked = 0;
    for &t in &ts {
        let u0 = c.eval_homogeneous(t).unwrap();
        let u1 = c.derivative(t, 1).unwrap();
        if !(usable(u0, c.scale()) && usable(u1, c.scale())) {
            continue;
        }
        for &u in &U_SAMPLES {
            let x = s.eval_homogeneous(t, u).unwrap();
            if !usable(x, scale) {
                continue;
            }
            checked += 1;
            let (a, b) = (incidence(u0, x), incidence(u1, x));
            prop_assert!(a <= INCIDENCE, "S({t}, {u}) off U(t): {a:e}");
            prop_assert!(b <= INCIDENCE, "S({t}, {u}) off U′(t): {b:e}");
        }
    }
    enough(checked, ts.len() * U_SAMPLES.len(), "tangent plane samples")
}

/// The row u = 0 lies in α and the row u = 1 in β (the boundary curves
/// and every control point of the two control columns), the rows are the
/// sections `section(α)`, `section(β)`, and u ∈ [0, 1] spans the finite
/// segment of each generator between α and β (for either orientation of
/// the two plane vectors).
fn check_boundaries<D: Developable>(c: &D, seeds: &ReferenceSeeds) -> Result<(), TestCaseError> {
    let (alpha, beta, s) = patch(c, seeds)?;
    let scale = point_scale(c, alpha, beta);
    prop_assert_eq!(s.degrees(), (2 * c.degree() - 2, 1));
    prop_assert_eq!(s.domain_t(), c.domain());
    prop_assert_eq!(s.domain_u(), (0.0, 1.0));
    for (j, gamma) in [(0usize, alpha), (1, beta)] {
        let g = gamma.homogeneous();
        for (i, p) in s.column(j).unwrap().iter().enumerate() {
            if usable(*p, scale) {
                let e = incidence(g, *p);
                prop_assert!(
                    e <= INCIDENCE,
                    "control point ({i}, {j}) off its plane: {e:e}"
                );
            }
        }
        let mut ts = interior_params(c, &SAMPLES);
        ts.extend([c.domain().0, c.domain().1]);
        for t in ts {
            let x = s.eval_homogeneous(t, j as f64).unwrap();
            if usable(x, scale) {
                let e = incidence(g, x);
                prop_assert!(e <= INCIDENCE, "S({t}, {j}) off its plane: {e:e}");
            }
        }
    }
    // The rows are the sections (`section(γ)`): one common factor ±1 (the
    // ratio is 1; only the orientation may differ).
    let ts = interior_params(c, &SAMPLES);
    for (j, gamma) in [(0.0, alpha), (1.0, beta)] {
        let f = c.section_values(gamma, &ts).map_err(fail)?;
        let g: Vec<DVec4> = ts
            .iter()
            .map(|&t| s.eval_homogeneous(t, j).unwrap())
            .collect();
        let fs = f.iter().map(|v| v.length()).fold(0.0, f64::max);
        let lambda = assert_proportional(&f, &g, fs, scale, 1e-12, "row and section")?;
        prop_assert!(
            (lambda.abs() - 1.0).abs() <= 1e-9,
            "row u = {j} = {lambda}·section"
        );
    }
    // u ∈ [0, 1] runs through the finite segment between α and β: the two
    // rows' weights have one sign at every t (the patch was accepted, so
    // no weight vanishes), and S(t, u) is a convex combination of the
    // Cartesian end points.
    for t in interior_params(c, &SAMPLES) {
        let (x0, x1) = (
            s.eval_homogeneous(t, 0.0).unwrap(),
            s.eval_homogeneous(t, 1.0).unwrap(),
        );
        prop_assert!(
            x0.w * x1.w > 0.0,
            "weights {} and {} at t = {t}",
            x0.w,
            x1.w
        );
        if !(x0.w.abs() >= 1e-3 * x0.length() && x1.w.abs() >= 1e-3 * x1.length()) {
            continue; // far out: Cartesian coordinates lose digits
        }
        let (p0, p1) = (x0.truncate() / x0.w, x1.truncate() / x1.w);
        let d = p1 - p0;
        if !(d.length() >= 1e-6 * p0.length().max(p1.length())) {
            continue;
        }
        for &u in &U_SAMPLES {
            let x = s.eval_homogeneous(t, u).unwrap();
            let p = x.truncate() / x.w;
            let v = (p - p0).dot(d) / d.length_squared();
            // Cartesian values of size ≤ 1e3 of the model: ≲ 1e-12 relative.
            prop_assert!(
                (-1e-9..=1.0 + 1e-9).contains(&v),
                "S({t}, {u}) at {v} of the segment between α and β"
            );
            let off = (p - p0 - v * d).length() / d.length();
            prop_assert!(off <= 1e-9, "S({t}, {u}) off the segment: {off:e}");
        }
    }
    Ok(())
}

/// The u-lines of the surface are the generators of the dual curve:
/// `generator(t)` contains S(t, 0) and S(t, 1), and the line through them
/// coincides with it.
fn check_generators<D: Developable>(c: &D, seeds: &ReferenceSeeds) -> Result<(), TestCaseError> {
    let (alpha, beta, s) = patch(c, seeds)?;
    let scale = point_scale(c, alpha, beta);
    let ts = interior_params(c, &SAMPLES);
    let mut checked = 0;
    for &t in &ts {
        let [a, b] = c.penultimate(t).unwrap();
        if !(projective_distance(a, b) >= 1e-3) {
            continue; // the two planes nearly coincide: the generator is ill-conditioned
        }
        let g = c.generator(t).map_err(fail)?;
        let (x0, x1) = (
            s.eval_homogeneous(t, 0.0).unwrap(),
            s.eval_homogeneous(t, 1.0).unwrap(),
        );
        if !(usable(x0, scale) && usable(x1, scale)) {
            continue;
        }
        checked += 1;
        for (u, x) in [(0, x0), (1, x1)] {
            let e = line_point_incidence(g, x);
            prop_assert!(e <= INCIDENCE, "S({t}, {u}) off the generator: {e:e}");
            prop_assert!(g.contains(point(x)), "generator({t}).contains(S({t}, {u}))");
        }
        if projective_distance(x0, x1) >= 1e-3 {
            let line = Line::from_points(point(x0), point(x1)).unwrap();
            prop_assert!(line.coincides(g), "u-line at t = {t} is not the generator");
        }
    }
    enough(checked, ts.len(), "generator samples")
}

/// `to_tensor_product_with(α, β, &Conversion { ratio: λ, ..Conversion::default() })` is the same patch with the
/// generators reparameterized: `S_λ`(t, u) = (1 − u + λu)·S₁(t, v) with
/// v = λu/((1 − u) + λu) — the rows (1 − u)·A + u·λB and (1 − v)·A + v·B.
fn check_ratio<D: Developable>(
    c: &D,
    seeds: &ReferenceSeeds,
    lambda: f64,
) -> Result<(), TestCaseError> {
    let (alpha, beta, s) = patch(c, seeds)?;
    let r = c.convert(alpha, beta, lambda).map_err(fail)?;
    let scale = s
        .net()
        .iter()
        .map(|v| v.length())
        .fold(0.0, f64::max)
        .max(r.net().iter().map(|v| v.length()).fold(0.0, f64::max));
    for t in interior_params(c, &SAMPLES) {
        for &u in &U_SAMPLES {
            let v = lambda * u / ((1.0 - u) + lambda * u);
            let expected = (1.0 - u + lambda * u) * s.eval_homogeneous(t, v).unwrap();
            let got = r.eval_homogeneous(t, u).unwrap();
            // A few roundings of values of size ≤ scale (and the blend of v).
            prop_assert!(
                (got - expected).length() <= 1e-13 * scale,
                "ratio {lambda}: S_λ({t}, {u}) = {got} ≠ {expected}"
            );
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(config_with_rejects(DEVELOPABLE_CASES))]

    #[test]
    fn bezier_conversion_is_developable(c in dual_bezier(2..=5, true), seeds in reference_seeds()) {
        check_flat(&c.curve, &seeds)?;
    }

    #[test]
    fn bspline_conversion_is_developable(
        c in dual_bspline(2..=5, true, below_degree),
        seeds in reference_seeds(),
    ) {
        check_flat(&c.curve, &seeds)?;
    }

    #[test]
    fn bezier_points_lie_on_their_tangent_planes(c in dual_bezier(2..=5, true), seeds in reference_seeds()) {
        check_tangent_planes(&c.curve, &seeds)?;
    }

    #[test]
    fn bspline_points_lie_on_their_tangent_planes(
        c in dual_bspline(2..=5, true, below_degree),
        seeds in reference_seeds(),
    ) {
        check_tangent_planes(&c.curve, &seeds)?;
    }

    #[test]
    fn bezier_boundaries_lie_in_the_reference_planes(c in dual_bezier(2..=5, false), seeds in reference_seeds()) {
        check_boundaries(&c.curve, &seeds)?;
    }

    #[test]
    fn bspline_boundaries_lie_in_the_reference_planes(
        c in dual_bspline(2..=5, true, below_degree),
        seeds in reference_seeds(),
    ) {
        check_boundaries(&c.curve, &seeds)?;
    }

    #[test]
    fn bezier_u_lines_are_the_generators(c in dual_bezier(2..=5, true), seeds in reference_seeds()) {
        check_generators(&c.curve, &seeds)?;
    }

    #[test]
    fn bspline_u_lines_are_the_generators(
        c in dual_bspline(2..=5, false, below_degree),
        seeds in reference_seeds(),
    ) {
        check_generators(&c.curve, &seeds)?;
    }

    #[test]
    fn row_ratio_reparameterizes_the_generators(
        c in dual_bezier(2..=5, true),
        d in dual_bspline(2..=4, true, below_degree),
        seeds in reference_seeds(),
        lambda in 0.1f64..10.0,
    ) {
        check_ratio(&c.curve, &seeds, lambda)?;
        check_ratio(&d.curve, &seeds, lambda)?;
    }
}

// ---------------------------------------------------------------------------
// Projective invariance
// ---------------------------------------------------------------------------

/// Converting the image under M (planes M⁻ᵀ·Dᵢ, M⁻ᵀ·α, M⁻ᵀ·β) gives the
/// image of the conversion. Each row is determined up to one factor, and
/// that is all that can be compared for a projective M: the conversion
/// orients the rows so that u ∈ [0, 1] is the *finite* segment between α
/// and β, and a perspective map moves the plane at infinity, so the image
/// of the original segment may be the other one (opposite row signs) —
/// S′(t, u) = M·S(t, u) need not hold for 0 < u < 1. What must hold:
///
/// * each boundary curve maps as a point set at equal t, with one common
///   factor over all t, of modulus 1/|det M| (the wedge of three mapped
///   planes is det(M)⁻¹·M times the wedge; rows keep modulus 1 at ratio 1);
/// * the u-lines (generators) map to the u-lines;
/// * for an affine M (the plane at infinity fixed) the whole net maps:
///   S′ = M·S/|det M| pointwise.
///
/// When the image patch reaches infinity, its conversion is refused, and
/// the sections of the image with M⁻ᵀ·α and M⁻ᵀ·β are compared instead.
fn check_projective_invariance<D: Developable>(
    c: &D,
    seeds: &ReferenceSeeds,
    map: &developable::Projectivity,
    affine: bool,
) -> Result<(), TestCaseError> {
    let (alpha, beta, s) = patch(c, seeds)?;
    let mc = c.mapped(map);
    // The library's `transformed` is the same curve: the control vectors
    // M⁻ᵀ·Dᵢ up to one common factor (it rescales them against overflow).
    let lib = c.transformed_by_library(map).map_err(fail)?;
    let lib_scale = lib.iter().map(|x| x.length()).fold(0.0, f64::max);
    assert_proportional(
        mc.control_vectors(),
        &lib,
        mc.scale(),
        lib_scale,
        1e-13,
        "transformed",
    )?;
    let (ma, mb) = (map.apply_plane(alpha), map.apply_plane(beta));
    let m = map.matrix();
    let ts = interior_params(c, &SAMPLES);
    let scale = point_scale(c, alpha, beta);
    let norm = (0..4)
        .map(|i| m.col(i).length_squared())
        .sum::<f64>()
        .sqrt();
    let r = match mc.convert(ma, mb, 1.0) {
        Ok(r) => r,
        // The image of the finite patch may reach infinity (a perspective
        // map sends some plane to infinity); then the conversion of the
        // image rightly refuses it, and only the sections — the rows
        // before the finiteness check — can be compared.
        Err(e) if !affine && is_reference_rejection(&e) => {
            for (u, gamma) in [(0.0, ma), (1.0, mb)] {
                let f: Vec<DVec4> = ts
                    .iter()
                    .map(|&t| m * s.eval_homogeneous(t, u).unwrap())
                    .collect();
                let g = mc.section_values(gamma, &ts).map_err(fail)?;
                let scale_g = g.iter().map(|v| v.length()).fold(0.0, f64::max);
                let lambda =
                    assert_proportional(&f, &g, norm * scale, scale_g, 1e-10, "mapped section")?;
                let det = m.determinant().abs();
                prop_assert!(
                    (lambda.abs() * det - 1.0).abs() <= 1e-8,
                    "section u = {u}: factor {lambda}, expected ±1/|det M| = {}",
                    1.0 / det
                );
            }
            return Ok(());
        }
        Err(e) => return Err(fail(format!("conversion of the image failed: {e}"))),
    };
    let det = m.determinant().abs();
    // Rows: one common factor per row, |λ|·|det M| = 1. The bounds: values
    // of size ≤ ‖M‖·scale (mapped) and the rows of the mapped conversion;
    // a map of condition ≲ 160 costs two or three digits on top.
    let scale_r = r.net().iter().map(|v| v.length()).fold(0.0, f64::max);
    for u in [0.0, 1.0] {
        let f: Vec<DVec4> = ts
            .iter()
            .map(|&t| m * s.eval_homogeneous(t, u).unwrap())
            .collect();
        let g: Vec<DVec4> = ts
            .iter()
            .map(|&t| r.eval_homogeneous(t, u).unwrap())
            .collect();
        let lambda = assert_proportional(&f, &g, norm * scale, scale_r, 1e-10, "boundary row")?;
        prop_assert!(
            (lambda.abs() * det - 1.0).abs() <= 1e-8,
            "row u = {u}: factor {lambda}, expected ±1/|det M| = {}",
            1.0 / det
        );
    }
    // Generators: the u-line of the image is the image of the u-line.
    for &t in &ts {
        let (x0, x1) = (
            s.eval_homogeneous(t, 0.0).unwrap(),
            s.eval_homogeneous(t, 1.0).unwrap(),
        );
        let (y0, y1) = (m * x0, m * x1);
        if !(usable(x0, scale) && usable(x1, scale) && projective_distance(y0, y1) >= 1e-3) {
            continue;
        }
        let image = Line::from_points(point(y0), point(y1)).unwrap();
        for &u in &U_SAMPLES {
            let z = r.eval_homogeneous(t, u).unwrap();
            if usable(z, scale_r) {
                let e = line_point_incidence(image, z);
                prop_assert!(e <= 1e-9, "S′({t}, {u}) off the image generator: {e:e}");
            }
        }
    }
    if affine {
        let mut f = Vec::new();
        let mut g = Vec::new();
        for &t in &ts {
            for &u in &U_SAMPLES {
                f.push(m * s.eval_homogeneous(t, u).unwrap());
                g.push(r.eval_homogeneous(t, u).unwrap());
            }
        }
        let lambda = assert_proportional(&f, &g, norm * scale, scale_r, 1e-10, "affine image")?;
        prop_assert!(
            (lambda * det - 1.0).abs() <= 1e-8,
            "affine image: factor {lambda}, expected +1/|det M| = {}",
            1.0 / det
        );
    }
    Ok(())
}

proptest! {
    #![proptest_config(config_with_rejects(DEVELOPABLE_CASES))]

    #[test]
    fn bezier_conversion_commutes_with_projective_maps(
        c in dual_bezier(2..=5, true),
        seeds in reference_seeds(),
        map in projectivity(),
    ) {
        check_projective_invariance(&c.curve, &seeds, &map, false)?;
    }

    #[test]
    fn bspline_conversion_commutes_with_projective_maps(
        c in dual_bspline(2..=5, true, below_degree),
        seeds in reference_seeds(),
        map in projectivity(),
    ) {
        check_projective_invariance(&c.curve, &seeds, &map, false)?;
    }

    #[test]
    fn conversion_commutes_with_affine_maps_pointwise(
        c in dual_bezier(2..=5, true),
        d in dual_bspline(2..=4, true, below_degree),
        seeds in reference_seeds(),
        map in affinity(),
    ) {
        check_projective_invariance(&c.curve, &seeds, &map, true)?;
        check_projective_invariance(&d.curve, &seeds, &map, true)?;
    }
}

// ---------------------------------------------------------------------------
// NURBS conversion = per-span Bézier conversions
// ---------------------------------------------------------------------------

/// The NURBS conversion of a dual B-spline: knots of multiplicity
/// m − 1 + μ at every interior knot of multiplicity μ, 2m − 1 at the two
/// ends of the domain, nothing else; and on every span [a, b] (h = b − a)
/// it is the Bézier conversion of that span (extracted with
/// `segment(a, b)`) divided by h, S(a + s·h, u) = `S_span`(s, u)/h, for all
/// u — the rows have constant weight signs over the domain, so both
/// conversions orient them alike (`docs/math.md` §4: the span factor h).
fn check_per_span(c: &DualBSpline, seeds: &ReferenceSeeds) -> Result<(), TestCaseError> {
    let (alpha, beta, s) = patch(c, seeds)?;
    let m = c.degree();
    let (a, b) = c.domain();
    let mut expected = vec![(a, 2 * m - 1)];
    for (value, mu) in c.knots().distinct() {
        if value > a && value < b {
            expected.push((value, m - 1 + mu));
        }
    }
    expected.push((b, 2 * m - 1));
    prop_assert_eq!(s.knots_t().distinct(), expected);
    prop_assert_eq!(s.knots_t().degree(), 2 * m - 2);
    let scale = s.net().iter().map(|v| v.length()).fold(0.0, f64::max);
    for (lo, hi) in spans(c) {
        let h = hi - lo;
        let seg = c.segment(lo, hi).map_err(fail)?;
        prop_assert_eq!(seg.knots().distinct(), vec![(lo, m + 1), (hi, m + 1)]);
        let bez = DualBezier::new(seg.control_vectors().to_vec()).map_err(fail)?;
        // The whole patch converted, so every span must.
        let piece = bez
            .convert(alpha, beta, 1.0)
            .map_err(|e| fail(format!("span [{lo}, {hi}] does not convert: {e}")))?;
        let mut f = Vec::new();
        let mut g = Vec::new();
        for &x in &SAMPLES {
            for &u in &U_SAMPLES {
                f.push(piece.eval_homogeneous(x, u).unwrap());
                g.push(s.eval_homogeneous(lo + x * h, u).unwrap());
            }
        }
        let piece_scale = piece.net().iter().map(|v| v.length()).fold(0.0, f64::max);
        // Blossoming into the joined net and evaluating it: a few dozen
        // roundings of values of size ≤ scale.
        let lambda = assert_proportional(&f, &g, piece_scale, scale, 1e-11, "span")?;
        prop_assert!(
            (lambda * h - 1.0).abs() <= 1e-9,
            "span [{lo}, {hi}]: NURBS = {lambda}·Bézier, expected 1/h = {}",
            1.0 / h
        );
    }
    Ok(())
}

proptest! {
    #![proptest_config(config_with_rejects(DEVELOPABLE_CASES))]

    #[test]
    fn nurbs_conversion_is_the_per_span_bezier_conversion(
        c in dual_bspline(2..=5, true, below_degree),
        seeds in reference_seeds(),
    ) {
        check_per_span(&c.curve, &seeds)?;
    }
}
