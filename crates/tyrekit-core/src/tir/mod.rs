//! The `.tir` property-file reader and writer (NOTES.md section 6).
