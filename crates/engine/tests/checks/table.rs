//! Measured-data files ([`groundvib_engine::measured::table`]): every delimiter, quoting, CRLF, BOM,
//! comments and blank lines with exact line numbers in errors, every bad-file case, chunked
//! reading equal to one-shot reading for every split point and for random chunk sizes, record
//! and spectrum files, and seeded random bytes and mutations of a valid file (errors, never
//! panics). The fixtures are `tests/data/records/`.

use groundvib_engine::measured::analysis::MIN_SAMPLES;
use groundvib_engine::measured::table::{
    parse_table, Delimiter, SpectrumTable, Table, TableReader, TimeSeries, MAX_LINE_BYTES,
};
use groundvib_engine::tolerances::TIME_STEP_REL_TOL;
use groundvib_engine::Error;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

const STATIONS: &[u8] = include_bytes!("../../../../tests/data/records/three_stations.csv");
const SITE_PSD: &[u8] = include_bytes!("../../../../tests/data/records/site_psd.txt");

/// The `(line, column, message)` of a parse error; panics on any other outcome.
fn parse_err(result: Result<impl std::fmt::Debug, Error>) -> (usize, usize, String) {
    match result {
        Err(Error::Parse {
            line,
            column,
            message,
        }) => (line, column, message),
        other => panic!("expected Error::Parse, got {other:?}"),
    }
}

/// Assert that `file` fails at `line`, `column` with a message containing every `keyword`.
#[track_caller]
fn assert_fails(file: &str, line: usize, column: usize, keywords: &[&str]) {
    let (l, c, m) = parse_err(parse_table(file.as_bytes()));
    assert_eq!((l, c), (line, column), "{m:?} for {file:?}");
    for k in keywords {
        assert!(m.contains(k), "{m:?} lacks {k:?} (file {file:?})");
    }
    // Chunked reading reports the same error.
    assert_eq!(
        parse_table(file.as_bytes()),
        read_in_chunks(file.as_bytes(), &[1])
    );
}

/// Read `bytes` through a [`TableReader`] in chunks of the given sizes (cycled; 0 pushes an
/// empty chunk). The first error of a push ends the reading, as a caller would.
fn read_in_chunks(bytes: &[u8], sizes: &[usize]) -> Result<Table, Error> {
    let mut reader = TableReader::new();
    let mut rest = bytes;
    let mut k = 0;
    while !rest.is_empty() {
        let n = sizes[k % sizes.len()].min(rest.len());
        k += 1;
        reader.push(&rest[..n])?;
        rest = &rest[n..];
    }
    assert_eq!(reader.bytes_read(), bytes.len() as u64);
    reader.finish()
}

/// Read `bytes` split in two at `at`.
fn read_split(bytes: &[u8], at: usize) -> Result<Table, Error> {
    let mut reader = TableReader::default();
    reader.push(&bytes[..at])?;
    reader.push(&bytes[at..])?;
    reader.finish()
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn comma_file_gives_headers_columns_and_lines() {
    let t = parse_table(b"time,a,b\n0,1,-2\n0.5,1e-3,+4.25\n").unwrap();
    assert_eq!(t.delimiter(), Delimiter::Comma);
    assert_eq!(t.headers(), ["time", "a", "b"]);
    assert_eq!((t.n_columns(), t.n_rows()), (3, 2));
    assert_eq!(t.column(0), &[0.0, 0.5]);
    assert_eq!(t.column(1), &[1.0, 1e-3]);
    assert_eq!(t.column(2), &[-2.0, 4.25]);
    assert!(t.column(3).is_empty());
    assert_eq!(t.column_index("b"), Some(2));
    assert_eq!(t.column_index(" a "), Some(1));
    assert_eq!(t.column_index("c"), None);
    assert_eq!((t.header_line(), t.first_data_line()), (1, 2));
    assert_eq!(t.line_of_row(1), Some(3));
    assert_eq!(t.line_of_row(2), None);
    // No trailing newline: the last line still counts.
    assert_eq!(
        parse_table(b"time,a\n0,1\n1,2").unwrap().column(1),
        &[1.0, 2.0]
    );
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn semicolon_tab_and_whitespace_files() {
    let cases: [(&str, Delimiter); 5] = [
        ("t;x\n1; 2\n3 ;4\n", Delimiter::Semicolon),
        ("t\tx\n1\t2\n3\t 4\n", Delimiter::Tab),
        ("t x\n1 2\n3 4\n", Delimiter::Whitespace),
        ("  t     x  \n\t1    2\n 3\t\t4   \n", Delimiter::Whitespace),
        ("t, x\n 1 , 2\n3,4\n", Delimiter::Comma),
    ];
    for (file, delimiter) in cases {
        let t = parse_table(file.as_bytes()).unwrap_or_else(|e| panic!("{file:?}: {e}"));
        assert_eq!(t.delimiter(), delimiter, "{file:?}");
        assert_eq!(t.headers(), ["t", "x"], "{file:?}");
        assert_eq!(t.column(0), &[1.0, 3.0], "{file:?}");
        assert_eq!(t.column(1), &[2.0, 4.0], "{file:?}");
    }
    // In a tab file every tab separates: two tabs leave an empty cell.
    assert_fails(
        "t\tx\n1\t\t2\n",
        2,
        3,
        &["row has 3 fields", "the header has 2"],
    );
    // A semicolon file may hold commas in quotes only in its header: `,` outside quotes wins.
    assert_eq!(
        parse_table(b"\"a,b\";c\n1;2\n").unwrap().delimiter(),
        Delimiter::Semicolon
    );
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn quoted_headers_and_cells_are_unquoted() {
    let t = parse_table(
        b"\"time (s)\",\"station, near\", \"say \"\"hi\"\"\" ,\"\xc2\xb5m\"\n\"0\",1,2,3\n",
    )
    .unwrap();
    assert_eq!(
        t.headers(),
        ["time (s)", "station, near", "say \"hi\"", "µm"]
    );
    assert_eq!(t.column(0), &[0.0]);
    let t = parse_table(b"\"time (s)\"  \"ch 1\" \"ch 2\"\n0 1\t2\n").unwrap();
    assert_eq!(t.delimiter(), Delimiter::Whitespace);
    assert_eq!(t.headers(), ["time (s)", "ch 1", "ch 2"]);
    let t = parse_table(b"'t';\"x\"\n1;\"2,5e0\"\n");
    let (l, c, m) = parse_err(t);
    assert_eq!((l, c), (2, 2));
    assert!(m.contains("decimal comma"), "{m}");
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn crlf_and_bom_are_accepted() {
    let lf = parse_table(b"time,a\n0,1\n1,2\n").unwrap();
    for file in [
        &b"time,a\r\n0,1\r\n1,2\r\n"[..],
        b"\xef\xbb\xbftime,a\n0,1\n1,2\n",
        b"\xef\xbb\xbftime,a\r\n0,1\r\n1,2",
        b"time,a\r\n0,1\n1,2\r\n",
    ] {
        assert_eq!(parse_table(file).unwrap(), lf, "{file:?}");
    }
    // CRLF on a tab file: the `\r` is not part of the last cell.
    let t = parse_table(b"t\tx\r\n1\t2\r\n").unwrap();
    assert_eq!(t.column(1), &[2.0]);
    // A BOM is skipped only at the start of the file.
    assert_fails("t,x\n\u{feff}1,2\n", 2, 1, &["non-numeric"]);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn comments_and_blank_lines_are_skipped_but_counted() {
    let file = "# site A\n\n   # indented comment\ntime,a\n\n0,1\n# mid\n1,2\n2,3\n \t \n3,4\n";
    let t = parse_table(file.as_bytes()).unwrap();
    assert_eq!(t.column(1), &[1.0, 2.0, 3.0, 4.0]);
    assert_eq!(t.header_line(), 4);
    assert_eq!(t.first_data_line(), 6);
    let lines: Vec<_> = (0..4).map(|r| t.line_of_row(r).unwrap()).collect();
    assert_eq!(lines, [6, 8, 9, 11]);
    // Errors name the file's line, comments included.
    assert_fails(
        "# site A\n\n   # indented\ntime,a\n\n0,1\n# mid\n1,x\n",
        8,
        2,
        &["non-numeric", "`x`"],
    );
    // A comment line may hold any bytes (Latin-1 here); it is not read.
    let t = parse_table(b"# T in \xb0C\ntime,a\n0,1\n").unwrap();
    assert_eq!(t.header_line(), 2);
    // The fixture: two comment lines and a blank line before the header, a comment and a
    // blank line after row 32.
    let t = parse_table(STATIONS).unwrap();
    assert_eq!(t.headers(), ["time (s)", "near", "mid", "far"]);
    assert_eq!(
        (t.n_rows(), t.header_line(), t.first_data_line()),
        (64, 4, 5)
    );
    assert_eq!(t.line_of_row(31), Some(36));
    assert_eq!(t.line_of_row(32), Some(39));
    assert_eq!(t.line_of_row(63), Some(70));
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn bad_headers_are_named() {
    assert_fails("time,,b\n0,1,2\n", 1, 2, &["empty column name"]);
    assert_fails("# c\ntime,a,\n0,1,2\n", 2, 3, &["empty column name"]);
    assert_fails("t;\"\"\n0;1\n", 1, 2, &["empty column name"]);
    assert_fails(
        "time,a,b,a\n0,1,2,3\n",
        1,
        4,
        &["duplicate column name `a`", "columns 2 and 4"],
    );
    assert_fails(
        "t, x ,\"x\"\n0,1,2\n",
        1,
        3,
        &["duplicate", "columns 2 and 3"],
    );
    assert_fails(
        "\n\ntime\n0\n",
        3,
        0,
        &[
            "expected at least two columns",
            "time or frequency",
            "`time`",
        ],
    );
    assert_fails("0,1\n1,2\n", 1, 0, &["header row", "found only numbers"]);
    assert_fails(
        "# t a\n\n0 1\n1 2\n",
        3,
        0,
        &["found only numbers", "comment on line 1 the header"],
    );
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn bad_rows_are_named() {
    assert_fails(
        "t,a,b\n0,1,2\n1,2,3,4\n",
        3,
        4,
        &["row has 4 fields, the header has 3"],
    );
    assert_fails(
        "t,a,b\n0,1,2\n1,2\n",
        3,
        3,
        &["row has 2 fields, the header has 3"],
    );
    assert_fails("t a b\n0 1 2\n1\n", 3, 2, &["row has 1 field,", "has 3"]);
    assert_fails("t,a\n0,1\n1,2,\n", 3, 3, &["row has 3 fields"]);
    assert_fails(
        "t,a\n0,abc\n",
        2,
        2,
        &["non-numeric cell `abc`", "expected a number"],
    );
    assert_fails(
        "t;a\n0;1,5\n",
        2,
        2,
        &["`1,5`", "(decimal comma? use a point)"],
    );
    assert_fails("t\ta\n0\t-1,5e-3\n", 2, 2, &["decimal comma"]);
    let (_, _, m) = parse_err(parse_table(b"t;a\n0;1,5,6\n"));
    assert!(!m.contains("decimal comma"), "{m}");
    assert_fails("t,a\n0, \n", 2, 2, &["empty cell", "expected a number"]);
    assert_fails("t;a\n;1\n", 2, 1, &["empty cell"]);
    assert_fails("t,a\n0,nan\n", 2, 2, &["cell `nan` is not a finite number"]);
    assert_fails("t,a\n-inf,1\n", 2, 1, &["`-inf`", "not a finite number"]);
    assert_fails(
        "t,a\n0,1e999\n",
        2,
        2,
        &["`1e999`", "not a finite number", "too large"],
    );
    assert_fails("t,a\n0,1 2\n", 2, 2, &["non-numeric cell `1 2`"]);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn long_cells_are_cut_on_a_character_boundary() {
    let cell = "Ω".repeat(100);
    let (l, c, m) = parse_err(parse_table(format!("t,a\n0,{cell}\n").as_bytes()));
    assert_eq!((l, c), (2, 2));
    let quoted = m.split('`').nth(1).unwrap();
    assert_eq!(quoted, format!("{}…", "Ω".repeat(40)));
    assert!(m.len() < 200, "{m}");
    // Control characters are escaped.
    let (_, _, m) = parse_err(parse_table(b"t,a\n0,a\x07b\n"));
    assert!(m.contains("`a\\u{7}b`"), "{m}");
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn invalid_utf8_names_the_line() {
    let (l, c, m) = parse_err(parse_table(b"t,a\n0,1\n# ok \xff\n1,\xff2\n"));
    assert_eq!((l, c), (4, 0));
    assert!(m.contains("UTF-8") && m.contains("byte 3"), "{m}");
    let (l, _, m) = parse_err(parse_table(b"t,\xc3\n0,1\n"));
    assert_eq!(l, 1);
    assert!(m.contains("UTF-8"), "{m}");
    // A BOM on a later line or a cut BOM at the start is not skipped.
    let (l, _, m) = parse_err(parse_table(b"\xef\xbbt,a\n0,1\n"));
    assert_eq!(l, 1);
    assert!(m.contains("UTF-8"), "{m}");
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn a_line_longer_than_the_cap_is_an_error_however_it_arrives() {
    // A file without line ends (a binary file, say) must not grow the reader's buffer without
    // bound: past MAX_LINE_BYTES its line is an error, named by its number, whether it comes
    // in one piece, in small chunks, as a complete line or as the unfinished last one.
    let long = vec![b'7'; MAX_LINE_BYTES + 1];
    let mut file = b"t,a\n0,1\n".to_vec();
    file.extend_from_slice(&long);
    let mut ended = file.clone();
    ended.extend_from_slice(b"\n");
    for bytes in [&file, &ended] {
        let (l, c, m) = parse_err(parse_table(bytes));
        assert_eq!((l, c), (3, 0), "{m}");
        assert!(m.contains("1 MiB") && m.contains("line end"), "{m}");
        for sizes in [&[4096][..], &[1], &[MAX_LINE_BYTES], &[7, 65536, 3]] {
            assert_eq!(
                read_in_chunks(bytes, sizes),
                parse_table(bytes),
                "{sizes:?}"
            );
        }
    }
    // Once failed, the reader keeps the error and holds no more than the cap.
    let mut reader = TableReader::new();
    reader.push(b"t,a\n0,1\n").unwrap();
    let e = loop {
        if let Err(e) = reader.push(&[b'1'; 65536]) {
            break e;
        }
    };
    assert_eq!(reader.push(b"\n2,3\n"), Err(e));
    // A line of exactly the cap is read (and here rejected for its content only).
    let mut at_cap = b"t,a\n0,1\n".to_vec();
    at_cap.extend_from_slice(&vec![b'1'; MAX_LINE_BYTES]);
    let (l, c, m) = parse_err(parse_table(&at_cap));
    assert_eq!((l, c), (3, 2), "{m}");
    assert!(m.contains("row has 1 field"), "{m}");
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn empty_files_name_the_last_line() {
    let header_and_rows = ["header row", "at least one data row"];
    assert_fails("", 0, 0, &["empty file"]);
    assert_fails("", 0, 0, &header_and_rows);
    assert_fails("\u{feff}", 1, 0, &header_and_rows);
    assert_fails("\n\n", 2, 0, &header_and_rows);
    assert_fails("# only\n# comments", 2, 0, &header_and_rows);
    assert_fails(
        "# c\ntime,a\n\n# no data\n",
        4,
        0,
        &["empty file", "data row", "header on line 2"],
    );
    assert_fails("time,a", 1, 0, &["empty file", "header on line 1"]);
    // Display: `line N, column M: `, the column left out when 0, the line when 0.
    let e = parse_table(b"").unwrap_err();
    assert_eq!(
        e.to_string(),
        "empty file: expected a header row and at least one data row"
    );
    assert_eq!(e.key(), None);
    let e = parse_table(b"t,a\n\n0,x\n").unwrap_err();
    assert_eq!(
        e.to_string(),
        "line 3, column 2: non-numeric cell `x`, expected a number"
    );
    let e = parse_table(b"t,a\n0,1,2\n").unwrap_err();
    assert!(
        e.to_string().starts_with("line 2, column 3: row has 3"),
        "{e}"
    );
    let e = parse_table(b"t\n0\n").unwrap_err();
    assert!(e.to_string().starts_with("line 1: expected"), "{e}");
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn push_reports_a_bad_row_as_soon_as_it_is_complete() {
    let mut r = TableReader::new();
    r.push(b"t,a\n0,1\n1,").unwrap();
    assert_eq!((r.rows_read(), r.bytes_read()), (1, 10));
    r.push(b"x").unwrap(); // the row is not complete yet
    let e = r.push(b"\r\n2,3\n").unwrap_err();
    assert_eq!(
        e,
        Error::Parse {
            line: 3,
            column: 2,
            message: "non-numeric cell `x`, expected a number".into()
        }
    );
    assert_eq!(r.rows_read(), 1);
    // The reader stays failed.
    assert_eq!(r.push(b"4,5\n").unwrap_err(), e);
    assert_eq!(r.finish().unwrap_err(), e);
    // A bad header fails at its newline, before any row.
    let mut r = TableReader::new();
    assert!(r.push(b"t,t\n").is_err());
}

/// Files for the split and chunk checks: good ones and bad ones of every kind.
fn sample_files() -> Vec<Vec<u8>> {
    let mut files: Vec<Vec<u8>> = [
        &b"\xef\xbb\xbf# caf\xc3\xa9 \xe2\x82\xac\r\n\"time (s)\";\"\xce\x94x \xf0\x9f\x9a\x97\"\r\n\r\n0;1.5\r\n1;-2e-3\r\n# end"[..],
        b"t a  b\n 0 1 2\n\n1 2 3",
        b"t\tx\n1\t2\n3\t4\n",
        b"t,a\n0,1\n1,x\n2,3\n",
        b"t,a\n0,1\n1,2,3\n",
        b"t,,a\n",
        b"t,a\n0,\xff\n",
        b"",
        b"\n\r\n\r",
        b"t,a\r",
        b"t,a\n0,1\r",
        b"t,a\n0,1\r\r\n",
    ]
    .iter()
    .map(|f| f.to_vec())
    .collect();
    files.push(STATIONS.to_vec());
    files
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn chunked_reading_equals_one_shot_at_every_split_point() {
    for file in sample_files() {
        let whole = parse_table(&file);
        for at in 0..=file.len() {
            assert_eq!(read_split(&file, at), whole, "split at {at} of {file:?}");
        }
        assert_eq!(read_in_chunks(&file, &[1]), whole, "bytes of {file:?}");
        assert_eq!(read_in_chunks(&file, &[0, 2, 0, 3]), whole, "{file:?}");
    }
    // Every pair of split points of the small UTF-8 file.
    let file = &sample_files()[0];
    let whole = parse_table(file).unwrap();
    for a in 0..=file.len() {
        for b in a..=file.len() {
            let mut r = TableReader::new();
            r.push(&file[..a]).unwrap();
            r.push(&file[a..b]).unwrap();
            r.push(&file[b..]).unwrap();
            assert_eq!(r.finish().unwrap(), whole, "splits {a}, {b}");
        }
    }
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn chunked_reading_equals_one_shot_for_random_chunk_sizes() {
    let mut rng = ChaCha8Rng::seed_from_u64(0x7ab1_e001);
    for file in sample_files() {
        let whole = parse_table(&file);
        for _ in 0..50 {
            let sizes: Vec<usize> = (0..8).map(|_| rng.random_range(0..40)).collect();
            let sizes = if sizes.iter().all(|&s| s == 0) {
                vec![1]
            } else {
                sizes
            };
            assert_eq!(read_in_chunks(&file, &sizes), whole, "{sizes:?}");
        }
    }
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn multibyte_header_split_inside_a_character() {
    // 2-, 3- and 4-byte characters in the header.
    let file = "zeit µs\tΔx €\t🚗 m/s²\n0\t1\t2\n".as_bytes();
    let names = ["zeit µs", "Δx €", "🚗 m/s²"];
    for at in 0..=file.len() {
        let t = read_split(file, at).unwrap();
        assert_eq!(t.headers(), names, "split at {at}");
        assert_eq!(t.delimiter(), Delimiter::Tab);
    }
    let t = read_in_chunks(file, &[1]).unwrap();
    assert_eq!(t.headers(), names);
}

fn series_file(times: &[f64]) -> String {
    let mut s = String::from("t,a,b\n");
    for (i, t) in times.iter().enumerate() {
        s += &format!("{t},{},{}\n", i as f64, -(i as f64));
    }
    s
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn time_series_has_sample_rate_and_channels() {
    let s = TimeSeries::from_table(&parse_table(STATIONS).unwrap()).unwrap();
    assert!(
        (s.sample_rate_hz / 500.0 - 1.0).abs() < 1e-12,
        "{}",
        s.sample_rate_hz
    );
    assert_eq!(s.t0_s, 0.25);
    let names: Vec<_> = s.channels.iter().map(|c| c.name.as_str()).collect();
    assert_eq!(names, ["near", "mid", "far"]);
    for c in &s.channels {
        assert_eq!(c.record.len(), 64);
        assert_eq!(c.record.sample_rate_hz(), s.sample_rate_hz);
    }
    assert_eq!(s.channels[0].record.samples()[1], 0.150226);
    assert_eq!(s.channels[2].record.samples()[63], -0.018832);

    // A step off by less than the tolerance is accepted.
    let mut times: Vec<f64> = (0..20).map(|i| i as f64 * 1e-3).collect();
    times[5] += 0.4 * TIME_STEP_REL_TOL * 1e-3;
    let s = TimeSeries::from_table(&parse_table(series_file(&times).as_bytes()).unwrap()).unwrap();
    assert!((s.sample_rate_hz / 1000.0 - 1.0).abs() < 1e-9);
    assert_eq!(s.channels[1].record.samples()[3], -3.0);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn non_uniform_time_is_caught_at_its_line() {
    // Fixture with row 40 (file line 47: rows 32.. are on lines 39..) moved by 10 % of a step.
    let text = std::str::from_utf8(STATIONS).unwrap();
    let mut lines: Vec<String> = text.lines().map(str::to_owned).collect();
    assert!(lines[46].starts_with("0.330,"), "{}", lines[46]);
    lines[46] = lines[46].replacen("0.330", "0.3302", 1);
    let file = lines.join("\n");
    let table = parse_table(file.as_bytes()).unwrap();
    let (l, c, m) = parse_err(TimeSeries::from_table(&table));
    assert_eq!((l, c), (47, 1));
    assert!(
        m.contains("non-uniform time step 0.0022 s") && m.contains("expected 0.002 s"),
        "{m}"
    );
    assert!(m.contains("tolerance 1 %"), "{m}");

    // A gap (a missing row) is a non-uniform step too.
    let mut times: Vec<f64> = (0..400).map(|i| i as f64 * 0.01).collect();
    times.remove(200);
    let (l, c, m) = parse_err(TimeSeries::from_table(
        &parse_table(series_file(&times).as_bytes()).unwrap(),
    ));
    assert_eq!((l, c), (202, 1), "{m}");
    assert!(m.contains("non-uniform"), "{m}");

    // Time that does not increase.
    let mut times: Vec<f64> = (0..20).map(|i| i as f64).collect();
    times[7] = times[6];
    let (l, c, m) = parse_err(TimeSeries::from_table(
        &parse_table(format!("# x\n{}", series_file(&times)).as_bytes()).unwrap(),
    ));
    assert_eq!((l, c), (10, 1));
    assert!(m.contains("does not increase"), "{m}");
    let times: Vec<f64> = (0..20).map(|i| -(i as f64)).collect();
    let (l, _, m) = parse_err(TimeSeries::from_table(
        &parse_table(series_file(&times).as_bytes()).unwrap(),
    ));
    assert_eq!(l, 3);
    assert!(m.contains("does not increase"), "{m}");
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn short_time_series_are_rejected() {
    let (l, c, m) = parse_err(TimeSeries::from_table(
        &parse_table(b"t,a\n\n0,1\n").unwrap(),
    ));
    assert_eq!((l, c), (3, 1));
    assert!(m.contains("at least two rows"), "{m}");
    let times: Vec<f64> = (0..MIN_SAMPLES - 1).map(|i| i as f64).collect();
    let (l, c, m) = parse_err(TimeSeries::from_table(
        &parse_table(series_file(&times).as_bytes()).unwrap(),
    ));
    assert_eq!((l, c), (MIN_SAMPLES, 2));
    assert!(
        m.contains("column `a`") && m.contains("15 samples") && m.contains("at least 16"),
        "{m}"
    );
    let times: Vec<f64> = (0..MIN_SAMPLES).map(|i| i as f64).collect();
    assert!(TimeSeries::from_table(&parse_table(series_file(&times).as_bytes()).unwrap()).is_ok());
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn spectrum_table_checks_frequencies_and_psd() {
    let t = parse_table(SITE_PSD).unwrap();
    assert_eq!(t.delimiter(), Delimiter::Whitespace);
    let s = SpectrumTable::from_table(&t).unwrap();
    assert_eq!(s.frequency_hz.len(), 20);
    assert_eq!(s.frequency_hz[0], 1.0);
    assert_eq!(s.frequency_hz[19], 20.0);
    assert_eq!(s.columns.len(), 2);
    assert_eq!(s.columns[0].0, "G_near");
    assert_eq!(s.columns[1].0, "G_far");
    assert_eq!(s.columns[0].1[0], 5e-7);
    assert!(s.columns.iter().all(|(_, v)| v.len() == 20));
    // Zero frequency and zero PSD are allowed.
    assert!(SpectrumTable::from_table(&parse_table(b"f,G\n0,0\n1,-0\n").unwrap()).is_ok());

    let cases: [(&str, usize, usize, &str); 5] = [
        ("f,G\n-1,1\n", 2, 1, "negative frequency -1 Hz"),
        ("f,G\n1,1\n# c\n1,2\n", 4, 1, "does not increase"),
        ("f,G\n2,1\n1,2\n", 3, 1, "strictly increasing"),
        (
            "f,G,H\n1,1,0\n2,1,-1e-9\n",
            3,
            3,
            "negative PSD -1e-9 in column `H`",
        ),
        ("f;G\n1;-2\n0;2\n", 2, 2, "negative PSD"),
    ];
    for (file, line, column, keyword) in cases {
        let (l, c, m) = parse_err(SpectrumTable::from_table(
            &parse_table(file.as_bytes()).unwrap(),
        ));
        assert_eq!((l, c), (line, column), "{m} for {file:?}");
        assert!(m.contains(keyword), "{m:?} lacks {keyword:?}");
    }
}

/// Every outcome of a byte string: never a panic, chunked equal to one-shot, and any table
/// well formed; the record and spectrum readers never panic on it either.
fn check_bytes(bytes: &[u8], sizes: &[usize]) {
    let whole = parse_table(bytes);
    assert_eq!(
        read_in_chunks(bytes, sizes),
        whole,
        "{bytes:?} in chunks {sizes:?}"
    );
    match whole {
        Ok(t) => {
            assert!(t.n_columns() >= 2 && t.n_rows() >= 1);
            for i in 0..t.n_columns() {
                assert_eq!(t.column(i).len(), t.n_rows());
                assert!(t.column(i).iter().all(|v| v.is_finite()));
            }
            assert!(t.line_of_row(t.n_rows() - 1).is_some());
            let _ = TimeSeries::from_table(&t).map_err(|e| e.to_string());
            let _ = SpectrumTable::from_table(&t).map_err(|e| e.to_string());
        }
        Err(e) => {
            assert!(matches!(e, Error::Parse { .. }), "{e:?}");
            assert!(!e.to_string().is_empty());
        }
    }
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn random_bytes_and_mutated_files_never_panic() {
    let mut rng = ChaCha8Rng::seed_from_u64(0x7ab1_ef02);
    // Bytes drawn from the characters that matter, and from all 256.
    const ALPHABET: &[u8] = b"0123456789.,;\t \r\n#\"e-+nafiINF\xef\xbb\xbf\xc3\xa9\xff";
    for n in 0..3000 {
        let len = rng.random_range(0..80);
        let bytes: Vec<u8> = if n % 2 == 0 {
            (0..len)
                .map(|_| ALPHABET[rng.random_range(0..ALPHABET.len())])
                .collect()
        } else {
            (0..len).map(|_| rng.random::<u8>()).collect()
        };
        let sizes = [rng.random_range(1..9), rng.random_range(0..5)];
        check_bytes(&bytes, &sizes);
    }
    // Mutations of valid files: byte flips, insertions, deletions and truncations.
    let seeds = [STATIONS, SITE_PSD, &sample_files()[0][..]];
    for n in 0..1500 {
        let mut bytes = seeds[n % seeds.len()].to_vec();
        for _ in 0..rng.random_range(1..4) {
            let len = bytes.len();
            match rng.random_range(0..4) {
                0 if len > 0 => {
                    let i = rng.random_range(0..len);
                    bytes[i] ^= 1 << rng.random_range(0..8);
                }
                1 => {
                    let i = rng.random_range(0..=len);
                    let b = if rng.random_bool(0.5) {
                        ALPHABET[rng.random_range(0..ALPHABET.len())]
                    } else {
                        rng.random()
                    };
                    bytes.insert(i, b);
                }
                2 if len > 0 => {
                    bytes.remove(rng.random_range(0..len));
                }
                _ => bytes.truncate(rng.random_range(0..=len)),
            }
        }
        let sizes = [rng.random_range(1..200), rng.random_range(1..7)];
        check_bytes(&bytes, &sizes);
    }
}

#[cfg(not(target_arch = "wasm32"))]
mod properties {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        #![proptest_config(ProptestConfig { cases: 512, ..ProptestConfig::default() })]

        #[test]
        fn arbitrary_bytes_parse_the_same_in_chunks(
            bytes in prop::collection::vec(any::<u8>(), 0..300),
            sizes in prop::collection::vec(0usize..50, 1..6),
        ) {
            let whole = parse_table(&bytes);
            let sizes = if sizes.iter().all(|&s| s == 0) { vec![1] } else { sizes };
            prop_assert_eq!(read_in_chunks(&bytes, &sizes), whole);
        }

        #[test]
        fn table_like_text_parses_the_same_in_chunks(
            text in "[0-9a-c.,;\t \"#e+-]{0,12}(\r?\n[0-9a-c.,;\t \"#e+-]{0,12}){0,12}",
            at in any::<prop::sample::Index>(),
        ) {
            let bytes = text.as_bytes();
            let whole = parse_table(bytes);
            prop_assert_eq!(read_split(bytes, at.index(bytes.len() + 1)), whole.clone());
            prop_assert_eq!(read_in_chunks(bytes, &[1]), whole);
        }
    }
}
