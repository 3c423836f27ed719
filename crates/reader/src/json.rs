//! The JSON messages of of docs/reference/formats.md (MCAP with JSON messages), decoded with serde into
//! plain structs of f64: no allocation per message.

use serde::Deserialize;

#[derive(Debug, Deserialize)]
struct Xyz {
    x: f64,
    y: f64,
    z: f64,
}

#[derive(Debug, Deserialize)]
struct Depth {
    md_m: f64,
}

#[derive(Debug, Deserialize)]
struct Temperature {
    celsius: f64,
}

fn message(e: serde_json::Error) -> String {
    format!("broken JSON ({e})")
}

/// `{"x": f64, "y": f64, "z": f64}` (other keys ignored).
pub fn xyz(data: &[u8]) -> Result<[f64; 3], String> {
    let v: Xyz = serde_json::from_slice(data).map_err(message)?;
    Ok([v.x, v.y, v.z])
}

/// `{"md_m": f64}`.
pub fn depth(data: &[u8]) -> Result<f64, String> {
    serde_json::from_slice::<Depth>(data)
        .map(|d| d.md_m)
        .map_err(message)
}

/// `{"celsius": f64}`.
pub fn temperature(data: &[u8]) -> Result<f64, String> {
    serde_json::from_slice::<Temperature>(data)
        .map(|t| t.celsius)
        .map_err(message)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decodes_and_refuses() {
        assert_eq!(
            xyz(br#"{"x":1,"y":-2.5,"z":3e2,"frame":"probe"}"#),
            Ok([1.0, -2.5, 300.0])
        );
        assert!(xyz(br#"{"x":1,"y":2}"#).is_err());
        assert!(xyz(br#"{"x":1,"y":2,"z":"#).is_err());
        assert_eq!(depth(br#"{"md_m": 1234.5}"#), Ok(1234.5));
        assert_eq!(temperature(br#"{"celsius": 61.25}"#), Ok(61.25));
    }
}
