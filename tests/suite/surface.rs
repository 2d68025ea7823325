//! Rational tensor-product surfaces (`src/surface`): tessellation and grid
//! evaluation of an exact cylinder.
//!
//! The surface evaluators (points, partials, normals, Gaussian and mean
//! curvature, `developability_defect`) are also checked on every converted
//! developable, in `developable::conversion` (random) and
//! `developable::fixtures` (cones, cylinders, the tangent surface of the
//! twisted cubic).

use developable::{Plane, ToTensorProduct};
use glam::DVec4;

use crate::support::{cylinder, pl};

#[test]
fn cylinder_tessellation_and_grid() {
    let r = 2.0;
    let s = cylinder(r)
        .to_tensor_product(Plane::XY, pl(0.0, 0.0, 1.0, -3.0))
        .unwrap();
    let mesh = s.tessellate(10, 2).unwrap();
    assert_eq!((mesh.vertices.len(), mesh.triangles.len()), (33, 40));
    for (p, n) in mesh.vertices.iter().zip(&mesh.normals) {
        assert!((p.truncate().length() - r).abs() <= 1e-14 * r);
        assert!(n.cross(p.with_z(0.0) / r).length() <= 1e-13);
    }
    let ts = [0.0, 0.2, 0.5, 0.9, 1.0];
    let us = [0.0, 0.5, 1.0];
    let mut a = [DVec4::ZERO; 15];
    let mut b = [DVec4::ZERO; 15];
    s.grid_into(&ts, &us, &mut a).unwrap();
    s.grid_pointwise_into(&ts, &us, &mut b).unwrap();
    assert_eq!(a, b);
    for (k, x) in a.iter().enumerate() {
        assert_eq!(*x, s.eval_homogeneous(ts[k / 3], us[k % 3]).unwrap());
    }
}
