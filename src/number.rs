//! Number formatting: fixed significant figures, so that printed values and snapshots do not
//! depend on the machine's last-bit rounding.

/// `x` to `sig` significant figures in plain notation where that is short (1e-4 ≤ |x| < 1e7),
/// scientific otherwise; trailing zeros dropped, `-0` printed as `0`.
pub fn sig(x: f64, sig: usize) -> String {
    if !x.is_finite() {
        return x.to_string();
    }
    if x == 0.0 {
        return "0".to_string();
    }
    let sig = sig.max(1);
    let exponent = x.abs().log10().floor() as i32;
    if (-4..7).contains(&exponent) {
        let decimals = (sig as i32 - 1 - exponent).max(0) as usize;
        trim(format!("{x:.decimals$}"))
    } else {
        let s = format!("{x:.prec$e}", prec = sig - 1);
        match s.split_once('e') {
            Some((mantissa, exp)) => format!("{}e{exp}", trim(mantissa.to_string())),
            None => s,
        }
    }
}

fn trim(s: String) -> String {
    let s = if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    };
    if s == "-0" {
        "0".to_string()
    } else {
        s
    }
}
