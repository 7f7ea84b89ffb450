//! Small text helpers the readers share: a value quoted in a message.

use std::borrow::Cow;

/// The most characters of a line that a message quotes.
const EXCERPT_CHARS: usize = 200;

/// `text` for a message: as it is, or cut after [`EXCERPT_CHARS`] characters with a note of its length.
pub(crate) fn excerpt(text: &str) -> Cow<'_, str> {
    match text.char_indices().nth(EXCERPT_CHARS) {
        None => Cow::Borrowed(text),
        Some((end, _)) => Cow::Owned(format!(
            "{}... ({} characters)",
            &text[..end],
            text.chars().count()
        )),
    }
}
