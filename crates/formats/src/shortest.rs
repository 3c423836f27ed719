//! The shortest text that reads back to the same f64, for every text format.
//!
//! zmij, not ryu: the same digits, 1.6-1.8 times as fast on their own (2.6 M numbers:
//! 156-186 ms against 279-426 ms on the project's machine). Float formatting was 40 % of
//! a 100 k-station error-model trajectory's CSV run; with zmij the run takes about 15 %
//! less CPU (task-clock 544-632 ms against 647-857 ms, 4 interleaved runs), its wall time
//! within the machine's noise. zmij writes a positive exponent as `e+16` where ryu wrote
//! `e16`; the `+` is dropped so that files stay what they were, byte for byte (checked on
//! 40 M values: identical after that).

/// The most bytes [`put_shortest`] writes: zmij's own buffer (`-1.2345678901234567e-308`
/// is 24).
pub(crate) const SHORTEST_MAX: usize = 24;

/// Writes the shortest round-trip form of the finite `x` at the start of `room` (at least
/// [`SHORTEST_MAX`] bytes) and returns its length.
///
/// The text is copied in at most two fixed-size moves, not by `copy_from_slice` of its own
/// length: that called the C library's `memcpy` for every number, 8 % of a 100 k-station
/// error-model CSV run's CPU.
pub(crate) fn put_shortest(room: &mut [u8], x: f64) -> usize {
    let mut buffer = zmij::Buffer::new();
    let text = buffer.format_finite(x).as_bytes();
    // Only a number of 1e16 or more has a positive exponent (both crates write 1e15 in
    // full): the others are taken as they are. A substring search on every number
    // (`find("e+")`) cost more than the formatting itself.
    if x.abs() >= 1e15
        && let Some(at) = text.iter().position(|&b| b == b'e')
        && text.get(at + 1) == Some(&b'+')
    {
        room[..=at].copy_from_slice(&text[..=at]);
        let rest = &text[at + 2..];
        room[at + 1..at + 1 + rest.len()].copy_from_slice(rest);
        return text.len() - 1;
    }
    copy_short(room, text);
    text.len()
}

/// Copies `text` (at most 24 bytes, at least 1) to the start of `room` by two overlapping
/// moves of a fixed size, as a `memcpy` does inside, but inlined.
#[inline(always)]
fn copy_short(room: &mut [u8], text: &[u8]) {
    let n = text.len();
    if n >= 16 {
        room[..16].copy_from_slice(&text[..16]);
        room[n - 16..n].copy_from_slice(&text[n - 16..]);
    } else if n >= 8 {
        room[..8].copy_from_slice(&text[..8]);
        room[n - 8..n].copy_from_slice(&text[n - 8..]);
    } else if n >= 4 {
        room[..4].copy_from_slice(&text[..4]);
        room[n - 4..n].copy_from_slice(&text[n - 4..]);
    } else if n > 0 {
        room[0] = text[0];
        room[n / 2] = text[n / 2];
        room[n - 1] = text[n - 1];
    }
}

/// Appends the shortest round-trip form of the finite `x` to `out`.
pub(crate) fn push_shortest(out: &mut String, x: f64) {
    let mut room = [0u8; SHORTEST_MAX];
    let n = put_shortest(&mut room, x);
    // put_shortest writes ASCII alone: zmij's digits, sign, point and exponent.
    out.push_str(std::str::from_utf8(&room[..n]).unwrap_or_default());
}

/// The shortest round-trip form of the finite `x`.
pub(crate) fn shortest(x: f64) -> String {
    let mut out = String::with_capacity(24);
    push_shortest(&mut out, x);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_forms_are_ryus() {
        for (x, want) in [
            (0.0, "0.0"),
            (-0.0, "-0.0"),
            (1.0, "1.0"),
            (0.1, "0.1"),
            (1e15, "1000000000000000.0"),
            (1e16, "1e16"),
            (-1e16, "-1e16"),
            (1.5e16, "1.5e16"),
            (f64::MAX, "1.7976931348623157e308"),
            (1e-7, "1e-7"),
            (5e-324, "5e-324"),
            (-2.15e301, "-2.15e301"),
            (123456.789, "123456.789"),
        ] {
            assert_eq!(shortest(x), want, "{x:e}");
            assert_eq!(shortest(x).parse::<f64>().ok(), Some(x));
        }
    }

    /// The fixed-size copies give zmij's text at every length it writes, byte for byte,
    /// and leave the room after it as it was.
    #[test]
    fn every_length_is_copied_whole() {
        let mut seen = [false; SHORTEST_MAX + 1];
        let mut state = 0x9e37_79b9_7f4a_7c15_u64;
        for _ in 0..200_000 {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            let x = f64::from_bits(state);
            if !x.is_finite() {
                continue;
            }
            let mut buffer = zmij::Buffer::new();
            let want = buffer.format_finite(x).replace("e+", "e");
            let mut room = [b'#'; SHORTEST_MAX + 8];
            let n = put_shortest(&mut room, x);
            assert_eq!(std::str::from_utf8(&room[..n]), Ok(want.as_str()), "{x:e}");
            assert_eq!(want.parse::<f64>().ok(), Some(x));
            assert!(room[n..].iter().all(|&b| b == b'#'), "{x:e}: past the text");
            seen[n] = true;
        }
        // Decimals of every length from 1 to 17 digits, and their signs.
        let decimals = (1..=17).flat_map(|digits: i32| {
            let mantissa = 10f64.powi(digits - 1) + 7.0;
            [mantissa / 1e3, -mantissa / 1e3, mantissa * 1e-12]
        });
        for short in [0.0, 1.0, 0.5, 1e16, 1.5e-7, 3.25]
            .into_iter()
            .chain(decimals)
        {
            let mut room = [b'#'; SHORTEST_MAX + 8];
            let n = put_shortest(&mut room, short);
            seen[n] = true;
            assert_eq!(&room[..n], shortest(short).as_bytes());
        }
        let lengths: Vec<usize> = (0..=SHORTEST_MAX).filter(|&n| seen[n]).collect();
        assert!(lengths.len() >= 15, "lengths covered: {lengths:?}");
    }
}
