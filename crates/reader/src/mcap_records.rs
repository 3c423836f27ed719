//! The MCAP records the reader needs beyond messages and chunks (schemas, channels and
//! the summary's chunk index), parsed over the bytes with every length prefix checked
//! against the record that holds it.
//!
//! Hand-written instead of `mcap::parse_record` and `mcap::Summary::read`: those allocate
//! what a string's length prefix claims before they check it against the record, so a
//! 2 KB file could ask for 960 MB (found by the `mcap_log` fuzz target; kept as
//! `fuzz/regressions/mcap_log/`). Here nothing is allocated: records borrow the file.

/// A schema record (op 0x03).
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Schema<'a> {
    pub id: u16,
    pub name: &'a str,
    pub encoding: &'a str,
    pub data: &'a [u8],
}

/// A channel record (op 0x04); its metadata map is skipped (checked, not read).
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Channel<'a> {
    pub id: u16,
    pub schema_id: u16,
    pub topic: &'a str,
    pub message_encoding: &'a str,
}

/// What the reader takes from a chunk index record (op 0x08).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct ChunkIndex {
    pub message_start_time: u64,
    pub message_end_time: u64,
    pub chunk_start_offset: u64,
    pub chunk_length: u64,
}

/// The summary section: schemas, channels and chunk indexes, in file order.
#[derive(Debug, Default)]
pub(crate) struct Summary<'a> {
    pub schemas: Vec<Schema<'a>>,
    pub channels: Vec<Channel<'a>>,
    pub chunk_indexes: Vec<ChunkIndex>,
}

/// Record opcodes of the MCAP specification.
pub(crate) const OP_HEADER: u8 = 0x01;
pub(crate) const OP_FOOTER: u8 = 0x02;
pub(crate) const OP_SCHEMA: u8 = 0x03;
pub(crate) const OP_CHANNEL: u8 = 0x04;
pub(crate) const OP_MESSAGE: u8 = 0x05;
pub(crate) const OP_CHUNK: u8 = 0x06;
pub(crate) const OP_CHUNK_INDEX: u8 = 0x08;
pub(crate) const OP_DATA_END: u8 = 0x0F;
const MAGIC_LEN: usize = 8;
/// opcode (1) + length (8) + summary_start (8) + summary_offset_start (8) + crc (4).
const FOOTER_LEN: usize = 29;

/// A cursor over one record body; every read is checked against the body.
struct Fields<'a> {
    body: &'a [u8],
    pos: usize,
}

impl<'a> Fields<'a> {
    fn new(body: &'a [u8]) -> Self {
        Self { body, pos: 0 }
    }

    fn bytes(&mut self, n: usize) -> Option<&'a [u8]> {
        let end = self.pos.checked_add(n)?;
        let out = self.body.get(self.pos..end)?;
        self.pos = end;
        Some(out)
    }

    fn u16(&mut self) -> Option<u16> {
        self.bytes(2).map(|b| u16::from_le_bytes([b[0], b[1]]))
    }

    fn u32(&mut self) -> Option<u32> {
        self.bytes(4)
            .map(|b| u32::from_le_bytes([b[0], b[1], b[2], b[3]]))
    }

    fn u64(&mut self) -> Option<u64> {
        let b = self.bytes(8)?;
        let mut a = [0u8; 8];
        a.copy_from_slice(b);
        Some(u64::from_le_bytes(a))
    }

    /// A u32 byte length, then that many bytes (strings, byte arrays and maps alike).
    fn prefixed(&mut self) -> Option<&'a [u8]> {
        let n = usize::try_from(self.u32()?).ok()?;
        self.bytes(n)
    }

    fn string(&mut self) -> Option<&'a str> {
        std::str::from_utf8(self.prefixed()?).ok()
    }
}

/// A schema record's body, or why it is not one.
pub(crate) fn schema(body: &[u8]) -> Result<Schema<'_>, &'static str> {
    let mut f = Fields::new(body);
    let id = f.u16().ok_or("schema record shorter than its id")?;
    let name = f
        .string()
        .ok_or("schema name runs past the record or is not UTF-8")?;
    let encoding = f
        .string()
        .ok_or("schema encoding runs past the record or is not UTF-8")?;
    let data = f.prefixed().ok_or("schema data runs past the record")?;
    Ok(Schema {
        id,
        name,
        encoding,
        data,
    })
}

/// A channel record's body, or why it is not one.
pub(crate) fn channel(body: &[u8]) -> Result<Channel<'_>, &'static str> {
    let mut f = Fields::new(body);
    let (Some(id), Some(schema_id)) = (f.u16(), f.u16()) else {
        return Err("channel record shorter than its ids");
    };
    let topic = f
        .string()
        .ok_or("channel topic runs past the record or is not UTF-8")?;
    let message_encoding = f
        .string()
        .ok_or("channel message encoding runs past the record or is not UTF-8")?;
    f.prefixed()
        .ok_or("channel metadata runs past the record")?;
    Ok(Channel {
        id,
        schema_id,
        topic,
        message_encoding,
    })
}

fn chunk_index(body: &[u8]) -> Option<ChunkIndex> {
    let mut f = Fields::new(body);
    let message_start_time = f.u64()?;
    let message_end_time = f.u64()?;
    let chunk_start_offset = f.u64()?;
    let chunk_length = f.u64()?;
    f.prefixed()?; // message index offsets
    Some(ChunkIndex {
        message_start_time,
        message_end_time,
        chunk_start_offset,
        chunk_length,
    })
}

/// The file's summary section, if it has one that can be trusted: the footer points at it,
/// its CRC (when not zero) matches, and every record in it parses. `None` otherwise, and
/// the reader walks the file instead.
pub(crate) fn summary(bytes: &[u8]) -> Option<Summary<'_>> {
    let footer_at = bytes.len().checked_sub(MAGIC_LEN + FOOTER_LEN)?;
    let footer = &bytes[footer_at..bytes.len() - MAGIC_LEN];
    let mut f = Fields::new(footer);
    let (op, len) = (f.bytes(1)?[0], f.u64()?);
    if op != OP_FOOTER || len != (FOOTER_LEN - 9) as u64 {
        return None;
    }
    let summary_start = usize::try_from(f.u64()?).ok()?;
    let summary_offset_start = usize::try_from(f.u64()?).ok()?;
    let crc = f.u32()?;
    if summary_start == 0 || summary_start > footer_at {
        return None;
    }
    if crc != 0 && crc32fast::hash(&bytes[summary_start..footer_at + FOOTER_LEN - 4]) != crc {
        return None;
    }
    let end = match summary_offset_start {
        0 => footer_at,
        s if (summary_start..=footer_at).contains(&s) => s,
        _ => return None,
    };
    let section = &bytes[summary_start..end];
    let mut out = Summary::default();
    let mut pos = 0;
    while let Some(record) = next_record(section, pos) {
        let record = record.ok()?;
        match record.op {
            OP_SCHEMA => out.schemas.push(schema(record.body).ok()?),
            OP_CHANNEL => out.channels.push(channel(record.body).ok()?),
            OP_CHUNK_INDEX => out.chunk_indexes.push(chunk_index(record.body)?),
            _ => {}
        }
        pos = record.offset + 9 + record.body.len();
    }
    Some(out)
}

// Record framing: opcode (1), length (8), body; shared by the summary above and the
// reader's walk over a file or a chunk.

pub(crate) fn u16_at(b: &[u8], at: usize) -> Option<u16> {
    b.get(at..at + 2).map(|s| u16::from_le_bytes([s[0], s[1]]))
}

pub(crate) fn u32_at(b: &[u8], at: usize) -> Option<u32> {
    b.get(at..at + 4)
        .map(|s| u32::from_le_bytes([s[0], s[1], s[2], s[3]]))
}

pub(crate) fn u64_at(b: &[u8], at: usize) -> Option<u64> {
    b.get(at..at + 8)
        .map(|s| u64::from_le_bytes([s[0], s[1], s[2], s[3], s[4], s[5], s[6], s[7]]))
}

/// A record: opcode, body, and the offset of the opcode in the file (or in the chunk).
pub(crate) struct RecordRef<'a> {
    pub(crate) op: u8,
    pub(crate) body: &'a [u8],
    pub(crate) offset: usize,
}

/// Walks records from `pos`; `Err(offset)` where a record runs past the end of `bytes`.
pub(crate) fn next_record(bytes: &[u8], pos: usize) -> Option<Result<RecordRef<'_>, usize>> {
    if pos >= bytes.len() {
        return None;
    }
    let Some(len) = u64_at(bytes, pos + 1) else {
        return Some(Err(pos));
    };
    let start = pos + 9;
    match usize::try_from(len).ok().and_then(|l| start.checked_add(l)) {
        Some(end) if end <= bytes.len() => Some(Ok(RecordRef {
            op: bytes[pos],
            body: &bytes[start..end],
            offset: pos,
        })),
        _ => Some(Err(pos)),
    }
}

/// A chunk record's header fields and the byte range of its (compressed) records.
pub(crate) struct ChunkHead<'a> {
    pub(crate) uncompressed_size: u64,
    pub(crate) uncompressed_crc: u32,
    pub(crate) compression: &'a str,
    pub(crate) records: &'a [u8],
    /// False when the chunk is cut short: `records` is then only its start.
    pub(crate) complete: bool,
}

pub(crate) fn chunk_head(body: &[u8]) -> Option<ChunkHead<'_>> {
    let uncompressed_size = u64_at(body, 16)?;
    let uncompressed_crc = u32_at(body, 24)?;
    let clen = u32_at(body, 28)? as usize;
    let compression = std::str::from_utf8(body.get(32..32 + clen)?).ok()?;
    let rlen = u64_at(body, 32 + clen)?;
    let start = 40 + clen;
    let available = body.len().saturating_sub(start);
    let (records, complete) = match usize::try_from(rlen) {
        Ok(n) if n <= available => (&body[start..start + n], true),
        _ => (body.get(start..)?, false),
    };
    Some(ChunkHead {
        uncompressed_size,
        uncompressed_crc,
        compression,
        records,
        complete,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_length_prefix_beyond_the_record_is_refused_without_allocating() {
        // id, then a name that claims 960 MB in a 12-byte body.
        let mut body = vec![1, 0];
        body.extend_from_slice(&960_000_000u32.to_le_bytes());
        body.extend_from_slice(b"abcdef");
        assert_eq!(
            schema(&body),
            Err("schema name runs past the record or is not UTF-8")
        );
        let mut body = vec![1, 0, 2, 0];
        body.extend_from_slice(&u32::MAX.to_le_bytes());
        assert!(channel(&body).is_err());
    }

    #[test]
    fn records_parse() {
        let mut body = vec![7, 0];
        for s in [&b"sensor_msgs/msg/Imu"[..], b"ros2msg", b"float64 x"] {
            body.extend_from_slice(&(s.len() as u32).to_le_bytes());
            body.extend_from_slice(s);
        }
        let s = schema(&body).expect("schema"); // ok: test
        assert_eq!(
            (s.id, s.name, s.encoding, s.data),
            (7, "sensor_msgs/msg/Imu", "ros2msg", &b"float64 x"[..])
        );
        let mut body = vec![3, 0, 7, 0];
        for s in [&b"/imu"[..], b"cdr", b""] {
            body.extend_from_slice(&(s.len() as u32).to_le_bytes());
            body.extend_from_slice(s);
        }
        let c = channel(&body).expect("channel"); // ok: test
        assert_eq!(
            (c.id, c.schema_id, c.topic, c.message_encoding),
            (3, 7, "/imu", "cdr")
        );
    }
}
