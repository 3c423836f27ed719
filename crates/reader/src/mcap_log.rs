//! MCAP logs (docs/reference/formats.md#probe-logs-process-inspect-calibrate), read in place from a
//! memory map. With a summary and chunk index the chunks are decoded in parallel batches;
//! without one (a recorder that lost power writes none) the records are walked in file
//! order, and a file cut short gives back every complete message, from complete chunks
//! and from the readable part of the last one.

use std::collections::HashMap;
use std::io::Read;
use std::path::Path;

use rayon::prelude::*;

use crate::assemble::Reading;
use crate::mcap_records::{
    self, ChunkIndex, OP_CHANNEL, OP_CHUNK, OP_DATA_END, OP_FOOTER, OP_HEADER, OP_MESSAGE,
    OP_SCHEMA, RecordRef, Summary, chunk_head, next_record, u16_at, u64_at,
};
use crate::{ChannelStats, ReadError, ReadOptions, cdr, json};

const MAGIC: &[u8] = mcap::MAGIC;

pub use boresight_types::STANDARD_GRAVITY;

/// What a channel gives the tool.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Role {
    /// Accelerometers.
    Accel,
    /// Fluxgates.
    Mag,
    /// Measured depth.
    Depth,
    /// Temperature.
    Temp,
}

impl Role {
    /// The role's name in messages.
    pub fn name(self) -> &'static str {
        match self {
            Role::Accel => "accelerometer",
            Role::Mag => "magnetometer",
            Role::Depth => "depth",
            Role::Temp => "temperature",
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Codec {
    Json,
    CdrImu,
    CdrMagneticField,
    CdrFloat64,
    CdrTemperature,
}

/// A channel as the file declares it.
#[derive(Debug, Clone, PartialEq)]
pub struct ChannelInfo {
    /// The channel id.
    pub id: u16,
    /// Its topic.
    pub topic: String,
    /// `json` or `cdr`.
    pub message_encoding: String,
    /// The schema's name (`sensor_msgs/msg/Imu`, ...).
    pub schema_name: String,
    /// `jsonschema`, `ros2msg`, ...
    pub schema_encoding: String,
    /// What the run reads from it, when anything.
    pub role: Option<Role>,
}

#[derive(Debug, Clone)]
struct Wanted {
    role: Role,
    codec: Codec,
    topic: String,
}

/// Schemas and channels seen so far, and which channel serves which role.
#[derive(Debug, Default)]
struct Channels {
    schemas: HashMap<u16, (String, String, Vec<u8>)>,
    infos: Vec<ChannelInfo>,
    wanted: HashMap<u16, Wanted>,
    chosen: HashMap<Role, String>,
}

/// The role a channel would take by the rules of docs/reference/formats.md: the override topics
/// first, then the schema name, then the conventional topic.
fn role_of(topic: &str, schema: &str, opts: &ReadOptions) -> Option<Role> {
    let overrides = [
        (Role::Accel, &opts.accel_topic),
        (Role::Mag, &opts.mag_topic),
        (Role::Depth, &opts.depth_topic),
        (Role::Temp, &opts.temp_topic),
    ];
    for (role, t) in overrides {
        if t.as_deref() == Some(topic) {
            return Some(role);
        }
    }
    let overridden = |role: Role| overrides.iter().any(|(r, t)| *r == role && t.is_some());
    let by_schema = match schema {
        "sensor_msgs/msg/Imu" => Some(Role::Accel),
        "sensor_msgs/msg/MagneticField" => Some(Role::Mag),
        "sensor_msgs/msg/Temperature" => Some(Role::Temp),
        "std_msgs/msg/Float64" if topic == "/depth" => Some(Role::Depth),
        _ => None,
    };
    let by_topic = match topic {
        "/probe/accel" => Some(Role::Accel),
        "/probe/mag" => Some(Role::Mag),
        "/probe/depth" => Some(Role::Depth),
        "/probe/temperature" => Some(Role::Temp),
        _ => None,
    };
    by_schema.or(by_topic).filter(|r| !overridden(*r))
}

impl Channels {
    fn add_schema(&mut self, id: u16, name: String, encoding: String, data: Vec<u8>) {
        self.schemas.insert(id, (name, encoding, data));
    }

    fn add_channel(
        &mut self,
        path: &Path,
        id: u16,
        schema_id: u16,
        topic: String,
        message_encoding: String,
        opts: &ReadOptions,
    ) -> Result<(), ReadError> {
        if self.infos.iter().any(|c| c.id == id) {
            return Ok(()); // the summary repeats the channels of the data section
        }
        let (schema_name, schema_encoding, schema_data) =
            self.schemas.get(&schema_id).cloned().unwrap_or_default();
        let role = role_of(&topic, &schema_name, opts);
        let topic_error = |message: String| ReadError::Topic {
            path: path.to_path_buf(),
            topic: topic.clone(),
            message,
        };
        if let Some(role) = role {
            let codec = match (message_encoding.as_str(), schema_name.as_str(), role) {
                ("json", _, _) => Codec::Json,
                ("cdr", "sensor_msgs/msg/Imu", Role::Accel) => Codec::CdrImu,
                ("cdr", "sensor_msgs/msg/MagneticField", Role::Mag) => Codec::CdrMagneticField,
                ("cdr", "std_msgs/msg/Float64", Role::Depth) => Codec::CdrFloat64,
                ("cdr", "sensor_msgs/msg/Temperature", Role::Temp) => Codec::CdrTemperature,
                (enc, schema, role) => {
                    return Err(topic_error(format!(
                        "a {} channel must be JSON or one of the ROS 2 messages of docs/reference/formats.md; this one is {enc} '{schema}'",
                        role.name()
                    )));
                }
            };
            if codec != Codec::Json {
                if schema_encoding != "ros2msg" {
                    return Err(topic_error(format!(
                        "schema encoding '{schema_encoding}' (a ROS 2 channel needs ros2msg)"
                    )));
                }
                let text = String::from_utf8_lossy(&schema_data);
                cdr::check_schema(&schema_name, &text).map_err(|m| {
                    topic_error(format!(
                        "schema {schema_name} is not the expected layout: {m}"
                    ))
                })?;
            }
            if let Some(other) = self.chosen.get(&role) {
                return Err(topic_error(format!(
                    "a second {} channel besides {other}: choose one with --{}-topic",
                    role.name(),
                    match role {
                        Role::Accel => "accel",
                        Role::Mag => "mag",
                        Role::Depth => "depth",
                        Role::Temp => "temp",
                    }
                )));
            }
            self.chosen.insert(role, topic.clone());
            self.wanted.insert(
                id,
                Wanted {
                    role,
                    codec,
                    topic: topic.clone(),
                },
            );
        }
        self.infos.push(ChannelInfo {
            id,
            topic,
            message_encoding,
            schema_name,
            schema_encoding,
            role,
        });
        Ok(())
    }
}

/// A message's reading, in the tool's units.
fn decode(w: &Wanted, t_ns: i64, data: &[u8], opts: &ReadOptions) -> Result<Reading, String> {
    let v3 = |a: [f64; 3], k: f64| [a[0] * k, a[1] * k, a[2] * k];
    let reading = match (w.codec, w.role) {
        (Codec::Json, Role::Accel) => Reading::Accel {
            t_ns,
            g: v3(json::xyz(data)?, opts.accel_to_g),
        },
        (Codec::Json, Role::Mag) => Reading::Mag {
            t_ns,
            nt: v3(json::xyz(data)?, 1.0),
        },
        (Codec::Json, Role::Depth) => Reading::Depth {
            t_ns,
            md: json::depth(data)?,
        },
        (Codec::Json, Role::Temp) => Reading::Temp {
            t_ns,
            celsius: json::temperature(data)?,
        },
        // REP-145: specific force, +9.81 m/s² up at rest; the tool's g points down.
        (Codec::CdrImu, _) => Reading::Accel {
            t_ns,
            g: v3(
                cdr::imu_linear_acceleration(data).map_err(|e| e.0)?,
                -1.0 / STANDARD_GRAVITY,
            ),
        },
        (Codec::CdrMagneticField, _) => Reading::Mag {
            t_ns,
            nt: v3(cdr::magnetic_field(data).map_err(|e| e.0)?, 1e9),
        },
        (Codec::CdrFloat64, _) => Reading::Depth {
            t_ns,
            md: cdr::float64(data).map_err(|e| e.0)?,
        },
        (Codec::CdrTemperature, _) => Reading::Temp {
            t_ns,
            celsius: cdr::temperature(data).map_err(|e| e.0)?,
        },
    };
    let finite = match reading {
        Reading::Accel { g, .. } => g.iter().all(|v| v.is_finite()),
        Reading::Mag { nt, .. } => nt.iter().all(|v| v.is_finite()),
        Reading::Depth { md, .. } => md.is_finite(),
        Reading::Temp { celsius, .. } => celsius.is_finite(),
    };
    if finite {
        Ok(reading)
    } else {
        Err("a value is NaN or infinite".into())
    }
}

/// The most one chunk may decompress to. Recorders write chunks of about 1 MiB (the
/// mcap crate's and ROS 2's defaults are 768 KiB to 4 MiB).
const MAX_CHUNK: u64 = 256 << 20;

/// What one pass over a file or chunk found.
#[derive(Debug, Default)]
pub(crate) struct Pass {
    pub readings: Vec<Reading>,
    pub warnings: Vec<String>,
    /// (offset of the record cut short, file length): the file ends inside a record.
    pub cut: Option<(usize, usize)>,
    pub stats: HashMap<u16, ChannelStats>,
}

/// Reads an MCAP log into readings (time order is restored by the caller).
pub(crate) struct McapLog<'a> {
    pub path: &'a Path,
    pub bytes: &'a [u8],
    pub opts: &'a ReadOptions,
}

impl McapLog<'_> {
    fn mcap_error(&self, offset: usize, message: impl Into<String>) -> ReadError {
        ReadError::Mcap {
            path: self.path.to_path_buf(),
            offset: offset as u64,
            message: message.into(),
        }
    }

    /// Reads the whole log: indexed and in parallel when the summary allows, else linear.
    /// `sink` receives each chunk's (or, linear, each message's) readings in file order.
    pub fn read(
        &self,
        sink: &mut dyn FnMut(&[Reading]),
    ) -> Result<(Vec<ChannelInfo>, Pass), ReadError> {
        if self.bytes.len() >= MAGIC.len() && &self.bytes[..MAGIC.len()] != MAGIC {
            return Err(ReadError::UnknownFormat {
                path: self.path.to_path_buf(),
            });
        }
        if let Some(summary) = mcap_records::summary(self.bytes)
            && !summary.chunk_indexes.is_empty()
            && self.chunks_are_sound(&summary)
        {
            return self.read_indexed(&summary, sink);
        }
        let mut channels = Channels::default();
        let mut pass = Pass::default();
        let mut batch = Vec::new();
        self.walk(
            &mut channels,
            &mut |_, r| {
                batch.push(r);
                if batch.len() >= 4096 {
                    sink(&batch);
                    batch.clear();
                }
                Ok(())
            },
            &mut pass,
        )?;
        sink(&batch);
        Ok((channels.infos, pass))
    }

    /// Every chunk index points inside the file (else the summary is not trusted).
    fn chunks_are_sound(&self, summary: &Summary<'_>) -> bool {
        summary.chunk_indexes.iter().all(|c| {
            (c.chunk_start_offset as usize)
                .checked_add(c.chunk_length as usize)
                .is_some_and(|end| end <= self.bytes.len())
        })
    }

    fn read_indexed(
        &self,
        summary: &Summary<'_>,
        sink: &mut dyn FnMut(&[Reading]),
    ) -> Result<(Vec<ChannelInfo>, Pass), ReadError> {
        let mut channels = Channels::default();
        let mut schemas: Vec<_> = summary.schemas.iter().collect();
        schemas.sort_by_key(|s| s.id);
        for s in schemas {
            channels.add_schema(s.id, s.name.into(), s.encoding.into(), s.data.to_vec());
        }
        let mut declared: Vec<_> = summary.channels.iter().collect();
        declared.sort_by_key(|c| c.id);
        for c in declared {
            channels.add_channel(
                self.path,
                c.id,
                c.schema_id,
                c.topic.into(),
                c.message_encoding.into(),
                self.opts,
            )?;
        }
        let mut chunks: Vec<&ChunkIndex> = summary.chunk_indexes.iter().collect();
        chunks.sort_by_key(|c| (c.message_start_time, c.chunk_start_offset));
        let mut total = Pass::default();
        let channels_ref = &channels;
        // Batches of chunks decoded in parallel, handed on in order: memory stays at a
        // batch's worth of readings however long the log.
        for batch in chunks.chunks(rayon::current_num_threads().max(1) * 4) {
            let passes: Vec<Result<Pass, ReadError>> = batch
                .par_iter()
                .map(|c| {
                    let start = c.chunk_start_offset as usize;
                    let end = start + c.chunk_length as usize;
                    let mut pass = Pass::default();
                    let mut local = ChannelTable::Summary(channels_ref);
                    let mut readings = Vec::new();
                    match next_record(&self.bytes[..end], start) {
                        Some(Ok(r)) if r.op == OP_CHUNK => {
                            self.chunk(
                                &r,
                                &mut local,
                                &mut |_, reading| {
                                    readings.push(reading);
                                    Ok(())
                                },
                                &mut pass,
                            )?;
                        }
                        _ => {
                            return Err(
                                self.mcap_error(start, "the chunk index points at no chunk")
                            );
                        }
                    }
                    pass.readings = readings;
                    Ok(pass)
                })
                .collect();
            for p in passes {
                let p = p?;
                sink(&p.readings);
                total.warnings.extend(p.warnings);
                for (id, s) in p.stats {
                    total.stats.entry(id).or_default().merge(&s);
                }
            }
        }
        Ok((channels.infos, total))
    }

    /// Walks the top-level records in file order.
    fn walk(
        &self,
        channels: &mut Channels,
        on_reading: &mut dyn FnMut(&Wanted, Reading) -> Result<(), ReadError>,
        pass: &mut Pass,
    ) -> Result<(), ReadError> {
        let bytes = self.bytes;
        if bytes.len() < MAGIC.len() {
            pass.cut = Some((0, bytes.len()));
            return Ok(());
        }
        let mut pos = MAGIC.len();
        let mut view = ChannelTable::Walk(channels);
        while let Some(record) = next_record(bytes, pos) {
            let r = match record {
                Ok(r) => r,
                Err(at) => {
                    pass.cut = Some((at, bytes.len()));
                    // Salvage what is readable of a chunk cut short.
                    if bytes.get(at) == Some(&OP_CHUNK) {
                        let partial = RecordRef {
                            op: OP_CHUNK,
                            body: &bytes[(at + 9).min(bytes.len())..],
                            offset: at,
                        };
                        self.chunk(&partial, &mut view, on_reading, pass)?;
                    }
                    return Ok(());
                }
            };
            pos = r.offset + 9 + r.body.len();
            match r.op {
                OP_FOOTER | OP_DATA_END => return Ok(()),
                OP_CHUNK => self.chunk(&r, &mut view, on_reading, pass)?,
                _ => self.record(&r, &mut view, on_reading, pass)?,
            }
        }
        // The file stops at a record boundary with no footer: cut short, nothing lost.
        pass.cut = Some((bytes.len(), bytes.len()));
        Ok(())
    }

    /// A schema, channel or message record (top level or inside a chunk).
    fn record(
        &self,
        r: &RecordRef<'_>,
        channels: &mut ChannelTable<'_>,
        on_reading: &mut dyn FnMut(&Wanted, Reading) -> Result<(), ReadError>,
        pass: &mut Pass,
    ) -> Result<(), ReadError> {
        match r.op {
            OP_MESSAGE => {
                // Channel id (2 bytes), sequence (4), log time (8), publish time (8), data.
                let (Some(id), Some(log_time), Some(data)) =
                    (u16_at(r.body, 0), u64_at(r.body, 6), r.body.get(22..))
                else {
                    return Err(self.mcap_error(r.offset, "message record shorter than its header"));
                };
                let t_ns = i64::try_from(log_time).unwrap_or(i64::MAX);
                let stats = pass.stats.entry(id).or_default();
                stats.add(t_ns);
                if let Some(w) = channels.wanted(id) {
                    let reading =
                        decode(w, t_ns, data, self.opts).map_err(|message| ReadError::Message {
                            path: self.path.to_path_buf(),
                            topic: w.topic.clone(),
                            offset: r.offset as u64,
                            message,
                        })?;
                    on_reading(w, reading)?;
                }
            }
            OP_SCHEMA | OP_CHANNEL => {
                let Some(channels) = channels.channels() else {
                    return Ok(());
                };
                let bad = |m: &str| self.mcap_error(r.offset, format!("bad record: {m}"));
                if r.op == OP_SCHEMA {
                    let s = mcap_records::schema(r.body).map_err(bad)?;
                    channels.add_schema(s.id, s.name.into(), s.encoding.into(), s.data.to_vec());
                } else {
                    let c = mcap_records::channel(r.body).map_err(bad)?;
                    channels.add_channel(
                        self.path,
                        c.id,
                        c.schema_id,
                        c.topic.into(),
                        c.message_encoding.into(),
                        self.opts,
                    )?;
                }
            }
            OP_HEADER => {}
            _ => {}
        }
        Ok(())
    }

    /// A chunk: decompressed, its CRC checked, its records handled. A chunk cut short
    /// (`complete == false` or a body that ends early) gives what it can.
    fn chunk(
        &self,
        r: &RecordRef<'_>,
        channels: &mut ChannelTable<'_>,
        on_reading: &mut dyn FnMut(&Wanted, Reading) -> Result<(), ReadError>,
        pass: &mut Pass,
    ) -> Result<(), ReadError> {
        let Some(head) = chunk_head(r.body) else {
            if pass.cut.is_some() {
                return Ok(()); // a cut inside the chunk's header: nothing to salvage
            }
            return Err(self.mcap_error(r.offset, "chunk record too short for its header"));
        };
        let cut = !head.complete || pass.cut.is_some();
        // The header's uncompressed size is a claim, not a fact: a chunk may decompress to
        // at most that (one byte more shows a lie), and no chunk to more than MAX_CHUNK.
        // Room is reserved for what the compressed bytes can plausibly hold, not for the
        // claim, so that a forged size costs nothing until data backs it.
        if !head.compression.is_empty() && head.uncompressed_size > MAX_CHUNK {
            return self.corrupt(
                r.offset,
                format!(
                    "chunk claims {} bytes uncompressed, more than the {} MiB boresight decompresses in one chunk",
                    head.uncompressed_size,
                    MAX_CHUNK >> 20
                ),
                pass,
            );
        }
        let limit = head.uncompressed_size.saturating_add(1);
        let room = head
            .uncompressed_size
            .min(head.records.len() as u64 * 16 + 4096) as usize;
        let mut owned = Vec::new();
        let data: &[u8] = match head.compression {
            "" => head.records,
            "zstd" => {
                let decoder = zstd::stream::read::Decoder::with_buffer(head.records)
                    .map_err(|e| self.mcap_error(r.offset, format!("zstd: {e}")))?;
                owned.reserve(room);
                let result = decoder.take(limit).read_to_end(&mut owned);
                if let Err(e) = result
                    && !cut
                {
                    return self.corrupt(r.offset, format!("zstd: {e}"), pass);
                }
                &owned
            }
            "lz4" => {
                owned.reserve(room);
                let result = lz4::Decoder::new(head.records)
                    .and_then(|d| d.take(limit).read_to_end(&mut owned));
                if let Err(e) = result
                    && !cut
                {
                    return self.corrupt(r.offset, format!("lz4: {e}"), pass);
                }
                &owned
            }
            other => {
                return Err(
                    self.mcap_error(r.offset, format!("unsupported chunk compression '{other}'"))
                );
            }
        };
        if !cut {
            if data.len() as u64 != head.uncompressed_size {
                return self.corrupt(
                    r.offset,
                    format!(
                        "chunk holds {} bytes where its header says {}",
                        data.len(),
                        head.uncompressed_size
                    ),
                    pass,
                );
            }
            if head.uncompressed_crc != 0 {
                let computed = crc32fast::hash(data);
                if computed != head.uncompressed_crc {
                    if self.opts.skip_corrupt {
                        pass.warnings
                            .push(format!("chunk at byte {}: CRC mismatch, skipped", r.offset));
                        return Ok(());
                    }
                    return Err(ReadError::Crc {
                        path: self.path.to_path_buf(),
                        offset: r.offset as u64,
                        stored: head.uncompressed_crc,
                        computed,
                    });
                }
            }
        }
        let mut pos = 0;
        while let Some(inner) = next_record(data, pos) {
            match inner {
                Ok(rec) => {
                    pos = rec.offset + 9 + rec.body.len();
                    // Offsets inside a chunk are reported as the chunk's.
                    let at = RecordRef {
                        op: rec.op,
                        body: rec.body,
                        offset: r.offset,
                    };
                    self.record(&at, channels, on_reading, pass)?;
                }
                Err(_) if cut => break,
                Err(at) => {
                    return self.corrupt(
                        r.offset,
                        format!("record at byte {at} of the chunk runs past its end"),
                        pass,
                    );
                }
            }
        }
        Ok(())
    }

    fn corrupt(&self, offset: usize, message: String, pass: &mut Pass) -> Result<(), ReadError> {
        if self.opts.skip_corrupt {
            pass.warnings
                .push(format!("chunk at byte {offset}: {message}, skipped"));
            Ok(())
        } else {
            Err(ReadError::Corrupt {
                path: self.path.to_path_buf(),
                offset: offset as u64,
                message,
            })
        }
    }
}

/// Channel lookups: mutable in a linear walk (channels are declared as the file goes),
/// read-only when chunks decode in parallel (the summary declared them all already, so the
/// copies inside chunks add nothing).
enum ChannelTable<'a> {
    Walk(&'a mut Channels),
    Summary(&'a Channels),
}

impl ChannelTable<'_> {
    fn wanted(&self, id: u16) -> Option<&Wanted> {
        match self {
            ChannelTable::Walk(c) => c.wanted.get(&id),
            ChannelTable::Summary(c) => c.wanted.get(&id),
        }
    }

    fn channels(&mut self) -> Option<&mut Channels> {
        match self {
            ChannelTable::Walk(c) => Some(c),
            ChannelTable::Summary(_) => None,
        }
    }
}
