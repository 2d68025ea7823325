//! Unrolling: the development of the (4, 1) patch of a dual cubic Bézier
//! developable between two planes (integration of the flat map), and the
//! flat map at one point of it.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use developable::{DualBezier, Plane, ToTensorProduct, UnrollOptions, unroll};
use glam::DVec4;

/// The dual cubic of the developable benches, converted between z = 0
/// and z = 0.5: a (4, 1) patch.
fn patch() -> developable::RationalSurface {
    DualBezier::new(vec![
        DVec4::new(1.0, 0.0, 0.2, -1.0),
        DVec4::new(0.3, 1.0, 0.0, -1.0),
        DVec4::new(-1.0, 0.1, 0.4, -1.0),
        DVec4::new(-0.3, -1.0, 0.5, -1.2),
    ])
    .expect("valid dual curve")
    .to_tensor_product(
        Plane::XY,
        Plane::from_equation(0.0, 0.0, 1.0, -0.5).expect("valid plane"),
    )
    .expect("finite patch")
}

fn bench_unroll(c: &mut Criterion) {
    let s = patch();
    let options = UnrollOptions::new();
    c.bench_function("unroll (4, 1) patch", |b| {
        b.iter(|| unroll(black_box(&s), black_box(&options)).expect("developable"))
    });
    let pattern = unroll(&s, &options).expect("developable");
    c.bench_function("flat map at a point", |b| {
        b.iter(|| {
            pattern
                .map(black_box(0.37), black_box(0.61))
                .expect("in the domain")
        })
    });
}

criterion_group!(benches, bench_unroll);
criterion_main!(benches);
