//! The reader: property-file text to a [`Tyre`] (docs/tir-format.md).

use super::line::{classify, split_lines, Line, Value};
use super::TirError;
use crate::params::{self, Params, PARAMS};
use crate::text::excerpt;
use crate::tyre::{Entry, FileFormat, Table, Tyre};
use crate::units::UnitSystem;
use std::collections::HashMap;
use std::rc::Rc;

/// Sections that hold columns of numbers rather than `KEY = value` lines.
const TABLE_SECTIONS: &[&str] = &["SHAPE", "DEFLECTION_LOAD_CURVE", "BOTTOMING_CURVE"];

/// The FITTYP values and the formats they name (docs/tir-format.md#format).
const FITTYPS: &[(f64, FileFormat)] = &[
    (61.0, FileFormat::Mf61),
    (62.0, FileFormat::Mf62),
    (6.0, FileFormat::Mf52),
    (5.0, FileFormat::Mf50),
];

/// A table parameter as the file gave it, before unit conversion.
#[derive(Clone, Copy)]
struct Given {
    value: f64,
    line: usize,
}

/// Where the reader keeps a text value or an unknown key: the list and the position in it.
#[derive(Clone, Copy)]
struct Slot {
    kind: Kind,
    index: usize,
}

/// The reader's state while it walks the lines. Every step is a push or a hash lookup, so reading is linear
/// in the length of the file.
struct Reader<'s> {
    source: &'s str,
    line: usize,
    section: Option<Rc<str>>,
    /// Whether lines without '=' in the current section are table rows.
    in_table: bool,
    /// Whether the current section's table, or its current sub-block, has been started (is the last entry of
    /// `tables`).
    table_started: bool,
    /// Whether the file has a FITTYP line (valid or not): then it means to be a Magic Formula file.
    has_fittyp: bool,
    /// The last value the file gave each table parameter, by its position in [`PARAMS`].
    given: Vec<Option<Given>>,
    /// Text values and unknown keys in file order; `None` where a later line replaced the entry.
    texts: Vec<Option<Entry>>,
    unknown: Vec<Option<Entry>>,
    tables: Vec<Table>,
    units: UnitSystem,
    warnings: Vec<String>,
    /// The line and slot of every text value and unknown key, by "SECTION/KEY".
    seen: HashMap<String, (usize, Slot)>,
}

/// Parse property-file text; `source` names it in errors and warnings.
///
/// A file of another tyre model (docs/tir-format.md#other-models) is refused as such even where it has lines
/// this reader cannot read: after the first error the rest is still read, for its PROPERTY_FILE_FORMAT.
pub(crate) fn parse(text: &str, source: &str) -> Result<Tyre, TirError> {
    let mut reader = Reader::new(source);
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut first_error = None;
    for (index, line) in split_lines(text).enumerate() {
        reader.line = index + 1;
        if let Err(e) = reader.read_line(line) {
            first_error.get_or_insert(e);
        }
    }
    if let Some(e) = reader.other_model() {
        return Err(e);
    }
    match first_error {
        Some(e) => Err(e),
        None => reader.finish(),
    }
}

impl<'s> Reader<'s> {
    fn new(source: &'s str) -> Self {
        Reader {
            source,
            line: 0,
            section: None,
            in_table: false,
            table_started: false,
            has_fittyp: false,
            given: vec![None; PARAMS.len()],
            texts: Vec::new(),
            unknown: Vec::new(),
            tables: Vec::new(),
            units: UnitSystem::SI,
            warnings: Vec::new(),
            seen: HashMap::new(),
        }
    }

    /// An error at the current line.
    fn error(&self, key: Option<&str>, message: impl Into<String>) -> TirError {
        self.error_at(Some(self.line), key, message)
    }

    fn error_at(
        &self,
        line: Option<usize>,
        key: Option<&str>,
        message: impl Into<String>,
    ) -> TirError {
        TirError {
            file: self.source.to_string(),
            line,
            key: key.map(str::to_string),
            message: message.into(),
        }
    }

    fn warn(&mut self, key: &str, message: impl Into<String>) {
        let warning = self.error(Some(key), message).to_string();
        self.warnings.push(warning);
    }

    fn read_line(&mut self, text: &str) -> Result<(), TirError> {
        match classify(text).map_err(|message| self.error(None, message))? {
            Line::Blank | Line::Comment => Ok(()),
            Line::Section(name) => {
                self.in_table = TABLE_SECTIONS.contains(&name.as_ref());
                self.table_started = false;
                self.section = Some(name.into());
                Ok(())
            }
            Line::SubBlock(name) => self.sub_block(name.into_owned()),
            Line::Row(row) => self.row(row),
            Line::Assignment { key, value } => self.assignment(&key, value),
        }
    }

    /// `(NAME)`: a sub-block of the current section, whose rows are a table of their own (kept even if empty).
    fn sub_block(&mut self, name: String) -> Result<(), TirError> {
        let Some(section) = &self.section else {
            return Err(self.error(
                None,
                format!(
                    "sub-block ({}) before the first [SECTION] header",
                    excerpt(&name)
                ),
            ));
        };
        self.tables.push(Table {
            section: section.to_string(),
            block: Some(name),
            lines: Vec::new(),
        });
        self.in_table = true;
        self.table_started = true;
        Ok(())
    }

    /// A row: a table row if the section is a table, the row opens one with a `{` header, or a sub-block is
    /// open.
    fn row(&mut self, row: &str) -> Result<(), TirError> {
        self.in_table |= row.starts_with('{');
        let section = match &self.section {
            Some(section) if self.in_table => section.to_string(),
            _ => {
                return Err(self.error(
                    None,
                    format!("expected KEY = value, found '{}'", excerpt(row)),
                ))
            }
        };
        if !self.table_started {
            self.tables.push(Table {
                section,
                block: None,
                lines: Vec::new(),
            });
            self.table_started = true;
        }
        if let Some(table) = self.tables.last_mut() {
            table.lines.push(row.to_string());
        }
        Ok(())
    }

    /// `KEY = value`: a unit, a table parameter, a text value or an unknown key, decided by section and key.
    fn assignment(&mut self, key: &str, value: Value) -> Result<(), TirError> {
        // Keys before the first section header are refused: TNO and Adams readers look keys up by section
        // (MFeval ignores sections; docs/tir-format.md#mfeval-reader).
        let Some(section) = self.section.clone() else {
            return Err(self.error(Some(key), "assignment before the first [SECTION] header"));
        };
        let in_units = &*section == "UNITS";
        if in_units && UnitSystem::is_unit_key(key) {
            return self.unit(&section, key, value);
        }
        if !in_units {
            if let Some(index) = params::index(key) {
                self.has_fittyp |= key == "FITTYP";
                return self.parameter(index, value);
            }
            if UnitSystem::is_unit_key(key) {
                self.warn(
                    key,
                    format!(
                        "a unit key outside [UNITS] does not declare a unit; kept as a value of [{}]",
                        excerpt(&section)
                    ),
                );
            }
        }
        match value {
            Value::Quoted(text) => self.entry(Kind::Text, &section, key, text),
            Value::Bare(raw) => self.entry(Kind::Unknown, &section, key, raw),
            Value::Empty => self.entry(Kind::Unknown, &section, key, ""),
        }
        Ok(())
    }

    /// A unit key of `[UNITS]`: kept as text, and its unit declared. An unquoted unit is accepted with a warning;
    /// an empty one leaves the SI unit.
    fn unit(&mut self, section: &str, key: &str, value: Value) -> Result<(), TirError> {
        let unit = match value {
            Value::Quoted(unit) => unit,
            Value::Bare(unit) => {
                self.warn(key, format!("unit '{}' is not quoted", excerpt(unit)));
                unit
            }
            Value::Empty => {
                self.warn(key, "empty unit, SI assumed");
                return Ok(());
            }
        };
        self.units
            .declare(key, unit)
            .map_err(|e| self.error(Some(key), e.to_string()))?;
        self.entry(Kind::Text, section, key, unit);
        Ok(())
    }

    /// The table parameter at `index` of [`PARAMS`]: a number; a quoted value is an error, an empty value
    /// leaves the default (warned). Given again, the last value wins, with a warning (as in MFeval).
    fn parameter(&mut self, index: usize, value: Value) -> Result<(), TirError> {
        let key = PARAMS[index].name;
        let number = match value {
            Value::Bare(text) => parse_number(text).ok_or_else(|| {
                self.error(
                    Some(key),
                    format!("'{}' is not a finite number", excerpt(text)),
                )
            })?,
            Value::Quoted(text) => {
                return Err(self.error(
                    Some(key),
                    format!("quoted value '{}' for a numeric parameter", excerpt(text)),
                ))
            }
            Value::Empty => {
                // MFeval stores NaN for an empty value (docs/tir-format.md#mfeval-reader).
                self.warn(key, "empty value ignored, the default is used");
                return Ok(());
            }
        };
        let given = Given {
            value: number,
            line: self.line,
        };
        if let Some(earlier) = self.given[index].replace(given) {
            self.warn_repeated(key, earlier.line);
        }
        Ok(())
    }

    /// A text value or an unknown key, kept for writing back; a repeat in the same section replaces it, with a
    /// warning.
    fn entry(&mut self, kind: Kind, section: &str, key: &str, value: &str) {
        let entry = Entry {
            section: section.to_string(),
            key: key.to_string(),
            value: value.to_string(),
        };
        let list = self.list(kind);
        list.push(Some(entry));
        let slot = Slot {
            kind,
            index: list.len() - 1,
        };
        if let Some((line, earlier)) = self
            .seen
            .insert(format!("{section}/{key}"), (self.line, slot))
        {
            self.list(earlier.kind)[earlier.index] = None;
            self.warn_repeated(key, line);
        }
    }

    fn list(&mut self, kind: Kind) -> &mut Vec<Option<Entry>> {
        match kind {
            Kind::Text => &mut self.texts,
            Kind::Unknown => &mut self.unknown,
        }
    }

    fn warn_repeated(&mut self, key: &str, first: usize) {
        self.warn(key, format!("also given on line {first}; this line wins"));
    }

    /// Convert to SI, decide the format, and list the defaulted parameters.
    fn finish(self) -> Result<Tyre, TirError> {
        if self.given.iter().all(Option::is_none) {
            return Err(self.error_at(None, None, "no parameters (empty or not a property file)"));
        }
        let format = self.format()?;
        let mut params = Params::default();
        let slots = params.values_mut();
        for ((info, g), slot) in PARAMS.iter().zip(&self.given).zip(slots) {
            let Some(g) = g else { continue };
            let value = g.value * self.units.factor(info.unit);
            if !value.is_finite() {
                return Err(self.error_at(
                    Some(g.line),
                    Some(info.name),
                    "value overflows in SI units",
                ));
            }
            *slot = value;
        }
        let is_given = |i: usize| self.given[i].is_some();
        let given = PARAMS.iter().enumerate().filter(|&(i, _)| is_given(i));
        let defaulted = PARAMS
            .iter()
            .enumerate()
            .filter(|&(i, p)| p.used && format.expects(p.name) && !is_given(i));
        Ok(Tyre {
            params,
            defaulted: defaulted.map(|(_, p)| p.name).collect(),
            given: given.map(|(_, p)| p.name).collect(),
            format,
            texts: self.texts.into_iter().flatten().collect(),
            unknown: self.unknown.into_iter().flatten().collect(),
            warnings: self.warnings,
            tables: self.tables,
            units: self.units,
        })
    }

    /// The format from FITTYP, or, without FITTYP, from PROPERTY_FILE_FORMAT (docs/tir-format.md#format).
    fn format(&self) -> Result<FileFormat, TirError> {
        let fittyp = params::index("FITTYP").and_then(|i| self.given[i]);
        if let Some(fittyp) = fittyp {
            let format = FITTYPS
                .iter()
                .find(|(v, _)| *v == fittyp.value)
                .map(|&(_, f)| f);
            let unknown = || format!("unknown FITTYP {} (expected 61, 62, 6 or 5)", fittyp.value);
            return format
                .ok_or_else(|| self.error_at(Some(fittyp.line), Some("FITTYP"), unknown()));
        }
        match self.property_file_format() {
            Some((format, _)) if is_pac2002(format) => Ok(FileFormat::Pac2002),
            _ => Err(self.error_at(
                None,
                Some("FITTYP"),
                "no FITTYP value, and no PROPERTY_FILE_FORMAT 'PAC2002' or 'MF_05'",
            )),
        }
    }

    /// The PROPERTY_FILE_FORMAT text of `[MODEL]` and its line: that section's alone, so that the format does
    /// not depend on the order of sections, which the writer changes.
    fn property_file_format(&self) -> Option<(&str, usize)> {
        let &(line, slot) = self.seen.get("MODEL/PROPERTY_FILE_FORMAT")?;
        let entry = match slot.kind {
            Kind::Text => self.texts.get(slot.index)?.as_ref()?,
            Kind::Unknown => return None,
        };
        Some((entry.value.as_str(), line))
    }

    /// The error for a file of another tyre model: no FITTYP line, and a PROPERTY_FILE_FORMAT other than
    /// 'PAC2002' or 'MF_05' (docs/tir-format.md#other-models).
    fn other_model(&self) -> Option<TirError> {
        if self.has_fittyp {
            return None;
        }
        let (format, line) = self.property_file_format()?;
        if is_pac2002(format) {
            return None;
        }
        Some(self.error_at(
            Some(line),
            Some("PROPERTY_FILE_FORMAT"),
            format!(
                "'{}' without FITTYP is a tyre model tyrekit does not read (it reads Magic Formula 5.x and 6.x \
                 files: FITTYP 61, 62, 6 or 5, or PROPERTY_FILE_FORMAT 'PAC2002' or 'MF_05')",
                excerpt(format)
            ),
        ))
    }
}

/// Whether a PROPERTY_FILE_FORMAT names the PAC2002 layout of MF 5.2 parameters (any case).
fn is_pac2002(format: &str) -> bool {
    ["PAC2002", "MF_05"]
        .iter()
        .any(|f| f.eq_ignore_ascii_case(format))
}

/// Whether an entry is a text value or an unknown key.
#[derive(Clone, Copy)]
enum Kind {
    Text,
    Unknown,
}

/// A finite number in the `.tir` grammar (`3.`, `.5`, `-0.0000e+000`, `5.6519e+005`); NaN and infinity
/// spelled out are refused.
pub(crate) fn parse_number(text: &str) -> Option<f64> {
    let grammar = text
        .bytes()
        .all(|b| b.is_ascii_digit() || b"+-.eE".contains(&b))
        && text.bytes().any(|b| b.is_ascii_digit());
    text.parse::<f64>()
        .ok()
        .filter(|v| grammar && v.is_finite())
}

#[cfg(test)]
mod tests {
    use super::parse_number;

    #[test]
    fn numbers_in_the_tir_spellings() {
        for (text, value) in [
            ("3.", 3.0),
            (".5", 0.5),
            ("-0.0000e+000", -0.0),
            ("5.6519e+005", 565190.0),
            ("+2", 2.0),
        ] {
            assert_eq!(parse_number(text), Some(value), "{text}");
        }
        for text in [
            "1.2.3",
            "NaN",
            "inf",
            "-infinity",
            "1e400",
            "e5",
            "",
            "1,5",
            "0x10",
        ] {
            assert_eq!(parse_number(text), None, "{text}");
        }
    }
}
