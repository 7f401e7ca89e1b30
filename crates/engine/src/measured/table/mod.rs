//! Measured-data files: a streaming parser for numeric text tables, and the two kinds of file
//! built on it.
//!
//! # Formats
//!
//! A *table* is UTF-8 (or ASCII) text: one header row of column names, then rows of numbers.
//!
//! * **Delimiter**, detected from the header row (outside double quotes): a `,` makes it
//!   comma-separated (CSV); else a `;` semicolon-separated (the usual export of spreadsheets set
//!   to a decimal comma); else a tab tab-separated (TSV); else fields are separated by runs of
//!   spaces and tabs (the fixed-width or whitespace format of many loggers). See [`Delimiter`].
//! * **Quotes**: a field may be wrapped in double quotes (`"time (s)"`), with `""` standing for
//!   one `"` inside; the quotes are removed. Quoted fields cannot span lines.
//! * **Lines** end in `\n` or `\r\n`. A UTF-8 byte-order mark at the start of the file is
//!   skipped. Blank lines and lines whose first non-blank character is `#` (comments) are
//!   skipped anywhere, but still counted, so line numbers in errors are those of the file.
//!   Comment lines are skipped unread and may hold any bytes.
//! * **Header**: at least two names, none empty, no two equal (names are trimmed).
//! * **Rows**: as many fields as the header; each field, trimmed, is a finite number as read by
//!   Rust's `str::parse::<f64>` (`1`, `-2.5`, `1e-3`, `.5`; a decimal point, not a comma).
//!
//! Two kinds of file are read from a [`Table`]:
//!
//! * a **record file** ([`TimeSeries`]): first column time in seconds, uniformly sampled
//!   (within [`TIME_STEP_REL_TOL`](crate::tolerances::TIME_STEP_REL_TOL)), then one column per station;
//! * a **spectrum file** ([`SpectrumTable`]): first column frequency in Hz, strictly increasing
//!   and `>= 0`, then one or more PSD columns, each value `>= 0`.
//!
//! Every problem is an [`Error::Parse`] naming the 1-based file line and column (field), with
//! what was expected and what was found, e.g.
//! ``line 12, column 3: non-numeric cell `abc`, expected a number``.
//!
//! # Streaming
//!
//! [`TableReader`] takes the file in chunks split anywhere (inside a line, a UTF-8 character or
//! a `\r\n`) and keeps only the numbers (one `Vec<f64>` per column) and the one incomplete line
//! at the end of the last chunk; the work is linear in the number of bytes. A line may be at
//! most [`MAX_LINE_BYTES`] long, so a file without line ends cannot grow that buffer without
//! bound. [`parse_table`] is the one-shot form; both give the same table or the same error for
//! any split of the input.
//!
//! The code: `fields` splits a line into cells and reads numbers, `lines` turns chunks into
//! lines, `reader` builds the table from them ([`TableReader`]), `files` reads the two kinds of
//! file from a table.

mod fields;
mod files;
mod lines;
mod reader;

pub use fields::Delimiter;
pub use files::{Channel, SpectrumTable, TimeSeries};
pub use lines::MAX_LINE_BYTES;
pub use reader::{parse_table, TableReader};

use crate::error::Error;

/// A parsed numeric table: one header row + numeric rows, stored by column.
///
/// Every cell is a finite number; every column has [`Table::n_rows`] values and there are at
/// least two columns and one row.
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    pub(crate) headers: Vec<String>,
    pub(crate) columns: Vec<Vec<f64>>,
    pub(crate) delimiter: Delimiter,
    pub(crate) header_line: usize,
    /// `(row, line)` at the first row and at every row not on the line after the previous row
    /// (i.e. after skipped comment or blank lines): the file line of any row, compactly.
    pub(crate) line_runs: Vec<(usize, usize)>,
}

impl Table {
    /// Column names, trimmed and unquoted, in file order.
    pub fn headers(&self) -> &[String] {
        &self.headers
    }

    /// Number of columns (at least 2).
    pub fn n_columns(&self) -> usize {
        self.headers.len()
    }

    /// Number of data rows (at least 1).
    pub fn n_rows(&self) -> usize {
        self.columns.first().map_or(0, Vec::len)
    }

    /// The values of column `i` (0-based, `i < n_columns()`), one per row; an empty slice,
    /// not a panic, when `i >= n_columns()`.
    pub fn column(&self, i: usize) -> &[f64] {
        self.columns.get(i).map_or(&[], Vec::as_slice)
    }

    /// Index of the column named `name` (compared with the trimmed header names, exactly).
    pub fn column_index(&self, name: &str) -> Option<usize> {
        let name = name.trim();
        self.headers.iter().position(|h| h == name)
    }

    /// The field separator detected from the header.
    pub fn delimiter(&self) -> Delimiter {
        self.delimiter
    }

    /// 1-based file line of the header row.
    pub fn header_line(&self) -> usize {
        self.header_line
    }

    /// 1-based file line of the first data row.
    pub fn first_data_line(&self) -> usize {
        self.line_runs.first().map_or(0, |&(_, line)| line)
    }

    /// 1-based file line of data row `row` (0-based), `None` when `row >= n_rows()`.
    pub fn line_of_row(&self, row: usize) -> Option<usize> {
        if row >= self.n_rows() {
            return None;
        }
        let k = self.line_runs.partition_point(|&(r, _)| r <= row);
        let (r0, line0) = self.line_runs[k.checked_sub(1)?];
        Some(line0 + (row - r0))
    }

    /// The file line of `row`, 0 when there is none (for messages).
    pub(crate) fn line(&self, row: usize) -> usize {
        self.line_of_row(row).unwrap_or(0)
    }
}

/// An [`Error::Parse`] at a 1-based line and column (0: the whole line or file).
pub(crate) fn parse_error(line: usize, column: usize, message: String) -> Error {
    Error::Parse {
        line,
        column,
        message,
    }
}
