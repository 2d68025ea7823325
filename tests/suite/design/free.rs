//! Developables the duality gives for free (`src/design/free.rs`): the
//! tangent developable in point form, the cylinder over a curve, the
//! developable from two-view traces, and the circular cone from its base
//! circle and vertex (exact, unlike default frames).

use developable::prelude::*;
use developable::{cylinder, developable_from_traces, projective_distance, tangent_developable};
use glam::{DVec3, DVec4};
use proptest::prelude::*;

use crate::support::*;

proptest! {
    #![proptest_config(config(CASES))]

    /// Every point S(t, u) lies on the curve's tangent at t, row 0 is the
    /// curve, and the net is developable. A wrong raised derivative (say
    /// Eᵢ = Δᵢ) moves the points off the tangents by O(1).
    #[test]
    fn tangent_developable_is_made_of_tangents(c in bezier::<Point>(), h in 0.05f64..0.3,
        t in 0.0f64..=1.0, u in 0.0f64..=1.0) {
        prop_assume!(c.degree() >= 2);
        let Ok(s) = tangent_developable(&c, h) else {
            return Ok(()); // reaches infinity, or a zero row vector
        };
        let pen = c.penultimate(t)?;
        prop_assume!(projective_distance(pen[0], pen[1]) >= 1e-2);
        let line = c.tangent_line(t)?;
        let x = s.eval_homogeneous(t, u)?;
        prop_assert!(line_point_incidence(line, x) <= 1e-10, "t = {}, u = {}", t, u);
        prop_assert!(projective_distance(s.eval_homogeneous(t, 0.0)?, c.eval_homogeneous(t)?) <= 1e-13);
    }

    /// The same for a B-spline curve, span by span: row 0 is the curve,
    /// row 1 is X + h·X′ (homogeneous, no rescaling: a wrong per-span
    /// scale 1/(t₁ − t₀) of the derivative fails here, though its points
    /// stay on the tangents), every interior knot gains one multiplicity.
    #[test]
    fn bspline_tangent_developable_is_made_of_tangents(c in bspline::<Point>(), h in 0.05f64..0.3,
        at in prop::collection::vec(0.0f64..=1.0, 4), u in 0.0f64..=1.0) {
        prop_assume!(c.degree() >= 2);
        let s = match tangent_developable(&c, h) {
            Ok(s) => s,
            // A tangent jump, reaching infinity, or a zero row vector.
            Err(Error::GeneratorJump { .. } | Error::TangentPatchAtInfinity { .. }
                | Error::ZeroVector { .. }) => return Ok(()),
            Err(e) => return Err(fail(e)),
        };
        let (a, b) = c.domain();
        prop_assert_eq!(s.domain_t(), (a, b));
        for (value, mu) in c.knots().distinct() {
            if value > a && value < b {
                prop_assert_eq!(s.knots_t().multiplicity(value), mu + 1);
            }
        }
        let scale = s.net().iter().map(|v| v.length()).fold(0.0, f64::max);
        let mut ts = params(&c);
        ts.extend(at.iter().map(|x| a + x * (b - a)));
        for t in ts.into_iter().map(|t| t.min(b)) {
            let x = c.eval_homogeneous(t)?;
            // Rounding of ≤ 2 de Boor evaluations of ≤ 6 terms and one
            // knot insertion: ≲ 10ε relative to the net.
            prop_assert!((s.eval_homogeneous(t, 0.0)? - x).length() <= 1e-13 * scale);
            // X′ is one-sided at a knot: compare inside the spans only.
            if c.knots().multiplicity(t) == 0 {
                let y = x + h * c.derivative(t, 1)?;
                prop_assert!((s.eval_homogeneous(t, 1.0)? - y).length() <= 1e-13 * scale,
                    "row 1 at {}: {} vs {}", t, s.eval_homogeneous(t, 1.0)?, y);
            }
            let pen = c.penultimate(t)?;
            if projective_distance(pen[0], pen[1]) >= 1e-2 {
                let line = c.tangent_line(t)?;
                prop_assert!(line_point_incidence(line, s.eval_homogeneous(t, u)?) <= 1e-10,
                    "t = {}, u = {}", t, u);
            }
        }
    }

    /// The generator of the cylinder at t passes through C(t) in the
    /// direction d (contains the point at infinity (d, 0)).
    #[test]
    fn cylinders_have_parallel_generators_through_the_curve(c in bezier::<Point>(),
        d in prop::array::uniform3(-1.0f64..1.0), t in 0.0f64..=1.0) {
        prop_assume!(c.degree() >= 2);
        let d = DVec3::from(d);
        prop_assume!(d.length() >= 0.1);
        let Ok(u) = cylinder(&c, d) else {
            return Ok(()); // d along an end tangent
        };
        let Ok(g) = u.generator(t) else {
            return Ok(());
        };
        prop_assume!(c.eval(t).is_ok());
        prop_assert!(g.contains(c.eval(t)?));
        prop_assert!(g.contains(Point::at_infinity(d)?));
    }
}

#[test]
fn circular_cone_from_its_base_circle_is_exact() {
    let w = std::f64::consts::FRAC_1_SQRT_2;
    let circle = BezierCurve::from_weighted(
        &[DVec3::X, DVec3::new(1.0, 1.0, 0.0), DVec3::Y],
        &[1.0, w, 1.0],
    )
    .unwrap();
    let vertex = Point::from_cartesian(DVec3::Z).unwrap();
    let cone = circle.projecting_cone(vertex).unwrap();
    let base = cone.section(Plane::XY).unwrap();
    let exact = grid(64)
        .map(|t| (base.point(t).unwrap().length() - 1.0).abs())
        .fold(0.0, f64::max);
    assert!(exact <= 1e-14, "cone from the circle: {exact:e}");
    // The same control planes with default (bisector) frames: the weights
    // of the circle are lost, and the section misses the circle.
    let planes: Vec<Plane> = cone.elements().collect();
    let naive = DualBezier::with_default_frames(&planes, &FrameChoice::Sum).unwrap();
    let section = naive.section(Plane::XY).unwrap();
    let off = grid(64)
        .map(|t| (section.point(t).unwrap().length() - 1.0).abs())
        .fold(0.0, f64::max);
    assert!(off > 1e-3, "default frames: {off:e}");
}

#[test]
fn cylinder_section_in_the_curve_plane_is_the_curve() {
    let w = std::f64::consts::FRAC_1_SQRT_2;
    let circle = BezierCurve::from_weighted(
        &[DVec3::X, DVec3::new(1.0, 1.0, 0.0), DVec3::Y],
        &[1.0, w, 1.0],
    )
    .unwrap();
    let u = cylinder(&circle, DVec3::new(0.3, -0.2, 1.0)).unwrap();
    let section = u.section(Plane::XY).unwrap();
    for t in grid(16) {
        let d = (section.point(t).unwrap() - circle.point(t).unwrap()).length();
        assert!(d <= 1e-15, "t = {t}: {d:e}");
    }
}

#[test]
fn two_view_traces_rebuild_the_developable() {
    let u = general_cubic();
    let (alpha, beta) = (Plane::XY, pl(0.0, 0.0, 1.0, -2.0));
    let traces = |v: DVec4| {
        let e = plane(v);
        (
            Line::from_planes(e, alpha).unwrap(),
            Line::from_planes(e, beta).unwrap(),
        )
    };
    let b = u.control_vectors();
    let control: Vec<_> = b.iter().map(|v| traces(*v)).collect();
    let frames: Vec<_> = b.windows(2).map(|w| traces(w[0] + w[1])).collect();
    let v = developable_from_traces(alpha, beta, &control, &frames).unwrap();
    for t in grid(8) {
        assert!(v.eval(t).unwrap().coincides(u.eval(t).unwrap()), "t = {t}");
    }
    // A frame trace pair of another leg is off the pencil: an error.
    let mut bad = frames.clone();
    bad[0] = frames[1];
    assert!(developable_from_traces(alpha, beta, &control, &bad).is_err());
}
