//! CSV logs: numeric rows or named columns, written atomically. Every CSV file wmr-nav writes
//! (run logs, planned paths, tables) goes through [`write_csv`] or [`Table`], so all of them share
//! one number format.
//!
//! # Number format
//! Every value is written so that parsing it back with `str::parse::<f64>` gives the same `f64`
//! bit for bit ([`format_f64`]): Rust's shortest round-trip representation, in plain decimal
//! notation for magnitudes in `[1e-5, 1e15)` (and zero), in scientific notation (`1.5e-7`)
//! otherwise. Non-finite values are written `NaN`, `inf` and `-inf` (which Rust, Python's
//! `float()` and pandas read back).

use std::path::Path;

use crate::atomic::write_file;
use crate::error::{ReportError, Result};

/// Formats `v` so that it parses back to exactly the same `f64` (see the module docs).
///
/// # Examples
/// ```
/// use wmr_nav_report::format_f64;
/// assert_eq!(format_f64(0.1), "0.1");
/// assert_eq!(format_f64(-2.0), "-2");
/// assert_eq!(format_f64(1.5e-7), "1.5e-7");
/// assert_eq!(format_f64(f64::NAN), "NaN");
/// ```
pub fn format_f64(v: f64) -> String {
    if v.is_nan() {
        return "NaN".to_string();
    }
    if v.is_infinite() {
        return if v > 0.0 { "inf".to_string() } else { "-inf".to_string() };
    }
    let a = v.abs();
    if a == 0.0 || (1e-5..1e15).contains(&a) {
        format!("{v}")
    } else {
        format!("{v:e}")
    }
}

/// Encodes a header and rows as CSV text in memory.
fn encode<I>(header: &[&str], rows: I) -> Result<Vec<u8>>
where
    I: IntoIterator,
    I::Item: AsRef<[f64]>,
{
    if header.is_empty() {
        return Err(ReportError::InvalidInput("CSV header has no columns".into()));
    }
    let mut w = ::csv::Writer::from_writer(Vec::new());
    w.write_record(header).map_err(|e| ReportError::Csv(e.to_string()))?;
    for (i, row) in rows.into_iter().enumerate() {
        let row = row.as_ref();
        if row.len() != header.len() {
            return Err(ReportError::InvalidInput(format!(
                "CSV row {} has {} values, the header has {} columns",
                i + 1,
                row.len(),
                header.len()
            )));
        }
        w.write_record(row.iter().map(|v| format_f64(*v)))
            .map_err(|e| ReportError::Csv(e.to_string()))?;
    }
    w.into_inner().map_err(|e| ReportError::Csv(e.to_string()))
}

/// Writes a CSV file with the given header and numeric rows (`Vec<f64>`, `[f64; N]`, slices),
/// atomically (nothing is written if a row is malformed). Numbers round-trip exactly, see the
/// module docs.
///
/// # Errors
/// [`ReportError::InvalidInput`] if the header is empty or a row's length differs from the
/// header's; [`ReportError::Write`] if the file cannot be written.
///
/// # Examples
/// ```
/// let dir = tempfile::tempdir().unwrap();
/// let p = dir.path().join("log.csv");
/// let rows = (0..3).map(|i| vec![i as f64 * 0.1, (i * i) as f64]);
/// wmr_nav_report::write_csv(&p, &["t", "x"], rows).unwrap();
/// assert_eq!(std::fs::read_to_string(&p).unwrap(), "t,x\n0,0\n0.1,1\n0.2,4\n");
/// ```
pub fn write_csv<I>(path: impl AsRef<Path>, header: &[&str], rows: I) -> Result<()>
where
    I: IntoIterator,
    I::Item: AsRef<[f64]>,
{
    let bytes = encode(header, rows)?;
    write_file(path, &bytes)
}

/// A table of named numeric columns of equal length, e.g. one column per logged signal.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Table {
    /// `(name, values)` in output order.
    pub columns: Vec<(String, Vec<f64>)>,
}

impl Table {
    /// An empty table.
    pub fn new() -> Self {
        Self::default()
    }

    /// Appends a column (builder style).
    pub fn with_column(mut self, name: impl Into<String>, values: Vec<f64>) -> Self {
        self.push_column(name, values);
        self
    }

    /// Appends a column.
    pub fn push_column(&mut self, name: impl Into<String>, values: Vec<f64>) -> &mut Self {
        self.columns.push((name.into(), values));
        self
    }

    /// The number of rows (the length of the first column; 0 for no column).
    pub fn rows(&self) -> usize {
        self.columns.first().map_or(0, |c| c.1.len())
    }

    /// The values of the column called `name`, if any.
    pub fn column(&self, name: &str) -> Option<&[f64]> {
        self.columns.iter().find(|c| c.0 == name).map(|c| c.1.as_slice())
    }

    /// Checks that there is at least one column, names are unique and non-empty, and all
    /// columns have the same length.
    ///
    /// # Errors
    /// [`ReportError::InvalidInput`] naming the offending column.
    pub fn validate(&self) -> Result<()> {
        let n = self.rows();
        if self.columns.is_empty() {
            return Err(ReportError::InvalidInput("table has no columns".into()));
        }
        for (i, (name, values)) in self.columns.iter().enumerate() {
            if name.is_empty() {
                return Err(ReportError::InvalidInput(format!("column {} has no name", i + 1)));
            }
            if self.columns[..i].iter().any(|c| &c.0 == name) {
                return Err(ReportError::InvalidInput(format!("column name {name:?} repeats")));
            }
            if values.len() != n {
                return Err(ReportError::InvalidInput(format!(
                    "column {name:?} has {} values, column {:?} has {n}",
                    values.len(),
                    self.columns[0].0
                )));
            }
        }
        Ok(())
    }

    /// The table as CSV text (header row, then one row per index).
    ///
    /// # Errors
    /// As [`Table::validate`].
    pub fn to_csv_bytes(&self) -> Result<Vec<u8>> {
        self.validate()?;
        let header: Vec<&str> = self.columns.iter().map(|c| c.0.as_str()).collect();
        let rows =
            (0..self.rows()).map(|r| self.columns.iter().map(|c| c.1[r]).collect::<Vec<f64>>());
        encode(&header, rows)
    }

    /// Writes the table as CSV, atomically.
    ///
    /// # Errors
    /// As [`Table::validate`]; [`ReportError::Write`] if the file cannot be written.
    pub fn write(&self, path: impl AsRef<Path>) -> Result<()> {
        let bytes = self.to_csv_bytes()?;
        write_file(path, &bytes)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn format_round_trips_awkward_values() {
        let mut x: u64 = 0x9E37_79B9_7F4A_7C15;
        let mut values = vec![
            0.0,
            -0.0,
            0.1,
            1.0 / 3.0,
            1e-5,
            9.999_999e-6,
            1e15,
            123_456_789.123_456_78,
            f64::MIN_POSITIVE,
            f64::MAX,
            -f64::EPSILON,
            5e-324,
        ];
        for _ in 0..2000 {
            // xorshift64*: random bit patterns cover every exponent.
            x ^= x >> 12;
            x ^= x << 25;
            x ^= x >> 27;
            let v = f64::from_bits(x.wrapping_mul(0x2545_F491_4F6C_DD1D));
            if v.is_finite() {
                values.push(v);
            }
        }
        for v in values {
            let s = format_f64(v);
            let back: f64 = s.parse().unwrap();
            assert_eq!(back.to_bits(), v.to_bits(), "{v:e} -> {s}");
        }
    }

    #[test]
    fn non_finite_values_are_readable() {
        assert!(format_f64(f64::NAN).parse::<f64>().unwrap().is_nan());
        assert_eq!(format_f64(f64::INFINITY).parse::<f64>().unwrap(), f64::INFINITY);
        assert_eq!(format_f64(f64::NEG_INFINITY).parse::<f64>().unwrap(), f64::NEG_INFINITY);
    }

    #[test]
    fn plain_notation_in_the_usual_range() {
        assert_eq!(format_f64(0.040_578), "0.040578");
        assert_eq!(format_f64(240.0), "240");
        assert_eq!(format_f64(2e-6), "2e-6");
        assert_eq!(format_f64(3e20), "3e20");
    }

    #[test]
    fn row_of_wrong_length_is_rejected() {
        let e = encode(&["a", "b"], vec![vec![1.0, 2.0], vec![1.0]]).unwrap_err();
        assert!(e.to_string().contains("row 2 has 1 values"), "{e}");
        assert!(encode(&[], Vec::<Vec<f64>>::new()).is_err());
    }

    #[test]
    fn table_checks_lengths_and_names() {
        let t = Table::new().with_column("t", vec![0.0, 1.0]).with_column("x", vec![1.0]);
        assert!(t.validate().unwrap_err().to_string().contains("\"x\" has 1 values"));
        let t = Table::new().with_column("t", vec![0.0]).with_column("t", vec![1.0]);
        assert!(t.validate().is_err());
        assert!(Table::new().validate().is_err());
    }

    #[test]
    fn table_writes_columns_in_order() {
        let t = Table::new().with_column("t", vec![0.0, 0.1]).with_column("e_x", vec![1e-7, -2.5]);
        let text = String::from_utf8(t.to_csv_bytes().unwrap()).unwrap();
        assert_eq!(text, "t,e_x\n0,1e-7\n0.1,-2.5\n");
        assert_eq!(t.column("e_x"), Some(&[1e-7, -2.5][..]));
        assert_eq!(t.rows(), 2);
    }

    #[test]
    fn rows_may_be_arrays_and_non_finite_values_are_spelled_out() {
        let rows = [[0.5, f64::NAN], [f64::INFINITY, -1e-9]];
        let text = String::from_utf8(encode(&["t", "b22"], rows).unwrap()).unwrap();
        assert_eq!(text, "t,b22\n0.5,NaN\ninf,-1e-9\n");
    }

    #[test]
    fn header_with_comma_is_quoted() {
        let text = String::from_utf8(encode(&["a,b"], vec![vec![1.0]]).unwrap()).unwrap();
        assert_eq!(text, "\"a,b\"\n1\n");
    }
}
