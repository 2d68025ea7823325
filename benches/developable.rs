//! Hot paths of developables: dual evaluation (tangent plane, generator,
//! point of regression), conversion of a dual cubic Bézier and of a dual
//! cubic B-spline to the (4, 1) tensor-product form, and evaluation of a
//! 100 × 10 grid of a (4, 1) patch, blended (two curve evaluations per t,
//! one blend per u) against point by point.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use developable::{DualBSpline, DualBezier, KnotVector, Plane, PlaneCurve, ToTensorProduct};
use glam::DVec4;

fn dual_cubic() -> DualBezier {
    DualBezier::new(vec![
        DVec4::new(1.0, 0.0, 0.2, -1.0),
        DVec4::new(0.3, 1.0, 0.0, -1.0),
        DVec4::new(-1.0, 0.1, 0.4, -1.0),
        DVec4::new(-0.3, -1.0, 0.5, -1.2),
    ])
    .expect("valid dual curve")
}

fn dual_bspline() -> DualBSpline {
    let knots = KnotVector::new(
        3,
        vec![0.0, 0.0, 0.0, 0.0, 0.2, 0.35, 0.5, 0.8, 1.0, 1.0, 1.0, 1.0],
    )
    .expect("valid knots");
    let planes = (0..8)
        .map(|i| {
            let a = 0.4 * i as f64;
            DVec4::new(a.cos(), a.sin(), 0.4 + 0.05 * i as f64, -1.0 - 0.1 * a)
        })
        .collect();
    DualBSpline::new(knots, planes).expect("valid dual curve")
}

fn bench_developable(c: &mut Criterion) {
    let u = dual_cubic();
    let s = dual_bspline();
    let alpha = Plane::XY;
    let beta = Plane::from_equation(0.0, 0.0, 1.0, -0.5).expect("plane");
    let beta_s = Plane::from_equation(0.0, 0.0, 1.0, -0.2).expect("plane");

    let mut g = c.benchmark_group("dual_cubic");
    g.bench_function("tangent_plane", |b| {
        b.iter(|| u.tangent_plane(black_box(0.37)))
    });
    g.bench_function("generator", |b| b.iter(|| u.generator(black_box(0.37))));
    g.bench_function("regression_point", |b| {
        b.iter(|| u.regression_point(black_box(0.37)))
    });
    g.bench_function("to_tensor_product", |b| {
        b.iter(|| u.to_tensor_product(black_box(alpha), black_box(beta)))
    });
    g.finish();

    let mut g = c.benchmark_group("dual_bspline_cubic_8");
    g.bench_function("generator", |b| b.iter(|| s.generator(black_box(0.37))));
    g.bench_function("to_tensor_product", |b| {
        b.iter(|| s.to_tensor_product(black_box(alpha), black_box(beta_s)))
    });
    g.finish();

    let patch = u.to_tensor_product(alpha, beta).expect("convertible");
    let ts: Vec<f64> = (0..100).map(|i| i as f64 / 99.0).collect();
    let us: Vec<f64> = (0..10).map(|i| i as f64 / 9.0).collect();
    let mut out = vec![DVec4::ZERO; ts.len() * us.len()];
    let mut g = c.benchmark_group("patch_4_1_grid_100x10");
    g.bench_function("blended", |b| {
        b.iter(|| patch.grid_into(black_box(&ts), black_box(&us), &mut out))
    });
    g.bench_function("pointwise", |b| {
        b.iter(|| patch.grid_pointwise_into(black_box(&ts), black_box(&us), &mut out))
    });
    g.finish();
}

criterion_group!(benches, bench_developable);
criterion_main!(benches);
