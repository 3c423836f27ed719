//! Delimited text: the one reader of every table the project reads (probe logs, surveys,
//! station readings, golden files), so that they all follow the same rules:
//!
//! - a UTF-8 byte-order mark (as spreadsheets write) before the text is skipped;
//! - the header is the first line that is neither blank nor a `#` comment;
//! - the separator is the header's: a comma when it has one, else a tab, else a semicolon
//!   (as spreadsheets write where the comma is the decimal mark), else a comma;
//! - after the header, blank lines and lines starting with `#` are skipped;
//! - cells are trimmed of ASCII white space; a cell in double quotes may hold separators,
//!   line breaks and `""` for a quote (such a record is parsed by `csv-core`, the csv
//!   crate's own state machine: why write a second one);
//! - a row with fewer cells than the header is an error; cells past the header's are ignored;
//! - line numbers are the file's 1-based lines (the line a record starts on), the same
//!   whichever path read the row.
//!
//! A line without a quote, the usual case, is split where it lies, without a copy; big
//! numeric tables (a million-station survey) are read in parallel pieces by
//! [`Delimited::numeric_columns`]. The module does no I/O: it reads bytes.

use std::fmt;

use rayon::prelude::*;

/// The byte-order mark some editors (Excel among them) put before a UTF-8 text.
pub const UTF8_BOM: &[u8] = b"\xef\xbb\xbf";

/// What is wrong, and where: the 1-based line, and the column when one cell is at fault.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct DelimitedError {
    /// The 1-based line of the file.
    pub line: usize,
    /// The column's name, when one is at fault.
    pub column: Option<String>,
    /// What is wrong.
    pub message: String,
}

impl fmt::Display for DelimitedError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.column {
            Some(c) => write!(f, "line {}, column '{c}': {}", self.line, self.message),
            None => write!(f, "line {}: {}", self.line, self.message),
        }
    }
}

impl std::error::Error for DelimitedError {}

/// A delimited text whose header has been read.
#[derive(Debug, Clone)]
pub struct Delimited<'a> {
    bytes: &'a [u8],
    separator: u8,
    names: Vec<String>,
    header_line: usize,
    /// Offset of the first byte after the header record (and its units row).
    body: usize,
    /// The units row under the header, when there is one (`--units-row`): one per column.
    units: Option<Vec<String>>,
}

/// Whether the line under a header is a row of units (`m,deg,deg,...`): not a comment, no
/// quotes, at least one cell, and no cell a number. A data row always has a number in the
/// tables this reader reads.
fn units_row(line: &[u8], separator: u8) -> Option<Vec<String>> {
    let line = line.trim_ascii_end();
    if line.is_empty() || line[0] == b'#' || memchr::memchr(b'"', line).is_some() {
        return None;
    }
    let cells: Vec<&str> = std::str::from_utf8(line)
        .ok()?
        .split(separator as char)
        .map(str::trim)
        .collect();
    let numeric = cells.iter().any(|c| c.parse::<f64>().is_ok());
    let any = cells.iter().any(|c| !c.is_empty());
    (any && !numeric).then(|| cells.iter().map(|c| c.to_string()).collect())
}

/// The next line from `pos` (without its `\r\n`), and the offset after it.
#[inline]
fn line_at(bytes: &[u8], pos: usize, end: usize) -> (&[u8], usize) {
    let rest = &bytes[pos..end];
    let (line, next) = match memchr::memchr(b'\n', rest) {
        Some(i) => (&rest[..i], pos + i + 1),
        None => (rest, end),
    };
    (line.strip_suffix(b"\r").unwrap_or(line), next)
}

/// Whether a line is skipped: blank, or a `#` comment.
#[inline]
fn skipped(line: &[u8]) -> bool {
    line.is_empty() || line[0] == b'#'
}

/// A text file's separator, from its header line.
pub fn separator_of(header: &[u8]) -> u8 {
    [b',', b'\t', b';']
        .into_iter()
        .find(|c| header.contains(c))
        .unwrap_or(b',')
}

/// One record with quotes, from the start of `input`: parsed by csv-core into `decoded`
/// (the unquoted cells, back to back) and `ends` (where each cell ends in `decoded`).
/// Returns the bytes consumed, terminator included.
fn read_quoted(input: &[u8], separator: u8, decoded: &mut Vec<u8>, ends: &mut Vec<usize>) -> usize {
    let mut reader = csv_core::ReaderBuilder::new().delimiter(separator).build();
    // Buffers grow with the longest record seen (doubling when csv-core asks), never with
    // the rest of the text: a file of many quoted records stays linear.
    decoded.clear();
    decoded.resize(decoded.capacity().max(256), 0);
    ends.clear();
    ends.resize(ends.capacity().max(32), 0);
    let (mut consumed, mut written, mut cells) = (0, 0, 0);
    loop {
        let rest = &input[consumed..];
        let (result, nin, nout, nend) =
            reader.read_record(rest, &mut decoded[written..], &mut ends[cells..]);
        consumed += nin;
        written += nout;
        cells += nend;
        match result {
            // The record's end, or the input's: the data that came is the record.
            csv_core::ReadRecordResult::Record | csv_core::ReadRecordResult::End => break,
            // All input given: one more call with none says the text ends here.
            csv_core::ReadRecordResult::InputEmpty if rest.is_empty() => {
                if nout == 0 && nend == 0 {
                    break;
                }
            }
            csv_core::ReadRecordResult::InputEmpty => {}
            csv_core::ReadRecordResult::OutputFull => decoded.resize(decoded.len() * 2, 0),
            csv_core::ReadRecordResult::OutputEndsFull => ends.resize(ends.len() * 2, 0),
        }
    }
    decoded.truncate(written);
    ends.truncate(cells);
    // A record ended by `\r\n`: take the `\n` too, so that it does not count as a line.
    if consumed > 0 && input[consumed - 1] == b'\r' && input.get(consumed) == Some(&b'\n') {
        consumed += 1;
    }
    consumed
}

/// One row: its line, where it starts, and its cells (trimmed).
#[derive(Debug)]
pub struct Row<'r> {
    line: usize,
    offset: usize,
    source: &'r [u8],
    cells: &'r [(usize, usize)],
    names: &'r [String],
}

impl<'r> Row<'r> {
    /// The 1-based line the row starts on.
    pub fn line(&self) -> usize {
        self.line
    }

    /// Byte offset of the row's start in the text.
    pub fn offset(&self) -> usize {
        self.offset
    }

    /// Cells in the row (at least the header's: a shorter row is an error before a visit).
    pub fn len(&self) -> usize {
        self.cells.len()
    }

    /// Whether the row has no cells.
    pub fn is_empty(&self) -> bool {
        self.cells.is_empty()
    }

    /// Cell `i`, trimmed; empty when the row has no such cell.
    pub fn cell(&self, i: usize) -> &'r [u8] {
        self.cells
            .get(i)
            .map_or(&[][..], |&(a, b)| &self.source[a..b])
    }

    /// Cell `i` as text (a cell that is not UTF-8 is an error naming it).
    pub fn text(&self, i: usize) -> Result<&'r str, DelimitedError> {
        std::str::from_utf8(self.cell(i)).map_err(|_| self.error(Some(i), "not valid UTF-8"))
    }

    /// Cell `i` as a finite number.
    pub fn number(&self, i: usize) -> Result<f64, DelimitedError> {
        let cell = self.cell(i);
        match fast_float2::parse::<f64, _>(cell) {
            Ok(v) if v.is_finite() => Ok(v),
            _ => Err(self.error(
                Some(i),
                format!("'{}' is not a finite number", String::from_utf8_lossy(cell)),
            )),
        }
    }

    /// Cell `i` as a finite number, or None when it is empty.
    pub fn optional_number(&self, i: usize) -> Result<Option<f64>, DelimitedError> {
        if self.cell(i).is_empty() {
            Ok(None)
        } else {
            self.number(i).map(Some)
        }
    }

    /// An error at this row, naming column `i` when given.
    pub fn error(&self, column: Option<usize>, message: impl Into<String>) -> DelimitedError {
        DelimitedError {
            line: self.line,
            column: column.map(|i| {
                self.names
                    .get(i)
                    .cloned()
                    .unwrap_or_else(|| format!("#{}", i + 1))
            }),
            message: message.into(),
        }
    }
}

impl<'a> Delimited<'a> {
    /// Reads the header of `bytes`; None when the text has no header line (it is empty, or
    /// all blank and comments).
    pub fn new(bytes: &'a [u8]) -> Result<Option<Delimited<'a>>, DelimitedError> {
        let start = if bytes.starts_with(UTF8_BOM) {
            UTF8_BOM.len()
        } else {
            0
        };
        let (mut pos, mut number) = (start, 0);
        while pos < bytes.len() {
            let (line, next) = line_at(bytes, pos, bytes.len());
            number += 1;
            if !line.trim_ascii().is_empty() && line[0] != b'#' {
                let separator = separator_of(line);
                let mut decoded = Vec::new();
                let mut ends = Vec::new();
                let (cells, body): (Vec<&[u8]>, usize) = if memchr::memchr(b'"', line).is_none() {
                    (line.split(|b| *b == separator).collect(), next)
                } else {
                    let used = read_quoted(&bytes[pos..], separator, &mut decoded, &mut ends);
                    let mut from = 0;
                    let cells = ends
                        .iter()
                        .map(|&to| {
                            let cell = &decoded[from..to];
                            from = to;
                            cell
                        })
                        .collect();
                    (cells, pos + used)
                };
                let names = cells
                    .into_iter()
                    .map(|c| std::str::from_utf8(c.trim_ascii()).map(str::to_string))
                    .collect::<Result<Vec<_>, _>>()
                    .map_err(|_| DelimitedError {
                        line: number,
                        column: None,
                        message: "the header is not UTF-8".into(),
                    })?;
                let (next_line, after) = line_at(bytes, body.min(bytes.len()), bytes.len());
                let units = units_row(next_line, separator);
                let body = if units.is_some() { after } else { body };
                return Ok(Some(Delimited {
                    bytes,
                    separator,
                    names,
                    header_line: number,
                    body,
                    units,
                }));
            }
            pos = next;
        }
        Ok(None)
    }

    /// The header's column names, trimmed.
    pub fn names(&self) -> &[String] {
        &self.names
    }

    /// The units row under the header, one cell per column, when the file has one.
    pub fn units(&self) -> Option<&[String]> {
        self.units.as_deref()
    }

    /// The first column named `name`, ignoring ASCII case.
    pub fn find(&self, name: &str) -> Option<usize> {
        self.names.iter().position(|n| n.eq_ignore_ascii_case(name))
    }

    /// The separator found in the header: `,`, `\t` or `;`.
    pub fn separator(&self) -> u8 {
        self.separator
    }

    /// The 1-based line of the header.
    pub fn header_line(&self) -> usize {
        self.header_line
    }

    /// Visits every row after the header, in order; a visit's error stops the walk.
    pub fn for_each_row(
        &self,
        visit: &mut dyn FnMut(&Row<'_>) -> Result<(), DelimitedError>,
    ) -> Result<(), DelimitedError> {
        let first_line = self.header_line + self.newlines(self.header_start(), self.body);
        self.rows_in(self.body, self.bytes.len(), first_line, visit)
    }

    /// Where the header record starts (after the comments and blank lines before it).
    fn header_start(&self) -> usize {
        // The header record ends at `body`; its first line is `header_line`. Walk back over
        // the record's own line breaks, if a quoted header spanned lines.
        let mut pos = if self.bytes.starts_with(UTF8_BOM) {
            UTF8_BOM.len()
        } else {
            0
        };
        for _ in 1..self.header_line {
            pos = line_at(self.bytes, pos, self.bytes.len()).1;
        }
        pos
    }

    fn newlines(&self, from: usize, to: usize) -> usize {
        memchr::memchr_iter(b'\n', &self.bytes[from..to]).count()
    }

    /// Visits the rows of `from..to` (which starts a line), `first_line` being the line
    /// number at `from`.
    fn rows_in(
        &self,
        from: usize,
        to: usize,
        first_line: usize,
        visit: &mut dyn FnMut(&Row<'_>) -> Result<(), DelimitedError>,
    ) -> Result<(), DelimitedError> {
        let width = self.names.len();
        let (mut pos, mut line) = (from, first_line);
        let mut cells: Vec<(usize, usize)> = Vec::with_capacity(width + 1);
        let (mut decoded, mut ends) = (Vec::new(), Vec::new());
        while pos < to {
            // One pass to the line's end, or to a quote before it.
            let rest = &self.bytes[pos..to];
            let (quoted, text, next) = match memchr::memchr2(b'\n', b'"', rest) {
                Some(i) if rest[i] == b'\n' => {
                    let text = &rest[..i];
                    (false, text.strip_suffix(b"\r").unwrap_or(text), pos + i + 1)
                }
                Some(_) => {
                    let (text, next) = line_at(self.bytes, pos, to);
                    (true, text, next)
                }
                None => (false, rest.strip_suffix(b"\r").unwrap_or(rest), to),
            };
            if skipped(text) {
                pos = next;
                line += 1;
                continue;
            }
            cells.clear();
            // The bytes the record takes, and the lines it spans.
            let (source, used, lines): (&[u8], usize, usize) = if !quoted {
                let mut start = pos;
                for field in text.split(|b| *b == self.separator) {
                    let trimmed = field.trim_ascii_start();
                    let a = start + (field.len() - trimmed.len());
                    cells.push((a, a + trimmed.trim_ascii_end().len()));
                    start += field.len() + 1;
                }
                (self.bytes, next - pos, 1)
            } else {
                let used = read_quoted(
                    &self.bytes[pos..to],
                    self.separator,
                    &mut decoded,
                    &mut ends,
                );
                let mut a = 0;
                for &b in &ends {
                    let cell = &decoded[a..b];
                    let lead = cell.len() - cell.trim_ascii_start().len();
                    cells.push((a + lead, a + lead + cell.trim_ascii().len()));
                    a = b;
                }
                let lines = memchr::memchr_iter(b'\n', &self.bytes[pos..pos + used]).count();
                (&decoded, used, lines.max(1))
            };
            let row = Row {
                line,
                offset: pos,
                source,
                cells: &cells,
                names: &self.names,
            };
            if cells.len() < width {
                return Err(row.error(
                    None,
                    format!("{} fields where the header has {width}", cells.len()),
                ));
            }
            visit(&row)?;
            line += lines;
            pos += used.max(1);
        }
        Ok(())
    }

    /// The 1-based line of data row `r` (the r-th row after the header, from 0), for an
    /// error found after reading.
    pub fn line_of_row(&self, r: usize) -> Option<usize> {
        let mut k = 0;
        let mut found = None;
        let _ = self.for_each_row(&mut |row| {
            if k == r {
                found = Some(row.line());
                return Err(row.error(None, "found"));
            }
            k += 1;
            Ok(())
        });
        found
    }

    /// Columns `idx` of every row as finite numbers, for big numeric tables. A text without
    /// quotes is cut into pieces at line ends and read in parallel, a plain line's numbers
    /// in one walk along it (`plain_numbers`); any other line, and any text with a quote,
    /// goes through [`Self::for_each_row`], which names the line and column at fault.
    pub fn numeric_columns<const N: usize>(
        &self,
        idx: [usize; N],
    ) -> Result<[Vec<f64>; N], DelimitedError> {
        let body = &self.bytes[self.body..];
        let first_line = self.header_line + self.newlines(self.header_start(), self.body);
        // Pieces cut after a newline; each holds at most (its newlines + 1) rows.
        let pieces = (body.len() >> 20).clamp(1, 256);
        let mut cuts = vec![0];
        for k in 1..pieces {
            let target = (k * body.len() / pieces).max(cuts[cuts.len() - 1]);
            if let Some(i) = memchr::memchr(b'\n', &body[target..]) {
                cuts.push(target + i + 1);
            }
        }
        cuts.push(body.len());
        cuts.dedup();
        // Each piece's newlines, and whether it has a quote, in one parallel pass.
        let scans: Vec<(usize, bool)> = cuts
            .par_windows(2)
            .map(|w| {
                let piece = &body[w[0]..w[1]];
                (
                    memchr::memchr_iter(b'\n', piece).count(),
                    memchr::memchr(b'"', piece).is_some(),
                )
            })
            .collect();
        let repeated = (1..N).any(|k| idx[..k].contains(&idx[k]));
        if scans.iter().any(|(_, quoted)| *quoted) || idx.iter().any(|i| *i >= 64) || repeated {
            let mut out: [Vec<f64>; N] = std::array::from_fn(|_| Vec::new());
            self.for_each_row(&mut |row| {
                for (column, &i) in out.iter_mut().zip(&idx) {
                    column.push(row.number(i)?);
                }
                Ok(())
            })?;
            return Ok(out);
        }
        let capacity: Vec<usize> = scans.iter().map(|(n, _)| n + 1).collect();
        let mut lines = Vec::with_capacity(scans.len());
        let mut line = first_line;
        for (n, _) in &scans {
            lines.push(line);
            line += n;
        }
        let total: usize = capacity.iter().sum();
        let mut out: [Vec<f64>; N] = std::array::from_fn(|_| vec![0.0; total]);
        let mut role_of = [NO_ROLE; 64];
        for (k, &i) in idx.iter().enumerate() {
            if role_of[i] == NO_ROLE {
                role_of[i] = k as u8;
            }
        }
        let need = idx.iter().max().map_or(0, |m| m + 1);
        let width = self.names.len();
        // Split the output columns into each piece's part.
        let mut parts: Vec<[&mut [f64]; N]> = Vec::with_capacity(capacity.len());
        {
            let mut rest: [&mut [f64]; N] = out.each_mut().map(|v| &mut v[..]);
            for cap in &capacity {
                let mut here: [&mut [f64]; N] = std::array::from_fn(|_| &mut [][..]);
                for (h, r) in here.iter_mut().zip(rest.iter_mut()) {
                    let (a, b) = std::mem::take(r).split_at_mut(*cap);
                    (*h, *r) = (a, b);
                }
                parts.push(here);
            }
        }
        let written: Vec<Result<usize, DelimitedError>> = parts
            .into_par_iter()
            .zip(cuts.par_windows(2))
            .zip(lines.par_iter())
            .map(|((mut part, w), &line)| {
                let (from, to) = (self.body + w[0], self.body + w[1]);
                let mut n = 0;
                let mut pos = from;
                let mut at = line;
                // Plain lines in one walk; the first other line hands the rest of the
                // piece to the general path from there.
                while pos < to {
                    let (text, next) = line_at(self.bytes, pos, to);
                    if skipped(text) {
                        (pos, at) = (next, at + 1);
                        continue;
                    }
                    match plain_numbers::<N>(text, self.separator, &role_of, need, width) {
                        Some(values) => {
                            for (column, v) in part.iter_mut().zip(values) {
                                column[n] = v;
                            }
                            n += 1;
                            (pos, at) = (next, at + 1);
                        }
                        None => {
                            // One line through the general path (names the fault).
                            self.rows_in(pos, next, at, &mut |row| {
                                for (column, &i) in part.iter_mut().zip(&idx) {
                                    column[n] = row.number(i)?;
                                }
                                n += 1;
                                Ok(())
                            })?;
                            (pos, at) = (next, at + 1);
                        }
                    }
                }
                Ok(n)
            })
            .collect();
        // Close the gaps that comment or blank lines left in the pieces.
        let (mut filled, mut start) = (0, 0);
        for (result, cap) in written.into_iter().zip(&capacity) {
            let n = result?;
            if start != filled {
                for v in out.iter_mut() {
                    v.copy_within(start..start + n, filled);
                }
            }
            filled += n;
            start += cap;
        }
        for v in out.iter_mut() {
            v.truncate(filled);
        }
        Ok(out)
    }
}

/// A column that is none of the wanted ones.
const NO_ROLE: u8 = u8::MAX;

/// The numbers of a plain line (every wanted cell a number with no space around it), read
/// in one walk: each number is parsed where it starts and must end at a separator or at
/// the line's end, so the separators need not be found first. None for any other line,
/// which the general path then reads (and names, when it is wrong); a line taken here is
/// one the general path would read to the same bits.
#[inline]
fn plain_numbers<const N: usize>(
    line: &[u8],
    sep: u8,
    role_of: &[u8; 64],
    need: usize,
    width: usize,
) -> Option<[f64; N]> {
    let mut values = [0.0; N];
    let mut pos = 0;
    // Whether the last cell read ended the line (no separator after it).
    let mut ended = false;
    for &role in role_of.iter().take(need) {
        if ended {
            return None; // a cell short: the general path names it
        }
        if role == NO_ROLE {
            // Not wanted: skip to the next separator.
            let i = memchr::memchr(sep, &line[pos..])?;
            pos += i + 1;
            continue;
        }
        let rest = &line[pos..];
        let (v, used) = fast_float2::parse_partial::<f64, _>(rest).ok()?;
        if used == 0 || !v.is_finite() {
            return None;
        }
        match rest.get(used) {
            None => (pos, ended) = (line.len(), true),
            Some(&b) if b == sep => pos += used + 1,
            Some(_) => return None,
        }
        values[role as usize] = v;
    }
    // The row must have the header's cells, as on the general path.
    let cells = if ended {
        need
    } else {
        need + 1 + memchr::memchr_iter(sep, &line[pos..]).take(width).count()
    };
    (cells >= width).then_some(values)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rows(text: &str) -> Result<Vec<(usize, Vec<String>)>, DelimitedError> {
        let d = Delimited::new(text.as_bytes())?.expect("a header"); // ok: test
        let mut out = Vec::new();
        d.for_each_row(&mut |row| {
            let cells = (0..row.len())
                .map(|i| row.text(i).map(str::to_string))
                .collect::<Result<_, _>>()?;
            out.push((row.line(), cells));
            Ok(())
        })?;
        Ok(out)
    }

    fn table(bytes: &[u8]) -> Delimited<'_> {
        Delimited::new(bytes).expect("ok").expect("header") // ok: test
    }

    fn strings(v: &[&str]) -> Vec<String> {
        v.iter().map(|s| s.to_string()).collect()
    }

    #[test]
    fn header_after_a_mark_comments_and_blank_lines() {
        let text = "\u{feff}# exported\n\n MD ;Inc;Azi\n# note\n0;0;0\r\n\n100; 5.5 ;45.25\n";
        let d = table(text.as_bytes());
        assert_eq!(d.names(), strings(&["MD", "Inc", "Azi"]).as_slice());
        assert_eq!((d.separator(), d.header_line()), (b';', 3));
        assert_eq!(d.find("inc"), Some(1));
        assert_eq!(
            rows(text).expect("ok"), // ok: test
            vec![
                (5, strings(&["0", "0", "0"])),
                (7, strings(&["100", "5.5", "45.25"]))
            ]
        );
        // A mark then a comment line: the lines still count from the file's first.
        let text = "\u{feff}# c\nmd,inc\n# d\n1,2\n";
        assert_eq!(rows(text).expect("ok")[0].0, 4); // ok: test
        assert!(Delimited::new(b"\n# only\n  \n").expect("ok").is_none()); // ok: test
        assert!(Delimited::new(b"").expect("ok").is_none()); // ok: test
    }

    #[test]
    fn separators_from_the_header() {
        for (header, sep) in [("a,b", b','), ("a\tb", b'\t'), ("a;b", b';'), ("a", b',')] {
            assert_eq!(separator_of(header.as_bytes()), sep);
        }
        let got = rows("a\tb (deg)\n 1 \t2\n").expect("tabs"); // ok: test
        assert_eq!(got, vec![(2, strings(&["1", "2"]))]);
    }

    #[test]
    fn quoted_cells_hold_separators_quotes_and_line_breaks() {
        let text = "\"md\",\"name\",x\n1,\"a, \"\"b\"\"\",2\n2,\"two\nlines\" ,3\n4,plain,5\n";
        let got = rows(text).expect("quoted"); // ok: test
        assert_eq!(
            got,
            vec![
                (2, strings(&["1", "a, \"b\"", "2"])),
                (3, strings(&["2", "two\nlines", "3"])),
                (5, strings(&["4", "plain", "5"])),
            ]
        );
        let d = table(text.as_bytes());
        assert_eq!(d.names(), strings(&["md", "name", "x"]).as_slice());
        assert_eq!(d.line_of_row(2), Some(5));
        // A cell longer than the first buffer, and many quoted records.
        let long = "x".repeat(5000);
        let text = format!("a,b\n\"{long}\",1\n") + &"\"q\",2\n".repeat(10_000);
        let got = rows(&text).expect("quoted"); // ok: test
        assert_eq!(
            (got.len(), got[0].1[0].len(), got[10_000].0),
            (10_001, 5000, 10_002)
        );
        // An unterminated quote ends with the text, without a hang.
        assert_eq!(rows("a,b\n1,\"open\n").expect("ok").len(), 1); // ok: test
    }

    #[test]
    fn short_rows_and_bad_cells_name_line_and_column() {
        let e = rows("a,b,c\n1,2,3\n1,2\n").expect_err("short");
        assert_eq!(e.to_string(), "line 3: 2 fields where the header has 3");
        // Extra cells are ignored.
        assert_eq!(rows("a,b\n1,2,3\n").expect("extra")[0].1.len(), 3); // ok: test
        let d = table(b"a,b\n1,x\n");
        let e = d
            .for_each_row(&mut |row| row.number(1).map(|_| ()))
            .expect_err("bad cell");
        assert_eq!(
            e.to_string(),
            "line 2, column 'b': 'x' is not a finite number"
        );
        let e = Delimited::new(b"a,\xff\n").expect_err("header not UTF-8");
        assert_eq!(e.to_string(), "line 1: the header is not UTF-8");
    }

    #[test]
    fn plain_lines_are_read_in_one_walk_and_the_rest_left_to_the_general_path() {
        let mut role_of = [NO_ROLE; 64];
        (role_of[0], role_of[2], role_of[3]) = (0, 1, 2); // md, x, inc, azi
        let plain = |line: &str| plain_numbers::<3>(line.as_bytes(), b',', &role_of, 4, 4);
        assert_eq!(plain("10.5,abc,3.25,359.5"), Some([10.5, 3.25, 359.5]));
        assert_eq!(plain("1e3,,-0.0,7,extra"), Some([1000.0, -0.0, 7.0]));
        // A row shorter than the header is left to the general path, which refuses it.
        let wide = |line: &str| plain_numbers::<3>(line.as_bytes(), b',', &role_of, 4, 6);
        assert_eq!(wide("1,x,2,3,4"), None);
        assert_eq!(wide("1,x,2,3,4,"), Some([1.0, 2.0, 3.0]));
        assert_eq!(wide("1,x,2,3"), None);
        for line in [
            " 10,x,1,2",  // a space: the general path trims it
            "10 ,x,1,2",  // likewise
            "10,x,1",     // a field short
            "10,x,1,2x",  // not a number
            "10,x,nan,2", // not finite
            "10,x,,2",    // empty
            "10",         // no comma to skip to
        ] {
            assert_eq!(plain(line), None, "{line}");
        }
        // Both paths give the same bits where both read a line.
        let text = "md,x,inc,azi\n10.5,abc,3.25,359.5\n 11 ,y, 3.5 ,0.25 \n";
        let d = table(text.as_bytes());
        let [md, inc, azi] = d.numeric_columns([0, 2, 3]).expect("numbers"); // ok: test
        assert_eq!(
            (md, inc, azi),
            (vec![10.5, 11.0], vec![3.25, 3.5], vec![359.5, 0.25])
        );
    }

    #[test]
    fn numeric_columns_in_parallel_pieces_name_bad_cells() {
        // Many pieces: a long text with a comment line inside and a bad cell near the end.
        let mut long = String::from("md,inc,azi\n");
        for i in 0..200_000 {
            long.push_str(&format!("{i},1.0,2.0\n"));
            if i == 123_456 {
                long.push_str("# a comment in the middle\n");
            }
        }
        let d = table(long.as_bytes());
        let [md, _, _] = d.numeric_columns([0, 1, 2]).expect("numbers"); // ok: test
        assert_eq!(md.len(), 200_000);
        assert!(md.iter().enumerate().all(|(i, m)| *m == i as f64));
        long.push_str("200000,x,2\n");
        let d = table(long.as_bytes());
        let e = d.numeric_columns([0, 1, 2]).expect_err("bad");
        assert_eq!(
            e.to_string(),
            "line 200003, column 'inc': 'x' is not a finite number"
        );
        // The same text with a quote somewhere goes the sequential way, to the same answer.
        let quoted = long.replacen("5,1.0", "\"5\",1.0", 1);
        let d = table(quoted.as_bytes());
        assert_eq!(d.numeric_columns([0, 1, 2]).expect_err("bad"), e);
        let d = table(b"md,inc,azi\n0,0\n");
        let e = d.numeric_columns([0, 1, 2]).expect_err("short row");
        assert_eq!(e.to_string(), "line 2: 2 fields where the header has 3");
    }
}
