//! Geometric Hermite interpolation of second order
//! (`src/design/hermite_g2.rs`, §6): the class-3 dual cubic from two
//! osculating cones reproduces random dual cubics and their segments;
//! data from random dual quartics give G² (4, 1) B-splines; data from
//! random quadratic cones give the cone; degenerate data are named.
//!
//! Second-order contact of two developables along a common generator is
//! measured on their jets (U, U′, U″) there ([`jet_gap`]): the common
//! tangent plane (U), generator (the pencil U, U′), point of regression
//! (the bundle U, U′, U″) and the shape invariant K = a·c/b², all
//! independent of the parameterization and of the factor of U.

use developable::prelude::*;
use developable::{Error, G2HermiteDefect, hermite_g2, hermite_g2_cubic, projective_distance};
use glam::{DMat4, DVec3, DVec4};
use proptest::prelude::*;

use crate::support::*;

// ---------------------------------------------------------------------------
// Jets and their comparison (shared with the `connect` tests)
// ---------------------------------------------------------------------------

/// The jet (U, U′, U″) of a curve of planes at t.
pub(super) fn jet<C: RationalCurve<Element = Plane> + ?Sized>(
    c: &C,
    t: f64,
) -> Result<[DVec4; 3], Error> {
    let mut d = [DVec4::ZERO; 3];
    c.derivatives_into(t, &mut d)?;
    Ok(d)
}

/// The osculating cone (v, v + U′/2, v + U′ + U″/2) of a curve of planes
/// at t: the quadratic dual curve with the jet (U, U′, U″)(t) at 0.
pub(super) fn cone<C: RationalCurve<Element = Plane> + ?Sized>(
    c: &C,
    t: f64,
) -> Result<DualBezier, Error> {
    let [v, d1, d2] = jet(c, t)?;
    DualBezier::new(vec![v, v + d1 / 2.0, v + d1 + d2 / 2.0])
}

/// An orthonormal basis of the span of independent vectors (Gram–Schmidt,
/// twice for accuracy).
fn orthonormal(v: &[DVec4]) -> Vec<DVec4> {
    let mut out: Vec<DVec4> = Vec::with_capacity(v.len());
    for x in v {
        let mut r = *x / x.length();
        for _ in 0..2 {
            for e in &out {
                r -= r.dot(*e) * *e;
            }
        }
        out.push(r / r.length());
    }
    out
}

/// How far the span of `b` is from the span of `a` (sets of independent
/// vectors of the same size): the largest residual of b's orthonormal
/// basis after projection onto a's span — 0 exactly when the spans agree,
/// at most 1, independent of the scales.
fn span_gap(a: &[DVec4], b: &[DVec4]) -> f64 {
    let qa = orthonormal(a);
    orthonormal(b)
        .iter()
        .map(|v| {
            let p: DVec4 = qa.iter().map(|e| v.dot(*e) * *e).sum();
            (*v - p).length()
        })
        .fold(0.0, f64::max)
}

/// The shape invariant K = a·c/b² of the jet y in the orthonormal basis
/// (e₀, e₁, e₂) of x's jet: y = a·e₀, y′ ≡ b·e₁ (mod e₀), y″ ≡ c·e₂ (mod
/// e₀, e₁). Invariant under reparameterization and U ↦ ρ(t)·U, so two jets
/// with the same plane, generator and point of regression have second-order
/// contact exactly when their invariants in one basis agree.
fn shape(basis: &[DVec4], y: &[DVec4; 3]) -> f64 {
    y[0].dot(basis[0]) * y[2].dot(basis[2]) / y[1].dot(basis[1]).powi(2)
}

/// The differences of two jets of developables along a common generator
/// (see the module doc); all scale-free.
#[derive(Clone, Copy, Debug, Default)]
pub(super) struct JetGap {
    /// [`span_gap`] of the tangent planes.
    pub plane: f64,
    /// [`span_gap`] of the pencils (U, U′): the generators.
    pub generator: f64,
    /// [`span_gap`] of the bundles (U, U′, U″): the points of regression.
    pub regression: f64,
    /// |K(y) − K(x)| / |K(x)|, both in x's orthonormal basis.
    pub shape: f64,
}

impl JetGap {
    /// The largest of the four figures.
    pub fn max(&self) -> f64 {
        self.plane
            .max(self.generator)
            .max(self.regression)
            .max(self.shape)
    }

    /// The figure-wise maximum.
    pub fn worst(self, o: JetGap) -> JetGap {
        JetGap {
            plane: self.plane.max(o.plane),
            generator: self.generator.max(o.generator),
            regression: self.regression.max(o.regression),
            shape: self.shape.max(o.shape),
        }
    }
}

/// The [`JetGap`] of the jets x and y.
pub(super) fn jet_gap(x: &[DVec4; 3], y: &[DVec4; 3]) -> JetGap {
    let basis = orthonormal(x);
    let (kx, ky) = (shape(&basis, x), shape(&basis, y));
    JetGap {
        plane: span_gap(&x[..1], &y[..1]),
        generator: span_gap(&x[..2], &y[..2]),
        regression: span_gap(x, y),
        shape: (ky - kx).abs() / kx.abs(),
    }
}

/// Whether two jets with a common generator run through it the same way:
/// the components of U′ orthogonal to U (in the pencil) point alike.
pub(super) fn same_sense(x: &[DVec4; 3], y: &[DVec4; 3]) -> bool {
    let (p, q) = (orthonormal(&x[..2]), orthonormal(&y[..2]));
    p[1].dot(q[1]) * p[0].dot(q[0]).signum() > 0.0
}

/// The spans of a joined surface of degree (p, 1) as Bézier patches
/// (rows p·k ..= p·k + p).
pub(super) fn bezier_spans(s: &RationalSurface) -> Vec<RationalSurface> {
    let p = s.degrees().0;
    let rows = s.rows();
    (0..rows.len() / p)
        .map(|k| RationalSurface::from_bezier_net(rows[p * k..=p * k + p].to_vec()).unwrap())
        .collect()
}

/// The jet (U, U′, U″) at t of the tangent planes of a developable Bézier
/// patch with rows A (u = 0) and B (u = 1), computed from the rows alone
/// (independent of the dual curve it came from): U = A ∧ A′ ∧ B and
///
/// ```text
/// U′ = A∧A″∧B + A∧A′∧B′
/// U″ = A′∧A″∧B + A∧A‴∧B + 2·A∧A″∧B′ + A∧A′∧B″
/// ```
pub(super) fn surface_jet(patch: &RationalSurface, t: f64) -> Result<[DVec4; 3], Error> {
    let (ca, cb) = (patch.column_curve(0)?, patch.column_curve(1)?);
    let (mut a, mut b) = ([DVec4::ZERO; 4], [DVec4::ZERO; 3]);
    ca.derivatives_into(t, &mut a)?;
    cb.derivatives_into(t, &mut b)?;
    // Each row divided by its largest modulus (constant factors of A and B
    // scale U by a constant: nothing changes).
    let sa = a[0].abs().max_element();
    let sb = b[0].abs().max_element();
    let (a, b) = (a.map(|v| v / sa), b.map(|v| v / sb));
    let w = wedge4;
    Ok([
        w(a[0], a[1], b[0]),
        w(a[0], a[2], b[0]) + w(a[0], a[1], b[1]),
        w(a[1], a[2], b[0]) + w(a[0], a[3], b[0]) + 2.0 * w(a[0], a[2], b[1]) + w(a[0], a[1], b[2]),
    ])
}

/// The [`JetGap`] across every interior joint of a joined (p, 1) surface:
/// the end jet of span k against the start jet of span k + 1 (figure-wise
/// maximum), the kink angle of `contact_along` there (radians), and the
/// conditioning of the row-computed jets: the smallest
/// `dependence(U, U′, U″)` (the jets' rounding errors, ≈ ε relative to
/// ‖U″‖, move the point of regression and K by ≈ ε / dependence; the
/// factor ρ(t) of U = ρ·(dual curve) makes U″ large along U and U′).
pub(super) fn joint_gaps(s: &RationalSurface) -> Result<(JetGap, f64, f64), TestCaseError> {
    let spans = bezier_spans(s);
    let mut worst = (JetGap::default(), 0.0f64, 1.0f64);
    for (k, pair) in spans.windows(2).enumerate() {
        let x = surface_jet(&pair[0], 1.0).map_err(fail)?;
        let y = surface_jet(&pair[1], 0.0).map_err(fail)?;
        worst.0 = worst.0.worst(jet_gap(&x, &y));
        worst.2 = worst
            .2
            .min(dependence(x[0], x[1], x[2]))
            .min(dependence(y[0], y[1], y[2]));
        let c = pair[0]
            .contact_along(Edge::TEnd, &pair[1], Edge::TStart, 1e-9, 1e-9)
            .map_err(fail)?;
        prop_assert!(c.is_g1() && !c.reversed, "joint {}: {:?}", k + 1, c);
        worst.1 = worst.1.max(c.max_angle.unwrap_or(f64::INFINITY));
    }
    Ok(worst)
}

// ---------------------------------------------------------------------------
// Measures of conditioning
// ---------------------------------------------------------------------------

/// The Hadamard ratio |det[B₀, B₁, B₂, B₃]| / Π‖Bᵢ‖ ∈ [0, 1] of four
/// vectors: 0 exactly when they are dependent (four planes through one
/// point: a cone, whose points of regression coincide), 1 for orthogonal
/// ones. Scale-free and projectively meaningful as a measure of how far a
/// dual cubic is from degenerating.
fn hadamard4(b: &[DVec4]) -> f64 {
    hadamard_ratio(&DMat4::from_cols(b[0], b[1], b[2], b[3]))
}

/// The scale-free incidence of a point X with the line of the pencil
/// (U, U′): the length of the projection of X/‖X‖ onto the pencil's span
/// (0 exactly when X lies on the line, at most 1).
fn pencil_incidence(u: DVec4, d: DVec4, x: DVec4) -> f64 {
    let q = orthonormal(&[u, d]);
    let x = x / x.length();
    x.dot(q[0]).hypot(x.dot(q[1]))
}

// ---------------------------------------------------------------------------
// Fixtures
// ---------------------------------------------------------------------------

fn cubic() -> DualBezier {
    DualBezier::new(vec![
        DVec4::new(1.0, 0.0, 0.2, -1.0),
        DVec4::new(0.3, 1.0, 0.0, -1.0),
        DVec4::new(-1.0, 0.1, 0.4, -1.0),
        DVec4::new(0.2, -0.5, 1.0, -1.0),
    ])
    .unwrap()
}

/// The error of `hermite_g2_cubic`, unwrapped to its defect.
fn defect(start: &DualBezier, end: &DualBezier) -> G2HermiteDefect {
    match hermite_g2_cubic(start, end) {
        Err(Error::G2Hermite(d)) => d,
        other => panic!("{other:?}"),
    }
}

/// A quadratic cone with vertex x: the planes `planes` moved into the
/// bundle through x (V − (V·X/X·X)·X).
fn cone_through(x: DVec4, planes: [DVec4; 3]) -> DualBezier {
    DualBezier::new(planes.map(|v| v - v.dot(x) / x.dot(x) * x).to_vec()).unwrap()
}

#[test]
fn degenerate_cones_are_named() {
    let u = cubic();
    let good = cone(&u, 0.0).unwrap();
    let line = DualBezier::new(vec![DVec4::X, DVec4::Y]).unwrap();
    assert!(matches!(
        defect(&line, &good),
        G2HermiteDefect::NotSecondOrder { end: 0, degree: 1 }
    ));
    assert!(matches!(
        defect(&good, &line),
        G2HermiteDefect::NotSecondOrder { end: 1, degree: 1 }
    ));
    // Three planes through the z-axis: Γ, Γ′, Γ″ share a line.
    let pencil = DualBezier::new(vec![
        DVec4::X,
        DVec4::new(1.0, 1.0, 0.0, 0.0),
        DVec4::new(0.0, 2.0, 0.0, 0.0),
    ])
    .unwrap();
    for (s, e, end) in [(&pencil, &good, 0), (&good, &pencil, 1)] {
        match defect(s, e) {
            G2HermiteDefect::NoRegressionPoint { end: k, dependence } => {
                assert_eq!(k, end);
                assert!(dependence < 1e-15);
            }
            d => panic!("{d:?}"),
        }
    }
    // hermite_g2: too few data; a bad interval named with its index.
    let beta = Plane::from_equation(0.0, 0.0, 1.0, -0.5).unwrap();
    assert!(matches!(
        hermite_g2(Plane::XY, beta, std::slice::from_ref(&good), None),
        Err(Error::TooFew {
            min: 2,
            found: 1,
            ..
        })
    ));
    let data = [cone(&u, 0.0).unwrap(), cone(&u, 0.5).unwrap(), line.clone()];
    match hermite_g2(Plane::XY, beta, &data, None).unwrap_err() {
        Error::HermiteInterval { index: 1, cause } => assert!(matches!(
            *cause,
            Error::G2Hermite(G2HermiteDefect::NotSecondOrder { end: 1, degree: 1 })
        )),
        e => panic!("{e:?}"),
    }
}

#[test]
fn the_fixture_cubic_is_reproduced_at_the_rounding_floor() {
    let u = cubic();
    let c = hermite_g2_cubic(&cone(&u, 0.0).unwrap(), &cone(&u, 1.0).unwrap()).unwrap();
    let scale = u
        .control_vectors()
        .iter()
        .map(|v| v.length())
        .fold(0.0, f64::max);
    for (a, b) in c.control_vectors().iter().zip(u.control_vectors()) {
        assert!((*a - *b).length() < 1e-14 * scale, "{a} {b}");
    }
}

// ---------------------------------------------------------------------------
// Properties
// ---------------------------------------------------------------------------

/// Four random control planes (finite, scaled by random factors of either
/// sign, magnitude in [1/4, 4]) with Hadamard ratio ≥ 0.05 ([`hadamard4`]).
fn dual_cubic() -> impl Strategy<Value = DualBezier> {
    (
        prop::collection::vec(plane_vector(), 4),
        prop::collection::vec(factor(0.25..4.0), 4),
    )
        .prop_map(|(d, s)| d.iter().zip(&s).map(|(v, f)| *v * *f).collect::<Vec<_>>())
        .prop_filter("control planes nearly through one point", |d| {
            hadamard4(d) >= 0.05
        })
        .prop_map(|d| DualBezier::new(d).unwrap())
}

/// The largest ‖cᵢ − eᵢ‖ over max ‖eᵢ‖.
fn relative_difference(c: &[DVec4], e: &[DVec4]) -> f64 {
    let scale = e.iter().map(|v| v.length()).fold(0.0, f64::max);
    c.iter()
        .zip(e)
        .map(|(a, b)| (*a - *b).length())
        .fold(0.0, f64::max)
        / scale
}

/// Quadratic cones: a random vertex V and a random conic (P₀, w·P₁, P₂) in
/// the plane of three random points, with Hadamard ratio of (V, P₀, P₁, P₂)
/// ≥ 0.05 (V off that plane, the points not collinear); the cone's tangent
/// planes V ∨ (tangent of the conic) as the dual conic
///
/// ```text
/// (w·V∧P₀∧P₁,  V∧P₀∧P₂/2,  w·V∧P₁∧P₂)
/// ```
///
/// (the tangent lines of the conic are (w·P₀∧P₁, P₀∧P₂/2, w·P₁∧P₂)).
fn quadratic_cone() -> impl Strategy<Value = (DVec4, DualBezier)> {
    (
        weighted_point(),
        prop::array::uniform3(weighted_point()),
        0.3f64..3.0,
    )
        .prop_filter("vertex near the conic's plane", |(v, p, _)| {
            hadamard4(&[*v, p[0], p[1], p[2]]) >= 0.05
        })
        .prop_map(|(v, p, w)| {
            let d = vec![
                w * wedge4(v, p[0], p[1]),
                wedge4(v, p[0], p[2]) / 2.0,
                w * wedge4(v, p[1], p[2]),
            ];
            (v, DualBezier::new(d).unwrap())
        })
}

/// Coordinates of the plane U in the basis (D₀, D₁, D₂) of a cone's control
/// planes (least squares by QR: D = Q·R, x = R⁻¹·Qᵀ·U) and the residual of
/// U off their span, relative to ‖U‖.
fn cone_coordinates(d: &[DVec4], u: DVec4) -> (DVec3, f64) {
    let q = orthonormal(d);
    let r = |i: usize, j: usize| q[i].dot(d[j]);
    let y = [q[0].dot(u), q[1].dot(u), q[2].dot(u)];
    let x2 = y[2] / r(2, 2);
    let x1 = (y[1] - r(1, 2) * x2) / r(1, 1);
    let x0 = (y[0] - r(0, 1) * x1 - r(0, 2) * x2) / r(0, 0);
    let res = u - (x0 * d[0] + x1 * d[1] + x2 * d[2]);
    (DVec3::new(x0, x1, x2), res.length() / u.length())
}

/// Three increasing parameters: t₀ ∈ [0, 0.2], gaps in [0.2, 0.4].
fn three_parameters() -> impl Strategy<Value = [f64; 3]> {
    (0.0f64..0.2, 0.2f64..0.4, 0.2f64..0.4).prop_map(|(a, g, h)| [a, a + g, a + g + h])
}

proptest! {
    #![proptest_config(config(CASES))]

    /// A random dual cubic is reproduced from its own osculating cones at
    /// its ends, with the end cones scaled by random factors ρ₀, ρ₁ of
    /// either sign (and the end cone run either way): the result is the
    /// same developable with the control vectors
    /// (ρ₀·B₀, ∛(ρ₀²ρ₁)·B₁, ∛(ρ₀ρ₁²)·B₂, ρ₁·B₃) — the Möbius
    /// reparameterization that takes B₀, B₃ to the vectors given.
    #[test]
    fn a_random_cubic_is_its_own_interpolant(
        u in dual_cubic(),
        r0 in factor(0.25..4.0),
        r1 in factor(0.25..4.0),
        backwards in any::<bool>(),
    ) {
        let start = cone(&u, 0.0).map_err(fail)?;
        let end = if backwards { cone(&u.reversed(), 0.0) } else { cone(&u, 1.0) }.map_err(fail)?;
        let scaled = |c: &DualBezier, r: f64| {
            DualBezier::new(c.control_vectors().iter().map(|v| r * *v).collect()).unwrap()
        };
        let c = hermite_g2_cubic(&scaled(&start, r0), &scaled(&end, r1)).map_err(fail)?;
        let b = u.control_vectors();
        let expected = [
            r0 * b[0],
            (r0 * r0 * r1).cbrt() * b[1],
            (r0 * r1 * r1).cbrt() * b[2],
            r1 * b[3],
        ];
        let e = relative_difference(c.control_vectors(), &expected);
        prop_assert!(e <= 1e-12, "relative difference {e:e}: {:?}", c.control_vectors());
    }

    /// The same on a random sub-interval [a, b] of length ≥ 0.2 inside
    /// [0, 1]: the cones at a and b (derivatives in u's own parameter) give
    /// `segment(a, b)`.
    #[test]
    fn a_random_cubic_segment_is_reproduced(
        u in dual_cubic(),
        a in 0.0f64..0.8,
        f in 0.0f64..1.0,
    ) {
        let b = a + 0.2 + f * (0.8 - a);
        let c = hermite_g2_cubic(&cone(&u, a).map_err(fail)?, &cone(&u, b).map_err(fail)?)
            .map_err(fail)?;
        let s = u.segment(a, b).map_err(fail)?;
        let e = relative_difference(c.control_vectors(), s.control_vectors());
        let h = hadamard4(s.control_vectors());
        prop_assert!(e <= 1e-13 / h.sqrt(), "relative difference {e:e} on [{a}, {b}], Hadamard ratio {h:e}");
    }
}

proptest! {
    #![proptest_config(config_with_rejects(CASES / 4))]

    /// Data from a random dual quartic at t₀ < t₁ < t₂ (its osculating
    /// cones; regression points defined and each off the other end's
    /// generator, [`pencil_incidence`] ≥ 10⁻³: it is O(h²) for
    /// data h apart, typically 10⁻³ … 10⁻² here): the two dual cubics have
    /// second-order contact at t₁ with each other and with the quartic,
    /// and `hermite_g2`'s (4, 1) surface is developable at the rounding
    /// floor, its net C⁰ (each span is the separately converted patch up
    /// to one factor per row), its generator at t₁ the quartic's, and its
    /// spans G² at the joint, measured on the surface's rows alone.
    #[test]
    fn quartic_data_give_g2_surfaces(
        f in dual_bezier(4..=4, false),
        seeds in reference_seeds(),
        ts in three_parameters(),
    ) {
        let q = &f.curve;
        let jets: Vec<[DVec4; 3]> = ts.iter().map(|&t| jet(q, t)).collect::<Result<_, _>>().map_err(fail)?;
        for j in &jets {
            if dependence(j[0], j[1], j[2]) < 1e-3 {
                return Err(TestCaseError::reject("no well-defined point of regression"));
            }
        }
        for w in jets.windows(2) {
            let (r0, r1) = (wedge4(w[0][0], w[0][1], w[0][2]), wedge4(w[1][0], w[1][1], w[1][2]));
            if pencil_incidence(w[0][0], w[0][1], r1) < 1e-3 || pencil_incidence(w[1][0], w[1][1], r0) < 1e-3 {
                return Err(TestCaseError::reject("a point of regression near the other generator"));
            }
        }
        let cones: Vec<DualBezier> = ts.iter().map(|&t| cone(q, t)).collect::<Result<_, _>>().map_err(fail)?;
        let cubics = [
            hermite_g2_cubic(&cones[0], &cones[1]).map_err(fail)?,
            hermite_g2_cubic(&cones[1], &cones[2]).map_err(fail)?,
        ];
        // The unique class-3 solution may run against the data's sense at
        // an end (a fold there: K is blind to the sense); such data are
        // rejected (about 28 % at these spacings, see the module doc).
        let ends = [(&cubics[0], 0.0, 0), (&cubics[0], 1.0, 1), (&cubics[1], 0.0, 1), (&cubics[1], 1.0, 2)];
        for (c, t, k) in ends {
            if !same_sense(&jet(c, t).map_err(fail)?, &jets[k]) {
                return Err(TestCaseError::reject("the cubic runs against the data's sense"));
            }
        }
        // The dual cubics at the joint: against each other and the data.
        let (x, y) = (jet(&cubics[0], 1.0).map_err(fail)?, jet(&cubics[1], 0.0).map_err(fail)?);
        for (what, g) in [("cubics", jet_gap(&x, &y)), ("data/left", jet_gap(&jets[1], &x)), ("data/right", jet_gap(&jets[1], &y))] {
            // Measured ≤ 2.4e-10 (most ≤ 1e-12); before the QR fix of
            // `coordinates` up to 1e-6.
            prop_assert!(g.max() <= 1e-9, "{what}: {g:?}");
        }
        let orders = (contact_order(&cubics[0], &cubics[1], 2), contact_order(&cubics[0], &cones[1], 2));
        prop_assert!(orders == (Some(2), Some(2)), "contact {:?} {:?} {:?} {:?}", orders, x, y, cubics);
        // The surface.
        let Some((alpha, beta)) = reference_planes(&q.segment(ts[0], ts[2]).map_err(fail)?, &seeds) else {
            return Err(TestCaseError::reject("no transversal reference planes"));
        };
        let s = match hermite_g2(alpha, beta, &cones, Some(&ts)) {
            Ok(s) => s,
            Err(Error::HermiteInterval { cause, .. })
                if is_reference_rejection(&cause) || matches!(*cause, Error::CuspidalEdge { .. }) =>
            {
                return Err(TestCaseError::reject("no finite patch between α and β"));
            }
            Err(e) => return Err(fail(e)),
        };
        prop_assert_eq!(s.degrees(), (4, 1));
        for (t, m) in ts.iter().zip([5, 4, 5]) {
            prop_assert_eq!(s.knots_t().multiplicity(*t), m);
        }
        let defect = s.developability_defect().map_err(fail)?;
        prop_assert!(defect <= 1e-12, "developability defect {defect:e}");
        // C⁰ net: span k is patch k, one factor per row.
        let patches: Vec<RationalSurface> = cubics.iter().map(|c| c.to_tensor_product(alpha, beta)).collect::<Result<_, _>>().map_err(fail)?;
        for (k, (span, patch)) in bezier_spans(&s).iter().zip(&patches).enumerate() {
            for j in 0..2 {
                let (a, b) = (span.column(j).unwrap(), patch.column(j).unwrap());
                let scale = |c: &[DVec4]| c.iter().map(|v| v.length()).fold(0.0, f64::max);
                assert_proportional(b, a, scale(b), scale(a), 1e-12, &format!("span {k} row {j}"))?;
            }
        }
        for j in 0..2 {
            let (l, r) = (patches[0].column(j).unwrap()[4], patches[1].column(j).unwrap()[0]);
            prop_assert!(projective_distance(l, r) <= 1e-12, "joint column {j}: {l} {r}");
        }
        // The generator at t₁ is the data's.
        let g = q.generator(ts[1]).map_err(fail)?;
        for u in [0.0, 1.0] {
            let p = s.eval_homogeneous(ts[1], u).map_err(fail)?;
            prop_assert!(line_point_incidence(g, p) <= 1e-12, "S({}, {u}) off g₁", ts[1]);
        }
        // G² of the surface itself, from its rows.
        let (gap, angle, conditioning) = joint_gaps(&s)?;
        prop_assert!(gap.max() <= 1e-12 / conditioning && angle <= 1e-9, "{gap:?} angle {angle:e}, conditioning {conditioning:e}");
    }

    /// Data from a random quadratic cone at s₀ < s₁ < s₂: each cubic lies
    /// on the cone (its control planes through the vertex, its planes on
    /// the cone's dual conic x₁² = 4·x₀x₂ in the basis of the cone's
    /// control planes), and the two cubics join G² at s₁.
    #[test]
    fn conical_data_give_the_cone(
        (vertex, k) in quadratic_cone(),
        ss in three_parameters(),
    ) {
        let d = k.control_vectors();
        let dep = dependence(d[0], d[1], d[2]);
        let cones: Vec<DualBezier> = ss.iter().map(|&s| cone(&k, s)).collect::<Result<_, _>>().map_err(fail)?;
        let cubics = [
            hermite_g2_cubic(&cones[0], &cones[1]).map_err(fail)?,
            hermite_g2_cubic(&cones[1], &cones[2]).map_err(fail)?,
        ];
        for c in &cubics {
            for v in c.control_vectors() {
                prop_assert!(incidence(*v, vertex) <= 1e-12, "{v} off the vertex");
            }
            for i in 0..=10 {
                let u = c.eval_homogeneous(i as f64 / 10.0).map_err(fail)?;
                let (x, residual) = cone_coordinates(d, u);
                // In the unit basis D̂ᵢ = Dᵢ/nᵢ (x̂ᵢ = nᵢxᵢ) the equation is
                // κ·x̂₁² − 4·x̂₀x̂₂ = 0, κ = n₀n₂/n₁²: scale-free figure.
                let n = [d[0].length(), d[1].length(), d[2].length()];
                let xh = DVec3::new(n[0] * x.x, n[1] * x.y, n[2] * x.z);
                let kappa = n[0] * n[2] / (n[1] * n[1]);
                let conic = (kappa * xh.y * xh.y - 4.0 * xh.x * xh.z).abs() / ((kappa + 4.0) * xh.length_squared());
                prop_assert!(residual <= 1e-13 && conic <= 1e-13 / dep, "residual {residual:e}, conic {conic:e}, dependence {dep:e}");
            }
        }
        let (x, y) = (jet(&cubics[0], 1.0).map_err(fail)?, jet(&cubics[1], 0.0).map_err(fail)?);
        let g = jet_gap(&x, &y).worst(jet_gap(&jet(&k, ss[1]).map_err(fail)?, &x));
        // Measured ≤ 2.4e-10 (the rounding of the conical branch's weight
        // matching; not attributed to a conditioning figure yet).
        prop_assert!(g.max() <= 1e-9, "{g:?}");
        prop_assert!(matches!(contact_order(&cubics[0], &cubics[1], 2), Some(2)));
    }

    /// The other end's point of regression on this end's generator, the
    /// data not conical (the cone at that end has its vertex there, its
    /// own generator random): `RegressionOnGenerator` for that end.
    #[test]
    fn a_regression_point_on_the_other_generator_is_named(
        u in dual_cubic(),
        e in plane_vector(),
        planes in prop::array::uniform3(plane_vector()),
        at_start in any::<bool>(),
    ) {
        // The generator of u at its start (at_start) or end, and a point on it.
        let t = if at_start { 0.0 } else { 1.0 };
        let j = jet(&u, t).map_err(fail)?;
        let x = wedge4(j[0], j[1], e);
        let other = cone_through(x, planes);
        let o = jet(&other, 0.0).map_err(fail)?;
        // Reject a cone whose own data degenerate, or whose generator
        // passes near u's point of regression (conical data).
        if x.length() < 1e-3 || dependence(o[0], o[1], o[2]) < 1e-3
            || pencil_incidence(o[0], o[1], wedge4(j[0], j[1], j[2])) < 0.05
        {
            return Err(TestCaseError::reject("degenerate cone"));
        }
        let mine = cone(&u, t).map_err(fail)?;
        let (result, end) = if at_start {
            (hermite_g2_cubic(&mine, &other), 0)
        } else {
            (hermite_g2_cubic(&other, &mine), 1)
        };
        prop_assert!(
            matches!(result, Err(Error::G2Hermite(G2HermiteDefect::RegressionOnGenerator { end: k })) if k == end),
            "{result:?}"
        );
    }
}
