//! [`TableReader`]: the header and the rows of a table from its lines, chunk by chunk.

use std::collections::HashMap;

use crate::error::Error;
use crate::measured::table::fields::{parse_cell, show, split_fields, Delimiter};
use crate::measured::table::lines::{classify, Line, Lines};
use crate::measured::table::{parse_error, Table};

/// Incremental reader: push arbitrary byte chunks (split anywhere, even inside a UTF-8 char or
/// a `\r\n`), then finish.
///
/// Each complete line is checked as soon as its `\n` arrives, so [`TableReader::push`] reports a
/// bad row without waiting for the rest of the file. After an error the reader keeps returning
/// that error.
///
/// ```
/// use groundvib_engine::measured::table::TableReader;
/// let mut reader = TableReader::new();
/// for chunk in [&b"time,a\n0,1"[..], b".5\n0.01,", b"2\n"] {
///     reader.push(chunk)?;
/// }
/// assert_eq!(reader.rows_read(), 2);
/// let table = reader.finish()?;
/// assert_eq!(table.column(1), &[1.5, 2.0]);
/// # Ok::<(), groundvib_engine::Error>(())
/// ```
#[derive(Debug, Clone)]
pub struct TableReader {
    /// The line stream: the incomplete last line and the number of lines completed.
    lines: Lines,
    bytes: u64,
    /// The last comment line before the header (0: none), for a hint.
    last_comment_line: usize,
    failed: Option<Error>,
    headers: Vec<String>,
    header_line: usize,
    delimiter: Delimiter,
    columns: Vec<Vec<f64>>,
    line_runs: Vec<(usize, usize)>,
    last_data_line: usize,
    rows: usize,
    /// Scratch: the unquoted fields of the current line, and their byte ranges in it.
    cells: String,
    spans: Vec<(usize, usize)>,
    /// Scratch: the numbers of the current row.
    values: Vec<f64>,
}

impl Default for TableReader {
    fn default() -> Self {
        Self::new()
    }
}

impl TableReader {
    /// A reader that has seen no bytes.
    pub fn new() -> Self {
        Self {
            lines: Lines::default(),
            bytes: 0,
            last_comment_line: 0,
            failed: None,
            headers: Vec::new(),
            header_line: 0,
            delimiter: Delimiter::Whitespace,
            columns: Vec::new(),
            line_runs: Vec::new(),
            last_data_line: 0,
            rows: 0,
            cells: String::new(),
            spans: Vec::new(),
            values: Vec::new(),
        }
    }

    /// Read the next chunk of the file.
    ///
    /// # Errors
    /// [`Error::Parse`] for the first bad line completed by this chunk (bad header, bad row,
    /// invalid UTF-8); once failed, every later call returns the same error.
    pub fn push(&mut self, chunk: &[u8]) -> Result<(), Error> {
        if let Some(e) = &self.failed {
            return Err(e.clone());
        }
        self.bytes += chunk.len() as u64;
        let result = self.push_lines(chunk);
        if let Err(e) = &result {
            self.failed = Some(e.clone());
        }
        result
    }

    fn push_lines(&mut self, chunk: &[u8]) -> Result<(), Error> {
        let mut lines = std::mem::take(&mut self.lines);
        let result = lines.push(chunk, |n, raw| self.take_line(n, raw));
        self.lines = lines;
        result
    }

    /// Bytes pushed so far.
    pub fn bytes_read(&self) -> u64 {
        self.bytes
    }

    /// Data rows accepted so far (complete lines only).
    pub fn rows_read(&self) -> usize {
        self.rows
    }

    /// End of the file: read the last line (if it has no `\n`) and return the table.
    ///
    /// # Errors
    /// The error of an earlier [`TableReader::push`]; an [`Error::Parse`] for a bad last line;
    /// and, with column 0 and the line number of the last line of the file (0 if the file has
    /// no lines at all), ``empty file: expected a header row and at least one data row`` when
    /// there is no header, or ``empty file: expected at least one data row after the header
    /// on line N`` when there is a header but no data row.
    pub fn finish(mut self) -> Result<Table, Error> {
        if let Some(e) = self.failed.take() {
            return Err(e);
        }
        let mut lines = std::mem::take(&mut self.lines);
        lines.finish(|n, raw| self.take_line(n, raw))?;
        let last_line = lines.number;
        if self.headers.is_empty() {
            return Err(parse_error(
                last_line,
                0,
                "empty file: expected a header row and at least one data row".to_owned(),
            ));
        }
        if self.rows == 0 {
            return Err(parse_error(
                last_line,
                0,
                format!(
                    "empty file: expected at least one data row after the header on line {}",
                    self.header_line
                ),
            ));
        }
        Ok(Table {
            headers: self.headers,
            columns: self.columns,
            delimiter: self.delimiter,
            header_line: self.header_line,
            line_runs: self.line_runs,
        })
    }

    /// Line `number` of the file, without its `\n`.
    fn take_line(&mut self, number: usize, raw: &[u8]) -> Result<(), Error> {
        match classify(number, raw)? {
            Line::Blank => Ok(()),
            Line::Comment => {
                self.last_comment_line = number;
                Ok(())
            }
            Line::Text(text) if self.headers.is_empty() => self.header(number, text),
            Line::Text(text) => self.row(number, text),
        }
    }

    fn header(&mut self, line: usize, text: &str) -> Result<(), Error> {
        let delimiter = Delimiter::detect(text);
        split_fields(text, delimiter, &mut self.cells, &mut self.spans);
        let mut headers: Vec<String> = Vec::with_capacity(self.spans.len());
        let mut seen: HashMap<&str, usize> = HashMap::with_capacity(self.spans.len());
        for (k, &(s, e)) in self.spans.iter().enumerate() {
            let name = self.cells[s..e].trim();
            if name.is_empty() {
                return Err(parse_error(
                    line,
                    k + 1,
                    "empty column name in the header, expected a name".to_owned(),
                ));
            }
            if let Some(j) = seen.insert(name, k) {
                return Err(parse_error(
                    line,
                    k + 1,
                    format!(
                        "duplicate column name `{}` in columns {} and {}, expected distinct names",
                        show(name),
                        j + 1,
                        k + 1
                    ),
                ));
            }
            headers.push(name.to_owned());
        }
        if headers.len() < 2 {
            let found = headers.first().map_or(String::new(), |h| show(h));
            return Err(parse_error(
                line,
                0,
                format!(
                    "expected at least two columns: time or frequency, then one or more data \
                     columns; the header has 1 (`{found}`)"
                ),
            ));
        }
        if headers.iter().all(|h| h.parse::<f64>().is_ok()) {
            let hint = if self.last_comment_line > 0 {
                format!(
                    " (is the comment on line {} the header? remove its `#`)",
                    self.last_comment_line
                )
            } else {
                String::new()
            };
            return Err(parse_error(
                line,
                0,
                format!("expected a header row of column names, found only numbers{hint}"),
            ));
        }
        self.columns = vec![Vec::new(); headers.len()];
        self.headers = headers;
        self.header_line = line;
        self.delimiter = delimiter;
        Ok(())
    }

    fn row(&mut self, line: usize, text: &str) -> Result<(), Error> {
        split_fields(text, self.delimiter, &mut self.cells, &mut self.spans);
        let (n, found) = (self.headers.len(), self.spans.len());
        if found != n {
            return Err(parse_error(
                line,
                found.min(n) + 1,
                format!(
                    "row has {found} field{}, the header has {n}",
                    if found == 1 { "" } else { "s" }
                ),
            ));
        }
        // Check the whole row before storing any of it, so the columns stay equally long.
        self.values.clear();
        for (k, &(s, e)) in self.spans.iter().enumerate() {
            let v = parse_cell(self.cells[s..e].trim()).map_err(|m| parse_error(line, k + 1, m))?;
            self.values.push(v);
        }
        for (column, &v) in self.columns.iter_mut().zip(&self.values) {
            column.push(v);
        }
        if self.rows == 0 || line != self.last_data_line + 1 {
            self.line_runs.push((self.rows, line));
        }
        self.last_data_line = line;
        self.rows += 1;
        Ok(())
    }
}

/// Parse a whole file at once (= [`TableReader::new`], one [`TableReader::push`],
/// [`TableReader::finish`]).
///
/// # Errors
/// [`Error::Parse`] naming the line and column; see the [module docs](super) and
/// [`TableReader::finish`].
///
/// ```
/// use groundvib_engine::measured::table::{parse_table, Delimiter};
/// let file = "# site A, 2024-05-02\n\"time (s)\";\"ch 1\"\n0;0,5\n";
/// let err = parse_table(file.as_bytes()).unwrap_err();
/// assert_eq!(
///     err.to_string(),
///     "line 3, column 2: non-numeric cell `0,5`, expected a number (decimal comma? use a point)"
/// );
///
/// let table = parse_table(b"\"time (s)\";\"ch 1\"\n0;0.5\n0.01;-0.25\n")?;
/// assert_eq!(table.delimiter(), Delimiter::Semicolon);
/// assert_eq!(table.headers(), ["time (s)", "ch 1"]);
/// assert_eq!(table.column(1), &[0.5, -0.25]);
/// assert_eq!(table.first_data_line(), 2);
/// # Ok::<(), groundvib_engine::Error>(())
/// ```
pub fn parse_table(bytes: &[u8]) -> Result<Table, Error> {
    let mut reader = TableReader::new();
    reader.push(bytes)?;
    reader.finish()
}
