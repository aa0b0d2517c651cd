//! The numeric CSV tables that `driveby` reads (recorded passes, speed
//! logs, profiles): a header row naming the columns, then rows of numbers.
//! Every fault is one error naming the file, the line and the column.

use std::path::Path;

use crate::Error;

/// The column names of a header row: trimmed, unquoted and in lower case.
pub fn columns_of(header: &str) -> Vec<String> {
    header
        .split(',')
        .map(|c| c.trim().trim_matches('"').to_ascii_lowercase())
        .collect()
}

/// A CSV file's header and rows, with the file's line numbers. The text
/// is kept as it is and each row is where it lies in it (a field is split
/// out when read): a string per field cost 270 bytes a row, 0.8 GB on an
/// hour at 1 kHz.
#[derive(Debug, Clone)]
pub struct Table {
    name: String,
    header_line: usize,
    /// The column names, trimmed, unquoted and in lower case.
    pub columns: Vec<String>,
    text: String,
    // (file line, byte range of the trimmed row in `text`).
    rows: Vec<(usize, std::ops::Range<usize>)>,
}

impl Table {
    /// Reads `path`.
    pub fn read(path: &Path) -> Result<Self, Error> {
        let name = path.display().to_string();
        let text =
            std::fs::read_to_string(path).map_err(|e| Error::Input(format!("{name}: {e}")))?;
        Self::new(text, &name)
    }

    /// The table in `text`, of a file called `name` in the messages; blank
    /// lines are skipped.
    pub fn parse(text: &str, name: &str) -> Result<Self, Error> {
        Self::new(text.to_string(), name)
    }

    /// [`Table::parse`], keeping `text`.
    pub fn new(text: String, name: &str) -> Result<Self, Error> {
        let base = text.as_ptr() as usize;
        let mut lines = text
            .lines()
            .enumerate()
            .map(|(i, l)| (i + 1, l.trim()))
            .filter(|(_, l)| !l.is_empty());
        let (header_line, header) = lines.next().ok_or_else(|| {
            Error::Input(format!("{name}: the file is empty (expected a header row)"))
        })?;
        let columns = columns_of(header);
        // Each row's place in the text, from the slice's address.
        let rows = lines
            .map(|(line, l)| {
                let start = l.as_ptr() as usize - base;
                (line, start..start + l.len())
            })
            .collect();
        Ok(Self {
            name: name.to_string(),
            header_line,
            columns,
            rows,
            text,
        })
    }

    /// The table of a file's header and some of its data rows: `text`
    /// holds the rows, each given by its line in the file and its byte
    /// range in `text` (a section of a long file, read as it is needed,
    /// whose faults name the file's lines).
    pub fn from_parts(
        name: &str,
        header: (usize, &str),
        text: String,
        rows: Vec<(usize, std::ops::Range<usize>)>,
    ) -> Self {
        let columns = columns_of(header.1);
        Self {
            name: name.to_string(),
            header_line: header.0,
            columns,
            rows,
            text,
        }
    }

    /// The fields of row `range`, trimmed.
    fn fields(&self, range: &std::ops::Range<usize>) -> impl Iterator<Item = &str> {
        self.text[range.clone()].split(',').map(str::trim)
    }

    /// An error at file line `line`.
    pub fn error(&self, line: usize, message: String) -> Error {
        Error::Input(format!("{}: line {line}: {message}", self.name))
    }

    /// An error about the header.
    pub fn header_error(&self, message: String) -> Error {
        self.error(self.header_line, message)
    }

    /// An error about the file as a whole.
    pub fn file_error(&self, message: String) -> Error {
        Error::Input(format!("{}: {message}", self.name))
    }

    /// The index of column `c`, if there is one.
    pub fn find(&self, c: &str) -> Option<usize> {
        self.columns.iter().position(|h| h == c)
    }

    /// The index of column `c`, or an error naming the columns there are.
    pub fn need(&self, c: &str) -> Result<usize, Error> {
        self.find(c).ok_or_else(|| {
            self.header_error(format!(
                "no column `{c}` in the header (columns: {})",
                self.columns.join(", ")
            ))
        })
    }

    /// The data rows' file line numbers.
    pub fn lines(&self) -> Vec<usize> {
        self.rows.iter().map(|(l, _)| *l).collect()
    }

    /// The given columns (index, name) of every row as finite numbers.
    pub fn numbers(&self, columns: &[(usize, &str)]) -> Result<Vec<Vec<f64>>, Error> {
        let mut out = vec![Vec::with_capacity(self.rows.len()); columns.len()];
        let mut fields = Vec::new();
        for (line, range) in &self.rows {
            fields.clear();
            fields.extend(self.fields(range));
            for (&(col, name), values) in columns.iter().zip(out.iter_mut()) {
                let field = fields.get(col).ok_or_else(|| {
                    self.error(
                        *line,
                        format!("column `{name}` is missing ({} fields)", fields.len()),
                    )
                })?;
                let v: f64 = field.parse().map_err(|_| {
                    self.error(*line, format!("column `{name}`: {field:?} is not a number"))
                })?;
                if !v.is_finite() {
                    return Err(self.error(*line, format!("column `{name}`: {v} is not finite")));
                }
                values.push(v);
            }
        }
        Ok(out)
    }

    /// Column `col` (`name` in messages) of every row: a finite number, or
    /// NaN where the field is blank (a value not known there).
    pub fn blank_or_numbers(&self, col: usize, name: &str) -> Result<Vec<f64>, Error> {
        self.rows
            .iter()
            .map(|(line, range)| match self.fields(range).nth(col) {
                None | Some("") => Ok(f64::NAN),
                Some(field) => match field.parse::<f64>() {
                    Ok(v) if v.is_finite() => Ok(v),
                    _ => Err(self.error(
                        *line,
                        format!("column `{name}`: {field:?} is not a finite number"),
                    )),
                },
            })
            .collect()
    }
}
