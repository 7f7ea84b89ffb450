//! The `.tir` property-file reader and writer (docs/tir-format.md).
//!
//! The reader is tolerant where real files differ (CRLF, LF or CR line ends, tabs, `3.`/`.5`/`5.6519e+005`,
//! lower-case keys, vendor sections, table sections) and strict where a value would otherwise be guessed:
//! every malformed line is a [`TirError`] naming file, line and key. Where it deliberately differs from
//! MFeval's reader the code cites docs/tir-format.md#mfeval-reader.
//!
//! * `[UNITS]` values are unit strings; the values of the table parameters are converted to SI by their
//!   [`UnitKind`](crate::units::UnitKind). Elsewhere a key of the parameter table is a number (a quoted
//!   value is an error), a quoted value of any other key is kept as text ([`Tyre::text`]), and an unquoted
//!   value of any other key is kept raw in [`Tyre::unknown`].
//! * A key given twice: the last one wins, with a warning naming both lines. An empty value leaves the
//!   default, with a warning. Assignments before the first section header are an error.
//! * [`Tyre::defaulted`] lists the used parameters the file lacks that its format defines
//!   ([`FileFormat::expects`](crate::tyre::FileFormat::expects)).
//!
//! [`write_tir`] writes CRLF text in the file's own units that reads back to identical parameters, defaulted
//! list, texts, unknown keys and tables (see the `write` module for the layout), or a [`WriteError`] where the
//! reader would refuse the text.

mod line;
mod read;
mod write;

use crate::text::excerpt;

use crate::tyre::Tyre;
use std::path::Path;

/// A property file that cannot be read: names the file, the line (1-based) and the key where known.
#[derive(Debug, Clone, PartialEq)]
pub struct TirError {
    /// The file (or the `source` given to [`parse_tir`]).
    pub file: String,
    /// 1-based line number, if the error belongs to one line.
    pub line: Option<usize>,
    /// The key of that line, if there is one.
    pub key: Option<String>,
    /// What is wrong.
    pub message: String,
}

impl std::fmt::Display for TirError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}", self.file)?;
        if let Some(line) = self.line {
            write!(f, ":{line}")?;
        }
        if let Some(key) = &self.key {
            write!(f, ": {}", excerpt(key))?;
        }
        write!(f, ": {}", self.message)
    }
}

impl std::error::Error for TirError {}

/// Read the property file at `path`: a file that cannot be read is an error without a line, else as
/// [`parse_tir_bytes`].
pub fn read_tir(path: &Path) -> Result<Tyre, TirError> {
    let file = path.display().to_string();
    let bytes = std::fs::read(path).map_err(|e| TirError {
        file: file.clone(),
        line: None,
        key: None,
        message: e.to_string(),
    })?;
    parse_tir_bytes(&bytes, &file)
}

/// Parse the bytes of a property file; `source` names the file in errors and warnings.
///
/// UTF-8 text is read as it is. Bytes that are not UTF-8 are read as Windows code page 1252 (the degree and
/// micro signs of files written on Windows), with a warning naming the line of the first such byte
/// (docs/tir-format.md#encoding). Binary data is refused by the control characters it holds.
pub fn parse_tir_bytes(bytes: &[u8], source: &str) -> Result<Tyre, TirError> {
    match std::str::from_utf8(bytes) {
        Ok(text) => parse_tir(text, source),
        Err(e) => {
            let (valid, rest) = bytes.split_at(e.valid_up_to());
            let line = line::line_number_after(std::str::from_utf8(valid).unwrap_or_default());
            let byte = rest.first().copied().unwrap_or_default();
            let text: String = bytes.iter().map(|&b| cp1252(b)).collect();
            let mut tyre = parse_tir(&text, source)?;
            tyre.warnings.insert(
                0,
                format!("{source}:{line}: not UTF-8 (byte 0x{byte:02x}); read as cp1252"),
            );
            Ok(tyre)
        }
    }
}

/// The character of byte `b` in Windows code page 1252: Latin-1 but for 0x80-0x9F, where cp1252 has
/// typographic signs; its five undefined bytes stay the Latin-1 control characters, which the reader
/// refuses as binary.
fn cp1252(b: u8) -> char {
    const HIGH: [char; 32] = [
        '\u{20AC}', '\u{81}', '\u{201A}', '\u{192}', '\u{201E}', '\u{2026}', '\u{2020}',
        '\u{2021}', '\u{2C6}', '\u{2030}', '\u{160}', '\u{2039}', '\u{152}', '\u{8D}', '\u{17D}',
        '\u{8F}', '\u{90}', '\u{2018}', '\u{2019}', '\u{201C}', '\u{201D}', '\u{2022}', '\u{2013}',
        '\u{2014}', '\u{2DC}', '\u{2122}', '\u{161}', '\u{203A}', '\u{153}', '\u{9D}', '\u{17E}',
        '\u{178}',
    ];
    match b {
        0x80..=0x9F => HIGH[usize::from(b - 0x80)],
        _ => char::from(b),
    }
}

/// Parse property-file text; `source` names it in errors.
pub fn parse_tir(text: &str, source: &str) -> Result<Tyre, TirError> {
    read::parse(text, source)
}

/// The property-file text of `tyre`: CRLF lines, in the units it was read in, that [`parse_tir`] reads back
/// to the same parameters, defaulted list, texts, unknown keys and tables.
///
/// Never text the reader refuses (docs/tir-format.md#writer-errors): a parameter that is not a finite number,
/// or not one in the file's units, is a [`WriteError`] naming it, and so is anything else the reader would
/// refuse in the written text (which is read back before it is returned).
pub fn write_tir(tyre: &Tyre) -> Result<String, WriteError> {
    write::write(tyre)
}

/// A tyre that cannot be written as a property file the reader accepts: names the key where there is one.
#[derive(Debug, Clone, PartialEq)]
pub struct WriteError {
    /// The parameter or other key, if the problem belongs to one.
    pub key: Option<String>,
    /// What is wrong.
    pub message: String,
}

impl std::fmt::Display for WriteError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match &self.key {
            Some(key) => write!(f, "{key}: {}", self.message),
            None => write!(f, "{}", self.message),
        }
    }
}

impl std::error::Error for WriteError {}
