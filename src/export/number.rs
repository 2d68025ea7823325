//! Shortest round-trip decimals in the spelling of STEP, IGES and DXF.

/// The shortest decimal that reads back as `x` (Rust's `{:?}` of an f64,
/// which is the shortest round-trip form), spelt as a STEP (ISO 10303-21)
/// or IGES real: a decimal point always, an upper-case `E` exponent.
///
/// ```text
/// 1 → 1.    0.25 → 0.25    1e-7 → 1.E-7    -2.5e300 → -2.5E300
/// ```
///
/// `x` must be finite (callers check).
pub(crate) fn real(x: f64) -> String {
    let s = format!("{x:?}");
    match s.split_once('e') {
        Some((mantissa, exponent)) => {
            let mantissa = if mantissa.contains('.') {
                mantissa.to_string()
            } else {
                format!("{mantissa}.")
            };
            format!("{mantissa}E{exponent}")
        }
        None => s.strip_suffix(".0").map_or(s.clone(), |m| format!("{m}.")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spelling_and_round_trip() {
        assert_eq!(real(1.0), "1.");
        assert_eq!(real(-0.0), "-0.");
        assert_eq!(real(0.25), "0.25");
        assert_eq!(real(1e-7), "1.E-7");
        assert_eq!(real(1.5e20), "1.5E20");
        assert_eq!(real(-2.5e300), "-2.5E300");
        assert_eq!(real(123456.0), "123456.");
        for x in [
            0.1,
            1.0 / 3.0,
            std::f64::consts::PI * 1e-300,
            f64::MAX,
            f64::MIN_POSITIVE,
            5e-324,
        ] {
            let s = real(x);
            assert!(s.contains('.'));
            assert_eq!(s.parse::<f64>().unwrap().to_bits(), x.to_bits(), "{s}");
        }
    }
}
