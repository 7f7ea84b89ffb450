//! The Magic Formula curve itself (section 4.3.1).
