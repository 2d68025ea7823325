//! With the `serde` feature: the public geometric types survive a JSON
//! round trip, and deserialization validates like the constructors do
//! (zero vectors, bad knots, wrong counts, singular matrices are rejected);
//! `forms`: the curves' serialized form — `{"degree", "knots", "control"}`,
//! the example file `examples/data/serialized_bspline.json` exactly as the
//! library writes it, and a Bézier curve's optional but checked degree.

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

/// The serialized forms of the curves: the example file is exactly what
/// the library writes, and a Bézier curve is `{"degree": m, "control":
/// [...]}` with the degree checked on reading.
mod forms {
    use developable::prelude::*;
    use glam::DVec4;
    use proptest::prelude::*;
    use serde_json::{Value, json};

    use crate::support::*;

    /// The example input of the `convert` example, "written by the library".
    const EXAMPLE: &str = include_str!("../../examples/data/serialized_bspline.json");

    /// The keys of a JSON object, sorted.
    fn keys(v: &Value) -> Vec<&str> {
        let mut k: Vec<&str> = v
            .as_object()
            .expect("an object")
            .keys()
            .map(String::as_str)
            .collect();
        k.sort_unstable();
        k
    }

    /// The control vectors as JSON arrays [x, y, z, w] of floats.
    fn control_json(control: &[DVec4]) -> Value {
        Value::Array(control.iter().map(|v| json!(v.to_array())).collect())
    }

    #[test]
    fn the_example_bspline_is_the_library_form() {
        let file: Value = serde_json::from_str(EXAMPLE).expect("the example file is JSON");
        let field = &file["developable"];
        let curve: DualBSpline =
            serde_json::from_value(field.clone()).expect("the field is a valid DualBSpline");
        // What the library writes for that curve is the field itself: the
        // same keys and the same numbers (floats as floats, the degree as
        // an integer).
        assert_eq!(&serde_json::to_value(&curve).unwrap(), field);
        assert_eq!(keys(field), ["control", "degree", "knots"]);
        // The curve the field describes, and a text round trip.
        assert_eq!(curve.degree(), 3);
        assert_eq!(
            curve.knots().knots(),
            &[0.0, 0.0, 0.0, 0.0, 0.5, 1.0, 1.0, 1.0, 1.0]
        );
        assert_eq!(curve.control_vectors().len(), 5);
        assert_eq!(
            curve.control_vectors()[3],
            DVec4::new(-0.3, -1.0, 0.5, -1.2)
        );
        let text = serde_json::to_string(&curve).unwrap();
        assert_eq!(serde_json::from_str::<DualBSpline>(&text).unwrap(), curve);
        // Another degree for the same knots and vectors is rejected (the
        // knot count then asks for another number of control vectors), and
        // so is the field read as a Bézier curve (5 vectors, degree 3).
        for wrong in [1, 2, 4, 7] {
            let mut bad = field.clone();
            bad["degree"] = json!(wrong);
            assert!(
                serde_json::from_value::<DualBSpline>(bad).is_err(),
                "degree {wrong} accepted"
            );
        }
        assert!(serde_json::from_value::<DualBezier>(field.clone()).is_err());
    }

    #[test]
    fn a_dual_bezier_is_its_degree_and_control_vectors() {
        let control = vec![
            DVec4::new(1.0, 0.0, 0.2, -1.0),
            DVec4::new(0.3, 1.0, 0.0, -1.0),
            DVec4::new(-1.0, 0.1, 0.4, -1.0),
            DVec4::new(-0.3, -1.0, 0.5, -1.2),
        ];
        let u = DualBezier::new(control).unwrap();
        let v = serde_json::to_value(&u).unwrap();
        assert_eq!(
            v,
            json!({
                "degree": 3,
                "control": [
                    [1.0, 0.0, 0.2, -1.0],
                    [0.3, 1.0, 0.0, -1.0],
                    [-1.0, 0.1, 0.4, -1.0],
                    [-0.3, -1.0, 0.5, -1.2]
                ]
            })
        );
        assert_eq!(serde_json::from_value::<DualBezier>(v.clone()).unwrap(), u);
        // The degree is optional on input …
        let mut bare = v.clone();
        bare.as_object_mut().unwrap().remove("degree");
        assert_eq!(serde_json::from_value::<DualBezier>(bare).unwrap(), u);
        // … and, when given, must be the number of vectors − 1.
        for wrong in [
            json!(0),
            json!(1),
            json!(2),
            json!(4),
            json!(5),
            json!(u64::MAX),
            json!(-1),
            json!(3.5),
            json!("3"),
        ] {
            let mut bad = v.clone();
            bad["degree"] = wrong.clone();
            assert!(
                serde_json::from_value::<DualBezier>(bad).is_err(),
                "degree {wrong} accepted"
            );
        }
    }

    fn check_bezier_form<E: Element>(c: &RationalBezier<E>) -> Result<(), TestCaseError> {
        let v = serde_json::to_value(c).map_err(fail)?;
        prop_assert_eq!(keys(&v), ["control", "degree"]);
        prop_assert_eq!(&v["degree"], &json!(c.degree()));
        prop_assert_eq!(&v["control"], &control_json(c.control_vectors()));
        let back: RationalBezier<E> = serde_json::from_value(v.clone()).map_err(fail)?;
        prop_assert_eq!(&back, c);
        let mut bad = v;
        bad["degree"] = json!(c.degree() + 1);
        prop_assert!(serde_json::from_value::<RationalBezier<E>>(bad).is_err());
        Ok(())
    }

    fn check_bspline_form<E: Element>(c: &RationalBSpline<E>) -> Result<(), TestCaseError> {
        let v = serde_json::to_value(c).map_err(fail)?;
        prop_assert_eq!(keys(&v), ["control", "degree", "knots"]);
        prop_assert_eq!(&v["degree"], &json!(c.degree()));
        prop_assert_eq!(&v["knots"], &json!(c.knots().knots()));
        prop_assert_eq!(&v["control"], &control_json(c.control_vectors()));
        let back: RationalBSpline<E> = serde_json::from_value(v.clone()).map_err(fail)?;
        prop_assert_eq!(&back, c);
        // One more control vector than the knots allow.
        let mut bad = v;
        bad["control"]
            .as_array_mut()
            .unwrap()
            .push(json!([1.0, 0.0, 0.0, 1.0]));
        prop_assert!(serde_json::from_value::<RationalBSpline<E>>(bad).is_err());
        Ok(())
    }

    proptest! {
        #![proptest_config(config(CASES))]

        #[test]
        fn curves_serialize_as_degree_knots_and_control(
            a in bezier::<Plane>(),
            b in bezier::<Point>(),
            c in bspline::<Plane>(),
            d in bspline::<Point>(),
        ) {
            check_bezier_form(&a)?;
            check_bezier_form(&b)?;
            check_bspline_form(&c)?;
            check_bspline_form(&d)?;
        }
    }
}
