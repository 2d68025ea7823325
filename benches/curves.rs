//! Hot paths of the rational curves: evaluation of a rational cubic Bézier
//! and of a rational cubic B-spline with 8 control points (value and
//! derivatives, single and batch), and knot insertion.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use developable::{BSplineCurve, BezierCurve, KnotVector, RationalCurve};
use glam::{DVec3, DVec4};

fn bezier() -> BezierCurve {
    BezierCurve::from_weighted(
        &[
            DVec3::ZERO,
            DVec3::new(1.0, 2.0, 0.0),
            DVec3::new(3.0, 2.0, 1.0),
            DVec3::new(4.0, 0.0, 1.0),
        ],
        &[1.0, 0.7, 1.3, 1.0],
    )
    .expect("valid curve")
}

fn bspline() -> BSplineCurve {
    let knots = KnotVector::new(
        3,
        vec![0.0, 0.0, 0.0, 0.0, 0.2, 0.35, 0.5, 0.8, 1.0, 1.0, 1.0, 1.0],
    )
    .expect("valid knots");
    let points: Vec<DVec3> = (0..8)
        .map(|i| {
            let t = i as f64;
            DVec3::new(t, (0.9 * t).sin(), 0.3 * t * t)
        })
        .collect();
    let weights = [1.0, 0.8, 1.2, 1.0, 0.6, 1.1, 0.9, 1.0];
    BSplineCurve::from_weighted(knots, &points, &weights).expect("valid curve")
}

fn params(n: usize) -> Vec<f64> {
    (0..n).map(|i| i as f64 / (n - 1) as f64).collect()
}

fn bench_curves(c: &mut Criterion) {
    let b = bezier();
    let s = bspline();
    let ts = params(1000);
    let mut out = vec![DVec4::ZERO; ts.len()];

    let mut g = c.benchmark_group("bezier_cubic");
    g.bench_function("point", |bench| {
        bench.iter(|| b.eval_homogeneous(black_box(0.37)))
    });
    g.bench_function("derivatives_0_to_2", |bench| {
        bench.iter(|| {
            let mut d = [DVec4::ZERO; 3];
            b.derivatives_into(black_box(0.37), &mut d).map(|_| d)
        })
    });
    g.bench_function("batch_1000_points", |bench| {
        bench.iter(|| b.eval_many(black_box(&ts), &mut out))
    });
    g.finish();

    let mut g = c.benchmark_group("bspline_cubic_8");
    g.bench_function("point", |bench| {
        bench.iter(|| s.eval_homogeneous(black_box(0.37)))
    });
    g.bench_function("derivatives_0_to_2", |bench| {
        bench.iter(|| {
            let mut d = [DVec4::ZERO; 3];
            s.derivatives_into(black_box(0.37), &mut d).map(|_| d)
        })
    });
    g.bench_function("batch_1000_points", |bench| {
        bench.iter(|| s.eval_many(black_box(&ts), &mut out))
    });
    g.bench_function("insert_knot", |bench| {
        bench.iter(|| s.insert_knot(black_box(0.61)))
    });
    g.finish();
}

criterion_group!(benches, bench_curves);
criterion_main!(benches);
