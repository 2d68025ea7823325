//! Arbitrary input: proptests over arbitrary `f64` input
//! (`proptest::num::f64::ANY`, NaN and infinities included) that call every
//! public constructor and evaluator of the projective primitives, knot
//! vectors and curves of points and of planes: they must return without
//! panicking, and every `Ok`/`Some` value must be finite.

use std::fmt::Debug;

use developable::{
    Element, Error, KnotVector, Level, Line, MAX_DEGREE, Plane, PlaneCurve, Point, PointCurve,
    Projectivity, RationalBSpline, RationalBezier, RationalCurve, bernstein, projective_distance,
    wedge,
};
use glam::{DMat4, DVec3, DVec4};
use proptest::prelude::*;

use crate::support::{CASES, INF, NAN, config};

/// Values that must be finite when a function returns them successfully.
trait Finite {
    fn finite(&self) -> bool;
}

impl Finite for f64 {
    fn finite(&self) -> bool {
        self.is_finite()
    }
}
impl Finite for usize {
    fn finite(&self) -> bool {
        true
    }
}
impl Finite for () {
    fn finite(&self) -> bool {
        true
    }
}
impl Finite for DVec3 {
    fn finite(&self) -> bool {
        self.is_finite()
    }
}
impl Finite for DVec4 {
    fn finite(&self) -> bool {
        self.is_finite()
    }
}
impl Finite for Point {
    fn finite(&self) -> bool {
        self.homogeneous().is_finite() && self.homogeneous() != DVec4::ZERO
    }
}
impl Finite for Plane {
    fn finite(&self) -> bool {
        self.homogeneous().is_finite() && self.homogeneous() != DVec4::ZERO
    }
}
impl Finite for Line {
    fn finite(&self) -> bool {
        self.plucker().iter().all(|x| x.is_finite()) && self.plucker().iter().any(|&x| x != 0.0)
    }
}
impl Finite for Projectivity {
    fn finite(&self) -> bool {
        self.matrix().is_finite() && self.inverse_transpose().is_finite()
    }
}
impl Finite for KnotVector {
    fn finite(&self) -> bool {
        self.knots().iter().all(|x| x.is_finite())
    }
}
impl Finite for Level {
    fn finite(&self) -> bool {
        self.as_slice().iter().all(|v| v.is_finite())
    }
}
impl<E: Element> Finite for RationalBezier<E> {
    fn finite(&self) -> bool {
        self.control_vectors().iter().all(|v| v.is_finite())
    }
}
impl<E: Element> Finite for RationalBSpline<E> {
    fn finite(&self) -> bool {
        self.knots().finite() && self.control_vectors().iter().all(|v| v.is_finite())
    }
}
impl<E: Element> Finite for developable::BezierSegment<E> {
    fn finite(&self) -> bool {
        self.start.is_finite() && self.end.is_finite() && self.curve.finite()
    }
}

impl<T: Finite> Finite for Vec<T> {
    fn finite(&self) -> bool {
        self.iter().all(Finite::finite)
    }
}
impl<T: Finite, const N: usize> Finite for [T; N] {
    fn finite(&self) -> bool {
        self.iter().all(Finite::finite)
    }
}
impl<A: Finite, B: Finite> Finite for (A, B) {
    fn finite(&self) -> bool {
        self.0.finite() && self.1.finite()
    }
}
impl<A: Finite, B: Finite, C: Finite> Finite for (A, B, C) {
    fn finite(&self) -> bool {
        self.0.finite() && self.1.finite() && self.2.finite()
    }
}

/// Records every successful result that is not finite.
#[derive(Default)]
struct Audit {
    strict: bool,
    violations: Vec<String>,
}

impl Audit {
    fn value<T: Finite + Debug>(&mut self, what: &str, v: T) -> T {
        if self.strict && !v.finite() {
            self.violations.push(format!("{what} = {v:?}"));
        }
        v
    }

    fn ok<T: Finite + Debug>(&mut self, what: &str, r: Result<T, Error>) -> Option<T> {
        r.ok().map(|v| self.value(what, v))
    }

    fn some<T: Finite + Debug>(&mut self, what: &str, r: Option<T>) -> Option<T> {
        r.map(|v| self.value(what, v))
    }
}

/// The input of one arbitrary case: raw numbers (any f64), small integers.
#[derive(Clone, Debug)]
struct Raw {
    x: Vec<f64>,
    degree: usize,
    count: usize,
    index: usize,
}

fn raw(values: impl Strategy<Value = f64> + Clone) -> impl Strategy<Value = Raw> {
    (
        prop::collection::vec(values, 64),
        prop_oneof![8 => 0usize..=6, 1 => Just(MAX_DEGREE), 1 => Just(MAX_DEGREE + 1)],
        0usize..=9,
        0usize..=12,
        any::<bool>(),
    )
        .prop_map(|(mut x, degree, count, index, sanitize)| {
            // Half of the cases keep NaN/∞ only at every 7th position, so
            // that valid curves (with extreme but finite values) are built
            // often and their evaluators run, not only the rejections.
            if sanitize {
                for (i, v) in x.iter_mut().enumerate() {
                    if !v.is_finite() && i % 7 != 0 {
                        *v = 0.37 * (i as f64 + 1.0);
                    }
                }
            }
            Raw {
                x,
                degree,
                count,
                index,
            }
        })
}

/// "Tame but special" values: NaN, ±∞, ±0, the smallest subnormal,
/// moderate values (|x| ≤ 1e6): no intermediate result can overflow
/// except through tiny knot spans (see `subnormal_knot_spans_give_finite_basis` in
/// `robustness`).
fn tame() -> impl Strategy<Value = f64> + Clone {
    prop_oneof![
        4 => -1e3f64..1e3,
        1 => -1e6f64..1e6,
        1 => prop_oneof![Just(NAN), Just(INF), Just(-INF), Just(0.0), Just(-0.0), Just(5e-324), Just(1.0), Just(-1.0)],
    ]
}

impl Raw {
    fn at(&self, i: usize) -> f64 {
        self.x[i % self.x.len()]
    }
    fn v3(&self, i: usize) -> DVec3 {
        DVec3::new(self.at(i), self.at(i + 1), self.at(i + 2))
    }
    fn v4(&self, i: usize) -> DVec4 {
        DVec4::new(self.at(i), self.at(i + 1), self.at(i + 2), self.at(i + 3))
    }
    fn mat(&self, i: usize) -> DMat4 {
        DMat4::from_cols(self.v4(i), self.v4(i + 4), self.v4(i + 8), self.v4(i + 12))
    }
    /// A parameter derived from a raw value: as is, or mapped into [a, b]
    /// (so that valid evaluations are exercised too).
    fn param(&self, i: usize, a: f64, b: f64) -> f64 {
        let x = self.at(i);
        if i.is_multiple_of(3) || !x.is_finite() {
            x
        } else {
            a + (b - a) * x.abs().fract()
        }
    }
    /// Knots: raw (mostly invalid) or sorted (often valid).
    fn knots(&self, i: usize, n: usize) -> Vec<f64> {
        let mut k: Vec<f64> = (0..n).map(|j| self.at(i + j)).collect();
        if i.is_multiple_of(2) {
            k.sort_by(f64::total_cmp);
        }
        k
    }
}

fn exercise_primitives(r: &Raw, audit: &mut Audit) {
    let pts: Vec<Point> = (0..4)
        .filter_map(|i| {
            audit.ok(
                "Point::from_homogeneous",
                Point::from_homogeneous(r.v4(4 * i)),
            )
        })
        .collect();
    let pls: Vec<Plane> = (0..4)
        .filter_map(|i| {
            audit.ok(
                "Plane::from_homogeneous",
                Plane::from_homogeneous(r.v4(4 * i + 16)),
            )
        })
        .collect();
    audit.ok("Point::from_cartesian", Point::from_cartesian(r.v3(0)));
    audit.ok(
        "Point::from_weighted",
        Point::from_weighted(r.v3(1), r.at(5)),
    );
    audit.ok("Point::at_infinity", Point::at_infinity(r.v3(2)));
    audit.ok(
        "Plane::from_equation",
        Plane::from_equation(r.at(0), r.at(1), r.at(2), r.at(3)),
    );
    audit.ok(
        "Plane::from_point_normal",
        Plane::from_point_normal(r.v3(4), r.v3(7)),
    );
    // ∞ is the documented answer for zero or non-finite input; never NaN.
    let d = projective_distance(r.v4(0), r.v4(4));
    if d != INF {
        audit.value("projective_distance", d);
    }
    for &p in &pts {
        audit.value("Point::unit_vector", p.unit_vector());
        audit.value("Point::weight", p.weight());
        let _ = p.is_at_infinity();
        audit.some("Point::to_cartesian", p.to_cartesian());
        audit.some("Point::with_unit_weight", p.with_unit_weight());
        for &q in &pts {
            audit.some("Point::distance", p.distance(q));
            audit.some("Line::from_points", Line::from_points(p, q));
            let _ = p.coincides(q);
            let _ = p.coincides_within(q, r.at(9));
        }
        for &h in &pls {
            let _ = h.contains(p);
            let _ = h.contains_within(p, r.at(10));
            let _ = p.is_incident_within(h, r.at(11));
            let _ = p.incidence(h);
            audit.some("Plane::signed_distance", h.signed_distance(p));
        }
    }
    for &h in &pls {
        audit.value("Plane::unit_vector", h.unit_vector());
        audit.some("Plane::hesse_form", h.hesse_form());
        let _ = h.normal();
        let _ = h.is_at_infinity();
        for &g in &pls {
            audit.some("Plane::bisectors", h.bisectors(g));
            audit.some("Line::from_planes", Line::from_planes(h, g));
        }
    }
    if pts.len() >= 3 {
        audit.some("wedge(points)", wedge(pts[0], pts[1], pts[2]));
        audit.some("Plane::through", Plane::through(pts[0], pts[1], pts[2]));
    }
    if pls.len() >= 3 {
        audit.some("Point::meet", Point::meet(pls[0], pls[1], pls[2]));
    }
    let mut lines: Vec<Line> = Vec::new();
    lines.extend(audit.some("Line::from_plucker", Line::from_plucker(r.v3(0), r.v3(3))));
    lines.extend(audit.some(
        "Line::from_plane_coordinates",
        Line::from_plane_coordinates(r.v3(6), r.v3(9)),
    ));
    if pts.len() >= 2 {
        lines.extend(Line::from_points(pts[0], pts[1]));
    }
    if pls.len() >= 2 {
        lines.extend(Line::from_planes(pls[0], pls[1]));
    }
    let map = audit.ok("Projectivity::new", Projectivity::new(r.mat(0)));
    let maps: Vec<Projectivity> = [
        map,
        audit.ok(
            "Projectivity::translation",
            Projectivity::translation(r.v3(1)),
        ),
        audit.ok(
            "Projectivity::rotation",
            Projectivity::rotation(r.v3(2), r.at(7)),
        ),
        audit.ok("Projectivity::scale", Projectivity::scale(r.v3(3))),
    ]
    .into_iter()
    .flatten()
    .collect();
    for l in &lines {
        let _ = (
            l.direction(),
            l.moment(),
            l.plucker(),
            l.plane_coordinates(),
        );
        audit.value("Line::klein_defect", l.klein_defect());
        let _ = l.is_at_infinity();
        audit.value("Line::points", l.points());
        audit.value("Line::planes", l.planes());
        for &p in &pts {
            audit.some("Line::join", l.join(p));
            let _ = l.contains(p);
        }
        for &h in &pls {
            audit.some("Line::meet", l.meet(h));
            let _ = l.lies_in(h);
            audit.some("Line::meet_two", l.meet_two(h, Plane::XY));
        }
        for k in &lines {
            let _ = l.coincides(*k);
        }
        for m in &maps {
            audit.some("Line::transformed", l.transformed(m));
        }
    }
    for m in &maps {
        audit.value("Projectivity::inverse", m.inverse());
        audit.value("Projectivity::then", m.then(&m.inverse()));
        for &p in &pts {
            audit.value("Projectivity::apply_point", m.apply_point(p));
            audit.value("Point::transformed", p.transformed(m));
        }
        for &h in &pls {
            audit.value("Projectivity::apply_plane", m.apply_plane(h));
            audit.value("Projectivity::apply", m.apply(h));
        }
    }
}

fn exercise_knots(r: &Raw, audit: &mut Audit) -> Vec<KnotVector> {
    let mut out = Vec::new();
    let m = r.degree;
    for (i, n) in [(0, 2 * m + 2 + r.count), (7, r.count + m), (13, 2 * m + 2)] {
        if let Some(kv) = audit.ok("KnotVector::new", KnotVector::new(m, r.knots(i, n))) {
            out.push(kv);
        }
    }
    out.extend(audit.ok(
        "KnotVector::clamped_uniform",
        KnotVector::clamped_uniform(m, r.count),
    ));
    out.extend(audit.ok("KnotVector::bezier", KnotVector::bezier(m)));
    for kv in &out {
        let (a, b) = audit.value("KnotVector::domain", kv.domain());
        let _ = (
            kv.degree(),
            kv.control_count(),
            kv.is_clamped(),
            kv.knots(),
            kv.distinct(),
        );
        let _ = kv.multiplicity(r.at(3));
        for i in 0..6 {
            let t = r.param(i, a, b);
            audit.ok("KnotVector::span", kv.span(t));
            let mut n = vec![0.0; kv.degree() + 1 + (i % 2)];
            if kv.basis(t, &mut n).is_ok() {
                audit.value("KnotVector::basis", n);
            }
            audit.ok(
                "KnotVector::basis_function",
                kv.basis_function(r.index + i, t),
            );
        }
    }
    out
}

/// Every method of the shared curve interface.
fn exercise_curve<C: RationalCurve>(
    c: &C,
    r: &Raw,
    dual: Option<<C::Element as Element>::Dual>,
    audit: &mut Audit,
) {
    let (a, b) = audit.value("domain", c.domain());
    let _ = (c.degree(), c.control_vectors());
    audit.value("scale", c.scale());
    let mut pieces = 0;
    c.visit_bezier_pieces(&mut |_, _, _| pieces += 1);
    for i in 0..6 {
        let t = r.param(i + 20, a, b);
        audit.ok("eval_homogeneous", c.eval_homogeneous(t));
        audit.ok("eval", c.eval(t).map(|e| e.vector()));
        let mut out = vec![DVec4::ZERO; (r.index + i) % 8];
        if c.derivatives_into(t, &mut out).is_ok() {
            audit.value("derivatives_into", out);
        }
        audit.ok("derivative", c.derivative(t, r.index + i));
        audit.ok("level", c.level(t, (r.index + i) % (c.degree() + 2)));
        let mut buf = vec![DVec4::ZERO; r.count + i];
        if let Some(n) = audit.ok(
            "level_into",
            c.level_into(t, r.index % (c.degree() + 2), &mut buf),
        ) {
            audit.value("level_into values", buf[..n].to_vec());
        }
        audit.ok("penultimate", c.penultimate(t));
        audit.ok("antepenultimate", c.antepenultimate(t));
        let mut many = [DVec4::ZERO; 2];
        if c.eval_many(&[t, r.param(i + 1, a, b)], &mut many).is_ok() {
            audit.value("eval_many", many);
        }
    }
    audit.some("frame", c.frame(r.index).map(|e| e.vector()));
    if let Some(h) = dual {
        let _ = c.sign_changes(h);
        audit.some("roots", c.roots(h));
    }
}

fn exercise_point_curve<C: PointCurve>(c: &C, r: &Raw, audit: &mut Audit) {
    let (a, b) = c.domain();
    for i in 0..4 {
        let t = r.param(i + 30, a, b);
        audit.ok("point", c.point(t));
        audit.ok("cartesian_derivatives", c.cartesian_derivatives(t));
        audit.ok("curvature", c.curvature(t));
        audit.ok("torsion", c.torsion(t));
        audit.ok("tangent_line", c.tangent_line(t));
        audit.ok("osculating_plane", c.osculating_plane(t));
    }
}

fn exercise_plane_curve<C: PlaneCurve>(c: &C, r: &Raw, audit: &mut Audit) {
    let (a, b) = c.domain();
    for i in 0..4 {
        let t = r.param(i + 40, a, b);
        audit.ok("tangent_plane", c.tangent_plane(t));
        audit.ok("generator", c.generator(t));
        audit.ok("regression_point", c.regression_point(t));
    }
}

fn exercise_bezier<E: Element>(c: &RationalBezier<E>, r: &Raw, audit: &mut Audit) {
    let _ = c.elements().count();
    audit.value("reversed", c.reversed());
    audit.ok("elevated", c.elevated());
    for i in 0..3 {
        let t = r.param(i + 50, 0.0, 1.0);
        audit.ok("split", c.split(t));
        audit.ok("segment", c.segment(t, r.param(i + 51, 0.0, 1.0)));
        audit.ok("osculating_conic", c.osculating_conic(t));
    }
    audit.ok("osculating_conic_at_start", c.osculating_conic_at_start());
    audit.ok("osculating_conic_at_end", c.osculating_conic_at_end());
    if let Ok(map) = Projectivity::new(r.mat(8)) {
        audit.ok("transformed", c.transformed(&map));
    }
    let elements: Vec<E> = c.elements().collect();
    let frames: Vec<E> = (0..elements.len().saturating_sub(1))
        .filter_map(|i| c.frame(i))
        .collect();
    audit.ok(
        "from_frames",
        RationalBezier::from_frames(&elements, &frames),
    );
    audit.ok("from_elements", RationalBezier::from_elements(&elements));
    let s = RationalBSpline::from_bezier(c);
    audit.value("from_bezier", s);
}

fn exercise_bspline<E: Element>(c: &RationalBSpline<E>, r: &Raw, audit: &mut Audit) {
    let (a, b) = c.domain();
    let _ = c.elements().count();
    audit.value("reversed", c.reversed());
    audit.ok("elevated", c.elevated());
    audit.ok("clamped", c.clamped());
    audit.ok("bezier_segments", c.bezier_segments());
    audit.ok("reparameterized", c.reparameterized(r.at(55), r.at(56)));
    for i in 0..3 {
        let t = r.param(i + 57, a, b);
        audit.ok("insert_knot", c.insert_knot(t));
        audit.ok("refine", c.refine(&[t, r.param(i + 58, a, b)]));
        audit.ok("split", c.split(t));
        audit.ok("segment", c.segment(t, r.param(i + 59, a, b)));
        audit.ok("osculating_conic", c.osculating_conic(t));
    }
    if let Ok(map) = Projectivity::new(r.mat(8)) {
        audit.ok("transformed", c.transformed(&map));
    }
    let elements: Vec<E> = c.elements().collect();
    let frames: Vec<E> = (0..elements.len().saturating_sub(1))
        .filter_map(|i| c.frame(i))
        .collect();
    audit.ok(
        "from_frames",
        RationalBSpline::from_frames(c.knots().clone(), &elements, &frames),
    );
    audit.ok(
        "from_elements",
        RationalBSpline::from_elements(c.knots().clone(), &elements),
    );
    if let Ok(pieces) = c.bezier_segments() {
        let pieces: Vec<_> = pieces.into_iter().map(|s| s.curve).collect();
        audit.ok(
            "from_bezier_pieces",
            RationalBSpline::from_bezier_pieces(c.knots().clone(), &pieces),
        );
    }
}

fn exercise_kind<E: Element>(
    r: &Raw,
    knots: &[KnotVector],
    audit: &mut Audit,
) -> (Vec<RationalBezier<E>>, Vec<RationalBSpline<E>>) {
    let n = r.degree + 1;
    let control: Vec<DVec4> = (0..n).map(|i| r.v4(4 * i + r.index)).collect();
    let mut beziers = Vec::new();
    beziers.extend(audit.ok(
        "RationalBezier::new",
        RationalBezier::<E>::new(control.clone()),
    ));
    let elements: Vec<E> = (0..n)
        .filter_map(|i| E::from_vector(r.v4(4 * i)).ok())
        .collect();
    let frames: Vec<E> = (0..n.saturating_sub(1))
        .filter_map(|i| E::from_vector(r.v4(4 * i + 2)).ok())
        .collect();
    beziers.extend(audit.ok(
        "RationalBezier::from_frames",
        RationalBezier::from_frames(&elements, &frames),
    ));
    let mut splines = Vec::new();
    for kv in knots {
        let count = kv.control_count();
        let control: Vec<DVec4> = (0..count).map(|i| r.v4(3 * i + r.index)).collect();
        splines.extend(audit.ok(
            "RationalBSpline::new",
            RationalBSpline::<E>::new(kv.clone(), control),
        ));
        let elements: Vec<E> = (0..count)
            .filter_map(|i| E::from_vector(r.v4(3 * i + 1)).ok())
            .collect();
        let frames: Vec<E> = (0..count.saturating_sub(1))
            .filter_map(|i| E::from_vector(r.v4(3 * i + 2)).ok())
            .collect();
        splines.extend(audit.ok(
            "RationalBSpline::from_frames",
            RationalBSpline::from_frames(kv.clone(), &elements, &frames),
        ));
    }
    (beziers, splines)
}

fn exercise_everything(r: &Raw, strict: bool) -> Vec<String> {
    let mut audit = Audit {
        strict,
        ..Audit::default()
    };
    exercise_primitives(r, &mut audit);
    let knots = exercise_knots(r, &mut audit);
    for i in 0..4 {
        let _ = bernstein(r.degree.min(MAX_DEGREE), i, r.at(i));
    }
    let plane = Plane::from_homogeneous(r.v4(33)).ok();
    let point = Point::from_homogeneous(r.v4(37)).ok();
    let (beziers, splines) = exercise_kind::<Point>(r, &knots, &mut audit);
    for c in &beziers {
        exercise_curve(c, r, plane, &mut audit);
        exercise_point_curve(c, r, &mut audit);
        exercise_bezier(c, r, &mut audit);
    }
    for c in &splines {
        exercise_curve(c, r, plane, &mut audit);
        exercise_point_curve(c, r, &mut audit);
        exercise_bspline(c, r, &mut audit);
    }
    let pts = [DVec3::ZERO, r.v3(0), r.v3(3), r.v3(6)];
    let w = [r.at(9), r.at(10), r.at(11), r.at(12)];
    let k = r.degree.min(3) + 1;
    if let Some(c) = audit.ok(
        "RationalBezier::from_weighted",
        RationalBezier::from_weighted(&pts[..k], &w[..k]),
    ) {
        exercise_point_curve(&c, r, &mut audit);
    }
    for kv in &knots {
        let n = kv.control_count();
        let p: Vec<DVec3> = (0..n).map(|i| r.v3(3 * i)).collect();
        let w: Vec<f64> = (0..n).map(|i| r.at(i + 40)).collect();
        if let Some(c) = audit.ok(
            "RationalBSpline::from_weighted",
            RationalBSpline::from_weighted(kv.clone(), &p, &w),
        ) {
            exercise_point_curve(&c, r, &mut audit);
        }
    }
    let (beziers, splines) = exercise_kind::<Plane>(r, &knots, &mut audit);
    for c in &beziers {
        exercise_curve(c, r, point, &mut audit);
        exercise_plane_curve(c, r, &mut audit);
        exercise_bezier(c, r, &mut audit);
    }
    for c in &splines {
        exercise_curve(c, r, point, &mut audit);
        exercise_plane_curve(c, r, &mut audit);
        exercise_bspline(c, r, &mut audit);
    }
    audit.violations
}

proptest! {
    // Cheap cases (most inputs are rejected early): 4× the default count.
    #![proptest_config(ProptestConfig { cases: 4 * CASES, ..config(CASES) })]

    /// Any f64 (NaN, ±∞, subnormals, huge and tiny magnitudes) into every
    /// public constructor and evaluator: nothing panics.
    #[test]
    fn arbitrary_input_never_panics(r in raw(proptest::num::f64::ANY)) {
        exercise_everything(&r, false);
    }

    /// NaN, ±∞, ±0, subnormals and moderate magnitudes (|x| ≤ 1e6, so that
    /// intermediate results cannot overflow): every `Ok`/`Some` value is
    /// finite.
    #[test]
    fn special_input_gives_no_silent_nan(r in raw(tame())) {
        let violations = exercise_everything(&r, true);
        prop_assert!(violations.is_empty(), "non-finite results: {violations:#?}");
    }

    /// The same for arbitrary f64 input, huge and tiny magnitudes included.
    #[test]
    fn arbitrary_input_gives_no_silent_nan(r in raw(proptest::num::f64::ANY)) {
        let violations = exercise_everything(&r, true);
        prop_assert!(violations.is_empty(), "non-finite results: {violations:#?}");
    }
}
