//! With the `serde` feature: the public geometric types survive a JSON
//! round trip, and deserialization validates like the constructors do
//! (zero vectors, bad knots, wrong counts, singular matrices are rejected).

use developable::{
    DualBSpline, DualBezier, KnotVector, Line, Plane, Point, Projectivity, RationalCurve,
    ToTensorProduct,
};
use glam::{DVec3, DVec4};

fn round_trip<T>(value: &T) -> T
where
    T: serde::Serialize + serde::de::DeserializeOwned,
{
    let text = serde_json::to_string(value).expect("serializes");
    serde_json::from_str(&text).expect("deserializes")
}

#[test]
fn primitives_round_trip() {
    let p = Point::from_weighted(DVec3::new(1.0, -2.0, 0.5), 3.0).unwrap();
    assert_eq!(round_trip(&p), p);
    assert_eq!(serde_json::to_string(&p).unwrap(), "[3.0,-6.0,1.5,3.0]");
    let h = Plane::from_equation(0.0, 1.0, 2.0, -3.0).unwrap();
    assert_eq!(round_trip(&h), h);
    let l = Line::from_planes(Plane::XY, h).unwrap();
    assert!(round_trip(&l).coincides(l));
    let m = Projectivity::rotation(DVec3::Z, 0.3).unwrap();
    assert_eq!(round_trip(&m), m);
}

#[test]
fn curves_round_trip() {
    let u = DualBezier::new(vec![DVec4::X, DVec4::Y, DVec4::new(0.0, 0.0, 1.0, -1.0)]).unwrap();
    assert_eq!(round_trip(&u), u);
    let knots = KnotVector::clamped_uniform(2, 4).unwrap();
    assert_eq!(round_trip(&knots), knots);
    let s = DualBSpline::new(knots, vec![DVec4::X, DVec4::Y, DVec4::Z, DVec4::W]).unwrap();
    let back = round_trip(&s);
    assert_eq!(
        back.eval_homogeneous(0.3).unwrap(),
        s.eval_homogeneous(0.3).unwrap()
    );
}

#[test]
fn deserialization_validates() {
    assert!(serde_json::from_str::<Point>("[0.0, 0.0, 0.0, 0.0]").is_err());
    assert!(serde_json::from_str::<Plane>("[1.0, 0.0]").is_err());
    assert!(
        serde_json::from_str::<KnotVector>(r#"{"degree": 1, "knots": [0, 1, 0.5, 2]}"#).is_err()
    );
    assert!(serde_json::from_str::<KnotVector>(r#"{"degree": 0, "knots": [0, 1]}"#).is_err());
    assert!(
        serde_json::from_str::<DualBSpline>(
            r#"{"knots": {"degree": 1, "knots": [0, 0, 1, 1]}, "control": [[1, 0, 0, 0]]}"#
        )
        .is_err()
    );
    assert!(serde_json::from_str::<DualBezier>(r#"{"control": [[1, 0, 0, 0]]}"#).is_err());
    assert!(
        serde_json::from_str::<Line>(r#"{"direction": [1, 0, 0], "moment": [1, 0, 0]}"#).is_err()
    );
    let singular = serde_json::to_string(&glam::DMat4::ZERO).unwrap();
    assert!(serde_json::from_str::<Projectivity>(&singular).is_err());
}

#[test]
fn surfaces_round_trip() {
    use developable::RationalSurface;
    let u = DualBezier::new(vec![
        DVec4::new(1.0, 0.0, 0.2, -1.0),
        DVec4::new(0.3, 1.0, 0.0, -1.0),
        DVec4::new(-1.0, 0.1, 0.4, -1.0),
    ])
    .unwrap();
    let beta = Plane::from_equation(0.0, 0.0, 1.0, -0.5).unwrap();
    let s = u.to_tensor_product(Plane::XY, beta).unwrap();
    assert_eq!(round_trip(&s), s);
    let mesh = s.tessellate(4, 2).unwrap();
    assert_eq!(round_trip(&mesh), mesh);
    assert!(
        serde_json::from_str::<RationalSurface>(
            r#"{"knots_t": {"degree": 1, "knots": [0, 0, 1, 1]}, "knots_u": {"degree": 1, "knots": [0, 0, 1, 1]}, "rows": [[[0, 0, 0, 1], [1, 0, 0, 1]]]}"#
        )
        .is_err()
    );
}
