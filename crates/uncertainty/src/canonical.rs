//! The exchange format's content hash: SHA-256 of the RFC 8785 canonical JSON (JCS) of a
//! model or library file without its `hash_value` and `$schema` members. Recomputed so that
//! a file edited by hand is not taken for the published one.

use serde_json::Value;
use sha2::{Digest, Sha256};

/// The SHA-256 (lower-case hex) of `text`'s canonical JSON, leaving out the top-level
/// `hash_value` and `$schema`; `None` when `text` is not JSON.
pub(crate) fn content_hash(text: &str) -> Option<String> {
    let mut value: Value = serde_json::from_str(text).ok()?;
    if let Value::Object(map) = &mut value {
        map.remove("hash_value");
        map.remove("$schema");
    }
    let mut out = String::with_capacity(text.len());
    write_canonical(&value, &mut out);
    let digest = Sha256::digest(out.as_bytes());
    Some(digest.iter().map(|b| format!("{b:02x}")).collect())
}

/// RFC 8785: no white space, object members sorted by their names' UTF-16 code units,
/// strings escaped as `JSON.stringify` does, numbers as ECMAScript prints them.
fn write_canonical(value: &Value, out: &mut String) {
    match value {
        Value::Null => out.push_str("null"),
        Value::Bool(b) => out.push_str(if *b { "true" } else { "false" }),
        Value::Number(n) => match (n.as_i64(), n.as_u64(), n.as_f64()) {
            (Some(i), _, _) => out.push_str(&i.to_string()),
            (None, Some(u), _) => out.push_str(&u.to_string()),
            (None, None, Some(x)) => out.push_str(&ecmascript_number(x)),
            _ => out.push_str("null"),
        },
        Value::String(s) => out.push_str(&string(s)),
        Value::Array(items) => {
            out.push('[');
            for (k, item) in items.iter().enumerate() {
                if k > 0 {
                    out.push(',');
                }
                write_canonical(item, out);
            }
            out.push(']');
        }
        Value::Object(map) => {
            let mut members: Vec<(&String, &Value)> = map.iter().collect();
            members.sort_by(|a, b| a.0.encode_utf16().cmp(b.0.encode_utf16()));
            out.push('{');
            for (k, (name, item)) in members.into_iter().enumerate() {
                if k > 0 {
                    out.push(',');
                }
                out.push_str(&string(name));
                out.push(':');
                write_canonical(item, out);
            }
            out.push('}');
        }
    }
}

/// A string as `JSON.stringify` writes it: `"` and `\` escaped, the short escapes for
/// `\b \f \n \r \t`, other control characters as `\u00xx`; nothing else (serde_json's
/// escaping is exactly that).
fn string(s: &str) -> String {
    serde_json::to_string(s).unwrap_or_default()
}

/// `Number.prototype.toString` of a finite f64 (ECMA-262 §6.1.6.1.20): the shortest digits
/// that read back, as an integer, a decimal or in exponent form by where the point falls.
fn ecmascript_number(x: f64) -> String {
    if x == 0.0 {
        return "0".to_string();
    }
    // Rust's `{:e}` gives the shortest round-trip digits: "d.ddde±n".
    let exp_form = format!("{:e}", x.abs());
    let (mantissa, exponent) = exp_form.split_once('e').unwrap_or((&exp_form, "0"));
    let digits: String = mantissa.chars().filter(char::is_ascii_digit).collect();
    let k = digits.len() as i64;
    let n = exponent.parse::<i64>().unwrap_or(0) + 1;
    let sign = if x < 0.0 { "-" } else { "" };
    let body = if k <= n && n <= 21 {
        format!("{digits}{}", "0".repeat((n - k) as usize))
    } else if 0 < n && n <= 21 {
        format!("{}.{}", &digits[..n as usize], &digits[n as usize..])
    } else if -6 < n && n <= 0 {
        format!("0.{}{digits}", "0".repeat((-n) as usize))
    } else {
        let e = n - 1;
        let e = if e >= 0 {
            format!("+{e}")
        } else {
            e.to_string()
        };
        match digits.len() {
            1 => format!("{digits}e{e}"),
            _ => format!("{}.{}e{e}", &digits[..1], &digits[1..]),
        }
    };
    format!("{sign}{body}")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_print_as_ecmascript_does() {
        for (x, want) in [
            (1.0, "1"),
            (0.21, "0.21"),
            (-4.5, "-4.5"),
            (1e21, "1e+21"),
            (1e20, "100000000000000000000"),
            (1.5e-7, "1.5e-7"),
            (0.000001, "0.000001"),
            (123.456, "123.456"),
            (5e-324, "5e-324"),
        ] {
            assert_eq!(ecmascript_number(x), want, "{x}");
        }
    }

    #[test]
    fn members_are_sorted_and_the_hash_members_left_out() {
        let a = content_hash(r#"{"b": 1, "a": [1.0, "x\n"], "hash_value": "h", "$schema": "s"}"#);
        let b = content_hash(r#"{"a":[1,"x\n"],"b":1}"#);
        assert_eq!(a, b);
        assert!(a.is_some_and(|h| h.len() == 64));
    }

    /// The RFC 8785 example of its §3.2.2 (numbers, literals, escapes) hashes to the value
    /// its canonical form gives.
    #[test]
    fn the_rfc_example_canonicalises() {
        let text = r#"{"numbers": [333333333.33333329, 1E30, 4.50, 2e-3, 0.000000000000000000000000001], "string": "\u20ac$\u000F\u000aA'\u0042\u0022\u005c\\\"\/", "literals": [null, true, false]}"#;
        let v: Value = serde_json::from_str(text).expect("json"); // ok: test
        let mut out = String::new();
        write_canonical(&v, &mut out);
        assert_eq!(
            out,
            r#"{"literals":[null,true,false],"numbers":[333333333.3333333,1e+30,4.5,0.002,1e-27],"string":"€$\u000f\nA'B\"\\\\\"/"}"#
        );
    }
}
