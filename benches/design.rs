//! The design problem of §6: connecting the circle r = 1 in z = 0 to the
//! ellipse 1.5 × 0.8 in z = 1 by a developable to 1e-6 (G¹ and G²), and
//! the exact envelope at one parameter (φ by Newton, the frame, the jet).

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use developable::{BSplineCurve, ConnectOptions, Envelope, Smoothness, TraceOptions, connect};
use glam::DVec3;

fn ellipse(a: f64, b: f64, z: f64) -> BSplineCurve {
    BSplineCurve::ellipse(DVec3::new(0.0, 0.0, z), a * DVec3::X, b * DVec3::Y)
        .expect("valid ellipse")
}

fn bench_design(c: &mut Criterion) {
    let (c0, c1) = (ellipse(1.0, 1.0, 0.0), ellipse(1.5, 0.8, 1.0));
    for (name, continuity) in [("G1", Smoothness::G1), ("G2", Smoothness::G2)] {
        let options = ConnectOptions::new(continuity, 1e-6);
        c.bench_function(&format!("connect circle-ellipse {name} to 1e-6"), |b| {
            b.iter(|| connect(black_box(&c0), black_box(&c1), &options).expect("connects"))
        });
    }
    let env = Envelope::trace_convex(&c0, &c1, TraceOptions::default()).expect("traces");
    c.bench_function("envelope trace (circle-ellipse)", |b| {
        b.iter(|| Envelope::trace_convex(black_box(&c0), black_box(&c1), TraceOptions::default()))
    });
    c.bench_function("envelope frame at a point", |b| {
        b.iter(|| env.at(black_box(1.37)).expect("frame"))
    });
    c.bench_function("envelope jet at a point", |b| {
        b.iter(|| env.jet(black_box(1.37)).expect("jet"))
    });
}

criterion_group!(benches, bench_design);
criterion_main!(benches);
