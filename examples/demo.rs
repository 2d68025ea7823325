//! The main example: curves of points and curves of planes on built-in
//! data, with every printed figure checked.
//!
//! ```text
//! cargo run --release --example demo
//! ```
//!
//! 1. A circle as a rational quadratic built from frame points: points on
//!    the circle, curvature 1/R, torsion 0, osculating conic = the circle.
//! 2. The twisted cubic c(t) = (t, t², t³): torsion against the closed form.
//! 3. Its osculating planes as a dual cubic (a curve of planes): the points
//!    of regression are c(t), the generators are its tangents.
//! 4. A dual B-spline developable: knot refinement, degree elevation and a
//!    projective map leave the family of tangent planes unchanged.
//! 5. The projective variation-diminishing property on both kinds.

use developable::{
    BSplineCurve, BezierCurve, DualBSpline, DualBezier, Element, Error, KnotVector, PlaneCurve,
    Point, PointCurve, Projectivity, RationalCurve, projective_distance,
};
use glam::{DMat4, DVec3, DVec4};

struct Report {
    failed: usize,
}

impl Report {
    /// Prints one line: what was checked, the worst deviation, the bound.
    fn check(&mut self, what: &str, worst: f64, bound: f64) {
        let ok = worst <= bound;
        if !ok {
            self.failed += 1;
        }
        println!(
            "  [{}] {what:<58} max {worst:9.2e} (bound {bound:.0e})",
            if ok { " ok " } else { "FAIL" }
        );
    }
}

fn samples(n: usize) -> impl Iterator<Item = f64> {
    (0..=n).map(move |i| i as f64 / n as f64)
}

fn main() -> Result<(), Error> {
    let mut r = Report { failed: 0 };

    println!("1. circle of radius 2 as a rational quadratic from frame points");
    let radius = 2.0;
    let p = |x: f64, y: f64| Point::from_cartesian(DVec3::new(x, y, 0.0));
    let controls = [p(radius, 0.0)?, p(radius, radius)?, p(0.0, radius)?];
    // Frame points of a quarter circle: the leg points dividing in ratio 1 : 1/√2.
    let w = std::f64::consts::FRAC_1_SQRT_2;
    let frame = |a: DVec3, b: DVec3| Point::from_cartesian((a + w * b) / (1.0 + w));
    let pts = controls.map(|c| c.to_cartesian().unwrap_or_default());
    let frames = [frame(pts[0], pts[1])?, frame(pts[2], pts[1])?];
    let circle = BezierCurve::from_frames(&controls, &frames)?;
    let mut on = 0.0_f64;
    let mut kappa = 0.0_f64;
    let mut tau = 0.0_f64;
    for t in samples(50) {
        on = on.max((circle.point(t)?.length() - radius).abs());
        kappa = kappa.max((circle.curvature(t)? - 1.0 / radius).abs());
        tau = tau.max(circle.torsion(t).map_or(0.0, f64::abs));
    }
    r.check("distance of points from the circle", on, 1e-14);
    r.check("curvature − 1/R", kappa, 1e-14);
    r.check("torsion", tau, 1e-14);
    let conic = circle.osculating_conic(0.3)?;
    r.check(
        "osculating conic at t = 0.3: curvature − 1/R",
        (conic.curvature(0.0)? - 1.0 / radius).abs(),
        1e-13,
    );

    println!("2. the twisted cubic c(t) = (t, t², t³), t ∈ [0, 1]");
    let cubic = BezierCurve::from_weighted(
        &[
            DVec3::ZERO,
            DVec3::new(1.0 / 3.0, 0.0, 0.0),
            DVec3::new(2.0 / 3.0, 1.0 / 3.0, 0.0),
            DVec3::ONE,
        ],
        &[1.0; 4],
    )?;
    let c = |t: f64| DVec3::new(t, t * t, t * t * t);
    let mut pos = 0.0_f64;
    let mut tors = 0.0_f64;
    for t in samples(40) {
        pos = pos.max((cubic.point(t)? - c(t)).length());
        // τ = 3 / (9t⁴ + 9t² + 1) for the twisted cubic.
        let closed = 3.0 / (9.0 * t.powi(4) + 9.0 * t * t + 1.0);
        tors = tors.max((cubic.torsion(t)? - closed).abs());
    }
    r.check("points against (t, t², t³)", pos, 1e-15);
    r.check("torsion against 3/(9t⁴ + 9t² + 1)", tors, 1e-13);

    println!("3. its osculating planes t³ − 3t²x + 3ty − z = 0 as a dual cubic");
    // V(t) = (−3t², 3t, −1, t³) in Bernstein form.
    let dual = DualBezier::try_new(vec![
        DVec4::new(0.0, 0.0, -1.0, 0.0),
        DVec4::new(0.0, 1.0, -1.0, 0.0),
        DVec4::new(-1.0, 2.0, -1.0, 0.0),
        DVec4::new(-3.0, 3.0, -1.0, 1.0),
    ])?;
    let mut reg = 0.0_f64;
    let mut gen_err = 0.0_f64;
    for t in samples(40) {
        let x = dual.regression_point(t)?;
        reg = reg.max(
            x.to_cartesian()
                .map_or(f64::INFINITY, |x| (x - c(t)).length()),
        );
        let tangent = cubic.tangent_line(t)?;
        let g = dual.generator(t)?;
        let (a, b) = g.points();
        gen_err = gen_err.max(if tangent.contains(a) && tangent.contains(b) {
            0.0
        } else {
            1.0
        });
    }
    r.check("points of regression against c(t)", reg, 1e-13);
    r.check("generators off the tangents of c (count)", gen_err, 0.0);

    println!("4. a dual B-spline developable (degree 3, 7 control planes)");
    let knots = KnotVector::try_new(
        vec![0.0, 0.0, 0.0, 0.0, 0.3, 0.5, 0.5, 1.0, 1.0, 1.0, 1.0],
        3,
    )?;
    let planes: Vec<DVec4> = (0..7)
        .map(|i| {
            let a = 0.5 * i as f64;
            DVec4::new(a.cos(), a.sin(), 0.4 + 0.1 * i as f64, -1.0 - 0.2 * a)
        })
        .collect();
    let u = DualBSpline::try_new(knots, planes)?;
    let refined = u.refine(&[0.1, 0.5, 0.75, 0.75])?;
    let elevated = u.elevated()?;
    let m = Projectivity::try_new(DMat4::from_cols(
        DVec4::new(1.0, 0.1, 0.0, 0.05),
        DVec4::new(0.0, 1.0, 0.2, 0.0),
        DVec4::new(0.3, 0.0, 1.0, 0.1),
        DVec4::new(0.5, -1.0, 0.0, 1.0),
    ))?;
    let mapped = u.transformed(&m);
    let (mut e1, mut e2, mut e3) = (0.0_f64, 0.0_f64, 0.0_f64);
    for t in samples(60) {
        let v = u.eval_homogeneous(t)?;
        e1 = e1.max(projective_distance(v, refined.eval_homogeneous(t)?));
        e2 = e2.max(projective_distance(v, elevated.eval_homogeneous(t)?));
        let image = m.apply(u.eval(t)?).homogeneous();
        e3 = e3.max(projective_distance(image, mapped.eval_homogeneous(t)?));
    }
    r.check("refinement: tangent planes unchanged", e1, 1e-14);
    r.check("degree elevation: tangent planes unchanged", e2, 1e-14);
    r.check("projective map: map∘U = (mapped U)", e3, 1e-14);
    let g = u.generator(0.42)?;
    r.check(
        "generator at 0.42 lies in U(0.42) (0 = yes)",
        if g.lies_in(u.eval(0.42)?) { 0.0 } else { 1.0 },
        0.0,
    );

    println!("5. projective variation diminishing");
    let curve = BSplineCurve::from_weighted(
        KnotVector::clamped_uniform(3, 6)?,
        &[
            DVec3::new(0.0, 0.0, -1.0),
            DVec3::new(1.0, 0.0, 2.0),
            DVec3::new(2.0, 1.0, -2.0),
            DVec3::new(3.0, 0.0, 2.0),
            DVec3::new(4.0, 1.0, -1.0),
            DVec3::new(5.0, 0.0, 1.0),
        ],
        &[1.0, 0.5, 2.0, 1.0, -1.5, 1.0], // weights of both signs
    )?;
    let h = developable::Plane::XY;
    let roots = curve.roots(h).unwrap_or_default();
    let bound = curve.sign_changes(h);
    println!(
        "  a point curve meets z = 0 {} times, its control polygon {} times",
        roots.len(),
        bound
    );
    r.check(
        "roots in excess of sign changes",
        roots.len().saturating_sub(bound) as f64,
        0.0,
    );
    let x = Point::from_cartesian(DVec3::new(1.5, 1.5, 0.0))?;
    let through = u.roots(x).unwrap_or_default();
    println!(
        "  {} tangent planes of the developable pass through (1.5, 1.5, 0); bound {}",
        through.len(),
        u.sign_changes(x)
    );
    r.check(
        "tangent planes in excess of sign changes",
        through.len().saturating_sub(u.sign_changes(x)) as f64,
        0.0,
    );
    let mut residual = 0.0_f64;
    for &t in &through {
        let v = u.eval(t)?;
        println!("  root t = {t:.17}, U(t)·X = {:e}", v.incidence(x));
        residual = residual
            .max(v.incidence(x).abs() / (v.homogeneous().length() * x.homogeneous().length()));
    }
    r.check("|U(t)·X| / (‖U‖‖X‖) at the roots", residual, 1e-14);

    if r.failed > 0 {
        eprintln!("{} check(s) failed", r.failed);
        std::process::exit(1);
    }
    println!("all checks passed");
    Ok(())
}
