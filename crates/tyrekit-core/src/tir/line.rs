//! Splitting property-file text into lines and classifying each line (docs/tir-format.md#grammar).

use crate::text::excerpt;
use std::borrow::Cow;

/// The value right of the `=` of an assignment.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) enum Value<'a> {
    /// Nothing but blanks or a comment.
    Empty,
    /// `'...'`, without the quotes (may be empty).
    Quoted(&'a str),
    /// An unquoted token: a number, or raw text of a vendor key.
    Bare(&'a str),
}

/// One line of a property file.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) enum Line<'a> {
    /// Empty or only blanks.
    Blank,
    /// Starts with `$` or `!`.
    Comment,
    /// `[NAME]`, the name upper case.
    Section(Cow<'a, str>),
    /// `(NAME)`, a sub-block of the current section (TeimOrbit), the name upper case.
    SubBlock(Cow<'a, str>),
    /// `KEY = value`, the key upper case.
    Assignment { key: Cow<'a, str>, value: Value<'a> },
    /// A line starting with a quote (a quoted table row, TeimOrbit), or any other line without `=`: a table
    /// row, or an error outside a table.
    Row(&'a str),
}

/// The lines of `text`, split at CRLF, LF or a lone CR; no empty line after a final line break.
pub(crate) fn split_lines(text: &str) -> impl Iterator<Item = &str> {
    let mut rest = text;
    std::iter::from_fn(move || {
        if rest.is_empty() {
            return None;
        }
        let end = rest
            .bytes()
            .position(|b| b == b'\r' || b == b'\n')
            .unwrap_or(rest.len());
        let line = &rest[..end];
        let skip = if rest[end..].starts_with("\r\n") {
            2
        } else {
            usize::from(end < rest.len())
        };
        rest = &rest[end + skip..];
        Some(line)
    })
}

/// The 1-based line number of the position just after `prefix`.
pub(crate) fn line_number_after(prefix: &str) -> usize {
    split_lines(prefix).count() + usize::from(prefix.is_empty() || prefix.ends_with(['\r', '\n']))
}

fn is_blank(c: char) -> bool {
    c == ' ' || c == '\t'
}

fn is_key(key: &str) -> bool {
    let mut chars = key.chars();
    chars
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
}

/// `name` in upper case, copied only if it has lower-case letters.
fn upper(name: &str) -> Cow<'_, str> {
    if name.bytes().any(|b| b.is_ascii_lowercase()) {
        Cow::Owned(name.to_ascii_uppercase())
    } else {
        Cow::Borrowed(name)
    }
}

/// The text before a comment start (`$` or `!`).
///
/// A `!` after a value also starts a comment; MFeval makes such a value NaN (docs/tir-format.md#mfeval-reader).
fn before_comment(text: &str) -> &str {
    text.find(['$', '!']).map_or(text, |i| &text[..i])
}

/// Classify one line (without its line break). Errors are messages; the caller adds file, line and key.
pub(crate) fn classify(line: &str) -> Result<Line<'_>, String> {
    if let Some(c) = line.chars().find(|&c| c.is_control() && c != '\t') {
        return Err(format!(
            "binary data (control character U+{:04X})",
            u32::from(c)
        ));
    }
    // A line of only blanks is blank; MFeval stops with an error (docs/tir-format.md#mfeval-reader).
    let text = line.trim_matches(is_blank);
    if text.is_empty() {
        return Ok(Line::Blank);
    }
    if text.starts_with(['$', '!']) {
        return Ok(Line::Comment);
    }
    if let Some(name) = header(text, '[', ']', "section header") {
        return name.map(Line::Section);
    }
    if let Some(name) = header(text, '(', ')', "sub-block header") {
        return name.map(Line::SubBlock);
    }
    if text.starts_with('\'') {
        return Ok(Line::Row(text));
    }
    let Some((key, rest)) = text.split_once('=') else {
        return Ok(Line::Row(text));
    };
    let key = key.trim_matches(is_blank);
    if !is_key(key) {
        return Err(format!("bad key '{}' (expected KEY = value)", excerpt(key)));
    }
    Ok(Line::Assignment {
        key: upper(key),
        value: value(rest)?,
    })
}

/// The upper-case NAME of a header line `open NAME close` (text after `close` ignored), an error if it is
/// malformed, `None` if `text` does not start with `open`.
fn header<'a>(
    text: &'a str,
    open: char,
    close: char,
    what: &str,
) -> Option<Result<Cow<'a, str>, String>> {
    let inner = text.strip_prefix(open)?;
    let name = inner
        .split_once(close)
        .map(|(name, _)| name.trim_matches(is_blank));
    Some(match name {
        Some(name) if is_key(name) => Ok(upper(name)),
        _ => Err(format!(
            "bad {what} '{}' (expected {open}NAME{close})",
            excerpt(text)
        )),
    })
}

/// The value of an assignment from the text right of its `=`.
fn value(rest: &str) -> Result<Value<'_>, String> {
    let rest = rest.trim_start_matches(is_blank);
    if let Some(quoted) = rest.strip_prefix('\'') {
        // The quotes delimit the string, so a '$' inside it is text; MFeval cuts the value at the first '$'
        // even inside quotes (docs/tir-format.md#mfeval-reader).
        let (inner, after) = quoted
            .split_once('\'')
            .ok_or("unterminated quoted string")?;
        if !before_comment(after).trim_matches(is_blank).is_empty() {
            return Err(format!(
                "unexpected text after the quoted value: '{}'",
                excerpt(after.trim_matches(is_blank))
            ));
        }
        return Ok(Value::Quoted(inner));
    }
    let bare = before_comment(rest).trim_matches(is_blank);
    Ok(if bare.is_empty() {
        Value::Empty
    } else {
        Value::Bare(bare)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn splits_at_every_line_break_kind() {
        let lines: Vec<_> = split_lines("a\r\nb\nc\rd").collect();
        assert_eq!(lines, ["a", "b", "c", "d"]);
        assert_eq!(split_lines("a\n\nb\n").collect::<Vec<_>>(), ["a", "", "b"]);
        assert_eq!(line_number_after(""), 1);
        assert_eq!(line_number_after("a\r\nb"), 2);
        assert_eq!(line_number_after("a\r\nb\r"), 3);
    }

    #[test]
    fn classifies_the_line_kinds() {
        assert_eq!(classify(" \t "), Ok(Line::Blank));
        assert_eq!(classify("$---units"), Ok(Line::Comment));
        assert_eq!(
            classify("[units] trailing"),
            Ok(Line::Section("UNITS".into()))
        );
        assert_eq!(classify(" 1.0  0.4"), Ok(Line::Row("1.0  0.4")));
        assert_eq!(
            classify(" (comments) $c"),
            Ok(Line::SubBlock("COMMENTS".into()))
        );
        assert_eq!(
            classify("'Tyre = 205/60R15 $ note' "),
            Ok(Line::Row("'Tyre = 205/60R15 $ note'"))
        );
        let a = |key: &'static str, value| {
            Ok(Line::Assignment {
                key: key.into(),
                value,
            })
        };
        assert_eq!(classify("pcx1\t = 1.5 $c"), a("PCX1", Value::Bare("1.5")));
        assert_eq!(classify("X = 'a: $b' $c"), a("X", Value::Quoted("a: $b")));
        assert_eq!(classify("X = ''"), a("X", Value::Quoted("")));
        assert_eq!(classify("X =   $ nothing"), a("X", Value::Empty));
        assert_eq!(classify("X = 2 ! note"), a("X", Value::Bare("2")));
    }

    #[test]
    fn rejects_malformed_lines() {
        assert!(classify("[UNITS").is_err());
        assert!(classify("(COMMENTS").is_err());
        assert!(classify("(A B)").is_err());
        assert!(classify("X = 'open").is_err());
        assert!(classify("X = 'a' b").is_err());
        assert!(classify("1X = 2").is_err());
        assert!(classify("X = \0").is_err());
    }
}
