//! The writer: a [`Tyre`] to property-file text that TNO, Adams and MFeval readers accept.
//!
//! * Lines end in CRLF, the last one too: TNO files are CRLF, and MFeval drops the last two characters of
//!   every line (docs/tir-format.md#mfeval-reader), which breaks on LF.
//! * Values are written in the units the file was read in ([`Tyre::units`]; the `[UNITS]` section is written
//!   back as read), so vendor keys and table sections, which are kept in file units, stay consistent with
//!   the declared units. Each number is the shortest decimal that reads back to the bit-identical SI value.
//! * `[MDI_HEADER]` comes first (FILE_VERSION always written), then `[UNITS]` (before `[INERTIA]`: MFeval takes
//!   the first MASS as the unit), then the table's sections in table order, then other sections (vendor
//!   sections, table sections) in file order. Only texts the tyre holds are written, so a round trip keeps
//!   them identical; [`Tyre::from_params`] supplies the standard header texts and SI `[UNITS]`.
//! * A table parameter is written if the file gave it ([`Tyre::given`]) or its value differs from the
//!   default, so a defaulted parameter stays defaulted after a round trip. Text values are quoted; unknown
//!   keys and table rows are written as read, each table of a section as its own section block, each sub-block
//!   as `(NAME)` and its rows after the section's assignments. No blank lines (MFeval refuses whitespace-only
//!   lines).

use super::{read, WriteError};
use crate::params::{ParamInfo, PARAMS};
use crate::text::excerpt;
use crate::tyre::{Table, Tyre};
use std::collections::{HashMap, HashSet};

/// The property-file text of `tyre`, read back before it is returned (docs/tir-format.md#writer-errors).
pub(crate) fn write(tyre: &Tyre) -> Result<String, WriteError> {
    let mut out = String::new();
    for section in sections(tyre)? {
        let mut open = !section.lines.is_empty();
        if open {
            write_block(&mut out, section.name, &section.lines);
        }
        for table in section.tables {
            match &table.block {
                Some(block) => {
                    if !open {
                        write_block(&mut out, section.name, &[]);
                        open = true;
                    }
                    push_line(&mut out, &format!("({block})"));
                    for line in &table.lines {
                        push_line(&mut out, line);
                    }
                }
                None => {
                    write_block(&mut out, section.name, &table.lines);
                    open = true;
                }
            }
        }
    }
    match read::parse(&out, "the written text") {
        Ok(_) => Ok(out),
        Err(e) => {
            let line = e
                .line
                .and_then(|n| out.split("\r\n").nth(n.checked_sub(1)?));
            Err(WriteError {
                key: e.key,
                message: format!(
                    "the reader would refuse the written line '{}': {}",
                    excerpt(line.unwrap_or_default()),
                    e.message
                ),
            })
        }
    }
}

/// What the writer writes of one section: its assignment lines, then its tables.
struct Section<'t> {
    name: &'t str,
    lines: Vec<String>,
    tables: Vec<&'t Table>,
}

/// The sections in writing order, each once, with its position by name.
#[derive(Default)]
struct Sections<'t> {
    list: Vec<Section<'t>>,
    index: HashMap<&'t str, usize>,
}

impl<'t> Sections<'t> {
    /// Section `name`, added at the end if new.
    fn at(&mut self, name: &'t str) -> &mut Section<'t> {
        let i = match self.index.get(name) {
            Some(&i) => i,
            None => {
                self.list.push(Section {
                    name,
                    lines: Vec::new(),
                    tables: Vec::new(),
                });
                self.index.insert(name, self.list.len() - 1);
                self.list.len() - 1
            }
        };
        &mut self.list[i]
    }
}

/// The sections in writing order (MDI_HEADER, UNITS, the parameter table's sections, then every other section the
/// tyre holds in the order met), their contents gathered in one pass over the tyre.
fn sections(tyre: &Tyre) -> Result<Vec<Section<'_>>, WriteError> {
    let mut sections = Sections::default();
    sections.at("MDI_HEADER");
    sections.at("UNITS");
    let given: HashSet<&str> = tyre.given.iter().copied().collect();
    for (p, value) in PARAMS.iter().zip(tyre.params.values()) {
        let section = sections.at(p.section);
        if is_written(p, value, &given) {
            section.lines.push(parameter_line(tyre, p, value)?);
        }
    }
    for e in &tyre.texts {
        let line = assignment(&e.key, &format!("'{}'", e.value), None);
        sections.at(&e.section).lines.push(line);
    }
    for e in &tyre.unknown {
        sections
            .at(&e.section)
            .lines
            .push(assignment(&e.key, &e.value, None));
    }
    for table in &tyre.tables {
        sections.at(&table.section).tables.push(table);
    }
    Ok(sections.list)
}

/// `[SECTION]` and its lines, after a `$---section` separator except for the first section.
fn write_block(out: &mut String, section: &str, lines: &[String]) {
    if section != "MDI_HEADER" {
        push_line(out, &format!("${:->70}", section.to_ascii_lowercase()));
    }
    push_line(out, &format!("[{section}]"));
    for line in lines {
        push_line(out, line);
    }
}

/// Whether parameter `p` of value `value` is written: given by the file, changed from its default, or
/// FILE_VERSION.
fn is_written(p: &ParamInfo, value: f64, given: &HashSet<&str>) -> bool {
    given.contains(p.name) || value.to_bits() != p.default.to_bits() || p.name == "FILE_VERSION"
}

/// The line of parameter `p` of value `si`; an error if that is no finite number in SI or in the file's units.
fn parameter_line(tyre: &Tyre, p: &ParamInfo, si: f64) -> Result<String, WriteError> {
    let factor = tyre.units.factor(p.unit);
    let value = in_file_units(si, factor);
    let problem = if !si.is_finite() {
        Some(format!(
            "{si} is not a finite number, which a property file needs"
        ))
    } else if !value.is_finite() || !(value * factor).is_finite() {
        Some(format!(
            "{si} (SI) overflows in the file's units (1 file unit = {factor} SI)"
        ))
    } else {
        None
    };
    match problem {
        Some(message) => Err(WriteError {
            key: Some(p.name.to_string()),
            message,
        }),
        None => Ok(assignment(p.name, &number(value), Some(p.meaning))),
    }
}

fn assignment(key: &str, value: &str, comment: Option<&str>) -> String {
    match comment {
        Some(comment) => format!("{key:<24} = {value:<22} ${comment}"),
        None => format!("{key:<24} = {value}"),
    }
}

fn push_line(out: &mut String, line: &str) {
    out.push_str(line);
    out.push_str("\r\n");
}

/// The file-unit value that the reader (`value * factor`) turns back into exactly `si`: `si / factor`, or
/// the nearest neighbour of it that does; `si / factor` itself if none within a few steps does (a value
/// set in code that no file value maps to).
fn in_file_units(si: f64, factor: f64) -> f64 {
    let estimate = si / factor;
    let mut candidates = [estimate; 9];
    for step in 1..=4 {
        candidates[2 * step - 1] = neighbour(estimate, step as i64);
        candidates[2 * step] = neighbour(estimate, -(step as i64));
    }
    candidates
        .into_iter()
        .find(|c| c * factor == si)
        .unwrap_or(estimate)
}

/// The f64 `steps` representable values above (below, if negative) `x`, for finite `x`.
fn neighbour(x: f64, steps: i64) -> f64 {
    (0..steps.unsigned_abs()).fold(x, |v, _| {
        if steps > 0 {
            v.next_up()
        } else {
            v.next_down()
        }
    })
}

/// `x` in the shortest decimal that reads back to the same f64, exponent form for very large or small values.
fn number(x: f64) -> String {
    let magnitude = x.abs();
    if x == 0.0 || (1e-5..1e16).contains(&magnitude) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_read_back_bit_identical() {
        for x in [
            0.1 + 0.2,
            -0.0,
            1e-20,
            5.6519e5,
            61.0,
            -9.81,
            1.0 / 3.0,
            1e300,
            f64::MIN_POSITIVE,
        ] {
            assert_eq!(
                number(x).parse::<f64>().map(f64::to_bits),
                Ok(x.to_bits()),
                "{x}"
            );
        }
        assert_eq!(number(61.0), "61");
    }

    #[test]
    fn file_units_invert_the_reader_exactly() {
        for (file, factor) in [
            (313.5, 1e-3),
            (0.3, 1e6),
            (90.0, std::f64::consts::PI / 180.0),
            (7.77, 0.0254),
        ] {
            let si = file * factor;
            assert_eq!(in_file_units(si, factor) * factor, si);
        }
    }
}
